//! Probability that a 2-D Gaussian position lies on a lane, direction-aware.
//!
//! Lanes are cut into straight segments (rectangles: centre line from `a` along unit `u` for
//! `len_m`, half-width either side). For one segment, with the Gaussian written in the
//! segment's along (t) / across (n) coordinates,
//!
//! P = integral over t in [0, L] of N(t; mu_t, s_t^2) [Phi((w/2 - m(t))/s) - Phi((-w/2 - m(t))/s)] dt
//!
//! where m(t), s^2 are the conditional mean and variance of n given t. It is exact (to
//! quadrature precision) for straight segments; when the Gaussian lies well inside the
//! segment's length it is the 1-D normal CDF across it. Consecutive segments of a lane are
//! mitred (cut at the bisector of their joint), so they neither overlap nor leave a gap and the
//! integral runs over each quadrilateral exactly. The probability over a lane set is the sum
//! over the candidate segments, clamped to 1: exact where lanes do not overlap (adjacent lanes,
//! one lane's polyline); overlapping lanes (crossing roads, junction-internal lanes) are counted
//! twice, which the direction filter largely removes. Monte Carlo with N_m samples (the
//! paper's eq.) is selectable and counts a sample once however many lanes contain it.
//!
//! Candidate segments come from a [`SegmentSource`], the [`super::LaneIndex`]: only the segments near
//! the Gaussian, in ascending segment id, so every sum over candidates runs in one fixed
//! order.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::segment::LaneSegment;
use std::sync::OnceLock;

/// A horizontal Gaussian: mean (net m) and covariance (m^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gaussian2 {
    /// Mean.
    pub mean: [f64; 2],
    /// Covariance [[xx, xy], [xy, yy]].
    pub cov: [[f64; 2]; 2],
}

impl Gaussian2 {
    /// Largest standard deviation (square root of the largest eigenvalue).
    pub fn max_sigma(&self) -> f64 {
        let (a, b, d) = (self.cov[0][0], self.cov[0][1], self.cov[1][1]);
        let tr = 0.5 * (a + d);
        let disc = (0.25 * (a - d) * (a - d) + b * b).sqrt();
        (tr + disc).max(0.0).sqrt()
    }
}

/// Which lanes count: all, or those whose direction is within an angle of a heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionFilter {
    /// Unit heading of the vehicle.
    pub heading: [f64; 2],
    /// cos of the largest admitted angle between heading and lane direction.
    pub min_cos: f64,
}

impl DirectionFilter {
    /// Whether a segment passes.
    #[inline]
    pub fn admits(&self, s: &LaneSegment) -> bool {
        s.u[0] * self.heading[0] + s.u[1] * self.heading[1] >= self.min_cos
    }
}

/// Source of candidate lane segments near a point: the [`super::LaneIndex`] (the estimators hold it
/// behind this trait so that a group of filters can share one).
pub trait SegmentSource {
    /// All segments.
    fn segments(&self) -> &[LaneSegment];
    /// Fills `out` (cleared first) with the indices, ascending, of the segments whose
    /// lane-area box comes within `radius_m` of `p` ([`super::LaneIndex::segments_near`]): a
    /// superset of those whose lane area does.
    fn segments_near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<u32>);
    /// The id of lane `lane` (a [`LaneSegment::lane`]).
    fn lane_id(&self, lane: usize) -> &str;

    /// Distance from `p` to the nearest segment ([`LaneSegment::distance_m`], 0 on one), at
    /// most `max_m` (`scratch` holds candidates). The index answers it from its tree
    /// ([`super::LaneIndex::distance_to_lanes_m`]) with the same value.
    fn distance_to_lanes_m(&self, p: [f64; 2], max_m: f64, scratch: &mut Vec<u32>) -> f64 {
        self.segments_near(p, max_m, scratch);
        let segs = self.segments();
        scratch
            .iter()
            .map(|&i| segs[i as usize].distance_m(p))
            .fold(max_m, f64::min)
    }

    /// Height at a point from the nearest segment with a height within 20 m
    /// ([`LaneSegment::height_at_m`]), else `default_m`.
    fn height_at(&self, p: [f64; 2], default_m: f64) -> f64 {
        let mut best: Option<(f64, f64)> = None;
        let mut near = Vec::new();
        self.segments_near(p, 20.0, &mut near);
        for &i in &near {
            let s = &self.segments()[i as usize];
            let d = s.distance_m(p);
            if d > 20.0 || best.is_some_and(|(bd, _)| d >= bd) {
                continue;
            }
            if let Some(z) = s.height_at_m(s.local(p).0) {
                best = Some((d, z));
            }
        }
        best.map_or(default_m, |(_, z)| z)
    }
}

