//! `suspension optimize`: the paper's spring optimisation, with real spring
//! constraints, other objectives and a Pareto mode, on any compressor
//! (`--preset`, `--set`).

use std::path::PathBuf;
use std::time::Instant;

use clap::ValueEnum;
use compressor_physics::model::paper::{self, table5};
use compressor_physics::model::params::{format_value, parse_value};
use compressor_physics::model::{modes, steady_rms, Compressor};
use compressor_physics::optimize::ga::{Individual, Outcome, Settings};
use compressor_physics::optimize::spring::{
    default_variables, Constraint, DesignVariable, Limits, Objective, Problem,
};
use compressor_physics::optimize::Kind;
use serde::Serialize;
use suspension_master::optimize::{Evaluator, Optimisation};
use suspension_master::{pool, Fmu};

use crate::files::write_text;
use crate::plot::{charts, Chart, Curve};
use crate::progress::bar;
use crate::settings::ParameterArgs;
use crate::CliResult;

/// The objective to minimise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ObjectiveChoice {
    /// The paper's Eq. 17 sensor RMS.
    Eq17,
    /// RMS force on the shell.
    Force,
    /// `WS J/J0 + WF F/F0` with `--weights`.
    Weighted,
}

/// A constraint a user can switch on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ConstraintChoice {
    /// Spring index 4 to 12.
    Index,
    /// Free length below the buckling limit.
    Buckling,
    /// Static safety at solid >= --min-safety.
    Safety,
    /// Static sag <= --max-sag.
    Sag,
    /// Run-up excursion <= --clearance.
    Excursion,
    /// No constraint (bounds only).
    None,
}

/// Options of `suspension optimize`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// The compressor whose springs are optimised.
    #[command(flatten)]
    parameters: ParameterArgs,
    /// What to minimise.
    #[arg(long, value_enum, default_value = "eq17")]
    objective: ObjectiveChoice,
    /// Weights `WS,WF` of the weighted objective `WS J/J0 + WF F/F0` (J0, F0: the initial design).
    #[arg(long, default_value = "1,1", value_name = "WS,WF")]
    weights: String,
    /// Find the Pareto front of sensor RMS against force on the shell instead.
    #[arg(long)]
    pareto: bool,
    /// Override a variable's bounds (repeatable): spring.d, spring.D, spring.Na, spring.xi,
    /// spring.material, mount.arrangement.
    #[arg(long = "bound", value_name = "NAME=LO:HI")]
    bounds: Vec<String>,
    /// Fix a variable (repeatable), e.g. `--fix spring.material=chromeSilicon`.
    #[arg(long = "fix", value_name = "NAME=VALUE")]
    fixes: Vec<String>,
    /// Active constraints, comma separated, or `none`.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "index,buckling,safety,sag"
    )]
    constraints: Vec<ConstraintChoice>,
    /// Smallest static safety factor at solid.
    #[arg(long, default_value_t = 1.0)]
    min_safety: f64,
    /// Largest static sag [m].
    #[arg(long, default_value_t = 10e-3)]
    max_sag: f64,
    /// Clearance to the shell: largest spring-top excursion during the run-up [m].
    #[arg(long, default_value_t = 3e-3)]
    clearance: f64,
    /// Run-up time from standstill to crank.speed for the excursion constraint [s].
    #[arg(long, default_value_t = 1.0)]
    run_up: f64,
    /// Population size.
    #[arg(long, default_value_t = paper::ga::POPULATION)]
    population: usize,
    /// Generation limit; default 100 x the number of free variables.
    #[arg(long)]
    generations: Option<usize>,
    /// Function tolerance of the stall test.
    #[arg(long, default_value_t = paper::ga::FUNCTION_TOLERANCE)]
    tolerance: f64,
    /// Stall generations.
    #[arg(long, default_value_t = paper::ga::STALL_GENERATIONS)]
    stall: usize,
    /// Elite individuals.
    #[arg(long, default_value_t = paper::ga::ELITES)]
    elites: usize,
    /// Crossover fraction.
    #[arg(long, default_value_t = paper::ga::CROSSOVER_FRACTION)]
    crossover: f64,
    /// Random seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Evaluate through this FMU in time domain instead of the library.
    #[arg(long, value_name = "FILE.fmu")]
    through_fmu: Option<PathBuf>,
    /// Worker threads; default: every core.
    #[arg(long)]
    threads: Option<usize>,
    /// History CSV (generation, best, mean, feasible, least violation).
    #[arg(long, value_name = "FILE.csv")]
    history: Option<PathBuf>,
    /// Plot of the history (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// Pareto front CSV (with --pareto).
    #[arg(long, value_name = "FILE.csv")]
    front: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

