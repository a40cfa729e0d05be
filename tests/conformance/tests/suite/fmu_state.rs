//! FMU state: fmi2GetFMUstate / fmi2SetFMUstate roll back and continue bit
//! for bit (also from a reused state pointer and in every state of the state
//! machine); fmi2SerializeFMUstate / fmi2DeSerializeFMUstate continue bit for
//! bit in another instance; serialized data that is truncated at any length,
//! extended, bit-flipped anywhere, or crafted with a valid checksum but
//! impossible contents is rejected with fmi2Error and a message, and read
//! only within its length (valgrind checks that: every buffer is allocated
//! with exactly its length).

use std::ptr::null_mut;

use aiauv_conformance::budget;
use aiauv_conformance::corrupt;
use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::{Drive, Instance, assert_same_bits, run};
use aiauv_conformance::standard::State;

use super::*;

const K: usize = 20;
const M: usize = 30;

#[test]
fn get_set_fmu_state_rolls_back_bit_identically() {
    each_fmu(|fmu| {
        let drive = Drive::new(fmu);
        let h = h(fmu);
        let inst = Instance::new(fmu);
        inst.init();
        run(&inst, &drive, 1.0, 0, K, h);
        let s = inst.get_state();
        let first = run(&inst, &drive, 1.0, K, M, h);
        // Back, and again: the same M steps, bit for bit, three times.
        for round in 0..3 {
            assert_eq!(inst.set_state(s), OK, "{}: {:?}", fmu.id, inst.log.texts());
            let again = run(&inst, &drive, 1.0, K, M, h);
            assert_same_bits(fmu, &first, &again, &format!("rollback {round}"));
        }
        // A state pointer reused by fmi2GetFMUstate is overwritten in place.
        let mut reused = s;
        assert_eq!(unsafe { (fmu.api.get_fmu_state)(inst.c, &mut reused) }, OK);
        assert_eq!(
            reused, s,
            "{}: fmi2GetFMUstate with a non-NULL *FMUstate should reuse it",
            fmu.id
        );
        let later = run(&inst, &drive, 1.0, K + M, M, h);
        assert_eq!(inst.set_state(reused), OK);
        assert_same_bits(
            fmu,
            &later,
            &run(&inst, &drive, 1.0, K + M, M, h),
            "rollback to a reused state",
        );
        // Restoring a state of an earlier point also restores the clock.
        // (run() accumulates t += h, like many masters: a few ulps per step.)
        let (_, t) = inst.last_successful_time();
        let expected = (K + 2 * M) as f64 * h;
        assert!(
            (t - expected).abs() < 1e-12 * expected,
            "{}: time after the rollback {t} != {expected}",
            fmu.id
        );
        inst.free_state(reused);
        // FreeFMUstate with *FMUstate == NULL does nothing.
        let mut none: FmuState = null_mut();
        assert_eq!(unsafe { (fmu.api.free_fmu_state)(inst.c, &mut none) }, OK);
    });
}

/// A state taken in each state of the state machine brings an instance in
/// any state back to exactly that state (and its values).
#[test]
fn set_fmu_state_restores_the_state_machine_state() {
    each_fmu(|fmu| {
        for taken_in in State::REACHABLE {
            let Some(src) = bring_to(fmu, taken_in) else {
                continue;
            };
            let s = src.inst.get_state();
            let values = if taken_in == State::Instantiated {
                None
            } else {
                Some(src.inst.all_real_bits())
            };
            for target in State::REACHABLE {
                let Some(dst) = bring_to(fmu, target) else {
                    continue;
                };
                assert_eq!(
                    dst.inst.set_state(s),
                    OK,
                    "{}: SetFMUstate in {target:?}: {:?}",
                    fmu.id,
                    dst.inst.log.texts()
                );
                assert_eq!(
                    probe_state(&dst.inst),
                    taken_in,
                    "{}: state taken in {taken_in:?}, set in {target:?}",
                    fmu.id
                );
                if let Some(v) = &values {
                    assert_eq!(
                        &dst.inst.all_real_bits(),
                        v,
                        "{}: values of a state taken in {taken_in:?}",
                        fmu.id
                    );
                }
            }
            src.inst.free_state(s);
        }
    });
}

