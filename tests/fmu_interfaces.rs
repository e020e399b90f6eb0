//! The three interfaces and how they connect: every output's declared
//! dependencies (`<ModelStructure>`) against what the FMU really does, the
//! names and units that let a master wire the compressor to the shell, and
//! the variables docs/fmu.md lists.

mod common;

use std::collections::BTreeSet;

use common::names::{BASE, SHELL_MOTION};
use common::{model, models, Model};
use compressor_suspension::export::{Causality, ValueType};
use fmi::fmi2::instance::{CoSimulation, Common};

/// `<Outputs>` of a description: each unknown's 1-based index and its
/// `dependencies` (None when the attribute is absent: "depends on all").
fn declared_outputs(xml: &str) -> Vec<(usize, Option<Vec<usize>>)> {
    let start = xml.find("<Outputs>").expect("an <Outputs> element");
    let end = start + xml[start..].find("</Outputs>").expect("</Outputs>");
    xml[start..end]
        .split("<Unknown ")
        .skip(1)
        .map(|element| {
            let attribute = |name: &str| {
                let key = format!("{name}=\"");
                element.find(&key).map(|at| {
                    let rest = &element[at + key.len()..];
                    rest[..rest.find('"').unwrap()].to_string()
                })
            };
            let index = attribute("index").unwrap().parse().unwrap();
            let dependencies = attribute("dependencies").map(|list| {
                list.split_whitespace()
                    .map(|i| i.parse().unwrap())
                    .collect()
            });
            (index, dependencies)
        })
        .collect()
}

/// The variables' names in the description's declaration order, which its
/// 1-based indices count (states come before their derivatives there, so it
/// is not the value references' order).
fn declared_names(model: &Model) -> Vec<&'static str> {
    model
        .entry
        .description
        .split("<ScalarVariable")
        .skip(1)
        .map(|element| {
            let name = element
                .split("name=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            model
                .variables
                .iter()
                .find(|v| v.name == name)
                .unwrap()
                .name
        })
        .collect()
}

/// The `(derivative, state)` pairs of a description: each variable with a
/// `derivative` attribute and the state it names.
fn derivatives(model: &Model) -> Vec<(&'static str, &'static str)> {
    let xml = model.entry.description;
    xml.split("<ScalarVariable")
        .skip(1)
        .filter_map(|element| {
            let name = element.split("name=\"").nth(1)?.split('"').next()?;
            let index: usize = element
                .split("derivative=\"")
                .nth(1)?
                .split('"')
                .next()?
                .parse()
                .ok()?;
            let derivative = model.variables.iter().find(|v| v.name == name)?.name;
            Some((derivative, declared_names(model)[index - 1]))
        })
        .collect()
}

/// The continuous states of a description: the variables a `derivative`
/// attribute names.
fn states(model: &Model) -> BTreeSet<&'static str> {
    derivatives(model)
        .into_iter()
        .map(|(_, state)| state)
        .collect()
}

/// Each output's declared dependencies as names (inputs, states and time).
fn all_dependencies(model: &Model) -> Vec<(&'static str, BTreeSet<&'static str>)> {
    let declared = declared_names(model);
    declared_outputs(model.entry.description)
        .into_iter()
        .map(|(index, deps)| {
            let name = declared[index - 1];
            let deps = deps.unwrap_or_else(|| panic!("{}: {name} has no dependencies", model.id()));
            (name, deps.iter().map(|i| declared[i - 1]).collect())
        })
        .collect()
}

/// Each output's declared direct dependencies on inputs (its feedthrough).
fn dependencies(model: &Model) -> Vec<(&'static str, BTreeSet<&'static str>)> {
    let inputs = set_of(model.names_where(|v| v.causality == Causality::Input));
    all_dependencies(model)
        .into_iter()
        .map(|(name, deps)| (name, deps.intersection(&inputs).copied().collect()))
        .collect()
}

fn dependencies_of(model: &Model, output: &str) -> BTreeSet<&'static str> {
    dependencies(model)
        .into_iter()
        .find(|(name, _)| *name == output)
        .unwrap_or_else(|| panic!("{}: {output} is not in <Outputs>", model.id()))
        .1
}

fn set_of<'a>(names: impl IntoIterator<Item = &'a str>) -> BTreeSet<&'a str> {
    names.into_iter().collect()
}

