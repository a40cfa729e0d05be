//! The loop under white measurement noise on xi (the plant FMU's
//! `xi_measured`), in the Rust closed loop over the dynamics crate's plant:
//! the paper's controller against the measurement-noise mode
//! (`observer_bandwidth`, `sta_bandwidth`; README "Measurement noise").
//!
//! Noise levels are standard deviations per sample at 1 ms, Gaussian and
//! white: sigma_p on x, y, z [m], sigma_a on the Euler angles [rad] and a tenth
//! of sigma_a on the joints [rad] (encoders are finer than an INS).

mod common;

use aiauv_controller_model::controller::ControllerSettings;
use aiauv_controller_model::types::Vec14;
use aiauv_dynamics::Params;
use common::episode::{Conditions, Episode, TABLE3_AFTER, run_with};
use common::{default_scenario, system_settings};

const H: f64 = 1e-3;
const T_END: f64 = 30.0;

fn noise(sigma_p: f64, sigma_a: f64) -> Vec14 {
    Vec14::from_fn(|i, _| match i {
        0..3 => sigma_p,
        3..6 => sigma_a,
        _ => 0.1 * sigma_a,
    })
}

fn run(settings: ControllerSettings, std: Vec14, jacobi: bool) -> Episode {
    let (xi0, sp) = default_scenario();
    let c = Conditions {
        noise_std: std,
        seed: 7,
        ..Default::default()
    };
    run_with(
        &xi0,
        &sp,
        settings,
        &Params::default(),
        H,
        T_END,
        jacobi,
        &c,
    )
}

fn show(label: &str, e: &Episode) {
    println!(
        "{label}: t_s {:?}, ee over the last 5 s {:.1e} m {:.1e} rad, largest command {:.2} N, \
         thrust p-p {:.2e} N, TV {:.2e} N/s over the last 5 s, |xi - xi_d| last 5 s: base {:.1e} m, \
         {:.1e} rad, joints {:.1e} rad, failed {:?}",
        e.t_s,
        e.ee_last5.0,
        e.ee_last5.1,
        e.max_commanded,
        e.p2p_last5.amax(),
        e.tv_last5.amax(),
        e.err_last5.fixed_rows::<3>(0).amax(),
        e.err_last5.fixed_rows::<3>(3).amax(),
        e.err_last5.fixed_rows::<8>(6).amax(),
        e.failed
    );
    println!(
        "{label}: saturated {} steps, last at {:?} s",
        e.saturated_steps, e.last_saturated
    );
}

#[test]
fn the_paper_controller_loses_the_set_point_under_micro_noise() {
    // 1e-6 m / rad of white noise: the dead-beat observer puts it into
    // x3_hat as r / h^2 = 1 m/s^2 per micrometre, and the law cancels x3_hat.
    for jacobi in [false, true] {
        let e = run(system_settings(), noise(1e-6, 1e-6), jacobi);
        show("paper, 1e-6", &e);
        assert!(e.failed.is_none());
        assert!(
            e.t_s.is_none(),
            "the paper's controller settled under noise: {:?}",
            e.t_s
        );
        // It does not settle because the noise drives its commands to the
        // limits: the allocation clips on 95 % of the steps (measured 28 449
        // and 28 494 of 30 000).
        assert!(
            e.saturated_steps as f64 >= 0.8 * 30.0 / H,
            "{} clipped steps",
            e.saturated_steps
        );
    }
}

#[test]
fn the_noise_mode_settles_under_white_noise() {
    // (sigma_p = sigma_a, slowest t_s, largest thrust p-p over the last 5 s):
    // measured 10.76 / 10.78 / 10.82 s and 8.3 / 24.9 / 83.0 N, both orderings.
    // At 1e-3 the thrust reaches the 50 N limit in the noise (the roll
    // channel's); the end effector still settles.
    for (sigma, p2p_max) in [(1e-4, 10.0), (3e-4, 30.0), (1e-3, 100.0)] {
        for jacobi in [false, true] {
            let settings = system_settings().for_noisy_measurements();
            let e = run(settings, noise(sigma, sigma), jacobi);
            show(&format!("noise mode, {sigma:e}, jacobi {jacobi}"), &e);
            assert!(e.failed.is_none(), "{:?}", e.failed);
            let t_s = e.t_s.expect("settles");
            assert!(t_s <= 11.5, "t_s = {t_s}");
            assert!(e.ee_last5.0 <= 1e-3 && e.ee_last5.1 <= 1e-3);
            // The thrust noise stays inside the limits: no step clipped
            // (counted before the clamp; measured 0 at every sigma, the
            // largest command 49.9 N at 1e-3).
            assert_eq!(e.saturated_steps, 0, "clipped steps");
            assert!(e.max_joint_angle <= 65f64.to_radians());
            assert!(
                e.p2p_last5.amax() <= p2p_max,
                "thrust p-p {} N",
                e.p2p_last5.amax()
            );
        }
    }
}

#[test]
fn the_noise_mode_without_noise() {
    // The price of the mode in the noise-free default scenario: slower
    // (10.7 s against the paper's 9.34 s; the STA's 4 rad/s) and converging
    // still after t_s, with the thrust as steady at rest as the paper's
    // controller.
    for jacobi in [false, true] {
        let e = run(
            system_settings().for_noisy_measurements(),
            Vec14::zeros(),
            jacobi,
        );
        show(&format!("noise mode, no noise, jacobi {jacobi}"), &e);
        let t_s = e.t_s.expect("settles");
        assert!(t_s <= 11.5, "t_s = {t_s}");
        // At rest: 2.83e-3 / 2.91e-3 N p-p and 5.7e-4 / 5.8e-4 N/s measured
        // (Gauss-Seidel / Jacobi); bounds about 3x, and never clipped.
        assert!(
            e.p2p_last5.amax() <= 0.01 && e.tv_last5.amax() <= 2e-3,
            "p-p {} N, TV {} N/s",
            e.p2p_last5.amax(),
            e.tv_last5.amax()
        );
        assert_eq!(e.saturated_steps, 0, "clipped steps");
        let after = e.worst_table3_ratio().unwrap();
        let last5 = (0..14)
            .map(|i| e.err_last5[i] / TABLE3_AFTER[i])
            .fold(0.0, f64::max);
        println!("worst error over Table 3: after t_s {after:.0}, over the last 5 s {last5:.2}");
        // Over the last 5 s within 2x Table 3 (measured 1.44x); from t_s
        // on up to ~500x: the loop is still converging when the end
        // effector enters the 1 mm / 1 mrad band.
        assert!(last5 <= 2.0, "last 5 s / Table 3 = {last5}");
    }
}
