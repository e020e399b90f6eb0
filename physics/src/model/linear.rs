//! The exact integration core shared by every body of the model
//! (docs/model.md §8.3, §11): the linear system
//!
//! `x' = A x + B_F F(angle, w, alpha) + B_u u(s)`,
//! square-integrated outputs `y = H x + D_F F + D_u u`,
//!
//! with `F` the crank force (docs/model.md §6), absent for the shell alone,
//! and `u(s) = u0 + u1 s` an input that is a polynomial of degree one in the
//! time `s` since the step's start (the shell motion for the compressor, the
//! load for the shell; none for the coupled system).
//!
//! The state advances with its exact transition matrix `Phi(h) = exp(A h)`:
//!
//! * **constant speed** (alpha = 0):
//!   `x(t) = x_p(t) + Phi (x(t_n) - x_p(t_n)) + G_0 u0 + G_1 u1` with `x_p` the
//!   exact periodic solution and
//!   `G_j = int_0^h e^{A (h - s)} s^j ds B_u` (one block exponential). Exact
//!   up to rounding, for any h.
//! * **varying speed**: `x_{n+1} = Phi x_n + sum_k G_k F(t_n + s_k) + G_0 u(t_n) + G_1 u1`
//!   with `G_k = w_k exp(A (h - s_k)) B_F`, 5-point Gauss-Legendre nodes `s_k`
//!   (the input's part is exact). The step is split into substeps with
//!   `Omega h_sub <= 1`, where Omega is the highest force frequency plus the
//!   highest natural frequency [rad/s]; the quadrature's relative error per
//!   substep is then below `(5!)^4 / (11 (10!)^3) (Omega h)^10 < 4e-13`.
//!
//! Transition matrices are cached per step length, rounded to 40 mantissa
//! bits so that steps differing only by rounding share them; the transient
//! then moves by a step that differs from `h` by at most 5e-13 relative.
//!
//! The integral of `y_i^2` over a step (for time-average RMS):
//!
//! * **constant speed**: in closed form. The input's exact particular solution
//!   is `x_u(s) = alpha + beta s` (`A beta = -B_u u1`, `A alpha = beta - B_u u0`;
//!   A is invertible because K is positive definite), so with the transient
//!   `d = x - x_p - alpha`,
//!   `y_i = h_i^T e^{As} d + Re(sum_m P_im e^{i m angle(s)}) + a_i + b_i s`.
//!   The transient's square is a Gramian `d^T W_i d` (Van Loan's block
//!   exponential, then doubling); its cross terms with the periodic part are
//!   `Re(P_im e^{i m angle_0} h_i^T R_m d)` with
//!   `R_m = (A + i m w)^-1 (e^{i m w h} Phi - I)`; with the polynomial part
//!   `h_i^T (a_i Psi_0 + b_i Psi_1) d`, `Psi_j = int_0^h s^j e^{As} ds`; the
//!   periodic and polynomial parts integrate as trigonometric moments.
//! * **varying speed**: 5-point Gauss-Legendre over each substep, with the
//!   state at each node from the same quadrature over [0, s_k]; `y^2` has at
//!   most twice the substep's phase `Omega h_sub <= 1`, so the relative error
//!   is below `(5!)^4 / (11 (10!)^3) 2^10 < 4e-10`.
//!
//! Without an input (`None`), each path performs exactly the arithmetic of
//! the system without an input port: results are bit for bit the same.

// Matrix products take their matrices by reference on purpose: a product by
// value copies the whole matrix into nalgebra's out-of-line multiplication
// (the coupled step ran twice as slow that way).
#![allow(clippy::op_ref)]

mod deferred;

pub use deferred::StepSquares;
use deferred::{PendingSquares, SquareSink};

use std::cell::Cell;
use std::f64::consts::TAU;

use nalgebra::{Const, DMatrix, DimMin, SMatrix, SVector, Vector2, Vector4};
use num_complex::Complex64;

use crate::model::error::ModelError;
use crate::model::excitation::Excitation;

/// Gauss-Legendre nodes on [-1, 1] and weights, 5 points.
const GAUSS_NODES: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683,
    0.0,
    0.538_469_310_105_683,
    0.906_179_845_938_664,
];
const GAUSS_WEIGHTS: [f64; 5] = [
    0.236_926_885_056_189,
    0.478_628_670_499_366,
    0.568_888_888_888_889,
    0.478_628_670_499_366,
    0.236_926_885_056_189,
];

/// Most substeps one varying-speed step may take.
const MAX_SUBSTEPS: f64 = 1e7;

/// Largest `Omega h` per substep on the varying-speed path.
const MAX_PHASE_PER_SUBSTEP: f64 = 1.0;

/// Highest force harmonic the constant-speed path represents.
pub const MAX_ORDER: u32 = 2;

/// Most steps on the periodic solution that rotate the crank's sine and
/// cosine before exact ones are taken again: each rotation rounds by an ulp
/// or two, so 32 keep them within 1e-14 of exact.
const ROTATIONS: u32 = 32;

/// A step's crank turn [rad] beyond which its sine and cosine come from the
/// wrapped angle rather than a rotation: where the turn's ulp (5.7e-14 rad
/// at 256 rad) would begin to part angle and rotation.
const LONG_TURN: f64 = 256.0;

/// How many step lengths keep their transition matrices.
const PROPAGATOR_CACHE: usize = 4;

/// Transient terms smaller than this share of a step's integral are below
/// its rounding and skipped (on the periodic steady state the transient is
/// an ulp-sized rounding residue).
const NEGLIGIBLE_SHARE: f64 = 1e-15;

type Square<const N: usize> = SMatrix<f64, N, N>;
type Row<const N: usize> = SMatrix<f64, 1, N>;

/// An input over one step, `u(s) = value + rate s` (s the time since the step's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputRamp<const U: usize> {
    /// `u` at the step's start.
    pub value: SVector<f64, U>,
    /// `du/ds`, constant over the step.
    pub rate: SVector<f64, U>,
}

/// The crank speed over one step, `omega + alpha s + jerk s^2 / 2` [rad/s]
/// (s the time since the step's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLaw {
    /// Speed at the step's start [rad/s].
    pub omega: f64,
    /// Acceleration at the step's start [rad/s^2].
    pub alpha: f64,
    /// Rate of the acceleration over the step [rad/s^3].
    pub jerk: f64,
}

impl SpeedLaw {
    /// A speed `omega` growing at `alpha`.
    #[inline]
    pub fn ramp(omega: f64, alpha: f64) -> SpeedLaw {
        SpeedLaw {
            omega,
            alpha,
            jerk: 0.0,
        }
    }

    /// The angle turned, the speed and the acceleration at `s`.
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64, f64) {
        let (w, a, j) = (self.omega, self.alpha, self.jerk);
        (
            s * (w + s * (0.5 * a + s * j / 6.0)),
            w + s * (a + 0.5 * j * s),
            a + j * s,
        )
    }

    /// The law from `s` on.
    #[inline]
    pub fn after(&self, s: f64) -> SpeedLaw {
        let (_, omega, alpha) = self.at(s);
        SpeedLaw {
            omega,
            alpha,
            jerk: self.jerk,
        }
    }

    /// Whether the speed is constant.
    #[inline]
    pub fn is_constant(&self) -> bool {
        self.alpha == 0.0 && self.jerk == 0.0
    }

    /// The largest |speed| over a step of `h`.
    fn fastest(&self, h: f64) -> f64 {
        let mut fastest = self.omega.abs().max(self.at(h).1.abs());
        if self.jerk != 0.0 {
            let turn = -self.alpha / self.jerk;
            if turn > 0.0 && turn < h {
                fastest = fastest.max(self.at(turn).1.abs());
            }
        }
        fastest
    }
}

