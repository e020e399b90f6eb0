//! The spring-suspension design problem: six variables (wire diameter, coil
//! diameter, active coils, closing index, material, arrangement), switchable
//! spring constraints and the objectives, evaluated with the library's exact
//! steady state.

use compressor_suspension::model::{
    presets, simulate, steady_rms, Model, Param, Parameters, SpeedProfile, StartMode,
};

/// How a variable is searched.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// Any real in [lo, hi].
    Continuous,
    /// Whole numbers in [lo, hi].
    Integer,
    /// One of the whole numbers lo..=hi, unordered (material, arrangement).
    Categorical,
}

/// One design variable.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Parameter it sets.
    pub param: Param,
    /// Search kind.
    pub kind: Kind,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound (equal to `lo` when fixed).
    pub hi: f64,
}

/// The variables in gene order, with Table 4's bounds.
pub fn default_variables() -> Vec<Variable> {
    use Param::*;
    let v = |param, kind, lo, hi| Variable {
        param,
        kind,
        lo,
        hi,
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
    /// Parses a constraint name.
    pub fn parse(name: &str) -> Result<Constraint, String> {
        Ok(match name {
            "index" => Constraint::Index,
            "buckling" => Constraint::Buckling,
            "safety" => Constraint::Safety,
            "sag" => Constraint::Sag,
            "excursion" => Constraint::Excursion,
            other => {
                return Err(format!(
                    "--constraints: '{other}' is not one of index, buckling, safety, sag, excursion, none"
                ))
            }
        })
    }
}

/// Limits of the constraints.
#[derive(Clone, Copy, Debug)]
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

/// What is minimised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// The paper's Eq. 17 sensor RMS objective [m/s^2].
    SensorRms,
    /// RMS magnitude of the force on the shell [N].
    Force,
    /// `w_s J / J_0 + w_f F / F_0`, normalised by the starting design.
    Weighted(f64, f64),
}

/// The result of one design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// Eq. 17 objective [m/s^2].
    pub sensor_rms: f64,
    /// Force-on-shell RMS magnitude [N].
    pub force_rms: f64,
    /// Sum of normalised constraint violations (0: feasible).
    pub violation: f64,
}

/// The whole problem.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The parameter set the variables are written into (design mode).
    pub base: Parameters,
    /// Variables in gene order.
    pub variables: Vec<Variable>,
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
    /// A problem over `variables` starting from the `paper-design` preset.
    pub fn new(
        variables: Vec<Variable>,
        constraints: Vec<Constraint>,
        limits: Limits,
        objective: Objective,
    ) -> Result<Problem, String> {
        let mut base = presets::load("paper-design").map_err(|e| e.to_string())?;
        base.set(Param::SpringMode, 1.0)
            .map_err(|e| e.to_string())?;
        let model = Model::new(&base).map_err(|e| e.to_string())?;
        let rms = steady_rms(&model).map_err(|e| e.to_string())?;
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

    /// The parameters of a genome.
    pub fn parameters(&self, genes: &[f64]) -> Result<Parameters, String> {
        let mut p = self.base.clone();
        for (v, x) in self.variables.iter().zip(genes) {
            p.set(v.param, *x).map_err(|e| e.to_string())?;
        }
        Ok(p)
    }

    /// Scalar fitness of an evaluation (lower is better).
    pub fn fitness(&self, e: &Evaluation) -> f64 {
        match self.objective {
            Objective::SensorRms => e.sensor_rms,
            Objective::Force => e.force_rms,
            Objective::Weighted(ws, wf) => {
                ws * e.sensor_rms / self.scale.0 + wf * e.force_rms / self.scale.1
            }
        }
    }

    /// Constraint violation of the spring of `model` (excursion excluded).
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

    /// Violation of the run-up excursion limit, from the library's run-up.
    pub fn excursion_violation(&self, params: &Parameters) -> Result<f64, String> {
        if !self.constraints.contains(&Constraint::Excursion) {
            return Ok(0.0);
        }
        let model = Model::new(params).map_err(|e| e.to_string())?;
        let speed = params[Param::CrankSpeed];
        let run = simulate(
            &model,
            SpeedProfile::run_up(speed, self.limits.run_up),
            StartMode::Rest,
            1e-3,
            self.limits.run_up + 1.0,
        )
        .map_err(|e| e.to_string())?;
        let peak = run.peak_mount_excursion(&model);
        Ok(((peak - self.limits.clearance) / self.limits.clearance).max(0.0))
    }

    /// Evaluates a genome with the library's exact steady state.
    pub fn evaluate(&self, genes: &[f64]) -> Evaluation {
        let outcome = (|| -> Result<Evaluation, String> {
            let params = self.parameters(genes)?;
            let model = Model::new(&params).map_err(|e| e.to_string())?;
            let rms = steady_rms(&model).map_err(|e| e.to_string())?;
            let spring = SpringValues::of(&model);
            // The costly run-up only for designs whose springs pass.
            let mut violation = self.spring_violation(&spring);
            if violation == 0.0 {
                violation = self.excursion_violation(&params)?;
            }
            Ok(Evaluation {
                sensor_rms: rms.objective,
                force_rms: rms.base_force.iter().map(|f| f * f).sum::<f64>().sqrt(),
                violation,
            })
        })();
        // A design the model refuses is as infeasible as it gets.
        outcome.unwrap_or(Evaluation {
            sensor_rms: f64::INFINITY,
            force_rms: f64::INFINITY,
            violation: f64::INFINITY,
        })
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
    pub fn of(model: &Model) -> SpringValues {
        let d = model.spring.design;
        SpringValues {
            index: d.map_or(f64::NAN, |d| d.index),
            buckling_margin: d.map_or(f64::NAN, |d| d.buckling_margin),
            safety: d.map_or(f64::NAN, |d| d.safety_factor),
            sag: model.spring.static_sag,
        }
    }
}
