//! The models this FMU library serves, one [`Binding`] each, and the
//! registry `fmi2Instantiate` picks from by GUID. Adding a model: its
//! binding and variable table here, one line in `build.rs` and one in
//! [`REGISTRY`].

pub mod common;
pub mod compressor;
pub mod compressor_state;
pub mod compressor_variables;
pub mod coupled;
pub mod coupled_variables;
pub mod drive;
pub mod drive_variables;
pub mod rows;
pub mod shell;
pub mod shell_variables;
pub mod sources;
#[cfg(test)]
mod testing;

use crate::fmi2::binding::Binding;
use crate::fmi2::instance::{Fmu, Instance, LogSink};
use crate::fmi2::table::Variable;

/// The description `build.rs` generated for model `$identifier`.
#[macro_export]
#[doc(hidden)]
macro_rules! generated_description {
    ($identifier:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".xml"))
    };
}

/// The GUID `build.rs` computed for model `$identifier`.
#[macro_export]
#[doc(hidden)]
macro_rules! generated_guid {
    ($identifier:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".guid"))
    };
}

/// One model of the registry: its identity and how to make an instance.
pub struct Entry {
    /// Model identifier (library and archive name).
    pub identifier: &'static str,
    /// GUID that selects it in `fmi2Instantiate`.
    pub guid: &'static str,
    /// The generated `modelDescription.xml`.
    pub description: &'static str,
    /// The variable table without the model's sources (for documentation).
    pub variables: fn() -> Vec<Variable<()>>,
    /// A freshly instantiated instance: name, logger, debug logging on.
    pub instantiate: fn(&str, LogSink, bool) -> Box<dyn Fmu>,
}

fn instantiate<M: Binding>(name: &str, log: LogSink, logging_on: bool) -> Box<dyn Fmu> {
    Box::new(Instance::<M>::new(name, log, logging_on))
}

fn variables<M: Binding>() -> Vec<Variable<()>> {
    M::table().iter().map(Variable::erased).collect()
}

impl Entry {
    /// Checks that the committed copy `<dir>/<identifier>.xml` is this
    /// build's description; the error says how to regenerate it.
    pub fn check_committed_description(&self, dir: &std::path::Path) -> Result<(), String> {
        let path = dir.join(format!("{}.xml", self.identifier));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed == self.description {
            return Ok(());
        }
        Err(format!(
            "{} is missing or stale: run `cargo run --release -- build-fmu --model {id} \
             --output fmu/{id}.fmu --write-description {}`",
            path.display(),
            path.display(),
            id = self.identifier
        ))
    }

    /// The entry of model `M`.
    pub const fn of<M: Binding>() -> Entry {
        Entry {
            identifier: M::IDENTIFIER,
            guid: M::GUID,
            description: M::DESCRIPTION,
            variables: variables::<M>,
            instantiate: instantiate::<M>,
        }
    }
}

/// Every model the library serves.
pub static REGISTRY: &[Entry] = &[
    Entry::of::<compressor::Compressor>(),
    Entry::of::<shell::CompressorShell>(),
    Entry::of::<coupled::CompressorInShell>(),
    Entry::of::<drive::CompressorDrive>(),
];

/// The model whose GUID is `guid`.
pub fn by_guid(guid: &str) -> Option<&'static Entry> {
    REGISTRY.iter().find(|e| e.guid == guid)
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

/// The GUIDs this library serves, with their models, for messages.
pub fn served_guids() -> String {
    REGISTRY
        .iter()
        .map(|e| format!("{} ({})", e.guid, e.identifier))
        .collect::<Vec<_>>()
        .join(", ")
}