#[test]
fn outputs_lists_every_output_with_an_explicit_list_of_knowns() {
    for model in models() {
        // Every output, once, in declaration order (ascending indices).
        let listed: Vec<&str> = all_dependencies(model).iter().map(|(n, _)| *n).collect();
        let outputs = model.names_where(|v| v.causality == Causality::Output);
        let in_declaration_order: Vec<&str> = declared_names(model)
            .into_iter()
            .filter(|name| outputs.contains(name))
            .collect();
        assert_eq!(listed, in_declaration_order, "{}", model.id());
        // The knowns at an instant: inputs, continuous states, time.
        let mut knowns = set_of(model.names_where(|v| v.causality == Causality::Input));
        knowns.extend(states(model));
        knowns.insert("time");
        for (name, deps) in all_dependencies(model) {
            assert!(
                deps.is_subset(&knowns),
                "{}: {name} depends on {deps:?}",
                model.id()
            );
            // A state that is an output is a known itself: it depends on nothing.
            if states(model).contains(name) {
                assert!(deps.is_empty(), "{}: {name}", model.id());
            }
        }
        // Indices ascending, as FMI 2.0 requires.
        for (_, deps) in declared_outputs(model.entry.description) {
            let deps = deps.unwrap();
            assert!(deps.windows(2).all(|w| w[0] < w[1]), "{}", model.id());
        }
    }
}

/// A perturbation of input `name` that stays in its range.
fn perturbation(model: &Model, name: &str) -> f64 {
    let v = model.variable(name);
    let start = v.start.unwrap();
    let step = match v.unit {
        "Hz" => 1.0,
        "m" => 1e-4,
        "rad" => 1e-3,
        "m/s" | "rad/s" => 1e-2,
        _ => 1.0,
    };
    match v.range {
        Some((_, hi)) if start + step > hi => start - step,
        _ => start + step,
    }
}

#[test]
fn declared_dependencies_are_the_observed_direct_feedthrough() {
    // Between steps, changing an input may change only the outputs that
    // declare it: a missing dependency hides an algebraic loop from the
    // master; a superfluous one invents a loop (OMSimulator refuses those).
    for model in models() {
        let import = model.import();
        let mut inst = model.started(&import, &model.name("feedthrough"), &[]);
        for n in 0..100 {
            model.drive(&mut inst, n as f64 * 1e-3);
            inst.do_step(n as f64 * 1e-3, 1e-3, true).unwrap();
        }
        let outputs = model.names_where(|v| v.causality == Causality::Output);
        let inputs = model.names_where(|v| v.causality == Causality::Input);
        let before = model.get(&mut inst, &outputs);
        // Rounding is no change: 1e-13 of the largest output of the unit
        // (the periodic solution's formula and the general one may differ
        // in the last bits).
        let scale: Vec<f64> = outputs
            .iter()
            .map(|name| {
                let unit = model.variable(name).unit;
                outputs
                    .iter()
                    .zip(&before)
                    .filter(|(other, _)| model.variable(other).unit == unit)
                    .map(|(_, v)| v.abs())
                    .fold(0.0, f64::max)
            })
            .collect();
        let moved = |k: usize, a: f64, b: f64| (a - b).abs() > 1e-13 * scale[k];
        let mut observed: Vec<BTreeSet<&str>> = vec![BTreeSet::new(); outputs.len()];
        for input in &inputs {
            let vr = model.vr(input);
            let mut now = [0.0];
            inst.get_real(&[vr], &mut now).unwrap();
            inst.set_real(&[vr], &[perturbation(model, input)]).unwrap();
            let after = model.get(&mut inst, &outputs);
            for (k, (a, b)) in before.iter().zip(&after).enumerate() {
                if moved(k, *a, *b) {
                    observed[k].insert(*input);
                }
            }
            inst.set_real(&[vr], &now).unwrap();
            let back = model.get(&mut inst, &outputs);
            for (k, (a, b)) in back.iter().zip(&before).enumerate() {
                assert!(
                    !moved(k, *a, *b),
                    "{}: {} after {input} back: {a} vs {b}",
                    model.id(),
                    outputs[k]
                );
            }
        }
        // Nothing hidden: every observed feedthrough is declared. A declared
        // one may be structurally zero here (the crank force has no Y part,
        // so sensor.ay does not move with crank.speed at once in the paper
        // preset), but every declared input moves some output that declares it.
        let mut used = BTreeSet::new();
        let declared_by_name = dependencies(model);
        for (name, seen) in outputs.iter().zip(observed) {
            let (name, declared) = declared_by_name
                .iter()
                .find(|(listed, _)| listed == name)
                .unwrap_or_else(|| panic!("{}: {name} is not in <Outputs>", model.id()))
                .clone();
            assert!(
                seen.is_subset(&declared),
                "{}: {name} changes with {seen:?} but declares {declared:?}",
                model.id()
            );
            used.extend(seen);
        }
        let declared: BTreeSet<&str> = dependencies(model)
            .into_iter()
            .flat_map(|(_, d)| d)
            .collect();
        assert_eq!(
            used,
            declared,
            "{}: declared but never observed",
            model.id()
        );
    }
}

