//! The master against hostile and careless input: bounded memory on any run
//! length and any number of designs, archives that cannot flood the disk,
//! no input overwritten, every number and selection checked, one-line errors,
//! and plots whose content is what was asked for.

mod cli;
#[path = "../../tests/common/mod.rs"]
mod common;

use cli::{fails, suspension, tmp};

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use suspension_master::importer::ArchiveLimits;
use suspension_master::Fmu;

fn fmu() -> String {
    common::fmu().to_str().unwrap().to_string()
}

/// The peak resident memory [KiB] of a command left running for `seconds`, then stopped.
fn peak_memory_kib(args: &[&str], seconds: u64) -> u64 {
    let mut child = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let status = format!("/proc/{}/status", child.id());
    let started = Instant::now();
    let mut peak = 0;
    while started.elapsed() < Duration::from_secs(seconds) {
        let text = std::fs::read_to_string(&status).unwrap_or_default();
        if let Some(line) = text.lines().find(|l| l.starts_with("VmHWM:")) {
            peak = line
                .split_whitespace()
                .nth(1)
                .and_then(|k| k.parse().ok())
                .unwrap_or(peak);
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    let still_running = child.try_wait().unwrap().is_none();
    child.kill().ok();
    child.wait().ok();
    assert!(
        still_running,
        "{args:?} ended early: the test measures a long run"
    );
    peak
}

#[test]
fn memory_stays_bounded_for_any_run_length_and_any_number_of_designs() {
    let fmu = fmu();
    // 1e9 steps and 1e7 designs: far more than a few seconds hold.
    let long_run = peak_memory_kib(&["simulate", &fmu, "--stop", "1e6", "-o", "/dev/null"], 4);
    let many_designs = peak_memory_kib(
        &[
            "sweep",
            &fmu,
            "--lhs",
            "10000000",
            "--range",
            "spring.K=3000:8000",
            "--stop",
            "0.01",
            "-o",
            "/dev/null",
        ],
        4,
    );
    for (what, kib) in [("simulate", long_run), ("sweep", many_designs)] {
        assert!(kib > 0 && kib < 100 * 1024, "{what}: {kib} KiB");
    }
}

fn zip_with(name: &str, build: impl FnOnce(&mut zip::ZipWriter<std::fs::File>)) -> PathBuf {
    let path = tmp(name);
    let mut writer = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    build(&mut writer);
    writer.finish().unwrap();
    path
}

fn description() -> &'static str {
    compressor_suspension::export::MODELS[0].description
}

#[test]
fn archives_are_checked_in_size_links_and_ratio_before_anything_is_written() {
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let link = zip_with("symlink.fmu", |w| {
        w.start_file("modelDescription.xml", options).unwrap();
        w.write_all(description().as_bytes()).unwrap();
        w.add_symlink("resources/passwd", "/etc/passwd", options)
            .unwrap();
    });
    let line = fails(&["inspect", link.to_str().unwrap()]);
    assert!(
        line.contains("'resources/passwd': it is a symbolic link"),
        "{line}"
    );

    // 64 MiB of zeros compress about 1000:1.
    let bomb = zip_with("bomb.fmu", |w| {
        w.start_file("modelDescription.xml", options).unwrap();
        w.write_all(description().as_bytes()).unwrap();
        w.start_file("resources/zeros.bin", options).unwrap();
        let block = vec![0u8; 1 << 20];
        for _ in 0..64 {
            w.write_all(&block).unwrap();
        }
    });
    let line = fails(&["inspect", bomb.to_str().unwrap()]);
    assert!(line.contains("compressed") && line.contains(":1"), "{line}");

    // Sizes and totals by the library's limits.
    let small = ArchiveLimits {
        description: 1 << 20,
        entry: 1 << 10,
        total: 1 << 30,
        ratio: 1_000_000,
    };
    let err = Fmu::open_with(common::fmu(), small)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("more than the limit of 1024"), "{err}");
    let tiny_total = ArchiveLimits {
        total: 1 << 10,
        entry: 1 << 30,
        ..small
    };
    let err = Fmu::open_with(common::fmu(), tiny_total)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("unpacks to more than the limit"), "{err}");
    let tiny_description = ArchiveLimits {
        description: 100,
        ..ArchiveLimits::default()
    };
    let err = Fmu::open_with(common::fmu(), tiny_description)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("modelDescription.xml"), "{err}");
    // The real FMU passes the defaults.
    assert!(Fmu::open(common::fmu()).is_ok());
}

fn bytes(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap()
}

#[test]
fn no_command_writes_over_a_file_it_reads() {
    let fmu = fmu();
    let copy = tmp("mine.fmu");
    std::fs::copy(&fmu, &copy).unwrap();
    let copy_text = copy.to_str().unwrap();
    let before = bytes(&copy);
    let line = fails(&["simulate", copy_text, "--stop", "0.01", "-o", copy_text]);
    assert!(line.contains("would overwrite an input"), "{line}");
    let line = fails(&[
        "sweep",
        copy_text,
        "--grid",
        "spring.K=3000:4000:2",
        "--stop",
        "0.01",
        "-o",
        copy_text,
    ]);
    assert!(line.contains("would overwrite an input"), "{line}");
    assert_eq!(bytes(&copy), before);

    // `paper --fmu FILE` reads FILE; a file that is not this FMU is refused, not replaced.
    let other = tmp("not-this.fmu");
    std::fs::write(&other, b"someone's file").unwrap();
    let line = fails(&[
        "paper",
        "--fmu",
        other.to_str().unwrap(),
        "--out",
        tmp("paper-out").to_str().unwrap(),
    ]);
    assert!(line.contains("is not this version's FMU"), "{line}");
    assert_eq!(bytes(&other), b"someone's file");

    let part = tmp("part.csv");
    cli::sweep_chunk(&fmu, &part);
    let before = bytes(&part);
    let line = fails(&[
        "merge",
        part.to_str().unwrap(),
        "-o",
        part.to_str().unwrap(),
    ]);
    assert!(line.contains("would overwrite an input"), "{line}");
    assert_eq!(bytes(&part), before);

    let library = suspension_master::package::default_library().unwrap();
    let line = fails(&[
        "build-fmu",
        "--library",
        library.to_str().unwrap(),
        "-o",
        library.to_str().unwrap(),
    ]);
    assert!(line.contains("would overwrite an input"), "{line}");
}

