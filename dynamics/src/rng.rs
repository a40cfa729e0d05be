//! A small seeded generator: SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom
//! number generators", OOPSLA 2014) with uniform and standard-normal draws.
//!
//! The plant's sensor noise (`xi_measured` of the plant FMU) and the integration tests' random
//! states both use it, so there is one copy. SplitMix64 passes BigCrush, its whole state is one
//! `u64` (which the plant's FMU state serialises) and it has no dependency.
//!
//! - [`SplitMix64::uniform`]: the 53 high bits of the next output, uniform in [0, 1).
//! - [`SplitMix64::normal_pair`]: two independent standard-normal numbers by Marsaglia's polar
//!   method (a pair (u, v) uniform in the unit disc, `s = u^2 + v^2`, then
//!   `(u, v) * sqrt(-2 ln s / s)`): only `ln` and `sqrt`, no trigonometry; the rejection loop
//!   takes 4/pi pairs of uniforms on average.
//!
//! The same seed gives the same sequence on every run of the same binary (`ln` is the platform
//! libm's, the rest is integer and IEEE arithmetic).

/// SplitMix64: state advanced by the golden-ratio increment, output mixed by two
/// multiply-xorshift rounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The increment of the state (2^64 / golden ratio, odd).
    pub const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

    /// The generator whose state is `seed` (its first output mixes `seed + GAMMA`).
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The whole state, for saving it ([`SplitMix64::new`] restores it).
    pub fn state(&self) -> u64 {
        self.state
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(Self::GAMMA);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), a multiple of 2^-53.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Two independent standard-normal numbers (Marsaglia's polar method).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            // s > 0 keeps ln(s) finite; s < 1 is the unit disc.
            if s > 0.0 && s < 1.0 {
                let f = (-2.0 * s.ln() / s).sqrt();
                return (u * f, v * f);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first outputs from seed 0 as Vigna's reference splitmix64.c gives them pin the
    /// algorithm.
    #[test]
    fn reference_outputs_from_seed_zero() {
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
        assert_eq!(r.state(), SplitMix64::GAMMA.wrapping_mul(3));
    }

    #[test]
    fn a_restored_state_continues_the_sequence() {
        let mut a = SplitMix64::new(42);
        a.normal_pair();
        let mut b = SplitMix64::new(a.state());
        assert_eq!(a.normal_pair(), b.normal_pair());
        assert_eq!(a.uniform().to_bits(), b.uniform().to_bits());
    }
}
