//! The FMUs under hostile or unusual use, loaded through the `fmi` crate:
//! extreme in-range values, corrupted states, communication points off by
//! more than rounding, and masters with different step patterns. Every test
//! but the CompressorSuspension-specific ones at the end runs the same code
//! for every model of the registry.

mod common;

use common::{messages_of, model, models, Model};
use compressor_physics::model::{presets, steady_rms, Compressor as Physics};
use compressor_suspension::export::{Causality, ValueType};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const H: f64 = 1e-3;

fn set_value(model: &Model, inst: &mut InstanceCS, name: &str, value: f64) -> bool {
    let vr = model.vr(name);
    match model.variable(name).value_type {
        ValueType::Real => inst.set_real(&[vr], &[value]).is_ok(),
        ValueType::Boolean => inst.set_boolean(&[vr], &[i32::from(value != 0.0)]).is_ok(),
        _ => inst.set_integer(&[vr], &[value as i32]).is_ok(),
    }
}

/// Sets `values` in initialisation mode; `Some(instance)` when the FMU
/// accepted them all and initialised, `None` when it refused (with a message).
fn configured(
    model: &Model,
    import: &Fmi2Import,
    name: &str,
    values: &[(&str, f64)],
) -> Option<InstanceCS> {
    let mut inst = import.instantiate_cs(name, false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    for (n, v) in values {
        if !set_value(model, &mut inst, n, *v) {
            assert!(!messages_of(name).is_empty(), "{name}: refused silently");
            return None;
        }
    }
    if Common::exit_initialization_mode(&mut inst).is_err() {
        assert!(!messages_of(name).is_empty(), "{name}: refused silently");
        return None;
    }
    Some(inst)
}

/// Reads every output and calculated parameter and checks them finite.
fn assert_all_finite(model: &Model, inst: &mut InstanceCS, context: &str) {
    let names = model.observed();
    let values = model.get(inst, &names);
    for (n, v) in names.iter().zip(&values) {
        assert!(v.is_finite(), "{context}: {n} = {v}");
    }
}

/// Two values for each real input with a declared range: one inside, then
/// its maximum (the top crank speed, the largest shell motion or load). The
/// crank-speed rate is not among them: in Co-Simulation it ramps the crank
/// speed over the step, so its steppable values depend on the speed (see
/// [`assert_speed_rate_ramps_within_the_speed_range`]).
fn input_extremes(model: &Model) -> Vec<(&'static str, f64)> {
    model
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input && v.value_type == ValueType::Real)
        .filter(|v| v.name != "crank.speedRate")
        .filter_map(|v| v.range.map(|(lo, hi)| (v.name, lo, hi)))
        .flat_map(|(name, lo, hi)| [(name, lo + 0.034 * (hi - lo)), (name, hi)])
        .collect()
}

/// A crank-speed rate that ramps the speed to the ends of its range within
/// the step is stepped; one that ramps it past an end is refused with the
/// ramp's values, and changes nothing.
fn assert_speed_rate_ramps_within_the_speed_range(
    model: &Model,
    inst: &mut InstanceCS,
    t: &mut f64,
    context: &str,
) {
    let inputs = model.names_where(|v| v.causality == Causality::Input);
    if !inputs.contains(&"crank.speedRate") {
        return;
    }
    let (rate, speed) = (model.vr("crank.speedRate"), model.vr("crank.speed"));
    let mut now = [0.0];
    inst.get_real(&[speed], &mut now).unwrap();
    let (lo, hi) = model.variable("crank.speed").range.unwrap();
    for bound in [hi, lo] {
        // To the bound within the step, a hair inside.
        let reach = (bound - now[0]) / H * (1.0 - 1e-9);
        inst.set_real(&[rate], &[reach]).unwrap();
        inst.do_step(*t, H, true)
            .unwrap_or_else(|e| panic!("{context}: crank.speedRate = {reach} refused: {e:?}"));
        *t += H;
        assert_all_finite(model, inst, context);
        inst.get_real(&[speed], &mut now).unwrap();
        let beyond = (bound - now[0]) / H * 2.0 + (bound - now[0]).signum();
        inst.set_real(&[rate], &[beyond]).unwrap();
        assert!(
            inst.do_step(*t, H, true).is_err(),
            "{context}: crank.speedRate = {beyond}"
        );
    }
    inst.set_real(&[rate], &[0.0]).unwrap();
}

