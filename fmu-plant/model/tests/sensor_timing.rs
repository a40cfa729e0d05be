//! The sensor's timing and drift (`xi_sample_period`, `xi_latency`, `xi_drift_std`,
//! `xi_drift_time`): sample and hold at the documented instants, the latency exactly, the
//! drift's statistics, the defaults bit for bit, and the limits refused with a message.

mod common;

use aiauv_plant_model::model::vr;
use aiauv_plant_model::sensor::{LATENCY_STEPS_MAX, N, Sensor, SensorParams, quantise};
use common::{H, Recorder, initialised, real, run, start_values};
use fmi2_export::{Model, ModelError};

/// Whether the communication point k H is the first at or after an instant j P (the rule of
/// `crate::sensor`), computed independently of the model: an instant lies in ((k-1) H, k H].
fn is_sample_point(k: usize, period: f64) -> bool {
    if period == 0.0 || k == 0 {
        return true;
    }
    let tol = 1e-9;
    let before = (((k - 1) as f64 * H + tol) / period).floor();
    let now = ((k as f64 * H + tol) / period).floor();
    now > before
}

/// Each channel holds its value between its sample instants and takes a new one exactly at
/// them: a period of 10 steps (100 Hz), 20 steps (50 Hz), 2.5 steps (instants between
/// communication points: samples at k = 0, 3, 5, 8, 10, ...), shorter than a step (every
/// step) and 0 (every step).
#[test]
fn held_samples_change_only_at_the_sample_instants() {
    let periods: [f64; 14] = [
        0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.02, 0.0025, 4e-4, 0.0, 0.0, 0.0, 0.0, 0.013,
    ];
    let mut v = start_values();
    v.real[vr::XI_SAMPLE_PERIOD..vr::XI_SAMPLE_PERIOD + 14].copy_from_slice(&periods);
    let (meas, truth) = run(&mut v, 400);
    for i in 0..14 {
        let (mut last, mut samples, mut changed) = (0, 0, 0);
        for k in 0..meas.len() {
            if is_sample_point(k, periods[i]) {
                last = k;
                samples += 1;
            }
            assert_eq!(
                meas[k][i].to_bits(),
                truth[last][i].to_bits(),
                "xi_measured[{}] at step {k}: the sample of step {last}",
                i + 1
            );
            changed += usize::from(k > 0 && meas[k][i] != meas[k - 1][i]);
        }
        // It changes at (nearly) every sample instant, since xi moves: not a constant.
        assert!(changed + 2 >= samples, "xi[{}]: {changed} changes", i + 1);
        let expected = if periods[i] <= H {
            401
        } else {
            (0.4 / periods[i] + 1e-9).floor() as usize + 1
        };
        assert_eq!(samples, expected, "xi[{}]: samples in 0.4 s", i + 1);
    }
    // The 2.5-step channel: instants 2.5, 5, 7.5, 10 ms -> points 3, 5, 8, 10.
    let points: Vec<usize> = (0..12).filter(|&k| is_sample_point(k, 0.0025)).collect();
    assert_eq!(points, [0, 3, 5, 8, 10]);
}

/// With `xi_latency` = D steps the measurement is the true state D steps ago, bit for bit (the
/// start state before that); a latency between two points gives the earlier point; with bias
/// and quantisation on, they apply to the delayed state; with a hold period, the held value is
/// the delayed state of the sample instant.
#[test]
fn latency_reports_the_true_state_of_that_long_ago() {
    for (latency, steps) in [(0.01, 10), (0.0105, 11), (0.03, 30), (0.255, 255)] {
        let mut v = start_values();
        v.real[vr::XI_LATENCY] = latency;
        let (meas, truth) = run(&mut v, 600);
        for (k, m) in meas.iter().enumerate() {
            let d = k.saturating_sub(steps);
            assert_eq!(*m, truth[d], "latency {latency}, step {k}");
        }
    }
    let mut v = start_values();
    v.real[vr::XI_LATENCY] = 0.02;
    v.real[vr::XI_SAMPLE_PERIOD..vr::XI_SAMPLE_PERIOD + 14].fill(0.01);
    let bias: [f64; 14] = std::array::from_fn(|i| 1e-3 * i as f64);
    v.real[vr::XI_BIAS..vr::XI_BIAS + 14].copy_from_slice(&bias);
    v.real[real("xi_quantum[9]")] = 3.835e-4;
    let (meas, truth) = run(&mut v, 200);
    for (k, m) in meas.iter().enumerate() {
        let sampled = k - k % 10;
        let d = sampled.saturating_sub(20);
        for i in 0..14 {
            let mut y = truth[d][i];
            if bias[i] != 0.0 {
                y += bias[i];
            }
            if i == 8 {
                y = quantise(y, 3.835e-4);
            }
            assert_eq!(m[i].to_bits(), y.to_bits(), "step {k}, xi[{}]", i + 1);
        }
    }
}

