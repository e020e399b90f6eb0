//! `suspension optimize`: the paper's spring optimisation, with real spring
//! constraints, other objectives and a Pareto mode.

pub mod evaluate;
pub mod ga;
pub mod problem;

use std::path::PathBuf;
use std::time::Instant;

use compressor_suspension::model::params::{format_value, parse_value};
use compressor_suspension::model::{modes, steady_rms, Model};
use indicatif::ProgressBar;
use serde::Serialize;

use crate::importer::Fmu;
use crate::plot::{charts, Chart, Curve};
use crate::run::write_text;
use ga::{Individual, Outcome, Settings};
use problem::{Constraint, Kind, Limits, Objective, Problem};

/// Options of `suspension optimize`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// `eq17` (the paper's sensor RMS), `force` (RMS force on the shell) or `weighted`.
    #[arg(long, default_value = "eq17")]
    objective: String,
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
    /// Active constraints: any of index, buckling, safety, sag, excursion, or none.
    #[arg(long, default_value = "index,buckling,safety,sag", value_name = "LIST")]
    constraints: String,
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
    #[arg(long, default_value_t = 50)]
    population: usize,
    /// Generation limit; default 100 x the number of free variables.
    #[arg(long)]
    generations: Option<usize>,
    /// Function tolerance of the stall test.
    #[arg(long, default_value_t = 1e-7)]
    tolerance: f64,
    /// Stall generations.
    #[arg(long, default_value_t = 50)]
    stall: usize,
    /// Elite individuals.
    #[arg(long, default_value_t = 3)]
    elites: usize,
    /// Crossover fraction.
    #[arg(long, default_value_t = 0.8)]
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

/// Table 5: the paper's initial and optimal designs in gene order.
pub const PAPER_INITIAL: [f64; 6] = [1.7e-3, 13.9e-3, 8.0, 1.28, 2.0, 4.0];
/// Table 5's optimum.
pub const PAPER_OPTIMUM: [f64; 6] = [1.8e-3, 16.8e-3, 4.0, 6.55, 4.0, 2.0];

fn range_of(text: &str, what: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = text
        .split_once(':')
        .ok_or_else(|| format!("{what}: expected NAME=LO:HI"))?;
    let parse = |t: &str| t.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    match (parse(lo), parse(hi)) {
        (Some(lo), Some(hi)) if lo <= hi => Ok((lo, hi)),
        _ => Err(format!("{what}: LO and HI must be numbers with LO <= HI")),
    }
}

impl Args {
    /// The paper's GA (defaults, seed 1, library evaluation) for `objective`
    /// under `constraints`.
    pub fn paper(objective: &str, constraints: &str) -> Args {
        Args {
            objective: objective.to_string(),
            weights: "1,1".to_string(),
            pareto: false,
            bounds: Vec::new(),
            fixes: Vec::new(),
            constraints: constraints.to_string(),
            min_safety: 1.0,
            max_sag: 10e-3,
            clearance: 3e-3,
            run_up: 1.0,
            population: 50,
            generations: None,
            tolerance: 1e-7,
            stall: 50,
            elites: 3,
            crossover: 0.8,
            seed: 1,
            through_fmu: None,
            threads: None,
            history: None,
            plot: None,
            front: None,
            json: false,
        }
    }
}

/// Objective, per-axis RMS and force RMS of a genome with the library.
pub fn summary(problem: &Problem, genes: &[f64]) -> Result<(f64, [f64; 3], [f64; 3]), String> {
    let r = design_report(problem, genes)?;
    Ok((r.objective, r.rms, r.force_rms))
}

/// The problem the options describe.
pub fn problem(args: &Args) -> Result<Problem, String> {
    let mut variables = problem::default_variables();
    let find = |name: &str, vars: &[problem::Variable]| {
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
            ));
        }
        if v.kind != Kind::Continuous && (lo.fract() != 0.0 || hi.fract() != 0.0) {
            return Err(format!("{what}: {} takes whole numbers", v.param.name()));
        }
        v.lo = lo;
        v.hi = hi;
    }
    for item in &args.fixes {
        let (name, text) = item
            .split_once('=')
            .ok_or_else(|| format!("--fix {item}: expected NAME=VALUE"))?;
        let k = find(name.trim(), &variables)?;
        let v = &mut variables[k];
        let x = parse_value(v.param, text).map_err(|e| format!("--fix {item}: {e}"))?;
        compressor_suspension::model::params::check_value(v.param, x)
            .map_err(|e| format!("--fix {item}: {e}"))?;
        v.lo = x;
        v.hi = x;
    }
    let constraints = if args.constraints.trim() == "none" {
        Vec::new()
    } else {
        args.constraints
            .split(',')
            .map(|c| Constraint::parse(c.trim()))
            .collect::<Result<Vec<_>, _>>()?
    };
    let positive = |x: f64, name: &str| {
        if x > 0.0 && x.is_finite() {
            Ok(x)
        } else {
            Err(format!("--{name} {x}: must be positive"))
        }
    };
    let limits = Limits {
        safety: positive(args.min_safety, "min-safety")?,
        sag: positive(args.max_sag, "max-sag")?,
        clearance: positive(args.clearance, "clearance")?,
        run_up: positive(args.run_up, "run-up")?,
    };
    let objective = match args.objective.as_str() {
        "eq17" => Objective::SensorRms,
        "force" => Objective::Force,
        "weighted" => {
            let (a, b) = args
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
            Objective::Weighted(a, b)
        }
        other => return Err(format!("--objective {other}: one of eq17, force, weighted")),
    };
    Problem::new(variables, constraints, limits, objective)
}