/// The matrices of `x' = A x + B_F F + B_u u`, `y = H x + D_F F + D_u u`.
#[derive(Clone, Debug)]
pub struct LinearSystem<const N: usize, const U: usize, const Y: usize> {
    /// `A`.
    pub system: Square<N>,
    /// `B_F`: state rate per unit crank force `(F_x, F_y)`.
    pub force_input: SMatrix<f64, N, 2>,
    /// `B_u`: state rate per unit input.
    pub input: SMatrix<f64, N, U>,
    /// The crank force law, `None` when nothing drives the system but `u`.
    pub excitation: Option<Excitation>,
    /// Highest natural frequency [rad/s] (sets the varying-speed substeps).
    pub highest_natural: f64,
    /// `H`: square-integrated outputs per unit state.
    pub output_state: SMatrix<f64, Y, N>,
    /// `D_F`: those outputs per unit crank force.
    pub output_force: SMatrix<f64, Y, 2>,
    /// `D_u`: those outputs per unit input.
    pub output_input: SMatrix<f64, Y, U>,
}

/// The periodic response at one speed against `[cos a, sin a, cos 2a, sin 2a]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicCoefficients<const N: usize, const Y: usize> {
    /// Of the state `x_p`.
    pub state: SMatrix<f64, N, 4>,
    /// Of the square-integrated outputs `y_p`.
    pub output: SMatrix<f64, Y, 4>,
}

/// A solver of the periodic response at a speed [rad/s], when the system's
/// owner has its own (the generic one inverts `i m w - A`).
pub type PeriodicSolver<'a, const N: usize, const Y: usize> =
    &'a dyn Fn(f64) -> Result<PeriodicCoefficients<N, Y>, ModelError>;

/// Transition matrices for one step length.
#[derive(Clone, Debug)]
struct Propagator<const N: usize, const U: usize, const Y: usize> {
    h: f64,
    transition: Square<N>,
    /// `transition * 0`: the transient's share when the state is exactly on
    /// the periodic solution (the signs of its zeros are the product's).
    zero_response: SVector<f64, N>,
    /// Crank-force input matrices at the Gauss nodes, weights and h/2 included.
    gauss: [SMatrix<f64, N, 2>; 5],
    /// The input's exact response, when an input was given.
    ramp: Option<Box<RampMatrices<N, U, Y>>>,
    /// Transient square integrals per output, when needed.
    gramians: Option<Box<Gramians<N, Y>>>,
    /// States at the Gauss nodes of the step, when needed.
    nodes: Option<Box<NodeMatrices<N, U>>>,
}

/// The input's share of one step.
#[derive(Clone, Debug)]
struct RampMatrices<const N: usize, const U: usize, const Y: usize> {
    /// `G_0 = int_0^h e^{A(h-s)} ds B_u`.
    value: SMatrix<f64, N, U>,
    /// `G_1 = int_0^h e^{A(h-s)} s ds B_u`.
    rate: SMatrix<f64, N, U>,
    /// `H Psi_0` and `H Psi_1`, `Psi_j = int_0^h s^j e^{As} ds`.
    moments: [SMatrix<f64, Y, N>; 2],
}

/// The state at Gauss node `k` of a step from `x`:
/// `transition[k] x + sum_j gauss[k][j] F(u_kj) + ramp[k] (u0, u1)`.
#[derive(Clone, Debug)]
struct NodeMatrices<const N: usize, const U: usize> {
    transition: [Square<N>; 5],
    gauss: [[SMatrix<f64, N, 2>; 5]; 5],
    ramp: [(SMatrix<f64, N, U>, SMatrix<f64, N, U>); 5],
}

/// `W_i = int_0^h e^{A^T s} h_i h_i^T e^{A s} ds` per output.
#[derive(Clone, Debug)]
struct Gramians<const N: usize, const Y: usize> {
    w: [Square<N>; Y],
    /// Frobenius norms of `W_i`, to bound the transient's share.
    norms: [f64; Y],
}

/// Closed-form square-integral terms for one step length at one speed.
#[derive(Clone, Debug)]
struct PeriodicSquare<const N: usize, const Y: usize> {
    h: f64,
    /// The periodic part's square integral from the start angle a0 is
    /// `c0 + Re(c[0] e^{-i a0} + c[1] e^{2 i a0} + c[2] e^{3 i a0} + c[3] e^{4 i a0})`:
    /// `c0` and `c` per output.
    periodic_terms: [(f64, [Complex64; 4]); Y],
    /// Real and imaginary parts of `P_im h_i^T R_m` per output and harmonic.
    cross: [[(Row<N>, Row<N>); 2]; Y],
    /// Sum over the harmonics of the 2-norms of those rows, per output.
    cross_norms: [f64; Y],
    /// `int_0^h s^j e^{i m w s} ds` for j = 0, 1 and m = 1, 2.
    moments: [[Complex64; 2]; 2],
}

impl<const N: usize, const Y: usize> PeriodicSquare<N, Y> {
    /// The periodic part's square integral of output `axis` over the step
    /// from the angle `a0`, given `z = e^{i a0}` and its powers.
    #[inline(always)]
    fn periodic_part(
        &self,
        axis: usize,
        z: Complex64,
        z2: Complex64,
        z3: Complex64,
        z4: Complex64,
    ) -> f64 {
        let (constant, [c1, c2, c3, c4]) = self.periodic_terms[axis];
        // Re(c1 conj(z) + c2 z^2 + c3 z^3 + c4 z^4), the real parts alone.
        constant
            + (c1.re * z.re + c1.im * z.im)
            + (c2.re * z2.re - c2.im * z2.im)
            + (c3.re * z3.re - c3.im * z3.im)
            + (c4.re * z4.re - c4.im * z4.im)
    }
}

/// The periodic solution at one speed: `x_p = C [cos a, sin a, cos 2a, sin 2a]`.
#[derive(Clone, Debug)]
struct Periodic<const N: usize, const Y: usize> {
    omega: f64,
    coefficients: SMatrix<f64, N, 4>,
    /// `x_p` at the angle of the last step's end, reused as the next start.
    last: Option<(f64, SVector<f64, N>)>,
    /// Periodic output `Re(sum_m P_im e^{i m angle})`: `P_im`.
    output: [[Complex64; 2]; Y],
    /// Square-integral terms per step length.
    squares: Vec<PeriodicSquare<N, Y>>,
}

impl<const N: usize, const Y: usize> Periodic<N, Y> {
    fn state(&self, sin: f64, cos: f64) -> SVector<f64, N> {
        let harmonics = Vector4::new(cos, sin, cos * cos - sin * sin, 2.0 * sin * cos);
        mat_vec(&self.coefficients, &harmonics)
    }

    fn state_at(&self, angle: f64) -> SVector<f64, N> {
        match self.last {
            Some((cached, x)) if cached == angle => x,
            _ => {
                let (sin, cos) = angle.sin_cos();
                self.state(sin, cos)
            }
        }
    }
}

