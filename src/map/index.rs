//! Spatial index over lane centre-line segments: lanes containing a point, nearest lane (with
//! signed lateral offset, station and direction), lane id at a point, and the segments near a
//! point for the exact lane-probability code.
//!
//! # Geometry
//!
//! Each lane's centre polyline is cut into straight segments. A point lies *on* a lane when it
//! is within half the lane width of one of its segments; inside the polyline, segments join with
//! round corners (clamped projection), while at the lane's first and last point the lane area
//! ends square, at the perpendicular through that point (so a lane does not reach half a width
//! past its end into the next junction). Overlapping lanes (junction-internal lanes, merging
//! lanes) all contain the points they share.
//!
//! # Conventions
//!
//! Net coordinates in metres (x east, y north). Headings are radians in the mathematical
//! convention: 0 = east (+x), counter-clockwise positive, in [-pi, pi]; note that SUMO's FCD
//! `angle` is degrees *clockwise from north* (`heading_rad = (90 - angle_deg).to_radians()`).
//! Lateral offsets are positive to the *left* of the direction of travel.
//!
//! # Implementation
//!
//! Point queries use a uniform grid of square cells (default 8 m, see [`LaneIndexParams`]);
//! each cell lists the segments whose lane area comes within the cell, stored compactly (one
//! offsets array, one segment-id array). A containment query looks at one cell; the
//! nearest-lane query scans rings of cells outwards until no unseen segment can be nearer. On
//! the grid scenario these were 2-4x faster than an R-tree (rstar) over the same segments.
//! Radius queries ([`LaneIndex::segments_near`]) use an R-tree of segment boxes, which was
//! faster for them (a long segment sits in many cells but in one tree leaf). Measured with
//! `cargo bench --bench lane_query`.
//!
//! ```
//! use coopnav::map::{Lane, EdgeFunction, RoadMap, LaneIndex};
//! let lane = Lane {
//!     id: "E0_0".into(), edge_id: "E0".into(), function: EdgeFunction::Normal, index: 0,
//!     width_m: 3.5, speed_mps: 13.9, length_m: 100.0,
//!     shape: vec![[0.0, 0.0], [100.0, 0.0]], z_m: vec![], allows_vehicles: true,
//! };
//! let map = RoadMap { lanes: vec![lane], ..Default::default() };
//! let index = LaneIndex::new(&map);
//! let m = index.nearest_lane(30.0, 1.0).unwrap();
//! assert_eq!(m.lane, 0);
//! assert!((m.lateral_offset_m - 1.0).abs() < 1e-12); // 1 m left of an eastbound lane
//! assert!((m.station_m - 30.0).abs() < 1e-12);
//! assert_eq!(index.lane_at(30.0, 1.0), Some("E0_0"));
//! assert_eq!(index.lane_at(30.0, 2.0), None); // beyond half the width (1.75 m)
//! ```
use super::RoadMap;
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};
use std::f64::consts::PI;

/// A segment's lane-area bounding box in the R-tree, with the segment id.
type SegmentBox = GeomWithData<Rectangle<[f64; 2]>, u32>;

/// Settings of a [`LaneIndex`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneIndexParams {
    /// Index lanes that vehicles may not use as well (sidewalks, crossings, walking areas, bike
    /// lanes). Default `false`: vehicle lanes only.
    pub include_non_vehicle: bool,
    /// Side of a grid cell (m). Default 8 m: on the grid scenario (3.2 m lanes) 4, 8 and 16 m
    /// cells differ by little; smaller cells cost memory, larger ones test more segments per
    /// query. Raised automatically so that the grid has at most [`MAX_CELLS`] cells.
    pub cell_size_m: f64,
}

/// Upper bound on the number of grid cells (16 MB of cell offsets); maps whose extent would
/// need more get larger cells.
pub const MAX_CELLS: usize = 1 << 22;

impl Default for LaneIndexParams {
    fn default() -> Self {
        Self {
            include_non_vehicle: false,
            cell_size_m: 8.0,
        }
    }
}

impl LaneIndexParams {
    /// Also index lanes that vehicles may not use.
    pub fn include_non_vehicle(mut self, yes: bool) -> Self {
        self.include_non_vehicle = yes;
        self
    }

    /// Sets the grid cell side (m); non-finite or non-positive values keep the default.
    pub fn cell_size_m(mut self, cell_size_m: f64) -> Self {
        if cell_size_m.is_finite() && cell_size_m > 0.0 {
            self.cell_size_m = cell_size_m;
        }
        self
    }
}

/// One straight piece of a lane's centre line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneSegment {
    /// Position of this segment in [`LaneIndex::segments`].
    pub id: u32,
    /// Index of the lane in [`RoadMap::lanes`].
    pub lane: u32,
    /// Start point (net coordinates, m), in the direction of travel.
    pub a: [f64; 2],
    /// End point (m).
    pub b: [f64; 2],
    /// Lane width (m).
    pub width_m: f64,
    /// Unit vector from `a` to `b`.
    pub dir: [f64; 2],
    /// Direction of travel (rad, 0 = east, counter-clockwise).
    pub heading_rad: f64,
    /// Length of the segment (m, > 0).
    pub length_m: f64,
    /// Distance along the lane's centre polyline from its first point to `a` (m).
    pub station_m: f64,
    /// Whether `a` is the lane's first point (the lane area ends square there).
    pub first: bool,
    /// Whether `b` is the lane's last point (the lane area ends square there).
    pub last: bool,
}

/// Where a point lies relative to one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentProjection {
    /// Projection parameter along the segment (m from `a`), not clamped.
    pub along_m: f64,
    /// Signed offset from the segment's line (m, positive to the left of travel).
    pub lateral_m: f64,
    /// Distance from the point to the segment (m, closest point clamped to the segment).
    pub distance_m: f64,
}

