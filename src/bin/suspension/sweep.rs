//! `suspension sweep`: many designs through the FMU, on all cores, one
//! instance per worker reused through `fmi2Reset`; results in input order.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use indicatif::ProgressBar;

use crate::designs::{self, DesignSet};
use crate::importer::session::{assignment, Assignment};
use crate::importer::{Fmu, Session};
use crate::plot::{charts, heat_map, Chart, Curve, HeatMap};
use crate::run::{write_text, RunSpec};
use crate::simulate::RunArgs;

/// Options of `suspension sweep`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    /// A grid axis `NAME=LO:HI:N` (repeatable; the designs are the Cartesian product).
    #[arg(long = "grid", value_name = "NAME=LO:HI:N")]
    grids: Vec<String>,
    /// A Latin hypercube of N designs over the `--range` variables.
    #[arg(long, value_name = "N")]
    lhs: Option<usize>,
    /// Seed of the Latin hypercube.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// A range `NAME=LO:HI` for `--lhs` (repeatable).
    #[arg(long = "range", value_name = "NAME=LO:HI")]
    ranges: Vec<String>,
    /// Designs from a CSV file: header of variable names, one design per row.
    #[arg(long, value_name = "FILE.csv")]
    designs: Option<String>,
    /// Metrics use the samples after this time [s]; default: the start.
    #[arg(long, value_name = "SECONDS")]
    from: Option<f64>,
    /// Worker threads; default: every core.
    #[arg(long)]
    threads: Option<usize>,
    /// Run only slice I of N (0 <= I < N) of the designs, for batch systems;
    /// join the slices with `suspension merge`.
    #[arg(long, value_name = "I/N")]
    chunk: Option<String>,
    /// Results CSV; default: standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Plot a metric over a one- or two-axis grid (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// The metric to plot.
    #[arg(long, default_value = "objective")]
    metric: String,
}

/// The metrics of one design, or why it failed.
type Outcome = Result<[f64; 8], String>;

/// Metric columns, in CSV order.
pub const METRICS: [&str; 8] = [
    "rms_x",
    "rms_y",
    "rms_z",
    "objective",
    "force_rms_x",
    "force_rms_y",
    "force_rms_z",
    "peak_excursion",
];

/// The outputs the metrics are computed from.
const SIGNALS: [&str; 7] = [
    "sensor.ax",
    "sensor.ay",
    "sensor.az",
    "base.Fx",
    "base.Fy",
    "base.Fz",
    "mount.excursion",
];

/// Metrics of one run over the window.
pub fn metrics(sum_squares: &[f64; 6], count: usize, peak: f64) -> [f64; 8] {
    let rms = |k: usize| (sum_squares[k] / count.max(1) as f64).sqrt();
    let objective = (rms(0).powi(2) + rms(1).powi(2) + rms(2).powi(2)).sqrt();
    [
        rms(0),
        rms(1),
        rms(2),
        objective,
        rms(3),
        rms(4),
        rms(5),
        peak,
    ]
}

/// One design through an instance that has been reset (or just made).
pub fn evaluate(session: &mut Session, spec: &RunSpec, signals: &[u32; 7], from: f64) -> Outcome {
    let steps = spec.steps()?;
    session.initialize(spec.start, Some(spec.stop), &spec.assignments)?;
    let mut values = [0.0; 7];
    let mut sums = [0.0; 6];
    let mut count = 0usize;
    let mut peak: f64 = 0.0;
    for n in 0..steps {
        let t = spec.start + n as f64 * spec.step;
        let next = spec.start + (n + 1) as f64 * spec.step;
        session.step(t, next - t)?;
        if next > from + 1e-6 * spec.step {
            session.get_reals(signals, &mut values)?;
            for (s, v) in sums.iter_mut().zip(&values[..6]) {
                *s += v * v;
            }
            peak = peak.max(values[6]);
            count += 1;
        }
    }
    session.terminate()?;
    Ok(metrics(&sums, count, peak))
}

fn design_set(args: &Args, fmu: &Fmu) -> Result<DesignSet, String> {
    let chosen = [
        !args.grids.is_empty(),
        args.lhs.is_some(),
        args.designs.is_some(),
    ];
    if chosen.iter().filter(|c| **c).count() != 1 {
        return Err("choose one of --grid, --lhs (with --range) or --designs".to_string());
    }
    if let Some(path) = &args.designs {
        return designs::from_csv(path);
    }
    if let Some(n) = args.lhs {
        let integer = |name: &str| {
            fmu.info
                .variable(name)
                .is_some_and(|v| v.kind == "Integer" || v.kind == "Enumeration")
        };
        return designs::latin_hypercube(n, args.seed, &args.ranges, integer);
    }
    designs::grid(&args.grids)
}

