//! `coopnav reproduce`: the paper's experiment end to end (emulate, run every method, score),
//! resumable, with one progress bar over the whole job.
use super::{
    check_methods, emulate_run, input_err, io_err, is_complete, is_non_empty_dir, made_with,
    preset_name, relative_path, resolve_buildings, results_dir, run_loaded, scan_trace_on_net,
    stage_cost, DefaultSystems, EmulateSpec, JobShare, PipelineError, Progress, RunLogs,
    COST_UNITS,
};
use crate::estimate::{EstimatorConfig, Method};
use crate::frames::Geodetic;
use crate::gnss::emulator::{EmulatorConfig, Manifest};
use crate::output::{OutputKind, OutputSet};
use crate::score::{self, Report, ScoreParams, SuiteReport};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The emulator presets of the paper's two noise models, in the paper's order.
pub const PAPER_PRESETS: [&str; 2] = [score::PAPER_MULTIPATH_FREE, score::PAPER_MULTIPATH];

/// What `reproduce` writes by default: the CSV results that scoring reads and the report's
/// plots. MCAP and TUM files (for Foxglove and trajectory tools) are a `--outputs` away, or
/// `coopnav run` on one of the emulated runs in `OUT/logs/`.
pub const REPRODUCE_OUTPUTS: [OutputKind; 2] = [OutputKind::Csv, OutputKind::Plots];

/// Default number of Monte-Carlo seeds of `coopnav reproduce` per noise model.
pub const DEFAULT_SEEDS: u64 = 20;

/// What [`reproduce`] does.
#[derive(Debug, Clone)]
pub struct ReproduceOptions {
    /// The scenarios, run as one job; one scenario writes into `out`, several each into
    /// `out/NAME` with the suite's report in `out`.
    pub scenarios: Vec<ScenarioInput>,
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
    /// The files to write ([`REPRODUCE_OUTPUTS`] by default); CSV is needed, as scoring
    /// reads it.
    pub outputs: OutputSet,
    /// Output directory.
    pub out: PathBuf,
    /// Start again: remove the outputs of an earlier reproduce in `out` instead of resuming.
    pub force: bool,
}

/// What a [`reproduce`] did.
#[derive(Debug, Clone)]
pub struct ReproduceSummary {
    /// The scored report of each scenario, in the order given.
    pub reports: Vec<Report>,
    /// The scenario × preset × method matrix of those reports.
    pub suite: SuiteReport,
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
    /// The output kinds written.
    outputs: OutputSet,
    /// The estimator configuration.
    configuration: serde_json::Value,
    coopnav_version: String,
}

