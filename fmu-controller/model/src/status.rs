//! Status logging: each degraded condition (damped inverse kinematics, damped
//! allocation, saturated thrusters) is logged once when it starts and once
//! when it ends, not every step; thrusters saturated for
//! [`SUSTAINED_SATURATION`] on end are logged once more, with the end
//! effector's error: the set-point may be out of the actuators' reach.

use crate::controller::ControllerOutput;
use fmi2_export::{Log, Severity};

/// Which degraded conditions have been reported, so each is logged once when
/// it starts and once when it ends, not every step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Reported {
    pub(crate) ik_damped: bool,
    pub(crate) alloc_damped: bool,
    pub(crate) saturated: bool,
    /// The measured forces are implausible (reported when they become so,
    /// and again when they are plausible again).
    pub(crate) measured_implausible: bool,
    /// Time [s] the thrusters have been saturated without a break (the
    /// sustained saturation is reported as it crosses
    /// [`SUSTAINED_SATURATION`], so once per stretch).
    pub(crate) saturated_for: f64,
}

/// Saturation lasting this long [s] is reported with the end-effector
/// error. Measured in the Rust loop: the longest stretch of a run that then
/// settled is 4.5 s (a combined 1 m / 0.4 rad offset with the real-robot
/// settings; 2.1 s with the paper's, single-axis offsets; 0.3 s in a
/// 0.5 m/s current), while the runs that never settle stay saturated for
/// 20-57 s. At twice the longest good one, it means the set-point or a
/// disturbance is beyond the actuators, not a move in progress.
pub(crate) const SUSTAINED_SATURATION: f64 = 10.0;

/// What [`Reported::report`] says about a step besides its output.
pub(crate) struct StepContext {
    /// Time at the end of the step [s] and its length.
    pub(crate) t_end: f64,
    pub(crate) h: f64,
    /// End-effector position [m] and orientation [rad] error norms.
    pub(crate) ee_error: (f64, f64),
    /// The levelling term is configured (ik_level_gain > 0).
    pub(crate) levelling: bool,
}

impl Reported {
    /// Logs the conditions of `out` that started or ended with it.
    pub(crate) fn report(&mut self, out: &ControllerOutput, step: &StepContext, log: &mut dyn Log) {
        self.report_ik(out, log);
        self.report_allocation(out, log);
        self.report_measured(out, step, log);
        self.report_saturation(out, log);
        self.report_sustained_saturation(out, step, log);
    }

    fn report_ik(&mut self, out: &ControllerOutput, log: &mut dyn Log) {
        let st = &out.reference_status;
        log_change(
            &mut self.ik_damped,
            st.damping > 0.0,
            log,
            format_args!(
                "inverse kinematics near a singular configuration (smallest eigenvalue of J W^-1 J^T = {:.3e}): \
                 damping mu^2 = {:.3e} applied, the end-effector reference is approximate",
                st.s2_min, st.damping
            ),
            "inverse kinematics regular again, damping off",
        );
    }

    fn report_allocation(&mut self, out: &ControllerOutput, log: &mut dyn Log) {
        let st = &out.allocation_status;
        log_change(
            &mut self.alloc_damped,
            st.damping > 0.0,
            log,
            format_args!(
                "thruster configuration near singular (smallest eigenvalue of T_base T_base^T = {:.3e}, e.g. a \
                 straight body cannot roll with its thrusters): damped allocation mu^2 = {:.3e}, the base wrench \
                 is realised approximately",
                st.s2_min, st.damping
            ),
            "thruster configuration regular again, damping off",
        );
    }

    fn report_measured(&mut self, out: &ControllerOutput, step: &StepContext, log: &mut dyn Log) {
        let implausible = out.measured_forces_implausible;
        if implausible.is_some() == self.measured_implausible {
            return;
        }
        match implausible {
            Some(f) => log.log(
                Severity::Warning,
                "logController",
                format_args!(
                    "t = {:.3} s: {}[{}] = {:e} is beyond {} ({} x its actuator's limit, which the plant \
                     never exceeds): the measured forces are taken as faulty and ignored until they are \
                     plausible again, the observer taking the controller's own output meanwhile",
                    step.t_end,
                    f.name,
                    f.index + 1,
                    f.value,
                    f.limit,
                    crate::controller::MEASURED_FORCE_PLAUSIBLE
                ),
            ),
            None => log.log(
                Severity::Info,
                "logController",
                format_args!(
                    "t = {:.3} s: the measured forces are plausible again and used",
                    step.t_end
                ),
            ),
        }
        self.measured_implausible = implausible.is_some();
    }

