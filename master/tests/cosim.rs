//! The co-simulation master on the refrigerator system (docs/cosim.md):
//! the committed package files are the generated ones, the plan orders the
//! components as the model structures demand, the schemes converge to the
//! exact coupled solution at the order the convergence study shows, and bad
//! systems are refused with one line naming both ends.

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use compressor_physics::model::{presets, DriveCycle};
use suspension_master::cosim::study::{self, reference, reference_at, run_scheme, Scheme};
use suspension_master::cosim::{
    Algorithm, CoSimulation, CosimOptions, SeriesObserver, SspPackage, DEFAULT_TOLERANCE,
};
use suspension_master::package::ssp::REFRIGERATOR;
use suspension_master::MasterError;

/// The refrigerator package built from this test binary's FMUs.
fn package_path() -> &'static Path {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| common::system_package(&REFRIGERATOR, "refrigerator.ssp"))
}

#[test]
fn committed_package_files_are_the_generated_ones() {
    common::assert_committed(
        &REFRIGERATOR,
        "refrigerator",
        "target/release/suspension build-ssp --write-files systems/refrigerator",
    );
}

#[test]
fn the_plan_steps_the_state_outputs_first_and_sets_the_shell_before_the_compressor() {
    let package = SspPackage::open(package_path()).unwrap();
    let master = CoSimulation::new(&package).unwrap();
    let plan = master.plan();
    let index = |name: &str| plan.names.iter().position(|n| n == name).unwrap();
    let (drive, compressor, shell) = (index("motor"), index("compressor"), index("housing"));
    let position = |order: &[usize], k: usize| order.iter().position(|x| *x == k).unwrap();
    // base.* depends directly on the compressor's shell.* inputs: those are
    // set (and base.* read again) before base.* goes into the shell.
    assert!(position(&plan.signal_order, compressor) < position(&plan.signal_order, shell));
    // The drive's speed and the shell's motion are states: they step first.
    assert!(position(&plan.step_order, drive) < position(&plan.step_order, compressor));
    assert!(position(&plan.step_order, shell) < position(&plan.step_order, compressor));
    assert_eq!(plan.links.len(), 2 + 6 + 12);
    assert!(plan
        .links
        .iter()
        .all(|l| l.factor == 1.0 && l.offset == 0.0));
}

/// Errors (cabinet RMS, shell peak) of `scheme` at the steps `hs`.
fn errors(scheme: Scheme, hs: &[f64]) -> Vec<(f64, f64)> {
    let package = SspPackage::open(package_path()).unwrap();
    let params = presets::paper();
    let windows = study::windows(&DriveCycle::new(&params));
    let stop = windows[2].2;
    let finest = hs.iter().copied().fold(f64::INFINITY, f64::min);
    let exact = reference(&params, stop, finest).unwrap();
    hs.iter()
        .map(|h| {
            run_scheme(&package, scheme, *h, stop, &windows)
                .unwrap()
                .errors(&reference_at(&exact, finest, *h, &windows))
        })
        .collect()
}

#[test]
fn extrapolating_schemes_converge_at_second_order_as_the_study_predicts() {
    // The study (docs/cosim.md) finds order 2 from 1 ms down: the error at
    // 1 ms is then four times that at 0.5 ms. Predicted from the two finer
    // steps' observed order, it must hold to 25 %.
    let hs = [1e-3, 5e-4, 2.5e-4];
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let scheme = Scheme {
            algorithm,
            extrapolate: true,
        };
        let e = errors(scheme, &hs);
        for pick in [|e: &(f64, f64)| e.0, |e: &(f64, f64)| e.1] {
            let (e1, e2, e3) = (pick(&e[0]), pick(&e[1]), pick(&e[2]));
            let order = (e2 / e3).log2();
            assert!(
                (1.7..2.3).contains(&order),
                "{}: order {order}",
                scheme.name()
            );
            let predicted = e2 * 2f64.powf(order);
            assert!(
                (e1 - predicted).abs() <= 0.25 * predicted,
                "{}: {e1} at 1 ms, predicted {predicted}",
                scheme.name()
            );
            // And small: below 10 % at 1 ms, 0.5 % at 0.25 ms.
            assert!(e1 < 0.1 && e3 < 5e-3, "{}: {e:?}", scheme.name());
        }
    }
}

