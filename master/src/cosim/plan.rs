//! The wiring of a system, checked against its FMUs: every connection from
//! an output to an input of matching type, with the unit conversion and the
//! declared linear transformation folded into one `factor`, `offset`; and
//! the two orders the master needs:
//!
//! * **signal order**: a component comes after every component that feeds
//!   it through an output that depends directly (`<ModelStructure>`) on a
//!   connected input of the feeding component, so that setting the inputs in
//!   this order gives consistent outputs at a communication point. A cycle
//!   (a component included) is an algebraic loop and is refused.
//! * **Gauss–Seidel step order**: a component steps after every component
//!   that feeds it through an output that does not depend directly on the
//!   feeding component's inputs (a state: its value at the step's end is
//!   known once that component has stepped, and the later one interpolates
//!   it). Components in a cycle of such connections keep the file order.

use crate::cosim::ssd::{
    Connection, ConnectorKind, ConnectorType, Implementation, SystemDescription, Unit,
};
use crate::files::quoted;
use crate::importer::description::{Causality, ValueKind};
use crate::{Fmu, MasterError};

/// One checked connection: `target.input = factor * source.output + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Source component (index into the system's components).
    pub source: usize,
    /// Source output's name.
    pub output: String,
    /// Destination component.
    pub target: usize,
    /// Destination input's name.
    pub input: String,
    /// Unit conversion and transformation, `end = factor * start + offset`.
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

/// A system's checked connections and orders.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Component names, in file order.
    pub names: Vec<String>,
    /// The connections.
    pub links: Vec<Link>,
    /// Components in signal order.
    pub signal_order: Vec<usize>,
    /// Components in Gauss–Seidel step order.
    pub step_order: Vec<usize>,
    /// Per component: whether a connected output depends directly on a
    /// connected input (its outputs must be read again once its inputs are set).
    pub feeds_through: Vec<bool>,
    /// Per component: whether it runs as Model Exchange, in the system's
    /// strongly coupled part (`implementation="ModelExchange"`).
    pub model_exchange: Vec<bool>,
}

/// `component.connector` for messages.
fn end(system: &SystemDescription, component: usize, connector: &str) -> String {
    format!("{}.{connector}", system.components[component].name)
}

/// The unit of `connector` of component `c`: its FMU variable's. A unit the
/// .ssd declares for the connector must be the same (the FMU's values are in
/// its own unit; the master converts between the FMUs).
fn unit_of(
    system: &SystemDescription,
    fmu: &Fmu,
    c: usize,
    connector: &str,
) -> Result<Option<String>, String> {
    let own = fmu.info.variable(connector).and_then(|v| v.unit.clone());
    let declared = system.components[c]
        .connectors
        .iter()
        .find(|k| k.name == connector)
        .and_then(|k| match &k.value_type {
            ConnectorType::Real(unit) => unit.clone(),
            _ => None,
        });
    match (&declared, &own) {
        (Some(d), own) if Some(d) != own.as_ref() => Err(format!(
            "the .ssd declares {}.{connector} in {d}, the FMU in {}",
            system.components[c].name,
            own.as_deref().unwrap_or("no unit")
        )),
        _ => Ok(own),
    }
}

/// Refuses a unit the .ssd defines under a name an FMU defines otherwise:
/// one name, two units, and values would be converted by the wrong one.
fn same_units(system: &SystemDescription, fmus: &[Fmu]) -> Result<(), String> {
    for unit in &system.units {
        for (component, fmu) in system.components.iter().zip(fmus) {
            let Some(own) = fmu.info.units.iter().find(|u| u.name == unit.name) else {
                continue;
            };
            if !unit.same_as(own) {
                return Err(format!(
                    "unit {} is {} in the .ssd but {} in the FMU of component {}: \
                     define it as the FMU does or give it another name",
                    quoted(&unit.name),
                    unit.definition(),
                    own.definition(),
                    quoted(&component.name)
                ));
            }
        }
    }
    Ok(())
}

