//! The steady-state objective's fast path (`Compressor::new` and
//! `steady_rms`, as the GA evaluates every design) against a straightforward
//! reference kept here: the assembly by dense outer products of the point
//! maps and the harmonic balance by nalgebra's dense complex LU, as the
//! library computed both before they were made fast. Every matrix, every
//! harmonic amplitude and every RMS value must agree within 1e-13 relative
//! over the presets, variants that take each branch (damping models,
//! gravity stiffness, an asymmetric layout, products of inertia, both
//! excitations, every spring mode, several speeds) and 2000 random spring
//! designs within Table 4's bounds, every fifth on a layout without the x
//! symmetry (whose small load components, sums that nearly cancel, show
//! any change of the assembly's rounding: sums of coordinates taken before
//! the rates moved them by 1.3e-13). Beyond that tolerance they are the
//! reference's bit for bit (up to the sign of zeros), which a test holds too.
//!
//! And the quick conditioning test must never accept what the exact
//! eigenvalue checks refuse: random designs across the parameter ranges,
//! many of them refused, get the reference's verdict.

use compressor_physics::model::conditioning::{
    self, HIGHEST_FREQUENCY, LOWEST_FREQUENCY, MAX_DAMPING_RATE, MAX_FREQUENCY_RATIO,
    MAX_MASS_CONDITION,
};
use compressor_physics::model::excitation::Excitation;
use compressor_physics::model::geometry::{point_map, Layout};
use compressor_physics::model::mass::Body;
use compressor_physics::model::spring::{self, SpringDesign, SpringSummary};
use compressor_physics::model::steady::ResponseHarmonic;
use compressor_physics::model::{
    presets, steady_rms, Arrangement, Compressor, DampingModel as Damping,
    ExcitationType as Forcing, Param, Parameters, PeriodicSolution, SpringMode as Mode, SteadyRms,
};
use nalgebra::{Matrix6, SMatrix, SVector, Vector3, Vector6};
use num_complex::Complex64;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The allowed difference, relative.
const TOLERANCE: f64 = 1e-13;

/// What the reference computes of a parameter set.
struct Reference {
    mass: Matrix6<f64>,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    spring_stiffness: Matrix6<f64>,
    base_stiffness: Matrix6<f64>,
    base_damping: Matrix6<f64>,
    coupling_stiffness: Matrix6<f64>,
    coupling_damping: Matrix6<f64>,
    shell_stiffness: Matrix6<f64>,
    shell_damping: Matrix6<f64>,
    force_map: SMatrix<f64, 6, 2>,
    sensor_map: SMatrix<f64, 3, 6>,
    mount_maps: [SMatrix<f64, 3, 6>; 4],
    beta: f64,
    excitation: Excitation,
    omega: f64,
}

fn spring_summary(p: &Parameters) -> SpringSummary {
    use Param::*;
    let load = p[BodyMass] * p[Gravity];
    match p.spring_mode() {
        Mode::Design => SpringDesign {
            wire_diameter: p[SpringWireDiameter],
            coil_diameter: p[SpringCoilDiameter],
            active_coils: p[SpringActiveCoils],
            closing_index: p[SpringClosingIndex],
            material: p.material(),
            chart_coefficient: p[SpringChartCoefficient],
        }
        .summarize(load)
        .unwrap(),
        Mode::Rates => spring::rates_summary(p[SpringAxialRate], p[SpringLateralRate], None, load),
        Mode::RatesFromLength => {
            let lateral = spring::lateral_rate(
                p[SpringAxialRate],
                p[SpringLoadedLength],
                p[SpringCoilDiameter],
                p[SpringChartCoefficient],
            );
            spring::rates_summary(
                p[SpringAxialRate],
                lateral,
                Some(p[SpringLoadedLength]),
                load,
            )
        }
    }
}

