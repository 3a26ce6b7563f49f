//! Argument parsing and dispatch. Each subcommand lives in its own file and is one library call;
//! every error is printed as one line and exits with code 2.
use clap::{Parser, Subcommand};

/// `print!` to standard output, returning the write error instead of panicking: a closed pipe
/// (`coopnav ... | head -1`) then ends the command quietly in [`main`], as ripgrep does.
macro_rules! out {
    ($($t:tt)*) => {
        $crate::cli::write_stdout(format_args!($($t)*))
    };
}

/// `println!` with the error returned, as [`out!`].
macro_rules! outln {
    ($($t:tt)*) => {
        $crate::cli::write_stdout(format_args!("{}\n", format_args!($($t)*)))
    };
}

mod batch;
mod config;
mod emulate;
mod inspect;
mod plot;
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
    /// Plot one method's GNSS diagnostics per vehicle: skyplot, DOP and satellites, residuals.
    Plot(plot::PlotArgs),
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
/// The result files of `run` and `batch`: plots are made when scoring.
fn result_outputs(
    kinds: &[coopnav::output::OutputKind],
) -> anyhow::Result<coopnav::output::OutputSet> {
    if kinds.contains(&coopnav::output::OutputKind::Plots) {
        anyhow::bail!(
            "--outputs: plots are made by `coopnav score` and `coopnav reproduce`, not per run"
        );
    }
    Ok(coopnav::output::OutputSet::from_kinds(kinds))
}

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
        // The reader of our standard output has gone (`| head`): nothing more is wanted, and
        // that is not a failure.
        Err(e) if is_broken_pipe(&e) => 0,
        Err(e) => {
            eprintln!("coopnav: error: {}", escape_control(&error_line(&e)));
            2
        }
    }
}

/// Writes formatted text to standard output (see [`out!`]).
pub(crate) fn write_stdout(args: std::fmt::Arguments) -> anyhow::Result<()> {
    use std::io::Write;
    std::io::stdout()
        .lock()
        .write_fmt(args)
        .map_err(|e| anyhow::Error::new(e).context("writing to standard output"))
}

/// Whether an error is, at its root, a write to a closed pipe.
fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// A message with every control character escaped (`\r`, `\u{1b}`, ...), so that text
/// echoed from an input file can neither split the one-line message nor drive the terminal.
pub(crate) fn escape_control(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Emulate(args) => emulate::run(args),
        Command::Inspect(a) => inspect::run(&a),
        Command::Spp(args) => spp::run(args),
        Command::Config(a) => config::run(a),
        Command::Run(a) => run::run(a),
        Command::Score(a) => score::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Batch(a) => batch::run(a),
    }
}
