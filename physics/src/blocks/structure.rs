//! A block's structure as a model description states it: the continuous
//! states in order with their derivatives, and what every output, state
//! derivative and initial unknown depends on, derived from the roles of the
//! table and the block's declarations (its output groups, which groups are
//! accelerations, what its dynamics and own values are computed from).
//!
//! Knowns at an instant: the inputs, the continuous states and time. Knowns
//! at initialisation: the inputs, the parameters and settings (exact start
//! values) and time. Parameters enter by class ([`ParamClass`]): a value of
//! the spring depends on every spring parameter, though a spring mode may
//! not read some of them.

use crate::blocks::plant::{GroupSpec, StateSet};
use crate::blocks::table::{Causality, Variable};
use crate::blocks::{LinearBlock, ParamClass, Role, Setting, ValueDependencies};

/// One unknown: its variable index and those of the knowns it depends on,
/// ascending (0-based).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unknown {
    /// The unknown's variable index.
    pub index: usize,
    /// The knowns' variable indices.
    pub dependencies: Vec<usize>,
}

/// What a model description's `<ModelStructure>` and the `derivative`
/// attributes say.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Structure {
    /// Every output, in table order.
    pub outputs: Vec<Unknown>,
    /// The derivative of every continuous state, in the order of the state vector.
    pub derivatives: Vec<Unknown>,
    /// The variable index of each continuous state, in the same order.
    pub states: Vec<usize>,
    /// The unknowns of initialisation, in table order.
    pub initial_unknowns: Vec<Unknown>,
}

impl Structure {
    /// The state whose derivative variable `index` is, if any.
    pub fn derivative_of(&self, index: usize) -> Option<usize> {
        self.derivatives
            .iter()
            .position(|d| d.index == index)
            .map(|k| self.states[k])
    }

    /// The order to declare the `count` variables of the table in: the
    /// table's, except that each state comes just before the first
    /// derivative that names it (OMSimulator's Python API resolves a
    /// `derivative` attribute while reading, so it must point back).
    pub fn declaration_order(&self, count: usize) -> Vec<usize> {
        let mut declared = vec![false; count];
        let mut order = Vec::with_capacity(count);
        for index in 0..count {
            let mut chain = vec![index];
            while let Some(state) = chain.last().and_then(|i| self.derivative_of(*i)) {
                if declared[state] || chain.contains(&state) {
                    break;
                }
                chain.push(state);
            }
            for i in chain.into_iter().rev() {
                if !declared[i] {
                    declared[i] = true;
                    order.push(i);
                }
            }
        }
        order
    }

    /// This structure with each table index `i` renumbered `position[i]`
    /// (a declaration's positions): outputs, initial unknowns and every
    /// dependency list ascending again; the derivatives keep the state
    /// vector's order.
    pub fn renumbered(&self, position: &[usize]) -> Structure {
        let unknown = |u: &Unknown| Unknown {
            index: position[u.index],
            dependencies: sorted(u.dependencies.iter().map(|i| position[*i]).collect()),
        };
        let ascending = |list: &[Unknown]| {
            let mut list: Vec<Unknown> = list.iter().map(unknown).collect();
            list.sort_unstable_by_key(|u| u.index);
            list
        };
        Structure {
            outputs: ascending(&self.outputs),
            derivatives: self.derivatives.iter().map(unknown).collect(),
            states: self.states.iter().map(|i| position[*i]).collect(),
            initial_unknowns: ascending(&self.initial_unknowns),
        }
    }
}

/// A block's declarations the structure follows from.
#[derive(Clone, Copy, Debug)]
pub struct Layout<V: 'static> {
    /// The output groups.
    pub groups: &'static [GroupSpec],
    /// `(group, first velocity state)` of the acceleration groups.
    pub accelerations: &'static [(u8, u8)],
    /// What the plant's dynamics are computed from.
    pub dynamics: &'static [ParamClass],
    /// Number of plant states (displacements, then velocities).
    pub plant_states: usize,
    /// Number of square-integrated outputs (the first groups' rows).
    pub squared: usize,
    /// What each own value depends on.
    pub value_dependencies: fn(V) -> ValueDependencies,
}