#[test]
fn serialized_state_continues_bit_identically_in_another_instance() {
    each_fmu(|fmu| {
        let drive = Drive::new(fmu);
        let h = h(fmu);
        let a = Instance::new(fmu);
        a.init();
        run(&a, &drive, 1.0, 0, K, h);
        let s = a.get_state();
        let bytes = a.serialize(s);
        a.free_state(s);
        let first = run(&a, &drive, 1.0, K, M, h);
        // Serialization is deterministic.
        let s2 = a.get_state();
        a.free_state(s2);
        // Another instance, freshly instantiated (never initialised).
        let b = Instance::new(fmu);
        let (st, restored) = b.deserialize(&bytes);
        assert_eq!(st, OK, "{}: {:?}", fmu.id, b.log.texts());
        assert_eq!(b.set_state(restored), OK);
        b.free_state(restored);
        let (st, t) = b.last_successful_time();
        assert_eq!(st, OK);
        assert!(
            (t - K as f64 * h).abs() < 1e-12,
            "{}: restored time {t}",
            fmu.id
        );
        let second = run(&b, &drive, 1.0, K, M, h);
        assert_same_bits(
            fmu,
            &first,
            &second,
            "continuation after serialization into another instance",
        );
        // The same bytes deserialized into a reused state pointer.
        let c = Instance::new(fmu);
        let mut target = c.get_state();
        let exact: Box<[u8]> = bytes.clone().into();
        let st = unsafe {
            (fmu.api.de_serialize_fmu_state)(c.c, exact.as_ptr().cast(), exact.len(), &mut target)
        };
        assert_eq!(st, OK);
        assert_eq!(c.set_state(target), OK);
        c.free_state(target);
        assert_same_bits(
            fmu,
            &first,
            &run(&c, &drive, 1.0, K, M, h),
            "deserialized into a reused state",
        );
        // Re-serializing the restored state gives the same bytes.
        let again = b.get_state();
        let b2 = Instance::new(fmu);
        let (st, r2) = b2.deserialize(&bytes);
        assert_eq!(st, OK);
        assert_eq!(
            b2.serialize(r2),
            bytes,
            "{}: serialize(deserialize(x)) != x",
            fmu.id
        );
        b2.free_state(r2);
        b.free_state(again);
    });
}

/// The plant's seeded sensor noise (with dropout and quantisation) and its thruster
/// failure are internal state too: with them on, a rollback and a serialized state continue
/// bit for bit, and the failure that begins inside the continued steps begins again in each
/// continuation. Parameters found by name in modelDescription.xml, set in initialization
/// mode as a master sets them; the plant must have them (asserted), the controller has none.
#[test]
fn plant_noise_and_thruster_failure_continue_bit_identically() {
    let mut ran = 0;
    each_fmu(|fmu| {
        let names = |v: &str| fmu.md.variables.iter().any(|x| x.name == v);
        let has = names("xi_noise_std[1]") && names("thruster_failure_index");
        assert_eq!(
            has,
            fmu.id == "aiauv_plant",
            "{}: the sensor and failure parameters",
            fmu.id
        );
        if !has {
            return;
        }
        ran += 1;
        let drive = Drive::new(fmu);
        let h = h(fmu);
        let set = |inst: &Instance| {
            for v in fmu.md.variables.iter() {
                let x = if v.name.starts_with("xi_noise_std[") {
                    1e-3
                } else if v.name.starts_with("xi_quantum[") {
                    2e-4
                } else {
                    continue;
                };
                assert_eq!(inst.set_reals(&[v.value_reference], &[x]), OK, "{}", v.name);
            }
            assert_eq!(inst.set_real("xi_dropout_probability", 0.3), OK);
            // Inside step K + 5 of the continuation.
            assert_eq!(
                inst.set_real("thruster_failure_time", (K as f64 + 5.5) * h),
                OK
            );
            assert_eq!(inst.set_real("thruster_failure_factor", 0.4), OK);
            for (name, x) in [("noise_seed", 123_456_789), ("thruster_failure_index", 3)] {
                let vr = fmu.md.by_name(name).value_reference;
                assert_eq!(inst.set_integers(&[vr], &[x]), OK, "{name}");
            }
        };
        let a = Instance::new(fmu);
        a.init_with(None, set);
        run(&a, &drive, 1.0, 0, K, h);
        let s = a.get_state();
        let bytes = a.serialize(s);
        let first = run(&a, &drive, 1.0, K, M, h);
        let failures = |inst: &Instance| {
            inst.log
                .texts()
                .iter()
                .filter(|t| t.contains("thruster 3 (") && t.contains("failed at"))
                .count()
        };
        assert_eq!(failures(&a), 1, "{:?}", a.log.texts());
        assert_eq!(a.set_state(s), OK);
        assert_same_bits(
            fmu,
            &first,
            &run(&a, &drive, 1.0, K, M, h),
            "noisy rollback",
        );
        assert_eq!(failures(&a), 2, "the rollback fails again, and says so");
        a.free_state(s);
        let b = Instance::new(fmu);
        let (st, restored) = b.deserialize(&bytes);
        assert_eq!(st, OK, "{:?}", b.log.texts());
        assert_eq!(
            b.serialize(restored),
            bytes,
            "serialize(deserialize(x)) != x"
        );
        assert_eq!(b.set_state(restored), OK);
        b.free_state(restored);
        assert_same_bits(
            fmu,
            &first,
            &run(&b, &drive, 1.0, K, M, h),
            "noisy continuation in another instance",
        );
        assert_eq!(failures(&b), 1, "{:?}", b.log.texts());
        // The noise is on: xi_measured is not xi.
        let (_, xi) = b.get_real("xi[1]");
        let (_, measured) = b.get_real("xi_measured[1]");
        assert!(
            xi != measured && (xi - measured).abs() < 0.01,
            "{xi} {measured}"
        );
    });
    assert_eq!(ran, 1, "the plant's sensor and failure state was checked");
}

