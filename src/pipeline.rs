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
use crate::estimate::{self, Context, EstimateError, EstimatorConfig, Method};
use crate::frames::{Geodetic, GpsTime, NetProjection};
use crate::gnss::emulator::run_dir::write_run_dir;
use crate::gnss::emulator::{
    emulate_with_progress, synthetic_nav_for, EmulatorConfig, Manifest, PRESET_NAMES,
};
use crate::gnss::rinex::{read_nav, read_obs, write_nav, write_obs, ObsWriteOptions};
use crate::gnss::truth::{read_truth, Truth};
use crate::gnss::{NavData, ObsLog};
use crate::map::RoadMap;
use crate::output::{write_method_results, Collector, OutputError, RunInfo};
use crate::score::{self, Report, ReportMeta, ScoreError, ScoreParams};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The emulator presets of the paper's two noise models, in the paper's order.
pub const PAPER_PRESETS: [&str; 2] = [score::PAPER_MULTIPATH_FREE, score::PAPER_MULTIPATH];

/// Default number of Monte-Carlo seeds of `coopnav reproduce` per noise model.
pub const DEFAULT_SEEDS: u64 = 20;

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
        "{}: complete result of another configuration (its run.json); pass --force to \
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

/// Whether `dir` is the results root of an earlier batch, which a batch resumes: every entry
/// (hidden temporary ones aside) a run directory holding only directories named after methods
/// (`RUN/METHOD/`).
pub fn is_batch_root(dir: &Path) -> bool {
    fn visible_entries(dir: &Path) -> Option<Vec<std::fs::DirEntry>> {
        let rd = std::fs::read_dir(dir).ok()?;
        let mut v = Vec::new();
        for e in rd {
            let e = e.ok()?;
            if !e.file_name().to_string_lossy().starts_with('.') {
                v.push(e);
            }
        }
        Some(v)
    }
    let Some(runs) = visible_entries(dir) else {
        return false;
    };
    runs.iter().all(|r| {
        r.path().is_dir()
            && visible_entries(&r.path()).is_some_and(|ms| {
                ms.iter().all(|m| {
                    m.path().is_dir()
                        && estimate::METHODS.contains(&m.file_name().to_string_lossy().as_ref())
                })
            })
    })
}

/// Whether the complete results in `dir` were made with `config` (as `run.json` records it).
fn made_with(dir: &Path, method: Method, config: &EstimatorConfig) -> Result<bool, PipelineError> {
    let p = dir.join("run.json");
    let bytes = std::fs::read(&p).map_err(io_err(&p))?;
    let v: serde_json::Value = serde_json::from_slice(&bytes)
        .map_err(|e| input_err(&p, format!("not a coopnav run.json: {e}")))?;
    // Through text, as run.json was, so that both numbers are parsed alike.
    let text =
        serde_json::to_string(&method.effective_config(config)).expect("configuration serialises");
    let now: serde_json::Value = serde_json::from_str(&text).expect("own JSON parses");
    Ok(v.get("configuration") == Some(&now))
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

/// Whether `dir` looks like a run directory (`obs/` and `nav.rnx[.gz]`).
pub fn is_run_dir(dir: &Path) -> bool {
    dir.join("obs").is_dir() && nav_path(dir).is_some()
}

fn nav_path(dir: &Path) -> Option<PathBuf> {
    ["nav.rnx", "nav.rnx.gz"]
        .iter()
        .map(|n| dir.join(n))
        .find(|p| p.is_file())
}

/// Whether a file name in `obs/` is an observation file: `.obs`, `.rnx`, RINEX 2 `.YYo`,
/// optionally `.gz`; hidden files (temporary files of an interrupted writer) are not.
fn is_obs_name(name: &str) -> bool {
    if name.starts_with('.') {
        return false;
    }
    let n = name.to_ascii_lowercase();
    let n = n.strip_suffix(".gz").unwrap_or(&n);
    if n.ends_with(".obs") || n.ends_with(".rnx") {
        return true;
    }
    let b = n.as_bytes();
    b.len() > 4
        && b[b.len() - 4] == b'.'
        && b[b.len() - 3].is_ascii_digit()
        && b[b.len() - 2].is_ascii_digit()
        && b[b.len() - 1] == b'o'
}

/// One stored run, read into memory.
#[derive(Debug, Clone)]
pub struct RunLogs {
    /// The run directory.
    pub dir: PathBuf,
    /// Run id: the directory's name.
    pub id: String,
    /// Observation logs, in file-name order.
    pub logs: Vec<ObsLog>,
    /// Navigation data.
    pub nav: NavData,
    /// Ground truth, when the run has a `truth/` directory.
    pub truth: Option<Truth>,
    /// `manifest.json`, when the run is an emulate output.
    pub manifest: Option<Manifest>,
}

/// The id of a run directory: its name (`run` when it has none, e.g. `.`).
pub fn run_id(dir: &Path) -> String {
    dir.canonicalize()
        .ok()
        .as_deref()
        .unwrap_or(dir)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into())
}

impl RunLogs {
    /// Reads `dir/obs/*`, `dir/nav.rnx`, and `dir/truth/` and `dir/manifest.json` where present.
    /// A `dir` that is not a run directory is an error that says what a run directory holds,
    /// and names `coopnav batch` when `dir` holds run directories.
    pub fn load(dir: &Path) -> Result<RunLogs, PipelineError> {
        const WANT: &str = "expected a run directory holding obs/ (RINEX observation files) \
                            and nav.rnx, such as an emulate output";
        if !dir.exists() {
            return Err(input_err(dir, format!("no such directory: {WANT}")));
        }
        if !dir.is_dir() {
            return Err(input_err(
                dir,
                format!("is a file, not a directory: {WANT}"),
            ));
        }
        if !is_run_dir(dir) {
            let runs = find_runs(dir).map(|r| r.len()).unwrap_or(0);
            let more = if runs > 0 {
                format!(
                    "; it holds {runs} run director{}: use `coopnav batch --runs {}` for a \
                     folder of runs",
                    if runs == 1 { "y" } else { "ies" },
                    dir.display()
                )
            } else {
                String::new()
            };
            let missing = match (dir.join("obs").is_dir(), nav_path(dir).is_some()) {
                (false, false) => "has neither obs/ nor nav.rnx",
                (false, true) => "has no obs/ directory",
                _ => "has no nav.rnx",
            };
            return Err(input_err(dir, format!("{missing}: {WANT}{more}")));
        }
        let obs_dir = dir.join("obs");
        let rd = std::fs::read_dir(&obs_dir).map_err(|e| {
            input_err(
                &obs_dir,
                format!("{e}: expected a directory of RINEX observation files"),
            )
        })?;
        let mut files: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.is_file()
                    && p.file_name()
                        .is_some_and(|n| is_obs_name(&n.to_string_lossy()))
            })
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(input_err(
                &obs_dir,
                "no observation file (*.obs, *.rnx, *.YYo, optionally .gz)",
            ));
        }
        let logs: Vec<ObsLog> = files
            .par_iter()
            .map(|p| read_obs(p).map_err(|e| input_err(p, e.to_string())))
            .collect::<Result<_, _>>()?;
        let nav_file = nav_path(dir).ok_or_else(|| {
            input_err(dir, "no nav.rnx: expected the run's RINEX navigation file")
        })?;
        let nav = read_nav(&nav_file).map_err(|e| input_err(&nav_file, e.to_string()))?;
        let truth_dir = dir.join("truth");
        let truth = if truth_dir.is_dir() {
            Some(read_truth(&truth_dir).map_err(|e| input_err(&truth_dir, e.to_string()))?)
        } else {
            None
        };
        let mp = dir.join("manifest.json");
        let manifest = if mp.is_file() {
            let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
            Some(
                serde_json::from_slice::<Manifest>(&bytes)
                    .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?,
            )
        } else {
            None
        };
        Ok(RunLogs {
            dir: dir.to_path_buf(),
            id: run_id(dir),
            logs,
            nav,
            truth,
            manifest,
        })
    }
}

