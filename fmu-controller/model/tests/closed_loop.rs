//! Closed loop: the controller against the dynamics crate's plant integrator
//! (`aiauv_dynamics::plant::advance`, RK4), exchanged every 1 ms as a
//! co-simulation master would. Shows that the chain IK -> observer -> STA ->
//! control law -> allocation makes the real plant track the reference and the
//! end-effector reach its set-point, with the thrusters inside +-50 N and
//! never saturating; that divergence is detected by the loop itself; that the
//! anti-windup acts; and the step study the README quotes.

use aiauv_controller_model::controller::{
    AntiWindup, Controller, ControllerSettings, Discretization, ForceSource, MeasuredForces,
    StepError, Vec15, detect_delay,
};
use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::Vec14;
use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::{Isometry3, Translation3, Vector3};

mod common;

use common::xi_of;

pub struct Report {
    /// max |xi - xi_d| per element over the last `settled` seconds.
    pub max_err_settled: Vec14,
    /// max |xi - xi_d| per element over the whole run.
    pub max_err: Vec14,
    pub ee_error_final: f64,
    pub max_thrust: f64,
    pub max_joint_torque: f64,
    pub max_alpha: f64,
    /// The controller's output delay at the end (configured or detected).
    pub delay: usize,
    /// Steps on which the allocation saturated a thruster.
    pub saturated_steps: usize,
    /// Every thrust applied to the plant was finite.
    pub thrust_finite: bool,
    /// Largest |v| of the STA integrator over the run.
    pub max_v: f64,
    /// How often the measured forces echoed the last output (0), the one
    /// before (1) or neither / both (2), by the controller's own test
    /// ([`detect_delay`]), evaluated by the loop before every step.
    pub echoes: [usize; 3],
    /// How the run ended early, if it did.
    pub diverged: Option<Divergence>,
}

/// Beyond this |xi - xi_d| (m or rad) the loop counts as diverged: 1000x the
/// largest error of any converging case here (the default scenario's roll,
/// 6.4e-3 rad; the bent start's whole-run errors are ~1e-3).
pub const DIVERGENCE_BOUND: f64 = 1.0;

/// Why a run stopped before its end, detected by the loop itself.
#[derive(Clone, Debug, PartialEq)]
pub enum Divergence {
    /// |xi - xi_d| beyond [`DIVERGENCE_BOUND`] at step `step`.
    Bound { step: usize, err: f64 },
    /// The controller refused the step (non-finite input or internal value).
    Controller { step: usize, error: StepError },
    /// The plant integrator failed (non-finite state).
    Plant { step: usize, error: String },
}

impl Divergence {
    pub fn step(&self) -> usize {
        match self {
            Divergence::Bound { step, .. }
            | Divergence::Controller { step, .. }
            | Divergence::Plant { step, .. } => *step,
        }
    }
}

fn stack(m: &MeasuredForces) -> Vec15 {
    let mut v = Vec15::zeros();
    v.fixed_rows_mut::<7>(0).copy_from(&m.thrust);
    v.fixed_rows_mut::<8>(7).copy_from(&m.tau_q);
    v
}

/// The time grid of a run: `t_end` seconds with communication step `h`, the
/// errors after settling taken over the last `settled` seconds.
#[derive(Clone, Copy, Debug)]
pub struct Schedule {
    pub h: f64,
    pub t_end: f64,
    pub settled: f64,
}

/// 20 s at 1 ms, the last 5 s counted as settled.
pub const RUN_1MS: Schedule = Schedule {
    h: 1e-3,
    t_end: 20.0,
    settled: 5.0,
};

