//! The first stage of the step: what the controller takes from its inputs.
//!
//! - The measurement gate: a sample too far from the observer's one-step
//!   prediction (a master's placeholder 0.0, a sensor spike) is replaced by
//!   the prediction, a few times at most, then accepted with a restart.
//! - The measured forces: ignored when they look unconnected (all exactly 0
//!   while the controller commands forces) or implausible (beyond the
//!   actuators' limits by [`MEASURED_FORCE_PLAUSIBLE`]).
//! - The output delay of the master's ordering: configured, or read from
//!   which of the last two outputs the measured forces echo.
//!
//! Each is configured once ([`Gate`], [`DelayMode`]) and applied by a plain
//! function of the step's inputs and the controller's state.

use crate::allocation::AllocationSettings;
use crate::config::{ControllerSettings, ForceSource};
use crate::observer::SlidingModeObserver;
use crate::types::{Joints, N_DOF, Thrusts, Vec14};

/// [tau_thr; tau_q]: what the controller sends and the plant reports back.
pub type Vec15 = nalgebra::SVector<f64, 15>;

/// The forces the plant applied over the step just ended, as it reports
/// them (input of [`crate::controller::Controller::step_with`] with
/// [`ForceSource::Measured`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasuredForces {
    pub thrust: Thrusts,
    pub tau_q: Joints,
}

impl MeasuredForces {
    pub fn stacked(&self) -> Vec15 {
        stack(&self.thrust, &self.tau_q)
    }
}

pub(crate) fn stack(thrust: &Thrusts, tau_q: &Joints) -> Vec15 {
    let mut v = Vec15::zeros();
    v.fixed_rows_mut::<7>(0).copy_from(thrust);
    v.fixed_rows_mut::<8>(7).copy_from(tau_q);
    v
}

/// What the measurement gate did with a step's sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum MeasurementStatus {
    /// Used as measured.
    #[default]
    Accepted,
    /// Replaced by the prediction: the sample was `jump` away from it in
    /// element `index`.
    Gated { index: usize, jump: f64 },
    /// Accepted after `measurement_gate_samples` replaced ones: the
    /// observer and the reference restarted at it.
    Restarted { index: usize, jump: f64 },
}

/// The measurement gate ([`ControllerSettings::measurement_gate`] > 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gate {
    /// Largest credible jump from the prediction [m or rad].
    pub threshold: f64,
    /// Consecutive samples it may replace before it restarts.
    pub samples: usize,
}

impl Gate {
    /// The gate of the settings; None when it is off.
    pub fn of(s: &ControllerSettings) -> Option<Gate> {
        (s.measurement_gate > 0.0).then_some(Gate {
            threshold: s.measurement_gate,
            samples: s.measurement_gate_samples,
        })
    }

    /// The sample, or the observer's one-step prediction x1_hat + h x2_hat
    /// in its place, and what was done; `gated` is the number of samples
    /// replaced in a row so far.
    pub fn apply(
        &self,
        xi: &Vec14,
        observer: &SlidingModeObserver<N_DOF>,
        gated: usize,
        h: f64,
    ) -> (Vec14, MeasurementStatus) {
        let predicted = observer.x1_hat + observer.x2_hat * h;
        let d = xi - predicted;
        let index = d.iamax();
        let jump = d[index].abs();
        if jump <= self.threshold {
            (*xi, MeasurementStatus::Accepted)
        } else if gated < self.samples {
            (predicted, MeasurementStatus::Gated { index, jump })
        } else {
            (*xi, MeasurementStatus::Restarted { index, jump })
        }
    }
}

/// How the output delay is known.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DelayMode {
    /// Configured: 0 (Gauss-Seidel, controller first) or 1 (Jacobi).
    Fixed(usize),
    /// Read every step from which output the measured forces echo; with
    /// lagging thrusters from the joint torques alone (the thrust never
    /// echoes a command, and at rest it can sit within the tolerance of an
    /// older one: a false 1 in a Gauss-Seidel loop; the joint motors cannot
    /// tell wrongly).
    Detect { joints_only: bool },
}

impl DelayMode {
    pub fn of(s: &ControllerSettings) -> DelayMode {
        match s.output_delay_steps {
            Some(d) => DelayMode::Fixed(d),
            None => DelayMode::Detect {
                joints_only: s.thruster_time_constant > 0.0,
            },
        }
    }

    /// The delay before the first detection.
    pub fn initial(self) -> usize {
        match self {
            DelayMode::Fixed(d) => d,
            DelayMode::Detect { .. } => 0,
        }
    }

