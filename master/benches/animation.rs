//! Rendering the default scenario's animation (201 frames, 960 x 440 px):
//! `cargo xtask package-fmu`, then `cargo bench -p aiauv-master --bench
//! animation`. The scenario runs once through the packaged FMUs of
//! target/fmu; the benchmark times the drawing and the GIF encoding.

use std::hint::black_box;

use aiauv_master::animation::{AnimationOptions, AnimationRecord, render};
use aiauv_master::cosim::{RunOptions, run_observed};
use criterion::{Criterion, criterion_group, criterion_main};

fn record() -> AnimationRecord {
    let ssp = aiauv_system::layout::fmu_dir().join(aiauv_system::SSP_FILE);
    let mut run = RunOptions::new(ssp);
    run.progress = false;
    let mut frames = AnimationRecord::new(AnimationOptions::default());
    let o = run_observed(&run, &mut [&mut frames])
        .expect("the default scenario (run `cargo xtask package-fmu` first)");
    assert!(o.failure.is_none(), "{:?}", o.failure);
    frames
}

fn benches(c: &mut Criterion) {
    let frames = record();
    let (bytes, stats) = render(&frames, Some(9.3), Vec::new()).unwrap();
    eprintln!(
        "the default scenario's animation: {} frames, {} x {} px, {} bytes",
        stats.frames,
        stats.size.0,
        stats.size.1,
        bytes.len()
    );
    c.bench_function("render_default_scenario_animation", |b| {
        b.iter(|| render(black_box(&frames), Some(9.3), Vec::new()).unwrap())
    });
}

criterion_group! {
    name = animation;
    config = Criterion::default().sample_size(10);
    targets = benches
}
criterion_main!(animation);
