//! CompressorInShell: the compressor on its springs in the shell on
//! grommets, the exact coupled 12-DoF system (docs/model.md §11.4).
//!
//! Plant: `x = [q; q_s; q'; q_s']` (24), no plant input (the crank speed
//! drives it), the compressor sensor acceleration and the cabinet load
//! square-integrated. Output groups: both of those, the compressor's CG
//! acceleration, the springs' load on the shell, the shell sensor
//! acceleration and the shell's acceleration at B. Value references are
//! frozen once published; later variables are appended.

use crate::blocks::terminals;
use std::sync::LazyLock;

use nalgebra::{SMatrix, SVector};

use crate::blocks::compressor_suspension::{
    body_value_dependencies, excursion_tangent, second_order_periodic, spring_value, BodyValue,
};
use crate::blocks::plant::{GroupSpec, LinearPlant, OutputGroup, StateSet};
use crate::blocks::rows::{self, CompressorGroups, Row, ShellGroups};
use crate::blocks::table::{Capabilities, Interface};
use crate::blocks::{Block, LinearBlock, ParamClass, Role, ValueDependencies};
use crate::model::choices::ENUMERATIONS;
use crate::model::coupled::Coupled;
use crate::model::coupled_integrate::{state_space, CoupledStateSpace};
use crate::model::params::{ParamGroup, Parameters};
use crate::model::{modes, ModelError};

/// The coupled block.
pub struct CompressorInShell;

/// The compressor sensor acceleration (3 rows, square-integrated).
pub const SENSOR: u8 = 0;
/// The load into the cabinet (6 rows, square-integrated).
pub const CABINET: u8 = 1;
/// The compressor's CG acceleration (6 rows).
pub const CG_ACCELERATION: u8 = 2;
/// The springs' load on the shell at B (6 rows).
pub const BASE: u8 = 3;
/// The shell sensor acceleration (3 rows).
pub const SHELL_SENSOR: u8 = 4;
/// The shell's acceleration at B (6 rows).
pub const SHELL_ACCELERATION: u8 = 5;

/// The shell's states: its displacements and velocities.
const SHELL_STATES: StateSet = StateSet::Ranges(&[(6, 12), (18, 24)]);

fn build_table() -> Vec<Row<BodyValue>> {
    let mut table = vec![rows::time()];
    table.extend(rows::parameters(|p| p.group() != ParamGroup::Drive));
    table.push(rows::start_mode());
    table.push(rows::rms_start_time(
        "Time from which rms.x, rms.y, rms.z, rms.objective and rms.cabinet.* average their squares",
    ));
    table.extend(rows::spring_values(BodyValue::Spring));
    table.extend(rows::mode_frequencies(12, BodyValue::Frequency));
    // Only the crank force acts at once, on the compressor's accelerations:
    // the coupled mass matrix is block diagonal, so the shell's acceleration,
    // the spring load and the cabinet load follow the state alone.
    let compressor = CompressorGroups {
        sensor: SENSOR,
        cg_acceleration: CG_ACCELERATION,
        base: BASE,
    };
    table.extend(rows::compressor_outputs(
        compressor,
        0,
        12,
        BodyValue::MountExcursion,
    ));
    table.extend(rows::shell_motion_outputs(6, 18));
    let shell = ShellGroups {
        sensor: SHELL_SENSOR,
        cabinet: CABINET,
    };
    table.extend(rows::shell_outputs(shell, 3));
    table.push(rows::crank_speed_rate_input());
    table.extend(rows::shell_accelerations(SHELL_ACCELERATION));
    table.extend(rows::crank_rotation());
    table.extend(rows::square_integrals(&rows::SENSOR_AND_CABINET_SQUARES));
    table
}

static INTERFACE: LazyLock<Interface<Role<BodyValue>>> = LazyLock::new(|| {
    let variables = build_table();
    Interface {
        identifier: CompressorInShell::IDENTIFIER,
        description:
            "Hermetic refrigerator compressor on four helical springs in its shell on four \
             rubber grommets to the cabinet: the coupled 12-DoF system, slider-crank and unbalance \
             excitation, exact linear time integration",
        units: rows::units_used(&variables),
        variables,
        capabilities: Capabilities::INTERPOLATING,
        enumerations: &ENUMERATIONS,
    }
});

impl Block for CompressorInShell {
    type Value = BodyValue;
    const IDENTIFIER: &'static str = "CompressorInShell";
    const TERMINALS: &'static [terminals::Terminal] =
        &[terminals::CABINET, terminals::DRIVEN_SHAFT];

