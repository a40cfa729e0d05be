//! What the report says about a run: the settling time, Table-3-style maximum
//! tracking errors before and after it beside the paper's, thruster forces
//! against the 50 N limit, and how far each degree of freedom moved.
//!
//! Tracking error of DOF i (eq. 7): xi_i - xi_d,i, with xi from the plant and
//! xi_d from the controller's reference output at the same communication
//! point. psi is continuous on both sides (no +-pi wrapping), so the plain
//! difference is the error.
//!
//! Settling criterion ([`aiauv_dynamics::verdict`], the same in every test
//! tier): t_s is the first recorded time from which the
//! end-effector stays within [`SETTLE_POSITION`] (1 mm) of its set-point
//! position and within [`SETTLE_ORIENTATION`] (1 mrad) of its set-point
//! orientation until the end of the run, which must be at least
//! [`SETTLE_DWELL`] (5 s) later: the end-effector has arrived and held, to the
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
//!
//! Saturation: the rows on which a command the controller gave reached its
//! limit (|tau_thr_j| >= the controller's `thrust_max`, |tau_q_i| >=
//! `tau_q_max[i]`): the allocation clips to exactly the limit, so this counts
//! the steps it clipped, before any clamp of the plant.
//!
//! Computed as the run goes ([`OnlineAnalysis`], a [`crate::cosim::Observer`]):
//! t_s is the time of the last entry into the band, the after-settling
//! maxima are running maxima restarted at every exit from it, everything
//! else a running maximum, minimum or sum; so the memory does not grow with
//! the run's length. [`analyse`] replays a recorded outcome through it.

use std::collections::{HashMap, VecDeque};

use nalgebra::{Rotation3, Vector3};

use crate::cosim::{Observer, RunOutcome, RunStart, replay};
use crate::schedule::AppliedChange;
use aiauv_system::{CONTROLLER, ParamValue};

/// The paper's Table 3, kept with the scenario's other paper data.
pub use aiauv_dynamics::scenario::{PaperRow, TABLE3};

/// The thrust limit of the real Eelume robot that the paper checks against [N].
pub const THRUST_LIMIT: f64 = 50.0;

/// The settling band and dwell, and the after-settling split: one
/// definition for every tier ([`aiauv_dynamics::verdict`]).
pub use aiauv_dynamics::verdict::{SETTLE_DWELL, SETTLE_ORIENTATION, SETTLE_POSITION};
use aiauv_dynamics::verdict::{SettleTrack, VerdictTrack};

/// The settling thresholds (position [m], orientation [rad]) and the least
/// time in the band to the end of the run [s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleCriterion {
    pub position: f64,
    pub orientation: f64,
    pub dwell: f64,
}

impl Default for SettleCriterion {
    fn default() -> Self {
        SettleCriterion {
            position: SETTLE_POSITION,
            orientation: SETTLE_ORIENTATION,
            dwell: SETTLE_DWELL,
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

/// The end-effector around the last timed change (`--set-at`), applied at
/// the communication point `at`.
#[derive(Clone, Debug)]
pub struct AroundChange {
    pub at: f64,
    /// Largest errors (position [m], orientation [rad]) over the rows with
    /// at - [`LAST_WINDOW`] <= t <= at (the row at `at` is the last without
    /// the change); None without end-effector errors.
    pub before: Option<(f64, f64)>,
    /// Largest errors over the rows with t >= at.
    pub after: Option<(f64, f64)>,
    /// The settling time counted from `at`: the first recorded time t >= at
    /// from which the end-effector stays within the band to the end (`at`
    /// itself if it never leaves it); None if it does not, or the run stopped
    /// early.
    pub t_s: Option<f64>,
}

#[derive(Clone, Debug)]
pub struct Analysis {
    pub settling: Option<Settling>,
    pub errors: Vec<ErrorRow>,
    pub thrusters: Vec<ThrusterRow>,
    /// Largest end-effector errors over the run (position, orientation; a
    /// NaN counts as infinite); None when they are not known.
    pub ee_max: Option<(f64, f64)>,
    /// Around the last timed change, if every change was applied (None
    /// without changes, or when the last one was never reached).
    pub last_change: Option<AroundChange>,
    /// Rows with a command at its limit.
    pub saturation: Saturation,
}

/// The rows on which a command was at its limit ([`aiauv_dynamics::verdict::Verdict`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saturation {
    /// Rows with a thrust or joint-torque command at its limit, and their
    /// time at the recording's step [s].
    pub steps: u64,
    pub seconds: f64,
    /// Time of the last such row [s].
    pub last: Option<f64>,
    /// Such rows from t_s on (0 when not settled).
    pub after_settling: u64,
    /// The thrust limit counted against [N] (the controller's `thrust_max`).
    pub thrust_max: f64,
}

impl Analysis {
    pub fn max_thrust(&self) -> f64 {
        self.thrusters
            .iter()
            .map(|t| t.max_commanded.max(t.max_applied.unwrap_or(0.0)))
            .fold(0.0, f64::max)
    }
}

/// Length of the window before a change, and at the end of the run for the
/// case's "last 5 s" metrics [s].
pub const LAST_WINDOW: f64 = 5.0;

/// |x| with NaN as infinity: a NaN is never a small value.
pub(crate) fn abs_or_inf(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x.abs() }
}

/// The running maxima of (position, orientation) errors, folded from (0, 0).
fn fold_max(m: Option<(f64, f64)>, p: f64, a: f64) -> Option<(f64, f64)> {
    let inf = |x: f64| if x.is_nan() { f64::INFINITY } else { x };
    let (mp, ma) = m.unwrap_or((0.0, 0.0));
    Some((mp.max(inf(p)), ma.max(inf(a))))
}

/// Start value `name` of `component` as a number.
fn start_real(
    start_values: &HashMap<String, Vec<(String, ParamValue)>>,
    component: &str,
    name: &str,
) -> Option<f64> {
    start_values
        .get(component)?
        .iter()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| number(*v))
}

