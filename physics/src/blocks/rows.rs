//! The rows the blocks' tables share, each group written once: parameters
//! from the physics parameter table (names, ranges, units, descriptions;
//! start values from the `paper` preset), the settings and inputs, the
//! spring and mode values, the compressor's outputs, the shell's motion and
//! outputs, and the Model Exchange states (crank rotation, square
//! integrals) with their rates.

use crate::blocks::table::{Causality, UnitDefinition, ValueType, Variability, Variable};
use crate::blocks::{Role, Setting};
use crate::model::choices::StartMode;
use crate::model::params::{Kind, Param, Parameters};

/// One row of a block whose own values are `V`.
pub type Row<V> = Variable<Role<V>>;

/// The units the variables of every block use.
pub const UNITS: &[UnitDefinition] = &[
    ("kg", [1, 0, 0, 0], &[("g", 1e3)]),
    ("kg.m2", [1, 2, 0, 0], &[("kg.cm2", 1e4)]),
    ("kg.m", [1, 1, 0, 0], &[("g.mm", 1e6)]),
    ("m", [0, 1, 0, 0], &[("mm", 1e3)]),
    ("s", [0, 0, 1, 0], &[("ms", 1e3)]),
    ("1/s", [0, 0, -1, 0], &[]),
    ("Hz", [0, 0, -1, 0], &[]),
    ("N", [1, 1, -2, 0], &[]),
    ("N.m", [1, 2, -2, 0], &[]),
    ("N/m", [1, 0, -2, 0], &[]),
    ("m/s", [0, 1, -1, 0], &[("mm/s", 1e3)]),
    ("m/s2", [0, 1, -2, 0], &[]),
    ("rad", [0, 0, 0, 1], &[("deg", 57.295_779_513_082_32)]),
    ("rad/s", [0, 0, -1, 1], &[]),
    ("rad/s2", [0, 0, -2, 1], &[]),
    ("Hz/s", [0, 0, -2, 0], &[]),
    ("m2/s3", [0, 2, -3, 0], &[]),
    ("N2.s", [2, 2, -3, 0], &[]),
    ("N2.m2.s", [2, 4, -3, 0], &[]),
    ("m2/s4", [0, 2, -4, 0], &[]),
    ("N2", [2, 2, -4, 0], &[]),
    ("N2.m2", [2, 4, -4, 0], &[]),
];

/// The units of [`UNITS`] that the variables of `table` use, in that order.
pub fn units_used<S>(table: &[Variable<S>]) -> Vec<UnitDefinition> {
    UNITS
        .iter()
        .filter(|(name, _, _)| table.iter().any(|v| v.unit == *name))
        .copied()
        .collect()
}

/// Largest magnitude of a shell-motion, load or speed-rate input, as
/// declared: a bound far beyond any physical value that keeps every output finite.
pub const INPUT_LIMIT: f64 = 1e9;

/// Largest |rms.startTime| [s], as its declared range.
pub const RMS_START_LIMIT: f64 = 1e9;

/// Model parameters that may change between steps.
pub fn is_tunable(param: Param) -> bool {
    use Param::*;
    matches!(
        param,
        MountArrangement
            | SpringMode
            | SpringWireDiameter
            | SpringCoilDiameter
            | SpringActiveCoils
            | SpringClosingIndex
            | SpringMaterial
            | SpringAxialRate
            | SpringLateralRate
            | SpringChartCoefficient
            | SpringLoadedLength
            | DampingModel
            | DampingBeta
            | DampingAlpha
            | GrommetKx
            | GrommetKy
            | GrommetKz
            | GrommetBeta
    )
}

fn value_type(kind: Kind) -> ValueType {
    match kind {
        Kind::Real => ValueType::Real,
        Kind::Integer => ValueType::Integer,
        Kind::Boolean => ValueType::Boolean,
        Kind::Enumeration(e) => ValueType::Enumeration(e),
    }
}

fn real<V>(
    name: &'static str,
    description: &'static str,
    (causality, variability): (Causality, Variability),
    unit: &'static str,
    display_unit: Option<&'static str>,
    role: Role<V>,
) -> Row<V> {
    Variable {
        name,
        description,
        value_type: ValueType::Real,
        causality,
        variability,
        unit,
        display_unit,
        range: None,
        start: None,
        role,
    }
}

const OUTPUT: (Causality, Variability) = (Causality::Output, Variability::Continuous);
const LOCAL: (Causality, Variability) = (Causality::Local, Variability::Continuous);
const CALCULATED: (Causality, Variability) = (Causality::CalculatedParameter, Variability::Tunable);

