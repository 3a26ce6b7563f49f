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
//! | `NM_common_bias` | common-bias error of one satellite with 2-sigma bars, smoothed_static beside rbpf (Fig 7) |
//! | `NM_error_cdf` | distribution of the horizontal error, all runs and vehicles after warm-up |
//! | `NM_map` | the vehicle's true path and every method's estimates over the lanes |
//!
//! The time series come from one example run (the lowest seed) and one vehicle (the first id
//! unless [`PlotOptions::vehicle`] names one).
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
    /// Vehicle of the time-series plots (default: the first vehicle id of the example run).
    pub vehicle: Option<String>,
    /// Satellite of the common-bias plot (default: the one with the most estimates).
    pub prn: Option<u8>,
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
    pub horizontal_errors: BTreeMap<(String, String), Vec<f64>>,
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

/// Writes `stem.svg` and `stem.png` (atomically) with the same drawing code.
fn render_both(
    stem: &Path,
    svg: &DrawFn<'_>,
    png: &DrawPng<'_>,
) -> Result<Vec<PathBuf>, ScoreError> {
    let svg_path = stem.with_extension("svg");
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, (W, H)).into_drawing_area();
        area.fill(&WHITE).map_err(draw_err(&svg_path))?;
        svg(&area).map_err(draw_err(&svg_path))?;
        area.present().map_err(draw_err(&svg_path))?;
    }
    crate::util::write_atomic(&svg_path, text.as_bytes()).map_err(|e| ScoreError::File {
        path: svg_path.clone(),
        message: e.to_string(),
    })?;
    let png_path = stem.with_extension("png");
    let mut rgb = vec![0u8; (W * H * 3) as usize];
    {
        let area = BitMapBackend::with_buffer(&mut rgb, (W, H)).into_drawing_area();
        area.fill(&WHITE).map_err(draw_err(&png_path))?;
        png(&area).map_err(draw_err(&png_path))?;
        area.present().map_err(draw_err(&png_path))?;
    }
    let bytes = encode_png(&rgb, W, H);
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

/// The legend box every chart uses, at `position`, with labels of `font_px`.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    font_px: u32,
    position: SeriesLabelPosition,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", font_px))
        .position(position)
        .draw()
        .map_err(|x| format!("{x:?}"))
}

/// A time series chart's content: the grey warm-up band from `t.0` over `y`, one line per
/// method (only its positive points when `positive_only`, for a log axis) and the legend.
fn draw_time_lines<'a, DB: DrawingBackend + 'a, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, Y>>,
    lines: &[Line],
    (t0, t1): (f64, f64),
    (lo, hi): (f64, f64),
    warmup_s: f64,
    positive_only: bool,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    if warmup_s > 0.0 {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(t0, lo), (t0 + warmup_s.min(t1 - t0), hi)],
                RGBColor(230, 230, 230).filled(),
            )))
            .map_err(e)?
            .label("warm-up (not scored)")
            .legend(|(x, y)| {
                Rectangle::new(
                    [(x, y - 7), (x + 24, y + 7)],
                    RGBColor(210, 210, 210).filled(),
                )
            });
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
            .map_err(e)?
            .label(l.method.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
    }
    draw_legend(chart, LABEL_PX, SeriesLabelPosition::UpperRight)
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
    if log_y {
        let Some((lo, hi)) = span(ys.filter(|v| *v > 0.0)) else {
            return message_panel(area, title, "no positive determinants to plot");
        };
        let (lo, hi) = (lo / 2.0, hi * 2.0);
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", TITLE_PX))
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
        draw_time_lines(&mut chart, lines, (t0, t1), (lo, hi), warmup_s, true)?;
    } else {
        let (_, hi) = span(ys).unwrap_or((0.0, 1.0));
        let hi = (hi * 1.08).max(0.1);
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", TITLE_PX))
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
        draw_time_lines(&mut chart, lines, (t0, t1), (0.0, hi), warmup_s, false)?;
    }
    Ok(())
}

fn cdf_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    errors: &[(String, Vec<f64>)],
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    // Clip the axis at the largest 99th percentile so that a few outliers do not squash it.
    let x_hi = errors
        .iter()
        .filter(|(_, v)| !v.is_empty())
        .map(|(_, v)| super::metrics::percentile_sorted(v, 0.99))
        .fold(0.0f64, f64::max);
    if x_hi <= 0.0 {
        return message_panel(area, title, "no scored epochs");
    }
    let x_hi = x_hi * 1.1;
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", TITLE_PX))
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
            .map_err(e)?
            .label(format!("{method} ({n} epochs)"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
    }
    draw_legend(&mut chart, LABEL_PX, SeriesLabelPosition::LowerRight)?;
    Ok(())
}

struct BiasPanel {
    method: String,
    /// (t, error, sigma)
    points: Vec<(f64, f64, f64)>,
}