/// Standard normal CDF, 0.5 erfc(-x / sqrt 2).
///
/// Where statrs' erfc is 2 or 0 in floating point (its tail below half an ulp of 2 for
/// arguments <= -6, exp underflowing for arguments >= 40) the value is returned without the
/// rational approximation: the same numbers, for the far tails most lane queries evaluate.
#[inline]
pub fn normal_cdf(x: f64) -> f64 {
    let a = -x / std::f64::consts::SQRT_2;
    if a <= -ERFC_TWO_BELOW {
        1.0
    } else if a >= ERFC_ZERO_ABOVE {
        0.0
    } else {
        0.5 * statrs::function::erf::erfc(a)
    }
}

/// At and beyond this argument statrs' erfc(-z) is exactly 2 and erf(z) exactly 1: the tail
/// erfc(6) = 2.2e-17 is below half an ulp of 2 and of 1.
pub const ERFC_TWO_BELOW: f64 = 6.0;
/// At and beyond this argument statrs' erfc underflows to exactly 0 (exp(-1600)).
const ERFC_ZERO_ABOVE: f64 = 40.0;

/// normal_cdf(hi) - normal_cdf(lo) for hi >= lo, skipping normal_cdf(lo) where it is below a
/// quarter ulp of 1 (argument -lo / sqrt 2 >= 6) and normal_cdf(hi) is 1: the difference
/// rounds to 1 either way.
#[inline]
fn cdf_between(hi: f64, lo: f64) -> f64 {
    let h = normal_cdf(hi);
    if h == 1.0 && -lo / std::f64::consts::SQRT_2 >= ERFC_TWO_BELOW {
        return 1.0;
    }
    h - normal_cdf(lo)
}

const GL_N: usize = 24;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton iteration on P_n).
fn gauss_legendre() -> &'static ([f64; GL_N], [f64; GL_N]) {
    static GL: OnceLock<([f64; GL_N], [f64; GL_N])> = OnceLock::new();
    GL.get_or_init(|| {
        let n = GL_N;
        let mut x = [0.0; GL_N];
        let mut w = [0.0; GL_N];
        for i in 0..n {
            let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, z);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
                let dz = p1 / dp;
                z -= dz;
                if dz.abs() < 1e-15 {
                    break;
                }
            }
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
        (x, w)
    })
}

/// Standard deviations beyond which a Gaussian's mass is ignored (tail < 1e-15).
const TAIL_SIGMAS: f64 = 8.0;

