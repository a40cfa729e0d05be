//! The FMI 2.0 C API of the export layer, called the way a master calls it:
//! through the exported `fmi2*` functions of `exports.rs`, compiled into this
//! test with the oscillator test model.

include!("support/oscillator.rs");
pub type FmuModel = Oscillator;
include!("../src/exports.rs");
mod harness {
    #![allow(dead_code, unused_imports)]
    include!("support/harness.rs");
}

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi2_export::types::*;
use harness::{DISCARD, ERROR, FATAL, Fmu, OK};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}
const STATES: [St; 7] = [
    St::Instantiated,
    St::Init,
    St::StepComplete,
    St::StepFailed,
    St::Terminated,
    St::Error,
    St::Fatal,
];

fn bring_to(s: St) -> Fmu {
    let f = match s {
        St::Instantiated => Fmu::new(),
        St::Init => {
            let f = Fmu::new();
            assert_eq!(f.setup(0.0, None), OK);
            assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
            f
        }
        _ => Fmu::initialized(0.0),
    };
    match s {
        St::StepFailed => {
            assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_DISCARD]), OK);
            assert_eq!(f.step(0.0, 0.01), DISCARD);
        }
        St::Terminated => assert_eq!(unsafe { fmi2Terminate(f.c) }, OK),
        St::Error => assert_eq!(f.set_real(&[vr::X], &[1.0]), ERROR),
        St::Fatal => {
            assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_PANIC]), OK);
            assert_eq!(f.step(0.0, 0.01), FATAL);
        }
        _ => {}
    }
    f.recorder.take();
    f
}

/// The FMI 2.0.4 Co-Simulation call-sequence table (section 4.2.4), typed in
/// from the standard independently of the implementation's table: the states
/// (i = instantiated, n = initializationMode, c = stepComplete, f = stepFailed,
/// t = terminated, e = error, x = fatal) in which each function may be called.
/// fmi2FreeInstance in `fatal` is the one documented deviation.
const SPEC: [(&str, &str); 31] = [
    ("fmi2SetDebugLogging", "incfte"),
    ("fmi2FreeInstance", "incftex"),
    ("fmi2SetupExperiment", "i"),
    ("fmi2EnterInitializationMode", "i"),
    ("fmi2ExitInitializationMode", "n"),
    ("fmi2Terminate", "cf"),
    ("fmi2Reset", "incfte"),
    ("fmi2GetReal", "ncfte"),
    ("fmi2GetInteger", "ncfte"),
    ("fmi2GetBoolean", "ncfte"),
    ("fmi2GetString", "ncfte"),
    ("fmi2SetReal", "inc"),
    ("fmi2SetInteger", "inc"),
    ("fmi2SetBoolean", "inc"),
    ("fmi2SetString", "inc"),
    ("fmi2GetFMUstate", "incfte"),
    ("fmi2SetFMUstate", "incfte"),
    ("fmi2FreeFMUstate", "incfte"),
    ("fmi2SerializedFMUstateSize", "incfte"),
    ("fmi2SerializeFMUstate", "incfte"),
    ("fmi2DeSerializeFMUstate", "incfte"),
    ("fmi2GetDirectionalDerivative", "ncfte"),
    ("fmi2SetRealInputDerivatives", "inc"),
    ("fmi2GetRealOutputDerivatives", "cfte"),
    ("fmi2DoStep", "c"),
    ("fmi2CancelStep", ""),
    ("fmi2GetStatus", "cft"),
    ("fmi2GetRealStatus", "cft"),
    ("fmi2GetIntegerStatus", "cft"),
    ("fmi2GetBooleanStatus", "cft"),
    ("fmi2GetStringStatus", "cft"),
];

fn letter(s: St) -> char {
    match s {
        St::Instantiated => 'i',
        St::Init => 'n',
        St::StepComplete => 'c',
        St::StepFailed => 'f',
        St::Terminated => 't',
        St::Error => 'e',
        St::Fatal => 'x',
    }
}

/// Functions that return fmi2Error even where they are allowed (unsupported
/// features, or status kinds that only exist for asynchronous steps).
const ALWAYS_ERROR: [&str; 3] = [
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
];

