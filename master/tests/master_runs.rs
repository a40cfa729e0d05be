//! The Rust master on FMUs packaged from the current sources: the exchange it
//! performs, the plant alone under constant inputs against an analytic
//! acceleration, and every kind of bad input.

mod common;

use aiauv_controller_model::presets::Preset;
use aiauv_master::cosim::{RunOptions, preset_overrides, run, steps_for};
use aiauv_master::error::MasterError;
use aiauv_system::{
    Component, Connector, ConnectorKind, PLANT, ParamValue, Scenario, SystemDescription,
    array_names, ssd_xml, tracking_system,
};

fn opts(stop: f64) -> RunOptions {
    let mut o = RunOptions::new(common::ssp());
    o.stop = Some(stop);
    o
}

#[test]
fn closed_loop_exchange_is_gauss_seidel() {
    let o = run(&opts(0.3)).expect("the run starts");
    assert!(o.failure.is_none(), "{:?}", o.failure);
    assert_eq!(o.steps_done, 300);
    assert_eq!(
        o.rows(),
        301,
        "one row after initialisation and one per step"
    );
    let s = Scenario::default();
    let col = |n: &str| o.column(n).unwrap_or_else(|| panic!("no column {n}"));
    for r in 0..o.rows() {
        // t_k = k h exactly as computed, never an accumulated sum.
        assert_eq!(o.row(r)[0], r as f64 * 0.001);
    }
    for i in 0..14 {
        // Initial state as bound in the .ssd, and the reference starts there
        // (initial base error zero, as in the paper).
        assert_eq!(o.row(0)[col(&format!("xi[{}]", i + 1))], s.xi0[i]);
        assert_eq!(o.row(0)[col(&format!("xi_d[{}]", i + 1))], s.xi0[i]);
    }
    // Row k+1 holds the command the controller computed from xi(t_k) and the
    // force the plant applied over [t_k, t_k+1]: with ideal thrusters (no lag)
    // the applied force is that command clamped to +-thrust_max, exactly.
    let mut moved = false;
    for r in 1..o.rows() {
        for j in 1..=7 {
            let cmd = o.row(r)[col(&format!("tau_thr[{j}]"))];
            let applied = o.row(r)[col(&format!("thrust_applied[{j}]"))];
            assert_eq!(applied, cmd.clamp(-50.0, 50.0), "row {r}, thruster {j}");
            moved |= cmd != 0.0;
        }
    }
    assert!(moved, "the controller commanded some thrust");
    // Timing is split between the FMUs and the master.
    let t = &o.timing;
    assert!(t.in_fmus() <= t.lp && t.in_fmus() > std::time::Duration::ZERO);
    assert_eq!(
        t.slaves.iter().map(|(_, s)| s.do_step_calls).sum::<u64>(),
        600
    );
    assert_eq!(
        t.slaves.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(),
        ["controller", "plant"]
    );
}

/// The plant alone, straight and at rest, with 20 N on each of the two surge
/// thrusters (3 and 4) given as start values of its inputs. Before drag
/// matters it accelerates at F / (m + sum of the axial added masses)
/// (dynamics/README.md): over 0.1 s the speed reaches ~0.05 m/s, where skin friction and
/// form drag are below 0.05 N, i.e. < 0.2 % of the 40 N; the symmetric pair
/// adds no yaw and the small CG offset only a second-order pitch coupling, so
/// 1 % is a safe bound that still catches a wrong force or a lost input.
#[test]
fn plant_alone_accelerates_as_newton_says() {
    let mut plant = Component {
        name: PLANT.into(),
        source: "resources/aiauv_plant.fmu".into(),
        connectors: Vec::new(),
        parameters: Vec::new(),
    };
    for (name, n) in [("xi", 14), ("zeta", 14), ("thrust_applied", 7)] {
        for v in array_names(name, n) {
            plant.connectors.push(Connector {
                name: v,
                kind: ConnectorKind::Output,
            });
        }
    }
    for v in array_names("xi0", 14) {
        plant.parameters.push((v, ParamValue::Real(0.0)));
    }
    plant
        .parameters
        .push(("tau_thr[3]".into(), ParamValue::Real(20.0)));
    plant
        .parameters
        .push(("tau_thr[4]".into(), ParamValue::Real(20.0)));
    let sys = SystemDescription {
        name: "plant_alone".into(),
        components: vec![plant],
        connections: Vec::new(),
        start_time: 0.0,
        stop_time: 0.1,
        step_size: 1e-3,
    };
    let path = common::loose_ssd("plant-alone", &ssd_xml(&sys));
    let o = run(&RunOptions::new(path)).expect("runs");
    assert!(o.failure.is_none(), "{:?}", o.failure);
    let p = aiauv_dynamics::Params::default();
    let robot = aiauv_dynamics::Robot::new(&p).unwrap();
    let axial_added: f64 = p
        .link_length
        .iter()
        .map(|l| p.added_mass_axial * p.rho * std::f64::consts::PI * p.radius.powi(2) * l)
        .sum();
    let a = 40.0 / (robot.total_mass() + axial_added);
    let last = o.row(o.rows() - 1);
    let u = last[o.column("zeta[1]").unwrap()];
    let x = last[o.column("xi[1]").unwrap()];
    assert!(
        (u / (a * 0.1) - 1.0).abs() < 0.01,
        "u(0.1) = {u}, F/(m+A) t = {}",
        a * 0.1
    );
    assert!(
        (x / (0.5 * a * 0.01) - 1.0).abs() < 0.01,
        "x(0.1) = {x}, a t^2 / 2 = {}",
        0.5 * a * 0.01
    );
    for r in 0..o.rows() {
        assert_eq!(o.row(r)[o.column("thrust_applied[3]").unwrap()], 20.0);
        assert_eq!(o.row(r)[o.column("thrust_applied[1]").unwrap()], 0.0);
    }
}

fn message(e: &MasterError) -> String {
    e.to_string()
}