/// The true common bias of every satellite at the first truth epoch at or after `t0` (1 ms
/// tolerance): what `rbpf_paper` seeds its particles from (PRN -> m).
pub fn truth_common_bias_at(truth: &Truth, t0: &GpsTime) -> BTreeMap<u8, f64> {
    let first = truth
        .common_bias
        .iter()
        .filter(|c| c.time.diff_s(t0) > -1e-3)
        .map(|c| c.time)
        .min_by(|a, b| a.diff_s(b).total_cmp(&0.0));
    let Some(first) = first else {
        return BTreeMap::new();
    };
    truth
        .common_bias
        .iter()
        .filter(|c| c.time.diff_s(&first).abs() < 1e-3)
        .map(|c| (c.prn, c.common_m))
        .collect()
}

/// What one (run, method) job did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Run id.
    pub run: String,
    /// Method.
    pub method: Method,
    /// Group epochs processed.
    pub epochs: usize,
    /// Vehicle estimates written.
    pub vehicle_estimates: usize,
    /// Estimator wall time (s).
    pub run_time_s: f64,
    /// Files written.
    pub files: Vec<PathBuf>,
}

impl RunSummary {
    /// Group epochs per second of estimator wall time.
    pub fn epochs_per_s(&self) -> f64 {
        self.epochs as f64 / self.run_time_s.max(1e-9)
    }
}

/// Runs `method` over the run in `logs_dir` and writes its results directory `out_dir` (see
/// [`crate::output::results`]). `progress` counts epochs.
pub fn run_method(
    logs_dir: &Path,
    map: &MapInput,
    method: Method,
    config: &EstimatorConfig,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let logs = RunLogs::load(logs_dir)?;
    run_loaded(&logs, map, method, config, out_dir, progress)
}

/// [`run_method`] on a run already in memory.
pub fn run_loaded(
    logs: &RunLogs,
    map: &MapInput,
    method: Method,
    config: &EstimatorConfig,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let est_err = |source| PipelineError::Estimate {
        run: logs.dir.clone(),
        method: method.to_string(),
        source,
    };
    config.validate().map_err(|e| est_err(e.into()))?;
    if let Some(truth) = &logs.truth {
        check_truth_on_map(truth, &map.map).map_err(|m| input_err(&logs.dir, m))?;
    }
    let ground_m = (config.map.ground_height_m)
        .metres_or_else(|| estimate::auto_ground_height_m(&logs.logs, &logs.nav).unwrap_or(0.0));
    let ctx = Context::new(map.proj.clone(), &map.map, ground_m);
    let approx = (map.proj).net_to_geodetic([ctx.start_xy[0], ctx.start_xy[1], ground_m]);
    let epochs = estimate::input::group_epochs(&logs.logs, &logs.nav, &approx);
    if epochs.is_empty() {
        return Err(input_err(
            &logs.dir.join("obs"),
            "no usable observation epoch",
        ));
    }
    let truth_bias = if method.needs_truth(config) {
        let truth = logs.truth.as_ref().ok_or_else(|| {
            input_err(
                &logs.dir.join("truth"),
                format!(
                    "method {method} seeds its particles from the true common biases at the \
                     first epoch, and this run has no truth/ directory"
                ),
            )
        })?;
        let b = truth_common_bias_at(truth, &epochs[0].time);
        if b.is_empty() {
            return Err(input_err(
                &logs.dir.join("truth"),
                "no common-bias truth at or after the first epoch",
            ));
        }
        Some(b)
    } else {
        None
    };
    let effective = method.effective_config(config);
    let mut est = estimate::build(method, ctx, config, truth_bias).map_err(est_err)?;
    progress.set_total(epochs.len() as u64);
    let mut sink = Collector::default();
    let t = Instant::now();
    // Of the last epochs with estimates, whether every estimate was re-seeded: a filter that
    // re-initialises all the time is not filtering (and may spin); it stops and says so.
    let mut reseeds = std::collections::VecDeque::with_capacity(RESEED_WINDOW_EPOCHS);
    for e in &epochs {
        let before = sink.estimates.len();
        est.step(e, &mut sink).map_err(est_err)?;
        let new = &sink.estimates[before..];
        if !new.is_empty() {
            if reseeds.len() == RESEED_WINDOW_EPOCHS {
                reseeds.pop_front();
            }
            reseeds.push_back(new.iter().all(|v| v.diag.reseeded));
        }
        let n = reseeds.iter().filter(|&&r| r).count();
        if reseeds.len() == RESEED_WINDOW_EPOCHS && 4 * n >= RESEED_WINDOW_EPOCHS {
            return Err(input_err(
                &logs.dir,
                format!(
                    "method {method} re-initialised its filter at {n} of the last \
                     {RESEED_WINDOW_EPOCHS} epochs (up to GPS week {} {:.1} s): it cannot \
                     follow these pseudo-ranges with this configuration; nothing written",
                    e.time.week, e.time.tow_s
                ),
            ));
        }
        progress.inc(1);
    }
    if sink.estimates.is_empty() {
        return Err(input_err(
            &logs.dir,
            format!(
                "method {method} produced no estimate in {} epochs (no vehicle had a usable \
                 fix: check the elevation mask, the map's height and the configuration); \
                 nothing written",
                epochs.len()
            ),
        ));
    }
    let run_time_s = t.elapsed().as_secs_f64();
    let info = RunInfo {
        method: method.as_str().to_string(),
        run: logs.id.clone(),
        noise_model: logs.manifest.as_ref().map(|m| m.preset.clone()),
        seed: logs.manifest.as_ref().map(|m| m.seed),
        run_time_s: Some(run_time_s),
        epochs: epochs.len(),
        configuration: serde_json::to_value(&effective).expect("configuration serialises"),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
    };
    // An earlier complete result is made incomplete first, so that an interruption while the
    // new files replace the old never leaves a directory that looks finished.
    let run_json = out_dir.join("run.json");
    if run_json.exists() {
        std::fs::remove_file(&run_json).map_err(io_err(&run_json))?;
    }
    // Temporary files of a killed earlier run in this directory go.
    crate::util::remove_stale_temps(out_dir).map_err(io_err(out_dir))?;
    // Written beside `out_dir` and moved into place complete: a writer that fails half-way
    // (e.g. a non-finite common bias) leaves nothing new in `out_dir`.
    let staging = crate::util::AtomicDir::create(out_dir).map_err(io_err(out_dir))?;
    let files = write_method_results(
        staging.path(),
        &info,
        &sink.estimates,
        &sink.common_bias,
        &map.map,
        &map.proj,
        logs.truth.as_ref(),
    )
    .map_err(|e| {
        // Name the results directory, not its temporary twin.
        let (tmp, out) = (staging.path().display(), out_dir.display());
        let m = e.to_string().replace(&tmp.to_string(), &out.to_string());
        let m = [format!("{out}:0: "), format!("{out}: ")]
            .iter()
            .find_map(|p| m.strip_prefix(p.as_str()))
            .map_or(m.clone(), str::to_string);
        input_err(out_dir, m)
    })?
    .iter()
    .filter_map(|p| p.file_name().map(|n| out_dir.join(n)))
    .collect();
    staging.commit().map_err(io_err(out_dir))?;
    Ok(RunSummary {
        run: logs.id.clone(),
        method,
        epochs: epochs.len(),
        vehicle_estimates: sink.estimates.len(),
        run_time_s,
        files,
    })
}

