//! The CompressorSuspension binding: the compressor block on its springs in
//! a shell whose motion at B is an input (zero: the rigid shell), as the
//! generic FMI layer serves it.
//!
//! Inputs: `crank.speed` and the twelve `shell.*` values, each with its first
//! derivative over the next step. A step advances the state only; an output
//! group (the sensor acceleration, the CG acceleration, the base load) is
//! computed alone when first read and kept until a value changes.

use std::f64::consts::TAU;

use nalgebra::{Vector3, Vector6};

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::Clock;
use crate::fmi2::models::common::{self, bounded, omega_of, start_mode, CompressorReads};
use crate::fmi2::models::compressor_state::{CompressorState, MotionState, SHELL_INPUTS};
use crate::fmi2::models::compressor_variables::{
    self as variables, Derived, Input, Setting, Signal, Source,
};
use crate::fmi2::table::Variable;
use compressor_physics::model::params::{check_value, Param};
use compressor_physics::model::{
    Compressor as Physics, Integrator, ModelError, Outputs, ShellMotion, StartMode, State,
};

/// The compressor model of one instance.
pub struct Compressor {
    state: CompressorState,
    /// The assembled model for `state.params`, rebuilt after a parameter change.
    integrator: Option<Integrator>,
    /// Natural frequencies of that model [Hz], computed on first use.
    frequencies: Option<Vec<f64>>,
    /// The output groups now, each once read; dropped whenever a value changes.
    reads: Reads,
    /// Whether every shell input and its derivative is known to be zero (the
    /// rigid shell). False allows zeros too: the shell path gives a zero
    /// motion the rigid shell's bits, at more cost.
    shell_still: bool,
}

/// The output groups of one instant, each computed alone when first read
/// (the sensor acceleration without the base load, ...) with the bits of
/// [`Integrator::outputs_with_shell`].
type Reads = CompressorReads<State>;

fn reads_of(state: State, outputs: &Outputs) -> Reads {
    Reads {
        state: Some(state),
        sensor_acc: Some(outputs.sensor_acc),
        cg_acc: Some(outputs.cg_acc),
        base: Some(outputs.base),
    }
}

/// One output group of the integrator at a state, crank speed and
/// acceleration [rad/s, rad/s^2] and shell motion (`None`: the rigid shell).
type Group<T> = fn(&Integrator, &State, f64, f64, Option<&ShellMotion>) -> T;

/// Whether every output of one instant is finite: their sum is, unless one
/// is NaN or infinite (or they are so large that the sum overflows, which
/// is refused too).
fn outputs_are_finite(o: &Outputs) -> bool {
    let sum = o.sensor_acc.sum() + o.cg_acc.sum() + o.q.sum() + o.v.sum() + o.base.sum();
    sum.is_finite()
}

fn shell_input_name(k: usize) -> String {
    common::name_of(
        variables::table(),
        Source::Input(Input::ShellMotion(k as u8)),
    )
}

impl Compressor {
    /// The model's serialisable values (for tests).
    pub fn state(&self) -> &CompressorState {
        &self.state
    }

    /// The model for the current parameters, built when missing.
    fn integrator(&mut self) -> Result<&mut Integrator, ModelError> {
        let params = &self.state.params;
        common::built(&mut self.integrator, || {
            Integrator::new(&Physics::new(params)?)
        })
    }

    fn omega(&self) -> f64 {
        omega_of(self.state.params[Param::CrankSpeed])
    }

    fn alpha_now(&self) -> f64 {
        omega_of(self.state.speed_rate_now)
    }

    /// The state the run starts from with the current values.
    // Out of line: solving the start or the modes needs a large frame
    // that the reads of every step should not carry.
    #[cold]
    #[inline(never)]
    fn initial_state(&mut self, clock: &Clock) -> Result<State, ModelError> {
        let start = clock.start_time;
        let omega = self.omega();
        let mode = self.state.start_mode;
        let integrator = self.integrator()?;
        match mode {
            StartMode::Rest => Ok(State::rest(start)),
            StartMode::Periodic => State::periodic(integrator.model(), omega, start),
        }
    }

    /// The body's state now; before initialisation is done the initial
    /// state, kept until a value changes.
    fn current_state(&mut self, clock: &Clock) -> Result<State, ModelError> {
        common::state_now(
            self,
            clock,
            |m| &mut m.reads.state,
            |m| m.state.motion.state(clock.time),
            |m| m.initial_state(clock),
        )
    }

