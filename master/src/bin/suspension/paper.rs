//! `suspension paper`: the paper's tables reproduced through the FMU, side by
//! side with the paper's numbers, and `out/paper/report.md` with the plots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use compressor_physics::model::paper::table3::Table3;
use compressor_physics::model::paper::{table2, table5, table6, table9};
use compressor_physics::model::spectrum::{Peak, Window};

use suspension_master::experiment::SeriesRecorder;
use suspension_master::{package, run as run_experiment, Experiment, Fmu, Series, Session};

use crate::files::write_text;
use crate::simulate::outputs;
use crate::spectrum::{plot_spectra, spectra};
use crate::CliResult;

/// Options of `suspension paper`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The FMU; built from the library next to this program when missing or stale.
    #[arg(long, default_value = "fmu/CompressorSuspension.fmu")]
    fmu: PathBuf,
    /// Where report.md and the plots go.
    #[arg(long, default_value = "out/paper")]
    out: PathBuf,
    /// The refrigerator system package run for one thermostat cycle
    /// (`scripts/build` writes it).
    #[arg(long, default_value = "systems/refrigerator.ssp")]
    system: PathBuf,
    /// The same system strongly coupled, run beside it (`scripts/build`
    /// writes it).
    #[arg(long, default_value = "systems/refrigerator-me.ssp")]
    strong_system: PathBuf,
}

/// One line of the comparison.
struct Row {
    quantity: String,
    paper: Option<f64>,
    ours: f64,
    note: &'static str,
}

/// The FMU to run: `path` as given, or the documented output of the build
/// (built there when missing or stale). A file the user names is only read.
fn ensure_fmu(path: &Path) -> CliResult<()> {
    let fresh = Fmu::open(path).ok().is_some_and(|f| {
        package::model(package::DEFAULT_MODEL).is_ok_and(|m| f.info.guid == m.guid)
    });
    if fresh {
        return Ok(());
    }
    if path != Path::new(DEFAULT_FMU) {
        return Err(format!(
            "{} is not this version's FMU (missing, unreadable or another GUID); build one with `suspension build-fmu -o FILE`",
            path.display()
        )
        .into());
    }
    package::build_fmu(&package::default_library()?, path)?;
    eprintln!("built {}", path.display());
    Ok(())
}

/// Where `scripts/build` puts the FMU.
const DEFAULT_FMU: &str = "fmu/CompressorSuspension.fmu";

fn simulate(fmu: &Fmu, name: &str, sets: &[&str], stop: f64, names: &[&str]) -> CliResult<Series> {
    let mut experiment = Experiment::new(0.0, stop, 1e-3);
    experiment.assignments =
        crate::simulate::assignments(fmu, &sets.iter().map(|s| s.to_string()).collect::<Vec<_>>())?;
    let mut recorder = SeriesRecorder::new(outputs(fmu, Some(&names.join(",")), "outputs")?);
    let mut session = Session::new(fmu, name)?;
    run_experiment(&mut session, &experiment, &mut recorder)?;
    Ok(recorder.series)
}

fn last(series: &Series, name: &str) -> CliResult<f64> {
    series
        .column(name)
        .and_then(|c| c.last().copied())
        .ok_or_else(|| format!("{name} was not recorded").into())
}

/// RMS of a recorded output over the samples after t = 0.
fn rms_of(series: &Series, name: &str) -> CliResult<f64> {
    let c = series
        .column(name)
        .ok_or_else(|| format!("{name} was not recorded"))?;
    let samples = &c[1..];
    Ok((samples.iter().map(|x| x * x).sum::<f64>() / samples.len().max(1) as f64).sqrt())
}

/// The strongest peak within [lo, hi) Hz.
fn peak_in(peaks: &[Peak], lo: f64, hi: f64) -> f64 {
    peaks
        .iter()
        .filter(|p| p.frequency >= lo && p.frequency < hi)
        .max_by(|a, b| a.power.total_cmp(&b.power))
        .map_or(f64::NAN, |p| p.frequency)
}

const RMS: [&str; 4] = ["rms.x", "rms.y", "rms.z", "rms.objective"];

/// The files `suspension paper` writes into its folder.
const REPORT_FILES: [&str; 7] = [
    "report.md",
    "table2-spectra.svg",
    "fig11-initial.svg",
    "fig11-optimum.svg",
    "system-cabinet.svg",
    "system-cabinet-spectrum.svg",
    "system-transients.svg",
];

