//! Whole-model checks after assembly (docs/model.md §8): values that are each
//! inside their ranges can still combine into a model the solvers cannot
//! handle. A model passes only when every derived value is finite, the mass
//! matrix is well conditioned, and the natural frequencies and damping rates
//! lie in the band the integrator steps with a bounded number of substeps.
//!
//! The checks take the matrices of any assembly (the compressor, the shell,
//! the coupled system); each assembly calls them with its own wording and
//! the refusal that names its own parameters.

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, DimDiff, DimSub, Matrix6, SMatrix, U1};

use crate::model::error::ModelError;
use crate::model::groups::{GroupWork, Groups};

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

/// What the refusal messages call the parts of the system checked.
pub struct Wording<'a> {
    /// The elastic elements, e.g. `springs`.
    pub mounts: &'static str,
    /// The moving body, e.g. `body`.
    pub body: &'static str,
    /// The whole, e.g. `suspension`.
    pub assembly: &'static str,
    /// The damping parameters with their values (formatted only for a
    /// refusal: the check runs once per design, often millions of times).
    pub damping: &'a dyn Fn() -> String,
}

/// The conditioning checks on `(M, K, C)` of any dimension; `refuse` turns
/// what failed into the assembly's refusal.
pub fn check_matrices<const N: usize>(
    mass: &SMatrix<f64, N, N>,
    stiffness: &SMatrix<f64, N, N>,
    damping: &SMatrix<f64, N, N>,
    wording: &Wording<'_>,
    refuse: impl Fn(&str) -> ModelError,
) -> Result<(), ModelError>
where
    Const<N>: DimSub<U1>,
    DefaultAllocator: Allocator<DimDiff<Const<N>, U1>>,
{
    if passes_quickly(mass, stiffness, damping) {
        return Ok(());
    }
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
            (wording.damping)()
        )));
    }
    Ok(())
}

/// Whether `(M, K, C)` certainly passes [`check_matrices`], by four
/// symmetric eliminations per group of coordinates that no matrix couples
/// (crate::model::groups; for the compressor two of 3 x 3) instead of its
/// inverses and traces: by Sylvester's law of inertia, `X - s Y` with `Y` positive
/// definite is positive definite exactly when every eigenvalue of `Y^-1 X`
/// exceeds `s`. With `sigma = (2 pi f)^2` and `upper` the smaller of
/// `sigma_high` and `2 N` times the largest `K_ii / M_ii` (a Rayleigh
/// quotient, so at most the largest eigenvalue; `N` times it bounds them all
/// for a diagonal M):
///
/// * `M - (trace M / MAX_MASS_CONDITION) I` positive definite: M is, and its
///   condition number (below `trace M / lambda_min`) is under the limit;
/// * `upper M - K`: every natural frequency is below `upper`, so below
///   HIGHEST_FREQUENCY;
/// * `K - s M` with `s = max(sigma_low, upper / MAX_FREQUENCY_RATIO^2)`:
///   every one is above LOWEST_FREQUENCY and their span under
///   MAX_FREQUENCY_RATIO (K is then positive definite too);
/// * `MAX_DAMPING_RATE M - C`: every decay rate is below MAX_DAMPING_RATE.
///
/// `true` only where the exact checks pass (up to rounding at their limits);
/// `false` says only that [`check_matrices`] must decide, as for a model
/// near a limit or with frequencies spread over more than 4.5 decades.
pub fn passes_quickly<const N: usize>(
    mass: &SMatrix<f64, N, N>,
    stiffness: &SMatrix<f64, N, N>,
    damping: &SMatrix<f64, N, N>,
) -> bool {
    let sigma = |hz: f64| (std::f64::consts::TAU * hz).powi(2);
    let mut quotient: f64 = 0.0;
    for i in 0..N {
        quotient = quotient.max(stiffness[(i, i)] / mass[(i, i)]);
    }
    let upper = sigma(HIGHEST_FREQUENCY).min(2.0 * N as f64 * quotient);
    let mut tests = QuickTests {
        mass,
        stiffness,
        damping,
        shift: mass.trace() / MAX_MASS_CONDITION,
        lower: sigma(LOWEST_FREQUENCY).max(upper / MAX_FREQUENCY_RATIO.powi(2)),
        upper,
    };
    // A symmetric matrix is positive definite when each diagonal block of
    // the groups that nothing couples is (crate::model::groups).
    Groups::of([mass, stiffness, damping]).all(&mut tests)
}