impl<V: Copy + PartialEq + 'static> Layout<V> {
    /// The declarations of the linear block `B`.
    pub fn linear<B, const N: usize, const U: usize, const Y: usize, const R: usize>() -> Layout<V>
    where
        B: LinearBlock<N, U, Y, R, Value = V>,
    {
        Layout {
            groups: B::GROUPS,
            accelerations: B::ACCELERATIONS,
            dynamics: B::DYNAMICS,
            plant_states: N,
            squared: Y,
            value_dependencies: B::value_dependencies,
        }
    }

    /// The declarations of a block without a plant (closed forms of time).
    pub fn explicit(value_dependencies: fn(V) -> ValueDependencies) -> Layout<V> {
        Layout {
            groups: &[],
            accelerations: &[],
            dynamics: &[],
            plant_states: 0,
            squared: 0,
            value_dependencies,
        }
    }

    /// The group and row of square-integrated output `k`.
    fn squared_row(&self, k: usize) -> Option<(usize, usize)> {
        let mut first = 0;
        for (g, spec) in self.groups.iter().enumerate() {
            let rows = usize::from(spec.rows);
            if k < first + rows {
                return Some((g, k - first));
            }
            first += rows;
        }
        None
    }
}

/// The structure of the table `variables` with the declarations `layout`.
pub fn structure<V: Copy + PartialEq + 'static>(
    variables: &[Variable<Role<V>>],
    layout: &Layout<V>,
) -> Structure {
    let find = |role: Role<V>| variables.iter().position(|v| v.role == role);
    let deps = Dependencies { variables, layout };
    let mut states = Vec::new();
    let mut derivatives = Vec::new();
    let mut push = |state: Option<usize>, derivative: Option<usize>, of: Vec<usize>| {
        if let (Some(state), Some(derivative)) = (state, derivative) {
            states.push(state);
            derivatives.push(Unknown {
                index: derivative,
                dependencies: sorted(of),
            });
        }
    };
    let half = layout.plant_states / 2;
    for k in 0..layout.plant_states {
        let state = find(Role::State(k as u8));
        if k < half {
            let velocity = find(Role::State((k + half) as u8));
            push(state, velocity, velocity.into_iter().collect());
        } else {
            let acceleration = layout.accelerations.iter().find_map(|(g, first)| {
                let row = k.checked_sub(usize::from(*first))?;
                (row < usize::from(layout.groups[usize::from(*g)].rows)).then_some((*g, row as u8))
            });
            if let Some((g, row)) = acceleration {
                push(
                    state,
                    find(Role::Output(g, row)),
                    deps.group(usize::from(g)),
                );
            }
        }
    }
    if find(Role::CrankRotation).is_some() {
        push(
            find(Role::CrankRotation),
            find(Role::CrankRotationRate),
            find(Role::CrankSpeed).into_iter().collect(),
        );
    }
    for k in 0..layout.squared {
        let of = layout
            .squared_row(k)
            .map_or_else(Vec::new, |(g, _)| deps.group(g));
        push(
            find(Role::SquareIntegral(k as u8)),
            find(Role::SquareRate(k as u8)),
            of,
        );
    }
    let outputs = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(index, v)| Unknown {
            index,
            dependencies: sorted(deps.at_an_instant(v.role)),
        })
        .collect();
    let initial_unknowns = variables
        .iter()
        .enumerate()
        .filter(|(index, v)| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) || states.contains(index)
                || derivatives.iter().any(|d| d.index == *index)
        })
        .map(|(index, v)| Unknown {
            index,
            dependencies: sorted(deps.at_initialisation(v.role)),
        })
        .collect();
    Structure {
        outputs,
        derivatives,
        states,
        initial_unknowns,
    }
}

fn sorted(mut indices: Vec<usize>) -> Vec<usize> {
    indices.sort_unstable();
    indices.dedup();
    indices
}

/// The dependency rules over one table.
struct Dependencies<'a, V: 'static> {
    variables: &'a [Variable<Role<V>>],
    layout: &'a Layout<V>,
}

