//! The built FMU, loaded through the `fmi` crate like any importer would.

mod common;

use std::f64::consts::TAU;

use common::{get, import, messages_of, started, vr};
use compressor_suspension::model::{
    presets, steady_rms, Integrator, Model, Param, PeriodicSolution, State,
};
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};
use num_complex::Complex64;

const H: f64 = 1e-3;
const SENSOR: [&str; 3] = ["sensor.ax", "sensor.ay", "sensor.az"];

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// Exact periodic sensor acceleration at time t of the paper preset.
fn exact_sensor(model: &Model, solution: &PeriodicSolution, t: f64) -> [f64; 3] {
    let mut acc = nalgebra::Vector3::zeros();
    for h in &solution.harmonics {
        let w = h.frequency;
        let phasor = Complex64::from_polar(-w * w, f64::from(h.order) * model.omega * t);
        acc += model.sensor_map * h.displacement.map(|c| (c * phasor).re);
    }
    acc.into()
}

#[test]
fn whole_lifecycle_with_model_description_and_status_queries() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.guid, compressor_suspension::fmi2::GUID);
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "CompressorSuspension");
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    assert_eq!(cs.can_be_instantiated_only_once_per_process, Some(false));

    let mut inst = import.instantiate_cs("lifecycle", false, true).unwrap();
    assert_eq!(Common::get_version(&inst), "2.0");
    assert_eq!(Common::get_types_platform(&inst), "default");
    inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    for n in 0..1000 {
        inst.do_step(n as f64 * H, H, true).unwrap();
    }
    assert!((inst.last_successful_time().unwrap() - 1.0).abs() < 1e-12);
    assert!(!inst.terminated().unwrap());
    // Past the stop time: refused.
    assert!(inst.do_step(1.0, H, true).is_err());
    Common::terminate(&mut inst).unwrap();
    drop(inst);
    assert!(messages_of("lifecycle")
        .iter()
        .any(|m| m.contains("fmi2DoStep")));
}

#[test]
fn outputs_match_the_exact_steady_state() {
    let import = import();
    let mut inst = started(&import, "steady", &[]);
    let model = Model::new(&presets::paper()).unwrap();
    let solution = PeriodicSolution::solve(&model, model.omega).unwrap();
    let peak = 10.0;
    for n in 0..1000 {
        inst.do_step(n as f64 * H, H, true).unwrap();
        let got = get(&mut inst, &SENSOR);
        let want = exact_sensor(&model, &solution, (n + 1) as f64 * H);
        for axis in 0..3 {
            assert!(
                (got[axis] - want[axis]).abs() < 1e-6 * peak,
                "t={} axis {axis}",
                n + 1
            );
        }
    }
    let exact = steady_rms(&model).unwrap();
    let rms = get(&mut inst, &["rms.x", "rms.y", "rms.z", "rms.objective"]);
    for axis in 0..3 {
        assert!(relative(rms[axis], exact.sensor[axis]) < 1e-6, "{rms:?}");
    }
    assert!(relative(rms[3], exact.objective) < 1e-6);
    let derived = get(
        &mut inst,
        &[
            "derived.spring.K",
            "derived.spring.kLateral",
            "derived.mode.f2",
        ],
    );
    assert_eq!(derived[0], 4838.0);
    assert!((derived[1] - 2202.1).abs() < 0.05);
    assert_eq!(format!("{:.3}", derived[2]), "4.301");
}

/// The library's own run of `steps` steps with optional changes at `switch`.
fn library_run(changes: &[(Param, f64)], switch: usize, steps: usize) -> Vec<[f64; 3]> {
    let before = presets::paper();
    let mut after = before.clone();
    for (p, v) in changes {
        after.set(*p, *v).unwrap();
    }
    let model_a = Model::new(&before).unwrap();
    let model_b = Model::new(&after).unwrap();
    let mut a = Integrator::new(&model_a).unwrap();
    let mut b = Integrator::new(&model_b).unwrap();
    let mut state = State::periodic(&model_a, model_a.omega, 0.0).unwrap();
    let mut out = Vec::new();
    for n in 0..steps {
        let (integrator, model) = if n < switch {
            (&mut a, &model_a)
        } else {
            (&mut b, &model_b)
        };
        integrator.step(&mut state, H, model.omega, 0.0).unwrap();
        out.push(
            integrator
                .outputs(&state, model.omega, 0.0)
                .sensor_acc
                .into(),
        );
    }
    out
}

