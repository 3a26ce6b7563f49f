//! The paper's Rao-Blackwellized particle filter, with the slips of its text fixed.
//!
//! Particles carry the common bias C^j of every satellite in view (random walk with variance
//! sigma_c^2 dt^2 per epoch); each particle holds one EKF per vehicle conditioned on its biases
//! ([`super::ekf`]). Per epoch: predict; per vehicle and satellite the chi-square test of the
//! prior innovation D^2 = nu^2 / P with P from the full row (clock column included), accepted
//! below F^-1(alpha1), rejected above F^-1(alpha2) and in between rejected at random with
//! probability (F(D^2) - alpha1) / (alpha2 - alpha1); log weights from the accepted
//! pseudo-ranges (exact joint predictive likelihood by sequential scalar updates, or the paper's
//! product of prior scalar terms with the normaliser 1/sqrt(2 pi P)), a rejected one weighs
//! exp(-F^-1(alpha3)/2)/sqrt(2 pi P); EKF update with the accepted ones (the covariance form equal to Joseph for the optimal gain); map weight
//! from the probability that the vehicle's Gaussian lies on a lane (exact or Monte Carlo,
//! direction-aware); log-sum-exp normalisation; the estimate is the mixture's mean and
//! covariance; systematic resampling (every epoch or on an ESS trigger) and optional roughening.
//!
//! Initialisation: the paper's (`init = "truth"`) seeds the biases from the truth plus
//! N(0, sigma_n^2). coopnav's (`init = "map"`) uses no truth: the part of the common biases
//! orthogonal to the position/clock geometry is the group's robust mean single-receiver
//! residual over the last `rbpf.init_window_s` seconds of epochs (median, values beyond 3
//! robust sigmas left out), and the part that moves every fix by one common offset e
//! (C = r + g e) is drawn from a wide prior, weighted by the map (the fixes of up to 5 epochs
//! of that window) over a large candidate set and resampled to the particle count.
//!
//! Loss of lock (coopnav; `rbpf.lock_window_s`, no truth read): a one-epoch initialisation can
//! hold wrong biases (measured: emulated intersection, multipath, seed 11, 343 m RMS before
//! this), and a vehicle whose prediction drifted away has every pseudo-range rejected by the
//! gate and never comes back. Over a sliding window the filter keeps, for the group and for
//! each vehicle, the particle-weighted share of rejected pseudo-ranges and the weighted mean
//! log on-lane probability. When the group's share exceeds `rbpf.lock_max_rejected`, or more
//! than half of the vehicles lost lock, the group is re-seeded from the map search (with a
//! full window by then); a vehicle alone whose share exceeds that bound or whose on-lane
//! probability stays below `rbpf.lock_min_lane_probability` is re-initialised in every particle
//! from its fix corrected by that particle's biases. Either shows as `diag.reseeded`.
//! Roughening then moves a particle's common offset and all its vehicles together (C -= g eta,
//! x += eta), which keeps the pseudo-range fit and lets the map keep exploring the offset.
//! Vehicles join (initialised per particle from their fix corrected by the particle's biases)
//! and leave (forgotten after a while); a rising satellite's bias is seeded per particle from
//! the group's residual given that particle's vehicles; a set one is dropped. A particle set
//! whose weights all vanish is re-seeded and the estimates say so.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::config::{
    BiasInit, EstimatorConfig, LaneProbability, Resample, RougheningMode, WeightForm,
};
use super::ekf::{self, Ekf, ProcessNoise};
use super::geom::{Fix, VehicleGeometry};
use super::resample::{effective_sample_size, normalise_log_weights, stream, systematic};
use super::single::{
    estimate_from_ekf, finite_estimate, fix, mask_rad, process_noise, FORGET_AFTER_S,
};
use super::{CommonBiasEstimate, Context, Diagnostics, EstimateError, Estimator, GroupEpoch, Sink};
use crate::frames::GpsTime;
use crate::map::prob::{
    on_centre_line_weight, on_lane_probability_exact, on_lane_probability_mc_with, DirectionFilter,
    Gaussian2, SegmentSource,
};
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use statrs::distribution::{ChiSquared, ContinuousCDF};
use std::collections::{BTreeMap, VecDeque};

/// A satellite unseen for this long is dropped from the particles (s).
const DROP_SAT_AFTER_S: f64 = 30.0;
/// Map-initialisation candidates per particle.
const INIT_CANDIDATES_PER_PARTICLE: usize = 10;
/// Most pseudo-ranges of one vehicle used per epoch.
const MAX_SATS: usize = 32;
/// Epochs of the initialisation window used in the map search of the common offset.
const INIT_MAP_EPOCHS: usize = 5;
/// Robust mean: residuals further than this many robust sigmas (1.4826 MAD) from the median
/// are left out.
const ROBUST_K: f64 = 3.0;
/// Jitter of the map-initialisation offsets after resampling (m).
const INIT_JITTER_M: f64 = 0.1;
/// Median of the chi-square(1) distribution (adaptive process noise).
const CHI2_1_MEDIAN: f64 = 0.454_936_423_119_572_7;
/// EWMA gain of the adaptive process-noise ratio.
const ADAPT_GAIN: f64 = 0.3;

/// Mean of `v` without the values further than [`ROBUST_K`] robust sigmas from the median
/// (0 for an empty slice). Reorders `v`.
fn robust_mean(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let med = median_sorted(v);
    let mut dev: Vec<f64> = v.iter().map(|x| (x - med).abs()).collect();
    dev.sort_by(f64::total_cmp);
    let lim = ROBUST_K * 1.4826 * median_sorted(&dev);
    let (mut sum, mut n) = (0.0, 0usize);
    for &x in v.iter() {
        if (x - med).abs() <= lim {
            sum += x;
            n += 1;
        }
    }
    if n == 0 {
        med
    } else {
        sum / n as f64
    }
}

fn median_sorted(v: &[f64]) -> f64 {
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The common biases' transition over `dt_s`: b' = phi b + sd z. The paper's random walk
/// (phi = 1, sd = sigma_c dt) or, with `rbpf.bias_correlation_s` > 0, the Gauss-Markov anchor
/// (phi = exp(-dt / tau), sd^2 = sigma_p^2 (1 - phi^2) + sigma_c^2 dt^2).
fn bias_transition(cfg: &EstimatorConfig, dt_s: f64) -> (f64, f64) {
    let rw = cfg.rbpf.sigma_c2_m2s2 * dt_s * dt_s;
    let tau = cfg.rbpf.bias_correlation_s;
    if tau > 0.0 {
        let phi = (-dt_s / tau).exp();
        let sp2 = cfg.rbpf.bias_prior_sigma_m.powi(2);
        // 1 - phi^2 without cancellation for dt << tau.
        let one_m_phi2 = -(-2.0 * dt_s / tau).exp_m1();
        (phi, (sp2 * one_m_phi2 + rw).sqrt())
    } else {
        (1.0, rw.sqrt())
    }
}

/// A pseudo-range's variance at elevation `el_rad` (m^2): sigma_z^2 plus, with
/// `measurement.elevation_sigma0_m` > 0, the elevation term (s0 exp(-el / scale))^2.
fn pseudorange_variance_m2(cfg: &EstimatorConfig, el_rad: f64) -> f64 {
    let m = &cfg.measurement;
    let s0 = m.elevation_sigma0_m;
    if s0 > 0.0 {
        let e = s0 * (-el_rad.to_degrees().max(0.0) / m.elevation_scale_deg).exp();
        m.sigma_z2_m2 + e * e
    } else {
        m.sigma_z2_m2
    }
}

/// Per segment of `lanes`: whether it belongs to a junction-internal lane (id starting with
/// ':') whose heading turns by more than `min_deg` between its first and last piece.
fn turning_segments(lanes: &dyn SegmentSource, min_deg: f64) -> Vec<bool> {
    let segs = lanes.segments();
    // Per lane: first and last piece's direction.
    let mut ends: BTreeMap<usize, ([f64; 2], [f64; 2])> = BTreeMap::new();
    for sg in segs {
        ends.entry(sg.lane)
            .and_modify(|e| e.1 = sg.u)
            .or_insert((sg.u, sg.u));
    }
    let min_cos = min_deg.to_radians().cos();
    segs.iter()
        .map(|sg| {
            let (a, b) = ends[&sg.lane];
            lanes.lane_id(sg.lane).starts_with(':') && a[0] * b[0] + a[1] * b[1] < min_cos
        })
        .collect()
}

/// Pushes one epoch's (rejected share, log on-lane probability) into a lock window and, once
/// the window spans `win_s`, returns its means.
fn push_window(
    q: &mut VecDeque<(GpsTime, f64, f64)>,
    time: GpsTime,
    share: f64,
    log_map: f64,
    win_s: f64,
) -> Option<(f64, f64)> {
    q.push_back((time, share, log_map));
    if time.diff_s(&q.front().expect("pushed").0) < win_s - 1e-9 {
        return None;
    }
    while q.front().is_some_and(|e| time.diff_s(&e.0) > win_s + 1e-9) {
        q.pop_front();
    }
    let k = q.len() as f64;
    Some((
        q.iter().map(|e| e.1).sum::<f64>() / k,
        q.iter().map(|e| e.2).sum::<f64>() / k,
    ))
}

/// The verdict of the lock windows.
#[derive(Debug, Clone, PartialEq)]
enum Lock {
    Held,
    GroupLost,
    /// Work indices of the vehicles that lost lock.
    VehiclesLost(Vec<usize>),
}

/// The chi-square gate of one pseudo-range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gate {
    /// alpha_1.
    pub alpha1: f64,
    /// alpha_2.
    pub alpha2: f64,
    /// F^-1(alpha_1).
    pub t1: f64,
    /// F^-1(alpha_2) (infinite for alpha_2 = 1).
    pub t2: f64,
    /// F^-1(alpha_3).
    pub t3: f64,
}