/// Runs `suspension sweep`.
pub fn run(args: &Args) -> Result<(), String> {
    let fmu = Fmu::open(&args.run.fmu)?;
    let set = design_set(args, &fmu)?;
    let signals: Vec<u32> = SIGNALS
        .iter()
        .map(|n| {
            fmu.info
                .variable(n)
                .map(|v| v.value_reference)
                .ok_or_else(|| {
                    format!(
                        "sweep metrics need the output {n}, which {} lacks",
                        fmu.path.display()
                    )
                })
        })
        .collect::<Result<_, _>>()?;
    let signals: [u32; 7] = signals
        .try_into()
        .map_err(|_| "internal: signal count".to_string())?;
    let base = args.run.spec(&fmu, Vec::new())?;
    base.steps()?;
    // Every design is checked against the FMU's variables before any runs.
    let assignments: Vec<Vec<Assignment>> = set
        .rows
        .iter()
        .enumerate()
        .map(|(i, row)| {
            set.names
                .iter()
                .zip(row)
                .map(|(n, v)| {
                    assignment(&fmu, &format!("{n}={v}")).map_err(|e| format!("design {i}: {e}"))
                })
                .collect()
        })
        .collect::<Result<_, _>>()?;
    let (chunk_label, range) = match &args.chunk {
        Some(spec) => {
            let (i, n, r) = designs::chunk(spec, set.rows.len())?;
            (format!("{i}/{n}"), r)
        }
        None => ("0/1".to_string(), 0..set.rows.len()),
    };
    let from = args.from.unwrap_or(base.start);
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, 256)
        .min(range.len().max(1));
    let results = sweep(
        &fmu,
        &base,
        &assignments,
        range.clone(),
        &signals,
        from,
        threads,
    )?;

    let mut csv = format!(
        "index,chunk,{},{},error\n",
        set.names.join(","),
        METRICS.join(",")
    );
    let mut failures = 0usize;
    for (k, index) in range.clone().enumerate() {
        csv += &format!("{index},{chunk_label},{}", set.rows[index].join(","));
        match &results[k] {
            Ok(m) => {
                for v in m {
                    csv += &format!(",{v}");
                }
                csv += ",\n";
            }
            Err(e) => {
                failures += 1;
                csv += &",".repeat(METRICS.len());
                csv += &format!(",\"{}\"\n", e.replace('"', "'"));
            }
        }
    }
    match &args.output {
        Some(path) => write_text(path, &csv)?,
        None => print!("{csv}"),
    }
    if let Some(path) = &args.plot {
        plot(path, &set, &results, range, &args.metric)?;
    }
    if failures > 0 {
        return Err(format!(
            "{failures} of {} designs failed; the error column of the results says why",
            results.len()
        ));
    }
    Ok(())
}

