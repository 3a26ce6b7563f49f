//! Estimate tables as CSV: one row per vehicle estimate (`estimates.csv`) and one row per
//! satellite common-bias estimate (`common_bias.csv`); `coopnav score` reads these tables.
//!
//! Each value is written to a stated resolution, far below what any estimate here resolves,
//! which keeps the tables about half the size of shortest round-trip text: lengths 0.1 mm
//! (`*_m`), speeds 0.1 mm/s (`*_mps`), latitude and longitude 1e-9 degrees (0.1 mm), the
//! covariance entries six significant digits, the mean of rejected pseudo-ranges 0.001 and
//! the effective sample size 0.01. Times (`gps_tow_s`) are written exactly, as they are the
//! key that matches estimates with truth.
//!
//! `estimates.csv` columns ([`ESTIMATES_CSV_HEADER`]):
//!
//! | column | meaning |
//! | --- | --- |
//! | `vehicle` | vehicle id (RINEX MARKER NAME) |
//! | `gps_week`, `gps_tow_s` | epoch, GPS week and seconds of week |
//! | `utc_unix_s` | the epoch as UTC seconds since 1970 (same as the MCAP log time) |
//! | `x_m`, `y_m`, `z_m` | position in the map's net frame (east, north, height; m) |
//! | `lat_deg`, `lon_deg`, `h_m` | the same position as WGS-84 latitude, longitude, ellipsoidal height (empty without a projection) |
//! | `vel_east_mps`, `vel_north_mps` | horizontal velocity (m/s) |
//! | `clock_bias_m`, `clock_drift_mps` | receiver clock bias (m) and drift (m/s) |
//! | `cov_xx_m2`, `cov_xy_m2`, `cov_yx_m2`, `cov_yy_m2` | horizontal covariance in the net frame (m^2) |
//! | `lane` | lane id of the estimate (empty when off every lane) |
//! | `used_sats`, `rejected_sats` | satellites used; pseudo-ranges rejected (mean over particles) |
//! | `effective_sample_size` | particle filters' ESS (empty for other methods) |
//! | `reseeded`, `uses_truth` | `true`/`false` diagnostics |
//! | `excluded` | satellites fault detection left out of the vehicle's single-receiver fix at this epoch (`G05 E12`; empty when none; see [`Diagnostics::excluded_prns`]) |
//!
//! `common_bias.csv` columns ([`COMMON_BIAS_CSV_HEADER`]): `gps_week`, `gps_tow_s`, `prn`
//! (a GPS satellite's PRN, `5`; any other satellite's RINEX id, `E05`: [`sat_column`]),
//! `bias_m`, `sigma_m`.
use super::OutputError;
use crate::estimate::{CommonBiasEstimate, Diagnostics, VehicleEstimate};
use crate::frames::{GpsTime, NetProjection, GPS_LEAP_SECONDS_2017};
use crate::gnss::{SatId, System};
use crate::util::AtomicFile;
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::path::Path;

/// Header line of `estimates.csv`.
pub const ESTIMATES_CSV_HEADER: &str = "vehicle,gps_week,gps_tow_s,utc_unix_s,x_m,y_m,z_m,lat_deg,lon_deg,h_m,vel_east_mps,vel_north_mps,clock_bias_m,clock_drift_mps,cov_xx_m2,cov_xy_m2,cov_yx_m2,cov_yy_m2,lane,used_sats,rejected_sats,effective_sample_size,reseeded,uses_truth,excluded";

/// Header line of `common_bias.csv`.
pub const COMMON_BIAS_CSV_HEADER: &str = "gps_week,gps_tow_s,prn,bias_m,sigma_m";

/// Decimal places of lengths (m) and speeds (m/s): 0.1 mm and 0.1 mm/s.
pub const METRE_DECIMALS: usize = 4;
/// Decimal places of latitude and longitude (deg): 1e-9 deg, about 0.1 mm.
pub const DEGREE_DECIMALS: usize = 9;
/// Significant digits of covariance entries (m^2).
pub const COVARIANCE_DIGITS: usize = 6;
/// Decimal places of the mean count of rejected pseudo-ranges.
const REJECTED_DECIMALS: usize = 3;
/// Decimal places of the effective sample size.
const ESS_DECIMALS: usize = 2;

