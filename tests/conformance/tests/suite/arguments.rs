//! Bad arguments through the C API: null and foreign components, null arrays,
//! unknown value references, variables set in the wrong state, fmi2Instantiate
//! with wrong GUIDs, types, names, callbacks and resource locations.

use std::ffi::{CString, c_void};
use std::ptr::{null, null_mut};

use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::forms;
use aiauv_conformance::inst::{Drive, Instance, assert_same_bits, resource_uri, run};
use aiauv_conformance::logging::{Env, Recorder, callbacks};
use aiauv_conformance::md::BaseType;
use aiauv_conformance::standard::{State, settable};

use super::*;

/// Calls every function that takes a component with `c` and valid other
/// arguments; returns (function, status) of each.
fn call_all_with(fmu: &Fmu, c: Component) -> Vec<(&'static str, Status)> {
    let a = fmu.api;
    let vr = [0u32];
    let mut r = [0.0];
    let mut i = [0i32];
    let mut s: [FmiString; 1] = [null()];
    let mut fs: FmuState = null_mut();
    let mut size = 0usize;
    let mut byte = [0 as Byte; 8];
    let mut st: Status = 0;
    // SAFETY: every pointer is valid; the component is what is under test.
    unsafe {
        vec![
            (
                "fmi2SetDebugLogging",
                (a.set_debug_logging)(c, TRUE, 0, null()),
            ),
            (
                "fmi2SetupExperiment",
                (a.setup_experiment)(c, FALSE, 0.0, 0.0, FALSE, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                (a.enter_initialization_mode)(c),
            ),
            (
                "fmi2ExitInitializationMode",
                (a.exit_initialization_mode)(c),
            ),
            ("fmi2Terminate", (a.terminate)(c)),
            ("fmi2Reset", (a.reset)(c)),
            (
                "fmi2GetReal",
                (a.get_real)(c, vr.as_ptr(), 1, r.as_mut_ptr()),
            ),
            (
                "fmi2GetInteger",
                (a.get_integer)(c, vr.as_ptr(), 1, i.as_mut_ptr()),
            ),
            (
                "fmi2GetBoolean",
                (a.get_boolean)(c, vr.as_ptr(), 0, i.as_mut_ptr()),
            ),
            (
                "fmi2GetString",
                (a.get_string)(c, vr.as_ptr(), 0, s.as_mut_ptr()),
            ),
            ("fmi2SetReal", (a.set_real)(c, vr.as_ptr(), 1, r.as_ptr())),
            (
                "fmi2SetInteger",
                (a.set_integer)(c, vr.as_ptr(), 0, i.as_ptr()),
            ),
            (
                "fmi2SetBoolean",
                (a.set_boolean)(c, vr.as_ptr(), 0, i.as_ptr()),
            ),
            (
                "fmi2SetString",
                (a.set_string)(c, vr.as_ptr(), 0, s.as_ptr()),
            ),
            ("fmi2GetFMUstate", (a.get_fmu_state)(c, &mut fs)),
            ("fmi2SetFMUstate", (a.set_fmu_state)(c, fs)),
            ("fmi2FreeFMUstate", (a.free_fmu_state)(c, &mut fs)),
            (
                "fmi2SerializedFMUstateSize",
                (a.serialized_fmu_state_size)(c, fs, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                (a.serialize_fmu_state)(c, fs, byte.as_mut_ptr(), 8),
            ),
            (
                "fmi2DeSerializeFMUstate",
                (a.de_serialize_fmu_state)(c, byte.as_ptr(), 8, &mut fs),
            ),
            (
                "fmi2GetDirectionalDerivative",
                (a.get_directional_derivative)(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    r.as_ptr(),
                    r.as_mut_ptr(),
                ),
            ),
            (
                "fmi2SetRealInputDerivatives",
                (a.set_real_input_derivatives)(c, vr.as_ptr(), 1, i.as_ptr(), r.as_ptr()),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                (a.get_real_output_derivatives)(c, vr.as_ptr(), 1, i.as_ptr(), r.as_mut_ptr()),
            ),
            ("fmi2DoStep", (a.do_step)(c, 0.0, 1e-3, FALSE)),
            ("fmi2CancelStep", (a.cancel_step)(c)),
            ("fmi2GetStatus", (a.get_status)(c, DO_STEP_STATUS, &mut st)),
            (
                "fmi2GetRealStatus",
                (a.get_real_status)(c, LAST_SUCCESSFUL_TIME, r.as_mut_ptr()),
            ),
            (
                "fmi2GetIntegerStatus",
                (a.get_integer_status)(c, LAST_SUCCESSFUL_TIME, i.as_mut_ptr()),
            ),
            (
                "fmi2GetBooleanStatus",
                (a.get_boolean_status)(c, TERMINATED, i.as_mut_ptr()),
            ),
            (
                "fmi2GetStringStatus",
                (a.get_string_status)(c, PENDING_STATUS, s.as_mut_ptr()),
            ),
        ]
    }
}

#[test]
fn null_and_foreign_components_are_refused_without_crashing() {
    // Memory that is not an instance: zeros, and a buffer of 0xA5 (more than
    // the 24 bytes the layer reads to check its magic).
    let zeros = vec![0u64; 64];
    let junk = vec![0xA5A5_A5A5_A5A5_A5A5u64; 64];
    each_fmu(|fmu| {
        // Another FMU's live instance: same export layer, different model.
        let other_fmu = super::fmus().iter().find(|f| f.id != fmu.id).unwrap();
        let other = Instance::new(other_fmu);
        other.init();
        let before = other.output_bits();
        let foreign: [(&str, Component); 4] = [
            ("NULL", null_mut()),
            ("zeroed memory", zeros.as_ptr() as *mut c_void),
            ("junk memory", junk.as_ptr() as *mut c_void),
            ("an instance of the other FMU", other.c),
        ];
        for (what, c) in foreign {
            let results = call_all_with(fmu, c);
            assert_eq!(results.len(), 30);
            for (f, s) in results {
                assert_eq!(
                    s, ERROR,
                    "{}: {f} with {what} as component: expected fmi2Error",
                    fmu.id
                );
            }
            // SAFETY: the layer must ignore a component that is not its own.
            unsafe { (fmu.api.free_instance)(c) };
        }
        // The other FMU's instance is untouched by all of that.
        assert_eq!(
            other.output_bits(),
            before,
            "{}: calls with a foreign instance changed it",
            other_fmu.id
        );
        run(&other, &Drive::new(other_fmu), 1.0, 0, 2, h(other_fmu));
        assert!(
            zeros.iter().all(|&w| w == 0) && junk.iter().all(|&w| w == 0xA5A5_A5A5_A5A5_A5A5),
            "foreign memory was written"
        );
    });
}

/// Null arrays with nvr > 0 are errors with a message; nvr = 0 with null
/// arrays is allowed (FMI 2.0 does not require pointers for empty arrays).
#[test]
fn null_arrays_with_nvr_and_empty_calls() {
    each_fmu(|fmu| {
        let a = fmu.api;
        let reference = reference_run(fmu, 2);
        type Case = (
            &'static str,
            fn(&Api, Component, bool, bool, usize) -> Status,
        );
        let cases: [Case; 8] = [
            ("fmi2GetReal", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let mut x = vec![0.0; n.max(1)];
                (a.get_real)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null_mut() } else { x.as_mut_ptr() },
                )
            }),
            ("fmi2GetInteger", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let mut x = vec![0; n.max(1)];
                (a.get_integer)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null_mut() } else { x.as_mut_ptr() },
                )
            }),
            ("fmi2GetBoolean", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let mut x = vec![0; n.max(1)];
                (a.get_boolean)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null_mut() } else { x.as_mut_ptr() },
                )
            }),
            ("fmi2GetString", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let mut x = vec![null(); n.max(1)];
                (a.get_string)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null_mut() } else { x.as_mut_ptr() },
                )
            }),
            ("fmi2SetReal", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let x = vec![0.0; n.max(1)];
                (a.set_real)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null() } else { x.as_ptr() },
                )
            }),
            ("fmi2SetInteger", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let x = vec![0; n.max(1)];
                (a.set_integer)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null() } else { x.as_ptr() },
                )
            }),
            ("fmi2SetBoolean", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let x = vec![0; n.max(1)];
                (a.set_boolean)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null() } else { x.as_ptr() },
                )
            }),
            ("fmi2SetString", |a, c, nv, nx, n| unsafe {
                let vr = vec![0u32; n.max(1)];
                let x = vec![c"".as_ptr(); n.max(1)];
                (a.set_string)(
                    c,
                    if nv { null() } else { vr.as_ptr() },
                    n,
                    if nx { null() } else { x.as_ptr() },
                )
            }),
        ];
        for (name, f) in cases {
            for (null_vr, null_value) in [(true, false), (false, true), (true, true)] {
                for n in [1usize, 3] {
                    let inst = Instance::new(fmu);
                    inst.init();
                    let s = f(&a, inst.c, null_vr, null_value, n);
                    let context = format!(
                        "{name}(nvr={n}, vr {}, value {})",
                        if null_vr { "NULL" } else { "ok" },
                        if null_value { "NULL" } else { "ok" }
                    );
                    assert_eq!(s, ERROR, "{}: {context}", fmu.id);
                    check_messages(fmu, &inst.log.take(), s, name, Some("NULL"), &context);
                    assert_recovers(&inst, &reference, 2, &context);
                }
                // nvr = 0 with NULL arrays: allowed, does nothing.
                let inst = Instance::new(fmu);
                inst.init();
                let before = inst.all_real_bits();
                assert_eq!(
                    f(&a, inst.c, null_vr, null_value, 0),
                    OK,
                    "{}: {name} with nvr = 0 and NULL arrays",
                    fmu.id
                );
                assert_eq!(inst.all_real_bits(), before);
                check_messages(fmu, &inst.log.take(), OK, name, None, name);
            }
        }
        // fmi2SetDebugLogging: NULL categories with nCategories > 0, a NULL
        // entry, an unknown name.
        let inst = Instance::new(fmu);
        unsafe {
            assert_eq!((a.set_debug_logging)(inst.c, TRUE, 2, null()), ERROR);
            check_messages(
                fmu,
                &inst.log.take(),
                ERROR,
                "fmi2SetDebugLogging",
                Some("NULL"),
                "NULL categories",
            );
            assert_eq!(inst.reset(), OK);
            let cats = [c"logStatusError".as_ptr(), null()];
            assert_eq!((a.set_debug_logging)(inst.c, TRUE, 2, cats.as_ptr()), ERROR);
            check_messages(
                fmu,
                &inst.log.take(),
                ERROR,
                "fmi2SetDebugLogging",
                Some("NULL"),
                "a NULL category",
            );
            assert_eq!(inst.reset(), OK);
            let cats = [c"logNoSuchCategory".as_ptr()];
            assert_eq!((a.set_debug_logging)(inst.c, TRUE, 1, cats.as_ptr()), ERROR);
            check_messages(
                fmu,
                &inst.log.take(),
                ERROR,
                "fmi2SetDebugLogging",
                Some("logNoSuchCategory"),
                "unknown category",
            );
            assert_eq!(inst.reset(), OK);
            // Every category of the XML is accepted, and switching them off works.
            let names: Vec<CString> = fmu
                .md
                .log_categories
                .iter()
                .map(|n| CString::new(n.as_str()).unwrap())
                .collect();
            let ptrs: Vec<FmiString> = names.iter().map(|n| n.as_ptr()).collect();
            assert_eq!(
                (a.set_debug_logging)(inst.c, TRUE, ptrs.len(), ptrs.as_ptr()),
                OK
            );
            assert_eq!((a.set_debug_logging)(inst.c, FALSE, 0, null()), OK);
        }
    });
}