/// Status kinds a synchronous FMU never has: fmi2Discard (FMI 2.0 4.2.3),
/// which leaves the instance in its state.
const ALWAYS_DISCARD: [&str; 3] = [
    "fmi2GetStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetStringStatus",
];

/// Calls `name` with valid arguments. `donor` is a stepping instance whose
/// FMU state can be restored into `f`.
fn call(f: &mut Fmu, name: &str, donor: &Fmu) -> fmi2Status {
    let c = f.c;
    let mut size = 0usize;
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(donor.c, &mut fs) }, OK);
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(donor.c, fs, &mut size) },
        OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(donor.c, fs, bytes.as_mut_ptr(), size) },
        OK
    );
    let (mut r, mut i, mut b) = (0.0, 0, 0);
    let mut st = fmi2Status::fmi2OK;
    let mut s: fmi2String = null();
    let status = unsafe {
        match name {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2True, 0, null()),
            "fmi2FreeInstance" => {
                fmi2FreeInstance(c);
                f.c = null_mut();
                OK
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, &vr::X, 1, &mut r),
            "fmi2GetInteger" => fmi2GetInteger(c, &vr::STEPS, 1, &mut i),
            "fmi2GetBoolean" => fmi2GetBoolean(c, &vr::AT_REST, 1, &mut b),
            "fmi2GetString" => fmi2GetString(c, null(), 0, null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, &vr::F, 1, &0.5),
            "fmi2SetInteger" => fmi2SetInteger(c, &vr::FAULT, 1, &0),
            "fmi2SetBoolean" => fmi2SetBoolean(c, null(), 0, null()),
            "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let mut mine: fmi2FMUstate = null_mut();
                let st = fmi2GetFMUstate(c, &mut mine);
                if !mine.is_null() {
                    assert_eq!(fmi2FreeFMUstate(donor.c, &mut mine), OK);
                }
                st
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, fs),
            "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut null_mut()),
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, fs, &mut size),
            "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(c, fs, bytes.as_mut_ptr(), size),
            "fmi2DeSerializeFMUstate" => {
                let mut out: fmi2FMUstate = null_mut();
                let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut out);
                if !out.is_null() {
                    assert_eq!(fmi2FreeFMUstate(donor.c, &mut out), OK);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, &vr::X, 1, &vr::F, 1, &1.0, &mut r)
            }
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &vr::F, 1, &1, &1.0),
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, &vr::X, 1, &1, &mut r)
            }
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 0.01, fmi2False),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut st),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2LastSuccessfulTime, &mut i),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, &mut s),
            other => panic!("no call for {other}"),
        }
    };
    assert_eq!(unsafe { fmi2FreeFMUstate(donor.c, &mut fs) }, OK);
    status
}

