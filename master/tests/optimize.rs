//! `suspension optimize` end to end: the GA against an exhaustive grid, the
//! FMU against the library, feasibility, Pareto fronts.

#[path = "../../tests/common/mod.rs"]
mod common;

use compressor_physics::model::paper::table5;
use compressor_physics::model::{presets, steady_rms, Compressor, Param};
use compressor_physics::optimize::spring::{
    default_variables, paper_settings, Constraint, Limits, Objective, Problem,
};
use compressor_physics::optimize::{Outcome, Settings};
use suspension_master::optimize::{Evaluator, Optimisation};
use suspension_master::Fmu;

/// The spring problem over the paper-design compressor with `fixed`
/// variables pinned and the spring constraints given.
fn problem(fixed: &[(Param, f64)], constraints: &[Constraint], limits: Limits) -> Problem {
    let mut variables = default_variables();
    for (param, value) in fixed {
        let v = variables.iter_mut().find(|v| v.param == *param).unwrap();
        v.gene.lo = *value;
        v.gene.hi = *value;
    }
    Problem::new(
        presets::load("paper-design").unwrap(),
        variables,
        constraints.to_vec(),
        limits,
        Objective::SensorRms,
    )
    .unwrap()
}

fn settings(problem: &Problem, seed: u64, generations: Option<usize>) -> Settings {
    let mut s = paper_settings(problem.free_variables(), seed);
    s.generations = generations.unwrap_or(s.generations);
    s
}

fn optimise(problem: &Problem, settings: &Settings, pareto: bool, evaluator: Evaluator) -> Outcome {
    Optimisation {
        problem,
        settings,
        pareto,
        threads: 2,
    }
    .run(evaluator, |_| {})
    .unwrap()
}

const SPRING: [Constraint; 4] = [
    Constraint::Index,
    Constraint::Buckling,
    Constraint::Safety,
    Constraint::Sag,
];

/// (Eq. 17, Na, material, arrangement) of a genome in default gene order.
fn found(problem: &Problem, genes: &[f64]) -> (f64, i64, String, String) {
    let p = problem.parameters(genes).unwrap();
    (
        steady_rms(&Compressor::new(&p).unwrap()).unwrap().objective,
        genes[2] as i64,
        p.display(Param::SpringMaterial),
        p.display(Param::MountArrangement),
    )
}

/// Fixed wire, coil diameter and closing index: 13 coil counts x 4
/// materials x 4 arrangements = 208 designs, few enough to enumerate.
const SMALL: [(Param, f64); 3] = [
    (Param::SpringWireDiameter, 1.8e-3),
    (Param::SpringCoilDiameter, 14e-3),
    (Param::SpringClosingIndex, 1.28),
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
                let model = Compressor::new(&p).unwrap();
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
    let small = problem(&SMALL, &SPRING, Limits::default());
    for seed in 1..=5 {
        let outcome = optimise(
            &small,
            &settings(&small, seed, None),
            false,
            Evaluator::Library,
        );
        let best_genes = outcome.best.expect("a feasible design").genes;
        let got = found(&small, &best_genes);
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
        assert_eq!(small.evaluate(&best_genes).violation, 0.0);
    }
}