/// Runs `suspension paper`.
pub fn run(args: &Args) -> CliResult<()> {
    let optimum_design = table5::OPTIMUM.assignments();
    let optimum_design: Vec<&str> = optimum_design.iter().map(String::as_str).collect();
    let initial_design = table5::INITIAL.assignments();
    let initial_design: Vec<&str> = initial_design.iter().map(String::as_str).collect();
    // Every file the report writes, checked before the first run.
    let written: Vec<PathBuf> = REPORT_FILES.iter().map(|f| args.out.join(f)).collect();
    let declared: Vec<Option<&Path>> = written.iter().map(|p| Some(p.as_path())).collect();
    let layer = crate::files::outputs(&[&args.fmu, &args.system, &args.strong_system], &declared)?;
    ensure_fmu(&args.fmu)?;
    let fmu = Fmu::open(&args.fmu)?;
    let mut rows = Vec::new();

    // Table 2: the 20 N quadrature test from rest, spectra of the CG accelerations.
    let test = simulate(
        &fmu,
        "paper-table2",
        &[
            "excitation.type=quadrature",
            "excitation.amplitude=20",
            "start.mode=rest",
        ],
        20.0,
        &["cg.ax", "cg.alphaY"],
    )?;
    let names = ["cg.ax".to_string(), "cg.alphaY".to_string()];
    let test_spectra = spectra(&test, &names, 0.0, Window::Hann)?;
    let test_peaks: Vec<Vec<Peak>> = test_spectra.iter().map(|s| s.peaks(1e-14)).collect();
    let theta = &test_peaks[1];
    for (label, paper, lo, hi, note) in [
        (
            "Table 2 first peak [Hz]",
            table2::SIMULINK[0],
            2.0,
            8.0,
            "d fitted to it; with damping the transient rings at 4.300 Hz",
        ),
        (
            "Table 2 second peak [Hz]",
            table2::SIMULINK[1],
            8.0,
            30.0,
            "Table 3's rates force f1 f2 = 53.9 Hz^2; 10 Hz needs k' = 1400 N/m",
        ),
        (
            "Table 2 third peak [Hz]",
            table2::SIMULINK[2],
            30.0,
            80.0,
            "the drive",
        ),
    ] {
        rows.push(Row {
            quantity: label.to_string(),
            paper: Some(paper),
            ours: peak_in(theta, lo, hi),
            note,
        });
    }

    // Table 6, initial: the steady state over one second.
    let initial = simulate(
        &fmu,
        "paper-initial",
        &[],
        1.0,
        &[&RMS[..], &["base.Fx", "base.Fy"]].concat(),
    )?;
    let paper_initial = table6::INITIAL;
    for (k, name) in RMS.iter().enumerate() {
        rows.push(Row {
            quantity: format!("Table 6 initial {name} [m/s2]"),
            paper: Some(paper_initial[k]),
            ours: last(&initial, name)?,
            note: "calibrated: m_p, m_u e and the sensor offset were fitted to these",
        });
    }

    // Table 9: power at 50 Hz over a 10 s record.
    let record = simulate(
        &fmu,
        "paper-table9",
        &[],
        10.0,
        &["sensor.ax", "sensor.ay", "sensor.az"],
    )?;
    let sensor_names: Vec<String> = ["sensor.ax", "sensor.ay", "sensor.az"]
        .map(String::from)
        .to_vec();
    let record_spectra = spectra(&record, &sensor_names, 1e-3, Window::Rectangular)?;
    let paper_power = table9::INITIAL;
    for (k, s) in record_spectra.iter().enumerate() {
        let bin = (50.0 / s.resolution).round() as usize;
        rows.push(Row {
            quantity: format!(
                "Table 9 initial {} power at 50 Hz [(m/s2)^2]",
                sensor_names[k]
            ),
            paper: Some(paper_power[k]),
            ours: s.power[bin],
            note: "one-sided, A^2/2 per tone; the paper's scaling fits no standard one",
        });
    }

    // Table 5's optimum evaluated in this model.
    let optimum = simulate(
        &fmu,
        "paper-optimum",
        &optimum_design,
        1.0,
        &[&RMS[..], &["base.Fx", "base.Fy", "derived.spring.L0"]].concat(),
    )?;
    let paper_optimum = table6::OPTIMUM;
    for (k, name) in RMS.iter().enumerate() {
        rows.push(Row {
            quantity: format!("Table 6 optimum {name} [m/s2]"),
            paper: Some(paper_optimum[k]),
            ours: last(&optimum, name)?,
            note: "mass-controlled at 50 Hz: springs move Eq. 17 by about (f_n/f)^2",
        });
    }
    let reduction = |a: f64, b: f64| 100.0 * (1.0 - b / a);
    rows.push(Row {
        quantity: "Table 6 objective reduction [%]".to_string(),
        paper: Some(table6::REDUCTION_PERCENT[3]),
        ours: reduction(
            last(&initial, "rms.objective")?,
            last(&optimum, "rms.objective")?,
        ),
        note: "the model cannot give 13 %: all modes lie below 13 Hz",
    });
    for axis in ["base.Fx", "base.Fy"] {
        rows.push(Row {
            quantity: format!("force on the shell, RMS {axis}: optimum / initial"),
            paper: None,
            ours: rms_of(&optimum, axis)? / rms_of(&initial, axis)?,
            note: "not in the paper: where spring design has leverage (stiffness at 50 Hz)",
        });
    }
    // The GA: the paper's setting (bounds only), then with spring constraints.
    use crate::optimize::{ConstraintChoice as C, ObjectiveChoice};
    for (objective, constraints, label, note) in [
        (
            ObjectiveChoice::Eq17,
            &[C::None][..],
            "GA on Eq. 17, bounds only (as the paper)",
            "a stiff spring puts modes near 50 Hz: less sensor RMS, far more force on the shell",
        ),
        (
            ObjectiveChoice::Force,
            &[C::Index, C::Buckling, C::Safety, C::Sag][..],
            "GA on shell force, spring constraints",
            "index 4-12, buckling, safety >= 1 at solid, sag <= 10 mm",
        ),
    ] {
        let (problem, outcome) = crate::optimize::optimise(
            &crate::optimize::Args::paper(objective, constraints),
            false,
        )?;
        let best = outcome
            .best
            .ok_or_else(|| format!("{label}: no feasible design"))?;
        let (objective, _, force) = crate::optimize::summary(&problem, &best.genes)?;
        let (_, _, initial_force) =
            crate::optimize::summary(&problem, &crate::optimize::PAPER_INITIAL)?;
        rows.push(Row {
            quantity: format!("{label}: Eq. 17 [m/s2]"),
            paper: Some(table6::OPTIMUM[3]),
            ours: objective,
            note,
        });
        rows.push(Row {
            quantity: format!("{label}: force RMS x, optimum / initial"),
            paper: None,
            ours: force[0] / initial_force[0],
            note: "force on the shell relative to the Table 5 initial spring",
        });
    }
    let designed = simulate(
        &fmu,
        "paper-initial-design",
        &initial_design,
        0.01,
        &["derived.spring.K"],
    )?;
    rows.push(Row {
        quantity: "Table 3 K from Table 5's initial wire [N/m]".to_string(),
        paper: Some(Table3::of_preset().axial_rate),
        ours: last(&designed, "derived.spring.K")?,
        note: "d 1.7, D 13.9, Na 8 in hard-drawn wire; d = 1.8 mm would give 4843",
    });
    rows.push(Row {
        quantity: "Table 5 optimum free length L0 [mm]".to_string(),
        paper: None,
        ours: 1e3 * last(&optimum, "derived.spring.L0")?,
        note: "buckling limit 2.63 D / 0.5 = 88.4 mm: on the limit",
    });

    let table = render(&rows);
    print!("{table}");

    // The report with its plots.
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    plot_spectra(
        &args.out.join("table2-spectra.svg"),
        "Table 2 test (20 N, 50 Hz, from rest)",
        &names,
        &test_spectra,
        &test_peaks,
        100.0,
    )?;
    let optimum_record = simulate(
        &fmu,
        "paper-fig11",
        &optimum_design,
        10.0,
        &["sensor.ax", "sensor.ay", "sensor.az"],
    )?;
    let optimum_spectra = spectra(&optimum_record, &sensor_names, 1e-3, Window::Hann)?;
    let initial_spectra = spectra(&record, &sensor_names, 1e-3, Window::Hann)?;
    let fig11_peaks: Vec<Vec<Peak>> = initial_spectra
        .iter()
        .map(|s| s.peaks(1e-3).into_iter().take(2).collect())
        .collect();
    plot_spectra(
        &args.out.join("fig11-initial.svg"),
        "Fig. 11 initial design",
        &sensor_names,
        &initial_spectra,
        &fig11_peaks,
        250.0,
    )?;
    let fig11_opt: Vec<Vec<Peak>> = optimum_spectra
        .iter()
        .map(|s| s.peaks(1e-3).into_iter().take(2).collect())
        .collect();
    plot_spectra(
        &args.out.join("fig11-optimum.svg"),
        "Fig. 11 Table 5 optimum",
        &sensor_names,
        &optimum_spectra,
        &fig11_opt,
        250.0,
    )?;
    let force_ratio = rms_of(&optimum, "base.Fx")? / rms_of(&initial, "base.Fx")?;
    let mut md = String::new();
    let _ = writeln!(md, "# The paper reproduced through the FMU\n");
    let _ = writeln!(
        md,
        "Generated by `suspension paper` from `{}` (GUID {}). Every number in the",
        args.fmu.display(),
        fmu.info.guid
    );
    let _ = writeln!(
        md,
        "\"ours\" column is a time-domain run of the FMU through the `fmi` crate at a 1 ms step.\n"
    );
    md += &markdown(&rows);
    let _ = writeln!(md, "\n## Why some numbers cannot agree\n");
    let _ = writeln!(md, "* **Table 2's second peak.** With Table 3's spring rates the X-theta pair obeys f1 f2 = f_X0 f_theta0 = 53.9 Hz^2 for any CG height; 4.301 Hz x 10 Hz = 43.0 Hz^2. Matching both peaks needs k' of about 1400 N/m (C1 of about 1.97) or another I_theta. The model keeps Table 3 and shows 12.5 Hz.");
    let _ = writeln!(md, "* **Table 6's optimum.** All six modes lie between 4 and 13 Hz, far below the 50 Hz drive, so the sensor acceleration is mass-controlled: spring and arrangement changes move the Eq. 17 objective by about (f_n/f)^2, a few per cent at most, not 13 %. What the springs do change is the force on the shell (the optimum's RMS base.Fx is {force_ratio:.2} times the initial design's) and the excursion while the motor runs up through the low modes.");
    let _ = writeln!(md, "* **Table 9.** Its powers fit no standard spectrum scaling (ours: one-sided, a tone of amplitude A shows A^2/2), and its Z \"reduction 4.9 %\" contradicts its own numbers (-28.5 %).");
    let _ = writeln!(md, "* **Table 3's K** does not follow from Table 5's initial wire with any steel; d = 1.8 mm would give it. Table 3's D = 12.2 mm is 13.9 - 1.7: one of them is an inner diameter.");
    let _ = writeln!(md, "* **The Table 6 initial RMS** agree by construction: three unknowns (piston mass, unbalance, sensor offset) were fitted to those three numbers. That is a calibration, not a validation.\n");
    let _ = writeln!(md, "## Plots\n\n![Table 2 spectra](table2-spectra.svg)\n\n![Fig. 11 initial](fig11-initial.svg)\n\n![Fig. 11 optimum](fig11-optimum.svg)");
    md += &crate::paper_system::section(&args.system, &args.strong_system, &args.out)?;
    write_text(&layer, &args.out.join("report.md"), &md)?;
    println!("\nwrote {}", args.out.join("report.md").display());
    Ok(())
}

