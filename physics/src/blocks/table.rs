//! The vocabulary of a block's variable table, in the terms of the
//! block-diagram standards that import it (FMI, SSP): causality,
//! variability, value types, units. A block's table lists [`Variable`]s
//! whose `role` says what each one is; a variable's value reference is its
//! index.

use crate::model::params::Enumeration;

/// Causality: who sets the variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before or during the run.
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set by the importer at communication points or at any time.
    Input,
    /// Computed by the model.
    Output,
    /// Computed by the model and not meant for connection (a continuous
    /// state or a state derivative that is no output).
    Local,
    /// Time.
    Independent,
}

impl Causality {
    /// The attribute value in a model description.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// Variability: when the value may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation only.
    Fixed,
    /// Settable between steps or at events, effective from then on.
    Tunable,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The attribute value in a model description.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

/// Type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    /// A real number.
    Real,
    /// A whole number.
    Integer,
    /// True or false (1 or 0).
    Boolean,
    /// An enumeration, read and written as a whole number.
    Enumeration(&'static Enumeration),
}

impl ValueType {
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

/// One row of a block's table; its value reference is its index.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<S: 'static> {
    /// Structured name.
    pub name: &'static str,
    /// What it means.
    pub description: &'static str,
    /// Type.
    pub value_type: ValueType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// SI unit, empty when dimensionless.
    pub unit: &'static str,
    /// Display unit, if any.
    pub display_unit: Option<&'static str>,
    /// Declared minimum and maximum.
    pub range: Option<(f64, f64)>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    /// What the variable is in the block's terms.
    pub role: S,
}

impl<S: 'static> Variable<S> {
    /// The row without its block-specific role (for documentation).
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
            role: (),
        }
    }

    /// `initial`, written out explicitly: parameters are exact, everything
    /// the model computes is calculated; inputs and time have none.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::CalculatedParameter | Causality::Output | Causality::Local => {
                Some("calculated")
            }
            Causality::Input | Causality::Independent => None,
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

/// What a block's interface offers beyond what every block does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capabilities {
    /// The real inputs follow a first time derivative over a Co-Simulation step.
    pub can_interpolate_inputs: bool,
    /// Highest order of output derivative served in Co-Simulation.
    pub max_output_derivative_order: u32,
    /// Default experiment stop time [s].
    pub stop_time: f64,
}

impl Capabilities {
    /// Inputs it interpolates, no output derivatives, a 1 s experiment.
    pub const INTERPOLATING: Capabilities = Capabilities {
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        stop_time: 1.0,
    };
}

/// Everything a block's model description is written from.
pub struct Interface<S: 'static> {
    /// Model identifier: the library's and the archive's name.
    pub identifier: &'static str,
    /// What the block is.
    pub description: &'static str,
    /// The variables; a value reference is an index.
    pub variables: Vec<Variable<S>>,
    /// The units the variables use.
    pub units: Vec<UnitDefinition>,
    /// The enumeration types the variables use.
    pub enumerations: &'static [&'static Enumeration],
    /// What the interface offers beyond what every block does.
    pub capabilities: Capabilities,
}

impl<S: PartialEq + 'static> Interface<S> {
    /// Value reference of the variable named `name`.
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        value_reference_in(&self.variables, name)
    }

    /// Value reference of the variable whose role is `role`.
    pub fn reference_of(&self, role: &S) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.role == *role)
            .map(|i| i as u32)
    }

    /// Value reference of `name`, or an error naming the closest variable.
    pub fn lookup(&self, name: &str) -> Result<u32, String> {
        self.value_reference(name).ok_or_else(|| {
            format!(
                "unknown variable '{name}'{}",
                crate::names::hint(name, self.variables.iter().map(|v| v.name))
            )
        })
    }
}

/// Log categories of every block's FMU: name and description. An
/// instance's category switches are indexed in this order.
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
    ("logEvents", "time events of Model Exchange (debug)"),
];

/// Value reference of the variable named `name` in `variables`.
pub fn value_reference_in<S: 'static>(variables: &[Variable<S>], name: &str) -> Option<u32> {
    variables
        .iter()
        .position(|v| v.name == name)
        .map(|i| i as u32)
}
