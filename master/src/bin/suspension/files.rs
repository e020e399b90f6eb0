//! Writing results: never over a file a command was given to read.

use std::path::Path;

use crate::CliResult;

/// Refuses `output` when it is one of the files the command reads.
pub fn refuse_input_overwrite(output: &Path, inputs: &[&Path]) -> CliResult<()> {
    let Ok(target) = output.canonicalize() else {
        // It does not exist yet: it cannot be an input.
        return Ok(());
    };
    for input in inputs {
        if input.canonicalize().is_ok_and(|i| i == target) {
            return Err(format!(
                "{}: the output would overwrite an input of this command; choose another file",
                output.display()
            )
            .into());
        }
    }
    Ok(())
}

/// A buffered writer to `path` (its directory created), or to standard output.
pub fn output_writer(path: Option<&Path>) -> CliResult<Box<dyn std::io::Write>> {
    Ok(match path {
        Some(path) => {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)
                    .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            }
            Box::new(std::io::BufWriter::new(
                std::fs::File::create(path)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?,
            ))
        }
        None => Box::new(std::io::BufWriter::new(std::io::stdout().lock())),
    })
}

/// Writes text to `path`, creating its directory.
pub fn write_text(path: &Path, text: &str) -> CliResult<()> {
    Ok(suspension_master::error::write_file(path, text.as_bytes())?)
}
