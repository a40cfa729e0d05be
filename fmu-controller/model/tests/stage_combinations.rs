//! Every combination of stage variants that a preset or a shipped study
//! uses, run together in the closed loop (the default scenario, 20 s, 1 ms,
//! both orderings, against the dynamics crate's plant), each checked for
//! the stages it selects and for the result the README gives it.
//!
//! The combinations: the paper's controller (measured forces, delay
//! detected); the PD baseline; each with a known 100 ms thruster lag; the
//! measurement-noise settings with either law; the real-robot settings, alone,
//! with the measurement-noise settings after them, and with a known lag.

mod common;

use aiauv_controller_model::control_law::{ChannelLaw, Law};
use aiauv_controller_model::controller::{
    AntiWindup, ControlLaw, ControllerSettings, Discretization,
};
use aiauv_dynamics::Params;
use common::episode::{Episode, on_two_threads, run};
use common::{default_scenario, system_settings};

/// What each combination must select, and the bounds of its run.
#[derive(Clone)]
struct Combination {
    name: &'static str,
    settings: ControllerSettings,
    /// The plant's thruster time constant [s] (the controller's is in
    /// `settings`).
    plant_lag: f64,
    /// The law's expected variant on a base (0) and a joint (6) channel, and
    /// its anti-windup (None for the PD baseline).
    base: Option<ChannelLaw>,
    joint: Option<ChannelLaw>,
    anti_windup: Option<AntiWindup>,
    /// Largest settling time [s] (the measured one, both orderings, + 10 %:
    /// a slower settling is a change of behaviour).
    t_s_max: f64,
    /// Largest after-settling error over Table 3, any DOF (measured x 2).
    ratio_max: f64,
}

fn lagged(s: ControllerSettings) -> ControllerSettings {
    ControllerSettings {
        thruster_time_constant: 0.1,
        ..s
    }
}

fn pd(s: ControllerSettings) -> ControllerSettings {
    ControllerSettings {
        control_law: ControlLaw::Pd,
        ..s
    }
}

/// A bandwidth-limited channel; a quiet sensor may raise it to the
/// real-robot settings' 10 rad/s (and the lag's 1 / 0.1 s caps it there).
fn limited(omega_c: f64) -> Option<ChannelLaw> {
    Some(ChannelLaw::Limited {
        omega_c,
        ki_min: 0.25 * omega_c * omega_c,
        omega_quiet: 10.0,
    })
}

fn combinations() -> Vec<Combination> {
    let paper = system_settings();
    let implicit = Some(ChannelLaw::Paper(Discretization::Implicit));
    let lag_base = Some(ChannelLaw::Limited {
        omega_c: 10.0,
        ki_min: 0.0,
        omega_quiet: 10.0,
    });
    let noisy = paper.clone().for_noisy_measurements();
    let real = paper.clone().for_the_real_robot();
    let c = |name, settings, plant_lag, base, joint, anti_windup, t_s_max, ratio_max| Combination {
        name,
        settings,
        plant_lag,
        base,
        joint,
        anti_windup,
        t_s_max,
        ratio_max,
    };
    let back = Some(AntiWindup::BackCalculation);
    let bleed = Some(AntiWindup::Bleed);
    // Bounds: the measured t_s (both orderings) + 10 %, the measured worst
    // after-settling ratio x 2. The measurement-noise settings are for noisy
    // sensors: without noise their loop is still converging when the end
    // effector enters the 1 mm / 1 mrad band (README, "Measurement noise").
    #[rustfmt::skip]
    let table = vec![
        // name, settings, plant lag, base, joint, anti-windup, t_s max, ratio max
        c("paper", paper.clone(), 0.0, implicit, implicit, back, 10.3, 11.0), // 9.339 s, 5.46x
        c("pd", pd(paper.clone()), 0.0, None, None, None, 10.3, 17.0), // 9.339 s, 8.50x
        c("paper, lag", lagged(paper.clone()), 0.1, lag_base, implicit, back, 10.3, 16.0), // 9.351 s, 7.75x
        c("pd, lag", lagged(pd(paper.clone())), 0.1, None, None, None, 10.3, 25.0), // 9.338 s, 12.60x
        c("noisy", noisy.clone(), 0.0, limited(4.0), limited(4.0), back, 11.9, 1100.0), // 10.740 s, 534x
        c("noisy, pd", pd(noisy), 0.0, None, None, None, 10.3, 320.0), // 9.338 s, 159x
        c("real-robot", real.clone(), 0.0, limited(10.0), limited(10.0), bleed, 16.1, 2.0), // 14.655 s, 0.97x
        c("real-robot, noisy", real.clone().for_noisy_measurements(), 0.0, limited(4.0), limited(4.0), bleed, 16.1, 215.0), // 14.674 s, 107x
        c("real-robot, lag", lagged(real), 0.1, limited(10.0), limited(10.0), bleed, 16.1, 5.0), // 14.659 s, 2.48x
    ];
    table
}

