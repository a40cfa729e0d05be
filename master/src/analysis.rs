//! What the report says about a run: the settling time, Table-3-style maximum
//! tracking errors before and after it beside the paper's, thruster forces
//! against the 50 N limit, and how far each degree of freedom moved.
//!
//! Tracking error of DOF i (eq. 7): xi_i - xi_d,i, with xi from the plant and
//! xi_d from the controller's reference output at the same communication
//! point. psi is continuous on both sides (no +-pi wrapping), so the plain
//! difference is the error.
//!
//! Settling criterion: t_s is the first recorded time from which the
//! end-effector stays within [`SETTLE_POSITION`] (1 mm) of its set-point
//! position and within [`SETTLE_ORIENTATION`] (1 mrad) of its set-point
//! orientation until the end of the run: the end-effector has arrived, to the
//! precision an intervention task asks of it. Position error |p_sp - p_ee|,
//! orientation error the angle of R_sp R_ee^T. An absolute threshold rather
//! than a fraction of the initial error keeps the split independent of how far
//! the set-point is; the README shows how Table 3 moves with the threshold.
//! The end-effector pose is the plant's output and the set-point the
//! controller's start value, changed where a timed change
//! (`--set-at T:controller.ee_setpoint_*`) changes it, from the step after
//! its communication point on; so the criterion does not depend on the
//! controller's own diagnostics. "Before settling" is t < t_s, "after
//! settling" t >= t_s.

use nalgebra::{Rotation3, Vector3};

use crate::cosim::RunOutcome;
use aiauv_system::{CONTROLLER, ParamValue};

/// The paper's Table 3, kept with the scenario's other paper data.
pub use aiauv_dynamics::scenario::{PaperRow, TABLE3};

/// The thrust limit of the real Eelume robot that the paper checks against [N].
pub const THRUST_LIMIT: f64 = 50.0;

/// Default settling threshold of the end-effector position error [m].
pub const SETTLE_POSITION: f64 = 1e-3;
/// Default settling threshold of the end-effector orientation error [rad].
pub const SETTLE_ORIENTATION: f64 = 1e-3;

/// The settling thresholds: (position [m], orientation [rad]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleCriterion {
    pub position: f64,
    pub orientation: f64,
}

impl Default for SettleCriterion {
    fn default() -> Self {
        SettleCriterion {
            position: SETTLE_POSITION,
            orientation: SETTLE_ORIENTATION,
        }
    }
}

#[derive(Clone, Debug)]
pub struct ErrorRow {
    pub paper: PaperRow,
    /// Maximum |xi_i - xi_d,i| for t < t_s (over the whole run if it never settled).
    pub before: f64,
    /// Maximum |xi_i - xi_d,i| for t >= t_s (None if it never settled).
    pub after: Option<f64>,
    /// Range (max - min) of xi_i and of xi_d,i over the run.
    pub range: f64,
    pub range_reference: f64,
}

impl ErrorRow {
    /// after / paper's after.
    pub fn ratio_after(&self) -> Option<f64> {
        self.after.map(|a| a / self.paper.after)
    }
}

#[derive(Clone, Debug)]
pub struct Settling {
    pub criterion: SettleCriterion,
    /// Initial end-effector position / orientation errors [m], [rad].
    pub initial_position: f64,
    pub initial_orientation: f64,
    pub final_position: f64,
    pub final_orientation: f64,
    /// None: the error did not stay within the band by the end.
    pub t_s: Option<f64>,
}

#[derive(Clone, Debug)]
pub struct ThrusterRow {
    pub max_commanded: f64,
    pub max_applied: Option<f64>,
}

#[derive(Clone, Debug)]
pub struct Analysis {
    pub settling: Option<Settling>,
    pub errors: Vec<ErrorRow>,
    pub thrusters: Vec<ThrusterRow>,
    /// End-effector errors per recorded row: (time, position, orientation).
    pub ee_error: Vec<(f64, f64, f64)>,
}

impl Analysis {
    pub fn max_thrust(&self) -> f64 {
        self.thrusters
            .iter()
            .map(|t| t.max_commanded.max(t.max_applied.unwrap_or(0.0)))
            .fold(0.0, f64::max)
    }

    /// The rows of `ee_error` with from <= t < to.
    fn ee_window(&self, from: f64, to: f64) -> &[(f64, f64, f64)] {
        let a = self.ee_error.partition_point(|e| e.0 < from);
        let b = self.ee_error.partition_point(|e| e.0 < to);
        &self.ee_error[a..b.max(a)]
    }

