//! The conformance suite on the FMI 3.0 FMUs: the libraries
//! `lib<id>_fmi3.so` driven through the FMI 3.0 C API only (src/fmi3.rs),
//! as the FMI 2.0 suite (tests/conformance.rs) drives the 2.0 ones. What is
//! tried, per FMU: the state machine of FMI 3.0 Co-Simulation without Event
//! Mode (every function the FMUs support, and the Event Mode ones, in each
//! of the four reachable states, against the standard's table transcribed
//! below; recovery by fmi3Reset bit-identical to a fresh run), the argument
//! checks (NULL arrays, unknown value references, nValues not the sum of the
//! array sizes, value references of another type, a NULL instance: each an
//! fmi3Error with a message, nothing set), and the FMU-state round trip
//! (get/set rollback and serialize/deserialize into a fresh instance, both
//! continuing bit-identically; damaged and foreign serialized states
//! refused). The longer parts of the 2.0 suite (every truncation and bit
//! flip of a serialized state, the instantiate-argument forms, many
//! instances and threads, the fuzz, the magnitude sweep) are in suite3/.

use std::ptr::{null, null_mut};

use aiauv_conformance::fmi3::*;

mod suite3;

const H: f64 = 1e-3;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S3 {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
}

const STATES: [S3; 4] = [
    S3::Instantiated,
    S3::InitializationMode,
    S3::StepMode,
    S3::Terminated,
];

/// FMI 3.0.1, section 4.3 (Co-Simulation state machine, hasEventMode =
/// false, so Event Mode is never entered): the states in which a master may
/// call `function`.
fn allowed(function: &str) -> &'static [S3] {
    use S3::*;
    match function {
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[InitializationMode],
        "fmi3DoStep" | "fmi3Terminate" => &[StepMode],
        "fmi3GetFloat64" | "fmi3GetInt32" => &[InitializationMode, StepMode, Terminated],
        "fmi3SetFloat64" | "fmi3SetInt32" => &[Instantiated, InitializationMode, StepMode],
        "fmi3Reset"
        | "fmi3SetDebugLogging"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => &STATES,
        // Event Mode functions: the FMU never is in Event Mode.
        "fmi3EnterEventMode" | "fmi3EnterStepMode" | "fmi3UpdateDiscreteStates" => &[],
        other => panic!("no rule for {other}"),
    }
}

const FUNCTIONS: [&str; 12] = [
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3DoStep",
    "fmi3Terminate",
    "fmi3GetFloat64",
    "fmi3SetFloat64",
    "fmi3Reset",
    "fmi3SetDebugLogging",
    "fmi3GetFMUState",
    "fmi3EnterEventMode",
    "fmi3EnterStepMode",
    "fmi3UpdateDiscreteStates",
];

fn bring_to(fmu: &'static Fmu3, state: S3) -> Inst3 {
    let mut i = Inst3::new(fmu);
    if state == S3::Instantiated {
        return i;
    }
    assert_eq!(i.enter_init(), OK);
    if state == S3::InitializationMode {
        return i;
    }
    assert_eq!(i.exit_init(), OK);
    if state == S3::StepMode {
        return i;
    }
    i.run(0.0, H, 0, 2);
    // SAFETY: a live instance.
    assert_eq!(unsafe { (fmu.api.terminate)(i.c) }, OK);
    i
}

/// The first input array of the FMU (its vr and size).
fn an_input(fmu: &Fmu3) -> (u32, usize) {
    let v = fmu.md.float64("input")[0];
    (v.vr, v.size)
}

/// Calls `function` on `i` with a correct master's arguments.
fn call(i: &mut Inst3, function: &str) -> Status {
    let api = &i.fmu.api;
    let c = i.c;
    // SAFETY: a live instance and valid argument arrays.
    unsafe {
        match function {
            "fmi3EnterInitializationMode" => {
                (api.enter_initialization_mode)(c, false, 0.0, 0.0, false, 0.0)
            }
            "fmi3ExitInitializationMode" => (api.exit_initialization_mode)(c),
            "fmi3DoStep" => i.step(0.0, H).0,
            "fmi3Terminate" => (api.terminate)(c),
            "fmi3GetFloat64" => i.get_f64(&[0], 1).0,
            "fmi3SetFloat64" => {
                let (vr, n) = an_input(i.fmu);
                i.set_f64(&[vr], &vec![0.0; n])
            }
            "fmi3Reset" => (api.reset)(c),
            "fmi3SetDebugLogging" => (api.set_debug_logging)(c, true, 0, null()),
            "fmi3GetFMUState" => {
                let mut st = null_mut();
                let s = (api.get_fmu_state)(c, &mut st);
                if s == OK {
                    assert_eq!((api.free_fmu_state)(c, &mut st), OK);
                }
                s
            }
            "fmi3EnterEventMode" => (api.enter_event_mode)(c),
            "fmi3EnterStepMode" => (api.enter_step_mode)(c),
            "fmi3UpdateDiscreteStates" => {
                let mut b = [false; 5];
                let mut t = 0.0;
                let [b0, b1, b2, b3, b4] = &mut b;
                (api.update_discrete_states)(c, b0, b1, b2, b3, b4, &mut t)
            }
            other => panic!("no call for {other}"),
        }
    }
}

