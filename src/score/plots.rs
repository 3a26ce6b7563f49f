//! SVG and PNG plots of scored runs, drawn with plotters and the bundled DejaVu Sans font (no
//! system font libraries needed).
//!
//! Per noise model `NM` ([`render_all`] writes each as `.svg` and `.png`; characters outside
//! `[A-Za-z0-9._-]` in `NM` become `_`):
//!
//! | file | content |
//! | --- | --- |
//! | `NM_horizontal_error` | horizontal error over time of one vehicle, every method (paper Figs 3, 5) |
//! | `NM_cov_det` | determinant of its 2-D covariance over time, log axis (Figs 4, 6) |
//! | `NM_common_bias` | common-bias error of every satellite with 2-sigma bands, one panel per satellite, the methods that estimate it overlaid (Fig 7) |
//! | `NM_error_cdf` | distribution of the horizontal error, all runs and vehicles after warm-up; a method far beyond the others (99th percentile over 5 times the median method's) runs off the axis, its legend entry says so |
//! | `NM_map` | the whole network, the vehicle's true path and every method's estimates |
//! | `NM_map_junctions` | the same, zoomed on each junction the vehicle crosses (at most six, in the order crossed; without junctions in the map, the start, middle and end of its path), lanes drawn at their width |
//!
//! Legends sit in a column beside the plot areas, never over data. The time series come from
//! one example run (the lowest seed) and one vehicle (the lowest id with a scored epoch: the
//! one [`super::RunSeries`] keeps).
pub mod diagnostics;

use super::metrics::{RunSeries, ScoreError};
use super::report::method_rank;
use crate::map::RoadMap;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The bundled font (DejaVu Sans, Bitstream Vera licence: `assets/DejaVuSans-LICENSE.txt`).
pub static FONT_TTF: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

const W: u32 = 1200;
const H: u32 = 700;
/// Width of the legend column right of the plot areas (px).
const LEGEND_PX: u32 = 300;
const TITLE_PX: u32 = 30;
const LABEL_PX: u32 = 22;
const TICK_PX: u32 = 17;

/// Registers the bundled font as plotters' `sans-serif` family (once per process).
pub fn register_bundled_font() -> Result<(), ScoreError> {
    static ONCE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *ONCE.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_TTF).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(ScoreError::File {
            path: PathBuf::from("assets/DejaVuSans.ttf"),
            message: "bundled font could not be parsed".into(),
        })
    }
}

/// What to plot.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlotOptions {
    /// Warm-up interval shaded in the time series (s).
    pub warmup_s: f64,
}

/// What the plots are made of: per noise model, the example run of each method, and all
/// horizontal errors (after warm-up) per method.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlotData {
    /// (noise model, method) -> the example run's series.
    pub examples: BTreeMap<(String, String), RunSeries>,
    /// (noise model, method) -> horizontal errors (m) of every scored epoch of every run.
    pub horizontal_errors: BTreeMap<(String, String), super::metrics::Distribution>,
}

/// Colour of a method (fixed per method so that every plot agrees).
fn method_color(method: &str) -> RGBColor {
    const PALETTE: [RGBColor; 8] = [
        RGBColor(127, 127, 127), // spp
        RGBColor(148, 103, 189), // ekf
        RGBColor(214, 39, 40),   // static
        RGBColor(255, 127, 14),  // smoothed_static
        RGBColor(31, 119, 180),  // rbpf
        RGBColor(44, 160, 44),   // rbpf_paper
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
    ];
    let (rank, name) = method_rank(method);
    if rank < 6 {
        PALETTE[rank]
    } else {
        PALETTE[6 + name.len() % 2]
    }
}

fn draw_err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> ScoreError + '_ {
    move |e| ScoreError::File {
        path: path.to_path_buf(),
        message: format!("drawing failed: {e:?}"),
    }
}

type DrawFn<'a> = dyn Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String> + 'a;
type DrawPng<'a> = dyn Fn(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String> + 'a;

/// Writes `stem.svg` and `stem.png` (atomically) of `w` x `h` pixels with the same drawing
/// code.
fn render_both(
    stem: &Path,
    (w, h): (u32, u32),
    svg: &DrawFn<'_>,
    png: &DrawPng<'_>,
) -> Result<Vec<PathBuf>, ScoreError> {
    let svg_path = stem.with_extension("svg");
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
        area.fill(&WHITE).map_err(draw_err(&svg_path))?;
        svg(&area).map_err(draw_err(&svg_path))?;
        area.present().map_err(draw_err(&svg_path))?;
    }
    crate::util::write_atomic(&svg_path, text.as_bytes()).map_err(|e| ScoreError::File {
        path: svg_path.clone(),
        message: e.to_string(),
    })?;
    let png_path = stem.with_extension("png");
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let area = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        area.fill(&WHITE).map_err(draw_err(&png_path))?;
        png(&area).map_err(draw_err(&png_path))?;
        area.present().map_err(draw_err(&png_path))?;
    }
    let bytes = encode_png(&rgb, w, h);
    crate::util::write_atomic(&png_path, &bytes).map_err(|e| ScoreError::File {
        path: png_path.clone(),
        message: e.to_string(),
    })?;
    Ok(vec![svg_path, png_path])
}

