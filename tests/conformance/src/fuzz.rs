//! What the FMI 2.0 and 3.0 fuzzers share: the times and step sizes a
//! hostile master passes, the parameters they must leave alone, the checks
//! on every call, the statistics and the report.

use std::collections::BTreeMap;
use std::ffi::c_void;
use std::ptr::null_mut;

use crate::rng::Rng;
use crate::standard::State;

/// Parameters whose value sets the amount of work per step: a random value
/// (1e-300 s) would make one doStep run for ever. That hang is pinned by
/// `stepping::absurd_step_sizes_return_in_bounded_time`; the fuzzers leave
/// these at their start values so that they can explore everything else.
pub const WORK_PARAMETERS: [&str; 1] = ["dt_internal"];

/// A start time for the experiment: mostly 0, sometimes odd.
pub fn start_time(rng: &mut Rng) -> f64 {
    *rng.pick(&[0.0, 0.0, 0.0, 1.0, -1.0, f64::NAN, 1e300])
}

/// A stop time after (or not) `start`.
pub fn stop_time(rng: &mut Rng, start: f64) -> f64 {
    *rng.pick(&[
        start + 1.0,
        start + 0.05,
        start - 1.0,
        f64::NAN,
        f64::INFINITY,
        start,
    ])
}

/// The communication point of a doStep: mostly the instance's `time`.
pub fn comm_point(rng: &mut Rng, time: f64, h0: f64) -> f64 {
    if rng.chance(0.85) {
        time
    } else {
        *rng.pick(&[time + h0, time - h0, f64::NAN, f64::INFINITY, 0.0])
    }
}

/// A communication step size around `h0`, or a bad one. Bounded work: at
/// most 50 internal steps (absurd sizes are only passed when a finite stop
/// time below 10 s makes the FMU refuse them up front).
pub fn step_size(rng: &mut Rng, h0: f64, stop: Option<f64>) -> f64 {
    let mut hs = vec![
        h0,
        h0,
        h0,
        2.0 * h0,
        0.5 * h0,
        0.05 * rng.unit(),
        0.0,
        -h0,
        f64::NAN,
        f64::INFINITY,
        -f64::INFINITY,
        5e-324,
    ];
    if stop.is_some_and(|s| s.is_finite() && s < 10.0) {
        hs.extend([1e300, f64::MAX]);
    }
    *rng.pick(&hs)
}