/// `v` with `decimals` decimal places, trailing zeros (and a bare point) removed, and no
/// negative zero: `260`, `-3.0552`.
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// `v` to `digits` significant digits, in plain decimals where that is short, else in
/// exponent form (`1.5e-9`).
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return fixed(v, 0);
    }
    let magnitude = v.abs().log10().floor() as i64;
    let decimals = digits as i64 - 1 - magnitude;
    if (0..=12).contains(&decimals) {
        fixed(v, decimals as usize)
    } else if decimals < 0 && magnitude < 15 {
        // Large values: the integer part carries more digits than asked; keep them all.
        fixed(v, 0)
    } else {
        let s = format!("{:.*e}", digits - 1, v);
        // Trailing zeros of the mantissa go, as in `fixed`.
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    }
}

/// `e` as `estimates.csv` holds it: every value at its written resolution, exactly as reading
/// the table back gives it.
pub fn as_written(e: &VehicleEstimate) -> VehicleEstimate {
    let m = |v: f64| fixed(v, METRE_DECIMALS).parse().unwrap_or(v);
    VehicleEstimate {
        pos_m: e.pos_m.map(m),
        vel_mps: e.vel_mps.map(m),
        clock_bias_m: m(e.clock_bias_m),
        clock_drift_mps: m(e.clock_drift_mps),
        cov_xy_m2: e
            .cov_xy_m2
            .map(|v| significant(v, COVARIANCE_DIGITS).parse().unwrap_or(v)),
        diag: Diagnostics {
            rejected_sats: fixed(e.diag.rejected_sats, REJECTED_DECIMALS)
                .parse()
                .unwrap_or(e.diag.rejected_sats),
            effective_sample_size: e
                .diag
                .effective_sample_size
                .map(|v| fixed(v, ESS_DECIMALS).parse().unwrap_or(v)),
            ..e.diag.clone()
        },
        ..e.clone()
    }
}

/// `b` as `common_bias.csv` holds it (see [`as_written`]).
pub fn bias_as_written(b: &CommonBiasEstimate) -> CommonBiasEstimate {
    let m = |v: f64| fixed(v, METRE_DECIMALS).parse().unwrap_or(v);
    CommonBiasEstimate {
        bias_m: m(b.bias_m),
        sigma_m: m(b.sigma_m),
        ..*b
    }
}

pub(crate) fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}

/// UTC seconds since 1970 with nanosecond digits, from the same conversion as MCAP log times.
pub(crate) fn utc_seconds_text(t: &GpsTime) -> String {
    let ns = t.unix_utc_ns(GPS_LEAP_SECONDS_2017);
    format!("{}.{:09}", ns / 1_000_000_000, ns % 1_000_000_000)
}

