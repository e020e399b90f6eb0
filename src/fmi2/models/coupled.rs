//! The CompressorInShell binding: the compressor on its springs in the shell
//! on grommets, the exact coupled 12-DoF system (docs/model.md §11.4), as
//! the generic FMI layer serves it.
//!
//! Input: `crank.speed` (with its first derivative). Start at rest or on the
//! coupled periodic steady state of the start speed. A step advances the
//! state only; an output group (the compressor's sensor acceleration, the
//! shell's, the base load, ...) is computed alone when first read.

use std::f64::consts::TAU;

use nalgebra::{Vector3, Vector6};

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::Clock;
use crate::fmi2::models::common::{
    self, bounded, omega_of, start_mode, CompressorReads, RunningSquares,
};
use crate::fmi2::models::coupled_variables as variables;
use crate::fmi2::models::sources::{Derived, Setting, Signal, Source};
use crate::fmi2::table::Variable;
use compressor_physics::model::params::{check_value, Param};
use compressor_physics::model::{
    modes, Coupled, CoupledIntegrator, CoupledState, ModelError, Parameters, StartMode,
};

/// Square-integrated outputs: the compressor sensor acceleration (3), then
/// the cabinet force and moment (6).
const SQUARED: usize = 9;

/// Both bodies' motion and the crank angle, serialisable.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CoupledMotion {
    /// Compressor displacement [m, rad].
    pub q: [f64; 6],
    /// Compressor velocity [m/s, rad/s].
    pub v: [f64; 6],
    /// Shell displacement at B [m, rad].
    pub shell_q: [f64; 6],
    /// Shell velocity at B [m/s, rad/s].
    pub shell_v: [f64; 6],
    /// Crank angle in [0, 2 pi) [rad].
    pub angle: f64,
}

impl From<&CoupledState> for CoupledMotion {
    fn from(s: &CoupledState) -> Self {
        CoupledMotion {
            q: s.q.into(),
            v: s.v.into(),
            shell_q: s.shell_q.into(),
            shell_v: s.shell_v.into(),
            angle: s.angle,
        }
    }
}

impl CoupledMotion {
    /// The library's state at `time`.
    pub fn state(&self, time: f64) -> CoupledState {
        CoupledState {
            q: self.q.into(),
            v: self.v.into(),
            shell_q: self.shell_q.into(),
            shell_v: self.shell_v.into(),
            angle: self.angle,
            time,
        }
    }

    fn values(&self) -> impl Iterator<Item = &f64> {
        self.q
            .iter()
            .chain(&self.v)
            .chain(&self.shell_q)
            .chain(&self.shell_v)
    }
}

/// The coupled model's values that `fmi2Reset` restores and an FMU state saves.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CoupledFmuState {
    /// Model parameters and the crank-speed input.
    pub params: Parameters,
    /// `start.mode`.
    pub start_mode: StartMode,
    /// `rms.startTime` [s].
    pub rms_start: f64,
    /// Crank-speed derivative for the next step [Hz/s] (reset after it).
    pub speed_rate: f64,
    /// Crank-speed derivative now, for the outputs [Hz/s].
    pub speed_rate_now: f64,
    /// Both bodies' motion and the crank angle.
    pub motion: CoupledMotion,
    /// Integrals of the squared compressor sensor acceleration and cabinet load.
    pub rms: RunningSquares,
}

impl CoupledFmuState {
    fn fresh() -> CoupledFmuState {
        CoupledFmuState {
            params: Parameters::default(),
            start_mode: StartMode::Periodic,
            rms_start: 0.0,
            speed_rate: 0.0,
            speed_rate_now: 0.0,
            motion: CoupledMotion::from(&CoupledState::rest(0.0)),
            rms: RunningSquares::zero(SQUARED),
        }
    }

    fn rms_duration(&self, clock: &Clock) -> f64 {
        common::rms_duration(self.rms_start, clock)
    }
}

