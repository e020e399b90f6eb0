//! Co-simulation of SSP 1.0 systems of FMUs (docs/cosim.md): the package
//! reader ([`SspPackage`]: `.ssd`, `.ssv`, the FMUs), the checked wiring
//! and orders ([`Plan`]) and the master ([`CoSimulation`]: Jacobi or
//! Gauss–Seidel at a fixed step, optional input extrapolation, unit
//! conversions), as a library call and behind `suspension cosim`.

pub mod engine;
pub mod observe;
pub mod package;
pub mod plan;
pub mod ssd;
pub mod ssv;
pub mod study;

pub use engine::{Algorithm, CoSimulation, CosimObserver, CosimOptions, DEFAULT_TOLERANCE};
pub use observe::{CsvObserver, SeriesObserver};
pub use package::SspPackage;
pub use plan::Plan;