#[test]
fn unknown_variable_in_the_ssd_is_named() {
    let ssd = ssd_xml(&tracking_system(&Scenario::default()))
        .replace(
            "name=\"xi[14]\" kind=\"input\"",
            "name=\"xi[15]\" kind=\"input\"",
        )
        .replace("endConnector=\"xi[14]\"", "endConnector=\"xi[15]\"");
    let path = common::loose_ssd("unknown-variable", &ssd);
    let e = run(&RunOptions::new(path)).expect_err("refused");
    assert!(matches!(e, MasterError::UnknownVariable { .. }), "{e:?}");
    let m = message(&e);
    assert!(
        m.contains("controller.xi[15]")
            && m.contains("aiauv_controller.fmu")
            && m.contains("no variable"),
        "{m}"
    );
    assert_eq!(e.exit_code(), 2);

    // A parameter binding to a name the plant lacks.
    let ssd = ssd_xml(&tracking_system(&Scenario::default()))
        .replace("name=\"xi0[7]\">", "name=\"xi0[77]\">");
    let e = run(&RunOptions::new(common::loose_ssd(
        "unknown-parameter",
        &ssd,
    )))
    .expect_err("refused");
    assert!(message(&e).contains("plant.xi0[77]"), "{e}");

    // An output used as a start value target: wrong causality.
    let mut o = opts(0.01);
    o.overrides
        .push(("plant".into(), "xi[1]".into(), ParamValue::Real(1.0)));
    let e = run(&o).expect_err("refused");
    assert!(message(&e).contains("causality output"), "{e}");
}

#[test]
fn step_must_divide_the_stop_time() {
    let mut o = opts(1.0);
    o.step = Some(0.003);
    let e = run(&o).expect_err("refused");
    let m = message(&e);
    assert!(m.contains("does not divide") && m.contains("0.003"), "{m}");
    assert_eq!(e.exit_code(), 2);
    // Decimal steps that are not exact in binary are accepted.
    assert_eq!(steps_for(0.0, 20.0, 0.001).unwrap(), 20_000);
    assert_eq!(steps_for(0.0, 20.0, 0.0001).unwrap(), 200_000);
    assert_eq!(steps_for(0.0, 0.3, 0.1).unwrap(), 3);
    assert!(steps_for(0.0, 1.0, 0.0).is_err());
    assert!(steps_for(0.0, 1.0, f64::NAN).is_err());
    assert!(steps_for(1.0, 1.0, 0.1).is_err());
}

#[test]
fn missing_files_say_how_to_get_them() {
    let e = run(&RunOptions::new("/nonexistent/aiauv_tracking.ssp")).expect_err("refused");
    assert!(message(&e).contains("cargo xtask package-fmu"), "{e}");
    // An .ssd whose FMU is missing.
    let ssd = ssd_xml(&tracking_system(&Scenario::default()));
    let path = common::loose_ssd("missing-fmu", &ssd);
    std::fs::remove_file(path.parent().unwrap().join("resources/aiauv_plant.fmu")).unwrap();
    let e = run(&RunOptions::new(&path)).expect_err("refused");
    let m = message(&e);
    assert!(
        m.contains("aiauv_plant.fmu") && m.contains("cargo xtask package-fmu"),
        "{m}"
    );
}