/// Window (epochs with estimates; 10 s at the paper's 10 Hz) in which a run stops when at a
/// quarter of them or more every estimate was re-seeded: a filter that re-initialises that
/// often is not filtering (the shipped presets re-seed a handful of times per run).
const RESEED_WINDOW_EPOCHS: usize = 100;

/// Every run directory under `root`: `root` itself if it is one, else its subdirectories (to
/// three levels; a run directory is not searched further), sorted by path. Run ids (directory
/// names) must be unique.
pub fn find_runs(root: &Path) -> Result<Vec<PathBuf>, PipelineError> {
    fn walk(dir: &Path, depth: usize, out: &mut Vec<PathBuf>) -> Result<(), PipelineError> {
        if is_run_dir(dir) {
            out.push(dir.to_path_buf());
            return Ok(());
        }
        if depth == 0 {
            return Ok(());
        }
        let rd = std::fs::read_dir(dir).map_err(io_err(dir))?;
        let mut subdirs: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.is_dir()
                    && !p
                        .file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with('.'))
            })
            .collect();
        subdirs.sort();
        for d in subdirs {
            walk(&d, depth - 1, out)?;
        }
        Ok(())
    }
    if !root.is_dir() {
        return Err(input_err(root, "not a directory"));
    }
    let mut out = Vec::new();
    walk(root, 3, &mut out)?;
    out.sort();
    let mut seen: BTreeMap<String, &PathBuf> = BTreeMap::new();
    for d in &out {
        if let Some(prev) = seen.insert(run_id(d), d) {
            return Err(input_err(
                d,
                format!(
                    "run id {:?} is also the name of {}: run directory names must be unique",
                    run_id(d),
                    prev.display()
                ),
            ));
        }
    }
    Ok(out)
}

/// One shard of a batch: the runs whose index in the sorted run list satisfies
/// `index % n == k - 1` (`k` is 1-based, as Slurm's `SLURM_ARRAY_TASK_ID` with `--array=1-N`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 1..=n.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let err = || format!("--shard {s:?}: expected K/N with 1 <= K <= N, e.g. 3/8");
        let (k, n) = s.split_once('/').ok_or_else(err)?;
        let k: usize = k.trim().parse().map_err(|_| err())?;
        let n: usize = n.trim().parse().map_err(|_| err())?;
        if n == 0 || k == 0 || k > n {
            return Err(err());
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    /// The items of this shard (by index in `items`, which the caller sorts).
    pub fn select<T: Clone>(&self, items: &[T]) -> Vec<T> {
        items
            .iter()
            .enumerate()
            .filter(|(i, _)| i % self.n == self.k - 1)
            .map(|(_, x)| x.clone())
            .collect()
    }
}

/// What [`batch`] does.
#[derive(Debug, Clone)]
pub struct BatchOptions {
    /// Directory of run directories (see [`find_runs`]).
    pub runs: PathBuf,
    /// Methods to run on every run.
    pub methods: Vec<Method>,
    /// Results root: `OUT/RUN/METHOD/`.
    pub out: PathBuf,
    /// Only this shard of the runs.
    pub shard: Option<Shard>,
    /// Estimator configuration.
    pub config: EstimatorConfig,
    /// Recompute the shard's jobs even when complete, and write into an `out` that is not the
    /// results root of an earlier batch (nothing else in it is removed).
    pub force: bool,
}

/// What a [`batch`] did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BatchSummary {
    /// Run directories found.
    pub runs_found: usize,
    /// Runs in this shard.
    pub runs_selected: usize,
    /// (run, method) jobs computed now.
    pub computed: Vec<RunSummary>,
    /// (run, method) jobs skipped because their results were complete.
    pub skipped: usize,
}

/// The results directory of (run, method) under a results root.
pub fn results_dir(out: &Path, run: &str, method: &str) -> PathBuf {
    out.join(run).join(method)
}

/// Whether a results directory is complete (its `run.json`, written last, exists).
pub fn is_complete(dir: &Path) -> bool {
    dir.join("run.json").is_file()
}

/// A list of methods must name at least one, each once (two jobs would write one directory).
fn check_methods(methods: &[Method]) -> Result<(), PipelineError> {
    if methods.is_empty() {
        return Err(input_err(Path::new("--methods"), "no method given"));
    }
    for (i, m) in methods.iter().enumerate() {
        if methods[..i].contains(m) {
            return Err(input_err(
                Path::new("--methods"),
                format!("method {m} is given twice"),
            ));
        }
    }
    Ok(())
}