    fn report_saturation(&mut self, out: &ControllerOutput, log: &mut dyn Log) {
        log_change(
            &mut self.saturated,
            out.allocation_status.saturated,
            log,
            format_args!(
                "thrust demand beyond thrust_max: thrusters clamped and the rest redistributed"
            ),
            "thrusters back within their limits",
        );
    }

    fn report_sustained_saturation(
        &mut self,
        out: &ControllerOutput,
        step: &StepContext,
        log: &mut dyn Log,
    ) {
        let sat = out.allocation_status.saturated;
        let before = self.saturated_for;
        self.saturated_for = if sat { before + step.h } else { 0.0 };
        // (A microsecond of slack: the sum of 10 000 steps of 1 ms is not 10.0.)
        let at = SUSTAINED_SATURATION - 1e-6;
        if !(sat && before < at && self.saturated_for >= at) {
            return;
        }
        let (p, a) = step.ee_error;
        let hint = if step.levelling {
            ""
        } else {
            "; if the pose's own gravity and buoyancy moments are what the thrusters hold, ik_level_gain > 0 \
             (preset real-robot) lets the body take a shape they can hold"
        };
        log.log(
            Severity::Warning,
            "logController",
            format_args!(
                "t = {:.3} s: thrusters at their limits for {:.1} s without a break, the end effector {p:.3e} m \
                 and {a:.3e} rad from its set-point: the set-point, in this shape, or the disturbance may be \
                 beyond what the thrusters can hold{hint}",
                step.t_end, self.saturated_for
            ),
        );
    }
}

/// A condition that starts (`now` and not `*was`: `started` as a warning)
/// or ends (`ended` as info); nothing while it stays as it was.
fn log_change(
    was: &mut bool,
    now: bool,
    log: &mut dyn Log,
    started: std::fmt::Arguments<'_>,
    ended: &str,
) {
    if now == *was {
        return;
    }
    if now {
        log.log(Severity::Warning, "logController", started);
    } else {
        log.log(Severity::Info, "logController", format_args!("{ended}"));
    }
    *was = now;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Messages(Vec<(Severity, String)>);

    impl Log for Messages {
        fn log(&mut self, severity: Severity, _: &'static str, message: std::fmt::Arguments<'_>) {
            self.0.push((severity, message.to_string()));
        }
    }

    fn step(saturated: bool, k: usize, levelling: bool) -> (ControllerOutput, StepContext) {
        let mut out = ControllerOutput::zero();
        out.allocation_status.saturated = saturated;
        let ctx = StepContext {
            t_end: (k + 1) as f64 * 1e-3,
            h: 1e-3,
            ee_error: (0.12, 0.09),
            levelling,
        };
        (out, ctx)
    }

    #[test]
    fn sustained_saturation_is_reported_once_per_stretch() {
        for levelling in [false, true] {
            let mut r = Reported::default();
            let mut log = Messages::default();
            let sustained = |log: &Messages| {
                log.0
                    .iter()
                    .filter(|(s, m)| *s == Severity::Warning && m.contains("without a break"))
                    .count()
            };
            // 9.9 s saturated, a break, then 12 s: one report, 10 s into the second stretch.
            let plan = (0..9900)
                .map(|_| true)
                .chain([false])
                .chain((0..12_000).map(|_| true));
            for (k, sat) in plan.enumerate() {
                let (out, ctx) = step(sat, k, levelling);
                r.report(&out, &ctx, &mut log);
                if k == 9900 + 9998 {
                    assert_eq!(sustained(&log), 0, "reported before 10 s");
                }
            }
            assert_eq!(sustained(&log), 1, "{:?}", log.0);
            let m = &log
                .0
                .iter()
                .find(|(_, m)| m.contains("without a break"))
                .unwrap()
                .1;
            assert!(m.contains("1.200e-1 m and 9.000e-2 rad"), "{m}");
            assert_eq!(m.contains("ik_level_gain > 0"), !levelling, "{m}");
            // A break resets it; the next stretch is reported again.
            for k in 0..10_001 {
                let (out, ctx) = step(k > 0, k, levelling);
                r.report(&out, &ctx, &mut log);
            }
            assert_eq!(sustained(&log), 2);
        }
    }
}