    /// The shell motion now, `None` while the shell is rigid.
    fn moving_shell(&self) -> Option<ShellMotion> {
        (!self.shell_still).then(|| self.state.shell_now())
    }

    /// Looks again whether the shell is still (after a step or a restore).
    fn shell_changed(&mut self) {
        self.shell_still = self.state.shell.is_still();
    }

    /// The output group `compute` now, kept in `slot` until a value changes.
    fn group<T: Copy>(
        &mut self,
        clock: &Clock,
        slot: fn(&mut Self) -> &mut Option<T>,
        compute: Group<T>,
    ) -> Result<T, ModelError> {
        common::read_once(self, slot, |m| {
            let state = m.current_state(clock)?;
            let (omega, alpha) = (m.omega(), m.alpha_now());
            let shell = m.moving_shell();
            Ok(compute(
                m.integrator()?,
                &state,
                omega,
                alpha,
                shell.as_ref(),
            ))
        })
    }

    // Out of line: solving the start or the modes needs a large frame
    // that the reads of every step should not carry.
    #[cold]
    #[inline(never)]
    fn derived(&mut self, which: Derived) -> Result<f64, ModelError> {
        if let Derived::NaturalFrequency(k) = which {
            let model = self.integrator()?.model().clone();
            return common::frequency(&mut self.frequencies, k, || {
                Ok(compressor_physics::model::modes(&model)
                    .iter()
                    .map(|m| m.frequency)
                    .collect())
            });
        }
        Ok(common::spring_value(self.integrator()?.model(), which))
    }

    fn signal(&mut self, clock: &Clock, signal: Signal) -> Result<f64, ModelError> {
        Ok(match signal {
            Signal::Rms(axis) => self.state.rms(clock, axis as usize),
            Signal::Objective => self
                .state
                .rms
                .combined(0..3, self.state.rms_duration(clock)),
            Signal::CrankAngle => self.current_state(clock)?.angle,
            Signal::SensorAcceleration(i) => {
                let sensor: Group<Vector3<f64>> =
                    |integrator, state, omega, alpha, shell| match shell {
                        Some(shell) => {
                            integrator.sensor_acceleration_with_shell(state, omega, alpha, shell)
                        }
                        None => integrator.sensor_acceleration(state, omega, alpha),
                    };
                self.group(clock, |m| &mut m.reads.sensor_acc, sensor)?[i as usize]
            }
            Signal::CgAcceleration(i) => {
                let cg: Group<Vector6<f64>> = |integrator, state, omega, alpha, shell| match shell {
                    Some(shell) => {
                        integrator.cg_acceleration_with_shell(state, omega, alpha, shell)
                    }
                    None => integrator.cg_acceleration(state, omega, alpha),
                };
                self.group(clock, |m| &mut m.reads.cg_acc, cg)?[i as usize]
            }
            Signal::CgDisplacement(i) => self.current_state(clock)?.q[i as usize],
            Signal::CgVelocity(i) => self.current_state(clock)?.v[i as usize],
            Signal::BaseLoad(i) => {
                let base: Group<Vector6<f64>> = |integrator, state, _, _, shell| match shell {
                    Some(shell) => integrator.base_load_with_shell(state, shell),
                    None => integrator.base_load(state),
                };
                self.group(clock, |m| &mut m.reads.base, base)?[i as usize]
            }
            Signal::MountExcursion => {
                let q = self.current_state(clock)?.q;
                self.integrator()?.model().mount_excursion(&q)
            }
            other => {
                return Err(ModelError::InvalidRequest(common::not_served(
                    Source::Signal(other),
                    variables::MODEL_IDENTIFIER,
                )))
            }
        })
    }

    /// The value of `source` now, computing its group when needed.
    #[inline(never)]
    fn compute(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        let value = match source {
            Source::Time => clock.time,
            Source::Parameter(p) => self.state.params[p],
            Source::Setting(Setting::StartMode) => f64::from(self.state.start_mode.value()),
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start,
            Source::Input(Input::ShellMotion(k)) => self.state.shell.value[k as usize],
            Source::Derived(d) => self.derived(d).map_err(|e| e.to_string())?,
            Source::Signal(s) => self.signal(clock, s).map_err(|e| e.to_string())?,
            Source::Input(Input::Load(_)) => {
                return Err(common::not_served(source, variables::MODEL_IDENTIFIER))
            }
        };
        Ok(value)
    }