/// The coupled model of one instance.
pub struct CompressorInShell {
    state: CoupledFmuState,
    /// The assembled system for `state.params`, rebuilt after a parameter change.
    integrator: Option<CoupledIntegrator>,
    /// Its natural frequencies [Hz], computed on first use.
    frequencies: Option<Vec<f64>>,
    /// The output groups now, each once read; dropped whenever a value changes.
    reads: Reads,
}

/// The output groups of one instant, each computed alone when first read
/// (the compressor's sensor acceleration without the shell's rows, ...) with
/// the bits of [`CoupledIntegrator::outputs`].
#[derive(Default)]
struct Reads {
    /// The compressor's groups, with both bodies' state (`cg.*`, `shell.*`,
    /// the crank angle).
    compressor: CompressorReads<CoupledState>,
    shell_sensor_acc: Option<Vector3<f64>>,
    cabinet: Option<Vector6<f64>>,
}

impl Reads {
    /// Drops every group (each field's tag only: cheaper than a new value).
    fn clear(&mut self) {
        self.compressor.clear();
        self.shell_sensor_acc = None;
        self.cabinet = None;
    }
}

/// One output group of the integrator at a state and crank speed and
/// acceleration [rad/s, rad/s^2].
type Group<T> = fn(&CoupledIntegrator, &CoupledState, f64, f64) -> T;

impl CompressorInShell {
    /// The model's serialisable values (for tests).
    pub fn state(&self) -> &CoupledFmuState {
        &self.state
    }

    fn integrator(&mut self) -> Result<&mut CoupledIntegrator, ModelError> {
        let params = &self.state.params;
        common::built(&mut self.integrator, || {
            CoupledIntegrator::new(&Coupled::new(params)?)
        })
    }

    fn omega(&self) -> f64 {
        omega_of(self.state.params[Param::CrankSpeed])
    }

    // Out of line: solving the start or the modes needs a large frame
    // that the reads of every step should not carry.
    #[cold]
    #[inline(never)]
    fn initial_state(&mut self, clock: &Clock) -> Result<CoupledState, ModelError> {
        let start = clock.start_time;
        let omega = self.omega();
        let mode = self.state.start_mode;
        let integrator = self.integrator()?;
        match mode {
            StartMode::Rest => Ok(CoupledState::rest(start)),
            StartMode::Periodic => CoupledState::periodic(integrator.coupled(), omega, start),
        }
    }

