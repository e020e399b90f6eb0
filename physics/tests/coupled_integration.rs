//! Exact time integration with a moving shell, of the shell alone and of the
//! coupled compressor-in-shell system (docs/model.md §8.3, §11), against
//! independent fine quadratures, energy, the coupled harmonic balance and the
//! rigid-shell model it must reproduce bit for bit.

use std::f64::consts::TAU;

use compressor_physics::model::{
    presets, Compressor, Coupled, CoupledIntegrator, CoupledState, CoupledSteady, DampingModel,
    Integrator, Param, Shell, ShellIntegrator, ShellLoad, ShellMotion, ShellState, State,
};
use nalgebra::{SVector, Vector2, Vector6};

fn paper_model() -> Compressor {
    Compressor::new(&presets::paper()).unwrap()
}

/// A shell motion of realistic size (0.1 mm, a few mrad, their rates).
fn some_shell_motion() -> ShellMotion {
    ShellMotion {
        q: Vector6::new(1e-4, -2e-4, 5e-5, 1e-3, -2e-3, 5e-4),
        v: Vector6::new(2e-2, 1e-2, -3e-2, 0.1, 0.05, -0.2),
        dq: Vector6::new(3e-3, -1e-3, 2e-3, 4e-2, 1e-2, -2e-2),
        dv: Vector6::new(-0.5, 0.3, 0.8, -2.0, 1.5, 0.7),
    }
}

fn bits(values: impl IntoIterator<Item = f64>) -> Vec<u64> {
    values.into_iter().map(f64::to_bits).collect()
}

#[test]
fn a_shell_at_rest_gives_the_rigid_shell_results_bit_for_bit() {
    let model = paper_model();
    let omega = model.omega;
    for start in [
        State::rest(0.0),
        State::periodic(&model, omega, 0.0).unwrap(),
    ] {
        let mut rigid = Integrator::new(&model).unwrap();
        let mut moving = Integrator::new(&model).unwrap();
        let (mut a, mut b) = (start, start);
        let at_rest = ShellMotion::at_rest();
        for n in 0..3000 {
            // Constant speed, a run-down, a held lower speed; two step lengths.
            let (w, alpha) = match n {
                0..1000 => (omega, 0.0),
                1000..2000 => (omega * (1.0 - (n - 1000) as f64 * 2e-4), -omega * 0.2),
                _ => (omega * 0.8, 0.0),
            };
            let h = if n % 5 == 2 { 1.7e-3 } else { 1e-3 };
            let (ia, ib) = if n % 3 == 0 {
                rigid.step(&mut a, h, w, alpha).unwrap();
                moving
                    .step_with_shell(&mut b, h, w, alpha, &at_rest)
                    .unwrap();
                ([0.0; 3], [0.0; 3])
            } else {
                (
                    rigid
                        .step_with_square_integral(&mut a, h, w, alpha)
                        .unwrap(),
                    moving
                        .step_with_shell_and_square_integral(&mut b, h, w, alpha, &at_rest)
                        .unwrap(),
                )
            };
            let oa = rigid.outputs(&a, w, alpha);
            let ob = moving.outputs_with_shell(&b, w, alpha, &at_rest);
            let all = |s: &State, i: [f64; 3], o: &compressor_physics::model::Outputs| {
                let mut v: Vec<f64> = s.q.iter().chain(s.v.iter()).copied().collect();
                v.extend([s.angle, s.time]);
                v.extend(i);
                v.extend(
                    o.sensor_acc
                        .iter()
                        .chain(o.cg_acc.iter())
                        .chain(o.base.iter()),
                );
                bits(v)
            };
            assert_eq!(all(&a, ia, &oa), all(&b, ib, &ob), "step {n}");
        }
    }
}