    /// The delay of this step: configured, detected from the conditioned
    /// measured forces, the last one when they cannot tell, and 0 (applied
    /// at once) when the forces looked unconnected.
    pub fn update(self, forces: &ConditionedForces, sent: &[Vec15; 2], previous: usize) -> usize {
        match (self, forces.measured) {
            (DelayMode::Fixed(d), _) => d,
            (DelayMode::Detect { joints_only: true }, Some(f)) => {
                detect_delay_joints(&f.tau_q, sent).unwrap_or(previous)
            }
            (DelayMode::Detect { joints_only: false }, Some(f)) => {
                detect_delay(&f.stacked(), sent).unwrap_or(previous)
            }
            (DelayMode::Detect { .. }, None) if forces.unconnected => 0,
            (DelayMode::Detect { .. }, None) => previous,
        }
    }
}

/// Which of `sent` (newest first) the `rows` of the measured forces echo:
/// 0, 1, or `None` when they cannot tell (equal outputs, or neither
/// matches). The plant applies a command within the thrust limit
/// unchanged, so a match is exact up to the relative 1e-9 left for a master
/// that converts the doubles.
fn echoed<const R: usize>(
    measured: &nalgebra::SVector<f64, R>,
    first_row: usize,
    sent: &[Vec15; 2],
) -> Option<usize> {
    let tol = 1e-9 * measured.amax().max(1.0);
    let echoes = |o: &Vec15| (measured - o.fixed_rows::<R>(first_row)).amax() <= tol;
    match (echoes(&sent[0]), echoes(&sent[1])) {
        (true, false) => Some(0),
        (false, true) => Some(1),
        _ => None,
    }
}

/// Which output the measured forces echo: 0 (the last one), 1 (the one
/// before), or `None` when they cannot tell (equal outputs, or neither
/// matches, e.g. with thruster lag).
pub fn detect_delay(measured: &Vec15, sent: &[Vec15; 2]) -> Option<usize> {
    echoed(measured, 0, sent)
}

/// [`detect_delay`] on the joint torques alone (`tau_q`, the last 8 of the
/// outputs): with thruster lag the thrusters never echo a command, the joint
/// motors still apply theirs unchanged.
pub fn detect_delay_joints(tau_q: &Joints, sent: &[Vec15; 2]) -> Option<usize> {
    echoed(tau_q, 7, sent)
}

/// Whether the measured forces look unconnected: every element exactly 0
/// while neither of the last two outputs was all 0. A connected plant
/// reports one of them (or, with thruster lag, a force on its way to one),
/// never exactly 0 after two non-zero commands; a master leaves an
/// unconnected input at its start value, 0. The first step (nothing sent)
/// and the second (one output sent, the Jacobi plant applying 0) cannot
/// tell and say no.
pub fn measured_forces_unconnected(measured: &Vec15, sent: &[Vec15; 2]) -> bool {
    measured.iter().all(|&x| x == 0.0) && sent.iter().all(|o| o.iter().any(|&x| x != 0.0))
}

/// Measured forces beyond this multiple of the actuator limits are taken
/// as a fault of the measurement, not as a force: the plant clamps what it
/// applies at `thrust_max` and `tau_q_max`, so such a value is a sensor or
/// wiring fault (a glitch, a unit error, a conformance sweep's 1e60). The
/// margin over 1 leaves room for a plant whose limits are set above the
/// controller's.
pub const MEASURED_FORCE_PLAUSIBLE: f64 = 1.5;

/// A measured force beyond [`MEASURED_FORCE_PLAUSIBLE`] times its
/// actuator's limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplausibleForce {
    /// `thrust_measured` or `tau_q_measured`.
    pub name: &'static str,
    /// 0-based element.
    pub index: usize,
    pub value: f64,
    /// The plausible bound it is beyond [N or N m].
    pub limit: f64,
}

/// The first implausible measured force, thrusts first, with the limits
/// of `limits`; None when every element is plausible.
pub fn implausible_measured_force(
    f: &MeasuredForces,
    limits: &AllocationSettings,
) -> Option<ImplausibleForce> {
    let thrust_limit = MEASURED_FORCE_PLAUSIBLE * limits.thrust_max;
    if let Some(k) = f.thrust.iter().position(|x| x.abs() > thrust_limit) {
        return Some(ImplausibleForce {
            name: "thrust_measured",
            index: k,
            value: f.thrust[k],
            limit: thrust_limit,
        });
    }
    (0..f.tau_q.len())
        .map(|j| (j, MEASURED_FORCE_PLAUSIBLE * limits.tau_q_max[j]))
        .find(|&(j, limit)| f.tau_q[j].abs() > limit)
        .map(|(j, limit)| ImplausibleForce {
            name: "tau_q_measured",
            index: j,
            value: f.tau_q[j],
            limit,
        })
}

/// The measured forces the step may use, and why others were left out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConditionedForces {
    /// Connected and plausible measured forces (None with
    /// [`ForceSource::OwnOutput`]).
    pub measured: Option<MeasuredForces>,
    /// They looked unconnected ([`measured_forces_unconnected`]).
    pub unconnected: bool,
    /// The first implausible one ([`implausible_measured_force`]).
    pub implausible: Option<ImplausibleForce>,
}

