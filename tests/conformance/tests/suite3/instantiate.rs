//! fmi3InstantiateCoSimulation in the argument forms the 2.0 suite tries on
//! fmi2Instantiate (src/forms.rs): wrong instantiationTokens (and the 2.0
//! GUID of the same model), a NULL instanceName, eventModeUsed and required
//! intermediate variables (not supported) each return NULL with a message
//! naming the function; instance names, loggingOn, visible,
//! earlyReturnAllowed, resource paths in each form (and the 2.0 URI forms,
//! foreign here) and a NULL logMessage are accepted and simulate
//! bit-identically to a default instance.

use std::ffi::CString;

use aiauv_conformance::fmi3::*;
use aiauv_conformance::fmus::workspace_root;
use aiauv_conformance::forms;

use crate::reference_run;

const F: &str = "fmi3InstantiateCoSimulation";

/// A refusal: NULL and an error message naming the function (and `extra`).
fn assert_refused(fmu: &'static Fmu3, args: &Args3, extra: &str, what: &str) {
    match Inst3::with(fmu, args) {
        Ok(_) => panic!("{}: {what}: accepted", fmu.id),
        Err(log) => assert!(
            log.iter()
                .any(|(s, _, m)| *s == ERROR && m.contains(F) && m.contains(extra)),
            "{}: {what}: no error message naming {F} and `{extra}`: {log:?}",
            fmu.id
        ),
    }
}

/// An accepted form: no warning or worse logged, and 5 driven steps equal to
/// `reference` bit for bit.
fn assert_accepted(fmu: &'static Fmu3, args: &Args3, reference: &[Vec<u64>], what: &str) {
    let mut i =
        Inst3::with(fmu, args).unwrap_or_else(|log| panic!("{}: {what}: refused: {log:?}", fmu.id));
    let log = i.log.take();
    assert!(
        log.iter().all(|(s, _, _)| *s <= WARNING),
        "{}: {what}: {log:?}",
        fmu.id
    );
    assert_eq!(
        reference_run(&mut i),
        reference,
        "{}: {what}: the run differs",
        fmu.id
    );
}

#[test]
fn instantiate_refuses_wrong_tokens_names_and_unsupported_modes_with_a_message() {
    let fmus = fmus3();
    let mut cases = 0;
    for fmu in fmus {
        let other = fmus.iter().find(|f| f.id != fmu.id).unwrap();
        let name = CString::new("refused").unwrap();
        let mut wrong = forms::wrong_identities(&fmu.md.token, &other.md.token);
        let guid2 = &aiauv_conformance::fmus::fmu(fmu.id).md.guid;
        wrong.push((
            "the FMI 2.0 GUID of the model".into(),
            Some(CString::new(guid2.as_str()).unwrap()),
        ));
        for (what, token) in &wrong {
            let mut args = Args3::new(fmu, &name);
            args.token = token.as_deref();
            // The message gives the expected token.
            assert_refused(fmu, &args, &fmu.md.token, &format!("token {what}"));
            assert_refused(fmu, &args, "instantiationToken", &format!("token {what}"));
            // Without a logger: NULL all the same, nothing to log through.
            args.logger = false;
            assert!(
                Inst3::with(fmu, &args).is_err(),
                "{}: token {what}, no logger",
                fmu.id
            );
            cases += 1;
        }
        let mut args = Args3::new(fmu, &name);
        args.name = None;
        assert_refused(fmu, &args, "instanceName", "NULL instanceName");
        let mut args = Args3::new(fmu, &name);
        args.event_mode_used = true;
        assert_refused(fmu, &args, "eventModeUsed", "eventModeUsed = true");
        let input = fmu.md.float64("input")[0].vr;
        for required in [vec![input], vec![input, input + 1]] {
            let mut args = Args3::new(fmu, &name);
            args.required = required;
            assert_refused(
                fmu,
                &args,
                "nRequiredIntermediateVariables",
                "required intermediate variables",
            );
        }
        cases += 4;
        // Not UTF-8: refused with a message, or accepted; never a crash.
        let raw = CString::new(vec![0xFFu8, 0xFE, b'x']).unwrap();
        let args = Args3 {
            visible: true,
            logging_on: true,
            ..Args3::new(fmu, &raw)
        };
        if let Err(log) = Inst3::with(fmu, &args) {
            assert!(
                log.iter().any(|(s, _, m)| *s == ERROR && m.contains(F)),
                "{}: non-UTF-8 name refused without a message: {log:?}",
                fmu.id
            );
        }
        cases += 1;
    }
    // Per FMU: 8 wrong tokens, NULL name, eventModeUsed, 2 required-variable
    // lists, a non-UTF-8 name.
    assert_eq!(cases, 2 * 13);
}

