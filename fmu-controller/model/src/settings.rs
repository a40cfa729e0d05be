//! From FMI values to the controller: the parameter tables that map scalar
//! variables onto [`ControllerSettings`] and the controller's model
//! [`Params`], [`settings_from`] reading every parameter, and the inputs
//! (measurement, set-point) with their finiteness check.

use crate::allocation::AllocationSettings;
use crate::controller::{
    AntiWindup, ControlLaw, Controller, ControllerSettings, Discretization, ForceSource,
};
use crate::sta::StaGains;
use crate::types::{Joints, Vec14};
use crate::variables::vr;
use aiauv_dynamics::Params;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use fmi2_export::{ModelError, ModelInfo, Values};
use nalgebra::{Isometry3, Translation3, Vector3};

type SettingField = fn(&mut ControllerSettings) -> &mut f64;

/// Scalar settings of the reference generator and the allocation:
/// (name, unit, description, field).
pub const SETTINGS: &[(&str, Option<&str>, &str, SettingField)] = &[
    (
        "ik_weight_base_linear",
        None,
        "IK weight W of the base linear velocity (large: the joints do most of the work). Not given in the paper",
        |s| &mut s.reference.weight_base_linear,
    ),
    (
        "ik_weight_base_angular",
        None,
        "IK weight W of the base angular velocity. Not given in the paper",
        |s| &mut s.reference.weight_base_angular,
    ),
    (
        "ik_weight_joint",
        None,
        "IK weight W of a joint rate away from its limits (raised towards the limits, Chan-Dubey)",
        |s| &mut s.reference.weight_joint,
    ),
    (
        "ik_damping_max",
        None,
        "IK damped least squares: damping mu^2 reached at a kinematic singularity (0 away from it)",
        |s| &mut s.reference.damping_max,
    ),
    (
        "ik_singular_threshold",
        None,
        "IK: smallest eigenvalue of J W^-1 J^T below which damping starts",
        |s| &mut s.reference.singular_threshold,
    ),
    (
        "ik_gain_position",
        Some("1/s"),
        "CLIK gain on the end-effector position error",
        |s| &mut s.reference.gain_position,
    ),
    (
        "ik_gain_orientation",
        Some("1/s"),
        "CLIK gain on the end-effector orientation error",
        |s| &mut s.reference.gain_orientation,
    ),
    (
        "ik_max_speed",
        Some("m/s"),
        "Largest commanded end-effector speed of the CLIK (norm limit of K e)",
        |s| &mut s.reference.max_speed,
    ),
    (
        "ik_max_rate",
        Some("rad/s"),
        "Largest commanded end-effector angular rate of the CLIK",
        |s| &mut s.reference.max_rate,
    ),
    (
        "ik_filter_time_constant",
        Some("s"),
        "Time constant of the critically damped filter on zeta_d (keeps x1_d_dot and x2_d_dot continuous)",
        |s| &mut s.reference.filter_time_constant,
    ),
    (
        "joint_limit",
        Some("rad"),
        "Joint limit of the reference (the real robot's +-65 deg)",
        |s| &mut s.reference.joint_limit,
    ),
    (
        "joint_limit_activation",
        None,
        "Fraction of joint_limit where the joint-limit barrier (weighting and null-space term) starts",
        |s| &mut s.reference.joint_limit_activation,
    ),
    (
        "ik_nullspace_gain",
        Some("1/s"),
        "Gain of the null-space term pushing joints away from their limits",
        |s| &mut s.reference.nullspace_gain,
    ),
    (
        "alloc_singular_threshold",
        None,
        "Allocation: smallest eigenvalue of T_base T_base^T below which damping starts",
        |s| &mut s.allocation.singular_threshold,
    ),
    (
        "alloc_damping_max",
        None,
        "Allocation damped least squares: damping mu^2 at a singular thruster configuration",
        |s| &mut s.allocation.damping_max,
    ),
    (
        "measurement_gate",
        None,
        "Largest credible jump [m or rad] of any xi element from the observer's one-step prediction; a sample \
         beyond it (a master handing 0.0 before its first exchange, a sensor spike) is replaced by the \
         prediction, with a warning. 0 = off",
        |s| &mut s.measurement_gate,
    ),
];

type ParamField = fn(&mut Params) -> &mut f64;

