//! The one error type of the master library. Every message is one line that
//! names the value, the file or the FMU call at fault; none names a
//! command-line option. Text from files is printed with its control
//! characters escaped, so a name with a newline or an escape sequence
//! keeps the message one printable line.

use std::path::PathBuf;

use crate::files::{printable, quoted};

/// Why the master refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// The file is not an FMU this master can load.
    #[error("{}: {}", printable(&path.display().to_string()), printable(reason))]
    NotLoadable {
        /// The FMU file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A variable name, kind or value the FMU does not accept.
    #[error("{}", printable(.0))]
    Variable(String),
    /// An FMU call failed; the message is the FMU's own where it logged one.
    #[error("{}", printable(message))]
    Fmu {
        /// The instance name.
        instance: String,
        /// The function that failed.
        call: &'static str,
        /// The FMU's last logged message, or the status.
        message: String,
    },
    /// A component of a co-simulated system failed or refused a call.
    #[error("component {}: {source}", quoted(component))]
    Component {
        /// The component's name in the system.
        component: String,
        /// What went wrong, with the FMU's own message.
        source: Box<MasterError>,
    },
    /// An experiment that cannot run (times, steps).
    #[error("{}", printable(.0))]
    Experiment(String),
    /// Designs that cannot be generated or read.
    #[error("{}", printable(.0))]
    Designs(String),
    /// Chunk files that do not merge into one sweep.
    #[error("{}", printable(.0))]
    Merge(String),
    /// An input file that cannot be read.
    #[error("{}: {}", printable(&path.display().to_string()), printable(reason))]
    Input {
        /// The file.
        path: PathBuf,
        /// What is wrong, with the line where known.
        reason: String,
    },
    /// A file that cannot be written.
    #[error("cannot write {}: {source}", printable(&path.display().to_string()))]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// The physics library refused a parameter set.
    #[error(transparent)]
    Model(#[from] compressor_physics::model::ModelError),
    /// The optimisation problem is ill-posed.
    #[error(transparent)]
    Problem(#[from] compressor_physics::optimize::spring::ProblemError),
}

impl MasterError {
    /// An input-file error.
    pub fn input(path: impl Into<PathBuf>, reason: impl Into<String>) -> MasterError {
        MasterError::Input {
            path: path.into(),
            reason: reason.into(),
        }
    }
}

/// Writes `bytes` to `path`, creating its directory; only a regular file
/// (or the null device) is written, a FIFO never waited on.
pub fn write_file(path: &std::path::Path, bytes: &[u8]) -> Result<(), MasterError> {
    use std::io::Write;
    let fail = |source| MasterError::Write {
        path: path.to_path_buf(),
        source,
    };
    crate::files::create_regular(path)
        .and_then(|mut file| file.write_all(bytes))
        .map_err(fail)
}
