//! The configuration sensor behind `xi_measured`: what a navigation and joint-encoder suite
//! would report of xi, at the communication points.
//!
//! The chain, in this order, for element i at the communication point t (t0 the start time,
//! h the step):
//!
//! ```text
//! 1. latency:       x_i   = xi_i(t_d), t_d the latest communication point <= t - xi_latency
//!                           (the start state while t - xi_latency < t0)
//! 2. errors:        e_i   = xi_bias[i] + b_i(t) + xi_noise_std[i] * n_i,  n_i ~ N(0, 1) white
//!                   b_i   first-order Gauss-Markov drift of std xi_drift_std[i], correlation
//!                         time xi_drift_time (exact: b <- exp(-h/T) b + std sqrt(1 - exp(-2h/T)) w)
//! 3. quantisation:  y_i   = Q_i(x_i + e_i),  Q_i(x) = xi_quantum[i] * round(x / xi_quantum[i])
//! 4. sampling:      xi_measured[i] = y_i if channel i takes a sample at t and the step is not
//!                   dropped, else the last value (held)
//! ```
//!
//! Why this order: the delay line holds the true state (what the sensor saw when it sampled);
//! the errors are those of the sensor's reading, quantisation is the reading's last stage
//! (the encoder's or the output word's resolution), and what leaves the sensor is sampled and
//! held by the receiver. The errors are independent of the state, so applying them after the
//! delay rather than before has the same statistics; the sample instants are the instants a
//! reading arrives (the reading of the true state xi_latency before them).
//!
//! Sampling: channel i with `xi_sample_period[i]` = P > 0 takes a sample at the first
//! communication point at or after each instant t0 + j P (j = 0, 1, ...), within 1e-9 x
//! max(|t|, 1) (the tolerance the export layer compares communication points with), and holds
//! it until the next; with P = 0 (the default) or P <= h every step samples. A sample due at a
//! dropped step (probability `xi_dropout_probability`, the whole vector) is lost: the channel
//! holds until its next instant.
//!
//! A zero bias, drift or standard deviation is skipped rather than added, so the default
//! parameters give `xi_measured == xi` bit for bit (`-0.0 + 0.0` would be `+0.0`).
//!
//! Determinism: the noise generator is [`SplitMix64`] started at the 32 bits of `noise_seed`.
//! Every sample draws, in this order and whatever the parameters, one uniform (dropout: dropped
//! if it is below the probability) and seven polar-method normal pairs (n_1 .. n_14), so a
//! sample's noise depends on the seed and the sample's index only. The drift has its own
//! generator, started at the same 32 bits with the top bit set (2^63 draws apart in the
//! SplitMix64 sequence, so the two never overlap): seven normal pairs at the start (the
//! stationary start b_i(t0) = xi_drift_std[i] * w_i) and seven per step, whenever any drift
//! std is not zero, so turning the drift on leaves the white noise's realisation unchanged.
//! The generators, the drift, the next sample instants, the start time, the delay line and the
//! last measured value are the sensor's whole state (part of the FMU state, serialised).

use aiauv_dynamics::rng::SplitMix64;
use fmi2_export::{ModelError, Values};

use crate::variables::vr;

mod delay;

pub use delay::{DelayLine, LATENCY_STEPS_MAX, too_long};

/// Number of measured elements (xi).
pub const N: usize = 14;

/// XOR-ed into the seed for the drift's generator: the top bit, 2^63 draws away from the
/// noise generator's state in the SplitMix64 sequence.
const DRIFT_STREAM: u64 = 1 << 63;

/// `x` rounded to the nearest multiple of `q > 0` (halves away from zero). When `x / q` is at
/// least 2^53 in magnitude the grid is finer than half an ulp of `x`, so `x` itself is the
/// nearest double to its nearest multiple and is returned (this also keeps a subnormal `q`
/// from overflowing `x / q`).
pub fn quantise(x: f64, q: f64) -> f64 {
    const EXACT: f64 = 9_007_199_254_740_992.0; // 2^53
    let n = (x / q).round();
    if n.abs() < EXACT { n * q } else { x }
}