/// The independent variable.
pub fn time<V>() -> Row<V> {
    real(
        "time",
        "Simulation time",
        (Causality::Independent, Variability::Continuous),
        "s",
        None,
        Role::Time,
    )
}

/// The variable of a model parameter, starting at its value in `defaults`;
/// `crank.speed` is the crank-speed input.
pub fn parameter<V>(param: Param, defaults: &Parameters) -> Row<V> {
    let spec = param.spec();
    let (causality, variability, role) = if param == Param::CrankSpeed {
        (Causality::Input, Variability::Continuous, Role::CrankSpeed)
    } else if is_tunable(param) {
        (
            Causality::Parameter,
            Variability::Tunable,
            Role::Parameter(param),
        )
    } else {
        (
            Causality::Parameter,
            Variability::Fixed,
            Role::Parameter(param),
        )
    };
    let range = match spec.kind {
        Kind::Boolean => None,
        Kind::Real | Kind::Integer | Kind::Enumeration(_) => Some((spec.range.min, spec.range.max)),
    };
    Variable {
        name: spec.name,
        description: spec.description,
        value_type: value_type(spec.kind),
        causality,
        variability,
        unit: spec.unit,
        display_unit: spec.display_unit,
        range,
        start: Some(defaults[param]),
        role,
    }
}

/// The variables of the parameters that `keep`, in table order, starting at
/// their values in the `paper` preset.
pub fn parameters<V>(keep: impl Fn(Param) -> bool) -> Vec<Row<V>> {
    let defaults = crate::model::presets::paper();
    Param::ALL
        .iter()
        .filter(|p| keep(**p))
        .map(|p| parameter(*p, &defaults))
        .collect()
}

/// `start.mode`: rest or the periodic steady state of the start speed.
pub fn start_mode<V>() -> Row<V> {
    Variable {
        name: "start.mode",
        description: "Start at rest (1) or on the periodic steady state of the start speed (2)",
        value_type: ValueType::Enumeration(StartMode::ENUMERATION),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: "",
        display_unit: None,
        range: Some((
            StartMode::ENUMERATION.range().min,
            StartMode::ENUMERATION.range().max,
        )),
        start: Some(f64::from(StartMode::Periodic.value())),
        role: Role::Setting(Setting::StartMode),
    }
}

/// `rms.startTime`, described by what it averages.
pub fn rms_start_time<V>(description: &'static str) -> Row<V> {
    Variable {
        name: "rms.startTime",
        description,
        value_type: ValueType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: "s",
        display_unit: None,
        range: Some((-RMS_START_LIMIT, RMS_START_LIMIT)),
        start: Some(0.0),
        role: Role::Setting(Setting::RmsStartTime),
    }
}

/// The spring's derived values, each read by `role`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpringValue {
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
}

/// The spring's derived values `derived.spring.*`, read as `own(value)`.
#[rustfmt::skip]
pub fn spring_values<V>(own: fn(SpringValue) -> V) -> Vec<Row<V>> {
    use SpringValue as S;
    let row = |name, description, unit, display, value| real(name, description, CALCULATED, unit, display, Role::Value(own(value)));
    vec![
        row("derived.spring.K", "Axial rate K of one spring", "N/m", None, S::AxialRate),
        row("derived.spring.kLateral", "Lateral rate k' of one spring", "N/m", None, S::LateralRate),
        row("derived.spring.hs", "Spring length under the static load (0 when spring.mode = rates)", "m", Some("mm"), S::LoadedLength),
        row("derived.spring.L0", "Free length (0 unless spring.mode = design)", "m", Some("mm"), S::FreeLength),
        row("derived.spring.C", "Spring index D/d (0 unless spring.mode = design)", "", None, S::SpringIndex),
        row("derived.spring.safetyFactor", "Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)", "", None, S::SafetyFactor),
        row("derived.spring.bucklingMargin", "Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)", "", None, S::BucklingMargin),
        row("derived.spring.sag", "Static sag m g / (4 K)", "m", Some("mm"), S::StaticSag),
    ]
}

const MODE_NAMES: [&str; 12] = [
    "derived.mode.f1",
    "derived.mode.f2",
    "derived.mode.f3",
    "derived.mode.f4",
    "derived.mode.f5",
    "derived.mode.f6",
    "derived.mode.f7",
    "derived.mode.f8",
    "derived.mode.f9",
    "derived.mode.f10",
    "derived.mode.f11",
    "derived.mode.f12",
];

