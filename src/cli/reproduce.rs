//! `coopnav reproduce`: the paper's experiment from the shipped maps and traces (emulate both
//! paper presets for N seeds, run every method, score), and the paper's Table 2 beside
//! coopnav's numbers.
use super::{plural, progress_bar};
use coopnav::estimate::Method;
use coopnav::output::{OutputKind, OutputSet};
use coopnav::pipeline::{reproduce, ReproduceOptions, ScenarioInput, DEFAULT_SEEDS, PAPER_PRESETS};
use coopnav::score::{paper_table2, render_suite_text, Report};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `coopnav reproduce`.
#[derive(Debug, clap::Args)]
pub struct ReproduceArgs {
    /// Shipped scenarios, comma-separated, or `all` (maps/NAME.net.xml +
    /// traces/NAME.fcd.xml[.gz]; sumo/README.md describes each). Several run as one job, each
    /// into OUT/NAME/, with the scenario × preset × method matrix in OUT/report.json.
    #[arg(long, value_delimiter = ',', default_value = "intersection", value_parser = scenario_name, conflicts_with_all = ["net", "fcd"])]
    pub scenario: Vec<String>,
    /// Your own SUMO network (with --fcd) instead of a shipped scenario.
    #[arg(long, requires = "fcd")]
    pub net: Option<PathBuf>,
    /// Your own SUMO FCD trace on --net.
    #[arg(long, requires = "net")]
    pub fcd: Option<PathBuf>,
    /// Emulator presets (noise models), comma-separated: `coopnav emulate --help` lists them.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "paper-multipath-free,paper-multipath"
    )]
    pub presets: Vec<String>,
    /// Monte-Carlo seeds per noise model (1..=N).
    #[arg(long, default_value_t = DEFAULT_SEEDS)]
    pub seeds: u64,
    /// Comma-separated methods (hyphens or underscores).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "spp,ekf,static,smoothed_static,rbpf,rbpf_paper"
    )]
    pub methods: Vec<Method>,
    /// Files to write, comma-separated: csv (the estimates, which scoring reads), plots (the
    /// report's), mcap (one MCAP per vehicle and run, for Foxglove), tum (TUM trajectories).
    /// The default keeps the disk use small; `coopnav run` on a run in OUT/logs/ writes the
    /// MCAP of one run.
    #[arg(long, value_delimiter = ',', default_value = "csv,plots")]
    pub outputs: Vec<OutputKind>,
    /// Estimator configuration (TOML).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Geodetic origin LAT,LON,HEIGHT of a network without a projection.
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Output directory.
    #[arg(long, default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Start again: remove the outputs of an earlier reproduce in --out (logs/, results/,
    /// plots/, the reports, reproduce.json) instead of resuming it.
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

/// The shipped scenarios (`sumo/` builds them): the tuning set `intersection` and `grid`, and
/// the held-out rest.
pub const SHIPPED_SCENARIOS: [&str; 7] = [
    "intersection",
    "grid",
    "curved",
    "multilane",
    "skewed",
    "motorway",
    "city",
];

pub use coopnav::score::PAPER_SCENARIO;

/// A `--scenario` value: a shipped scenario's name or `all`.
fn scenario_name(s: &str) -> Result<String, String> {
    if s == "all" || SHIPPED_SCENARIOS.contains(&s) {
        Ok(s.to_string())
    } else {
        Err(format!(
            "not a shipped scenario (one of {}, or all)",
            SHIPPED_SCENARIOS.join(", ")
        ))
    }
}

/// How a method's row is labelled: what it is configured as.
fn row_label(m: &str) -> &'static str {
    match m.parse::<Method>() {
        Ok(Method::Rbpf) => "coopnav defaults",
        Ok(Method::RbpfPaper) => "paper-faithful",
        Ok(_) => "baseline",
        Err(_) => "",
    }
}

/// The paper's figure for a method's row: the paper's RBPF stands beside `rbpf_paper`, the
/// method configured as the paper's (and truth-seeded like it), not beside `rbpf`.
fn paper_figure(noise_model: &str, m: &str) -> Option<f64> {
    let paper_name = match m.parse::<Method>() {
        Ok(Method::RbpfPaper) => "rbpf",
        Ok(Method::Rbpf) => return None,
        _ => m,
    };
    paper_table2(noise_model, paper_name)
}

