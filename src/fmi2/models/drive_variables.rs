//! The CompressorDrive FMU's variable table (the one source of truth for its
//! value references, description, GUID and documentation): the thermostat's
//! on/off cycle as the crank speed (docs/model.md §12), with its derivative
//! for masters that interpolate. Value references are frozen once
//! published; later variables are appended. Also compiled into `build.rs`.

use std::sync::LazyLock;

use crate::fmi2::models::rows::{self, Variable};
use crate::fmi2::table::{self, Capabilities, Interface, UnitDefinition};
use compressor_physics::model::params::{Param, ParamGroup, Parameters};
use compressor_physics::model::presets;

/// The FMU's model identifier (library and archive name).
pub const MODEL_IDENTIFIER: &str = "CompressorDrive";

/// The highest output derivative served: the speed's rate.
pub const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

fn build_table() -> Vec<Variable> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(|p| p.group() == ParamGroup::Drive));
    table.extend(rows::drive_outputs());
    table
}

static TABLE: LazyLock<Vec<Variable>> = LazyLock::new(build_table);
static UNITS: LazyLock<Vec<UnitDefinition>> = LazyLock::new(|| rows::units_used(table()));

/// The variable table; a variable's value reference is its index.
pub fn table() -> &'static [Variable] {
    &TABLE
}

/// The interface `build.rs` writes the model description from.
pub fn interface() -> Interface<crate::fmi2::models::sources::Source> {
    let defaults: Parameters = presets::paper();
    Interface {
        identifier: MODEL_IDENTIFIER,
        description: "Drive of a hermetic refrigerator compressor: the thermostat's on/off cycle \
             as crank speed (start ramp, running, exponential coast-down), with its time \
             derivative",
        variables: table(),
        units: &UNITS,
        enumerations: &[],
        capabilities: Capabilities {
            can_interpolate_inputs: false,
            max_output_derivative_order: MAX_OUTPUT_DERIVATIVE_ORDER,
            // One thermostat cycle of the paper preset.
            stop_time: defaults[Param::DriveOnTime] + defaults[Param::DriveOffTime],
        },
    }
}

/// Value reference of the variable named `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    table::value_reference_in(table(), name)
}
