//! The CompressorSuspension binding: the compressor block on its springs in
//! a rigid shell, as the generic FMI layer serves it.
//!
//! Inputs: `crank.speed` (with its first derivative). The outputs at the end
//! of a step are computed once by the step and read from a cache until a
//! value changes.

use std::f64::consts::TAU;

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::Clock;
use crate::fmi2::models::compressor_state::{CompressorState, MotionState};
use crate::fmi2::models::compressor_variables::{
    self as variables, Derived, Setting, Signal, Source,
};
use crate::fmi2::table::Variable;
use crate::model::params::{check_value, Param};
use crate::model::{Integrator, Model, ModelError, Outputs, StartMode, State};

/// Largest |rms.startTime| [s], as its declared range.
const RMS_START_LIMIT: f64 = 1e9;

/// The compressor model of one instance.
pub struct Compressor {
    state: CompressorState,
    /// The assembled model for `state.params`, rebuilt after a parameter change.
    integrator: Option<Integrator>,
    /// Natural frequencies of that model [Hz], computed on first use.
    frequencies: Option<Vec<f64>>,
    /// The outputs now, once computed; dropped whenever a value changes.
    outputs: Option<Outputs>,
}

/// The start mode numbered `value` (as `fmi2SetInteger` passes it).
fn start_mode(value: f64) -> Result<StartMode, ModelError> {
    let whole = value as i32;
    if f64::from(whole) != value {
        return Err(StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()));
    }
    StartMode::try_from(whole)
        .map_err(|_| StartMode::ENUMERATION.not_a_choice("start.mode", &value.to_string()))
}

/// Whether every output of one instant is finite: their sum is, unless one
/// is NaN or infinite (or they are so large that the sum overflows, which
/// is refused too).
fn outputs_are_finite(o: &Outputs) -> bool {
    let sum = o.sensor_acc.sum() + o.cg_acc.sum() + o.q.sum() + o.v.sum() + o.base.sum();
    sum.is_finite()
}

impl Compressor {
    /// The model's serialisable values (for tests).
    pub fn state(&self) -> &CompressorState {
        &self.state
    }

    /// The model for the current parameters, built when missing.
    /// (Matched in place: an integrator holds kilobytes of matrices, too
    /// many to move on every step.)
    fn integrator(&mut self) -> Result<&mut Integrator, ModelError> {
        Ok(match self.integrator {
            Some(ref mut integrator) => integrator,
            None => self
                .integrator
                .insert(Integrator::new(&Model::new(&self.state.params)?)?),
        })
    }

    fn omega(&self) -> f64 {
        TAU * self.state.params[Param::CrankSpeed]
    }

    fn alpha_now(&self) -> f64 {
        TAU * self.state.speed_rate_now
    }

    /// The state the run starts from with the current values.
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

    /// The body's state now: the initial state before initialisation is done.
    fn current_state(&mut self, clock: &Clock) -> Result<State, ModelError> {
        if clock.is_initialised() {
            Ok(self.state.motion.state(clock.time))
        } else {
            self.initial_state(clock)
        }
    }

    fn outputs(&mut self, clock: &Clock) -> Result<&Outputs, ModelError> {
        Ok(match self.outputs {
            Some(ref outputs) => outputs,
            None => {
                let state = self.current_state(clock)?;
                let (omega, alpha) = (self.omega(), self.alpha_now());
                let outputs = self.integrator()?.outputs(&state, omega, alpha);
                self.outputs.insert(outputs)
            }
        })
    }

    fn derived(&mut self, which: Derived) -> Result<f64, ModelError> {
        if let Derived::NaturalFrequency(k) = which {
            if self.frequencies.is_none() {
                let model = self.integrator()?.model();
                self.frequencies = Some(
                    crate::model::modes(model)
                        .iter()
                        .map(|m| m.frequency)
                        .collect(),
                );
            }
            return Ok(self
                .frequencies
                .as_ref()
                .and_then(|f| f.get(k as usize).copied())
                .unwrap_or(0.0));
        }
        let spring = &self.integrator()?.model().spring;
        let design = spring.design;
        Ok(match which {
            Derived::AxialRate => spring.axial_rate,
            Derived::LateralRate => spring.lateral_rate,
            Derived::LoadedLength => spring.loaded_length.unwrap_or(0.0),
            Derived::FreeLength => design.map_or(0.0, |d| d.free_length),
            Derived::SpringIndex => design.map_or(0.0, |d| d.index),
            Derived::SafetyFactor => design.map_or(0.0, |d| d.safety_factor),
            Derived::BucklingMargin => design.map_or(0.0, |d| d.buckling_margin),
            Derived::StaticSag => spring.static_sag,
            // Answered above from the cache.
            Derived::NaturalFrequency(_) => 0.0,
        })
    }

