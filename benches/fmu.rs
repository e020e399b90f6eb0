//! FMU benchmark: `cargo bench --bench fmu`.
//!
//! Prints, in one run, ns per cycle at a 1 kHz communication step (best of
//! 3 timings of 10^6 cycles, the FMUs measured alternately so that all see
//! the same machine load):
//!
//! * Co-Simulation through the `fmi` crate: `fmi2DoStep` + `fmi2GetReal` of
//!   the three sensor accelerations, for CompressorSuspension and
//!   CompressorInShell;
//! * CompressorSuspension with its 12 shell-motion inputs and their first
//!   derivatives set every step, through the project's importer (the `fmi`
//!   crate has no `fmi2SetRealInputDerivatives`; the importer calls the same
//!   C functions through the same kind of function table);
//! * Model Exchange through the `fmi` crate: `fmi2SetContinuousStates` +
//!   `fmi2GetDerivatives` of CompressorSuspension's 16 states;
//! * the same two cycles of the Reference FMUs' VanDerPol (its CS doStep +
//!   getReal of its two states, its ME setContinuousStates + getDerivatives),
//!   when `VANDERPOL_FMU` names that FMU (built from modelica/Reference-FMUs;
//!   docs/fmu.md says how the published figures were measured);
//! * the same Co-Simulation and Model Exchange cycles of CompressorSuspension
//!   through the `fmi` crate's FMI 3.0 import (`fmi3DoStep` +
//!   `fmi3GetFloat64`, `fmi3SetContinuousStates` +
//!   `fmi3GetContinuousStateDerivatives`), with their ratio to the 2.0
//!   figures (target: within 10 %), and the Reference FMUs' VanDerPol in FMI
//!   3.0 when `VANDERPOL3_FMU` names it;
//! * in-process, without the C ABI (the generic layer and the engine), and
//!   the physics library's own step, so the figures split into importer,
//!   layer and physics;
//! * through FMPy (the pinned one in `.venv`, made by `scripts/setup`).

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use compressor_physics::blocks::compressor_suspension::CompressorSuspension;
use compressor_physics::blocks::{Block, Role};
use compressor_physics::model::{Compressor, Integrator, Parameters, State};
use compressor_suspension::export::by_identifier;
use compressor_suspension::generic::engine::Engine;
use compressor_suspension::generic::instance::{CallKind, Fmu as _, Instance, LogSink};
use compressor_suspension::generic::machine::Kind;
use compressor_suspension::generic::registry::{
    CompressorInShellEngine, CompressorSuspensionEngine,
};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, ModelExchange};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{
    CoSimulation as _, Common as Common3, Fmi3Model, GetSet as _, ModelExchange as ModelExchange3,
};
use fmi::traits::FmiImport;
use suspension_master::package::Version;

const STEPS: usize = 1_000_000;
const H: f64 = 1e-3;
/// Rows of precomputed shell-motion inputs, cycled through.
const INPUT_ROWS: usize = 1000;
const SENSOR: [&str; 3] = ["sensor.ax", "sensor.ay", "sensor.az"];

fn build_fmu(identifier: &str, version: Version) -> PathBuf {
    let file = format!("bench-{identifier}-{}.fmu", version.prefix());
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(file);
    let library =
        suspension_master::package::default_library().expect("cargo built the FMU library");
    suspension_master::package::build_model_fmu((identifier, version), &library, &path)
        .expect("the FMU packages");
    path
}

/// Value references of `names` in the table of `E`.
fn references<E: Engine>(names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| {
            E::interface()
                .value_reference(n)
                .expect("a variable of the model")
        })
        .collect()
}

/// Value references of the 12 shell-motion inputs of CompressorSuspension.
fn shell_inputs() -> Vec<u32> {
    (0..12)
        .map(|k| {
            CompressorSuspension::interface()
                .reference_of(&Role::Input(k))
                .expect("the compressor takes the shell motion")
        })
        .collect()
}