    /// Forgets everything computed from the parameters.
    fn parameters_changed(&mut self) {
        self.integrator = None;
        self.frequencies = None;
        self.reads.clear();
    }
}

/// Every model value finite, in range and consistent with the clock. The
/// parameters were checked one by one while decoding; whether they form a
/// valid model is checked by building it.
fn check_saved(state: &CompressorState, clock: &Clock) -> Result<(), String> {
    common::check_rms_start(state.rms_start)?;
    common::check_speed_rates([state.speed_rate, state.speed_rate_now])?;
    check_value(Param::CrankSpeed, state.params[Param::CrankSpeed]).map_err(|e| e.to_string())?;
    state.shell.check(SHELL_INPUTS)?;
    if !state.motion.is_finite() || !(0.0..TAU).contains(&state.motion.angle) {
        return Err(
            "the body motion is not finite or the crank angle is outside [0, 2 pi)".to_string(),
        );
    }
    // start.mode needs no check here: decoding refuses a number that names no item.
    state
        .rms
        .check(3, state.rms_duration(clock), clock.is_initialised())
}

impl Binding for Compressor {
    type Source = Source;
    type Saved = CompressorState;

    const IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const DESCRIPTION: &'static str = crate::generated_description!("CompressorSuspension");
    const GUID: &'static str = crate::generated_guid!("CompressorSuspension");

