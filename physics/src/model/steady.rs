//! The exact periodic steady state at constant speed by harmonic
//! superposition (docs/model.md §8.2): for each force harmonic of order h,
//! `Q_h = (K - (h w)^2 M + i h w C)^-1 F_map F_h`, for any [`SecondOrder`]
//! system: the compressor (6 coordinates) and the compressor in its shell (12,
//! docs/model.md §11.4, [`CoupledSteady`]).

use nalgebra::{SMatrix, SVector, Vector3, Vector6};
use num_complex::Complex64;

use crate::model::compressor::Compressor;
use crate::model::coupled::{Coupled, COUPLED_DOF};
use crate::model::error::ModelError;
use crate::model::excitation::MAX_HARMONICS;
use crate::model::groups::{GroupWork, Groups};
use crate::model::second_order::SecondOrder;

/// The complex amplitudes of an R-component output at one harmonic:
/// `y(t) = Re(A e^{i h angle})`.
pub type Amplitude<const R: usize> = SVector<Complex64, R>;

/// The response to one force harmonic: `x(t) = Re(displacement e^{i h angle})`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResponseHarmonic<const N: usize = 6> {
    /// Multiple of the crank frequency.
    pub order: u32,
    /// Angular frequency h w [rad/s].
    pub frequency: f64,
    /// Complex amplitude of the coordinates.
    pub displacement: SVector<Complex64, N>,
}

impl<const N: usize> ResponseHarmonic<N> {
    /// Complex amplitude of the output `y = S x + D x'`: `(S + i h w D) X_h`.
    pub fn output<const R: usize>(
        &self,
        of_displacement: &SMatrix<f64, R, N>,
        of_velocity: &SMatrix<f64, R, N>,
    ) -> SVector<Complex64, R> {
        let (re, im) = split(&self.displacement);
        let w = self.frequency;
        let out_re = of_displacement * re - of_velocity * im * w;
        let out_im = of_displacement * im + of_velocity * re * w;
        SVector::from_fn(|i, _| Complex64::new(out_re[i], out_im[i]))
    }

    /// Complex amplitude of the acceleration of `y = T x`: `-(h w)^2 T X_h`.
    pub fn acceleration<const R: usize>(&self, map: &SMatrix<f64, R, N>) -> SVector<Complex64, R> {
        let w2 = self.frequency * self.frequency;
        let re = map * self.displacement.map(|c| -w2 * c.re);
        let im = map * self.displacement.map(|c| -w2 * c.im);
        SVector::from_fn(|i, _| Complex64::new(re[i], im[i]))
    }
}

/// The periodic response to a system's excitation at one constant speed.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSolution<const N: usize = 6> {
    /// Crank speed [rad/s].
    pub omega: f64,
    /// One entry per force harmonic.
    pub harmonics: Vec<ResponseHarmonic<N>>,
}

/// Root-mean-square values of the periodic steady state.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SteadyRms {
    /// Sensor acceleration RMS per axis [m/s^2].
    pub sensor: [f64; 3],
    /// The paper's Eq. 17 objective sqrt(sum of squared axis RMS) [m/s^2].
    pub objective: f64,
    /// RMS of the force on the shell per axis [N].
    pub base_force: [f64; 3],
    /// RMS of the moment on the shell about the base centre per axis [N m].
    pub base_moment: [f64; 3],
}

impl<const N: usize> PeriodicSolution<N> {
    /// Solves the harmonic balance at speed `omega` [rad/s].
    pub fn solve<S: SecondOrder<N>>(
        system: &S,
        omega: f64,
    ) -> Result<PeriodicSolution<N>, ModelError> {
        let responses = solve_harmonics(system, omega)?;
        Ok(PeriodicSolution {
            omega,
            harmonics: responses.as_slice().to_vec(),
        })
    }
}

/// The responses to each force harmonic, held in place (no allocation: the
/// steady-state objective solves them for every design of an optimisation).
struct Responses<const N: usize> {
    items: [ResponseHarmonic<N>; MAX_HARMONICS],
    len: usize,
}

impl<const N: usize> Responses<N> {
    fn as_slice(&self) -> &[ResponseHarmonic<N>] {
        &self.items[..self.len]
    }
}

