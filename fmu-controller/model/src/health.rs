//! Thruster health: the effectiveness of each thruster (the force it applies
//! per newton commanded), estimated from the measured thrust (the plant's
//! `thrust_applied`, the FMU's `thrust_measured` input), so that the
//! allocation stops counting on a thruster that has failed (fmu-controller
//! README, "Failed thrusters").
//!
//! Per step h, for each thruster, with c the command the plant applied over
//! the step just ended (after the controller's model of the thruster lag T,
//! when it has one) and m the measured force at its end:
//!
//! ```text
//! n <- exp(-h / T_e) n + c m h,   d <- exp(-h / T_e) d + c^2 h,   e = n / d
//! ```
//!
//! a least-squares fit of m = e c over the last T_e = 0.2 s. Once d has seen
//! enough command (5 N for 0.1 s) and e is below one half, the thruster is
//! marked failed; from then on the allocation uses its effectiveness e (in
//! [0, 1]), which follows the fit while the thruster is still commanded and
//! stays when it no longer is. It stays marked failed: at e = 0 it is no
//! longer commanded, so nothing would show that it recovered. A healthy
//! thruster's e is 1 to rounding (m = c without lag, and the lag model is the
//! plant's first order); the half-way threshold leaves room for a lag the
//! controller has wrong by 2x.

use crate::lag::{ThrusterLag, response_over};
use crate::types::{N_THRUSTERS, Thrusts};

/// Forgetting time T_e of the fit [s].
pub const HEALTH_TIME_CONSTANT: f64 = 0.2;
/// Least sum of c^2 h [N^2 s] before the fit is trusted: 5 N for 0.1 s.
pub const HEALTH_MIN_EXCITATION: f64 = 2.5;
/// Effectiveness below which a thruster counts as failed.
pub const HEALTH_FAILED_BELOW: f64 = 0.5;
/// Time [s] the fit must have run before it may find a thruster failed: one
/// forgetting time, so that a lag the controller is not told about (or has
/// wrong) weighs at most its own length in the window. Judged from the first
/// 10 ms of the start, a 20 ms lag looked like 0.2 of the command and
/// three healthy thrusters were left out (README, "Real sensors").
pub const HEALTH_MIN_WINDOW: f64 = HEALTH_TIME_CONSTANT;

/// The estimate and its running sums (part of the FMU state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterHealth {
    /// 1 for a healthy thruster; the estimate, latched, once it failed.
    pub effectiveness: Thrusts,
    /// The thruster has been found failed.
    pub failed: [bool; N_THRUSTERS],
    /// Running sums n and d of the fit.
    pub(crate) num: Thrusts,
    pub(crate) den: Thrusts,
    /// The commands through the controller's lag model (the force expected).
    pub(crate) expected: Thrusts,
    /// Time the fit has run [s], up to [`HEALTH_MIN_WINDOW`].
    pub(crate) window: f64,
}

impl Default for ThrusterHealth {
    fn default() -> Self {
        Self {
            effectiveness: Thrusts::repeat(1.0),
            failed: [false; N_THRUSTERS],
            num: Thrusts::zeros(),
            den: Thrusts::zeros(),
            expected: Thrusts::zeros(),
            window: 0.0,
        }
    }
}

impl ThrusterHealth {
    /// No thruster found failed: the allocation uses T(q) as it is.
    pub fn all_healthy(&self) -> bool {
        !self.failed.iter().any(|&f| f)
    }

    /// One step: `commanded` the thrust command the plant applied over the
    /// step just ended, `measured` the force it reports at its end, `lag` the
    /// controller's thruster lag model (None: ideal thrusters). Returns the
    /// thrusters found failed on this step.
    pub fn update(
        &mut self,
        commanded: &Thrusts,
        measured: &Thrusts,
        lag: Option<ThrusterLag>,
        h: f64,
    ) -> [bool; N_THRUSTERS] {
        self.expected += (commanded - self.expected) * response_over(lag, h);
        let forget = (-h / HEALTH_TIME_CONSTANT).exp();
        self.window = (self.window + h).min(HEALTH_MIN_WINDOW);
        let mut found = [false; N_THRUSTERS];
        for k in 0..N_THRUSTERS {
            let c = self.expected[k];
            self.num[k] = forget * self.num[k] + c * measured[k] * h;
            self.den[k] = forget * self.den[k] + c * c * h;
            if self.den[k] < HEALTH_MIN_EXCITATION || self.window < HEALTH_MIN_WINDOW {
                continue;
            }
            let e = (self.num[k] / self.den[k]).clamp(0.0, 1.0);
            if !self.failed[k] && e < HEALTH_FAILED_BELOW {
                // Found: the window still holds forces from before the
                // failure, so e overestimates what is left. Start the fit
                // afresh on what the thruster does from now on.
                self.failed[k] = true;
                found[k] = true;
                self.effectiveness[k] = e;
                self.num[k] = 0.0;
                self.den[k] = 0.0;
            } else if self.failed[k] {
                // Then it follows the fit for as long as the thruster is
                // still commanded enough, and stays when it no longer is.
                self.effectiveness[k] = e;
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(
        factor: f64,
        lag_plant: f64,
        lag_model: f64,
        steps: usize,
    ) -> (ThrusterHealth, Option<usize>) {
        // Thruster 3 delivers `factor` of its command from step 100 on; the
        // commands are a 20 N sine, the plant's lag exact.
        let h = 1e-3;
        let mut health = ThrusterHealth::default();
        let mut applied = Thrusts::zeros();
        let mut found_at = None;
        for k in 0..steps {
            let t = k as f64 * h;
            let c = Thrusts::from_fn(|i, _| 20.0 * (3.0 * t + i as f64).sin());
            let mut target = c;
            if k >= 100 {
                target[2] *= factor;
            }
            applied += (target - applied) * response_over(ThrusterLag::of(lag_plant), h);
            if health.update(&c, &applied, ThrusterLag::of(lag_model), h)[2] && found_at.is_none() {
                found_at = Some(k);
            }
        }
        (health, found_at)
    }

    #[test]
    fn a_failed_thruster_is_found_and_the_healthy_ones_are_not() {
        let (h, at) = run(0.0, 0.0, 0.0, 3000);
        let at = at.expect("not found");
        // Within T_e of the failure.
        assert!(at < 100 + 200, "found at step {at}");
        assert!(h.effectiveness[2] < 1e-3, "{}", h.effectiveness[2]);
        assert_eq!(h.failed.iter().filter(|&&f| f).count(), 1);
        // A partial failure is found with its factor.
        let (h, at) = run(0.3, 0.0, 0.0, 3000);
        assert!(at.is_some());
        assert!(
            (h.effectiveness[2] - 0.3).abs() < 0.05,
            "{}",
            h.effectiveness[2]
        );
        // Healthy, and a thruster at 0.7 (above the threshold), are left alone.
        assert!(run(1.0, 0.0, 0.0, 3000).0.all_healthy());
        assert!(run(0.7, 0.0, 0.0, 3000).0.all_healthy());
        // With lag, matched or wrong by 2x either way, no false alarm, and
        // a failure is still found.
        for (plant, model) in [(0.1, 0.1), (0.1, 0.05), (0.1, 0.2), (0.2, 0.1)] {
            assert!(
                run(1.0, plant, model, 5000).0.all_healthy(),
                "lag {plant} / {model}"
            );
            assert!(
                run(0.0, plant, model, 5000).1.is_some(),
                "lag {plant} / {model}"
            );
        }
    }
}