#[test]
fn unknown_value_references_are_errors_per_type() {
    each_fmu(|fmu| {
        let reference = reference_run(fmu, 2);
        for (base, n) in [
            (BaseType::Real, fmu.md.count(BaseType::Real)),
            (BaseType::Integer, fmu.md.count(BaseType::Integer)),
            (BaseType::Boolean, fmu.md.count(BaseType::Boolean)),
            (BaseType::String, fmu.md.count(BaseType::String)),
        ] {
            for bad in [n as u32, n as u32 + 1, 0x7FFF_FFFF, u32::MAX] {
                for set in [false, true] {
                    let inst = Instance::new(fmu);
                    inst.init();
                    let before = inst.all_real_bits();
                    // A known reference first: a rejected call must change nothing,
                    // also not the variables listed before the bad one.
                    let first_input = fmu.md.reals("input")[0].value_reference;
                    let vrs = if base == BaseType::Real {
                        vec![first_input, bad]
                    } else {
                        vec![bad]
                    };
                    let mut r = vec![7.0; vrs.len()];
                    let mut i = vec![1i32; vrs.len()];
                    let mut s = vec![c"x".as_ptr(); vrs.len()];
                    let a = fmu.api;
                    let status = unsafe {
                        match (base, set) {
                            (BaseType::Real, false) => {
                                (a.get_real)(inst.c, vrs.as_ptr(), vrs.len(), r.as_mut_ptr())
                            }
                            (BaseType::Real, true) => {
                                (a.set_real)(inst.c, vrs.as_ptr(), vrs.len(), r.as_ptr())
                            }
                            (BaseType::Integer, false) => {
                                (a.get_integer)(inst.c, vrs.as_ptr(), vrs.len(), i.as_mut_ptr())
                            }
                            (BaseType::Integer, true) => {
                                (a.set_integer)(inst.c, vrs.as_ptr(), vrs.len(), i.as_ptr())
                            }
                            (BaseType::Boolean, false) => {
                                (a.get_boolean)(inst.c, vrs.as_ptr(), vrs.len(), i.as_mut_ptr())
                            }
                            (BaseType::Boolean, true) => {
                                (a.set_boolean)(inst.c, vrs.as_ptr(), vrs.len(), i.as_ptr())
                            }
                            (BaseType::String, false) => {
                                (a.get_string)(inst.c, vrs.as_ptr(), vrs.len(), s.as_mut_ptr())
                            }
                            (BaseType::String, true) => {
                                (a.set_string)(inst.c, vrs.as_ptr(), vrs.len(), s.as_ptr())
                            }
                        }
                    };
                    let context = format!("{} {base:?} vr {bad}", if set { "set" } else { "get" });
                    assert_eq!(status, ERROR, "{}: {context}", fmu.id);
                    let fname = format!("fmi2{}{base:?}", if set { "Set" } else { "Get" });
                    check_messages(
                        fmu,
                        &inst.log.take(),
                        status,
                        &fname,
                        Some(&bad.to_string()),
                        &context,
                    );
                    // Readable in `error` (for debugging), and unchanged.
                    assert_eq!(
                        inst.all_real_bits(),
                        before,
                        "{}: {context} changed values",
                        fmu.id
                    );
                    assert_recovers(&inst, &reference, 2, &context);
                }
            }
        }
    });
}