/// coopnav's horizontal RMS per (noise model, method), with the paper's Table 2 beside it when
/// `paper` (the paper's scenario), and each method's consistency, as text for the terminal.
/// Over several seeds a cell is mean ± std; over one it is the one value.
pub fn table2(r: &Report, paper: bool) -> String {
    let mut s = String::new();
    let cell = |nm: &str, m: &str| r.row(nm, m);
    let seeds = r.seeds.len();
    let over = if seeds == 1 {
        "one seed".to_string()
    } else {
        format!("mean ± std over {seeds} seeds")
    };
    let title = if paper {
        format!("the paper's Table 2 beside coopnav ({over})")
    } else {
        format!("coopnav ({over})")
    };
    let _ = writeln!(s, "Horizontal RMS error (m) on {}: {title}", r.scenario);
    let (pw, ow) = (if paper { 7 } else { 0 }, if seeds == 1 { 7 } else { 13 });
    let cells = pw + usize::from(paper) + ow + 1 + 7;
    let block = cells.max("multipath included".len());
    let head = |paper_h: &str| {
        let p = if paper {
            format!("{paper_h:>pw$} ")
        } else {
            String::new()
        };
        format!(
            "{:>block$}",
            format!("{p}{:>ow$} {:>7}", "coopnav", "in 95%")
        )
    };
    let _ = writeln!(
        s,
        "{:<16} {:<16} | {} | {}",
        "",
        "",
        head("paper"),
        head("paper")
    );
    let _ = writeln!(
        s,
        "{:<16} {:<16} | {:^block$} | {:^block$}",
        "method", "configured as", "multipath free", "multipath included"
    );
    let _ = writeln!(s, "{}", "-".repeat(16 + 1 + 16 + 3 + block + 3 + block));
    let mut methods: Vec<&str> = r.results.iter().map(|x| x.method.as_str()).collect();
    methods.sort_by_key(|m| coopnav::score::method_rank(m));
    methods.dedup();
    for m in methods {
        let mut line = format!("{m:<16} {:<16}", row_label(m));
        for nm in PAPER_PRESETS {
            let row = cell(nm, m);
            let ours = row
                .and_then(|x| x.horizontal_rms_m)
                .map_or("–".to_string(), |v| {
                    if seeds == 1 {
                        format!("{:.2}", v.mean)
                    } else {
                        format!("{:.2} ± {:.2}", v.mean, v.std)
                    }
                });
            let cons = row
                .and_then(|x| x.consistency_95)
                .map_or("–".to_string(), |v| format!("{:.0}%", 100.0 * v.mean));
            let p = if paper {
                let v = paper_figure(nm, m).map_or("–".to_string(), |v| format!("{v:.2}"));
                format!("{v:>pw$} ")
            } else {
                String::new()
            };
            let _ = write!(line, " | {:>block$}", format!("{p}{ours:>ow$} {cons:>7}"));
        }
        let _ = writeln!(s, "{line}");
    }
    if paper {
        let _ = writeln!(
            s,
            "(paper: Shen, Zhao, Sun, Table 2; its RBPF is truth-seeded and configured as \
             rbpf_paper, so its figure stands on that row; the paper's vehicles drove at a \
             constant 2 m/s, these brake to yield at the junction, which the paper's \
             sigma_ax^2 = 1 m^2/s^4 cannot follow: see the README)"
        );
    }
    let _ = writeln!(
        s,
        "('in 95%': share of epochs with the truth inside the 95 % ellipse; 'coopnav defaults': \
         `coopnav config --print`; 'paper-faithful': `coopnav config --paper`)"
    );
    s
}

/// Runs `coopnav reproduce`.
pub fn run(args: ReproduceArgs) -> anyhow::Result<()> {
    let shipped_scenario = args.net.is_none();
    let scenarios = match (args.net, args.fcd) {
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
            vec![ScenarioInput {
                name,
                net: n,
                fcd: f,
            }]
        }
        _ => {
            let names: Vec<&str> = if args.scenario.iter().any(|s| s == "all") {
                SHIPPED_SCENARIOS.to_vec()
            } else {
                args.scenario.iter().map(String::as_str).collect()
            };
            let mut v = Vec::new();
            for name in names {
                let (net, fcd) = shipped(name)?;
                v.push(ScenarioInput {
                    name: name.to_string(),
                    net,
                    fcd,
                });
            }
            v
        }
    };
    let config = super::config::load(args.config.as_ref())?;
    let origin = args
        .origin
        .as_deref()
        .map(super::emulate::parse_origin)
        .transpose()?;
    let opts = ReproduceOptions {
        scenarios,
        origin,
        seeds: args.seeds,
        presets: args.presets,
        methods: args.methods,
        config,
        outputs: OutputSet::from_kinds(&args.outputs),
        out: args.out.clone(),
        force: args.force,
    };
    let bar = progress_bar(
        args.quiet,
        "{msg} {bar:40} {percent:>3}% of the work, {elapsed} elapsed, ETA {eta}",
    );
    let t = std::time::Instant::now();
    let s = reproduce(&opts, &bar)?;
    bar.finish_and_clear();
    let paper_presets = opts.presets.iter().map(String::as_str).eq(PAPER_PRESETS);
    match s.reports.as_slice() {
        [one] if paper_presets => {
            let paper = shipped_scenario && one.scenario == PAPER_SCENARIO;
            out!("{}", table2(one, paper))?;
        }
        _ => out!("{}", render_suite_text(&s.suite))?,
    }
    if s.runs_reused + s.jobs_reused > 0 {
        outln!(
            "resumed: reused {} of {} and {} of {} from an earlier reproduce in {}",
            s.runs_reused,
            plural(s.runs, "emulated run"),
            s.jobs_reused,
            plural(s.jobs, "(run, method) job"),
            args.out.display()
        )?;
    }
    let layout = if s.reports.len() == 1 {
        "report.json, report.md, plots/, logs/, results/"
    } else {
        "report.json and report.md of the suite; per scenario NAME/ with its report, plots, logs and results"
    };
    outln!(
        "{} x {} = {} in {:.1} s -> {} ({layout})",
        plural(s.runs, "run"),
        plural(opts.methods.len(), "method"),
        plural(s.jobs, "job"),
        t.elapsed().as_secs_f64(),
        args.out.display()
    )?;
    Ok(())
}
