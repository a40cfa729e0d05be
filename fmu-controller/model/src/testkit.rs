//! Test support: an independent kinematic model of the Eelume chain of
//! dynamics/README.md (forward kinematics written from the geometry table, Jacobian by
//! central differences), so the reference generator's tests do not depend on
//! the dynamics crate, and the dynamics crate's J_ee can be checked against it.

use crate::reference::EndEffectorKinematics;
use crate::types::{Joints, Mat6x14};
use aiauv_dynamics::Config;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

pub struct EelumeChain {
    pub link_length: [f64; 9],
}

impl Default for EelumeChain {
    fn default() -> Self {
        Self {
            link_length: [0.62, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.37],
        }
    }
}

impl EelumeChain {
    /// Head-tip pose: the base frame sits at the centre of link 1; joint i is
    /// at the head end of link i, about z of link i (odd i) or y (even i).
    pub fn fk(&self, c: &Config) -> Isometry3<f64> {
        let mut pose = Isometry3::from_parts(Translation3::from(c.eta1), c.orientation);
        for i in 0..8 {
            let to_joint = if i == 0 {
                0.5 * self.link_length[0]
            } else {
                self.link_length[i]
            };
            let axis = if i % 2 == 0 {
                Vector3::z_axis()
            } else {
                Vector3::y_axis()
            };
            pose *= Isometry3::from_parts(
                Translation3::new(to_joint, 0.0, 0.0),
                UnitQuaternion::from_axis_angle(&axis, c.q[i]),
            );
        }
        pose * Translation3::new(self.link_length[8], 0.0, 0.0)
    }

    /// Configuration displaced by delta along generalized velocity k (body
    /// twist of the base for k < 6, joint k-6 otherwise).
    fn displaced(c: &Config, k: usize, delta: f64) -> Config {
        let mut d = *c;
        match k {
            0..=2 => {
                let mut v = Vector3::zeros();
                v[k] = delta;
                d.eta1 += c.orientation * v;
            }
            3..=5 => {
                let mut w = Vector3::zeros();
                w[k - 3] = delta;
                d.orientation = c.orientation * UnitQuaternion::from_scaled_axis(w);
            }
            _ => d.q[k - 6] += delta,
        }
        d
    }

    /// J_ee by central differences of the pose (ee twist in the ee frame).
    pub fn jacobian(&self, c: &Config) -> Mat6x14 {
        let h = 1e-6;
        let ee = self.fk(c);
        let mut j = Mat6x14::zeros();
        for k in 0..14 {
            let p = self.fk(&Self::displaced(c, k, h));
            let m = self.fk(&Self::displaced(c, k, -h));
            let v =
                ee.rotation.inverse() * (p.translation.vector - m.translation.vector) / (2.0 * h);
            let w = (m.rotation.inverse() * p.rotation).scaled_axis() / (2.0 * h);
            // The relative rotation m^-1 p is expressed in m's frame, which
            // differs from ee's by O(h): negligible at this h.
            let w = (m.rotation.inverse() * ee.rotation).inverse() * w;
            for r in 0..3 {
                j[(r, k)] = v[r];
                j[(3 + r, k)] = w[r];
            }
        }
        j
    }
}

impl EndEffectorKinematics for EelumeChain {
    fn ee_pose(&self, c: &Config) -> Isometry3<f64> {
        self.fk(c)
    }
    /// The ee-frame Jacobian does not depend on the base pose.
    fn ee_jacobian(&self, q: &Joints) -> Mat6x14 {
        let c = Config {
            eta1: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
            q: *q,
        };
        self.jacobian(&c)
    }
}