/// The GA settings the options describe.
pub fn settings(args: &Args, free: usize) -> Result<Settings, String> {
    if args.population < 4 || args.population > 100_000 {
        return Err(format!(
            "--population {}: from 4 to 100000",
            args.population
        ));
    }
    if !(0.0..=1.0).contains(&args.crossover) {
        return Err(format!("--crossover {}: must be in [0, 1]", args.crossover));
    }
    if args.elites >= args.population {
        return Err(format!(
            "--elites {} must be below --population {}",
            args.elites, args.population
        ));
    }
    if args.tolerance.is_nan() || args.tolerance < 0.0 || args.stall == 0 {
        return Err("--tolerance must be >= 0 and --stall >= 1".to_string());
    }
    Ok(Settings {
        population: args.population,
        generations: args.generations.unwrap_or(100 * free.max(1)),
        tolerance: args.tolerance,
        stall: args.stall,
        elites: args.elites,
        crossover_fraction: args.crossover,
        seed: args.seed,
    })
}

/// Runs the GA as the options say.
pub fn optimise(args: &Args, show_progress: bool) -> Result<(Problem, Outcome), String> {
    let problem = problem(args)?;
    let free = problem.variables.iter().filter(|v| v.hi > v.lo).count();
    let settings = settings(args, free)?;
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, 256);
    let bar = show_progress.then(|| {
        let bar = ProgressBar::new(settings.generations as u64);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("generation {pos}/{len} {bar:30} {msg}")
        {
            bar.set_style(style);
        }
        bar
    });
    let progress = |g: &ga::Generation| {
        if let Some(b) = &bar {
            b.set_position(g.number as u64);
            b.set_message(format!("best {:.6}", g.best));
        }
    };
    let run = |evaluate: &mut ga::BatchEvaluator| {
        if args.pareto {
            ga::pareto(&problem, &settings, evaluate, progress)
        } else {
            ga::minimise(&problem, &settings, evaluate, progress)
        }
    };
    let outcome = match &args.through_fmu {
        Some(path) => {
            let fmu = Fmu::open(path)?;
            evaluate::with_fmu(&fmu, &problem, threads, |e| run(e))?
        }
        None => {
            let mut evaluate = |g: &[Vec<f64>]| evaluate::library_batch(&problem, g, threads);
            run(&mut evaluate)
        }
    };
    if let Some(b) = bar {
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
    spring: compressor_suspension::model::spring::SpringSummary,
    modes_hz: Vec<f64>,
    feasible: bool,
}

fn design_report(problem: &Problem, genes: &[f64]) -> Result<DesignReport, String> {
    let params = problem.parameters(genes)?;
    let model = Model::new(&params).map_err(|e| e.to_string())?;
    let rms = steady_rms(&model).map_err(|e| e.to_string())?;
    let variables = problem
        .variables
        .iter()
        .zip(genes)
        .map(|(v, x)| {
            let value = match v.kind {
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

fn show(v: &problem::Variable, x: f64) -> String {
    match v.kind {
        Kind::Continuous if v.param.spec().display_unit == Some("mm") => {
            format!("{:.3} mm", x * 1e3)
        }
        Kind::Continuous => format!("{x:.3}"),
        _ => format_value(v.param, x),
    }
}

/// Runs `suspension optimize`.
pub fn run(args: &Args) -> Result<(), String> {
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
        write_text(path, &csv)?;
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
                i.evaluation.sensor_rms,
                i.evaluation.force_rms
            );
        }
        match &args.front {
            Some(path) => write_text(path, &csv)?,
            None => print!("{csv}"),
        }
    }
    let Some(best) = &outcome.best else {
        return Err(format!(
            "no feasible design found in {} generations (smallest violation {:.3e}); relax --constraints or the bounds",
            outcome.history.len().saturating_sub(1),
            outcome.closest.evaluation.violation
        ));
    };
    let optimum = design_report(&problem, &best.genes)?;
    let initial = design_report(&problem, &PAPER_INITIAL)?;
    let paper = design_report(&problem, &PAPER_OPTIMUM)?;
    if args.json {
        let json = serde_json::json!({
            "optimum": optimum,
            "initial": initial,
            "paper_optimum": paper,
            "fitness": best.fitness,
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
