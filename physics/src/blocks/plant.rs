//! A linear block's plant for one parameter set: the state-space system the
//! exact integrator steps, the map from the block's raw inputs to the plant
//! inputs, the output groups, the periodic response and the nominal scale
//! of every state.
//!
//! `x' = A x + B_F F(angle, w, alpha) + B_u u`, `u = P r` (the raw inputs
//! `r`: the shell motion or the load), and each output group
//! `y_g = C_g x + D_F,g F + D_u,g u`. The square-integrated outputs are the
//! rows of the first groups; the system's `H`, `D_F`, `D_u` are theirs.

use nalgebra::{Const, DimMin, SMatrix, SVector};
use num_complex::Complex64;

use crate::blocks::ParamClass;
use crate::model::excitation::Excitation;
use crate::model::linear::{harmonic_column, mat_vec, LinearSystem, PeriodicCoefficients};
use crate::model::ModelError;

/// Most rows an output group has.
pub const GROUP_ROWS: usize = 6;

/// The crank speed the nominal scales are taken at [Hz]: the paper's crank
/// frequency (docs/model.md §6).
pub const NOMINAL_CRANK_SPEED: f64 = 50.0;

/// Which plant states a group or value follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StateSet {
    /// None.
    Empty,
    /// Every state.
    All,
    /// The states of the half-open index ranges.
    Ranges(&'static [(u8, u8)]),
}

impl StateSet {
    /// Whether state `k` is in the set.
    pub fn contains(self, k: usize) -> bool {
        match self {
            StateSet::Empty => false,
            StateSet::All => true,
            StateSet::Ranges(ranges) => ranges
                .iter()
                .any(|(a, b)| (usize::from(*a)..usize::from(*b)).contains(&k)),
        }
    }
}

/// What an output group is and follows, for the layer and the model
/// description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroupSpec {
    /// Number of rows (at most [`GROUP_ROWS`]).
    pub rows: u8,
    /// The plant states it follows at any instant.
    pub states: StateSet,
    /// Whether the crank force enters it (so the crank angle, speed and rate).
    pub crank: bool,
    /// Whether the plant inputs enter it directly.
    pub inputs: bool,
    /// The parameter classes of its own maps (a sensor point), beyond those
    /// of the plant's dynamics.
    pub params: &'static [ParamClass],
}

/// One output group's maps, rows beyond `rows` zero.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputGroup<const N: usize, const U: usize> {
    /// Number of rows.
    pub rows: usize,
    /// `C_g`.
    pub state: SMatrix<f64, GROUP_ROWS, N>,
    /// `D_F,g`.
    pub force: SMatrix<f64, GROUP_ROWS, 2>,
    /// `D_u,g`.
    pub input: SMatrix<f64, GROUP_ROWS, U>,
}

/// `G` rows of `a` into the top of a zero matrix of [`GROUP_ROWS`] rows.
fn padded<const G: usize, const C: usize>(a: &SMatrix<f64, G, C>) -> SMatrix<f64, GROUP_ROWS, C> {
    assert!(
        G <= GROUP_ROWS,
        "an output group has at most {GROUP_ROWS} rows"
    );
    let mut out = SMatrix::<f64, GROUP_ROWS, C>::zeros();
    out.view_mut((0, 0), (G, C)).copy_from(a);
    out
}

impl<const N: usize, const U: usize> OutputGroup<N, U> {
    /// The group `C x + D_F F + D_u u` of `G` rows.
    pub fn new<const G: usize>(
        state: &SMatrix<f64, G, N>,
        force: &SMatrix<f64, G, 2>,
        input: &SMatrix<f64, G, U>,
    ) -> OutputGroup<N, U> {
        OutputGroup {
            rows: G,
            state: padded(state),
            force: padded(force),
            input: padded(input),
        }
    }

