//! A tolerant reader of FMI 2.0 `modelDescription.xml` for what the master
//! shows and needs: model info, capabilities, variables with units and ranges,
//! enumeration items. (The `fmi` crate's reader drops units and ranges.)

use std::fmt;

use crate::files::xml::Document;
use quick_xml::events::{BytesStart, Event};

use crate::MasterError;

/// Declares an enum of the model description's attribute values with its
/// XML spelling, parsed strictly.
macro_rules! xml_enum {
    ($(#[$meta:meta])* $name:ident, default $default:ident, { $($(#[$vmeta:meta])* $variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vmeta])* $variant,)+
        }

        impl $name {
            /// The spelling in `modelDescription.xml`.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)+
                }
            }

            fn parse(text: &str) -> Result<$name, String> {
                match text {
                    $($text => Ok($name::$variant),)+
                    other => Err(format!(
                        "'{other}' is not a valid {} (one of {})",
                        stringify!($name).to_lowercase(),
                        [$($text),+].join(", ")
                    )),
                }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

xml_enum!(
    /// A variable's causality.
    Causality, default Local, {
        /// `parameter`.
        Parameter = "parameter",
        /// `calculatedParameter`.
        CalculatedParameter = "calculatedParameter",
        /// `input`.
        Input = "input",
        /// `output`.
        Output = "output",
        /// `local` (the default).
        #[default]
        Local = "local",
        /// `independent`.
        Independent = "independent",
    }
);

xml_enum!(
    /// A variable's variability.
    Variability, default Continuous, {
        /// `constant`.
        Constant = "constant",
        /// `fixed`.
        Fixed = "fixed",
        /// `tunable`.
        Tunable = "tunable",
        /// `discrete`.
        Discrete = "discrete",
        /// `continuous` (the default).
        #[default]
        Continuous = "continuous",
    }
);

xml_enum!(
    /// A variable's value type.
    ValueKind, default Real, {
        /// `Real`.
        #[default]
        Real = "Real",
        /// `Integer`.
        Integer = "Integer",
        /// `Boolean`.
        Boolean = "Boolean",
        /// `String`.
        String = "String",
        /// `Enumeration`.
        Enumeration = "Enumeration",
    }
);

impl Causality {
    /// Whether a master may set it (a parameter or an input).
    pub fn is_settable(self) -> bool {
        matches!(self, Causality::Parameter | Causality::Input)
    }
}

/// One scalar variable.
#[derive(Clone, Debug, Default)]
pub struct VariableInfo {
    /// Name.
    pub name: String,
    /// Value reference.
    pub value_reference: u32,
    /// Value type.
    pub kind: ValueKind,
    /// Causality (default `local`).
    pub causality: Causality,
    /// Variability (default `continuous`).
    pub variability: Variability,
    /// Start value as written, if any.
    pub start: Option<String>,
    /// Unit, if any (from the variable or its declared type).
    pub unit: Option<String>,
    /// Minimum, if declared.
    pub min: Option<f64>,
    /// Maximum, if declared.
    pub max: Option<f64>,
    /// Description.
    pub description: String,
    /// Declared type name (enumerations).
    pub declared_type: Option<String>,
    /// The state this variable is the derivative of (0-based index into
    /// the variables), from the `derivative` attribute.
    pub derivative_of: Option<usize>,
}

/// An enumeration type: items as (name, value).
#[derive(Clone, Debug, Default)]
pub struct EnumerationInfo {
    /// Type name.
    pub name: String,
    /// Items.
    pub items: Vec<(String, i32)>,
}

/// What the master knows about an FMU.
#[derive(Clone, Debug, Default)]
pub struct ModelInfo {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `description`.
    pub description: String,
    /// `generationTool`.
    pub generation_tool: String,
    /// Co-Simulation `modelIdentifier`, if the FMU supports Co-Simulation.
    pub cs_identifier: Option<String>,
    /// Co-Simulation capability flags as written.
    pub capabilities: Vec<(String, String)>,
    /// Model Exchange `modelIdentifier`, if the FMU supports Model Exchange.
    pub me_identifier: Option<String>,
    /// Model Exchange capability flags as written.
    pub me_capabilities: Vec<(String, String)>,
    /// `numberOfEventIndicators`.
    pub event_indicators: usize,
    /// `<ModelStructure><Derivatives>`: each state derivative's variable
    /// index (0-based), in the order of the continuous-state vector.
    pub derivatives: Vec<usize>,
    /// Default experiment (start, stop, step) if given.
    pub default_experiment: (Option<f64>, Option<f64>, Option<f64>),
    /// Variables in file order.
    pub variables: Vec<VariableInfo>,
    /// Enumeration types.
    pub enumerations: Vec<EnumerationInfo>,
    /// `<ModelStructure><Outputs>`: each output's variable index (0-based
    /// into `variables`) and the indices it depends on directly (`None`: no
    /// `dependencies` attribute, so it may depend on every input).
    pub output_dependencies: Vec<(usize, Option<Vec<usize>>)>,
    /// `<UnitDefinitions>`.
    pub units: Vec<Unit>,
}

/// The SI base units of a unit definition's exponents, in order.
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// A unit definition (FMI 2.0 `Unit`, SSP `ssc:Unit`): SI base-unit
/// exponents and `value_SI = factor * value + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    /// Its name.
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    /// `value_SI = factor * value + offset`.
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

impl Unit {
    /// The unit `name` before its base units are read: dimensionless, factor 1.
    pub fn named(name: String) -> Unit {
        Unit {
            name,
            exponents: [0; 8],
            factor: 1.0,
            offset: 0.0,
        }
    }

    /// Reads a `BaseUnit` element's attributes: integer exponents, a finite
    /// non-zero factor, a finite offset.
    pub(crate) fn read_base(&mut self, attrs: &[(String, String)]) -> Result<(), String> {
        let unit = crate::files::quoted(&self.name);
        for (k, key) in BASE_UNITS.iter().enumerate() {
            if let Some(text) = get(attrs, key) {
                self.exponents[k] = text.trim().parse().map_err(|_| {
                    format!(
                        "unit {unit}: {key} = {} is not an integer exponent",
                        crate::files::quoted(&text)
                    )
                })?;
            }
        }
        let number = |key: &str, default: f64| -> Result<f64, String> {
            let Some(text) = get(attrs, key) else {
                return Ok(default);
            };
            match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!(
                    "unit {unit}: {key} = {} is not a finite number",
                    crate::files::quoted(&text)
                )),
            }
        };
        self.factor = number("factor", 1.0)?;
        self.offset = number("offset", 0.0)?;
        if self.factor == 0.0 {
            return Err(format!("unit {unit}: factor = 0 maps every value to one"));
        }
        Ok(())
    }

    /// Whether `other` is the same unit: the same exponents, factor and
    /// offset to rounding.
    pub fn same_as(&self, other: &Unit) -> bool {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0);
        self.exponents == other.exponents
            && close(self.factor, other.factor)
            && close(self.offset, other.offset)
    }

    /// The definition for messages: `factor * kg m2 s-2 + offset`.
    pub fn definition(&self) -> String {
        let mut base: Vec<String> = BASE_UNITS
            .iter()
            .zip(self.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(name, e)| {
                if e == 1 {
                    name.to_string()
                } else {
                    format!("{name}{e}")
                }
            })
            .collect();
        if base.is_empty() {
            base.push("1".to_string());
        }
        let mut text = base.join(" ");
        if self.factor != 1.0 {
            text = format!("{} {text}", self.factor);
        }
        if self.offset != 0.0 {
            text = format!("{text} + {}", self.offset);
        }
        text
    }
}

