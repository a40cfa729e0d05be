//! Thruster lag (issue 10, item 3): the default scenario (the system files'
//! scenario and controller settings, as in `smooth_thrust.rs`) against the
//! dynamics crate's plant with a first-order thruster lag, 30 s at 1 ms, in
//! both master orderings: without the controller's lag model (the paper's
//! controller, `thruster_time_constant` = 0) and with it, matched and 2x
//! mismatched (fmu-controller/README.md, "Thruster lag").
//! `cargo test --release -p aiauv-controller-model --test thruster_lag -- --nocapture`
//! prints every case.

use aiauv_controller_model::controller::{Controller, ControllerSettings, MeasuredForces};
use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::Vec14;
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::Vector3;

mod common;

use common::{default_scenario, system_settings, xi_of};

const H: f64 = 1e-3;
const T_END: f64 = 30.0;

/// Paper Table 3, after settling (x y z phi theta psi q1..q8).
const TABLE3_AFTER: [f64; 14] = [
    4.2240e-4, 3.3649e-4, 0.0023, 0.0043, 0.0023, 2.5682e-7, 1.8732e-7, 1.7646e-7, 3.0269e-7,
    1.3706e-7, 2.3196e-7, 1.1751e-7, 2.1077e-7, 1.4460e-7,
];