/// Exact probability that the Gaussian lies on one straight segment.
pub fn segment_probability(seg: &LaneSegment, g: &Gaussian2) -> f64 {
    let (mt, mn, vt, vn, ctn) = seg.local_gaussian(g);
    let (vt, vn) = (vt.max(1e-18), vn.max(1e-18));
    let st = vt.sqrt();
    let hw = seg.half_width_m;
    let (tmin, free0, free1, tmax) = seg.t_extents();
    let lo = (mt - TAIL_SIGMAS * st).max(tmin);
    let hi = (mt + TAIL_SIGMAS * st).min(tmax);
    if lo >= hi {
        return 0.0;
    }
    if lo > free0 && hi < free1 {
        // The whole along-track mass is where no cut binds: the 1-D normal CDF across.
        let sn = vn.sqrt();
        return cdf_between((hw - mn) / sn, (-hw - mn) / sn).max(0.0);
    }
    let beta = ctn / vt;
    let s = (vn - ctn * ctn / vt).max(1e-18).sqrt();
    let (xs, ws) = gauss_legendre();
    // Panels split where the admitted across-track interval has kinks.
    let mut cuts = vec![lo, hi];
    for k in [tmin, free0, free1, tmax, 0.0, seg.len_m] {
        if k > lo && k < hi {
            cuts.push(k);
        }
    }
    cuts.sort_by(f64::total_cmp);
    let norm = 1.0 / (st * (2.0 * std::f64::consts::PI).sqrt());
    let mut acc = 0.0;
    for w in cuts.windows(2) {
        let half = 0.5 * (w[1] - w[0]);
        if half <= 0.0 {
            continue;
        }
        let mid = 0.5 * (w[1] + w[0]);
        for k in 0..GL_N {
            let t = mid + half * xs[k];
            let (nlo, nhi) = seg.n_range(t);
            if nlo >= nhi {
                continue;
            }
            let z = (t - mt) / st;
            let pdf = (-0.5 * z * z).exp() * norm;
            let m = mn + beta * (t - mt);
            let across = cdf_between((nhi - m) / s, (nlo - m) / s);
            acc += ws[k] * half * pdf * across;
        }
    }
    acc.clamp(0.0, 1.0)
}

/// Exact (straight-segment) probability that the Gaussian lies on any admitted lane.
pub fn on_lane_probability_exact(
    src: &dyn SegmentSource,
    g: &Gaussian2,
    dir: Option<&DirectionFilter>,
    scratch: &mut Vec<u32>,
) -> f64 {
    let mut p = 0.0;
    for_each_admitted(
        src,
        g.mean,
        TAIL_SIGMAS * g.max_sigma(),
        dir,
        scratch,
        |s| {
            p += segment_probability(s, g);
        },
    );
    p.min(1.0)
}

/// Calls `f` on every segment within `r_m` of `p` that the direction filter admits, in
/// ascending segment id (`scratch` holds the candidates).
pub fn for_each_admitted(
    src: &dyn SegmentSource,
    p: [f64; 2],
    r_m: f64,
    dir: Option<&DirectionFilter>,
    scratch: &mut Vec<u32>,
    mut f: impl FnMut(&LaneSegment),
) {
    scratch.clear();
    src.segments_near(p, r_m, scratch);
    let segs = src.segments();
    for &i in scratch.iter() {
        let s = &segs[i as usize];
        if dir.is_some_and(|d| !d.admits(s)) || s.distance_m(p) > r_m {
            continue;
        }
        f(s);
    }
}

/// Centre-line weight of one straight segment: the expectation under the Gaussian of
/// `exp(-n^2 / (2 sigma^2))` (n the distance across the centre line) over the segment's
/// along-track extent [0, L] of the centre line. In [0, 1]; 1 for a point on the centre line.
///
/// The kernel times the Gaussian is Gaussian again: the mass is
/// `sqrt(sigma^2 / (v_n + sigma^2)) exp(-m_n^2 / (2 (v_n + sigma^2)))` and the along-track
/// coordinate given the kernel has mean `m_t - c_tn m_n / (v_n + sigma^2)` and variance
/// `v_t - c_tn^2 / (v_n + sigma^2)`, whose normal CDF over [0, L] is the share on this segment.
/// Consecutive segments of a lane meet where their mitred cut crosses the centre line, so they
/// share the centre line's along-track extent without overlap.
///
/// Returns (weight, fit): the weight, and the same without the factor
/// `sqrt(sigma^2 / (v_n + sigma^2))` that a wide Gaussian pays even when it is centred on the
/// lane — how far the mean sits from the centre line in its own standard deviations, 1 on it.
pub fn segment_centre_weight(seg: &LaneSegment, g: &Gaussian2, sigma_m: f64) -> (f64, f64) {
    let (mt, mn, vt, vn, ctn) = seg.local_gaussian(g);
    let (vt, vn) = (vt.max(1e-18), vn.max(0.0));
    let s2 = vn + sigma_m * sigma_m;
    let fit = (-0.5 * mn * mn / s2).exp();
    if fit == 0.0 {
        // The along-track share is in [0, 1]: both products are 0 whatever it is.
        return (0.0, 0.0);
    }
    let tm = mt - ctn / s2 * mn;
    let ts = (vt - ctn * ctn / s2).max(1e-18).sqrt();
    let along = cdf_between((seg.len_m - tm) / ts, -tm / ts).max(0.0);
    let fit = (fit * along).clamp(0.0, 1.0);
    ((sigma_m * sigma_m / s2).sqrt() * fit, fit)
}

