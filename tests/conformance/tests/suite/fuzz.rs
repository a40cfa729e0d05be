//! Property-based fuzzing of the C API: random call sequences with random
//! arguments (random value references, nvr, NaN/inf/huge values, NULL
//! pointers, random order of calls, FMU states taken, restored, serialized,
//! corrupted and freed) against both FMUs, with a shadow of the standard's
//! state machine. Properties checked on every call:
//! - no crash (and, under valgrind, no invalid read or write);
//! - the status is an fmi2Status, never fmi2Pending (synchronous FMU) and
//!   never fmi2Fatal (that would be a panic inside the FMU);
//! - a call the standard forbids in the shadow state returns fmi2Error;
//! - a status other than fmi2OK comes with a message of that status;
//! - no NaN is read with fmi2OK (a NaN can never be set, so a NaN read is a
//!   computed one).
//!
//! At the end of each sequence the instance either still works after
//! fmi2Reset (a full run with finite outputs) or is in no state to.
//!
//! Seed and count: `AIAUV_FUZZ_SEED`, `AIAUV_FUZZ_ITERATIONS` (sequences per
//! FMU; default 2000, 120 under valgrind). A failure prints the seed, the
//! sequence number and its last calls, so it replays exactly.

use std::ffi::CString;
use std::ptr::{null, null_mut};

use aiauv_conformance::budget;
use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::fuzz::{
    self, Saved, Stats, WORK_PARAMETERS, check_call, comm_point, start_time, step_size, stop_time,
};
use aiauv_conformance::inst::{Drive, Instance, resource_uri, run};
use aiauv_conformance::md::BaseType;
use aiauv_conformance::rng::Rng;
use aiauv_conformance::standard::{State, allowed};

use super::*;

struct Serialized {
    bytes: Vec<u8>,
    state: State,
    time: f64,
}

struct Sequence<'a> {
    fmu: &'static Fmu,
    inst: &'a Instance,
    rng: Rng,
    state: State,
    time: f64,
    stop: Option<f64>,
    saved: Vec<Saved>,
    serialized: Vec<Serialized>,
    log: Vec<String>,
    /// The shadow state of the snapshot the last fmi2SetFMUstate restored.
    restored: Option<State>,
    /// Violations of a property, with their kind (for the summary).
    violations: Vec<(&'static str, String)>,
}

