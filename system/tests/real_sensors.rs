//! The controller preset `real-sensors` with the plant preset `navigation-grade` in the sensed
//! loop (the two models driven through their `fmi2_export::Model` implementations,
//! Gauss-Seidel, 1 ms, 60 s, judged on the plant's true end-effector pose) under a 0.3 m/s
//! current from 8 headings (fmu-controller/README.md, "Real sensors"). The same loop through
//! the packaged FMUs is master/tests/master_runs.rs `a_navigation_grade_sensor_is_held_...`.

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::presets::{ParameterValue, Preset};
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_plant_model::PlantModel;
use aiauv_plant_model::presets::Preset as SensorPreset;
use aiauv_system::{CONTROLLER, Measurement, PLANT, Scenario, connections};
use fmi2_export::{Model, Values};
use nalgebra::Vector3;

mod common;

use common::{Warnings, exchange, scalar_links, vr};

const H: f64 = 1e-3;

fn apply(component: &str, v: &mut Values, params: &[(&'static str, ParameterValue)]) {
    for &(name, p) in params {
        let r = vr(component, name);
        match p {
            ParameterValue::Real(x) => v.real[r] = x,
            ParameterValue::Integer(x) => v.integer[r] = x,
            ParameterValue::Boolean(x) => v.boolean[r] = x,
        }
    }
}

/// (settling time into 5 mm / 5 mrad, the last entry; largest position and orientation
/// error over the last 10 s; largest peak-to-peak of a thruster command over the last 10 s).
fn run(
    current: [f64; 2],
    seconds: f64,
    sensor: Option<SensorPreset>,
    extra: impl Fn(&mut Values, &mut Values),
) -> (Option<f64>, f64, f64, f64) {
    let links = scalar_links(connections(Measurement::Sensed).iter());
    let (mut plant, mut controller) = (PlantModel::new(), ControllerModel::new());
    let mut pv = fmi2_export::instance::start_values(PlantModel::info());
    let mut cv = fmi2_export::instance::start_values(ControllerModel::info());
    if let Some(sensor) = sensor {
        apply(PLANT, &mut pv, &sensor.parameters());
    }
    apply(CONTROLLER, &mut cv, &Preset::RealSensors.parameters());
    pv.real[vr(PLANT, "current_ned[1]")] = current[0];
    pv.real[vr(PLANT, "current_ned[2]")] = current[1];
    extra(&mut pv, &mut cv);
    let mut log = Warnings::default();
    plant.exit_initialization(&mut pv, &mut log).unwrap();
    controller.exit_initialization(&mut cv, &mut log).unwrap();
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let (ee_p, ee_e) = (vr(PLANT, "ee_position[1]"), vr(PLANT, "ee_euler[1]"));
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let (mut t_in, mut err, mut lo, mut hi) =
        (None, (0.0f64, 0.0f64), [f64::MAX; 7], [f64::MIN; 7]);
    let steps = (seconds / H).round() as usize;
    for k in 0..steps {
        let t = k as f64 * H;
        exchange(&links, &mut pv, &mut cv, CONTROLLER);
        controller.do_step(&mut cv, t, H, &mut log).unwrap();
        exchange(&links, &mut pv, &mut cv, PLANT);
        plant.do_step(&mut pv, t, H, &mut log).unwrap();
        let te = t + H;
        let p = &pv.real[ee_p..ee_p + 3];
        let e = &pv.real[ee_e..ee_e + 3];
        let dp = (Vector3::from(p_sp) - Vector3::new(p[0], p[1], p[2])).norm();
        let da = q_sp.angle_to(&quaternion_from_euler(&Vector3::new(e[0], e[1], e[2])));
        assert!(dp.is_finite() && da.is_finite(), "non-finite at {te} s");
        match (dp < 5e-3 && da < 5e-3, t_in) {
            (true, None) => t_in = Some(te),
            (false, _) => t_in = None,
            _ => {}
        }
        if te > seconds - 10.0 {
            err = (err.0.max(dp), err.1.max(da));
            for j in 0..7 {
                lo[j] = lo[j].min(cv.real[thr + j]);
                hi[j] = hi[j].max(cv.real[thr + j]);
            }
        }
    }
    let p2p = (0..7).map(|j| hi[j] - lo[j]).fold(0.0, f64::max);
    (t_in, err.0, err.1, p2p)
}

/// A 0.3 m/s current from each of 8 headings (0, 45, .., 315 deg, towards which it flows)
/// with the navigation-grade sensor. Measured (settling into 5 mm / 5 mrad; last 10 s of
/// 60 s: largest position, orientation error; thrust peak-to-peak):
///
/// | deg | 0 | 45 | 90 | 135 | 180 | 225 | 270 | 315 |
/// |---|---|---|---|---|---|---|---|---|
/// | t_s [s] | 14.7 | 20.7 | 19.5 | 18.1 | 22.2 | 16.3 | 18.3 | 14.1 |
/// | mm | 1.16 | 1.71 | 1.13 | 0.85 | 1.10 | 0.80 | 0.67 | 0.65 |
/// | mrad | 1.03 | 2.32 | 1.07 | 0.71 | 0.95 | 0.94 | 0.74 | 0.62 |
/// | N p-p | 1.99 | 1.97 | 2.03 | 2.07 | 1.93 | 1.84 | 1.83 | 1.83 |
///
/// Before the observer's band was scheduled on its innovation (a fixed 0.4 / 0.8 rad/s) the
/// current took 19.7-44.5 s to learn and left up to 3.6 mrad. Asserted: the bounds,
/// settled by 30 s within 3 mm and 3 mrad; the thrust at 2.5 N peak-to-peak (the 2 N
/// is missed by up to 0.07 N under a current: README "Real sensors").
#[test]
fn a_current_from_eight_headings_with_a_navigation_grade_sensor() {
    for deg in [0.0f64, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0] {
        let a = deg.to_radians();
        let nav = Some(SensorPreset::NavigationGrade);
        let (t_s, p, r, p2p) = run([0.3 * a.cos(), 0.3 * a.sin()], 60.0, nav, |_, _| {});
        eprintln!(
            "{deg} deg: t_s {t_s:?}, last 10 s {:.2} mm {:.2} mrad, {p2p:.2} N p-p",
            p * 1e3,
            r * 1e3
        );
        assert!(t_s.is_some_and(|t| t < 30.0), "{deg} deg: {t_s:?}");
        assert!(p < 3e-3 && r < 3e-3, "{deg} deg: {p} m, {r} rad");
        assert!(p2p < 2.5, "{deg} deg: {p2p} N");
    }
}

/// The thrusters the controller is not told about or has wrong, with a perfect sensor (the
/// issue's bound: settles, at most 1 N peak-to-peak at rest). Measured (settling into 5 mm /
/// 5 mrad; last 10 s of 60 s):
///
/// | plant lag | controller's | t_s [s] | mm | mrad | N p-p |
/// |---|---|---|---|---|---|
/// | 20 ms | none (0) | 14.93 | 0.01 | 0.02 | 0.10 |
/// | 200 ms | 100 ms | 10.42 | 0.00 | 0.00 | 0.00 |
///
/// (Before the band followed the noise: 16.84 s, 0.17 N. The STA stays at its designed 3 rad/s
/// here: the thrusters' unmodelled lag is estimated at 18-21 ms, and with the STA quickened to
/// 10 rad/s as for a perfect sensor without a lag the robot was lost, 3.3 m off.)
/// Until the thruster health's fit had run for its 0.2 s window before judging, the 20 ms
/// lag looked like 0.2 of the command in the first 10 ms, three healthy thrusters were left
/// out, and the run varied the thrust by 31 N peak-to-peak. Asserted: settled by 30 s, within
/// 1 mm and 1 mrad, at most 1 N peak-to-peak.
#[test]
fn thruster_lag_the_controller_is_not_told_about_or_has_wrong() {
    for (plant_lag, controller_lag) in [(0.02, 0.0), (0.2, 0.1)] {
        let (t_s, p, r, p2p) = run([0.0, 0.0], 60.0, None, |pv, cv| {
            pv.real[vr(PLANT, "thruster_time_constant")] = plant_lag;
            cv.real[vr(CONTROLLER, "thruster_time_constant")] = controller_lag;
        });
        let name = format!("plant lag {plant_lag} s, controller's {controller_lag} s");
        eprintln!(
            "{name}: t_s {t_s:?}, last 10 s {:.2} mm {:.2} mrad, {p2p:.2} N p-p",
            p * 1e3,
            r * 1e3
        );
        assert!(t_s.is_some_and(|t| t < 30.0), "{name}: {t_s:?}");
        assert!(p < 1e-3 && r < 1e-3, "{name}: {p} m, {r} rad");
        assert!(p2p <= 1.0, "{name}: {p2p} N");
    }
}

/// A drifting sensor (first-order Gauss-Markov, 5 mm on x y z and 1 mrad on the angles and
/// joints, 30 s; no other error): the true end-effector error follows the drift and nothing
/// else - no chattering, no saturation. The controller holds the end effector of the
/// configuration it measures: the pose the sensor reports (the plant's kinematics on
/// `xi_measured`, the controller's belief) stays near the set-point, off only by the part of
/// the drift faster than the loop (a Gauss-Markov process has increments at every frequency:
/// above 0.4 rad/s a 30 s, 5 mm one keeps sigma sqrt(2 / (pi 0.4 30)) = 1.2 mm), and the
/// true pose is off by what the drift moves the end effector. Measured over the last 10 s of
/// 60 s: belief within 5.27 mm / 5.24 mrad of the set-point, true pose 15.6 mm / 4.81 mrad
/// off; thrust 9.0 N peak-to-peak, 14.1 N/s total variation summed over the 7 thrusters
/// (the navigation grade's white noise gives 31 N/s), 0 steps at the limit. Asserted: belief
/// within 8 mm / 8 mrad, the true position error beyond the belief's, total variation below
/// 20 N/s, none at the limit.
#[test]
fn a_drifting_sensor_moves_the_true_pose_by_the_drift_and_nothing_else() {
    let robot = aiauv_dynamics::Robot::new(&aiauv_dynamics::Params::default()).unwrap();
    let links = scalar_links(connections(Measurement::Sensed).iter());
    let (mut plant, mut controller) = (PlantModel::new(), ControllerModel::new());
    let mut pv = fmi2_export::instance::start_values(PlantModel::info());
    let mut cv = fmi2_export::instance::start_values(ControllerModel::info());
    apply(CONTROLLER, &mut cv, &Preset::RealSensors.parameters());
    let drift = vr(PLANT, "xi_drift_std[1]");
    for i in 0..14 {
        pv.real[drift + i] = if i < 3 { 5e-3 } else { 1e-3 };
    }
    pv.real[vr(PLANT, "xi_drift_time")] = 30.0;
    let mut log = Warnings::default();
    plant.exit_initialization(&mut pv, &mut log).unwrap();
    controller.exit_initialization(&mut cv, &mut log).unwrap();
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let error = |p: Vector3<f64>, q: &nalgebra::UnitQuaternion<f64>| {
        ((Vector3::from(p_sp) - p).norm(), q_sp.angle_to(q))
    };
    let (ee_p, ee_e) = (vr(PLANT, "ee_position[1]"), vr(PLANT, "ee_euler[1]"));
    let xm = vr(PLANT, "xi_measured[1]");
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let thrust_max = cv.real[vr(CONTROLLER, "thrust_max")];
    let (seconds, mut measured, mut truth) = (60.0, (0.0f64, 0.0f64), (0.0f64, 0.0f64));
    let (mut lo, mut hi, mut tv, mut prev, mut at_limit) =
        ([f64::MAX; 7], [f64::MIN; 7], 0.0, None::<[f64; 7]>, 0);
    for k in 0..(seconds / H).round() as usize {
        let t = k as f64 * H;
        exchange(&links, &mut pv, &mut cv, CONTROLLER);
        controller.do_step(&mut cv, t, H, &mut log).unwrap();
        exchange(&links, &mut pv, &mut cv, PLANT);
        plant.do_step(&mut pv, t, H, &mut log).unwrap();
        let f: [f64; 7] = std::array::from_fn(|j| cv.real[thr + j]);
        at_limit += usize::from(f.iter().any(|x| x.abs() >= thrust_max));
        if t + H <= seconds - 10.0 {
            continue;
        }
        let xi = &pv.real[xm..xm + 14];
        let ee = robot.end_effector_pose(&aiauv_dynamics::Config {
            eta1: Vector3::new(xi[0], xi[1], xi[2]),
            orientation: quaternion_from_euler(&Vector3::new(xi[3], xi[4], xi[5])),
            q: aiauv_dynamics::Joints::from_column_slice(&xi[6..14]),
        });
        let m = error(ee.translation.vector, &ee.rotation);
        let (p, e) = (&pv.real[ee_p..ee_p + 3], &pv.real[ee_e..ee_e + 3]);
        let e = quaternion_from_euler(&Vector3::new(e[0], e[1], e[2]));
        let r = error(Vector3::new(p[0], p[1], p[2]), &e);
        measured = (measured.0.max(m.0), measured.1.max(m.1));
        truth = (truth.0.max(r.0), truth.1.max(r.1));
        for j in 0..7 {
            (lo[j], hi[j]) = (lo[j].min(f[j]), hi[j].max(f[j]));
        }
        if let Some(p) = prev {
            tv += (0..7).map(|j| (f[j] - p[j]).abs()).sum::<f64>() / 10.0;
        }
        prev = Some(f);
    }
    let p2p = (0..7).map(|j| hi[j] - lo[j]).fold(0.0, f64::max);
    eprintln!(
        "measured pose {:.2} mm {:.2} mrad, true {:.2} mm {:.2} mrad, {p2p:.2} N p-p, {tv:.2} N/s, {at_limit} at the limit",
        measured.0 * 1e3,
        measured.1 * 1e3,
        truth.0 * 1e3,
        truth.1 * 1e3
    );
    assert!(measured.0 < 8e-3 && measured.1 < 8e-3, "{measured:?}");
    assert!(truth.0 > measured.0, "{truth:?} vs {measured:?}");
    assert!(tv < 20.0 && at_limit == 0, "{tv} N/s, {at_limit}");
}
