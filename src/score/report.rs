//! Monte-Carlo aggregation and the report files: `report.json` (machine-readable; other tools
//! read its field names) and `report.md` (tables for people, with the paper's Table 2 beside
//! coopnav's numbers).
//!
//! `report.json` keeps one row per run (`runs`) besides the aggregated `results`, and `results`
//! is a function of `runs` alone ([`aggregate`]), so partial reports of a sharded batch merge
//! exactly ([`merge`]).
use super::metrics::{Metrics, RunRow, ScoreError, ScoreParams};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Name of the paper's first noise model (common biases + white noise) as coopnav's emulator
/// preset.
pub const PAPER_MULTIPATH_FREE: &str = "paper-multipath-free";
/// Name of the paper's second noise model (plus multipath).
pub const PAPER_MULTIPATH: &str = "paper-multipath";

/// The scenario of the paper's experiment (the shipped intersection), the only one the paper's
/// figures may stand beside.
pub const PAPER_SCENARIO: &str = "intersection";

/// The paper's Table 2: RMS of the localization errors (m) per (noise model, method).
pub const PAPER_TABLE2: [(&str, &str, f64); 6] = [
    (PAPER_MULTIPATH_FREE, "static", 2.37),
    (PAPER_MULTIPATH_FREE, "smoothed_static", 0.80),
    (PAPER_MULTIPATH_FREE, "rbpf", 0.40),
    (PAPER_MULTIPATH, "static", 4.09),
    (PAPER_MULTIPATH, "smoothed_static", 1.11),
    (PAPER_MULTIPATH, "rbpf", 0.68),
];

/// The paper's Table 2 figure of (noise model, method as the paper names it), if it has one.
pub fn paper_table2(noise_model: &str, paper_method: &str) -> Option<f64> {
    PAPER_TABLE2
        .iter()
        .find(|(n, m, _)| *n == noise_model && *m == paper_method)
        .map(|(_, _, v)| *v)
}

/// The order methods are listed in (others follow alphabetically).
pub const METHOD_ORDER: [&str; 6] = [
    "spp",
    "ekf",
    "static",
    "smoothed_static",
    "rbpf",
    "rbpf_paper",
];

/// Sort key of a method name: the position in [`METHOD_ORDER`], then the name.
pub fn method_rank(method: &str) -> (usize, String) {
    (
        METHOD_ORDER
            .iter()
            .position(|m| *m == method)
            .unwrap_or(METHOD_ORDER.len()),
        method.to_string(),
    )
}

/// Sort key of a noise model: the paper's two first (multipath-free, then multipath), then the
/// others alphabetically.
pub fn noise_rank(noise_model: &str) -> (usize, String) {
    let r = match noise_model {
        PAPER_MULTIPATH_FREE => 0,
        PAPER_MULTIPATH => 1,
        _ => 2,
    };
    (r, noise_model.to_string())
}

/// (error RMS, mean sigma, share within 2 sigma) of one satellite in one run.
type SatSummary = (f64, f64, f64);

/// Sort key of a (noise model, method) pair.
type PairKey = ((usize, String), (usize, String));

/// Mean and standard deviation over Monte-Carlo runs. `std` is the sample standard deviation
/// (n - 1 in the denominator), 0 for a single run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanStd {
    /// Mean over runs.
    pub mean: f64,
    /// Sample standard deviation over runs.
    pub std: f64,
}

