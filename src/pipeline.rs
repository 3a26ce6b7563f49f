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
use crate::estimate::config::BiasInit;
use crate::estimate::{self, Context, EstimateError, EstimatorConfig};
use crate::frames::{Geodetic, GpsTime, NetProjection};
use crate::gnss::emulator::run_dir::write_run_dir;
use crate::gnss::emulator::{emulate_with_progress, synthetic_nav_for, EmulatorConfig, Manifest};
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

fn input_err(path: &Path, message: impl Into<String>) -> PipelineError {
    PipelineError::Input {
        path: path.to_path_buf(),
        message: message.into(),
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

/// The configuration a method actually runs with (`rbpf_paper` uses the paper's preset).
fn effective_config(method: &str, config: &EstimatorConfig) -> EstimatorConfig {
    if method == "rbpf_paper" {
        config.paper_preset()
    } else {
        config.clone()
    }
}

/// Whether the complete results in `dir` were made with `config` (as `run.json` records it).
fn made_with(dir: &Path, method: &str, config: &EstimatorConfig) -> Result<bool, PipelineError> {
    let p = dir.join("run.json");
    let bytes = std::fs::read(&p).map_err(io_err(&p))?;
    let v: serde_json::Value = serde_json::from_slice(&bytes)
        .map_err(|e| input_err(&p, format!("not a coopnav run.json: {e}")))?;
    // Through text, as run.json was, so that both numbers are parsed alike.
    let text =
        serde_json::to_string(&effective_config(method, config)).expect("configuration serialises");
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
    pub fn load(dir: &Path) -> Result<RunLogs, PipelineError> {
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

/// Whether `method` with `config` reads the true common biases (the one labelled truth use).
pub fn needs_truth(method: &str, config: &EstimatorConfig) -> bool {
    method == "rbpf_paper" || (method == "rbpf" && config.rbpf.init == BiasInit::Truth)
}

/// What one (run, method) job did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Run id.
    pub run: String,
    /// Method.
    pub method: String,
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
    method: &str,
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
    method: &str,
    config: &EstimatorConfig,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let est_err = |source| PipelineError::Estimate {
        run: logs.dir.clone(),
        method: method.to_string(),
        source,
    };
    if !estimate::METHODS.contains(&method) {
        return Err(est_err(EstimateError::UnknownMethod(method.to_string())));
    }
    config.validate().map_err(|e| est_err(e.into()))?;
    let ctx = Context::new(map.proj.clone(), &map.map, config.map.ground_height_m);
    let approx =
        map.proj
            .net_to_geodetic([ctx.start_xy[0], ctx.start_xy[1], config.map.ground_height_m]);
    let epochs = estimate::input::group_epochs(&logs.logs, &logs.nav, &approx);
    if epochs.is_empty() {
        return Err(input_err(
            &logs.dir.join("obs"),
            "no usable observation epoch",
        ));
    }
    let truth_bias = if needs_truth(method, config) {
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
    let effective = effective_config(method, config);
    let mut est = estimate::build(method, ctx, config, truth_bias).map_err(est_err)?;
    progress.set_total(epochs.len() as u64);
    let mut sink = Collector::default();
    let t = Instant::now();
    for e in &epochs {
        est.step(e, &mut sink).map_err(est_err)?;
        progress.inc(1);
    }
    let run_time_s = t.elapsed().as_secs_f64();
    let info = RunInfo {
        method: method.to_string(),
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
    let files = write_method_results(
        out_dir,
        &info,
        &sink.estimates,
        &sink.common_bias,
        &map.map,
        &map.proj,
        logs.truth.as_ref(),
    )?;
    Ok(RunSummary {
        run: logs.id.clone(),
        method: method.to_string(),
        epochs: epochs.len(),
        vehicle_estimates: sink.estimates.len(),
        run_time_s,
        files,
    })
}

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
    pub methods: Vec<String>,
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

fn check_methods(methods: &[String]) -> Result<(), PipelineError> {
    if methods.is_empty() {
        return Err(input_err(Path::new("--methods"), "no method given"));
    }
    for m in methods {
        if !estimate::METHODS.contains(&m.as_str()) {
            return Err(input_err(
                Path::new("--methods"),
                EstimateError::UnknownMethod(m.clone()).to_string(),
            ));
        }
    }
    Ok(())
}

/// Runs every method on every run of the shard, in parallel, skipping (run, method) pairs
/// whose results are complete (resume). A failed job does not stop the others; the first
/// failure is returned after all have run. `progress` counts jobs.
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
    let mut todo: Vec<(PathBuf, Vec<String>)> = Vec::new();
    for r in &runs {
        let id = run_id(r);
        let mut pending = Vec::new();
        for m in &opts.methods {
            let d = results_dir(&opts.out, &id, m);
            if opts.force || !is_complete(&d) {
                pending.push(m.clone());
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
    progress.set_total(total as u64);
    let results: Vec<Result<RunSummary, PipelineError>> = todo
        .par_iter()
        .flat_map_iter(|(dir, methods)| {
            let logs = RunLogs::load(dir);
            let out: Vec<Result<RunSummary, PipelineError>> = match logs {
                Err(e) => {
                    progress.inc(methods.len() as u64);
                    vec![Err(e)]
                }
                Ok(logs) => methods
                    .par_iter()
                    .map(|m| {
                        let r = run_loaded(
                            &logs,
                            map,
                            m,
                            &opts.config,
                            &results_dir(&opts.out, &logs.id, m),
                            &(),
                        );
                        progress.inc(1);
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

/// Scores every results directory under `results` against the truth of the runs under `logs`,
/// and writes `report.json`, `report.md` and `plots/` into `out`. The report's configuration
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
    let mut scenario = None;
    for d in &run_dirs {
        let mp = d.join("manifest.json");
        if let Ok(bytes) = std::fs::read(&mp) {
            if let Ok(m) = serde_json::from_slice::<Manifest>(&bytes) {
                scenario = Some(m.scenario);
                break;
            }
        }
    }
    let scorer = score::score_results_dir(
        results,
        |id| {
            let dir = by_id
                .get(id)
                .ok_or_else(|| format!("no run directory {id} under {}", logs.display()))?;
            read_truth(&dir.join("truth")).map_err(|e| e.to_string())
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

/// Emulates one run of a trace with a preset and seed into `out` (what `coopnav emulate`
/// writes: `obs/`, `nav.rnx`, `truth/`, `manifest.json`), through [`write_run_dir_atomic`].
#[allow(clippy::too_many_arguments)]
pub fn emulate_run(
    traj: &crate::sumo::Trajectories,
    map: &MapInput,
    fcd_path: &Path,
    scenario: &str,
    preset: &str,
    cfg: &EmulatorConfig,
    seed: u64,
    out: &Path,
) -> Result<Manifest, PipelineError> {
    let nav = synthetic_nav_for(traj, cfg);
    let run = emulate_with_progress(traj, &map.map, &map.proj, &nav, cfg, seed, &|| {})
        .map_err(|e| input_err(fcd_path, format!("emulating: {e}")))?;
    let manifest = Manifest {
        scenario: scenario.to_string(),
        net_path: map.path.display().to_string(),
        fcd_path: fcd_path.display().to_string(),
        nav_path: None,
        preset: preset.to_string(),
        config_path: None,
        seed,
        config: cfg.clone(),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        vehicles: run.logs.len(),
        vehicle_epochs: run.truth.samples.len(),
        obs_files: Default::default(),
    };
    let opts = ObsWriteOptions {
        comments: vec![
            format!("coopnav emulate, preset {preset}, seed {seed}"),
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
    pub methods: Vec<String>,
    /// Estimator configuration.
    pub config: EstimatorConfig,
    /// Output directory.
    pub out: PathBuf,
    /// Replace the outputs of an earlier reproduce in `out`.
    pub force: bool,
}

/// The run id of (preset, seed) in `reproduce`'s `logs/` and `results/`.
pub fn reproduce_run_id(preset: &str, seed: u64) -> String {
    format!("{preset}-s{seed:04}")
}

/// The paper's experiment end to end: emulates every (preset, seed) into `OUT/logs/`, runs
/// every method into `OUT/results/RUN/METHOD/`, scores them into `OUT/report.json`,
/// `OUT/report.md` and `OUT/plots/`. An `out` with contents is an error unless `force`
/// ([`check_output_dir`]), which removes (only) those outputs first. `progress` counts emulations, method runs and the
/// scoring step.
pub fn reproduce(
    opts: &ReproduceOptions,
    progress: &dyn Progress,
) -> Result<Report, PipelineError> {
    check_methods(&opts.methods)?;
    if opts.seeds == 0 {
        return Err(input_err(
            Path::new("--seeds"),
            "at least one seed is needed",
        ));
    }
    let mut cfgs = Vec::new();
    for p in &opts.presets {
        let cfg = EmulatorConfig::preset(p).ok_or_else(|| {
            input_err(
                Path::new("--presets"),
                format!("unknown emulator preset {p:?}"),
            )
        })?;
        cfgs.push((p.clone(), cfg));
    }
    check_output_dir(&opts.out, opts.force)?;
    if opts.out.exists() {
        for d in ["logs", "results", "plots"] {
            let p = opts.out.join(d);
            if p.exists() {
                std::fs::remove_dir_all(&p).map_err(io_err(&p))?;
            }
        }
        for f in ["report.json", "report.md"] {
            let p = opts.out.join(f);
            if p.exists() {
                std::fs::remove_file(&p).map_err(io_err(&p))?;
            }
        }
    }
    let map = MapInput::load(&opts.net, opts.origin)?;
    let traj = crate::sumo::read_fcd(&opts.fcd).map_err(|e| input_err(&opts.fcd, e.to_string()))?;
    let logs_root = opts.out.join("logs");
    let results_root = opts.out.join("results");
    let runs: Vec<(String, &EmulatorConfig, u64)> = cfgs
        .iter()
        .flat_map(|(p, c)| (1..=opts.seeds).map(move |s| (p.clone(), c, s)))
        .collect();
    let n_runs = runs.len() as u64;
    progress.set_total(n_runs + n_runs * opts.methods.len() as u64 + 1);
    progress.message("emulating and estimating");
    let jobs: Vec<Result<(), PipelineError>> = runs
        .par_iter()
        .flat_map_iter(|(preset, cfg, seed)| {
            let id = reproduce_run_id(preset, *seed);
            let dir = logs_root.join(&id);
            let r = emulate_run(
                &traj,
                &map,
                &opts.fcd,
                &opts.scenario,
                preset,
                cfg,
                *seed,
                &dir,
            )
            .and_then(|_| RunLogs::load(&dir));
            progress.inc(1);
            let out: Vec<Result<(), PipelineError>> = match r {
                Err(e) => {
                    progress.inc(opts.methods.len() as u64);
                    vec![Err(e)]
                }
                Ok(logs) => opts
                    .methods
                    .par_iter()
                    .map(|m| {
                        let r = run_loaded(
                            &logs,
                            &map,
                            m,
                            &opts.config,
                            &results_dir(&results_root, &id, m),
                            &(),
                        )
                        .map(|_| ());
                        progress.inc(1);
                        r
                    })
                    .collect(),
            };
            out
        })
        .collect();
    let total = jobs.len();
    let mut failures: Vec<PipelineError> = jobs.into_iter().filter_map(|r| r.err()).collect();
    if !failures.is_empty() {
        return Err(PipelineError::Batch {
            failed: failures.len(),
            total,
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
    progress.inc(1);
    Ok(report)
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
    fn observation_file_names() {
        for ok in ["veh0.obs", "a.rnx", "site0010.24o", "x.obs.gz", "Y.OBS"] {
            assert!(is_obs_name(ok), "{ok}");
        }
        for no in [".veh0.obs.tmp-12", "nav.24n", "notes.txt", "veh.obs.tmp"] {
            assert!(!is_obs_name(no), "{no}");
        }
    }
}
