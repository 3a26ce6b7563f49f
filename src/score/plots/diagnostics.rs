//! Plots of one vehicle's GNSS diagnostics ([`crate::estimate::diagnostics`], as
//! `coopnav run --outputs ...,diagnostics` writes them), each as `.svg` and `.png`:
//!
//! | file | content |
//! | --- | --- |
//! | `VEHICLE_skyplot` | every satellite's track in azimuth and elevation (north up, east right, zenith in the centre); a dot where the estimator used the pseudo-range, a cross where it rejected it, coloured by the truth's LOS (green) or NLOS (red) where the run's truth is given, else blue |
//! | `VEHICLE_dop` | HDOP, VDOP, PDOP and GDOP of the used satellites over time (above; drawn at most at 20, one-pixel lines: plotters' wider lines throw spikes at sharp turns), satellites in view, used and rejected (below) |
//! | `VEHICLE_residuals` | pseudo-range residual over time, one panel per satellite: used (blue) and rejected (red), a triangle where the truth says NLOS |
use super::{
    entry, grid_of, message_panel, padded, render_both, side_legend, span, tick,
    titled_with_legend, Entry, Mark, LABEL_PX, TICK_PX,
};
use crate::estimate::diagnostics::{EpochDiagnostics, SatStatus};
use crate::gnss::SatId;
use crate::score::ScoreError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};

/// (GPS week, seconds of week in units of 0.1 ms, satellite) of the pseudo-ranges the truth says
/// are NLOS ([`nlos_key`]).
pub type NlosSet = HashSet<(i32, i64, SatId)>;

/// The key of a pseudo-range in an [`NlosSet`]: the truth writes its times to 0.1 us and the
/// diagnostics in shortest round-trip form, so they are matched at 0.1 ms.
pub fn nlos_key(t: &crate::frames::GpsTime, prn: SatId) -> (i32, i64, SatId) {
    (t.week, (t.tow_s * 1e4).round() as i64, prn)
}

const USED: RGBColor = RGBColor(31, 119, 180);
const REJECTED: RGBColor = RGBColor(214, 39, 40);
const LOS: RGBColor = RGBColor(44, 160, 44);
const NLOS: RGBColor = RGBColor(214, 39, 40);
const GRID: RGBColor = RGBColor(200, 200, 200);
/// At most this many epochs are drawn per plot (every k-th epoch beyond).
const MAX_EPOCHS: usize = 2000;

fn step_of(n: usize) -> usize {
    n.div_ceil(MAX_EPOCHS).max(1)
}

fn is_nlos(nlos: Option<&NlosSet>, d: &EpochDiagnostics, prn: SatId) -> Option<bool> {
    nlos.map(|s| s.contains(&nlos_key(&d.time, prn)))
}

fn skyplot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    epochs: &[EpochDiagnostics],
    nlos: Option<&NlosSet>,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    if epochs.iter().all(|d| d.sats.is_empty()) {
        return message_panel(area, title, "no satellites to plot");
    }
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let (w, h) = plot.dim_in_pixel();
    let side = w.min(h) as i32 - 60;
    let plot = plot.margin(30, 30, (w as i32 - side - 60).max(0) as u32 / 2, 0);
    let r90 = 90.0;
    let mut chart = ChartBuilder::on(&plot)
        .build_cartesian_2d(-r90 * 1.08..r90 * 1.08, -r90 * 1.08..r90 * 1.08)
        .map_err(e)?;
    // Elevation rings and azimuth spokes.
    let xy = |az_deg: f64, el_deg: f64| {
        let r = (90.0 - el_deg.clamp(0.0, 90.0)) * r90 / 90.0;
        let a = az_deg.to_radians();
        (r * a.sin(), r * a.cos())
    };
    for el in [0.0, 30.0, 60.0] {
        let ring: Vec<(f64, f64)> = (0..=120).map(|k| xy(3.0 * k as f64, el)).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(
                ring,
                GRID.stroke_width(1),
            )))
            .map_err(e)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{el:.0}°"),
                xy(45.0, el),
                ("sans-serif", TICK_PX).into_font(),
            )))
            .map_err(e)?;
    }
    for az in (0..360).step_by(30) {
        let spoke = vec![xy(az as f64, 90.0), xy(az as f64, 0.0)];
        chart
            .draw_series(std::iter::once(PathElement::new(
                spoke,
                GRID.stroke_width(1),
            )))
            .map_err(e)?;
    }
    for (label, az) in [("N", 0.0), ("E", 90.0), ("S", 180.0), ("W", 270.0)] {
        let (x, y) = xy(az, -5.0);
        chart
            .draw_series(std::iter::once(Text::new(
                label,
                (x - 2.0, y + 2.0),
                ("sans-serif", LABEL_PX).into_font(),
            )))
            .map_err(e)?;
    }
    let step = step_of(epochs.len());
    let colour = |n: Option<bool>| match n {
        Some(true) => NLOS,
        Some(false) => LOS,
        None => USED,
    };
    let mut last: BTreeMap<SatId, (f64, f64)> = BTreeMap::new();
    // LOS first, so that the NLOS points on the same stretch of track stay visible.
    let mut points: Vec<(Option<bool>, (f64, f64), SatStatus)> = Vec::new();
    for d in epochs.iter().step_by(step) {
        for s in d.sats.iter().filter(|s| s.elevation_deg >= 0.0) {
            let p = xy(s.azimuth_deg, s.elevation_deg);
            last.insert(s.sat, p);
            points.push((is_nlos(nlos, d, s.sat), p, s.status));
        }
    }
    points.sort_by_key(|x| x.0 == Some(true));
    for &(n, p, status) in &points {
        let c = colour(n);
        match status {
            SatStatus::Used => chart
                .draw_series(std::iter::once(Circle::new(p, 2, c.filled())))
                .map_err(e)?,
            _ => chart
                .draw_series(std::iter::once(Cross::new(p, 3, c.stroke_width(1))))
                .map_err(e)?,
        };
    }
    for (prn, p) in last {
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{prn}"),
                (p.0 + 2.0, p.1 + 2.0),
                ("sans-serif", TICK_PX).into_font(),
            )))
            .map_err(e)?;
    }
    let mut legend: Vec<Entry> = Vec::new();
    if nlos.is_some() {
        legend.push(entry("LOS (truth), used", Mark::Dot(LOS)));
        legend.push(entry("NLOS (truth), used", Mark::Dot(NLOS)));
    } else {
        legend.push(entry("used (no truth given)", Mark::Dot(USED)));
    }
    legend.push(entry(
        "cross: rejected or masked",
        Mark::Line(RGBColor(0, 0, 0)),
    ));
    side_legend(&legend_area, &legend)
}

