//! Status logging: each degraded condition (damped inverse kinematics, damped
//! allocation, saturated thrusters) is logged once when it starts and once
//! when it ends, not every step.

use crate::controller::ControllerOutput;
use fmi2_export::{Log, Severity};

/// Which degraded conditions have been reported, so each is logged once when
/// it starts and once when it ends, not every step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Reported {
    pub(crate) ik_damped: bool,
    pub(crate) alloc_damped: bool,
    pub(crate) saturated: bool,
}

impl Reported {
    /// Logs the conditions of `out` that started or ended with it.
    pub(crate) fn report(&mut self, out: &ControllerOutput, log: &mut dyn Log) {
        let ik = out.reference_status.damping > 0.0;
        if ik != self.ik_damped {
            if ik {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!(
                        "inverse kinematics near a singular configuration (smallest eigenvalue of J W^-1 J^T = {:.3e}): \
                         damping mu^2 = {:.3e} applied, the end-effector reference is approximate",
                        out.reference_status.s2_min, out.reference_status.damping
                    ),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("inverse kinematics regular again, damping off"),
                );
            }
            self.ik_damped = ik;
        }
        let al = out.allocation_status.damping > 0.0;
        if al != self.alloc_damped {
            if al {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!(
                        "thruster configuration near singular (smallest eigenvalue of T_base T_base^T = {:.3e}, e.g. a \
                         straight body cannot roll with its thrusters): damped allocation mu^2 = {:.3e}, the base wrench \
                         is realised approximately",
                        out.allocation_status.s2_min, out.allocation_status.damping
                    ),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("thruster configuration regular again, damping off"),
                );
            }
            self.alloc_damped = al;
        }
        let sat = out.allocation_status.saturated;
        if sat != self.saturated {
            if sat {
                log.log(
                    Severity::Warning,
                    "logController",
                    format_args!("thrust demand beyond thrust_max: thrusters clamped and the rest redistributed"),
                );
            } else {
                log.log(
                    Severity::Info,
                    "logController",
                    format_args!("thrusters back within their limits"),
                );
            }
            self.saturated = sat;
        }
    }
}