    fn interface() -> &'static Interface<Role<BodyValue>> {
        &INTERFACE
    }

    fn value_dependencies(value: BodyValue) -> ValueDependencies {
        body_value_dependencies(value)
    }
}

impl LinearBlock<24, 0, 9, 0> for CompressorInShell {
    type Model = Coupled;

    const GROUPS: &'static [GroupSpec] = &[
        GroupSpec {
            rows: 3,
            states: StateSet::All,
            crank: true,
            inputs: false,
            params: &[ParamClass::Sensor],
        },
        GroupSpec {
            rows: 6,
            states: SHELL_STATES,
            crank: false,
            inputs: false,
            params: &[],
        },
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: true,
            inputs: false,
            params: &[],
        },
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
            inputs: false,
            params: &[ParamClass::ShellSensor],
        },
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: false,
            inputs: false,
            params: &[],
        },
    ];
    const ACCELERATIONS: &'static [(u8, u8)] = &[(CG_ACCELERATION, 12), (SHELL_ACCELERATION, 18)];
    const DYNAMICS: &'static [ParamClass] = &[
        ParamClass::Body,
        ParamClass::Mounts,
        ParamClass::Spring,
        ParamClass::Damping,
        ParamClass::Gravity,
        ParamClass::Forcing,
        ParamClass::Shell,
    ];

    fn plant(params: &Parameters) -> Result<LinearPlant<Coupled, 24, 0, 9, 0>, ModelError> {
        let coupled = Coupled::new(params)?;
        let CoupledStateSpace {
            system,
            minv_force,
            cabinet_rows,
            ..
        } = state_space(&coupled)?;
        let accelerations = system.system.fixed_rows::<12>(12).into_owned();
        let compressor_acc = accelerations.fixed_rows::<6>(0).into_owned();
        let shell_acc = accelerations.fixed_rows::<6>(6).into_owned();
        let compressor_force = minv_force.fixed_rows::<6>(0).into_owned();
        let shell_force = minv_force.fixed_rows::<6>(6).into_owned();
        let none = SMatrix::<f64, 6, 0>::zeros();
        let sensor = OutputGroup::new(
            &system.output_state.fixed_rows::<3>(0).into_owned(),
            &system.output_force.fixed_rows::<3>(0).into_owned(),
            &SMatrix::<f64, 3, 0>::zeros(),
        );
        let cabinet = OutputGroup::new(&cabinet_rows, &SMatrix::zeros(), &none);
        let cg = OutputGroup::new(&compressor_acc, &compressor_force, &none);
        let mut base_state = SMatrix::<f64, 6, 24>::zeros();
        base_state
            .fixed_columns_mut::<12>(0)
            .copy_from(&coupled.base_stiffness);
        base_state
            .fixed_columns_mut::<12>(12)
            .copy_from(&coupled.base_damping);
        let base = OutputGroup::new(&base_state, &SMatrix::zeros(), &none);
        let shell_map = coupled.shell.sensor_map;
        let shell_sensor = OutputGroup::new(
            &(shell_map * shell_acc),
            &(shell_map * shell_force),
            &SMatrix::<f64, 3, 0>::zeros(),
        );
        let shell = OutputGroup::new(&shell_acc, &shell_force, &none);
        let frequencies = modes(&coupled).iter().map(|m| m.frequency).collect();
        Ok(LinearPlant::new(
            coupled,
            system,
            SMatrix::zeros(),
            vec![sensor, cabinet, cg, base, shell_sensor, shell],
            second_order_periodic::<12, 24, Coupled>,
            frequencies,
        ))
    }

    fn value(
        plant: &LinearPlant<Coupled, 24, 0, 9, 0>,
        value: BodyValue,
        x: &SVector<f64, 24>,
    ) -> f64 {
        match value {
            BodyValue::Spring(which) => spring_value(&plant.model.compressor, which),
            BodyValue::Frequency(k) => plant
                .frequencies()
                .get(usize::from(k))
                .copied()
                .unwrap_or(0.0),
            BodyValue::MountExcursion => plant
                .model
                .compressor
                .mount_excursion(&x.fixed_rows::<6>(0).into_owned()),
        }
    }

    fn value_tangent(
        plant: &LinearPlant<Coupled, 24, 0, 9, 0>,
        value: BodyValue,
        x: &SVector<f64, 24>,
        dx: &SVector<f64, 24>,
    ) -> f64 {
        match value {
            BodyValue::Spring(_) | BodyValue::Frequency(_) => 0.0,
            BodyValue::MountExcursion => excursion_tangent(
                &plant.model.compressor,
                &x.fixed_rows::<6>(0).into_owned(),
                &dx.fixed_rows::<6>(0).into_owned(),
            ),
        }
    }
}
