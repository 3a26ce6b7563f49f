//! Runs the paper-configured RBPF over the synthetic scenario on one thread and prints epochs
//! per second (a profiling target; the criterion bench `rbpf` is the measurement of record):
//! `cargo run --release --example bench_paper_epochs -- [rbpf|rbpf_paper] [epochs]`.
use coopnav::estimate::EstimatorConfig;
use coopnav::testkit::synthetic::{generate, run_method, ScenarioParams};

fn main() {
    let method = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "rbpf_paper".into());
    let s = generate(&ScenarioParams {
        seed: 3,
        epochs: std::env::args()
            .nth(2)
            .and_then(|s| s.parse().ok())
            .unwrap_or(2000),
        multipath_prob: 0.25,
        ..Default::default()
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let t = std::time::Instant::now();
    let est = pool.install(|| run_method(&s, &method, &EstimatorConfig::default()).unwrap());
    let dt = t.elapsed().as_secs_f64();
    println!(
        "{method}: {} estimates, {:.0} epochs/s",
        est.len(),
        s.epochs.len() as f64 / dt
    );
}