/// Runs the `schedule`. `jacobi`: the plant receives the controller's
/// previous output (one extra step of delay), as with a Jacobi master;
/// otherwise Gauss-Seidel (controller first).
pub fn run(
    xi0: &Vec14,
    setpoint: &Isometry3<f64>,
    settings: ControllerSettings,
    plant_params: &Params,
    schedule: Schedule,
    jacobi: bool,
) -> Report {
    let Schedule { h, t_end, settled } = schedule;
    // These tests study the chain observer -> STA -> allocation from this
    // file's bent start, whose bend |q| = 0.485 rad is just below the IK bend
    // barrier's default ik_bend_min = 0.5: with the barrier on, the base
    // would also carry out a small null-space bending motion. The barrier is
    // off here so the numbers (and the README's step study) isolate the
    // chain; large_setpoints.rs covers the barrier.
    let mut settings = settings;
    settings.reference.bend_gain = 0.0;
    let robot = Robot::new(plant_params).unwrap();
    let mut ctl = Controller::new(settings).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = xi0.fixed_rows::<3>(3).into_owned();
    let mut inputs = PlantInputs::zero();
    let mut rep = Report {
        max_err_settled: Vec14::zeros(),
        max_err: Vec14::zeros(),
        ee_error_final: 0.0,
        max_thrust: 0.0,
        max_joint_torque: 0.0,
        max_alpha: 0.0,
        delay: 0,
        saturated_steps: 0,
        thrust_finite: true,
        max_v: 0.0,
        echoes: [0; 3],
        diverged: None,
    };
    let n = (t_end / h).round() as usize;
    let n_settled = ((t_end - settled) / h).round() as usize;
    for k in 0..n {
        let xi = xi_of(&s, &mut euler);
        if let Some(st) = ctl.state() {
            let err = (xi - st.reference.xi_d).abs();
            rep.max_err = rep.max_err.sup(&err);
            if k >= n_settled {
                rep.max_err_settled = rep.max_err_settled.sup(&err);
            }
            // NaN-safe: a NaN error counts as beyond the bound.
            let worst = err.iter().fold(
                0.0_f64,
                |m, &e| if e.is_nan() { f64::INFINITY } else { m.max(e) },
            );
            if worst > DIVERGENCE_BOUND {
                rep.diverged = Some(Divergence::Bound {
                    step: k,
                    err: worst,
                });
                break;
            }
        }
        let previous = *ctl.output();
        // What the plant applied over the step just ended, as the plant FMU
        // reports it (thrust_applied, tau_q_applied); used by the controller
        // only with ForceSource::Measured.
        let measured = MeasuredForces {
            thrust: plant::applied_thrust(&robot, &s, &inputs),
            tau_q: inputs.tau_q,
        };
        if let Some(st) = ctl.state() {
            let echo = detect_delay(&stack(&measured), &st.sent);
            rep.echoes[echo.unwrap_or(2)] += 1;
        }
        let out = match ctl.step_with(&xi, setpoint, Some(&measured), h) {
            Ok(out) => *out,
            Err(error) => {
                rep.diverged = Some(Divergence::Controller { step: k, error });
                break;
            }
        };
        rep.saturated_steps += usize::from(out.allocation_status.saturated);
        let applied = if jacobi { previous } else { out };
        inputs.tau_thr = applied.tau_thr;
        inputs.tau_q = applied.tau_q;
        rep.thrust_finite &= applied.tau_thr.iter().all(|f| f.is_finite());
        rep.max_thrust = rep.max_thrust.max(applied.tau_thr.amax());
        rep.max_joint_torque = rep.max_joint_torque.max(applied.tau_q.amax());
        let sta = &ctl.state().unwrap().sta;
        rep.max_alpha = rep.max_alpha.max(sta.alpha.amax());
        rep.max_v = rep.max_v.max(sta.v.amax());
        if let Err(e) = plant::advance(&robot, &mut s, &inputs, h, h) {
            rep.diverged = Some(Divergence::Plant {
                step: k,
                error: format!("{e:?}"),
            });
            break;
        }
    }
    let xi = xi_of(&s, &mut euler);
    let e = ctl.ee_error(&xi, setpoint);
    rep.ee_error_final = e.amax();
    rep.delay = ctl.state().unwrap().delay;
    rep
}

pub fn bent_start() -> Vec14 {
    let mut xi = Vec14::zeros();
    xi[2] = 5.0;
    let q = [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0];
    xi.fixed_rows_mut::<8>(6).copy_from_slice(&q);
    xi
}

/// The bent start and its set-point 0.4 m and 0.16 rad away, the case of
/// most tests here.
pub fn bent_case() -> (Vec14, Isometry3<f64>) {
    let xi0 = bent_start();
    let sp = setpoint_from(
        &xi0,
        Vector3::new(0.3, 0.2, 0.1),
        Vector3::new(0.0, 0.05, 0.15),
    );
    (xi0, sp)
}

