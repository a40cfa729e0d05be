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

/// Low-pass time [s] of the unmodelled-lag estimate
/// ([`ThrusterHealth::unmodelled_lag`]).
pub const LAG_ESTIMATE_TIME: f64 = 0.1;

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
    /// The means, over [`LAG_ESTIMATE_TIME`], of each thruster's measured
    /// thrust's departure from the expected one times the expected one's
    /// rate, and of that rate squared.
    pub(crate) departure: Thrusts,
    pub(crate) rate: Thrusts,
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
            departure: Thrusts::zeros(),
            rate: Thrusts::zeros(),
        }
    }
}

impl ThrusterHealth {
    /// No thruster found failed: the allocation uses T(q) as it is.
    pub fn all_healthy(&self) -> bool {
        !self.failed.iter().any(|&f| f)
    }

    /// The thrusters' lag the controller does not model [s]: per thruster
    /// the least-squares T of departure = -T rate (a first-order lag T the
    /// controller is not told about makes the measured thrust depart from
    /// the expected one by about -T times its rate, at the loop's
    /// frequencies, below 1 / T), and their median, since such a lag is
    /// every thruster's while a failed one (found or not yet) or one at its
    /// limit departs alone. 0 for thrusters that do what the controller
    /// expects (exactly, where the plant applies the command), before any
    /// thrust has changed, and for a lead.
    pub fn unmodelled_lag(&self) -> f64 {
        let mut t = [0.0; N_THRUSTERS];
        for (k, t) in t.iter_mut().enumerate() {
            if self.rate[k] > 0.0 {
                *t = (-self.departure[k] / self.rate[k]).max(0.0);
            }
        }
        t.sort_unstable_by(f64::total_cmp);
        t[N_THRUSTERS / 2]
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
        let before = self.expected;
        self.expected += (commanded - self.expected) * response_over(lag, h);
        let a = (h / LAG_ESTIMATE_TIME).min(1.0);
        for k in 0..N_THRUSTERS {
            let r = (self.expected[k] - before[k]) / h;
            self.departure[k] += a * ((measured[k] - self.expected[k]) * r - self.departure[k]);
            self.rate[k] += a * (r * r - self.rate[k]);
        }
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
    fn the_unmodelled_lag_is_estimated_and_a_failed_thruster_is_not_one() {
        // run's commands at 3 rad/s; the plant lags them by `plant`, the
        // controller models `model`, thruster 3 gives `factor` of its
        // command from step 100: the estimate after 3 s.
        let estimate = |plant, model, factor| run(factor, plant, model, 3000).0.unmodelled_lag();
        // A lag the controller is not told about is found to within 0.6 ms
        // (measured 1.54, 19.61 and 49.50 ms: short by about half a step, the
        // expected thrust being the command held over the step).
        for lag in [0.002, 0.02, 0.05] {
            let t = estimate(lag, 0.0, 1.0);
            assert!((t - lag).abs() < 6e-4, "{lag} s estimated {t} s");
        }
        // Modelled exactly, or none: 0; a dead or 30 % thruster is not a lag
        // (the median of the thrusters).
        assert_eq!(estimate(0.1, 0.1, 1.0), 0.0);
        assert_eq!(estimate(0.0, 0.0, 1.0), 0.0);
        assert_eq!(estimate(0.0, 0.0, 0.0), 0.0);
        assert_eq!(estimate(0.0, 0.0, 0.3), 0.0);
        // A plant twice as slow as the controller's model: the part not
        // modelled, of the order of the difference (measured 68 ms).
        let t = estimate(0.2, 0.1, 1.0);
        assert!(t > 0.05 && t < 0.2, "200 ms taken for 100 ms: {t} s");
        assert_eq!(ThrusterHealth::default().unmodelled_lag(), 0.0);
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
