//! Zip archives (FMUs, SSP packages): every entry's path, kind and declared
//! size checked before anything is written, and each entry cut at the size
//! it declares while it is written, so that an entry whose header lies
//! cannot fill the disk.

use std::io::{Read, Seek};
use std::path::Path;

use crate::files::text::quoted;

/// Limits on what an archive may unpack to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArchiveLimits {
    /// Largest description entry (`modelDescription.xml`, the `.ssd`) [bytes].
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

/// Checks every entry's path, kind and declared size against `limits`
/// before anything is written (`description` names the entry held to the
/// description limit).
pub fn check_entries<R: Read + Seek>(
    archive: &mut zip::ZipArchive<R>,
    limits: ArchiveLimits,
    description: &str,
) -> Result<(), String> {
    let mut total = 0u64;
    for i in 0..archive.len() {
        let entry = archive
            .by_index(i)
            .map_err(|e| format!("unreadable archive entry: {e}"))?;
        let name = quoted(entry.name());
        if entry.enclosed_name().is_none() || entry.name().starts_with('/') {
            return Err(format!(
                "refusing archive entry {name}: its path leaves the archive"
            ));
        }
        if entry.is_symlink() {
            return Err(format!(
                "refusing archive entry {name}: it is a symbolic link"
            ));
        }
        let size = entry.size();
        let cap = if entry.name() == description {
            limits.description
        } else {
            limits.entry
        };
        if size > cap {
            return Err(format!(
                "archive entry {name} unpacks to {size} bytes, more than the limit of {cap}"
            ));
        }
        if size > (1 << 20) && size > limits.ratio.saturating_mul(entry.compressed_size()) {
            return Err(format!(
                "archive entry {name} is compressed {}:1, more than the limit of {}:1",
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

/// Copies `entry` into `out`, refusing it the moment it yields more than it
/// declares (or than `cap`), and when it yields less.
fn copy_declared<W: std::io::Write>(
    entry: &mut zip::read::ZipFile<'_, impl Read>,
    out: &mut W,
    cap: u64,
) -> Result<u64, String> {
    let declared = entry.size();
    let name = quoted(entry.name());
    let bound = declared.min(cap);
    let copied = std::io::copy(&mut entry.take(bound + 1), out)
        .map_err(|e| format!("archive entry {name}: {e}"))?;
    if copied > declared {
        return Err(format!(
            "archive entry {name} unpacks to more than the {declared} bytes its header declares"
        ));
    }
    if copied > cap {
        return Err(format!(
            "archive entry {name} unpacks to more than the limit of {cap} bytes"
        ));
    }
    if copied < declared {
        return Err(format!(
            "archive entry {name} unpacks to {copied} bytes, fewer than the {declared} its header declares"
        ));
    }
    Ok(copied)
}

/// The text of the entry `name`, at most `limit` bytes and no more than it declares.
pub fn read_entry<R: Read + Seek>(
    archive: &mut zip::ZipArchive<R>,
    name: &str,
    limit: u64,
) -> Result<Option<String>, String> {
    let Ok(mut entry) = archive.by_name(name) else {
        return Ok(None);
    };
    let mut bytes = Vec::new();
    copy_declared(&mut entry, &mut bytes, limit)?;
    String::from_utf8(bytes).map(Some).map_err(|e| {
        format!(
            "{name} is not UTF-8 text (byte {})",
            e.utf8_error().valid_up_to()
        )
    })
}

/// Writes the checked entries into `dir`, each cut at its declared size and
/// the limits whatever it inflates to.
pub fn extract<R: Read + Seek>(
    archive: &mut zip::ZipArchive<R>,
    dir: &Path,
    limits: ArchiveLimits,
) -> Result<(), String> {
    let mut written = 0u64;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| e.to_string())?;
        let Some(relative) = entry.enclosed_name() else {
            return Err(format!("entry {} leaves the archive", quoted(entry.name())));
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
        let cap = limits.entry.min(limits.total.saturating_sub(written));
        written += copy_declared(&mut entry, &mut out, cap)?;
    }
    Ok(())
}
