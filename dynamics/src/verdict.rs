//! The closed-loop verdict: what "settled", "saturated" and "after settling"
//! mean, defined once for every tier that judges a run of the tracking loop:
//! the controller crate's Rust-loop tests, the Rust master's report and case
//! JSON (and through them the studies), and, mirrored line for line in
//! `tests/python/verdict.py`, the fmpy and libcosim tests (a test there checks
//! that both give the same verdict on the same run).
//!
//! **Settled.** The end effector is inside the band (1 mm position error and
//! 1 mrad orientation error against the set-point, [`SETTLE_POSITION`] and
//! [`SETTLE_ORIENTATION`]) from t_s to the end of the run, *and* it has been
//! there for at least [`SETTLE_DWELL`] (5 s) of recorded time. t_s is the time
//! of the last entry into the band (the first sample if it never left it). The
//! dwell is what makes the verdict mean "arrived and held": without it, a run
//! that crosses the band in its last two samples would count as settled.
//! 5 s is longer than the slowest oscillation the loop shows at rest (the
//! joints' 0.5-2 s modes under the real-robot settings) and short enough for
//! the paper's 20 s scenario, which settles at about 9 s.
//!
//! **Saturated.** A step on which a command reached its limit, counted before
//! any clamp: the caller says what "reached" is. The Rust loop uses the
//! allocation's own clipped flags; a master that sees only a packaged FMU's
//! outputs uses |command| >= the limit, since the allocation clips to exactly
//! the limit (its unclipped solution reaching it exactly has probability 0).
//! Counted over the run, with the time of the last one, and from t_s on.
//!
//! **After settling.** Maxima over t >= t_s; set against the paper's Table 3
//! (after settling) with [`table3_ratios`].

use crate::scenario::TABLE3;

/// Settling band on the end-effector position error [m].
pub const SETTLE_POSITION: f64 = 1e-3;
/// Settling band on the end-effector orientation error [rad].
pub const SETTLE_ORIENTATION: f64 = 1e-3;
/// Least time [s] inside the band, to the end of the run, for a run to be settled.
pub const SETTLE_DWELL: f64 = 5.0;

/// Tracks the entries into and exits from the band, sample by sample, in
/// constant memory.
#[derive(Clone, Copy, Debug, Default)]
pub struct SettleTrack {
    first: Option<f64>,
    last: Option<f64>,
    ever_out: bool,
    last_out: bool,
    entry: Option<f64>,
}

impl SettleTrack {
    /// One sample at time `t`, inside the band or not.
    pub fn push(&mut self, t: f64, inside: bool) {
        self.first.get_or_insert(t);
        self.last = Some(t);
        if inside {
            if self.last_out {
                self.entry = Some(t);
            }
        } else {
            self.ever_out = true;
            self.entry = None;
        }
        self.last_out = !inside;
    }

    /// The time of the last entry into the band, whatever the dwell: the
    /// first sample if none left it; None if the last sample is outside or
    /// the run was cut short (`complete` false) after leaving the band.
    pub fn entry(&self, complete: bool) -> Option<f64> {
        if !self.ever_out {
            return self.first;
        }
        if self.last_out || !complete {
            return None;
        }
        self.entry
    }

    /// t_s: the last entry ([`Self::entry`]) if the band then held for at
    /// least `dwell` seconds of recorded time (a margin of 1e-9 s for the
    /// sum of steps), else None.
    pub fn t_s(&self, complete: bool, dwell: f64) -> Option<f64> {
        let last = self.last?;
        self.entry(complete).filter(|&t| last - t >= dwell - 1e-9)
    }
}

/// The verdict on a run: settling and saturation ([`VerdictTrack::finish`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// Settled at t_s (dwell met), or None.
    pub t_s: Option<f64>,
    /// The last entry into the band even when the dwell was not met (the
    /// run ended too soon after it): for reports that say "entered at".
    pub entered: Option<f64>,
    /// Samples on which a command was at its limit, and the time of the last.
    pub saturated_steps: u64,
    pub last_saturated: Option<f64>,
    /// Of those, the samples from t_s on (0 when not settled).
    pub saturated_after_settling: u64,
    /// Samples seen.
    pub samples: u64,
}

impl Verdict {
    /// Seconds of saturation at sample period `h`.
    pub fn saturated_time(&self, h: f64) -> f64 {
        self.saturated_steps as f64 * h
    }
}

/// Settling and saturation of one run, pushed sample by sample.
#[derive(Clone, Copy, Debug, Default)]
pub struct VerdictTrack {
    settle: SettleTrack,
    samples: u64,
    saturated: u64,
    last_saturated: Option<f64>,
    /// Saturated samples since the last entry into the band.
    saturated_in_band: u64,
}

