//! The spring GA of the model library, evaluated on the master's pool: with
//! the library's exact steady state, or through an FMU in time domain (one
//! crank period from the periodic start; the run-up excursion through the
//! FMU too).

use compressor_physics::model::Param;
use compressor_physics::optimize::ga::{self, BatchEvaluator, Generation, Outcome, Settings};
use compressor_physics::optimize::spring::{Problem, SpringEvaluation, SpringValues};
use compressor_physics::optimize::Kind;

use crate::experiment::{run, Experiment, InputSeries, Recorder};
use crate::importer::session::assignment;
use crate::importer::{Assignment, Fmu, Session, Value};
use crate::pool::{self, Pool};
use crate::MasterError;

/// Where designs are evaluated.
#[derive(Clone, Copy)]
pub enum Evaluator<'f> {
    /// The library's exact steady state.
    Library,
    /// The FMU, in time domain.
    Fmu(&'f Fmu),
}

/// A GA run: the problem, the settings, single objective or Pareto front.
pub struct Optimisation<'a> {
    /// The design problem.
    pub problem: &'a Problem,
    /// GA settings.
    pub settings: &'a Settings,
    /// NSGA-II on (sensor RMS, force RMS) instead of the problem's fitness.
    pub pareto: bool,
    /// Worker threads.
    pub threads: usize,
}

impl Optimisation<'_> {
    /// Runs the GA, calling `progress` after every generation.
    pub fn run(
        &self,
        evaluator: Evaluator,
        mut progress: impl FnMut(&Generation),
    ) -> Result<Outcome, MasterError> {
        let genes = self.problem.genes();
        let objectives = if self.pareto { 2 } else { 1 };
        let mut ga_run = |evaluate: &mut BatchEvaluator| {
            if self.pareto {
                ga::pareto(&genes, self.settings, evaluate, &mut progress)
            } else {
                ga::minimise(&genes, self.settings, evaluate, &mut progress)
            }
        };
        let to_ga = |r: Result<SpringEvaluation, MasterError>| {
            r.map_or(ga::Evaluation::failed(objectives), |e| {
                self.problem.to_ga(&e, self.pareto)
            })
        };
        // One GA over whichever pool evaluates: the same batches either way.
        let on_pool = |pool: &mut Pool<'_, Vec<f64>, SpringEvaluation>| {
            let mut evaluate = |batch: &[Vec<f64>]| -> Vec<ga::Evaluation> {
                pool.collect(batch.iter().cloned())
                    .into_iter()
                    .map(to_ga)
                    .collect()
            };
            ga_run(&mut evaluate)
        };
        match evaluator {
            // A library evaluation takes microseconds: each worker gets a
            // share of the batch, not one genome at a time.
            Evaluator::Library => Ok(pool::scoped(
                self.threads,
                |_, _| Ok(()),
                |_, genomes: Vec<Vec<f64>>| {
                    Ok(genomes
                        .iter()
                        .map(|g| self.problem.evaluate(g))
                        .collect::<Vec<_>>())
                },
                |pool| {
                    let threads = self.threads.max(1);
                    let mut evaluate = |batch: &[Vec<f64>]| -> Vec<ga::Evaluation> {
                        let share = batch.len().div_ceil(threads).max(1);
                        let mut out = Vec::with_capacity(batch.len());
                        pool.map(
                            batch.chunks(share).map(<[Vec<f64>]>::to_vec),
                            |k, r| match r {
                                Ok(evaluations) => {
                                    out.extend(evaluations.into_iter().map(|e| to_ga(Ok(e))))
                                }
                                Err(_) => {
                                    let len = share.min(batch.len() - k * share);
                                    out.extend(
                                        (0..len).map(|_| ga::Evaluation::failed(objectives)),
                                    );
                                }
                            },
                        );
                        out
                    };
                    ga_run(&mut evaluate)
                },
            )),
            Evaluator::Fmu(fmu) => {
                let plan = FmuPlan::new(fmu, self.problem)?;
                // Fail early, on this thread, if the FMU cannot be instantiated.
                drop(Session::new(fmu, "optimize-check")?);
                Ok(pool::with_sessions(
                    fmu,
                    "optimize",
                    self.threads,
                    |session, genes: Vec<f64>| plan.evaluate(session, self.problem, &genes),
                    on_pool,
                ))
            }
        }
    }
}

/// What one FMU worker needs to evaluate a genome.
struct FmuPlan {
    /// Value references of the variables, in gene order, with their kinds.
    variables: Vec<(u32, Kind)>,
    /// `spring.mode = design`.
    mode: Assignment,
    /// `start.mode = rest`, for the run-up.
    rest: Assignment,
    /// base.Fx, base.Fy, base.Fz, rms.objective.
    outputs: [u32; 4],
    /// derived.spring.C, safetyFactor, bucklingMargin, sag.
    derived: [u32; 4],
    /// `mount.excursion`.
    excursion: u32,
    /// Steps over one crank period and their length.
    steps: usize,
    step: f64,
}

