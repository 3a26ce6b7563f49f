//! One report over several scenarios: the scenario × preset × method matrix of
//! `coopnav reproduce --scenario a,b,…`. Each scenario keeps its own full [`Report`] (with its
//! plots); the suite report holds their result rows, each with a `scenario` field beside the
//! row's own fields, and one slim row per run for the spread of runs within a cell.
use super::report::{method_rank, noise_rank, MeanStd, Report, ResultRow};
use super::ScoreError;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// A result row of one scenario: the scenario's [`ResultRow`] with the scenario's name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteRow {
    /// Scenario name.
    pub scenario: String,
    /// The scenario report's row (its fields, flattened).
    #[serde(flatten)]
    pub row: ResultRow,
}

/// One run's headline figure, for the spread of runs within a (scenario, preset, method) cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteRun {
    /// Scenario name.
    pub scenario: String,
    /// Noise model (emulator preset).
    pub noise_model: String,
    /// Method.
    pub method: String,
    /// Run id.
    pub run: String,
    /// Emulator seed.
    pub seed: Option<u64>,
    /// Horizontal error RMS of the run (m).
    pub horizontal_rms_m: Option<f64>,
}

/// The report of a scenario suite (`report.json` of a multi-scenario `reproduce`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteReport {
    /// coopnav version that wrote the report.
    pub coopnav_version: String,
    /// Scenario names, in the order given.
    pub scenarios: Vec<String>,
    /// Emulator seeds of the runs (sorted, unique, over all scenarios).
    pub seeds: Vec<u64>,
    /// Configuration the runs used (as every scenario's report has it).
    pub configuration: serde_json::Value,
    /// Warm-up excluded at the start of each vehicle (s).
    pub warmup_s: f64,
    /// One row per (scenario, noise model, method).
    pub results: Vec<SuiteRow>,
    /// One row per (scenario, noise model, method, run).
    pub runs: Vec<SuiteRun>,
}

impl SuiteReport {
    /// The suite of `reports`, one per scenario, in that order. Scenarios must be distinct and
    /// scored alike (configuration, warm-up).
    pub fn from_reports(reports: &[Report]) -> Result<SuiteReport, ScoreError> {
        let Some(first) = reports.first() else {
            return Err(ScoreError::Merge("no scenario reports given".into()));
        };
        let mut scenarios: Vec<String> = Vec::new();
        let (mut results, mut runs, mut seeds) = (Vec::new(), Vec::new(), Vec::new());
        for r in reports {
            if scenarios.contains(&r.scenario) {
                return Err(ScoreError::Merge(format!(
                    "scenario {:?} given twice",
                    r.scenario
                )));
            }
            if r.configuration != first.configuration || r.warmup_s != first.warmup_s {
                return Err(ScoreError::Merge(format!(
                    "scenario {:?} was run or scored differently from {:?}",
                    r.scenario, first.scenario
                )));
            }
            scenarios.push(r.scenario.clone());
            seeds.extend(r.seeds.iter().copied());
            results.extend(r.results.iter().map(|row| SuiteRow {
                scenario: r.scenario.clone(),
                row: row.clone(),
            }));
            runs.extend(r.runs.iter().map(|x| SuiteRun {
                scenario: r.scenario.clone(),
                noise_model: x.noise_model.clone(),
                method: x.method.clone(),
                run: x.run.clone(),
                seed: x.seed,
                horizontal_rms_m: x.overall.horizontal.as_ref().map(|h| h.rms_m),
            }));
        }
        seeds.sort_unstable();
        seeds.dedup();
        Ok(SuiteReport {
            coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
            scenarios,
            seeds,
            configuration: first.configuration.clone(),
            warmup_s: first.warmup_s,
            results,
            runs,
        })
    }

    /// The noise models present, in report order (the paper's two first).
    pub fn noise_models(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .results
            .iter()
            .map(|r| r.row.noise_model.clone())
            .collect();
        v.sort_by_key(|n| noise_rank(n));
        v.dedup();
        v
    }

    /// The methods present, in report order.
    pub fn methods(&self) -> Vec<String> {
        let mut v: Vec<String> = self.results.iter().map(|r| r.row.method.clone()).collect();
        v.sort_by_key(|m| method_rank(m));
        v.dedup();
        v
    }

