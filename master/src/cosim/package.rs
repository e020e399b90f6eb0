//! Opens an SSP package: a `.ssp` archive (checked before anything is
//! extracted, like an FMU) or a folder holding `SystemStructure.ssd`; reads
//! the system, opens every component's FMU and reads the parameter sets.

use std::path::{Path, PathBuf};

use crate::cosim::ssd::SystemDescription;
use crate::cosim::ssv::ParameterSet;
use crate::files::{check_entries, extract, open_regular, quoted, read_text, ArchiveLimits};
use crate::{Fmu, MasterError};

/// The `.ssd` at the root of every package.
pub const SYSTEM_STRUCTURE: &str = "SystemStructure.ssd";

/// An opened package: the system, its FMUs (in component order) and the
/// folder they were read from.
pub struct SspPackage {
    /// The package as given.
    pub path: PathBuf,
    /// The system.
    pub system: SystemDescription,
    /// Each component's FMU, in the order of `system.components`.
    pub fmus: Vec<Fmu>,
    root: PathBuf,
    _extracted: Option<tempfile::TempDir>,
}

impl SspPackage {
    /// Opens `path`: a `.ssp` archive or a folder with `SystemStructure.ssd`.
    pub fn open(path: &Path) -> Result<SspPackage, MasterError> {
        let fail = |reason: String| MasterError::NotLoadable {
            path: path.to_path_buf(),
            reason,
        };
        let (root, extracted) = if std::fs::metadata(path).is_ok_and(|m| m.is_dir()) {
            (path.to_path_buf(), None)
        } else {
            let file = open_regular(path).map_err(fail)?;
            let mut archive = zip::ZipArchive::new(file)
                .map_err(|e| fail(format!("not an SSP package: not a zip archive ({e})")))?;
            let limits = ArchiveLimits::default();
            check_entries(&mut archive, limits, SYSTEM_STRUCTURE).map_err(fail)?;
            if archive.by_name(SYSTEM_STRUCTURE).is_err() {
                return Err(fail(format!(
                    "not an SSP package: it has no {SYSTEM_STRUCTURE} at its root"
                )));
            }
            let dir = tempfile::Builder::new()
                .prefix("suspension-ssp")
                .tempdir()
                .map_err(|e| fail(format!("cannot create a temporary directory: {e}")))?;
            extract(&mut archive, dir.path(), limits)
                .map_err(|e| fail(format!("cannot extract: {e}")))?;
            (dir.path().to_path_buf(), Some(dir))
        };
        let text = read_text(&root.join(SYSTEM_STRUCTURE), TEXT_LIMIT).map_err(fail)?;
        let system = SystemDescription::parse(&text)
            .map_err(|e| fail(format!("{SYSTEM_STRUCTURE}: {e}")))?;
        if system.components.is_empty() {
            return Err(fail(format!(
                "{SYSTEM_STRUCTURE}: the system has no components"
            )));
        }
        let mut fmus = Vec::with_capacity(system.components.len());
        for c in &system.components {
            let fmu_path = inside(&root, &c.source)
                .map_err(|e| fail(format!("component {}: {e}", quoted(&c.name))))?;
            fmus.push(
                Fmu::open(&fmu_path)
                    .map_err(|e| fail(format!("component {}: {e}", quoted(&c.name))))?,
            );
        }
        Ok(SspPackage {
            path: path.to_path_buf(),
            system,
            fmus,
            root,
            _extracted: extracted,
        })
    }

    /// Reads the parameter set at `source` (a path inside the package).
    pub fn parameter_set(&self, source: &str) -> Result<ParameterSet, MasterError> {
        let fail = |reason: String| MasterError::NotLoadable {
            path: self.path.clone(),
            reason: format!("parameter set {}: {reason}", quoted(source)),
        };
        let text =
            read_text(&inside(&self.root, source).map_err(fail)?, TEXT_LIMIT).map_err(fail)?;
        ParameterSet::parse(&text).map_err(fail)
    }
}

/// `relative` inside `root`: no absolute path, no `..`, and the file exists.
fn inside(root: &Path, relative: &str) -> Result<PathBuf, String> {
    let relative = relative.strip_prefix("./").unwrap_or(relative);
    let path = Path::new(relative);
    let escapes = path.is_absolute()
        || path
            .components()
            .any(|c| !matches!(c, std::path::Component::Normal(_)));
    if escapes || relative.contains("://") {
        return Err(format!(
            "{} is not a path inside the package",
            quoted(relative)
        ));
    }
    let full = root.join(path);
    if std::fs::symlink_metadata(&full).is_err() {
        return Err(format!("{} is not in the package", quoted(relative)));
    }
    Ok(full)
}

/// Largest .ssd or .ssv read.
const TEXT_LIMIT: u64 = 16 << 20;
