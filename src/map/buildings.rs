//! Buildings as vertical prisms (a footprint polygon in net coordinates and a flat roof), the
//! line-of-sight test of a satellite signal against them, the facade reflection that brings a
//! blocked signal in as NLOS, and the city-block model that makes buildings from a network
//! that has none.
//!
//! # Geometry
//! Heights are metres above the road surface, which is taken as flat under a vehicle's
//! surroundings; x, y are net coordinates (east, north; a projected network's grid
//! convergence, below a degree near its centre, is neglected). A satellite at elevation `el`
//! and azimuth `az` (clockwise from north) is in the direction
//! `u = (cos el sin az, cos el cos az, sin el)`; it is far enough to take the direction as the
//! same everywhere in a street.
//!
//! The direct ray from the antenna `A` is blocked when it enters a prism below its roof. As the
//! ray rises monotonically, it is blocked by a wall exactly when it crosses the wall's segment
//! (in plan) at a horizontal distance `r` with `A_z + r tan el < H` ([`BuildingIndex::blocked`]).
//!
//! # Facade reflection (image method)
//! A signal blocked on its direct path may arrive reflected by a facade that faces both the
//! antenna and the satellite: a vertical wall with outward normal `n` at distance
//! `d = n . (A - P)` in front of the antenna (`d > 0`), lit by the satellite (`u . n > 0`). The
//! reflected path is the direct path to the antenna's mirror image `A' = A - 2 d n`; it hits
//! the wall at `R = A' + (d / u.n) u`, which must lie on the wall below its roof, and both legs
//! (`A -> R` and `R -> satellite`) must be clear. Its extra length over the direct path is
//! `2 d (u . n) = 2 d cos(el) cos(az - az_n)` — positive, metres to tens of metres across a
//! street. Of the valid facades the shortest extra path is taken (the first reflection to
//! arrive; in a street canyon the facade across the street from the blocking one).
//!
//! # Spatial index
//! Every wall is listed in the cells of a uniform grid that its segment's box meets; a ray
//! visits the cells along its plan projection (Amanatides and Woo's traversal) up to where it
//! passes the highest roof, so a test costs what the street around the antenna holds.
use super::grid::Grid;
use super::{EdgeFunction, LaneIndex, RoadMap};
use rand::rngs::StdRng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// One building: its footprint (a simple polygon in net coordinates, either orientation, not
/// closed: the last point is not a copy of the first) and its height above the road (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Building {
    /// Footprint corners (m).
    pub outline: Vec<[f64; 2]>,
    /// Roof height above the road (m).
    pub height_m: f64,
}

/// What reaches an antenna from one satellite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LineOfSight {
    /// The direct path is clear.
    Clear,
    /// The direct path is blocked; a facade reflection arrives, `extra_delay_m` longer.
    Reflected {
        /// Extra path length of the reflection over the direct path (m, > 0).
        extra_delay_m: f64,
    },
    /// The direct path is blocked and no single facade reflection arrives.
    Blocked,
}

/// One wall of a building: a vertical rectangle over the segment `a -> b`.
#[derive(Debug, Clone, Copy)]
struct Wall {
    a: [f64; 2],
    b: [f64; 2],
    /// Outward unit normal (away from the building's inside).
    n: [f64; 2],
    height_m: f64,
}

/// Side of a grid cell (m), raised so that the grid has at most [`MAX_CELLS`] cells.
const CELL_M: f64 = 10.0;
/// Upper bound on the number of cells.
const MAX_CELLS: usize = 1 << 22;
/// Shortest wall kept (m): shorter edges (repeated points) carry no facade.
const MIN_WALL_M: f64 = 1e-3;
/// Distances below this (m) are the ray's own start (a reflection point on its wall's
/// neighbour at a corner).
const EPS_M: f64 = 1e-6;

/// The buildings of a city, indexed for line-of-sight tests (see the module documentation).
#[derive(Debug, Clone)]
pub struct BuildingIndex {
    walls: Vec<Wall>,
    buildings: usize,
    max_height_m: f64,
    /// The walls' plan boxes in cells ([`Grid`]), by wall id.
    grid: Grid,
}

