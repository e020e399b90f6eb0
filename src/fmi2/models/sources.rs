//! What the variables of this library's models read or write, in the
//! models' own terms: one vocabulary for the three tables, so that a row
//! such as `sensor.ax` or `cabinet.Fz` is written once and means the same in
//! every model that has it. Each binding serves the sources its own table
//! lists. Also compiled into `build.rs`.

use compressor_physics::model::params::Param;

/// FMU settings that are not model parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// Start at rest (1) or on the periodic steady state (2).
    StartMode,
    /// Time from which the running RMS values accumulate [s].
    RmsStartTime,
}

/// Values computed from the parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Derived {
    /// Axial rate K [N/m].
    AxialRate,
    /// Lateral rate k' [N/m].
    LateralRate,
    /// Loaded length h_s [m] (0 when spring.mode = rates).
    LoadedLength,
    /// Free length L0 [m] (0 unless spring.mode = design).
    FreeLength,
    /// Spring index C = D/d (0 unless design).
    SpringIndex,
    /// Static safety factor at solid (0 unless design).
    SafetyFactor,
    /// Buckling margin 1 - L0/L0_critical (0 unless design).
    BucklingMargin,
    /// Static sag m g / (4 K) [m].
    StaticSag,
    /// Natural frequency number k (0-based, ascending) of the model's system [Hz].
    NaturalFrequency(u8),
}

/// Inputs that are not model parameters (`crank.speed` is one:
/// [`Source::Parameter`] of [`Param::CrankSpeed`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Shell motion at B, 0-5 displacement [m, rad], 6-11 velocity [m/s, rad/s].
    ShellMotion(u8),
    /// Load on the shell at B, 0-2 force [N], 3-5 moment [N m].
    Load(u8),
}

/// Time-varying outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Sensor acceleration along axis 0-2 [m/s2].
    SensorAcceleration(u8),
    /// CG acceleration, coordinate 0-5 [m/s2, rad/s2].
    CgAcceleration(u8),
    /// CG displacement, coordinate 0-5 [m, rad].
    CgDisplacement(u8),
    /// CG velocity, coordinate 0-5 [m/s, rad/s].
    CgVelocity(u8),
    /// Force (0-2) [N] and moment (3-5) [N m] on the shell through the springs.
    BaseLoad(u8),
    /// Running RMS of the sensor acceleration along axis 0-2 [m/s2].
    Rms(u8),
    /// Running Eq. 17 objective [m/s2].
    Objective,
    /// Crank angle in [0, 2 pi) [rad].
    CrankAngle,
    /// Largest spring-top displacement from equilibrium [m].
    MountExcursion,
    /// Shell motion at B, 0-5 displacement, 6-11 velocity.
    ShellMotion(u8),
    /// Shell sensor acceleration along axis 0-2 [m/s2].
    ShellSensorAcceleration(u8),
    /// Force (0-2) [N] and moment about B's rest position (3-5) [N m] into the cabinet.
    Cabinet(u8),
    /// Running RMS of [`Signal::Cabinet`] component 0-5.
    CabinetRms(u8),
    /// Root sum of squares of the three cabinet force RMS values [N].
    CabinetForceRms,
    /// The drive's crank speed [Hz].
    CrankSpeed,
    /// Its rate [Hz/s].
    CrankSpeedRate,
}

/// What a variable reads or writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The independent variable.
    Time,
    /// A physics parameter (or the crank-speed input).
    Parameter(Param),
    /// An FMU setting.
    Setting(Setting),
    /// A calculated parameter.
    Derived(Derived),
    /// An input that is not a parameter.
    Input(Input),
    /// An output signal.
    Signal(Signal),
}

/// The crank-speed input.
pub const CRANK_SPEED: Source = Source::Parameter(Param::CrankSpeed);

/// The twelve shell-motion inputs, in table order.
pub const SHELL_MOTION: [Source; 12] = {
    let mut all = [Source::Time; 12];
    let mut k = 0;
    while k < 12 {
        all[k] = Source::Input(Input::ShellMotion(k as u8));
        k += 1;
    }
    all
};

/// The six load inputs, in table order.
pub const LOAD: [Source; 6] = {
    let mut all = [Source::Time; 6];
    let mut k = 0;
    while k < 6 {
        all[k] = Source::Input(Input::Load(k as u8));
        k += 1;
    }
    all
};

/// The crank speed and the twelve shell-motion inputs.
pub const CRANK_SPEED_AND_SHELL_MOTION: [Source; 13] = {
    let mut all = [CRANK_SPEED; 13];
    let mut k = 0;
    while k < 12 {
        all[k + 1] = SHELL_MOTION[k];
        k += 1;
    }
    all
};
