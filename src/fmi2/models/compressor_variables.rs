//! The CompressorSuspension FMU's variable table: the one source of truth
//! for the value references it serves, the `modelDescription.xml` that
//! `build.rs` writes, its GUID, and its HTML documentation.
//!
//! The compressor block on its springs in a shell whose motion at B is an
//! input (zero by default: the rigid shell). The rows are the shared ones of
//! [`rows`]; this table's order is frozen: value references 0 to 87 are the
//! first release's, later variables are appended. This file is also compiled
//! into `build.rs`.

use std::sync::LazyLock;

use crate::fmi2::models::rows;
pub use crate::fmi2::models::rows::{Variable, UNITS};
pub use crate::fmi2::models::sources::{Derived, Input, Setting, Signal, Source};
use crate::fmi2::models::sources::{CRANK_SPEED_AND_SHELL_MOTION, SHELL_MOTION};
use crate::fmi2::table::{self, Capabilities, Interface};
pub use crate::fmi2::table::{Causality, UnitDefinition, ValueType, Variability};
use compressor_physics::model::choices::ENUMERATIONS;
use compressor_physics::model::params::{Param, ParamGroup, Parameters};
use compressor_physics::model::presets;

/// The FMU's model identifier (library and archive name).
pub const MODEL_IDENTIFIER: &str = "CompressorSuspension";

/// The last parameter whose variable follows `time` directly. Value
/// references are positions in the table and never move, so the variables of
/// parameters added to the table later are appended at its end.
const LAST_FIRST_RELEASE_PARAMETER: Param = Param::Gravity;

fn build_table() -> Vec<Variable> {
    let defaults: Parameters = presets::paper();
    // The shell's own parameters belong to the shell's models: this shell is
    // the given motion at B, not a body.
    let (first_release, added) = Param::ALL
        .iter()
        .filter(|p| p.group() == ParamGroup::Compressor)
        .partition::<Vec<Param>, _>(|p| **p <= LAST_FIRST_RELEASE_PARAMETER);
    let mut table = vec![rows::time()];
    table.extend(first_release.iter().map(|p| rows::parameter(*p, &defaults)));
    table.push(rows::start_mode());
    table.push(rows::rms_start_time(
        "Time from which rms.x, rms.y, rms.z and rms.objective average the squared acceleration",
    ));
    table.extend(rows::spring_values());
    table.extend(rows::mode_frequencies(6));
    // The spring deflections T(r_i) q - T(rho_i) q_s: the accelerations and
    // the load on the shell follow the shell motion at once (docs/model.md §11.2).
    table.extend(rows::compressor_outputs(
        &CRANK_SPEED_AND_SHELL_MOTION,
        &SHELL_MOTION,
    ));
    // New variables are appended: parameters added after the first release,
    // then the shell-motion inputs.
    table.extend(added.iter().map(|p| rows::parameter(*p, &defaults)));
    table.extend(rows::shell_motion_inputs());
    table
}

static TABLE: LazyLock<Vec<Variable>> = LazyLock::new(build_table);

/// The variable table; a variable's value reference is its index. Rows are
/// only ever appended, so that value references stay what importers saved
/// (`tests/value_references.rs` freezes them).
pub fn table() -> &'static [Variable] {
    &TABLE
}

/// The interface `build.rs` writes the model description from.
pub fn interface() -> Interface<Source> {
    Interface {
        identifier: MODEL_IDENTIFIER,
        description: "Hermetic refrigerator compressor on four helical springs: 6-DoF rigid body, \
             slider-crank and unbalance excitation, the shell motion at the base centre as an input \
             (zero: a rigid shell), exact linear time integration",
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

/// Value reference of the variable named `name`, or an error naming the
/// closest variable.
pub fn lookup(name: &str) -> Result<u32, String> {
    rows::lookup_in(table(), name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_enumeration_a_variable_uses_is_declared() {
        for v in table() {
            if let ValueType::Enumeration(e) = v.value_type {
                assert!(ENUMERATIONS.contains(&e), "{}: {}", v.name, e.type_name);
            }
        }
    }

    #[test]
    fn lookup_names_the_closest_variable() {
        assert_eq!(lookup("spring.K"), Ok(20));
        assert_eq!(
            lookup("sensor.aX").unwrap_err(),
            "unknown variable 'sensor.aX', did you mean 'sensor.ax'?"
        );
        assert_eq!(
            lookup("nothing.like.it").unwrap_err(),
            "unknown variable 'nothing.like.it'"
        );
    }
}