/// Twice the signed area of a polygon (positive counter-clockwise).
fn signed_area2(p: &[[f64; 2]]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

impl BuildingIndex {
    /// Indexes `buildings`. Buildings with fewer than three distinct corners, no area or a
    /// height that is not a positive number are left out (they block nothing).
    pub fn new(buildings: &[Building]) -> BuildingIndex {
        let mut walls = Vec::new();
        let mut kept = 0usize;
        for b in buildings {
            let o = &b.outline;
            let area2 = signed_area2(o);
            if o.len() < 3 || area2.abs() <= 1e-9 || b.height_m.is_nan() || b.height_m <= 0.0 {
                continue;
            }
            if !(b.height_m.is_finite() && o.iter().all(|p| p[0].is_finite() && p[1].is_finite())) {
                continue;
            }
            kept += 1;
            let ccw = area2 > 0.0;
            for i in 0..o.len() {
                let (a, c) = (o[i], o[(i + 1) % o.len()]);
                let (dx, dy) = (c[0] - a[0], c[1] - a[1]);
                let len = dx.hypot(dy);
                if len < MIN_WALL_M {
                    continue;
                }
                // Counter-clockwise: the inside is on the left, the outward normal on the right.
                let s = if ccw { 1.0 } else { -1.0 };
                walls.push(Wall {
                    a,
                    b: c,
                    n: [s * dy / len, -s * dx / len],
                    height_m: b.height_m,
                });
            }
        }
        let boxes: Vec<[f64; 4]> = walls
            .iter()
            .map(|w| {
                [
                    w.a[0].min(w.b[0]),
                    w.a[1].min(w.b[1]),
                    w.a[0].max(w.b[0]),
                    w.a[1].max(w.b[1]),
                ]
            })
            .collect();
        let grid = Grid::with_cells(&boxes, CELL_M, MAX_CELLS);
        let max_height_m = walls.iter().map(|w| w.height_m).fold(0.0, f64::max);
        BuildingIndex {
            walls,
            buildings: kept,
            max_height_m,
            grid,
        }
    }

    /// Number of buildings indexed.
    pub fn len(&self) -> usize {
        self.buildings
    }

    /// Whether no building is indexed.
    pub fn is_empty(&self) -> bool {
        self.buildings == 0
    }

    /// Number of walls (facades) indexed.
    pub fn wall_count(&self) -> usize {
        self.walls.len()
    }

    fn cell(&self, c: usize) -> &[u32] {
        self.grid.cell_at(c)
    }

    /// Calls `f` with each cell the plan segment `p -> p + len d` (d a unit vector) visits, in
    /// order, until `f` returns true; returns whether it did.
    fn walk_cells(
        &self,
        p: [f64; 2],
        d: [f64; 2],
        len: f64,
        mut f: impl FnMut(usize) -> bool,
    ) -> bool {
        if self.walls.is_empty() || len.is_nan() || len <= 0.0 {
            return false;
        }
        // Clip the segment to the grid's box (Liang-Barsky), parameter t in metres along d.
        let lo = self.grid.origin;
        let hi = [
            lo[0] + self.grid.nx as f64 * self.grid.cell_m,
            lo[1] + self.grid.ny as f64 * self.grid.cell_m,
        ];
        let (mut t0, mut t1) = (0.0f64, len);
        for k in 0..2 {
            if d[k].abs() < 1e-15 {
                if p[k] < lo[k] || p[k] > hi[k] {
                    return false;
                }
            } else {
                let (a, b) = ((lo[k] - p[k]) / d[k], (hi[k] - p[k]) / d[k]);
                let (a, b) = if a < b { (a, b) } else { (b, a) };
                t0 = t0.max(a);
                t1 = t1.min(b);
            }
        }
        if t0 > t1 {
            return false;
        }
        let c = self.grid.cell_m;
        let q = [p[0] + t0 * d[0] - lo[0], p[1] + t0 * d[1] - lo[1]];
        let clampi = |v: f64, n: usize| ((v / c).floor().max(0.0) as usize).min(n - 1) as i64;
        let (mut ix, mut iy) = (clampi(q[0], self.grid.nx), clampi(q[1], self.grid.ny));
        let step = |dk: f64| if dk > 0.0 { 1i64 } else { -1 };
        let (sx, sy) = (step(d[0]), step(d[1]));
        let next = |i: i64, s: i64, qk: f64, dk: f64| {
            if dk.abs() < 1e-15 {
                f64::INFINITY
            } else {
                let edge = (i + i64::from(s > 0)) as f64 * c;
                t0 + (edge - qk) / dk
            }
        };
        let (mut tx, mut ty) = (next(ix, sx, q[0], d[0]), next(iy, sy, q[1], d[1]));
        let (dtx, dty) = (c / d[0].abs(), c / d[1].abs());
        loop {
            if f(iy as usize * self.grid.nx + ix as usize) {
                return true;
            }
            if tx < ty {
                if tx > t1 {
                    return false;
                }
                ix += sx;
                tx += dtx;
            } else {
                if ty > t1 {
                    return false;
                }
                iy += sy;
                ty += dty;
            }
            if ix < 0 || iy < 0 || ix >= self.grid.nx as i64 || iy >= self.grid.ny as i64 {
                return false;
            }
        }
    }

    /// Whether the ray from `o` (x, y, height above the road) rising at `tan_el` along the plan
    /// direction `d` (unit) is blocked by a wall within the horizontal distance `max_m`;
    /// `skip` is a wall the ray starts on.
    fn ray_blocked(
        &self,
        o: [f64; 3],
        d: [f64; 2],
        tan_el: f64,
        max_m: f64,
        skip: Option<u32>,
    ) -> bool {
        if o[2] >= self.max_height_m {
            return false;
        }
        let reach = if tan_el > 0.0 {
            (self.max_height_m - o[2]) / tan_el
        } else {
            f64::INFINITY
        };
        // The grid clips the ray; an unbounded one is cut at a length beyond any network.
        let len = max_m.min(reach).min(1e9);
        if len.is_nan() || len <= 0.0 {
            return false;
        }
        self.walk_cells([o[0], o[1]], d, len, |c| {
            self.cell(c).iter().any(|&id| {
                if Some(id) == skip {
                    return false;
                }
                let w = &self.walls[id as usize];
                // o + r d = a + t (b - a): solve for r, t.
                let e = [w.b[0] - w.a[0], w.b[1] - w.a[1]];
                let den = d[0] * e[1] - d[1] * e[0];
                if den.abs() < 1e-12 {
                    return false;
                }
                let g = [w.a[0] - o[0], w.a[1] - o[1]];
                let r = (g[0] * e[1] - g[1] * e[0]) / den;
                let t = (g[0] * d[1] - g[1] * d[0]) / den;
                r > EPS_M && r <= len && (0.0..=1.0).contains(&t) && o[2] + r * tan_el < w.height_m
            })
        })
    }

    /// Whether the direct path from the antenna at `antenna` (x, y, height above the road, m)
    /// to a satellite at elevation `el_rad`, azimuth `az_rad` is blocked.
    pub fn blocked(&self, antenna: [f64; 3], el_rad: f64, az_rad: f64) -> bool {
        let (s, c) = az_rad.sin_cos();
        self.ray_blocked(antenna, [s, c], el_rad.tan(), f64::INFINITY, None)
    }

    /// What reaches the antenna at `antenna` (x, y, height above the road, m) from a satellite
    /// at elevation `el_rad` (> 0), azimuth `az_rad`: the direct signal, else the shortest
    /// facade reflection off a wall within `max_reflection_m` (plan distance from the antenna
    /// to the wall's plane; 0 allows none), else nothing.
    pub fn line_of_sight(
        &self,
        antenna: [f64; 3],
        el_rad: f64,
        az_rad: f64,
        max_reflection_m: f64,
    ) -> LineOfSight {
        let (s, c) = az_rad.sin_cos();
        let d = [s, c];
        let tan_el = el_rad.tan();
        if !self.ray_blocked(antenna, d, tan_el, f64::INFINITY, None) {
            return LineOfSight::Clear;
        }
        if max_reflection_m.is_nan() || max_reflection_m <= 0.0 {
            return LineOfSight::Blocked;
        }
        let (sin_el, cos_el) = el_rad.sin_cos();
        let u = [cos_el * s, cos_el * c, sin_el];
        let o = antenna;
        // Walls listed in the cells within max_reflection_m of the antenna.
        let cell = |v: f64, lo: f64, n: usize| {
            (((v - lo) / self.grid.cell_m)
                .floor()
                .clamp(0.0, (n - 1) as f64)) as usize
        };
        let (x0, x1) = (
            cell(o[0] - max_reflection_m, self.grid.origin[0], self.grid.nx),
            cell(o[0] + max_reflection_m, self.grid.origin[0], self.grid.nx),
        );
        let (y0, y1) = (
            cell(o[1] - max_reflection_m, self.grid.origin[1], self.grid.ny),
            cell(o[1] + max_reflection_m, self.grid.origin[1], self.grid.ny),
        );
        let mut cand: Vec<u32> = Vec::new();
        for iy in y0..=y1 {
            for ix in x0..=x1 {
                cand.extend_from_slice(self.cell(iy * self.grid.nx + ix));
            }
        }
        cand.sort_unstable();
        cand.dedup();
        let mut best: Option<f64> = None;
        for id in cand {
            let w = &self.walls[id as usize];
            let dist = w.n[0] * (o[0] - w.a[0]) + w.n[1] * (o[1] - w.a[1]);
            let un = u[0] * w.n[0] + u[1] * w.n[1];
            if !(dist > EPS_M && dist <= max_reflection_m && un > 1e-9) {
                continue;
            }
            let delay = 2.0 * dist * un;
            if best.is_some_and(|b| b <= delay) {
                continue;
            }
            // Reflection point R = A - 2 d n + (d / u.n) u.
            let k = dist / un;
            let r = [
                o[0] - 2.0 * dist * w.n[0] + k * u[0],
                o[1] - 2.0 * dist * w.n[1] + k * u[1],
                o[2] + k * u[2],
            ];
            if r[2] >= w.height_m {
                continue;
            }
            let e = [w.b[0] - w.a[0], w.b[1] - w.a[1]];
            let t = ((r[0] - w.a[0]) * e[0] + (r[1] - w.a[1]) * e[1]) / (e[0] * e[0] + e[1] * e[1]);
            if !(0.0..=1.0).contains(&t) {
                continue;
            }
            // Leg A -> R: the mirrored plan direction, horizontal length k cos(el).
            let dn = d[0] * w.n[0] + d[1] * w.n[1];
            let dm = [d[0] - 2.0 * dn * w.n[0], d[1] - 2.0 * dn * w.n[1]];
            if self.ray_blocked(o, dm, tan_el, k * cos_el - EPS_M, Some(id)) {
                continue;
            }
            if self.ray_blocked(r, d, tan_el, f64::INFINITY, Some(id)) {
                continue;
            }
            best = Some(delay);
        }
        match best {
            Some(extra_delay_m) => LineOfSight::Reflected { extra_delay_m },
            None => LineOfSight::Blocked,
        }
    }
}

/// The city-block model: buildings generated along a network's roads when no building file is
/// given. Along both sides of every lane of a normal edge, rectangular buildings of
/// `length_m` along the road and `depth_m` deep, `gap_m` apart, stand with their front
/// `setback_m` beyond the lane's edge; a building is kept only where every point of its
/// outline stays at least half the setback from every lane of the network (so none stands on
/// another lane: the inner side of multi-lane and two-way roads, junctions, whose lanes leave
/// the gaps, sharp bends) and it does not overlap a building kept before. Each building has
/// `levels` storeys of `storey_m`, levels drawn uniformly from `min_levels..=max_levels` with
/// the model's seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BlockModel {
    /// Distance from a lane's edge to the building front (m): the sidewalk. Default 4 m.
    pub setback_m: f64,
    /// Building length along the road (m). Default 20 m.
    pub length_m: f64,
    /// Gap between neighbouring buildings along the road (m). Default 4 m.
    pub gap_m: f64,
    /// Building depth away from the road (m). Default 15 m.
    pub depth_m: f64,
    /// Storey height (m). Default 3 m.
    pub storey_m: f64,
    /// Fewest storeys. Default 3.
    pub min_levels: u32,
    /// Most storeys. Default 8 (heights 9-24 m: a European inner city's streets).
    pub max_levels: u32,
}