#[test]
fn stale_or_broken_fmus_are_refused_before_any_call() {
    let dir = common::temp_dir("stale");
    common::package_into(&dir);
    // An FMU whose modelDescription carries another GUID than the sources give.
    let info = aiauv_master::cosim::source_guid("aiauv_plant").unwrap();
    let xml = fmi2_export::xml::model_description(
        <aiauv_plant_model::PlantModel as fmi2_export::Model>::info(),
    )
    .unwrap();
    let old = xml.replace(&info, "{00000000-0000-8000-8000-000000000000}");
    let plant_so = common::shared_library("aiauv_plant");
    common::write_fmu(&dir, "aiauv_plant", &old, &plant_so);
    aiauv_system::write_system_files(&dir).unwrap();
    let e = run(&RunOptions::new(dir.join("aiauv_tracking.ssp"))).expect_err("refused");
    assert!(matches!(e, MasterError::StaleFmu { .. }), "{e:?}");
    assert!(
        message(&e).contains("stale") && message(&e).contains("cargo xtask package-fmu"),
        "{e}"
    );

    // A shared library that is not an FMU (libm): every missing entry point is named.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .into_iter()
    .map(std::path::PathBuf::from)
    .find(|p| p.is_file())
    .expect("libm exists on Linux");
    common::write_fmu(&dir, "aiauv_plant", &xml, &libm);
    aiauv_system::write_system_files(&dir).unwrap();
    let e = run(&RunOptions::new(dir.join("aiauv_tracking.ssp"))).expect_err("refused");
    let m = message(&e);
    assert!(
        m.contains("does not export") && m.contains("fmi2DoStep"),
        "{m}"
    );

    // An .ssp whose copy of an FMU differs from the packaged FMU beside it.
    common::package_into(&dir);
    let ssp = std::fs::read(dir.join("aiauv_tracking.ssp")).unwrap();
    common::write_fmu(&dir, "aiauv_plant", &old, &plant_so);
    std::fs::write(dir.join("aiauv_tracking.ssp"), ssp).unwrap();
    let e = run(&RunOptions::new(dir.join("aiauv_tracking.ssp"))).expect_err("refused");
    assert!(
        message(&e).contains("is stale") && message(&e).contains("aiauv_plant.fmu"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Started pitched up by 1.5 rad at 1 rad/s, the base reaches the Euler
/// singularity theta = pi/2 of eq. (5) (paper, Remark 1) within a few steps:
/// an FMU fails mid-run. The master keeps the rows it reached.
#[test]
fn fmu_failing_mid_run_keeps_partial_results() {
    // Pitched up by 1.5 rad at 1 rad/s with the joint motors' limits lifted
    // (with them, 20 N m, the loop stays bounded): the demanded joint torques
    // make the plant's state non-finite within a few steps.
    let mut o = opts(1.0);
    for (c, v, x) in [
        ("plant", "xi0[5]", 1.5),
        ("plant", "zeta0[5]", 1.0),
        ("controller", "xi[5]", 1.5),
    ] {
        o.overrides.push((c.into(), v.into(), ParamValue::Real(x)));
    }
    for j in 1..=8 {
        for c in ["plant", "controller"] {
            o.overrides
                .push((c.into(), format!("tau_q_max[{j}]"), ParamValue::Real(1e300)));
        }
    }
    let out = run(&o).expect("starts");
    let Some(MasterError::FmiCall {
        component,
        call,
        time,
        ..
    }) = &out.failure
    else {
        panic!("expected a failing FMI call, got {:?}", out.failure);
    };
    assert!(["plant", "controller"].contains(&component.as_str()));
    assert_eq!(call, "fmi2DoStep");
    assert!(
        out.steps_done > 0 && out.steps_done < out.steps_total,
        "failed at step {}",
        out.steps_done
    );
    assert_eq!(*time, out.steps_done as f64 * 0.001);
    assert_eq!(
        out.rows() as u64,
        out.steps_done + 1,
        "every completed step is kept"
    );
    assert_eq!(out.failure.as_ref().unwrap().exit_code(), 1);
}

/// The packaged FMUs with nothing but the connections (a system file with no
/// start value bound): their own defaults are the scenario's, so both
/// orderings settle (the end-effector within 1 mm and 1 mrad of the
/// scenario's set-point over the last 5 s) with the thrusters below 50 N.
#[test]
fn the_fmus_defaults_run_the_scenario_in_both_orderings() {
    let mut sys = tracking_system(&Scenario::default());
    for c in &mut sys.components {
        c.parameters.clear();
    }
    let path = common::loose_ssd("defaults-only", &ssd_xml(&sys));
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = aiauv_dynamics::kinematics::quaternion_from_euler(&e_sp.into());
    for ordering in [
        aiauv_master::cosim::Ordering::GaussSeidel,
        aiauv_master::cosim::Ordering::Jacobi,
    ] {
        let mut o = RunOptions::new(path.clone());
        o.ordering = ordering;
        let out = run(&o).expect("runs");
        assert!(out.failure.is_none(), "{ordering:?}: {:?}", out.failure);
        assert_eq!(out.steps_done, 20_000);
        let col = |n: &str| out.column(n).unwrap_or_else(|| panic!("no column {n}"));
        let (mut dp_max, mut da_max, mut thrust) = (0.0f64, 0.0f64, 0.0f64);
        for r in 0..out.rows() {
            let row = out.row(r);
            assert!(row.iter().all(|x| x.is_finite()), "{ordering:?}: row {r}");
            for j in 1..=7 {
                thrust = thrust.max(row[col(&format!("tau_thr[{j}]"))].abs());
            }
            if row[0] < 15.0 {
                continue;
            }
            let p: [f64; 3] = std::array::from_fn(|k| row[col(&format!("ee_position[{}]", k + 1))]);
            let e: [f64; 3] = std::array::from_fn(|k| row[col(&format!("ee_euler[{}]", k + 1))]);
            let dp = (0..3).map(|k| (p_sp[k] - p[k]).powi(2)).sum::<f64>().sqrt();
            let da = q_sp.angle_to(&aiauv_dynamics::kinematics::quaternion_from_euler(
                &e.into(),
            ));
            dp_max = dp_max.max(dp);
            da_max = da_max.max(da);
        }
        eprintln!(
            "{ordering:?}, FMU defaults only: last 5 s ee error {dp_max:.3e} m, {da_max:.3e} rad; max thrust {thrust:.2} N"
        );
        assert!(
            dp_max < 1e-3 && da_max < 1e-3,
            "{ordering:?}: {dp_max} m, {da_max} rad"
        );
        assert!(thrust < 50.0, "{ordering:?}: {thrust} N");
    }
}

/// Disturbances through the packaged FMUs, both orderings at 1 ms (issue
/// "The controller for the real robot", a representative case of each group;
/// the Rust loop over the dynamics crate covers more): a 0.3 m/s current
/// from the worst horizontal direction of the survey (315 deg: the largest
/// force, 42.1 N Gauss-Seidel, 44.5 N Jacobi), a 2 % heavy plant
/// (buoyancy_ratio 0.98: 48.0 N in both), and a set-point 0.3 rad in roll
/// from the start pose (40.1 N; 0.2 rad used to diverge). Measured: every
/// case settles (1 mm / 1 mrad) by 9.45 s, all outputs finite. Bounds:
/// settled by 10 s; forces strictly below 50 N (at the limit the demand was
/// clipped, which the measured runs never are).
#[test]
fn disturbances_settle_through_the_packaged_fmus() {
    use aiauv_master::analysis::{SettleCriterion, analyse};
    use aiauv_master::cosim::Ordering;
    let (p0, e0) = Scenario::default().initial_ee_pose();
    // (component, variable, start value) of each case.
    type Sets = Vec<(&'static str, String, f64)>;
    let mut roll: Sets = Vec::new();
    for k in 0..3 {
        let extra = if k == 0 { 0.3 } else { 0.0 };
        roll.push((
            "controller",
            format!("ee_setpoint_position[{}]", k + 1),
            p0[k],
        ));
        roll.push((
            "controller",
            format!("ee_setpoint_euler[{}]", k + 1),
            e0[k] + extra,
        ));
    }
    let a = 315f64.to_radians();
    let cases: [(&str, Sets); 3] = [
        (
            "current 0.3 m/s at 315 deg",
            vec![
                ("plant", "current_ned[1]".into(), 0.3 * a.cos()),
                ("plant", "current_ned[2]".into(), 0.3 * a.sin()),
            ],
        ),
        (
            "buoyancy_ratio 0.98",
            vec![("plant", "buoyancy_ratio".into(), 0.98)],
        ),
        ("roll set-point +0.3 rad from the start pose", roll),
    ];
    for (name, sets) in &cases {
        for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
            let mut o = opts(20.0);
            o.ordering = ordering;
            for (c, v, x) in sets {
                o.overrides
                    .push((c.to_string(), v.clone(), ParamValue::Real(*x)));
            }
            let out = run(&o).expect("starts");
            assert!(
                out.failure.is_none(),
                "{name} {ordering:?}: {:?}",
                out.failure
            );
            assert!(
                out.data.iter().all(|x| x.is_finite()),
                "{name} {ordering:?}"
            );
            let an = analyse(&out, SettleCriterion::default()).unwrap();
            let t_s = an.settling.as_ref().and_then(|s| s.t_s);
            assert!(
                t_s.is_some_and(|t| t < 10.0),
                "{name} {ordering:?}: t_s {t_s:?}"
            );
            assert!(
                an.max_thrust() < 50.0,
                "{name} {ordering:?}: {} N",
                an.max_thrust()
            );
        }
    }
}

/// The PD baseline switched on through the controller FMU's `control_law`
/// (issue "Robustness study", PD baseline): the packaged FMUs settle the
/// default scenario with it in both orderings, like the super-twisting law
/// (both at 9.339 s in the Rust loop over the dynamics crate), and the run
/// is not the super-twisting run (the switch reaches the law). 15 s: the
/// settled verdict holds the band 5 s after t_s. No command at its limit.
#[test]
fn pd_baseline_settles_through_the_packaged_fmus() {
    use aiauv_master::analysis::{SettleCriterion, analyse};
    use aiauv_master::cosim::Ordering;
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let mut o = opts(15.0);
        o.ordering = ordering;
        let sta = run(&o).expect("starts");
        o.overrides.push((
            "controller".into(),
            "control_law".into(),
            ParamValue::Integer(1),
        ));
        let pd = run(&o).expect("starts");
        assert!(pd.failure.is_none(), "{ordering:?}: {:?}", pd.failure);
        assert!(pd.data.iter().all(|x| x.is_finite()), "{ordering:?}");
        assert_ne!(
            pd.data, sta.data,
            "{ordering:?}: control_law changed nothing"
        );
        let an = analyse(&pd, SettleCriterion::default()).unwrap();
        let t_s = an.settling.as_ref().and_then(|s| s.t_s);
        assert!(
            t_s.is_some_and(|t| (t - 9.339).abs() < 0.1),
            "{ordering:?}: t_s {t_s:?}"
        );
        assert!(
            an.max_thrust() < 30.0,
            "{ordering:?}: {} N",
            an.max_thrust()
        );
        assert_eq!(an.saturation.steps, 0, "{ordering:?}: {:?}", an.saturation);
    }
}

/// Thruster lag through the packaged FMUs (issue "The controller for the real
/// robot", thruster dynamics): the plant's thrusters lag by 100 ms, the
/// controller told 100 ms, and told 200 ms (2x off), both orderings. In the
/// Rust loop over the dynamics crate these settle at 9.342-9.354 s with at
/// most 26.9 N (fmu-controller/README.md, "Thruster lag"); without the
/// controller's time constant the same plant never settles. Bounds (15 s
/// runs, for the verdict's 5 s dwell): settled by 10 s, forces below 30 N,
/// no command at its limit, all outputs finite.
#[test]
fn thruster_lag_settles_through_the_packaged_fmus() {
    use aiauv_master::analysis::{SettleCriterion, analyse};
    use aiauv_master::cosim::Ordering;
    for t_controller in [0.1, 0.2] {
        for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
            let mut o = opts(15.0);
            o.ordering = ordering;
            o.overrides.push((
                "plant".into(),
                "thruster_time_constant".into(),
                ParamValue::Real(0.1),
            ));
            o.overrides.push((
                "controller".into(),
                "thruster_time_constant".into(),
                ParamValue::Real(t_controller),
            ));
            let out = run(&o).expect("starts");
            let name = format!("controller T {t_controller} s, {ordering:?}");
            assert!(out.failure.is_none(), "{name}: {:?}", out.failure);
            assert!(out.data.iter().all(|x| x.is_finite()), "{name}");
            let an = analyse(&out, SettleCriterion::default()).unwrap();
            let t_s = an.settling.as_ref().and_then(|s| s.t_s);
            assert!(t_s.is_some_and(|t| t < 10.0), "{name}: t_s {t_s:?}");
            assert!(an.max_thrust() < 30.0, "{name}: {} N", an.max_thrust());
            assert_eq!(an.saturation.steps, 0, "{name}: {:?}", an.saturation);
        }
    }
}

/// Measurement noise through the packaged FMUs (issue "The controller for
/// the real robot", bad input): the sensed system (the controller measures
/// the plant's `xi_measured`) with white noise of 1e-4 m on x, y, z, 1e-4 rad
/// on the angles and 1e-5 rad on the joints. The paper's controller loses the
/// set-point (it does from ~1e-8); with the measurement-noise settings of
/// fmu-controller/README.md ("Measurement noise": observer_bandwidth 5 / 10 /
/// 10 rad/s, sta_bandwidth 4 rad/s) it settles, in both orderings. In the
/// Rust loop over the dynamics crate the same case settles at 10.74 s
/// (Gauss-Seidel) and 10.76 s (Jacobi) with 8.3 N of thrust noise
/// peak-to-peak (`fmu-controller/model/tests/sensor_noise.rs`); the plant's
/// noise sequence differs here. Measured through the FMUs (20 s): settled at
/// 10.72 s (Gauss-Seidel) and 10.74 s (Jacobi), no command at its limit;
/// the paper's controller not settled, commands at their limit 15.6-15.9 s
/// of the first 16. Asserted: settled by 12 s (the Rust loop's time + 1.2 s
/// for the other noise sequence) with no command at its limit; the paper's
/// controller not settled, at its limit at least 8 s (half the measured);
/// all values finite.
#[test]
fn sensor_noise_settles_through_the_packaged_fmus_with_the_noise_settings() {
    use aiauv_master::analysis::{SettleCriterion, analyse};
    use aiauv_master::cosim::Ordering;
    let real = |c: &str, v: String, x: f64| (c.to_string(), v, ParamValue::Real(x));
    let mut noise = vec![(
        "plant".to_string(),
        "noise_seed".to_string(),
        ParamValue::Integer(1),
    )];
    for i in 0..14 {
        let std = if i < 6 { 1e-4 } else { 1e-5 };
        noise.push(real("plant", format!("xi_noise_std[{}]", i + 1), std));
    }
    // The FMU parameters of the settings the Rust loop tests.
    let settings = preset_overrides(Preset::NoisyMeasurements);
    assert_eq!(settings.len(), 15);
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        for with_settings in [false, true] {
            let mut o = RunOptions::new(common::sensed_ssp());
            o.stop = Some(20.0);
            o.ordering = ordering;
            o.overrides = noise.clone();
            if with_settings {
                o.overrides.extend(settings.iter().cloned());
            }
            let out = run(&o).expect("starts");
            let name = format!("{ordering:?}, noise settings {with_settings}");
            assert!(out.failure.is_none(), "{name}: {:?}", out.failure);
            assert!(out.data.iter().all(|x| x.is_finite()), "{name}");
            let an = analyse(&out, SettleCriterion::default()).unwrap();
            let t_s = an.settling.as_ref().and_then(|s| s.t_s);
            let sat = an.saturation;
            eprintln!(
                "{name}: t_s {t_s:?}, largest thrust {:.2} N, {sat:?}",
                an.max_thrust()
            );
            if with_settings {
                assert!(t_s.is_some_and(|t| t < 12.0), "{name}: t_s {t_s:?}");
                assert_eq!(sat.steps, 0, "{name}: {sat:?}");
            } else {
                assert!(
                    t_s.is_none(),
                    "{name}: the paper's controller settled at {t_s:?}"
                );
                assert!(sat.seconds >= 8.0, "{name}: {sat:?}");
            }
        }
    }
}

