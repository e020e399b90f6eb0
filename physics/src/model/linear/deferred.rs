//! The square integrals of constant-speed steps summed in parts and
//! evaluated once per batch of steps: the same closed form as
//! [`LinearCore::step`]'s, to rounding, at a fraction of its work per step.
//!
//! A step's integral of `y_i^2` is its direct part (the periodic and
//! polynomial terms, a few products per output) plus the transient's
//! `d^T W_i d + 2 Re(z c_i1 d + z^2 c_i2 d)`, whose matrices depend only on
//! the step length and the speed. Summed over steps of one length and speed,
//! that is `tr(W_i S) + 2 Re(c_i1 F_1 + c_i2 F_2)` with the moments
//! `S = sum d d^T`, `F_m = sum z^m d`: the steps add the moments (an outer
//! product), the quadratic forms are evaluated once per batch.

use nalgebra::{Const, DimMin, SMatrix, SVector};

use super::{LinearCore, Square};
use crate::model::error::ModelError;

/// Steps summed in parts before they are evaluated into one integral
/// (bounds the plain sums' rounding: a batch adds at most 64 terms).
const BATCH: u32 = 64;

/// Where a step's square integrals go.
pub(super) enum SquareSink<'a, const N: usize, const Y: usize> {
    /// Nowhere (the step does not count).
    Nowhere,
    /// Written, evaluated in full.
    Now(&'a mut [f64; Y]),
    /// Left in parts for [`LinearCore::add_squares`].
    Parts(&'a mut StepSquares<N, Y>),
}

/// One step's square integrals in parts, as [`LinearCore::step_in_parts`]
/// leaves them: nothing is summed until [`LinearCore::add_squares`] takes
/// them (a step the caller refuses adds nothing).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSquares<const N: usize, const Y: usize> {
    /// The terms computed at once, per output.
    direct: [f64; Y],
    /// The transient's share, when the transient is not zero.
    transient: Option<Transient<N>>,
}

/// A step's transient and the terms its quadratic forms are taken with.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Transient<const N: usize> {
    /// The propagator's (quantized) step length [s].
    h: f64,
    /// The periodic solution's speed [rad/s].
    omega: f64,
    /// `d = x - x_p - alpha` at the step's start.
    d: SVector<f64, N>,
    /// `[Re z, Im z, Re z^2, Im z^2]`, `z = e^{i angle}` at the step's start.
    harmonics: [f64; 4],
}

impl<const N: usize, const Y: usize> StepSquares<N, Y> {
    /// No integral (a step that does not count).
    pub fn none() -> StepSquares<N, Y> {
        StepSquares::direct([0.0; Y])
    }

    /// Whether every part is finite.
    pub fn is_finite(&self) -> bool {
        self.direct.iter().all(|v| v.is_finite())
            && self
                .transient
                .as_ref()
                .is_none_or(|t| t.d.iter().all(|v| v.is_finite()))
    }

    /// Integrals computed in full.
    pub fn direct(values: [f64; Y]) -> StepSquares<N, Y> {
        StepSquares {
            direct: values,
            transient: None,
        }
    }
}

/// The moments of the transients of steps of one length at one speed.
#[derive(Clone, Debug)]
struct Moments<const N: usize> {
    h: f64,
    omega: f64,
    /// `S = sum d d^T`.
    second: Square<N>,
    /// `[sum Re(z) d, sum Im(z) d, sum Re(z^2) d, sum Im(z^2) d]`.
    first: SMatrix<f64, N, 4>,
}

/// Square integrals of steps not yet evaluated, and evaluated ones not yet
/// taken by the caller.
#[derive(Clone, Debug)]
pub(super) struct PendingSquares<const N: usize, const Y: usize> {
    /// Steps summed.
    steps: u32,
    /// Their direct terms.
    direct: [f64; Y],
    /// Their transients' moments.
    moments: Option<Box<Moments<N>>>,
    /// Evaluated batches not yet taken.
    settled: Option<[f64; Y]>,
}

impl<const N: usize, const Y: usize> PendingSquares<N, Y> {
    /// Nothing pending.
    pub(super) fn empty() -> PendingSquares<N, Y> {
        PendingSquares {
            steps: 0,
            direct: [0.0; Y],
            moments: None,
            settled: None,
        }
    }
}

