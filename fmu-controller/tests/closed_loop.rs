//! Closed loop: the controller against the dynamics crate's plant integrator
//! (`aiauv_dynamics::plant::advance`, RK4), exchanged every 1 ms as a
//! co-simulation master would. Shows that the chain IK -> observer -> STA ->
//! control law -> allocation makes the real plant track the reference and the
//! end-effector reach its set-point, with the thrusters inside +-50 N.

use aiauv_controller::controller::{Controller, ControllerSettings, ForceSource, MeasuredForces};
use aiauv_controller::reference::config_from_xi;
use aiauv_controller::types::Vec14;
use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::{Isometry3, Translation3, Vector3};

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
}

fn xi_of(s: &PlantState, euler: &mut Vector3<f64>) -> Vec14 {
    *euler = euler_from_quaternion(&s.rigid.config.orientation, Some(euler));
    let mut xi = Vec14::zeros();
    xi.fixed_rows_mut::<3>(0).copy_from(&s.rigid.config.eta1);
    xi.fixed_rows_mut::<3>(3).copy_from(euler);
    xi.fixed_rows_mut::<8>(6).copy_from(&s.rigid.config.q);
    xi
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
        }
        let previous = *ctl.output();
        // What the plant applied over the step just ended, as the plant FMU
        // reports it (thrust_applied, tau_q_applied); used by the controller
        // only with ForceSource::Measured.
        let measured = MeasuredForces {
            thrust: plant::applied_thrust(&robot, &s, &inputs),
            tau_q: inputs.tau_q,
        };
        let out = *ctl
            .step_with(&xi, setpoint, Some(&measured), h)
            .expect("controller step");
        let applied = if jacobi { previous } else { out };
        inputs.tau_thr = applied.tau_thr;
        inputs.tau_q = applied.tau_q;
        rep.max_thrust = rep.max_thrust.max(applied.tau_thr.amax());
        rep.max_joint_torque = rep.max_joint_torque.max(applied.tau_q.amax());
        rep.max_alpha = rep.max_alpha.max(ctl.state().unwrap().sta.alpha.amax());
        plant::advance(&robot, &mut s, &inputs, h, h).expect("plant step");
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
         whole run {:.3e}; final ee error {:.3e}; max thrust {:.2} N; max joint torque {:.2} N m; max alpha {:.2}",
        r.max_err_settled.amax(),
        r.max_err_settled.fixed_rows::<3>(0).amax(),
        r.max_err_settled.fixed_rows::<3>(3).amax(),
        r.max_err_settled.fixed_rows::<8>(6).amax(),
        r.max_err.amax(),
        r.ee_error_final,
        r.max_thrust,
        r.max_joint_torque,
        r.max_alpha
    );
    eprintln!(
        "  settled per element: {:.2e}",
        r.max_err_settled.transpose()
    );
}

fn default_scenario() -> (Vec14, Isometry3<f64>) {
    use aiauv_controller::model::{EE_SETPOINT_EULER_DEFAULT, EE_SETPOINT_POSITION_DEFAULT};
    let p = EE_SETPOINT_POSITION_DEFAULT;
    let e = EE_SETPOINT_EULER_DEFAULT;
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
    // Measured 4e-8 m (base), 1.4e-8 rad (base angles), 3.7e-7 rad (joints) over
    // the last 5 s; the paper's Table 3 reports 4e-4 m / 2e-3 rad / 3e-7 rad
    // after settling. The bounds leave a factor ~30 for other machines' and
    // model revisions' rounding, and are still at the paper's level.
    assert!(r.max_err_settled.fixed_rows::<3>(0).amax() < 1e-6);
    assert!(r.max_err_settled.fixed_rows::<3>(3).amax() < 1e-6);
    assert!(r.max_err_settled.fixed_rows::<8>(6).amax() < 1e-5);
    // The reference starts at the measured state and the IK converges: the
    // head tip reaches the set-point (0.4 m, 0.16 rad away) to 5e-6.
    assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
    // The paper's claim: the thrusters stay below 50 N (here without ever
    // saturating, measured 43 N).
    assert!(r.max_thrust < 50.0, "thrust {}", r.max_thrust);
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
        assert_eq!(r.delay, 1);
        // The Gauss-Seidel bounds of tracking_converges_from_a_bent_start.
        assert!(r.max_err_settled.fixed_rows::<3>(0).amax() < 1e-6);
        assert!(r.max_err_settled.fixed_rows::<3>(3).amax() < 1e-6);
        assert!(r.max_err_settled.fixed_rows::<8>(6).amax() < 1e-5);
        assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
        assert!(r.max_thrust < 50.0, "thrust {}", r.max_thrust);
    }
    // Without the prediction and the right force, the loop is what a
    // Gauss-Seidel-tuned controller meets in a Jacobi master: it diverges
    // (libcosim did, within 0.2 s, before the delay was handled).
    let r = std::panic::catch_unwind(|| {
        run(
            &xi0,
            &sp,
            ControllerSettings::default(),
            &Params::default(),
            Schedule {
                t_end: 2.0,
                ..RUN_1MS
            },
            true,
        )
    });
    match r {
        Err(_) => {}
        Ok(r) => assert!(
            r.max_err.amax() > 1e-2,
            "unexpectedly tolerated: {:.3e}",
            r.max_err.amax()
        ),
    }
}

