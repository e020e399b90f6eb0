//! Natural frequencies and mode shapes (docs/model.md §8.1): the generalised
//! symmetric eigenproblem `K phi = w^2 M phi`, solved through the Cholesky
//! factor of M, for any [`SecondOrder`] system (the compressor, the coupled
//! compressor in its shell).

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, DimDiff, DimSub, SMatrix, SVector, U1};

use crate::model::second_order::SecondOrder;

/// One undamped mode of a system with `N` coordinates.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(bound(serialize = "[f64; N]: serde::Serialize"))]
pub struct Mode<const N: usize = 6> {
    /// Natural frequency [Hz].
    pub frequency: f64,
    /// Mode shape, mass-normalised (`phi^T M phi = 1`).
    pub shape: [f64; N],
    /// Share of the kinetic energy in each coordinate (sums to 1).
    pub energy_share: [f64; N],
    /// The coordinate with the largest energy share, e.g. `theta` or `shell Z`.
    pub label: &'static str,
}

impl<const N: usize> Mode<N> {
    /// The summed kinetic-energy share of the coordinates `range`, e.g. `6..12`
    /// for the shell of the coupled system.
    pub fn share_of(&self, range: std::ops::Range<usize>) -> f64 {
        self.energy_share[range].iter().sum()
    }
}

/// All modes of `system`, by ascending frequency, labelled by coordinate name.
pub fn modes<const N: usize, S: SecondOrder<N>>(system: &S) -> Vec<Mode<N>>
where
    Const<N>: DimSub<U1>,
    DefaultAllocator: Allocator<DimDiff<Const<N>, U1>>,
{
    modes_of(system.mass(), system.stiffness(), system.coordinate_names())
}

/// Modes of any symmetric positive definite pair (M, K), labelled by `names`.
pub fn modes_of<const N: usize>(
    mass: &SMatrix<f64, N, N>,
    stiffness: &SMatrix<f64, N, N>,
    names: &'static [&'static str; N],
) -> Vec<Mode<N>>
where
    Const<N>: DimSub<U1>,
    DefaultAllocator: Allocator<DimDiff<Const<N>, U1>>,
{
    // The model refuses non-positive-definite M and K, so both factorisations exist.
    let Some(chol) = mass.cholesky() else {
        return Vec::new();
    };
    let l = chol.l();
    let Some(l_inv) = l.try_inverse() else {
        return Vec::new();
    };
    let reduced = l_inv * stiffness * l_inv.transpose();
    let reduced = (reduced + reduced.transpose()) * 0.5;
    let eigen = reduced.symmetric_eigen();
    let mut result: Vec<Mode<N>> = (0..N)
        .map(|j| {
            let omega2 = eigen.eigenvalues[j].max(0.0);
            let shape: SVector<f64, N> = l_inv.transpose() * eigen.eigenvectors.column(j);
            let momentum = mass * shape;
            let total = shape.dot(&momentum);
            let mut energy_share = [0.0; N];
            for (i, share) in energy_share.iter_mut().enumerate() {
                *share = shape[i] * momentum[i] / total;
            }
            let dominant = (0..N)
                .max_by(|&a, &b| energy_share[a].total_cmp(&energy_share[b]))
                .unwrap_or(0);
            // Fix the sign so that the dominant coordinate is positive.
            let sign = shape[dominant].signum();
            Mode {
                frequency: omega2.sqrt() / (2.0 * std::f64::consts::PI),
                shape: (shape * sign / total.sqrt()).into(),
                energy_share,
                label: names[dominant],
            }
        })
        .collect();
    result.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    result
}