/// Satellites as `G05 E12` (the `excluded` column, as `coopnav spp` writes it).
pub fn prn_list(sats: &[SatId]) -> String {
    sats.iter()
        .map(|s| s.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The satellites of a [`prn_list`]; `None` for anything else.
fn parse_prn_list(text: &str) -> Option<Vec<SatId>> {
    text.split_whitespace().map(SatId::parse).collect()
}

/// The `prn` column of `common_bias.csv`: a GPS satellite as its PRN (`5`, the column of the
/// GPS-only tables), any other as its RINEX id (`E05`), so that G05 and E05 differ.
pub fn sat_column(sat: SatId) -> String {
    match sat.system {
        System::Gps => sat.prn.to_string(),
        _ => sat.to_string(),
    }
}

/// A [`sat_column`] value (a bare number is GPS); `None` for anything else.
pub fn parse_sat_column(text: &str) -> Option<SatId> {
    let t = text.trim();
    match t.parse::<u8>() {
        Ok(p) => (p > 0).then_some(SatId::gps(p)),
        Err(_) => SatId::parse(t),
    }
}

/// Writes estimates as CSV (header first) to any writer.
pub fn format_estimates_csv<W: Write>(
    w: &mut W,
    estimates: &[VehicleEstimate],
    proj: Option<&NetProjection>,
) -> std::io::Result<()> {
    writeln!(w, "{ESTIMATES_CSV_HEADER}")?;
    for e in estimates {
        format_estimate_row(w, e, proj)?;
    }
    Ok(())
}

/// Writes one row of `estimates.csv`.
pub fn format_estimate_row<W: Write>(
    w: &mut W,
    e: &VehicleEstimate,
    proj: Option<&NetProjection>,
) -> std::io::Result<()> {
    let geo = match proj {
        Some(p) if e.pos_m.iter().all(|v| v.is_finite()) => {
            let g = p.net_to_geodetic(e.pos_m);
            format!(
                "{},{},{}",
                fixed(g.lat_deg(), DEGREE_DECIMALS),
                fixed(g.lon_deg(), DEGREE_DECIMALS),
                fixed(g.height_m, METRE_DECIMALS)
            )
        }
        _ => ",,".to_string(),
    };
    let c = e.cov_xy_m2.map(|v| significant(v, COVARIANCE_DIGITS));
    let m = |v: f64| fixed(v, METRE_DECIMALS);
    writeln!(
        w,
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        quote(&e.vehicle),
        e.time.week,
        e.time.tow_s,
        utc_seconds_text(&e.time),
        m(e.pos_m[0]),
        m(e.pos_m[1]),
        m(e.pos_m[2]),
        geo,
        m(e.vel_mps[0]),
        m(e.vel_mps[1]),
        m(e.clock_bias_m),
        m(e.clock_drift_mps),
        c[0],
        c[1],
        c[2],
        c[3],
        quote(e.lane.as_deref().unwrap_or("")),
        e.diag.used_sats,
        fixed(e.diag.rejected_sats, REJECTED_DECIMALS),
        e.diag
            .effective_sample_size
            .map(|v| fixed(v, ESS_DECIMALS))
            .unwrap_or_default(),
        e.diag.reseeded,
        e.diag.uses_truth,
        prn_list(&e.diag.excluded_prns)
    )
}

/// The refusal of a non-finite estimate for the table `path` (a table with NaN in it would
/// score as garbage later).
pub(crate) fn check_estimate_finite(path: &Path, e: &VehicleEstimate) -> Result<(), OutputError> {
    let finite = e
        .pos_m
        .iter()
        .chain(e.vel_mps.iter())
        .chain(e.cov_xy_m2.iter())
        .chain([e.clock_bias_m, e.clock_drift_mps, e.diag.rejected_sats].iter())
        .all(|v| v.is_finite())
        && e.diag.effective_sample_size.is_none_or(f64::is_finite);
    if finite {
        return Ok(());
    }
    Err(OutputError::NonFinite {
        path: path.to_path_buf(),
        vehicle: e.vehicle.clone(),
        week: e.time.week,
        tow_s: e.time.tow_s,
        what: "an estimate value",
    })
}

/// The refusal of a non-finite common bias for the table `path`.
pub(crate) fn check_bias_finite(path: &Path, b: &CommonBiasEstimate) -> Result<(), OutputError> {
    if b.bias_m.is_finite() && b.sigma_m.is_finite() {
        return Ok(());
    }
    Err(OutputError::NonFinite {
        path: path.to_path_buf(),
        vehicle: "common bias".into(),
        week: b.time.week,
        tow_s: b.time.tow_s,
        what: "bias or sigma",
    })
}

/// Writes one row of `common_bias.csv`.
pub fn format_common_bias_row<W: Write>(w: &mut W, b: &CommonBiasEstimate) -> std::io::Result<()> {
    writeln!(
        w,
        "{},{},{},{},{}",
        b.time.week,
        b.time.tow_s,
        sat_column(b.sat),
        fixed(b.bias_m, METRE_DECIMALS),
        fixed(b.sigma_m, METRE_DECIMALS)
    )
}

/// Writes `estimates.csv` atomically. Non-finite values are refused (a table with NaN in it
/// would score as garbage later).
pub fn write_estimates_csv(
    path: &Path,
    estimates: &[VehicleEstimate],
    proj: Option<&NetProjection>,
) -> Result<(), OutputError> {
    for e in estimates {
        check_estimate_finite(path, e)?;
    }
    let io = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    super::ensure_parent(path)?;
    let mut f = AtomicFile::create(path).map_err(io)?;
    format_estimates_csv(&mut f, estimates, proj).map_err(io)?;
    f.commit().map_err(io)
}

/// Writes `common_bias.csv` atomically.
pub fn write_common_bias_csv(
    path: &Path,
    biases: &[CommonBiasEstimate],
) -> Result<(), OutputError> {
    for b in biases {
        check_bias_finite(path, b)?;
    }
    let io = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    super::ensure_parent(path)?;
    let mut f = AtomicFile::create(path).map_err(io)?;
    (|| -> std::io::Result<()> {
        writeln!(f, "{COMMON_BIAS_CSV_HEADER}")?;
        for b in biases {
            format_common_bias_row(&mut f, b)?;
        }
        Ok(())
    })()
    .map_err(io)?;
    f.commit().map_err(io)
}

/// Splits one CSV line into fields (double quotes, `""` inside quotes).
fn split_csv(line: &str) -> Result<Vec<String>, &'static str> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut chars = line.chars().peekable();
    let mut in_quotes = false;
    while let Some(c) = chars.next() {
        match (in_quotes, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            (true, '"') => in_quotes = false,
            (true, c) => cur.push(c),
            (false, '"') if cur.is_empty() => in_quotes = true,
            (false, ',') => out.push(std::mem::take(&mut cur)),
            (false, c) => cur.push(c),
        }
    }
    if in_quotes {
        return Err("unterminated quoted field");
    }
    out.push(cur);
    Ok(out)
}

/// A parsed table: column index by name, rows with their line numbers.
/// A CSV table read row by row: the header's columns by name, then one row at a time.
pub(crate) struct TableReader {
    path: std::path::PathBuf,
    lines: std::iter::Enumerate<std::io::Lines<Box<dyn std::io::BufRead>>>,
    columns: HashMap<String, usize>,
    width: usize,
}

impl TableReader {
    /// Opens `path` (`.gz` accepted) and checks that its header has the `required` columns.
    pub(crate) fn open(path: &Path, required: &str) -> Result<TableReader, OutputError> {
        let io = |source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        };
        let reader = crate::util::open_maybe_gz(path).map_err(io)?;
        let parse = |line: usize, column: &str, message: String| OutputError::Parse {
            path: path.to_path_buf(),
            line,
            column: column.to_string(),
            message,
        };
        let mut lines = reader.lines().enumerate();
        let header = match lines.next() {
            Some((_, l)) => l.map_err(io)?,
            None => {
                return Err(parse(
                    1,
                    "header",
                    format!("empty file, expected `{required}`"),
                ))
            }
        };
        let names = split_csv(header.trim_end_matches('\r'))
            .map_err(|m| parse(1, "header", m.to_string()))?;
        let columns: HashMap<String, usize> = names
            .iter()
            .enumerate()
            .map(|(i, n)| (n.clone(), i))
            .collect();
        for need in required.split(',') {
            if !columns.contains_key(need) {
                return Err(parse(
                    1,
                    need,
                    format!("missing column; expected header `{required}`"),
                ));
            }
        }
        Ok(TableReader {
            path: path.to_path_buf(),
            lines,
            columns,
            width: names.len(),
        })
    }

    /// The next row: (line number, fields); `None` at the end.
    fn next_row(&mut self) -> Result<Option<(usize, Vec<String>)>, OutputError> {
        let parse = |line: usize, message: String| OutputError::Parse {
            path: self.path.clone(),
            line,
            column: "row".to_string(),
            message,
        };
        for (i, l) in self.lines.by_ref() {
            let l = l.map_err(|source| OutputError::Io {
                path: self.path.clone(),
                source,
            })?;
            let l = l.trim_end_matches('\r');
            if l.is_empty() {
                continue;
            }
            let fields = split_csv(l).map_err(|m| parse(i + 1, m.to_string()))?;
            if fields.len() != self.width {
                return Err(parse(
                    i + 1,
                    format!("{} fields, expected {}", fields.len(), self.width),
                ));
            }
            return Ok(Some((i + 1, fields)));
        }
        Ok(None)
    }

    /// The next row, parsed by `f`.
    pub(crate) fn next_with<T>(
        &mut self,
        f: impl Fn(&Row) -> Result<T, OutputError>,
    ) -> Result<Option<(usize, T)>, OutputError> {
        let Some((line, fields)) = self.next_row()? else {
            return Ok(None);
        };
        let r = Row {
            path: &self.path,
            line,
            fields: &fields,
            columns: &self.columns,
        };
        Ok(Some((line, f(&r)?)))
    }
}

