//! The engine of every linear block: the plant `x' = A x + B_F F + B_u u`
//! of [`LinearBlock::plant`] served as Co-Simulation (exact steps through the
//! physics crate's integration core, with input ramps and the split at
//! `rms.startTime`) and as Model Exchange (the state vector `[x; crank
//! rotation; square integrals]`, its derivatives and nominals, the RMS start
//! as a time event), the output groups computed alone when first read and
//! kept until a value changes, exact directional derivatives, FMU states.

use std::f64::consts::TAU;
use std::marker::PhantomData;

use compressor_physics::blocks::{Interface, LinearBlock, LinearPlant, Role, Setting};
use compressor_physics::model::linear::{mat_vec, InputRamp, LinearCore, PeriodicCoefficients};
use compressor_physics::model::{ModelError, StartMode};
use nalgebra::{Const, DimMin, SMatrix, SVector};
use num_complex::Complex64;

use crate::fmi2::clock::{Clock, BEFORE_INITIALISATION};
use crate::fmi2::engine::squares::{rms_begin, rms_duration, uncounted, RunningSquares};
use crate::fmi2::engine::values::{check_parameter_changes, Values};
use crate::fmi2::engine::{bounded, name_of, Engine, EventInfo};
use crate::fmi2::machine::Kind;

/// The plant for the current parameters and its integrator.
struct Built<M, const N: usize, const U: usize, const Y: usize, const R: usize> {
    plant: LinearPlant<M, N, U, Y, R>,
    core: LinearCore<N, U, Y>,
}

/// The motion: the plant state and the crank.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Motion {
    /// The plant state `x`.
    pub x: Vec<f64>,
    /// The crank angle in [0, 2 pi) [rad].
    pub angle: f64,
    /// The crank angle turned since the start [rad].
    pub rotation: f64,
}

/// A linear engine's part of an FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LinearState {
    /// Parameters, settings, inputs.
    pub values: Values,
    /// The motion.
    pub motion: Motion,
    /// The square integrals.
    pub squares: RunningSquares,
    /// Model Exchange: whether the square integrals count now.
    pub counting: bool,
}

/// What one instant's reads have computed, each kept until a value changes.
#[derive(Clone, Debug)]
struct Reads<const N: usize> {
    /// Before initialisation: the state the run starts from.
    initial: Option<SVector<f64, N>>,
    /// The output groups.
    groups: Vec<Option<[f64; 6]>>,
}

impl<const N: usize> Reads<N> {
    fn new(groups: usize) -> Reads<N> {
        Reads {
            initial: None,
            groups: vec![None; groups],
        }
    }

    /// Drops every group (each one's tag only).
    #[inline]
    fn clear(&mut self) {
        self.initial = None;
        for g in &mut self.groups {
            *g = None;
        }
    }

    /// Drops what depends on the state or time, keeping the initial state.
    #[inline]
    fn moved(&mut self) {
        for g in &mut self.groups {
            *g = None;
        }
    }
}

/// The engine of the linear block `B`.
pub struct LinearEngine<B, const N: usize, const U: usize, const Y: usize, const R: usize>
where
    B: LinearBlock<N, U, Y, R>,
{
    values: Values,
    motion: Motion,
    squares: RunningSquares,
    counting: bool,
    built: Option<Box<Built<B::Model, N, U, Y, R>>>,
    reads: Reads<N>,
    /// Whether every raw input and its derivative is zero (the plant input
    /// then takes the path without one).
    still: bool,
    /// Whether a crank drives the block (its table has the crank rotation).
    crank: bool,
    block: PhantomData<B>,
}

/// The inputs' names for messages.
fn input_name<
    B: LinearBlock<N, U, Y, R>,
    const N: usize,
    const U: usize,
    const Y: usize,
    const R: usize,
>(
    k: usize,
) -> String {
    name_of(B::interface(), Role::Input(k as u8))
}

