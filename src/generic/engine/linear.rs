//! The engine of every linear block: the plant `x' = A x + B_F F + B_u u`
//! of [`LinearBlock::plant`] served as Co-Simulation (exact steps through the
//! physics crate's integration core, with input ramps and the split at
//! `rms.startTime`) and as Model Exchange (the state vector `[x; crank
//! rotation; square integrals]`, its derivatives and nominals, the RMS start
//! as a time event), the output groups computed alone when first read and
//! kept until a value changes, exact directional derivatives, FMU states.
//!
//! On the periodic steady state at constant speed with no input (the
//! Co-Simulation start by default) a step moves only the crank angle and
//! adds the periodic square integrals; the state, when read, is the periodic
//! solution at that angle and the square-integrated outputs come from their
//! own periodic coefficients: the bits of the full step, at a fraction of
//! its work.

use std::f64::consts::TAU;
use std::marker::PhantomData;

use compressor_physics::blocks::{Interface, LinearBlock, LinearPlant, Role, Setting};
use compressor_physics::model::excitation::Excitation;
use compressor_physics::model::linear::{InputRamp, LinearCore, PeriodicCoefficients, StepSquares};
use compressor_physics::model::{ModelError, StartMode};
use nalgebra::{Const, DimMin, SMatrix, SVector};
use num_complex::Complex64;

use crate::generic::clock::{Clock, BEFORE_INITIALISATION};
use crate::generic::engine::squares::{rms_begin, rms_duration, uncounted, RunningSquares};
use crate::generic::engine::values::{check_parameter_changes, Values};
use crate::generic::engine::{bounded, name_of, Engine, EventInfo, STATE_LIMIT};
use crate::generic::machine::Kind;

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
    /// Co-Simulation: the crank speed [rad/s] of the periodic solution the
    /// state lies on exactly, when it does.
    pub periodic: Option<f64>,
    /// The crank's trigonometric state (the integration core's).
    pub trig: (f64, f64, f64, u32),
}

/// What one instant's reads have computed, each kept until a value changes.
#[derive(Clone, Debug)]
struct Reads<const N: usize> {
    /// The state when it is not kept: before initialisation the state the
    /// run starts from, on the periodic solution the solution's.
    state: Option<SVector<f64, N>>,
    /// The output groups.
    groups: Vec<Option<[f64; 6]>>,
    /// The square integrals with the core's pending steps.
    squares: Option<RunningSquares>,
}

impl<const N: usize> Reads<N> {
    /// Drops everything.
    #[inline]
    fn clear(&mut self) {
        self.state = None;
        self.squares = None;
        self.outputs_changed();
    }

