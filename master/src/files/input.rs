//! Reading input files: regular files only, read up to a bound.

use std::fs::{File, FileType};
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::Path;

use crate::files::text::printable;

/// Largest data file read whole (designs, chunk files, input series, FMUs
/// and libraries to package) [bytes].
pub const DATA_LIMIT: u64 = 1 << 30;

/// What a file type is, for messages.
pub(crate) fn kind_name(kind: FileType) -> &'static str {
    if kind.is_dir() {
        "a folder"
    } else if kind.is_fifo() {
        "a FIFO"
    } else if kind.is_socket() {
        "a socket"
    } else if kind.is_block_device() || kind.is_char_device() {
        "a device"
    } else if kind.is_symlink() {
        "a symbolic link"
    } else {
        "a regular file"
    }
}

/// Opens `path` for reading when it is a regular file (symbolic links
/// followed). It is opened without blocking and checked as opened, so a
/// FIFO, device, socket or folder is refused at once, whatever replaced
/// the file since it was named.
pub fn open_regular(path: &Path) -> Result<File, String> {
    let shown = printable(&path.display().to_string());
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| format!("cannot open {shown}: {e}"))?;
    let kind = file
        .metadata()
        .map_err(|e| format!("cannot read {shown}: {e}"))?
        .file_type();
    if !kind.is_file() {
        return Err(format!(
            "{shown} is {}, not a regular file: refusing to read it",
            kind_name(kind)
        ));
    }
    Ok(file)
}

/// The bytes of the regular file `path`, refused beyond `limit` bytes.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, String> {
    let file = open_regular(path)?;
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| {
            format!(
                "cannot read {}: {e}",
                printable(&path.display().to_string())
            )
        })?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "{} is larger than the limit of {limit} bytes",
            printable(&path.display().to_string())
        ));
    }
    Ok(bytes)
}

/// The UTF-8 text of the regular file `path`, refused beyond `limit` bytes.
pub fn read_text(path: &Path, limit: u64) -> Result<String, String> {
    String::from_utf8(read_bounded(path, limit)?).map_err(|e| {
        format!(
            "{} is not UTF-8 text (byte {})",
            printable(&path.display().to_string()),
            e.utf8_error().valid_up_to()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("SystemStructure.ssd");
        let status = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(status.success());
        let err = read_text(&fifo, 100).unwrap_err();
        assert!(err.contains("is a FIFO, not a regular file"), "{err}");
    }

    #[test]
    fn folders_and_devices_are_refused_and_sizes_bounded() {
        let dir = tempfile::tempdir().unwrap();
        assert!(read_text(dir.path(), 100).unwrap_err().contains("a folder"));
        assert!(read_text(Path::new("/dev/zero"), 100)
            .unwrap_err()
            .contains("a device"));
        let file = dir.path().join("big.ssv");
        std::fs::write(&file, vec![b'x'; 101]).unwrap();
        assert!(read_text(&file, 100)
            .unwrap_err()
            .contains("limit of 100 bytes"));
        assert_eq!(read_text(&file, 101).unwrap().len(), 101);
    }
}
