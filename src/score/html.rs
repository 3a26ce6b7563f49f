//! `report.html`: the report for people, in one self-contained file (styles, tables and the PNG
//! plots inline as `data:` URIs; no script, no network).
//!
//! It holds the paper's Table 2 beside coopnav's numbers, the results per noise model, the
//! per-vehicle and per-satellite tables and every plot. Every number taken from `report.json`
//! sits in a cell that names where it came from, so that a test (or a reader) can check the page
//! against the file: `data-field` is a JSON pointer (RFC 6901) into `report.json` (a
//! `{mean, std}` pair or a number), `data-mean` a space-separated list of pointers whose mean is
//! shown, and `data-scale` the factor applied before display (100 for percentages). Wall-clock
//! figures (`epochs_per_s`) are left out so that the page depends on the inputs alone.
use super::metrics::{Metrics, ScoreError};
use super::report::{
    method_rank, noise_rank, paper_table2, MeanStd, Report, PAPER_MULTIPATH, PAPER_MULTIPATH_FREE,
    PAPER_SCENARIO,
};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Name of the file [`write_html`] writes.
pub const REPORT_HTML: &str = "report.html";

/// Escapes text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// Standard base64 (RFC 4648, with padding).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        out.push(A[(n >> 18) as usize & 63] as char);
        out.push(A[(n >> 12) as usize & 63] as char);
        out.push(if c.len() > 1 {
            A[(n >> 6) as usize & 63] as char
        } else {
            '='
        });
        out.push(if c.len() > 2 {
            A[n as usize & 63] as char
        } else {
            '='
        });
    }
    out
}

/// One segment of a JSON pointer (`~` -> `~0`, `/` -> `~1`).
fn pointer_segment(s: &str) -> String {
    s.replace('~', "~0").replace('/', "~1")
}

/// A table cell showing a `{mean, std}` of `report.json` at `pointer`, over `runs` runs (one
/// run: the value alone, its std being 0 by definition).
fn cell_ms(
    pointer: &str,
    (v, runs): (Option<MeanStd>, usize),
    digits: usize,
    scale: f64,
    unit: &str,
) -> String {
    match v {
        Some(m) if runs <= 1 => format!(
            "<td data-field=\"{}\" data-scale=\"{scale}\">{:.*}{unit}</td>",
            escape(pointer),
            digits,
            m.mean * scale
        ),
        Some(m) => format!(
            "<td data-field=\"{}\" data-scale=\"{scale}\">{:.*} ± {:.*}{unit}</td>",
            escape(pointer),
            digits,
            m.mean * scale,
            digits,
            m.std * scale
        ),
        None => "<td>–</td>".into(),
    }
}

/// A cell of a `{mean, std}` in scientific notation, over `runs` runs.
fn cell_sci(pointer: &str, (v, runs): (Option<MeanStd>, usize)) -> String {
    match v {
        Some(m) if runs <= 1 => format!(
            "<td data-field=\"{}\" data-scale=\"1\">{:.2e}</td>",
            escape(pointer),
            m.mean
        ),
        Some(m) => format!(
            "<td data-field=\"{}\" data-scale=\"1\">{:.2e} ± {:.1e}</td>",
            escape(pointer),
            m.mean,
            m.std
        ),
        None => "<td>–</td>".into(),
    }
}

/// A cell showing the mean of the values at `pointers` (those present).
fn cell_mean(pointers: &[(String, Option<f64>)], digits: usize, scale: f64, unit: &str) -> String {
    let have: Vec<&(String, Option<f64>)> = pointers.iter().filter(|(_, v)| v.is_some()).collect();
    if have.is_empty() {
        return "<td>–</td>".into();
    }
    let mean = have.iter().filter_map(|(_, v)| *v).sum::<f64>() / have.len() as f64;
    let list: Vec<&str> = have.iter().map(|(p, _)| p.as_str()).collect();
    format!(
        "<td data-mean=\"{}\" data-scale=\"{scale}\">{:.*}{unit}</td>",
        escape(&list.join(" ")),
        digits,
        mean * scale
    )
}