/// The stages a combination selects, read off the law it builds.
fn check_stages(c: &Combination) {
    match Law::of(&c.settings) {
        Law::SuperTwisting(l) => {
            assert_eq!(Some(l.channels[0]), c.base, "{}: base channel", c.name);
            assert_eq!(Some(l.channels[6]), c.joint, "{}: joint channel", c.name);
            assert_eq!(Some(l.anti_windup), c.anti_windup, "{}", c.name);
            assert_eq!(l.slow_joint_demand, c.settings.thruster_time_constant > 0.0);
        }
        Law::Pd { kp, kd } => {
            assert!(
                c.base.is_none(),
                "{}: PD where the STA was expected",
                c.name
            );
            assert_eq!((kp, kd), (c.settings.pd_kp, c.settings.pd_kd));
        }
    }
}

fn check_run(c: &Combination, ordering: &str, ep: &Episode) {
    let label = format!("{} ({ordering})", c.name);
    assert!(ep.failed.is_none(), "{label}: {:?}", ep.failed);
    let t_s = ep.t_s.unwrap_or_else(|| panic!("{label}: did not settle"));
    assert!(t_s <= c.t_s_max, "{label}: t_s {t_s} s > {} s", c.t_s_max);
    // None of these runs clips a command: the allocation's demand stays
    // within the thrust and torque limits on every step (counted before the
    // clamp).
    assert_eq!(ep.saturated_steps, 0, "{label}: saturated steps");
    let ratio = ep.worst_table3_ratio().unwrap();
    assert!(
        ratio <= c.ratio_max,
        "{label}: {ratio:.2}x Table 3 > {}x",
        c.ratio_max
    );
}

#[test]
fn every_preset_and_study_combination_runs_together_in_the_closed_loop() {
    let (xi0, sp) = default_scenario();
    let cases: Vec<(Combination, bool)> = combinations()
        .into_iter()
        .flat_map(|c| [(c.clone(), false), (c, true)])
        .collect();
    let results = on_two_threads(&cases, |(c, jacobi)| {
        check_stages(c);
        let params = Params {
            thruster_time_constant: c.plant_lag,
            ..Params::default()
        };
        run(&xi0, &sp, c.settings.clone(), &params, 1e-3, 20.0, *jacobi)
    });
    for ((c, jacobi), ep) in cases.iter().zip(&results) {
        let ordering = if *jacobi { "jacobi" } else { "gauss-seidel" };
        eprintln!(
            "{} ({ordering}): t_s {:?} s, {:.2}x Table 3, largest thrust {:.2} N, saturated {} steps",
            c.name,
            ep.t_s,
            ep.worst_table3_ratio().unwrap_or(f64::NAN),
            ep.max_commanded,
            ep.saturated_steps
        );
    }
    for ((c, jacobi), ep) in cases.iter().zip(&results) {
        check_run(c, if *jacobi { "jacobi" } else { "gauss-seidel" }, ep);
    }
}