#[test]
fn gauss_seidel_with_measured_forces_detects_no_delay() {
    let (xi0, sp) = bent_case();
    let r = run(&xi0, &sp, detecting(), &Params::default(), RUN_1MS, false);
    print("bent start, Gauss-Seidel, measured forces", &r);
    assert_eq!(r.delay, 0);
    // The measured force differs from the controller's own record only by
    // T(q) taken at the new sample instead of the old (measured: joints
    // 2.9e-7 rad against 3.7e-7 with the own record): the bounds of
    // tracking_converges_from_a_bent_start hold.
    assert!(r.max_err_settled.fixed_rows::<3>(0).amax() < 1e-6);
    assert!(r.max_err_settled.fixed_rows::<3>(3).amax() < 1e-6);
    assert!(r.max_err_settled.fixed_rows::<8>(6).amax() < 1e-5);
    assert!(r.ee_error_final < 1e-4, "ee error {}", r.ee_error_final);
    assert!(r.max_thrust < 50.0);
}

#[test]
fn default_scenario_from_the_straight_start() {
    // The plant's default start (straight, level, at the origin) and the
    // controller's default set-point. Straight, the thrusters cannot roll:
    // roll is tracked only as the IK bends the body (damped allocation at
    // first), so the roll error is the largest one.
    let (xi0, sp) = default_scenario();
    let r = run(
        &xi0,
        &sp,
        ControllerSettings::default(),
        &Params::default(),
        RUN_1MS,
        false,
    );
    print("default scenario (straight start)", &r);
    // Measured: roll 6.4e-3 rad, everything else < 6e-4 over the last 5 s;
    // the head tip 6e-3 from the set-point at 20 s (still converging).
    assert!(r.max_err_settled.amax() < 2e-2);
    assert!(r.max_err_settled.fixed_rows::<3>(0).amax() < 1e-3);
    assert!(r.ee_error_final < 2e-2, "ee error {}", r.ee_error_final);
    assert!(r.max_thrust <= 50.0);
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
    assert!(r.max_err_settled.amax() < 1e-4);
    assert!(r.ee_error_final < 1e-3);
    assert!(r.max_thrust <= 50.0);
}

/// The study behind the default communication step (README): tracking error
/// after settling vs step. `cargo test --release -p fmu-controller --test
/// closed_loop -- --ignored --nocapture`.
#[test]
#[ignore]
fn step_study() {
    let (xi0, sp) = bent_case();
    for h in [4e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4] {
        for (name, d) in [
            (
                "implicit",
                aiauv_controller::controller::Discretization::Implicit,
            ),
            (
                "explicit",
                aiauv_controller::controller::Discretization::Explicit,
            ),
        ] {
            let s = ControllerSettings {
                discretization: d,
                ..ControllerSettings::default()
            };
            let r = std::panic::catch_unwind(|| {
                let schedule = Schedule { h, ..RUN_1MS };
                run(&xi0, &sp, s, &Params::default(), schedule, false)
            });
            match r {
                Ok(r) => print(&format!("h = {h:e} s, {name}"), &r),
                Err(_) => eprintln!("h = {h:e} s, {name}: diverged"),
            }
        }
    }
}
