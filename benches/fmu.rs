//! FMU benchmark: `cargo bench --bench fmu`.
//!
//! Prints ns per `fmi2DoStep` + `fmi2GetReal` (the three sensor accelerations)
//! cycle at a 1 kHz communication step, in one run:
//!
//! * through the `fmi` crate, for this build's FMU and for the FMU of commit
//!   012cb18 (before the generic FMI layer: "today's figure"), measured
//!   alternately in the same process;
//! * the same cycle in-process without the C ABI (the generic layer and the
//!   binding), and the library's own step + outputs (the physics), so the
//!   figures above split into importer, layer and physics;
//! * through FMPy (the pinned one in `.venv`, made by `scripts/setup`).
//!
//! The 012cb18 FMU is built once from `git archive 012cb18` into
//! `target/fmu-baseline-012cb18/` (its own cargo target directory, offline,
//! with the locked dependencies) and packaged with that commit's committed
//! model description; later runs reuse it. Delete the folder to rebuild it.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use compressor_suspension::fmi2::instance::{Fmu, Instance, LogSink};
use compressor_suspension::fmi2::models::compressor::Compressor;
use compressor_suspension::fmi2::table::CallKind;
use compressor_suspension::fmi2::variables::value_reference;
use compressor_suspension::model::{Integrator, Model, Parameters, State};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};

const STEPS: usize = 1_000_000;
const H: f64 = 1e-3;
/// The commit before the generic FMI layer.
const BASELINE: &str = "012cb18";

fn build_fmu() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench.fmu");
    let library =
        suspension_master::package::default_library().expect("cargo built the FMU library");
    suspension_master::package::build_fmu(&library, &path).expect("the FMU packages");
    path
}

