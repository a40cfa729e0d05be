//! The thruster failure (`thruster_failure_index`, `_time`, `_factor`): from the failure
//! time the thruster delivers factor x the force it would deliver intact, the others are
//! unchanged, the log says so once, and the failure travels with the FMU state.

mod common;

use aiauv_plant_model::PlantModel;
use aiauv_plant_model::model::vr;
use common::{Recorder, initialised, real, start_values};
use fmi2_export::{Model, Severity, Values};

/// Commands: thruster 6 beyond thrust_max (50 N), the others within.
const COMMAND: [f64; 7] = [12.0, -9.0, 20.0, 18.0, -7.0, 60.0, 5.0];
const H: f64 = 0.01;

fn thrust(v: &Values) -> [f64; 7] {
    std::array::from_fn(|j| v.real[vr::THRUST_APPLIED + j])
}

fn xi(v: &Values) -> [f64; 14] {
    std::array::from_fn(|i| v.real[vr::XI + i])
}

struct Sample {
    t: f64,
    thrust: [f64; 7],
    xi: [f64; 14],
}

/// `n` steps of H from t = 0 with the commands held; the samples after each step.
fn run(v: &mut Values, n: usize, log: &mut Recorder) -> Vec<Sample> {
    let mut m = initialised(v);
    v.real[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(&COMMAND);
    (0..n)
        .map(|k| {
            let t = k as f64 * H;
            m.do_step(v, t, H, log).unwrap();
            Sample {
                t: t + H,
                thrust: thrust(v),
                xi: xi(v),
            }
        })
        .collect()
}

fn values(lag: f64, failure: Option<(i32, f64, f64)>) -> Values {
    let mut v = start_values();
    v.real[real("thruster_time_constant")] = lag;
    if let Some((k, t, f)) = failure {
        v.integer[vr::THRUSTER_FAILURE_INDEX] = k;
        v.real[vr::THRUSTER_FAILURE_TIME] = t;
        v.real[vr::THRUSTER_FAILURE_FACTOR] = f;
    }
    v
}

fn warnings(log: &Recorder) -> Vec<&String> {
    log.messages
        .iter()
        .filter(|(s, _)| *s == Severity::Warning)
        .map(|(_, m)| m)
        .collect()
}

/// At a communication point (t = 0.05 s, steps of 10 ms): bit for bit, because factors 0.5
/// and 0 scale every operation of the lag exactly and the sub-steps are those of the intact
/// run. Ideal (T = 0) and lagged (T = 0.2 s) thrusters, a saturated one among them.
#[test]
fn from_the_failure_time_the_thruster_delivers_factor_times_its_force() {
    const TF: f64 = 0.05;
    for (lag, k, factor) in [(0.0, 6, 0.5), (0.2, 3, 0.5), (0.2, 3, 0.0), (0.0, 1, 0.0)] {
        let case = format!("T = {lag} s, thruster {k}, factor {factor}");
        let j = (k - 1) as usize;
        let intact = run(&mut values(lag, None), 60, &mut Recorder::default());
        let mut log = Recorder::default();
        let failed = run(&mut values(lag, Some((k, TF, factor))), 60, &mut log);
        let mut after = 0;
        for (a, b) in intact.iter().zip(&failed) {
            for i in (0..7).filter(|&i| i != j) {
                assert_eq!(
                    a.thrust[i].to_bits(),
                    b.thrust[i].to_bits(),
                    "{case}: thruster {} at t = {}",
                    i + 1,
                    a.t
                );
            }
            if b.t < TF - 1e-9 {
                assert_eq!(
                    a.thrust[j].to_bits(),
                    b.thrust[j].to_bits(),
                    "{case}: t = {}",
                    a.t
                );
                assert_eq!(a.xi, b.xi, "{case}: before the failure nothing differs");
            } else {
                assert_eq!(
                    b.thrust[j].to_bits(),
                    (factor * a.thrust[j]).to_bits(),
                    "{case}: t = {}: {} vs intact {}",
                    b.t,
                    b.thrust[j],
                    a.thrust[j]
                );
                if factor == 0.0 {
                    assert_eq!(b.thrust[j], 0.0);
                }
                after += 1;
            }
        }
        assert_eq!(after, 56, "{case}: t = 0.05 .. 0.6 s");
        let intact_force = intact[59].thrust[j];
        assert!(intact_force.abs() > 1.0, "{case}: intact {intact_force}");
        if k == 6 && lag == 0.0 {
            assert_eq!(intact_force, 50.0, "saturated");
        }
        let dev = intact[59]
            .xi
            .iter()
            .zip(&failed[59].xi)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            dev > 1e-6,
            "{case}: the failure changes the motion ({dev:e})"
        );
        let w = warnings(&log);
        assert_eq!(w.len(), 1, "{case}: {:?}", log.messages);
        assert!(
            w[0].starts_with(&format!("thruster {k} (thruster {k}: ")),
            "{}",
            w[0]
        );
        assert!(
            w[0].contains(&format!(
                "failed at t = 0.05 s (thruster_failure_time = 0.05 s): it delivers {factor} x its force"
            )),
            "{}",
            w[0]
        );
    }
}

