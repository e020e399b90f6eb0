//! The CompressorSuspension FMU's variable table: the one source of truth
//! for the value references it serves, the `modelDescription.xml` that
//! `build.rs` writes, its GUID, and its HTML documentation.
//!
//! Model parameters come from the physics parameter table
//! (`model::params::SPECS`) with their names, ranges, units and descriptions;
//! their start values are the `paper` preset. This file is also compiled into
//! `build.rs`, so it uses nothing but the parameter table and the presets.

use std::sync::LazyLock;

use crate::fmi2::table::{self, Interface};
pub use crate::fmi2::table::{Causality, UnitDefinition, ValueType, Variability};
use crate::model::choices::{StartMode, ENUMERATIONS};
use crate::model::params::{Kind, Param, Parameters};
use crate::model::presets;

/// FMU settings that are not model parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// Start at rest (1) or on the periodic steady state (2).
    StartMode,
    /// Time from which the running RMS accumulates [s].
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
    /// Natural frequency number k (0-based, ascending) [Hz].
    NaturalFrequency(u8),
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
    /// Force (0-2) [N] and moment (3-5) [N m] on the shell.
    BaseLoad(u8),
    /// Running RMS of the sensor acceleration along axis 0-2 [m/s2].
    Rms(u8),
    /// Running Eq. 17 objective [m/s2].
    Objective,
    /// Crank angle in [0, 2 pi) [rad].
    CrankAngle,
    /// Largest spring-top displacement from equilibrium [m].
    MountExcursion,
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
    /// An output signal.
    Signal(Signal),
}

/// One row of the table; its value reference is its index.
pub type Variable = table::Variable<Source>;

/// The FMU's model identifier (library and archive name).
pub const MODEL_IDENTIFIER: &str = "CompressorSuspension";

/// The units the variables use.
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

/// Model parameters that may change between steps.
fn is_tunable(param: Param) -> bool {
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

fn signal(
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    signal: Signal,
    feedthrough: bool,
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
        feedthrough,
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
        feedthrough: false,
    }
}

/// The last parameter whose variable follows `time` directly. Value
/// references are positions in the table and never move, so the variables of
/// parameters added to the table later are appended at its end.
const LAST_FIRST_RELEASE_PARAMETER: Param = Param::Gravity;

/// The variable of a model parameter, starting at its value in `defaults`.
fn parameter(param: Param, defaults: &Parameters) -> Variable {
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
        feedthrough: false,
    }
}

