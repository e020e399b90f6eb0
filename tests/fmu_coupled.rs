//! CompressorInShell, the coupled system in one FMU, against the physics
//! library: its periodic start and time run against the coupled harmonic
//! balance, a tunable change against the coupled integrator.

mod common;

use common::model;
use common::names::{CABINET, SENSOR, SHELL_MOTION, SHELL_SENSOR};
use compressor_physics::model::{
    presets, Coupled, CoupledIntegrator, CoupledOutputs, CoupledState, CoupledSteady, Param,
};
use fmi::fmi2::instance::{CoSimulation, Common};
use nalgebra::SVector;
use num_complex::Complex64;

const H: f64 = 1e-3;

/// `Re(sum_h A_h e^{i h angle})` per component, and (with `derivative`) its
/// time derivative `Re(sum_h i h w A_h e^{i h angle})`.
fn harmonic_sum<const R: usize>(
    amplitudes: &[SVector<Complex64, R>],
    steady: &CoupledSteady,
    t: f64,
    derivative: bool,
) -> Vec<f64> {
    let mut out = vec![0.0; R];
    for (a, h) in amplitudes.iter().zip(&steady.solution.harmonics) {
        let order = f64::from(h.order);
        let phasor = Complex64::from_polar(1.0, order * steady.solution.omega * t);
        let factor = if derivative {
            Complex64::new(0.0, h.frequency)
        } else {
            Complex64::new(1.0, 0.0)
        };
        for (o, c) in out.iter_mut().zip(a.iter()) {
            *o += (c * factor * phasor).re;
        }
    }
    out
}

/// The exact periodic values at t of SENSOR, SHELL_MOTION, SHELL_SENSOR, CABINET.
fn exact(steady: &CoupledSteady, t: f64) -> Vec<f64> {
    let mut v = harmonic_sum(&steady.sensor, steady, t, false);
    v.extend(harmonic_sum(&steady.shell_motion, steady, t, false));
    v.extend(harmonic_sum(&steady.shell_motion, steady, t, true));
    v.extend(harmonic_sum(&steady.shell_sensor, steady, t, false));
    v.extend(harmonic_sum(&steady.cabinet, steady, t, false));
    v
}

fn watched() -> Vec<&'static str> {
    [&SENSOR[..], &SHELL_MOTION, &SHELL_SENSOR, &CABINET].concat()
}

/// The scale the tolerances refer to: the largest |value| of each component
/// over one crank period, at least 1e-3 of the largest in its group (sensor,
/// displacement, velocity, shell sensor, cabinet load), so that a component
/// the excitation hardly drives is judged against its group's size.
fn peaks(steady: &CoupledSteady) -> Vec<f64> {
    let period = std::f64::consts::TAU / steady.solution.omega;
    let mut peak = vec![0.0_f64; watched().len()];
    for k in 0..200 {
        for (p, x) in peak
            .iter_mut()
            .zip(exact(steady, period * k as f64 / 200.0))
        {
            *p = p.max(x.abs());
        }
    }
    floored(&peak, &[3, 6, 6, 3, 6])
}

/// Each of `peak` at least 1e-3 of the largest of its group (group sizes in order).
fn floored(peak: &[f64], groups: &[usize]) -> Vec<f64> {
    let mut out = Vec::new();
    let mut start = 0;
    for size in groups {
        let group = &peak[start..start + size];
        let largest = group.iter().copied().fold(0.0, f64::max);
        assert!(largest > 0.0, "a group of outputs that never moves");
        out.extend(group.iter().map(|p| p.max(1e-3 * largest)));
        start += size;
    }
    out
}

fn paper_steady() -> (Coupled, CoupledSteady) {
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let steady = CoupledSteady::solve(&coupled, coupled.omega()).unwrap();
    (coupled, steady)
}

