//! The built FMUs, loaded through the `fmi` crate like any importer would.
//!
//! The generic tests run the same code for every model of the registry
//! (`common::models()`); the model-specific ones compare CompressorSuspension
//! with the physics library.

mod common;

use std::f64::consts::TAU;

use common::{get, import, messages_of, models, started, vr, Model};
use compressor_physics::model::{
    presets, steady_rms, Compressor as Physics, Integrator, Param, PeriodicSolution, State,
};
use compressor_suspension::export::{Causality, ValueType, Variability};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};
use num_complex::Complex64;

const H: f64 = 1e-3;
const SENSOR: [&str; 3] = ["sensor.ax", "sensor.ay", "sensor.az"];

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// `steps` steps of H from t = n0 H, driving the model's inputs before each.
fn run(model: &Model, inst: &mut InstanceCS, n0: usize, steps: usize) {
    for n in n0..n0 + steps {
        let t = n as f64 * H;
        model.drive(inst, t);
        inst.do_step(t, H, true)
            .unwrap_or_else(|e| panic!("{}: step {n}: {e:?}", model.id()));
    }
}

/// Steps n0..n0 + steps like [`run`], every real output as bits after each.
fn run_bits(model: &Model, inst: &mut InstanceCS, n0: usize, steps: usize) -> Vec<Vec<u64>> {
    let outputs = model.real_outputs();
    (n0..n0 + steps)
        .map(|n| {
            run(model, inst, n, 1);
            model.bits(inst, &outputs)
        })
        .collect()
}

#[test]
fn whole_lifecycle_with_model_description_and_status_queries() {
    for model in models() {
        let import = model.import();
        let md = import.model_description();
        assert_eq!(md.guid, model.entry.guid);
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, model.id());
        assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
        assert_eq!(cs.can_serialize_fmu_state, Some(true));
        assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
        assert_eq!(cs.can_be_instantiated_only_once_per_process, Some(false));

        let name = model.name("lifecycle");
        let mut inst = import.instantiate_cs(&name, false, true).unwrap();
        assert_eq!(Common::get_version(&inst), "2.0");
        assert_eq!(Common::get_types_platform(&inst), "default");
        inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        run(model, &mut inst, 0, 1000);
        assert!((inst.last_successful_time().unwrap() - 1.0).abs() < 1e-12);
        assert!(!inst.terminated().unwrap());
        // Every output is finite, and the run moved the model.
        let outputs = model.real_outputs();
        let values = model.get(&mut inst, &outputs);
        assert!(values.iter().all(|v| v.is_finite()), "{}", model.id());
        assert!(
            values.iter().any(|v| *v != 0.0),
            "{}: nothing moved",
            model.id()
        );
        // Past the stop time: refused.
        assert!(inst.do_step(1.0, H, true).is_err());
        Common::terminate(&mut inst).unwrap();
        drop(inst);
        assert!(messages_of(&name).iter().any(|m| m.contains("fmi2DoStep")));
    }
}

#[test]
fn state_round_trip_gives_bit_identical_continuation() {
    for model in models() {
        let import = model.import();
        let mut inst = model.started(&import, &model.name("state"), &[]);
        run(model, &mut inst, 0, 250);
        let saved = inst.get_fmu_state().unwrap();
        let bytes = inst.serialize_fmu_state(&saved).unwrap();
        let reference = run_bits(model, &mut inst, 250, 250);
        // Restore in the same instance.
        FmiStatus::ok(inst.set_fmu_state(&saved)).unwrap();
        assert_eq!(
            run_bits(model, &mut inst, 250, 250),
            reference,
            "{}",
            model.id()
        );
        // Deserialise into a fresh instance that has never stepped.
        let mut other = import
            .instantiate_cs(&model.name("state-other"), false, false)
            .unwrap();
        let restored = other.deserialize_fmu_state(&bytes).unwrap();
        FmiStatus::ok(other.set_fmu_state(&restored)).unwrap();
        assert_eq!(
            run_bits(model, &mut other, 250, 250),
            reference,
            "{}",
            model.id()
        );
        // Corrupted bytes are refused.
        let mut broken = bytes.clone();
        broken.truncate(bytes.len() - 3);
        assert!(other.deserialize_fmu_state(&broken).is_err());
    }
}

