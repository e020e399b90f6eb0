//! Build script: turns each block's variable table and structure
//! (`compressor_physics::blocks`, a build-dependency) into `<Model>.xml` and
//! `<Model>.guid` in OUT_DIR (and the FMI 3.0 description, token and
//! terminals beside them), and restricts the cdylib's exports to the
//! `fmi2*` and `fmi3*` functions.
//!
//! The description declares both interfaces, Model Exchange and
//! Co-Simulation, over the same variables. Its GUID is the first 128 bits of
//! the SHA-256 of the description written with a placeholder GUID: the same
//! interface gives the same GUID, any change a new one.

use std::io;
use std::path::PathBuf;

use compressor_physics::blocks::compressor_drive::CompressorDrive;
use compressor_physics::blocks::compressor_in_shell::CompressorInShell;
use compressor_physics::blocks::compressor_shell::CompressorShell;
use compressor_physics::blocks::compressor_suspension::CompressorSuspension;
use compressor_physics::blocks::structure::{structure, Layout, Structure, Unknown};
use compressor_physics::blocks::table::{base_unit_attributes, LOG_CATEGORIES};
use compressor_physics::blocks::{Block, Interface, Role, UnitDefinition, ValueType, Variable};
use compressor_physics::model::params::Enumeration;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

/// What the description holds in place of the GUID while it is hashed.
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let written = [
        description::<CompressorSuspension>(Layout::linear::<CompressorSuspension, 12, 6, 3, 12>()),
        description::<CompressorShell>(Layout::linear::<CompressorShell, 12, 6, 6, 6>()),
        description::<CompressorInShell>(Layout::linear::<CompressorInShell, 24, 0, 9, 0>()),
        description::<CompressorDrive>(Layout::explicit(CompressorDrive::value_dependencies)),
    ];
    for (identifier, xml, guid) in written {
        std::fs::write(out.join(format!("{identifier}.xml")), xml).expect("OUT_DIR is writable");
        std::fs::write(out.join(format!("{identifier}.guid")), guid).expect("OUT_DIR is writable");
    }
    let written3 = [
        description3::<CompressorSuspension>(Layout::linear::<CompressorSuspension, 12, 6, 3, 12>()),
        description3::<CompressorShell>(Layout::linear::<CompressorShell, 12, 6, 6, 6>()),
        description3::<CompressorInShell>(Layout::linear::<CompressorInShell, 24, 0, 9, 0>()),
        description3::<CompressorDrive>(Layout::explicit(CompressorDrive::value_dependencies)),
    ];
    for (identifier, xml, token) in written3 {
        std::fs::write(out.join(format!("{identifier}.fmi3.xml")), xml)
            .expect("OUT_DIR is writable");
        std::fs::write(out.join(format!("{identifier}.fmi3.token")), token)
            .expect("OUT_DIR is writable");
    }
    for (identifier, xml) in [
        terminals::<CompressorSuspension>(),
        terminals::<CompressorShell>(),
        terminals::<CompressorInShell>(),
        terminals::<CompressorDrive>(),
    ] {
        std::fs::write(out.join(format!("{identifier}.terminals.xml")), xml)
            .expect("OUT_DIR is writable");
    }

    // Export only the FMI functions, and stay mapped after dlclose so that
    // thread-local destructors registered by the library never dangle.
    let script = out.join("exports.map");
    std::fs::write(
        &script,
        "{\n  global: fmi2*; fmi3*;\n  local: callback_log; *;\n};\n",
    )
    .expect("OUT_DIR is writable");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!(
            "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
            script.display()
        );
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}

/// The identifier, description and GUID of block `B`.
fn description<B: Block>(layout: Layout<B::Value>) -> (&'static str, String, String) {
    let interface = B::interface();
    let structure = structure(&interface.variables, &layout);
    let text = write(interface, &structure, GUID_PLACEHOLDER).expect("the description is writable");
    let guid = guid_of(&text);
    (
        interface.identifier,
        text.replacen(GUID_PLACEHOLDER, &guid, 1),
        guid,
    )
}

/// The identifier, FMI 3.0 description and instantiation token of block `B`.
fn description3<B: Block>(layout: Layout<B::Value>) -> (&'static str, String, String) {
    let interface = B::interface();
    let structure = structure(&interface.variables, &layout);
    let text =
        write3(interface, &structure, GUID_PLACEHOLDER).expect("the description is writable");
    let token = guid_of(&text);
    (
        interface.identifier,
        text.replacen(GUID_PLACEHOLDER, &token, 1),
        token,
    )
}

