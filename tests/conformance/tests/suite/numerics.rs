//! Numerical faults: inputs and parameters that make the dynamics blow up
//! (thrust far beyond any thruster with saturation moved out of the way,
//! huge joint torques, huge or non-finite measurements into the controller).
//! Whatever happens, the FMU never reports a non-finite output with fmi2OK:
//! a step either succeeds with finite outputs, or fails with fmi2Error /
//! fmi2Discard, a message that names the time of the step and the variable
//! that became non-finite, and the values of the last communication point.

use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::{Drive, Instance, run};
use aiauv_conformance::md::BaseType;
use aiauv_conformance::numerics;

use super::*;

/// Names a message may use for "the variable".
fn variable_names(fmu: &Fmu) -> Vec<String> {
    numerics::variable_names(fmu.md.variables.iter().map(|v| v.name.as_str()))
}

/// Steps up to `steps` times with `inputs` held (set once). Returns the
/// number of successful steps and the fault message if a step failed
/// cleanly; `Err` describes a lie (a non-finite output with fmi2OK). Any
/// other broken rule panics.
fn stress(
    fmu: &'static Fmu,
    what: &str,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    steps: usize,
) -> Result<(usize, Option<String>), String> {
    let h = h(fmu);
    let inst = Instance::new(fmu);
    inst.init_with(None, |i| {
        for (name, x) in params {
            assert_eq!(
                i.set_real(name, *x),
                OK,
                "{}: {what}: parameter {name} = {x:e}: {:?}",
                fmu.id,
                i.log.texts()
            );
        }
    });
    run(&inst, &Drive::new(fmu), 1.0, 0, 1, h);
    for (name, x) in inputs {
        if inst.set_real(name, *x) != OK {
            // Refused outright (a range check): nothing can blow up.
            return Ok((0, None));
        }
    }
    let names = variable_names(fmu);
    for k in 0..steps {
        let (_, t) = inst.last_successful_time();
        let before = inst.all_real_bits().1;
        let status = inst.do_step(t, h);
        let messages = inst.log.take();
        match status {
            OK | WARNING => {
                let (s, out) = inst.get_reals(&fmu.md.output_vrs());
                assert_eq!(s, OK);
                if let Some(i) = out.iter().position(|x| !x.is_finite()) {
                    return Err(format!(
                        "{}: {what}: step {k} returned {} but output `{}` is {}",
                        fmu.id,
                        status_name(status),
                        fmu.md.reals("output")[i].name,
                        out[i]
                    ));
                }
            }
            ERROR | DISCARD => {
                let m = messages
                    .iter()
                    .find(|m| m.status == status)
                    .unwrap_or_else(|| {
                        panic!(
                            "{}: {what}: {} without a message",
                            fmu.id,
                            status_name(status)
                        )
                    });
                numerics::check_fault_message(fmu.id, what, &m.text, t, &names);
                // Readable, and as before the step (inputs included: the master
                // set them before `before` was read).
                let (s, after) = inst.all_real_bits();
                assert_eq!(s, OK);
                assert_eq!(
                    after, before,
                    "{}: {what}: a failed step changed values",
                    fmu.id
                );
                return Ok((k, Some(m.text.clone())));
            }
            other => panic!("{}: {what}: status {other}", fmu.id),
        }
    }
    Ok((steps, None))
}

#[test]
fn plant_thrust_beyond_limits_ends_in_a_clean_error() {
    let fmu = aiauv_conformance::fmus::fmu("aiauv_plant");
    let params = [("thrust_max", 1e300)];
    let thrust: Vec<(String, f64)> = (1..=7).map(|j| (format!("tau_thr[{j}]"), 1e300)).collect();
    let inputs: Vec<(&str, f64)> = thrust.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    let (ok_steps, message) = stress(
        fmu,
        "thrust_max = 1e300, tau_thr = 1e300",
        &params,
        &inputs,
        20,
    )
    .unwrap();
    let message =
        message.unwrap_or_else(|| panic!("1e300 N of thrust ran {ok_steps} steps without a fault"));
    eprintln!("plant, 1e300 N thrust: failed after {ok_steps} good steps: {message}");
}

#[test]
fn plant_huge_joint_torques_end_in_a_clean_error() {
    let fmu = aiauv_conformance::fmus::fmu("aiauv_plant");
    let torques: Vec<(String, f64)> = (1..=8)
        .map(|j| {
            (
                format!("tau_q[{j}]"),
                if j % 2 == 0 { 1e300 } else { -1e300 },
            )
        })
        .collect();
    let inputs: Vec<(&str, f64)> = torques.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    // The motors' saturation moved out of the way, as thrust_max is above.
    let limits: Vec<(String, f64)> = (1..=8)
        .map(|j| (format!("tau_q_max[{j}]"), 1e300))
        .collect();
    let params: Vec<(&str, f64)> = limits.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    let (ok_steps, message) = stress(
        fmu,
        "tau_q_max = 1e300, tau_q = +-1e300",
        &params,
        &inputs,
        20,
    )
    .unwrap();
    let message = message
        .unwrap_or_else(|| panic!("1e300 N.m joint torques ran {ok_steps} steps without a fault"));
    eprintln!("plant, 1e300 N.m torques: failed after {ok_steps} good steps: {message}");
}

