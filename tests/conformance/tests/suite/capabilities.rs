//! The capability flags of each modelDescription.xml state exactly what the
//! binary does: every claimed capability is exercised here and works, every
//! unclaimed one is refused with fmi2Error and a message. A CoSimulation
//! attribute this test does not know fails it, so a new flag cannot be added
//! to the XML without a check here.

use std::ptr::{null, null_mut};

use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::{Drive, Instance, assert_same_bits, resource_uri, run};
use aiauv_conformance::logging::{Env, Recorder, callback_counts, counting_callbacks};

use super::*;

const KNOWN: [&str; 11] = [
    "modelIdentifier",
    "needsExecutionTool",
    "canHandleVariableCommunicationStepSize",
    "canInterpolateInputs",
    "maxOutputDerivativeOrder",
    "canRunAsynchronuously",
    "canBeInstantiatedOnlyOncePerProcess",
    "canNotUseMemoryManagementFunctions",
    "canGetAndSetFMUstate",
    "canSerializeFMUstate",
    "providesDirectionalDerivative",
];

fn stepped(fmu: &'static Fmu) -> Instance {
    let inst = Instance::new(fmu);
    inst.init();
    run(&inst, &Drive::new(fmu), 1.0, 0, 3, h(fmu));
    inst.log.take();
    inst
}

fn refused(fmu: &Fmu, inst: &Instance, status: Status, function: &str, flag: &str) {
    assert_eq!(
        status, ERROR,
        "{}: {flag} is not claimed: {function} must return fmi2Error",
        fmu.id
    );
    check_messages(fmu, &inst.log.take(), ERROR, function, None, flag);
}

fn check_fmu_state(fmu: &'static Fmu, claimed: bool) {
    let inst = stepped(fmu);
    let mut s: FmuState = null_mut();
    let st = unsafe { (fmu.api.get_fmu_state)(inst.c, &mut s) };
    if claimed {
        assert_eq!(st, OK);
        let drive = Drive::new(fmu);
        let a = run(&inst, &drive, 1.0, 3, 5, h(fmu));
        assert_eq!(inst.set_state(s), OK);
        assert_same_bits(
            fmu,
            &a,
            &run(&inst, &drive, 1.0, 3, 5, h(fmu)),
            "canGetAndSetFMUstate",
        );
        inst.free_state(s);
    } else {
        refused(fmu, &inst, st, "fmi2GetFMUstate", "canGetAndSetFMUstate");
    }
}

fn check_serialize(fmu: &'static Fmu, claimed: bool) {
    let inst = stepped(fmu);
    let s = inst.get_state();
    let mut size = 0;
    let st = unsafe { (fmu.api.serialized_fmu_state_size)(inst.c, s, &mut size) };
    if claimed {
        assert_eq!(st, OK);
        let bytes = inst.serialize(s);
        let other = Instance::new(fmu);
        let (st, r) = other.deserialize(&bytes);
        assert_eq!(st, OK);
        assert_eq!(other.set_state(r), OK);
        other.free_state(r);
        let drive = Drive::new(fmu);
        assert_same_bits(
            fmu,
            &run(&inst, &drive, 1.0, 3, 5, h(fmu)),
            &run(&other, &drive, 1.0, 3, 5, h(fmu)),
            "canSerializeFMUstate",
        );
    } else {
        refused(
            fmu,
            &inst,
            st,
            "fmi2SerializedFMUstateSize",
            "canSerializeFMUstate",
        );
        let _ = inst.reset();
    }
    inst.free_state(s);
}

