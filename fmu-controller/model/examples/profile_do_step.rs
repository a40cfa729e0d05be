//! A fixed number of controller doSteps in the benchmark's scenario, for an
//! instruction-count profile that does not depend on the machine's load:
//!
//! ```text
//! cargo build --profile bench -p aiauv-controller-model --example profile_do_step
//! valgrind --tool=callgrind --toggle-collect='*profile_do_step::measured_steps*' \
//!     target/release/examples/profile_do_step 2000
//! callgrind_annotate --inclusive=yes callgrind.out.<pid>
//! ```
//!
//! (The bench profile is the release one with debug info, for line-level
//! annotation; it builds into `target/release`.) Instructions per doStep =
//! the collected total / the step count. Without valgrind, the wall-clock
//! figure it prints over a few 100 000 steps is a quick A/B between builds.
//! A second argument names a settings preset to profile instead of the
//! defaults (`profile_do_step 2000 real-robot`). A third, `unloading`, starts
//! from a nearly straight body rolled 0.13 rad with a set-point 3 m off, so
//! that the real-robot settings' unloading term runs on every step
//! (`profile_do_step 2000 real-robot unloading`).

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::model::vr;
use aiauv_controller_model::presets::Preset;
use fmi2_export::{Model, Values};

use fmi2_export::logging::Silent;

fn start_values() -> Values {
    fmi2_export::instance::start_values(ControllerModel::info())
}

/// The measured steps (what `--toggle-collect` selects).
#[inline(never)]
fn measured_steps(m: &mut ControllerModel, v: &mut Values, t: &mut f64, n: usize) {
    run_steps(m, v, t, n);
}

fn run_steps(m: &mut ControllerModel, v: &mut Values, t: &mut f64, n: usize) {
    for _ in 0..n {
        m.do_step(v, *t, 1e-3, &mut Silent).unwrap();
        *t += 1e-3;
    }
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the step count, a positive integer"))
        .unwrap_or(2000);
    let mut v = start_values();
    if let Some(name) = std::env::args().nth(2) {
        let preset = Preset::from_name(&name)
            .expect("a preset: real-robot, noisy-measurements or real-sensors");
        v = preset.values(&v);
    }
    let unloading = std::env::args().nth(3).is_some_and(|a| a == "unloading");
    let q = if unloading {
        v.real[vr::XI + 3] = 0.13;
        v.real[vr::EE_SP_POSITION + 1] = 3.0;
        [0.05, -0.04, 0.06, 0.03, -0.05, 0.04, 0.02, -0.03]
    } else {
        [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0]
    };
    v.real[vr::XI + 6..vr::XI + 14].copy_from_slice(&q);
    let mut m = ControllerModel::new();
    m.exit_initialization(&mut v, &mut Silent).unwrap();
    let mut t = 0.0;
    // The benchmark's warm-up: past the first step's start of the reference.
    run_steps(&mut m, &mut v, &mut t, 100);
    let start = std::time::Instant::now();
    measured_steps(&mut m, &mut v, &mut t, n);
    let per_step = start.elapsed().as_secs_f64() / n as f64;
    println!(
        "{n} doSteps, {:.3} us per step (wall clock), tau_thr[1] = {:.6e}",
        per_step * 1e6,
        v.real[vr::TAU_THR]
    );
}
