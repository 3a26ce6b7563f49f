//! Estimator speed against the size of the road network: one emulated run of the shipped
//! intersection (`maps/intersection.net.xml`, `traces/intersection.fcd.xml`, preset
//! `paper-multipath`, seed 1), every method, one thread, on the intersection net alone and on
//! the same net plus N plain straight lanes 20 km away from every vehicle (N = 100 to 50,000).
//! The far lanes are never near a vehicle, so a method whose lane queries look only near the
//! vehicles runs at the same speed on every net.
//!
//! Criterion reports epochs/s (elements/s); the ratio of a method's rate on the intersection
//! net to its rate with N far lanes is the cost of the network's size. Because criterion
//! measures one net after the other, a busy machine can move the ratio; the bench therefore
//! first prints, per method, the rates on the intersection net and with 12,000 and 50,000 far
//! lanes measured interleaved (chunks of epochs taken in turn on each net), whose ratios any
//! load slows alike. One iteration is one
//! group epoch of a filter in steady state (the filter is rebuilt, untimed, at the end of the
//! run); the epochs are grouped once, from the intersection net's centre, so every net sees the
//! same input.
//!
//!     cargo bench --bench map_scale
//!     cargo bench --bench map_scale -- 'map_scale/(ekf|static)/'   # a subset
use coopnav::estimate::input::group_epochs;
use coopnav::estimate::{build, Context, Estimator, EstimatorConfig, GroupEpoch, METHODS};
use coopnav::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};
use coopnav::map::RoadMap;
use coopnav::pipeline::truth_common_bias_at;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::{Duration, Instant};

/// Far lanes added to the intersection net.
const FAR_LANES: [usize; 5] = [0, 100, 1_000, 12_000, 50_000];
/// Distance of the far block from every point of the intersection net (m).
const FAR_OFFSET_M: f64 = 20_000.0;
/// Epochs run untimed after building a filter.
const WARMUP_EPOCHS: usize = 20;

struct Input {
    base: RoadMap,
    proj: coopnav::frames::NetProjection,
    epochs: Vec<GroupEpoch>,
    truth_bias: BTreeMap<coopnav::gnss::SatId, f64>,
    ground_height_m: f64,
}

fn input() -> Input {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let base = coopnav::sumo::read_net(&root.join("maps/intersection.net.xml")).unwrap();
    let traj = coopnav::sumo::read_fcd(&root.join("traces/intersection.fcd.xml")).unwrap();
    let proj = coopnav::frames::NetProjection::from_location(&base.location, None).unwrap();
    let cfg = EmulatorConfig::preset("paper-multipath").unwrap();
    let nav = synthetic_nav_for(&traj, &cfg);
    let run = emulate(&traj, &base, &proj, &nav, &cfg, 1).unwrap();
    let logs: Vec<_> = run.logs.into_iter().map(|(_, l)| l).collect();
    // The default map.ground_height_m = "auto".
    let ground_height_m = coopnav::estimate::auto_ground_height_m(&logs, &run.nav).unwrap();
    let ctx = Context::new(proj.clone(), &base, ground_height_m);
    let approx = proj.net_to_geodetic([ctx.start_xy[0], ctx.start_xy[1], ground_height_m]);
    let epochs = group_epochs(&logs, &run.nav, &approx);
    let truth_bias = truth_common_bias_at(&run.truth, &epochs[0].time, coopnav::gnss::Systems::GPS);
    Input {
        base,
        proj,
        epochs,
        truth_bias,
        ground_height_m,
    }
}

/// A filter stepping through the run, rebuilt (untimed) when it reaches the end.
struct Runner<'a> {
    input: &'a Input,
    map: RoadMap,
    method: &'static str,
    cfg: EstimatorConfig,
    est: Box<dyn Estimator>,
    next: usize,
}

