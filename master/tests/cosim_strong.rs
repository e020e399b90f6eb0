//! The strongly coupled refrigerator system (docs/cosim.md): its Model
//! Exchange components integrated as one ODE by `suspension cosim` equal the
//! library's exact coupled solution through the drive's cycle, and the
//! systems the master cannot run that way are refused with one line.

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use compressor_physics::model::{presets, DriveCycle, Parameters};
use suspension_master::cosim::study::{self, reference, RECORDED};
use suspension_master::cosim::{
    Algorithm, CoSimulation, CosimOptions, SeriesObserver, SspPackage, DEFAULT_TOLERANCE,
};
use suspension_master::package::ssp::{
    ComponentLayout, SystemLayout, REFRIGERATOR, REFRIGERATOR_ME,
};
use suspension_master::Series;

/// The strongly coupled package built from this test binary's FMUs.
fn package_path() -> &'static Path {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| common::system_package(&REFRIGERATOR_ME, "refrigerator-me.ssp"))
}

#[test]
fn committed_package_files_are_the_generated_ones() {
    common::assert_committed(
        &REFRIGERATOR_ME,
        "refrigerator-me",
        "target/release/suspension build-ssp --model-exchange --write-files \
         systems/refrigerator-me",
    );
}

/// The exact coupled solution of the paper preset at the multiples of `h` to `stop`.
fn fine_reference(stop: f64, h: f64) -> (Vec<f64>, Vec<[f64; 6]>) {
    fine_reference_of(&presets::paper(), stop, h)
}

/// The exact coupled solution of `params` at the multiples of `h` to `stop`.
fn fine_reference_of(params: &Parameters, stop: f64, h: f64) -> (Vec<f64>, Vec<[f64; 6]>) {
    const SUBSAMPLES: usize = 8;
    let (time, rows) = reference(params, stop, h / SUBSAMPLES as f64).unwrap();
    (
        time.into_iter().step_by(SUBSAMPLES).collect(),
        rows.into_iter().step_by(SUBSAMPLES).collect(),
    )
}

/// `package` run at the communication step `h` to `stop`, recording `record`.
fn run(package: &Path, h: f64, stop: f64, algorithm: Algorithm, record: &[String]) -> Series {
    let package = SspPackage::open(package).unwrap();
    let options = CosimOptions {
        start: 0.0,
        stop,
        step: h,
        algorithm,
        extrapolate: false,
        record: record.to_vec(),
        tolerance: DEFAULT_TOLERANCE,
    };
    let mut observer = SeriesObserver::default();
    CoSimulation::new(&package)
        .unwrap()
        .run(&options, &mut observer)
        .unwrap();
    observer.series
}

/// The study's recorded signals, named in component `housing`.
fn recorded() -> Vec<String> {
    RECORDED.iter().map(|s| s.to_string()).collect()
}

/// `package` run strongly coupled at the communication step `h` to `stop`,
/// recording the study's signals, and the run's worst error against the
/// exact coupled solution, per signal relative to its peak.
fn worst_error(package: &Path, h: f64, stop: f64, algorithm: Algorithm) -> f64 {
    let series = run(package, h, stop, algorithm, &recorded());
    // The reference follows the coast-down's exponential speed by chords of
    // its fine steps (h / 64 here): its own phase error, below
    // 2 pi f_n h_f^2 / (8 tau), is then below 1e-7 rad, a tenth of what is tested.
    let (time, exact) = fine_reference(stop, h);
    assert_eq!(series.time.len(), time.len());
    let mut worst: f64 = 0.0;
    for (column, name) in RECORDED.iter().enumerate() {
        let values = series.column(name).unwrap();
        let peak = exact
            .iter()
            .map(|row| row[column].abs())
            .fold(0.0, f64::max);
        for ((t, row), (t_run, value)) in
            time.iter().zip(&exact).zip(series.time.iter().zip(values))
        {
            assert!((t - t_run).abs() < 1e-9, "{t} s against {t_run} s");
            worst = worst.max((value - row[column]).abs() / peak);
        }
    }
    worst
}

#[test]
fn the_strongly_coupled_run_equals_the_exact_coupled_solution_through_the_cycle() {
    // Start, steady running, switch-off and coast-down: the drive's time
    // events stop the integration, and between them the solver's tolerance
    // (1e-10 relative, times each state's nominal absolute) is what is left.
    let params = presets::paper();
    let stop = study::windows(&DriveCycle::new(&params))[2].2;
    let worst = worst_error(package_path(), 1e-3, stop, Algorithm::GaussSeidel);
    assert!(worst < 1e-6, "worst error {worst:e} of the peak");
}

