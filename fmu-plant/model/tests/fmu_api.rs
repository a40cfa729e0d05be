//! The sensor and the thruster failure through the plant's FMI 2.0 C API, as a master calls
//! it: the entry points of `exports.rs` compiled into this test for the plant model (the
//! same source the shared library `aiauv_plant.so` is built from). FMU states taken,
//! restored, serialized and deserialized with noise on continue bit for bit; the new
//! parameters' ranges are refused with messages naming the variable, the value and the range.

pub type FmuModel = aiauv_plant_model::PlantModel;
include!("../../../fmi2-export/src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("../../../fmi2-export/tests/support/harness.rs");
}

use std::ptr::null_mut;

use aiauv_plant_model::model::vr;
use fmi2_export::Model;
use harness::{ERROR, Fmu, OK};

const H: f64 = 1e-3;

fn vr_of(name: &str) -> u32 {
    FmuModel::info().variable(name).unwrap().value_reference
}

fn range(at: usize, n: usize) -> Vec<u32> {
    (at as u32..(at + n) as u32).collect()
}

/// An instance with noise, bias, quantisation, dropout and a thruster failure, initialised
/// at t = 0 with some thrust commanded.
fn noisy() -> Fmu {
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(&range(vr::XI_NOISE_STD, 14), &[2e-3; 14]), OK);
    assert_eq!(f.set_real(&[vr_of("xi_bias[2]")], &[0.01]), OK);
    assert_eq!(f.set_real(&[vr_of("xi_quantum[7]")], &[1e-3]), OK);
    assert_eq!(f.set_real(&[vr_of("xi_dropout_probability")], &[0.2]), OK);
    // Held samples, latency and drift: mid-run in the delay line and between sample instants
    // when the state is taken at step 100.
    assert_eq!(f.set_real(&range(vr::XI_SAMPLE_PERIOD, 6), &[0.007; 6]), OK);
    assert_eq!(f.set_real(&[vr_of("xi_latency")], &[0.013]), OK);
    assert_eq!(f.set_real(&range(vr::XI_DRIFT_STD, 14), &[1e-3; 14]), OK);
    assert_eq!(f.set_real(&[vr_of("xi_drift_time")], &[0.05]), OK);
    assert_eq!(f.set_integer(&[vr_of("noise_seed")], &[4711]), OK);
    assert_eq!(f.set_integer(&[vr_of("thruster_failure_index")], &[3]), OK);
    assert_eq!(f.set_real(&[vr_of("thruster_failure_time")], &[0.15]), OK);
    assert_eq!(f.set_real(&[vr_of("thruster_failure_factor")], &[0.25]), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(
        f.set_real(
            &range(vr::TAU_THR, 7),
            &[5.0, -3.0, 10.0, 9.0, 2.0, -4.0, 1.0]
        ),
        OK
    );
    f
}

fn step_and_read(f: &Fmu, k: usize) -> Vec<u64> {
    assert_eq!(f.step(k as f64 * H, H), OK, "{:?}", f.recorder.take());
    let (s, v) = f.get_real(&range(0, vr::N_REAL));
    assert_eq!(s, OK);
    v.iter().map(|x| x.to_bits()).collect()
}

fn serialize(f: &Fmu, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, state, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, state, bytes.as_mut_ptr().cast(), size) },
        OK
    );
    bytes
}

