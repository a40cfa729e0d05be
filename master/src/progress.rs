//! Progress of a run on stderr (indicatif): simulated time, share done, the
//! real-time factor and the time left. Drawn only on a terminal: piped or in
//! CI it prints nothing, so logs stay clean.

use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

pub(crate) struct Progress {
    bar: Option<ProgressBar>,
    start: f64,
    h: f64,
}

impl Progress {
    /// A bar over `steps` communication steps of `h` from `start`; hidden
    /// when `on` is false or stderr is not a terminal.
    pub fn new(on: bool, start: f64, h: f64, steps: u64) -> Progress {
        let target = ProgressDrawTarget::stderr_with_hz(5);
        let bar = (on && !target.is_hidden()).then(|| {
            let bar = ProgressBar::with_draw_target(Some(steps), target);
            bar.set_style(
                ProgressStyle::with_template(
                    "  {bar:30} {percent:>3} %  t = {msg} s  {elapsed_precise} (left {eta})",
                )
                .expect("a valid template"),
            );
            bar
        });
        Progress { bar, start, h }
    }

    /// After `done` steps, `wall` into the loop (called every few hundred steps).
    pub fn update(&self, done: u64, wall: Duration) {
        if let Some(bar) = &self.bar {
            bar.set_position(done);
            bar.set_message(self.message(done, wall));
        }
    }

    pub fn finish(&self, done: u64, wall: Duration, ok: bool) {
        if let Some(bar) = &self.bar {
            bar.set_position(done);
            let end = if ok { "" } else { "  <- stopped" };
            bar.abandon_with_message(format!("{}{end}", self.message(done, wall)));
        }
    }

    fn message(&self, done: u64, wall: Duration) -> String {
        let simulated = done as f64 * self.h;
        let rtf = simulated / wall.as_secs_f64().max(1e-9);
        format!("{:.3} ({rtf:.0}x real time)", self.start + simulated)
    }
}