/// The assembly as dense sums of outer products `T_i^T k_i T_i` (docs/model.md §5).
fn reference(p: &Parameters) -> Reference {
    use Param::*;
    let body = Body {
        mass: p[BodyMass],
        moments: [p[BodyIxx], p[BodyIyy], p[BodyIzz]],
        products: [p[BodyIxy], p[BodyIxz], p[BodyIyz]],
    };
    let mass = body.mass_matrix().unwrap();
    let layout = Layout::new(
        p.arrangement(),
        (p[MountA], p[MountB], p[MountL]),
        p[BodyCgHeight],
    );
    let spring = spring_summary(p);
    let rates = [spring.lateral_rate, spring.lateral_rate, spring.axial_rate];
    let base_centre = layout.base_centre();
    let mut spring_stiffness = Matrix6::zeros();
    let mut base_stiffness = Matrix6::zeros();
    let mut coupling_stiffness = Matrix6::zeros();
    let mut shell_stiffness = Matrix6::zeros();
    for r in layout.mount_points() {
        let t = point_map(&r);
        let arm = r - base_centre;
        let t_shell = point_map(&arm);
        for (axis, rate) in rates.iter().enumerate() {
            let row = t.row(axis).transpose();
            spring_stiffness += row * row.transpose() * *rate;
            let row_shell = t_shell.row(axis).transpose();
            coupling_stiffness += row * row_shell.transpose() * *rate;
            shell_stiffness += row_shell * row_shell.transpose() * *rate;
            let mut unit = Vector3::zeros();
            unit[axis] = *rate;
            let moment = arm.cross(&unit);
            let load = Vector6::new(unit.x, unit.y, unit.z, moment.x, moment.y, moment.z);
            base_stiffness += load * t.row(axis);
        }
    }
    let mut stiffness = spring_stiffness;
    if p.flag(MountGravityStiffness) {
        let geometric = p[BodyMass] * p[Gravity] * layout.d;
        stiffness[(3, 3)] -= geometric;
        stiffness[(4, 4)] -= geometric;
    }
    let (alpha, beta) = match p.damping_model() {
        Damping::Undamped => (0.0, 0.0),
        Damping::Mount => (0.0, p[DampingBeta]),
        Damping::Rayleigh => (p[DampingAlpha], p[DampingBeta]),
    };
    let excitation = match p.excitation_type() {
        Forcing::Crank => Excitation::Crank {
            piston_mass: p[PistonMass],
            radius: p[CrankRadius],
            lambda: p[CrankRadius] / p[CrankRodLength],
            unbalance: p[UnbalanceMoment],
        },
        Forcing::Quadrature => Excitation::Quadrature {
            amplitude: p[ExcitationAmplitude],
        },
    };
    Reference {
        mass,
        stiffness,
        damping: mass * alpha + spring_stiffness * beta,
        spring_stiffness,
        base_stiffness,
        base_damping: base_stiffness * beta,
        coupling_stiffness,
        coupling_damping: coupling_stiffness * beta,
        shell_stiffness,
        shell_damping: shell_stiffness * beta,
        force_map: point_map(&Vector3::new(0.0, 0.0, p[ForceHeight]))
            .transpose()
            .fixed_columns::<2>(0)
            .into_owned(),
        sensor_map: point_map(&Vector3::new(p[SensorX], p[SensorY], p[SensorZ])),
        mount_maps: layout.mount_points().map(|r| point_map(&r)),
        beta,
        excitation,
        omega: 2.0 * std::f64::consts::PI * p[CrankSpeed],
    }
}

/// The harmonic balance by dense LU, `Q_h = (K - (h w)^2 M + i h w C)^-1 F_map F_h`.
fn reference_harmonics(r: &Reference) -> Vec<(f64, SVector<Complex64, 6>)> {
    r.excitation
        .harmonics(r.omega)
        .into_iter()
        .map(|force| {
            let w = f64::from(force.order) * r.omega;
            let dynamic = SMatrix::<Complex64, 6, 6>::from_fn(|i, j| {
                Complex64::new(
                    r.stiffness[(i, j)] - w * w * r.mass[(i, j)],
                    w * r.damping[(i, j)],
                )
            });
            let load = SVector::<Complex64, 6>::from_fn(|i, _| {
                r.force_map[(i, 0)] * force.amplitude[0] + r.force_map[(i, 1)] * force.amplitude[1]
            });
            (w, dynamic.lu().solve(&load).unwrap())
        })
        .collect()
}

