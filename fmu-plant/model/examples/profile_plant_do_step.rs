//! A fixed number of plant doSteps (1 ms, some thrust), for an instruction-count profile that
//! does not depend on the machine's load, at the defaults or with a sensor grade:
//!
//! ```text
//! cargo build --profile bench -p aiauv-plant-model --example profile_plant_do_step
//! valgrind --tool=callgrind --toggle-collect='*profile_plant_do_step::measured_steps*' \
//!     target/release/examples/profile_plant_do_step 2000 [navigation-grade|mems] [drift]
//! ```
//!
//! Instructions per doStep = the collected total / the step count. A second argument names a
//! plant preset; a third, `drift`, adds a Gauss-Markov drift of 5 mm / 1 mrad (30 s) on every
//! channel, so that every stage of the sensor runs.

use aiauv_plant_model::PlantModel;
use aiauv_plant_model::model::vr;
use aiauv_plant_model::presets::Preset;
use fmi2_export::logging::Silent;
use fmi2_export::{Model, Values};

/// The measured steps (what `--toggle-collect` selects).
#[inline(never)]
fn measured_steps(m: &mut PlantModel, v: &mut Values, t: &mut f64, n: usize) {
    run_steps(m, v, t, n);
}

fn run_steps(m: &mut PlantModel, v: &mut Values, t: &mut f64, n: usize) {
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
    let mut v = fmi2_export::instance::start_values(PlantModel::info());
    if let Some(name) = std::env::args().nth(2) {
        let preset = Preset::from_name(&name).expect("a preset: navigation-grade or mems");
        v = preset.values(&v);
    }
    if std::env::args().nth(3).is_some_and(|a| a == "drift") {
        v.real[vr::XI_DRIFT_STD..vr::XI_DRIFT_STD + 3].fill(5e-3);
        v.real[vr::XI_DRIFT_STD + 3..vr::XI_DRIFT_STD + 14].fill(1e-3);
        v.real[vr::XI_DRIFT_TIME] = 30.0;
    }
    let thrust = [10.0, -8.0, 20.0, 18.0, -5.0, 6.0, 4.0];
    v.real[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(&thrust);
    let mut m = PlantModel::new();
    m.exit_initialization(&mut v, &mut Silent).unwrap();
    let mut t = 0.0;
    // Warm-up outside the measured region (the delay line fills).
    run_steps(&mut m, &mut v, &mut t, 300);
    let start = std::time::Instant::now();
    measured_steps(&mut m, &mut v, &mut t, n);
    let per = start.elapsed().as_secs_f64() / n as f64;
    println!("{n} steps, {:.2} us per doStep (wall clock)", per * 1e6);
}
