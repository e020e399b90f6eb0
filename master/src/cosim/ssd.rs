//! Reads an SSP 1.0 System Structure Description (`SystemStructure.ssd`):
//! one system of FMU components, their connectors, the connections between
//! them (with linear transformations), parameter bindings, unit definitions
//! and the default experiment. What the co-simulation master cannot run
//! (nested systems, system-level connectors, non-FMU components) is refused
//! with the element's name.

use crate::files::xml::Document;
use quick_xml::events::Event;

pub use crate::importer::description::Unit;

use crate::files::quoted;
use crate::importer::description::{attributes, get};

/// The kind of a connector (`ssd:Connector kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    /// An input of the component.
    Input,
    /// An output.
    Output,
    /// A parameter.
    Parameter,
    /// A calculated parameter.
    CalculatedParameter,
    /// Anything else the standard names (`inout`, `local`).
    Other,
}

/// The type of a connector (`ssc:Real`, `ssc:Integer`, ...).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConnectorType {
    /// `ssc:Real`, with its unit if declared.
    Real(Option<String>),
    /// `ssc:Integer`.
    Integer,
    /// `ssc:Boolean`.
    Boolean,
    /// `ssc:String`.
    String,
    /// `ssc:Enumeration`.
    Enumeration,
    /// No type element: the FMU's variable decides.
    Unspecified,
}

impl ConnectorType {
    /// The type's name in messages.
    pub fn name(&self) -> &'static str {
        match self {
            ConnectorType::Real(_) => "Real",
            ConnectorType::Integer => "Integer",
            ConnectorType::Boolean => "Boolean",
            ConnectorType::String => "String",
            ConnectorType::Enumeration => "Enumeration",
            ConnectorType::Unspecified => "unspecified",
        }
    }
}

/// One `ssd:Connector` of a component.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    /// The FMU variable's name.
    pub name: String,
    /// Its kind.
    pub kind: ConnectorKind,
    /// Its type and unit.
    pub value_type: ConnectorType,
}

/// One `ssd:ParameterBinding`: values from an `.ssv` file in the package.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterBinding {
    /// The `.ssv` file's path relative to the package root.
    pub source: String,
    /// `prefix`: stripped from the names in the set before they are applied.
    pub prefix: String,
}

/// One FMU component (`ssd:Component`).
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Its name in the system.
    pub name: String,
    /// The FMU's path relative to the package root.
    pub source: String,
    /// Its declared connectors.
    pub connectors: Vec<Connector>,
    /// Its parameter bindings, applied in order.
    pub parameter_bindings: Vec<ParameterBinding>,
    /// The FMI interface the system asks for (`implementation`).
    pub implementation: Implementation,
}

/// A component's `implementation` (SSP 1.0): which FMI interface runs it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Implementation {
    /// `any` (the default): the master chooses; ours runs Co-Simulation.
    Any,
    /// `CoSimulation`.
    CoSimulation,
    /// `ModelExchange`: integrated with the system's other Model Exchange
    /// components as one ODE (strongly coupled).
    ModelExchange,
}

/// `ssc:LinearTransformation` of a connection: `end = factor * start + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearTransformation {
    /// Factor.
    pub factor: f64,
    /// Offset.
    pub offset: f64,
}

/// One `ssd:Connection` from an output to an input.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    /// The source component.
    pub start_element: String,
    /// The source connector.
    pub start_connector: String,
    /// The destination component.
    pub end_element: String,
    /// The destination connector.
    pub end_connector: String,
    /// A declared linear transformation, if any.
    pub transformation: Option<LinearTransformation>,
}

/// The system of an `.ssd`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SystemDescription {
    /// The system's name.
    pub name: String,
    /// Its components, in file order.
    pub components: Vec<Component>,
    /// Its connections, in file order.
    pub connections: Vec<Connection>,
    /// Units the connectors use.
    pub units: Vec<Unit>,
    /// System-level parameter bindings (names `component.variable`).
    pub parameter_bindings: Vec<ParameterBinding>,
    /// `ssd:DefaultExperiment` start and stop time [s].
    pub default_experiment: (Option<f64>, Option<f64>),
    /// The fixed step of the experiment's OSP annotation
    /// (`osp:FixedStepAlgorithm baseStepSize`) [s], if any.
    pub default_step: Option<f64>,
}

impl SystemDescription {
    /// The unit named `name`.
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.units.iter().find(|u| u.name == name)
    }
}

fn require(attrs: &[(String, String)], key: &str, element: &str) -> Result<String, String> {
    get(attrs, key).ok_or_else(|| format!("an {element} has no {key} attribute"))
}

fn number(attrs: &[(String, String)], key: &str, default: f64) -> Result<f64, String> {
    match get(attrs, key) {
        None => Ok(default),
        Some(text) => match text.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!("{key} = {} is not a finite number", quoted(&text))),
        },
    }
}