pub fn setpoint_from(xi0: &Vec14, dp: Vector3<f64>, euler_offset: Vector3<f64>) -> Isometry3<f64> {
    let robot = Robot::new(&Params::default()).unwrap();
    let ee = robot.end_effector_pose(&config_from_xi(xi0));
    let e0 = euler_from_quaternion(&ee.rotation, None);
    Isometry3::from_parts(
        Translation3::from(ee.translation.vector + dp),
        quaternion_from_euler(&(e0 + euler_offset)),
    )
}

fn print(name: &str, r: &Report) {
    eprintln!(
        "{name}: settled max |xi - xi_d| = {:.3e} (base pos {:.3e} m, base angles {:.3e} rad, joints {:.3e} rad); \
         whole run {:.3e}; final ee error {:.3e}; max thrust {:.2} N; max joint torque {:.2} N m; max alpha {:.2}; \
         max |v| {:.3}; saturated steps {}; echoes {:?}; diverged {:?}",
        r.max_err_settled.amax(),
        r.max_err_settled.fixed_rows::<3>(0).amax(),
        r.max_err_settled.fixed_rows::<3>(3).amax(),
        r.max_err_settled.fixed_rows::<8>(6).amax(),
        r.max_err.amax(),
        r.ee_error_final,
        r.max_thrust,
        r.max_joint_torque,
        r.max_alpha,
        r.max_v,
        r.saturated_steps,
        r.echoes,
        r.diverged
    );
    eprintln!(
        "  settled per element: {:.2e}",
        r.max_err_settled.transpose()
    );
}

/// The straight start (level at the origin, head tip at x = 2.99 m) and a
/// set-point 0.3 m forward, 0.3 m to starboard, 0.2 m down and 0.2 rad to
/// starboard (the FMUs' defaults before they became the bent scenario's).
fn straight_case() -> (Vec14, Isometry3<f64>) {
    let p = [3.29, 0.3, 0.2];
    let e = [0.0, 0.0, 0.2];
    let sp = Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        quaternion_from_euler(&Vector3::new(e[0], e[1], e[2])),
    );
    (Vec14::zeros(), sp)
}

#[test]
fn tracking_converges_from_a_bent_start() {
    let (xi0, sp) = bent_case();
    let r = run(
        &xi0,
        &sp,
        ControllerSettings::default(),
        &Params::default(),
        RUN_1MS,
        false,
    );
    print("bent start, Gauss-Seidel, h = 1 ms", &r);
    // Measured 1.83e-8 m (base), 6.8e-9 rad (base angles), 1.57e-8 rad
    // (joints) over the last 5 s; the paper's Table 3 reports 4e-4 m / 2e-3 rad /
    // 3e-7 rad after settling. The bounds leave a factor ~30 for other
    // machines' and model revisions' rounding.
    assert_tracks_bent_case(&r);
    // The reference starts at the measured state and the IK converges: the
    // head tip reaches the set-point (0.4 m, 0.16 rad away) to 5e-6.
    assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
    // The paper's claim: the thrusters stay below 50 N, here without ever
    // saturating. (max_thrust alone cannot show it: the allocation clamps to
    // 50 N and f64::max drops a NaN.) Measured peak 39.29 N (43.32 N before
    // the exact input prediction); the bound leaves 1.7 N (4 %) for other
    // machines' rounding and small model revisions.
    assert_converged(&r);
    assert_eq!(r.saturated_steps, 0, "the allocation saturated");
    assert!(r.max_thrust < 41.0, "thrust {}", r.max_thrust);
}

/// The settled bounds of [`tracking_converges_from_a_bent_start`].
fn assert_tracks_bent_case(r: &Report) {
    let e = &r.max_err_settled;
    assert!(
        e.fixed_rows::<3>(0).amax() < 6e-7,
        "base {:e}",
        e.fixed_rows::<3>(0).amax()
    );
    assert!(
        e.fixed_rows::<3>(3).amax() < 3e-7,
        "angles {:e}",
        e.fixed_rows::<3>(3).amax()
    );
    assert!(
        e.fixed_rows::<8>(6).amax() < 5e-7,
        "joints {:e}",
        e.fixed_rows::<8>(6).amax()
    );
}

/// The run reached its end (no divergence detected by the loop) and every
/// thrust it applied was finite.
fn assert_converged(r: &Report) {
    assert_eq!(r.diverged, None);
    assert!(r.thrust_finite, "a non-finite thrust was applied");
    assert!(r.max_thrust.is_finite() && r.max_joint_torque.is_finite());
}