/// The options of a run with a current of `speed` m/s towards `deg` degrees
/// (north = 0, east = 90) from the start, switched off by `--set-at` at
/// `off` s.
fn current_switched_off(stop: f64, speed: f64, deg: f64, off: f64) -> RunOptions {
    use aiauv_master::schedule::TimedSet;
    let mut o = opts(stop);
    let a = deg.to_radians();
    for (k, x) in [(1, speed * a.cos()), (2, speed * a.sin())] {
        let var = format!("current_ned[{k}]");
        o.overrides
            .push(("plant".into(), var.clone(), ParamValue::Real(x)));
        o.set_at.push(TimedSet {
            time: off,
            component: "plant".into(),
            variable: var,
            value: ParamValue::Real(0.0),
        });
    }
    o
}

/// Issue 10, "Currents": a 0.3 m/s current across the body (east, 90 deg:
/// the base heads north) switched off at t = 20 s by a timed change, both
/// orderings, 40 s. Measured (1 ms): before 20 s the end-effector holds
/// within 2.6e-5 m and 1.6e-5 rad over 15-20 s, as without current; the
/// sudden loss of the current it was leaning on throws it out of the band
/// (4.8 mm Gauss-Seidel, 7.0 mm Jacobi) and drives the thrusters to the
/// 50 N limit, where the controller clips and redistributes them (3 and 19
/// steps at the limit, the last at 20.005 s and 20.068 s); it settles again
/// at 22.60 s (Gauss-Seidel) and 23.29 s (Jacobi). Bounds (about 2x the
/// measured): within 1 mm / 1 mrad over 15-20 s (the band), settled again
/// within 7 s of the switch-off, the end-effector never more than 15 mm off
/// after 15 s, at most 50 steps at the limit, all within 0.2 s of the
/// switch-off and none after settling, every output finite.
#[test]
fn a_current_switched_off_at_20_s_settles_again() {
    use aiauv_master::analysis::{
        SettleCriterion, analyse, ee_error_max, ee_errors, settle_time_from,
    };
    use aiauv_master::cosim::Ordering;
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let mut o = current_switched_off(40.0, 0.3, 90.0, 20.0);
        o.ordering = ordering;
        let out = run(&o).expect("starts");
        assert!(out.failure.is_none(), "{ordering:?}: {:?}", out.failure);
        assert!(out.data.iter().all(|x| x.is_finite()), "{ordering:?}");
        // Both changes applied at the communication point t = 20 s.
        assert_eq!(out.changes.len(), 2);
        for c in &out.changes {
            assert_eq!(c.applied_at, Some(out.row(20_000)[0]), "{ordering:?}");
            assert!((c.applied_at.unwrap() - 20.0).abs() < 1e-9);
        }
        let an = analyse(&out, SettleCriterion::default()).unwrap();
        let ee = ee_errors(&out);
        let (p, a) = ee_error_max(&ee, 15.0, 20.0).unwrap();
        assert!(p < 1e-3 && a < 1e-3, "{ordering:?}: 15-20 s {p} m, {a} rad");
        let (p, a) = ee_error_max(&ee, 15.0, 41.0).unwrap();
        assert!(
            p < 0.015 && a < 0.015,
            "{ordering:?}: after 15 s {p} m, {a} rad"
        );
        let t = settle_time_from(&ee, 20.0, SettleCriterion::default(), true);
        assert_eq!(an.last_change.as_ref().and_then(|c| c.t_s), t);
        let sat = an.saturation;
        eprintln!(
            "{ordering:?}: 0.3 m/s east off at 20 s: settled again at {t:?} s, max ee error after 20 s {:?}, max thrust {:.2} N, {sat:?}",
            ee_error_max(&ee, 20.0, 41.0),
            an.max_thrust(),
        );
        assert!(t.is_some_and(|t| t < 27.0), "{ordering:?}: {t:?}");
        // Only at the switch-off: a few steps, all within 0.2 s of it.
        assert!(sat.steps <= 50, "{ordering:?}: {sat:?}");
        assert!(
            sat.last.is_some_and(|t| (20.0..20.2).contains(&t)),
            "{ordering:?}: {sat:?}"
        );
        assert_eq!(sat.after_settling, 0, "{ordering:?}: {sat:?}");
    }
}

