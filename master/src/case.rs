//! One closed-loop case as numbers: `aiauv-master case` runs the system with
//! no CSV and no figures and prints these metrics as one JSON object (the
//! robustness-study runner in `study/` runs one such process per case).
//!
//! Computed as the run goes ([`CaseStats`] and the online analysis), so a
//! case's memory does not grow with its length. Everything but the wall
//! times is a function of the recorded doubles, so
//! the same case gives the same JSON text run to run, bit for bit (floats in
//! Rust's shortest round-trip form; a non-finite value is `null`).
//!
//! Built on [`crate::analysis`]: t_s, the Table-3 maxima and the final
//! end-effector errors are the report's own numbers. Added here, over every
//! recorded row (one after initialisation and one per communication step):
//! - RMS of xi_i - xi_d,i per DOF over the run;
//! - the largest |tau_q| the controller commanded;
//! - thrust total variation: sum over the 7 commanded thrusts `tau_thr` and the
//!   steps of |F(t_k+1) - F(t_k)|, divided by the span [N/s], over the run and
//!   over the last 5 s (chattering shows as a large value at rest);
//! - thrust peak-to-peak over the last 5 s: the largest max - min of one
//!   commanded thrust;
//! - a thruster energy proxy: the integral of sum_j |F_j| dt of the applied
//!   thrust `thrust_applied` (the commanded one when the plant's is not
//!   recorded), each row's force held over the step before it [N s];
//! - the largest end-effector position and orientation errors over the run
//!   (the same errors the settling criterion uses);
//! - the timed changes (`--set-at`) as run, with the communication point each
//!   was applied at, and around the last one (at t_c): the largest
//!   end-effector errors over the 5 s up to t_c and from t_c on, and
//!   `t_s_after_last_change`, the first time >= t_c from which the
//!   end-effector stays within the settling band to the end.

use std::collections::VecDeque;
use std::fmt::Write as _;

pub use crate::analysis::LAST_WINDOW;
use crate::analysis::{Analysis, Settling, TABLE3, abs_or_inf, columns_of};
use crate::cosim::{Observer, RunOutcome, RunStart};
use crate::error::MasterError;

/// Wall-clock times of a case [s] (the only numbers that vary run to run).
#[derive(Clone, Copy, Debug, Default)]
pub struct CaseWall {
    /// The whole case: loading, initialisation, stepping, analysis.
    pub total: f64,
}

/// A minimal JSON object writer (keys in the order written).
struct Json {
    s: String,
    first: bool,
}

impl Json {
    fn new() -> Json {
        Json {
            s: "{".into(),
            first: true,
        }
    }
    fn key(&mut self, k: &str) {
        if !self.first {
            self.s.push(',');
        }
        self.first = false;
        let _ = write!(self.s, "\n  {}: ", string(k));
    }
    fn raw(&mut self, k: &str, v: &str) {
        self.key(k);
        self.s.push_str(v);
    }
    fn num(&mut self, k: &str, x: Option<f64>) {
        self.raw(k, &number(x));
    }
    fn per_dof(&mut self, k: &str, values: impl Iterator<Item = Option<f64>>) {
        let body: Vec<String> = TABLE3
            .iter()
            .zip(values)
            .map(|(row, v)| format!("{}: {}", string(row.name), number(v)))
            .collect();
        self.raw(k, &format!("{{{}}}", body.join(", ")));
    }
    /// `max_ee_position_error<suffix>` and `max_ee_orientation_error<suffix>`
    /// from (position, orientation).
    fn ee_max(&mut self, suffix: &str, errors: Option<(f64, f64)>) {
        self.num(
            &format!("max_ee_position_error{suffix}"),
            errors.map(|e| e.0),
        );
        self.num(
            &format!("max_ee_orientation_error{suffix}"),
            errors.map(|e| e.1),
        );
    }
    fn finish(mut self) -> String {
        self.s.push_str("\n}\n");
        self.s
    }
}

fn number(x: Option<f64>) -> String {
    match x {
        Some(x) if x.is_finite() => format!("{x:?}"),
        _ => "null".into(),
    }
}

/// A number of the settling analysis, by its key in the JSON.
type SettlingField = fn(&Settling) -> f64;

/// A JSON string literal of `s`.
pub(crate) fn string(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 2);
    o.push('"');
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            '\t' => o.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

fn array(values: &[f64]) -> String {
    let v: Vec<String> = values.iter().map(|x| number(Some(*x))).collect();
    format!("[{}]", v.join(", "))
}