const MODE_DESCRIPTIONS: [&str; 11] = [
    "Lowest natural frequency",
    "Second natural frequency",
    "Third natural frequency",
    "Fourth natural frequency",
    "Fifth natural frequency",
    "Sixth natural frequency",
    "Seventh natural frequency",
    "Eighth natural frequency",
    "Ninth natural frequency",
    "Tenth natural frequency",
    "Eleventh natural frequency",
];

/// `derived.mode.f1` to `f<count>`: the natural frequencies, ascending
/// (`count` at most 12), read as `own(k)`.
pub fn mode_frequencies<V>(count: usize, own: fn(u8) -> V) -> Vec<Row<V>> {
    (0..count.min(MODE_NAMES.len()))
        .map(|k| {
            let description = if k + 1 == count {
                "Highest natural frequency"
            } else {
                MODE_DESCRIPTIONS[k]
            };
            real(
                MODE_NAMES[k],
                description,
                CALCULATED,
                "Hz",
                None,
                Role::Value(own(k as u8)),
            )
        })
        .collect()
}

/// The output groups of the compressor's rows, by their index in the block.
#[derive(Clone, Copy, Debug)]
pub struct CompressorGroups {
    /// The sensor acceleration (3 rows).
    pub sensor: u8,
    /// The CG acceleration (6 rows).
    pub cg_acceleration: u8,
    /// The load on the shell at B (6 rows).
    pub base: u8,
}

/// The compressor's outputs, from `sensor.ax` to `mount.excursion`: the
/// sensor and CG accelerations and the base load are output groups, the
/// CG motion the plant states from `first_state` (displacements) and
/// `first_velocity`, the RMS the first three square integrals.
#[rustfmt::skip]
pub fn compressor_outputs<V>(
    groups: CompressorGroups,
    first_state: u8,
    first_velocity: u8,
    excursion: V,
) -> Vec<Row<V>> {
    let g = groups;
    let out = |name, description, unit, display, role| real(name, description, OUTPUT, unit, display, role);
    let mm = Some("mm");
    let (q, v) = (first_state, first_velocity);
    vec![
        out("sensor.ax", "Sensor acceleration along X", "m/s2", None, Role::Output(g.sensor, 0)),
        out("sensor.ay", "Sensor acceleration along Y", "m/s2", None, Role::Output(g.sensor, 1)),
        out("sensor.az", "Sensor acceleration along Z", "m/s2", None, Role::Output(g.sensor, 2)),
        out("cg.ax", "CG acceleration along X", "m/s2", None, Role::Output(g.cg_acceleration, 0)),
        out("cg.ay", "CG acceleration along Y", "m/s2", None, Role::Output(g.cg_acceleration, 1)),
        out("cg.az", "CG acceleration along Z", "m/s2", None, Role::Output(g.cg_acceleration, 2)),
        out("cg.alphaX", "Angular acceleration about X", "rad/s2", None, Role::Output(g.cg_acceleration, 3)),
        out("cg.alphaY", "Angular acceleration about Y", "rad/s2", None, Role::Output(g.cg_acceleration, 4)),
        out("cg.alphaZ", "Angular acceleration about Z", "rad/s2", None, Role::Output(g.cg_acceleration, 5)),
        out("cg.x", "CG displacement along X from static equilibrium", "m", mm, Role::State(q)),
        out("cg.y", "CG displacement along Y from static equilibrium", "m", mm, Role::State(q + 1)),
        out("cg.z", "CG displacement along Z from static equilibrium", "m", mm, Role::State(q + 2)),
        out("cg.phi", "Rotation about X", "rad", Some("deg"), Role::State(q + 3)),
        out("cg.theta", "Rotation about Y", "rad", Some("deg"), Role::State(q + 4)),
        out("cg.psi", "Rotation about Z", "rad", Some("deg"), Role::State(q + 5)),
        out("cg.vx", "CG velocity along X", "m/s", Some("mm/s"), Role::State(v)),
        out("cg.vy", "CG velocity along Y", "m/s", Some("mm/s"), Role::State(v + 1)),
        out("cg.vz", "CG velocity along Z", "m/s", Some("mm/s"), Role::State(v + 2)),
        out("cg.omegaX", "Angular velocity about X", "rad/s", None, Role::State(v + 3)),
        out("cg.omegaY", "Angular velocity about Y", "rad/s", None, Role::State(v + 4)),
        out("cg.omegaZ", "Angular velocity about Z", "rad/s", None, Role::State(v + 5)),
        out("base.Fx", "Force on the shell through the springs along X", "N", None, Role::Output(g.base, 0)),
        out("base.Fy", "Force on the shell through the springs along Y", "N", None, Role::Output(g.base, 1)),
        out("base.Fz", "Force on the shell through the springs along Z", "N", None, Role::Output(g.base, 2)),
        out("base.Mx", "Moment on the shell about the base centre, X", "N.m", None, Role::Output(g.base, 3)),
        out("base.My", "Moment on the shell about the base centre, Y", "N.m", None, Role::Output(g.base, 4)),
        out("base.Mz", "Moment on the shell about the base centre, Z", "N.m", None, Role::Output(g.base, 5)),
        out("rms.x", "Time-average RMS of sensor.ax since rms.startTime, exact over each step", "m/s2", None, Role::Rms(0)),
        out("rms.y", "Time-average RMS of sensor.ay since rms.startTime, exact over each step", "m/s2", None, Role::Rms(1)),
        out("rms.z", "Time-average RMS of sensor.az since rms.startTime, exact over each step", "m/s2", None, Role::Rms(2)),
        out("rms.objective", "The paper's Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)", "m/s2", None, Role::CombinedRms(0, 3)),
        out("crank.angle", "Crank angle, in [0, 2 pi)", "rad", Some("deg"), Role::CrankAngle),
        out("mount.excursion", "Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)", "m", mm, Role::Value(excursion)),
    ]
}

