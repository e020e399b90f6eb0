//! The compressor's drive: the thermostat's on/off cycle as a crank-speed
//! history (docs/model.md §12).
//!
//! Each cycle `k = 0 .. cycles - 1` starts at `k P`, `P = T_on + T_off`
//! (time `s` from the run's start). At switch-on the motor ramps the speed
//! linearly from what is left of the last coast-down, `f_k`, to the nominal
//! speed `f_n` over `T_r`; it holds `f_n` until switch-off at `T_on`; then the
//! crank coasts down exponentially with the time constant `tau` and passes
//! back through the suspension's resonances (the "stop knock"). After the
//! last cycle the coast-down goes on. With `u = s - k P`:
//!
//! * `u < min(T_r, T_on)`: `f = f_k + (f_n - f_k) u / T_r`
//! * `T_r <= u < T_on`: `f = f_n`
//! * `u >= T_on`: `f = f_off e^{-(u - T_on)/tau}`, `f_off = f_k + (f_n - f_k) r`,
//!   `r = min(T_on / T_r, 1)`
//!
//! The switch-on speeds follow `f_{k+1} = a f_k + b` with `E = e^{-T_off/tau}`,
//! `a = (1 - r) E`, `b = r f_n E`, `f_0 = 0`, so `f_k = b (1 - a^k) / (1 - a)`.
//! The speed is continuous; its rate is right-continuous, the rate of the
//! segment that starts at `s` (what a master extrapolating over the next
//! step needs).

use crate::model::params::{Param, Parameters};

/// The thermostat cycle's crank-speed history.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveCycle {
    /// Nominal speed `f_n` [Hz].
    pub nominal_speed: f64,
    /// Start ramp duration `T_r` [s].
    pub ramp_time: f64,
    /// Time from switch-on to switch-off `T_on` [s].
    pub on_time: f64,
    /// Time from switch-off to the next switch-on `T_off` [s].
    pub off_time: f64,
    /// Coast-down time constant `tau` [s].
    pub coast_time_constant: f64,
    /// Number of on/off cycles.
    pub cycles: u32,
}

/// Which part of a cycle an instant is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum DrivePhase {
    /// The start ramp.
    Ramp,
    /// Running at the nominal speed.
    Running,
    /// Switched off, coasting down.
    Coasting,
}

/// A smooth piece of the speed history: a phase of one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct DrivePiece {
    /// The cycle, from 0.
    pub cycle: u32,
    /// Its phase.
    pub phase: DrivePhase,
}

impl DriveCycle {
    /// The cycle of the `drive.*` parameters (each checked against its range
    /// when set: every combination is a valid cycle).
    pub fn new(params: &Parameters) -> DriveCycle {
        DriveCycle {
            nominal_speed: params[Param::DriveNominalSpeed],
            ramp_time: params[Param::DriveRampTime],
            on_time: params[Param::DriveOnTime],
            off_time: params[Param::DriveOffTime],
            coast_time_constant: params[Param::DriveCoastTimeConstant],
            cycles: params.integer(Param::DriveCycles) as u32,
        }
    }

    /// Length of one cycle `T_on + T_off` [s].
    pub fn period(&self) -> f64 {
        self.on_time + self.off_time
    }

    /// Time from the start to the last switch-off [s].
    pub fn last_switch_off(&self) -> f64 {
        f64::from(self.cycles - 1) * self.period() + self.on_time
    }

    /// The share of the nominal speed the ramp reaches by switch-off.
    fn ramp_share(&self) -> f64 {
        (self.on_time / self.ramp_time).min(1.0)
    }

    /// The speed at switch-on of cycle `k`, `f_k` [Hz].
    pub fn switch_on_speed(&self, k: u32) -> f64 {
        let r = self.ramp_share();
        let decay = (-self.off_time / self.coast_time_constant).exp();
        let (a, b) = ((1.0 - r) * decay, r * self.nominal_speed * decay);
        b * (1.0 - a.powi(k as i32)) / (1.0 - a)
    }

    /// The cycle that time `s` [s] from the start lies in and the time since its start.
    fn locate(&self, s: f64) -> (u32, f64) {
        let s = s.max(0.0);
        let k = (s / self.period()).floor().min(f64::from(self.cycles - 1));
        (k as u32, s - k * self.period())
    }