/// An element's attributes by local name (a namespace prefix dropped), values unescaped.
pub(crate) fn attributes(e: &BytesStart) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| format!("malformed attribute: {e}"))?;
            let key = String::from_utf8_lossy(a.key.local_name().as_ref()).to_string();
            let value = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|e| format!("malformed attribute value: {e}"))?
                .to_string();
            Ok((key, value))
        })
        .collect()
}

/// A 1-based variable index as written, 0-based.
fn one_based(text: &str) -> Option<usize> {
    text.parse::<usize>().ok()?.checked_sub(1)
}

/// The value of attribute `key`.
pub(crate) fn get(attrs: &[(String, String)], key: &str) -> Option<String> {
    attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
}

impl ModelInfo {
    /// Reads a model description.
    pub fn parse(xml: &str) -> Result<ModelInfo, String> {
        let mut document = Document::new(xml, "modelDescription.xml");
        let mut info = ModelInfo::default();
        let mut current: Option<VariableInfo> = None;
        let mut enumeration: Option<EnumerationInfo> = None;
        let mut type_units: Vec<(String, String)> = Vec::new();
        let mut simple_type: Option<String> = None;
        let mut seen_root = false;
        let mut in_outputs = false;
        let mut in_derivatives = false;
        loop {
            let event = document.next_event()?;
            let (element, is_empty) = match &event {
                Event::Start(e) => (Some(e.clone()), false),
                Event::Empty(e) => (Some(e.clone()), true),
                Event::End(e) => {
                    match e.name().as_ref() {
                        b"ScalarVariable" => {
                            if let Some(v) = current.take() {
                                info.variables.push(v);
                            }
                        }
                        b"SimpleType" => {
                            if let Some(en) = enumeration.take() {
                                info.enumerations.push(en);
                            }
                            simple_type = None;
                        }
                        b"Outputs" => in_outputs = false,
                        b"Derivatives" => in_derivatives = false,
                        _ => {}
                    }
                    (None, false)
                }
                Event::Eof => break,
                _ => (None, false),
            };
            let Some(e) = element else { continue };
            let attrs = attributes(&e)?;
            match e.name().as_ref() {
                b"fmiModelDescription" => {
                    seen_root = true;
                    info.fmi_version = get(&attrs, "fmiVersion").unwrap_or_default();
                    info.model_name = get(&attrs, "modelName").unwrap_or_default();
                    info.guid = get(&attrs, "guid")
                        .or_else(|| get(&attrs, "instantiationToken"))
                        .unwrap_or_default();
                    info.description = get(&attrs, "description").unwrap_or_default();
                    info.generation_tool = get(&attrs, "generationTool").unwrap_or_default();
                    info.event_indicators = match get(&attrs, "numberOfEventIndicators") {
                        None => 0,
                        Some(n) => n
                            .parse()
                            .map_err(|_| format!("numberOfEventIndicators '{n}' is not a count"))?,
                    };
                }
                b"CoSimulation" => {
                    info.cs_identifier = get(&attrs, "modelIdentifier");
                    info.capabilities = attrs
                        .iter()
                        .filter(|(k, _)| k != "modelIdentifier")
                        .cloned()
                        .collect();
                }
                b"ModelExchange" => {
                    info.me_identifier = get(&attrs, "modelIdentifier");
                    info.me_capabilities = attrs
                        .iter()
                        .filter(|(k, _)| k != "modelIdentifier")
                        .cloned()
                        .collect();
                }
                b"DefaultExperiment" => {
                    let number = |k: &str| get(&attrs, k).and_then(|v| v.parse().ok());
                    info.default_experiment =
                        (number("startTime"), number("stopTime"), number("stepSize"));
                }
                b"SimpleType" => {
                    simple_type = get(&attrs, "name");
                }
                b"Unit" => {
                    let name = get(&attrs, "name").ok_or("a Unit has no name attribute")?;
                    info.units.push(Unit::named(name));
                }
                b"BaseUnit" => {
                    if let Some(unit) = info.units.last_mut() {
                        unit.read_base(&attrs)?;
                    }
                }
                b"Outputs" => in_outputs = !is_empty,
                b"Derivatives" => in_derivatives = !is_empty,
                b"Unknown" if in_derivatives => {
                    let text = get(&attrs, "index").unwrap_or_default();
                    let index = one_based(&text)
                        .ok_or_else(|| format!("a derivative Unknown has a bad index '{text}'"))?;
                    info.derivatives.push(index);
                }
                b"Unknown" if in_outputs => {
                    let index = |text: &str| {
                        one_based(text)
                            .ok_or_else(|| format!("an output Unknown has a bad index '{text}'"))
                    };
                    let output = index(&get(&attrs, "index").unwrap_or_default())?;
                    let dependencies = get(&attrs, "dependencies")
                        .map(|list| list.split_whitespace().map(index).collect())
                        .transpose()?;
                    info.output_dependencies.push((output, dependencies));
                }
                b"Enumeration" if current.is_none() => {
                    enumeration = Some(EnumerationInfo {
                        name: simple_type.clone().unwrap_or_default(),
                        items: Vec::new(),
                    });
                }
                b"Real" if current.is_none() => {
                    if let (Some(name), Some(unit)) = (simple_type.clone(), get(&attrs, "unit")) {
                        type_units.push((name, unit));
                    }
                }
                b"Item" => {
                    if let Some(en) = enumeration.as_mut() {
                        let value = get(&attrs, "value")
                            .and_then(|v| v.parse().ok())
                            .unwrap_or(0);
                        en.items
                            .push((get(&attrs, "name").unwrap_or_default(), value));
                    }
                }
                b"ScalarVariable" => {
                    let v = VariableInfo {
                        name: get(&attrs, "name").unwrap_or_default(),
                        value_reference: get(&attrs, "valueReference")
                            .and_then(|v| v.parse().ok())
                            .ok_or_else(|| {
                                "a ScalarVariable has no valid valueReference".to_string()
                            })?,
                        causality: get(&attrs, "causality")
                            .map_or(Ok(Causality::Local), |c| Causality::parse(&c))?,
                        variability: get(&attrs, "variability")
                            .map_or(Ok(Variability::Continuous), |v| Variability::parse(&v))?,
                        description: get(&attrs, "description").unwrap_or_default(),
                        ..VariableInfo::default()
                    };
                    if is_empty {
                        info.variables.push(v);
                    } else {
                        current = Some(v);
                    }
                }
                kind @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                    if let Some(v) = current.as_mut() {
                        v.kind = ValueKind::parse(&String::from_utf8_lossy(kind))?;
                        v.start = get(&attrs, "start");
                        v.declared_type = get(&attrs, "declaredType");
                        v.unit = get(&attrs, "unit").or_else(|| {
                            v.declared_type.as_ref().and_then(|t| {
                                type_units
                                    .iter()
                                    .find(|(n, _)| n == t)
                                    .map(|(_, u)| u.clone())
                            })
                        });
                        v.min = get(&attrs, "min").and_then(|x| x.parse().ok());
                        v.max = get(&attrs, "max").and_then(|x| x.parse().ok());
                        if let Some(text) = get(&attrs, "derivative") {
                            v.derivative_of = Some(one_based(&text).ok_or_else(|| {
                                format!("{}: derivative '{text}' is not a variable index", v.name)
                            })?);
                        }
                    }
                }
                _ => {}
            }
        }
        if !seen_root {
            return Err("modelDescription.xml has no fmiModelDescription element".to_string());
        }
        let n = info.variables.len();
        for &d in &info.derivatives {
            match info.variables.get(d).map(|v| v.derivative_of) {
                Some(Some(state)) if state < n => {}
                _ => {
                    return Err(format!(
                        "<Derivatives> lists variable {} that is not the derivative of a variable",
                        d + 1
                    ))
                }
            }
        }
        Ok(info)
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&VariableInfo> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The variable named `name`, or an error with the closest name.
    pub fn require(&self, name: &str) -> Result<&VariableInfo, MasterError> {
        self.variable(name).ok_or_else(|| {
            let best = compressor_physics::names::closest(
                name,
                self.variables.iter().map(|v| v.name.as_str()),
            );
            MasterError::Variable(match best {
                Some(b) => format!("unknown variable '{name}', did you mean '{b}'?"),
                None => format!("unknown variable '{name}' (see `suspension inspect`)"),
            })
        })
    }

