//! `coopnav batch`: every method on every stored run under a root, resumable and shardable.
use super::{
    find_runs, input_err, io_err, is_non_empty_dir, run_default_systems, run_id, run_loaded,
    stage_cost, JobShare, MapInput, PipelineError, Progress, RunLogs, RunSummary, COST_UNITS,
};
use crate::estimate::{self, EstimatorConfig, Method};
use crate::gnss::Systems;
use crate::output::{OutputSet, RunSystems};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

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

/// The default satellite systems of one run ([`run_default_systems`]), read at most once
/// however many of its methods' results [`made_with`] checks.
pub(super) struct DefaultSystems<'a> {
    run_dir: &'a Path,
    read: Option<Systems>,
}

impl<'a> DefaultSystems<'a> {
    /// Nothing is read until [`DefaultSystems::get`].
    pub(super) fn new(run_dir: &'a Path) -> DefaultSystems<'a> {
        DefaultSystems {
            run_dir,
            read: None,
        }
    }

    fn get(&mut self) -> Result<Systems, PipelineError> {
        if let Some(s) = self.read {
            return Ok(s);
        }
        let s = run_default_systems(self.run_dir)?;
        self.read = Some(s);
        Ok(s)
    }
}

/// Whether the complete results in `dir` were made with `config`, hold `outputs` and used the
/// systems that `asked` (`--systems`, `None`: the default) selects on the run whose default
/// systems `run` gives (as `run.json` records them).
///
/// A `run.json` without systems is GPS by default ([`RunSystems::GPS_BY_DEFAULT`]), or was
/// written before the record existed, by a coopnav that may have used Galileo where the run
/// has it. So it counts as made with GPS when the run has no Galileo to use (its results are
/// reused with GPS asked for or by default), and as made with other systems otherwise: which
/// systems such a result used on a mixed run cannot be decided.
pub(super) fn made_with(
    dir: &Path,
    method: Method,
    config: &EstimatorConfig,
    outputs: OutputSet,
    run: &mut DefaultSystems,
    asked: Option<Systems>,
) -> Result<bool, PipelineError> {
    let p = dir.join("run.json");
    let bytes = std::fs::read(&p).map_err(io_err(&p))?;
    let v: serde_json::Value = serde_json::from_slice(&bytes)
        .map_err(|e| input_err(&p, format!("not a coopnav run.json: {e}")))?;
    // Through text, as run.json was, so that both numbers are parsed alike.
    let text =
        serde_json::to_string(&method.effective_config(config)).expect("configuration serialises");
    let now: serde_json::Value = serde_json::from_str(&text).expect("own JSON parses");
    // Results written before the selection existed hold every kind.
    let disk_outputs = match v.get("outputs") {
        None => OutputSet::legacy(),
        Some(o) => serde_json::from_value(o.clone())
            .map_err(|e| input_err(&p, format!("not a coopnav run.json: outputs: {e}")))?,
    };
    if v.get("configuration") != Some(&now) || disk_outputs != outputs {
        return Ok(false);
    }
    let recorded: Option<RunSystems> = match v.get("systems") {
        None => None,
        Some(s) => Some(
            serde_json::from_value(s.clone())
                .map_err(|e| input_err(&p, format!("not a coopnav run.json: systems: {e}")))?,
        ),
    };
    Ok(match (recorded, asked) {
        // The same request on the same logs selects the same systems.
        (Some(r), a) if r.requested == a => true,
        (Some(r), Some(a)) => r.used == a,
        (Some(r), None) => r.used == run.get()?,
        (None, a) => {
            let default = run.get()?;
            default == Systems::GPS && a.unwrap_or(default) == Systems::GPS
        }
    })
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
    /// The result files to write.
    pub outputs: OutputSet,
    /// Recompute the shard's jobs even when complete, and write into an `out` that is not the
    /// results root of an earlier batch (nothing else in it is removed).
    pub force: bool,
    /// The systems the estimators use (`None`: each run's default, [`RunLogs::systems`]).
    pub systems: Option<Systems>,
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
    /// One line per observation file of the runs read with dropped pseudo-ranges, sorted.
    pub warnings: Vec<String>,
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
pub(super) fn check_methods(methods: &[Method]) -> Result<(), PipelineError> {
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
        let mut defaults = DefaultSystems::new(r);
        for &m in &opts.methods {
            let d = results_dir(&opts.out, &id, m.as_str());
            if opts.force || !is_complete(&d) {
                pending.push(m);
            } else if !made_with(
                &d,
                m,
                &opts.config,
                opts.outputs,
                &mut defaults,
                opts.systems,
            )? {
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
    let warnings = std::sync::Mutex::new(Vec::new());
    let results: Vec<Result<RunSummary, PipelineError>> = todo
        .par_iter()
        .flat_map_iter(|(dir, methods)| {
            let logs = RunLogs::load(dir).and_then(|mut l| {
                l.select_systems(opts.systems)?;
                Ok(l)
            });
            if let Ok(l) = &logs {
                let w = l.dropped_pseudorange_warnings();
                warnings.lock().expect("no panic holds it").extend(w);
            }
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
                            opts.outputs,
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
    summary.warnings = warnings.into_inner().expect("no panic holds it");
    summary.warnings.sort();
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
}