impl Default for BlockModel {
    fn default() -> Self {
        BlockModel {
            setback_m: 4.0,
            length_m: 20.0,
            gap_m: 4.0,
            depth_m: 15.0,
            storey_m: 3.0,
            min_levels: 3,
            max_levels: 8,
        }
    }
}

impl BlockModel {
    /// Checks that every number is usable; returns what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        for (v, what) in [
            (self.setback_m, "setback_m"),
            (self.length_m, "length_m"),
            (self.depth_m, "depth_m"),
            (self.storey_m, "storey_m"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{what} must be a positive number, got {v}"));
            }
        }
        if !(self.gap_m.is_finite() && self.gap_m >= 0.0) {
            return Err(format!(
                "gap_m must be a non-negative number, got {}",
                self.gap_m
            ));
        }
        if self.min_levels == 0 || self.min_levels > self.max_levels {
            return Err(format!(
                "levels must satisfy 1 <= min_levels <= max_levels, got {}..={}",
                self.min_levels, self.max_levels
            ));
        }
        Ok(())
    }

    /// The buildings of this model along `map`'s roads, heights drawn from `rng`
    /// (deterministic: same map, model and random stream give the same buildings).
    pub fn generate(&self, map: &RoadMap, rng: &mut StdRng) -> Vec<Building> {
        let lanes = LaneIndex::all_lanes(map);
        let clearance = self.setback_m / 2.0;
        let mut kept: Vec<Building> = Vec::new();
        // Boxes of kept buildings in a coarse hash grid for the overlap test.
        let cell = (self.length_m + self.depth_m).max(10.0);
        let mut near: std::collections::HashMap<(i64, i64), Vec<usize>> = Default::default();
        let key = |p: [f64; 2]| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
        for lane in map
            .lanes
            .iter()
            .filter(|l| l.function == EdgeFunction::Normal)
        {
            let shape = &lane.shape;
            if shape.len() < 2 {
                continue;
            }
            let front = lane.width_m / 2.0 + self.setback_m;
            // Arc length at each shape point.
            let mut arc = vec![0.0];
            for w in shape.windows(2) {
                let l = arc.last().unwrap() + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
                arc.push(l);
            }
            let total = *arc.last().unwrap();
            // Point and unit tangent at arc length s.
            let at = |s: f64| {
                let i = arc.partition_point(|&a| a <= s).clamp(1, shape.len() - 1);
                let (a, b) = (shape[i - 1], shape[i]);
                let seg = arc[i] - arc[i - 1];
                let f = if seg > 0.0 {
                    (s - arc[i - 1]) / seg
                } else {
                    0.0
                };
                let t = if seg > 0.0 {
                    [(b[0] - a[0]) / seg, (b[1] - a[1]) / seg]
                } else {
                    [1.0, 0.0]
                };
                ([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])], t)
            };
            let mut s = self.gap_m / 2.0;
            while s + self.length_m <= total {
                let (p0, t0) = at(s);
                let (p1, t1) = at(s + self.length_m);
                for side in [1.0, -1.0] {
                    // Left normal of the tangent (-ty, tx); the right side is its opposite.
                    let n0 = [-side * t0[1], side * t0[0]];
                    let n1 = [-side * t1[1], side * t1[0]];
                    let off = |p: [f64; 2], n: [f64; 2], k: f64| [p[0] + k * n[0], p[1] + k * n[1]];
                    let outline = vec![
                        off(p0, n0, front),
                        off(p1, n1, front),
                        off(p1, n1, front + self.depth_m),
                        off(p0, n0, front + self.depth_m),
                    ];
                    if signed_area2(&outline).abs() < 1e-6
                        || !self.clear_of_lanes(&outline, &lanes, clearance)
                    {
                        continue;
                    }
                    let (mut lo, mut hi) = (key(outline[0]), key(outline[0]));
                    for p in &outline {
                        let k = key(*p);
                        lo = (lo.0.min(k.0), lo.1.min(k.1));
                        hi = (hi.0.max(k.0), hi.1.max(k.1));
                    }
                    let mut overlaps = false;
                    'scan: for gx in lo.0 - 1..=hi.0 + 1 {
                        for gy in lo.1 - 1..=hi.1 + 1 {
                            for &j in near.get(&(gx, gy)).map(Vec::as_slice).unwrap_or(&[]) {
                                if polygons_overlap(&outline, &kept[j].outline) {
                                    overlaps = true;
                                    break 'scan;
                                }
                            }
                        }
                    }
                    if overlaps {
                        continue;
                    }
                    let levels = rng.random_range(self.min_levels..=self.max_levels);
                    for gx in lo.0..=hi.0 {
                        for gy in lo.1..=hi.1 {
                            near.entry((gx, gy)).or_default().push(kept.len());
                        }
                    }
                    kept.push(Building {
                        outline,
                        height_m: levels as f64 * self.storey_m,
                    });
                }
                s += self.length_m + self.gap_m;
            }
        }
        kept
    }

    /// Whether every point of `outline`'s boundary (sampled at most 0.5 m apart) and its
    /// centre lie at least `clearance_m` from every lane's area.
    fn clear_of_lanes(&self, outline: &[[f64; 2]], lanes: &LaneIndex, clearance_m: f64) -> bool {
        let far = |p: [f64; 2]| lanes.distance_to_lanes_m(p, clearance_m) >= clearance_m;
        let n = outline.len();
        let mut c = [0.0, 0.0];
        for i in 0..n {
            let (a, b) = (outline[i], outline[(i + 1) % n]);
            c = [c[0] + a[0] / n as f64, c[1] + a[1] / n as f64];
            let steps = ((a[0] - b[0]).hypot(a[1] - b[1]) / 0.5).ceil().max(1.0) as usize;
            for k in 0..steps {
                let f = k as f64 / steps as f64;
                if !far([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]) {
                    return false;
                }
            }
        }
        far(c)
    }
}

