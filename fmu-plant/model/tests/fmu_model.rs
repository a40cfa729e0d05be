//! The plant's `fmi2_export::Model` implementation, called directly as the
//! export layer calls it: joint-torque saturation (applied torques, the
//! physics, the log) and the relative energy output.

mod common;

use aiauv_plant_model::PlantModel;
use aiauv_plant_model::model::vr;
use common::{Recorder, initialised, real, start_values};
use fmi2_export::{Model, Severity};

#[test]
fn joint_torques_saturate_at_tau_q_max_and_the_applied_values_are_reported() {
    let mut v = start_values();
    assert_eq!(v.real[vr::TAU_Q_MAX..vr::TAU_Q_MAX + 8], [20.0; 8]);
    // Joint 3 with a lower limit, joint 5 at the default.
    v.real[real("tau_q_max[3]")] = 2.0;
    let mut m = initialised(&mut v);
    let mut log = Recorder::default();
    let cmd = [0.5, -1.0, 3.5, 0.0, -25.0, 2.0, 20.0, -19.0];
    v.real[vr::TAU_Q..vr::TAU_Q + 8].copy_from_slice(&cmd);
    m.do_step(&mut v, 0.0, 0.01, &mut log).unwrap();
    let applied = &v.real[vr::TAU_Q_APPLIED..vr::TAU_Q_APPLIED + 8];
    // Clamped where beyond the limit, the command bit for bit elsewhere (20 = the limit).
    assert_eq!(applied, [0.5, -1.0, 2.0, 0.0, -20.0, 2.0, 20.0, -19.0]);
    // One warning per saturated joint, naming it, commanded and applied torque and the time.
    let warnings: Vec<&String> = log
        .messages
        .iter()
        .filter(|(s, _)| *s == Severity::Warning)
        .map(|(_, t)| t)
        .collect();
    assert_eq!(warnings.len(), 2, "{:?}", log.messages);
    assert_eq!(
        warnings[0],
        "joint 3 torque saturated from t = 0 s: commanded tau_q[3] = 3.5 N.m, applied 2 N.m \
         (tau_q_max[3] = 2 N.m)"
    );
    assert!(
        warnings[1].starts_with(
            "joint 5 torque saturated from t = 0 s: commanded tau_q[5] = -25 N.m, applied -20 N.m"
        ),
        "{}",
        warnings[1]
    );

    // The applied torque is what moved the robot: the same step with the clamped commands
    // gives the same state, bit for bit.
    let mut v2 = start_values();
    v2.real[real("tau_q_max[3]")] = 2.0;
    let mut m2 = initialised(&mut v2);
    v2.real[vr::TAU_Q..vr::TAU_Q + 8].copy_from_slice(applied);
    m2.do_step(&mut v2, 0.0, 0.01, &mut Recorder::default())
        .unwrap();
    assert_eq!(v.real[vr::XI..vr::ENERGY], v2.real[vr::XI..vr::ENERGY]);
    assert!(
        v.real[vr::ZETA + 6..vr::ZETA + 14]
            .iter()
            .any(|x| x.abs() > 1e-4),
        "the joints must move"
    );

    // Still saturated: no new message. Joint 3 leaves saturation: one info.
    log.messages.clear();
    m.do_step(&mut v, 0.01, 0.01, &mut log).unwrap();
    assert!(log.messages.is_empty(), "{:?}", log.messages);
    v.real[vr::TAU_Q + 2] = 1.0;
    m.do_step(&mut v, 0.02, 0.01, &mut log).unwrap();
    assert_eq!(
        log.messages,
        [(
            Severity::Info,
            "joint 3 torque back within tau_q_max[3] at t = 0.02 s".to_string()
        )]
    );
    assert_eq!(v.real[vr::TAU_Q_APPLIED + 2], 1.0);
    // Saturated again: a new episode, a new warning.
    log.messages.clear();
    v.real[vr::TAU_Q + 2] = -2.5;
    m.do_step(&mut v, 0.03, 0.01, &mut log).unwrap();
    assert_eq!(log.messages.len(), 1, "{:?}", log.messages);
    assert!(
        log.messages[0]
            .1
            .starts_with("joint 3 torque saturated from t = 0.03 s")
    );
    assert_eq!(v.real[vr::TAU_Q_APPLIED + 2], -2.0);

    // What was reported travels with the FMU state: a restored copy does not warn again.
    let mut words = Vec::new();
    m.serialize_state(&mut words);
    let mut restored = PlantModel::new();
    restored.deserialize_state(&words, &v).unwrap();
    log.messages.clear();
    restored.do_step(&mut v, 0.04, 0.01, &mut log).unwrap();
    assert!(log.messages.is_empty(), "{:?}", log.messages);
}

