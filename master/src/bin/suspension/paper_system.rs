//! The refrigerator system's part of `suspension paper`: one thermostat
//! cycle of drive, compressor and shell through the co-simulation master,
//! the cabinet force over time and its spectrum, the start and stop
//! transients with the spring-top excursion against the clearance, the
//! same cycle strongly coupled (`systems/refrigerator-me.ssp`) beside it, and
//! the co-simulation error table (docs/cosim.md).

use std::fmt::Write as _;
use std::path::Path;

use compressor_physics::model::spectrum::{Peak, Window};
use compressor_physics::model::{presets, DriveCycle};
use compressor_physics::optimize::spring::Limits;
use suspension_master::cosim::study::{
    self, markdown, reference, reference_at, run_scheme, study, Scheme,
};
use suspension_master::cosim::{
    Algorithm, CoSimulation, CosimOptions, SeriesObserver, SspPackage, DEFAULT_TOLERANCE,
};
use suspension_master::Series;

use crate::plot::{charts, Chart, Curve};
use crate::spectrum::{plot_spectra, spectra};
use crate::CliResult;

const RECORDED: [&str; 6] = [
    "motor.crank.speed",
    "housing.cabinet.Fx",
    "housing.cabinet.Fy",
    "housing.cabinet.Fz",
    "compressor.mount.excursion",
    "housing.rms.cabinet.F",
];

/// The points of `series` with `from <= t < to`.
fn between(series: &Series, from: f64, to: f64) -> Series {
    let mut part = Series::empty(&series.names);
    for (i, t) in series.time.iter().enumerate() {
        if *t >= from && *t < to {
            let row: Vec<f64> = series.columns.iter().map(|c| c[i]).collect();
            part.push(*t, &row);
        }
    }
    part
}

fn column<'a>(series: &'a Series, name: &str) -> CliResult<&'a [f64]> {
    series
        .column(name)
        .ok_or_else(|| format!("the system run did not record {name}").into())
}

