//! The CompressorShell binding: the shell body on four grommets to the
//! cabinet (docs/model.md §11.3), driven by the load at B, as the generic
//! FMI layer serves it.
//!
//! Inputs: `load.Fx` to `load.Mz`, each with its first derivative over the
//! next step (the load ramps exactly). The shell starts at rest in static
//! equilibrium (it has no forcing of its own, so no periodic start). A step
//! advances the state only; the sensor acceleration and the cabinet load are
//! each computed alone when first read.

use nalgebra::{Vector3, Vector6};

use crate::fmi2::binding::Binding;
use crate::fmi2::clock::{Clock, BEFORE_INITIALISATION};
use crate::fmi2::models::common::{self, bounded, RampedInputs, RunningSquares};
use crate::fmi2::models::shell_variables as variables;
use crate::fmi2::models::sources::{Derived, Input, Setting, Signal, Source};
use crate::fmi2::table::Variable;
use compressor_physics::model::{
    ModelError, Parameters, Shell, ShellIntegrator, ShellLoad, ShellState,
};

/// Number of load inputs: force and moment at B.
const LOADS: usize = 6;
/// Number of square-integrated outputs: the cabinet force and moment.
const SQUARED: usize = 6;

/// The shell model's values that `fmi2Reset` restores and an FMU state saves.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShellFmuState {
    /// Model parameters (the shell's are the table's).
    pub params: Parameters,
    /// `rms.startTime` [s].
    pub rms_start: f64,
    /// The load at B (`load.Fx` to `load.Mz`) and its derivatives.
    pub load: RampedInputs,
    /// Shell displacement at B [m, rad].
    pub q: [f64; 6],
    /// Shell velocity at B [m/s, rad/s].
    pub v: [f64; 6],
    /// Integrals of the squared cabinet force and moment since the RMS start.
    pub rms: RunningSquares,
}

impl ShellFmuState {
    fn fresh() -> ShellFmuState {
        ShellFmuState {
            params: Parameters::default(),
            rms_start: 0.0,
            load: RampedInputs::zero(LOADS),
            q: [0.0; 6],
            v: [0.0; 6],
            rms: RunningSquares::zero(SQUARED),
        }
    }

    fn shell_state(&self, time: f64) -> ShellState {
        ShellState {
            q: self.q.into(),
            v: self.v.into(),
            time,
        }
    }

    fn load_now(&self) -> Vector6<f64> {
        Vector6::from_column_slice(&self.load.value)
    }

    fn rms_duration(&self, clock: &Clock) -> f64 {
        common::rms_duration(self.rms_start, clock)
    }
}

/// The shell model of one instance.
pub struct CompressorShell {
    state: ShellFmuState,
    /// The assembled shell for `state.params`, rebuilt after a parameter change.
    integrator: Option<ShellIntegrator>,
    /// Natural frequencies of the shell on its grommets [Hz], computed on first use.
    frequencies: Option<Vec<f64>>,
    /// The output groups now, each once read; dropped whenever a value changes.
    reads: Reads,
}

/// The output groups of one instant, each computed alone when first read
/// with the bits of [`ShellIntegrator::outputs`].
#[derive(Default)]
struct Reads {
    sensor_acc: Option<Vector3<f64>>,
    cabinet: Option<Vector6<f64>>,
}

impl Reads {
    /// Drops every group (each field's tag only: cheaper than a new value).
    fn clear(&mut self) {
        self.sensor_acc = None;
        self.cabinet = None;
    }
}

fn load_name(k: usize) -> String {
    common::name_of(variables::table(), Source::Input(Input::Load(k as u8)))
}

impl CompressorShell {
    /// The model's serialisable values (for tests).
    pub fn state(&self) -> &ShellFmuState {
        &self.state
    }

    fn integrator(&mut self) -> Result<&mut ShellIntegrator, ModelError> {
        let params = &self.state.params;
        common::built(&mut self.integrator, || {
            ShellIntegrator::new(&Shell::new(params)?)
        })
    }

    /// The shell's motion now: at rest until initialisation is done.
    fn current_state(&self, clock: &Clock) -> ShellState {
        if clock.is_initialised() {
            self.state.shell_state(clock.time)
        } else {
            ShellState::rest(clock.start_time)
        }
    }

    /// The shell's sensor acceleration now, kept until a value changes.
    fn sensor_acceleration(&mut self, clock: &Clock) -> Result<Vector3<f64>, ModelError> {
        common::read_once(
            self,
            |m| &mut m.reads.sensor_acc,
            |m| {
                let (state, load) = (m.current_state(clock), m.state.load_now());
                Ok(m.integrator()?.sensor_acceleration(&state, &load))
            },
        )
    }

    /// The load into the cabinet now, kept until a value changes.
    fn cabinet_load(&mut self, clock: &Clock) -> Result<Vector6<f64>, ModelError> {
        common::read_once(
            self,
            |m| &mut m.reads.cabinet,
            |m| {
                let state = m.current_state(clock);
                Ok(m.integrator()?.cabinet_load(&state))
            },
        )
    }