/// A minimal PNG encoder (8-bit RGB, zlib via flate2, one IDAT chunk): keeps PNG output
/// deterministic and independent of image-crate versions.
fn encode_png(rgb: &[u8], w: u32, h: u32) -> Vec<u8> {
    use std::io::Write;
    fn crc32(data: &[u8]) -> u32 {
        let mut c = 0xffff_ffffu32;
        for &b in data {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    }
    let mut raw = Vec::with_capacity(((w * 3 + 1) * h) as usize);
    for row in rgb.chunks(w as usize * 3) {
        raw.push(0); // filter: none
        raw.extend_from_slice(row);
    }
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::new(6));
    z.write_all(&raw).expect("in-memory write");
    let idat = z.finish().expect("in-memory write");
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &idat);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// Tick label: no decimals for whole numbers, else up to three significant decimals.
fn tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{:.0}", v.round() + 0.0)
    } else {
        let t = format!("{v:.3}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn span(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo <= hi).then_some((lo, hi))
}

fn padded(lo: f64, hi: f64, frac: f64, min_width: f64) -> (f64, f64) {
    let w = (hi - lo).max(min_width);
    let c = 0.5 * (lo + hi);
    (c - 0.5 * w * (1.0 + frac), c + 0.5 * w * (1.0 + frac))
}

/// An axis-aligned window of the map plane (m).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Window {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Window {
    fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }

    /// The part of segment a-b inside the window (Liang-Barsky), if any.
    fn clip_segment(&self, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        (t0 <= t1).then_some((
            (a.0 + t0 * dx, a.1 + t0 * dy),
            (a.0 + t1 * dx, a.1 + t1 * dy),
        ))
    }

    /// A polyline cut to the window: the runs of it inside, each a polyline.
    fn clip_polyline(&self, line: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut cur: Vec<(f64, f64)> = Vec::new();
        for w in line.windows(2) {
            match self.clip_segment(w[0], w[1]) {
                Some((a, b)) => {
                    if cur.last() != Some(&a) {
                        if cur.len() >= 2 {
                            out.push(std::mem::take(&mut cur));
                        }
                        cur.clear();
                        cur.push(a);
                    }
                    cur.push(b);
                }
                None => {
                    if cur.len() >= 2 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                }
            }
        }
        if cur.len() >= 2 {
            out.push(cur);
        }
        out
    }

    /// A convex polygon cut to the window (Sutherland-Hodgman).
    fn clip_polygon(&self, poly: &[(f64, f64)]) -> Vec<(f64, f64)> {
        fn lerp_x(x: f64, a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
            (x, a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0))
        }
        fn lerp_y(y: f64, a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
            (a.0 + (b.0 - a.0) * (y - a.1) / (b.1 - a.1), y)
        }
        type Inside = fn(&Window, (f64, f64)) -> bool;
        type Cross = fn(&Window, (f64, f64), (f64, f64)) -> (f64, f64);
        let edges: [(Inside, Cross); 4] = [
            (|w, p| p.0 >= w.x0, |w, a, b| lerp_x(w.x0, a, b)),
            (|w, p| p.0 <= w.x1, |w, a, b| lerp_x(w.x1, a, b)),
            (|w, p| p.1 >= w.y0, |w, a, b| lerp_y(w.y0, a, b)),
            (|w, p| p.1 <= w.y1, |w, a, b| lerp_y(w.y1, a, b)),
        ];
        let mut pts = poly.to_vec();
        for (inside, cross) in edges {
            if pts.is_empty() {
                break;
            }
            let input = std::mem::take(&mut pts);
            for i in 0..input.len() {
                let (a, b) = (input[(i + input.len() - 1) % input.len()], input[i]);
                match (inside(self, a), inside(self, b)) {
                    (true, true) => pts.push(b),
                    (true, false) => pts.push(cross(self, a, b)),
                    (false, true) => {
                        pts.push(cross(self, a, b));
                        pts.push(b);
                    }
                    (false, false) => {}
                }
            }
        }
        pts
    }
}

/// One method's (t, value) series of the example vehicle.
struct Line {
    method: String,
    points: Vec<(f64, f64)>,
}

fn message_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    msg: &str,
) -> Result<(), String> {
    area.titled(title, ("sans-serif", TITLE_PX))
        .map_err(|e| format!("{e:?}"))?
        .draw_text(
            msg,
            &("sans-serif", LABEL_PX).into_text_style(area),
            (60, 80),
        )
        .map_err(|e| format!("{e:?}"))
}

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
enum Mark {
    Line(RGBColor),
    Dot(RGBColor),
    Band(RGBColor, f64),
}

/// One legend entry.
struct Entry {
    label: String,
    mark: Mark,
}

fn entry(label: impl Into<String>, mark: Mark) -> Entry {
    Entry {
        label: label.into(),
        mark,
    }
}

const WARMUP_GREY: RGBColor = RGBColor(230, 230, 230);
const LANE_GREY: RGBColor = RGBColor(190, 190, 190);
const LANE_FILL: RGBColor = RGBColor(225, 225, 225);

