//! Every command's outputs go through the library's output layer
//! ([`Outputs`]): declared when the command starts, before any work, and
//! refused when one is an input, lies inside an input folder, repeats
//! another output or is not a regular file.

use std::path::Path;

use suspension_master::files::Outputs;

use crate::CliResult;

/// The output layer of a command that reads `inputs` (files or folders) and
/// writes `outputs` (the ones given), each checked now.
pub fn outputs(inputs: &[&Path], outputs: &[Option<&Path>]) -> CliResult<Outputs> {
    let mut layer = Outputs::reading(inputs);
    for path in outputs.iter().flatten() {
        layer.declare(path)?;
    }
    Ok(layer)
}

/// A buffered writer to `path` (its directory created), or to standard output.
pub fn output_writer(layer: &Outputs, path: Option<&Path>) -> CliResult<Box<dyn std::io::Write>> {
    Ok(match path {
        Some(path) => Box::new(layer.create(path)?),
        None => Box::new(std::io::BufWriter::new(std::io::stdout().lock())),
    })
}

/// Writes text to `path`, creating its directory.
pub fn write_text(layer: &Outputs, path: &Path, text: &str) -> CliResult<()> {
    Ok(layer.write(path, text.as_bytes())?)
}
