//! fmi2DoStep under a hostile master: communication points that do not match,
//! zero, negative and non-finite steps, steps past the stop time, non-finite
//! inputs, steps so large that they never end. A step that cannot be
//! completed returns fmi2Discard or fmi2Error and leaves every value as it
//! was before the step (compared bit for bit), and restoring the FMU state
//! taken before continues exactly as a run that never failed.

use std::sync::mpsc;
use std::time::Duration;

use aiauv_conformance::budget;
use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::{Drive, Instance, assert_same_bits, run};

use super::*;

const BEFORE: usize = 5;
const AFTER: usize = 5;

/// Runs BEFORE steps, makes `bad` fail, checks nothing changed, restores the
/// state from before and runs AFTER more: equal to an undisturbed run.
fn failed_step_changes_nothing(
    fmu: &'static Fmu,
    what: &str,
    stop: Option<f64>,
    expect_in_message: Option<&str>,
    bad: impl Fn(&Instance, f64, f64) -> Status,
) {
    let h = h(fmu);
    let drive = Drive::new(fmu);
    let reference = {
        let a = Instance::new(fmu);
        a.init_with(stop, |_| {});
        run(&a, &drive, 1.0, 0, BEFORE + AFTER, h)
    };
    let b = Instance::new(fmu);
    b.init_with(stop, |_| {});
    let first = run(&b, &drive, 1.0, 0, BEFORE, h);
    let (_, t) = b.last_successful_time();
    let before = b.all_real_bits();
    let saved = b.get_state();
    b.log.take();
    let status = bad(&b, t, h);
    assert!(
        status == ERROR || status == DISCARD,
        "{}: {what}: expected fmi2Error or fmi2Discard, got {}",
        fmu.id,
        status_name(status)
    );
    check_messages(
        fmu,
        &b.log.take(),
        status,
        "fmi2DoStep",
        expect_in_message,
        what,
    );
    // Values are readable after a failed step (stepFailed / error) and are
    // those of the last communication point, except the inputs `bad` set.
    let input_vrs: Vec<u32> = fmu
        .md
        .reals("input")
        .iter()
        .map(|v| v.value_reference)
        .collect();
    let (s, after) = b.all_real_bits();
    assert_eq!(
        s, OK,
        "{}: {what}: fmi2GetReal after the failed step",
        fmu.id
    );
    for (k, vr) in fmu.md.all_real_vrs().iter().enumerate() {
        if !input_vrs.contains(vr) {
            assert_eq!(
                after[k],
                before.1[k],
                "{}: {what}: `{}` changed by a failed step",
                fmu.id,
                fmu.md
                    .of(aiauv_conformance::md::BaseType::Real)
                    .nth(k)
                    .unwrap()
                    .name
            );
        }
    }
    if status == DISCARD {
        let (s, t_last) = b.last_successful_time();
        assert_eq!(
            (s, t_last),
            (OK, t),
            "{}: {what}: fmi2LastSuccessfulTime after fmi2Discard",
            fmu.id
        );
    }
    assert_eq!(
        b.set_state(saved),
        OK,
        "{}: {what}: restoring the state",
        fmu.id
    );
    b.free_state(saved);
    let mut rest = first;
    rest.extend(run(&b, &drive, 1.0, BEFORE, AFTER, h));
    assert_same_bits(
        fmu,
        &reference,
        &rest,
        &format!("{what}, then the state restored"),
    );
}

#[test]
fn mismatched_communication_points_are_refused() {
    each_fmu(|fmu| {
        type Point = fn(f64, f64) -> f64;
        let cases: [(&str, Point); 8] = [
            ("a skipped step (t + h)", |t, h| t + h),
            ("a repeated step (t - h)", |t, h| t - h),
            ("t + 1e-6", |t, _| t + 1e-6),
            ("t - 1e-7", |t, _| t - 1e-7),
            ("0 after steps", |_, _| 0.0),
            ("NaN", |_, _| f64::NAN),
            ("+inf", |_, _| f64::INFINITY),
            ("-inf", |_, _| f64::NEG_INFINITY),
        ];
        for (what, tc) in cases {
            failed_step_changes_nothing(
                fmu,
                &format!("currentCommunicationPoint {what}"),
                None,
                Some("currentCommunicationPoint"),
                |i, t, h| i.do_step(tc(t, h), h),
            );
        }
    });
}

