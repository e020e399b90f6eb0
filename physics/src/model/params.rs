//! The model's parameters: one table of names, kinds, units, valid ranges and
//! descriptions, and a flat value set indexed by [`Param`].
//!
//! The same names are used by the presets, the command line, the FMU's
//! variables and the documentation. Values are stored as `f64`; integer,
//! boolean and enumeration parameters hold whole numbers.

use std::ops::Index;
use std::str::FromStr;

use crate::model::choices::{
    self, Arrangement, Choice, DampingModel, ExcitationType, Material, SpringMode,
};
use crate::model::error::ModelError;

pub use crate::model::choices::Enumeration;
pub use crate::model::range::Range;

/// How a parameter's value is interpreted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A real number in SI units.
    Real,
    /// A whole number.
    Integer,
    /// 0 (false) or 1 (true).
    Boolean,
    /// One of a list of named items; the value is the item's number.
    Enumeration(&'static Enumeration),
}

/// Everything known about one parameter.
#[derive(Debug)]
pub struct ParamSpec {
    /// Structured name, e.g. `spring.d`.
    pub name: &'static str,
    /// How the value is read.
    pub kind: Kind,
    /// SI unit (empty for dimensionless).
    pub unit: &'static str,
    /// Unit engineers prefer to read (for example `mm`), if different.
    pub display_unit: Option<&'static str>,
    /// Valid values.
    pub range: Range,
    /// What the parameter means.
    pub description: &'static str,
}

/// The model a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamGroup {
    /// The compressor on its springs (docs/model.md §2 to §10).
    Compressor,
    /// The shell on its grommets (docs/model.md §11.3).
    Shell,
    /// The drive's thermostat cycle (docs/model.md §12).
    Drive,
}

/// An upper bound for lengths and positions: 1 m is far beyond any compressor.
const METRE: f64 = 1.0;
/// The smallest mount distance, spring length or crank part: 1 mm.
const MILLIMETRE: f64 = 1.0e-3;
/// The shortest phase of the drive's cycle: 1 ms, a step at 1 kHz.
const MILLISECOND: f64 = 1.0e-3;

macro_rules! parameter_table {
    ($( $id:ident => $name:literal, $kind:expr, $unit:literal, $display:expr, $range:expr, $desc:literal; )*) => {
        /// A parameter of the model, an index into [`Parameters`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Param { $( #[doc = $desc] $id, )* }

        impl Param {
            /// All parameters, in table order.
            pub const ALL: &'static [Param] = &[ $( Param::$id, )* ];
        }

        /// The parameter table, in the order of [`Param::ALL`].
        pub static SPECS: &[ParamSpec] = &[ $( ParamSpec {
            name: $name,
            kind: $kind,
            unit: $unit,
            display_unit: $display,
            range: $range,
            description: $desc,
        }, )* ];
    };
}