/// The tolerance communication points are compared with (as the export layer does).
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// The sensor parameters, read from the FMU's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorParams {
    pub noise_std: [f64; N],
    pub bias: [f64; N],
    pub quantum: [f64; N],
    pub dropout_probability: f64,
    pub seed: i32,
    /// Sample-and-hold period per channel [s]; 0 = every step.
    pub sample_period: [f64; N],
    /// Latency [s] of every channel.
    pub latency: f64,
    /// Stationary standard deviation of the Gauss-Markov drift, per channel.
    pub drift_std: [f64; N],
    /// Correlation time of the drift [s].
    pub drift_time: f64,
}

/// The first element of `xs` that is not `ok`, as the error naming it.
fn check_each(
    name: &str,
    xs: &[f64; N],
    ok: fn(f64) -> bool,
    what: &str,
) -> Result<(), ModelError> {
    match xs.iter().position(|&x| !ok(x)) {
        Some(i) => Err(ModelError::Error(format!(
            "{name}[{}] = {}, expected {what}",
            i + 1,
            xs[i]
        ))),
        None => Ok(()),
    }
}

fn non_negative(x: f64) -> bool {
    x.is_finite() && x >= 0.0
}

impl SensorParams {
    /// The parameters as the values hold them (not checked: see [`SensorParams::check`]).
    pub fn from_values(values: &Values) -> SensorParams {
        let r = &values.real;
        let arr = |at: usize| -> [f64; N] { std::array::from_fn(|i| r[at + i]) };
        SensorParams {
            noise_std: arr(vr::XI_NOISE_STD),
            bias: arr(vr::XI_BIAS),
            quantum: arr(vr::XI_QUANTUM),
            dropout_probability: r[vr::XI_DROPOUT_PROBABILITY],
            seed: values.integer[vr::NOISE_SEED],
            sample_period: arr(vr::XI_SAMPLE_PERIOD),
            latency: r[vr::XI_LATENCY],
            drift_std: arr(vr::XI_DRIFT_STD),
            drift_time: r[vr::XI_DRIFT_TIME],
        }
    }

    /// Writes the parameters into `values` (the inverse of [`SensorParams::from_values`]).
    pub fn write(&self, values: &mut Values) {
        let r = &mut values.real;
        r[vr::XI_NOISE_STD..vr::XI_NOISE_STD + N].copy_from_slice(&self.noise_std);
        r[vr::XI_BIAS..vr::XI_BIAS + N].copy_from_slice(&self.bias);
        r[vr::XI_QUANTUM..vr::XI_QUANTUM + N].copy_from_slice(&self.quantum);
        r[vr::XI_DROPOUT_PROBABILITY] = self.dropout_probability;
        r[vr::XI_SAMPLE_PERIOD..vr::XI_SAMPLE_PERIOD + N].copy_from_slice(&self.sample_period);
        r[vr::XI_LATENCY] = self.latency;
        r[vr::XI_DRIFT_STD..vr::XI_DRIFT_STD + N].copy_from_slice(&self.drift_std);
        r[vr::XI_DRIFT_TIME] = self.drift_time;
        values.integer[vr::NOISE_SEED] = self.seed;
    }

    /// No noise at all: every sample is xi exactly.
    pub fn none() -> SensorParams {
        SensorParams {
            noise_std: [0.0; N],
            bias: [0.0; N],
            quantum: [0.0; N],
            dropout_probability: 0.0,
            seed: 0,
            sample_period: [0.0; N],
            latency: 0.0,
            drift_std: [0.0; N],
            drift_time: 0.0,
        }
    }

    /// Whether any channel drifts.
    fn drifts(&self) -> bool {
        self.drift_std.iter().any(|&s| s != 0.0)
    }

