//! The paper's tracking scenario (Section 4.2, master/README.md gives the
//! reasons for the numbers) as data: the bent start `XI0` and the
//! end-effector set-point offsets. One source for the plant FMU's default
//! `xi0`, the controller FMU's default `xi` and set-point, and the system
//! crate's `Scenario::default()`, so that the FMUs with nothing but their
//! connections run the scenario the system files describe.

use crate::kinematics::{euler_from_quaternion, quaternion_from_euler};
use crate::{Config, Joints, N_DOF, Params, Robot};
use nalgebra::Vector3;

/// Initial configuration xi0 = [x y z phi theta psi q1..q8] of the scenario
/// (at rest). The base starts at the NED origin, level, heading north; the
/// joints are bent (11..20 deg) because the straight shape is singular for
/// the end-effector's roll and surge from the joints alone.
pub const XI0: [f64; N_DOF] = [
    0.0, 0.0, 0.0, // base at the origin
    0.0, 0.0, 0.0, // level, heading north
    0.35, -0.25, 0.3, 0.25, -0.3, -0.2, 0.25, 0.2, // bent: 11..20 deg per joint
];

/// Set-point minus initial end-effector position, in NED [m].
pub const EE_POSITION_OFFSET: [f64; 3] = [0.2, -0.15, 0.1];

/// Set-point minus initial end-effector Euler angles (phi, theta, psi) [rad].
pub const EE_EULER_OFFSET: [f64; 3] = [0.05, -0.05, 0.1];

/// Rounds to 1e-6 (m or rad): the set-point written into the system files
/// and the controller's defaults is then short and stable against last-bit
/// changes of the kinematics code.
fn round_micro(x: f64) -> f64 {
    let r = (x * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

/// End-effector pose of the configuration `xi` with the nominal geometry
/// (`Params::default()`): (position NED [m], Euler angles [rad]).
pub fn initial_ee_pose(xi: &[f64; N_DOF]) -> ([f64; 3], [f64; 3]) {
    let robot = Robot::new(&Params::default()).expect("the nominal parameters are valid");
    let c = Config {
        eta1: Vector3::new(xi[0], xi[1], xi[2]),
        orientation: quaternion_from_euler(&Vector3::new(xi[3], xi[4], xi[5])),
        q: Joints::from_column_slice(&xi[6..14]),
    };
    let pose = robot.end_effector_pose(&c);
    let p = pose.translation.vector;
    let e = euler_from_quaternion(&pose.rotation, None);
    ([p.x, p.y, p.z], [e.x, e.y, e.z])
}

/// The end-effector set-point: the pose of `xi0` plus the offsets, rounded
/// to 1e-6 (position NED [m], Euler angles [rad]).
pub fn ee_setpoint(
    xi0: &[f64; N_DOF],
    position_offset: &[f64; 3],
    euler_offset: &[f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let (p0, e0) = initial_ee_pose(xi0);
    let p = std::array::from_fn(|i| round_micro(p0[i] + position_offset[i]));
    let e = std::array::from_fn(|i| round_micro(e0[i] + euler_offset[i]));
    (p, e)
}

/// The scenario's set-point: [`ee_setpoint`] of [`XI0`] and the offsets.
pub fn default_ee_setpoint() -> ([f64; 3], [f64; 3]) {
    ee_setpoint(&XI0, &EE_POSITION_OFFSET, &EE_EULER_OFFSET)
}

/// One row of the paper's Table 3 (maximum absolute errors).
#[derive(Clone, Copy, Debug)]
pub struct PaperRow {
    pub name: &'static str,
    pub unit: &'static str,
    pub before: f64,
    pub after: f64,
}

/// Table 3 of Borlaug, Pettersen and Gravdahl: the largest absolute
/// tracking errors of the scenario before and after settling, per element of
/// xi (angles in rad). The master's analysis and the controller's tests
/// compare against it.
pub const TABLE3: [PaperRow; 14] = [
    PaperRow {
        name: "x",
        unit: "m",
        before: 0.1014,
        after: 4.2240e-4,
    },
    PaperRow {
        name: "y",
        unit: "m",
        before: 0.0078,
        after: 3.3649e-4,
    },
    PaperRow {
        name: "z",
        unit: "m",
        before: 0.0116,
        after: 0.0023,
    },
    PaperRow {
        name: "phi",
        unit: "rad",
        before: 0.0048,
        after: 0.0043,
    },
    PaperRow {
        name: "theta",
        unit: "rad",
        before: 0.0051,
        after: 0.0023,
    },
    PaperRow {
        name: "psi",
        unit: "rad",
        before: 0.0100,
        after: 2.5682e-7,
    },
    PaperRow {
        name: "q1",
        unit: "rad",
        before: 0.0018,
        after: 1.8732e-7,
    },
    PaperRow {
        name: "q2",
        unit: "rad",
        before: 0.0011,
        after: 1.7646e-7,
    },
    PaperRow {
        name: "q3",
        unit: "rad",
        before: 0.0034,
        after: 3.0269e-7,
    },
    PaperRow {
        name: "q4",
        unit: "rad",
        before: 0.0025,
        after: 1.3706e-7,
    },
    PaperRow {
        name: "q5",
        unit: "rad",
        before: 8.8742e-4,
        after: 2.3196e-7,
    },
    PaperRow {
        name: "q6",
        unit: "rad",
        before: 0.0022,
        after: 1.1751e-7,
    },
    PaperRow {
        name: "q7",
        unit: "rad",
        before: 6.5230e-4,
        after: 2.1077e-7,
    },
    PaperRow {
        name: "q8",
        unit: "rad",
        before: 4.5640e-4,
        after: 1.4460e-7,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_set_point_is_the_start_pose_moved_by_the_offsets() {
        let (p0, e0) = initial_ee_pose(&XI0);
        let (p, e) = default_ee_setpoint();
        for i in 0..3 {
            assert!((p[i] - p0[i] - EE_POSITION_OFFSET[i]).abs() <= 5e-7);
            assert!((e[i] - e0[i] - EE_EULER_OFFSET[i]).abs() <= 5e-7);
            assert_eq!(p[i], round_micro(p[i]));
            assert_eq!(e[i], round_micro(e[i]));
        }
        // master/README.md's table: (2.8267, 1.0721, 0.3992) m, (-0.0728, -0.0373, 0.6850) rad.
        let r4 = |x: f64| (x * 1e4).round() / 1e4;
        assert_eq!(p.map(r4), [2.8267, 1.0721, 0.3992]);
        assert_eq!(e.map(r4), [-0.0728, -0.0373, 0.685]);
    }
}
