//! Damaged serialized FMU states through fmi3DeserializeFMUState: the cases
//! of the 2.0 suite (src/corrupt.rs: every truncation, trailing bytes, a
//! flipped bit in every byte, random corruptions, crafted data with a valid
//! checksum) are each refused with fmi3Error, a message naming the function
//! and *FMUState left NULL; non-finite model words (every fifth under
//! valgrind), if accepted, never give a NaN output with fmi3OK.

use aiauv_conformance::budget;
use aiauv_conformance::corrupt;
use aiauv_conformance::fmi3::*;

use crate::H;

/// A state after 5 driven steps, serialized.
fn sample_bytes(fmu: &'static Fmu3) -> Vec<u8> {
    let mut i = Inst3::up(fmu);
    i.run(0.0, H, 0, 5);
    let st = i.get_state();
    let b = i.serialize(st);
    i.free_state(st);
    b
}

/// Each case refused: fmi3Error, *FMUState NULL, a message. One instance for
/// all (a refusal changes nothing in it); returns the number of cases.
fn assert_all_refused(fmu: &'static Fmu3, cases: &[corrupt::Case]) -> usize {
    let mut i = Inst3::new(fmu);
    for (what, b) in cases {
        let (s, st) = i.deserialize(b);
        assert_eq!(s, ERROR, "{}: {what}: accepted ({} bytes)", fmu.id, b.len());
        assert!(
            st.is_null(),
            "{}: {what}: *FMUState written although refused",
            fmu.id
        );
        assert!(
            i.logged_error("fmi3DeserializeFMUState"),
            "{}: {what}: no error message naming fmi3DeserializeFMUState",
            fmu.id
        );
    }
    // The instance still works (after fmi3Reset: an error ends in the error state).
    // SAFETY: a live instance.
    assert_eq!(unsafe { (fmu.api.reset)(i.c) }, OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK);
    i.run(0.0, H, 0, 2);
    cases.len()
}

#[test]
fn every_truncation_and_extension_of_a_serialized_state_is_refused() {
    for fmu in fmus3() {
        let bytes = sample_bytes(fmu);
        let n = assert_all_refused(fmu, &corrupt::truncations(&bytes));
        eprintln!(
            "{}: {n} truncations and extensions of a {}-byte FMI 3.0 state refused",
            fmu.id,
            bytes.len()
        );
    }
}

#[test]
fn bit_flipped_serialized_states_are_refused() {
    for fmu in fmus3() {
        let bytes = sample_bytes(fmu);
        let n = assert_all_refused(fmu, &corrupt::bit_flips(&bytes, budget::count(500, 30)));
        eprintln!("{}: {n} corrupted FMI 3.0 states refused", fmu.id);
    }
}

#[test]
fn crafted_serialized_states_with_valid_checksums_are_refused() {
    for fmu in fmus3() {
        let bytes = sample_bytes(fmu);
        // The untouched data, resealed, is accepted: the crafting is sound.
        let mut i = Inst3::new(fmu);
        let (s, st) = i.deserialize(&corrupt::reseal(bytes.clone()));
        assert_eq!(s, OK, "{}: {:?}", fmu.id, i.log.take());
        i.free_state(st);
        let n = assert_all_refused(fmu, &corrupt::crafted(&bytes));
        eprintln!("{}: {n} crafted FMI 3.0 states refused", fmu.id);
    }
}

#[test]
fn crafted_non_finite_model_words_never_reach_outputs_with_ok() {
    for fmu in fmus3() {
        let outs = fmu.md.float64("output");
        let vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
        let n: usize = outs.iter().map(|v| v.size).sum();
        let lies = corrupt::nan_lies(&sample_bytes(fmu), budget::count(1, 5), |b| {
            let mut i = Inst3::new(fmu);
            let (s, st) = i.deserialize(b);
            if s != OK {
                return None;
            }
            // SAFETY: a state of this instance.
            assert_eq!(unsafe { (fmu.api.set_fmu_state)(i.c, st) }, OK);
            i.free_state(st);
            if i.step(5.0 * H, H).0 != OK {
                return None;
            }
            let (s2, out) = i.get_f64(&vrs, n);
            (s2 == OK).then_some(out)
        });
        assert!(
            lies.is_empty(),
            "{}: a restored state gave NaN outputs with fmi3OK: {lies:?}",
            fmu.id
        );
    }
}
