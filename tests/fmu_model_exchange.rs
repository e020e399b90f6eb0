//! Every model imported as Model Exchange by the `fmi` crate: the standard
//! sequence (instantiate, initialise, event iteration, continuous-time mode),
//! the states integrated by classical Runge-Kutta over the ME calls, time
//! events entered when announced; the outputs equal the same model's
//! Co-Simulation run within 1e-6 of each output's peak.
//!
//! RK4 at 20 µs: its error on the fastest mode (the grommets, 88 Hz) is
//! (omega h)^4 / 120 ~ 1e-10 per step, far below the tolerance.

mod common;

use common::settle;

use compressor_suspension::export::{Causality, ValueType};
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS, InstanceME, ModelExchange};
use fmi::traits::FmiImport;

/// Integration step [s], the comparison stride [s] and the run's length.
const H: f64 = 2e-5;
const STRIDE: usize = 50;
const STRIDES: usize = 40;
const AGREEMENT: f64 = 1e-6;

fn outputs(model: &common::Model) -> Vec<(u32, &'static str, &'static str)> {
    model
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.value_type == ValueType::Real)
        .map(|(k, v)| (k as u32, v.name, v.unit))
        .collect()
}

/// The state derivatives at time `t` and state `x`.
fn derivative(inst: &mut InstanceME, t: f64, x: &[f64]) -> Vec<f64> {
    let mut dx = vec![0.0; x.len()];
    inst.set_time(t).unwrap();
    inst.set_continuous_states(x).unwrap();
    inst.get_derivatives(&mut dx).unwrap();
    dx
}

