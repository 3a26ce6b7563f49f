//! The one lane geometry: a lane's centre polyline cut into straight segments, each the
//! quadrilateral of its lane area.
//!
//! A segment is the rectangle from its start `a` along the unit direction of travel `u` for
//! `len_m`, half the lane width either side, cut at each end: at the lane's first and last point
//! square (perpendicular to the lane), at an interior joint along the bisector of the joint
//! (mitred), so consecutive segments of a lane neither overlap nor leave a gap. A joint that
//! turns by more than about 150 degrees keeps square ends (its mitre would reach far past the
//! lane). Distinct lanes may overlap (junction-internal lanes, merging lanes); each contains
//! the points it covers.
//!
//! Local coordinates of a point relative to a segment: `t` along the direction of travel from
//! `a`, `n` across it, positive to the left of travel. Net coordinates in metres (x east,
//! y north); headings in radians, 0 = east, counter-clockwise positive (SUMO's FCD `angle` is
//! degrees clockwise from north: `heading_rad = (90 - angle_deg).to_radians()`).
use super::prob::Gaussian2;
use super::RoadMap;

/// Shortest segment kept (m): shorter pieces (repeated shape points) are skipped.
const MIN_SEGMENT_M: f64 = 1e-6;

/// One straight piece of a lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneSegment {
    /// Position of this segment in [`super::LaneIndex::segments`].
    pub id: u32,
    /// Index of the lane in [`RoadMap::lanes`].
    pub lane: usize,
    /// Start of the centre line (net m).
    pub a: [f64; 2],
    /// Unit direction of travel.
    pub u: [f64; 2],
    /// Direction of travel (rad, 0 = east, counter-clockwise), `atan2` of `b - a`.
    pub heading_rad: f64,
    /// Length (m, > 0).
    pub len_m: f64,
    /// Half the lane width (m).
    pub half_width_m: f64,
    /// Height at the start and end where the net gives them (m).
    pub z_m: [Option<f64>; 2],
    /// Start cut in local (t, n): points with `c[0] t + c[1] n >= 0` belong to the segment.
    /// (1, 0) for a lane's first segment; the bisector of the joint otherwise.
    pub cut0: [f64; 2],
    /// End cut in local (t, n): points with `c[0] (t - len) + c[1] n <= 0` belong.
    pub cut1: [f64; 2],
}

/// Where a point lies relative to a segment's centre line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentProjection {
    /// Along-track coordinate t (m from `a`), not clamped.
    pub along_m: f64,
    /// Across-track coordinate n (m, positive to the left of travel).
    pub lateral_m: f64,
    /// Distance from the point to the centre line (closest point clamped to the segment, m).
    pub distance_m: f64,
}

impl LaneSegment {
    /// Along / across coordinates (t, n) of a point.
    #[inline]
    pub fn local(&self, p: [f64; 2]) -> (f64, f64) {
        let d = [p[0] - self.a[0], p[1] - self.a[1]];
        (
            d[0] * self.u[0] + d[1] * self.u[1],
            -d[0] * self.u[1] + d[1] * self.u[0],
        )
    }

    /// A Gaussian in along (t) / across (n) coordinates: mean (t, n), variances v_t, v_n and
    /// covariance c_tn.
    #[inline]
    pub fn local_gaussian(&self, g: &Gaussian2) -> (f64, f64, f64, f64, f64) {
        let (mt, mn) = self.local(g.mean);
        let (u, nv) = (self.u, [-self.u[1], self.u[0]]);
        let c = &g.cov;
        let quad = |a: [f64; 2], b: [f64; 2]| {
            a[0] * (c[0][0] * b[0] + c[0][1] * b[1]) + a[1] * (c[1][0] * b[0] + c[1][1] * b[1])
        };
        (mt, mn, quad(u, u), quad(nv, nv), quad(u, nv))
    }

    /// The point's local coordinates and its distance to the centre line.
    #[inline]
    pub fn project(&self, p: [f64; 2]) -> SegmentProjection {
        let (t, n) = self.local(p);
        let tc = t.clamp(0.0, self.len_m);
        let (dt, dn) = (t - tc, n);
        SegmentProjection {
            along_m: t,
            lateral_m: n,
            distance_m: (dt * dt + dn * dn).sqrt(),
        }
    }

