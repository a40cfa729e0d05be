//! # aiauv_plant_model: the Eelume-class AIAUV plant behind the `aiauv_plant` FMU
//!
//! The physics is the shared [`aiauv_dynamics`] library: eq. (1) of Borlaug,
//! Pettersen & Gravdahl, `M(q) zeta_dot + C zeta + D zeta + g = T(q) tau_thr + [0; tau_q]`
//! with the (6+8)x7 thruster matrix (erratum 2), the kinematics of eq. (5)
//! integrated with a unit quaternion, and the corrected volumes of Table 1
//! (erratum 1). This crate only maps FMI variables onto that model
//! ([`model`]); every pointer and call-order check is in [`fmi2_export`].
//!
//! Interface: inputs `tau_thr[1..7]`, `tau_q[1..8]`, `current_ned[1..3]`;
//! outputs `xi[1..14]`, `zeta[1..14]`, `ee_position[1..3]`, `ee_euler[1..3]`,
//! `thrust_applied[1..7]`, `tau_q_applied[1..8]`, `energy`, `energy_relative`,
//! `xi_measured[1..14]` (xi through the sensor model of [`sensor`]);
//! parameters `xi0`, `zeta0`, every coefficient of the model (the actuator
//! limits `thrust_max` and `tau_q_max[1..8]` included), `dt_internal`, the
//! sensor's `xi_noise_std`, `xi_bias`, `xi_quantum`, `xi_dropout_probability`,
//! `xi_sample_period`, `xi_latency`, `xi_drift_std`, `xi_drift_time`, `noise_seed`
//! (named grades in [`presets`]), and the thruster failure `thruster_failure_index`,
//! `thruster_failure_time`, `thruster_failure_factor`.

pub mod model;
pub mod presets;
pub mod sensor;
pub mod variables;

pub use model::{DOCUMENTATION_HTML, PlantModel};