/// `Q_h = (K - (h w)^2 M + i h w C)^-1 F_map F_h` for each force harmonic,
/// refused at an undamped resonance. Each group of coordinates that nothing
/// couples is solved on its own (the compressor's motions in the x-z plane
/// and out of it without products of inertia): the same pivots and
/// arithmetic as one LU of the whole, whose multipliers and updates across
/// groups are exact zeros.
fn solve_harmonics<const N: usize, S: SecondOrder<N>>(
    system: &S,
    omega: f64,
) -> Result<Responses<N>, ModelError> {
    let (mass, stiffness, damping) = (system.mass(), system.stiffness(), system.damping());
    let forces = system.excitation().harmonic_set(omega);
    let mut work = HarmonicSolve {
        mass,
        stiffness,
        damping,
        frequencies: [0.0; MAX_HARMONICS],
        loads: [SVector::zeros(); MAX_HARMONICS],
        count: forces.as_slice().len(),
        solutions: [SVector::zeros(); MAX_HARMONICS],
        singular: [false; MAX_HARMONICS],
    };
    for (h, force) in forces.as_slice().iter().enumerate() {
        work.frequencies[h] = f64::from(force.order) * omega;
        work.loads[h] = real_times_complex(system.force_map(), &force.amplitude);
    }
    Groups::of([mass, stiffness, damping]).all(&mut work);
    let empty = ResponseHarmonic {
        order: 0,
        frequency: 0.0,
        displacement: SVector::zeros(),
    };
    let mut responses = Responses {
        items: [empty; MAX_HARMONICS],
        len: 0,
    };
    for (h, force) in forces.as_slice().iter().enumerate() {
        if work.singular[h] {
            return Err(ModelError::InvalidRequest(format!(
                "undamped resonance: harmonic {} of crank.speed = {} Hz coincides with a natural frequency",
                force.order,
                omega / (2.0 * std::f64::consts::PI)
            )));
        }
        responses.items[h] = ResponseHarmonic {
            order: force.order,
            frequency: work.frequencies[h],
            displacement: work.solutions[h],
        };
        responses.len += 1;
    }
    if responses.as_slice().iter().any(|h| {
        h.displacement
            .iter()
            .any(|c| !c.re.is_finite() || !c.im.is_finite())
    }) {
        return Err(ModelError::InvalidRequest(format!(
            "undamped resonance at crank.speed = {} Hz: the steady state is unbounded",
            omega / (2.0 * std::f64::consts::PI)
        )));
    }
    Ok(responses)
}

/// The harmonic balance group by group: for each harmonic h,
/// `(K - w_h^2 M + i w_h C) x_h = b_h`, a group's blocks of K, M and C
/// gathered once for all harmonics; `singular[h]` where an LU of a group
/// (so of the whole) meets a zero pivot.
struct HarmonicSolve<'a, const N: usize> {
    mass: &'a SMatrix<f64, N, N>,
    stiffness: &'a SMatrix<f64, N, N>,
    damping: &'a SMatrix<f64, N, N>,
    frequencies: [f64; MAX_HARMONICS],
    loads: [SVector<Complex64, N>; MAX_HARMONICS],
    count: usize,
    solutions: [SVector<Complex64, N>; MAX_HARMONICS],
    singular: [bool; MAX_HARMONICS],
}

impl<const N: usize> GroupWork<N> for HarmonicSolve<'_, N> {
    // Index loops over constant bounds, which unroll.
    #[allow(clippy::needless_range_loop)]
    #[inline]
    fn group<const M: usize>(&mut self, coordinates: &[usize; M], len: usize) -> bool {
        // The blocks, past `len` an identity in K (so in each system).
        let (mut k, mut m, mut c) = ([[0.0; M]; M], [[0.0; M]; M], [[0.0; M]; M]);
        for jj in 0..M {
            for ii in 0..M {
                if ii < len && jj < len {
                    let (i, j) = (coordinates[ii], coordinates[jj]);
                    k[jj][ii] = self.stiffness[(i, j)];
                    m[jj][ii] = self.mass[(i, j)];
                    c[jj][ii] = self.damping[(i, j)];
                } else if ii == jj {
                    k[jj][ii] = 1.0;
                }
            }
        }
        let zero = Complex64::new(0.0, 0.0);
        for h in 0..self.count.min(MAX_HARMONICS) {
            let w = self.frequencies[h];
            let mut columns = [[zero; M]; M];
            for jj in 0..M {
                for ii in 0..M {
                    columns[jj][ii] = Complex64::new(k[jj][ii] - w * w * m[jj][ii], w * c[jj][ii]);
                }
            }
            let mut rhs = [zero; M];
            for jj in 0..M {
                if jj < len {
                    rhs[jj] = self.loads[h][coordinates[jj]];
                }
            }
            if solve_lu(&mut columns, &mut rhs) {
                for ii in 0..M {
                    if ii < len {
                        self.solutions[h][coordinates[ii]] = rhs[ii];
                    }
                }
            } else {
                self.singular[h] = true;
            }
        }
        true
    }
}