#[test]
fn numbers_and_selections_are_checked() {
    let fmu = fmu();
    let random = tmp("random.so");
    std::fs::write(
        &random,
        (0..5000u32)
            .map(|i| (i * 7919 % 251) as u8)
            .collect::<Vec<_>>(),
    )
    .unwrap();
    for (args, expect) in [
        (
            vec![
                "sweep",
                &fmu,
                "--grid",
                "spring.K=3000:4000:2",
                "--from",
                "NaN",
            ],
            "--from NaN",
        ),
        (
            vec![
                "sweep",
                &fmu,
                "--grid",
                "spring.K=3000:4000:2",
                "--threads",
                "0",
            ],
            "--threads 0",
        ),
        (
            vec!["simulate", &fmu, "--outputs", ""],
            "name at least one output",
        ),
        (
            vec!["simulate", &fmu, "--outputs", " , "],
            "name at least one output",
        ),
        (
            vec!["spectrum", &fmu, "--signals", ""],
            "name at least one output",
        ),
        (vec!["simulate", &fmu, "--step", "NaN"], "need finite times"),
        (vec!["simulate", &fmu, "--stop", "inf"], "need finite times"),
        (
            vec![
                "build-fmu",
                "--library",
                random.to_str().unwrap(),
                "-o",
                tmp("r.fmu").to_str().unwrap(),
            ],
            "not an ELF file",
        ),
        (
            vec![
                "build-fmu",
                "--library",
                "/bin/true",
                "-o",
                tmp("t.fmu").to_str().unwrap(),
            ],
            "cannot be loaded",
        ),
    ] {
        let line = fails(&args);
        assert!(line.contains(expect), "{args:?}: {line}");
    }
    assert!(!tmp("r.fmu").exists());
}

#[test]
fn file_errors_are_one_line_naming_the_file_line_and_column() {
    let preset = tmp("bad-preset.toml");
    std::fs::write(
        &preset,
        "[parameters]\n\"body.mass\" = 5.0\n\"spring.d\" = = 3\n",
    )
    .unwrap();
    let line = fails(&["report", "--preset", preset.to_str().unwrap()]);
    assert!(
        line.contains(preset.to_str().unwrap()) && line.contains("line 3 column"),
        "{line}"
    );
    // Argument syntax keeps clap's usage hint, as the help says.
    let out = suspension(&["simulate"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("Usage:"));
    let help = String::from_utf8(suspension(&["--help"]).stdout).unwrap();
    assert!(help.contains("usage hint"), "{help}");
}

/// Text elements and the lengths of the drawn polylines of an SVG.
fn svg_content(path: &Path) -> (Vec<String>, Vec<usize>) {
    let svg = std::fs::read_to_string(path).unwrap();
    let texts = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect();
    let lines = svg
        .split("points=\"")
        .skip(1)
        .filter_map(|p| Some(p[..p.find('"')?].split_whitespace().count()))
        .collect();
    (texts, lines)
}

#[test]
fn plots_show_the_series_axes_and_range_asked_for() {
    let plot = tmp("content.svg");
    let out = suspension(&[
        "simulate",
        &fmu(),
        "--stop",
        "0.2",
        "--outputs",
        "sensor.ax,base.Fx",
        "-o",
        tmp("content.csv").to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (texts, lines) = svg_content(&plot);
    // One panel per output, each with its title, unit label and time axis.
    for label in [
        "sensor.ax",
        "sensor.ax [m/s2]",
        "base.Fx",
        "base.Fx [N]",
        "time [s]",
    ] {
        assert!(
            texts.iter().any(|t| t == label),
            "{label} missing in {texts:?}"
        );
    }
    // Two data series of 201 points (0 to 0.2 s at 1 ms); the rest are grid lines.
    let series: Vec<usize> = lines.iter().copied().filter(|n| *n > 2).collect();
    assert_eq!(series, [201, 201]);
    // The time axis spans the run.
    let ticks: Vec<f64> = texts.iter().filter_map(|t| t.parse().ok()).collect();
    assert!(ticks.contains(&0.0) && ticks.contains(&0.2), "{ticks:?}");
    // A long run is thinned to at most 20000 points a series, evenly.
    let long = tmp("long.svg");
    let out = suspension(&[
        "simulate",
        &fmu(),
        "--stop",
        "60",
        "--outputs",
        "sensor.ax",
        "-o",
        "/dev/null",
        "--plot",
        long.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let (_, lines) = svg_content(&long);
    let longest = lines.iter().copied().max().unwrap();
    assert!((15_000..=20_000).contains(&longest), "{longest} points");
}