fn model_exchange_run(model: &common::Model) -> Vec<Vec<f64>> {
    let (mut inst, mut next_event) = continuous_me(model, "me-import", false);
    let nx = model.import().model_description().num_states();
    let vrs: Vec<u32> = outputs(model).iter().map(|o| o.0).collect();
    let mut x = vec![0.0; nx];
    inst.get_continuous_states(&mut x).unwrap();
    let mut nominal = vec![0.0; nx];
    inst.get_nominals_of_continuous_states(&mut nominal)
        .unwrap();
    assert!(nominal.iter().all(|v| *v > 0.0 && v.is_finite()));
    let mut rows = Vec::new();
    for n in 0..STRIDE * STRIDES {
        let t = n as f64 * H;
        if nx > 0 {
            let axpy = |a: f64, k: &[f64]| -> Vec<f64> {
                x.iter().zip(k).map(|(x, k)| x + a * k).collect()
            };
            let k1 = derivative(&mut inst, t, &x);
            let k2 = derivative(&mut inst, t + H / 2.0, &axpy(H / 2.0, &k1));
            let k3 = derivative(&mut inst, t + H / 2.0, &axpy(H / 2.0, &k2));
            let k4 = derivative(&mut inst, t + H, &axpy(H, &k3));
            for i in 0..nx {
                x[i] += H / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            inst.set_continuous_states(&x).unwrap();
        }
        let t = (n + 1) as f64 * H;
        inst.set_time(t).unwrap();
        let (mut enter, mut stop) = (false, false);
        inst.completed_integrator_step(true, &mut enter, &mut stop)
            .unwrap();
        assert!(!enter && !stop);
        if next_event.is_some_and(|e| e <= t + 1e-12) {
            inst.enter_event_mode().unwrap();
            next_event = settle(&mut inst);
            inst.enter_continuous_time_mode().unwrap();
        }
        if (n + 1) % STRIDE == 0 {
            let mut values = vec![0.0; vrs.len()];
            inst.get_real(&vrs, &mut values).unwrap();
            rows.push(values);
        }
    }
    rows
}

fn co_simulation_run(model: &common::Model) -> Vec<Vec<f64>> {
    let mut inst = started_cs(model, "cs-import", false);
    let vrs: Vec<u32> = outputs(model).iter().map(|o| o.0).collect();
    let h = STRIDE as f64 * H;
    (0..STRIDES)
        .map(|n| {
            inst.do_step(n as f64 * h, h, true).unwrap();
            let mut values = vec![0.0; vrs.len()];
            inst.get_real(&vrs, &mut values).unwrap();
            values
        })
        .collect()
}

#[test]
fn every_model_as_model_exchange_through_the_fmi_crate_equals_its_co_simulation() {
    for model in common::models() {
        let me = model_exchange_run(model);
        let cs = co_simulation_run(model);
        let outs = outputs(model);
        let peaks = common::peaks(&cs);
        for (j, (_, name, unit)) in outs.iter().enumerate() {
            // An output the preset keeps at zero is held to its unit's peak.
            let peak = if peaks[j] > 0.0 {
                peaks[j]
            } else {
                outs.iter()
                    .zip(&peaks)
                    .filter(|((_, _, u), _)| u == unit)
                    .map(|(_, p)| *p)
                    .fold(0.0, f64::max)
            };
            for (row, (a, b)) in me.iter().zip(&cs).enumerate() {
                let mut difference = a[j] - b[j];
                if *name == "crank.angle" {
                    difference = (difference + std::f64::consts::PI)
                        .rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                }
                assert!(
                    difference.abs() <= AGREEMENT * peak,
                    "{} {name} at row {row}: ME {} vs CS {} (peak {peak})",
                    model.id(),
                    a[j],
                    b[j]
                );
            }
        }
    }
}

/// One ME instance of `model`, initialised (`at_rest`: with `start.mode` =
/// rest where it has one), its events settled, in continuous-time mode;
/// and its next time event.
fn continuous_me(model: &common::Model, what: &str, at_rest: bool) -> (InstanceME, Option<f64>) {
    let import = model.import();
    let mut inst = import
        .instantiate_me(&model.name(what), false, true)
        .unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if at_rest && model.has("start.mode") {
        inst.set_integer(&[model.vr("start.mode")], &[1]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let next_event = settle(&mut inst);
    inst.enter_continuous_time_mode().unwrap();
    (inst, next_event)
}

/// One CS instance of `model`, initialised as [`continuous_me`]'s.
fn started_cs(model: &common::Model, what: &str, at_rest: bool) -> InstanceCS {
    let import = model.import();
    let mut inst = import
        .instantiate_cs(&model.name(what), false, true)
        .unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if at_rest && model.has("start.mode") {
        inst.set_integer(&[model.vr("start.mode")], &[1]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    inst
}

fn states_of(inst: &mut InstanceME, n: usize) -> Vec<f64> {
    let mut x = vec![0.0; n];
    inst.get_continuous_states(&mut x).unwrap();
    x
}

fn reals(inst: &mut InstanceME, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vrs.len()];
    inst.get_real(vrs, &mut v).unwrap();
    v
}

/// The connections of CompressorSuspension (c) and CompressorShell (s).
struct Ports {
    motion_out: Vec<u32>,
    motion_in: Vec<u32>,
    base: Vec<u32>,
    load: Vec<u32>,
    nc: usize,
    ns: usize,
}

impl Ports {
    /// The pair's state derivatives at `t`, `z` = [compressor's; shell's].
    fn rhs(&self, c: &mut InstanceME, s: &mut InstanceME, t: f64, z: &[f64]) -> Vec<f64> {
        let nc = self.nc;
        c.set_time(t).unwrap();
        s.set_time(t).unwrap();
        s.set_continuous_states(&z[nc..]).unwrap();
        c.set_real(&self.motion_in, &reals(s, &self.motion_out))
            .unwrap();
        c.set_continuous_states(&z[..nc]).unwrap();
        s.set_real(&self.load, &reals(c, &self.base)).unwrap();
        let mut dz = vec![0.0; nc + self.ns];
        c.get_derivatives(&mut dz[..nc]).unwrap();
        s.get_derivatives(&mut dz[nc..]).unwrap();
        dz
    }
}

#[test]
fn compressor_and_shell_as_one_ode_equal_the_coupled_model() {
    let (compressor, shell) = (
        common::model("CompressorSuspension"),
        common::model("CompressorShell"),
    );
    let coupled = common::model("CompressorInShell");
    let refs =
        |m: &common::Model, names: &[&str]| -> Vec<u32> { names.iter().map(|n| m.vr(n)).collect() };
    let (motion_out, motion_in) = (
        refs(shell, &common::names::SHELL_MOTION),
        refs(compressor, &common::names::SHELL_MOTION),
    );
    let (base, load) = (
        refs(compressor, &common::names::BASE),
        refs(shell, &common::names::LOAD),
    );
    let (mut c, c_event) = continuous_me(compressor, "pair", true);
    let (mut s, s_event) = continuous_me(shell, "pair", true);
    assert_eq!((c_event, s_event), (None, None));
    let (nc, ns) = (
        compressor.import().model_description().num_states(),
        shell.import().model_description().num_states(),
    );
    // The right-hand side of the pair: the shell's motion into the
    // compressor, the compressor's spring load into the shell.
    let ports = Ports {
        motion_out,
        motion_in,
        base,
        load,
        nc,
        ns,
    };
    let mut z = [states_of(&mut c, nc), states_of(&mut s, ns)].concat();
    // What both sides name alike: the compressor's outputs, then the shell's.
    let watched: Vec<&str> = [
        "sensor.ax",
        "sensor.ay",
        "cg.ax",
        "cg.alphaZ",
        "base.Fx",
        "base.Fy",
        "base.Mz",
    ]
    .into_iter()
    .chain([
        "shell.x",
        "shell.vy",
        "shellSensor.ax",
        "cabinet.Fx",
        "cabinet.Fy",
        "cabinet.Mz",
    ])
    .collect();
    let mut pair_rows = Vec::new();
    for n in 0..STRIDE * STRIDES * 2 {
        let t = n as f64 * H;
        let axpy =
            |a: f64, k: &[f64]| -> Vec<f64> { z.iter().zip(k).map(|(x, k)| x + a * k).collect() };
        let k1 = ports.rhs(&mut c, &mut s, t, &z);
        let k2 = ports.rhs(&mut c, &mut s, t + H / 2.0, &axpy(H / 2.0, &k1));
        let k3 = ports.rhs(&mut c, &mut s, t + H / 2.0, &axpy(H / 2.0, &k2));
        let k4 = ports.rhs(&mut c, &mut s, t + H, &axpy(H, &k3));
        for i in 0..z.len() {
            z[i] += H / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if (n + 1) % STRIDE == 0 {
            ports.rhs(&mut c, &mut s, (n + 1) as f64 * H, &z);
            let row: Vec<f64> = watched
                .iter()
                .map(|name| {
                    if compressor.has(name) {
                        reals(&mut c, &[compressor.vr(name)])[0]
                    } else {
                        reals(&mut s, &[shell.vr(name)])[0]
                    }
                })
                .collect();
            pair_rows.push(row);
        }
    }
    // The coupled model's exact Co-Simulation steps from rest.
    let mut exact = started_cs(coupled, "pair-exact", true);
    let vrs = refs(coupled, &watched);
    let h = STRIDE as f64 * H;
    let exact_rows: Vec<Vec<f64>> = (0..pair_rows.len())
        .map(|n| {
            exact.do_step(n as f64 * h, h, true).unwrap();
            let mut v = vec![0.0; vrs.len()];
            exact.get_real(&vrs, &mut v).unwrap();
            v
        })
        .collect();
    let peaks = common::peaks(&exact_rows);
    // The preset's symmetric layout keeps rotations about Z still: those
    // columns are compared as zero, the moving ones against their peak.
    let moving: Vec<usize> = (0..watched.len()).filter(|k| peaks[*k] > 0.0).collect();
    assert!(moving.len() >= 10, "{watched:?} peaks {peaks:?}");
    for k in (0..watched.len()).filter(|k| !moving.contains(k)) {
        assert!(
            pair_rows.iter().all(|row| row[k].abs() < 1e-12),
            "{} moved",
            watched[k]
        );
    }
    let pick = |rows: &[Vec<f64>]| -> Vec<Vec<f64>> {
        rows.iter()
            .map(|row| moving.iter().map(|k| row[*k]).collect())
            .collect()
    };
    let names: Vec<&str> = moving.iter().map(|k| watched[*k]).collect();
    let exact_rows = pick(&exact_rows);
    common::assert_runs_agree(
        &names,
        &pick(&pair_rows),
        &exact_rows,
        &common::peaks(&exact_rows),
        AGREEMENT,
    );
}