    /// The phase at the time `u` since a cycle's start.
    fn phase_of(&self, u: f64) -> DrivePhase {
        if u < self.ramp_time.min(self.on_time) {
            DrivePhase::Ramp
        } else if u < self.on_time {
            DrivePhase::Running
        } else {
            DrivePhase::Coasting
        }
    }

    /// Crank speed [Hz] and rate [Hz/s] of `phase` of cycle `k` at the time
    /// `u` since the cycle's start (the phase's closed form, also beyond it).
    fn on_phase(&self, k: u32, phase: DrivePhase, u: f64) -> (f64, f64) {
        let start = self.switch_on_speed(k);
        let lift = self.nominal_speed - start;
        match phase {
            DrivePhase::Ramp => {
                let rate = lift / self.ramp_time;
                (start + rate * u, rate)
            }
            DrivePhase::Running => (self.nominal_speed, 0.0),
            DrivePhase::Coasting => {
                let off = start + lift * self.ramp_share();
                let speed = off * (-(u - self.on_time) / self.coast_time_constant).exp();
                (speed, -speed / self.coast_time_constant)
            }
        }
    }

    /// Crank speed [Hz], its rate [Hz/s] and the phase at time `s` [s] from
    /// the start (before the start: the start).
    pub fn at(&self, s: f64) -> (f64, f64, DrivePhase) {
        let piece = self.piece_at(s);
        let (speed, rate) = self.on_piece(s, piece);
        (speed, rate, piece.phase)
    }

    /// The piece that holds the instant `s` [s] from the start.
    pub fn piece_at(&self, s: f64) -> DrivePiece {
        let (cycle, u) = self.locate(s);
        DrivePiece {
            cycle,
            phase: self.phase_of(u),
        }
    }

    /// Speed [Hz] and rate [Hz/s] at `s` [s] from the start on `piece`: its
    /// closed form continued to `s` (a phase frozen between switches, as an
    /// integrator stepping up to a switch sees it).
    pub fn on_piece(&self, s: f64, piece: DrivePiece) -> (f64, f64) {
        let u = s.max(0.0) - f64::from(piece.cycle) * self.period();
        self.on_phase(piece.cycle, piece.phase, u)
    }

    /// The switching times of cycle `k`: its switch-on (none for the first,
    /// the run's start), the ramp's end when it ends before switch-off, and
    /// switch-off [s].
    fn switches(&self, k: u32) -> [Option<f64>; 3] {
        let start = f64::from(k) * self.period();
        [
            (k > 0).then_some(start),
            (self.ramp_time < self.on_time).then_some(start + self.ramp_time),
            Some(start + self.on_time),
        ]
    }

    /// The first switching time after `s` [s] (a later instant by more than
    /// rounding), if any: the last switch-off is the last.
    pub fn next_switch(&self, s: f64) -> Option<f64> {
        let after = s + 1e-13 * s.abs().max(1.0);
        let (k, _) = self.locate(s);
        (k..self.cycles.min(k + 2))
            .flat_map(|k| self.switches(k))
            .flatten()
            .find(|t| *t > after)
    }

    /// Crank speed [Hz] at time `s` [s] from the start.
    pub fn speed(&self, s: f64) -> f64 {
        self.at(s).0
    }

    /// Rate of the crank speed [Hz/s] at `s` (right-continuous).
    pub fn rate(&self, s: f64) -> f64 {
        self.at(s).1
    }

