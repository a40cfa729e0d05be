//! A seeded fuzz of FMI 3.0 call sequences, as the 2.0 fuzz does
//! (tests/suite/fuzz.rs, with its times, step sizes and untouched work
//! parameters from src/fuzz.rs): random calls with random arguments (value
//! references, nValues off by one, NaN/inf/huge values, NULL arrays and
//! output pointers, random start/stop times and step sizes, debug-logging
//! categories, FMU states taken, restored, freed, serialized, corrupted and
//! deserialized, the Event Mode functions), two thirds along a master's usual
//! path, against a shadow of the state machine (the 3.0 table of
//! tests/conformance3.rs in its four states; the 2.0 standard's error and
//! stepFailed columns after an error or a discarded step). On every call: no
//! crash, an fmi3Status and never fmi3Fatal, a forbidden call refused with
//! fmi3Error, a status other than fmi3OK with a message of that status, no
//! NaN read with fmi3OK, a corrupted serialized state refused. At the end
//! fmi3Reset recovers the instance. `AIAUV_FUZZ_SEED` and
//! `AIAUV_FUZZ_ITERATIONS` as for 2.0 (sequences per FMU: half the 2.0
//! default, 1000; 60 under valgrind).

use std::ffi::{CString, c_char};
use std::ptr::null_mut;

use aiauv_conformance::budget;
use aiauv_conformance::fmi3::*;
use aiauv_conformance::fuzz::{
    self, Saved, Stats, Violation, WORK_PARAMETERS, check_call, comm_point, start_time, step_size,
    stop_time,
};
use aiauv_conformance::rng::Rng;
use aiauv_conformance::standard::{self, State};

use crate::{H, S3};

/// The FMI 2.0 function of the same row of the table.
fn fmi2_name(function: &str) -> &'static str {
    match function {
        "fmi3EnterInitializationMode" => "fmi2EnterInitializationMode",
        "fmi3ExitInitializationMode" => "fmi2ExitInitializationMode",
        "fmi3DoStep" => "fmi2DoStep",
        "fmi3Terminate" => "fmi2Terminate",
        "fmi3Reset" => "fmi2Reset",
        "fmi3SetDebugLogging" => "fmi2SetDebugLogging",
        "fmi3GetFloat64" => "fmi2GetReal",
        "fmi3SetFloat64" => "fmi2SetReal",
        "fmi3GetInt32" => "fmi2GetInteger",
        "fmi3SetInt32" => "fmi2SetInteger",
        "fmi3GetFMUState" => "fmi2GetFMUstate",
        "fmi3SetFMUState" => "fmi2SetFMUstate",
        "fmi3FreeFMUState" => "fmi2FreeFMUstate",
        "fmi3SerializedFMUStateSize" => "fmi2SerializedFMUstateSize",
        "fmi3SerializeFMUState" => "fmi2SerializeFMUstate",
        "fmi3DeserializeFMUState" => "fmi2DeSerializeFMUstate",
        other => panic!("no FMI 2.0 row for {other}"),
    }
}

/// Whether a master may call `function` in the shadow `state`.
fn allowed(function: &str, state: State) -> bool {
    let s3 = match state {
        State::Instantiated => S3::Instantiated,
        State::InitializationMode => S3::InitializationMode,
        State::StepComplete => S3::StepMode,
        State::Terminated => S3::Terminated,
        State::Fatal => return false,
        _ if crate::allowed(function).is_empty() => return false,
        other => return standard::allowed(fmi2_name(function), other),
    };
    crate::allowed(function).contains(&s3)
}

struct Sequence<'a> {
    inst: &'a mut Inst3,
    rng: Rng,
    state: State,
    time: f64,
    stop: Option<f64>,
    saved: Vec<Saved>,
    /// Serialized states: bytes, shadow state, time.
    serialized: Vec<(Vec<u8>, State, f64)>,
    log: Vec<String>,
    restored: Option<State>,
    violations: Vec<Violation>,
}