    fn signal(&mut self, clock: &Clock, signal: Signal) -> Result<f64, ModelError> {
        let duration = self.state.rms_duration(clock);
        Ok(match signal {
            Signal::ShellMotion(k) => {
                let state = self.current_state(clock);
                let k = k as usize;
                if k < 6 {
                    state.q[k]
                } else {
                    state.v[k - 6]
                }
            }
            Signal::ShellSensorAcceleration(i) => self.sensor_acceleration(clock)?[i as usize],
            Signal::Cabinet(i) => self.cabinet_load(clock)?[i as usize],
            Signal::CabinetRms(i) => self.state.rms.rms(i as usize, duration),
            Signal::CabinetForceRms => self.state.rms.combined(0..3, duration),
            other => {
                return Err(ModelError::InvalidRequest(common::not_served(
                    Source::Signal(other),
                    variables::MODEL_IDENTIFIER,
                )))
            }
        })
    }
}

fn check_saved(state: &ShellFmuState, clock: &Clock) -> Result<(), String> {
    common::check_rms_start(state.rms_start)?;
    state.load.check(LOADS)?;
    if !bounded(state.q.iter().chain(&state.v)) {
        return Err("the shell motion is not finite".to_string());
    }
    state
        .rms
        .check(SQUARED, state.rms_duration(clock), clock.is_initialised())?;
    if !clock.is_initialised() && (state.q != [0.0; 6] || state.v != [0.0; 6]) {
        return Err(BEFORE_INITIALISATION.to_string());
    }
    Ok(())
}

impl Binding for CompressorShell {
    type Source = Source;
    type Saved = ShellFmuState;

    const IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const DESCRIPTION: &'static str = crate::generated_description!("CompressorShell");
    const GUID: &'static str = crate::generated_guid!("CompressorShell");

