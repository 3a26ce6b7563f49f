//! Estimate tables as CSV: one row per vehicle estimate (`estimates.csv`) and one row per
//! satellite common-bias estimate (`common_bias.csv`). Floating-point values are written in
//! Rust's shortest round-trip form, so reading a table back gives the same numbers bit for bit;
//! `coopnav score` reads these tables.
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
//! | `excluded` | satellites fault detection left out of the vehicle's single-receiver fix at this epoch (`G05 G12`; empty when none; see [`Diagnostics::excluded_prns`]) |
//!
//! `common_bias.csv` columns ([`COMMON_BIAS_CSV_HEADER`]): `gps_week`, `gps_tow_s`, `prn`,
//! `bias_m`, `sigma_m`.
use super::OutputError;
use crate::estimate::{CommonBiasEstimate, Diagnostics, VehicleEstimate};
use crate::frames::{GpsTime, NetProjection, GPS_LEAP_SECONDS_2017};
use crate::util::AtomicFile;
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::path::Path;

/// Header line of `estimates.csv`.
pub const ESTIMATES_CSV_HEADER: &str = "vehicle,gps_week,gps_tow_s,utc_unix_s,x_m,y_m,z_m,lat_deg,lon_deg,h_m,vel_east_mps,vel_north_mps,clock_bias_m,clock_drift_mps,cov_xx_m2,cov_xy_m2,cov_yx_m2,cov_yy_m2,lane,used_sats,rejected_sats,effective_sample_size,reseeded,uses_truth,excluded";

/// Header line of `common_bias.csv`.
pub const COMMON_BIAS_CSV_HEADER: &str = "gps_week,gps_tow_s,prn,bias_m,sigma_m";