impl LaneSegment {
    /// Projects the point (x, y) onto the segment.
    #[inline]
    pub fn project(&self, x: f64, y: f64) -> SegmentProjection {
        let px = x - self.a[0];
        let py = y - self.a[1];
        let along_m = px * self.dir[0] + py * self.dir[1];
        let lateral_m = self.dir[0] * py - self.dir[1] * px;
        let t = along_m.clamp(0.0, self.length_m);
        let dx = px - t * self.dir[0];
        let dy = py - t * self.dir[1];
        SegmentProjection {
            along_m,
            lateral_m,
            distance_m: (dx * dx + dy * dy).sqrt(),
        }
    }

    /// Whether the point (x, y) lies on this piece of the lane: within half the width of the
    /// segment, and not before the lane's first or past its last point.
    #[inline]
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let hw = 0.5 * self.width_m;
        // Quick rejection: the distance is at least the offset from the segment's line.
        let lateral = self.dir[0] * (y - self.a[1]) - self.dir[1] * (x - self.a[0]);
        if lateral.abs() > hw {
            return false;
        }
        let p = self.project(x, y);
        if (self.first && p.along_m < 0.0) || (self.last && p.along_m > self.length_m) {
            return false;
        }
        p.distance_m <= hw
    }
}

/// The lane nearest a point, and where the point lies relative to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneMatch {
    /// Index of the lane in [`RoadMap::lanes`].
    pub lane: usize,
    /// The nearest segment's id in [`LaneIndex::segments`].
    pub segment: u32,
    /// Signed offset from the nearest segment's line (m, positive to the left of the direction
    /// of travel). Equals ± `distance_m` where the point projects inside the segment; at a
    /// polyline vertex or past a lane end it is the perpendicular part only.
    pub lateral_offset_m: f64,
    /// Distance along the lane from its first point to the point's projection, clamped to the
    /// lane (m).
    pub station_m: f64,
    /// Direction of travel of the nearest segment (rad, 0 = east, counter-clockwise).
    pub heading_rad: f64,
    /// Distance from the point to the lane's centre polyline (m).
    pub distance_m: f64,
}

/// Spatial index over a [`RoadMap`]'s lanes (see the module documentation).
///
/// Owns copies of what it needs (segments, lane ids), so it does not borrow the map.
#[derive(Debug, Clone)]
pub struct LaneIndex {
    segments: Vec<LaneSegment>,
    lane_ids: Vec<String>,
    /// Grid origin (m): the lower-left corner of cell (0, 0).
    origin: [f64; 2],
    cell_m: f64,
    /// R-tree of the segments' lane-area boxes (for radius queries).
    tree: RTree<SegmentBox>,
    nx: usize,
    ny: usize,
    /// `cell_start[c]..cell_start[c + 1]` indexes `cell_segs` for cell `c = iy * nx + ix`.
    cell_start: Vec<u32>,
    cell_segs: Vec<u32>,
}

/// Smallest absolute difference between two headings (rad, in [0, pi]).
pub fn heading_difference_rad(a_rad: f64, b_rad: f64) -> f64 {
    let d = (a_rad - b_rad).rem_euclid(2.0 * PI);
    if d > PI {
        2.0 * PI - d
    } else {
        d
    }
}

impl LaneIndex {
    /// Indexes the map's vehicle lanes with the default [`LaneIndexParams`].
    pub fn new(map: &RoadMap) -> Self {
        Self::with_params(map, LaneIndexParams::default())
    }

    /// Indexes the map's lanes with the given settings. Lanes with fewer than two distinct
    /// finite shape points, or a non-finite or non-positive width, get no segments (they are
    /// never matched); consecutive repeated points are skipped.
    pub fn with_params(map: &RoadMap, params: LaneIndexParams) -> Self {
        let mut segments = Vec::new();
        for (li, lane) in map.lanes.iter().enumerate() {
            if !(lane.allows_vehicles || params.include_non_vehicle) {
                continue;
            }
            if !(lane.width_m.is_finite() && lane.width_m > 0.0) {
                continue;
            }
            let pts: Vec<[f64; 2]> = lane
                .shape
                .iter()
                .copied()
                .filter(|p| p[0].is_finite() && p[1].is_finite())
                .collect();
            let first_seg = segments.len();
            let mut station_m = 0.0;
            for w in pts.windows(2) {
                let (a, b) = (w[0], w[1]);
                let dx = b[0] - a[0];
                let dy = b[1] - a[1];
                let length_m = (dx * dx + dy * dy).sqrt();
                if length_m <= 1e-9 {
                    continue;
                }
                segments.push(LaneSegment {
                    id: segments.len() as u32,
                    lane: li as u32,
                    a,
                    b,
                    width_m: lane.width_m,
                    dir: [dx / length_m, dy / length_m],
                    heading_rad: dy.atan2(dx),
                    length_m,
                    station_m,
                    first: false,
                    last: false,
                });
                station_m += length_m;
            }
            if segments.len() > first_seg {
                segments[first_seg].first = true;
                let n = segments.len();
                segments[n - 1].last = true;
            }
        }
        let lane_ids = map.lanes.iter().map(|l| l.id.clone()).collect();
        Self::build_grid(segments, lane_ids, params.cell_size_m)
    }

