//! The 2.0 suite's magnitude sweep through the FMI 3.0 API (src/numerics.rs):
//! every element of every Float64 input (the first and the last of each
//! array under valgrind) at +-1e0 .. +-1e300, with the
//! plant's thrust and joint-torque saturation moved to 1e300, held for up to
//! 10 steps: a step either succeeds with finite outputs, or fails with
//! fmi3Error / fmi3Discard, a message of that status giving the time and
//! naming the variable, and every Float64 as before the step.

use aiauv_conformance::budget;
use aiauv_conformance::fmi3::*;
use aiauv_conformance::numerics;

use crate::H;

/// Every Float64 variable's vr, and the sum of their sizes.
fn all_float64(fmu: &Fmu3) -> (Vec<u32>, usize) {
    let vars = fmu.md.vars.iter().filter(|v| v.ty == Type3::Float64);
    (
        vars.clone().map(|v| v.vr).collect(),
        vars.map(|v| v.size).sum(),
    )
}

/// Element `j` of `input` at `x`, held for up to `steps` steps after one
/// driven step. Ok(fault message, if a step failed cleanly); Err describes a
/// lie (a non-finite output with fmi3OK).
fn stress(
    fmu: &'static Fmu3,
    input: &Var3,
    j: usize,
    x: f64,
    steps: usize,
) -> Result<Option<String>, String> {
    let what = format!("{}[{}] = {x:e}", input.name, j + 1);
    let mut i = Inst3::new(fmu);
    assert_eq!(i.enter_init(), OK);
    for v in fmu
        .md
        .vars
        .iter()
        .filter(|v| numerics::is_saturation(fmu.id, &v.name))
    {
        assert_eq!(
            i.set_f64(&[v.vr], &vec![1e300; v.size]),
            OK,
            "{what}: {}",
            v.name
        );
    }
    assert_eq!(i.exit_init(), OK, "{}: {what}: {:?}", fmu.id, i.log.take());
    i.drive(0);
    let (s, mut t) = i.step(0.0, H);
    assert_eq!(s, OK);
    let (s, mut u) = i.get_f64(&[input.vr], input.size);
    assert_eq!(s, OK);
    u[j] = x;
    if i.set_f64(&[input.vr], &u) != OK {
        // Refused outright (a range check): nothing can blow up.
        return Ok(None);
    }
    // Known limit: the message names the variable in the model core's terms,
    // the FMI 2.0 names (`xi[1]`, which a 3.0 master knows as `eta1[1]`); so
    // the 2.0 names of the model count too.
    let md2 = &aiauv_conformance::fmus::fmu(fmu.id).md;
    let names = numerics::variable_names(
        fmu.md
            .vars
            .iter()
            .map(|v| v.name.as_str())
            .chain(md2.variables.iter().map(|v| v.name.as_str())),
    );
    let (all, n_all) = all_float64(fmu);
    let outs = fmu.md.float64("output");
    let out_vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
    let n_out = outs.iter().map(|v| v.size).sum();
    for k in 0..steps {
        let before = i.get_f64(&all, n_all);
        let (status, last) = i.step(t, H);
        let messages = i.log.take();
        match status {
            OK | WARNING => {
                let (s, out) = i.get_f64(&out_vrs, n_out);
                assert_eq!(s, OK);
                if let Some(e) = out.iter().position(|y| !y.is_finite()) {
                    return Err(format!(
                        "{}: {what}: step {k} returned {status} but output value {e} is {}",
                        fmu.id, out[e]
                    ));
                }
                t = last;
            }
            ERROR | DISCARD => {
                let (_, _, m) = messages
                    .iter()
                    .find(|(s, _, _)| *s == status)
                    .unwrap_or_else(|| panic!("{}: {what}: {status} without a message", fmu.id));
                numerics::check_fault_message(fmu.id, &what, m, t, &names);
                let bits = |v: &[f64]| v.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
                let after = i.get_f64(&all, n_all);
                assert_eq!(after.0, OK);
                assert_eq!(
                    bits(&after.1),
                    bits(&before.1),
                    "{}: {what}: a failed step changed values",
                    fmu.id
                );
                return Ok(Some(m.clone()));
            }
            other => panic!("{}: {what}: status {other}", fmu.id),
        }
    }
    Ok(None)
}

#[test]
fn magnitude_sweep_never_reports_non_finite_outputs_with_ok() {
    let steps = budget::count(10, 3);
    let (mut cases, mut failed, mut lies) = (0, 0, Vec::new());
    for fmu in fmus3() {
        for input in fmu.md.float64("input") {
            // Under valgrind the first and the last element of each array.
            let elements: Vec<usize> = if budget::quick() {
                let mut v = vec![0, input.size - 1];
                v.dedup();
                v
            } else {
                (0..input.size).collect()
            };
            for j in elements {
                for x in numerics::magnitudes() {
                    match stress(fmu, input, j, x, steps) {
                        Ok(m) => failed += m.is_some() as usize,
                        Err(lie) => lies.push(lie),
                    }
                    cases += 1;
                }
            }
        }
    }
    eprintln!(
        "FMI 3.0 magnitude sweep: {cases} cases, {failed} ended in a clean fault, {} in a lie",
        lies.len()
    );
    assert!(
        lies.is_empty(),
        "{} of {cases} cases report non-finite outputs with fmi3OK, the first:\n{}",
        lies.len(),
        lies.iter().take(10).cloned().collect::<Vec<_>>().join("\n")
    );
    assert!(
        failed > 0,
        "no magnitude made anything fail: the sweep proves nothing"
    );
}