/// Advances the state of one [`LinearSystem`] exactly; caches transition
/// matrices per step length and the periodic solution per speed.
#[derive(Clone, Debug)]
pub struct LinearCore<const N: usize, const U: usize, const Y: usize> {
    sys: LinearSystem<N, U, Y>,
    /// `(alpha per u0, alpha per u1, beta per u1)` of the input's particular solution.
    particular: Option<Box<[SMatrix<f64, N, U>; 3]>>,
    /// The particular solution's outputs `a = H alpha + D_u u0` per u0 and
    /// per u1, `b = H beta + D_u u1` per u1, each one product.
    particular_outputs: Option<Box<[SMatrix<f64, Y, U>; 3]>>,
    /// Square integrals summed in parts, not yet evaluated (see
    /// [`LinearCore::step_in_parts`]).
    pending: PendingSquares<N, Y>,
    propagators: Vec<Propagator<N, U, Y>>,
    periodic: Option<Periodic<N, Y>>,
    /// `(angle, sin, cos)` of the last step's end, for the outputs.
    trig: Cell<(f64, f64, f64)>,
    /// Steps on the periodic solution whose end's sine and cosine came from
    /// rotating the start's by the step's angle since the last exact ones.
    rotated: u32,
    /// `(omega h, sin, cos)` of the last step angle rotated by.
    rotation: (f64, f64, f64),
}

