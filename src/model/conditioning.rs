//! Whole-model checks after assembly (docs/model.md §8): values that are each
//! inside their ranges can still combine into a model the solvers cannot
//! handle. A model passes only when every derived value is finite, the mass
//! matrix is well conditioned, and the natural frequencies and damping rates
//! lie in the band the integrator steps with a bounded number of substeps.

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, DimDiff, DimSub, Matrix6, SMatrix, U1};

use crate::model::coupled::Coupled;
use crate::model::error::ModelError;
use crate::model::params::{Param, Parameters};
use crate::model::shell::Shell;
use crate::model::system::Model;

/// Lowest natural frequency a suspension may have [Hz]: a period of 1000 s.
pub const LOWEST_FREQUENCY: f64 = 1e-3;
/// Highest natural frequency [Hz]: with crank speeds up to 500 Hz a speed ramp
/// then needs at most 7e4 substeps per second of simulated time.
pub const HIGHEST_FREQUENCY: f64 = 1e4;
/// Largest ratio of the highest to the lowest natural frequency: the
/// stiffness condition number in the mass metric stays below 1e10, so the
/// lowest mode keeps six correct digits.
pub const MAX_FREQUENCY_RATIO: f64 = 1e5;
/// Largest condition number of the mass matrix in SI units (the body ranges
/// allow 1e12 for a diagonal tensor; a nearly singular tensor exceeds it).
pub const MAX_MASS_CONDITION: f64 = 1e12;
/// Fastest modal decay rate [1/s] (eigenvalues of `M^-1/2 C M^-1/2`).
pub const MAX_DAMPING_RATE: f64 = 1e6;

/// Checks `model` as a whole.
pub fn check(model: &Model) -> Result<(), ModelError> {
    check_finite(model)?;
    let wording = Wording {
        mounts: "springs",
        body: "body",
        assembly: "suspension",
        damping: format!(
            "damping.alpha = {}, damping.beta = {} s",
            model.params[Param::DampingAlpha],
            model.params[Param::DampingBeta]
        ),
    };
    check_matrices(
        &model.mass,
        &model.stiffness,
        &model.damping,
        &wording,
        |why| refusal(model, why),
    )
}

/// Checks the shell on its grommets alone (docs/model.md §11.3) like [`check`].
pub fn check_shell(shell: &Shell, params: &Parameters) -> Result<(), ModelError> {
    let matrices = [
        ("shell mass", &shell.mass),
        ("grommet stiffness", &shell.stiffness),
        ("grommet damping", &shell.damping),
    ];
    let finite = shell.sensor_map.iter().all(|x| x.is_finite());
    let refuse = |why: &str| shell_refusal(params, why);
    check_all_finite(&matrices, finite, refuse)?;
    let wording = Wording {
        mounts: "grommets",
        body: "shell",
        assembly: "shell on its grommets",
        damping: format!("grommet.beta = {} s", params[Param::GrommetBeta]),
    };
    check_matrices(
        &shell.mass,
        &shell.stiffness,
        &shell.damping,
        &wording,
        refuse,
    )
}

/// Checks the coupled 12-DoF system (docs/model.md §11.4) like [`check`]; its
/// two bodies have passed their own checks.
pub fn check_coupled(coupled: &Coupled) -> Result<(), ModelError> {
    let p = &coupled.compressor.params;
    let wording = Wording {
        mounts: "springs and grommets",
        body: "compressor and shell",
        assembly: "compressor in its shell",
        damping: format!(
            "damping.alpha = {}, damping.beta = {} s, grommet.beta = {} s",
            p[Param::DampingAlpha],
            p[Param::DampingBeta],
            p[Param::GrommetBeta]
        ),
    };
    check_matrices(
        &coupled.mass,
        &coupled.stiffness,
        &coupled.damping,
        &wording,
        |why| {
            let compressor = refusal(&coupled.compressor, why);
            ModelError::Inconsistent(format!("{compressor}, {}", shell_values(p)))
        },
    )
}

/// What the refusal messages call the parts of the system checked.
struct Wording {
    /// The elastic elements, e.g. `springs`.
    mounts: &'static str,
    /// The moving body, e.g. `body`.
    body: &'static str,
    /// The whole, e.g. `suspension`.
    assembly: &'static str,
    /// The damping parameters with their values.
    damping: String,
}