    fn build_grid(segments: Vec<LaneSegment>, lane_ids: Vec<String>, cell_m: f64) -> Self {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for s in &segments {
            let hw = 0.5 * s.width_m;
            for k in 0..2 {
                lo[k] = lo[k].min(s.a[k].min(s.b[k]) - hw);
                hi[k] = hi[k].max(s.a[k].max(s.b[k]) + hw);
            }
        }
        if segments.is_empty() {
            lo = [0.0; 2];
            hi = [0.0; 2];
        }
        let (wx, wy) = (hi[0] - lo[0], hi[1] - lo[1]);
        let mut cell_m = cell_m;
        // Grow the cells until the grid fits MAX_CELLS.
        while ((wx / cell_m).floor() + 1.0) * ((wy / cell_m).floor() + 1.0) > MAX_CELLS as f64 {
            cell_m *= 1.5;
        }
        let nx = (wx / cell_m).floor() as usize + 1;
        let ny = (wy / cell_m).floor() as usize + 1;
        let half_diag = cell_m * std::f64::consts::FRAC_1_SQRT_2;

        // Two passes (count, fill) over the cells each segment's lane area may touch: those in
        // its bounding box whose centre is within half width + half a cell diagonal of it.
        let mut counts = vec![0u32; nx * ny + 1];
        let mut cell_segs = Vec::new();
        let mut cell_start = vec![0u32; nx * ny + 1];
        for pass in 0..2 {
            let mut fill = if pass == 1 {
                cell_segs = vec![0u32; cell_start[nx * ny] as usize];
                cell_start.clone()
            } else {
                Vec::new()
            };
            for s in &segments {
                let hw = 0.5 * s.width_m;
                let reach = hw + half_diag;
                let ix0 = cell_coord(s.a[0].min(s.b[0]) - hw, lo[0], cell_m, nx);
                let ix1 = cell_coord(s.a[0].max(s.b[0]) + hw, lo[0], cell_m, nx);
                let iy0 = cell_coord(s.a[1].min(s.b[1]) - hw, lo[1], cell_m, ny);
                let iy1 = cell_coord(s.a[1].max(s.b[1]) + hw, lo[1], cell_m, ny);
                for iy in iy0..=iy1 {
                    let cy = lo[1] + (iy as f64 + 0.5) * cell_m;
                    for ix in ix0..=ix1 {
                        let cx = lo[0] + (ix as f64 + 0.5) * cell_m;
                        if s.project(cx, cy).distance_m > reach {
                            continue;
                        }
                        let c = iy * nx + ix;
                        if pass == 0 {
                            counts[c] += 1;
                        } else {
                            cell_segs[fill[c] as usize] = s.id;
                            fill[c] += 1;
                        }
                    }
                }
            }
            if pass == 0 {
                let mut acc = 0u32;
                for c in 0..nx * ny {
                    cell_start[c] = acc;
                    acc += counts[c];
                }
                cell_start[nx * ny] = acc;
            }
        }
        let tree = RTree::bulk_load(
            segments
                .iter()
                .map(|s| {
                    let hw = 0.5 * s.width_m;
                    let lo = [s.a[0].min(s.b[0]) - hw, s.a[1].min(s.b[1]) - hw];
                    let hi = [s.a[0].max(s.b[0]) + hw, s.a[1].max(s.b[1]) + hw];
                    GeomWithData::new(Rectangle::from_corners(lo, hi), s.id)
                })
                .collect(),
        );
        Self {
            segments,
            lane_ids,
            tree,
            origin: lo,
            cell_m,
            nx,
            ny,
            cell_start,
            cell_segs,
        }
    }

    /// Every indexed segment, in lane order (a lane's segments are consecutive, in the
    /// direction of travel); [`LaneSegment::id`] is the position here.
    pub fn segments(&self) -> &[LaneSegment] {
        &self.segments
    }

    /// The grid cell side actually used (m).
    pub fn cell_size_m(&self) -> f64 {
        self.cell_m
    }

    /// Id of the lane with this index in [`RoadMap::lanes`], if it exists.
    pub fn lane_id(&self, lane: usize) -> Option<&str> {
        self.lane_ids.get(lane).map(String::as_str)
    }

    /// Segment ids listed in the cell containing (x, y); empty outside the grid.
    #[inline]
    fn cell_at(&self, x: f64, y: f64) -> &[u32] {
        let fx = (x - self.origin[0]) / self.cell_m;
        let fy = (y - self.origin[1]) / self.cell_m;
        // Also rejects NaN.
        if !(fx >= 0.0 && fy >= 0.0 && fx < self.nx as f64 && fy < self.ny as f64) {
            return &[];
        }
        self.cell(fx as usize, fy as usize)
    }

    #[inline]
    fn cell(&self, ix: usize, iy: usize) -> &[u32] {
        let c = iy * self.nx + ix;
        &self.cell_segs[self.cell_start[c] as usize..self.cell_start[c + 1] as usize]
    }

    /// Calls `f` once for every segment whose lane area contains (x, y) (see
    /// [`LaneSegment::contains`]); a lane may be reported by two segments near a vertex.
    #[inline]
    pub fn for_each_segment_containing(&self, x: f64, y: f64, mut f: impl FnMut(&LaneSegment)) {
        for &id in self.cell_at(x, y) {
            let s = &self.segments[id as usize];
            if s.contains(x, y) {
                f(s);
            }
        }
    }

    /// Fills `out` with the indices (in [`RoadMap::lanes`]) of the lanes containing (x, y),
    /// ascending and without repeats. `out` is cleared first; reuse it to avoid allocating.
    pub fn lanes_containing_into(&self, x: f64, y: f64, out: &mut Vec<usize>) {
        out.clear();
        self.for_each_segment_containing(x, y, |s| out.push(s.lane as usize));
        out.sort_unstable();
        out.dedup();
    }