impl Gate {
    /// The gate for alpha_1 < alpha_2 <= 1 and alpha_3.
    pub fn new(alpha1: f64, alpha2: f64, alpha3: f64) -> Gate {
        let chi = ChiSquared::new(1.0).expect("1 degree of freedom");
        Gate {
            alpha1,
            alpha2,
            t1: chi.inverse_cdf(alpha1),
            t2: if alpha2 >= 1.0 {
                f64::INFINITY
            } else {
                chi.inverse_cdf(alpha2)
            },
            t3: chi.inverse_cdf(alpha3),
        }
    }

    /// Chi-square(1) CDF F(x) = erf(sqrt(x / 2)).
    #[inline]
    pub fn cdf(x: f64) -> f64 {
        statrs::function::erf::erf((0.5 * x.max(0.0)).sqrt())
    }

    /// Whether the pseudo-range with Mahalanobis distance `d2` is rejected (lambda = 1), given
    /// a uniform draw `u` in [0, 1).
    #[inline]
    pub fn reject(&self, d2: f64, u: f64) -> bool {
        if d2 <= self.t1 {
            false
        } else if d2 >= self.t2 {
            true
        } else {
            u <= (Self::cdf(d2) - self.alpha1) / (self.alpha2 - self.alpha1)
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct VehFilter {
    ekf: Ekf,
    adapt: f64,
    /// Motion mode (with `motion.modes`): false cruise, true manoeuvre.
    manoeuvre: bool,
}

#[derive(Debug, Clone, PartialEq)]
struct Particle {
    bias: Vec<f64>,
    veh: Vec<Option<VehFilter>>,
}

#[derive(Debug, Clone)]
struct SatSlot {
    prn: u8,
    last_seen: GpsTime,
}

#[derive(Debug, Clone)]
struct VehSlot {
    id: String,
    last: GpsTime,
    /// Lock window: time, weighted rejected share, weighted log on-lane probability.
    lock: VecDeque<(GpsTime, f64, f64)>,
}

/// One vehicle's work at this epoch, shared by all particles.
struct VehWork {
    slot: usize,
    geom: VehicleGeometry,
    sat_slot: Vec<usize>,
    dt_s: f64,
    fresh: bool,
    /// Near a turning junction-internal lane (`motion.turn_sigma_ay2_m2s4` applies).
    turn: bool,
    /// Pseudo-range variance per satellite of `geom` (m^2).
    r_m2: Vec<f64>,
}

/// What one particle reports back from its update.
struct ParticleOut {
    dlogw: f64,
    rejected: Vec<u32>,
    /// Per vehicle, the log of this epoch's map fit (the loss-of-lock test's number).
    log_map: Vec<f64>,
}

/// The RBPF estimator (`rbpf` and `rbpf_paper`).
pub struct Rbpf {
    ctx: Context,
    cfg: EstimatorConfig,
    method: &'static str,
    truth: Option<BTreeMap<u8, f64>>,
    gate: Gate,
    /// Process noise of the cruise and manoeuvre modes (the second is the one mode without
    /// `motion.modes`).
    q: [ProcessNoise; 2],
    /// Per lane segment of the context: part of a turning junction-internal lane.
    turn_segs: Vec<bool>,
    sats: Vec<SatSlot>,
    vehs: Vec<VehSlot>,
    parts: Vec<Particle>,
    spare: Vec<Particle>,
    logw: Vec<f64>,
    epoch_index: u64,
    last_time: Option<GpsTime>,
    reseeds: u64,
    lock_reseeds: u64,
    rejoins: u64,
    /// The group's recent epochs (the map initialisation's window), oldest first.
    history: VecDeque<GroupEpoch>,
    /// Per epoch since the last (re-)seed: time, weighted rejected share, weighted mean log
    /// on-lane probability per vehicle.
    lock: VecDeque<(GpsTime, f64, f64)>,
}

impl Rbpf {
    /// A new filter. `truth` (PRN -> true common bias, m) is required when the configuration
    /// seeds from the truth (`rbpf_paper`).
    pub fn new(
        ctx: Context,
        cfg: EstimatorConfig,
        truth: Option<BTreeMap<u8, f64>>,
        method: &'static str,
    ) -> Result<Rbpf, EstimateError> {
        cfg.validate()?;
        if cfg.rbpf.init == BiasInit::Truth && truth.is_none() {
            return Err(EstimateError::NeedsTruth {
                method: method.to_string(),
            });
        }
        let gate = Gate::new(cfg.rbpf.alpha1, cfg.rbpf.alpha2, cfg.rbpf.alpha3);
        let q = process_noise(&cfg);
        let cruise = ProcessNoise {
            sigma_ax2_m2s4: cfg.motion.cruise_sigma_ax2_m2s4,
            sigma_ay2_m2s4: cfg.motion.cruise_sigma_ay2_m2s4,
            ..q
        };
        let q = [cruise, q];
        let turn_segs = turning_segments(ctx.lanes.as_ref(), cfg.motion.turn_min_deg);
        Ok(Rbpf {
            turn_segs,
            ctx,
            cfg,
            method,
            truth,
            gate,
            q,
            sats: Vec::new(),
            vehs: Vec::new(),
            parts: Vec::new(),
            spare: Vec::new(),
            logw: Vec::new(),
            epoch_index: 0,
            last_time: None,
            reseeds: 0,
            lock_reseeds: 0,
            rejoins: 0,
            history: VecDeque::new(),
            lock: VecDeque::new(),
        })
    }

    /// How many times the particle set was re-seeded (every weight vanished, or loss of lock).
    pub fn reseeds(&self) -> u64 {
        self.reseeds
    }

    /// How many of [`Rbpf::reseeds`] were for loss of lock.
    pub fn lock_reseeds(&self) -> u64 {
        self.lock_reseeds
    }

    /// How many times one vehicle lost lock and was re-initialised in every particle from its
    /// fix (its estimate says `reseeded` at that epoch).
    pub fn rejoins(&self) -> u64 {
        self.rejoins
    }

    fn uses_truth(&self) -> bool {
        self.cfg.rbpf.init == BiasInit::Truth
    }

    fn sat_slot(&self, prn: u8) -> Option<usize> {
        self.sats.iter().position(|s| s.prn == prn)
    }

    fn veh_slot(&self, id: &str) -> Option<usize> {
        self.vehs.iter().position(|v| v.id == id)
    }

    /// Per-particle state correction of a vehicle's fix for biases `c` (over the fix's
    /// satellites): Delta = (H^T H)^-1 H^T c, to be subtracted.
    fn fix_shift(f: &Fix, c: &[f64]) -> [f64; 3] {
        let g = &f.geom;
        let mut htc = nalgebra::Vector3::zeros();
        for k in 0..g.sats.len() {
            let (_, gx, gy) = g.range_and_grad(k, &g.p0);
            htc += nalgebra::Vector3::new(gx, gy, 1.0) * c[k];
        }
        let d = f.cofactor * htc;
        [-d[0], -d[1], -d[2]]
    }

    /// (Re-)initialises the whole group from this epoch. Returns false if no vehicle had a fix.
    fn initialise(&mut self, epoch: &GroupEpoch) -> bool {
        let n = self.cfg.rbpf.particles;
        let fixes: Vec<(String, Fix)> = epoch
            .vehicles
            .iter()
            .filter_map(|ve| {
                fix(&self.ctx, &self.cfg, ve, None)
                    .ok()
                    .map(|f| (ve.id.clone(), f))
            })
            .collect();
        if fixes.is_empty() {
            return false;
        }
        // Satellite slots: every satellite in a fix.
        let mut prns: Vec<u8> = fixes
            .iter()
            .flat_map(|(_, f)| f.geom.sats.iter().map(|s| s.prn))
            .collect();
        prns.sort_unstable();
        prns.dedup();
        self.sats = prns
            .iter()
            .map(|&prn| SatSlot {
                prn,
                last_seen: epoch.time,
            })
            .collect();
        self.vehs = fixes
            .iter()
            .map(|(id, _)| VehSlot {
                id: id.clone(),
                last: epoch.time,
                lock: VecDeque::new(),
            })
            .collect();
        let ns = prns.len();
        // The window's fixes (older epochs first, the current one last).
        let mut window: Vec<Vec<Fix>> = self
            .history
            .iter()
            .filter(|e| e.time != epoch.time)
            .map(|e| {
                e.vehicles
                    .iter()
                    .filter_map(|ve| fix(&self.ctx, &self.cfg, ve, None).ok())
                    .collect()
            })
            .collect();
        window.push(fixes.iter().map(|(_, f)| f.clone()).collect());
        // Robust mean residual per satellite over the window and the group; mean range
        // gradient over the current fixes.
        let mut res: Vec<Vec<f64>> = vec![Vec::new(); ns];
        for f in window.iter().flatten() {
            for (k, s) in f.geom.sats.iter().enumerate() {
                if let Ok(j) = prns.binary_search(&s.prn) {
                    res[j].push(f.residuals_m[k]);
                }
            }
        }
        let rbar: Vec<f64> = res.iter_mut().map(|v| robust_mean(v)).collect();
        let mut gbar = vec![[0.0; 2]; ns];
        let mut cnt = vec![0usize; ns];
        for (_, f) in &fixes {
            for (k, s) in f.geom.sats.iter().enumerate() {
                let j = prns.binary_search(&s.prn).expect("slot");
                let (_, gx, gy) = f.geom.range_and_grad(k, &f.geom.p0);
                gbar[j][0] += gx;
                gbar[j][1] += gy;
                cnt[j] += 1;
            }
        }
        for j in 0..ns {
            let c = cnt[j].max(1) as f64;
            gbar[j][0] /= c;
            gbar[j][1] /= c;
        }
        // The window's epochs that weigh the offset candidates: up to INIT_MAP_EPOCHS spread
        // evenly, the current one included.
        let nw = window.len();
        let map_epochs: Vec<usize> = if nw <= INIT_MAP_EPOCHS {
            (0..nw).collect()
        } else {
            let mut v: Vec<usize> = (0..INIT_MAP_EPOCHS)
                .map(|i| (nw - 1) - i * (nw - 1) / (INIT_MAP_EPOCHS - 1))
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        };
        let mut rng = stream(self.cfg.seed, self.epoch_index, u64::MAX, 21 + self.reseeds);
        let biases: Vec<Vec<f64>> = match self.cfg.rbpf.init {
            BiasInit::Truth => {
                let truth = self.truth.as_ref().expect("checked in new");
                let sn = self.cfg.rbpf.truth_sigma_n2_m2.sqrt();
                (0..n)
                    .map(|_| {
                        prns.iter()
                            .enumerate()
                            .map(|(j, prn)| {
                                let z: f64 = StandardNormal.sample(&mut rng);
                                match truth.get(prn) {
                                    Some(t) => t + sn * z,
                                    None => rbar[j] + self.cfg.rbpf.new_sat_sigma_m * z,
                                }
                            })
                            .collect()
                    })
                    .collect()
            }
            BiasInit::Map => {
                // Candidate common offsets e from a wide prior, weighted by the map.
                let s2 = self.cfg.measurement.sigma_z2_m2;
                let mut cof = nalgebra::Matrix2::zeros();
                for (_, f) in &fixes {
                    cof += f.cofactor.fixed_view::<2, 2>(0, 0) / fixes.len() as f64;
                }
                let sp = self.cfg.rbpf.init_spread_m;
                let spread = cof * (self.cfg.rbpf.init_spread_factor * s2)
                    + nalgebra::Matrix2::identity() * sp * sp;
                let l = spread
                    .cholesky()
                    .map(|c| c.l())
                    .unwrap_or_else(|| nalgebra::Matrix2::identity() * 3.0);
                let m = n * INIT_CANDIDATES_PER_PARTICLE;
                let mut cand = Vec::with_capacity(m);
                let mut lw = Vec::with_capacity(m);
                let mut scratch = Vec::new();
                for _ in 0..m {
                    let z = nalgebra::Vector2::new(
                        StandardNormal.sample(&mut rng),
                        StandardNormal.sample(&mut rng),
                    );
                    let e = l * z;
                    let mut w = 0.0;
                    for f in map_epochs.iter().flat_map(|&i| &window[i]) {
                        let c = f.cofactor * s2;
                        let g = Gaussian2 {
                            mean: [f.xy[0] - e[0], f.xy[1] - e[1]],
                            cov: [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]],
                        };
                        let p = on_lane_probability_exact(
                            self.ctx.lanes.as_ref(),
                            &g,
                            None,
                            &mut scratch,
                        );
                        w += p.max(self.cfg.map.min_lane_probability).ln();
                    }
                    cand.push(e);
                    lw.push(w);
                }
                let w = normalise_log_weights(&mut lw).unwrap_or_else(|| vec![1.0 / m as f64; m]);
                let idx = systematic(&w, n, rng.random::<f64>());
                idx.iter()
                    .map(|&i| {
                        let e = cand[i]
                            + nalgebra::Vector2::new(
                                StandardNormal.sample(&mut rng),
                                StandardNormal.sample(&mut rng),
                            ) * INIT_JITTER_M;
                        (0..ns)
                            .map(|j| rbar[j] + gbar[j][0] * e[0] + gbar[j][1] * e[1])
                            .collect()
                    })
                    .collect()
            }
        };
        self.parts = biases
            .into_iter()
            .map(|bias| {
                let veh = fixes
                    .iter()
                    .map(|(_, f)| {
                        let c: Vec<f64> = f
                            .geom
                            .sats
                            .iter()
                            .map(|s| bias[prns.binary_search(&s.prn).expect("slot")])
                            .collect();
                        Some(VehFilter {
                            ekf: super::single::ekf_from_fix(&self.cfg, f, &Self::fix_shift(f, &c)),
                            adapt: 1.0,
                            manoeuvre: true,
                        })
                    })
                    .collect();
                Particle { bias, veh }
            })
            .collect();
        self.logw = vec![-(n as f64).ln(); n];
        true
    }

    /// Adds vehicles seen for the first time (or after being forgotten) to every particle.
    fn join_vehicles(&mut self, epoch: &GroupEpoch) -> Vec<usize> {
        let mut fresh = Vec::new();
        for ve in &epoch.vehicles {
            if self.veh_slot(&ve.id).is_some() {
                continue;
            }
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                continue;
            };
            let slots: Vec<Option<usize>> =
                f.geom.sats.iter().map(|s| self.sat_slot(s.prn)).collect();
            self.vehs.push(VehSlot {
                id: ve.id.clone(),
                last: epoch.time,
                lock: VecDeque::new(),
            });
            let vslot = self.vehs.len() - 1;
            for p in &mut self.parts {
                let c: Vec<f64> = slots.iter().map(|s| s.map_or(0.0, |j| p.bias[j])).collect();
                p.veh.push(Some(VehFilter {
                    ekf: super::single::ekf_from_fix(&self.cfg, &f, &Self::fix_shift(&f, &c)),
                    adapt: 1.0,
                    manoeuvre: true,
                }));
            }
            fresh.push(vslot);
        }
        fresh
    }

    /// Seeds satellites seen for the first time in every particle from the group's residuals
    /// given that particle's vehicles.
    fn seed_new_sats(&mut self, epoch: &GroupEpoch, work: &[VehWork]) {
        let mut new_prns: Vec<u8> = work
            .iter()
            .flat_map(|w| w.geom.sats.iter().map(|s| s.prn))
            .filter(|&prn| self.sat_slot(prn).is_none())
            .collect();
        new_prns.sort_unstable();
        new_prns.dedup();
        for prn in new_prns {
            self.sats.push(SatSlot {
                prn,
                last_seen: epoch.time,
            });
            let sz = self.cfg.measurement.sigma_z2_m2.sqrt();
            let seen: Vec<(usize, usize)> = work
                .iter()
                .enumerate()
                .filter_map(|(wi, w)| {
                    w.geom
                        .sats
                        .iter()
                        .position(|s| s.prn == prn)
                        .map(|k| (wi, k))
                })
                .collect();
            let seed = self.cfg.seed;
            let ei = self.epoch_index;
            for (pk, p) in self.parts.iter_mut().enumerate() {
                let mut acc = 0.0;
                let mut n = 0usize;
                for &(wi, k) in &seen {
                    let w = &work[wi];
                    if let Some(vf) = &p.veh[w.slot] {
                        let x = &vf.ekf.x;
                        let pos = w.geom.ecef(x[ekf::IX], x[ekf::IY]);
                        let (r, _, _) = w.geom.range_and_grad(k, &pos);
                        acc += w.geom.sats[k].rho_m - r - x[ekf::IB];
                        n += 1;
                    }
                }
                let mut rng = stream(seed, ei, pk as u64, 1000 + prn as u64);
                let z: f64 = StandardNormal.sample(&mut rng);
                let b = if n > 0 {
                    acc / n as f64 + z * sz / (n as f64).sqrt()
                } else {
                    z * self.cfg.rbpf.new_sat_sigma_m
                };
                p.bias.push(b);
            }
        }
    }

    fn drop_stale(&mut self, now: GpsTime) {
        let mut j = 0;
        while j < self.sats.len() {
            if now.diff_s(&self.sats[j].last_seen) > DROP_SAT_AFTER_S {
                self.sats.swap_remove(j);
                for p in &mut self.parts {
                    p.bias.swap_remove(j);
                }
            } else {
                j += 1;
            }
        }
        let mut i = 0;
        while i < self.vehs.len() {
            if now.diff_s(&self.vehs[i].last) > FORGET_AFTER_S {
                self.vehs.swap_remove(i);
                for p in &mut self.parts {
                    p.veh.swap_remove(i);
                }
            } else {
                i += 1;
            }
        }
    }

    fn direction_of(cfg: &EstimatorConfig, e: &Ekf) -> Option<DirectionFilter> {
        let (vx, vy) = (e.x[ekf::IVX], e.x[ekf::IVY]);
        let vsd = (e.p[(ekf::IVX, ekf::IVX)] + e.p[(ekf::IVY, ekf::IVY)])
            .max(0.0)
            .sqrt();
        let sp = (vx * vx + vy * vy).sqrt();
        if sp < 2.0 * vsd {
            return None;
        }
        super::single::direction(cfg, vx, vy)
    }

    /// One particle's update over the epoch's vehicles.
    #[allow(clippy::too_many_arguments)]
    fn update_particle(
        cfg: &EstimatorConfig,
        ctx: &Context,
        gate: &Gate,
        q: &[ProcessNoise; 2],
        p: &mut Particle,
        work: &[VehWork],
        mc_z: &[Vec<[f64; 2]>],
        rng: &mut rand::rngs::Xoshiro256PlusPlus,
        scratch: &mut Vec<u32>,
    ) -> ParticleOut {
        let ln2pi = (2.0 * std::f64::consts::PI).ln();
        let mut dlogw = 0.0;
        let mut rejected = vec![0u32; work.len()];
        let mut log_map = vec![0.0; work.len()];
        for (wi, w) in work.iter().enumerate() {
            let Some(vf) = p.veh[w.slot].as_mut() else {
                continue;
            };
            if !w.fresh {
                let qm = if cfg.motion.modes {
                    let u: f64 = rng.random();
                    if u < -(-cfg.motion.mode_switch_per_s * w.dt_s).exp_m1() {
                        vf.manoeuvre = !vf.manoeuvre;
                    }
                    &q[vf.manoeuvre as usize]
                } else {
                    &q[1]
                };
                let qt;
                let qm = if w.turn
                    && (vf.manoeuvre || !cfg.motion.modes || !cfg.motion.turn_manoeuvre_only)
                {
                    qt = ProcessNoise {
                        sigma_ay2_m2s4: qm.sigma_ay2_m2s4.max(cfg.motion.turn_sigma_ay2_m2s4),
                        ..*qm
                    };
                    &qt
                } else {
                    qm
                };
                vf.ekf = ekf::predict(&vf.ekf, qm, w.dt_s, vf.adapt);
                let x0 = vf.ekf.x;
                let pos = w.geom.ecef(x0[ekf::IX], x0[ekf::IY]);
                let ns = w.geom.sats.len();
                let mut rows = [(0.0, 0.0, 0.0, 0.0); MAX_SATS];
                let mut d2s = [0.0f64; MAX_SATS];
                for k in 0..ns.min(MAX_SATS) {
                    let (rg, gx, gy) = w.geom.range_and_grad(k, &pos);
                    let nu = w.geom.sats[k].rho_m - (rg + p.bias[w.sat_slot[k]] + x0[ekf::IB]);
                    let pv = ekf::innovation_variance(&vf.ekf.p, gx, gy, w.r_m2[k]);
                    rows[k] = (gx, gy, nu, pv);
                    d2s[k] = nu * nu / pv;
                }
                let ns = ns.min(MAX_SATS);
                let mut accept = [false; MAX_SATS];
                for k in 0..ns {
                    let u: f64 = rng.random();
                    let rej = gate.reject(d2s[k], u);
                    accept[k] = !rej;
                    let pv = rows[k].3;
                    if rej {
                        rejected[wi] += 1;
                        dlogw += -0.5 * (ln2pi + pv.ln()) - 0.5 * gate.t3;
                    } else if cfg.rbpf.weight == WeightForm::Paper {
                        dlogw += -0.5 * (ln2pi + pv.ln()) - 0.5 * d2s[k];
                    }
                }
                for k in 0..ns {
                    if !accept[k] {
                        continue;
                    }
                    let (gx, gy, nu, _) = rows[k];
                    let x = &vf.ekf.x;
                    let lin = gx * (x[ekf::IX] - x0[ekf::IX])
                        + gy * (x[ekf::IY] - x0[ekf::IY])
                        + (x[ekf::IB] - x0[ekf::IB]);
                    let nu_s = nu - lin;
                    let s = ekf::scalar_update_fast(&mut vf.ekf, gx, gy, nu_s, w.r_m2[k]);
                    if cfg.rbpf.weight == WeightForm::Exact {
                        dlogw += -0.5 * (ln2pi + s.ln()) - 0.5 * nu_s * nu_s / s;
                    }
                }
                if cfg.motion.adaptive && ns > 0 {
                    let mut v = d2s;
                    v[..ns].sort_by(f64::total_cmp);
                    let med = v[ns / 2] / CHI2_1_MEDIAN;
                    let a = (1.0 - ADAPT_GAIN) * vf.adapt + ADAPT_GAIN * med;
                    vf.adapt = a.clamp(1.0, cfg.motion.adaptive_max_scale);
                }
            }
            // Map weight.
            let e = &vf.ekf;
            let g = Gaussian2 {
                mean: [e.x[ekf::IX], e.x[ekf::IY]],
                cov: [
                    [e.p[(ekf::IX, ekf::IX)], e.p[(ekf::IX, ekf::IY)]],
                    [e.p[(ekf::IY, ekf::IX)], e.p[(ekf::IY, ekf::IY)]],
                ],
            };
            let dir = Self::direction_of(cfg, e);
            // Map weight, and the fit the loss-of-lock test reads (the same number except for
            // the centre-line weight, whose fit leaves out what a wide Gaussian pays).
            let (pm, fit) = match cfg.map.lane_probability {
                LaneProbability::Exact => {
                    let p =
                        on_lane_probability_exact(ctx.lanes.as_ref(), &g, dir.as_ref(), scratch);
                    (p, p)
                }
                LaneProbability::CentreLine => on_centre_line_weight(
                    ctx.lanes.as_ref(),
                    &g,
                    dir.as_ref(),
                    cfg.map.lateral_sigma_m,
                    scratch,
                ),
                LaneProbability::MonteCarlo => {
                    let p = on_lane_probability_mc_with(
                        ctx.lanes.as_ref(),
                        &g,
                        dir.as_ref(),
                        &mc_z[wi],
                        scratch,
                    );
                    (p, p)
                }
            };
            let floor = cfg.map.min_lane_probability;
            dlogw += pm.max(floor).ln();
            log_map[wi] = fit.max(floor).ln();
        }
        if !dlogw.is_finite() {
            dlogw = f64::NEG_INFINITY;
        }
        ParticleOut {
            dlogw,
            rejected,
            log_map,
        }
    }

    fn emit(
        &self,
        epoch: &GroupEpoch,
        w: &[f64],
        work: &[VehWork],
        rej: &[f64],
        reseeded: &[bool],
        sink: &mut dyn Sink,
    ) {
        let ess = effective_sample_size(w);
        for (wi, wk) in work.iter().enumerate() {
            let mut m = ekf::State::zeros();
            let mut tot = 0.0;
            for (p, &pw) in self.parts.iter().zip(w) {
                if let Some(vf) = &p.veh[wk.slot] {
                    m += vf.ekf.x * pw;
                    tot += pw;
                }
            }
            if tot <= 0.0 {
                continue;
            }
            m /= tot;
            let mut c = ekf::Cov::zeros();
            for (p, &pw) in self.parts.iter().zip(w) {
                if let Some(vf) = &p.veh[wk.slot] {
                    let d = vf.ekf.x - m;
                    c += (vf.ekf.p + d * d.transpose()) * (pw / tot);
                }
            }
            let mix = Ekf { x: m, p: c };
            let est = estimate_from_ekf(
                &self.ctx,
                &self.cfg,
                &self.vehs[wk.slot].id,
                epoch.time,
                &mix,
                wk.geom.z_m,
                Diagnostics {
                    used_sats: wk.geom.sats.len() as u32,
                    rejected_sats: rej[wi],
                    effective_sample_size: Some(ess),
                    reseeded: reseeded[wi],
                    uses_truth: self.uses_truth(),
                },
            );
            if finite_estimate(&est) {
                sink.vehicle(&est);
            }
        }
        for (j, s) in self.sats.iter().enumerate() {
            if s.last_seen != epoch.time {
                continue;
            }
            let m: f64 = self
                .parts
                .iter()
                .zip(w)
                .map(|(p, &pw)| p.bias[j] * pw)
                .sum();
            let v: f64 = self
                .parts
                .iter()
                .zip(w)
                .map(|(p, &pw)| (p.bias[j] - m).powi(2) * pw)
                .sum();
            if m.is_finite() && v.is_finite() {
                sink.common_bias(&CommonBiasEstimate {
                    time: epoch.time,
                    prn: s.prn,
                    bias_m: m,
                    sigma_m: v.sqrt(),
                });
            }
        }
    }

    fn resample_and_roughen(&mut self, w: &[f64], work: &[VehWork]) {
        let n = self.cfg.rbpf.particles;
        let ess = effective_sample_size(w);
        let due = match self.cfg.rbpf.resample {
            Resample::Always => true,
            Resample::Ess => ess < self.cfg.rbpf.ess_threshold * n as f64,
        };
        if !due {
            return;
        }
        // The common offset of each particle before resampling (mean over vehicles of its
        // position relative to the set's mean position of that vehicle), for the spread the
        // map weight removed this epoch (observed-direction roughening).
        let before = if self.cfg.rbpf.roughening_factor > 0.0
            && self.cfg.rbpf.roughening_mode == RougheningMode::Observed
        {
            let o = Self::common_offsets(&self.parts, self.vehs.len());
            Some((offset_cov(&o, None), offset_cov(&o, Some(w))))
        } else {
            None
        };
        // Moment-matched roughening: the offsets and their weighted mean and covariance before
        // resampling (the moments resampling must not change).
        let pre = (self.cfg.rbpf.roughening_factor > 0.0
            && self.cfg.rbpf.roughening_mode == RougheningMode::Moments)
            .then(|| {
                let o = Self::common_offsets(&self.parts, self.vehs.len());
                let m = o
                    .iter()
                    .zip(w)
                    .fold([0.0; 2], |m, (p, &pw)| [m[0] + pw * p[0], m[1] + pw * p[1]]);
                let c = offset_cov(&o, Some(w));
                (o, m, c)
            });
        let mut rng = stream(self.cfg.seed, self.epoch_index, u64::MAX, 31);
        let idx = systematic(w, n, rng.random::<f64>());
        // Copy into the spare set, reusing its allocations, then swap.
        self.spare.resize_with(n, || Particle {
            bias: Vec::new(),
            veh: Vec::new(),
        });
        for (dst, &i) in self.spare.iter_mut().zip(&idx) {
            dst.clone_from(&self.parts[i]);
        }
        std::mem::swap(&mut self.parts, &mut self.spare);
        self.logw = vec![-(n as f64).ln(); n];
        let f = self.cfg.rbpf.roughening_factor;
        if f <= 0.0 {
            return;
        }
        let min_sd = self.cfg.rbpf.roughening_min_m;
        // Roughening directions and standard deviations (2 x 2: columns are directions).
        let mode = self.cfg.rbpf.roughening_mode;
        // Liu-West shrinkage: per particle, the offset's pull toward the mean (a - 1)(o - mean).
        let mut pull: Vec<[f64; 2]> = Vec::new();
        let (dirs, sds) = match before {
            None if mode == RougheningMode::Moments => {
                let (o, mw, cw) = pre.expect("computed for this mode");
                let h = f.min(1.0);
                let a = (1.0 - h * h).sqrt();
                let or: Vec<[f64; 2]> = idx.iter().map(|&i| o[i]).collect();
                let mr = or.iter().fold([0.0; 2], |m, p| [m[0] + p[0], m[1] + p[1]]);
                let mr = [mr[0] / n as f64, mr[1] / n as f64];
                let cr = offset_cov(&or, None);
                // o' = m_w + a (o - m_r) + J^1/2 z with J = C_w - a^2 C_r (its positive part):
                // mean m_w and covariance C_w whatever resampling kept of the spread.
                pull = or
                    .iter()
                    .map(|p| {
                        [
                            mw[0] - mr[0] + (a - 1.0) * (p[0] - mr[0]),
                            mw[1] - mr[1] + (a - 1.0) * (p[1] - mr[1]),
                        ]
                    })
                    .collect();
                let e = nalgebra::SymmetricEigen::new(cw - cr * (a * a));
                let mut sds = [0.0; 2];
                for i in 0..2 {
                    sds[i] = e.eigenvalues[i].max(0.0).sqrt().max(min_sd);
                }
                (e.eigenvectors, sds)
            }
            None if mode == RougheningMode::Shrink => {
                let h = f.min(1.0);
                let a = (1.0 - h * h).sqrt();
                let o = Self::common_offsets(&self.parts, self.vehs.len());
                let c = offset_cov(&o, None);
                let m = o.iter().fold([0.0; 2], |m, p| [m[0] + p[0], m[1] + p[1]]);
                let m = [m[0] / n as f64, m[1] / n as f64];
                pull = o
                    .iter()
                    .map(|p| [(a - 1.0) * (p[0] - m[0]), (a - 1.0) * (p[1] - m[1])])
                    .collect();
                let e = nalgebra::SymmetricEigen::new(c);
                let mut sds = [0.0; 2];
                for i in 0..2 {
                    sds[i] = (h * e.eigenvalues[i].max(0.0).sqrt()).max(min_sd);
                }
                (e.eigenvectors, sds)
            }
            None => {
                // Isotropic: factor x the spread of the resampled set's common offset.
                let o = Self::common_offsets(&self.parts, self.vehs.len());
                let c = offset_cov(&o, None);
                let sd = (0.5 * (c[(0, 0)] + c[(1, 1)])).max(0.0).sqrt();
                let sr = (f * sd).max(min_sd);
                (nalgebra::Matrix2::identity(), [sr, sr])
            }
            Some((unweighted, weighted)) => {
                // Along each principal direction of the weighted spread: factor x that spread,
                // but no more than the spread the map weight removed there this epoch, so a
                // direction the map does not observe (a group on one straight street) is not
                // inflated epoch after epoch.
                let e = nalgebra::SymmetricEigen::new(weighted);
                let mut sds = [0.0; 2];
                for i in 0..2 {
                    let d = e.eigenvectors.column(i);
                    let lw = e.eigenvalues[i].max(0.0);
                    let lu = (d.transpose() * unweighted * d)[(0, 0)];
                    let jv = lw.min((lu - lw).max(0.0));
                    sds[i] = (f * jv.sqrt()).max(min_sd);
                }
                (e.eigenvectors, sds)
            }
        };
        // Mean range gradient per satellite slot over this epoch's vehicles.
        let ns = self.sats.len();
        let mut g = vec![[0.0; 2]; ns];
        let mut gc = vec![0usize; ns];
        for wk in work {
            let p0 = wk.geom.p0;
            for (k, &j) in wk.sat_slot.iter().enumerate() {
                let (_, gx, gy) = wk.geom.range_and_grad(k, &p0);
                g[j][0] += gx;
                g[j][1] += gy;
                gc[j] += 1;
            }
        }
        for j in 0..ns {
            if gc[j] > 0 {
                g[j][0] /= gc[j] as f64;
                g[j][1] /= gc[j] as f64;
            }
        }
        let seed = self.cfg.seed;
        let ei = self.epoch_index;
        for (k, p) in self.parts.iter_mut().enumerate() {
            let mut r = stream(seed, ei, k as u64, 41);
            let z0: f64 = StandardNormal.sample(&mut r);
            let z1: f64 = StandardNormal.sample(&mut r);
            let a = [sds[0] * z0, sds[1] * z1];
            let pl = pull.get(k).copied().unwrap_or([0.0; 2]);
            let eta = [
                dirs[(0, 0)] * a[0] + dirs[(0, 1)] * a[1] + pl[0],
                dirs[(1, 0)] * a[0] + dirs[(1, 1)] * a[1] + pl[1],
            ];
            for v in p.veh.iter_mut().flatten() {
                v.ekf.x[ekf::IX] += eta[0];
                v.ekf.x[ekf::IY] += eta[1];
            }
            for j in 0..ns {
                p.bias[j] -= g[j][0] * eta[0] + g[j][1] * eta[1];
            }
        }
    }
}

impl Rbpf {
    /// Each particle's common offset: the mean over its vehicles of the vehicle's position
    /// relative to the set's (unweighted) mean position of that vehicle.
    fn common_offsets(parts: &[Particle], nv: usize) -> Vec<[f64; 2]> {
        let mut mean = vec![[0.0; 2]; nv];
        let mut cnt = vec![0usize; nv];
        for p in parts {
            for (i, v) in p.veh.iter().enumerate() {
                if let Some(vf) = v {
                    mean[i][0] += vf.ekf.x[ekf::IX];
                    mean[i][1] += vf.ekf.x[ekf::IY];
                    cnt[i] += 1;
                }
            }
        }
        for i in 0..nv {
            if cnt[i] > 0 {
                mean[i][0] /= cnt[i] as f64;
                mean[i][1] /= cnt[i] as f64;
            }
        }
        parts
            .iter()
            .map(|p| {
                let mut o = [0.0; 2];
                let mut k = 0;
                for (i, v) in p.veh.iter().enumerate() {
                    if let Some(vf) = v {
                        o[0] += vf.ekf.x[ekf::IX] - mean[i][0];
                        o[1] += vf.ekf.x[ekf::IY] - mean[i][1];
                        k += 1;
                    }
                }
                if k > 0 {
                    [o[0] / k as f64, o[1] / k as f64]
                } else {
                    o
                }
            })
            .collect()
    }
}

/// Covariance of 2-D points, unweighted (`None`) or with normalised weights.
fn offset_cov(o: &[[f64; 2]], w: Option<&[f64]>) -> nalgebra::Matrix2<f64> {
    let n = o.len().max(1) as f64;
    let wt = |k: usize| w.map_or(1.0 / n, |w| w[k]);
    let mut m = [0.0; 2];
    for (k, p) in o.iter().enumerate() {
        m[0] += wt(k) * p[0];
        m[1] += wt(k) * p[1];
    }
    let mut c = nalgebra::Matrix2::zeros();
    for (k, p) in o.iter().enumerate() {
        let d = nalgebra::Vector2::new(p[0] - m[0], p[1] - m[1]);
        c += d * d.transpose() * wt(k);
    }
    c
}

impl Estimator for Rbpf {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        if let Some(prev) = self.last_time {
            if epoch.time.diff_s(&prev) <= 0.0 {
                return Err(EstimateError::TimeOrder {
                    time: epoch.time,
                    previous: prev,
                });
            }
        }
        self.history.push_back(epoch.clone());
        while self
            .history
            .front()
            .is_some_and(|e| epoch.time.diff_s(&e.time) > self.cfg.rbpf.init_window_s + 1e-9)
        {
            self.history.pop_front();
        }
        let mut fresh_all = false;
        if self.parts.is_empty() {
            self.lock.clear();
            if !self.initialise(epoch) {
                self.epoch_index += 1;
                return Ok(());
            }
            fresh_all = true;
        } else {
            // Predict the biases.
            let dt = self
                .last_time
                .map_or(self.cfg.dt_s, |t| epoch.time.diff_s(&t));
            let (phi, sc) = bias_transition(&self.cfg, dt);
            let (seed, ei) = (self.cfg.seed, self.epoch_index);
            for (k, p) in self.parts.iter_mut().enumerate() {
                let mut r = stream(seed, ei, k as u64, 51);
                for b in p.bias.iter_mut() {
                    let z: f64 = StandardNormal.sample(&mut r);
                    *b = phi * *b + sc * z;
                }
            }
        }
        let fresh = if fresh_all {
            (0..self.vehs.len()).collect()
        } else {
            self.join_vehicles(epoch)
        };
        let mut work = self.make_work(epoch, &fresh);
        self.seed_new_sats(epoch, &work);
        for w in work.iter_mut() {
            w.sat_slot = w
                .geom
                .sats
                .iter()
                .map(|s| self.sat_slot(s.prn).expect("seeded"))
                .collect();
        }
        for w in &work {
            for s in &w.geom.sats {
                if let Some(j) = self.sat_slot(s.prn) {
                    self.sats[j].last_seen = epoch.time;
                }
            }
        }
        // Update every particle (in parallel; each has its own random stream).
        let (cfg, ctx, gate, q) = (&self.cfg, &self.ctx, &self.gate, &self.q);
        let (seed, ei) = (cfg.seed, self.epoch_index);
        // Monte Carlo map weight: one set of N_m standard-normal pairs per vehicle and epoch,
        // shared by the particles (common random numbers).
        let mc_z: Vec<Vec<[f64; 2]>> = if cfg.map.lane_probability == LaneProbability::MonteCarlo {
            work.iter()
                .map(|w| {
                    let mut r = stream(seed, ei, w.slot as u64, 61);
                    (0..cfg.map.mc_samples)
                        .map(|_| [StandardNormal.sample(&mut r), StandardNormal.sample(&mut r)])
                        .collect()
                })
                .collect()
        } else {
            Vec::new()
        };
        let outs: Vec<ParticleOut> = self
            .parts
            .par_iter_mut()
            .enumerate()
            .with_min_len(8)
            .map_init(Vec::new, |scratch, (k, p)| {
                let mut rng = stream(seed, ei, k as u64, 1);
                Self::update_particle(cfg, ctx, gate, q, p, &work, &mc_z, &mut rng, scratch)
            })
            .collect();
        for (lw, o) in self.logw.iter_mut().zip(&outs) {
            *lw += o.dlogw;
        }
        let mut w = normalise_log_weights(&mut self.logw);
        let mut rej = vec![0.0; work.len()];
        let mut rejoined = vec![false; work.len()];
        if let Some(wv) = &w {
            for (o, &pw) in outs.iter().zip(wv) {
                for (i, &r) in o.rejected.iter().enumerate() {
                    rej[i] += pw * r as f64;
                }
            }
            match self.judge_lock(epoch.time, wv, &outs, &work, &rej) {
                Lock::Held => {}
                Lock::GroupLost => {
                    self.lock_reseeds += 1;
                    w = None;
                }
                Lock::VehiclesLost(lost) => {
                    self.rejoin_vehicles(epoch, &work, &lost);
                    self.rejoins += lost.len() as u64;
                    for wi in lost {
                        rejoined[wi] = true;
                    }
                }
            }
        }
        if w.is_none() {
            // Every weight vanished, or the lock is lost: re-seed the group from this epoch
            // (and its window) and say so.
            self.reseeds += 1;
            self.parts.clear();
            self.lock.clear();
            if !self.initialise(epoch) {
                self.epoch_index += 1;
                return Ok(());
            }
            let fresh: Vec<usize> = (0..self.vehs.len()).collect();
            work = self.make_work(epoch, &fresh);
            for wk in work.iter_mut() {
                wk.sat_slot = wk
                    .geom
                    .sats
                    .iter()
                    .map(|s| self.sat_slot(s.prn).expect("slot"))
                    .collect();
            }
            let n = self.parts.len();
            w = Some(vec![1.0 / n as f64; n]);
            rej = vec![0.0; work.len()];
            rejoined = vec![true; work.len()];
        }
        let w = w.expect("weights");
        self.emit(epoch, &w, &work, &rej, &rejoined, sink);
        for wk in &work {
            self.vehs[wk.slot].last = epoch.time;
        }
        self.resample_and_roughen(&w, &work);
        self.drop_stale(epoch.time);
        self.last_time = Some(epoch.time);
        self.epoch_index += 1;
        Ok(())
    }

