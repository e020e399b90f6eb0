//! One FMU instance driven by the master: typed values checked against the
//! model description, steps, outputs; every failure becomes one error with
//! the FMU's own message, taken from this instance's log.

use std::ffi::CString;

use fmi::traits::FmiImport;

use crate::importer::description::{Causality, ValueKind, VariableInfo};
use crate::importer::ffi::{self, EventInfo, InstantiateError, Interface, LogMessage, Status};
use crate::importer::Fmu;
use crate::MasterError;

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

impl std::fmt::Display for Value {
    /// The shortest text that reads back as the same value.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::Text(x) => f.write_str(x),
        }
    }
}

/// A named assignment checked against the model description.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// Variable name.
    pub name: String,
    /// Value reference.
    pub value_reference: u32,
    /// The value.
    pub value: Value,
}

fn range_check(variable: &VariableInfo, x: f64, text: &str) -> Result<(), MasterError> {
    let below = variable.min.is_some_and(|min| x < min);
    let above = variable.max.is_some_and(|max| x > max);
    if below || above || !x.is_finite() {
        let lo = variable.min.map_or("-inf".to_string(), |m| m.to_string());
        let hi = variable.max.map_or("inf".to_string(), |m| m.to_string());
        let unit = variable
            .unit
            .as_deref()
            .map_or(String::new(), |u| format!(" {u}"));
        return Err(MasterError::Variable(format!(
            "{} = {text} is out of range: valid is [{lo}, {hi}]{unit}",
            variable.name
        )));
    }
    Ok(())
}

/// Checks a number for `variable`: its kind and declared range.
pub fn typed_number(fmu: &Fmu, variable: &VariableInfo, x: f64) -> Result<Value, MasterError> {
    let text = x.to_string();
    match variable.kind {
        ValueKind::Real => {
            range_check(variable, x, &text)?;
            Ok(Value::Real(x))
        }
        ValueKind::Integer | ValueKind::Enumeration | ValueKind::Boolean
            if x.fract() != 0.0 || !x.is_finite() =>
        {
            Err(MasterError::Variable(format!(
                "{} = {text} is not a whole number",
                variable.name
            )))
        }
        _ => typed_value(fmu, variable, &text),
    }
}

/// Parses `text` for `variable`, checking its declared range.
pub fn typed_value(fmu: &Fmu, variable: &VariableInfo, text: &str) -> Result<Value, MasterError> {
    let text = text.trim();
    let name = &variable.name;
    let refuse = |what: &str| MasterError::Variable(format!("{name} = '{text}' is not {what}"));
    match variable.kind {
        ValueKind::Real => {
            let x: f64 = text.parse().map_err(|_| refuse("a number"))?;
            range_check(variable, x, text)?;
            Ok(Value::Real(x))
        }
        ValueKind::Integer => {
            let x: i32 = text.parse().map_err(|_| refuse("a whole number"))?;
            range_check(variable, f64::from(x), text)?;
            Ok(Value::Integer(x))
        }
        ValueKind::Enumeration => {
            let items = variable
                .declared_type
                .as_deref()
                .and_then(|t| fmu.info.enumeration(t))
                .map(|e| e.items.as_slice())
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
                refuse(&format!("one of {}", listing.join(", ")))
            })
        }
        ValueKind::Boolean => match text {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(refuse("true or false")),
        },
        ValueKind::String => Ok(Value::Text(text.to_string())),
    }
}

/// The settable variable `name` (a parameter or an input).
pub fn settable<'f>(fmu: &'f Fmu, name: &str) -> Result<&'f VariableInfo, MasterError> {
    let variable = fmu.info.require(name.trim())?;
    if !variable.causality.is_settable() {
        let causality = variable.causality.as_str();
        let article = if causality.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        return Err(MasterError::Variable(format!(
            "{} is {article} {causality} ({}), not a parameter or input",
            variable.name, variable.variability
        )));
    }
    Ok(variable)
}

/// `name = text` checked against the FMU's variables.
pub fn assignment(fmu: &Fmu, name: &str, text: &str) -> Result<Assignment, MasterError> {
    let variable = settable(fmu, name)?;
    Ok(Assignment {
        name: variable.name.clone(),
        value_reference: variable.value_reference,
        value: typed_value(fmu, variable, text)?,
    })
}

/// An instance of an FMU, freed when dropped.
pub struct Session<'f> {
    fmu: &'f Fmu,
    instance: ffi::Instance,
    name: String,
}