    /// The row of (scenario, noise model, method), if it was run.
    pub fn cell(&self, scenario: &str, noise_model: &str, method: &str) -> Option<&ResultRow> {
        self.results
            .iter()
            .find(|r| {
                r.scenario == scenario && r.row.noise_model == noise_model && r.row.method == method
            })
            .map(|r| &r.row)
    }

    /// The largest ratio of one run's horizontal RMS to the median of its cell's runs: how far
    /// the worst seed strays (1 for a single run).
    pub fn worst_run_ratio(&self, scenario: &str, noise_model: &str, method: &str) -> Option<f64> {
        let mut v: Vec<f64> = self
            .runs
            .iter()
            .filter(|r| {
                r.scenario == scenario && r.noise_model == noise_model && r.method == method
            })
            .filter_map(|r| r.horizontal_rms_m)
            .filter(|x| x.is_finite())
            .collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let median = super::percentile_sorted(&v, 0.5);
        (median > 0.0).then(|| v[v.len() - 1] / median)
    }
}

/// A table cell: mean over runs (the std is in report.json).
fn mean(v: Option<MeanStd>, digits: usize) -> String {
    v.map_or("–".to_string(), |m| format!("{:.digits$}", m.mean))
}

/// The matrix as rows of cells: scenario, preset, then per method the horizontal RMS, with the
/// share inside the 95 % ellipse for the methods that report a covariance.
fn matrix_rows(s: &SuiteReport) -> (Vec<String>, Vec<Vec<String>>) {
    let methods = s.methods();
    let mut head = vec!["scenario".to_string(), "preset".to_string()];
    head.extend(methods.iter().cloned());
    let mut rows = Vec::new();
    for sc in &s.scenarios {
        for nm in s.noise_models() {
            if methods.iter().all(|m| s.cell(sc, &nm, m).is_none()) {
                continue;
            }
            let mut row = vec![sc.clone(), nm.clone()];
            for m in &methods {
                let c = s.cell(sc, &nm, m);
                let rms = mean(c.and_then(|r| r.horizontal_rms_m), 2);
                let cons = c
                    .and_then(|r| r.consistency_95)
                    .map_or(String::new(), |v| format!(" ({:.0}%)", 100.0 * v.mean));
                row.push(format!("{rms}{cons}"));
            }
            rows.push(row);
        }
    }
    (head, rows)
}

/// The scenario × preset × method table for a terminal.
pub fn render_suite_text(s: &SuiteReport) -> String {
    let (head, rows) = matrix_rows(s);
    let mut w: Vec<usize> = head.iter().map(|h| h.chars().count()).collect();
    for r in &rows {
        for (i, c) in r.iter().enumerate() {
            w[i] = w[i].max(c.chars().count());
        }
    }
    let line = |cells: &[String]| {
        let mut out = String::new();
        for (i, c) in cells.iter().enumerate() {
            let pad = w[i] - c.chars().count();
            if i < 2 {
                let _ = write!(out, "{c}{}  ", " ".repeat(pad));
            } else {
                let _ = write!(out, "{}{c}  ", " ".repeat(pad));
            }
        }
        out.trim_end().to_string() + "\n"
    };
    let mut out = format!(
        "Horizontal RMS error (m), mean over {}; in brackets the share of epochs inside the 95 % \
         ellipse\n",
        seeds_phrase(s.seeds.len())
    );
    out += &line(&head);
    out += &"-".repeat(w.iter().sum::<usize>() + 2 * (w.len() - 1));
    out += "\n";
    for r in &rows {
        out += &line(r);
    }
    out
}

fn seeds_phrase(n: usize) -> String {
    if n == 1 {
        "1 seed".into()
    } else {
        format!("{n} seeds")
    }
}

/// The suite as markdown (`report.md`): the matrix, then per cell the cross-track RMS, lane
/// identification and the worst run against its cell's median.
pub fn render_suite_markdown(s: &SuiteReport) -> String {
    let mut md = format!(
        "# coopnav scenario suite\n\nScenarios: {}. Runs per cell: {}. Each scenario's own \
         report (with plots) is in its directory.\n\n## Horizontal RMS error (m)\n\nMean over \
         the seeds; in brackets the share of epochs with the truth inside the 95 % ellipse.\n\n",
        s.scenarios.join(", "),
        s.seeds.len()
    );
    let (head, rows) = matrix_rows(s);
    let _ = writeln!(md, "| {} |", head.join(" | "));
    let _ = writeln!(md, "|{}", "---|".repeat(head.len()));
    for r in &rows {
        let _ = writeln!(md, "| {} |", r.join(" | "));
    }
    md += "\n## Per cell\n\n| scenario | preset | method | cross-track RMS (m) | lane id | worst run / median |\n|---|---|---|---|---|---|\n";
    for sc in &s.scenarios {
        for nm in s.noise_models() {
            for m in s.methods() {
                let Some(c) = s.cell(sc, &nm, &m) else {
                    continue;
                };
                let lane = c
                    .lane_id_accuracy
                    .map_or("–".to_string(), |v| format!("{:.1} %", 100.0 * v.mean));
                let worst = s
                    .worst_run_ratio(sc, &nm, &m)
                    .map_or("–".to_string(), |v| format!("{v:.2}"));
                let _ = writeln!(
                    md,
                    "| {sc} | {nm} | {m} | {} | {lane} | {worst} |",
                    mean(c.cross_track_rms_m, 2)
                );
            }
        }
    }
    md
}