impl<const N: usize, const U: usize, const Y: usize> LinearCore<N, U, Y>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// Prepares the integration of `sys`.
    pub fn new(sys: LinearSystem<N, U, Y>) -> Result<LinearCore<N, U, Y>, ModelError> {
        let particular = if U == 0 {
            None
        } else {
            let lu = sys.system.lu();
            let singular =
                || ModelError::Inconsistent("the system matrix A is singular".to_string());
            let per_value = -lu.solve(&sys.input).ok_or_else(singular)?;
            let beta = per_value;
            let per_rate = lu.solve(&beta).ok_or_else(singular)?;
            Some(Box::new([per_value, per_rate, beta]))
        };
        let particular_outputs = particular.as_ref().map(|part| {
            let (h, d) = (&sys.output_state, &sys.output_input);
            Box::new([h * part[0] + d, h * part[1], h * part[2] + d])
        });
        Ok(LinearCore {
            sys,
            particular,
            particular_outputs,
            pending: PendingSquares::empty(),
            propagators: Vec::new(),
            periodic: None,
            trig: Cell::new((0.0, 0.0, 1.0)),
            rotated: 0,
            rotation: (0.0, 0.0, 1.0),
        })
    }

    /// The system being integrated.
    pub fn system(&self) -> &LinearSystem<N, U, Y> {
        &self.sys
    }

    /// `(sin, cos)` of `angle`, reusing the last step's end when it matches.
    pub fn sin_cos(&self, angle: f64) -> (f64, f64) {
        let (cached, sin, cos) = self.trig.get();
        if cached == angle {
            (sin, cos)
        } else {
            angle.sin_cos()
        }
    }

    /// The periodic state at speed `omega` and crank angle `angle`.
    pub fn periodic_state(
        &mut self,
        omega: f64,
        angle: f64,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<SVector<f64, N>, ModelError> {
        self.periodic_at(omega, solver)?;
        let Some(periodic) = self.periodic.as_ref() else {
            unreachable!("periodic_at stores the solution it returns Ok for");
        };
        let (sin, cos) = angle.sin_cos();
        Ok(periodic.state(sin, cos))
    }

    /// The periodic state at the crank angle `angle` of the solution at
    /// `omega` the last steps used (`None` when there is none at `omega`):
    /// the bits [`LinearCore::step`] gives a state that starts on it.
    pub fn periodic_state_at(&self, omega: f64, angle: f64) -> Option<SVector<f64, N>> {
        let periodic = self.periodic.as_ref().filter(|p| p.omega == omega)?;
        let (sin, cos) = self.sin_cos(angle);
        Some(periodic.state(sin, cos))
    }

    /// The square-integrated outputs `rows` of the periodic solution at
    /// `omega` at the crank angle `angle`, from their own coefficients, into
    /// `out` (false when there is no solution at `omega`): what
    /// `H x_p + D_F F` gives, to rounding.
    #[inline]
    pub fn periodic_output_at(
        &self,
        omega: f64,
        angle: f64,
        rows: std::ops::Range<usize>,
        out: &mut [f64],
    ) -> bool {
        let Some(periodic) = self.periodic.as_ref().filter(|p| p.omega == omega) else {
            return false;
        };
        let (sin, cos) = self.sin_cos(angle);
        let (cos2, sin2) = (cos * cos - sin * sin, 2.0 * sin * cos);
        // Re(P1 e^{i a} + P2 e^{2 i a}) with P = c - i s for the coefficients
        // c, s of cos and sin.
        for (slot, k) in out.iter_mut().zip(rows) {
            let [p1, p2] = periodic.output[k];
            *slot = p1.re * cos - p1.im * sin + p2.re * cos2 - p2.im * sin2;
        }
        true
    }

    /// Advances a state that lies exactly on the periodic solution at
    /// `omega` by `h` [s] at that constant speed, with no input: the state
    /// stays on it, so only the crank `angle` moves (the state at the end is
    /// [`LinearCore::periodic_state_at`] the new angle, the bits a full
    /// [`LinearCore::step`] gives), and `integral`, when given, receives the
    /// square integrals of the outputs over the step (its periodic part: the
    /// transient is zero).
    pub fn step_on_periodic(
        &mut self,
        angle: &mut f64,
        h: f64,
        omega: f64,
        integral: Option<&mut [f64; Y]>,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        if !(h > 0.0 && h.is_finite() && omega.is_finite()) || self.sys.excitation.is_none() {
            return Err(ModelError::InvalidRequest(format!(
                "a step of {h} s on the periodic solution at {omega} rad/s needs a positive step, \
                 a finite speed and a crank"
            )));
        }
        self.periodic_at(omega, solver)?;
        let propagator = self.propagator(h, false);
        let next_angle = wrap_angle(*angle + omega * h);
        if let Some(out) = integral {
            // The transient is zero: the closed form's periodic part alone,
            // as `constant_square_integral` sums it.
            let square = self.periodic_square(propagator)?;
            let (sin, cos) = self.sin_cos(*angle);
            let Some(periodic) = self.periodic.as_ref() else {
                unreachable!("periodic_square makes a periodic solution");
            };
            let square = &periodic.squares[square];
            let z = Complex64::new(cos, sin);
            let z2 = z * z;
            let (z3, z4) = (z2 * z, z2 * z2);
            for (axis, total) in out.iter_mut().enumerate() {
                // The integral of a square: only rounding can make it negative.
                *total = square.periodic_part(axis, z, z2, z3, z4).max(0.0);
            }
        }
        let (sin, cos) = self.sin_cos_after(*angle, omega * h, next_angle);
        if let Some(periodic) = self.periodic.as_mut() {
            periodic.last = None;
        }
        self.trig.set((next_angle, sin, cos));
        *angle = next_angle;
        Ok(())
    }

    /// The sine and cosine of `next`, the angle `start + turn` wrapped (from
    /// `next` itself for a turn beyond [`LONG_TURN`]): the
    /// start's (when they are the cached ones) rotated by `turn`, exact ones
    /// every [`ROTATIONS`] steps, so that the rotations' rounding never
    /// gathers beyond a few dozen ulps.
    #[inline]
    fn sin_cos_after(&mut self, start: f64, turn: f64, next: f64) -> (f64, f64) {
        let (cached, s0, c0) = self.trig.get();
        // A long step's wrapped angle is off by the rounding of `turn` (an
        // ulp of 3.6e-12 rad at 3e4 rad): its sine and cosine are then taken
        // from the wrapped angle itself, so that the three stay consistent
        // (an FMU state checks them to 1e-12).
        if cached != start || self.rotated >= ROTATIONS || turn.abs() > LONG_TURN {
            self.rotated = 0;
            return next.sin_cos();
        }
        if self.rotation.0 != turn {
            let (s, c) = turn.sin_cos();
            self.rotation = (turn, s, c);
        }
        let (_, s, c) = self.rotation;
        self.rotated += 1;
        (s0 * c + c0 * s, c0 * c - s0 * s)
    }

    /// The crank's trigonometric state: the last step's end angle, its sine
    /// and cosine, and the rotations since exact ones (what an FMU state
    /// keeps, so that a restored run continues bit for bit).
    pub fn trig_state(&self) -> (f64, f64, f64, u32) {
        let (angle, sin, cos) = self.trig.get();
        (angle, sin, cos, self.rotated)
    }

    /// Takes a trigonometric state from [`LinearCore::trig_state`]; the sine
    /// and cosine must be those of the angle to rounding (checked).
    pub fn restore_trig(
        &mut self,
        (angle, sin, cos, rotated): (f64, f64, f64, u32),
    ) -> Result<(), ModelError> {
        let (s, c) = angle.sin_cos();
        let close = (sin - s).abs() <= 1e-12 && (cos - c).abs() <= 1e-12;
        if !(close && rotated <= ROTATIONS) {
            return Err(ModelError::InvalidRequest(format!(
                "the crank's sine {sin} and cosine {cos} are not those of its angle {angle} rad"
            )));
        }
        self.trig.set((angle, sin, cos));
        self.rotated = rotated;
        Ok(())
    }

    /// Advances `x` and the crank `angle` by `h` [s] with the crank speed
    /// `speed` and the input `input` (`None`: no input); adds nothing to, or
    /// writes, `integral` with the square integrals of the outputs over the step.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        x: &mut SVector<f64, N>,
        angle: &mut f64,
        h: f64,
        speed: SpeedLaw,
        input: Option<&InputRamp<U>>,
        integral: Option<&mut [f64; Y]>,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        let sink = match integral {
            Some(out) => SquareSink::Now(out),
            None => SquareSink::Nowhere,
        };
        self.step_into(x, angle, h, speed, input, sink, solver)
    }

    /// [`LinearCore::step`] with the square integrals left in parts: the
    /// step writes into `parts` what [`LinearCore::add_squares`] sums, and
    /// the transient's quadratic forms are evaluated once per batch of steps
    /// (or when read), not per step. The same integrals to rounding.
    #[allow(clippy::too_many_arguments)]
    pub fn step_in_parts(
        &mut self,
        x: &mut SVector<f64, N>,
        angle: &mut f64,
        h: f64,
        speed: SpeedLaw,
        input: Option<&InputRamp<U>>,
        parts: &mut StepSquares<N, Y>,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        self.step_into(x, angle, h, speed, input, SquareSink::Parts(parts), solver)
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn step_into(
        &mut self,
        x: &mut SVector<f64, N>,
        angle: &mut f64,
        h: f64,
        speed: SpeedLaw,
        input: Option<&InputRamp<U>>,
        sink: SquareSink<'_, N, Y>,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(ModelError::InvalidRequest(format!(
                "step size h = {h} s must be positive and finite"
            )));
        }
        let SpeedLaw { omega, alpha, jerk } = speed;
        if !(omega.is_finite() && alpha.is_finite() && jerk.is_finite()) {
            return Err(ModelError::InvalidRequest(format!(
                "crank speed {omega} rad/s, acceleration {alpha} rad/s2 and its rate {jerk} rad/s3 must be finite"
            )));
        }
        if let Some(ramp) = input {
            // `v * 0` is 0 for every finite v and NaN otherwise: one pass
            // without a branch per value; the message then finds the culprit.
            let poisoned = ramp
                .value
                .as_slice()
                .iter()
                .chain(ramp.rate.as_slice())
                .fold(0.0, |acc, v| acc + v * 0.0);
            if poisoned != 0.0 {
                let bad = ramp
                    .value
                    .iter()
                    .chain(ramp.rate.iter())
                    .find(|v| !v.is_finite());
                return Err(ModelError::InvalidRequest(format!(
                    "input value or derivative {} must be finite",
                    bad.copied().unwrap_or(f64::NAN)
                )));
            }
        }
        // At constant speed the exact path needs the periodic solution; at an
        // undamped resonance there is none, and the quadrature path (which
        // integrates the growing response) takes over.
        if self.sys.excitation.is_some()
            && (!speed.is_constant() || self.periodic_at(omega, solver).is_err())
        {
            match sink {
                SquareSink::Nowhere => self.step_varying(x, angle, h, speed, input, None),
                SquareSink::Now(out) => self.step_varying(x, angle, h, speed, input, Some(out)),
                SquareSink::Parts(parts) => {
                    // The quadrature's integral is direct.
                    let mut out = [0.0; Y];
                    self.step_varying(x, angle, h, speed, input, Some(&mut out))?;
                    *parts = StepSquares::direct(out);
                    Ok(())
                }
            }
        } else {
            self.step_constant(x, angle, h, omega, input, sink)
        }
    }

    /// The exact constant-speed step; `periodic_at(omega)` has succeeded or
    /// nothing but the input drives the system.
    fn step_constant(
        &mut self,
        x: &mut SVector<f64, N>,
        angle: &mut f64,
        h: f64,
        omega: f64,
        input: Option<&InputRamp<U>>,
        sink: SquareSink<'_, N, Y>,
    ) -> Result<(), ModelError> {
        let propagator = self.propagator(h, input.is_some());
        let next_angle = wrap_angle(*angle + omega * h);
        let (sin, cos) = next_angle.sin_cos();
        let transient;
        let mut x1;
        if let Some(periodic) = self
            .periodic
            .as_mut()
            .filter(|_| self.sys.excitation.is_some())
        {
            let start = periodic.state_at(*angle);
            let end = periodic.state(sin, cos);
            transient = *x - start;
            let propagator = &self.propagators[propagator];
            // On the periodic solution the transient is exactly +0: its
            // product is known (the same bits, without the product's work).
            x1 = if transient.as_slice().iter().all(|t| t.to_bits() == 0) {
                end + propagator.zero_response
            } else {
                end + mat_vec(&propagator.transition, &transient)
            };
            periodic.last = Some((next_angle, end));
        } else {
            transient = *x;
            x1 = &self.propagators[propagator].transition * transient;
        }
        // (Not `x_p + alpha + beta h + Phi (x - x_p - alpha)`: alpha can
        // dwarf the transient, and the state would lose its last digits.)
        if let (Some(ramp), Some(maps)) = (input, &self.propagators[propagator].ramp) {
            x1 += mat_vec(&maps.value, &ramp.value) + mat_vec(&maps.rate, &ramp.rate);
        }
        match sink {
            SquareSink::Nowhere => {}
            SquareSink::Now(out) => {
                self.constant_square_integral(propagator, *angle, &transient, input, out)?
            }
            SquareSink::Parts(parts) => {
                self.constant_square_parts(propagator, *angle, &transient, input, parts)?
            }
        }
        self.trig.set((next_angle, sin, cos));
        self.rotated = 0;
        *x = x1;
        *angle = next_angle;
        Ok(())
    }

    /// The closed-form integral of the squared outputs over the constant-speed
    /// step `p` from `angle` with `x - x_p` = `transient` and the input `input`,
    /// written into `out` (in place: an array returned through memory is read
    /// back before its stores have landed); unchanged on error.
    #[inline(never)]
    fn constant_square_integral(
        &mut self,
        p: usize,
        angle: f64,
        transient: &SVector<f64, N>,
        input: Option<&InputRamp<U>>,
        out: &mut [f64; Y],
    ) -> Result<(), ModelError> {
        let h = self.propagators[p].h;
        let square = self.periodic_square(p)?;
        let Some(periodic) = self.periodic.as_ref() else {
            unreachable!("periodic_square makes a periodic solution");
        };
        let square = &periodic.squares[square];
        let (sin, cos) = self.sin_cos(angle);
        let z = Complex64::new(cos, sin);
        let z2 = z * z;
        let z3 = z2 * z;
        let z4 = z2 * z2;
        let polynomial = self.particular_solution(input);
        let d = match &polynomial {
            Some((alpha, _, _)) => transient - alpha,
            None => *transient,
        };
        let size = if d.iter().all(|x| *x == 0.0) {
            0.0
        } else {
            d.norm()
        };
        if size > 0.0 && self.propagators[p].gramians.is_none() {
            let sys = &self.sys;
            self.propagators[p].gramians = Some(boxed_out_of_line(|| transient_gramians(sys, h)));
        }
        let propagator = &self.propagators[p];
        for (axis, total) in out.iter_mut().enumerate() {
            let mut value = square.periodic_part(axis, z, z2, z3, z4);
            if let (true, Some(g)) = (size > 0.0, &propagator.gramians) {
                let bound = g.norms[axis] * size * size + 2.0 * square.cross_norms[axis] * size;
                if bound > NEGLIGIBLE_SHARE * value.abs() {
                    value += d.dot(&mat_vec(&g.w[axis], &d));
                    let [(c1, s1), (c2, s2)] = &square.cross[axis];
                    // 2 Re(z (c1 + i s1) d + z^2 (c2 + i s2) d).
                    value += 2.0
                        * (z.re * c1.dot(&d.transpose()) - z.im * s1.dot(&d.transpose())
                            + z2.re * c2.dot(&d.transpose())
                            - z2.im * s2.dot(&d.transpose()));
                }
            }
            if let (Some((_, a, b)), Some(maps)) = (&polynomial, &propagator.ramp) {
                let (a, b) = (a[axis], b[axis]);
                // (a + b s)^2, its products with the periodic part and the transient.
                value += h * (a * a + h * (a * b + h * b * b / 3.0));
                let [[e0_1, e0_2], [e1_1, e1_2]] = square.moments;
                let [p1, p2] = periodic.output[axis];
                value +=
                    2.0 * (p1 * z * (e0_1 * a + e1_1 * b) + p2 * z2 * (e0_2 * a + e1_2 * b)).re;
                value += 2.0
                    * (a * maps.moments[0].row(axis).dot(&d.transpose())
                        + b * maps.moments[1].row(axis).dot(&d.transpose()));
            }
            // The integral of a square: only rounding can make it negative.
            *total = value.max(0.0);
        }
        Ok(())
    }

    /// The input's particular solution `alpha + beta s` over a step and its
    /// square-integrated outputs `a + b s`: `(alpha, a, b)`, when there is an
    /// input (both closed forms of the square integral start from it).
    #[inline(always)]
    fn particular_solution(
        &self,
        input: Option<&InputRamp<U>>,
    ) -> Option<(SVector<f64, N>, SVector<f64, Y>, SVector<f64, Y>)> {
        let (ramp, part, outputs) = match (input, &self.particular, &self.particular_outputs) {
            (Some(ramp), Some(part), Some(outputs)) => (ramp, part, outputs),
            _ => return None,
        };
        let alpha = mat_vec(&part[0], &ramp.value) + mat_vec(&part[1], &ramp.rate);
        let a = mat_vec(&outputs[0], &ramp.value) + mat_vec(&outputs[1], &ramp.rate);
        let b = mat_vec(&outputs[2], &ramp.rate);
        Some((alpha, a, b))
    }

    /// Index of the closed-form terms for propagator `p` at the current speed.
    fn periodic_square(&mut self, p: usize) -> Result<usize, ModelError> {
        let h = self.propagators[p].h;
        match self
            .periodic
            .as_ref()
            .and_then(|periodic| periodic.squares.iter().position(|sq| sq.h == h))
        {
            Some(i) => Ok(i),
            None => self.build_periodic_square(p),
        }
    }

    /// Computes the closed-form terms for propagator `p` at the current
    /// speed: once per step length and speed, out of line.
    #[cold]
    #[inline(never)]
    fn build_periodic_square(&mut self, p: usize) -> Result<usize, ModelError> {
        // The pending squares' terms may be the ones evicted below.
        self.settle_squares();
        let h = self.propagators[p].h;
        if self.periodic.is_none() {
            // Nothing periodic drives the system: a zero periodic part.
            self.periodic = Some(Periodic {
                omega: 0.0,
                coefficients: SMatrix::zeros(),
                last: None,
                output: [[Complex64::new(0.0, 0.0); 2]; Y],
                squares: Vec::new(),
            });
        }
        let Some(periodic) = self.periodic.as_mut() else {
            unreachable!("set above");
        };
        if let Some(i) = periodic.squares.iter().position(|sq| sq.h == h) {
            return Ok(i);
        }
        let omega = periodic.omega;
        let [e1, e2, e3, e4]: [Complex64; 4] =
            std::array::from_fn(|k| segment_exponential(h, (k + 1) as f64 * omega));
        // With a = P1 e^{i a}, b = P2 e^{2 i a}: Re(a)^2 = (|a|^2 + Re(a^2))/2
        // and 2 Re(a) Re(b) = Re(a b) + Re(a conj(b)), integrated term by term.
        let periodic_terms = periodic.output.map(|[p1, p2]| {
            (
                0.5 * (p1.norm_sqr() + p2.norm_sqr()) * h,
                [
                    p1 * p2.conj() * e1.conj(),
                    0.5 * p1 * p1 * e2,
                    p1 * p2 * e3,
                    0.5 * p2 * p2 * e4,
                ],
            )
        });
        let moments = [
            [e1, e2],
            [
                segment_moment(h, omega, e1),
                segment_moment(h, 2.0 * omega, e2),
            ],
        ];
        let zero_row = (Row::<N>::zeros(), Row::<N>::zeros());
        let mut cross = [[zero_row; 2]; Y];
        if self.sys.excitation.is_some() {
            let system = self.sys.system.map(|x| Complex64::new(x, 0.0));
            let transition = self.propagators[p]
                .transition
                .map(|x| Complex64::new(x, 0.0));
            let identity = SMatrix::<Complex64, N, N>::identity();
            let mut resolvent = [SMatrix::<Complex64, N, N>::zeros(); 2];
            for (m, r) in resolvent.iter_mut().enumerate() {
                let w = (m + 1) as f64 * omega;
                let shifted = system + identity * Complex64::new(0.0, w);
                let rhs = transition * Complex64::from_polar(1.0, w * h) - identity;
                *r = shifted.lu().solve(&rhs).ok_or_else(|| {
                    ModelError::InvalidRequest(format!(
                        "harmonic {} at {} Hz coincides with an undamped mode",
                        m + 1,
                        omega / TAU
                    ))
                })?;
            }
            let sensor = self.sys.output_state.map(|x| Complex64::new(x, 0.0));
            cross = std::array::from_fn(|axis| {
                std::array::from_fn(|m| {
                    let row = sensor.row(axis) * resolvent[m] * periodic.output[axis][m];
                    (row.map(|c| c.re), row.map(|c| c.im))
                })
            });
        }
        let cross_norms = cross.map(|rows| {
            rows.iter()
                .map(|(re, im)| (re.norm_squared() + im.norm_squared()).sqrt())
                .sum()
        });
        if periodic.squares.len() == PROPAGATOR_CACHE {
            periodic.squares.remove(0);
        }
        periodic.squares.push(PeriodicSquare {
            h,
            periodic_terms,
            cross,
            cross_norms,
            moments,
        });
        Ok(periodic.squares.len() - 1)
    }

    // Kept out of line: inlined, it crowds the constant-speed step's matrix
    // products out of inlining (a 70 % slower hot path).
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn step_varying(
        &mut self,
        x: &mut SVector<f64, N>,
        angle: &mut f64,
        h: f64,
        speed: SpeedLaw,
        input: Option<&InputRamp<U>>,
        mut integral: Option<&mut [f64; Y]>,
    ) -> Result<(), ModelError> {
        let Some(excitation) = self.sys.excitation else {
            unreachable!("only a crank-driven system takes the varying-speed path");
        };
        let fastest = speed.fastest(h);
        let phase_rate = f64::from(excitation.highest_order()) * fastest + self.sys.highest_natural;
        let substeps = (phase_rate * h / MAX_PHASE_PER_SUBSTEP).ceil().max(1.0);
        if substeps > MAX_SUBSTEPS {
            return Err(ModelError::InvalidRequest(format!(
                "a step of {h} s while the speed changes needs {substeps:e} substeps; \
                 the limit is {MAX_SUBSTEPS:e}: use shorter communication steps"
            )));
        }
        let substeps = substeps as usize;
        let sub = h / substeps as f64;
        let p = self.propagator(sub, input.is_some());
        if integral.is_some() && self.propagators[p].nodes.is_none() {
            let (sys, h) = (&self.sys, self.propagators[p].h);
            self.propagators[p].nodes = Some(boxed_out_of_line(|| node_matrices(sys, h)));
        }
        // The force at s into the substep whose law is `law`, from `angle0`.
        let force_at = |angle0: f64, law: &SpeedLaw, s: f64| {
            let (turned, w, a) = law.at(s);
            excitation.force(angle0 + turned, w, a)
        };
        // The input at time s of the step.
        let input_at = |ramp: &InputRamp<U>, s: f64| ramp.value + ramp.rate * s;
        let mut state = *x;
        for n in 0..substeps {
            let s0 = n as f64 * sub;
            let law = speed.after(s0);
            let angle0 = *angle + speed.at(s0).0;
            let propagator = &self.propagators[p];
            if let (Some(out), Some(nodes)) = (integral.as_deref_mut(), &propagator.nodes) {
                for (k, node) in GAUSS_NODES.iter().enumerate() {
                    let s = 0.5 * sub * (1.0 + node);
                    let mut at_node = &nodes.transition[k] * state;
                    for (j, inner) in GAUSS_NODES.iter().enumerate() {
                        at_node +=
                            &nodes.gauss[k][j] * force_at(angle0, &law, 0.5 * s * (1.0 + inner));
                    }
                    let mut y = &self.sys.output_state * at_node
                        + &self.sys.output_force * force_at(angle0, &law, s);
                    if let Some(ramp) = input {
                        let (value, rate) = &nodes.ramp[k];
                        y += &self.sys.output_state
                            * (value * input_at(ramp, s0) + rate * ramp.rate)
                            + &self.sys.output_input * input_at(ramp, s0 + s);
                    }
                    for (total, a) in out.iter_mut().zip(y.iter()) {
                        *total += 0.5 * sub * GAUSS_WEIGHTS[k] * a * a;
                    }
                }
            }
            let mut forced = &propagator.transition * state;
            for (k, node) in GAUSS_NODES.iter().enumerate() {
                let s = 0.5 * sub * (1.0 + node);
                forced += &propagator.gauss[k] * force_at(angle0, &law, s);
            }
            if let (Some(ramp), Some(maps)) = (input, &propagator.ramp) {
                forced += &maps.value * input_at(ramp, s0) + &maps.rate * ramp.rate;
            }
            state = forced;
        }
        *x = state;
        *angle = wrap_angle(*angle + speed.at(h).0);
        Ok(())
    }

    /// Index of the cached propagator for `h`, computing it when missing
    /// (with the input's matrices when `with_input`).
    ///
    /// Importers often compute steps as differences of times (`t_{n+1} - t_n`),
    /// which vary in their last bits. Step lengths are therefore rounded to 40
    /// mantissa bits (relative 5e-13) before the transition matrices are
    /// computed, so that such steps share one set of matrices. The rounding is a
    /// pure function of `h`, so results stay reproducible bit for bit.
    fn propagator(&mut self, h: f64, with_input: bool) -> usize {
        let h = quantized(h);
        match self.propagators.iter().rposition(|p| p.h == h) {
            Some(i) if !with_input || self.propagators[i].ramp.is_some() => i,
            found => self.build_propagator(h, found, with_input),
        }
    }

    /// Computes the propagator for the quantized `h` (or, when `found`, its
    /// missing input matrices): once per step length, out of line.
    #[cold]
    #[inline(never)]
    fn build_propagator(&mut self, h: f64, found: Option<usize>, with_input: bool) -> usize {
        // The pending squares' matrices may be the ones evicted below.
        self.settle_squares();
        let index = match found {
            Some(i) => i,
            None => {
                let transition = (self.sys.system * h).exp();
                let gauss = std::array::from_fn(|k| {
                    let s = 0.5 * h * (1.0 + GAUSS_NODES[k]);
                    (self.sys.system * (h - s)).exp()
                        * self.sys.force_input
                        * (0.5 * h * GAUSS_WEIGHTS[k])
                });
                if self.propagators.len() == PROPAGATOR_CACHE {
                    self.propagators.remove(0);
                }
                self.propagators.push(Propagator {
                    h,
                    zero_response: mat_vec(&transition, &SVector::<f64, N>::zeros()),
                    transition,
                    gauss,
                    ramp: None,
                    gramians: None,
                    nodes: None,
                });
                self.propagators.len() - 1
            }
        };
        if with_input && self.propagators[index].ramp.is_none() {
            let (psi0, gamma1) = ramp_integrals(&self.sys.system, h);
            let psi1 = psi0 * h - gamma1;
            self.propagators[index].ramp = Some(Box::new(RampMatrices {
                value: psi0 * self.sys.input,
                rate: gamma1 * self.sys.input,
                moments: [self.sys.output_state * psi0, self.sys.output_state * psi1],
            }));
        }
        index
    }

    /// Makes the periodic solution at `omega` current.
    fn periodic_at(
        &mut self,
        omega: f64,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        if self.periodic.as_ref().is_some_and(|p| p.omega == omega) {
            return Ok(());
        }
        self.solve_periodic(omega, solver)
    }

    /// Solves and stores the periodic solution at `omega`: once per speed, kept
    /// out of the step's inlined code (its size crowds out the step's products).
    #[cold]
    #[inline(never)]
    fn solve_periodic(
        &mut self,
        omega: f64,
        solver: Option<PeriodicSolver<N, Y>>,
    ) -> Result<(), ModelError> {
        // The pending squares' terms belong to the solution replaced below.
        self.settle_squares();
        let coefficients = match solver {
            Some(solve) => solve(omega)?,
            None => self.generic_periodic(omega)?,
        };
        let output = std::array::from_fn(|axis| {
            std::array::from_fn(|m| {
                Complex64::new(
                    coefficients.output[(axis, 2 * m)],
                    -coefficients.output[(axis, 2 * m + 1)],
                )
            })
        });
        self.periodic = Some(Periodic {
            omega,
            coefficients: coefficients.state,
            last: None,
            output,
            squares: Vec::new(),
        });
        Ok(())
    }

    /// The periodic response of `x' = A x + B_F F` by harmonic balance:
    /// `X_m = (i m w - A)^-1 B_F F_m`, `Y_m = H X_m + D_F F_m`.
    fn generic_periodic(&self, omega: f64) -> Result<PeriodicCoefficients<N, Y>, ModelError> {
        let mut state = SMatrix::<f64, N, 4>::zeros();
        let mut output = SMatrix::<f64, Y, 4>::zeros();
        let Some(excitation) = self.sys.excitation else {
            return Ok(PeriodicCoefficients { state, output });
        };
        let complex = |m: &SMatrix<f64, N, N>| m.map(|x| Complex64::new(x, 0.0));
        let system = complex(&self.sys.system);
        for harmonic in excitation.harmonics(omega) {
            let column = harmonic_column(harmonic.order)?;
            let w = f64::from(harmonic.order) * omega;
            let dynamic = SMatrix::<Complex64, N, N>::identity() * Complex64::new(0.0, w) - system;
            let load = complex_times(&self.sys.force_input, &harmonic.amplitude);
            let x = dynamic.lu().solve(&load).ok_or_else(|| {
                ModelError::InvalidRequest(format!(
                    "undamped resonance: harmonic {} of crank.speed = {} Hz coincides with a natural frequency",
                    harmonic.order,
                    omega / TAU
                ))
            })?;
            let y = self.sys.output_state.map(|v| Complex64::new(v, 0.0)) * x
                + complex_times(&self.sys.output_force, &harmonic.amplitude);
            if x.iter()
                .chain(y.iter())
                .any(|c| !c.re.is_finite() || !c.im.is_finite())
            {
                return Err(ModelError::InvalidRequest(format!(
                    "undamped resonance at crank.speed = {} Hz: the steady state is unbounded",
                    omega / TAU
                )));
            }
            for i in 0..N {
                state[(i, column)] = x[i].re;
                state[(i, column + 1)] = -x[i].im;
            }
            for i in 0..Y {
                output[(i, column)] = y[i].re;
                output[(i, column + 1)] = -y[i].im;
            }
        }
        Ok(PeriodicCoefficients { state, output })
    }
}