fn difference(r: &Row) -> String {
    match r.paper {
        Some(p) if p != 0.0 && r.ours.is_finite() => format!("{:+.1} %", 100.0 * (r.ours - p) / p),
        _ => String::new(),
    }
}

/// The printed cells of a row: quantity, paper, ours, difference, note.
fn cells(r: &Row) -> [String; 5] {
    [
        r.quantity.clone(),
        r.paper.map_or("-".to_string(), |p| format!("{p}")),
        format!("{:.4}", r.ours),
        difference(r),
        r.note.to_string(),
    ]
}

fn render(rows: &[Row]) -> String {
    let width = rows.iter().map(|r| r.quantity.len()).max().unwrap_or(10);
    let mut out = format!(
        "{:<width$}  {:>10}  {:>12}  {:>9}  note\n",
        "quantity", "paper", "ours", "diff"
    );
    for [quantity, paper, ours, diff, note] in rows.iter().map(cells) {
        out += &format!("{quantity:<width$}  {paper:>10}  {ours:>12}  {diff:>9}  {note}\n");
    }
    out
}

fn markdown(rows: &[Row]) -> String {
    let mut out =
        String::from("| quantity | paper | ours | difference | note |\n|---|---|---|---|---|\n");
    for row in rows.iter().map(cells) {
        out += &format!("| {} |\n", row.join(" | "));
    }
    out
}
