//! The rows the three variable tables share, each group written once:
//! parameters from the physics parameter table (names, ranges, units,
//! descriptions; start values from the `paper` preset), the settings, the
//! spring and mode values, the compressor's outputs, the shell motion (inputs
//! of the compressor, outputs of the shell and the coupled system), the loads
//! and the shell's outputs. Also compiled into `build.rs`.

use crate::fmi2::models::sources::{Derived, Input, Setting, Signal, Source};
use crate::fmi2::table::{self, Causality, UnitDefinition, ValueType, Variability};
use compressor_physics::model::choices::StartMode;
use compressor_physics::model::params::{Kind, Param, Parameters};

/// One row of a table; its value reference is its index.
pub type Variable = table::Variable<Source>;

/// The units the variables of every model use.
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
];

/// The unit of the drive's speed rate (only the drive's description lists it).
pub const SPEED_RATE_UNIT: UnitDefinition = ("Hz/s", [0, 0, -2, 0], &[]);

/// The units of [`UNITS`] and [`SPEED_RATE_UNIT`] that the variables of
/// `table` use, in that order.
pub fn units_used(table: &[Variable]) -> Vec<UnitDefinition> {
    UNITS
        .iter()
        .chain([&SPEED_RATE_UNIT])
        .filter(|(name, _, _)| table.iter().any(|v| v.unit == *name))
        .copied()
        .collect()
}

/// Largest magnitude of a shell-motion or load input, as declared: a bound
/// far beyond any physical value that keeps every output finite.
pub const INPUT_LIMIT: f64 = 1e9;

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

/// The independent variable.
pub fn time() -> Variable {
    Variable {
        name: "time",
        description: "Simulation time",
        value_type: ValueType::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        unit: "s",
        display_unit: None,
        range: None,
        start: None,
        source: Source::Time,
        dependencies: &[],
    }
}

/// The variable of a model parameter, starting at its value in `defaults`;
/// `crank.speed` is an input.
pub fn parameter(param: Param, defaults: &Parameters) -> Variable {
    let spec = param.spec();
    let (causality, variability) = if param == Param::CrankSpeed {
        (Causality::Input, Variability::Continuous)
    } else if is_tunable(param) {
        (Causality::Parameter, Variability::Tunable)
    } else {
        (Causality::Parameter, Variability::Fixed)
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
        source: Source::Parameter(param),
        dependencies: &[],
    }
}

/// The variables of the parameters that `keep`, in table order, starting at
/// their values in the `paper` preset.
pub fn parameters(keep: impl Fn(Param) -> bool) -> Vec<Variable> {
    let defaults = compressor_physics::model::presets::paper();
    Param::ALL
        .iter()
        .filter(|p| keep(**p))
        .map(|p| parameter(*p, &defaults))
        .collect()
}

/// `start.mode`: rest or the periodic steady state of the start speed.
pub fn start_mode() -> Variable {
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
        source: Source::Setting(Setting::StartMode),
        dependencies: &[],
    }
}

/// `rms.startTime`, described by what it averages.
pub fn rms_start_time(description: &'static str) -> Variable {
    Variable {
        name: "rms.startTime",
        description,
        value_type: ValueType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: "s",
        display_unit: None,
        range: Some((-1e9, 1e9)),
        start: Some(0.0),
        source: Source::Setting(Setting::RmsStartTime),
        dependencies: &[],
    }
}

fn derived(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    derived: Derived,
) -> Variable {
    Variable {
        name,
        description,
        value_type: ValueType::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Tunable,
        unit,
        display_unit,
        range: None,
        start: None,
        source: Source::Derived(derived),
        dependencies: &[],
    }
}

