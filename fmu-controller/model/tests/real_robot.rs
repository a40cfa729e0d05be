//! The real-robot settings (`ControllerSettings::for_the_real_robot`;
//! fmu-controller/README.md, "Settings for the real robot"): the STA
//! bandwidth-limited to 10 rad/s, the anti-windup holding alpha and bleeding
//! v, the
//! CLIK's end-effector speed and rate limits at 0.03 m/s and 0.05 rad/s and
//! its base linear weight at 5,
//! against the dynamics crate's plant at 1 ms, in the cases where the paper's
//! settings fail: a 0.5 m/s current, a thruster lag with a current, and large
//! set-points.

mod common;

use aiauv_controller_model::controller::{AntiWindup, ControllerSettings};
use aiauv_controller_model::reference::ReferenceSettings;
use aiauv_controller_model::types::Vec14;
use aiauv_dynamics::Params;
use common::episode::{
    Conditions, Episode, on_two_threads, run, run_offsets, run_with, single_axis_offsets,
};
use common::{default_scenario, setpoint_offset, system_settings};
use nalgebra::Vector3;

const H: f64 = 1e-3;

/// Worst after-settling error over Table 3's, per test: the worst measured
/// over its cases, bounded at about 2x (the runs are deterministic; 2x leaves
/// room for rounding-level changes of the chatter's realisation and catches
/// a loop that holds the end effector less tightly).
/// 100 ms lag and 0.5 m/s, 8 directions: 38.6x (from 270 deg).
const LAG_CURRENT_RATIO: f64 = 80.0;
/// The 32 currents at the edge of the actuators: 59.2x (0.55 m/s from 90
/// deg, Jacobi).
const EDGE_RATIO: f64 = 120.0;
/// A thruster failed at 5 s, 28 cases: 47.1x (thruster 3 dead,
/// Gauss-Seidel); thruster 1 dead with the 100 ms lag alone 143.3x (it
/// settles late, 23.29 s, with the base still moving).
const FAILED_RATIO: f64 = 100.0;
const FAILED_LAG_1_RATIO: f64 = 300.0;

fn real() -> ControllerSettings {
    system_settings().for_the_real_robot()
}

fn current(speed: f64, deg: f64) -> Conditions {
    let a = deg.to_radians();
    Conditions {
        current: Vector3::new(speed * a.cos(), speed * a.sin(), 0.0),
        ..Conditions::default()
    }
}

fn show(label: &str, e: &Episode) {
    println!(
        "{label}: t_s {:?}, worst / Table 3 {:?}, largest command {:.1} N, joint torque {:.1} N.m, \
         thrust p-p {:.3} N, TV {:.3} N/s over the last 5 s, failed {:?}",
        e.t_s,
        e.worst_table3_ratio(),
        e.max_commanded,
        e.max_joint_torque,
        e.p2p_last5.amax(),
        e.tv_last5.amax(),
        e.failed
    );
    println!(
        "{label}: saturated {} steps ({} after settling), last at {:?} s",
        e.saturated_steps, e.saturated_after_settling, e.last_saturated
    );
}

/// Settled by `t_max`, no command clipped once settled (the allocation's
/// demand within the thrust and joint-torque limits on every step from t_s
/// on, counted before the clamp: the end effector held without an actuator
/// at its limit), joints inside 65 deg.
fn assert_settles(label: &str, e: &Episode, t_max: f64) {
    assert_settles_clipped(label, e, t_max, 0);
}

/// [`assert_settles`] with at most `clipped_max` clipped steps after
/// settling.
fn assert_settles_clipped(label: &str, e: &Episode, t_max: f64, clipped_max: usize) {
    assert!(e.failed.is_none(), "{label}: {:?}", e.failed);
    assert!(
        e.t_s.is_some_and(|t| t <= t_max),
        "{label}: t_s {:?}",
        e.t_s
    );
    assert!(
        e.saturated_after_settling <= clipped_max,
        "{label}: {} clipped steps after settling (at most {clipped_max})",
        e.saturated_after_settling
    );
    assert!(e.max_joint_angle <= 65f64.to_radians(), "{label}");
}