    /// The ranges fmi2SetReal does not enforce (it refuses NaN and what is below a declared
    /// minimum, not an infinity), and the ones between parameters: standard deviations,
    /// biases, quanta, periods and the latency must be finite, the drift's correlation time
    /// positive when a channel drifts. The latency's bound in steps is checked at the first step,
    /// when the step size is known ([`Sensor::step`]).
    pub fn check(&self) -> Result<(), ModelError> {
        let std = "a finite standard deviation >= 0";
        check_each("xi_noise_std", &self.noise_std, non_negative, std)?;
        check_each("xi_bias", &self.bias, f64::is_finite, "a finite bias")?;
        let quantum = "a finite quantum >= 0 (0 = none)";
        check_each("xi_quantum", &self.quantum, non_negative, quantum)?;
        let p = self.dropout_probability;
        if !(0.0..=1.0).contains(&p) {
            return Err(ModelError::Error(format!(
                "xi_dropout_probability = {p}, expected a probability in [0, 1]"
            )));
        }
        let period = "a finite sample period >= 0 s (0 = every step)";
        check_each(
            "xi_sample_period",
            &self.sample_period,
            non_negative,
            period,
        )?;
        let l = self.latency;
        if !non_negative(l) {
            return Err(ModelError::Error(format!(
                "xi_latency = {l}, expected a finite latency >= 0 s (at most {LATENCY_STEPS_MAX} \
                 communication steps)"
            )));
        }
        check_each("xi_drift_std", &self.drift_std, non_negative, std)?;
        let tc = self.drift_time;
        if !non_negative(tc) || (self.drifts() && tc <= 0.0) {
            return Err(ModelError::Error(format!(
                "xi_drift_time = {tc}, expected a finite correlation time > 0 s when an \
                 xi_drift_std is not 0 (and >= 0 otherwise)"
            )));
        }
        Ok(())
    }
}

/// Seven polar-method normal pairs: 14 independent standard normals.
fn normals(rng: &mut SplitMix64) -> [f64; N] {
    let mut w = [0.0; N];
    for k in 0..N / 2 {
        (w[2 * k], w[2 * k + 1]) = rng.normal_pair();
    }
    w
}

/// The sensor's state: its generators, drift, sampling and delay line and the last measured
/// value.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensor {
    rng: SplitMix64,
    measured: [f64; N],
    drift_rng: SplitMix64,
    /// The drift b_i now.
    drift: [f64; N],
    /// Per channel with a sample period P, the index j of its next sample instant t0 + j P.
    next_sample: [f64; N],
    /// The start time t0, known from the first step on (exit of initialisation has no time).
    start_time: Option<f64>,
    delay: DelayLine,
    /// `xi_latency`, for what a saved state must keep of the delay line (a parameter, not
    /// saved: restored from the instance's values).
    latency: f64,
}

impl Sensor {
    /// The sensor at the start (exit of initialisation), with the first sample (index 0, never
    /// dropped, every channel) taken from the start state `xi`, the drift from its stationary
    /// distribution.
    pub fn start(xi: &[f64], p: &SensorParams) -> Sensor {
        let seed = u64::from(p.seed as u32);
        let mut s = Sensor {
            rng: SplitMix64::new(seed),
            measured: [0.0; N],
            drift_rng: SplitMix64::new(seed ^ DRIFT_STREAM),
            drift: [0.0; N],
            next_sample: [1.0; N],
            start_time: None,
            delay: DelayLine::start(xi),
            latency: p.latency,
        };
        if p.drifts() {
            let w = normals(&mut s.drift_rng);
            for ((b, &std), w) in s.drift.iter_mut().zip(&p.drift_std).zip(w) {
                if std != 0.0 {
                    *b = std * w;
                }
            }
        }
        // The start sample's dropout draw is made too (it is never dropped).
        let (_, noise) = s.draw(p);
        for i in 0..N {
            s.measured[i] = s.reading(i, xi[i], noise[i], p);
        }
        s
    }

    /// The last measured value.
    pub fn measured(&self) -> &[f64; N] {
        &self.measured
    }

    /// The drift now (the Gauss-Markov errors b_i).
    pub fn drift(&self) -> &[f64; N] {
        &self.drift
    }

    /// The dropout draw and the white noise of one sample.
    fn draw(&mut self, p: &SensorParams) -> (bool, [f64; N]) {
        let dropped = self.rng.uniform() < p.dropout_probability;
        (dropped, normals(&mut self.rng))
    }