    /// Its rows at the state `x`, crank force `force` and plant input `u`
    /// (`None`: zero); rows beyond [`OutputGroup::rows`] are zero. Every
    /// row is computed (the zero rows too): fixed loops the compiler unrolls
    /// beat a loop over the live rows.
    #[inline]
    pub fn at(
        &self,
        x: &SVector<f64, N>,
        force: Option<&SVector<f64, 2>>,
        u: Option<&SVector<f64, U>>,
    ) -> [f64; GROUP_ROWS] {
        let mut y = mat_vec(&self.state, x);
        if let Some(f) = force {
            y += mat_vec(&self.force, f);
        }
        if let Some(u) = u {
            y += mat_vec(&self.input, u);
        }
        y.into()
    }
}

/// A linear block's plant for one parameter set.
#[derive(Clone, Debug)]
pub struct LinearPlant<M, const N: usize, const U: usize, const Y: usize, const R: usize> {
    /// The assembled physics (for the block's own values).
    pub model: M,
    /// `A`, `B_F`, `B_u`, the excitation, and the square-integrated outputs' maps.
    pub system: LinearSystem<N, U, Y>,
    /// `P`: plant inputs from the raw inputs, `u = P r`.
    pub input_map: SMatrix<f64, U, R>,
    /// The output groups.
    pub groups: Vec<OutputGroup<N, U>>,
    /// The periodic state coefficients against `[cos a, sin a, cos 2a, sin
    /// 2a]` at a crank speed [rad/s], from the model's own harmonic balance.
    pub periodic: fn(&M, f64) -> Result<SMatrix<f64, N, 4>, ModelError>,
    /// The scale of each state in operation (its amplitude at the nominal
    /// crank speed), for an integrator's absolute tolerances.
    pub nominal: SVector<f64, N>,
    /// The scale of each square integral over one second.
    pub square_nominal: [f64; Y],
    /// The model's natural frequencies [Hz], ascending.
    pub frequencies: Vec<f64>,
}

impl<M, const N: usize, const U: usize, const Y: usize, const R: usize> LinearPlant<M, N, U, Y, R>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The plant of `system` with its groups; the nominal scales follow from
    /// the response at [`NOMINAL_CRANK_SPEED`] (to the crank force, or to a
    /// unit value of each plant input when no crank drives it).
    pub fn new(
        model: M,
        system: LinearSystem<N, U, Y>,
        input_map: SMatrix<f64, U, R>,
        groups: Vec<OutputGroup<N, U>>,
        periodic: fn(&M, f64) -> Result<SMatrix<f64, N, 4>, ModelError>,
        frequencies: Vec<f64>,
    ) -> LinearPlant<M, N, U, Y, R> {
        let (nominal, square_nominal) = nominal_scales(&system, &groups);
        LinearPlant {
            model,
            system,
            input_map,
            groups,
            periodic,
            nominal,
            square_nominal,
            frequencies,
        }
    }

    /// The natural frequencies [Hz], ascending.
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// The plant input of the raw inputs `r`.
    #[inline]
    pub fn input(&self, r: &SVector<f64, R>) -> SVector<f64, U> {
        mat_vec(&self.input_map, r)
    }

    /// The periodic state and square-integrated output coefficients at
    /// `omega` [rad/s]: the state from the model's harmonic balance, the
    /// outputs `H X + D_F F_c` from it.
    pub fn periodic_coefficients(
        &self,
        omega: f64,
    ) -> Result<PeriodicCoefficients<N, Y>, ModelError> {
        let state = (self.periodic)(&self.model, omega)?;
        let forcing = force_coefficients(self.system.excitation.as_ref(), omega)?;
        let output = self.system.output_state * state + self.system.output_force * forcing;
        Ok(PeriodicCoefficients { state, output })
    }

    /// The crank force at crank angle `(sin, cos)`, speed `omega` and
    /// acceleration `alpha` [rad/s, rad/s^2] (zero when no crank drives it).
    #[inline]
    pub fn force(&self, sin: f64, cos: f64, omega: f64, alpha: f64) -> SVector<f64, 2> {
        match &self.system.excitation {
            Some(excitation) => excitation.force_trig(sin, cos, omega, alpha),
            None => SVector::zeros(),
        }
    }
}