/// Names, descriptions, units and display units of the shell motion at B.
#[rustfmt::skip]
const SHELL_MOTION: [(&str, &str, &str, Option<&str>); 12] = [
    ("shell.x", "Shell displacement at B along X", "m", Some("mm")),
    ("shell.y", "Shell displacement at B along Y", "m", Some("mm")),
    ("shell.z", "Shell displacement at B along Z", "m", Some("mm")),
    ("shell.phi", "Shell rotation about X", "rad", Some("deg")),
    ("shell.theta", "Shell rotation about Y", "rad", Some("deg")),
    ("shell.psi", "Shell rotation about Z", "rad", Some("deg")),
    ("shell.vx", "Shell velocity at B along X", "m/s", Some("mm/s")),
    ("shell.vy", "Shell velocity at B along Y", "m/s", Some("mm/s")),
    ("shell.vz", "Shell velocity at B along Z", "m/s", Some("mm/s")),
    ("shell.omegaX", "Shell angular velocity about X", "rad/s", None),
    ("shell.omegaY", "Shell angular velocity about Y", "rad/s", None),
    ("shell.omegaZ", "Shell angular velocity about Z", "rad/s", None),
];

#[rustfmt::skip]
const LOADS: [(&str, &str, &str); 6] = [
    ("load.Fx", "Force on the shell at B along X (connect base.Fx)", "N"),
    ("load.Fy", "Force on the shell at B along Y (connect base.Fy)", "N"),
    ("load.Fz", "Force on the shell at B along Z (connect base.Fz)", "N"),
    ("load.Mx", "Moment on the shell about B, X (connect base.Mx)", "N.m"),
    ("load.My", "Moment on the shell about B, Y (connect base.My)", "N.m"),
    ("load.Mz", "Moment on the shell about B, Z (connect base.Mz)", "N.m"),
];

fn input<V>(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    role: Role<V>,
) -> Row<V> {
    Variable {
        range: Some((-INPUT_LIMIT, INPUT_LIMIT)),
        start: Some(0.0),
        ..real(
            name,
            description,
            (Causality::Input, Variability::Continuous),
            unit,
            display_unit,
            role,
        )
    }
}

/// `crank.speedRate`, the crank's acceleration as the speed's rate.
pub fn crank_speed_rate_input<V>() -> Row<V> {
    input(
        "crank.speedRate",
        "Rate of crank.speed (connect the drive's crank.speedRate): the crank's angular \
         acceleration over 2 pi, which enters the piston and unbalance forces",
        "Hz/s",
        None,
        Role::CrankSpeedRate,
    )
}

/// The shell motion at B as the compressor's inputs `r_0 .. r_11` (start 0: the rigid shell).
pub fn shell_motion_inputs<V>() -> Vec<Row<V>> {
    SHELL_MOTION
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit, display))| {
            input(name, description, unit, *display, Role::Input(k as u8))
        })
        .collect()
}