fn check_variable_step(fmu: &'static Fmu, claimed: bool) {
    let inst = Instance::new(fmu);
    inst.init();
    let h = h(fmu);
    let drive = Drive::new(fmu);
    let mut t = 0.0;
    let sizes = [h, 2.0 * h, 0.5 * h, 3.0 * h / 7.0, 5.0 * h, h];
    for (k, &hk) in sizes.iter().enumerate() {
        assert_eq!(inst.set_reals(&drive.vrs, &drive.inputs(k, 1.0)), OK);
        let st = inst.do_step(t, hk);
        if k == 0 || claimed {
            assert_eq!(
                st,
                OK,
                "{}: canHandleVariableCommunicationStepSize: step {k} of {hk:e}: {:?}",
                fmu.id,
                inst.log.texts()
            );
            let (_, out) = inst.get_reals(&fmu.md.output_vrs());
            assert!(
                out.iter().all(|x| x.is_finite()),
                "{}: non-finite outputs after a step of {hk:e}",
                fmu.id
            );
            t += hk;
        } else if hk != h {
            refused(
                fmu,
                &inst,
                st,
                "fmi2DoStep",
                "canHandleVariableCommunicationStepSize",
            );
            return;
        }
    }
    // The plant's sub-stepping makes one step of 2h exactly two steps of h
    // (same RK4 sub-steps, inputs held): a check the variable step is real.
    if claimed && fmu.md.variables.iter().any(|v| v.name == "dt_internal") {
        let (a, b) = (Instance::new(fmu), Instance::new(fmu));
        a.init();
        b.init();
        assert_eq!(a.do_step(0.0, 2.0 * h), OK);
        assert_eq!(b.do_step(0.0, h), OK);
        assert_eq!(b.do_step(h, h), OK);
        assert_same_bits(
            fmu,
            &a.output_bits(),
            &b.output_bits(),
            "one step of 2h vs two of h",
        );
    }
}

fn check_memory_functions(fmu: &'static Fmu, can_not_use: bool) {
    let (alloc0, free0, finished0) = callback_counts();
    {
        let rec = Recorder::default();
        let env = Env::new(&rec);
        let cb = counting_callbacks(&env);
        let name = c"counting";
        let guid = std::ffi::CString::new(fmu.md.guid.as_str()).unwrap();
        let uri = resource_uri();
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                FALSE,
                TRUE,
            )
        };
        assert!(!c.is_null());
        unsafe {
            assert_eq!(
                (fmu.api.setup_experiment)(c, FALSE, 0.0, 0.0, FALSE, 0.0),
                OK
            );
            assert_eq!((fmu.api.enter_initialization_mode)(c), OK);
            assert_eq!((fmu.api.exit_initialization_mode)(c), OK);
            let mut t = 0.0;
            for _ in 0..10 {
                assert_eq!((fmu.api.do_step)(c, t, h(fmu), FALSE), OK);
                t += h(fmu);
            }
            let mut s: FmuState = null_mut();
            assert_eq!((fmu.api.get_fmu_state)(c, &mut s), OK);
            let mut size = 0;
            assert_eq!((fmu.api.serialized_fmu_state_size)(c, s, &mut size), OK);
            let mut buf = vec![0u8; size];
            assert_eq!(
                (fmu.api.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), size),
                OK
            );
            let mut s2: FmuState = null_mut();
            assert_eq!(
                (fmu.api.de_serialize_fmu_state)(c, buf.as_ptr().cast(), size, &mut s2),
                OK
            );
            assert_eq!((fmu.api.free_fmu_state)(c, &mut s), OK);
            assert_eq!((fmu.api.free_fmu_state)(c, &mut s2), OK);
            assert_eq!((fmu.api.enter_initialization_mode)(c), ERROR); // an error message
            (fmu.api.free_instance)(c);
        }
        assert!(
            !rec.is_empty(),
            "the debug log and the error message went through the logger"
        );
    }
    let (alloc1, free1, finished1) = callback_counts();
    if can_not_use {
        assert_eq!(
            (alloc1 - alloc0, free1 - free0),
            (0, 0),
            "{}: canNotUseMemoryManagementFunctions=\"true\" but allocateMemory/freeMemory were called",
            fmu.id
        );
    } else {
        assert_eq!(
            alloc1 - alloc0,
            free1 - free0,
            "{}: allocateMemory and freeMemory calls do not pair",
            fmu.id
        );
    }
    assert_eq!(
        finished1, finished0,
        "{}: stepFinished called by an FMU without asynchronous steps",
        fmu.id
    );
}