/// The conditioning checks on `(M, K, C)` of any dimension.
fn check_matrices<const N: usize>(
    mass: &SMatrix<f64, N, N>,
    stiffness: &SMatrix<f64, N, N>,
    damping: &SMatrix<f64, N, N>,
    wording: &Wording,
    refuse: impl Fn(&str) -> ModelError,
) -> Result<(), ModelError>
where
    Const<N>: DimSub<U1>,
    DefaultAllocator: Allocator<DimDiff<Const<N>, U1>>,
{
    let Some(mass_inverse) = mass.cholesky().map(|c| c.inverse()) else {
        return Err(refuse("the mass matrix is not positive definite"));
    };
    // Eigenvalue bounds of positive definite matrices cost a Cholesky factor
    // and traces: lambda_max(M^-1 X) <= trace(M^-1 X) and
    // lambda_min(M^-1 K) >= 1 / trace(K^-1 M). They are within a factor N of
    // the truth; only a configuration that fails them is looked at with the
    // exact eigenvalues.
    let mass_bound = mass.trace() * mass_inverse.trace();
    if mass_bound.is_nan() || mass_bound > MAX_MASS_CONDITION {
        let (lightest, heaviest) = extremes(mass.symmetric_eigenvalues().iter().copied());
        if !(lightest > 0.0 && heaviest / lightest <= MAX_MASS_CONDITION) {
            return Err(refuse(&format!(
                "the mass matrix has condition number {:e} (eigenvalues {lightest:e} to {heaviest:e}); \
                 the limit is {MAX_MASS_CONDITION:e}",
                heaviest / lightest
            )));
        }
    }
    let to_hz = |w2: f64| w2.max(0.0).sqrt() / std::f64::consts::TAU;
    let upper = trace_of_product(&mass_inverse, stiffness);
    let lower = stiffness
        .cholesky()
        .map_or(f64::NAN, |c| 1.0 / trace_of_product(&c.inverse(), mass));
    let (fast_low, fast_high) = (to_hz(lower), to_hz(upper));
    let bounds_pass = fast_low >= LOWEST_FREQUENCY
        && fast_high <= HIGHEST_FREQUENCY
        && fast_high / fast_low <= MAX_FREQUENCY_RATIO;
    if !bounds_pass {
        let Some(reduction) = mass_reduction(mass) else {
            return Err(refuse("the mass matrix is not positive definite"));
        };
        let frequencies = reduced(&reduction, stiffness)
            .symmetric_eigenvalues()
            .map(to_hz);
        let (lowest, highest) = extremes(frequencies.iter().copied());
        let (mounts, body, assembly) = (wording.mounts, wording.body, wording.assembly);
        if lowest.is_nan() || lowest < LOWEST_FREQUENCY {
            return Err(refuse(&format!(
                "the lowest natural frequency is {lowest:e} Hz, below {LOWEST_FREQUENCY:e} Hz: \
                 the {assembly} is too soft for the {body} (or nearly unstable)"
            )));
        }
        if highest.is_nan() || highest > HIGHEST_FREQUENCY {
            return Err(refuse(&format!(
                "the highest natural frequency is {highest:e} Hz, above {HIGHEST_FREQUENCY:e} Hz: \
                 the {mounts} are too stiff for the {body}'s mass or inertia"
            )));
        }
        if (highest / lowest).is_nan() || highest / lowest > MAX_FREQUENCY_RATIO {
            return Err(refuse(&format!(
                "the natural frequencies span {lowest:e} to {highest:e} Hz, a ratio of {:e} above {MAX_FREQUENCY_RATIO:e}: \
                 the stiffness matrix is ill-conditioned",
                highest / lowest
            )));
        }
    }
    // The decay rates are the eigenvalues of a positive semi-definite matrix:
    // none exceeds their sum, the trace.
    let trace = trace_of_product(&mass_inverse, damping);
    let fastest = if trace.is_finite() && trace <= MAX_DAMPING_RATE {
        trace.max(0.0)
    } else {
        match mass_reduction(mass) {
            Some(reduction) => {
                extremes(
                    reduced(&reduction, damping)
                        .symmetric_eigenvalues()
                        .iter()
                        .copied(),
                )
                .1
            }
            None => f64::NAN,
        }
    };
    if fastest.is_nan() || fastest > MAX_DAMPING_RATE {
        return Err(refuse(&format!(
            "the fastest modal damping rate is {fastest:e} 1/s, above {MAX_DAMPING_RATE:e} 1/s ({})",
            wording.damping
        )));
    }
    Ok(())
}

/// Refuses the first matrix with an entry that is not finite.
fn check_all_finite(
    matrices: &[(&str, &Matrix6<f64>)],
    maps_finite: bool,
    refuse: impl Fn(&str) -> ModelError,
) -> Result<(), ModelError> {
    if let Some((name, _)) = matrices
        .iter()
        .find(|(_, m)| m.iter().any(|x| !x.is_finite()))
    {
        return Err(refuse(&format!(
            "the {name} matrix has entries that are not finite"
        )));
    }
    if !maps_finite {
        return Err(refuse("the force or sensor map is not finite"));
    }
    Ok(())
}

