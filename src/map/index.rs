//! The spatial index behind every lane query: the [`LaneSegment`]s of a map's lanes in an
//! R-tree of their lane-area boxes, so that a query costs what the neighbourhood of the point
//! holds, not what the network holds.
//!
//! The distance to the nearest lane, which the static methods ask for every particle, comes
//! from a uniform grid of the same boxes ([`LaneIndex::distance_to_lanes_m`]): a ring search
//! that stops near the point, where walking the tree cost more with every level.
//!
//! One query path: [`LaneIndex::segments_near`] lists the segments whose box comes within a
//! radius of a point, in ascending segment id (the order the segments were made in, so sums
//! over candidates do not depend on the tree's layout). The estimators' lane probability,
//! centre-line weight, turn lookup, height and lane at a point ([`super::prob`]) filter that
//! list; scoring and the emulator read one lane's segments ([`LaneIndex::lane_segments`]).
//!
//! ```
//! use coopnav::map::{Lane, EdgeFunction, RoadMap, LaneIndex};
//! use coopnav::map::prob::lane_at;
//! let lane = Lane {
//!     id: "E0_0".into(), edge_id: "E0".into(), function: EdgeFunction::Normal, index: 0,
//!     width_m: 3.5, speed_mps: 13.9, length_m: 100.0,
//!     shape: vec![[0.0, 0.0], [100.0, 0.0]], z_m: vec![], allows_vehicles: true,
//! };
//! let map = RoadMap { lanes: vec![lane], ..Default::default() };
//! let index = LaneIndex::from_map(&map);
//! let mut scratch = Vec::new();
//! let s = lane_at(&index, [30.0, 1.0], None, &mut scratch).unwrap();
//! assert_eq!(index.lane_id(s.lane), "E0_0");
//! assert!((s.project([30.0, 1.0]).lateral_m - 1.0).abs() < 1e-12); // 1 m left of travel
//! assert!(lane_at(&index, [30.0, 2.0], None, &mut scratch).is_none()); // beyond 1.75 m
//! ```
use super::grid::Grid;
use super::prob::SegmentSource;
use super::segment::{lane_segments, LaneSegment, SegmentProjection};
use super::RoadMap;
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

/// A segment's lane-area box in the R-tree, with the segment id.
type SegmentBox = GeomWithData<Rectangle<[f64; 2]>, u32>;

/// Spatial index over a [`RoadMap`]'s lanes (see the module documentation).
///
/// Owns copies of what it needs (segments, lane ids), so it does not borrow the map.
#[derive(Debug, Clone)]
pub struct LaneIndex {
    segments: Vec<LaneSegment>,
    /// Per segment: its lane-area box (xmin, ymin, xmax, ymax).
    boxes: Vec<[f64; 4]>,
    /// `lane_start[l]..lane_start[l + 1]` are lane l's segments.
    lane_start: Vec<u32>,
    lane_ids: Vec<String>,
    tree: RTree<SegmentBox>,
    /// Uniform grid of the same boxes, for the distance to the nearest lane.
    grid: Grid,
    /// Identity of the indexed contents (a clone shares it): the key of the per-thread
    /// neighbourhood cache of [`LaneIndex::segments_near`].
    id: u64,
}

/// Source of [`LaneIndex::id`]s.
static NEXT_INDEX_ID: AtomicU64 = AtomicU64::new(0);

/// Neighbourhoods each thread remembers ([`LaneIndex::segments_near`]): at least the vehicles
/// of one filter group, whose particles query in turn.
const NEAR_CACHE_ENTRIES: usize = 16;

/// One remembered neighbourhood: every segment whose box comes within `radius_m` of `centre`
/// (the tree's answer, ascending) in index `index`, with its box.
#[derive(Debug)]
struct NearEntry {
    index: u64,
    centre: [f64; 2],
    radius_m: f64,
    segs: Vec<(u32, [f64; 4])>,
}

thread_local! {
    /// This thread's neighbourhoods and the slot the next new one replaces.
    static NEAR_CACHE: RefCell<(Vec<NearEntry>, usize)> = const { RefCell::new((Vec::new(), 0)) };
}

impl LaneIndex {
    /// Indexes the lanes vehicles may use (not sidewalks, crossings, walking areas, bicycle
    /// lanes): what the estimators match to.
    pub fn from_map(map: &RoadMap) -> LaneIndex {
        Self::build(map, |l| l.allows_vehicles)
    }

