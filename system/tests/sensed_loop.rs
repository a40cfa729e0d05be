//! The sensed system variant in closed loop, the two model crates driven directly through
//! their `fmi2_export::Model` implementations (Gauss-Seidel, controller first, 1 ms, the
//! FMUs' start values and the connections of `connections(Measurement::Sensed)` only):
//! without noise it is the default loop bit for bit; with 0.5 mm / 0.5 mrad of measurement
//! noise, and with a failed thruster, what the loop does is measured and asserted with the
//! margins stated at each test. Nothing here claims the controller was designed for noise
//! or faults: the paper's loop measures xi exactly.

use aiauv_controller_model::ControllerModel;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::verdict::{Verdict, VerdictTrack, inside_band};
use aiauv_plant_model::PlantModel;
use aiauv_system::{CONTROLLER, Measurement, PLANT, Scenario, connections};
use fmi2_export::Model;
use nalgebra::Vector3;

mod common;

use common::{Warnings, exchange, scalar_links, vr};

const H: f64 = 1e-3;

/// What the plant is given beyond its start values.
#[derive(Clone, Copy, Default)]
struct Case {
    /// Standard deviation on every element of xi (m or rad).
    noise: f64,
    seed: i32,
    /// Bias on every element of xi (m or rad).
    bias: f64,
    /// Quantum on every element of xi (m or rad), 0 = none.
    quantum: f64,
    /// (thruster 1..7, time, factor).
    failure: Option<(i32, f64, f64)>,
}

struct Run {
    /// The true xi after every step.
    xi: Vec<[f64; 14]>,
    /// The verdict of every tier (aiauv_dynamics::verdict): settled = within 1 mm and
    /// 1 mrad of the set-point from t_s to the end, at least 5 s; saturated = a step whose
    /// commanded thrust is at `thrust_max` (the allocation clips to exactly the limit).
    verdict: Verdict,
    /// Over the last 5 s: largest end-effector position [m] and orientation [rad] error.
    ee_position_last: f64,
    ee_angle_last: f64,
    /// Largest commanded thruster force [N].
    max_thrust: f64,
    warnings: Vec<String>,
}

fn run(m: Measurement, case: Case, seconds: f64) -> Run {
    let steps = (seconds / H).round() as usize;
    let links = scalar_links(connections(m).iter());
    let mut plant = PlantModel::new();
    let mut controller = ControllerModel::new();
    let mut pv = fmi2_export::instance::start_values(PlantModel::info());
    let mut cv = fmi2_export::instance::start_values(ControllerModel::info());
    for i in 1..=14 {
        pv.real[vr(PLANT, &format!("xi_noise_std[{i}]"))] = case.noise;
        pv.real[vr(PLANT, &format!("xi_bias[{i}]"))] = case.bias;
        pv.real[vr(PLANT, &format!("xi_quantum[{i}]"))] = case.quantum;
    }
    pv.integer[vr(PLANT, "noise_seed")] = case.seed;
    if let Some((k, t, f)) = case.failure {
        pv.integer[vr(PLANT, "thruster_failure_index")] = k;
        pv.real[vr(PLANT, "thruster_failure_time")] = t;
        pv.real[vr(PLANT, "thruster_failure_factor")] = f;
    }
    let mut log = Warnings::default();
    plant.exit_initialization(&mut pv, &mut log).unwrap();
    controller.exit_initialization(&mut cv, &mut log).unwrap();
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let (ee_p, ee_e, xi) = (
        vr(PLANT, "ee_position[1]"),
        vr(PLANT, "ee_euler[1]"),
        vr(PLANT, "xi[1]"),
    );
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let thrust_max = cv.real[vr(CONTROLLER, "thrust_max")];
    let mut track = VerdictTrack::default();
    let mut r = Run {
        xi: Vec::with_capacity(steps),
        verdict: track.finish(true),
        ee_position_last: 0.0,
        ee_angle_last: 0.0,
        max_thrust: 0.0,
        warnings: Vec::new(),
    };
    for k in 0..steps {
        let t = k as f64 * H;
        exchange(&links, &mut pv, &mut cv, CONTROLLER);
        controller.do_step(&mut cv, t, H, &mut log).unwrap();
        exchange(&links, &mut pv, &mut cv, PLANT);
        plant.do_step(&mut pv, t, H, &mut log).unwrap();
        let t_end = (k + 1) as f64 * H;
        assert!(
            pv.real.iter().chain(&cv.real).all(|x| x.is_finite()),
            "non-finite value at t = {t_end} s"
        );
        r.xi.push(std::array::from_fn(|i| pv.real[xi + i]));
        let p = &pv.real[ee_p..ee_p + 3];
        let e = &pv.real[ee_e..ee_e + 3];
        let dp = (Vector3::from(p_sp) - Vector3::new(p[0], p[1], p[2])).norm();
        let da = q_sp.angle_to(&quaternion_from_euler(&Vector3::new(e[0], e[1], e[2])));
        if t_end > seconds - 5.0 {
            r.ee_position_last = r.ee_position_last.max(dp);
            r.ee_angle_last = r.ee_angle_last.max(da);
        }
        let command = &cv.real[thr..thr + 7];
        r.max_thrust = command.iter().fold(r.max_thrust, |m, f| m.max(f.abs()));
        track.push(
            t_end,
            inside_band(dp, da),
            command.iter().any(|f| f.abs() >= thrust_max),
        );
    }
    r.verdict = track.finish(true);
    r.warnings = log.0;
    r
}