/// Changing non-zero shell motions and their derivatives, `INPUT_ROWS` rows
/// of 12 (computed before the timing, so that the cycle measures the FMU
/// and not `sin`).
fn shell_rows() -> Vec<([f64; 12], [f64; 12])> {
    (0..INPUT_ROWS)
        .map(|n| {
            let t = n as f64 * H;
            let w = 2.0 * std::f64::consts::PI * 30.0;
            let value = std::array::from_fn(|k| {
                let scale = if k % 6 < 3 { 1e-5 } else { 1e-4 };
                let phase = w * t + k as f64;
                if k < 6 {
                    scale * phase.sin()
                } else {
                    scale * w * phase.cos()
                }
            });
            let rate = std::array::from_fn(|k| {
                let scale = if k % 6 < 3 { 1e-5 } else { 1e-4 };
                let phase = w * t + k as f64;
                if k < 6 {
                    scale * w * phase.cos()
                } else {
                    -scale * w * w * phase.sin()
                }
            });
            (value, rate)
        })
        .collect()
}

fn per_cycle(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() / STEPS as f64 * 1e9
}

/// ns per doStep + getReal(`outputs`) through the `fmi` crate.
fn cs_through_fmi_crate(import: &Fmi2Import, outputs: &[u32]) -> f64 {
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut values = vec![0.0; outputs.len()];
    let start = Instant::now();
    for n in 0..STEPS {
        inst.do_step(n as f64 * H, H, true).unwrap();
        inst.get_real(outputs, &mut values).unwrap();
    }
    black_box(values);
    per_cycle(start)
}