#[test]
fn zero_negative_and_non_finite_steps_are_refused() {
    each_fmu(|fmu| {
        for h_bad in [
            0.0,
            -0.0,
            -1e-3,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -f64::MIN_POSITIVE,
        ] {
            failed_step_changes_nothing(
                fmu,
                &format!("communicationStepSize {h_bad:?}"),
                None,
                Some("communicationStepSize"),
                |i, t, _| i.do_step(t, h_bad),
            );
        }
    });
}

#[test]
fn steps_past_the_stop_time_are_refused_and_the_stop_time_is_reachable() {
    each_fmu(|fmu| {
        let h = h(fmu);
        // The undisturbed run ends exactly at the stop time; the bad step
        // starts where it failed and ends one step beyond it.
        let stop = (BEFORE + AFTER) as f64 * h;
        failed_step_changes_nothing(
            fmu,
            "a step past stopTime",
            Some(stop),
            Some("stopTime"),
            |i, t, h| i.do_step(t, stop - t + h),
        );
        failed_step_changes_nothing(
            fmu,
            "a huge step past stopTime",
            Some(stop),
            Some("stopTime"),
            |i, t, _| i.do_step(t, 1e300),
        );
        // A master accumulating t += h reaches a stop time of n h with round-off:
        // the last step must still be accepted.
        let n = 100;
        let inst = Instance::new(fmu);
        inst.init_with(Some(n as f64 * h), |_| {});
        let mut t = 0.0;
        for k in 0..n {
            assert_eq!(
                inst.do_step(t, h),
                OK,
                "{}: step {k} of {n} at t = {t:e}: {:?}",
                fmu.id,
                inst.log.texts()
            );
            t += h;
        }
        assert_ne!(
            t,
            n as f64 * h,
            "the accumulated time should carry round-off (else the test proves nothing)"
        );
        assert_eq!(
            inst.do_step(t, h),
            ERROR,
            "{}: a step beyond the stop time",
            fmu.id
        );
    });
}

/// Masters that accumulate `t += h` drift from k h by ulps; masters that
/// compute `k * h` do not. Both are accepted for 2000 steps, and the two give
/// the same outputs (the models see h, not t).
#[test]
fn accumulated_and_exact_communication_points_are_both_accepted() {
    each_fmu(|fmu| {
        let h = h(fmu);
        let steps = budget::count(2000, 200);
        let drive = Drive::new(fmu);
        let (a, b) = (Instance::new(fmu), Instance::new(fmu));
        a.init();
        b.init();
        let mut t = 0.0;
        for k in 0..steps {
            let u = drive.inputs(k, 1.0);
            assert_eq!(a.set_reals(&drive.vrs, &u), OK);
            assert_eq!(b.set_reals(&drive.vrs, &u), OK);
            assert_eq!(
                a.do_step(t, h),
                OK,
                "{}: accumulated t = {t:e}: {:?}",
                fmu.id,
                a.log.texts()
            );
            assert_eq!(
                b.do_step(k as f64 * h, h),
                OK,
                "{}: exact t: {:?}",
                fmu.id,
                b.log.texts()
            );
            t += h;
        }
        assert_same_bits(
            fmu,
            &a.output_bits(),
            &b.output_bits(),
            "accumulated vs exact communication points",
        );
    });
}

#[test]
fn non_finite_inputs_fail_the_step_and_change_nothing() {
    each_fmu(|fmu| {
        for v in fmu.md.reals("input") {
            for x in [f64::INFINITY, f64::NEG_INFINITY] {
                let what = format!("input {} = {x}", v.name);
                failed_step_changes_nothing(fmu, &what, None, None, |i, t, h| {
                    let s = i.set_reals(&[v.value_reference], &[x]);
                    if s != OK {
                        // Refusing the value at once is as good; make the step fail too.
                        return i.do_step(t + h, h);
                    }
                    i.do_step(t, h)
                });
            }
        }
    });
}