/// The controller's own model: the plant's parameters of the same names.
pub const MODEL_PARAMS: &[(&str, Option<&str>, &str, ParamField)] = &[
    (
        "rho",
        Some("kg/m3"),
        "Controller model: water density (masses rho V, added mass in M(q))",
        |p| &mut p.rho,
    ),
    (
        "gravity",
        Some("m/s2"),
        "Controller model: gravity. Enters only the observer's start (observer_start_from_model): the \
         control law treats g(q, eta2) as part of the unknown F of eq (12), estimated by the observer",
        |p| &mut p.gravity,
    ),
    (
        "radius",
        Some("m"),
        "Controller model: module radius (inertia, added mass)",
        |p| &mut p.radius,
    ),
    (
        "buoyancy_ratio",
        None,
        "Controller model: buoyancy over weight. Enters only the observer's start \
         (observer_start_from_model): g(q, eta2) is part of the observer's unknown F of eq (12)",
        |p| &mut p.buoyancy_ratio,
    ),
    (
        "cg_below_cb",
        Some("m"),
        "Controller model: centre of gravity below the centre of buoyancy (enters M(q))",
        |p| &mut p.cg_below_cb,
    ),
    (
        "added_mass_axial",
        None,
        "Controller model: axial added-mass coefficient alpha (enters M(q))",
        |p| &mut p.added_mass_axial,
    ),
    (
        "added_mass_ca",
        None,
        "Controller model: transverse added-mass coefficient Ca (enters M(q))",
        |p| &mut p.added_mass_ca,
    ),
    (
        "thrust_max",
        Some("N"),
        "Thrust limit the allocation respects (paper Section 4.3: 50 N)",
        |p| &mut p.thrust_max,
    ),
];

/// Every setting from the parameter values.
pub(crate) fn settings_from(values: &Values) -> ControllerSettings {
    let r = &values.real;
    let v14 = |o: usize| Vec14::from_column_slice(&r[o..o + 14]);
    let mut s = ControllerSettings {
        observer_l: v14(vr::L),
        sta: StaGains {
            epsilon: v14(vr::EPSILON),
            lambda: v14(vr::LAMBDA),
            gamma1: v14(vr::GAMMA1),
            omega1: v14(vr::OMEGA1),
            alpha_m: v14(vr::ALPHA_M),
        },
        alpha0: v14(vr::ALPHA0),
        ..ControllerSettings::default()
    };
    for (k, (_, _, _, field)) in SETTINGS.iter().enumerate() {
        *field(&mut s) = r[vr::SETTINGS + k];
    }
    s.params
        .link_length
        .copy_from_slice(&r[vr::LINK_LENGTH..vr::LINK_LENGTH + 9]);
    s.params
        .link_volume
        .copy_from_slice(&r[vr::LINK_VOLUME..vr::LINK_VOLUME + 9]);
    for (k, (_, _, _, field)) in MODEL_PARAMS.iter().enumerate() {
        *field(&mut s.params) = r[vr::MODEL + k];
    }
    s.params
        .tau_q_max
        .copy_from_slice(&r[vr::TAU_Q_MAX..vr::TAU_Q_MAX + 8]);
    s.thruster_time_constant = r[vr::THRUSTER_TIME_CONSTANT];
    s.observer_bandwidth = v14(vr::OBSERVER_BANDWIDTH);
    s.sta_bandwidth = r[vr::STA_BANDWIDTH];
    s.reference.level_gain = r[vr::IK_LEVEL_GAIN];
    s.reference.unload_gain = r[vr::IK_UNLOAD_GAIN];
    s.allocation = AllocationSettings {
        thrust_max: s.params.thrust_max,
        tau_q_max: Joints::from(s.params.tau_q_max),
        ..s.allocation
    };
    // A negative integer maps to 0, which validation rejects with its value.
    s.discretization = match values.integer[vr::DISCRETIZATION] {
        0 => Discretization::Explicit,
        _ => Discretization::Implicit,
    };
    // Out-of-range values map to 2, which validation rejects with its value.
    s.output_delay_steps = match values.integer[vr::OUTPUT_DELAY_STEPS] {
        -1 => None,
        d @ 0..=1 => Some(d as usize),
        _ => Some(2),
    };
    s.force_source = match values.integer[vr::OBSERVER_FORCE_SOURCE] {
        0 => ForceSource::OwnOutput,
        _ => ForceSource::Measured,
    };
    // Out-of-range values map to 1001, which validation rejects.
    s.measurement_gate_samples =
        values.integer[vr::MEASUREMENT_GATE_SAMPLES].clamp(0, 1001) as usize;
    s.observer_start_from_model = values.boolean[vr::OBSERVER_START_FROM_MODEL];
    s.anti_windup = match values.integer[vr::ANTI_WINDUP] {
        0 => AntiWindup::Off,
        2 => AntiWindup::Bleed,
        _ => AntiWindup::BackCalculation,
    };
    s.thruster_fault_detection = values.integer[vr::THRUSTER_FAULT_DETECTION] != 0;
    s.control_law = match values.integer[vr::CONTROL_LAW] {
        0 => ControlLaw::SuperTwisting,
        _ => ControlLaw::Pd,
    };
    s.pd_kp = v14(vr::PD_KP);
    s.pd_kd = v14(vr::PD_KD);
    s.reference.bend_gain = r[vr::IK_BEND_GAIN];
    s.reference.bend_min = r[vr::IK_BEND_MIN];
    s.reference.bend_shape =
        Joints::from_column_slice(&r[vr::IK_BEND_SHAPE..vr::IK_BEND_SHAPE + 8]);
    s
}