/// fmi2SetReal/Integer on each variable in each set state follows the
/// standard's rule for its causality, variability and initial: outputs
/// never, fixed parameters only before fmi2ExitInitializationMode, inputs
/// always. A refused set changes nothing and names the variable.
#[test]
fn set_rules_follow_causality_variability_and_initial() {
    let mut checked = 0;
    each_fmu(|fmu| {
        // One variable of each (causality, variability, initial, base) kind.
        let mut kinds = std::collections::BTreeMap::new();
        for v in &fmu.md.variables {
            kinds
                .entry((
                    v.causality.clone(),
                    v.variability.clone(),
                    v.initial.clone(),
                    format!("{:?}", v.base),
                ))
                .or_insert(v);
        }
        for state in [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
        ] {
            for v in kinds.values() {
                let Some(b) = bring_to(fmu, state) else {
                    continue;
                };
                let inst = &b.inst;
                // fmi2GetReal is not allowed in instantiated.
                let before = (state != State::Instantiated).then(|| inst.all_real_bits());
                let status = match v.base {
                    BaseType::Real => {
                        let x = v.start_real().unwrap_or(0.25);
                        inst.set_reals(&[v.value_reference], &[x])
                    }
                    BaseType::Integer => {
                        inst.set_integers(&[v.value_reference], &[v.start_integer().unwrap_or(1)])
                    }
                    _ => continue,
                };
                let want = settable(v, state);
                let context = format!(
                    "set `{}` ({} {} initial={:?}) in {}",
                    v.name,
                    v.causality,
                    v.variability,
                    v.initial,
                    state.name()
                );
                assert_eq!(
                    status,
                    if want { OK } else { ERROR },
                    "{}: {context}: {:?}",
                    fmu.id,
                    inst.log.texts()
                );
                if !want {
                    check_messages(
                        fmu,
                        &inst.log.take(),
                        ERROR,
                        "fmi2Set",
                        Some(&v.name),
                        &context,
                    );
                    if let Some(before) = &before {
                        assert_eq!(
                            inst.all_real_bits().1,
                            before.1,
                            "{}: {context}: a refused set changed values",
                            fmu.id
                        );
                    }
                }
                checked += 1;
            }
        }
    });
    assert!(checked > 20, "only {checked} cases");
}

