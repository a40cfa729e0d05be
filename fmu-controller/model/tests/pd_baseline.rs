//! The PD baseline (`control_law = 1`): it settles the default scenario in
//! both orderings, and switching the law changes only the law: the same
//! reference, the same observer, the same model terms of (21) and the same
//! allocation.

use aiauv_controller_model::control_law::{generalized_force, pd_term};
use aiauv_controller_model::controller::{
    ControlLaw, Controller, ControllerSettings, MeasuredForces,
};
use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::Joints;
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::Vector3;

mod common;

use common::episode::run;
use common::{default_scenario, system_settings};

#[test]
fn pd_settles_the_default_scenario_in_both_orderings() {
    let (xi0, sp) = default_scenario();
    let handles: Vec<_> = [
        (ControlLaw::SuperTwisting, false),
        (ControlLaw::SuperTwisting, true),
        (ControlLaw::Pd, false),
        (ControlLaw::Pd, true),
    ]
    .into_iter()
    .map(|(law, jacobi)| {
        std::thread::spawn(move || {
            let s = ControllerSettings {
                control_law: law,
                ..system_settings()
            };
            (
                law,
                jacobi,
                run(&xi0, &sp, s, &Params::default(), 1e-3, 20.0, jacobi),
            )
        })
    })
    .collect();
    for h in handles {
        let (law, jacobi, ep) = h.join().unwrap();
        eprintln!(
            "{law:?} jacobi={jacobi}: t_s {:?}, worst Table-3 ratio {:?}, max thrust {:.2} N, \
             p2p last 5 s {:.2e} N, TV {:.2e} N/s",
            ep.t_s,
            ep.worst_table3_ratio(),
            ep.max_thrust,
            ep.p2p_last5.amax(),
            ep.tv_last5.amax()
        );
        assert!(ep.failed.is_none(), "{law:?} {jacobi}: {:?}", ep.failed);
        // Measured (1 ms, 20 s): both laws settle at 9.339 s in both
        // orderings (the reference's own approach sets t_s); PD's worst
        // after-settling error is 8.2x (Gauss-Seidel) and 8.5x (Jacobi) the
        // paper's Table 3 (a joint row), STA's 5.5x; PD's largest force
        // 22.4-22.5 N, STA's 24.6 N; at rest both p2p 0.014 N, TV 0.003 N/s.
        let t_s = ep.t_s.expect("settles");
        assert!((t_s - 9.339).abs() <= 0.05, "{law:?} {jacobi}: t_s {t_s}");
        let ratio = ep.worst_table3_ratio().unwrap();
        assert!(ratio <= 10.0, "{law:?} {jacobi}: {ratio}x Table 3");
        assert!(
            ep.max_thrust <= 30.0,
            "{law:?} {jacobi}: {} N",
            ep.max_thrust
        );
        // The smooth-thrust criteria (at most 0.5 N p-p, 20 N/s).
        assert!(ep.p2p_last5.amax() <= 0.5 && ep.tv_last5.amax() <= 20.0);
    }
}

/// From the same state, mid-move (t = 2 s of the default scenario under the
/// super-twisting law), one step with each law and the same inputs: the
/// reference and the observer end the step bit for bit the same; the
/// generalized forces differ by exactly M J^-1 (u_sta - u_pd), the two laws'
/// terms recomputed here from the state before the step; and each output is
/// the allocation of its own tau by the same allocator.
#[test]
fn the_switch_changes_only_the_law() {
    let (xi0, sp) = default_scenario();
    let params = Params::default();
    let robot = Robot::new(&params).unwrap();
    let mut ctl = Controller::new(system_settings()).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(&xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = Vector3::zeros();
    let mut inputs = PlantInputs::zero();
    let h = 1e-3;
    let measured = |s: &PlantState, inputs: &PlantInputs| MeasuredForces {
        thrust: plant::applied_thrust(&robot, s, inputs),
        tau_q: plant::applied_joint_torque(&robot, inputs),
    };
    for _ in 0..2000 {
        let xi = common::xi_of(&s, &mut euler);
        let out = *ctl
            .step_with(&xi, &sp, Some(&measured(&s, &inputs)), h)
            .unwrap();
        inputs.tau_thr = out.tau_thr;
        inputs.tau_q = out.tau_q;
        plant::advance(&robot, &mut s, &inputs, h, h).unwrap();
    }
    let xi = common::xi_of(&s, &mut euler);
    let f = measured(&s, &inputs);
    let before = *ctl.state().unwrap();
    let mut sta = ctl.clone();
    let mut pd = ctl.clone();
    pd.reconfigure(ControllerSettings {
        control_law: ControlLaw::Pd,
        ..pd.settings().clone()
    })
    .unwrap();
    let o_sta = *sta.step_with(&xi, &sp, Some(&f), h).unwrap();
    let o_pd = *pd.step_with(&xi, &sp, Some(&f), h).unwrap();
    let (a, b) = (sta.state().unwrap(), pd.state().unwrap());
    assert_eq!(a.reference, b.reference, "same reference");
    assert_eq!(a.observer, b.observer, "same observer");
    assert_eq!(o_sta.sigma, o_pd.sigma, "same sliding variable");
    assert_eq!(before.delay, 0, "Gauss-Seidel: no delay detected");

    // The two laws' terms, recomputed from the state before the step.
    let r = before.reference.signals();
    let e1 = a.observer.x1_hat - r.x1_d;
    let e2 = a.observer.x2_hat - r.x2_d;
    let u_pd = pd_term(&e1, &e2, &pd.settings().pd_kp, &pd.settings().pd_kd);
    let mut st = before.sta;
    let u_sta = st.step_implicit(&o_sta.sigma, &sta.settings().sta, h);
    let q: Joints = xi.fixed_rows::<8>(6).into_owned();
    let eta2 = xi.fixed_rows::<3>(3).into_owned();
    let expected = generalized_force(&robot.mass_matrix(&q), &eta2, &(u_sta - u_pd));
    let diff = o_sta.tau - o_pd.tau;
    // Rounding of the two evaluations of M J^-1 w on |tau| ~ 1e2: 1e-9.
    assert!(
        (diff - expected).amax() <= 1e-9 * o_sta.tau.amax().max(1.0),
        "tau_sta - tau_pd = {diff}, M J^-1 (u_sta - u_pd) = {expected}"
    );
    assert!(diff.amax() > 1e-6, "the laws differ on this step");

    // Same allocation of each tau.
    let t = robot.thruster_matrix(&q);
    for (o, c) in [(&o_sta, &sta), (&o_pd, &pd)] {
        let mut alloc = before.allocator;
        let a = alloc.allocate(&t, &o.tau, &c.settings().allocation);
        assert_eq!((a.tau_thr, a.tau_q), (o.tau_thr, o.tau_q));
    }
}