impl<'a> Runner<'a> {
    fn new(input: &'a Input, map: RoadMap, method: &'static str) -> Runner<'a> {
        let cfg = EstimatorConfig::default();
        let est = Self::fresh(input, &map, method, &cfg);
        let mut r = Runner {
            input,
            map,
            method,
            cfg,
            est,
            next: 0,
        };
        r.restart();
        r
    }

    fn fresh(
        input: &Input,
        map: &RoadMap,
        method: &str,
        cfg: &EstimatorConfig,
    ) -> Box<dyn Estimator> {
        let ctx = Context::new(input.proj.clone(), map, input.ground_height_m);
        let method: coopnav::estimate::Method = method.parse().unwrap();
        let truth = method.needs_truth(cfg).then(|| input.truth_bias.clone());
        build(method, ctx, &cfg.validate().unwrap(), truth).unwrap()
    }

    fn restart(&mut self) {
        self.est = Self::fresh(self.input, &self.map, self.method, &self.cfg);
        for e in &self.input.epochs[..WARMUP_EPOCHS] {
            self.est.step(e, &mut ()).unwrap();
        }
        self.next = WARMUP_EPOCHS;
    }

    /// Time of `iters` epochs, rebuilds excluded.
    fn run(&mut self, iters: u64) -> Duration {
        let mut total = Duration::ZERO;
        for _ in 0..iters {
            if self.next == self.input.epochs.len() {
                self.restart();
            }
            let t = Instant::now();
            self.est
                .step(&self.input.epochs[self.next], &mut ())
                .unwrap();
            total += t.elapsed();
            self.next += 1;
        }
        total
    }
}

/// Epochs per chunk of the interleaved measurement.
const CHUNK_EPOCHS: u64 = 10;
/// Wall time of the interleaved measurement per method (s).
const INTERLEAVED_S: f64 = 3.0;

/// Per method, epochs/s on each of `maps` measured in turn, chunk by chunk, and their ratios
/// to the first.
fn interleaved(input: &Input, maps: &[(usize, RoadMap)], pool: &rayon::ThreadPool) {
    eprintln!("interleaved epochs/s (ratio to the intersection net alone):");
    for method in METHODS {
        let mut runners: Vec<Runner> = maps
            .iter()
            .map(|(_, m)| pool.install(|| Runner::new(input, m.clone(), method)))
            .collect();
        let mut spent = vec![Duration::ZERO; runners.len()];
        let mut done = vec![0u64; runners.len()];
        let t0 = Instant::now();
        while t0.elapsed().as_secs_f64() < INTERLEAVED_S {
            for (k, r) in runners.iter_mut().enumerate() {
                spent[k] += pool.install(|| r.run(CHUNK_EPOCHS));
                done[k] += CHUNK_EPOCHS;
            }
        }
        let rate: Vec<f64> = (0..runners.len())
            .map(|k| done[k] as f64 / spent[k].as_secs_f64())
            .collect();
        let cells: Vec<String> = (maps.iter().zip(&rate))
            .map(|((n, _), r)| format!("+{n}: {r:.0} ({:.2}x)", rate[0] / r))
            .collect();
        eprintln!("  {method:>16}  {}", cells.join("  "));
    }
}

fn bench(c: &mut Criterion) {
    let input = input();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    eprintln!(
        "intersection: {} lanes, {} group epochs",
        input.base.lanes.len(),
        input.epochs.len()
    );
    let maps: Vec<(usize, RoadMap)> = FAR_LANES
        .iter()
        .map(|&n| {
            (
                n,
                coopnav::testkit::with_far_lanes(&input.base, n, FAR_OFFSET_M),
            )
        })
        .collect();
    let pick = |n: usize| maps.iter().find(|(k, _)| *k == n).unwrap().clone();
    interleaved(&input, &[pick(0), pick(12_000), pick(50_000)], &pool);
    for method in METHODS {
        let mut g = c.benchmark_group(format!("map_scale/{method}"));
        g.throughput(Throughput::Elements(1))
            .sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for (n, map) in &maps {
            let mut r = pool.install(|| Runner::new(&input, map.clone(), method));
            g.bench_function(BenchmarkId::new("far_lanes", n), |b| {
                b.iter_custom(|iters| pool.install(|| r.run(iters)))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