/// Where the reader is: what the next element belongs to.
#[derive(Clone, Copy, PartialEq)]
enum Scope {
    Root,
    System,
    Component,
    Connector,
    Connection,
    Unit,
}

impl SystemDescription {
    /// Reads an `.ssd` document.
    pub fn parse(xml: &str) -> Result<SystemDescription, String> {
        let mut document = Document::new(xml, "the .ssd");
        let mut system = SystemDescription::default();
        let mut scopes = vec![Scope::Root];
        let mut systems = 0;
        let mut seen_root = false;
        // Depth inside ssc:Annotation: vendor content, of which only the OSP
        // step is read.
        let mut annotation = 0usize;
        loop {
            let event = document.next_event()?;
            let (e, empty) = match &event {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(e) if e.local_name().as_ref() == b"Annotation" => {
                    annotation = annotation.saturating_sub(1);
                    continue;
                }
                Event::End(_) if annotation > 0 => continue,
                Event::End(e) => {
                    let closes = matches!(
                        e.local_name().as_ref(),
                        b"System" | b"Component" | b"Connector" | b"Connection" | b"Unit"
                    );
                    if closes && scopes.len() > 1 {
                        scopes.pop();
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attrs = attributes(&e)?;
            let scope = *scopes.last().unwrap_or(&Scope::Root);
            let name = e.local_name();
            if name.as_ref() == b"Annotation" && !empty {
                annotation += 1;
                continue;
            }
            if annotation > 0 {
                if name.as_ref() == b"FixedStepAlgorithm" {
                    let step = number(&attrs, "baseStepSize", f64::NAN)?;
                    if !(step.is_finite() && step > 0.0) {
                        return Err(format!(
                            "the experiment's baseStepSize = {step} s must be a finite step \
                             greater than 0"
                        ));
                    }
                    system.default_step = Some(step);
                }
                continue;
            }
            let mut opened = None;
            match (name.as_ref(), scope) {
                (b"SystemStructureDescription", _) => {
                    seen_root = true;
                    let version = get(&attrs, "version").unwrap_or_default();
                    if !version.starts_with("1.") {
                        return Err(format!(
                            "SSP version '{version}' is not supported (only 1.0)"
                        ));
                    }
                }
                (b"System", Scope::Root) => {
                    systems += 1;
                    system.name = get(&attrs, "name").unwrap_or_default();
                    opened = Some(Scope::System);
                }
                (b"System", _) => {
                    return Err(format!(
                        "nested system '{}' is not supported: flatten it into one system",
                        get(&attrs, "name").unwrap_or_default()
                    ))
                }
                (b"Component", Scope::System) => {
                    let name = require(&attrs, "name", "ssd:Component")?;
                    let kind = get(&attrs, "type")
                        .unwrap_or_else(|| "application/x-fmu-sharedlibrary".to_string());
                    if kind != "application/x-fmu-sharedlibrary" {
                        return Err(format!(
                            "component '{name}' is of type '{kind}': only FMUs \
                             (application/x-fmu-sharedlibrary) are supported"
                        ));
                    }
                    let implementation = match get(&attrs, "implementation").as_deref() {
                        None | Some("any") => Implementation::Any,
                        Some("CoSimulation") => Implementation::CoSimulation,
                        Some("ModelExchange") => Implementation::ModelExchange,
                        Some(other) => {
                            return Err(format!(
                                "component '{name}' has implementation '{other}': one of any, \
                                 CoSimulation, ModelExchange"
                            ))
                        }
                    };
                    system.components.push(Component {
                        source: require(&attrs, "source", "ssd:Component")?,
                        name,
                        connectors: Vec::new(),
                        parameter_bindings: Vec::new(),
                        implementation,
                    });
                    opened = Some(Scope::Component);
                }
                (b"Connector", Scope::Component) => {
                    let kind = match get(&attrs, "kind").as_deref() {
                        Some("input") => ConnectorKind::Input,
                        Some("output") => ConnectorKind::Output,
                        Some("parameter") => ConnectorKind::Parameter,
                        Some("calculatedParameter") => ConnectorKind::CalculatedParameter,
                        _ => ConnectorKind::Other,
                    };
                    if let Some(c) = system.components.last_mut() {
                        c.connectors.push(Connector {
                            name: require(&attrs, "name", "ssd:Connector")?,
                            kind,
                            value_type: ConnectorType::Unspecified,
                        });
                    }
                    opened = Some(Scope::Connector);
                }
                (b"Connector", Scope::System) => {
                    return Err(format!(
                        "system-level connector '{}' is not supported: connect the components \
                         directly",
                        get(&attrs, "name").unwrap_or_default()
                    ))
                }
                (
                    kind @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration"),
                    Scope::Connector,
                ) => {
                    let value_type = match kind {
                        b"Real" => ConnectorType::Real(get(&attrs, "unit")),
                        b"Integer" => ConnectorType::Integer,
                        b"Boolean" => ConnectorType::Boolean,
                        b"String" => ConnectorType::String,
                        _ => ConnectorType::Enumeration,
                    };
                    if let Some(c) = system
                        .components
                        .last_mut()
                        .and_then(|c| c.connectors.last_mut())
                    {
                        c.value_type = value_type;
                    }
                }
                (b"ParameterBinding", Scope::System | Scope::Component) => {
                    if let Some(base) = get(&attrs, "sourceBase").filter(|b| b != "SSD") {
                        return Err(format!(
                            "an ssd:ParameterBinding with sourceBase=\"{base}\" is not supported \
                             (only paths relative to the package)"
                        ));
                    }
                    let source = get(&attrs, "source").ok_or_else(|| {
                        "an ssd:ParameterBinding without a source (inline ssd:ParameterValues) \
                         is not supported: put the values in an .ssv file"
                            .to_string()
                    })?;
                    let binding = ParameterBinding {
                        source,
                        prefix: get(&attrs, "prefix").unwrap_or_default(),
                    };
                    match (scope, system.components.last_mut()) {
                        (Scope::Component, Some(c)) => c.parameter_bindings.push(binding),
                        _ => system.parameter_bindings.push(binding),
                    }
                }
                (b"ParameterMapping", _) => {
                    return Err(
                        "ssd:ParameterMapping is not supported: name the values as the FMUs do"
                            .to_string(),
                    )
                }
                (b"Connection", Scope::System) => {
                    let element = |key: &str| -> Result<String, String> {
                        let value = get(&attrs, key).unwrap_or_default();
                        if value.is_empty() {
                            Err(format!(
                                "a connection to the system's own connector '{}' is not \
                                 supported: connect the components directly",
                                get(&attrs, key.replace("Element", "Connector").as_str())
                                    .unwrap_or_default()
                            ))
                        } else {
                            Ok(value)
                        }
                    };
                    system.connections.push(Connection {
                        start_element: element("startElement")?,
                        start_connector: require(&attrs, "startConnector", "ssd:Connection")?,
                        end_element: element("endElement")?,
                        end_connector: require(&attrs, "endConnector", "ssd:Connection")?,
                        transformation: None,
                    });
                    opened = Some(Scope::Connection);
                }
                (b"LinearTransformation", Scope::Connection) => {
                    if let Some(c) = system.connections.last_mut() {
                        c.transformation = Some(LinearTransformation {
                            factor: number(&attrs, "factor", 1.0)?,
                            offset: number(&attrs, "offset", 0.0)?,
                        });
                    }
                }
                (
                    other @ (b"BooleanMappingTransformation"
                    | b"IntegerMappingTransformation"
                    | b"EnumerationMappingTransformation"),
                    Scope::Connection,
                ) => {
                    return Err(format!(
                        "ssc:{} on a connection is not supported (only ssc:LinearTransformation)",
                        String::from_utf8_lossy(other)
                    ))
                }
                (b"Unit", Scope::Root | Scope::System) => {
                    system
                        .units
                        .push(Unit::named(require(&attrs, "name", "ssc:Unit")?));
                    opened = Some(Scope::Unit);
                }
                (b"BaseUnit", Scope::Unit) => {
                    if let Some(u) = system.units.last_mut() {
                        u.read_base(&attrs)?;
                    }
                }
                (b"DefaultExperiment", _) => {
                    let time = |key: &str| -> Result<Option<f64>, String> {
                        let Some(text) = get(&attrs, key) else {
                            return Ok(None);
                        };
                        match text.trim().parse::<f64>() {
                            Ok(t) if t.is_finite() => Ok(Some(t)),
                            _ => Err(format!(
                                "the experiment's {key} = {} is not a finite time in s",
                                quoted(&text)
                            )),
                        }
                    };
                    let (start, stop) = (time("startTime")?, time("stopTime")?);
                    if let (Some(start), Some(stop)) = (start, stop) {
                        if stop <= start {
                            return Err(format!(
                                "the experiment's stopTime = {stop} s must be later than its \
                                 startTime = {start} s"
                            ));
                        }
                    }
                    system.default_experiment = (start, stop);
                }
                _ => {}
            }
            if let (Some(scope), false) = (opened, empty) {
                scopes.push(scope);
            }
        }
        if !seen_root {
            return Err("the .ssd has no ssd:SystemStructureDescription element".to_string());
        }
        if systems != 1 {
            return Err(format!(
                "the .ssd has {systems} ssd:System elements, not one"
            ));
        }
        Ok(system)
    }
}
