//! The default scenario of the paper's Section 4.2: end-effector set-point
//! regulation from a bent shape (master/README.md gives the reasons for the
//! numbers).

use std::fmt::Write as _;

use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::{Config, Joints, Params, Robot};
use nalgebra::Vector3;

/// The default scenario: end-effector set-point regulation as in Section 4.2
/// of the paper (see master/README.md for why these numbers).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Initial configuration xi0 = [x y z phi theta psi q1..q8] of the plant
    /// (at rest). The base starts at the NED origin, level, heading north; the
    /// joints are bent because the straight shape is singular for the
    /// end-effector's roll and surge from the joints alone.
    pub xi0: [f64; 14],
    /// Set-point minus initial end-effector position, in NED [m].
    pub ee_position_offset: [f64; 3],
    /// Set-point minus initial end-effector Euler angles (phi, theta, psi) [rad].
    pub ee_euler_offset: [f64; 3],
    /// Duration of the run [s].
    pub stop_time: f64,
    /// Communication step [s].
    pub step_size: f64,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            xi0: [
                0.0, 0.0, 0.0, // base at the origin
                0.0, 0.0, 0.0, // level, heading north
                0.35, -0.25, 0.3, 0.25, -0.3, -0.2, 0.25, 0.2, // bent: 11..20 deg per joint
            ],
            ee_position_offset: [0.2, -0.15, 0.1],
            ee_euler_offset: [0.05, -0.05, 0.1],
            stop_time: 20.0,
            step_size: 1e-3,
        }
    }
}

/// Rounds to 1e-6 (m or rad): the set-point written into the system files
/// is then short and stable against last-bit changes of the kinematics code.
fn round_micro(x: f64) -> f64 {
    let r = (x * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

impl Scenario {
    /// End-effector pose of xi0 with the plant's nominal geometry:
    /// (position NED [m], Euler angles [rad]).
    pub fn initial_ee_pose(&self) -> ([f64; 3], [f64; 3]) {
        let robot = Robot::new(&Params::default()).expect("the nominal parameters are valid");
        let x = &self.xi0;
        let c = Config {
            eta1: Vector3::new(x[0], x[1], x[2]),
            orientation: quaternion_from_euler(&Vector3::new(x[3], x[4], x[5])),
            q: Joints::from_column_slice(&x[6..14]),
        };
        let pose = robot.end_effector_pose(&c);
        let p = pose.translation.vector;
        let e = euler_from_quaternion(&pose.rotation, None);
        ([p.x, p.y, p.z], [e.x, e.y, e.z])
    }

    /// The end-effector set-point: initial pose plus the offsets, rounded to
    /// 1e-6. (position NED [m], Euler angles [rad]).
    pub fn ee_setpoint(&self) -> ([f64; 3], [f64; 3]) {
        let (p0, e0) = self.initial_ee_pose();
        let p = std::array::from_fn(|i| round_micro(p0[i] + self.ee_position_offset[i]));
        let e = std::array::from_fn(|i| round_micro(e0[i] + self.ee_euler_offset[i]));
        (p, e)
    }
}

/// A human-readable list of the scenario's shape and set-point (for the
/// README and the report; a run states its own duration and step).
pub fn describe_scenario(s: &Scenario) -> String {
    let (p0, e0) = s.initial_ee_pose();
    let (p, e) = s.ee_setpoint();
    let mut out = String::new();
    let f = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(out, "- initial configuration xi0 = [{}]", f(&s.xi0));
    let _ = writeln!(
        out,
        "- initial end-effector position [{}] m, Euler angles [{}] rad",
        f(&p0),
        f(&e0)
    );
    let _ = writeln!(
        out,
        "- end-effector set-point position [{}] m, Euler angles [{}] rad",
        f(&p),
        f(&e)
    );
    let _ = writeln!(
        out,
        "- set-point offset [{}] m, [{}] rad",
        f(&s.ee_position_offset),
        f(&s.ee_euler_offset),
    );
    out
}