/// fmi2SetReal with NaN is refused (a NaN parameter or input cannot be
/// meant); out-of-range Integers are refused with the range in the message.
#[test]
fn nan_reals_and_out_of_range_integers_are_refused() {
    each_fmu(|fmu| {
        let inst = Instance::new(fmu);
        inst.init();
        let before = inst.all_real_bits();
        let input = &fmu.md.reals("input")[0];
        assert_eq!(
            inst.set_reals(&[input.value_reference], &[f64::NAN]),
            ERROR,
            "{}: NaN input",
            fmu.id
        );
        check_messages(
            fmu,
            &inst.log.take(),
            ERROR,
            "fmi2SetReal",
            Some(&input.name),
            "NaN input",
        );
        assert_eq!(inst.all_real_bits(), before);
        for v in fmu.md.of(BaseType::Integer) {
            for (bound, bad) in [
                (v.min, v.min.map(|m| m as i64 - 1)),
                (v.max, v.max.map(|m| m as i64 + 1)),
            ] {
                let (Some(_), Some(bad)) = (bound, bad) else {
                    continue;
                };
                let Ok(bad) = i32::try_from(bad) else {
                    continue;
                };
                let inst = Instance::new(fmu);
                assert_eq!(
                    inst.set_integers(&[v.value_reference], &[bad]),
                    ERROR,
                    "{}: {} = {bad}",
                    fmu.id,
                    v.name
                );
                check_messages(
                    fmu,
                    &inst.log.take(),
                    ERROR,
                    "fmi2SetInteger",
                    Some(&v.name),
                    "out of range",
                );
            }
        }
    });
}