#[test]
fn every_function_in_every_state_follows_the_standard_table() {
    let donor = Fmu::initialized(0.0);
    let mut checked = 0;
    for (name, allowed) in SPEC {
        for s in STATES {
            let mut f = bring_to(s);
            let status = call(&mut f, name, &donor);
            let msgs = f.recorder.take();
            let illegal = msgs
                .iter()
                .any(|m| m.text.contains("illegal call sequence"));
            if allowed.contains(letter(s)) {
                assert!(!illegal, "{name} in {s:?} must be allowed: {msgs:#?}");
                if ALWAYS_DISCARD.contains(&name) {
                    assert_eq!(status, DISCARD, "{name} in {s:?}");
                    assert!(
                        msgs.iter().any(|m| m.status == DISCARD),
                        "{name} in {s:?} must say why: {msgs:#?}"
                    );
                } else if ALWAYS_ERROR.contains(&name) {
                    assert_eq!(status, ERROR, "{name} in {s:?}");
                    assert!(
                        msgs.iter().any(|m| m.status == ERROR),
                        "{name} in {s:?} must say why: {msgs:#?}"
                    );
                } else {
                    assert_eq!(status, OK, "{name} in {s:?}: {msgs:#?}");
                    assert!(
                        msgs.iter().all(|m| m.status < ERROR),
                        "{name} in {s:?}: {msgs:#?}"
                    );
                }
            } else {
                assert_eq!(status, ERROR, "{name} in {s:?} must be refused");
                assert!(
                    illegal,
                    "{name} in {s:?} must log an illegal call sequence: {msgs:#?}"
                );
                let m = msgs
                    .iter()
                    .find(|m| m.text.contains("illegal call sequence"))
                    .unwrap();
                assert_eq!(m.category, "logStatusError");
                assert!(
                    m.text.starts_with(name),
                    "the message names the function: {}",
                    m.text
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 31 * 7);
}

#[test]
fn implementation_table_equals_the_standard_table() {
    use fmi2_export::state::{Func, State};
    let letter_of = |s: State| match s {
        State::Instantiated => 'i',
        State::InitializationMode => 'n',
        State::StepComplete => 'c',
        State::StepFailed => 'f',
        State::Terminated => 't',
        State::Error => 'e',
        State::Fatal => 'x',
    };
    for f in Func::ALL {
        let spec = SPEC.iter().find(|(n, _)| *n == f.name()).unwrap().1;
        let implemented: String = State::ALL
            .into_iter()
            .filter(|s| f.allowed_states().contains(*s))
            .map(letter_of)
            .collect();
        assert_eq!(implemented, spec, "{}", f.name());
    }
}

#[test]
fn an_error_moves_to_the_error_state_and_reset_recovers() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_real(&[vr::X], &[2.0]), ERROR);
    f.expect_error("initial=calculated");
    assert_eq!(f.step(0.0, 0.01), ERROR);
    f.expect_error("illegal call sequence: called in state error");
    // Values stay readable for debugging.
    assert_eq!(f.real(vr::X), 1.0);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(f.setup(0.0, None), OK);
}

#[test]
fn instantiate_checks_type_guid_and_callbacks() {
    let g = harness::guid();
    let msgs = Fmu::try_new("me", fmi2ModelExchange, &g, false)
        .err()
        .expect("model exchange is refused");
    assert!(
        msgs.iter()
            .any(|m| m.status == ERROR && m.text.contains("fmi2ModelExchange")),
        "{msgs:#?}"
    );

    let msgs = Fmu::try_new(
        "x",
        fmi2CoSimulation,
        "{00000000-0000-0000-0000-000000000000}",
        false,
    )
    .err()
    .unwrap();
    let m = &msgs[0];
    assert!(
        m.text.contains(&g) && m.text.contains("{00000000-0000-0000-0000-000000000000}"),
        "expected vs actual: {}",
        m.text
    );
    assert_eq!(m.instance, "x");

    let name = c"n";
    let guid = CString::new(g.clone()).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "no callbacks: refused");

    // No logger: accepted (nothing can be reported, but the FMU works).
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    assert_eq!(unsafe { fmi2SetReal(c, &vr::X, 1, &1.0) }, ERROR);
    unsafe { fmi2FreeInstance(c) };

    // A path as instance name, resource locations in several forms.
    for loc in [
        c"file:///tmp/r",
        c"file:////tmp/r",
        c"file:/tmp/r",
        c"http://x/y",
    ] {
        let rec = harness::Recorder::default();
        let cb = harness::callbacks(&rec);
        let c = unsafe {
            fmi2Instantiate(
                c"/models/plant.fmu".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                loc.as_ptr(),
                &cb,
                0,
                1,
            )
        };
        assert!(!c.is_null(), "{loc:?}");
        unsafe { fmi2FreeInstance(c) };
    }

    let rec = harness::Recorder::default();
    let cb = harness::callbacks(&rec);
    let c = unsafe { fmi2Instantiate(null(), fmi2CoSimulation, guid.as_ptr(), null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(rec.take()[0].text.contains("instanceName"));
}

#[test]
fn free_instance_works_without_terminate_and_ignores_null() {
    for s in STATES {
        let mut f = bring_to(s);
        unsafe { fmi2FreeInstance(f.c) };
        f.c = null_mut();
    }
    unsafe { fmi2FreeInstance(null_mut()) };
}

#[test]
fn null_and_foreign_components_are_errors() {
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(null_mut(), &vr::X, 1, &mut x) }, ERROR);
    assert_eq!(unsafe { fmi2DoStep(null_mut(), 0.0, 1.0, 0) }, ERROR);
    let mut not_an_instance = [0u64; 8];
    assert_eq!(
        unsafe { fmi2Terminate(not_an_instance.as_mut_ptr().cast()) },
        ERROR
    );
    // An FMU state is not a component either.
    let f = Fmu::initialized(0.0);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
    assert_eq!(unsafe { fmi2Terminate(s) }, ERROR);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
    assert!(s.is_null());
}

