//! The suspension master as a library: load FMI 2.0 Co-Simulation FMUs
//! through the `fmi` crate and drive them.
//!
//! * [`importer`]: safe extraction, a tolerant model-description reader and
//!   [`Session`], one FMU instance with its own log;
//! * [`experiment`]: what to run (times, start values, input series) and
//!   [`run`], the one loop that steps an instance over an experiment into a
//!   [`Recorder`];
//! * [`designs`]: grids, Latin hypercubes and CSV designs, typed against the
//!   FMU; [`pool`]: the one worker pool, an instance per worker reused through
//!   `fmi2Reset`; [`sweep`]: metrics of many designs, chunks and merge;
//! * [`files`]: the one layer every command reads its inputs and opens its
//!   outputs through (regular files, bounded archives, whole XML documents,
//!   outputs never over inputs, printable names);
//! * [`optimize`]: the spring GA evaluated through the pool, with the library
//!   or through an FMU; [`package`]: builds the FMU archive;
//! * [`calibrate`]: the model fitted to bench records, with confidence
//!   intervals and what the records cannot determine.
//!
//! Nothing here is linked into the FMU library.

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod calibrate;
pub mod cosim;
pub mod designs;
pub mod error;
pub mod experiment;
pub mod files;
pub mod importer;
pub mod optimize;
pub mod package;
pub mod pool;
pub mod sweep;

pub use error::MasterError;
pub use experiment::{run, Experiment, InputSeries, Recorder, Series};
pub use importer::{Assignment, Fmu, Session, Value};