/// Writes `dir/report.json` and `dir/report.md` of a suite, each atomically.
pub fn write_suite_report(dir: &Path, s: &SuiteReport) -> Result<(), ScoreError> {
    let file_err = |path: &Path, e: std::io::Error| ScoreError::File {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| file_err(dir, e))?;
    let json_path = dir.join("report.json");
    let mut json = serde_json::to_vec_pretty(s).expect("suite report serialises");
    json.push(b'\n');
    crate::util::write_atomic(&json_path, &json).map_err(|e| file_err(&json_path, e))?;
    let md_path = dir.join("report.md");
    crate::util::write_atomic(&md_path, render_suite_markdown(s).as_bytes())
        .map_err(|e| file_err(&md_path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report(scenario: &str, rms: &[(&str, f64)]) -> Report {
        let row = |m: &str, v: f64| -> ResultRow {
            let mut j = serde_json::json!({
                "noise_model": "realistic", "method": m, "runs": 1,
                "epochs": 10, "warmup_excluded": 0, "unmatched": 0,
            });
            for k in [
                "horizontal_rms_m",
                "horizontal_p95_m",
                "horizontal_mean_m",
                "horizontal_median_m",
                "horizontal_max_m",
                "along_track_rms_m",
                "cross_track_rms_m",
                "lane_id_accuracy",
                "cov_det_median_m4",
                "consistency_95",
                "epochs_per_s",
                "common_bias_rms_m",
            ] {
                j[k] = serde_json::Value::Null;
            }
            j["horizontal_rms_m"] = serde_json::json!({"mean": v, "std": 0.0});
            serde_json::from_value(j).expect("row")
        };
        Report {
            coopnav_version: "x".into(),
            scenario: scenario.into(),
            seeds: vec![1],
            configuration: serde_json::json!({}),
            warmup_s: 5.0,
            time_tolerance_s: 0.05,
            results: rms.iter().map(|(m, v)| row(m, *v)).collect(),
            runs: vec![],
        }
    }

    #[test]
    fn suite_rows_carry_their_scenario_and_the_row_fields() {
        let s = SuiteReport::from_reports(&[
            report("grid", &[("spp", 3.0), ("rbpf", 0.5)]),
            report("city", &[("spp", 4.0)]),
        ])
        .unwrap();
        assert_eq!(s.scenarios, ["grid", "city"]);
        assert_eq!(
            s.cell("city", "realistic", "spp")
                .unwrap()
                .horizontal_rms_m
                .unwrap()
                .mean,
            4.0
        );
        assert!(s.cell("city", "realistic", "rbpf").is_none());
        let json = serde_json::to_value(&s).unwrap();
        let row = &json["results"][0];
        assert_eq!(row["scenario"], "grid");
        assert_eq!(row["method"], "spp");
        assert_eq!(row["horizontal_rms_m"]["mean"], 3.0);
        let back: SuiteReport = serde_json::from_value(json).unwrap();
        assert_eq!(back, s);
        let text = render_suite_text(&s);
        assert!(
            text.contains("city") && text.contains("4.00") && text.contains("–"),
            "{text}"
        );
        let md = render_suite_markdown(&s);
        assert!(md.contains("| grid | realistic | 3.00 | 0.50 |"), "{md}");
        assert!(md.contains("| city | realistic | 4.00 | – |"), "{md}");
    }

    #[test]
    fn a_scenario_given_twice_is_refused() {
        let r = report("grid", &[("spp", 3.0)]);
        assert!(SuiteReport::from_reports(&[r.clone(), r]).is_err());
    }
}