/// The RMS values of the harmonics, as sums of |amplitude|^2 / 2.
fn reference_rms(r: &Reference, harmonics: &[(f64, SVector<Complex64, 6>)]) -> SteadyRms {
    let mut sensor = [0.0; 3];
    let mut base = [0.0; 6];
    for (w, x) in harmonics {
        let w = *w;
        let acc = x.map(|c| c * (-w * w));
        let iw = Complex64::new(0.0, w);
        for (i, s) in sensor.iter_mut().enumerate() {
            let a: Complex64 = (0..6).map(|j| acc[j] * r.sensor_map[(i, j)]).sum();
            *s += a.norm_sqr() / 2.0;
        }
        for (i, b) in base.iter_mut().enumerate() {
            let f: Complex64 = (0..6)
                .map(|j| x[j] * r.base_stiffness[(i, j)] + x[j] * iw * r.base_damping[(i, j)])
                .sum();
            *b += f.norm_sqr() / 2.0;
        }
    }
    SteadyRms {
        sensor: sensor.map(f64::sqrt),
        objective: sensor.iter().sum::<f64>().sqrt(),
        base_force: [base[0].sqrt(), base[1].sqrt(), base[2].sqrt()],
        base_moment: [base[3].sqrt(), base[4].sqrt(), base[5].sqrt()],
    }
}

fn close(what: &str, got: f64, expected: f64, scale: f64) {
    assert!(
        (got - expected).abs() <= TOLERANCE * scale.max(expected.abs()),
        "{what}: {got:e} against the reference's {expected:e} (difference {:e} relative)",
        (got - expected).abs() / expected.abs()
    );
}

/// Entry (i, j) of a matrix between coordinates with the positive
/// semi-definite "diagonals" `rows` and `columns` is bounded by
/// `sqrt(rows_i columns_j)` (Cauchy-Schwarz); that is the scale its rounding
/// is measured against, so an entry that is zero by symmetry must be zero to
/// within rounding of its neighbours. Every other entry is relative to itself.
fn close_matrix<const R: usize, const C: usize>(
    what: &str,
    got: &SMatrix<f64, R, C>,
    expected: &SMatrix<f64, R, C>,
    scales: Option<(&[f64], &[f64])>,
) {
    for i in 0..R {
        for j in 0..C {
            let scale = scales.map_or(0.0, |(rows, columns)| (rows[i] * columns[j]).abs().sqrt());
            close(
                &format!("{what} ({i}, {j})"),
                got[(i, j)],
                expected[(i, j)],
                scale,
            );
        }
    }
}

fn diagonal(m: &Matrix6<f64>) -> [f64; 6] {
    std::array::from_fn(|i| m[(i, i)])
}