/// How a building's height is told from a polygon file's parameters (SUMO `<param>`s as
/// `polyconvert --all-attributes` copies them from OSM): the `height` tag (metres), else the
/// `building:levels` tag times `storey_m`, else `default_height_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PolygonHeights {
    /// Storey height (m) for `building:levels`. Default 3 m.
    pub storey_m: f64,
    /// Height of a building without either tag (m). Default 12 m (four storeys; most OSM
    /// buildings carry neither tag).
    pub default_height_m: f64,
}

impl Default for PolygonHeights {
    fn default() -> Self {
        PolygonHeights {
            storey_m: 3.0,
            default_height_m: 12.0,
        }
    }
}

impl PolygonHeights {
    /// Checks that every number is usable; returns what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        for (v, what) in [
            (self.storey_m, "storey_m"),
            (self.default_height_m, "default_height_m"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{what} must be a positive number, got {v}"));
            }
        }
        Ok(())
    }

    /// The height (m) from the `height` and `building:levels` values, if any.
    pub fn height_m(&self, height: Option<f64>, levels: Option<f64>) -> f64 {
        match (height, levels) {
            (Some(h), _) => h,
            (None, Some(l)) => l * self.storey_m,
            (None, None) => self.default_height_m,
        }
    }
}

/// Whether point `p` lies inside the polygon `poly` (even-odd rule).
fn inside(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
        {
            inside = !inside;
        }
    }
    inside
}

