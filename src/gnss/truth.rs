//! Ground truth of an emulated run: what the emulator knows and the estimators never read.
//!
//! # Files
//! A run directory's `truth/` folder holds three CSV files (four with Galileo) (comma-separated, one header line,
//! fields quoted only when they contain a comma or a quote; times in the GPS time scale):
//!
//! - `vehicles.csv`: `vehicle, gps_week, gps_tow_s, x_m, y_m, z_m, lat_deg, lon_deg, height_m,
//!   vx_mps, vy_mps, lane, clock_bias_m, clock_drift_mps` — one row per vehicle and epoch,
//!   grouped by vehicle, in time order. x, y are SUMO net coordinates of the antenna (the
//!   vehicle centre, see the emulator's `AntennaConfig`), z_m = height_m the ellipsoidal
//!   height; vx, vy east/north velocity; lane the SUMO lane id (empty when none); the
//!   receiver clock bias and drift in metres and metres per second.
//! - `common_bias.csv`: `gps_week, gps_tow_s, prn, common_m` — the true common error per
//!   satellite and epoch at the group's centre (what remains after the broadcast satellite
//!   clock, Klobuchar and Saastamoinen corrections; see the emulator's module doc).
//! - `multipath.csv`: `vehicle, gps_week, gps_tow_s, prn, multipath_m` — every pseudo-range
//!   with non-zero multipath. A run with NLOS signals (the emulator's urban canyons) adds two
//!   columns, `los, nlos_delay_m`: `los` is 1 for a direct signal and 0 for a reflected one
//!   (NLOS), whose pseudo-range carries the extra path `nlos_delay_m` (0 when `los` is 1) on
//!   top of `multipath_m`; every NLOS pseudo-range has a row, so a pseudo-range without one
//!   is a direct signal without multipath. Blocked signals have no pseudo-range.
//!
//! - `receivers.csv` (only in runs with Galileo): `vehicle, galileo_isb_m` — one row per
//!   vehicle with truth samples, in the order of `vehicles.csv`: the receiver's inter-system
//!   bias (m), the constant the emulator adds to each of its Galileo pseudo-ranges (Galileo's
//!   receiver clock minus GPS's; drawn per vehicle with the spread
//!   `receiver_clock.galileo_isb_sigma_m`). GPS-only runs have no such file.
//!
//! A run with GPS satellites only names them by PRN (`prn`, e.g. `7`); a run with Galileo
//! satellites names every satellite with its system instead, in a `sat` column (`G07`,
//! `E11`). The reader takes either.
//!
//! Numbers are written with fixed decimals (positions 0.1 mm, angles 1e-9 deg, times 0.1 us),
//! so equal truth gives equal bytes.
use crate::frames::GpsTime;
use crate::gnss::{SatId, System};
use crate::util::AtomicFile;
use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

/// File names inside a truth directory.
pub const VEHICLES_CSV: &str = "vehicles.csv";
/// See [`VEHICLES_CSV`].
pub const COMMON_BIAS_CSV: &str = "common_bias.csv";
/// See [`VEHICLES_CSV`].
pub const MULTIPATH_CSV: &str = "multipath.csv";
/// See [`VEHICLES_CSV`] (written only for runs with Galileo).
pub const RECEIVERS_CSV: &str = "receivers.csv";

const RECEIVERS_HEADER: &[&str] = &["vehicle", "galileo_isb_m"];

const VEHICLES_HEADER: &[&str] = &[
    "vehicle",
    "gps_week",
    "gps_tow_s",
    "x_m",
    "y_m",
    "z_m",
    "lat_deg",
    "lon_deg",
    "height_m",
    "vx_mps",
    "vy_mps",
    "lane",
    "clock_bias_m",
    "clock_drift_mps",
];
const COMMON_HEADER: &[&str] = &["gps_week", "gps_tow_s", "prn", "common_m"];
const MULTIPATH_HEADER: &[&str] = &["vehicle", "gps_week", "gps_tow_s", "prn", "multipath_m"];
const COMMON_HEADER_SAT: &[&str] = &["gps_week", "gps_tow_s", "sat", "common_m"];
const MULTIPATH_HEADER_SAT: &[&str] = &["vehicle", "gps_week", "gps_tow_s", "sat", "multipath_m"];
const MULTIPATH_HEADER_LOS: &[&str] = &[
    "vehicle",
    "gps_week",
    "gps_tow_s",
    "prn",
    "multipath_m",
    "los",
    "nlos_delay_m",
];
const MULTIPATH_HEADER_SAT_LOS: &[&str] = &[
    "vehicle",
    "gps_week",
    "gps_tow_s",
    "sat",
    "multipath_m",
    "los",
    "nlos_delay_m",
];

/// Every header `multipath.csv` may have (GPS-only or with `sat`, with or without the NLOS
/// columns).
const MULTIPATH_HEADERS: &[&[&str]] = &[
    MULTIPATH_HEADER,
    MULTIPATH_HEADER_SAT,
    MULTIPATH_HEADER_LOS,
    MULTIPATH_HEADER_SAT_LOS,
];