/// Every input of each FMU at magnitudes 1e0 .. 1e300 (and both signs), with
/// the plant's thrust and joint-torque saturation moved to 1e300: each case
/// runs cleanly or fails cleanly, never lies.
#[test]
fn magnitude_sweep_never_reports_non_finite_outputs_with_ok() {
    let steps = aiauv_conformance::budget::count(10, 3);
    let mut failed = 0;
    let mut cases = 0;
    let mut lies = Vec::new();
    each_fmu(|fmu| {
        let params: Vec<(&str, f64)> = fmu
            .md
            .variables
            .iter()
            .filter(|v| numerics::is_saturation(fmu.id, &v.name))
            .map(|v| (v.name.as_str(), 1e300))
            .collect();
        for v in fmu.md.reals("input") {
            for x in numerics::magnitudes() {
                let what = format!("{} = {x:e}", v.name);
                match stress(fmu, &what, &params, &[(v.name.as_str(), x)], steps) {
                    Ok((_, m)) => failed += m.is_some() as usize,
                    Err(lie) => lies.push(lie),
                }
                cases += 1;
            }
        }
    });
    eprintln!(
        "magnitude sweep: {cases} cases, {failed} ended in a clean fault, {} in a lie",
        lies.len()
    );
    let shown: Vec<_> = lies.iter().take(10).cloned().collect();
    assert!(
        lies.is_empty(),
        "{} of {cases} cases report non-finite outputs with fmi2OK, the first:\n{}",
        lies.len(),
        shown.join("\n")
    );
    assert!(
        failed > 0,
        "no magnitude made anything fail: the sweep proves nothing"
    );
}

/// The plant's parameters at absurd values: fmi2ExitInitializationMode
/// refuses them, or the run is clean (finite outputs) or fails cleanly.
#[test]
fn absurd_parameters_are_refused_or_run_cleanly() {
    each_fmu(|fmu| {
        let reference = reference_run(fmu, 2);
        let params: Vec<_> = fmu
            .md
            .of(BaseType::Real)
            .filter(|v| v.causality == "parameter" && v.name != "dt_internal")
            .collect();
        let values = [0.0, -1.0, 1e300, f64::INFINITY, f64::NEG_INFINITY, 5e-324];
        let stride = aiauv_conformance::budget::count(1, 7);
        let mut lies = Vec::new();
        for v in params.iter().step_by(stride) {
            for x in values {
                let inst = Instance::new(fmu);
                assert_eq!(inst.setup(None), OK);
                assert_eq!(inst.enter(), OK);
                if inst.set_reals(&[v.value_reference], &[x]) != OK {
                    inst.log.take();
                    continue;
                }
                // Outputs are readable in initialization mode (libcosim reads
                // them there): OK with no NaN, or an error.
                let (s, out) = inst.get_reals(&fmu.md.output_vrs());
                if s == OK {
                    if let Some(i) = out.iter().position(|y| y.is_nan()) {
                        lies.push(format!(
                            "{}: {} = {x:e}: fmi2GetReal in initializationMode: `{}` is NaN with fmi2OK",
                            fmu.id,
                            v.name,
                            fmu.md.reals("output")[i].name
                        ));
                        continue;
                    }
                } else {
                    assert_recovers(&inst, &reference, 2, &format!("{} = {x:e}", v.name));
                    continue;
                }
                match inst.exit() {
                    OK => {
                        for k in 0..3 {
                            let (_, t) = inst.last_successful_time();
                            let s = inst.do_step(t, h(fmu));
                            if s != OK {
                                check_messages(
                                    fmu,
                                    &inst.log.take(),
                                    s,
                                    "fmi2DoStep",
                                    None,
                                    &v.name,
                                );
                                break;
                            }
                            let (s, out) = inst.get_reals(&fmu.md.output_vrs());
                            assert_eq!(s, OK);
                            if let Some(i) = out.iter().position(|y| !y.is_finite()) {
                                lies.push(format!(
                                    "{}: {} = {x:e}: step {k} returned fmi2OK with `{}` = {}",
                                    fmu.id,
                                    v.name,
                                    fmu.md.reals("output")[i].name,
                                    out[i]
                                ));
                                break;
                            }
                        }
                    }
                    s => {
                        check_messages(
                            fmu,
                            &inst.log.take(),
                            s,
                            "fmi2ExitInitializationMode",
                            None,
                            &v.name,
                        );
                        assert_recovers(&inst, &reference, 2, &format!("{} = {x:e}", v.name));
                    }
                }
            }
        }
        let shown: Vec<_> = lies.iter().take(10).cloned().collect();
        assert!(
            lies.is_empty(),
            "{} cases report non-finite values with fmi2OK, the first:\n{}",
            lies.len(),
            shown.join("\n")
        );
    });
}
