//! Orchestration of the whole chain, as the CLI calls it: emulate -> run -> score, batches of
//! stored runs (resumable, shardable) and `reproduce` (the paper's experiment end to end).
//!
//! No maths here: this module reads inputs, calls [`crate::gnss::emulator`],
//! [`crate::estimate`], [`crate::output`] and [`crate::score`], and lays the files out:
//!
//! ```text
//! LOGS/RUN/        a run: obs/*.obs (RINEX OBS per vehicle), nav.rnx, [truth/], [manifest.json]
//! RESULTS/RUN/METHOD/   results of one method on one run (see crate::output::results);
//!                  run.json is written last, atomically: a directory with it is complete
//! OUT/report.json, report.md, plots/   the scored report
//! ```
//!
//! A run directory is any directory with an `obs/` directory and a `nav.rnx` (or
//! `nav.rnx.gz`) file: an `emulate` output, or a user's own RINEX set (no truth: it can be run
//! but not scored). Its id is the directory's name.
//!
//! Every result is a pure function of its inputs and seeds: work is spread over threads
//! (rayon) by (run, method) job, and each job writes its own files, so the bytes do not depend
//! on the thread count (only the wall times in `run.json` and `report.json` do).
mod batch;
mod emulate;
mod logs;
mod plot;
mod reproduce;
mod run;
mod scoring;

pub use batch::*;
pub use emulate::*;
pub use logs::*;
pub use plot::*;
pub use reproduce::*;
pub use run::*;
pub use scoring::*;

use crate::estimate::{EstimateError, Method};
use crate::frames::{Geodetic, NetProjection};
use crate::map::RoadMap;
use crate::output::OutputError;
use crate::score::ScoreError;
use std::path::{Path, PathBuf};

/// Errors of the pipeline.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// An input file or directory is missing or unusable.
    #[error("{}: {message}", path.display())]
    Input {
        /// The file or directory.
        path: PathBuf,
        /// What is wrong and what was expected.
        message: String,
    },
    /// An output directory exists, is not empty and would be overwritten.
    #[error(
        "{}: output directory exists and is not empty; pass --force to replace its contents{note}",
        path.display()
    )]
    OutputExists {
        /// The directory.
        path: PathBuf,
        /// More about the refusal (empty, or starting with a space).
        note: String,
    },
    /// A complete result of a batch was made with another configuration than the one given.
    #[error(
        "{}: complete result of another configuration, outputs or satellite systems (its \
         run.json); pass --force to \
         recompute it, or give another --out",
        path.display()
    )]
    ConfigurationChanged {
        /// The results directory.
        path: PathBuf,
    },
    /// A file could not be written or removed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// An estimator failed on a run.
    #[error("{} with method {method}: {source}", run.display())]
    Estimate {
        /// The run directory.
        run: PathBuf,
        /// The method.
        method: String,
        /// The estimator's error.
        source: EstimateError,
    },
    /// Writing results failed.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// Scoring failed.
    #[error(transparent)]
    Score(#[from] ScoreError),
    /// Some jobs of a batch failed (the others were completed).
    #[error("{failed} of {total} jobs failed; first: {first}")]
    Batch {
        /// Failed jobs.
        failed: usize,
        /// Jobs attempted.
        total: usize,
        /// The first failure (in job order).
        first: Box<PipelineError>,
    },
}

