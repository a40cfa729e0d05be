//! Instances: fmi2Reset reruns bit-identically, many instances in one
//! process are independent, instances driven from several threads at once
//! give exactly the results they give alone, an instance may move between
//! threads, and fmi2FreeInstance works in every state without fmi2Terminate
//! (valgrind checks that it frees everything).

use aiauv_conformance::budget;
use aiauv_conformance::ffi::*;
use aiauv_conformance::fmus::Fmu;
use aiauv_conformance::inst::{Drive, Instance, assert_same_bits, run};
use aiauv_conformance::parallel;
use aiauv_conformance::standard::State;

use super::*;

fn steps() -> usize {
    budget::count(200, 20)
}

/// The run an instance with input scale `scale` gives alone.
fn alone(fmu: &'static Fmu, scale: f64, steps: usize) -> Vec<u64> {
    let inst = Instance::new(fmu);
    inst.init();
    run(&inst, &Drive::new(fmu), scale, 0, steps, h(fmu))
}

#[test]
fn reset_then_a_second_run_is_bit_identical() {
    each_fmu(|fmu| {
        let n = steps();
        let inst = Instance::new(fmu);
        inst.init();
        let first = run(&inst, &Drive::new(fmu), 1.0, 0, n, h(fmu));
        // Reset from stepComplete, from terminated and from error.
        for how in ["stepComplete", "terminated", "error"] {
            match how {
                "terminated" => assert_eq!(inst.terminate(), OK),
                "error" => assert_eq!(inst.exit(), ERROR),
                _ => {}
            }
            assert_eq!(inst.reset(), OK, "{}: reset from {how}", fmu.id);
            assert_eq!(probe_state(&inst), State::Instantiated);
            inst.init();
            let again = run(&inst, &Drive::new(fmu), 1.0, 0, n, h(fmu));
            assert_same_bits(
                fmu,
                &first,
                &again,
                &format!("second run after fmi2Reset from {how}"),
            );
        }
        // Reset also restores the start values of parameters a master changed.
        let p = fmu
            .md
            .of(aiauv_conformance::md::BaseType::Real)
            .find(|v| v.causality == "parameter" && v.variability == "fixed")
            .unwrap();
        let start = p.start_real().unwrap();
        assert_eq!(inst.reset(), OK);
        assert_eq!(inst.set_real(&p.name, start * 1.01 + 0.01), OK);
        assert_eq!(inst.reset(), OK);
        inst.init();
        assert_eq!(
            inst.get_real(&p.name),
            (OK, start),
            "{}: fmi2Reset must restore `{}`",
            fmu.id,
            p.name
        );
        let again = run(&inst, &Drive::new(fmu), 1.0, 0, n, h(fmu));
        assert_same_bits(
            fmu,
            &first,
            &again,
            "run after a parameter change and fmi2Reset",
        );
    });
}

#[test]
fn many_instances_in_one_process_are_independent() {
    const N: usize = 32;
    let n = budget::count(50, 5);
    each_fmu(|fmu| {
        let drive = Drive::new(fmu);
        let h = h(fmu);
        // 32 instances with different inputs, stepped round-robin, each with
        // its own copy of the inputs, interleaved with instances of the other FMU.
        let insts: Vec<Instance> = (0..N).map(|_| Instance::new(fmu)).collect();
        let other_fmu = super::fmus().iter().find(|f| f.id != fmu.id).unwrap();
        let other = Instance::new(other_fmu);
        other.init();
        let other_drive = Drive::new(other_fmu);
        for i in &insts {
            i.init();
        }
        let scale = |k: usize| 0.25 + k as f64 / N as f64;
        let mut outs = vec![Vec::new(); N];
        for step in 0..n {
            for (k, inst) in insts.iter().enumerate() {
                assert_eq!(
                    inst.set_reals(&drive.vrs, &drive.inputs(step, scale(k))),
                    OK
                );
            }
            for inst in &insts {
                assert_eq!(
                    inst.do_step(step as f64 * h, h),
                    OK,
                    "{}: {:?}",
                    fmu.id,
                    inst.log.texts()
                );
            }
            run(&other, &other_drive, 1.0, step, 1, h);
            for (k, inst) in insts.iter().enumerate() {
                outs[k].extend(inst.output_bits());
            }
        }
        for (k, out) in outs.iter().enumerate() {
            assert_same_bits(
                fmu,
                &alone(fmu, scale(k), n),
                out,
                &format!("instance {k} of {N} vs alone"),
            );
        }
        // Freeing some does not disturb the others.
        let mut insts = insts;
        insts.truncate(N / 2);
        let after = run(&insts[0], &drive, scale(0), n, 3, h);
        let reference = alone(fmu, scale(0), n + 3);
        assert_same_bits(
            fmu,
            &reference[reference.len() - after.len()..],
            &after,
            "after freeing half of the instances",
        );
    });
}