impl<B, const N: usize, const U: usize, const Y: usize, const R: usize> LinearEngine<B, N, U, Y, R>
where
    B: LinearBlock<N, U, Y, R>,
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The number of Model Exchange states before the square integrals.
    fn crank_states(&self) -> usize {
        usize::from(self.crank)
    }

    /// The plant and its integrator for the current parameters, built when missing.
    fn built(&mut self) -> Result<&mut Built<B::Model, N, U, Y, R>, ModelError> {
        match self.built {
            Some(ref mut built) => Ok(built),
            None => self.build(),
        }
    }

    // Out of line: building needs a large frame the reads should not carry.
    #[cold]
    #[inline(never)]
    fn build(&mut self) -> Result<&mut Built<B::Model, N, U, Y, R>, ModelError> {
        let plant = B::plant(&self.values.params)?;
        let core = LinearCore::new(plant.system.clone())?;
        Ok(self.built.insert(Box::new(Built { plant, core })))
    }

    /// Forgets everything computed from the parameters.
    fn parameters_changed(&mut self) {
        self.built = None;
        self.reads.clear();
    }

    fn omega(&self) -> f64 {
        TAU * self.values.speed()
    }

    fn alpha(&self) -> f64 {
        TAU * self.values.crank.rate_now
    }

    /// The state the run starts from with the current values.
    #[cold]
    #[inline(never)]
    fn initial_state(&mut self) -> Result<SVector<f64, N>, ModelError> {
        let omega = self.omega();
        let mode = self.values.start_mode;
        let crank = self.crank;
        let Built { plant, core } = self.built()?;
        match mode {
            StartMode::Periodic if crank => {
                let solver = |omega: f64| plant.periodic_coefficients(omega);
                core.periodic_state(omega, 0.0, Some(&solver))
            }
            _ => Ok(SVector::zeros()),
        }
    }

    /// The plant state now; before initialisation the initial state, kept
    /// until a value changes.
    fn state(&mut self, clock: &Clock) -> Result<SVector<f64, N>, ModelError> {
        if clock.is_initialised() {
            return Ok(SVector::from_column_slice(&self.motion.x));
        }
        if let Some(x) = self.reads.initial {
            return Ok(x);
        }
        let x = self.initial_state()?;
        self.reads.initial = Some(x);
        Ok(x)
    }

    /// The crank angle now (the start's before initialisation).
    fn angle(&self, clock: &Clock) -> f64 {
        if clock.is_initialised() {
            self.motion.angle
        } else {
            0.0
        }
    }

    /// The plant input now, `None` while every raw input is zero.
    fn plant_input(&mut self) -> Result<Option<SVector<f64, U>>, ModelError> {
        if self.still {
            return Ok(None);
        }
        let r = SVector::<f64, R>::from_column_slice(&self.values.inputs.value);
        Ok(Some(self.built()?.plant.input(&r)))
    }

    /// The crank force now (zero without a crank).
    fn force(&mut self, clock: &Clock) -> Result<SVector<f64, 2>, ModelError> {
        let (sin, cos) = self.angle(clock).sin_cos();
        let (omega, alpha) = (self.omega(), self.alpha());
        Ok(self.built()?.plant.force(sin, cos, omega, alpha))
    }

    /// Output group `g` now, kept until a value changes.
    #[inline]
    fn group(&mut self, clock: &Clock, g: usize) -> Result<[f64; 6], ModelError> {
        match self.reads.groups.get(g) {
            Some(Some(values)) => Ok(*values),
            Some(None) => self.compute_group(clock, g),
            None => Err(ModelError::InvalidRequest(format!(
                "output group {g} is not one of {}'s",
                B::IDENTIFIER
            ))),
        }
    }

    #[inline(never)]
    fn compute_group(&mut self, clock: &Clock, g: usize) -> Result<[f64; 6], ModelError> {
        let x = self.state(clock)?;
        let force = self.force(clock)?;
        let u = self.plant_input()?;
        let built = self.built()?;
        let values = built.plant.groups[g].at(&x, Some(&force), u.as_ref());
        self.reads.groups[g] = Some(values);
        Ok(values)
    }

    /// The time-average RMS values cover so far [s].
    fn duration(&self, clock: &Clock) -> f64 {
        rms_duration(self.values.rms_start, clock)
    }

    fn compute(&mut self, clock: &Clock, role: Role<B::Value>) -> Result<f64, ModelError> {
        if let Some(value) = self.values.read(role) {
            return Ok(value);
        }
        let squared = usize::from;
        Ok(match role {
            Role::Time => clock.time,
            Role::State(k) => self.state(clock)?[usize::from(k)],
            Role::Output(g, r) => self.group(clock, usize::from(g))?[usize::from(r)],
            Role::CrankAngle => self.angle(clock),
            Role::CrankRotation => {
                if clock.is_initialised() {
                    self.motion.rotation
                } else {
                    0.0
                }
            }
            Role::CrankRotationRate => self.omega(),
            Role::SquareIntegral(k) => self.squares.integral[squared(k)],
            Role::SquareRate(k) => {
                if self.counts(clock) {
                    let (g, row) = Self::squared_row(squared(k));
                    self.group(clock, g)?[row].powi(2)
                } else {
                    0.0
                }
            }
            Role::Rms(k) => self.squares.rms(squared(k), self.duration(clock)),
            Role::CombinedRms(first, count) => {
                let first = usize::from(first);
                self.squares
                    .combined(first..first + usize::from(count), self.duration(clock))
            }
            Role::Value(value) => {
                let x = self.state(clock)?;
                B::value(&self.built()?.plant, value, &x)
            }
            Role::Parameter(_)
            | Role::Setting(_)
            | Role::CrankSpeed
            | Role::CrankSpeedRate
            | Role::Input(_) => unreachable!("the values hold these"),
        })
    }

    /// The group and row of square-integrated output `k`.
    fn squared_row(k: usize) -> (usize, usize) {
        let mut first = 0;
        for (g, spec) in B::GROUPS.iter().enumerate() {
            let rows = usize::from(spec.rows);
            if k < first + rows {
                return (g, k - first);
            }
            first += rows;
        }
        unreachable!("the first groups' rows are the {Y} square-integrated outputs")
    }

    /// Whether the square integrals grow now: in Co-Simulation from the RMS
    /// start, in Model Exchange the mode set at the last event.
    fn counts(&self, clock: &Clock) -> bool {
        if clock.kind == Kind::ModelExchange {
            self.counting
        } else {
            clock.time >= rms_begin(self.values.rms_start, clock)
        }
    }

    /// The squared outputs `y = H x + D_F F + D_u u` at `x`.
    fn squared_outputs(
        plant: &LinearPlant<B::Model, N, U, Y, R>,
        x: &SVector<f64, N>,
        force: &SVector<f64, 2>,
        u: Option<&SVector<f64, U>>,
    ) -> SVector<f64, Y> {
        let sys = &plant.system;
        let mut y = mat_vec(&sys.output_state, x) + mat_vec(&sys.output_force, force);
        if let Some(u) = u {
            y += mat_vec(&sys.output_input, u);
        }
        y
    }

    /// The state after a Model Exchange state vector check: finite, bounded.
    fn check_me_states(values: &[f64]) -> Result<(), String> {
        if !bounded(values) {
            return Err(format!(
                "a continuous state is not finite or exceeds {:e}",
                crate::fmi2::engine::STATE_LIMIT
            ));
        }
        Ok(())
    }

    /// `d x_p(0) / d omega` at `omega`: the periodic start's derivative by
    /// the start speed, from `(i m w - A) dX_m = -i m X_m + B_F dF_m`.
    fn periodic_start_tangent(&mut self) -> Result<SVector<f64, N>, ModelError> {
        let omega = self.omega();
        let plant = &self.built()?.plant;
        let Some(excitation) = plant.system.excitation else {
            return Ok(SVector::zeros());
        };
        let sys = &plant.system;
        let a = sys.system.map(|v| Complex64::new(v, 0.0));
        let mut tangent = SVector::<f64, N>::zeros();
        for harmonic in excitation.harmonics(omega) {
            let m = f64::from(harmonic.order);
            let load = |amplitude: &nalgebra::Vector2<Complex64>| {
                SVector::<Complex64, N>::from_fn(|i, _| {
                    sys.force_input[(i, 0)] * amplitude[0] + sys.force_input[(i, 1)] * amplitude[1]
                })
            };
            // The crank's harmonics grow as omega^2; the quadrature force's not.
            let rate = match excitation {
                compressor_physics::model::excitation::Excitation::Crank { .. } if omega != 0.0 => {
                    2.0 / omega
                }
                _ => 0.0,
            };
            let dynamic =
                SMatrix::<Complex64, N, N>::identity() * Complex64::new(0.0, m * omega) - a;
            let lu = dynamic.lu();
            let singular = || {
                ModelError::InvalidRequest(
                    "the periodic start is at an undamped resonance".to_string(),
                )
            };
            let x = lu.solve(&load(&harmonic.amplitude)).ok_or_else(singular)?;
            let rhs = x * Complex64::new(0.0, -m) + load(&harmonic.amplitude.map(|c| c * rate));
            let dx = lu.solve(&rhs).ok_or_else(singular)?;
            tangent += dx.map(|c| c.re);
        }
        Ok(tangent)
    }
}

