//! Step 5: systematic resampling ([`crate::estimate::resample::systematic`]), every epoch (the
//! paper) or when the effective sample size falls below `rbpf.ess_threshold` times the
//! particle count, then coopnav's optional roughening.
//!
//! Roughening moves a particle's common offset and all its vehicles together (x += eta,
//! C -= g eta with g the mean range gradient per satellite), which keeps the pseudo-range fit
//! and lets the map keep exploring the offset after resampling collapsed it. Kernels (chosen
//! once, [`Resampler::new`]): *isotropic*, factor x the resampled set's common-offset spread
//! in every direction; *observed*, along each principal direction of the weighted spread at
//! most the spread the map weight removed there this epoch beyond what weighting removes by
//! chance, so an offset the map cannot see (a group on one straight street) is not inflated
//! epoch after epoch.
use super::super::ekf;
use super::super::resample::{effective_sample_size, stream, systematic, Stream};
use super::{Particle, Rbpf, VehWork};
use crate::estimate::config::{RbpfConfig, Resample, RougheningMode};
use crate::map::prob::SegmentSource;
use nalgebra::Matrix2;
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};

/// The roughening kernel: directions (columns) and standard deviations (m) along them.
type Kernel = (Matrix2<f64>, [f64; 2]);

/// The common offsets' spread before resampling, for [`Observed`].
#[derive(Debug, Clone, Copy)]
struct Before {
    /// Unweighted covariance (m^2).
    unweighted: Matrix2<f64>,
    /// Weighted covariance (m^2).
    weighted: Matrix2<f64>,
    /// Effective sample size of the weights.
    ess: f64,
    /// Particle count.
    n: f64,
}

/// A roughening kernel's shape.
trait Roughening: Send + Sync {
    /// What the kernel needs of the weighted set before resampling (`w` its weights).
    fn observe(&self, _offsets: &[[f64; 2]], _w: &[f64]) -> Option<Before> {
        None
    }
    /// The kernel from the resampled set (`nv` vehicle slots) and [`Roughening::observe`]'s
    /// result.
    fn kernel(&self, parts: &[Particle], nv: usize, before: Option<Before>) -> Kernel;
}

/// The same standard deviation in every direction: factor x the set's spread.
struct Isotropic {
    factor: f64,
    min_sd_m: f64,
}

impl Roughening for Isotropic {
    fn kernel(&self, parts: &[Particle], nv: usize, _before: Option<Before>) -> Kernel {
        let c = offset_cov(&common_offsets(parts, nv), None);
        let sd = (0.5 * (c[(0, 0)] + c[(1, 1)])).max(0.0).sqrt();
        let sr = (self.factor * sd).max(self.min_sd_m);
        (Matrix2::identity(), [sr, sr])
    }
}

/// [`Observed`] counts a reduction of the spread as the map weight's only beyond this many
/// standard deviations of the reduction that weights blind to the offset leave by chance.
const CHANCE_REDUCTION_SDS: f64 = 2.0;

/// Per principal direction of the weighted spread: at most what the map weight removed.
///
/// Weights that know nothing of the offset along a direction still change its spread by
/// chance: for weights independent of offsets of variance v, the weighted variance differs
/// from the unweighted one by about v sqrt(2 (1/ESS - 1/N)) (one standard deviation; the
/// fourth moment of a Gaussian). Counting that chance reduction as the map's, while a chance
/// increase is never taken back, made the spread along a blind direction grow at every
/// resampling, geometrically (a group alone on a straight road: 2 m to 70 m in 30 s). Only the
/// reduction beyond [`CHANCE_REDUCTION_SDS`] of those deviations is put back.
struct Observed {
    factor: f64,
    min_sd_m: f64,
}

impl Roughening for Observed {
    fn observe(&self, offsets: &[[f64; 2]], w: &[f64]) -> Option<Before> {
        Some(Before {
            unweighted: offset_cov(offsets, None),
            weighted: offset_cov(offsets, Some(w)),
            ess: effective_sample_size(w),
            n: w.len() as f64,
        })
    }