pub(crate) struct Row<'a> {
    path: &'a Path,
    line: usize,
    fields: &'a [String],
    columns: &'a HashMap<String, usize>,
}

impl Row<'_> {
    pub(crate) fn text(&self, name: &str) -> &str {
        &self.fields[self.columns[name]]
    }
    pub(crate) fn err(&self, name: &str, message: String) -> OutputError {
        OutputError::Parse {
            path: self.path.to_path_buf(),
            line: self.line,
            column: name.to_string(),
            message,
        }
    }
    pub(crate) fn num<T: std::str::FromStr>(
        &self,
        name: &str,
        what: &str,
    ) -> Result<T, OutputError> {
        let t = self.text(name);
        t.trim()
            .parse()
            .map_err(|_| self.err(name, format!("{t:?} is not {what}")))
    }
    pub(crate) fn f64(&self, name: &str) -> Result<f64, OutputError> {
        let v: f64 = self.num(name, "a number")?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(name, "value is not finite".into()))
        }
    }
    pub(crate) fn opt_f64(&self, name: &str) -> Result<Option<f64>, OutputError> {
        if self.text(name).trim().is_empty() {
            Ok(None)
        } else {
            self.f64(name).map(Some)
        }
    }
    fn bool(&self, name: &str) -> Result<bool, OutputError> {
        match self.text(name).trim() {
            "true" => Ok(true),
            "false" => Ok(false),
            t => Err(self.err(name, format!("{t:?} is not true or false"))),
        }
    }
}