#[test]
fn array_arguments_are_checked() {
    let f = Fmu::initialized(0.0);
    let mut out = [0.0; 2];
    // nvr = 0 with null arrays is fine.
    assert_eq!(unsafe { fmi2GetReal(f.c, null(), 0, null_mut()) }, OK);
    assert_eq!(unsafe { fmi2SetReal(f.c, null(), 0, null()) }, OK);
    assert_eq!(
        unsafe { fmi2GetReal(f.c, null(), 1, out.as_mut_ptr()) },
        ERROR
    );
    f.expect_error("argument vr is NULL");
    let f = Fmu::initialized(0.0);
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr::X, 1, null_mut()) }, ERROR);
    f.expect_error("argument value is NULL");
    let f = Fmu::initialized(0.0);
    assert_eq!(unsafe { fmi2SetInteger(f.c, &vr::FAULT, 1, null()) }, ERROR);
    f.expect_error("argument value is NULL");
}

#[test]
fn unknown_value_references_per_type() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.get_real(&[vr::X, 13]).0, ERROR);
    f.expect_error("unknown value reference 13: Real value references are 0..=12");
    let f = Fmu::initialized(0.0);
    assert_eq!(f.get_integer(&[2]).0, ERROR);
    f.expect_error("Integer value references are 0..=1");
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_boolean(&[5], &[1]), ERROR);
    f.expect_error("unknown value reference 5");
    let f = Fmu::initialized(0.0);
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(f.c, &0, 1, &mut s) }, ERROR);
    f.expect_error("this model has no String variables");
}

#[test]
fn setting_follows_causality_variability_and_initial() {
    // Instantiated: parameters, inputs, initial=exact and initial=approx.
    let f = Fmu::new();
    assert_eq!(
        f.set_real(
            &[vr::K, vr::C, vr::F, vr::X_PEAK, vr::PERIOD],
            &[9.0, 0.1, 1.0, 0.5, 2.0]
        ),
        OK
    );
    assert_eq!(f.set_boolean(&[vr::RK4], &[0]), OK);
    assert_eq!(f.set_real(&[vr::X], &[1.0]), ERROR);
    f.expect_error("initial=calculated");
    let f = Fmu::new();
    assert_eq!(f.set_real(&[vr::OMEGA_N], &[1.0]), ERROR);
    f.expect_error("calculatedParameter");
    let f = Fmu::new();
    assert_eq!(f.set_integer(&[vr::STEPS], &[1]), ERROR);

    // Initialization mode: approx no longer, exact still.
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(&[vr::K, vr::X_PEAK], &[9.0, 0.5]), OK);
    assert_eq!(f.set_real(&[vr::PERIOD], &[2.0]), ERROR);
    f.expect_error("initial=approx");

    // Stepping: inputs and tunable parameters only.
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_real(&[vr::F, vr::C], &[1.0, 0.2]), OK);
    assert_eq!(f.set_integer(&[vr::FAULT], &[0]), OK);
    assert_eq!(f.set_real(&[vr::K], &[1.0]), ERROR);
    f.expect_error("fixed parameters can only be set before fmi2ExitInitializationMode");
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_boolean(&[vr::RK4], &[1]), ERROR);
    f.expect_error("cannot set `rk4`");
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_real(&[vr::X_PEAK], &[1.0]), ERROR);
}