/// Runs every method on every run of the shard, in parallel, skipping (run, method) pairs
/// whose results are complete (resume). A failed job does not stop the others; the first
/// failure is returned after all have run. `progress` counts work, each job weighted by its
/// method's expected cost.
///
/// Without `force`, `out` must be absent, empty or the results root of an earlier batch
/// ([`is_batch_root`]; shards of one batch share it), and a complete result made with another
/// configuration is an error ([`PipelineError::ConfigurationChanged`]) rather than silently
/// kept. With `force`, every job of the shard is recomputed.
pub fn batch(
    opts: &BatchOptions,
    map: &MapInput,
    progress: &dyn Progress,
) -> Result<BatchSummary, PipelineError> {
    check_methods(&opts.methods)?;
    if !opts.force && is_non_empty_dir(&opts.out)? && !is_batch_root(&opts.out) {
        return Err(PipelineError::OutputExists {
            path: opts.out.clone(),
            note: " (a batch resumes only in the results root of an earlier batch, \
                   OUT/RUN/METHOD/)"
                .into(),
        });
    }
    let all = find_runs(&opts.runs)?;
    let runs = match opts.shard {
        Some(s) => s.select(&all),
        None => all.clone(),
    };
    let mut summary = BatchSummary {
        runs_found: all.len(),
        runs_selected: runs.len(),
        ..Default::default()
    };
    // Pending jobs per run.
    let mut todo: Vec<(PathBuf, Vec<Method>)> = Vec::new();
    for r in &runs {
        let id = run_id(r);
        let mut pending = Vec::new();
        for &m in &opts.methods {
            let d = results_dir(&opts.out, &id, m.as_str());
            if opts.force || !is_complete(&d) {
                pending.push(m);
            } else if !made_with(&d, m, &opts.config)? {
                return Err(PipelineError::ConfigurationChanged { path: d });
            }
        }
        summary.skipped += opts.methods.len() - pending.len();
        if !pending.is_empty() {
            todo.push((r.clone(), pending));
        }
    }
    let total: usize = todo.iter().map(|(_, m)| m.len()).sum();
    let units = |m: Method| stage_cost(Some(m)) * COST_UNITS;
    progress.set_total(todo.iter().flat_map(|(_, ms)| ms).map(|&m| units(m)).sum());
    let results: Vec<Result<RunSummary, PipelineError>> = todo
        .par_iter()
        .flat_map_iter(|(dir, methods)| {
            let logs = RunLogs::load(dir);
            let out: Vec<Result<RunSummary, PipelineError>> = match logs {
                Err(e) => {
                    progress.inc(methods.iter().map(|&m| units(m)).sum());
                    vec![Err(e)]
                }
                Ok(logs) => methods
                    .par_iter()
                    .map(|&m| {
                        let share = JobShare::new(progress, units(m));
                        let r = run_loaded(
                            &logs,
                            map,
                            m,
                            &opts.config,
                            &results_dir(&opts.out, &logs.id, m.as_str()),
                            &share,
                        );
                        share.finish();
                        r
                    })
                    .collect(),
            };
            out
        })
        .collect();
    let mut failures = Vec::new();
    for r in results {
        match r {
            Ok(s) => summary.computed.push(s),
            Err(e) => failures.push(e),
        }
    }
    if !failures.is_empty() {
        let failed = failures.len();
        return Err(PipelineError::Batch {
            failed,
            total,
            first: Box::new(failures.swap_remove(0)),
        });
    }
    Ok(summary)
}

/// The scenario a set of runs was emulated from, as their `manifest.json` files say.
#[derive(Debug, Clone, PartialEq)]
pub struct RunsScenario {
    /// Scenario name.
    pub scenario: String,
    /// A manifest that names the network: its path.
    pub manifest: PathBuf,
    /// The network as that manifest records it (relative to its folder, or absolute).
    pub net_recorded: String,
}

impl RunsScenario {
    /// The network, resolved against the manifest's folder.
    pub fn net(&self) -> PathBuf {
        self.manifest
            .parent()
            .unwrap_or(Path::new("."))
            .join(&self.net_recorded)
    }
}

/// The one scenario of the runs under `logs` (see [`find_runs`]), from their manifests; `None`
/// when no run has one (a user's RINEX sets). Runs of different scenarios (another scenario
/// name or network file) are refused: one report over them would score every run against one
/// network and title it after one scenario.
pub fn runs_scenario(logs: &Path) -> Result<Option<RunsScenario>, PipelineError> {
    // (scenario, network file name) -> (runs, first manifest, recorded net path).
    let mut kinds: BTreeMap<(String, String), (usize, PathBuf, String)> = BTreeMap::new();
    for d in find_runs(logs)? {
        let mp = d.join("manifest.json");
        if !mp.is_file() {
            continue;
        }
        let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
        let m: Manifest = serde_json::from_slice(&bytes)
            .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?;
        let net_name = Path::new(&m.net_path)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let e = kinds
            .entry((m.scenario, net_name))
            .or_insert((0, mp, m.net_path));
        e.0 += 1;
    }
    if kinds.len() > 1 {
        let list: Vec<String> = kinds
            .iter()
            .map(|((sc, net), (n, mp, _))| {
                format!(
                    "{sc} (network {net}): {n} run{}, e.g. {}",
                    if *n == 1 { "" } else { "s" },
                    mp.parent().unwrap_or(Path::new(".")).display()
                )
            })
            .collect();
        return Err(input_err(
            logs,
            format!(
                "holds runs of {} scenarios, which one report cannot mix: {}; score each \
                 scenario's runs on their own (--logs and --results of that scenario only)",
                kinds.len(),
                list.join("; ")
            ),
        ));
    }
    Ok(kinds.into_iter().next().map(
        |((scenario, _), (_, manifest, net_recorded))| RunsScenario {
            scenario,
            manifest,
            net_recorded,
        },
    ))
}

/// The network to score the runs under `logs` on: `net` when given, else the one their
/// manifests name, resolved against the manifest's own folder. A recorded network that is not
/// there is an error naming the manifest, the path and the remedy (`--net`).
pub fn net_of_runs(logs: &Path, net: Option<&Path>) -> Result<PathBuf, PipelineError> {
    let sc = runs_scenario(logs)?;
    if let Some(n) = net {
        return Ok(n.to_path_buf());
    }
    let Some(sc) = sc else {
        return Err(input_err(
            logs,
            "no run here has a manifest.json naming its network: pass --net NET",
        ));
    };
    let p = sc.net();
    if !p.is_file() {
        return Err(input_err(
            &sc.manifest,
            format!(
                "names the network {:?}, relative to its own folder: {} does not exist (the \
                 runs were moved without it?); pass --net NET, the network the runs were \
                 emulated on",
                sc.net_recorded,
                p.display()
            ),
        ));
    }
    Ok(p)
}

/// Scores every results directory under `results` against the truth of the runs under `logs`,
/// and writes `report.json`, `report.md` and `plots/` into `out`. The runs must be of one
/// scenario ([`runs_scenario`]) and their truth on `map`'s lanes ([`check_truth_on_map`]). The report's configuration
/// holds each method's configuration (from its `run.json`), so that shards of one batch merge.
pub fn score(
    logs: &Path,
    results: &Path,
    map: &MapInput,
    params: ScoreParams,
    out: &Path,
) -> Result<Report, PipelineError> {
    let run_dirs = find_runs(logs)?;
    let by_id: BTreeMap<String, PathBuf> =
        run_dirs.iter().map(|d| (run_id(d), d.clone())).collect();
    let scenario = runs_scenario(logs)?.map(|s| s.scenario);
    let scorer = score::score_results_dir(
        results,
        |id| {
            let dir = by_id
                .get(id)
                .ok_or_else(|| format!("no run directory {id} under {}", logs.display()))?;
            let truth = read_truth(&dir.join("truth")).map_err(|e| e.to_string())?;
            check_truth_on_map(&truth, &map.map).map_err(|e| format!("{}: {e}", dir.display()))?;
            Ok(truth)
        },
        &map.map,
        params,
    )?;
    let mut configuration = serde_json::Map::new();
    for d in score::find_results_dirs(results)? {
        let info = crate::output::read_run_info(&d)?;
        configuration
            .entry(info.method.clone())
            .or_insert(info.configuration);
    }
    let meta = ReportMeta {
        scenario: scenario.unwrap_or_else(|| run_id(logs)),
        configuration: serde_json::json!({ "methods": configuration }),
    };
    let report = scorer.report(&meta);
    write_outputs(out, &report, Some((&scorer, &map.map)))?;
    Ok(report)
}