/// The spring's derived values `derived.spring.*`.
#[rustfmt::skip]
pub fn spring_values() -> Vec<Variable> {
    use Derived as D;
    vec![
        derived("derived.spring.K", "Axial rate K of one spring", "N/m", None, D::AxialRate),
        derived("derived.spring.kLateral", "Lateral rate k' of one spring", "N/m", None, D::LateralRate),
        derived("derived.spring.hs", "Spring length under the static load (0 when spring.mode = rates)", "m", Some("mm"), D::LoadedLength),
        derived("derived.spring.L0", "Free length (0 unless spring.mode = design)", "m", Some("mm"), D::FreeLength),
        derived("derived.spring.C", "Spring index D/d (0 unless spring.mode = design)", "", None, D::SpringIndex),
        derived("derived.spring.safetyFactor", "Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)", "", None, D::SafetyFactor),
        derived("derived.spring.bucklingMargin", "Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)", "", None, D::BucklingMargin),
        derived("derived.spring.sag", "Static sag m g / (4 K)", "m", Some("mm"), D::StaticSag),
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

/// `derived.mode.f1` to `f<count>`: the system's natural frequencies,
/// ascending (`count` at most 12).
pub fn mode_frequencies(count: usize) -> Vec<Variable> {
    (0..count.min(MODE_NAMES.len()))
        .map(|k| {
            let description = if k + 1 == count {
                "Highest natural frequency"
            } else {
                MODE_DESCRIPTIONS[k]
            };
            derived(
                MODE_NAMES[k],
                description,
                "Hz",
                None,
                Derived::NaturalFrequency(k as u8),
            )
        })
        .collect()
}

fn output(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    signal: Signal,
    dependencies: &'static [Source],
) -> Variable {
    Variable {
        name,
        description,
        value_type: ValueType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit,
        display_unit,
        range: None,
        start: None,
        source: Source::Signal(signal),
        dependencies,
    }
}

/// The compressor's outputs, from `sensor.ax` to `mount.excursion`: the
/// accelerations depend directly on the inputs `accelerations`, the load on
/// the shell `base.*` on `base`; the rest on the state alone.
#[rustfmt::skip]
pub fn compressor_outputs(
    accelerations: &'static [Source],
    base: &'static [Source],
) -> Vec<Variable> {
    use Signal as S;
    let (mm, acc) = (Some("mm"), accelerations);
    vec![
        output("sensor.ax", "Sensor acceleration along X", "m/s2", None, S::SensorAcceleration(0), acc),
        output("sensor.ay", "Sensor acceleration along Y", "m/s2", None, S::SensorAcceleration(1), acc),
        output("sensor.az", "Sensor acceleration along Z", "m/s2", None, S::SensorAcceleration(2), acc),
        output("cg.ax", "CG acceleration along X", "m/s2", None, S::CgAcceleration(0), acc),
        output("cg.ay", "CG acceleration along Y", "m/s2", None, S::CgAcceleration(1), acc),
        output("cg.az", "CG acceleration along Z", "m/s2", None, S::CgAcceleration(2), acc),
        output("cg.alphaX", "Angular acceleration about X", "rad/s2", None, S::CgAcceleration(3), acc),
        output("cg.alphaY", "Angular acceleration about Y", "rad/s2", None, S::CgAcceleration(4), acc),
        output("cg.alphaZ", "Angular acceleration about Z", "rad/s2", None, S::CgAcceleration(5), acc),
        output("cg.x", "CG displacement along X from static equilibrium", "m", mm, S::CgDisplacement(0), &[]),
        output("cg.y", "CG displacement along Y from static equilibrium", "m", mm, S::CgDisplacement(1), &[]),
        output("cg.z", "CG displacement along Z from static equilibrium", "m", mm, S::CgDisplacement(2), &[]),
        output("cg.phi", "Rotation about X", "rad", Some("deg"), S::CgDisplacement(3), &[]),
        output("cg.theta", "Rotation about Y", "rad", Some("deg"), S::CgDisplacement(4), &[]),
        output("cg.psi", "Rotation about Z", "rad", Some("deg"), S::CgDisplacement(5), &[]),
        output("cg.vx", "CG velocity along X", "m/s", Some("mm/s"), S::CgVelocity(0), &[]),
        output("cg.vy", "CG velocity along Y", "m/s", Some("mm/s"), S::CgVelocity(1), &[]),
        output("cg.vz", "CG velocity along Z", "m/s", Some("mm/s"), S::CgVelocity(2), &[]),
        output("cg.omegaX", "Angular velocity about X", "rad/s", None, S::CgVelocity(3), &[]),
        output("cg.omegaY", "Angular velocity about Y", "rad/s", None, S::CgVelocity(4), &[]),
        output("cg.omegaZ", "Angular velocity about Z", "rad/s", None, S::CgVelocity(5), &[]),
        output("base.Fx", "Force on the shell through the springs along X", "N", None, S::BaseLoad(0), base),
        output("base.Fy", "Force on the shell through the springs along Y", "N", None, S::BaseLoad(1), base),
        output("base.Fz", "Force on the shell through the springs along Z", "N", None, S::BaseLoad(2), base),
        output("base.Mx", "Moment on the shell about the base centre, X", "N.m", None, S::BaseLoad(3), base),
        output("base.My", "Moment on the shell about the base centre, Y", "N.m", None, S::BaseLoad(4), base),
        output("base.Mz", "Moment on the shell about the base centre, Z", "N.m", None, S::BaseLoad(5), base),
        output("rms.x", "Time-average RMS of sensor.ax since rms.startTime, exact over each step", "m/s2", None, S::Rms(0), &[]),
        output("rms.y", "Time-average RMS of sensor.ay since rms.startTime, exact over each step", "m/s2", None, S::Rms(1), &[]),
        output("rms.z", "Time-average RMS of sensor.az since rms.startTime, exact over each step", "m/s2", None, S::Rms(2), &[]),
        output("rms.objective", "The paper's Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)", "m/s2", None, S::Objective, &[]),
        output("crank.angle", "Crank angle, in [0, 2 pi)", "rad", Some("deg"), S::CrankAngle, &[]),
        output("mount.excursion", "Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)", "m", mm, S::MountExcursion, &[]),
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

fn input(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    source: Input,
) -> Variable {
    Variable {
        name,
        description,
        value_type: ValueType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit,
        display_unit,
        range: Some((-INPUT_LIMIT, INPUT_LIMIT)),
        start: Some(0.0),
        source: Source::Input(source),
        dependencies: &[],
    }
}

/// The shell motion at B as the compressor's inputs (start 0: the rigid shell).
pub fn shell_motion_inputs() -> Vec<Variable> {
    SHELL_MOTION
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit, display))| {
            input(
                name,
                description,
                unit,
                *display,
                Input::ShellMotion(k as u8),
            )
        })
        .collect()
}

/// The shell motion at B as outputs (states: no direct dependency).
pub fn shell_motion_outputs() -> Vec<Variable> {
    SHELL_MOTION
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit, display))| {
            output(
                name,
                description,
                unit,
                *display,
                Signal::ShellMotion(k as u8),
                &[],
            )
        })
        .collect()
}