impl ReproduceRecord {
    fn of(
        opts: &ReproduceOptions,
        sc: &ScenarioInput,
        dir: &Path,
    ) -> Result<ReproduceRecord, PipelineError> {
        let file = |p: &Path| -> Result<(String, u64), PipelineError> {
            let len = std::fs::metadata(p).map_err(io_err(p))?.len();
            Ok((relative_path(p, dir).display().to_string(), len))
        };
        // Through text, as the file on disk is read, so that both numbers are parsed alike.
        let text = serde_json::to_string(&opts.config).expect("configuration serialises");
        Ok(ReproduceRecord {
            scenario: sc.name.clone(),
            net: file(&sc.net)?,
            fcd: file(&sc.fcd)?,
            origin: opts.origin.map(|g| [g.lat_deg(), g.lon_deg(), g.height_m]),
            seeds: opts.seeds,
            presets: opts.presets.clone(),
            methods: opts.methods.iter().map(|m| m.to_string()).collect(),
            outputs: opts.outputs,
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

/// A scenario of a [`reproduce`]: a SUMO network and a trace driven on it.
#[derive(Debug, Clone)]
pub struct ScenarioInput {
    /// Scenario name (report title, directory of a multi-scenario reproduce).
    pub name: String,
    /// SUMO network.
    pub net: PathBuf,
    /// SUMO FCD trace.
    pub fcd: PathBuf,
}

/// The directory of scenario `i`'s outputs: `out` itself for a single scenario, `out/NAME`
/// for a suite.
fn scenario_dir(opts: &ReproduceOptions, i: usize) -> PathBuf {
    if opts.scenarios.len() == 1 {
        opts.out.clone()
    } else {
        opts.out.join(&opts.scenarios[i].name)
    }
}

/// The emulated runs and (run, method) jobs of one scenario still to be done.
struct RunPlan<'a> {
    scenario: usize,
    id: String,
    preset: &'a str,
    cfg: &'a EmulatorConfig,
    seed: u64,
    emulate: bool,
    methods: Vec<Method>,
}

/// One scenario, checked and loaded, with its plan.
struct Prepared<'a> {
    map: super::MapInput,
    trace: super::TraceScan,
    dir: PathBuf,
    plan: Vec<RunPlan<'a>>,
    runs_reused: usize,
    jobs_reused: usize,
}

/// Checks what an earlier reproduce left in `dir`: it resumes when its record is `record`,
/// `force` removes it, anything else is refused.
fn check_record(record: &ReproduceRecord, dir: &Path, force: bool) -> Result<(), PipelineError> {
    let record_path = dir.join(REPRODUCE_RECORD);
    if is_non_empty_dir(dir)? {
        if force {
            remove_reproduce_outputs(dir)?;
        } else if record_path.is_file() {
            let bytes = std::fs::read(&record_path).map_err(io_err(&record_path))?;
            let disk: ReproduceRecord = serde_json::from_slice(&bytes).map_err(|e| {
                input_err(
                    &record_path,
                    format!("not a record of coopnav reproduce: {e}; pass --force to start again"),
                )
            })?;
            let diff = disk.differences(record);
            if !diff.is_empty() {
                return Err(input_err(
                    dir,
                    format!(
                        "holds the outputs of a reproduce made differently ({}); pass --force \
                         to start again, or give another --out",
                        diff.join("; ")
                    ),
                ));
            }
        } else {
            return Err(PipelineError::OutputExists {
                path: dir.to_path_buf(),
                note: format!(
                    " (a reproduce resumes only an earlier reproduce's output, which has {REPRODUCE_RECORD})"
                ),
            });
        }
    }
    Ok(())
}

/// The top of a multi-scenario `out`: only the scenarios' directories and the suite's
/// reports may be there already (a resumed suite); `force` removes the suite's reports (each
/// scenario's directory is then started again on its own).
fn check_suite_dir(opts: &ReproduceOptions) -> Result<(), PipelineError> {
    if !is_non_empty_dir(&opts.out)? {
        return Ok(());
    }
    let rd = std::fs::read_dir(&opts.out).map_err(io_err(&opts.out))?;
    for e in rd {
        let e = e.map_err(io_err(&opts.out))?;
        let name = e.file_name().to_string_lossy().into_owned();
        let known =
            SUITE_REPORTS.contains(&name.as_str()) || opts.scenarios.iter().any(|s| s.name == name);
        if !known {
            return Err(PipelineError::OutputExists {
                path: opts.out.clone(),
                note: format!(
                    " (it holds {name:?}; a scenario suite resumes only an earlier suite of the \
                     same scenarios)"
                ),
            });
        }
    }
    if opts.force {
        for f in SUITE_REPORTS {
            let p = opts.out.join(f);
            if p.exists() {
                std::fs::remove_file(&p).map_err(io_err(&p))?;
            }
        }
    }
    Ok(())
}

/// The suite's own files at the top of a multi-scenario `out`.
const SUITE_REPORTS: [&str; 2] = ["report.json", "report.md"];

fn prepare<'a>(
    opts: &ReproduceOptions,
    i: usize,
    cfgs: &'a [(String, EmulatorConfig)],
) -> Result<Prepared<'a>, PipelineError> {
    let sc = &opts.scenarios[i];
    let dir = scenario_dir(opts, i);
    let record = ReproduceRecord::of(opts, sc, &dir)?;
    check_record(&record, &dir, opts.force)?;
    let (map, trace) = scan_trace_on_net(&sc.net, &sc.fcd, opts.origin)?;
    std::fs::create_dir_all(&dir).map_err(io_err(&dir))?;
    let record_path = dir.join(REPRODUCE_RECORD);
    let text = serde_json::to_string_pretty(&record).expect("record serialises") + "\n";
    crate::util::write_atomic(&record_path, text.as_bytes()).map_err(io_err(&record_path))?;
    let logs_root = dir.join("logs");
    let results_root = dir.join("results");
    let mut plan = Vec::new();
    let (mut runs_reused, mut jobs_reused) = (0, 0);
    for (preset, cfg) in cfgs {
        for seed in 1..=opts.seeds {
            let id = reproduce_run_id(preset, seed);
            let run_dir = logs_root.join(&id);
            let mp = run_dir.join("manifest.json");
            let emulate = !mp.is_file();
            if !emulate {
                let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
                let m: Manifest = serde_json::from_slice(&bytes)
                    .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?;
                if m.seed != seed
                    || m.preset != *preset
                    || m.config != super::emulate::recorded_config(cfg)
                {
                    return Err(PipelineError::ConfigurationChanged { path: run_dir });
                }
                runs_reused += 1;
            }
            let mut methods = Vec::new();
            let mut defaults = DefaultSystems::new(&run_dir);
            for &m in &opts.methods {
                let d = results_dir(&results_root, &id, m.as_str());
                if emulate || !is_complete(&d) {
                    methods.push(m);
                } else if made_with(&d, m, &opts.config, opts.outputs, &mut defaults, None)? {
                    jobs_reused += 1;
                } else {
                    return Err(PipelineError::ConfigurationChanged { path: d });
                }
            }
            plan.push(RunPlan {
                scenario: i,
                id,
                preset,
                cfg,
                seed,
                emulate,
                methods,
            });
        }
    }
    Ok(Prepared {
        map,
        trace,
        dir,
        plan,
        runs_reused,
        jobs_reused,
    })
}