    /// Indices of the lanes containing (x, y), ascending (see [`Self::lanes_containing_into`]
    /// for the allocation-free form).
    pub fn lanes_containing(&self, x: f64, y: f64) -> Vec<usize> {
        let mut out = Vec::new();
        self.lanes_containing_into(x, y, &mut out);
        out
    }

    /// Whether any indexed lane contains (x, y).
    pub fn on_any_lane(&self, x: f64, y: f64) -> bool {
        self.cell_at(x, y)
            .iter()
            .any(|&id| self.segments[id as usize].contains(x, y))
    }

    /// Id of the lane at (x, y): of the lanes containing the point, the one whose centre line
    /// is nearest (ties: lowest lane index); `None` off every lane.
    pub fn lane_at(&self, x: f64, y: f64) -> Option<&str> {
        let mut best: Option<(f64, u32)> = None;
        self.for_each_segment_containing(x, y, |s| {
            let d = s.project(x, y).distance_m;
            if best.is_none_or(|(bd, bl)| d < bd || (d == bd && s.lane < bl)) {
                best = Some((d, s.lane));
            }
        });
        best.and_then(|(_, lane)| self.lane_id(lane as usize))
    }

    /// The lane whose centre line is nearest (x, y), however far; `None` for an empty index
    /// or a non-finite point. Ties go to the lowest segment id.
    pub fn nearest_lane(&self, x: f64, y: f64) -> Option<LaneMatch> {
        self.nearest_filtered(x, y, f64::INFINITY, |_| true)
    }

    /// Like [`Self::nearest_lane`], among lanes whose direction of travel (at the nearest
    /// point) is within `max_angle_rad` of `heading_rad` (rad, 0 = east, counter-clockwise):
    /// a vehicle heading north is not matched to the southbound lane beside it. `None` when
    /// no lane qualifies or an input is not finite.
    pub fn nearest_lane_with_heading(
        &self,
        x: f64,
        y: f64,
        heading_rad: f64,
        max_angle_rad: f64,
    ) -> Option<LaneMatch> {
        if !(heading_rad.is_finite() && max_angle_rad.is_finite()) {
            return None;
        }
        self.nearest_filtered(x, y, f64::INFINITY, |s| {
            heading_difference_rad(s.heading_rad, heading_rad) <= max_angle_rad
        })
    }

    /// Like [`Self::nearest_lane`], but only lanes whose centre line is within `max_distance_m`
    /// of the point; cheaper far from the road network.
    pub fn nearest_lane_within(&self, x: f64, y: f64, max_distance_m: f64) -> Option<LaneMatch> {
        self.nearest_filtered(x, y, max_distance_m, |_| true)
    }

    /// Ring search over the grid: scans rings of cells (Chebyshev distance r from the point's
    /// cell) and stops once the best distance found is within r cells, because every segment
    /// not yet seen lies entirely in rings beyond r, at least r * cell away.
    fn nearest_filtered(
        &self,
        x: f64,
        y: f64,
        max_distance_m: f64,
        accept: impl Fn(&LaneSegment) -> bool,
    ) -> Option<LaneMatch> {
        if !(x.is_finite() && y.is_finite()) || self.segments.is_empty() || max_distance_m < 0.0 {
            return None;
        }
        let fx = ((x - self.origin[0]) / self.cell_m).floor();
        let fy = ((y - self.origin[1]) / self.cell_m).floor();
        // Query cell (may lie outside the grid); clamp far-away points so the integers fit.
        let big = 4.0 * (self.nx.max(self.ny) as f64) + 4.0;
        let qx = fx.clamp(-big, big) as i64;
        let qy = fy.clamp(-big, big) as i64;
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        // The first ring that reaches the grid, and the last one that can hold cells.
        let dx_out = (-qx).max(qx - (nx - 1)).max(0);
        let dy_out = (-qy).max(qy - (ny - 1)).max(0);
        let r0 = dx_out.max(dy_out);
        let r_max = (qx.max(nx - 1 - qx)).max(qy.max(ny - 1 - qy)).max(r0);

        let mut best: Option<(f64, u32, SegmentProjection)> = None;
        let consider = |id: u32, best: &mut Option<(f64, u32, SegmentProjection)>| {
            let s = &self.segments[id as usize];
            let p = s.project(x, y);
            if p.distance_m > max_distance_m {
                return;
            }
            if let Some((bd, bid, _)) = *best {
                if p.distance_m > bd || (p.distance_m == bd && id >= bid) {
                    return;
                }
            }
            if accept(s) {
                *best = Some((p.distance_m, id, p));
            }
        };
        // Whether the point lies in its query cell (false when clamped from far away).
        let in_cell = fx == qx as f64 && fy == qy as f64;
        let (px, py) = (x - self.origin[0], y - self.origin[1]);
        for r in r0..=r_max {
            // Once rings 0..r-1 are scanned, a segment not yet seen has no centre-line point
            // in that block of cells, so it is at least as far as the block's boundary (at
            // least r - 1 cells when the point is in its cell, and in any case (r - 1) cells
            // from the clamped query cell). Stop when the best found is nearer.
            if r > 0 {
                let k = (r - 1) as f64;
                let c = self.cell_m;
                let lower_m = if in_cell {
                    let left = px - (qx as f64 - k) * c;
                    let right = (qx as f64 + 1.0 + k) * c - px;
                    let down = py - (qy as f64 - k) * c;
                    let up = (qy as f64 + 1.0 + k) * c - py;
                    left.min(right).min(down).min(up)
                } else {
                    k * c
                };
                let bound = best.map_or(max_distance_m, |(d, _, _)| d.min(max_distance_m));
                if lower_m > bound {
                    break;
                }
            }
            let y_lo = (qy - r).max(0);
            let y_hi = (qy + r).min(ny - 1);
            for iy in y_lo..=y_hi {
                let edge_row = iy == qy - r || iy == qy + r;
                if edge_row {
                    let x_lo = (qx - r).max(0);
                    let x_hi = (qx + r).min(nx - 1);
                    for ix in x_lo..=x_hi {
                        for &id in self.cell(ix as usize, iy as usize) {
                            consider(id, &mut best);
                        }
                    }
                } else {
                    // r > 0 here (ring 0 is a single edge row): its two side cells.
                    for ix in [qx - r, qx + r] {
                        if ix >= 0 && ix < nx {
                            for &id in self.cell(ix as usize, iy as usize) {
                                consider(id, &mut best);
                            }
                        }
                    }
                }
            }
        }
        best.map(|(_, id, p)| {
            let s = &self.segments[id as usize];
            LaneMatch {
                lane: s.lane as usize,
                segment: id,
                lateral_offset_m: p.lateral_m,
                station_m: s.station_m + p.along_m.clamp(0.0, s.length_m),
                heading_rad: s.heading_rad,
                distance_m: p.distance_m,
            }
        })
    }

