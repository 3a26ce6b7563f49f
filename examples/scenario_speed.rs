//! Real-time factor and accuracy of one estimator on a shipped scenario, emulated in memory
//! (no files written): the quick speed check behind the README's real-time figures and a
//! profiling target (`perf record` on it). The criterion benches are the measurements of
//! record.
//!
//! `cargo run --release --example scenario_speed -- --scenario grid --method rbpf --seconds 60
//! --threads 2 [--preset realistic] [--config FILE] [--worst N]`
use anyhow::Context as _;
use clap::Parser;
use coopnav::estimate::{EstimatorConfig, Method};
use coopnav::score::metrics::{score_run, RunInput, ScoreParams};
use coopnav::testkit::emulated::EmulatedScenario;
use std::path::{Path, PathBuf};

/// One method on one shipped scenario, timed.
#[derive(Debug, Parser)]
struct Args {
    /// Shipped scenario: maps/NAME.net.xml and traces/NAME.fcd.xml[.gz].
    #[arg(long, default_value = "grid")]
    scenario: String,
    /// Method.
    #[arg(long, default_value = "rbpf")]
    method: Method,
    /// Emulator preset.
    #[arg(long, default_value = "realistic")]
    preset: String,
    /// Emulator seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Seconds of the trace to emulate and run.
    #[arg(long, default_value_t = 20.0)]
    seconds: f64,
    /// Worker threads.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Estimator configuration (TOML).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Also print the N vehicles with the largest RMS.
    #[arg(long, default_value_t = 0)]
    worst: usize,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let cfg = match &args.config {
        Some(p) => EstimatorConfig::from_file(p)?,
        None => EstimatorConfig::default(),
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let net = root.join(format!("maps/{}.net.xml", args.scenario));
    let map = coopnav::sumo::read_net(&net).with_context(|| net.display().to_string())?;
    let fcd = [".fcd.xml", ".fcd.xml.gz"]
        .iter()
        .map(|ext| root.join(format!("traces/{}{ext}", args.scenario)))
        .find(|p| p.is_file())
        .with_context(|| format!("no trace traces/{}.fcd.xml[.gz]", args.scenario))?;
    let traj = coopnav::sumo::read_fcd(&fcd).with_context(|| fcd.display().to_string())?;
    let sc = EmulatedScenario::new(&map, &traj, &args.preset, args.seed, Some(args.seconds))?;
    let vehicles = sc
        .epochs
        .iter()
        .map(|e| e.vehicles.len())
        .max()
        .unwrap_or(0);
    let span_s = sc
        .epochs
        .last()
        .map_or(0.0, |l| l.time.diff_s(&sc.epochs[0].time));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let method = args.method.as_str();
    let t = std::time::Instant::now();
    let est = pool.install(|| sc.run(method, &cfg))?;
    let wall_s = t.elapsed().as_secs_f64();
    let params = ScoreParams {
        warmup_s: 5.0,
        ..Default::default()
    };
    let (row, _) = score_run(
        &RunInput {
            noise_model: &sc.preset,
            method,
            run: &args.scenario,
            seed: Some(sc.seed),
            estimates: &est,
            common_bias: &[],
            truth: &sc.truth,
            map: &sc.map,
            run_time_s: None,
        },
        &params,
    )?;
    let fmt =
        |v: Option<f64>, scale: f64| v.map_or("–".to_string(), |x| format!("{:.2}", scale * x));
    println!(
        "{method} on {}: {} epochs, up to {vehicles} vehicles, {span_s:.1} s of data in {wall_s:.2} s \
         on {} threads: {:.0} epochs/s, real-time factor {:.1}; rms {} m, in 95 % ellipse {} %",
        args.scenario,
        sc.epochs.len(),
        args.threads,
        sc.epochs.len() as f64 / wall_s.max(1e-9),
        span_s / wall_s.max(1e-9),
        fmt(row.overall.horizontal.as_ref().map(|h| h.rms_m), 1.0),
        fmt(row.overall.consistency_95, 100.0),
    );
    let mut per: Vec<(f64, Option<f64>, &String)> = row
        .per_vehicle
        .iter()
        .filter_map(|(id, m)| Some((m.horizontal.as_ref()?.rms_m, m.consistency_95, id)))
        .collect();
    per.sort_by(|x, y| y.0.total_cmp(&x.0));
    for (rms, c95, id) in per.iter().take(args.worst) {
        println!(
            "  {id}: rms {rms:.2} m, in 95 % ellipse {} %",
            fmt(*c95, 100.0)
        );
    }
    Ok(())
}