fn range_of(text: &str, what: &str) -> CliResult<(f64, f64)> {
    let (lo, hi) = text
        .split_once(':')
        .ok_or_else(|| format!("{what}: expected NAME=LO:HI"))?;
    let parse = |t: &str| t.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    match (parse(lo), parse(hi)) {
        (Some(lo), Some(hi)) if lo <= hi => Ok((lo, hi)),
        _ => Err(format!("{what}: LO and HI must be numbers with LO <= HI").into()),
    }
}

/// The constraints the option list names.
fn constraints(choices: &[ConstraintChoice]) -> CliResult<Vec<Constraint>> {
    if choices.contains(&ConstraintChoice::None) {
        if choices.len() > 1 {
            return Err("--constraints: 'none' stands alone".into());
        }
        return Ok(Vec::new());
    }
    Ok(choices
        .iter()
        .filter_map(|c| match c {
            ConstraintChoice::Index => Some(Constraint::Index),
            ConstraintChoice::Buckling => Some(Constraint::Buckling),
            ConstraintChoice::Safety => Some(Constraint::Safety),
            ConstraintChoice::Sag => Some(Constraint::Sag),
            ConstraintChoice::Excursion => Some(Constraint::Excursion),
            ConstraintChoice::None => None,
        })
        .collect())
}

/// The problem the options describe.
pub fn problem(args: &Args) -> CliResult<Problem> {
    let mut variables = default_variables();
    let find = |name: &str, vars: &[DesignVariable]| {
        vars.iter().position(|v| v.param.name() == name).ok_or_else(|| {
            format!("'{name}' is not a design variable (spring.d, spring.D, spring.Na, spring.xi, spring.material, mount.arrangement)")
        })
    };
    for item in &args.bounds {
        let what = format!("--bound {item}");
        let (name, spec) = item
            .split_once('=')
            .ok_or_else(|| format!("{what}: expected NAME=LO:HI"))?;
        let k = find(name.trim(), &variables)?;
        let (lo, hi) = range_of(spec, &what)?;
        let v = &mut variables[k];
        let valid = v.param.spec().range;
        if !valid.contains(lo) || !valid.contains(hi) {
            return Err(format!(
                "{what}: outside the valid range {valid} of {}",
                v.param.name()
            )
            .into());
        }
        if v.gene.kind != Kind::Continuous && (lo.fract() != 0.0 || hi.fract() != 0.0) {
            return Err(format!("{what}: {} takes whole numbers", v.param.name()).into());
        }
        v.gene.lo = lo;
        v.gene.hi = hi;
    }
    for item in &args.fixes {
        let (name, text) = item
            .split_once('=')
            .ok_or_else(|| format!("--fix {item}: expected NAME=VALUE"))?;
        let k = find(name.trim(), &variables)?;
        let v = &mut variables[k];
        let x = parse_value(v.param, text).map_err(|e| format!("--fix {item}: {e}"))?;
        compressor_physics::model::params::check_value(v.param, x)
            .map_err(|e| format!("--fix {item}: {e}"))?;
        v.gene.lo = x;
        v.gene.hi = x;
    }
    for (name, x) in [
        ("min-safety", args.min_safety),
        ("max-sag", args.max_sag),
        ("clearance", args.clearance),
        ("run-up", args.run_up),
    ] {
        if !(x > 0.0 && x.is_finite()) {
            return Err(format!("--{name} {x}: must be positive").into());
        }
    }
    let limits = Limits {
        safety: args.min_safety,
        sag: args.max_sag,
        clearance: args.clearance,
        run_up: args.run_up,
    };
    let objective = match args.objective {
        ObjectiveChoice::Eq17 => Objective::SensorRms,
        ObjectiveChoice::Force => Objective::Force,
        ObjectiveChoice::Weighted => {
            let (sensor, force) = args
                .weights
                .split_once(',')
                .and_then(|(a, b)| {
                    Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?))
                })
                .filter(|(a, b)| *a >= 0.0 && *b >= 0.0 && a + b > 0.0)
                .ok_or_else(|| {
                    format!(
                        "--weights {}: expected two non-negative numbers WS,WF",
                        args.weights
                    )
                })?;
            Objective::Weighted { sensor, force }
        }
    };
    let base = args.parameters.parameters()?;
    Problem::new(
        base,
        variables,
        constraints(&args.constraints)?,
        limits,
        objective,
    )
    .map_err(|e| e.to_string().into())
}