/// The commanded thrusts of one row: (time, tau_thr[1..7]).
type ThrustRow = (f64, [f64; 7]);

/// The case's own metrics, computed as the run goes: sums and maxima, and
/// the commanded thrusts of the last [`LAST_WINDOW`] (a ring buffer), so the
/// memory does not grow with the run's length.
#[derive(Debug, Default)]
pub struct CaseStats {
    step: f64,
    xi: Option<(Vec<usize>, Vec<usize>)>,
    tau_q: Option<Vec<usize>>,
    thr: Option<Vec<usize>>,
    /// `thrust_applied`, else the commanded thrust.
    applied: Vec<usize>,
    rows: u64,
    squares: [f64; 14],
    max_tau_q: f64,
    first: Option<f64>,
    prev: Option<ThrustRow>,
    tv: f64,
    energy: f64,
    recent: VecDeque<ThrustRow>,
}

/// The case's metrics at the end of the run.
#[derive(Clone, Debug, Default)]
pub struct CaseMetrics {
    /// RMS of xi_i - xi_d,i per DOF over every recorded row.
    pub rms: Vec<Option<f64>>,
    pub max_joint_torque: Option<f64>,
    pub thrust_tv_run: Option<f64>,
    pub thrust_tv_last: Option<f64>,
    pub thrust_p2p_last: Option<f64>,
    pub thrust_energy: Option<f64>,
}

impl CaseStats {
    pub fn new() -> CaseStats {
        CaseStats::default()
    }

    /// The metrics of the rows seen.
    pub fn finish(&self) -> CaseMetrics {
        let rms = match &self.xi {
            Some(_) if self.rows > 0 => self
                .squares
                .iter()
                .map(|s| Some((s / self.rows as f64).sqrt()))
                .collect(),
            _ => vec![None; 14],
        };
        let mut m = CaseMetrics {
            rms,
            max_joint_torque: self.tau_q.as_ref().map(|_| self.max_tau_q),
            ..CaseMetrics::default()
        };
        if let (Some(_), Some(first), Some((t_end, _))) = (&self.thr, self.first, self.prev)
            && self.rows > 1
        {
            m.thrust_tv_run = Some(self.tv / (t_end - first));
            let from = t_end - LAST_WINDOW - 1e-9 * self.step;
            let start = self.recent.iter().position(|r| r.0 >= from).unwrap_or(0);
            (m.thrust_tv_last, m.thrust_p2p_last) = thrust_window(self.recent.range(start..));
            m.thrust_energy = Some(self.energy);
        }
        m
    }
}

/// The thrust metrics over `rows`: (total variation per second, largest
/// peak-to-peak of one thruster); None for fewer than two rows.
fn thrust_window<'a>(
    rows: impl ExactSizeIterator<Item = &'a ThrustRow> + Clone,
) -> (Option<f64>, Option<f64>) {
    if rows.len() < 2 {
        return (None, None);
    }
    let (mut tv, mut prev) = (0.0, None::<&ThrustRow>);
    let (mut lo, mut hi) = ([f64::INFINITY; 7], [f64::NEG_INFINITY; 7]);
    let (mut first, mut last) = (0.0, 0.0);
    for r in rows {
        match prev {
            Some(p) => tv += variation(&p.1, &r.1),
            None => first = r.0,
        }
        for c in 0..7 {
            lo[c] = lo[c].min(r.1[c]);
            hi[c] = hi[c].max(r.1[c]);
        }
        (last, prev) = (r.0, Some(r));
    }
    let p2p = (0..7).fold(0.0f64, |m, c| m.max(hi[c] - lo[c]));
    (Some(tv / (last - first)), Some(p2p))
}

/// sum_j |F_j(b) - F_j(a)| (a NaN as infinity).
fn variation(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    (0..7).map(|c| abs_or_inf(b[c] - a[c])).sum::<f64>()
}

impl Observer for CaseStats {
    fn start(&mut self, run: &RunStart<'_>) {
        let cols = |name: &str, n: usize| columns_of(run.columns, name, n);
        self.step = run.step;
        self.xi = cols("xi", 14).zip(cols("xi_d", 14));
        self.tau_q = cols("tau_q", 8);
        self.thr = cols("tau_thr", 7);
        if let Some(thr) = &self.thr {
            self.applied = cols("thrust_applied", 7).unwrap_or_else(|| thr.clone());
        }
        let window = (LAST_WINDOW / run.step).ceil() as usize + 2;
        self.recent = VecDeque::with_capacity(window.min(run.rows()));
    }