fn number(v: ParamValue) -> Option<f64> {
    match v {
        ParamValue::Real(x) => Some(x),
        ParamValue::Integer(i) => Some(i as f64),
        ParamValue::Boolean(_) => None,
    }
}

/// Indices of the columns `name[1..=n]`, None if one is missing.
pub(crate) fn columns_of(columns: &[String], name: &str, n: usize) -> Option<Vec<usize>> {
    (1..=n)
        .map(|k| {
            let c = format!("{name}[{k}]");
            columns.iter().position(|x| *x == c)
        })
        .collect()
}

/// The end-effector's errors to the controller's set-point, row by row: the
/// set-point is the start value, changed by a timed change from the step
/// after its communication point on (the row at that point is the last
/// without it).
struct EeError {
    /// Columns of ee_position[1..3], ee_euler[1..3].
    pose: Vec<usize>,
    /// Set-point position, then Euler angles.
    sp: [f64; 6],
    p_sp: Vector3<f64>,
    r_sp: Rotation3<f64>,
    /// Changes applied, not yet acting: (communication point, index in sp, value).
    pending: VecDeque<(f64, usize, f64)>,
}

impl EeError {
    fn new(run: &RunStart<'_>) -> Option<EeError> {
        let name = |k: usize| setpoint_name(k);
        let sp: Vec<f64> = (0..6)
            .map(|k| start_real(run.start_values, CONTROLLER, &name(k)))
            .collect::<Option<_>>()?;
        let mut pose = columns_of(run.columns, "ee_position", 3)?;
        pose.extend(columns_of(run.columns, "ee_euler", 3)?);
        let sp: [f64; 6] = sp.try_into().ok()?;
        Some(EeError {
            pose,
            p_sp: Vector3::new(sp[0], sp[1], sp[2]),
            r_sp: rotation([sp[3], sp[4], sp[5]]),
            sp,
            pending: VecDeque::new(),
        })
    }

    fn change(&mut self, c: &AppliedChange) {
        if c.set.component != CONTROLLER {
            return;
        }
        let (Some(at), Some(value)) = (c.applied_at, number(c.set.value)) else {
            return;
        };
        if let Some(k) = (0..6).find(|&k| c.set.variable == setpoint_name(k)) {
            self.pending.push_back((at, k, value));
        }
    }

    /// (position error [m], orientation error [rad]) of one row.
    fn error(&mut self, row: &[f64]) -> (f64, f64) {
        let mut changed = false;
        while let Some(&(at, k, x)) = self.pending.front()
            && at < row[0]
        {
            self.sp[k] = x;
            self.pending.pop_front();
            changed = true;
        }
        if changed {
            let sp = &self.sp;
            self.p_sp = Vector3::new(sp[0], sp[1], sp[2]);
            self.r_sp = rotation([sp[3], sp[4], sp[5]]);
        }
        let c = &self.pose;
        let p = Vector3::new(row[c[0]], row[c[1]], row[c[2]]);
        let rot = rotation([row[c[3]], row[c[4]], row[c[5]]]);
        (
            (self.p_sp - p).norm(),
            rotation_angle(&(self.r_sp * rot.inverse())),
        )
    }
}

