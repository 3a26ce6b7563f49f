//! Real-time factor and accuracy of an estimator on the grid scenario (maps/grid.net.xml +
//! traces/grid.fcd.xml.gz, `realistic` preset, emulated in memory):
//! `cargo run --release --example grid_speed -- [method] [seconds] [threads] [--config FILE]
//! [--per-vehicle N]` (N: print the N worst vehicles' RMS and consistency).
use coopnav::estimate::EstimatorConfig;
use coopnav::testkit::emulated::EmulatedScenario;
use std::path::Path;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let opt = |name: &str| {
        a.iter()
            .position(|x| x == name)
            .and_then(|i| a.get(i + 1).cloned())
    };
    let pos: Vec<&String> = a
        .iter()
        .skip(1)
        .scan(false, |skip, x| {
            let s = *skip;
            *skip = x.starts_with("--");
            Some((s || x.starts_with("--"), x))
        })
        .filter(|(s, _)| !s)
        .map(|(_, x)| x)
        .collect();
    let method = pos
        .first()
        .map_or_else(|| "rbpf".to_string(), |s| s.to_string());
    let secs: f64 = pos.get(1).and_then(|s| s.parse().ok()).unwrap_or(20.0);
    let threads: usize = pos.get(2).and_then(|s| s.parse().ok()).unwrap_or(2);
    let cfg = match opt("--config") {
        Some(p) => {
            let text = std::fs::read_to_string(&p).expect("config file");
            EstimatorConfig::from_toml_str(&text, &p).expect("config")
        }
        None => EstimatorConfig::default(),
    };
    let worst: usize = opt("--per-vehicle")
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = coopnav::sumo::read_net(&root.join("maps/grid.net.xml")).expect("net");
    let traj = coopnav::sumo::read_fcd(&root.join("traces/grid.fcd.xml.gz")).expect("fcd");
    let sc = EmulatedScenario::new(&map, &traj, "realistic", 1, Some(secs)).expect("emulate");
    let veh: usize = sc
        .epochs
        .iter()
        .map(|e| e.vehicles.len())
        .max()
        .unwrap_or(0);
    let span = sc
        .epochs
        .last()
        .map_or(0.0, |l| l.time.diff_s(&sc.epochs[0].time));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let t = std::time::Instant::now();
    let est = pool.install(|| sc.run(&method, &cfg)).expect("run");
    let wall = t.elapsed().as_secs_f64();
    let met = sc.score(&method, &est, 5.0).expect("score");
    println!(
        "{method}: {} epochs, up to {veh} vehicles, {span:.1} s of data in {wall:.2} s on {threads} threads: real-time factor {:.2}; rms {:.2} m, in 95 % ellipse {:.1} %",
        sc.epochs.len(),
        span / wall,
        met.horizontal.map_or(f64::NAN, |h| h.rms_m),
        100.0 * met.consistency_95.unwrap_or(f64::NAN)
    );
    if worst > 0 {
        let (row, _) = coopnav::score::metrics::score_run(
            &coopnav::score::metrics::RunInput {
                noise_model: &sc.preset,
                method: &method,
                run: "grid",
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
        let mut v: Vec<(f64, f64, &String)> = row
            .per_vehicle
            .iter()
            .map(|(id, m)| {
                (
                    m.horizontal.as_ref().map_or(f64::NAN, |h| h.rms_m),
                    m.consistency_95.unwrap_or(f64::NAN),
                    id,
                )
            })
            .collect();
        v.sort_by(|x, y| y.0.total_cmp(&x.0));
        for (rms, c95, id) in v.iter().take(worst) {
            println!(
                "  {id}: rms {rms:.2} m, in 95 % ellipse {:.1} %",
                100.0 * c95
            );
        }
    }
}