#[test]
fn instance_names_flags_resource_paths_and_no_logger_are_accepted() {
    let root = workspace_root();
    let root = root.display();
    let mut paths: Vec<(String, Option<String>)> = vec![
        ("the root with a separator".into(), Some(format!("{root}/"))),
        ("without the separator".into(), Some(format!("{root}"))),
        ("resources/".into(), Some(format!("{root}/resources/"))),
        ("missing".into(), Some("/nonexistent/dir/".into())),
        ("with spaces".into(), Some("/tmp/fmu dir/résources/".into())),
        (
            "Windows".into(),
            Some("C:\\Users\\me\\fmu\\resources\\".into()),
        ),
        ("long".into(), Some(format!("/{}", "d/".repeat(20_000)))),
    ];
    // The 2.0 forms (URIs, NULL, empty, relative), foreign to a 3.0 FMU.
    paths.extend(
        forms::resource_locations()
            .into_iter()
            .map(|(w, p)| (format!("2.0 form {w}"), p)),
    );
    let mut cases = 0;
    for fmu in fmus3() {
        let reference = reference_run(&mut Inst3::new(fmu));
        for (k, name) in forms::instance_names().iter().enumerate() {
            let name = CString::new(name.as_str()).unwrap();
            for logging_on in [false, true] {
                let args = Args3 {
                    logging_on,
                    visible: k % 2 == 0,
                    early_return_allowed: logging_on,
                    ..Args3::new(fmu, &name)
                };
                let what = format!("name {:.40?}, loggingOn {logging_on}", name);
                assert_accepted(fmu, &args, &reference, &what);
                cases += 1;
            }
        }
        let name = CString::new("resources").unwrap();
        for (what, path) in &paths {
            let path = path.as_ref().map(|p| CString::new(p.as_str()).unwrap());
            let args = Args3 {
                resource: path.as_deref(),
                ..Args3::new(fmu, &name)
            };
            assert_accepted(fmu, &args, &reference, &format!("resourcePath {what}"));
            cases += 1;
        }
        // No logMessage: errors still come back as fmi3Error, then it runs.
        let args = Args3 {
            logger: false,
            logging_on: true,
            ..Args3::new(fmu, &name)
        };
        let mut i = Inst3::with(fmu, &args).expect("a NULL logMessage accepted");
        assert_eq!(i.exit_init(), ERROR, "{}: no logger", fmu.id);
        // SAFETY: a live instance.
        assert_eq!(unsafe { (fmu.api.reset)(i.c) }, OK);
        assert_eq!(reference_run(&mut i), reference, "{}: no logger", fmu.id);
        cases += 1;
        // Two instances, two environments: no cross-talk.
        let (an, bn) = (c"a", c"b");
        let mut a = Inst3::with(fmu, &Args3::new(fmu, an)).unwrap();
        let b = Inst3::with(fmu, &Args3::new(fmu, bn)).unwrap();
        assert_eq!(a.exit_init(), ERROR);
        assert!(
            b.log.take().is_empty(),
            "{}: b received a's message",
            fmu.id
        );
        assert!(a.logged_error("fmi3ExitInitializationMode"));
        cases += 1;
    }
    // Per FMU: 6 names x 2 flag sets, 7 + 15 resource paths, no logger, two
    // environments.
    assert_eq!(cases, 2 * (12 + 22 + 2));
}
