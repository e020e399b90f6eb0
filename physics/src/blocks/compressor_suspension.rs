//! CompressorSuspension: the compressor on its four springs in a shell
//! whose motion at B is an input (zero: the rigid shell), docs/model.md §2-8
//! and §11.2.
//!
//! Plant: `x = [q; q']` (12), the plant input `u = q_s + beta q_s'` (6) of
//! the twelve `shell.*` inputs, the sensor acceleration square-integrated.
//! Output groups: the sensor acceleration, the CG acceleration (the rate of
//! the velocity states) and the load on the shell at B.
//!
//! The table's order is frozen: value references 0 to 87 are the first
//! release's, 88 to 99 the shell inputs, later variables are appended.

use crate::blocks::terminals;
use std::sync::LazyLock;

use nalgebra::{SMatrix, SVector};

use crate::blocks::plant::{GroupSpec, LinearPlant, OutputGroup, StateSet};
use crate::blocks::rows::{self, CompressorGroups, Row, SpringValue};
use crate::blocks::table::{Capabilities, Interface};
use crate::blocks::{Block, LinearBlock, ParamClass, Role, ValueDependencies};
use crate::model::choices::ENUMERATIONS;
use crate::model::compressor::Compressor;
use crate::model::integrate::{state_space, CompressorStateSpace};
use crate::model::params::{Param, ParamGroup, Parameters};
use crate::model::steady::PeriodicSolution;
use crate::model::{modes, presets, ModelError};

/// The compressor block.
pub struct CompressorSuspension;

/// A value only the compressor (alone or in its shell) knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyValue {
    /// A derived value of the spring.
    Spring(SpringValue),
    /// Natural frequency number k (0-based, ascending) [Hz].
    Frequency(u8),
    /// Largest spring-top displacement from equilibrium [m].
    MountExcursion,
}

/// The sensor acceleration (3 rows, square-integrated).
pub const SENSOR: u8 = 0;
/// The CG acceleration (6 rows), the rates of the velocity states.
pub const CG_ACCELERATION: u8 = 1;
/// The load on the shell at B (6 rows).
pub const BASE: u8 = 2;

/// The last parameter whose variable follows `time` directly. Value
/// references are positions in the table and never move, so the variables of
/// parameters added to the table later are appended at its end.
const LAST_FIRST_RELEASE_PARAMETER: Param = Param::Gravity;

fn build_table() -> Vec<Row<BodyValue>> {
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
    table.extend(rows::spring_values(BodyValue::Spring));
    table.extend(rows::mode_frequencies(6, BodyValue::Frequency));
    let groups = CompressorGroups {
        sensor: SENSOR,
        cg_acceleration: CG_ACCELERATION,
        base: BASE,
    };
    table.extend(rows::compressor_outputs(
        groups,
        0,
        6,
        BodyValue::MountExcursion,
    ));
    // New variables are appended: parameters added after the first release,
    // the shell-motion inputs, then the crank's rate input and the Model
    // Exchange states.
    table.extend(added.iter().map(|p| rows::parameter(*p, &defaults)));
    table.extend(rows::shell_motion_inputs());
    table.push(rows::crank_speed_rate_input());
    table.extend(rows::crank_rotation());
    table.extend(rows::square_integrals(&rows::SENSOR_SQUARES));
    table
}

static INTERFACE: LazyLock<Interface<Role<BodyValue>>> = LazyLock::new(|| {
    let variables = build_table();
    Interface {
        identifier: CompressorSuspension::IDENTIFIER,
        description: "Hermetic refrigerator compressor on four helical springs: 6-DoF rigid body, \
             slider-crank and unbalance excitation, the shell motion at the base centre as an input \
             (zero: a rigid shell), exact linear time integration",
        units: rows::units_used(&variables),
        variables,
        capabilities: Capabilities::INTERPOLATING,
        enumerations: &ENUMERATIONS,
    }
});

/// What a body value depends on (the compressor alone or in its shell).
pub fn body_value_dependencies(value: BodyValue) -> ValueDependencies {
    match value {
        BodyValue::Spring(_) => ValueDependencies {
            states: StateSet::Empty,
            time: false,
            params: &[ParamClass::Spring, ParamClass::Body, ParamClass::Gravity],
        },
        BodyValue::Frequency(_) => ValueDependencies {
            states: StateSet::Empty,
            time: false,
            params: &[
                ParamClass::Body,
                ParamClass::Mounts,
                ParamClass::Spring,
                ParamClass::Gravity,
                ParamClass::Shell,
            ],
        },
        BodyValue::MountExcursion => ValueDependencies {
            states: StateSet::Ranges(&[(0, 6)]),
            time: false,
            params: &[ParamClass::Body, ParamClass::Mounts],
        },
    }
}

/// The spring value `which` of `model`.
pub fn spring_value(model: &Compressor, which: SpringValue) -> f64 {
    let spring = &model.spring;
    let design = spring.design;
    match which {
        SpringValue::AxialRate => spring.axial_rate,
        SpringValue::LateralRate => spring.lateral_rate,
        SpringValue::LoadedLength => spring.loaded_length.unwrap_or(0.0),
        SpringValue::FreeLength => design.map_or(0.0, |d| d.free_length),
        SpringValue::SpringIndex => design.map_or(0.0, |d| d.index),
        SpringValue::SafetyFactor => design.map_or(0.0, |d| d.safety_factor),
        SpringValue::BucklingMargin => design.map_or(0.0, |d| d.buckling_margin),
        SpringValue::StaticSag => spring.static_sag,
    }
}