/// The load on the shell at B as the shell's inputs (start 0).
pub fn load_inputs() -> Vec<Variable> {
    LOADS
        .iter()
        .enumerate()
        .map(|(k, (name, description, unit))| {
            input(name, description, unit, None, Input::Load(k as u8))
        })
        .collect()
}

/// The shell's outputs besides its motion: the shell sensor accelerations
/// (depending directly on the inputs `sensor`), the load into the cabinet
/// and its running RMS (on the state alone).
#[rustfmt::skip]
pub fn shell_outputs(sensor: &'static [Source]) -> Vec<Variable> {
    use Signal as S;
    vec![
        output("shellSensor.ax", "Shell sensor acceleration along X", "m/s2", None, S::ShellSensorAcceleration(0), sensor),
        output("shellSensor.ay", "Shell sensor acceleration along Y", "m/s2", None, S::ShellSensorAcceleration(1), sensor),
        output("shellSensor.az", "Shell sensor acceleration along Z", "m/s2", None, S::ShellSensorAcceleration(2), sensor),
        output("cabinet.Fx", "Force into the cabinet through the grommets along X", "N", None, S::Cabinet(0), &[]),
        output("cabinet.Fy", "Force into the cabinet through the grommets along Y", "N", None, S::Cabinet(1), &[]),
        output("cabinet.Fz", "Force into the cabinet through the grommets along Z", "N", None, S::Cabinet(2), &[]),
        output("cabinet.Mx", "Moment into the cabinet about B's rest position, X", "N.m", None, S::Cabinet(3), &[]),
        output("cabinet.My", "Moment into the cabinet about B's rest position, Y", "N.m", None, S::Cabinet(4), &[]),
        output("cabinet.Mz", "Moment into the cabinet about B's rest position, Z", "N.m", None, S::Cabinet(5), &[]),
        output("rms.cabinet.Fx", "Time-average RMS of cabinet.Fx since rms.startTime, exact over each step", "N", None, S::CabinetRms(0), &[]),
        output("rms.cabinet.Fy", "Time-average RMS of cabinet.Fy since rms.startTime, exact over each step", "N", None, S::CabinetRms(1), &[]),
        output("rms.cabinet.Fz", "Time-average RMS of cabinet.Fz since rms.startTime, exact over each step", "N", None, S::CabinetRms(2), &[]),
        output("rms.cabinet.Mx", "Time-average RMS of cabinet.Mx since rms.startTime, exact over each step", "N.m", None, S::CabinetRms(3), &[]),
        output("rms.cabinet.My", "Time-average RMS of cabinet.My since rms.startTime, exact over each step", "N.m", None, S::CabinetRms(4), &[]),
        output("rms.cabinet.Mz", "Time-average RMS of cabinet.Mz since rms.startTime, exact over each step", "N.m", None, S::CabinetRms(5), &[]),
        output("rms.cabinet.F", "sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)", "N", None, S::CabinetForceRms, &[]),
    ]
}

/// The drive's outputs: the crank speed and its rate, functions of time.
pub fn drive_outputs() -> Vec<Variable> {
    vec![
        output(
            "crank.speed",
            "Crank speed of the thermostat cycle (connect to the compressor's crank.speed input)",
            "Hz",
            None,
            Signal::CrankSpeed,
            &[],
        ),
        output(
            "crank.speedRate",
            "Time derivative of crank.speed (right-continuous at the switches)",
            "Hz/s",
            None,
            Signal::CrankSpeedRate,
            &[],
        ),
    ]
}

/// Value reference of the variable named `name` in `variables`, or an error
/// naming the closest variable.
pub fn lookup_in(variables: &[Variable], name: &str) -> Result<u32, String> {
    table::value_reference_in(variables, name).ok_or_else(|| {
        format!(
            "unknown variable '{name}'{}",
            compressor_physics::names::hint(name, variables.iter().map(|v| v.name))
        )
    })
}