const STYLE: &str =
    "body{font-family:'DejaVu Sans',Verdana,sans-serif;margin:2em auto;max-width:1500px;\
padding:0 1em;color:#222}h1{font-size:1.6em}h2{margin-top:2em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:0.5em 0 1em}th,td{border:1px solid #ccc;padding:0.25em 0.6em}\
th{background:#f2f2f2}td{text-align:right;font-variant-numeric:tabular-nums}td.l{text-align:left}\
figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{color:#555}\
p.note{color:#555}";

/// Renders the page: `plots` are (file name, PNG bytes), shown in the order given.
pub fn render_html(r: &Report, plots: &[(String, Vec<u8>)]) -> String {
    let mut s = String::new();
    let title = format!("coopnav report: {}", r.scenario);
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
        escape(&title),
        escape(&title)
    );
    let seeds: Vec<String> = r.seeds.iter().map(|x| x.to_string()).collect();
    let _ =
        writeln!(
        s,
        "<p>coopnav {}; {} run{}; seeds {}; the first {} s of every vehicle excluded as warm-up; \
         estimates matched to truth within {} s. Mean ± standard deviation over Monte-Carlo \
         runs.</p>",
        escape(&r.coopnav_version),
        r.runs.len(),
        if r.runs.len() == 1 { "" } else { "s" },
        if seeds.is_empty() { "none recorded".to_string() } else { seeds.join(", ") },
        r.warmup_s,
        r.time_tolerance_s
    );
    let row_index = |nm: &str, m: &str| {
        r.results
            .iter()
            .position(|x| x.noise_model == nm && x.method == m)
    };

    // Table 2, for the paper's scenario only.
    if r.scenario == PAPER_SCENARIO {
        let _ = writeln!(
            s,
            "<h2 id=\"table2\">The paper's Table 2 beside coopnav</h2>\n<p>RMS of the horizontal \
         localization error (m). Paper: Shen, Zhao, Sun (RBPF cooperative map matching).</p>\n\
         <table id=\"table2-table\">\n<tr><th>noise model</th><th>static (paper)</th>\
         <th>static (coopnav)</th><th>smoothed static (paper)</th><th>smoothed static \
         (coopnav)</th><th>RBPF (paper, truth-seeded)</th><th>rbpf_paper (paper-faithful)</th>\
         <th>rbpf (coopnav defaults)</th></tr>"
        );
        for (nm, label) in [
            (PAPER_MULTIPATH_FREE, "multipath free"),
            (PAPER_MULTIPATH, "multipath included"),
        ] {
            let paper = |m: &str| {
                paper_table2(nm, m).map_or("<td>–</td>".into(), |v| {
                    format!("<td class=\"paper\">{v:.2}</td>")
                })
            };
            let ours = |m: &str| match row_index(nm, m) {
                Some(i) => cell_ms(
                    &format!("/results/{i}/horizontal_rms_m"),
                    (r.results[i].horizontal_rms_m, r.results[i].runs),
                    2,
                    1.0,
                    "",
                ),
                None => "<td>–</td>".into(),
            };
            let _ = writeln!(
                s,
                "<tr><td class=\"l\">{label} (<code>{}</code>)</td>{}{}{}{}{}{}{}</tr>",
                escape(nm),
                paper("static"),
                ours("static"),
                paper("smoothed_static"),
                ours("smoothed_static"),
                paper("rbpf"),
                ours("rbpf_paper"),
                ours("rbpf")
            );
        }
        let _ = writeln!(s, "</table>");
    }

    // Results per noise model.
    let mut noise_models: Vec<&str> = r.results.iter().map(|x| x.noise_model.as_str()).collect();
    noise_models.dedup();
    let _ = writeln!(s, "<h2 id=\"results\">Results per noise model</h2>");
    for nm in &noise_models {
        let _ = writeln!(
            s,
            "<h3>{}</h3>\n<table class=\"results\">\n<tr><th>method</th><th>runs</th>\
             <th>horizontal RMS (m)</th><th>p95 (m)</th><th>median (m)</th><th>max (m)</th>\
             <th>along-track RMS (m)</th><th>cross-track RMS (m)</th><th>lane id</th>\
             <th>median det P (m⁴)</th><th>in 95 % ellipse</th><th>common bias RMS (m)</th></tr>",
            escape(nm)
        );
        for (i, x) in r
            .results
            .iter()
            .enumerate()
            .filter(|(_, x)| x.noise_model == *nm)
        {
            let p = |f: &str| format!("/results/{i}/{f}");
            let _ = writeln!(
                s,
                "<tr><td class=\"l\">{}</td><td data-field=\"{}\" data-scale=\"1\">{}</td>\
                 {}{}{}{}{}{}{}{}{}{}</tr>",
                escape(&x.method),
                p("runs"),
                x.runs,
                cell_ms(
                    &p("horizontal_rms_m"),
                    (x.horizontal_rms_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("horizontal_p95_m"),
                    (x.horizontal_p95_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("horizontal_median_m"),
                    (x.horizontal_median_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("horizontal_max_m"),
                    (x.horizontal_max_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("along_track_rms_m"),
                    (x.along_track_rms_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("cross_track_rms_m"),
                    (x.cross_track_rms_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
                cell_ms(
                    &p("lane_id_accuracy"),
                    (x.lane_id_accuracy, x.runs),
                    1,
                    100.0,
                    " %"
                ),
                cell_sci(&p("cov_det_median_m4"), (x.cov_det_median_m4, x.runs)),
                cell_ms(
                    &p("consistency_95"),
                    (x.consistency_95, x.runs),
                    1,
                    100.0,
                    " %"
                ),
                cell_ms(
                    &p("common_bias_rms_m"),
                    (x.common_bias_rms_m, x.runs),
                    2,
                    1.0,
                    ""
                ),
            );
        }
        let _ = writeln!(s, "</table>");
    }

    // Per vehicle: mean over runs of each run's per-vehicle metrics.
    type Key = ((usize, String), (usize, String), String);
    let mut per: BTreeMap<Key, Vec<(usize, &Metrics)>> = BTreeMap::new();
    for (i, run) in r.runs.iter().enumerate() {
        for (v, m) in &run.per_vehicle {
            per.entry((
                noise_rank(&run.noise_model),
                method_rank(&run.method),
                v.clone(),
            ))
            .or_default()
            .push((i, m));
        }
    }
    let _ = writeln!(
        s,
        "<h2 id=\"vehicles\">Per vehicle (mean over runs)</h2>\n<table id=\"vehicles-table\">\n\
         <tr><th>noise model</th><th>method</th><th>vehicle</th><th>runs</th>\
         <th>horizontal RMS (m)</th><th>cross-track RMS (m)</th><th>lane id</th>\
         <th>in 95 % ellipse</th></tr>"
    );
    for (((_, nm), (_, method), v), ms) in &per {
        let vp = pointer_segment(v);
        let at = |field: &str, f: &dyn Fn(&Metrics) -> Option<f64>| -> Vec<(String, Option<f64>)> {
            ms.iter()
                .map(|(i, m)| (format!("/runs/{i}/per_vehicle/{vp}/{field}"), f(m)))
                .collect()
        };
        let _ =
            writeln!(
            s,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td>\
             {}{}{}{}</tr>",
            escape(nm),
            escape(method),
            escape(v),
            ms.len(),
            cell_mean(&at("horizontal/rms_m", &|m| m.horizontal.map(|h| h.rms_m)), 2, 1.0, ""),
            cell_mean(&at("cross_track_rms_m", &|m| m.cross_track_rms_m), 2, 1.0, ""),
            cell_mean(&at("lane_id_accuracy", &|m| m.lane_id_accuracy), 1, 100.0, " %"),
            cell_mean(&at("consistency_95", &|m| m.consistency_95), 1, 100.0, " %"),
        );
    }
    let _ = writeln!(s, "</table>");

    // Common biases per satellite.
    type SatKey = ((usize, String), (usize, String), crate::gnss::SatId);
    let mut sats: BTreeMap<SatKey, Vec<(usize, usize)>> = BTreeMap::new();
    for (i, run) in r.runs.iter().enumerate() {
        for (k, b) in run.common_bias.iter().enumerate() {
            sats.entry((
                noise_rank(&run.noise_model),
                method_rank(&run.method),
                b.prn,
            ))
            .or_default()
            .push((i, k));
        }
    }
    if !sats.is_empty() {
        let _ = writeln!(
            s,
            "<h2 id=\"satellites\">Common-bias estimation error per satellite (mean over runs)</h2>\n\
             <table id=\"satellites-table\">\n<tr><th>noise model</th><th>method</th><th>PRN</th>\
             <th>runs</th><th>error RMS (m)</th><th>mean sigma (m)</th><th>within 2 sigma</th></tr>"
        );
        for (((_, nm), (_, method), prn), at) in &sats {
            let of = |field: &str, f: &dyn Fn(&super::metrics::SatBiasError) -> f64| {
                at.iter()
                    .map(|&(i, k)| {
                        (
                            format!("/runs/{i}/common_bias/{k}/{field}"),
                            Some(f(&r.runs[i].common_bias[k])),
                        )
                    })
                    .collect::<Vec<_>>()
            };
            let _ = writeln!(
                s,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{prn}</td>\
                 <td>{}</td>{}{}{}</tr>",
                escape(nm),
                escape(method),
                at.len(),
                cell_mean(&of("rms_m", &|b| b.rms_m), 2, 1.0, ""),
                cell_mean(&of("mean_sigma_m", &|b| b.mean_sigma_m), 2, 1.0, ""),
                cell_mean(&of("within_2sigma", &|b| b.within_2sigma), 1, 100.0, " %"),
            );
        }
        let _ = writeln!(s, "</table>");
    }

    // Plots.
    let _ = writeln!(s, "<h2 id=\"plots\">Plots</h2>");
    if plots.is_empty() {
        let _ = writeln!(
            s,
            "<p class=\"note\">No plots: they need the per-epoch series, which merged reports do \
             not keep.</p>"
        );
    }
    for (name, png) in plots {
        let _ = writeln!(
            s,
            "<figure><img alt=\"{n}\" src=\"data:image/png;base64,{}\"><figcaption>{n}\
             </figcaption></figure>",
            base64(png),
            n = escape(name)
        );
    }
    let _ = writeln!(
        s,
        "<h2 id=\"definitions\">Definitions</h2>\n<ul>\n<li>Horizontal error: distance between \
         estimate and truth in the map plane; along- and cross-track: its components along and \
         across the true direction of travel.</li>\n<li>Lane id: share of epochs whose estimated \
         lane is the true lane.</li>\n<li>Median det P: median determinant of the 2-D position \
         covariance (the paper's Figs 4 and 6).</li>\n<li>In 95 % ellipse: share of epochs with \
         the truth inside the estimate's 95 % ellipse (0.95 is right; far below means \
         over-confident).</li>\n</ul>\n</body>\n</html>"
    );
    s
}

/// Writes `report.html` into `dir` (atomically) with the PNG files among `plot_files`, in
/// their order; returns its path.
pub fn write_html(dir: &Path, r: &Report, plot_files: &[PathBuf]) -> Result<PathBuf, ScoreError> {
    let mut plots = Vec::new();
    for p in plot_files
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
    {
        let bytes = std::fs::read(p).map_err(|e| ScoreError::File {
            path: p.clone(),
            message: e.to_string(),
        })?;
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        plots.push((name, bytes));
    }
    let path = dir.join(REPORT_HTML);
    crate::util::write_atomic(&path, render_html(r, &plots).as_bytes()).map_err(|e| {
        ScoreError::File {
            path: path.clone(),
            message: e.to_string(),
        }
    })?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(i.as_bytes()), o);
        }
    }

    #[test]
    fn text_is_escaped_and_pointers_encoded() {
        assert_eq!(
            escape("<a href=\"x\">&'"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;"
        );
        assert_eq!(pointer_segment("a/b~c"), "a~1b~0c");
    }
}
