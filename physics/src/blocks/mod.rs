//! The models as blocks: what each of the four FMUs of this project is, in
//! data. A block gives its variable table ([`table`]), and for the current
//! parameters its dynamics: a linear plant ([`LinearBlock`]: matrices,
//! forcing, output maps) or closed forms of time with their switching times
//! ([`ExplicitBlock`]), plus the few values only it knows (the spring's
//! derived values, the natural frequencies, the mount excursion).
//!
//! Everything an FMI interface adds (the state machine, stepping with input
//! ramps, the RMS integrals and their split at `rms.startTime`, Model
//! Exchange's state vector and events, caches, FMU states, the C functions)
//! is the FMU crate's generic layer, written once for every block. This
//! module knows no FMI function and writes no XML.

pub mod compressor_drive;
pub mod compressor_in_shell;
pub mod compressor_shell;
pub mod compressor_suspension;
pub mod plant;
pub mod rows;
pub mod structure;
pub mod table;
pub mod terminals;

use std::fmt::Debug;

use crate::model::params::{Param, Parameters};
use crate::model::ModelError;

pub use plant::{GroupSpec, LinearPlant, OutputGroup, StateSet};
pub use table::{
    Capabilities, Causality, Interface, UnitDefinition, ValueType, Variability, Variable,
};

/// FMU settings that are not physics parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// Start at rest (1) or on the periodic steady state (2).
    StartMode,
    /// Time from which the running RMS values accumulate [s].
    RmsStartTime,
}

/// What a variable of a block is, in the terms the generic FMI layer
/// serves; `V` is the block's own values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role<V> {
    /// The independent variable.
    Time,
    /// A physics parameter (fixed or tunable).
    Parameter(Param),
    /// An FMU setting.
    Setting(Setting),
    /// The crank-speed input [Hz] (held as the parameter `crank.speed`).
    CrankSpeed,
    /// The crank-speed rate input [Hz/s]: the crank's angular acceleration
    /// over 2 pi, which the piston and unbalance forces need.
    CrankSpeedRate,
    /// Plant input `r_k` (shell motion or load).
    Input(u8),
    /// Plant state `x_k` (displacements, then velocities).
    State(u8),
    /// The crank angle turned since the start [rad]: a continuous state.
    CrankRotation,
    /// Its rate, `2 pi crank.speed` [rad/s].
    CrankRotationRate,
    /// The crank angle in [0, 2 pi) [rad].
    CrankAngle,
    /// The integral of the squared output `k` since the RMS start: a
    /// continuous state.
    SquareIntegral(u8),
    /// Its rate: the squared output `k`, zero before the RMS start.
    SquareRate(u8),
    /// Row `r` of the linear output group `g`.
    Output(u8, u8),
    /// Time-average RMS of the squared output `k`.
    Rms(u8),
    /// Root sum of the squared RMS of outputs `first .. first + count`.
    CombinedRms(u8, u8),
    /// A value only the block knows.
    Value(V),
}

/// The classes of physics parameters, for the dependencies a block
/// declares (what an initial value or a derived value is computed from).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamClass {
    /// The compressor body: mass, inertia, CG height.
    Body,
    /// The spring arrangement.
    Mounts,
    /// The spring design and rates.
    Spring,
    /// The compressor's damping.
    Damping,
    /// Gravity (the static spring load, the optional geometric stiffness).
    Gravity,
    /// The crank forces: excitation type, piston, crank, unbalance, force point.
    Forcing,
    /// The compressor's sensor point.
    Sensor,
    /// The shell body and its grommets.
    Shell,
    /// The shell's sensor point.
    ShellSensor,
    /// The drive's cycle.
    Drive,
}

impl ParamClass {
    /// The class of `param` (`crank.speed` is an input and in none).
    pub fn of(param: Param) -> Option<ParamClass> {
        use Param::*;
        Some(match param {
            BodyMass | BodyIxx | BodyIyy | BodyIzz | BodyIxy | BodyIxz | BodyIyz | BodyCgHeight => {
                ParamClass::Body
            }
            MountArrangement | MountA | MountB | MountL | MountGravityStiffness => {
                ParamClass::Mounts
            }
            SpringMode
            | SpringWireDiameter
            | SpringCoilDiameter
            | SpringActiveCoils
            | SpringClosingIndex
            | SpringMaterial
            | SpringAxialRate
            | SpringLateralRate
            | SpringChartCoefficient
            | SpringLoadedLength => ParamClass::Spring,
            DampingModel | DampingBeta | DampingAlpha => ParamClass::Damping,
            Gravity => ParamClass::Gravity,
            ExcitationType | ExcitationAmplitude | PistonMass | CrankRadius | CrankRodLength
            | UnbalanceMoment | ForceHeight => ParamClass::Forcing,
            SensorX | SensorY | SensorZ => ParamClass::Sensor,
            ShellMass | ShellCgX | ShellCgY | ShellCgZ | ShellIxx | ShellIyy | ShellIzz
            | ShellIxy | ShellIxz | ShellIyz | GrommetX | GrommetY | GrommetZ | GrommetKx
            | GrommetKy | GrommetKz | GrommetBeta => ParamClass::Shell,
            ShellSensorX | ShellSensorY | ShellSensorZ => ParamClass::ShellSensor,
            DriveNominalSpeed
            | DriveRampTime
            | DriveOnTime
            | DriveOffTime
            | DriveCoastTimeConstant
            | DriveCycles => ParamClass::Drive,
            CrankSpeed => return None,
        })
    }
}