#[test]
fn plain_jacobi_converges_at_first_order_with_the_crank_rate_connected() {
    // Jacobi without extrapolation holds the shell motion and the load over
    // each step and sets no input derivative, so the compressor's speed
    // ramps at the connected crank.speedRate: both the start's cabinet force
    // RMS and the shell's peak acceleration converge at first order
    // (docs/cosim.md). A zero derivative for the held crank.speed would drop
    // the crank acceleration's force and leave the cabinet force 18 % off at
    // every step.
    let e = errors(
        Scheme {
            algorithm: Algorithm::Jacobi,
            extrapolate: false,
        },
        &[1e-3, 5e-4, 2.5e-4],
    );
    assert!(e[0].0 < 0.01, "{e:?}");
    for pick in [|e: &(f64, f64)| e.0, |e: &(f64, f64)| e.1] {
        let order = (pick(&e[1]) / pick(&e[2])).log2();
        assert!((0.7..1.3).contains(&order), "{e:?}");
    }
}

/// A copy of the package's files in a folder, with `edit` applied to its `.ssd`.
fn edited_system(name: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    common::edited_system(&REFRIGERATOR, name, edit)
}

/// A copy of the package's files in a folder, each `(path, text)` through `edit`.
fn edited_files(name: &str, edit: impl Fn(&str, &str) -> String) -> PathBuf {
    common::edited_package(&REFRIGERATOR, name, edit)
}