/// The generator of sequence `number` of the FMU `id`.
pub fn sequence_rng(seed: u64, number: usize, id: &str) -> Rng {
    Rng::new(seed ^ (number as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ id.len() as u64)
}

/// A property a call broke: its kind (for the summary) and what happened.
pub type Violation = (&'static str, String);

/// The checks on every call, the same for both APIs (`api`: "fmi2" or
/// "fmi3", for the texts): the status is one of the API's (0 to 4) and not
/// Fatal; a call the standard forbids in the shadow state (`allowed` false)
/// returns Error; a status other than OK comes with a message of that status
/// (`logged`: the statuses of the messages of the call). Returns false when
/// the sequence cannot go on (not a status, or Fatal).
pub fn check_call(
    api: &str,
    function: &str,
    status: i32,
    state: State,
    allowed: bool,
    logged: &[i32],
    violations: &mut Vec<Violation>,
) -> bool {
    if !(0..=4).contains(&status) {
        violations.push(("not a status", format!("{function} -> {status}")));
        return false;
    }
    let name = |s: i32| {
        format!(
            "{api}{}",
            ["OK", "Warning", "Discard", "Error", "Fatal"][s as usize]
        )
    };
    if status == 4 {
        violations.push(("Fatal (a panic in the FMU)", function.to_string()));
        return false;
    }
    if !allowed && status != 3 {
        violations.push((
            "forbidden call not refused",
            format!("{function} in {} -> {}", state.name(), name(status)),
        ));
    }
    if status != 0 && !logged.contains(&status) {
        violations.push((
            "status without a message",
            format!("{function} -> {}", name(status)),
        ));
    }
    true
}

/// What a fuzzer did, for the summary (and to prove it explores).
#[derive(Default)]
pub struct Stats {
    pub calls: usize,
    pub by_status: [usize; 6],
    /// Calls made in each shadow state.
    pub in_state: BTreeMap<State, usize>,
    pub ok_steps: usize,
    pub discarded_steps: usize,
}

impl Stats {
    /// A call of `function` made in `before` that returned `status`.
    pub fn record(&mut self, before: State, function: &str, status: i32) {
        self.calls += 1;
        *self.in_state.entry(before).or_default() += 1;
        if (0..=5).contains(&status) {
            self.by_status[status as usize] += 1;
        }
        if function.ends_with("DoStep") {
            self.ok_steps += (status == 0) as usize;
            self.discarded_steps += (status == 2) as usize;
        }
    }
}

/// `n` sequences per FMU (`one(fmu, number, stats)` runs one and returns its
/// violations, already labelled), a summary line per FMU, every state the
/// FMUs reach visited in more than a tenth of the sequences, and a panic
/// that lists the violations by kind.
pub fn fuzz_fmus(
    label: &str,
    ids: &[&'static str],
    n: usize,
    seed: u64,
    mut one: impl FnMut(usize, usize, &mut Stats) -> Vec<Violation>,
) {
    let mut by_kind: BTreeMap<(&str, &str), Vec<String>> = BTreeMap::new();
    for (f, id) in ids.iter().enumerate() {
        let mut stats = Stats::default();
        for k in 0..n {
            for (kind, what) in one(f, k, &mut stats) {
                by_kind.entry((id, kind)).or_default().push(what);
            }
        }
        let b = &stats.by_status;
        eprintln!(
            "{label} {id}: {n} sequences, {} calls (OK {}, Warning {}, Discard {}, Error {}), {} successful and {} discarded steps, calls per state {:?}",
            stats.calls,
            b[0],
            b[1],
            b[2],
            b[3],
            stats.ok_steps,
            stats.discarded_steps,
            stats.in_state
        );
        // The fuzzer must reach every state the FMU can be in, or it proves little.
        for st in [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
            State::Error,
        ] {
            assert!(
                stats.in_state.get(&st).copied().unwrap_or(0) > n / 10,
                "{id}: the fuzzer rarely reached {st:?}"
            );
        }
    }
    eprintln!("{label}: {n} sequences per FMU, seed {seed:#x}");
    if !by_kind.is_empty() {
        let report: Vec<String> = by_kind
            .iter()
            .map(|((id, kind), cases)| {
                format!("{id}: {kind}: {} times, e.g. {}", cases.len(), cases[0])
            })
            .collect();
        panic!("property violations:\n{}", report.join("\n"));
    }
}

/// The violations of sequence `number` of FMU `id`, each with the seed, the
/// number and the last 12 calls of `log`, so that it replays.
pub fn label(
    violations: Vec<Violation>,
    id: &str,
    seed: u64,
    number: usize,
    log: &[String],
) -> Vec<Violation> {
    let tail: Vec<_> = log.iter().rev().take(12).rev().cloned().collect();
    violations
        .into_iter()
        .map(|(k, w)| {
            (
                k,
                format!("{id}: seed {seed:#x} sequence {number}: {w}; last calls: {tail:?}"),
            )
        })
        .collect()
}

/// An FMU state a sequence owns, with what the shadow knows of it (the
/// state pointers of both APIs are `void *`).
pub struct Saved {
    pub ptr: *mut c_void,
    pub state: State,
    pub time: f64,
}

/// GetFMUState (`get` makes the call) into a new state, or (30 %) over a
/// saved one; taken in shadow `state` at `time`.
pub fn get_state(
    saved: &mut Vec<Saved>,
    rng: &mut Rng,
    state: State,
    time: f64,
    get: impl FnOnce(&mut *mut c_void) -> i32,
) -> i32 {
    if !saved.is_empty() && rng.chance(0.3) {
        let k = rng.below(saved.len());
        let mut p = saved[k].ptr;
        let s = get(&mut p);
        if s == 0 {
            (saved[k].state, saved[k].time) = (state, time);
        }
        s
    } else {
        let mut p = null_mut();
        let s = get(&mut p);
        if !p.is_null() {
            saved.push(Saved {
                ptr: p,
                state,
                time,
            });
        }
        s
    }
}

/// SetFMUState of a saved state (of NULL when there is none, and 5 % of the
/// time): the status and, if OK, the shadow state and time it restores.
pub fn set_state(
    saved: &[Saved],
    rng: &mut Rng,
    set: impl FnOnce(*mut c_void) -> i32,
) -> (i32, Option<(State, f64)>) {
    if saved.is_empty() || rng.chance(0.05) {
        return (set(null_mut()), None);
    }
    let k = rng.below(saved.len());
    let s = set(saved[k].ptr);
    (s, (s == 0).then_some((saved[k].state, saved[k].time)))
}

/// FreeFMUState of a saved state (of a NULL one when there is none); it is
/// forgotten once the FMU has set the pointer to NULL.
pub fn free_state(
    saved: &mut Vec<Saved>,
    rng: &mut Rng,
    free: impl FnOnce(&mut *mut c_void) -> i32,
) -> i32 {
    if saved.is_empty() {
        return free(&mut null_mut());
    }
    let k = rng.below(saved.len());
    let mut p = saved[k].ptr;
    let s = free(&mut p);
    if p.is_null() {
        saved.swap_remove(k);
    }
    s
}

/// At the end of a sequence: every saved state freed (allowed in any state
/// but fatal), each with OK and the pointer set to NULL.
pub fn free_all(
    saved: Vec<Saved>,
    api: &str,
    mut free: impl FnMut(&mut *mut c_void) -> i32,
    violations: &mut Vec<Violation>,
) {
    for s in saved {
        let mut p = s.ptr;
        let st = free(&mut p);
        if st != 0 || !p.is_null() {
            violations.push(("FreeFMUState failed", format!("{api}FreeFMUState -> {st}")));
        }
    }
}

/// The shadow state after `function` (of either API) returned `status` in
/// `state`, where the standard did (`allowed`) or did not allow it;
/// `restored`: the shadow state of the FMU state a SetFMUState restored.
pub fn next_state(
    function: &str,
    allowed: bool,
    status: i32,
    state: State,
    restored: Option<State>,
) -> State {
    if !allowed {
        return State::Error;
    }
    let f = function[4..].to_ascii_lowercase();
    match status {
        3 => State::Error,
        4 => State::Fatal,
        2 if f == "dostep" => State::StepFailed,
        2 => state,
        _ => match f.as_str() {
            "enterinitializationmode" => State::InitializationMode,
            "exitinitializationmode" | "dostep" => State::StepComplete,
            "terminate" => State::Terminated,
            "reset" => State::Instantiated,
            "setfmustate" => restored.unwrap_or(state),
            _ => state,
        },
    }
}

/// The next operation of a fuzzer: two thirds of the calls follow a
/// master's usual path from the shadow state, `paths` in the order
/// instantiated, initializationMode, stepComplete, stepFailed, terminated,
/// error (else random calls would leave the instance in `error` most of the
/// time); the rest are any of the `any` operations.
pub fn pick_op(rng: &mut Rng, state: State, paths: [&[usize]; 6], any: usize) -> usize {
    if rng.chance(0.65) {
        let path = match state {
            State::Instantiated => paths[0],
            State::InitializationMode => paths[1],
            State::StepComplete => paths[2],
            State::StepFailed => paths[3],
            State::Terminated => paths[4],
            _ => paths[5],
        };
        *rng.pick(path)
    } else {
        rng.below(any)
    }
}

impl Rng {
    /// `p`, or NULL 5 % of the time.
    pub fn maybe_null<T>(&mut self, p: *const T) -> *const T {
        if self.chance(0.05) {
            std::ptr::null()
        } else {
            p
        }
    }

    /// `p`, or NULL 5 % of the time.
    pub fn maybe_null_mut<T>(&mut self, p: *mut T) -> *mut T {
        if self.chance(0.05) { null_mut() } else { p }
    }
}
