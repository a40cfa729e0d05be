//! The sensor's latency: a fixed-size ring buffer of the true xi at the last
//! [`LATENCY_STEPS_MAX`] + 1 communication points, each stamped with its time since the
//! start. No allocation: the buffer is part of the model (and of its doStep backup).

use fmi2_export::ModelError;

use super::N;

/// At most this many communication steps of latency: `xi_latency` must be within
/// `LATENCY_STEPS_MAX` steps of the communication points the master takes.
pub const LATENCY_STEPS_MAX: usize = 255;

/// Entries of the ring: the newest point and the `LATENCY_STEPS_MAX` before it.
pub const SLOTS: usize = LATENCY_STEPS_MAX + 1;

/// The true xi at past communication points, oldest overwritten first.
#[derive(Clone, Debug, PartialEq)]
pub struct DelayLine {
    /// Time since the start [s] of each entry.
    stamps: [f64; SLOTS],
    xi: [[f64; N]; SLOTS],
    /// Slot of the newest entry.
    newest: usize,
    /// Entries held (1..=SLOTS): the newest and the `len - 1` slots before it.
    len: usize,
    /// Whether an entry older than the oldest held one was dropped (overwritten, or left out
    /// of a saved state as no longer needed): until then the oldest entry is the start state,
    /// which also stands for every time before the start.
    lost: bool,
}

impl DelayLine {
    /// The line holding only the start state (time 0).
    pub fn start(xi: &[f64]) -> DelayLine {
        let mut d = DelayLine {
            stamps: [0.0; SLOTS],
            xi: [[0.0; N]; SLOTS],
            newest: 0,
            len: 1,
            lost: false,
        };
        d.xi[0].copy_from_slice(&xi[..N]);
        d
    }

    /// Records `xi` at `elapsed` [s] since the start (later than every entry).
    pub fn push(&mut self, elapsed: f64, xi: &[f64]) {
        self.newest = (self.newest + 1) % SLOTS;
        self.stamps[self.newest] = elapsed;
        self.xi[self.newest].copy_from_slice(&xi[..N]);
        if self.len == SLOTS {
            self.lost = true;
        } else {
            self.len += 1;
        }
    }

    /// The slot `back` entries before the newest.
    fn slot(&self, back: usize) -> usize {
        (self.newest + SLOTS - back) % SLOTS
    }

    /// How far back from the newest the latest entry at or before `target` is (`len - 1`,
    /// the oldest, when none is).
    fn back_to(&self, target: f64) -> usize {
        (0..self.len)
            .find(|&b| self.stamps[self.slot(b)] <= target)
            .unwrap_or(self.len - 1)
    }

    /// The true xi at the latest recorded point at or before `elapsed - latency` (within
    /// `tol`); the start state while `elapsed - latency` is before the start. An error when
    /// that point has already been dropped (the latency is longer than the
    /// [`LATENCY_STEPS_MAX`] steps the line keeps).
    pub fn delayed(&self, elapsed: f64, latency: f64, tol: f64) -> Result<&[f64; N], ModelError> {
        if latency == 0.0 {
            return Ok(&self.xi[self.newest]);
        }
        let target = elapsed - latency + tol;
        let k = self.slot(self.back_to(target));
        if self.stamps[k] <= target || !self.lost {
            return Ok(&self.xi[k]);
        }
        Err(too_long(latency, elapsed - self.stamps[k]))
    }

    /// Number of f64 words of [`DelayLine::serialize`] for `entries` entries.
    pub const fn words(entries: usize) -> usize {
        2 + entries * (1 + N)
    }

    /// The entries a later lookup with `latency` can still need: the newest back to the
    /// latest at or before newest - latency (the targets only move forward), or all.
    fn needed(&self, latency: f64) -> usize {
        if latency == 0.0 {
            return 1;
        }
        // A tolerance below the lookups' (1e-9 relative) keeps a superset of what they find.
        let newest = self.stamps[self.newest];
        self.back_to(newest - latency + 1e-12 * newest.max(1.0)) + 1
    }

    /// The entries still needed with `latency` ([`DelayLine::needed`]: one without latency),
    /// as their count m and whether an older one was dropped (0/1), then their stamps and xi,
    /// oldest first: [`DelayLine::words`](m) words, at most 3842.
    pub fn serialize(&self, latency: f64, out: &mut Vec<f64>) {
        let m = self.needed(latency);
        out.push(m as f64);
        out.push(f64::from(u8::from(self.lost || m < self.len)));
        let oldest_first = (0..m).rev().map(|b| self.slot(b));
        out.extend(oldest_first.clone().map(|k| self.stamps[k]));
        for k in oldest_first {
            out.extend_from_slice(&self.xi[k]);
        }
    }

