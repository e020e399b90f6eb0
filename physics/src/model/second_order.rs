//! The linear second-order systems the solvers serve: the compressor on its
//! springs (6 coordinates) and the compressor in its shell on grommets (12),
//! `M x'' + C x' + K x = F_map F(t)` with the crank force `F = (F_x, F_y)`.
//! Modes ([`crate::model::modes`]) and the periodic steady state
//! ([`crate::model::steady`]) are written once against this trait.

use nalgebra::SMatrix;

use crate::model::excitation::Excitation;

/// A symmetric linear system of `N` generalised coordinates driven by the crank.
pub trait SecondOrder<const N: usize> {
    /// Mass matrix M (symmetric positive definite).
    fn mass(&self) -> &SMatrix<f64, N, N>;
    /// Damping matrix C (symmetric positive semi-definite).
    fn damping(&self) -> &SMatrix<f64, N, N>;
    /// Stiffness matrix K (symmetric positive definite).
    fn stiffness(&self) -> &SMatrix<f64, N, N>;
    /// Generalised force per unit crank force `(F_x, F_y)`.
    fn force_map(&self) -> &SMatrix<f64, N, 2>;
    /// The crank force law.
    fn excitation(&self) -> &Excitation;
    /// Names of the coordinates, in order (mode labels).
    fn coordinate_names(&self) -> &'static [&'static str; N];
}
