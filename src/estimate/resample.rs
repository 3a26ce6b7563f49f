//! Particle-set utilities shared by the static map matching and the RBPF: log-space
//! normalisation, effective sample size, systematic resampling, weighted mixture moments, and
//! the named random streams.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use crate::gnss::{SatId, System};
use rand::SeedableRng;

/// Normalises log weights in place with log-sum-exp and returns the linear weights (summing to
/// 1). Returns `None` when no weight is finite (the set has vanished).
pub fn normalise_log_weights(logw: &mut [f64]) -> Option<Vec<f64>> {
    let m = logw
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    if !m.is_finite() {
        return None;
    }
    let s: f64 = logw
        .iter()
        .map(|&v| if v.is_finite() { (v - m).exp() } else { 0.0 })
        .sum();
    let lse = m + s.ln();
    let w = logw
        .iter_mut()
        .map(|v| {
            if v.is_finite() {
                *v -= lse;
                v.exp()
            } else {
                *v = f64::NEG_INFINITY;
                0.0
            }
        })
        .collect();
    Some(w)
}

/// Effective sample size 1 / sum w^2 of normalised weights.
pub fn effective_sample_size(w: &[f64]) -> f64 {
    let s2: f64 = w.iter().map(|x| x * x).sum();
    if s2 > 0.0 {
        1.0 / s2
    } else {
        0.0
    }
}

/// Systematic resampling: `n` indices drawn with one uniform `u0` in [0, 1).
pub fn systematic(w: &[f64], n: usize, u0: f64) -> Vec<usize> {
    let mut out = Vec::with_capacity(n);
    let mut c = 0.0;
    let mut i = 0usize;
    let last = w.len().saturating_sub(1);
    for k in 0..n {
        let u = (k as f64 + u0) / n as f64;
        while i < last && c + w[i] <= u {
            c += w[i];
            i += 1;
        }
        out.push(i);
    }
    out
}

/// Weighted mean and covariance of vectors `xs` (each of length d) given normalised weights:
/// the mixture's second moment is `sum w (P_k + x_k x_k^T) - m m^T`; pass the component
/// covariances through `cov_k` (row-major d x d) or `None` for point masses.
pub fn mixture_moments(
    w: &[f64],
    xs: &[Vec<f64>],
    cov_k: Option<&[Vec<f64>]>,
) -> (Vec<f64>, Vec<f64>) {
    let d = xs.first().map_or(0, |x| x.len());
    let mut m = vec![0.0; d];
    for (wk, x) in w.iter().zip(xs) {
        for i in 0..d {
            m[i] += wk * x[i];
        }
    }
    let mut c = vec![0.0; d * d];
    for (k, (wk, x)) in w.iter().zip(xs).enumerate() {
        for i in 0..d {
            for j in 0..d {
                let mut v = (x[i] - m[i]) * (x[j] - m[j]);
                if let Some(ck) = cov_k {
                    v += ck[k][i * d + j];
                }
                c[i * d + j] += wk * v;
            }
        }
    }
    (m, c)
}

/// The purpose of a random stream. Every purpose has its own streams: no two purposes (nor
/// two payloads of one) share a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// RBPF, per particle and epoch: the motion-mode switches, then the gate's uniform draws.
    Particle,
    /// Static map matching, per epoch: the candidate offsets.
    StaticCmm,
    /// RBPF seeding of a particle set, per re-seed count (the item) and epoch.
    Seed,
    /// RBPF systematic resampling, per epoch.
    Resample,
    /// RBPF roughening, per particle and epoch.
    Roughen,
    /// RBPF common-bias transition, per particle and epoch.
    BiasWalk,
    /// RBPF Monte Carlo map weight, per vehicle slot and epoch.
    MapSamples,
    /// The seed of an RBPF group from the configuration seed, per group.
    GroupSeed,
    /// RBPF seeding of a rising satellite's bias (the satellite), per particle and epoch.
    NewSatellite(SatId),
}

impl Stream {
    /// The stream's key.
    pub fn key(self) -> u64 {
        match self {
            Stream::Particle => 1,
            Stream::StaticCmm => 11,
            Stream::Seed => 21,
            Stream::Resample => 31,
            Stream::Roughen => 41,
            Stream::BiasWalk => 51,
            Stream::MapSamples => 61,
            Stream::GroupSeed => 71,
            // GPS keeps the key it had when the estimators were GPS-only (1000 + PRN).
            Stream::NewSatellite(sat) => match sat.system {
                System::Gps => 1000 + sat.prn as u64,
                System::Galileo => 1256 + sat.prn as u64,
            },
        }
    }
}

/// The random stream of one item (a particle, a vehicle slot, a group; `u64::MAX` for the
/// set) at one epoch for one purpose: identical for any thread count because it depends only
/// on these numbers.
pub fn stream(seed: u64, epoch: u64, item: u64, purpose: Stream) -> rand::rngs::Xoshiro256PlusPlus {
    let mut z = seed ^ 0x9E37_79B9_7F4A_7C15;
    for v in [epoch, item, purpose.key()] {
        z = splitmix(z ^ splitmix(v.wrapping_add(0x632B_E59B_D9B4_E019)));
    }
    rand::rngs::Xoshiro256PlusPlus::seed_from_u64(z)
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_purpose_has_its_own_key() {
        let mut keys: Vec<u64> = [
            Stream::Particle,
            Stream::StaticCmm,
            Stream::Seed,
            Stream::Resample,
            Stream::Roughen,
            Stream::BiasWalk,
            Stream::MapSamples,
            Stream::GroupSeed,
        ]
        .iter()
        .map(|s| s.key())
        .chain((0..=u8::MAX).map(|prn| Stream::NewSatellite(SatId::gps(prn)).key()))
        .chain((0..=u8::MAX).map(|prn| Stream::NewSatellite(SatId::galileo(prn)).key()))
        .collect();
        let n = keys.len();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), n);
    }

    #[test]
    fn log_sum_exp_survives_huge_negative_logs() {
        let mut l = vec![-1e5, -1e5 + 2f64.ln(), f64::NEG_INFINITY];
        let w = normalise_log_weights(&mut l).unwrap();
        assert!((w[0] - 1.0 / 3.0).abs() < 1e-12 && (w[1] - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(w[2], 0.0);
        let mut dead = vec![f64::NEG_INFINITY, f64::NAN];
        assert!(normalise_log_weights(&mut dead).is_none());
    }

    #[test]
    fn systematic_resampling_hand_case() {
        // Weights 0.1, 0.6, 0.3; u0 = 0.5, n = 4: points 0.125, 0.375, 0.625, 0.875.
        let idx = systematic(&[0.1, 0.6, 0.3], 4, 0.5);
        assert_eq!(idx, vec![1, 1, 1, 2]);
        let idx = systematic(&[0.25, 0.25, 0.25, 0.25], 4, 0.0);
        assert_eq!(idx, vec![0, 1, 2, 3]);
        assert!((effective_sample_size(&[0.5, 0.5]) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn mixture_moments_add_spread_to_mean_covariance() {
        // Two 1-D components at -1 and +1 with variance 0.5, equal weight: mean 0, var 1.5.
        let (m, c) = mixture_moments(
            &[0.5, 0.5],
            &[vec![-1.0], vec![1.0]],
            Some(&[vec![0.5], vec![0.5]]),
        );
        assert!(m[0].abs() < 1e-12 && (c[0] - 1.5).abs() < 1e-12);
    }
}