    fn kernel(&self, _parts: &[Particle], _nv: usize, before: Option<Before>) -> Kernel {
        let b = before.expect("observed before resampling");
        let chance = (2.0 * (1.0 / b.ess - 1.0 / b.n)).max(0.0).sqrt();
        let e = nalgebra::SymmetricEigen::new(b.weighted);
        let mut sds = [0.0; 2];
        for i in 0..2 {
            let d = e.eigenvectors.column(i);
            let lw = e.eigenvalues[i].max(0.0);
            let lu = (d.transpose() * b.unweighted * d)[(0, 0)];
            let by_chance = CHANCE_REDUCTION_SDS * lu * chance;
            let jv = lw.min((lu - lw - by_chance).max(0.0));
            sds[i] = (self.factor * jv.sqrt()).max(self.min_sd_m);
        }
        (e.eigenvectors, sds)
    }
}

/// The resampling policy and roughening kernel of the configuration.
pub(super) struct Resampler {
    particles: usize,
    /// Resample when the ESS is below this (particles); `None`: every epoch.
    min_ess: Option<f64>,
    /// `None`: no roughening (the paper).
    roughening: Option<Box<dyn Roughening>>,
    /// `rbpf.resample_hold_mean`: translate the resampled set by [`MeanShift::correction`]
    /// where the map is blind along one direction.
    hold_mean: bool,
}

impl Resampler {
    pub(super) fn new(cfg: &RbpfConfig) -> Resampler {
        let (factor, min_sd_m) = (cfg.roughening_factor, cfg.roughening_min_m);
        let roughening: Option<Box<dyn Roughening>> = if factor <= 0.0 {
            None
        } else {
            match cfg.roughening_mode {
                RougheningMode::Isotropic => Some(Box::new(Isotropic { factor, min_sd_m })),
                RougheningMode::Observed => Some(Box::new(Observed { factor, min_sd_m })),
            }
        };
        Resampler {
            particles: cfg.particles,
            min_ess: match cfg.resample {
                Resample::Always => None,
                Resample::Ess => Some(cfg.ess_threshold * cfg.particles as f64),
            },
            roughening,
            hold_mean: cfg.resample_hold_mean,
        }
    }

    pub(super) fn due(&self, w: &[f64]) -> bool {
        self.min_ess
            .is_none_or(|min| effective_sample_size(w) < min)
    }
}

impl Rbpf {
    /// The random stream of this epoch's resampling.
    pub(super) fn resampling_stream(&self) -> rand::rngs::Xoshiro256PlusPlus {
        stream(self.cfg.seed, self.epoch_index, u64::MAX, Stream::Resample)
    }

    /// Step 5: resampling when due, then roughening.
    pub(super) fn resample(&mut self, w: &[f64], work: &[VehWork]) {
        let rs = &self.models.resample;
        if !rs.due(w) {
            return;
        }
        let n = rs.particles;
        let nv = self.vehs.len();
        let means = vehicle_means(&self.parts, nv);
        let before = rs
            .roughening
            .as_ref()
            .and_then(|r| r.observe(&offsets_about(&self.parts, &means), w));
        let shift = if rs.hold_mean {
            MeanShift::observe(means, self.ctx.lanes.as_ref())
        } else {
            None
        };
        let mut rng = self.resampling_stream();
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
        let rough = self.models.resample.roughening.as_ref();
        if rough.is_none() && shift.is_none() {
            return;
        }
        let g = mean_gradients(self.sats.len(), work);
        if let Some(r) = rough {
            let kernel = r.kernel(&self.parts, nv, before);
            self.roughen(&kernel, &g);
        }
        if let Some(s) = shift {
            let eta = s.correction(&self.parts, nv);
            for p in self.parts.iter_mut() {
                translate(p, eta, &g);
            }
        }
    }