/// After a master sets a non-finite input (which the FMU may accept and
/// refuse only at the next step), every fmi2GetReal that returns fmi2OK must
/// still be free of NaN: outputs are computed lazily from the inputs.
#[test]
fn no_nan_is_read_with_fmi2ok_after_non_finite_inputs() {
    let mut failures = Vec::new();
    each_fmu(|fmu| {
        for v in fmu.md.reals("input") {
            for x in [f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MAX] {
                let inst = Instance::new(fmu);
                inst.init();
                run(&inst, &Drive::new(fmu), 1.0, 0, 1, h(fmu));
                if inst.set_reals(&[v.value_reference], &[x]) != OK {
                    continue;
                }
                let (s, values) = inst.get_reals(&fmu.md.all_real_vrs());
                if s == OK
                    && let Some(k) = values.iter().position(|y| y.is_nan())
                {
                    let name = &fmu
                        .md
                        .of(aiauv_conformance::md::BaseType::Real)
                        .nth(k)
                        .unwrap()
                        .name;
                    failures.push(format!(
                        "{}: {} = {x:e}, then fmi2GetReal: `{name}` is NaN with fmi2OK",
                        fmu.id, v.name
                    ));
                }
            }
        }
    });
    let shown: Vec<_> = failures.iter().take(8).cloned().collect();
    assert!(
        failures.is_empty(),
        "{} cases, the first:\n{}",
        failures.len(),
        shown.join("\n")
    );
}

/// A step so large (or an internal step so small) that sub-stepping would
/// never finish must be refused, not hang the master: fmi2DoStep returns
/// within a bounded time, whatever its status. (Skipped under valgrind: a
/// hanging call would only burn the time budget there, and memory errors are
/// what valgrind is for.)
#[test]
fn absurd_step_sizes_return_in_bounded_time() {
    if budget::quick() {
        return;
    }
    let limit = Duration::from_secs(10);
    let mut hung = Vec::new();
    each_fmu(|fmu| {
        // (what, step size, a parameter to set first)
        type Case = (String, f64, Option<(&'static str, f64)>);
        let mut cases: Vec<Case> = vec![
            ("communicationStepSize 1e300 s".into(), 1e300, None),
            ("communicationStepSize f64::MAX".into(), f64::MAX, None),
        ];
        if fmu.md.variables.iter().any(|v| v.name == "dt_internal") {
            cases.push((
                "dt_internal = 1e-300 s".into(),
                h(fmu),
                Some(("dt_internal", 1e-300)),
            ));
        }
        for (what, h_big, param) in cases {
            let (tx, rx) = mpsc::channel();
            std::thread::spawn(move || {
                let inst = Instance::new(fmu);
                assert_eq!(inst.setup(None), OK, "{}: setup", fmu.id);
                assert_eq!(inst.enter(), OK, "{}: enter", fmu.id);
                if let Some((name, x)) = param {
                    // Refusing the absurd value right at fmi2SetReal (an
                    // error with a message) is a bounded answer too.
                    if inst.set_real(name, x) != OK {
                        assert!(
                            inst.log.texts().iter().any(|m| m.contains(name)),
                            "{}: {name} = {x} refused without naming it: {:?}",
                            fmu.id,
                            inst.log.texts()
                        );
                        let _ = tx.send((ERROR, true));
                        return;
                    }
                }
                assert_eq!(inst.exit(), OK, "{}: exit {:?}", fmu.id, inst.log.texts());
                let s = inst.do_step(0.0, h_big);
                let no_nan = s != OK
                    || inst
                        .get_reals(&fmu.md.output_vrs())
                        .1
                        .iter()
                        .all(|x| !x.is_nan());
                let _ = tx.send((s, no_nan));
            });
            match rx.recv_timeout(limit) {
                Ok((s, no_nan)) => assert!(
                    no_nan,
                    "{}: {what}: NaN outputs after {}",
                    fmu.id,
                    status_name(s)
                ),
                Err(_) => {
                    // The thread cannot be stopped; it ends with the process.
                    // Further cases of this FMU would hang the same way.
                    hung.push(format!(
                        "{}: {what}: fmi2DoStep did not return within {limit:?}",
                        fmu.id
                    ));
                    break;
                }
            }
        }
    });
    assert!(hung.is_empty(), "{}", hung.join("\n"));
}