#[test]
fn fmu_states_with_noise_and_failure_continue_bit_for_bit() {
    let f = noisy();
    for k in 0..100 {
        step_and_read(&f, k);
    }
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut state) }, OK);
    let bytes = serialize(&f, state);
    // The failure (0.15 s) and 200 noisy samples (with drops) lie ahead.
    let straight: Vec<_> = (100..300).map(|k| step_and_read(&f, k)).collect();
    // The failure's warning is always delivered (warnings are), once.
    let failure_messages = |f: &Fmu| {
        f.recorder
            .take()
            .iter()
            .filter(|m| m.text.contains("thruster 3 (") && m.text.contains("failed at t = 0.15"))
            .count()
    };
    assert_eq!(failure_messages(&f), 1);

    // fmi2SetFMUstate into the same instance.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, state) }, OK);
    let again: Vec<_> = (100..300).map(|k| step_and_read(&f, k)).collect();
    assert!(again == straight, "restored state diverged");
    assert_eq!(
        failure_messages(&f),
        1,
        "the restored state was taken before the failure"
    );

    // fmi2DeSerializeFMUstate into a fresh instance that was never initialised.
    let g = Fmu::new();
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr().cast(), bytes.len(), &mut restored) },
        OK,
        "{:?}",
        g.recorder.take()
    );
    // serialize(deserialize(x)) == x.
    assert_eq!(serialize(&g, restored), bytes);
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, restored) }, OK);
    let from_bytes: Vec<_> = (100..300).map(|k| step_and_read(&g, k)).collect();
    assert!(from_bytes == straight, "deserialized state diverged");

    // The run did measure noise, drop samples (xi_measured[8], sampled every step), hold the
    // pose between its sample instants and fail the thruster.
    let at = |row: &Vec<u64>, i: usize| f64::from_bits(row[i]);
    let noise = (at(&straight[0], vr::XI_MEASURED) - at(&straight[0], vr::XI)).abs();
    assert!(noise > 0.0 && noise < 0.02, "{noise}");
    let held = straight
        .windows(2)
        .filter(|w| w[0][vr::XI_MEASURED + 7] == w[1][vr::XI_MEASURED + 7])
        .count();
    assert!(held > 10 && held < 80, "{held} of 199 held at p = 0.2");
    let pose_held = straight
        .windows(2)
        .filter(|w| w[0][vr::XI_MEASURED] == w[1][vr::XI_MEASURED])
        .count();
    assert!(pose_held > 160, "{pose_held} of 199 held at 7 ms");
    let last = &straight[199];
    assert_eq!(at(last, vr::THRUST_APPLIED + 2), 0.25 * 10.0);
    assert_eq!(at(last, vr::THRUST_APPLIED + 3), 9.0);

    unsafe {
        fmi2FreeFMUstate(f.c, &mut state);
        fmi2FreeFMUstate(g.c, &mut restored);
    }
}

/// Out-of-range values of the new parameters: fmi2Error, nothing set, and a message with the
/// variable, the value and the range.
#[test]
fn new_parameters_out_of_range_are_refused_with_the_range() {
    let reals: [(&str, f64, &str); 11] = [
        ("xi_noise_std[4]", -1e-3, "[0, inf]"),
        ("xi_sample_period[2]", -0.01, "[0, inf]"),
        ("xi_sample_period[9]", f64::NAN, "[0, inf]"),
        ("xi_latency", -1e-3, "[0, inf]"),
        ("xi_drift_std[14]", -1.0, "[0, inf]"),
        ("xi_drift_time", -30.0, "[0, inf]"),
        ("xi_quantum[9]", -0.5, "[0, inf]"),
        ("xi_dropout_probability", 1.01, "[0, 1]"),
        ("xi_dropout_probability", -0.01, "[0, 1]"),
        ("thruster_failure_factor", 1.5, "[0, 1]"),
        ("thruster_failure_time", f64::NAN, "[-inf, inf]"),
    ];
    for (name, bad, range) in reals {
        let f = Fmu::new();
        let r = vr_of(name);
        assert_eq!(f.set_real(&[r], &[bad]), ERROR, "{name} = {bad}");
        f.expect_error(&format!(
            "value {bad:?} for `{name}` (vr {r}) is outside its range {range}; nothing was set"
        ));
    }
    for (bad, range) in [(-1, "[0, 7]"), (8, "[0, 7]")] {
        let f = Fmu::new();
        let r = vr_of("thruster_failure_index");
        assert_eq!(f.set_integer(&[r], &[bad]), ERROR);
        f.expect_error(&format!(
            "value {bad} for `thruster_failure_index` (vr {r}) is outside its range {range}"
        ));
    }
    // Every seed is a seed.
    let f = Fmu::new();
    assert_eq!(
        f.set_integer(&[vr_of("noise_seed")], &[i32::MIN]),
        OK,
        "{:?}",
        f.recorder.take()
    );
    // An infinite standard deviation passes fmi2SetReal (no maximum) and is refused at
    // fmi2ExitInitializationMode by name.
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(
        f.set_real(&[vr_of("xi_noise_std[5]")], &[f64::INFINITY]),
        OK
    );
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
    f.expect_error("xi_noise_std[5] = inf, expected a finite standard deviation >= 0");

    // A drift without a correlation time is refused at fmi2ExitInitializationMode.
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(&[vr_of("xi_drift_std[3]")], &[5e-3]), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
    f.expect_error("xi_drift_time = 0, expected a finite correlation time > 0 s");

    // A latency longer than 255 steps of the master's step: fmi2Error at the first step, with
    // the bound in the logged message, and no panic.
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(&[vr_of("xi_latency")], &[0.5]), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, H), ERROR);
    f.expect_error("xi_latency = 0.5 s reaches back past the 255 communication steps (0.255");
}
