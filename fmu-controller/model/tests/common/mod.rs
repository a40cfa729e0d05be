//! Shared helpers of the tests: start values from the variable table, a Log
//! that records what the model reports, and the default scenario with the
//! settings the system files give the controller.
#![allow(dead_code)]

use fmi2_export::{Log, Model, Severity, Values};
use std::fmt;

pub fn start_values<M: Model>() -> Values {
    // The export layer's own start values, as an instance gets them.
    fmi2_export::instance::start_values(M::info())
}

#[derive(Default)]
pub struct Recorder {
    pub messages: Vec<(Severity, String)>,
}

impl Log for Recorder {
    fn log(&mut self, severity: Severity, _category: &'static str, message: fmt::Arguments<'_>) {
        self.messages.push((severity, message.to_string()));
    }
}

#[allow(
    unused_imports,
    reason = "not every test crate that includes this module logs silently"
)]
pub use fmi2_export::logging::Silent;

/// The default scenario (`aiauv_dynamics::scenario`, the one the system
/// files and the FMUs' defaults use): xi0 and the end-effector set-point.
pub fn default_scenario() -> (
    aiauv_controller_model::types::Vec14,
    nalgebra::Isometry3<f64>,
) {
    use aiauv_dynamics::kinematics::quaternion_from_euler;
    use aiauv_dynamics::scenario::{XI0, default_ee_setpoint};
    let (p, e) = default_ee_setpoint();
    (
        aiauv_controller_model::types::Vec14::from_row_slice(&XI0),
        nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(p[0], p[1], p[2]),
            quaternion_from_euler(&nalgebra::Vector3::new(e[0], e[1], e[2])),
        ),
    )
}

/// The system files' controller settings: the observer fed the plant's
/// applied forces, the output delay detected from them.
pub fn system_settings() -> aiauv_controller_model::controller::ControllerSettings {
    use aiauv_controller_model::controller::{ControllerSettings, ForceSource};
    ControllerSettings {
        force_source: ForceSource::Measured,
        output_delay_steps: None,
        ..ControllerSettings::default()
    }
}

/// xi = [eta1; eta2; q] of a plant state, the Euler angles unwrapped
/// against the previous ones in `euler` (updated), as the plant FMU reports it.
pub fn xi_of(
    s: &aiauv_dynamics::plant::PlantState,
    euler: &mut nalgebra::Vector3<f64>,
) -> aiauv_controller_model::types::Vec14 {
    *euler =
        aiauv_dynamics::kinematics::euler_from_quaternion(&s.rigid.config.orientation, Some(euler));
    let mut xi = aiauv_controller_model::types::Vec14::zeros();
    xi.fixed_rows_mut::<3>(0).copy_from(&s.rigid.config.eta1);
    xi.fixed_rows_mut::<3>(3).copy_from(euler);
    xi.fixed_rows_mut::<8>(6).copy_from(&s.rigid.config.q);
    xi
}

pub mod episode;

/// The end-effector set-point offset from the pose of `xi0`: position + `dp`
/// (NED), Euler angles + `de` (roll, pitch, yaw), as the study runner's
/// `--ee-offset` and the master tests give it.
pub fn setpoint_offset(
    xi0: &aiauv_controller_model::types::Vec14,
    dp: [f64; 3],
    de: [f64; 3],
) -> nalgebra::Isometry3<f64> {
    use aiauv_dynamics::kinematics::quaternion_from_euler;
    let mut x = [0.0; 14];
    x.copy_from_slice(xi0.as_slice());
    let (p, e) = aiauv_dynamics::scenario::initial_ee_pose(&x);
    nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(p[0] + dp[0], p[1] + dp[1], p[2] + dp[2]),
        quaternion_from_euler(&nalgebra::Vector3::new(
            e[0] + de[0],
            e[1] + de[1],
            e[2] + de[2],
        )),
    )
}