/// Writes `report.json` and `report.md` into `out`, and the plots when the scorer is given,
/// then `report.html` (with the plots inline).
fn write_outputs(
    out: &Path,
    report: &Report,
    plots: Option<(&score::Scorer, &RoadMap)>,
) -> Result<(), PipelineError> {
    score::write_report(out, report)?;
    let mut files = Vec::new();
    if let Some((scorer, map)) = plots {
        files = score::render_all(
            &out.join("plots"),
            scorer.plot_data(),
            map,
            &scorer.plot_options(),
        )?;
    }
    score::write_html(out, report, &files)?;
    Ok(())
}

/// Merges the `report.json` files of several shards into one report written to `out`
/// (`report.json`, `report.md`; plots need the per-epoch series, which reports do not keep).
pub fn merge_reports(reports: &[PathBuf], out: &Path) -> Result<Report, PipelineError> {
    let parts: Vec<Report> = reports
        .iter()
        .map(|p| score::read_report(p))
        .collect::<Result<_, _>>()?;
    let merged = score::merge(&parts)?;
    write_outputs(out, &merged, None)?;
    Ok(merged)
}

/// The emulator preset named `name`, spelt with hyphens or underscores
/// (`paper_multipath` = `paper-multipath`); its canonical name (hyphens) is what outputs record.
pub fn preset_name(name: &str) -> Result<&'static str, String> {
    let n = name.trim().replace('_', "-");
    PRESET_NAMES
        .iter()
        .find(|p| **p == n)
        .copied()
        .ok_or_else(|| {
            format!(
                "unknown emulator preset {name:?}: expected one of {} (hyphens or underscores)",
                PRESET_NAMES.join(", ")
            )
        })
}

/// Smallest share of a trace's samples that must lie on their own lane of the network
/// ([`check_trace_on_net`]), and of a truth's samples whose lane the network has
/// ([`check_truth_on_map`]). SUMO puts every vehicle on its lane's centre line, so a trace
/// driven on the network matches all of its samples; another network matches almost none.
pub const MIN_LANE_MATCH_SHARE: f64 = 0.95;

/// How far beyond half its lane's width a trace's position may lie and still count as on its
/// lane (m): room for SUMO's rounding of positions and lane shapes.
const LANE_MATCH_TOLERANCE_M: f64 = 0.5;

/// How many of a trace's samples match the network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LaneMatch {
    /// Samples with a lane id.
    pub samples: usize,
    /// Of those, samples whose lane id the network has.
    pub lane_known: usize,
    /// Of those, samples whose position lies on that lane.
    pub on_lane: usize,
}

impl LaneMatch {
    /// Share of the samples on their lane (1 when no sample names a lane).
    pub fn share(&self) -> f64 {
        if self.samples == 0 {
            1.0
        } else {
            self.on_lane as f64 / self.samples as f64
        }
    }
}

/// Counts the samples of `traj` whose lane exists in `map` and whose position lies on that
/// lane (within half its width plus [`LANE_MATCH_TOLERANCE_M`]).
pub fn lane_match(traj: &crate::sumo::Trajectories, map: &RoadMap) -> LaneMatch {
    let by_id: std::collections::HashMap<&str, u32> = map
        .lanes
        .iter()
        .enumerate()
        .map(|(i, l)| (l.id.as_str(), i as u32))
        .collect();
    // Trace lane index -> map lane index.
    let lanes: Vec<Option<u32>> = traj
        .lane_ids
        .iter()
        .map(|id| by_id.get(id.as_str()).copied())
        .collect();
    let index = crate::map::index::LaneIndex::all_lanes(map);
    traj.vehicles
        .par_iter()
        .map(|v| {
            let mut m = LaneMatch::default();
            let mut near = Vec::new();
            for s in v.samples.iter().filter(|s| s.lane != crate::sumo::NO_LANE) {
                m.samples += 1;
                let Some(lane) = lanes.get(s.lane as usize).copied().flatten() else {
                    continue;
                };
                m.lane_known += 1;
                let p = [s.x_m, s.y_m];
                index.segments_near(p, LANE_MATCH_TOLERANCE_M, &mut near);
                let on = near.iter().any(|&id| {
                    let seg = &index.segments()[id as usize];
                    seg.lane == lane as usize && seg.distance_m(p) <= LANE_MATCH_TOLERANCE_M
                });
                m.on_lane += usize::from(on);
            }
            m
        })
        .reduce(LaneMatch::default, |a, b| LaneMatch {
            samples: a.samples + b.samples,
            lane_known: a.lane_known + b.lane_known,
            on_lane: a.on_lane + b.on_lane,
        })
}

/// Refuses a trace that was not driven on `map`: fewer than [`MIN_LANE_MATCH_SHARE`] of its
/// samples lie on their own lane of the network (see [`lane_match`]).
pub fn check_trace_on_net(
    traj: &crate::sumo::Trajectories,
    fcd_path: &Path,
    map: &MapInput,
) -> Result<LaneMatch, PipelineError> {
    let m = lane_match(traj, &map.map);
    if m.share() < MIN_LANE_MATCH_SHARE {
        return Err(input_err(
            fcd_path,
            format!(
                "the trace does not match the network {}: {:.1} % of its {} samples lie on \
                 their lane of the network ({:.1} % name a lane it has; at least {:.0} % \
                 needed); pass the network the trace was made on",
                map.path.display(),
                100.0 * m.on_lane as f64 / m.samples as f64,
                m.samples,
                100.0 * m.lane_known as f64 / m.samples as f64,
                100.0 * MIN_LANE_MATCH_SHARE
            ),
        ));
    }
    Ok(m)
}

/// Refuses a network that is not the one a run's truth was emulated on: fewer than
/// [`MIN_LANE_MATCH_SHARE`] of the truth samples with a lane name a lane of `map`.
pub fn check_truth_on_map(truth: &Truth, map: &RoadMap) -> Result<(), String> {
    let ids: std::collections::HashSet<&str> = map.lanes.iter().map(|l| l.id.as_str()).collect();
    let with_lane = truth.samples.iter().filter_map(|s| s.lane.as_deref());
    let (mut n, mut known) = (0usize, 0usize);
    for l in with_lane {
        n += 1;
        known += usize::from(ids.contains(l));
    }
    if n > 0 && (known as f64) < MIN_LANE_MATCH_SHARE * n as f64 {
        return Err(format!(
            "the network does not match this run: {:.1} % of its {n} truth samples are on a \
             lane the network has (at least {:.0} % needed); pass the network the run was \
             emulated on (manifest.json's net_path)",
            100.0 * known as f64 / n as f64,
            100.0 * MIN_LANE_MATCH_SHARE
        ));
    }
    Ok(())
}

