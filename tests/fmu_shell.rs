//! CompressorShell, the shell on grommets alone, against the physics
//! library: a load step by step as the library's shell integrator steps it,
//! and a constant load's static deflection `K_g^-1 f`.

mod common;

use common::model;
use common::names::{CABINET, LOAD, SHELL_MOTION as MOTION, SHELL_SENSOR as SENSOR};
use compressor_physics::model::{presets, Shell, ShellIntegrator, ShellLoad, ShellState};
use fmi::fmi2::instance::{CoSimulation, Common};
use nalgebra::Vector6;

const H: f64 = 1e-3;

fn names() -> Vec<&'static str> {
    [&MOTION[..], &SENSOR, &CABINET].concat()
}

/// A compressor-like load at B: forces of a few N, moments of a few 0.1 N m.
fn load_at(t: f64) -> Vector6<f64> {
    let w = std::f64::consts::TAU * 50.0;
    Vector6::new(
        3.0 * (w * t).sin(),
        2.0 * (w * t + 1.0).sin(),
        5.0 * (2.0 * w * t).cos(),
        0.2 * (w * t + 2.0).sin(),
        0.3 * (w * t).cos(),
        0.1 * (3.0 * w * t).sin(),
    )
}

#[test]
fn a_load_held_over_each_step_matches_the_library_shell_integrator() {
    let m = model("CompressorShell");
    let import = m.import();
    let mut inst = m.started(&import, "shell-run", &[]);
    let shell = Shell::new(&presets::paper()).unwrap();
    let mut integrator = ShellIntegrator::new(&shell).unwrap();
    let mut state = ShellState::rest(0.0);
    let loads: Vec<u32> = LOAD.iter().map(|n| m.vr(n)).collect();
    let names = names();
    let mut got = Vec::new();
    let mut want = Vec::new();
    let mut squares = [0.0; 6];
    for n in 0..1000 {
        let f = load_at(n as f64 * H);
        inst.set_real(&loads, f.as_slice()).unwrap();
        inst.do_step(n as f64 * H, H, true).unwrap();
        got.push(m.get(&mut inst, &names));
        let step = integrator
            .step_with_square_integral(&mut state, H, &ShellLoad::constant(f))
            .unwrap();
        for (s, x) in squares.iter_mut().zip(step) {
            *s += x;
        }
        let out = integrator.outputs(&state, &f);
        want.push(
            out.q
                .iter()
                .chain(out.v.iter())
                .chain(out.sensor_acc.iter())
                .chain(out.cabinet.iter())
                .copied()
                .collect::<Vec<f64>>(),
        );
    }
    // The same exact steps: 1e-12 of each signal's peak.
    common::assert_runs_agree(&names, &got, &want, &common::peaks(&want), 1e-12);
    // 1 s from t = 0: the RMS is the root of the summed square integrals.
    let rms_names: Vec<String> = CABINET.iter().map(|c| format!("rms.{c}")).collect();
    let rms_names: Vec<&str> = rms_names.iter().map(String::as_str).collect();
    let rms = m.get(&mut inst, &rms_names);
    for (k, r) in rms.iter().enumerate() {
        let exact = squares[k].sqrt();
        assert!(
            (r - exact).abs() <= 1e-12 * exact,
            "{}: {r} vs {exact}",
            CABINET[k]
        );
    }
}

#[test]
fn a_constant_load_gives_the_static_deflection() {
    let m = model("CompressorShell");
    let import = m.import();
    let f = Vector6::new(4.0, -3.0, 20.0, 0.5, -0.4, 0.2);
    let shell = Shell::new(&presets::paper()).unwrap();
    let deflection = shell.stiffness.lu().solve(&f).unwrap();
    let mut inst = m.started(&import, "shell-static", &[]);
    let loads: Vec<u32> = LOAD.iter().map(|n| m.vr(n)).collect();
    inst.set_real(&loads, f.as_slice()).unwrap();
    // One 20 s step (exact at any length): the slowest grommet mode decays
    // as exp(-zeta w t) with zeta w = beta_g w^2 / 2, far below 1e-12 by then.
    inst.do_step(0.0, 20.0, true).unwrap();
    let q = m.get(&mut inst, &MOTION[..6]);
    for (k, (g, w)) in q.iter().zip(deflection.iter()).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * deflection.amax(),
            "{}: {g} vs {w}",
            MOTION[k]
        );
    }
    let v = m.get(&mut inst, &MOTION[6..]);
    assert!(v.iter().all(|x| x.abs() < 1e-9), "{v:?}");
    // In equilibrium the grommets pass the load to the cabinet: K_g q_s = f.
    let cabinet = m.get(&mut inst, &CABINET);
    for (k, (c, l)) in cabinet.iter().zip(f.iter()).enumerate() {
        assert!(
            (c - l).abs() <= 1e-9 * f.amax(),
            "{}: {c} vs {l}",
            CABINET[k]
        );
    }
    let a = m.get(&mut inst, &SENSOR);
    assert!(a.iter().all(|x| x.abs() < 1e-6), "{a:?}");
    // Many short steps reach the same equilibrium.
    let mut fine = m.started(&import, "shell-static-fine", &[]);
    fine.set_real(&loads, f.as_slice()).unwrap();
    for n in 0..20_000 {
        fine.do_step(n as f64 * H, H, true).unwrap();
    }
    let q_fine = m.get(&mut fine, &MOTION[..6]);
    for (g, w) in q_fine.iter().zip(&q) {
        assert!((g - w).abs() <= 1e-9 * deflection.amax());
    }
}