parameter_table! {
    BodyMass => "body.mass", Kind::Real, "kg", None, Range::closed(1.0e-3, 1000.0),
        "Mass of the suspended compressor body";
    BodyIxx => "body.Ixx", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Moment of inertia about the X axis through the CG (I_phi)";
    BodyIyy => "body.Iyy", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Moment of inertia about the Y axis through the CG (I_theta)";
    BodyIzz => "body.Izz", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Moment of inertia about the Z axis through the CG (I_psi)";
    BodyIxy => "body.Ixy", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Product of inertia integral of x*y dm (the tensor holds -Ixy)";
    BodyIxz => "body.Ixz", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Product of inertia integral of x*z dm (the tensor holds -Ixz)";
    BodyIyz => "body.Iyz", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Product of inertia integral of y*z dm (the tensor holds -Iyz)";
    BodyCgHeight => "body.cgHeight", Kind::Real, "m", Some("mm"), Range::closed(0.0, METRE),
        "Height d of the CG above the spring tops";
    MountArrangement => "mount.arrangement", Kind::Enumeration(Arrangement::ENUMERATION), "", None,
        Arrangement::ENUMERATION.range(),
        "Spring arrangement: 0 explicit (mount.a, mount.b, mount.L), 1-4 the paper's symmetric layouts";
    MountA => "mount.a", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "X distance a from the CG to springs 1 and 2 (used when mount.arrangement = 0)";
    MountB => "mount.b", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "X distance b from the CG to springs 3 and 4 (used when mount.arrangement = 0)";
    MountL => "mount.L", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "Half distance L between the springs in Y (used when mount.arrangement = 0)";
    MountGravityStiffness => "mount.gravityStiffness", Kind::Boolean, "", None, Range::closed(0.0, 1.0),
        "Include the gravity preload geometric stiffness (K_phiphi, K_thetatheta minus m g d)";
    SpringMode => "spring.mode", Kind::Enumeration(SpringMode::ENUMERATION), "", None,
        SpringMode::ENUMERATION.range(),
        "How the spring rates are obtained: 1 design, 2 rates, 3 ratesFromLength";
    SpringWireDiameter => "spring.d", Kind::Real, "m", Some("mm"), Range::closed(0.8e-3, 2.0e-3),
        "Wire diameter d (Table 4: 0.8 to 2 mm)";
    SpringCoilDiameter => "spring.D", Kind::Real, "m", Some("mm"), Range::closed(8.0e-3, 20.0e-3),
        "Mean coil diameter D (Table 4: 8 to 20 mm)";
    SpringActiveCoils => "spring.Na", Kind::Integer, "", None, Range::closed(3.0, 15.0),
        "Number of active coils Na (Table 4: 3 to 15)";
    SpringClosingIndex => "spring.xi", Kind::Real, "", None, Range::closed(0.15, 20.0),
        "Closing index: fractional overrun to closure, F_solid = (1 + xi) m g (Table 4: 0.15 to 20)";
    SpringMaterial => "spring.material", Kind::Enumeration(Material::ENUMERATION), "", None,
        Material::ENUMERATION.range(),
        "Wire material: 1 music wire, 2 hard-drawn, 3 chrome-vanadium, 4 chrome-silicon";
    SpringAxialRate => "spring.K", Kind::Real, "N/m", None, Range::closed(1.0, 1.0e7),
        "Axial rate K of one spring (used in the rates modes)";
    SpringLateralRate => "spring.kLateral", Kind::Real, "N/m", None, Range::closed(1.0, 1.0e7),
        "Lateral rate k' of one spring (used in spring.mode = rates)";
    SpringChartCoefficient => "spring.C1", Kind::Real, "", None, Range::closed(0.1, 100.0),
        "Chart coefficient C1 of the lateral-rate formula (Harris and Crede; the paper: 1.25)";
    SpringLoadedLength => "spring.loadedLength", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "Spring length h_s under the static load (used in spring.mode = ratesFromLength)";
    DampingModel => "damping.model", Kind::Enumeration(DampingModel::ENUMERATION), "", None,
        DampingModel::ENUMERATION.range(),
        "Damping: 1 none, 2 mount dampers c = beta k, 3 Rayleigh C = alpha M + beta K_springs";
    DampingBeta => "damping.beta", Kind::Real, "s", Some("ms"), Range::closed(0.0, 1.0),
        "Stiffness-proportional damping coefficient beta";
    DampingAlpha => "damping.alpha", Kind::Real, "1/s", None, Range::closed(0.0, 1000.0),
        "Mass-proportional damping coefficient alpha (Rayleigh only)";
    ExcitationType => "excitation.type", Kind::Enumeration(ExcitationType::ENUMERATION), "", None,
        ExcitationType::ENUMERATION.range(),
        "Excitation: 1 crank (piston and unbalance), 2 quadrature test force";
    ExcitationAmplitude => "excitation.amplitude", Kind::Real, "N", None, Range::closed(0.0, 1.0e5),
        "Amplitude of each quadrature test force (the paper's Table 2: 20 N)";
    PistonMass => "piston.mass", Kind::Real, "kg", Some("g"), Range::closed(0.0, 100.0),
        "Reciprocating mass m_p (piston and small end of the rod)";
    CrankRadius => "crank.radius", Kind::Real, "m", Some("mm"), Range::closed(0.1 * MILLIMETRE, METRE),
        "Crank radius r";
    CrankRodLength => "crank.rodLength", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "Connecting-rod length l (must exceed the crank radius)";
    UnbalanceMoment => "unbalance.me", Kind::Real, "kg.m", None, Range::closed(0.0, 100.0),
        "Rotating unbalance m_u*epsilon, the counterweight at crank angle + pi";
    ForceHeight => "force.height", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Height l_z of the force point above the CG";
    SensorX => "sensor.x", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Accelerometer position x relative to the CG";
    SensorY => "sensor.y", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Accelerometer position y relative to the CG";
    SensorZ => "sensor.z", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Accelerometer position z relative to the CG";
    CrankSpeed => "crank.speed", Kind::Real, "Hz", None, Range::closed(0.0, 500.0),
        "Crank speed (rotations per second)";
    Gravity => "env.gravity", Kind::Real, "m/s2", None, Range::closed(0.0, 100.0),
        "Gravitational acceleration, for the static spring load m g";
    ShellMass => "shell.mass", Kind::Real, "kg", None, Range::closed(1.0e-3, 1000.0),
        "Mass m_s of the shell body on the grommets (shell, oil, stator parts not on the springs)";
    ShellCgX => "shell.cgX", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell CG position x relative to the base centre B";
    ShellCgY => "shell.cgY", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell CG position y relative to the base centre B";
    ShellCgZ => "shell.cgZ", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell CG position z relative to the base centre B";
    ShellIxx => "shell.Ixx", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Shell moment of inertia about the X axis through the shell CG";
    ShellIyy => "shell.Iyy", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Shell moment of inertia about the Y axis through the shell CG";
    ShellIzz => "shell.Izz", Kind::Real, "kg.m2", None, Range::closed(1.0e-9, 100.0),
        "Shell moment of inertia about the Z axis through the shell CG";
    ShellIxy => "shell.Ixy", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Shell product of inertia integral of x*y dm about its CG (the tensor holds -Ixy)";
    ShellIxz => "shell.Ixz", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Shell product of inertia integral of x*z dm about its CG (the tensor holds -Ixz)";
    ShellIyz => "shell.Iyz", Kind::Real, "kg.m2", None, Range::closed(-100.0, 100.0),
        "Shell product of inertia integral of y*z dm about its CG (the tensor holds -Iyz)";
    GrommetX => "grommet.x", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "X distance of the four grommets from B (grommets at (+-x, +-y, z))";
    GrommetY => "grommet.y", Kind::Real, "m", Some("mm"), Range::closed(MILLIMETRE, METRE),
        "Y distance of the four grommets from B";
    GrommetZ => "grommet.z", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Height z of the grommets relative to B (negative: below the spring tops)";
    GrommetKx => "grommet.kx", Kind::Real, "N/m", None, Range::closed(1.0, 1.0e9),
        "Rate of one grommet along X";
    GrommetKy => "grommet.ky", Kind::Real, "N/m", None, Range::closed(1.0, 1.0e9),
        "Rate of one grommet along Y";
    GrommetKz => "grommet.kz", Kind::Real, "N/m", None, Range::closed(1.0, 1.0e9),
        "Rate of one grommet along Z";
    GrommetBeta => "grommet.beta", Kind::Real, "s", Some("ms"), Range::closed(0.0, 1.0),
        "Stiffness-proportional grommet damping c_g = beta_g k_g (loss factor about 2 pi f beta_g)";
    ShellSensorX => "shellSensor.x", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell accelerometer position x relative to B";
    ShellSensorY => "shellSensor.y", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell accelerometer position y relative to B";
    ShellSensorZ => "shellSensor.z", Kind::Real, "m", Some("mm"), Range::closed(-METRE, METRE),
        "Shell accelerometer position z relative to B";
    DriveNominalSpeed => "drive.nominalSpeed", Kind::Real, "Hz", None, Range::closed(0.0, 500.0),
        "Crank speed the motor runs at while switched on";
    DriveRampTime => "drive.rampTime", Kind::Real, "s", Some("ms"), Range::closed(MILLISECOND, 60.0),
        "Duration of the linear start ramp from standstill to the nominal speed";
    DriveOnTime => "drive.onTime", Kind::Real, "s", None, Range::closed(MILLISECOND, 1.0e6),
        "Time from switch-on to switch-off in each thermostat cycle (start ramp included)";
    DriveOffTime => "drive.offTime", Kind::Real, "s", None, Range::closed(MILLISECOND, 1.0e6),
        "Time from switch-off to the next switch-on in each thermostat cycle";
    DriveCoastTimeConstant => "drive.coastTimeConstant", Kind::Real, "s", Some("ms"), Range::closed(MILLISECOND, 60.0),
        "Time constant of the exponential coast-down after switch-off";
    DriveCycles => "drive.cycles", Kind::Integer, "", None, Range::closed(1.0, 1.0e6),
        "Number of on/off cycles; after the last switch-off the crank coasts to rest";
}

