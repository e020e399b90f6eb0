//! The physics of a compressor on four helical springs, its shell on grommets
//! and the coupled system (docs/model.md): no FMI here.

pub mod choices;
pub mod compressor;
pub mod conditioning;
pub mod coupled;
pub mod coupled_integrate;
pub mod cycle;
pub mod drive;
pub mod error;
pub mod excitation;
pub mod geometry;
mod groups;
pub mod integrate;
pub mod linear;
pub mod mass;
pub mod modes;
pub mod paper;
pub mod params;
pub mod presets;
pub mod range;
pub mod second_order;
pub mod shell;
pub mod shell_integrate;
pub mod simulate;
pub mod spectrum;
pub mod spring;
pub mod steady;

pub use choices::{Arrangement, DampingModel, ExcitationType, Material, SpringMode, StartMode};
pub use compressor::Compressor;
pub use coupled::Coupled;
pub use coupled_integrate::{CoupledIntegrator, CoupledOutputs, CoupledSquares, CoupledState};
pub use drive::{DriveCycle, DrivePhase, DrivePiece};
pub use error::ModelError;
pub use integrate::{Integrator, Outputs, ShellMotion, State};
pub use modes::{modes, Mode};
pub use params::{Param, ParamGroup, Parameters};
pub use second_order::SecondOrder;
pub use shell::Shell;
pub use shell_integrate::{ShellIntegrator, ShellLoad, ShellOutputs, ShellState};
pub use simulate::{simulate, Run, SpeedProfile};
pub use steady::{steady_rms, CoupledRms, CoupledSteady, PeriodicSolution, SteadyRms};
