//! Lane map queries on the grid scenario (maps/grid.net.xml): ns per query for each query type
//! of `coopnav::map::LaneIndex`, point queries at three grid cell sizes, beside an R-tree
//! (rstar 0.14) over the same segments doing the same work (`rstar/...`).
//!
//! Query points imitate a filter's particles: a random point along the vehicle lanes, moved
//! sideways by a Gaussian of 2 m (so some fall between or beside lanes), fixed seed; the
//! `junctions/` cases use points of which most lie in junctions (see `particles`).
//!
//!     cargo bench --bench lane_query
use coopnav::map::{LaneIndex, LaneIndexParams, LaneSegment};
use criterion::{criterion_group, criterion_main, Criterion};
use rand::{rngs::StdRng, RngExt, SeedableRng};
use rand_distr::{Distribution, Normal};
use rstar::primitives::{GeomWithData, Line, Rectangle};
use rstar::{RTree, AABB};
use std::hint::black_box;
use std::path::Path;

/// Query points: (x, y, heading of the lane they were drawn from + N(0, 0.1 rad)), at a
/// uniform random distance along all lanes (`by_length`, like vehicles spread over the road)
/// or on a uniformly chosen segment (`!by_length`: junction-heavy, since the many short
/// internal-lane segments of the junctions are most of the segments).
fn particles(index: &LaneIndex, n: usize, by_length: bool) -> Vec<(f64, f64, f64)> {
    let mut rng = StdRng::seed_from_u64(2026);
    let side = Normal::new(0.0, 2.0).unwrap();
    let turn = Normal::new(0.0, 0.1).unwrap();
    let segs = index.segments();
    let cum: Vec<f64> = segs
        .iter()
        .scan(0.0, |acc, s| {
            *acc += s.length_m;
            Some(*acc)
        })
        .collect();
    let total = *cum.last().unwrap();
    (0..n)
        .map(|_| {
            let k = if by_length {
                let u = rng.random_range(0.0..total);
                cum.partition_point(|&c| c <= u).min(segs.len() - 1)
            } else {
                rng.random_range(0..segs.len())
            };
            let s = &segs[k];
            let t = rng.random_range(0.0..s.length_m);
            let d: f64 = side.sample(&mut rng);
            let x = s.a[0] + t * s.dir[0] - d * s.dir[1];
            let y = s.a[1] + t * s.dir[1] + d * s.dir[0];
            (x, y, s.heading_rad + turn.sample(&mut rng))
        })
        .collect()
}