#[test]
fn through_the_fmu_the_ga_reaches_the_same_optimum() {
    let fmu = Fmu::open(common::fmu()).unwrap();
    let small = problem(&SMALL, &SPRING, Limits::default());
    let s = settings(&small, 3, None);
    let library = optimise(&small, &s, false, Evaluator::Library);
    let through = optimise(&small, &s, false, Evaluator::Fmu(&fmu));
    let library = found(&small, &library.best.unwrap().genes);
    let through = found(&small, &through.best.unwrap().genes);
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
    let full = problem(&[], &SPRING, Limits::default());
    let outcome = optimise(
        &full,
        &settings(&full, 1, Some(80)),
        false,
        Evaluator::Library,
    );
    let genes = outcome.best.expect("a feasible design").genes;
    // The constraints checked independently of the optimiser, on the model.
    let model = Compressor::new(&full.parameters(&genes).unwrap()).unwrap();
    let d = model.spring.design.unwrap();
    assert!((4.0..=12.0).contains(&d.index), "index {}", d.index);
    assert!(d.buckling_margin >= 0.0);
    assert!(d.safety_factor >= 1.0);
    assert!(model.spring.static_sag <= 10e-3);
    // The paper's own optimum (Table 5) breaks the buckling and safety limits.
    assert!(full.evaluate(&table5::OPTIMUM.values()).violation > 0.0);
    // Index above 12 everywhere: nothing feasible.
    let mut variables = default_variables();
    variables[0].gene.lo = 0.8e-3;
    variables[0].gene.hi = 0.9e-3;
    variables[1].gene.lo = 19e-3;
    variables[1].gene.hi = 20e-3;
    let impossible = Problem::new(
        presets::load("paper-design").unwrap(),
        variables,
        SPRING.to_vec(),
        Limits::default(),
        Objective::SensorRms,
    )
    .unwrap();
    let outcome = optimise(
        &impossible,
        &settings(&impossible, 1, Some(20)),
        false,
        Evaluator::Library,
    );
    assert!(outcome.best.is_none());
    assert!(outcome.closest.evaluation.violation > 0.0);
}

#[test]
fn pareto_front_is_feasible_and_non_dominated() {
    let full = problem(&[], &SPRING, Limits::default());
    let outcome = optimise(
        &full,
        &settings(&full, 1, Some(60)),
        true,
        Evaluator::Library,
    );
    let points: Vec<(f64, f64)> = outcome
        .front
        .iter()
        .map(|i| {
            // The front's objectives are the design's, recomputed here.
            let e = full.evaluate(&i.genes);
            assert_eq!(e.violation, 0.0);
            assert_eq!(
                (e.sensor_rms, e.force_rms),
                (i.evaluation.objectives[0], i.evaluation.objectives[1])
            );
            (e.sensor_rms, e.force_rms)
        })
        .collect();
    assert!(points.len() >= 3, "{points:?}");
    for a in &points {
        for b in &points {
            let dominates = b.0 <= a.0 && b.1 <= a.1 && (b.0 < a.0 || b.1 < a.1);
            assert!(!dominates, "{b:?} dominates {a:?}");
        }
    }
}

#[test]
fn the_run_up_excursion_constraint_keeps_the_optimum_inside_the_clearance() {
    use compressor_physics::model::{simulate, SpeedProfile, StartMode};
    let clearance = 0.15e-3;
    let limits = Limits {
        clearance,
        ..Limits::default()
    };
    let small_ga = |problem: &Problem, evaluator| {
        let mut s = settings(problem, 1, Some(6));
        s.population = 12;
        s.elites = 2;
        optimise(problem, &s, false, evaluator)
    };
    let excursion = problem(&[], &[Constraint::Excursion], limits);
    let genes = small_ga(&excursion, Evaluator::Library)
        .best
        .expect("a feasible design")
        .genes;
    let p = excursion.parameters(&genes).unwrap();
    let model = Compressor::new(&p).unwrap();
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
    // Through the FMU the run-up is the FMU's own (the crank speed ramped
    // exactly by input derivatives); its optimum keeps the library's clearance.
    let fmu = Fmu::open(common::fmu()).unwrap();
    let through = small_ga(&excursion, Evaluator::Fmu(&fmu))
        .best
        .expect("a feasible design");
    let p = excursion.parameters(&through.genes).unwrap();
    let library_peak = excursion.run_up_excursion(&p).unwrap();
    assert!(library_peak <= clearance, "{library_peak} > {clearance}");
    let tight = problem(
        &[],
        &[Constraint::Excursion],
        Limits {
            clearance: 1e-7,
            ..Limits::default()
        },
    );
    assert!(small_ga(&tight, Evaluator::Library).best.is_none());
}
