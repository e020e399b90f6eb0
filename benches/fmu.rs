//! FMU benchmark: `cargo bench --bench fmu`.
//!
//! Prints ns per `fmi2DoStep` + `fmi2GetReal` (the three sensor accelerations)
//! cycle at a 1 kHz communication step, in one run:
//!
//! * through the `fmi` crate: the CompressorSuspension FMU of commit 012cb18
//!   (before the generic FMI layer: "today's figure"), this build's
//!   CompressorSuspension, the same with its 12 shell-motion inputs set to
//!   changing non-zero values every step (`fmi2SetReal` of 12 values added to
//!   the cycle), and CompressorInShell, measured alternately in the same
//!   process;
//! * the same cycles in-process without the C ABI (the generic layer and the
//!   bindings), and the library's own steps + outputs (the physics), so the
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

use compressor_physics::model::{
    Compressor, Coupled, CoupledIntegrator, CoupledState, Integrator, Parameters, ShellMotion,
    State,
};
use compressor_suspension::fmi2::binding::Binding;
use compressor_suspension::fmi2::instance::{Fmu, Instance, LogSink};
use compressor_suspension::fmi2::models::compressor::Compressor as CompressorBinding;
use compressor_suspension::fmi2::models::coupled::CompressorInShell;
use compressor_suspension::fmi2::models::sources::{Source, SHELL_MOTION};
use compressor_suspension::fmi2::table::{value_reference_in, CallKind};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use nalgebra::Vector6;

const STEPS: usize = 1_000_000;
const H: f64 = 1e-3;
/// The commit before the generic FMI layer.
const BASELINE: &str = "012cb18";
/// Rows of precomputed shell-motion inputs, cycled through.
const INPUT_ROWS: usize = 1000;

fn build_fmu(identifier: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("bench-{identifier}.fmu"));
    let library =
        suspension_master::package::default_library().expect("cargo built the FMU library");
    suspension_master::package::build_model_fmu(identifier, &library, &path)
        .expect("the FMU packages");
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

/// Value references of `names` in model `M`'s table.
fn references<M: Binding>(names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| value_reference_in(M::table(), n).expect("a variable of the model"))
        .collect()
}

const SENSOR: [&str; 3] = ["sensor.ax", "sensor.ay", "sensor.az"];
/// Value references of the shell-motion inputs in `M`'s table, in the
/// order of `sources::SHELL_MOTION` (shell.x ... shell.omegaZ).
fn shell_input_references<M: Binding<Source = Source>>() -> Vec<u32> {
    SHELL_MOTION
        .iter()
        .map(|wanted| {
            let vr = M::table()
                .iter()
                .position(|v| v.source == *wanted)
                .expect("the model takes the shell motion");
            u32::try_from(vr).expect("value references fit in u32")
        })
        .collect()
}

/// Changing non-zero shell motions, `INPUT_ROWS` rows of 12 (computed before
/// the timing, so that the cycle measures the FMU and not `sin`).
fn shell_rows() -> Vec<[f64; 12]> {
    (0..INPUT_ROWS)
        .map(|n| {
            let t = n as f64 * H;
            std::array::from_fn(|k| {
                let scale = if k % 6 < 3 { 1e-5 } else { 1e-4 };
                let phase = 2.0 * std::f64::consts::PI * 30.0 * t + k as f64;
                if k < 6 {
                    scale * phase.sin()
                } else {
                    scale * 190.0 * phase.cos()
                }
            })
        })
        .collect()
}

