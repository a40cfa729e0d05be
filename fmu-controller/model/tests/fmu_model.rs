//! The controller's `fmi2_export::Model` implementation, called directly:
//! variable table, initialization-mode outputs, first step, bad input,
//! singular configurations, FMU state.

mod common;

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::model::vr;
use common::{Recorder, start_values};
use fmi2_export::{Model, ModelError, Severity};

fn bent(values: &mut fmi2_export::Values) {
    let q = [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0];
    values.real[vr::XI + 6..vr::XI + 14].copy_from_slice(&q);
}

/// The straight start (xi = 0; the default is the scenario's bent xi0).
fn straight(values: &mut fmi2_export::Values) {
    values.real[vr::XI..vr::XI + 14].fill(0.0);
}

#[test]
fn table_is_valid_and_matches_the_value_reference_constants() {
    let info = ControllerModel::info();
    fmi2_export::validate::validate(info).unwrap();
    let by_name = |n: &str| info.variable(n).unwrap().value_reference as usize;
    assert_eq!(by_name("xi[1]"), vr::XI);
    assert_eq!(by_name("tau_thr[1]"), vr::TAU_THR);
    assert_eq!(by_name("tau_q[8]"), vr::TAU_Q + 7);
    assert_eq!(by_name("alpha[14]"), vr::ALPHA + 13);
    assert_eq!(by_name("ee_error[6]"), vr::EE_ERROR + 5);
    assert_eq!(by_name("L[1]"), vr::L);
    assert_eq!(by_name("alpha0[1]"), vr::ALPHA0);
    assert_eq!(by_name("rho"), vr::MODEL);
    // thrust_max keeps its value reference (the last Real before tau_q_max was appended).
    assert_eq!(by_name("thrust_max"), vr::TAU_Q_MAX - 1);
    assert_eq!(by_name("tau_q_max[1]"), vr::TAU_Q_MAX);
    assert_eq!(by_name("tau_q_max[8]"), vr::PD_KP - 1);
    assert_eq!(by_name("pd_kp[1]"), vr::PD_KP);
    assert_eq!(by_name("pd_kd[14]"), vr::IK_BEND_GAIN - 1);
    assert_eq!(by_name("ik_bend_gain"), vr::IK_BEND_GAIN);
    assert_eq!(by_name("ik_bend_min"), vr::IK_BEND_MIN);
    assert_eq!(by_name("ik_bend_shape[8]"), vr::THRUSTER_TIME_CONSTANT - 1);
    assert_eq!(
        by_name("thruster_time_constant"),
        vr::OBSERVER_BANDWIDTH - 1
    );
    assert_eq!(by_name("observer_bandwidth[1]"), vr::OBSERVER_BANDWIDTH);
    assert_eq!(by_name("observer_bandwidth[14]"), vr::STA_BANDWIDTH - 1);
    assert_eq!(by_name("sta_bandwidth"), vr::IK_LEVEL_GAIN - 1);
    assert_eq!(by_name("ik_level_gain"), vr::THRUSTER_EFFECTIVENESS - 1);
    assert_eq!(by_name("thruster_effectiveness[7]"), vr::IK_UNLOAD_GAIN - 1);
    assert_eq!(
        by_name("ik_unload_gain"),
        vr::OBSERVER_INNOVATION_THRESHOLD - 1
    );
    assert_eq!(
        by_name("observer_innovation_threshold[14]"),
        vr::OBSERVER_GAIN_MAX - 1
    );
    assert_eq!(
        by_name("observer_gain_max"),
        vr::OBSERVER_INNOVATION_TIME - 1
    );
    assert_eq!(
        by_name("observer_innovation_time"),
        vr::OBSERVER_NOISE_DESIGN - 1
    );
    assert_eq!(by_name("observer_noise_design[14]"), vr::N_REAL - 1);
    assert_eq!(by_name("control_law"), vr::CONTROL_LAW);
    assert_eq!(by_name("anti_windup"), vr::ANTI_WINDUP);
    assert!(info.variable("observer_substeps").is_none());
    assert!(info.variable("discretization").is_none());
    assert_eq!(by_name("output_delay_steps"), vr::OUTPUT_DELAY_STEPS);
    assert_eq!(by_name("observer_force_source"), vr::OBSERVER_FORCE_SOURCE);
    assert_eq!(
        by_name("measurement_gate_samples"),
        vr::MEASUREMENT_GATE_SAMPLES
    );
    assert_eq!(
        by_name("observer_start_from_model"),
        vr::OBSERVER_START_FROM_MODEL
    );
    assert_eq!(by_name("thrust_measured[1]"), vr::THRUST_MEASURED);
    assert_eq!(by_name("tau_q_measured[8]"), vr::TAU_Q_MEASURED + 7);
    // The paper's gains are the defaults.
    let v = start_values::<ControllerModel>();
    assert_eq!(v.real[vr::L], 6.0);
    assert_eq!(v.real[vr::LAMBDA], 0.1);
    assert_eq!(v.real[vr::LAMBDA + 6], 5.0);
    assert_eq!(v.real[vr::OMEGA1], 8.0);
    assert_eq!(v.real[vr::ALPHA_M], 0.005);
    assert_eq!(v.real[vr::EPSILON], 1e-4);
}

