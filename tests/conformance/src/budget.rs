//! Iteration counts. The defaults keep `cargo test -p aiauv-conformance
//! --release` well under two minutes on two cores; tests/valgrind.sh sets
//! `AIAUV_CONFORMANCE_QUICK=1` (valgrind runs code 20-50x slower), and
//! `AIAUV_FUZZ_ITERATIONS=N` runs the fuzzer longer.

fn env_usize(name: &str) -> Option<usize> {
    std::env::var(name).ok().and_then(|v| v.trim().parse().ok())
}

/// Under valgrind (reduced counts).
pub fn quick() -> bool {
    std::env::var_os("AIAUV_CONFORMANCE_QUICK").is_some_and(|v| v != "0")
}

/// `normal`, or `reduced` under [`quick`].
pub fn count(normal: usize, reduced: usize) -> usize {
    if quick() { reduced } else { normal }
}

/// Fuzz sequences per FMU.
pub fn fuzz_iterations() -> usize {
    env_usize("AIAUV_FUZZ_ITERATIONS").unwrap_or_else(|| count(2000, 120))
}

/// Seed of the fuzzer (printed on failure, so any failing sequence replays).
pub fn fuzz_seed() -> u64 {
    std::env::var("AIAUV_FUZZ_SEED")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0x5EED_A1A0)
}
