//! The coupled compressor-in-shell system (docs/model.md §11.4) through the
//! drive's thermostat cycle (§12): the reference every co-simulation of the
//! refrigerator system is judged against (docs/cosim.md).
//!
//! The state advances exactly for a crank speed that is linear over each
//! fine step; the speed is the drive's at the fine steps' ends (its secant),
//! so the only approximation is that of the coast-down's exponential by
//! chords of length `h_f`: a relative speed error below `h_f^2 / (8 tau^2)`,
//! which the crank angle integrates into a phase error below
//! `2 pi f_n tau h_f^2 / (8 tau^2)`.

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets;

    /// The largest difference of the cabinet load between two runs, and the
    /// largest load of the first.
    fn largest_cabinet_difference(
        a: &[(f64, CoupledOutputs)],
        b: &[(f64, CoupledOutputs)],
    ) -> (f64, f64) {
        let scale = a
            .iter()
            .map(|(_, o)| o.shell.cabinet.norm())
            .fold(0.0, f64::max);
        let worst = a
            .iter()
            .zip(b)
            .map(|((_, x), (_, y))| (x.shell.cabinet - y.shell.cabinet).norm())
            .fold(0.0, f64::max);
        (worst, scale)
    }

    #[test]
    fn the_reference_does_not_depend_on_its_fine_step() {
        // The run-up, the steady phase's start: 8 or 64 exact steps per
        // millisecond agree to rounding (the chord error is the coast-down's).
        let params = presets::paper();
        let coarse = coupled_through_cycle(&params, 1e-3, 1500, 8).unwrap();
        let fine = coupled_through_cycle(&params, 1e-3, 1500, 64).unwrap();
        let (worst, scale) = largest_cabinet_difference(&coarse, &fine);
        assert!(scale > 0.1 && worst <= 1e-9 * scale, "{worst} of {scale}");
    }

    #[test]
    fn the_coast_down_chords_err_below_their_bound() {
        // Over the coast-down the speed is linear over each fine step: its
        // chords err by h^2 f_n / (8 tau^2) relative, which the crank angle
        // integrates over the coast-down (about tau) into a phase error of
        // 2 pi f_n tau times that. Between 8 and 16 steps per millisecond the
        // response moves by less than that phase error.
        let mut params = presets::paper();
        params.set(crate::model::Param::DriveOnTime, 0.5).unwrap();
        let a = coupled_through_cycle(&params, 1e-3, 1200, 8).unwrap();
        let b = coupled_through_cycle(&params, 1e-3, 1200, 16).unwrap();
        let (worst, scale) = largest_cabinet_difference(&a, &b);
        let h: f64 = 1.25e-4;
        let phase = std::f64::consts::TAU * 50.0 * 0.1 * h * h / (8.0 * 0.1 * 0.1);
        assert!(
            worst <= phase * scale,
            "{worst} of {scale}, phase bound {phase}"
        );
    }
}