/// The GUID of a description written with [`GUID_PLACEHOLDER`], formatted
/// as `{8-4-4-4-12}`.
fn guid_of(text_with_placeholder: &str) -> String {
    let digest = Sha256::digest(text_with_placeholder.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// An XML document: the declaration, then what `body` writes, indented
/// by two spaces, with a final newline.
fn document(
    body: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<&mut Writer<Vec<u8>>>,
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    body(&mut w)?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

fn number(value: f64) -> String {
    format!("{value}")
}

/// The attributes every interface element shares.
fn common_flags(identifier: &str) -> [(&str, &str); 6] {
    [
        ("modelIdentifier", identifier),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
    ]
}

fn write<V: Copy + PartialEq + 'static>(
    interface: &Interface<Role<V>>,
    structure: &Structure,
    guid: &str,
) -> io::Result<String> {
    let capabilities = interface.capabilities;
    // Value references stay the table's indices; the declaration order
    // puts each state before its derivative, and the indices follow it.
    let order = structure.declaration_order(interface.variables.len());
    let mut position = vec![0; order.len()];
    for (declared, index) in order.iter().enumerate() {
        position[*index] = declared;
    }
    let structure = &structure.renumbered(&position);
    document(|w| {
        let derivative_order = capabilities.max_output_derivative_order.to_string();
        w.create_element("fmiModelDescription")
            .with_attribute(("fmiVersion", "2.0"))
            .with_attribute(("modelName", interface.identifier))
            .with_attribute(("guid", guid))
            .with_attribute(("description", interface.description))
            .with_attribute(("generationTool", "compressor-suspension build.rs"))
            .with_attribute(("variableNamingConvention", "structured"))
            .with_attribute(("numberOfEventIndicators", "0"))
            .write_inner_content(|w| {
                w.create_element("ModelExchange")
                    .with_attributes(common_flags(interface.identifier))
                    .with_attribute(("completedIntegratorStepNotNeeded", "true"))
                    .with_attribute(("providesDirectionalDerivative", "true"))
                    .write_empty()?;
                w.create_element("CoSimulation")
                    .with_attributes(common_flags(interface.identifier))
                    .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                    .with_attribute((
                        "canInterpolateInputs",
                        if capabilities.can_interpolate_inputs {
                            "true"
                        } else {
                            "false"
                        },
                    ))
                    .with_attribute(("maxOutputDerivativeOrder", derivative_order.as_str()))
                    .with_attribute(("canRunAsynchronuously", "false"))
                    .with_attribute(("providesDirectionalDerivative", "true"))
                    .write_empty()?;
                write_units(w, &interface.units)?;
                write_types(w, interface.enumerations)?;
                write_logging_and_experiment(w, capabilities.stop_time)?;
                w.create_element("ModelVariables")
                    .write_inner_content(|w| {
                        for (declared, index) in order.iter().enumerate() {
                            let v = &interface.variables[*index];
                            write_variable(w, *index, v, structure.derivative_of(declared))?;
                        }
                        Ok(())
                    })?;
                write_structure(w, structure)
            })
    })
}

/// `<LogCategories>` and `<DefaultExperiment>`, the same in FMI 2.0 and 3.0.
fn write_logging_and_experiment(w: &mut Writer<Vec<u8>>, stop_time: f64) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in LOG_CATEGORIES {
            w.create_element("Category")
                .with_attribute(("name", *name))
                .with_attribute(("description", *description))
                .write_empty()?;
        }
        Ok(())
    })?;
    w.create_element("DefaultExperiment")
        .with_attribute(("startTime", "0"))
        .with_attribute(("stopTime", number(stop_time).as_str()))
        .with_attribute(("stepSize", "0.001"))
        .write_empty()?;
    Ok(())
}