impl Sequence<'_> {
    fn violation(&mut self, kind: &'static str, what: String) {
        self.violations.push((kind, what));
    }

    /// A value reference: mostly a real one of the type, sometimes one past
    /// the end or anything.
    fn vr(&mut self, base: BaseType) -> u32 {
        let n = self.fmu.md.count(base) as u32;
        match self.rng.below(20) {
            0 => n,
            1 => u32::MAX,
            2 => self.rng.next_u64() as u32,
            _ if n > 0 => {
                // Inputs and parameters are the interesting ones to set.
                let vars: Vec<_> = self
                    .fmu
                    .md
                    .of(base)
                    .filter(|v| !WORK_PARAMETERS.contains(&v.name.as_str()))
                    .collect();
                self.rng.pick(&vars).value_reference
            }
            _ => self.rng.below(4) as u32,
        }
    }

    fn vrs(&mut self, base: BaseType) -> Vec<u32> {
        let n = match self.rng.below(10) {
            0 => 0,
            1 => 1 + self.rng.below(64),
            _ => 1 + self.rng.below(4),
        };
        (0..n).map(|_| self.vr(base)).collect()
    }

    /// One random call; returns (function, status).
    fn step(&mut self) -> (&'static str, Status) {
        let fmu = self.fmu;
        let a = fmu.api;
        let c = self.inst.c;
        let paths: [&[usize]; 6] = [
            &[40, 40, 1, 1, 22],
            &[3, 3, 7, 41, 22],
            &[42, 42, 42, 41, 41, 43, 7, 22, 24, 25, 27, 5],
            &[7, 22, 6, 27, 5],
            &[6, 7, 22],
            &[6, 6, 22, 7],
        ];
        let op = fuzz::pick_op(&mut self.rng, self.state, paths, 32);
        // SAFETY (whole match): every pointer is NULL or valid for the length
        // passed, as the standard requires of a master; the FMU must cope with
        // everything else that is random here.
        unsafe {
            match op {
                0 => {
                    let start = start_time(&mut self.rng);
                    let stop_defined = self.rng.chance(0.5);
                    let stop = stop_time(&mut self.rng, start);
                    let s = (a.setup_experiment)(
                        c,
                        self.rng.chance(0.5) as i32,
                        self.rng.hostile_real(),
                        start,
                        stop_defined as i32,
                        stop,
                    );
                    self.log.push(format!(
                        "SetupExperiment(start={start:e}, stop={}{stop:e})",
                        if stop_defined { "" } else { "undefined " }
                    ));
                    if s == OK && allowed("fmi2SetupExperiment", self.state) {
                        self.time = start;
                        self.stop = stop_defined.then_some(stop);
                    }
                    ("fmi2SetupExperiment", s)
                }
                1 | 2 => (
                    "fmi2EnterInitializationMode",
                    (a.enter_initialization_mode)(c),
                ),
                3 | 4 => (
                    "fmi2ExitInitializationMode",
                    (a.exit_initialization_mode)(c),
                ),
                5 => ("fmi2Terminate", (a.terminate)(c)),
                6 => {
                    let s = (a.reset)(c);
                    if s == OK {
                        self.time = 0.0;
                        self.stop = None;
                    }
                    ("fmi2Reset", s)
                }
                7..=9 => {
                    // Often everything, as a master that records all variables does.
                    let vrs = if self.rng.chance(0.3) {
                        fmu.md.all_real_vrs()
                    } else {
                        self.vrs(BaseType::Real)
                    };
                    let mut out = vec![0.0f64; vrs.len()];
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let po = self.rng.maybe_null_mut(out.as_mut_ptr());
                    let s = (a.get_real)(c, pv, vrs.len(), po);
                    self.log.push(format!("GetReal({vrs:?})"));
                    if s == OK
                        && let Some(i) = out.iter().position(|x| x.is_nan())
                    {
                        let name = fmu
                            .md
                            .of(BaseType::Real)
                            .find(|v| v.value_reference == vrs[i])
                            .map_or("?".into(), |v| v.name.clone());
                        self.violation(
                            "NaN read with fmi2OK",
                            format!("fmi2GetReal: `{name}` is NaN"),
                        );
                    }
                    ("fmi2GetReal", s)
                }
                10..=12 => {
                    let vrs = self.vrs(BaseType::Real);
                    let values: Vec<f64> =
                        (0..vrs.len()).map(|_| self.rng.hostile_real()).collect();
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let px = self.rng.maybe_null(values.as_ptr());
                    self.log.push(format!("SetReal({vrs:?}, {values:?})"));
                    ("fmi2SetReal", (a.set_real)(c, pv, vrs.len(), px))
                }
                13 => {
                    let vrs = self.vrs(BaseType::Integer);
                    let values: Vec<i32> =
                        (0..vrs.len()).map(|_| self.rng.hostile_integer()).collect();
                    self.log.push(format!("SetInteger({vrs:?}, {values:?})"));
                    (
                        "fmi2SetInteger",
                        (a.set_integer)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()),
                    )
                }
                14 => {
                    let vrs = self.vrs(BaseType::Integer);
                    let mut out = vec![0i32; vrs.len()];
                    (
                        "fmi2GetInteger",
                        (a.get_integer)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                    )
                }
                15 => {
                    let vrs = self.vrs(BaseType::Boolean);
                    let mut out = vec![0i32; vrs.len()];
                    if self.rng.chance(0.5) {
                        (
                            "fmi2GetBoolean",
                            (a.get_boolean)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                        )
                    } else {
                        (
                            "fmi2SetBoolean",
                            (a.set_boolean)(c, vrs.as_ptr(), vrs.len(), out.as_ptr()),
                        )
                    }
                }
                16 => {
                    let vrs = self.vrs(BaseType::String);
                    let mut out: Vec<FmiString> = vec![c"s".as_ptr(); vrs.len()];
                    if self.rng.chance(0.5) {
                        (
                            "fmi2GetString",
                            (a.get_string)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                        )
                    } else {
                        (
                            "fmi2SetString",
                            (a.set_string)(c, vrs.as_ptr(), vrs.len(), out.as_ptr()),
                        )
                    }
                }
                17..=21 => self.do_step(),
                22 | 23 => self.fmu_state_op(),
                24 => self.serialize_op(),
                25 => {
                    let mut ptr: FmuState = null_mut();
                    let (bytes, st, t) = match self.serialized.len() {
                        0 => (vec![0u8; self.rng.below(40)], State::Error, 0.0),
                        n => {
                            let k = self.rng.below(n);
                            let mut b = self.serialized[k].bytes.clone();
                            if self.rng.chance(0.3) && !b.is_empty() {
                                match self.rng.below(3) {
                                    0 => b.truncate(self.rng.below(b.len())),
                                    1 => {
                                        let i = self.rng.below(b.len());
                                        b[i] ^= 1 << self.rng.below(8);
                                    }
                                    _ => b.push(0),
                                }
                            }
                            (b, self.serialized[k].state, self.serialized[k].time)
                        }
                    };
                    let exact: Box<[u8]> = bytes.into();
                    let s = (a.de_serialize_fmu_state)(
                        c,
                        if exact.is_empty() {
                            null()
                        } else {
                            exact.as_ptr().cast()
                        },
                        exact.len(),
                        &mut ptr,
                    );
                    if !ptr.is_null() {
                        self.saved.push(Saved {
                            ptr,
                            state: st,
                            time: t,
                        });
                    }
                    ("fmi2DeSerializeFMUstate", s)
                }
                26 => {
                    let mut r = [0.0f64; 4];
                    let vr = [self.vr(BaseType::Real); 4];
                    let order = [self.rng.hostile_integer(); 4];
                    let n = self.rng.below(5);
                    match self.rng.below(3) {
                        0 => (
                            "fmi2GetDirectionalDerivative",
                            (a.get_directional_derivative)(
                                c,
                                vr.as_ptr(),
                                n,
                                vr.as_ptr(),
                                n,
                                r.as_ptr(),
                                r.as_mut_ptr(),
                            ),
                        ),
                        1 => (
                            "fmi2SetRealInputDerivatives",
                            (a.set_real_input_derivatives)(
                                c,
                                vr.as_ptr(),
                                n,
                                order.as_ptr(),
                                r.as_ptr(),
                            ),
                        ),
                        _ => (
                            "fmi2GetRealOutputDerivatives",
                            (a.get_real_output_derivatives)(
                                c,
                                vr.as_ptr(),
                                n,
                                order.as_ptr(),
                                r.as_mut_ptr(),
                            ),
                        ),
                    }
                }
                27 => {
                    let kind = *self.rng.pick(&[0, 1, 2, 3, 4, -1, 99]);
                    let mut st: Status = 0;
                    let mut r = 0.0;
                    let mut i = 0;
                    let mut s: FmiString = null();
                    let f = match self.rng.below(6) {
                        0 => (
                            "fmi2GetStatus",
                            (a.get_status)(c, kind, self.rng.maybe_null_mut(&mut st)),
                        ),
                        1 => (
                            "fmi2GetRealStatus",
                            (a.get_real_status)(c, kind, self.rng.maybe_null_mut(&mut r)),
                        ),
                        2 => (
                            "fmi2GetIntegerStatus",
                            (a.get_integer_status)(c, kind, self.rng.maybe_null_mut(&mut i)),
                        ),
                        3 => (
                            "fmi2GetBooleanStatus",
                            (a.get_boolean_status)(c, kind, self.rng.maybe_null_mut(&mut i)),
                        ),
                        4 => (
                            "fmi2GetStringStatus",
                            (a.get_string_status)(c, kind, self.rng.maybe_null_mut(&mut s)),
                        ),
                        _ => ("fmi2CancelStep", (a.cancel_step)(c)),
                    };
                    if f.0 == "fmi2GetRealStatus"
                        && f.1 == OK
                        && kind == LAST_SUCCESSFUL_TIME
                        && r != self.time
                    {
                        self.violation(
                            "wrong fmi2LastSuccessfulTime",
                            format!("{r} != {}", self.time),
                        );
                    }
                    f
                }
                28 => {
                    let names: Vec<CString> = fmu
                        .md
                        .log_categories
                        .iter()
                        .map(|n| CString::new(n.as_str()).unwrap())
                        .chain([CString::new("noSuchCategory").unwrap()])
                        .collect();
                    let k = self.rng.below(3);
                    let picked: Vec<FmiString> =
                        (0..k).map(|_| self.rng.pick(&names).as_ptr()).collect();
                    let p = if k > 0 {
                        self.rng.maybe_null(picked.as_ptr())
                    } else {
                        null()
                    };
                    (
                        "fmi2SetDebugLogging",
                        (a.set_debug_logging)(c, self.rng.chance(0.3) as i32, k, p),
                    )
                }
                40 => {
                    let stop = self.rng.chance(0.3).then_some(1.0);
                    let s = (a.setup_experiment)(
                        c,
                        FALSE,
                        0.0,
                        0.0,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    );
                    if s == OK && allowed("fmi2SetupExperiment", self.state) {
                        self.time = 0.0;
                        self.stop = stop;
                    }
                    ("fmi2SetupExperiment", s)
                }
                41 => {
                    let drive = Drive::new(fmu);
                    let u = drive.inputs(self.rng.below(1000), 3.0 * self.rng.unit());
                    (
                        "fmi2SetReal",
                        (a.set_real)(c, drive.vrs.as_ptr(), u.len(), u.as_ptr()),
                    )
                }
                43 => {
                    // One input non-finite or huge: the next step must fail cleanly.
                    let inputs = fmu.md.reals("input");
                    let v = self.rng.pick(&inputs).value_reference;
                    let x =
                        *self
                            .rng
                            .pick(&[f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, 1e40]);
                    self.log.push(format!("SetReal([{v}], [{x:e}])"));
                    ("fmi2SetReal", (a.set_real)(c, &v, 1, &x))
                }
                42 => {
                    let s = (a.do_step)(c, self.time, h(fmu), FALSE);
                    if s == OK && allowed("fmi2DoStep", self.state) {
                        self.time += h(fmu);
                    }
                    ("fmi2DoStep", s)
                }
                29 => {
                    // Component-less functions, and the null component.
                    let v = std::ffi::CStr::from_ptr((a.get_version)());
                    if v.to_bytes() != b"2.0" {
                        self.violation("version", format!("{v:?}"));
                    }
                    let s = (a.do_step)(null_mut(), self.time, h(fmu), FALSE);
                    if s != ERROR {
                        self.violation(
                            "null component accepted",
                            format!("fmi2DoStep(NULL) -> {}", status_name(s)),
                        );
                    }
                    ("fmi2GetVersion", OK)
                }
                30 | 31 => {
                    // Another instance comes and goes in the middle of the sequence.
                    let other = Instance::with(
                        fmu,
                        "transient",
                        Some(&resource_uri()),
                        self.rng.chance(0.5),
                    );
                    if self.rng.chance(0.5) {
                        other.init();
                    }
                    ("fmi2Instantiate", OK)
                }
                other => unreachable!("op {other}"),
            }
        }
    }

    fn do_step(&mut self) -> (&'static str, Status) {
        let h0 = h(self.fmu);
        let tc = comm_point(&mut self.rng, self.time, h0);
        let hh = step_size(&mut self.rng, h0, self.stop);
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.api.do_step)(self.inst.c, tc, hh, self.rng.chance(0.5) as i32) };
        self.log
            .push(format!("DoStep({tc:e}, {hh:e}) -> {}", status_name(s)));
        if s == OK && allowed("fmi2DoStep", self.state) {
            self.time = tc + hh;
        }
        ("fmi2DoStep", s)
    }

    fn fmu_state_op(&mut self) -> (&'static str, Status) {
        let a = self.fmu.api;
        let c = self.inst.c;
        let (saved, rng) = (&mut self.saved, &mut self.rng);
        // SAFETY (each call): live states only (freed ones are removed from
        // `saved`), or NULL on purpose.
        match rng.below(4) {
            0 => {
                let s = fuzz::get_state(saved, rng, self.state, self.time, |p| unsafe {
                    (a.get_fmu_state)(c, p)
                });
                ("fmi2GetFMUstate", s)
            }
            1 | 2 => {
                let (s, restored) =
                    fuzz::set_state(saved, rng, |p| unsafe { (a.set_fmu_state)(c, p) });
                if let Some((state, time)) = restored
                    && allowed("fmi2SetFMUstate", self.state)
                {
                    (self.time, self.restored) = (time, Some(state));
                }
                ("fmi2SetFMUstate", s)
            }
            _ => (
                "fmi2FreeFMUstate",
                fuzz::free_state(saved, rng, |p| unsafe { (a.free_fmu_state)(c, p) }),
            ),
        }
    }

    fn serialize_op(&mut self) -> (&'static str, Status) {
        let a = self.fmu.api;
        let c = self.inst.c;
        let Some(k) = (!self.saved.is_empty()).then(|| self.rng.below(self.saved.len())) else {
            let mut size = 0;
            // SAFETY: a NULL state is what is under test.
            return ("fmi2SerializedFMUstateSize", unsafe {
                (a.serialized_fmu_state_size)(c, null_mut(), &mut size)
            });
        };
        let p = self.saved[k].ptr;
        let mut size = 0usize;
        // SAFETY: a live state, a buffer of the size passed.
        unsafe {
            let s = (a.serialized_fmu_state_size)(c, p, &mut size);
            if s != OK {
                return ("fmi2SerializedFMUstateSize", s);
            }
            let pass = if self.rng.chance(0.1) {
                size.saturating_sub(1)
            } else {
                size
            };
            let mut buf = vec![0u8; pass].into_boxed_slice();
            let s = (a.serialize_fmu_state)(
                c,
                p,
                if pass == 0 {
                    null_mut()
                } else {
                    buf.as_mut_ptr().cast()
                },
                pass,
            );
            if s == OK {
                let (state, time) = (self.saved[k].state, self.saved[k].time);
                self.serialized.push(Serialized {
                    bytes: buf.into_vec(),
                    state,
                    time,
                });
            }
            ("fmi2SerializeFMUstate", s)
        }
    }
}