/// Solves `A x = b` (`a` holds the columns of A), overwriting `b` with x,
/// by LU decomposition with partial pivoting in the arithmetic of
/// nalgebra's `LU::new` and `solve`: the same pivots (the first largest
/// `|re| + |im|` of the column), the same products in the same order, the
/// right-hand side carried through the elimination. `false` where that
/// solve fails: a zero pivot.
// Index loops: their bounds are constants once the outer loop unrolls.
#[allow(clippy::needless_range_loop)]
#[inline]
fn solve_lu<const N: usize>(a: &mut [[Complex64; N]; N], b: &mut [Complex64; N]) -> bool {
    let norm1 = |c: Complex64| c.re.abs() + c.im.abs();
    let is_zero = |c: Complex64| c.re == 0.0 && c.im == 0.0;
    for i in 0..N {
        let mut pivot = i;
        let mut largest = norm1(a[i][i]);
        for r in i + 1..N {
            let v = norm1(a[i][r]);
            if v > largest {
                largest = v;
                pivot = r;
            }
        }
        let diag = a[i][pivot];
        if is_zero(diag) {
            // A zero column: no step; the back substitution refuses it.
            continue;
        }
        if pivot != i {
            for column in a.iter_mut() {
                column.swap(i, pivot);
            }
            b.swap(i, pivot);
        }
        let inverse = Complex64::new(1.0, 0.0) / diag;
        for r in i + 1..N {
            a[i][r] *= inverse;
        }
        for k in i + 1..N {
            let u = a[k][i];
            for r in i + 1..N {
                let l = a[i][r];
                a[k][r] -= u * l;
            }
        }
        let bi = b[i];
        for r in i + 1..N {
            b[r] -= bi * a[i][r];
        }
    }
    for i in (0..N).rev() {
        let diag = a[i][i];
        if is_zero(diag) {
            return false;
        }
        let x = b[i] / diag;
        b[i] = x;
        for r in 0..i {
            b[r] -= x * a[i][r];
        }
    }
    true
}

impl<const N: usize> PeriodicSolution<N> {
    /// Displacement and velocity at crank angle `angle` [rad].
    pub fn state_at(&self, angle: f64) -> (SVector<f64, N>, SVector<f64, N>) {
        let mut q = SVector::<f64, N>::zeros();
        let mut v = SVector::<f64, N>::zeros();
        for h in &self.harmonics {
            let phasor = Complex64::from_polar(1.0, f64::from(h.order) * angle);
            let iw = Complex64::new(0.0, h.frequency);
            q += h.displacement.map(|c| (c * phasor).re);
            v += h.displacement.map(|c| (c * iw * phasor).re);
        }
        (q, v)
    }

    /// Per harmonic, the real coefficients of displacement and velocity against
    /// `[cos h angle, sin h angle]`: columns `[Re, -Im]` of `X_h` and of `i h w X_h`.
    pub fn coefficients(&self) -> Vec<(SMatrix<f64, N, 2>, SMatrix<f64, N, 2>)> {
        self.harmonics
            .iter()
            .map(|h| {
                let iw = Complex64::new(0.0, h.frequency);
                let mut position = SMatrix::<f64, N, 2>::zeros();
                let mut velocity = SMatrix::<f64, N, 2>::zeros();
                for i in 0..N {
                    let x = h.displacement[i];
                    let xv = x * iw;
                    position[(i, 0)] = x.re;
                    position[(i, 1)] = -x.im;
                    velocity[(i, 0)] = xv.re;
                    velocity[(i, 1)] = -xv.im;
                }
                (position, velocity)
            })
            .collect()
    }
}