/// The fast path of `p` against the reference, everything compared.
fn compare(name: &str, p: &Parameters) {
    let model = Compressor::new(p).unwrap_or_else(|e| panic!("{name}: {e}"));
    let r = reference(p);
    let k = diagonal(&r.spring_stiffness);
    let kss = diagonal(&r.shell_stiffness);
    let c = diagonal(&r.damping);
    let m = diagonal(&r.mass);
    let stiffness = diagonal(&r.stiffness);
    let pairs = [
        ("mass", &model.mass, &r.mass, m, m),
        (
            "stiffness",
            &model.stiffness,
            &r.stiffness,
            stiffness,
            stiffness,
        ),
        ("damping", &model.damping, &r.damping, c, c),
        (
            "base_stiffness",
            &model.base_stiffness,
            &r.base_stiffness,
            kss,
            k,
        ),
        (
            "base_damping",
            &model.base_damping,
            &r.base_damping,
            kss.map(|x| x * r.beta),
            k.map(|x| x * r.beta),
        ),
        (
            "coupling_stiffness",
            &model.coupling_stiffness,
            &r.coupling_stiffness,
            k,
            kss,
        ),
        (
            "coupling_damping",
            &model.coupling_damping,
            &r.coupling_damping,
            k.map(|x| x * r.beta),
            kss.map(|x| x * r.beta),
        ),
        (
            "shell_stiffness",
            &model.shell_stiffness,
            &r.shell_stiffness,
            kss,
            kss,
        ),
        (
            "shell_damping",
            &model.shell_damping,
            &r.shell_damping,
            kss.map(|x| x * r.beta),
            kss.map(|x| x * r.beta),
        ),
    ];
    for (what, got, expected, rows, columns) in &pairs {
        close_matrix(
            &format!("{name}: {what}"),
            *got,
            *expected,
            Some((rows, columns)),
        );
    }
    close_matrix(
        &format!("{name}: force_map"),
        &model.force_map,
        &r.force_map,
        None,
    );
    close_matrix(
        &format!("{name}: sensor_map"),
        &model.sensor_map,
        &r.sensor_map,
        None,
    );
    for (got, expected) in model.mount_maps.iter().zip(&r.mount_maps) {
        close_matrix(&format!("{name}: mount map"), got, expected, None);
    }
    assert_eq!(model.excitation, r.excitation, "{name}");
    close(&format!("{name}: omega"), model.omega, r.omega, 0.0);

    let harmonics = reference_harmonics(&r);
    let solution = PeriodicSolution::solve(&model, model.omega).unwrap();
    assert_eq!(solution.harmonics.len(), harmonics.len(), "{name}");
    for (h, (w, x)) in solution.harmonics.iter().zip(&harmonics) {
        close(&format!("{name}: frequency"), h.frequency, *w, 0.0);
        // Each amplitude relative to the largest of its harmonic.
        let largest = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
        for (j, (got, expected)) in h.displacement.iter().zip(x.iter()).enumerate() {
            let what = format!("{name}: harmonic {} coordinate {j}", h.order);
            close(&format!("{what} (re)"), got.re, expected.re, largest);
            close(&format!("{what} (im)"), got.im, expected.im, largest);
        }
    }

    let rms = steady_rms(&model).unwrap();
    let expected = reference_rms(&r, &harmonics);
    // The RMS values are sums of squares: relative to themselves, an exact zero (a
    // component that symmetry cancels) to within rounding of its group's largest.
    let group = |values: &[f64]| values.iter().copied().fold(0.0, f64::max);
    close(
        &format!("{name}: objective"),
        rms.objective,
        expected.objective,
        0.0,
    );
    for (label, got, expected) in [
        ("sensor", &rms.sensor, &expected.sensor),
        ("base force", &rms.base_force, &expected.base_force),
        ("base moment", &rms.base_moment, &expected.base_moment),
    ] {
        for axis in 0..3 {
            close(
                &format!("{name}: {label} RMS {axis}"),
                got[axis],
                expected[axis],
                1e-3 * group(expected),
            );
        }
    }
    assert_eq!(
        rms,
        solution.rms(&model),
        "{name}: steady_rms and the solution's rms"
    );
}

fn preset(name: &str) -> Parameters {
    presets::load(name).unwrap()
}

fn with(mut p: Parameters, changes: &[(&str, &str)]) -> Parameters {
    for (name, value) in changes {
        p.set_text(name.parse().unwrap(), value).unwrap();
    }
    p
}

/// The presets and variants that take each branch.
fn variants() -> Vec<(&'static str, Parameters)> {
    vec![
        ("paper", preset("paper")),
        ("paper-design", preset("paper-design")),
        (
            "rayleigh",
            with(
                preset("paper-design"),
                &[
                    ("damping.model", "rayleigh"),
                    ("damping.alpha", "3.5"),
                    ("damping.beta", "0.002"),
                ],
            ),
        ),
        (
            "undamped",
            with(preset("paper"), &[("damping.model", "none")]),
        ),
        (
            "gravity stiffness",
            with(preset("paper"), &[("mount.gravityStiffness", "true")]),
        ),
        (
            "asymmetric layout",
            with(
                preset("paper"),
                &[
                    ("mount.arrangement", "explicit"),
                    ("mount.a", "0.031"),
                    ("mount.b", "0.047"),
                    ("mount.L", "0.036"),
                    ("body.cgHeight", "0.043"),
                ],
            ),
        ),
        (
            "narrowY",
            with(preset("paper-design"), &[("mount.arrangement", "narrowY")]),
        ),
        (
            "products of inertia",
            with(
                preset("paper"),
                &[
                    ("body.Ixy", "0.0011"),
                    ("body.Ixz", "-0.0007"),
                    ("body.Iyz", "0.0009"),
                ],
            ),
        ),
        ("Ixz only", with(preset("paper"), &[("body.Ixz", "0.0013")])),
        (
            "quadrature",
            with(preset("paper"), &[("excitation.type", "quadrature")]),
        ),
        (
            "rates",
            with(
                preset("paper"),
                &[
                    ("spring.mode", "rates"),
                    ("spring.K", "6100"),
                    ("spring.kLateral", "1900"),
                ],
            ),
        ),
        ("slow", with(preset("paper"), &[("crank.speed", "4.1")])),
        (
            "fast",
            with(preset("paper-design"), &[("crank.speed", "173")]),
        ),
        (
            "sensor elsewhere",
            with(
                preset("paper"),
                &[
                    ("sensor.x", "-0.021"),
                    ("sensor.y", "0.0"),
                    ("sensor.z", "-0.04"),
                    ("force.height", "-0.02"),
                ],
            ),
        ),
    ]
}