/// Errors reading or writing truth files.
#[derive(Debug, thiserror::Error)]
pub enum TruthError {
    /// The file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The header line is not the documented one.
    #[error("{}:1: expected the header {expected:?}, found {found:?}", path.display())]
    Header {
        /// The file.
        path: PathBuf,
        /// The documented header.
        expected: String,
        /// What the file has.
        found: String,
    },
    /// A field could not be parsed.
    #[error("{}:{line}: column {column} ({name}): {message}", path.display())]
    Field {
        /// The file.
        path: PathBuf,
        /// Line number (1-based).
        line: usize,
        /// Column number (1-based).
        column: usize,
        /// Column name.
        name: &'static str,
        /// What was expected.
        message: String,
    },
    /// A row has the wrong number of fields.
    #[error("{}:{line}: expected {expected} fields, found {found}", path.display())]
    FieldCount {
        /// The file.
        path: PathBuf,
        /// Line number (1-based).
        line: usize,
        /// Expected count.
        expected: usize,
        /// Found count.
        found: usize,
    },
}

/// A vehicle's true state at one epoch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthSample {
    /// Vehicle id.
    pub vehicle: String,
    /// Epoch (GPS).
    pub time: GpsTime,
    /// Antenna position in net coordinates x, y and height z (m).
    pub pos_m: [f64; 3],
    /// Geodetic latitude (deg), longitude (deg), ellipsoidal height (m).
    pub lat_lon_h: [f64; 3],
    /// True horizontal velocity east, north (m/s).
    pub vel_mps: [f64; 2],
    /// Lane the vehicle is on (from SUMO), if any.
    pub lane: Option<String>,
    /// True receiver clock bias (m).
    pub clock_bias_m: f64,
    /// True receiver clock drift (m/s).
    pub clock_drift_mps: f64,
}

/// The true common error of one satellite at one epoch: everything the receivers share
/// (satellite clock/orbit residual, ionosphere and troposphere not removed by the broadcast
/// models), as seen from the group's centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruthCommonBias {
    /// Epoch.
    pub time: GpsTime,
    /// Satellite.
    pub sat: SatId,
    /// Common error (m).
    pub common_m: f64,
}

/// One pseudo-range that carries multipath.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthMultipath {
    /// Epoch.
    pub time: GpsTime,
    /// Vehicle id.
    pub vehicle: String,
    /// Satellite.
    pub sat: SatId,
    /// Multipath error (m).
    pub multipath_m: f64,
    /// The extra path of a reflected (NLOS) signal (m), on top of `multipath_m`; `None` for a
    /// direct signal (or a run without buildings).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nlos_delay_m: Option<f64>,
}

/// One receiver's constants ([`RECEIVERS_CSV`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthReceiver {
    /// Vehicle id.
    pub vehicle: String,
    /// Its inter-system bias (m): added to each of its Galileo pseudo-ranges.
    pub galileo_isb_m: f64,
}

/// All truth of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Truth {
    /// Vehicle states, grouped by vehicle, each in time order.
    pub samples: Vec<TruthSample>,
    /// Common errors per satellite and epoch.
    pub common_bias: Vec<TruthCommonBias>,
    /// Multipath-affected pseudo-ranges (and, with buildings, every NLOS one).
    pub multipath: Vec<TruthMultipath>,
    /// Each receiver's inter-system bias, in the vehicles' order (runs with Galileo; empty
    /// for GPS-only runs, which have no [`RECEIVERS_CSV`]).
    #[serde(default)]
    pub receivers: Vec<TruthReceiver>,
}

impl Truth {
    /// Whether some pseudo-range is NLOS (then `multipath.csv` has the `los` columns).
    pub fn has_nlos(&self) -> bool {
        self.multipath.iter().any(|m| m.nlos_delay_m.is_some())
    }
}

fn csv_field(out: &mut String, s: &str) {
    if s.contains([',', '"', '\n', '\r']) {
        out.push('"');
        out.push_str(&s.replace('"', "\"\""));
        out.push('"');
    } else {
        out.push_str(s);
    }
}

/// Splits one CSV line (RFC 4180 quoting, no embedded newlines).
fn split_csv(line: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    let mut at_start = true;
    while let Some(c) = chars.next() {
        if quoted {
            if c == '"' {
                if chars.peek() == Some(&'"') {
                    cur.push('"');
                    chars.next();
                } else {
                    quoted = false;
                    if !matches!(chars.peek(), None | Some(',')) {
                        return Err("text after a closing quote".into());
                    }
                }
            } else {
                cur.push(c);
            }
        } else if c == '"' && at_start {
            quoted = true;
            at_start = false;
        } else if c == ',' {
            out.push(std::mem::take(&mut cur));
            at_start = true;
        } else {
            cur.push(c);
            at_start = false;
        }
    }
    if quoted {
        return Err("unterminated quote".into());
    }
    out.push(cur);
    Ok(out)
}