    /// Moves each particle's vehicles by eta drawn from the kernel and its biases by -g eta.
    fn roughen(&mut self, (dirs, sds): &Kernel, g: &[[f64; 2]]) {
        let (seed, ei) = (self.cfg.seed, self.epoch_index);
        for (k, p) in self.parts.iter_mut().enumerate() {
            let mut r = stream(seed, ei, k as u64, Stream::Roughen);
            let z0: f64 = StandardNormal.sample(&mut r);
            let z1: f64 = StandardNormal.sample(&mut r);
            let a = [sds[0] * z0, sds[1] * z1];
            let eta = [
                dirs[(0, 0)] * a[0] + dirs[(0, 1)] * a[1],
                dirs[(1, 0)] * a[0] + dirs[(1, 1)] * a[1],
            ];
            translate(p, eta, g);
        }
    }
}

/// Moves a particle's vehicles by `eta` (m, east and north) and its biases by -g eta, which
/// keeps its pseudo-range fit.
pub(super) fn translate(p: &mut Particle, eta: [f64; 2], g: &[[f64; 2]]) {
    for v in p.veh.iter_mut().flatten() {
        v.ekf.x[ekf::IX] += eta[0];
        v.ekf.x[ekf::IY] += eta[1];
    }
    for j in 0..g.len() {
        p.bias[j] -= g[j][0] * eta[0] + g[j][1] * eta[1];
    }
}

/// Within this angle (rad) of one another, the lane directions under a group's vehicles
/// leave the direction along them blind to the map weight (a group on one road).
const BLIND_SPREAD_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// A vehicle's lane direction is that of the nearest lane piece within this distance (m) of
/// its mean position.
const BLIND_LANE_RADIUS_M: f64 = 10.0;

/// What [`MeanShift::correction`] needs of the set before resampling.
struct MeanShift {
    /// Per vehicle slot, the unweighted mean position (`None` where no particle holds it).
    mean_before: Vec<Option<[f64; 2]>>,
    /// The unit direction the map weight cannot see, if any.
    blind: [f64; 2],
}

impl MeanShift {
    /// From the set's per-vehicle mean positions before resampling; `None` when the lanes
    /// under the group's vehicles see the common offset in every direction.
    fn observe(mean_before: Vec<Option<[f64; 2]>>, lanes: &dyn SegmentSource) -> Option<MeanShift> {
        let blind = blind_direction(&mean_before, lanes)?;
        Some(MeanShift { mean_before, blind })
    }

    /// The translation along the blind direction that gives the resampled set `parts` the
    /// mean common offset it had there before.
    fn correction(&self, parts: &[Particle], nv: usize) -> [f64; 2] {
        let after = vehicle_means(parts, nv);
        let moved = mean_difference(&after, &self.mean_before);
        let d = self.blind;
        let s = moved[0] * d[0] + moved[1] * d[1];
        [-s * d[0], -s * d[1]]
    }
}

/// The direction along the lanes under the vehicles at `means` when those lanes are within
/// [`BLIND_SPREAD_RAD`] of one direction: the eigenvector of the smaller eigenvalue of the sum
/// of their normals' outer products, where that eigenvalue is at most sin^2 of the angle
/// times the trace (one lane normal at an angle a to the others contributes sin^2 a).
pub(super) fn blind_direction(
    means: &[Option<[f64; 2]>],
    lanes: &dyn SegmentSource,
) -> Option<[f64; 2]> {
    let segs = lanes.segments();
    let mut near = Vec::new();
    let mut m = Matrix2::zeros();
    for xy in means.iter().flatten() {
        lanes.segments_near(*xy, BLIND_LANE_RADIUS_M, &mut near);
        let nearest = near
            .iter()
            .map(|&i| &segs[i as usize])
            .map(|sg| (sg.distance_m(*xy), sg))
            .filter(|(d, _)| *d <= BLIND_LANE_RADIUS_M)
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, sg)) = nearest {
            let n = nalgebra::Vector2::new(-sg.u[1], sg.u[0]);
            m += n * n.transpose();
        }
    }
    let trace = m.trace();
    if trace <= 0.0 {
        return None;
    }
    let e = nalgebra::SymmetricEigen::new(m);
    let i = if e.eigenvalues[0] <= e.eigenvalues[1] {
        0
    } else {
        1
    };
    (e.eigenvalues[i] <= BLIND_SPREAD_RAD.sin().powi(2) * trace)
        .then(|| [e.eigenvectors[(0, i)], e.eigenvectors[(1, i)]])
}

