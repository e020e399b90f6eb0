//! Opening outputs: never over an input. An output is refused when it is
//! the same file as an input (compared by device and inode, so hard and
//! symbolic links are seen through), lies inside an input folder, repeats
//! another output of the same command, or exists and is not a regular file
//! (a FIFO would block the command, a device take what it was not meant to;
//! only the null device, which discards, is let through).

use std::fs::File;
use std::io::BufWriter;
use std::os::unix::fs::MetadataExt;
use std::path::{Component, Path, PathBuf};

use crate::files::input::kind_name;
use crate::files::text::printable;

/// A file's identity: device and inode.
type Identity = (u64, u64);

fn identity(path: &Path) -> Option<Identity> {
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

fn shown(path: &Path) -> String {
    printable(&path.display().to_string())
}

/// An input of a command: a file or a folder.
struct Input {
    path: PathBuf,
    identity: Identity,
    folder: bool,
}

/// The inputs of one command and the outputs it has declared.
pub struct Outputs {
    inputs: Vec<Input>,
    declared: Vec<(PathBuf, PathBuf)>,
    /// The regular files [`Outputs::create`] made, the only ones
    /// [`Outputs::discard`] removes.
    created: std::sync::Mutex<Vec<Identity>>,
}

impl Outputs {
    /// The layer for a command that reads `inputs` (files or folders; those
    /// that do not exist are nothing to protect).
    pub fn reading(inputs: &[&Path]) -> Outputs {
        let inputs = inputs
            .iter()
            .filter_map(|path| {
                let meta = std::fs::metadata(path).ok()?;
                Some(Input {
                    path: path.to_path_buf(),
                    identity: (meta.dev(), meta.ino()),
                    folder: meta.is_dir(),
                })
            })
            .collect();
        Outputs {
            inputs,
            declared: Vec::new(),
            created: std::sync::Mutex::new(Vec::new()),
        }
    }

    /// Declares `output`, refused when it repeats an output declared before
    /// or fails [`Outputs::check`].
    pub fn declare(&mut self, output: &Path) -> Result<(), String> {
        let location = self.check(output)?;
        if let Some((other, _)) = self.declared.iter().find(|(_, l)| *l == location) {
            return Err(format!(
                "{} is also this command's output {}: give each output its own file",
                shown(output),
                shown(other)
            ));
        }
        self.declared.push((output.to_path_buf(), location));
        Ok(())
    }

    /// Checks that `output` may be written: when it exists it is a regular
    /// file and no input; it lies inside no input folder. Returns where it lies.
    pub fn check(&self, output: &Path) -> Result<PathBuf, String> {
        if let Ok(meta) = std::fs::metadata(output) {
            if is_null_device(&meta) {
                return Ok(PathBuf::from(NULL_DEVICE));
            }
            if !meta.is_file() {
                return Err(format!(
                    "{} is {}, not a regular file: refusing to write it",
                    shown(output),
                    kind_name(meta.file_type())
                ));
            }
            let id = (meta.dev(), meta.ino());
            if let Some(input) = self.inputs.iter().find(|i| i.identity == id) {
                return Err(format!(
                    "{} is the same file as the input {}: the output would overwrite an input; \
                     choose another file",
                    shown(output),
                    shown(&input.path)
                ));
            }
        }
        let location = location(output)?;
        for folder in location.ancestors().skip(1) {
            let Some(id) = identity(folder) else {
                continue;
            };
            if let Some(input) = self.inputs.iter().find(|i| i.folder && i.identity == id) {
                return Err(format!(
                    "{} lies inside the input folder {}: writing there would change the \
                     input; choose a file outside it",
                    shown(output),
                    shown(&input.path)
                ));
            }
        }
        Ok(location)
    }

    /// Creates `output` (and its folder) after [`Outputs::check`], buffered.
    pub fn create(&self, output: &Path) -> Result<BufWriter<File>, String> {
        self.check(output)?;
        let file =
            create_regular(output).map_err(|e| format!("cannot write {}: {e}", shown(output)))?;
        if let Some(meta) = file.metadata().ok().filter(|m| m.is_file()) {
            if let Ok(mut created) = self.created.lock() {
                created.push((meta.dev(), meta.ino()));
            }
        }
        Ok(BufWriter::new(file))
    }

    /// Removes `output` when it is a regular file that [`Outputs::create`]
    /// made (a run cut short must not leave a file that looks like a
    /// result); the null device, a link or anyone else's file stays.
    pub fn discard(&self, output: &Path) {
        let Ok(meta) = std::fs::symlink_metadata(output) else {
            return;
        };
        let made = self
            .created
            .lock()
            .is_ok_and(|c| c.contains(&(meta.dev(), meta.ino())));
        if meta.is_file() && made {
            let _ = std::fs::remove_file(output);
        }
    }

    /// Writes `bytes` to `output` (and its folder) after [`Outputs::check`].
    pub fn write(&self, output: &Path, bytes: &[u8]) -> Result<(), String> {
        use std::io::Write;
        let mut file = self.create(output)?;
        file.write_all(bytes)
            .and_then(|()| file.flush())
            .map_err(|e| format!("cannot write {}: {e}", shown(output)))
    }
}

/// Creates or truncates `path` (its folder created) for writing without
/// blocking on it: a FIFO without a reader is refused rather than waited
/// on, and what was opened must be a regular file or the null device.
pub fn create_regular(path: &Path) -> std::io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let file = std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)?;
    let meta = file.metadata()?;
    if !(meta.is_file() || is_null_device(&meta)) {
        return Err(std::io::Error::other(format!(
            "it is {}, not a regular file",
            kind_name(meta.file_type())
        )));
    }
    Ok(file)
}