/// No thruster failed in these runs: the fault detection must not find one.
fn assert_no_false_alarm(label: &str, e: &Episode) {
    assert!(
        e.thrusters_found_failed.is_empty(),
        "{label}: thrusters {:?} found failed",
        e.thrusters_found_failed
    );
}

#[test]
fn the_default_scenario_with_the_real_robot_settings() {
    // Slower than the paper's settings (14.66 s against 9.34 s: the CLIK's
    // 0.03 m/s), closer to Table 3 after settling (0.97x against 5.46x), the
    // thrust as steady at rest (0.073 N p-p, 0.015 N/s), never clipped.
    let (xi0, sp) = default_scenario();
    for jacobi in [false, true] {
        let e = run_with(
            &xi0,
            &sp,
            real(),
            &Params::default(),
            H,
            20.0,
            jacobi,
            &Conditions::default(),
        );
        show(&format!("default, jacobi {jacobi}"), &e);
        assert_settles("default", &e, 15.5);
        assert_no_false_alarm("default", &e);
        // Measured 0.97x, 0.073 N, 0.015 N/s (both orderings); bounds 2.7-3x.
        let r = e.worst_table3_ratio().unwrap();
        assert!(r <= 3.0, "worst / Table 3 = {r}");
        assert_never_clipped_and_steady("default", &e);
    }
}

/// No step clipped, and the thrust steady over the last 5 s (the default
/// scenario with the real-robot settings: 0.073 N, 0.015 N/s; bounds 2.7x).
fn assert_never_clipped_and_steady(label: &str, e: &Episode) {
    assert!(
        e.saturated_steps == 0,
        "{label}: {} clipped steps",
        e.saturated_steps
    );
    assert!(
        e.p2p_last5.amax() <= 0.2 && e.tv_last5.amax() <= 0.04,
        "{label}: p-p {} N, TV {} N/s",
        e.p2p_last5.amax(),
        e.tv_last5.amax()
    );
}

#[test]
fn a_half_metre_per_second_current_from_eight_directions() {
    // With the paper's settings 4 of the 8 directions (90, 135, 270, 315
    // deg) lose the pose within a second: the back-calculation writes the
    // coupled deficit of the clipped thrusters into v. With the real-robot
    // settings all 8 settle at 14.56-14.66 s in both orderings. (Before the
    // levelling, Gauss-Seidel lost 315 deg: thrusters and joint motors at
    // their limits from 25 ms on.) Where the current keeps the thrusters
    // above half their limit (90, 135, 270, 315 deg) the levelling goes on
    // reshaping the body after the end effector has settled, and the joints
    // and base lag their still-moving reference by 22-38x Table 3's
    // after-settling errors (at most 1.01x in the other four directions and
    // without levelling); the end effector stays within 1 mm / 1 mrad.
    let (xi0, sp) = default_scenario();
    let paper = run_with(
        &xi0,
        &sp,
        system_settings(),
        &Params::default(),
        H,
        30.0,
        false,
        &current(0.5, 90.0),
    );
    show("paper's settings, 0.5 m/s from 90 deg", &paper);
    assert!(paper.t_s.is_none());
    for jacobi in [false, true] {
        for k in 0..8 {
            let deg = 45.0 * k as f64;
            let e = run_with(
                &xi0,
                &sp,
                real(),
                &Params::default(),
                H,
                30.0,
                jacobi,
                &current(0.5, deg),
            );
            let label = format!("0.5 m/s from {deg} deg, jacobi {jacobi}");
            show(&label, &e);
            assert_settles(&label, &e, 15.5);
            assert_no_false_alarm(&label, &e);
            let r = e.worst_table3_ratio().unwrap();
            let loaded = [90.0, 135.0, 270.0, 315.0].contains(&deg);
            assert!(
                r <= if loaded { 40.0 } else { 1.1 },
                "{label}: worst / Table 3 = {r}"
            );
        }
    }
}

