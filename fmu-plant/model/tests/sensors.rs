//! The measured configuration `xi_measured`: exact with the defaults, the configured noise
//! statistics, determinism per seed, exact bias and quantisation, dropout, and the sensor in
//! the FMU state (clone and serialized words), through the plant's `fmi2_export::Model`.

mod common;

use aiauv_plant_model::PlantModel;
use aiauv_plant_model::model::vr;
use aiauv_plant_model::sensor::{Sensor, SensorParams, quantise};
use common::{H, Recorder, drive, initialised, measured, real, run, start_values, vr_of, xi};
use fmi2_export::{Model, ModelError, Values};

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|x| x.to_bits()).collect()
}

/// Per-DOF standard deviations: 1, 2, 3 mm; 1, 2, 3 mrad; 0.5 .. 4 mrad for the joints.
fn stds() -> [f64; 14] {
    [
        1e-3, 2e-3, 3e-3, 1e-3, 2e-3, 3e-3, 0.5e-3, 1e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3, 3.5e-3, 4e-3,
    ]
}

fn set_noise(v: &mut Values, std: &[f64; 14], seed: i32) {
    v.real[vr::XI_NOISE_STD..vr::XI_NOISE_STD + 14].copy_from_slice(std);
    v.integer[vr::NOISE_SEED] = seed;
}

#[test]
fn default_parameters_measure_xi_bit_for_bit() {
    let mut v = start_values();
    // A negative zero stays one (the defaults add nothing, not +0.0).
    v.real[vr::XI0 + 1] = -0.0;
    v.real[vr::XI0 + 2] = 0.25;
    // In initialization mode already (libcosim reads outputs there).
    let mut m = PlantModel::new();
    m.calculate_values(&mut v, &mut Recorder::default())
        .unwrap();
    assert_eq!(bits(&measured(&v)), bits(&xi(&v)));
    assert_eq!(v.real[vr::XI_MEASURED + 1].to_bits(), (-0.0f64).to_bits());
    let (meas, truth) = run(&mut v, 300);
    for (k, (a, b)) in meas.iter().zip(&truth).enumerate() {
        assert_eq!(bits(a), bits(b), "sample {k}");
    }
    // xi moved, so the equality is not the trivial one of a robot at rest.
    let moved = truth[0]
        .iter()
        .zip(&truth[300])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved > 1e-3, "xi moved by {moved}");
}

/// The noise xi_measured - xi has the configured mean (the bias) and standard deviation in
/// every DOF, and is Gaussian.
///
/// N = 20000 samples (one per 1 ms step, the start sample included). For a Gaussian of
/// standard deviation s the sample mean has the standard error s / sqrt(N) (= 0.0071 s) and
/// the sample standard deviation s / sqrt(2 (N - 1)) (= 0.0050 s); the bound is 5 standard
/// errors, which a correct generator exceeds with probability 5.7e-7 per check (about 1.6e-5
/// for all 28). The seed is fixed, so the test is deterministic; the bound says how unlucky a
/// correct implementation would have to be to fail it. Gaussian shape: the fraction of
/// |z| < 1 over the 14 N standardised values is 0.6827 for a Gaussian (0.577 for a uniform
/// of the same variance), with binomial standard error sqrt(0.6827 * 0.3173 / (14 N)); bound
/// 5 of those (0.0044). The paired draws (elements 2k, 2k+1 come from one polar pair) are
/// uncorrelated: |r| <= 5 / sqrt(N) = 0.035.
#[test]
fn noise_has_the_configured_mean_and_standard_deviation() {
    const N: usize = 20_000;
    let std = stds();
    let bias: [f64; 14] = std::array::from_fn(|i| if i % 3 == 0 { 0.0 } else { 0.01 * i as f64 });
    let mut v = start_values();
    set_noise(&mut v, &std, 2026);
    v.real[vr::XI_BIAS..vr::XI_BIAS + 14].copy_from_slice(&bias);
    let (meas, truth) = run(&mut v, N - 1);
    assert_eq!(meas.len(), N);
    let e: Vec<[f64; 14]> = meas
        .iter()
        .zip(&truth)
        .map(|(m, x)| std::array::from_fn(|i| m[i] - x[i]))
        .collect();
    let n = N as f64;
    let mut within_one = 0usize;
    for i in 0..14 {
        let mean = e.iter().map(|r| r[i]).sum::<f64>() / n;
        let var = e.iter().map(|r| (r[i] - mean).powi(2)).sum::<f64>() / (n - 1.0);
        let s = var.sqrt();
        let se_mean = std[i] / n.sqrt();
        let se_std = std[i] / (2.0 * (n - 1.0)).sqrt();
        println!(
            "xi[{}]: bias {:.4e}, mean {:.6e} ({:+.2} SE), std {:.6e} vs {:.1e} ({:+.2} SE)",
            i + 1,
            bias[i],
            mean,
            (mean - bias[i]) / se_mean,
            s,
            std[i],
            (s - std[i]) / se_std
        );
        assert!(
            (mean - bias[i]).abs() <= 5.0 * se_mean,
            "xi[{}]: mean {mean:e}, expected {:e} +- {:e}",
            i + 1,
            bias[i],
            5.0 * se_mean
        );
        assert!(
            (s - std[i]).abs() <= 5.0 * se_std,
            "xi[{}]: std {s:e}, expected {:e} +- {:e}",
            i + 1,
            std[i],
            5.0 * se_std
        );
        within_one += e
            .iter()
            .filter(|r| ((r[i] - bias[i]) / std[i]).abs() < 1.0)
            .count();
    }
    let total = 14.0 * n;
    let p1 = 0.682_689_492_137_086;
    let frac = within_one as f64 / total;
    let se = (p1 * (1.0 - p1) / total).sqrt();
    println!(
        "|z| < 1: {frac:.5} (Gaussian {p1:.5}, bound +- {:.5})",
        5.0 * se
    );
    assert!((frac - p1).abs() <= 5.0 * se, "|z| < 1 in {frac}");
    for k in 0..7 {
        let (a, b) = (2 * k, 2 * k + 1);
        let r = e
            .iter()
            .map(|r| (r[a] - bias[a]) * (r[b] - bias[b]))
            .sum::<f64>()
            / (n * std[a] * std[b]);
        assert!(
            r.abs() <= 5.0 / n.sqrt(),
            "xi[{}], xi[{}]: r = {r}",
            a + 1,
            b + 1
        );
    }
}

