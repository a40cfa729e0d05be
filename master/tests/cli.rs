//! The command line: exit codes, messages without panic traces, and the files
//! a run leaves behind, including a failed one.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn master() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aiauv-master"))
}

/// `aiauv-master scenario --quiet` on the test FMUs' .ssp, writing into
/// `out`, with `args` after.
fn scenario(out: &Path, args: &[&str]) -> Output {
    master()
        .args(["scenario", "--quiet", "--system"])
        .arg(common::ssp())
        .arg("--out")
        .arg(out)
        .args(args)
        .output()
        .unwrap()
}

fn no_panic(stderr: &str) {
    assert!(
        !stderr.contains("panicked") && !stderr.contains("RUST_BACKTRACE"),
        "{stderr}"
    );
}

#[test]
fn a_short_run_writes_csv_report_and_figures() {
    let out = common::temp_dir("cli-ok");
    let p = scenario(&out, &["--stop", "0.2"]);
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert!(p.status.success(), "{stderr}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("Run: completed, 200 communication steps"),
        "{report}"
    );
    assert!(report.contains("| q8 [rad] |") && report.contains("Real-time factor of the loop"));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    for name in [
        "xi[1]",
        "xi_d[14]",
        "tau_thr[7]",
        "tau_q[8]",
        "zeta[14]",
        "thrust_applied[7]",
    ] {
        assert!(header.contains(&name), "{name} missing from the CSV");
    }
    // Default resolution: rows 10 ms apart (t = 0, 0.01, ..., 0.2 s).
    assert_eq!(lines.count(), 21);
    assert!(
        report.contains("every 10 communication step(s)"),
        "{report}"
    );
    for f in [
        "fig2_base.png",
        "fig3_joints.png",
        "fig4_thrusters.png",
        "fig5_errors.png",
        "fig6_ee_error.png",
        "fig7_joint_torques.png",
    ] {
        assert!(
            report.contains(&format!("]({f})")),
            "report.md links {f}: {report}"
        );
        let bytes = std::fs::read(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{f} is a PNG");
        assert!(
            bytes.len() > 20_000,
            "{f} has content ({} bytes)",
            bytes.len()
        );
    }
}

#[test]
fn csv_every_1_writes_every_step() {
    let out = common::temp_dir("cli-every");
    let p = scenario(&out, &["--no-plots", "--stop", "0.05", "--csv-every", "1"]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + 51,
        "header and t = 0 .. 0.05 s at 1 ms"
    );
}

/// The report states the run's own step and stop time, start values as
/// `name = value` (a Real given as `0` reads `0.0`), and warns when a start
/// value targets a connected input, which the connection overwrites.
#[test]
fn the_report_says_what_ran() {
    let out = common::temp_dir("cli-report");
    let p = scenario(
        &out,
        &[
            "--no-plots",
            "--stop",
            "0.04",
            "--step",
            "0.002",
            "--set",
            "plant.tau_thr[1]=0",
            "--set",
            "controller.L[1]=8",
        ],
    );
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert!(p.status.success(), "{stderr}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("communication step 0.002 s, from 0 s to 0.04 s"),
        "{report}"
    );
    assert!(report.contains("`tau_thr[1] = 0.0`"), "{report}");
    assert!(report.contains("`L[1] = 8.0`"), "{report}");
    assert!(!report.contains("Real("), "{report}");
    for text in [stderr.as_ref(), report.as_str()] {
        assert!(
            text.contains("plant.tau_thr[1]: this input is connected to controller.tau_thr[1]"),
            "{text}"
        );
    }
    assert!(!report.contains("controller.L[1]: this input is connected"));
}

#[test]
fn help_and_version_exit_0() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["--version"],
        &["scenario", "--help"],
    ] {
        let p = master().args(args).output().unwrap();
        assert_eq!(p.status.code(), Some(0), "{args:?}");
        let stdout = String::from_utf8_lossy(&p.stdout);
        assert!(
            stdout.contains("aiauv-master") || stdout.contains("Usage"),
            "{args:?}: {stdout}"
        );
    }
}