#[test]
fn currents_at_the_edge_of_the_actuators() {
    // 0.5 m/s holds with a margin only while v does not wind up on the
    // steps the allocation clips. The cases: 0.55 m/s from the scenario's
    // set-point, and 0.5 m/s from the set-point as the .ssp gives it (six
    // decimals: 2.826711, ...; the Jacobi 315 deg case of the current-off
    // study was lost through the FMUs from it), 8 directions, both
    // orderings. With the bleed (AntiWindup::Bleed) all 32 settle. With v
    // left to integrate (AntiWindup::Off, which is that here: alpha never
    // leaves its start value in these runs) 4 were lost: 0.55 m/s from 90
    // deg in both orderings and from 135 deg in Jacobi (the chain folds
    // within 2 s, joint motors at +-20 N.m in a zig-zag along the body),
    // and 0.5 m/s from 315 deg in Jacobi. The loss is sensitive to the
    // set-point at the millimetre level, so the contrast asserted is "at
    // least 2 lost", not the list.
    let (xi0, sp) = default_scenario();
    let ssp = nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(2.826711, 1.072058, 0.399203),
        nalgebra::UnitQuaternion::from_euler_angles(-0.072836, -0.037298, 0.685034),
    );
    let mut cases = Vec::new();
    for (speed, setpoint) in [(0.55, sp), (0.5, ssp)] {
        for jacobi in [false, true] {
            for k in 0..8 {
                cases.push((speed, setpoint, jacobi, 45.0 * k as f64));
            }
        }
    }
    let run_all = |s: &ControllerSettings| -> Vec<(String, Episode)> {
        on_two_threads(&cases, |&(speed, setpoint, jacobi, deg)| {
            let e = run_with(
                &xi0,
                &setpoint,
                s.clone(),
                &Params::default(),
                H,
                30.0,
                jacobi,
                &current(speed, deg),
            );
            (format!("{speed} m/s from {deg} deg, jacobi {jacobi}"), e)
        })
    };
    for (label, e) in run_all(&real()) {
        show(&label, &e);
        if label.starts_with("0.55 m/s from 90 deg") {
            // Across the body at 0.55 m/s the end effector is held, but only
            // with the actuators at their limits: the allocation clips on
            // every step (measured 15 410 and 15 417 of the 15 420-odd steps
            // after t_s). A limit of the robot, asserted as one: at least 90 %.
            let after = (30.0 - e.t_s.unwrap_or(30.0)) / H;
            assert_settles_clipped(&label, &e, 15.5, usize::MAX);
            assert!(
                e.saturated_after_settling as f64 >= 0.9 * after,
                "{label}: {} clipped steps after settling",
                e.saturated_after_settling
            );
        } else {
            assert_settles(&label, &e, 15.5);
        }
        assert_no_false_alarm(&label, &e);
        let r = e.worst_table3_ratio().unwrap();
        assert!(r <= EDGE_RATIO, "{label}: worst / Table 3 = {r}");
    }
    let free_v = ControllerSettings {
        anti_windup: AntiWindup::Off,
        ..real()
    };
    let lost: Vec<String> = run_all(&free_v)
        .into_iter()
        .filter(|(_, e)| e.t_s.is_none())
        .map(|(label, _)| label)
        .collect();
    println!("v left to integrate, lost: {lost:?}");
    assert!(lost.len() >= 2, "lost {lost:?}");
}

#[test]
fn thruster_lag_and_a_current() {
    // Plant and controller 100 ms, 0.5 m/s from every direction
    // (Gauss-Seidel): all settle at 14.57-14.66 s; worst after-settling error
    // 38.6x Table 3 (from 270 deg; the lag's PI base loop).
    let (xi0, sp) = default_scenario();
    let params = Params {
        thruster_time_constant: 0.1,
        ..Params::default()
    };
    let settings = ControllerSettings {
        thruster_time_constant: 0.1,
        ..real()
    };
    for k in 0..8 {
        let deg = 45.0 * k as f64;
        let e = run_with(
            &xi0,
            &sp,
            settings.clone(),
            &params,
            H,
            30.0,
            false,
            &current(0.5, deg),
        );
        let label = format!("lag 100 ms, 0.5 m/s from {deg} deg");
        show(&label, &e);
        assert_settles(&label, &e, 15.5);
        assert_no_false_alarm(&label, &e);
        let r = e.worst_table3_ratio().unwrap();
        assert!(r <= LAG_CURRENT_RATIO, "{label}: worst / Table 3 = {r}");
    }
}