/// Titles `area` and splits the rest into the plot area (left) and the legend column (right,
/// [`LEGEND_PX`] wide).
#[allow(clippy::type_complexity)]
fn titled_with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<(DrawingArea<DB, Shift>, DrawingArea<DB, Shift>), String> {
    let area = area
        .titled(title, ("sans-serif", TITLE_PX))
        .map_err(|e| format!("{e:?}"))?;
    let (w, _) = area.dim_in_pixel();
    Ok(area.split_horizontally(w.saturating_sub(LEGEND_PX)))
}

/// Draws the legend entries top-down in their own column, outside every plot area.
fn side_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let font_px = LABEL_PX - 3;
    let style = ("sans-serif", font_px).into_text_style(area);
    let row = font_px as i32 + 14;
    let x = 8;
    for (i, en) in entries.iter().enumerate() {
        let y = 40 + i as i32 * row;
        match en.mark {
            Mark::Line(c) => area
                .draw(&PathElement::new(
                    vec![(x, y), (x + 28, y)],
                    c.stroke_width(3),
                ))
                .map_err(e)?,
            Mark::Dot(c) => area
                .draw(&Circle::new((x + 14, y), 5, c.filled()))
                .map_err(e)?,
            Mark::Band(c, alpha) => area
                .draw(&Rectangle::new(
                    [(x, y - 8), (x + 28, y + 8)],
                    c.mix(alpha).filled(),
                ))
                .map_err(e)?,
        }
        area.draw_text(&en.label, &style, (x + 38, y - font_px as i32 / 2))
            .map_err(e)?;
    }
    Ok(())
}

/// A time series chart's content: the grey warm-up band from `t.0` over `y`, one line per
/// method (only its positive points when `positive_only`, for a log axis); returns the legend.
fn draw_time_lines<'a, DB: DrawingBackend + 'a, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, Y>>,
    lines: &[Line],
    (t0, t1): (f64, f64),
    (lo, hi): (f64, f64),
    warmup_s: f64,
    positive_only: bool,
) -> Result<Vec<Entry>, String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let mut legend = Vec::new();
    if warmup_s > 0.0 {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(t0, lo), (t0 + warmup_s.min(t1 - t0), hi)],
                WARMUP_GREY.filled(),
            )))
            .map_err(e)?;
        legend.push(entry("warm-up (not scored)", Mark::Band(WARMUP_GREY, 1.0)));
    }
    for l in lines {
        let c = method_color(&l.method);
        chart
            .draw_series(LineSeries::new(
                l.points
                    .iter()
                    .copied()
                    .filter(|p| !positive_only || p.1 > 0.0),
                c.stroke_width(2),
            ))
            .map_err(e)?;
        legend.push(entry(l.method.clone(), Mark::Line(c)));
    }
    Ok(legend)
}

fn time_series<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    y_label: &str,
    lines: &[Line],
    log_y: bool,
    warmup_s: f64,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let Some((t0, t1)) = span(lines.iter().flat_map(|l| l.points.iter().map(|p| p.0))) else {
        return message_panel(area, title, "no epochs to plot");
    };
    let ys = lines.iter().flat_map(|l| l.points.iter().map(|p| p.1));
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let legend = if log_y {
        let Some((lo, hi)) = span(ys.filter(|v| *v > 0.0)) else {
            return message_panel(area, title, "no positive determinants to plot");
        };
        let (lo, hi) = (lo / 2.0, hi * 2.0);
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(60)
            .y_label_area_size(100)
            .build_cartesian_2d(t0..t1.max(t0 + 1.0), (lo..hi).log_scale())
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("time since start of run (s)")
            .y_desc(y_label)
            .label_style(("sans-serif", TICK_PX))
            .axis_desc_style(("sans-serif", LABEL_PX))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(e)?;
        draw_time_lines(&mut chart, lines, (t0, t1), (lo, hi), warmup_s, true)?
    } else {
        let (_, hi) = span(ys).unwrap_or((0.0, 1.0));
        let hi = (hi * 1.05).max(0.1);
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(60)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1.max(t0 + 1.0), 0.0..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("time since start of run (s)")
            .y_desc(y_label)
            .label_style(("sans-serif", TICK_PX))
            .axis_desc_style(("sans-serif", LABEL_PX))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .map_err(e)?;
        draw_time_lines(&mut chart, lines, (t0, t1), (0.0, hi), warmup_s, false)?
    };
    side_legend(&legend_area, &legend)
}

/// A method whose 99th-percentile error exceeds this many times the median method's is left
/// off the error CDF's axis.
const OFF_SCALE: f64 = 5.0;

/// The error CDF's axis end (m): 1.1 x the largest 99th percentile (sorted errors per
/// method), so that a few outliers do not squash the axis, leaving out a method whose 99th
/// percentile is beyond [`OFF_SCALE`] times the median method's (a diverged filter at
/// kilometres would flatten every other curve against the axis). `None` without errors.
fn cdf_axis_max_m(errors: &[(String, Vec<f64>)]) -> Option<f64> {
    let mut p99: Vec<f64> = errors
        .iter()
        .filter(|(_, v)| !v.is_empty())
        .map(|(_, v)| super::metrics::percentile_sorted(v, 0.99))
        .collect();
    p99.sort_by(f64::total_cmp);
    let median = *p99.get((p99.len().max(1) - 1) / 2)?;
    let hi = p99
        .iter()
        .copied()
        .filter(|&p| p <= OFF_SCALE * median)
        .fold(0.0f64, f64::max);
    (hi > 0.0).then_some(1.1 * hi)
}

