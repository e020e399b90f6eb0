//! The spring-suspension design problem of the paper: six variables (wire
//! diameter, coil diameter, active coils, closing index, material,
//! arrangement) with Table 4's bounds, switchable spring constraints and the
//! objectives, evaluated with the library's exact steady state.

use crate::model::choices::SpringMode;
use crate::model::paper;
use crate::model::{
    simulate, steady_rms, Compressor, ModelError, Param, Parameters, SpeedProfile, StartMode,
};
use crate::optimize::ga::{self, Kind, Settings};

/// The paper's GA settings (population 50, 100 generations per free
/// variable, tolerance 1e-7, 50 stall generations, 3 elites, crossover 0.8).
pub fn paper_settings(free_variables: usize, seed: u64) -> Settings {
    Settings {
        population: paper::ga::POPULATION,
        generations: paper::ga::GENERATIONS_PER_VARIABLE * free_variables.max(1),
        tolerance: paper::ga::FUNCTION_TOLERANCE,
        stall: paper::ga::STALL_GENERATIONS,
        elites: paper::ga::ELITES,
        crossover_fraction: paper::ga::CROSSOVER_FRACTION,
        seed,
    }
}

/// One design variable: the parameter it sets and its search bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignVariable {
    /// The parameter it sets.
    pub param: Param,
    /// Kind and bounds.
    pub gene: ga::Variable,
}

/// The variables in gene order, with Table 4's bounds.
pub fn default_variables() -> Vec<DesignVariable> {
    use Param::*;
    let v = |param, kind, lo, hi| DesignVariable {
        param,
        gene: ga::Variable { kind, lo, hi },
    };
    vec![
        v(SpringWireDiameter, Kind::Continuous, 0.8e-3, 2.0e-3),
        v(SpringCoilDiameter, Kind::Continuous, 8e-3, 20e-3),
        v(SpringActiveCoils, Kind::Integer, 3.0, 15.0),
        v(SpringClosingIndex, Kind::Continuous, 0.15, 20.0),
        v(SpringMaterial, Kind::Categorical, 1.0, 4.0),
        v(MountArrangement, Kind::Categorical, 1.0, 4.0),
    ]
}

/// Design constraints a user can switch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Constraint {
    /// Spring index 4 <= D/d <= 12.
    Index,
    /// Free length below the buckling limit 2.63 D / 0.5.
    Buckling,
    /// Static safety factor at solid >= the limit.
    Safety,
    /// Static sag under the weight <= the limit.
    Sag,
    /// Largest spring-top excursion during a run-up <= the clearance to the shell.
    Excursion,
}

impl Constraint {
    /// Every constraint, in the order of their names.
    pub const ALL: [Constraint; 5] = [
        Constraint::Index,
        Constraint::Buckling,
        Constraint::Safety,
        Constraint::Sag,
        Constraint::Excursion,
    ];

    /// The constraint's name.
    pub fn name(self) -> &'static str {
        match self {
            Constraint::Index => "index",
            Constraint::Buckling => "buckling",
            Constraint::Safety => "safety",
            Constraint::Sag => "sag",
            Constraint::Excursion => "excursion",
        }
    }
}

/// Limits of the constraints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Smallest static safety factor at solid.
    pub safety: f64,
    /// Largest static sag [m].
    pub sag: f64,
    /// Clearance to the shell: largest run-up excursion [m].
    pub clearance: f64,
    /// Run-up duration from standstill to the working speed [s].
    pub run_up: f64,
}

impl Default for Limits {
    /// Safety 1.0, sag 10 mm, clearance 3 mm, a 1 s run-up: assumptions, see
    /// `docs/optimize.md`.
    fn default() -> Self {
        Limits {
            safety: 1.0,
            sag: 10e-3,
            clearance: 3e-3,
            run_up: 1.0,
        }
    }
}

/// What is minimised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// The paper's Eq. 17 sensor RMS objective [m/s^2].
    SensorRms,
    /// RMS magnitude of the force on the shell [N].
    Force,
    /// `w_s J / J_0 + w_f F / F_0`, normalised by the starting design.
    Weighted {
        /// Weight of the sensor RMS.
        sensor: f64,
        /// Weight of the shell force.
        force: f64,
    },
}

/// The result of one design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringEvaluation {
    /// Eq. 17 objective [m/s^2].
    pub sensor_rms: f64,
    /// Force-on-shell RMS magnitude [N].
    pub force_rms: f64,
    /// Sum of normalised constraint violations (0: feasible).
    pub violation: f64,
}

