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
    /// Points recorded after the start, saturated at SLOTS: the line holds
    /// min(pushes + 1, SLOTS) entries, and the start state is gone once it is SLOTS.
    pushes: usize,
}

impl DelayLine {
    /// The line holding only the start state (time 0).
    pub fn start(xi: &[f64]) -> DelayLine {
        let mut d = DelayLine {
            stamps: [0.0; SLOTS],
            xi: [[0.0; N]; SLOTS],
            newest: 0,
            pushes: 0,
        };
        d.xi[0].copy_from_slice(&xi[..N]);
        d
    }

    /// Records `xi` at `elapsed` [s] since the start (later than every entry).
    pub fn push(&mut self, elapsed: f64, xi: &[f64]) {
        self.newest = (self.newest + 1) % SLOTS;
        self.stamps[self.newest] = elapsed;
        self.xi[self.newest].copy_from_slice(&xi[..N]);
        self.pushes = (self.pushes + 1).min(SLOTS);
    }

    /// The true xi at the latest recorded point at or before `elapsed - latency` (within
    /// `tol`); the start state while `elapsed - latency` is before the start. An error when
    /// that point has already been overwritten (the latency is longer than the
    /// [`LATENCY_STEPS_MAX`] steps the line keeps).
    pub fn delayed(&self, elapsed: f64, latency: f64, tol: f64) -> Result<&[f64; N], ModelError> {
        if latency == 0.0 {
            return Ok(&self.xi[self.newest]);
        }
        let target = elapsed - latency + tol;
        let mut k = self.newest;
        let held = (self.pushes + 1).min(SLOTS);
        for _ in 1..held {
            if self.stamps[k] <= target {
                return Ok(&self.xi[k]);
            }
            k = (k + SLOTS - 1) % SLOTS;
        }
        // k is the oldest entry: the start state if it has not been overwritten yet.
        if self.stamps[k] <= target || self.pushes < SLOTS {
            return Ok(&self.xi[k]);
        }
        Err(too_long(latency, elapsed - self.stamps[k]))
    }

    /// Number of f64 words of [`DelayLine::serialize`].
    pub const WORDS: usize = 2 + SLOTS * (1 + N);

    /// The newest slot, the points recorded (saturated), the stamps, then the entries' xi.
    pub fn serialize(&self, out: &mut Vec<f64>) {
        out.push(self.newest as f64);
        out.push(self.pushes as f64);
        out.extend_from_slice(&self.stamps);
        for x in &self.xi {
            out.extend_from_slice(x);
        }
    }

    /// Inverse of [`DelayLine::serialize`] (`data` has [`DelayLine::WORDS`] finite words).
    pub fn deserialize(data: &[f64]) -> Result<DelayLine, ModelError> {
        let index = |k: usize, range: std::ops::Range<usize>| {
            let x = data[k];
            if x.fract() == 0.0 && x >= range.start as f64 && x < range.end as f64 {
                Ok(x as usize)
            } else {
                Err(ModelError::Error(format!(
                    "plant state: sensor delay line word {k} is {x}, expected an integer in [{}, {})",
                    range.start, range.end
                )))
            }
        };
        let newest = index(0, 0..SLOTS)?;
        let pushes = index(1, 0..SLOTS + 1)?;
        let at = 2 + SLOTS;
        Ok(DelayLine {
            stamps: std::array::from_fn(|k| data[2 + k]),
            xi: std::array::from_fn(|k| std::array::from_fn(|i| data[at + N * k + i])),
            newest,
            pushes,
        })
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
        let mut words = Vec::new();
        d.serialize(&mut words);
        assert_eq!(words.len(), DelayLine::WORDS);
        assert_eq!(DelayLine::deserialize(&words).unwrap(), d);
        words[1] = SLOTS as f64 + 1.0;
        assert!(DelayLine::deserialize(&words).is_err());
    }
}
