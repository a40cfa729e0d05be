//! From FMI values to the controller: [`settings_from`] reads every
//! parameter through the variable table ([`crate::variables::VARIABLES`]),
//! [`values_of`] writes them, [`fmu_defaults`] are the settings the FMU's
//! start values hold; and the inputs (measurement, set-point) with their
//! finiteness check.

use crate::controller::{Controller, ControllerSettings, ForceSource};
use crate::types::{Joints, Vec14};
use crate::variables::{Kind, VARIABLES, vr};
use aiauv_dynamics::kinematics::quaternion_from_euler;
use fmi2_export::{ModelError, ModelInfo, Values};
use nalgebra::{Isometry3, Translation3, Vector3};

/// The settings the FMU's start values hold: [`ControllerSettings::default`]
/// (the Rust loop's, which steps the controller first and feeds the
/// observer its own output) except for what an FMU cannot know. A master's
/// ordering is unknown to the FMU, so the output delay is detected every
/// step (`output_delay_steps = -1`) rather than assumed 0; and the shipped
/// system files connect the plant's applied forces, so the observer takes
/// the measured forces (`observer_force_source = 1`), right in any ordering
/// and with thruster lag.
pub fn fmu_defaults() -> ControllerSettings {
    ControllerSettings {
        force_source: ForceSource::Measured,
        output_delay_steps: None,
        ..ControllerSettings::default()
    }
}

/// Every setting from the parameter values.
pub(crate) fn settings_from(values: &Values) -> ControllerSettings {
    let mut s = fmu_defaults();
    for row in VARIABLES {
        let k = row.vr;
        match &row.kind {
            Kind::Real(field) => field(&mut s).copy_from_slice(&values.real[k..k + row.len]),
            Kind::Integer(f) => (f.set)(&mut s, values.integer[k]),
            Kind::Boolean(field) => *field(&mut s) = values.boolean[k],
            Kind::Input(_) | Kind::Output => {}
        }
    }
    // The allocation respects the model's actuator limits.
    s.allocation.thrust_max = s.params.thrust_max;
    s.allocation.tau_q_max = Joints::from(s.params.tau_q_max);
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
    let mut t = s.clone();
    for row in VARIABLES {
        let k = row.vr;
        match &row.kind {
            Kind::Real(field) => v.real[k..k + row.len].copy_from_slice(field(&mut t)),
            Kind::Integer(f) => v.integer[k] = (f.get)(s),
            Kind::Boolean(field) => v.boolean[k] = *field(&mut t),
            Kind::Input(_) | Kind::Output => {}
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ControllerModel;
    use crate::controller::{AntiWindup, ControlLaw};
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
