//! `coopnav inspect FILE`: a summary of a SUMO network or FCD trace, told apart by the root
//! element (`<net>` or `<fcd-export>`).
use anyhow::Context;
use coopnav::sumo;
use std::path::PathBuf;

/// Arguments of `coopnav inspect`.
#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// A SUMO network (.net.xml[.gz]) or FCD trace (.xml[.gz]).
    pub file: PathBuf,
}

/// Prints the summary of the file to stdout.
pub fn run(args: &InspectArgs) -> anyhow::Result<()> {
    let path = &args.file;
    let reader = coopnav::util::open_maybe_gz(path)
        .with_context(|| format!("cannot open {}", path.display()))?;
    let kind = sumo::file_kind(reader, &path.display().to_string())?;
    match kind {
        sumo::FileKind::Net => {
            let map = sumo::read_net(path)?;
            out!("{}", sumo::NetSummary::of(&map, None))?;
        }
        sumo::FileKind::Fcd => {
            let size = std::fs::metadata(path)
                .with_context(|| format!("cannot read the size of {}", path.display()))?
                .len();
            let t0 = std::time::Instant::now();
            let traj = sumo::read_fcd(path)?;
            let dt = t0.elapsed().as_secs_f64();
            let mut s = sumo::TraceSummary::of(&traj);
            s.file_size_bytes = Some(size);
            s.import_s = Some(dt);
            out!("{s}")?;
        }
    }
    Ok(())
}