/// Centre-line weight over the admitted lanes (sum over segments, each of weight and fit
/// clamped to 1): how well the Gaussian sits on a lane's centre line when drivers keep within
/// about `sigma_m` of it. Returns (weight, fit) as [`segment_centre_weight`] does.
pub fn on_centre_line_weight(
    src: &dyn SegmentSource,
    g: &Gaussian2,
    dir: Option<&DirectionFilter>,
    sigma_m: f64,
    scratch: &mut Vec<u32>,
) -> (f64, f64) {
    let r = TAIL_SIGMAS * (g.max_sigma() + sigma_m);
    let (mut w, mut fit) = (0.0, 0.0);
    for_each_admitted(src, g.mean, r, dir, scratch, |s| {
        let (sw, sf) = segment_centre_weight(s, g, sigma_m);
        w += sw;
        fit += sf;
    });
    (w.min(1.0), fit.min(1.0))
}

/// Candidate segments the shared-sample Monte Carlo handles on its fast path.
const MC_MAX_CANDIDATES: usize = 64;
/// Samples per chunk of the shared-sample Monte Carlo.
const MC_CHUNK: usize = 128;

/// Monte Carlo estimate from given standard-normal pairs `z` (N_m = `z.len()`): sample l is
/// mean + L z_l with L the Cholesky factor of the covariance. Sharing one set of `z` across the
/// particles of an epoch (common random numbers) keeps each particle's estimate an N_m-sample
/// Monte Carlo of its own Gaussian while saving the draws.
pub fn on_lane_probability_mc_with(
    src: &dyn SegmentSource,
    g: &Gaussian2,
    dir: Option<&DirectionFilter>,
    z: &[[f64; 2]],
    scratch: &mut Vec<u32>,
) -> f64 {
    scratch.clear();
    let r = 6.0 * g.max_sigma();
    src.segments_near(g.mean, r, scratch);
    let segs = src.segments();
    let (a, b, d) = (g.cov[0][0], g.cov[0][1], g.cov[1][1]);
    let l11 = a.max(0.0).sqrt();
    let l21 = if l11 > 0.0 { b / l11 } else { 0.0 };
    let l22 = (d - l21 * l21).max(0.0).sqrt();
    // Per candidate: local (t, n) of the mean and of the two sample directions (a reused
    // per-thread buffer: no allocation or initialisation per call).
    MC_CAND.with_borrow_mut(|cand| {
        cand.clear();
        let mut overflow = false;
        for &i in scratch.iter() {
            let s = &segs[i as usize];
            if dir.is_some_and(|d| !d.admits(s)) || s.distance_m(g.mean) > r {
                continue;
            }
            if cand.len() == MC_MAX_CANDIDATES {
                overflow = true;
                break;
            }
            let (t0, n0) = s.local(g.mean);
            // Column 1 of L: (l11, l21); column 2: (0, l22).
            let (u0, u1) = (s.u[0], s.u[1]);
            cand.push((
                t0,
                n0,
                u0 * l11 + u1 * l21,
                -u1 * l11 + u0 * l21,
                u1 * l22,
                u0 * l22,
                i as usize,
            ));
        }
        mc_count(segs, scratch, cand, overflow, g, dir, [l11, l21, l22], z)
    }) as f64
        / z.len().max(1) as f64
}