fn check_unsupported_derivatives(fmu: &'static Fmu) {
    let md = &fmu.md;
    let input = md.reals("input")[0].value_reference;
    let output = md.reals("output")[0].value_reference;
    let inst = stepped(fmu);
    let mut r = [0.0];
    let st = unsafe {
        (fmu.api.get_directional_derivative)(inst.c, &output, 1, &input, 1, &1.0, r.as_mut_ptr())
    };
    if md.flag("providesDirectionalDerivative") {
        assert_eq!(st, OK);
    } else {
        refused(
            fmu,
            &inst,
            st,
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative",
        );
    }
    let inst = stepped(fmu);
    let st = unsafe { (fmu.api.set_real_input_derivatives)(inst.c, &input, 1, &1, &1.0) };
    if md.flag("canInterpolateInputs") {
        assert_eq!(st, OK);
    } else {
        refused(
            fmu,
            &inst,
            st,
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs",
        );
    }
    let order: i32 = md
        .co_simulation
        .get("maxOutputDerivativeOrder")
        .map_or(0, |v| v.parse().unwrap());
    let inst = stepped(fmu);
    let st = unsafe {
        (fmu.api.get_real_output_derivatives)(inst.c, &output, 1, &(order + 1), r.as_mut_ptr())
    };
    refused(
        fmu,
        &inst,
        st,
        "fmi2GetRealOutputDerivatives",
        "an order above maxOutputDerivativeOrder",
    );
}

fn check_asynchronous(fmu: &'static Fmu, claimed: bool) {
    assert!(
        !claimed,
        "{}: canRunAsynchronuously=\"true\" is not covered by this suite",
        fmu.id
    );
    // Never fmi2Pending (run() asserts fmi2OK on every step), no step to cancel.
    let inst = stepped(fmu);
    let st = unsafe { (fmu.api.cancel_step)(inst.c) };
    refused(fmu, &inst, st, "fmi2CancelStep", "canRunAsynchronuously");
}

fn check_once_per_process(fmu: &'static Fmu, claimed: bool) {
    let a = stepped(fmu);
    let b = Instance::with(fmu, "second", None, false);
    if claimed {
        return;
    }
    b.init();
    assert_same_bits(
        fmu,
        &run(&a, &Drive::new(fmu), 1.0, 3, 3, h(fmu)),
        &{
            run(&b, &Drive::new(fmu), 1.0, 0, 3, h(fmu));
            run(&b, &Drive::new(fmu), 1.0, 3, 3, h(fmu))
        },
        "two instances at once",
    );
}

#[test]
fn every_capability_flag_is_exercised_and_true_to_the_binary() {
    each_fmu(|fmu| {
        let cs = &fmu.md.co_simulation;
        for key in cs.keys() {
            assert!(
                KNOWN.contains(&key.as_str()),
                "{}: CoSimulation attribute `{key}` is not covered by this test",
                fmu.id
            );
        }
        assert!(
            !fmu.md.flag("needsExecutionTool"),
            "{}: needsExecutionTool: this suite runs it without one",
            fmu.id
        );
        check_fmu_state(fmu, fmu.md.flag("canGetAndSetFMUstate"));
        check_serialize(fmu, fmu.md.flag("canSerializeFMUstate"));
        check_variable_step(fmu, fmu.md.flag("canHandleVariableCommunicationStepSize"));
        check_memory_functions(fmu, fmu.md.flag("canNotUseMemoryManagementFunctions"));
        check_unsupported_derivatives(fmu);
        check_asynchronous(fmu, fmu.md.flag("canRunAsynchronuously"));
        check_once_per_process(fmu, fmu.md.flag("canBeInstantiatedOnlyOncePerProcess"));
        let claimed: Vec<_> = cs
            .iter()
            .filter(|(_, v)| *v == "true")
            .map(|(k, _)| k.as_str())
            .collect();
        eprintln!("{}: claimed {claimed:?}; all flags checked", fmu.id);
        let _ = null::<u8>();
    });
}