fn refusal(dir: &Path) -> String {
    match SspPackage::open(dir).and_then(|p| CoSimulation::new(&p).map(|_| ())) {
        Ok(()) => panic!("{} was accepted", dir.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn units_that_do_not_match_are_refused_naming_both_ends() {
    // A unit the .ssd declares must be the FMU's own.
    let rpm = edited_system("ssp-rpm", |ssd| {
        ssd.replacen(
            r#"<ssd:Connector name="crank.speed" kind="input">
            <ssc:Real unit="Hz"/>"#,
            r#"<ssd:Connector name="crank.speed" kind="input">
            <ssc:Real unit="rpm"/>"#,
            1,
        )
    });
    let message = refusal(&rpm);
    assert!(
        message.contains("connection motor.crank.speed -> compressor.crank.speed")
            && message.contains("the .ssd declares compressor.crank.speed in rpm, the FMU in Hz"),
        "{message}"
    );
    // Between FMUs, a speed cannot become a force.
    let force = edited_system("ssp-hz-to-newton", |ssd| {
        ssd.replacen(
            r#"endElement="compressor" endConnector="crank.speed""#,
            r#"endElement="housing" endConnector="load.Fx""#,
            1,
        )
    });
    let message = refusal(&force);
    assert!(
        message.contains("connection motor.crank.speed -> housing.load.Fx")
            && message.contains("units 'Hz' and 'N' are incompatible"),
        "{message}"
    );
}

#[test]
fn a_connection_written_from_the_input_is_read_from_the_output() {
    // SSP 1.0: start and end do not give the data's direction.
    let dir = edited_system("ssp-reversed", |ssd| {
        ssd.replacen(
            r#"startElement="motor" startConnector="crank.speed" endElement="compressor" endConnector="crank.speed""#,
            r#"startElement="compressor" startConnector="crank.speed" endElement="motor" endConnector="crank.speed""#,
            1,
        )
    });
    let reversed = SspPackage::open(&dir).unwrap();
    let original = SspPackage::open(package_path()).unwrap();
    let links = |p: &SspPackage| CoSimulation::new(p).unwrap().plan().links.clone();
    let (mut a, mut b) = (links(&reversed), links(&original));
    a.sort_by(|x, y| (&x.input, x.target).cmp(&(&y.input, y.target)));
    b.sort_by(|x, y| (&x.input, x.target).cmp(&(&y.input, y.target)));
    assert_eq!(a, b);
}

#[test]
fn bad_connections_are_refused_with_both_ends() {
    let cases: [(&str, &str, &str, &str); 4] = [
        (
            "ssp-integer-connector",
            r#"<ssd:Connector name="load.Fx" kind="input">
            <ssc:Real unit="N"/>"#,
            r#"<ssd:Connector name="load.Fx" kind="input">
            <ssc:Integer/>"#,
            "connection compressor.base.Fx -> housing.load.Fx: the .ssd declares housing.load.Fx as Integer, the FMU as Real",
        ),
        (
            "ssp-unknown-variable",
            r#"endConnector="load.Fx""#,
            r#"endConnector="load.Fq""#,
            "unknown variable 'load.Fq', did you mean 'load.Fx'?",
        ),
        (
            "ssp-output-to-output",
            r#"startElement="motor" startConnector="crank.speed" endElement="compressor" endConnector="crank.speed""#,
            r#"startElement="motor" startConnector="crank.speed" endElement="compressor" endConnector="sensor.ax""#,
            "compressor.sensor.ax is not an input",
        ),
        (
            "ssp-unknown-component",
            r#"startElement="motor""#,
            r#"startElement="pump""#,
            "the component 'pump', which the system does not have",
        ),
    ];
    for (name, from, to, expected) in cases {
        let dir = edited_system(name, |ssd| ssd.replacen(from, to, 1));
        let message = refusal(&dir);
        assert!(message.contains(expected), "{name}: {message}");
        assert!(!message.contains('\n'), "{message}");
    }
}

#[test]
fn a_component_that_fails_stops_the_run_with_its_name_and_message() {
    // A crank radius beyond the rod's length: each value is in its range,
    // the compressor refuses the combination when initialisation ends.
    let dir = edited_files("ssp-bad-crank", |path, text| {
        if path.ends_with("compressor.ssv") {
            let radius = text.find(r#"name="crank.radius""#).unwrap();
            let value = radius + text[radius..].find("value=").unwrap();
            let end = value + text[value + 7..].find('"').unwrap() + 8;
            format!("{}value=\"0.05\"{}", &text[..value], &text[end..])
        } else {
            text.to_string()
        }
    });
    let package = SspPackage::open(&dir).unwrap();
    let mut master = CoSimulation::new(&package).unwrap();
    let options = CosimOptions {
        start: 0.0,
        stop: 0.01,
        step: 1e-3,
        algorithm: Algorithm::GaussSeidel,
        extrapolate: false,
        record: vec!["housing.cabinet.Fz".to_string()],
        tolerance: DEFAULT_TOLERANCE,
    };
    let err = master
        .run(&options, &mut SeriesObserver::default())
        .unwrap_err();
    let MasterError::Component { component, .. } = &err else {
        panic!("{err}");
    };
    assert_eq!(component, "compressor", "{err}");
    assert!(err.to_string().contains("crank"), "{err}");
}

#[test]
fn no_variable_name_has_a_part_named_like_its_component_or_system() {
    // OMSimulator (3.0) maps a parameter of an .ssv bound to a component by
    // dropping every part of its name that also names a part of the
    // component's path: `drive.nominalSpeed` in component `drive` became the
    // unknown `drive.nominalSpeed` of the system and the run crashed.
    for c in REFRIGERATOR.components {
        let entry = compressor_suspension::export::by_identifier(c.model).unwrap();
        for v in (entry.variables)() {
            for part in v.name.split('.') {
                assert!(
                    part != c.name && part != REFRIGERATOR.name && part != "root",
                    "component {}: variable {} has the part {part}",
                    c.name,
                    v.name
                );
            }
        }
    }
}

#[test]
fn a_component_fed_back_through_its_own_state_output_runs() {
    // The compressor's own displacement into its shell input: a loop
    // through a state (cg.x depends on no input), so no algebraic loop. It
    // runs (it panicked once, reading its source among the others).
    let dir = edited_system("self-fed", common::fed_back_from_its_own_state);
    let package = SspPackage::open(&dir).unwrap();
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        for extrapolate in [false, true] {
            let options = CosimOptions {
                start: 0.0,
                stop: 0.3,
                step: 1e-3,
                algorithm,
                extrapolate,
                record: vec![
                    "compressor.cg.x".to_string(),
                    "compressor.shell.x".to_string(),
                ],
                tolerance: DEFAULT_TOLERANCE,
            };
            let mut observer = SeriesObserver::default();
            CoSimulation::new(&package)
                .unwrap()
                .run(&options, &mut observer)
                .unwrap();
            let series = observer.series;
            let (cg, shell) = (series.columns[0].clone(), series.columns[1].clone());
            assert!(cg.iter().all(|x| x.is_finite()) && cg.iter().any(|x| *x != 0.0));
            // Each communication point sets the input from the output.
            for n in 1..cg.len() {
                assert_eq!(shell[n], cg[n], "{algorithm:?} {extrapolate}: point {n}");
            }
        }
    }
}