/// The new parameters at their defaults (zero) measure xi bit for bit, so do non-zero periods
/// shorter than the step and a drift std of 0 with any correlation time.
#[test]
fn the_defaults_are_zero_and_measure_xi_bit_for_bit() {
    let v = start_values();
    let p = SensorParams::from_values(&v);
    assert_eq!(p, SensorParams::none());
    let mut v = start_values();
    v.real[vr::XI0 + 1] = -0.0;
    let (meas, truth) = run(&mut v, 100);
    let bits = |x: &[f64; 14]| x.map(f64::to_bits);
    assert!(meas.iter().zip(&truth).all(|(a, b)| bits(a) == bits(b)));
    let mut v = start_values();
    v.real[vr::XI_SAMPLE_PERIOD..vr::XI_SAMPLE_PERIOD + 14].fill(1e-4);
    v.real[vr::XI_DRIFT_TIME] = 5.0;
    let (meas, truth) = run(&mut v, 100);
    assert!(meas.iter().zip(&truth).all(|(a, b)| bits(a) == bits(b)));
}

/// One channel's drift over `n` steps of `h` (true state 0, no other error), from `seed`.
fn drift_series(std: [f64; N], time: f64, h: f64, n: usize, seed: i32) -> Vec<[f64; N]> {
    let p = SensorParams {
        drift_std: std,
        drift_time: time,
        seed,
        ..SensorParams::none()
    };
    let zero = [0.0; N];
    let mut s = Sensor::start(&zero, &p);
    let mut out = vec![*s.measured()];
    for k in 0..n {
        s.step(k as f64 * h, h, &zero, &p).unwrap();
        out.push(*s.measured());
    }
    out
}

/// The drift is a first-order Gauss-Markov process of the configured stationary std and
/// correlation time.
///
/// N = 200001 samples at h = 10 ms of a process with T = 0.1 s: lag-1 autocorrelation
/// rho = exp(-h/T) = 0.9048. For an AR(1) process (large N): the sample mean has the standard
/// error s sqrt((1 + rho) / ((1 - rho) N)) = 0.0100 s, the sample std the relative standard
/// error sqrt((1 + rho^2) / (2 N (1 - rho^2))) = 0.0050, the lag-1 sample autocorrelation the
/// standard error sqrt((1 - rho^2) / N) = 0.00095; each is bounded by 5 standard errors
/// (probability 5.7e-7 per check for a correct generator). The start is stationary: over 2000
/// seeds x 14 channels, b(t0) / std has std 1 within 5 relative standard errors
/// (1 / sqrt(2 x 28000) = 0.0042), and the same for b after one step.
#[test]
fn drift_has_the_configured_std_and_correlation_time() {
    const STEPS: usize = 200_000;
    let (h, time) = (0.01, 0.1);
    let std: [f64; N] = std::array::from_fn(|i| 1e-3 * (1 + i) as f64);
    let b = drift_series(std, time, h, STEPS, 2026);
    let n = b.len() as f64;
    let rho = (-h / time).exp();
    let se_mean = ((1.0 + rho) / ((1.0 - rho) * n)).sqrt();
    let se_std = ((1.0 + rho * rho) / (2.0 * n * (1.0 - rho * rho))).sqrt();
    let se_r1 = ((1.0 - rho * rho) / n).sqrt();
    for i in 0..N {
        let x: Vec<f64> = b.iter().map(|r| r[i] / std[i]).collect();
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        let cov1 = x
            .windows(2)
            .map(|w| (w[0] - mean) * (w[1] - mean))
            .sum::<f64>()
            / (n - 1.0);
        let (s, r1) = (var.sqrt(), cov1 / var);
        println!(
            "xi[{}]: mean {mean:+.4} ({:+.2} SE), std/std {s:.4} ({:+.2} SE), r1 {r1:.5} vs \
             {rho:.5} ({:+.2} SE)",
            i + 1,
            mean / se_mean,
            (s - 1.0) / se_std,
            (r1 - rho) / se_r1
        );
        assert!(mean.abs() <= 5.0 * se_mean, "xi[{}]: mean {mean}", i + 1);
        assert!((s - 1.0).abs() <= 5.0 * se_std, "xi[{}]: std {s}", i + 1);
        assert!((r1 - rho).abs() <= 5.0 * se_r1, "xi[{}]: r1 {r1}", i + 1);
    }
    // The stationary start, and one step later.
    let (mut at0, mut at1) = (Vec::new(), Vec::new());
    for seed in 0..2000 {
        let b = drift_series(std, time, h, 1, seed);
        at0.extend((0..N).map(|i| b[0][i] / std[i]));
        at1.extend((0..N).map(|i| b[1][i] / std[i]));
    }
    for (when, x) in [("start", &at0), ("one step", &at1)] {
        let n = x.len() as f64;
        let s = (x.iter().map(|x| x * x).sum::<f64>() / n).sqrt();
        let se = 1.0 / (2.0 * n).sqrt();
        println!("{when}: std/std {s:.6} ({:+.3} SE)", (s - 1.0) / se);
        assert!((s - 1.0).abs() <= 5.0 * se, "{when}: {s}");
    }
}