#[test]
fn single_axis_offsets_with_the_real_robot_settings() {
    // The 48 single-axis offsets of `large_setpoints.rs` (bent and straight
    // start; +-0.5, +-1 m; +-0.3, +-0.5 rad), 60 s, both orderings: all 48
    // settle (44 with the paper's settings). With the base linear weight at
    // 20, bent +1 m in y did not: the joints took the move, and their motors
    // reached 20 N.m. The slowest settles at 40.07 s; bound 50 s (a 60 s
    // run with the verdict's 5 s dwell leaves no room for 2x: 1.25x).
    let cases = single_axis_offsets();
    assert_eq!(cases.len(), 48);
    for jacobi in [false, true] {
        let results = run_offsets(&cases, &real(), 60.0, jacobi);
        let slowest = results.iter().filter_map(|r| r.1.t_s).fold(0.0, f64::max);
        println!("jacobi {jacobi}: slowest t_s {slowest:.2} s");
        for (label, e) in &results {
            assert_settles(label, e, 50.0);
            assert_no_false_alarm(label, e);
        }
    }
}

#[test]
fn combined_offsets_that_need_the_levelling() {
    // Four of the 20 seeded combined offsets of studies/real-robot.toml
    // (bent start) that did not settle within 60 s before the levelling, in
    // either ordering: their end-effector orientations need a base roll or
    // a shape whose restoring roll moment (1.2 N.m) the thrusters, with
    // little roll authority in these shapes, cannot hold (two at 50 N from
    // 8 s on, 0.1 rad off; the last one then lost the pose at 34 s). With
    // the levelling they settle at 13.7-37.0 s, largest command 35-50 N.
    // The unloading alone (no levelling) settles the first one too, at
    // 14.9 s; without either it is lost.
    let bent = Vec14::from_row_slice(&aiauv_dynamics::scenario::XI0);
    let offsets = [
        ([-0.263, -0.015, 0.010], [-0.228, 0.296, 0.216]),
        ([-0.498, -0.514, -0.630], [-0.261, 0.252, 0.040]),
        ([0.115, -0.204, -0.075], [-0.167, 0.158, 0.225]),
        ([0.574, 0.549, 0.456], [-0.128, 0.270, 0.307]),
    ];
    let with_gains = |level_gain: f64, unload_gain: f64| ControllerSettings {
        reference: ReferenceSettings {
            level_gain,
            unload_gain,
            ..real().reference
        },
        ..real()
    };
    let (dp, de) = offsets[0];
    let first = |s: ControllerSettings| {
        run(
            &bent,
            &setpoint_offset(&bent, dp, de),
            s,
            &Params::default(),
            H,
            60.0,
            false,
        )
    };
    let e = first(with_gains(0.0, 0.0));
    show("without the levelling and the unloading", &e);
    assert!(
        e.t_s.is_none(),
        "settled without the levelling and the unloading"
    );
    let e = first(with_gains(0.0, real().reference.unload_gain));
    show("with the unloading alone", &e);
    assert_settles("with the unloading alone", &e, 20.0);
    for jacobi in [false, true] {
        for (dp, de) in offsets {
            let e = run(
                &bent,
                &setpoint_offset(&bent, dp, de),
                real(),
                &Params::default(),
                H,
                60.0,
                jacobi,
            );
            let label = format!("{dp:?} {de:?}, jacobi {jacobi}");
            show(&label, &e);
            assert_settles(&label, &e, 40.0);
            assert_no_false_alarm(&label, &e);
        }
    }
}