/// `ee_setpoint_position[1..3]` for k = 0..3, `ee_setpoint_euler[1..3]` for 3..6.
fn setpoint_name(k: usize) -> String {
    if k < 3 {
        format!("ee_setpoint_position[{}]", k + 1)
    } else {
        format!("ee_setpoint_euler[{}]", k - 2)
    }
}

/// One DOF of Table 3: the largest error before the current candidate for
/// t_s (`before`) and since it (`segment`, restarted at every exit from the
/// band), and the ranges of xi and xi_d.
#[derive(Clone, Copy, Debug)]
struct DofTrack {
    before: f64,
    segment: f64,
    lo: f64,
    hi: f64,
    lo_d: f64,
    hi_d: f64,
}

impl DofTrack {
    const START: DofTrack = DofTrack {
        before: 0.0,
        segment: 0.0,
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
        lo_d: f64::INFINITY,
        hi_d: f64::NEG_INFINITY,
    };

    fn push(&mut self, x: f64, x_d: f64, inside: bool) {
        let e = abs_or_inf(x - x_d);
        if inside {
            self.segment = self.segment.max(e);
        } else {
            self.before = self.before.max(self.segment).max(e);
            self.segment = 0.0;
        }
        self.lo = self.lo.min(x);
        self.hi = self.hi.max(x);
        self.lo_d = self.lo_d.min(x_d);
        self.hi_d = self.hi_d.max(x_d);
    }

    fn row(&self, paper: PaperRow, settled: bool) -> ErrorRow {
        let (before, after) = if settled {
            (self.before, Some(self.segment))
        } else {
            (self.before.max(self.segment), None)
        };
        ErrorRow {
            paper,
            before,
            after,
            range: self.hi - self.lo,
            range_reference: self.hi_d - self.lo_d,
        }
    }
}

/// The columns the analysis needs.
struct Cols {
    xi: Vec<usize>,
    xi_d: Vec<usize>,
    thr: Vec<usize>,
    applied: Option<Vec<usize>>,
    tau_q: Option<Vec<usize>>,
}

impl Cols {
    fn of(columns: &[String]) -> Result<Cols, String> {
        let need = |name: &str, n: usize| {
            columns_of(columns, name, n).ok_or_else(|| {
                let k = (1..=n)
                    .find(|k| !columns.contains(&format!("{name}[{k}]")))
                    .unwrap_or(1);
                format!("the run did not record {name}[{k}]")
            })
        };
        Ok(Cols {
            xi: need("xi", 14)?,
            xi_d: need("xi_d", 14)?,
            thr: need("tau_thr", 7)?,
            applied: columns_of(columns, "thrust_applied", 7),
            tau_q: columns_of(columns, "tau_q", 8),
        })
    }
}

/// The end-effector from the last timed change on.
#[derive(Clone, Debug)]
struct ChangeTrack {
    at: f64,
    before: Option<(f64, f64)>,
    after: Option<(f64, f64)>,
    settle: SettleTrack,
}

/// The analysis computed as the run goes, in memory bounded by the
/// [`LAST_WINDOW`] of end-effector errors kept when timed changes are due
/// (none otherwise), whatever the run's length.
pub struct OnlineAnalysis {
    criterion: SettleCriterion,
    cols: Result<Cols, String>,
    ee: Option<EeError>,
    rows: u64,
    dofs: [DofTrack; 14],
    thrusters: Vec<(f64, Option<f64>)>,
    /// First and last end-effector errors, and the run's largest.
    first_ee: Option<(f64, f64)>,
    last_ee: Option<(f64, f64, f64)>,
    ee_max: Option<(f64, f64)>,
    /// The end-effector errors (t, position, orientation) of the last
    /// [`LAST_WINDOW`], kept when timed changes are due.
    recent: Option<VecDeque<(f64, f64, f64)>>,
    change: Option<ChangeTrack>,
    planned: usize,
    applied: usize,
    /// Settling and saturation, row by row (the verdict of every tier).
    verdict: VerdictTrack,
    /// The controller's limits: thrust [N], joint torques [N m].
    thrust_max: f64,
    tau_q_max: [f64; 8],
    step: f64,
}