impl VerdictTrack {
    /// The sample at `t`: end effector inside the band, a command at its limit.
    pub fn push(&mut self, t: f64, inside: bool, saturated: bool) {
        self.settle.push(t, inside);
        self.samples += 1;
        if saturated {
            self.saturated += 1;
            self.last_saturated = Some(t);
        }
        if !inside {
            self.saturated_in_band = 0;
        } else if saturated {
            self.saturated_in_band += 1;
        }
    }

    /// The verdict with dwell [`SETTLE_DWELL`]; `complete` false when the
    /// run stopped early.
    pub fn finish(&self, complete: bool) -> Verdict {
        self.finish_with(complete, SETTLE_DWELL)
    }

    /// The verdict with another dwell [s].
    pub fn finish_with(&self, complete: bool, dwell: f64) -> Verdict {
        let t_s = self.settle.t_s(complete, dwell);
        Verdict {
            t_s,
            entered: self.settle.entry(complete),
            saturated_steps: self.saturated,
            last_saturated: self.last_saturated,
            saturated_after_settling: if t_s.is_some() {
                self.saturated_in_band
            } else {
                0
            },
            samples: self.samples,
        }
    }
}

/// Whether an end-effector error (position [m], orientation [rad]) is in
/// the band; a NaN is outside.
pub fn inside_band(position: f64, orientation: f64) -> bool {
    position <= SETTLE_POSITION && orientation <= SETTLE_ORIENTATION
}

/// After-settling |xi_i - xi_d,i| (x y z phi theta psi q1..q8) over the
/// paper's Table 3 after settling, per DOF.
pub fn table3_ratios(err_after: &[f64; 14]) -> [f64; 14] {
    std::array::from_fn(|i| err_after[i] / TABLE3[i].after)
}

/// The largest of [`table3_ratios`] and its DOF's index (NaN counts as the largest).
pub fn worst_table3_ratio(err_after: &[f64; 14]) -> (usize, f64) {
    let mut worst = (0, f64::NEG_INFINITY);
    for (i, r) in table3_ratios(err_after).into_iter().enumerate() {
        if r.is_nan() {
            return (i, r);
        }
        if r > worst.1 {
            worst = (i, r);
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    fn track(samples: &[(f64, bool, bool)]) -> VerdictTrack {
        let mut v = VerdictTrack::default();
        for &(t, inside, sat) in samples {
            v.push(t, inside, sat);
        }
        v
    }

    /// A run that enters the band 4.9 s before its end is not settled; one
    /// that entered 5 s before is, at its entry; saturation counts from it.
    #[test]
    fn the_dwell_decides() {
        let h = 0.1;
        let run = |entry: f64, end: f64| -> Vec<(f64, bool, bool)> {
            let n = (end / h).round() as usize;
            (0..=n)
                .map(|k| {
                    let t = k as f64 * h;
                    (t, t >= entry - 1e-9, k % 10 == 0)
                })
                .collect()
        };
        let v = track(&run(5.1, 10.0)).finish(true);
        assert_eq!(v.t_s, None);
        assert!((v.entered.unwrap() - 5.1).abs() < 1e-12);
        assert_eq!(v.saturated_after_settling, 0);
        assert_eq!(v.saturated_steps, 11);
        let v = track(&run(5.0, 10.0)).finish(true);
        assert!((v.t_s.unwrap() - 5.0).abs() < 1e-12);
        // Saturated at t = 5, 6, ..., 10.
        assert_eq!(v.saturated_after_settling, 6);
        assert!((v.last_saturated.unwrap() - 10.0).abs() < 1e-12);
        assert!((v.saturated_time(h) - 1.1).abs() < 1e-12);
        // Cut short after leaving the band: not settled, whatever the dwell.
        assert_eq!(track(&run(1.0, 10.0)).finish(false).t_s, None);
    }

    /// Never out: settled at the first sample if the run is long enough;
    /// a late exit restarts the count.
    #[test]
    fn never_out_and_leaving_again() {
        let inside: Vec<_> = (0..=60).map(|k| (k as f64 * 0.1, true, false)).collect();
        assert_eq!(track(&inside).finish(true).t_s, Some(0.0));
        assert_eq!(track(&inside[..40]).finish(true).t_s, None);
        let mut out_late = inside.clone();
        out_late[50].1 = false;
        let v = track(&out_late).finish(true);
        assert_eq!(v.t_s, None);
        assert!((v.entered.unwrap() - 5.1).abs() < 1e-12);
        assert!(!inside_band(f64::NAN, 0.0));
    }

    /// Table 3 itself is ratio 1 everywhere; a NaN error is the worst.
    #[test]
    fn table3_ratio_of_the_paper_is_one() {
        let paper: [f64; 14] = std::array::from_fn(|i| TABLE3[i].after);
        assert!(table3_ratios(&paper).iter().all(|&r| r == 1.0));
        let mut e = paper;
        e[9] *= 3.0;
        assert_eq!(worst_table3_ratio(&e), (9, 3.0));
        e[2] = f64::NAN;
        assert!(worst_table3_ratio(&e).1.is_nan());
    }
}
