//! GA benchmark: `cargo bench --bench optimize`.
//!
//! Prints the wall time of the paper-sized GA (six variables, population 50,
//! generation limit 600, tolerance 1e-7, 50 stall generations, bounds only)
//! with the library's exact objective and through the FMU in time domain,
//! called as a library (no process start-up, no FMU extraction timed).

use std::path::PathBuf;
use std::time::Instant;

use compressor_physics::model::presets;
use compressor_physics::optimize::spring::{
    default_variables, paper_settings, Limits, Objective, Problem,
};
use suspension_master::optimize::{Evaluator, Optimisation};
use suspension_master::{package, pool, Fmu};

fn main() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench-optimize.fmu");
    package::build_fmu(
        &package::default_library().expect("cargo built the FMU library"),
        &path,
    )
    .expect("the FMU packages");
    let fmu = Fmu::open(&path).expect("the FMU opens");
    let problem = Problem::new(
        presets::load("paper-design").expect("the preset loads"),
        default_variables(),
        Vec::new(),
        Limits::default(),
        Objective::SensorRms,
    )
    .expect("the paper's problem");
    let settings = paper_settings(problem.free_variables(), 1);
    let ga = Optimisation {
        problem: &problem,
        settings: &settings,
        pareto: false,
        threads: pool::all_cores(),
    };
    for (label, evaluator) in [
        ("library objective", Evaluator::Library),
        ("through the FMU", Evaluator::Fmu(&fmu)),
    ] {
        let mut best = f64::INFINITY;
        let mut generations = 0;
        for _ in 0..3 {
            let start = Instant::now();
            let outcome = ga.run(evaluator, |_| {}).expect("the GA runs");
            best = best.min(start.elapsed().as_secs_f64());
            generations = outcome.history.len() - 1;
        }
        println!(
            "paper-sized GA, {label:<18}: {best:6.3} s wall (best of 3, {generations} generations)"
        );
    }
}