/// Reads a SUMO network and an FCD trace driven on it, and refuses the pair when the trace does
/// not lie on the network's lanes ([`check_trace_on_net`]).
pub fn load_trace_on_net(
    net: &Path,
    fcd: &Path,
    origin: Option<Geodetic>,
) -> Result<(MapInput, crate::sumo::Trajectories), PipelineError> {
    let map = MapInput::load(net, origin)?;
    let traj = crate::sumo::read_fcd(fcd).map_err(|e| input_err(fcd, e.to_string()))?;
    check_trace_on_net(&traj, fcd, &map)?;
    Ok((map, traj))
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

/// What one emulated run is made from: see [`emulate_run`].
#[derive(Debug, Clone, Copy)]
pub struct EmulateSpec<'a> {
    /// The trace.
    pub traj: &'a crate::sumo::Trajectories,
    /// Its network (checked against the trace by [`load_trace_on_net`]).
    pub map: &'a MapInput,
    /// The FCD file the trace was read from.
    pub fcd_path: &'a Path,
    /// Scenario name for the manifest.
    pub scenario: &'a str,
    /// Preset the configuration started from (canonical name, [`preset_name`]).
    pub preset: &'a str,
    /// The complete emulator configuration.
    pub cfg: &'a EmulatorConfig,
    /// The configuration file merged over the preset, if any (recorded in the manifest).
    pub config_path: Option<&'a Path>,
    /// A RINEX navigation file and its contents, instead of the synthetic constellation.
    pub nav: Option<(&'a Path, &'a NavData)>,
    /// Seed of every random process.
    pub seed: u64,
}

/// Emulates one run into `out` (what `coopnav emulate` writes: `obs/`, `nav.rnx`, `truth/`,
/// `manifest.json`), through [`write_run_dir_atomic`]. The manifest records the input files
/// relative to `out` ([`relative_path`]), so the run finds them from wherever it is read as long
/// as it moves with them. `vehicle_done` is called once per emulated vehicle, from any thread.
pub fn emulate_run(
    spec: &EmulateSpec,
    out: &Path,
    vehicle_done: &(dyn Fn() + Sync),
) -> Result<Manifest, PipelineError> {
    let synthetic;
    let nav = match spec.nav {
        Some((_, n)) => n,
        None => {
            synthetic = synthetic_nav_for(spec.traj, spec.cfg);
            &synthetic
        }
    };
    let run = emulate_with_progress(
        spec.traj,
        &spec.map.map,
        &spec.map.proj,
        nav,
        spec.cfg,
        spec.seed,
        vehicle_done,
    )
    .map_err(|e| input_err(spec.fcd_path, format!("emulating: {e}")))?;
    let rel = |p: &Path| relative_path(p, out).display().to_string();
    let manifest = Manifest {
        scenario: spec.scenario.to_string(),
        net_path: rel(&spec.map.path),
        fcd_path: rel(spec.fcd_path),
        nav_path: spec.nav.map(|(p, _)| rel(p)),
        preset: spec.preset.to_string(),
        config_path: spec.config_path.map(rel),
        seed: spec.seed,
        config: spec.cfg.clone(),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        vehicles: run.logs.len(),
        vehicle_epochs: run.truth.samples.len(),
        obs_files: Default::default(),
    };
    let opts = ObsWriteOptions {
        comments: vec![
            format!(
                "coopnav emulate, preset {}, seed {}",
                spec.preset, spec.seed
            ),
            "antenna: vehicle centre, half a length behind SUMO's bumper".into(),
        ],
        ..ObsWriteOptions::default()
    };
    let obs = |w: &mut dyn std::io::Write, log: &ObsLog| {
        let mut w = w;
        write_obs(&mut w, log, &opts)
    };
    let navw = |w: &mut dyn std::io::Write, n: &NavData| {
        let mut w = w;
        write_nav(&mut w, n)
    };
    write_run_dir_atomic(out, &run, &manifest, &obs, &navw)
}

/// Writes a run directory as [`write_run_dir`] does, but into a temporary directory beside
/// `out` that is renamed to `out` when complete ([`crate::util::AtomicDir`]): an interrupted
/// emulation leaves no directory that looks like a run (observation files and a NAV file would
/// pass for a user's RINEX set), only `.NAME.tmp-PID`, which finders skip and the next write
/// of `out` removes. Whether an existing `out` may be replaced is the caller's decision
/// ([`check_output_dir`]).
pub fn write_run_dir_atomic(
    out: &Path,
    run: &crate::gnss::emulator::EmulatedRun,
    manifest: &Manifest,
    obs: crate::gnss::emulator::run_dir::ObsEncoder,
    nav: crate::gnss::emulator::run_dir::NavEncoder,
) -> Result<Manifest, PipelineError> {
    let staging = crate::util::AtomicDir::create(out).map_err(io_err(out))?;
    let m = write_run_dir(staging.path(), run, manifest, obs, nav)
        .map_err(|e| input_err(out, format!("writing the run directory: {e}")))?;
    staging.commit().map_err(io_err(out))?;
    Ok(m)
}

/// What [`reproduce`] does.
#[derive(Debug, Clone)]
pub struct ReproduceOptions {
    /// Scenario name (report title, run ids).
    pub scenario: String,
    /// SUMO network.
    pub net: PathBuf,
    /// SUMO FCD trace.
    pub fcd: PathBuf,
    /// Geodetic origin for networks without a projection.
    pub origin: Option<Geodetic>,
    /// Seeds 1..=seeds per noise model.
    pub seeds: u64,
    /// Emulator presets (noise models).
    pub presets: Vec<String>,
    /// Methods.
    pub methods: Vec<Method>,
    /// Estimator configuration.
    pub config: EstimatorConfig,
    /// Output directory.
    pub out: PathBuf,
    /// Start again: remove the outputs of an earlier reproduce in `out` instead of resuming.
    pub force: bool,
}

/// What a [`reproduce`] did.
#[derive(Debug, Clone)]
pub struct ReproduceSummary {
    /// The scored report.
    pub report: Report,
    /// Emulated runs: (preset, seed) pairs.
    pub runs: usize,
    /// Of those, runs found complete in `OUT/logs/` and reused.
    pub runs_reused: usize,
    /// (run, method) jobs.
    pub jobs: usize,
    /// Of those, jobs found complete in `OUT/results/` and reused.
    pub jobs_reused: usize,
}

/// The file in which [`reproduce`] records what its outputs are made from.
pub const REPRODUCE_RECORD: &str = "reproduce.json";