/// `n` offsets uniform in the balls |dp| <= 1 m and |de| <= 0.5 rad (de
/// added to the end effector's Euler angles, as the study's `ee.orientation`
/// ball is), from the project's SplitMix64 with `seed`.
fn random_offsets(n: usize, seed: u64) -> Vec<([f64; 3], [f64; 3])> {
    let mut rng = aiauv_dynamics::rng::SplitMix64::new(seed);
    let mut ball = |radius: f64| -> [f64; 3] {
        let (a, b) = rng.normal_pair();
        let (c, _) = rng.normal_pair();
        let norm = (a * a + b * b + c * c).sqrt();
        let r = radius * rng.uniform().cbrt() / norm;
        [a * r, b * r, c * r]
    };
    (0..n).map(|_| (ball(1.0), ball(0.5))).collect()
}

/// Label, start, position and Euler-angle offsets, Jacobi ordering.
type CombinedCase = (String, Vec14, [f64; 3], [f64; 3], bool);

#[test]
fn twenty_seeded_combined_offsets_from_each_start() {
    // The Rust loop with offsets of its own (seed
    // 20261218; the study's seed 20261217 draws others, through the FMUs,
    // where all 80 settle): 20 combined offsets, from the bent and the
    // straight start, both orderings, 60 s. Settled means 1 mm / 1 mrad,
    // forces within 50 N, joint torques within 20 N.m and joints within
    // 65 deg (assert_settles). All 80 settle, the slowest at 37.3 s (bound
    // 45 s, 1.2x: the 60 s run and the 5 s dwell leave no room for 2x).
    //
    // Without the unloading term (ik_unload_gain 0, the levelling alone)
    // 78 settled, the slowest at 42.8 s: offset 14 from the straight start,
    // dp (-0.34, -0.46, -0.37) m, de (+0.24, -0.22, +0.35) rad, was lost in
    // both orderings. Its roll offset needs the nearly straight body rolled
    // 0.13 rad against its righting moment, where the thrusters have little
    // roll authority: thruster 5 held it at 50 N from 9.5 s, thrusters 3 and
    // 4 reached their limits at 9.98 s, and the roll was lost (0.3 rad by
    // 11 s). The levelling tipped it: descending the hydrostatic potential
    // moved joints 4 and 6 towards a shape with even less roll authority.
    // The unloading descends the needed thrust itself (README "Large
    // set-points"); it settles at 27.9 s.
    let offsets = random_offsets(20, 20261218);
    let bent = Vec14::from_row_slice(&aiauv_dynamics::scenario::XI0);
    let mut cases = Vec::new();
    for (start, xi0) in [("bent", bent), ("straight", Vec14::zeros())] {
        for jacobi in [false, true] {
            for (k, &(dp, de)) in offsets.iter().enumerate() {
                cases.push((
                    format!("{start} offset {k}, jacobi {jacobi}"),
                    xi0,
                    dp,
                    de,
                    jacobi,
                ));
            }
        }
    }
    let run_all = |s: &ControllerSettings, cases: &[CombinedCase]| {
        on_two_threads(cases, |(label, xi0, dp, de, jacobi)| {
            let sp = setpoint_offset(xi0, *dp, *de);
            let e = run(xi0, &sp, s.clone(), &Params::default(), H, 60.0, *jacobi);
            (label.clone(), e)
        })
    };
    let results = run_all(&real(), &cases);
    let slowest = results.iter().filter_map(|r| r.1.t_s).fold(0.0, f64::max);
    println!("slowest t_s {slowest:.2} s");
    for (label, e) in &results {
        show(label, e);
        assert!(e.failed.is_none(), "{label}: {:?}", e.failed);
        assert_settles(label, e, 45.0);
        assert_no_false_alarm(label, e);
    }
    // The case the levelling alone lost, without the unloading.
    let without = ControllerSettings {
        reference: ReferenceSettings {
            unload_gain: 0.0,
            ..real().reference
        },
        ..real()
    };
    let straight_14: Vec<_> = cases
        .iter()
        .filter(|c| c.0.starts_with("straight offset 14,"))
        .cloned()
        .collect();
    for (label, e) in run_all(&without, &straight_14) {
        show(&format!("{label}, unloading off"), &e);
        assert!(e.failed.is_none(), "{label}: {:?}", e.failed);
        assert!(e.t_s.is_none(), "{label} settles without the unloading");
    }
}