impl Sequence<'_> {
    fn violation(&mut self, kind: &'static str, what: String) {
        self.violations.push((kind, what));
    }

    /// Value references of `ty` (mostly real ones, sometimes past the end or
    /// anything) and the nValues their sizes add up to.
    fn vrs(&mut self, ty: Type3) -> (Vec<u32>, usize) {
        let md = &self.inst.fmu.md;
        let vars: Vec<&Var3> = md
            .vars
            .iter()
            .filter(|v| v.ty == ty && !WORK_PARAMETERS.contains(&v.name.as_str()))
            .collect();
        let n = match self.rng.below(10) {
            0 => 0,
            1 => 1 + self.rng.below(16),
            _ => 1 + self.rng.below(4),
        };
        let (mut vrs, mut sum) = (Vec::new(), 0);
        for _ in 0..n {
            let (vr, size) = match self.rng.below(20) {
                0 => (md.vars.len() as u32, 1),
                1 => (u32::MAX, 1),
                2 => (self.rng.next_u64() as u32, 1),
                _ if vars.is_empty() => (0, 1),
                _ => {
                    let v = self.rng.pick(&vars);
                    (v.vr, v.size)
                }
            };
            vrs.push(vr);
            sum += size;
        }
        // nValues off by one now and then.
        match self.rng.below(12) {
            0 => sum += 1,
            1 => sum = sum.saturating_sub(1),
            _ => {}
        }
        (vrs, sum)
    }

    /// One random call; returns (function, status).
    fn step(&mut self) -> (&'static str, Status) {
        let paths: [&[usize]; 6] = [
            &[16, 16, 16, 17, 10],
            &[1, 1, 17, 4, 10],
            &[18, 18, 18, 17, 17, 19, 4, 10, 11, 13, 14, 2],
            &[3, 4, 2, 11, 10],
            &[3, 4, 10],
            &[3, 3, 10, 4],
        ];
        let op = fuzz::pick_op(&mut self.rng, self.state, paths, 16);
        let fmu = self.inst.fmu;
        let a = &fmu.api;
        let c = self.inst.c;
        // SAFETY (whole match): every pointer is NULL or valid for the length
        // passed; the FMU must cope with everything else that is random here.
        unsafe {
            match op {
                0 => {
                    let start = start_time(&mut self.rng);
                    let stop_defined = self.rng.chance(0.5);
                    let stop = stop_time(&mut self.rng, start);
                    let tol = self.rng.hostile_real();
                    let s = (a.enter_initialization_mode)(
                        c,
                        self.rng.chance(0.5),
                        tol,
                        start,
                        stop_defined,
                        stop,
                    );
                    self.log.push(format!(
                        "EnterInitializationMode(start={start:e}, stop={}{stop:e})",
                        if stop_defined { "" } else { "undefined " }
                    ));
                    if s == OK && allowed("fmi3EnterInitializationMode", self.state) {
                        self.time = start;
                        self.stop = stop_defined.then_some(stop);
                    }
                    ("fmi3EnterInitializationMode", s)
                }
                1 => (
                    "fmi3ExitInitializationMode",
                    (a.exit_initialization_mode)(c),
                ),
                2 => ("fmi3Terminate", (a.terminate)(c)),
                3 => {
                    let s = (a.reset)(c);
                    if s == OK {
                        (self.time, self.stop) = (0.0, None);
                    }
                    ("fmi3Reset", s)
                }
                4 => {
                    let (vrs, n) = self.vrs(Type3::Float64);
                    let mut out = vec![0.0f64; n];
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let po = self.rng.maybe_null_mut(out.as_mut_ptr());
                    let s = (a.get_float64)(c, pv, vrs.len(), po, n);
                    self.log.push(format!("GetFloat64({vrs:?}, {n})"));
                    if s == OK
                        && let Some(i) = out.iter().position(|x| x.is_nan())
                    {
                        self.violation(
                            "NaN read with fmi3OK",
                            format!("fmi3GetFloat64({vrs:?}): value {i} is NaN"),
                        );
                    }
                    ("fmi3GetFloat64", s)
                }
                5 => {
                    let (vrs, n) = self.vrs(Type3::Float64);
                    let values: Vec<f64> = (0..n).map(|_| self.rng.hostile_real()).collect();
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let px = self.rng.maybe_null(values.as_ptr());
                    self.log.push(format!("SetFloat64({vrs:?}, {values:?})"));
                    ("fmi3SetFloat64", (a.set_float64)(c, pv, vrs.len(), px, n))
                }
                6 => {
                    let (vrs, n) = self.vrs(Type3::Int32);
                    let mut out = vec![0i32; n];
                    let po = self.rng.maybe_null_mut(out.as_mut_ptr());
                    self.log.push(format!("GetInt32({vrs:?}, {n})"));
                    (
                        "fmi3GetInt32",
                        (a.get_int32)(c, vrs.as_ptr(), vrs.len(), po, n),
                    )
                }
                7 => {
                    let (vrs, n) = self.vrs(Type3::Int32);
                    let values: Vec<i32> = (0..n).map(|_| self.rng.hostile_integer()).collect();
                    self.log.push(format!("SetInt32({vrs:?}, {values:?})"));
                    (
                        "fmi3SetInt32",
                        (a.set_int32)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n),
                    )
                }
                8 => self.do_step(),
                16 => {
                    // A master's usual fmi3EnterInitializationMode.
                    let stop = self.rng.chance(0.3).then_some(1.0);
                    let s = (a.enter_initialization_mode)(
                        c,
                        false,
                        0.0,
                        0.0,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    );
                    if s == OK && allowed("fmi3EnterInitializationMode", self.state) {
                        (self.time, self.stop) = (0.0, stop);
                    }
                    ("fmi3EnterInitializationMode", s)
                }
                17 | 19 => {
                    // Every input at a small value, or (19) one input array
                    // with a non-finite or huge element: the next step must
                    // fail cleanly.
                    let ins = fmu.md.float64("input");
                    let (vrs, n): (Vec<u32>, usize) = if op == 17 {
                        (
                            ins.iter().map(|v| v.vr).collect(),
                            ins.iter().map(|v| v.size).sum(),
                        )
                    } else {
                        let v = self.rng.pick(&ins);
                        (vec![v.vr], v.size)
                    };
                    let scale = 3.0 * self.rng.unit();
                    let mut x: Vec<f64> = (0..n).map(|_| 0.05 * scale * self.rng.unit()).collect();
                    if op == 19 {
                        let k = self.rng.below(n);
                        x[k] = *self.rng.pick(&[
                            f64::INFINITY,
                            f64::NEG_INFINITY,
                            1e300,
                            -1e300,
                            1e40,
                        ]);
                        self.log
                            .push(format!("SetFloat64({vrs:?}, [{k}] = {:e})", x[k]));
                    }
                    (
                        "fmi3SetFloat64",
                        (a.set_float64)(c, vrs.as_ptr(), vrs.len(), x.as_ptr(), n),
                    )
                }
                18 => {
                    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let s = (a.do_step)(
                        c, self.time, H, false, &mut ev, &mut term, &mut early, &mut last,
                    );
                    if s == OK && allowed("fmi3DoStep", self.state) {
                        self.time += H;
                    }
                    ("fmi3DoStep", s)
                }
                9 => {
                    let names = [c"logAll", c"logError", c"bogus"];
                    let cats: Vec<*const c_char> = (0..self.rng.below(3))
                        .map(|_| self.rng.pick(&names).as_ptr())
                        .collect();
                    let p = self.rng.maybe_null(cats.as_ptr());
                    let on = self.rng.chance(0.5);
                    self.log
                        .push(format!("SetDebugLogging({on}, {})", cats.len()));
                    (
                        "fmi3SetDebugLogging",
                        (a.set_debug_logging)(c, on, cats.len(), p),
                    )
                }
                10..=12 => self.fmu_state_op(op),
                13 => self.serialize_op(),
                14 => self.deserialize_op(),
                _ => match self.rng.below(3) {
                    0 => ("fmi3EnterEventMode", (a.enter_event_mode)(c)),
                    1 => ("fmi3EnterStepMode", (a.enter_step_mode)(c)),
                    _ => {
                        let mut b = [false; 5];
                        let mut t = 0.0;
                        let [b0, b1, b2, b3, b4] = &mut b;
                        (
                            "fmi3UpdateDiscreteStates",
                            (a.update_discrete_states)(c, b0, b1, b2, b3, b4, &mut t),
                        )
                    }
                },
            }
        }
    }

    fn do_step(&mut self) -> (&'static str, Status) {
        let tc = comm_point(&mut self.rng, self.time, H);
        let hh = step_size(&mut self.rng, H, self.stop);
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let pl = self.rng.maybe_null_mut(&mut last);
        let no_set = self.rng.chance(0.5);
        // SAFETY: a live instance; the outputs valid (or NULL on purpose).
        let s = unsafe {
            (self.inst.fmu.api.do_step)(
                self.inst.c,
                tc,
                hh,
                no_set,
                &mut ev,
                &mut term,
                &mut early,
                pl,
            )
        };
        self.log.push(format!("DoStep({tc:e}, {hh:e}) -> {s}"));
        if s == OK && allowed("fmi3DoStep", self.state) {
            self.time = tc + hh;
            if early || (!pl.is_null() && last != tc + hh) {
                self.violation(
                    "fmi3DoStep OK with an early return",
                    format!("earlyReturn {early}, lastSuccessfulTime {last:e} of {tc:e} + {hh:e}"),
                );
            }
        }
        ("fmi3DoStep", s)
    }

    fn fmu_state_op(&mut self, op: usize) -> (&'static str, Status) {
        let a = &self.inst.fmu.api;
        let c = self.inst.c;
        let (saved, rng) = (&mut self.saved, &mut self.rng);
        // SAFETY (each call): live states only (freed ones are removed from
        // `saved`), or NULL on purpose.
        match op {
            10 => {
                let s = fuzz::get_state(saved, rng, self.state, self.time, |p| unsafe {
                    (a.get_fmu_state)(c, p)
                });
                ("fmi3GetFMUState", s)
            }
            11 => {
                let (s, restored) =
                    fuzz::set_state(saved, rng, |p| unsafe { (a.set_fmu_state)(c, p) });
                if let Some((state, time)) = restored
                    && allowed("fmi3SetFMUState", self.state)
                {
                    (self.time, self.restored) = (time, Some(state));
                }
                ("fmi3SetFMUState", s)
            }
            _ => (
                "fmi3FreeFMUState",
                fuzz::free_state(saved, rng, |p| unsafe { (a.free_fmu_state)(c, p) }),
            ),
        }
    }

    fn serialize_op(&mut self) -> (&'static str, Status) {
        let a = &self.inst.fmu.api;
        let c = self.inst.c;
        let mut size = 0usize;
        if self.saved.is_empty() {
            // SAFETY: a NULL state is what is under test.
            return ("fmi3SerializedFMUStateSize", unsafe {
                (a.serialized_fmu_state_size)(c, null_mut(), &mut size)
            });
        }
        let k = self.rng.below(self.saved.len());
        let p = self.saved[k].ptr;
        // SAFETY: a live state, a buffer of the size passed.
        unsafe {
            let s = (a.serialized_fmu_state_size)(c, p, &mut size);
            if s != OK {
                return ("fmi3SerializedFMUStateSize", s);
            }
            let pass = if self.rng.chance(0.1) { size - 1 } else { size };
            let mut buf = vec![0u8; pass];
            let s = (a.serialize_fmu_state)(c, p, buf.as_mut_ptr(), pass);
            if s == OK {
                let (state, time) = (self.saved[k].state, self.saved[k].time);
                self.serialized.push((buf, state, time));
            }
            ("fmi3SerializeFMUState", s)
        }
    }

    /// A serialized state back, whole (it becomes a saved one) or with a
    /// random byte changed or cut short (it must be refused).
    fn deserialize_op(&mut self) -> (&'static str, Status) {
        if self.serialized.is_empty() {
            return ("fmi3DeserializeFMUState", self.inst.deserialize(&[]).0);
        }
        let k = self.rng.below(self.serialized.len());
        let (mut bytes, state, time) = self.serialized[k].clone();
        let damaged = match self.rng.below(4) {
            0 => {
                let pos = self.rng.below(bytes.len());
                bytes[pos] ^= 1 << self.rng.below(8);
                true
            }
            1 => {
                bytes.truncate(self.rng.below(bytes.len()));
                true
            }
            _ => false,
        };
        let (s, p) = self.inst.deserialize(&bytes);
        if !p.is_null() {
            self.saved.push(Saved {
                ptr: p,
                state,
                time,
            });
        }
        if damaged && s == OK {
            self.violation(
                "a damaged serialized state accepted",
                format!("{} bytes", bytes.len()),
            );
        }
        ("fmi3DeserializeFMUState", s)
    }
}

