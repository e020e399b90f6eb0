//! The shell on grommets and the coupled compressor-in-shell system
//! (docs/model.md §11) against closed forms, limits and its own equations.

use std::f64::consts::TAU;

use compressor_physics::model::coupled::{Matrix12, COUPLED_DOF_NAMES};
use compressor_physics::model::modes::modes_of;
use compressor_physics::model::{
    modes, presets, steady_rms, Compressor, Coupled, CoupledSteady, DampingModel, Param,
    Parameters, Shell, SpringMode,
};
use nalgebra::{Matrix6, Vector3};
use num_complex::Complex64;

fn with(changes: &[(Param, f64)]) -> Parameters {
    let mut p = presets::paper();
    for (param, value) in changes {
        p.set(*param, *value).unwrap();
    }
    p
}

/// Roots `f1 <= f2` [Hz] of the 2x2 problem `a l^2 - b l + c = 0`, `l = w^2`.
fn pair(a: f64, b: f64, c: f64) -> [f64; 2] {
    let root = (b * b - 4.0 * a * c).sqrt();
    [(b - root) / (2.0 * a), (b + root) / (2.0 * a)].map(|l| l.sqrt() / TAU)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The §11.3 closed forms of the shell alone on grommets at (+-x, +-y, z)
/// with its CG on the Z axis at height c (docs/model.md §11.6).
fn shell_closed_forms(p: &Parameters) -> Vec<f64> {
    use Param::*;
    let (m, c) = (p[ShellMass], p[ShellCgZ]);
    let (x, y, z) = (p[GrommetX], p[GrommetY], p[GrommetZ]);
    let (kx, ky, kz) = (p[GrommetKx], p[GrommetKy], p[GrommetKz]);
    let (jxx, jyy, jzz) = (p[ShellIxx], p[ShellIyy], p[ShellIzz]);
    let h2 = (c - z) * (c - z);
    let x_theta = pair(
        m * jyy,
        4.0 * (kx * jyy + m * kx * h2 + m * kz * x * x),
        16.0 * kx * kz * x * x,
    );
    let y_phi = pair(
        m * jxx,
        4.0 * (ky * jxx + m * ky * h2 + m * kz * y * y),
        16.0 * ky * kz * y * y,
    );
    let mut f = vec![
        (4.0 * kz / m).sqrt() / TAU,
        (4.0 * (kx * y * y + ky * x * x) / jzz).sqrt() / TAU,
        x_theta[0],
        x_theta[1],
        y_phi[0],
        y_phi[1],
    ];
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn shell_alone_matches_the_block_closed_forms() {
    use Param::*;
    let other = [
        (ShellMass, 4.0),
        (ShellCgZ, -0.01),
        (ShellIxx, 0.02),
        (ShellIyy, 0.03),
        (ShellIzz, 0.04),
        (GrommetX, 0.08),
        (GrommetY, 0.05),
        (GrommetZ, 0.02),
        (GrommetKx, 0.5e5),
        (GrommetKy, 1.1e5),
        (GrommetKz, 2.0e5),
    ];
    for p in [presets::paper(), with(&other)] {
        let shell = Shell::new(&p).unwrap();
        let found: Vec<f64> = shell.modes().iter().map(|m| m.frequency).collect();
        let expected = shell_closed_forms(&p);
        for (f, e) in found.iter().zip(&expected) {
            // A 6x6 symmetric eigenproblem with eigenvalues within a factor
            // 100: rounding leaves ~1e-13 relative; 1e-10 is far above it.
            assert!(relative(*f, *e) < 1e-10, "{found:?} vs {expected:?}");
        }
        let vertical = shell
            .modes()
            .into_iter()
            .find(|m| m.label == "shell Z")
            .unwrap();
        let fz = (4.0 * p[GrommetKz] / p[ShellMass]).sqrt() / TAU;
        assert!(relative(vertical.frequency, fz) < 1e-10);
    }
}

/// `||L^-1 E L^-T||_2` with `M = L L^T`: by Weyl's theorem no sorted
/// eigenvalue w^2 of `(K + E, M)` is further than this from that of `(K, M)`.
fn weyl_bound(mass: &Matrix12, perturbation: &Matrix12) -> f64 {
    let l_inv = mass.cholesky().unwrap().l().try_inverse().unwrap();
    let e = l_inv * perturbation * l_inv.transpose();
    let e = (e + e.transpose()) * 0.5;
    e.symmetric_eigenvalues().abs().max()
}

fn coupled_frequencies(c: &Coupled) -> Vec<f64> {
    modes(c).iter().map(|m| m.frequency).collect()
}

#[test]
fn with_the_springs_removed_the_shell_modes_are_the_shell_alone() {
    // Springs of 1 N/m: the compressor floats at 0.1-0.2 Hz, the shell sees
    // almost nothing of it.
    let p = with(&[
        (Param::SpringAxialRate, 1.0),
        (Param::SpringLateralRate, 1.0),
    ]);
    let mut p = p;
    p.set_spring_mode(SpringMode::Rates);
    let coupled = Coupled::new(&p).unwrap();
    let compressor = modes(&coupled.compressor);
    let shell = coupled.shell.modes();
    assert!(compressor[5].frequency < shell[0].frequency);
    // The uncoupled reference blockdiag(K, K_g) differs from the coupled
    // stiffness by E = [0, -K_cs; -K_cs^T, K_ss].
    let mut e = Matrix12::zeros();
    e.fixed_view_mut::<6, 6>(0, 6)
        .copy_from(&-coupled.coupling_stiffness);
    e.fixed_view_mut::<6, 6>(6, 0)
        .copy_from(&-coupled.coupling_stiffness.transpose());
    e.fixed_view_mut::<6, 6>(6, 6)
        .copy_from(&coupled.shell_stiffness);
    let bound = weyl_bound(&coupled.mass, &e);
    let found = modes(&coupled);
    let reference: Vec<f64> = compressor
        .iter()
        .chain(&shell)
        .map(|m| m.frequency)
        .collect();
    for (mode, r) in found.iter().zip(&reference) {
        let (w2, r2) = ((mode.frequency * TAU).powi(2), (r * TAU).powi(2));
        assert!(
            (w2 - r2).abs() <= bound * (1.0 + 1e-9) + 1e-9 * r2,
            "{w2} vs {r2}, bound {bound}"
        );
    }
    // The bound is tight enough to say something: below 1e-4 of the lowest shell w^2.
    assert!(bound < 1e-4 * (shell[0].frequency * TAU).powi(2), "{bound}");
    for mode in &found[6..] {
        assert!(mode.label.starts_with("shell"), "{}", mode.label);
        assert!(mode.share_of(6..12) > 0.999);
    }
}

#[test]
fn the_vertical_chain_is_exact_at_the_paper_values() {
    // With a = b, both CGs on the Z axis and the grommets symmetric about it,
    // Z of the compressor and Z of the shell form a two-mass chain alone:
    // m on 4K over m_s on 4 k_gz, m m_s l^2 - (4K (m + m_s) + 4 k_gz m) l + 16 K k_gz = 0.
    let p = presets::paper();
    let coupled = Coupled::new(&p).unwrap();
    let (m, ms) = (p[Param::BodyMass], p[Param::ShellMass]);
    let (k, kg) = (coupled.compressor.spring.axial_rate, p[Param::GrommetKz]);
    let expected = pair(m * ms, 4.0 * k * (m + ms) + 4.0 * kg * m, 16.0 * k * kg);
    let found = modes(&coupled);
    for (label, e) in [("compressor Z", expected[0]), ("shell Z", expected[1])] {
        let mode = found.iter().find(|f| f.label == label).unwrap();
        // 12x12 eigenproblem, eigenvalues spanning a factor ~1e3: 1e-9 relative.
        assert!(
            relative(mode.frequency, e) < 1e-9,
            "{label}: {} vs {e}",
            mode.frequency
        );
        assert!(mode.share_of(2..3) + mode.share_of(8..9) > 1.0 - 1e-12);
    }
}

/// Largest relative difference of the six lowest coupled frequencies from `reference`.
fn low_error(coupled: &Coupled, reference: &[f64]) -> f64 {
    coupled_frequencies(coupled)
        .iter()
        .zip(reference)
        .map(|(f, r)| relative(*f, *r))
        .fold(0.0, f64::max)
}

fn scaled_grommets(scale: f64) -> Parameters {
    scaled_grommets_at(scale, presets::paper()[Param::CrankSpeed])
}

fn scaled_grommets_at(scale: f64, speed: f64) -> Parameters {
    let p = presets::paper();
    with(&[
        (Param::CrankSpeed, speed),
        (Param::GrommetKx, p[Param::GrommetKx] * scale),
        (Param::GrommetKy, p[Param::GrommetKy] * scale),
        (Param::GrommetKz, p[Param::GrommetKz] * scale),
    ])
}

#[test]
fn stiff_grommets_give_back_the_rigid_shell_compressor() {
    // At 20 Hz the force harmonics (20, 40 Hz) stay well below the shell
    // modes (~100 Hz already at ten times the default grommet rates), so the
    // forced response is in its asymptotic range from the first scale on.
    let speed = 20.0;
    let rigid = Compressor::new(&with(&[(Param::CrankSpeed, speed)])).unwrap();
    let reference: Vec<f64> = modes(&rigid).iter().map(|m| m.frequency).collect();
    let rigid_base = steady_rms(&rigid).unwrap().base_force;
    let mut errors = Vec::new();
    let mut force_errors = Vec::new();
    for scale in [10.0, 100.0, 1000.0] {
        let coupled = Coupled::new(&scaled_grommets_at(scale, speed)).unwrap();
        errors.push(low_error(&coupled, &reference));
        let found = modes(&coupled);
        // Six high shell modes above the compressor's, rising as sqrt(k_g).
        for mode in &found[6..] {
            assert!(mode.label.starts_with("shell"), "{}", mode.label);
            assert!(mode.frequency > 2.0 * scale.sqrt() * reference[5]);
        }
        for mode in &found[..6] {
            assert!(mode.label.starts_with("compressor"), "{}", mode.label);
        }
        // The cabinet then carries what the springs put on a rigid shell.
        let steady = CoupledSteady::solve(&coupled, coupled.omega()).unwrap();
        let error = (0..3)
            .map(|j| relative(steady.rms.cabinet_force[j], rigid_base[j]))
            .fold(0.0, f64::max);
        force_errors.push(error);
    }
    // The shell's compliance perturbs the compressor's w^2 to first order in
    // 1/k_g (static condensation K - K_cs (K_ss + K_g)^-1 K_cs^T plus the
    // shell's inertia at w^2 / w_shell^2, both ~ 1/scale): ten times stiffer,
    // ten times closer, up to the O(1/scale^2) remainder (a few per cent here).
    for errs in [&errors, &force_errors] {
        for w in errs.windows(2) {
            let rate = w[1] / w[0];
            assert!((0.08..0.12).contains(&rate), "{errors:?} {force_errors:?}");
        }
    }
    assert!(errors[2] < 1e-3, "{errors:?}");
}

/// The compressor's mass matrix about B: `q = S q_B` with
/// `S = [I, -[r_c]x; 0, I]`, `r_c = (0, 0, d)` the compressor CG above B.
fn compressor_mass_about_base(model: &Compressor) -> Matrix6<f64> {
    let r = Vector3::new(0.0, 0.0, model.layout.d);
    let mut s = Matrix6::identity();
    s.fixed_view_mut::<3, 3>(0, 3).copy_from(&-r.cross_matrix());
    s.transpose() * model.mass * s
}

#[test]
fn soft_grommets_move_the_assembly_as_one_body_on_them() {
    const NAMES: [&str; 6] = ["X", "Y", "Z", "phi", "theta", "psi"];
    let mut errors = Vec::new();
    for scale in [1e-2, 1e-3, 1e-4] {
        let p = scaled_grommets(scale);
        let coupled = Coupled::new(&p).unwrap();
        let combined = coupled.shell.mass + compressor_mass_about_base(&coupled.compressor);
        let rigid: Vec<f64> = modes_of(&combined, &coupled.shell.stiffness, &NAMES)
            .iter()
            .map(|m| m.frequency)
            .collect();
        errors.push(low_error(&coupled, &rigid));
        // Combined CG over the grommet centre: vertical sqrt(4 k_gz / (m + m_s)).
        let total = p[Param::BodyMass] + p[Param::ShellMass];
        let fz = (4.0 * p[Param::GrommetKz] / total).sqrt() / TAU;
        let z = rigid
            .iter()
            .map(|f| relative(*f, fz))
            .fold(f64::INFINITY, f64::min);
        assert!(z < 1e-12, "{rigid:?} vs {fz}");
    }
    // The springs' compliance enters at first order in k_g / k_spring.
    for w in errors.windows(2) {
        let rate = w[1] / w[0];
        assert!((0.08..0.12).contains(&rate), "{errors:?}");
    }
    assert!(errors[2] < 1e-3, "{errors:?}");
}

#[test]
fn steady_state_satisfies_both_bodies_equations() {
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let steady = CoupledSteady::solve(&coupled, coupled.omega()).unwrap();
    let m = &coupled.compressor;
    let s = &coupled.shell;
    let i = Complex64::new(0.0, 1.0);
    let forces = m.excitation.harmonics(coupled.omega());
    for (k, h) in steady.solution.harmonics.iter().enumerate() {
        let w = h.frequency;
        let q = h.displacement.fixed_rows::<6>(0).into_owned();
        let qs = steady.shell_motion[k];
        let c = |x: &Matrix6<f64>| x.map(|v| Complex64::new(v, 0.0));
        // Shell: -w^2 M_s Q_s + i w C_g Q_s + K_g Q_s = f_B, and f_cab = K_g Q_s + i w C_g Q_s.
        let cabinet = steady.cabinet[k];
        let balance = steady.base[k] + c(&s.mass) * qs * Complex64::from(w * w);
        let scale = cabinet.norm();
        // Sums of products of ~1e2 entries: a few ulps of the largest term.
        assert!(
            (cabinet - balance).norm() < 1e-9 * scale,
            "harmonic {}",
            h.order
        );
        let direct = (c(&s.stiffness) + c(&s.damping) * (i * w)) * qs;
        assert!((cabinet - direct).norm() < 1e-12 * scale);
        // Compressor with the shell moving: (K - w^2 M + i w C) Q = T_F^T F + (K_cs + i w C_cs) Q_s.
        let dynamic =
            c(&m.stiffness) - c(&m.mass) * Complex64::from(w * w) + c(&m.damping) * (i * w);
        let coupling = c(&m.coupling_stiffness) + c(&m.coupling_damping) * (i * w);
        let load = m.force_map.map(|v| Complex64::new(v, 0.0)) * forces[k].amplitude;
        let residual = dynamic * q - coupling * qs - load;
        assert!(residual.norm() < 1e-9 * load.norm(), "harmonic {}", h.order);
    }
    // rms.cabinet.F is the root of the summed squares of the three axes.
    let f = steady.rms.cabinet_force;
    assert!(
        relative(
            steady.rms.cabinet_force_total,
            (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt()
        ) < 1e-15
    );
}

#[test]
fn shell_motion_feeds_through_the_compressor_base_load() {
    // f_B = base_stiffness q + base_damping q' - K_ss q_s - C_ss q_s' with
    // K_cs = base_stiffness^T (the springs act equally on both ends).
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let m = &coupled.compressor;
    let asym = (m.coupling_stiffness - m.base_stiffness.transpose())
        .abs()
        .max();
    assert!(asym < 1e-12 * m.base_stiffness.abs().max());
    // A pure shell translation with the compressor moving alike deflects no spring.
    let q = nalgebra::Vector6::new(1e-3, -2e-3, 3e-3, 0.0, 0.0, 0.0);
    let zero = nalgebra::Vector6::zeros();
    let load = m.shell_load(&q, &zero, &q, &zero);
    assert!(load.abs().max() < 1e-12 * (m.base_stiffness * q).abs().max());
    // With q_s = 0 it is today's base load.
    assert_eq!(
        m.shell_load(&q, &q, &zero, &zero),
        m.base_stiffness * q + m.base_damping * q
    );
}

#[test]
fn undamped_coupled_steady_state_solves_the_real_equations() {
    let mut p = with(&[(Param::GrommetBeta, 0.0)]);
    p.set_damping_model(DampingModel::Undamped);
    let coupled = Coupled::new(&p).unwrap();
    assert_eq!(coupled.damping.abs().max(), 0.0);
    let steady = CoupledSteady::solve(&coupled, coupled.omega()).unwrap();
    let forces = coupled.compressor.excitation.harmonics(coupled.omega());
    for (h, force) in steady.solution.harmonics.iter().zip(&forces) {
        // Without damping (K_c - w^2 M_c) X = F_map F separates into real and
        // imaginary parts, each solved by a real LU here.
        let dynamic = coupled.stiffness - coupled.mass * (h.frequency * h.frequency);
        let lu = dynamic.lu();
        for (part, load) in [
            (h.displacement.map(|c| c.re), force.amplitude.map(|c| c.re)),
            (h.displacement.map(|c| c.im), force.amplitude.map(|c| c.im)),
        ] {
            let expected = lu.solve(&(coupled.force_map * load)).unwrap();
            // Both are LU solves of the same well-conditioned matrix (50 and
            // 100 Hz are clear of every mode): 1e-9 of the largest entry.
            assert!((part - expected).abs().max() <= 1e-9 * expected.abs().max() + 1e-300);
        }
    }
    assert!(steady.rms.cabinet_force_total > 0.0);
    assert_eq!(COUPLED_DOF_NAMES[8], "shell Z");
}

#[test]
fn bad_shells_are_refused_with_their_values() {
    let err = Shell::new(&with(&[(Param::ShellIxy, 1.0)]))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("shell.Ixy") && err.contains("positive definite"),
        "{err}"
    );
    // A 1 g shell on 1e9 N/m grommets rings at ~1e5 Hz: beyond the integrator's band.
    let stiff = with(&[
        (Param::ShellMass, 1e-3),
        (Param::GrommetKx, 1e9),
        (Param::GrommetKy, 1e9),
        (Param::GrommetKz, 1e9),
    ]);
    let err = Coupled::new(&stiff).unwrap_err().to_string();
    assert!(
        err.contains("grommets are too stiff") && err.contains("shell.mass = 0.001"),
        "{err}"
    );
}

#[test]
fn a_coupled_system_beyond_the_solvers_is_refused_though_each_body_passes() {
    use Param::{
        BodyMass, GrommetBeta, GrommetKx, GrommetKy, GrommetKz, SpringAxialRate, SpringLateralRate,
    };
    // A 1000 kg body on 1 N/m springs (0.01 Hz) in a shell on 1e9 N/m
    // grommets (kHz): each body alone spans a modest band, the assembly a
    // frequency ratio above 1e5. Undamped grommets: 0.5 ms on kHz modes
    // would already exceed the damping-rate limit for the shell alone.
    let mut p = with(&[
        (GrommetBeta, 0.0),
        (BodyMass, 1000.0),
        (SpringAxialRate, 1.0),
        (SpringLateralRate, 1.0),
        (GrommetKx, 1e9),
        (GrommetKy, 1e9),
        (GrommetKz, 1e9),
    ]);
    p.set_spring_mode(SpringMode::Rates);
    Compressor::new(&p).unwrap();
    Shell::new(&p).unwrap();
    let err = Coupled::new(&p).unwrap_err().to_string();
    assert!(
        err.contains("span") && err.contains("body.mass = 1000") && err.contains("grommet.kx"),
        "{err}"
    );
}