#[test]
fn the_compressor_base_load_depends_on_the_shell_motion_and_the_shell_motion_on_nothing() {
    let compressor = model("CompressorSuspension");
    for base in BASE {
        assert!(
            set_of(SHELL_MOTION).is_subset(&dependencies_of(compressor, base)),
            "{base}"
        );
    }
    let shell = model("CompressorShell");
    for motion in SHELL_MOTION {
        assert!(dependencies_of(shell, motion).is_empty(), "{motion}");
    }
    let loads = set_of(BASE.map(|b| b.strip_prefix("base.").unwrap()))
        .into_iter()
        .map(|c| format!("load.{c}"))
        .collect::<Vec<_>>();
    for axis in ["ax", "ay", "az"] {
        let deps = dependencies_of(shell, &format!("shellSensor.{axis}"));
        assert_eq!(
            deps.iter().map(|d| d.to_string()).collect::<Vec<_>>(),
            loads,
            "shellSensor.{axis}: M_s q_s'' = f_B - ..."
        );
    }
    // So a Gauss-Seidel master has no loop: shell (outputs from its state)
    // first, then the compressor with the shell's motion as its input.
}

/// The variable of `model` named `name` that has `causality`.
fn with_causality<'m>(
    model: &'m Model,
    name: &str,
    causality: Causality,
) -> &'m compressor_suspension::export::Variable<()> {
    assert!(model.has(name), "{} has no {name}", model.id());
    let v = model.variable(name);
    assert_eq!(v.causality, causality, "{}: {name}", model.id());
    v
}

#[test]
fn the_shell_outputs_are_named_as_the_compressor_inputs_and_its_loads_as_the_base_outputs() {
    let compressor = model("CompressorSuspension");
    let shell = model("CompressorShell");
    let shell_inputs =
        compressor.names_where(|v| v.causality == Causality::Input && v.name.starts_with("shell."));
    assert_eq!(shell_inputs, SHELL_MOTION);
    for name in shell_inputs {
        let input = compressor.variable(name);
        let output = with_causality(shell, name, Causality::Output);
        assert_eq!(
            (input.unit, input.display_unit, input.value_type),
            (output.unit, output.display_unit, output.value_type),
            "{name}"
        );
        assert!(
            input.description.starts_with(output.description),
            "{name}: '{}' vs '{}'",
            input.description,
            output.description
        );
    }
    let base_outputs =
        compressor.names_where(|v| v.causality == Causality::Output && v.name.starts_with("base."));
    assert_eq!(base_outputs, BASE);
    for name in base_outputs {
        let load = name.replace("base.", "load.");
        let output = compressor.variable(name);
        let input = with_causality(shell, &load, Causality::Input);
        assert_eq!(
            (output.unit, output.display_unit, output.value_type),
            (input.unit, input.display_unit, input.value_type),
            "{name}"
        );
        assert!(
            input.description.contains(&format!("connect {name}")),
            "{load}"
        );
    }
    // The shell's inputs are exactly the loads.
    let loads = shell.names_where(|v| v.causality == Causality::Input);
    assert_eq!(loads.len(), 6);
}

#[test]
fn the_coupled_fmu_outputs_what_the_two_others_output() {
    let coupled = model("CompressorInShell");
    for other in [model("CompressorSuspension"), model("CompressorShell")] {
        for v in other
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            let mine = with_causality(coupled, v.name, Causality::Output);
            assert_eq!(
                (mine.unit, mine.value_type),
                (v.unit, v.value_type),
                "{}",
                v.name
            );
        }
    }
    let inputs = coupled.names_where(|v| v.causality == Causality::Input);
    assert_eq!(inputs, ["crank.speed", "crank.speedRate"]);
    // Every parameter of either body is a parameter of the coupled system.
    for other in [model("CompressorSuspension"), model("CompressorShell")] {
        for name in other.names_where(|v| {
            v.causality == Causality::Parameter && v.value_type != ValueType::Boolean
        }) {
            with_causality(coupled, name, Causality::Parameter);
        }
    }
}

/// Names in one cell: a whole group of inputs as `prefix.*`.
fn compact(model: &Model, names: &BTreeSet<&str>) -> String {
    if names.is_empty() {
        return "none".to_string();
    }
    let mut cells = Vec::new();
    let mut left: BTreeSet<&str> = names.clone();
    for prefix in ["shell.", "load."] {
        let group =
            model.names_where(|v| v.causality == Causality::Input && v.name.starts_with(prefix));
        if !group.is_empty() && group.iter().all(|g| left.contains(g)) {
            cells.push(format!("`{prefix}*` ({})", group.len()));
            for g in group {
                left.remove(g);
            }
        }
    }
    let mut rest: Vec<String> = model
        .variables
        .iter()
        .filter(|v| left.contains(v.name))
        .map(|v| format!("`{}`", v.name))
        .collect();
    rest.append(&mut cells);
    rest.join(", ")
}