/// A controller from the parameter values, or the first invalid one named.
pub(crate) fn build_controller(values: &Values) -> Result<Controller, ModelError> {
    Controller::new(settings_from(values))
        .map_err(|e| ModelError::Error(format!("invalid controller parameter: {e}")))
}

/// The measurement and the set-point must be finite before any output is
/// computed from them: a NaN diagnostic must never be read with fmi2OK.
/// Names the first offending input, as the master's log should.
pub(crate) fn check_inputs(
    info: &ModelInfo,
    values: &Values,
    when: &str,
) -> Result<(), ModelError> {
    let Some(bad) = values.real[vr::XI..vr::TAU_THR]
        .iter()
        .position(|x| !x.is_finite())
    else {
        return Ok(());
    };
    let vr = vr::XI + bad;
    let name = info.real_name(vr).unwrap_or("?");
    Err(ModelError::Error(format!(
        "input {name} is {} {when}, expected a finite number; no output was computed from it",
        values.real[vr]
    )))
}

/// The measured xi.
pub(crate) fn measurement(values: &Values) -> Vec14 {
    Vec14::from_column_slice(&values.real[vr::XI..vr::XI + 14])
}

/// The end-effector set-point.
pub(crate) fn setpoint(values: &Values) -> Isometry3<f64> {
    let r = &values.real;
    let p = Vector3::new(
        r[vr::EE_SP_POSITION],
        r[vr::EE_SP_POSITION + 1],
        r[vr::EE_SP_POSITION + 2],
    );
    let e = Vector3::new(
        r[vr::EE_SP_EULER],
        r[vr::EE_SP_EULER + 1],
        r[vr::EE_SP_EULER + 2],
    );
    Isometry3::from_parts(Translation3::from(p), quaternion_from_euler(&e))
}

