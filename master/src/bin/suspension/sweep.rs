//! `suspension sweep` and `suspension merge`: many designs through an FMU on
//! every core, results streamed in design order; chunks for batch systems.

use std::io::Write;
use std::path::PathBuf;

use suspension_master::designs::{Chunk, DesignSet, GridAxis, SampleRange};
use suspension_master::sweep::{
    merge as merge_chunks, ChunkTrailer, Metrics, ResultsWriter, Sweep,
};
use suspension_master::{pool, Fmu};

use crate::files::{output_writer, outputs, write_text};
use crate::plot::{charts, heat_map, Chart, Curve, HeatMap};
use crate::progress::bar;
use crate::simulate::RunArgs;
use crate::CliResult;

/// Most designs a sweep plot keeps in memory.
const MAX_PLOTTED: usize = 1_000_000;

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
    designs: Option<PathBuf>,
    /// Metrics use the samples after this time [s]; default: the start.
    #[arg(long, value_name = "SECONDS")]
    from: Option<f64>,
    /// Worker threads; default: every core.
    #[arg(long)]
    threads: Option<usize>,
    /// Run only slice I of N of the designs, for batch systems (with a job
    /// array: `--chunk $SLURM_ARRAY_TASK_ID/N`); the file ends with a line
    /// naming the sweep and the chunk. Join the slices with `suspension merge`.
    #[arg(long, value_name = "I/N")]
    chunk: Option<String>,
    /// The first index of `--chunk`: 0 for an array `0-(N-1)`, 1 for `1-N`.
    #[arg(long, default_value_t = 0, value_name = "B")]
    chunk_base: usize,
    /// Results CSV; default: standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Plot a metric over a one- or two-axis grid (.svg or .png); it keeps
    /// one value per design, at most 1e6.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// The metric to plot.
    #[arg(long, default_value = "objective")]
    metric: String,
}

/// `--chunk I/N` with the array's first index `base`.
fn chunk_of(spec: &str, base: usize) -> CliResult<Chunk> {
    let bad = || match base {
        0 => format!("--chunk {spec}: expected I/N with 0 <= I < N"),
        _ => format!(
            "--chunk {spec}: expected I/N with {base} <= I < N + {base} (--chunk-base {base})"
        ),
    };
    let (i, n) = spec
        .split_once('/')
        .and_then(|(i, n)| {
            Some((
                i.trim().parse::<usize>().ok()?,
                n.trim().parse::<usize>().ok()?,
            ))
        })
        .ok_or_else(bad)?;
    let index = i.checked_sub(base).ok_or_else(bad)?;
    Chunk::new(index, n).map_err(|_| bad().into())
}