/// The four tests of [`passes_quickly`] on one group of coordinates.
struct QuickTests<'a, const N: usize> {
    mass: &'a SMatrix<f64, N, N>,
    stiffness: &'a SMatrix<f64, N, N>,
    damping: &'a SMatrix<f64, N, N>,
    /// `trace M / MAX_MASS_CONDITION`.
    shift: f64,
    /// `max(sigma_low, upper / MAX_FREQUENCY_RATIO^2)`.
    lower: f64,
    /// Bounds the largest eigenvalue of `M^-1 K` from above.
    upper: f64,
}

impl<const N: usize> GroupWork<N> for QuickTests<'_, N> {
    #[inline]
    fn group<const M: usize>(&mut self, group: &[usize; M], len: usize) -> bool {
        let (Some(m), Some(k), Some(c)) = (
            lower_block(group, len, self.mass),
            lower_block(group, len, self.stiffness),
            lower_block(group, len, self.damping),
        ) else {
            // The eliminations read lower triangles; the exact checks take
            // the symmetric parts, so a matrix that is not symmetric goes
            // their way.
            return false;
        };
        let mut shifted = m;
        for (i, row) in shifted.iter_mut().enumerate() {
            row[i] -= self.shift;
        }
        positive_definite(shifted, len)
            && positive_definite(combination(&k, self.lower, &m), len)
            && positive_definite(combination(&m, 1.0 / self.upper, &k), len)
            && positive_definite(combination(&m, 1.0 / MAX_DAMPING_RATE, &c), len)
    }
}

/// The lower triangle of `x` on the first `len` of the coordinates `group`,
/// by rows (zeros past them); `None` unless `x` is symmetric there.
// Index loops over constant bounds, which unroll.
#[allow(clippy::needless_range_loop)]
#[inline]
fn lower_block<const M: usize, const N: usize>(
    group: &[usize; M],
    len: usize,
    x: &SMatrix<f64, N, N>,
) -> Option<[[f64; M]; M]> {
    let mut a = [[0.0; M]; M];
    let mut symmetric = true;
    for ii in 0..M {
        for jj in 0..=ii {
            if ii < len {
                let (i, j) = (group[ii], group[jj]);
                a[ii][jj] = x[(i, j)];
                symmetric &= x[(i, j)] == x[(j, i)];
            }
        }
    }
    symmetric.then_some(a)
}

/// `x - s y` of two lower triangles.
#[inline]
fn combination<const M: usize>(x: &[[f64; M]; M], s: f64, y: &[[f64; M]; M]) -> [[f64; M]; M] {
    let mut a = *x;
    for (row, y_row) in a.iter_mut().zip(y) {
        for (value, y_value) in row.iter_mut().zip(y_row) {
            *value -= s * y_value;
        }
    }
    a
}

/// Whether the symmetric matrix whose lower triangle is the leading `n x n`
/// of `a` is positive definite with finite entries: symmetric elimination
/// without pivoting, whose pivots are all positive exactly then. An entry
/// that is not finite makes a pivot infinite or NaN. Rows past `n` become an
/// identity.
// Index loops: their bounds are constants once the outer loop unrolls.
#[allow(clippy::needless_range_loop)]
#[inline]
fn positive_definite<const N: usize>(mut a: [[f64; N]; N], n: usize) -> bool {
    for i in n..N {
        a[i] = [0.0; N];
        a[i][i] = 1.0;
    }
    for j in 0..N {
        let pivot = a[j][j];
        if !(pivot > 0.0 && pivot < f64::INFINITY) {
            return false;
        }
        let inverse = 1.0 / pivot;
        for i in j + 1..N {
            let l = a[i][j] * inverse;
            for k in j + 1..=i {
                a[i][k] -= l * a[k][j];
            }
        }
    }
    true
}

/// Refuses the first matrix with an entry that is not finite, then maps
/// that are not (`maps_finite` false).
pub fn check_all_finite(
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
