//! A small seeded PRNG (SplitMix64, Steele, Lea & Flood 2014) for the fuzz
//! and bit-flip tests: reproducible from a printed seed, no dependency.

#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (n > 0; the modulo bias is below 2^-40 for the n used here).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A hostile Real: mostly ordinary magnitudes, often the values that
    /// break numerics (NaN, infinities, huge, tiny, subnormal, -0).
    pub fn hostile_real(&mut self) -> f64 {
        match self.below(16) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => f64::MAX,
            4 => -1e300,
            5 => 1e150,
            6 => f64::MIN_POSITIVE / 4.0, // subnormal
            7 => -0.0,
            8 => f64::from_bits(self.next_u64()), // any bit pattern, NaN payloads included
            9 => (self.unit() - 0.5) * 1e6,
            _ => (self.unit() - 0.5) * 20.0,
        }
    }

    pub fn hostile_integer(&mut self) -> i32 {
        match self.below(8) {
            0 => i32::MIN,
            1 => i32::MAX,
            2 => -1,
            3 => 0,
            4 => self.next_u64() as i32,
            _ => self.below(12) as i32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Rng;

    /// The first outputs of SplitMix64 from seed 0, as published with the
    /// reference implementation (Vigna's splitmix64.c), pin the algorithm.
    #[test]
    fn matches_the_reference_sequence() {
        let mut r = Rng::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn unit_is_in_range_and_below_covers_all() {
        let mut r = Rng::new(42);
        let mut seen = [false; 7];
        for _ in 0..10_000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
            seen[r.below(7)] = true;
        }
        assert!(seen.iter().all(|&s| s));
    }
}