impl MeanStd {
    /// Mean and sample standard deviation of the finite values; None when there are none.
    ///
    /// ```
    /// use coopnav::score::MeanStd;
    /// let m = MeanStd::of([1.0, 3.0]).unwrap();
    /// assert_eq!((m.mean, m.std), (2.0, 2f64.sqrt()));
    /// assert_eq!(MeanStd::of([0.5]).unwrap().std, 0.0);
    /// ```
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<MeanStd> {
        let v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let std = if v.len() > 1 {
            (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        Some(MeanStd { mean, std })
    }
}

/// One row of `results`: a (noise model, method) pair aggregated over its runs. Every metric is
/// the mean and standard deviation over runs of the run's value over all its vehicles (null
/// when no run has the metric).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResultRow {
    /// Noise model.
    pub noise_model: String,
    /// Method.
    pub method: String,
    /// Monte-Carlo runs.
    pub runs: usize,
    /// Horizontal error RMS (m).
    pub horizontal_rms_m: Option<MeanStd>,
    /// Horizontal error 95th percentile (m).
    pub horizontal_p95_m: Option<MeanStd>,
    /// Horizontal error mean (m).
    pub horizontal_mean_m: Option<MeanStd>,
    /// Horizontal error median (m).
    pub horizontal_median_m: Option<MeanStd>,
    /// Horizontal error maximum (m).
    pub horizontal_max_m: Option<MeanStd>,
    /// Along-track RMS (m).
    pub along_track_rms_m: Option<MeanStd>,
    /// Cross-track RMS (m).
    pub cross_track_rms_m: Option<MeanStd>,
    /// Lane identification accuracy (0..1).
    pub lane_id_accuracy: Option<MeanStd>,
    /// Median covariance determinant (m^4).
    pub cov_det_median_m4: Option<MeanStd>,
    /// Share of epochs with the truth inside the 95 % ellipse.
    pub consistency_95: Option<MeanStd>,
    /// Epochs per second of estimator wall time.
    pub epochs_per_s: Option<MeanStd>,
    /// Common-bias error RMS over all satellites (m), for methods that estimate it.
    pub common_bias_rms_m: Option<MeanStd>,
    /// Scored vehicle-epochs, summed over runs.
    pub epochs: usize,
    /// Vehicle-epochs excluded as warm-up, summed over runs.
    pub warmup_excluded: usize,
    /// Vehicle-epochs without truth, summed over runs.
    pub unmatched: usize,
}

/// The whole report (`report.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// coopnav version that wrote the report.
    pub coopnav_version: String,
    /// Scenario name.
    pub scenario: String,
    /// Emulator seeds of the runs (sorted, unique).
    pub seeds: Vec<u64>,
    /// Configuration the runs used (estimator parameters, emulator presets...), as given by
    /// the caller.
    pub configuration: serde_json::Value,
    /// Warm-up excluded at the start of each vehicle (s).
    pub warmup_s: f64,
    /// Time tolerance matching estimates to truth (s).
    pub time_tolerance_s: f64,
    /// One row per (noise model, method).
    pub results: Vec<ResultRow>,
    /// One row per (noise model, method, run).
    pub runs: Vec<RunRow>,
}

impl Report {
    /// The result row of (noise model, method), if it was scored.
    pub fn row(&self, noise_model: &str, method: &str) -> Option<&ResultRow> {
        self.results
            .iter()
            .find(|x| x.noise_model == noise_model && x.method == method)
    }
}

/// What the caller knows about the runs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReportMeta {
    /// Scenario name.
    pub scenario: String,
    /// Configuration (stored as given).
    pub configuration: serde_json::Value,
}

fn sort_runs(runs: &mut [RunRow]) {
    runs.sort_by(|a, b| {
        (
            a.noise_model.as_str(),
            method_rank(&a.method),
            a.seed,
            a.run.as_str(),
        )
            .cmp(&(
                b.noise_model.as_str(),
                method_rank(&b.method),
                b.seed,
                b.run.as_str(),
            ))
    });
}

