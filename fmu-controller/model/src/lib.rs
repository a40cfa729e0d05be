//! # aiauv_controller_model: trajectory-tracking controller of the Eelume-class AIAUV
//!
//! The control chain of Borlaug, Pettersen & Gravdahl, *Trajectory tracking for
//! an articulated intervention AUV using a super-twisting algorithm in 6 DOF*,
//! as an FMI 2.0 Co-Simulation FMU (modelIdentifier `aiauv_controller`).
//! [`controller`] runs one communication step as a fixed pipeline of stages,
//! one module each, each configured once from the settings ([`config`]):
//!
//! 1. [`conditioning`]: the measurement gate, the measured forces (dropped
//!    when unconnected or implausible), the output delay of the master's
//!    ordering (configured or detected).
//! 2. [`health`]: each thruster's effectiveness from the measured thrust, so
//!    the allocation leaves a failed one out (off by default).
//! 3. [`observer`]: the third-order sliding-mode observer of eqs (10)-(11)
//!    with the corrected input term J(eta2) M(q)^-1 tau (erratum 3).
//! 4. [`reference`]: closed-loop inverse kinematics from the end-effector
//!    set-point to zeta_d (eq 6) by damped least squares on the 6x14 Jacobian,
//!    base weighted, with the null-space terms (joint limits +-65 deg, the
//!    bend barrier, and the levelling and unloading of the real-robot
//!    settings), filtered so x1_d_dot and x2_d_dot are continuous, integrated
//!    into xi_d from the first measured state (Section 4.2: zero initial base
//!    error).
//! 5. [`control_law`]: sigma (15), u_sta of the adaptive super-twisting
//!    algorithm of eqs (16)-(19) ([`sta`], beta with alpha: erratum 4) or of
//!    the PD baseline, with the anti-windup; eq (21) in the corrected order
//!    tau = M(q) J(eta2)^-1 (..) (erratum 3), so that sigma_hat_dot = u_sta (22).
//! 6. [`allocation`]: tau onto 7 thrusters (+-50 N) and 8 joint motors through
//!    the (6+8)x7 T(q) (erratum 2), the joint motors cancelling the thrusters'
//!    joint torques; with lagging thrusters ([`lag`]) the joint torques for
//!    the thrust the plant will apply.
//!
//! [`presets`] gives the real-robot and measurement-noise settings as FMU
//! parameter values.
//!
//! [`model`] maps the controller
//! onto FMI variables (its variable table, parameter mapping, status logging and
//! FMU state are the private modules `variables`, `settings`, `status` and
//! `state`). The physics (M(q), T(q), kinematics) is the shared
//! [`aiauv_dynamics`] library with the controller's own copy of the model
//! parameters, so a user can give the controller a wrong model. Every pointer
//! and call-order check lives in [`fmi2_export`]; this crate has no `unsafe`.
//!
//! Deviations from the paper and why (details in the README): the observer
//! and the STA are discretised by implicit Euler by default (forward Euler,
//! the paper's continuous-time equations sampled at 1 ms, chatters enough to
//! saturate the thrusters and diverge, in the closed-loop step study at every
//! step tried down to 1e-4 s (the paper used 1e-5 s); it is kept, for the
//! tests only, as [`controller::Discretization::Explicit`]), the implicit
//! observer predicting its own model exactly over the held step (plain
//! backward Euler fed half of every change of the command back through
//! x3_hat: 170 Hz thrust chatter at rest); an anti-windup on the STA
//! integrator when the thrusters saturate; the observer's x3_hat started at
//! the model's acceleration at rest (gravity and buoyancy) instead of 0; the
//! start at fmi2ExitInitializationMode with a measurement gate (a master's
//! placeholder 0.0 on the first doStep is replaced by the prediction); the
//! measured forces of the plant for the observer, and the output delay of the
//! master's ordering (configured, or detected from the measured forces) with
//! sigma predicted one step ahead by (22) when the master applies the output
//! a step later (Jacobi).

pub mod allocation;
pub mod conditioning;
pub mod config;
pub mod control_law;
pub mod controller;
pub mod health;
pub mod lag;
pub mod linalg;
pub mod model;
pub mod observer;
pub mod presets;
pub mod reference;
mod settings;
pub mod sta;
mod state;
mod status;
#[cfg(test)]
mod testkit;
pub mod types;
mod variables;

pub use model::{ControllerModel, DOCUMENTATION_HTML};
