//! Large set-points: the
//! end-effector set-point offset from the bent start (the scenario's xi0)
//! and from the straight start, one axis at a time, +-0.5 and +-1.0 m in x,
//! y, z and +-0.3 and +-0.5 rad in roll, pitch, yaw, in both orderings at
//! 1 ms, against the dynamics crate's plant.
//!
//! Measured, 30 and 60 s runs (the same verdicts in both orderings): 44 of
//! the 48 cases settle (1 mm / 1 mrad) with the IK bend barrier
//! (ik_bend_gain = 1, ik_bend_min = 0.5 rad, the defaults); without it
//! (ik_bend_gain = 0) 39 did: bent +0.5 m in x and straight +-0.3, -0.5 rad
//! in roll are the cases it brings in. Five of the 44 touch the 50 N thrust
//! limit on the way (bent +0.5 m in x, -0.5 rad in roll; straight +-0.3 and
//! -0.5 rad in roll). Four do not settle, listed in [`DO_NOT_SETTLE`] and in
//! fmu-controller/README.md ("Large set-points"): they saturate the
//! thrusters for seconds and the loop loses the reference.

use aiauv_dynamics::Params;

mod common;
use common::episode::{run_offsets, single_axis_offsets};
use common::system_settings;

/// (start, axis 0..6 = x y z roll pitch yaw, offset) of the cases that do not settle.
const DO_NOT_SETTLE: [(&str, usize, f64); 4] = [
    ("bent", 0, 1.0),
    ("bent", 1, 1.0),
    ("bent", 2, 1.0),
    ("straight", 3, 0.5),
];

fn envelope(jacobi: bool) {
    let cases: Vec<_> = single_axis_offsets()
        .into_iter()
        .filter(|&(start, _, axis, m)| !DO_NOT_SETTLE.contains(&(start, axis, m)))
        .collect();
    assert_eq!(cases.len(), 44);
    let results = run_offsets(&cases, &system_settings(), 30.0, jacobi);
    let limits = Params::default();
    for (name, ep) in &results {
        assert!(ep.failed.is_none(), "{name}: {:?}", ep.failed);
        // Measured: settled by 18.0 s; 30 s runs leave 12 s of staying settled.
        let t_s = ep.t_s.unwrap_or_else(|| panic!("{name}: did not settle"));
        assert!(t_s <= 20.0, "{name}: t_s {t_s}");
        assert!(ep.max_thrust <= limits.thrust_max, "{name}");
        assert!(
            ep.max_joint_torque <= limits.tau_q_max.iter().cloned().fold(0.0, f64::max),
            "{name}"
        );
        // The joints stay inside the +-65 deg the reference keeps.
        assert!(
            ep.max_joint_angle < 65f64.to_radians(),
            "{name}: {}",
            ep.max_joint_angle
        );
    }
}

#[test]
fn single_axis_offsets_settle_gauss_seidel() {
    envelope(false);
}

#[test]
fn single_axis_offsets_settle_jacobi() {
    envelope(true);
}
