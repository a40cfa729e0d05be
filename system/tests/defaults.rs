//! Defaults that work: the FMUs' own start values are the scenario's, so a
//! master that makes nothing but the connections of the table (no start value
//! from a system file) runs the paper's scenario, in a Gauss-Seidel and in a
//! Jacobi ordering. The two model crates are driven here directly through
//! their `fmi2_export::Model` implementations, as the FMUs' entry points do.

use aiauv_controller_model::ControllerModel;
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::verdict::{SETTLE_DWELL, SettleTrack, inside_band};
use aiauv_plant_model::PlantModel;
use aiauv_system::{CONNECTIONS, CONTROLLER, PLANT, ParamValue, Scenario, tracking_system};
use fmi2_export::{Model, Values};
use nalgebra::Vector3;

mod common;

use common::{Warnings, scalar_links, start_values, vr};

#[test]
fn the_fmus_defaults_are_the_scenario() {
    let s = Scenario::default();
    let plant = start_values(PLANT);
    let controller = start_values(CONTROLLER);
    for (i, x) in s.xi0.iter().enumerate() {
        assert_eq!(plant.real[vr(PLANT, &format!("xi0[{}]", i + 1))], *x);
        assert_eq!(
            controller.real[vr(CONTROLLER, &format!("xi[{}]", i + 1))],
            *x
        );
    }
    // Exactly the set-point the system files bind (same function, same xi0
    // and offsets).
    let (p, e) = s.ee_setpoint();
    for k in 0..3 {
        let name = format!("ee_setpoint_position[{}]", k + 1);
        assert_eq!(controller.real[vr(CONTROLLER, &name)], p[k], "{name}");
        let name = format!("ee_setpoint_euler[{}]", k + 1);
        assert_eq!(controller.real[vr(CONTROLLER, &name)], e[k], "{name}");
    }
    // Every start value the system files bind is the FMU's own default: the
    // bindings only restate them (the shipped .ssd keeps them for masters
    // and readers that look there).
    for c in &tracking_system(&s).components {
        let v = start_values(&c.name);
        for (name, value) in &c.parameters {
            let r = vr(&c.name, name);
            let default = match value {
                ParamValue::Real(_) => ParamValue::Real(v.real[r]),
                ParamValue::Integer(_) => ParamValue::Integer(v.integer[r]),
                ParamValue::Boolean(_) => ParamValue::Boolean(v.boolean[r]),
            };
            assert_eq!(default, *value, "{}.{name}", c.name);
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Ordering {
    /// Controller first, its output applied over the same step.
    GaussSeidel,
    /// Every output read at t, every input set, then both step.
    Jacobi,
}

struct Run {
    /// First time from which the end-effector stays within 1 mm and 1 mrad
    /// of the set-point to the end, at least 5 s (the verdict of every tier,
    /// aiauv_dynamics::verdict).
    t_settled: Option<f64>,
    /// Over the last 5 s: largest end-effector position [m] and orientation
    /// [rad] error.
    ee_position_last: f64,
    ee_angle_last: f64,
    /// Largest commanded thruster force over the run [N].
    max_thrust: f64,
    warnings: Vec<String>,
}

/// 20 s at 1 ms from the FMUs' start values, nothing set but the inputs the
/// connections drive (all of the table's, or without the measured forces).
/// Like fmpy's `simulate_ssp`, nothing is propagated in initialisation mode:
/// the controller starts from its own `xi` start values.
fn run(ordering: Ordering, measured_forces_connected: bool) -> Run {
    const H: f64 = 1e-3;
    const STEPS: usize = 20_000;
    let links = scalar_links(CONNECTIONS.iter().filter(|(_, out, ..)| {
        measured_forces_connected || !matches!(*out, "thrust_applied" | "tau_q_applied")
    }));
    let mut plant = PlantModel::new();
    let mut controller = ControllerModel::new();
    let mut pv = start_values(PLANT);
    let mut cv = start_values(CONTROLLER);
    let mut log = Warnings::default();
    plant.exit_initialization(&mut pv, &mut log).unwrap();
    controller.exit_initialization(&mut cv, &mut log).unwrap();

    // Set the inputs of the components in `to` from the current outputs.
    let exchange = |pv: &mut Values, cv: &mut Values, to: &str| {
        for &(from, o, dst, i) in &links {
            if dst != to {
                continue;
            }
            let x = if from == PLANT {
                pv.real[o]
            } else {
                cv.real[o]
            };
            if dst == PLANT {
                pv.real[i] = x;
            } else {
                cv.real[i] = x;
            }
        }
    };
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let (ee_p, ee_e) = (vr(PLANT, "ee_position[1]"), vr(PLANT, "ee_euler[1]"));
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let mut settle = SettleTrack::default();
    let (mut ee_position_last, mut ee_angle_last, mut max_thrust) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..STEPS {
        let t = k as f64 * H;
        match ordering {
            Ordering::GaussSeidel => {
                exchange(&mut pv, &mut cv, CONTROLLER);
                controller.do_step(&mut cv, t, H, &mut log).unwrap();
                exchange(&mut pv, &mut cv, PLANT);
                plant.do_step(&mut pv, t, H, &mut log).unwrap();
            }
            Ordering::Jacobi => {
                exchange(&mut pv, &mut cv, CONTROLLER);
                exchange(&mut pv, &mut cv, PLANT);
                controller.do_step(&mut cv, t, H, &mut log).unwrap();
                plant.do_step(&mut pv, t, H, &mut log).unwrap();
            }
        }
        let t_end = (k + 1) as f64 * H;
        let p = &pv.real[ee_p..ee_p + 3];
        let e = &pv.real[ee_e..ee_e + 3];
        assert!(
            pv.real.iter().chain(&cv.real).all(|x| x.is_finite()),
            "non-finite value at t = {t_end} s"
        );
        let dp = (Vector3::from(p_sp) - Vector3::new(p[0], p[1], p[2])).norm();
        let da = q_sp.angle_to(&quaternion_from_euler(&Vector3::new(e[0], e[1], e[2])));
        settle.push(t_end, inside_band(dp, da));
        if t_end > 15.0 {
            ee_position_last = ee_position_last.max(dp);
            ee_angle_last = ee_angle_last.max(da);
        }
        for j in 0..7 {
            max_thrust = max_thrust.max(cv.real[thr + j].abs());
        }
    }
    Run {
        t_settled: settle.t_s(true, SETTLE_DWELL),
        ee_position_last,
        ee_angle_last,
        max_thrust,
        warnings: log.0,
    }
}

fn assert_settles(r: &Run, what: &str) {
    eprintln!(
        "{what}: settled (1 mm, 1 mrad, 5 s) at t_s = {:?} s; over the last 5 s ee error {:.3e} m, {:.3e} rad; \
         max thrust {:.2} N; {} warning(s)",
        r.t_settled,
        r.ee_position_last,
        r.ee_angle_last,
        r.max_thrust,
        r.warnings.len()
    );
    let t_s = r
        .t_settled
        .unwrap_or_else(|| panic!("{what}: not settled at 20 s"));
    assert!(t_s < 15.0, "{what}: settled only at {t_s} s");
    assert!(
        r.ee_position_last < 1e-3 && r.ee_angle_last < 1e-3,
        "{what}"
    );
    assert!(r.max_thrust < 50.0, "{what}: thrust {} N", r.max_thrust);
}

#[test]
fn the_defaults_track_in_gauss_seidel_and_jacobi() {
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let r = run(ordering, true);
        assert_settles(&r, &format!("{ordering:?}, defaults and the connections"));
        // Nothing to say: the measured forces are there and the start is
        // consistent (no gated sample, no restart).
        assert_eq!(r.warnings, Vec::<String>::new(), "{ordering:?}");
    }
}

#[test]
fn without_the_measured_forces_the_defaults_fall_back_and_say_so_once() {
    // Gauss-Seidel, controller first: the ordering the fallback (own output,
    // applied at once) is right for.
    let r = run(Ordering::GaussSeidel, false);
    assert_settles(&r, "GaussSeidel, defaults, measured forces not connected");
    let said: Vec<_> = r
        .warnings
        .iter()
        .filter(|m| m.contains("look unconnected"))
        .collect();
    assert_eq!(said.len(), 1, "{:?}", r.warnings);
    assert_eq!(said.len(), r.warnings.len(), "{:?}", r.warnings);
}