/// Classical RK4 with `n` substeps of `q'' = acc(t, q, q')` from `(q, v)`
/// over `h`, and the composite Simpson integral of `square(t, q, q')` on the
/// substep grid (`n` even): an independent reference for the exact steps.
fn rk4_simpson<const D: usize, const R: usize>(
    (mut q, mut v): (SVector<f64, D>, SVector<f64, D>),
    h: f64,
    n: usize,
    acc: impl Fn(f64, &SVector<f64, D>, &SVector<f64, D>) -> SVector<f64, D>,
    square: impl Fn(f64, &SVector<f64, D>, &SVector<f64, D>) -> SVector<f64, R>,
) -> (SVector<f64, D>, SVector<f64, D>, SVector<f64, R>) {
    let dt = h / n as f64;
    let mut sum = square(0.0, &q, &v);
    for k in 0..n {
        let t = k as f64 * dt;
        let k1 = (v, acc(t, &q, &v));
        let (q2, v2) = (q + k1.0 * (dt / 2.0), v + k1.1 * (dt / 2.0));
        let k2 = (v2, acc(t + dt / 2.0, &q2, &v2));
        let (q3, v3) = (q + k2.0 * (dt / 2.0), v + k2.1 * (dt / 2.0));
        let k3 = (v3, acc(t + dt / 2.0, &q3, &v3));
        let (q4, v4) = (q + k3.0 * dt, v + k3.1 * dt);
        let k4 = (v4, acc(t + dt, &q4, &v4));
        q += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
        v += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
        let weight = if k + 1 == n {
            1.0
        } else if k % 2 == 0 {
            4.0
        } else {
            2.0
        };
        sum += square(t + dt, &q, &v) * weight;
    }
    (q, v, sum * (dt / 3.0))
}

/// `M q'' + C q' + K q = T_F^T F + K_cs q_s + C_cs q_s'` by [`rk4_simpson`]
/// with `n` substeps, written from the model's matrices (not the integrator's
/// first-order form); the end state and the squared sensor acceleration's integral.
fn compressor_rk4(
    model: &Compressor,
    start: &State,
    h: f64,
    omega: f64,
    alpha: f64,
    shell: &ShellMotion,
    n: usize,
) -> (Vector6<f64>, Vector6<f64>, [f64; 3]) {
    let minv = model.mass.try_inverse().unwrap();
    let acc = |t: f64, q: &Vector6<f64>, v: &Vector6<f64>| {
        let angle = start.angle + omega * t + 0.5 * alpha * t * t;
        let force: Vector2<f64> = model.excitation.force(angle, omega + alpha * t, alpha);
        let (qs, vs) = (shell.q + shell.dq * t, shell.v + shell.dv * t);
        minv * (model.force_map * force
            + model.coupling_stiffness * qs
            + model.coupling_damping * vs
            - model.stiffness * q
            - model.damping * v)
    };
    let square = |t: f64, q: &Vector6<f64>, v: &Vector6<f64>| {
        (model.sensor_map * acc(t, q, v)).map(|a| a * a)
    };
    let (q, v, integral) = rk4_simpson((start.q, start.v), h, n, acc, square);
    (q, v, integral.into())
}

fn relative_error<const D: usize>(got: &SVector<f64, D>, want: &SVector<f64, D>) -> f64 {
    (got - want).norm() / want.norm()
}

#[test]
fn compressor_step_with_a_moving_shell_matches_a_fine_quadrature() {
    let model = paper_model();
    let omega = model.omega;
    let shell = some_shell_motion();
    let mut transient = State::rest(0.0);
    transient.angle = 1.1;
    let periodic = State::periodic(&model, omega, 0.0).unwrap();
    // Constant speed (closed form) with long and short steps, and a run-up
    // (quadrature path), from a transient and from the periodic state.
    for (start, h, alpha) in [
        (transient, 0.2, 0.0),
        (transient, 0.013, 0.0),
        (periodic, 0.05, 0.0),
        (transient, 0.05, TAU * 100.0),
        (periodic, 0.02, -TAU * 200.0),
    ] {
        let mut integrator = Integrator::new(&model).unwrap();
        let mut state = start;
        let got = integrator
            .step_with_shell_and_square_integral(&mut state, h, omega, alpha, &shell)
            .unwrap();
        // 20000 RK4/Simpson substeps: the fastest phase per substep is
        // (2 x 314 + 100 rad/s) x 1e-5 s < 1e-2, so both quadratures err by
        // about (1e-2)^4 / 100 = 1e-10 relative; 1e-8 leaves a margin.
        let (q, v, want) = compressor_rk4(&model, &start, h, omega, alpha, &shell, 20_000);
        let tolerance = 1e-8;
        assert!(
            relative_error(&state.q, &q) < tolerance,
            "h {h} alpha {alpha}: q {} vs {}",
            state.q,
            q
        );
        assert!(
            relative_error(&state.v, &v) < tolerance,
            "h {h} alpha {alpha}: v {} vs {}",
            state.v,
            v
        );
        for axis in 0..3 {
            let relative = (got[axis] - want[axis]).abs() / want[axis];
            assert!(
                relative < tolerance,
                "h {h} alpha {alpha}: {got:?} vs {want:?}"
            );
        }
        // The shell input matters: without it the result is far off.
        let mut rigid = Integrator::new(&model).unwrap();
        let mut other = start;
        rigid.step(&mut other, h, omega, alpha).unwrap();
        assert!(relative_error(&other.q, &q) > 1e-3);
    }
}