    /// Element i of a reading of the true value `x` (stages 2 and 3 of the chain).
    fn reading(&self, i: usize, x: f64, noise: f64, p: &SensorParams) -> f64 {
        let mut y = x;
        if p.bias[i] != 0.0 {
            y += p.bias[i];
        }
        if p.drift_std[i] != 0.0 {
            y += self.drift[i];
        }
        if p.noise_std[i] != 0.0 {
            y += p.noise_std[i] * noise;
        }
        if p.quantum[i] > 0.0 {
            y = quantise(y, p.quantum[i]);
        }
        y
    }

    /// The drift over a step of `h`, discretised exactly: b <- a b + std sqrt(1 - a^2) w,
    /// a = exp(-h/T) (1 - a^2 as -expm1(-2h/T), accurate for h << T).
    fn advance_drift(&mut self, h: f64, p: &SensorParams) {
        if !p.drifts() {
            return;
        }
        let w = normals(&mut self.drift_rng);
        let a = (-h / p.drift_time).exp();
        let g = (-(-2.0 * h / p.drift_time).exp_m1()).sqrt();
        for ((b, &std), w) in self.drift.iter_mut().zip(&p.drift_std).zip(w) {
            if std != 0.0 {
                *b = a * *b + std * g * w;
            }
        }
    }

    /// Whether channel i, of sample period `period`, takes a sample at `elapsed` since the
    /// start (and if so, its next instant).
    fn due(&mut self, i: usize, elapsed: f64, tol: f64, period: f64) -> bool {
        if period == 0.0 {
            return true;
        }
        let next = self.next_sample[i];
        if elapsed < next * period - tol {
            return false;
        }
        // The first instant after this point (several may have passed in a long step).
        self.next_sample[i] = (((elapsed + tol) / period).floor() + 1.0).max(next + 1.0);
        true
    }

    /// The sample at the end of the step from `t` by `h`, of the true state `xi` there. An
    /// error (the latency reaches past the delay line) may leave the sensor part-way: the
    /// export layer restores the model from its doStep backup.
    pub fn step(&mut self, t: f64, h: f64, xi: &[f64], p: &SensorParams) -> Result<(), ModelError> {
        let t0 = match self.start_time {
            Some(t0) => t0,
            None => {
                // The first step: the step size the master runs with bounds the latency.
                let longest = LATENCY_STEPS_MAX as f64 * h;
                if p.latency > longest + time_tolerance(t) {
                    return Err(too_long(p.latency, longest));
                }
                self.start_time = Some(t);
                t
            }
        };
        let end = t + h;
        let tol = time_tolerance(end);
        let elapsed = end - t0;
        self.delay.push(elapsed, xi);
        let delayed = *self.delay.delayed(elapsed, p.latency, tol)?;
        self.advance_drift(h, p);
        let (dropped, noise) = self.draw(p);
        for i in 0..N {
            if self.due(i, elapsed, tol, p.sample_period[i]) && !dropped {
                self.measured[i] = self.reading(i, delayed[i], noise[i], p);
            }
        }
        Ok(())
    }

    /// Number of f64 words of [`Sensor::serialize`] before the delay line.
    pub const FIXED_WORDS: usize = 2 + N + 2 + N + N + 2;

    /// Number of f64 words of a serialized sensor that starts `data`: [`Sensor::FIXED_WORDS`]
    /// and the delay line's (its entry count checked), or an error if `data` is too short to
    /// tell.
    pub fn words(data: &[f64]) -> Result<usize, ModelError> {
        let at = Self::FIXED_WORDS;
        let m = match data.get(at) {
            Some(_) => DelayLine::entries(&data[at..])?,
            None => 1,
        };
        Ok(at + DelayLine::words(m))
    }

    /// The noise generator's state as two 32-bit halves (exact in f64, always finite), the last
    /// measured value, the drift generator's state (two halves), the drift, the next sample
    /// indices, whether the start time is known (0/1) and the start time (0 if not), then the
    /// delay line's entries the latency can still need ([`DelayLine::serialize`]: 2 + 15
    /// words without latency, at most 3842).
    pub fn serialize(&self, out: &mut Vec<f64>) {
        let halves = |out: &mut Vec<f64>, s: u64| {
            out.push((s >> 32) as f64);
            out.push((s & 0xFFFF_FFFF) as f64);
        };
        halves(out, self.rng.state());
        out.extend_from_slice(&self.measured);
        halves(out, self.drift_rng.state());
        out.extend_from_slice(&self.drift);
        out.extend_from_slice(&self.next_sample);
        out.push(f64::from(u8::from(self.start_time.is_some())));
        out.push(self.start_time.unwrap_or(0.0));
        self.delay.serialize(self.latency, out);
    }

