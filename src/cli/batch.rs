//! `coopnav batch --runs DIR --net NET --methods LIST --out DIR [--shard K/N]`: chosen
//! methods over a directory of stored runs, in parallel, resuming where an interrupted batch
//! stopped.
use super::{plural, progress_bar};
use coopnav::estimate::Method;
use coopnav::output::OutputKind;
use coopnav::pipeline::{batch, BatchOptions, MapInput, Shard};
use std::path::PathBuf;

/// Arguments of `coopnav batch`.
#[derive(Debug, clap::Args)]
pub struct BatchArgs {
    /// Directory of run directories (each obs/ + nav.rnx, e.g. emulate outputs), or one run.
    #[arg(long)]
    pub runs: PathBuf,
    /// SUMO network of the runs.
    #[arg(long)]
    pub net: PathBuf,
    /// Comma-separated methods (hyphens or underscores).
    #[arg(long, value_delimiter = ',', required = true)]
    pub methods: Vec<Method>,
    /// Results root: OUT/RUN/METHOD/. Resume: (run, method) pairs already complete there
    /// (their run.json exists) are skipped, so rerunning an interrupted batch, or running its
    /// other shards into the same OUT, needs no flag. OUT must be absent, empty or such a
    /// results root; a complete pair made with another configuration is an error.
    #[arg(long)]
    pub out: PathBuf,
    /// Recompute every (run, method) pair of this shard even when complete, and allow an OUT
    /// that is not a batch's results root. Nothing outside this shard's pairs is removed, so
    /// other shards' results in OUT stay.
    #[arg(long)]
    pub force: bool,
    /// Only the runs whose index in the sorted run list is K-1 modulo N (K = 1..N), e.g.
    /// `--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Satellite systems the estimators use: G (GPS), E (Galileo) or GE. Default: every
    /// system that both the observation files and the navigation file carry (as `coopnav
    /// spp`). With GE a vehicle's filter adds a Galileo-minus-GPS inter-system bias state;
    /// with G a mixed log gives exactly the results of its GPS-only twin.
    #[arg(long, value_parser = coopnav::gnss::Systems::parse)]
    pub systems: Option<coopnav::gnss::Systems>,
    /// Estimator configuration (TOML).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Geodetic origin LAT,LON,HEIGHT of a network without a projection.
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Result files to write, comma-separated: csv (estimates.csv and common_bias.csv, what
    /// `score` reads), mcap (one MCAP per vehicle with its Foxglove layout), tum (one TUM
    /// trajectory per vehicle). run.json is always written.
    #[arg(long, value_delimiter = ',', default_value = "csv,mcap,tum")]
    pub outputs: Vec<OutputKind>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `coopnav batch`.
pub fn run(args: BatchArgs) -> anyhow::Result<()> {
    let outputs = super::result_outputs(&args.outputs)?;
    let config = super::config::load(args.config.as_ref())?;
    let origin = args
        .origin
        .as_deref()
        .map(super::emulate::parse_origin)
        .transpose()?;
    let map = MapInput::load(&args.net, origin)?;
    let opts = BatchOptions {
        runs: args.runs,
        methods: args.methods,
        out: args.out.clone(),
        shard: args.shard,
        config,
        outputs,
        force: args.force,
        systems: args.systems,
    };
    let bar = progress_bar(
        args.quiet,
        "batch {bar:40} {percent:>3}% of the work, {elapsed} elapsed, ETA {eta}",
    );
    let s = batch(&opts, &map, &bar)?;
    bar.finish_and_clear();
    for w in &s.warnings {
        eprintln!("coopnav batch: warning: {w}");
    }
    let epochs: usize = s.computed.iter().map(|c| c.epochs).sum();
    let secs: f64 = s.computed.iter().map(|c| c.run_time_s).sum();
    outln!(
        "{} of {}{}: {} computed, {} already complete; {} epochs at {:.0} epochs/s -> {}",
        s.runs_selected,
        plural(s.runs_found, "run"),
        args.shard
            .map(|sh| format!(" (shard {}/{})", sh.k, sh.n))
            .unwrap_or_default(),
        plural(s.computed.len(), "job"),
        s.skipped,
        epochs,
        epochs as f64 / secs.max(1e-9),
        args.out.display()
    )?;
    Ok(())
}
