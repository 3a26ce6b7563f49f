//! One estimator on one run: `coopnav run`, and the unit of work of `batch` and `reproduce`.
use super::{input_err, io_err, MapInput, PipelineError, Progress, RunLogs};
use crate::estimate::{self, Context, EstimatorConfig, Method};
use crate::frames::GpsTime;
use crate::gnss::truth::{Truth, TruthIndex};
use crate::gnss::{SatId, Systems};
use crate::output::{write_run_info, Collector, OutputSet, ResultsWriter, RunInfo, TruthSource};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The true common bias of every satellite of `systems` at the first truth epoch at or after
/// `t0` (1 ms tolerance): what `rbpf_paper` seeds its particles from (satellite -> m).
pub fn truth_common_bias_at(truth: &Truth, t0: &GpsTime, systems: Systems) -> BTreeMap<SatId, f64> {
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
        .filter(|c| c.time.diff_s(&first).abs() < 1e-3 && systems.contains(c.sat.system))
        .map(|c| (c.sat, c.common_m))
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
    outputs: OutputSet,
    progress: &dyn Progress,
) -> Result<RunSummary, PipelineError> {
    let logs = RunLogs::load(logs_dir)?;
    run_loaded(&logs, map, method, config, out_dir, outputs, progress)
}

/// [`run_method`] on a run already found ([`RunLogs::load`]): its observation files are read
/// epoch by epoch in time order across vehicles and every estimator epoch's results go to the
/// writers as they come ([`ResultsWriter`]), so memory holds the vehicles on the road, not the
/// run. The files are written into a temporary directory beside `out_dir` and moved into
/// place complete: an error leaves nothing new in `out_dir`.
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
    if logs.truth.is_some() {
        (logs.truth_lanes)
            .check_on_map(&map.map)
            .map_err(|m| input_err(&logs.dir, m))?;
    }
    let ground_m = match config.map.ground_height_m {
        crate::estimate::config::GroundHeight::Metres(m) => m,
        crate::estimate::config::GroundHeight::Auto => {
            let first = logs.first_epochs(estimate::AUTO_HEIGHT_WINDOW_S)?;
            estimate::auto_ground_height_m(&first, &logs.nav).unwrap_or(0.0)
        }
    };
    let ctx = Context::new(map.proj.clone(), &map.map, ground_m);
    let approx = (map.proj).net_to_geodetic([ctx.start_xy[0], ctx.start_xy[1], ground_m]);
    let mut epochs = logs.epochs(&approx);
    let Some(first) = epochs.next_group()? else {
        return Err(input_err(
            &logs.dir.join("obs"),
            "no usable observation epoch",
        ));
    };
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
        let b = truth_common_bias_at_index(truth, &first.time, logs.systems)
            .map_err(|e| input_err(&logs.dir.join("truth"), e.to_string()))?;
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
    progress.set_total(logs.vehicle_epochs() as u64);
    // Temporary files of a killed earlier run in this directory go.
    crate::util::remove_stale_temps(out_dir).map_err(io_err(out_dir))?;
    // Written beside `out_dir` and moved into place complete: a writer that fails half-way
    // (e.g. a non-finite common bias) leaves nothing new in `out_dir`.
    let staging = crate::util::AtomicDir::create(out_dir).map_err(io_err(out_dir))?;
    // Name the results directory, not its temporary twin.
    let out_err = |e: crate::output::OutputError| {
        let (tmp, out) = (staging.path().display(), out_dir.display());
        let m = e.to_string().replace(&tmp.to_string(), &out.to_string());
        let m = [format!("{out}:0: "), format!("{out}: ")]
            .iter()
            .find_map(|p| m.strip_prefix(p.as_str()))
            .map_or(m.clone(), str::to_string);
        input_err(out_dir, m)
    };
    let truth_source = logs.truth.as_ref().map(|t| t as &dyn TruthSource);
    let mut writer =
        ResultsWriter::create(staging.path(), &map.map, &map.proj, truth_source, outputs)
            .map_err(out_err)?;
    // Per vehicle id: its observation files not finished yet (a vehicle's files are completed
    // when the last one ends).
    let mut open_files: HashMap<&str, usize> = HashMap::new();
    for f in &logs.obs {
        *open_files.entry(f.marker_name.as_str()).or_default() += 1;
    }
    let mut step = Collector {
        wants_diagnostics: outputs.has(crate::output::OutputKind::Diagnostics),
        ..Default::default()
    };
    let (mut n_epochs, mut n_estimates) = (0usize, 0usize);
    let mut fault_exclusions = BTreeMap::new();
    // The estimator's own time, without the reading and writing around it.
    let mut run_time = std::time::Duration::ZERO;
    // Of the last epochs with estimates, whether every estimate was re-seeded: a filter that
    // re-initialises all the time is not filtering (and may spin); it stops and says so.
    let mut reseeds = std::collections::VecDeque::with_capacity(RESEED_WINDOW_EPOCHS);
    let mut next = Some(first);
    while let Some(e) = next {
        step.clear();
        let t = Instant::now();
        est.step(&e, &mut step).map_err(est_err)?;
        run_time += t.elapsed();
        let new = &step.estimates;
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
        for v in new {
            crate::output::add_fault_exclusions(&mut fault_exclusions, v);
        }
        n_estimates += new.len();
        n_epochs += 1;
        writer
            .epoch(&step.estimates, &step.common_bias)
            .map_err(out_err)?;
        writer.diagnostics(&step.diagnostics).map_err(out_err)?;
        for i in epochs.take_finished() {
            let id = logs.obs[i].marker_name.as_str();
            let left = open_files.get_mut(id).expect("every file counted");
            *left -= 1;
            if *left == 0 {
                writer.vehicle_done(id).map_err(out_err)?;
            }
        }
        progress.inc(e.vehicles.len() as u64);
        next = epochs.next_group()?;
    }
    if n_estimates == 0 {
        return Err(input_err(
            &logs.dir,
            format!(
                "method {method} produced no estimate in {n_epochs} epochs (no vehicle had a \
                 usable fix: check the elevation mask, the map's height and the \
                 configuration); nothing written"
            ),
        ));
    }
    let run_time_s = run_time.as_secs_f64();
    let info = RunInfo {
        method: method.as_str().to_string(),
        run: logs.id.clone(),
        noise_model: logs.manifest.as_ref().map(|m| m.preset.clone()),
        seed: logs.manifest.as_ref().map(|m| m.seed),
        run_time_s: Some(run_time_s),
        epochs: n_epochs,
        configuration: serde_json::to_value(&effective).expect("configuration serialises"),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        outputs,
        fault_exclusions,
        systems: crate::output::RunSystems {
            used: logs.systems,
            requested: logs.systems_requested,
        },
    };
    let mut files = writer.finish().map_err(out_err)?;
    files.push(write_run_info(staging.path(), &info).map_err(out_err)?);
    let files = (files.iter())
        .filter_map(|p| p.file_name().map(|n| out_dir.join(n)))
        .collect();
    // An earlier complete result is made incomplete first, so that an interruption while the
    // new files replace the old never leaves a directory that looks finished.
    let run_json = out_dir.join("run.json");
    if run_json.exists() {
        std::fs::remove_file(&run_json).map_err(io_err(&run_json))?;
    }
    staging.commit().map_err(io_err(out_dir))?;
    Ok(RunSummary {
        run: logs.id.clone(),
        method,
        epochs: n_epochs,
        vehicle_estimates: n_estimates,
        run_time_s,
        files,
    })
}

/// [`truth_common_bias_at`] read from a run's truth files.
fn truth_common_bias_at_index(
    truth: &TruthIndex,
    t0: &GpsTime,
    systems: Systems,
) -> Result<BTreeMap<SatId, f64>, crate::gnss::truth::TruthError> {
    let mut first: Option<GpsTime> = None;
    truth.common_bias_while(|c| {
        if c.time.diff_s(t0) > -1e-3 && first.is_none_or(|f| c.time.diff_s(&f) < 0.0) {
            first = Some(c.time);
        }
        true
    })?;
    let Some(first) = first else {
        return Ok(BTreeMap::new());
    };
    let mut out = BTreeMap::new();
    truth.common_bias_while(|c| {
        if c.time.diff_s(&first).abs() < 1e-3 && systems.contains(c.sat.system) {
            out.insert(c.sat, c.common_m);
        }
        true
    })?;
    Ok(out)
}

/// Window (epochs with estimates; 10 s at the paper's 10 Hz) in which a run stops when at a
/// quarter of them or more every estimate was re-seeded: a filter that re-initialises that
/// often is not filtering (the shipped presets re-seed a handful of times per run).
const RESEED_WINDOW_EPOCHS: usize = 100;