impl Param {
    /// The parameter's table entry.
    pub fn spec(self) -> &'static ParamSpec {
        &SPECS[self as usize]
    }

    /// The parameter's structured name.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// Looks a parameter up by its exact structured name.
    pub fn from_name(name: &str) -> Option<Param> {
        Param::ALL.iter().copied().find(|p| p.name() == name)
    }

    /// Every structured name, in table order.
    pub fn names() -> impl Iterator<Item = &'static str> {
        Param::ALL.iter().map(|p| p.name())
    }

    /// Number of parameters.
    pub const COUNT: usize = Param::ALL.len();

    /// The model that reads the parameter.
    pub fn group(self) -> ParamGroup {
        if self >= Param::DriveNominalSpeed {
            ParamGroup::Drive
        } else if self >= Param::ShellMass {
            ParamGroup::Shell
        } else {
            ParamGroup::Compressor
        }
    }

    /// True for the parameters of the shell on its grommets (docs/model.md
    /// §11.3: `shell.*`, `grommet.*`, `shellSensor.*`), which the compressor
    /// on a rigid shell does not read.
    pub fn is_shell(self) -> bool {
        self.group() == ParamGroup::Shell
    }
}

impl FromStr for Param {
    type Err = ModelError;

    /// The parameter named `name`, or an error naming the closest one.
    fn from_str(name: &str) -> Result<Param, ModelError> {
        Param::from_name(name).ok_or_else(|| ModelError::unknown(name))
    }
}

