//! Co-simulation benchmark: `cargo bench --bench cosim`.
//!
//! ns per communication step of the refrigerator system (drive, compressor,
//! shell; `systems/refrigerator.ssp` built from this build's FMUs) at 1 ms
//! over 7.5 s: the Rust master (Jacobi and Gauss–Seidel, without and with
//! input extrapolation), and in the same run libcosim (its fixed-step
//! algorithm: Jacobi, no input derivatives) and FMPy's `simulate_ssp`
//! (Jacobi) through `master/benches/cosim_engines.py` in the project's
//! `.venv` (`scripts/setup` installs it). Best of 3 each; nothing recorded.
//! The Rust figure includes instantiation-free initialisation; libcosim's
//! and FMPy's time the run only (libcosim) or the whole call (FMPy: it
//! loads the FMUs inside).
//!
//! The strongly coupled package (`systems/refrigerator-me.ssp`, every
//! component Model Exchange, one ODE at a relative tolerance of 1e-10) runs
//! in the Rust master and, when `OMSIMULATOR_PYTHON` names a Python with
//! OMSimulator's package (built from source; CI has none), in OMSimulator:
//! its co-simulation at the fixed step and its strongly coupled system
//! (CVODE at 1e-10, at most 1 ms a step). Each line also gives the wall
//! time per simulated second.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use suspension_master::cosim::study::Scheme;
use suspension_master::cosim::{
    CoSimulation, CosimOptions, SeriesObserver, SspPackage, DEFAULT_TOLERANCE,
};
use suspension_master::package::ssp::{SystemLayout, REFRIGERATOR, REFRIGERATOR_ME};

const STOP: f64 = 7.5;
const H: f64 = 1e-3;

fn build_packages() -> (PathBuf, PathBuf) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-cosim");
    std::fs::create_dir_all(&dir).unwrap();
    for c in REFRIGERATOR.components {
        let status = Command::new(env!("CARGO_BIN_EXE_suspension"))
            .args(["build-fmu", "--model", c.model, "--output"])
            .arg(dir.join(format!("{}.fmu", c.model)))
            .output()
            .expect("suspension runs")
            .status;
        assert!(status.success(), "build-fmu {} failed", c.model);
    }
    let build = |layout: SystemLayout| {
        let path = dir.join(format!("{}.ssp", layout.name));
        layout.build(&dir, &path).expect("the package builds");
        path
    };
    (build(REFRIGERATOR), build(REFRIGERATOR_ME))
}

/// One line of the table: ns per step and ms per simulated second.
fn report(name: &str, ns_per_step: f64) {
    let ms_per_second = ns_per_step * (1.0 / H) * 1e-6;
    println!("  {name:48} {ns_per_step:10.0} {ms_per_second:10.1}");
}

fn rust_ns_per_step(package: &SspPackage, scheme: Scheme) -> f64 {
    let options = CosimOptions {
        start: 0.0,
        stop: STOP,
        step: H,
        algorithm: scheme.algorithm,
        extrapolate: scheme.extrapolate,
        record: Vec::new(),
        tolerance: DEFAULT_TOLERANCE,
    };
    (0..3)
        .map(|_| {
            let mut master = CoSimulation::new(package).unwrap();
            let start = Instant::now();
            master
                .run(&options, &mut SeriesObserver::default())
                .unwrap();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
        / (STOP / H).round()
        * 1e9
}

fn python() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python")
}

/// Runs `cosim_engines.py` with `python` and `args`; its `engine ns` lines.
fn engines(python: &Path, args: &[&Path]) -> Vec<(String, f64)> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/cosim_engines.py");
    let out = Command::new(python)
        .arg(&script)
        .args(args)
        .output()
        .expect("the engine's Python runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| {
            let (engine, ns) = line.split_once(' ')?;
            Some((engine.to_string(), ns.parse().ok()?))
        })
        .collect()
}

fn main() {
    let (path, strong_path) = build_packages();
    let package = SspPackage::open(&path).unwrap();
    let strong = SspPackage::open(&strong_path).unwrap();
    println!(
        "refrigerator system, 3 FMUs, 1 ms step, {STOP} s (best of 3): \
         ns per communication step, ms per simulated second"
    );
    for scheme in Scheme::ALL {
        report(
            &format!("Rust master, {}", scheme.name()),
            rust_ns_per_step(&package, scheme),
        );
    }
    report(
        "Rust master, strongly coupled (BDF, 1e-10)",
        rust_ns_per_step(&strong, Scheme::ALL[2]),
    );
    let mut lines = engines(&python(), &[&path]);
    match std::env::var_os("OMSIMULATOR_PYTHON") {
        Some(oms) => lines.extend(engines(
            Path::new(&oms),
            &[Path::new("--omsimulator"), &path, &strong_path],
        )),
        None => println!("  (OMSimulator: set OMSIMULATOR_PYTHON to a Python with its package)"),
    }
    for (engine, ns) in lines {
        let name = match engine.as_str() {
            "libcosim" => "libcosim 0.11 (libcosimpy), fixed step (Jacobi)",
            "fmpy" => "FMPy simulate_ssp (Jacobi)",
            "omsimulator-cs" => "OMSimulator 3.0, co-simulation (fixed step)",
            _ => "OMSimulator 3.0, strongly coupled (CVODE, 1e-10)",
        };
        report(name, ns);
    }
}
