//! Instances driven from several threads at once (the FMI 2.0 and 3.0
//! suites): `threads` threads with `per_thread` instances each, created in
//! their thread and all released together by a barrier, then stepped in
//! turn.

use std::sync::Barrier;

/// Instance `id` (0 .. threads x per_thread) is made by `make(id)` in its
/// thread and stepped `steps` times by `step(&mut instance, id, k)`, which
/// returns the output bits of step k. Returns, in order of id, each
/// instance (to free on this thread, or to inspect) and its outputs.
pub fn in_threads<I, M, S>(
    threads: usize,
    per_thread: usize,
    steps: usize,
    make: M,
    step: S,
) -> Vec<(usize, I, Vec<u64>)>
where
    I: Send,
    M: Fn(usize) -> I + Sync,
    S: Fn(&mut I, usize, usize) -> Vec<u64> + Sync,
{
    let barrier = Barrier::new(threads);
    let (make, step, barrier) = (&make, &step, &barrier);
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    let mut mine: Vec<(usize, I, Vec<u64>)> = (0..per_thread)
                        .map(|k| {
                            let id = t * per_thread + k;
                            (id, make(id), Vec::new())
                        })
                        .collect();
                    barrier.wait();
                    for k in 0..steps {
                        for (id, inst, out) in &mut mine {
                            out.extend(step(inst, *id, k));
                        }
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a driving thread panicked"))
            .collect()
    })
}