    /// Largest end-effector position and orientation errors [m], [rad] over
    /// the recorded rows with from <= t < to (a NaN counts as infinite);
    /// None when no row is there.
    pub fn ee_error_max(&self, from: f64, to: f64) -> Option<(f64, f64)> {
        let w = self.ee_window(from, to);
        let inf = |x: f64| if x.is_nan() { f64::INFINITY } else { x };
        (!w.is_empty()).then(|| {
            w.iter().fold((0.0f64, 0.0f64), |(p, a), e| {
                (p.max(inf(e.1)), a.max(inf(e.2)))
            })
        })
    }

    /// The settling time counted from `from` on: the first recorded time
    /// t >= from from which the end-effector stays within the band of the
    /// analysis until the end of the run (`from` itself if it never leaves
    /// it); None if it does not, or the run stopped early (`complete` false).
    pub fn settle_time_from(&self, from: f64, complete: bool) -> Option<f64> {
        let criterion = self.settling.as_ref()?.criterion;
        settle_time(self.ee_window(from, f64::INFINITY), criterion, complete)
    }
}

/// The first time of `ee_error` (time, position, orientation errors) from
/// which every error stays within `criterion` to the end (a NaN counts as
/// outside); None if the last sample is outside, or the run was cut short.
fn settle_time(
    ee_error: &[(f64, f64, f64)],
    criterion: SettleCriterion,
    complete: bool,
) -> Option<f64> {
    let (bp, ba) = (criterion.position, criterion.orientation);
    // Scan back from the end for the last sample outside the band.
    let outside = ee_error
        .iter()
        .rposition(|&(_, p, a)| !(p <= bp && a <= ba));
    match outside {
        None => ee_error.first().map(|e| e.0),
        Some(i) if i + 1 < ee_error.len() && complete => Some(ee_error[i + 1].0),
        _ => None,
    }
}

fn start_real(o: &RunOutcome, component: &str, name: &str) -> Option<f64> {
    o.start_values
        .get(component)?
        .iter()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| match v {
            ParamValue::Real(x) => Some(*x),
            ParamValue::Integer(i) => Some(*i as f64),
            ParamValue::Boolean(_) => None,
        })
}

fn rotation(e: [f64; 3]) -> Rotation3<f64> {
    // R = Rz(psi) Ry(theta) Rx(phi): nalgebra applies roll, then pitch, then yaw.
    Rotation3::from_euler_angles(e[0], e[1], e[2])
}