/// The drift has its own generator: with it on, the white noise's realisation is the same, and
/// xi_measured - xi is the noise plus the drift (to rounding).
#[test]
fn the_drift_leaves_the_noise_realisation_unchanged() {
    let mut v = start_values();
    v.real[vr::XI_NOISE_STD..vr::XI_NOISE_STD + 14].fill(1e-3);
    v.integer[vr::NOISE_SEED] = 77;
    let (noisy, truth) = run(&mut v.clone(), 50);
    v.real[vr::XI_DRIFT_STD..vr::XI_DRIFT_STD + 14].fill(2e-3);
    v.real[vr::XI_DRIFT_TIME] = 1.0;
    let p = SensorParams::from_values(&v);
    let mut s = Sensor::start(&truth[0], &p);
    let mut drift = vec![*s.drift()];
    for k in 0..50 {
        s.step(k as f64 * H, H, &truth[k + 1], &p).unwrap();
        drift.push(*s.drift());
    }
    let (both, truth2) = run(&mut v, 50);
    assert_eq!(truth, truth2);
    for k in 0..=50 {
        for i in 0..14 {
            let expected = truth[k][i] + drift[k][i] + (noisy[k][i] - truth[k][i]);
            assert!(
                (both[k][i] - expected).abs() < 1e-12,
                "step {k} xi[{}]",
                i + 1
            );
            assert!(drift[k][i] != 0.0);
        }
    }
}

/// A latency longer than the delay line (255 steps of the master's step) is refused at the
/// first step with a message that says the bound, and so is a variable step that would reach
/// past it later; neither panics, and the model steps on after a valid one.
#[test]
fn a_latency_past_the_delay_line_is_refused_with_the_bound() {
    let mut v = start_values();
    v.real[vr::XI_LATENCY] = 0.3;
    let mut m = initialised(&mut v);
    let e = m
        .do_step(&mut v, 0.0, H, &mut Recorder::default())
        .unwrap_err();
    let ModelError::Error(text) = e else {
        panic!("{e:?}")
    };
    assert!(
        text.contains("xi_latency = 0.3 s reaches back past the 255 communication steps"),
        "{text}"
    );
    assert!(text.contains(&format!("{LATENCY_STEPS_MAX} x the communication step")));
    // 10 ms steps hold 2.55 s: fine; then 1 ms steps reach past the line after 255 of them.
    let mut m = initialised(&mut v);
    for k in 0..5 {
        m.do_step(&mut v, k as f64 * 0.01, 0.01, &mut Recorder::default())
            .unwrap();
    }
    let mut t = 0.05;
    let mut refused = None;
    for k in 0..400 {
        match m.do_step(&mut v, t, H, &mut Recorder::default()) {
            Ok(()) => t += H,
            Err(e) => {
                refused = Some((k, e));
                break;
            }
        }
    }
    let (k, e) = refused.expect("refused");
    // After 5 + 251 points the start state is overwritten, and t - 0.3 s = 1 ms is before
    // the oldest point left (10 ms).
    assert_eq!(k, 250, "the step that needs the overwritten point");
    assert!(format!("{e:?}").contains("reaches back past"));
}