#[test]
fn same_seed_same_sequence_different_seed_different() {
    let std = stds();
    let sequence = |seed: i32| {
        let mut v = start_values();
        set_noise(&mut v, &std, seed);
        run(&mut v, 200)
    };
    let (a, truth_a) = sequence(-12345);
    let (b, truth_b) = sequence(-12345);
    let (c, _) = sequence(-12344);
    for k in 0..a.len() {
        assert_eq!(bits(&a[k]), bits(&b[k]), "sample {k}");
    }
    // The noise does not feed back into the plant: the true xi is the same for any seed.
    assert_eq!(truth_a, truth_b);
    let same = (0..a.len())
        .flat_map(|k| (0..14).map(move |i| (k, i)))
        .filter(|&(k, i)| a[k][i] == c[k][i])
        .count();
    assert_eq!(same, 0, "a neighbouring seed shares {same} values");
}

/// Bias and quantisation without noise are exact: y = q round((xi + b) / q), a multiple of q
/// within q / 2 of xi + b.
#[test]
fn bias_and_quantisation_are_exact() {
    let bias: [f64; 14] = std::array::from_fn(|i| 0.003 * (i as f64 - 6.5));
    let quantum: [f64; 14] = std::array::from_fn(|i| {
        if i == 4 {
            0.0
        } else {
            1e-3 * (1 + i % 4) as f64
        }
    });
    let mut v = start_values();
    v.real[vr::XI_BIAS..vr::XI_BIAS + 14].copy_from_slice(&bias);
    v.real[vr::XI_QUANTUM..vr::XI_QUANTUM + 14].copy_from_slice(&quantum);
    let (meas, truth) = run(&mut v, 200);
    let mut distinct = std::collections::HashSet::new();
    for (m, x) in meas.iter().zip(&truth) {
        for i in 0..14 {
            let biased = x[i] + bias[i];
            if quantum[i] == 0.0 {
                assert_eq!(
                    m[i].to_bits(),
                    biased.to_bits(),
                    "xi[{}] biased only",
                    i + 1
                );
                continue;
            }
            let q = quantum[i];
            let expected = q * (biased / q).round();
            assert_eq!(m[i].to_bits(), expected.to_bits(), "xi[{}]", i + 1);
            assert_eq!(quantise(biased, q).to_bits(), expected.to_bits());
            assert!((m[i] - biased).abs() <= 0.5 * q * (1.0 + 1e-12));
            distinct.insert(m[i].to_bits());
        }
    }
    assert!(
        distinct.len() > 14,
        "the quantised values change as xi moves"
    );
}

