//! Every exported function in every reachable state of the FMI 2.0
//! Co-Simulation state machine, through the C API of each FMU.
//!
//! For each (state, function): a fresh instance is brought into the state,
//! the function is called with arguments a correct master would pass, and
//! - the status is what the standard's table says: a forbidden call returns
//!   fmi2Error with a message naming the function and the state; an allowed
//!   call succeeds, except the ones the FMU declares unsupported in its
//!   capability flags (fmi2Error with a message) and status queries for kinds
//!   that cannot be retrieved (fmi2Discard per FMI 2.0 section 4.2.3; fmi2Error
//!   is tolerated here and pinned by `status_kinds_that_cannot_be_retrieved_return_discard`);
//! - the state afterwards (found with [`super::probe_state`], which does not
//!   touch the instance) is the standard's: unchanged, the transition of the
//!   call, or `error` after fmi2Error;
//! - an instance left in `error` recovers with fmi2Reset and then reproduces
//!   a fresh instance's run bit for bit.

use std::ffi::CStr;
use std::ptr::{null, null_mut};

use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::Instance;
use aiauv_conformance::md::BaseType;
use aiauv_conformance::standard::{State, allowed, settable};

use super::*;

/// What an allowed call may return when the call itself is correct.
#[derive(Clone, Copy, Debug)]
enum Allowed {
    Ok,
    /// Unsupported by the FMU's capability flags: fmi2Error with a message.
    Unsupported,
    /// A status kind that cannot be retrieved: fmi2Discard (standard) or
    /// fmi2Error (tolerated here, pinned elsewhere).
    NotRetrievable,
}

fn expectation(fmu: &Fmu, function: &str) -> Allowed {
    let md = &fmu.md;
    let supported = |flag: &str| md.flag(flag);
    match function {
        "fmi2GetDirectionalDerivative" if !supported("providesDirectionalDerivative") => {
            Allowed::Unsupported
        }
        "fmi2SetRealInputDerivatives" if !supported("canInterpolateInputs") => Allowed::Unsupported,
        "fmi2GetRealOutputDerivatives"
            if md
                .co_simulation
                .get("maxOutputDerivativeOrder")
                .is_none_or(|v| v == "0") =>
        {
            Allowed::Unsupported
        }
        "fmi2GetFMUstate" | "fmi2SetFMUstate" | "fmi2FreeFMUstate"
            if !supported("canGetAndSetFMUstate") =>
        {
            Allowed::Unsupported
        }
        "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" | "fmi2DeSerializeFMUstate"
            if !supported("canSerializeFMUstate") =>
        {
            Allowed::Unsupported
        }
        // Only while an asynchronous step is pending; FMI 2.0 defines no
        // Integer status kind at all.
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => Allowed::NotRetrievable,
        _ => Allowed::Ok,
    }
}

/// The settable variables of a base type in a state, at their start values.
fn settable_starts(fmu: &Fmu, base: BaseType, state: State) -> (Vec<u32>, Vec<String>) {
    let vars: Vec<_> = fmu
        .md
        .of(base)
        .filter(|v| settable(v, state) && v.start.is_some())
        .collect();
    let vars = if vars.is_empty() {
        // Not a set state: the call is forbidden anyway; pass the first input.
        fmu.md
            .of(base)
            .filter(|v| v.causality == "input")
            .take(1)
            .collect()
    } else {
        vars
    };
    (
        vars.iter().map(|v| v.value_reference).collect(),
        vars.iter()
            .map(|v| v.start.clone().unwrap_or_default())
            .collect(),
    )
}

