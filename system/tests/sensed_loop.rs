//! The sensed system variant in closed loop, the two model crates driven directly through
//! their `fmi2_export::Model` implementations (Gauss-Seidel, controller first, 1 ms, the
//! FMUs' start values and the connections of `connections(Measurement::Sensed)` only):
//! without noise it is the default loop bit for bit; with 0.5 mm / 0.5 mrad of measurement
//! noise, and with a failed thruster, what the loop does is measured and asserted with the
//! margins stated at each test. Nothing here claims the controller was designed for noise
//! or faults: the paper's loop measures xi exactly.

use aiauv_controller_model::ControllerModel;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_plant_model::PlantModel;
use aiauv_system::{CONTROLLER, Measurement, PLANT, Scenario, connections};
use fmi2_export::{Model, Values};
use nalgebra::Vector3;

mod common;

use common::{Warnings, scalar_links, vr};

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
    /// First time from which the end-effector stays within 1 mm and 1 mrad of the
    /// set-point to the end.
    t_settled: Option<f64>,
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
    let exchange = |pv: &mut Values, cv: &mut Values, to: &str| {
        for &(from, o, dst, i) in &links {
            if dst == to {
                let x = if from == PLANT {
                    pv.real[o]
                } else {
                    cv.real[o]
                };
                if dst == PLANT {
                    pv.real[i] = x
                } else {
                    cv.real[i] = x
                }
            }
        }
    };
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let (ee_p, ee_e, xi) = (
        vr(PLANT, "ee_position[1]"),
        vr(PLANT, "ee_euler[1]"),
        vr(PLANT, "xi[1]"),
    );
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let mut r = Run {
        xi: Vec::with_capacity(steps),
        t_settled: Some(0.0),
        ee_position_last: 0.0,
        ee_angle_last: 0.0,
        max_thrust: 0.0,
        warnings: Vec::new(),
    };
    for k in 0..steps {
        let t = k as f64 * H;
        exchange(&mut pv, &mut cv, CONTROLLER);
        controller.do_step(&mut cv, t, H, &mut log).unwrap();
        exchange(&mut pv, &mut cv, PLANT);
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
        if dp > 1e-3 || da > 1e-3 {
            r.t_settled = None;
        } else if r.t_settled.is_none() {
            r.t_settled = Some(t_end);
        }
        if t_end > seconds - 5.0 {
            r.ee_position_last = r.ee_position_last.max(dp);
            r.ee_angle_last = r.ee_angle_last.max(da);
        }
        for j in 0..7 {
            r.max_thrust = r.max_thrust.max(cv.real[thr + j].abs());
        }
    }
    r.warnings = log.0;
    r
}

fn describe(what: &str, r: &Run) {
    eprintln!(
        "{what}: settled (1 mm, 1 mrad) at t_s = {:?} s; last 5 s ee error {:.3e} m, {:.3e} rad; \
         max |tau_thr| {:.2} N; {} warning(s)",
        r.t_settled,
        r.ee_position_last,
        r.ee_angle_last,
        r.max_thrust,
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

/// The controller, as it is, has no robustness to measurement error: its observer's
/// injections k1 |e|^(2/3), k2 |e|^(1/3), k3 sgn(e) have an unbounded slope at e = 0, so the
/// loop that tracks with the exact xi (rounding errors ~1e-16) leaves the set-point with a
/// measurement error of 1e-8 and more. Measured over 20 s (seed 1, every element of xi):
///
/// | measurement error | t_s (1 mm, 1 mrad) | first 5 cm / 50 mrad departure from the exact run |
/// |---|---|---|
/// | white noise 1e-10 | 9.339 s (as exact) | none |
/// | white noise 1e-8 | not settled | 6.2 s |
/// | white noise 1e-7, 1e-6, 1e-5, 1e-4, 5e-4 | not settled | 0.15 .. 0.28 s |
/// | constant bias 1e-6 or 1e-3 | not settled | 0.08 .. 0.1 s |
/// | quantum 1e-6 or 1e-4 | not settled | 0.17 .. 0.23 s |
///
/// What is asserted: at 1e-10 the loop tracks as the exact one (settled before 15 s, within
/// 1 mm and 1 mrad over the last 5 s, thrust below 50 N); at 5e-4 (0.5 mm / 0.5 mrad) every
/// value of both FMUs stays finite for 20 s and the commanded thrust within thrust_max
/// (the allocation clamps it): a clean, bounded failure to track, not a numerical blow-up.
#[test]
fn measurement_noise_sensitivity_of_the_sensed_loop() {
    let tiny = run(
        Measurement::Sensed,
        Case {
            noise: 1e-10,
            seed: 1,
            ..Case::default()
        },
        20.0,
    );
    describe("sensed, noise 1e-10", &tiny);
    let t_s = tiny.t_settled.expect("settles");
    assert!(t_s < 15.0, "settled only at {t_s} s");
    assert!(tiny.ee_position_last < 1e-3 && tiny.ee_angle_last < 1e-3);
    assert!(tiny.max_thrust < 50.0);

    let clean = run(Measurement::Sensed, Case::default(), 20.0);
    let noisy = run(
        Measurement::Sensed,
        Case {
            noise: 5e-4,
            seed: 1,
            ..Case::default()
        },
        20.0,
    );
    describe("sensed, 0.5 mm / 0.5 mrad noise", &noisy);
    let departure = clean
        .xi
        .iter()
        .zip(&noisy.xi)
        .position(|(a, b)| (0..14).any(|i| (a[i] - b[i]).abs() > 0.05));
    eprintln!(
        "  first 5 cm / 50 mrad departure from the exact run after {:?} s",
        departure.map(|k| (k + 1) as f64 * H)
    );
    // run() asserts every value finite after every step.
    assert!(noisy.max_thrust <= 50.0, "{}", noisy.max_thrust);
}

/// A thruster failure in the loop with the exact measurement: thruster 3 (port surge) stuck
/// at zero force from t = 5 s. The controller is not told (its observer sees the loss in
/// `thrust_measured`, its allocation keeps using the thruster). Measured: the loop does not
/// recover (not settled at 20 s; over the last 5 s the end-effector is 1.7 m and 3.1 rad
/// from the set-point, the other thrusters saturated at 50 N): the controller has no fault
/// reconfiguration. Asserted: every value finite, the command within thrust_max, the failure
/// logged once.
#[test]
fn a_stuck_thruster_in_the_loop() {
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
    assert!(r.max_thrust <= 50.0);
    assert_eq!(
        r.warnings
            .iter()
            .filter(|w| w.starts_with("thruster 3 (") && w.contains("failed at t = 5 s"))
            .count(),
        1
    );
}
