//! The physics library against closed forms, hand values and the paper.

use std::f64::consts::{PI, TAU};

use compressor_physics::model::paper::{table2, table3::Table3, table5, table6};
use compressor_physics::model::{
    modes, presets, simulate, spectrum, steady_rms, Arrangement, Compressor, DampingModel,
    ExcitationType, Integrator, Param, Parameters, PeriodicSolution, SpeedProfile, StartMode,
    State,
};
use nalgebra::Vector3;

fn paper() -> Parameters {
    presets::load("paper").unwrap()
}

fn with(mut p: Parameters, changes: &[(Param, f64)]) -> Parameters {
    for (param, value) in changes {
        p.set(*param, *value).unwrap();
    }
    p
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn vertical_mode_is_sqrt_4k_over_m() {
    let model = Compressor::new(&paper()).unwrap();
    let t = Table3::of_preset();
    let expected = (4.0 * t.axial_rate / t.mass).sqrt() / TAU;
    let z = modes(&model).into_iter().find(|m| m.label == "Z").unwrap();
    assert!(
        relative(z.frequency, expected) < 1e-12,
        "{} {expected}",
        z.frequency
    );
}

#[test]
fn torsion_mode_is_sqrt_kpsipsi_over_ipsi() {
    let model = Compressor::new(&paper()).unwrap();
    let k = model.spring.lateral_rate;
    let t = Table3::of_preset();
    let (a, b, l) = (t.a, t.b, t.l);
    let k_psi = 2.0 * k * (a * a + b * b + 2.0 * l * l);
    let expected = (k_psi / t.moments[2]).sqrt() / TAU;
    let psi = modes(&model)
        .into_iter()
        .find(|m| m.label == "psi")
        .unwrap();
    assert!(relative(psi.frequency, expected) < 1e-12);
}

/// The coupled {X, theta} pair from the 2x2 closed form of docs/model.md §5.
fn x_theta_pair(params: &Parameters) -> (f64, f64, f64, f64) {
    let model = Compressor::new(params).unwrap();
    let k = model.spring.lateral_rate;
    let kk = model.spring.axial_rate;
    let (a, b, d) = (model.layout.a, model.layout.b, model.layout.d);
    let (m, i) = (params[Param::BodyMass], params[Param::BodyIyy]);
    let kx = 4.0 * k;
    let kt = 2.0 * kk * (a * a + b * b) + 4.0 * k * d * d;
    let kxt = -4.0 * k * d;
    let (p, q) = (kx / m, kt / i);
    let root = ((p - q).powi(2) + 4.0 * kxt * kxt / (m * i)).sqrt();
    let f1 = (0.5 * (p + q - root)).sqrt() / TAU;
    let f2 = (0.5 * (p + q + root)).sqrt() / TAU;
    (f1, f2, p.sqrt() / TAU, q.sqrt() / TAU)
}

#[test]
fn x_theta_pair_matches_closed_form_and_its_invariant() {
    for d in [0.0, 0.03, 0.05761, 0.09] {
        let params = with(paper(), &[(Param::BodyCgHeight, d)]);
        let (f1, f2, fx0, ft0) = x_theta_pair(&params);
        let _ = ft0;
        let found: Vec<f64> = modes(&Compressor::new(&params).unwrap())
            .iter()
            .filter(|m| m.label == "X" || m.label == "theta")
            .map(|m| m.frequency)
            .collect();
        let mut found = found;
        found.sort_by(f64::total_cmp);
        assert!(relative(found[0], f1) < 1e-10, "d={d}: {found:?} vs {f1}");
        assert!(relative(found[1], f2) < 1e-10, "d={d}: {found:?} vs {f2}");
        // f1 f2 = f_X0 f_theta0 independently of d, with f_X0 the sway on k'
        // alone and f_theta0 the rocking on the axial rates alone.
        let model = Compressor::new(&params).unwrap();
        let (kk, a) = (model.spring.axial_rate, model.layout.a);
        let rocking = (2.0 * kk * 2.0 * a * a / params[Param::BodyIyy]).sqrt() / TAU;
        assert!(relative(f1 * f2, fx0 * rocking) < 1e-12);
    }
}

#[test]
fn stiffness_is_symmetric_positive_definite_and_matches_model_md_terms() {
    let params = with(
        paper(),
        &[
            (Param::MountArrangement, Arrangement::Explicit.into()),
            (Param::MountA, 0.05),
            (Param::MountB, 0.03),
            (Param::MountL, 0.04),
        ],
    );
    let model = Compressor::new(&params).unwrap();
    let kmat = model.stiffness;
    assert!((kmat - kmat.transpose()).abs().max() < 1e-9);
    assert!(kmat.cholesky().is_some());
    let (k, kk) = (model.spring.lateral_rate, model.spring.axial_rate);
    let (a, b, l, d) = (0.05, 0.03, 0.04, params[Param::BodyCgHeight]);
    let expect = [
        ((0, 0), 4.0 * k),
        ((0, 4), -4.0 * k * d),
        ((1, 3), 4.0 * k * d),
        ((1, 5), 2.0 * k * (a - b)),
        ((2, 2), 4.0 * kk),
        ((2, 4), -2.0 * kk * (a - b)),
        ((3, 3), 4.0 * (kk * l * l + k * d * d)),
        ((3, 5), 2.0 * k * d * (a - b)),
        ((4, 4), 2.0 * kk * (a * a + b * b) + 4.0 * k * d * d),
        ((5, 5), 2.0 * k * (a * a + b * b + 2.0 * l * l)),
    ];
    for ((i, j), value) in expect {
        assert!(
            (kmat[(i, j)] - value).abs() < 1e-9 * value.abs().max(1.0),
            "K[{i},{j}] = {} expected {value}",
            kmat[(i, j)]
        );
    }
}

#[test]
fn static_sag_is_mg_over_4k() {
    let model = Compressor::new(&paper()).unwrap();
    let t = Table3::of_preset();
    let g = paper()[Param::Gravity];
    let expected = t.mass * g / (4.0 * t.axial_rate);
    assert!(relative(model.spring.static_sag, expected) < 1e-14);
    // And the stiffness matrix carries the weight with that sag.
    let weight = nalgebra::Vector6::new(0.0, 0.0, t.mass * g, 0.0, 0.0, 0.0);
    let sag = model.stiffness.lu().solve(&weight).unwrap();
    assert!(relative(sag[2], expected) < 1e-12);
}

#[test]
fn undamped_free_vibration_conserves_energy_over_1e5_steps() {
    let params = with(
        paper(),
        &[
            (Param::DampingModel, DampingModel::Undamped.into()),
            (Param::CrankSpeed, 0.0),
        ],
    );
    let model = Compressor::new(&params).unwrap();
    let mut integrator = Integrator::new(&model).unwrap();
    let mut state = State::rest(0.0);
    state.q = nalgebra::Vector6::new(1e-3, -2e-3, 5e-4, 0.01, -0.02, 0.015);
    state.v = nalgebra::Vector6::new(0.01, 0.0, -0.02, 0.1, 0.0, -0.05);
    let e0 = integrator.energy(&state);
    let mut worst: f64 = 0.0;
    for _ in 0..100_000 {
        integrator.step(&mut state, 1e-3, 0.0, 0.0).unwrap();
        worst = worst.max(relative(integrator.energy(&state), e0));
    }
    assert!(worst < 1e-9, "energy drift {worst:e}");
}

#[test]
fn time_domain_rms_from_periodic_start_equals_harmonic_rms() {
    let model = Compressor::new(&paper()).unwrap();
    let exact = steady_rms(&model).unwrap();
    // One second: 50 whole crank periods sampled at 1 kHz.
    let run = simulate(
        &model,
        SpeedProfile::Constant(50.0),
        StartMode::Periodic,
        1e-3,
        1.0,
    )
    .unwrap();
    let mut rms = [0.0; 3];
    let samples = &run.outputs[1..];
    for o in samples {
        for (axis, r) in rms.iter_mut().enumerate() {
            *r += o.sensor_acc[axis].powi(2);
        }
    }
    for (axis, r) in rms.iter().enumerate() {
        let value = (r / samples.len() as f64).sqrt();
        assert!(
            relative(value, exact.sensor[axis]) < 1e-6,
            "axis {axis}: {value} vs {}",
            exact.sensor[axis]
        );
    }
}

#[test]
fn varying_speed_path_agrees_with_exact_constant_speed_path() {
    // A tiny alpha forces the quadrature path; it must agree with the exact
    // path to far better than the 1e-6 target over 2 s.
    let model = Compressor::new(&paper()).unwrap();
    let mut exact = Integrator::new(&model).unwrap();
    let mut quad = Integrator::new(&model).unwrap();
    let omega = TAU * 50.0;
    let mut a = State::rest(0.0);
    let mut b = State::rest(0.0);
    let alpha = 1e-300;
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        exact.step(&mut a, 1e-3, omega, 0.0).unwrap();
        quad.step(&mut b, 1e-3, omega, alpha).unwrap();
        let acc_a = exact.outputs(&a, omega, 0.0).sensor_acc;
        let acc_b = quad.outputs(&b, omega, 0.0).sensor_acc;
        worst = worst.max((acc_a - acc_b).norm() / acc_a.norm().max(1.0));
    }
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn from_rest_with_damping_converges_to_the_steady_state() {
    let model = Compressor::new(&paper()).unwrap();
    let exact = steady_rms(&model).unwrap();
    let run = simulate(
        &model,
        SpeedProfile::Constant(50.0),
        StartMode::Rest,
        1e-3,
        40.0,
    )
    .unwrap();
    let error = |from: f64, to: f64| {
        let mut worst: f64 = 0.0;
        let window: Vec<_> = run
            .time
            .iter()
            .zip(&run.outputs)
            .filter(|(t, _)| **t > from && **t <= to + 1e-9)
            .map(|(_, o)| o.sensor_acc)
            .collect();
        for axis in 0..3 {
            let ms = window.iter().map(|a| a[axis] * a[axis]).sum::<f64>() / window.len() as f64;
            worst = worst.max(relative(ms.sqrt(), exact.sensor[axis]));
        }
        worst
    };
    let early = error(0.0, 1.0);
    let late = error(39.0, 40.0);
    assert!(late < early, "{late} !< {early}");
    assert!(late < 1e-4, "still {late:e} off after 39 s");
}

#[test]
fn sensor_acceleration_is_cg_acceleration_plus_alpha_cross_r() {
    let model = Compressor::new(&paper()).unwrap();
    let run = simulate(
        &model,
        SpeedProfile::run_up(50.0, 2.0),
        StartMode::Rest,
        1e-3,
        0.5,
    )
    .unwrap();
    let r = Vector3::new(0.03236, 0.03236, 0.100);
    for o in run.outputs.iter().skip(1) {
        let linear = Vector3::new(o.cg_acc[0], o.cg_acc[1], o.cg_acc[2]);
        let angular = Vector3::new(o.cg_acc[3], o.cg_acc[4], o.cg_acc[5]);
        let expected = linear + angular.cross(&r);
        assert!((o.sensor_acc - expected).norm() <= 1e-12 * expected.norm().max(1e-12));
    }
}

#[test]
fn paper_preset_reproduces_model_md_figures() {
    let model = Compressor::new(&paper()).unwrap();
    let found = modes(&model);
    let pair: Vec<f64> = found
        .iter()
        .filter(|m| m.label == "X" || m.label == "theta")
        .map(|m| m.frequency)
        .collect();
    // The first peak is Table 2's Simulink one (the CG height was fitted to
    // it); the second is this model's, not the paper's 10 Hz.
    assert_eq!(
        format!("{:.3}", pair[0]),
        format!("{:.3}", table2::SIMULINK[0])
    );
    assert_eq!(format!("{:.2}", pair[1]), "12.54");
    // Table 6's initial RMS to the printed digits (a calibration).
    let rms = steady_rms(&model).unwrap();
    let ours = [rms.sensor[0], rms.sensor[1], rms.sensor[2], rms.objective];
    for (ours, printed) in ours.iter().zip(table6::INITIAL) {
        assert_eq!(format!("{ours:.2}"), format!("{printed:.2}"));
    }
}

#[test]
fn transmitted_force_rms_matches_hand_estimate() {
    // Mass-controlled at 50 Hz: the shell feels the springs' force k' u, with
    // u close to the body's displacement F/(m w^2). Check the X force against
    // the exact harmonic computation of K_base q.
    let model = Compressor::new(&paper()).unwrap();
    let solution = PeriodicSolution::solve(&model, model.omega).unwrap();
    let rms = solution.rms(&model);
    let mut hand = 0.0;
    for h in &solution.harmonics {
        let q = h.displacement;
        let x_top = q.map(|c| c).fixed_rows::<6>(0).into_owned();
        // F_x on the shell = sum over mounts of k'(X - d theta) (+ damping).
        let k = model.spring.lateral_rate;
        let d = model.layout.d;
        let u = x_top[0] - x_top[4] * d;
        let c = model.params[Param::DampingBeta];
        let f = u * 4.0 * k * num_complex::Complex64::new(1.0, h.frequency * c);
        hand += f.norm_sqr() / 2.0;
    }
    assert!(relative(rms.base_force[0], hand.sqrt()) < 1e-12);
}

#[test]
fn run_up_from_standstill_passes_the_low_modes_and_settles() {
    let model = Compressor::new(&paper()).unwrap();
    let run = simulate(
        &model,
        SpeedProfile::run_up(50.0, 2.0),
        StartMode::Rest,
        1e-3,
        12.0,
    )
    .unwrap();
    let peak = run.peak_mount_excursion(&model);
    let steady = simulate(
        &model,
        SpeedProfile::Constant(50.0),
        StartMode::Periodic,
        1e-3,
        0.2,
    )
    .unwrap();
    let steady_peak = steady.peak_mount_excursion(&model);
    assert!(
        peak.is_finite() && peak > 3.0 * steady_peak,
        "{peak} vs {steady_peak}"
    );
    let rms = run.sensor_rms(11.0);
    let exact = steady_rms(&model).unwrap();
    // 9 s after the ramp the slowest transient (zeta w = beta w^2 / 2 =
    // 0.54 /s at 4.27 Hz) has decayed to e^-4.9 = 0.008 of its start.
    for (axis, (got, want)) in rms.iter().zip(exact.sensor).enumerate() {
        assert!(relative(*got, want) < 0.02, "axis {axis}: {got} vs {want}");
    }
}

#[test]
fn quadrature_test_spectrum_shows_the_first_mode_and_the_drive() {
    // The paper's Table 2 test: 20 N at 50 Hz in X and Y, pi/2 apart, from rest.
    let params = with(
        paper(),
        &[(Param::ExcitationType, ExcitationType::Quadrature.into())],
    );
    let model = Compressor::new(&params).unwrap();
    let run = simulate(
        &model,
        SpeedProfile::Constant(50.0),
        StartMode::Rest,
        1e-3,
        20.0,
    )
    .unwrap();
    // The transients from rest are weak next to the 50 Hz line (their
    // accelerations scale with (f_n / 50 Hz)^2 and decay), so look far down.
    let peaks_of = |dof: usize| {
        let x: Vec<f64> = run.outputs.iter().map(|o| o.cg_acc[dof]).collect();
        spectrum::power_spectrum(&x, 1e-3, spectrum::Window::Hann)
            .unwrap()
            .peaks(1e-14)
    };
    // The free transients ring at the damped frequencies f sqrt(1 - zeta^2),
    // zeta = beta w / 2 for mount dampers c = beta k.
    let beta = params[Param::DampingBeta];
    let damped = |f: f64| {
        let zeta = beta * TAU * f / 2.0;
        f * (1.0 - zeta * zeta).sqrt()
    };
    let near = |peaks: &[spectrum::Peak], f: f64, tol: f64| {
        peaks.iter().any(|p| (p.frequency - f).abs() < tol)
    };
    let (x, theta) = (peaks_of(0), peaks_of(4));
    assert!(
        near(&x, 50.0, 1e-6) && near(&theta, 50.0, 1e-6),
        "{x:?} {theta:?}"
    );
    let pair: Vec<f64> = modes(&model)
        .iter()
        .filter(|m| m.label == "X" || m.label == "theta")
        .map(|m| m.frequency)
        .collect();
    assert!(
        near(&x, damped(pair[0]), 1e-3) && near(&theta, damped(pair[0]), 1e-3),
        "{x:?} {theta:?}"
    );
    assert!(
        near(&x, damped(pair[1]), 1e-2) && near(&theta, damped(pair[1]), 1e-2),
        "{x:?} {theta:?}"
    );
}

#[test]
fn invalid_parameters_are_refused_with_their_names() {
    let mut p = paper();
    let err = p.set(Param::BodyMass, 0.0).unwrap_err().to_string();
    assert!(err.contains("body.mass"), "{err}");
    let design = with(
        presets::load("paper-design").unwrap(),
        &[
            (Param::SpringWireDiameter, 2e-3),
            (Param::SpringCoilDiameter, 8e-3),
        ],
    );
    assert!(Compressor::new(&design).is_ok());
    // d >= D cannot be reached within Table 4's ranges, so check the rule directly.
    let crank = with(
        paper(),
        &[(Param::CrankRadius, 0.05), (Param::CrankRodLength, 0.04)],
    );
    let err = Compressor::new(&crank).unwrap_err().to_string();
    assert!(
        err.contains("crank.rodLength") && err.contains("crank.radius"),
        "{err}"
    );
    let inertia = with(paper(), &[(Param::BodyIxy, 0.02)]);
    let err = Compressor::new(&inertia).unwrap_err().to_string();
    assert!(err.contains("positive definite"), "{err}");
    let unstable = with(
        paper(),
        &[
            (Param::MountGravityStiffness, 1.0),
            (Param::BodyCgHeight, 0.9),
        ],
    );
    assert!(Compressor::new(&unstable)
        .unwrap_err()
        .to_string()
        .contains("unstable"));
    let err = p.set_named("spring.dd", 1.0).unwrap_err().to_string();
    assert!(err.contains("did you mean 'spring.d'"), "{err}");
}

#[test]
fn presets_are_complete_and_paper_design_uses_the_wire() {
    let model = Compressor::new(&presets::load("paper-design").unwrap()).unwrap();
    let details = model.spring.design.unwrap();
    assert!((model.spring.axial_rate - 3853.0).abs() < 1.0);
    let initial = table5::INITIAL;
    assert!((details.index - initial.coil_diameter / initial.wire_diameter).abs() < 1e-12);
    // paper-design is the paper preset with Table 5's initial spring.
    assert_eq!(initial.apply(&paper()).unwrap(), model.params);
    // A written-out preset reads back to the same values.
    let text = presets::to_toml(&model.params, "round trip");
    let path = std::env::temp_dir().join(format!("preset-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let back = presets::load(path.to_str().unwrap()).unwrap();
    std::fs::remove_file(&path).ok();
    assert_eq!(back, model.params);
    let err = presets::load("no-such-preset").unwrap_err().to_string();
    assert!(err.contains("paper-design"), "{err}");
}

#[test]
fn far_above_resonance_the_sensor_follows_the_mass_line() {
    // At high speed the springs stop mattering: q'' -> M^-1 T_F^T F, so the
    // objective approaches the rigid free-body value within (f_n / f)^2.
    let model = Compressor::new(&paper()).unwrap();
    let f = 500.0;
    let fast = model.with_omega(TAU * f);
    let minv = model.mass.try_inverse().unwrap();
    let mut mean_square = 0.0;
    for h in fast.excitation.harmonics(fast.omega) {
        let load = model.force_map.map(num_complex::Complex64::from) * h.amplitude;
        let acc = model.sensor_map.map(num_complex::Complex64::from)
            * minv.map(num_complex::Complex64::from)
            * load;
        mean_square += acc.iter().map(|c| c.norm_sqr() / 2.0).sum::<f64>();
    }
    let highest = modes(&model).last().unwrap().frequency;
    let objective = steady_rms(&fast).unwrap().objective;
    let bound = 2.0 * (highest / f).powi(2);
    assert!(
        relative(objective, mean_square.sqrt()) < bound,
        "{objective} {} {bound}",
        mean_square.sqrt()
    );
    let _ = PI;
}