impl<B, const N: usize, const U: usize, const Y: usize, const R: usize> Engine
    for LinearEngine<B, N, U, Y, R>
where
    B: LinearBlock<N, U, Y, R>,
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    type Value = B::Value;
    type Saved = LinearState;

    const IDENTIFIER: &'static str = B::IDENTIFIER;

    fn interface() -> &'static Interface<Role<B::Value>> {
        B::interface()
    }

    fn fresh() -> Self {
        let interface = B::interface();
        LinearEngine {
            values: Values::fresh(R),
            motion: Motion {
                x: vec![0.0; N],
                angle: 0.0,
                rotation: 0.0,
            },
            squares: RunningSquares::zero(Y),
            counting: false,
            built: None,
            reads: Reads::new(B::GROUPS.len()),
            still: true,
            crank: interface.reference_of(&Role::CrankRotation).is_some(),
            block: PhantomData,
        }
    }

    #[inline]
    fn read(&mut self, clock: &Clock, role: Role<B::Value>) -> Result<f64, String> {
        if let Role::Output(g, r) = role {
            if let Some(Some(values)) = self.reads.groups.get(usize::from(g)) {
                return Ok(values[usize::from(r)]);
            }
        }
        self.compute(clock, role).map_err(|e| e.to_string())
    }

    fn check_combination(&self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        check_parameter_changes(&self.values.params, changes, B::plant)
    }

    fn write(&mut self, role: Role<B::Value>, value: f64) -> Result<(), String> {
        if self.values.write(role, value)? {
            self.parameters_changed();
        } else if matches!(role, Role::Setting(Setting::StartMode) | Role::CrankSpeed) {
            self.reads.clear();
        } else {
            self.reads.moved();
        }
        if let Role::Input(_) = role {
            self.still &= value == 0.0;
        }
        Ok(())
    }

    /// The first derivative of `crank.speed` [Hz/s], `crank.speedRate`
    /// [Hz/s2] or a raw input for the next step only. The input ramps
    /// linearly over that step; afterwards it reads the ramp's end value
    /// until the importer sets it again.
    fn set_input_derivative(&mut self, role: Role<B::Value>, value: f64) -> Result<(), String> {
        self.values.set_input_derivative(role, value)?;
        if let Role::Input(_) = role {
            self.still &= value == 0.0;
        }
        self.reads.moved();
        Ok(())
    }

    fn output_derivative(&mut self, _: &Clock, _: Role<B::Value>, _: u32) -> Result<f64, String> {
        Err("this model serves no output derivatives".to_string())
    }

    /// Checks the parameters together and places the plant at rest or on
    /// the periodic steady state of the start speed.
    fn initialize(&mut self, clock: &Clock, kind: Kind) -> Result<(), String> {
        self.reads.clear();
        let x = self.initial_state().map_err(|e| e.to_string())?;
        self.motion = Motion {
            x: x.as_slice().to_vec(),
            angle: 0.0,
            rotation: 0.0,
        };
        self.squares = RunningSquares::zero(Y);
        let begin = rms_begin(self.values.rms_start, clock);
        self.counting = kind == Kind::ModelExchange && clock.start_time >= begin;
        self.reads.clear();
        Ok(())
    }

    /// A step that would leave the state (and so the outputs, see
    /// [`crate::fmi2::engine::STATE_LIMIT`]) non-finite is refused and changes nothing.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String> {
        let now = clock.time;
        let crank = self.values.crank_step(h)?;
        let inputs = &self.values.inputs;
        inputs.check_step(h, input_name::<B, N, U, Y, R>)?;
        let still = self.still;
        let raw = (!still).then(|| {
            (
                SVector::<f64, R>::from_column_slice(&inputs.value),
                SVector::<f64, R>::from_column_slice(&inputs.rate),
            )
        });
        // The part of the step before rms.startTime is not counted.
        let uncounted = uncounted(self.values.rms_start, clock, h);
        let mut x = SVector::<f64, N>::from_column_slice(&self.motion.x);
        let mut angle = self.motion.angle;
        let Built { plant, core } = self.built().map_err(|e| e.to_string())?;
        let ramp = raw.map(|(value, rate)| InputRamp {
            value: plant.input(&value),
            rate: plant.input(&rate),
        });
        let solver = |omega: f64| -> Result<PeriodicCoefficients<N, Y>, ModelError> {
            plant.periodic_coefficients(omega)
        };
        let mut integral = [0.0; Y];
        if uncounted > 0.0 {
            core.step(
                &mut x,
                &mut angle,
                uncounted,
                crank.law,
                ramp.as_ref(),
                None,
                Some(&solver),
            )
            .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let law = crank.law.after(uncounted);
            let ramp = ramp.map(|r| InputRamp {
                value: r.value + r.rate * uncounted,
                rate: r.rate,
            });
            core.step(
                &mut x,
                &mut angle,
                h - uncounted,
                law,
                ramp.as_ref(),
                Some(&mut integral),
                Some(&solver),
            )
            .map_err(|e| e.to_string())?;
        }
        if !(bounded(x.iter()) && integral.iter().all(|v| v.is_finite())) {
            return Err(format!(
                "the step from {now} s by {h} s gives a state that is not finite; \
                 nothing was changed"
            ));
        }
        self.values.advance(&crank, h)?;
        self.still = self.values.inputs.is_still();
        self.motion.x.copy_from_slice(x.as_slice());
        self.motion.angle = angle;
        self.motion.rotation += crank.law.at(h).0;
        self.squares.add(&integral);
        self.reads.moved();
        Ok(())
    }

    fn state_count() -> usize {
        let crank = usize::from(B::interface().reference_of(&Role::CrankRotation).is_some());
        N + crank + Y
    }

    fn states(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String> {
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let c = self.crank_states();
        out[..N].copy_from_slice(x.as_slice());
        if self.crank {
            out[N] = if clock.is_initialised() {
                self.motion.rotation
            } else {
                0.0
            };
        }
        out[N + c..].copy_from_slice(&self.squares.integral);
        Ok(())
    }

    fn set_states(&mut self, values: &[f64]) -> Result<(), String> {
        Self::check_me_states(values)?;
        let c = self.crank_states();
        self.motion.x.copy_from_slice(&values[..N]);
        if self.crank {
            self.motion.rotation = values[N];
            self.motion.angle = values[N].rem_euclid(TAU);
            if self.motion.angle >= TAU {
                self.motion.angle = 0.0;
            }
        }
        self.squares.set(&values[N + c..]);
        self.reads.moved();
        Ok(())
    }

    #[inline]
    fn derivatives(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String> {
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let force = self.force(clock).map_err(|e| e.to_string())?;
        let u = self.plant_input().map_err(|e| e.to_string())?;
        let counting = self.counts(clock);
        let omega = self.omega();
        let (crank, c) = (self.crank, self.crank_states());
        let plant = &self.built().map_err(|e| e.to_string())?.plant;
        let sys = &plant.system;
        let mut dx = mat_vec(&sys.system, &x) + mat_vec(&sys.force_input, &force);
        if let Some(u) = &u {
            dx += mat_vec(&sys.input, u);
        }
        out[..N].copy_from_slice(dx.as_slice());
        if crank {
            out[N] = omega;
        }
        let squares = &mut out[N + c..];
        if counting {
            let y = Self::squared_outputs(plant, &x, &force, u.as_ref());
            for (rate, y) in squares.iter_mut().zip(y.iter()) {
                *rate = y * y;
            }
        } else {
            squares.iter_mut().for_each(|r| *r = 0.0);
        }
        Ok(())
    }

    fn nominals(&mut self, _: &Clock, out: &mut [f64]) -> Result<(), String> {
        let (crank, c) = (self.crank, self.crank_states());
        let plant = &self.built().map_err(|e| e.to_string())?.plant;
        out[..N].copy_from_slice(plant.nominal.as_slice());
        if crank {
            // One radian: the crank turns continuously, its error matters in radians.
            out[N] = 1.0;
        }
        out[N + c..].copy_from_slice(&plant.square_nominal);
        Ok(())
    }

    fn time_changed(&mut self) {
        self.reads.moved();
    }

    fn new_discrete_states(&mut self, clock: &Clock) -> EventInfo {
        let begin = rms_begin(self.values.rms_start, clock);
        // A master's time may fall short of the event time by rounding.
        let tolerance = 1e-13 * begin.abs().max(1.0);
        if clock.time >= begin - tolerance {
            self.counting = true;
        }
        self.reads.moved();
        EventInfo {
            next_time_event: (!self.counting).then_some(begin),
        }
    }

    fn directional_derivative(
        &mut self,
        clock: &Clock,
        kind: Kind,
        unknowns: &[Role<B::Value>],
        knowns: &[(Role<B::Value>, f64)],
        out: &mut [f64],
    ) -> Result<(), String> {
        let initialising = !clock.is_initialised();
        let mut dx = SVector::<f64, N>::zeros();
        let (mut drot, mut dspeed, mut drate) = (0.0, 0.0, 0.0);
        let mut dsquares = [0.0; Y];
        let mut dr = SVector::<f64, R>::zeros();
        let interface = B::interface();
        for (role, seed) in knowns {
            let state_known = kind == Kind::ModelExchange && !initialising;
            match role {
                Role::CrankSpeed => dspeed += seed,
                Role::CrankSpeedRate => drate += seed,
                Role::Input(k) => dr[usize::from(*k)] += seed,
                Role::State(k) if state_known => dx[usize::from(*k)] += seed,
                Role::CrankRotation if state_known => drot += seed,
                Role::SquareIntegral(k) if state_known => dsquares[usize::from(*k)] += seed,
                other => {
                    return Err(format!(
                        "{} is not a known here: the knowns are the inputs{}",
                        name_of(interface, *other),
                        if kind == Kind::ModelExchange {
                            " and, after initialisation, the continuous states"
                        } else {
                            ""
                        }
                    ))
                }
            }
        }
        if initialising && self.values.start_mode == StartMode::Periodic && self.crank {
            dx += self.periodic_start_tangent().map_err(|e| e.to_string())? * (TAU * dspeed);
        }
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let (sin, cos) = self.angle(clock).sin_cos();
        let (omega, alpha) = (self.omega(), self.alpha());
        let u = self.plant_input().map_err(|e| e.to_string())?;
        let counting = self.counts(clock);
        let duration = self.duration(clock);
        let squares = self.squares.clone();
        let plant = &self.built().map_err(|e| e.to_string())?.plant;
        let (force, dforce) = match &plant.system.excitation {
            Some(excitation) => {
                let jacobian = excitation.force_jacobian(sin, cos, omega, alpha);
                let seed = nalgebra::Vector3::new(drot, TAU * dspeed, TAU * drate);
                (
                    excitation.force_trig(sin, cos, omega, alpha),
                    jacobian * seed,
                )
            }
            None => (SVector::zeros(), SVector::zeros()),
        };
        let du = plant.input(&dr);
        let group_tangent = |g: usize| plant.groups[g].at(&dx, Some(&dforce), Some(&du));
        for (role, slot) in unknowns.iter().zip(out.iter_mut()) {
            *slot = match role {
                Role::State(k) => dx[usize::from(*k)],
                Role::Output(g, r) => group_tangent(usize::from(*g))[usize::from(*r)],
                Role::CrankAngle | Role::CrankRotation => drot,
                Role::CrankRotationRate => TAU * dspeed,
                Role::SquareIntegral(k) => dsquares[usize::from(*k)],
                Role::SquareRate(k) => {
                    if counting {
                        let k = usize::from(*k);
                        let (g, row) = Self::squared_row(k);
                        let y = plant.groups[g].at(&x, Some(&force), u.as_ref())[row];
                        2.0 * y * group_tangent(g)[row]
                    } else {
                        0.0
                    }
                }
                Role::Rms(k) => {
                    let k = usize::from(*k);
                    let rms = squares.rms(k, duration);
                    if rms > 0.0 {
                        dsquares[k] / (2.0 * rms * duration)
                    } else {
                        0.0
                    }
                }
                Role::CombinedRms(first, count) => {
                    let range = usize::from(*first)..usize::from(*first) + usize::from(*count);
                    let combined = squares.combined(range.clone(), duration);
                    if combined > 0.0 {
                        range.map(|k| dsquares[k]).sum::<f64>() / (2.0 * combined * duration)
                    } else {
                        0.0
                    }
                }
                Role::Value(value) => B::value_tangent(plant, *value, &x, &dx),
                other => {
                    return Err(format!(
                        "{} is not an unknown: the unknowns are the outputs, the state \
                         derivatives and (in initialisation) the initial unknowns",
                        name_of(interface, *other)
                    ))
                }
            };
        }
        Ok(())
    }

    fn save(&self) -> LinearState {
        LinearState {
            values: self.values.clone(),
            motion: self.motion.clone(),
            squares: self.squares.clone(),
            counting: self.counting,
        }
    }

    /// After initialisation the parameters must form a valid model whose
    /// outputs at the saved state are finite.
    fn restore(saved: LinearState, clock: &Clock) -> Result<Self, String> {
        let corrupted = |why: String| format!("corrupted FMU state: {why}");
        saved.values.check(R).map_err(corrupted)?;
        let m = &saved.motion;
        if m.x.len() != N
            || !bounded(m.x.iter().chain([&m.rotation]))
            || !(0.0..TAU).contains(&m.angle)
        {
            return Err(corrupted(
                "the motion is not finite or the crank angle is outside [0, 2 pi)".to_string(),
            ));
        }
        let duration = rms_duration(saved.values.rms_start, clock);
        saved
            .squares
            .check(Y, duration, clock.is_initialised())
            .map_err(corrupted)?;
        if !clock.is_initialised() && (m.x.iter().any(|v| *v != 0.0) || m.rotation != 0.0) {
            return Err(corrupted(BEFORE_INITIALISATION.to_string()));
        }
        let mut engine = Self::fresh();
        engine.still = saved.values.inputs.is_still();
        engine.values = saved.values;
        engine.motion = saved.motion;
        engine.squares = saved.squares;
        engine.counting = saved.counting;
        if !clock.is_initialised() {
            return Ok(engine);
        }
        engine
            .built()
            .map_err(|e| format!("the saved parameters are refused: {e}"))?;
        for g in 0..B::GROUPS.len() {
            let values = engine.group(clock, g).map_err(|e| e.to_string())?;
            if !values.iter().all(|v| v.is_finite()) {
                return Err("the saved state gives outputs that are not finite".to_string());
            }
        }
        Ok(engine)
    }
}
