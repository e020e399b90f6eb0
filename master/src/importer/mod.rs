//! Loading FMI 2.0 Co-Simulation FMUs through the `fmi` crate, the way any
//! importer would: extraction that checks sizes, paths and links before it
//! writes, a tolerant model-description reader with readable errors, and
//! [`Session`]s that keep the FMU's log messages per instance.

pub mod description;
#[allow(unsafe_code)]
mod ffi;
mod lenient;
pub mod session;

use std::io::Read;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

pub use description::{Causality, ModelInfo, ValueKind, Variability, VariableInfo};
pub use ffi::{missing_cs_functions, EventInfo, Interface, LogMessage};
pub use session::{Assignment, Session, Value};

use crate::MasterError;

/// Limits on what an FMU archive may unpack to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArchiveLimits {
    /// Largest `modelDescription.xml` [bytes].
    pub description: u64,
    /// Largest single entry [bytes].
    pub entry: u64,
    /// Largest total of all entries [bytes].
    pub total: u64,
    /// Largest ratio of an entry's size to its compressed size, for entries above 1 MiB.
    pub ratio: u64,
}

impl Default for ArchiveLimits {
    /// 16 MiB description, 512 MiB entry, 1 GiB in all, 200:1 compression.
    fn default() -> Self {
        ArchiveLimits {
            description: 16 << 20,
            entry: 512 << 20,
            total: 1 << 30,
            ratio: 200,
        }
    }
}

/// An FMU opened for simulation.
pub struct Fmu {
    /// Where it came from.
    pub path: PathBuf,
    /// Its model description as the master reads it.
    pub info: ModelInfo,
    /// The Co-Simulation model identifier (the library's name), or the
    /// Model Exchange one for an FMU without Co-Simulation.
    pub identifier: String,
    /// The `fmi` crate's import (owns the extraction directory).
    pub import: Fmi2Import,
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
        let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot open: {e}")))?;
        let mut archive = zip::ZipArchive::new(file)
            .map_err(|e| fail(format!("not an FMU: not a zip archive ({e})")))?;
        check_entries(&mut archive, limits, "modelDescription.xml").map_err(fail)?;
        let xml = {
            let entry = archive
                .by_name("modelDescription.xml")
                .map_err(|_| fail("not an FMU: it has no modelDescription.xml".to_string()))?;
            let mut text = String::new();
            // Declared sizes can lie: never read past the limit.
            entry
                .take(limits.description + 1)
                .read_to_string(&mut text)
                .map_err(|e| fail(format!("modelDescription.xml is unreadable: {e}")))?;
            if text.len() as u64 > limits.description {
                return Err(fail(format!(
                    "modelDescription.xml is larger than the limit of {} bytes",
                    limits.description
                )));
            }
            text
        };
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
        let dir = tempfile::Builder::new()
            .prefix("suspension-fmu")
            .tempdir()
            .map_err(|e| fail(format!("cannot create a temporary directory: {e}")))?;
        extract(&mut archive, dir.path(), limits)
            .map_err(|e| fail(format!("cannot extract: {e}")))?;
        let patched = lenient::for_fmi_crate(&xml).map_err(fail)?;
        let import = <Fmi2Import as FmiImport>::new(dir, &patched)
            .map_err(|e| fail(format!("the fmi crate cannot read it: {e}")))?;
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

/// Checks every entry's path, kind and size against `limits` before anything
/// is written (`description` names the entry held to the description limit).
pub(crate) fn check_entries<R: Read + std::io::Seek>(
    archive: &mut zip::ZipArchive<R>,
    limits: ArchiveLimits,
    description: &str,
) -> Result<(), String> {
    let mut total = 0u64;
    for i in 0..archive.len() {
        let entry = archive
            .by_index(i)
            .map_err(|e| format!("unreadable archive entry: {e}"))?;
        let name = entry.name().to_string();
        if entry.enclosed_name().is_none() || name.starts_with('/') {
            return Err(format!(
                "refusing archive entry '{name}': its path leaves the archive"
            ));
        }
        if entry.is_symlink() {
            return Err(format!(
                "refusing archive entry '{name}': it is a symbolic link"
            ));
        }
        let size = entry.size();
        let cap = if name == description {
            limits.description
        } else {
            limits.entry
        };
        if size > cap {
            return Err(format!(
                "archive entry '{name}' unpacks to {size} bytes, more than the limit of {cap}"
            ));
        }
        if size > (1 << 20) && size > limits.ratio.saturating_mul(entry.compressed_size()) {
            return Err(format!(
                "archive entry '{name}' is compressed {}:1, more than the limit of {}:1",
                size / entry.compressed_size().max(1),
                limits.ratio
            ));
        }
        total = total.saturating_add(size);
        if total > limits.total {
            return Err(format!(
                "the archive unpacks to more than the limit of {} bytes",
                limits.total
            ));
        }
    }
    Ok(())
}

/// Writes the checked entries, each cut at its limit whatever its header says.
pub(crate) fn extract<R: Read + std::io::Seek>(
    archive: &mut zip::ZipArchive<R>,
    dir: &Path,
    limits: ArchiveLimits,
) -> Result<(), String> {
    let mut written = 0u64;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| e.to_string())?;
        let Some(relative) = entry.enclosed_name() else {
            return Err(format!("entry '{}' leaves the archive", entry.name()));
        };
        let target = dir.join(relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(|e| e.to_string())?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
        }
        let mut out = std::fs::File::create(&target).map_err(|e| e.to_string())?;
        let cap = limits.entry.min(limits.total - written);
        let copied = std::io::copy(&mut (&mut entry).take(cap + 1), &mut out)
            .map_err(|e| format!("{}: {e}", entry.name()))?;
        if copied > cap {
            return Err(format!(
                "entry '{}' unpacks to more than its header says",
                entry.name()
            ));
        }
        written += copied;
    }
    Ok(())
}