impl FmuPlan {
    fn new(fmu: &Fmu, problem: &Problem) -> Result<FmuPlan, MasterError> {
        let vr = |name: &str| fmu.value_reference(name);
        let variables = problem
            .variables
            .iter()
            .map(|v| Ok((vr(v.param.name())?, v.gene.kind)))
            .collect::<Result<Vec<_>, MasterError>>()?;
        let speed = problem.base[Param::CrankSpeed];
        if speed <= 0.0 {
            return Err(MasterError::Experiment(
                "evaluation through an FMU needs a positive crank.speed".to_string(),
            ));
        }
        let fixed = |name: &str, item: &str| assignment(fmu, name, item);
        // One crank period in 20 steps: from the periodic start the sample RMS
        // of harmonics 1 and 2 over whole periods is exact.
        let steps = 20;
        Ok(FmuPlan {
            variables,
            mode: fixed("spring.mode", "design")?,
            rest: fixed("start.mode", "rest")?,
            outputs: [
                vr("base.Fx")?,
                vr("base.Fy")?,
                vr("base.Fz")?,
                vr("rms.objective")?,
            ],
            derived: [
                vr("derived.spring.C")?,
                vr("derived.spring.safetyFactor")?,
                vr("derived.spring.bucklingMargin")?,
                vr("derived.spring.sag")?,
            ],
            excursion: vr("mount.excursion")?,
            steps,
            step: 1.0 / (speed * steps as f64),
        })
    }

    fn assignments(&self, genes: &[f64]) -> Vec<Assignment> {
        let mut assignments = vec![self.mode.clone()];
        for ((vr, kind), x) in self.variables.iter().zip(genes) {
            assignments.push(Assignment {
                name: String::new(),
                value_reference: *vr,
                value: match kind {
                    Kind::Continuous => Value::Real(*x),
                    Kind::Integer | Kind::Categorical => Value::Integer(*x as i32),
                },
            });
        }
        assignments
    }

    fn evaluate(
        &self,
        session: &mut Session,
        problem: &Problem,
        genes: &[f64],
    ) -> Result<SpringEvaluation, MasterError> {
        let mut experiment = Experiment::new(0.0, self.steps as f64 * self.step, self.step);
        experiment.assignments = self.assignments(genes);
        let mut period = PeriodRecorder {
            outputs: self.outputs,
            derived_vrs: self.derived,
            values: [0.0; 4],
            squares: [0.0; 3],
            samples: 0,
            derived: [0.0; 4],
        };
        run(session, &experiment, &mut period)?;
        let spring = SpringValues {
            index: period.derived[0],
            safety: period.derived[1],
            buckling_margin: period.derived[2],
            sag: period.derived[3],
        };
        let mut violation = problem.spring_violation(&spring);
        if problem.needs_excursion(violation) {
            session.reset()?;
            violation =
                problem.excursion_violation(self.run_up_excursion(session, problem, genes)?);
        }
        Ok(SpringEvaluation {
            sensor_rms: period.values[3],
            force_rms: (period.squares.iter().sum::<f64>() / period.samples.max(1) as f64).sqrt(),
            violation,
        })
    }

    /// The problem's run-up through the FMU from rest, the crank speed ramped
    /// exactly (input derivatives), at a 1 ms step.
    fn run_up_excursion(
        &self,
        session: &mut Session,
        problem: &Problem,
        genes: &[f64],
    ) -> Result<f64, MasterError> {
        let fmu = session.fmu();
        let (speed, ramp) = (problem.base[Param::CrankSpeed], problem.limits.run_up);
        let mut experiment = Experiment::new(0.0, ramp + 1.0, 1e-3);
        experiment.assignments = self.assignments(genes);
        experiment.assignments.push(self.rest.clone());
        experiment.inputs = vec![InputSeries::new(
            fmu,
            "crank.speed",
            vec![0.0, ramp],
            vec![0.0, speed],
        )?];
        experiment.interpolate_inputs = true;
        let mut peak = PeakRecorder {
            vr: [self.excursion],
            peak: 0.0,
        };
        run(session, &experiment, &mut peak)?;
        Ok(peak.peak)
    }
}

/// Sums the force squares at the step ends and keeps the last outputs; reads
/// the spring's derived values at the start.
struct PeriodRecorder {
    outputs: [u32; 4],
    derived_vrs: [u32; 4],
    values: [f64; 4],
    squares: [f64; 3],
    samples: usize,
    derived: [f64; 4],
}

impl Recorder for PeriodRecorder {
    fn record(&mut self, session: &mut Session, t: f64) -> Result<(), MasterError> {
        if t == 0.0 {
            return session.get_reals(&self.derived_vrs, &mut self.derived);
        }
        session.get_reals(&self.outputs, &mut self.values)?;
        for (s, v) in self.squares.iter_mut().zip(&self.values[..3]) {
            *s += v * v;
        }
        self.samples += 1;
        Ok(())
    }
}

/// The largest value of one output.
struct PeakRecorder {
    vr: [u32; 1],
    peak: f64,
}

impl Recorder for PeakRecorder {
    fn record(&mut self, session: &mut Session, _t: f64) -> Result<(), MasterError> {
        let mut value = [0.0];
        session.get_reals(&self.vr, &mut value)?;
        self.peak = self.peak.max(value[0]);
        Ok(())
    }
}
