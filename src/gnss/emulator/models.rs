//! The random processes of the emulator, each discretised exactly for its time step, and the
//! derivation of independent random-number streams from one seed.
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// Draws a standard normal number.
pub fn std_normal(rng: &mut StdRng) -> f64 {
    StandardNormal.sample(rng)
}

/// SplitMix64 finaliser: a bijective mixing of 64 bits.
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// What a random stream is for; part of its derivation so that streams never coincide.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u64)]
pub enum Stream {
    /// Per-run scalars (ionosphere scale error).
    Run = 1,
    /// Satellite residual of one PRN.
    SatResidual = 2,
    /// Ionosphere residual of one PRN.
    IonoResidual = 3,
    /// Zenith troposphere residual of the group.
    Tropo = 4,
    /// Everything of one vehicle (clock, wander, noise, multipath), by vehicle index.
    Vehicle = 5,
    /// The city-block model's building heights (index 0).
    Buildings = 6,
    /// C/N0 noise of one vehicle, by vehicle index.
    Cn0 = 7,
    /// The inter-system bias of one vehicle's receiver, by vehicle index.
    Isb = 8,
}

/// An RNG for `(seed, stream, index)`: independent of thread count and of the order in which
/// streams are used.
pub fn stream_rng(seed: u64, stream: Stream, index: u64) -> StdRng {
    let s = mix64(mix64(seed ^ 0x9e37_79b9_7f4a_7c15) ^ mix64(((stream as u64) << 56) ^ index));
    StdRng::seed_from_u64(s)
}

/// A first-order Gauss-Markov process `x_{k+1} = phi x_k + sqrt(1 - phi^2) sigma n_k`,
/// `phi = exp(-dt / tau)`: exact discretisation of `x' = -x/tau + w`, stationary from the start.
#[derive(Debug, Clone, Copy)]
pub struct GaussMarkov {
    sigma: f64,
    tau_s: f64,
    /// Current value.
    pub x: f64,
}

impl GaussMarkov {
    /// Starts at a draw from the stationary distribution N(0, sigma^2).
    pub fn new(sigma: f64, tau_s: f64, rng: &mut StdRng) -> Self {
        GaussMarkov {
            sigma,
            tau_s,
            x: sigma * std_normal(rng),
        }
    }

    /// Advances by `dt_s` and returns the new value.
    pub fn step(&mut self, dt_s: f64, rng: &mut StdRng) -> f64 {
        let phi = (-dt_s / self.tau_s).exp();
        self.x = phi * self.x + (1.0 - phi * phi).max(0.0).sqrt() * self.sigma * std_normal(rng);
        self.x
    }
}

/// The receiver clock: bias b (m) and drift d (m/s), `b' = d + w_b`, `d' = w_d`, with the exact
/// discrete covariance
/// `Q = [[q_b dt + q_d dt^3/3, q_d dt^2/2], [q_d dt^2/2, q_d dt]]`.
#[derive(Debug, Clone, Copy)]
pub struct ReceiverClock {
    q_b: f64,
    q_d: f64,
    /// Bias (m).
    pub bias_m: f64,
    /// Drift (m/s).
    pub drift_mps: f64,
}

impl ReceiverClock {
    /// A clock with the given densities and initial state.
    pub fn new(q_b_m2_s: f64, q_d_m2_s3: f64, bias_m: f64, drift_mps: f64) -> Self {
        ReceiverClock {
            q_b: q_b_m2_s,
            q_d: q_d_m2_s3,
            bias_m,
            drift_mps,
        }
    }

    /// The discrete process covariance over `dt_s`: (Q_bb, Q_bd, Q_dd).
    pub fn covariance(&self, dt_s: f64) -> (f64, f64, f64) {
        (
            self.q_b * dt_s + self.q_d * dt_s.powi(3) / 3.0,
            self.q_d * dt_s * dt_s / 2.0,
            self.q_d * dt_s,
        )
    }

    /// Advances by `dt_s`.
    pub fn step(&mut self, dt_s: f64, rng: &mut StdRng) {
        let (qbb, qbd, qdd) = self.covariance(dt_s);
        // Cholesky of the 2x2 covariance, ordered (d, b) so that d's noise is the first draw.
        let l11 = qdd.max(0.0).sqrt();
        let l21 = if l11 > 0.0 { qbd / l11 } else { 0.0 };
        let l22 = (qbb - l21 * l21).max(0.0).sqrt();
        let n1 = std_normal(rng);
        let n2 = std_normal(rng);
        self.bias_m += self.drift_mps * dt_s + l21 * n1 + l22 * n2;
        self.drift_mps += l11 * n1;
    }
}

/// A critically damped second-order Gauss-Markov process, `y'' + 2 w y' + w^2 y = n(t)`, with
/// stationary variance `sigma^2` (noise density `4 w^3 sigma^2`) and stationary rate variance
/// `w^2 sigma^2`; discretised exactly (transition `exp(A dt)` and its integrated covariance).
#[derive(Debug, Clone, Copy)]
pub struct SecondOrderGaussMarkov {
    phi: [[f64; 2]; 2],
    chol: [[f64; 2]; 2],
    /// Value y.
    pub y: f64,
    /// Rate y'.
    pub rate: f64,
}

