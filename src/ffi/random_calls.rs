//! What the seeded random call sequences of both versions' tests draw for
//! one call: a value reference (sometimes unknown), a value (sometimes not
//! finite, at a bound or the start), a step (sometimes not positive), a
//! time (mostly the FMU's) and states near the physics (sometimes not
//! finite), with which of them the FMU must refuse.

use compressor_physics::blocks::Variable;
use rand::Rng;

/// The arguments of one random call.
pub struct Draw {
    /// A value reference, up to 3 beyond the table.
    pub vr: u32,
    /// A value for it.
    pub value: f64,
    /// A communication step.
    pub h: f64,
    /// A communication point: the FMU's time nine times in ten.
    pub t: f64,
    /// Continuous states.
    pub states: Vec<f64>,
}

impl Draw {
    /// One draw for a model of `table` at the FMU's `time` with `nx` states.
    pub fn new<S>(rng: &mut impl Rng, table: &[Variable<S>], time: f64, nx: usize) -> Draw {
        let vr = rng.random_range(0..table.len() as u32 + 3);
        let variable = table.get(vr as usize);
        let value = match rng.random_range(0..8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1e300,
            3 => variable.and_then(|v| v.range).map_or(1.0, |r| r.0),
            4 => variable.and_then(|v| v.range).map_or(1.0, |r| r.1),
            5 => variable.and_then(|v| v.start).unwrap_or(0.0),
            _ => rng.random_range(0.0..60.0),
        };
        let h = [1e-3, 2.5e-4, 1e-16, 0.0, -1e-3, f64::NAN, 0.37][rng.random_range(0..7)];
        let t = if rng.random_bool(0.9) {
            time
        } else {
            time + rng.random_range(-1.0..1.0)
        };
        // States near the physics (small displacements), sometimes not finite.
        let states = (0..nx)
            .map(|_| match rng.random_range(0..20) {
                0 => f64::NAN,
                1 => 1e300,
                _ => rng.random_range(-1e-4..1e-4),
            })
            .collect();
        Draw {
            vr,
            value,
            h,
            t,
            states,
        }
    }

    /// Whether a real set of [`Draw::value`] must be refused.
    pub fn bad_value(&self) -> bool {
        !self.value.is_finite()
    }

    /// Whether setting [`Draw::states`] must be refused.
    pub fn bad_states(&self) -> bool {
        self.states
            .iter()
            .any(|x| !x.is_finite() || x.abs() > 1e100)
    }

    /// Whether a step from [`Draw::t`] over [`Draw::h`] must be refused by
    /// an FMU at `time`.
    pub fn bad_step(&self, time: f64) -> bool {
        self.h.is_nan() || self.h <= 0.0 || (self.t - time).abs() > 1e-9 * time.abs().max(1.0)
    }
}