/// Points of an error CDF drawn from a binned distribution (one with more errors than
/// [`super::metrics::EXACT_VALUES`]; below that, every error is drawn).
const CDF_POINTS: usize = 4096;

fn cdf_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    errors: &[(String, Vec<f64>)],
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let Some(x_hi) = cdf_axis_max_m(errors) else {
        return message_panel(area, title, "no scored epochs");
    };
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let mut chart = ChartBuilder::on(&plot)
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..x_hi, 0.0..1.0)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("horizontal error (m)")
        .y_desc("share of epochs with smaller error")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", LABEL_PX))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(e)?;
    let mut legend = Vec::new();
    for (method, v) in errors {
        if v.is_empty() {
            continue;
        }
        let n = v.len();
        let step = n.div_ceil(2000).max(1);
        let mut pts: Vec<(f64, f64)> = (0..n)
            .step_by(step)
            .map(|i| (v[i].min(x_hi), (i + 1) as f64 / n as f64))
            .collect();
        pts.push((v[n - 1].min(x_hi), 1.0));
        let c = method_color(method);
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(3)))
            .map_err(e)?;
        let label = if super::metrics::percentile_sorted(v, 0.99) > x_hi {
            format!("{method} (off axis)")
        } else {
            format!("{method} ({n})")
        };
        legend.push(entry(label, Mark::Line(c)));
    }
    legend.push(entry("(n: scored epochs)", Mark::Band(WHITE, 1.0)));
    side_legend(&legend_area, &legend)
}

/// One method's common-bias error of one satellite.
struct BiasSeries {
    method: String,
    /// (t, error, sigma, warm-up)
    points: Vec<(f64, f64, f64, bool)>,
}

/// Grid of `n` panels: (columns, rows).
fn grid_of(n: usize, max_cols: usize) -> (usize, usize) {
    let cols = n.clamp(1, max_cols);
    (cols, n.div_ceil(cols).max(1))
}

/// Height (px) of the small multiples of the common-bias plot for `n` satellites.
fn bias_size(n: usize) -> (u32, u32) {
    let (_, rows) = grid_of(n, 4);
    (1700, 60 + 320 * rows as u32)
}

/// Small multiples, one panel per satellite: every method's error with its 2-sigma band. Each
/// panel's y axis fits its own errors and bands after warm-up.
fn bias_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    sats: &[(crate::gnss::SatId, Vec<BiasSeries>)],
    warmup_s: f64,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    if sats
        .iter()
        .all(|(_, v)| v.iter().all(|s| s.points.is_empty()))
    {
        return message_panel(area, title, "no common-bias estimates");
    }
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let (cols, rows) = grid_of(sats.len(), 4);
    let parts = plot.split_evenly((rows, cols));
    let Some((t0, t1)) = span(
        sats.iter()
            .flat_map(|(_, v)| v.iter().flat_map(|s| s.points.iter().map(|p| p.0))),
    ) else {
        return Ok(());
    };
    let mut methods: Vec<&str> = Vec::new();
    for ((prn, series), part) in sats.iter().zip(parts.iter()) {
        let pts = || series.iter().flat_map(|s| s.points.iter());
        // Fit the scored part (after warm-up): the first seconds, tens of metres off while the
        // filters converge, are cut at the panel's edge rather than squashing the rest.
        let scored = pts().any(|p| !p.3);
        let (lo, hi) = span(
            pts()
                .filter(|p| !scored || !p.3)
                .flat_map(|p| [p.1, p.1 - 2.0 * p.2, p.1 + 2.0 * p.2]),
        )
        .map(|(lo, hi)| padded(lo, hi, 0.1, 0.5))
        .unwrap_or((-1.0, 1.0));
        let mut chart = ChartBuilder::on(part)
            .caption(format!("{prn}"), ("sans-serif", LABEL_PX))
            .margin(8)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(t0..t1.max(t0 + 1.0), lo..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_labels(5)
            .y_labels(5)
            .label_style(("sans-serif", TICK_PX - 2))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .map_err(e)?;
        let win = Window {
            x0: t0,
            x1: t1.max(t0 + 1.0),
            y0: lo,
            y1: hi,
        };
        if warmup_s > 0.0 {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(t0, lo), (t0 + warmup_s.min(t1 - t0), hi)],
                    WARMUP_GREY.filled(),
                )))
                .map_err(e)?;
        }
        for s in series {
            let c = method_color(&s.method);
            if !methods.contains(&s.method.as_str()) {
                methods.push(&s.method);
            }
            // The band: one vertical ±2σ bar per epoch, cut to the panel (bars, not polygons:
            // the bitmap backend fills thin polygons beyond their edges).
            let bars = s
                .points
                .iter()
                .filter_map(|p| win.clip_segment((p.0, p.1 - 2.0 * p.2), (p.0, p.1 + 2.0 * p.2)));
            chart
                .draw_series(bars.map(|(a, b)| PathElement::new(vec![a, b], c.mix(0.12))))
                .map_err(e)?;
            let line: Vec<(f64, f64)> = s.points.iter().map(|p| (p.0, p.1)).collect();
            // One pixel wide: the bitmap backend draws wider lines as polygons, and steep
            // segments of those spill beyond the panel.
            for run in win.clip_polyline(&line) {
                chart
                    .draw_series(std::iter::once(PathElement::new(run, c.stroke_width(1))))
                    .map_err(e)?;
            }
        }
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(t0, 0.0), (t1, 0.0)],
                BLACK.mix(0.6),
            )))
            .map_err(e)?;
    }
    let mut legend: Vec<Entry> = Vec::new();
    for m in methods {
        let c = method_color(m);
        legend.push(entry(format!("{m}: error"), Mark::Line(c)));
        legend.push(entry(format!("{m}: ±2σ"), Mark::Band(c, 0.25)));
    }
    if warmup_s > 0.0 {
        legend.push(entry("warm-up", Mark::Band(WARMUP_GREY, 1.0)));
    }
    legend.push(entry("x: time since start (s)", Mark::Band(WHITE, 1.0)));
    legend.push(entry("y: estimate − truth (m)", Mark::Band(WHITE, 1.0)));
    side_legend(&legend_area, &legend)
}