/// Steps n0..n0 + steps with the inputs left alone, every real output as
/// bits after each.
fn undriven_bits(model: &Model, inst: &mut InstanceCS, n0: usize, steps: usize) -> Vec<Vec<u64>> {
    let outputs = model.real_outputs();
    (n0..n0 + steps)
        .map(|n| {
            inst.do_step(n as f64 * H, H, true)
                .unwrap_or_else(|e| panic!("{}: step {n}: {e:?}", model.id()));
            model.bits(inst, &outputs)
        })
        .collect()
}

#[test]
fn a_state_saved_on_the_periodic_steady_state_continues_bit_for_bit() {
    // Started periodic with the inputs left alone, a crank-driven model
    // keeps its state as the periodic solution alone (the fast path that
    // stores no state vector): saving there and restoring, in the same
    // instance or a fresh one, continues with the same bits.
    let driven = models()
        .iter()
        .filter(|m| m.names_where(|v| v.name == "start.mode").len() == 1);
    let mut tried = 0;
    for model in driven {
        tried += 1;
        let import = model.import();
        let mut inst = model.started(&import, &model.name("periodic-state"), &[]);
        undriven_bits(model, &mut inst, 0, 100);
        let saved = inst.get_fmu_state().unwrap();
        let bytes = inst.serialize_fmu_state(&saved).unwrap();
        let reference = undriven_bits(model, &mut inst, 100, 100);
        FmiStatus::ok(inst.set_fmu_state(&saved)).unwrap();
        assert_eq!(
            undriven_bits(model, &mut inst, 100, 100),
            reference,
            "{}",
            model.id()
        );
        let mut other = import
            .instantiate_cs(&model.name("periodic-state-other"), false, false)
            .unwrap();
        let restored = other.deserialize_fmu_state(&bytes).unwrap();
        FmiStatus::ok(other.set_fmu_state(&restored)).unwrap();
        assert_eq!(
            undriven_bits(model, &mut other, 100, 100),
            reference,
            "{}",
            model.id()
        );
        // And the periodic start is the steady state: the sensor's
        // accelerations a crank turn apart agree (to rounding).
        let turn = (1.0 / (model.get(&mut inst, &["crank.speed"])[0] * H)).round() as usize;
        let outputs = model.real_outputs();
        let at = |k: usize, i: usize| f64::from_bits(reference[k][i]);
        for (i, name) in outputs.iter().enumerate() {
            if !name.starts_with("sensor.") {
                continue;
            }
            let peak = (0..reference.len())
                .map(|k| at(k, i).abs())
                .fold(0.0, f64::max);
            let drift = (at(2 * turn, i) - at(turn, i)).abs();
            assert!(
                drift <= 1e-9 * peak,
                "{}: {name}: {drift} of {peak}",
                model.id()
            );
        }
    }
    assert!(
        tried >= 2,
        "CompressorSuspension and CompressorInShell start periodic"
    );
}

#[test]
fn a_state_of_one_model_is_refused_by_another() {
    let all = models();
    let states: Vec<Vec<u8>> = all
        .iter()
        .map(|model| {
            let import = model.import();
            let mut inst = model.started(&import, &model.name("foreign-save"), &[]);
            run(model, &mut inst, 0, 10);
            let state = inst.get_fmu_state().unwrap();
            inst.serialize_fmu_state(&state).unwrap()
        })
        .collect();
    for (a, model) in all.iter().enumerate() {
        let import = model.import();
        let name = model.name("foreign-load");
        let mut inst = import.instantiate_cs(&name, false, false).unwrap();
        for (b, bytes) in states.iter().enumerate() {
            assert_eq!(
                inst.deserialize_fmu_state(bytes).is_ok(),
                a == b,
                "{} given the state of {}",
                model.id(),
                all[b].entry.identifier
            );
        }
    }
}

/// A real parameter that is not the model's default: its start value
/// scaled by 1.1 (inside its range), to see reset forget it.
fn changed_start(model: &Model, variability: Variability) -> Option<(&'static str, f64)> {
    model.variables.iter().find_map(|v| {
        let (lo, hi) = v.range?;
        let start = v.start?;
        let value = start * 1.1;
        (v.causality == Causality::Parameter
            && v.variability == variability
            && v.value_type == ValueType::Real
            && start > 0.0
            && value <= hi
            && value >= lo)
            .then_some((v.name, value))
    })
}

