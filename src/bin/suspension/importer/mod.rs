//! Loading FMI 2.0 Co-Simulation FMUs through the `fmi` crate, the way any
//! importer would: safe extraction, checks with readable errors, the FMU's
//! log messages kept per instance for error lines.

pub mod description;
mod lenient;
pub mod session;

use std::collections::{HashMap, VecDeque};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

pub use description::{ModelInfo, VariableInfo};
pub use session::Session;

/// An FMU opened for simulation.
pub struct Fmu {
    /// Where it came from.
    pub path: PathBuf,
    /// Its model description as the master reads it.
    pub info: ModelInfo,
    /// The `fmi` crate's import (owns the extraction directory).
    pub import: Fmi2Import,
}

impl Fmu {
    /// Opens, checks and extracts `path`.
    pub fn open(path: &Path) -> Result<Fmu, String> {
        let shown = path.display();
        let file = std::fs::File::open(path).map_err(|e| format!("cannot open {shown}: {e}"))?;
        let mut archive = zip::ZipArchive::new(file)
            .map_err(|e| format!("{shown} is not an FMU: not a zip archive ({e})"))?;
        // Refuse entries that would land outside the extraction directory.
        for i in 0..archive.len() {
            let entry = archive
                .by_index(i)
                .map_err(|e| format!("{shown}: unreadable archive entry: {e}"))?;
            if entry.enclosed_name().is_none() || entry.name().starts_with('/') {
                return Err(format!(
                    "{shown}: refusing archive entry '{}': its path leaves the archive",
                    entry.name()
                ));
            }
        }
        let xml = {
            let mut entry = archive
                .by_name("modelDescription.xml")
                .map_err(|_| format!("{shown} is not an FMU: it has no modelDescription.xml"))?;
            let mut text = String::new();
            entry
                .read_to_string(&mut text)
                .map_err(|e| format!("{shown}: modelDescription.xml is unreadable: {e}"))?;
            text
        };
        let info = ModelInfo::parse(&xml).map_err(|e| format!("{shown}: {e}"))?;
        match info.fmi_version.as_str() {
            "2.0" => {}
            v if v.starts_with('1') => {
                return Err(format!(
                    "{shown} is an FMI 1.0 FMU; only FMI 2.0 is supported"
                ))
            }
            v if v.starts_with('3') => {
                return Err(format!(
                    "{shown} is an FMI 3.0 FMU; only FMI 2.0 is supported"
                ))
            }
            v => return Err(format!("{shown}: fmiVersion '{v}' is not 2.0")),
        }
        let identifier = info.cs_identifier.clone().ok_or_else(|| {
            format!("{shown} has no Co-Simulation interface (Model Exchange only is not supported)")
        })?;
        let binary = format!("binaries/linux64/{identifier}.so");
        if archive.by_name(&binary).is_err() {
            return Err(format!("{shown} has no binary for linux64 ({binary})"));
        }
        let dir = tempfile::Builder::new()
            .prefix("suspension-fmu")
            .tempdir()
            .map_err(|e| format!("cannot create a temporary directory: {e}"))?;
        archive
            .extract(dir.path())
            .map_err(|e| format!("{shown}: cannot extract: {e}"))?;
        let patched = lenient::for_fmi_crate(&xml).map_err(|e| format!("{shown}: {e}"))?;
        let import = <Fmi2Import as FmiImport>::new(dir, &patched)
            .map_err(|e| format!("{shown}: the fmi crate cannot read it: {e}"))?;
        install_logger();
        Ok(Fmu {
            path: path.to_path_buf(),
            info,
            import,
        })
    }
}

/// How many messages are kept per instance.
const KEPT: usize = 16;

static MESSAGES: OnceLock<Mutex<HashMap<String, VecDeque<String>>>> = OnceLock::new();

struct Keeper;

impl log::Log for Keeper {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() != Some("logger") {
            return;
        }
        let store = MESSAGES.get_or_init(Default::default);
        if let Ok(mut map) = store.lock() {
            let queue = map.entry(record.target().to_string()).or_default();
            if queue.len() == KEPT {
                queue.pop_front();
            }
            queue.push_back(record.args().to_string());
        }
    }
    fn flush(&self) {}
}

static KEEPER: Keeper = Keeper;

fn install_logger() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        if log::set_logger(&KEEPER).is_ok() {
            log::set_max_level(log::LevelFilter::Trace);
        }
    });
}

/// The last message the FMU logged for `instance`, taking it off the queue.
pub fn last_message(instance: &str) -> Option<String> {
    let store = MESSAGES.get_or_init(Default::default);
    let mut map = store.lock().ok()?;
    let message = map.get_mut(instance)?.pop_back();
    if let Some(queue) = map.get_mut(instance) {
        queue.clear();
    }
    message
}