/// The parameter values of `s`: the inverse of [`settings_from`] (every
/// parameter [`settings_from`] reads is written; the inputs of `base` are
/// kept). `settings_from(&values_of(s, base)) == s` for settings an FMU can
/// hold (tested, so the two cannot drift apart).
pub(crate) fn values_of(s: &ControllerSettings, base: &Values) -> Values {
    let mut v = base.clone();
    let r = &mut v.real;
    let put14 = |r: &mut Vec<f64>, o: usize, x: &Vec14| r[o..o + 14].copy_from_slice(x.as_slice());
    put14(r, vr::L, &s.observer_l);
    put14(r, vr::EPSILON, &s.sta.epsilon);
    put14(r, vr::LAMBDA, &s.sta.lambda);
    put14(r, vr::GAMMA1, &s.sta.gamma1);
    put14(r, vr::OMEGA1, &s.sta.omega1);
    put14(r, vr::ALPHA_M, &s.sta.alpha_m);
    put14(r, vr::ALPHA0, &s.alpha0);
    put14(r, vr::OBSERVER_BANDWIDTH, &s.observer_bandwidth);
    put14(r, vr::PD_KP, &s.pd_kp);
    put14(r, vr::PD_KD, &s.pd_kd);
    let mut t = s.clone();
    for (k, (_, _, _, field)) in SETTINGS.iter().enumerate() {
        r[vr::SETTINGS + k] = *field(&mut t);
    }
    let mut p = s.params.clone();
    for (k, (_, _, _, field)) in MODEL_PARAMS.iter().enumerate() {
        r[vr::MODEL + k] = *field(&mut p);
    }
    r[vr::LINK_LENGTH..vr::LINK_LENGTH + 9].copy_from_slice(&s.params.link_length);
    r[vr::LINK_VOLUME..vr::LINK_VOLUME + 9].copy_from_slice(&s.params.link_volume);
    r[vr::TAU_Q_MAX..vr::TAU_Q_MAX + 8].copy_from_slice(&s.params.tau_q_max);
    r[vr::THRUSTER_TIME_CONSTANT] = s.thruster_time_constant;
    r[vr::STA_BANDWIDTH] = s.sta_bandwidth;
    r[vr::IK_LEVEL_GAIN] = s.reference.level_gain;
    r[vr::IK_UNLOAD_GAIN] = s.reference.unload_gain;
    r[vr::IK_BEND_GAIN] = s.reference.bend_gain;
    r[vr::IK_BEND_MIN] = s.reference.bend_min;
    r[vr::IK_BEND_SHAPE..vr::IK_BEND_SHAPE + 8].copy_from_slice(s.reference.bend_shape.as_slice());
    let i = &mut v.integer;
    i[vr::OBSERVER_SUBSTEPS] = 1;
    i[vr::DISCRETIZATION] = match s.discretization {
        Discretization::Explicit => 0,
        Discretization::Implicit => 1,
    };
    i[vr::OUTPUT_DELAY_STEPS] = s.output_delay_steps.map_or(-1, |d| d as i32);
    i[vr::OBSERVER_FORCE_SOURCE] = match s.force_source {
        ForceSource::OwnOutput => 0,
        ForceSource::Measured => 1,
    };
    i[vr::MEASUREMENT_GATE_SAMPLES] = s.measurement_gate_samples as i32;
    i[vr::ANTI_WINDUP] = match s.anti_windup {
        AntiWindup::Off => 0,
        AntiWindup::BackCalculation => 1,
        AntiWindup::Bleed => 2,
    };
    i[vr::THRUSTER_FAULT_DETECTION] = i32::from(s.thruster_fault_detection);
    i[vr::CONTROL_LAW] = match s.control_law {
        ControlLaw::SuperTwisting => 0,
        ControlLaw::Pd => 1,
    };
    v.boolean[vr::OBSERVER_START_FROM_MODEL] = s.observer_start_from_model;
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ControllerModel;
    use fmi2_export::Model;

    #[test]
    fn control_law_and_pd_gains_come_from_their_variables() {
        let mut v = fmi2_export::instance::start_values(ControllerModel::info());
        let s = settings_from(&v);
        assert_eq!(s.control_law, ControlLaw::SuperTwisting);
        assert_eq!(s.pd_kp, ControllerSettings::default().pd_kp);
        assert_eq!(s.pd_kd, ControllerSettings::default().pd_kd);
        assert_eq!(s.anti_windup, AntiWindup::BackCalculation);
        for (i, want) in [
            (0, AntiWindup::Off),
            (1, AntiWindup::BackCalculation),
            (2, AntiWindup::Bleed),
        ] {
            let mut w = v.clone();
            w.integer[vr::ANTI_WINDUP] = i;
            assert_eq!(settings_from(&w).anti_windup, want);
        }
        v.integer[vr::CONTROL_LAW] = 1;
        v.real[vr::PD_KP + 2] = 9.0;
        v.real[vr::PD_KD + 13] = 0.5;
        let s = settings_from(&v);
        assert_eq!(s.control_law, ControlLaw::Pd);
        assert_eq!(s.pd_kp[2], 9.0);
        assert_eq!(s.pd_kd[13], 0.5);
        // A negative gain is named by validation.
        v.real[vr::PD_KD] = -1.0;
        let e = settings_from(&v).validate().unwrap_err();
        assert!(e.contains("pd_kd[1] = -1"), "{e}");
    }
}