/// What a run gives.
#[derive(Debug)]
struct Outcome {
    /// First time from which the end-effector stays within 1 mm and 1 mrad
    /// of the set-point to the end (None: never, or diverged).
    t_s: Option<f64>,
    /// Largest |thrust applied| and |thrust commanded| [N].
    max_applied: f64,
    max_commanded: f64,
    /// Largest after-settling |xi - xi_d| / Table 3's, over the 14 DOFs.
    worst_ratio: Option<f64>,
    /// Largest |xi - xi_d| per element over the last 5 s.
    err_last5: Vec14,
    /// Largest end-effector position [m] and angle [rad] error after t_s.
    ee_after: (f64, f64),
    /// Largest peak-to-peak [N] and total variation [N/s] of a commanded
    /// thrust over the last 5 s.
    pp_tv_last5: (f64, f64),
    failed: Option<String>,
    /// The output delay the controller ended with.
    delay: usize,
    /// The smallest and the largest output delay in use from the third step
    /// on (the first two cannot tell).
    delay_range: (usize, usize),
}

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
        Case::Roll => {
            let x0: [f64; 14] = xi0.as_slice().try_into().unwrap();
            let (p0, e0) = aiauv_dynamics::scenario::initial_ee_pose(&x0);
            sp = nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(p0[0], p0[1], p0[2]),
                aiauv_dynamics::kinematics::quaternion_from_euler(&Vector3::new(
                    e0[0] + 0.3,
                    e0[1],
                    e0[2],
                )),
            );
        }
    }
    let robot = Robot::new(&params).unwrap();
    let mut ctl = Controller::new(settings).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(&xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = Vector3::zeros();
    let mut inputs = PlantInputs::zero();
    inputs.current_ned = current;
    let n = (T_END / H).round() as usize;
    // Per step: time, ee inside the band, |xi - xi_d|.
    let mut rows: Vec<(f64, bool, Vec14, f64, f64)> = Vec::with_capacity(n);
    let mut thrust: Vec<[f64; 7]> = Vec::with_capacity(n);
    let (mut max_applied, mut max_commanded) = (0.0f64, 0.0f64);
    let mut failed = None;
    let mut delay_range = (usize::MAX, 0);
    for k in 0..n {
        let xi = xi_of(&s, &mut euler);
        let ee = robot.end_effector_pose(&s.rigid.config);
        let dp = (sp.translation.vector - ee.translation.vector).norm();
        let da = (sp.rotation * ee.rotation.inverse()).angle();
        let previous = *ctl.output();
        let measured = MeasuredForces {
            thrust: plant::applied_thrust(&robot, &s, &inputs),
            tau_q: plant::applied_joint_torque(&robot, &inputs),
        };
        max_applied = max_applied.max(measured.thrust.amax());
        let out = match ctl.step_with(&xi, &sp, Some(&measured), H) {
            Ok(o) => *o,
            Err(e) => {
                failed = Some(format!("controller at step {k}: {e}"));
                break;
            }
        };
        let st = ctl.state().expect("started");
        if k >= 2 {
            delay_range = (delay_range.0.min(st.delay), delay_range.1.max(st.delay));
        }
        rows.push((
            k as f64 * H,
            dp <= 1e-3 && da <= 1e-3,
            (xi - st.reference.xi_d).abs(),
            dp,
            da,
        ));
        let applied = if jacobi { previous } else { out };
        max_commanded = max_commanded.max(applied.tau_thr.amax());
        thrust.push(applied.tau_thr.into());
        inputs.tau_thr = applied.tau_thr;
        inputs.tau_q = applied.tau_q;
        if let Err(e) = plant::advance(&robot, &mut s, &inputs, H, H) {
            failed = Some(format!("plant at step {k}: {e:?}"));
            break;
        }
    }
    let complete = failed.is_none() && rows.len() == n;
    let t_s = match rows.iter().rposition(|r| !r.1) {
        None => Some(0.0),
        Some(i) if i + 1 < rows.len() && complete => Some(rows[i + 1].0),
        _ => None,
    };
    let worst_ratio = t_s.map(|ts| {
        let mut after = Vec14::zeros();
        for r in rows.iter().filter(|r| r.0 >= ts) {
            after = after.sup(&r.2);
        }
        (0..14)
            .map(|i| after[i] / TABLE3_AFTER[i])
            .fold(0.0, f64::max)
    });
    let ee_after = t_s.map_or((f64::NAN, f64::NAN), |ts| {
        rows.iter()
            .filter(|r| r.0 >= ts)
            .fold((0.0, 0.0), |(p, a), r| (r.3.max(p), r.4.max(a)))
    });
    let n5 = rows.len().saturating_sub((5.0 / H) as usize);
    let mut pp_tv_last5 = (0.0f64, 0.0f64);
    for i in 0..7 {
        let w = &thrust[n5.min(thrust.len())..];
        let (lo, hi) = w
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), f| {
                (l.min(f[i]), h.max(f[i]))
            });
        let tv: f64 = w.windows(2).map(|p| (p[1][i] - p[0][i]).abs()).sum::<f64>() / 5.0;
        pp_tv_last5 = (pp_tv_last5.0.max(hi - lo), pp_tv_last5.1.max(tv));
    }
    let mut err_last5 = Vec14::zeros();
    for r in &rows[n5..] {
        err_last5 = err_last5.sup(&r.2);
    }
    Outcome {
        t_s,
        max_applied,
        max_commanded,
        worst_ratio,
        err_last5,
        ee_after,
        pp_tv_last5,
        failed,
        delay: ctl.state().map_or(99, |st| st.delay),
        delay_range,
    }
}

fn show(label: &str, o: &Outcome) {
    eprintln!(
        "{label}: t_s {:?} s, max applied {:.2} N, commanded {:.2} N, worst Table-3 ratio {:?}, \
         last 5 s max err {:.2e} (element {}), ee after t_s {:.2e} m {:.2e} rad, thrust last 5 s p-p {:.3e} N \
         TV {:.3e} N/s, delay {} ({:?} from step 2){}",
        o.t_s,
        o.max_applied,
        o.max_commanded,
        o.worst_ratio,
        o.err_last5.amax(),
        o.err_last5.iamax() + 1,
        o.ee_after.0,
        o.ee_after.1,
        o.pp_tv_last5.0,
        o.pp_tv_last5.1,
        o.delay,
        o.delay_range,
        o.failed
            .as_deref()
            .map(|f| format!(" FAILED {f}"))
            .unwrap_or_default()
    );
}

