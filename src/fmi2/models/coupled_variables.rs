//! The CompressorInShell FMU's variable table (the one source of truth for
//! its value references, description, GUID and documentation): the
//! compressor on its springs in the shell on grommets, the exact coupled
//! 12-DoF system (docs/model.md §11.4), crank speed in. Value references are
//! frozen once published; later variables are appended. Also compiled into
//! `build.rs`.

use std::sync::LazyLock;

use crate::fmi2::models::rows::{self, Variable, UNITS};
use crate::fmi2::models::sources::{Source, CRANK_SPEED};
use crate::fmi2::table::{self, Capabilities, Interface};
use compressor_physics::model::choices::ENUMERATIONS;
use compressor_physics::model::params::ParamGroup;

/// The FMU's model identifier (library and archive name).
pub const MODEL_IDENTIFIER: &str = "CompressorInShell";

fn build_table() -> Vec<Variable> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(|p| p.group() != ParamGroup::Drive));
    table.push(rows::start_mode());
    table.push(rows::rms_start_time(
        "Time from which rms.x, rms.y, rms.z, rms.objective and rms.cabinet.* average their squares",
    ));
    table.extend(rows::spring_values());
    table.extend(rows::mode_frequencies(12));
    // Only the crank force acts at once, on the compressor's accelerations:
    // the coupled mass matrix is block diagonal, so the shell's acceleration,
    // the spring load and the cabinet load follow the state alone.
    table.extend(rows::compressor_outputs(&[CRANK_SPEED], &[]));
    table.extend(rows::shell_motion_outputs());
    table.extend(rows::shell_outputs(&[]));
    table
}

static TABLE: LazyLock<Vec<Variable>> = LazyLock::new(build_table);

/// The variable table; a variable's value reference is its index.
pub fn table() -> &'static [Variable] {
    &TABLE
}

/// The interface `build.rs` writes the model description from.
pub fn interface() -> Interface<Source> {
    Interface {
        identifier: MODEL_IDENTIFIER,
        description:
            "Hermetic refrigerator compressor on four helical springs in its shell on four \
             rubber grommets to the cabinet: the coupled 12-DoF system, slider-crank and unbalance \
             excitation, exact linear time integration",
        variables: table(),
        units: UNITS,
        capabilities: Capabilities::INTERPOLATING,
        enumerations: &ENUMERATIONS,
    }
}

/// Value reference of the variable named `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    table::value_reference_in(table(), name)
}