/// The periodic crank force's coefficients against `[cos a, sin a, cos 2a,
/// sin 2a]` at `omega` [rad/s] (zero without a crank).
pub fn force_coefficients(
    excitation: Option<&Excitation>,
    omega: f64,
) -> Result<SMatrix<f64, 2, 4>, ModelError> {
    let mut out = SMatrix::<f64, 2, 4>::zeros();
    if let Some(excitation) = excitation {
        for harmonic in excitation.harmonics(omega) {
            let column = harmonic_column(harmonic.order)?;
            for i in 0..2 {
                out[(i, column)] = harmonic.amplitude[i].re;
                out[(i, column + 1)] = -harmonic.amplitude[i].im;
            }
        }
    }
    Ok(out)
}

/// The amplitude of every state and of every square-integrated output in
/// operation, floored per kind, and the squared outputs' scale over 1 s.
fn nominal_scales<const N: usize, const U: usize, const Y: usize>(
    system: &LinearSystem<N, U, Y>,
    groups: &[OutputGroup<N, U>],
) -> (SVector<f64, N>, [f64; Y])
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let omega = std::f64::consts::TAU * NOMINAL_CRANK_SPEED;
    let complex = |m: &SMatrix<f64, N, N>| m.map(|x| Complex64::new(x, 0.0));
    let system_c = complex(&system.system);
    // Each driving term: its frequency, the state rate and the output per unit.
    let mut drives: Vec<(f64, SVector<Complex64, N>, SVector<Complex64, Y>)> = Vec::new();
    match &system.excitation {
        Some(excitation) => {
            for harmonic in excitation.harmonics(omega) {
                let w = f64::from(harmonic.order) * omega;
                let load = SVector::<Complex64, N>::from_fn(|i, _| {
                    system.force_input[(i, 0)] * harmonic.amplitude[0]
                        + system.force_input[(i, 1)] * harmonic.amplitude[1]
                });
                let direct = SVector::<Complex64, Y>::from_fn(|i, _| {
                    system.output_force[(i, 0)] * harmonic.amplitude[0]
                        + system.output_force[(i, 1)] * harmonic.amplitude[1]
                });
                drives.push((w, load, direct));
            }
        }
        None => {
            for j in 0..U {
                let load = system.input.column(j).map(|x| Complex64::new(x, 0.0));
                let direct = system
                    .output_input
                    .column(j)
                    .map(|x| Complex64::new(x, 0.0));
                drives.push((omega, load, direct));
            }
        }
    }
    let mut state = SVector::<f64, N>::zeros();
    let mut output = [0.0; Y];
    for (w, load, direct) in drives {
        let dynamic = SMatrix::<Complex64, N, N>::identity() * Complex64::new(0.0, w) - system_c;
        let Some(x) = dynamic.lu().solve(&load) else {
            continue;
        };
        let y = system.output_state.map(|v| Complex64::new(v, 0.0)) * x + direct;
        for i in 0..N {
            state[i] += x[i].norm_sqr();
        }
        for (i, out) in output.iter_mut().enumerate() {
            *out += y[i].norm_sqr();
        }
    }
    let state = state.map(f64::sqrt);
    // Floors: a thousandth of the largest of the same kind (displacement or
    // velocity, translation or rotation), 1 where a kind is not driven.
    let kind = |k: usize| (k < N / 2, (k % 6) < 3);
    let nominal = SVector::<f64, N>::from_fn(|k, _| {
        let largest = (0..N)
            .filter(|j| kind(*j) == kind(k))
            .map(|j| state[j])
            .fold(0.0, f64::max);
        if largest > 0.0 && largest.is_finite() {
            state[k].max(1e-3 * largest)
        } else {
            1.0
        }
    });
    // Squared outputs: amplitude^2 / 2 per second, floored per group.
    let mut square = [1.0; Y];
    let mut first = 0;
    for group in groups {
        if first >= Y {
            break;
        }
        let rows = first..(first + group.rows).min(Y);
        let largest = rows.clone().map(|i| output[i]).fold(0.0, f64::max);
        for i in rows {
            square[i] = if largest > 0.0 && largest.is_finite() {
                0.5 * output[i].max(1e-6 * largest)
            } else {
                1.0
            };
        }
        first += group.rows;
    }
    (nominal, square)
}