/// The measured forces of a step, with unconnected and implausible ones
/// dropped: the step then goes on as with [`ForceSource::OwnOutput`].
pub fn condition_forces(
    source: ForceSource,
    measured: Option<&MeasuredForces>,
    sent: &[Vec15; 2],
    limits: &AllocationSettings,
) -> ConditionedForces {
    let measured = measured.filter(|_| source == ForceSource::Measured);
    let unconnected = measured.is_some_and(|f| measured_forces_unconnected(&f.stacked(), sent));
    let measured = measured.filter(|_| !unconnected);
    let implausible = measured.and_then(|f| implausible_measured_force(f, limits));
    ConditionedForces {
        measured: measured.filter(|_| implausible.is_none()).copied(),
        unconnected,
        implausible,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delay_is_read_from_which_output_the_measured_forces_echo() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let b = Vec15::from_fn(|i, _| 0.5 * i as f64);
        assert_eq!(detect_delay(&a, &[a, b]), Some(0));
        assert_eq!(detect_delay(&b, &[a, b]), Some(1));
        // Equal outputs (a steady command, or the start at zero): no evidence.
        assert_eq!(detect_delay(&a, &[a, a]), None);
        // Neither (thruster lag, a plant limit below the controller's): none.
        assert_eq!(detect_delay(&(a * 0.9), &[a, b]), None);
        // Last-bit changes by a master still match (relative 1e-9); a
        // relative 1e-7 (float32 rounding) does not.
        let near = a.map(|x| x * (1.0 + 1e-12));
        assert_eq!(detect_delay(&near, &[a, b]), Some(0));
        let coarse = a.map(|x| x * (1.0 + 1e-7));
        assert_eq!(detect_delay(&coarse, &[a, b]), None);
    }

    #[test]
    fn with_thruster_lag_the_delay_is_read_from_the_joint_torques() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let b = Vec15::from_fn(|i, _| 0.5 * i as f64);
        let joints = |o: &Vec15| -> Joints { o.fixed_rows::<8>(7).into_owned() };
        // The thrust lags (matches neither output), the joint torques echo.
        assert_eq!(detect_delay(&(a * 0.9), &[a, b]), None);
        assert_eq!(detect_delay_joints(&joints(&a), &[a, b]), Some(0));
        assert_eq!(detect_delay_joints(&joints(&b), &[a, b]), Some(1));
        assert_eq!(detect_delay_joints(&joints(&a), &[a, a]), None);
        assert_eq!(detect_delay_joints(&(joints(&a) * 0.9), &[a, b]), None);
        // At rest a lagging thrust can sit within the tolerance of an older
        // command and not of the last one: the whole vector then says 1 in a
        // Gauss-Seidel loop (the joint torques echo the last output); the
        // joint torques alone say 0.
        let mut last = a;
        last[0] += 1e-6;
        let mut measured = a;
        measured
            .fixed_rows_mut::<8>(7)
            .copy_from(&last.fixed_rows::<8>(7));
        assert_eq!(detect_delay(&measured, &[last, a]), Some(1));
        assert_eq!(detect_delay_joints(&joints(&measured), &[last, a]), None);
        last[10] += 1e-6;
        let mut measured = a;
        measured
            .fixed_rows_mut::<8>(7)
            .copy_from(&last.fixed_rows::<8>(7));
        assert_eq!(detect_delay(&measured, &[last, a]), None);
        assert_eq!(detect_delay_joints(&joints(&measured), &[last, a]), Some(0));
    }

    #[test]
    fn measured_forces_look_unconnected_only_when_all_zero_after_two_outputs() {
        let a = Vec15::from_fn(|i, _| i as f64 - 3.0);
        let z = Vec15::zeros();
        assert!(measured_forces_unconnected(&z, &[a, a]));
        // First steps: nothing or one output sent (a Jacobi plant applies 0).
        assert!(!measured_forces_unconnected(&z, &[z, z]));
        assert!(!measured_forces_unconnected(&z, &[a, z]));
        // Anything non-zero is a measurement, however small.
        let mut tiny = z;
        tiny[14] = 1e-300;
        assert!(!measured_forces_unconnected(&tiny, &[a, a]));
        assert!(!measured_forces_unconnected(&a, &[a, a]));
    }

    #[test]
    fn the_delay_mode_is_chosen_once_from_the_settings() {
        let fixed = ControllerSettings::default();
        assert_eq!(DelayMode::of(&fixed), DelayMode::Fixed(0));
        let detect = ControllerSettings {
            output_delay_steps: None,
            force_source: ForceSource::Measured,
            ..fixed.clone()
        };
        assert_eq!(
            DelayMode::of(&detect),
            DelayMode::Detect { joints_only: false }
        );
        let lag = ControllerSettings {
            thruster_time_constant: 0.1,
            ..detect
        };
        assert_eq!(DelayMode::of(&lag), DelayMode::Detect { joints_only: true });
    }
}