impl<'f> Session<'f> {
    /// Instantiates `fmu` for Co-Simulation as `name`.
    pub fn new(fmu: &'f Fmu, name: &str) -> Result<Session<'f>, MasterError> {
        Session::with_interface(fmu, name, Interface::CoSimulation)
    }

    /// Instantiates `fmu` for Model Exchange as `name`: an importer's solver
    /// integrates its continuous states ([`Session::derivatives`]).
    pub fn model_exchange(fmu: &'f Fmu, name: &str) -> Result<Session<'f>, MasterError> {
        Session::with_interface(fmu, name, Interface::ModelExchange)
    }

    fn with_interface(
        fmu: &'f Fmu,
        name: &str,
        interface: Interface,
    ) -> Result<Session<'f>, MasterError> {
        let refused = |detail: String| MasterError::Fmu {
            instance: name.to_string(),
            call: "fmi2Instantiate",
            message: format!("cannot instantiate {}: {detail}", fmu.path.display()),
        };
        let identifier = match interface {
            Interface::CoSimulation => fmu.info.cs_identifier.as_ref().ok_or_else(|| {
                refused("it has no Co-Simulation interface (Model Exchange only)".to_string())
            })?,
            Interface::ModelExchange => fmu.info.me_identifier.as_ref().ok_or_else(|| {
                refused("it has no Model Exchange interface (Co-Simulation only)".to_string())
            })?,
        };
        let binding = fmu
            .import
            .binding(identifier)
            .map_err(|e| refused(format!("cannot load its library: {e}")))?;
        let resources = fmu.import.canonical_resource_path_string();
        let instance = ffi::Instance::new(binding, interface, name, &fmu.info.guid, &resources)
            .map_err(|e| match e {
                InstantiateError::Missing(function) => {
                    refused(format!("its library does not export {function}"))
                }
                InstantiateError::Nul => refused("a name holds a NUL byte".to_string()),
                InstantiateError::Refused(log) => refused(
                    log.last()
                        .map_or("fmi2Instantiate returned NULL".to_string(), |m| {
                            m.text.clone()
                        }),
                ),
            })?;
        Ok(Session {
            fmu,
            instance,
            name: name.to_string(),
        })
    }

    /// The FMU this instance belongs to.
    pub fn fmu(&self) -> &'f Fmu {
        self.fmu
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The messages the FMU logged since the last call, oldest first.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.instance.log().take()
    }

    /// Turns a status into a result; `before` is the log count before the call,
    /// so that only a message the failing call logged explains it.
    fn check(&self, call: &'static str, before: u64, status: Status) -> Result<(), MasterError> {
        if status == ffi::OK || status == ffi::WARNING {
            return Ok(());
        }
        let message = self
            .instance
            .log()
            .newest_since(before)
            .map_or_else(|| format!("{call} failed with status {status}"), |m| m.text);
        Err(MasterError::Fmu {
            instance: self.name.clone(),
            call,
            message,
        })
    }

    /// setupExperiment, enterInitializationMode, the assignments, exitInitializationMode.
    pub fn initialize(
        &mut self,
        start: f64,
        stop: Option<f64>,
        values: &[Assignment],
    ) -> Result<(), MasterError> {
        self.enter_initialization(start, stop, values)?;
        self.exit_initialization()
    }

