//! `suspension optimize` end to end: the GA against an exhaustive grid, the
//! FMU against the library, feasibility, Pareto fronts.

mod common;

use std::process::Command;

use compressor_suspension::model::{presets, steady_rms, Model, Param};

fn optimize(args: &[&str]) -> Result<serde_json::Value, String> {
    let out = Command::new(env!("CARGO_BIN_EXE_suspension"))
        .arg("optimize")
        .args(args)
        .output()
        .expect("suspension runs");
    if out.status.success() {
        Ok(serde_json::from_slice(&out.stdout).expect("JSON"))
    } else {
        Err(String::from_utf8_lossy(&out.stderr).to_string())
    }
}

/// Fixed wire, coil diameter and closing index: 13 coil counts x 4
/// materials x 4 arrangements = 208 designs, few enough to enumerate.
const SMALL: [&str; 6] = [
    "--fix",
    "spring.d=1.8e-3",
    "--fix",
    "spring.D=14e-3",
    "--fix",
    "spring.xi=1.28",
];

/// The feasible designs of the small problem by enumeration, with the
/// constraints written out independently of the optimiser.
fn exhaustive() -> Vec<(f64, i64, String, String)> {
    let mut feasible_designs = Vec::new();
    let mut p = presets::load("paper-design").unwrap();
    p.set(Param::SpringWireDiameter, 1.8e-3).unwrap();
    p.set(Param::SpringCoilDiameter, 14e-3).unwrap();
    p.set(Param::SpringClosingIndex, 1.28).unwrap();
    for na in 3..=15 {
        for material in 1..=4 {
            for arrangement in 1..=4 {
                p.set(Param::SpringActiveCoils, f64::from(na)).unwrap();
                p.set(Param::SpringMaterial, f64::from(material)).unwrap();
                p.set(Param::MountArrangement, f64::from(arrangement))
                    .unwrap();
                let model = Model::new(&p).unwrap();
                let d = model.spring.design.unwrap();
                let feasible = (4.0..=12.0).contains(&d.index)
                    && d.buckling_margin >= 0.0
                    && d.safety_factor >= 1.0
                    && model.spring.static_sag <= 10e-3;
                let j = steady_rms(&model).unwrap().objective;
                if feasible {
                    feasible_designs.push((
                        j,
                        i64::from(na),
                        p.display(Param::SpringMaterial),
                        p.display(Param::MountArrangement),
                    ));
                }
            }
        }
    }
    feasible_designs
}

fn found(v: &serde_json::Value) -> (f64, i64, String, String) {
    let o = &v["optimum"];
    (
        o["objective"].as_f64().unwrap(),
        o["variables"]["spring.Na"].as_i64().unwrap(),
        o["variables"]["spring.material"]
            .as_str()
            .unwrap()
            .to_string(),
        o["variables"]["mount.arrangement"]
            .as_str()
            .unwrap()
            .to_string(),
    )
}

#[test]
fn the_ga_finds_the_exhaustive_optimum_from_five_seeds() {
    let designs = exhaustive();
    let best = designs.iter().map(|d| d.0).fold(f64::INFINITY, f64::min);
    assert!(best.is_finite(), "the small problem has feasible designs");
    // Chrome-vanadium and chrome-silicon share G, so designs can tie exactly.
    let optimal: Vec<_> = designs
        .iter()
        .filter(|d| d.0 <= best * (1.0 + 1e-12))
        .collect();
    for seed in ["1", "2", "3", "4", "5"] {
        let mut args = SMALL.to_vec();
        args.extend(["--seed", seed, "--json"]);
        let v = optimize(&args).unwrap();
        let got = found(&v);
        assert!(
            (got.0 - best).abs() < 1e-12 * best,
            "seed {seed}: {} vs {best}",
            got.0
        );
        assert!(
            optimal
                .iter()
                .any(|d| (d.1, &d.2, &d.3) == (got.1, &got.2, &got.3)),
            "seed {seed}: {got:?} is not among the optimal {optimal:?}"
        );
        assert_eq!(v["optimum"]["feasible"], true);
    }
}

#[test]
fn through_the_fmu_the_ga_reaches_the_same_optimum() {
    let fmu = common::fmu().to_str().unwrap().to_string();
    let mut args = SMALL.to_vec();
    args.extend(["--json", "--seed", "3"]);
    let library = found(&optimize(&args).unwrap());
    args.extend(["--through-fmu", fmu.as_str()]);
    let through = found(&optimize(&args).unwrap());
    // Ties (equal-G materials) may break either way at rounding level.
    assert_eq!((library.1, &library.3), (through.1, &through.3));
    // One crank period from the periodic start gives the exact RMS.
    assert!(
        (library.0 - through.0).abs() < 1e-6 * library.0,
        "{} vs {}",
        library.0,
        through.0
    );
}

