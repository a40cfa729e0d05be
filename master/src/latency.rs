//! The doStep latency a real-time user can count on: `aiauv-master latency`
//! runs the closed loop for a number of steps, keeps the wall time of every
//! fmi2DoStep of each FMU (preallocated, so the loop does not allocate), and
//! gives the mean, the median, the 99th and 99.9th percentiles and the
//! maximum. It is a benchmark, not a test: the numbers depend on the machine
//! and on what else runs on it.

use std::fmt::Write as _;

use crate::cosim::{RunOptions, run_observed};
use crate::error::MasterError;

/// One FMU's doStep wall times [us].
#[derive(Clone, Debug)]
pub struct LatencyRow {
    pub component: String,
    pub calls: usize,
    pub mean: f64,
    pub p50: f64,
    pub p99: f64,
    pub p999: f64,
    pub max: f64,
}

/// The q-quantile of sorted samples (nearest rank).
fn quantile(sorted: &[u32], q: f64) -> f64 {
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    f64::from(sorted[rank - 1]) * 1e-3
}

/// Summarises one FMU's doStep wall times [ns].
pub fn summarise(component: &str, mut ns: Vec<u32>) -> LatencyRow {
    ns.sort_unstable();
    let n = ns.len().max(1);
    let sum: f64 = ns.iter().map(|&x| f64::from(x)).sum();
    let q = |p: f64| {
        if ns.is_empty() {
            f64::NAN
        } else {
            quantile(&ns, p)
        }
    };
    LatencyRow {
        component: component.to_string(),
        calls: ns.len(),
        mean: sum / n as f64 * 1e-3,
        p50: q(0.5),
        p99: q(0.99),
        p999: q(0.999),
        max: q(1.0),
    }
}

/// Pins the calling thread to one CPU (Linux); the error says why not.
pub fn pin_to_cpu(cpu: usize) -> Result<(), String> {
    // cpu_set_t of glibc: 1024 bits.
    let mut mask = [0u64; 16];
    let word = mask
        .get_mut(cpu / 64)
        .ok_or_else(|| format!("CPU {cpu} is beyond the affinity mask"))?;
    *word |= 1 << (cpu % 64);
    unsafe extern "C" {
        fn sched_setaffinity(pid: i32, size: usize, mask: *const u64) -> i32;
    }
    // SAFETY: the mask is a live, correctly sized cpu_set_t for the call;
    // pid 0 is the calling thread.
    let r = unsafe { sched_setaffinity(0, std::mem::size_of_val(&mask), mask.as_ptr()) };
    if r == 0 {
        Ok(())
    } else {
        Err(format!(
            "sched_setaffinity: {}",
            std::io::Error::last_os_error()
        ))
    }
}

/// Context switches of the process so far: (voluntary, involuntary). An
/// involuntary one is a preemption by another process, which shows in the
/// latency's tail.
pub fn context_switches() -> Option<(i64, i64)> {
    // struct rusage of Linux x86_64: two timevals, then 14 longs.
    #[repr(C)]
    struct Rusage {
        times: [i64; 4],
        rest: [i64; 14],
    }
    unsafe extern "C" {
        fn getrusage(who: i32, usage: *mut Rusage) -> i32;
    }
    let mut u = Rusage {
        times: [0; 4],
        rest: [0; 14],
    };
    // SAFETY: `u` is a live struct rusage; RUSAGE_SELF is 0.
    let r = unsafe { getrusage(0, &mut u) };
    (r == 0).then_some((u.rest[12], u.rest[13]))
}

/// The machine as /proc/cpuinfo names its processor.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown processor".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!("{cpu}, {cores} logical CPUs")
}

/// Runs `opts` (its stop time set to `steps` communication steps) with every
/// doStep timed; one row per FMU.
pub fn latency(opts: &RunOptions, steps: u64) -> Result<Vec<LatencyRow>, MasterError> {
    let mut opts = opts.clone();
    opts.record_latencies = true;
    let h = opts.step.unwrap_or(0.001);
    opts.step = Some(h);
    opts.stop = Some(steps as f64 * h);
    let o = run_observed(&opts, &mut [])?;
    if let Some(e) = o.failure {
        return Err(e);
    }
    Ok(o.timing
        .latencies
        .into_iter()
        .map(|(name, ns)| summarise(&name, ns))
        .collect())
}

/// A fixed computation of `n` dependent multiply-adds, the same work every call.
fn fixed_work(n: u32) -> f64 {
    let mut x = std::hint::black_box(1.0f64);
    for _ in 0..n {
        x = x.mul_add(1.000_000_1, 1e-9);
    }
    std::hint::black_box(x)
}

/// The machine's own jitter: a fixed computation about as long as `target_us`,
/// timed `calls` times as doStep is. Its p99.9 / p50 is what this machine
/// adds to any call of that length.
pub fn machine_jitter(calls: usize, target_us: f64) -> LatencyRow {
    let time = |n: u32| {
        let t0 = std::time::Instant::now();
        fixed_work(n);
        t0.elapsed()
    };
    // Iterations for the target length, from the median of a few trials.
    let mut trials: Vec<f64> = (0..101).map(|_| time(10_000).as_secs_f64()).collect();
    trials.sort_by(f64::total_cmp);
    let per_iteration = trials[50] / 10_000.0;
    let n = ((target_us * 1e-6 / per_iteration).round() as u32).max(1);
    let mut ns = Vec::with_capacity(calls);
    for _ in 0..calls {
        ns.push(time(n).as_nanos().min(u32::MAX as u128) as u32);
    }
    summarise(&format!("fixed {target_us:.1} us computation"), ns)
}

/// The rows as a markdown table [us].
pub fn latency_markdown(rows: &[LatencyRow]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| FMU | doStep calls | mean [us] | p50 [us] | p99 [us] | p99.9 [us] | max [us] | p99.9 / p50 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.2} |",
            r.component,
            r.calls,
            r.mean,
            r.p50,
            r.p99,
            r.p999,
            r.max,
            r.p999 / r.p50
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::summarise;

    #[test]
    fn percentiles_by_nearest_rank() {
        let ns: Vec<u32> = (1..=1000).rev().map(|i| i * 1000).collect();
        let r = summarise("x", ns);
        assert_eq!(r.calls, 1000);
        assert_eq!(r.p50, 500.0);
        assert_eq!(r.p99, 990.0);
        assert_eq!(r.p999, 999.0);
        assert_eq!(r.max, 1000.0);
        assert!((r.mean - 500.5).abs() < 1e-9);
    }
}