#[test]
fn reset_returns_a_freshly_instantiated_instance() {
    for model in models() {
        let import = model.import();
        let changes: Vec<(&str, f64)> = [Variability::Fixed, Variability::Tunable]
            .into_iter()
            .filter_map(|v| changed_start(model, v))
            .collect();
        assert!(!changes.is_empty(), "{}: nothing to change", model.id());
        let mut inst = model.started(&import, &model.name("reset"), &changes);
        run(model, &mut inst, 0, 100);
        Common::reset(&mut inst).unwrap();
        let mut fresh = import
            .instantiate_cs(&model.name("fresh"), false, false)
            .unwrap();
        for i in [&mut inst, &mut fresh] {
            i.setup_experiment(None, 0.0, None).unwrap();
            Common::enter_initialization_mode(i).unwrap();
            Common::exit_initialization_mode(i).unwrap();
        }
        for (name, _) in &changes {
            let start = model.variable(name).start.unwrap();
            assert_eq!(model.get(&mut inst, &[name])[0], start, "{}", model.id());
        }
        assert_eq!(model.get(&mut inst, &["time"]), vec![0.0]);
        assert_eq!(
            run_bits(model, &mut inst, 0, 100),
            run_bits(model, &mut fresh, 0, 100)
        );
    }
}

#[test]
fn two_instances_on_two_threads_give_identical_results() {
    for model in models() {
        let import = model.import();
        let go = |name: &str| {
            let mut inst = model.started(&import, &model.name(name), &[]);
            run_bits(model, &mut inst, 0, 2000)
        };
        let (a, b) = std::thread::scope(|s| {
            let a = s.spawn(|| go("thread-a"));
            let b = s.spawn(|| go("thread-b"));
            (a.join().unwrap(), b.join().unwrap())
        });
        assert_eq!(a, b, "{}", model.id());
    }
}

#[test]
fn time_does_not_drift_over_ten_million_steps() {
    // Once, for the first model: the time is the generic layer's
    // (src/fmi2/clock.rs, the compensated sum every model's instance keeps;
    // `time` reads the clock, not the binding), so a second model would run
    // the same code on the same numbers; every model runs the 10^6-step
    // naive-master test below, which goes through the same clock.
    let model = &models()[0];
    let import = model.import();
    let mut inst = model.started(&import, &model.name("drift"), &[]);
    let h = 1e-3;
    for n in 0..10_000_000u64 {
        inst.do_step(n as f64 * h, h, true).unwrap();
    }
    let time = model.get(&mut inst, &["time"])[0];
    assert!((time - 1e4).abs() < 1e-9, "{time}");
}

/// The first variable of `causality` (real, with a range when `ranged`).
fn first(model: &Model, causality: Causality, ranged: bool) -> Option<&'static str> {
    model
        .names_where(|v| {
            v.causality == causality
                && v.value_type == ValueType::Real
                && (!ranged || v.range.is_some())
        })
        .first()
        .copied()
}