/// Steps an accepted configuration with short, long, tiny and ramping steps,
/// then with each input moved inside its range and to its maximum.
fn assert_steppable(model: &Model, inst: &mut InstanceCS, context: &str) {
    assert_all_finite(model, inst, context);
    let mut t = 0.0;
    for h in [H, H, 1e-16, 0.25, H] {
        model.drive(inst, t);
        inst.do_step(t, h, true)
            .unwrap_or_else(|e| panic!("{context}: step {h} refused: {e:?}"));
        t += h;
        assert_all_finite(model, inst, context);
    }
    for (name, value) in input_extremes(model) {
        inst.set_real(&[model.vr(name)], &[value])
            .unwrap_or_else(|e| panic!("{context}: {name} = {value} refused: {e:?}"));
        inst.do_step(t, H, true)
            .unwrap_or_else(|e| panic!("{context}: step at {name} = {value} refused: {e:?}"));
        t += H;
        assert_all_finite(model, inst, context);
    }
    assert_speed_rate_ramps_within_the_speed_range(model, inst, &mut t, context);
}

#[test]
fn random_in_range_configurations_are_refused_or_finite_and_steppable() {
    for model in models() {
        let import = model.import();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let settable: Vec<_> = model
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.name != "rms.startTime")
            .collect();
        // About 12 values per configuration at most (30 % of the
        // compressor's): the chance of an unphysical combination grows with
        // the number of values drawn at their extremes.
        let share = (12.0 / settable.len() as f64).min(0.3);
        let (mut accepted, mut refused) = (0, 0);
        // 150 configurations, more until 25 were accepted (the coupled
        // model's two bodies make unphysical draws likelier).
        for k in 0..1500 {
            if k >= 150 && accepted >= 25 {
                break;
            }
            let mut values = Vec::new();
            for v in &settable {
                if !rng.random_bool(share) {
                    continue;
                }
                let (lo, hi) = v.range.unwrap_or((0.0, 1.0));
                let value = match v.value_type {
                    ValueType::Real if lo > 0.0 => {
                        (lo.ln() + rng.random::<f64>() * (hi / lo).ln()).exp()
                    }
                    ValueType::Real => lo + rng.random::<f64>() * (hi - lo),
                    _ => rng.random_range(lo as i32..=hi as i32) as f64,
                };
                // The extremes themselves, often.
                let value = match rng.random_range(0..4) {
                    0 => lo,
                    1 => hi,
                    _ => value,
                };
                values.push((v.name, value));
            }
            let name = model.name(&format!("random-{k}"));
            match configured(model, &import, &name, &values) {
                Some(mut inst) => {
                    assert_steppable(model, &mut inst, &format!("{name} {values:?}"));
                    accepted += 1;
                }
                None => {
                    if std::env::var_os("SHOW_REFUSALS").is_some() {
                        eprintln!("{name}: {:?}", messages_of(&name).last());
                    }
                    refused += 1
                }
            }
        }
        // Random extremes of every parameter at once are often unphysical
        // (refused, each with a message: `configured`), but many are not.
        eprintln!("{}: {accepted} accepted, {refused} refused", model.id());
        assert!(
            accepted >= 25,
            "{}: {accepted} accepted, {refused} refused",
            model.id()
        );
    }
}