impl OnlineAnalysis {
    pub fn new(criterion: SettleCriterion) -> OnlineAnalysis {
        OnlineAnalysis {
            criterion,
            cols: Err("the run did not start".into()),
            ee: None,
            rows: 0,
            dofs: [DofTrack::START; 14],
            thrusters: Vec::new(),
            first_ee: None,
            last_ee: None,
            ee_max: None,
            recent: None,
            change: None,
            planned: 0,
            applied: 0,
            verdict: VerdictTrack::default(),
            thrust_max: THRUST_LIMIT,
            tau_q_max: [aiauv_dynamics::TAU_Q_MAX_DEFAULT; 8],
            step: 0.0,
        }
    }

    fn inside(&self, p: f64, a: f64) -> bool {
        p <= self.criterion.position && a <= self.criterion.orientation
    }

    /// Tracks one row's end-effector errors; returns whether they are in the band.
    fn push_ee(&mut self, t: f64, p: f64, a: f64) -> bool {
        let inside = self.inside(p, a);
        self.first_ee.get_or_insert((p, a));
        self.last_ee = Some((t, p, a));
        self.ee_max = fold_max(self.ee_max, p, a);
        if let Some(c) = self.change.as_mut() {
            c.after = fold_max(c.after, p, a);
            c.settle.push(t, inside);
        }
        if let Some(r) = self.recent.as_mut() {
            while r.front().is_some_and(|e| e.0 < t - LAST_WINDOW) {
                r.pop_front();
            }
            r.push_back((t, p, a));
        }
        inside
    }

    /// The analysis at the end of the run; `complete` false when the run
    /// stopped early (then it has not settled unless it never left the band).
    pub fn finish(&self, complete: bool) -> Result<Analysis, String> {
        if self.rows == 0 {
            return Err("no samples were recorded".into());
        }
        self.cols.as_ref().map_err(Clone::clone)?;
        let verdict = self.verdict.finish_with(complete, self.criterion.dwell);
        let settling = self
            .first_ee
            .zip(self.last_ee)
            .map(|((p0, a0), (_, pf, af))| Settling {
                criterion: self.criterion,
                initial_position: p0,
                initial_orientation: a0,
                final_position: pf,
                final_orientation: af,
                t_s: verdict.t_s,
            });
        let settled = settling.as_ref().is_some_and(|s| s.t_s.is_some());
        let saturation = Saturation {
            steps: verdict.saturated_steps,
            seconds: verdict.saturated_time(self.step),
            last: verdict.last_saturated,
            // Without the end-effector's columns every row counts as in the
            // band for the verdict, but nothing has settled.
            after_settling: if settled {
                verdict.saturated_after_settling
            } else {
                0
            },
            thrust_max: self.thrust_max,
        };
        let errors = TABLE3
            .iter()
            .zip(&self.dofs)
            .map(|(paper, d)| d.row(*paper, settled))
            .collect();
        let thrusters = self
            .thrusters
            .iter()
            .map(|&(c, a)| ThrusterRow {
                max_commanded: c,
                max_applied: a,
            })
            .collect();
        let last_change = self
            .change
            .as_ref()
            .filter(|_| self.applied == self.planned);
        Ok(Analysis {
            settling,
            errors,
            thrusters,
            ee_max: self.ee_max,
            last_change: last_change.map(|c| AroundChange {
                at: c.at,
                before: c.before,
                after: c.after,
                t_s: c.settle.t_s(complete, self.criterion.dwell),
            }),
            saturation,
        })
    }
}

impl Observer for OnlineAnalysis {
    fn start(&mut self, run: &RunStart<'_>) {
        self.cols = Cols::of(run.columns);
        self.ee = EeError::new(run);
        self.planned = run.changes.len();
        self.recent = (self.planned > 0 && self.ee.is_some()).then(VecDeque::new);
        let applied = self.cols.as_ref().ok().map(|c| c.applied.is_some());
        self.thrusters = vec![(0.0, applied.unwrap_or(false).then_some(0.0)); 7];
        let limit = |name: &str| start_real(run.start_values, CONTROLLER, name);
        self.thrust_max = limit("thrust_max").unwrap_or(THRUST_LIMIT);
        for (k, m) in self.tau_q_max.iter_mut().enumerate() {
            *m = limit(&format!("tau_q_max[{}]", k + 1)).unwrap_or(*m);
        }
        self.step = run.step;
    }