fn tow(t: &GpsTime) -> String {
    format!("{:.7}", t.tow_s)
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> TruthError + '_ {
    move |source| TruthError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn write_file(path: &Path, header: &[&str], body: &str) -> Result<(), TruthError> {
    let mut f = AtomicFile::create(path).map_err(io_err(path))?;
    f.write_all(header.join(",").as_bytes())
        .and_then(|_| f.write_all(b"\n"))
        .and_then(|_| f.write_all(body.as_bytes()))
        .map_err(io_err(path))?;
    f.commit().map_err(io_err(path))
}

/// Writes `truth` as the CSV files of [`VEHICLES_CSV`] into `dir` (created if missing), each
/// atomically ([`RECEIVERS_CSV`] only when `truth.receivers` is not empty).
pub fn write_truth(dir: &Path, truth: &Truth) -> Result<(), TruthError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    let mut b = String::new();
    for s in &truth.samples {
        push_sample_row(&mut b, s);
    }
    write_file(&dir.join(VEHICLES_CSV), VEHICLES_HEADER, &b)?;
    let format = TruthFormat::of(
        (truth.common_bias.iter().map(|c| c.sat)).chain(truth.multipath.iter().map(|m| m.sat)),
        truth.has_nlos(),
    );
    let mut b = String::new();
    for c in &truth.common_bias {
        format.push_common_row(&mut b, c);
    }
    write_file(&dir.join(COMMON_BIAS_CSV), format.common_header(), &b)?;
    let mut b = String::new();
    for m in &truth.multipath {
        format.push_multipath_row(&mut b, m);
    }
    write_file(&dir.join(MULTIPATH_CSV), format.multipath_header(), &b)?;
    if truth.receivers.is_empty() {
        return Ok(());
    }
    let mut b = String::new();
    for r in &truth.receivers {
        push_receiver_row(&mut b, r);
    }
    write_file(&dir.join(RECEIVERS_CSV), RECEIVERS_HEADER, &b)
}

/// The header line of [`RECEIVERS_CSV`] (without its newline).
pub fn receivers_header() -> String {
    RECEIVERS_HEADER.join(",")
}

/// Appends the [`RECEIVERS_CSV`] row of `r` (with its newline) to `b`.
pub fn push_receiver_row(b: &mut String, r: &TruthReceiver) {
    csv_field(b, &r.vehicle);
    b.push_str(&format!(",{:.4}\n", r.galileo_isb_m));
}

/// The header line of [`VEHICLES_CSV`] (without its newline).
pub fn vehicles_header() -> String {
    VEHICLES_HEADER.join(",")
}

/// Appends the [`VEHICLES_CSV`] row of `s` (with its newline) to `b`.
pub fn push_sample_row(b: &mut String, s: &TruthSample) {
    csv_field(b, &s.vehicle);
    b.push_str(&format!(
        ",{},{},{:.4},{:.4},{:.4},{:.9},{:.9},{:.4},{:.4},{:.4},",
        s.time.week,
        tow(&s.time),
        s.pos_m[0],
        s.pos_m[1],
        s.pos_m[2],
        s.lat_lon_h[0],
        s.lat_lon_h[1],
        s.lat_lon_h[2],
        s.vel_mps[0],
        s.vel_mps[1],
    ));
    if let Some(l) = &s.lane {
        csv_field(b, l);
    }
    b.push_str(&format!(
        ",{:.4},{:.6}\n",
        s.clock_bias_m, s.clock_drift_mps
    ));
}

/// How [`COMMON_BIAS_CSV`] and [`MULTIPATH_CSV`] are written, which depends on the whole
/// truth: GPS-only truth names satellites by PRN (as before Galileo), other truth as `G07` /
/// `E11`; the NLOS columns are there when some signal was received by reflection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TruthFormat {
    gps_only: bool,
    los: bool,
}

impl TruthFormat {
    /// The format of a truth whose common-bias and multipath rows have the satellites `sats`
    /// and, if `nlos`, a reflected signal.
    pub fn of(mut sats: impl Iterator<Item = SatId>, nlos: bool) -> Self {
        TruthFormat {
            gps_only: sats.all(|s| s.system == System::Gps),
            los: nlos,
        }
    }

    /// The format of a truth that is GPS only (`gps_only`) and has a reflected signal
    /// (`nlos`) or not.
    pub fn from_flags(gps_only: bool, nlos: bool) -> Self {
        TruthFormat {
            gps_only,
            los: nlos,
        }
    }

    fn sat(&self, s: SatId) -> String {
        if self.gps_only {
            s.prn.to_string()
        } else {
            s.to_string()
        }
    }

    /// The header of [`COMMON_BIAS_CSV`].
    pub fn common_header(&self) -> &'static [&'static str] {
        if self.gps_only {
            COMMON_HEADER
        } else {
            COMMON_HEADER_SAT
        }
    }

    /// The header of [`MULTIPATH_CSV`].
    pub fn multipath_header(&self) -> &'static [&'static str] {
        match (self.gps_only, self.los) {
            (true, false) => MULTIPATH_HEADER,
            (false, false) => MULTIPATH_HEADER_SAT,
            (true, true) => MULTIPATH_HEADER_LOS,
            (false, true) => MULTIPATH_HEADER_SAT_LOS,
        }
    }

    /// Appends the [`COMMON_BIAS_CSV`] row of `c` to `b`.
    pub fn push_common_row(&self, b: &mut String, c: &TruthCommonBias) {
        b.push_str(&format!(
            "{},{},{},{:.4}\n",
            c.time.week,
            tow(&c.time),
            self.sat(c.sat),
            c.common_m
        ));
    }

    /// Appends the [`MULTIPATH_CSV`] row of `m` to `b`.
    pub fn push_multipath_row(&self, b: &mut String, m: &TruthMultipath) {
        csv_field(b, &m.vehicle);
        b.push_str(&format!(
            ",{},{},{},{:.4}",
            m.time.week,
            tow(&m.time),
            self.sat(m.sat),
            m.multipath_m
        ));
        if self.los {
            match m.nlos_delay_m {
                None => b.push_str(",1,0.0000"),
                Some(d) => b.push_str(&format!(",0,{d:.4}")),
            }
        }
        b.push('\n');
    }
}