/// Computes the analysis with the settling thresholds `criterion`.
pub fn analyse(o: &RunOutcome, criterion: SettleCriterion) -> Result<Analysis, String> {
    let rows = o.rows();
    if rows == 0 {
        return Err("no samples were recorded".into());
    }
    let col = |name: &str| {
        o.column(name)
            .ok_or_else(|| format!("the run did not record {name}"))
    };
    let xi: Vec<usize> = (1..=14)
        .map(|i| col(&format!("xi[{i}]")))
        .collect::<Result<_, _>>()?;
    let xi_d: Vec<usize> = (1..=14)
        .map(|i| col(&format!("xi_d[{i}]")))
        .collect::<Result<_, _>>()?;
    let time = |r: usize| o.row(r)[0];

    // End-effector error from the plant's pose and the controller's set-point.
    let mut ee_error = Vec::with_capacity(rows);
    let sp_p: Option<Vec<f64>> = (1..=3)
        .map(|k| start_real(o, CONTROLLER, &format!("ee_setpoint_position[{k}]")))
        .collect();
    let sp_e: Option<Vec<f64>> = (1..=3)
        .map(|k| start_real(o, CONTROLLER, &format!("ee_setpoint_euler[{k}]")))
        .collect();
    let ee_p: Option<Vec<usize>> = (1..=3)
        .map(|k| o.column(&format!("ee_position[{k}]")))
        .collect();
    let ee_e: Option<Vec<usize>> = (1..=3)
        .map(|k| o.column(&format!("ee_euler[{k}]")))
        .collect();
    if let (Some(mut sp_p), Some(mut sp_e), Some(ee_p), Some(ee_e)) = (sp_p, sp_e, ee_p, ee_e) {
        // Timed changes of the set-point (`--set-at T:controller.ee_setpoint_*`)
        // in the order applied: each acts from the step after its
        // communication point, so the row at that point is the last without it.
        let mut changes: Vec<(f64, usize, f64)> = o
            .changes
            .iter()
            .filter(|c| c.set.component == CONTROLLER)
            .filter_map(|c| {
                let at = c.applied_at?;
                let value = match c.set.value {
                    ParamValue::Real(x) => x,
                    ParamValue::Integer(i) => i as f64,
                    ParamValue::Boolean(_) => return None,
                };
                (1..=3).find_map(|k| {
                    if c.set.variable == format!("ee_setpoint_position[{k}]") {
                        Some((at, k - 1, value))
                    } else if c.set.variable == format!("ee_setpoint_euler[{k}]") {
                        Some((at, k + 2, value))
                    } else {
                        None
                    }
                })
            })
            .collect();
        changes.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut next = 0;
        let mut p_sp = Vector3::new(sp_p[0], sp_p[1], sp_p[2]);
        let mut r_sp = rotation([sp_e[0], sp_e[1], sp_e[2]]);
        for r in 0..rows {
            let row = o.row(r);
            let mut changed = false;
            while next < changes.len() && changes[next].0 < row[0] {
                let (_, k, x) = changes[next];
                if k < 3 {
                    sp_p[k] = x;
                } else {
                    sp_e[k - 3] = x;
                }
                next += 1;
                changed = true;
            }
            if changed {
                p_sp = Vector3::new(sp_p[0], sp_p[1], sp_p[2]);
                r_sp = rotation([sp_e[0], sp_e[1], sp_e[2]]);
            }
            let p = Vector3::new(row[ee_p[0]], row[ee_p[1]], row[ee_p[2]]);
            let rot = rotation([row[ee_e[0]], row[ee_e[1]], row[ee_e[2]]]);
            ee_error.push((
                row[0],
                (p_sp - p).norm(),
                rotation_angle(&(r_sp * rot.inverse())),
            ));
        }
    }

    let settling = (!ee_error.is_empty()).then(|| {
        let (_, p0, a0) = ee_error[0];
        let (_, pf, af) = *ee_error.last().expect("non-empty");
        let t_s = settle_time(&ee_error, criterion, o.failure.is_none());
        Settling {
            criterion,
            initial_position: p0,
            initial_orientation: a0,
            final_position: pf,
            final_orientation: af,
            t_s,
        }
    });
    let t_s = settling.as_ref().and_then(|s| s.t_s);

    let mut errors = Vec::new();
    for (i, paper) in TABLE3.iter().enumerate() {
        let (mut before, mut after) = (0.0f64, None::<f64>);
        let (mut lo, mut hi, mut lo_d, mut hi_d) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for r in 0..rows {
            let row = o.row(r);
            let e = (row[xi[i]] - row[xi_d[i]]).abs();
            // NaN counts as an infinite error, never as a small one.
            let e = if e.is_nan() { f64::INFINITY } else { e };
            match t_s {
                Some(ts) if time(r) >= ts => after = Some(after.unwrap_or(0.0).max(e)),
                _ => before = before.max(e),
            }
            lo = lo.min(row[xi[i]]);
            hi = hi.max(row[xi[i]]);
            lo_d = lo_d.min(row[xi_d[i]]);
            hi_d = hi_d.max(row[xi_d[i]]);
        }
        errors.push(ErrorRow {
            paper: *paper,
            before,
            after,
            range: hi - lo,
            range_reference: hi_d - lo_d,
        });
    }

    let mut thrusters = Vec::new();
    for j in 1..=7 {
        let c = col(&format!("tau_thr[{j}]"))?;
        let a = o.column(&format!("thrust_applied[{j}]"));
        let mut max_c = 0.0f64;
        let mut max_a = a.map(|_| 0.0f64);
        for r in 0..rows {
            let row = o.row(r);
            max_c = max_c.max(if row[c].is_nan() {
                f64::INFINITY
            } else {
                row[c].abs()
            });
            if let (Some(a), Some(m)) = (a, max_a.as_mut()) {
                *m = m.max(if row[a].is_nan() {
                    f64::INFINITY
                } else {
                    row[a].abs()
                });
            }
        }
        thrusters.push(ThrusterRow {
            max_commanded: max_c,
            max_applied: max_a,
        });
    }
    Ok(Analysis {
        settling,
        errors,
        thrusters,
        ee_error,
    })
}

/// The angle of a rotation [rad], 0..pi. nalgebra's `angle()` is
/// acos((trace - 1) / 2), which is NaN when rounding puts the argument a few
/// ulps above 1 at (near) zero error; clamped here, so a settled end-effector
/// reads 1e-9 rad rather than NaN (found with a 0.5 m/s current).
fn rotation_angle(r: &nalgebra::Rotation3<f64>) -> f64 {
    ((r.matrix().trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix3, Rotation3, Vector3};

    use super::rotation_angle;

    /// Rounding can put the trace of a product of two equal rotations above 3:
    /// the angle is then 0, not NaN; elsewhere it is the rotation's angle.
    #[test]
    fn rotation_angle_is_finite_at_zero_error() {
        let r = Rotation3::from_matrix_unchecked(Matrix3::from_diagonal_element(1.0_f64 + 2e-16));
        assert!(
            r.angle().is_nan(),
            "nalgebra's acos of a trace just above 3"
        );
        assert_eq!(rotation_angle(&r), 0.0);
        let r = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3);
        assert!((rotation_angle(&r) - 0.3).abs() < 1e-15);
        let r = Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        assert!((rotation_angle(&r) - std::f64::consts::PI).abs() < 1e-7);
    }
}
