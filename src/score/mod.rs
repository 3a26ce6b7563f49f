//! Scoring against ground truth: metrics, Monte-Carlo aggregation, report.json / report.md,
//! SVG/PNG plots.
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
pub mod metrics;
pub mod plots;
pub mod report;

pub use metrics::{
    percentile_sorted, score_run, BiasEpoch, EpochScore, ErrorStats, Metrics, RunInput, RunRow,
    RunSeries, SatBiasError, ScoreError, ScoreParams, CHI2_2_95,
};
pub use plots::{render_all, PlotData, PlotOptions};
pub use report::{
    aggregate, build_report, merge, read_report, render_markdown, write_report, MeanStd, Report,
    ReportMeta, ResultRow, PAPER_MULTIPATH, PAPER_MULTIPATH_FREE, PAPER_TABLE2,
};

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
            .extend(
                series
                    .epochs
                    .iter()
                    .filter(|e| !e.warmup)
                    .map(|e| e.horizontal_m),
            );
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
            ..Default::default()
        }
    }

    /// The report of every run added.
    pub fn report(&self, meta: &ReportMeta) -> Report {
        build_report(self.rows.clone(), &self.params, meta)
    }
}
