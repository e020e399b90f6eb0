//! One FMU instance driven by the master: values set by name from text,
//! steps, outputs; every failure becomes one line with the FMU's own message.

use std::ffi::CString;

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::importer::{last_message, Fmu, VariableInfo};

/// A value to set, already typed for the FMU.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `fmi2SetReal`.
    Real(f64),
    /// `fmi2SetInteger` (integers and enumerations).
    Integer(i32),
    /// `fmi2SetBoolean`.
    Boolean(bool),
    /// `fmi2SetString`.
    Text(String),
}

/// A named assignment checked against the model description.
#[derive(Clone, Debug)]
pub struct Assignment {
    /// Variable name.
    pub name: String,
    /// Value reference.
    pub value_reference: u32,
    /// The value.
    pub value: Value,
}

/// Parses `text` for `variable`, checking its declared range.
pub fn typed_value(fmu: &Fmu, variable: &VariableInfo, text: &str) -> Result<Value, String> {
    let text = text.trim();
    let name = &variable.name;
    let range_check = |x: f64| -> Result<(), String> {
        let below = variable.min.is_some_and(|min| x < min);
        let above = variable.max.is_some_and(|max| x > max);
        if below || above || !x.is_finite() {
            let lo = variable.min.map_or("-inf".to_string(), |m| m.to_string());
            let hi = variable.max.map_or("inf".to_string(), |m| m.to_string());
            let unit = variable
                .unit
                .as_deref()
                .map_or(String::new(), |u| format!(" {u}"));
            return Err(format!(
                "{name} = {text} is out of range: valid is [{lo}, {hi}]{unit}"
            ));
        }
        Ok(())
    };
    match variable.kind.as_str() {
        "Real" => {
            let x: f64 = text
                .parse()
                .map_err(|_| format!("{name} = '{text}' is not a number"))?;
            range_check(x)?;
            Ok(Value::Real(x))
        }
        "Integer" => {
            let x: i32 = text
                .parse()
                .map_err(|_| format!("{name} = '{text}' is not a whole number"))?;
            range_check(f64::from(x))?;
            Ok(Value::Integer(x))
        }
        "Enumeration" => {
            let items = variable
                .declared_type
                .as_deref()
                .and_then(|t| fmu.info.enumeration(t))
                .map(|e| e.items.clone())
                .unwrap_or_default();
            let value = items
                .iter()
                .find(|(item, _)| item == text)
                .map(|(_, v)| *v)
                .or_else(|| {
                    text.parse()
                        .ok()
                        .filter(|v| items.iter().any(|(_, x)| x == v))
                });
            value.map(Value::Integer).ok_or_else(|| {
                let listing: Vec<String> =
                    items.iter().map(|(n, v)| format!("{v} ({n})")).collect();
                format!("{name} = '{text}' is not one of {}", listing.join(", "))
            })
        }
        "Boolean" => match text {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(format!("{name} = '{text}' is not true or false")),
        },
        "String" => Ok(Value::Text(text.to_string())),
        other => Err(format!("{name} has the unsupported type {other}")),
    }
}

/// Parses `NAME=VALUE` against the FMU's variables.
pub fn assignment(fmu: &Fmu, item: &str) -> Result<Assignment, String> {
    let (name, text) = item
        .split_once('=')
        .ok_or_else(|| format!("--set {item}: expected NAME=VALUE"))?;
    let variable = fmu.info.require(name.trim())?;
    if !matches!(variable.causality.as_str(), "parameter" | "input") {
        let article = if variable.causality.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        return Err(format!(
            "{} is {article} {} ({}), not a parameter or input",
            variable.name, variable.causality, variable.variability
        ));
    }
    Ok(Assignment {
        name: variable.name.clone(),
        value_reference: variable.value_reference,
        value: typed_value(fmu, variable, text)?,
    })
}

/// An instance of an FMU.
pub struct Session<'a> {
    /// Keeps the import (and its extraction directory) alive while the instance runs.
    _fmu: &'a Fmu,
    instance: InstanceCS,
    name: String,
}

impl<'a> Session<'a> {
    /// Instantiates `fmu` as `name` (names must be unique per process run).
    pub fn new(fmu: &'a Fmu, name: &str) -> Result<Session<'a>, String> {
        let instance = fmu.import.instantiate_cs(name, false, false).map_err(|e| {
            let detail = last_message(name).unwrap_or_else(|| e.to_string());
            format!("cannot instantiate {}: {detail}", fmu.path.display())
        })?;
        if fmu.info.cs_identifier.is_none() {
            return Err(format!(
                "{} has no Co-Simulation interface",
                fmu.path.display()
            ));
        }
        Ok(Session {
            _fmu: fmu,
            instance,
            name: name.to_string(),
        })
    }

    fn check<T>(&self, what: &str, result: Result<T, Fmi2Error>) -> Result<T, String> {
        result.map_err(|e| match last_message(&self.name) {
            Some(message) => message,
            None => format!("{what} failed: {e}"),
        })
    }

    /// setupExperiment, enterInitializationMode, the assignments, exitInitializationMode.
    pub fn initialize(
        &mut self,
        start: f64,
        stop: Option<f64>,
        values: &[Assignment],
    ) -> Result<(), String> {
        let r = self
            .instance
            .setup_experiment(None, start, stop)
            .map(|_| ());
        self.check("fmi2SetupExperiment", r)?;
        let r = Common::enter_initialization_mode(&mut self.instance).map(|_| ());
        self.check("fmi2EnterInitializationMode", r)?;
        for a in values {
            self.set(a)?;
        }
        let r = Common::exit_initialization_mode(&mut self.instance).map(|_| ());
        self.check("fmi2ExitInitializationMode", r)
    }

    /// Sets one value.
    pub fn set(&mut self, a: &Assignment) -> Result<(), String> {
        let vr = [a.value_reference];
        let r = match &a.value {
            Value::Real(x) => self.instance.set_real(&vr, &[*x]).map(|_| ()),
            Value::Integer(x) => self.instance.set_integer(&vr, &[*x]).map(|_| ()),
            Value::Boolean(x) => self.instance.set_boolean(&vr, &[i32::from(*x)]).map(|_| ()),
            Value::Text(x) => {
                let c = CString::new(x.as_str()).map_err(|_| format!("{}: NUL in text", a.name))?;
                self.instance.set_string(&vr, &[c])
            }
        };
        self.check(&format!("setting {}", a.name), r)
    }

    /// Sets reals by value reference.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        let r = self.instance.set_real(vrs, values).map(|_| ());
        self.check("fmi2SetReal", r)
    }

    /// One communication step.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let r = self.instance.do_step(t, h, true).map(|_| ());
        self.check("fmi2DoStep", r)
    }

    /// Reads reals by value reference.
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        let r = self.instance.get_real(vrs, out).map(|_| ());
        self.check("fmi2GetReal", r)
    }

    /// Back to the freshly instantiated state.
    pub fn reset(&mut self) -> Result<(), String> {
        let r = Common::reset(&mut self.instance).map(|_| ());
        self.check("fmi2Reset", r)
    }

    /// Ends the run.
    pub fn terminate(&mut self) -> Result<(), String> {
        let r = Common::terminate(&mut self.instance).map(|_| ());
        self.check("fmi2Terminate", r)
    }
}
