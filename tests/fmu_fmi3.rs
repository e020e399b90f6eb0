//! Every model's FMI 3.0 FMU through the `fmi` crate's FMI 3.0 import,
//! against the same model's FMI 2.0 FMU through its 2.0 import, on the same
//! run: Co-Simulation with fixed and variable communication steps, and
//! Model Exchange integrated alike, events included. The outputs agree
//! within 1e-12 of each output's peak (one library serves both versions, so
//! they agree to the bit; the tolerance is what the issue allows).

mod common;

use fmi::fmi2::instance::{CoSimulation as _, Common as _, ModelExchange as _};
use fmi::fmi3::instance::{InstanceCS as Instance3CS, InstanceME as Instance3ME};
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model, GetSet as _, ModelExchange as _};
use fmi::traits::FmiImport;
use fmi::EventFlags;

use common::{models, settle, Model};

/// Relative agreement the issue asks of the two versions.
const TOLERANCE: f64 = 1e-12;

/// Asserts that the rows `three` and `two` (one per time, one column per
/// output) agree within [`TOLERANCE`] of each column's peak.
fn assert_agree(three: &[Vec<f64>], two: &[Vec<f64>], names: &[&str], what: &str) {
    assert_eq!(three.len(), two.len(), "{what}: rows");
    for (k, name) in names.iter().enumerate() {
        let peak = two.iter().map(|r| r[k].abs()).fold(0.0, f64::max);
        let worst = three
            .iter()
            .zip(two)
            .map(|(a, b)| (a[k] - b[k]).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= TOLERANCE * peak.max(f64::MIN_POSITIVE),
            "{what}: {name} differs by {worst:e} against a peak of {peak:e}"
        );
    }
}

fn started3(model: &Model, what: &str) -> Instance3CS {
    let import = model.import3();
    let mut inst = import
        .instantiate_cs(&model.name(what), false, false, false, false, &[])
        .expect("instantiates");
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// The steps of the variable-step runs: 1, 0.5, 2, 0.25 and 1.25 ms in turn.
fn steps(variable: bool, n: usize) -> Vec<f64> {
    let pattern = [1e-3, 5e-4, 2e-3, 2.5e-4, 1.25e-3];
    (0..n)
        .map(|k| {
            if variable {
                pattern[k % pattern.len()]
            } else {
                1e-3
            }
        })
        .collect()
}

#[test]
fn every_model_co_simulates_alike_in_fmi3_and_fmi2_with_fixed_and_variable_steps() {
    for model in models() {
        let names = model.real_outputs();
        let vrs: Vec<u32> = names.iter().map(|n| model.vr(n)).collect();
        for variable in [false, true] {
            let import2 = model.import();
            let mut two = model.started(&import2, &model.name("cs2"), &[]);
            let mut three = started3(model, "cs3");
            let (mut rows2, mut rows3) = (Vec::new(), Vec::new());
            let mut t = 0.0;
            for h in steps(variable, 1500) {
                let (inputs, values) = model.test_signal(t);
                model.drive(&mut two, t);
                if !inputs.is_empty() {
                    three.set_float64(&inputs, &values).unwrap();
                }
                two.do_step(t, h, true).unwrap();
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
                three
                    .do_step(
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                    .unwrap();
                assert!(!event && !terminate && !early, "{}: flags", model.id());
                t += h;
                assert!(
                    (last - t).abs() <= 1e-12,
                    "{}: lastSuccessfulTime {last}",
                    model.id()
                );
                rows2.push(model.get(&mut two, &names));
                let mut values3 = vec![0.0; vrs.len()];
                three.get_float64(&vrs, &mut values3).unwrap();
                rows3.push(values3);
            }
            let what = format!(
                "{} CS ({} steps)",
                model.id(),
                if variable { "variable" } else { "fixed" }
            );
            assert_agree(&rows3, &rows2, &names, &what);
            assert!(
                rows2.iter().flatten().any(|v| *v != 0.0),
                "{what}: the outputs never moved"
            );
        }
    }
}

/// Iterates Event Mode until the FMU needs no more; the next time event.
fn settle3(inst: &mut Instance3ME) -> Option<f64> {
    let mut flags = EventFlags::default();
    loop {
        flags.reset();
        inst.update_discrete_states(&mut flags).unwrap();
        assert!(!flags.terminate_simulation);
        if !flags.discrete_states_need_update {
            return flags.next_event_time;
        }
    }
}

/// Both versions' ME instances of `model`, initialised, events settled, in
/// Continuous-Time Mode; and the next time event (the same for both).
fn both_me(model: &Model) -> (fmi::fmi2::instance::InstanceME, Instance3ME, Option<f64>) {
    let import2 = model.import();
    let mut two = import2
        .instantiate_me(&model.name("me2"), false, false)
        .unwrap();
    two.setup_experiment(None, 0.0, None).unwrap();
    two.enter_initialization_mode().unwrap();
    two.exit_initialization_mode().unwrap();
    let next2 = settle(&mut two);
    two.enter_continuous_time_mode().unwrap();
    let import3 = model.import3();
    let mut three = import3
        .instantiate_me(&model.name("me3"), false, false)
        .unwrap();
    three.enter_initialization_mode(None, 0.0, None).unwrap();
    three.exit_initialization_mode().unwrap();
    let next3 = settle3(&mut three);
    three.enter_continuous_time_mode().unwrap();
    assert_eq!(next2, next3, "{}: the first time event", model.id());
    (two, three, next2)
}

/// The two versions' ME instances of one model, evaluated alike, with the
/// rows of derivatives and outputs each evaluation gave.
struct Pair<'m> {
    model: &'m Model,
    two: fmi::fmi2::instance::InstanceME,
    three: Instance3ME,
    outputs: Vec<u32>,
    rows2: Vec<Vec<f64>>,
    rows3: Vec<Vec<f64>>,
}

impl Pair<'_> {
    /// Both derivatives at `(t, x)` with the test signal; the 2.0 one is
    /// returned (it drives the integration).
    fn derivative(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        let nx = x.len();
        let (inputs, values) = self.model.test_signal(t);
        let (mut d2, mut d3) = (vec![0.0; nx], vec![0.0; nx]);
        self.two.set_time(t).unwrap();
        self.three.set_time(t).unwrap();
        if !inputs.is_empty() {
            self.two.set_real(&inputs, &values).unwrap();
            self.three.set_float64(&inputs, &values).unwrap();
        }
        if nx > 0 {
            self.two.set_continuous_states(x).unwrap();
            self.three.set_continuous_states(x).unwrap();
            self.two.get_derivatives(&mut d2).unwrap();
            self.three
                .get_continuous_state_derivatives(&mut d3)
                .unwrap();
        }
        let n = self.outputs.len();
        let (mut o2, mut o3) = (vec![0.0; n], vec![0.0; n]);
        self.two.get_real(&self.outputs, &mut o2).unwrap();
        self.three.get_float64(&self.outputs, &mut o3).unwrap();
        self.rows2.push([d2.clone(), o2].concat());
        self.rows3.push([d3, o3].concat());
        d2
    }

    /// A time event at `t` in both; the next one (the same for both).
    fn event(&mut self, t: f64) -> Option<f64> {
        self.two.set_time(t).unwrap();
        self.three.set_time(t).unwrap();
        self.two.enter_event_mode().unwrap();
        self.three.enter_event_mode().unwrap();
        let (n2, n3) = (settle(&mut self.two), settle3(&mut self.three));
        assert_eq!(n2, n3, "{}: the time event after {t}", self.model.id());
        self.two.enter_continuous_time_mode().unwrap();
        self.three.enter_continuous_time_mode().unwrap();
        n2
    }
}

