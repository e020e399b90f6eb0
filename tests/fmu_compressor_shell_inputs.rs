//! CompressorSuspension's shell-motion inputs against the physics library:
//! zero motion set is the motion never set bit for bit and the library's
//! rigid shell to rounding, a moving shell is the library's
//! compressor-with-shell-input integrator, and the base load feeds through
//! from the inputs without a step.
//!
//! Input derivatives (fmi2SetRealInputDerivatives) are not in the `fmi`
//! crate, so these runs go through the project's importer
//! (`suspension_master::Session`), the same C functions.

mod common;

use std::f64::consts::TAU;

use common::importer::{initialized, read, refs};
use common::names::SHELL_MOTION;
use compressor_physics::model::{
    presets, Compressor as Physics, Integrator, Outputs, ShellMotion, State,
};
use nalgebra::Vector6;
use suspension_master::Fmu;

const H: f64 = 1e-3;
/// The outputs the library's `Outputs` holds, in its order.
const WATCHED: [&str; 27] = [
    "sensor.ax",
    "sensor.ay",
    "sensor.az",
    "cg.ax",
    "cg.ay",
    "cg.az",
    "cg.alphaX",
    "cg.alphaY",
    "cg.alphaZ",
    "cg.x",
    "cg.y",
    "cg.z",
    "cg.phi",
    "cg.theta",
    "cg.psi",
    "cg.vx",
    "cg.vy",
    "cg.vz",
    "cg.omegaX",
    "cg.omegaY",
    "cg.omegaZ",
    "base.Fx",
    "base.Fy",
    "base.Fz",
    "base.Mx",
    "base.My",
    "base.Mz",
];
const RMS: [&str; 4] = ["rms.x", "rms.y", "rms.z", "rms.objective"];

/// The library's outputs in the order of [`WATCHED`].
fn flat(out: &Outputs) -> Vec<f64> {
    out.sensor_acc
        .iter()
        .chain(out.cg_acc.iter())
        .chain(out.q.iter())
        .chain(out.v.iter())
        .chain(out.base.iter())
        .copied()
        .collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

/// Rounding against the library's integrator: its outputs come from its own
/// products and its speed is summed step by step (the FMU's from the output
/// groups' maps and the speed law's end), so a ramp of 200 steps drifts by a
/// few ulps more.
const LIBRARY_ROUNDING: f64 = 1e-12;

/// Crank speed [Hz] and its rate [Hz/s] over step n: 50 Hz, a ramp down
/// to 46 Hz over steps 150..350, then held.
fn speed_rate(n: usize) -> f64 {
    if (150..350).contains(&n) {
        -20.0
    } else {
        0.0
    }
}

const STEPS: usize = 500;

/// Every watched output and the RMS after each step of the FMU, the shell
/// inputs never set (`zeros` false) or set to 0 with zero derivatives
/// before every step (`zeros` true).
fn fmu_run(fmu: &Fmu, name: &str, zeros: bool) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut s = initialized(fmu, name, &[]);
    let watched = refs(fmu, &WATCHED);
    let shell = refs(fmu, &SHELL_MOTION);
    let speed = refs(fmu, &["crank.speed"]);
    let mut out = Vec::new();
    for n in 0..STEPS {
        if zeros {
            s.set_reals(&shell, &[0.0; 12]).unwrap();
            s.set_input_derivatives(&shell, &[0.0; 12]).unwrap();
        }
        if speed_rate(n) != 0.0 {
            s.set_input_derivatives(&speed, &[speed_rate(n)]).unwrap();
        }
        s.step(n as f64 * H, H).unwrap();
        out.push(read(&mut s, &watched));
    }
    let rms = read(&mut s, &refs(fmu, &RMS));
    (out, rms)
}

/// The same run by the library's rigid-shell integrator, as the binding
/// steps it: `omega + alpha s` over the step, outputs at the ramp's end.
fn library_run() -> Vec<Vec<f64>> {
    let model = Physics::new(&presets::paper()).unwrap();
    let mut integrator = Integrator::new(&model).unwrap();
    let mut state = State::periodic(&model, model.omega, 0.0).unwrap();
    let mut speed = 50.0;
    (0..STEPS)
        .map(|n| {
            let rate = speed_rate(n);
            let (omega, alpha) = (TAU * speed, TAU * rate);
            integrator
                .step_with_square_integral(&mut state, H, omega, alpha)
                .unwrap();
            speed += rate * H;
            let end_omega = if rate == 0.0 { omega } else { TAU * speed };
            flat(&integrator.outputs(&state, end_omega, alpha))
        })
        .collect()
}