#[test]
fn a_failed_thruster_is_found_and_left_out() {
    // Each thruster in turn fails completely at 5 s (the plant FMU's
    // thruster_failure_*), default scenario, 30 s. Without the fault
    // detection 3 of 7 settle (thrusters 3, 4, 5; 1, 2, 6, 7 lose the pose
    // by 0.2-3 m); with it, the failed thruster is found within 0.2 s and
    // all 7 settle at 14.65-14.71 s in both orderings, within 47.1x Table 3.
    // A 30 % thruster (factor 0.3) settles by 14.67 s, and with a 100 ms lag
    // the controller knows, by 14.66 s (thruster 1: 23.3 s).
    let (xi0, sp) = default_scenario();
    let fail = |k: usize, factor: f64| Conditions {
        thruster_failure: Some((k, 5.0, factor)),
        ..Conditions::default()
    };
    let without = ControllerSettings {
        thruster_fault_detection: false,
        ..real()
    };
    let e = run_with(
        &xi0,
        &sp,
        without,
        &Params::default(),
        H,
        30.0,
        false,
        &fail(0, 0.0),
    );
    show("thruster 1 failed, no detection", &e);
    assert!(e.t_s.is_none(), "settled without the detection");
    let lag = Params {
        thruster_time_constant: 0.1,
        ..Params::default()
    };
    let lagged = ControllerSettings {
        thruster_time_constant: 0.1,
        ..real()
    };
    for k in 0..7 {
        for (what, settings, params, jacobi, factor) in [
            ("dead", real(), Params::default(), false, 0.0),
            ("dead, Jacobi", real(), Params::default(), true, 0.0),
            ("30 %", real(), Params::default(), false, 0.3),
            ("dead, 100 ms lag", lagged.clone(), lag.clone(), false, 0.0),
        ] {
            let e = run_with(
                &xi0,
                &sp,
                settings,
                &params,
                H,
                30.0,
                jacobi,
                &fail(k, factor),
            );
            let label = format!("thruster {} {what}", k + 1);
            show(&label, &e);
            // Only the failed thruster is ever found; one that is barely
            // commanded when it fails (thruster 2 at 30 %: a few newtons)
            // cannot be told from a healthy one, and need not be.
            assert!(
                e.thrusters_found_failed.iter().all(|&i| i == k),
                "{label}: found {:?}",
                e.thrusters_found_failed
            );
            if factor == 0.0 {
                assert_eq!(e.thrusters_found_failed, vec![k], "{label}");
            }
            // The allocation's estimate at the end: 0 for a dead thruster
            // that is still commanded after it was found, and its factor
            // for the 30 % one (measured 0.300-0.306). Thruster 3, little
            // used in this shape, keeps its estimate from when it was found
            // (0.18-0.31 dead, 0.45 at 30 %); the allocation then still
            // counts on a little of it, which the STA makes up.
            let eff = e.effectiveness_end[k];
            let bound = match (k, factor == 0.0) {
                (2, true) => 0.35,
                (2, false) => 0.5,
                (_, true) => 0.01,
                (_, false) => 0.31,
            };
            if !e.thrusters_found_failed.is_empty() {
                assert!(eff <= bound, "{label}: effectiveness {eff}");
            }
            assert_settles(&label, &e, 25.0);
            let r = e.worst_table3_ratio().unwrap();
            let bound = if what.contains("lag") && k == 0 {
                FAILED_LAG_1_RATIO
            } else {
                FAILED_RATIO
            };
            assert!(r <= bound, "{label}: worst / Table 3 = {r}");
        }
    }
}

/// One case of [`the_real_sensor_settings_hold_them_with_a_perfect_sensor`]:
/// label, ordering (Jacobi), the 100 ms lag on both sides, the conditions.
type SensorCase = (String, bool, bool, Conditions);

