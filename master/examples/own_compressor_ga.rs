//! The spring GA on a compressor of one's own: a heavier body with a higher
//! CG than the paper's, minimising the force on the shell under the spring
//! constraints, evaluated with the library's exact steady state.
//!
//! `cargo run --release -p suspension-master --example own_compressor_ga`

use compressor_physics::model::{presets, Param};
use compressor_physics::optimize::spring::{
    default_variables, paper_settings, Constraint, Limits, Objective, Problem,
};
use suspension_master::optimize::{Evaluator, Optimisation};
use suspension_master::{pool, MasterError};

fn main() {
    if let Err(e) = example() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn example() -> Result<(), MasterError> {
    let mut compressor = presets::load("paper-design")?;
    compressor.set(Param::BodyMass, 7.2)?;
    compressor.set(Param::BodyCgHeight, 0.065)?;
    let problem = Problem::new(
        compressor,
        default_variables(),
        vec![
            Constraint::Index,
            Constraint::Buckling,
            Constraint::Safety,
            Constraint::Sag,
        ],
        Limits::default(),
        Objective::Force,
    )?;
    let mut settings = paper_settings(problem.free_variables(), 7);
    settings.generations = 120;
    let outcome = Optimisation {
        problem: &problem,
        settings: &settings,
        pareto: false,
        threads: pool::all_cores(),
    }
    .run(Evaluator::Library, |_| {})?;
    let best = outcome
        .best
        .ok_or_else(|| MasterError::Designs("no feasible spring for this compressor".into()))?;
    let found = problem.evaluate(&best.genes);
    println!(
        "after {} generations ({}): shell force {:.4} N RMS, Eq. 17 {:.4} m/s2, starting design {:.4} N",
        outcome.history.len() - 1,
        outcome.stop,
        found.force_rms,
        found.sensor_rms,
        problem.scale.1
    );
    for (v, x) in problem.variables.iter().zip(&best.genes) {
        println!(
            "  {:<18} {}",
            v.param.name(),
            compressor_physics::model::params::format_value(v.param, *x)
        );
    }
    Ok(())
}