/// `<UnitDefinitions>`, the same in FMI 2.0 and 3.0.
fn write_units(w: &mut Writer<Vec<u8>>, units: &[UnitDefinition]) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for unit in units {
                let (name, _, displays) = unit;
                w.create_element("Unit")
                    .with_attribute(("name", *name))
                    .write_inner_content(|w| {
                        let mut base = w.create_element("BaseUnit");
                        for (key, exponent) in base_unit_attributes(unit) {
                            base = base.with_attribute((key, exponent.as_str()));
                        }
                        base.write_empty()?;
                        for (display, factor) in *displays {
                            w.create_element("DisplayUnit")
                                .with_attribute(("name", *display))
                                .with_attribute(("factor", number(*factor).as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// An enumeration's `<Item>`s, the same in FMI 2.0 and 3.0.
fn write_items(w: &mut Writer<Vec<u8>>, e: &Enumeration) -> io::Result<()> {
    for (i, (name, description)) in e.items.iter().enumerate() {
        w.create_element("Item")
            .with_attribute(("name", *name))
            .with_attribute(("value", (e.first + i as i32).to_string().as_str()))
            .with_attribute(("description", *description))
            .write_empty()?;
    }
    Ok(())
}

fn write_types(w: &mut Writer<Vec<u8>>, enumerations: &[&Enumeration]) -> io::Result<()> {
    // The schema wants at least one type in a <TypeDefinitions>.
    if enumerations.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for e in enumerations {
                w.create_element("SimpleType")
                    .with_attribute(("name", e.type_name))
                    .write_inner_content(|w| {
                        w.create_element("Enumeration")
                            .write_inner_content(|w| write_items(w, e))?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable<S: 'static>(
    w: &mut Writer<Vec<u8>>,
    value_reference: usize,
    v: &Variable<S>,
    derivative_of: Option<usize>,
) -> io::Result<()> {
    let reference = value_reference.to_string();
    let mut element = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name))
        .with_attribute(("valueReference", reference.as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", v.causality.as_str()))
        .with_attribute(("variability", v.variability.as_str()));
    if let Some(initial) = v.initial() {
        element = element.with_attribute(("initial", initial));
    }
    element.write_inner_content(|w| {
        let (tag, declared) = match v.value_type {
            ValueType::Real => ("Real", None),
            ValueType::Integer => ("Integer", None),
            ValueType::Boolean => ("Boolean", None),
            ValueType::Enumeration(e) => ("Enumeration", Some(e.type_name)),
        };
        let mut inner = w.create_element(tag);
        if let Some(declared) = declared {
            inner = inner.with_attribute(("declaredType", declared));
        }
        if !v.unit.is_empty() {
            inner = inner.with_attribute(("unit", v.unit));
        }
        if let Some(display) = v.display_unit {
            inner = inner.with_attribute(("displayUnit", display));
        }
        if let (Some((min, max)), ValueType::Real | ValueType::Integer) = (v.range, v.value_type) {
            inner = inner
                .with_attribute(("min", number(min).as_str()))
                .with_attribute(("max", number(max).as_str()));
        }
        if let Some(start) = v.start {
            let text = match v.value_type {
                ValueType::Boolean => (start != 0.0).to_string(),
                ValueType::Real => number(start),
                ValueType::Integer | ValueType::Enumeration(_) => format!("{}", start as i64),
            };
            inner = inner.with_attribute(("start", text.as_str()));
        }
        // The state this variable is the derivative of (indices are 1-based).
        let derivative = derivative_of.map(|state| (state + 1).to_string());
        if let Some(state) = &derivative {
            inner = inner.with_attribute(("derivative", state.as_str()));
        }
        inner.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// `<Unknown>` elements of `list`, indices and dependencies 1-based.
fn write_unknowns(w: &mut Writer<Vec<u8>>, tag: &str, list: &[Unknown]) -> io::Result<()> {
    w.create_element(tag).write_inner_content(|w| {
        for unknown in list {
            let dependencies = unknown
                .dependencies
                .iter()
                .map(|i| (i + 1).to_string())
                .collect::<Vec<_>>()
                .join(" ");
            w.create_element("Unknown")
                .with_attribute(("index", (unknown.index + 1).to_string().as_str()))
                .with_attribute(("dependencies", dependencies.as_str()))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_structure(w: &mut Writer<Vec<u8>>, structure: &Structure) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            write_unknowns(w, "Outputs", &structure.outputs)?;
            if !structure.derivatives.is_empty() {
                write_unknowns(w, "Derivatives", &structure.derivatives)?;
            }
            write_unknowns(w, "InitialUnknowns", &structure.initial_unknowns)
        })?;
    Ok(())
}

// ---------------------------------------------------------------------------
// FMI 3.0: the same tables in 3.0's form. Variables are typed elements
// (`Float64`, `Int32`, `Boolean`, `Enumeration`), `derivative` and
// `<ModelStructure>` name value references, enumerations are
// `EnumerationType`s, and the capabilities are 3.0's (no input
// derivatives: inputs hold over a Co-Simulation step). Units reach the
// variables through declared `Float64Type`s, one per unit and display unit,
// as in Reference-FMUs: the `fmi` crate's FMI 3.0 reader (fmi-schema 0.8,
// and so fmi-sim) refuses a `unit` attribute on a variable, which the
// standard allows, and every importer resolves a declared type's unit.

/// The attributes both FMI 3.0 interface elements share.
fn common_flags3(identifier: &str) -> [(&str, &str); 7] {
    [
        ("modelIdentifier", identifier),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "true"),
        ("providesAdjointDerivatives", "true"),
    ]
}

fn write3<V: Copy + PartialEq + 'static>(
    interface: &Interface<Role<V>>,
    structure: &Structure,
    token: &str,
) -> io::Result<String> {
    let capabilities = interface.capabilities;
    document(|w| {
        let derivative_order = capabilities.max_output_derivative_order.to_string();
        w.create_element("fmiModelDescription")
            .with_attribute(("fmiVersion", "3.0"))
            .with_attribute(("modelName", interface.identifier))
            .with_attribute(("instantiationToken", token))
            .with_attribute(("description", interface.description))
            .with_attribute(("generationTool", "compressor-suspension build.rs"))
            .with_attribute(("variableNamingConvention", "structured"))
            .write_inner_content(|w| {
                w.create_element("ModelExchange")
                    .with_attributes(common_flags3(interface.identifier))
                    .with_attribute(("needsCompletedIntegratorStep", "false"))
                    .write_empty()?;
                w.create_element("CoSimulation")
                    .with_attributes(common_flags3(interface.identifier))
                    .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                    .with_attribute(("maxOutputDerivativeOrder", derivative_order.as_str()))
                    .with_attribute(("providesIntermediateUpdate", "false"))
                    .with_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"))
                    .with_attribute(("hasEventMode", "false"))
                    .write_empty()?;
                write_units(w, &interface.units)?;
                write_types3(w, &interface.variables, interface.enumerations)?;
                write_logging_and_experiment(w, capabilities.stop_time)?;
                w.create_element("ModelVariables")
                    .write_inner_content(|w| {
                        for (index, v) in interface.variables.iter().enumerate() {
                            write_variable3(w, index, v, structure.derivative_of(index))?;
                        }
                        Ok(())
                    })?;
                write_structure3(w, structure)
            })
    })
}

/// The name of the declared type of a real variable in `unit`, shown in
/// `display` when given.
fn float_type_name(unit: &str, display: Option<&str>) -> String {
    match display {
        Some(display) => format!("{unit} ({display})"),
        None => unit.to_string(),
    }
}

/// Each distinct (unit, display unit) of the real variables with a unit,
/// in order of first use.
fn float_types<S>(variables: &[Variable<S>]) -> Vec<(&'static str, Option<&'static str>)> {
    let mut types = Vec::new();
    for v in variables {
        let unit = (v.unit, v.display_unit);
        if v.value_type == ValueType::Real && !v.unit.is_empty() && !types.contains(&unit) {
            types.push(unit);
        }
    }
    types
}

fn write_types3<S>(
    w: &mut Writer<Vec<u8>>,
    variables: &[Variable<S>],
    enumerations: &[&Enumeration],
) -> io::Result<()> {
    let floats = float_types(variables);
    if enumerations.is_empty() && floats.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for (unit, display) in &floats {
                let name = float_type_name(unit, *display);
                let mut element = w
                    .create_element("Float64Type")
                    .with_attribute(("name", name.as_str()))
                    .with_attribute(("unit", *unit));
                if let Some(display) = display {
                    element = element.with_attribute(("displayUnit", *display));
                }
                element.write_empty()?;
            }
            for e in enumerations {
                w.create_element("EnumerationType")
                    .with_attribute(("name", e.type_name))
                    .write_inner_content(|w| write_items(w, e))?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable3<S: 'static>(
    w: &mut Writer<Vec<u8>>,
    value_reference: usize,
    v: &Variable<S>,
    derivative_of: Option<usize>,
) -> io::Result<()> {
    let (tag, declared) = match v.value_type {
        ValueType::Real if !v.unit.is_empty() => {
            ("Float64", Some(float_type_name(v.unit, v.display_unit)))
        }
        ValueType::Real => ("Float64", None),
        ValueType::Integer => ("Int32", None),
        ValueType::Boolean => ("Boolean", None),
        ValueType::Enumeration(e) => ("Enumeration", Some(e.type_name.to_string())),
    };
    let reference = value_reference.to_string();
    let mut element = w
        .create_element(tag)
        .with_attribute(("name", v.name))
        .with_attribute(("valueReference", reference.as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", v.causality.as_str()))
        .with_attribute(("variability", v.variability.as_str()));
    if let Some(initial) = v.initial() {
        element = element.with_attribute(("initial", initial));
    }
    if let Some(declared) = &declared {
        element = element.with_attribute(("declaredType", declared.as_str()));
    }
    if let (Some((min, max)), ValueType::Real | ValueType::Integer) = (v.range, v.value_type) {
        let (min, max) = match v.value_type {
            ValueType::Integer => (format!("{}", min as i64), format!("{}", max as i64)),
            _ => (number(min), number(max)),
        };
        element = element
            .with_attribute(("min", min.as_str()))
            .with_attribute(("max", max.as_str()));
    }
    if let Some(start) = v.start {
        let text = match v.value_type {
            ValueType::Boolean => (start != 0.0).to_string(),
            ValueType::Real => number(start),
            ValueType::Integer | ValueType::Enumeration(_) => format!("{}", start as i64),
        };
        element = element.with_attribute(("start", text.as_str()));
    }
    // The state this variable is the derivative of, by value reference.
    let derivative = derivative_of.map(|state| state.to_string());
    if let Some(state) = &derivative {
        element = element.with_attribute(("derivative", state.as_str()));
    }
    element.write_empty()?;
    Ok(())
}

/// `<tag>` elements of `list`, by value reference.
fn write_unknowns3(w: &mut Writer<Vec<u8>>, tag: &str, list: &[Unknown]) -> io::Result<()> {
    for unknown in list {
        let dependencies = unknown
            .dependencies
            .iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(" ");
        w.create_element(tag)
            .with_attribute(("valueReference", unknown.index.to_string().as_str()))
            .with_attribute(("dependencies", dependencies.as_str()))
            .write_empty()?;
    }
    Ok(())
}

fn write_structure3(w: &mut Writer<Vec<u8>>, structure: &Structure) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            write_unknowns3(w, "Output", &structure.outputs)?;
            write_unknowns3(w, "ContinuousStateDerivative", &structure.derivatives)?;
            write_unknowns3(w, "InitialUnknown", &structure.initial_unknowns)
        })?;
    Ok(())
}

/// The identifier and `terminalsAndIcons.xml` of block `B`: each of its
/// ports ([`Block::TERMINALS`]) as a terminal whose members match the other
/// end's by name (`matchingRule="plug"`).
fn terminals<B: Block>() -> (&'static str, String) {
    let interface = B::interface();
    let write = || -> io::Result<String> {
        document(|w| {
            w.create_element("fmiTerminalsAndIcons")
                .with_attribute(("fmiVersion", "3.0"))
                .write_inner_content(|w| {
                    w.create_element("Terminals").write_inner_content(|w| {
                        for terminal in B::TERMINALS {
                            w.create_element("Terminal")
                                .with_attribute(("name", terminal.name))
                                .with_attribute(("matchingRule", "plug"))
                                .with_attribute(("terminalKind", terminal.kind))
                                .with_attribute(("description", terminal.description))
                                .write_inner_content(|w| {
                                    for (v, member) in terminal.members(&interface.variables) {
                                        w.create_element("TerminalMemberVariable")
                                            .with_attribute(("variableName", v.name))
                                            .with_attribute(("memberName", member))
                                            .with_attribute(("variableKind", "signal"))
                                            .write_empty()?;
                                    }
                                    Ok(())
                                })?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })
        })
    };
    (
        interface.identifier,
        write().expect("the terminals are writable"),
    )
}