    /// Indexes every lane, whatever may use it: for looking up a lane named by a trace.
    pub fn all_lanes(map: &RoadMap) -> LaneIndex {
        Self::build(map, |_| true)
    }

    fn build(map: &RoadMap, keep: impl Fn(&super::Lane) -> bool) -> LaneIndex {
        let (segments, lane_start) = lane_segments(map, keep);
        let boxes: Vec<[f64; 4]> = segments.iter().map(LaneSegment::bbox).collect();
        let tree = RTree::bulk_load(
            boxes
                .iter()
                .enumerate()
                .map(|(i, b)| {
                    GeomWithData::new(
                        Rectangle::from_corners([b[0], b[1]], [b[2], b[3]]),
                        i as u32,
                    )
                })
                .collect(),
        );
        LaneIndex {
            grid: Grid::new(&boxes),
            segments,
            boxes,
            lane_start,
            lane_ids: map.lanes.iter().map(|l| l.id.clone()).collect(),
            tree,
            id: NEXT_INDEX_ID.fetch_add(1, Ordering::Relaxed),
        }
    }

    /// Every indexed segment, in lane order (a lane's segments are consecutive, in the
    /// direction of travel); [`LaneSegment::id`] is the position here.
    pub fn segments(&self) -> &[LaneSegment] {
        &self.segments
    }

    /// The segments of lane `lane` (index in [`RoadMap::lanes`]), in the direction of travel;
    /// empty for a lane that is not indexed or does not exist.
    pub fn lane_segments(&self, lane: usize) -> &[LaneSegment] {
        match (self.lane_start.get(lane), self.lane_start.get(lane + 1)) {
            (Some(&a), Some(&b)) => &self.segments[a as usize..b as usize],
            _ => &[],
        }
    }

    /// Id of the lane with this index in [`RoadMap::lanes`] (every lane of the map has one,
    /// indexed or not).
    ///
    /// # Panics
    /// If `lane` is not an index into the map's lanes.
    pub fn lane_id(&self, lane: usize) -> &str {
        &self.lane_ids[lane]
    }