#[test]
fn zero_shell_motion_is_the_rigid_shell() {
    let fmu = Fmu::open(common::fmu()).unwrap();
    let (never, never_rms) = fmu_run(&fmu, "never-set", false);
    let (zeros, zeros_rms) = fmu_run(&fmu, "set-to-zero", true);
    assert_eq!(never.len(), STEPS);
    for n in 0..STEPS {
        assert_eq!(
            bits(&never[n]),
            bits(&zeros[n]),
            "never set vs set to 0, step {n}"
        );
    }
    assert_eq!(bits(&never_rms), bits(&zeros_rms));
    // The paper's symmetric layout leaves Z (and so cg.z, cg.vz, cg.az and
    // base.Fz) still: those columns are zero in both, the rest agree.
    let library = library_run();
    let peaks = common::peaks(&library);
    let moving: Vec<usize> = (0..WATCHED.len()).filter(|k| peaks[*k] > 0.0).collect();
    for k in (0..WATCHED.len()).filter(|k| !moving.contains(k)) {
        assert!(
            never.iter().all(|row| row[k] == 0.0),
            "{} moved",
            WATCHED[k]
        );
    }
    let pick = |run: &[Vec<f64>]| -> Vec<Vec<f64>> {
        run.iter()
            .map(|row| moving.iter().map(|k| row[*k]).collect())
            .collect()
    };
    let names: Vec<&str> = moving.iter().map(|k| WATCHED[*k]).collect();
    let library = pick(&library);
    common::assert_runs_agree(
        &names,
        &pick(&never),
        &library,
        &common::peaks(&library),
        LIBRARY_ROUNDING,
    );
}

/// A harmonic shell motion at B: displacement amplitudes [m, rad] and phases.
struct Harmonic {
    amplitude: Vector6<f64>,
    phase: Vector6<f64>,
    omega: f64,
}

impl Harmonic {
    fn new() -> Harmonic {
        Harmonic {
            amplitude: Vector6::new(1e-4, 6e-5, 8e-5, 1e-3, 7e-4, 5e-4),
            phase: Vector6::new(0.0, 0.9, 1.7, 2.3, 3.1, 4.0),
            omega: TAU * 37.0,
        }
    }

    /// The exact motion at t and its exact time derivatives there.
    fn at(&self, t: f64) -> ShellMotion {
        let w = self.omega;
        let sin = self.phase.map(|p| (w * t + p).sin());
        let cos = self.phase.map(|p| (w * t + p).cos());
        let q = self.amplitude.component_mul(&sin);
        let v = self.amplitude.component_mul(&cos) * w;
        ShellMotion {
            q,
            v,
            dq: v,
            dv: -q * (w * w),
        }
    }
}

fn motion_values(m: &ShellMotion) -> Vec<f64> {
    m.q.iter().chain(m.v.iter()).copied().collect()
}

fn motion_derivatives(m: &ShellMotion) -> Vec<f64> {
    m.dq.iter().chain(m.dv.iter()).copied().collect()
}