/// The excursion's change along `dq` at `q`: the derivative of the largest
/// spring-top displacement norm (of the spring that is largest; zero at rest).
pub fn excursion_tangent(model: &Compressor, q: &SVector<f64, 6>, dq: &SVector<f64, 6>) -> f64 {
    let mut best = (0.0, 0.0);
    for t in &model.mount_maps {
        let u = t * q;
        let norm = u.norm();
        if norm > best.0 {
            best = (norm, u.dot(&(t * dq)) / norm);
        }
    }
    best.1
}

/// The periodic state `[q; q']` of a second-order model against
/// `[cos a, sin a, cos 2a, sin 2a]` at `omega` [rad/s], from its own harmonic
/// balance (for `D` coordinates, `N = 2 D` states).
pub fn second_order_periodic<const D: usize, const N: usize, S>(
    system: &S,
    omega: f64,
) -> Result<SMatrix<f64, N, 4>, ModelError>
where
    S: crate::model::SecondOrder<D>,
    nalgebra::Const<D>: nalgebra::DimMin<nalgebra::Const<D>, Output = nalgebra::Const<D>>,
{
    assert_eq!(N, 2 * D, "{D} coordinates make {} states", 2 * D);
    let solution = PeriodicSolution::solve(system, omega)?;
    let mut out = SMatrix::<f64, N, 4>::zeros();
    for (harmonic, (position, velocity)) in solution.harmonics.iter().zip(solution.coefficients()) {
        let column = crate::model::linear::harmonic_column(harmonic.order)?;
        out.view_mut((0, column), (D, 2)).copy_from(&position);
        out.view_mut((D, column), (D, 2)).copy_from(&velocity);
    }
    Ok(out)
}

impl Block for CompressorSuspension {
    type Value = BodyValue;
    const IDENTIFIER: &'static str = "CompressorSuspension";
    const TERMINALS: &'static [terminals::Terminal] =
        &[terminals::COMPRESSOR_MOUNT, terminals::DRIVEN_SHAFT];

    fn interface() -> &'static Interface<Role<BodyValue>> {
        &INTERFACE
    }

    fn value_dependencies(value: BodyValue) -> ValueDependencies {
        body_value_dependencies(value)
    }
}

impl LinearBlock<12, 6, 3, 12> for CompressorSuspension {
    type Model = Compressor;

    const GROUPS: &'static [GroupSpec] = &[
        // The spring deflections T(r_i) q - T(rho_i) q_s: the accelerations
        // and the load on the shell follow the shell motion at once
        // (docs/model.md §11.2).
        GroupSpec {
            rows: 3,
            states: StateSet::All,
            crank: true,
            inputs: true,
            params: &[ParamClass::Sensor],
        },
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: true,
            inputs: true,
            params: &[],
        },
        GroupSpec {
            rows: 6,
            states: StateSet::All,
            crank: false,
            inputs: true,
            params: &[],
        },
    ];
    const ACCELERATIONS: &'static [(u8, u8)] = &[(CG_ACCELERATION, 6)];
    const DYNAMICS: &'static [ParamClass] = &[
        ParamClass::Body,
        ParamClass::Mounts,
        ParamClass::Spring,
        ParamClass::Damping,
        ParamClass::Gravity,
        ParamClass::Forcing,
    ];

    fn plant(params: &Parameters) -> Result<LinearPlant<Compressor, 12, 6, 3, 12>, ModelError> {
        let model = Compressor::new(params)?;
        let CompressorStateSpace {
            system,
            minv_force,
            minv_coupling,
            ..
        } = state_space(&model)?;
        let accelerations = system.system.fixed_rows::<6>(6).into_owned();
        let sensor = OutputGroup::new(
            &system.output_state,
            &system.output_force,
            &system.output_input,
        );
        let cg = OutputGroup::new(&accelerations, &minv_force, &minv_coupling[0]);
        let mut base_state = SMatrix::<f64, 6, 12>::zeros();
        base_state
            .fixed_columns_mut::<6>(0)
            .copy_from(&model.base_stiffness);
        base_state
            .fixed_columns_mut::<6>(6)
            .copy_from(&model.base_damping);
        // K_ss q_s + C_ss q_s' = K_ss u with C_ss = beta K_ss.
        let base = OutputGroup::new(&base_state, &SMatrix::zeros(), &(-model.shell_stiffness));
        let mut input_map = SMatrix::<f64, 6, 12>::zeros();
        for k in 0..6 {
            input_map[(k, k)] = 1.0;
            input_map[(k, k + 6)] = model.beta;
        }
        let frequencies = modes(&model).iter().map(|m| m.frequency).collect();
        Ok(LinearPlant::new(
            model,
            system,
            input_map,
            vec![sensor, cg, base],
            second_order_periodic::<6, 12, Compressor>,
            frequencies,
        ))
    }

    fn value(
        plant: &LinearPlant<Compressor, 12, 6, 3, 12>,
        value: BodyValue,
        x: &SVector<f64, 12>,
    ) -> f64 {
        match value {
            BodyValue::Spring(which) => spring_value(&plant.model, which),
            BodyValue::Frequency(k) => plant
                .frequencies()
                .get(usize::from(k))
                .copied()
                .unwrap_or(0.0),
            BodyValue::MountExcursion => plant
                .model
                .mount_excursion(&x.fixed_rows::<6>(0).into_owned()),
        }
    }

    fn value_tangent(
        plant: &LinearPlant<Compressor, 12, 6, 3, 12>,
        value: BodyValue,
        x: &SVector<f64, 12>,
        dx: &SVector<f64, 12>,
    ) -> f64 {
        match value {
            BodyValue::Spring(_) | BodyValue::Frequency(_) => 0.0,
            BodyValue::MountExcursion => excursion_tangent(
                &plant.model,
                &x.fixed_rows::<6>(0).into_owned(),
                &dx.fixed_rows::<6>(0).into_owned(),
            ),
        }
    }
}