/// Measured forces and the delay detected from them: the shipped system
/// files' setting.
fn detecting() -> ControllerSettings {
    ControllerSettings {
        force_source: ForceSource::Measured,
        output_delay_steps: None,
        ..ControllerSettings::default()
    }
}

#[test]
fn jacobi_master_ordering_converges_as_well_as_gauss_seidel() {
    // One more step of delay in the loop (the plant gets the output computed
    // from the previous measurement). Configured (own outputs, delay 1) and
    // detected from the measured forces: both predict sigma one step ahead.
    let (xi0, sp) = bent_case();
    let configured = ControllerSettings {
        output_delay_steps: Some(1),
        ..ControllerSettings::default()
    };
    for (name, s) in [("configured", configured), ("detected", detecting())] {
        let r = run(&xi0, &sp, s, &Params::default(), RUN_1MS, true);
        print(&format!("bent start, Jacobi, h = 1 ms, delay {name}"), &r);
        // Computed by the loop, not configured: on every step after the
        // first the plant's forces echoed the output before the last one
        // (delay 1), never the last one.
        let n = (RUN_1MS.t_end / RUN_1MS.h).round() as usize;
        assert_eq!(r.echoes, [0, n - 1, 0], "echoes {:?}", r.echoes);
        assert_eq!(r.delay, 1);
        // The Gauss-Seidel bounds of tracking_converges_from_a_bent_start
        // (measured 1.83e-8 m, 9.3e-9 rad, 1.59e-8 rad).
        assert_tracks_bent_case(&r);
        assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
        // Measured 39.29 N (configured and detected; 39.85 and 39.52 N before
        // the exact input prediction), never saturated; 41 N leaves 1.7 N.
        assert_converged(&r);
        assert_eq!(r.saturated_steps, 0, "the allocation saturated");
        assert!(r.max_thrust < 41.0, "thrust {}", r.max_thrust);
    }
    // Without the prediction and the right force, the loop is what a
    // Gauss-Seidel-tuned controller meets in a Jacobi master. Before the
    // observer predicted the held input exactly it diverged (at step 301,
    // t = 0.301 s, after 220 saturated steps; libcosim did within 0.2 s).
    // Now the observer no longer feeds the command back into x3_hat, and the
    // uncompensated loop converges too, only worse: measured 1.22e-6 rad
    // settled (66x the compensated 1.83e-8) with the thrust touching its
    // 50 N limit on 2 steps. Bounds: no divergence, at least 20x worse than
    // compensated, a peak above 45 N.
    let r = run(
        &xi0,
        &sp,
        ControllerSettings::default(),
        &Params::default(),
        RUN_1MS,
        true,
    );
    print("bent start, Jacobi, uncompensated", &r);
    assert_converged(&r);
    assert!(
        r.max_err_settled.amax() > 20.0 * 1.83e-8,
        "settled {:e}",
        r.max_err_settled.amax()
    );
    assert!(r.max_thrust > 45.0, "thrust {}", r.max_thrust);
}

#[test]
fn gauss_seidel_with_measured_forces_detects_no_delay() {
    let (xi0, sp) = bent_case();
    let r = run(&xi0, &sp, detecting(), &Params::default(), RUN_1MS, false);
    print("bent start, Gauss-Seidel, measured forces", &r);
    assert_eq!(r.delay, 0);
    // The measured force differs from the controller's own record only by
    // T(q) taken at the new sample instead of the old (measured: joints
    // 1.565e-8 rad either way): the bounds of
    // tracking_converges_from_a_bent_start hold.
    assert_tracks_bent_case(&r);
    assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
    // Delay 0 computed from the forces on every step after the first.
    let n = (RUN_1MS.t_end / RUN_1MS.h).round() as usize;
    assert_eq!(r.echoes, [n - 1, 0, 0], "echoes {:?}", r.echoes);
    // Measured 39.29 N (43.25 N before), never saturated: the bound of the
    // bent start.
    assert_converged(&r);
    assert_eq!(r.saturated_steps, 0, "the allocation saturated");
    assert!(r.max_thrust < 41.0, "thrust {}", r.max_thrust);
}