    fn row(&mut self, row: &[f64]) {
        self.rows += 1;
        if let Some((xi, xd)) = &self.xi {
            for i in 0..14 {
                let e = row[xi[i]] - row[xd[i]];
                self.squares[i] += e * e;
            }
        }
        if let Some(c) = &self.tau_q {
            self.max_tau_q = c
                .iter()
                .fold(self.max_tau_q, |m, &k| m.max(abs_or_inf(row[k])));
        }
        let Some(thr) = &self.thr else { return };
        let t = row[0];
        let now: ThrustRow = (t, std::array::from_fn(|j| row[thr[j]]));
        self.first.get_or_insert(t);
        if let Some((t_prev, f)) = self.prev {
            self.tv += variation(&f, &now.1);
            let applied = self
                .applied
                .iter()
                .map(|&c| abs_or_inf(row[c]))
                .sum::<f64>();
            self.energy += (t - t_prev) * applied;
        }
        self.prev = Some(now);
        let from = t - LAST_WINDOW - 1e-9 * self.step;
        while self.recent.front().is_some_and(|r| r.0 < from) {
            self.recent.pop_front();
        }
        self.recent.push_back(now);
    }
}

/// The case's metrics as a JSON object. `error` is a failure before the
/// first step (the FMU refused its start values): then `o` is None.
pub fn case_json(
    o: Option<&RunOutcome>,
    a: Option<&Analysis>,
    m: Option<&CaseMetrics>,
    error: Option<&MasterError>,
    wall: CaseWall,
) -> String {
    let mut j = Json::new();
    j.raw("schema", "1");
    run_json(&mut j, o, a, error);
    table3_json(&mut j, a, m);
    let settling = a.and_then(|a| a.settling.as_ref());
    let ee: [(&str, SettlingField); 4] = [
        ("initial_ee_position_error", |s| s.initial_position),
        ("initial_ee_orientation_error", |s| s.initial_orientation),
        ("final_ee_position_error", |s| s.final_position),
        ("final_ee_orientation_error", |s| s.final_orientation),
    ];
    for (key, value) in ee {
        j.num(key, settling.map(value));
    }
    j.ee_max("", a.and_then(|a| a.ee_max));
    j.num("max_thrust", a.map(|a| a.max_thrust()));
    j.num("max_joint_torque", m.and_then(|m| m.max_joint_torque));
    j.num("thrust_tv_run", m.and_then(|m| m.thrust_tv_run));
    j.num("thrust_tv_last5", m.and_then(|m| m.thrust_tv_last));
    j.num("thrust_p2p_last5", m.and_then(|m| m.thrust_p2p_last));
    j.num("thrust_energy", m.and_then(|m| m.thrust_energy));
    let sat = a.map(|a| a.saturation);
    j.num("saturated_steps", sat.map(|s| s.steps as f64));
    j.num("saturated_time", sat.map(|s| s.seconds));
    j.num("last_saturated", sat.and_then(|s| s.last));
    j.num(
        "saturated_after_settling",
        sat.map(|s| s.after_settling as f64),
    );
    setpoint_json(&mut j, o);
    changes_json(&mut j, o, a);
    let warnings: Vec<String> = o
        .map(|o| o.warnings.iter().map(|w| string(w)).collect())
        .unwrap_or_default();
    j.raw("warnings", &format!("[{}]", warnings.join(", ")));
    j.num("wall_time", Some(wall.total));
    j.num("loop_time", o.map(|o| o.timing.lp.as_secs_f64()));
    j.finish()
}

/// How the run went: failure, settling, steps and times.
fn run_json(
    j: &mut Json,
    o: Option<&RunOutcome>,
    a: Option<&Analysis>,
    error: Option<&MasterError>,
) {
    let failure = error.or(o.and_then(|o| o.failure.as_ref()));
    j.raw("failed", if failure.is_some() { "true" } else { "false" });
    j.raw(
        "failure_message",
        &failure.map_or("null".into(), |e| string(&e.to_string())),
    );
    let t_fail = failure.map(|e| match e {
        MasterError::FmiCall { time, .. } => *time,
        _ => o.map_or(f64::NAN, |o| o.start + o.steps_done as f64 * o.step),
    });
    j.num("failure_time", t_fail);
    let t_s = a.and_then(|a| a.settling.as_ref()).and_then(|s| s.t_s);
    j.raw("settled", if t_s.is_some() { "true" } else { "false" });
    j.num("t_s", t_s);
    j.raw("steps", &o.map_or("0".into(), |o| o.steps_done.to_string()));
    j.raw(
        "steps_total",
        &o.map_or("null".into(), |o| o.steps_total.to_string()),
    );
    j.num("step", o.map(|o| o.step));
    j.num("stop", o.map(|o| o.stop));
    // The last row is at the last communication point reached.
    j.num(
        "end_time",
        o.map(|o| o.start + o.steps_done as f64 * o.step),
    );
}

