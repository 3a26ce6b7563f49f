//! One RBPF epoch on the synthetic paper scenario (4 vehicles, 6 satellites): the paper's
//! configuration (200 particles, Monte Carlo map weight with N_m = 100), the exact-lane
//! configuration (coopnav's defaults with `map.lane_probability = "exact"`) and coopnav's
//! defaults (centre-line map weight, two motion modes), on one thread and on two;
//! particle-count scaling (50-800); vehicle-count scaling (4-80 vehicles: the scenario's four
//! repeated, in groups of at most 4, and as one group with `groups.max_vehicles = 0`, up to
//! 40); and run-length scaling: the cost of one epoch after 60, 600 and 3,600 s of a run (the
//! scenario's vehicles at 0.05 m/s, so that an hour stays on the map).
//! Run: `cargo bench --bench rbpf` (a subset: `cargo bench --bench rbpf -- run_length`).
use coopnav::estimate::{build, Context, Estimator, EstimatorConfig, GroupEpoch};
use coopnav::frames::NetProjection;
use coopnav::testkit::synthetic::{generate, Scenario, ScenarioParams};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

/// Epochs run untimed after (re)building a filter, so the bench measures steady state.
const WARMUP_EPOCHS: usize = 20;

struct Runner {
    s: Scenario,
    epochs: Vec<GroupEpoch>,
    method: &'static str,
    cfg: EstimatorConfig,
    est: Box<dyn Estimator>,
    next: usize,
    /// First timed epoch.
    from: usize,
}

impl Runner {
    fn new(method: &'static str, cfg: EstimatorConfig) -> Runner {
        Self::with_copies(method, cfg, 1)
    }

    /// The scenario's four vehicles `copies` times (ids `car#k`; copy 0 keeps the ids).
    fn with_copies(method: &'static str, cfg: EstimatorConfig, copies: usize) -> Runner {
        let params = ScenarioParams {
            seed: 3,
            epochs: 1200,
            multipath_prob: 0.25,
            ..Default::default()
        };
        Self::build(method, cfg, copies, &params, WARMUP_EPOCHS)
    }

    /// `copies` of the scenario of `params`; the timed epochs start at epoch `from` (the
    /// epochs before it run untimed at every (re)start).
    fn build(
        method: &'static str,
        cfg: EstimatorConfig,
        copies: usize,
        params: &ScenarioParams,
        from: usize,
    ) -> Runner {
        let s = generate(params);
        let epochs = s
            .epochs
            .iter()
            .map(|e| GroupEpoch {
                time: e.time,
                vehicles: (0..copies)
                    .flat_map(|k| {
                        e.vehicles.iter().map(move |v| {
                            let mut v = v.clone();
                            if k > 0 {
                                v.id = format!("{}#{k}", v.id);
                            }
                            v
                        })
                    })
                    .collect(),
            })
            .collect();
        let est = Self::fresh(&s, method, &cfg);
        let mut r = Runner {
            s,
            epochs,
            method,
            cfg,
            est,
            next: 0,
            from,
        };
        r.restart();
        r
    }

    fn fresh(s: &Scenario, method: &str, cfg: &EstimatorConfig) -> Box<dyn Estimator> {
        let proj = NetProjection::from_location(&s.location, None).unwrap();
        let ctx = Context::new(proj, &s.map, s.ground_height_m);
        build(
            method.parse().unwrap(),
            ctx,
            &cfg.validate().unwrap(),
            Some(s.initial_common_bias.clone()),
        )
        .unwrap()
    }

    fn restart(&mut self) {
        self.est = Self::fresh(&self.s, self.method, &self.cfg);
        for k in 0..self.from {
            self.est.step(&self.epochs[k], &mut ()).unwrap();
        }
        self.next = self.from;
    }

    fn timed(&mut self, iters: u64) -> Duration {
        let mut total = Duration::ZERO;
        for _ in 0..iters {
            if self.next >= self.epochs.len() {
                self.restart();
            }
            let t = Instant::now();
            self.est.step(&self.epochs[self.next], &mut ()).unwrap();
            total += t.elapsed();
            self.next += 1;
        }
        total
    }
}

fn bench(c: &mut Criterion) {
    let paper = EstimatorConfig::default().paper_preset();
    let default = EstimatorConfig::default();
    let mut exact = default.clone();
    exact.map.lane_probability = coopnav::estimate::config::LaneProbability::Exact;
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        for (name, method, cfg) in [
            ("paper_mc100", "rbpf_paper", &paper),
            ("exact", "rbpf", &exact),
            ("default", "rbpf", &default),
        ] {
            let mut r = Runner::new(method, cfg.clone());
            c.bench_function(
                &format!("rbpf_epoch/{name}/4veh_200p_6sat/{threads}thr"),
                |b| b.iter_custom(|iters| pool.install(|| r.timed(iters))),
            );
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for particles in [50usize, 100, 200, 400, 800] {
        for vehicles in [4usize, 16] {
            let mut cfg = default.clone();
            cfg.rbpf.particles = particles;
            let mut r = Runner::with_copies("rbpf", cfg, vehicles / 4);
            c.bench_function(
                &format!("rbpf_epoch/default/{vehicles}veh_{particles}p_6sat/1thr"),
                |b| b.iter_custom(|iters| pool.install(|| r.timed(iters))),
            );
        }
    }
    // Vehicle-count scaling, 200 particles per group: groups of at most 4 (default) against
    // one group of every vehicle.
    let pool2 = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    for vehicles in [4usize, 8, 16, 40, 80] {
        for (name, max_vehicles) in [("groups4", 4usize), ("onegroup", 0)] {
            if (vehicles == 4 || vehicles == 80) && max_vehicles == 0 {
                continue;
            }
            let mut cfg = default.clone();
            cfg.groups.max_vehicles = max_vehicles;
            for (threads, p) in [(1usize, &pool), (2, &pool2)] {
                let mut r = Runner::with_copies("rbpf", cfg.clone(), vehicles / 4);
                c.bench_function(
                    &format!("rbpf_epoch/{name}/{vehicles}veh_200p_6sat/{threads}thr"),
                    |b| b.iter_custom(|iters| p.install(|| r.timed(iters))),
                );
            }
        }
    }
}

/// Epochs timed after a run's first `T` seconds, at most (the run is generated this much longer).
const RUN_LENGTH_WINDOW: usize = 6000;

/// The cost of one epoch after 60, 600 and 3,600 s of a run (10 Hz), default `rbpf` and `ekf`
/// on one thread: flat when the filters keep nothing that grows with the run.
fn run_length(c: &mut Criterion) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for seconds in [60usize, 600, 3600] {
        let from = seconds * 10;
        let params = ScenarioParams {
            seed: 3,
            epochs: from + RUN_LENGTH_WINDOW,
            multipath_prob: 0.25,
            speed_mps: 0.05,
            ..Default::default()
        };
        for method in ["rbpf", "ekf"] {
            let mut r = pool
                .install(|| Runner::build(method, EstimatorConfig::default(), 1, &params, from));
            c.bench_function(&format!("run_length/{method}/after_{seconds}s/1thr"), |b| {
                b.iter_custom(|iters| pool.install(|| r.timed(iters)))
            });
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = bench
}
criterion_group! {
    name = long;
    config = Criterion::default().sample_size(10).measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(500));
    targets = run_length
}
criterion_main!(benches, long);