#[test]
fn a_rejected_set_changes_nothing() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_real(&[vr::F, vr::C], &[5.0, -1.0]), ERROR);
    f.expect_error("outside its range [0, inf]");
    // F was checked first and valid, but the call is atomic.
    assert_eq!(f.real(vr::F), 0.0);
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_real(&[vr::F], &[f64::NAN]), ERROR);
    f.expect_error("NaN");
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_integer(&[vr::FAULT], &[4]), ERROR);
    f.expect_error("value 4 for `fault` (vr 0) is outside its range [0, 3]");
}

#[test]
fn getters_recompute_lazily_in_initialization_mode() {
    let f = Fmu::new();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.set_real(&[vr::K, vr::M, vr::X0], &[9.0, 4.0, 0.25]), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    // libcosim reads outputs here: they must already follow the parameters.
    assert_eq!(f.real(vr::X), 0.25);
    assert_eq!(f.real(vr::OMEGA_N), 1.5);
    assert_eq!(f.set_real(&[vr::X0], &[0.5]), OK);
    assert_eq!(f.real(vr::X), 0.5);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    // energy = k x^2 / 2 = 9 * 0.25 / 2
    assert_eq!(f.real(vr::ENERGY), 1.125);
}

/// x(t) = x0 cos(w t) for the undamped, unforced oscillator. RK4's global
/// error is ~ (w h)^4 w t / 120 relative: with w = 2, h = 1e-3, t = 10 that is
/// ~3e-12; 1e-9 leaves room for rounding over 10^4 substeps. Explicit Euler at
/// the same step grows the amplitude by exp((w h)^2 n / 2) - 1 ~ 2% (checked
/// to be > 1e-3), so a broken integrator, a skipped step or a wrong time fails.
#[test]
fn stepping_through_the_c_api_matches_the_analytic_solution() {
    for rk4 in [true, false] {
        let f = Fmu::new();
        assert_eq!(f.set_boolean(&[vr::RK4], &[rk4 as i32]), OK);
        assert_eq!(f.setup(0.0, Some(10.0)), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
        let h = 0.01;
        let mut t = 0.0;
        // Accumulate t += h like fmpy; 1000 steps drift from n h by ~1e-13.
        for _ in 0..1000 {
            assert_eq!(f.step(t, h), OK);
            t += h;
        }
        let exact = (2.0 * 10.0f64).cos();
        let err = (f.real(vr::X) - exact).abs();
        if rk4 {
            assert!(err < 1e-9, "RK4 error {err}");
        } else {
            assert!(err > 1e-3, "Euler must be visibly worse: {err}");
        }
        assert_eq!(f.get_integer(&[vr::STEPS]).1[0], 10_000);
        let (s, last) = f.last_successful_time();
        assert_eq!(s, OK);
        assert!((last - 10.0).abs() < 1e-9);
        // At the stop time: a further step is refused.
        assert_eq!(f.step(t, h), ERROR);
        f.expect_error("past stopTime");
    }
}

#[test]
fn do_step_checks_its_arguments() {
    let f = Fmu::initialized(1.0);
    assert_eq!(
        f.step(1.0 + 0.5e-9, 0.1),
        OK,
        "within 1e-9 relative of t = 1"
    );
    let t = 1.1 + 0.5e-9;
    let f2 = Fmu::initialized(1.0);
    assert_eq!(f2.step(1.0 + 1e-6, 0.1), ERROR);
    f2.expect_error("currentCommunicationPoint must equal the FMU's time 1.0");
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let g = Fmu::initialized(0.0);
        assert_eq!(g.step(0.0, h), ERROR, "h = {h}");
        g.expect_error("communicationStepSize must be finite and > 0");
    }
    // The FMU follows the master's clock: the next point is t + h as the master sees it.
    assert_eq!(f.step(t, 0.1), OK);
}