/// fmi2Instantiate with a bad GUID, type or name returns NULL and says why
/// through the logger; without a callbacks struct it returns NULL.
#[test]
fn instantiate_refuses_wrong_guids_types_and_names_with_a_message() {
    each_fmu(|fmu| {
        let other = super::fmus().iter().find(|f| f.id != fmu.id).unwrap();
        let guid = fmu.md.guid.clone();
        let wrong_guids = forms::wrong_identities(&guid, &other.md.guid);
        let good = CString::new(guid.as_str()).unwrap();
        let try_instantiate = |name: Option<&CString>, kind: i32, guid: Option<&CString>| {
            let rec = Recorder::default();
            let env = Env::new(&rec);
            let cb = callbacks(&env);
            let c = unsafe {
                (fmu.api.instantiate)(
                    name.map_or(null(), |n| n.as_ptr()),
                    kind,
                    guid.map_or(null(), |g| g.as_ptr()),
                    null(),
                    &cb,
                    FALSE,
                    FALSE,
                )
            };
            if !c.is_null() {
                unsafe { (fmu.api.free_instance)(c) };
            }
            (c.is_null(), rec.take())
        };
        let name = CString::new("refused").unwrap();
        for (what, g) in &wrong_guids {
            let (refused, messages) = try_instantiate(Some(&name), CO_SIMULATION, g.as_ref());
            assert!(refused, "{}: GUID {what} accepted", fmu.id);
            check_messages(
                fmu,
                &messages,
                ERROR,
                "fmi2Instantiate",
                Some("GUID"),
                &format!("GUID {what}"),
            );
            assert!(
                messages.iter().any(|m| m.text.contains(&guid)),
                "{}: the message should give the expected GUID",
                fmu.id
            );
        }
        let (refused, messages) = try_instantiate(Some(&name), MODEL_EXCHANGE, Some(&good));
        assert!(
            refused,
            "{}: fmi2ModelExchange accepted by a Co-Simulation-only FMU",
            fmu.id
        );
        assert!(!fmu.md.has_model_exchange);
        check_messages(
            fmu,
            &messages,
            ERROR,
            "fmi2Instantiate",
            Some("ModelExchange"),
            "fmuType ModelExchange",
        );
        for kind in [2, -1, 99] {
            let (refused, messages) = try_instantiate(Some(&name), kind, Some(&good));
            assert!(refused, "{}: fmuType {kind} accepted", fmu.id);
            check_messages(
                fmu,
                &messages,
                ERROR,
                "fmi2Instantiate",
                None,
                "unknown fmuType",
            );
        }
        let (refused, messages) = try_instantiate(None, CO_SIMULATION, Some(&good));
        assert!(refused, "{}: NULL instanceName accepted", fmu.id);
        check_messages(
            fmu,
            &messages,
            ERROR,
            "fmi2Instantiate",
            Some("instanceName"),
            "NULL instanceName",
        );
        // No callbacks struct at all: NULL, and nothing to log through.
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                good.as_ptr(),
                null(),
                null(),
                FALSE,
                FALSE,
            )
        };
        assert!(c.is_null(), "{}: NULL functions accepted", fmu.id);
    });
}

