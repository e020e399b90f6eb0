//! The types of an FMU's variable table, shared by every model: a model's
//! table lists [`Variable`]s whose `source` says, in the model's own terms,
//! what each reads or writes. A variable's value reference is its index.
//!
//! Also compiled into `build.rs`, so it uses nothing but the parameter
//! table's enumeration type.

use compressor_physics::model::params::Enumeration;

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before or during the run.
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set by the importer at communication points.
    Input,
    /// Computed by the FMU.
    Output,
    /// Time.
    Independent,
}

impl Causality {
    /// The attribute value in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        }
    }
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation only.
    Fixed,
    /// Settable between steps, effective from the next step.
    Tunable,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The attribute value in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// An enumeration, read and written as `fmi2Integer`.
    Enumeration(&'static Enumeration),
}

/// The C type family of an `fmi2Get*` / `fmi2Set*` call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CallKind {
    /// `fmi2GetReal` / `fmi2SetReal`.
    Real,
    /// `fmi2GetInteger` / `fmi2SetInteger` (integers and enumerations).
    Integer,
    /// `fmi2GetBoolean` / `fmi2SetBoolean`.
    Boolean,
    /// `fmi2GetString` / `fmi2SetString` (no variable of these FMUs).
    String,
}

impl CallKind {
    /// The kind's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            CallKind::Real => "Real",
            CallKind::Integer => "Integer",
            CallKind::Boolean => "Boolean",
            CallKind::String => "String",
        }
    }
}

impl ValueType {
    /// Whether a call of `kind` reads or writes this type.
    pub fn accepts(self, kind: CallKind) -> bool {
        matches!(
            (self, kind),
            (ValueType::Real, CallKind::Real)
                | (
                    ValueType::Integer | ValueType::Enumeration(_),
                    CallKind::Integer
                )
                | (ValueType::Boolean, CallKind::Boolean)
        )
    }

    /// The type's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            ValueType::Real => "Real",
            ValueType::Integer => "Integer",
            ValueType::Boolean => "Boolean",
            ValueType::Enumeration(_) => "Enumeration (use fmi2GetInteger/fmi2SetInteger)",
        }
    }
}

/// One row of a model's table; its value reference is its index.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<S: 'static> {
    /// Structured name.
    pub name: &'static str,
    /// What it means.
    pub description: &'static str,
    /// FMI type.
    pub value_type: ValueType,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// SI unit, empty when dimensionless.
    pub unit: &'static str,
    /// Display unit, if any.
    pub display_unit: Option<&'static str>,
    /// Declared minimum and maximum.
    pub range: Option<(f64, f64)>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    /// What the value is in the model's terms.
    pub source: S,
    /// For an output: the inputs (by their sources) whose values at the same
    /// instant it depends on directly; empty for an output that depends on
    /// the state alone (`<ModelStructure>` writes `dependencies=""`).
    pub dependencies: &'static [S],
}

impl<S: 'static> Variable<S> {
    /// The row without its model-specific source and dependencies (for
    /// documentation; [`dependency_references`] resolves those).
    pub fn erased(&self) -> Variable<()> {
        Variable {
            name: self.name,
            description: self.description,
            value_type: self.value_type,
            causality: self.causality,
            variability: self.variability,
            unit: self.unit,
            display_unit: self.display_unit,
            range: self.range,
            start: self.start,
            source: (),
            dependencies: &[],
        }
    }
}

/// A unit: name, SI base-unit exponents (kg, m, s, rad), display units (name, factor).
pub type UnitDefinition = (&'static str, [i32; 4], &'static [(&'static str, f64)]);

/// The non-zero base-unit exponents of `unit` as `BaseUnit` attributes
/// (`kg`, `m`, `s`, `rad`): what FMI's and SSP's unit elements write.
pub fn base_unit_attributes(unit: &UnitDefinition) -> Vec<(&'static str, String)> {
    ["kg", "m", "s", "rad"]
        .into_iter()
        .zip(unit.1)
        .filter(|(_, exponent)| *exponent != 0)
        .map(|(key, exponent)| (key, exponent.to_string()))
        .collect()
}

/// Everything a model's `modelDescription.xml` is written from.
pub struct Interface<S: 'static> {
    /// Model identifier: the library's and the archive's name.
    pub identifier: &'static str,
    /// The `description` attribute.
    pub description: &'static str,
    /// The variables; a value reference is an index.
    pub variables: &'static [Variable<S>],
    /// The units the variables use.
    pub units: &'static [UnitDefinition],
    /// The enumeration types the variables use.
    pub enumerations: &'static [&'static Enumeration],
    /// What the co-simulation interface offers beyond what every model does.
    pub capabilities: Capabilities,
}

/// The `<CoSimulation>` flags and the default experiment that differ between models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capabilities {
    /// `canInterpolateInputs`: the inputs follow `fmi2SetRealInputDerivatives`.
    pub can_interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder`.
    pub max_output_derivative_order: u32,
    /// `DefaultExperiment stopTime` [s].
    pub stop_time: f64,
}

impl Capabilities {
    /// A model with inputs it interpolates, no output derivatives, a 1 s experiment.
    pub const INTERPOLATING: Capabilities = Capabilities {
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        stop_time: 1.0,
    };
}

/// Log categories of every model: name and description. The instance's
/// category switches are indexed in this order.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "errors: refused calls and values, failed steps",
    ),
    ("logStatusWarning", "warnings"),
    (
        "logCalls",
        "the name of every FMI call on an instance (debug)",
    ),
];

/// Value reference of the variable named `name` in `variables`.
pub fn value_reference_in<S: 'static>(variables: &[Variable<S>], name: &str) -> Option<u32> {
    variables
        .iter()
        .position(|v| v.name == name)
        .map(|i| i as u32)
}

/// The value references of the inputs that output `v` depends on directly,
/// ascending; an error names a dependency that is not an input of `variables`.
pub fn dependency_references<S: PartialEq + 'static>(
    variables: &[Variable<S>],
    v: &Variable<S>,
) -> Result<Vec<u32>, String> {
    let mut references = v
        .dependencies
        .iter()
        .map(|dependency| {
            variables
                .iter()
                .position(|w| w.causality == Causality::Input && w.source == *dependency)
                .map(|i| i as u32)
                .ok_or_else(|| format!("{} depends on an input that is not in the table", v.name))
        })
        .collect::<Result<Vec<u32>, String>>()?;
    references.sort_unstable();
    references.dedup();
    Ok(references)
}