    fn method(&self) -> &'static str {
        self.method
    }
}

impl Rbpf {
    /// Records this epoch's lock statistics (group and per vehicle) and judges the windows
    /// (see `rbpf.lock_window_s`): the group has lost lock when the particle set holds biases
    /// the pseudo-ranges or the map keep contradicting; a vehicle has when its own EKFs do
    /// (e.g. a gate that keeps rejecting every pseudo-range of a vehicle whose prediction
    /// drifted away).
    fn judge_lock(
        &mut self,
        time: GpsTime,
        w: &[f64],
        outs: &[ParticleOut],
        work: &[VehWork],
        rej: &[f64],
    ) -> Lock {
        let win = self.cfg.rbpf.lock_window_s;
        if win <= 0.0 {
            return Lock::Held;
        }
        let (max_rej, min_map) = (
            self.cfg.rbpf.lock_max_rejected,
            self.cfg.rbpf.lock_min_lane_probability.ln(),
        );
        let (mut n_pr, mut n_rej, mut n_v, mut map_sum) = (0usize, 0.0, 0usize, 0.0);
        let mut lost_vehicles = Vec::new();
        for (wi, wk) in work.iter().enumerate() {
            if wk.fresh {
                continue;
            }
            let n = wk.geom.sats.len().min(MAX_SATS);
            let lm: f64 = outs.iter().zip(w).map(|(o, &pw)| pw * o.log_map[wi]).sum();
            n_pr += n;
            n_rej += rej[wi];
            n_v += 1;
            map_sum += lm;
            let share = rej[wi] / n.max(1) as f64;
            let slot = &mut self.vehs[wk.slot];
            if let Some((s, m)) = push_window(&mut slot.lock, time, share, lm, win) {
                if s > max_rej || m < min_map {
                    lost_vehicles.push(wi);
                }
            }
        }
        if n_pr == 0 {
            return Lock::Held;
        }
        let share = n_rej / n_pr as f64;
        let group = push_window(&mut self.lock, time, share, map_sum / n_v as f64, win);
        // The common biases are wrong when the group's pseudo-ranges keep being rejected, or
        // when most vehicles lost lock at once; one vehicle alone is re-initialised.
        if group.is_some_and(|(s, _)| s > max_rej) || 2 * lost_vehicles.len() > n_v {
            Lock::GroupLost
        } else if !lost_vehicles.is_empty() {
            Lock::VehiclesLost(lost_vehicles)
        } else {
            Lock::Held
        }
    }