#[test]
fn a_discarded_step_is_rolled_back() {
    let f = Fmu::initialized(0.0);
    for i in 0..5 {
        assert_eq!(f.step(i as f64 * 0.01, 0.01), OK);
    }
    let before = f.snapshot_bits(vr::N_REAL);
    assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_DISCARD]), OK);
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut fs) }, OK);
    assert_eq!(f.step(0.05, 0.01), DISCARD);
    let msgs = f.recorder.take();
    assert!(
        msgs.iter()
            .any(|m| m.status == DISCARD && m.text.contains("rolled back")),
        "{msgs:#?}"
    );
    let after = f.snapshot_bits(vr::N_REAL);
    assert_eq!(before.0, after.0, "Real values as before the step");
    assert_eq!(before.1[1], after.1[1], "step count as before the step");
    assert_eq!(f.last_successful_time(), (OK, 0.05));
    // stepFailed: no further step without restoring a state.
    assert_eq!(f.step(0.05, 0.01), ERROR);
    f.expect_error("illegal call sequence: called in state stepFailed");
}

#[test]
fn discard_then_restore_and_retry() {
    let f = Fmu::initialized(0.0);
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut fs) }, OK);
    assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_DISCARD]), OK);
    assert_eq!(f.step(0.0, 0.02), DISCARD);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, fs) }, OK);
    // The snapshot was taken with fault = 0 in stepComplete.
    assert_eq!(f.step(0.0, 0.01), OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut fs) }, OK);
}

#[test]
fn a_failed_step_is_rolled_back_and_moves_to_error() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.step(0.0, 0.01), OK);
    let x = f.real(vr::X);
    assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_ERROR]), OK);
    assert_eq!(f.step(0.01, 0.01), ERROR);
    f.expect_error("values rolled back to t = 0.01");
    assert_eq!(f.real(vr::X).to_bits(), x.to_bits());
    assert_eq!(f.step(0.01, 0.01), ERROR);
    f.expect_error("state error");
}

#[test]
fn a_panicking_model_is_fatal_not_an_abort() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.set_integer(&[vr::FAULT], &[FAULT_PANIC]), OK);
    assert_eq!(f.step(0.0, 0.01), FATAL);
    let msgs = f.recorder.take();
    let m = msgs
        .iter()
        .find(|m| m.status == FATAL)
        .expect("a fatal message");
    assert_eq!(m.category, "logStatusFatal");
    assert!(m.text.contains("fault input asks to panic"), "{}", m.text);
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr::X, 1, &mut x) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, ERROR);
    f.expect_error("failed fatally");
    // fmi2FreeInstance (in Drop) still releases it.
}

fn run_steps(
    f: &Fmu,
    t0: f64,
    n: usize,
    force: impl Fn(usize) -> f64,
) -> Vec<(Vec<u64>, Vec<i32>, Vec<i32>)> {
    (0..n)
        .map(|i| {
            assert_eq!(f.set_real(&[vr::F], &[force(i)]), OK);
            assert_eq!(f.step(t0 + i as f64 * 0.01, 0.01), OK);
            f.snapshot_bits(vr::N_REAL)
        })
        .collect()
}

#[test]
fn reset_reruns_bit_identically() {
    let force = |i: usize| (i as f64 * 0.37).sin();
    let f = Fmu::new();
    let run = |f: &Fmu| {
        assert_eq!(f.set_real(&[vr::C, vr::X0], &[0.3, 0.8]), OK);
        assert_eq!(f.setup(0.0, Some(1.0)), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
        let r = run_steps(f, 0.0, 100, force);
        assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
        r
    };
    let first = run(&f);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    // After reset the parameters are back at their start values.
    let mut k = 0.0;
    assert_eq!(unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr::X0, 1, &mut k) }, OK);
    assert_eq!(k, 1.0);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    let second = run(&f);
    assert_eq!(first, second);
    // And a fresh instance gives the same.
    assert_eq!(run(&Fmu::new()), first);
}