#[test]
fn outputs_with_a_moving_shell_follow_the_deflections() {
    // f_B and q'' from the deflections T(r_i) q - T(rho_i) q_s, written out.
    let model = paper_model();
    let integrator = Integrator::new(&model).unwrap();
    let state = State::periodic(&model, model.omega, 0.0).unwrap();
    let shell = some_shell_motion();
    let out = integrator.outputs_with_shell(&state, model.omega, 0.0, &shell);
    let force = model.excitation.force(state.angle, model.omega, 0.0);
    let minv = model.mass.try_inverse().unwrap();
    let acc = minv
        * (model.force_map * force
            + model.coupling_stiffness * shell.q
            + model.coupling_damping * shell.v
            - model.stiffness * state.q
            - model.damping * state.v);
    let base = model.shell_load(&state.q, &state.v, &shell.q, &shell.v);
    assert!(relative_error(&out.cg_acc, &acc) < 1e-12);
    assert!(relative_error(&out.sensor_acc, &(model.sensor_map * acc)) < 1e-12);
    assert!(relative_error(&out.base, &base) < 1e-12);
}

#[test]
fn shell_step_under_a_ramped_load_matches_a_fine_quadrature() {
    let shell = Shell::new(&presets::paper()).unwrap();
    let minv = shell.mass.try_inverse().unwrap();
    let load = ShellLoad {
        value: Vector6::new(3.0, -2.0, 5.0, 0.1, -0.3, 0.05),
        rate: Vector6::new(-200.0, 150.0, 400.0, 10.0, 20.0, -5.0),
    };
    let mut start = ShellState::rest(0.0);
    start.q = Vector6::new(1e-5, 0.0, -2e-5, 1e-4, 0.0, 3e-4);
    start.v = Vector6::new(0.0, 1e-3, 0.0, 0.0, -1e-2, 0.0);
    for h in [0.05, 1e-3] {
        let mut integrator = ShellIntegrator::new(&shell).unwrap();
        let mut state = start;
        let got = integrator
            .step_with_square_integral(&mut state, h, &load)
            .unwrap();
        // RK4 + Simpson from the shell's own matrices; the shell modes reach
        // about 250 Hz, so 1e5 substeps of h/1e5 keep w dt below 1e-3.
        let acc = |t: f64, q: &Vector6<f64>, v: &Vector6<f64>| {
            minv * (load.value + load.rate * t - shell.stiffness * q - shell.damping * v)
        };
        let cabinet = |_: f64, q: &Vector6<f64>, v: &Vector6<f64>| {
            (shell.stiffness * q + shell.damping * v).map(|f| f * f)
        };
        let (q, v, want) = rk4_simpson((start.q, start.v), h, 100_000, acc, cabinet);
        let tolerance = 1e-8;
        assert!(
            relative_error(&state.q, &q) < tolerance,
            "h {h}: {} vs {}",
            state.q,
            q
        );
        assert!(
            relative_error(&state.v, &v) < tolerance,
            "h {h}: {} vs {}",
            state.v,
            v
        );
        for axis in 0..6 {
            let relative = (got[axis] - want[axis]).abs() / want[axis];
            assert!(relative < tolerance, "h {h} axis {axis}: {got:?} vs {want}");
        }
    }
}

#[test]
fn undamped_coupled_free_vibration_conserves_energy() {
    let mut p = presets::paper();
    p.set_damping_model(DampingModel::Undamped);
    p.set(Param::GrommetBeta, 0.0).unwrap();
    let coupled = Coupled::new(&p).unwrap();
    assert_eq!(
        coupled.damping,
        compressor_physics::model::coupled::Matrix12::zeros()
    );
    let mut integrator = CoupledIntegrator::new(&coupled).unwrap();
    let mut state = CoupledState::rest(0.0);
    state.q = Vector6::new(1e-3, -5e-4, 2e-4, 1e-2, -5e-3, 2e-3);
    state.shell_v = Vector6::new(1e-2, 0.0, -2e-2, 0.0, 0.1, 0.05);
    let start = integrator.energy(&state);
    let mut worst: f64 = 0.0;
    // The crank at standstill exerts no force: a free vibration.
    for _ in 0..100_000 {
        integrator.step(&mut state, 1e-3, 0.0, 0.0).unwrap();
        worst = worst.max((integrator.energy(&state) / start - 1.0).abs());
    }
    assert!(worst < 1e-9, "energy drifts by {worst:e}");
    // The motion is not trivially at rest.
    assert!(state.q.norm() > 1e-5 && state.shell_q.norm() > 1e-7);
}