impl SpringEvaluation {
    /// A design the model refuses: as infeasible as it gets.
    pub const FAILED: SpringEvaluation = SpringEvaluation {
        sensor_rms: f64::INFINITY,
        force_rms: f64::INFINITY,
        violation: f64::INFINITY,
    };
}

/// Why a problem cannot be set up.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ProblemError {
    /// The base parameter set is refused by the model.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A limit is not a positive finite number.
    #[error("the {what} limit {value} must be a positive finite number")]
    Limit {
        /// Which limit.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A weight of the weighted objective is negative or both are zero.
    #[error("the weights {sensor}, {force} must be non-negative numbers, not both zero")]
    Weights {
        /// Sensor weight.
        sensor: f64,
        /// Force weight.
        force: f64,
    },
    /// A variable's bounds are outside its parameter's valid range or reversed.
    #[error("bounds {lo}:{hi} of {name}: {reason}")]
    Bounds {
        /// The parameter.
        name: &'static str,
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
        /// What is wrong.
        reason: String,
    },
}

/// The whole problem.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The parameter set the variables are written into (design mode).
    pub base: Parameters,
    /// Variables in gene order.
    pub variables: Vec<DesignVariable>,
    /// Active constraints.
    pub constraints: Vec<Constraint>,
    /// Their limits.
    pub limits: Limits,
    /// The objective.
    pub objective: Objective,
    /// Normalisation of the weighted objective: (J_0, F_0) of the base design.
    pub scale: (f64, f64),
}