fn one_sequence(fmu: &'static Fmu3, seed: u64, number: usize, stats: &mut Stats) -> Vec<Violation> {
    // Salted: not the sequences of the 2.0 fuzz.
    let mut rng = fuzz::sequence_rng(seed ^ 0x3 << 48, number, fmu.id);
    let name = CString::new("fuzz3").unwrap();
    let args = Args3 {
        logging_on: rng.chance(0.2),
        ..Args3::new(fmu, &name)
    };
    let mut inst = Inst3::with(fmu, &args).expect("instantiate");
    let len = 5 + rng.below(60);
    let mut q = Sequence {
        inst: &mut inst,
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
        q.inst.log.take();
        let before = q.state;
        let (function, status) = q.step();
        stats.record(before, function, status);
        q.log.push(format!("{function} -> {status}"));
        let logged: Vec<Status> = q.inst.log.take().iter().map(|m| m.0).collect();
        let allowed_here = allowed(function, q.state);
        if !check_call(
            "fmi3",
            function,
            status,
            q.state,
            allowed_here,
            &logged,
            &mut q.violations,
        ) {
            break;
        }
        let restored = q.restored.take();
        q.state = fuzz::next_state(function, allowed_here, status, q.state, restored);
    }
    // Free every state, then the instance must work again after fmi3Reset.
    let saved = std::mem::take(&mut q.saved);
    let c = q.inst.c;
    // SAFETY: live states of this instance.
    let free = |p: &mut State3| unsafe { (fmu.api.free_fmu_state)(c, p) };
    fuzz::free_all(saved, "fmi3", free, &mut q.violations);
    // SAFETY: a live instance.
    if unsafe { (fmu.api.reset)(q.inst.c) } != OK {
        let log = q.inst.log.take();
        q.violation("fmi3Reset did not recover", format!("{log:?}"));
    } else {
        assert_eq!(q.inst.enter_init(), OK);
        assert_eq!(q.inst.exit_init(), OK);
        q.inst.run(0.0, H, 0, 2);
    }
    fuzz::label(q.violations, fmu.id, seed, number, &q.log)
}

#[test]
fn random_call_sequences_never_crash_lie_or_break_the_state_machine() {
    let n = budget::fuzz_iterations().div_ceil(2);
    let seed = budget::fuzz_seed();
    let fmus = fmus3();
    let ids: Vec<&str> = fmus.iter().map(|f| f.id).collect();
    fuzz::fuzz_fmus("fuzz3", &ids, n, seed, |f, k, stats| {
        one_sequence(&fmus[f], seed, k, stats)
    });
}