#[test]
fn declared_min_and_max_are_exactly_the_accepted_range() {
    for model in models() {
        let import = model.import();
        let mut inst = import
            .instantiate_cs(&model.name("ranges"), false, false)
            .unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        let mut checked = 0;
        for v in &model.variables {
            let Some((min, max)) = v.range else { continue };
            if v.causality != Causality::Parameter && v.causality != Causality::Input {
                continue;
            }
            let vr = model.vr(v.name);
            let start = v.start.unwrap();
            for (inside, outside) in [(min, min.next_down()), (max, max.next_up())] {
                let (ok, bad) = match v.value_type {
                    ValueType::Real => (
                        inst.set_real(&[vr], &[inside]).is_ok(),
                        inst.set_real(&[vr], &[outside]).is_ok(),
                    ),
                    _ => (
                        inst.set_integer(&[vr], &[inside as i32]).is_ok(),
                        inst.set_integer(
                            &[vr],
                            &[(if inside == min { min - 1.0 } else { max + 1.0 }) as i32],
                        )
                        .is_ok(),
                    ),
                };
                assert!(
                    ok,
                    "{}: {} = {inside} is declared but refused",
                    model.id(),
                    v.name
                );
                assert!(
                    !bad,
                    "{}: {} = {outside} is outside the declared range but accepted",
                    model.id(),
                    v.name
                );
            }
            // Back to the start value, so that the next variable is tried alone.
            assert!(set_value(model, &mut inst, v.name, start));
            checked += 1;
            // The bodies' masses divide: 0 must not be declared.
            if ["body.mass", "shell.mass"].contains(&v.name) {
                assert!(min > 0.0, "{}: {} must not declare 0", model.id(), v.name);
            }
        }
        // Every settable real has a range (booleans have none).
        let unranged = model.names_where(|v| {
            matches!(v.causality, Causality::Parameter | Causality::Input)
                && v.value_type != ValueType::Boolean
                && v.range.is_none()
        });
        assert!(
            unranged.is_empty(),
            "{}: no range for {unranged:?}",
            model.id()
        );
        assert!(checked >= 5, "{}", model.id());
    }
}

/// An instance 250 driven steps into a run, and its serialized state.
fn mid_run(model: &Model, import: &Fmi2Import, name: &str) -> (InstanceCS, Vec<u8>) {
    let mut inst = model.started(import, name, &[]);
    for n in 0..250 {
        model.drive(&mut inst, n as f64 * H);
        inst.do_step(n as f64 * H, H, true).unwrap();
    }
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    (inst, bytes)
}

#[test]
fn every_single_bit_flip_of_a_state_is_refused_and_changes_nothing() {
    for model in models() {
        let import = model.import();
        let name = model.name("flips");
        let (mut inst, bytes) = mid_run(model, &import, &name);
        let (mut reference, _) = mid_run(model, &import, &model.name("flips-reference"));
        for bit in 0..bytes.len() * 8 {
            let mut corrupted = bytes.clone();
            corrupted[bit / 8] ^= 1 << (bit % 8);
            assert!(
                inst.deserialize_fmu_state(&corrupted).is_err(),
                "{}: flipping bit {bit} of {} bytes was accepted",
                model.id(),
                bytes.len()
            );
        }
        assert!(messages_of(&name)
            .iter()
            .all(|m| m.contains("fmi2DeSerializeFMUstate")));
        // The instance is as it was: it continues bit for bit like its twin.
        let mut watched = model.real_outputs();
        watched.push("time");
        for n in 250..300 {
            for i in [&mut inst, &mut reference] {
                model.drive(i, n as f64 * H);
                i.do_step(n as f64 * H, H, true).unwrap();
            }
            assert_eq!(
                model.bits(&mut inst, &watched),
                model.bits(&mut reference, &watched),
                "{}",
                model.id()
            );
        }
        // The intact bytes still restore.
        let state = inst.deserialize_fmu_state(&bytes).unwrap();
        FmiStatus::ok(inst.set_fmu_state(&state)).unwrap();
        assert_eq!(model.get(&mut inst, &["time"])[0], 0.25);
    }
}

#[test]
fn communication_points_off_by_more_than_rounding_are_refused() {
    for model in models() {
        let import = model.import();
        let name = model.name("slack");
        let mut inst = model.started(&import, &name, &[]);
        // A jump of 9 s with a 1000 s step, from t = 0.
        assert!(inst.do_step(9.0, 1e3, true).is_err());
        for n in 0..10 {
            inst.do_step(n as f64 * H, H, true).unwrap();
        }
        let now = model.get(&mut inst, &["time"])[0];
        for off in [0.005, -0.005, 0.009, 1e-6] {
            assert!(
                inst.do_step(now + off * H, H, true).is_err(),
                "off by {off} h"
            );
        }
        // Rounding is accepted: t0 + n h and t += h both land here within an ulp.
        inst.do_step(0.01 + 1e-18, H, true).unwrap();
        let messages = messages_of(&name);
        assert!(
            messages
                .iter()
                .any(|m| m
                    .contains("currentCommunicationPoint = 9 s does not match the FMU's time 0 s")),
            "{messages:?}"
        );
    }
}