/// Instance names masters really pass (file paths, empty, long, with a `%`
/// that must not be read as a printf format), and `visible`/`loggingOn`.
#[test]
fn instance_names_and_flags_masters_pass() {
    each_fmu(|fmu| {
        let reference = reference_run(fmu, 3);
        for name in &forms::instance_names() {
            for logging_on in [false, true] {
                let inst = Instance::with(fmu, name, Some(&resource_uri()), logging_on);
                inst.init();
                let out = run(&inst, &Drive::new(fmu), 1.0, 0, 3, h(fmu));
                assert_same_bits(
                    fmu,
                    &reference,
                    &out,
                    &format!("instance name {:.40?}", name),
                );
                // An error message carries the name as the master gave it.
                assert_eq!(inst.enter(), ERROR);
                let messages = inst.log.take();
                let m = messages
                    .iter()
                    .find(|m| m.status == ERROR)
                    .expect("an error message");
                assert_eq!(
                    &m.instance, name,
                    "{}: instanceName passed to the logger",
                    fmu.id
                );
                assert_eq!(m.format, "%s");
            }
        }
        // Not UTF-8: a C string the FMU cannot represent as a Rust str. Either
        // refused with a message or accepted; never a crash.
        let raw = CString::new(vec![0xFFu8, 0xFE, b'x']).unwrap();
        let rec = Recorder::default();
        let env = Env::new(&rec);
        let cb = callbacks(&env);
        let guid = CString::new(fmu.md.guid.as_str()).unwrap();
        let c = unsafe {
            (fmu.api.instantiate)(
                raw.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                null(),
                &cb,
                TRUE,
                TRUE,
            )
        };
        if c.is_null() {
            check_messages(
                fmu,
                &rec.take(),
                ERROR,
                "fmi2Instantiate",
                None,
                "non-UTF-8 name",
            );
        } else {
            unsafe { (fmu.api.free_instance)(c) };
        }
    });
}

