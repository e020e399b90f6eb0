//! Loading FMI 2.0 Co-Simulation FMUs through the `fmi` crate, the way any
//! importer would: extraction that checks sizes, paths and links before it
//! writes, a tolerant model-description reader with readable errors, and
//! [`Session`]s that keep the FMU's log messages per instance.

pub mod description;
#[allow(unsafe_code)]
mod ffi;
mod lenient;
pub mod session;

use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, Weak};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

pub use description::{Causality, ModelInfo, ValueKind, Variability, VariableInfo};
pub use ffi::{missing_cs_functions, missing_fmi3_functions, EventInfo, Interface, LogMessage};
pub use session::{Assignment, Session, Value};

pub use crate::files::ArchiveLimits;
use crate::files::{archive, check_entries, extract, open_regular};
use crate::MasterError;

/// An FMU opened for simulation.
pub struct Fmu {
    /// Where it came from.
    pub path: PathBuf,
    /// Its model description as the master reads it.
    pub info: ModelInfo,
    /// The Co-Simulation model identifier (the library's name), or the
    /// Model Exchange one for an FMU without Co-Simulation.
    pub identifier: String,
    /// The `fmi` crate's import (owns the extraction directory), shared by
    /// every [`Fmu`] opened from the same file while one is open.
    pub import: Arc<Fmi2Import>,
}

impl Fmu {
    /// Opens, checks and extracts `path` with the default [`ArchiveLimits`].
    pub fn open(path: &Path) -> Result<Fmu, MasterError> {
        Fmu::open_with(path, ArchiveLimits::default())
    }

    /// Opens, checks and extracts `path`: nothing is written before every
    /// entry's path, kind and size has passed.
    pub fn open_with(path: &Path, limits: ArchiveLimits) -> Result<Fmu, MasterError> {
        let fail = |reason: String| MasterError::NotLoadable {
            path: path.to_path_buf(),
            reason,
        };
        let file = open_regular(path).map_err(fail)?;
        let key = file.metadata().ok().map(|m| FileKey::of(&m));
        let mut archive = zip::ZipArchive::new(file)
            .map_err(|e| fail(format!("not an FMU: not a zip archive ({e})")))?;
        check_entries(&mut archive, limits, "modelDescription.xml").map_err(fail)?;
        let xml = archive::read_entry(&mut archive, "modelDescription.xml", limits.description)
            .map_err(fail)?
            .ok_or_else(|| fail("not an FMU: it has no modelDescription.xml".to_string()))?;
        let info = ModelInfo::parse(&xml).map_err(fail)?;
        match info.fmi_version.as_str() {
            "2.0" => {}
            v if v.starts_with('1') => {
                return Err(fail(
                    "an FMI 1.0 FMU; only FMI 2.0 is supported".to_string(),
                ))
            }
            v if v.starts_with('3') => {
                return Err(fail(
                    "an FMI 3.0 FMU; only FMI 2.0 is supported".to_string(),
                ))
            }
            v => return Err(fail(format!("fmiVersion '{v}' is not 2.0"))),
        }
        let identifier = info
            .cs_identifier
            .clone()
            .or_else(|| info.me_identifier.clone())
            .ok_or_else(|| {
                fail("it declares neither Co-Simulation nor Model Exchange".to_string())
            })?;
        for id in [&info.cs_identifier, &info.me_identifier]
            .into_iter()
            .flatten()
        {
            let binary = format!("binaries/linux64/{id}.so");
            if archive.by_name(&binary).is_err() {
                return Err(fail(format!("no binary for linux64 ({binary})")));
            }
        }
        let patched = lenient::for_fmi_crate(&xml).map_err(fail)?;
        let import = match shared_extraction(key) {
            Some(import) => import,
            None => {
                let dir = tempfile::Builder::new()
                    .prefix("suspension-fmu")
                    .tempdir()
                    .map_err(|e| fail(format!("cannot create a temporary directory: {e}")))?;
                extract(&mut archive, dir.path(), limits)
                    .map_err(|e| fail(format!("cannot extract: {e}")))?;
                let import = Arc::new(
                    <Fmi2Import as FmiImport>::new(dir, &patched)
                        .map_err(|e| fail(format!("the fmi crate cannot read it: {e}")))?,
                );
                share_extraction(key, &import);
                import
            }
        };
        Ok(Fmu {
            path: path.to_path_buf(),
            info,
            identifier,
            import,
        })
    }

    /// The variable named `name`, or an error with the closest name.
    pub fn variable(&self, name: &str) -> Result<&VariableInfo, MasterError> {
        self.info.require(name)
    }

    /// The value reference of the variable named `name`.
    pub fn value_reference(&self, name: &str) -> Result<u32, MasterError> {
        self.variable(name).map(|v| v.value_reference)
    }
}

/// What identifies an FMU file's content while it is open: device, inode,
/// size and modification time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct FileKey {
    device: u64,
    inode: u64,
    size: u64,
    modified: (i64, i64),
}

impl FileKey {
    fn of(meta: &std::fs::Metadata) -> FileKey {
        FileKey {
            device: meta.dev(),
            inode: meta.ino(),
            size: meta.size(),
            modified: (meta.mtime(), meta.mtime_nsec()),
        }
    }
}

/// The extractions of the FMUs open now, by file: opening an FMU again
/// while it is open (a study, a sweep, a package that names one FMU twice)
/// neither inflates it again nor loads a second copy of its library, as
/// two sessions of one [`Fmu`] share it.
static EXTRACTIONS: Mutex<Vec<(FileKey, Weak<Fmi2Import>)>> = Mutex::new(Vec::new());

/// The extraction of the file `key` when an open [`Fmu`] holds it.
fn shared_extraction(key: Option<FileKey>) -> Option<Arc<Fmi2Import>> {
    let key = key?;
    let mut opened = EXTRACTIONS.lock().ok()?;
    opened.retain(|(_, import)| import.strong_count() > 0);
    opened
        .iter()
        .find(|(k, _)| *k == key)
        .and_then(|(_, import)| import.upgrade())
}

/// Offers `import`, extracted from the file `key`, to later opens.
fn share_extraction(key: Option<FileKey>, import: &Arc<Fmi2Import>) {
    if let (Some(key), Ok(mut opened)) = (key, EXTRACTIONS.lock()) {
        opened.push((key, Arc::downgrade(import)));
    }
}
