//! Seeded random streams: the one module that uses `rand` (and its ChaCha8
//! generator), so the generator can be swapped here alone.
//!
//! Everything random in pdlab is seeded, and so reproducible: the dilute
//! arrangement a deposition starts from ([`crate::dem::deposit`], seeded by
//! `deposition.seed`, which its cache key holds), the velocities of the
//! validation beds, the renumbering of the list-build benchmark, and the
//! tests' noise. A [`Stream`] draws the same numbers on every platform and
//! thread count (ChaCha8, portable by construction). Swapping the generator
//! or the sampling here changes every deposition, and so needs the deposit
//! stage's version bumped.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A seeded stream of random numbers.
#[derive(Debug, Clone)]
pub struct Stream(ChaCha8Rng);

impl Stream {
    /// The stream of `seed`.
    pub fn seeded(seed: u64) -> Self {
        Stream(ChaCha8Rng::seed_from_u64(seed))
    }

    /// Uniform in [lo, hi) (lo < hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.gen_range(lo..hi)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0.gen()
    }

    /// A standard normal deviate (Box–Muller on two uniform draws).
    pub fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(f64::EPSILON, 1.0), self.unit());
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// Shuffles `items` in place (Fisher–Yates).
    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        items.shuffle(&mut self.0);
    }
}

#[cfg(test)]
mod tests {
    use super::Stream;

    #[test]
    fn a_seed_gives_one_stream_and_draws_are_in_range() {
        let (mut a, mut b, mut c) = (Stream::seeded(1), Stream::seeded(1), Stream::seeded(2));
        let xa: Vec<f64> = (0..1000).map(|_| a.uniform(-0.5, 2.0)).collect();
        let xb: Vec<f64> = (0..1000).map(|_| b.uniform(-0.5, 2.0)).collect();
        let xc: Vec<f64> = (0..1000).map(|_| c.uniform(-0.5, 2.0)).collect();
        assert_eq!(xa, xb);
        assert_ne!(xa, xc);
        assert!(xa.iter().all(|&x| (-0.5..2.0).contains(&x)));
        // mean of U(-0.5, 2): 0.75 ± 0.72/√1000 ⇒ within 0.1 (4σ)
        let mean = xa.iter().sum::<f64>() / 1000.0;
        assert!((mean - 0.75).abs() < 0.1, "{mean}");
    }

    #[test]
    fn normal_deviates_have_mean_0_and_variance_1() {
        let mut s = Stream::seeded(4);
        let x: Vec<f64> = (0..20_000).map(|_| s.normal()).collect();
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        // σ of the mean 0.007, of the variance 0.01: 5σ bounds
        assert!(mean.abs() < 0.035 && (var - 1.0).abs() < 0.05, "{mean} {var}");
    }

    #[test]
    fn shuffle_is_a_seeded_permutation() {
        let (mut a, mut b) = (Stream::seeded(3), Stream::seeded(3));
        let (mut x, mut y): (Vec<u32>, Vec<u32>) = ((0..100).collect(), (0..100).collect());
        a.shuffle(&mut x);
        b.shuffle(&mut y);
        assert_eq!(x, y);
        assert_ne!(x, (0..100).collect::<Vec<_>>());
        x.sort();
        assert_eq!(x, (0..100).collect::<Vec<_>>());
    }
}