/// Aggregates per-run rows into one row per (noise model, method), in a fixed order (noise
/// model, then [`METHOD_ORDER`]).
pub fn aggregate(runs: &[RunRow]) -> Vec<ResultRow> {
    let mut groups: BTreeMap<PairKey, Vec<&RunRow>> = BTreeMap::new();
    for r in runs {
        groups
            .entry((noise_rank(&r.noise_model), method_rank(&r.method)))
            .or_default()
            .push(r);
    }
    groups
        .into_iter()
        .map(|(((_, noise_model), (_, method)), rows)| {
            let over = |f: &dyn Fn(&Metrics) -> Option<f64>| {
                MeanStd::of(rows.iter().filter_map(|r| f(&r.overall)))
            };
            let bias = MeanStd::of(rows.iter().filter_map(|r| {
                let n: usize = r.common_bias.iter().map(|s| s.epochs).sum();
                (n > 0).then(|| {
                    (r.common_bias
                        .iter()
                        .map(|s| s.rms_m * s.rms_m * s.epochs as f64)
                        .sum::<f64>()
                        / n as f64)
                        .sqrt()
                })
            }));
            ResultRow {
                noise_model,
                method,
                runs: rows.len(),
                horizontal_rms_m: over(&|m| m.horizontal.map(|h| h.rms_m)),
                horizontal_p95_m: over(&|m| m.horizontal.map(|h| h.p95_m)),
                horizontal_mean_m: over(&|m| m.horizontal.map(|h| h.mean_m)),
                horizontal_median_m: over(&|m| m.horizontal.map(|h| h.median_m)),
                horizontal_max_m: over(&|m| m.horizontal.map(|h| h.max_m)),
                along_track_rms_m: over(&|m| m.along_track_rms_m),
                cross_track_rms_m: over(&|m| m.cross_track_rms_m),
                lane_id_accuracy: over(&|m| m.lane_id_accuracy),
                cov_det_median_m4: over(&|m| m.cov_det_median_m4),
                consistency_95: over(&|m| m.consistency_95),
                epochs_per_s: MeanStd::of(rows.iter().filter_map(|r| r.epochs_per_s)),
                common_bias_rms_m: bias,
                epochs: rows.iter().map(|r| r.overall.epochs).sum(),
                warmup_excluded: rows.iter().map(|r| r.warmup_excluded).sum(),
                unmatched: rows.iter().map(|r| r.unmatched).sum(),
            }
        })
        .collect()
}