/// Runs the designs in `range` on `threads` workers; results in input order.
fn sweep(
    fmu: &Fmu,
    base: &RunSpec,
    assignments: &[Vec<Assignment>],
    range: std::ops::Range<usize>,
    signals: &[u32; 7],
    from: f64,
    threads: usize,
) -> Result<Vec<Outcome>, String> {
    let next = AtomicUsize::new(range.start);
    let results: Mutex<Vec<Option<Outcome>>> = Mutex::new(vec![None; range.len()]);
    let bar = (range.len() >= 4).then(|| ProgressBar::new(range.len() as u64));
    let setup: Mutex<Option<String>> = Mutex::new(None);
    std::thread::scope(|scope| {
        for worker in 0..threads {
            let (next, results, bar, setup) = (&next, &results, &bar, &setup);
            let range = range.clone();
            scope.spawn(move || {
                let mut session = match Session::new(fmu, &format!("sweep-{worker}")) {
                    Ok(s) => s,
                    Err(e) => {
                        if let Ok(mut slot) = setup.lock() {
                            slot.get_or_insert(e);
                        }
                        return;
                    }
                };
                let mut used = false;
                loop {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    if index >= range.end {
                        break;
                    }
                    let mut outcome = if used { session.reset() } else { Ok(()) };
                    used = true;
                    if outcome.is_ok() {
                        let mut spec = base.clone();
                        spec.assignments.extend(assignments[index].iter().cloned());
                        outcome = evaluate(&mut session, &spec, signals, from).map(|m| {
                            if let Ok(mut r) = results.lock() {
                                r[index - range.start] = Some(Ok(m));
                            }
                        });
                    }
                    if let Err(e) = outcome {
                        if let Ok(mut r) = results.lock() {
                            r[index - range.start] = Some(Err(e));
                        }
                        // A failed run leaves the instance in an unknown state: start afresh.
                        if let Ok(s) = Session::new(fmu, &format!("sweep-{worker}-{index}")) {
                            session = s;
                            used = false;
                        }
                    }
                    if let Some(b) = bar {
                        b.inc(1);
                    }
                }
            });
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if let Some(e) = setup.into_inner().ok().flatten() {
        return Err(e);
    }
    let results = results
        .into_inner()
        .map_err(|_| "a sweep worker failed".to_string())?;
    Ok(results
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err("not run".to_string())))
        .collect())
}

fn plot(
    path: &std::path::Path,
    set: &DesignSet,
    results: &[Outcome],
    range: std::ops::Range<usize>,
    metric: &str,
) -> Result<(), String> {
    let column = METRICS
        .iter()
        .position(|m| *m == metric)
        .ok_or_else(|| format!("--metric {metric}: one of {}", METRICS.join(", ")))?;
    let axes = set
        .axes
        .as_ref()
        .filter(|a| a.len() <= 2 && range.len() == set.rows.len())
        .ok_or("--plot needs a whole (unchunked) grid of one or two axes")?;
    let value = |i: usize| results[i].as_ref().map_or(f64::NAN, |m| m[column]);
    if axes.len() == 1 {
        let y: Vec<f64> = (0..axes[0].len()).map(value).collect();
        let chart = Chart {
            title: format!("{metric} over {}", set.names[0]),
            x_label: set.names[0].clone(),
            y_label: metric.to_string(),
            curves: vec![Curve {
                label: metric.to_string(),
                x: &axes[0],
                y: &y,
            }],
            log_y: false,
            notes: Vec::new(),
        };
        return charts(path, &[chart]);
    }
    let (nx, ny) = (axes[0].len(), axes[1].len());
    let z = (0..ny)
        .map(|j| (0..nx).map(|i| value(i * ny + j)).collect())
        .collect();
    heat_map(
        path,
        &HeatMap {
            title: metric.to_string(),
            x_label: set.names[0].clone(),
            y_label: set.names[1].clone(),
            x: &axes[0],
            y: &axes[1],
            z,
        },
    )
}

/// Options of `suspension merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The chunk result files of one sweep.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// The merged results.
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
}

/// Runs `suspension merge`: the chunks of a sweep joined in input order.
pub fn merge(args: &MergeArgs) -> Result<(), String> {
    let mut header: Option<String> = None;
    let mut rows: Vec<(usize, String)> = Vec::new();
    let mut chunks: Option<(usize, Vec<bool>)> = None;
    for path in &args.files {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let mut lines = text.lines();
        let head = lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?;
        match &header {
            None => header = Some(head.to_string()),
            Some(h) if h != head => {
                return Err(format!(
                    "{}: its columns differ from the first file's",
                    path.display()
                ))
            }
            _ => {}
        }
        for (k, line) in lines.enumerate() {
            let mut cells = line.splitn(3, ',');
            let bad = || format!("{} line {}: not a sweep result row", path.display(), k + 2);
            let index: usize = cells.next().and_then(|c| c.parse().ok()).ok_or_else(bad)?;
            let chunk = cells.next().ok_or_else(bad)?;
            let (i, n) = chunk
                .split_once('/')
                .and_then(|(i, n)| Some((i.parse::<usize>().ok()?, n.parse::<usize>().ok()?)))
                .filter(|(i, n)| i < n)
                .ok_or_else(bad)?;
            let seen = chunks.get_or_insert_with(|| (n, vec![false; n]));
            if seen.0 != n {
                return Err(format!(
                    "{}: chunk {i}/{n} is from a split into {} chunks",
                    path.display(),
                    seen.0
                ));
            }
            seen.1[i] = true;
            rows.push((index, line.to_string()));
        }
    }
    rows.sort_by_key(|(i, _)| *i);
    for pair in rows.windows(2) {
        if pair[0].0 == pair[1].0 {
            return Err(format!("design {} appears twice", pair[0].0));
        }
    }
    if let Some((n, seen)) = &chunks {
        let missing: Vec<String> = (0..*n)
            .filter(|i| !seen[*i])
            .map(|i| format!("{i}/{n}"))
            .collect();
        if !missing.is_empty() {
            return Err(format!("missing chunks: {}", missing.join(", ")));
        }
    }
    if let Some(pos) = rows.iter().enumerate().position(|(k, (i, _))| k != *i) {
        return Err(format!("design {pos} is missing"));
    }
    let mut out = header.unwrap_or_default() + "\n";
    for (_, line) in rows {
        out += &line;
        out.push('\n');
    }
    match &args.output {
        Some(path) => write_text(path, &out),
        None => {
            print!("{out}");
            Ok(())
        }
    }
}