impl ModelError {
    /// An out-of-range error for `param`, with its valid range and unit.
    pub fn out_of_range(param: Param, value: f64) -> Self {
        let spec = param.spec();
        ModelError::OutOfRange {
            name: spec.name,
            value,
            range: spec.range,
            unit: if spec.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", spec.unit)
            },
        }
    }

    /// An unknown-parameter error, with the closest parameter name as a hint.
    pub fn unknown(name: &str) -> Self {
        ModelError::UnknownParameter {
            name: name.to_string(),
            hint: crate::names::hint(name, Param::names()),
        }
    }
}

/// A complete set of parameter values, checked one by one on every write.
/// Serialised as the list of values in table order, checked when read back.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "Vec<f64>", into = "Vec<f64>")]
pub struct Parameters {
    values: [f64; Param::COUNT],
}

impl From<Parameters> for Vec<f64> {
    fn from(p: Parameters) -> Vec<f64> {
        p.values.to_vec()
    }
}

impl TryFrom<Vec<f64>> for Parameters {
    type Error = ModelError;

    fn try_from(values: Vec<f64>) -> Result<Parameters, ModelError> {
        if values.len() != Param::COUNT {
            return Err(ModelError::InvalidRequest(format!(
                "{} parameter values given, this model has {}",
                values.len(),
                Param::COUNT
            )));
        }
        let mut p = Parameters::unfilled();
        for (param, value) in Param::ALL.iter().zip(values) {
            p.set(*param, value)?;
        }
        Ok(p)
    }
}

impl Index<Param> for Parameters {
    type Output = f64;
    fn index(&self, param: Param) -> &f64 {
        &self.values[param as usize]
    }
}