#[test]
fn the_reported_optimum_is_feasible_and_an_impossible_problem_says_so() {
    let v = optimize(&["--json", "--generations", "80"]).unwrap();
    let o = &v["optimum"];
    assert_eq!(o["feasible"], true);
    let s = &o["spring"];
    assert!((4.0..=12.0).contains(&s["C"].as_f64().unwrap()));
    assert!(s["bucklingMargin"].as_f64().unwrap() >= 0.0);
    assert!(s["safetyFactor"].as_f64().unwrap() >= 1.0);
    assert!(s["sag"].as_f64().unwrap() <= 10e-3);
    // The paper's own optimum breaks the buckling and safety limits.
    assert_eq!(v["paper_optimum"]["feasible"], false);
    // Index above 12 everywhere: nothing feasible.
    let err = optimize(&[
        "--bound",
        "spring.d=0.8e-3:0.9e-3",
        "--bound",
        "spring.D=19e-3:20e-3",
        "--generations",
        "20",
        "--json",
    ])
    .unwrap_err();
    assert!(err.contains("no feasible design found"), "{err}");
    assert_eq!(err.lines().count(), 1);
}

#[test]
fn pareto_front_is_feasible_and_non_dominated() {
    let front = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("front.csv");
    optimize(&[
        "--pareto",
        "--generations",
        "60",
        "--json",
        "--front",
        front.to_str().unwrap(),
    ])
    .unwrap();
    let text = std::fs::read_to_string(&front).unwrap();
    let points: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (c[c.len() - 2], c[c.len() - 1])
        })
        .collect();
    assert!(points.len() >= 3, "{text}");
    for a in &points {
        for b in &points {
            let dominates = b.0 <= a.0 && b.1 <= a.1 && (b.0 < a.0 || b.1 < a.1);
            assert!(!dominates, "{b:?} dominates {a:?}");
        }
    }
}

#[test]
fn bad_options_are_one_line_errors() {
    for (args, expect) in [
        (vec!["--fix", "spring.q=1"], "not a design variable"),
        (vec!["--fix", "spring.material=brass"], "is not one of"),
        (vec!["--bound", "spring.d=1e-3"], "expected NAME=LO:HI"),
        (
            vec!["--bound", "spring.d=1e-3:9e-3"],
            "outside the valid range",
        ),
        (vec!["--constraints", "comfort"], "not one of index"),
        (vec!["--objective", "cost"], "one of eq17, force, weighted"),
        (vec!["--population", "2"], "--population 2"),
    ] {
        let err = optimize(&args).unwrap_err();
        assert!(err.contains(expect), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn the_run_up_excursion_constraint_keeps_the_optimum_inside_the_clearance() {
    use compressor_suspension::model::{simulate, SpeedProfile, StartMode};
    let clearance = 0.15e-3;
    let text = clearance.to_string();
    let args = [
        "--constraints",
        "excursion",
        "--clearance",
        text.as_str(),
        "--population",
        "12",
        "--generations",
        "6",
        "--json",
    ];
    let v = optimize(&args).unwrap();
    let o = &v["optimum"]["variables"];
    let mut p = presets::load("paper-design").unwrap();
    p.set(Param::SpringWireDiameter, o["spring.d"].as_f64().unwrap())
        .unwrap();
    p.set(Param::SpringCoilDiameter, o["spring.D"].as_f64().unwrap())
        .unwrap();
    p.set(Param::SpringActiveCoils, o["spring.Na"].as_f64().unwrap())
        .unwrap();
    p.set(Param::SpringClosingIndex, o["spring.xi"].as_f64().unwrap())
        .unwrap();
    p.set_text(
        Param::SpringMaterial,
        o["spring.material"].as_str().unwrap(),
    )
    .unwrap();
    p.set_text(
        Param::MountArrangement,
        o["mount.arrangement"].as_str().unwrap(),
    )
    .unwrap();
    let model = Model::new(&p).unwrap();
    let run = simulate(
        &model,
        SpeedProfile::run_up(50.0, 1.0),
        StartMode::Rest,
        1e-3,
        2.0,
    )
    .unwrap();
    let peak = run.peak_mount_excursion(&model);
    assert!(peak <= clearance, "{peak} > {clearance}");
    let err = optimize(&[
        "--constraints",
        "excursion",
        "--clearance",
        "1e-7",
        "--population",
        "8",
        "--generations",
        "2",
        "--json",
    ])
    .unwrap_err();
    assert!(err.contains("no feasible design"), "{err}");
}