/// One data row being parsed: the file, line and fields, with typed accessors.
struct Row<'a> {
    path: &'a Path,
    line: usize,
    fields: Vec<String>,
    names: &'static [&'static str],
}

impl Row<'_> {
    fn err(&self, col: usize, message: String) -> TruthError {
        TruthError::Field {
            path: self.path.to_path_buf(),
            line: self.line,
            column: col + 1,
            name: self.names[col],
            message,
        }
    }
    fn str(&self, col: usize) -> &str {
        &self.fields[col]
    }
    fn f64(&self, col: usize) -> Result<f64, TruthError> {
        let s = self.fields[col].trim();
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.err(col, format!("expected a finite number, found {s:?}"))),
        }
    }
    fn int<T: std::str::FromStr>(&self, col: usize, what: &str) -> Result<T, TruthError> {
        let s = self.fields[col].trim();
        s.parse::<T>()
            .map_err(|_| self.err(col, format!("expected {what}, found {s:?}")))
    }
    /// A satellite: a GPS PRN in a `prn` column, `G07` / `E11` in a `sat` column.
    fn sat(&self, col: usize) -> Result<SatId, TruthError> {
        if self.names[col] == "prn" {
            let prn: u8 = self.int(col, "a PRN (1-99)")?;
            return Ok(SatId::gps(prn));
        }
        let s = self.fields[col].trim();
        SatId::parse(s).ok_or_else(|| {
            self.err(
                col,
                format!("expected a satellite (G or E and 1-99, e.g. G07), found {s:?}"),
            )
        })
    }
    fn time(&self, wcol: usize) -> Result<GpsTime, TruthError> {
        let week: i32 = self.int(wcol, "a GPS week number")?;
        let tow = self.f64(wcol + 1)?;
        if !(0.0..604_800.0).contains(&tow) {
            return Err(self.err(
                wcol + 1,
                format!("seconds of week {tow} outside [0, 604800)"),
            ));
        }
        Ok(GpsTime { week, tow_s: tow })
    }
}

/// A truth CSV file read row by row, with the byte offset of every row (for [`TruthIndex`]).
struct RowReader {
    path: PathBuf,
    reader: std::io::BufReader<std::fs::File>,
    names: &'static [&'static str],
    /// Line number of the next row (1-based).
    line: usize,
    /// Byte offset of the next row.
    offset: u64,
    buf: String,
}

impl RowReader {
    /// Opens `path` and checks its header: `names`, or `alt` when given (the `sat` variant of
    /// a satellite file).
    fn open(
        path: &Path,
        names: &'static [&'static str],
        alt: Option<&'static [&'static str]>,
    ) -> Result<RowReader, TruthError> {
        let mut headers = vec![names];
        headers.extend(alt);
        Self::open_any(path, &headers)
    }

    /// Opens `path` and checks that its header is one of `headers` (the first is the one
    /// named in the error for another header).
    fn open_any(path: &Path, headers: &[&'static [&'static str]]) -> Result<RowReader, TruthError> {
        let file = std::fs::File::open(path).map_err(io_err(path))?;
        let mut r = RowReader {
            path: path.to_path_buf(),
            reader: std::io::BufReader::new(file),
            names: headers[0],
            line: 1,
            offset: 0,
            buf: String::new(),
        };
        let header = r.read_line()?.unwrap_or_default();
        let Some(names) = headers.iter().copied().find(|h| h.join(",") == header) else {
            let mut expected = headers[0].join(",");
            if headers.len() > 1 {
                let others: Vec<String> = headers[1..].iter().map(|h| h.join(",")).collect();
                expected = format!("{expected} (or {})", others.join(" or "));
            }
            return Err(TruthError::Header {
                path: path.to_path_buf(),
                expected,
                found: header,
            });
        };
        r.names = names;
        Ok(r)
    }

    /// Opens `path` at the row at byte `offset`, line `line`, of a file whose header was
    /// checked as `names`.
    fn open_at(
        path: &Path,
        names: &'static [&'static str],
        offset: u64,
        line: usize,
    ) -> Result<RowReader, TruthError> {
        use std::io::Seek;
        let mut file = std::fs::File::open(path).map_err(io_err(path))?;
        file.seek(std::io::SeekFrom::Start(offset))
            .map_err(io_err(path))?;
        Ok(RowReader {
            path: path.to_path_buf(),
            reader: std::io::BufReader::new(file),
            names,
            line,
            offset,
            buf: String::new(),
        })
    }

    /// The next line without its line end, `None` at the end of the file.
    fn read_line(&mut self) -> Result<Option<String>, TruthError> {
        self.buf.clear();
        let n = self
            .reader
            .read_line(&mut self.buf)
            .map_err(io_err(&self.path))?;
        if n == 0 {
            return Ok(None);
        }
        self.offset += n as u64;
        self.line += 1;
        let l = self.buf.trim_end_matches('\n').trim_end_matches('\r');
        Ok(Some(l.to_string()))
    }

    /// The next data row (empty lines skipped) and its byte offset, `None` at the end.
    fn next_row(&mut self) -> Result<Option<(Row<'_>, u64)>, TruthError> {
        loop {
            let start = self.offset;
            let Some(l) = self.read_line()? else {
                return Ok(None);
            };
            let line = self.line - 1;
            if l.is_empty() {
                continue;
            }
            let fields = split_csv(&l).map_err(|message| TruthError::Field {
                path: self.path.clone(),
                line,
                column: 1,
                name: self.names[0],
                message,
            })?;
            if fields.len() != self.names.len() {
                return Err(TruthError::FieldCount {
                    path: self.path.clone(),
                    line,
                    expected: self.names.len(),
                    found: fields.len(),
                });
            }
            let row = Row {
                path: &self.path,
                line,
                fields,
                names: self.names,
            };
            return Ok(Some((row, start)));
        }
    }
}