/// A lane to draw: centre line and width.
struct MapLane {
    centre: Vec<(f64, f64)>,
    width_m: f64,
}

struct MapData {
    lanes: Vec<MapLane>,
    truth: Vec<(f64, f64)>,
    estimates: Vec<(String, Vec<(f64, f64)>)>,
    /// Zoom windows (label, window): the junctions the vehicle crosses.
    zooms: Vec<(String, Window)>,
}

/// `win` widened so that metres are the same on both axes in a plot area of `pw` x `ph` px.
fn equal_scale(win: Window, pw: f64, ph: f64) -> Window {
    let scale = ((win.x1 - win.x0) / pw).max((win.y1 - win.y0) / ph);
    let (cx, cy) = (0.5 * (win.x0 + win.x1), 0.5 * (win.y0 + win.y1));
    Window {
        x0: cx - 0.5 * scale * pw,
        x1: cx + 0.5 * scale * pw,
        y0: cy - 0.5 * scale * ph,
        y1: cy + 0.5 * scale * ph,
    }
}

/// One map panel in `area` over `win` (equal scale): lanes (at their width when `lane_areas`),
/// estimates, truth.
fn map_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: Option<&str>,
    m: &MapData,
    win: Window,
    lane_areas: bool,
    dot_px: u32,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let (x_label, y_label, margin) = (45u32, 70u32, 10u32);
    let (w, h) = area.dim_in_pixel();
    let cap = if caption.is_some() { LABEL_PX + 14 } else { 0 };
    let pw = w.saturating_sub(y_label + 2 * margin).max(10) as f64;
    let ph = h.saturating_sub(x_label + 2 * margin + cap).max(10) as f64;
    let win = equal_scale(win, pw, ph);
    let mut b = ChartBuilder::on(area);
    if let Some(c) = caption {
        b.caption(c, ("sans-serif", LABEL_PX));
    }
    let mut chart = b
        .margin(margin)
        .x_label_area_size(x_label)
        .y_label_area_size(y_label)
        .build_cartesian_2d(win.x0..win.x1, win.y0..win.y1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(6)
        .y_labels(6)
        .label_style(("sans-serif", TICK_PX))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(e)?;
    if lane_areas {
        for l in &m.lanes {
            let quads = l.centre.windows(2).filter_map(|s| {
                let (a, b) = (s[0], s[1]);
                let len = (b.0 - a.0).hypot(b.1 - a.1);
                if len <= 0.0 {
                    return None;
                }
                let (nx, ny) = (
                    -(b.1 - a.1) / len * 0.5 * l.width_m,
                    (b.0 - a.0) / len * 0.5 * l.width_m,
                );
                let q = win.clip_polygon(&[
                    (a.0 + nx, a.1 + ny),
                    (b.0 + nx, b.1 + ny),
                    (b.0 - nx, b.1 - ny),
                    (a.0 - nx, a.1 - ny),
                ]);
                (q.len() >= 3).then_some(q)
            });
            chart
                .draw_series(quads.map(|q| Polygon::new(q, LANE_FILL.filled())))
                .map_err(e)?;
        }
    }
    for l in &m.lanes {
        for run in win.clip_polyline(&l.centre) {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    run,
                    LANE_GREY.stroke_width(if lane_areas { 1 } else { 2 }),
                )))
                .map_err(e)?;
        }
    }
    for (method, v) in &m.estimates {
        let c = method_color(method);
        chart
            .draw_series(
                v.iter()
                    .filter(|p| win.contains(**p))
                    .map(|&p| Circle::new(p, dot_px, c.filled())),
            )
            .map_err(e)?;
    }
    // Thin where lanes are drawn at their width, so that estimates on the truth still show.
    let truth_px = if lane_areas { 1 } else { 2 };
    for run in win.clip_polyline(&m.truth) {
        chart
            .draw_series(std::iter::once(PathElement::new(
                run,
                BLACK.stroke_width(truth_px),
            )))
            .map_err(e)?;
    }
    Ok(())
}