/// An [`PipelineError::Input`]; a message that already starts with the path (the readers'
/// errors name their file) does not get it twice.
fn input_err(path: &Path, message: impl Into<String>) -> PipelineError {
    let message = message.into();
    let prefix = format!("{}: ", path.display());
    let message = match message.strip_prefix(&prefix) {
        Some(rest) => rest.to_string(),
        None => message,
    };
    PipelineError::Input {
        path: path.to_path_buf(),
        message,
    }
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> PipelineError + '_ {
    move |source| PipelineError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Whether `dir` exists and has an entry (any file or directory, hidden ones included).
fn is_non_empty_dir(dir: &Path) -> Result<bool, PipelineError> {
    match std::fs::read_dir(dir) {
        Ok(mut rd) => Ok(rd.next().is_some()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
        Err(e) if dir.exists() && !dir.is_dir() => Err(input_err(
            dir,
            format!("{e}: the output path exists and is not a directory"),
        )),
        Err(e) => Err(io_err(dir)(e)),
    }
}

/// The rule of every command that writes an output directory (`emulate`, `run`, `batch`,
/// `reproduce`): an absent or empty directory is used; one with contents is refused unless
/// `force` ([`PipelineError::OutputExists`]); a path that is a file is refused.
pub fn check_output_dir(dir: &Path, force: bool) -> Result<(), PipelineError> {
    if is_non_empty_dir(dir)? && !force {
        return Err(PipelineError::OutputExists {
            path: dir.to_path_buf(),
            note: String::new(),
        });
    }
    Ok(())
}

/// Where progress goes: a progress bar, or `()` for none. Implementations must be cheap and
/// callable from several threads.
pub trait Progress: Sync {
    /// Sets the total amount of work (units of the caller's choice).
    fn set_total(&self, total: u64);
    /// Adds `n` finished units.
    fn inc(&self, n: u64);
    /// Shows what is being done.
    fn message(&self, _msg: &str) {}
}

impl Progress for () {
    fn set_total(&self, _total: u64) {}
    fn inc(&self, _n: u64) {}
}

impl Progress for indicatif::ProgressBar {
    fn set_total(&self, total: u64) {
        self.set_length(total);
    }
    fn inc(&self, n: u64) {
        indicatif::ProgressBar::inc(self, n);
    }
    fn message(&self, msg: &str) {
        self.set_message(msg.to_string());
    }
}

/// Rough relative CPU cost of each stage on the same run (emulation: `None`), so that a
/// progress bar over stages of very different length shows a truthful ETA. In proportion to
/// the estimator wall times (`run_time_s`) of `coopnav reproduce` on the shipped intersection,
/// rounded; the emulation costs about half an `spp` run.
pub(crate) fn stage_cost(stage: Option<Method>) -> u64 {
    match stage {
        None => 1,
        Some(Method::Spp | Method::Ekf) => 2,
        Some(Method::Static | Method::SmoothedStatic) => 14,
        Some(Method::Rbpf) => 54,
        Some(Method::RbpfPaper) => 78,
    }
}

/// Progress units per unit of [`stage_cost`]: fine enough that a job's share moves the bar
/// smoothly.
pub(crate) const COST_UNITS: u64 = 100;

/// One job's part of a shared progress bar: the job reports its own progress (`set_total`,
/// `inc`) and the bar moves by `units` over the whole job, in proportion; [`JobShare::finish`]
/// sends what is left (a job that stopped early).
pub(crate) struct JobShare<'a> {
    bar: &'a dyn Progress,
    units: u64,
    /// (job total, job done, units sent).
    state: std::sync::Mutex<(u64, u64, u64)>,
}

impl<'a> JobShare<'a> {
    fn new(bar: &'a dyn Progress, units: u64) -> JobShare<'a> {
        JobShare {
            bar,
            units,
            state: std::sync::Mutex::new((0, 0, 0)),
        }
    }

    fn finish(&self) {
        let mut st = self.state.lock().unwrap_or_else(|e| e.into_inner());
        if st.2 < self.units {
            self.bar.inc(self.units - st.2);
            st.2 = self.units;
        }
    }
}

impl Progress for JobShare<'_> {
    fn set_total(&self, total: u64) {
        self.state.lock().unwrap_or_else(|e| e.into_inner()).0 = total;
    }
    fn inc(&self, n: u64) {
        let mut st = self.state.lock().unwrap_or_else(|e| e.into_inner());
        st.1 += n;
        let due = if st.0 == 0 {
            0
        } else {
            (self.units as u128 * st.1.min(st.0) as u128 / st.0 as u128) as u64
        };
        if due > st.2 {
            self.bar.inc(due - st.2);
            st.2 = due;
        }
    }
}

/// A road map with the projection of its net coordinates.
#[derive(Debug, Clone)]
pub struct MapInput {
    /// The network file.
    pub path: PathBuf,
    /// The lanes.
    pub map: RoadMap,
    /// Net coordinates <-> geodetic.
    pub proj: NetProjection,
}

impl MapInput {
    /// Reads a SUMO network; `origin` anchors networks without a projection (default
    /// [`crate::frames::DEFAULT_ORIGIN`], as `coopnav emulate` uses).
    pub fn load(net: &Path, origin: Option<Geodetic>) -> Result<MapInput, PipelineError> {
        let map = crate::sumo::read_net(net).map_err(|e| input_err(net, e.to_string()))?;
        let proj = NetProjection::from_location(&map.location, origin)
            .map_err(|e| input_err(net, format!("the network's <location>: {e}")))?;
        Ok(MapInput {
            path: net.to_path_buf(),
            map,
            proj,
        })
    }
}

/// `path` as a path relative to the directory `base` (both made absolute, through their
/// deepest existing ancestor with symlinks resolved), so that a run directory and its inputs
/// can move together; `path` made absolute when they share no root.
pub fn relative_path(path: &Path, base: &Path) -> PathBuf {
    fn absolute(p: &Path) -> PathBuf {
        let p = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        let mut existing = p.as_path();
        let mut rest = Vec::new();
        loop {
            if let Ok(c) = existing.canonicalize() {
                let mut out = c;
                out.extend(rest.iter().rev());
                return out;
            }
            match (existing.parent(), existing.file_name()) {
                (Some(parent), Some(name)) => {
                    rest.push(name.to_os_string());
                    existing = parent;
                }
                _ => return p,
            }
        }
    }
    use std::path::Component;
    let (p, b) = (absolute(path), absolute(base));
    let pc: Vec<Component> = p.components().collect();
    let bc: Vec<Component> = b.components().collect();
    let common = pc.iter().zip(&bc).take_while(|(x, y)| x == y).count();
    if common <= 1 {
        return p; // nothing shared but the root: the absolute path reads better
    }
    let mut out = PathBuf::new();
    for _ in common..bc.len() {
        out.push("..");
    }
    out.extend(&pc[common..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_lead_from_the_base_to_the_file() {
        let tmp = tempfile::tempdir().unwrap();
        let t = tmp.path();
        std::fs::create_dir_all(t.join("maps")).unwrap();
        std::fs::write(t.join("maps/a.net.xml"), "").unwrap();
        // The base need not exist yet (an output directory about to be written).
        let rel = relative_path(&t.join("maps/a.net.xml"), &t.join("logs/run1"));
        assert_eq!(rel, Path::new("../../maps/a.net.xml"));
        assert!(t.join("logs/run1").join(&rel).components().count() > 0);
        let rel = relative_path(&t.join("maps/a.net.xml"), t);
        assert_eq!(rel, Path::new("maps/a.net.xml"));
    }

    #[test]
    fn input_errors_name_the_path_once() {
        let e = input_err(Path::new("a/b.xml"), "a/b.xml: No such file");
        assert_eq!(e.to_string(), "a/b.xml: No such file");
        let e = input_err(Path::new("a/b.xml"), "bad");
        assert_eq!(e.to_string(), "a/b.xml: bad");
    }
}
