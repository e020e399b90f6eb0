//! The `suspension` master end to end, through the built binary.

mod cli;
#[path = "../../tests/common/mod.rs"]
mod common;

use cli::{fails, ok, p, suspension, tmp};

use std::io::Write;
use std::path::Path;

use compressor_physics::model::{presets, steady_rms, Compressor, Param};

fn fmu() -> String {
    common::fmu().to_str().unwrap().to_string()
}

/// A zip archive with the given entries.
fn archive(name: &str, entries: &[(&str, &[u8])]) -> String {
    let path = tmp(name);
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for (entry, bytes) in entries {
        zip.start_file(*entry, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn inspect_shows_capabilities_and_every_variable() {
    let text = ok(&["inspect", &fmu()]);
    assert!(text.contains("canGetAndSetFMUstate                     true"));
    for name in ["spring.d", "sensor.ax", "rms.objective", "derived.mode.f1"] {
        assert!(text.contains(name), "{name}");
    }
    let spring_d = text
        .lines()
        .find(|l| l.trim_start().starts_with("spring.d "))
        .unwrap();
    assert!(
        spring_d.contains("tunable")
            && spring_d.contains("[0.0008, 0.002]")
            && spring_d.contains(" m ")
    );
}

#[test]
fn simulate_writes_csv_with_the_exact_steady_state() {
    let out = tmp("sim.csv");
    let plot = tmp("sim.svg");
    ok(&[
        "simulate",
        &fmu(),
        "--stop",
        "1",
        "--outputs",
        "rms.objective,sensor.ax",
        "-o",
        p(&out),
        "--plot",
        p(&plot),
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time,rms.objective,sensor.ax");
    assert_eq!(lines.len(), 1 + 1001);
    let last: Vec<f64> = lines[1001].split(',').map(|c| c.parse().unwrap()).collect();
    assert_eq!(last[0], 1.0);
    let exact = steady_rms(&Compressor::new(&presets::paper()).unwrap())
        .unwrap()
        .objective;
    assert!(
        (last[1] - exact).abs() < 1e-6 * exact,
        "{} vs {exact}",
        last[1]
    );
    assert!(std::fs::read_to_string(&plot).unwrap().starts_with("<svg"));
    // Same inputs, same bytes.
    let again = tmp("sim-again.csv");
    ok(&[
        "simulate",
        &fmu(),
        "--stop",
        "1",
        "--outputs",
        "rms.objective,sensor.ax",
        "-o",
        p(&again),
    ]);
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&again).unwrap());
}

#[test]
fn simulate_takes_set_values_and_an_input_run_up() {
    let csv = tmp("run-up.csv");
    std::fs::write(&csv, "time,crank.speed\n0,0\n1,50\n").unwrap();
    let text = ok(&[
        "simulate",
        &fmu(),
        "--stop",
        "2",
        "--set",
        "start.mode=rest",
        "--set",
        "spring.material=chromeSilicon",
        "--input",
        &format!("crank.speed={}", p(&csv)),
        "--outputs",
        "crank.speed,mount.excursion",
    ]);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows[500][1], 25.0);
    assert_eq!(rows[2000][1], 50.0);
    assert!(rows.iter().all(|r| r[2].is_finite()));
    assert!(rows.iter().map(|r| r[2]).fold(0.0, f64::max) > 1e-5);
}

#[test]
fn bad_inputs_end_in_one_readable_line() {
    let no_md = archive("no-md.fmu", &[("binaries/linux64/x.so", b"")]);
    let fmi1 = archive(
        "fmi1.fmu",
        &[(
            "modelDescription.xml",
            br#"<fmiModelDescription fmiVersion="1.0" modelName="a" guid="g"/>"#,
        )],
    );
    let fmi3 = archive("fmi3.fmu", &[("modelDescription.xml", br#"<fmiModelDescription fmiVersion="3.0" modelName="a" instantiationToken="g"><CoSimulation modelIdentifier="a"/></fmiModelDescription>"#)]);
    let no_bin = archive("no-bin.fmu", &[("modelDescription.xml", br#"<fmiModelDescription fmiVersion="2.0" modelName="a" guid="g"><CoSimulation modelIdentifier="a"/></fmiModelDescription>"#)]);
    let me_only = archive("me.fmu", &[("modelDescription.xml", br#"<fmiModelDescription fmiVersion="2.0" modelName="a" guid="g"><ModelExchange modelIdentifier="a"/></fmiModelDescription>"#)]);
    let evil = archive(
        "evil.fmu",
        &[
            ("../evil.txt", b"x"),
            ("modelDescription.xml", b"<fmiModelDescription/>"),
        ],
    );
    let absolute = archive("absolute.fmu", &[("/tmp/evil.txt", b"x")]);
    let not_zip = tmp("not-a-zip.fmu");
    std::fs::write(&not_zip, "hello").unwrap();
    let bad_csv = tmp("bad.csv");
    std::fs::write(&bad_csv, "time,speed\n0,abc\n").unwrap();
    let fmu = fmu();
    for (args, expect) in [
        (vec!["inspect", "/no/such.fmu"], "/no/such.fmu: cannot open"),
        (vec!["inspect", p(&not_zip)], "not a zip archive"),
        (vec!["inspect", &no_md], "has no modelDescription.xml"),
        (vec!["inspect", &fmi1], "FMI 1.0 FMU"),
        (vec!["inspect", &fmi3], "FMI 3.0 FMU"),
        (
            vec!["inspect", &no_bin],
            "no binary for linux64 (binaries/linux64/a.so)",
        ),
        (
            vec!["inspect", &me_only],
            "no binary for linux64 (binaries/linux64/a.so)",
        ),
        (
            vec!["inspect", &evil],
            "refusing archive entry '../evil.txt'",
        ),
        (
            vec!["inspect", &absolute],
            "refusing archive entry '/tmp/evil.txt'",
        ),
        (
            vec!["simulate", &fmu, "--set", "spring.dd=1e-3"],
            "did you mean 'spring.d'",
        ),
        (
            vec!["simulate", &fmu, "--set", "spring.d=5e-3"],
            "spring.d = 5e-3 is out of range: valid is [0.0008, 0.002] m",
        ),
        (
            vec!["simulate", &fmu, "--set", "spring.material=brass"],
            "is not one of 1 (musicWire)",
        ),
        (
            vec!["simulate", &fmu, "--set", "sensor.ax=1"],
            "sensor.ax is an output",
        ),
        (
            vec![
                "simulate",
                &fmu,
                "--set",
                "crank.radius=0.05",
                "--stop",
                "0.01",
            ],
            "crank.rodLength = 0.04 m must exceed crank.radius = 0.05 m",
        ),
        (
            vec![
                "simulate",
                &fmu,
                "--input",
                &format!("crank.speed={}", p(&bad_csv)),
            ],
            "'abc' is not a finite number",
        ),
        (
            vec!["simulate", &fmu, "--stop", "1.0005"],
            "is not a whole number of steps",
        ),
        (
            vec!["sweep", &fmu, "--grid", "spring.d=1e-3:2e-3"],
            "expected NAME=LO:HI:N",
        ),
        (vec!["sweep", &fmu], "choose one of --grid"),
        (
            vec![
                "sweep",
                &fmu,
                "--grid",
                "spring.d=1e-3:2e-3:2",
                "--chunk",
                "2/2",
            ],
            "expected I/N with 0 <= I < N",
        ),
        (
            vec!["optimize", "--fix", "spring.q=1"],
            "not a design variable",
        ),
        (
            vec!["optimize", "--fix", "spring.material=brass"],
            "is not one of",
        ),
        (
            vec!["optimize", "--bound", "spring.d=1e-3"],
            "expected NAME=LO:HI",
        ),
        (
            vec!["optimize", "--bound", "spring.d=1e-3:9e-3"],
            "outside the valid range",
        ),
        (vec!["optimize", "--population", "2"], "--population 2"),
        (
            vec!["optimize", "--constraints", "sag,none"],
            "'none' stands alone",
        ),
    ] {
        let line = fails(&args);
        assert!(line.contains(expect), "{args:?}: {line}");
    }
    // Choices are clap value enums: a wrong one names the valid values.
    for (args, expect) in [
        (
            vec!["optimize", "--constraints", "comfort"],
            "invalid value 'comfort'",
        ),
        (
            vec!["optimize", "--objective", "cost"],
            "[possible values: eq17, force, weighted]",
        ),
    ] {
        let out = suspension(&args);
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expect), "{args:?}: {err}");
    }
    assert!(
        !Path::new("/tmp/evil.txt").exists()
            || std::fs::read_to_string("/tmp/evil.txt").unwrap() != "x"
    );
    // A model description that is not the one the library was built with.
    let wrong = common::fmu_with_guid(
        "wrong-guid-cli.fmu",
        "{99999999-2222-3333-4444-555555555555}",
    );
    let line = fails(&["simulate", p(&wrong), "--stop", "0.01"]);
    assert!(line.contains("does not match this FMU's"), "{line}");
}

fn sweep_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn sweep_is_in_input_order_whatever_the_thread_count_and_matches_the_library() {
    let fmu = fmu();
    let args = |threads: &'static str| {
        vec![
            "sweep".to_string(),
            fmu.clone(),
            "--set".into(),
            "spring.mode=design".into(),
            "--grid".into(),
            "spring.D=8e-3:20e-3:3".into(),
            "--grid".into(),
            "spring.material=1:4:4".into(),
            "--stop".into(),
            "0.2".into(),
            "--threads".into(),
            threads.into(),
        ]
    };
    let run = |threads| {
        let a = args(threads);
        ok(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let one = run("1");
    let two = run("2");
    assert_eq!(one, two);
    let rows = sweep_rows(&one);
    assert_eq!(
        rows[0][..4],
        ["index", "spring.D", "spring.material", "rms_x"].map(String::from)
    );
    assert_eq!(rows.len(), 1 + 12);
    for (k, row) in rows[1..].iter().enumerate() {
        assert_eq!(row[0], k.to_string());
    }
    // Design 7 = D 14 mm, chrome-vanadium: against the library's exact steady state
    // (0.2 s = 10 whole periods from the periodic start).
    let row = &rows[8];
    assert_eq!((row[1].as_str(), row[2].as_str()), ("0.014", "4"));
    let mut params = presets::load("paper").unwrap();
    params.set(Param::SpringMode, 1.0).unwrap();
    params.set(Param::SpringCoilDiameter, 0.014).unwrap();
    params.set(Param::SpringMaterial, 4.0).unwrap();
    let exact = steady_rms(&Compressor::new(&params).unwrap()).unwrap();
    let objective: f64 = row[6].parse().unwrap();
    assert!(
        (objective - exact.objective).abs() < 1e-6 * exact.objective,
        "{objective} {}",
        exact.objective
    );
    let force: f64 = row[7].parse().unwrap();
    assert!((force - exact.base_force[0]).abs() < 1e-6 * exact.base_force[0]);
}

#[test]
fn chunks_merge_into_the_whole_sweep() {
    let fmu = fmu();
    let base = [
        "sweep",
        fmu.as_str(),
        "--lhs",
        "7",
        "--seed",
        "42",
        "--range",
        "spring.K=3000:8000",
        "--range",
        "damping.beta=1e-3:3e-3",
        "--stop",
        "0.1",
    ];
    let whole = ok(&base);
    let mut parts = Vec::new();
    for i in 0..3 {
        let out = tmp(&format!("chunk-{i}.csv"));
        let chunk = format!("{i}/3");
        let mut args = base.to_vec();
        args.extend(["--chunk", chunk.as_str(), "-o", p(&out)]);
        ok(&args);
        parts.push(out);
    }
    let merged = tmp("merged.csv");
    let mut args = vec!["merge"];
    // Any order of the chunk files.
    args.extend(parts.iter().rev().map(|p| p.to_str().unwrap()));
    args.extend(["-o", p(&merged)]);
    ok(&args);
    // The merged chunks are the whole sweep, byte for byte.
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), whole);
    let line = fails(&["merge", p(&parts[0]), p(&parts[2])]);
    assert!(line.contains("missing chunks: 1/3"), "{line}");
    let line = fails(&[
        "merge",
        p(&parts[0]),
        p(&parts[0]),
        p(&parts[1]),
        p(&parts[2]),
    ]);
    assert!(line.contains("chunk 0/3 is given twice"), "{line}");
    // A chunk cut short: its trailer or a row lost.
    let text = std::fs::read_to_string(&parts[1]).unwrap();
    let cut = tmp("cut.csv");
    std::fs::write(&cut, &text[..text.rfind("# sweep=").unwrap()]).unwrap();
    let line = fails(&["merge", p(&parts[0]), p(&cut), p(&parts[2])]);
    assert!(line.contains("cut short"), "{line}");
    let mut lines: Vec<&str> = text.lines().collect();
    lines.remove(1);
    std::fs::write(&cut, lines.join("\n") + "\n").unwrap();
    let line = fails(&["merge", p(&parts[0]), p(&cut), p(&parts[2])]);
    assert!(
        line.contains("cut short: 1 rows for the 2 designs"),
        "{line}"
    );
    // A chunk of another sweep (another seed).
    let other = tmp("other.csv");
    let mut args: Vec<&str> = base
        .iter()
        .map(|a| if *a == "42" { "43" } else { a })
        .collect();
    args.extend(["--chunk", "1/3", "-o", p(&other)]);
    ok(&args);
    let line = fails(&["merge", p(&parts[0]), p(&other), p(&parts[2])]);
    assert!(line.contains("chunks of different sweeps"), "{line}");
    // A 1-based array: --chunk-base 1 makes task 1 the first chunk.
    let one_based = tmp("one-based.csv");
    let mut args = base.to_vec();
    args.extend(["--chunk", "1/3", "--chunk-base", "1", "-o", p(&one_based)]);
    ok(&args);
    assert_eq!(
        std::fs::read(&one_based).unwrap(),
        std::fs::read(&parts[0]).unwrap()
    );
    let mut args = base.to_vec();
    args.extend(["--chunk", "0/3", "--chunk-base", "1"]);
    assert!(fails(&args).contains("expected I/N with 1 <= I < N + 1"));
    // More chunks than designs: empty chunks are complete, not missing.
    let mut small = Vec::new();
    for i in 0..10 {
        let out = tmp(&format!("small-{i}.csv"));
        let chunk = format!("{i}/10");
        let mut args = base.to_vec();
        args.extend(["--chunk", chunk.as_str(), "-o", p(&out)]);
        ok(&args);
        small.push(out);
    }
    assert!(std::fs::read_to_string(&small[0])
        .unwrap()
        .contains("designs=0..0 complete"));
    let mut args = vec!["merge"];
    args.extend(small.iter().map(|p| p.to_str().unwrap()));
    assert_eq!(ok(&args), whole);
    let line = fails(&["merge", p(&small[0]), p(&small[1])]);
    assert!(line.contains("missing chunks: 2/10"), "{line}");
    assert_eq!(whole, ok(&base), "same seed, same designs");
}

#[test]
fn sweep_from_a_design_file_with_a_heat_map() {
    let designs = tmp("designs.csv");
    std::fs::write(&designs, "spring.K,spring.kLateral\n4000,2000\n6000,3000\n").unwrap();
    let text = ok(&[
        "sweep",
        &fmu(),
        "--set",
        "spring.mode=rates",
        "--designs",
        p(&designs),
        "--stop",
        "0.1",
    ]);
    assert_eq!(sweep_rows(&text).len(), 3);
    let heat = tmp("heat.png");
    ok(&[
        "sweep",
        &fmu(),
        "--grid",
        "spring.K=3000:6000:3",
        "--grid",
        "damping.beta=1e-3:2e-3:2",
        "--stop",
        "0.05",
        "--plot",
        p(&heat),
        "--metric",
        "force_rms_x",
    ]);
    assert_eq!(&std::fs::read(&heat).unwrap()[1..4], b"PNG");
}

#[test]
fn spectrum_labels_the_drive_and_modes_lists_six() {
    let csv = tmp("spectrum.csv");
    let text = ok(&[
        "spectrum",
        &fmu(),
        "--stop",
        "2",
        "--signals",
        "sensor.ay",
        "-o",
        p(&csv),
    ]);
    assert!(text.contains("50.0000 Hz"), "{text}");
    assert!(std::fs::read_to_string(&csv)
        .unwrap()
        .starts_with("frequency_hz,sensor.ay\n"));
    let modes = ok(&["modes"]);
    assert_eq!(
        modes
            .lines()
            .filter(|l| l.contains(" Hz") || l.trim_start().starts_with(char::is_numeric))
            .count(),
        6
    );
    assert!(modes.contains("4.301") && modes.contains("theta"));
}

#[test]
fn paper_reproduces_the_tables_and_writes_the_report() {
    let out = tmp("paper");
    // The refrigerator system from this test binary's FMUs.
    common::models();
    let system = tmp("paper-refrigerator.ssp");
    suspension_master::package::ssp::REFRIGERATOR
        .build(Path::new(env!("CARGO_TARGET_TMPDIR")), &system)
        .unwrap();
    let strong = tmp("paper-refrigerator-me.ssp");
    suspension_master::package::ssp::REFRIGERATOR_ME
        .build(Path::new(env!("CARGO_TARGET_TMPDIR")), &strong)
        .unwrap();
    let text = ok(&[
        "paper",
        "--fmu",
        &fmu(),
        "--out",
        p(&out),
        "--system",
        p(&system),
        "--strong-system",
        p(&strong),
    ]);
    let row = |label: &str| {
        text.lines()
            .find(|l| l.starts_with(label))
            .unwrap_or_else(|| panic!("{label}"))
            .to_string()
    };
    assert!(row("Table 2 first peak").contains("4.3000"));
    assert!(row("Table 6 initial rms.objective").contains("7.7669"));
    assert!(row("Table 3 K from Table 5's initial wire").contains("3853.4"));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("| Table 6 initial rms.x [m/s2] | 4.02 | 4.0199 |"));
    assert!(report.contains("mass-controlled"));
    for plot in [
        "table2-spectra.svg",
        "fig11-initial.svg",
        "fig11-optimum.svg",
        "system-cabinet.svg",
        "system-cabinet-spectrum.svg",
        "system-transients.svg",
    ] {
        assert!(out.join(plot).exists(), "{plot}");
    }
    // The system's steady cabinet force RMS is the exact coupled solution's
    // to the co-simulation error of Gauss-Seidel with extrapolation at 1 ms
    // (docs/cosim.md: 4.1 % in the worst phase; the report's window, 1 s to
    // switch-off, holds part of the start's transient), and strongly
    // coupled to the solver's tolerance (1e-6 with the printed digits).
    let line = report
        .lines()
        .find(|l| l.starts_with("| cabinet force RMS, steady phase"))
        .expect("the system section");
    let cells: Vec<f64> = line
        .trim_end_matches(" |")
        .split(" | ")
        .skip(1)
        .map(|cell| cell.parse().unwrap())
        .collect();
    let (reported, strongly_coupled) = (cells[0], cells[1]);
    let (time, rows) =
        suspension_master::cosim::study::reference(&presets::paper(), 6.0, 1e-3).unwrap();
    let steady: Vec<f64> = time
        .iter()
        .zip(&rows)
        .filter(|(t, _)| **t >= 1.0 - 1e-9 && **t < 6.0 - 1e-9)
        .map(|(_, r)| r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
        .collect();
    let exact = (steady.iter().sum::<f64>() / steady.len() as f64).sqrt();
    assert!(
        (reported - exact).abs() <= 0.05 * exact,
        "{reported} against {exact}"
    );
    assert!(
        (strongly_coupled - exact).abs() <= 1e-6 * exact,
        "{strongly_coupled} against {exact}"
    );
    assert!(report.contains("| observed order |"));
}