/// fmuResourceLocation in every form masters send (and some they should
/// not): the FMUs need no resources, so each is accepted and the instance
/// simulates exactly as with no location at all.
#[test]
fn resource_locations_in_each_form() {
    let forms = forms::resource_locations();
    each_fmu(|fmu| {
        let reference = reference_run(fmu, 3);
        for (what, uri) in &forms {
            let uri = uri.as_ref().map(|u| CString::new(u.as_str()).unwrap());
            let inst = Instance::with(fmu, "resources", uri.as_deref(), false);
            let messages = inst.log.take();
            assert!(
                messages.iter().all(|m| m.status <= WARNING),
                "{}: location {what}: {messages:?}",
                fmu.id
            );
            inst.init();
            let out = run(&inst, &Drive::new(fmu), 1.0, 0, 3, h(fmu));
            assert_same_bits(fmu, &reference, &out, &format!("resource location {what}"));
        }
    });
}

/// A master without a logger (NULL), one that frees its callbacks struct
/// right after fmi2Instantiate, and a componentEnvironment per instance:
/// errors are still reported by status, the struct is copied, and each
/// instance's messages reach its own environment.
#[test]
fn logger_callbacks_null_copied_and_per_instance() {
    each_fmu(|fmu| {
        let guid = CString::new(fmu.md.guid.as_str()).unwrap();
        let name = CString::new("quiet").unwrap();
        let cb = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        };
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                null(),
                &cb,
                FALSE,
                TRUE,
            )
        };
        assert!(!c.is_null(), "{}: NULL logger refused", fmu.id);
        unsafe {
            assert_eq!((fmu.api.do_step)(c, 0.0, 1e-3, FALSE), ERROR);
            assert_eq!((fmu.api.reset)(c), OK);
            assert_eq!(
                (fmu.api.setup_experiment)(c, FALSE, 0.0, 0.0, FALSE, 0.0),
                OK
            );
            assert_eq!((fmu.api.enter_initialization_mode)(c), OK);
            assert_eq!((fmu.api.exit_initialization_mode)(c), OK);
            assert_eq!((fmu.api.do_step)(c, 0.0, h(fmu), FALSE), OK);
            (fmu.api.free_instance)(c);
        }
        // The callbacks struct lives on the heap and is overwritten and freed
        // right after fmi2Instantiate: the FMU must have copied it.
        let rec = Recorder::default();
        let env = Env::new(&rec);
        let mut boxed = Box::new(callbacks(&env));
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                null(),
                &*boxed,
                FALSE,
                FALSE,
            )
        };
        assert!(!c.is_null());
        *boxed = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        };
        drop(boxed);
        unsafe {
            assert_eq!((fmu.api.exit_initialization_mode)(c), ERROR);
            (fmu.api.free_instance)(c);
        }
        check_messages(
            fmu,
            &rec.take(),
            ERROR,
            "fmi2ExitInitializationMode",
            None,
            "after the callbacks struct was freed",
        );
        // Two instances, two environments: no cross-talk.
        let a = Instance::with(fmu, "a", None, false);
        let b = Instance::with(fmu, "b", None, false);
        assert_eq!(a.exit(), ERROR);
        assert!(b.log.is_empty(), "{}: b received a's message", fmu.id);
        assert!(a.log.take().iter().all(|m| m.instance == "a"));
    });
}
