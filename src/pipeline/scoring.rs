//! `coopnav score`: scoring a results tree against the runs' truth, and merging reports.
use super::{find_runs, run_id, runs_scenario, MapInput, PipelineError};
use crate::gnss::truth::TruthIndex;
use crate::map::RoadMap;
use crate::score::{self, Report, ReportMeta, ScoreParams};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Scores every results directory under `results` against the truth of the runs under `logs`,
/// and writes `report.json`, `report.md`, `report.html` and (when `plots`) `plots/` into `out`. The runs must be of one
/// scenario ([`runs_scenario`]) and their truth on `map`'s lanes
/// ([`super::check_truth_on_map`]). The report's configuration
/// holds each method's configuration (from its `run.json`), so that shards of one batch merge.
pub fn score(
    logs: &Path,
    results: &Path,
    map: &MapInput,
    params: ScoreParams,
    out: &Path,
    plots: bool,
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
            let mut lanes = super::LaneCounts::default();
            let truth = TruthIndex::build(&dir.join("truth"), |s| lanes.add(s))
                .map_err(|e| e.to_string())?;
            lanes
                .check_on_map(&map.map)
                .map_err(|e| format!("{}: {e}", dir.display()))?;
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
    write_outputs(out, &report, plots.then_some((&scorer, &map.map)))?;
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
