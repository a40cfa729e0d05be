//! The online analysis (the report's and a case's numbers, computed as the
//! run goes in bounded memory) against a straightforward in-memory reference
//! over the recorded rows, bit for bit, on runs that settle, do not settle,
//! settle again after a set-point change, saturate the thrusters and fail
//! part-way.

mod common;

use aiauv_controller_model::presets::Preset;
use aiauv_master::analysis::{Analysis, OnlineAnalysis, SettleCriterion, TABLE3, analyse};
use aiauv_master::case::{CaseMetrics, CaseStats};
use aiauv_master::cosim::{KeepRows, RunOptions, RunOutcome, preset_overrides, run_observed};
use aiauv_master::schedule::TimedSet;
use aiauv_system::{CONTROLLER, ParamValue};
use nalgebra::{Rotation3, Vector3};

const WINDOW: f64 = 5.0;

fn value(v: &ParamValue) -> Option<f64> {
    match *v {
        ParamValue::Real(x) => Some(x),
        ParamValue::Integer(i) => Some(i as f64),
        ParamValue::Boolean(_) => None,
    }
}

fn col(o: &RunOutcome, name: &str) -> usize {
    o.column(name).unwrap_or_else(|| panic!("no {name}"))
}

fn inf(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x }
}

fn rotation(e: [f64; 3]) -> Rotation3<f64> {
    Rotation3::from_euler_angles(e[0], e[1], e[2])
}