/// `(factor, offset)` from `from` to `to`; an error names what is missing or incompatible.
fn conversion(system: &SystemDescription, from: &str, to: &str) -> Result<(f64, f64), String> {
    if from == to {
        return Ok((1.0, 0.0));
    }
    let find = |name: &str| -> Result<&Unit, String> {
        system
            .unit(name)
            .ok_or_else(|| format!("unit '{name}' is not defined in the .ssd's ssd:Units"))
    };
    let (a, b) = (find(from)?, find(to)?);
    if a.exponents != b.exponents {
        return Err(format!("units '{from}' and '{to}' are incompatible"));
    }
    // value_SI = factor * value + offset on both sides.
    Ok((a.factor / b.factor, (a.offset - b.offset) / b.factor))
}

impl Plan {
    /// Checks `system`'s connections against `fmus` (in component order).
    pub fn new(system: &SystemDescription, fmus: &[Fmu]) -> Result<Plan, MasterError> {
        same_units(system, fmus).map_err(MasterError::Experiment)?;
        let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
        for (k, name) in names.iter().enumerate() {
            if names[..k].contains(name) {
                return Err(MasterError::Experiment(format!(
                    "two components are named '{name}'"
                )));
            }
            if name.contains('.') || name.is_empty() {
                return Err(MasterError::Experiment(format!(
                    "component name '{name}' must be non-empty and without '.' \
                     (recorded values are named component.variable)"
                )));
            }
        }
        let model_exchange = system
            .components
            .iter()
            .map(|c| c.implementation == Implementation::ModelExchange)
            .collect::<Vec<bool>>();
        for (k, component) in system.components.iter().enumerate() {
            let info = &fmus[k].info;
            let refuse = |why: String| {
                MasterError::Experiment(format!("component '{}': {why}", component.name))
            };
            if model_exchange[k] {
                if info.me_identifier.is_none() {
                    return Err(refuse(
                        "the system asks for ModelExchange, and its FMU has no <ModelExchange>"
                            .to_string(),
                    ));
                }
                if info.event_indicators > 0 {
                    return Err(refuse(format!(
                        "its FMU has {} event indicators; the strongly coupled master handles \
                         time events only: run it as CoSimulation",
                        info.event_indicators
                    )));
                }
            } else if info.cs_identifier.is_none() {
                return Err(refuse(
                    "its FMU has no <CoSimulation>: give the component \
                     implementation=\"ModelExchange\""
                        .to_string(),
                ));
            }
        }
        let index = |name: &str| -> Result<usize, MasterError> {
            names.iter().position(|n| n == name).ok_or_else(|| {
                MasterError::Experiment(format!(
                    "a connection names the component '{name}', which the system does not have \
                     (it has {})",
                    names.join(", ")
                ))
            })
        };
        let mut links = Vec::with_capacity(system.connections.len());
        for written in &system.connections {
            // SSP 1.0: start and end do not say which way the data flows; a
            // connection written from an input to an output is read the other way.
            let causality =
                |element: &str, connector: &str| -> Result<Option<Causality>, MasterError> {
                    Ok(fmus[index(element)?]
                        .info
                        .variable(connector)
                        .map(|v| v.causality))
                };
            let reversed = causality(&written.start_element, &written.start_connector)?
                == Some(Causality::Input)
                && causality(&written.end_element, &written.end_connector)?
                    == Some(Causality::Output);
            if reversed && written.transformation.is_some() {
                return Err(MasterError::Experiment(format!(
                    "connection {}.{} -> {}.{}: a linear transformation on a connection written \
                     from the input to the output is ambiguous; write it from the output",
                    written.start_element,
                    written.start_connector,
                    written.end_element,
                    written.end_connector
                )));
            }
            let turned;
            let c = if reversed {
                turned = Connection {
                    start_element: written.end_element.clone(),
                    start_connector: written.end_connector.clone(),
                    end_element: written.start_element.clone(),
                    end_connector: written.start_connector.clone(),
                    transformation: None,
                };
                &turned
            } else {
                written
            };
            let (source, target) = (index(&c.start_element)?, index(&c.end_element)?);
            let from = end(system, source, &c.start_connector);
            let to = end(system, target, &c.end_connector);
            let refuse =
                |why: String| MasterError::Experiment(format!("connection {from} -> {to}: {why}"));
            let output = fmus[source]
                .variable(&c.start_connector)
                .map_err(|e| refuse(e.to_string()))?;
            let input = fmus[target]
                .variable(&c.end_connector)
                .map_err(|e| refuse(e.to_string()))?;
            if output.causality != Causality::Output {
                return Err(refuse(format!("{from} is not an output")));
            }
            if input.causality != Causality::Input {
                return Err(refuse(format!("{to} is not an input")));
            }
            for (name, declared, kind) in [
                (
                    &from,
                    system.components[source]
                        .connectors
                        .iter()
                        .find(|k| k.name == c.start_connector),
                    ConnectorKind::Output,
                ),
                (
                    &to,
                    system.components[target]
                        .connectors
                        .iter()
                        .find(|k| k.name == c.end_connector),
                    ConnectorKind::Input,
                ),
            ] {
                if let Some(k) = declared.filter(|k| k.kind != kind) {
                    return Err(refuse(format!(
                        "the .ssd declares {name} as {:?}, the FMU as {kind:?}",
                        k.kind
                    )));
                }
            }
            for (name, c, variable) in [(&from, source, output), (&to, target, input)] {
                let declared = system.components[c]
                    .connectors
                    .iter()
                    .find(|k| format!("{}.{}", system.components[c].name, k.name) == *name);
                let matches = |kind: ValueKind| match declared.map(|k| &k.value_type) {
                    None | Some(ConnectorType::Unspecified) => true,
                    Some(ConnectorType::Real(_)) => kind == ValueKind::Real,
                    Some(ConnectorType::Integer) => kind == ValueKind::Integer,
                    Some(ConnectorType::Boolean) => kind == ValueKind::Boolean,
                    Some(ConnectorType::String) => kind == ValueKind::String,
                    Some(ConnectorType::Enumeration) => kind == ValueKind::Enumeration,
                };
                if !matches(variable.kind) {
                    let declared = declared.map_or("", |k| k.value_type.name());
                    return Err(refuse(format!(
                        "the .ssd declares {name} as {declared}, the FMU as {}",
                        variable.kind.as_str()
                    )));
                }
            }
            if output.kind != ValueKind::Real || input.kind != ValueKind::Real {
                return Err(refuse(format!(
                    "{from} is {} and {to} is {}: only Real connections are supported",
                    output.kind.as_str(),
                    input.kind.as_str()
                )));
            }
            let units = (
                unit_of(system, &fmus[source], source, &c.start_connector).map_err(refuse)?,
                unit_of(system, &fmus[target], target, &c.end_connector).map_err(refuse)?,
            );
            let (mut factor, mut offset) = match &units {
                (Some(a), Some(b)) => conversion(system, a, b)
                    .map_err(|why| refuse(format!("{from} is in {a} and {to} in {b}: {why}")))?,
                _ => (1.0, 0.0),
            };
            if let Some(t) = c.transformation {
                // SSP 1.0 §4.5.2.1: the unit conversion first, then the
                // transformation: end = tf (fc start + oc) + to.
                offset = t.factor * offset + t.offset;
                factor *= t.factor;
            }
            links.push(Link {
                source,
                output: c.start_connector.clone(),
                target,
                input: c.end_connector.clone(),
                factor,
                offset,
            });
        }
        let mut inputs_fed = vec![Vec::new(); names.len()];
        for l in &links {
            if inputs_fed[l.target].contains(&l.input) {
                return Err(MasterError::Experiment(format!(
                    "{} is the end of two connections",
                    end(system, l.target, &l.input)
                )));
            }
            inputs_fed[l.target].push(l.input.clone());
        }
        // An output that depends directly on a connected input of its component.
        let direct = |l: &Link| {
            let fed = &inputs_fed[l.source];
            fmus[l.source]
                .info
                .direct_inputs(&l.output)
                .iter()
                .any(|i| fed.contains(i))
        };
        // Signal order: A before B when A feeds B through an output that
        // depends directly on A's inputs (A's must be set first).
        let signal_edges: Vec<(usize, usize)> = links
            .iter()
            .filter(|l| direct(l))
            .map(|l| (l.source, l.target))
            .collect();
        let signal_order = topological(names.len(), &signal_edges).map_err(|cycle| {
            MasterError::Experiment(format!(
                "algebraic loop: {} feed each other through outputs that depend directly on \
                 their inputs; the master cannot order them",
                cycle
                    .iter()
                    .map(|c| names[*c].as_str())
                    .collect::<Vec<_>>()
                    .join(" -> ")
            ))
        })?;
        // Step order: A before B when A feeds B through a state output.
        let step_edges: Vec<(usize, usize)> = links
            .iter()
            .filter(|l| !direct(l))
            .map(|l| (l.source, l.target))
            .collect();
        let step_order = ordered_breaking_cycles(names.len(), &step_edges);
        let feeds_through = (0..names.len())
            .map(|k| links.iter().any(|l| l.source == k && direct(l)))
            .collect();
        Ok(Plan {
            names,
            links,
            signal_order,
            step_order,
            feeds_through,
            model_exchange,
        })
    }
}