/// A dropped sample holds the whole last measured vector; the dropout fraction over
/// N = 20000 samples at p = 0.25 is within 5 binomial standard deviations
/// (sqrt(N p (1 - p)) = 61.2 samples) of N p = 5000. With noise on, a sample that is not
/// dropped never repeats the last value exactly (probability 0 in the reals, about 2^-40
/// per element with the 53-bit uniforms), so a repeat identifies a drop.
#[test]
fn dropout_holds_the_last_value_and_its_fraction_matches() {
    const N: usize = 20_000;
    let p = 0.25;
    let params = SensorParams {
        noise_std: stds(),
        dropout_probability: p,
        seed: 99,
        ..SensorParams::none()
    };
    let mut xi = [0.1; 14];
    let mut s = Sensor::start(&xi, &params);
    let mut last = *s.measured();
    let mut dropped = 0usize;
    for k in 0..N {
        xi[k % 14] += 1e-4;
        s.step(k as f64 * H, H, &xi, &params).unwrap();
        let now = *s.measured();
        let repeats = (0..14).filter(|&i| now[i] == last[i]).count();
        assert!(
            repeats == 0 || repeats == 14,
            "sample {k}: {repeats} elements held"
        );
        dropped += (repeats == 14) as usize;
        last = now;
    }
    let expected = N as f64 * p;
    let sd = (N as f64 * p * (1.0 - p)).sqrt();
    println!(
        "dropped {dropped} of {N} (expected {expected} +- {:.0})",
        5.0 * sd
    );
    assert!((dropped as f64 - expected).abs() <= 5.0 * sd);

    // Through the model: the same holds, and p = 1 holds the start sample for ever.
    let mut v = start_values();
    set_noise(&mut v, &stds(), 5);
    v.real[vr::XI_DROPOUT_PROBABILITY] = 0.5;
    let (meas, _) = run(&mut v, 400);
    let held = meas.windows(2).filter(|w| w[0] == w[1]).count();
    assert!((100..=300).contains(&held), "{held} of 400 held at p = 0.5");
    let mut v = start_values();
    set_noise(&mut v, &stds(), 5);
    v.real[vr::XI_DROPOUT_PROBABILITY] = 1.0;
    let (meas, truth) = run(&mut v, 50);
    assert!(meas.iter().all(|m| *m == meas[0]));
    assert_ne!(truth[0], truth[50]);
}

/// The sensor travels with the FMU state: a clone (fmi2GetFMUstate) and the serialized words
/// (fmi2SerializeFMUstate's model part) continue with the same samples, bit for bit, as the
/// run that was never saved.
#[test]
fn saved_states_continue_the_same_noise_sequence() {
    let mut v = start_values();
    set_noise(&mut v, &stds(), 31);
    v.real[vr::XI_DROPOUT_PROBABILITY] = 0.1;
    v.real[real("xi_quantum[3]")] = 1e-4;
    // The sensor's timing and drift, with the delay line and the next sample instants
    // mid-run when the state is taken (step 100: sample instants every 7 and 30 ms, 23 steps of
    // latency, a drift of 20 ms correlation time).
    v.real[vr::XI_SAMPLE_PERIOD..vr::XI_SAMPLE_PERIOD + 6].fill(0.007);
    v.real[real("xi_sample_period[9]")] = 0.03;
    v.real[vr::XI_LATENCY] = 0.023;
    v.real[vr::XI_DRIFT_STD..vr::XI_DRIFT_STD + 14].fill(3e-3);
    v.real[vr::XI_DRIFT_TIME] = 0.02;
    let mut m = initialised(&mut v);
    drive(&mut v);
    let step = |m: &mut PlantModel, v: &mut Values, k: usize| {
        m.do_step(v, k as f64 * H, H, &mut Recorder::default())
            .unwrap();
        measured(v)
    };
    for k in 0..100 {
        step(&mut m, &mut v, k);
    }
    let (snapshot, values_then) = (m.clone(), v.clone());
    let mut words = Vec::new();
    m.serialize_state(&mut words);
    let straight: Vec<_> = (100..200).map(|k| step(&mut m, &mut v, k)).collect();

    let (mut m2, mut v2) = (snapshot, values_then.clone());
    let from_clone: Vec<_> = (100..200).map(|k| step(&mut m2, &mut v2, k)).collect();
    let mut m3 = PlantModel::new();
    let mut v3 = values_then;
    m3.deserialize_state(&words, &v3).unwrap();
    let from_words: Vec<_> = (100..200).map(|k| step(&mut m3, &mut v3, k)).collect();
    for k in 0..100 {
        assert_eq!(bits(&from_clone[k]), bits(&straight[k]), "clone, step {k}");
        assert_eq!(bits(&from_words[k]), bits(&straight[k]), "words, step {k}");
    }
    assert_eq!(v3.real.len(), v.real.len());
    assert_eq!(bits(&v3.real), bits(&v.real), "every value at the end");

    // Damaged words are refused with a message, never restored half-way.
    let check = |edit: &dyn Fn(&mut Vec<f64>), needle: &str| {
        let mut w = words.clone();
        edit(&mut w);
        let e = PlantModel::new().deserialize_state(&w, &v).unwrap_err();
        let ModelError::Error(text) = e else {
            panic!("{e:?}")
        };
        assert!(text.contains(needle), "{text}");
    };
    let expected = format!("expected {}", words.len());
    check(&|w| w[0] = 2.0, "layout version");
    check(&|w| w.truncate(70), "plant state has 70 numbers");
    check(
        &|w| {
            w.remove(0);
        },
        "layout version",
    );
    check(&|w| w.push(0.0), &expected);
    // The sensor's words follow the 53 of the version and the plant's state; of the delay
    // line, only the 24 entries the 23 ms of latency can still need at step 100 are saved.
    let sensor_at = 53;
    assert_eq!(
        words.len(),
        sensor_at + Sensor::FIXED_WORDS + 2 + 24 * 15 + 1
    );
    assert_eq!(
        words.len(),
        sensor_at + Sensor::words(&words[sensor_at..]).unwrap() + 1
    );
    check(&|w| w[sensor_at] = 0.5, "integer in [0, 2^32)");
    check(&|w| w[sensor_at + 1] = -1.0, "integer in [0, 2^32)");
    // The drift generator, a next sample index, the start-time flag, the delay line's slot.
    check(&|w| w[sensor_at + 16] = 0.5, "integer in [0, 2^32)");
    check(&|w| w[sensor_at + 32] = 0.0, "a sample index");
    check(&|w| w[sensor_at + 46] = 0.5, "start time known");
    check(
        &|w| w[sensor_at + 48] = 257.0,
        "delay line holds 257 entries",
    );
    check(&|w| w[sensor_at + 49] = 0.5, "delay line word 1");
    check(&|w| *w.last_mut().unwrap() = 2.0, "thruster failure begun");
    check(&|w| w[sensor_at + 5] = f64::NAN, "expected a finite number");
}