impl Parameters {
    /// A value set to be filled by a preset: every enumeration holds its
    /// first item (so that the typed accessors always find an item), every
    /// other value is zero.
    pub(crate) fn unfilled() -> Self {
        let mut values = [0.0; Param::COUNT];
        for (value, param) in values.iter_mut().zip(Param::ALL) {
            if let Kind::Enumeration(choices) = param.spec().kind {
                *value = f64::from(choices.first);
            }
        }
        Parameters { values }
    }

    /// Sets one value after checking it against the parameter's kind and range.
    pub fn set(&mut self, param: Param, value: f64) -> Result<(), ModelError> {
        check_value(param, value)?;
        self.values[param as usize] = value;
        Ok(())
    }

    /// Sets a value given as text: a number, or an enumeration item's name.
    pub fn set_text(&mut self, param: Param, text: &str) -> Result<(), ModelError> {
        let value = parse_value(param, text)?;
        self.set(param, value)
    }

    /// Sets a value by structured name.
    pub fn set_named(&mut self, name: &str, value: f64) -> Result<(), ModelError> {
        self.set(name.parse()?, value)
    }

    /// Value as an integer (integer, boolean and enumeration parameters).
    pub fn integer(&self, param: Param) -> i32 {
        self[param] as i32
    }

    /// Value as a boolean.
    pub fn flag(&self, param: Param) -> bool {
        self[param] != 0.0
    }

    /// `mount.arrangement`.
    pub fn arrangement(&self) -> Arrangement {
        self.choice(Param::MountArrangement)
    }

    /// `spring.mode`.
    pub fn spring_mode(&self) -> SpringMode {
        self.choice(Param::SpringMode)
    }

    /// `spring.material`.
    pub fn material(&self) -> Material {
        self.choice(Param::SpringMaterial)
    }

    /// `damping.model`.
    pub fn damping_model(&self) -> DampingModel {
        self.choice(Param::DampingModel)
    }

    /// `excitation.type`.
    pub fn excitation_type(&self) -> ExcitationType {
        self.choice(Param::ExcitationType)
    }

    /// Sets `mount.arrangement`.
    pub fn set_arrangement(&mut self, arrangement: Arrangement) {
        self.set_choice(Param::MountArrangement, arrangement);
    }

    /// Sets `spring.mode`.
    pub fn set_spring_mode(&mut self, mode: SpringMode) {
        self.set_choice(Param::SpringMode, mode);
    }

    /// Sets `spring.material`.
    pub fn set_material(&mut self, material: Material) {
        self.set_choice(Param::SpringMaterial, material);
    }

    /// Sets `damping.model`.
    pub fn set_damping_model(&mut self, model: DampingModel) {
        self.set_choice(Param::DampingModel, model);
    }

    /// Sets `excitation.type`.
    pub fn set_excitation_type(&mut self, excitation: ExcitationType) {
        self.set_choice(Param::ExcitationType, excitation);
    }

    /// Writes an item: always valid, as the parameter's range is its
    /// enumeration's (`enumeration_bounds_match_ranges`).
    fn set_choice<C: Choice>(&mut self, param: Param, choice: C) {
        debug_assert_eq!(param.spec().kind, Kind::Enumeration(C::ENUMERATION));
        self.values[param as usize] = choice.into();
    }

    /// The item an enumeration parameter holds.
    fn choice<C: Choice>(&self, param: Param) -> C {
        debug_assert_eq!(param.spec().kind, Kind::Enumeration(C::ENUMERATION));
        match C::try_from(self.integer(param)) {
            Ok(choice) => choice,
            // Every constructor and every write is checked against the items.
            Err(e) => unreachable!("{e}: an unchecked value in {}", param.name()),
        }
    }

    /// All values, in table order.
    pub fn values(&self) -> &[f64; Param::COUNT] {
        &self.values
    }

    /// A value formatted for people: enumeration names, whole numbers.
    pub fn display(&self, param: Param) -> String {
        format_value(param, self[param])
    }