    /// Drops the output groups (an input changed, not the state).
    #[inline]
    fn outputs_changed(&mut self) {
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
    /// The plant state (not kept while `periodic` is set).
    x: SVector<f64, N>,
    /// The crank angle in [0, 2 pi) (Co-Simulation) [rad].
    angle: f64,
    /// The crank angle turned since the start [rad].
    rotation: f64,
    /// Co-Simulation: the crank speed [rad/s] of the periodic solution the
    /// state lies on exactly, when it does.
    periodic: Option<f64>,
    squares: RunningSquares,
    counting: bool,
    built: Option<Box<Built<B::Model, N, U, Y, R>>>,
    reads: Reads<N>,
    /// Whether every raw input and its derivative is zero (the plant input
    /// then takes the path without one).
    still: bool,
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

/// Whether a crank drives the block: its force enters an output group (and
/// its table has the crank rotation among the states).
fn has_crank<
    B: LinearBlock<N, U, Y, R>,
    const N: usize,
    const U: usize,
    const Y: usize,
    const R: usize,
>() -> bool {
    B::GROUPS.iter().any(|g| g.crank)
}

impl<B, const N: usize, const U: usize, const Y: usize, const R: usize> LinearEngine<B, N, U, Y, R>
where
    B: LinearBlock<N, U, Y, R>,
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The number of Model Exchange states before the square integrals.
    fn crank_states() -> usize {
        usize::from(has_crank::<B, N, U, Y, R>())
    }

    /// The plant and its integrator for the current parameters, built when missing.
    #[inline]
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

    /// Keeps the state explicitly again (the periodic solution it lies on
    /// gives it), before anything changes that solution.
    fn materialize(&mut self) -> Result<(), ModelError> {
        let Some(omega) = self.periodic.take() else {
            return Ok(());
        };
        let angle = self.angle;
        let x = self
            .built
            .as_ref()
            .and_then(|b| b.core.periodic_state_at(omega, angle))
            .ok_or_else(|| {
                ModelError::InvalidRequest("the periodic solution of the state is gone".to_string())
            })?;
        self.x = x;
        Ok(())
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
        let Built { plant, core } = self.built()?;
        match mode {
            StartMode::Periodic if has_crank::<B, N, U, Y, R>() => {
                let solver = |omega: f64| plant.periodic_coefficients(omega);
                core.periodic_state(omega, 0.0, Some(&solver))
            }
            _ => Ok(SVector::zeros()),
        }
    }

    /// The plant state now; before initialisation the initial state, on the
    /// periodic solution the solution's, kept until a value changes.
    #[inline]
    fn state(&mut self, clock: &Clock) -> Result<SVector<f64, N>, ModelError> {
        if clock.is_initialised() && self.periodic.is_none() {
            return Ok(self.x);
        }
        match self.reads.state {
            Some(x) => Ok(x),
            None => self.state_not_kept(clock),
        }
    }

    #[cold]
    #[inline(never)]
    fn state_not_kept(&mut self, clock: &Clock) -> Result<SVector<f64, N>, ModelError> {
        let x = match self.periodic {
            Some(omega) if clock.is_initialised() => {
                let angle = self.angle;
                self.built()?
                    .core
                    .periodic_state_at(omega, angle)
                    .ok_or_else(|| {
                        ModelError::InvalidRequest(
                            "the periodic solution of the state is gone".to_string(),
                        )
                    })?
            }
            _ => self.initial_state()?,
        };
        self.reads.state = Some(x);
        Ok(x)
    }

    /// The crank angle the force sees now [rad]: Co-Simulation's, Model
    /// Exchange's rotation (the start's before initialisation).
    #[inline]
    fn crank_angle(&self, clock: &Clock) -> f64 {
        match (clock.is_initialised(), clock.kind) {
            (false, _) => 0.0,
            (true, Kind::CoSimulation) => self.angle,
            (true, Kind::ModelExchange) => self.rotation,
        }
    }

    /// The plant input now, `None` while every raw input is zero.
    #[inline]
    fn plant_input(&mut self) -> Result<Option<SVector<f64, U>>, ModelError> {
        if self.still {
            return Ok(None);
        }
        let r = SVector::<f64, R>::from_column_slice(&self.values.inputs.value);
        Ok(Some(self.built()?.plant.input(&r)))
    }

    /// The crank force now (zero without a crank).
    #[inline]
    fn force(&mut self, clock: &Clock) -> Result<SVector<f64, 2>, ModelError> {
        let angle = self.crank_angle(clock);
        let (omega, alpha) = (self.omega(), self.alpha());
        let built = self.built()?;
        let (sin, cos) = built.core.sin_cos(angle);
        Ok(built.plant.force(sin, cos, omega, alpha))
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

    /// The first square-integrated output of group `g`, when its rows are.
    fn squared_offset(g: usize) -> Option<usize> {
        let first: usize = B::GROUPS[..g].iter().map(|s| usize::from(s.rows)).sum();
        (first + usize::from(B::GROUPS[g].rows) <= Y).then_some(first)
    }

    #[inline(never)]
    fn compute_group(&mut self, clock: &Clock, g: usize) -> Result<[f64; 6], ModelError> {
        // On the periodic solution with no input and no crank acceleration,
        // a square-integrated group's rows come from their coefficients.
        if let (Some(omega), true, true, Some(first)) = (
            self.periodic,
            self.still,
            self.values.crank.rate_now == 0.0,
            Self::squared_offset(g),
        ) {
            let angle = self.angle;
            let mut values = [0.0; 6];
            let rows = first..first + usize::from(B::GROUPS[g].rows);
            if self
                .built()?
                .core
                .periodic_output_at(omega, angle, rows, &mut values)
            {
                self.reads.groups[g] = Some(values);
                return Ok(values);
            }
        }
        let x = self.state(clock)?;
        let force = self.force(clock)?;
        let u = self.plant_input()?;
        let built = self.built()?;
        let values = built.plant.groups[g].at(&x, Some(&force), u.as_ref());
        self.reads.groups[g] = Some(values);
        Ok(values)
    }

    /// The square integrals now: the running ones with the steps the core
    /// sums in parts and has not evaluated yet (nothing changes: reads do
    /// not move the rounding of later steps), kept until the next step.
    fn square_integrals(&mut self) -> &RunningSquares {
        let squares = match self.reads.squares.take() {
            Some(kept) => kept,
            None => {
                let mut squares = self.squares.clone();
                if let Some(built) = &self.built {
                    let unsettled = built.core.unsettled_squares();
                    for (total, value) in squares.integral.iter_mut().zip(&unsettled) {
                        *total += value;
                    }
                }
                squares
            }
        };
        self.reads.squares.insert(squares)
    }

    /// Evaluates the core's pending square integrals into the running ones
    /// (before the core is dropped or the state saved).
    fn settle_squares(&mut self) {
        if let Some(built) = self.built.as_mut() {
            built.core.settle_squares();
            if let Some(settled) = built.core.take_settled_squares() {
                self.squares.add(&settled);
                self.reads.squares = None;
            }
        }
    }

    /// The time-average RMS values cover so far [s].
    fn duration(&self, clock: &Clock) -> f64 {
        rms_duration(self.values.rms_start, clock)
    }

    fn compute(&mut self, clock: &Clock, role: Role<B::Value>) -> Result<f64, ModelError> {
        if let Some(value) = self.values.read(role) {
            return Ok(value);
        }
        let index = usize::from;
        Ok(match role {
            Role::Time => clock.time,
            Role::State(k) => self.state(clock)?[index(k)],
            Role::Output(g, r) => self.group(clock, index(g))?[index(r)],
            Role::CrankAngle => match clock.kind {
                Kind::CoSimulation => self.crank_angle(clock),
                Kind::ModelExchange => wrapped(self.crank_angle(clock)),
            },
            Role::CrankRotation => {
                if clock.is_initialised() {
                    self.rotation
                } else {
                    0.0
                }
            }
            Role::CrankRotationRate => self.omega(),
            Role::SquareIntegral(k) => self.square_integrals().integral[index(k)],
            Role::SquareRate(k) => {
                if self.counts(clock) {
                    let (g, row) = Self::squared_row(index(k));
                    self.group(clock, g)?[row].powi(2)
                } else {
                    0.0
                }
            }
            Role::Rms(k) => {
                let duration = self.duration(clock);
                self.square_integrals().rms(index(k), duration)
            }
            Role::CombinedRms(first, count) => {
                let first = index(first);
                let duration = self.duration(clock);
                self.square_integrals()
                    .combined(first..first + index(count), duration)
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
                Excitation::Crank { .. } if omega != 0.0 => 2.0 / omega,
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

    /// The general Co-Simulation step: the core's exact step of the state
    /// from `x`, split at the RMS start.
    fn step_general(
        &mut self,
        clock: &Clock,
        h: f64,
        law: compressor_physics::model::linear::SpeedLaw,
        integral: &mut StepSquares<N, Y>,
    ) -> Result<(SVector<f64, N>, f64), String> {
        self.materialize().map_err(|e| e.to_string())?;
        let inputs = &self.values.inputs;
        let raw = (!self.still).then(|| {
            (
                SVector::<f64, R>::from_column_slice(&inputs.value),
                SVector::<f64, R>::from_column_slice(&inputs.rate),
            )
        });
        let uncounted = uncounted(self.values.rms_start, clock, h);
        let (mut x, mut angle) = (self.x, self.angle);
        let Built { plant, core } = self.built().map_err(|e| e.to_string())?;
        let ramp = raw.map(|(value, rate)| InputRamp {
            value: plant.input(&value),
            rate: plant.input(&rate),
        });
        let solver = |omega: f64| -> Result<PeriodicCoefficients<N, Y>, ModelError> {
            plant.periodic_coefficients(omega)
        };
        if uncounted > 0.0 {
            core.step(
                &mut x,
                &mut angle,
                uncounted,
                law,
                ramp.as_ref(),
                None,
                Some(&solver),
            )
            .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let ramp = ramp.map(|r| InputRamp {
                value: r.value + r.rate * uncounted,
                rate: r.rate,
            });
            core.step_in_parts(
                &mut x,
                &mut angle,
                h - uncounted,
                law.after(uncounted),
                ramp.as_ref(),
                integral,
                Some(&solver),
            )
            .map_err(|e| e.to_string())?;
        }
        Ok((x, angle))
    }

    /// The Co-Simulation step on the periodic solution at `omega`: only the
    /// angle moves, split at the RMS start.
    fn step_periodic(
        &mut self,
        clock: &Clock,
        h: f64,
        omega: f64,
        parts: &mut StepSquares<N, Y>,
    ) -> Result<f64, String> {
        let uncounted = uncounted(self.values.rms_start, clock, h);
        let mut angle = self.angle;
        let Built { plant, core } = self.built().map_err(|e| e.to_string())?;
        let solver = |omega: f64| -> Result<PeriodicCoefficients<N, Y>, ModelError> {
            plant.periodic_coefficients(omega)
        };
        if uncounted > 0.0 {
            core.step_on_periodic(&mut angle, uncounted, omega, None, Some(&solver))
                .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let mut integral = [0.0; Y];
            core.step_on_periodic(
                &mut angle,
                h - uncounted,
                omega,
                Some(&mut integral),
                Some(&solver),
            )
            .map_err(|e| e.to_string())?;
            *parts = StepSquares::direct(integral);
        }
        Ok(angle)
    }
}

/// An angle in [0, 2 pi).
fn wrapped(angle: f64) -> f64 {
    let wrapped = angle.rem_euclid(TAU);
    if wrapped >= TAU {
        0.0
    } else {
        wrapped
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
        LinearEngine {
            values: Values::fresh(R),
            x: SVector::zeros(),
            angle: 0.0,
            rotation: 0.0,
            periodic: None,
            squares: RunningSquares::zero(Y),
            counting: false,
            built: None,
            reads: Reads {
                state: None,
                groups: vec![None; B::GROUPS.len()],
                squares: None,
            },
            still: true,
            block: PhantomData,
        }
    }

    #[inline]
    fn read(&mut self, clock: &Clock, role: Role<B::Value>) -> Result<f64, String> {
        let result = match role {
            Role::Output(g, r) => match self.reads.groups.get(usize::from(g)) {
                Some(Some(values)) => return Ok(values[usize::from(r)]),
                _ => self.group(clock, usize::from(g)).map(|v| v[usize::from(r)]),
            },
            _ => self.compute(clock, role),
        };
        result.map_err(|e| e.to_string())
    }

    fn check_combination(&self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        check_parameter_changes(&self.values.params, changes, B::plant)
    }

    fn write(&mut self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        let state_depends = changes.iter().any(|(role, value)| match role {
            Role::Parameter(p) => self.values.params[*p] != *value,
            Role::CrankSpeed => self.values.speed() != *value,
            Role::Setting(Setting::StartMode) => true,
            _ => false,
        });
        if state_depends {
            // The state is kept explicitly before its periodic solution moves.
            self.materialize().map_err(|e| e.to_string())?;
        }
        // A non-zero input (or rate) ends rest before anything is written.
        self.still &= changes
            .iter()
            .all(|(role, value)| !matches!(role, Role::Input(_)) || *value == 0.0);
        for (role, value) in changes {
            if self.values.write(*role, *value)? {
                // The pending square integrals need the plant they were summed with.
                self.settle_squares();
                self.built = None;
            }
        }
        if state_depends {
            self.reads.clear();
        } else {
            self.reads.outputs_changed();
        }
        Ok(())
    }

    fn write_raw_inputs(&mut self, inputs: &[(u8, f64)]) -> Result<(), String> {
        self.values
            .inputs
            .write(inputs, &mut self.still, |v| &mut v.value)?;
        self.reads.outputs_changed();
        Ok(())
    }

    fn set_raw_input_rates(&mut self, rates: &[(u8, f64)]) -> Result<(), String> {
        self.values
            .inputs
            .write(rates, &mut self.still, |v| &mut v.rate)?;
        self.reads.outputs_changed();
        Ok(())
    }

    /// The first derivatives of `crank.speed` [Hz/s], `crank.speedRate`
    /// [Hz/s2] or raw inputs for the next step only. An input ramps
    /// linearly over that step; afterwards it reads the ramp's end value
    /// until the importer sets it again.
    fn set_input_derivatives(&mut self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        // A non-zero input (or rate) ends rest before anything is written.
        self.still &= changes
            .iter()
            .all(|(role, value)| !matches!(role, Role::Input(_)) || *value == 0.0);
        for (role, value) in changes {
            self.values.set_input_derivative(*role, *value)?;
        }
        self.reads.outputs_changed();
        Ok(())
    }

    fn output_derivative(&mut self, _: &Clock, _: Role<B::Value>, _: u32) -> Result<f64, String> {
        Err("this model serves no output derivatives".to_string())
    }

    /// Checks the parameters together and places the plant at rest or on
    /// the periodic steady state of the start speed.
    fn initialize(&mut self, clock: &Clock, kind: Kind) -> Result<(), String> {
        self.reads.clear();
        self.periodic = None;
        self.x = self.initial_state().map_err(|e| e.to_string())?;
        self.angle = 0.0;
        self.rotation = 0.0;
        let periodic =
            self.values.start_mode == StartMode::Periodic && has_crank::<B, N, U, Y, R>();
        if periodic && kind == Kind::CoSimulation {
            self.periodic = Some(self.omega());
        }
        self.squares = RunningSquares::zero(Y);
        if let Some(built) = self.built.as_mut() {
            built.core.discard_squares();
        }
        let begin = rms_begin(self.values.rms_start, clock);
        self.counting = kind == Kind::ModelExchange && clock.start_time >= begin;
        self.reads.clear();
        Ok(())
    }

    /// A step that would leave the state (and so the outputs, see
    /// [`STATE_LIMIT`]) non-finite is refused and changes nothing.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String> {
        let crank = self.values.crank_step(h)?;
        if !self.still {
            self.values
                .inputs
                .check_step(h, input_name::<B, N, U, Y, R>)?;
        }
        let mut integral = StepSquares::none();
        let on_periodic = self
            .periodic
            .filter(|omega| *omega == crank.law.omega && crank.law.is_constant() && self.still);
        match on_periodic {
            Some(omega) => self.angle = self.step_periodic(clock, h, omega, &mut integral)?,
            None => {
                let (x, angle) = self.step_general(clock, h, crank.law, &mut integral)?;
                if !(bounded(x.as_slice()) && integral.is_finite()) {
                    return Err(format!(
                        "the step from {} s by {h} s gives a state that is not finite; \
                         nothing was changed",
                        clock.time
                    ));
                }
                self.x = x;
                self.angle = angle;
            }
        }
        self.values.advance(&crank, h, !self.still)?;
        if !self.still {
            self.still = self.values.inputs.is_still();
        }
        self.rotation += crank.law.at(h).0;
        if let Some(built) = self.built.as_mut() {
            built.core.add_squares(&integral);
            if let Some(settled) = built.core.take_settled_squares() {
                self.squares.add(&settled);
            }
        }
        self.reads.clear();
        Ok(())
    }

    fn state_count() -> usize {
        N + Self::crank_states() + Y
    }

    fn states(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String> {
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let c = Self::crank_states();
        out[..N].copy_from_slice(x.as_slice());
        if c == 1 {
            out[N] = self.crank_angle(clock);
        }
        out[N + c..].copy_from_slice(&self.squares.integral);
        Ok(())
    }

    #[inline]
    fn set_states(&mut self, values: &[f64]) -> Result<(), String> {
        if !bounded(values) {
            return Err(format!(
                "a continuous state is not finite or exceeds {STATE_LIMIT:e}"
            ));
        }
        let c = Self::crank_states();
        self.periodic = None;
        self.x.copy_from_slice(&values[..N]);
        if c == 1 {
            self.rotation = values[N];
        }
        self.squares.set(&values[N + c..]);
        self.reads.clear();
        Ok(())
    }

    /// The plant's state is displacements, then velocities: the first half
    /// of its rates are the velocities, the second the acceleration groups.
    #[inline]
    fn derivatives(&mut self, clock: &Clock, out: &mut [f64]) -> Result<(), String> {
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let force = self.force(clock).map_err(|e| e.to_string())?;
        let u = self.plant_input().map_err(|e| e.to_string())?;
        let counting = self.counts(clock);
        let omega = self.omega();
        let c = Self::crank_states();
        let plant = &self.built().map_err(|e| e.to_string())?.plant;
        let half = N / 2;
        out[..half].copy_from_slice(&x.as_slice()[half..]);
        for (g, first) in B::ACCELERATIONS {
            let (g, first) = (usize::from(*g), usize::from(*first));
            let rows = usize::from(B::GROUPS[g].rows);
            let acceleration = plant.groups[g].at(&x, Some(&force), u.as_ref());
            out[first..first + rows].copy_from_slice(&acceleration[..rows]);
        }
        if c == 1 {
            out[N] = omega;
        }
        let squares = &mut out[N + c..];
        if counting {
            let mut first = 0;
            for (g, spec) in B::GROUPS.iter().enumerate() {
                if first >= Y {
                    break;
                }
                let rows = usize::from(spec.rows);
                let y = plant.groups[g].at(&x, Some(&force), u.as_ref());
                for (rate, y) in squares[first..first + rows].iter_mut().zip(&y[..rows]) {
                    *rate = y * y;
                }
                first += rows;
            }
        } else {
            squares.iter_mut().for_each(|r| *r = 0.0);
        }
        Ok(())
    }

    fn nominals(&mut self, _: &Clock, out: &mut [f64]) -> Result<(), String> {
        let c = Self::crank_states();
        let plant = &self.built().map_err(|e| e.to_string())?.plant;
        out[..N].copy_from_slice(plant.nominal.as_slice());
        if c == 1 {
            // One radian: the crank turns on, its error matters in radians.
            out[N] = 1.0;
        }
        out[N + c..].copy_from_slice(&plant.square_nominal);
        Ok(())
    }

    fn time_changed(&mut self) {
        self.reads.outputs_changed();
    }

    fn new_discrete_states(&mut self, clock: &Clock) -> EventInfo {
        let begin = rms_begin(self.values.rms_start, clock);
        // A master's time may fall short of the event time by rounding.
        let tolerance = 1e-13 * begin.abs().max(1.0);
        if clock.time >= begin - tolerance {
            self.counting = true;
        }
        self.reads.outputs_changed();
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
        let state_known = kind == Kind::ModelExchange && !initialising;
        for (role, seed) in knowns {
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
        if initialising
            && self.values.start_mode == StartMode::Periodic
            && has_crank::<B, N, U, Y, R>()
        {
            dx += self.periodic_start_tangent().map_err(|e| e.to_string())? * (TAU * dspeed);
        }
        let x = self.state(clock).map_err(|e| e.to_string())?;
        let angle = self.crank_angle(clock);
        let (omega, alpha) = (self.omega(), self.alpha());
        let u = self.plant_input().map_err(|e| e.to_string())?;
        let counting = self.counts(clock);
        let duration = self.duration(clock);
        let squares = self.square_integrals().clone();
        let built = self.built().map_err(|e| e.to_string())?;
        let (sin, cos) = built.core.sin_cos(angle);
        let plant = &built.plant;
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
                        let (g, row) = Self::squared_row(usize::from(*k));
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

    /// The core's pending square integrals are evaluated first, here and in
    /// the state alike: a restored run continues as this one does.
    fn save(&mut self) -> LinearState {
        self.settle_squares();
        // On the periodic solution the state is the solution's at the angle.
        let x = match self.periodic {
            Some(omega) => self
                .built
                .as_ref()
                .and_then(|b| b.core.periodic_state_at(omega, self.angle))
                .unwrap_or(self.x),
            None => self.x,
        };
        let trig = self
            .built
            .as_ref()
            .map_or((0.0, 0.0, 1.0, 0), |b| b.core.trig_state());
        LinearState {
            values: self.values.clone(),
            motion: Motion {
                x: x.as_slice().to_vec(),
                angle: self.angle,
                rotation: self.rotation,
            },
            squares: self.squares.clone(),
            counting: self.counting,
            periodic: self.periodic,
            trig,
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
            .check(
                Y,
                duration,
                clock.is_initialised(),
                clock.kind == Kind::ModelExchange,
            )
            .map_err(corrupted)?;
        if !clock.is_initialised() && (m.x.iter().any(|v| *v != 0.0) || m.rotation != 0.0) {
            return Err(corrupted(BEFORE_INITIALISATION.to_string()));
        }
        let mut engine = Self::fresh();
        engine.still = saved.values.inputs.is_still();
        engine.x = SVector::from_column_slice(&saved.motion.x);
        engine.angle = saved.motion.angle;
        engine.rotation = saved.motion.rotation;
        engine.values = saved.values;
        engine.squares = saved.squares;
        engine.counting = saved.counting;
        if !clock.is_initialised() {
            if saved.periodic.is_some() {
                return Err(corrupted(BEFORE_INITIALISATION.to_string()));
            }
            return Ok(engine);
        }
        let omega = engine.omega();
        let x = engine.x;
        let Built { plant, core } = engine
            .built()
            .map_err(|e| format!("the saved parameters are refused: {e}"))?;
        core.restore_trig(saved.trig)
            .map_err(|e| corrupted(e.to_string()))?;
        if let Some(periodic) = saved.periodic {
            // The state lies on the periodic solution at the crank speed.
            let solver = |w: f64| plant.periodic_coefficients(w);
            let on = periodic == omega
                && core
                    .periodic_state(omega, saved.motion.angle, Some(&solver))
                    .is_ok_and(|p| (p - x).norm() <= 1e-12 * p.norm().max(f64::MIN_POSITIVE));
            if !on {
                return Err(corrupted(
                    "the state is not on the periodic solution it is said to lie on".to_string(),
                ));
            }
            engine.periodic = Some(periodic);
        }
        for g in 0..B::GROUPS.len() {
            let values = engine.group(clock, g).map_err(|e| e.to_string())?;
            if !values.iter().all(|v| v.is_finite()) {
                return Err("the saved state gives outputs that are not finite".to_string());
            }
        }
        Ok(engine)
    }
}