    fn table() -> &'static [Variable<Source>] {
        variables::table()
    }

    fn fresh() -> Self {
        Compressor {
            state: CompressorState::fresh(),
            integrator: None,
            frequencies: None,
            reads: Reads::default(),
            shell_still: true,
        }
    }

    /// An output group already computed at this instant serves its value
    /// here; everything else is computed out of line ([`Compressor::compute`]).
    #[inline]
    fn read(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        let cached = match source {
            Source::Signal(Signal::SensorAcceleration(i)) => {
                self.reads.sensor_acc.map(|a| a[i as usize])
            }
            Source::Signal(Signal::CgAcceleration(i)) => self.reads.cg_acc.map(|a| a[i as usize]),
            Source::Signal(Signal::BaseLoad(i)) => self.reads.base.map(|a| a[i as usize]),
            _ => None,
        };
        match cached {
            Some(value) => Ok(value),
            None => self.compute(clock, source),
        }
    }

    fn validate(source: Source, value: f64) -> Result<(), String> {
        common::validate(source, value, || {
            common::name_of(variables::table(), source)
        })
    }

    fn check_combination(&self, changes: &[(Source, f64)]) -> Result<(), String> {
        common::check_parameter_changes(&self.state.params, changes, Physics::new)
    }

    fn write(&mut self, source: Source, value: f64) -> Result<(), String> {
        self.reads.clear();
        match source {
            Source::Parameter(p) => {
                if p == Param::CrankSpeed {
                    // A new input value: the speed holds unless a derivative is set.
                    self.state.speed_rate_now = self.state.speed_rate;
                }
                if common::write_parameter(&mut self.state.params, p, value)? {
                    self.parameters_changed();
                }
            }
            Source::Setting(Setting::StartMode) => {
                self.state.start_mode = start_mode(value).map_err(|e| e.to_string())?;
            }
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start = value,
            Source::Input(Input::ShellMotion(k)) => {
                self.state.shell.value[k as usize] = value;
                self.shell_still &= value == 0.0;
            }
            Source::Time | Source::Derived(_) | Source::Signal(_) | Source::Input(_) => {
                return Err("the variable cannot be set".to_string())
            }
        }
        Ok(())
    }

    /// The first derivative of `crank.speed` [Hz/s] or of a `shell.*` input
    /// for the next step only. The input ramps linearly over that step;
    /// afterwards it reads the ramp's end value (and the outputs use the
    /// speed ramp's rate) until the importer sets it again.
    fn set_input_derivative(&mut self, source: Source, value: f64) -> Result<(), String> {
        match source {
            Source::Parameter(Param::CrankSpeed) => {
                self.state.speed_rate = value;
                self.state.speed_rate_now = value;
            }
            Source::Input(Input::ShellMotion(k)) => {
                self.state.shell.rate[k as usize] = value;
                self.shell_still &= value == 0.0;
            }
            _ => return Err("only crank.speed and shell.* are inputs".to_string()),
        }
        self.reads.clear();
        Ok(())
    }

    /// Checks the parameters together and places the body at rest or on the
    /// periodic steady state of the start speed.
    fn initialize(&mut self, clock: &Clock) -> Result<(), String> {
        let start = self.initial_state(clock).map_err(|e| e.to_string())?;
        self.state.motion = MotionState::from(&start);
        self.state.rms = common::RunningSquares::zero(3);
        self.reads.clear();
        Ok(())
    }

    /// A step that would leave the state (and so the outputs, see
    /// [`common::STATE_LIMIT`]) non-finite is refused and changes nothing.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String> {
        let now = clock.time;
        let speed = self.state.params[Param::CrankSpeed];
        let rate = self.state.speed_rate;
        let end_speed = common::speed_ramp(speed, rate, h)?;
        // The rigid shell takes the library's path without an input (the
        // path a zero shell motion takes too, at less cost).
        let shell = if self.shell_still {
            None
        } else {
            self.state.shell.check_step(h, shell_input_name)?;
            Some(self.state.shell_motion())
        };
        let (omega, alpha) = (omega_of(speed), omega_of(rate));
        // The part of the step before rms.startTime is not counted.
        let uncounted = common::uncounted(self.state.rms_start, clock, h);
        let mut state = self.state.motion.state(now);
        let integrator = self.integrator().map_err(|e| e.to_string())?;
        let mut integral = [0.0; 3];
        if uncounted > 0.0 {
            integrator
                .step_into(&mut state, uncounted, omega, alpha, shell.as_ref(), None)
                .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let (rest, omega) = (h - uncounted, omega + alpha * uncounted);
            let shell = shell.map(|s| s.after(uncounted));
            integrator
                .step_into(
                    &mut state,
                    rest,
                    omega,
                    alpha,
                    shell.as_ref(),
                    Some(&mut integral),
                )
                .map_err(|e| e.to_string())?;
        }
        let motion = MotionState::from(&state);
        if !(bounded(motion.q.iter().chain(&motion.v)) && integral.iter().all(|x| x.is_finite())) {
            return Err(format!(
                "the step from {now} s by {h} s gives a state that is not finite; \
                 nothing was changed"
            ));
        }
        // The inputs followed their derivatives over the step: the FMU's values
        // are now the ramps' ends, until the importer sets them again.
        if rate != 0.0 {
            self.state
                .params
                .set(Param::CrankSpeed, end_speed)
                .map_err(|e| e.to_string())?;
        }
        if shell.is_some() {
            self.state.shell.advance(h);
            self.shell_changed();
        }
        self.state.motion = motion;
        self.state.speed_rate_now = rate;
        self.state.speed_rate = 0.0;
        self.state.rms.add(&integral);
        self.reads.clear();
        Ok(())
    }

    fn save(&self) -> CompressorState {
        self.state.clone()
    }

    /// After initialisation the parameters must form a valid model whose
    /// outputs at the saved state are finite.
    fn restore(state: CompressorState, clock: &Clock) -> Result<Self, String> {
        check_saved(&state, clock).map_err(|why| format!("corrupted FMU state: {why}"))?;
        let mut model = Compressor {
            state,
            integrator: None,
            frequencies: None,
            reads: Reads::default(),
            shell_still: true,
        };
        model.shell_changed();
        if !clock.is_initialised() {
            return Ok(model);
        }
        let refused = |e: ModelError| format!("the saved parameters are refused: {e}");
        let integrator = Integrator::new(&Physics::new(&model.state.params).map_err(refused)?)
            .map_err(refused)?;
        let state = model.state.motion.state(clock.time);
        let outputs = integrator.outputs_with_shell(
            &state,
            model.omega(),
            model.alpha_now(),
            &model.state.shell_now(),
        );
        let motion = &model.state.motion;
        if !(outputs_are_finite(&outputs) && bounded(motion.q.iter().chain(&motion.v))) {
            return Err("the saved state gives outputs that are not finite".to_string());
        }
        model.integrator = Some(integrator);
        model.reads = reads_of(state, &outputs);
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use std::cell::RefCell;
    use std::rc::Rc;

    use super::*;
    use crate::fmi2::instance::{Fmu, Instance, LogSink};
    use crate::fmi2::machine::Phase;
    use crate::fmi2::snapshot::{self, MAX_STATE_BYTES};
    use crate::fmi2::table::CallKind;

    type Fmu2 = Instance<Compressor>;

    fn instance() -> (Fmu2, Rc<RefCell<Vec<String>>>) {
        let messages = Rc::new(RefCell::new(Vec::new()));
        let sink = messages.clone();
        let log: LogSink = Box::new(move |_, _, m| sink.borrow_mut().push(m.to_string()));
        (Instance::new("test", log, false), messages)
    }

    fn vr(name: &str) -> u32 {
        variables::value_reference(name).unwrap()
    }

    fn set(
        i: &mut Fmu2,
        kind: CallKind,
        vrs: &[u32],
        values: &[f64],
    ) -> crate::fmi2::status::CallResult {
        let function = format!("fmi2Set{}", kind.name());
        i.set(&function, kind, vrs, &|k| values[k])
    }

    fn get_real(i: &mut Fmu2, vrs: &[u32], out: &mut [f64]) {
        i.get("fmi2GetReal", CallKind::Real, vrs, out).unwrap();
    }

    fn started() -> Fmu2 {
        let (mut i, _) = instance();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    /// Encodes `clock` and `state` as an FMU state, with a valid checksum.
    fn bytes_of(clock: &Clock, state: &CompressorState) -> Vec<u8> {
        snapshot::encode::<Compressor>(clock, state).unwrap()
    }

    #[test]
    fn fixed_parameter_cannot_be_set_after_initialization() {
        let mut i = started();
        let err = set(&mut i, CallKind::Real, &[vr("body.mass")], &[6.0]).unwrap_err();
        assert!(err.message.contains("fixed parameter"), "{}", err.message);
        assert_eq!(i.phase(), Phase::StepComplete);
        set(&mut i, CallKind::Real, &[vr("spring.K")], &[5000.0]).unwrap();
        set(&mut i, CallKind::Real, &[vr("crank.speed")], &[40.0]).unwrap();
    }

    #[test]
    fn a_rejected_value_changes_nothing() {
        let mut i = started();
        let vrs = [vr("spring.K"), vr("damping.beta")];
        let err = set(&mut i, CallKind::Real, &vrs, &[4000.0, f64::NAN]).unwrap_err();
        assert!(err.message.contains("damping.beta"), "{}", err.message);
        let mut out = [0.0; 2];
        get_real(&mut i, &vrs, &mut out);
        assert_eq!(out, [4838.0, 0.0015]);
    }

    #[test]
    fn a_call_of_the_wrong_type_names_both_types() {
        let mut i = started();
        let err = set(&mut i, CallKind::Integer, &[vr("spring.K")], &[5000.0]).unwrap_err();
        assert_eq!(
            err.message,
            "fmi2SetInteger: value reference 20 (spring.K) is of type Real, not Integer"
        );
        let mut out = [0.0];
        let err = i
            .get("fmi2GetReal", CallKind::Real, &[vr("start.mode")], &mut out)
            .unwrap_err();
        assert!(
            err.message.contains("Enumeration (use fmi2GetInteger"),
            "{}",
            err.message
        );
    }

    #[test]
    fn do_step_checks_time_and_step_size() {
        let mut i = started();
        assert!(i
            .do_step(0.0, 0.0)
            .unwrap_err()
            .message
            .contains("communicationStepSize"));
        assert!(i
            .do_step(0.5, 1e-3)
            .unwrap_err()
            .message
            .contains("does not match"));
        i.do_step(0.0, 1e-3).unwrap();
        assert_eq!(i.last_successful_time().unwrap(), 1e-3);
    }

    #[test]
    fn illegal_sequence_names_the_function_and_state() {
        let (mut i, _) = instance();
        let err = i.do_step(0.0, 1e-3).unwrap_err();
        assert_eq!(
            err.message,
            "fmi2DoStep: illegal call sequence: not allowed in state Instantiated"
        );
    }

    #[test]
    fn input_derivative_ramps_the_speed_over_one_step() {
        let mut i = started();
        let speed = vr("crank.speed");
        set(&mut i, CallKind::Real, &[speed], &[20.0]).unwrap();
        i.set_input_derivatives(&[speed], &[1], &[100.0]).unwrap();
        let before = i.model().state().motion.state(0.0);
        i.do_step(0.0, 1e-3).unwrap();
        // The library's step with the same linear speed law.
        let model = Physics::new(&i.model().state().params).unwrap();
        let mut reference = Integrator::new(&model).unwrap();
        let mut state = before;
        reference
            .step(&mut state, 1e-3, TAU * 20.0, TAU * 100.0)
            .unwrap();
        let want = reference
            .outputs(&state, TAU * 20.1, TAU * 100.0)
            .sensor_acc;
        let mut got = [0.0; 4];
        let names = ["sensor.ax", "sensor.ay", "sensor.az", "crank.speed"];
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        get_real(&mut i, &vrs, &mut got);
        for axis in 0..3 {
            assert!((got[axis] - want[axis]).abs() < 1e-12, "{got:?} {want:?}");
        }
        assert!((got[3] - 20.1).abs() < 1e-12);
        // The next step holds the speed: no derivative was set for it.
        i.do_step(1e-3, 1e-3).unwrap();
        get_real(&mut i, &vrs, &mut got);
        assert!((got[3] - 20.1).abs() < 1e-12);
    }

    #[test]
    fn shell_inputs_step_as_the_library_and_read_their_ramp_end() {
        use crate::fmi2::models::testing::{reals, set_derivatives, set_reals};
        use compressor_physics::model::ShellMotion;
        use nalgebra::Vector6;
        let mut i = started();
        let before = i.model().state().motion.state(0.0);
        set_reals(&mut i, &[("shell.z", 1e-4), ("shell.vx", -2e-3)]);
        set_derivatives(&mut i, &[("shell.z", 0.05), ("shell.omegaY", 0.3)]);
        i.do_step(0.0, 1e-3).unwrap();
        let model = Physics::new(&i.model().state().params).unwrap();
        let mut reference = Integrator::new(&model).unwrap();
        let mut shell = ShellMotion::at_rest();
        shell.q[2] = 1e-4;
        shell.v[0] = -2e-3;
        shell.dq[2] = 0.05;
        shell.dv[4] = 0.3;
        let mut state = before;
        let omega = model.omega;
        let integral = reference
            .step_with_shell_and_square_integral(&mut state, 1e-3, omega, 0.0, &shell)
            .unwrap();
        let end = ShellMotion {
            dq: Vector6::zeros(),
            dv: Vector6::zeros(),
            ..shell.after(1e-3)
        };
        let want = reference.outputs_with_shell(&state, omega, 0.0, &end);
        let names = [
            "sensor.ax",
            "base.Fz",
            "cg.alphaY",
            "shell.z",
            "shell.omegaY",
            "rms.z",
        ];
        let got = reals(&mut i, &names);
        assert_eq!(got[0].to_bits(), want.sensor_acc[0].to_bits());
        assert_eq!(got[1].to_bits(), want.base[2].to_bits());
        assert_eq!(got[2].to_bits(), want.cg_acc[4].to_bits());
        assert_eq!(got[3], 1e-4 + 0.05 * 1e-3);
        assert_eq!(got[4], 0.3 * 1e-3);
        assert_eq!(got[5].to_bits(), (integral[2] / 1e-3).sqrt().to_bits());
    }

    #[test]
    fn a_shell_input_out_of_range_is_refused_by_name() {
        let mut i = started();
        let err = set(&mut i, CallKind::Real, &[vr("shell.theta")], &[f64::NAN]).unwrap_err();
        assert!(
            err.message
                .contains("shell.theta = NaN is out of range: valid is [-1e9, 1e9]"),
            "{}",
            err.message
        );
        // A ramp that would leave the range is refused before the step.
        set(&mut i, CallKind::Real, &[vr("shell.x")], &[9e8]).unwrap();
        i.set_input_derivatives(&[vr("shell.x")], &[1], &[1e12])
            .unwrap();
        let err = i.do_step(0.0, 1e-3).unwrap_err();
        assert!(
            err.message.contains("shell.x ramps from"),
            "{}",
            err.message
        );
        assert_eq!(i.clock().time, 0.0);
    }

    #[test]
    fn the_load_on_the_shell_follows_the_shell_at_once() {
        // Declared in ModelStructure: base.* and the accelerations depend on
        // the shell inputs directly, the body's motion does not.
        use crate::fmi2::models::testing::{reals, set_reals};
        let mut i = started();
        let names = ["base.Fz", "sensor.az", "cg.z", "cg.vz"];
        let before = reals(&mut i, &names);
        set_reals(&mut i, &[("shell.z", 1e-3)]);
        let after = reals(&mut i, &names);
        // The shell 1 mm up compresses four springs of K = 4838 N/m: they push
        // it down by 4 K 1 mm (the dampers see no velocity).
        assert!(
            (after[0] - before[0] + 4.0 * 4838.0e-3).abs() < 1e-9,
            "{before:?} {after:?}"
        );
        assert!(after[1] > before[1]);
        assert_eq!(after[2..], before[2..]);
    }

    #[test]
    fn cached_outputs_equal_outputs_computed_afresh() {
        // The step caches its end outputs; a restored instance computes them
        // from the saved state and speed. Both must agree bit for bit.
        let mut a = started();
        for n in 0..7 {
            a.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
        let vrs: Vec<u32> = variables::table()
            .iter()
            .enumerate()
            .filter(|(_, v)| matches!(v.source, Source::Signal(_)))
            .map(|(k, _)| k as u32)
            .collect();
        let mut cached = vec![0.0; vrs.len()];
        get_real(&mut a, &vrs, &mut cached);
        let (mut b, _) = instance();
        b.restore(&a.save().unwrap()).unwrap();
        let mut fresh = vec![0.0; vrs.len()];
        get_real(&mut b, &vrs, &mut fresh);
        assert_eq!(
            cached.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            fresh.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }

    #[test]
    fn saved_state_restores_bit_identical_continuation() {
        let mut a = started();
        for n in 0..100 {
            a.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
        let saved = a.save().unwrap();
        let outputs: Vec<u32> = ["sensor.ax", "sensor.ay", "sensor.az"]
            .iter()
            .map(|n| vr(n))
            .collect();
        let mut expected = Vec::new();
        for n in 100..200 {
            a.do_step(n as f64 * 1e-3, 1e-3).unwrap();
            let mut v = [0.0; 3];
            get_real(&mut a, &outputs, &mut v);
            expected.push(v);
        }
        let (mut b, _) = instance();
        b.restore(&saved).unwrap();
        for (k, n) in (100..200).enumerate() {
            b.do_step(n as f64 * 1e-3, 1e-3).unwrap();
            let mut v = [0.0; 3];
            get_real(&mut b, &outputs, &mut v);
            assert_eq!(v.map(f64::to_bits), expected[k].map(f64::to_bits));
        }
    }

    /// Runs `steps` from rest with the speed ramping at `rate` Hz/s in each.
    fn ramp_rms(steps: &[f64], rate: f64) -> Vec<f64> {
        let (mut i, _) = instance();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        set(&mut i, CallKind::Integer, &[vr("start.mode")], &[1.0]).unwrap();
        i.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        for h in steps {
            i.set_input_derivatives(&[vr("crank.speed")], &[1], &[rate])
                .unwrap();
            i.do_step(t, *h).unwrap();
            t += h;
        }
        let names = ["rms.x", "rms.y", "rms.z", "crank.speed"];
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![0.0; 4];
        get_real(&mut i, &vrs, &mut out);
        out
    }

    #[test]
    fn ramp_rms_does_not_depend_on_the_step_pattern() {
        // 50 to 60 Hz in 0.1 s, as 100 steps, 10 steps or one step.
        let fine = ramp_rms(&[1e-3; 100], 100.0);
        for steps in [&[1e-2; 10][..], &[0.1][..], &[0.03, 0.05, 0.02][..]] {
            let other = ramp_rms(steps, 100.0);
            assert!((other[3] - 60.0).abs() < 1e-9, "{other:?}");
            for axis in 0..3 {
                let relative = (other[axis] - fine[axis]).abs() / fine[axis];
                assert!(relative < 1e-9, "{steps:?}: {other:?} vs {fine:?}");
            }
        }
    }

    #[test]
    fn a_refused_state_leaves_the_instance_as_it_was() {
        let mut a = started();
        for n in 0..10 {
            a.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
        let clock = a.clock().clone();
        let before = a.model().state().clone();
        // Bytes with a valid checksum but values that make no valid model.
        let mut state = before.clone();
        state.params.set(Param::BodyMass, 1e-3).unwrap();
        state.params.set(Param::BodyIxx, 1e-9).unwrap();
        state.params.set(Param::SpringMode, 2.0).unwrap();
        state.params.set(Param::SpringAxialRate, 1e7).unwrap();
        let err = a.restore(&bytes_of(&clock, &state)).unwrap_err();
        assert!(err.message.contains("natural frequency"), "{}", err.message);
        assert_eq!(a.model().state(), &before);
        // A velocity of 1e308 m/s is finite but gives infinite outputs.
        let mut state = before.clone();
        state.motion.v[0] = 1e308;
        state.motion.q[0] = 1e308;
        let err = a.restore(&bytes_of(&clock, &state)).unwrap_err();
        assert!(err.message.contains("not finite"), "{}", err.message);
        assert_eq!(a.model().state(), &before);
        assert_eq!(a.clock(), &clock);
        a.do_step(0.01, 1e-3).unwrap();
    }

    #[test]
    fn a_state_far_from_time_zero_restores() {
        let (mut a, _) = instance();
        let start = 3.0e11;
        a.setup_experiment(None, start, None).unwrap();
        a.enter_initialization_mode().unwrap();
        a.exit_initialization_mode().unwrap();
        let mut t = start;
        for _ in 0..10 {
            a.do_step(t, 1e-3).unwrap();
            t += 1e-3;
        }
        let saved = a.save().unwrap();
        let (mut b, _) = instance();
        b.restore(&saved).unwrap();
        assert_eq!(b.model().state(), a.model().state());
        assert_eq!(b.clock(), a.clock());
        b.do_step(t, 1e-3).unwrap();
    }

    fn running() -> (Clock, CompressorState) {
        let mut clock = Clock::fresh();
        clock.phase = Phase::StepComplete;
        clock.time = 0.5;
        clock.last_successful_time = 0.5;
        clock.time_magnitude_sum = 125.25;
        let mut state = CompressorState::fresh();
        state.rms.integral = vec![1.0, 2.0, 3.0];
        (clock, state)
    }

    /// Decodes and restores, as `fmi2SetFMUstate` does.
    fn restored(bytes: &[u8]) -> Result<(Clock, CompressorState), String> {
        let (clock, saved) = snapshot::decode::<Compressor>(bytes)?;
        let model = Compressor::restore(saved, &clock)?;
        Ok((clock, model.state))
    }

    #[test]
    fn a_state_round_trips_within_the_size_limit() {
        let (clock, state) = running();
        let bytes = bytes_of(&clock, &state);
        assert!(bytes.len() < MAX_STATE_BYTES / 4, "{}", bytes.len());
        assert_eq!(restored(&bytes).unwrap(), (clock, state));
    }

    #[test]
    fn values_are_checked_even_under_a_valid_checksum() {
        let cases: [fn(&mut Clock, &mut CompressorState); 8] = [
            |_, s| s.motion.q[2] = f64::NAN,
            |_, s| s.motion.angle = 7.0,
            |c, _| c.time = -1.0,
            |c, _| c.last_successful_time = 0.25,
            |_, s| s.rms.integral[1] = -1.0,
            |c, _| c.time_error = 1e-3,
            |_, s| s.speed_rate = f64::INFINITY,
            |_, s| s.rms_start = f64::NAN,
        ];
        for (k, corrupt) in cases.iter().enumerate() {
            let (mut clock, mut state) = running();
            corrupt(&mut clock, &mut state);
            let err = restored(&bytes_of(&clock, &state)).unwrap_err();
            assert!(err.starts_with("corrupted FMU state"), "case {k}: {err}");
        }
    }

    #[test]
    fn oversized_truncated_and_foreign_bytes_are_refused() {
        let (clock, state) = running();
        let bytes = bytes_of(&clock, &state);
        assert!(restored(&bytes[..bytes.len() - 1]).is_err());
        assert!(restored(&bytes[..10]).is_err());
        assert!(restored(&vec![0; MAX_STATE_BYTES + 1]).is_err());
    }
}