    /// Parameters that do not influence the model with the current choices of
    /// `mount.arrangement`, `spring.mode`, `damping.model` and `excitation.type`.
    pub fn unused(&self) -> Vec<Param> {
        use Param::*;
        let mut unused = Vec::new();
        if self.arrangement().geometry().is_some() {
            unused.extend([MountA, MountB, MountL]);
        }
        match self.spring_mode() {
            choices::SpringMode::Design => {
                unused.extend([SpringAxialRate, SpringLateralRate, SpringLoadedLength])
            }
            choices::SpringMode::Rates => unused.extend([
                SpringWireDiameter,
                SpringCoilDiameter,
                SpringActiveCoils,
                SpringClosingIndex,
                SpringMaterial,
                SpringChartCoefficient,
                SpringLoadedLength,
            ]),
            choices::SpringMode::RatesFromLength => unused.extend([
                SpringWireDiameter,
                SpringActiveCoils,
                SpringClosingIndex,
                SpringMaterial,
                SpringLateralRate,
            ]),
        }
        match self.damping_model() {
            choices::DampingModel::Undamped => unused.extend([DampingBeta, DampingAlpha]),
            choices::DampingModel::Mount => unused.push(DampingAlpha),
            choices::DampingModel::Rayleigh => {}
        }
        match self.excitation_type() {
            choices::ExcitationType::Crank => unused.push(ExcitationAmplitude),
            choices::ExcitationType::Quadrature => {
                unused.extend([PistonMass, CrankRadius, CrankRodLength, UnbalanceMoment])
            }
        }
        unused.sort();
        unused
    }
}

/// Checks one value against its parameter's kind and range.
pub fn check_value(param: Param, value: f64) -> Result<(), ModelError> {
    let spec = param.spec();
    if !value.is_finite() {
        return Err(ModelError::out_of_range(param, value));
    }
    match spec.kind {
        Kind::Real => {}
        Kind::Integer | Kind::Boolean => {
            if value.fract() != 0.0 {
                return Err(ModelError::NotWhole {
                    name: spec.name,
                    value,
                    range: spec.range,
                });
            }
        }
        Kind::Enumeration(choices) => {
            if value.fract() != 0.0 || choices.name_of(value as i32).is_none() {
                return Err(choices.not_a_choice(spec.name, &value.to_string()));
            }
        }
    }
    if !spec.range.contains(value) {
        return Err(ModelError::out_of_range(param, value));
    }
    Ok(())
}

/// Reads a value written by a person: a number (`true`/`false` for booleans,
/// an item name or number for enumerations).
pub fn parse_value(param: Param, text: &str) -> Result<f64, ModelError> {
    let text = text.trim();
    let spec = param.spec();
    match spec.kind {
        Kind::Enumeration(choices) => {
            if let Some(value) = choices.value_of(text) {
                return Ok(f64::from(value));
            }
        }
        Kind::Boolean => match text {
            "true" => return Ok(1.0),
            "false" => return Ok(0.0),
            _ => {}
        },
        Kind::Real | Kind::Integer => {}
    }
    text.parse::<f64>().map_err(|_| match spec.kind {
        Kind::Enumeration(choices) => choices.not_a_choice(spec.name, text),
        Kind::Real | Kind::Integer | Kind::Boolean => ModelError::NotANumber {
            name: spec.name,
            text: text.to_string(),
            range: spec.range,
        },
    })
}