#[test]
fn the_real_sensor_settings_hold_them_with_a_perfect_sensor() {
    // The real-sensor settings (preset real-sensors), designed for a
    // navigation-grade sensor, with a perfect one: the band that follows
    // the noise quickens to the paper's observer within about 0.3 s and the
    // STA to the real-robot settings' 10 rad/s (the thrusters showing no
    // lag the controller does not model; README, "Real sensors"), so they
    // hold what the real-robot settings hold. Without it (the band as
    // designed) 6 of this file's 8 tests failed: a 0.5 m/s current
    // unsettled, Table 3 at 18.8x on the default scenario, a dead thruster
    // with a 100 ms lag at 565x. Measured: default scenario 14.655 s, 0.97x
    // Table 3, 0.073 N p-p; 0.5 m/s from 8 directions, both orderings,
    // 1.05-1.47x (0, 45, 180, 225 deg; the real-robot settings 0.97-1.01x)
    // and 21.9-34.8x where the current loads the thrusters beyond half
    // their limit (the real-robot settings 22-38x); with the 100 ms lag at
    // most 35.6x; each thruster dead at 5 s found and left out, at most
    // 48.2x (thruster 1 with the lag 142x, settled 23.3 s as with the
    // real-robot settings). The heavier offset tests above pass too with
    // these settings (slowest single-axis offset 40.07 s, combined 37.32 s;
    // run by hand, not here).
    let (xi0, sp) = default_scenario();
    let mut cases: Vec<SensorCase> = Vec::new();
    for jacobi in [false, true] {
        let c = Conditions::default();
        cases.push((format!("default, jacobi {jacobi}"), jacobi, false, c));
        for k in 0..8 {
            let deg = 45.0 * k as f64;
            let c = current(0.5, deg);
            cases.push((
                format!("0.5 m/s from {deg} deg, jacobi {jacobi}"),
                jacobi,
                false,
                c,
            ));
        }
    }
    for k in 0..8 {
        let deg = 45.0 * k as f64;
        cases.push((
            format!("lag 100 ms, 0.5 m/s from {deg} deg"),
            false,
            true,
            current(0.5, deg),
        ));
    }
    for k in 0..7 {
        let c = Conditions {
            thruster_failure: Some((k, 5.0, 0.0)),
            ..Conditions::default()
        };
        cases.push((format!("thruster {} dead", k + 1), false, false, c.clone()));
        if k == 0 {
            cases.push(("thruster 1 dead, 100 ms lag".into(), false, true, c));
        }
    }
    let runs = on_two_threads(&cases, |(label, jacobi, lagged, c)| {
        let lag = if *lagged { 0.1 } else { 0.0 };
        let settings = ControllerSettings {
            thruster_time_constant: lag,
            ..system_settings().for_real_sensors()
        };
        let params = Params {
            thruster_time_constant: lag,
            ..Params::default()
        };
        let e = run_with(&xi0, &sp, settings, &params, H, 30.0, *jacobi, c);
        (label.clone(), e)
    });
    for ((label, ..), (_, e)) in cases.iter().zip(&runs) {
        show(label, e);
        let dead = label.contains("dead");
        assert_settles(label, e, if dead { 25.0 } else { 15.5 });
        let r = e.worst_table3_ratio().unwrap();
        let loaded = ["90 deg", "135 deg", "270 deg", "315 deg"]
            .iter()
            .any(|d| label.contains(d));
        // Bounds about 2x the measured worst of each kind; the paper's value
        // itself on the default scenario (the criterion).
        let bound = match () {
            _ if label.starts_with("default") => 1.0,
            _ if label == "thruster 1 dead, 100 ms lag" => FAILED_LAG_1_RATIO,
            _ if dead => FAILED_RATIO,
            _ if label.starts_with("lag") => LAG_CURRENT_RATIO,
            _ if loaded => 70.0,
            _ => 3.0,
        };
        assert!(
            r <= bound,
            "{label}: worst / Table 3 = {r} (at most {bound})"
        );
        if dead {
            let k: usize = label["thruster ".len()..][..1].parse().unwrap();
            assert_eq!(e.thrusters_found_failed, vec![k - 1], "{label}");
        } else {
            assert_no_false_alarm(label, e);
        }
        if label.starts_with("default") {
            assert_never_clipped_and_steady(label, e);
        }
    }
}
