//! One closed-loop case as numbers: `aiauv-master case` runs the system with
//! no CSV and no figures and prints these metrics as one JSON object (the
//! robustness-study runner in `study/` runs one such process per case).
//!
//! Everything but the wall times is a function of the recorded doubles, so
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

use std::fmt::Write as _;

use crate::analysis::{Analysis, TABLE3};
use crate::cosim::RunOutcome;
use crate::error::MasterError;

/// Length of the window at the end of the run for the "last 5 s" metrics [s].
pub const LAST_WINDOW: f64 = 5.0;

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

fn string(s: &str) -> String {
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

/// Columns `name[1..=n]` of the outcome, or None if one is missing.
fn columns(o: &RunOutcome, name: &str, n: usize) -> Option<Vec<usize>> {
    (1..=n).map(|k| o.column(&format!("{name}[{k}]"))).collect()
}

/// |x| with NaN as infinity: a NaN is never a small value.
fn abs(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x.abs() }
}

/// The thrust metrics over rows `from..rows` of the columns `cols`:
/// (total variation per second, largest peak-to-peak of one thruster).
fn thrust_window(o: &RunOutcome, cols: &[usize], from: usize) -> (Option<f64>, Option<f64>) {
    let rows = o.rows();
    if rows < from + 2 {
        return (None, None);
    }
    let span = o.row(rows - 1)[0] - o.row(from)[0];
    let mut tv = 0.0;
    for r in from + 1..rows {
        let (a, b) = (o.row(r - 1), o.row(r));
        tv += cols.iter().map(|&c| abs(b[c] - a[c])).sum::<f64>();
    }
    let mut p2p = 0.0f64;
    for &c in cols {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for r in from..rows {
            let x = o.row(r)[c];
            lo = lo.min(x);
            hi = hi.max(x);
        }
        p2p = p2p.max(hi - lo);
    }
    (Some(tv / span), Some(p2p))
}

/// The case's metrics as a JSON object. `error` is a failure before the
/// first step (the FMU refused its start values): then `o` is None.
pub fn case_json(
    o: Option<&RunOutcome>,
    a: Option<&Analysis>,
    error: Option<&MasterError>,
    wall: CaseWall,
) -> String {
    let mut j = Json::new();
    j.raw("schema", "1");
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
    let settling = a.and_then(|a| a.settling.as_ref());
    let t_s = settling.and_then(|s| s.t_s);
    j.raw("settled", if t_s.is_some() { "true" } else { "false" });
    j.num("t_s", t_s);
    j.raw("steps", &o.map_or("0".into(), |o| o.steps_done.to_string()));
    j.raw(
        "steps_total",
        &o.map_or("null".into(), |o| o.steps_total.to_string()),
    );
    j.num("step", o.map(|o| o.step));
    j.num("stop", o.map(|o| o.stop));
    j.num(
        "end_time",
        o.filter(|o| o.rows() > 0).map(|o| o.row(o.rows() - 1)[0]),
    );

    let errors = a.map(|a| a.errors.as_slice()).unwrap_or(&[]);
    let get = |f: &dyn Fn(&crate::analysis::ErrorRow) -> Option<f64>| -> Vec<Option<f64>> {
        (0..14).map(|i| errors.get(i).and_then(f)).collect()
    };
    j.per_dof("after_max", get(&|e| e.after).into_iter());
    j.per_dof("after_ratio", get(&|e| e.ratio_after()).into_iter());
    j.per_dof("before_max", get(&|e| Some(e.before)).into_iter());

    // RMS tracking error per DOF over every recorded row.
    let rms: Vec<Option<f64>> = match (
        o,
        o.and_then(|o| columns(o, "xi", 14)),
        o.and_then(|o| columns(o, "xi_d", 14)),
    ) {
        (Some(o), Some(xi), Some(xd)) if o.rows() > 0 => (0..14)
            .map(|i| {
                let sum: f64 = (0..o.rows())
                    .map(|r| {
                        let row = o.row(r);
                        let e = row[xi[i]] - row[xd[i]];
                        e * e
                    })
                    .sum();
                Some((sum / o.rows() as f64).sqrt())
            })
            .collect(),
        _ => vec![None; 14],
    };
    j.per_dof("rms_error", rms.into_iter());

    j.num(
        "initial_ee_position_error",
        settling.map(|s| s.initial_position),
    );
    j.num(
        "initial_ee_orientation_error",
        settling.map(|s| s.initial_orientation),
    );
    j.num(
        "final_ee_position_error",
        settling.map(|s| s.final_position),
    );
    j.num(
        "final_ee_orientation_error",
        settling.map(|s| s.final_orientation),
    );
    j.ee_max(
        "",
        a.and_then(|a| a.ee_error_max(f64::NEG_INFINITY, f64::INFINITY)),
    );
    j.num("max_thrust", a.map(|a| a.max_thrust()));

    let thr = o.and_then(|o| columns(o, "tau_thr", 7));
    let max_tau_q = o.and_then(|o| {
        let c = columns(o, "tau_q", 8)?;
        Some(
            (0..o.rows())
                .flat_map(|r| c.iter().map(move |&k| abs(o.row(r)[k])))
                .fold(0.0, f64::max),
        )
    });
    j.num("max_joint_torque", max_tau_q);
    let (mut tv_run, mut tv_last, mut p2p_last, mut energy) = (None, None, None, None);
    if let (Some(o), Some(thr)) = (o, thr.as_ref())
        && o.rows() > 1
    {
        tv_run = thrust_window(o, thr, 0).0;
        let t_end = o.row(o.rows() - 1)[0];
        let from = (0..o.rows())
            .find(|&r| o.row(r)[0] >= t_end - LAST_WINDOW - 1e-9 * o.step)
            .unwrap_or(0);
        (tv_last, p2p_last) = thrust_window(o, thr, from);
        let applied = columns(o, "thrust_applied", 7).unwrap_or_else(|| thr.clone());
        energy = Some(
            (1..o.rows())
                .map(|r| {
                    let dt = o.row(r)[0] - o.row(r - 1)[0];
                    dt * applied.iter().map(|&c| abs(o.row(r)[c])).sum::<f64>()
                })
                .sum(),
        );
    }
    j.num("thrust_tv_run", tv_run);
    j.num("thrust_tv_last5", tv_last);
    j.num("thrust_p2p_last5", p2p_last);
    j.num("thrust_energy", energy);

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
    changes_json(&mut j, o, a);
    let warnings: Vec<String> = o
        .map(|o| o.warnings.iter().map(|w| string(w)).collect())
        .unwrap_or_default();
    j.raw("warnings", &format!("[{}]", warnings.join(", ")));
    j.num("wall_time", Some(wall.total));
    j.num("loop_time", o.map(|o| o.timing.lp.as_secs_f64()));
    j.finish()
}

/// The timed changes (`--set-at`) as run, and the end-effector around the
/// last one applied at t_c: its largest errors over the 5 s up to t_c (the
/// row at t_c included: the change acts from the step after it) and from t_c
/// on, and the settling time counted from t_c (t_c itself if it stays in the
/// band). All null without a change.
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
    let around = a.zip(last).zip(o);
    let before = around.and_then(|((a, t), o)| a.ee_error_max(t - LAST_WINDOW, t + 0.5 * o.step));
    let after = around.and_then(|((a, t), _)| a.ee_error_max(t, f64::INFINITY));
    j.ee_max("_before_last_change", before);
    j.ee_max("_after_last_change", after);
    j.num(
        "t_s_after_last_change",
        around.and_then(|((a, t), o)| a.settle_time_from(t, o.failure.is_none())),
    );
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
