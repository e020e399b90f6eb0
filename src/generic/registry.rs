//! The models this FMU library serves, one engine over one block each, and
//! the registry `fmi2Instantiate` picks from by GUID and the `fmi3Instantiate*`
//! functions by instantiation token. Adding a model: its
//! block in `compressor_physics::blocks`, one line in `build.rs` and one in
//! [`REGISTRY`].

use compressor_physics::blocks::compressor_drive::CompressorDrive;
use compressor_physics::blocks::compressor_in_shell::CompressorInShell;
use compressor_physics::blocks::compressor_shell::CompressorShell;
use compressor_physics::blocks::compressor_suspension::CompressorSuspension;
use compressor_physics::blocks::{UnitDefinition, Variable};

use crate::generic::engine::explicit::ExplicitEngine;
use crate::generic::engine::linear::LinearEngine;
use crate::generic::engine::Engine;
use crate::generic::instance::{Fmu, Instance, LogSink};
use crate::generic::machine::{Kind, Version};

/// The description `build.rs` generated for model `$identifier`.
macro_rules! generated_description {
    ($identifier:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".xml"))
    };
}

/// The FMI 3.0 description `build.rs` generated for model `$identifier`,
/// its instantiation token and its `terminalsAndIcons.xml`.
macro_rules! generated_fmi3 {
    ($identifier:literal) => {
        (
            include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".fmi3.xml")),
            include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".fmi3.token")),
            include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".terminals.xml")),
        )
    };
}

/// The GUID `build.rs` computed for model `$identifier`.
macro_rules! generated_guid {
    ($identifier:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".guid"))
    };
}

/// CompressorSuspension's engine: 12 states, 6 plant inputs from 12 raw
/// inputs (the shell motion), 3 squared outputs.
pub type CompressorSuspensionEngine = LinearEngine<CompressorSuspension, 12, 6, 3, 12>;
/// CompressorShell's engine: 12 states, the 6 loads, 6 squared outputs.
pub type CompressorShellEngine = LinearEngine<CompressorShell, 12, 6, 6, 6>;
/// CompressorInShell's engine: 24 states, no plant input, 9 squared outputs.
pub type CompressorInShellEngine = LinearEngine<CompressorInShell, 24, 0, 9, 0>;
/// CompressorDrive's engine: closed forms of time.
pub type CompressorDriveEngine = ExplicitEngine<CompressorDrive>;

/// One model of the registry: its identity and how to make an instance.
pub struct Entry {
    /// Model identifier (library and archive name).
    pub identifier: &'static str,
    /// GUID that selects it in `fmi2Instantiate`.
    pub guid: &'static str,
    /// The generated `modelDescription.xml`.
    pub description: &'static str,
    /// The generated FMI 3.0 `modelDescription.xml` (the same variables).
    pub fmi3_description: &'static str,
    /// Its `instantiationToken`.
    pub instantiation_token: &'static str,
    /// The generated FMI 3.0 `terminalsAndIcons.xml`: the model's ports.
    pub terminals: &'static str,
    /// The variable table without the model's roles (for documentation).
    pub variables: fn() -> Vec<Variable<()>>,
    /// The units the variables use.
    pub units: fn() -> Vec<UnitDefinition>,
    /// The number of continuous states (Model Exchange).
    pub states: fn() -> usize,
    instantiate: Constructor,
}