impl SecondOrderGaussMarkov {
    /// A process with time constant `tau_s` = 1/w and stationary std `sigma`, for steps of
    /// `dt_s`, started from its stationary distribution.
    pub fn new(sigma: f64, tau_s: f64, dt_s: f64, rng: &mut StdRng) -> Self {
        let w = 1.0 / tau_s;
        let q = 4.0 * w.powi(3) * sigma * sigma;
        let phi_at = |t: f64| {
            let e = (-w * t).exp();
            [
                [e * (1.0 + w * t), e * t],
                [-e * w * w * t, e * (1.0 - w * t)],
            ]
        };
        // Q = integral_0^dt phi(s) G q G^T phi(s)^T ds, G = [0, 1]^T, by Simpson's rule.
        let n = 200;
        let h = dt_s / n as f64;
        let mut qm = [[0.0; 2]; 2];
        for i in 0..=n {
            let p = phi_at(i as f64 * h);
            let wgt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let g0 = p[0][1];
            let g1 = p[1][1];
            qm[0][0] += wgt * g0 * g0;
            qm[0][1] += wgt * g0 * g1;
            qm[1][1] += wgt * g1 * g1;
        }
        for r in qm.iter_mut() {
            for v in r.iter_mut() {
                *v *= q * h / 3.0;
            }
        }
        let l00 = qm[0][0].max(0.0).sqrt();
        let l10 = if l00 > 0.0 { qm[0][1] / l00 } else { 0.0 };
        let l11 = (qm[1][1] - l10 * l10).max(0.0).sqrt();
        SecondOrderGaussMarkov {
            phi: phi_at(dt_s),
            chol: [[l00, 0.0], [l10, l11]],
            y: sigma * std_normal(rng),
            rate: w * sigma * std_normal(rng),
        }
    }

    /// Advances by the step given at construction.
    pub fn step(&mut self, rng: &mut StdRng) {
        let n0 = std_normal(rng);
        let n1 = std_normal(rng);
        let y = self.phi[0][0] * self.y + self.phi[0][1] * self.rate + self.chol[0][0] * n0;
        let r = self.phi[1][0] * self.y
            + self.phi[1][1] * self.rate
            + self.chol[1][0] * n0
            + self.chol[1][1] * n1;
        self.y = y;
        self.rate = r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative standard error of a sample variance from N independent normal draws is
    /// sqrt(2/N); 5 of them make a false failure a one-in-a-million event.
    fn var_tol(n: usize) -> f64 {
        5.0 * (2.0 / n as f64).sqrt()
    }

    #[test]
    fn streams_differ_and_repeat() {
        use rand::RngExt;
        let a: u64 = stream_rng(1, Stream::Vehicle, 0).random();
        let b: u64 = stream_rng(1, Stream::Vehicle, 1).random();
        let c: u64 = stream_rng(1, Stream::SatResidual, 0).random();
        let a2: u64 = stream_rng(1, Stream::Vehicle, 0).random();
        assert!(a != b && a != c && b != c);
        assert_eq!(a, a2);
    }

    #[test]
    fn clock_increments_have_the_discrete_covariance() {
        let mut rng = stream_rng(7, Stream::Run, 0);
        let dt = 0.1;
        let mut clk = ReceiverClock::new(0.009, 0.0355, 0.0, 0.0);
        let (qbb, _, qdd) = clk.covariance(dt);
        let n = 200_000;
        let (mut sb, mut sd) = (0.0, 0.0);
        for _ in 0..n {
            let (b0, d0) = (clk.bias_m, clk.drift_mps);
            clk.step(dt, &mut rng);
            sb += (clk.bias_m - b0 - d0 * dt).powi(2);
            sd += (clk.drift_mps - d0).powi(2);
        }
        let (vb, vd) = (sb / n as f64, sd / n as f64);
        assert!((vb / qbb - 1.0).abs() < var_tol(n), "{vb} vs {qbb}");
        assert!((vd / qdd - 1.0).abs() < var_tol(n), "{vd} vs {qdd}");
    }

    #[test]
    fn second_order_process_is_stationary_with_its_variances() {
        let mut rng = stream_rng(3, Stream::Run, 0);
        let (sigma, tau, dt) = (0.3, 10.0, 0.1);
        // Many independent short runs: samples of different runs are independent.
        let runs = 4000;
        let mut s = 0.0;
        let mut sr = 0.0;
        for _ in 0..runs {
            let mut p = SecondOrderGaussMarkov::new(sigma, tau, dt, &mut rng);
            for _ in 0..50 {
                p.step(&mut rng);
            }
            s += p.y * p.y;
            sr += p.rate * p.rate;
        }
        let v = s / runs as f64;
        let vr = sr / runs as f64;
        assert!((v / (sigma * sigma) - 1.0).abs() < var_tol(runs), "{v}");
        let want_r = (sigma / tau).powi(2);
        assert!(
            (vr / want_r - 1.0).abs() < var_tol(runs),
            "{vr} vs {want_r}"
        );
    }

    #[test]
    fn gauss_markov_lag_one_correlation() {
        let mut rng = stream_rng(5, Stream::Run, 0);
        let (dt, tau) = (1.0, 4.0);
        let mut g = GaussMarkov::new(1.0, tau, &mut rng);
        let n = 200_000;
        let (mut sxx, mut sxy) = (0.0, 0.0);
        for _ in 0..n {
            let x0 = g.x;
            let x1 = g.step(dt, &mut rng);
            sxx += x0 * x0;
            sxy += x0 * x1;
        }
        let rho = sxy / sxx;
        // Autocorrelated samples: effective size n (1 - phi^2) / (1 + phi^2) roughly; the
        // standard error of a lag-one estimate is about sqrt((1 - rho^2) / n).
        let want = (-dt / tau).exp();
        assert!(
            (rho - want).abs() < 5.0 * ((1.0 - want * want) / n as f64).sqrt() * 2.0,
            "{rho} vs {want}"
        );
    }
}