    /// setupExperiment, enterInitializationMode and the assignments: the
    /// instance stays in Initialization Mode (inputs can be set from other
    /// instances' outputs before [`Session::exit_initialization`]).
    pub fn enter_initialization(
        &mut self,
        start: f64,
        stop: Option<f64>,
        values: &[Assignment],
    ) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.setup_experiment(start, stop);
        self.check("fmi2SetupExperiment", before, s)?;
        let before = self.instance.log().count();
        let s = self.instance.enter_initialization_mode();
        self.check("fmi2EnterInitializationMode", before, s)?;
        for a in values {
            self.set(a)?;
        }
        Ok(())
    }

    /// exitInitializationMode.
    pub fn exit_initialization(&mut self) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.exit_initialization_mode();
        self.check("fmi2ExitInitializationMode", before, s)
    }

    /// Sets one value.
    pub fn set(&mut self, a: &Assignment) -> Result<(), MasterError> {
        let vr = [a.value_reference];
        let before = self.instance.log().count();
        let (call, status) = match &a.value {
            Value::Real(x) => ("fmi2SetReal", self.instance.set_real(&vr, &[*x])),
            Value::Integer(x) => ("fmi2SetInteger", self.instance.set_integer(&vr, &[*x])),
            Value::Boolean(x) => ("fmi2SetBoolean", self.instance.set_boolean(&vr, &[*x])),
            Value::Text(x) => {
                let c = CString::new(x.as_str())
                    .map_err(|_| MasterError::Variable(format!("{}: NUL in text", a.name)))?;
                ("fmi2SetString", self.instance.set_string(&vr, &[c]))
            }
        };
        self.check(call, before, status)
    }

    /// Sets reals by value reference.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.set_real(vrs, values);
        self.check("fmi2SetReal", before, s)
    }

    /// Sets the first time derivatives of real inputs (`order` 1) for the
    /// next step, for FMUs that declare `canInterpolateInputs`.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        derivatives: &[f64],
    ) -> Result<(), MasterError> {
        let orders = vec![1; vrs.len()];
        let before = self.instance.log().count();
        match self
            .instance
            .set_real_input_derivatives(vrs, &orders, derivatives)
        {
            Some(s) => self.check("fmi2SetRealInputDerivatives", before, s),
            None => Err(MasterError::Fmu {
                instance: self.name.clone(),
                call: "fmi2SetRealInputDerivatives",
                message: format!(
                    "{} does not export fmi2SetRealInputDerivatives",
                    self.fmu.path.display()
                ),
            }),
        }
    }

    /// The time derivatives of order `order` of real outputs now, for FMUs
    /// that declare `maxOutputDerivativeOrder >= order`.
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        order: i32,
        values: &mut [f64],
    ) -> Result<(), MasterError> {
        let orders = vec![order; vrs.len()];
        let before = self.instance.log().count();
        match self
            .instance
            .get_real_output_derivatives(vrs, &orders, values)
        {
            Some(s) => self.check("fmi2GetRealOutputDerivatives", before, s),
            None => Err(MasterError::Fmu {
                instance: self.name.clone(),
                call: "fmi2GetRealOutputDerivatives",
                message: format!(
                    "{} does not export fmi2GetRealOutputDerivatives",
                    self.fmu.path.display()
                ),
            }),
        }
    }

    /// One communication step from `t` of length `h`.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.do_step(t, h);
        self.check("fmi2DoStep", before, s)
    }

    /// Reads reals by value reference.
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.get_real(vrs, out);
        self.check("fmi2GetReal", before, s)
    }

    /// `fmi2SetTime` (Model Exchange).
    pub fn set_time(&mut self, t: f64) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.set_time(t);
        self.check("fmi2SetTime", before, s)
    }

    /// `fmi2SetContinuousStates` (Model Exchange).
    pub fn set_states(&mut self, x: &[f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.set_continuous_states(x);
        self.check("fmi2SetContinuousStates", before, s)
    }

    /// `fmi2GetContinuousStates` (Model Exchange).
    pub fn states(&mut self, x: &mut [f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.get_continuous_states(x);
        self.check("fmi2GetContinuousStates", before, s)
    }

    /// `fmi2GetDerivatives` (Model Exchange).
    pub fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.get_derivatives(dx);
        self.check("fmi2GetDerivatives", before, s)
    }

    /// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
    pub fn nominals(&mut self, nominals: &mut [f64]) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.get_nominals(nominals);
        self.check("fmi2GetNominalsOfContinuousStates", before, s)
    }

    /// `fmi2EnterEventMode` (Model Exchange).
    pub fn enter_event_mode(&mut self) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.enter_event_mode();
        self.check("fmi2EnterEventMode", before, s)
    }

    /// `fmi2NewDiscreteStates` (Model Exchange).
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, MasterError> {
        let before = self.instance.log().count();
        let (s, info) = self.instance.new_discrete_states();
        self.check("fmi2NewDiscreteStates", before, s)?;
        Ok(info)
    }

    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.enter_continuous_time_mode();
        self.check("fmi2EnterContinuousTimeMode", before, s)
    }

    /// `fmi2CompletedIntegratorStep` (Model Exchange): whether the FMU asks
    /// for event mode, and whether it asks to end the run.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), MasterError> {
        let before = self.instance.log().count();
        let (s, enter, terminate) = self.instance.completed_integrator_step();
        self.check("fmi2CompletedIntegratorStep", before, s)?;
        Ok((enter, terminate))
    }

    /// `fmi2GetDirectionalDerivative`: the changes of `unknowns` for the
    /// changes `seed` of `knowns`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        match self
            .instance
            .get_directional_derivative(unknowns, knowns, seed, out)
        {
            Some(s) => self.check("fmi2GetDirectionalDerivative", before, s),
            None => Err(MasterError::Fmu {
                instance: self.name.clone(),
                call: "fmi2GetDirectionalDerivative",
                message: format!(
                    "{} does not export fmi2GetDirectionalDerivative",
                    self.fmu.path.display()
                ),
            }),
        }
    }

    /// Back to the freshly instantiated state.
    pub fn reset(&mut self) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.reset();
        self.check("fmi2Reset", before, s)
    }

    /// Ends the run.
    pub fn terminate(&mut self) -> Result<(), MasterError> {
        let before = self.instance.log().count();
        let s = self.instance.terminate();
        self.check("fmi2Terminate", before, s)
    }
}

/// Whether a variable is a real output (what recorders read).
pub fn is_real_output(v: &VariableInfo) -> bool {
    v.kind == ValueKind::Real && v.causality == Causality::Output
}