fn run(command: &mut Command, what: &str) -> Result<(), String> {
    let out = command
        .output()
        .map_err(|e| format!("cannot run {what}: {e}"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{what} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// The CompressorSuspension FMU of commit [`BASELINE`], built once.
fn baseline_fmu() -> Result<PathBuf, String> {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .ok_or("no target directory")?;
    let dir = target.join(format!("fmu-baseline-{BASELINE}"));
    let source = dir.join("src");
    let library = dir.join("target/release/libcompressor_suspension.so");
    if !library.is_file() {
        eprintln!("building the {BASELINE} FMU once into {}", dir.display());
        std::fs::create_dir_all(&source).map_err(|e| e.to_string())?;
        let script = format!(
            "git -C '{}' archive {BASELINE} | tar -x -C '{}'",
            env!("CARGO_MANIFEST_DIR"),
            source.display()
        );
        run(Command::new("sh").args(["-c", &script]), "git archive")?;
        run(
            Command::new(env!("CARGO"))
                .args(["build", "--release", "--offline", "--locked", "--lib"])
                .args(["-p", "compressor-suspension"])
                .current_dir(&source)
                .env("CARGO_TARGET_DIR", dir.join("target")),
            "cargo build of the baseline",
        )?;
    }
    let description = std::fs::read_to_string(source.join("modelDescription/modelDescription.xml"))
        .map_err(|e| format!("the {BASELINE} model description: {e}"))?;
    let binary = std::fs::read(&library).map_err(|e| e.to_string())?;
    let bytes = suspension_master::package::archive_parts(
        "CompressorSuspension",
        &description,
        &binary,
        None,
    )
    .map_err(|e| e.to_string())?;
    let path = dir.join("CompressorSuspension.fmu");
    std::fs::write(&path, bytes).map_err(|e| e.to_string())?;
    Ok(path)
}

fn sensor_references() -> Vec<u32> {
    ["sensor.ax", "sensor.ay", "sensor.az"]
        .iter()
        .map(|n| value_reference(n).unwrap())
        .collect()
}

/// ns per doStep + getReal(3) through the `fmi` crate, one timing of `STEPS`.
fn through_fmi_crate(import: &Fmi2Import) -> f64 {
    let vrs = sensor_references();
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut values = [0.0; 3];
    let start = Instant::now();
    for n in 0..STEPS {
        inst.do_step(n as f64 * H, H, true).unwrap();
        inst.get_real(&vrs, &mut values).unwrap();
    }
    black_box(values);
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

/// ns per cycle of the generic layer and the binding called in-process.
fn in_process() -> f64 {
    let vrs = sensor_references();
    let log: LogSink = Box::new(|_, _, _| {});
    let mut inst: Box<dyn Fmu> = Box::new(Instance::<Compressor>::new("bench", log, false));
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut values = [0.0; 3];
    let start = Instant::now();
    for n in 0..STEPS {
        inst.do_step(n as f64 * H, H).unwrap();
        inst.get("fmi2GetReal", CallKind::Real, &vrs, &mut values)
            .unwrap();
    }
    black_box(values);
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

/// ns per step of the library's own calls, without the FMI layer: the state
/// update alone, with the outputs, and with the exact RMS integral and the
/// outputs (what the binding's step calls).
fn library_step() -> [f64; 3] {
    let model = Model::new(&Parameters::default()).unwrap();
    let omega = model.omega;
    let mut integrator = Integrator::new(&model).unwrap();
    let mut state = State::periodic(&model, omega, 0.0).unwrap();
    let start = Instant::now();
    for _ in 0..STEPS {
        integrator
            .step(black_box(&mut state), H, omega, 0.0)
            .unwrap();
    }
    let update = start.elapsed().as_secs_f64() / STEPS as f64 * 1e9;
    let start = Instant::now();
    for _ in 0..STEPS {
        integrator
            .step(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integrator.outputs(&state, omega, 0.0));
    }
    let plain = start.elapsed().as_secs_f64() / STEPS as f64 * 1e9;
    let start = Instant::now();
    for _ in 0..STEPS {
        let integral = integrator
            .step_with_square_integral(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integral);
        black_box(integrator.outputs(&state, omega, 0.0));
    }
    let with_integral = start.elapsed().as_secs_f64() / STEPS as f64 * 1e9;
    [update, plain, with_integral]
}

const FMPY: &str = r#"
import sys, time
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
fmu, steps = sys.argv[1], int(sys.argv[2])
md = read_model_description(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
refs = [vr["sensor.ax"], vr["sensor.ay"], vr["sensor.az"]]
slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
slave.instantiate()
slave.setupExperiment(startTime=0.0)
slave.enterInitializationMode(); slave.exitInitializationMode()
h = 1e-3
start = time.perf_counter()
for n in range(steps):
    slave.doStep(n * h, h)
    slave.getReal(refs)
print((time.perf_counter() - start) / steps * 1e9)
slave.terminate(); slave.freeInstance()
"#;

fn through_fmpy(fmu: &Path) -> Result<f64, String> {
    let python = concat!(env!("CARGO_MANIFEST_DIR"), "/.venv/bin/python");
    let out = Command::new(python)
        .args(["-c", FMPY])
        .arg(fmu)
        .arg("100000")
        .output()
        .map_err(|e| format!("cannot run {python} (run scripts/setup): {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).to_string());
    }
    String::from_utf8_lossy(&out.stdout)
        .trim()
        .parse()
        .map_err(|e| format!("unexpected FMPy output: {e}"))
}

fn main() {
    let fmu = build_fmu();
    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("the FMU opens");
    let baseline = baseline_fmu();
    let old_import: Option<Fmi2Import> = match &baseline {
        Ok(path) => Some(fmi::import::from_path(path).expect("the baseline FMU opens")),
        Err(e) => {
            println!("{BASELINE}:   not measured: {e}");
            None
        }
    };
    // Alternate the two FMUs so that both see the same machine load; best of 3.
    let (mut new, mut old) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        new = new.min(through_fmi_crate(&import));
        if let Some(old_import) = &old_import {
            old = old.min(through_fmi_crate(old_import));
        }
    }
    if old_import.is_some() {
        println!(
            "fmi crate, {BASELINE} FMU:  {old:7.1} ns per doStep + getReal(3) at a 1 kHz step ({STEPS} steps, best of 3)"
        );
    }
    println!(
        "fmi crate, this FMU:    {new:7.1} ns per doStep + getReal(3) at a 1 kHz step ({STEPS} steps, best of 3; target <= 100)"
    );
    let layer = (0..3).map(|_| in_process()).fold(f64::INFINITY, f64::min);
    println!("in-process layer+model: {layer:7.1} ns per do_step + get(3), no C ABI (best of 3)");
    let [update, plain, with_integral] = (0..3)
        .map(|_| library_step())
        .fold([f64::INFINITY; 3], |best, t| {
            std::array::from_fn(|k| best[k].min(t[k]))
        });
    println!(
        "library:                {update:7.1} ns per state update, {plain:7.1} with the outputs, \
         {with_integral:7.1} with the exact RMS integral too (best of 3)"
    );
    match through_fmpy(&fmu) {
        Ok(ns) => println!(
            "FMPy, this FMU:         {ns:7.1} ns per doStep + getReal(3) at a 1 kHz step (100000 steps)"
        ),
        Err(e) => println!("FMPy:      not measured: {e}"),
    }
}
