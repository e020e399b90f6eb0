//! The coupled compressor-in-shell system (docs/model.md §11.4) through the
//! drive's thermostat cycle (§12): the reference every co-simulation of the
//! refrigerator system is judged against (docs/cosim.md).
//!
//! The state advances exactly for a crank speed that is linear over each
//! fine step; the speed is the drive's at the fine steps' ends (its secant),
//! so the only approximation is that of the coast-down's exponential by
//! chords of length `h_f`: a speed error below `h_f^2 f_n / (8 tau^2)`.

use crate::model::coupled::Coupled;
use crate::model::coupled_integrate::{CoupledIntegrator, CoupledOutputs, CoupledState};
use crate::model::drive::DriveCycle;
use crate::model::error::ModelError;
use crate::model::params::Parameters;
use std::f64::consts::TAU;

/// The coupled system's outputs at `samples + 1` instants `n * sample_step`
/// (n = 0 at rest) through the cycle of `params`' drive, each sample
/// interval split into `fine` exact steps.
pub fn coupled_through_cycle(
    params: &Parameters,
    sample_step: f64,
    samples: usize,
    fine: usize,
) -> Result<Vec<(f64, CoupledOutputs)>, ModelError> {
    if !(sample_step > 0.0 && sample_step.is_finite()) || fine == 0 {
        return Err(ModelError::InvalidRequest(format!(
            "sample step {sample_step} s and {fine} fine steps per sample must be positive"
        )));
    }
    let cycle = DriveCycle::new(params);
    let mut integrator = CoupledIntegrator::new(&Coupled::new(params)?)?;
    let mut state = CoupledState::rest(0.0);
    let h = sample_step / fine as f64;
    let omega_at = |t: f64| TAU * cycle.speed(t);
    let mut out = Vec::with_capacity(samples + 1);
    // At a sample the speed's rate is the next fine chord's (the outputs
    // see the crank acceleration through the unbalance force).
    let alpha_from = |t: f64| (omega_at(t + h) - omega_at(t)) / h;
    out.push((
        0.0,
        integrator.outputs(&state, omega_at(0.0), alpha_from(0.0)),
    ));
    for n in 0..samples {
        for k in 0..fine {
            let t = (n * fine + k) as f64 * h;
            let omega = omega_at(t);
            let alpha = (omega_at(t + h) - omega) / h;
            integrator.step(&mut state, h, omega, alpha)?;
        }
        let t = (n + 1) as f64 * sample_step;
        out.push((t, integrator.outputs(&state, omega_at(t), alpha_from(t))));
    }
    Ok(out)
}