#[test]
fn fmu_state_continuation_is_bit_identical_also_in_another_instance() {
    let force = |i: usize| 0.5 * (i as f64 * 0.11).cos();
    let a = Fmu::initialized(0.0);
    assert_eq!(a.set_real(&[vr::C], &[0.2]), OK);
    run_steps(&a, 0.0, 30, force);
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.c, &mut fs) }, OK);
    let reference = run_steps(&a, 0.3, 50, force);

    // Back in the same instance.
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, fs) }, OK);
    assert_eq!(run_steps(&a, 0.3, 50, force), reference);

    // In a second instance that was elsewhere (even in initialization mode).
    let b = bring_to(St::Init);
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, fs) }, OK);
    assert_eq!(run_steps(&b, 0.3, 50, force), reference);

    // Reusing the state memory: overwrite it with a later state.
    assert_eq!(unsafe { fmi2GetFMUstate(b.c, &mut fs) }, OK);
    let later = run_steps(&b, 0.8, 10, force);
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, fs) }, OK);
    assert_eq!(run_steps(&a, 0.8, 10, force), later);

    assert_eq!(unsafe { fmi2FreeFMUstate(a.c, &mut fs) }, OK);
    assert!(fs.is_null());
    assert_eq!(
        unsafe { fmi2FreeFMUstate(a.c, &mut fs) },
        OK,
        "freeing NULL is a no-op"
    );
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, null_mut()) }, ERROR);
}

fn serialize(f: &Fmu, fs: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, fs, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, fs, bytes.as_mut_ptr().cast(), size) },
        OK
    );
    bytes
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut fs: fmi2FMUstate = null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut fs) };
    (s, fs)
}

#[test]
fn serialized_state_round_trips_and_continues_identically() {
    let force = |i: usize| (i as f64).sqrt() * 0.1;
    let a = Fmu::initialized(0.0);
    run_steps(&a, 0.0, 20, force);
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.c, &mut fs) }, OK);
    let bytes = serialize(&a, fs);
    let reference = run_steps(&a, 0.2, 40, force);

    let b = Fmu::new();
    let (s, restored) = deserialize(&b, &bytes);
    assert_eq!(s, OK, "{:?}", b.recorder.take());
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, OK);
    assert_eq!(run_steps(&b, 0.2, 40, force), reference);
    // Serializing the restored state reproduces the bytes exactly.
    assert_eq!(serialize(&b, restored), bytes);
    let mut restored = restored;
    assert_eq!(unsafe { fmi2FreeFMUstate(b.c, &mut restored) }, OK);

    // Wrong size for fmi2SerializeFMUstate.
    let mut buf = vec![0u8; bytes.len() - 1];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(a.c, fs, buf.as_mut_ptr().cast(), buf.len()) },
        ERROR
    );
    a.expect_error("size must be fmi2SerializedFMUstateSize's");
    let c = Fmu::new();
    assert_eq!(unsafe { fmi2FreeFMUstate(c.c, &mut fs) }, OK);
}

#[test]
fn corrupted_truncated_and_foreign_states_are_rejected() {
    let a = Fmu::initialized(0.0);
    run_steps(&a, 0.0, 5, |_| 0.1);
    let mut fs: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.c, &mut fs) }, OK);
    let bytes = serialize(&a, fs);
    assert_eq!(unsafe { fmi2FreeFMUstate(a.c, &mut fs) }, OK);

    // Every truncation, including empty.
    for n in 0..bytes.len() {
        let f = Fmu::new();
        let (s, out) = deserialize(&f, &bytes[..n]);
        assert_eq!(s, ERROR, "truncated to {n}");
        assert!(out.is_null());
        f.expect_error("rejected");
    }
    // Trailing garbage.
    let mut longer = bytes.clone();
    longer.push(0);
    let f = Fmu::new();
    assert_eq!(deserialize(&f, &longer).0, ERROR);
    // Every single flipped bit of every byte.
    let f = Fmu::new();
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut bad = bytes.clone();
            bad[i] ^= 1 << bit;
            assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
            let (s, out) = deserialize(&f, &bad);
            assert_eq!(s, ERROR, "byte {i} bit {bit} flipped was accepted");
            assert!(out.is_null());
        }
    }
    // A state of another FMU (different GUID) with a valid checksum.
    let guid = harness::guid();
    let other = guid.replace(&guid[1..9], "01234567");
    let mut foreign = bytes.clone();
    let at = foreign
        .windows(guid.len())
        .position(|w| w == guid.as_bytes())
        .unwrap();
    foreign[at..at + guid.len()].copy_from_slice(other.as_bytes());
    let n = foreign.len();
    use sha2::Digest;
    let sum = sha2::Sha256::digest(&foreign[..n - 32]);
    foreign[n - 32..].copy_from_slice(sum.as_slice());
    let f = Fmu::new();
    assert_eq!(deserialize(&f, &foreign).0, ERROR);
    f.expect_error("belongs to the FMU with GUID");
    // A null buffer with a size.
    let f = Fmu::new();
    let mut out: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(f.c, null(), 10, &mut out) },
        ERROR
    );
}