const ESTIMATES_NEED: &str = "vehicle,gps_week,gps_tow_s,x_m,y_m,z_m,vel_east_mps,vel_north_mps,clock_bias_m,clock_drift_mps,cov_xx_m2,cov_xy_m2,cov_yx_m2,cov_yy_m2,lane,used_sats,rejected_sats,effective_sample_size,reseeded,uses_truth";

fn estimate_row(r: &Row) -> Result<VehicleEstimate, OutputError> {
    let lane = r.text("lane");
    Ok(VehicleEstimate {
        vehicle: r.text("vehicle").to_string(),
        time: GpsTime::new(r.num("gps_week", "an integer week")?, r.f64("gps_tow_s")?),
        pos_m: [r.f64("x_m")?, r.f64("y_m")?, r.f64("z_m")?],
        vel_mps: [r.f64("vel_east_mps")?, r.f64("vel_north_mps")?],
        clock_bias_m: r.f64("clock_bias_m")?,
        clock_drift_mps: r.f64("clock_drift_mps")?,
        cov_xy_m2: [
            r.f64("cov_xx_m2")?,
            r.f64("cov_xy_m2")?,
            r.f64("cov_yx_m2")?,
            r.f64("cov_yy_m2")?,
        ],
        lane: (!lane.is_empty()).then(|| lane.to_string()),
        diag: Diagnostics {
            used_sats: r.num("used_sats", "a count")?,
            rejected_sats: r.f64("rejected_sats")?,
            effective_sample_size: r.opt_f64("effective_sample_size")?,
            reseeded: r.bool("reseeded")?,
            uses_truth: r.bool("uses_truth")?,
            excluded_prns: match r.columns.contains_key("excluded") {
                false => Vec::new(),
                true => parse_prn_list(r.text("excluded")).ok_or_else(|| {
                    r.err(
                        "excluded",
                        format!(
                            "{:?} is not a list of satellites (G05 E12)",
                            r.text("excluded")
                        ),
                    )
                })?,
            },
        },
    })
}

fn common_bias_row(r: &Row) -> Result<CommonBiasEstimate, OutputError> {
    Ok(CommonBiasEstimate {
        time: GpsTime::new(r.num("gps_week", "an integer week")?, r.f64("gps_tow_s")?),
        sat: parse_sat_column(r.text("prn")).ok_or_else(|| {
            r.err(
                "prn",
                format!(
                    "{:?} is not a satellite (a GPS PRN 1-99, or a RINEX id such as E05)",
                    r.text("prn")
                ),
            )
        })?,
        bias_m: r.f64("bias_m")?,
        sigma_m: r.f64("sigma_m")?,
    })
}