fn quote(field: &str) -> String {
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

/// PRNs as `G05 G12` (the `excluded` column, as `coopnav spp` writes it).
pub fn prn_list(prns: &[u8]) -> String {
    prns.iter()
        .map(|p| format!("G{p:02}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The PRNs of a [`prn_list`]; `None` for anything else.
fn parse_prn_list(text: &str) -> Option<Vec<u8>> {
    text.split_whitespace()
        .map(|t| t.strip_prefix('G')?.parse().ok().filter(|&p| p > 0))
        .collect()
}

/// Writes estimates as CSV (header first) to any writer.
pub fn format_estimates_csv<W: Write>(
    w: &mut W,
    estimates: &[VehicleEstimate],
    proj: Option<&NetProjection>,
) -> std::io::Result<()> {
    writeln!(w, "{ESTIMATES_CSV_HEADER}")?;
    for e in estimates {
        let geo = match proj {
            Some(p) if e.pos_m.iter().all(|v| v.is_finite()) => {
                let g = p.net_to_geodetic(e.pos_m);
                format!("{},{},{}", g.lat_deg(), g.lon_deg(), g.height_m)
            }
            _ => ",,".to_string(),
        };
        let c = e.cov_xy_m2;
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            quote(&e.vehicle),
            e.time.week,
            e.time.tow_s,
            utc_seconds_text(&e.time),
            e.pos_m[0],
            e.pos_m[1],
            e.pos_m[2],
            geo,
            e.vel_mps[0],
            e.vel_mps[1],
            e.clock_bias_m,
            e.clock_drift_mps,
            c[0],
            c[1],
            c[2],
            c[3],
            quote(e.lane.as_deref().unwrap_or("")),
            e.diag.used_sats,
            e.diag.rejected_sats,
            e.diag
                .effective_sample_size
                .map(|v| v.to_string())
                .unwrap_or_default(),
            e.diag.reseeded,
            e.diag.uses_truth,
            prn_list(&e.diag.excluded_prns)
        )?;
    }
    Ok(())
}

/// Writes `estimates.csv` atomically. Non-finite values are refused (a table with NaN in it
/// would score as garbage later).
pub fn write_estimates_csv(
    path: &Path,
    estimates: &[VehicleEstimate],
    proj: Option<&NetProjection>,
) -> Result<(), OutputError> {
    for e in estimates {
        let finite = e
            .pos_m
            .iter()
            .chain(e.vel_mps.iter())
            .chain(e.cov_xy_m2.iter())
            .chain([e.clock_bias_m, e.clock_drift_mps, e.diag.rejected_sats].iter())
            .all(|v| v.is_finite())
            && e.diag.effective_sample_size.is_none_or(f64::is_finite);
        if !finite {
            return Err(OutputError::NonFinite {
                path: path.to_path_buf(),
                vehicle: e.vehicle.clone(),
                week: e.time.week,
                tow_s: e.time.tow_s,
                what: "an estimate value",
            });
        }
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
    if let Some(b) = biases
        .iter()
        .find(|b| !(b.bias_m.is_finite() && b.sigma_m.is_finite()))
    {
        return Err(OutputError::NonFinite {
            path: path.to_path_buf(),
            vehicle: "common bias".into(),
            week: b.time.week,
            tow_s: b.time.tow_s,
            what: "bias or sigma",
        });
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
            writeln!(
                f,
                "{},{},{},{},{}",
                b.time.week, b.time.tow_s, b.prn, b.bias_m, b.sigma_m
            )?;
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
struct Table {
    columns: HashMap<String, usize>,
    rows: Vec<(usize, Vec<String>)>,
}

fn read_table(path: &Path, required: &str) -> Result<Table, OutputError> {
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
    let names =
        split_csv(header.trim_end_matches('\r')).map_err(|m| parse(1, "header", m.to_string()))?;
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
    let mut rows = Vec::new();
    for (i, l) in lines {
        let l = l.map_err(io)?;
        let l = l.trim_end_matches('\r');
        if l.is_empty() {
            continue;
        }
        let fields = split_csv(l).map_err(|m| parse(i + 1, "row", m.to_string()))?;
        if fields.len() != names.len() {
            return Err(parse(
                i + 1,
                "row",
                format!("{} fields, expected {}", fields.len(), names.len()),
            ));
        }
        rows.push((i + 1, fields));
    }
    Ok(Table { columns, rows })
}

struct Row<'a> {
    path: &'a Path,
    line: usize,
    fields: &'a [String],
    columns: &'a HashMap<String, usize>,
}

impl Row<'_> {
    fn text(&self, name: &str) -> &str {
        &self.fields[self.columns[name]]
    }
    fn err(&self, name: &str, message: String) -> OutputError {
        OutputError::Parse {
            path: self.path.to_path_buf(),
            line: self.line,
            column: name.to_string(),
            message,
        }
    }
    fn num<T: std::str::FromStr>(&self, name: &str, what: &str) -> Result<T, OutputError> {
        let t = self.text(name);
        t.trim()
            .parse()
            .map_err(|_| self.err(name, format!("{t:?} is not {what}")))
    }
    fn f64(&self, name: &str) -> Result<f64, OutputError> {
        let v: f64 = self.num(name, "a number")?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(name, "value is not finite".into()))
        }
    }
    fn opt_f64(&self, name: &str) -> Result<Option<f64>, OutputError> {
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

/// Reads an `estimates.csv` (columns found by name; `.gz` accepted; `excluded` may be absent,
/// as in tables written before it existed).
pub fn read_estimates_csv(path: &Path) -> Result<Vec<VehicleEstimate>, OutputError> {
    const NEED: &str = "vehicle,gps_week,gps_tow_s,x_m,y_m,z_m,vel_east_mps,vel_north_mps,clock_bias_m,clock_drift_mps,cov_xx_m2,cov_xy_m2,cov_yx_m2,cov_yy_m2,lane,used_sats,rejected_sats,effective_sample_size,reseeded,uses_truth";
    let table = read_table(path, NEED)?;
    let mut out = Vec::with_capacity(table.rows.len());
    for (line, fields) in &table.rows {
        let r = Row {
            path,
            line: *line,
            fields,
            columns: &table.columns,
        };
        let lane = r.text("lane");
        out.push(VehicleEstimate {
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
                excluded_prns: match table.columns.contains_key("excluded") {
                    false => Vec::new(),
                    true => parse_prn_list(r.text("excluded")).ok_or_else(|| {
                        r.err(
                            "excluded",
                            format!(
                                "{:?} is not a list of GPS satellites (G05 G12)",
                                r.text("excluded")
                            ),
                        )
                    })?,
                },
            },
        });
    }
    Ok(out)
}

/// Reads a `common_bias.csv` (`.gz` accepted).
pub fn read_common_bias_csv(path: &Path) -> Result<Vec<CommonBiasEstimate>, OutputError> {
    let table = read_table(path, COMMON_BIAS_CSV_HEADER)?;
    let mut out = Vec::with_capacity(table.rows.len());
    for (line, fields) in &table.rows {
        let r = Row {
            path,
            line: *line,
            fields,
            columns: &table.columns,
        };
        out.push(CommonBiasEstimate {
            time: GpsTime::new(r.num("gps_week", "an integer week")?, r.f64("gps_tow_s")?),
            prn: r.num("prn", "a PRN (1-255)")?,
            bias_m: r.f64("bias_m")?,
            sigma_m: r.f64("sigma_m")?,
        });
    }
    Ok(out)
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
                excluded_prns: if k == 2 { vec![5, 12] } else { Vec::new() },
            },
        }
    }

    #[test]
    fn estimates_round_trip_exactly() {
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
        assert_eq!(read_estimates_csv(&path).unwrap(), v);
    }

    #[test]
    fn common_bias_round_trip_and_bad_value_names_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("common_bias.csv");
        let v = vec![CommonBiasEstimate {
            time: GpsTime::new(2312, 10.0),
            prn: 7,
            bias_m: 1.25,
            sigma_m: 0.3,
        }];
        write_common_bias_csv(&path, &v).unwrap();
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
