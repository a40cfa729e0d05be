//! The one model of a lagging thruster the controller assumes
//! ([`crate::config::ControllerSettings::thruster_time_constant`]): a
//! first-order lag x_dot = (c - x) / T towards the command c, held over each
//! communication step h, so x(t) = c + (x0 - c) exp(-t / T). The health check
//! ([`crate::health`]) runs its expected force through it, and the
//! allocation stage predicts with it the thrust the plant applies over the
//! step an output acts in.

use crate::types::Thrusts;

/// A first-order thruster lag of time constant T > 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterLag {
    /// T [s].
    pub time_constant: f64,
}

impl ThrusterLag {
    /// The lag of the settings' time constant; None for ideal thrusters (0).
    pub fn of(time_constant: f64) -> Option<ThrusterLag> {
        (time_constant > 0.0).then_some(ThrusterLag { time_constant })
    }

    /// exp(-h / T): what is left of the distance to the command after h.
    pub fn decay(&self, h: f64) -> f64 {
        (-h / self.time_constant).exp()
    }

    /// The thrust the plant applies on average over the step an output
    /// acts in: from `measured` (at t_k) under `on_its_way` first when the
    /// delay is 1 (that output acts over the step before), then towards
    /// `target`, averaged over the step: target + (x0 - target) T / h
    /// (1 - exp(-h / T)).
    pub fn mean_thrust(
        &self,
        measured: &Thrusts,
        on_its_way: &Thrusts,
        target: &Thrusts,
        delay: usize,
        h: f64,
    ) -> Thrusts {
        let decay = self.decay(h);
        let mean = self.time_constant / h * (1.0 - decay);
        let x0 = if delay == 1 {
            on_its_way + (measured - on_its_way) * decay
        } else {
            *measured
        };
        target + (x0 - target) * mean
    }
}

/// The fraction of the distance to the command a force covers over h:
/// 1 - exp(-h / T) with a lag, 1 without.
pub fn response_over(lag: Option<ThrusterLag>, h: f64) -> f64 {
    match lag {
        Some(l) => 1.0 - l.decay(h),
        None => 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mean_thrust_is_the_integral_of_the_exponential_over_the_step() {
        let lag = ThrusterLag { time_constant: 0.1 };
        let h = 0.01;
        let x0 = Thrusts::repeat(2.0);
        let c = Thrusts::repeat(-3.0);
        let mean = lag.mean_thrust(&x0, &Thrusts::zeros(), &c, 0, h);
        // Trapezoid rule on a fine grid of x(t) = c + (x0 - c) exp(-t / T).
        let n = 100_000;
        let sum: f64 = (0..=n)
            .map(|k| {
                let t = h * k as f64 / n as f64;
                let w = if k == 0 || k == n { 0.5 } else { 1.0 };
                w * (-3.0 + 5.0 * (-t / 0.1f64).exp())
            })
            .sum::<f64>()
            / n as f64;
        assert!((mean[0] - sum).abs() < 1e-9, "{} vs {sum}", mean[0]);
        // With a delay of 1 the force first moves a step towards the output
        // on its way.
        let way = Thrusts::repeat(1.0);
        let delayed = lag.mean_thrust(&x0, &way, &c, 1, h);
        let x1 = 1.0 + (2.0 - 1.0) * lag.decay(h);
        let direct = lag.mean_thrust(&Thrusts::repeat(x1), &way, &c, 0, h);
        assert_eq!(delayed, direct);
        assert!((lag.decay(h) - (-0.1f64).exp()).abs() < 1e-15);
        assert_eq!(response_over(None, h), 1.0);
        assert_eq!(response_over(Some(lag), h), 1.0 - lag.decay(h));
    }
}