/// Reads an `estimates.csv` (columns found by name; `.gz` accepted; `excluded` may be absent,
/// as in tables written before it existed).
pub fn read_estimates_csv(path: &Path) -> Result<Vec<VehicleEstimate>, OutputError> {
    let mut t = TableReader::open(path, ESTIMATES_NEED)?;
    let mut out = Vec::new();
    while let Some((_, e)) = t.next_with(estimate_row)? {
        out.push(e);
    }
    Ok(out)
}

/// Reads a `common_bias.csv` (`.gz` accepted).
pub fn read_common_bias_csv(path: &Path) -> Result<Vec<CommonBiasEstimate>, OutputError> {
    let mut t = TableReader::open(path, COMMON_BIAS_CSV_HEADER)?;
    let mut out = Vec::new();
    while let Some((_, b)) = t.next_with(common_bias_row)? {
        out.push(b);
    }
    Ok(out)
}

/// The rows of an `estimates.csv` or a `common_bias.csv` one at a time, in time order (as
/// `coopnav run` writes them; a row earlier than the one before is an error at its line):
/// what scoring reads, whatever the run's length.
pub struct TimeOrderedRows<T> {
    table: TableReader,
    parse: fn(&Row) -> Result<T, OutputError>,
    time_of: fn(&T) -> GpsTime,
    last: Option<(GpsTime, usize)>,
}

/// [`TimeOrderedRows`] of an `estimates.csv`.
pub fn estimates_csv_rows(path: &Path) -> Result<TimeOrderedRows<VehicleEstimate>, OutputError> {
    Ok(TimeOrderedRows {
        table: TableReader::open(path, ESTIMATES_NEED)?,
        parse: estimate_row,
        time_of: |e| e.time,
        last: None,
    })
}

/// [`TimeOrderedRows`] of a `common_bias.csv`.
pub fn common_bias_csv_rows(
    path: &Path,
) -> Result<TimeOrderedRows<CommonBiasEstimate>, OutputError> {
    Ok(TimeOrderedRows {
        table: TableReader::open(path, COMMON_BIAS_CSV_HEADER)?,
        parse: common_bias_row,
        time_of: |b| b.time,
        last: None,
    })
}