impl Problem {
    /// A problem over `variables` starting from `base` (switched to design mode).
    pub fn new(
        mut base: Parameters,
        variables: Vec<DesignVariable>,
        constraints: Vec<Constraint>,
        limits: Limits,
        objective: Objective,
    ) -> Result<Problem, ProblemError> {
        for (what, value) in [
            ("safety", limits.safety),
            ("sag", limits.sag),
            ("clearance", limits.clearance),
            ("run-up", limits.run_up),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(ProblemError::Limit { what, value });
            }
        }
        if let Objective::Weighted { sensor, force } = objective {
            let valid = |w: f64| w >= 0.0 && w.is_finite();
            if !(valid(sensor) && valid(force) && sensor + force > 0.0) {
                return Err(ProblemError::Weights { sensor, force });
            }
        }
        for v in &variables {
            let (lo, hi) = (v.gene.lo, v.gene.hi);
            let name = v.param.name();
            let valid = v.param.spec().range;
            let reason = if lo.is_nan() || hi.is_nan() || lo > hi {
                Some("LO must not exceed HI".to_string())
            } else if !valid.contains(lo) || !valid.contains(hi) {
                Some(format!("outside the valid range {valid}"))
            } else if v.gene.kind != Kind::Continuous && (lo.fract() != 0.0 || hi.fract() != 0.0) {
                Some("the variable takes whole numbers".to_string())
            } else {
                None
            };
            if let Some(reason) = reason {
                return Err(ProblemError::Bounds {
                    name,
                    lo,
                    hi,
                    reason,
                });
            }
        }
        base.set_spring_mode(SpringMode::Design);
        let model = Compressor::new(&base)?;
        let rms = steady_rms(&model)?;
        let force = rms.base_force.iter().map(|f| f * f).sum::<f64>().sqrt();
        Ok(Problem {
            base,
            variables,
            constraints,
            limits,
            objective,
            scale: (rms.objective, force),
        })
    }

    /// The optimiser's view of the variables.
    pub fn genes(&self) -> Vec<ga::Variable> {
        self.variables.iter().map(|v| v.gene).collect()
    }

    /// Number of variables free to move.
    pub fn free_variables(&self) -> usize {
        self.variables.iter().filter(|v| v.gene.is_free()).count()
    }

    /// The parameters of a genome.
    pub fn parameters(&self, genes: &[f64]) -> Result<Parameters, ModelError> {
        let mut p = self.base.clone();
        for (v, x) in self.variables.iter().zip(genes) {
            p.set(v.param, *x)?;
        }
        Ok(p)
    }

    /// Scalar fitness of an evaluation (lower is better).
    pub fn fitness(&self, e: &SpringEvaluation) -> f64 {
        match self.objective {
            Objective::SensorRms => e.sensor_rms,
            Objective::Force => e.force_rms,
            Objective::Weighted { sensor, force } => {
                sensor * e.sensor_rms / self.scale.0 + force * e.force_rms / self.scale.1
            }
        }
    }

    /// What the optimiser sees: the fitness alone, or (sensor RMS, force RMS)
    /// for a Pareto front.
    pub fn to_ga(&self, e: &SpringEvaluation, pareto: bool) -> ga::Evaluation {
        ga::Evaluation {
            objectives: if pareto {
                vec![e.sensor_rms, e.force_rms]
            } else {
                vec![self.fitness(e)]
            },
            violation: e.violation,
        }
    }

    /// Constraint violation of a spring (the excursion excluded).
    pub fn spring_violation(&self, spring: &SpringValues) -> f64 {
        let mut v = 0.0;
        for c in &self.constraints {
            v += match c {
                Constraint::Index => {
                    (4.0 - spring.index).max(0.0) / 4.0 + (spring.index - 12.0).max(0.0) / 12.0
                }
                Constraint::Buckling => (-spring.buckling_margin).max(0.0),
                Constraint::Safety => {
                    ((self.limits.safety - spring.safety) / self.limits.safety).max(0.0)
                }
                Constraint::Sag => ((spring.sag - self.limits.sag) / self.limits.sag).max(0.0),
                Constraint::Excursion => 0.0,
            };
        }
        v
    }

    /// Violation of the run-up excursion limit for a peak spring-top
    /// excursion `peak` [m] (0 when the constraint is off).
    pub fn excursion_violation(&self, peak: f64) -> f64 {
        if !self.constraints.contains(&Constraint::Excursion) {
            return 0.0;
        }
        ((peak - self.limits.clearance) / self.limits.clearance).max(0.0)
    }

    /// The run-up the excursion constraint looks at: from standstill to the
    /// working speed in `limits.run_up`, then one second more.
    pub fn run_up(&self) -> (SpeedProfile, f64) {
        (
            SpeedProfile::run_up(self.base[Param::CrankSpeed], self.limits.run_up),
            self.limits.run_up + 1.0,
        )
    }

    /// Peak spring-top excursion of the library's run-up [m].
    pub fn run_up_excursion(&self, params: &Parameters) -> Result<f64, ModelError> {
        let model = Compressor::new(params)?;
        let (profile, duration) = self.run_up();
        let run = simulate(&model, profile, StartMode::Rest, 1e-3, duration)?;
        Ok(run.peak_mount_excursion(&model))
    }

    /// Whether the expensive excursion check is needed for this violation so far.
    pub fn needs_excursion(&self, spring_violation: f64) -> bool {
        spring_violation == 0.0 && self.constraints.contains(&Constraint::Excursion)
    }

    /// Evaluates a genome with the library's exact steady state.
    pub fn evaluate(&self, genes: &[f64]) -> SpringEvaluation {
        let outcome = (|| -> Result<SpringEvaluation, ModelError> {
            let params = self.parameters(genes)?;
            let model = Compressor::new(&params)?;
            let rms = steady_rms(&model)?;
            // The costly run-up only for designs whose springs pass.
            let mut violation = self.spring_violation(&SpringValues::of(&model));
            if self.needs_excursion(violation) {
                violation = self.excursion_violation(self.run_up_excursion(&params)?);
            }
            Ok(SpringEvaluation {
                sensor_rms: rms.objective,
                force_rms: rms.base_force.iter().map(|f| f * f).sum::<f64>().sqrt(),
                violation,
            })
        })();
        outcome.unwrap_or(SpringEvaluation::FAILED)
    }
}

/// The spring values the constraints look at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringValues {
    /// Spring index D/d.
    pub index: f64,
    /// 1 - L0 / L0_critical.
    pub buckling_margin: f64,
    /// Static safety factor at solid.
    pub safety: f64,
    /// Static sag [m].
    pub sag: f64,
}

impl SpringValues {
    /// From a design-mode model.
    pub fn of(model: &Compressor) -> SpringValues {
        let d = model.spring.design;
        SpringValues {
            index: d.map_or(f64::NAN, |d| d.index),
            buckling_margin: d.map_or(f64::NAN, |d| d.buckling_margin),
            safety: d.map_or(f64::NAN, |d| d.safety_factor),
            sag: model.spring.static_sag,
        }
    }
}