#[test]
fn the_communication_step_does_not_change_the_strongly_coupled_run() {
    // Every component is Model Exchange: the communication step only says
    // where values are recorded, not how the system is coupled.
    let worst = worst_error(package_path(), 4e-3, 1.2, Algorithm::Jacobi);
    assert!(worst < 1e-6, "worst error {worst:e} of the peak");
}

/// The drive and CompressorInShell (the pair in one FMU) strongly coupled.
const IN_SHELL: SystemLayout = SystemLayout {
    name: "in-shell",
    description: "The drive and the compressor in its shell as one Model Exchange FMU",
    components: &[
        REFRIGERATOR.components[0],
        ComponentLayout {
            name: "pair",
            model: "CompressorInShell",
            observed: &[
                "cabinet.Fx",
                "cabinet.Fy",
                "cabinet.Fz",
                "shellSensor.ax",
                "shellSensor.ay",
                "shellSensor.az",
            ],
        },
    ],
    connections: &[(
        "motor",
        &["crank.speed", "crank.speedRate"],
        "pair",
        &["crank.speed", "crank.speedRate"],
    )],
    input_starts: &[
        ("pair", "crank.speed", 0.0),
        ("pair", "crank.speedRate", 0.0),
    ],
    ..REFRIGERATOR_ME
};

#[test]
fn the_strongly_coupled_pair_equals_compressor_in_shell() {
    // Two Model Exchange FMUs coupled through 18 signals against one FMU
    // that holds the same pair: the same system, so the same run, up to
    // the solver's tolerance, through the whole cycle.
    let params = presets::paper();
    let stop = study::windows(&DriveCycle::new(&params))[2].2;
    let pair = run(
        package_path(),
        1e-3,
        stop,
        Algorithm::GaussSeidel,
        &recorded(),
    );
    let one = run(
        &common::system_package(&IN_SHELL, "in-shell.ssp"),
        1e-3,
        stop,
        Algorithm::GaussSeidel,
        &RECORDED
            .iter()
            .map(|s| s.replace("housing.", "pair."))
            .collect::<Vec<_>>(),
    );
    for (a, b) in pair.columns.iter().zip(&one.columns) {
        let peak = b
            .iter()
            .map(|x| x.abs())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs() / peak)
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "worst difference {worst:e} of the peak");
    }
}

/// The strongly coupled package's files in a folder, with `edit` applied to its `.ssd`.
fn edited(name: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    common::edited_system(&REFRIGERATOR_ME, name, edit)
}

/// The strongly coupled package's files in a folder, each `(path, text)` through `edit`.
fn edited_files(name: &str, edit: impl Fn(&str, &str) -> String) -> PathBuf {
    common::edited_package(&REFRIGERATOR_ME, name, edit)
}