/// The device that discards what is written: the one special file an output may be.
const NULL_DEVICE: &str = "/dev/null";

/// Whether `meta` is the null device's.
fn is_null_device(meta: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    meta.file_type().is_char_device()
        && std::fs::metadata(NULL_DEVICE).is_ok_and(|null| null.rdev() == meta.rdev())
}

/// Where `path` lies: its nearest existing ancestor resolved (links and
/// `..` through it), the rest of it joined as written.
fn location(path: &Path) -> Result<PathBuf, String> {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .map_err(|e| format!("cannot resolve {}: {e}", shown(path)))?
            .join(path)
    };
    let mut rest = Vec::new();
    let mut base = absolute.as_path();
    loop {
        if let Ok(resolved) = base.canonicalize() {
            let mut location = resolved;
            for part in rest.iter().rev() {
                match part {
                    Component::ParentDir => {
                        location.pop();
                    }
                    Component::Normal(name) => location.push(name),
                    _ => {}
                }
            }
            return Ok(location);
        }
        match (base.parent(), base.components().next_back()) {
            (Some(parent), Some(last)) => {
                rest.push(last);
                base = parent;
            }
            _ => return Ok(absolute),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_input_is_never_an_output_through_any_link() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("system.ssp");
        std::fs::write(&input, b"zip").unwrap();
        let hard = dir.path().join("hard.csv");
        std::fs::hard_link(&input, &hard).unwrap();
        let soft = dir.path().join("soft.csv");
        std::os::unix::fs::symlink(&input, &soft).unwrap();
        let outputs = Outputs::reading(&[&input]);
        for path in [&input, &hard, &soft] {
            let err = outputs.check(path).unwrap_err();
            assert!(err.contains("is the same file as the input"), "{err}");
        }
        assert!(outputs.check(&dir.path().join("new/out.csv")).is_ok());
    }

    #[test]
    fn a_fifo_or_a_device_is_never_written_nor_waited_on() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("out.fmu");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        // No reader: refused at once instead of blocking.
        assert!(create_regular(&fifo).is_err());
        let err = create_regular(Path::new("/dev/zero")).unwrap_err();
        assert!(
            err.to_string().contains("a device, not a regular file"),
            "{err}"
        );
        assert!(create_regular(Path::new("/dev/null")).is_ok());
        let file = dir.path().join("new/folder/out.csv");
        assert!(create_regular(&file).is_ok() && file.is_file());
    }

    #[test]
    fn outputs_inside_an_input_folder_repeated_or_special_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let system = dir.path().join("system");
        std::fs::create_dir_all(system.join("resources")).unwrap();
        let mut outputs = Outputs::reading(&[&system]);
        let inside = system.join("resources/../out.csv");
        let err = outputs.check(&inside).unwrap_err();
        assert!(err.contains("lies inside the input folder"), "{err}");
        let err = outputs
            .check(&system.join("new/deeper/out.csv"))
            .unwrap_err();
        assert!(err.contains("lies inside the input folder"), "{err}");
        let out = dir.path().join("out.csv");
        outputs.declare(&out).unwrap();
        let again = dir.path().join("system/../out.csv");
        let err = outputs.declare(&again).unwrap_err();
        assert!(err.contains("is also this command's output"), "{err}");
        let err = outputs.check(Path::new("/dev/zero")).unwrap_err();
        assert!(err.contains("a device, not a regular file"), "{err}");
        assert!(outputs.check(Path::new("/dev/null")).is_ok());
        // Only what the layer created is discarded: never the null device.
        drop(outputs.create(Path::new("/dev/null")).unwrap());
        outputs.discard(Path::new("/dev/null"));
        assert!(std::fs::metadata("/dev/null").is_ok_and(|m| !m.is_file()));
        let made = dir.path().join("made.csv");
        drop(outputs.create(&made).unwrap());
        outputs.discard(&made);
        assert!(!made.exists());
        let err = outputs.check(dir.path()).unwrap_err();
        assert!(err.contains("a folder"), "{err}");
    }
}