    /// Inverse of [`Sensor::serialize`] (`data` has [`Sensor::words`] finite words), for an
    /// instance whose `xi_latency` is `latency`.
    pub fn deserialize(data: &[f64], latency: f64) -> Result<Sensor, ModelError> {
        let bad = |k: usize, what: &str| {
            ModelError::Error(format!(
                "plant state: sensor word {k} is {}, expected {what}",
                data[k]
            ))
        };
        let half = |k: usize| -> Result<u64, ModelError> {
            let x = data[k];
            if x.fract() == 0.0 && (0.0..4_294_967_296.0).contains(&x) {
                Ok(x as u64)
            } else {
                Err(bad(k, "an integer in [0, 2^32) (a generator's half)"))
            }
        };
        let generator = |k: usize| -> Result<SplitMix64, ModelError> {
            Ok(SplitMix64::new((half(k)? << 32) | half(k + 1)?))
        };
        let arr = |at: usize| -> [f64; N] { std::array::from_fn(|i| data[at + i]) };
        const DRIFT_RNG: usize = 2 + N;
        const NEXT: usize = DRIFT_RNG + 2 + N;
        const TIMED: usize = NEXT + N;
        if let Some(i) = (0..N).find(|&i| {
            let j = data[NEXT + i];
            !(j.fract() == 0.0 && (1.0..9.007_199_254_740_992e15).contains(&j))
        }) {
            return Err(bad(NEXT + i, "a sample index, an integer >= 1"));
        }
        let start_time = match data[TIMED] {
            0.0 => None,
            1.0 => Some(data[TIMED + 1]),
            _ => return Err(bad(TIMED, "0 or 1 (start time known)")),
        };
        Ok(Sensor {
            rng: generator(0)?,
            measured: arr(2),
            drift_rng: generator(DRIFT_RNG)?,
            drift: arr(DRIFT_RNG + 2),
            next_sample: arr(NEXT),
            start_time,
            delay: DelayLine::deserialize(&data[TIMED + 2..])?,
            latency,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantise_rounds_to_the_nearest_multiple() {
        assert_eq!(quantise(0.26, 0.5), 0.5);
        assert_eq!(quantise(-0.74, 0.5), -0.5);
        assert_eq!(quantise(0.25, 0.5), 0.5, "halves away from zero");
        assert_eq!(quantise(3.0, 1.0), 3.0);
        assert_eq!(
            quantise(1.0, 5e-324),
            1.0,
            "a grid finer than an ulp keeps x"
        );
        assert_eq!(quantise(1e300, 1e-300), 1e300);
    }

    #[test]
    fn serialized_sensor_round_trips_bit_for_bit() {
        let p = SensorParams {
            noise_std: [0.1; N],
            seed: -7,
            ..SensorParams::none()
        };
        let mut s = Sensor::start(&[1.0; N], &p);
        s.step(0.0, 1e-3, &[2.0; N], &p).unwrap();
        let mut words = Vec::new();
        s.serialize(&mut words);
        assert_eq!(words.len(), Sensor::words(&words).unwrap());
        assert_eq!(words.len(), Sensor::FIXED_WORDS + 2 + 15);
        let mut back = Sensor::deserialize(&words, p.latency).unwrap();
        let mut again = Vec::new();
        back.serialize(&mut again);
        assert_eq!(again, words);
        // The delay line keeps only the newest entry without latency: the same sensor on.
        back.step(1e-3, 1e-3, &[3.0; N], &p).unwrap();
        s.step(1e-3, 1e-3, &[3.0; N], &p).unwrap();
        assert_eq!(back.measured(), s.measured());
        let mut bad = words.clone();
        bad[0] = 0.5;
        assert!(Sensor::deserialize(&bad, 0.0).is_err());
        bad[0] = 4_294_967_296.0;
        assert!(Sensor::deserialize(&bad, 0.0).is_err());
    }
}
