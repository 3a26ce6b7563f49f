//! `coopnav run --logs DIR --net NET --method ID [--config FILE] --out DIR`: one estimator over
//! a stored run (an emulate output or a user's RINEX set), written as a results directory.
use super::progress_bar;
use anyhow::Context as _;
use coopnav::estimate::Method;
use coopnav::output::OutputKind;
use coopnav::pipeline::{run_loaded, MapInput, RunLogs};
use std::path::PathBuf;

/// Arguments of `coopnav run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Run directory: obs/*.obs (RINEX OBS per vehicle) and nav.rnx; truth/ if emulated.
    #[arg(long)]
    pub logs: PathBuf,
    /// SUMO network (.net.xml[.gz]) the vehicles drive on.
    #[arg(long)]
    pub net: PathBuf,
    /// Method: spp, ekf, static, smoothed_static, rbpf or rbpf_paper (hyphens or underscores;
    /// rbpf_paper reads the truth's common biases at the first epoch from DIR/truth).
    #[arg(long)]
    pub method: Method,
    /// Estimator configuration (TOML; `coopnav config --print` shows the defaults).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Satellite systems the estimators use: G (GPS), E (Galileo) or GE. Default: every
    /// system that both the observation files and the navigation file carry (as `coopnav
    /// spp`). With GE a vehicle's filter adds a Galileo-minus-GPS inter-system bias state;
    /// with G a mixed log gives exactly the results of its GPS-only twin.
    #[arg(long, value_parser = coopnav::gnss::Systems::parse)]
    pub systems: Option<coopnav::gnss::Systems>,
    /// Results directory (created). One with contents is refused unless --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Write into a results directory with contents: the files of an earlier result are
    /// replaced (its run.json first goes, so an interruption leaves it incomplete, never
    /// mixed); other files stay.
    #[arg(long)]
    pub force: bool,
    /// Geodetic origin LAT,LON,HEIGHT of a network without a projection (as given to
    /// `coopnav emulate`).
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Result files to write, comma-separated: csv (estimates.csv and common_bias.csv, what
    /// `score` reads), mcap (one MCAP per vehicle with its Foxglove layout), tum (one TUM
    /// trajectory per vehicle), diagnostics (per vehicle VEHICLE.diagnostics.csv and
    /// VEHICLE.dop.csv, and /diagnostics/* topics in the MCAP; `coopnav plot` draws them),
    /// geojson (tracks.geojson: estimate, truth and lanes for a web map). run.json is always
    /// written.
    #[arg(long, value_delimiter = ',', default_value = "csv,mcap,tum")]
    pub outputs: Vec<OutputKind>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `coopnav run`.
pub fn run(args: RunArgs) -> anyhow::Result<()> {
    coopnav::pipeline::check_output_dir(&args.out, args.force)?;
    let outputs = super::result_outputs(&args.outputs)?;
    let config = super::config::load(args.config.as_ref())?;
    let origin = args
        .origin
        .as_deref()
        .map(super::emulate::parse_origin)
        .transpose()?;
    let map = MapInput::load(&args.net, origin)?;
    let mut logs = RunLogs::load(&args.logs).context("--logs")?;
    logs.select_systems(args.systems).context("--systems")?;
    let nav_path = ["nav.rnx", "nav.rnx.gz"]
        .iter()
        .map(|n| args.logs.join(n))
        .find(|p| p.is_file())
        .unwrap_or_else(|| args.logs.join("nav.rnx"));
    let obs = super::spp::ObsCheck {
        coverage: logs.coverage.finish(&logs.nav),
        spans: logs.obs.iter().filter_map(|f| f.span).collect(),
        gps_only: logs.obs.iter().all(|f| !f.galileo),
        dropped: logs.dropped_pseudorange_warnings(),
    };
    super::spp::check_coverage("run", obs, &args.logs.join("obs"), &logs.nav, &nav_path)?;
    let bar = progress_bar(args.quiet, "{msg} {bar:40} {pos}/{len} epochs, ETA {eta}");
    bar.set_message(args.method.to_string());
    let s = run_loaded(&logs, &map, args.method, &config, &args.out, outputs, &bar)?;
    bar.finish_and_clear();
    outln!(
        "{}: {} epochs, {} vehicle estimates in {:.2} s ({:.0} epochs/s) -> {}",
        s.method,
        s.epochs,
        s.vehicle_estimates,
        s.run_time_s,
        s.epochs_per_s(),
        args.out.display()
    )?;
    Ok(())
}