/// What a reproduce's outputs are made from (`OUT/reproduce.json`): a rerun resumes only when
/// every field is the same.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct ReproduceRecord {
    scenario: String,
    /// The network, relative to OUT, and its size in bytes.
    net: (String, u64),
    /// The trace, relative to OUT, and its size in bytes.
    fcd: (String, u64),
    /// Origin (deg, deg, m), when given.
    origin: Option<[f64; 3]>,
    seeds: u64,
    presets: Vec<String>,
    methods: Vec<String>,
    /// The estimator configuration.
    configuration: serde_json::Value,
    coopnav_version: String,
}

impl ReproduceRecord {
    fn of(opts: &ReproduceOptions) -> Result<ReproduceRecord, PipelineError> {
        let file = |p: &Path| -> Result<(String, u64), PipelineError> {
            let len = std::fs::metadata(p).map_err(io_err(p))?.len();
            Ok((relative_path(p, &opts.out).display().to_string(), len))
        };
        // Through text, as the file on disk is read, so that both numbers are parsed alike.
        let text = serde_json::to_string(&opts.config).expect("configuration serialises");
        Ok(ReproduceRecord {
            scenario: opts.scenario.clone(),
            net: file(&opts.net)?,
            fcd: file(&opts.fcd)?,
            origin: opts.origin.map(|g| [g.lat_deg(), g.lon_deg(), g.height_m]),
            seeds: opts.seeds,
            presets: opts.presets.clone(),
            methods: opts.methods.iter().map(|m| m.to_string()).collect(),
            configuration: serde_json::from_str(&text).expect("own JSON parses"),
            coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        })
    }

    /// The fields in which `self` (on disk) differs from `now`, as `name: disk -> now`.
    fn differences(&self, now: &ReproduceRecord) -> Vec<String> {
        let a = serde_json::to_value(self).expect("record serialises");
        let b = serde_json::to_value(now).expect("record serialises");
        let (Some(a), Some(b)) = (a.as_object(), b.as_object()) else {
            return vec!["the record".into()];
        };
        a.iter()
            .filter(|(k, v)| b.get(*k) != Some(*v))
            .map(|(k, v)| match (k.as_str(), b.get(k)) {
                ("configuration", _) => "the estimator configuration (--config)".to_string(),
                (_, Some(w)) => format!("{k}: {v} on disk, {w} now"),
                (_, None) => k.clone(),
            })
            .collect()
    }
}

