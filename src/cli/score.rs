//! `coopnav score --logs DIR --results DIR --out DIR [--warmup-s S]` scores results against
//! the truth; `coopnav score --merge REPORT.json... --out DIR` merges the reports of shards.
use super::plural;
use coopnav::pipeline::{check_output_dir, merge_reports, net_of_runs, score, MapInput};
use coopnav::score::ScoreParams;
use std::path::PathBuf;

/// Arguments of `coopnav score`.
#[derive(Debug, clap::Args)]
pub struct ScoreArgs {
    /// Run directory, or a directory of run directories, with truth/ (emulate outputs).
    #[arg(long, required_unless_present = "merge", conflicts_with = "merge")]
    pub logs: Option<PathBuf>,
    /// Results: one method's directory, or RESULTS/RUN/METHOD/ trees.
    #[arg(long, required_unless_present = "merge", conflicts_with = "merge")]
    pub results: Option<PathBuf>,
    /// SUMO network of the runs (lane directions for along/cross-track errors, map plot);
    /// default: the net_path the runs' manifest.json records, relative to its folder.
    #[arg(long)]
    pub net: Option<PathBuf>,
    /// Geodetic origin LAT,LON,HEIGHT of a network without a projection.
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Warm-up excluded at the start of every vehicle (s).
    #[arg(long, default_value_t = ScoreParams::default().warmup_s)]
    pub warmup_s: f64,
    /// Merge these report.json files (e.g. the shards of a batch) instead of scoring.
    #[arg(long, num_args = 1.., value_name = "REPORT.json")]
    pub merge: Vec<PathBuf>,
    /// Output directory: report.json, report.md, plots/. One with contents is refused unless
    /// --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Write into an output directory with contents (the report's files are replaced, other
    /// files stay).
    #[arg(long)]
    pub force: bool,
    /// No plots (plots/ and the figures of report.html).
    #[arg(long)]
    pub no_plots: bool,
}

/// Runs `coopnav score`.
pub fn run(args: ScoreArgs) -> anyhow::Result<()> {
    check_output_dir(&args.out, args.force)?;
    if !args.merge.is_empty() {
        let r = merge_reports(&args.merge, &args.out)?;
        outln!(
            "merged {}: {} -> {}",
            plural(args.merge.len(), "report"),
            plural(r.runs.len(), "run"),
            args.out.join("report.json").display()
        )?;
        return Ok(());
    }
    let (Some(logs), Some(results)) = (args.logs, args.results) else {
        anyhow::bail!("--logs and --results are required (or --merge)");
    };
    let net = net_of_runs(&logs, args.net.as_deref())?;
    let origin = args
        .origin
        .as_deref()
        .map(super::emulate::parse_origin)
        .transpose()?;
    let map = MapInput::load(&net, origin)?;
    let params = ScoreParams {
        warmup_s: args.warmup_s,
        ..ScoreParams::default()
    };
    let r = score(&logs, &results, &map, params, &args.out, !args.no_plots)?;
    outln!(
        "scored {} -> {}",
        plural(r.runs.len(), "run"),
        args.out.join("report.json").display()
    )?;
    Ok(())
}