fn bias_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    prn: Option<u8>,
    panels: &[BiasPanel],
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let area = area.titled(title, ("sans-serif", TITLE_PX)).map_err(e)?;
    let parts = area.split_evenly((1, panels.len().max(1)));
    // A common y range so that the panels compare at a glance.
    let (lo, hi) = span(panels.iter().flat_map(|p| {
        p.points
            .iter()
            .flat_map(|q| [q.1 - 2.0 * q.2, q.1 + 2.0 * q.2])
    }))
    .map(|(lo, hi)| padded(lo, hi, 0.1, 0.5))
    .unwrap_or((-1.0, 1.0));
    for (p, part) in panels.iter().zip(parts.iter()) {
        let sub = match prn {
            Some(prn) => format!("{} — G{prn:02}", p.method),
            None => p.method.clone(),
        };
        let Some((t0, t1)) = span(p.points.iter().map(|q| q.0)) else {
            message_panel(part, &sub, "no common-bias estimates")?;
            continue;
        };
        let mut chart = ChartBuilder::on(part)
            .caption(sub, ("sans-serif", LABEL_PX + 2))
            .margin(15)
            .x_label_area_size(55)
            .y_label_area_size(75)
            .build_cartesian_2d(t0..t1.max(t0 + 1.0), lo..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("time since start of run (s)")
            .y_desc("estimate − truth (m)")
            .label_style(("sans-serif", TICK_PX))
            .axis_desc_style(("sans-serif", LABEL_PX))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .map_err(e)?;
        let c = method_color(&p.method);
        let step = p.points.len().div_ceil(60).max(1);
        chart
            .draw_series(p.points.iter().step_by(step).map(|&(t, err, s)| {
                PathElement::new(
                    vec![(t, err - 2.0 * s), (t, err + 2.0 * s)],
                    c.mix(0.45).stroke_width(2),
                )
            }))
            .map_err(e)?
            .label("±2σ")
            .legend(move |(x, y)| {
                PathElement::new(
                    vec![(x + 12, y - 8), (x + 12, y + 8)],
                    c.mix(0.45).stroke_width(2),
                )
            });
        chart
            .draw_series(LineSeries::new(
                p.points.iter().map(|q| (q.0, q.1)),
                c.stroke_width(2),
            ))
            .map_err(e)?
            .label("error")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(t0, 0.0), (t1, 0.0)],
                BLACK.mix(0.6),
            )))
            .map_err(e)?;
        draw_legend(&mut chart, TICK_PX, SeriesLabelPosition::UpperRight)?;
    }
    Ok(())
}

struct MapData {
    lanes: Vec<Vec<(f64, f64)>>,
    truth: Vec<(f64, f64)>,
    estimates: Vec<(String, Vec<(f64, f64)>)>,
}