#[test]
fn edited_parameter_sets_move_the_run_as_the_exact_solution_says() {
    // One value in each component's .ssv: the heavier body, the stiffer
    // grommets and the slower drive must each reach its FMU for the run to
    // equal the exact solution of the edited parameters.
    let edits = [
        ("resources/compressor.ssv", "body.mass", "5.49", 9.0),
        ("resources/housing.ssv", "grommet.kz", "150000", 450000.0),
        ("resources/motor.ssv", "drive.nominalSpeed", "50", 30.0),
    ];
    let dir = edited_files("strong-edited", |path, text| {
        let mut text = text.to_string();
        for (file, name, old, new) in edits {
            if path == file {
                let at = text.find(&format!(r#"name="{name}""#)).unwrap();
                let value = at + text[at..].find(&format!(r#"value="{old}""#)).unwrap();
                text.replace_range(value..value + old.len() + 8, &format!(r#"value="{new}""#));
            }
        }
        text
    });
    let mut params = presets::paper();
    for (_, name, _, value) in edits {
        params.set_named(name, value).unwrap();
    }
    let (h, stop) = (1e-3, 1.5);
    let series = run(&dir, h, stop, Algorithm::GaussSeidel, &recorded());
    let (_, exact) = fine_reference_of(&params, stop, h);
    let (_, unedited) = fine_reference(stop, h);
    let (mut worst, mut moved): (f64, f64) = (0.0, 0.0);
    for (column, values) in series.columns.iter().enumerate() {
        let peak = exact
            .iter()
            .map(|row| row[column].abs())
            .fold(0.0, f64::max);
        if peak == 0.0 {
            continue;
        }
        for (n, value) in values.iter().enumerate() {
            worst = worst.max((value - exact[n][column]).abs() / peak);
            moved = moved.max((value - unedited[n][column]).abs() / peak);
        }
    }
    assert!(worst < 1e-6, "worst error {worst:e} of the peak");
    assert!(
        moved > 0.1,
        "the edits moved the run by only {moved:e} of the peak"
    );
}

#[test]
fn a_co_simulated_drive_is_stepped_around_the_strongly_coupled_pair() {
    // The drive as Co-Simulation: its crank speed and rate reach the Model
    // Exchange pair as lines from each communication point (value and output
    // derivative). Exact while the speed ramps linearly; the coast-down is
    // exponential, so there the line leaves an error of order (h / tau)^2.
    let dir = edited("strong-cs-drive", |ssd| {
        ssd.replacen(
            r#"source="resources/CompressorDrive.fmu" implementation="ModelExchange""#,
            r#"source="resources/CompressorDrive.fmu" implementation="CoSimulation""#,
            1,
        )
    });
    let params = presets::paper();
    let windows = study::windows(&DriveCycle::new(&params));
    // Through the start and the steady running: the speed is linear there.
    let ramp = worst_error(&dir, 1e-3, windows[1].2, Algorithm::GaussSeidel);
    assert!(
        ramp < 1e-6,
        "worst error {ramp:e} of the peak while running"
    );
}

#[test]
fn an_algebraic_loop_through_model_exchange_feedthrough_is_refused_naming_the_components() {
    // The compressor's base load depends directly on its shell inputs; fed
    // back into one of them it makes an algebraic loop that no ODE holds.
    // (The force and the displacement lose their units here, so that the
    // connection itself is accepted.)
    let drop_unit = |text: &str, anchor: &str, unit: &str| {
        let at = text.find(anchor).unwrap();
        let unit_at = at + text[at..].find(unit).unwrap();
        format!("{}{}", &text[..unit_at], &text[unit_at + unit.len()..])
    };
    let dir = edited("strong-loop", |ssd| {
        let ssd = ssd.replace(
            r#"<ssd:Connection startElement="housing" startConnector="shell.x" endElement="compressor" endConnector="shell.x"/>"#,
            r#"<ssd:Connection startElement="compressor" startConnector="base.Fx" endElement="compressor" endConnector="shell.x"/>"#,
        );
        let ssd = drop_unit(
            &ssd,
            r#"<ssd:Connector name="base.Fx" kind="output">"#,
            r#" unit="N""#,
        );
        drop_unit(
            &ssd,
            r#"<ssd:Connector name="shell.x" kind="input">"#,
            r#" unit="m""#,
        )
    });
    let unitless = common::model("CompressorSuspension").with_description("loop.fmu", |xml| {
        let xml = drop_unit(xml, r#"name="base.Fx""#, r#" unit="N""#);
        drop_unit(&xml, r#"name="shell.x""#, r#" unit="m""#)
    });
    std::fs::copy(unitless, dir.join("resources/CompressorSuspension.fmu")).unwrap();
    let package = SspPackage::open(&dir).unwrap();
    let message = CoSimulation::new(&package)
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(!message.contains('\n'), "{message}");
    assert!(
        message.contains("algebraic loop") && message.contains("compressor -> compressor"),
        "{message}"
    );
}

#[test]
fn a_model_exchange_component_whose_fmu_has_no_model_exchange_is_refused() {
    let dir = edited("strong-missing-me", |ssd| ssd.to_string());
    let stripped = common::model("CompressorShell").with_description("no-me.fmu", |xml| {
        let start = xml.find("<ModelExchange").unwrap();
        let end = start + xml[start..].find("/>").unwrap() + 2;
        format!("{}{}", &xml[..start], &xml[end..])
    });
    std::fs::copy(stripped, dir.join("resources/CompressorShell.fmu")).unwrap();
    let package = SspPackage::open(&dir).unwrap();
    let message = CoSimulation::new(&package)
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("housing") && message.contains("ModelExchange"),
        "{message}"
    );
}

#[test]
fn a_model_exchange_component_fed_back_through_its_own_state_output_runs() {
    // The compressor's displacement into its own shell input, strongly
    // coupled: the input is the state's output at every evaluation.
    let dir = edited("strong-self-fed", common::fed_back_from_its_own_state);
    let names = ["compressor.cg.x", "compressor.shell.x"].map(String::from);
    let series = run(&dir, 1e-3, 0.3, Algorithm::GaussSeidel, &names);
    assert!(series.columns[0].iter().any(|x| *x != 0.0));
    assert_eq!(series.columns[0], series.columns[1]);
}