#[test]
fn non_finite_sensor_parameters_are_refused_by_name() {
    let cases = [
        (
            "xi_noise_std[2]",
            f64::INFINITY,
            "xi_noise_std[2] = inf, expected a finite standard deviation >= 0",
        ),
        (
            "xi_bias[3]",
            f64::NEG_INFINITY,
            "xi_bias[3] = -inf, expected a finite bias",
        ),
        (
            "xi_quantum[14]",
            f64::INFINITY,
            "xi_quantum[14] = inf, expected a finite quantum >= 0 (0 = none)",
        ),
        (
            "xi_noise_std[1]",
            -1.0,
            "xi_noise_std[1] = -1, expected a finite standard deviation >= 0",
        ),
        (
            "xi_dropout_probability",
            1.5,
            "xi_dropout_probability = 1.5, expected a probability in [0, 1]",
        ),
        (
            "xi_sample_period[3]",
            -0.01,
            "xi_sample_period[3] = -0.01, expected a finite sample period >= 0 s (0 = every step)",
        ),
        (
            "xi_sample_period[14]",
            f64::NAN,
            "xi_sample_period[14] = NaN, expected a finite sample period >= 0 s (0 = every step)",
        ),
        (
            "xi_latency",
            f64::NAN,
            "xi_latency = NaN, expected a finite latency >= 0 s (at most 255 communication steps)",
        ),
        (
            "xi_latency",
            -1e-3,
            "xi_latency = -0.001, expected a finite latency >= 0 s (at most 255 communication steps)",
        ),
        (
            "xi_drift_std[2]",
            f64::INFINITY,
            "xi_drift_std[2] = inf, expected a finite standard deviation >= 0",
        ),
        (
            "xi_drift_time",
            f64::NAN,
            "xi_drift_time = NaN, expected a finite correlation time > 0 s when an xi_drift_std \
             is not 0 (and >= 0 otherwise)",
        ),
    ];
    for (name, bad, message) in cases {
        let mut v = start_values();
        v.real[vr_of(name)] = bad;
        for init_mode in [false, true] {
            let mut m = PlantModel::new();
            let e = if init_mode {
                m.calculate_values(&mut v, &mut Recorder::default())
            } else {
                m.exit_initialization(&mut v, &mut Recorder::default())
            }
            .unwrap_err();
            assert_eq!(e, ModelError::Error(message.to_string()), "{name}");
        }
    }
}