/// ns per doStep + getReal(3) through the `fmi` crate, one timing of
/// `STEPS`; with `shell` (its references and rows), the 12 inputs are set
/// before every step.
fn through_fmi_crate(
    import: &Fmi2Import,
    sensor: &[u32],
    shell: Option<(&[u32], &[[f64; 12]])>,
) -> f64 {
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut values = [0.0; 3];
    let start = Instant::now();
    for n in 0..STEPS {
        if let Some((vrs, rows)) = shell {
            inst.set_real(vrs, &rows[n % INPUT_ROWS]).unwrap();
        }
        inst.do_step(n as f64 * H, H, true).unwrap();
        inst.get_real(sensor, &mut values).unwrap();
    }
    black_box(values);
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

/// ns per cycle of the generic layer and the binding of `M` called
/// in-process, as [`through_fmi_crate`].
fn in_process<M: Binding<Source = Source>>(shell: Option<&[[f64; 12]]>) -> f64 {
    let sensor = references::<M>(&SENSOR);
    let shell_vrs = shell.map(|_| shell_input_references::<M>());
    let log: LogSink = Box::new(|_, _, _| {});
    let mut inst: Box<dyn Fmu> = Box::new(Instance::<M>::new("bench", log, false));
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut values = [0.0; 3];
    let start = Instant::now();
    for n in 0..STEPS {
        if let (Some(rows), Some(vrs)) = (shell, &shell_vrs) {
            let row = &rows[n % INPUT_ROWS];
            inst.set("fmi2SetReal", CallKind::Real, vrs, &|k| row[k])
                .unwrap();
        }
        inst.do_step(n as f64 * H, H).unwrap();
        inst.get("fmi2GetReal", CallKind::Real, &sensor, &mut values)
            .unwrap();
    }
    black_box(values);
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

fn per_step(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

/// ns per step of the library's own calls, without the FMI layer: the
/// compressor's state update alone, with the outputs, with the exact RMS
/// integral and the outputs, the same with the shell moving, the coupled
/// system's step with its square integrals and outputs, and the compressor's
/// step with the RMS integral and the sensor acceleration alone (what the
/// bench's FMU cycle calls).
fn library_step(rows: &[[f64; 12]]) -> [f64; 6] {
    let model = Compressor::new(&Parameters::default()).unwrap();
    let omega = model.omega;
    let mut integrator = Integrator::new(&model).unwrap();
    let mut state = State::periodic(&model, omega, 0.0).unwrap();
    let start = Instant::now();
    for _ in 0..STEPS {
        integrator
            .step(black_box(&mut state), H, omega, 0.0)
            .unwrap();
    }
    let update = per_step(start);
    let start = Instant::now();
    for _ in 0..STEPS {
        integrator
            .step(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integrator.outputs(&state, omega, 0.0));
    }
    let plain = per_step(start);
    let start = Instant::now();
    for _ in 0..STEPS {
        let integral = integrator
            .step_with_square_integral(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integral);
        black_box(integrator.outputs(&state, omega, 0.0));
    }
    let with_integral = per_step(start);
    let start = Instant::now();
    for _ in 0..STEPS {
        let integral = integrator
            .step_with_square_integral(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integral);
        black_box(integrator.sensor_acceleration(&state, omega, 0.0));
    }
    let fmu_cycle = per_step(start);
    let motions: Vec<ShellMotion> = rows
        .iter()
        .map(|row| ShellMotion {
            q: Vector6::from_column_slice(&row[..6]),
            v: Vector6::from_column_slice(&row[6..]),
            ..ShellMotion::at_rest()
        })
        .collect();
    let start = Instant::now();
    for n in 0..STEPS {
        let shell = &motions[n % INPUT_ROWS];
        let integral = integrator
            .step_with_shell_and_square_integral(black_box(&mut state), H, omega, 0.0, shell)
            .unwrap();
        black_box(integral);
        black_box(integrator.outputs_with_shell(&state, omega, 0.0, shell));
    }
    let with_shell = per_step(start);
    let coupled = Coupled::new(&Parameters::default()).unwrap();
    let mut integrator = CoupledIntegrator::new(&coupled).unwrap();
    let mut state = CoupledState::periodic(&coupled, omega, 0.0).unwrap();
    let start = Instant::now();
    for _ in 0..STEPS {
        let integral = integrator
            .step_with_square_integral(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integral);
        black_box(integrator.outputs(&state, omega, 0.0));
    }
    let coupled_step = per_step(start);
    [
        update,
        plain,
        with_integral,
        with_shell,
        coupled_step,
        fmu_cycle,
    ]
}

fn best_of_3(mut measure: impl FnMut() -> f64) -> f64 {
    (0..3).map(|_| measure()).fold(f64::INFINITY, f64::min)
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
    let fmu = build_fmu("CompressorSuspension");
    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("the FMU opens");
    let coupled_fmu = build_fmu("CompressorInShell");
    let coupled_import: Fmi2Import = fmi::import::from_path(&coupled_fmu).expect("the FMU opens");
    let baseline = baseline_fmu();
    let old_import: Option<Fmi2Import> = match &baseline {
        Ok(path) => Some(fmi::import::from_path(path).expect("the baseline FMU opens")),
        Err(e) => {
            println!("{BASELINE}:   not measured: {e}");
            None
        }
    };
    let rows = shell_rows();
    let sensor = references::<CompressorBinding>(&SENSOR);
    let shell = shell_input_references::<CompressorBinding>();
    let coupled_sensor = references::<CompressorInShell>(&SENSOR);
    // Alternate the FMUs so that all see the same machine load; best of 3.
    let mut best = [f64::INFINITY; 4];
    for _ in 0..3 {
        if let Some(old_import) = &old_import {
            // Its first-release table has the same sensor references.
            best[0] = best[0].min(through_fmi_crate(old_import, &sensor, None));
        }
        best[1] = best[1].min(through_fmi_crate(&import, &sensor, None));
        best[2] = best[2].min(through_fmi_crate(&import, &sensor, Some((&shell, &rows))));
        best[3] = best[3].min(through_fmi_crate(&coupled_import, &coupled_sensor, None));
    }
    let cycle = "ns per doStep + getReal(3) at a 1 kHz step";
    let runs = format!("{STEPS} steps, best of 3");
    if old_import.is_some() {
        println!(
            "fmi crate, {BASELINE} CompressorSuspension:        {:7.1} {cycle} ({runs}; today's figure)",
            best[0]
        );
    }
    println!(
        "fmi crate, CompressorSuspension:                {:7.1} {cycle} ({runs}; target <= 100)",
        best[1]
    );
    println!(
        "fmi crate, CompressorSuspension + shell inputs: {:7.1} {cycle}, 12 inputs set every step ({runs}; target <= 150)",
        best[2]
    );
    println!(
        "fmi crate, CompressorInShell:                   {:7.1} {cycle} ({runs}; target <= 200)",
        best[3]
    );
    let layer = [
        best_of_3(|| in_process::<CompressorBinding>(None)),
        best_of_3(|| in_process::<CompressorBinding>(Some(&rows))),
        best_of_3(|| in_process::<CompressorInShell>(None)),
    ];
    println!(
        "in-process layer+model:  {:7.1} CompressorSuspension, {:7.1} with the shell inputs, \
         {:7.1} CompressorInShell (ns per cycle, no C ABI, best of 3)",
        layer[0], layer[1], layer[2]
    );
    let [update, plain, with_integral, with_shell, coupled, fmu_cycle] = (0..3)
        .map(|_| library_step(&rows))
        .fold([f64::INFINITY; 6], |best, t| {
            std::array::from_fn(|k| best[k].min(t[k]))
        });
    println!(
        "library, compressor:     {update:7.1} ns per state update, {plain:7.1} with the outputs, \
         {with_integral:7.1} with the exact RMS integral too, {with_shell:7.1} with the shell moving (best of 3)"
    );
    println!(
        "library, the FMU cycle:  {fmu_cycle:7.1} ns per step with the exact RMS integral and the sensor acceleration alone (best of 3)"
    );
    println!(
        "library, coupled:        {coupled:7.1} ns per step with the square integrals and the outputs (best of 3)"
    );
    match through_fmpy(&fmu) {
        Ok(ns) => println!(
            "FMPy, CompressorSuspension:                     {ns:7.1} {cycle} (100000 steps)"
        ),
        Err(e) => println!("FMPy:      not measured: {e}"),
    }
}