/// The first of the two columns of force harmonic `order` in
/// [`PeriodicCoefficients`] (`[cos a, sin a, cos 2a, sin 2a]`).
pub fn harmonic_column(order: u32) -> Result<usize, ModelError> {
    if order == 0 || order > MAX_ORDER {
        return Err(ModelError::InvalidRequest(format!(
            "force harmonic {order} is beyond the integrator's {MAX_ORDER}"
        )));
    }
    Ok(2 * (order as usize - 1))
}

/// `d/dt [cos a, sin a, cos 2a, sin 2a] = [...] R` at the crank speed `omega`
/// (a row vector times `R`): a periodic velocity's coefficients times `R` are
/// its acceleration's.
pub fn harmonic_rotation(omega: f64) -> SMatrix<f64, 4, 4> {
    SMatrix::<f64, 4, 4>::new(
        0.0,
        -omega,
        0.0,
        0.0, //
        omega,
        0.0,
        0.0,
        0.0, //
        0.0,
        0.0,
        0.0,
        -2.0 * omega, //
        0.0,
        0.0,
        2.0 * omega,
        0.0,
    )
}

/// `[[0, I], [-M^-1 K, -M^-1 C]]` of a second-order system of `D` coordinates
/// (`S = 2 D` states).
pub fn second_order_system<const D: usize, const S: usize>(
    minv_stiffness: &SMatrix<f64, D, D>,
    minv_damping: &SMatrix<f64, D, D>,
) -> SMatrix<f64, S, S> {
    assert_doubled::<D, S>();
    let mut system = SMatrix::<f64, S, S>::zeros();
    for i in 0..D {
        system[(i, D + i)] = 1.0;
    }
    system
        .view_mut((D, 0), (D, D))
        .copy_from(&(-minv_stiffness));
    system.view_mut((D, D), (D, D)).copy_from(&(-minv_damping));
    system
}

