//! The plant's continuous state and its fixed-step integration (eqs. (1) and (5); crate
//! README): classical RK4 on (eta1, base quaternion, q, zeta), inputs held over the step,
//! the quaternion renormalised after each step, and the thruster lag integrated exactly.
//!
//! Kinematics (eq. 5 with a quaternion instead of Euler angles, so the plant has no
//! singularity): eta1_dot = R v, quat_dot = 1/2 quat * (0, omega), q_dot = zeta[6..].
//! Dynamics: eq. (1) with tau = T(q) tau_thr + [0; tau_q] (erratum 2), solved by the ABA, with
//! the thrust saturated at +-thrust_max and each joint torque at +-tau_q_max[j].
//!
//! The thruster lag x_dot = (sat(u) - x) / T_thr has the exact solution
//! x(t) = sat(u) + (x0 - sat(u)) exp(-t / T_thr) over a step with u held, which RK4 samples at
//! its stage times: no stiffness limit however small T_thr is.

use std::fmt;

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector4};

use crate::{Config, Joints, Robot, State, Thrusts, Vec14};

/// Default internal integration step (s) (the plant's `dt_internal`): from the step study of
/// the crate README (xi within 1e-6 of a 10x smaller step on a demanding input).
pub const DEFAULT_DT_INTERNAL: f64 = 1e-3;

/// The plant's continuous state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState {
    /// Configuration and velocities.
    pub rigid: State,
    /// The force each thruster applies now (N) (the lag state; with no lag, the last applied
    /// saturated command).
    pub thrust: Thrusts,
}

/// Inputs, held constant over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantInputs {
    /// Commanded thruster forces tau_thr (N).
    pub tau_thr: Thrusts,
    /// Commanded joint torques tau_q (N m); the motors apply them saturated at +-tau_q_max
    /// ([`applied_joint_torque`]).
    pub tau_q: Joints,
    /// Ocean current in NED (m/s) (constant, irrotational).
    pub current_ned: Vector3<f64>,
}

impl PlantInputs {
    /// No thrust, no torque, no current.
    pub fn zero() -> PlantInputs {
        PlantInputs {
            tau_thr: Thrusts::zeros(),
            tau_q: Joints::zeros(),
            current_ned: Vector3::zeros(),
        }
    }
}

/// A quantity that was not finite after a step (or an invalid step size), by name and index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NonFinite {
    /// `eta1`, `orientation`, `q`, `zeta`, `thrust`, or the argument `h` / `dt_max`.
    pub quantity: &'static str,
    /// Component (0-based; 0 for scalars).
    pub index: usize,
}

impl fmt::Display for NonFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.quantity {
            "h" | "dt_max" => write!(
                f,
                "invalid step size {}: expected a finite value > 0",
                self.quantity
            ),
            _ => write!(
                f,
                "the plant state became non-finite: {}[{}] (0-based); the step was not taken",
                self.quantity, self.index
            ),
        }
    }
}

impl std::error::Error for NonFinite {}

/// Time derivative of the plant state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivative {
    /// eta1_dot = R(quat) v (m/s).
    pub eta1_dot: Vector3<f64>,
    /// quat_dot = 1/2 quat * (0, omega) (components of the non-unit quaternion).
    pub orientation_dot: Quaternion<f64>,
    /// q_dot = zeta[6..14].
    pub q_dot: Joints,
    /// zeta_dot from eq. (1).
    pub zeta_dot: Vec14,
    /// Rate of the thruster lag state (N/s) (0 when the lag is off).
    pub thrust_dot: Thrusts,
}

fn saturated(robot: &Robot, command: &Thrusts) -> Thrusts {
    let m = robot.params().thrust_max;
    command.map(|t| t.clamp(-m, m))
}

/// The force each thruster applies: the command saturated at +-thrust_max; with a lag, the lag
/// state instead.
pub fn applied_thrust(robot: &Robot, s: &PlantState, u: &PlantInputs) -> Thrusts {
    if robot.params().thruster_time_constant > 0.0 {
        s.thrust
    } else {
        saturated(robot, &u.tau_thr)
    }
}

/// The torque each joint motor applies: the command saturated at +-tau_q_max[j] (a command
/// within the limit is applied bit for bit; NaN stays NaN).
pub fn applied_joint_torque(robot: &Robot, u: &PlantInputs) -> Joints {
    let m = &robot.params().tau_q_max;
    Joints::from_fn(|j, _| u.tau_q[j].clamp(-m[j], m[j]))
}

/// The rigid-body part of the derivative for a given applied thrust and applied joint torque.
fn rigid_derivative(
    robot: &Robot,
    s: &State,
    thrust: &Thrusts,
    tau_q: &Joints,
    u: &PlantInputs,
) -> (Vector3<f64>, Quaternion<f64>, Vec14) {
    let z = &s.zeta;
    let quat = s.config.orientation;
    let v = Vector3::new(z[0], z[1], z[2]);
    let eta1_dot = quat * v;
    let orientation_dot = quat.into_inner() * Quaternion::new(0.0, z[3], z[4], z[5]) * 0.5;
    let zeta_dot = robot.forward_dynamics_thrusters(s, thrust, tau_q, &u.current_ned);
    (eta1_dot, orientation_dot, zeta_dot)
}