    fn table() -> &'static [Variable<Source>] {
        variables::table()
    }

    fn fresh() -> Self {
        CompressorShell {
            state: ShellFmuState::fresh(),
            integrator: None,
            frequencies: None,
            reads: Reads::default(),
        }
    }

    fn read(&mut self, clock: &Clock, source: Source) -> Result<f64, String> {
        Ok(match source {
            Source::Time => clock.time,
            Source::Parameter(p) => self.state.params[p],
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start,
            Source::Input(Input::Load(k)) => self.state.load.value[k as usize],
            Source::Derived(Derived::NaturalFrequency(k)) => {
                let shell = self
                    .integrator()
                    .map_err(|e| e.to_string())?
                    .shell()
                    .clone();
                common::frequency(&mut self.frequencies, k, || {
                    Ok(shell.modes().iter().map(|m| m.frequency).collect())
                })
                .map_err(|e| e.to_string())?
            }
            Source::Signal(s) => self.signal(clock, s).map_err(|e| e.to_string())?,
            other => return Err(common::not_served(other, Self::IDENTIFIER)),
        })
    }

    fn validate(source: Source, value: f64) -> Result<(), String> {
        common::validate(source, value, || {
            common::name_of(variables::table(), source)
        })
    }

    fn check_combination(&self, changes: &[(Source, f64)]) -> Result<(), String> {
        common::check_parameter_changes(&self.state.params, changes, Shell::new)
    }

    fn write(&mut self, source: Source, value: f64) -> Result<(), String> {
        self.reads.clear();
        match source {
            Source::Parameter(p) => {
                if common::write_parameter(&mut self.state.params, p, value)? {
                    self.integrator = None;
                    self.frequencies = None;
                }
            }
            Source::Setting(Setting::RmsStartTime) => self.state.rms_start = value,
            Source::Input(Input::Load(k)) => self.state.load.value[k as usize] = value,
            _ => return Err("the variable cannot be set".to_string()),
        }
        Ok(())
    }

    /// The first derivative of a `load.*` input for the next step only; the
    /// load ramps linearly over that step and then holds at the ramp's end.
    fn set_input_derivative(&mut self, source: Source, value: f64) -> Result<(), String> {
        match source {
            Source::Input(Input::Load(k)) => self.state.load.rate[k as usize] = value,
            _ => return Err("only load.* are inputs".to_string()),
        }
        self.reads.clear();
        Ok(())
    }

    /// Checks the shell's parameters and places it at rest.
    fn initialize(&mut self, _clock: &Clock) -> Result<(), String> {
        self.integrator().map_err(|e| e.to_string())?;
        self.state.q = [0.0; 6];
        self.state.v = [0.0; 6];
        self.state.rms = RunningSquares::zero(SQUARED);
        self.reads.clear();
        Ok(())
    }

    /// A step that would leave the state (and so the outputs, see
    /// [`common::STATE_LIMIT`]) non-finite is refused and changes nothing.
    fn step(&mut self, clock: &Clock, h: f64) -> Result<(), String> {
        let now = clock.time;
        self.state.load.check_step(h, load_name)?;
        let load = ShellLoad {
            value: self.state.load_now(),
            rate: Vector6::from_column_slice(&self.state.load.rate),
        };
        let uncounted = common::uncounted(self.state.rms_start, clock, h);
        let mut state = self.state.shell_state(now);
        let integrator = self.integrator().map_err(|e| e.to_string())?;
        let mut integral = [0.0; SQUARED];
        if uncounted > 0.0 {
            integrator
                .step(&mut state, uncounted, &load)
                .map_err(|e| e.to_string())?;
        }
        if uncounted < h {
            let rest = ShellLoad {
                value: load.value + load.rate * uncounted,
                rate: load.rate,
            };
            integral = integrator
                .step_with_square_integral(&mut state, h - uncounted, &rest)
                .map_err(|e| e.to_string())?;
        }
        let (q, v): ([f64; 6], [f64; 6]) = (state.q.into(), state.v.into());
        if !(bounded(q.iter().chain(&v)) && integral.iter().all(|x| x.is_finite())) {
            return Err(format!(
                "the step from {now} s by {h} s gives a state that is not finite; \
                 nothing was changed"
            ));
        }
        self.state.load.advance(h);
        self.state.q = q;
        self.state.v = v;
        self.state.rms.add(&integral);
        self.reads.clear();
        Ok(())
    }

    fn save(&self) -> ShellFmuState {
        self.state.clone()
    }

    /// After initialisation the parameters must form a valid shell.
    fn restore(state: ShellFmuState, clock: &Clock) -> Result<Self, String> {
        check_saved(&state, clock).map_err(|why| format!("corrupted FMU state: {why}"))?;
        let mut model = CompressorShell {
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
    use crate::fmi2::models::testing::{reals, set_derivatives, set_reals, started};

    #[test]
    fn a_held_load_ends_in_the_cabinet() {
        // Static equilibrium: once the motion has decayed (the slowest mode's
        // decay time is a few hundredths of a second with beta_g = 0.5 ms, so
        // after 3 s its part is below e^-60), the grommets pass the whole load.
        let mut i = started::<CompressorShell>(|_| {});
        let load = [("load.Fx", 3.0), ("load.Fz", -20.0), ("load.My", 0.4)];
        set_reals(&mut i, &load);
        for n in 0..3000 {
            i.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
        let got = reals(
            &mut i,
            &["cabinet.Fx", "cabinet.Fz", "cabinet.My", "shell.vz"],
        );
        for (k, (_, want)) in load.iter().enumerate() {
            assert!((got[k] - want).abs() < 1e-9 * want.abs(), "{got:?}");
        }
        assert!(got[3].abs() < 1e-12, "{got:?}");
    }

    #[test]
    fn a_ramped_load_steps_as_the_library_and_reads_its_end() {
        let mut i = started::<CompressorShell>(|_| {});
        set_reals(&mut i, &[("load.Fz", 5.0)]);
        set_derivatives(&mut i, &[("load.Fz", 2000.0)]);
        i.do_step(0.0, 1e-3).unwrap();
        let shell = Shell::new(&Parameters::default()).unwrap();
        let mut integrator = ShellIntegrator::new(&shell).unwrap();
        let mut state = ShellState::rest(0.0);
        let mut value = Vector6::zeros();
        value[2] = 5.0;
        let mut rate = Vector6::zeros();
        rate[2] = 2000.0;
        integrator
            .step(&mut state, 1e-3, &ShellLoad { value, rate })
            .unwrap();
        let got = reals(
            &mut i,
            &["shell.z", "shell.vz", "load.Fz", "shellSensor.az"],
        );
        assert_eq!(got[0].to_bits(), state.q[2].to_bits());
        assert_eq!(got[1].to_bits(), state.v[2].to_bits());
        assert_eq!(got[2], 7.0);
        let end = integrator.outputs(&state, &(value + rate * 1e-3));
        assert_eq!(got[3].to_bits(), end.sensor_acc[2].to_bits());
        // The next step holds the load at its end value.
        i.do_step(1e-3, 1e-3).unwrap();
        assert_eq!(reals(&mut i, &["load.Fz"])[0], 7.0);
    }

    #[test]
    fn the_shell_acceleration_follows_the_load_at_once() {
        // Declared in ModelStructure: shellSensor.* depend on load.* directly.
        let mut i = started::<CompressorShell>(|_| {});
        let before = reals(&mut i, &["shellSensor.az", "cabinet.Fz"]);
        set_reals(&mut i, &[("load.Fz", 10.0)]);
        let after = reals(&mut i, &["shellSensor.az", "cabinet.Fz"]);
        assert!(after[0] - before[0] > 1.0, "{before:?} {after:?}");
        assert_eq!(after[1], before[1]);
    }

    #[test]
    fn a_state_restores_to_the_same_continuation() {
        let mut a = started::<CompressorShell>(|_| {});
        set_reals(&mut a, &[("load.Fy", 2.0)]);
        for n in 0..10 {
            a.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
        let bytes = a.save().unwrap();
        let mut b = started::<CompressorShell>(|_| {});
        b.restore(&bytes).unwrap();
        for i in [&mut a, &mut b] {
            i.do_step(1e-2, 1e-3).unwrap();
        }
        let names = ["shell.y", "rms.cabinet.Fy", "rms.cabinet.F"];
        assert_eq!(reals(&mut a, &names), reals(&mut b, &names));
    }
}
