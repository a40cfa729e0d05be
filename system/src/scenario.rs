//! The default scenario of the paper's Section 4.2: end-effector set-point
//! regulation from a bent shape (master/README.md gives the reasons for the
//! numbers).

use std::fmt::Write as _;

use aiauv_dynamics::scenario;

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
    /// The scenario of `aiauv_dynamics::scenario`, the one source of the
    /// numbers: the FMUs' own defaults (the plant's `xi0`, the controller's
    /// `xi` and set-point) are the same, so a master that sets nothing but
    /// the connections runs this scenario too.
    fn default() -> Self {
        Scenario {
            xi0: scenario::XI0,
            ee_position_offset: scenario::EE_POSITION_OFFSET,
            ee_euler_offset: scenario::EE_EULER_OFFSET,
            stop_time: 20.0,
            step_size: 1e-3,
        }
    }
}

impl Scenario {
    /// End-effector pose of xi0 with the plant's nominal geometry:
    /// (position NED [m], Euler angles [rad]).
    pub fn initial_ee_pose(&self) -> ([f64; 3], [f64; 3]) {
        scenario::initial_ee_pose(&self.xi0)
    }

    /// The end-effector set-point: initial pose plus the offsets, rounded to
    /// 1e-6 (position NED [m], Euler angles [rad]). The same function gives
    /// the controller FMU's default set-point.
    pub fn ee_setpoint(&self) -> ([f64; 3], [f64; 3]) {
        scenario::ee_setpoint(&self.xi0, &self.ee_position_offset, &self.ee_euler_offset)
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