/// Calls `function` on the instance with a correct master's arguments.
/// Returns the status and, for fmi2FreeInstance, `None`.
fn call(b: &mut Bringup, function: &str) -> Option<Status> {
    let fmu = b.inst.fmu;
    let api = fmu.api;
    let c = b.inst.c;
    let md = &fmu.md;
    let h = h(fmu);
    let all_reals = md.all_real_vrs();
    let all_integers: Vec<u32> = md
        .of(BaseType::Integer)
        .map(|v| v.value_reference)
        .collect();
    let all_booleans: Vec<u32> = md
        .of(BaseType::Boolean)
        .map(|v| v.value_reference)
        .collect();
    let all_strings: Vec<u32> = md.of(BaseType::String).map(|v| v.value_reference).collect();
    let first_input = md.reals("input")[0].value_reference;
    let first_output = md.reals("output")[0].value_reference;
    let mut r = vec![f64::NAN; all_reals.len().max(1)];
    let mut i = vec![0i32; all_integers.len().max(1)];
    let mut s: Vec<FmiString> = vec![null(); all_strings.len().max(1)];
    let mut kind_status: Status = -1;
    // SAFETY: every pointer below is valid for the length passed.
    let status = unsafe {
        match function {
            "fmi2SetDebugLogging" => {
                let cat = c"logStatusError";
                (api.set_debug_logging)(c, TRUE, 1, &cat.as_ptr())
            }
            "fmi2FreeInstance" => {
                for st in [&mut b.saved, &mut b.spare] {
                    b.inst.free_state(std::mem::replace(st, null_mut()));
                }
                (api.free_instance)(c);
                b.inst.c = null_mut();
                return None;
            }
            "fmi2SetupExperiment" => {
                (api.setup_experiment)(c, FALSE, 0.0, md.start_time, FALSE, 0.0)
            }
            "fmi2EnterInitializationMode" => (api.enter_initialization_mode)(c),
            "fmi2ExitInitializationMode" => (api.exit_initialization_mode)(c),
            "fmi2Terminate" => (api.terminate)(c),
            "fmi2Reset" => (api.reset)(c),
            "fmi2GetReal" => {
                let st = (api.get_real)(c, all_reals.as_ptr(), all_reals.len(), r.as_mut_ptr());
                if st == OK {
                    assert_no_nan(fmu, &r, &format!("fmi2GetReal in {:?}", b.state));
                }
                st
            }
            "fmi2GetInteger" => {
                (api.get_integer)(c, all_integers.as_ptr(), all_integers.len(), i.as_mut_ptr())
            }
            "fmi2GetBoolean" => {
                (api.get_boolean)(c, all_booleans.as_ptr(), all_booleans.len(), i.as_mut_ptr())
            }
            "fmi2GetString" => {
                (api.get_string)(c, all_strings.as_ptr(), all_strings.len(), s.as_mut_ptr())
            }
            "fmi2SetReal" => {
                let (vrs, starts) = settable_starts(fmu, BaseType::Real, b.state);
                let v: Vec<f64> = starts.iter().map(|x| x.parse().unwrap_or(0.0)).collect();
                (api.set_real)(c, vrs.as_ptr(), vrs.len(), v.as_ptr())
            }
            "fmi2SetInteger" => {
                let (vrs, starts) = settable_starts(fmu, BaseType::Integer, b.state);
                let v: Vec<i32> = starts.iter().map(|x| x.parse().unwrap_or(0)).collect();
                (api.set_integer)(c, vrs.as_ptr(), vrs.len(), v.as_ptr())
            }
            "fmi2SetBoolean" => {
                let (vrs, starts) = settable_starts(fmu, BaseType::Boolean, b.state);
                let v: Vec<i32> = starts.iter().map(|x| (x == "true") as i32).collect();
                (api.set_boolean)(c, vrs.as_ptr(), vrs.len(), v.as_ptr())
            }
            "fmi2SetString" => {
                let (vrs, _) = settable_starts(fmu, BaseType::String, b.state);
                let v: Vec<FmiString> = vrs.iter().map(|_| c"".as_ptr()).collect();
                (api.set_string)(c, vrs.as_ptr(), vrs.len(), v.as_ptr())
            }
            "fmi2GetFMUstate" => {
                let mut mine: FmuState = null_mut();
                let st = (api.get_fmu_state)(c, &mut mine);
                if !mine.is_null() {
                    b.inst.free_state(mine);
                }
                st
            }
            "fmi2SetFMUstate" => (api.set_fmu_state)(c, b.saved),
            "fmi2FreeFMUstate" => {
                let st = (api.free_fmu_state)(c, &mut b.spare);
                if st == OK {
                    assert!(
                        b.spare.is_null(),
                        "{}: fmi2FreeFMUstate must set *FMUstate to NULL",
                        fmu.id
                    );
                }
                st
            }
            "fmi2SerializedFMUstateSize" => {
                let mut size = 0usize;
                let st = (api.serialized_fmu_state_size)(c, b.saved, &mut size);
                if st == OK {
                    assert!(size > 0, "{}: serialized size 0", fmu.id);
                }
                st
            }
            "fmi2SerializeFMUstate" => {
                let mut size = 0usize;
                assert_eq!((api.serialized_fmu_state_size)(c, b.saved, &mut size), OK);
                let mut buf = vec![0u8; size];
                (api.serialize_fmu_state)(c, b.saved, buf.as_mut_ptr().cast(), size)
            }
            "fmi2DeSerializeFMUstate" => {
                let bytes = b.inst.serialize(b.saved);
                b.inst.log.take();
                let mut out: FmuState = null_mut();
                let st =
                    (api.de_serialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), &mut out);
                if !out.is_null() {
                    b.inst.free_state(out);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => (api.get_directional_derivative)(
                c,
                &first_output,
                1,
                &first_input,
                1,
                &1.0,
                r.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => {
                (api.set_real_input_derivatives)(c, &first_input, 1, &1, &1.0)
            }
            "fmi2GetRealOutputDerivatives" => {
                (api.get_real_output_derivatives)(c, &first_output, 1, &1, r.as_mut_ptr())
            }
            "fmi2DoStep" => (api.do_step)(c, b.t, h, FALSE),
            "fmi2CancelStep" => (api.cancel_step)(c),
            "fmi2GetStatus" => (api.get_status)(c, DO_STEP_STATUS, &mut kind_status),
            "fmi2GetRealStatus" => {
                let mut t = f64::NAN;
                let st = (api.get_real_status)(c, LAST_SUCCESSFUL_TIME, &mut t);
                if st == OK {
                    assert_eq!(
                        t, b.t,
                        "{}: fmi2LastSuccessfulTime in {:?}",
                        fmu.id, b.state
                    );
                }
                st
            }
            "fmi2GetIntegerStatus" => {
                (api.get_integer_status)(c, LAST_SUCCESSFUL_TIME, i.as_mut_ptr())
            }
            "fmi2GetBooleanStatus" => {
                let mut v: Boolean = -7;
                let st = (api.get_boolean_status)(c, TERMINATED, &mut v);
                if st == OK {
                    assert_eq!(
                        v, FALSE,
                        "{}: fmi2Terminated: the models never ask to stop",
                        fmu.id
                    );
                }
                st
            }
            "fmi2GetStringStatus" => (api.get_string_status)(c, PENDING_STATUS, s.as_mut_ptr()),
            "fmi2GetTypesPlatform" => {
                let p = (api.get_types_platform)();
                assert_eq!(CStr::from_ptr(p).to_str(), Ok("default"), "{}", fmu.id);
                OK
            }
            "fmi2GetVersion" => {
                let p = (api.get_version)();
                assert_eq!(CStr::from_ptr(p).to_str(), Ok("2.0"), "{}", fmu.id);
                OK
            }
            "fmi2Instantiate" => {
                // A second instance while this one is in the state.
                let other = Instance::new(fmu);
                other.init();
                OK
            }
            other => panic!("no call for {other}"),
        }
    };
    Some(status)
}

/// The state after an allowed call returned fmi2OK.
fn transition(function: &str, before: State) -> State {
    match function {
        "fmi2EnterInitializationMode" => State::InitializationMode,
        "fmi2ExitInitializationMode" | "fmi2DoStep" => State::StepComplete,
        "fmi2Terminate" => State::Terminated,
        "fmi2Reset" => State::Instantiated,
        // `saved` was taken in stepComplete.
        "fmi2SetFMUstate" => State::StepComplete,
        _ => before,
    }
}

/// (cases run, states reached) for one FMU.
fn matrix(fmu: &'static Fmu) -> (usize, Vec<State>) {
    const RECOVERY_STEPS: usize = 3;
    let reference = reference_run(fmu, RECOVERY_STEPS);
    let mut cases = 0;
    let mut reached = Vec::new();
    for state in State::REACHABLE {
        if bring_to(fmu, state).is_none() {
            continue;
        }
        reached.push(state);
        for function in FUNCTION_NAMES {
            let mut b = bring_to(fmu, state).expect("reached above");
            let context = format!("{function} in {}", state.name());
            assert_eq!(
                probe_state(&b.inst),
                state,
                "{}: bring-up to {state:?}",
                fmu.id
            );
            b.inst.log.take();
            let Some(status) = call(&mut b, function) else {
                // fmi2FreeInstance: nothing is left to check but that the process
                // lives on (and, under valgrind, that nothing leaked).
                cases += 1;
                continue;
            };
            let messages = b.inst.log.take();
            assert!(
                (OK..=PENDING).contains(&status),
                "{}: {context}: status {status} is not an fmi2Status",
                fmu.id
            );
            assert_ne!(
                status, PENDING,
                "{}: {context}: fmi2Pending from an FMU that cannot run asynchronously",
                fmu.id
            );
            let is_allowed = allowed(function, state);
            let expected_state = if !is_allowed {
                assert_eq!(
                    status, ERROR,
                    "{}: {context} is forbidden by the standard: expected fmi2Error",
                    fmu.id
                );
                check_messages(
                    fmu,
                    &messages,
                    status,
                    function,
                    Some(state.name()),
                    &context,
                );
                State::Error
            } else {
                match expectation(fmu, function) {
                    Allowed::Ok => {
                        assert_eq!(
                            status, OK,
                            "{}: {context} is allowed: expected fmi2OK; messages {messages:?}",
                            fmu.id
                        );
                        check_messages(fmu, &messages, status, function, None, &context);
                        transition(function, state)
                    }
                    Allowed::Unsupported => {
                        assert_eq!(
                            status, ERROR,
                            "{}: {context}: unsupported by the capability flags: expected fmi2Error",
                            fmu.id
                        );
                        check_messages(fmu, &messages, status, function, None, &context);
                        State::Error
                    }
                    Allowed::NotRetrievable => {
                        assert!(
                            status == DISCARD || status == ERROR,
                            "{}: {context}: a status kind that cannot be retrieved: expected fmi2Discard, got {}",
                            fmu.id,
                            status_name(status)
                        );
                        check_messages(fmu, &messages, status, function, None, &context);
                        if status == ERROR { State::Error } else { state }
                    }
                }
            };
            let after = probe_state(&b.inst);
            assert_eq!(
                after,
                expected_state,
                "{}: {context} returned {}: state afterwards",
                fmu.id,
                status_name(status)
            );
            if after == State::Error {
                assert_recovers(&b.inst, &reference, RECOVERY_STEPS, &context);
            }
            // Counted once every check of the case has run.
            cases += 1;
        }
    }
    (cases, reached)
}

/// The states the matrix must cover for each FMU, from its documented behaviour
/// rather than from what [`bring_to`] managed: every FMU reaches the five states
/// that need no failed step; stepFailed only an FMU whose fmi2DoStep answers
/// non-finite inputs with fmi2Discard, which the controller does (it refuses
/// the step and keeps its outputs) and the plant does not (fmi2Error).
fn expected_states(fmu: &Fmu) -> Vec<State> {
    let step_failed = match fmu.id {
        "aiauv_controller" => true,
        "aiauv_plant" => false,
        other => panic!("{other}: say here whether it reaches stepFailed"),
    };
    State::REACHABLE
        .into_iter()
        .filter(|&s| s != State::StepFailed || step_failed)
        .collect()
}

#[test]
fn every_function_in_every_reachable_state_follows_the_standard_table() {
    let mut total = 0;
    each_fmu(|fmu| {
        let (cases, reached) = matrix(fmu);
        eprintln!(
            "{}: {} states x {} functions = {cases} cases ({:?})",
            fmu.id,
            reached.len(),
            FUNCTION_NAMES.len(),
            reached
        );
        // A state that bring_to cannot reach any more is skipped without a failing
        // case: compare with the expected states, not with `reached` itself.
        let expected = expected_states(fmu);
        assert_eq!(
            reached, expected,
            "{}: the states the matrix covered",
            fmu.id
        );
        assert_eq!(
            cases,
            expected.len() * FUNCTION_NAMES.len(),
            "{}: cases checked to the end",
            fmu.id
        );
        total += cases;
    });
    eprintln!("state machine: {total} cases in total");
}

/// The controller answers non-finite measurements with fmi2Discard, which is
/// the only way into stepFailed; pin that the matrix covers it there.
#[test]
fn step_failed_is_reached_where_the_fmu_discards() {
    each_fmu(|fmu| {
        let reached = bring_to(fmu, State::StepFailed).is_some();
        if fmu.id == "aiauv_controller" {
            assert!(
                reached,
                "the controller must discard a step with non-finite measurements"
            );
        }
    });
}

/// FMI 2.0 section 4.2.3: "If a status is required which cannot be retrieved
/// by the slave it returns fmi2Discard." Returning fmi2Error instead moves the
/// instance into `error`, so a master that polls a status kills it.
#[test]
fn status_kinds_that_cannot_be_retrieved_return_discard() {
    const CASES: [&str; 6] = [
        "fmi2GetStatus(fmi2DoStepStatus)",
        "fmi2GetStatus(fmi2PendingStatus)",
        "fmi2GetIntegerStatus(fmi2LastSuccessfulTime)",
        "fmi2GetStringStatus(fmi2PendingStatus)",
        "fmi2GetRealStatus(fmi2Terminated)",
        "fmi2GetBooleanStatus(fmi2LastSuccessfulTime)",
    ];
    each_fmu(|fmu| {
        let mut wrong = Vec::new();
        for (k, what) in CASES.iter().enumerate() {
            let b = bring_to(fmu, State::StepComplete).unwrap();
            let (c, api) = (b.inst.c, fmu.api);
            let (mut st, mut i, mut s, mut r) = (-1, 0, null(), 0.0);
            // SAFETY: valid out-pointers.
            let status = unsafe {
                match k {
                    0 => (api.get_status)(c, DO_STEP_STATUS, &mut st),
                    1 => (api.get_status)(c, PENDING_STATUS, &mut st),
                    2 => (api.get_integer_status)(c, LAST_SUCCESSFUL_TIME, &mut i),
                    3 => (api.get_string_status)(c, PENDING_STATUS, &mut s),
                    4 => (api.get_real_status)(c, TERMINATED, &mut r),
                    _ => (api.get_boolean_status)(c, LAST_SUCCESSFUL_TIME, &mut i),
                }
            };
            if status != DISCARD {
                wrong.push(format!("{what} -> {}", status_name(status)));
            }
        }
        assert!(
            wrong.is_empty(),
            "{}: expected fmi2Discard (FMI 2.0 section 4.2.3), got {wrong:?}",
            fmu.id
        );
    });
}