/// Distance from `p` to the segment `a -> b`.
fn point_segment_m(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let e = [b[0] - a[0], b[1] - a[1]];
    let l2 = e[0] * e[0] + e[1] * e[1];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * e[0]).hypot(p[1] - a[1] - t * e[1])
}

/// Whether the plan segments `p1 -> p2` and `q1 -> q2` cross or come within 1 um.
fn segments_cross(p1: [f64; 2], p2: [f64; 2], q1: [f64; 2], q2: [f64; 2]) -> bool {
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let (d1, d2) = (orient(q1, q2, p1), orient(q1, q2, p2));
    let (d3, d4) = (orient(p1, p2, q1), orient(p1, p2, q2));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    let gap = point_segment_m(p1, q1, q2)
        .min(point_segment_m(p2, q1, q2))
        .min(point_segment_m(q1, p1, p2))
        .min(point_segment_m(q2, p1, p2));
    gap < 1e-6
}

/// Whether two simple polygons overlap (share a point).
fn polygons_overlap(a: &[[f64; 2]], b: &[[f64; 2]]) -> bool {
    let (na, nb) = (a.len(), b.len());
    for i in 0..na {
        for j in 0..nb {
            if segments_cross(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb]) {
                return true;
            }
        }
    }
    inside(a[0], b) || inside(b[0], a)
}

#[cfg(test)]
pub(crate) mod tests;
