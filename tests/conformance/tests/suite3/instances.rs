//! Many FMI 3.0 instances and threads, as the 2.0 suite does: 32 instances
//! in one process stepped round-robin (with an instance of the other FMU in
//! between) each give the run they give alone; 4 threads x 4 instances
//! (both FMUs), released at once, match their runs alone bit for bit; an
//! instance moves between threads; fmi3FreeInstance in every state without
//! fmi3Terminate, and instantiate/free in a loop (valgrind sees any leak).

use aiauv_conformance::budget;
use aiauv_conformance::fmi3::*;
use aiauv_conformance::parallel;

use crate::{H, STATES, bring_to};

/// The outputs of `steps` driven steps of a fresh instance alone.
fn alone(fmu: &'static Fmu3, scale: f64, steps: usize) -> Vec<Vec<u64>> {
    Inst3::up(fmu).run_scaled(0.0, H, 0, steps, scale)
}

#[test]
fn many_instances_in_one_process_are_independent() {
    const N: usize = 32;
    let n = budget::count(50, 5);
    let fmus = fmus3();
    for fmu in fmus {
        let other_fmu = fmus.iter().find(|f| f.id != fmu.id).unwrap();
        let mut other = Inst3::up(other_fmu);
        let mut insts: Vec<Inst3> = (0..N).map(|_| Inst3::up(fmu)).collect();
        let scale = |k: usize| 0.25 + k as f64 / N as f64;
        let mut outs = vec![Vec::new(); N];
        for step in 0..n {
            for (k, i) in insts.iter_mut().enumerate() {
                i.drive_scaled(step, scale(k));
            }
            for i in &mut insts {
                let (s, _) = i.step(step as f64 * H, H);
                assert_eq!(s, OK, "{}: {:?}", fmu.id, i.log.take());
            }
            other.run(step as f64 * H, H, step, 1);
            for (k, i) in insts.iter_mut().enumerate() {
                outs[k].push(i.outputs());
            }
        }
        for (k, out) in outs.iter().enumerate() {
            assert_eq!(
                &alone(fmu, scale(k), n),
                out,
                "{}: instance {k} of {N} differs from its run alone",
                fmu.id
            );
        }
        // Freeing some does not disturb the others.
        insts.truncate(N / 2);
        let after = insts[0].run_scaled(n as f64 * H, H, n, 3, scale(0));
        assert_eq!(
            alone(fmu, scale(0), n + 3)[n..],
            after[..],
            "{}: after freeing half of the instances",
            fmu.id
        );
    }
}

#[test]
fn instances_driven_from_several_threads_match_their_runs_alone() {
    const THREADS: usize = 4;
    const PER_THREAD: usize = 4;
    let n = budget::count(100, 10);
    let fmus = fmus3();
    let scale = |id: usize| 0.5 + id as f64 / 16.0;
    let results = parallel::in_threads(
        THREADS,
        PER_THREAD,
        n,
        |id| Inst3::up(&fmus[id % fmus.len()]),
        |i, id, k| i.run_scaled(k as f64 * H, H, k, 1, scale(id)).concat(),
    );
    for (id, i, out) in &results {
        let reference = alone(i.fmu, scale(*id), n).concat();
        assert_eq!(
            &reference, out,
            "{}: instance {id} driven from a thread",
            i.fmu.id
        );
    }
    assert_eq!(results.len(), THREADS * PER_THREAD);
    eprintln!(
        "FMI 3.0 threads: {THREADS} threads x {PER_THREAD} instances x {n} steps, bit-identical to runs alone"
    );
}

#[test]
fn an_instance_can_move_between_threads() {
    for fmu in fmus3() {
        let n = 10;
        let mut i = Inst3::up(fmu);
        let mut all = i.run(0.0, H, 0, n);
        let (mut i, b) = std::thread::spawn(move || {
            let b = i.run(n as f64 * H, H, n, n);
            (i, b)
        })
        .join()
        .unwrap();
        all.extend(b);
        all.extend(
            std::thread::spawn(move || i.run(2.0 * n as f64 * H, H, 2 * n, n))
                .join()
                .unwrap(),
        );
        assert_eq!(
            alone(fmu, 1.0, 3 * n),
            all,
            "{}: moved between threads",
            fmu.id
        );
    }
}

#[test]
fn free_instance_without_terminate_in_every_state() {
    for fmu in fmus3() {
        for state in STATES {
            // An FMU state taken and freed in `state`, then the instance
            // freed there, without fmi3Terminate.
            let mut i = bring_to(fmu, state);
            let st = i.get_state();
            i.free_state(st);
            drop(i);
        }
        // SAFETY: fmi3FreeInstance(NULL) does nothing.
        unsafe { (fmu.api.free_instance)(std::ptr::null_mut()) };
        for _ in 0..budget::count(200, 20) {
            drop(Inst3::new(fmu));
        }
    }
}