impl<V: Copy + PartialEq + 'static> Dependencies<'_, V> {
    fn all(&self, keep: impl Fn(Role<V>) -> bool) -> Vec<usize> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v.role))
            .map(|(i, _)| i)
            .collect()
    }

    fn states(&self, set: StateSet) -> Vec<usize> {
        self.all(|r| matches!(r, Role::State(k) if set.contains(usize::from(k))))
    }

    fn crank(&self) -> Vec<usize> {
        self.all(|r| {
            matches!(
                r,
                Role::CrankRotation | Role::CrankSpeed | Role::CrankSpeedRate
            )
        })
    }

    fn inputs(&self) -> Vec<usize> {
        self.all(|r| matches!(r, Role::Input(_)))
    }

    fn params(&self, classes: &[ParamClass]) -> Vec<usize> {
        self.all(|r| match r {
            Role::Parameter(p) => ParamClass::of(p).is_some_and(|c| classes.contains(&c)),
            _ => false,
        })
    }

    fn role(&self, role: Role<V>) -> Vec<usize> {
        self.all(|r| r == role)
    }

    /// What output group `g` follows at an instant.
    fn group(&self, g: usize) -> Vec<usize> {
        let Some(spec) = self.layout.groups.get(g) else {
            return Vec::new();
        };
        let mut out = self.states(spec.states);
        if spec.crank {
            out.extend(self.crank());
        }
        if spec.inputs {
            out.extend(self.inputs());
        }
        out
    }

    /// What `role` follows at an instant (an output's `dependencies`). A
    /// state that is an output depends on nothing: it is a known itself.
    fn at_an_instant(&self, role: Role<V>) -> Vec<usize> {
        match role {
            Role::Output(g, _) => self.group(usize::from(g)),
            Role::CrankAngle => self.role(Role::CrankRotation),
            Role::Rms(k) => {
                let mut out = self.role(Role::SquareIntegral(k));
                out.extend(self.role(Role::Time));
                out
            }
            Role::CombinedRms(first, count) => {
                let mut out = self.all(
                    |r| matches!(r, Role::SquareIntegral(k) if (first..first + count).contains(&k)),
                );
                out.extend(self.role(Role::Time));
                out
            }
            Role::Value(value) => {
                let declared = (self.layout.value_dependencies)(value);
                let mut out = self.states(declared.states);
                if declared.time {
                    out.extend(self.role(Role::Time));
                }
                out
            }
            Role::CrankRotationRate => self.role(Role::CrankSpeed),
            Role::SquareRate(k) => self
                .layout
                .squared_row(usize::from(k))
                .map_or_else(Vec::new, |(g, _)| self.group(g)),
            Role::Time
            | Role::Parameter(_)
            | Role::Setting(_)
            | Role::CrankSpeed
            | Role::CrankSpeedRate
            | Role::Input(_)
            | Role::State(_)
            | Role::CrankRotation
            | Role::SquareIntegral(_) => Vec::new(),
        }
    }

    /// What the initial state is computed from: the dynamics, the start
    /// speed and the start mode when the block may start on its periodic
    /// steady state; nothing when it starts at rest.
    fn initial_state(&self) -> Vec<usize> {
        let periodic = self.role(Role::Setting(Setting::StartMode));
        if periodic.is_empty() {
            return Vec::new();
        }
        let mut out = periodic;
        out.extend(self.params(self.layout.dynamics));
        out.extend(self.role(Role::CrankSpeed));
        out
    }

    /// What output group `g` is computed from at initialisation.
    fn initial_group(&self, g: usize) -> Vec<usize> {
        let Some(spec) = self.layout.groups.get(g) else {
            return Vec::new();
        };
        let mut out = self.initial_state();
        if spec.crank {
            out.extend(self.params(self.layout.dynamics));
            out.extend(self.all(|r| matches!(r, Role::CrankSpeed | Role::CrankSpeedRate)));
        }
        if spec.inputs {
            out.extend(self.params(self.layout.dynamics));
            out.extend(self.inputs());
        }
        if !out.is_empty() {
            out.extend(self.params(spec.params));
        }
        out
    }

    /// What `role` is computed from at initialisation (an initial unknown's
    /// `dependencies`).
    fn at_initialisation(&self, role: Role<V>) -> Vec<usize> {
        match role {
            Role::State(_) => self.initial_state(),
            Role::Output(g, _) => self.initial_group(usize::from(g)),
            Role::CrankRotationRate => self.role(Role::CrankSpeed),
            Role::SquareRate(k) => {
                let mut out = self
                    .layout
                    .squared_row(usize::from(k))
                    .map_or_else(Vec::new, |(g, _)| self.initial_group(g));
                if !out.is_empty() {
                    out.extend(self.role(Role::Setting(Setting::RmsStartTime)));
                }
                out
            }
            Role::Value(value) => {
                let declared = (self.layout.value_dependencies)(value);
                let mut out = self.params(declared.params);
                if declared.states != StateSet::Empty {
                    out.extend(self.initial_state());
                }
                out
            }
            // Zero at the start whatever the knowns: the crank's angle and
            // rotation, the square integrals and the RMS.
            Role::CrankAngle
            | Role::CrankRotation
            | Role::SquareIntegral(_)
            | Role::Rms(_)
            | Role::CombinedRms(_, _)
            | Role::Time
            | Role::Parameter(_)
            | Role::Setting(_)
            | Role::CrankSpeed
            | Role::CrankSpeedRate
            | Role::Input(_) => Vec::new(),
        }
    }
}