    /// Appends to `out` (cleared first) the ids of the segments whose lane-area box comes
    /// within `radius_m` of `p` along each axis, ascending: every segment whose lane area is
    /// within `radius_m` of `p`, and a few more that the caller's exact test removes. Nothing
    /// for a non-finite point or radius. Reuse `out` and the query does not allocate.
    ///
    /// Queries come in neighbourhoods (a filter's particles ask about one vehicle in turn), so
    /// each thread remembers the tree's answer for a few wider discs ([`NEAR_CACHE_ENTRIES`]);
    /// a query inside one is answered by the same box test on that shorter list, which gives
    /// the same ids in the same order as the tree would.
    pub fn segments_near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<u32>) {
        out.clear();
        if !(p[0].is_finite() && p[1].is_finite() && !radius_m.is_nan()) {
            return;
        }
        // The wider disc remembered: room for the neighbouring particles' queries.
        let cover_m = 1.25 * radius_m.max(0.0) + 3.0;
        if !cover_m.is_finite() {
            return self.tree_near(p, radius_m, out);
        }
        NEAR_CACHE.with_borrow_mut(|(entries, next)| {
            let hit = entries.iter().find(|e| {
                // Rounding slack of the two box tests (m).
                let slack = 1e-6 + 1e-9 * (e.centre[0].abs() + e.centre[1].abs() + e.radius_m);
                e.index == self.id
                    && (p[0] - e.centre[0]).abs().max((p[1] - e.centre[1]).abs()) + radius_m
                        <= e.radius_m - slack
            });
            if let Some(e) = hit {
                for (i, b) in &e.segs {
                    if box_within(b, p, radius_m) {
                        out.push(*i);
                    }
                }
                return;
            }
            let mut segs = if entries.len() < NEAR_CACHE_ENTRIES {
                Vec::new()
            } else {
                std::mem::take(&mut entries[*next].segs)
            };
            self.tree_near(p, cover_m, out);
            segs.clear();
            segs.extend(out.iter().map(|&i| (i, self.boxes[i as usize])));
            out.clear();
            for (i, b) in &segs {
                if box_within(b, p, radius_m) {
                    out.push(*i);
                }
            }
            let e = NearEntry {
                index: self.id,
                centre: p,
                radius_m: cover_m,
                segs,
            };
            if entries.len() < NEAR_CACHE_ENTRIES {
                entries.push(e);
            } else {
                entries[*next] = e;
                *next = (*next + 1) % NEAR_CACHE_ENTRIES;
            }
        });
    }

    /// [`LaneIndex::segments_near`] from the tree (finite `p`, radius not NaN).
    fn tree_near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<u32>) {
        out.clear();
        // The tree finds boxes meeting a slightly larger square; the test on the stored box
        // then decides, so the set is exactly "box within radius_m" however the tree rounds.
        let r = radius_m.max(0.0);
        let slack = 1e-9 + 1e-12 * (p[0].abs() + p[1].abs() + r);
        let (lo, hi) = (
            [p[0] - r - slack, p[1] - r - slack],
            [p[0] + r + slack, p[1] + r + slack],
        );
        for hit in self
            .tree
            .locate_in_envelope_intersecting(AABB::from_corners(lo, hi))
        {
            if box_within(&self.boxes[hit.data as usize], p, radius_m) {
                out.push(hit.data);
            }
        }
        out.sort_unstable();
    }

    /// Distance from `p` to the nearest segment ([`LaneSegment::distance_m`], 0 on one), at
    /// most `max_m`, from a ring search over the grid; `max_m` for a non-finite point.
    pub fn distance_to_lanes_m(&self, p: [f64; 2], max_m: f64) -> f64 {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return max_m;
        }
        self.grid.distance_m(&self.segments, p, max_m)
    }

    /// The segment of lane `lane` whose centre line is nearest `p`, among those `accept`
    /// admits (ties: the earlier segment), with where `p` lies relative to it.
    pub fn nearest_on_lane(
        &self,
        lane: usize,
        p: [f64; 2],
        accept: impl Fn(&LaneSegment) -> bool,
    ) -> Option<(&LaneSegment, SegmentProjection)> {
        let mut best: Option<(&LaneSegment, SegmentProjection)> = None;
        for s in self.lane_segments(lane) {
            if !accept(s) {
                continue;
            }
            let q = s.project(p);
            if best.is_none_or(|(_, b)| q.distance_m < b.distance_m) {
                best = Some((s, q));
            }
        }
        best
    }

    /// Direction of travel (rad, 0 = east, counter-clockwise) of lane `lane` where it passes
    /// nearest `p`.
    pub fn lane_heading_at(&self, lane: usize, p: [f64; 2]) -> Option<f64> {
        self.nearest_on_lane(lane, p, |_| true)
            .map(|(s, _)| s.heading_rad)
    }

    /// Height of lane `lane`'s centre line where it passes nearest `p`, among its segments
    /// with a height ([`LaneSegment::height_at_m`]); `None` where the lane has none.
    pub fn lane_height_at(&self, lane: usize, p: [f64; 2]) -> Option<f64> {
        self.nearest_on_lane(lane, p, |s| s.z_m.iter().any(Option::is_some))
            .and_then(|(s, q)| s.height_at_m(q.along_m))
    }
}

/// Whether box `b` (xmin, ymin, xmax, ymax) comes within `radius_m` of `p` along each axis.
#[inline]
fn box_within(b: &[f64; 4], p: [f64; 2], radius_m: f64) -> bool {
    p[0] >= b[0] - radius_m
        && p[0] <= b[2] + radius_m
        && p[1] >= b[1] - radius_m
        && p[1] <= b[3] + radius_m
}

impl SegmentSource for LaneIndex {
    fn segments(&self) -> &[LaneSegment] {
        LaneIndex::segments(self)
    }

