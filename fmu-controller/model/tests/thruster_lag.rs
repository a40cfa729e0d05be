//! Thruster lag (issue 10, item 3): the default scenario (the system files'
//! scenario and controller settings, as in `smooth_thrust.rs`) against the
//! dynamics crate's plant with a first-order thruster lag, 30 s at 1 ms, in
//! both master orderings.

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
    failed: Option<String>,
}

/// The default scenario's closed loop with the plant's lag `t_plant` [s];
/// `jacobi`: the plant gets the controller's previous output.
fn run(settings: ControllerSettings, t_plant: f64, jacobi: bool) -> Outcome {
    let (xi0, sp) = default_scenario();
    let robot = Robot::new(&Params {
        thruster_time_constant: t_plant,
        ..Params::default()
    })
    .unwrap();
    let mut ctl = Controller::new(settings).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(&xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = Vector3::zeros();
    let mut inputs = PlantInputs::zero();
    let n = (T_END / H).round() as usize;
    // Per step: time, ee inside the band, |xi - xi_d|.
    let mut rows: Vec<(f64, bool, Vec14)> = Vec::with_capacity(n);
    let (mut max_applied, mut max_commanded) = (0.0f64, 0.0f64);
    let mut failed = None;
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
        rows.push((
            k as f64 * H,
            dp <= 1e-3 && da <= 1e-3,
            (xi - st.reference.xi_d).abs(),
        ));
        let applied = if jacobi { previous } else { out };
        max_commanded = max_commanded.max(applied.tau_thr.amax());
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
    let n5 = rows.len().saturating_sub((5.0 / H) as usize);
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
        failed,
    }
}

fn show(label: &str, o: &Outcome) {
    eprintln!(
        "{label}: t_s {:?} s, max applied {:.2} N, commanded {:.2} N, worst Table-3 ratio {:?}, \
         last 5 s max err {:.2e}{}",
        o.t_s,
        o.max_applied,
        o.max_commanded,
        o.worst_ratio,
        o.err_last5.amax(),
        o.failed
            .as_deref()
            .map(|f| format!(" FAILED {f}"))
            .unwrap_or_default()
    );
}

/// Where the controller stands against a first-order thruster lag in the
/// plant (issue: "The controller for the real robot", thruster dynamics; the
/// controller does not model the lag yet). Measured, both orderings, 30 s:
/// no lag settles at 9.339 s with 24.6 N; 2 ms still settles (9.32-9.36 s)
/// with commands up to 37.4 N; from 5 ms on the loop does not settle and the
/// commands sit at the 50 N limit (README, Caveats). What this test pins:
/// the cases that settle keep settling within 0.1 s of those times, and the
/// cases that do not stay safe: no failure, every force finite and within
/// thrust_max, the state bounded (the loop's own divergence check never
/// fires). When the lag is handled, the second half of this test is the one
/// to turn into "settles".
#[test]
fn thruster_lag_envelope() {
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
        show(&format!("plant lag {tp} s, {ord}"), &o);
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
