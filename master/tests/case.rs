//! `aiauv-master case`: one closed-loop case as JSON metrics (the unit of
//! work of the robustness-study runner in study/).

mod common;

use std::process::{Command, Output};

fn case(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aiauv-master"))
        .args(["case", "--system"])
        .arg(common::ssp())
        .args(args)
        .output()
        .unwrap()
}

/// The JSON text of a value `"key": value` on its own line (the writer puts
/// one key per line).
fn field<'a>(json: &'a str, key: &str) -> &'a str {
    let tag = format!("\n  \"{key}\": ");
    let start = json
        .find(&tag)
        .unwrap_or_else(|| panic!("no {key} in {json}"))
        + tag.len();
    let rest = &json[start..];
    let end = rest.find(",\n").or_else(|| rest.find("\n}")).unwrap();
    &rest[..end]
}

fn numbers(list: &str) -> Vec<f64> {
    list.trim_matches(|c| c == '[' || c == ']')
        .split(',')
        .map(|x| x.trim().parse().unwrap())
        .collect()
}

/// Every line but the wall times.
fn without_wall(json: &str) -> String {
    json.lines()
        .filter(|l| !l.contains("\"wall_time\"") && !l.contains("\"loop_time\""))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_case_prints_its_metrics_and_is_deterministic() {
    let a = case(&["--stop", "0.5"]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let json = String::from_utf8(a.stdout).unwrap();
    assert!(json.starts_with('{') && json.trim_end().ends_with('}'));
    for key in [
        "failed",
        "failure_message",
        "failure_time",
        "settled",
        "t_s",
        "steps",
        "after_max",
        "after_ratio",
        "rms_error",
        "final_ee_position_error",
        "final_ee_orientation_error",
        "max_thrust",
        "max_joint_torque",
        "thrust_tv_run",
        "thrust_tv_last5",
        "thrust_p2p_last5",
        "thrust_energy",
        "max_ee_position_error",
        "max_ee_orientation_error",
        "wall_time",
    ] {
        field(&json, key);
    }
    // No timed change: an empty schedule and nothing around it.
    assert_eq!(field(&json, "set_at"), "[]");
    assert_eq!(field(&json, "last_change_time"), "null");
    assert_eq!(field(&json, "t_s_after_last_change"), "null");
    // The largest error over the run: about the initial one (the
    // end-effector starts 0.2693 m from its set-point; over the first
    // steps it drifts 0.4 um further before the controller moves it).
    let max: f64 = field(&json, "max_ee_position_error").parse().unwrap();
    let initial: f64 = field(&json, "initial_ee_position_error").parse().unwrap();
    assert!(max >= initial && max < initial + 1e-4, "{max} {initial}");
    assert_eq!(field(&json, "failed"), "false");
    assert_eq!(field(&json, "steps"), "500");
    // 0.5 s is too short to settle: no after-settling numbers.
    assert_eq!(field(&json, "settled"), "false");
    assert_eq!(field(&json, "t_s"), "null");
    assert!(field(&json, "after_max").contains("\"q8\": null"));
    // 14 DOF in the paper's order, each with a finite RMS.
    let rms = field(&json, "rms_error");
    assert_eq!(rms.matches(": ").count(), 14, "{rms}");
    assert!(
        rms.starts_with("{\"x\": ") && !rms.contains("null"),
        "{rms}"
    );
    let thrust: f64 = field(&json, "max_thrust").parse().unwrap();
    assert!(thrust > 1.0 && thrust < 50.0, "{thrust}");
    let energy: f64 = field(&json, "thrust_energy").parse().unwrap();
    assert!(energy > 0.0 && energy < 0.5 * 7.0 * 50.0, "{energy}");
    // Run again: bit-identical but for the wall times.
    let b = case(&["--stop", "0.5"]);
    assert_eq!(
        without_wall(&json),
        without_wall(&String::from_utf8(b.stdout).unwrap())
    );
}

/// The 15 s case, measured: worst after-settling error 2.13x Table 3's (q6),
/// thrust 0.238 N peak-to-peak over the last 5 s. Bounds about 2.4x: 5x
/// (below the paper's own 10x claim) and 0.6 N.
const WORST_RATIO_BOUND: f64 = 5.0;
const P2P_BOUND: f64 = 0.6;

#[test]
fn a_case_settles_and_compares_with_table_3() {
    let dir = common::temp_dir("case-json");
    let path = dir.join("case.json");
    // 15 s: t_s (9.34 s) and the 5 s dwell of the settled verdict.
    let p = case(&["--stop", "15", "--json", path.to_str().unwrap()]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    assert!(p.stdout.is_empty(), "--json writes the file, not stdout");
    let json = std::fs::read_to_string(&path).unwrap();
    assert_eq!(field(&json, "settled"), "true");
    let t_s: f64 = field(&json, "t_s").parse().unwrap();
    assert!((9.2..9.5).contains(&t_s), "{t_s}");
    // Table 3 after settling, per DOF: the worst ratio to the paper.
    let ratio = field(&json, "after_ratio");
    let ratios: Vec<f64> = ratio
        .trim_matches(|c| c == '{' || c == '}')
        .split(", ")
        .map(|kv| kv.split_once(": ").unwrap().1.parse().unwrap())
        .collect();
    assert_eq!(ratios.len(), 14, "{ratio}");
    let worst = ratios.iter().fold(0.0f64, |m, &r| m.max(r));
    // At rest after settling the thrusters barely move (no chattering),
    // and no command reached its limit over the run.
    let p2p: f64 = field(&json, "thrust_p2p_last5").parse().unwrap();
    eprintln!("worst after / Table 3 {worst}, thrust p-p over the last 5 s {p2p} N");
    assert!(worst <= WORST_RATIO_BOUND, "{ratio}");
    assert!(p2p < P2P_BOUND, "{p2p}");
    assert_eq!(field(&json, "saturated_steps"), "0.0");
    assert_eq!(field(&json, "saturated_after_settling"), "0.0");
    assert_eq!(field(&json, "last_saturated"), "null");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_ee_offset_is_added_to_the_start_pose() {
    let p = case(&[
        "--stop",
        "0.05",
        "--start",
        "straight",
        "--ee-offset",
        "0.5,-0.25,0,0,0,0.3",
    ]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let json = String::from_utf8(p.stdout).unwrap();
    let start = numbers(field(&json, "ee_start"));
    let sp = numbers(field(&json, "ee_setpoint"));
    let off = [0.5, -0.25, 0.0, 0.0, 0.0, 0.3];
    for i in 0..6 {
        assert_eq!(sp[i], start[i] + off[i], "component {i}");
    }
    // Straight and level at the origin: the end-effector ahead of the base on x.
    assert!(start[0] > 2.0 && start[1].abs() < 1e-12 && start[5].abs() < 1e-12);
    assert_eq!(field(&json, "warnings"), "[]");
    let initial: f64 = field(&json, "initial_ee_position_error").parse().unwrap();
    assert!((initial - (0.5f64.powi(2) + 0.25f64.powi(2)).sqrt()).abs() < 1e-12);
}

#[test]
fn a_failing_fmu_is_recorded_with_its_message_and_time() {
    // The plant fails within a few steps (common::failing_fmu_sets).
    let mut args: Vec<String> = ["--stop", "1"].map(String::from).to_vec();
    args.extend(common::failing_fmu_sets());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let p = case(&args);
    assert_eq!(p.status.code(), Some(1));
    let json = String::from_utf8(p.stdout).unwrap();
    assert_eq!(field(&json, "failed"), "true");
    assert_eq!(field(&json, "settled"), "false");
    let msg = field(&json, "failure_message");
    assert!(
        msg.contains("fmi2DoStep") && msg.contains("non-finite"),
        "{msg}"
    );
    let steps: u64 = field(&json, "steps").parse().unwrap();
    let t: f64 = field(&json, "failure_time").parse().unwrap();
    assert!(steps > 0 && steps < 1000);
    assert_eq!(t, steps as f64 * 0.001);
    assert!(field(&json, "max_thrust").parse::<f64>().unwrap() > 0.0);
}

#[test]
fn bad_input_exits_2_without_json() {
    let p = case(&["--set", "plant.no_such_variable=1"]);
    assert_eq!(p.status.code(), Some(2));
    assert!(p.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert!(stderr.contains("no_such_variable"), "{stderr}");
    let p = case(&["--ee-offset", "1,2,3"]);
    assert_eq!(p.status.code(), Some(2));
}

/// The JSON records the schedule a case ran with, in time order, with the
/// point each change was applied at, and the end-effector around the last one.
#[test]
fn a_case_records_its_timed_changes() {
    let p = case(&[
        "--stop",
        "0.1",
        "--set-at",
        "0.06:plant.current_ned[1]=0",
        "--set-at",
        "0.0304:plant.current_ned[1]=0.2",
    ]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let json = String::from_utf8(p.stdout).unwrap();
    assert_eq!(
        field(&json, "set_at"),
        "[{\"time\": 0.0304, \"component\": \"plant\", \"variable\": \"current_ned[1]\", \"value\": 0.2, \"applied_at\": 0.03}, \
         {\"time\": 0.06, \"component\": \"plant\", \"variable\": \"current_ned[1]\", \"value\": 0.0, \"applied_at\": 0.06}]"
    );
    assert_eq!(field(&json, "last_change_time"), "0.06");
    // Still on its way to the set-point: the largest error after the change
    // is at the change, and it does not settle in 0.1 s.
    let before: f64 = field(&json, "max_ee_position_error_before_last_change")
        .parse()
        .unwrap();
    let after: f64 = field(&json, "max_ee_position_error_after_last_change")
        .parse()
        .unwrap();
    assert!(
        before > 0.2 && after > 0.2 && after <= before,
        "{before} {after}"
    );
    assert_eq!(field(&json, "t_s_after_last_change"), "null");
}