#[test]
fn the_periodic_start_and_its_time_run_are_the_coupled_harmonic_balance() {
    let m = model("CompressorInShell");
    let import = m.import();
    let mut inst = m.started(&import, "coupled-steady", &[]);
    let mut mode = [0];
    inst.get_integer(&[m.vr("start.mode")], &mut mode).unwrap();
    assert_eq!(mode, [2], "the periodic start is the default");
    let (_, steady) = paper_steady();
    let names = watched();
    let peak = peaks(&steady);
    // At the start: the state is the harmonic balance's (1e-9 of each peak:
    // the same complex amplitudes evaluated by two codes).
    let got = m.get(&mut inst, &names);
    for (k, (g, w)) in got.iter().zip(exact(&steady, 0.0)).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * peak[k],
            "{} at 0: {g} vs {w}",
            names[k]
        );
    }
    // 2 s of 1 ms steps stay on it. The issue asks 1e-6 of each peak; the
    // exact steps only add rounding (measured 1.6e-13), so 1e-9 holds.
    let mut worst = 0.0_f64;
    for n in 0..2000 {
        inst.do_step(n as f64 * H, H, true).unwrap();
        let got = m.get(&mut inst, &names);
        for (k, (g, w)) in got
            .iter()
            .zip(exact(&steady, (n + 1) as f64 * H))
            .enumerate()
        {
            let error = (g - w).abs() / peak[k];
            worst = worst.max(error);
            assert!(error <= 1e-9, "{} at step {n}: {g} vs {w}", names[k]);
        }
    }
    eprintln!("CompressorInShell 2 s from the periodic start: worst error {worst:.1e} of the peak");
    // After 100 whole periods the running RMS are the steady-state RMS.
    let rms = m.get(
        &mut inst,
        &[
            "rms.x",
            "rms.y",
            "rms.z",
            "rms.objective",
            "rms.cabinet.Fx",
            "rms.cabinet.Fy",
            "rms.cabinet.Fz",
            "rms.cabinet.Mx",
            "rms.cabinet.My",
            "rms.cabinet.Mz",
            "rms.cabinet.F",
        ],
    );
    let r = steady.rms;
    let want = [
        r.sensor.to_vec(),
        vec![r.objective],
        r.cabinet_force.to_vec(),
        r.cabinet_moment.to_vec(),
        vec![r.cabinet_force_total],
    ]
    .concat();
    for (k, (g, w)) in rms.iter().zip(&want).enumerate() {
        assert!((g - w).abs() <= 1e-9 * w.abs(), "rms {k}: {g} vs {w}");
    }
}

/// Compressor sensor and cabinet load of the library's coupled outputs.
fn observed(out: &CoupledOutputs) -> Vec<f64> {
    out.compressor
        .sensor_acc
        .iter()
        .chain(out.shell.cabinet.iter())
        .chain(out.shell.q.iter())
        .copied()
        .collect()
}

#[test]
fn a_tunable_change_mid_run_matches_the_coupled_integrator() {
    let changes = [
        (Param::SpringAxialRate, "spring.K", 6000.0),
        (Param::DampingBeta, "damping.beta", 3e-3),
        (Param::GrommetKz, "grommet.kz", 1.2e5),
    ];
    let before = presets::paper();
    let mut after = before.clone();
    for (p, _, v) in changes {
        after.set(p, v).unwrap();
    }
    let coupled_a = Coupled::new(&before).unwrap();
    let coupled_b = Coupled::new(&after).unwrap();
    let mut a = CoupledIntegrator::new(&coupled_a).unwrap();
    let mut b = CoupledIntegrator::new(&coupled_b).unwrap();
    let omega = coupled_a.omega();
    let mut state = CoupledState::periodic(&coupled_a, omega, 0.0).unwrap();

    let m = model("CompressorInShell");
    let import = m.import();
    let mut inst = m.started(&import, "coupled-tunable", &[]);
    let names = [&SENSOR[..], &CABINET, &SHELL_MOTION[..6]].concat();
    let mut got = Vec::new();
    let mut want = Vec::new();
    for n in 0..600 {
        if n == 300 {
            let vrs: Vec<u32> = changes.iter().map(|(_, name, _)| m.vr(name)).collect();
            let values: Vec<f64> = changes.iter().map(|(_, _, v)| *v).collect();
            inst.set_real(&vrs, &values).unwrap();
        }
        inst.do_step(n as f64 * H, H, true).unwrap();
        got.push(m.get(&mut inst, &names));
        let integrator = if n < 300 { &mut a } else { &mut b };
        integrator.step(&mut state, H, omega, 0.0).unwrap();
        want.push(observed(&integrator.outputs(&state, omega, 0.0)));
    }
    // The same exact steps: 1e-12 of each signal's peak (floored as in `peaks`).
    let peak = floored(&common::peaks(&want), &[3, 3, 3, 6]);
    common::assert_runs_agree(&names, &got, &want, &peak, 1e-12);
    // The change took effect: the run differs from one without it.
    let unchanged = {
        let mut state = CoupledState::periodic(&coupled_a, omega, 0.0).unwrap();
        let mut a = CoupledIntegrator::new(&coupled_a).unwrap();
        for _ in 0..600 {
            a.step(&mut state, H, omega, 0.0).unwrap();
        }
        observed(&a.outputs(&state, omega, 0.0))
    };
    assert!((unchanged[0] - want[599][0]).abs() > 1e-3);
}