/// ns per fmi3DoStep + fmi3GetFloat64(`outputs`) through the `fmi` crate.
fn cs3_through_fmi_crate(import: &Fmi3Import, outputs: &[u32]) -> f64 {
    let mut inst = import
        .instantiate_cs("bench", false, false, false, false, &[])
        .unwrap();
    Common3::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common3::exit_initialization_mode(&mut inst).unwrap();
    let mut values = vec![0.0; outputs.len()];
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let start = Instant::now();
    for n in 0..STEPS {
        inst.do_step(
            n as f64 * H,
            H,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .unwrap();
        inst.get_float64(outputs, &mut values).unwrap();
    }
    black_box(values);
    per_cycle(start)
}

/// ns per fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives
/// through the `fmi` crate, the states moving as in [`me_through_fmi_crate`].
fn me3_through_fmi_crate(import: &Fmi3Import, nx: usize) -> f64 {
    let mut inst = import.instantiate_me("bench", false, false).unwrap();
    Common3::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common3::exit_initialization_mode(&mut inst).unwrap();
    let mut flags = fmi::EventFlags::default();
    Common3::update_discrete_states(&mut inst, &mut flags).unwrap();
    ModelExchange3::enter_continuous_time_mode(&mut inst).unwrap();
    let mut x = vec![0.0; nx];
    ModelExchange3::get_continuous_states(&mut inst, &mut x).unwrap();
    let mut dx = vec![0.0; nx];
    let start = Instant::now();
    for n in 0..STEPS {
        x[0] += 1e-12 * (n % 7) as f64;
        ModelExchange3::set_continuous_states(&mut inst, &x).unwrap();
        inst.get_continuous_state_derivatives(&mut dx).unwrap();
    }
    black_box(dx);
    per_cycle(start)
}

/// ns per setContinuousStates + getDerivatives through the `fmi` crate,
/// the states moving a little every call (a solver's stage).
fn me_through_fmi_crate(import: &Fmi2Import) -> f64 {
    let mut inst = import.instantiate_me("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    ModelExchange::enter_continuous_time_mode(&mut inst).unwrap();
    let nx = import.model_description().num_states();
    let mut x = vec![0.0; nx];
    ModelExchange::get_continuous_states(&mut inst, &mut x).unwrap();
    let mut dx = vec![0.0; nx];
    let start = Instant::now();
    for n in 0..STEPS {
        x[0] += 1e-12 * (n % 7) as f64;
        inst.set_continuous_states(&x).unwrap();
        inst.get_derivatives(&mut dx).unwrap();
    }
    black_box(dx);
    per_cycle(start)
}

/// ns per setReal(12) + setRealInputDerivatives(12) + doStep + getReal(3)
/// of CompressorSuspension through the project's importer.
fn shell_inputs_through_importer(
    fmu: &suspension_master::Fmu,
    rows: &[([f64; 12], [f64; 12])],
) -> f64 {
    let mut s = suspension_master::Session::new(fmu, "bench").unwrap();
    s.initialize(0.0, None, &[]).unwrap();
    let (shell, sensor) = (
        shell_inputs(),
        references::<CompressorSuspensionEngine>(&SENSOR),
    );
    let mut values = [0.0; 3];
    let start = Instant::now();
    for n in 0..STEPS {
        let (value, rate) = &rows[n % INPUT_ROWS];
        s.set_reals(&shell, value).unwrap();
        s.set_input_derivatives(&shell, rate).unwrap();
        s.step(n as f64 * H, H).unwrap();
        s.get_reals(&sensor, &mut values).unwrap();
    }
    black_box(values);
    per_cycle(start)
}

/// ns per cycle of the generic layer and the engine `E` called in-process
/// (no C ABI): Co-Simulation doStep + getReal(3), or Model Exchange
/// setContinuousStates + getDerivatives.
fn in_process<E: Engine>(kind: Kind) -> f64 {
    let guid = by_identifier(E::IDENTIFIER).unwrap().guid;
    let sensor = references::<E>(&SENSOR);
    let log: LogSink = Box::new(|_, _, _| {});
    let mut inst = Instance::<E>::new("bench", guid, (kind, Version::Fmi2), log, false);
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut values = [0.0; 3];
    let start = match kind {
        Kind::CoSimulation => {
            let start = Instant::now();
            for n in 0..STEPS {
                inst.do_step(n as f64 * H, H).unwrap();
                inst.get("fmi2GetReal", CallKind::Real, &sensor, &mut values)
                    .unwrap();
            }
            start
        }
        Kind::ModelExchange => {
            inst.enter_continuous_time_mode().unwrap();
            let mut x = vec![0.0; E::state_count()];
            inst.get_continuous_states(&mut x).unwrap();
            let mut dx = x.clone();
            let start = Instant::now();
            for n in 0..STEPS {
                x[0] += 1e-12 * (n % 7) as f64;
                inst.set_continuous_states(&x).unwrap();
                inst.get_derivatives(&mut dx).unwrap();
            }
            values[0] = dx[0];
            start
        }
    };
    black_box(values);
    per_cycle(start)
}

/// ns per step of the physics library's own calls, without the FMI layer:
/// the compressor's state update alone, and with the exact RMS integral and
/// the sensor acceleration (what the FMU's Co-Simulation cycle computes).
/// ns per exact step of CompressorSuspension's plant through the physics
/// library's integration core with the shell motion ramping over the step
/// (plant inputs from the 12 raw inputs, the state, the RMS integrals in
/// parts) and the sensor group read at its end: the arithmetic of the
/// shell-input cycle without the FMI layer.
fn library_shell_step(rows: &[([f64; 12], [f64; 12])]) -> f64 {
    use compressor_physics::blocks::LinearBlock;
    use compressor_physics::model::linear::{InputRamp, LinearCore, SpeedLaw, StepSquares};
    use nalgebra::SVector;
    let params = Parameters::default();
    let plant = <CompressorSuspension as LinearBlock<12, 6, 3, 12>>::plant(&params).unwrap();
    let mut core = LinearCore::new(plant.system.clone()).unwrap();
    let omega = 2.0 * std::f64::consts::PI * params[compressor_physics::model::Param::CrankSpeed];
    let solver = |w: f64| plant.periodic_coefficients(w);
    let mut x = core.periodic_state(omega, 0.0, Some(&solver)).unwrap();
    let mut angle = 0.0;
    let mut sensor = [0.0; 6];
    let start = Instant::now();
    for n in 0..STEPS {
        let (value, rate) = &rows[n % INPUT_ROWS];
        let ramp = InputRamp {
            value: plant.input(&SVector::from_column_slice(value)),
            rate: plant.input(&SVector::from_column_slice(rate)),
        };
        let mut parts = StepSquares::none();
        core.step_in_parts(
            black_box(&mut x),
            &mut angle,
            H,
            SpeedLaw::ramp(omega, 0.0),
            Some(&ramp),
            &mut parts,
            Some(&solver),
        )
        .unwrap();
        core.add_squares(&parts);
        let (sin, cos) = core.sin_cos(angle);
        let force = plant.force(sin, cos, omega, 0.0);
        let end = ramp.value + ramp.rate * H;
        sensor = plant.groups[0].at(&x, Some(&force), Some(&end));
    }
    black_box(sensor);
    per_cycle(start)
}

fn library_step() -> [f64; 2] {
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
    let update = per_cycle(start);
    let start = Instant::now();
    for _ in 0..STEPS {
        let integral = integrator
            .step_with_square_integral(black_box(&mut state), H, omega, 0.0)
            .unwrap();
        black_box(integral);
        black_box(integrator.sensor_acceleration(&state, omega, 0.0));
    }
    [update, per_cycle(start)]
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

/// The Reference FMUs' VanDerPol, when `VANDERPOL_FMU` names it.
fn vanderpol() -> Result<(Fmi2Import, Vec<u32>), String> {
    let path = std::env::var_os("VANDERPOL_FMU")
        .ok_or("set VANDERPOL_FMU to the Reference FMUs' VanDerPol.fmu (FMI 2.0)")?;
    let import: Fmi2Import = fmi::import::from_path(Path::new(&path))
        .map_err(|e| format!("{}: {e}", Path::new(&path).display()))?;
    let states: Vec<u32> = ["x0", "x1"]
        .iter()
        .map(|name| {
            import
                .model_description()
                .get_model_variables()
                .find(|v| v.name == *name)
                .map(|v| v.value_reference)
                .ok_or_else(|| format!("VanDerPol has no variable {name}"))
        })
        .collect::<Result<_, _>>()?;
    Ok((import, states))
}

/// The Reference FMUs' VanDerPol in FMI 3.0, when `VANDERPOL3_FMU` names it.
fn vanderpol3() -> Result<(Fmi3Import, Vec<u32>), String> {
    let path = std::env::var_os("VANDERPOL3_FMU")
        .ok_or("set VANDERPOL3_FMU to the Reference FMUs' VanDerPol.fmu (FMI 3.0)")?;
    let import: Fmi3Import = fmi::import::from_path(Path::new(&path))
        .map_err(|e| format!("{}: {e}", Path::new(&path).display()))?;
    let states: Vec<u32> = ["x0", "x1"]
        .iter()
        .map(|name| {
            import
                .model_description()
                .model_variables
                .iter_abstract()
                .find(|v| v.name() == *name)
                .map(|v| v.value_reference())
                .ok_or_else(|| format!("VanDerPol has no variable {name}"))
        })
        .collect::<Result<_, _>>()?;
    Ok((import, states))
}

fn main() {
    let compressor = build_fmu("CompressorSuspension", Version::Fmi2);
    let import: Fmi2Import = fmi::import::from_path(&compressor).expect("the FMU opens");
    let compressor3 = build_fmu("CompressorSuspension", Version::Fmi3);
    let import3: Fmi3Import = fmi::import::from_path(&compressor3).expect("the FMI 3.0 FMU opens");
    let reference3 = vanderpol3();
    let coupled = build_fmu("CompressorInShell", Version::Fmi2);
    let coupled_import: Fmi2Import = fmi::import::from_path(&coupled).expect("the FMU opens");
    let importer = suspension_master::Fmu::open(&compressor).expect("the FMU opens");
    let reference = vanderpol();
    let rows = shell_rows();
    let sensor = references::<CompressorSuspensionEngine>(&SENSOR);
    let coupled_sensor = references::<CompressorInShellEngine>(&SENSOR);
    let nx = import.model_description().num_states();
    let mut best = [f64::INFINITY; 9];
    for _ in 0..3 {
        best[0] = best[0].min(cs_through_fmi_crate(&import, &sensor));
        best[6] = best[6].min(cs3_through_fmi_crate(&import3, &sensor));
        best[7] = best[7].min(me3_through_fmi_crate(&import3, nx));
        if let Ok((vdp, states)) = &reference3 {
            best[8] = best[8].min(cs3_through_fmi_crate(vdp, states));
        }
        best[1] = best[1].min(shell_inputs_through_importer(&importer, &rows));
        best[2] = best[2].min(cs_through_fmi_crate(&coupled_import, &coupled_sensor));
        best[3] = best[3].min(me_through_fmi_crate(&import));
        if let Ok((vdp, states)) = &reference {
            best[4] = best[4].min(cs_through_fmi_crate(vdp, states));
            best[5] = best[5].min(me_through_fmi_crate(vdp));
        }
    }
    let runs = format!("{STEPS} cycles, best of 3");
    println!(
        "CS, fmi crate, CompressorSuspension:              {:7.1} ns per doStep + getReal(3) ({runs}; target <= 100)",
        best[0]
    );
    println!(
        "CS, importer, CompressorSuspension + shell inputs: {:7.1} ns per setReal(12) + setRealInputDerivatives(12) + doStep + getReal(3) ({runs}; target <= 250)",
        best[1]
    );
    println!(
        "CS, fmi crate, CompressorInShell:                 {:7.1} ns per doStep + getReal(3) ({runs}; target <= 200)",
        best[2]
    );
    println!(
        "ME, fmi crate, CompressorSuspension:              {:7.1} ns per setContinuousStates(16) + getDerivatives(16) ({runs}; target <= 100)",
        best[3]
    );
    match &reference {
        Ok(_) => {
            println!(
                "CS, fmi crate, Reference VanDerPol:               {:7.1} ns per doStep + getReal(2) ({runs})",
                best[4]
            );
            println!(
                "ME, fmi crate, Reference VanDerPol:               {:7.1} ns per setContinuousStates(2) + getDerivatives(2) ({runs})",
                best[5]
            );
        }
        Err(why) => println!("Reference VanDerPol: not measured: {why}"),
    }
    println!(
        "CS, fmi crate, CompressorSuspension, FMI 3.0:     {:7.1} ns per fmi3DoStep + fmi3GetFloat64(3) ({runs}; {:.3} of the 2.0 figure, target <= 1.10)",
        best[6],
        best[6] / best[0]
    );
    println!(
        "ME, fmi crate, CompressorSuspension, FMI 3.0:     {:7.1} ns per fmi3SetContinuousStates(16) + fmi3GetContinuousStateDerivatives(16) ({runs}; {:.3} of the 2.0 figure)",
        best[7],
        best[7] / best[3]
    );
    match &reference3 {
        Ok(_) => println!(
            "CS, fmi crate, Reference VanDerPol, FMI 3.0:      {:7.1} ns per fmi3DoStep + fmi3GetFloat64(2) ({runs})",
            best[8]
        ),
        Err(why) => println!("Reference VanDerPol (FMI 3.0): not measured: {why}"),
    }
    let layer = [
        best_of_3(|| in_process::<CompressorSuspensionEngine>(Kind::CoSimulation)),
        best_of_3(|| in_process::<CompressorInShellEngine>(Kind::CoSimulation)),
        best_of_3(|| in_process::<CompressorSuspensionEngine>(Kind::ModelExchange)),
    ];
    println!(
        "in-process layer+engine: {:7.1} CS CompressorSuspension, {:7.1} CS CompressorInShell, \
         {:7.1} ME CompressorSuspension (ns per cycle, no C ABI, best of 3)",
        layer[0], layer[1], layer[2]
    );
    let [update, fmu_cycle] = (0..3)
        .map(|_| library_step())
        .fold([f64::INFINITY; 2], |best, t| {
            std::array::from_fn(|k| best[k].min(t[k]))
        });
    println!(
        "library, compressor:     {update:7.1} ns per state update, {fmu_cycle:7.1} with the exact RMS integral and the sensor acceleration (best of 3)"
    );
    let rows = shell_rows();
    let shell_step = best_of_3(|| library_shell_step(&rows));
    println!(
        "library, compressor with shell inputs: {shell_step:7.1} ns per exact step with the input ramp, its RMS parts and the sensor group: the arithmetic the shell-input cycle cannot do without (best of 3)"
    );
    match through_fmpy(&compressor) {
        Ok(ns) => println!(
            "CS, FMPy, CompressorSuspension:                   {ns:7.1} ns per doStep + getReal(3) (100000 steps)"
        ),
        Err(e) => println!("FMPy: not measured: {e}"),
    }
}