    /// Both bodies' state now; before initialisation is done the initial
    /// state, kept until a value changes.
    fn current_state(&mut self, clock: &Clock) -> Result<CoupledState, ModelError> {
        common::state_now(
            self,
            clock,
            |m| &mut m.reads.compressor.state,
            |m| m.state.motion.state(clock.time),
            |m| m.initial_state(clock),
        )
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
            let (omega, alpha) = (m.omega(), omega_of(m.state.speed_rate_now));
            Ok(compute(m.integrator()?, &state, omega, alpha))
        })
    }

    // Out of line: solving the start or the modes needs a large frame
    // that the reads of every step should not carry.
    #[cold]
    #[inline(never)]
    fn derived(&mut self, which: Derived) -> Result<f64, ModelError> {
        let coupled = self.integrator()?.coupled();
        if let Derived::NaturalFrequency(k) = which {
            let coupled = coupled.clone();
            return common::frequency(&mut self.frequencies, k, || {
                Ok(modes(&coupled).iter().map(|m| m.frequency).collect())
            });
        }
        Ok(common::spring_value(&coupled.compressor, which))
    }

    fn signal(&mut self, clock: &Clock, signal: Signal) -> Result<f64, ModelError> {
        let duration = self.state.rms_duration(clock);
        let rms = &self.state.rms;
        Ok(match signal {
            Signal::Rms(axis) => rms.rms(axis as usize, duration),
            Signal::Objective => rms.combined(0..3, duration),
            Signal::CabinetRms(i) => rms.rms(3 + i as usize, duration),
            Signal::CabinetForceRms => rms.combined(3..6, duration),
            Signal::CrankAngle => self.current_state(clock)?.angle,
            Signal::SensorAcceleration(i) => {
                let sensor: Group<Vector3<f64>> = CoupledIntegrator::sensor_acceleration;
                self.group(clock, |m| &mut m.reads.compressor.sensor_acc, sensor)?[i as usize]
            }
            Signal::CgAcceleration(i) => {
                let cg: Group<Vector6<f64>> = |integrator, state, omega, alpha| {
                    integrator.accelerations(state, omega, alpha).0
                };
                self.group(clock, |m| &mut m.reads.compressor.cg_acc, cg)?[i as usize]
            }
            Signal::CgDisplacement(i) => self.current_state(clock)?.q[i as usize],
            Signal::CgVelocity(i) => self.current_state(clock)?.v[i as usize],
            Signal::BaseLoad(i) => {
                let base: Group<Vector6<f64>> =
                    |integrator, state, _, _| integrator.base_load(state);
                self.group(clock, |m| &mut m.reads.compressor.base, base)?[i as usize]
            }
            Signal::MountExcursion => {
                let q = self.current_state(clock)?.q;
                self.integrator()?.coupled().compressor.mount_excursion(&q)
            }
            Signal::ShellMotion(k) => {
                let state = self.current_state(clock)?;
                let k = k as usize;
                if k < 6 {
                    state.shell_q[k]
                } else {
                    state.shell_v[k - 6]
                }
            }
            Signal::ShellSensorAcceleration(i) => {
                let sensor: Group<Vector3<f64>> = CoupledIntegrator::shell_sensor_acceleration;
                self.group(clock, |m| &mut m.reads.shell_sensor_acc, sensor)?[i as usize]
            }
            Signal::Cabinet(i) => {
                let cabinet: Group<Vector6<f64>> =
                    |integrator, state, _, _| integrator.cabinet_load(state);
                self.group(clock, |m| &mut m.reads.cabinet, cabinet)?[i as usize]
            }
            other @ (Signal::CrankSpeed | Signal::CrankSpeedRate) => {
                return Err(ModelError::InvalidRequest(common::not_served(
                    Source::Signal(other),
                    variables::MODEL_IDENTIFIER,
                )))
            }
        })
    }
}

fn check_saved(state: &CoupledFmuState, clock: &Clock) -> Result<(), String> {
    common::check_rms_start(state.rms_start)?;
    common::check_speed_rates([state.speed_rate, state.speed_rate_now])?;
    check_value(Param::CrankSpeed, state.params[Param::CrankSpeed]).map_err(|e| e.to_string())?;
    if !bounded(state.motion.values()) || !(0.0..TAU).contains(&state.motion.angle) {
        return Err("the motion is not finite or the crank angle is outside [0, 2 pi)".to_string());
    }
    state
        .rms
        .check(SQUARED, state.rms_duration(clock), clock.is_initialised())
}

impl Binding for CompressorInShell {
    type Source = Source;
    type Saved = CoupledFmuState;

    const IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const DESCRIPTION: &'static str = crate::generated_description!("CompressorInShell");
    const GUID: &'static str = crate::generated_guid!("CompressorInShell");