impl PeriodicSolution<6> {
    /// The state as 12 x 2n real coefficients `[Re_1, -Im_1, Re_2, -Im_2, ...]`
    /// of `x = [q; q']` against `[cos h angle, sin h angle]`.
    pub fn state_coefficients(&self) -> Vec<SMatrix<f64, 12, 2>> {
        self.coefficients()
            .into_iter()
            .map(|(position, velocity)| {
                let mut c = SMatrix::<f64, 12, 2>::zeros();
                c.fixed_rows_mut::<6>(0).copy_from(&position);
                c.fixed_rows_mut::<6>(6).copy_from(&velocity);
                c
            })
            .collect()
    }

    /// RMS of sensor acceleration, objective and transmitted load.
    pub fn rms(&self, model: &Compressor) -> SteadyRms {
        rms_of_harmonics(&self.harmonics, model)
    }
}

/// RMS of sensor acceleration, objective and transmitted load of the
/// compressor's responses `harmonics`.
fn rms_of_harmonics(harmonics: &[ResponseHarmonic<6>], model: &Compressor) -> SteadyRms {
    let mut sensor = Vector3::<f64>::zeros();
    let mut base = Vector6::<f64>::zeros();
    for h in harmonics {
        let w = h.frequency;
        let (re, im) = split(&h.displacement);
        // a = -w^2 T_P q; load on the shell = (K_base + i w C_base) q.
        let (acc_re, acc_im) = (model.sensor_map * re, model.sensor_map * im);
        sensor +=
            (acc_re.component_mul(&acc_re) + acc_im.component_mul(&acc_im)) * (w.powi(4) / 2.0);
        let load_re = model.base_stiffness * re - model.base_damping * im * w;
        let load_im = model.base_stiffness * im + model.base_damping * re * w;
        base += (load_re.component_mul(&load_re) + load_im.component_mul(&load_im)) / 2.0;
    }
    let objective = sensor.sum().sqrt();
    let sensor = sensor.map(f64::sqrt);
    let base = base.map(f64::sqrt);
    SteadyRms {
        sensor: sensor.into(),
        objective,
        base_force: [base[0], base[1], base[2]],
        base_moment: [base[3], base[4], base[5]],
    }
}

/// Real and imaginary parts of a complex vector.
fn split<const N: usize>(v: &SVector<Complex64, N>) -> (SVector<f64, N>, SVector<f64, N>) {
    (v.map(|c| c.re), v.map(|c| c.im))
}

/// A real Nx2 matrix times a complex 2-vector.
fn real_times_complex<const N: usize>(
    m: &SMatrix<f64, N, 2>,
    v: &nalgebra::Vector2<Complex64>,
) -> SVector<Complex64, N> {
    let re = m * v.map(|c| c.re);
    let im = m * v.map(|c| c.im);
    SVector::from_fn(|i, _| Complex64::new(re[i], im[i]))
}

/// `sqrt(sum_h |A_h|^2 / 2)` per component: the RMS over whole periods of a
/// sum of harmonics of distinct orders with complex amplitudes `A_h`.
pub fn rms_of<const R: usize>(amplitudes: &[SVector<Complex64, R>]) -> [f64; R] {
    let mut square = [0.0; R];
    for a in amplitudes {
        for (s, c) in square.iter_mut().zip(a.iter()) {
            *s += c.norm_sqr() / 2.0;
        }
    }
    square.map(f64::sqrt)
}

/// Steady-state RMS at the model's own crank speed.
pub fn steady_rms(model: &Compressor) -> Result<SteadyRms, ModelError> {
    let responses = solve_harmonics(model, model.omega)?;
    Ok(rms_of_harmonics(responses.as_slice(), model))
}

/// The periodic steady state of the compressor in its shell (docs/model.md
/// §11.4) and its outputs, per force harmonic (aligned with
/// `solution.harmonics`, each `y(t) = Re(A_h e^{i h angle})`) and as RMS.
#[derive(Clone, Debug, PartialEq)]
pub struct CoupledSteady {
    /// The 12-coordinate harmonic balance.
    pub solution: PeriodicSolution<COUPLED_DOF>,
    /// Compressor sensor acceleration [m/s^2].
    pub sensor: Vec<Amplitude<3>>,
    /// Shell motion `q_s` at B [m, rad].
    pub shell_motion: Vec<Amplitude<6>>,
    /// Shell sensor acceleration [m/s^2].
    pub shell_sensor: Vec<Amplitude<3>>,
    /// Force [N] and moment about B's rest position [N m] into the cabinet,
    /// `K_g q_s + C_g q_s'`.
    pub cabinet: Vec<Amplitude<6>>,
    /// Force and moment of the springs on the shell at B, `f_B`.
    pub base: Vec<Amplitude<6>>,
    /// Their RMS over whole periods.
    pub rms: CoupledRms,
}