/// Inside a step (0.055 s in the step from 0.05 to 0.06 s) the step is split there: the lag
/// delivers factor x the intact force from then on (to rounding: the sub-steps differ).
#[test]
fn a_failure_inside_a_step_begins_there() {
    let (k, tf, factor) = (4, 0.055, 0.3);
    let j = 3;
    let intact = run(&mut values(0.2, None), 30, &mut Recorder::default());
    let mut log = Recorder::default();
    let failed = run(&mut values(0.2, Some((k, tf, factor))), 30, &mut log);
    for (a, b) in intact.iter().zip(&failed) {
        if b.t < tf {
            assert_eq!(a.thrust, b.thrust);
        } else {
            let expected = factor * a.thrust[j];
            assert!(
                (b.thrust[j] - expected).abs() <= 1e-12 * expected.abs(),
                "t = {}: {} vs {expected}",
                b.t,
                b.thrust[j]
            );
        }
    }
    // In the step of the failure the thruster delivered intact force for half the step: the
    // motion differs from a failure at the start of that step, and from none.
    let at_start = run(
        &mut values(0.2, Some((k, 0.05, factor))),
        30,
        &mut Recorder::default(),
    );
    assert_ne!(failed[29].xi, at_start[29].xi);
    assert_ne!(failed[29].xi, intact[29].xi);
    let w = warnings(&log);
    assert_eq!(w.len(), 1, "{:?}", log.messages);
    assert!(
        w[0].contains("(thruster_failure_time = 0.055 s)"),
        "{}",
        w[0]
    );
}

#[test]
fn no_failure_index_is_the_intact_plant_and_time_zero_fails_from_the_first_step() {
    let intact = run(&mut values(0.0, None), 10, &mut Recorder::default());
    let none = run(
        &mut values(0.0, Some((0, 0.0, 0.0))),
        10,
        &mut Recorder::default(),
    );
    for (a, b) in intact.iter().zip(&none) {
        assert_eq!((a.thrust, a.xi), (b.thrust, b.xi));
    }
    // The default time 0: the initial outputs show the intact thruster (the failure begins
    // with the first step), every step's outputs the failed one.
    let mut v = values(0.0, Some((2, 0.0, 0.5)));
    let mut m = initialised(&mut v);
    v.real[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(&COMMAND);
    m.calculate_values(&mut v, &mut Recorder::default())
        .unwrap();
    assert_eq!(thrust(&v)[1], -9.0);
    let mut log = Recorder::default();
    m.do_step(&mut v, 0.0, H, &mut log).unwrap();
    assert_eq!(thrust(&v)[1], -4.5);
    assert!(
        warnings(&log)[0].contains("failed at t = 0 s"),
        "{:?}",
        log.messages
    );
}

/// A state saved before the failure fails again at the same time (and says so); one saved
/// after it stays failed and says nothing new; both bit for bit as the unsaved run.
#[test]
fn the_failure_travels_with_the_fmu_state() {
    let mut v = values(0.2, Some((5, 0.1, 0.0)));
    let mut m = initialised(&mut v);
    v.real[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(&COMMAND);
    let mut log = Recorder::default();
    for k in 0..5 {
        m.do_step(&mut v, k as f64 * H, H, &mut log).unwrap();
    }
    let before = (m.clone(), v.clone());
    for k in 5..15 {
        m.do_step(&mut v, k as f64 * H, H, &mut log).unwrap();
    }
    let mut words = Vec::new();
    m.serialize_state(&mut words);
    let after = v.clone();
    for k in 15..20 {
        m.do_step(&mut v, k as f64 * H, H, &mut log).unwrap();
    }
    assert_eq!(warnings(&log).len(), 1);

    let (mut m2, mut v2) = before;
    let mut log2 = Recorder::default();
    for k in 5..20 {
        m2.do_step(&mut v2, k as f64 * H, H, &mut log2).unwrap();
    }
    assert_eq!(warnings(&log2).len(), 1, "the restored copy fails too");
    assert_eq!(v2.real, v.real);

    let mut m3 = PlantModel::new();
    let mut v3 = after;
    m3.deserialize_state(&words, &v3).unwrap();
    let mut log3 = Recorder::default();
    for k in 15..20 {
        m3.do_step(&mut v3, k as f64 * H, H, &mut log3).unwrap();
    }
    assert!(warnings(&log3).is_empty(), "{:?}", log3.messages);
    assert_eq!(v3.real, v.real);
    assert_eq!(thrust(&v3)[4], 0.0);
}