/// A timed change takes effect at the same communication point in both
/// orderings: against the same run without it, the rows are bit-identical up
/// to and including the point it is applied at (the row at t_k is recorded
/// before the step from t_k) and differ from the next one. The current
/// enters the plant's drag, so the body's velocity zeta shows it after one
/// step. T = 0.0504 s and 0.0506 s at 1 ms: applied at the nearest point,
/// 0.050 s and 0.051 s.
#[test]
fn a_timed_change_acts_at_the_same_point_in_both_orderings() {
    use aiauv_master::cosim::Ordering;
    use aiauv_master::schedule::TimedSet;
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let mut o = opts(0.1);
        o.ordering = ordering;
        let base = run(&o).expect("starts");
        for (t, k) in [(0.0504, 50usize), (0.0506, 51)] {
            let mut o = o.clone();
            o.set_at.push(TimedSet {
                time: t,
                component: "plant".into(),
                variable: "current_ned[2]".into(),
                value: ParamValue::Real(0.5),
            });
            let out = run(&o).expect("starts");
            assert!(out.failure.is_none(), "{ordering:?}: {:?}", out.failure);
            assert_eq!(out.changes[0].applied_at, Some(base.row(k)[0]));
            let first_diff = (0..out.rows()).find(|&r| out.row(r) != base.row(r));
            assert_eq!(first_diff, Some(k + 1), "{ordering:?}, T = {t} s");
            let v = out.column("zeta[2]").unwrap();
            assert_ne!(out.row(k + 1)[v], base.row(k + 1)[v], "{ordering:?}");
        }
    }
}

