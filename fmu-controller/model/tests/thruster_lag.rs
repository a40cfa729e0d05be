//! Thruster lag: the default scenario (the system files'
//! scenario and controller settings, as in `smooth_thrust.rs`) against the
//! dynamics crate's plant with a first-order thruster lag, 30 s at 1 ms, in
//! both master orderings: without the controller's lag model (the paper's
//! controller, `thruster_time_constant` = 0) and with it, matched and 2x
//! mismatched (fmu-controller/README.md, "Thruster lag").
//! `cargo test --release -p aiauv-controller-model --test thruster_lag -- --nocapture`
//! prints every case.

use aiauv_controller_model::controller::ControllerSettings;
use aiauv_dynamics::Params;
use nalgebra::Vector3;

mod common;

use common::episode::{Conditions, Episode as Outcome, run_with};
use common::{default_scenario, setpoint_offset, system_settings};

const H: f64 = 1e-3;
const T_END: f64 = 30.0;

/// A departure from the default scenario: the disturbance groups of
/// master_runs.rs.
#[derive(Clone, Copy, Debug)]
enum Case {
    Default,
    /// 0.3 m/s current from 315 deg.
    Current,
    /// The plant 2 % heavy (buoyancy_ratio 0.98).
    Heavy,
    /// The set-point 0.3 rad in roll from the start pose.
    Roll,
}

/// The default scenario's closed loop with the plant's lag `t_plant` [s];
/// `jacobi`: the plant gets the controller's previous output.
fn run(settings: ControllerSettings, t_plant: f64, jacobi: bool) -> Outcome {
    run_case(settings, t_plant, jacobi, Case::Default)
}

fn run_case(settings: ControllerSettings, t_plant: f64, jacobi: bool, case: Case) -> Outcome {
    let (xi0, mut sp) = default_scenario();
    let mut params = Params {
        thruster_time_constant: t_plant,
        ..Params::default()
    };
    let mut current = Vector3::zeros();
    match case {
        Case::Default => {}
        Case::Current => {
            let a = 315f64.to_radians();
            current = Vector3::new(0.3 * a.cos(), 0.3 * a.sin(), 0.0);
        }
        Case::Heavy => params.buoyancy_ratio = 0.98,
        Case::Roll => sp = setpoint_offset(&xi0, [0.0; 3], [0.3, 0.0, 0.0]),
    }
    let conditions = Conditions {
        current,
        ..Conditions::default()
    };
    run_with(&xi0, &sp, settings, &params, H, T_END, jacobi, &conditions)
}

fn show(label: &str, o: &Outcome) {
    eprintln!(
        "{label}: t_s {:?} s, max applied {:.2} N, commanded {:.2} N, worst Table-3 ratio {:?}, \
         last 5 s max err {:.2e} (element {}), ee after t_s {:.2e} m {:.2e} rad, thrust last 5 s p-p {:.3e} N \
         TV {:.3e} N/s, delay {} ({:?} from step 2){}",
        o.t_s,
        o.max_thrust,
        o.max_commanded,
        o.worst_table3_ratio(),
        o.err_last5.amax(),
        o.err_last5.iamax() + 1,
        o.ee_after.map_or(f64::NAN, |e| e.0),
        o.ee_after.map_or(f64::NAN, |e| e.1),
        o.p2p_commanded_last5.amax(),
        o.tv_commanded_last5.amax(),
        o.delay,
        o.delay_range,
        o.failed
            .as_deref()
            .map(|f| format!(" FAILED {f}"))
            .unwrap_or_default()
    );
    println!(
        "{label}: saturated {} steps, last at {:?} s",
        o.saturated_steps, o.last_saturated
    );
}

/// Without the lag model (`thruster_time_constant` = 0, the default): the
/// paper's controller against a lagging plant. Measured, both orderings,
/// 30 s: no lag settles at 9.339 s with 24.6 N; 2 ms still settles
/// (9.32-9.36 s) with commands up to 37.4 N but 1000-1800x worse than
/// Table 3 after settling (1.7e-4 rad); 50 and 200 ms do not settle, the
/// commands sit at the 50 N limit and the errors over the last 5 s are
/// 1.6-4.1 rad or m. What this test pins: the cases that settle keep settling
/// within 0.1 s of those times without a clipped command, and the cases that
/// do not settle stay unsettled, clipped on most steps, and finite.
#[test]
fn without_the_lag_model() {
    let cases = [0.0, 0.002, 0.05, 0.2];
    let handles: Vec<_> = cases
        .into_iter()
        .flat_map(|tp| [(tp, false), (tp, true)])
        .map(|(tp, jacobi)| {
            std::thread::spawn(move || (tp, jacobi, run(system_settings(), tp, jacobi)))
        })
        .collect();
    for h in handles {
        let (tp, jacobi, o) = h.join().unwrap();
        let ord = if jacobi { "Jacobi" } else { "Gauss-Seidel" };
        show(&format!("no lag model, plant lag {tp} s, {ord}"), &o);
        assert!(o.failed.is_none(), "lag {tp} {ord}: {:?}", o.failed);
        if tp <= 0.002 {
            assert_eq!(o.saturated_steps, 0, "lag {tp} {ord}: clipped steps");
            let t_s = o
                .t_s
                .unwrap_or_else(|| panic!("lag {tp} {ord}: did not settle"));
            assert!((t_s - 9.34).abs() < 0.1, "lag {tp} {ord}: t_s {t_s}");
            assert!(
                o.max_commanded < 41.0,
                "lag {tp} {ord}: {} N",
                o.max_commanded
            );
        } else {
            // Does not settle: the commands sit at the limits, the
            // allocation clipping on 95-97 % of the steps (measured 28 625 to
            // 28 971 of 30 000), and the run stays finite.
            assert!(o.t_s.is_none(), "lag {tp} {ord}: settled at {:?}", o.t_s);
            assert!(
                o.saturated_steps as f64 >= 0.8 * 30.0 / 1e-3,
                "lag {tp} {ord}: {} clipped steps",
                o.saturated_steps
            );
            assert!(o.err_last5.iter().all(|e| e.is_finite()), "lag {tp} {ord}");
        }
    }
}