/// Formats a value for people: item names for enumerations.
pub fn format_value(param: Param, value: f64) -> String {
    match param.spec().kind {
        Kind::Enumeration(choices) => choices
            .name_of(value as i32)
            .map_or_else(|| value.to_string(), str::to_string),
        Kind::Boolean => (value != 0.0).to_string(),
        Kind::Integer => format!("{}", value as i64),
        Kind::Real => format!("{value}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_order_matches_enum() {
        for (index, param) in Param::ALL.iter().enumerate() {
            assert_eq!(*param as usize, index);
            assert_eq!(Param::from_name(param.name()), Some(*param));
        }
    }

    #[test]
    fn each_group_is_named_by_its_prefixes() {
        for param in Param::ALL {
            let name = param.name();
            let prefixed = |prefixes: &[&str]| prefixes.iter().any(|p| name.starts_with(p));
            match param.group() {
                ParamGroup::Drive => assert!(prefixed(&["drive."]), "{name}"),
                ParamGroup::Shell => assert!(prefixed(&["shell", "grommet."]), "{name}"),
                ParamGroup::Compressor => {
                    assert!(!prefixed(&["drive.", "shell", "grommet."]), "{name}")
                }
            }
        }
    }

    #[test]
    fn shell_parameters_are_the_table_tail() {
        let shell: Vec<&str> = Param::ALL
            .iter()
            .filter(|p| p.is_shell())
            .map(|p| p.name())
            .collect();
        assert_eq!(shell.len(), 20);
        assert!(
            shell
                .iter()
                .all(|n| n.starts_with("shell") || n.starts_with("grommet.")),
            "{shell:?}"
        );
        assert!(!Param::Gravity.is_shell());
    }

    #[test]
    fn enumeration_bounds_match_ranges() {
        for spec in SPECS {
            if let Kind::Enumeration(choices) = spec.kind {
                assert_eq!(spec.range.min, f64::from(choices.first), "{}", spec.name);
                assert_eq!(spec.range.max, f64::from(choices.last()), "{}", spec.name);
            }
        }
    }

    #[test]
    fn rejects_out_of_range_nan_and_fractional_integers() {
        let mut p = Parameters::default();
        let err = p.set(Param::BodyMass, -1.0).unwrap_err().to_string();
        assert!(
            err.contains("body.mass") && err.contains("[0.001, 1000]"),
            "{err}"
        );
        assert!(p.set(Param::BodyMass, 0.0).is_err());
        assert!(p.set(Param::SpringWireDiameter, f64::NAN).is_err());
        let err = p
            .set(Param::SpringActiveCoils, 7.5)
            .unwrap_err()
            .to_string();
        assert!(err.contains("spring.Na") && err.contains("whole"), "{err}");
        let err = p
            .set_text(Param::SpringMaterial, "brass")
            .unwrap_err()
            .to_string();
        assert!(err.contains("chromeSilicon"), "{err}");
        assert_eq!(p[Param::BodyMass], 5.49, "a rejected value changes nothing");
    }

    #[test]
    fn typed_choices_read_and_write_the_numbers() {
        let mut p = Parameters::default();
        assert_eq!(p.spring_mode(), SpringMode::RatesFromLength);
        assert_eq!(p.arrangement(), Arrangement::Initial);
        p.set_material(Material::ChromeSilicon);
        p.set_arrangement(Arrangement::Explicit);
        p.set_damping_model(DampingModel::Rayleigh);
        assert_eq!(p[Param::SpringMaterial], 4.0);
        assert_eq!(p.display(Param::MountArrangement), "explicit");
        assert_eq!(p.damping_model(), DampingModel::Rayleigh);
        // Every value a typed setter writes passes the table's own check.
        for param in Param::ALL {
            check_value(*param, p[*param]).unwrap();
        }
        // A set still to be filled holds the first items.
        let unfilled = Parameters::unfilled();
        assert_eq!(unfilled.arrangement(), Arrangement::Explicit);
        assert_eq!(unfilled.excitation_type(), ExcitationType::Crank);
    }

    #[test]
    fn parameter_names_parse_with_a_hint() {
        assert_eq!("spring.Na".parse::<Param>(), Ok(Param::SpringActiveCoils));
        let err = "spring.NA ".parse::<Param>().unwrap_err().to_string();
        assert_eq!(
            err,
            "unknown parameter 'spring.NA ', did you mean 'spring.Na'?"
        );
    }

    #[test]
    fn parses_enumeration_names_and_numbers() {
        let mut p = Parameters::default();
        p.set_text(Param::SpringMaterial, "chromeSilicon").unwrap();
        assert_eq!(p.integer(Param::SpringMaterial), 4);
        p.set_text(Param::SpringMaterial, "1").unwrap();
        assert_eq!(p.display(Param::SpringMaterial), "musicWire");
    }
}
