//! Lane map queries, ns per query: on the grid scenario (maps/grid.net.xml) the index's radius
//! query at four radii, `lane_at` without and with the direction filter and the exact on-lane
//! probability of a particle-sized Gaussian; and the same queries near the intersection
//! (maps/intersection.net.xml) with 100 to 50,000 plain lanes added 20 km away, which a query
//! near the vehicles should not feel (`lane_query/far/...`).
//!
//! Query points imitate a filter's particles: a random point along the vehicle lanes, moved
//! sideways by a Gaussian of 2 m (so some fall between or beside lanes), fixed seed.
//!
//!     cargo bench --bench lane_query
use coopnav::map::prob::{lane_at, on_lane_probability_exact, DirectionFilter, Gaussian2};
use coopnav::map::LaneIndex;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rand::{rngs::StdRng, RngExt, SeedableRng};
use rand_distr::{Distribution, Normal};
use std::hint::black_box;
use std::path::Path;

/// Query points: (x, y, unit heading of the lane they were drawn from), at a uniform random
/// distance along all lanes.
fn particles(index: &LaneIndex, n: usize) -> Vec<([f64; 2], [f64; 2])> {
    let mut rng = StdRng::seed_from_u64(2026);
    let side = Normal::new(0.0, 2.0).unwrap();
    let segs = index.segments();
    let cum: Vec<f64> = segs
        .iter()
        .scan(0.0, |acc, s| {
            *acc += s.len_m;
            Some(*acc)
        })
        .collect();
    let total = *cum.last().unwrap();
    (0..n)
        .map(|_| {
            let u = rng.random_range(0.0..total);
            let s = &segs[cum.partition_point(|&c| c <= u).min(segs.len() - 1)];
            let t = rng.random_range(0.0..s.len_m);
            let d: f64 = side.sample(&mut rng);
            (
                [
                    s.a[0] + t * s.u[0] - d * s.u[1],
                    s.a[1] + t * s.u[1] + d * s.u[0],
                ],
                s.u,
            )
        })
        .collect()
}

/// The queries on one index, points cycled.
fn queries(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    idx: &LaneIndex,
    pts: &[([f64; 2], [f64; 2])],
    label: &str,
) {
    let mut buf = Vec::new();
    for radius in [0.0, 5.0, 20.0, 100.0] {
        g.bench_function(
            BenchmarkId::new(format!("segments_near_r{radius}"), label),
            |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % pts.len();
                    idx.segments_near(black_box(pts[i].0), radius, &mut buf);
                    buf.len()
                })
            },
        );
    }
    g.bench_function(BenchmarkId::new("lane_at", label), |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % pts.len();
            lane_at(idx, black_box(pts[i].0), None, &mut buf).map(|s| s.id)
        })
    });
    g.bench_function(BenchmarkId::new("lane_at_direction", label), |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % pts.len();
            let dir = DirectionFilter {
                heading: pts[i].1,
                min_cos: 0.5,
            };
            lane_at(idx, black_box(pts[i].0), Some(&dir), &mut buf).map(|s| s.id)
        })
    });
    g.bench_function(BenchmarkId::new("on_lane_probability_exact", label), |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % pts.len();
            let g = Gaussian2 {
                mean: pts[i].0,
                cov: [[2.0, 0.3], [0.3, 1.0]],
            };
            on_lane_probability_exact(idx, black_box(&g), None, &mut buf)
        })
    });
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let grid = coopnav::sumo::read_net(&root.join("maps/grid.net.xml")).expect("grid net");
    let index = LaneIndex::from_map(&grid);
    let pts = particles(&index, 4096);
    eprintln!(
        "grid map: {} lanes, {} indexed segments",
        grid.lanes.len(),
        index.segments().len()
    );
    let mut g = c.benchmark_group("lane_query/grid");
    g.bench_function("build", |b| {
        b.iter(|| LaneIndex::from_map(black_box(&grid)))
    });
    queries(&mut g, &index, &pts, "grid");
    g.finish();

    let base = coopnav::sumo::read_net(&root.join("maps/intersection.net.xml")).expect("net");
    let pts = particles(&LaneIndex::from_map(&base), 4096);
    let mut g = c.benchmark_group("lane_query/far");
    for n in [0usize, 100, 1_000, 12_000, 50_000] {
        let idx = LaneIndex::from_map(&coopnav::testkit::with_far_lanes(&base, n, 20_000.0));
        queries(&mut g, &idx, &pts, &n.to_string());
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
