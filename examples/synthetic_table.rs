//! Horizontal RMS and 95 % consistency of every method on the synthetic scenario (a straight
//! road, no SUMO), for several seeds and both of the paper's noise models: a quick check while
//! changing an estimator, before the emulated scenarios of `coopnav reproduce`.
//!
//! `cargo run --release --example synthetic_table -- --seeds 5 --epochs 600 [--braking]
//! [--method rbpf] [--config FILE]`
use anyhow::Context as _;
use clap::Parser;
use coopnav::estimate::{EstimatorConfig, Method};
use coopnav::testkit::synthetic::{evaluate, generate, run_method, ScenarioParams};
use std::path::PathBuf;

/// Every method (or one) on the synthetic scenario, mean over seeds.
#[derive(Debug, Parser)]
struct Args {
    /// Scenario seeds 1..=N (each also the estimator seed).
    #[arg(long, default_value_t = 3)]
    seeds: u64,
    /// Epochs per run (10 Hz).
    #[arg(long, default_value_t = 600)]
    epochs: usize,
    /// Vehicles brake and accelerate instead of cruising.
    #[arg(long)]
    braking: bool,
    /// Only this method.
    #[arg(long)]
    method: Option<Method>,
    /// Estimator configuration (TOML).
    #[arg(long)]
    config: Option<PathBuf>,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let base = match &args.config {
        Some(p) => EstimatorConfig::from_file(p)?,
        None => EstimatorConfig::default(),
    };
    let methods: Vec<Method> = match args.method {
        Some(m) => vec![m],
        None => Method::ALL.to_vec(),
    };
    for mp in [0.0, 0.25] {
        let braking = if args.braking { ", braking" } else { "" };
        println!("multipath probability {mp}{braking}");
        for &m in &methods {
            let (mut rms, mut c95) = (Vec::new(), Vec::new());
            for seed in 1..=args.seeds {
                let s = generate(&ScenarioParams {
                    seed,
                    epochs: args.epochs,
                    multipath_prob: mp,
                    braking: args.braking,
                    ..Default::default()
                });
                let cfg = EstimatorConfig {
                    seed,
                    ..base.clone()
                };
                let est = run_method(&s, m.as_str(), &cfg)
                    .with_context(|| format!("{m}, seed {seed}"))?;
                let r = evaluate(&s, &est, 10);
                rms.push(r.rms_m);
                c95.push(r.within95);
            }
            let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            let per_seed: Vec<String> = rms.iter().map(|x| format!("{x:.2}")).collect();
            println!(
                "  {:16} rms {:6.2} m  within95 {:5.1} %   per seed rms [{}]",
                m.as_str(),
                mean(&rms),
                100.0 * mean(&c95),
                per_seed.join(", ")
            );
        }
    }
    Ok(())
}