#[test]
fn tracking_from_the_straight_start() {
    // Straight, level, at the origin (`straight_case`). Straight, the
    // thrusters cannot roll: roll is tracked only as the IK bends the body
    // (damped allocation at first), so the roll error is the largest one.
    let (xi0, sp) = straight_case();
    let r = run(
        &xi0,
        &sp,
        ControllerSettings::default(),
        &Params::default(),
        RUN_1MS,
        false,
    );
    print("straight start", &r);
    // Measured: roll 6.4e-3 rad, everything else < 6e-4 over the last 5 s;
    // the head tip 6e-3 from the set-point at 20 s (still converging).
    assert!(r.max_err_settled.amax() < 2e-2);
    assert!(r.max_err_settled.fixed_rows::<3>(0).amax() < 1e-3);
    assert!(r.ee_error_final < 2e-2, "ee error {}", r.ee_error_final);
    // The README's numbers, measured: roll 6.45e-3 rad, peak thrust 23.08 N
    // (26.62 N before the exact input prediction; the observer's start from
    // the model keeps it from saturating), alpha winding up to 69.56 on the
    // unactuated roll. Bounds: 10 % around the measured values (the README
    // quotes two digits).
    assert_converged(&r);
    assert_eq!(r.saturated_steps, 0, "the allocation saturated");
    assert!(
        r.max_err_settled[3] < 7.1e-3,
        "roll {}",
        r.max_err_settled[3]
    );
    assert!(r.max_thrust < 25.4, "thrust {}", r.max_thrust);
    assert!((63.0..77.0).contains(&r.max_alpha), "alpha {}", r.max_alpha);
}

#[test]
fn robust_to_a_wrong_model() {
    // The controller believes in 20 % less transverse added mass and 10 %
    // lighter links than the plant has: F of eq (12) absorbs the difference.
    let (xi0, sp) = bent_case();
    let mut s = ControllerSettings::default();
    s.params.added_mass_ca = 0.8;
    s.params.rho *= 0.9;
    let r = run(&xi0, &sp, s, &Params::default(), RUN_1MS, false);
    print("wrong model", &r);
    // Measured 1.83e-8 (1.8e-6 before the exact input prediction); the bound
    // leaves a factor ~30.
    assert!(
        r.max_err_settled.amax() < 6e-7,
        "settled {:e}",
        r.max_err_settled.amax()
    );
    assert!(r.ee_error_final < 1e-3);
    // Measured 39.29 N (39.96 N before), never saturated; 41 N leaves 1.7 N.
    assert_converged(&r);
    assert_eq!(r.saturated_steps, 0, "the allocation saturated");
    assert!(r.max_thrust < 41.0, "thrust {}", r.max_thrust);
}

#[test]
fn anti_windup_keeps_the_saturated_loop_tracking() {
    // The bent case with the thrust limit lowered from 50 N to 30 N, below
    // the steady demand of that shape (about 33 N: at 35 N the redundant
    // allocation still tracks to 1.8e-8 with or without the anti-windup,
    // which then has nothing to do). At 30 N the allocation saturates on
    // most steps and neither run can hold the pose; what the anti-windup
    // decides is how much is lost. Measured with it: alpha held at its start
    // 1.0, joint torques at most 5.81 N m, whole-run max error 0.184 rad
    // (yaw; roll below 1e-6), final end-effector error 0.53 m. Without it:
    // alpha winds up to 2.60, the joint torque demand to 5000 N m (the joint
    // limits are moved out of the way here, so thrust saturation alone is
    // tested), whole-run error 0.75 rad, final end-effector error 4.0 m.
    // Bounds: 1.5x the levels with it; for the run without it, half the
    // measured ratios (alpha 2.6x, torque 860x, error 4.1x, ee 7.5x).
    let (xi0, sp) = bent_case();
    let limited = |anti_windup: bool| {
        let mut s = ControllerSettings {
            anti_windup: if anti_windup {
                AntiWindup::BackCalculation
            } else {
                AntiWindup::Off
            },
            ..ControllerSettings::default()
        };
        s.allocation.thrust_max = 30.0;
        s.allocation.tau_q_max = aiauv_dynamics::Joints::repeat(1e300);
        let plant = Params {
            tau_q_max: [1e300; 8],
            ..Params::default()
        };
        run(&xi0, &sp, s, &plant, RUN_1MS, false)
    };
    let on = limited(true);
    let off = limited(false);
    print("thrust_max 30 N, anti-windup", &on);
    print("thrust_max 30 N, no anti-windup", &off);
    for r in [&on, &off] {
        assert!(
            r.saturated_steps > 10_000,
            "saturated {}",
            r.saturated_steps
        );
        assert!(r.thrust_finite && r.max_thrust <= 30.0);
    }
    assert_eq!(on.diverged, None);
    assert!(on.max_alpha <= 1.0 + 1e-12, "alpha {}", on.max_alpha);
    assert!(
        on.max_joint_torque < 8.7,
        "joint torque {}",
        on.max_joint_torque
    );
    assert!(
        on.max_err.amax() < 0.28,
        "whole run {:e}",
        on.max_err.amax()
    );
    assert!(on.ee_error_final < 0.8, "final ee {:e}", on.ee_error_final);
    assert!(
        off.max_alpha > 1.3 * on.max_alpha,
        "alpha {}",
        off.max_alpha
    );
    assert!(
        off.max_joint_torque > 430.0 * on.max_joint_torque,
        "joint torque {}",
        off.max_joint_torque
    );
    assert!(off.max_err.amax() > 2.0 * on.max_err.amax());
    assert!(off.ee_error_final > 3.7 * on.ee_error_final);
}

