//! Lane map queries on the grid scenario (maps/grid.net.xml): ns per query for each query type
//! of `coopnav::map::LaneIndex`, point queries at three grid cell sizes, beside an R-tree
//! (rstar 0.14) over the same segments doing the same work (`rstar/...`).
//!
//! Query points imitate a filter's particles: a random point of a random vehicle lane, moved
//! sideways by a Gaussian of 2 m (so some fall between or beside lanes), fixed seed.
//!
//!     cargo bench --bench lane_query
use coopnav::map::{EdgeFunction, Lane, LaneIndex, LaneIndexParams, LaneSegment, RoadMap};
use criterion::{criterion_group, criterion_main, Criterion};
use quick_xml::events::Event;
use rand::{rngs::StdRng, RngExt, SeedableRng};
use rand_distr::{Distribution, Normal};
use rstar::primitives::{GeomWithData, Line, Rectangle};
use rstar::{RTree, AABB};
use std::hint::black_box;
use std::path::Path;

/// Reads the lanes of a `.net.xml` with just what the index needs. Stand-in until
/// `coopnav::sumo::read_net` is merged; then `load_map` becomes `read_net(path).unwrap()`.
fn load_map(path: &Path) -> RoadMap {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut lanes = Vec::new();
    let mut edge = (String::new(), EdgeFunction::Normal);
    loop {
        match reader.read_event().expect("well-formed net") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |k: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == k)
                        .map(|a| a.value.to_string())
                };
                match e.name().as_ref() {
                    "edge" => {
                        let function = match attr("function").as_deref() {
                            Some("internal") => EdgeFunction::Internal,
                            Some("crossing") => EdgeFunction::Crossing,
                            Some("walkingarea") => EdgeFunction::WalkingArea,
                            _ => EdgeFunction::Normal,
                        };
                        edge = (attr("id").unwrap_or_default(), function);
                    }
                    "lane" => {
                        let num = |k: &str, default: f64| {
                            attr(k).map_or(default, |v| v.parse().expect("number"))
                        };
                        let shape = attr("shape")
                            .unwrap_or_default()
                            .split_whitespace()
                            .map(|p| {
                                let mut c = p.split(',').map(|v| v.parse::<f64>().expect("coord"));
                                [c.next().unwrap(), c.next().unwrap()]
                            })
                            .collect();
                        let vehicles =
                            matches!(edge.1, EdgeFunction::Normal | EdgeFunction::Internal)
                                && attr("allow").is_none_or(|a| a.contains("passenger"))
                                && attr("disallow").is_none_or(|d| !d.contains("passenger"));
                        lanes.push(Lane {
                            id: attr("id").unwrap_or_default(),
                            edge_id: edge.0.clone(),
                            function: edge.1,
                            index: num("index", 0.0) as u32,
                            width_m: num("width", 3.2),
                            speed_mps: num("speed", 13.89),
                            length_m: num("length", 0.0),
                            shape,
                            z_m: vec![],
                            allows_vehicles: vehicles,
                        });
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    RoadMap {
        lanes,
        ..Default::default()
    }
}

/// Query points: (x, y, heading of the lane they were drawn from + N(0, 0.1 rad)).
fn particles(index: &LaneIndex, n: usize) -> Vec<(f64, f64, f64)> {
    let mut rng = StdRng::seed_from_u64(2026);
    let side = Normal::new(0.0, 2.0).unwrap();
    let turn = Normal::new(0.0, 0.1).unwrap();
    let segs = index.segments();
    (0..n)
        .map(|_| {
            let s = &segs[rng.random_range(0..segs.len())];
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
    let map = load_map(&path);
    let index = LaneIndex::new(&map);
    let pts = particles(&index, 4096);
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
    // Radius queries go to the index's R-tree (the cell size does not matter).
    let mut i = 0;
    let mut buf: Vec<LaneSegment> = Vec::new();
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