    /// Re-initialises the vehicles of `work` indices `lost` in every particle from their
    /// current fix corrected by that particle's biases (as a joining vehicle).
    fn rejoin_vehicles(&mut self, epoch: &GroupEpoch, work: &[VehWork], lost: &[usize]) {
        for &wi in lost {
            let slot = work[wi].slot;
            let Some(ve) = epoch.vehicles.iter().find(|v| v.id == self.vehs[slot].id) else {
                continue;
            };
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                continue;
            };
            let slots: Vec<Option<usize>> =
                f.geom.sats.iter().map(|s| self.sat_slot(s.prn)).collect();
            for p in &mut self.parts {
                let c: Vec<f64> = slots.iter().map(|s| s.map_or(0.0, |j| p.bias[j])).collect();
                p.veh[slot] = Some(VehFilter {
                    ekf: super::single::ekf_from_fix(&self.cfg, &f, &Self::fix_shift(&f, &c)),
                    adapt: 1.0,
                    manoeuvre: true,
                });
            }
            self.vehs[slot].lock.clear();
        }
    }

    /// Whether `xy` is within `motion.turn_radius_m` of a turning junction-internal lane (false
    /// while the turn noise is off).
    fn near_turn(&self, xy: [f64; 2]) -> bool {
        if self.cfg.motion.turn_sigma_ay2_m2s4 <= 0.0 {
            return false;
        }
        let r = self.cfg.motion.turn_radius_m;
        let mut near = Vec::new();
        self.ctx.lanes.segments_near(xy, r, &mut near);
        let segs = self.ctx.lanes.segments();
        near.iter()
            .any(|&i| self.turn_segs[i as usize] && segs[i as usize].distance_m(xy) <= r)
    }

    fn make_work(&self, epoch: &GroupEpoch, fresh: &[usize]) -> Vec<VehWork> {
        let mut work = Vec::new();
        for ve in &epoch.vehicles {
            let Some(slot) = self.veh_slot(&ve.id) else {
                continue;
            };
            let is_fresh = fresh.contains(&slot);
            let dt = epoch.time.diff_s(&self.vehs[slot].last);
            // Reference point: the particles' mean predicted position.
            let mut xy = [0.0; 2];
            let mut c = 0usize;
            for p in &self.parts {
                if let Some(vf) = &p.veh[slot] {
                    let dtp = if is_fresh { 0.0 } else { dt };
                    xy[0] += vf.ekf.x[ekf::IX] + dtp * vf.ekf.x[ekf::IVX];
                    xy[1] += vf.ekf.x[ekf::IY] + dtp * vf.ekf.x[ekf::IVY];
                    c += 1;
                }
            }
            if c == 0 {
                continue;
            }
            xy = [xy[0] / c as f64, xy[1] / c as f64];
            let geom = VehicleGeometry::new(
                &self.ctx.proj,
                xy,
                self.ctx.height_at(xy),
                ve,
                mask_rad(&self.cfg),
            );
            if geom.sats.is_empty() {
                continue;
            }
            work.push(VehWork {
                slot,
                sat_slot: Vec::new(),
                dt_s: dt,
                fresh: is_fresh,
                turn: self.near_turn(xy),
                r_m2: geom
                    .sats
                    .iter()
                    .map(|s| {
                        pseudorange_variance_m2(
                            &self.cfg,
                            super::input::elevation_rad(&geom.p0, &s.sat_m),
                        )
                    })
                    .collect(),
                geom,
            });
        }
        work
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn underflowed_weights_reseed_the_group_and_say_so() {
        let (s, mut f) = synthetic_filter_with(2, 60, |_| {});
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..30] {
            f.step(e, &mut out).unwrap();
        }
        assert!(out.iter().all(|e| !e.diag.reseeded));
        // Force every weight to underflow: the next epoch must re-seed and report it.
        for w in f.logw.iter_mut() {
            *w = f64::NEG_INFINITY;
        }
        out.clear();
        f.step(&s.epochs[30], &mut out).unwrap();
        assert_eq!(f.reseeds(), 1);
        assert!(
            !out.is_empty() && out.iter().all(|e| e.diag.reseeded),
            "{out:?}"
        );
        out.clear();
        for e in &s.epochs[31..] {
            f.step(e, &mut out).unwrap();
        }
        assert!(
            out.iter()
                .all(|e| !e.diag.reseeded
                    && e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite()))
        );
    }

    fn synthetic_filter(seed: u64) -> (crate::testkit::synthetic::Scenario, Rbpf) {
        synthetic_filter_with(seed, 150, |_| {})
    }

    /// The synthetic scenario of `seed` with `epochs` epochs and an `rbpf` on it with the
    /// defaults changed by `tweak`.
    fn synthetic_filter_with(
        seed: u64,
        epochs: usize,
        tweak: impl FnOnce(&mut EstimatorConfig),
    ) -> (crate::testkit::synthetic::Scenario, Rbpf) {
        use crate::testkit::synthetic::{generate, ScenarioParams};
        let s = generate(&ScenarioParams {
            seed,
            epochs,
            ..Default::default()
        });
        let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
        let ctx = Context::new(proj, &s.map, s.ground_height_m);
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m;
        tweak(&mut cfg);
        let f = Rbpf::new(ctx, cfg, None, "rbpf").unwrap();
        (s, f)
    }

    #[test]
    fn wrong_biases_in_every_particle_are_detected_and_the_group_reseeded() {
        let (s, mut f) = synthetic_filter(3);
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..40] {
            f.step(e, &mut out).unwrap();
        }
        assert_eq!((f.reseeds(), f.rejoins()), (0, 0));
        // Every particle now holds biases 8 m off, alternating in sign over the satellites:
        // no common offset explains them and most pseudo-ranges fail the gate.
        for p in f.parts.iter_mut() {
            for (j, b) in p.bias.iter_mut().enumerate() {
                *b += if j % 2 == 0 { 8.0 } else { -8.0 };
            }
        }
        out.clear();
        for e in &s.epochs[40..70] {
            f.step(e, &mut out).unwrap();
        }
        assert_eq!(f.lock_reseeds(), 1, "rejoins {}", f.rejoins());
        assert!(out.iter().any(|e| e.diag.reseeded));
        out.clear();
        for e in &s.epochs[70..] {
            f.step(e, &mut out).unwrap();
        }
        assert_eq!(f.lock_reseeds(), 1);
        assert!(
            out.iter()
                .all(|e| !e.diag.reseeded
                    && e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite()))
        );
    }

    #[test]
    fn one_lost_vehicle_is_rejoined_alone() {
        let (s, mut f) = synthetic_filter(4);
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..40] {
            f.step(e, &mut out).unwrap();
        }
        // Vehicle slot 0's EKFs jump 25 m north in every particle: its gate rejects every
        // pseudo-range from then on and its prediction sits off every lane.
        for p in f.parts.iter_mut() {
            if let Some(v) = p.veh[0].as_mut() {
                v.ekf.x[ekf::IY] += 25.0;
            }
        }
        let id = f.vehs[0].id.clone();
        out.clear();
        for e in &s.epochs[40..70] {
            f.step(e, &mut out).unwrap();
        }
        assert_eq!((f.lock_reseeds(), f.rejoins()), (0, 1));
        assert!(out
            .iter()
            .filter(|e| e.diag.reseeded)
            .all(|e| e.vehicle == id));
        assert!(out.iter().any(|e| e.diag.reseeded));
    }

    #[test]
    fn robust_mean_leaves_out_outliers() {
        assert_eq!(robust_mean(&mut Vec::new()), 0.0);
        assert_eq!(robust_mean(&mut [2.0]), 2.0);
        let mut v = [1.0, 1.2, 0.8, 1.1, 0.9, 9.0];
        assert!((robust_mean(&mut v) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn observed_roughening_leaves_an_unweighted_offset_alone() {
        // Spread of the common offset after one resampling with uniform weights (systematic
        // resampling then keeps every particle once, and the map removed no spread).
        let spread_growth = |mode: RougheningMode| {
            let (s, mut f) = synthetic_filter_with(4, 40, |cfg| {
                cfg.rbpf.roughening_mode = mode;
                cfg.rbpf.resample = Resample::Always;
            });
            let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
            for e in &s.epochs[..30] {
                f.step(e, &mut out).unwrap();
            }
            let trace = |f: &Rbpf| {
                let c = offset_cov(&Rbpf::common_offsets(&f.parts, f.vehs.len()), None);
                c[(0, 0)] + c[(1, 1)]
            };
            let before = trace(&f);
            let n = f.parts.len();
            let work = f.make_work(&s.epochs[30], &[]);
            f.resample_and_roughen(&vec![1.0 / n as f64; n], &work);
            (before, trace(&f))
        };
        let (b, a) = spread_growth(RougheningMode::Observed);
        // Only the floor's jitter (0.01 m per axis) is added: 2e-4 m^2 expected.
        assert!((a - b).abs() < 1e-3 && b > 1e-3, "{b} -> {a}");
        let (b, a) = spread_growth(RougheningMode::Isotropic);
        // Isotropic: factor 1 x the spread, the variance about doubles.
        assert!(a > 1.5 * b, "{b} -> {a}");
    }

    #[test]
    fn gauss_markov_anchor_keeps_the_prior_spread_and_the_random_walk_is_the_default() {
        let mut cfg = EstimatorConfig::default();
        let (phi, sd) = bias_transition(&cfg, 0.1);
        assert_eq!(phi, 1.0);
        assert!((sd - 0.1 * cfg.rbpf.sigma_c2_m2s2.sqrt()).abs() < 1e-15);
        cfg.rbpf.bias_correlation_s = 300.0;
        cfg.rbpf.bias_prior_sigma_m = 2.0;
        cfg.rbpf.sigma_c2_m2s2 = 0.0;
        let (phi, sd) = bias_transition(&cfg, 0.1);
        assert!((phi - (-0.1f64 / 300.0).exp()).abs() < 1e-15);
        // Stationary: a bias with variance sigma_p^2 keeps it.
        let v = phi * phi * 4.0 + sd * sd;
        assert!((v - 4.0).abs() < 1e-12, "{v}");
        // Mean reversion: after tau the mean is down to 1/e.
        assert!((phi.powi(3000) - (-1.0f64).exp()).abs() < 1e-9);
    }

    #[test]
    fn elevation_model_adds_variance_at_low_elevation_only_when_on() {
        let mut cfg = EstimatorConfig::default();
        assert_eq!(pseudorange_variance_m2(&cfg, 0.1), 1.0);
        cfg.measurement.elevation_sigma0_m = 3.0;
        cfg.measurement.elevation_scale_deg = 15.0;
        assert!((pseudorange_variance_m2(&cfg, 0.0) - 10.0).abs() < 1e-12);
        let at30 = pseudorange_variance_m2(&cfg, 30f64.to_radians());
        assert!((at30 - (1.0 + (3.0 * (-2.0f64).exp()).powi(2))).abs() < 1e-12);
        assert!(pseudorange_variance_m2(&cfg, 90f64.to_radians()) < 1.001);
    }

    #[test]
    fn only_turning_junction_lanes_are_turn_segments() {
        use crate::map::{EdgeFunction, Lane, RoadMap};
        let lane = |id: &str, f: EdgeFunction, shape: Vec<[f64; 2]>| Lane {
            id: id.into(),
            edge_id: id.into(),
            function: f,
            index: 0,
            width_m: 3.2,
            speed_mps: 13.9,
            length_m: 0.0,
            shape,
            z_m: vec![],
            allows_vehicles: true,
        };
        let map = RoadMap {
            lanes: vec![
                // A normal lane with a bend: not a junction lane.
                lane(
                    "a_0",
                    EdgeFunction::Normal,
                    vec![[-100.0, 0.0], [0.0, 0.0], [0.0, 100.0]],
                ),
                // Right turn through a junction (90 degrees in three pieces).
                lane(
                    ":j_0_0",
                    EdgeFunction::Internal,
                    vec![[200.0, 0.0], [205.0, -1.0], [209.0, -5.0], [210.0, -10.0]],
                ),
                // Straight through the junction.
                lane(
                    ":j_1_0",
                    EdgeFunction::Internal,
                    vec![[200.0, 3.0], [215.0, 3.0]],
                ),
            ],
            ..Default::default()
        };
        let set = crate::map::prob::LaneSet::from_map(&map);
        let t = turning_segments(&set, 30.0);
        let segs = set.segments();
        assert_eq!(t.len(), segs.len());
        for (sg, &flag) in segs.iter().zip(&t) {
            assert_eq!(flag, sg.lane == 1, "lane {}", sg.lane);
        }
        // A 90 degree turn is no turn for a 100 degree threshold.
        assert!(turning_segments(&set, 100.0).iter().all(|&f| !f));
    }

    #[test]
    fn moment_matched_roughening_keeps_the_weighted_mean_and_spread() {
        let (s, mut f) = synthetic_filter_with(4, 40, |cfg| {
            cfg.rbpf.roughening_mode = RougheningMode::Moments;
            cfg.rbpf.roughening_factor = 0.5;
            cfg.rbpf.resample = Resample::Always;
        });
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..30] {
            f.step(e, &mut out).unwrap();
        }
        // Each particle's mean position over its vehicles (every particle holds every vehicle
        // here, so these differ from the common offsets by one constant).
        let centroids = |f: &Rbpf| -> Vec<[f64; 2]> {
            f.parts
                .iter()
                .map(|p| {
                    let v: Vec<&VehFilter> = p.veh.iter().flatten().collect();
                    let k = v.len() as f64;
                    [
                        v.iter().map(|x| x.ekf.x[ekf::IX]).sum::<f64>() / k,
                        v.iter().map(|x| x.ekf.x[ekf::IY]).sum::<f64>() / k,
                    ]
                })
                .collect()
        };
        let c = centroids(&f);
        let n = c.len();
        // Uneven weights: the particles furthest east weigh the most.
        let mut lw: Vec<f64> = c.iter().map(|p| (p[0] - c[0][0]) / 0.2).collect();
        let w = normalise_log_weights(&mut lw).unwrap();
        let mw = c
            .iter()
            .zip(&w)
            .fold([0.0; 2], |m, (p, &pw)| [m[0] + pw * p[0], m[1] + pw * p[1]]);
        let cw = offset_cov(&c, Some(&w));
        let tr = |m: &nalgebra::Matrix2<f64>| m[(0, 0)] + m[(1, 1)];
        assert!(tr(&cw) > 1e-4, "{cw}");
        let work = f.make_work(&s.epochs[30], &[]);
        f.resample_and_roughen(&w, &work);
        let c2 = centroids(&f);
        assert_eq!(c2.len(), n);
        let m2 = c2.iter().fold([0.0; 2], |m, p| {
            [m[0] + p[0] / n as f64, m[1] + p[1] / n as f64]
        });
        let cr = offset_cov(&c2, None);
        // Mean: exact up to the jitter's sampling noise (sd / sqrt(n)).
        let tol = 4.0 * (tr(&cw) / n as f64).sqrt();
        let d = ((m2[0] - mw[0]).powi(2) + (m2[1] - mw[1]).powi(2)).sqrt();
        assert!(d < tol, "mean moved {d} m (tolerance {tol})");
        // Spread: the weighted one, up to sampling noise.
        assert!(
            (tr(&cr) / tr(&cw) - 1.0).abs() < 0.3,
            "{} vs {}",
            tr(&cr),
            tr(&cw)
        );
    }

    #[test]
    fn gate_thresholds_and_decisions() {
        let g = Gate::new(0.95, 1.0, 0.99);
        assert!((g.t1 - 3.841_458_820_694_124).abs() < 1e-6, "{}", g.t1);
        assert!((g.t3 - 6.634_896_601_021_214).abs() < 1e-6);
        assert!(g.t2.is_infinite());
        // Below F^-1(alpha1): always accepted, whatever u.
        assert!(!g.reject(3.0, 0.0));
        // D^2 = 6.635: F = 0.99, rejection probability (0.99 - 0.95)/0.05 = 0.8.
        assert!(g.reject(g.t3, 0.79));
        assert!(!g.reject(g.t3, 0.81));
        // Huge D^2: F -> 1, rejection probability -> 1.
        assert!(g.reject(100.0, 0.999_999));
        // alpha2 < 1: above F^-1(alpha2) rejected with certainty.
        let g2 = Gate::new(0.95, 0.99, 0.99);
        assert!(g2.reject(7.0, 1.0));
        assert!((Gate::cdf(3.841_458_820_694_124) - 0.95).abs() < 1e-9);
    }
}
