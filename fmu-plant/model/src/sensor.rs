//! The configuration sensor behind `xi_measured`: what a navigation and joint-encoder suite
//! would report of xi, sampled once per communication step.
//!
//! For element i of a sample:
//!
//! ```text
//! y_i = Q_i(xi_i + xi_bias[i] + xi_noise_std[i] * n_i),   n_i ~ N(0, 1) independent
//! Q_i(x) = xi_quantum[i] * round(x / xi_quantum[i])        (Q_i(x) = x when xi_quantum[i] = 0)
//! ```
//!
//! and with probability `xi_dropout_probability` the whole sample is dropped: every element
//! holds the last measured value. A zero bias or standard deviation is skipped rather than
//! added, so the default parameters give `xi_measured == xi` bit for bit (`-0.0 + 0.0` would
//! be `+0.0`).
//!
//! Determinism: the generator is [`SplitMix64`] started at the 32 bits of `noise_seed`. Every
//! sample draws, in this order and whatever the parameters, one uniform (dropout: dropped if it
//! is below the probability) and seven polar-method normal pairs (n_1 .. n_14), so a sample's
//! noise depends on the seed and the sample's index only: changing a standard deviation scales
//! the same realisation, and a dropout probability does not shift the noise of later samples.
//! The generator's state and the last measured value are the sensor's whole state (part of
//! the FMU state, serialised with it).

use aiauv_dynamics::rng::SplitMix64;
use fmi2_export::{ModelError, Values};

use crate::variables::vr;

/// Number of measured elements (xi).
pub const N: usize = 14;

/// `x` rounded to the nearest multiple of `q > 0` (halves away from zero). When `x / q` is at
/// least 2^53 in magnitude the grid is finer than half an ulp of `x`, so `x` itself is the
/// nearest double to its nearest multiple and is returned (this also keeps a subnormal `q`
/// from overflowing `x / q`).
pub fn quantise(x: f64, q: f64) -> f64 {
    const EXACT: f64 = 9_007_199_254_740_992.0; // 2^53
    let n = (x / q).round();
    if n.abs() < EXACT { n * q } else { x }
}

/// The sensor parameters, read from the FMU's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorParams {
    pub noise_std: [f64; N],
    pub bias: [f64; N],
    pub quantum: [f64; N],
    pub dropout_probability: f64,
    pub seed: i32,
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
        }
    }

    /// No noise at all: every sample is xi exactly.
    pub fn none() -> SensorParams {
        SensorParams {
            noise_std: [0.0; N],
            bias: [0.0; N],
            quantum: [0.0; N],
            dropout_probability: 0.0,
            seed: 0,
        }
    }

    /// The ranges fmi2SetReal does not enforce (it refuses NaN and what is below a declared
    /// minimum, not an infinity): standard deviations, biases and quanta must be finite.
    pub fn check(&self) -> Result<(), ModelError> {
        let check = |name: &str, xs: &[f64; N], ok: fn(f64) -> bool, what: &str| match xs
            .iter()
            .position(|&x| !ok(x))
        {
            Some(i) => Err(ModelError::Error(format!(
                "{name}[{}] = {}, expected {what}",
                i + 1,
                xs[i]
            ))),
            None => Ok(()),
        };
        let non_negative = |x: f64| x.is_finite() && x >= 0.0;
        check(
            "xi_noise_std",
            &self.noise_std,
            non_negative,
            "a finite standard deviation >= 0",
        )?;
        check("xi_bias", &self.bias, f64::is_finite, "a finite bias")?;
        check(
            "xi_quantum",
            &self.quantum,
            non_negative,
            "a finite quantum >= 0 (0 = none)",
        )?;
        let p = self.dropout_probability;
        if !(0.0..=1.0).contains(&p) {
            return Err(ModelError::Error(format!(
                "xi_dropout_probability = {p}, expected a probability in [0, 1]"
            )));
        }
        Ok(())
    }
}

/// The sensor's state: its generator and the last measured value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensor {
    rng: SplitMix64,
    measured: [f64; N],
}

impl Sensor {
    /// The sensor at the start (exit of initialisation), with the first sample (index 0, never
    /// dropped) taken from the start state `xi`.
    pub fn start(xi: &[f64], p: &SensorParams) -> Sensor {
        let mut s = Sensor {
            rng: SplitMix64::new(u64::from(p.seed as u32)),
            measured: [0.0; N],
        };
        s.sample(xi, p, true);
        s
    }

    /// The last measured value.
    pub fn measured(&self) -> &[f64; N] {
        &self.measured
    }

    /// The next sample of `xi` (one per communication step). `first`: the initial sample,
    /// which has no last value to hold and is never dropped (its dropout draw is still made).
    pub fn sample(&mut self, xi: &[f64], p: &SensorParams, first: bool) {
        let dropped = self.rng.uniform() < p.dropout_probability;
        let mut noise = [0.0; N];
        for k in 0..N / 2 {
            let (a, b) = self.rng.normal_pair();
            noise[2 * k] = a;
            noise[2 * k + 1] = b;
        }
        if dropped && !first {
            return;
        }
        for i in 0..N {
            let mut y = xi[i];
            if p.bias[i] != 0.0 {
                y += p.bias[i];
            }
            if p.noise_std[i] != 0.0 {
                y += p.noise_std[i] * noise[i];
            }
            if p.quantum[i] > 0.0 {
                y = quantise(y, p.quantum[i]);
            }
            self.measured[i] = y;
        }
    }

    /// Number of f64 words of [`Sensor::serialize`].
    pub const WORDS: usize = 2 + N;

    /// The generator state as two 32-bit halves (exact in f64, always finite), then the last
    /// measured value.
    pub fn serialize(&self, out: &mut Vec<f64>) {
        let s = self.rng.state();
        out.push((s >> 32) as f64);
        out.push((s & 0xFFFF_FFFF) as f64);
        out.extend_from_slice(&self.measured);
    }

    /// Inverse of [`Sensor::serialize`] (`data` has [`Sensor::WORDS`] words).
    pub fn deserialize(data: &[f64]) -> Result<Sensor, ModelError> {
        let half = |k: usize| -> Result<u64, ModelError> {
            let x = data[k];
            if x.fract() == 0.0 && (0.0..4_294_967_296.0).contains(&x) {
                Ok(x as u64)
            } else {
                Err(ModelError::Error(format!(
                    "plant state: sensor generator word {k} is {x}, expected an integer in [0, 2^32)"
                )))
            }
        };
        let state = (half(0)? << 32) | half(1)?;
        Ok(Sensor {
            rng: SplitMix64::new(state),
            measured: std::array::from_fn(|i| data[2 + i]),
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
        s.sample(&[2.0; N], &p, false);
        let mut words = Vec::new();
        s.serialize(&mut words);
        assert_eq!(words.len(), Sensor::WORDS);
        let back = Sensor::deserialize(&words).unwrap();
        assert_eq!(back, s);
        let mut bad = words.clone();
        bad[0] = 0.5;
        assert!(Sensor::deserialize(&bad).is_err());
        bad[0] = 4_294_967_296.0;
        assert!(Sensor::deserialize(&bad).is_err());
    }
}