fn peak(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// `package` (`what` names it in messages) through `stop` seconds at 1 ms:
/// Gauss-Seidel with extrapolation for its co-simulated components.
fn cycle_run(package: &SspPackage, stop: f64) -> CliResult<Series> {
    let options = CosimOptions {
        start: 0.0,
        stop,
        step: 1e-3,
        algorithm: Algorithm::GaussSeidel,
        extrapolate: true,
        record: RECORDED.iter().map(|s| s.to_string()).collect(),
        tolerance: DEFAULT_TOLERANCE,
    };
    let mut observer = SeriesObserver::default();
    CoSimulation::new(package)?.run(&options, &mut observer)?;
    Ok(observer.series)
}

fn open(path: &Path, layout: &str) -> CliResult<SspPackage> {
    Ok(SspPackage::open(path).map_err(|e| format!("{e} (scripts/build writes {layout})"))?)
}

/// The magnitude of the cabinet force at every point of `run`.
fn cabinet_force(run: &Series) -> CliResult<Vec<f64>> {
    let (fx, fy, fz) = (
        column(run, "housing.cabinet.Fx")?,
        column(run, "housing.cabinet.Fy")?,
        column(run, "housing.cabinet.Fz")?,
    );
    Ok(fx
        .iter()
        .zip(fy)
        .zip(fz)
        .map(|((x, y), z)| (x * x + y * y + z * z).sqrt())
        .collect())
}

/// What the report gives of one run: the steady cabinet force RMS (1 s to
/// switch-off), its peak, and the start's and stop's peak excursion [mm].
fn summary(run: &Series, cycle: &DriveCycle) -> CliResult<[f64; 4]> {
    let force = cabinet_force(run)?;
    let in_steady: Vec<f64> = run
        .time
        .iter()
        .zip(&force)
        .filter(|(t, _)| **t >= 1.0 && **t < cycle.on_time)
        .map(|(_, f)| f * f)
        .collect();
    let steady_rms = (in_steady.iter().sum::<f64>() / in_steady.len().max(1) as f64).sqrt();
    let excursion = |from: f64, to: f64| -> CliResult<f64> {
        Ok(1e3
            * peak(column(
                &between(run, from, to),
                "compressor.mount.excursion",
            )?))
    };
    Ok([
        steady_rms,
        peak(&force),
        excursion(0.0, 1.5)?,
        excursion(cycle.on_time - 0.2, cycle.on_time + 1.5)?,
    ])
}

/// Runs the system at `system` for one cycle, and the strongly coupled one
/// at `strong`, writes the plots into `out` and returns the report's section.
pub fn section(system: &Path, strong: &Path, out: &Path) -> CliResult<String> {
    let package = open(system, "systems/refrigerator.ssp")?;
    let strong_package = open(strong, "systems/refrigerator-me.ssp")?;
    let params = presets::paper();
    let cycle = DriveCycle::new(&params);
    let stop = cycle.period();
    let run = cycle_run(&package, stop)?;
    let strong_run = cycle_run(&strong_package, stop)?;
    let clearance = Limits::default().clearance;

    // Cabinet force over the cycle, with the crank speed.
    let force = cabinet_force(&run)?;
    let speed = column(&run, "motor.crank.speed")?;
    charts(
        &out.join("system-cabinet.svg"),
        &[
            Chart {
                title: "force into the cabinet through the grommets".to_string(),
                x_label: "time [s]".to_string(),
                y_label: "|F_cab| [N]".to_string(),
                curves: vec![Curve {
                    label: "|F_cab|".to_string(),
                    x: &run.time,
                    y: &force,
                }],
                log_y: false,
                notes: Vec::new(),
            },
            Chart {
                title: "crank speed (the drive's thermostat cycle)".to_string(),
                x_label: "time [s]".to_string(),
                y_label: "crank.speed [Hz]".to_string(),
                curves: vec![Curve {
                    label: "crank.speed".to_string(),
                    x: &run.time,
                    y: speed,
                }],
                log_y: false,
                notes: Vec::new(),
            },
        ],
    )?;

    // The steady phase's spectrum (from 1 s after the start to switch-off).
    let steady = between(&run, 1.0, cycle.on_time);
    let names: Vec<String> = ["housing.cabinet.Fx", "housing.cabinet.Fy"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let steady_spectra = spectra(&steady, &names, 0.0, Window::Hann)?;
    let steady_peaks: Vec<Vec<Peak>> = steady_spectra
        .iter()
        .map(|s| s.peaks(1e-6).into_iter().take(3).collect())
        .collect();
    plot_spectra(
        &out.join("system-cabinet-spectrum.svg"),
        "cabinet force, steady phase (1 s to switch-off)",
        &names,
        &steady_spectra,
        &steady_peaks,
        200.0,
    )?;

    // Start and stop: the spring-top excursion against the clearance.
    let start = between(&run, 0.0, 1.5);
    let stop_part = between(&run, cycle.on_time - 0.2, cycle.on_time + 1.5);
    let excursion = |part: &Series| -> CliResult<(Vec<f64>, Vec<f64>)> {
        let mm: Vec<f64> = column(part, "compressor.mount.excursion")?
            .iter()
            .map(|x| 1e3 * x)
            .collect();
        Ok((mm, vec![1e3 * clearance; part.time.len()]))
    };
    let (start_mm, start_limit) = excursion(&start)?;
    let (stop_mm, stop_limit) = excursion(&stop_part)?;
    charts(
        &out.join("system-transients.svg"),
        &[
            excursion_chart(
                "start: run-up through the suspension's modes",
                &start.time,
                &start_mm,
                &start_limit,
            ),
            excursion_chart(
                "stop: coast-down (the stop knock)",
                &stop_part.time,
                &stop_mm,
                &stop_limit,
            ),
        ],
    )?;

    let table = markdown(&study(&package, &params)?);
    let windows = study::windows(&cycle);
    let exact = reference(&params, windows[2].2, study::STEPS[study::STEPS.len() - 1])?;
    let exact = reference_at(&exact, study::STEPS[study::STEPS.len() - 1], 1e-3, &windows);
    let strong_errors = run_scheme(
        &strong_package,
        Scheme::ALL[2],
        1e-3,
        windows[2].2,
        &windows,
    )?
    .errors(&exact);
    let co_simulated = summary(&run, &cycle)?;
    let strongly_coupled = summary(&strong_run, &cycle)?;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "\n## The refrigerator system through one thermostat cycle\n"
    );
    let _ = writeln!(
        md,
        "`systems/refrigerator.ssp` (drive, compressor and shell; docs/cosim.md) through the master's \
         Gauss-Seidel with input extrapolation at 1 ms, {stop} s: a {ramp} s run-up to {f} Hz, {on} s on, \
         a coast-down with time constant {tau} s, {off} s off.\n",
        ramp = cycle.ramp_time,
        f = cycle.nominal_speed,
        on = cycle.on_time,
        tau = cycle.coast_time_constant,
        off = cycle.off_time,
    );
    let _ = writeln!(
        md,
        "Beside it, `systems/refrigerator-me.ssp`: the same components as Model Exchange FMUs, \
         integrated together as one ODE (strongly coupled, BDF at a relative tolerance of \
         {DEFAULT_TOLERANCE:e}), which has no co-simulation error.\n"
    );
    let _ = writeln!(
        md,
        "| quantity | co-simulated | strongly coupled |\n|---|---|---|"
    );
    let rows = [
        "cabinet force RMS, steady phase (1 s to switch-off) [N]",
        "peak cabinet force over the cycle [N]",
        "peak spring-top excursion, start [mm]",
        "peak spring-top excursion, stop [mm]",
    ];
    for (k, quantity) in rows.iter().enumerate() {
        let _ = writeln!(
            md,
            "| {quantity} | {:.7} | {:.7} |",
            co_simulated[k], strongly_coupled[k]
        );
    }
    let _ = writeln!(
        md,
        "| clearance to the shell (the optimiser's default, an assumption) [mm] | {:.1} | {:.1} |\n",
        1e3 * clearance,
        1e3 * clearance
    );
    let _ = writeln!(md, "The excursion is the spring tops' displacement from static equilibrium (`mount.excursion`).\n");
    let _ = writeln!(md, "![cabinet force](system-cabinet.svg)\n\n![cabinet force spectrum](system-cabinet-spectrum.svg)\n\n![start and stop](system-transients.svg)\n");
    let _ = writeln!(
        md,
        "### Co-simulation error against the exact coupled solution\n"
    );
    let _ = writeln!(md, "Relative error of the cabinet force RMS / of the peak shell acceleration over the start, the steady phase and the coast-down (the largest of the three), per scheme of the Rust master (`suspension cosim-study`; docs/cosim.md explains it):\n");
    md += &table;
    let _ = writeln!(
        md,
        "\nStrongly coupled (`systems/refrigerator-me.ssp`, at any communication step): \
         {:.2e} / {:.2e}.",
        strong_errors.0, strong_errors.1
    );
    Ok(md)
}

/// A panel of the excursion over `time` with the clearance line.
fn excursion_chart<'a>(title: &str, time: &'a [f64], mm: &'a [f64], limit: &'a [f64]) -> Chart<'a> {
    Chart {
        title: title.to_string(),
        x_label: "time [s]".to_string(),
        y_label: "spring-top excursion [mm]".to_string(),
        curves: vec![
            Curve {
                label: "excursion".to_string(),
                x: time,
                y: mm,
            },
            Curve {
                label: "clearance".to_string(),
                x: time,
                y: limit,
            },
        ],
        log_y: false,
        notes: Vec::new(),
    }
}
