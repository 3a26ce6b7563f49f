//! `coopnav reproduce`: the paper's experiment from the shipped maps and traces (emulate both
//! paper presets for N seeds, run every method, score), and the paper's Table 2 beside
//! coopnav's numbers.
use super::progress_bar;
use coopnav::pipeline::{reproduce, ReproduceOptions, DEFAULT_SEEDS, PAPER_PRESETS};
use coopnav::score::{Report, PAPER_TABLE2};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `coopnav reproduce`.
#[derive(Debug, clap::Args)]
pub struct ReproduceArgs {
    /// Shipped scenario (maps/NAME.net.xml + traces/NAME.fcd.xml[.gz]).
    #[arg(long, default_value = "intersection", value_parser = ["intersection", "grid", "curved"], conflicts_with_all = ["net", "fcd"])]
    pub scenario: String,
    /// Your own SUMO network (with --fcd) instead of a shipped scenario.
    #[arg(long, requires = "fcd")]
    pub net: Option<PathBuf>,
    /// Your own SUMO FCD trace on --net.
    #[arg(long, requires = "net")]
    pub fcd: Option<PathBuf>,
    /// Monte-Carlo seeds per noise model (1..=N).
    #[arg(long, default_value_t = DEFAULT_SEEDS)]
    pub seeds: u64,
    /// Comma-separated methods.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "spp,ekf,static,smoothed_static,rbpf,rbpf_paper"
    )]
    pub methods: Vec<String>,
    /// Estimator configuration (TOML).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Geodetic origin LAT,LON,HEIGHT of a network without a projection.
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Output directory.
    #[arg(long, default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Replace the outputs of an earlier reproduce in --out.
    #[arg(long)]
    pub force: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The shipped files of a scenario, relative to the crate root or the working directory.
fn shipped(name: &str) -> anyhow::Result<(PathBuf, PathBuf)> {
    let roots = [
        PathBuf::from("."),
        PathBuf::from(env!("CARGO_MANIFEST_DIR")),
    ];
    for root in &roots {
        let net = root.join("maps").join(format!("{name}.net.xml"));
        for fcd in [format!("{name}.fcd.xml"), format!("{name}.fcd.xml.gz")] {
            let fcd = root.join("traces").join(fcd);
            if net.is_file() && fcd.is_file() {
                return Ok((net, fcd));
            }
        }
    }
    anyhow::bail!(
        "maps/{name}.net.xml and traces/{name}.fcd.xml[.gz] not found here or in {}: \
         run from the coopnav checkout, or pass --net and --fcd",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// The paper's Table 2 beside coopnav's horizontal RMS (mean ± std over runs), and each
/// method's consistency, as text for the terminal.
pub fn table2(r: &Report) -> String {
    let mut s = String::new();
    let cell = |nm: &str, m: &str| {
        r.results
            .iter()
            .find(|x| x.noise_model == nm && x.method == m)
    };
    let _ = writeln!(
        s,
        "Horizontal RMS error (m): the paper's Table 2 beside coopnav (mean ± std over {} seeds)",
        r.seeds.len()
    );
    let _ = writeln!(
        s,
        "{:<16} | {:>7} {:>15} {:>7} | {:>7} {:>15} {:>7}",
        "", "paper", "coopnav", "in 95%", "paper", "coopnav", "in 95%"
    );
    let _ = writeln!(
        s,
        "{:<16} | {:^31} | {:^31}",
        "method", "multipath free", "multipath included"
    );
    let _ = writeln!(s, "{}", "-".repeat(16 + 3 + 31 + 3 + 31));
    let mut methods: Vec<&str> = r.results.iter().map(|x| x.method.as_str()).collect();
    methods.sort_by_key(|m| coopnav::score::method_rank(m));
    methods.dedup();
    for m in methods {
        let mut line = format!("{m:<16}");
        for nm in PAPER_PRESETS {
            let paper = PAPER_TABLE2
                .iter()
                .find(|(n, mm, _)| *n == nm && *mm == m)
                .map_or("–".to_string(), |(_, _, v)| format!("{v:.2}"));
            let row = cell(nm, m);
            let ours = row
                .and_then(|x| x.horizontal_rms_m)
                .map_or("–".to_string(), |v| {
                    format!("{:.2} ± {:.2}", v.mean, v.std)
                });
            let cons = row
                .and_then(|x| x.consistency_95)
                .map_or("–".to_string(), |v| format!("{:.0}%", 100.0 * v.mean));
            let _ = write!(line, " | {paper:>7} {ours:>15} {cons:>7}");
        }
        let _ = writeln!(s, "{line}");
    }
    let _ = writeln!(
        s,
        "(paper: Shen, Zhao, Sun, Table 2; its RBPF is truth-seeded like rbpf_paper; \
         'in 95%': share of epochs with the truth inside the 95 % ellipse)"
    );
    s
}

/// Runs `coopnav reproduce`.
pub fn run(args: ReproduceArgs) -> anyhow::Result<()> {
    let (scenario, net, fcd) = match (args.net, args.fcd) {
        (Some(n), Some(f)) => {
            let name = n
                .file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let name = name
                .strip_suffix(".gz")
                .unwrap_or(&name)
                .trim_end_matches(".xml")
                .trim_end_matches(".net")
                .to_string();
            (name, n, f)
        }
        _ => {
            let (n, f) = shipped(&args.scenario)?;
            (args.scenario.clone(), n, f)
        }
    };
    let config = super::config::load(args.config.as_ref())?;
    let origin = args
        .origin
        .as_deref()
        .map(super::emulate::parse_origin)
        .transpose()?;
    let opts = ReproduceOptions {
        scenario,
        net,
        fcd,
        origin,
        seeds: args.seeds,
        presets: PAPER_PRESETS.iter().map(|s| s.to_string()).collect(),
        methods: args.methods,
        config,
        out: args.out.clone(),
        force: args.force,
    };
    let bar = progress_bar(
        args.quiet,
        "{msg} {bar:40} {pos}/{len} tasks, {elapsed} elapsed, ETA {eta}",
    );
    let t = std::time::Instant::now();
    let report = reproduce(&opts, &bar)?;
    bar.finish_and_clear();
    out!("{}", table2(&report))?;
    outln!(
        "{} runs in {:.1} s -> {} (report.json, report.md, plots/, logs/, results/)",
        report.runs.len(),
        t.elapsed().as_secs_f64(),
        args.out.display()
    )?;
    Ok(())
}