/// The real-robot settings through the packaged FMUs (issue "The controller
/// for the real robot", currents; fmu-controller/README.md, "Settings for the
/// real robot"): a 0.5 m/s current across the body (towards 90 deg) from the
/// start, switched off at 20 s. With the paper's settings the robot loses
/// its pose in the current (measured 3.46 m Gauss-Seidel, 4.37 m Jacobi off
/// over 15-20 s, commands at their limit for 38.6-38.8 of the 40 s; asserted:
/// more than 1 m off, at the limit at least 19 s). With the preset
/// "real-robot" (`sta_bandwidth` 10, `anti_windup` 2, the CLIK's limits at
/// 0.03 m/s and 0.05 rad/s, `ik_weight_base_linear` 5, `ik_level_gain` 4) the
/// end effector never leaves the 1 mm / 1 mrad band after 15 s, through the
/// switch-off (0.59 mm, 0.59 mrad measured), in both orderings; commands at
/// their limit for 568 (Gauss-Seidel) and 114 (Jacobi) steps of the first
/// transient and 4 steps at the switch-off (asserted: at most 1500, at most
/// 10 after settling, none after 20.05 s).
#[test]
fn a_half_metre_per_second_current_is_held_with_the_real_robot_settings() {
    use aiauv_master::analysis::{
        SettleCriterion, analyse, ee_error_max, ee_errors, settle_time_from,
    };
    use aiauv_master::cosim::Ordering;
    // The FMU parameters of the settings the Rust loop tests.
    let settings = preset_overrides(Preset::RealRobot);
    assert!(settings.contains(&(
        "controller".to_string(),
        "anti_windup".to_string(),
        ParamValue::Integer(2)
    )));
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        for with_settings in [false, true] {
            let mut o = current_switched_off(40.0, 0.5, 90.0, 20.0);
            o.ordering = ordering;
            if with_settings {
                o.overrides.extend(settings.iter().cloned());
            }
            let name = format!("{ordering:?}, real-robot settings {with_settings}");
            let out = run(&o).expect("starts");
            assert!(out.failure.is_none(), "{name}: {:?}", out.failure);
            assert!(out.data.iter().all(|x| x.is_finite()), "{name}");
            let an = analyse(&out, SettleCriterion::default()).unwrap();
            let ee = ee_errors(&out);
            let (p, a) = ee_error_max(&ee, 15.0, 20.0).unwrap();
            let again = settle_time_from(&ee, 20.0, SettleCriterion::default(), true);
            eprintln!(
                "{name}: 15-20 s {p:.2e} m {a:.2e} rad, settled again at {again:?}, max thrust {:.2} N, {:?}, after 15 s {:?}",
                an.max_thrust(),
                an.saturation,
                ee_error_max(&ee, 15.0, 41.0)
            );
            let sat = an.saturation;
            if with_settings {
                // Never out of the band after 15 s (0.59 mm, 0.59 mrad measured).
                let (p, a) = ee_error_max(&ee, 15.0, 41.0).unwrap();
                assert!(p < 1e-3 && a < 1e-3, "{name}: after 15 s {p} m, {a} rad");
                assert!(
                    again.is_some_and(|t| (t - 20.0).abs() < 1e-9),
                    "{name}: {again:?}"
                );
                // At the limit in the first transient (568 and 114 steps)
                // and for 4 steps at the switch-off, in the band.
                assert!(sat.steps <= 1500, "{name}: {sat:?}");
                assert!(sat.after_settling <= 10, "{name}: {sat:?}");
                assert!(sat.last.is_some_and(|t| t < 20.05), "{name}: {sat:?}");
            } else {
                assert!(
                    p > 1.0,
                    "{name}: the paper's settings held the pose ({p} m)"
                );
                assert!(sat.seconds >= 19.0, "{name}: {sat:?}");
            }
        }
    }
}

/// Issue 20: the plant's held samples and latency through the packaged FMUs in the Rust
/// master (the sensed system, Gauss-Seidel, 1 ms, 0.3 s, the controller moving the robot):
/// with the pose held at 100 Hz, joint 1 at 50 Hz and 15 ms of latency, every element of
/// `xi_measured` at every communication point is, bit for bit, the true `xi` of its last
/// sample point 15 steps before it (the start state before 15 ms). With the
/// `navigation-grade` preset (through `NamedPreset`, as `--preset` sets it) the pose changes
/// only every 10 steps and the run completes.
#[test]
fn held_samples_and_latency_through_the_packaged_plant() {
    use aiauv_master::cosim::NamedPreset;
    let real = |v: String, x: f64| ("plant".to_string(), v, ParamValue::Real(x));
    let (delay, steps) = (15, 300);
    let mut o = RunOptions::new(common::sensed_ssp());
    o.stop = Some(steps as f64 * 1e-3);
    for i in 1..=6 {
        o.overrides
            .push(real(format!("xi_sample_period[{i}]"), 0.01));
    }
    o.overrides.push(real("xi_sample_period[7]".into(), 0.02));
    o.overrides
        .push(real("xi_latency".into(), delay as f64 * 1e-3));
    let out = run(&o).expect("starts");
    assert!(out.failure.is_none(), "{:?}", out.failure);
    assert_eq!(out.rows(), steps + 1);
    let col = |n: String| out.column(&n).unwrap_or_else(|| panic!("no column {n}"));
    for i in 0..14 {
        let (m, x) = (
            col(format!("xi_measured[{}]", i + 1)),
            col(format!("xi[{}]", i + 1)),
        );
        let period = match i {
            0..6 => 10,
            6 => 20,
            _ => 1,
        };
        let mut moved = 0;
        for k in 0..out.rows() {
            let d = (k - k % period).saturating_sub(delay);
            let (measured, truth) = (out.row(k)[m], out.row(d)[x]);
            assert_eq!(
                measured.to_bits(),
                truth.to_bits(),
                "xi[{}], row {k}",
                i + 1
            );
            moved += usize::from(k > 0 && measured != out.row(k - 1)[m]);
        }
        assert!(moved > 10, "xi_measured[{}] moved {moved} times", i + 1);
    }
    let nav = NamedPreset::from_name("navigation-grade").expect("a plant preset");
    let mut o = RunOptions::new(common::sensed_ssp());
    o.stop = Some(0.1);
    o.overrides = nav.overrides();
    assert!(o.overrides.iter().all(|(c, _, _)| c == "plant"));
    let out = run(&o).expect("starts");
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let m = out.column("xi_measured[1]").unwrap();
    for k in 1..out.rows() {
        let changed = out.row(k)[m] != out.row(k - 1)[m];
        assert!(
            !changed || k % 10 == 0,
            "row {k}: the pose changed between samples"
        );
    }
}