fn one_sequence(
    fmu: &'static Fmu,
    seed: u64,
    number: usize,
    stats: &mut Stats,
) -> Vec<(&'static str, String)> {
    let mut rng = fuzz::sequence_rng(seed, number, fmu.id);
    let inst = Instance::with(fmu, "fuzz", Some(&resource_uri()), rng.chance(0.2));
    let len = 5 + rng.below(60);
    let mut q = Sequence {
        fmu,
        inst: &inst,
        rng,
        state: State::Instantiated,
        time: 0.0,
        stop: None,
        saved: Vec::new(),
        serialized: Vec::new(),
        log: Vec::new(),
        restored: None,
        violations: Vec::new(),
    };
    for _ in 0..len {
        inst.log.take();
        let state_before = q.state;
        let (function, status) = q.step();
        stats.record(state_before, function, status);
        q.log.push(format!("{function} -> {}", status_name(status)));
        let messages = inst.log.take();
        let logged: Vec<Status> = messages.iter().map(|m| m.status).collect();
        let allowed_here = allowed(function, q.state);
        if !check_call(
            "fmi2",
            function,
            status,
            q.state,
            allowed_here,
            &logged,
            &mut q.violations,
        ) {
            break;
        }
        if let Some(m) = messages.iter().find(|m| m.format != "%s") {
            q.violation("message not passed as %s", m.format.clone());
        }
        let restored = q.restored.take();
        q.state = fuzz::next_state(function, allowed_here, status, q.state, restored);
    }
    // Clean up: free every state (allowed in any state but fatal), then the
    // instance must work again after fmi2Reset.
    let saved = std::mem::take(&mut q.saved);
    // SAFETY: live states of this instance.
    let free = |p: &mut FmuState| unsafe { (fmu.api.free_fmu_state)(inst.c, p) };
    fuzz::free_all(saved, "fmi2", free, &mut q.violations);
    if q.state != State::Fatal {
        if inst.reset() != OK {
            q.violation(
                "fmi2Reset did not recover",
                format!("{:?}", inst.log.texts()),
            );
        } else {
            inst.init();
            run(&inst, &Drive::new(fmu), 1.0, 0, 2, h(fmu));
        }
    }
    fuzz::label(q.violations, fmu.id, seed, number, &q.log)
}

#[test]
fn random_call_sequences_never_crash_lie_or_break_the_state_machine() {
    let n = budget::fuzz_iterations();
    let seed = budget::fuzz_seed();
    let fmus = super::fmus();
    let ids: Vec<&str> = fmus.iter().map(|f| f.id).collect();
    fuzz::fuzz_fmus("fuzz", &ids, n, seed, |f, k, stats| {
        one_sequence(&fmus[f], seed, k, stats)
    });
}