/// Without the lag model (`thruster_time_constant` = 0, the default): the
/// paper's controller against a lagging plant. Measured, both orderings,
/// 30 s: no lag settles at 9.339 s with 24.6 N; 2 ms still settles
/// (9.32-9.36 s) with commands up to 37.4 N but 1000-1800x worse than
/// Table 3 after settling (1.7e-4 rad); 50 and 200 ms do not settle, the
/// commands sit at the 50 N limit and the errors over the last 5 s are
/// 1.6-4.1 rad or m. What this test pins: the cases that settle keep settling
/// within 0.1 s of those times, and the cases that do not stay safe: no
/// failure, every force finite and within thrust_max.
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
        assert!(
            o.max_commanded <= 50.0 && o.max_applied <= 50.0,
            "lag {tp} {ord}"
        );
        if tp <= 0.002 {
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
            assert!(o.err_last5.iter().all(|e| e.is_finite()), "lag {tp} {ord}");
        }
    }
}

/// The requirement (issue 10, item 3): with the plant's thruster lag at 50,
/// 100 and 200 ms and the controller's `thruster_time_constant` equal to it,
/// half of it or twice it, in both orderings, the end-effector settles
/// within 1 mm and 1 mrad within 30 s with every thruster force within 50 N.
///
/// Measured (18 runs, this revision): t_s 9.339-9.363 s in every case but the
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
        assert!(o.max_applied <= 20.0, "{case}: {} N", o.max_applied);
        assert!(
            o.err_last5.iter().all(|e| e.is_finite()) && o.err_last5.amax() <= 3e-5,
            "{case}: {:e}",
            o.err_last5.amax()
        );
        assert!(
            o.pp_tv_last5.0 <= 0.03 && o.pp_tv_last5.1 <= 6e-3,
            "{case}: p-p {} N, TV {} N/s",
            o.pp_tv_last5.0,
            o.pp_tv_last5.1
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

/// Not a test: the study behind the README's "Thruster lag" numbers. Plant
/// lags from `PLANTS` (comma-separated seconds, default 0.05,0.1,0.2), the
/// controller's time constant each times `RATIOS` (default 0.5,1,2) or
/// `CONTROLLER` seconds when set, both orderings; `CASE` = current, heavy or
/// roll for the disturbances of master_runs.rs:
/// `PLANTS=0.002,0.005 cargo test --release -p aiauv-controller-model --test thruster_lag lag_study -- --ignored --nocapture`
#[test]
#[ignore]
fn lag_study() {
    let list = |name: &str, default: &str| -> Vec<f64> {
        std::env::var(name)
            .unwrap_or_else(|_| default.to_string())
            .split(',')
            .map(|x| x.trim().parse().expect("a number"))
            .collect()
    };
    let fixed: Option<f64> = std::env::var("CONTROLLER").ok().map(|c| c.parse().unwrap());
    let case = match std::env::var("CASE").as_deref() {
        Ok("current") => Case::Current,
        Ok("heavy") => Case::Heavy,
        Ok("roll") => Case::Roll,
        _ => Case::Default,
    };
    let mut handles = vec![];
    for tp in list("PLANTS", "0.05,0.1,0.2") {
        for ratio in list("RATIOS", "0.5,1,2") {
            for jacobi in [false, true] {
                let tc = fixed.unwrap_or(tp * ratio);
                handles.push(std::thread::spawn(move || {
                    let settings = ControllerSettings {
                        thruster_time_constant: tc,
                        ..system_settings()
                    };
                    (tp, tc, jacobi, run_case(settings, tp, jacobi, case))
                }));
            }
        }
    }
    for h in handles {
        let (tp, tc, jacobi, o) = h.join().unwrap();
        let ord = if jacobi { "Jacobi" } else { "Gauss-Seidel" };
        show(
            &format!("{case:?}: plant lag {tp} s, controller {tc} s, {ord}"),
            &o,
        );
    }
}