/// 4 threads x 4 instances (both FMUs in every thread), all released at once
/// by a barrier, each instance with its own inputs: every output of every
/// step equals the instance's run alone, bit for bit.
#[test]
fn instances_driven_from_several_threads_match_their_runs_alone() {
    const THREADS: usize = 4;
    const PER_THREAD: usize = 4;
    let n = budget::count(100, 10);
    let fmus = super::fmus();
    let scale = |id: usize| 0.5 + id as f64 / 16.0;
    let results = parallel::in_threads(
        THREADS,
        PER_THREAD,
        n,
        |id| {
            let inst = Instance::new(&fmus[id % fmus.len()]);
            inst.init();
            inst
        },
        |inst, id, step| run(inst, &Drive::new(inst.fmu), scale(id), step, 1, h(inst.fmu)),
    );
    let mut checked = 0;
    for (id, inst, out) in results {
        let fmu = inst.fmu;
        assert_same_bits(
            fmu,
            &alone(fmu, scale(id), n),
            &out,
            &format!("instance {id} driven from a thread"),
        );
        checked += 1;
    }
    assert_eq!(checked, THREADS * PER_THREAD);
    eprintln!(
        "threads: {THREADS} threads x {PER_THREAD} instances x {n} steps, bit-identical to runs alone"
    );
}

/// An instance created in one thread, stepped in another, then in a third
/// (never concurrently), continues exactly as if it had stayed.
#[test]
fn an_instance_can_move_between_threads() {
    each_fmu(|fmu| {
        let n = 10;
        let inst = Instance::new(fmu);
        inst.init();
        let a = run(&inst, &Drive::new(fmu), 1.0, 0, n, h(fmu));
        let (inst, b) = std::thread::spawn(move || {
            let b = run(&inst, &Drive::new(inst.fmu), 1.0, n, n, h(inst.fmu));
            (inst, b)
        })
        .join()
        .unwrap();
        let c = std::thread::spawn(move || {
            run(&inst, &Drive::new(inst.fmu), 1.0, 2 * n, n, h(inst.fmu))
        })
        .join()
        .unwrap();
        let all: Vec<u64> = a.into_iter().chain(b).chain(c).collect();
        assert_same_bits(fmu, &alone(fmu, 1.0, 3 * n), &all, "moved between threads");
    });
}

/// Some masters never call fmi2Terminate; some free right after
/// instantiating, or in the middle of initialization. Every state is freed
/// cleanly (under valgrind: without leaks).
#[test]
fn free_instance_without_terminate_in_every_state() {
    each_fmu(|fmu| {
        for state in State::REACHABLE {
            let Some(mut b) = bring_to(fmu, state) else {
                continue;
            };
            for s in [&mut b.saved, &mut b.spare] {
                b.inst
                    .free_state(std::mem::replace(s, std::ptr::null_mut()));
            }
            unsafe { (fmu.api.free_instance)(b.inst.c) };
            b.inst.c = std::ptr::null_mut();
        }
        // Null is ignored.
        unsafe { (fmu.api.free_instance)(std::ptr::null_mut()) };
        // Instantiate and free in a loop: nothing accumulates (valgrind's leak
        // check sees every one).
        for _ in 0..budget::count(200, 20) {
            let inst = Instance::new(fmu);
            drop(inst);
        }
    });
}