#[test]
fn messages_go_through_the_masters_logger_as_percent_s() {
    // The instance name reaches the logger; '%' in a text is not a format.
    let f = Fmu::try_new(
        "/path/with%d/plant",
        fmi2CoSimulation,
        &harness::guid(),
        false,
    )
    .unwrap();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(&[vr::OMEGA_N], &[1.0]), ERROR);
    let m = f.recorder.take().pop().unwrap();
    assert_eq!(m.instance, "/path/with%d/plant");
    assert!(
        m.text
            .starts_with("fmi2SetReal: cannot set `omega_n` (vr 10, fixed calculatedParameter)"),
        "{}",
        m.text
    );
}

#[test]
fn log_categories_filter_debug_messages() {
    // loggingOn = false: the model's step messages are not delivered.
    let f = Fmu::initialized(0.0);
    assert_eq!(f.step(0.0, 0.01), OK);
    assert!(f.recorder.take().is_empty());
    // Switch on one category.
    let cat = [c"logSteps".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, fmi2True, 1, cat.as_ptr()) },
        OK
    );
    assert_eq!(f.step(0.01, 0.01), OK);
    let msgs = f.recorder.take();
    assert_eq!(msgs.len(), 1, "{msgs:#?}");
    assert_eq!(msgs[0].category, "logSteps");
    assert!(msgs[0].text.contains("10 substeps"));
    // Unknown category: an error naming it, nothing changed.
    let bad = [c"logSteps".as_ptr(), c"logNoSuchThing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, fmi2False, 2, bad.as_ptr()) },
        ERROR
    );
    f.expect_error("unknown log category `logNoSuchThing`");

    // logFmiCalls traces the calls; nCategories = 0 switches all.
    let g = Fmu::initialized(0.0);
    assert_eq!(unsafe { fmi2SetDebugLogging(g.c, fmi2True, 0, null()) }, OK);
    assert_eq!(g.step(0.0, 0.01), OK);
    let msgs = g.recorder.take();
    assert!(
        msgs.iter().any(|m| m.category == "logFmiCalls"
            && m.text
                .starts_with("fmi2DoStep(currentCommunicationPoint=0.0")),
        "{msgs:#?}"
    );
    assert_eq!(
        unsafe { fmi2SetDebugLogging(g.c, fmi2False, 0, null()) },
        OK
    );
    g.recorder.take();
    assert_eq!(g.step(0.01, 0.01), OK);
    assert!(g.recorder.take().is_empty());
}

#[test]
fn status_queries() {
    let f = Fmu::initialized(0.0);
    assert_eq!(f.step(0.0, 0.25), OK);
    assert_eq!(f.last_successful_time(), (OK, 0.25));
    let mut b = 7;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b) },
        OK
    );
    assert_eq!(b, fmi2False);
    let mut st = fmi2Status::fmi2OK;
    assert_eq!(
        unsafe { fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st) },
        DISCARD
    );
    f.expect_message("fmi2DoStep is synchronous");
    // A Discard leaves the instance stepping.
    assert_eq!(f.step(0.25, 0.25), OK);
    let g = Fmu::initialized(0.0);
    let mut r = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(g.c, 99, &mut r) }, DISCARD);
    g.expect_message("status kind 99 (an unknown fmi2StatusKind)");
    let h = Fmu::initialized(0.0);
    assert_eq!(unsafe { fmi2CancelStep(h.c) }, ERROR);
    h.expect_error("no step to cancel");
}

#[test]
fn platform_and_version() {
    let s = |p: *const std::ffi::c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(s(unsafe { fmi2GetTypesPlatform() }), "default");
    assert_eq!(s(unsafe { fmi2GetVersion() }), "2.0");
}