#[test]
fn a_moving_shell_matches_the_library_shell_input_integrator() {
    let fmu = Fmu::open(common::fmu()).unwrap();
    let mut s = initialized(&fmu, "harmonic-shell", &[]);
    let watched = refs(&fmu, &WATCHED);
    let shell = refs(&fmu, &SHELL_MOTION);
    let model = Physics::new(&presets::paper()).unwrap();
    let mut integrator = Integrator::new(&model).unwrap();
    let mut state = State::periodic(&model, model.omega, 0.0).unwrap();
    let motion = Harmonic::new();
    let mut squares = [0.0; 3];
    let mut got = Vec::new();
    let mut want = Vec::new();
    for n in 0..1000 {
        let t = n as f64 * H;
        let m = motion.at(t);
        s.set_reals(&shell, &motion_values(&m)).unwrap();
        s.set_input_derivatives(&shell, &motion_derivatives(&m))
            .unwrap();
        s.step(t, H).unwrap();
        got.push(read(&mut s, &watched));
        let step = integrator
            .step_with_shell_and_square_integral(&mut state, H, model.omega, 0.0, &m)
            .unwrap();
        for (sum, x) in squares.iter_mut().zip(step) {
            *sum += x;
        }
        let end = m.after(H);
        want.push(flat(&integrator.outputs_with_shell(
            &state,
            model.omega,
            0.0,
            &end,
        )));
        // The inputs followed their derivatives: they read the step's end.
        let inputs = read(&mut s, &shell);
        for (k, (a, b)) in inputs.iter().zip(motion_values(&end)).enumerate() {
            assert!(
                (a - b).abs() <= 1e-15 * b.abs().max(1e-300),
                "{} step {n}",
                SHELL_MOTION[k]
            );
        }
    }
    // 1e-12 of each output's peak: the FMU and the library run the same
    // exact step; only the order of a few floating-point operations may differ.
    common::assert_runs_agree(&WATCHED, &got, &want, &common::peaks(&want), 1e-12);
    let rms = read(&mut s, &refs(&fmu, &RMS[..3]));
    for axis in 0..3 {
        let exact = (squares[axis] / 1.0).sqrt();
        assert!(
            (rms[axis] - exact).abs() <= 1e-12 * exact,
            "rms axis {axis}"
        );
    }
    // The shell's motion changed the response: not the rigid shell's.
    let rigid = library_run();
    assert_ne!(bits(&got[400]), bits(&rigid[400]));
}

#[test]
fn the_base_load_feeds_through_from_the_shell_inputs_before_the_next_step() {
    let fmu = Fmu::open(common::fmu()).unwrap();
    let mut s = initialized(&fmu, "feedthrough", &[]);
    let base = refs(&fmu, &WATCHED[21..]);
    let sensor = refs(&fmu, &WATCHED[..3]);
    let model = Physics::new(&presets::paper()).unwrap();
    for n in 0..100 {
        s.step(n as f64 * H, H).unwrap();
    }
    let before = read(&mut s, &base);
    let sensor_before = read(&mut s, &sensor);
    // A displacement and a velocity of the shell along each axis in turn:
    // f_B changes by -K_ss q_s - C_ss q_s' (docs/model.md §11.2), now.
    for k in 0..6 {
        for (offset, matrix, size) in [
            (0, &model.shell_stiffness, 1e-4),
            (6, &model.shell_damping, 1e-2),
        ] {
            let mut values = [0.0; 12];
            values[offset + k] = size;
            s.set_reals(&refs(&fmu, &SHELL_MOTION), &values).unwrap();
            let after = read(&mut s, &base);
            let mut q_s = Vector6::zeros();
            q_s[k] = size;
            let expected = -(matrix * q_s);
            for i in 0..6 {
                // f_B(q_s) = f_B(0) - K q_s: one subtraction's rounding of |f_B|.
                let scale = before[i].abs().max(after[i].abs()).max(expected[i].abs());
                assert!(
                    (after[i] - before[i] - expected[i]).abs() <= 4.0 * f64::EPSILON * scale,
                    "{} after {} = {size}: {} vs {}",
                    WATCHED[21 + i],
                    SHELL_MOTION[offset + k],
                    after[i] - before[i],
                    expected[i]
                );
            }
            assert!(expected.norm() > 0.0);
        }
    }
    // The accelerations see the moving spring bottoms too; back at zero, all is as before.
    assert_ne!(read(&mut s, &sensor), sensor_before);
    // (Back on the periodic solution's own formula or through the general
    // one: the same to rounding.)
    s.set_reals(&refs(&fmu, &SHELL_MOTION), &[0.0; 12]).unwrap();
    for (now, then) in [
        (read(&mut s, &base), before),
        (read(&mut s, &sensor), sensor_before),
    ] {
        let peak = then.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in now.iter().zip(&then) {
            assert!((a - b).abs() <= 1e-13 * peak, "{a} vs {b}");
        }
    }
}