/// Rough relative CPU cost of each stage on the same run (emulation: `None`), so that a
/// progress bar over stages of very different length shows a truthful ETA. In proportion to
/// the estimator wall times (`run_time_s`) of `coopnav reproduce` on the shipped intersection,
/// rounded; the emulation costs about half an `spp` run.
fn stage_cost(stage: Option<Method>) -> u64 {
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
const COST_UNITS: u64 = 100;

/// One job's part of a shared progress bar: the job reports its own progress (`set_total`,
/// `inc`) and the bar moves by `units` over the whole job, in proportion; [`JobShare::finish`]
/// sends what is left (a job that stopped early).
struct JobShare<'a> {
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

/// The run id of (preset, seed) in `reproduce`'s `logs/` and `results/`.
pub fn reproduce_run_id(preset: &str, seed: u64) -> String {
    format!("{preset}-s{seed:04}")
}

/// Removes the outputs of an earlier reproduce from `out` (nothing else).
fn remove_reproduce_outputs(out: &Path) -> Result<(), PipelineError> {
    for d in ["logs", "results", "plots"] {
        let p = out.join(d);
        if p.exists() {
            std::fs::remove_dir_all(&p).map_err(io_err(&p))?;
        }
    }
    for f in ["report.json", "report.md", REPRODUCE_RECORD] {
        let p = out.join(f);
        if p.exists() {
            std::fs::remove_file(&p).map_err(io_err(&p))?;
        }
    }
    Ok(())
}

/// The paper's experiment end to end: emulates every (preset, seed) into `OUT/logs/`, runs
/// every method into `OUT/results/RUN/METHOD/`, scores them into `OUT/report.json`,
/// `OUT/report.md` and `OUT/plots/`, and records what it was made from in
/// `OUT/reproduce.json`.
///
/// It resumes as [`batch`] does: in an `out` of an earlier reproduce with the same record, the
/// complete runs (their `manifest.json`, written last) and (run, method) jobs (their
/// `run.json`) are reused and only the rest is computed; a record that differs is an error
/// naming what differs, and an `out` with other contents is refused ([`check_output_dir`]).
/// `force` removes (only) the earlier outputs and starts again. `progress` counts work
/// weighted by each stage's expected cost.
pub fn reproduce(
    opts: &ReproduceOptions,
    progress: &dyn Progress,
) -> Result<ReproduceSummary, PipelineError> {
    check_methods(&opts.methods)?;
    if opts.seeds == 0 {
        return Err(input_err(
            Path::new("--seeds"),
            "at least one seed is needed",
        ));
    }
    let mut cfgs = Vec::new();
    for p in &opts.presets {
        let name = preset_name(p).map_err(|e| input_err(Path::new("--presets"), e))?;
        let cfg = EmulatorConfig::preset(name).expect("known preset");
        cfgs.push((name.to_string(), cfg));
    }
    let record_path = opts.out.join(REPRODUCE_RECORD);
    let record = ReproduceRecord::of(opts)?;
    if is_non_empty_dir(&opts.out)? {
        if opts.force {
            remove_reproduce_outputs(&opts.out)?;
        } else if record_path.is_file() {
            let bytes = std::fs::read(&record_path).map_err(io_err(&record_path))?;
            let disk: ReproduceRecord = serde_json::from_slice(&bytes).map_err(|e| {
                input_err(
                    &record_path,
                    format!("not a record of coopnav reproduce: {e}; pass --force to start again"),
                )
            })?;
            let diff = disk.differences(&record);
            if !diff.is_empty() {
                return Err(input_err(
                    &opts.out,
                    format!(
                        "holds the outputs of a reproduce made differently ({}); pass --force \
                         to start again, or give another --out",
                        diff.join("; ")
                    ),
                ));
            }
        } else {
            return Err(PipelineError::OutputExists {
                path: opts.out.clone(),
                note: format!(
                    " (a reproduce resumes only an earlier reproduce's output, which has {REPRODUCE_RECORD})"
                ),
            });
        }
    }
    let (map, traj) = load_trace_on_net(&opts.net, &opts.fcd, opts.origin)?;
    std::fs::create_dir_all(&opts.out).map_err(io_err(&opts.out))?;
    let text = serde_json::to_string_pretty(&record).expect("record serialises") + "\n";
    crate::util::write_atomic(&record_path, text.as_bytes()).map_err(io_err(&record_path))?;
    let logs_root = opts.out.join("logs");
    let results_root = opts.out.join("results");

    // The plan: which runs and jobs are complete on disk, and made as asked.
    struct RunPlan<'a> {
        id: String,
        preset: &'a str,
        cfg: &'a EmulatorConfig,
        seed: u64,
        emulate: bool,
        methods: Vec<Method>,
    }
    let mut plan = Vec::new();
    let (mut runs_reused, mut jobs_reused) = (0, 0);
    for (preset, cfg) in &cfgs {
        for seed in 1..=opts.seeds {
            let id = reproduce_run_id(preset, seed);
            let dir = logs_root.join(&id);
            let mp = dir.join("manifest.json");
            let emulate = !mp.is_file();
            if !emulate {
                let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
                let m: Manifest = serde_json::from_slice(&bytes)
                    .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?;
                if m.seed != seed || m.preset != *preset || m.config != *cfg {
                    return Err(PipelineError::ConfigurationChanged { path: dir });
                }
                runs_reused += 1;
            }
            let mut methods = Vec::new();
            for &m in &opts.methods {
                let d = results_dir(&results_root, &id, m.as_str());
                if emulate || !is_complete(&d) {
                    methods.push(m);
                } else if made_with(&d, m, &opts.config)? {
                    jobs_reused += 1;
                } else {
                    return Err(PipelineError::ConfigurationChanged { path: d });
                }
            }
            plan.push(RunPlan {
                id,
                preset,
                cfg,
                seed,
                emulate,
                methods,
            });
        }
    }
    let n_runs = plan.len();
    let n_jobs = n_runs * opts.methods.len();
    let units = |stage: Option<Method>| stage_cost(stage) * COST_UNITS;
    // Scoring reads every job's results once: about an emulation's cost per job.
    let score_units = n_jobs as u64 * units(None);
    let total: u64 = plan
        .iter()
        .map(|r| {
            u64::from(r.emulate) * units(None)
                + r.methods.iter().map(|&m| units(Some(m))).sum::<u64>()
        })
        .sum::<u64>()
        + score_units;
    progress.set_total(total);
    progress.message("emulating and estimating");
    let vehicles = traj.vehicles.len().max(1) as u64;
    let jobs: Vec<Result<(), PipelineError>> = plan
        .par_iter()
        .filter(|r| r.emulate || !r.methods.is_empty())
        .flat_map_iter(|r| {
            let dir = logs_root.join(&r.id);
            let emulated = if r.emulate {
                let share = JobShare::new(progress, units(None));
                share.set_total(vehicles);
                let spec = EmulateSpec {
                    traj: &traj,
                    map: &map,
                    fcd_path: &opts.fcd,
                    scenario: &opts.scenario,
                    preset: r.preset,
                    cfg: r.cfg,
                    config_path: None,
                    nav: None,
                    seed: r.seed,
                };
                let m = emulate_run(&spec, &dir, &|| share.inc(1));
                share.finish();
                m.map(|_| ())
            } else {
                Ok(())
            };
            let out: Vec<Result<(), PipelineError>> =
                match emulated.and_then(|_| RunLogs::load(&dir)) {
                    Err(e) => {
                        for &m in &r.methods {
                            progress.inc(units(Some(m)));
                        }
                        vec![Err(e)]
                    }
                    Ok(logs) => r
                        .methods
                        .par_iter()
                        .map(|&m| {
                            let share = JobShare::new(progress, units(Some(m)));
                            let res = run_loaded(
                                &logs,
                                &map,
                                m,
                                &opts.config,
                                &results_dir(&results_root, &r.id, m.as_str()),
                                &share,
                            )
                            .map(|_| ());
                            share.finish();
                            res
                        })
                        .collect(),
                };
            out
        })
        .collect();
    let attempted = jobs.len();
    let mut failures: Vec<PipelineError> = jobs.into_iter().filter_map(|r| r.err()).collect();
    if !failures.is_empty() {
        return Err(PipelineError::Batch {
            failed: failures.len(),
            total: attempted,
            first: Box::new(failures.swap_remove(0)),
        });
    }
    progress.message("scoring");
    let report = score(
        &logs_root,
        &results_root,
        &map,
        ScoreParams::default(),
        &opts.out,
    )?;
    progress.inc(score_units);
    Ok(ReproduceSummary {
        report,
        runs: n_runs,
        runs_reused,
        jobs: n_jobs,
        jobs_reused,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_runs() {
        let items: Vec<usize> = (0..11).collect();
        let mut all: Vec<usize> = (1..=4)
            .flat_map(|k| Shard { k, n: 4 }.select(&items))
            .collect();
        all.sort_unstable();
        assert_eq!(all, items);
        assert_eq!(Shard { k: 2, n: 4 }.select(&items), vec![1, 5, 9]);
        assert_eq!("3/8".parse::<Shard>(), Ok(Shard { k: 3, n: 8 }));
        for bad in ["0/3", "4/3", "1/0", "2", "a/b", "1/2/3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    #[test]
    fn shipped_traces_lie_on_their_networks_and_not_on_the_others() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let load = |sc: &str| {
            let net = root.join(format!("maps/{sc}.net.xml"));
            let fcd = ["xml", "xml.gz"]
                .iter()
                .map(|e| root.join(format!("traces/{sc}.fcd.{e}")))
                .find(|p| p.is_file())
                .unwrap();
            (
                MapInput::load(&net, None).unwrap(),
                crate::sumo::read_fcd(&fcd).unwrap(),
            )
        };
        let sc = ["intersection", "grid", "curved"];
        let data: Vec<_> = sc.iter().map(|s| load(s)).collect();
        for (i, (map, _)) in data.iter().enumerate() {
            for (j, (_, traj)) in data.iter().enumerate() {
                let m = lane_match(traj, &map.map);
                if i == j {
                    assert_eq!(m.on_lane, m.samples, "{}", sc[i]);
                } else {
                    assert!(m.share() < 0.05, "{} on {}: {m:?}", sc[j], sc[i]);
                }
            }
        }
    }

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

    #[test]
    fn job_shares_add_up_to_their_units() {
        struct Count(std::sync::atomic::AtomicU64);
        impl Progress for Count {
            fn set_total(&self, _: u64) {}
            fn inc(&self, n: u64) {
                self.0.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
            }
        }
        let c = Count(Default::default());
        let share = JobShare::new(&c, 300);
        share.set_total(7);
        for _ in 0..3 {
            share.inc(1);
        }
        assert_eq!(c.0.load(std::sync::atomic::Ordering::Relaxed), 300 * 3 / 7);
        share.finish(); // a job that stops early still moves the bar by its whole share
        share.finish();
        assert_eq!(c.0.load(std::sync::atomic::Ordering::Relaxed), 300);
        assert!(stage_cost(Some(Method::Rbpf)) > stage_cost(Some(Method::Spp)));
    }

    #[test]
    fn observation_file_names() {
        for ok in ["veh0.obs", "a.rnx", "site0010.24o", "x.obs.gz", "Y.OBS"] {
            assert!(is_obs_name(ok), "{ok}");
        }
        for no in [".veh0.obs.tmp-12", "nav.24n", "notes.txt", "veh.obs.tmp"] {
            assert!(!is_obs_name(no), "{no}");
        }
    }
}