    /// The enumeration type named `name`.
    pub fn enumeration(&self, name: &str) -> Option<&EnumerationInfo> {
        self.enumerations.iter().find(|e| e.name == name)
    }

    /// The value of the `<CoSimulation>` capability `name`, as written.
    pub fn capability(&self, name: &str) -> Option<&str> {
        self.capabilities
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// Whether the capability flag `name` is `true`.
    pub fn can(&self, name: &str) -> bool {
        self.capability(name) == Some("true")
    }

    /// Whether the `<ModelExchange>` capability flag `name` is `true`.
    pub fn me_can(&self, name: &str) -> bool {
        self.me_capabilities
            .iter()
            .any(|(k, v)| k == name && v == "true")
    }

    /// The continuous states in the order of the state vector: each
    /// state's and its derivative's variable.
    pub fn continuous_states(&self) -> Vec<(&VariableInfo, &VariableInfo)> {
        self.derivatives
            .iter()
            .filter_map(|&d| {
                let derivative = self.variables.get(d)?;
                Some((self.variables.get(derivative.derivative_of?)?, derivative))
            })
            .collect()
    }

    /// The inputs the output `name` depends on directly (by name), from
    /// `<ModelStructure>`; every input when the description does not say.
    pub fn direct_inputs(&self, name: &str) -> Vec<String> {
        let inputs = || {
            self.variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.name.clone())
                .collect()
        };
        let Some(index) = self.variables.iter().position(|v| v.name == name) else {
            return inputs();
        };
        match self.output_dependencies.iter().find(|(o, _)| *o == index) {
            Some((_, Some(list))) => list
                .iter()
                .filter_map(|i| self.variables.get(*i))
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.name.clone())
                .collect(),
            _ => inputs(),
        }
    }

    /// Names of the outputs, in file order.
    pub fn outputs(&self) -> Vec<String> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.name.clone())
            .collect()
    }
}
