//! The CompressorShell FMU's variable table (the one source of truth for its
//! value references, description, GUID and documentation): the shell body on
//! four grommets to the cabinet, driven by the load at B from the
//! compressor's springs (docs/model.md §11.3). Value references are frozen
//! once published; later variables are appended. Also compiled into
//! `build.rs`.

use std::sync::LazyLock;

use crate::fmi2::models::rows::{self, Variable, UNITS};
use crate::fmi2::models::sources::{Source, LOAD};
use crate::fmi2::table::{self, Capabilities, Interface};
use compressor_physics::model::params::Param;

/// The FMU's model identifier (library and archive name).
pub const MODEL_IDENTIFIER: &str = "CompressorShell";

fn build_table() -> Vec<Variable> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(Param::is_shell));
    table.push(rows::rms_start_time(
        "Time from which the rms.cabinet.* values average the squared cabinet force and moment",
    ));
    table.extend(rows::mode_frequencies(6));
    table.extend(rows::load_inputs());
    // The motion and the cabinet load are states; the acceleration follows
    // the load at once: M_s q_s'' = f_B - C_g q_s' - K_g q_s.
    table.extend(rows::shell_motion_outputs());
    table.extend(rows::shell_outputs(&LOAD));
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
        description: "Shell of a hermetic refrigerator compressor on four rubber grommets to the \
             cabinet: 6-DoF rigid body driven by the load at the base centre, exact linear time \
             integration",
        variables: table(),
        units: UNITS,
        capabilities: Capabilities::INTERPOLATING,
        enumerations: &[],
    }
}

/// Value reference of the variable named `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    table::value_reference_in(table(), name)
}
