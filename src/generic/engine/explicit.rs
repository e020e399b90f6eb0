//! The engine of every explicit block: outputs that are closed forms of the
//! time since the start, with no state but the clock. Co-Simulation steps
//! only move the clock (any step gives the same values) and serves output
//! derivatives; Model Exchange has no continuous state, and the block's
//! switching times are its time events: between two, the piece that holds
//! the last event stays frozen (as an integrator stepping up to a switch
//! must see it).

use std::marker::PhantomData;

use compressor_physics::blocks::{ExplicitBlock, Interface, Role};

use crate::generic::clock::Clock;
use crate::generic::engine::values::{check_parameter_changes, Values};
use crate::generic::engine::{name_of, Engine, EventInfo};
use crate::generic::machine::Kind;

/// An explicit engine's part of an FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct ExplicitState<B: ExplicitBlock> {
    /// Parameters.
    pub values: Values,
    /// Model Exchange: the piece frozen at the last event.
    pub piece: Option<B::Piece>,
}

/// The engine of the explicit block `B`.
pub struct ExplicitEngine<B: ExplicitBlock> {
    values: Values,
    /// Model Exchange: the piece frozen at the last event.
    piece: Option<B::Piece>,
    schedule: Option<B::Schedule>,
    block: PhantomData<B>,
}

impl<B: ExplicitBlock> ExplicitEngine<B> {
    fn schedule(&mut self) -> Result<&B::Schedule, String> {
        if self.schedule.is_none() {
            self.schedule = Some(B::schedule(&self.values.params).map_err(|e| e.to_string())?);
        }
        Ok(self.schedule.as_ref().expect("set above"))
    }

    /// Time since the run's start [s] (before initialisation: its start).
    fn elapsed(clock: &Clock) -> f64 {
        clock.time - clock.start_time
    }

    /// The piece the values follow now: Model Exchange's frozen one after
    /// initialisation, else the one that holds the instant.
    fn piece(&mut self, clock: &Clock) -> Result<B::Piece, String> {
        if let (Kind::ModelExchange, true, Some(piece)) =
            (clock.kind, clock.is_initialised(), self.piece)
        {
            return Ok(piece);
        }
        Ok(B::piece_at(self.schedule()?, Self::elapsed(clock)))
    }
}

impl<B: ExplicitBlock> Engine for ExplicitEngine<B> {
    type Value = B::Value;
    type Saved = ExplicitState<B>;

    const IDENTIFIER: &'static str = B::IDENTIFIER;