/// The end-effector errors row by row, each set-point change acting from
/// the row after its communication point.
fn ee_errors(o: &RunOutcome) -> Vec<(f64, f64, f64)> {
    let sv = &o.start_values[CONTROLLER];
    let names: Vec<String> = (1..=3)
        .map(|k| format!("ee_setpoint_position[{k}]"))
        .chain((1..=3).map(|k| format!("ee_setpoint_euler[{k}]")))
        .collect();
    let mut sp: Vec<f64> = names
        .iter()
        .map(|n| {
            sv.iter()
                .find(|(k, _)| k == n)
                .and_then(|(_, v)| value(v))
                .unwrap()
        })
        .collect();
    let pose: Vec<usize> = (1..=3)
        .map(|k| col(o, &format!("ee_position[{k}]")))
        .chain((1..=3).map(|k| col(o, &format!("ee_euler[{k}]"))))
        .collect();
    let mut out = Vec::new();
    for r in 0..o.rows() {
        let row = o.row(r);
        for c in &o.changes {
            if c.set.component == CONTROLLER
                && let Some(k) = names.iter().position(|n| *n == c.set.variable)
                && c.applied_at.is_some_and(|t| t < row[0])
            {
                sp[k] = value(&c.set.value).unwrap();
            }
        }
        let p = Vector3::new(row[pose[0]], row[pose[1]], row[pose[2]]);
        let rot = rotation([row[pose[3]], row[pose[4]], row[pose[5]]]);
        let r_sp = rotation([sp[3], sp[4], sp[5]]);
        let m = r_sp * rot.inverse();
        let angle = ((m.matrix().trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        out.push((
            row[0],
            (Vector3::new(sp[0], sp[1], sp[2]) - p).norm(),
            angle,
        ));
    }
    out
}

/// The first time from which every row of `ee` stays in the band to the end,
/// if the end is at least the dwell later.
fn settle_time(ee: &[(f64, f64, f64)], c: SettleCriterion, complete: bool) -> Option<f64> {
    let out = ee
        .iter()
        .rposition(|&(_, p, a)| !(p <= c.position && a <= c.orientation));
    let entry = match out {
        None => ee.first().map(|e| e.0),
        Some(i) if i + 1 < ee.len() && complete => Some(ee[i + 1].0),
        _ => None,
    };
    let end = ee.last().map(|e| e.0)?;
    entry.filter(|&t| end - t >= c.dwell - 1e-9)
}

fn ee_max(ee: &[(f64, f64, f64)]) -> Option<(f64, f64)> {
    (!ee.is_empty()).then(|| {
        ee.iter().fold((0.0f64, 0.0f64), |(p, a), e| {
            (p.max(inf(e.1)), a.max(inf(e.2)))
        })
    })
}

/// The report's numbers from the whole run in memory.
fn reference_analysis(o: &RunOutcome, c: SettleCriterion, n: &mut Vec<(String, Option<f64>)>) {
    let complete = o.failure.is_none();
    let ee = ee_errors(o);
    let t_s = settle_time(&ee, c, complete);
    n.push(("t_s".into(), t_s));
    n.push(("initial_p".into(), Some(ee[0].1)));
    n.push(("initial_a".into(), Some(ee[0].2)));
    n.push(("final_p".into(), Some(ee[ee.len() - 1].1)));
    n.push(("final_a".into(), Some(ee[ee.len() - 1].2)));
    for (i, row) in TABLE3.iter().enumerate() {
        let (x, xd) = (
            col(o, &format!("xi[{}]", i + 1)),
            col(o, &format!("xi_d[{}]", i + 1)),
        );
        let e = |r: usize| inf((o.row(r)[x] - o.row(r)[xd]).abs());
        let t = |r: usize| o.row(r)[0];
        let rows = 0..o.rows();
        let before = rows
            .clone()
            .filter(|&r| t_s.is_none_or(|ts| t(r) < ts))
            .map(e)
            .fold(0.0f64, f64::max);
        let after = t_s.map(|ts| {
            rows.clone()
                .filter(|&r| t(r) >= ts)
                .map(e)
                .fold(0.0f64, f64::max)
        });
        let range = |k: usize| {
            let v: Vec<f64> = rows.clone().map(|r| o.row(r)[k]).collect();
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                - v.iter().copied().fold(f64::INFINITY, f64::min)
        };
        n.push((format!("before {}", row.name), Some(before)));
        n.push((format!("after {}", row.name), after));
        n.push((format!("range {}", row.name), Some(range(x))));
        n.push((format!("range_d {}", row.name), Some(range(xd))));
    }
    for j in 1..=7 {
        for name in ["tau_thr", "thrust_applied"] {
            let k = col(o, &format!("{name}[{j}]"));
            let m = (0..o.rows())
                .map(|r| inf(o.row(r)[k].abs()))
                .fold(0.0, f64::max);
            n.push((format!("max {name}[{j}]"), Some(m)));
        }
    }
    let m = ee_max(&ee);
    n.push(("ee_max_p".into(), m.map(|m| m.0)));
    n.push(("ee_max_a".into(), m.map(|m| m.1)));
    // Saturation: rows with a commanded thrust at the controller's 50 N or a
    // commanded joint torque at its 20 N.m (the FMUs' defaults), counted
    // over the run and from t_s on.
    let thr: Vec<usize> = (1..=7).map(|j| col(o, &format!("tau_thr[{j}]"))).collect();
    let tq: Vec<usize> = (1..=8).map(|j| col(o, &format!("tau_q[{j}]"))).collect();
    let at_limit = |r: usize| {
        thr.iter().any(|&k| inf(o.row(r)[k].abs()) >= 50.0)
            || tq.iter().any(|&k| inf(o.row(r)[k].abs()) >= 20.0)
    };
    let saturated: Vec<usize> = (0..o.rows()).filter(|&r| at_limit(r)).collect();
    n.push(("saturated".into(), Some(saturated.len() as f64)));
    n.push((
        "last_saturated".into(),
        saturated.last().map(|&r| o.row(r)[0]),
    ));
    let after = t_s.map_or(0, |ts| {
        saturated.iter().filter(|&&r| o.row(r)[0] >= ts).count()
    });
    n.push(("saturated_after".into(), Some(after as f64)));
    let last = o.changes.last().and_then(|c| c.applied_at);
    let window = |from: f64, to: f64| -> Vec<(f64, f64, f64)> {
        ee.iter()
            .copied()
            .filter(|e| e.0 >= from && e.0 < to)
            .collect()
    };
    let before = last.and_then(|t| ee_max(&window(t - WINDOW, t + 0.5 * o.step)));
    let after = last.and_then(|t| ee_max(&window(t, f64::INFINITY)));
    let t_s_after = last.and_then(|t| settle_time(&window(t, f64::INFINITY), c, complete));
    n.push(("before_change_p".into(), before.map(|m| m.0)));
    n.push(("before_change_a".into(), before.map(|m| m.1)));
    n.push(("after_change_p".into(), after.map(|m| m.0)));
    n.push(("after_change_a".into(), after.map(|m| m.1)));
    n.push(("t_s_after_change".into(), t_s_after));
}

/// Total variation per second and the largest peak-to-peak of the
/// commanded thrusts over the rows from `from` on.
fn thrust_window(o: &RunOutcome, thr: &[usize], from: usize) -> (Option<f64>, Option<f64>) {
    let rows = o.rows();
    if rows < from + 2 {
        return (None, None);
    }
    let mut tv = 0.0;
    for r in from + 1..rows {
        tv += thr
            .iter()
            .map(|&c| inf((o.row(r)[c] - o.row(r - 1)[c]).abs()))
            .sum::<f64>();
    }
    let p2p = thr.iter().fold(0.0f64, |m, &c| {
        let v: Vec<f64> = (from..rows).map(|r| o.row(r)[c]).collect();
        m.max(
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                - v.iter().copied().fold(f64::INFINITY, f64::min),
        )
    });
    (Some(tv / (o.row(rows - 1)[0] - o.row(from)[0])), Some(p2p))
}

/// The case's own numbers from the whole run in memory.
fn reference_case(o: &RunOutcome, n: &mut Vec<(String, Option<f64>)>) {
    for i in 1..=14 {
        let (x, xd) = (col(o, &format!("xi[{i}]")), col(o, &format!("xi_d[{i}]")));
        let sum: f64 = (0..o.rows())
            .map(|r| {
                let e = o.row(r)[x] - o.row(r)[xd];
                e * e
            })
            .sum();
        n.push((format!("rms {i}"), Some((sum / o.rows() as f64).sqrt())));
    }
    let tau_q: Vec<usize> = (1..=8).map(|j| col(o, &format!("tau_q[{j}]"))).collect();
    let m = (0..o.rows())
        .flat_map(|r| tau_q.iter().map(move |&k| inf(o.row(r)[k].abs())))
        .fold(0.0, f64::max);
    n.push(("max_tau_q".into(), Some(m)));
    let thr: Vec<usize> = (1..=7).map(|j| col(o, &format!("tau_thr[{j}]"))).collect();
    let applied: Vec<usize> = (1..=7)
        .map(|j| col(o, &format!("thrust_applied[{j}]")))
        .collect();
    n.push(("tv_run".into(), thrust_window(o, &thr, 0).0));
    let t_end = o.row(o.rows() - 1)[0];
    let from = (0..o.rows())
        .find(|&r| o.row(r)[0] >= t_end - WINDOW - 1e-9 * o.step)
        .unwrap();
    let (tv, p2p) = thrust_window(o, &thr, from);
    n.push(("tv_last".into(), tv));
    n.push(("p2p_last".into(), p2p));
    let energy: f64 = (1..o.rows())
        .map(|r| {
            let dt = o.row(r)[0] - o.row(r - 1)[0];
            dt * applied.iter().map(|&c| inf(o.row(r)[c].abs())).sum::<f64>()
        })
        .sum();
    n.push(("energy".into(), Some(energy)));
}

/// The same numbers from the online analysis and the case's statistics.
fn online_numbers(a: &Analysis, m: &CaseMetrics) -> Vec<(String, Option<f64>)> {
    let mut n: Vec<(String, Option<f64>)> = Vec::new();
    let s = a.settling.as_ref().expect("the end-effector is recorded");
    n.push(("t_s".into(), s.t_s));
    n.push(("initial_p".into(), Some(s.initial_position)));
    n.push(("initial_a".into(), Some(s.initial_orientation)));
    n.push(("final_p".into(), Some(s.final_position)));
    n.push(("final_a".into(), Some(s.final_orientation)));
    for e in &a.errors {
        n.push((format!("before {}", e.paper.name), Some(e.before)));
        n.push((format!("after {}", e.paper.name), e.after));
        n.push((format!("range {}", e.paper.name), Some(e.range)));
        n.push((format!("range_d {}", e.paper.name), Some(e.range_reference)));
    }
    for (j, t) in a.thrusters.iter().enumerate() {
        n.push((format!("max tau_thr[{}]", j + 1), Some(t.max_commanded)));
        n.push((format!("max thrust_applied[{}]", j + 1), t.max_applied));
    }
    n.push(("ee_max_p".into(), a.ee_max.map(|m| m.0)));
    n.push(("ee_max_a".into(), a.ee_max.map(|m| m.1)));
    n.push(("saturated".into(), Some(a.saturation.steps as f64)));
    n.push(("last_saturated".into(), a.saturation.last));
    n.push((
        "saturated_after".into(),
        Some(a.saturation.after_settling as f64),
    ));
    let c = a.last_change.as_ref();
    n.push((
        "before_change_p".into(),
        c.and_then(|c| c.before).map(|m| m.0),
    ));
    n.push((
        "before_change_a".into(),
        c.and_then(|c| c.before).map(|m| m.1),
    ));
    n.push((
        "after_change_p".into(),
        c.and_then(|c| c.after).map(|m| m.0),
    ));
    n.push((
        "after_change_a".into(),
        c.and_then(|c| c.after).map(|m| m.1),
    ));
    n.push(("t_s_after_change".into(), c.and_then(|c| c.t_s)));
    for (i, r) in m.rms.iter().enumerate() {
        n.push((format!("rms {}", i + 1), *r));
    }
    n.push(("max_tau_q".into(), m.max_joint_torque));
    n.push(("tv_run".into(), m.thrust_tv_run));
    n.push(("tv_last".into(), m.thrust_tv_last));
    n.push(("p2p_last".into(), m.thrust_p2p_last));
    n.push(("energy".into(), m.thrust_energy));
    n
}

/// Runs `opts` once, the rows kept and analysed online at the same time,
/// and checks every number against the reference bit for bit; returns the
/// online analysis and whether the run failed.
fn check(name: &str, opts: &RunOptions) -> (Analysis, bool) {
    let c = SettleCriterion::default();
    let (mut keep, mut online, mut stats) = (
        KeepRows::default(),
        OnlineAnalysis::new(c),
        CaseStats::new(),
    );
    let mut o = run_observed(opts, &mut [&mut keep, &mut online, &mut stats]).expect("starts");
    o.data = keep.data;
    let a = online.finish(o.failure.is_none()).expect("analysed");
    let mut want = Vec::new();
    reference_analysis(&o, c, &mut want);
    reference_case(&o, &mut want);
    let got = online_numbers(&a, &stats.finish());
    assert_eq!(got.len(), want.len(), "{name}");
    for ((k, g), (k2, w)) in got.iter().zip(&want) {
        assert_eq!(k, k2, "{name}");
        assert_eq!(
            g.map(f64::to_bits),
            w.map(f64::to_bits),
            "{name}: {k}: online {g:?}, reference {w:?}"
        );
    }
    // The replay of the recorded rows is the online analysis too.
    let replayed = online_numbers(&analyse(&o, c).expect("analysed"), &stats.finish());
    assert_eq!(format!("{replayed:?}"), format!("{got:?}"), "{name}");
    eprintln!(
        "{name}: {} numbers equal, t_s {:?}",
        got.len(),
        a.settling.as_ref().and_then(|s| s.t_s)
    );
    (a, o.failure.is_some())
}

fn opts(stop: f64) -> RunOptions {
    let mut o = RunOptions::new(common::ssp());
    o.stop = Some(stop);
    o.print_warnings = false;
    o
}

/// The set-point beyond the thrusters' reach (master/tests/cli.rs).
fn far_setpoint(stop: f64) -> RunOptions {
    let mut o = opts(stop);
    o.overrides = preset_overrides(Preset::RealRobot);
    o.ee_offset = Some([-0.263, -0.015, 0.01, -0.228, 0.296, 0.216]);
    o
}

#[test]
fn the_default_scenario_settles_and_agrees() {
    let (a, failed) = check("settled, 20 s", &opts(20.0));
    assert!(!failed && a.settling.unwrap().t_s.is_some());
}

#[test]
fn an_unsettled_run_agrees() {
    let (a, failed) = check("unsettled, 2 s", &opts(2.0));
    assert!(!failed && a.settling.unwrap().t_s.is_none());
}

#[test]
fn a_run_settling_again_after_a_set_point_change_agrees() {
    // 55 s: it settles again at about 47 s, then the verdict's 5 s dwell.
    let mut o = far_setpoint(55.0);
    let sp = [2.826711, 1.072058, 0.399203, -0.072836, -0.037298, 0.685034];
    for (k, x) in sp.iter().enumerate() {
        let var = if k < 3 { "position" } else { "euler" };
        o.set_at.push(TimedSet {
            time: 25.0,
            component: CONTROLLER.into(),
            variable: format!("ee_setpoint_{var}[{}]", k % 3 + 1),
            value: ParamValue::Real(*x),
        });
    }
    let (a, failed) = check("set-point changed at 25 s", &o);
    assert!(!failed);
    let c = a.last_change.expect("a change");
    assert!(c.t_s.is_some_and(|t| t > 25.0), "{c:?}");
    assert_eq!(a.settling.unwrap().t_s, c.t_s);
}

#[test]
fn a_saturated_run_agrees() {
    let mut o = far_setpoint(25.0);
    for gain in ["ik_level_gain", "ik_unload_gain"] {
        o.overrides
            .push((CONTROLLER.into(), gain.into(), ParamValue::Real(0.0)));
    }
    let (a, failed) = check("saturated", &o);
    assert!(!failed);
    assert!(a.settling.as_ref().unwrap().t_s.is_none());
    // At the limit without a break from 6.5 s (master/tests/cli.rs): at
    // least half of those 18.5 s.
    assert!(a.saturation.seconds >= 9.0, "{:?}", a.saturation);
}

#[test]
fn a_run_failing_part_way_agrees() {
    let mut o = opts(1.0);
    let sets = common::failing_fmu_sets();
    for s in sets.iter().filter(|s| *s != "--set") {
        let (lhs, x) = s.split_once('=').unwrap();
        let (c, v) = lhs.split_once('.').unwrap();
        o.overrides
            .push((c.into(), v.into(), ParamValue::Real(x.parse().unwrap())));
    }
    o.set_at.push(TimedSet {
        time: 0.01,
        component: "plant".into(),
        variable: "current_ned[1]".into(),
        value: ParamValue::Real(0.1),
    });
    let (a, failed) = check("failing", &o);
    assert!(failed && a.settling.unwrap().t_s.is_none());
}
