//! Helpers shared by the integration tests: a small seeded PRNG and random states.
#![allow(dead_code)]

use aiauv_dynamics::rng::SplitMix64;
use aiauv_dynamics::{Config, Joints, State, Vec14};
use nalgebra::{UnitQuaternion, Vector3, Vector4};

/// The dynamics crate's seeded generator ([`aiauv_dynamics::rng::SplitMix64`]) with the
/// helpers that draw test data.
pub struct Rng(SplitMix64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(SplitMix64::new(seed))
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0.uniform()
    }
    /// Uniform in [-a, a).
    pub fn sym(&mut self, a: f64) -> f64 {
        a * (2.0 * self.uniform() - 1.0)
    }
    pub fn orientation(&mut self) -> UnitQuaternion<f64> {
        loop {
            let v = Vector4::new(self.sym(1.0), self.sym(1.0), self.sym(1.0), self.sym(1.0));
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return UnitQuaternion::from_quaternion(nalgebra::Quaternion::from(v));
            }
        }
    }
    pub fn state(&mut self) -> State {
        State {
            config: Config {
                eta1: Vector3::new(self.sym(5.0), self.sym(5.0), self.sym(5.0)),
                orientation: self.orientation(),
                q: Joints::from_fn(|_, _| self.sym(1.2)),
            },
            zeta: Vec14::from_fn(|_, _| self.sym(1.0)),
        }
    }
}

/// The configuration moved by `eps` along generalized coordinate `k` of zeta: for the base a
/// body-frame twist (k = 0..3 translation, 3..6 rotation), for k >= 6 the joint angle q[k-6].
pub fn perturb(c: &Config, k: usize, eps: f64) -> Config {
    let mut out = *c;
    if k < 3 {
        let mut d = Vector3::zeros();
        d[k] = eps;
        out.eta1 += c.orientation * d;
    } else if k < 6 {
        let mut w = Vector3::zeros();
        w[k - 3] = eps;
        out.orientation = c.orientation * UnitQuaternion::from_scaled_axis(w);
    } else {
        out.q[k - 6] += eps;
    }
    out
}

/// Largest absolute entry of a slice.
pub fn amax(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}