/// `S = 2 D`: `D` displacements and `D` velocities make the state (stable Rust
/// cannot spell `2 * D` as a type).
fn assert_doubled<const D: usize, const S: usize>() {
    assert_eq!(S, 2 * D, "{D} coordinates make {} states, not {S}", 2 * D);
}

/// `[a, b]`: an output of the displacements `a` and of the velocities `b`.
pub fn side_by_side<const R: usize, const D: usize, const S: usize>(
    a: &SMatrix<f64, R, D>,
    b: &SMatrix<f64, R, D>,
) -> SMatrix<f64, R, S> {
    assert_doubled::<D, S>();
    let mut out = SMatrix::<f64, R, S>::zeros();
    out.view_mut((0, 0), (R, D)).copy_from(a);
    out.view_mut((0, D), (R, D)).copy_from(b);
    out
}

/// A real R x 2 matrix times a complex 2-vector.
fn complex_times<const R: usize>(
    m: &SMatrix<f64, R, 2>,
    v: &Vector2<Complex64>,
) -> SVector<Complex64, R> {
    let re = m * v.map(|c| c.re);
    let im = m * v.map(|c| c.im);
    SVector::from_fn(|i, _| Complex64::new(re[i], im[i]))
}

/// `int_0^h e^{i w s} ds = h e^{i w h/2} sinc(w h/2)`, stable for small `w h`.
fn segment_exponential(h: f64, w: f64) -> Complex64 {
    let half = 0.5 * w * h;
    let sinc = if half.abs() < 1e-4 {
        1.0 - half * half / 6.0
    } else {
        half.sin() / half
    };
    Complex64::from_polar(h * sinc, half)
}