    fn signal(&mut self, clock: &Clock, signal: Signal) -> Result<f64, ModelError> {
        Ok(match signal {
            Signal::Rms(axis) => self.state.rms(clock, axis as usize),
            Signal::Objective => (0..3)
                .map(|a| self.state.rms(clock, a).powi(2))
                .sum::<f64>()
                .sqrt(),
            Signal::CrankAngle => self.current_state(clock)?.angle,
            Signal::SensorAcceleration(i) => self.outputs(clock)?.sensor_acc[i as usize],
            Signal::CgAcceleration(i) => self.outputs(clock)?.cg_acc[i as usize],
            Signal::CgDisplacement(i) => self.outputs(clock)?.q[i as usize],
            Signal::CgVelocity(i) => self.outputs(clock)?.v[i as usize],
            Signal::BaseLoad(i) => self.outputs(clock)?.base[i as usize],
            Signal::MountExcursion => {
                let q = self.outputs(clock)?.q;
                self.integrator()?.model().mount_excursion(&q)
            }
            other => {
                return Err(ModelError::InvalidRequest(format!(
                    "{other:?} is not a variable of {}",
                    variables::MODEL_IDENTIFIER
                )))
            }
        })
    }

    /// Forgets everything computed from the parameters.
    fn parameters_changed(&mut self) {
        self.integrator = None;
        self.frequencies = None;
        self.outputs = None;
    }
}