fn map_legend(m: &MapData, lane_areas: bool) -> Vec<Entry> {
    let mut legend = vec![entry("lane centre lines", Mark::Line(LANE_GREY))];
    if lane_areas {
        legend.push(entry("lanes at their width", Mark::Band(LANE_FILL, 1.0)));
    }
    legend.push(entry("truth", Mark::Line(BLACK)));
    for (method, _) in &m.estimates {
        legend.push(entry(method.clone(), Mark::Dot(method_color(method))));
    }
    legend
}

/// The whole network with the vehicle's path and estimates.
fn map_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    m: &MapData,
) -> Result<(), String> {
    let pts = || {
        m.truth
            .iter()
            .chain(m.estimates.iter().flat_map(|(_, v)| v.iter()))
            .chain(m.lanes.iter().flat_map(|l| l.centre.iter()))
            .copied()
    };
    let (Some((x0, x1)), Some((y0, y1))) = (span(pts().map(|p| p.0)), span(pts().map(|p| p.1)))
    else {
        return message_panel(area, title, "no positions to plot");
    };
    let (x0, x1) = padded(x0, x1, 0.04, 10.0);
    let (y0, y1) = padded(y0, y1, 0.04, 10.0);
    let (plot, legend_area) = titled_with_legend(area, title)?;
    map_panel(&plot, None, m, Window { x0, x1, y0, y1 }, false, 2)?;
    side_legend(&legend_area, &map_legend(m, false))
}

/// Smallest width (m) of a zoomed map window: a 3.5 m lane is then about 30 px wide.
const ZOOM_WIDTH_M: f64 = 50.0;

/// Size (px) of the junction small multiples for `n` junctions.
fn junctions_size(n: usize) -> (u32, u32) {
    let (cols, rows) = grid_of(n, 3);
    (
        (LEGEND_PX + 520 * cols as u32).max(W),
        60 + 520 * rows as u32,
    )
}

/// Small multiples zoomed on the junctions the vehicle crosses (on a map without junction
/// geometry: the start, middle and end of its path), lanes at their width.
fn junctions_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    m: &MapData,
) -> Result<(), String> {
    if m.zooms.is_empty() {
        return message_panel(area, title, "no positions to plot");
    }
    let (plot, legend_area) = titled_with_legend(area, title)?;
    let (cols, rows) = grid_of(m.zooms.len(), 3);
    for ((label, win), part) in m.zooms.iter().zip(plot.split_evenly((rows, cols)).iter()) {
        map_panel(part, Some(label), m, *win, true, 3)?;
    }
    side_legend(&legend_area, &map_legend(m, true))
}

/// The junctions a path crosses, in the order crossed (at most `max`): windows around the
/// internal lanes of each junction (SUMO internal edges `:JUNCTION_N`), widened to at least
/// `min_width_m` so that lanes of 3 to 4 m show as bands.
fn crossed_junctions(
    map: &RoadMap,
    path: &[(f64, f64)],
    max: usize,
    min_width_m: f64,
) -> Vec<(String, Window)> {
    let mut boxes: BTreeMap<&str, Window> = BTreeMap::new();
    for l in map
        .lanes
        .iter()
        .filter(|l| l.allows_vehicles && l.function == crate::map::EdgeFunction::Internal)
    {
        let id = l.edge_id.trim_start_matches(':');
        let junction = id.rsplit_once('_').map_or(id, |(j, _)| j);
        let b = boxes.entry(junction).or_insert(Window {
            x0: f64::INFINITY,
            x1: f64::NEG_INFINITY,
            y0: f64::INFINITY,
            y1: f64::NEG_INFINITY,
        });
        for p in &l.shape {
            b.x0 = b.x0.min(p[0]);
            b.x1 = b.x1.max(p[0]);
            b.y0 = b.y0.min(p[1]);
            b.y1 = b.y1.max(p[1]);
        }
    }
    let mut crossed: Vec<(usize, String, Window)> = boxes
        .into_iter()
        .filter_map(|(j, b)| {
            let (x0, x1) = padded(b.x0, b.x1, 0.0, min_width_m);
            let (y0, y1) = padded(b.y0, b.y1, 0.0, min_width_m);
            let inner = Window {
                x0: b.x0,
                x1: b.x1,
                y0: b.y0,
                y1: b.y1,
            };
            let first = path.iter().position(|p| inner.contains(*p))?;
            Some((first, format!("junction {j}"), Window { x0, x1, y0, y1 }))
        })
        .collect();
    crossed.sort_by(|a, b| a.0.cmp(&b.0).then_with(|| a.1.cmp(&b.1)));
    crossed
        .into_iter()
        .take(max)
        .map(|(_, l, w)| (l, w))
        .collect()
}

