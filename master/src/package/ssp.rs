//! The refrigerator compressor system as an SSP 1.0 package
//! (docs/cosim.md): the drive's crank speed into the compressor, the
//! compressor's spring load into the shell, the shell's motion back into the
//! compressor. [`REFRIGERATOR`] is the one description of the system; the
//! `.ssd` and the parameter sets (`.ssv`, the `paper` preset) are written
//! from it and from the models' variable tables, committed under
//! `systems/refrigerator/` (a test fails when they are stale) and zipped
//! with the current FMUs into `systems/refrigerator.ssp`.
//!
//! What the engines need shapes the files: libcosim reads the prefixes
//! `ssd:`, `ssc:`, `ssv:`, `osp:` literally, wants a type on every connector
//! and the step in the OSP annotation of `ssd:DefaultExperiment`, applies
//! component-level parameter bindings only and ignores FMI 2.0 enumeration
//! variables, so the sets hold none (the FMUs' start values are the preset's).

use std::io::Write;
use std::path::Path;

use compressor_suspension::export::{
    self as models, base_unit_attributes, Causality, Entry, ValueType, Variable, UNITS,
};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::MasterError;

/// A component of a system: its name and the model of the library it runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ComponentLayout {
    /// The component's name in the system.
    pub name: &'static str,
    /// The model identifier (`<identifier>.fmu` in `resources/`).
    pub model: &'static str,
    /// Outputs declared as connectors beyond the connected ones (FMPy records
    /// only connectors).
    pub observed: &'static [&'static str],
}

/// A system of the library's models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SystemLayout {
    /// The system's name (and the package's).
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its components.
    pub components: &'static [ComponentLayout],
    /// Connections `(component, output, component, input)`; each pair of
    /// name lists is connected element by element.
    pub connections: &'static [(
        &'static str,
        &'static [&'static str],
        &'static str,
        &'static [&'static str],
    )],
    /// Default stop time [s] and communication step [s].
    pub stop_time: f64,
    /// See `stop_time`.
    pub step: f64,
    /// Start values given to inputs in the parameter sets (the compressor
    /// starts at the drive's standstill, also in engines that do not pass
    /// inputs during initialisation).
    pub input_starts: &'static [(&'static str, &'static str, f64)],
    /// Strongly coupled: every component is `implementation="ModelExchange"`
    /// and integrated with the others as one ODE (in OMSimulator, one CVODE
    /// solver named in the OpenModelica annotation, at this relative
    /// tolerance).
    pub model_exchange: Option<f64>,
}

const BASE: [&str; 6] = [
    "base.Fx", "base.Fy", "base.Fz", "base.Mx", "base.My", "base.Mz",
];
const LOAD: [&str; 6] = [
    "load.Fx", "load.Fy", "load.Fz", "load.Mx", "load.My", "load.Mz",
];
const SHELL_MOTION: [&str; 12] = [
    "shell.x",
    "shell.y",
    "shell.z",
    "shell.phi",
    "shell.theta",
    "shell.psi",
    "shell.vx",
    "shell.vy",
    "shell.vz",
    "shell.omegaX",
    "shell.omegaY",
    "shell.omegaZ",
];

/// The refrigerator compressor system: drive, compressor, shell.
pub const REFRIGERATOR: SystemLayout = SystemLayout {
    name: "refrigerator",
    description: "A refrigerator compressor in its shell on grommets, driven by the thermostat's \
         on/off cycle: motor (the drive) -> compressor crank speed, compressor spring load -> \
         housing (the shell), its motion -> compressor",
    components: &[
        ComponentLayout {
            name: "motor",
            model: "CompressorDrive",
            observed: &[],
        },
        ComponentLayout {
            name: "compressor",
            model: "CompressorSuspension",
            observed: &[
                "sensor.ax",
                "sensor.ay",
                "sensor.az",
                "mount.excursion",
                "rms.objective",
            ],
        },
        ComponentLayout {
            name: "housing",
            model: "CompressorShell",
            observed: &[
                "shellSensor.ax",
                "shellSensor.ay",
                "shellSensor.az",
                "cabinet.Fx",
                "cabinet.Fy",
                "cabinet.Fz",
                "cabinet.Mx",
                "cabinet.My",
                "cabinet.Mz",
                "rms.cabinet.F",
            ],
        },
    ],
    connections: &[
        // The rate too: Model Exchange has no input derivatives, and a
        // Co-Simulation master without them (libcosim, FMPy) would otherwise
        // hold the speed over each step.
        (
            "motor",
            &["crank.speed", "crank.speedRate"],
            "compressor",
            &["crank.speed", "crank.speedRate"],
        ),
        ("compressor", &BASE, "housing", &LOAD),
        ("housing", &SHELL_MOTION, "compressor", &SHELL_MOTION),
    ],
    stop_time: 9.0,
    step: 1e-3,
    input_starts: &[
        ("compressor", "crank.speed", 0.0),
        ("compressor", "crank.speedRate", 0.0),
    ],
    model_exchange: None,
};