fn map_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    m: &MapData,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let pts = || {
        m.truth
            .iter()
            .chain(m.estimates.iter().flat_map(|(_, v)| v.iter()))
            .copied()
    };
    let (Some((x0, x1)), Some((y0, y1))) = (span(pts().map(|p| p.0)), span(pts().map(|p| p.1)))
    else {
        return message_panel(area, title, "no positions to plot");
    };
    // Equal scale on both axes: widen the shorter range to the plot's aspect ratio.
    let (pw, ph) = (W as f64 - 140.0, H as f64 - 140.0);
    let (mut x0, mut x1) = padded(x0, x1, 0.08, 10.0);
    let (mut y0, mut y1) = padded(y0, y1, 0.08, 10.0);
    let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    x0 = cx - 0.5 * scale * pw;
    x1 = cx + 0.5 * scale * pw;
    y0 = cy - 0.5 * scale * ph;
    y1 = cy + 0.5 * scale * ph;
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", TITLE_PX))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("east, net x (m)")
        .y_desc("north, net y (m)")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", LABEL_PX))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(e)?;
    let grey = RGBColor(190, 190, 190);
    let mut first = true;
    let visible = |l: &Vec<(f64, f64)>| {
        l.windows(2).any(|w| {
            let (a, b) = (w[0], w[1]);
            a.0.min(b.0) <= x1 && a.0.max(b.0) >= x0 && a.1.min(b.1) <= y1 && a.1.max(b.1) >= y0
        })
    };
    for l in m.lanes.iter().filter(|l| visible(l)) {
        let s = chart
            .draw_series(std::iter::once(PathElement::new(
                l.clone(),
                grey.stroke_width(2),
            )))
            .map_err(e)?;
        if first {
            s.label("lane centre lines").legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], grey.stroke_width(3))
            });
            first = false;
        }
    }
    for (method, v) in &m.estimates {
        let c = method_color(method);
        chart
            .draw_series(v.iter().map(|&p| Circle::new(p, 2, c.filled())))
            .map_err(e)?
            .label(method.clone())
            .legend(move |(x, y)| Circle::new((x + 12, y), 5, c.filled()));
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            m.truth.clone(),
            BLACK.stroke_width(2),
        )))
        .map_err(e)?
        .label("truth")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK.stroke_width(3)));
    draw_legend(&mut chart, LABEL_PX, SeriesLabelPosition::UpperLeft)?;
    Ok(())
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
        let vehicle = opts.vehicle.clone().or_else(|| {
            examples
                .iter()
                .flat_map(|s| s.epochs.iter().map(|e| e.vehicle.clone()))
                .min()
        });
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
        written.extend(render_both(
            &stem,
            &|a| {
                time_series(
                    a,
                    &title,
                    "horizontal error (m)",
                    &err_lines,
                    false,
                    opts.warmup_s,
                )
            },
            &|a| {
                time_series(
                    a,
                    &title,
                    "horizontal error (m)",
                    &err_lines,
                    false,
                    opts.warmup_s,
                )
            },
        )?);
        let title = format!("Covariance determinant — {nm}, vehicle {vehicle_label}, {run_label}");
        let stem = dir.join(format!("{file_nm}_cov_det"));
        written.extend(render_both(
            &stem,
            &|a| {
                time_series(
                    a,
                    &title,
                    "det of 2-D position covariance (m⁴)",
                    &det_lines,
                    true,
                    opts.warmup_s,
                )
            },
            &|a| {
                time_series(
                    a,
                    &title,
                    "det of 2-D position covariance (m⁴)",
                    &det_lines,
                    true,
                    opts.warmup_s,
                )
            },
        )?);

        // Common bias: smoothed_static beside rbpf (and rbpf_paper when present).
        let bias_methods: Vec<&RunSeries> = examples
            .iter()
            .copied()
            .filter(|s| {
                ["smoothed_static", "rbpf", "rbpf_paper"].contains(&s.method.as_str())
                    || !s.bias.is_empty()
            })
            .filter(|s| s.method != "spp" && s.method != "ekf")
            .collect();
        let prn = opts.prn.or_else(|| {
            let mut counts: BTreeMap<u8, usize> = BTreeMap::new();
            for s in &bias_methods {
                for b in &s.bias {
                    *counts.entry(b.prn).or_default() += 1;
                }
            }
            counts
                .iter()
                .max_by_key(|(p, n)| (**n, std::cmp::Reverse(**p)))
                .map(|(p, _)| *p)
        });
        let mut panels: Vec<BiasPanel> = bias_methods
            .iter()
            .map(|s| BiasPanel {
                method: s.method.clone(),
                points: s
                    .bias
                    .iter()
                    .filter(|b| Some(b.prn) == prn)
                    .map(|b| (b.t_s, b.error_m, b.sigma_m))
                    .collect(),
            })
            .collect();
        if panels.is_empty() {
            panels = ["smoothed_static", "rbpf"]
                .iter()
                .map(|m| BiasPanel {
                    method: m.to_string(),
                    points: vec![],
                })
                .collect();
        }
        let title = format!("Common-bias estimation error with 2σ bars — {nm}, {run_label}");
        let stem = dir.join(format!("{file_nm}_common_bias"));
        written.extend(render_both(
            &stem,
            &|a| bias_plot(a, &title, prn, &panels),
            &|a| bias_plot(a, &title, prn, &panels),
        )?);

        // CDF over all runs.
        let mut cdf: Vec<(String, Vec<f64>)> = data
            .horizontal_errors
            .iter()
            .filter(|(k, _)| k.0 == nm)
            .map(|(k, v)| {
                let mut v = v.clone();
                v.sort_by(f64::total_cmp);
                (k.1.clone(), v)
            })
            .collect();
        cdf.sort_by_key(|(m, _)| method_rank(m));
        let title =
            format!("Horizontal error distribution — {nm}, all runs and vehicles after warm-up");
        let stem = dir.join(format!("{file_nm}_error_cdf"));
        written.extend(render_both(&stem, &|a| cdf_plot(a, &title, &cdf), &|a| {
            cdf_plot(a, &title, &cdf)
        })?);

        // Map view.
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
        let md = MapData {
            lanes: map
                .lanes
                .iter()
                .filter(|l| l.allows_vehicles)
                .map(|l| l.shape.iter().map(|p| (p[0], p[1])).collect())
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
        };
        let title = format!("Map view — {nm}, vehicle {vehicle_label}, {run_label}");
        let stem = dir.join(format!("{file_nm}_map"));
        written.extend(render_both(&stem, &|a| map_plot(a, &title, &md), &|a| {
            map_plot(a, &title, &md)
        })?);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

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
            },
        );
        data.horizontal_errors.insert(key, vec![]);
        let files = render_all(
            dir.path(),
            &data,
            &RoadMap::default(),
            &PlotOptions::default(),
        )
        .unwrap();
        assert_eq!(files.len(), 10);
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