fn check_finite(model: &Model) -> Result<(), ModelError> {
    let s = &model.spring;
    let d = s.design.as_ref();
    let derived = [
        ("derived.spring.K", s.axial_rate),
        ("derived.spring.kLateral", s.lateral_rate),
        ("derived.spring.sag", s.static_sag),
        ("derived.spring.hs", s.loaded_length.unwrap_or(0.0)),
        ("derived.spring.L0", d.map_or(0.0, |d| d.free_length)),
        ("derived.spring.C", d.map_or(0.0, |d| d.index)),
        (
            "derived.spring.safetyFactor",
            d.map_or(0.0, |d| d.safety_factor),
        ),
        (
            "derived.spring.bucklingMargin",
            d.map_or(0.0, |d| d.buckling_margin),
        ),
    ];
    if let Some((name, value)) = derived.iter().find(|(_, v)| !v.is_finite()) {
        return Err(refusal(model, &format!("{name} = {value} is not finite")));
    }
    let matrices = [
        ("mass", &model.mass),
        ("stiffness", &model.stiffness),
        ("damping", &model.damping),
        ("base load", &model.base_stiffness),
    ];
    let maps_finite = model.force_map.iter().all(|x| x.is_finite())
        && model.sensor_map.iter().all(|x| x.is_finite());
    check_all_finite(&matrices, maps_finite, |why| refusal(model, why))
}

/// `L^-1` with `M = L L^T`.
fn mass_reduction<const N: usize>(mass: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    mass.cholesky()?.l().try_inverse()
}

/// `trace(A B)` without forming the product.
fn trace_of_product<const N: usize>(a: &SMatrix<f64, N, N>, b: &SMatrix<f64, N, N>) -> f64 {
    a.component_mul(&b.transpose()).sum()
}

/// `L^-1 X L^-T` for symmetric X, symmetrised.
fn reduced<const N: usize>(
    l_inv: &SMatrix<f64, N, N>,
    x: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    let reduced = l_inv * x * l_inv.transpose();
    (reduced + reduced.transpose()) * 0.5
}

fn extremes(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// The refusal, naming the values that set masses and stiffnesses.
fn refusal(model: &Model, why: &str) -> ModelError {
    let p = &model.params;
    let inertia = [
        Param::BodyIxx,
        Param::BodyIxy,
        Param::BodyIxz,
        Param::BodyIyy,
        Param::BodyIyz,
        Param::BodyIzz,
    ]
    .map(|q| p[q]);
    let l = &model.layout;
    ModelError::Inconsistent(format!(
        "{why}; from body.mass = {} kg, body.Ixx, body.Ixy, body.Ixz, body.Iyy, body.Iyz, body.Izz = \
         {:?} kg.m2, spring rates K = {} N/m and k' = {} N/m (derived.spring.K, derived.spring.kLateral), \
         mount a, b, L = {}, {}, {} m, body.cgHeight = {} m",
        p[Param::BodyMass],
        inertia,
        model.spring.axial_rate,
        model.spring.lateral_rate,
        l.a,
        l.b,
        l.l,
        l.d
    ))
}

/// The refusal for the shell, naming the values that set its mass and grommets.
fn shell_refusal(p: &Parameters, why: &str) -> ModelError {
    ModelError::Inconsistent(format!("{why}; from {}", shell_values(p)))
}

/// The values that set the shell's mass and grommets, for messages.
fn shell_values(p: &Parameters) -> String {
    use Param::*;
    let inertia = [ShellIxx, ShellIxy, ShellIxz, ShellIyy, ShellIyz, ShellIzz].map(|q| p[q]);
    format!(
        "shell.mass = {} kg, shell.Ixx, shell.Ixy, shell.Ixz, shell.Iyy, shell.Iyz, shell.Izz = \
         {inertia:?} kg.m2, shell.cgX, shell.cgY, shell.cgZ = {:?} m, grommet.kx, grommet.ky, grommet.kz = \
         {:?} N/m, grommet.x, grommet.y, grommet.z = {:?} m",
        p[ShellMass],
        [p[ShellCgX], p[ShellCgY], p[ShellCgZ]],
        [p[GrommetKx], p[GrommetKy], p[GrommetKz]],
        [p[GrommetX], p[GrommetY], p[GrommetZ]],
    )
}