/// The GA settings the options describe.
pub fn settings(args: &Args, free: usize) -> CliResult<Settings> {
    if args.population < 4 || args.population > 100_000 {
        return Err(format!("--population {}: from 4 to 100000", args.population).into());
    }
    if !(0.0..=1.0).contains(&args.crossover) {
        return Err(format!("--crossover {}: must be in [0, 1]", args.crossover).into());
    }
    if args.elites >= args.population {
        return Err(format!(
            "--elites {} must be below --population {}",
            args.elites, args.population
        )
        .into());
    }
    if args.tolerance.is_nan() || args.tolerance < 0.0 || args.stall == 0 {
        return Err("--tolerance must be >= 0 and --stall >= 1".into());
    }
    let generations = args
        .generations
        .unwrap_or(paper::ga::GENERATIONS_PER_VARIABLE * free.max(1));
    if generations == 0 {
        return Err("--generations must be at least 1".into());
    }
    Ok(Settings {
        population: args.population,
        generations,
        tolerance: args.tolerance,
        stall: args.stall,
        elites: args.elites,
        crossover_fraction: args.crossover,
        seed: args.seed,
    })
}

/// Runs the GA as the options say.
pub fn optimise(args: &Args, show_progress: bool) -> CliResult<(Problem, Outcome)> {
    let problem = problem(args)?;
    let settings = settings(args, problem.free_variables())?;
    let progress = show_progress.then(|| {
        bar(
            settings.generations as u64,
            "generation {pos}/{len} {bar:30} {elapsed} (eta {eta}) {msg}",
        )
    });
    let fmu = match &args.through_fmu {
        Some(path) => Some(Fmu::open(path)?),
        None => None,
    };
    let evaluator = fmu.as_ref().map_or(Evaluator::Library, Evaluator::Fmu);
    let outcome = Optimisation {
        problem: &problem,
        settings: &settings,
        pareto: args.pareto,
        threads: pool::threads(args.threads).map_err(|e| format!("--threads {e}"))?,
    }
    .run(evaluator, |g| {
        if let Some(b) = &progress {
            b.set_position(g.number as u64);
            b.set_message(format!("best {:.6}", g.best));
        }
    })?;
    if let Some(b) = progress {
        b.finish_and_clear();
    }
    Ok((problem, outcome))
}

#[derive(Serialize)]
struct DesignReport {
    variables: serde_json::Map<String, serde_json::Value>,
    objective: f64,
    rms: [f64; 3],
    force_rms: [f64; 3],
    spring: compressor_physics::model::spring::SpringSummary,
    modes_hz: Vec<f64>,
    feasible: bool,
}

/// Table 5's initial design in gene order.
pub const PAPER_INITIAL: [f64; 6] = table5::INITIAL.values();
/// Table 5's optimum in gene order.
pub const PAPER_OPTIMUM: [f64; 6] = table5::OPTIMUM.values();

/// Objective, per-axis RMS and force RMS of a genome with the library.
pub fn summary(problem: &Problem, genes: &[f64]) -> CliResult<(f64, [f64; 3], [f64; 3])> {
    let r = design_report(problem, genes)?;
    Ok((r.objective, r.rms, r.force_rms))
}