/// The requirement: with the plant's thruster lag at 50,
/// 100 and 200 ms and the controller's `thruster_time_constant` equal to it,
/// half of it or twice it, in both orderings, the end-effector settles
/// within 1 mm and 1 mrad within 30 s with every thruster force within 50 N.
///
/// Measured (18 runs): t_s 9.339-9.363 s in every case but the
/// slowest loop (plant 200 ms, controller 400 ms: 9.398 s Gauss-Seidel,
/// 9.481 s Jacobi; no lag: 9.339 s); largest command 26.85 N (plant 100 ms,
/// controller 50 ms, Jacobi; no lag: 24.6 N), largest applied force 18.57 N;
/// largest |xi - xi_d| over the last 5 s 2.25e-5 rad (roll, plant 200 ms,
/// controller 400 ms, Jacobi), 9.0e-8 or less with the time constant matched;
/// every commanded thrust over the last 5 s within 1.94e-2 N peak to peak and
/// 3.9e-3 N/s total variation (the same slowest loop, still converging; 1e-4 N
/// and 5e-5 N/s or less elsewhere); the output delay detected from the joint
/// torques (0 Gauss-Seidel, 1 Jacobi). The bounds below leave 5-50 % margin.
#[test]
fn the_lag_model_settles_with_the_time_constant_matched_or_2x_off() {
    let mut handles = vec![];
    for tp in [0.05, 0.1, 0.2] {
        for ratio in [0.5, 1.0, 2.0] {
            for jacobi in [false, true] {
                handles.push(std::thread::spawn(move || {
                    let settings = ControllerSettings {
                        thruster_time_constant: tp * ratio,
                        ..system_settings()
                    };
                    (tp, ratio, jacobi, run(settings, tp, jacobi))
                }));
            }
        }
    }
    for h in handles {
        let (tp, ratio, jacobi, o) = h.join().unwrap();
        let ord = if jacobi { "Jacobi" } else { "Gauss-Seidel" };
        let case = format!("plant lag {tp} s, controller {} s, {ord}", tp * ratio);
        show(&case, &o);
        assert!(o.failed.is_none(), "{case}: {:?}", o.failed);
        let t_s = o.t_s.unwrap_or_else(|| panic!("{case}: did not settle"));
        assert!(t_s <= 10.0, "{case}: t_s {t_s} s");
        assert!(o.max_commanded <= 29.0, "{case}: {} N", o.max_commanded);
        assert!(o.max_thrust <= 20.0, "{case}: {} N", o.max_thrust);
        assert!(
            o.err_last5.iter().all(|e| e.is_finite()) && o.err_last5.amax() <= 3e-5,
            "{case}: {:e}",
            o.err_last5.amax()
        );
        assert!(
            o.p2p_commanded_last5.amax() <= 0.03 && o.tv_commanded_last5.amax() <= 6e-3,
            "{case}: p-p {} N, TV {} N/s",
            o.p2p_commanded_last5.amax(),
            o.tv_commanded_last5.amax()
        );
        let d = usize::from(jacobi);
        assert_eq!(
            o.delay_range,
            (d, d),
            "{case}: delay detected at every step"
        );
    }
}

/// The disturbances of master_runs.rs (a 0.3 m/s current from 315 deg, a 2 %
/// heavy plant, a set-point 0.3 rad in roll from the start pose) with the
/// plant's lag at 200 ms and the controller's matched, both orderings.
/// Measured: t_s 9.24 s (current), 9.53 / 9.61 s (heavy), 11.70 / 11.75 s
/// (roll; 9.45 s without lag); largest command 44.07 N (current; 44.5 N without
/// lag), 49.86 N (heavy, Jacobi; 48.0 N without lag), 40.80 N (roll). The
/// whole study (50, 100, 200 ms, the controller's T matched or 2x off) is in
/// the README; this test keeps the hardest lag. Bounds: settled by 12.5 s,
/// commands strictly below 50 N (at 50 N the demand was clipped).
#[test]
fn disturbances_settle_with_the_lag_model() {
    let handles: Vec<_> = [Case::Current, Case::Heavy, Case::Roll]
        .into_iter()
        .flat_map(|c| [(c, false), (c, true)])
        .map(|(c, jacobi)| {
            std::thread::spawn(move || {
                let settings = ControllerSettings {
                    thruster_time_constant: 0.2,
                    ..system_settings()
                };
                (c, jacobi, run_case(settings, 0.2, jacobi, c))
            })
        })
        .collect();
    for h in handles {
        let (c, jacobi, o) = h.join().unwrap();
        let case = format!("{c:?}, plant and controller lag 0.2 s, jacobi {jacobi}");
        show(&case, &o);
        assert!(o.failed.is_none(), "{case}: {:?}", o.failed);
        let t_s = o.t_s.unwrap_or_else(|| panic!("{case}: did not settle"));
        assert!(t_s <= 12.5, "{case}: t_s {t_s} s");
        assert!(o.max_commanded < 50.0, "{case}: {} N", o.max_commanded);
        assert!(o.err_last5.iter().all(|e| e.is_finite()), "{case}");
        let d = usize::from(jacobi);
        assert_eq!(
            o.delay_range,
            (d, d),
            "{case}: delay detected at every step"
        );
    }
}