/// A topological order of `0..n` under `edges` (a before b), ties in index
/// order; or the nodes of a cycle.
fn topological(n: usize, edges: &[(usize, usize)]) -> Result<Vec<usize>, Vec<usize>> {
    if let Some((a, _)) = edges.iter().find(|(a, b)| a == b) {
        return Err(vec![*a, *a]);
    }
    let mut order = Vec::with_capacity(n);
    let mut placed = vec![false; n];
    while order.len() < n {
        let next = (0..n).find(|&b| !placed[b] && edges.iter().all(|&(a, t)| t != b || placed[a]));
        match next {
            Some(b) => {
                placed[b] = true;
                order.push(b);
            }
            None => return Err((0..n).filter(|&b| !placed[b]).collect()),
        }
    }
    Ok(order)
}

/// As [`topological`], but a cycle is broken at its first node in index order.
fn ordered_breaking_cycles(n: usize, edges: &[(usize, usize)]) -> Vec<usize> {
    let mut order = Vec::with_capacity(n);
    let mut placed = vec![false; n];
    while order.len() < n {
        let ready = (0..n)
            .find(|&b| !placed[b] && edges.iter().all(|&(a, t)| t != b || a == b || placed[a]));
        let b = ready.unwrap_or_else(|| (0..n).find(|&b| !placed[b]).unwrap_or(0));
        placed[b] = true;
        order.push(b);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_through_si_and_transformations_follow() {
        let system = SystemDescription::parse(
            r#"<ssd:SystemStructureDescription xmlns:ssd="x" xmlns:ssc="y" version="1.0">
              <ssd:System name="s"/>
              <ssd:Units>
                <ssc:Unit name="Hz"><ssc:BaseUnit s="-1"/></ssc:Unit>
                <ssc:Unit name="rpm"><ssc:BaseUnit s="-1" factor="0.016666666666666666"/></ssc:Unit>
                <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
                <ssc:Unit name="K"><ssc:BaseUnit K="1"/></ssc:Unit>
              </ssd:Units>
            </ssd:SystemStructureDescription>"#,
        )
        .unwrap();
        let (f, o) = conversion(&system, "Hz", "rpm").unwrap();
        assert!((f - 60.0).abs() < 1e-12 && o == 0.0);
        let (f, o) = conversion(&system, "degC", "K").unwrap();
        assert!(f == 1.0 && (o - 273.15).abs() < 1e-12);
        assert!(conversion(&system, "Hz", "K")
            .unwrap_err()
            .contains("incompatible"));
        assert!(conversion(&system, "Hz", "furlong")
            .unwrap_err()
            .contains("not defined"));
    }

    #[test]
    fn topological_orders_and_finds_cycles() {
        assert_eq!(topological(3, &[(2, 0), (0, 1)]), Ok(vec![2, 0, 1]));
        assert_eq!(topological(3, &[(0, 1), (1, 0)]), Err(vec![0, 1]));
        assert_eq!(topological(2, &[(1, 1)]), Err(vec![1, 1]));
        assert_eq!(
            ordered_breaking_cycles(3, &[(0, 1), (1, 0), (2, 0)]),
            vec![2, 0, 1]
        );
    }
}
