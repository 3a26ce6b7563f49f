//! Prints horizontal RMS and 95 % consistency of every method on the synthetic scenario, for
//! several seeds and both of the paper's noise models:
//! `cargo run --release --example synthetic_table -- [seeds] [epochs] [--braking] [--only METHOD]
//! [--config FILE]`.
use coopnav::estimate::{EstimatorConfig, METHODS};
use coopnav::testkit::synthetic::{evaluate, generate, run_method, ScenarioParams};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seeds: u64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3);
    let epochs: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(600);
    let braking = args.iter().any(|a| a == "--braking");
    let only: Option<String> = args
        .iter()
        .position(|a| a == "--only")
        .and_then(|i| args.get(i + 1).cloned());
    let base = match args
        .iter()
        .position(|a| a == "--config")
        .and_then(|i| args.get(i + 1))
    {
        Some(p) => EstimatorConfig::from_toml_str(&std::fs::read_to_string(p).expect("config"), p)
            .expect("valid config"),
        None => EstimatorConfig::default(),
    };
    for mp in [0.0, 0.25] {
        println!(
            "multipath probability {mp}{}",
            if braking { ", braking" } else { "" }
        );
        for m in METHODS {
            if only.as_deref().is_some_and(|o| o != m) {
                continue;
            }
            let (mut rms, mut c95) = (Vec::new(), Vec::new());
            for seed in 1..=seeds {
                let s = generate(&ScenarioParams {
                    seed,
                    epochs,
                    multipath_prob: mp,
                    braking,
                    ..Default::default()
                });
                let cfg = EstimatorConfig {
                    seed,
                    ..base.clone()
                };
                let est = run_method(&s, m, &cfg).expect("run");
                let r = evaluate(&s, &est, 10);
                rms.push(r.rms_m);
                c95.push(r.within95);
            }
            let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            println!(
                "  {m:16} rms {:6.2} m  within95 {:5.1} %   per seed rms {:?}",
                mean(&rms),
                100.0 * mean(&c95),
                rms.iter()
                    .map(|x| (x * 100.0).round() / 100.0)
                    .collect::<Vec<_>>()
            );
        }
    }
}