impl<T> Iterator for TimeOrderedRows<T> {
    type Item = Result<T, OutputError>;
    fn next(&mut self) -> Option<Self::Item> {
        let (line, item) = match self.table.next_with(self.parse) {
            Ok(Some(x)) => x,
            Ok(None) => return None,
            Err(e) => return Some(Err(e)),
        };
        let t = (self.time_of)(&item);
        if let Some((prev, prev_line)) = self.last {
            if t.diff_s(&prev) < 0.0 {
                return Some(Err(OutputError::Parse {
                    path: self.table.path.clone(),
                    line,
                    column: "gps_tow_s".into(),
                    message: format!(
                        "a row earlier than the one on line {prev_line} (rows must be in time \
                         order, as coopnav run writes them)"
                    ),
                }));
            }
        }
        self.last = Some((t, line));
        Some(Ok(item))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn est(k: usize) -> VehicleEstimate {
        VehicleEstimate {
            vehicle: "veh,0".into(),
            time: GpsTime::new(2312, 432_000.1 + 0.1 * k as f64),
            pos_m: [1.0 / 3.0 + k as f64, -2.5e-7, 261.25],
            vel_mps: [9.87654321, -0.1],
            clock_bias_m: 12345.678,
            clock_drift_mps: -0.003,
            cov_xy_m2: [0.4, 0.01, 0.01, 0.2],
            lane: if k % 2 == 0 {
                Some("E\"1_0".into())
            } else {
                None
            },
            diag: Diagnostics {
                used_sats: 6,
                rejected_sats: 0.75,
                effective_sample_size: (k % 2 == 0).then_some(123.5),
                reseeded: k == 1,
                uses_truth: false,
                excluded_prns: if k == 2 {
                    vec![SatId::gps(5), SatId::galileo(12)]
                } else {
                    Vec::new()
                },
            },
        }
    }

    #[test]
    fn values_are_written_to_their_resolution() {
        assert_eq!(fixed(260.0, 4), "260");
        assert_eq!(fixed(-401.4911676224826, 4), "-401.4912");
        assert_eq!(fixed(-0.00001, 4), "0");
        assert_eq!(fixed(42.29947239332231, 9), "42.299472393");
        assert_eq!(significant(1.123237812488884, 6), "1.12324");
        assert_eq!(significant(-0.009750447532215652, 6), "-0.00975045");
        assert_eq!(significant(2.5e-17, 6), "2.5e-17");
        assert_eq!(significant(123456789.25, 6), "123456789");
        assert_eq!(significant(0.0, 6), "0");
        for v in [1.5e-9, -3.25e-14, 7.0e20] {
            let back: f64 = significant(v, 6).parse().unwrap();
            assert_eq!(back, v);
        }
    }

    /// A table read back holds every value to its stated resolution.
    #[test]
    fn estimates_round_trip_to_their_resolution() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("estimates.csv");
        let v: Vec<_> = (0..5).map(est).collect();
        let proj = NetProjection::from_location(
            &crate::frames::NetLocation {
                proj_parameter: "!".into(),
                ..Default::default()
            },
            None,
        )
        .unwrap();
        write_estimates_csv(&path, &v, Some(&proj)).unwrap();
        let back = read_estimates_csv(&path).unwrap();
        assert_eq!(back, v.iter().map(as_written).collect::<Vec<_>>());
        assert_eq!(back.len(), v.len());
        let half_unit = 0.5e-4 + 1e-12;
        for (a, b) in back.iter().zip(&v) {
            assert_eq!((&a.vehicle, a.time, &a.lane), (&b.vehicle, b.time, &b.lane));
            for (x, y) in a
                .pos_m
                .iter()
                .chain(&a.vel_mps)
                .zip(b.pos_m.iter().chain(&b.vel_mps))
            {
                assert!((x - y).abs() <= half_unit, "{x} vs {y}");
            }
            assert!((a.clock_bias_m - b.clock_bias_m).abs() <= half_unit);
            assert!((a.clock_drift_mps - b.clock_drift_mps).abs() <= half_unit);
            for (x, y) in a.cov_xy_m2.iter().zip(&b.cov_xy_m2) {
                assert!((x - y).abs() <= 5e-6 * y.abs(), "{x} vs {y}");
            }
            assert_eq!(a.diag.used_sats, b.diag.used_sats);
            assert!((a.diag.rejected_sats - b.diag.rejected_sats).abs() <= 5e-4);
            assert_eq!(
                a.diag.effective_sample_size.is_some(),
                b.diag.effective_sample_size.is_some()
            );
            assert_eq!(
                (a.diag.reseeded, a.diag.uses_truth),
                (b.diag.reseeded, b.diag.uses_truth)
            );
        }
    }

    #[test]
    fn common_bias_round_trip_and_bad_value_names_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("common_bias.csv");
        // GPS G07 as the GPS-only tables wrote it, Galileo E07 beside it as its RINEX id.
        let v = vec![
            CommonBiasEstimate {
                time: GpsTime::new(2312, 10.0),
                sat: SatId::gps(7),
                bias_m: 1.25,
                sigma_m: 0.3,
            },
            CommonBiasEstimate {
                time: GpsTime::new(2312, 10.0),
                sat: SatId::galileo(7),
                bias_m: -2.5,
                sigma_m: 0.4,
            },
        ];
        write_common_bias_csv(&path, &v).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.contains("\n2312,10,7,1.25,0.3\n2312,10,E07,-2.5,0.4\n"),
            "{text}"
        );
        assert_eq!(read_common_bias_csv(&path).unwrap(), v);
        std::fs::write(
            &path,
            format!("{COMMON_BIAS_CSV_HEADER}\n2312,10,7,x,0.3\n"),
        )
        .unwrap();
        let e = read_common_bias_csv(&path).unwrap_err().to_string();
        assert!(e.contains(":2: column \"bias_m\""), "{e}");
    }
}