/// Table 3's maxima and the RMS error, per DOF.
fn table3_json(j: &mut Json, a: Option<&Analysis>, m: Option<&CaseMetrics>) {
    let errors = a.map(|a| a.errors.as_slice()).unwrap_or(&[]);
    let get = |f: &dyn Fn(&crate::analysis::ErrorRow) -> Option<f64>| -> Vec<Option<f64>> {
        (0..14).map(|i| errors.get(i).and_then(f)).collect()
    };
    j.per_dof("after_max", get(&|e| e.after).into_iter());
    j.per_dof("after_ratio", get(&|e| e.ratio_after()).into_iter());
    j.per_dof("before_max", get(&|e| Some(e.before)).into_iter());
    let rms = (0..14).map(|i| m.and_then(|m| m.rms.get(i).copied().flatten()));
    j.per_dof("rms_error", rms);
}

/// The controller's set-point as run and the start pose it was offset from.
fn setpoint_json(j: &mut Json, o: Option<&RunOutcome>) {
    let sp: Option<Vec<f64>> = o.and_then(|o| {
        let list = o.start_values.get(aiauv_system::CONTROLLER)?;
        let find = |n: String| {
            list.iter()
                .find(|(k, _)| *k == n)
                .and_then(|(_, v)| match v {
                    aiauv_system::ParamValue::Real(x) => Some(*x),
                    aiauv_system::ParamValue::Integer(i) => Some(*i as f64),
                    aiauv_system::ParamValue::Boolean(_) => None,
                })
        };
        (1..=3)
            .map(|k| find(format!("ee_setpoint_position[{k}]")))
            .chain((1..=3).map(|k| find(format!("ee_setpoint_euler[{k}]"))))
            .collect()
    });
    j.raw("ee_setpoint", &sp.map_or("null".into(), |v| array(&v)));
    j.raw(
        "ee_start",
        &o.and_then(|o| o.ee_start)
            .map_or("null".into(), |v| array(&v)),
    );
}

/// The timed changes (`--set-at`) as run, and the end-effector around the
/// last one applied at t_c ([`crate::analysis::AroundChange`]). All null
/// without a change.
fn changes_json(j: &mut Json, o: Option<&RunOutcome>, a: Option<&Analysis>) {
    let changes = o.map(|o| o.changes.as_slice()).unwrap_or(&[]);
    let list: Vec<String> = changes
        .iter()
        .map(|c| {
            let value = match c.set.value {
                aiauv_system::ParamValue::Real(x) => number(Some(x)),
                v => v.to_string(),
            };
            format!(
                "{{\"time\": {}, \"component\": {}, \"variable\": {}, \"value\": {value}, \"applied_at\": {}}}",
                number(Some(c.set.time)),
                string(&c.set.component),
                string(&c.set.variable),
                number(c.applied_at)
            )
        })
        .collect();
    j.raw("set_at", &format!("[{}]", list.join(", ")));
    let last = changes.last().and_then(|c| c.applied_at);
    j.num("last_change_time", last);
    let around = a
        .and_then(|a| a.last_change.as_ref())
        .filter(|_| last.is_some());
    j.ee_max("_before_last_change", around.and_then(|c| c.before));
    j.ee_max("_after_last_change", around.and_then(|c| c.after));
    j.num("t_s_after_last_change", around.and_then(|c| c.t_s));
}

#[cfg(test)]
mod tests {
    use super::{number, string};

    #[test]
    fn json_numbers_and_strings() {
        assert_eq!(number(Some(0.1)), "0.1");
        assert_eq!(number(Some(1e-7)), "1e-7");
        assert_eq!(number(Some(2.0)), "2.0");
        assert_eq!(number(Some(f64::NAN)), "null");
        assert_eq!(number(None), "null");
        assert_eq!(string("a \"b\"\n\\"), "\"a \\\"b\\\"\\n\\\\\"");
    }
}