/// Reads the rows of a CSV file whose header is `names`, or `alt` when given (the `sat`
/// variant of a satellite file).
fn read_rows(
    path: &Path,
    names: &'static [&'static str],
    alt: Option<&'static [&'static str]>,
    f: impl FnMut(&Row) -> Result<(), TruthError>,
) -> Result<(), TruthError> {
    let mut headers = vec![names];
    headers.extend(alt);
    read_rows_any(path, &headers, f)
}

/// Reads the rows of a CSV file whose header is one of `headers` (the first is the one named
/// in the error for another header).
fn read_rows_any(
    path: &Path,
    headers: &[&'static [&'static str]],
    mut f: impl FnMut(&Row) -> Result<(), TruthError>,
) -> Result<(), TruthError> {
    let mut r = RowReader::open_any(path, headers)?;
    while let Some((row, _)) = r.next_row()? {
        f(&row)?;
    }
    Ok(())
}

fn vehicle_sample(r: &Row) -> Result<TruthSample, TruthError> {
    let lane = r.str(11);
    Ok(TruthSample {
        vehicle: r.str(0).to_string(),
        time: r.time(1)?,
        pos_m: [r.f64(3)?, r.f64(4)?, r.f64(5)?],
        lat_lon_h: [r.f64(6)?, r.f64(7)?, r.f64(8)?],
        vel_mps: [r.f64(9)?, r.f64(10)?],
        lane: (!lane.is_empty()).then(|| lane.to_string()),
        clock_bias_m: r.f64(12)?,
        clock_drift_mps: r.f64(13)?,
    })
}

fn common_bias_row(r: &Row) -> Result<TruthCommonBias, TruthError> {
    Ok(TruthCommonBias {
        time: r.time(0)?,
        sat: r.sat(2)?,
        common_m: r.f64(3)?,
    })
}

/// The truth directory of `dir`: `dir/truth` when it holds the files, else `dir` itself.
fn truth_dir(dir: &Path) -> PathBuf {
    if dir.join("truth").join(VEHICLES_CSV).is_file() {
        dir.join("truth")
    } else {
        dir.to_path_buf()
    }
}

/// Where each vehicle's rows are in a truth directory's `vehicles.csv`, so that one vehicle's
/// samples can be read in time order ([`TruthIndex::samples_of`]) without holding the file:
/// what a run over a long trace needs, whose truth does not fit in memory. Holds a few numbers
/// per vehicle.
#[derive(Debug, Clone)]
pub struct TruthIndex {
    dir: PathBuf,
    /// Per vehicle: its blocks of consecutive rows, (byte offset, line number), and the time
    /// of its latest sample.
    vehicles: std::collections::BTreeMap<String, (Vec<(u64, usize)>, GpsTime)>,
}

impl TruthIndex {
    /// Reads `vehicles.csv` of `dir` (the truth directory or a run directory containing
    /// `truth/`) once, checking every row, and calls `f` with every sample in file order.
    pub fn build(dir: &Path, mut f: impl FnMut(&TruthSample)) -> Result<TruthIndex, TruthError> {
        let dir = truth_dir(dir);
        let mut vehicles: std::collections::BTreeMap<String, (Vec<(u64, usize)>, GpsTime)> =
            Default::default();
        let mut r = RowReader::open(&dir.join(VEHICLES_CSV), VEHICLES_HEADER, None)?;
        let mut last: Option<String> = None;
        while let Some((row, offset)) = r.next_row()? {
            let s = vehicle_sample(&row)?;
            let new_block = last.as_deref() != Some(s.vehicle.as_str());
            match vehicles.get_mut(&s.vehicle) {
                Some((blocks, latest)) => {
                    if new_block {
                        blocks.push((offset, row.line));
                    }
                    if s.time.diff_s(latest) > 0.0 {
                        *latest = s.time;
                    }
                }
                None => {
                    vehicles.insert(s.vehicle.clone(), (vec![(offset, row.line)], s.time));
                }
            }
            if new_block {
                last = Some(s.vehicle.clone());
            }
            f(&s);
        }
        Ok(TruthIndex { dir, vehicles })
    }

    /// The truth directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The vehicles with samples, sorted.
    pub fn vehicles(&self) -> impl Iterator<Item = &str> {
        self.vehicles.keys().map(String::as_str)
    }