/// The paper's experiment end to end, on one scenario or a suite of them: emulates every
/// (preset, seed) into `OUT/logs/`, runs every method into `OUT/results/RUN/METHOD/`, scores
/// them into `OUT/report.json`, `OUT/report.md` and `OUT/plots/`, and records what it was made
/// from in `OUT/reproduce.json`. With several scenarios each gets that layout in `OUT/NAME/`,
/// and `OUT/report.json` / `OUT/report.md` hold the suite ([`SuiteReport`]). All of it is one
/// job over the same threads and one `progress`.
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
    if !opts.outputs.has(OutputKind::Csv) {
        return Err(input_err(
            Path::new("--outputs"),
            "reproduce scores the runs, which needs csv among the outputs",
        ));
    }
    if opts.seeds == 0 {
        return Err(input_err(
            Path::new("--seeds"),
            "at least one seed is needed",
        ));
    }
    if opts.scenarios.is_empty() {
        return Err(input_err(
            Path::new("--scenario"),
            "at least one scenario is needed",
        ));
    }
    for (i, s) in opts.scenarios.iter().enumerate() {
        if opts.scenarios[..i].iter().any(|t| t.name == s.name) {
            return Err(input_err(
                Path::new("--scenario"),
                format!("scenario {:?} is given twice", s.name),
            ));
        }
    }
    let mut cfgs = Vec::new();
    for p in &opts.presets {
        let name = preset_name(p).map_err(|e| input_err(Path::new("--presets"), e))?;
        if cfgs.iter().any(|(n, _)| n == name) {
            return Err(input_err(
                Path::new("--presets"),
                format!("preset {name:?} is given twice"),
            ));
        }
        let cfg = EmulatorConfig::preset(name).expect("known preset");
        cfgs.push((name.to_string(), cfg));
    }
    if opts.scenarios.len() > 1 {
        check_suite_dir(opts)?;
    }
    let scenarios: Vec<Prepared> = (0..opts.scenarios.len())
        .map(|i| prepare(opts, i, &cfgs))
        .collect::<Result<_, _>>()?;
    let plan: Vec<&RunPlan> = scenarios.iter().flat_map(|s| &s.plan).collect();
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
    let jobs: Vec<Result<(), PipelineError>> = plan
        .par_iter()
        .filter(|r| r.emulate || !r.methods.is_empty())
        .flat_map_iter(|r| {
            let sc = &scenarios[r.scenario];
            let input = &opts.scenarios[r.scenario];
            let dir = sc.dir.join("logs").join(&r.id);
            let emulated = if r.emulate {
                let share = JobShare::new(progress, units(None));
                share.set_total(sc.trace.vehicles.len().max(1) as u64);
                let m = resolve_buildings(r.cfg, &sc.map, None).and_then(|buildings| {
                    let spec = EmulateSpec {
                        trace: super::TraceInput::Stream(&sc.trace),
                        map: &sc.map,
                        fcd_path: &input.fcd,
                        scenario: &input.name,
                        preset: r.preset,
                        cfg: r.cfg,
                        config_path: None,
                        nav: None,
                        seed: r.seed,
                        buildings: buildings.as_ref().map(|(p, b)| (p.as_path(), b.as_slice())),
                    };
                    emulate_run(&spec, &dir, &|| share.inc(1))
                });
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
                                &sc.map,
                                m,
                                &opts.config,
                                &results_dir(&sc.dir.join("results"), &r.id, m.as_str()),
                                opts.outputs,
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
    let mut reports = Vec::new();
    for sc in &scenarios {
        reports.push(super::score(
            &sc.dir.join("logs"),
            &sc.dir.join("results"),
            &sc.map,
            ScoreParams::default(),
            &sc.dir,
            opts.outputs.has(OutputKind::Plots),
        )?);
    }
    let suite = SuiteReport::from_reports(&reports)?;
    if opts.scenarios.len() > 1 {
        score::write_suite_report(&opts.out, &suite)?;
    }
    progress.inc(score_units);
    Ok(ReproduceSummary {
        reports,
        suite,
        runs: n_runs,
        runs_reused: scenarios.iter().map(|s| s.runs_reused).sum(),
        jobs: n_jobs,
        jobs_reused: scenarios.iter().map(|s| s.jobs_reused).sum(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