/// What a run with a real sensor did, judged on the plant's true pose: settling into the
/// 5 mm / 5 mrad band (5 s dwell), the largest and RMS end-effector error over the last 10 s,
/// and per thruster the peak-to-peak and the total variation per second of the command over
/// the last 10 s (the robot at rest).
struct AtRest {
    t_s: Option<f64>,
    max: (f64, f64),
    rms: (f64, f64),
    p2p: f64,
    tv_per_s: f64,
    saturated_steps: u64,
}

fn at_rest(out: &aiauv_master::cosim::RunOutcome, stop: f64) -> AtRest {
    use aiauv_master::analysis::{SettleCriterion, analyse, ee_errors, settle_time_from};
    let ee = ee_errors(out);
    let band = SettleCriterion {
        position: 5e-3,
        orientation: 5e-3,
        dwell: 5.0,
    };
    let from = stop - 10.0;
    let last: Vec<_> = ee.iter().filter(|e| e.0 > from).collect();
    let n = last.len() as f64;
    let rms = |f: fn(&&(f64, f64, f64)) -> f64| {
        (last.iter().map(|e| f(e).powi(2)).sum::<f64>() / n).sqrt()
    };
    let max = |f: fn(&&(f64, f64, f64)) -> f64| last.iter().map(f).fold(0.0, f64::max);
    let (mut p2p, mut tv) = (0.0f64, 0.0f64);
    for j in 1..=7 {
        let c = out.column(&format!("tau_thr[{j}]")).expect("thrust column");
        let rows: Vec<f64> = (0..out.rows())
            .filter(|&r| out.row(r)[0] > from)
            .map(|r| out.row(r)[c])
            .collect();
        let (lo, hi) = rows
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
        p2p = p2p.max(hi - lo);
        tv = tv.max(rows.windows(2).map(|w| (w[1] - w[0]).abs()).sum::<f64>() / 10.0);
    }
    AtRest {
        t_s: settle_time_from(&ee, 0.0, band, out.failure.is_none()),
        max: (max(|e| e.1), max(|e| e.2)),
        rms: (rms(|e| e.1), rms(|e| e.2)),
        p2p,
        tv_per_s: tv,
        saturated_steps: analyse(out, SettleCriterion::default())
            .unwrap()
            .saturation
            .steps,
    }
}

/// Issue 20: a navigation-grade sensor suite (the plant preset `navigation-grade`: 1 mm
/// x y z, 5e-4 rad roll and pitch, 1e-3 rad heading, the pose held at 100 Hz, 14-bit joint
/// encoders + 1e-4 rad, 10 ms latency) through the packaged FMUs in the Rust master, the
/// sensed system, 60 s at 1 ms, both orderings, judged on the plant's true pose.
///
/// With the preset `real-sensors` (fmu-controller/README.md, "Real sensors"), measured in
/// both orderings: settled into 5 mm / 5 mrad at 10.363 / 10.362 s; over the last 10 s at
/// most 1.18 / 1.19 mm and 0.50 mrad (RMS 0.59 mm, 0.29 mrad), each thruster within 1.98 N
/// peak-to-peak and 8.4 N/s, never at its limit. Asserted: the bounds (settled by 30 s,
/// within 3 mm and 3 mrad, RMS within 1 mm and 1 mrad, 2.5 N peak-to-peak (the issue asks 2 N:
/// the measured 1.98 N is at it, README "Real sensors" says so), 50 N/s, no step at the limit).
/// With the real-robot settings alone the robot is lost (measured 2.8 / 3.4 m off over the
/// last 10 s, commands at their limit on 58 353-58 475 of the 60 000 steps; asserted: not
/// settled, or more than 0.1 m off).
#[test]
fn a_navigation_grade_sensor_is_held_with_the_real_sensor_settings() {
    use aiauv_master::cosim::Ordering;
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        for controller in ["real-sensors", "real-robot"] {
            let (name, r) = sensed_at_rest(ordering, &["navigation-grade", controller]);
            if controller == "real-sensors" {
                assert!(r.t_s.is_some_and(|t| t < 30.0), "{name}: {:?}", r.t_s);
                assert!(r.max.0 < 3e-3 && r.max.1 < 3e-3, "{name}: {:?}", r.max);
                assert!(r.rms.0 < 1e-3 && r.rms.1 < 1e-3, "{name}: {:?}", r.rms);
                assert!(
                    r.p2p < 2.5 && r.tv_per_s < 50.0,
                    "{name}: {} N {} N/s",
                    r.p2p,
                    r.tv_per_s
                );
                assert_eq!(r.saturated_steps, 0, "{name}");
            } else {
                assert!(r.t_s.is_none() || r.max.0 > 0.1, "{name}: held");
            }
        }
    }
}

/// The sensed system through the packaged FMUs in the Rust master, 60 s at 1 ms, with the
/// named presets applied in order, judged at rest on the plant's true pose (printed).
fn sensed_at_rest(ordering: aiauv_master::cosim::Ordering, presets: &[&str]) -> (String, AtRest) {
    use aiauv_master::cosim::NamedPreset;
    let stop = 60.0;
    let mut o = RunOptions::new(common::sensed_ssp());
    o.stop = Some(stop);
    o.ordering = ordering;
    for p in presets {
        o.overrides
            .extend(NamedPreset::from_name(p).expect("a preset").overrides());
    }
    let out = run(&o).expect("starts");
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let r = at_rest(&out, stop);
    let name = format!("{ordering:?}, {}", presets.join(" + "));
    eprintln!(
        "{name}: t_s {:?}, last 10 s max {:.2} mm {:.2} mrad, RMS {:.2} mm {:.2} mrad, \
         p-p {:.2} N, {:.1} N/s, {} steps at the limit",
        r.t_s,
        r.max.0 * 1e3,
        r.max.1 * 1e3,
        r.rms.0 * 1e3,
        r.rms.1 * 1e3,
        r.p2p,
        r.tv_per_s,
        r.saturated_steps
    );
    (name, r)
}

