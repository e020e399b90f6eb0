//! Master benchmark: `cargo bench --bench master`.
//!
//! Also, in the same run, the same 10 s designs distributed: a SLURM job
//! array of 2 tasks on a single-node cluster on this machine
//! (`tests/slurm/run`, which starts and stops it; 400 designs, submit to
//! merged file) and Dask with 2 workers (`python -m suspension_dask bench`,
//! 200 designs), both timed from outside like a user would see them.
//!
//! Prints sweep throughput (designs per second, 10 s of simulated time each
//! at a 1 kHz step) with 1 and 2 worker threads, and the master's overhead per
//! step over the bare FMU calls (`fmi2DoStep` + `fmi2GetReal` of the seven
//! metric signals through the `fmi` crate). Fixed costs (process start, FMU
//! extraction) are removed by timing two sweep sizes and taking the difference.

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use compressor_physics::blocks::compressor_suspension::CompressorSuspension;
use compressor_physics::blocks::Block;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use suspension_master::sweep::SIGNALS;

const STEPS_PER_DESIGN: usize = 10_000;

fn build_fmu() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-master.fmu");
    let status = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .args(["build-fmu", "--output"])
        .arg(&path)
        .output()
        .expect("suspension runs")
        .status;
    assert!(status.success(), "build-fmu failed");
    path
}

/// Wall time of a sweep of `designs` designs on `threads` threads (best of 3).
fn sweep_seconds(fmu: &PathBuf, designs: usize, threads: usize) -> f64 {
    let grid = format!("spring.K=3000:8000:{designs}");
    (0..3)
        .map(|_| {
            let start = Instant::now();
            let out = Command::new(env!("CARGO_BIN_EXE_suspension"))
                .arg("sweep")
                .arg(fmu)
                .args([
                    "--grid",
                    &grid,
                    "--stop",
                    "10",
                    "--threads",
                    &threads.to_string(),
                ])
                .output()
                .expect("suspension runs");
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// ns per bare doStep + getReal(7) cycle through the fmi crate.
fn bare_ns(fmu: &PathBuf) -> f64 {
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("the FMU opens");
    // The signals a sweep reads at every step.
    let vrs: Vec<u32> = SIGNALS
        .iter()
        .map(|n| {
            CompressorSuspension::interface()
                .value_reference(n)
                .unwrap()
        })
        .collect();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let mut inst = import.instantiate_cs("bench-bare", false, false).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        let mut values = [0.0; 7];
        let steps = 200_000;
        let start = Instant::now();
        for n in 0..steps {
            let (t, next) = (n as f64 * 1e-3, (n + 1) as f64 * 1e-3);
            inst.do_step(t, next - t, true).unwrap();
            inst.get_real(&vrs, &mut values).unwrap();
        }
        best = best.min(start.elapsed().as_secs_f64() / steps as f64);
        std::hint::black_box(values);
    }
    best * 1e9
}

fn main() {
    let fmu = build_fmu();
    let (small, large) = (20, 60);
    let mut per_step_one_thread = 0.0;
    for threads in [1, 2] {
        let extra = sweep_seconds(&fmu, large, threads) - sweep_seconds(&fmu, small, threads);
        let per_design = extra / (large - small) as f64;
        println!(
            "sweep, {threads} thread(s): {:8.1} designs/s (10 s at 1 kHz each; {:.2} ms per design)",
            1.0 / per_design,
            per_design * 1e3
        );
        if threads == 1 {
            per_step_one_thread = per_design / STEPS_PER_DESIGN as f64 * 1e9;
        }
    }
    let bare = bare_ns(&fmu);
    println!(
        "master overhead: {:6.1} ns per step over the bare FMU calls ({per_step_one_thread:.1} ns in a 1-thread sweep, {bare:.1} ns bare)",
        per_step_one_thread - bare
    );
    distributed(&fmu);
}

/// The SLURM and Dask figures, printed by the tools that measure them.
fn distributed(fmu: &std::path::Path) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let suspension = env!("CARGO_BIN_EXE_suspension");
    let runs: [(&str, Vec<String>, &str); 2] = [
        (
            "SLURM",
            vec![root.join("tests/slurm/run").display().to_string()],
            "submit to merged",
        ),
        (
            "Dask",
            vec![
                root.join(".venv/bin/python").display().to_string(),
                "-m".to_string(),
                "suspension_dask".to_string(),
                "bench".to_string(),
                fmu.display().to_string(),
                "200".to_string(),
                "2".to_string(),
            ],
            "dask sweep:",
        ),
    ];
    for (label, command, marker) in runs {
        let out = Command::new(&command[0])
            .args(&command[1..])
            .env("FMU", fmu)
            .env("SUSPENSION", suspension)
            .env("SLURM_TEST_DESIGNS", "400")
            .output();
        match out {
            Ok(out) if out.status.success() => {
                let text = String::from_utf8_lossy(&out.stdout);
                match text.lines().find(|l| l.contains(marker)) {
                    Some(line) => println!("{label}: {}", line.trim()),
                    None => println!("{label}: no figure in its output"),
                }
            }
            Ok(out) => println!(
                "{label}: not measured ({}): {}",
                out.status,
                String::from_utf8_lossy(&out.stderr)
                    .lines()
                    .last()
                    .unwrap_or("")
            ),
            Err(e) => println!("{label}: not measured: {e} (run scripts/setup)"),
        }
    }
}