/// Seconds since the first epoch.
fn t_of(epochs: &[EpochDiagnostics], d: &EpochDiagnostics) -> f64 {
    d.time.diff_s(&epochs[0].time)
}

fn dop_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    epochs: &[EpochDiagnostics],
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    if epochs.is_empty() {
        return message_panel(area, title, "no epochs to plot");
    }
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let (top, bottom) = plot.split_vertically(plot.dim_in_pixel().1 / 2);
    let step = step_of(epochs.len());
    let t1 = t_of(epochs, epochs.last().expect("not empty")).max(1.0);
    type Pick = fn(&crate::gnss::spp::Dop) -> f64;
    let dops: [(&str, RGBColor, Pick); 4] = [
        ("HDOP", RGBColor(140, 86, 75), |d| d.hdop),
        ("VDOP", RGBColor(255, 127, 14), |d| d.vdop),
        ("PDOP", RGBColor(44, 160, 44), |d| d.pdop),
        ("GDOP", RGBColor(148, 103, 189), |d| d.gdop),
    ];
    // DOPs above this are drawn at the axis top (a near-singular epoch would flatten the rest).
    const DOP_TOP: f64 = 20.0;
    let hi = span(epochs.iter().filter_map(|d| d.dop.map(|p| p.gdop)))
        .map_or(5.0, |(_, h)| h.min(DOP_TOP) * 1.05)
        .max(2.0);
    let mut chart = ChartBuilder::on(&top)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t1, 0.0..hi)
        .map_err(e)?;
    chart
        .configure_mesh()
        .y_desc("dilution of precision")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", LABEL_PX))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(e)?;
    let mut legend = Vec::new();
    for (name, c, pick) in dops {
        // Runs of epochs with a DOP, each its own line.
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for d in epochs.iter().step_by(step) {
            match d.dop {
                Some(p) => runs
                    .last_mut()
                    .expect("one run")
                    .push((t_of(epochs, d), pick(&p).min(hi))),
                None => runs.push(Vec::new()),
            }
        }
        for r in runs.into_iter().filter(|r| !r.is_empty()) {
            chart
                .draw_series(LineSeries::new(r, c.stroke_width(1)))
                .map_err(e)?;
        }
        legend.push(entry(name, Mark::Line(c)));
    }
    let counts: [(&str, RGBColor, Option<SatStatus>); 3] = [
        ("in view", RGBColor(90, 90, 90), None),
        ("used", USED, Some(SatStatus::Used)),
        ("rejected", REJECTED, Some(SatStatus::Rejected)),
    ];
    let n_hi = epochs.iter().map(|d| d.in_view()).max().unwrap_or(0) as f64 + 1.0;
    let mut chart = ChartBuilder::on(&bottom)
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t1, 0.0..n_hi.max(5.0))
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("time since the vehicle's first epoch (s)")
        .y_desc("satellites")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", LABEL_PX))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(e)?;
    for (name, c, status) in counts {
        let pts = epochs.iter().step_by(step).map(|d| {
            let n = status.map_or(d.in_view(), |s| d.count(s));
            (t_of(epochs, d), n as f64)
        });
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(1)))
            .map_err(e)?;
        legend.push(entry(format!("satellites {name}"), Mark::Line(c)));
    }
    side_legend(&legend_area, &legend)
}