/// The time derivative of the plant state with inputs `u`.
pub fn derivative(robot: &Robot, s: &PlantState, u: &PlantInputs) -> Derivative {
    let thrust = applied_thrust(robot, s, u);
    let tau_q = applied_joint_torque(robot, u);
    let (eta1_dot, orientation_dot, zeta_dot) =
        rigid_derivative(robot, &s.rigid, &thrust, &tau_q, u);
    let t_thr = robot.params().thruster_time_constant;
    let thrust_dot = if t_thr > 0.0 {
        (saturated(robot, &u.tau_thr) - s.thrust) / t_thr
    } else {
        Thrusts::zeros()
    };
    Derivative {
        eta1_dot,
        orientation_dot,
        q_dot: s.rigid.zeta.fixed_rows::<8>(6).into_owned(),
        zeta_dot,
        thrust_dot,
    }
}

/// The integrated variables as plain vectors (the quaternion not normalised mid-step).
#[derive(Clone, Copy)]
struct Flat {
    eta1: Vector3<f64>,
    quat: Vector4<f64>,
    q: Joints,
    zeta: Vec14,
}

impl Flat {
    fn of(s: &State) -> Flat {
        Flat {
            eta1: s.config.eta1,
            quat: s.config.orientation.into_inner().coords,
            q: s.config.q,
            zeta: s.zeta,
        }
    }

    fn state(&self) -> State {
        State {
            config: Config {
                eta1: self.eta1,
                orientation: UnitQuaternion::from_quaternion(Quaternion::from(self.quat)),
                q: self.q,
            },
            zeta: self.zeta,
        }
    }

    /// self + h * k
    fn plus(&self, h: f64, k: &Flat) -> Flat {
        Flat {
            eta1: self.eta1 + k.eta1 * h,
            quat: self.quat + k.quat * h,
            q: self.q + k.q * h,
            zeta: self.zeta + k.zeta * h,
        }
    }
}

fn flat_derivative(
    robot: &Robot,
    x: &Flat,
    thrust: &Thrusts,
    tau_q: &Joints,
    u: &PlantInputs,
) -> Flat {
    let s = x.state();
    let (eta1_dot, orientation_dot, zeta_dot) = rigid_derivative(robot, &s, thrust, tau_q, u);
    Flat {
        eta1: eta1_dot,
        quat: orientation_dot.coords,
        q: x.zeta.fixed_rows::<8>(6).into_owned(),
        zeta: zeta_dot,
    }
}

/// One classical RK4 step of length `dt` with the inputs held; the quaternion is renormalised
/// at the end and `s.thrust` is the applied thrust at the end of the step.
pub fn rk4_step(robot: &Robot, s: &mut PlantState, u: &PlantInputs, dt: f64) {
    let target = saturated(robot, &u.tau_thr);
    let t_thr = robot.params().thruster_time_constant;
    let thrust0 = s.thrust;
    let thrust_at = |t: f64| -> Thrusts {
        if t_thr > 0.0 {
            target + (thrust0 - target) * (-t / t_thr).exp()
        } else {
            target
        }
    };
    let (th0, th_half, th1) = (thrust_at(0.0), thrust_at(0.5 * dt), thrust_at(dt));
    let tq = applied_joint_torque(robot, u);
    let x0 = Flat::of(&s.rigid);
    let k1 = flat_derivative(robot, &x0, &th0, &tq, u);
    let k2 = flat_derivative(robot, &x0.plus(0.5 * dt, &k1), &th_half, &tq, u);
    let k3 = flat_derivative(robot, &x0.plus(0.5 * dt, &k2), &th_half, &tq, u);
    let k4 = flat_derivative(robot, &x0.plus(dt, &k3), &th1, &tq, u);
    let sixth = dt / 6.0;
    let x1 = x0
        .plus(sixth, &k1)
        .plus(2.0 * sixth, &k2)
        .plus(2.0 * sixth, &k3)
        .plus(sixth, &k4);
    s.rigid = x1.state();
    s.thrust = th1;
}

fn first_non_finite(s: &PlantState) -> Option<NonFinite> {
    let check = |quantity: &'static str, values: &[f64]| {
        values
            .iter()
            .position(|x| !x.is_finite())
            .map(|index| NonFinite { quantity, index })
    };
    check("eta1", s.rigid.config.eta1.as_slice())
        .or_else(|| check("orientation", s.rigid.config.orientation.coords.as_slice()))
        .or_else(|| check("q", s.rigid.config.q.as_slice()))
        .or_else(|| check("zeta", s.rigid.zeta.as_slice()))
        .or_else(|| check("thrust", s.thrust.as_slice()))
}

/// Advances the plant over a communication step `h` in ceil(h / dt_max) equal RK4 sub-steps.
///
/// On a non-finite state the error names the first non-finite quantity and `s` is left as it
/// was before the call. `h = 0` does nothing; `h < 0`, a non-finite `h` or `dt_max <= 0` are
/// rejected (quantity `h` / `dt_max`). No heap allocation.
pub fn advance(
    robot: &Robot,
    s: &mut PlantState,
    u: &PlantInputs,
    h: f64,
    dt_max: f64,
) -> Result<(), NonFinite> {
    if !(h.is_finite() && h >= 0.0) {
        return Err(NonFinite {
            quantity: "h",
            index: 0,
        });
    }
    if !(dt_max.is_finite() && dt_max > 0.0) {
        return Err(NonFinite {
            quantity: "dt_max",
            index: 0,
        });
    }
    if h == 0.0 {
        return Ok(());
    }
    // The relative slack of 1e-12 keeps a ratio h / dt_max of 3 + round-off from giving 4 sub-steps.
    let n = ((h / dt_max) * (1.0 - 1e-12)).ceil().max(1.0) as u64;
    let dt = h / n as f64;
    let before = *s;
    for _ in 0..n {
        rk4_step(robot, s, u, dt);
        if let Some(e) = first_non_finite(s) {
            *s = before;
            return Err(e);
        }
    }
    Ok(())
}
