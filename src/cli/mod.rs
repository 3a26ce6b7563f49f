//! Argument parsing and dispatch. Each subcommand lives in its own file and is one library call;
//! every error is printed as one line and exits with code 2.
use clap::{Parser, Subcommand};

mod batch;
mod config;
mod emulate;
mod inspect;
mod reproduce;
mod run;
mod score;
mod spp;

/// Lane-level GNSS by cooperation between connected vehicles.
#[derive(Debug, Parser)]
#[command(name = "coopnav", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the version (placeholder until subcommands land).
    Version,
    /// Emulate the GNSS logs of a SUMO trace: RINEX OBS per vehicle, NAV, truth, manifest.
    Emulate(emulate::EmulateArgs),
    /// Summarise a SUMO network (.net.xml[.gz]) or FCD trace.
    Inspect(inspect::InspectArgs),
    /// Single-point positioning of a RINEX observation file with a navigation file (CSV out).
    Spp(spp::SppArgs),
    /// Show (`--print`) or check (`--config FILE`) the estimator configuration.
    Config(config::ConfigArgs),
    /// Run one estimator over a stored run (RINEX logs + map) and write its results.
    Run(run::RunArgs),
    /// Score results against the ground truth (report.json, report.md, plots), or merge reports.
    Score(score::ScoreArgs),
    /// The paper's experiment end to end: emulate, run every method, score, print Table 2.
    Reproduce(reproduce::ReproduceArgs),
    /// Run methods over a directory of stored runs: parallel, resumable, shardable.
    Batch(batch::BatchArgs),
}

/// A progress bar on stderr with `template`; hidden when `quiet` or stderr is not a terminal.
fn progress_bar(quiet: bool, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let b = indicatif::ProgressBar::new(0);
    b.set_style(indicatif::ProgressStyle::with_template(template).expect("valid template"));
    b
}

/// `n` and the noun, plural unless `n` is 1: `1 run`, `2 runs`.
fn plural(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("{n} {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The error and its causes as one line, each cause once: errors that already print their
/// cause (`PATH: CAUSE`) do not get it appended a second time.
fn error_line(e: &anyhow::Error) -> String {
    let mut line = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !line.contains(&c) {
            line.push_str(": ");
            line.push_str(&c);
        }
    }
    line
}

/// Runs the command line and returns the process exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    match run(cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("coopnav: error: {}", error_line(&e));
            2
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Version => {
            println!("coopnav {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        Command::Emulate(args) => emulate::run(args),
        Command::Inspect(a) => inspect::run(&a),
        Command::Spp(args) => spp::run(args),
        Command::Config(a) => config::run(a),
        Command::Run(a) => run::run(a),
        Command::Score(a) => score::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Batch(a) => batch::run(a),
    }
}