/// The interface of `model` as docs/fmu.md shows it: inputs, outputs and
/// Model Exchange's own variables with unit, direct dependencies on inputs,
/// their part in the state vector and meaning, then the parameter groups.
fn interface_table(model: &Model) -> String {
    let deps = dependencies(model);
    let pairs = derivatives(model);
    let mut text = String::from(
        "| variable | unit | causality | depends directly on | Model Exchange | meaning |\n\
         |---|---|---|---|---|---|\n",
    );
    for v in model.variables.iter().filter(|v| {
        matches!(
            v.causality,
            Causality::Input | Causality::Output | Causality::Local
        )
    }) {
        let (causality, on) = match v.causality {
            Causality::Input => ("input", "—".to_string()),
            Causality::Local => ("local", "—".to_string()),
            _ => {
                let d = &deps.iter().find(|(n, _)| *n == v.name).unwrap().1;
                ("output", compact(model, d))
            }
        };
        let state = pairs
            .iter()
            .find(|(_, state)| *state == v.name)
            .map(|(rate, _)| format!("state, rate `{rate}`"));
        let rate = pairs
            .iter()
            .find(|(rate, _)| *rate == v.name)
            .map(|(_, state)| format!("rate of `{state}`"));
        let me = match (state, rate) {
            (Some(s), Some(r)) => format!("{s}; {r}"),
            (Some(s), None) => s,
            (None, Some(r)) => r,
            (None, None) => String::new(),
        };
        let unit = if v.unit.is_empty() { "1" } else { v.unit };
        text += &format!(
            "| `{}` | {unit} | {causality} | {on} | {me} | {} |\n",
            v.name,
            v.description.replace('|', "\\|")
        );
    }
    let mut groups: Vec<(&str, usize)> = Vec::new();
    for v in model.variables.iter().filter(|v| {
        matches!(
            v.causality,
            Causality::Parameter | Causality::CalculatedParameter
        )
    }) {
        let group = v.name.rsplit_once('.').map_or(v.name, |(g, _)| g);
        match groups.iter_mut().find(|(g, _)| *g == group) {
            Some((_, n)) => *n += 1,
            None => groups.push((group, 1)),
        }
    }
    let groups: Vec<String> = groups
        .iter()
        .map(|(g, n)| format!("`{g}.*` ({n})"))
        .collect();
    text += &format!(
        "\nParameters and calculated parameters: {}.\n",
        groups.join(", ")
    );
    text
}

fn markers(identifier: &str) -> (String, String) {
    (
        format!("<!-- {identifier} interface: generated from the variable table by tests/fmu_interfaces.rs -->\n"),
        format!("<!-- end of {identifier} interface -->"),
    )
}

#[test]
fn docs_show_each_interface_as_its_table_declares_it() {
    // docs/fmu.md carries each model's inputs and outputs between markers;
    // `UPDATE_DOCS=1 cargo test --test fmu_interfaces` rewrites them.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/fmu.md");
    let mut text = std::fs::read_to_string(path).expect("docs/fmu.md");
    let original = text.clone();
    for model in models() {
        let (begin, end) = markers(model.id());
        let start = text
            .find(&begin)
            .unwrap_or_else(|| panic!("docs/fmu.md has no '{begin}'"))
            + begin.len();
        let stop = start + text[start..].find(&end).expect("the end marker");
        let table = interface_table(model);
        if std::env::var_os("UPDATE_DOCS").is_some() {
            text.replace_range(start..stop, &table);
        } else {
            assert!(
                text[start..stop] == table,
                "docs/fmu.md: the {} interface is stale (UPDATE_DOCS=1 rewrites it)",
                model.id()
            );
        }
    }
    if text != original {
        std::fs::write(path, text).unwrap();
    }
}

#[test]
fn every_derivative_names_a_state_declared_before_it() {
    // OMSimulator's Python API (3.0) resolves a `derivative` attribute
    // while it reads the variables: a later state made it fail to load the
    // FMU at all.
    for model in models() {
        let declared = declared_names(model);
        let mut seen = vec![false; declared.len()];
        for (k, name) in declared.iter().enumerate() {
            assert!(!seen[k]);
            seen[k] = true;
            if let Some((_, state)) = derivatives(model).into_iter().find(|(d, _)| d == name) {
                let at = declared.iter().position(|n| *n == state).unwrap();
                assert!(
                    at < k,
                    "{}: {name} is declared before its state {state}",
                    model.id()
                );
            }
        }
        // A permutation of the table, value references unchanged.
        let mut sorted = declared.clone();
        sorted.sort_unstable();
        let mut table: Vec<&str> = model.variables.iter().map(|v| v.name).collect();
        table.sort_unstable();
        assert_eq!(sorted, table, "{}", model.id());
        assert!(!states(model).is_empty() || model.id() == "CompressorDrive");
    }
}