/// What a value depends on at one instant and at initialisation, for a
/// model description's structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueDependencies {
    /// The plant states it follows at any instant.
    pub states: StateSet,
    /// Whether it follows time explicitly.
    pub time: bool,
    /// The parameter classes it is computed from (calculated parameters).
    pub params: &'static [ParamClass],
}

/// A block: one model served as an FMU.
pub trait Block: Sized + 'static {
    /// The values only this block knows.
    type Value: Copy + PartialEq + Debug + 'static;
    /// Model identifier (library and archive name).
    const IDENTIFIER: &'static str;

    /// The block's interface: its variable table, units and capabilities.
    fn interface() -> &'static Interface<Role<Self::Value>>;

    /// Its ports, each a group of inputs and outputs that connect to one
    /// other block ([`terminals`]).
    const TERMINALS: &'static [terminals::Terminal];

    /// What the own value `value` depends on.
    fn value_dependencies(value: Self::Value) -> ValueDependencies;
}

/// A block whose dynamics are a linear plant of `N` states, `U` plant
/// inputs (from `R` raw inputs), `Y` square-integrated outputs.
pub trait LinearBlock<const N: usize, const U: usize, const Y: usize, const R: usize>:
    Block
{
    /// The assembled physics the plant is built from.
    type Model: Clone + 'static;

    /// The output groups, in the order of `Role::Output`; the rows of the
    /// first groups, in order, are the `Y` square-integrated outputs.
    const GROUPS: &'static [GroupSpec];
    /// The groups that are the rates of the velocity states: `(group, first
    /// velocity state)` (the plant's state is displacements, then velocities).
    const ACCELERATIONS: &'static [(u8, u8)];
    /// The parameter classes the plant's dynamics (its matrices and forcing)
    /// are computed from.
    const DYNAMICS: &'static [ParamClass];

    /// The plant for `params`, refused when they do not make a valid model.
    fn plant(params: &Parameters) -> Result<LinearPlant<Self::Model, N, U, Y, R>, ModelError>;

    /// The own value `value` at the plant state `x`.
    fn value(
        plant: &LinearPlant<Self::Model, N, U, Y, R>,
        value: Self::Value,
        x: &nalgebra::SVector<f64, N>,
    ) -> f64;

    /// Its change for a change `dx` of the plant state (zero for values of
    /// the parameters alone).
    fn value_tangent(
        plant: &LinearPlant<Self::Model, N, U, Y, R>,
        value: Self::Value,
        x: &nalgebra::SVector<f64, N>,
        dx: &nalgebra::SVector<f64, N>,
    ) -> f64;
}

/// A block whose outputs are closed forms of the time since the start,
/// piecewise smooth between switching times.
pub trait ExplicitBlock: Block {
    /// What the outputs are computed from for the current parameters.
    type Schedule: Clone + 'static;
    /// A smooth piece of the outputs between two switches (a discrete mode).
    type Piece: Copy + PartialEq + Debug + serde::Serialize + serde::de::DeserializeOwned + 'static;

    /// The schedule of `params`.
    fn schedule(params: &Parameters) -> Result<Self::Schedule, ModelError>;

    /// The piece that holds `s` [s] since the start.
    fn piece_at(schedule: &Self::Schedule, s: f64) -> Self::Piece;

    /// The value of `value` at `s` [s] since the start on `piece` (its
    /// closed form, also beyond the piece: a mode frozen between events).
    fn value(schedule: &Self::Schedule, value: Self::Value, s: f64, piece: Self::Piece) -> f64;

    /// Its time derivative of `order` (1 or 2) at `s` on `piece`.
    fn derivative(
        schedule: &Self::Schedule,
        value: Self::Value,
        s: f64,
        piece: Self::Piece,
        order: u32,
    ) -> f64;

    /// The first switching time after `s` (time events), if any.
    fn next_switch(schedule: &Self::Schedule, s: f64) -> Option<f64>;
}