/// Issue 20's MEMS grade (the plant preset `mems`: 1 cm x y z, 3.5e-3 rad roll and pitch,
/// 1.7e-2 rad heading, the pose held at 50 Hz, 12-bit joint encoders, 20 ms latency) with
/// `real-sensors`, through the packaged FMUs, both orderings: a known limit, held here so that
/// it does not get worse. The issue asks 2 cm, 10 mrad and 5 N peak-to-peak; measured over
/// the last 10 s of 60 s, Gauss-Seidel / Jacobi: never settled, at most 35.4 / 36.2 mm and
/// 12.1 / 12.4 mrad, 38.2 / 36.1 N peak-to-peak, 120 N/s, 1 / 3 steps at the limit in the
/// run. With the innovation schedule on its thresholds alone (no RMS term) the robot was
/// lost, 2 m off. Asserted: within 5 cm and 20 mrad, 50 N peak-to-peak, 150 N/s, at most
/// 20 steps at the limit (about 1.4x the measured: a regression, not the bound).
#[test]
fn a_mems_grade_sensor_is_not_lost_with_the_real_sensor_settings() {
    use aiauv_master::cosim::Ordering;
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let (name, r) = sensed_at_rest(ordering, &["mems", "real-sensors"]);
        assert!(r.max.0 < 0.05 && r.max.1 < 0.02, "{name}: {:?}", r.max);
        assert!(
            r.p2p < 50.0 && r.tv_per_s < 150.0,
            "{name}: {} N {} N/s",
            r.p2p,
            r.tv_per_s
        );
        assert!(r.saturated_steps <= 20, "{name}: {}", r.saturated_steps);
    }
}

/// Issue 20: the preset `real-sensors` with a perfect sensor (the default .ssp, no sensor
/// model) through the packaged FMUs: its band follows the noise (fmu-controller/README.md,
/// "Real sensors") and, finding none, quickens to the paper's observer and the STA to the
/// real-robot settings' 10 rad/s, so the paper's scenario settles and every Table-3 row after
/// settling is within the paper's value, as the issue asks; also under a 0.5 m/s current from
/// ahead (which the paper's settings do not hold). Without it (the band as designed for the
/// navigation grade) the worst row was 19.2x (q2). Measured (GS / Jacobi): t_s 14.655 s,
/// worst 0.373 / 0.375x (q6); with the current t_s 14.653 s, worst 0.421 / 0.422x (q6); no
/// command at its limit (the real-robot settings: 0.374x). Asserted: settled by 15.5 s, every row within 1x, never at the limit.
#[test]
fn the_real_sensor_settings_with_a_perfect_sensor_are_within_table_3() {
    use aiauv_master::analysis::{SettleCriterion, analyse};
    use aiauv_master::cosim::{NamedPreset, Ordering};
    for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
        for current in [0.0, 0.5] {
            let mut o = opts(25.0);
            o.ordering = ordering;
            o.overrides.extend(
                NamedPreset::from_name("real-sensors")
                    .expect("a preset")
                    .overrides(),
            );
            o.overrides.push((
                "plant".into(),
                "current_ned[1]".into(),
                ParamValue::Real(current),
            ));
            let out = run(&o).expect("starts");
            assert!(out.failure.is_none(), "{:?}", out.failure);
            let a = analyse(&out, SettleCriterion::default()).unwrap();
            let t_s = a.settling.as_ref().and_then(|s| s.t_s);
            let worst = a
                .errors
                .iter()
                .filter_map(|r| r.ratio_after().map(|x| (x, r.paper.name)))
                .fold((0.0, ""), |w, x| if x.0 > w.0 { x } else { w });
            let name = format!("{ordering:?}, current {current} m/s");
            eprintln!(
                "{name}: t_s {t_s:?}, worst after / Table 3 {:.3} ({}), {} steps at the limit",
                worst.0, worst.1, a.saturation.steps
            );
            assert!(t_s.is_some_and(|t| t <= 15.5), "{name}: t_s {t_s:?}");
            assert_eq!(
                a.errors
                    .iter()
                    .filter(|r| r.ratio_after().is_some())
                    .count(),
                14
            );
            assert!(
                worst.0 <= 1.0,
                "{name}: {} at {}x Table 3",
                worst.1,
                worst.0
            );
            assert_eq!(a.saturation.steps, 0, "{name}");
        }
    }
}

/// The paper's scenario (the default .ssp: its start values, connections and
/// outputs) through the FMI 3.0 pair, whose arrays the master maps onto the
/// .ssd's FMI 2.0 names, gives the CSV of the FMI 2.0 pair byte for byte
/// (every step written), in both orderings. 2 s (2000 steps) keeps it short.
#[test]
fn the_fmi3_pair_gives_the_csv_of_the_fmi2_pair_bit_for_bit_in_both_orderings() {
    common::fmi3_dir();
    let dir = common::temp_dir("fmi3-csv");
    for ordering in [
        aiauv_master::cosim::Ordering::GaussSeidel,
        aiauv_master::cosim::Ordering::Jacobi,
    ] {
        let mut csv = Vec::new();
        for fmi3 in [false, true] {
            let mut o = opts(2.0);
            o.ordering = ordering;
            o.fmi3 = fmi3;
            let out = run(&o).unwrap_or_else(|e| panic!("{ordering:?}, fmi3 {fmi3}: {e}"));
            assert!(
                out.failure.is_none(),
                "{ordering:?}, fmi3 {fmi3}: {:?}",
                out.failure
            );
            assert_eq!(out.steps_done, 2000);
            let path = dir.join(format!("{ordering:?}-{fmi3}.csv"));
            aiauv_master::report::write_csv(&out, &path, 1).unwrap();
            csv.push(std::fs::read(&path).unwrap());
        }
        assert!(
            csv[0].len() > 100_000,
            "{ordering:?}: {} bytes",
            csv[0].len()
        );
        assert!(
            csv[0] == csv[1],
            "{ordering:?}: the FMI 3.0 pair's CSV differs from the FMI 2.0 pair's"
        );
    }
}

#[test]
fn fmi3_without_the_3_0_files_says_where_they_belong() {
    let d = common::temp_dir("no-fmi3");
    common::package_into(&d);
    let mut o = RunOptions::new(d.join(aiauv_system::SSP_FILE));
    o.stop = Some(0.01);
    o.fmi3 = true;
    let Err(e) = run(&o) else {
        panic!("ran without the 3.0 files")
    };
    let e = message(&e);
    assert!(
        e.contains("3.0/aiauv_") && e.contains("FMI 3.0 build"),
        "{e}"
    );
}