/// The step study behind the default communication step (README, "Caveats"):
/// the bent case in Gauss-Seidel, max |xi - xi_d| over the last 5 s against
/// the communication step, implicit (default) and forward Euler.
///
/// `(h, settled error, peak thrust)` as measured; the README quotes them to
/// two digits. Each run must land within 20 % of its error (a change of the
/// controller that makes the README wrong fails here; rounding differences
/// between machines are orders of magnitude smaller) and within 1 N of its
/// thrust, never saturating; forward Euler must diverge, detected by the
/// loop's bound, within 1 s at every step (measured: 0.04 s at 4 ms, 0.17,
/// 0.16, 0.33, 0.36 s, and 0.66 s at 0.1 ms).
/// The error is first order in h, 1.8e-5 h.
const STEP_STUDY: [(f64, f64, f64); 6] = [
    (4e-3, 7.396e-8, 39.31),
    (2e-3, 3.668e-8, 39.30),
    (1e-3, 1.827e-8, 39.29),
    (5e-4, 9.114e-9, 39.29),
    (2e-4, 3.641e-9, 39.29),
    (1e-4, 1.820e-9, 39.29),
];

fn step_study(cases: std::ops::Range<usize>) {
    let (xi0, sp) = bent_case();
    for &(h, err, thrust) in &STEP_STUDY[cases] {
        let schedule = Schedule { h, ..RUN_1MS };
        let implicit = run(
            &xi0,
            &sp,
            ControllerSettings::default(),
            &Params::default(),
            schedule,
            false,
        );
        print(&format!("h = {h:e} s, implicit"), &implicit);
        assert_converged(&implicit);
        assert_eq!(implicit.saturated_steps, 0, "h = {h}: saturated");
        let e = implicit.max_err_settled.amax();
        assert!(
            (0.8 * err..1.2 * err).contains(&e),
            "h = {h}: settled error {e:e}, README {err:e}"
        );
        let f = implicit.max_thrust;
        assert!(
            (f - thrust).abs() < 1.0,
            "h = {h}: thrust {f}, README {thrust}"
        );
        let explicit = ControllerSettings {
            discretization: Discretization::Explicit,
            ..ControllerSettings::default()
        };
        let r = run(&xi0, &sp, explicit, &Params::default(), schedule, false);
        print(&format!("h = {h:e} s, explicit"), &r);
        match r.diverged {
            Some(Divergence::Bound { step, .. }) => {
                assert!(
                    step as f64 * h < 1.0,
                    "h = {h}: explicit diverged only at {} s",
                    step as f64 * h
                )
            }
            other => panic!("h = {h}: explicit, expected divergence, got {other:?}"),
        }
    }
}

/// The study's steps of 0.5 ms and more (about 0.7 s in release mode).
#[test]
fn step_study_coarse_steps() {
    step_study(0..4);
}

/// The study's 0.2 and 0.1 ms steps (about 3 s in release mode).
#[test]
fn step_study_fine_steps() {
    step_study(4..6);
}