#[test]
fn fast_objective_path_equals_the_reference_over_presets_and_variants() {
    for (name, p) in &variants() {
        compare(name, p);
    }
}

/// `count` random spring designs within Table 4's bounds, every fifth on a
/// layout without the x symmetry.
fn random_designs(count: usize) -> Vec<Parameters> {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let materials = ["musicWire", "hardDrawn", "chromeVanadium", "chromeSilicon"];
    let arrangements = ["narrow", "narrowY", "narrowX", "initial"];
    let mut designs = Vec::new();
    for n in 0..count {
        let d = rng.random_range(0.8e-3..2.0e-3);
        let coil = rng.random_range(8e-3..20e-3);
        let na = rng.random_range(3..=15).to_string();
        let xi = rng.random_range(0.15..20.0);
        let mut p = with(
            preset("paper-design"),
            &[
                ("spring.d", &d.to_string()),
                ("spring.D", &coil.to_string()),
                ("spring.Na", &na),
                ("spring.xi", &xi.to_string()),
                ("spring.material", materials[n % 4]),
                ("mount.arrangement", arrangements[(n / 4) % 4]),
            ],
        );
        if n % 5 == 0 {
            // Also layouts without the x symmetry, and other CG heights.
            p.set_arrangement(Arrangement::Explicit);
            for param in [Param::MountA, Param::MountB, Param::MountL] {
                p.set(param, rng.random_range(0.02..0.07)).unwrap();
            }
            p.set(Param::BodyCgHeight, rng.random_range(0.0..0.1))
                .unwrap();
        }
        designs.push(p);
    }
    designs
}

#[test]
fn fast_objective_path_equals_the_reference_over_random_spring_designs() {
    for (n, p) in random_designs(2000).iter().enumerate() {
        compare(&format!("design {n}"), p);
        // The GA's designs take the quick conditioning test.
        let model = Compressor::new(p).unwrap();
        assert!(
            conditioning::passes_quickly(&model.mass, &model.stiffness, &model.damping),
            "design {n}"
        );
    }
}