#[test]
fn initialization_mode_outputs_are_zero_forces() {
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.calculate_values(&mut v, &mut log).unwrap();
    assert!(v.real[vr::TAU_THR..vr::TAU_Q + 8].iter().all(|&x| x == 0.0));
    // Diagnostics show where the first step will start.
    assert_eq!(
        &v.real[vr::XI_D..vr::XI_D + 14],
        &v.real[vr::XI..vr::XI + 14]
    );
    m.exit_initialization(&mut v, &mut log).unwrap();
    assert!(v.real[vr::TAU_THR..vr::TAU_Q + 8].iter().all(|&x| x == 0.0));
    assert!(
        v.real[vr::EE_ERROR..vr::EE_ERROR + 6]
            .iter()
            .all(|x| x.is_finite())
    );
}

fn real_vr(name: &str) -> usize {
    ControllerModel::info()
        .variables
        .iter()
        .find(|x| x.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference as usize
}

#[test]
fn exit_initialization_starts_at_the_xi_inputs_with_the_model_at_rest() {
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    assert_eq!(
        &v.real[vr::XI_D..vr::XI_D + 14],
        &v.real[vr::XI..vr::XI + 14]
    );
    assert_eq!(
        &v.real[vr::X1_HAT..vr::X1_HAT + 14],
        &v.real[vr::XI..vr::XI + 14]
    );
    // Bent, the body at rest has a roll acceleration from gravity and
    // buoyancy (the CGs hang below the CBs of tilted links): x3_hat starts
    // there. Measured -1.66 rad/s^2 for the plant of the closed-loop tests
    // (its first roll rate sample, 1.66e-3 rad/s after 1 ms); here a
    // different bent shape, so only its order is asserted.
    let x3: Vec<f64> = v.real[vr::X3_HAT..vr::X3_HAT + 14].to_vec();
    assert!(x3[3].abs() > 0.1, "x3_hat = {x3:?}");
    assert!(x3.iter().all(|x| x.is_finite()));
    // Switched off: the paper-literal zero start.
    let mut v0 = start_values::<ControllerModel>();
    bent(&mut v0);
    v0.boolean[vr::OBSERVER_START_FROM_MODEL] = false;
    let mut m0 = ControllerModel::new();
    m0.exit_initialization(&mut v0, &mut log).unwrap();
    assert!(
        v0.real[vr::X3_HAT..vr::X3_HAT + 14]
            .iter()
            .all(|&x| x == 0.0)
    );
}

#[test]
fn a_placeholder_first_sample_is_replaced_by_the_prediction() {
    // fmpy's simulate_ssp hands every input 0.0 on its first doStep.
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    let xi0: Vec<f64> = v.real[vr::XI..vr::XI + 14].to_vec();
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    v.real[vr::XI..vr::XI + 14].fill(0.0);
    m.do_step(&mut v, 0.0, 1e-3, &mut log).unwrap();
    let gated: Vec<_> = log
        .messages
        .iter()
        .filter(|(s, msg)| *s == Severity::Warning && msg.contains("replaced by the prediction"))
        .collect();
    assert_eq!(gated.len(), 1, "{:?}", log.messages);
    // The largest jump: q3 = -0.25 rad (xi[9]) against a 0.1 gate.
    assert!(
        gated[0].1.contains("xi[9] = 0 is 2.500e-1")
            && gated[0].1.contains("measurement_gate = 0.1"),
        "{}",
        gated[0].1
    );
    // The reference stayed at the start (within its 1 ms of motion), not at 0.
    for (i, x) in xi0.iter().enumerate() {
        let d = (v.real[vr::XI_D + i] - x).abs();
        assert!(
            d < 1e-6,
            "xi_d[{}] moved {d} towards the placeholder",
            i + 1
        );
    }
    assert!(
        v.real[vr::TAU_THR..vr::TAU_Q + 8]
            .iter()
            .all(|x| x.is_finite() && x.abs() < 50.0)
    );
    // The real measurement is accepted again.
    v.real[vr::XI..vr::XI + 14].copy_from_slice(&xi0);
    m.do_step(&mut v, 1e-3, 1e-3, &mut log).unwrap();
    assert_eq!(
        log.messages
            .iter()
            .filter(|(s, _)| *s == Severity::Warning)
            .count(),
        1,
        "{:?}",
        log.messages
    );
}

#[test]
fn a_lasting_jump_restarts_the_controller_after_the_gate_samples() {
    // The controller was started at the wrong shape (start values that do
    // not match the plant, in a master that propagates nothing): after
    // measurement_gate_samples replaced samples it restarts at the truth.
    let mut v = start_values::<ControllerModel>();
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    bent(&mut v);
    let truth: Vec<f64> = v.real[vr::XI..vr::XI + 14].to_vec();
    let n = v.integer[vr::MEASUREMENT_GATE_SAMPLES] as usize;
    assert_eq!(n, 3);
    for k in 0..=n {
        m.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    let warnings: Vec<&String> = log
        .messages
        .iter()
        .filter(|(s, m)| *s == Severity::Warning && m.contains("observer's prediction"))
        .map(|(_, m)| m)
        .collect();
    assert_eq!(warnings.len(), n + 1, "{warnings:?}");
    assert!(
        warnings[n].contains("restarted at the measurement"),
        "{}",
        warnings[n]
    );
    for (i, x) in truth.iter().enumerate() {
        let d = (v.real[vr::XI_D + i] - x).abs();
        assert!(d < 1e-6, "xi_d[{}] - xi = {d} after the restart", i + 1);
    }
    // The gate off: the jump goes straight to the observer, no warning.
    let mut v = start_values::<ControllerModel>();
    v.real[real_vr("measurement_gate")] = 0.0;
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    bent(&mut v);
    m.do_step(&mut v, 0.0, 1e-3, &mut log).unwrap();
    assert!(
        log.messages.iter().all(|(_, m)| !m.contains("prediction")),
        "{:?}",
        log.messages
    );
}

#[test]
fn first_step_starts_the_reference_at_the_measurement() {
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    v.real[vr::XI] = 1.5;
    v.real[vr::XI + 5] = 0.4;
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    m.do_step(&mut v, 0.0, 1e-3, &mut log).unwrap();
    // After one 1 ms step the reference has moved by at most h^2/2 times its
    // acceleration (the zeta_d filter starts at rest): the base error is zero
    // to ~1e-7, the paper's "initial errors of the base are zero".
    for i in 0..14 {
        let d = (v.real[vr::XI_D + i] - v.real[vr::XI + i]).abs();
        assert!(d < 1e-6, "xi_d[{}] - xi = {d}", i + 1);
    }
    assert!(
        v.real[vr::TAU_THR..vr::TAU_Q + 8]
            .iter()
            .all(|x| x.is_finite())
    );
}

#[test]
fn non_finite_measurement_is_refused_without_nan_forces() {
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    for k in 0..10 {
        m.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    let before: Vec<f64> = v.real[vr::TAU_THR..vr::TAU_Q + 8].to_vec();
    for bad in [f64::NAN, f64::INFINITY] {
        let mut w = v.clone();
        w.real[vr::XI + 7] = bad;
        let err = m.clone().do_step(&mut w, 0.01, 1e-3, &mut log).unwrap_err();
        let msg = match &err {
            ModelError::Discard(s) | ModelError::Error(s) => s.clone(),
        };
        assert!(msg.contains("xi[8]"), "{msg}");
        assert_eq!(&w.real[vr::TAU_THR..vr::TAU_Q + 8], before.as_slice());
    }
    let mut w = v.clone();
    w.real[vr::EE_SP_POSITION] = f64::NAN;
    assert!(m.clone().do_step(&mut w, 0.01, 1e-3, &mut log).is_err());
    // pitch at 90 deg: J(eta2) singular. The measurement gate would replace
    // so large a jump by the prediction: switched off to reach the check.
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    v.real[real_vr("measurement_gate")] = 0.0;
    let mut m = ControllerModel::new();
    m.exit_initialization(&mut v, &mut log).unwrap();
    let mut w = v.clone();
    w.real[vr::XI + 4] = std::f64::consts::FRAC_PI_2;
    let err = m.clone().do_step(&mut w, 0.0, 1e-3, &mut log).unwrap_err();
    assert!(format!("{err:?}").contains("singularity"), "{err:?}");
}

#[test]
fn invalid_parameters_are_rejected_by_name() {
    let mut v = start_values::<ControllerModel>();
    v.real[vr::L + 3] = -1.0;
    let mut log = Recorder::default();
    let err = ControllerModel::new()
        .exit_initialization(&mut v, &mut log)
        .unwrap_err();
    assert!(format!("{err:?}").contains("L[4]"), "{err:?}");
    let mut v = start_values::<ControllerModel>();
    v.integer[vr::OUTPUT_DELAY_STEPS] = 2;
    assert!(
        ControllerModel::new()
            .exit_initialization(&mut v, &mut log)
            .is_err()
    );
    let mut v = start_values::<ControllerModel>();
    v.real[vr::MODEL] = 0.0; // rho
    assert!(
        ControllerModel::new()
            .exit_initialization(&mut v, &mut log)
            .is_err()
    );
}

#[test]
fn straight_robot_warns_about_the_singular_allocation() {
    // Straight: the thrusters cannot roll, T_base T_base^T is singular.
    // Damping, a warning once, and finite forces.
    let mut v = start_values::<ControllerModel>();
    straight(&mut v);
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    for k in 0..50 {
        m.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        assert!(
            v.real[vr::TAU_THR..vr::TAU_Q + 8]
                .iter()
                .all(|x| x.is_finite())
        );
    }
    let warnings: Vec<_> = log
        .messages
        .iter()
        .filter(|(s, m)| {
            *s == Severity::Warning && m.contains("thruster configuration near singular")
        })
        .collect();
    assert_eq!(warnings.len(), 1, "{:?}", log.messages);
}

#[test]
fn ik_singularity_warns() {
    // Base weights so large that the arm alone must do the task, straight
    // robot: J W^-1 J^T is singular.
    let mut v = start_values::<ControllerModel>();
    straight(&mut v);
    let info = ControllerModel::info();
    for name in ["ik_weight_base_linear", "ik_weight_base_angular"] {
        let i = info
            .variables
            .iter()
            .find(|x| x.name == name)
            .unwrap()
            .value_reference as usize;
        v.real[i] = 1e12;
    }
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    m.do_step(&mut v, 0.0, 1e-3, &mut log).unwrap();
    assert!(
        log.messages
            .iter()
            .any(|(s, m)| *s == Severity::Warning && m.contains("inverse kinematics"))
    );
    assert!(
        v.real[vr::ZETA_D..vr::ZETA_D + 14]
            .iter()
            .all(|x| x.is_finite())
    );
}

#[test]
fn fmu_state_round_trip_reproduces_the_run() {
    let mut v = start_values::<ControllerModel>();
    bent(&mut v);
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    let mut t = 0.0;
    for _ in 0..200 {
        m.do_step(&mut v, t, 1e-3, &mut log).unwrap();
        t += 1e-3;
    }
    let mut data = Vec::new();
    m.serialize_state(&mut data);
    let saved_values = v.clone();
    for _ in 0..100 {
        m.do_step(&mut v, t, 1e-3, &mut log).unwrap();
    }
    let mut m2 = ControllerModel::new();
    let mut v2 = saved_values;
    m2.deserialize_state(&data, &v2).unwrap();
    for _ in 0..100 {
        m2.do_step(&mut v2, t, 1e-3, &mut log).unwrap();
    }
    assert_eq!(
        v.real, v2.real,
        "a restored controller must continue bit-identically"
    );
    assert!(m2.deserialize_state(&data[1..], &v2).is_err());
    // Uninitialised and initialised-but-not-started states have the same length.
    let mut d0 = Vec::new();
    ControllerModel::new().serialize_state(&mut d0);
    assert_eq!(d0.len(), data.len());
}

#[test]
fn the_defaults_are_the_scenario_and_detect_the_ordering() {
    // With nothing but the connections a master runs the paper's scenario:
    // xi starts at the plant's default xi0, the set-point is the scenario's
    // (system crate: `Scenario::ee_setpoint`, the same function; the system
    // crate's tests compare the two exactly), and the observer takes the
    // measured forces with the delay detected from them.
    let v = start_values::<ControllerModel>();
    assert_eq!(
        &v.real[vr::XI..vr::XI + 14],
        &aiauv_dynamics::scenario::XI0[..]
    );
    let (p, e) = aiauv_dynamics::scenario::default_ee_setpoint();
    assert_eq!(&v.real[vr::EE_SP_POSITION..vr::EE_SP_POSITION + 3], &p[..]);
    assert_eq!(&v.real[vr::EE_SP_EULER..vr::EE_SP_EULER + 3], &e[..]);
    assert_eq!(v.integer[vr::OBSERVER_FORCE_SOURCE], 1);
    assert_eq!(v.integer[vr::OUTPUT_DELAY_STEPS], -1);
}

/// 50 steps of the defaults, open loop (xi held at xi0), with the measured
/// forces either left at their start values (not connected) or echoing the
/// last output (a Gauss-Seidel master, controller first): the warnings that
/// say the measured forces look unconnected.
fn unconnected_warnings(connected: bool) -> Vec<String> {
    let mut v = start_values::<ControllerModel>();
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    for k in 0..50 {
        m.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        let out = v.real[vr::TAU_THR..vr::TAU_Q + 8].to_vec();
        assert!(out.iter().all(|x| x.is_finite()));
        assert!(
            out.iter().any(|&x| x != 0.0),
            "step {k}: no force commanded"
        );
        if connected {
            v.real[vr::THRUST_MEASURED..vr::TAU_Q_MEASURED + 8].copy_from_slice(&out);
        }
    }
    log.messages
        .into_iter()
        .filter(|(s, m)| *s == Severity::Warning && m.contains("look unconnected"))
        .map(|(_, m)| m)
        .collect()
}

#[test]
fn unconnected_measured_forces_fall_back_to_the_own_output_with_one_warning() {
    // Once, at the third step (t = 2 ms): the first two cannot tell an
    // unconnected input from a Jacobi plant that has not applied anything
    // yet. (The closed loops of the system crate's and the master's tests
    // show that the fallback tracks.)
    let said = unconnected_warnings(false);
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(said[0].starts_with("step at t = 0.002 s:"), "{}", said[0]);
    assert!(said[0].contains("output_delay_steps = 0"), "{}", said[0]);
    // Connected, the same defaults say nothing.
    assert_eq!(unconnected_warnings(true), Vec::<String>::new());
}

/// 100 steps of the defaults, open loop (xi held at xi0), the measured forces
/// echoing the last output (a Gauss-Seidel master, controller first), with
/// `glitch` written over thrust_measured[4] on steps 40-49 when given: the
/// commanded forces of every step and what was logged.
fn run_with_a_measured_force_glitch(
    glitch: Option<f64>,
) -> (Vec<Vec<f64>>, Vec<(Severity, String)>) {
    let mut v = start_values::<ControllerModel>();
    let mut m = ControllerModel::new();
    let mut log = Recorder::default();
    m.exit_initialization(&mut v, &mut log).unwrap();
    let mut outputs = Vec::new();
    for k in 0..100 {
        if let (Some(x), 40..50) = (glitch, k) {
            v.real[vr::THRUST_MEASURED + 3] = x;
        }
        m.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        let out = v.real[vr::TAU_THR..vr::TAU_Q + 8].to_vec();
        assert!(out.iter().all(|x| x.is_finite()), "step {k}");
        v.real[vr::THRUST_MEASURED..vr::TAU_Q_MEASURED + 8].copy_from_slice(&out);
        outputs.push(out);
    }
    (outputs, log.messages)
}

#[test]
fn implausible_measured_forces_are_ignored_with_a_warning() {
    // A thrust the plant cannot report (it clamps at thrust_max = 50 N):
    // 1e6 N on thruster 4 for 10 steps. The observer takes the controller's
    // own output meanwhile, which in this loop is what the plant applied, so
    // the commands stay those of the clean run (measured: identical; bound
    // 1e-9 N, far below any force that matters and far above rounding).
    // Without the check the observer took the 1e6 N as applied, and the
    // commands left the clean run's by 100 N (a thruster thrown from one
    // limit to the other; this open loop holds the thrusters at 50 N).
    let (clean, said_clean) = run_with_a_measured_force_glitch(None);
    let (glitched, said) = run_with_a_measured_force_glitch(Some(1e6));
    let worst = clean
        .iter()
        .zip(&glitched)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9, "commands differ by {worst} N");
    let about = |list: &[(Severity, String)]| -> Vec<(Severity, String)> {
        list.iter()
            .filter(|(_, m)| m.contains("measured forces"))
            .cloned()
            .collect()
    };
    assert!(about(&said_clean).is_empty(), "{said_clean:?}");
    let said = about(&said);
    assert_eq!(said.len(), 2, "{said:?}");
    assert_eq!(said[0].0, Severity::Warning);
    assert!(
        said[0]
            .1
            .starts_with("t = 0.041 s: thrust_measured[4] = 1e6 is beyond 75 "),
        "{}",
        said[0].1
    );
    assert_eq!(said[1].0, Severity::Info);
    assert!(
        said[1]
            .1
            .starts_with("t = 0.051 s: the measured forces are plausible again"),
        "{}",
        said[1].1
    );
}