/// `int_0^h s e^{i w s} ds` given `e0 = int_0^h e^{i w s} ds`: by parts,
/// `(h e^{i w h} - e0) / (i w)`; a series for small `w h`.
fn segment_moment(h: f64, w: f64, e0: Complex64) -> Complex64 {
    let wh = w * h;
    if wh.abs() < 1e-2 {
        // h^2 sum_k (i w h)^k / (k! (k + 2)), to (w h)^6 < 1e-12.
        let i = Complex64::new(0.0, wh);
        let mut term = Complex64::new(1.0, 0.0);
        let mut sum = Complex64::new(0.0, 0.0);
        for k in 0..8 {
            if k > 0 {
                term = term * i / k as f64;
            }
            sum += term / (k + 2) as f64;
        }
        sum * h * h
    } else {
        (Complex64::from_polar(h, wh) - e0) / Complex64::new(0.0, w)
    }
}

/// `(int_0^h e^{As} ds, int_0^h e^{A(h-s)} s ds)` from one exponential of
/// `[[A, I, 0], [0, 0, I], [0, 0, 0]] h` (its blocks (1,2) and (1,3)).
fn ramp_integrals<const N: usize>(system: &Square<N>, h: f64) -> (Square<N>, Square<N>) {
    let mut block = DMatrix::<f64>::zeros(3 * N, 3 * N);
    block.view_mut((0, 0), (N, N)).copy_from(system);
    for i in 0..N {
        block[(i, N + i)] = 1.0;
        block[(N + i, 2 * N + i)] = 1.0;
    }
    let e = (block * h).exp();
    (
        Square::<N>::from_fn(|i, j| e[(i, N + j)]),
        Square::<N>::from_fn(|i, j| e[(i, 2 * N + j)]),
    )
}