#[test]
fn bad_calls_return_errors_with_messages_and_never_crash() {
    for model in models() {
        let import = model.import();
        let name = model.name("errors");
        let mut inst = import.instantiate_cs(&name, false, false).unwrap();
        // Illegal sequence.
        assert!(inst.do_step(0.0, H, true).is_err());
        inst.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        let ranged = first(model, Causality::Parameter, true).expect("a ranged real parameter");
        let (_, max) = model.variable(ranged).range.unwrap();
        let output = first(model, Causality::Output, false).expect("a real output");
        let unknown = model.variables.len() as u32;
        let mut needles = vec![
            "illegal call sequence".to_string(),
            format!("{ranged} = NaN is out of range: valid is ["),
            format!("{ranged} = inf is out of range: valid is ["),
            format!("{ranged} = {} is out of range: valid is [", max.next_up()),
            format!("({ranged}) is of type Real, not Integer"),
            format!("value reference {unknown} is not a variable"),
            format!("{output} is an output"),
        ];
        // NaN, infinity, out of range, type mismatch, unknown reference, an output.
        assert!(inst.set_real(&[model.vr(ranged)], &[f64::NAN]).is_err());
        assert!(inst
            .set_real(&[model.vr(ranged)], &[f64::INFINITY])
            .is_err());
        assert!(inst
            .set_real(&[model.vr(ranged)], &[max.next_up()])
            .is_err());
        assert!(inst.set_integer(&[model.vr(ranged)], &[1]).is_err());
        assert!(inst.set_real(&[unknown], &[1.0]).is_err());
        assert!(inst.set_real(&[model.vr(output)], &[1.0]).is_err());
        if let Some(calculated) = first(model, Causality::CalculatedParameter, false) {
            assert!(inst.set_real(&[model.vr(calculated)], &[1.0]).is_err());
            needles.push("calculated parameter".to_string());
        }
        // A refused call changed nothing.
        let start = model.variable(ranged).start.unwrap();
        assert_eq!(model.get(&mut inst, &[ranged]), vec![start]);
        Common::exit_initialization_mode(&mut inst).unwrap();
        // Fixed parameters after initialisation, bad steps, unsupported functions.
        let fixed = model
            .names_where(|v| {
                v.causality == Causality::Parameter && v.variability == Variability::Fixed
            })
            .first()
            .copied();
        if let Some(fixed) = fixed {
            let start = model.variable(fixed).start.unwrap();
            let set = match model.variable(fixed).value_type {
                ValueType::Real => inst.set_real(&[model.vr(fixed)], &[start]),
                ValueType::Boolean => inst.set_boolean(&[model.vr(fixed)], &[start as i32]),
                _ => inst.set_integer(&[model.vr(fixed)], &[start as i32]),
            };
            assert!(set.is_err(), "{fixed}");
            needles.push(
                "fixed parameter and cannot be set after fmi2ExitInitializationMode".to_string(),
            );
        }
        assert!(inst.do_step(0.0, 0.0, true).is_err());
        assert!(inst.do_step(0.0, -1e-3, true).is_err());
        assert!(inst.do_step(0.0, f64::NAN, true).is_err());
        assert!(inst.do_step(0.5, H, true).is_err());
        let mut out = [0.0];
        assert!(inst
            .get_directional_derivative(&[model.vr(output)], &[0], &[1.0], &mut out)
            .is_err());
        assert!(Common::set_debug_logging(&mut inst, true, &["noSuchCategory"]).is_err());
        needles.extend(
            [
                "communicationStepSize = 0 must be positive",
                "communicationStepSize = -0.001 must be positive",
                "does not match the FMU's time",
                "fmi2GetDirectionalDerivative: time is not a known here",
                "unknown log category 'noSuchCategory'",
            ]
            .map(str::to_string),
        );
        // Still usable after all of that.
        run(model, &mut inst, 0, 2);
        let messages = messages_of(&name);
        for needle in needles {
            assert!(
                messages.iter().any(|m| m.contains(&needle)),
                "{}: no message with '{needle}' in {messages:#?}",
                model.id()
            );
        }
    }
}

#[test]
fn a_different_guid_is_refused_at_instantiation() {
    for model in models() {
        let file = format!("wrong-guid-{}.fmu", model.id());
        let path = model.with_guid(&file, "{11111111-2222-3333-4444-555555555555}");
        common::capture_logs();
        let import: Fmi2Import = fmi::import::from_path(&path).unwrap();
        let name = model.name("wrong-guid");
        assert!(import.instantiate_cs(&name, false, false).is_err());
        // The message lists every GUID the library serves, with its model.
        let messages = messages_of(&name);
        for served in models() {
            let listed = format!("{} ({})", served.entry.guid, served.id());
            assert!(
                messages
                    .iter()
                    .any(|m| m.contains("does not match this FMU's") && m.contains(&listed)),
                "{messages:?}"
            );
        }
    }
}

#[test]
fn masters_that_sum_their_time_naively_are_accepted() {
    // t += h drifts from the FMU's compensated time by rounding.
    for model in models() {
        let import = model.import();
        let mut inst = model.started(&import, &model.name("naive-time"), &[]);
        let mut t = 0.0;
        for _ in 0..1_000_000 {
            inst.do_step(t, H, true).unwrap();
            t += H;
        }
        assert!((model.get(&mut inst, &["time"])[0] - 1000.0).abs() < 1e-9);
    }
}