/// Per vehicle slot (of `nv`), the mean position over the particles that hold it (`None`
/// where none does).
pub(super) fn vehicle_means(parts: &[Particle], nv: usize) -> Vec<Option<[f64; 2]>> {
    let mut sum = vec![[0.0; 2]; nv];
    let mut cnt = vec![0usize; nv];
    for p in parts {
        for (i, v) in p.veh.iter().enumerate() {
            if let Some(vf) = v {
                sum[i][0] += vf.ekf.x[ekf::IX];
                sum[i][1] += vf.ekf.x[ekf::IY];
                cnt[i] += 1;
            }
        }
    }
    sum.iter()
        .zip(&cnt)
        .map(|(s, &c)| (c > 0).then(|| [s[0] / c as f64, s[1] / c as f64]))
        .collect()
}

/// The mean over the vehicle slots both hold of `a - b`.
fn mean_difference(a: &[Option<[f64; 2]>], b: &[Option<[f64; 2]>]) -> [f64; 2] {
    let (mut d, mut k) = ([0.0; 2], 0usize);
    for (x, y) in a.iter().zip(b) {
        if let (Some(x), Some(y)) = (x, y) {
            d[0] += x[0] - y[0];
            d[1] += x[1] - y[1];
            k += 1;
        }
    }
    if k > 0 {
        [d[0] / k as f64, d[1] / k as f64]
    } else {
        d
    }
}

/// Mean range gradient per satellite slot (of `ns`) over this epoch's vehicles.
pub(super) fn mean_gradients(ns: usize, work: &[VehWork]) -> Vec<[f64; 2]> {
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
    g
}

/// Each particle's common offset: the mean over its vehicles of the vehicle's position
/// relative to the set's (unweighted) mean position of that vehicle (`nv` vehicle slots).
pub(super) fn common_offsets(parts: &[Particle], nv: usize) -> Vec<[f64; 2]> {
    offsets_about(parts, &vehicle_means(parts, nv))
}

/// [`common_offsets`] relative to the per-vehicle mean positions `mean` ([`vehicle_means`]).
fn offsets_about(parts: &[Particle], mean: &[Option<[f64; 2]>]) -> Vec<[f64; 2]> {
    parts
        .iter()
        .map(|p| {
            let mut o = [0.0; 2];
            let mut k = 0;
            for (v, m) in p.veh.iter().zip(mean) {
                if let (Some(vf), Some(m)) = (v, m) {
                    o[0] += vf.ekf.x[ekf::IX] - m[0];
                    o[1] += vf.ekf.x[ekf::IY] - m[1];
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

/// Covariance of 2-D points, unweighted (`None`) or with normalised weights.
pub(super) fn offset_cov(o: &[[f64; 2]], w: Option<&[f64]>) -> Matrix2<f64> {
    let n = o.len().max(1) as f64;
    let wt = |k: usize| w.map_or(1.0 / n, |w| w[k]);
    let mut m = [0.0; 2];
    for (k, p) in o.iter().enumerate() {
        m[0] += wt(k) * p[0];
        m[1] += wt(k) * p[1];
    }
    let mut c = Matrix2::zeros();
    for (k, p) in o.iter().enumerate() {
        let d = nalgebra::Vector2::new(p[0] - m[0], p[1] - m[1]);
        c += d * d.transpose() * wt(k);
    }
    c
}