/// `a x` with the arithmetic of nalgebra's product for static sizes, column
/// by column (`y = a_0 x_0`, then `y += a_j x_j`), and so its bits;
/// inlined into the caller, without the out-of-line product's copies.
#[inline(always)]
pub fn mat_vec<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    x: &SVector<f64, C>,
) -> SVector<f64, R> {
    let mut y = SVector::<f64, R>::zeros();
    if C == 0 {
        return y;
    }
    for i in 0..R {
        y[i] = a[(i, 0)] * x[0];
    }
    for j in 1..C {
        let xj = x[j];
        for i in 0..R {
            y[i] += a[(i, j)] * xj;
        }
    }
    y
}

/// `make()`, boxed, out of line: once per step length, for the matrices a
/// step uses when present (built inline, their arrays would give every step
/// a frame of tens of kilobytes to probe).
#[cold]
#[inline(never)]
fn boxed_out_of_line<T>(make: impl FnOnce() -> T) -> Box<T> {
    Box::new(make())
}

/// The transient Gramians of `sys` over a step of `h`, with their norms.
fn transient_gramians<const N: usize, const U: usize, const Y: usize>(
    sys: &LinearSystem<N, U, Y>,
    h: f64,
) -> Gramians<N, Y>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let w = gramians(&sys.system, h, &sys.output_state);
    let norms = w.map(|wi| wi.norm());
    Gramians { w, norms }
}

/// `W_i = int_0^h e^{A^T s} r_i r_i^T e^{A s} ds` for the rows `r_i`:
/// Van Loan's block exponential over `h / 2^k` with `|A| h / 2^k <= 1`,
/// then `k` doublings `W(2t) = W(t) + Phi(t)^T W(t) Phi(t)`.
fn gramians<const N: usize, const Y: usize>(
    system: &Square<N>,
    h: f64,
    rows: &SMatrix<f64, Y, N>,
) -> [Square<N>; Y]
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let norm = system.abs().row_sum().max();
    let doublings = (norm * h).log2().ceil().clamp(0.0, 200.0) as i32;
    let h0 = h / 2f64.powi(doublings);
    let mut phi = (system * h0).exp();
    let mut w: [Square<N>; Y] = std::array::from_fn(|axis| {
        let r = rows.row(axis).transpose();
        let mut block = DMatrix::<f64>::zeros(2 * N, 2 * N);
        block
            .view_mut((0, 0), (N, N))
            .copy_from(&(-system.transpose()));
        block
            .view_mut((0, N), (N, N))
            .copy_from(&(r * r.transpose()));
        block.view_mut((N, N), (N, N)).copy_from(system);
        let e = block_exponential(block * h0);
        let f22 = Square::<N>::from_fn(|i, j| e[(N + i, N + j)]);
        let g = Square::<N>::from_fn(|i, j| e[(i, N + j)]);
        let w = f22.transpose() * g;
        (w + w.transpose()) * 0.5
    });
    for _ in 0..doublings {
        for wi in w.iter_mut() {
            *wi += phi.transpose() * *wi * phi;
        }
        phi *= phi;
    }
    w
}

/// `exp(block)`. A 24 x 24 block (the 12-state compressor's Gramians) is
/// exponentiated as a static matrix: nalgebra multiplies dynamic matrices with
/// another kernel, and the compressor's results stay bit for bit those of its
/// original static-size integrator.
fn block_exponential(block: DMatrix<f64>) -> DMatrix<f64> {
    const COMPRESSOR_BLOCK: usize = 24;
    if block.nrows() == COMPRESSOR_BLOCK {
        let fixed =
            SMatrix::<f64, COMPRESSOR_BLOCK, COMPRESSOR_BLOCK>::from_fn(|i, j| block[(i, j)]);
        let e = fixed.exp();
        DMatrix::from_fn(COMPRESSOR_BLOCK, COMPRESSOR_BLOCK, |i, j| e[(i, j)])
    } else {
        block.exp()
    }
}

/// Matrices that give the state at the Gauss nodes of a step of length `h`.
fn node_matrices<const N: usize, const U: usize, const Y: usize>(
    sys: &LinearSystem<N, U, Y>,
    h: f64,
) -> NodeMatrices<N, U>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let system = &sys.system;
    let node = |k: usize| 0.5 * h * (1.0 + GAUSS_NODES[k]);
    let transition = std::array::from_fn(|k| (system * node(k)).exp());
    let gauss = std::array::from_fn(|k| {
        let s = node(k);
        std::array::from_fn(|j| {
            let u = 0.5 * s * (1.0 + GAUSS_NODES[j]);
            (system * (s - u)).exp() * sys.force_input * (0.5 * s * GAUSS_WEIGHTS[j])
        })
    });
    let ramp = std::array::from_fn(|k| {
        if U == 0 {
            (SMatrix::zeros(), SMatrix::zeros())
        } else {
            let (psi0, gamma1) = ramp_integrals(system, node(k));
            (psi0 * sys.input, gamma1 * sys.input)
        }
    });
    NodeMatrices {
        transition,
        gauss,
        ramp,
    }
}

/// `h` rounded to 40 mantissa bits (12 dropped): relative change below 2^-41.
#[inline]
fn quantized(h: f64) -> f64 {
    const DROPPED: u32 = 12;
    let bits = h.to_bits();
    let half = 1u64 << (DROPPED - 1);
    f64::from_bits((bits + half) & !((1u64 << DROPPED) - 1))
}

/// Reduces an angle to [0, 2 pi).
#[inline]
fn wrap_angle(angle: f64) -> f64 {
    if (0.0..TAU).contains(&angle) {
        return angle;
    }
    if (TAU..2.0 * TAU).contains(&angle) {
        return angle - TAU;
    }
    let wrapped = angle.rem_euclid(TAU);
    if wrapped >= TAU {
        0.0
    } else {
        wrapped
    }
}