/// What makes an instance: name, identity (GUID or token), interface and
/// version, logger, debug logging on.
type Constructor = fn(&str, &'static str, (Kind, Version), LogSink, bool) -> Box<dyn Fmu>;

fn instantiate<E: Engine>(
    name: &str,
    guid: &'static str,
    interface: (Kind, Version),
    log: LogSink,
    logging_on: bool,
) -> Box<dyn Fmu> {
    Box::new(Instance::<E>::new(name, guid, interface, log, logging_on))
}

fn variables<E: Engine>() -> Vec<Variable<()>> {
    E::interface()
        .variables
        .iter()
        .map(Variable::erased)
        .collect()
}

fn units<E: Engine>() -> Vec<UnitDefinition> {
    E::interface().units.clone()
}

impl Entry {
    /// The entry of the model served by `E`, with its generated description.
    const fn of<E: Engine>(
        guid: &'static str,
        description: &'static str,
        (fmi3_description, instantiation_token, terminals): (
            &'static str,
            &'static str,
            &'static str,
        ),
    ) -> Entry {
        Entry {
            identifier: E::IDENTIFIER,
            guid,
            description,
            fmi3_description,
            instantiation_token,
            terminals,
            variables: variables::<E>,
            units: units::<E>,
            states: E::state_count,
            instantiate: instantiate::<E>,
        }
    }

    /// A freshly instantiated instance for `kind` and `version`: name,
    /// logger, debug logging on. Its FMU states carry the version's
    /// identity (the GUID or the instantiation token), so a state of one
    /// version never restores into the other.
    pub fn instantiate(
        &self,
        name: &str,
        (kind, version): (Kind, Version),
        log: LogSink,
        logging_on: bool,
    ) -> Box<dyn Fmu> {
        let identity = version.pick(self.guid, self.instantiation_token);
        (self.instantiate)(name, identity, (kind, version), log, logging_on)
    }

    /// Checks that the committed copies `<dir>/<identifier>.xml` (FMI 2.0),
    /// `<dir>/fmi3/<identifier>.xml` (FMI 3.0) and
    /// `<dir>/fmi3/<identifier>.terminals.xml` are this build's; the error
    /// says how to regenerate them.
    pub fn check_committed_description(&self, dir: &std::path::Path) -> Result<(), String> {
        let path = dir.join(format!("{}.xml", self.identifier));
        let path3 = dir.join("fmi3").join(format!("{}.xml", self.identifier));
        let ports = dir
            .join("fmi3")
            .join(format!("{}.terminals.xml", self.identifier));
        let same = |path: &std::path::Path, text: &str| {
            std::fs::read_to_string(path).is_ok_and(|committed| committed == text)
        };
        if same(&path, self.description)
            && same(&path3, self.fmi3_description)
            && same(&ports, self.terminals)
        {
            return Ok(());
        }
        Err(format!(
            "{}, {} or {} is missing or stale: run `cargo run --release -- build-fmu --model {id} \
             --output fmu/{id}.fmu --write-description {} --write-fmi3-description {}` \
             (which writes the terminals beside it)",
            path.display(),
            path3.display(),
            ports.display(),
            path.display(),
            path3.display(),
            id = self.identifier
        ))
    }
}

/// Every model the library serves.
pub static REGISTRY: &[Entry] = &[
    Entry::of::<CompressorSuspensionEngine>(
        generated_guid!("CompressorSuspension"),
        generated_description!("CompressorSuspension"),
        generated_fmi3!("CompressorSuspension"),
    ),
    Entry::of::<CompressorShellEngine>(
        generated_guid!("CompressorShell"),
        generated_description!("CompressorShell"),
        generated_fmi3!("CompressorShell"),
    ),
    Entry::of::<CompressorInShellEngine>(
        generated_guid!("CompressorInShell"),
        generated_description!("CompressorInShell"),
        generated_fmi3!("CompressorInShell"),
    ),
    Entry::of::<CompressorDriveEngine>(
        generated_guid!("CompressorDrive"),
        generated_description!("CompressorDrive"),
        generated_fmi3!("CompressorDrive"),
    ),
];

/// The model whose GUID is `guid`.
pub fn by_guid(guid: &str) -> Option<&'static Entry> {
    REGISTRY.iter().find(|e| e.guid == guid)
}

/// The model whose FMI 3.0 instantiation token is `token`.
pub fn by_token(token: &str) -> Option<&'static Entry> {
    REGISTRY.iter().find(|e| e.instantiation_token == token)
}

/// The model whose identifier is `identifier`, or an error listing them.
pub fn by_identifier(identifier: &str) -> Result<&'static Entry, String> {
    REGISTRY
        .iter()
        .find(|e| e.identifier == identifier)
        .ok_or_else(|| {
            format!(
                "unknown model '{identifier}'; this library serves {}",
                identifiers().join(", ")
            )
        })
}

/// The identifiers of every model, in registry order.
pub fn identifiers() -> Vec<&'static str> {
    REGISTRY.iter().map(|e| e.identifier).collect()
}

/// The GUIDs (FMI 2.0) or instantiation tokens (FMI 3.0) this library
/// serves, with their models, for messages.
pub fn served(version: Version) -> String {
    REGISTRY
        .iter()
        .map(|e| {
            let identity = version.pick(e.guid, e.instantiation_token);
            format!("{identity} ({})", e.identifier)
        })
        .collect::<Vec<_>>()
        .join(", ")
}
