//! Horizontal RMS and 95 % consistency of every method on the emulated SUMO intersection
//! (maps/intersection.net.xml + traces/intersection.fcd.xml), both of the paper's presets,
//! several emulator seeds, mean +- std over seeds, with the paper's Table 2 beside it:
//! `cargo run --release --example intersection_table -- [seeds] [--duration S] [--only METHOD]
//! [--config FILE] [--per-vehicle] [--seed-list 3,11,17] [--est-seed N] [--preset NAME]`.
//! `--seed-list` replaces 1..=seeds by the listed emulator seeds; `--est-seed` fixes the
//! estimator seed (default: the emulator seed; `coopnav reproduce` uses the config's seed, 1).
use coopnav::estimate::{EstimatorConfig, METHODS};
use coopnav::testkit::emulated::EmulatedScenario;
use std::path::Path;

/// Paper Table 2 (multipath-free, multipath) horizontal RMS (m).
fn paper(method: &str) -> Option<(f64, f64)> {
    match method {
        "static" => Some((2.37, 4.09)),
        "smoothed_static" => Some((0.80, 1.11)),
        "rbpf" | "rbpf_paper" => Some((0.40, 0.68)),
        _ => None,
    }
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let s = if v.len() > 1 {
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (m, s)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seeds: u64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3);
    let opt = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let duration: Option<f64> = opt("--duration").and_then(|s| s.parse().ok());
    let only = opt("--only");
    let seed_list: Vec<u64> = match opt("--seed-list") {
        Some(l) => l
            .split(',')
            .map(|s| s.trim().parse().expect("seed"))
            .collect(),
        None => (1..=seeds).collect(),
    };
    let est_seed: Option<u64> = opt("--est-seed").and_then(|s| s.parse().ok());
    let only_preset = opt("--preset");
    let base = match opt("--config") {
        Some(p) => {
            EstimatorConfig::from_toml_str(&std::fs::read_to_string(&p).expect("config"), &p)
                .expect("valid config")
        }
        None => EstimatorConfig::default(),
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = coopnav::sumo::read_net(&root.join("maps/intersection.net.xml")).expect("net");
    let traj = coopnav::sumo::read_fcd(&root.join("traces/intersection.fcd.xml")).expect("fcd");
    println!("| preset | method | RMS m (mean +- std) | in 95 % ellipse | paper RMS |");
    println!("| --- | --- | --- | --- | --- |");
    // The paper's two presets, and `realistic` (lateral wander, elevation-dependent multipath,
    // every satellite) when asked for with `--preset realistic`.
    for (pi, preset) in ["paper-multipath-free", "paper-multipath", "realistic"]
        .iter()
        .enumerate()
    {
        if only_preset.as_deref().map_or(pi == 2, |o| o != *preset) {
            continue;
        }
        let scen: Vec<EmulatedScenario> = seed_list
            .iter()
            .map(|&s| EmulatedScenario::new(&map, &traj, preset, s, duration).expect("emulate"))
            .collect();
        for m in METHODS {
            if only.as_deref().is_some_and(|o| o != m) {
                continue;
            }
            let (mut rms, mut c95, mut per) = (Vec::new(), Vec::new(), Vec::new());
            let mut reseeds = 0usize;
            let mut sd = Vec::new();
            let (mut along, mut cross) = (Vec::new(), Vec::new());
            for sc in &scen {
                let cfg = EstimatorConfig {
                    seed: est_seed.unwrap_or(sc.seed),
                    ..base.clone()
                };
                let est = sc.run(m, &cfg).expect("run");
                let mut t: Vec<_> = est
                    .iter()
                    .filter(|e| e.diag.reseeded)
                    .map(|e| e.time)
                    .collect();
                t.dedup();
                reseeds += t.len();
                let tr: Vec<f64> = est
                    .iter()
                    .map(|e| (e.cov_xy_m2[0] + e.cov_xy_m2[3]).sqrt())
                    .collect();
                sd.push(tr.iter().sum::<f64>() / tr.len().max(1) as f64);
                let met = sc.score(m, &est, 5.0).expect("score");
                let h = met.horizontal.as_ref().map_or(f64::NAN, |h| h.rms_m);
                rms.push(h);
                along.push(met.along_track_rms_m.unwrap_or(f64::NAN));
                cross.push(met.cross_track_rms_m.unwrap_or(f64::NAN));
                c95.push(met.consistency_95.unwrap_or(f64::NAN));
                per.push((h * 100.0).round() / 100.0);
                if args.iter().any(|a| a == "--per-vehicle") {
                    let (row, _) = coopnav::score::metrics::score_run(
                        &coopnav::score::metrics::RunInput {
                            noise_model: preset,
                            method: m,
                            run: "r",
                            seed: Some(sc.seed),
                            estimates: &est,
                            common_bias: &[],
                            truth: &sc.truth,
                            map: &sc.map,
                            run_time_s: None,
                        },
                        &coopnav::score::metrics::ScoreParams {
                            warmup_s: 5.0,
                            ..Default::default()
                        },
                    )
                    .expect("score");
                    for (v, vm) in &row.per_vehicle {
                        eprintln!(
                            "    seed {} {m} {v}: rms {:.2} c95 {:.2}",
                            sc.seed,
                            vm.horizontal.as_ref().map_or(f64::NAN, |h| h.rms_m),
                            vm.consistency_95.unwrap_or(f64::NAN)
                        );
                    }
                }
            }
            let (rm, rs) = mean_std(&rms);
            let (cm, cs) = mean_std(&c95);
            let p = paper(m).map_or("-".to_string(), |p| match pi {
                0 => format!("{:.2}", p.0),
                1 => format!("{:.2}", p.1),
                _ => "-".to_string(),
            });
            println!(
                "| {preset} | {m} | {rm:.2} +- {rs:.2} | {:.1} +- {:.1} % | {p} |   mean sqrt(trace P) {:.2} m, along / cross {:.2} / {:.2} m, re-seeded epochs {reseeds}, seeds {per:?}",
                100.0 * cm,
                100.0 * cs,
                mean_std(&sd).0,
                mean_std(&along).0,
                mean_std(&cross).0
            );
        }
    }
}