/// One Monte Carlo candidate: mean's (t, n), the along/across components of the two Cholesky
/// columns, and the segment index.
type McCand = (f64, f64, f64, f64, f64, f64, usize);

thread_local! {
    static MC_CAND: std::cell::RefCell<Vec<McCand>> =
        std::cell::RefCell::new(Vec::with_capacity(MC_MAX_CANDIDATES));
}

/// Samples of `z` that fall on a candidate (or, on overflow, on any admitted segment).
#[allow(clippy::too_many_arguments)]
fn mc_count(
    segs: &[LaneSegment],
    scratch: &[u32],
    cand: &[McCand],
    overflow: bool,
    g: &Gaussian2,
    dir: Option<&DirectionFilter>,
    [l11, l21, l22]: [f64; 3],
    z: &[[f64; 2]],
) -> usize {
    let mut hits = 0usize;
    if overflow {
        for zz in z {
            let p = [
                g.mean[0] + l11 * zz[0],
                g.mean[1] + l21 * zz[0] + l22 * zz[1],
            ];
            if scratch.iter().any(|&i| {
                let s = &segs[i as usize];
                dir.is_none_or(|d| d.admits(s)) && s.contains(p)
            }) {
                hits += 1;
            }
        }
    } else {
        // Candidate-major over chunks of samples, branch-free inside (the compiler
        // vectorises it): a sample counts once however many candidates contain it.
        for zc in z.chunks(MC_CHUNK) {
            let m = zc.len();
            let (mut z0, mut z1) = ([0.0f64; MC_CHUNK], [0.0f64; MC_CHUNK]);
            for (k, zz) in zc.iter().enumerate() {
                z0[k] = zz[0];
                z1[k] = zz[1];
            }
            let mut hit = [0u64; MC_CHUNK];
            for c in cand {
                let s = &segs[c.6];
                let (hw, len) = (s.half_width_m, s.len_m);
                let (a0, a1, b0, b1) = (s.cut0[0], s.cut0[1], s.cut1[0], s.cut1[1]);
                for k in 0..m {
                    let t = c.0 + c.2 * z0[k] + c.4 * z1[k];
                    let n = c.1 + c.3 * z0[k] + c.5 * z1[k];
                    let inside = (n.abs() <= hw)
                        & (a0 * t + a1 * n >= 0.0)
                        & (b0 * (t - len) + b1 * n <= 0.0);
                    hit[k] |= inside as u64;
                }
            }
            hits += hit[..m].iter().sum::<u64>() as usize;
        }
    }
    hits
}