    /// Calls `f` once for every segment whose lane area comes within `radius_m` of (x, y),
    /// i.e. whose centre line is within `radius_m` + half the lane width, in a deterministic
    /// order; does not allocate. Nothing for a non-finite point or a negative radius.
    ///
    /// Served by the R-tree of segment boxes, not the grid: a long segment is listed in every
    /// grid cell along it, so a radius query over many cells meets it many times, while the
    /// tree holds it once (about 3x faster than the grid on the grid scenario).
    pub fn for_each_segment_near(
        &self,
        x: f64,
        y: f64,
        radius_m: f64,
        mut f: impl FnMut(&LaneSegment),
    ) {
        if !(x.is_finite() && y.is_finite() && radius_m >= 0.0) {
            return;
        }
        let r = radius_m.min(1e12);
        let query = AABB::from_corners([x - r, y - r], [x + r, y + r]);
        for hit in self.tree.locate_in_envelope_intersecting(query) {
            let s = &self.segments[hit.data as usize];
            let lim = r + 0.5 * s.width_m;
            let px = x - s.a[0];
            let py = y - s.a[1];
            let lateral = s.dir[0] * py - s.dir[1] * px;
            if lateral.abs() > lim {
                continue;
            }
            if s.project(x, y).distance_m <= lim {
                f(s);
            }
        }
    }

    /// Fills `out` with the segments of [`Self::for_each_segment_near`] (copies: a
    /// [`LaneSegment`] is a small `Copy` value, so the buffer does not borrow the index).
    /// `out` is cleared first and never shrunk: reuse it across calls and the query does not
    /// allocate.
    pub fn segments_near(&self, x: f64, y: f64, radius_m: f64, out: &mut Vec<LaneSegment>) {
        out.clear();
        self.for_each_segment_near(x, y, radius_m, |s| out.push(*s));
    }
}

