//! CompressorDrive: the thermostat's on/off cycle as the crank speed
//! (docs/model.md §12), closed forms of the time since the start with their
//! switching times (the ramp's end, switch-off, switch-on) as time events.
//! Value references are frozen once published; later variables are appended.

use crate::blocks::terminals;
use std::sync::LazyLock;

use crate::blocks::plant::StateSet;
use crate::blocks::rows::{self, Row};
use crate::blocks::table::{Capabilities, Interface};
use crate::blocks::{Block, ExplicitBlock, Role, ValueDependencies};
use crate::model::params::{Param, ParamGroup, Parameters};
use crate::model::{presets, DriveCycle, DrivePiece, ModelError};

/// The drive block.
pub struct CompressorDrive;

/// The drive's outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveValue {
    /// The crank speed [Hz].
    Speed,
    /// Its rate [Hz/s].
    SpeedRate,
}

/// The highest output derivative served in Co-Simulation: the speed's rate.
pub const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

fn build_table() -> Vec<Row<DriveValue>> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(|p| p.group() == ParamGroup::Drive));
    table.extend(rows::drive_outputs(
        DriveValue::Speed,
        DriveValue::SpeedRate,
    ));
    table
}

static INTERFACE: LazyLock<Interface<Role<DriveValue>>> = LazyLock::new(|| {
    let defaults: Parameters = presets::paper();
    let variables = build_table();
    Interface {
        identifier: CompressorDrive::IDENTIFIER,
        description: "Drive of a hermetic refrigerator compressor: the thermostat's on/off cycle \
             as crank speed (start ramp, running, exponential coast-down), with its time \
             derivative",
        units: rows::units_used(&variables),
        variables,
        enumerations: &[],
        capabilities: Capabilities {
            can_interpolate_inputs: false,
            max_output_derivative_order: MAX_OUTPUT_DERIVATIVE_ORDER,
            // One thermostat cycle of the paper preset.
            stop_time: defaults[Param::DriveOnTime] + defaults[Param::DriveOffTime],
        },
    }
});

impl Block for CompressorDrive {
    type Value = DriveValue;
    const IDENTIFIER: &'static str = "CompressorDrive";
    const TERMINALS: &'static [terminals::Terminal] = &[terminals::DRIVING_SHAFT];

    fn interface() -> &'static Interface<Role<DriveValue>> {
        &INTERFACE
    }

    fn value_dependencies(value: DriveValue) -> ValueDependencies {
        match value {
            DriveValue::Speed | DriveValue::SpeedRate => ValueDependencies {
                states: StateSet::Empty,
                time: true,
                params: &[crate::blocks::ParamClass::Drive],
            },
        }
    }
}

impl ExplicitBlock for CompressorDrive {
    type Schedule = DriveCycle;
    type Piece = DrivePiece;

    /// Every value was checked on its own when set; every combination is a cycle.
    fn schedule(params: &Parameters) -> Result<DriveCycle, ModelError> {
        Ok(DriveCycle::new(params))
    }

    fn piece_at(cycle: &DriveCycle, s: f64) -> DrivePiece {
        cycle.piece_at(s)
    }

    fn value(cycle: &DriveCycle, value: DriveValue, s: f64, piece: DrivePiece) -> f64 {
        let (speed, rate) = cycle.on_piece(s, piece);
        match value {
            DriveValue::Speed => speed,
            DriveValue::SpeedRate => rate,
        }
    }

    fn derivative(
        cycle: &DriveCycle,
        value: DriveValue,
        s: f64,
        piece: DrivePiece,
        order: u32,
    ) -> f64 {
        let (speed, rate) = cycle.on_piece(s, piece);
        let coasting = piece.phase == crate::model::DrivePhase::Coasting;
        let tau = cycle.coast_time_constant;
        // Speed derivatives of order n: the rate, then (coasting) speed / (-tau)^n.
        let nth = |n: u32| match (n, coasting) {
            (0, _) => speed,
            (1, _) => rate,
            (n, true) => speed / (-tau).powi(n as i32),
            (_, false) => 0.0,
        };
        match value {
            DriveValue::Speed => nth(order),
            DriveValue::SpeedRate => nth(order + 1),
        }
    }

    fn next_switch(cycle: &DriveCycle, s: f64) -> Option<f64> {
        cycle.next_switch(s)
    }
}