fn build_table() -> Vec<Variable> {
    let defaults: Parameters = presets::paper();
    let mut table = vec![Variable {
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
        feedthrough: false,
    }];
    let (first_release, added) = Param::ALL
        .iter()
        .partition::<Vec<Param>, _>(|p| **p <= LAST_FIRST_RELEASE_PARAMETER);
    table.extend(first_release.iter().map(|p| parameter(*p, &defaults)));
    table.push(Variable {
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
        feedthrough: false,
    });
    table.push(Variable {
        name: "rms.startTime",
        description: "Time from which rms.x, rms.y, rms.z and rms.objective average the squared acceleration",
        value_type: ValueType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: "s",
        display_unit: None,
        range: Some((-1e9, 1e9)),
        start: Some(0.0),
        source: Source::Setting(Setting::RmsStartTime),
        feedthrough: false,
    });
    use Derived as D;
    table.extend([
        derived("derived.spring.K", "Axial rate K of one spring", "N/m", None, D::AxialRate),
        derived("derived.spring.kLateral", "Lateral rate k' of one spring", "N/m", None, D::LateralRate),
        derived("derived.spring.hs", "Spring length under the static load (0 when spring.mode = rates)", "m", Some("mm"), D::LoadedLength),
        derived("derived.spring.L0", "Free length (0 unless spring.mode = design)", "m", Some("mm"), D::FreeLength),
        derived("derived.spring.C", "Spring index D/d (0 unless spring.mode = design)", "", None, D::SpringIndex),
        derived("derived.spring.safetyFactor", "Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)", "", None, D::SafetyFactor),
        derived("derived.spring.bucklingMargin", "Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)", "", None, D::BucklingMargin),
        derived("derived.spring.sag", "Static sag m g / (4 K)", "m", Some("mm"), D::StaticSag),
        derived("derived.mode.f1", "Lowest natural frequency", "Hz", None, D::NaturalFrequency(0)),
        derived("derived.mode.f2", "Second natural frequency", "Hz", None, D::NaturalFrequency(1)),
        derived("derived.mode.f3", "Third natural frequency", "Hz", None, D::NaturalFrequency(2)),
        derived("derived.mode.f4", "Fourth natural frequency", "Hz", None, D::NaturalFrequency(3)),
        derived("derived.mode.f5", "Fifth natural frequency", "Hz", None, D::NaturalFrequency(4)),
        derived("derived.mode.f6", "Highest natural frequency", "Hz", None, D::NaturalFrequency(5)),
    ]);
    use Signal as S;
    let mm = Some("mm");
    table.extend([
        signal(
            "sensor.ax",
            "Sensor acceleration along X",
            "m/s2",
            None,
            S::SensorAcceleration(0),
            true,
        ),
        signal(
            "sensor.ay",
            "Sensor acceleration along Y",
            "m/s2",
            None,
            S::SensorAcceleration(1),
            true,
        ),
        signal(
            "sensor.az",
            "Sensor acceleration along Z",
            "m/s2",
            None,
            S::SensorAcceleration(2),
            true,
        ),
        signal(
            "cg.ax",
            "CG acceleration along X",
            "m/s2",
            None,
            S::CgAcceleration(0),
            true,
        ),
        signal(
            "cg.ay",
            "CG acceleration along Y",
            "m/s2",
            None,
            S::CgAcceleration(1),
            true,
        ),
        signal(
            "cg.az",
            "CG acceleration along Z",
            "m/s2",
            None,
            S::CgAcceleration(2),
            true,
        ),
        signal(
            "cg.alphaX",
            "Angular acceleration about X",
            "rad/s2",
            None,
            S::CgAcceleration(3),
            true,
        ),
        signal(
            "cg.alphaY",
            "Angular acceleration about Y",
            "rad/s2",
            None,
            S::CgAcceleration(4),
            true,
        ),
        signal(
            "cg.alphaZ",
            "Angular acceleration about Z",
            "rad/s2",
            None,
            S::CgAcceleration(5),
            true,
        ),
        signal(
            "cg.x",
            "CG displacement along X from static equilibrium",
            "m",
            mm,
            S::CgDisplacement(0),
            false,
        ),
        signal(
            "cg.y",
            "CG displacement along Y from static equilibrium",
            "m",
            mm,
            S::CgDisplacement(1),
            false,
        ),
        signal(
            "cg.z",
            "CG displacement along Z from static equilibrium",
            "m",
            mm,
            S::CgDisplacement(2),
            false,
        ),
        signal(
            "cg.phi",
            "Rotation about X",
            "rad",
            Some("deg"),
            S::CgDisplacement(3),
            false,
        ),
        signal(
            "cg.theta",
            "Rotation about Y",
            "rad",
            Some("deg"),
            S::CgDisplacement(4),
            false,
        ),
        signal(
            "cg.psi",
            "Rotation about Z",
            "rad",
            Some("deg"),
            S::CgDisplacement(5),
            false,
        ),
        signal(
            "cg.vx",
            "CG velocity along X",
            "m/s",
            Some("mm/s"),
            S::CgVelocity(0),
            false,
        ),
        signal(
            "cg.vy",
            "CG velocity along Y",
            "m/s",
            Some("mm/s"),
            S::CgVelocity(1),
            false,
        ),
        signal(
            "cg.vz",
            "CG velocity along Z",
            "m/s",
            Some("mm/s"),
            S::CgVelocity(2),
            false,
        ),
        signal(
            "cg.omegaX",
            "Angular velocity about X",
            "rad/s",
            None,
            S::CgVelocity(3),
            false,
        ),
        signal(
            "cg.omegaY",
            "Angular velocity about Y",
            "rad/s",
            None,
            S::CgVelocity(4),
            false,
        ),
        signal(
            "cg.omegaZ",
            "Angular velocity about Z",
            "rad/s",
            None,
            S::CgVelocity(5),
            false,
        ),
        signal(
            "base.Fx",
            "Force on the shell through the springs along X",
            "N",
            None,
            S::BaseLoad(0),
            false,
        ),
        signal(
            "base.Fy",
            "Force on the shell through the springs along Y",
            "N",
            None,
            S::BaseLoad(1),
            false,
        ),
        signal(
            "base.Fz",
            "Force on the shell through the springs along Z",
            "N",
            None,
            S::BaseLoad(2),
            false,
        ),
        signal(
            "base.Mx",
            "Moment on the shell about the base centre, X",
            "N.m",
            None,
            S::BaseLoad(3),
            false,
        ),
        signal(
            "base.My",
            "Moment on the shell about the base centre, Y",
            "N.m",
            None,
            S::BaseLoad(4),
            false,
        ),
        signal(
            "base.Mz",
            "Moment on the shell about the base centre, Z",
            "N.m",
            None,
            S::BaseLoad(5),
            false,
        ),
        signal(
            "rms.x",
            "Time-average RMS of sensor.ax since rms.startTime, exact over each step",
            "m/s2",
            None,
            S::Rms(0),
            false,
        ),
        signal(
            "rms.y",
            "Time-average RMS of sensor.ay since rms.startTime, exact over each step",
            "m/s2",
            None,
            S::Rms(1),
            false,
        ),
        signal(
            "rms.z",
            "Time-average RMS of sensor.az since rms.startTime, exact over each step",
            "m/s2",
            None,
            S::Rms(2),
            false,
        ),
        signal(
            "rms.objective",
            "The paper's Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)",
            "m/s2",
            None,
            S::Objective,
            false,
        ),
        signal(
            "crank.angle",
            "Crank angle, in [0, 2 pi)",
            "rad",
            Some("deg"),
            S::CrankAngle,
            false,
        ),
        signal(
            "mount.excursion",
            "Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)",
            "m",
            mm,
            S::MountExcursion,
            false,
        ),
    ]);
    // New variables are appended: parameters added after the first release too.
    table.extend(added.iter().map(|p| parameter(*p, &defaults)));
    table
}