    fn table() -> &'static [Variable<Source>] {
        variables::table()
    }

    fn fresh() -> Self {
        CompressorInShell {
            state: CoupledFmuState::fresh(),
            integrator: None,
            frequencies: None,
            reads: Reads::default(),
        }
    }

    fn read(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        Ok(match source {
            Source::Time => clock.time,
            Source::Parameter(p) => self.state.params[p],
            Source::Setting(Setting::StartMode) => f64::from(self.state.start_mode.value()),
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start,
            Source::Derived(d) => self.derived(d).map_err(|e| e.to_string())?,
            Source::Signal(s) => self.signal(clock, s).map_err(|e| e.to_string())?,
            Source::Input(_) => return Err(common::not_served(source, Self::IDENTIFIER)),
        })
    }

    fn validate(source: Source, value: f64) -> Result<(), String> {
        common::validate(source, value, || {
            common::name_of(variables::table(), source)
        })
    }

    fn check_combination(&self, changes: &[(Source, f64)]) -> Result<(), String> {
        common::check_parameter_changes(&self.state.params, changes, Coupled::new)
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
                    self.integrator = None;
                    self.frequencies = None;
                }
            }
            Source::Setting(Setting::StartMode) => {
                self.state.start_mode = start_mode(value).map_err(|e| e.to_string())?;
            }
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start = value,
            _ => return Err("the variable cannot be set".to_string()),
        }
        Ok(())
    }

    /// The first derivative of `crank.speed` [Hz/s] for the next step only.
    fn set_input_derivative(&mut self, source: Source, value: f64) -> Result<(), String> {
        if source != Source::Parameter(Param::CrankSpeed) {
            return Err("only crank.speed is an input".to_string());
        }
        self.state.speed_rate = value;
        self.state.speed_rate_now = value;
        self.reads.clear();
        Ok(())
    }

    /// Checks the parameters together and places both bodies at rest or on
    /// the coupled periodic steady state of the start speed.
    fn initialize(&mut self, clock: &Clock) -> Result<(), String> {
        let start = self.initial_state(clock).map_err(|e| e.to_string())?;
        self.state.motion = CoupledMotion::from(&start);
        self.state.rms = RunningSquares::zero(SQUARED);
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
        let (omega, alpha) = (omega_of(speed), omega_of(rate));
        let uncounted = common::uncounted(self.state.rms_start, clock, h);
        let mut state = self.state.motion.state(now);
        let integrator = self.integrator().map_err(|e| e.to_string())?;
        let mut integral = [0.0; SQUARED];
        if uncounted > 0.0 {
            integrator
                .step(&mut state, uncounted, omega, alpha)
                .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let squares = integrator
                .step_with_square_integral(
                    &mut state,
                    h - uncounted,
                    omega + alpha * uncounted,
                    alpha,
                )
                .map_err(|e| e.to_string())?;
            integral[..3].copy_from_slice(&squares.sensor);
            integral[3..].copy_from_slice(&squares.cabinet);
        }
        let motion = CoupledMotion::from(&state);
        if !(bounded(motion.values()) && integral.iter().all(|x| x.is_finite())) {
            return Err(format!(
                "the step from {now} s by {h} s gives a state that is not finite; \
                 nothing was changed"
            ));
        }
        if rate != 0.0 {
            self.state
                .params
                .set(Param::CrankSpeed, end_speed)
                .map_err(|e| e.to_string())?;
        }
        self.state.motion = motion;
        self.state.speed_rate_now = rate;
        self.state.speed_rate = 0.0;
        self.state.rms.add(&integral);
        self.reads.clear();
        Ok(())
    }

    fn save(&self) -> CoupledFmuState {
        self.state.clone()
    }

    /// After initialisation the parameters must form a valid coupled system.
    fn restore(state: CoupledFmuState, clock: &Clock) -> Result<Self, String> {
        check_saved(&state, clock).map_err(|why| format!("corrupted FMU state: {why}"))?;
        let mut model = CompressorInShell {
            state,
            integrator: None,
            frequencies: None,
            reads: Reads::default(),
        };
        if clock.is_initialised() {
            model
                .integrator()
                .map_err(|e| format!("the saved parameters are refused: {e}"))?;
        }
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::Fmu;
    use crate::fmi2::models::testing::{reals, set_derivatives, started};

    #[test]
    fn the_periodic_start_repeats_after_one_crank_period() {
        // The default speed's period in 40 exact steps: the state and the
        // outputs come back to their start values up to rounding (1e-9
        // relative allows 1e4 ulps of accumulated rounding per step).
        let mut i = started::<CompressorInShell>(|_| {});
        let names = [
            "sensor.ax",
            "shellSensor.az",
            "cabinet.Fz",
            "shell.x",
            "base.Fy",
        ];
        let start = reals(&mut i, &names);
        let period = 1.0 / reals(&mut i, &["crank.speed"])[0];
        let h = period / 40.0;
        for n in 0..40 {
            i.do_step(n as f64 * h, h).unwrap();
        }
        let end = reals(&mut i, &names);
        for (k, name) in names.iter().enumerate() {
            let scale = start[k]
                .abs()
                .max(1e-6 * start.iter().map(|x| x.abs()).fold(0.0, f64::max));
            assert!(
                (end[k] - start[k]).abs() <= 1e-9 * scale.max(1e-300),
                "{name}: {} vs {}",
                end[k],
                start[k]
            );
        }
    }

    #[test]
    fn each_output_group_read_alone_has_the_bits_of_the_library_outputs() {
        // One variable per call, so each group is computed by its own method
        // (the compressor's sensor rows without the shell's, ...): exact
        // equality, as the per-output methods run the same products in the
        // same order as CoupledIntegrator::outputs.
        let mut i = started::<CompressorInShell>(|_| {});
        let before = i.model().state().motion.state(0.0);
        i.do_step(0.0, 1e-3).unwrap();
        let params = Parameters::default();
        let mut integrator = CoupledIntegrator::new(&Coupled::new(&params).unwrap()).unwrap();
        let omega = TAU * params[Param::CrankSpeed];
        let mut state = before;
        integrator.step(&mut state, 1e-3, omega, 0.0).unwrap();
        let want = integrator.outputs(&state, omega, 0.0);
        let (c, s) = (&want.compressor, &want.shell);
        let cases = [
            ("cabinet.Fz", s.cabinet[2]),
            ("sensor.ay", c.sensor_acc[1]),
            ("base.My", c.base[4]),
            ("shellSensor.az", s.sensor_acc[2]),
            ("cg.alphaX", c.cg_acc[3]),
            ("cg.z", c.q[2]),
            ("shell.vy", s.v[1]),
            ("sensor.ax", c.sensor_acc[0]),
        ];
        for (name, value) in cases {
            let got = reals(&mut i, &[name])[0];
            assert_eq!(got.to_bits(), value.to_bits(), "{name}: {got} vs {value}");
        }
    }

    #[test]
    fn a_speed_ramp_steps_as_the_library() {
        let mut i = started::<CompressorInShell>(|_| {});
        let before = i.model().state().motion.state(0.0);
        set_derivatives(&mut i, &[("crank.speed", 100.0)]);
        i.do_step(0.0, 1e-3).unwrap();
        let params = Parameters::default();
        let mut integrator = CoupledIntegrator::new(&Coupled::new(&params).unwrap()).unwrap();
        let speed = params[Param::CrankSpeed];
        let mut state = before;
        integrator
            .step(&mut state, 1e-3, TAU * speed, TAU * 100.0)
            .unwrap();
        let want = integrator.outputs(&state, TAU * (speed + 0.1), TAU * 100.0);
        let got = reals(
            &mut i,
            &["sensor.az", "shellSensor.ax", "cabinet.Mx", "crank.speed"],
        );
        assert_eq!(got[0].to_bits(), want.compressor.sensor_acc[2].to_bits());
        assert_eq!(got[1].to_bits(), want.shell.sensor_acc[0].to_bits());
        assert_eq!(got[2].to_bits(), want.shell.cabinet[3].to_bits());
        assert!((got[3] - (speed + 0.1)).abs() < 1e-12);
    }

    #[test]
    fn twelve_natural_frequencies_ascend() {
        let mut i = started::<CompressorInShell>(|_| {});
        let names: Vec<String> = (1..=12).map(|k| format!("derived.mode.f{k}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let f = reals(&mut i, &names);
        assert!(f[0] > 0.0 && f.windows(2).all(|w| w[0] <= w[1]), "{f:?}");
    }
}