impl<const N: usize, const U: usize, const Y: usize> LinearCore<N, U, Y>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The constant-speed step `p`'s square integrals from `angle` with
    /// `x - x_p` = `transient` and the input `input`, in parts: the terms of
    /// [`LinearCore::step`]'s closed form but the transient's quadratic forms,
    /// and the transient they are taken of.
    #[inline(never)]
    pub(super) fn constant_square_parts(
        &mut self,
        p: usize,
        angle: f64,
        transient: &SVector<f64, N>,
        input: Option<&super::InputRamp<U>>,
        parts: &mut StepSquares<N, Y>,
    ) -> Result<(), ModelError> {
        let h = self.propagators[p].h;
        let square = self.periodic_square(p)?;
        let Some(periodic) = self.periodic.as_ref() else {
            unreachable!("periodic_square makes a periodic solution");
        };
        let square = &periodic.squares[square];
        let (sin, cos) = self.sin_cos(angle);
        let z = num_complex::Complex64::new(cos, sin);
        let z2 = z * z;
        let z3 = z2 * z;
        let z4 = z2 * z2;
        let polynomial = self.particular_solution(input);
        let d = match &polynomial {
            Some((alpha, _, _)) => transient - alpha,
            None => *transient,
        };
        let moving = d.as_slice().iter().any(|x| *x != 0.0);
        if moving && self.propagators[p].gramians.is_none() {
            let sys = &self.sys;
            self.propagators[p].gramians = Some(super::boxed_out_of_line(|| {
                super::transient_gramians(sys, h)
            }));
        }
        let propagator = &self.propagators[p];
        // `H Psi_j d`: the transient's products with the polynomial part.
        let moment_d = match (&polynomial, &propagator.ramp) {
            // (Indexed, not `moments.map`: that copies both matrices.)
            (Some(_), Some(maps)) => [
                super::mat_vec(&maps.moments[0], &d),
                super::mat_vec(&maps.moments[1], &d),
            ],
            _ => [SVector::zeros(); 2],
        };
        for (axis, total) in parts.direct.iter_mut().enumerate() {
            let mut value = square.periodic_part(axis, z, z2, z3, z4);
            if let (Some((_, a, b)), Some(_)) = (&polynomial, &propagator.ramp) {
                let (a, b) = (a[axis], b[axis]);
                // (a + b s)^2, its products with the periodic part and the transient.
                value += h * (a * a + h * (a * b + h * b * b / 3.0));
                let [[e0_1, e0_2], [e1_1, e1_2]] = square.moments;
                let [p1, p2] = periodic.output[axis];
                value +=
                    2.0 * (p1 * z * (e0_1 * a + e1_1 * b) + p2 * z2 * (e0_2 * a + e1_2 * b)).re;
                value += 2.0 * (a * moment_d[0][axis] + b * moment_d[1][axis]);
            }
            *total = value;
        }
        parts.transient = moving.then_some(Transient {
            h,
            omega: periodic.omega,
            d,
            harmonics: [z.re, z.im, z2.re, z2.im],
        });
        Ok(())
    }

    /// Sums one step's integrals in parts (from [`LinearCore::step_in_parts`]
    /// or [`StepSquares::direct`]); every [`BATCH`] steps, and whenever the
    /// step length or the speed of the transients changes, the sums are
    /// evaluated for [`LinearCore::take_settled_squares`].
    #[inline]
    pub fn add_squares(&mut self, parts: &StepSquares<N, Y>) {
        if let Some(t) = &parts.transient {
            let same = self
                .pending
                .moments
                .as_ref()
                .is_none_or(|m| m.h == t.h && m.omega == t.omega);
            if !same {
                self.settle_squares();
            }
            let moments = self.pending.moments.get_or_insert_with(|| {
                Box::new(Moments {
                    h: t.h,
                    omega: t.omega,
                    second: Square::<N>::zeros(),
                    first: SMatrix::zeros(),
                })
            });
            // Column by column over slices: the loops vectorise.
            let d = t.d.as_slice();
            let second = moments.second.as_mut_slice();
            for (column, dj) in second.chunks_exact_mut(N).zip(d) {
                for (s, di) in column.iter_mut().zip(d) {
                    *s += di * dj;
                }
            }
            let first = moments.first.as_mut_slice();
            for (column, zk) in first.chunks_exact_mut(N).zip(&t.harmonics) {
                for (f, di) in column.iter_mut().zip(d) {
                    *f += di * zk;
                }
            }
        }
        for (sum, value) in self.pending.direct.iter_mut().zip(&parts.direct) {
            *sum += value;
        }
        self.pending.steps += 1;
        if self.pending.steps >= BATCH {
            self.settle_squares();
        }
    }

    /// The pending steps' integrals evaluated, each non-negative (an
    /// integral of a square: only rounding can make it negative).
    fn evaluate_pending(&self) -> [f64; Y] {
        let pending = &self.pending;
        let mut total = pending.direct;
        if let Some(m) = &pending.moments {
            let gramians = self
                .propagators
                .iter()
                .rfind(|p| p.h == m.h)
                .and_then(|p| p.gramians.as_ref());
            let square = self
                .periodic
                .as_ref()
                .filter(|periodic| periodic.omega == m.omega)
                .and_then(|periodic| periodic.squares.iter().find(|sq| sq.h == m.h));
            let (Some(g), Some(square)) = (gramians, square) else {
                unreachable!("the pending moments' terms are kept until they are evaluated");
            };
            for (axis, value) in total.iter_mut().enumerate() {
                *value += g.w[axis].dot(&m.second);
                let [(c1, s1), (c2, s2)] = &square.cross[axis];
                *value += 2.0
                    * (c1.dot(&m.first.column(0).transpose())
                        - s1.dot(&m.first.column(1).transpose())
                        + c2.dot(&m.first.column(2).transpose())
                        - s2.dot(&m.first.column(3).transpose()));
            }
        }
        total.map(|v| v.max(0.0))
    }

    /// Evaluates the pending steps' integrals for
    /// [`LinearCore::take_settled_squares`]; nothing is pending afterwards.
    pub fn settle_squares(&mut self) {
        if self.pending.steps == 0 {
            return;
        }
        let batch = self.evaluate_pending();
        let settled = self.pending.settled.get_or_insert([0.0; Y]);
        for (sum, value) in settled.iter_mut().zip(&batch) {
            *sum += value;
        }
        self.pending.steps = 0;
        self.pending.direct = [0.0; Y];
        self.pending.moments = None;
    }

    /// The integrals evaluated since the last call, if any.
    #[inline]
    pub fn take_settled_squares(&mut self) -> Option<[f64; Y]> {
        self.pending.settled.take()
    }

    /// Everything summed and not yet taken, evaluated (nothing changes).
    pub fn unsettled_squares(&self) -> [f64; Y] {
        let mut total = self.pending.settled.unwrap_or([0.0; Y]);
        if self.pending.steps > 0 {
            for (sum, value) in total.iter_mut().zip(&self.evaluate_pending()) {
                *sum += value;
            }
        }
        total
    }

    /// Drops everything summed and not taken (the integrals restart).
    pub fn discard_squares(&mut self) {
        self.pending = PendingSquares::empty();
    }
}