#[test]
fn tunable_change_mid_run_takes_effect_at_the_next_step() {
    let import = import();
    let mut inst = started(&import, "tunable", &[]);
    let want = library_run(
        &[(Param::SpringAxialRate, 6000.0), (Param::DampingBeta, 3e-3)],
        300,
        600,
    );
    for (n, expected) in want.iter().enumerate() {
        if n == 300 {
            inst.set_real(&[vr("spring.K"), vr("damping.beta")], &[6000.0, 3e-3])
                .unwrap();
        }
        inst.do_step(n as f64 * H, H, true).unwrap();
        let got = get(&mut inst, &SENSOR);
        for axis in 0..3 {
            assert!((got[axis] - expected[axis]).abs() < 1e-9, "step {n}");
        }
    }
    assert_eq!(get(&mut inst, &["derived.spring.K"])[0], 6000.0);
}

#[test]
fn speed_input_drives_the_crank() {
    let import = import();
    let mut inst = started(&import, "speed", &[]);
    let want = library_run(&[(Param::CrankSpeed, 40.0)], 200, 500);
    for (n, expected) in want.iter().enumerate() {
        if n == 200 {
            inst.set_real(&[vr("crank.speed")], &[40.0]).unwrap();
        }
        inst.do_step(n as f64 * H, H, true).unwrap();
        let got = get(&mut inst, &SENSOR);
        for axis in 0..3 {
            assert!((got[axis] - expected[axis]).abs() < 1e-9, "step {n}");
        }
    }
    // The angle advanced by 200 steps at 50 Hz and 300 at 40 Hz.
    let angle = get(&mut inst, &["crank.angle"])[0];
    let expected = (TAU * (50.0 * 0.2 + 40.0 * 0.3)).rem_euclid(TAU);
    assert!((angle - expected).abs() < 1e-9 || (angle - expected).abs() > TAU - 1e-9);
}

#[test]
fn state_round_trip_gives_bit_identical_continuation() {
    let import = import();
    let mut inst = started(&import, "state", &[]);
    for n in 0..250 {
        inst.do_step(n as f64 * H, H, true).unwrap();
    }
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let watched = ["sensor.ax", "base.Fy", "rms.objective"];
    // Steps 250..500 as raw bits, so that equality means bit-identical.
    let continue_run = |i: &mut fmi::fmi2::instance::InstanceCS| -> Vec<Vec<u64>> {
        (250..500)
            .map(|n| {
                i.do_step(n as f64 * H, H, true).unwrap();
                get(i, &watched).iter().map(|x| x.to_bits()).collect()
            })
            .collect()
    };
    let reference = continue_run(&mut inst);
    // Restore in the same instance.
    FmiStatus::ok(inst.set_fmu_state(&saved)).unwrap();
    assert_eq!(continue_run(&mut inst), reference);
    // Deserialise into a fresh instance that has never stepped.
    let mut other = import.instantiate_cs("state-other", false, false).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    FmiStatus::ok(other.set_fmu_state(&restored)).unwrap();
    assert_eq!(continue_run(&mut other), reference);
    // Corrupted bytes are refused.
    let mut broken = bytes.clone();
    broken.truncate(bytes.len() - 3);
    assert!(other.deserialize_fmu_state(&broken).is_err());
}

#[test]
fn reset_returns_a_freshly_instantiated_instance() {
    let import = import();
    let mut inst = started(
        &import,
        "reset",
        &[("spring.K", 5000.0), ("body.mass", 6.0)],
    );
    for n in 0..100 {
        inst.do_step(n as f64 * H, H, true).unwrap();
    }
    Common::reset(&mut inst).unwrap();
    let mut fresh = import.instantiate_cs("fresh", false, false).unwrap();
    for i in [&mut inst, &mut fresh] {
        i.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(i).unwrap();
        Common::exit_initialization_mode(i).unwrap();
    }
    assert_eq!(
        get(&mut inst, &["body.mass", "spring.K", "time"]),
        vec![5.49, 4838.0, 0.0]
    );
    for n in 0..100 {
        inst.do_step(n as f64 * H, H, true).unwrap();
        fresh.do_step(n as f64 * H, H, true).unwrap();
        assert_eq!(get(&mut inst, &SENSOR), get(&mut fresh, &SENSOR));
    }
    assert_eq!(get(&mut inst, &["rms.x"]), get(&mut fresh, &["rms.x"]));
}