fn design_set(args: &Args, fmu: &Fmu) -> CliResult<DesignSet> {
    let chosen = [
        !args.grids.is_empty(),
        args.lhs.is_some(),
        args.designs.is_some(),
    ];
    if chosen.iter().filter(|c| **c).count() != 1 {
        return Err("choose one of --grid, --lhs (with --range) or --designs".into());
    }
    if let Some(path) = &args.designs {
        return Ok(DesignSet::from_csv(fmu, path)?);
    }
    if let Some(n) = args.lhs {
        if args.ranges.is_empty() {
            return Err("--lhs needs at least one --range NAME=LO:HI".into());
        }
        let ranges = args
            .ranges
            .iter()
            .map(|r| SampleRange::parse(r).map_err(|e| format!("--range {e}")))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(DesignSet::latin_hypercube(fmu, n, args.seed, &ranges)
            .map_err(|e| format!("--lhs {e}"))?);
    }
    let axes = args
        .grids
        .iter()
        .map(|g| GridAxis::parse(g).map_err(|e| format!("--grid {e}")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(DesignSet::grid(fmu, &axes)?)
}

/// Runs `suspension sweep`.
pub fn run(args: &Args) -> CliResult<()> {
    if let Some(metric) = args.plot.as_ref().map(|_| &args.metric) {
        if !Metrics::NAMES.contains(&metric.as_str()) {
            return Err(format!("--metric {metric}: one of {}", Metrics::NAMES.join(", ")).into());
        }
    }
    if let Some(from) = args.from {
        if !from.is_finite() {
            return Err(format!("--from {from}: must be a finite time").into());
        }
    }
    let mut inputs = vec![args.run.fmu.as_path()];
    inputs.extend(args.designs.as_deref());
    inputs.extend(args.run.input_files());
    let layer = outputs(&inputs, &[args.output.as_deref(), args.plot.as_deref()])?;
    let fmu = Fmu::open(&args.run.fmu)?;
    let designs = design_set(args, &fmu)?;
    let experiment = args.run.experiment(&fmu)?;
    let chunk = match &args.chunk {
        Some(spec) => chunk_of(spec, args.chunk_base)?,
        None => Chunk::WHOLE,
    };
    let range = chunk.range(designs.len());
    let from = args.from.unwrap_or(experiment.start);
    if from < experiment.start || from >= experiment.stop {
        return Err(format!(
            "--from {from}: must lie in [{}, {}), the run's start to its stop, or no sample is counted",
            experiment.start, experiment.stop
        )
        .into());
    }
    if args.plot.is_some() && designs.len() > MAX_PLOTTED {
        return Err(format!(
            "--plot keeps one value per design, at most {MAX_PLOTTED}; this sweep has {}",
            designs.len()
        )
        .into());
    }
    let sweep = Sweep {
        fmu: &fmu,
        experiment: &experiment,
        designs: &designs,
        from,
        threads: pool::threads(args.threads).map_err(|e| format!("--threads {e}"))?,
    };
    let writer: Box<dyn Write> = output_writer(&layer, args.output.as_deref())?;
    let io = |e: std::io::Error| format!("cannot write the results: {e}");
    let trailer = args.chunk.as_ref().map(|_| ChunkTrailer {
        sweep: sweep.fingerprint(),
        chunk,
        designs: range.clone(),
    });
    let mut results = ResultsWriter::new(writer, &designs, trailer).map_err(io)?;
    let progress = (range.len() >= 4).then(|| {
        bar(
            range.len() as u64,
            "{bar:40} {pos}/{len} designs {elapsed} (eta {eta})",
        )
    });
    // Only a plot needs a metric per design in memory.
    let mut plotted: Vec<f64> = Vec::new();
    let mut write_failure = None;
    sweep.run(range.clone(), |index, outcome| {
        if let Err(e) = results.row(index, &designs.design(index), &outcome) {
            write_failure.get_or_insert(e);
        }
        if args.plot.is_some() {
            plotted.push(
                outcome
                    .as_ref()
                    .ok()
                    .and_then(|m| m.get(&args.metric))
                    .unwrap_or(f64::NAN),
            );
        }
        if let Some(b) = &progress {
            b.inc(1);
        }
    })?;
    if let Some(b) = progress {
        b.finish_and_clear();
    }
    if let Some(e) = write_failure {
        return Err(io(e).into());
    }
    let (_, rows, failures) = results.finish().map_err(io)?;
    if let Some(path) = &args.plot {
        plot(
            path,
            &designs,
            &plotted,
            range.len() == designs.len(),
            &args.metric,
        )?;
    }
    if failures > 0 {
        return Err(format!(
            "{failures} of {rows} designs failed; the error column of the results says why"
        )
        .into());
    }
    Ok(())
}

fn plot(
    path: &std::path::Path,
    designs: &DesignSet,
    values: &[f64],
    whole: bool,
    metric: &str,
) -> CliResult<()> {
    let axes = designs
        .axes()
        .filter(|a| a.len() <= 2 && whole)
        .ok_or("--plot needs a whole (unchunked) grid of one or two axes")?;
    let names: Vec<&str> = designs.variables.iter().map(|v| v.name.as_str()).collect();
    if axes.len() == 1 {
        let chart = Chart {
            title: format!("{metric} over {}", names[0]),
            x_label: names[0].to_string(),
            y_label: metric.to_string(),
            curves: vec![Curve {
                label: metric.to_string(),
                x: &axes[0],
                y: values,
            }],
            log_y: false,
            notes: Vec::new(),
        };
        return Ok(charts(path, &[chart])?);
    }
    let (nx, ny) = (axes[0].len(), axes[1].len());
    let z = (0..ny)
        .map(|j| (0..nx).map(|i| values[i * ny + j]).collect())
        .collect();
    Ok(heat_map(
        path,
        &HeatMap {
            title: metric.to_string(),
            x_label: names[0].to_string(),
            y_label: names[1].to_string(),
            x: &axes[0],
            y: &axes[1],
            z,
        },
    )?)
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

/// Runs `suspension merge`: the chunks of a sweep joined in design order.
pub fn merge(args: &MergeArgs) -> CliResult<()> {
    let inputs: Vec<&std::path::Path> = args.files.iter().map(PathBuf::as_path).collect();
    let layer = outputs(&inputs, &[args.output.as_deref()])?;
    let out = merge_chunks(&args.files)?;
    match &args.output {
        Some(path) => write_text(&layer, path, &out),
        None => {
            print!("{out}");
            Ok(())
        }
    }
}