    /// Whether a point lies on the segment (its mitred quadrilateral).
    #[inline]
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let (t, n) = self.local(p);
        self.contains_local(t, n)
    }

    /// [`LaneSegment::contains`] in local coordinates (t, n).
    #[inline]
    fn contains_local(&self, t: f64, n: f64) -> bool {
        n.abs() <= self.half_width_m
            && self.cut0[0] * t + self.cut0[1] * n >= 0.0
            && self.cut1[0] * (t - self.len_m) + self.cut1[1] * n <= 0.0
    }

    /// The admitted across-track interval at along-track position t: [lo, hi] (empty when
    /// lo > hi).
    #[inline]
    pub(super) fn n_range(&self, t: f64) -> (f64, f64) {
        let hw = self.half_width_m;
        let (mut lo, mut hi) = (-hw, hw);
        // cut0: c0 t + c1 n >= 0.
        let (c0, c1) = (self.cut0[0], self.cut0[1]);
        if c1.abs() < 1e-12 {
            if c0 * t < 0.0 {
                return (1.0, -1.0);
            }
        } else if c1 > 0.0 {
            lo = lo.max(-c0 * t / c1);
        } else {
            hi = hi.min(-c0 * t / c1);
        }
        // cut1: d0 (t - L) + d1 n <= 0.
        let (d0, d1) = (self.cut1[0], self.cut1[1]);
        let tl = t - self.len_m;
        if d1.abs() < 1e-12 {
            if d0 * tl > 0.0 {
                return (1.0, -1.0);
            }
        } else if d1 > 0.0 {
            hi = hi.min(-d0 * tl / d1);
        } else {
            lo = lo.max(-d0 * tl / d1);
        }
        (lo, hi)
    }

    /// Along-track extent of the quadrilateral and the interval where the cuts do not bind.
    pub(super) fn t_extents(&self) -> (f64, f64, f64, f64) {
        let hw = self.half_width_m;
        let a = self.cut0[1].abs() * hw / self.cut0[0];
        let b = self.cut1[1].abs() * hw / self.cut1[0];
        (-a, a, self.len_m - b, self.len_m + b)
    }

    /// Distance from a point to the segment's rectangle [0, len] x [-w/2, w/2] (0 on the
    /// segment).
    #[inline]
    pub fn distance_m(&self, p: [f64; 2]) -> f64 {
        let (t, n) = self.local(p);
        if self.contains_local(t, n) {
            return 0.0;
        }
        let dt = if t < 0.0 {
            -t
        } else if t > self.len_m {
            t - self.len_m
        } else {
            0.0
        };
        let dn = (n.abs() - self.half_width_m).max(0.0);
        (dt * dt + dn * dn).sqrt()
    }

    /// Height of the centre line at along-track position `along_m` (clamped to the segment):
    /// interpolated between the ends' heights, the one height where only one end has one,
    /// `None` where neither has.
    pub fn height_at_m(&self, along_m: f64) -> Option<f64> {
        let f = (along_m / self.len_m).clamp(0.0, 1.0);
        match self.z_m {
            [Some(z0), Some(z1)] => Some(z0 + f * (z1 - z0)),
            [Some(z), None] | [None, Some(z)] => Some(z),
            [None, None] => None,
        }
    }

    /// Axis-aligned box of the lane area (m): xmin, ymin, xmax, ymax, the mitres included.
    pub fn bbox(&self) -> [f64; 4] {
        let b = [
            self.a[0] + self.u[0] * self.len_m,
            self.a[1] + self.u[1] * self.len_m,
        ];
        let (t0, _, _, t1) = self.t_extents();
        let w = self.half_width_m + (-t0).max(t1 - self.len_m).max(0.0);
        [
            self.a[0].min(b[0]) - w,
            self.a[1].min(b[1]) - w,
            self.a[0].max(b[0]) + w,
            self.a[1].max(b[1]) + w,
        ]
    }
}

/// The segments of the lanes of `map` that `keep` accepts, in lane order (a lane's segments
/// consecutive, in the direction of travel), with mitred joints; and per lane the start of its
/// segments (`starts[lane]..starts[lane + 1]`, `starts.len() == map.lanes.len() + 1`). Lanes
/// with a non-finite or non-positive width, and pieces shorter than 1 micrometre or with a
/// non-finite point, get no segment.
pub(super) fn lane_segments(
    map: &RoadMap,
    keep: impl Fn(&super::Lane) -> bool,
) -> (Vec<LaneSegment>, Vec<u32>) {
    let mut segs: Vec<LaneSegment> = Vec::new();
    let mut starts = Vec::with_capacity(map.lanes.len() + 1);
    for (li, lane) in map.lanes.iter().enumerate() {
        starts.push(segs.len() as u32);
        if !(keep(lane) && lane.width_m.is_finite() && lane.width_m > 0.0) {
            continue;
        }
        let first = segs.len();
        let z = |i: usize| lane.z_m.get(i).copied().flatten();
        for k in 0..lane.shape.len().saturating_sub(1) {
            let (a, b) = (lane.shape[k], lane.shape[k + 1]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
            if !(len.is_finite() && len > MIN_SEGMENT_M) {
                continue;
            }
            segs.push(LaneSegment {
                id: segs.len() as u32,
                lane: li,
                a,
                u: [d[0] / len, d[1] / len],
                heading_rad: d[1].atan2(d[0]),
                len_m: len,
                half_width_m: 0.5 * lane.width_m,
                z_m: [z(k), z(k + 1)],
                cut0: [1.0, 0.0],
                cut1: [1.0, 0.0],
            });
        }
        // Mitred cuts between neighbours.
        for k in first + 1..segs.len() {
            let (u0, u1) = (segs[k - 1].u, segs[k].u);
            let m = [u0[0] + u1[0], u0[1] + u1[1]];
            let ml = (m[0] * m[0] + m[1] * m[1]).sqrt();
            // A joint turning by more than ~150 degrees keeps square ends.
            if ml < 0.5 {
                continue;
            }
            let m = [m[0] / ml, m[1] / ml];
            let local = |u: [f64; 2]| [m[0] * u[0] + m[1] * u[1], -m[0] * u[1] + m[1] * u[0]];
            segs[k - 1].cut1 = local(u0);
            segs[k].cut0 = local(u1);
        }
    }
    starts.push(segs.len() as u32);
    (segs, starts)
}