/// Cell coordinate of `v` along one axis, clamped into 0..n.
#[inline]
fn cell_coord(v: f64, lo: f64, cell_m: f64, n: usize) -> usize {
    let f = ((v - lo) / cell_m).floor();
    if f.is_nan() || f < 0.0 {
        0
    } else if f >= (n - 1) as f64 {
        n - 1
    } else {
        f as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{EdgeFunction, Lane};
    use rand::{rngs::StdRng, RngExt, SeedableRng};
    use std::f64::consts::FRAC_PI_2;

    /// Floating-point slack for results that are exact in real arithmetic (m or rad).
    const EXACT: f64 = 1e-9;

    fn lane(id: &str, shape: &[[f64; 2]], width_m: f64) -> Lane {
        let edge_id = id.rsplit_once('_').map_or(id, |(e, _)| e).to_string();
        Lane {
            id: id.to_string(),
            function: if id.starts_with(':') {
                EdgeFunction::Internal
            } else {
                EdgeFunction::Normal
            },
            edge_id,
            index: 0,
            width_m,
            speed_mps: 13.89,
            length_m: 0.0,
            shape: shape.to_vec(),
            z_m: vec![],
            allows_vehicles: true,
        }
    }

    fn map(lanes: Vec<Lane>) -> RoadMap {
        RoadMap {
            lanes,
            ..Default::default()
        }
    }

    /// A two-way straight road along x (0..100 m): lane 0 eastbound at y = -1.75, lane 1
    /// westbound at y = +1.75, 3.5 m wide each.
    fn two_way() -> RoadMap {
        map(vec![
            lane("E_0", &[[0.0, -1.75], [100.0, -1.75]], 3.5),
            lane("W_0", &[[100.0, 1.75], [0.0, 1.75]], 3.5),
        ])
    }

    #[test]
    fn straight_lanes_contain_points_within_half_width() {
        let idx = LaneIndex::new(&two_way());
        assert_eq!(idx.lanes_containing(50.0, -1.75), vec![0]);
        assert_eq!(idx.lanes_containing(50.0, -3.4), vec![0]);
        assert!(idx.lanes_containing(50.0, -3.6).is_empty());
        assert_eq!(idx.lanes_containing(50.0, 3.0), vec![1]);
        // The shared boundary y = 0 is within half width of both.
        assert_eq!(idx.lanes_containing(50.0, 0.0), vec![0, 1]);
        assert_eq!(idx.lane_at(50.0, -0.1), Some("E_0"));
        assert_eq!(idx.lane_at(50.0, 0.1), Some("W_0"));
        assert_eq!(idx.lane_at(50.0, 10.0), None);
        assert!(idx.on_any_lane(10.0, 1.0));
        assert!(!idx.on_any_lane(10.0, 5.0));
    }

    #[test]
    fn lane_area_ends_square_at_the_lane_ends() {
        let idx = LaneIndex::new(&two_way());
        assert_eq!(idx.lanes_containing(0.01, -1.75), vec![0]);
        assert!(idx.lanes_containing(-0.01, -1.75).is_empty());
        assert!(idx.lanes_containing(100.01, -1.75).is_empty());
        // Nearest still works past the end, with the station clamped.
        let m = idx.nearest_lane(103.0, -1.75).unwrap();
        assert_eq!(m.lane, 0);
        assert!((m.station_m - 100.0).abs() < EXACT);
        assert!((m.distance_m - 3.0).abs() < EXACT);
    }

    #[test]
    fn lateral_offset_is_positive_left_of_travel_and_heading_is_math_convention() {
        let idx = LaneIndex::new(&two_way());
        // 0.5 m north of the eastbound centre line: left of travel.
        let m = idx.nearest_lane(30.0, -1.25).unwrap();
        assert_eq!(m.lane, 0);
        assert!((m.lateral_offset_m - 0.5).abs() < EXACT);
        assert!((m.distance_m - 0.5).abs() < EXACT);
        assert!((m.station_m - 30.0).abs() < EXACT);
        assert!(m.heading_rad.abs() < EXACT);
        // 0.5 m north of the westbound centre line: right of travel.
        let m = idx.nearest_lane(30.0, 2.25).unwrap();
        assert_eq!(m.lane, 1);
        assert!((m.lateral_offset_m + 0.5).abs() < EXACT);
        assert!((m.station_m - 70.0).abs() < EXACT);
        assert!((m.heading_rad - PI).abs() < EXACT);
        let north = LaneIndex::new(&map(vec![lane("N_0", &[[0.0, 0.0], [0.0, 50.0]], 3.2)]));
        let m = north.nearest_lane(-1.0, 10.0).unwrap();
        assert!((m.heading_rad - FRAC_PI_2).abs() < EXACT);
        assert!(
            (m.lateral_offset_m - 1.0).abs() < EXACT,
            "west of northbound is left"
        );
    }

    #[test]
    fn heading_aware_nearest_skips_the_opposite_lane() {
        let idx = LaneIndex::new(&two_way());
        // Closer to the westbound lane, but driving east.
        let p = (40.0, 1.0);
        assert_eq!(idx.nearest_lane(p.0, p.1).unwrap().lane, 1);
        let m = idx.nearest_lane_with_heading(p.0, p.1, 0.1, 0.5).unwrap();
        assert_eq!(m.lane, 0);
        assert!((m.lateral_offset_m - 2.75).abs() < EXACT);
        // Heading wraps: -pi + 0.1 is within 0.2 of pi.
        assert_eq!(
            idx.nearest_lane_with_heading(p.0, p.1, -PI + 0.1, 0.2)
                .unwrap()
                .lane,
            1
        );
        // Driving north: no lane within 0.5 rad.
        assert!(idx
            .nearest_lane_with_heading(p.0, p.1, FRAC_PI_2, 0.5)
            .is_none());
        assert!(idx
            .nearest_lane_with_heading(p.0, p.1, f64::NAN, 0.5)
            .is_none());
    }

    #[test]
    fn heading_difference_wraps() {
        assert!((heading_difference_rad(PI - 0.1, -PI + 0.1) - 0.2).abs() < EXACT);
        assert!((heading_difference_rad(0.0, 2.0 * PI)).abs() < EXACT);
        assert!((heading_difference_rad(-FRAC_PI_2, FRAC_PI_2) - PI).abs() < EXACT);
    }

    /// Centre line of a counter-clockwise arc of radius `r_m` about the origin, from angle 0 to
    /// `end_rad`, sampled every `step_rad`.
    fn arc(r_m: f64, end_rad: f64, step_rad: f64) -> Vec<[f64; 2]> {
        let n = (end_rad / step_rad).round() as usize;
        (0..=n)
            .map(|i| {
                let t = end_rad * i as f64 / n as f64;
                [r_m * t.cos(), r_m * t.sin()]
            })
            .collect()
    }

    #[test]
    fn curved_polyline_offsets_stations_and_headings() {
        // Radius 50 m, 1 degree chords: a chord lies at most r (1 - cos 0.5 deg) = 1.9 mm
        // inside the arc and is shorter than it by a factor 1 - 1.3e-5, so offsets and
        // stations are checked to 5 mm and 1 cm.
        const CHORD_OFFSET_M: f64 = 5e-3;
        const CHORD_STATION_M: f64 = 1e-2;
        let r = 50.0;
        let idx = LaneIndex::new(&map(vec![lane(
            "A_0",
            &arc(r, FRAC_PI_2, 1f64.to_radians()),
            3.0,
        )]));
        for deg in [5.0f64, 30.0, 44.5, 80.0] {
            let t = deg.to_radians();
            // 1 m towards the centre of a counter-clockwise arc is left of travel.
            let (x, y) = ((r - 1.0) * t.cos(), (r - 1.0) * t.sin());
            let m = idx.nearest_lane(x, y).unwrap();
            assert!(
                (m.lateral_offset_m - 1.0).abs() < CHORD_OFFSET_M,
                "{deg}: {m:?}"
            );
            assert!(
                (m.station_m - r * t).abs() < CHORD_STATION_M,
                "{deg}: {m:?}"
            );
            // Tangent direction of a CCW circle at angle t is t + 90 deg.
            assert!(heading_difference_rad(m.heading_rad, t + FRAC_PI_2) < 1f64.to_radians());
            assert_eq!(idx.lanes_containing(x, y), vec![0]);
            let (xo, yo) = ((r + 1.6) * t.cos(), (r + 1.6) * t.sin());
            assert!(idx.lanes_containing(xo, yo).is_empty(), "{deg}: outside");
            let m = idx.nearest_lane(xo, yo).unwrap();
            assert!((m.lateral_offset_m + 1.6).abs() < CHORD_OFFSET_M);
        }
    }

    /// A junction: two crossing internal lanes and a turning one, overlapping at the centre.
    fn junction() -> RoadMap {
        map(vec![
            lane(":J_0_0", &[[-7.5, -1.75], [7.5, -1.75]], 3.5),
            lane(":J_1_0", &[[1.75, -7.5], [1.75, 7.5]], 3.5),
            // Left turn from the northbound approach to westbound, a quarter circle.
            lane(
                ":J_2_0",
                &arc(9.25, FRAC_PI_2, 5f64.to_radians())
                    .iter()
                    .map(|p| [p[0] - 7.5, p[1] - 7.5])
                    .collect::<Vec<_>>(),
                3.5,
            ),
        ])
    }

    #[test]
    fn junction_internal_lanes_overlap() {
        let idx = LaneIndex::new(&junction());
        // Where the straight lanes cross, both contain the point.
        let at = idx.lanes_containing(1.75, -1.75);
        assert!(at.contains(&0) && at.contains(&1), "{at:?}");
        // lane_at picks the nearer centre line.
        assert_eq!(idx.lane_at(1.75, -1.0), Some(":J_1_0"));
        assert_eq!(idx.lane_at(1.0, -1.75), Some(":J_0_0"));
        // Heading picks among overlapping lanes.
        let m = idx
            .nearest_lane_with_heading(1.6, -1.6, FRAC_PI_2, 0.3)
            .unwrap();
        assert_eq!(m.lane, 1);
        let m = idx.nearest_lane_with_heading(1.6, -1.6, 0.0, 0.3).unwrap();
        assert_eq!(m.lane, 0);
    }

    #[test]
    fn overlapping_parallel_lanes_both_contain_the_shared_strip() {
        // Centres 3 m apart, 4 m wide: the strip 1..2 m from the first centre is in both.
        let idx = LaneIndex::new(&map(vec![
            lane("A_0", &[[0.0, 0.0], [50.0, 0.0]], 4.0),
            lane("A_1", &[[0.0, 3.0], [50.0, 3.0]], 4.0),
        ]));
        assert_eq!(idx.lanes_containing(25.0, 1.5), vec![0, 1]);
        assert_eq!(idx.lane_at(25.0, 1.4), Some("A_0"));
        assert_eq!(idx.lane_at(25.0, 1.6), Some("A_1"));
        // Exactly between: equal distances, lowest lane index.
        assert_eq!(idx.lane_at(25.0, 1.5), Some("A_0"));
    }

    #[test]
    fn non_vehicle_lanes_are_left_out_unless_asked_for() {
        let mut walk = lane(":J_w0_0", &[[0.0, 5.0], [10.0, 5.0]], 2.0);
        walk.function = EdgeFunction::WalkingArea;
        walk.allows_vehicles = false;
        let m = map(vec![lane("E_0", &[[0.0, 0.0], [10.0, 0.0]], 3.2), walk]);
        assert!(LaneIndex::new(&m).lanes_containing(5.0, 5.0).is_empty());
        assert_eq!(LaneIndex::new(&m).nearest_lane(5.0, 5.0).unwrap().lane, 0);
        let all = LaneIndex::with_params(&m, LaneIndexParams::default().include_non_vehicle(true));
        assert_eq!(all.lanes_containing(5.0, 5.0), vec![1]);
        assert_eq!(all.lane_at(5.0, 5.0), Some(":J_w0_0"));
    }

    #[test]
    fn degenerate_input_gives_no_match_and_no_panic() {
        let empty = LaneIndex::new(&RoadMap::default());
        assert!(empty.nearest_lane(0.0, 0.0).is_none());
        assert!(empty.lanes_containing(0.0, 0.0).is_empty());
        let mut buf = Vec::new();
        empty.segments_near(0.0, 0.0, 10.0, &mut buf);
        assert!(buf.is_empty());
        let m = map(vec![
            lane("P_0", &[[1.0, 1.0]], 3.2),
            lane("R_0", &[[2.0, 2.0], [2.0, 2.0]], 3.2),
            lane("N_0", &[[0.0, 0.0], [10.0, 0.0]], f64::NAN),
            lane(
                "D_0",
                &[[0.0, 0.0], [0.0, 0.0], [f64::NAN, 1.0], [5.0, 0.0]],
                3.2,
            ),
        ]);
        let idx = LaneIndex::new(&m);
        assert_eq!(idx.segments().len(), 1, "only D_0 has a usable segment");
        assert_eq!(idx.segments()[0].lane, 3);
        assert!(idx.segments()[0].first && idx.segments()[0].last);
        assert_eq!(idx.lane_at(2.5, 0.0), Some("D_0"));
        assert!(idx.nearest_lane(f64::NAN, 0.0).is_none());
        assert!(idx.nearest_lane(0.0, f64::INFINITY).is_none());
        assert!(idx.lanes_containing(f64::NAN, f64::NAN).is_empty());
        idx.segments_near(f64::NAN, 0.0, 10.0, &mut buf);
        assert!(buf.is_empty());
        idx.segments_near(2.0, 0.0, -1.0, &mut buf);
        assert!(buf.is_empty());
        // Very far away: still the one lane, found without scanning forever.
        let far = idx.nearest_lane(1e9, -1e9).unwrap();
        assert_eq!(far.lane, 3);
        assert!(idx.nearest_lane_within(1e3, 0.0, 10.0).is_none());
        assert!((idx.nearest_lane_within(8.0, 0.0, 3.5).unwrap().distance_m - 3.0).abs() < EXACT);
    }

    #[test]
    fn stations_accumulate_over_segments() {
        let idx = LaneIndex::new(&map(vec![lane(
            "L_0",
            &[[0.0, 0.0], [30.0, 0.0], [30.0, 40.0], [0.0, 40.0]],
            3.0,
        )]));
        let m = idx.nearest_lane(31.0, 20.0).unwrap();
        assert!((m.station_m - 50.0).abs() < EXACT);
        assert!(
            (m.lateral_offset_m + 1.0).abs() < EXACT,
            "east of northbound is right"
        );
        let m = idx.nearest_lane(10.0, 41.0).unwrap();
        assert!((m.station_m - 90.0).abs() < EXACT);
        let segs = idx.segments();
        assert_eq!(segs.len(), 3);
        assert!(segs[0].first && !segs[0].last && !segs[1].first && segs[2].last);
        // Round joint: a point just outside the corner (30, 0) but within 1.5 m of it.
        assert_eq!(idx.lanes_containing(31.0, -1.0), vec![0]);
    }

    /// Brute force over every segment, the reference for the grid.
    fn brute_nearest(idx: &LaneIndex, x: f64, y: f64) -> f64 {
        idx.segments()
            .iter()
            .map(|s| s.project(x, y).distance_m)
            .fold(f64::INFINITY, f64::min)
    }

    fn random_map(rng: &mut StdRng, n_lanes: usize) -> RoadMap {
        let lanes = (0..n_lanes)
            .map(|i| {
                let mut p = [
                    rng.random_range(-300.0..300.0),
                    rng.random_range(-300.0..300.0),
                ];
                let mut h: f64 = rng.random_range(-PI..PI);
                let n = rng.random_range(2..8);
                let mut shape = vec![p];
                for _ in 1..n {
                    h += rng.random_range(-0.6..0.6);
                    let len = rng.random_range(0.5..80.0);
                    p = [p[0] + len * h.cos(), p[1] + len * h.sin()];
                    shape.push(p);
                }
                lane(&format!("L{i}_0"), &shape, rng.random_range(2.5..4.5))
            })
            .collect();
        map(lanes)
    }

    #[test]
    fn grid_queries_equal_brute_force_on_random_maps() {
        let mut rng = StdRng::seed_from_u64(7);
        let mut buf = Vec::new();
        let mut lanes = Vec::new();
        for (round, cell) in [0.7, 3.0, 8.0, 40.0, 2000.0].into_iter().enumerate() {
            let m = random_map(&mut rng, 60);
            let idx = LaneIndex::with_params(&m, LaneIndexParams::default().cell_size_m(cell));
            for q in 0..1500 {
                // Mostly inside the map's area, some far outside it.
                let span = if q % 10 == 0 { 2000.0 } else { 400.0 };
                let (x, y) = (rng.random_range(-span..span), rng.random_range(-span..span));
                let m = idx.nearest_lane(x, y).unwrap();
                let want = brute_nearest(&idx, x, y);
                assert!(
                    (m.distance_m - want).abs() < EXACT,
                    "round {round} q {q}: {m:?} vs {want}"
                );
                let mut want_lanes: Vec<usize> = idx
                    .segments()
                    .iter()
                    .filter(|s| s.contains(x, y))
                    .map(|s| s.lane as usize)
                    .collect();
                want_lanes.sort_unstable();
                want_lanes.dedup();
                idx.lanes_containing_into(x, y, &mut lanes);
                assert_eq!(lanes, want_lanes, "round {round} q {q}");
                let radius = rng.random_range(0.0..25.0);
                idx.segments_near(x, y, radius, &mut buf);
                let mut got: Vec<u32> = buf.iter().map(|s| s.id).collect();
                got.sort_unstable(); // any order, but each segment once
                let want_near: Vec<u32> = idx
                    .segments()
                    .iter()
                    .filter(|s| s.project(x, y).distance_m <= radius + 0.5 * s.width_m)
                    .map(|s| s.id)
                    .collect();
                assert_eq!(got, want_near, "round {round} q {q} r {radius}");
                let h = rng.random_range(-PI..PI);
                let hm = idx.nearest_lane_with_heading(x, y, h, 0.4);
                let want_h = idx
                    .segments()
                    .iter()
                    .filter(|s| heading_difference_rad(s.heading_rad, h) <= 0.4)
                    .map(|s| s.project(x, y).distance_m)
                    .fold(f64::INFINITY, f64::min);
                match hm {
                    Some(hm) => assert!((hm.distance_m - want_h).abs() < EXACT),
                    None => assert!(want_h.is_infinite()),
                }
            }
        }
    }

    #[test]
    fn huge_extent_caps_the_cell_count() {
        let m = map(vec![
            lane("A_0", &[[0.0, 0.0], [10.0, 0.0]], 3.2),
            lane("B_0", &[[1e6, 1e6], [1e6 + 10.0, 1e6]], 3.2),
        ]);
        let idx = LaneIndex::new(&m);
        let cells = ((1e6 + 20.0) / idx.cell_size_m() + 1.0).powi(2);
        assert!(
            idx.cell_size_m() > 8.0 && cells <= MAX_CELLS as f64,
            "{}",
            idx.cell_size_m()
        );
        assert_eq!(idx.lane_at(1e6 + 5.0, 1e6), Some("B_0"));
        assert_eq!(idx.nearest_lane(5e5, 5e5 - 1.0).unwrap().lane, 0);
    }
}