impl Args {
    /// The paper's GA (defaults, seed 1, library evaluation) for `objective`
    /// under `constraints`, on the paper's compressor.
    pub fn paper(objective: ObjectiveChoice, constraints: &[ConstraintChoice]) -> Args {
        use clap::Parser;
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            args: Args,
        }
        let mut args = Wrapper::parse_from(["optimize"]).args;
        args.objective = objective;
        args.constraints = constraints.to_vec();
        args
    }
}

fn design_report(problem: &Problem, genes: &[f64]) -> CliResult<DesignReport> {
    let params = problem.parameters(genes)?;
    let model = Compressor::new(&params)?;
    let rms = steady_rms(&model)?;
    let variables = problem
        .variables
        .iter()
        .zip(genes)
        .map(|(v, x)| {
            let value = match v.gene.kind {
                Kind::Continuous => serde_json::json!(x),
                Kind::Integer => serde_json::json!(*x as i64),
                Kind::Categorical => serde_json::json!(format_value(v.param, *x)),
            };
            (v.param.name().to_string(), value)
        })
        .collect();
    Ok(DesignReport {
        variables,
        objective: rms.objective,
        rms: rms.sensor,
        force_rms: rms.base_force,
        spring: model.spring,
        modes_hz: modes(&model).iter().map(|m| m.frequency).collect(),
        feasible: problem.evaluate(genes).violation == 0.0,
    })
}

fn show(v: &DesignVariable, x: f64) -> String {
    match v.gene.kind {
        Kind::Continuous if v.param.spec().display_unit == Some("mm") => {
            format!("{:.3} mm", x * 1e3)
        }
        Kind::Continuous => format!("{x:.3}"),
        _ => format_value(v.param, x),
    }
}

