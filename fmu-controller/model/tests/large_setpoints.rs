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
    for (name, ep) in &results {
        println!(
            "{name}: t_s {:?}, saturated {} steps ({} after settling), last at {:?} s, largest command {:.2} N, joint torque {:.2} N.m",
            ep.t_s,
            ep.saturated_steps,
            ep.saturated_after_settling,
            ep.last_saturated,
            ep.max_commanded,
            ep.max_joint_torque
        );
        assert!(ep.failed.is_none(), "{name}: {:?}", ep.failed);
        // Measured: settled by 18.0 s; 30 s runs leave 12 s of staying settled.
        let t_s = ep.t_s.unwrap_or_else(|| panic!("{name}: did not settle"));
        assert!(t_s <= 20.0, "{name}: t_s {t_s}");
        // The allocation's demand, counted before the clamp: within the
        // limits on every step except in the cases of CLIPPED, and never
        // after settling except where it says so.
        let (steps_max, after_max) = CLIPPED
            .iter()
            .find(|c| name.starts_with(c.0))
            .map_or((0, 0), |c| (c.1, c.2));
        assert!(
            ep.saturated_steps <= steps_max,
            "{name}: {} clipped steps (at most {steps_max})",
            ep.saturated_steps
        );
        assert!(
            ep.saturated_after_settling <= after_max,
            "{name}: {} clipped steps after settling (at most {after_max})",
            ep.saturated_after_settling
        );
        if after_max > 0 {
            // Held, but with a thruster at its limit to the end of the run.
            assert!(ep.last_saturated.is_some_and(|t| t > 29.9), "{name}");
        }
        // The joints stay inside the +-65 deg the reference keeps.
        assert!(
            ep.max_joint_angle < 65f64.to_radians(),
            "{name}: {}",
            ep.max_joint_angle
        );
    }
}

/// The settling cases whose allocation clips (label prefix, most clipped
/// steps, most after settling), both orderings; every other case never
/// clips. Measured (Gauss-Seidel / Jacobi): bent +0.5 m in x 3133 / 3108
/// steps, the last at 9.0 s, before t_s = 11.6 s; the three straight roll
/// offsets 1 step at 0.52 s; bent -0.5 rad in roll 26 710 / 26 711 steps,
/// every step from t_s = 12.1 s to the end of the run: its end effector is
/// within 1 mm / 1 mrad, with a thruster held at its limit. Bounds: 2x the
/// counts; the steps after settling bounded by the run.
const CLIPPED: [(&str, usize, usize); 5] = [
    ("bent x +0.5", 6300, 0),
    ("straight roll +0.3", 2, 0),
    ("straight roll -0.3", 2, 0),
    ("straight roll -0.5", 2, 0),
    ("bent roll -0.5", 30_000, 18_000),
];

#[test]
fn single_axis_offsets_settle_gauss_seidel() {
    envelope(false);
}

#[test]
fn single_axis_offsets_settle_jacobi() {
    envelope(true);
}

/// The cases [`DO_NOT_SETTLE`] lists, run as long as the envelope's (30 s),
/// in both orderings: none settles within it, and each keeps its actuators
/// clipped for seconds on the way. (Bent +1 m in x is clipped only until
/// 10.4 s and is still converging: in a longer run it settles, at about
/// 31 s.)
#[test]
fn the_cases_that_do_not_settle_stay_unsettled() {
    let cases: Vec<_> = single_axis_offsets()
        .into_iter()
        .filter(|&(start, _, axis, m)| DO_NOT_SETTLE.contains(&(start, axis, m)))
        .collect();
    assert_eq!(cases.len(), DO_NOT_SETTLE.len());
    for jacobi in [false, true] {
        for (name, ep) in &run_offsets(&cases, &system_settings(), 30.0, jacobi) {
            println!(
                "{name}: t_s {:?}, saturated {} steps, last at {:?} s, largest command {:.2} N, joint torque {:.2} N.m, failed {:?}",
                ep.t_s,
                ep.saturated_steps,
                ep.last_saturated,
                ep.max_commanded,
                ep.max_joint_torque,
                ep.failed
            );
            assert!(ep.failed.is_none(), "{name}: {:?}", ep.failed);
            assert!(ep.t_s.is_none(), "{name}: settled at {:?}", ep.t_s);
            // Measured 2314 (bent z +1, Gauss-Seidel) to 21 547 clipped
            // steps (bent y +1, whose joint motors also reach 20 N.m).
            assert!(
                ep.saturated_steps >= 1000,
                "{name}: only {} clipped steps",
                ep.saturated_steps
            );
        }
    }
}