#[test]
fn a_master_summing_ten_million_steps_naively_is_accepted() {
    // Once, for the first model: the tolerance is the generic layer's
    // (src/fmi2/clock.rs, the same code and numbers for every model; the
    // 10^6-step naive test in fmu_cosimulation runs for every model).
    let model = &models()[0];
    let import = model.import();
    let mut inst = model.started(&import, &model.name("naive-1e7"), &[]);
    let mut t = 0.0;
    for _ in 0..10_000_000 {
        inst.do_step(t, H, true).unwrap();
        t += H;
    }
    let time = model.get(&mut inst, &["time"])[0];
    assert!((time - 1e4).abs() < 1e-9, "{time}");
    // The master's own sum drifted far more than 16 ulps: the step-count
    // term of the tolerance is what accepts it.
    assert!((t - time).abs() > 16.0 * f64::EPSILON * 1e4, "{}", t - time);
}

/// Every running RMS of the model.
fn rms_names(model: &Model) -> Vec<&'static str> {
    model.names_where(|v| v.causality == Causality::Output && v.name.starts_with("rms."))
}

/// The models with running RMS outputs (every body model; not the drive).
fn rms_models() -> Vec<&'static Model> {
    let with_rms: Vec<&Model> = models()
        .iter()
        .filter(|m| !rms_names(m).is_empty())
        .collect();
    assert!(
        with_rms.len() >= 3,
        "the three body models have RMS outputs"
    );
    with_rms
}

/// Every RMS after running `steps` (step sizes) from the start, with the
/// driven inputs held constant when `held` (constant: the inputs do not
/// depend on the steps), else at their start values.
fn rms_after(
    model: &Model,
    import: &Fmi2Import,
    (name, held): (&str, bool),
    values: &[(&str, f64)],
    steps: &[f64],
) -> Vec<f64> {
    let name = model.name(name);
    let mut inst = configured(model, import, &name, values).expect("a valid configuration");
    if held {
        model.hold(&mut inst);
    }
    let mut t = 0.0;
    for h in steps {
        inst.do_step(t, *h, true).unwrap();
        t += h;
    }
    model.get(&mut inst, &rms_names(model))
}

/// Seeded uneven steps between 0.1 and 3 ms that end at `end`.
fn uneven_steps(end: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut steps = Vec::new();
    let mut t = 0.0;
    loop {
        let h: f64 = rng.random_range(1e-4..3e-3);
        if t + h >= end - 1e-4 {
            steps.push(end - t);
            return steps;
        }
        steps.push(h);
        t += h;
    }
}

fn assert_close(a: &[f64], b: &[f64], tolerance: f64, what: &str) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!(
            (x - y).abs() <= tolerance * y.abs(),
            "{what}: {a:?} vs {b:?}"
        );
    }
}

/// The start modes a model offers (1 rest, 2 periodic), or none.
fn start_modes(model: &Model) -> Vec<Vec<(&'static str, f64)>> {
    match model.has("start.mode") {
        true => vec![vec![("start.mode", 1.0)], vec![("start.mode", 2.0)]],
        false => vec![vec![]],
    }
}

#[test]
fn running_rms_does_not_depend_on_the_step_pattern() {
    // The RMS integral is exact over each step (docs/fmu.md: two masters
    // agree to 2e-13 relative); 1e-9 leaves room for the substepped ramps.
    let fixed = vec![H; 1000];
    let uneven = uneven_steps(1.0, 3);
    let mut with_tiny = fixed.clone();
    with_tiny.push(1e-16);
    for model in rms_models() {
        let import = model.import();
        for start in start_modes(model) {
            let what = format!("{} {start:?}", model.id());
            let a = rms_after(model, &import, ("rms-fixed", true), &start, &fixed);
            // Some RMS may be exactly 0 (the paper excitation is planar: no cabinet.Fz).
            assert!(
                a.iter().all(|x| *x >= 0.0) && a.iter().any(|x| *x > 0.0),
                "{what}: {a:?}"
            );
            let b = rms_after(model, &import, ("rms-uneven", true), &start, &uneven);
            let c = rms_after(model, &import, ("rms-tiny", true), &start, &with_tiny);
            let d = rms_after(model, &import, ("rms-long", true), &start, &[1.0]);
            assert_close(&b, &a, 1e-9, &format!("{what}: uneven steps"));
            assert_close(&c, &a, 1e-9, &format!("{what}: a final 1e-16 s step"));
            assert_close(&d, &a, 1e-9, &format!("{what}: one step"));
        }
    }
}

