//! `coopnav plot --results DIR --out DIR [--logs RUN] [--vehicle ID ...]`: the GNSS
//! diagnostics plots (skyplot, DOP and satellite counts, residuals per satellite) of one
//! method's results written with `--outputs ...,diagnostics`.
use std::path::PathBuf;

/// Arguments of `coopnav plot`.
#[derive(Debug, clap::Args)]
pub struct PlotArgs {
    /// Results directory of one method on one run (RESULTS/RUN/METHOD), written by
    /// `coopnav run --outputs ...,diagnostics`.
    #[arg(long)]
    pub results: PathBuf,
    /// The run directory the results were made from: its truth/multipath.csv colours the
    /// skyplot by LOS/NLOS and marks NLOS residuals.
    #[arg(long)]
    pub logs: Option<PathBuf>,
    /// Vehicles to plot (repeat or comma-separate); default every vehicle with diagnostics.
    #[arg(long, value_delimiter = ',')]
    pub vehicle: Vec<String>,
    /// Directory for the plots (created). One with contents is refused unless --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Write into a directory with contents (plots of the same names are replaced).
    #[arg(long)]
    pub force: bool,
}

/// Runs `coopnav plot`.
pub fn run(args: PlotArgs) -> anyhow::Result<()> {
    coopnav::pipeline::check_output_dir(&args.out, args.force)?;
    let files = coopnav::pipeline::plot_diagnostics(
        &args.results,
        args.logs.as_deref(),
        &args.vehicle,
        &args.out,
    )?;
    outln!(
        "{} -> {}",
        super::plural(files.len(), "plot file"),
        args.out.display()
    )?;
    Ok(())
}
