//! CompressorShell: the shell body on four grommets to the cabinet, driven
//! by the load at B (docs/model.md §11.3).
//!
//! Plant: `x = [q_s; q_s']` (12), the six `load.*` inputs as the plant input,
//! the cabinet force and moment square-integrated. Output groups: the load
//! into the cabinet, the shell sensor acceleration and the shell's
//! acceleration at B (the rate of the velocity states). The shell has no
//! forcing of its own, so it starts at rest. Value references are frozen
//! once published; later variables are appended.

use crate::blocks::terminals;
use std::sync::LazyLock;

use nalgebra::{SMatrix, SVector};

use crate::blocks::plant::{GroupSpec, LinearPlant, OutputGroup, StateSet};
use crate::blocks::rows::{self, Row, ShellGroups};
use crate::blocks::table::{Capabilities, Interface};
use crate::blocks::{Block, LinearBlock, ParamClass, Role, ValueDependencies};
use crate::model::params::{Param, Parameters};
use crate::model::shell::Shell;
use crate::model::shell_integrate::{state_space, ShellStateSpace};
use crate::model::ModelError;

/// The shell block.
pub struct CompressorShell;

/// A value only the shell knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShellValue {
    /// Natural frequency number k (0-based, ascending) of the shell on its grommets [Hz].
    Frequency(u8),
}

/// The load into the cabinet (6 rows, square-integrated).
pub const CABINET: u8 = 0;
/// The shell sensor acceleration (3 rows).
pub const SHELL_SENSOR: u8 = 1;
/// The shell's acceleration at B (6 rows), the rates of the velocity states.
pub const SHELL_ACCELERATION: u8 = 2;

fn build_table() -> Vec<Row<ShellValue>> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(Param::is_shell));
    table.push(rows::rms_start_time(
        "Time from which the rms.cabinet.* values average the squared cabinet force and moment",
    ));
    table.extend(rows::mode_frequencies(6, ShellValue::Frequency));
    table.extend(rows::load_inputs());
    // The motion and the cabinet load are states; the acceleration follows
    // the load at once: M_s q_s'' = f_B - C_g q_s' - K_g q_s.
    table.extend(rows::shell_motion_outputs(0, 6));
    let groups = ShellGroups {
        sensor: SHELL_SENSOR,
        cabinet: CABINET,
    };
    table.extend(rows::shell_outputs(groups, 0));
    table.extend(rows::shell_accelerations(SHELL_ACCELERATION));
    table.extend(rows::square_integrals(&rows::CABINET_SQUARES));
    table
}

static INTERFACE: LazyLock<Interface<Role<ShellValue>>> = LazyLock::new(|| {
    let variables = build_table();
    Interface {
        identifier: CompressorShell::IDENTIFIER,
        description: "Shell of a hermetic refrigerator compressor on four rubber grommets to the \
             cabinet: 6-DoF rigid body driven by the load at the base centre, exact linear time \
             integration",
        units: rows::units_used(&variables),
        variables,
        capabilities: Capabilities::INTERPOLATING,
        enumerations: &[],
    }
});

/// No crank drives the shell: its periodic part is zero.
fn no_periodic(_: &Shell, _: f64) -> Result<SMatrix<f64, 12, 4>, ModelError> {
    Ok(SMatrix::zeros())
}

impl Block for CompressorShell {
    type Value = ShellValue;
    const IDENTIFIER: &'static str = "CompressorShell";
    const TERMINALS: &'static [terminals::Terminal] = &[terminals::SHELL_MOUNT, terminals::CABINET];

    fn interface() -> &'static Interface<Role<ShellValue>> {
        &INTERFACE
    }

    fn value_dependencies(value: ShellValue) -> ValueDependencies {
        match value {
            ShellValue::Frequency(_) => ValueDependencies {
                states: StateSet::Empty,
                time: false,
                params: &[ParamClass::Shell],
            },
        }
    }
}

impl LinearBlock<12, 6, 6, 6> for CompressorShell {
    type Model = Shell;

    const GROUPS: &'static [GroupSpec] = &[
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: false,
            inputs: false,
            params: &[],
        },
        GroupSpec {
            rows: 3,
            states: StateSet::All,
            crank: false,
            inputs: true,
            params: &[ParamClass::ShellSensor],
        },
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: false,
            inputs: true,
            params: &[],
        },
    ];
    const ACCELERATIONS: &'static [(u8, u8)] = &[(SHELL_ACCELERATION, 6)];
    const DYNAMICS: &'static [ParamClass] = &[ParamClass::Shell];

    fn plant(params: &Parameters) -> Result<LinearPlant<Shell, 12, 6, 6, 6>, ModelError> {
        let shell = Shell::new(params)?;
        let ShellStateSpace { system, minv } = state_space(&shell)?;
        let accelerations = system.system.fixed_rows::<6>(6).into_owned();
        let cabinet = OutputGroup::new(
            &system.output_state,
            &system.output_force,
            &system.output_input,
        );
        let sensor = OutputGroup::new(
            &(shell.sensor_map * accelerations),
            &SMatrix::zeros(),
            &(shell.sensor_map * minv[0]),
        );
        let acceleration = OutputGroup::new(&accelerations, &SMatrix::zeros(), &minv[0]);
        let frequencies = shell.modes().iter().map(|m| m.frequency).collect();
        Ok(LinearPlant::new(
            shell,
            system,
            SMatrix::identity(),
            vec![cabinet, sensor, acceleration],
            no_periodic,
            frequencies,
        ))
    }

    fn value(
        plant: &LinearPlant<Shell, 12, 6, 6, 6>,
        value: ShellValue,
        _x: &SVector<f64, 12>,
    ) -> f64 {
        match value {
            ShellValue::Frequency(k) => plant
                .frequencies()
                .get(usize::from(k))
                .copied()
                .unwrap_or(0.0),
        }
    }

    fn value_tangent(
        _plant: &LinearPlant<Shell, 12, 6, 6, 6>,
        value: ShellValue,
        _x: &SVector<f64, 12>,
        _dx: &SVector<f64, 12>,
    ) -> f64 {
        match value {
            ShellValue::Frequency(_) => 0.0,
        }
    }
}