/// 5 driven steps from a fresh Step Mode: the reference of a recovered run.
fn reference_run(i: &mut Inst3) -> Vec<Vec<u64>> {
    assert_eq!(i.enter_init(), OK, "{}: {:?}", i.fmu.id, i.log.take());
    assert_eq!(i.exit_init(), OK, "{}: {:?}", i.fmu.id, i.log.take());
    i.run(0.0, H, 0, 5)
}

/// fmi3Reset, then a run bit-identical to one of a fresh instance.
fn assert_recovers(i: &mut Inst3, fresh: &[Vec<u64>], what: &str) {
    // SAFETY: a live instance.
    let s = unsafe { (i.fmu.api.reset)(i.c) };
    assert_eq!(s, OK, "{what}: fmi3Reset: {:?}", i.log.take());
    assert_eq!(
        reference_run(i),
        fresh,
        "{what}: the run after fmi3Reset differs from a fresh one"
    );
}

#[test]
fn every_function_in_every_reachable_state_follows_the_standard_table() {
    let mut wrong = Vec::new();
    let mut cases = 0;
    for fmu in fmus3() {
        let fresh = reference_run(&mut Inst3::new(fmu));
        for state in STATES {
            for function in FUNCTIONS {
                cases += 1;
                let mut i = bring_to(fmu, state);
                i.log.take();
                let status = call(&mut i, function);
                let ok = allowed(function).contains(&state);
                let case = format!("{} {function} in {state:?}", fmu.id);
                if ok && status != OK {
                    wrong.push(format!(
                        "{case}: {status}, expected fmi3OK: {:?}",
                        i.log.take()
                    ));
                } else if !ok && status != ERROR {
                    wrong.push(format!("{case}: {status}, expected fmi3Error"));
                } else if !ok && !i.logged_error(function) {
                    wrong.push(format!("{case}: fmi3Error without a message naming it"));
                }
                assert_recovers(&mut i, &fresh, &case);
            }
        }
    }
    assert_eq!(cases, 2 * 4 * FUNCTIONS.len());
    assert!(
        wrong.is_empty(),
        "{} of {cases} cases:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

/// The Float64 inputs as they are now (vr of the first input array).
fn input_now(i: &mut Inst3) -> Vec<u64> {
    let (vr, n) = an_input(i.fmu);
    let (s, v) = i.get_f64(&[vr], n);
    assert_eq!(s, OK);
    v.iter().map(|x| x.to_bits()).collect()
}

/// `status` is fmi3Error with a message naming `function`, the first input
/// is unchanged, and the instance recovers by fmi3Reset.
fn assert_refused(
    i: &mut Inst3,
    status: Status,
    function: &str,
    before: &[u64],
    case: &str,
    fresh: &[Vec<u64>],
) {
    assert_eq!(status, ERROR, "{case}: expected fmi3Error");
    assert!(
        i.logged_error(function),
        "{case}: no message naming {function}"
    );
    assert_eq!(
        input_now(i),
        before,
        "{case}: a refused call changed the input"
    );
    assert_recovers(i, fresh, case);
}

type Call<'a> = Box<dyn Fn(Instance3) -> Status + 'a>;

#[test]
fn null_arrays_bad_value_references_and_wrong_n_values_are_refused() {
    let mut cases = 0;
    for fmu in fmus3() {
        let api = &fmu.api;
        let fresh = reference_run(&mut Inst3::new(fmu));
        let n_vars = fmu.md.vars.len() as u32;
        let (vr, n) = an_input(fmu);
        let buf = std::cell::RefCell::new(vec![0.0; n + 1]);
        let values = vec![0.25; n + 1];
        let out = || buf.borrow_mut().as_mut_ptr();
        let vals = values.as_ptr();
        let (get, set) = ("fmi3GetFloat64", "fmi3SetFloat64");
        // SAFETY (every call): the arrays are as long as the counts passed,
        // or NULL on purpose.
        let mut refused: Vec<(String, &str, Call)> = vec![
            (
                "get NULL vrs".into(),
                get,
                Box::new(|c| unsafe { (api.get_float64)(c, null(), 1, out(), n) }),
            ),
            (
                "get NULL values".into(),
                get,
                Box::new(|c| unsafe { (api.get_float64)(c, &vr, 1, null_mut(), n) }),
            ),
            (
                "set NULL vrs".into(),
                set,
                Box::new(|c| unsafe { (api.set_float64)(c, null(), 1, vals, n) }),
            ),
            (
                "set NULL values".into(),
                set,
                Box::new(|c| unsafe { (api.set_float64)(c, &vr, 1, null(), n) }),
            ),
        ];
        let mut bad_vrs = vec![n_vars, n_vars + 1, (1 << 31) - 1, u32::MAX];
        // A value reference of an Int32 (the controller has some), as Float64.
        if let Some(int) = fmu.md.vars.iter().find(|v| v.ty == Type3::Int32) {
            bad_vrs.push(int.vr);
        }
        for bad in bad_vrs {
            // After a valid one: nothing of the call is done.
            let vrs = [vr, bad];
            refused.push((
                format!("get vr {bad}"),
                get,
                Box::new(move |c| unsafe { (api.get_float64)(c, vrs.as_ptr(), 2, out(), n + 1) }),
            ));
            refused.push((
                format!("set vr {bad}"),
                set,
                Box::new(move |c| unsafe { (api.set_float64)(c, vrs.as_ptr(), 2, vals, n + 1) }),
            ));
        }
        for wrong in [0, n - 1, n + 1] {
            refused.push((
                format!("get nValues {wrong} of {n}"),
                get,
                Box::new(move |c| unsafe { (api.get_float64)(c, &vr, 1, out(), wrong) }),
            ));
            refused.push((
                format!("set nValues {wrong} of {n}"),
                set,
                Box::new(move |c| unsafe { (api.set_float64)(c, &vr, 1, vals, wrong) }),
            ));
        }
        let mut ibuf = vec![0i32; n];
        let mut fbuf = vec![0f32; n];
        let (ip, fp) = (ibuf.as_mut_ptr(), fbuf.as_mut_ptr());
        refused.push((
            "a Float64 by fmi3GetInt32".into(),
            "fmi3GetInt32",
            Box::new(move |c| unsafe { (api.get_int32)(c, &vr, 1, ip, n) }),
        ));
        refused.push((
            "a Float64 by fmi3GetFloat32".into(),
            "fmi3GetFloat32",
            Box::new(move |c| unsafe { (api.get_float32)(c, &vr, 1, fp, n) }),
        ));

        // Each case from Step Mode after 8 steps (assert_refused leaves it after 5).
        let mut i = Inst3::up(fmu);
        i.run(0.0, H, 0, 5);
        for (case, function, f) in &refused {
            cases += 1;
            i.run(5.0 * H, H, 5, 3);
            let before = input_now(&mut i);
            i.log.take();
            let s = f(i.c);
            assert_refused(
                &mut i,
                s,
                function,
                &before,
                &format!("{} {case}", fmu.id),
                &fresh,
            );
        }
        drop(refused);
        // SAFETY: zero counts with NULL arrays: fmi3OK, nothing happens.
        unsafe {
            assert_eq!((api.get_float64)(i.c, null(), 0, null_mut(), 0), OK);
            assert_eq!((api.set_float64)(i.c, null(), 0, null(), 0), OK);
        }
        cases += 2;
        // A NULL instance: fmi3Error, nothing to log through.
        let (mut ev, mut te, mut er, mut last) = (false, false, false, 0.0);
        // SAFETY: a NULL instance on purpose; the other pointers are valid.
        let statuses = unsafe {
            [
                (api.do_step)(
                    null_mut(),
                    0.0,
                    H,
                    false,
                    &mut ev,
                    &mut te,
                    &mut er,
                    &mut last,
                ),
                (api.get_float64)(null_mut(), &vr, 1, out(), n),
                (api.set_float64)(null_mut(), &vr, 1, vals, n),
                (api.enter_initialization_mode)(null_mut(), false, 0.0, 0.0, false, 0.0),
                (api.exit_initialization_mode)(null_mut()),
                (api.terminate)(null_mut()),
                (api.reset)(null_mut()),
                (api.get_fmu_state)(null_mut(), &mut null_mut()),
            ]
        };
        for s in statuses {
            cases += 1;
            assert_eq!(s, ERROR, "{}: a NULL instance", fmu.id);
        }
        // SAFETY: fmi3FreeInstance(NULL) does nothing.
        unsafe { (api.free_instance)(null_mut()) };
        let _ = (&mut ibuf, &mut fbuf);
    }
    // Per FMU: 4 NULL arrays, 5 bad value references (both FMUs have an
    // Int32) x get/set, 3 wrong nValues x get/set, 2 wrong types, 2 zero
    // counts, 8 NULL instances.
    assert_eq!(cases, 2 * (4 + 10 + 6 + 2 + 2 + 8));
}

#[test]
fn fmu_state_rolls_back_and_serialized_state_continues_bit_identically() {
    for fmu in fmus3() {
        let mut i = Inst3::up(fmu);
        i.run(0.0, H, 0, 10);
        let st = i.get_state();
        let t1 = 10.0 * H;
        let a = i.run(t1, H, 10, 20);
        // Rolled back twice through the same state pointer.
        for round in 0..2 {
            // SAFETY: a state of this instance.
            assert_eq!(unsafe { (fmu.api.set_fmu_state)(i.c, st) }, OK);
            assert_eq!(
                i.run(t1, H, 10, 20),
                a,
                "{}: rollback {round} differs",
                fmu.id
            );
        }
        let bytes = i.serialize(st);
        i.free_state(st);

        // Into an instance that was never initialised.
        let mut j = Inst3::new(fmu);
        let mut st2 = null_mut();
        // SAFETY: a buffer of bytes.len() bytes, a valid out pointer.
        let s =
            unsafe { (fmu.api.deserialize_fmu_state)(j.c, bytes.as_ptr(), bytes.len(), &mut st2) };
        assert_eq!(s, OK, "{}: {:?}", fmu.id, j.log.take());
        assert_eq!(
            j.serialize(st2),
            bytes,
            "{}: serialize(deserialize(x)) != x",
            fmu.id
        );
        // SAFETY: a state of this FMU.
        assert_eq!(
            unsafe { (fmu.api.set_fmu_state)(j.c, st2) },
            OK,
            "{:?}",
            j.log.take()
        );
        j.free_state(st2);
        assert_eq!(
            j.run(t1, H, 10, 20),
            a,
            "{}: the deserialized state continues differently",
            fmu.id
        );
    }
}

#[test]
fn damaged_short_and_foreign_serialized_states_are_refused() {
    let fmus = fmus3();
    let sample = |fmu: &'static Fmu3| {
        let mut i = Inst3::up(fmu);
        i.run(0.0, H, 0, 3);
        let st = i.get_state();
        let b = i.serialize(st);
        i.free_state(st);
        b
    };
    let samples: Vec<Vec<u8>> = fmus.iter().map(sample).collect();
    for (k, fmu) in fmus.iter().enumerate() {
        let bytes = &samples[k];
        let mut i = Inst3::up(fmu);
        let refuse = |i: &mut Inst3, b: &[u8], what: &str| {
            let mut st = null_mut();
            // SAFETY: a buffer of b.len() bytes.
            let s = unsafe { (fmu.api.deserialize_fmu_state)(i.c, b.as_ptr(), b.len(), &mut st) };
            assert_eq!(s, ERROR, "{}: {what} accepted", fmu.id);
            assert!(st.is_null(), "{}: {what}: *FMUState set", fmu.id);
            assert!(
                i.logged_error("fmi3DeserializeFMUState"),
                "{}: {what}: no message",
                fmu.id
            );
            // SAFETY: a live instance.
            assert_eq!(unsafe { (fmu.api.reset)(i.c) }, OK);
        };
        for len in [0, 1, bytes.len() / 2, bytes.len() - 1] {
            refuse(
                &mut i,
                &bytes[..len],
                &format!("{len} of {} bytes", bytes.len()),
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        refuse(&mut i, &longer, "one trailing byte");
        for pos in [0, bytes.len() / 3, bytes.len() / 2, bytes.len() - 1] {
            let mut flipped = bytes.clone();
            flipped[pos] ^= 0x10;
            refuse(&mut i, &flipped, &format!("a bit flipped in byte {pos}"));
        }
        refuse(&mut i, &samples[1 - k], "the other FMU's state");
        // A buffer one byte too small for fmi3SerializeFMUState.
        let st = {
            // SAFETY: a live instance.
            assert_eq!(unsafe { (fmu.api.reset)(i.c) }, OK);
            assert_eq!(i.enter_init(), OK);
            assert_eq!(i.exit_init(), OK);
            i.get_state()
        };
        let mut buf = vec![0u8; bytes.len()];
        // SAFETY: the buffer has the length passed.
        let s =
            unsafe { (fmu.api.serialize_fmu_state)(i.c, st, buf.as_mut_ptr(), bytes.len() - 1) };
        assert_eq!(s, ERROR, "{}: a short buffer accepted", fmu.id);
        assert!(
            i.logged_error("fmi3SerializeFMUState"),
            "{}: no message",
            fmu.id
        );
        i.free_state(st);
    }
}