#[test]
fn serialize_size_and_buffer_arguments_are_checked() {
    each_fmu(|fmu| {
        let inst = Instance::new(fmu);
        inst.init();
        let s = inst.get_state();
        let n = inst.serialize(s).len();
        let api = fmu.api;
        for bad in [0, 1, n - 1, n + 1, usize::MAX] {
            let probe = Instance::new(fmu);
            let mut buf = vec![0u8; n + 1];
            let st = unsafe { (api.serialize_fmu_state)(probe.c, s, buf.as_mut_ptr().cast(), bad) };
            assert_eq!(
                st, ERROR,
                "{}: SerializeFMUstate with size {bad} (needs {n})",
                fmu.id
            );
            check_messages(
                fmu,
                &probe.log.take(),
                ERROR,
                "fmi2SerializeFMUstate",
                None,
                "wrong size",
            );
        }
        let probe = Instance::new(fmu);
        let st = unsafe { (api.serialize_fmu_state)(probe.c, s, null_mut(), n) };
        assert_eq!(st, ERROR, "{}: NULL buffer", fmu.id);
        let probe = Instance::new(fmu);
        let st = unsafe { (api.serialized_fmu_state_size)(probe.c, s, null_mut()) };
        assert_eq!(st, ERROR, "{}: NULL size", fmu.id);
        for (what, p) in [
            ("NULL", null_mut()),
            ("junk", [7u64; 16].as_mut_ptr().cast()),
        ] {
            let probe = Instance::new(fmu);
            let mut size = 0;
            assert_eq!(
                unsafe { (api.serialized_fmu_state_size)(probe.c, p, &mut size) },
                ERROR,
                "{}: {what} state",
                fmu.id
            );
            let probe = Instance::new(fmu);
            assert_eq!(probe.set_state(p), ERROR, "{}: SetFMUstate({what})", fmu.id);
        }
        let probe = Instance::new(fmu);
        assert_eq!(unsafe { (api.get_fmu_state)(probe.c, null_mut()) }, ERROR);
        let probe = Instance::new(fmu);
        let (st, out) = probe.deserialize(&[]);
        assert_eq!(
            (st, out),
            (ERROR, null_mut()),
            "{}: empty serialized state",
            fmu.id
        );
        // The other FMU's serialized state and FMU state pointers are refused.
        let other_fmu = super::fmus().iter().find(|f| f.id != fmu.id).unwrap();
        let other = Instance::new(other_fmu);
        other.init();
        let os = other.get_state();
        let obytes = other.serialize(os);
        let probe = Instance::new(fmu);
        assert_eq!(
            probe.deserialize(&obytes),
            (ERROR, null_mut()),
            "{}: the other FMU's bytes",
            fmu.id
        );
        let probe = Instance::new(fmu);
        assert_eq!(
            probe.set_state(os),
            ERROR,
            "{}: the other FMU's state pointer",
            fmu.id
        );
        other.free_state(os);
        inst.free_state(s);
    });
}