/// Beyond the tolerance: the matrices are the outer products' and the
/// harmonic amplitudes the dense LU's bit for bit (up to the sign of zeros),
/// so the RMS values are today's formula's of them, bit for bit too.
#[test]
fn fast_objective_path_is_the_reference_bit_for_bit() {
    let designs = random_designs(300);
    let named = variants()
        .into_iter()
        .chain(designs.into_iter().map(|p| ("random design", p)));
    for (name, p) in named {
        let model = Compressor::new(&p).unwrap();
        let r = reference(&p);
        let same = |got: &[f64], expected: &[f64]| got.iter().zip(expected).all(|(a, b)| a == b);
        for (what, got, expected) in [
            ("mass", &model.mass, &r.mass),
            ("stiffness", &model.stiffness, &r.stiffness),
            ("damping", &model.damping, &r.damping),
            ("base_stiffness", &model.base_stiffness, &r.base_stiffness),
            ("base_damping", &model.base_damping, &r.base_damping),
            (
                "coupling_stiffness",
                &model.coupling_stiffness,
                &r.coupling_stiffness,
            ),
            (
                "coupling_damping",
                &model.coupling_damping,
                &r.coupling_damping,
            ),
            (
                "shell_stiffness",
                &model.shell_stiffness,
                &r.shell_stiffness,
            ),
            ("shell_damping", &model.shell_damping, &r.shell_damping),
        ] {
            assert!(same(got.as_slice(), expected.as_slice()), "{name}: {what}");
        }
        let harmonics = reference_harmonics(&r);
        let solution = PeriodicSolution {
            omega: r.omega,
            harmonics: r
                .excitation
                .harmonics(r.omega)
                .iter()
                .zip(&harmonics)
                .map(|(force, (w, x))| ResponseHarmonic {
                    order: force.order,
                    frequency: *w,
                    displacement: *x,
                })
                .collect(),
        };
        let fast = PeriodicSolution::solve(&model, model.omega).unwrap();
        for (got, expected) in fast.harmonics.iter().zip(&solution.harmonics) {
            assert!(
                got.displacement
                    .iter()
                    .zip(expected.displacement.iter())
                    .all(|(a, b)| a.re == b.re && a.im == b.im),
                "{name}: harmonic {}",
                got.order
            );
        }
        assert_eq!(steady_rms(&model).unwrap(), solution.rms(&model), "{name}");
    }
}

/// The exact verdict of the whole-model checks (docs/model.md §8), by
/// eigenvalues: `None` when it passes, else what fails; `margin` leaves out
/// designs within that relative distance of a limit (rounding decides them).
fn exact_verdict(
    mass: &Matrix6<f64>,
    stiffness: &Matrix6<f64>,
    damping: &Matrix6<f64>,
) -> Result<Option<&'static str>, ()> {
    let margin = 1e-6;
    let near = |value: f64, limit: f64| ((value - limit) / limit).abs() < margin;
    let masses = mass.symmetric_eigenvalues();
    let (lightest, heaviest) = (masses.min(), masses.max());
    if lightest <= 0.0 {
        return Ok(Some("mass"));
    }
    let l_inv = mass.cholesky().unwrap().l().try_inverse().unwrap();
    let reduced = |x: &Matrix6<f64>| {
        let r = l_inv * x * l_inv.transpose();
        ((r + r.transpose()) * 0.5).symmetric_eigenvalues()
    };
    let w2 = reduced(stiffness);
    // The stability check comes first (a Cholesky factor of K).
    if w2.min().abs() < 1e-9 * w2.max().abs() {
        return Err(());
    }
    if w2.min() <= 0.0 {
        return Ok(Some("unstable"));
    }
    if near(heaviest / lightest, MAX_MASS_CONDITION) {
        return Err(());
    }
    if heaviest / lightest > MAX_MASS_CONDITION {
        return Ok(Some("condition number"));
    }
    let to_hz = |w2: f64| w2.max(0.0).sqrt() / std::f64::consts::TAU;
    let (lowest, highest) = (to_hz(w2.min()), to_hz(w2.max()));
    let rate = reduced(damping).max();
    if near(lowest, LOWEST_FREQUENCY)
        || near(highest, HIGHEST_FREQUENCY)
        || near(highest / lowest, MAX_FREQUENCY_RATIO)
        || near(rate, MAX_DAMPING_RATE)
    {
        return Err(());
    }
    Ok(if lowest < LOWEST_FREQUENCY {
        Some("lowest natural frequency")
    } else if highest > HIGHEST_FREQUENCY {
        Some("highest natural frequency")
    } else if highest / lowest > MAX_FREQUENCY_RATIO {
        Some("natural frequencies span")
    } else if rate > MAX_DAMPING_RATE {
        Some("damping rate")
    } else {
        None
    })
}