    /// The number of entries of a serialized line (its first word), checked.
    pub fn entries(data: &[f64]) -> Result<usize, ModelError> {
        let m = data[0];
        if m.fract() == 0.0 && (1.0..=SLOTS as f64).contains(&m) {
            Ok(m as usize)
        } else {
            Err(ModelError::Error(format!(
                "plant state: the sensor delay line holds {m} entries, expected an integer in \
                 [1, {SLOTS}]"
            )))
        }
    }

    /// Inverse of [`DelayLine::serialize`] (`data` has [`DelayLine::words`] finite words for
    /// the count it starts with).
    pub fn deserialize(data: &[f64]) -> Result<DelayLine, ModelError> {
        let m = Self::entries(data)?;
        let lost = match data[1] {
            0.0 => false,
            1.0 => true,
            x => {
                return Err(ModelError::Error(format!(
                    "plant state: sensor delay line word 1 is {x}, expected 0 or 1"
                )));
            }
        };
        let mut d = DelayLine::start(&data[2 + m..2 + m + N]);
        d.stamps[..m].copy_from_slice(&data[2..2 + m]);
        for k in 1..m {
            d.xi[k].copy_from_slice(&data[2 + m + N * k..2 + m + N * (k + 1)]);
        }
        if d.stamps[..m].windows(2).any(|w| w[0] >= w[1]) {
            return Err(ModelError::Error(
                "plant state: the sensor delay line's times are not increasing".to_string(),
            ));
        }
        (d.newest, d.len, d.lost) = (m - 1, m, lost);
        Ok(d)
    }
}

/// The error of a latency longer than the line keeps: `kept` [s] is the span it holds.
pub fn too_long(latency: f64, kept: f64) -> ModelError {
    ModelError::Error(format!(
        "xi_latency = {latency} s reaches back past the {LATENCY_STEPS_MAX} communication steps \
         ({kept} s) of past states the sensor keeps: use xi_latency <= {LATENCY_STEPS_MAX} x the \
         communication step size, or longer steps"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delayed_finds_the_point_at_or_before_the_latency_and_refuses_an_overwritten_one() {
        let h = 1e-3;
        let mut d = DelayLine::start(&[0.0; N]);
        assert_eq!(d.delayed(0.0, 0.01, 1e-9).unwrap()[0], 0.0);
        for k in 1..=600 {
            d.push(k as f64 * h, &[k as f64; N]);
            let now = k as f64 * h;
            // Exactly 10 steps back (the start state before that).
            let ten = d.delayed(now, 10.0 * h, 1e-9).unwrap()[0];
            assert_eq!(ten, (k as f64 - 10.0).max(0.0), "k = {k}");
            // 10.5 steps: the point before, 11 steps back.
            let past = d.delayed(now, 10.5 * h, 1e-9).unwrap()[0];
            assert_eq!(past, (k as f64 - 11.0).max(0.0));
            let longest = d.delayed(now, LATENCY_STEPS_MAX as f64 * h, 1e-9).unwrap()[0];
            assert_eq!(longest, (k as f64 - LATENCY_STEPS_MAX as f64).max(0.0));
            let beyond = d.delayed(now, (LATENCY_STEPS_MAX + 1) as f64 * h, 1e-9);
            assert_eq!(beyond.is_err(), k >= SLOTS, "k = {k}");
        }
        // A saved line keeps what a lookup with its latency can still need.
        for (latency, m) in [(0.0, 1), (10.0 * h, 11), (10.5 * h, 12), (1.0, SLOTS)] {
            let mut words = Vec::new();
            d.serialize(latency, &mut words);
            assert_eq!(words.len(), DelayLine::words(m), "latency {latency}");
            let back = DelayLine::deserialize(&words).unwrap();
            let mut again = Vec::new();
            back.serialize(latency, &mut again);
            assert_eq!(again, words);
            let now = 600.0 * h;
            for later in [0.0, 5.0 * h] {
                let (mut a, mut b) = (d.clone(), back.clone());
                if later > 0.0 {
                    a.push(now + later, &[1e3; N]);
                    b.push(now + later, &[1e3; N]);
                }
                assert_eq!(
                    a.delayed(now + later, latency, 1e-9).ok(),
                    b.delayed(now + later, latency, 1e-9).ok()
                );
            }
            words[0] = SLOTS as f64 + 1.0;
            assert!(DelayLine::deserialize(&words).is_err());
        }
    }
}
