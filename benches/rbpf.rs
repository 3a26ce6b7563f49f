//! One RBPF epoch on the synthetic paper scenario (4 vehicles, 6 satellites): the paper's
//! configuration (200 particles, Monte Carlo map weight with N_m = 100) and coopnav's default
//! (exact lane probability), on one thread and on two; plus particle-count scaling.
//! Run: `cargo bench --bench rbpf`.
use coopnav::estimate::synthetic::{generate, Scenario, ScenarioParams};
use coopnav::estimate::{build, Context, Estimator, EstimatorConfig};
use coopnav::frames::NetProjection;
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

/// Epochs run untimed after (re)building a filter, so the bench measures steady state.
const WARMUP_EPOCHS: usize = 20;

struct Runner {
    s: Scenario,
    method: &'static str,
    cfg: EstimatorConfig,
    est: Box<dyn Estimator>,
    next: usize,
}

impl Runner {
    fn new(method: &'static str, cfg: EstimatorConfig) -> Runner {
        let s = generate(&ScenarioParams {
            seed: 3,
            epochs: 1200,
            multipath_prob: 0.25,
            ..Default::default()
        });
        let est = Self::fresh(&s, method, &cfg);
        let mut r = Runner {
            s,
            method,
            cfg,
            est,
            next: 0,
        };
        r.restart();
        r
    }

    fn fresh(s: &Scenario, method: &str, cfg: &EstimatorConfig) -> Box<dyn Estimator> {
        let proj = NetProjection::from_location(&s.location, None).unwrap();
        let ctx = Context::new(proj, &s.map, s.ground_height_m);
        build(method, ctx, cfg, Some(s.initial_common_bias.clone())).unwrap()
    }

    fn restart(&mut self) {
        self.est = Self::fresh(&self.s, self.method, &self.cfg);
        for k in 0..WARMUP_EPOCHS {
            self.est.step(&self.s.epochs[k], &mut ()).unwrap();
        }
        self.next = WARMUP_EPOCHS;
    }

    fn timed(&mut self, iters: u64) -> Duration {
        let mut total = Duration::ZERO;
        for _ in 0..iters {
            if self.next >= self.s.epochs.len() {
                self.restart();
            }
            let t = Instant::now();
            self.est.step(&self.s.epochs[self.next], &mut ()).unwrap();
            total += t.elapsed();
            self.next += 1;
        }
        total
    }
}

fn bench(c: &mut Criterion) {
    let paper = EstimatorConfig::default().paper_preset();
    let exact = EstimatorConfig::default();
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        for (name, method, cfg) in [
            ("paper_mc100", "rbpf_paper", &paper),
            ("default_exact", "rbpf", &exact),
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
    for particles in [100usize, 400, 800] {
        let mut cfg = exact.clone();
        cfg.rbpf.particles = particles;
        let mut r = Runner::new("rbpf", cfg);
        c.bench_function(
            &format!("rbpf_epoch/default_exact/4veh_{particles}p_6sat/1thr"),
            |b| b.iter_custom(|iters| pool.install(|| r.timed(iters))),
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