/// Runs `suspension optimize`.
pub fn run(args: &Args) -> CliResult<()> {
    let mut inputs: Vec<&std::path::Path> = args.parameters.preset_file().into_iter().collect();
    inputs.extend(args.through_fmu.as_deref());
    let layer = crate::files::outputs(
        &inputs,
        &[
            args.history.as_deref(),
            args.plot.as_deref(),
            args.front.as_deref(),
        ],
    )?;
    let started = Instant::now();
    let (problem, outcome) = optimise(args, !args.json)?;
    let seconds = started.elapsed().as_secs_f64();
    if let Some(path) = &args.history {
        let mut csv = String::from("generation,best,mean,feasible,least_violation\n");
        for g in &outcome.history {
            csv += &format!(
                "{},{},{},{},{}\n",
                g.number, g.best, g.mean, g.feasible, g.least_violation
            );
        }
        write_text(&layer, path, &csv)?;
    }
    if let Some(path) = &args.plot {
        let x: Vec<f64> = outcome.history.iter().map(|g| g.number as f64).collect();
        let best: Vec<f64> = outcome.history.iter().map(|g| g.best).collect();
        let mean: Vec<f64> = outcome.history.iter().map(|g| g.mean).collect();
        charts(
            path,
            &[Chart {
                title: "GA history".to_string(),
                x_label: "generation".to_string(),
                y_label: "fitness (feasible)".to_string(),
                curves: vec![
                    Curve {
                        label: "best".to_string(),
                        x: &x,
                        y: &best,
                    },
                    Curve {
                        label: "mean".to_string(),
                        x: &x,
                        y: &mean,
                    },
                ],
                log_y: false,
                notes: Vec::new(),
            }],
        )?;
    }
    if args.pareto {
        let mut csv = format!(
            "{},sensor_rms,force_rms\n",
            problem
                .variables
                .iter()
                .map(|v| v.param.name())
                .collect::<Vec<_>>()
                .join(",")
        );
        for i in &outcome.front {
            let genes: Vec<String> = i.genes.iter().map(|g| g.to_string()).collect();
            csv += &format!(
                "{},{},{}\n",
                genes.join(","),
                i.evaluation.objectives[0],
                i.evaluation.objectives[1]
            );
        }
        match &args.front {
            Some(path) => write_text(&layer, path, &csv)?,
            None => print!("{csv}"),
        }
    }
    let Some(best) = &outcome.best else {
        return Err(format!(
            "no feasible design found in {} generations (smallest violation {:.3e}); relax --constraints or the bounds",
            outcome.history.len().saturating_sub(1),
            outcome.closest.evaluation.violation
        )
        .into());
    };
    let optimum = design_report(&problem, &best.genes)?;
    let initial = design_report(&problem, &PAPER_INITIAL)?;
    let paper = design_report(&problem, &PAPER_OPTIMUM)?;
    if args.json {
        let json = serde_json::json!({
            "optimum": optimum,
            "initial": initial,
            "paper_optimum": paper,
            "fitness": best.fitness(),
            "generations": outcome.history.len() - 1,
            "evaluations": outcome.evaluations,
            "stop": outcome.stop,
            "front_size": outcome.front.len(),
        });
        println!(
            "{}",
            serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    print!(
        "{}",
        render(&problem, best, &outcome, &optimum, &initial, &paper, seconds)
    );
    Ok(())
}

fn render(
    problem: &Problem,
    best: &Individual,
    outcome: &Outcome,
    optimum: &DesignReport,
    initial: &DesignReport,
    paper: &DesignReport,
    seconds: f64,
) -> String {
    let mut out = format!(
        "GA: {} generations, {} evaluations, {:.2} s; stopped: {}\n\n",
        outcome.history.len() - 1,
        outcome.evaluations,
        seconds,
        outcome.stop
    );
    out += &format!(
        "{:<22} {:>16} {:>16} {:>16}\n",
        "", "initial (T5)", "optimum (ours)", "paper optimum"
    );
    for (k, v) in problem.variables.iter().enumerate() {
        out += &format!(
            "{:<22} {:>16} {:>16} {:>16}\n",
            v.param.name(),
            show(v, PAPER_INITIAL[k]),
            show(v, best.genes[k]),
            show(v, PAPER_OPTIMUM[k])
        );
    }
    let line = |label: &str, f: &dyn Fn(&DesignReport) -> String| {
        format!(
            "{label:<22} {:>16} {:>16} {:>16}\n",
            f(initial),
            f(optimum),
            f(paper)
        )
    };
    out += &line("K [N/m]", &|r| format!("{:.1}", r.spring.axial_rate));
    out += &line("k' [N/m]", &|r| format!("{:.1}", r.spring.lateral_rate));
    out += &line("L0 [mm]", &|r| {
        r.spring
            .design
            .map_or("-".into(), |d| format!("{:.2}", d.free_length * 1e3))
    });
    out += &line("index C", &|r| {
        r.spring
            .design
            .map_or("-".into(), |d| format!("{:.2}", d.index))
    });
    out += &line("safety at solid", &|r| {
        r.spring
            .design
            .map_or("-".into(), |d| format!("{:.2}", d.safety_factor))
    });
    out += &line("buckling margin", &|r| {
        r.spring
            .design
            .map_or("-".into(), |d| format!("{:+.3}", d.buckling_margin))
    });
    out += &line("feasible", &|r| r.feasible.to_string());
    out += &line("rms x [m/s2]", &|r| format!("{:.4}", r.rms[0]));
    out += &line("rms y [m/s2]", &|r| format!("{:.4}", r.rms[1]));
    out += &line("rms z [m/s2]", &|r| format!("{:.4}", r.rms[2]));
    out += &line("Eq. 17 [m/s2]", &|r| format!("{:.4}", r.objective));
    out += &line("force rms x [N]", &|r| format!("{:.4}", r.force_rms[0]));
    out += &line("force rms y [N]", &|r| format!("{:.4}", r.force_rms[1]));
    for (label, r) in [
        ("initial", initial),
        ("optimum", optimum),
        ("paper optimum", paper),
    ] {
        let modes: Vec<String> = r.modes_hz.iter().map(|f| format!("{f:.2}")).collect();
        out += &format!("modes of the {label:<14} {} Hz\n", modes.join(" "));
    }
    out += "\nThe paper's Table 6: initial 4.02 / 6.42 / 1.72, objective 7.77; optimum 3.04 / 5.78 / 1.70, objective 6.75 m/s2.\n";
    out
}