fn describe(what: &str, r: &Run) {
    eprintln!(
        "{what}: settled (1 mm, 1 mrad, 5 s) at t_s = {:?} s; last 5 s ee error {:.3e} m, {:.3e} rad; \
         max |tau_thr| {:.2} N, {} steps at the limit; {} warning(s)",
        r.verdict.t_s,
        r.ee_position_last,
        r.ee_angle_last,
        r.max_thrust,
        r.verdict.saturated_steps,
        r.warnings.len()
    );
}

#[test]
fn without_noise_the_sensed_loop_is_the_default_loop() {
    let a = run(Measurement::True, Case::default(), 2.0);
    let b = run(Measurement::Sensed, Case::default(), 2.0);
    assert!(
        a.xi == b.xi,
        "xi_measured is xi bit for bit, so the loops agree"
    );
}

/// The paper's controller (the FMUs' defaults) has no robustness to measurement error: its
/// observer's injections k1 |e|^(2/3), k2 |e|^(1/3), k3 sgn(e) have an unbounded slope at
/// e = 0, so the loop that tracks with the exact xi (rounding errors ~1e-16) leaves the
/// set-point with a measurement error of 1e-8 and more. Every row of the table below is run
/// (20 s, seed 1, every element of xi) and asserted: settled or not (the verdict of every
/// tier: 1 mm / 1 mrad held for 5 s), and the first 5 cm / 50 mrad departure of the true xi
/// from the exact run, measured, bounded at twice the measured time (a departure is a loss of
/// the pose: the bound says it comes that early, not just eventually):
///
/// | measurement error | t_s | departure (measured) | bound |
/// |---|---|---|---|
/// | white noise 1e-10 | as the exact run (9.34 s) | none | none |
/// | white noise 1e-8 | not settled | 6.2 s | 12.4 s |
/// | white noise 1e-7 .. 5e-4 | not settled | 0.15 .. 0.28 s | 0.6 s |
/// | constant bias 1e-6 or 1e-3 | not settled | 0.08 .. 0.1 s | 0.2 s |
/// | quantum 1e-6 or 1e-4 | not settled | 0.17 .. 0.23 s | 0.5 s |
///
/// The unsettled runs drive the thrusters to their limit (the commands reach `thrust_max`,
/// counted before any clamp): 13.2 to 19.7 s of the 20 s measured, asserted at least 6.5 s
/// (half the least). Every value of
/// both FMUs stays finite (run() asserts it after every step): a bounded failure to track,
/// not a numerical blow-up.
#[test]
fn measurement_noise_sensitivity_of_the_sensed_loop() {
    let clean = run(Measurement::Sensed, Case::default(), 20.0);
    describe("sensed, exact", &clean);
    let t_clean = clean.verdict.t_s.expect("the exact loop settles");
    let case = |noise, bias, quantum| Case {
        noise,
        bias,
        quantum,
        seed: 1,
        ..Case::default()
    };
    // (label, case, departure bound [s]; None: tracks as the exact run).
    let rows: [(&str, Case, Option<f64>); 11] = [
        ("white 1e-10", case(1e-10, 0.0, 0.0), None),
        ("white 1e-8", case(1e-8, 0.0, 0.0), Some(12.4)),
        ("white 1e-7", case(1e-7, 0.0, 0.0), Some(0.6)),
        ("white 1e-6", case(1e-6, 0.0, 0.0), Some(0.6)),
        ("white 1e-5", case(1e-5, 0.0, 0.0), Some(0.6)),
        ("white 1e-4", case(1e-4, 0.0, 0.0), Some(0.6)),
        ("white 5e-4", case(5e-4, 0.0, 0.0), Some(0.6)),
        ("bias 1e-6", case(0.0, 1e-6, 0.0), Some(0.2)),
        ("bias 1e-3", case(0.0, 1e-3, 0.0), Some(0.2)),
        ("quantum 1e-6", case(0.0, 0.0, 1e-6), Some(0.5)),
        ("quantum 1e-4", case(0.0, 0.0, 1e-4), Some(0.5)),
    ];
    let results = std::thread::scope(|sc| {
        let handles: Vec<_> = rows
            .chunks(6)
            .map(|chunk| {
                sc.spawn(move || {
                    chunk
                        .iter()
                        .map(|&(_, c, _)| run(Measurement::Sensed, c, 20.0))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect::<Vec<_>>()
    });
    for ((label, _, bound), r) in rows.iter().zip(&results) {
        describe(label, r);
        let departure = clean
            .xi
            .iter()
            .zip(&r.xi)
            .position(|(a, b)| (0..14).any(|i| (a[i] - b[i]).abs() > 0.05))
            .map(|k| (k + 1) as f64 * H);
        eprintln!("  first 5 cm / 50 mrad departure from the exact run: {departure:?} s");
        match bound {
            None => {
                let t_s = r.verdict.t_s.expect("settles");
                assert!(
                    (t_s - t_clean).abs() < 0.01,
                    "{label}: t_s {t_s} s against {t_clean} s"
                );
                assert!(
                    r.ee_position_last < 1e-3 && r.ee_angle_last < 1e-3,
                    "{label}"
                );
                assert_eq!(
                    r.verdict.saturated_steps, clean.verdict.saturated_steps,
                    "{label}"
                );
                assert_eq!(departure, None, "{label}");
            }
            Some(b) => {
                assert_eq!(
                    r.verdict.t_s, None,
                    "{label}: the paper's controller settled"
                );
                assert!(
                    departure.is_some_and(|d| d <= *b),
                    "{label}: departure {departure:?} s, bound {b} s"
                );
                assert!(
                    r.verdict.saturated_steps as f64 * H >= 6.5,
                    "{label}: thrust at its limit for only {} steps",
                    r.verdict.saturated_steps
                );
            }
        }
    }
}

/// A thruster failure in the loop with the exact measurement: thruster 3 (port surge) stuck
/// at zero force from t = 5 s, at the FMUs' defaults (`thruster_fault_detection` 0: the
/// allocation keeps counting on the thruster; the real-robot settings, which find it, are
/// tested through the packaged FMUs in master/tests/master_runs.rs). Measured: the loop does
/// not recover (not settled at 20 s; over the last 5 s the end-effector is 1.7 m and 3.1 rad
/// from the set-point, commands at their limit on 13.2 s of the 15 s after the failure).
/// Asserted: not settled, the end-effector more than 0.5 m off over the last 5 s (a third of
/// the measured), commands at their limit for at least 6.6 s (half the measured), every value
/// finite (run()), the failure logged once.
#[test]
fn a_stuck_thruster_in_the_loop_is_not_recovered_at_the_defaults() {
    let r = run(
        Measurement::Sensed,
        Case {
            failure: Some((3, 5.0, 0.0)),
            ..Case::default()
        },
        20.0,
    );
    describe("thruster 3 stuck at 0 from t = 5 s", &r);
    for w in r.warnings.iter().take(3) {
        eprintln!("  {w}");
    }
    assert_eq!(r.verdict.t_s, None);
    assert!(r.ee_position_last > 0.5, "{} m", r.ee_position_last);
    assert!(
        r.verdict.saturated_steps as f64 * H >= 6.6,
        "{} steps at the limit",
        r.verdict.saturated_steps
    );
    assert_eq!(
        r.warnings
            .iter()
            .filter(|w| w.starts_with("thruster 3 (") && w.contains("failed at t = 5 s"))
            .count(),
        1
    );
}