#[test]
fn two_instances_on_two_threads_give_identical_results() {
    let import = import();
    let run = |name: &str| {
        let mut inst = started(&import, name, &[]);
        let mut out = Vec::new();
        for n in 0..2000 {
            inst.do_step(n as f64 * H, H, true).unwrap();
            out.push(get(&mut inst, &SENSOR));
        }
        out
    };
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| run("thread-a"));
        let b = s.spawn(|| run("thread-b"));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(a, b);
}

#[test]
fn time_does_not_drift_over_ten_million_steps() {
    let import = import();
    let mut inst = started(&import, "drift", &[]);
    let h = 1e-3;
    for n in 0..10_000_000u64 {
        inst.do_step(n as f64 * h, h, true).unwrap();
    }
    let time = get(&mut inst, &["time"])[0];
    assert!((time - 1e4).abs() < 1e-9, "{time}");
}

#[test]
fn bad_calls_return_errors_with_messages_and_never_crash() {
    let import = import();
    let name = "errors";
    let mut inst = import.instantiate_cs(name, false, false).unwrap();
    // Illegal sequence.
    assert!(inst.do_step(0.0, H, true).is_err());
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    // NaN, infinity, out of range, type mismatch, unknown reference.
    assert!(inst.set_real(&[vr("body.mass")], &[f64::NAN]).is_err());
    assert!(inst.set_real(&[vr("spring.d")], &[f64::INFINITY]).is_err());
    assert!(inst.set_real(&[vr("spring.d")], &[5e-3]).is_err());
    assert!(inst.set_integer(&[vr("spring.Na")], &[99]).is_err());
    assert!(inst.set_integer(&[vr("spring.material")], &[7]).is_err());
    assert!(inst.set_integer(&[vr("start.mode")], &[0]).is_err());
    assert!(inst.set_real(&[vr("spring.Na")], &[8.0]).is_err());
    assert!(inst.set_real(&[9999], &[1.0]).is_err());
    assert!(inst.set_real(&[vr("sensor.ax")], &[1.0]).is_err());
    assert!(inst.set_real(&[vr("derived.spring.K")], &[1.0]).is_err());
    // A physically impossible combination is refused at initialisation, then fixed.
    inst.set_real(&[vr("crank.radius")], &[0.05]).unwrap();
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    inst.set_real(&[vr("crank.radius")], &[0.01]).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    // Fixed parameters after initialisation, bad steps, unsupported functions.
    assert!(inst.set_real(&[vr("body.mass")], &[6.0]).is_err());
    assert!(inst.do_step(0.0, 0.0, true).is_err());
    assert!(inst.do_step(0.0, -1e-3, true).is_err());
    assert!(inst.do_step(0.0, f64::NAN, true).is_err());
    assert!(inst.do_step(0.5, H, true).is_err());
    let mut out = [0.0];
    assert!(inst
        .get_directional_derivative(&[vr("sensor.ax")], &[vr("crank.speed")], &[1.0], &mut out)
        .is_err());
    assert!(inst.set_real(&[vr("crank.speed")], &[-5.0]).is_err());
    assert!(Common::set_debug_logging(&mut inst, true, &["noSuchCategory"]).is_err());
    // Still usable after all of that.
    inst.do_step(0.0, H, true).unwrap();
    // A tunable change that makes an impossible combination is refused when set.
    assert!(
        inst.set_real(&[vr("spring.K")], &[1.0]).is_ok(),
        "without gravity stiffness a soft spring is fine"
    );
    inst.set_real(&[vr("spring.K")], &[4838.0]).unwrap();
    assert_eq!(get(&mut inst, &["body.mass"]), vec![5.49]);
    let messages = messages_of(name);
    for needle in [
        "illegal call sequence",
        "body.mass = NaN is out of range",
        "spring.d = 0.005 is out of range: valid is [0.0008, 0.002] m",
        "spring.Na = 99 is out of range",
        "spring.material = 7 is not one of",
        "start.mode = 0 is not one of 1 (rest), 2 (periodic)",
        "is of type Integer, not Real",
        "value reference 9999 is not a variable",
        "sensor.ax is an output",
        "calculated parameter",
        "crank.rodLength = 0.04 m must exceed crank.radius = 0.05 m",
        "fixed parameter and cannot be set after fmi2ExitInitializationMode",
        "communicationStepSize = 0 must be positive",
        "does not match the FMU's time",
        "fmi2GetDirectionalDerivative: not supported",
        "crank.speed = -5 is out of range",
        "unknown log category 'noSuchCategory'",
    ] {
        assert!(
            messages.iter().any(|m| m.contains(needle)),
            "no message with '{needle}' in {messages:#?}"
        );
    }
}