#[test]
fn coupled_periodic_start_stays_on_the_harmonic_balance() {
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let omega = coupled.omega();
    let steady = CoupledSteady::solve(&coupled, omega).unwrap();
    let mut integrator = CoupledIntegrator::new(&coupled).unwrap();
    let mut state = CoupledState::periodic(&coupled, omega, 0.0).unwrap();
    let h = 1e-3;
    // 50 Hz at 1 kHz: 20 steps a period; 1 s is 50 whole periods.
    let steps = 1000;
    let (mut sensor, mut cabinet) = ([0.0; 3], [0.0; 6]);
    let mut worst: f64 = 0.0;
    for n in 1..=steps {
        let squares = integrator
            .step_with_square_integral(&mut state, h, omega, 0.0)
            .unwrap();
        sensor
            .iter_mut()
            .zip(squares.sensor)
            .for_each(|(s, x)| *s += x);
        cabinet
            .iter_mut()
            .zip(squares.cabinet)
            .for_each(|(s, x)| *s += x);
        let (x, v) = steady.solution.state_at(omega * n as f64 * h);
        let (gx, gv) = state.coordinates();
        worst = worst
            .max(relative_error(&gx, &x))
            .max(relative_error(&gv, &v));
    }
    assert!(
        worst < 1e-9,
        "state leaves the periodic solution by {worst:e}"
    );
    let time = steps as f64 * h;
    for (axis, (square, want)) in sensor.iter().zip(steady.rms.sensor).enumerate() {
        let rms = (square / time).sqrt();
        assert!(
            (rms / want - 1.0).abs() < 1e-9,
            "sensor {axis}: {rms} vs {want}"
        );
    }
    // Z force and the moment about Z vanish by symmetry: relative to the largest.
    let want = [steady.rms.cabinet_force, steady.rms.cabinet_moment].concat();
    let scale = want.iter().fold(0.0_f64, |m, w| m.max(*w));
    for (axis, (square, want)) in cabinet.iter().zip(want).enumerate() {
        let rms = (square / time).sqrt();
        assert!(
            (rms - want).abs() < 1e-9 * scale,
            "cabinet {axis}: {rms} vs {want}"
        );
    }
    // The outputs agree with the harmonic balance's outputs.
    let out = integrator.outputs(&state, omega, 0.0);
    let angle = omega * time;
    let at = |amplitudes: &[Vector6<num_complex::Complex64>]| {
        amplitudes
            .iter()
            .zip(&steady.solution.harmonics)
            .map(|(a, h)| {
                a.map(|c| {
                    (c * num_complex::Complex64::from_polar(1.0, f64::from(h.order) * angle)).re
                })
            })
            .sum::<Vector6<f64>>()
    };
    assert!(relative_error(&out.shell.cabinet, &at(&steady.cabinet)) < 1e-8);
    assert!(relative_error(&out.compressor.base, &at(&steady.base)) < 1e-8);
}

#[test]
fn coupled_run_up_from_rest_matches_the_compressor_driven_by_its_shell() {
    // The compressor-with-shell-input driven by the exact coupled shell motion,
    // interpolated linearly over each step, reproduces the coupled compressor
    // state with an error falling as h^2 (the input's interpolation error).
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let omega = coupled.omega();
    let run = |h: f64| {
        let mut exact = CoupledIntegrator::new(&coupled).unwrap();
        let mut driven = Integrator::new(&coupled.compressor).unwrap();
        let mut c = CoupledState::periodic(&coupled, omega, 0.0).unwrap();
        let mut s = State {
            q: c.q,
            v: c.v,
            angle: 0.0,
            time: 0.0,
        };
        let steps = (0.1 / h).round() as usize;
        for _ in 0..steps {
            let before = c;
            exact.step(&mut c, h, omega, 0.0).unwrap();
            let motion = ShellMotion {
                q: before.shell_q,
                v: before.shell_v,
                dq: (c.shell_q - before.shell_q) / h,
                dv: (c.shell_v - before.shell_v) / h,
            };
            driven
                .step_with_shell(&mut s, h, omega, 0.0, &motion)
                .unwrap();
        }
        relative_error(&s.q, &c.q)
    };
    let (coarse, fine) = (run(1e-3), run(5e-4));
    let order = (coarse / fine).log2();
    assert!(
        (1.7..2.3).contains(&order),
        "errors {coarse:e} {fine:e}: order {order}"
    );
    assert!(fine < 1e-3, "error {fine:e}");
}
