//! CompressorDrive against the physics library's `DriveCycle`: the speed,
//! its rate and the output derivatives at every communication point of a
//! two-cycle run (through the `fmi` crate and, for
//! fmi2GetRealOutputDerivatives, which that crate lacks, through the
//! project's importer), and the refusals of requests the FMU does not serve.

mod common;

use common::importer::{initialized, refs};
use common::model;
use compressor_physics::model::{presets, DriveCycle, Param};
use fmi::fmi2::instance::{CoSimulation, Common};
use suspension_master::Fmu;

/// A step that does not divide the switch times: the points fall anywhere.
const H: f64 = 7e-4;

/// Two cycles with a switch-off during the ramp of neither.
const SETTINGS: [(&str, f64); 3] = [
    ("drive.onTime", 1.0),
    ("drive.offTime", 0.6),
    ("drive.coastTimeConstant", 0.15),
];

fn library_cycle() -> DriveCycle {
    let mut params = presets::paper();
    for (name, value) in SETTINGS {
        params.set_named(name, value).unwrap();
    }
    params.set(Param::DriveCycles, 2.0).unwrap();
    DriveCycle::new(&params)
}

#[test]
fn speed_and_rate_are_the_closed_forms_at_every_point() {
    let m = model("CompressorDrive");
    let import = m.import();
    let mut inst = import.instantiate_cs("drive-run", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    for (name, value) in SETTINGS {
        inst.set_real(&[m.vr(name)], &[value]).unwrap();
    }
    inst.set_integer(&[m.vr("drive.cycles")], &[2]).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let cycle = library_cycle();
    let outputs = ["crank.speed", "crank.speedRate"];
    let steps = (4.0 / H) as usize;
    let mut coasting = 0;
    for n in 0..=steps {
        let t = n as f64 * H;
        let got = m.get(&mut inst, &outputs);
        let (speed, rate, _) = cycle.at(t);
        // The FMU's time is a compensated sum of the steps, the library's n H:
        // they differ by rounding, which moves the speed by |f'| * 1e-15 s.
        let slack = 1e-12 * (1.0 + rate.abs());
        assert!((got[0] - speed).abs() <= slack, "t {t}: {} {speed}", got[0]);
        assert!((got[1] - rate).abs() <= slack + 1e-12 * rate.abs(), "t {t}");
        coasting += usize::from(rate < 0.0);
        if n < steps {
            inst.do_step(t, H, true).unwrap();
        }
    }
    // The run went through both coast-downs and the tail after the last.
    assert!(coasting as f64 * H > 2.0 * 0.6 + 0.3, "{coasting}");
}

#[test]
fn output_derivatives_are_the_rate_and_its_rate() {
    let m = model("CompressorDrive");
    let fmu = Fmu::open(m.path()).unwrap();
    let mut s = initialized(&fmu, "drive-derivatives", &[]);
    let vrs = refs(&fmu, &["crank.speed", "crank.speedRate"]);
    let cycle = DriveCycle::new(&presets::paper());
    // Points on the ramp, at speed, exactly at switch-off (the rate of the
    // coast-down that begins there) and coasting: binary fractions, so that
    // every step and every time is exact.
    let mut t = 0.0;
    for target in [0.125, 3.0, 6.0, 6.0625, 7.5] {
        s.step(t, target - t).unwrap();
        t = target;
        let mut first = [0.0; 2];
        s.output_derivatives(&vrs, 1, &mut first).unwrap();
        let want = [cycle.rate(t), cycle.rate_of_rate(t)];
        for (got, want) in first.iter().zip(want) {
            assert!((got - want).abs() <= 1e-9 * (1.0 + want.abs()), "t {t}");
        }
    }
}

#[test]
fn derivative_requests_it_cannot_serve_are_refused_with_the_reason() {
    let m = model("CompressorDrive");
    let fmu = Fmu::open(m.path()).unwrap();
    let mut s = initialized(&fmu, "drive-refusals", &[]);
    let mut out = [0.0];
    let speed = refs(&fmu, &["crank.speed"]);
    let second = s.output_derivatives(&speed, 2, &mut out).unwrap_err();
    assert!(
        second
            .to_string()
            .contains("order 2 of crank.speed is out of range: valid is [1, 1]"),
        "{second}"
    );
    let parameter = refs(&fmu, &["drive.onTime"]);
    let not_output = s.output_derivatives(&parameter, 1, &mut out).unwrap_err();
    assert!(
        not_output
            .to_string()
            .contains("drive.onTime is not a continuous output"),
        "{not_output}"
    );
    // A model without output derivatives says so.
    let compressor = Fmu::open(model("CompressorSuspension").path()).unwrap();
    let mut c = initialized(&compressor, "no-derivatives", &[]);
    let sensor = refs(&compressor, &["sensor.ax"]);
    let none = c.output_derivatives(&sensor, 1, &mut out).unwrap_err();
    assert!(
        none.to_string().contains("maxOutputDerivativeOrder is 0"),
        "{none}"
    );
}

#[test]
fn drive_parameters_out_of_range_are_refused_with_the_range() {
    let m = model("CompressorDrive");
    let import = m.import();
    let mut inst = import.instantiate_cs("drive-range", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    assert!(inst.set_real(&[m.vr("drive.rampTime")], &[0.0]).is_err());
    let log = common::messages_of("drive-range");
    assert!(
        log.iter()
            .any(|l| l.contains("drive.rampTime = 0 is out of range: valid is [0.001, 60] s")),
        "{log:?}"
    );
    assert!(inst.set_integer(&[m.vr("drive.cycles")], &[0]).is_err());
}