/// The refrigerator system strongly coupled: the same components and
/// connections, each a Model Exchange FMU, integrated as one ODE.
pub const REFRIGERATOR_ME: SystemLayout = SystemLayout {
    name: "refrigerator-me",
    description: "The refrigerator system strongly coupled: motor (the drive), compressor and \
         housing (the shell) as Model Exchange FMUs integrated together as one ODE",
    model_exchange: Some(1e-10),
    ..REFRIGERATOR
};

/// The name of the OMSimulator solver of a strongly coupled system.
const OMS_SOLVER: &str = "strong";

const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
const OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

type Xml = Writer<Vec<u8>>;

fn xml_error(e: std::io::Error) -> MasterError {
    MasterError::Experiment(format!("cannot write the SSP files: {e}"))
}

fn entry(model: &str) -> Result<&'static Entry, MasterError> {
    models::by_identifier(model).map_err(MasterError::Experiment)
}

/// The `.ssv` file of component `c` inside the package.
pub fn parameter_file(c: &ComponentLayout) -> String {
    format!("resources/{}.ssv", c.name)
}

impl SystemLayout {
    fn component(&self, name: &str) -> Result<&ComponentLayout, MasterError> {
        self.components
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| MasterError::Experiment(format!("the system has no component {name}")))
    }

    /// The connectors of component `c`: connected inputs and outputs, then
    /// the observed outputs, each once, with the model's variable.
    fn connectors(&self, c: &ComponentLayout) -> Result<Vec<Variable<()>>, MasterError> {
        let table = (entry(c.model)?.variables)();
        let mut names: Vec<&str> = Vec::new();
        for (from, outputs, to, inputs) in self.connections {
            if *to == c.name {
                names.extend(inputs.iter());
            }
            if *from == c.name {
                names.extend(outputs.iter());
            }
        }
        names.extend(c.observed.iter());
        let mut connectors = Vec::new();
        for name in names {
            if connectors.iter().any(|v: &Variable<()>| v.name == name) {
                continue;
            }
            let v = table.iter().find(|v| v.name == name).ok_or_else(|| {
                MasterError::Experiment(format!("{} has no variable {name}", c.model))
            })?;
            connectors.push(v.clone());
        }
        Ok(connectors)
    }

    /// The `SystemStructure.ssd`.
    pub fn ssd(&self) -> Result<String, MasterError> {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
            .map_err(xml_error)?;
        let mut used_units: Vec<&str> = Vec::new();
        let mut components = Vec::new();
        for c in self.components {
            let connectors = self.connectors(c)?;
            for v in &connectors {
                if !v.unit.is_empty() && !used_units.contains(&v.unit) {
                    used_units.push(v.unit);
                }
            }
            components.push((c, connectors));
        }
        for (from, outputs, to, inputs) in self.connections {
            self.component(from)?;
            self.component(to)?;
            if outputs.len() != inputs.len() {
                return Err(MasterError::Experiment(format!(
                    "{from} -> {to}: {} outputs for {} inputs",
                    outputs.len(),
                    inputs.len()
                )));
            }
        }
        let root = w
            .create_element("ssd:SystemStructureDescription")
            .with_attribute(("xmlns:ssd", SSD))
            .with_attribute(("xmlns:ssc", SSC))
            .with_attribute(("xmlns:ssv", SSV))
            .with_attribute(("xmlns:osp", OSP));
        let root = if self.model_exchange.is_some() {
            root.with_attribute(("xmlns:oms", OMS))
        } else {
            root
        };
        root.with_attribute(("version", "1.0"))
            .with_attribute(("name", self.name))
            .with_attribute((
                "generationTool",
                "compressor-suspension suspension build-ssp",
            ))
            .write_inner_content(|w| {
                w.create_element("ssd:System")
                    .with_attribute(("name", self.name))
                    .with_attribute(("description", self.description))
                    .write_inner_content(|w| {
                        w.create_element("ssd:Elements").write_inner_content(|w| {
                            for (c, connectors) in &components {
                                write_component(w, c, connectors, self.model_exchange.is_some())?;
                            }
                            Ok(())
                        })?;
                        w.create_element("ssd:Connections")
                            .write_inner_content(|w| {
                                for (from, outputs, to, inputs) in self.connections {
                                    for (o, i) in outputs.iter().zip(inputs.iter()) {
                                        w.create_element("ssd:Connection")
                                            .with_attribute(("startElement", *from))
                                            .with_attribute(("startConnector", *o))
                                            .with_attribute(("endElement", *to))
                                            .with_attribute(("endConnector", *i))
                                            .write_empty()?;
                                    }
                                }
                                Ok(())
                            })?;
                        if let Some(tolerance) = self.model_exchange {
                            let tolerance = tolerance.to_string();
                            write_oms_solver(
                                w,
                                &[
                                    ("name", OMS_SOLVER),
                                    ("method", "cvode"),
                                    ("relativeTolerance", &tolerance),
                                ],
                            )?;
                        }
                        Ok(())
                    })?;
                write_units(w, "ssd:Units", &used_units)?;
                w.create_element("ssd:DefaultExperiment")
                    .with_attribute(("startTime", "0"))
                    .with_attribute(("stopTime", self.stop_time.to_string().as_str()))
                    .write_inner_content(|w| {
                        w.create_element("ssd:Annotations")
                            .write_inner_content(|w| {
                                w.create_element("ssc:Annotation")
                                    .with_attribute(("type", "com.opensimulationplatform"))
                                    .write_inner_content(|w| {
                                        w.create_element("osp:Algorithm").write_inner_content(
                                            |w| {
                                                w.create_element("osp:FixedStepAlgorithm")
                                                    .with_attribute((
                                                        "baseStepSize",
                                                        self.step.to_string().as_str(),
                                                    ))
                                                    .write_empty()?;
                                                Ok(())
                                            },
                                        )?;
                                        Ok(())
                                    })?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
                Ok(())
            })
            .map_err(xml_error)?;
        finish(w)
    }

    /// The parameter set of component `c`: its model's parameters (but
    /// enumerations) at their start values, the `paper` preset, and the
    /// system's input starts.
    pub fn ssv(&self, c: &ComponentLayout) -> Result<String, MasterError> {
        let table = (entry(c.model)?.variables)();
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
            .map_err(xml_error)?;
        let parameters: Vec<&Variable<()>> = table
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .filter(|v| !matches!(v.value_type, ValueType::Enumeration(_)))
            .collect();
        let mut inputs = Vec::new();
        for (component, name, value) in self.input_starts.iter().filter(|s| s.0 == c.name) {
            let v = table.iter().find(|v| v.name == *name).ok_or_else(|| {
                MasterError::Experiment(format!("{component}: {} has no input {name}", c.model))
            })?;
            inputs.push((v, *value));
        }
        let mut used_units: Vec<&str> = Vec::new();
        for v in parameters
            .iter()
            .copied()
            .chain(inputs.iter().map(|(v, _)| *v))
        {
            if v.value_type == ValueType::Real
                && !v.unit.is_empty()
                && !used_units.contains(&v.unit)
            {
                used_units.push(v.unit);
            }
        }
        w.create_element("ssv:ParameterSet")
            .with_attribute(("xmlns:ssv", SSV))
            .with_attribute(("xmlns:ssc", SSC))
            .with_attribute(("version", "1.0"))
            .with_attribute(("name", "paper"))
            .write_inner_content(|w| {
                w.create_element("ssv:Parameters")
                    .write_inner_content(|w| {
                        let values = parameters
                            .iter()
                            .map(|v| (*v, v.start.unwrap_or_default()))
                            .chain(inputs.iter().map(|(v, x)| (*v, *x)));
                        for (v, value) in values {
                            write_parameter(w, v, value)?;
                        }
                        Ok(())
                    })?;
                write_units(w, "ssv:Units", &used_units)
            })
            .map_err(xml_error)?;
        finish(w)
    }

    /// Every file of the package but the FMUs: `(path, text)`.
    pub fn files(&self) -> Result<Vec<(String, String)>, MasterError> {
        let mut files = vec![(
            crate::cosim::package::SYSTEM_STRUCTURE.to_string(),
            self.ssd()?,
        )];
        for c in self.components {
            files.push((parameter_file(c), self.ssv(c)?));
        }
        Ok(files)
    }

    /// Zips the files and the FMUs from `fmu_dir` (`<Model>.fmu`) into
    /// `output`, deterministically; returns its size in bytes.
    pub fn build(&self, fmu_dir: &Path, output: &Path) -> Result<u64, MasterError> {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default());
        let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let zipped = |e: zip::result::ZipError| {
            MasterError::Experiment(format!("cannot write {}: {e}", output.display()))
        };
        for (path, text) in self.files()? {
            zip.start_file(path, options).map_err(zipped)?;
            zip.write_all(text.as_bytes())
                .map_err(|e| zipped(e.into()))?;
        }
        for c in self.components {
            let source = fmu_dir.join(format!("{}.fmu", c.model));
            let bytes =
                crate::files::read_bounded(&source, crate::files::DATA_LIMIT).map_err(|e| {
                    MasterError::input(&source, format!("{e}: run scripts/build first"))
                })?;
            // The FMUs are zips already: stored, not compressed again.
            let stored = options.compression_method(CompressionMethod::Stored);
            zip.start_file(format!("resources/{}.fmu", c.model), stored)
                .map_err(zipped)?;
            zip.write_all(&bytes).map_err(|e| zipped(e.into()))?;
        }
        let bytes = zip.finish().map_err(zipped)?.into_inner();
        crate::error::write_file(output, &bytes)?;
        Ok(bytes.len() as u64)
    }
}

/// OMSimulator's solver annotation (`oms:SimulationInformation`): on the
/// system it declares a solver, on a component it names the one it runs in.
fn write_oms_solver(w: &mut Xml, attributes: &[(&str, &str)]) -> std::io::Result<()> {
    w.create_element("ssd:Annotations")
        .write_inner_content(|w| {
            w.create_element("ssc:Annotation")
                .with_attribute(("type", "org.openmodelica"))
                .write_inner_content(|w| {
                    w.create_element("oms:Annotations")
                        .write_inner_content(|w| {
                            w.create_element("oms:SimulationInformation")
                                .with_attributes(attributes.iter().copied())
                                .write_empty()?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write_component(
    w: &mut Xml,
    c: &ComponentLayout,
    connectors: &[Variable<()>],
    model_exchange: bool,
) -> std::io::Result<()> {
    let element = w
        .create_element("ssd:Component")
        .with_attribute(("name", c.name))
        .with_attribute(("type", "application/x-fmu-sharedlibrary"))
        .with_attribute(("source", format!("resources/{}.fmu", c.model).as_str()));
    let element = if model_exchange {
        element.with_attribute(("implementation", "ModelExchange"))
    } else {
        element
    };
    element.write_inner_content(|w| {
        w.create_element("ssd:Connectors")
            .write_inner_content(|w| {
                for v in connectors {
                    let kind = if v.causality == Causality::Input {
                        "input"
                    } else {
                        "output"
                    };
                    w.create_element("ssd:Connector")
                        .with_attribute(("name", v.name))
                        .with_attribute(("kind", kind))
                        .write_inner_content(|w| {
                            let real = w.create_element("ssc:Real");
                            if v.unit.is_empty() {
                                real.write_empty()?;
                            } else {
                                real.with_attribute(("unit", v.unit)).write_empty()?;
                            }
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
        w.create_element("ssd:ParameterBindings")
            .write_inner_content(|w| {
                w.create_element("ssd:ParameterBinding")
                    .with_attribute(("source", parameter_file(c).as_str()))
                    .write_empty()?;
                Ok(())
            })?;
        if model_exchange {
            write_oms_solver(w, &[("name", OMS_SOLVER)])?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_parameter(w: &mut Xml, v: &Variable<()>, value: f64) -> std::io::Result<()> {
    w.create_element("ssv:Parameter")
        .with_attribute(("name", v.name))
        .write_inner_content(|w| {
            let text = value.to_string();
            match v.value_type {
                ValueType::Real => {
                    let mut e = w
                        .create_element("ssv:Real")
                        .with_attribute(("value", text.as_str()));
                    if !v.unit.is_empty() {
                        e = e.with_attribute(("unit", v.unit));
                    }
                    e.write_empty()?;
                }
                ValueType::Integer => {
                    w.create_element("ssv:Integer")
                        .with_attribute(("value", text.as_str()))
                        .write_empty()?;
                }
                ValueType::Boolean => {
                    w.create_element("ssv:Boolean")
                        .with_attribute(("value", if value != 0.0 { "true" } else { "false" }))
                        .write_empty()?;
                }
                ValueType::Enumeration(_) => unreachable!("the sets hold no enumerations"),
            }
            Ok(())
        })?;
    Ok(())
}

/// The unit definitions of `names`, from the models' unit table.
fn write_units(w: &mut Xml, element: &str, names: &[&str]) -> std::io::Result<()> {
    if names.is_empty() {
        return Ok(());
    }
    w.create_element(element).write_inner_content(|w| {
        for name in names {
            let Some(unit) = UNITS.iter().find(|u| u.0 == *name) else {
                continue;
            };
            w.create_element("ssc:Unit")
                .with_attribute(("name", *name))
                .write_inner_content(|w| {
                    let mut base = w.create_element("ssc:BaseUnit");
                    for (key, exponent) in base_unit_attributes(unit) {
                        base = base.with_attribute((key, exponent.as_str()));
                    }
                    base.write_empty()?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn finish(w: Xml) -> Result<String, MasterError> {
    let mut text = String::from_utf8(w.into_inner())
        .map_err(|e| MasterError::Experiment(format!("the SSP text is not UTF-8: {e}")))?;
    text.push('\n');
    Ok(text)
}