#[test]
fn a_last_step_a_rounding_error_past_stop_time_is_accepted() {
    // fmi-sim style: t += 0.1 thirty times ends at 3.0000000000000004.
    for model in models() {
        let import = model.import();
        let mut inst = import
            .instantiate_cs(&model.name("stop-time"), false, false)
            .unwrap();
        inst.setup_experiment(None, 0.0, Some(3.0)).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        let mut t = 0.0;
        for _ in 0..30 {
            model.drive(&mut inst, t);
            inst.do_step(t, 0.1, true).unwrap();
            t += 0.1;
        }
        assert!(t > 3.0);
        assert!(
            inst.do_step(t, 0.1, true).is_err(),
            "a whole step past the stop time"
        );
    }
}

#[test]
fn call_logging_follows_the_categories() {
    for model in models() {
        let import = model.import();
        let name = model.name("quiet");
        let mut quiet = model.started(&import, &name, &[]);
        quiet.do_step(0.0, H, true).unwrap();
        assert!(messages_of(&name).is_empty(), "{:?}", messages_of(&name));
        Common::set_debug_logging(&mut quiet, true, &["logCalls"]).unwrap();
        quiet.do_step(H, H, true).unwrap();
        assert_eq!(messages_of(&name), ["fmi2DoStep"]);
        Common::set_debug_logging(&mut quiet, false, &[]).unwrap();
        assert!(quiet.do_step(0.0, H, true).is_err());
        // The switch-off call is still logged (on entry); the refused step is not.
        assert_eq!(messages_of(&name), ["fmi2DoStep", "fmi2SetDebugLogging"]);
    }
}

// CompressorSuspension against the physics library.

/// Exact periodic sensor acceleration at time t of the paper preset.
fn exact_sensor(model: &Physics, solution: &PeriodicSolution, t: f64) -> [f64; 3] {
    let mut acc = nalgebra::Vector3::zeros();
    for h in &solution.harmonics {
        let w = h.frequency;
        let phasor = Complex64::from_polar(-w * w, f64::from(h.order) * model.omega * t);
        acc += model.sensor_map * h.displacement.map(|c| (c * phasor).re);
    }
    acc.into()
}

#[test]
fn outputs_match_the_exact_steady_state() {
    let import = import();
    let mut inst = started(&import, "steady", &[]);
    let model = Physics::new(&presets::paper()).unwrap();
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
    let model_a = Physics::new(&before).unwrap();
    let model_b = Physics::new(&after).unwrap();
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
fn compressor_values_are_checked_by_their_own_rules() {
    let import = import();
    let name = "compressor-errors";
    let mut inst = import.instantiate_cs(name, false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    assert!(inst.set_real(&[vr("spring.d")], &[5e-3]).is_err());
    assert!(inst.set_integer(&[vr("spring.Na")], &[99]).is_err());
    assert!(inst.set_integer(&[vr("spring.material")], &[7]).is_err());
    assert!(inst.set_integer(&[vr("start.mode")], &[0]).is_err());
    assert!(inst.set_real(&[vr("spring.Na")], &[8.0]).is_err());
    // A physically impossible combination is refused at initialisation, then fixed.
    inst.set_real(&[vr("crank.radius")], &[0.05]).unwrap();
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    inst.set_real(&[vr("crank.radius")], &[0.01]).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    assert!(inst.set_real(&[vr("body.mass")], &[6.0]).is_err());
    assert!(inst.set_real(&[vr("crank.speed")], &[-5.0]).is_err());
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
        "spring.d = 0.005 is out of range: valid is [0.0008, 0.002] m",
        "spring.Na = 99 is out of range",
        "spring.material = 7 is not one of",
        "start.mode = 0 is not one of 1 (rest), 2 (periodic)",
        "(spring.Na) is of type Integer, not Real",
        "crank.rodLength = 0.04 m must exceed crank.radius = 0.05 m",
        "body.mass is a fixed parameter and cannot be set after fmi2ExitInitializationMode",
        "crank.speed = -5 is out of range",
    ] {
        assert!(
            messages.iter().any(|m| m.contains(needle)),
            "no message with '{needle}' in {messages:#?}"
        );
    }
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