    fn segments_near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<u32>) {
        LaneIndex::segments_near(self, p, radius_m, out)
    }

    fn lane_id(&self, lane: usize) -> &str {
        LaneIndex::lane_id(self, lane)
    }

    fn distance_to_lanes_m(&self, p: [f64; 2], max_m: f64, _scratch: &mut Vec<u32>) -> f64 {
        LaneIndex::distance_to_lanes_m(self, p, max_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::prob::lane_at;
    use crate::map::{EdgeFunction, Lane};
    use rand::{rngs::StdRng, RngExt, SeedableRng};
    use std::f64::consts::PI;

    /// Floating-point slack for results that are exact in real arithmetic (m or rad).
    const EXACT: f64 = 1e-9;

    fn lane(id: &str, shape: &[[f64; 2]], width_m: f64) -> Lane {
        Lane {
            id: id.to_string(),
            edge_id: id.to_string(),
            function: EdgeFunction::Normal,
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

    fn id_at(idx: &LaneIndex, p: [f64; 2]) -> Option<&str> {
        lane_at(idx, p, None, &mut Vec::new()).map(|s| idx.lane_id(s.lane))
    }

    #[test]
    fn lane_area_ends_square_and_joints_are_mitred() {
        // East 30 m, then north 40 m: the outer corner at (30, 0) is mitred.
        let idx = LaneIndex::from_map(&map(vec![lane(
            "L_0",
            &[[0.0, 0.0], [30.0, 0.0], [30.0, 40.0]],
            3.0,
        )]));
        assert_eq!(id_at(&idx, [0.01, 1.0]), Some("L_0"));
        assert_eq!(id_at(&idx, [-0.01, 1.0]), None, "square start");
        assert_eq!(id_at(&idx, [29.0, 40.01]), None, "square end");
        // The mitre reaches the corner of the two outer edges, (31.5, -1.5); a round joint
        // would stop 1.5 m from (30, 0).
        assert_eq!(id_at(&idx, [31.4, -1.4]), Some("L_0"));
        assert_eq!(id_at(&idx, [31.6, -1.4]), None);
        // Every point of the lane lies on exactly one of its segments.
        let mut rng = StdRng::seed_from_u64(1);
        for _ in 0..20_000 {
            let p = [rng.random_range(-2.0..33.0), rng.random_range(-3.0..42.0)];
            let n = idx.segments().iter().filter(|s| s.contains(p)).count();
            assert!(n <= 1, "{p:?} on {n} segments");
        }
        let segs = idx.segments();
        assert!((segs[1].a[0] - 30.0).abs() < EXACT && (segs[1].len_m - 40.0).abs() < EXACT);
        assert!((segs[1].heading_rad - 0.5 * PI).abs() < EXACT);
        assert_eq!(idx.lane_segments(0).len(), 2);
    }

    #[test]
    fn lane_lookups_follow_the_named_lane() {
        let mut l = lane("L_0", &[[0.0, 0.0], [30.0, 0.0], [30.0, 40.0]], 3.0);
        l.z_m = vec![Some(1.0), Some(4.0), None];
        let other = lane("M_0", &[[30.0, 40.0], [0.0, 40.0]], 3.0);
        let idx = LaneIndex::from_map(&map(vec![l, other]));
        // Nearest piece of the named lane, however far the point is from it.
        assert_eq!(idx.lane_heading_at(0, [10.0, 1.0]), Some(0.0));
        assert!((idx.lane_heading_at(0, [31.0, 20.0]).unwrap() - 0.5 * PI).abs() < EXACT);
        assert!((idx.lane_heading_at(1, [10.0, 1.0]).unwrap() - PI).abs() < EXACT);
        // Heights: interpolated on the first piece, the one end's on the second.
        assert!((idx.lane_height_at(0, [10.0, 0.5]).unwrap() - 2.0).abs() < EXACT);
        assert!((idx.lane_height_at(0, [31.0, 39.0]).unwrap() - 4.0).abs() < EXACT);
        assert_eq!(idx.lane_height_at(1, [10.0, 40.0]), None);
        assert_eq!(idx.lane_heading_at(7, [0.0, 0.0]), None, "no such lane");
    }

    #[test]
    fn non_vehicle_lanes_only_in_the_all_lanes_index() {
        let mut walk = lane(":J_w0_0", &[[0.0, 5.0], [10.0, 5.0]], 2.0);
        walk.function = EdgeFunction::WalkingArea;
        walk.allows_vehicles = false;
        let m = map(vec![lane("E_0", &[[0.0, 0.0], [10.0, 0.0]], 3.2), walk]);
        assert_eq!(id_at(&LaneIndex::from_map(&m), [5.0, 5.0]), None);
        assert_eq!(
            id_at(&LaneIndex::all_lanes(&m), [5.0, 5.0]),
            Some(":J_w0_0")
        );
        assert!(LaneIndex::from_map(&m).lane_segments(1).is_empty());
    }

    #[test]
    fn degenerate_input_gives_no_segment_and_no_panic() {
        let empty = LaneIndex::from_map(&RoadMap::default());
        let mut buf = vec![7];
        empty.segments_near([0.0, 0.0], 10.0, &mut buf);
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
        let idx = LaneIndex::from_map(&m);
        assert!(idx.segments().is_empty(), "no usable piece");
        idx.segments_near([f64::NAN, 0.0], 10.0, &mut buf);
        assert!(buf.is_empty());
        idx.segments_near([2.0, 0.0], f64::NAN, &mut buf);
        assert!(buf.is_empty());
        let ok = LaneIndex::from_map(&map(vec![lane(
            "A_0",
            &[[0.0, 0.0], [0.0, 0.0], [5.0, 0.0]],
            3.2,
        )]));
        assert_eq!(ok.segments().len(), 1);
        assert_eq!(id_at(&ok, [2.5, 0.0]), Some("A_0"));
        ok.segments_near([2.5, 0.0], f64::INFINITY, &mut buf);
        assert_eq!(buf, vec![0]);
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
                    h += rng.random_range(-1.5..1.5);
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
    fn radius_query_is_the_box_test_over_every_segment_in_id_order() {
        let mut rng = StdRng::seed_from_u64(7);
        let mut buf = Vec::new();
        for round in 0..4 {
            let idx = LaneIndex::from_map(&random_map(&mut rng, 80));
            for q in 0..1500 {
                let span = if q % 10 == 0 { 2000.0 } else { 400.0 };
                let p = [rng.random_range(-span..span), rng.random_range(-span..span)];
                let r = if q % 7 == 0 {
                    0.0
                } else {
                    rng.random_range(0.0..60.0)
                };
                idx.segments_near(p, r, &mut buf);
                let want: Vec<u32> = (idx.segments().iter())
                    .filter(|s| {
                        let b = s.bbox();
                        p[0] >= b[0] - r && p[0] <= b[2] + r && p[1] >= b[1] - r && p[1] <= b[3] + r
                    })
                    .map(|s| s.id)
                    .collect();
                assert_eq!(buf, want, "round {round} q {q}");
                // The grid's ring search gives the radius scan's distance exactly.
                let scan = (idx.segments().iter())
                    .map(|s| s.distance_m(p))
                    .fold(r, f64::min);
                assert_eq!(idx.distance_to_lanes_m(p, r), scan, "round {round} q {q}");
                let all = (idx.segments().iter())
                    .map(|s| s.distance_m(p))
                    .fold(1e4, f64::min);
                assert_eq!(idx.distance_to_lanes_m(p, 1e4), all, "round {round} q {q}");
                // Every segment whose lane area is within r is a candidate.
                for s in idx.segments() {
                    if s.distance_m(p) <= r || s.contains(p) {
                        assert!(buf.contains(&s.id), "round {round} q {q}: {} missing", s.id);
                    }
                }
            }
        }
    }

    /// Queries in neighbourhoods (the per-thread cache answers most of them) over two indexes
    /// in turn, one a clone, give exactly the box test over every segment, in id order.
    #[test]
    fn neighbourhood_queries_answer_as_the_tree_does() {
        let mut rng = StdRng::seed_from_u64(11);
        let a = LaneIndex::from_map(&random_map(&mut rng, 120));
        let b = LaneIndex::from_map(&random_map(&mut rng, 120));
        let c = a.clone();
        let mut buf = Vec::new();
        let centres: Vec<[f64; 2]> = (0..20)
            .map(|_| {
                [
                    rng.random_range(-300.0..300.0),
                    rng.random_range(-300.0..300.0),
                ]
            })
            .collect();
        for q in 0..20_000 {
            let idx = [&a, &b, &c][q % 3];
            let c0 = centres[(q / 3) % centres.len()];
            let p = [
                c0[0] + rng.random_range(-8.0..8.0),
                c0[1] + rng.random_range(-8.0..8.0),
            ];
            let r = rng.random_range(0.0..30.0);
            idx.segments_near(p, r, &mut buf);
            let want: Vec<u32> = (idx.segments().iter())
                .filter(|s| box_within(&s.bbox(), p, r))
                .map(|s| s.id)
                .collect();
            assert_eq!(buf, want, "q {q}");
        }
    }
}
