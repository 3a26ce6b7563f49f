//! Scoring against ground truth: metrics, Monte-Carlo aggregation, report.json / report.md /
//! report.html, SVG/PNG plots.
//!
//! A [`Scorer`] takes runs one at a time (each a (noise model, method, run) with its estimates
//! and truth), keeps one summary row per run and what the plots need, and builds the
//! [`Report`]:
//!
//! ```no_run
//! # fn demo(runs: Vec<(String, Vec<coopnav::estimate::VehicleEstimate>, f64)>,
//! #         truth: &coopnav::gnss::truth::Truth, map: &coopnav::map::RoadMap)
//! #         -> Result<(), coopnav::score::ScoreError> {
//! use coopnav::score::{plots, write_report, ReportMeta, RunInput, ScoreParams, Scorer};
//! let mut scorer = Scorer::new(ScoreParams::default());
//! for (method, estimates, wall_s) in &runs {
//!     scorer.add_run(&RunInput {
//!         noise_model: "paper-multipath-free", method, run: "seed-1", seed: Some(1),
//!         estimates, common_bias: &[], truth, map, run_time_s: Some(*wall_s),
//!     })?;
//! }
//! let report = scorer.report(&ReportMeta { scenario: "intersection".into(), ..Default::default() });
//! write_report("out".as_ref(), &report)?;
//! plots::render_all("out/plots".as_ref(), scorer.plot_data(), map, &scorer.plot_options())?;
//! # Ok(()) }
//! ```
pub mod html;
pub mod metrics;
pub mod plots;
pub mod report;
pub mod suite;

pub use html::{render_html, write_html, REPORT_HTML};
pub use metrics::{
    percentile_sorted, score_run, score_stream, BiasEpoch, Distribution, EpochScore, ErrorStats,
    ExactSum, Metrics, MetricsAcc, RunInput, RunRow, RunScorer, RunSeries, SatBiasError,
    ScoreError, ScoreParams, TruthFeed, TruthInMemory, CHI2_2_95,
};
pub use plots::{render_all, PlotData, PlotOptions};
pub use report::{
    aggregate, build_report, merge, method_rank, noise_rank, paper_table2, read_report,
    render_markdown, write_report, MeanStd, Report, ReportMeta, ResultRow, PAPER_MULTIPATH,
    PAPER_MULTIPATH_FREE, PAPER_SCENARIO, PAPER_TABLE2,
};
pub use suite::{render_suite_markdown, render_suite_text, write_suite_report, SuiteReport};