    /// One vehicle's samples in file order (time order, as [`write_truth`] writes them; a
    /// sample earlier than the one before is an error at its line); none for an unknown
    /// vehicle.
    pub fn samples_of(&self, vehicle: &str) -> VehicleTruth {
        VehicleTruth {
            path: self.dir.join(VEHICLES_CSV),
            vehicle: vehicle.to_string(),
            blocks: (self.vehicles.get(vehicle))
                .map(|(b, _)| b.iter().copied().collect())
                .unwrap_or_default(),
            reader: None,
            last: None,
        }
    }

    /// The time of the latest sample of `vehicle` (`None`: no sample).
    pub fn last_time(&self, vehicle: &str) -> Option<GpsTime> {
        self.vehicles.get(vehicle).map(|(_, t)| *t)
    }

    /// The common biases of `common_bias.csv`, in file order (time order, as [`write_truth`]
    /// writes them: a row earlier than the one before is an error at its line).
    pub fn common_bias(&self) -> Result<CommonBiasRows, TruthError> {
        Ok(CommonBiasRows {
            reader: RowReader::open(
                &self.dir.join(COMMON_BIAS_CSV),
                COMMON_HEADER,
                Some(COMMON_HEADER_SAT),
            )?,
            last: None,
        })
    }

    /// The common biases of `common_bias.csv`, in file order, handed to `f` until it returns
    /// false.
    pub fn common_bias_while(
        &self,
        mut f: impl FnMut(&TruthCommonBias) -> bool,
    ) -> Result<(), TruthError> {
        let mut r = RowReader::open(
            &self.dir.join(COMMON_BIAS_CSV),
            COMMON_HEADER,
            Some(COMMON_HEADER_SAT),
        )?;
        while let Some((row, _)) = r.next_row()? {
            if !f(&common_bias_row(&row)?) {
                break;
            }
        }
        Ok(())
    }
}

/// The rows of `common_bias.csv` in time order ([`TruthIndex::common_bias`]).
pub struct CommonBiasRows {
    reader: RowReader,
    last: Option<(GpsTime, usize)>,
}

impl Iterator for CommonBiasRows {
    type Item = Result<TruthCommonBias, TruthError>;
    fn next(&mut self) -> Option<Self::Item> {
        let mut step = || -> Result<Option<TruthCommonBias>, TruthError> {
            let Some((row, _)) = self.reader.next_row()? else {
                return Ok(None);
            };
            let c = common_bias_row(&row)?;
            if let Some((prev, prev_line)) = self.last {
                if c.time.diff_s(&prev) < 0.0 {
                    return Err(row.err(
                        1,
                        format!(
                            "a row earlier than the one on line {prev_line} (rows must be in \
                             time order)"
                        ),
                    ));
                }
            }
            self.last = Some((c.time, row.line));
            Ok(Some(c))
        };
        step().transpose()
    }
}

/// One vehicle's truth samples read from `vehicles.csv` ([`TruthIndex::samples_of`]).
pub struct VehicleTruth {
    path: PathBuf,
    vehicle: String,
    blocks: std::collections::VecDeque<(u64, usize)>,
    reader: Option<RowReader>,
    last: Option<(GpsTime, usize)>,
}

impl Iterator for VehicleTruth {
    type Item = Result<TruthSample, TruthError>;
    fn next(&mut self) -> Option<Self::Item> {
        let mut step = || -> Result<Option<TruthSample>, TruthError> {
            loop {
                if self.reader.is_none() {
                    let Some((offset, line)) = self.blocks.pop_front() else {
                        return Ok(None);
                    };
                    self.reader = Some(RowReader::open_at(
                        &self.path,
                        VEHICLES_HEADER,
                        offset,
                        line,
                    )?);
                }
                let r = self.reader.as_mut().expect("opened above");
                let row = match r.next_row()? {
                    Some((row, _)) if row.str(0) == self.vehicle => row,
                    _ => {
                        self.reader = None;
                        continue;
                    }
                };
                let s = vehicle_sample(&row)?;
                if let Some((prev, prev_line)) = self.last {
                    if s.time.diff_s(&prev) < 0.0 {
                        return Err(row.err(
                            2,
                            format!(
                                "vehicle {:?}: a sample earlier than the one on line \
                                 {prev_line} (each vehicle's samples must be in time order)",
                                self.vehicle
                            ),
                        ));
                    }
                }
                self.last = Some((s.time, row.line));
                return Ok(Some(s));
            }
        };
        step().transpose()
    }
}

/// Checks every row of a truth directory's `multipath.csv` (without keeping them).
pub fn check_multipath(dir: &Path) -> Result<(), TruthError> {
    for_each_multipath(dir, |_| ())
}

/// Reads a truth directory's (or a run directory's) `multipath.csv` row by row into `f`,
/// keeping nothing.
pub fn for_each_multipath(dir: &Path, mut f: impl FnMut(TruthMultipath)) -> Result<(), TruthError> {
    let dir = truth_dir(dir);
    read_rows_any(&dir.join(MULTIPATH_CSV), MULTIPATH_HEADERS, |r| {
        f(multipath_row(r)?);
        Ok(())
    })
}

fn multipath_row(r: &Row) -> Result<TruthMultipath, TruthError> {
    let nlos_delay_m = if r.names.len() > 5 {
        match r.str(5).trim() {
            "1" => None,
            "0" => {
                let d = r.f64(6)?;
                if d < 0.0 {
                    return Err(r.err(
                        6,
                        format!("expected a non-negative delay for an NLOS signal, found {d}"),
                    ));
                }
                Some(d)
            }
            other => {
                return Err(r.err(
                    5,
                    format!("expected 1 (direct) or 0 (NLOS), found {other:?}"),
                ))
            }
        }
    } else {
        None
    };
    Ok(TruthMultipath {
        vehicle: r.str(0).to_string(),
        time: r.time(1)?,
        sat: r.sat(3)?,
        multipath_m: r.f64(4)?,
        nlos_delay_m,
    })
}