/// Builds a report from per-run rows.
pub fn build_report(mut runs: Vec<RunRow>, params: &ScoreParams, meta: &ReportMeta) -> Report {
    sort_runs(&mut runs);
    let mut seeds: Vec<u64> = runs.iter().filter_map(|r| r.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    Report {
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        scenario: meta.scenario.clone(),
        seeds,
        configuration: meta.configuration.clone(),
        warmup_s: params.warmup_s,
        time_tolerance_s: params.time_tolerance_s,
        results: aggregate(&runs),
        runs,
    }
}

/// Merges partial reports (e.g. the shards of a batch) into one. The reports must agree on
/// scenario, configuration, warm-up and tolerance; a run present in two reports must be
/// identical in both (it is kept once).
pub fn merge(reports: &[Report]) -> Result<Report, ScoreError> {
    let Some(first) = reports.first() else {
        return Err(ScoreError::Merge("no reports given".into()));
    };
    let mut runs: BTreeMap<(String, String, String), RunRow> = BTreeMap::new();
    for (i, r) in reports.iter().enumerate() {
        if r.scenario != first.scenario {
            return Err(ScoreError::Merge(format!(
                "report {} is for scenario {:?}, report 1 for {:?}",
                i + 1,
                r.scenario,
                first.scenario
            )));
        }
        if r.configuration != first.configuration {
            return Err(ScoreError::Merge(format!(
                "report {} has a different configuration from report 1",
                i + 1
            )));
        }
        if r.warmup_s != first.warmup_s || r.time_tolerance_s != first.time_tolerance_s {
            return Err(ScoreError::Merge(format!(
                "report {} was scored with warm-up {} s / tolerance {} s, report 1 with {} s / {} s",
                i + 1,
                r.warmup_s,
                r.time_tolerance_s,
                first.warmup_s,
                first.time_tolerance_s
            )));
        }
        for run in &r.runs {
            let key = (run.noise_model.clone(), run.method.clone(), run.run.clone());
            match runs.get(&key) {
                Some(prev) if prev != run => {
                    return Err(ScoreError::Merge(format!(
                        "run {} of {} / {} differs between reports",
                        run.run, run.noise_model, run.method
                    )))
                }
                Some(_) => {}
                None => {
                    runs.insert(key, run.clone());
                }
            }
        }
    }
    let params = ScoreParams {
        warmup_s: first.warmup_s,
        time_tolerance_s: first.time_tolerance_s,
    };
    let meta = ReportMeta {
        scenario: first.scenario.clone(),
        configuration: first.configuration.clone(),
    };
    Ok(build_report(runs.into_values().collect(), &params, &meta))
}

/// Writes `report.json` and `report.md` into `dir` (created if needed), atomically.
pub fn write_report(dir: &Path, report: &Report) -> Result<(), ScoreError> {
    let file_err = |path: PathBuf, e: std::io::Error| ScoreError::File {
        path,
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| file_err(dir.to_path_buf(), e))?;
    let json_path = dir.join("report.json");
    let mut json = serde_json::to_vec_pretty(report).expect("report serialises");
    json.push(b'\n');
    crate::util::write_atomic(&json_path, &json).map_err(|e| file_err(json_path, e))?;
    let md_path = dir.join("report.md");
    crate::util::write_atomic(&md_path, render_markdown(report).as_bytes())
        .map_err(|e| file_err(md_path, e))
}

/// Reads a `report.json`.
pub fn read_report(path: &Path) -> Result<Report, ScoreError> {
    let bytes = std::fs::read(path).map_err(|e| ScoreError::File {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    serde_json::from_slice(&bytes).map_err(|e| ScoreError::File {
        path: path.to_path_buf(),
        message: format!("line {} column {}: {e}", e.line(), e.column()),
    })
}

/// A mean ± std over `runs` runs; over one run only the value (its std is 0 by definition).
fn fmt_ms(v: Option<MeanStd>, digits: usize, runs: usize) -> String {
    match v {
        Some(m) if runs <= 1 => format!("{:.*}", digits, m.mean),
        Some(m) => format!("{:.*} ± {:.*}", digits, m.mean, digits, m.std),
        None => "–".into(),
    }
}

fn fmt_pct(v: Option<MeanStd>, runs: usize) -> String {
    match v {
        Some(m) if runs <= 1 => format!("{:.1} %", 100.0 * m.mean),
        Some(m) => format!("{:.1} ± {:.1} %", 100.0 * m.mean, 100.0 * m.std),
        None => "–".into(),
    }
}

fn fmt_sci(v: Option<MeanStd>, runs: usize) -> String {
    match v {
        Some(m) if runs <= 1 => format!("{:.2e}", m.mean),
        Some(m) => format!("{:.2e} ± {:.1e}", m.mean, m.std),
        None => "–".into(),
    }
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.digits$}"))
}

/// Renders `report.md`.
pub fn render_markdown(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# coopnav report: {}\n", r.scenario);
    let _ = writeln!(
        s,
        "coopnav {}; {} run{}; seeds {}; the first {} s of every vehicle excluded as warm-up; \
         estimates matched to truth within {} s.\n",
        r.coopnav_version,
        r.runs.len(),
        if r.runs.len() == 1 { "" } else { "s" },
        seed_list(&r.seeds),
        r.warmup_s,
        r.time_tolerance_s
    );
    let row = |nm: &str, m: &str| r.row(nm, m);

    // Table 2, for the paper's scenario only.
    if r.scenario == PAPER_SCENARIO {
        let _ = writeln!(s, "## The paper's Table 2 beside coopnav\n");
        let _ = writeln!(
            s,
            "RMS of the horizontal localization error (m). Paper: Shen, Zhao, Sun (RBPF \
             cooperative map matching; its RBPF is truth-seeded and configured as coopnav's \
             paper-faithful `rbpf_paper`); coopnav: mean ± standard deviation over Monte-Carlo \
             runs, all vehicles.\n"
        );
        let _ = writeln!(
            s,
            "| noise model | static (paper) | static (coopnav) | smoothed static (paper) | smoothed static (coopnav) | RBPF (paper) | rbpf_paper (paper-faithful) | rbpf (coopnav defaults) |"
        );
        let _ = writeln!(
            s,
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
        );
        for (nm, label) in [
            (PAPER_MULTIPATH_FREE, "multipath free"),
            (PAPER_MULTIPATH, "multipath included"),
        ] {
            let paper = |m: &str| paper_table2(nm, m).map_or("–".into(), |v| format!("{v:.2}"));
            let ours = |m: &str| {
                row(nm, m).map_or("–".into(), |x| fmt_ms(x.horizontal_rms_m, 2, x.runs))
            };
            let _ = writeln!(
                s,
                "| {label} (`{nm}`) | {} | {} | {} | {} | {} | {} | {} |",
                paper("static"),
                ours("static"),
                paper("smoothed_static"),
                ours("smoothed_static"),
                paper("rbpf"),
                ours("rbpf_paper"),
                ours("rbpf")
            );
        }
        let _ = writeln!(s);
    }

    // Results per noise model.
    let mut noise_models: Vec<&str> = r.results.iter().map(|x| x.noise_model.as_str()).collect();
    noise_models.dedup();
    let _ = writeln!(s, "## Results (mean ± std over runs)\n");
    for nm in &noise_models {
        let _ = writeln!(s, "### {nm}\n");
        let _ = writeln!(
            s,
            "| method | runs | horizontal RMS (m) | p95 (m) | median (m) | max (m) | along-track RMS (m) | cross-track RMS (m) | lane id | median det P (m^4) | in 95 % ellipse | common bias RMS (m) | epochs/s |"
        );
        let _ = writeln!(
            s,
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
        );
        for x in r.results.iter().filter(|x| x.noise_model == *nm) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                x.method,
                x.runs,
                fmt_ms(x.horizontal_rms_m, 2, x.runs),
                fmt_ms(x.horizontal_p95_m, 2, x.runs),
                fmt_ms(x.horizontal_median_m, 2, x.runs),
                fmt_ms(x.horizontal_max_m, 2, x.runs),
                fmt_ms(x.along_track_rms_m, 2, x.runs),
                fmt_ms(x.cross_track_rms_m, 2, x.runs),
                fmt_pct(x.lane_id_accuracy, x.runs),
                fmt_sci(x.cov_det_median_m4, x.runs),
                fmt_pct(x.consistency_95, x.runs),
                fmt_ms(x.common_bias_rms_m, 2, x.runs),
                fmt_ms(x.epochs_per_s, 0, x.runs)
            );
        }
        let _ = writeln!(s);
        let excluded: usize = r
            .results
            .iter()
            .filter(|x| x.noise_model == *nm)
            .map(|x| x.warmup_excluded)
            .sum();
        let unmatched: usize = r
            .results
            .iter()
            .filter(|x| x.noise_model == *nm)
            .map(|x| x.unmatched)
            .sum();
        let _ = writeln!(
            s,
            "Warm-up excluded {excluded} vehicle-epochs; {unmatched} estimates had no truth within the tolerance.\n"
        );
    }

    // Per vehicle.
    let _ = writeln!(s, "## Per vehicle (mean over runs)\n");
    let _ = writeln!(
        s,
        "| noise model | method | vehicle | runs | horizontal RMS (m) | cross-track RMS (m) | lane id | in 95 % ellipse |"
    );
    let _ = writeln!(s, "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |");
    let mut per: BTreeMap<(PairKey, String), Vec<&Metrics>> = BTreeMap::new();
    for run in &r.runs {
        for (v, m) in &run.per_vehicle {
            per.entry((
                (noise_rank(&run.noise_model), method_rank(&run.method)),
                v.clone(),
            ))
            .or_default()
            .push(m);
        }
    }
    for ((((_, nm), (_, method)), v), ms) in &per {
        let mean = |f: &dyn Fn(&Metrics) -> Option<f64>| {
            MeanStd::of(ms.iter().filter_map(|m| f(m))).map(|m| m.mean)
        };
        let _ = writeln!(
            s,
            "| {nm} | {method} | {v} | {} | {} | {} | {} | {} |",
            ms.len(),
            fmt_opt(mean(&|m| m.horizontal.map(|h| h.rms_m)), 2),
            fmt_opt(mean(&|m| m.cross_track_rms_m), 2),
            fmt_opt(mean(&|m| m.lane_id_accuracy).map(|x| 100.0 * x), 1) + " %",
            fmt_opt(mean(&|m| m.consistency_95).map(|x| 100.0 * x), 1) + " %",
        );
    }
    let _ = writeln!(s);

    // Common biases.
    let mut sats: BTreeMap<(PairKey, crate::gnss::SatId), Vec<SatSummary>> = BTreeMap::new();
    for run in &r.runs {
        for b in &run.common_bias {
            sats.entry((
                (noise_rank(&run.noise_model), method_rank(&run.method)),
                b.prn,
            ))
            .or_default()
            .push((b.rms_m, b.mean_sigma_m, b.within_2sigma));
        }
    }
    if !sats.is_empty() {
        let _ = writeln!(
            s,
            "## Common-bias estimation error per satellite (mean over runs)\n"
        );
        let _ = writeln!(
            s,
            "| noise model | method | PRN | runs | error RMS (m) | mean sigma (m) | within 2 sigma |"
        );
        let _ = writeln!(s, "| --- | --- | ---: | ---: | ---: | ---: | ---: |");
        for ((((_, nm), (_, method)), prn), v) in &sats {
            let n = v.len() as f64;
            let _ = writeln!(
                s,
                "| {nm} | {method} | {prn} | {} | {:.2} | {:.2} | {:.1} % |",
                v.len(),
                v.iter().map(|x| x.0).sum::<f64>() / n,
                v.iter().map(|x| x.1).sum::<f64>() / n,
                100.0 * v.iter().map(|x| x.2).sum::<f64>() / n
            );
        }
        let _ = writeln!(s);
    }

    let _ = writeln!(
        s,
        "## Definitions\n\n\
         - Horizontal error: distance between estimate and truth in the map plane. Along- and \
         cross-track: its components along and across the true direction of travel.\n\
         - Lane id: share of epochs whose estimated lane is the true lane.\n\
         - Median det P: median determinant of the 2-D position covariance (the paper's Figs 4 and 6).\n\
         - In 95 % ellipse: share of epochs with Mahalanobis^2 of the truth <= 5.991 (0.95 is \
         right; far below means over-confident).\n\
         - Mean ± std: over Monte-Carlo runs (sample standard deviation; 0 for one run)."
    );
    s
}