/// Renders every plot for every noise model into `dir` (created if needed); returns the files
/// written.
pub fn render_all(
    dir: &Path,
    data: &PlotData,
    map: &RoadMap,
    opts: &PlotOptions,
) -> Result<Vec<PathBuf>, ScoreError> {
    register_bundled_font()?;
    std::fs::create_dir_all(dir).map_err(|e| ScoreError::File {
        path: dir.to_path_buf(),
        message: e.to_string(),
    })?;
    let mut noise_models: Vec<&str> = data
        .examples
        .keys()
        .map(|k| k.0.as_str())
        .chain(data.horizontal_errors.keys().map(|k| k.0.as_str()))
        .collect();
    noise_models.sort_unstable();
    noise_models.dedup();
    let lanes: Vec<MapLane> = map
        .lanes
        .iter()
        .filter(|l| l.allows_vehicles)
        .map(|l| MapLane {
            centre: l.shape.iter().map(|p| (p[0], p[1])).collect(),
            width_m: l.width_m,
        })
        .collect();
    let mut written = Vec::new();
    for nm in noise_models {
        let mut examples: Vec<&RunSeries> = data
            .examples
            .iter()
            .filter(|(k, _)| k.0 == nm)
            .map(|(_, s)| s)
            .collect();
        examples.sort_by_key(|s| method_rank(&s.method));
        let file_nm = crate::output::vehicle_file_stem(nm);
        let vehicle = examples
            .iter()
            .flat_map(|s| s.epochs.iter().map(|e| e.vehicle.clone()))
            .min();
        let vehicle_label = vehicle.clone().unwrap_or_else(|| "-".into());
        let run_label = examples
            .first()
            .map(|s| s.seed.map_or(s.run.clone(), |x| format!("seed {x}")))
            .unwrap_or_default();
        let of_vehicle = |s: &RunSeries, f: &dyn Fn(&super::metrics::EpochScore) -> f64| Line {
            method: s.method.clone(),
            points: s
                .epochs
                .iter()
                .filter(|e| Some(&e.vehicle) == vehicle.as_ref())
                .map(|e| (e.t_s, f(e)))
                .collect(),
        };
        let err_lines: Vec<Line> = examples
            .iter()
            .map(|s| of_vehicle(s, &|e| e.horizontal_m))
            .collect();
        let det_lines: Vec<Line> = examples
            .iter()
            .map(|s| of_vehicle(s, &|e| e.cov_det_m4))
            .collect();
        let title = format!("Horizontal error — {nm}, vehicle {vehicle_label}, {run_label}");
        let stem = dir.join(format!("{file_nm}_horizontal_error"));
        let y = "horizontal error (m)";
        written.extend(render_both(
            &stem,
            (W, H),
            &|a| time_series(a, &title, y, &err_lines, false, opts.warmup_s),
            &|a| time_series(a, &title, y, &err_lines, false, opts.warmup_s),
        )?);
        let title = format!("Covariance determinant — {nm}, vehicle {vehicle_label}, {run_label}");
        let stem = dir.join(format!("{file_nm}_cov_det"));
        let y = "det of 2-D position covariance (m⁴)";
        written.extend(render_both(
            &stem,
            (W, H),
            &|a| time_series(a, &title, y, &det_lines, true, opts.warmup_s),
            &|a| time_series(a, &title, y, &det_lines, true, opts.warmup_s),
        )?);

        // Common bias: every satellite, the methods that estimate it overlaid.
        let mut sats: BTreeMap<crate::gnss::SatId, Vec<BiasSeries>> = BTreeMap::new();
        for s in examples.iter().filter(|s| !s.bias.is_empty()) {
            let mut by_prn: BTreeMap<crate::gnss::SatId, Vec<(f64, f64, f64, bool)>> =
                BTreeMap::new();
            for b in &s.bias {
                by_prn
                    .entry(b.prn)
                    .or_default()
                    .push((b.t_s, b.error_m, b.sigma_m, b.warmup));
            }
            for (prn, points) in by_prn {
                sats.entry(prn).or_default().push(BiasSeries {
                    method: s.method.clone(),
                    points,
                });
            }
        }
        let sats: Vec<(crate::gnss::SatId, Vec<BiasSeries>)> = sats.into_iter().collect();
        let title = format!(
            "Common-bias estimation error with 2σ bands, per satellite — {nm}, {run_label}"
        );
        let stem = dir.join(format!("{file_nm}_common_bias"));
        written.extend(render_both(
            &stem,
            bias_size(sats.len()),
            &|a| bias_plot(a, &title, &sats, opts.warmup_s),
            &|a| bias_plot(a, &title, &sats, opts.warmup_s),
        )?);

        // CDF over all runs.
        let mut cdf: Vec<(String, Vec<f64>)> = data
            .horizontal_errors
            .iter()
            .filter(|(k, _)| k.0 == nm)
            .map(|(k, v)| (k.1.clone(), v.sorted_sample(CDF_POINTS)))
            .collect();
        cdf.sort_by_key(|(m, _)| method_rank(m));
        let title =
            format!("Horizontal error distribution — {nm}, all runs and vehicles after warm-up");
        let stem = dir.join(format!("{file_nm}_error_cdf"));
        written.extend(render_both(
            &stem,
            (W, H),
            &|a| cdf_plot(a, &title, &cdf),
            &|a| cdf_plot(a, &title, &cdf),
        )?);

        // Map views: the whole network, then the junctions crossed.
        let truth: Vec<(f64, f64)> = examples
            .first()
            .map(|s| {
                s.epochs
                    .iter()
                    .filter(|e| Some(&e.vehicle) == vehicle.as_ref())
                    .map(|e| (e.true_xy_m[0], e.true_xy_m[1]))
                    .collect()
            })
            .unwrap_or_default();
        let mut zooms = crossed_junctions(map, &truth, 6, ZOOM_WIDTH_M);
        if zooms.is_empty() && !truth.is_empty() {
            // A map without junction geometry: the start, middle and end of the path.
            let n = truth.len();
            for (label, i) in [
                ("start of path", 0),
                ("middle of path", n / 2),
                ("end of path", n - 1),
            ] {
                let (x, y) = truth[i];
                let h = 0.5 * ZOOM_WIDTH_M;
                zooms.push((
                    label.to_string(),
                    Window {
                        x0: x - h,
                        x1: x + h,
                        y0: y - h,
                        y1: y + h,
                    },
                ));
            }
        }
        let md = MapData {
            lanes: lanes
                .iter()
                .map(|l| MapLane {
                    centre: l.centre.clone(),
                    width_m: l.width_m,
                })
                .collect(),
            truth,
            estimates: examples
                .iter()
                .map(|s| {
                    (
                        s.method.clone(),
                        s.epochs
                            .iter()
                            .filter(|e| Some(&e.vehicle) == vehicle.as_ref())
                            .map(|e| (e.est_xy_m[0], e.est_xy_m[1]))
                            .collect(),
                    )
                })
                .collect(),
            zooms,
        };
        let title = format!("Map view — {nm}, vehicle {vehicle_label}, {run_label}");
        let stem = dir.join(format!("{file_nm}_map"));
        written.extend(render_both(
            &stem,
            (W + 200, H + 200),
            &|a| map_plot(a, &title, &md),
            &|a| map_plot(a, &title, &md),
        )?);
        let title = format!(
            "Junctions crossed, lanes at their width — {nm}, vehicle {vehicle_label}, {run_label}"
        );
        let stem = dir.join(format!("{file_nm}_map_junctions"));
        written.extend(render_both(
            &stem,
            junctions_size(md.zooms.len()),
            &|a| junctions_plot(a, &title, &md),
            &|a| junctions_plot(a, &title, &md),
        )?);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_cdf_axis_leaves_a_diverged_method_off() {
        let sorted = |hi: f64| (0..100).map(|i| hi * i as f64 / 99.0).collect::<Vec<_>>();
        let e = |name: &str, hi: f64| (name.to_string(), sorted(hi));
        // Five methods within metres and one at kilometres: the axis fits the five.
        let errs = vec![
            e("a", 4.0),
            e("b", 5.0),
            e("c", 6.0),
            e("d", 3.0),
            e("e", 8.0),
            e("diverged", 3000.0),
        ];
        let hi = cdf_axis_max_m(&errs).unwrap();
        let p8 = crate::score::metrics::percentile_sorted(&sorted(8.0), 0.99);
        assert!((hi - 1.1 * p8).abs() < 1e-9, "{hi}");
        // Without an outlier the largest 99th percentile sets it, as before.
        assert!((cdf_axis_max_m(&errs[..5]).unwrap() - hi).abs() < 1e-9);
        assert_eq!(cdf_axis_max_m(&[]), None);
        assert_eq!(cdf_axis_max_m(&[e("z", 0.0)]), None);
    }

    #[test]
    fn empty_series_render_message_panels_not_errors() {
        let dir = tempfile::tempdir().unwrap();
        let mut data = PlotData::default();
        let key = ("a/b".to_string(), "spp".to_string());
        data.examples.insert(
            key.clone(),
            RunSeries {
                noise_model: key.0.clone(),
                method: key.1.clone(),
                run: "r".into(),
                seed: None,
                epochs: vec![],
                bias: vec![],
                horizontal_errors: Default::default(),
            },
        );
        data.horizontal_errors.insert(key, Default::default());
        let files = render_all(
            dir.path(),
            &data,
            &RoadMap::default(),
            &PlotOptions::default(),
        )
        .unwrap();
        assert_eq!(files.len(), 12);
        assert!(files
            .iter()
            .all(|f| f.file_name().unwrap().to_str().unwrap().starts_with("a_b_")));
        let svg = std::fs::read_to_string(dir.path().join("a_b_horizontal_error.svg")).unwrap();
        assert!(svg.contains("no epochs to plot"));
    }

    #[test]
    fn png_encoder_writes_a_valid_signature_and_crc() {
        let png = encode_png(&[255, 0, 0, 0, 255, 0], 2, 1);
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&png[12..16], b"IHDR");
        // Every PNG ends with the same IEND chunk, whose CRC is AE 42 60 82.
        assert_eq!(&png[png.len() - 12..], b"\0\0\0\0IEND\xae\x42\x60\x82");
    }
}