#[test]
fn a_different_guid_is_refused_at_instantiation() {
    let path = common::fmu_with_guid("wrong-guid.fmu", "{11111111-2222-3333-4444-555555555555}");
    common::capture_logs();
    let import: fmi::fmi2::import::Fmi2Import = fmi::import::from_path(&path).unwrap();
    assert!(import.instantiate_cs("wrong-guid", false, false).is_err());
    // The message lists every GUID the library serves, with its model.
    let served = format!(
        "{} (CompressorSuspension)",
        compressor_suspension::fmi2::GUID
    );
    assert!(
        messages_of("wrong-guid")
            .iter()
            .any(|m| m.contains("does not match this FMU's") && m.contains(&served)),
        "{:?}",
        messages_of("wrong-guid")
    );
}

#[test]
fn masters_that_sum_their_time_naively_are_accepted() {
    // t += h drifts from the FMU's compensated time by rounding.
    let import = import();
    let mut inst = started(&import, "naive-time", &[]);
    let mut t = 0.0;
    for _ in 0..1_000_000 {
        inst.do_step(t, H, true).unwrap();
        t += H;
    }
    assert!((get(&mut inst, &["time"])[0] - 1000.0).abs() < 1e-9);
}

#[test]
fn an_unstable_tunable_combination_is_refused_when_set() {
    let import = import();
    let name = "unstable";
    let mut inst = import.instantiate_cs(name, false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    inst.set_boolean(&[vr("mount.gravityStiffness")], &[1])
        .unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst.do_step(0.0, H, true).unwrap();
    // So soft that m g d outweighs the springs' tilt stiffness.
    assert!(inst.set_real(&[vr("spring.K")], &[10.0]).is_err());
    assert!(
        messages_of(name).iter().any(|m| m.contains("unstable")),
        "{:?}",
        messages_of(name)
    );
    assert_eq!(get(&mut inst, &["spring.K"]), vec![4838.0]);
    inst.do_step(H, H, true).unwrap();
}

#[test]
fn a_last_step_a_rounding_error_past_stop_time_is_accepted() {
    // fmi-sim style: t += 0.1 thirty times ends at 3.0000000000000004.
    let import = import();
    let mut inst = import.instantiate_cs("stop-time", false, false).unwrap();
    inst.setup_experiment(None, 0.0, Some(3.0)).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut t = 0.0;
    for _ in 0..30 {
        inst.do_step(t, 0.1, true).unwrap();
        t += 0.1;
    }
    assert!(t > 3.0);
    assert!(
        inst.do_step(t, 0.1, true).is_err(),
        "a whole step past the stop time"
    );
}

#[test]
fn call_logging_follows_the_categories() {
    let import = import();
    let mut quiet = started(&import, "quiet", &[]);
    quiet.do_step(0.0, H, true).unwrap();
    assert!(
        messages_of("quiet").is_empty(),
        "{:?}",
        messages_of("quiet")
    );
    Common::set_debug_logging(&mut quiet, true, &["logCalls"]).unwrap();
    quiet.do_step(H, H, true).unwrap();
    assert_eq!(messages_of("quiet"), ["fmi2DoStep"]);
    Common::set_debug_logging(&mut quiet, false, &[]).unwrap();
    assert!(quiet.do_step(0.0, H, true).is_err());
    // The switch-off call is still logged (on entry); the refused step is not.
    assert_eq!(messages_of("quiet"), ["fmi2DoStep", "fmi2SetDebugLogging"]);
}