#[test]
fn rms_counts_from_its_start_time_inside_a_step() {
    // rms.startTime at 0.5 s falls inside the 0.4-0.6 s step: the FMU splits it.
    let start = [("rms.startTime", 0.5)];
    for model in rms_models() {
        let import = model.import();
        let long = rms_after(
            model,
            &import,
            ("rms-split", true),
            &start,
            &[0.4, 0.2, 0.5],
        );
        let fine = rms_after(
            model,
            &import,
            ("rms-split-fine", true),
            &start,
            &vec![H; 1100],
        );
        assert_close(
            &long,
            &fine,
            1e-9,
            &format!("{}: rms.startTime inside a step", model.id()),
        );
    }
}

// CompressorSuspension-specific.

#[test]
fn compressor_rms_on_the_periodic_steady_state_is_the_exact_steady_rms() {
    // 1 s is 50 whole crank periods, so the time average is the exact
    // steady-state RMS; from 0.5 s, 30 whole periods of 1.1 s.
    let model = model("CompressorSuspension");
    let import = model.import();
    let exact = steady_rms(&Physics::new(&presets::paper()).unwrap()).unwrap();
    let mut want = exact.sensor.to_vec();
    want.push(exact.objective);
    let a = rms_after(model, &import, ("rms-exact", false), &[], &[H; 1000]);
    assert_close(&a, &want, 1e-9, "exact steady state");
    let start = [("rms.startTime", 0.5)];
    let fine = rms_after(
        model,
        &import,
        ("rms-exact-from", false),
        &start,
        &[H; 1100],
    );
    assert_close(
        &fine[..3],
        &exact.sensor,
        1e-9,
        "30 whole periods after 0.5 s",
    );
}

#[test]
fn extreme_values_of_the_issue_are_refused_or_give_finite_steppable_models() {
    let model = model("CompressorSuspension");
    let import = model.import();
    let cases: &[&[(&str, f64)]] = &[
        &[("body.mass", 1e-300)],
        &[("body.Ixx", 1e-300)],
        &[("body.Izz", 1e-300)],
        &[("spring.C1", 1e-300)],
        &[("spring.C1", 1e-20)],
        &[("spring.mode", 2.0), ("spring.K", 5e-324)],
        &[("spring.mode", 2.0), ("spring.kLateral", 5e-324)],
        &[("mount.arrangement", 0.0), ("mount.a", 1e-300)],
        &[("crank.radius", 1e-300)],
        // In range one by one, together far too stiff for the body.
        &[
            ("body.mass", 1e-3),
            ("body.Ixx", 1e-9),
            ("body.Iyy", 1e-9),
            ("body.Izz", 1e-9),
            ("spring.mode", 2.0),
            ("spring.K", 1e7),
            ("spring.kLateral", 1e7),
        ],
        // A nearly singular inertia tensor.
        &[
            ("body.Ixx", 1.0),
            ("body.Iyy", 1.0),
            ("body.Ixy", 1.0 - 1e-15),
        ],
    ];
    let mut refused = 0;
    for (k, values) in cases.iter().enumerate() {
        let name = format!("extreme-{k}");
        match configured(model, &import, &name, values) {
            Some(mut inst) => assert_steppable(model, &mut inst, &name),
            None => refused += 1,
        }
    }
    assert_eq!(
        refused,
        cases.len(),
        "every case of the issue is unphysical"
    );
    let stiff = messages_of("extreme-9").join("\n");
    assert!(
        stiff.contains("highest natural frequency") && stiff.contains("body.mass = 0.001"),
        "{stiff}"
    );
}