fn residuals_size(n: usize) -> (u32, u32) {
    let (_, rows) = grid_of(n, 3);
    (1500, 60 + 260 * rows as u32)
}

fn residuals_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    epochs: &[EpochDiagnostics],
    nlos: Option<&NlosSet>,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    // prn -> (t, residual, used, nlos)
    let mut by_sat: BTreeMap<SatId, Vec<(f64, f64, bool, bool)>> = BTreeMap::new();
    let step = step_of(epochs.len());
    for d in epochs.iter().step_by(step) {
        for s in d.sats.iter().filter(|s| s.status != SatStatus::Masked) {
            by_sat.entry(s.sat).or_default().push((
                t_of(epochs, d),
                s.residual_m,
                s.status == SatStatus::Used,
                is_nlos(nlos, d, s.sat) == Some(true),
            ));
        }
    }
    if by_sat.is_empty() {
        return message_panel(area, title, "no residuals to plot");
    }
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let (cols, rows) = grid_of(by_sat.len(), 3);
    let panels = plot.split_evenly((rows, cols));
    let t1 = t_of(epochs, epochs.last().expect("not empty")).max(1.0);
    for ((prn, pts), panel) in by_sat.iter().zip(panels.iter()) {
        // Each panel fits the residuals of its used pseudo-ranges (the rejected ones may be
        // hundreds of metres off) and at least +-5 m.
        let used = pts.iter().filter(|p| p.2).map(|p| p.1);
        let (lo, hi) = span(used).unwrap_or((-5.0, 5.0));
        let (lo, hi) = padded(lo.min(-5.0), hi.max(5.0), 0.1, 1.0);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{prn}"), ("sans-serif", LABEL_PX))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..t1, lo..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", TICK_PX - 3))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .x_labels(5)
            .y_labels(5)
            .draw()
            .map_err(e)?;
        for &(t, r, u, n) in pts {
            let c = if u { USED } else { REJECTED };
            let r = r.clamp(lo, hi);
            if n {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new((t, r), 4, c.filled())))
                    .map_err(e)?;
            } else {
                chart
                    .draw_series(std::iter::once(Circle::new((t, r), 2, c.filled())))
                    .map_err(e)?;
            }
        }
    }
    let mut legend = vec![
        entry("used", Mark::Dot(USED)),
        entry("rejected (clipped at the axis)", Mark::Dot(REJECTED)),
    ];
    if nlos.is_some() {
        legend.push(entry(
            "triangle: NLOS (truth)",
            Mark::Line(RGBColor(0, 0, 0)),
        ));
    }
    legend.push(entry(
        "residual (m) vs time (s)",
        Mark::Line(RGBColor(255, 255, 255)),
    ));
    side_legend(&legend_area, &legend)
}

/// Writes the three plots of one vehicle's diagnostics into `dir` as `STEM_skyplot`,
/// `STEM_dop` and `STEM_residuals` (`.svg` and `.png`); `label` goes into the titles
/// (method, run). Returns the files written.
pub fn render_vehicle_diagnostics(
    dir: &Path,
    stem: &str,
    label: &str,
    epochs: &[EpochDiagnostics],
    nlos: Option<&NlosSet>,
) -> Result<Vec<PathBuf>, ScoreError> {
    super::register_bundled_font()?;
    std::fs::create_dir_all(dir).map_err(|e| ScoreError::File {
        path: dir.to_path_buf(),
        message: e.to_string(),
    })?;
    let mut out = Vec::new();
    let t = format!("{label}: {stem}, skyplot");
    out.extend(render_both(
        &dir.join(format!("{stem}_skyplot")),
        (1100, 800),
        &|a| skyplot(a, &t, epochs, nlos),
        &|a| skyplot(a, &t, epochs, nlos),
    )?);
    let t = format!("{label}: {stem}, DOP and satellites");
    out.extend(render_both(
        &dir.join(format!("{stem}_dop")),
        (1200, 800),
        &|a| dop_plot(a, &t, epochs),
        &|a| dop_plot(a, &t, epochs),
    )?);
    let n = (epochs.iter().flat_map(|d| d.sats.iter()))
        .filter(|s| s.status != SatStatus::Masked)
        .map(|s| s.sat)
        .collect::<HashSet<_>>()
        .len();
    let t = format!("{label}: {stem}, pseudo-range residuals");
    out.extend(render_both(
        &dir.join(format!("{stem}_residuals")),
        residuals_size(n),
        &|a| residuals_plot(a, &t, epochs, nlos),
        &|a| residuals_plot(a, &t, epochs, nlos),
    )?);
    Ok(out)
}
