//! Shared helpers for the tests that load the built FMUs like an importer.
//!
//! [`models`] is one [`Model`] per entry of the library's registry
//! (`generic::registry::REGISTRY`), each packaged once per test binary, in FMI
//! generic tests loop over it, so a model added to the registry is covered
//! without a line here. The free functions ([`fmu`], [`vr`], [`started`],
//! [`get`]) are CompressorSuspension's, for its model-specific tests.

#![allow(dead_code)]

pub mod importer;
pub mod names;

use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

use compressor_physics::blocks::compressor_suspension::CompressorSuspension;
use compressor_physics::blocks::Block;
use compressor_suspension::export::{Causality, ValueType, Variable};
use compressor_suspension::export::{Entry, MODELS as REGISTRY};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi3::import::Fmi3Import;
use suspension_master::package::cross_check::{signal, signal_amplitude};
use suspension_master::package::{build_model_fmu, Version};

/// One model of the registry with its packaged FMU.
pub struct Model {
    /// Its registry entry (identifier, GUID, description).
    pub entry: &'static Entry,
    /// Its variable table; a value reference is an index.
    pub variables: Vec<Variable<()>>,
    path: PathBuf,
    path3: PathBuf,
}

/// Every model the library serves, in registry order, each packaged once.
pub fn models() -> &'static [Model] {
    static MODELS: OnceLock<Vec<Model>> = OnceLock::new();
    MODELS.get_or_init(|| {
        let library =
            suspension_master::package::default_library().expect("cargo built the FMU library");
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        REGISTRY
            .iter()
            .map(|entry| {
                let path = dir.join(format!("{}.fmu", entry.identifier));
                let path3 = dir.join(format!("{}.fmi3.fmu", entry.identifier));
                for (version, path) in [(Version::Fmi2, &path), (Version::Fmi3, &path3)] {
                    build_model_fmu((entry.identifier, version), &library, path)
                        .expect("the FMU packages");
                }
                Model {
                    entry,
                    variables: (entry.variables)(),
                    path,
                    path3,
                }
            })
            .collect()
    })
}

/// Iterates a Model Exchange instance's Event Mode until it needs no more;
/// the next time event.
pub fn settle(inst: &mut fmi::fmi2::instance::InstanceME) -> Option<f64> {
    use fmi::fmi2::instance::ModelExchange as _;
    let mut flags = fmi::EventFlags::default();
    loop {
        flags.reset();
        inst.new_discrete_states(&mut flags).unwrap();
        assert!(!flags.terminate_simulation);
        if !flags.discrete_states_need_update {
            return flags.next_event_time;
        }
    }
}

/// The model named `identifier` (panics when the registry has none).
pub fn model(identifier: &str) -> &'static Model {
    models()
        .iter()
        .find(|m| m.entry.identifier == identifier)
        .unwrap_or_else(|| panic!("the registry has no model {identifier}"))
}

