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

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use suspension_master::cosim::study::Scheme;
use suspension_master::cosim::{
    CoSimulation, CosimOptions, SeriesObserver, SspPackage, DEFAULT_TOLERANCE,
};
use suspension_master::package::ssp::REFRIGERATOR;

const STOP: f64 = 7.5;
const H: f64 = 1e-3;

fn build_package() -> PathBuf {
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
    let path = dir.join("refrigerator.ssp");
    REFRIGERATOR.build(&dir, &path).expect("the package builds");
    path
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

fn main() {
    let path = build_package();
    let package = SspPackage::open(&path).unwrap();
    println!(
        "refrigerator system, 3 FMUs, 1 ms step, {STOP} s: ns per communication step (best of 3)"
    );
    for scheme in Scheme::ALL {
        println!(
            "  Rust master, {:30} {:8.0}",
            scheme.name(),
            rust_ns_per_step(&package, scheme)
        );
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/cosim_engines.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(&path)
        .output()
        .expect("the project's .venv exists (scripts/setup)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        if let Some((engine, ns)) = line.split_once(' ') {
            let name = match engine {
                "libcosim" => "libcosim 0.11 (libcosimpy), fixed step (Jacobi)",
                _ => "FMPy simulate_ssp (Jacobi)",
            };
            println!("  {name:43} {ns:>8}");
        }
    }
}
