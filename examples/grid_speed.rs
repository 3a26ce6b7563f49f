//! Real-time factor of an estimator on the grid scenario (maps/grid.net.xml +
//! traces/grid.fcd.xml.gz, `realistic` preset, emulated in memory):
//! `cargo run --release --example grid_speed -- [method] [seconds] [threads]`.
use coopnav::estimate::emulated::EmulatedScenario;
use coopnav::estimate::EstimatorConfig;
use std::path::Path;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let method = a.get(1).cloned().unwrap_or_else(|| "rbpf".into());
    let secs: f64 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(20.0);
    let threads: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(2);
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
    let est = pool
        .install(|| sc.run(&method, &EstimatorConfig::default()))
        .expect("run");
    let wall = t.elapsed().as_secs_f64();
    let met = sc.score(&method, &est, 5.0).expect("score");
    println!(
        "{method}: {} epochs, up to {veh} vehicles, {span:.1} s of data in {wall:.2} s on {threads} threads: real-time factor {:.2}; rms {:.2} m, in 95 % ellipse {:.1} %",
        sc.epochs.len(),
        span / wall,
        met.horizontal.map_or(f64::NAN, |h| h.rms_m),
        100.0 * met.consistency_95.unwrap_or(f64::NAN)
    );
}