    fn change(&mut self, c: &AppliedChange) {
        if let Some(ee) = self.ee.as_mut() {
            ee.change(c);
        }
        self.applied += 1;
        let Some(at) = c.applied_at else { return };
        // The row at the change's point is the last without it, and the
        // first of the rows from it on.
        let mut track = ChangeTrack {
            at,
            before: None,
            after: None,
            settle: SettleTrack::default(),
        };
        if let Some((t, p, a)) = self.last_ee {
            track.before = self.recent.as_ref().and_then(|r| {
                r.iter()
                    .filter(|e| e.0 >= at - LAST_WINDOW)
                    .fold(None, |m, e| fold_max(m, e.1, e.2))
            });
            track.after = fold_max(None, p, a);
            track.settle.push(t, self.inside(p, a));
        }
        self.change = Some(track);
    }

    fn row(&mut self, row: &[f64]) {
        self.rows += 1;
        if self.cols.is_err() {
            return;
        }
        let ee = self.ee.as_mut().map(|e| e.error(row));
        let inside = ee.is_none_or(|(p, a)| self.push_ee(row[0], p, a));
        let Ok(cols) = &self.cols else { return };
        for (i, d) in self.dofs.iter_mut().enumerate() {
            d.push(row[cols.xi[i]], row[cols.xi_d[i]], inside);
        }
        for (j, (c, a)) in self.thrusters.iter_mut().enumerate() {
            *c = c.max(abs_or_inf(row[cols.thr[j]]));
            if let (Some(m), Some(cols)) = (a.as_mut(), cols.applied.as_ref()) {
                *m = m.max(abs_or_inf(row[cols[j]]));
            }
        }
        // At the limit, or beyond it: a NaN command (infinite here) counts.
        let thrust = cols
            .thr
            .iter()
            .any(|&c| abs_or_inf(row[c]) >= self.thrust_max);
        let joints = cols.tau_q.as_ref().is_some_and(|tq| {
            (tq.iter().zip(&self.tau_q_max)).any(|(&c, &m)| abs_or_inf(row[c]) >= m)
        });
        self.verdict.push(row[0], inside, thrust || joints);
    }
}

/// Computes the analysis of a recorded outcome with the settling thresholds
/// `criterion` (the same numbers as [`OnlineAnalysis`] during the run).
pub fn analyse(o: &RunOutcome, criterion: SettleCriterion) -> Result<Analysis, String> {
    let mut a = OnlineAnalysis::new(criterion);
    replay(o, &mut a);
    a.finish(o.failure.is_none())
}

/// The end-effector errors of a recorded outcome, row by row: (time,
/// position [m], orientation [rad]); empty without the pose or the set-point.
pub fn ee_errors(o: &RunOutcome) -> Vec<(f64, f64, f64)> {
    struct Collect(Option<EeError>, Vec<(f64, f64, f64)>);
    impl Observer for Collect {
        fn start(&mut self, run: &RunStart<'_>) {
            self.0 = EeError::new(run);
        }
        fn change(&mut self, c: &AppliedChange) {
            if let Some(e) = self.0.as_mut() {
                e.change(c);
            }
        }
        fn row(&mut self, row: &[f64]) {
            if let Some(e) = self.0.as_mut() {
                let (p, a) = e.error(row);
                self.1.push((row[0], p, a));
            }
        }
    }
    let mut c = Collect(None, Vec::new());
    replay(o, &mut c);
    c.1
}

fn rotation(e: [f64; 3]) -> Rotation3<f64> {
    // R = Rz(psi) Ry(theta) Rx(phi): nalgebra applies roll, then pitch, then yaw.
    Rotation3::from_euler_angles(e[0], e[1], e[2])
}

/// Largest end-effector errors (position, orientation) over the rows of
/// `ee` ([`ee_errors`]) with from <= t < to (a NaN counts as infinite);
/// None when no row is there.
pub fn ee_error_max(ee: &[(f64, f64, f64)], from: f64, to: f64) -> Option<(f64, f64)> {
    ee.iter()
        .filter(|e| e.0 >= from && e.0 < to)
        .fold(None, |m, e| fold_max(m, e.1, e.2))
}

/// The settling time counted from `from` over the rows of `ee`: the first
/// time t >= from from which the errors stay within `criterion` to the end
/// (`from`'s row if they never leave it); None if they do not, or the run
/// stopped early (`complete` false).
pub fn settle_time_from(
    ee: &[(f64, f64, f64)],
    from: f64,
    criterion: SettleCriterion,
    complete: bool,
) -> Option<f64> {
    let mut s = SettleTrack::default();
    for &(t, p, a) in ee.iter().filter(|e| e.0 >= from) {
        s.push(t, p <= criterion.position && a <= criterion.orientation);
    }
    s.t_s(complete, criterion.dwell)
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