impl Model {
    /// Model identifier.
    pub fn id(&self) -> &'static str {
        self.entry.identifier
    }

    /// The packaged FMU.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// An instance name unique to this model: messages are filtered by it.
    pub fn name(&self, what: &str) -> String {
        format!("{}-{what}", self.id())
    }

    /// The FMU opened by the `fmi` crate.
    pub fn import(&self) -> Fmi2Import {
        capture_logs();
        fmi::import::from_path(&self.path).expect("the FMU opens")
    }

    /// The packaged FMI 3.0 FMU.
    pub fn path3(&self) -> &Path {
        &self.path3
    }

    /// The FMI 3.0 FMU opened by the `fmi` crate.
    pub fn import3(&self) -> Fmi3Import {
        capture_logs();
        fmi::import::from_path(&self.path3).expect("the FMI 3.0 FMU opens")
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> &Variable<()> {
        &self.variables[self.vr(name) as usize]
    }

    /// Whether the model has a variable named `name`.
    pub fn has(&self, name: &str) -> bool {
        self.variables.iter().any(|v| v.name == name)
    }

    /// Value reference of a variable by name.
    pub fn vr(&self, name: &str) -> u32 {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.id())) as u32
    }

    /// Names of the variables that pass `keep`.
    pub fn names_where(&self, keep: impl Fn(&Variable<()>) -> bool) -> Vec<&'static str> {
        self.variables
            .iter()
            .filter(|v| keep(v))
            .map(|v| v.name)
            .collect()
    }

    /// Every real output.
    pub fn real_outputs(&self) -> Vec<&'static str> {
        self.names_where(|v| v.value_type == ValueType::Real && v.causality == Causality::Output)
    }

    /// Every real output and calculated parameter: what must stay finite.
    pub fn observed(&self) -> Vec<&'static str> {
        self.names_where(|v| {
            v.value_type == ValueType::Real
                && matches!(
                    v.causality,
                    Causality::Output | Causality::CalculatedParameter
                )
        })
    }

    /// The real inputs that start at 0 (shell motion, loads): the generic
    /// tests drive them so that a model without its own excitation moves.
    /// Not the crank-speed rate: it is the rate of the crank-speed input,
    /// which a test signal of its own would contradict.
    pub fn driven_inputs(&self) -> Vec<&'static str> {
        self.names_where(|v| {
            v.causality == Causality::Input
                && v.value_type == ValueType::Real
                && v.start == Some(0.0)
                && v.name != "crank.speedRate"
        })
    }

    /// Sets every driven input to its test signal at time `t`: a harmonic
    /// of 37 Hz with a phase per input (a function of `t` only, so two runs
    /// stepping alike see the same inputs).
    pub fn drive(&self, inst: &mut InstanceCS, t: f64) {
        let (vrs, values) = self.test_signal(t);
        if vrs.is_empty() {
            return;
        }
        inst.set_real(&vrs, &values)
            .expect("the test signal is accepted");
    }

    /// The value references of the driven inputs and their test signal at
    /// time `t` (what [`Model::drive`] sets).
    pub fn test_signal(&self, t: f64) -> (Vec<u32>, Vec<f64>) {
        let names = self.driven_inputs();
        let values = names
            .iter()
            .enumerate()
            .map(|(k, n)| signal(self.variable(n).unit, k, t))
            .collect();
        (names.iter().map(|n| self.vr(n)).collect(), values)
    }

    /// Sets every driven input to a constant (its test amplitude, with a
    /// sign per input): inputs that do not depend on how a master steps.
    pub fn hold(&self, inst: &mut InstanceCS) {
        for (k, n) in self.driven_inputs().iter().enumerate() {
            let sign = if k % 2 == 0 { 1.0 } else { -0.5 };
            inst.set_real(
                &[self.vr(n)],
                &[sign * signal_amplitude(self.variable(n).unit)],
            )
            .expect("a constant input is accepted");
        }
    }

    /// An instance set up, initialised with `(name, value)` reals, ready to step from t = 0.
    pub fn started(&self, import: &Fmi2Import, name: &str, reals: &[(&str, f64)]) -> InstanceCS {
        let mut inst = import
            .instantiate_cs(name, false, false)
            .expect("instantiates");
        inst.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        for (n, v) in reals {
            inst.set_real(&[self.vr(n)], &[*v]).unwrap();
        }
        Common::exit_initialization_mode(&mut inst).unwrap();
        inst
    }

    /// Reads reals by name.
    pub fn get(&self, inst: &mut InstanceCS, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let mut values = vec![0.0; vrs.len()];
        inst.get_real(&vrs, &mut values).unwrap();
        values
    }

    /// Reads reals by name as raw bits, so that equality means bit-identical.
    pub fn bits(&self, inst: &mut InstanceCS, names: &[&str]) -> Vec<u64> {
        self.get(inst, names).iter().map(|x| x.to_bits()).collect()
    }

    /// A copy of the FMU whose model description carries another GUID.
    pub fn with_guid(&self, file_name: &str, guid: &str) -> PathBuf {
        self.with_description(file_name, |text| text.replace(self.entry.guid, guid))
    }

    /// A copy of the FMU with its model description passed through `edit`.
    pub fn with_description(&self, file_name: &str, edit: impl Fn(&str) -> String) -> PathBuf {
        use std::io::{Read, Write};
        let bytes = std::fs::read(&self.path).unwrap();
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(file_name);
        let mut writer = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        for i in 0..archive.len() {
            let mut file = archive.by_index(i).unwrap();
            let name = file.name().to_string();
            let mut content = Vec::new();
            file.read_to_end(&mut content).unwrap();
            if name == "modelDescription.xml" {
                let text = String::from_utf8(content).unwrap();
                content = edit(&text).into_bytes();
            }
            writer
                .start_file(name, zip::write::SimpleFileOptions::default())
                .unwrap();
            writer.write_all(&content).unwrap();
        }
        writer.finish().unwrap();
        path
    }
}

/// `layout` packaged from this test binary's FMUs as `<file>` in the
/// test folder.
pub fn system_package(
    layout: &suspension_master::package::ssp::SystemLayout,
    file: &str,
) -> PathBuf {
    models();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join(file);
    layout.build(dir, &path).expect("the package builds");
    path
}

/// Panics unless the files of `layout` committed under `systems/<folder>`
/// are the generated ones; `rebuild` says how to write them.
pub fn assert_committed(
    layout: &suspension_master::package::ssp::SystemLayout,
    folder: &str,
    rebuild: &str,
) {
    let committed = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../systems")
        .join(folder);
    for (path, text) in layout.files().unwrap() {
        let file = committed.join(&path);
        let on_disk = std::fs::read_to_string(&file).unwrap_or_default();
        assert!(
            on_disk == text,
            "{} is missing or stale: run `scripts/build` then `{rebuild}`",
            file.display()
        );
    }
}