#[test]
fn invalid_torque_limits_are_refused_by_name() {
    for bad in [0.0, -5.0, f64::INFINITY, f64::NAN] {
        let mut v = start_values();
        v.real[real("tau_q_max[6]")] = bad;
        let e = PlantModel::new()
            .exit_initialization(&mut v, &mut Recorder::default())
            .unwrap_err();
        let fmi2_export::ModelError::Error(text) = e else {
            panic!("{e:?}")
        };
        // The dynamics library's names are 0-based: tau_q_max[5] is joint 6.
        assert_eq!(
            text,
            format!(
                "invalid plant parameter: invalid parameter tau_q_max[5]: expected a finite value > 0, got {bad}"
            )
        );
    }
}

#[test]
fn energy_relative_is_energy_without_current_and_constant_in_one() {
    // Conservative run (dissipative coefficients 0, no input) in a constant current:
    // energy_relative stays constant, energy drifts (it uses absolute velocities).
    let mut v = start_values();
    for name in [
        "drag_cross_cd",
        "drag_cross_linear",
        "skin_friction_cf",
        "axial_form_cd",
        "roll_damping_quadratic",
        "roll_damping_linear",
    ] {
        v.real[real(name)] = 0.0;
    }
    let zeta0 = [
        0.5, 0.1, -0.05, 0.1, -0.05, 0.2, 0.3, -0.2, 0.1, 0.2, -0.1, 0.3, 0.05, -0.2,
    ];
    v.real[vr::ZETA0..vr::ZETA0 + 14].copy_from_slice(&zeta0);
    v.real[vr::XI0 + 6] = 0.3;
    let mut m = initialised(&mut v);
    assert_eq!(v.real[vr::ENERGY_RELATIVE], v.real[vr::ENERGY]);
    v.real[vr::CURRENT..vr::CURRENT + 3].copy_from_slice(&[0.5, -0.2, 0.1]);
    m.do_step(&mut v, 0.0, 0.0, &mut Recorder::default())
        .unwrap();
    let (e0, a0) = (v.real[vr::ENERGY_RELATIVE], v.real[vr::ENERGY]);
    assert!(e0 > 1.0 && (e0 - a0).abs() > 0.1, "{e0} {a0}");
    let (mut dev, mut dev_abs): (f64, f64) = (0.0, 0.0);
    for k in 0..500 {
        m.do_step(&mut v, k as f64 * 0.01, 0.01, &mut Recorder::default())
            .unwrap();
        dev = dev.max((v.real[vr::ENERGY_RELATIVE] - e0).abs());
        dev_abs = dev_abs.max((v.real[vr::ENERGY] - a0).abs());
    }
    println!(
        "5 s: energy_relative {e0} J drifts {:e} (relative), energy {a0} J drifts {:e}",
        dev / e0,
        dev_abs / a0.abs()
    );
    // RK4 at 1 ms: integration error only (dynamics/tests/conservation.rs: 3e-8 over 20 s).
    assert!(dev <= 1e-6 * e0, "energy_relative drifts {dev:e} J");
    assert!(dev_abs > 1e3 * dev, "energy drifts only {dev_abs:e} J");
    // It is relative to the current of the last step: a current set since then (refused at
    // the next step if not finite) leaves it as it was, never NaN.
    let before = v.real[vr::ENERGY_RELATIVE];
    v.real[vr::CURRENT] = f64::INFINITY;
    m.calculate_values(&mut v, &mut Recorder::default())
        .unwrap();
    assert_eq!(v.real[vr::ENERGY_RELATIVE], before);
    assert!(
        m.do_step(&mut v, 5.0, 0.01, &mut Recorder::default())
            .is_err()
    );
    // A non-finite initial current is refused at initialization, by name.
    let mut w = start_values();
    w.real[vr::CURRENT + 2] = f64::NAN;
    let e = PlantModel::new()
        .exit_initialization(&mut w, &mut Recorder::default())
        .unwrap_err();
    assert!(format!("{e:?}").contains("current_ned[3] is NaN"), "{e:?}");
}

/// Parameters that pass the dynamics' checks but give non-finite outputs fail
/// fmi2ExitInitializationMode and leave the values as they were: the getters of the `error`
/// state read the values without recomputing them, and must not read a NaN with fmi2OK
/// (found by the conformance fuzzer: link 9 1.8e308 m long).
#[test]
fn a_failed_initialisation_leaves_no_non_finite_output() {
    let mut v = start_values();
    v.real[real("link_length[9]")] = f64::MAX;
    let before = v.clone();
    let mut m = PlantModel::new();
    let e = m
        .exit_initialization(&mut v, &mut Recorder::default())
        .unwrap_err();
    assert!(format!("{e:?}").contains("at initialization"), "{e:?}");
    assert_eq!(v, before);
    assert!(
        m.calculate_values(&mut v, &mut Recorder::default())
            .is_err()
    );
}