/// The shell motion at B as outputs: the plant states from `first_state`
/// (displacements) and `first_velocity`.
pub fn shell_motion_outputs<V>(first_state: u8, first_velocity: u8) -> Vec<Row<V>> {
    SHELL_MOTION
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit, display))| {
            let k = k as u8;
            let role = if k < 6 {
                Role::State(first_state + k)
            } else {
                Role::State(first_velocity + k - 6)
            };
            real(name, description, OUTPUT, unit, *display, role)
        })
        .collect()
}

/// The load on the shell at B as the shell's inputs `r_0 .. r_5` (start 0).
pub fn load_inputs<V>() -> Vec<Row<V>> {
    LOADS
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit))| {
            input(name, description, unit, None, Role::Input(k as u8))
        })
        .collect()
}

/// The output groups of the shell's rows, by their index in the block.
#[derive(Clone, Copy, Debug)]
pub struct ShellGroups {
    /// The shell sensor acceleration (3 rows).
    pub sensor: u8,
    /// The load into the cabinet (6 rows).
    pub cabinet: u8,
}

/// The shell's outputs besides its motion: the shell sensor acceleration
/// and the load into the cabinet (output groups) and the cabinet's running
/// RMS (square integrals `first_square ..`).
#[rustfmt::skip]
pub fn shell_outputs<V>(groups: ShellGroups, first_square: u8) -> Vec<Row<V>> {
    let (g, c) = (groups, first_square);
    let out = |name, description, unit, role| real(name, description, OUTPUT, unit, None, role);
    vec![
        out("shellSensor.ax", "Shell sensor acceleration along X", "m/s2", Role::Output(g.sensor, 0)),
        out("shellSensor.ay", "Shell sensor acceleration along Y", "m/s2", Role::Output(g.sensor, 1)),
        out("shellSensor.az", "Shell sensor acceleration along Z", "m/s2", Role::Output(g.sensor, 2)),
        out("cabinet.Fx", "Force into the cabinet through the grommets along X", "N", Role::Output(g.cabinet, 0)),
        out("cabinet.Fy", "Force into the cabinet through the grommets along Y", "N", Role::Output(g.cabinet, 1)),
        out("cabinet.Fz", "Force into the cabinet through the grommets along Z", "N", Role::Output(g.cabinet, 2)),
        out("cabinet.Mx", "Moment into the cabinet about B's rest position, X", "N.m", Role::Output(g.cabinet, 3)),
        out("cabinet.My", "Moment into the cabinet about B's rest position, Y", "N.m", Role::Output(g.cabinet, 4)),
        out("cabinet.Mz", "Moment into the cabinet about B's rest position, Z", "N.m", Role::Output(g.cabinet, 5)),
        out("rms.cabinet.Fx", "Time-average RMS of cabinet.Fx since rms.startTime, exact over each step", "N", Role::Rms(c)),
        out("rms.cabinet.Fy", "Time-average RMS of cabinet.Fy since rms.startTime, exact over each step", "N", Role::Rms(c + 1)),
        out("rms.cabinet.Fz", "Time-average RMS of cabinet.Fz since rms.startTime, exact over each step", "N", Role::Rms(c + 2)),
        out("rms.cabinet.Mx", "Time-average RMS of cabinet.Mx since rms.startTime, exact over each step", "N.m", Role::Rms(c + 3)),
        out("rms.cabinet.My", "Time-average RMS of cabinet.My since rms.startTime, exact over each step", "N.m", Role::Rms(c + 4)),
        out("rms.cabinet.Mz", "Time-average RMS of cabinet.Mz since rms.startTime, exact over each step", "N.m", Role::Rms(c + 5)),
        out("rms.cabinet.F", "sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)", "N", Role::CombinedRms(c, 3)),
    ]
}

/// The shell's acceleration at B (an output group of 6 rows): the rates of
/// its velocity states.
#[rustfmt::skip]
pub fn shell_accelerations<V>(group: u8) -> Vec<Row<V>> {
    let out = |name, description, unit, row| real(name, description, OUTPUT, unit, None, Role::Output(group, row));
    vec![
        out("shell.ax", "Shell acceleration at B along X", "m/s2", 0),
        out("shell.ay", "Shell acceleration at B along Y", "m/s2", 1),
        out("shell.az", "Shell acceleration at B along Z", "m/s2", 2),
        out("shell.alphaX", "Shell angular acceleration about X", "rad/s2", 3),
        out("shell.alphaY", "Shell angular acceleration about Y", "rad/s2", 4),
        out("shell.alphaZ", "Shell angular acceleration about Z", "rad/s2", 5),
    ]
}

