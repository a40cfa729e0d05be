//! Shared pieces of the suite: bringing an instance into each state of the
//! state machine, finding out which state an instance is in (through the API
//! only), and the checks on log messages.

mod arguments;
mod capabilities;
mod fmu_state;
mod fuzz;
mod instances;
mod numerics;
mod state_machine;
mod stepping;

use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::{Fmu, fmus};
use aiauv_conformance::inst::{Drive, Instance, run};
use aiauv_conformance::logging::Message;
use aiauv_conformance::standard::State;

/// The communication step of the tests: the DefaultExperiment's.
pub fn h(fmu: &Fmu) -> f64 {
    let h = fmu.md.step_size;
    assert!(
        h.is_finite() && h > 0.0,
        "{}: DefaultExperiment stepSize {h}",
        fmu.id
    );
    h
}

pub fn each_fmu(mut f: impl FnMut(&'static Fmu)) {
    for fmu in fmus() {
        f(fmu);
    }
}

/// An instance in a given state, with an FMU state of its own taken in
/// stepComplete at t = h (for fmi2SetFMUstate & co.) and a spare one (for
/// fmi2FreeFMUstate). Both are freed on drop unless a test took them.
pub struct Bringup {
    pub inst: Instance,
    pub state: State,
    /// The instance's time (the end of its last successful step).
    pub t: f64,
    pub saved: FmuState,
    pub spare: FmuState,
}

impl Drop for Bringup {
    fn drop(&mut self) {
        // A test that frees the instance frees (and nulls) these first.
        if !self.inst.c.is_null() {
            for s in [self.saved, self.spare] {
                if !s.is_null() {
                    self.inst.free_state(s);
                }
            }
        }
    }
}

/// Sets every Real input to +inf: what stepFailed is reached with (an FMU
/// that answers non-finite inputs with fmi2Discard), or an error.
pub fn poison_inputs(inst: &Instance) -> Status {
    let vrs: Vec<u32> = inst
        .fmu
        .md
        .reals("input")
        .iter()
        .map(|v| v.value_reference)
        .collect();
    inst.set_reals(&vrs, &vec![f64::INFINITY; vrs.len()])
}

/// Brings a new instance of `fmu` into `state`; `None` if the FMU cannot get
/// there through its API (stepFailed needs an fmi2Discard from fmi2DoStep).
pub fn bring_to(fmu: &'static Fmu, state: State) -> Option<Bringup> {
    let inst = Instance::new(fmu);
    let h = h(fmu);
    let drive = Drive::new(fmu);
    inst.init();
    run(&inst, &drive, 1.0, 0, 1, h);
    let saved = inst.get_state();
    let spare = inst.get_state();
    let mut t = h;
    let ok = |s: Status, what: &str| {
        assert_eq!(
            s,
            OK,
            "{}: bring-up to {state:?}: {what}: {:?}",
            fmu.id,
            inst.log.texts()
        )
    };
    match state {
        State::Instantiated => ok(inst.reset(), "reset"),
        State::InitializationMode => {
            ok(inst.reset(), "reset");
            ok(inst.setup(None), "setup");
            ok(inst.enter(), "enter");
        }
        State::StepComplete => {}
        State::StepFailed => {
            ok(poison_inputs(&inst), "SetReal(+inf)");
            let s = inst.do_step(t, h);
            if s != DISCARD {
                // Not reachable for this FMU; Drop frees the states (allowed in error).
                drop(Bringup {
                    inst,
                    state,
                    t,
                    saved,
                    spare,
                });
                return None;
            }
        }
        State::Terminated => ok(inst.terminate(), "terminate"),
        State::Error => {
            assert_eq!(
                inst.enter(),
                ERROR,
                "{}: EnterInitializationMode in stepComplete must fail",
                fmu.id
            );
        }
        other => panic!("{other:?} cannot be reached through the API"),
    }
    if matches!(state, State::Instantiated | State::InitializationMode) {
        t = fmu.md.start_time;
    }
    inst.log.take();
    Some(Bringup {
        inst,
        state,
        t,
        saved,
        spare,
    })
}

/// Which state an instance is in, found through the API alone: its FMU state
/// is serialized, and for each probe deserialized into a scratch instance
/// and restored there; the probe call is then made on the scratch instance,
/// so the instance under test is not touched. The six reachable states
/// answer the six probes differently (a column of the standard's table each).
pub fn probe_state(inst: &Instance) -> State {
    let fmu = inst.fmu;
    let s = inst.get_state();
    let bytes = inst.serialize(s);
    inst.free_state(s);
    let scratch = Instance::new(fmu);
    let (st, time) = {
        let (st, restored) = scratch.deserialize(&bytes);
        assert_eq!(
            st,
            OK,
            "{}: probe: DeSerializeFMUstate {:?}",
            fmu.id,
            scratch.log.texts()
        );
        assert_eq!(scratch.set_state(restored), OK);
        let t = scratch.last_successful_time();
        scratch.free_state(restored);
        (t.0, t.1)
    };
    let time = if st == OK { time } else { 0.0 };
    let probe = |call: &dyn Fn(&Instance) -> Status| -> bool {
        let (st, restored) = scratch.deserialize(&bytes);
        assert_eq!(
            st,
            OK,
            "{}: probe: DeSerializeFMUstate {:?}",
            fmu.id,
            scratch.log.texts()
        );
        assert_eq!(
            scratch.set_state(restored),
            OK,
            "{}: probe: SetFMUstate {:?}",
            fmu.id,
            scratch.log.texts()
        );
        let ok = call(&scratch) == OK;
        scratch.free_state(restored);
        ok
    };
    let fingerprint = (
        probe(&|x| x.setup(None)),
        probe(&|x| x.exit()),
        probe(&|x| x.do_step(time, h(fmu))),
        probe(&|x| x.terminate()),
        probe(&|x| x.last_successful_time().0),
        probe(&|x| x.get_reals(&fmu.md.all_real_vrs()).0),
    );
    match fingerprint {
        (true, false, false, false, false, false) => State::Instantiated,
        (false, true, false, false, false, true) => State::InitializationMode,
        (false, false, true, true, true, true) => State::StepComplete,
        (false, false, false, true, true, true) => State::StepFailed,
        (false, false, false, false, true, true) => State::Terminated,
        (false, false, false, false, false, true) => State::Error,
        other => panic!(
            "{}: no state of the standard answers the probes like this: {other:?}",
            fmu.id
        ),
    }
}

/// The messages since the last take, checked against a status: an error or
/// a discard comes with a message of that status naming the function
/// (`extra`, when given, must appear in it too); an OK comes with no warning
/// or worse. Every message is passed as "%s" + text.
pub fn check_messages(
    fmu: &Fmu,
    messages: &[Message],
    status: Status,
    function: &str,
    extra: Option<&str>,
    context: &str,
) {
    for m in messages {
        assert_eq!(
            m.format, "%s",
            "{}: {context}: a message must be passed as \"%s\" + text, got format {:?}",
            fmu.id, m.format
        );
        assert!(
            (OK..=FATAL).contains(&m.status),
            "{}: {context}: logger called with status {} (not an fmi2Status)",
            fmu.id,
            m.status
        );
    }
    match status {
        ERROR | DISCARD | FATAL => {
            let found = messages.iter().any(|m| {
                m.status == status
                    && m.text.contains(function)
                    && extra.is_none_or(|e| m.text.contains(e))
            });
            assert!(
                found,
                "{}: {context}: {function} returned {} without a message of that status naming {function}{}; messages: {:?}",
                fmu.id,
                status_name(status),
                extra.map(|e| format!(" and `{e}`")).unwrap_or_default(),
                messages
                    .iter()
                    .map(|m| (status_name(m.status), &m.text))
                    .collect::<Vec<_>>()
            );
        }
        _ => {
            let bad: Vec<_> = messages
                .iter()
                .filter(|m| m.status >= WARNING && m.status != status)
                .collect();
            assert!(
                bad.is_empty(),
                "{}: {context}: {function} returned {} but logged {:?}",
                fmu.id,
                status_name(status),
                bad.iter()
                    .map(|m| (status_name(m.status), &m.text))
                    .collect::<Vec<_>>()
            );
        }
    }
}

/// The reference a recovered instance must reproduce: a fresh instance,
/// initialised, stepped `steps` times with the drive.
pub fn reference_run(fmu: &'static Fmu, steps: usize) -> Vec<u64> {
    let inst = Instance::new(fmu);
    inst.init();
    run(&inst, &Drive::new(fmu), 1.0, 0, steps, h(fmu))
}

/// After an error: fmi2Reset, then a full run, bit-identical to a fresh instance.
pub fn assert_recovers(inst: &Instance, reference: &[u64], steps: usize, context: &str) {
    let fmu = inst.fmu;
    assert_eq!(
        inst.reset(),
        OK,
        "{}: {context}: fmi2Reset must recover: {:?}",
        fmu.id,
        inst.log.texts()
    );
    inst.init();
    let again = run(inst, &Drive::new(fmu), 1.0, 0, steps, h(fmu));
    aiauv_conformance::inst::assert_same_bits(
        fmu,
        reference,
        &again,
        &format!("{context}: run after fmi2Reset"),
    );
}

/// No NaN in what a call returned with fmi2OK.
pub fn assert_no_nan(fmu: &Fmu, values: &[f64], context: &str) {
    if let Some(i) = values.iter().position(|x| x.is_nan()) {
        panic!(
            "{}: {context}: value {i} is NaN although the call returned fmi2OK",
            fmu.id
        );
    }
}
