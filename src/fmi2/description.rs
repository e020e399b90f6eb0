//! Writes a model's `modelDescription.xml` from its [`Interface`], with a
//! GUID that is a fingerprint of everything else in the file. Used by
//! `build.rs`, once per model.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi2::fingerprint::{guid_of, GUID_PLACEHOLDER};
use crate::fmi2::table::{
    base_unit_attributes, dependency_references, Causality, Interface, UnitDefinition, ValueType,
    Variable, LOG_CATEGORIES,
};
use compressor_physics::model::params::Enumeration;

/// The model description of `interface` and its GUID.
pub fn model_description<S: PartialEq + 'static>(
    interface: &Interface<S>,
) -> io::Result<(String, String)> {
    let text = write_with_guid(interface, GUID_PLACEHOLDER)?;
    let guid = guid_of(&text);
    Ok((text.replacen(GUID_PLACEHOLDER, &guid, 1), guid))
}

fn number(value: f64) -> String {
    format!("{value}")
}

/// `initial` as the standard's defaults would give it, written out explicitly.
fn initial<S: 'static>(v: &Variable<S>) -> Option<&'static str> {
    match v.causality {
        Causality::Parameter => Some("exact"),
        Causality::CalculatedParameter | Causality::Output => Some("calculated"),
        // FMI 2.0.2 §2.2.7: no initial attribute on inputs and the independent variable.
        Causality::Input | Causality::Independent => None,
    }
}

fn write_with_guid<S: PartialEq + 'static>(
    interface: &Interface<S>,
    guid: &str,
) -> io::Result<String> {
    let capabilities = interface.capabilities;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", "2.0"))
        .with_attribute(("modelName", interface.identifier))
        .with_attribute(("guid", guid))
        .with_attribute(("description", interface.description))
        .with_attribute(("generationTool", "compressor-suspension build.rs"))
        .with_attribute(("variableNamingConvention", "structured"))
        .with_attribute(("numberOfEventIndicators", "0"))
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", interface.identifier))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                .with_attribute((
                    "canInterpolateInputs",
                    if capabilities.can_interpolate_inputs {
                        "true"
                    } else {
                        "false"
                    },
                ))
                .with_attribute((
                    "maxOutputDerivativeOrder",
                    capabilities
                        .max_output_derivative_order
                        .to_string()
                        .as_str(),
                ))
                .with_attribute(("canRunAsynchronuously", "false"))
                .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                .with_attribute(("canGetAndSetFMUstate", "true"))
                .with_attribute(("canSerializeFMUstate", "true"))
                .with_attribute(("providesDirectionalDerivative", "false"))
                .write_empty()?;
            write_units(w, interface.units)?;
            write_types(w, interface.enumerations)?;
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
                .with_attribute(("stopTime", number(capabilities.stop_time).as_str()))
                .with_attribute(("stepSize", "0.001"))
                .write_empty()?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for (index, v) in interface.variables.iter().enumerate() {
                        write_variable(w, index, v)?;
                    }
                    Ok(())
                })?;
            write_structure(w, interface.variables)
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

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
                        w.create_element("Enumeration").write_inner_content(|w| {
                            for (i, (name, description)) in e.items.iter().enumerate() {
                                w.create_element("Item")
                                    .with_attribute(("name", *name))
                                    .with_attribute((
                                        "value",
                                        (e.first + i as i32).to_string().as_str(),
                                    ))
                                    .with_attribute(("description", *description))
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable<S: 'static>(
    w: &mut Writer<Vec<u8>>,
    index: usize,
    v: &Variable<S>,
) -> io::Result<()> {
    let reference = index.to_string();
    let mut element = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name))
        .with_attribute(("valueReference", reference.as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", v.causality.as_str()))
        .with_attribute(("variability", v.variability.as_str()));
    if let Some(initial) = initial(v) {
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
        inner.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn write_structure<S: PartialEq + 'static>(
    w: &mut Writer<Vec<u8>>,
    variables: &[Variable<S>],
) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for (i, v) in variables.iter().enumerate() {
                    if v.causality == Causality::Output {
                        // The inputs it depends on directly (indices are 1-based).
                        let dependencies = dependency_references(variables, v)
                            .map_err(io::Error::other)?
                            .iter()
                            .map(|vr| (vr + 1).to_string())
                            .collect::<Vec<_>>()
                            .join(" ");
                        w.create_element("Unknown")
                            .with_attribute(("index", (i + 1).to_string().as_str()))
                            .with_attribute(("dependencies", dependencies.as_str()))
                            .write_empty()?;
                    }
                }
                Ok(())
            })?;
            // Initial unknowns depend on the inputs and the exact-initialised
            // parameters: no dependencies attribute means "all of them".
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for (i, v) in variables.iter().enumerate() {
                        let calculated = matches!(
                            v.causality,
                            Causality::CalculatedParameter | Causality::Output
                        );
                        if calculated {
                            w.create_element("Unknown")
                                .with_attribute(("index", (i + 1).to_string().as_str()))
                                .write_empty()?;
                        }
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}