static TABLE: LazyLock<Vec<Variable>> = LazyLock::new(build_table);

/// The variable table; a variable's value reference is its index. Rows are
/// only ever appended, so that value references stay what importers saved
/// (`tests/value_references.rs` freezes them).
pub fn table() -> &'static [Variable] {
    &TABLE
}

/// The interface `build.rs` writes the model description from.
pub fn interface() -> Interface<Source> {
    Interface {
        identifier: MODEL_IDENTIFIER,
        description: "Hermetic refrigerator compressor on four helical springs: 6-DoF rigid body, \
             slider-crank and unbalance excitation, exact linear time integration",
        variables: table(),
        units: UNITS,
        enumerations: &ENUMERATIONS,
    }
}

/// Value reference of the variable named `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    table::value_reference_in(table(), name)
}

/// Value reference of the variable named `name`, or an error naming the
/// closest variable.
pub fn lookup(name: &str) -> Result<u32, String> {
    value_reference(name).ok_or_else(|| {
        format!(
            "unknown variable '{name}'{}",
            crate::names::hint(name, table().iter().map(|v| v.name))
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_enumeration_a_variable_uses_is_declared() {
        for v in table() {
            if let ValueType::Enumeration(e) = v.value_type {
                assert!(ENUMERATIONS.contains(&e), "{}: {}", v.name, e.type_name);
            }
        }
    }

    #[test]
    fn lookup_names_the_closest_variable() {
        assert_eq!(lookup("spring.K"), Ok(20));
        assert_eq!(
            lookup("sensor.aX").unwrap_err(),
            "unknown variable 'sensor.aX', did you mean 'sensor.ax'?"
        );
        assert_eq!(
            lookup("nothing.like.it").unwrap_err(),
            "unknown variable 'nothing.like.it'"
        );
    }
}