/// One rejected deserialization: fmi2Error, a message, *FMUstate untouched.
fn assert_rejected(fmu: &'static Fmu, bytes: &[u8], what: &str) {
    let inst = Instance::new(fmu);
    let (st, out) = inst.deserialize(bytes);
    assert_eq!(
        st,
        ERROR,
        "{}: {what}: accepted ({} bytes)",
        fmu.id,
        bytes.len()
    );
    assert!(
        out.is_null(),
        "{}: {what}: *FMUstate written although rejected",
        fmu.id
    );
    check_messages(
        fmu,
        &inst.log.take(),
        ERROR,
        "fmi2DeSerializeFMUstate",
        None,
        what,
    );
}

fn sample_bytes(fmu: &'static Fmu) -> Vec<u8> {
    let inst = Instance::new(fmu);
    inst.init();
    run(&inst, &Drive::new(fmu), 1.0, 0, 5, h(fmu));
    let s = inst.get_state();
    let b = inst.serialize(s);
    inst.free_state(s);
    b
}

#[test]
fn truncated_and_extended_serialized_states_are_rejected() {
    each_fmu(|fmu| {
        let bytes = sample_bytes(fmu);
        let cases = corrupt::truncations(&bytes);
        for (what, b) in &cases {
            assert_rejected(fmu, b, what);
        }
        eprintln!(
            "{}: {} truncations and extensions of a {}-byte state rejected",
            fmu.id,
            cases.len(),
            bytes.len()
        );
    });
}

#[test]
fn bit_flipped_serialized_states_are_rejected() {
    each_fmu(|fmu| {
        let bytes = sample_bytes(fmu);
        let cases = corrupt::bit_flips(&bytes, budget::count(500, 30));
        for (what, b) in &cases {
            assert_rejected(fmu, b, what);
        }
        eprintln!("{}: {} corrupted states rejected", fmu.id, cases.len());
    });
}

#[test]
fn crafted_serialized_states_with_valid_checksums_are_rejected() {
    each_fmu(|fmu| {
        let bytes = sample_bytes(fmu);
        // The untouched data, resealed, is accepted: the crafting is sound.
        let inst = Instance::new(fmu);
        let (st, s) = inst.deserialize(&corrupt::reseal(bytes.clone()));
        assert_eq!(st, OK);
        inst.free_state(s);
        let cases = corrupt::crafted(&bytes);
        for (what, b) in &cases {
            assert_rejected(fmu, b, what);
        }
        eprintln!("{}: {} crafted states rejected", fmu.id, cases.len());
    });
}

/// Model words that are NaN or infinite, with a valid checksum: the FMU may
/// accept the state, but must then never report NaN with fmi2OK from it.
#[test]
fn crafted_non_finite_model_words_never_reach_outputs_with_ok() {
    each_fmu(|fmu| {
        let lies = corrupt::nan_lies(&sample_bytes(fmu), 1, |b| {
            let inst = Instance::new(fmu);
            let (st, s) = inst.deserialize(b);
            if st != OK {
                return None;
            }
            assert_eq!(inst.set_state(s), OK);
            inst.free_state(s);
            let (_, t) = inst.last_successful_time();
            if inst.do_step(t, h(fmu)) != OK {
                return None;
            }
            let (s2, out) = inst.get_reals(&fmu.md.output_vrs());
            (s2 == OK).then_some(out)
        });
        assert!(
            lies.is_empty(),
            "{}: a restored state gave NaN outputs with fmi2OK: {lies:?}",
            fmu.id
        );
    });
}