    fn interface() -> &'static Interface<Role<B::Value>> {
        B::interface()
    }

    fn fresh() -> Self {
        ExplicitEngine {
            values: Values::fresh(0),
            piece: None,
            schedule: None,
            block: PhantomData,
        }
    }

    fn read(&mut self, clock: &Clock, role: Role<B::Value>) -> Result<f64, String> {
        if let Some(value) = self.values.read(role) {
            return Ok(value);
        }
        match role {
            Role::Time => Ok(clock.time),
            Role::Value(value) => {
                let piece = self.piece(clock)?;
                Ok(B::value(
                    self.schedule()?,
                    value,
                    Self::elapsed(clock),
                    piece,
                ))
            }
            other => Err(format!(
                "{} is not a value of this block",
                name_of(B::interface(), other)
            )),
        }
    }

    fn check_combination(&self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        check_parameter_changes(&self.values.params, changes, B::schedule)
    }

    fn write(&mut self, changes: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        for (role, value) in changes {
            if self.values.write(*role, *value)? {
                self.schedule = None;
            }
        }
        Ok(())
    }

    fn set_input_derivatives(&mut self, _: &[(Role<B::Value>, f64)]) -> Result<(), String> {
        Err("the block has no inputs".to_string())
    }

    fn output_derivative(
        &mut self,
        clock: &Clock,
        role: Role<B::Value>,
        order: u32,
    ) -> Result<f64, String> {
        match role {
            Role::Value(value) => {
                let piece = self.piece(clock)?;
                Ok(B::derivative(
                    self.schedule()?,
                    value,
                    Self::elapsed(clock),
                    piece,
                    order,
                ))
            }
            other => Err(format!(
                "{} has no output derivative",
                name_of(B::interface(), other)
            )),
        }
    }

    fn initialize(&mut self, clock: &Clock, kind: Kind) -> Result<(), String> {
        self.schedule = None;
        let piece = B::piece_at(self.schedule()?, Self::elapsed(clock));
        self.piece = (kind == Kind::ModelExchange).then_some(piece);
        Ok(())
    }

    /// The values are functions of time: the clock's advance is the whole step.
    fn step(&mut self, _: &Clock, _: f64) -> Result<(), String> {
        Ok(())
    }

    fn state_count() -> usize {
        0
    }

    fn states(&mut self, _: &Clock, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn set_states(&mut self, _: &[f64]) -> Result<(), String> {
        Ok(())
    }

    fn derivatives(&mut self, _: &Clock, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn nominals(&mut self, _: &Clock, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn time_changed(&mut self) {}

    fn new_discrete_states(&mut self, clock: &Clock) -> EventInfo {
        let s = Self::elapsed(clock);
        let Ok(schedule) = self.schedule() else {
            return EventInfo {
                next_time_event: None,
            };
        };
        // A master's time may fall short of the switch by rounding: the
        // piece of the switch at hand starts now.
        let ahead = s + 1e-13 * s.abs().max(1.0);
        let piece = B::piece_at(schedule, ahead);
        let next = B::next_switch(schedule, s);
        self.piece = Some(piece);
        EventInfo {
            next_time_event: next.map(|t| t + clock.start_time),
        }
    }

    fn directional_derivative(
        &mut self,
        _: &Clock,
        _: Kind,
        unknowns: &[Role<B::Value>],
        knowns: &[(Role<B::Value>, f64)],
        out: &mut [f64],
    ) -> Result<(), String> {
        // No inputs and no states: nothing is a known, every output's
        // derivative along the empty seed is zero.
        if let Some((role, _)) = knowns.first() {
            return Err(format!(
                "{} is not a known here: this block has no inputs and no continuous states",
                name_of(B::interface(), *role)
            ));
        }
        for (role, slot) in unknowns.iter().zip(out.iter_mut()) {
            match role {
                Role::Value(_) => *slot = 0.0,
                other => {
                    return Err(format!(
                        "{} is not an unknown: the unknowns are the outputs",
                        name_of(B::interface(), *other)
                    ))
                }
            }
        }
        Ok(())
    }

    fn save(&mut self) -> ExplicitState<B> {
        ExplicitState {
            values: self.values.clone(),
            piece: self.piece,
        }
    }

    /// The parameters were each checked while decoding; a frozen piece
    /// belongs to Model Exchange after initialisation, and is the piece of
    /// now or of the instant just before.
    fn restore(saved: ExplicitState<B>, clock: &Clock) -> Result<Self, String> {
        let corrupted = |why: String| format!("corrupted FMU state: {why}");
        saved.values.check(0).map_err(corrupted)?;
        let mut engine = ExplicitEngine {
            values: saved.values,
            piece: saved.piece,
            schedule: None,
            block: PhantomData,
        };
        let expected = clock.kind == Kind::ModelExchange && clock.is_initialised();
        if let Some(piece) = saved.piece {
            let s = Self::elapsed(clock);
            let schedule = engine.schedule()?;
            let before = s - 1e-9 * s.abs().max(1.0);
            let known = [B::piece_at(schedule, s), B::piece_at(schedule, before)];
            if !expected || !known.contains(&piece) {
                return Err(corrupted(format!(
                    "the piece {piece:?} is not the cycle's at {s} s"
                )));
            }
        } else if expected {
            return Err(corrupted(
                "a Model Exchange state without its piece".to_string(),
            ));
        }
        Ok(engine)
    }
}