    /// Second time derivative of the speed [Hz/s^2] at `s` (right-continuous):
    /// zero on the ramp and at speed, `f / tau^2` while coasting.
    pub fn rate_of_rate(&self, s: f64) -> f64 {
        match self.at(s) {
            (speed, _, DrivePhase::Coasting) => speed / self.coast_time_constant.powi(2),
            _ => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cycle(ramp: f64, on: f64, off: f64, tau: f64, cycles: u32) -> DriveCycle {
        DriveCycle {
            nominal_speed: 50.0,
            ramp_time: ramp,
            on_time: on,
            off_time: off,
            coast_time_constant: tau,
            cycles,
        }
    }

    #[test]
    fn paper_preset_gives_a_valid_cycle() {
        let c = DriveCycle::new(&Parameters::default());
        assert!(c.nominal_speed > 0.0 && c.cycles >= 1);
        assert_eq!(c.speed(0.0), 0.0);
    }

    #[test]
    fn speed_is_continuous_at_every_switch() {
        // A ramp longer than the on time too: switch-off mid-ramp.
        for c in [cycle(0.2, 3.0, 2.0, 0.1, 3), cycle(2.0, 1.0, 0.5, 0.3, 4)] {
            for k in 0..c.cycles {
                let t0 = f64::from(k) * c.period();
                for t in [t0, t0 + c.ramp_time.min(c.on_time), t0 + c.on_time] {
                    let eps = 1e-9;
                    let jump = (c.speed(t + eps) - c.speed(t - eps)).abs();
                    // |f'| <= 50 / 0.1 Hz/s: a change over 2e-9 s below 1e-6 Hz.
                    assert!(jump < 1e-6, "k {k} t {t}: jump {jump}");
                }
            }
        }
    }

    #[test]
    fn switch_on_speeds_follow_their_recursion() {
        let c = cycle(2.0, 1.0, 0.5, 0.3, 5);
        let mut f = 0.0;
        for k in 0..5 {
            assert!((c.switch_on_speed(k) - f).abs() <= 1e-12 * c.nominal_speed);
            let off = f + (c.nominal_speed - f) * 0.5;
            f = off * (-0.5f64 / 0.3).exp();
        }
    }

    #[test]
    fn rate_is_the_speeds_derivative() {
        let c = cycle(0.2, 3.0, 2.0, 0.1, 2);
        for s in [0.05, 0.15, 1.0, 3.05, 3.5, 5.1, 8.2, 9.0, 20.0] {
            let h = 1e-6;
            let numeric = (c.speed(s + h) - c.speed(s - h)) / (2.0 * h);
            // Central difference on a smooth piece: error h^2 f''' / 6, f''' <= 50 / tau^3.
            assert!((numeric - c.rate(s)).abs() < 1e-5, "s {s}");
            let numeric2 = (c.rate(s + h) - c.rate(s - h)) / (2.0 * h);
            assert!((numeric2 - c.rate_of_rate(s)).abs() < 1e-3, "s {s}");
        }
    }

    #[test]
    fn closed_forms_on_each_phase() {
        let c = cycle(0.2, 3.0, 2.0, 0.1, 1);
        let (f, rate, phase) = c.at(0.1);
        assert_eq!((rate, phase), (250.0, DrivePhase::Ramp));
        assert!((f - 25.0).abs() < 1e-12);
        assert_eq!(c.at(0.2), (50.0, 0.0, DrivePhase::Running));
        let (f, rate, phase) = c.at(3.1);
        assert_eq!(phase, DrivePhase::Coasting);
        assert!((f - 50.0 * (-1.0f64).exp()).abs() < 1e-12);
        assert!((rate + f / 0.1).abs() < 1e-12);
        // After the last cycle the coast-down goes on.
        assert!((c.speed(6.0) - 50.0 * (-30.0f64).exp()).abs() < 1e-20);
        assert_eq!(c.last_switch_off(), 3.0);
    }

    #[test]
    fn switches_are_found_in_order_and_pieces_freeze_their_phase() {
        let c = cycle(0.2, 3.0, 2.0, 0.1, 2);
        let mut s = 0.0;
        let mut found = Vec::new();
        while let Some(t) = c.next_switch(s) {
            found.push(t);
            s = t;
        }
        assert_eq!(found, vec![0.2, 3.0, 5.0, 5.2, 8.0]);
        let running = c.piece_at(2.9);
        assert_eq!(
            running,
            DrivePiece {
                cycle: 0,
                phase: DrivePhase::Running
            }
        );
        assert_eq!(
            c.piece_at(5.1),
            DrivePiece {
                cycle: 1,
                phase: DrivePhase::Ramp
            }
        );
        // Up to the switch-off the running piece holds its zero rate; past
        // it the coast-down's closed form applies.
        assert_eq!(c.on_piece(3.0, running).1, 0.0);
        assert_eq!(c.at(3.0).1, -500.0);
        // A ramp longer than the on time ends at switch-off: no ramp-end event.
        let cut = cycle(2.0, 1.0, 0.5, 0.3, 1);
        assert_eq!(cut.next_switch(0.0), Some(1.0));
        assert_eq!(cut.next_switch(1.0), None);
    }

    #[test]
    fn right_continuous_rate_at_the_kinks() {
        let c = cycle(0.2, 3.0, 2.0, 0.1, 2);
        assert_eq!(c.rate(0.0), 250.0);
        assert_eq!(c.rate(0.2), 0.0);
        assert_eq!(c.rate(3.0), -500.0);
        assert_eq!(c.at(5.0).2, DrivePhase::Ramp);
    }
}