/// Reads the truth written by [`write_truth`]. `dir` is the truth directory itself or a run
/// directory containing `truth/`.
pub fn read_truth(dir: &Path) -> Result<Truth, TruthError> {
    let dir = truth_dir(dir);
    let mut truth = Truth::default();
    read_rows(&dir.join(VEHICLES_CSV), VEHICLES_HEADER, None, |r| {
        truth.samples.push(vehicle_sample(r)?);
        Ok(())
    })?;
    read_rows(
        &dir.join(COMMON_BIAS_CSV),
        COMMON_HEADER,
        Some(COMMON_HEADER_SAT),
        |r| {
            truth.common_bias.push(common_bias_row(r)?);
            Ok(())
        },
    )?;
    read_rows_any(&dir.join(MULTIPATH_CSV), MULTIPATH_HEADERS, |r| {
        truth.multipath.push(multipath_row(r)?);
        Ok(())
    })?;
    let receivers = dir.join(RECEIVERS_CSV);
    if receivers.is_file() {
        read_rows(&receivers, RECEIVERS_HEADER, None, |r| {
            truth.receivers.push(TruthReceiver {
                vehicle: r.str(0).to_string(),
                galileo_isb_m: r.f64(1)?,
            });
            Ok(())
        })?;
    }
    Ok(truth)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_truth() -> Truth {
        let t = GpsTime::new(2312, 496_800.1);
        Truth {
            samples: vec![
                TruthSample {
                    vehicle: "veh,0".into(),
                    time: t,
                    pos_m: [1.2345, -2.5, 261.0],
                    lat_lon_h: [42.123456789, -83.5, 261.0],
                    vel_mps: [10.0, -0.25],
                    lane: Some("E0_1".into()),
                    clock_bias_m: 12.3456,
                    clock_drift_mps: -0.123456,
                },
                TruthSample {
                    vehicle: "v\"1".into(),
                    time: t.add_s(0.1),
                    pos_m: [0.0; 3],
                    lat_lon_h: [0.0; 3],
                    vel_mps: [0.0; 2],
                    lane: None,
                    clock_bias_m: 0.0,
                    clock_drift_mps: 0.0,
                },
            ],
            common_bias: vec![TruthCommonBias {
                time: t,
                sat: SatId::gps(7),
                common_m: -3.25,
            }],
            multipath: vec![TruthMultipath {
                time: t,
                vehicle: "veh,0".into(),
                sat: SatId::gps(7),
                multipath_m: 4.0,
                nlos_delay_m: None,
            }],
            receivers: Vec::new(),
        }
    }

    /// With a Galileo satellite the satellite files name every satellite with its system
    /// (`sat` column), and read back; GPS only keeps the `prn` column.
    #[test]
    fn galileo_satellites_are_named_with_their_system() {
        let dir = tempfile::tempdir().unwrap();
        let mut t = sample_truth();
        write_truth(dir.path(), &t).unwrap();
        let text = std::fs::read_to_string(dir.path().join(COMMON_BIAS_CSV)).unwrap();
        assert!(
            text.starts_with("gps_week,gps_tow_s,prn,common_m\n2312,"),
            "{text}"
        );
        assert!(text.contains(",7,"));
        let mut e = t.common_bias[0];
        e.sat = SatId::galileo(11);
        t.common_bias.push(e);
        write_truth(dir.path(), &t).unwrap();
        let text = std::fs::read_to_string(dir.path().join(COMMON_BIAS_CSV)).unwrap();
        assert!(
            text.starts_with("gps_week,gps_tow_s,sat,common_m\n"),
            "{text}"
        );
        assert!(text.contains(",G07,") && text.contains(",E11,"), "{text}");
        let mp = std::fs::read_to_string(dir.path().join(MULTIPATH_CSV)).unwrap();
        assert!(mp.contains(",G07,"), "{mp}");
        let back = read_truth(dir.path()).unwrap();
        let sats: Vec<SatId> = back.common_bias.iter().map(|c| c.sat).collect();
        assert_eq!(sats, [SatId::gps(7), SatId::galileo(11)]);
        assert_eq!(back.multipath[0].sat, SatId::gps(7));
        std::fs::write(
            dir.path().join(COMMON_BIAS_CSV),
            "gps_week,gps_tow_s,sat,common_m\n2312,1.0,R05,1.0\n",
        )
        .unwrap();
        let err = read_truth(dir.path()).unwrap_err().to_string();
        assert!(err.contains("expected a satellite"), "{err}");
    }

    /// A run with NLOS signals writes the `los, nlos_delay_m` columns and reads them back; a
    /// run without keeps the old header.
    #[test]
    fn line_of_sight_columns_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let mut t = sample_truth();
        let mut nlos = t.multipath[0].clone();
        nlos.multipath_m = 0.0;
        nlos.nlos_delay_m = Some(17.25);
        t.multipath.push(nlos);
        write_truth(dir.path(), &t).unwrap();
        let text = std::fs::read_to_string(dir.path().join(MULTIPATH_CSV)).unwrap();
        assert!(
            text.starts_with("vehicle,gps_week,gps_tow_s,prn,multipath_m,los,nlos_delay_m\n"),
            "{text}"
        );
        assert!(text.contains(",7,4.0000,1,0.0000\n") && text.contains(",7,0.0000,0,17.2500\n"));
        let back = read_truth(dir.path()).unwrap();
        assert!(back.has_nlos());
        assert_eq!(back.multipath, t.multipath);
        let p = dir.path().join(MULTIPATH_CSV);
        std::fs::write(&p, text.replace(",0,17.2500", ",2,17.2500")).unwrap();
        let e = read_truth(dir.path()).unwrap_err().to_string();
        assert!(e.contains("multipath.csv:3: column 6 (los)"), "{e}");
        write_truth(dir.path(), &sample_truth()).unwrap();
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(text.starts_with("vehicle,gps_week,gps_tow_s,prn,multipath_m\n"));
        assert!(!read_truth(dir.path()).unwrap().has_nlos());
    }

    #[test]
    fn write_then_read_round_trips_to_the_written_precision() {
        let dir = tempfile::tempdir().unwrap();
        let truth = sample_truth();
        write_truth(&dir.path().join("truth"), &truth).unwrap();
        // Accepts the run directory as well as the truth directory.
        let back = read_truth(dir.path()).unwrap();
        assert_eq!(back.samples.len(), 2);
        assert_eq!(back.samples[0].vehicle, "veh,0");
        assert_eq!(back.samples[1].vehicle, "v\"1");
        assert_eq!(back.samples[1].lane, None);
        assert_eq!(back.samples[0].lane.as_deref(), Some("E0_1"));
        assert!((back.samples[0].time.diff_s(&truth.samples[0].time)).abs() < 1e-6);
        assert!((back.samples[0].lat_lon_h[0] - 42.123456789).abs() < 1e-12);
        assert_eq!(back.common_bias, truth.common_bias);
        assert_eq!(back.multipath, truth.multipath);
        let again = read_truth(&dir.path().join("truth")).unwrap();
        assert_eq!(again, back);
    }

    #[test]
    fn bad_field_names_file_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        write_truth(dir.path(), &sample_truth()).unwrap();
        let p = dir.path().join(COMMON_BIAS_CSV);
        std::fs::write(
            &p,
            "gps_week,gps_tow_s,prn,common_m\n2312,1.0,7,1.0\n2312,2.0,7,NaN\n",
        )
        .unwrap();
        let e = read_truth(dir.path()).unwrap_err().to_string();
        assert!(e.contains("common_bias.csv:3: column 4 (common_m)"), "{e}");
        std::fs::write(&p, "week,tow\n").unwrap();
        let e = read_truth(dir.path()).unwrap_err().to_string();
        assert!(e.contains("common_bias.csv:1: expected the header"), "{e}");
        std::fs::write(&p, "gps_week,gps_tow_s,prn,common_m\n2312,1.0,7\n").unwrap();
        let e = read_truth(dir.path()).unwrap_err().to_string();
        assert!(e.contains(":2: expected 4 fields, found 3"), "{e}");
    }

    /// The index reads each vehicle's samples back as the whole reading has them, also when a
    /// vehicle's rows come in several blocks, and refuses a vehicle's sample earlier than the
    /// one before it, naming its line.
    #[test]
    fn index_reads_each_vehicle_as_the_whole_reading() {
        let dir = tempfile::tempdir().unwrap();
        let mut t = sample_truth();
        let base = t.samples.clone();
        for k in 1..4 {
            for s in &base {
                let mut s = s.clone();
                s.time = s.time.add_s(k as f64);
                t.samples.push(s);
            }
        }
        write_truth(dir.path(), &t).unwrap();
        let whole = read_truth(dir.path()).unwrap();
        let mut seen = 0;
        let index = TruthIndex::build(dir.path(), |_| seen += 1).unwrap();
        assert_eq!(seen, whole.samples.len());
        let vehicles: Vec<&str> = index.vehicles().collect();
        assert_eq!(vehicles, ["v\"1", "veh,0"]);
        for v in vehicles {
            let want: Vec<TruthSample> = (whole.samples.iter())
                .filter(|s| s.vehicle == v)
                .cloned()
                .collect();
            let got: Vec<TruthSample> = index.samples_of(v).map(Result::unwrap).collect();
            assert_eq!(got, want, "{v}");
            assert_eq!(got.len(), 4);
        }
        assert_eq!(index.samples_of("nobody").count(), 0);
        let mut biases = Vec::new();
        index
            .common_bias_while(|c| {
                biases.push(*c);
                true
            })
            .unwrap();
        assert_eq!(biases, whole.common_bias);
        // Samples of one vehicle out of time order: an error at the later row's line.
        t.samples.swap(0, 2);
        write_truth(dir.path(), &t).unwrap();
        let index = TruthIndex::build(dir.path(), |_| {}).unwrap();
        let err = index
            .samples_of("veh,0")
            .find_map(Result::err)
            .expect("out of order");
        assert!(err.to_string().contains(":4: column 3"), "{err}");
        assert!(
            err.to_string().contains("earlier than the one on line 2"),
            "{err}"
        );
    }
}
