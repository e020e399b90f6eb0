//! `suspension report` end to end, through the built binary.

use std::process::{Command, Output};

fn suspension(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(args)
        .output()
        .expect("the suspension binary runs")
}

fn stderr_line(output: &Output) -> String {
    let text = String::from_utf8_lossy(&output.stderr).to_string();
    assert_eq!(text.lines().count(), 1, "one error line, got: {text}");
    text
}

#[test]
fn json_report_has_the_documented_fields() {
    let out = suspension(&["report", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes: Vec<f64> = v["modes_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_f64().unwrap())
        .collect();
    assert_eq!(modes.len(), 6);
    assert!(
        modes.windows(2).all(|w| w[0] <= w[1]),
        "ascending: {modes:?}"
    );
    assert_eq!(v["mode_labels"].as_array().unwrap().len(), 6);
    assert_eq!(format!("{:.2}", v["rms"]["x"].as_f64().unwrap()), "4.02");
    assert_eq!(format!("{:.2}", v["rms"]["y"].as_f64().unwrap()), "6.42");
    assert_eq!(format!("{:.2}", v["rms"]["z"].as_f64().unwrap()), "1.72");
    assert_eq!(format!("{:.2}", v["objective"].as_f64().unwrap()), "7.77");
    for axis in ["x", "y", "z"] {
        assert!(v["transmitted_force_rms"][axis].as_f64().unwrap() >= 0.0);
    }
    assert_eq!(v["spring"]["K"].as_f64().unwrap(), 4838.0);
    assert!((v["spring"]["kLateral"].as_f64().unwrap() - 2202.1).abs() < 0.05);
    assert!((v["spring"]["hs"].as_f64().unwrap() - 0.033).abs() < 1e-12);
}

#[test]
fn set_changes_the_design_and_shows_its_spring() {
    let out = suspension(&[
        "report",
        "--json",
        "--preset",
        "paper-design",
        "--set",
        "spring.d=1.8e-3",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // 79.3 GPa * 1.8^4 / (8 * 13.9^3 * 8) mm: 4843.3 N/m.
    assert!((v["spring"]["K"].as_f64().unwrap() - 4843.3).abs() < 0.05);
    assert!(v["spring"]["L0"].as_f64().unwrap() > 0.0);
    assert!(v["spring"]["safetyFactor"].as_f64().unwrap() > 0.0);
}

#[test]
fn bad_input_is_one_line_and_a_failure() {
    for (args, expect) in [
        (
            vec!["report", "--set", "spring.dd=1"],
            "did you mean 'spring.d'",
        ),
        (
            vec!["report", "--set", "body.mass=-2"],
            "body.mass = -2 is out of range",
        ),
        (
            vec!["report", "--set", "body.mass=heavy"],
            "body.mass = 'heavy' is not a number",
        ),
        (
            vec!["report", "--set", "spring.material=brass"],
            "chromeSilicon",
        ),
        (vec!["report", "--set", "body.mass"], "expected NAME=VALUE"),
        (vec!["report", "--set", "spring.d=1.8e-3"], "not used with"),
        (vec!["report", "--preset", "nope"], "not a built-in preset"),
        (vec!["report", "--run-up", "0"], "--run-up"),
        (
            vec!["report", "--system", "coupled", "--run-up", "2"],
            "--run-up applies to --system compressor only",
        ),
        (
            vec!["report", "--system", "coupled", "--set", "grommet.kz=0"],
            "grommet.kz = 0 is out of range",
        ),
        (
            vec!["modes", "--system", "coupled", "--set", "shell.Ixy=1"],
            "shell.Ixy",
        ),
        (
            vec!["report", "--set", "grommet.kz=2e5"],
            "--set grommet.kz: not used with --system compressor",
        ),
        (
            vec!["modes", "--set", "shell.mass=4"],
            "--set shell.mass: not used with --system compressor",
        ),
    ] {
        let out = suspension(&args);
        assert!(!out.status.success(), "{args:?} must fail");
        let line = stderr_line(&out);
        assert!(line.contains(expect), "{args:?}: {line}");
    }
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = suspension(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn compressor_is_the_default_system() {
    for command in ["report", "modes"] {
        let default = suspension(&[command]);
        let explicit = suspension(&[command, "--system", "compressor"]);
        assert!(default.status.success() && explicit.status.success());
        assert_eq!(default.stdout, explicit.stdout, "{command}");
        assert!(!String::from_utf8_lossy(&default.stdout).contains("grommet"));
    }
    // The rigid-shell report lists only the parameters the compressor reads.
    let v = json(&["report", "--json"]);
    assert!(v["parameters"].get("body.mass").is_some());
    assert!(v["parameters"].get("shell.mass").is_none());
}

#[test]
fn coupled_report_shows_the_twelve_modes_and_the_cabinet_force() {
    use compressor_physics::model::{presets, Coupled, CoupledSteady};
    let v = json(&["report", "--system", "coupled", "--json"]);
    assert_eq!(v["system"], "coupled");
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 12);
    let frequencies: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(
        frequencies.windows(2).all(|w| w[0] <= w[1]),
        "{frequencies:?}"
    );
    // At the paper values the bodies barely mix: six compressor modes, then six shell modes.
    for (k, m) in modes.iter().enumerate() {
        let body = if k < 6 { "compressor " } else { "shell " };
        assert!(m["label"].as_str().unwrap().starts_with(body), "{m}");
        let shares = m["compressor_share"].as_f64().unwrap() + m["shell_share"].as_f64().unwrap();
        assert!((shares - 1.0).abs() < 1e-12, "{m}");
    }
    // The numbers are the library's coupled harmonic balance: printed in the
    // shortest round-trip form, read back by serde_json's fast parser to 1 ulp.
    let coupled = Coupled::new(&presets::paper()).unwrap();
    let steady = CoupledSteady::solve(&coupled, coupled.omega()).unwrap();
    let rms = steady.rms;
    let same = |printed: &serde_json::Value, computed: f64| {
        let printed = printed.as_f64().unwrap();
        assert!(
            (printed - computed).abs() <= 2.0 * f64::EPSILON * computed.abs(),
            "{printed} vs {computed}"
        );
    };
    for (j, axis) in ["x", "y", "z"].iter().enumerate() {
        same(&v["cabinet_force_rms"][axis], rms.cabinet_force[j]);
        same(&v["cabinet_moment_rms"][axis], rms.cabinet_moment[j]);
        same(&v["rms"][axis], rms.sensor[j]);
        same(&v["shell_sensor_rms"][axis], rms.shell_sensor[j]);
    }
    // The cabinet RMS follows from the printed harmonics: sqrt(sum |A_h|^2 / 2)
    // (a few roundings of sums of two squares: 1e-14 relative).
    let harmonics = v["cabinet_harmonics"].as_array().unwrap();
    assert_eq!(harmonics.len(), 2);
    let mut square = [0.0; 3];
    for h in harmonics {
        for (j, s) in square.iter_mut().enumerate() {
            let [re, im] = numbers(&h["components"][j])[..] else {
                panic!("{h}")
            };
            *s += (re * re + im * im) / 2.0;
        }
    }
    let total = v["cabinet_force_total_rms"].as_f64().unwrap();
    assert!(total > 0.0);
    assert!((square.iter().sum::<f64>().sqrt() - total).abs() < 1e-14 * total);
    for (j, axis) in ["x", "y", "z"].iter().enumerate() {
        let printed = v["cabinet_force_rms"][axis].as_f64().unwrap();
        assert!(
            (square[j].sqrt() - printed).abs() <= 1e-14 * total,
            "{axis}"
        );
    }
    assert!(v["parameters"]["grommet.kz"].as_f64().unwrap() == 1.5e5);
    // The text report shows the same figures.
    let out = suspension(&["report", "--system", "coupled"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains(&format!("total (rms.cabinet.F) {total:.4} N")),
        "{text}"
    );
    assert!(
        text.contains("shell Z") && text.contains("compressor theta"),
        "{text}"
    );
}

#[test]
fn coupled_modes_list_twelve_labelled_rows() {
    let out = suspension(&["modes", "--system", "coupled"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with(char::is_numeric))
        .collect();
    assert_eq!(rows.len(), 12, "{text}");
    assert_eq!(
        rows.iter().filter(|l| l.contains(" shell ")).count(),
        6,
        "{text}"
    );
    let v = json(&["modes", "--system", "coupled", "--json"]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 12);
    for row in rows {
        let share: f64 = numbers(&row["energy_share"]).iter().sum();
        assert!((share - 1.0).abs() < 1e-12, "{row}");
    }
}