#[test]
fn every_model_integrates_alike_in_fmi3_and_fmi2_model_exchange() {
    const H: f64 = 2e-4;
    for model in models() {
        let names = model.real_outputs();
        let nx = (model.entry.states)();
        let (two, three, mut next_event) = both_me(model);
        let mut pair = Pair {
            model,
            two,
            three,
            outputs: names.iter().map(|n| model.vr(n)).collect(),
            rows2: Vec::new(),
            rows3: Vec::new(),
        };
        let mut x = vec![0.0; nx];
        pair.two.get_continuous_states(&mut x).unwrap();
        let mut x3 = vec![0.0; nx];
        pair.three.get_continuous_states(&mut x3).unwrap();
        assert_eq!(x, x3, "{}: start states", model.id());
        let mut t = 0.0;
        let mut events = 0;
        for _ in 0..1500 {
            let axpy = |x: &[f64], a: f64, k: &[f64]| -> Vec<f64> {
                x.iter().zip(k).map(|(x, k)| x + a * k).collect()
            };
            let k1 = pair.derivative(t, &x);
            let k2 = pair.derivative(t + H / 2.0, &axpy(&x, H / 2.0, &k1));
            let k3 = pair.derivative(t + H / 2.0, &axpy(&x, H / 2.0, &k2));
            let k4 = pair.derivative(t + H, &axpy(&x, H, &k3));
            for i in 0..nx {
                x[i] += H / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += H;
            if next_event.is_some_and(|e| t >= e - 1e-12) {
                next_event = pair.event(t);
                events += 1;
            }
        }
        let columns: Vec<String> = (0..nx)
            .map(|i| format!("der(x{i})"))
            .chain(names.iter().map(|n| n.to_string()))
            .collect();
        let columns: Vec<&str> = columns.iter().map(String::as_str).collect();
        assert_agree(
            &pair.rows3,
            &pair.rows2,
            &columns,
            &format!("{} ME", model.id()),
        );
        if model.id() == "CompressorDrive" {
            assert!(events > 0, "the drive's start ramp ends inside the run");
        }
    }
}

#[test]
fn the_fmi3_description_the_import_reads_is_the_generated_one() {
    for model in models() {
        let import = model.import3();
        let description = import.model_description();
        assert_eq!(description.fmi_version, "3.0");
        assert_eq!(
            description.instantiation_token,
            model.entry.instantiation_token
        );
        assert!(description.model_exchange.is_some() && description.co_simulation.is_some());
        // The library loads and its version function answers 3.0.
        let inst = import
            .instantiate_cs(&model.name("version"), false, false, false, false, &[])
            .unwrap();
        assert_eq!(fmi::fmi3::Common::get_version(&inst), "3.0");
    }
}