/// Every model value finite, in range and consistent with the clock. The
/// parameters were checked one by one while decoding; whether they form a
/// valid model is checked by building it.
fn check_saved(state: &CompressorState, clock: &Clock) -> Result<(), String> {
    if !(state.rms_start.is_finite() && state.rms_start.abs() <= RMS_START_LIMIT) {
        return Err(format!(
            "rms.startTime = {} is outside [-1e9, 1e9] s",
            state.rms_start
        ));
    }
    for rate in [state.speed_rate, state.speed_rate_now] {
        if !(rate.is_finite() && rate.abs() <= 1e9) {
            return Err(format!("crank-speed derivative {rate} Hz/s is not finite"));
        }
    }
    check_value(Param::CrankSpeed, state.params[Param::CrankSpeed]).map_err(|e| e.to_string())?;
    if !state.motion.is_finite() || !(0.0..TAU).contains(&state.motion.angle) {
        return Err(
            "the body motion is not finite or the crank angle is outside [0, 2 pi)".to_string(),
        );
    }
    for axis in 0..3 {
        let (integral, error) = (state.rms_integral[axis], state.rms_error[axis]);
        if !(integral.is_finite() && integral >= 0.0 && error.is_finite()) {
            return Err(format!(
                "the RMS integral {integral} is not finite and non-negative"
            ));
        }
        if error.abs() > 4.0 * f64::EPSILON * integral.max(f64::MIN_POSITIVE) {
            return Err(format!(
                "the RMS compensation {error} exceeds the rounding of {integral}"
            ));
        }
        if state.rms_duration(clock) == 0.0 && integral != 0.0 {
            return Err("an RMS integral before rms.startTime".to_string());
        }
    }
    // start.mode needs no check here: decoding refuses a number that names no item.
    if !clock.is_initialised() && state.rms_integral != [0.0; 3] {
        return Err("a state before initialisation holds a run".to_string());
    }
    Ok(())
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
            outputs: None,
        }
    }

    fn read(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        let value = match source {
            Source::Time => clock.time,
            Source::Parameter(p) => self.state.params[p],
            Source::Setting(Setting::StartMode) => f64::from(self.state.start_mode.value()),
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start,
            Source::Derived(d) => self.derived(d).map_err(|e| e.to_string())?,
            Source::Signal(s) => self.signal(clock, s).map_err(|e| e.to_string())?,
            Source::Input(_) => return Err(format!("{source:?} is not a variable of this model")),
        };
        Ok(value)
    }

    fn validate(source: Source, value: f64) -> Result<(), String> {
        match source {
            Source::Parameter(p) => check_value(p, value).map_err(|e| e.to_string()),
            Source::Setting(Setting::StartMode) => {
                start_mode(value).map(|_| ()).map_err(|e| e.to_string())
            }
            Source::Setting(Setting::RmsStartTime) => {
                if value.is_finite() && value.abs() <= RMS_START_LIMIT {
                    Ok(())
                } else {
                    Err(format!(
                        "rms.startTime = {value} is out of range: valid is [-1e9, 1e9] s"
                    ))
                }
            }
            Source::Time | Source::Derived(_) | Source::Signal(_) | Source::Input(_) => {
                Err("the variable cannot be set".to_string())
            }
        }
    }

    fn check_combination(&self, changes: &[(Source, f64)]) -> Result<(), String> {
        let touches_model = changes
            .iter()
            .any(|(s, _)| matches!(s, Source::Parameter(p) if *p != Param::CrankSpeed));
        if !touches_model {
            return Ok(());
        }
        let mut candidate = self.state.params.clone();
        for (source, value) in changes {
            if let Source::Parameter(p) = source {
                candidate.set(*p, *value).map_err(|e| e.to_string())?;
            }
        }
        Model::new(&candidate)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    fn write(&mut self, source: Source, value: f64) -> Result<(), String> {
        self.outputs = None;
        match source {
            Source::Parameter(p) => {
                if p == Param::CrankSpeed {
                    // A new input value: the speed holds unless a derivative is set.
                    self.state.speed_rate_now = self.state.speed_rate;
                }
                if self.state.params[p] != value {
                    self.state.params.set(p, value).map_err(|e| e.to_string())?;
                    if p != Param::CrankSpeed {
                        self.parameters_changed();
                    }
                }
            }
            Source::Setting(Setting::StartMode) => {
                self.state.start_mode = start_mode(value).map_err(|e| e.to_string())?;
            }
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start = value,
            Source::Time | Source::Derived(_) | Source::Signal(_) | Source::Input(_) => {
                return Err("the variable cannot be set".to_string())
            }
        }
        Ok(())
    }

    /// The first derivative of `crank.speed` [Hz/s] for the next step only.
    /// The speed ramps linearly over that step; afterwards `crank.speed`
    /// reads the ramp's end value and the outputs use the ramp's rate, until
    /// the importer sets the input again.
    fn set_input_derivative(&mut self, source: Source, value: f64) -> Result<(), String> {
        if source != Source::Parameter(Param::CrankSpeed) {
            return Err("only crank.speed is an input".to_string());
        }
        self.state.speed_rate = value;
        self.state.speed_rate_now = value;
        self.outputs = None;
        Ok(())
    }

    /// Checks the parameters together and places the body at rest or on the
    /// periodic steady state of the start speed.
    fn initialize(&mut self, clock: &Clock) -> Result<(), String> {
        let start = self.initial_state(clock).map_err(|e| e.to_string())?;
        self.state.motion = MotionState::from(&start);
        self.state.rms_integral = [0.0; 3];
        self.state.rms_error = [0.0; 3];
        self.outputs = None;
        Ok(())
    }

    /// A step that would leave the state or the outputs non-finite is
    /// refused and changes nothing.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String> {
        let now = clock.time;
        let speed = self.state.params[Param::CrankSpeed];
        let rate = self.state.speed_rate;
        let end_speed = speed + rate * h;
        if rate != 0.0 {
            let valid = Param::CrankSpeed.spec().range;
            if !valid.contains(end_speed) {
                return Err(format!(
                    "crank.speed ramps from {speed} Hz at {rate} Hz/s to {end_speed} Hz, outside {valid} Hz"
                ));
            }
        }
        let (omega, alpha) = (TAU * speed, TAU * rate);
        // The part of the step before rms.startTime is not counted.
        let uncounted = (self.state.rms_begin(clock) - now).clamp(0.0, h);
        let mut state = self.state.motion.state(now);
        let integrator = self.integrator().map_err(|e| e.to_string())?;
        let mut integral = [0.0; 3];
        if uncounted > 0.0 {
            integrator
                .step(&mut state, uncounted, omega, alpha)
                .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            integral = integrator
                .step_with_square_integral(
                    &mut state,
                    h - uncounted,
                    omega + alpha * uncounted,
                    alpha,
                )
                .map_err(|e| e.to_string())?;
        }
        let end_omega = if rate == 0.0 { omega } else { TAU * end_speed };
        let outputs = integrator.outputs(&state, end_omega, alpha);
        let motion = MotionState::from(&state);
        if !(motion.is_finite() && outputs_are_finite(&outputs))
            || integral.iter().any(|x| !x.is_finite())
        {
            return Err(format!(
                "the step from {now} s by {h} s gives a state or outputs that are not finite; \
                 nothing was changed"
            ));
        }
        // The input followed its derivative over the step: the FMU's value of
        // crank.speed is now the ramp's end, until the importer sets it again.
        if rate != 0.0 {
            self.state
                .params
                .set(Param::CrankSpeed, end_speed)
                .map_err(|e| e.to_string())?;
        }
        self.state.motion = motion;
        self.state.speed_rate_now = rate;
        self.state.speed_rate = 0.0;
        self.state.add_rms_integral(&integral);
        self.outputs = Some(outputs);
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
            outputs: None,
        };
        if !clock.is_initialised() {
            return Ok(model);
        }
        let refused = |e: ModelError| format!("the saved parameters are refused: {e}");
        let integrator =
            Integrator::new(&Model::new(&model.state.params).map_err(refused)?).map_err(refused)?;
        let outputs = integrator.outputs(
            &model.state.motion.state(clock.time),
            model.omega(),
            model.alpha_now(),
        );
        if !outputs_are_finite(&outputs) {
            return Err("the saved state gives outputs that are not finite".to_string());
        }
        model.integrator = Some(integrator);
        model.outputs = Some(outputs);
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
        let model = Model::new(&i.model().state().params).unwrap();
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
        state.rms_integral = [1.0, 2.0, 3.0];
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
            |_, s| s.rms_integral[1] = -1.0,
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