type SegBox = GeomWithData<Rectangle<[f64; 2]>, u32>;
type SegLine = GeomWithData<Line<[f64; 2]>, u32>;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/grid.net.xml");
    let map = coopnav::sumo::read_net(&path).expect("maps/grid.net.xml");
    let index = LaneIndex::new(&map);
    let pts = particles(&index, 4096, true);
    let junction_pts = particles(&index, 4096, false);
    let mut g = c.benchmark_group("lane_query/grid");
    eprintln!(
        "grid map: {} lanes, {} indexed segments, cell {} m",
        map.lanes.len(),
        index.segments().len(),
        index.cell_size_m()
    );

    g.bench_function("build_index", |b| {
        b.iter(|| LaneIndex::new(black_box(&map)))
    });

    for cell_m in [4.0, 8.0, 16.0] {
        let idx = LaneIndex::with_params(&map, LaneIndexParams::default().cell_size_m(cell_m));
        let mut i = 0;
        let mut next = || {
            i = (i + 1) % pts.len();
            pts[i]
        };
        let mut lanes = Vec::new();
        g.bench_function(format!("lanes_containing_into/cell{cell_m}"), |b| {
            b.iter(|| {
                let (x, y, _) = next();
                idx.lanes_containing_into(x, y, &mut lanes);
                black_box(lanes.len())
            })
        });
        g.bench_function(format!("nearest_lane/cell{cell_m}"), |b| {
            b.iter(|| {
                let (x, y, _) = next();
                black_box(idx.nearest_lane(x, y))
            })
        });
        g.bench_function(format!("nearest_lane_with_heading/cell{cell_m}"), |b| {
            b.iter(|| {
                let (x, y, h) = next();
                black_box(idx.nearest_lane_with_heading(x, y, h, 0.5))
            })
        });
        g.bench_function(format!("lane_at/cell{cell_m}"), |b| {
            b.iter(|| {
                let (x, y, _) = next();
                black_box(idx.lane_at(x, y))
            })
        });
    }
    // The default index on the junction-heavy points.
    let mut i = 0;
    let mut lanes = Vec::new();
    g.bench_function("junctions/lanes_containing_into", |b| {
        b.iter(|| {
            i = (i + 1) % junction_pts.len();
            let (x, y, _) = junction_pts[i];
            index.lanes_containing_into(x, y, &mut lanes);
            black_box(lanes.len())
        })
    });
    g.bench_function("junctions/nearest_lane_with_heading", |b| {
        b.iter(|| {
            i = (i + 1) % junction_pts.len();
            let (x, y, h) = junction_pts[i];
            black_box(index.nearest_lane_with_heading(x, y, h, 0.5))
        })
    });
    let mut buf: Vec<LaneSegment> = Vec::new();
    g.bench_function("junctions/segments_near_r5", |b| {
        b.iter(|| {
            i = (i + 1) % junction_pts.len();
            let (x, y, _) = junction_pts[i];
            index.segments_near(x, y, 5.0, &mut buf);
            black_box(buf.len())
        })
    });
    // Radius queries go to the index's R-tree (the cell size does not matter).
    for radius in [5.0, 15.0] {
        g.bench_function(format!("segments_near_r{radius}"), |b| {
            b.iter(|| {
                i = (i + 1) % pts.len();
                let (x, y, _) = pts[i];
                index.segments_near(x, y, radius, &mut buf);
                black_box(buf.len())
            })
        });
    }

    // The same work with an R-tree over the same segments.
    let segs = index.segments();
    let boxes: Vec<SegBox> = segs
        .iter()
        .map(|s| {
            let hw = 0.5 * s.width_m;
            let lo = [s.a[0].min(s.b[0]) - hw, s.a[1].min(s.b[1]) - hw];
            let hi = [s.a[0].max(s.b[0]) + hw, s.a[1].max(s.b[1]) + hw];
            GeomWithData::new(Rectangle::from_corners(lo, hi), s.id)
        })
        .collect();
    let lines: Vec<SegLine> = segs
        .iter()
        .map(|s| GeomWithData::new(Line::new(s.a, s.b), s.id))
        .collect();
    let box_tree = RTree::bulk_load(boxes.clone());
    let line_tree = RTree::bulk_load(lines.clone());
    let mut i = 0;
    let mut next = || {
        i = (i + 1) % pts.len();
        pts[i]
    };
    g.bench_function("rstar/build_box_tree", |b| {
        b.iter(|| RTree::bulk_load(black_box(boxes.clone())))
    });
    let mut lanes = Vec::new();
    g.bench_function("rstar/lanes_containing", |b| {
        b.iter(|| {
            let (x, y, _) = next();
            lanes.clear();
            for hit in box_tree.locate_all_at_point([x, y]) {
                let s = &segs[hit.data as usize];
                if s.contains(x, y) {
                    lanes.push(s.lane as usize);
                }
            }
            lanes.sort_unstable();
            lanes.dedup();
            black_box(lanes.len())
        })
    });
    g.bench_function("rstar/nearest_lane", |b| {
        b.iter(|| {
            let (x, y, _) = next();
            let hit = line_tree.nearest_neighbor([x, y]).unwrap();
            black_box(segs[hit.data as usize].project(x, y))
        })
    });
    let mut near: Vec<LaneSegment> = Vec::new();
    for radius in [5.0, 15.0] {
        g.bench_function(format!("rstar/segments_near_r{radius}"), |b| {
            b.iter(|| {
                let (x, y, _) = next();
                near.clear();
                let env = AABB::from_corners([x - radius, y - radius], [x + radius, y + radius]);
                for hit in box_tree.locate_in_envelope_intersecting(env) {
                    let s = &segs[hit.data as usize];
                    if s.project(x, y).distance_m <= radius + 0.5 * s.width_m {
                        near.push(*s);
                    }
                }
                black_box(near.len())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
