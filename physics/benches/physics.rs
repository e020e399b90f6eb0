//! Physics benchmarks: `cargo bench --bench physics`.
//!
//! Prints ns per time step at a 1 kHz communication step at constant speed
//! (with the error against the exact steady state), with and without shell
//! motion inputs, of the shell alone and of the coupled system, ns per step
//! during a run-up, and µs per steady-state objective evaluation (assembly
//! included).

use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Instant;

use compressor_physics::model::{
    presets, steady_rms, Compressor, Coupled, CoupledIntegrator, CoupledState, Integrator, Param,
    PeriodicSolution, Shell, ShellIntegrator, ShellLoad, ShellMotion, ShellState, State,
};
use nalgebra::Vector6;
use num_complex::Complex64;

const STEP: f64 = 1e-3;

/// Best of `rounds` timings of `f`, in seconds.
fn best_of(rounds: usize, mut f: impl FnMut()) -> f64 {
    (0..rounds)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Best-of-3 ns per call of `f` over `steps` calls.
fn ns_per_step(steps: usize, mut f: impl FnMut()) -> f64 {
    best_of(3, || {
        for _ in 0..steps {
            f();
        }
    }) / steps as f64
        * 1e9
}

fn constant_speed(model: &Compressor) {
    let omega = model.omega;
    let steps = 1_000_000;
    let mut integrator = Integrator::new(model).unwrap();
    let mut state = State::periodic(model, omega, 0.0).unwrap();
    integrator.step(&mut state, STEP, omega, 0.0).unwrap();
    let step_only = ns_per_step(steps, || {
        integrator
            .step(black_box(&mut state), STEP, omega, 0.0)
            .unwrap();
    });
    let with_outputs = ns_per_step(steps, || {
        integrator.step(&mut state, STEP, omega, 0.0).unwrap();
        black_box(integrator.outputs(&state, omega, 0.0));
    });
    let fmu_path = |integrator: &mut Integrator, state: &mut State| {
        black_box(
            integrator
                .step_with_square_integral(state, STEP, omega, 0.0)
                .unwrap(),
        );
        black_box(integrator.sensor_acceleration(state, omega, 0.0));
    };
    let with_rms = ns_per_step(steps, || fmu_path(&mut integrator, &mut state));
    // From rest the transient is not negligible: its Gramian terms enter.
    let mut from_rest = State::rest(0.0);
    let with_rms_transient = ns_per_step(steps / 10, || {
        if from_rest.time > 0.5 {
            from_rest = State::rest(0.0);
        }
        fmu_path(&mut integrator, &mut from_rest)
    });
    println!("constant speed, 1 kHz step: {step_only:7.1} ns/step (state update only)");
    println!(
        "constant speed, 1 kHz step: {with_rms:7.1} ns/step (FMU path: step + square integral + sensor acceleration), {with_rms_transient:.1} with a transient"
    );
    // Error against the exact periodic solution over 10 s of 1 kHz steps.
    let exact = PeriodicSolution::solve(model, omega).unwrap();
    let mut integrator = Integrator::new(model).unwrap();
    let mut state = State::periodic(model, omega, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for n in 1..=10_000 {
        integrator.step(&mut state, STEP, omega, 0.0).unwrap();
        let angle = omega * n as f64 * STEP;
        let mut acc = nalgebra::Vector3::zeros();
        for h in &exact.harmonics {
            let w = h.frequency;
            let phasor = Complex64::from_polar(-w * w, f64::from(h.order) * angle);
            let q = h.displacement.map(|c| (c * phasor).re);
            acc += model.sensor_map * q;
        }
        let got = integrator.outputs(&state, omega, 0.0).sensor_acc;
        worst = worst.max((got - acc).norm());
        scale = scale.max(acc.norm());
    }
    println!(
        "constant speed, 1 kHz step: {:7.1} ns/step (step + outputs), max error vs exact steady state {:.1e} (relative to peak)",
        with_outputs,
        worst / scale
    );
}

/// The compressor with shell motion inputs that change every step, the shell
/// alone under a ramped load, the coupled system (state updates at 1 kHz).
fn with_shell() {
    let params = presets::load("paper").unwrap();
    let coupled = Coupled::new(&params).unwrap();
    let omega = coupled.omega();
    let steps = 1_000_000;

    let model = &coupled.compressor;
    let mut integrator = Integrator::new(model).unwrap();
    let mut state = State::periodic(model, omega, 0.0).unwrap();
    let mut motion = ShellMotion {
        q: Vector6::repeat(1e-6),
        v: Vector6::repeat(1e-4),
        dq: Vector6::repeat(1e-4),
        dv: Vector6::repeat(1e-3),
    };
    let seconds = best_of(3, || {
        for n in 0..steps {
            motion.q[0] = 1e-6 * (n % 7) as f64;
            integrator
                .step_with_shell(black_box(&mut state), STEP, omega, 0.0, black_box(&motion))
                .unwrap();
        }
    });
    println!(
        "with shell inputs, 1 kHz:   {:7.1} ns/step (state update only, inputs changing every step)",
        seconds / steps as f64 * 1e9
    );

    let seconds = best_of(3, || {
        for n in 0..steps {
            motion.q[0] = 1e-6 * (n % 7) as f64;
            black_box(
                integrator
                    .step_with_shell_and_square_integral(&mut state, STEP, omega, 0.0, &motion)
                    .unwrap(),
            );
            let end = motion.after(STEP);
            black_box(integrator.sensor_acceleration_with_shell(&state, omega, 0.0, &end));
        }
    });
    println!(
        "with shell inputs, 1 kHz:   {:7.1} ns/step (FMU path: step + square integral + sensor acceleration)",
        seconds / steps as f64 * 1e9
    );

    let shell = Shell::new(&params).unwrap();
    let mut integrator = ShellIntegrator::new(&shell).unwrap();
    let mut state = ShellState::rest(0.0);
    let mut load = ShellLoad {
        value: Vector6::repeat(1.0),
        rate: Vector6::repeat(10.0),
    };
    let seconds = best_of(3, || {
        for n in 0..steps {
            load.value[0] = (n % 7) as f64;
            integrator
                .step(black_box(&mut state), STEP, black_box(&load))
                .unwrap();
        }
    });
    println!(
        "shell alone, 1 kHz:         {:7.1} ns/step (state update only, ramped load)",
        seconds / steps as f64 * 1e9
    );

    let mut integrator = CoupledIntegrator::new(&coupled).unwrap();
    let mut state = CoupledState::periodic(&coupled, omega, 0.0).unwrap();
    integrator.step(&mut state, STEP, omega, 0.0).unwrap();
    let step_only = ns_per_step(steps, || {
        integrator
            .step(black_box(&mut state), STEP, omega, 0.0)
            .unwrap();
    });
    let with_outputs = ns_per_step(steps, || {
        integrator.step(&mut state, STEP, omega, 0.0).unwrap();
        black_box(integrator.outputs(&state, omega, 0.0));
    });
    let with_rms = ns_per_step(steps, || {
        black_box(
            integrator
                .step_with_square_integral(&mut state, STEP, omega, 0.0)
                .unwrap(),
        );
        black_box(integrator.sensor_acceleration(&state, omega, 0.0));
    });
    println!(
        "coupled, 1 kHz:             {step_only:7.1} ns/step (state update only), {with_outputs:.1} ns/step (step + outputs)"
    );
    println!(
        "coupled, 1 kHz:             {with_rms:7.1} ns/step (FMU path: step + 9 square integrals + sensor acceleration)"
    );
}

fn run_up(model: &Compressor) {
    // Standstill to 50 Hz in 1 s, as the library drives it (linear speed per step).
    let steps = 200_000;
    let alpha = TAU * 50.0;
    let seconds = best_of(3, || {
        let mut integrator = Integrator::new(model).unwrap();
        let mut state = State::rest(0.0);
        for n in 0..steps {
            let omega = (alpha * n as f64 * STEP).min(TAU * 50.0);
            let rate = if omega < TAU * 50.0 { alpha } else { 0.0 };
            integrator.step(&mut state, STEP, omega, rate).unwrap();
            black_box(integrator.outputs(&state, omega, rate));
        }
    });
    println!(
        "run-up 0-50 Hz in 1 s:       {:7.1} ns/step (first 1000 steps accelerate, the rest hold 50 Hz)",
        seconds / steps as f64 * 1e9
    );
    // All steps accelerating: the varying-speed path only.
    let seconds = best_of(3, || {
        let mut integrator = Integrator::new(model).unwrap();
        let mut state = State::rest(0.0);
        for n in 0..steps {
            let omega = alpha * 1e-3 * n as f64 * STEP;
            integrator
                .step(&mut state, STEP, omega, alpha * 1e-3)
                .unwrap();
            black_box(integrator.outputs(&state, omega, alpha * 1e-3));
        }
    });
    println!(
        "accelerating every step:     {:7.1} ns/step (varying-speed quadrature path)",
        seconds / steps as f64 * 1e9
    );
}

fn objective(params: &compressor_physics::model::Parameters) {
    let evaluations = 200_000;
    let mut p = params.clone();
    let seconds = best_of(3, || {
        for n in 0..evaluations {
            p.set(Param::SpringCoilDiameter, 8e-3 + 1e-8 * (n % 1000) as f64)
                .unwrap();
            let model = Compressor::new(black_box(&p)).unwrap();
            black_box(steady_rms(&model).unwrap().objective);
        }
    });
    println!(
        "steady-state objective:      {:7.3} µs/evaluation (design-mode assembly + harmonic solve)",
        seconds / evaluations as f64 * 1e6
    );
}

/// `cargo bench --bench physics [SECTION]`: runs the sections whose name
/// contains SECTION (all without one), e.g. `coupled` alone under a profiler.
fn main() {
    let filter = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with("--"))
        .unwrap_or_default();
    let paper = presets::load("paper").unwrap();
    let model = Compressor::new(&paper).unwrap();
    let sections: [(&str, &dyn Fn()); 4] = [
        ("constant", &|| constant_speed(&model)),
        ("shell coupled", &with_shell),
        ("run-up", &|| run_up(&model)),
        ("objective", &|| {
            objective(&presets::load("paper-design").unwrap())
        }),
    ];
    for (name, run) in sections {
        if name.contains(filter.as_str()) {
            run();
        }
    }
}