fn seed_list(seeds: &[u64]) -> String {
    if seeds.is_empty() {
        return "none recorded".into();
    }
    let contiguous = seeds.windows(2).all(|w| w[1] == w[0] + 1);
    if contiguous && seeds.len() > 2 {
        format!("{}..={}", seeds[0], seeds[seeds.len() - 1])
    } else {
        seeds
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::score::metrics::ErrorStats;

    pub(crate) fn run_row(nm: &str, method: &str, seed: u64, rms: f64) -> RunRow {
        let m = Metrics {
            epochs: 100,
            horizontal: Some(ErrorStats {
                rms_m: rms,
                mean_m: rms * 0.9,
                median_m: rms * 0.8,
                p95_m: rms * 1.6,
                max_m: rms * 2.5,
            }),
            along_track_rms_m: Some(rms * 0.7),
            cross_track_rms_m: Some(rms * 0.7),
            lane_id_accuracy: Some(0.9),
            lane_epochs: 100,
            cov_det_median_m4: Some(1e-3),
            consistency_95: Some(0.93),
        };
        RunRow {
            noise_model: nm.into(),
            method: method.into(),
            run: format!("seed-{seed}"),
            seed: Some(seed),
            vehicles: 1,
            epochs: 100,
            warmup_excluded: 50,
            unmatched: 0,
            run_time_s: Some(0.5),
            epochs_per_s: Some(200.0),
            overall: m.clone(),
            per_vehicle: [("veh0".to_string(), m)].into_iter().collect(),
            common_bias: vec![],
        }
    }

    #[test]
    fn aggregate_mean_and_sample_std() {
        let runs = vec![
            run_row(PAPER_MULTIPATH, "rbpf", 1, 0.5),
            run_row(PAPER_MULTIPATH, "rbpf", 2, 0.7),
            run_row(PAPER_MULTIPATH, "static", 1, 3.0),
        ];
        let res = aggregate(&runs);
        assert_eq!(res.len(), 2);
        assert_eq!(
            res[0].method, "static",
            "METHOD_ORDER puts static before rbpf"
        );
        assert_eq!(res[0].horizontal_rms_m.unwrap().std, 0.0);
        let r = res[1].horizontal_rms_m.unwrap();
        assert!((r.mean - 0.6).abs() < 1e-12);
        assert!((r.std - 0.02f64.sqrt()).abs() < 1e-12);
        let j = serde_json::to_value(&res[1]).unwrap();
        for key in [
            "noise_model",
            "method",
            "runs",
            "horizontal_rms_m",
            "horizontal_p95_m",
            "cross_track_rms_m",
            "lane_id_accuracy",
            "cov_det_median_m4",
            "consistency_95",
            "epochs_per_s",
        ] {
            assert!(j.get(key).is_some(), "{key} missing");
        }
        assert!(j["horizontal_rms_m"]["mean"].is_f64() && j["horizontal_rms_m"]["std"].is_f64());
    }

    #[test]
    fn merging_shards_equals_scoring_everything() {
        let all: Vec<RunRow> = (1..=4)
            .map(|s| run_row(PAPER_MULTIPATH_FREE, "rbpf", s, 0.3 + 0.05 * s as f64))
            .collect();
        let p = ScoreParams::default();
        let meta = ReportMeta {
            scenario: "intersection".into(),
            configuration: serde_json::json!({"particles": 200}),
        };
        let whole = build_report(all.clone(), &p, &meta);
        let a = build_report(vec![all[3].clone(), all[0].clone()], &p, &meta);
        let b = build_report(
            vec![all[1].clone(), all[2].clone(), all[0].clone()],
            &p,
            &meta,
        );
        assert_eq!(merge(&[a.clone(), b]).unwrap(), whole);
        let other = build_report(
            vec![all[1].clone()],
            &p,
            &ReportMeta {
                scenario: "grid".into(),
                ..meta
            },
        );
        assert!(matches!(merge(&[a, other]), Err(ScoreError::Merge(_))));
    }

    #[test]
    fn markdown_has_table2_side_by_side_on_the_papers_scenario_only() {
        let meta = |scenario: &str| ReportMeta {
            scenario: scenario.into(),
            ..ReportMeta::default()
        };
        // One run: the value alone, no "± 0.00"; the paper's RBPF beside rbpf_paper.
        let one = vec![run_row(PAPER_MULTIPATH_FREE, "rbpf_paper", 1, 0.42)];
        let md = render_markdown(&build_report(
            one.clone(),
            &ScoreParams::default(),
            &meta(PAPER_SCENARIO),
        ));
        assert!(md.contains("| multipath free (`paper-multipath-free`) | 2.37 | – | 0.80 | – | 0.40 | 0.42 | – |"), "{md}");
        assert!(md.contains("| 4.09 |") && !md.contains("± 0.00"), "{md}");
        assert!(md.contains("; 1 run; seeds 1;"), "{md}");
        // Two runs: mean ± std.
        let two = vec![
            run_row(PAPER_MULTIPATH_FREE, "rbpf", 1, 0.4),
            run_row(PAPER_MULTIPATH_FREE, "rbpf", 2, 0.6),
        ];
        let md = render_markdown(&build_report(
            two,
            &ScoreParams::default(),
            &meta(PAPER_SCENARIO),
        ));
        assert!(md.contains("| – | 0.50 ± 0.14 |"), "{md}");
        // Another scenario: no paper figures at all.
        let md = render_markdown(&build_report(one, &ScoreParams::default(), &meta("grid")));
        assert!(!md.contains("Table 2") && !md.contains("2.37"), "{md}");
    }

    #[test]
    fn report_round_trips_through_files() {
        let dir = tempfile::tempdir().unwrap();
        let r = build_report(
            vec![run_row(PAPER_MULTIPATH, "ekf", 3, 1.5)],
            &ScoreParams::default(),
            &ReportMeta::default(),
        );
        write_report(dir.path(), &r).unwrap();
        assert_eq!(read_report(&dir.path().join("report.json")).unwrap(), r);
        assert!(dir.path().join("report.md").exists());
    }
}