/// A copy of `layout`'s package files in the test folder `name`, each
/// `(path, text)` through `edit`, with this test binary's FMUs.
pub fn edited_package(
    layout: &suspension_master::package::ssp::SystemLayout,
    name: &str,
    edit: impl Fn(&str, &str) -> String,
) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    for (path, text) in layout.files().unwrap() {
        std::fs::write(dir.join(&path), edit(&path, &text)).unwrap();
    }
    for c in layout.components {
        let fmu = model(c.model).path();
        std::fs::copy(fmu, dir.join(format!("resources/{}.fmu", c.model))).unwrap();
    }
    dir
}

/// [`edited_package`] with `edit` applied to the `.ssd` only.
pub fn edited_system(
    layout: &suspension_master::package::ssp::SystemLayout,
    name: &str,
    edit: impl Fn(&str) -> String,
) -> PathBuf {
    edited_package(layout, name, |path, text| {
        if path.ends_with(".ssd") {
            edit(text)
        } else {
            text.to_string()
        }
    })
}

/// The refrigerator system's `.ssd` with the compressor's shell input
/// `shell.x` fed from its own displacement `cg.x` (a loop through a state)
/// instead of the shell's.
pub fn fed_back_from_its_own_state(ssd: &str) -> String {
    let from = r#"<ssd:Connection startElement="housing" startConnector="shell.x" endElement="compressor" endConnector="shell.x"/>"#;
    assert!(ssd.contains(from), "the .ssd connects housing.shell.x");
    ssd.replace(
        from,
        r#"<ssd:Connection startElement="compressor" startConnector="cg.x" endElement="compressor" endConnector="shell.x"/>"#,
    )
}

/// The CompressorSuspension FMU.
pub fn fmu() -> &'static Path {
    model("CompressorSuspension").path()
}

/// FMU log messages captured from the `fmi` crate's logger: (level, instance, text).
pub static MESSAGES: Mutex<Vec<(log::Level, String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() == Some("logger") {
            MESSAGES.lock().unwrap().push((
                record.level(),
                record.target().to_string(),
                record.args().to_string(),
            ));
        }
    }
    fn flush(&self) {}
}

static LOGGER: Capture = Capture;

/// Installs the capturing logger (once).
pub fn capture_logs() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_logger(&LOGGER).expect("one logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged by the instance named `name`.
pub fn messages_of(name: &str) -> Vec<String> {
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|(_, instance, _)| instance == name)
        .map(|(_, _, text)| text.clone())
        .collect()
}

/// The CompressorSuspension FMU opened by the `fmi` crate.
pub fn import() -> Fmi2Import {
    model("CompressorSuspension").import()
}

/// Value reference of a CompressorSuspension variable by name.
pub fn vr(name: &str) -> u32 {
    CompressorSuspension::interface()
        .value_reference(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// A CompressorSuspension instance set up, initialised with `(name, value)`
/// reals, ready to step from t = 0.
pub fn started(import: &Fmi2Import, name: &str, reals: &[(&str, f64)]) -> InstanceCS {
    model("CompressorSuspension").started(import, name, reals)
}

/// Reads CompressorSuspension reals by name.
pub fn get(inst: &mut InstanceCS, names: &[&str]) -> Vec<f64> {
    model("CompressorSuspension").get(inst, names)
}

/// A copy of the CompressorSuspension FMU whose model description carries another GUID.
pub fn fmu_with_guid(file_name: &str, guid: &str) -> PathBuf {
    model("CompressorSuspension").with_guid(file_name, guid)
}

/// The largest |value| of each column of `run` (one row per step).
pub fn peaks(run: &[Vec<f64>]) -> Vec<f64> {
    (0..run[0].len())
        .map(|k| run.iter().map(|row| row[k].abs()).fold(0.0, f64::max))
        .collect()
}

/// Asserts that two runs (one row per step, columns `names`) agree within
/// `tolerance` of each column's `peak`, naming the first step that does not.
pub fn assert_runs_agree(
    names: &[&str],
    got: &[Vec<f64>],
    want: &[Vec<f64>],
    peak: &[f64],
    tolerance: f64,
) {
    assert_eq!(got.len(), want.len());
    for (k, name) in names.iter().enumerate() {
        assert!(peak[k] > 0.0, "{name} never moved");
        for (n, (g, w)) in got.iter().zip(want).enumerate() {
            assert!(
                (g[k] - w[k]).abs() <= tolerance * peak[k],
                "{name} step {n}: {} vs {} (tolerance {tolerance} of {})",
                g[k],
                w[k],
                peak[k]
            );
        }
    }
}