/// The admitted segment containing a point, nearest centre line first.
pub fn lane_at<'a>(
    src: &'a dyn SegmentSource,
    p: [f64; 2],
    dir: Option<&DirectionFilter>,
    scratch: &mut Vec<u32>,
) -> Option<&'a LaneSegment> {
    scratch.clear();
    src.segments_near(p, 0.0, scratch);
    let segs = src.segments();
    scratch
        .iter()
        .map(|&i| &segs[i as usize])
        .filter(|s| dir.is_none_or(|d| d.admits(s)) && s.contains(p))
        .min_by(|a, b| a.local(p).1.abs().total_cmp(&b.local(p).1.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{EdgeFunction, Lane, LaneIndex, RoadMap};
    use rand::{Rng, SeedableRng};
    use rand_distr::{Distribution, StandardNormal};

    fn lane(id: &str, shape: Vec<[f64; 2]>) -> Lane {
        Lane {
            id: id.into(),
            edge_id: id.into(),
            function: EdgeFunction::Normal,
            index: 0,
            width_m: 3.5,
            speed_mps: 13.9,
            length_m: 0.0,
            shape,
            z_m: vec![],
            allows_vehicles: true,
        }
    }

    fn map() -> RoadMap {
        RoadMap {
            lanes: vec![
                lane("e_0", vec![[-100.0, -1.75], [100.0, -1.75]]),
                lane("w_0", vec![[100.0, 1.75], [-100.0, 1.75]]),
                lane("bend", vec![[200.0, 0.0], [210.0, 0.0], [215.0, 8.0]]),
            ],
            ..Default::default()
        }
    }

    /// Reference Monte Carlo with `n` fresh samples (the paper's N_m), written plainly: the share
    /// of samples that fall on any admitted lane.
    fn on_lane_probability_mc<R: Rng + ?Sized>(
        src: &dyn SegmentSource,
        g: &Gaussian2,
        dir: Option<&DirectionFilter>,
        n: usize,
        rng: &mut R,
        scratch: &mut Vec<u32>,
    ) -> f64 {
        scratch.clear();
        let r = 6.0 * g.max_sigma();
        src.segments_near(g.mean, r, scratch);
        let segs = src.segments();
        scratch.retain(|&i| dir.is_none_or(|d| d.admits(&segs[i as usize])));
        let (a, b, d) = (g.cov[0][0], g.cov[0][1], g.cov[1][1]);
        let l11 = a.max(0.0).sqrt();
        let l21 = if l11 > 0.0 { b / l11 } else { 0.0 };
        let l22 = (d - l21 * l21).max(0.0).sqrt();
        let mut hits = 0usize;
        for _ in 0..n {
            let z1: f64 = StandardNormal.sample(rng);
            let z2: f64 = StandardNormal.sample(rng);
            let p = [g.mean[0] + l11 * z1, g.mean[1] + l21 * z1 + l22 * z2];
            if scratch.iter().any(|&i| segs[i as usize].contains(p)) {
                hits += 1;
            }
        }
        hits as f64 / n.max(1) as f64
    }

    fn mc(set: &LaneIndex, g: &Gaussian2, dir: Option<&DirectionFilter>) -> f64 {
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(3);
        on_lane_probability_mc(set, g, dir, 400_000, &mut rng, &mut Vec::new())
    }

    /// The tails returned without statrs are the values statrs gives, bit for bit, on a fine
    /// sweep across and beyond both cut-offs (and the pair shortcut is the plain difference).
    #[test]
    fn normal_cdf_tails_are_statrs_values() {
        use statrs::function::erf::{erf, erfc};
        let mut x = -60.0f64;
        while x <= 60.0 {
            let want = 0.5 * erfc(-x / std::f64::consts::SQRT_2);
            assert_eq!(normal_cdf(x).to_bits(), want.to_bits(), "x = {x}");
            for lo in [-80.0, -9.0, -8.48, -8.4, -3.0, x - 1.0] {
                let plain = normal_cdf(x) - normal_cdf(lo);
                assert_eq!(cdf_between(x, lo).to_bits(), plain.to_bits(), "{x} {lo}");
            }
            let z = x.abs() / 4.0;
            if z >= ERFC_TWO_BELOW {
                assert_eq!(erf(z), 1.0, "z = {z}");
            }
            x += 1.0 / 1024.0 + 1e-7;
        }
    }
    #[test]
    fn exact_equals_normal_cdf_inside_a_long_lane() {
        let set = LaneIndex::from_map(&map());
        let g = Gaussian2 {
            mean: [0.0, -1.0],
            cov: [[1.0, 0.0], [0.0, 0.25]],
        };
        let dir = DirectionFilter {
            heading: [1.0, 0.0],
            min_cos: 0.5,
        };
        let p = on_lane_probability_exact(&set, &g, Some(&dir), &mut Vec::new());
        // Across: n = y + 1.75 ~ N(0.75, 0.5^2) within +-1.75.
        let want = normal_cdf((1.75 - 0.75) / 0.5) - normal_cdf((-1.75 - 0.75) / 0.5);
        assert!((p - want).abs() < 1e-12, "{p} vs {want}");
        // Without direction both lanes count: N(-1, 0.25) within [-3.5, 3.5].
        let p2 = on_lane_probability_exact(&set, &g, None, &mut Vec::new());
        let want2 = normal_cdf(4.5 / 0.5) - normal_cdf(-2.5 / 0.5);
        assert!((p2 - want2).abs() < 1e-12, "{p2} vs {want2}");
        // The westbound lane alone for a vehicle heading east: nothing.
        let g3 = Gaussian2 {
            mean: [0.0, 1.75],
            cov: [[0.01, 0.0], [0.0, 0.01]],
        };
        assert!(on_lane_probability_exact(&set, &g3, Some(&dir), &mut Vec::new()) < 1e-12);
    }

    #[test]
    fn exact_agrees_with_large_monte_carlo_at_ends_and_bends() {
        let set = LaneIndex::from_map(&map());
        let cases = [
            // Straddling the lane end, correlated.
            Gaussian2 {
                mean: [99.0, -1.0],
                cov: [[2.0, 0.6], [0.6, 1.0]],
            },
            // Near the bend of the third lane.
            Gaussian2 {
                mean: [210.0, 0.5],
                cov: [[1.5, -0.4], [-0.4, 0.8]],
            },
            // Wide, across both lanes.
            Gaussian2 {
                mean: [-20.0, 0.3],
                cov: [[9.0, 2.0], [2.0, 4.0]],
            },
        ];
        for g in &cases {
            let e = on_lane_probability_exact(&set, g, None, &mut Vec::new());
            let m = mc(&set, g, None);
            // 400k samples: binomial sd <= 0.0008, so 4 sd = 0.0032 (mitred joints: exact).
            assert!((e - m).abs() < 0.0032, "exact {e} vs MC {m} for {g:?}");
        }
    }

    #[test]
    fn shared_sample_monte_carlo_agrees_with_exact() {
        let set = LaneIndex::from_map(&map());
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(5);
        let z: Vec<[f64; 2]> = (0..200_000)
            .map(|_| {
                [
                    StandardNormal.sample(&mut rng),
                    StandardNormal.sample(&mut rng),
                ]
            })
            .collect();
        let g = Gaussian2 {
            mean: [210.0, 0.5],
            cov: [[1.5, -0.4], [-0.4, 0.8]],
        };
        let e = on_lane_probability_exact(&set, &g, None, &mut Vec::new());
        let m = on_lane_probability_mc_with(&set, &g, None, &z, &mut Vec::new());
        // 200k samples: binomial sd <= 0.0011; 4 sd.
        assert!((e - m).abs() < 0.0045, "exact {e} vs MC {m}");
    }

    /// Monte Carlo of the centre-line kernel over one segment's centre-line extent.
    fn centre_mc(seg: &LaneSegment, g: &Gaussian2, sigma_m: f64, n: usize) -> (f64, f64) {
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(9);
        let c = &g.cov;
        let l11 = c[0][0].sqrt();
        let l21 = c[1][0] / l11;
        let l22 = (c[1][1] - l21 * l21).sqrt();
        let (mut acc, mut acc2) = (0.0, 0.0);
        for _ in 0..n {
            let z0: f64 = StandardNormal.sample(&mut rng);
            let z1: f64 = StandardNormal.sample(&mut rng);
            let p = [g.mean[0] + l11 * z0, g.mean[1] + l21 * z0 + l22 * z1];
            let (t, nn) = seg.local(p);
            let k = if (0.0..=seg.len_m).contains(&t) {
                (-0.5 * nn * nn / (sigma_m * sigma_m)).exp()
            } else {
                0.0
            };
            acc += k;
            acc2 += k * k;
        }
        let m = acc / n as f64;
        (m, ((acc2 / n as f64 - m * m) / n as f64).sqrt())
    }

    #[test]
    fn centre_line_weight_is_the_kernel_expectation() {
        let set = LaneIndex::from_map(&map());
        let east = &set.segments()[0];
        // Inside a long lane, uncorrelated: the closed form by hand. n = y + 1.75 ~
        // N(0.5, 0.16), kernel sigma 0.3: sqrt(0.09 / 0.25) exp(-0.25 / 0.5).
        let g = Gaussian2 {
            mean: [0.0, -1.25],
            cov: [[1.0, 0.0], [0.0, 0.16]],
        };
        let (w, fit) = segment_centre_weight(east, &g, 0.3);
        let want = 0.6 * (-0.5f64).exp();
        assert!((w - want).abs() < 1e-12, "{w} vs {want}");
        assert!((fit - (-0.5f64).exp()).abs() < 1e-12);
        // A point on the centre line weighs 1; far across, nothing.
        let on = Gaussian2 {
            mean: [0.0, -1.75],
            cov: [[1e-12, 0.0], [0.0, 1e-12]],
        };
        assert!((segment_centre_weight(east, &on, 0.3).0 - 1.0).abs() < 1e-9);
        let off = Gaussian2 {
            mean: [0.0, 5.0],
            ..on
        };
        assert!(segment_centre_weight(east, &off, 0.3).0 < 1e-12);
        // Correlated and straddling the lane's end: against a large Monte Carlo.
        for g in [
            Gaussian2 {
                mean: [99.0, -1.0],
                cov: [[2.0, 0.6], [0.6, 1.0]],
            },
            Gaussian2 {
                mean: [-99.5, -2.2],
                cov: [[0.8, -0.3], [-0.3, 0.5]],
            },
        ] {
            let (w, _) = segment_centre_weight(east, &g, 0.3);
            let (m, sd) = centre_mc(east, &g, 0.3, 400_000);
            assert!(
                (w - m).abs() < 4.0 * sd + 1e-4,
                "closed form {w} vs MC {m} +- {sd}"
            );
        }
    }

    #[test]
    fn centre_line_weight_does_not_count_a_joint_twice() {
        // One straight lane, and the same lane cut into two collinear segments.
        let one = RoadMap {
            lanes: vec![lane("a", vec![[0.0, 0.0], [100.0, 0.0]])],
            ..Default::default()
        };
        let two = RoadMap {
            lanes: vec![lane("a", vec![[0.0, 0.0], [50.0, 0.0], [100.0, 0.0]])],
            ..Default::default()
        };
        let g = Gaussian2 {
            mean: [50.2, 0.4],
            cov: [[4.0, 0.5], [0.5, 0.3]],
        };
        let (s1, s2) = (LaneIndex::from_map(&one), LaneIndex::from_map(&two));
        let a = on_centre_line_weight(&s1, &g, None, 0.3, &mut Vec::new());
        let b = on_centre_line_weight(&s2, &g, None, 0.3, &mut Vec::new());
        assert!(
            (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12,
            "{a:?} vs {b:?}"
        );
        // The direction filter removes a lane driven the other way.
        let west = DirectionFilter {
            heading: [-1.0, 0.0],
            min_cos: 0.5,
        };
        assert_eq!(
            on_centre_line_weight(&s1, &g, Some(&west), 0.3, &mut Vec::new()),
            (0.0, 0.0)
        );
    }

    #[test]
    fn height_comes_from_lane_z_or_default() {
        let mut m = map();
        m.lanes[0].z_m = vec![Some(10.0), Some(20.0)];
        let set = LaneIndex::from_map(&m);
        assert!((set.height_at([0.0, -1.75], 5.0) - 15.0).abs() < 1e-9);
        assert_eq!(set.height_at([0.0, 500.0], 5.0), 5.0);
    }
}