/// The crank's continuous state for Model Exchange and its rate.
pub fn crank_rotation<V>() -> Vec<Row<V>> {
    vec![
        real(
            "crank.rotation",
            "Crank angle turned since the start: the continuous state behind crank.angle \
             (which is it modulo 2 pi)",
            LOCAL,
            "rad",
            None,
            Role::CrankRotation,
        ),
        real(
            "der(crank.rotation)",
            "Rate of crank.rotation: 2 pi crank.speed",
            LOCAL,
            "rad/s",
            None,
            Role::CrankRotationRate,
        ),
    ]
}

/// The square integrals behind the running RMS (continuous states for
/// Model Exchange) named after what they square (`names[k]` with `unit[k]`,
/// the squared output's unit), then their rates.
pub fn square_integrals<V>(
    names: &'static [(&'static str, &'static str, &'static str, &'static str)],
) -> Vec<Row<V>> {
    let integrals = names.iter().enumerate().map(|(k, (name, _, unit, _))| {
        real(
            name,
            "Integral of the square of the output its name follows, since rms.startTime: the \
             continuous state behind the running RMS",
            LOCAL,
            unit,
            None,
            Role::SquareIntegral(k as u8),
        )
    });
    let rates = names
        .iter()
        .enumerate()
        .map(|(k, (_, rate, _, rate_unit))| {
            real(
                rate,
                "Rate of the square integral: the squared output after rms.startTime, 0 before",
                LOCAL,
                rate_unit,
                None,
                Role::SquareRate(k as u8),
            )
        });
    integrals.chain(rates).collect()
}

/// The square integrals of the compressor's sensor acceleration: names,
/// rate names, units of the integral and of its rate.
pub const SENSOR_SQUARES: [(&str, &str, &str, &str); 3] = [
    ("rms.integral.x", "der(rms.integral.x)", "m2/s3", "m2/s4"),
    ("rms.integral.y", "der(rms.integral.y)", "m2/s3", "m2/s4"),
    ("rms.integral.z", "der(rms.integral.z)", "m2/s3", "m2/s4"),
];

/// The square integrals of the cabinet load.
pub const CABINET_SQUARES: [(&str, &str, &str, &str); 6] = [
    (
        "rms.integral.cabinet.Fx",
        "der(rms.integral.cabinet.Fx)",
        "N2.s",
        "N2",
    ),
    (
        "rms.integral.cabinet.Fy",
        "der(rms.integral.cabinet.Fy)",
        "N2.s",
        "N2",
    ),
    (
        "rms.integral.cabinet.Fz",
        "der(rms.integral.cabinet.Fz)",
        "N2.s",
        "N2",
    ),
    (
        "rms.integral.cabinet.Mx",
        "der(rms.integral.cabinet.Mx)",
        "N2.m2.s",
        "N2.m2",
    ),
    (
        "rms.integral.cabinet.My",
        "der(rms.integral.cabinet.My)",
        "N2.m2.s",
        "N2.m2",
    ),
    (
        "rms.integral.cabinet.Mz",
        "der(rms.integral.cabinet.Mz)",
        "N2.m2.s",
        "N2.m2",
    ),
];

/// The compressor's and the cabinet's square integrals together (the
/// coupled system squares both).
pub const SENSOR_AND_CABINET_SQUARES: [(&str, &str, &str, &str); 9] = [
    SENSOR_SQUARES[0],
    SENSOR_SQUARES[1],
    SENSOR_SQUARES[2],
    CABINET_SQUARES[0],
    CABINET_SQUARES[1],
    CABINET_SQUARES[2],
    CABINET_SQUARES[3],
    CABINET_SQUARES[4],
    CABINET_SQUARES[5],
];

/// The drive's outputs, read as `own(k)`: the crank speed (`k` = 0) and its rate (1).
pub fn drive_outputs<V>(speed: V, rate: V) -> Vec<Row<V>> {
    vec![
        real(
            "crank.speed",
            "Crank speed of the thermostat cycle (connect to the compressor's crank.speed input)",
            OUTPUT,
            "Hz",
            None,
            Role::Value(speed),
        ),
        real(
            "crank.speedRate",
            "Time derivative of crank.speed (right-continuous at the switches; connect to the \
             compressor's crank.speedRate input)",
            OUTPUT,
            "Hz/s",
            None,
            Role::Value(rate),
        ),
    ]
}