#[test]
fn bad_input_exits_2_with_a_message() {
    let out = common::temp_dir("cli-bad");
    let cases: [(&[&str], &str); 5] = [
        (&["--step", "0.003", "--stop", "1"], "does not divide"),
        (
            &["--set", "controller.L[1]"],
            "expected component.variable=value",
        ),
        (
            &["--set", "plant.no_such_parameter=1", "--stop", "0.01"],
            "plant.no_such_parameter",
        ),
        (&["--stop", "abc"], "not a number"),
        (&["--frobnicate"], "unexpected argument"),
    ];
    for (args, needle) in cases {
        let p = scenario(&out, args);
        let stderr = String::from_utf8_lossy(&p.stderr);
        assert_eq!(p.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        no_panic(&stderr);
    }
    let p = master()
        .args(["scenario", "--system", "/nonexistent/x.ssp", "--out"])
        .arg(out.join("never"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert!(
        !out.join("never").exists(),
        "bad input writes no output folder"
    );
    assert_eq!(p.status.code(), Some(2));
    assert!(stderr.contains("cargo xtask package-fmu"), "{stderr}");
    let p = master().arg("nonsense").output().unwrap();
    assert_eq!(p.status.code(), Some(2));
}

#[test]
fn a_failing_fmu_exits_1_and_keeps_the_partial_results() {
    let out = common::temp_dir("cli-fail");
    // The plant fails within a few steps (common::failing_fmu_sets).
    let mut args: Vec<String> = ["--no-plots", "--stop", "1"].map(String::from).to_vec();
    args.extend(common::failing_fmu_sets());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let p = scenario(&out, &args);
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert_eq!(p.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("fmi2DoStep") && stderr.contains("results up to there"),
        "{stderr}"
    );
    no_panic(&stderr);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("**Run FAILED** after"), "{report}");
    let rows = std::fs::read_to_string(out.join("timeseries.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert!(rows > 1 && rows < 1001, "{rows} rows kept");
}

/// `--set-at` refuses, before anything runs (exit 2, no output folder), a
/// time that is not >= 0, an unknown variable, an input a connection drives,
/// an output and a fixed parameter, in `scenario` and `case` alike (they
/// share the run options).
#[test]
fn bad_timed_changes_exit_2_with_a_message() {
    let out = common::temp_dir("cli-set-at");
    let cases: [(&str, &str); 6] = [
        (
            "-1:plant.current_ned[1]=0",
            "the time -1 is not a finite number >= 0",
        ),
        (
            "plant.current_ned[1]=0",
            "expected time:component.variable=value",
        ),
        (
            "20:plant.no_such_input=0",
            "aiauv_plant.fmu has no variable 'no_such_input'",
        ),
        (
            "20:plant.tau_thr[1]=0",
            "plant.tau_thr[1] is connected to controller.tau_thr[1]",
        ),
        (
            "20:plant.xi[1]=0",
            "plant.xi[1] has causality output and variability continuous",
        ),
        (
            "20:plant.xi0[1]=0",
            "plant.xi0[1] has causality parameter and variability fixed",
        ),
    ];
    for (change, needle) in cases {
        let never = out.join("never");
        let p = scenario(&never, &["--stop", "0.01", "--set-at", change]);
        let stderr = String::from_utf8_lossy(&p.stderr);
        assert_eq!(p.status.code(), Some(2), "{change}: {stderr}");
        assert!(stderr.contains(needle), "{change}: {stderr}");
        no_panic(&stderr);
        assert!(
            !never.exists(),
            "{change}: bad input writes no output folder"
        );
        let p = master()
            .args(["case", "--stop", "0.01", "--system"])
            .arg(common::ssp())
            .args(["--set-at", change])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&p.stderr);
        assert_eq!(p.status.code(), Some(2), "case {change}: {stderr}");
        assert!(stderr.contains(needle), "case {change}: {stderr}");
        assert!(p.stdout.is_empty(), "case {change}: no JSON");
    }
}

/// `aiauv-master case` of `stop` s towards `offset` with `args`: its JSON
/// without the wall times, which differ run to run.
fn case_json(stop: &str, offset: &str, args: &[String]) -> String {
    let p = master()
        .args(["case", "--stop", stop, "--ee-offset", offset, "--system"])
        .arg(common::ssp())
        .args(args)
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    String::from_utf8(p.stdout)
        .unwrap()
        .split(',')
        .filter(|f| !f.contains("wall_time") && !f.contains("loop_time"))
        .collect::<Vec<_>>()
        .join(",")
}

/// `--preset NAME` sets what `aiauv-master presets NAME` lists, before any
/// `--set`: a case with the preset equals the case with those values spelt
/// out, a later `--set` wins, and an unknown name exits 2 naming the presets.
#[test]
fn a_preset_is_its_listed_parameters() {
    let listed = master().args(["presets", "real-robot"]).output().unwrap();
    assert!(listed.status.success());
    let lines: Vec<String> = String::from_utf8(listed.stdout)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    assert!(
        lines.contains(&"controller.ik_level_gain=4.0".to_string()),
        "{lines:?}"
    );
    assert!(
        lines.contains(&"controller.anti_windup=2".to_string()),
        "{lines:?}"
    );
    let case = |args: &[String]| case_json("1", "0.3,0,0,0,0,0", args);
    let named = case(&["--preset".into(), "real-robot".into()]);
    let spelt: Vec<String> = lines
        .iter()
        .flat_map(|l| ["--set".to_string(), l.clone()])
        .collect();
    assert_eq!(named, case(&spelt));
    assert_ne!(named, case(&[]), "the preset changed nothing");
    let overridden = case(&[
        "--preset".into(),
        "real-robot".into(),
        "--set".into(),
        "controller.ik_max_speed=0.1".into(),
    ]);
    assert_ne!(named, overridden, "--set after --preset did not win");

    let p = master()
        .args(["case", "--stop", "0.01", "--preset", "paper", "--system"])
        .arg(common::ssp())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert_eq!(p.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("'paper' is not a preset; expected one of real-robot, noisy-measurements"),
        "{stderr}"
    );
    no_panic(&stderr);
}

/// A set-point the thrusters cannot hold says so through the logger (issue
/// "The controller for the real robot", bad input: a saturating set-point):
/// one of the combined offsets of studies/real-robot.toml, whose shape needs
/// a restoring roll moment the thrusters lack, with the real-robot settings
/// but the levelling and the unloading off (either alone settles it). The
/// thrusters saturate from ~6.5 s; 10 s later the controller FMU warns once,
/// naming the end-effector error and the remedy. With the real-robot
/// settings the same case settles without it.
#[test]
fn a_set_point_beyond_the_thrusters_is_reported() {
    let case = |extra: &[&str]| {
        let p = master()
            .args(["case", "--stop", "25", "--preset", "real-robot", "--system"])
            .arg(common::ssp())
            .arg("--ee-offset=-0.263,-0.015,0.01,-0.228,0.296,0.216")
            .args(extra)
            .output()
            .unwrap();
        assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
        let json = String::from_utf8(p.stdout).unwrap();
        let stderr = String::from_utf8(p.stderr).unwrap();
        (json, stderr)
    };
    let (json, stderr) = case(&[
        "--set",
        "controller.ik_level_gain=0",
        "--set",
        "controller.ik_unload_gain=0",
    ]);
    assert!(json.contains("\"settled\": false"), "{json}");
    let reports: Vec<_> = stderr
        .lines()
        .filter(|l| l.contains("thrusters at their limits for 10.0 s without a break"))
        .collect();
    assert_eq!(reports.len(), 1, "{stderr}");
    assert!(reports[0].contains("from its set-point") && reports[0].contains("ik_level_gain > 0"));
    let (json, stderr) = case(&[]);
    assert!(json.contains("\"settled\": true"), "{json}");
    assert!(!stderr.contains("without a break"), "{stderr}");
}

/// Presets apply in order: `--preset real-robot --preset noisy-measurements`
/// is the real robot's parameters with the noise settings' over them
/// (sta_bandwidth 4 replaces 10), as `for_noisy_measurements` after
/// `for_the_real_robot` in Rust.
#[test]
fn presets_apply_in_order() {
    use aiauv_controller_model::controller::ControllerSettings;
    use aiauv_controller_model::presets::{ParameterValue, Preset};
    let listed = |name: &str| -> Vec<String> {
        let p = master().args(["presets", name]).output().unwrap();
        String::from_utf8(p.stdout)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect()
    };
    let case = |args: &[String]| case_json("0.5", "0.1,0,0,0,0,0.1", args);
    let both = case(&[
        "--preset".into(),
        "real-robot".into(),
        "--preset".into(),
        "noisy-measurements".into(),
    ]);
    let spelt: Vec<String> = listed("real-robot")
        .into_iter()
        .chain(listed("noisy-measurements"))
        .flat_map(|l| ["--set".to_string(), l])
        .collect();
    assert_eq!(both, case(&spelt));
    // The Rust composition sets the same sta_bandwidth the later preset does.
    let rust = ControllerSettings::default()
        .for_the_real_robot()
        .for_noisy_measurements();
    assert!(
        Preset::NoisyMeasurements
            .parameters()
            .contains(&("sta_bandwidth", ParameterValue::Real(rust.sta_bandwidth)))
    );
}

/// A thruster that fails is found and left out (issue "The controller for
/// the real robot"): thruster 1 dies at 5 s (the plant's
/// thruster_failure_*), Jacobi, with the real-robot settings. The
/// controller warns once, 0.09 s later, naming the thruster, and the run
/// settles at 14.655 s; with `thruster_fault_detection` = 0 the pose is lost.
#[test]
fn a_failed_thruster_is_found_and_the_run_settles() {
    let case = |detection: &str| {
        let p = master()
            .args([
                "case",
                "--stop",
                "30",
                "--ordering",
                "jacobi",
                "--preset",
                "real-robot",
                "--system",
            ])
            .arg(common::ssp())
            .args([
                "--set",
                &format!("controller.thruster_fault_detection={detection}"),
            ])
            .args(["--set", "plant.thruster_failure_index=1"])
            .args(["--set", "plant.thruster_failure_time=5"])
            .args(["--set", "plant.thruster_failure_factor=0"])
            .output()
            .unwrap();
        assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
        (
            String::from_utf8(p.stdout).unwrap(),
            String::from_utf8(p.stderr).unwrap(),
        )
    };
    let (json, stderr) = case("1");
    assert!(json.contains("\"settled\": true"), "{json}");
    let found: Vec<_> = stderr
        .lines()
        .filter(|l| l.contains("counts as failed"))
        .collect();
    assert_eq!(found.len(), 1, "{stderr}");
    assert!(found[0].contains("thruster 1 delivers"), "{}", found[0]);
    let (json, stderr) = case("0");
    assert!(json.contains("\"settled\": false"), "{json}");
    assert!(!stderr.contains("counts as failed"), "{stderr}");
}

/// The real-robot parameter lists the READMEs show are what `aiauv-master
/// presets real-robot` prints (the docs cannot drift from the preset).
#[test]
fn the_readmes_list_the_real_robot_preset_as_the_master_prints_it() {
    let p = master().args(["presets", "real-robot"]).output().unwrap();
    let printed = String::from_utf8(p.stdout).unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for readme in ["master/README.md", "fmu-controller/README.md"] {
        let text = std::fs::read_to_string(root.join(readme)).unwrap();
        let start = text
            .find("```text\ncontroller.ik_weight_base_linear")
            .unwrap_or_else(|| panic!("{readme}: no preset block"));
        let block = &text[start + "```text\n".len()..];
        let block = &block[..block.find("```").unwrap()];
        assert_eq!(block, printed, "{readme}");
    }
}

/// `case --stop 50 --preset real-robot` from the combined offset of
/// `a_set_point_beyond_the_thrusters_is_reported`, with the set-point
/// switched at 25 s to the paper's (0.49 m away) and `extra` after: the
/// case's JSON and the FMUs' messages.
fn set_point_switched_at_25_s(extra: &[&str]) -> (String, String) {
    let sp = [2.826711, 1.072058, 0.399203, -0.072836, -0.037298, 0.685034];
    let mut args: Vec<String> = [
        "--preset",
        "real-robot",
        "--ee-offset=-0.263,-0.015,0.01,-0.228,0.296,0.216",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for (k, x) in sp.iter().enumerate() {
        let var = if k < 3 { "position" } else { "euler" };
        args.push("--set-at".into());
        args.push(format!(
            "25:controller.ee_setpoint_{var}[{}]={x}",
            k % 3 + 1
        ));
    }
    let p = master()
        .args(["case", "--stop", "55", "--system"])
        .arg(common::ssp())
        .args(&args)
        .args(extra)
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    (
        String::from_utf8(p.stdout).unwrap(),
        String::from_utf8(p.stderr).unwrap(),
    )
}

/// The number after `"key": ` in a case's JSON (NaN for null).
fn json_number(json: &str, key: &str) -> f64 {
    let at = json
        .find(&format!("\"{key}\": "))
        .unwrap_or_else(|| panic!("{key}: {json}"));
    let rest = &json[at + key.len() + 4..];
    rest[..rest.find([',', '\n']).unwrap()]
        .trim()
        .parse()
        .unwrap_or(f64::NAN)
}

/// A set-point changed during the run (`--set-at T:controller.ee_setpoint_*`)
/// is tracked, and the case's end-effector errors follow it: the real-robot
/// settings reach a combined offset, then, switched at 25 s to the paper's
/// set-point 0.49 m away, settle there again at 47.05 s. (Before the analysis
/// followed the change, errors were measured against the first set-point
/// and this case read "never settled".)
#[test]
fn a_set_point_changed_during_the_run_is_tracked_and_measured() {
    let (json, _) = set_point_switched_at_25_s(&[]);
    let number = |key: &str| json_number(&json, key);
    // The first set-point is held before the change ...
    assert!(
        number("max_ee_position_error_before_last_change") < 1e-3,
        "{json}"
    );
    // ... the new one is 0.49 m away, and is reached.
    assert!(
        number("max_ee_position_error_after_last_change") > 0.4,
        "{json}"
    );
    let again = number("t_s_after_last_change");
    assert!(
        again > 25.0 && again < 50.0,
        "settled again at {again}: {json}"
    );
    assert!(number("final_ee_position_error") < 1e-3, "{json}");
}

/// Bad input, "the FMU stays usable": a set-point the thrusters cannot hold
/// (the levelling and the unloading off: saturated without a break from 6.5 s, reported at
/// 16.45 s), then at 25 s a feasible one, which is reached (47.01 s). This
/// needs the real-robot anti-windup to bleed v on the clipped steps: with v
/// left to integrate (anti_windup = 0, or the former 2, which held alpha
/// only) 18.5 s of saturation wound it up so far that the loop never came
/// back (3.2 m off at 50 s).
#[test]
fn after_a_set_point_beyond_the_thrusters_a_feasible_one_is_reached() {
    let (json, stderr) = set_point_switched_at_25_s(&[
        "--set",
        "controller.ik_level_gain=0",
        "--set",
        "controller.ik_unload_gain=0",
    ]);
    let number = |key: &str| json_number(&json, key);
    assert!(
        number("max_ee_position_error_before_last_change") > 0.05,
        "{json}"
    );
    assert_eq!(stderr.matches("without a break").count(), 1, "{stderr}");
    // Saturated from 6.5 s to the switch at 25 s (18.5 s): at least half of it.
    assert!(number("saturated_time") >= 9.0, "{json}");
    let again = number("t_s_after_last_change");
    assert!(
        again > 25.0 && again < 50.0,
        "settled again at {again}: {json}"
    );
    assert!(number("final_ee_position_error") < 1e-3, "{json}");
    let (json, _) = set_point_switched_at_25_s(&[
        "--set",
        "controller.ik_level_gain=0",
        "--set",
        "controller.ik_unload_gain=0",
        "--set",
        "controller.anti_windup=0",
    ]);
    assert!(
        json_number(&json, "final_ee_position_error") > 0.1,
        "{json}"
    );
}

/// Issue 10, item 6, through the packaged FMUs: the seeded combined offset
/// the levelling alone lost (offset 14 of the Rust loop's seed 20261218, from
/// the straight start: the nearly straight body must roll 0.13 rad against
/// its righting moment, with little roll authority). With the real-robot
/// settings, whose unloading term reshapes the body towards less needed
/// thrust, it settles in both orderings (measured 27.86 s, at most 27.95 N
/// and 5.47 N.m); without the term the thrusters and joint motors end at
/// their limits and the end effector metres off (3.9 m Gauss-Seidel, 2.7 m
/// Jacobi).
#[test]
fn the_unloading_term_settles_a_roll_offset_from_the_straight_start() {
    let offset = "-0.33713647913874106,-0.4627893858006999,-0.37132131299835835,\
                  0.24130734672901394,-0.22414507958054097,0.3521532679188307";
    for ordering in ["gauss-seidel", "jacobi"] {
        let run = |extra: &[&str]| {
            let mut args: Vec<String> = [
                "--preset",
                "real-robot",
                "--start",
                "straight",
                "--ordering",
                ordering,
            ]
            .map(String::from)
            .to_vec();
            args.extend(extra.iter().map(|s| s.to_string()));
            case_json("60", offset, &args)
        };
        let json = run(&[]);
        let t_s = json_number(&json, "t_s");
        assert!(
            t_s > 20.0 && t_s < 35.0,
            "{ordering}: settled at {t_s}: {json}"
        );
        assert!(
            json_number(&json, "max_thrust") < 40.0,
            "{ordering}: {json}"
        );
        assert!(
            json_number(&json, "max_joint_torque") < 10.0,
            "{ordering}: {json}"
        );
        let json = run(&["--set", "controller.ik_unload_gain=0"]);
        assert!(json.contains("\"settled\": false"), "{ordering}: {json}");
        assert!(
            json_number(&json, "final_ee_position_error") > 0.1,
            "{ordering}: {json}"
        );
    }
}

/// `latency` times every doStep of each FMU and prints one table row per FMU
/// and the fixed computation's, each with all its calls counted and its
/// percentiles in order (a smoke test: the numbers are the machine's).
#[test]
fn latency_prints_the_percentiles_of_each_fmu() {
    let p = master()
        .args(["latency", "--steps", "2000", "--no-pin", "--system"])
        .arg(common::ssp())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&p.stdout);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    assert!(
        stdout.contains("not pinned") && stdout.contains("context switches"),
        "{stdout}"
    );
    for name in ["controller", "plant", "fixed"] {
        let row = stdout
            .lines()
            .find(|l| l.starts_with(&format!("| {name}")))
            .unwrap_or_else(|| panic!("no row {name}: {stdout}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        assert_eq!(cells[2], "2000", "{row}");
        let v: Vec<f64> = cells[4..8].iter().map(|c| c.parse().unwrap()).collect();
        assert!(
            v.windows(2).all(|w| w[0] <= w[1]) && v[0] > 0.0,
            "p50 <= p99 <= p99.9 <= max: {row}"
        );
    }
}

/// `scenario` writes animation.gif (a frame every 0.1 s of the run, at the
/// picture's size) and embeds it in report.md; `--no-animation` neither.
#[test]
fn scenario_writes_and_embeds_the_animation_unless_told_not_to() {
    let out = common::temp_dir("cli-animation");
    let p = scenario(&out, &["--no-plots", "--stop", "0.5"]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("](animation.gif)"), "{report}");
    let bytes = std::fs::read(out.join("animation.gif")).unwrap();
    let mut d = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    let size = aiauv_master::animation::AnimationOptions::default().size();
    assert_eq!((d.width() as u32, d.height() as u32), size);
    let mut frames = 0;
    while d.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, 6, "t = 0, 0.1, ..., 0.5 s");

    let off = common::temp_dir("cli-no-animation");
    let p = scenario(&off, &["--no-plots", "--no-animation", "--stop", "0.1"]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let report = std::fs::read_to_string(off.join("report.md")).unwrap();
    assert!(!report.contains("animation.gif"), "{report}");
    assert!(!off.join("animation.gif").exists());
}

/// A 0.3 s `case` with `flag FILE` (--animate, --viewer), which must succeed.
fn case_writing(flag: &str, file: &Path) {
    let p = master()
        .args(["case", "--stop", "0.3", "--system"])
        .arg(common::ssp())
        .arg(flag)
        .arg(file)
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
}

/// `case --animate FILE` writes the case's animation there (a case writes
/// none without it, so neither do a study's cases).
#[test]
fn case_animate_writes_the_cases_animation() {
    let dir = common::temp_dir("cli-case-animation");
    let gif = dir.join("case.gif");
    case_writing("--animate", &gif);
    let bytes = std::fs::read(&gif).unwrap();
    let mut d = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    let mut frames = 0;
    while d.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, 4, "t = 0, 0.1, 0.2, 0.3 s");
}

/// `scenario` writes viewer.html and settings.txt and links the page from
/// the report (`--no-viewer`: neither); `view` of the folder writes the same
/// page; `case --viewer FILE` writes one of every step; `view` of nothing
/// exits 2 with a message.
#[test]
fn scenario_view_and_case_write_the_viewer() {
    let out = common::temp_dir("cli-viewer");
    let p = scenario(
        &out,
        &[
            "--no-plots",
            "--no-animation",
            "--stop",
            "0.3",
            "--set",
            "plant.current_ned[1]=0.2",
        ],
    );
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("[viewer.html](viewer.html)"), "{report}");
    let settings = std::fs::read_to_string(out.join("settings.txt")).unwrap();
    assert!(
        settings.contains("\nplant.current_ned[1]=0.2\n"),
        "{settings}"
    );
    let page = std::fs::read_to_string(out.join("viewer.html")).unwrap();
    assert!(page.contains("\"current\":[[null,0.2,0,0]]"));
    assert!(page.contains("\"rows\":31,"), "the CSV's rows, 10 ms apart");
    let again = out.join("again.html");
    let p = master()
        .arg("view")
        .arg(&out)
        .arg("--out")
        .arg(&again)
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    assert_eq!(std::fs::read_to_string(&again).unwrap(), page);

    let off = common::temp_dir("cli-no-viewer");
    let p = scenario(
        &off,
        &[
            "--no-plots",
            "--no-animation",
            "--no-viewer",
            "--stop",
            "0.1",
        ],
    );
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    assert!(!off.join("viewer.html").exists() && !off.join("settings.txt").exists());

    let html = off.join("case.html");
    case_writing("--viewer", &html);
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("\"rows\":301,"), "every step's row");

    let p = master()
        .args(["view"])
        .arg(off.join("nothing"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&p.stderr);
    assert_eq!(p.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("nothing") && stderr.contains("does not exist"),
        "{stderr}"
    );
    no_panic(&stderr);
}