/// Every method results directory (one holding a `run.json`) at most three levels below
/// `root` (`root` itself, `root/METHOD`, `root/RUN/METHOD`, `root/BATCH/RUN/METHOD`), sorted.
pub fn find_results_dirs(root: &std::path::Path) -> Result<Vec<std::path::PathBuf>, ScoreError> {
    fn walk(
        dir: &std::path::Path,
        depth: usize,
        out: &mut Vec<std::path::PathBuf>,
    ) -> Result<(), ScoreError> {
        if dir.join("run.json").is_file() {
            out.push(dir.to_path_buf());
            return Ok(());
        }
        if depth == 0 {
            return Ok(());
        }
        let rd = std::fs::read_dir(dir).map_err(|e| ScoreError::File {
            path: dir.to_path_buf(),
            message: e.to_string(),
        })?;
        let mut subdirs: Vec<std::path::PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_dir())
            .collect();
        subdirs.sort();
        for d in subdirs {
            walk(&d, depth - 1, out)?;
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(root, 3, &mut out)?;
    Ok(out)
}

/// Scores every method results directory under `results_root` (see [`find_results_dirs`] and
/// [`crate::output::results`]): `truth_of(run)` gives the truth of a run id (called once per
/// run id), `noise_model` and `seed` come from each `run.json`. Each run is scored as its
/// `estimates.csv` and `common_bias.csv` are read ([`score_stream`]), so that memory does not
/// grow with the runs' length; runs are scored in parallel, a few at a time, and the result
/// does not depend on the thread count.
pub fn score_results_dir<F, T>(
    results_root: &std::path::Path,
    truth_of: F,
    map: &crate::map::RoadMap,
    params: ScoreParams,
) -> Result<Scorer, ScoreError>
where
    F: Fn(&str) -> Result<T, String> + Sync,
    T: metrics::TruthFeed + Send,
{
    use rayon::prelude::*;
    let dirs = find_results_dirs(results_root)?;
    if dirs.is_empty() {
        return Err(ScoreError::File {
            path: results_root.to_path_buf(),
            message: "no results directory (with a run.json) found".into(),
        });
    }
    let file_err = |d: &std::path::Path| {
        let d = d.to_path_buf();
        move |e: crate::output::OutputError| ScoreError::File {
            path: d.clone(),
            message: e.to_string(),
        }
    };
    let infos: Vec<crate::output::RunInfo> = dirs
        .par_iter()
        .map(|d| crate::output::read_run_info(d).map_err(file_err(d)))
        .collect::<Result<_, _>>()?;
    let mut run_ids: Vec<&str> = infos.iter().map(|r| r.run.as_str()).collect();
    run_ids.sort_unstable();
    run_ids.dedup();
    let truths: std::collections::HashMap<&str, T> = run_ids
        .par_iter()
        .map(|id| {
            truth_of(id)
                .map(|t| (*id, t))
                .map_err(|message| ScoreError::File {
                    path: results_root.join(id),
                    message: format!("truth of run {id}: {message}"),
                })
        })
        .collect::<Result<_, _>>()?;
    let score_dir = |(d, info): (&std::path::PathBuf, &crate::output::RunInfo)| {
        let est = crate::output::csv::estimates_csv_rows(&d.join("estimates.csv"))
            .map_err(file_err(d))?
            .map(|r| r.map_err(file_err(d)));
        let bias = crate::output::csv::common_bias_csv_rows(&d.join("common_bias.csv"))
            .map_err(file_err(d))?
            .map(|r| r.map_err(file_err(d)));
        score_stream(
            &RunInput {
                noise_model: info.noise_model.as_deref().unwrap_or("unknown"),
                method: &info.method,
                run: &info.run,
                seed: info.seed,
                estimates: &[],
                common_bias: &[],
                truth: &crate::gnss::truth::Truth::default(),
                map,
                run_time_s: info.run_time_s,
            },
            est.peekable(),
            bias.peekable(),
            &truths[info.run.as_str()],
            &params,
        )
    };
    let mut scorer = Scorer::new(params);
    // A few runs at a time: each holds its vehicles on the road and its series until added.
    let jobs: Vec<(&std::path::PathBuf, &crate::output::RunInfo)> =
        dirs.iter().zip(&infos).collect();
    for chunk in jobs.chunks(2 * rayon::current_num_threads().max(1)) {
        let scored: Vec<(RunRow, RunSeries)> = chunk
            .par_iter()
            .map(|&j| score_dir(j))
            .collect::<Result<_, _>>()?;
        for (row, series) in scored {
            scorer.add_scored(row, series);
        }
    }
    Ok(scorer)
}

/// Accumulates scored runs. Rows and plot data do not depend on the order runs are added in:
/// the plots' example run of a (noise model, method) is the one with the lowest (seed, run id).
#[derive(Debug, Clone, Default)]
pub struct Scorer {
    params: ScoreParams,
    rows: Vec<RunRow>,
    plot: PlotData,
}

impl Scorer {
    /// A scorer with the given parameters.
    pub fn new(params: ScoreParams) -> Self {
        Scorer {
            params,
            ..Default::default()
        }
    }

    /// The parameters.
    pub fn params(&self) -> &ScoreParams {
        &self.params
    }

    /// Scores one run and keeps its row (returned) and plot data.
    pub fn add_run(&mut self, input: &RunInput<'_>) -> Result<&RunRow, ScoreError> {
        let (row, series) = score_run(input, &self.params)?;
        self.add_scored(row, series);
        Ok(self.rows.last().expect("just pushed"))
    }

    /// Keeps a run scored elsewhere (e.g. by [`score_run`] on another thread).
    pub fn add_scored(&mut self, row: RunRow, series: RunSeries) {
        let key = (row.noise_model.clone(), row.method.clone());
        self.plot
            .horizontal_errors
            .entry(key.clone())
            .or_default()
            .merge(&series.horizontal_errors);
        let replace = match self.plot.examples.get(&key) {
            None => true,
            Some(prev) => {
                (series.seed.unwrap_or(u64::MAX), series.run.as_str())
                    < (prev.seed.unwrap_or(u64::MAX), prev.run.as_str())
            }
        };
        if replace {
            self.plot.examples.insert(key, series);
        }
        self.rows.push(row);
    }

    /// The rows kept so far (in the order added).
    pub fn rows(&self) -> &[RunRow] {
        &self.rows
    }

    /// What the plots are drawn from.
    pub fn plot_data(&self) -> &PlotData {
        &self.plot
    }

    /// Default plot options for these parameters (warm-up shaded).
    pub fn plot_options(&self) -> PlotOptions {
        PlotOptions {
            warmup_s: self.params.warmup_s,
        }
    }

    /// The report of every run added.
    pub fn report(&self, meta: &ReportMeta) -> Report {
        build_report(self.rows.clone(), &self.params, meta)
    }
}
