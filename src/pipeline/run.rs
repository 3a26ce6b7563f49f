//! One estimator on one run: `coopnav run`, and the unit of work of `batch` and `reproduce`.
use super::{check_truth_on_map, input_err, io_err, MapInput, PipelineError, Progress, RunLogs};
use crate::estimate::{self, Context, EstimatorConfig, Method};
use crate::frames::GpsTime;
use crate::gnss::truth::Truth;
use crate::gnss::{ObsLog, System, Systems};
use crate::output::{write_method_results, Collector, MethodOutput, OutputSet, RunInfo};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The true common bias of every GPS satellite at the first truth epoch at or after `t0` (1 ms
/// tolerance): what `rbpf_paper` seeds its particles from (PRN -> m; the estimators are
/// GPS-only, see [`estimator_logs`]).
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
        .filter(|c| c.time.diff_s(&first).abs() < 1e-3 && c.sat.system == System::Gps)
        .map(|c| (c.sat.prn, c.common_m))
        .collect()
}

/// The observation logs as the estimators take them: GPS only. Every estimator (`spp`,
/// `ekf`, `static`, `smoothed_static`, `rbpf`, `rbpf_paper`) models one receiver clock and
/// numbers its satellites, common biases and random streams by GPS PRN; a Galileo satellite
/// would need an inter-system bias state and its own numbering, which they do not have yet.
/// So a mixed GPS + Galileo log gives exactly the results of its GPS-only twin. This is the
/// one place the pipeline drops Galileo; `coopnav spp` uses both systems.
pub fn estimator_logs(logs: &[ObsLog]) -> std::borrow::Cow<'_, [ObsLog]> {
    if logs.iter().all(|l| !l.systems().galileo) {
        return std::borrow::Cow::Borrowed(logs);
    }
    std::borrow::Cow::Owned(logs.iter().map(|l| l.only(Systems::GPS)).collect())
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
    outputs: OutputSet,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let logs = RunLogs::load(logs_dir)?;
    run_loaded(&logs, map, method, config, out_dir, outputs, progress)
}

/// [`run_method`] on a run already in memory.
pub fn run_loaded(
    logs: &RunLogs,
    map: &MapInput,
    method: Method,
    config: &EstimatorConfig,
    out_dir: &Path,
    outputs: OutputSet,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let est_err = |source| PipelineError::Estimate {
        run: logs.dir.clone(),
        method: method.to_string(),
        source,
    };
    // The one check of the configuration on this path; the estimators take it as checked.
    let valid = config.validate().map_err(|e| est_err(e.into()))?;
    if let Some(truth) = &logs.truth {
        check_truth_on_map(truth, &map.map).map_err(|m| input_err(&logs.dir, m))?;
    }
    let gps_logs = estimator_logs(&logs.logs);
    let ground_m = (config.map.ground_height_m)
        .metres_or_else(|| estimate::auto_ground_height_m(&gps_logs, &logs.nav).unwrap_or(0.0));
    let ctx = Context::new(map.proj.clone(), &map.map, ground_m);
    let approx = (map.proj).net_to_geodetic([ctx.start_xy[0], ctx.start_xy[1], ground_m]);
    let epochs = estimate::input::group_epochs(&gps_logs, &logs.nav, &approx);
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
    let mut est = estimate::build(method, ctx, &valid, truth_bias).map_err(est_err)?;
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
        outputs,
        fault_exclusions: crate::output::fault_exclusions(&sink.estimates),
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
        &MethodOutput {
            estimates: &sink.estimates,
            common_bias: &sink.common_bias,
            truth: logs.truth.as_ref(),
        },
        &map.map,
        &map.proj,
        outputs,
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