#[test]
fn quick_conditioning_test_accepts_only_what_the_exact_checks_accept() {
    let mut rng = ChaCha8Rng::seed_from_u64(29);
    let log_uniform =
        |rng: &mut ChaCha8Rng, lo: f64, hi: f64| (rng.random_range(lo.ln()..hi.ln())).exp();
    let (mut accepted, mut refused, mut quick) = (0, 0, 0);
    for n in 0..4000 {
        let mut p = with(
            preset("paper"),
            &[("spring.mode", "rates"), ("mount.arrangement", "explicit")],
        );
        let mut set = |param: Param, value: f64| p.set(param, value).unwrap();
        set(Param::BodyMass, log_uniform(&mut rng, 1e-3, 1000.0));
        let moments = [Param::BodyIxx, Param::BodyIyy, Param::BodyIzz];
        let inertia: Vec<f64> = moments
            .iter()
            .map(|_| log_uniform(&mut rng, 1e-9, 100.0))
            .collect();
        for (param, value) in moments.iter().zip(&inertia) {
            set(*param, *value);
        }
        if n % 3 == 0 {
            // Products up to the smaller moments: some tensors are nearly singular.
            let products = [Param::BodyIxy, Param::BodyIxz, Param::BodyIyz];
            let smallest = inertia.iter().copied().fold(f64::INFINITY, f64::min);
            for param in products {
                set(param, rng.random_range(-0.6..0.6) * smallest);
            }
        }
        set(Param::SpringAxialRate, log_uniform(&mut rng, 1.0, 1e7));
        set(Param::SpringLateralRate, log_uniform(&mut rng, 1.0, 1e7));
        set(Param::MountA, log_uniform(&mut rng, 1e-3, 1.0));
        set(Param::MountB, log_uniform(&mut rng, 1e-3, 1.0));
        set(Param::MountL, log_uniform(&mut rng, 1e-3, 1.0));
        set(Param::BodyCgHeight, rng.random_range(0.0..0.3));
        set(Param::MountGravityStiffness, f64::from(n % 5 == 0));
        p.set_text(Param::DampingModel, ["none", "mount", "rayleigh"][n % 3])
            .unwrap();
        let mut set = |param: Param, value: f64| p.set(param, value).unwrap();
        set(Param::DampingBeta, log_uniform(&mut rng, 1e-6, 1.0));
        set(Param::DampingAlpha, log_uniform(&mut rng, 1e-3, 1000.0));

        let built = Compressor::new(&p);
        let body = Body {
            mass: p[Param::BodyMass],
            moments: [p[Param::BodyIxx], p[Param::BodyIyy], p[Param::BodyIzz]],
            products: [p[Param::BodyIxy], p[Param::BodyIxz], p[Param::BodyIyz]],
        };
        if let Err(e) = body.mass_matrix() {
            assert_eq!(built.unwrap_err().to_string(), e.to_string(), "design {n}");
            continue;
        }
        let r = reference(&p);
        let Ok(verdict) = exact_verdict(&r.mass, &r.stiffness, &r.damping) else {
            continue;
        };
        if conditioning::passes_quickly(&r.mass, &r.stiffness, &r.damping) {
            quick += 1;
            assert_eq!(
                verdict, None,
                "design {n}: the quick test accepts what fails"
            );
        }
        match (verdict, built) {
            (None, Ok(_)) => accepted += 1,
            (Some(what), Err(e)) => {
                refused += 1;
                let message = e.to_string();
                let named = if what == "unstable" {
                    message.contains("unstable") && message.contains("body.cgHeight = ")
                } else {
                    message.contains("body.mass = ") && message.contains("spring rates K = ")
                };
                let limit = match what {
                    "mass" | "unstable" => true,
                    "condition number" => message.contains("the limit is 1e12"),
                    "lowest natural frequency" => message.contains("below 1e-3 Hz"),
                    "highest natural frequency" => message.contains("above 1e4 Hz"),
                    "natural frequencies span" => message.contains("above 1e5"),
                    _ => message.contains("above 1e6 1/s") && message.contains("damping.beta = "),
                };
                assert!(
                    message.contains(what) && named && limit,
                    "design {n}: refused for {what:?} with {message}"
                );
            }
            (verdict, built) => panic!("design {n}: exact verdict {verdict:?}, built {built:?}"),
        }
    }
    // The sample reaches both sides; nearly every design it accepts takes the
    // quick way (the others are near a limit).
    println!("{accepted} accepted ({quick} quickly), {refused} refused");
    assert!(
        accepted > 500 && refused > 500,
        "{accepted} accepted, {refused} refused"
    );
    assert!(
        quick * 100 > accepted * 95,
        "{quick} quick of {accepted} accepted"
    );
}