/// RMS values of the coupled periodic steady state (the FMU's `rms.*` and
/// `rms.cabinet.*` once settled).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CoupledRms {
    /// Compressor sensor acceleration per axis [m/s^2].
    pub sensor: [f64; 3],
    /// Eq. 17 objective of the compressor sensor [m/s^2].
    pub objective: f64,
    /// Shell sensor acceleration per axis [m/s^2].
    pub shell_sensor: [f64; 3],
    /// Cabinet force per axis [N].
    pub cabinet_force: [f64; 3],
    /// Cabinet moment about B's rest position per axis [N m].
    pub cabinet_moment: [f64; 3],
    /// `sqrt` of the sum of the squared cabinet force RMS (`rms.cabinet.F`) [N].
    pub cabinet_force_total: f64,
    /// Spring force on the shell per axis [N].
    pub base_force: [f64; 3],
    /// Spring moment on the shell about B per axis [N m].
    pub base_moment: [f64; 3],
}

impl CoupledSteady {
    /// Solves the coupled harmonic balance at speed `omega` [rad/s].
    pub fn solve(coupled: &Coupled, omega: f64) -> Result<CoupledSteady, ModelError> {
        let solution = PeriodicSolution::solve(coupled, omega)?;
        let h = &solution.harmonics;
        let shell_velocity_free = SMatrix::<f64, 6, COUPLED_DOF>::zeros();
        let shell_rows = SMatrix::<f64, 6, COUPLED_DOF>::from_fn(|i, j| f64::from(j == i + 6));
        let sensor: Vec<_> = h
            .iter()
            .map(|x| x.acceleration(&coupled.sensor_map))
            .collect();
        let shell_motion: Vec<_> = h
            .iter()
            .map(|x| x.output(&shell_rows, &shell_velocity_free))
            .collect();
        let shell_sensor: Vec<_> = h
            .iter()
            .map(|x| x.acceleration(&coupled.shell_sensor_map))
            .collect();
        let cabinet: Vec<_> = h
            .iter()
            .map(|x| x.output(&coupled.cabinet_stiffness, &coupled.cabinet_damping))
            .collect();
        let base: Vec<_> = h
            .iter()
            .map(|x| x.output(&coupled.base_stiffness, &coupled.base_damping))
            .collect();
        let sensor_rms = rms_of(&sensor);
        let cabinet_rms = rms_of(&cabinet);
        let base_rms = rms_of(&base);
        let [fx, fy, fz, mx, my, mz] = cabinet_rms;
        let rms = CoupledRms {
            sensor: sensor_rms,
            objective: sensor_rms.iter().map(|r| r * r).sum::<f64>().sqrt(),
            shell_sensor: rms_of(&shell_sensor),
            cabinet_force: [fx, fy, fz],
            cabinet_moment: [mx, my, mz],
            cabinet_force_total: (fx * fx + fy * fy + fz * fz).sqrt(),
            base_force: [base_rms[0], base_rms[1], base_rms[2]],
            base_moment: [base_rms[3], base_rms[4], base_rms[5]],
        };
        Ok(CoupledSteady {
            solution,
            sensor,
            shell_motion,
            shell_sensor,
            cabinet,
            base,
            rms,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random complex entry over nine decades, each part zero one time in five.
    fn entry(rng: &mut ChaCha8Rng) -> Complex64 {
        let scale = 10f64.powi(rng.random_range(-4..5));
        let mut part = || {
            if rng.random_bool(0.2) {
                0.0
            } else {
                rng.random_range(-1.0..1.0) * scale
            }
        };
        Complex64::new(part(), part())
    }

    fn same_bits(x: Complex64, y: Complex64) -> bool {
        x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits()
    }

    fn compare_with_nalgebra<const N: usize>(rng: &mut ChaCha8Rng, trial: usize)
    where
        nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
    {
        let mut a = SMatrix::<Complex64, N, N>::from_fn(|_, _| entry(rng));
        match trial % 10 {
            // A zero column, a repeated column, a zero row.
            0 => a
                .column_mut(rng.random_range(0..N))
                .fill(Complex64::new(0.0, 0.0)),
            1 => {
                let (j, k) = (rng.random_range(0..N), rng.random_range(0..N));
                let column = a.column(j).into_owned();
                a.column_mut(k).copy_from(&column);
            }
            2 => a
                .row_mut(rng.random_range(0..N))
                .fill(Complex64::new(0.0, 0.0)),
            _ => {}
        }
        let b = SVector::<Complex64, N>::from_fn(|_, _| entry(rng));
        let expected = a.lu().solve(&b);
        let mut columns: [[Complex64; N]; N] =
            std::array::from_fn(|j| std::array::from_fn(|i| a[(i, j)]));
        let mut x: [Complex64; N] = b.into();
        let got = solve_lu(&mut columns, &mut x).then_some(SVector::from(x));
        match (expected, got) {
            (Some(e), Some(g)) => assert!(
                e.iter().zip(g.iter()).all(|(x, y)| same_bits(*x, *y)),
                "trial {trial}: {e} vs {g}"
            ),
            (None, None) => {}
            (e, g) => panic!("trial {trial}: {e:?} vs {g:?}"),
        }
    }

    /// The in-place LU solve is nalgebra's `lu().solve()` bit for bit, on
    /// random systems of the compressor's and the coupled system's size, with
    /// exact zeros that swap pivots, and singular ones.
    #[test]
    fn solve_lu_is_nalgebras_lu_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for trial in 0..3000 {
            compare_with_nalgebra::<6>(&mut rng, trial);
            compare_with_nalgebra::<12>(&mut rng, trial);
            compare_with_nalgebra::<3>(&mut rng, trial);
        }
    }

    /// Solving group by group is one LU of the whole (up to the sign of
    /// zeros): random systems whose coordinates fall into random groups that
    /// nothing couples, some singular.
    #[test]
    fn uncoupled_groups_solve_as_the_whole() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let (mut split, mut singular) = (0, 0);
        for trial in 0..3000 {
            let labels: [usize; 6] = std::array::from_fn(|_| rng.random_range(0..3));
            let zero_column = trial % 7 == 0;
            let mut a = SMatrix::<Complex64, 6, 6>::from_fn(|i, j| {
                if labels[i] == labels[j] {
                    entry(&mut rng)
                } else {
                    Complex64::new(0.0, 0.0)
                }
            });
            for i in 0..6 {
                if a[(i, i)] == Complex64::new(0.0, 0.0) && !zero_column {
                    a[(i, i)] = Complex64::new(1.0, 0.5);
                }
            }
            if zero_column {
                a.column_mut(rng.random_range(0..6))
                    .fill(Complex64::new(0.0, 0.0));
            }
            let b = SVector::<Complex64, 6>::from_fn(|_, _| entry(&mut rng));
            let real = a.map(|c| c.re);
            let imaginary = a.map(|c| c.im);
            // K = Re A, M = 0, C = Im A at w = 1: the dynamic matrix is A.
            let zero = SMatrix::<f64, 6, 6>::zeros();
            let groups = Groups::of([&zero, &real, &imaginary]);
            split += usize::from(groups.count() > 1);
            let mut work = HarmonicSolve {
                mass: &zero,
                stiffness: &real,
                damping: &imaginary,
                frequencies: [1.0; MAX_HARMONICS],
                loads: [b; MAX_HARMONICS],
                count: 1,
                solutions: [SVector::zeros(); MAX_HARMONICS],
                singular: [false; MAX_HARMONICS],
            };
            groups.all(&mut work);
            let got = (!work.singular[0]).then_some(work.solutions[0]);
            let expected = a.lu().solve(&b);
            match (expected, got) {
                (Some(e), Some(g)) => assert!(
                    e.iter()
                        .zip(g.iter())
                        .all(|(x, y)| x.re == y.re && x.im == y.im),
                    "trial {trial} {labels:?}: {e} vs {g}"
                ),
                (None, None) => singular += 1,
                (e, g) => panic!("trial {trial} {labels:?}: {e:?} vs {g:?}"),
            }
        }
        assert!(
            split > 2000 && singular > 100,
            "{split} split, {singular} singular"
        );
    }
}
