//! RINEX observation and navigation files: readers for versions 2.1x and 3.0x (GPS and
//! Galileo kept, other systems skipped) and writers for RINEX 3.04 (GPS, Galileo or mixed).
//!
//! The readers are layered: a file is opened ([`read_obs`], [`read_nav`]), its text is read
//! line by line with column-exact field access ([`parse_obs`], [`parse_nav`]) straight into
//! coopnav's [`ObsLog`](super::ObsLog) and [`NavData`](super::NavData), which mirror the GPS
//! and Galileo subset of the format one to one. They are tolerant of what real receivers write (blank or
//! `.000` missing values, continuation lines, COMMENT lines anywhere in the header, `D`
//! exponents, event records inside the data) and strict about structure: every error names the
//! file, the line (and the column where it applies), what was expected and what was found.
//!
//! # References
//! - RINEX, The Receiver Independent Exchange Format, version 3.04 (IGS/RTCM, 2018).
//! - RINEX version 2.11 (Gurtner and Estey, 2007).
mod nav;
mod obs;

pub use nav::{parse_nav, read_nav, write_nav};
pub use obs::{
    open_obs, parse_obs, read_obs, write_obs, ObsBodyWriter, ObsReader, ObsSummary, ObsWriteOptions,
};

use std::fmt;
use std::io::{self, BufRead};

/// Errors of the RINEX readers.
#[derive(Debug, thiserror::Error)]
pub enum RinexError {
    /// The file could not be opened or read.
    #[error("{path}: {source}")]
    Io {
        /// File name as given.
        path: String,
        /// The underlying error.
        #[source]
        source: io::Error,
    },
    /// The text does not follow the format.
    #[error("{}", Location { path, line: *line, column: *column, expected, found })]
    Syntax {
        /// File name as given.
        path: String,
        /// 1-based line number.
        line: usize,
        /// 1-based column of the offending field, 0 when the whole line is meant.
        column: usize,
        /// What the format requires there.
        expected: String,
        /// What the file has instead.
        found: String,
    },
}

struct Location<'a> {
    path: &'a str,
    line: usize,
    column: usize,
    expected: &'a str,
    found: &'a str,
}

impl fmt::Display for Location<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.column > 0 {
            write!(f, "{}:{}:{}: ", self.path, self.line, self.column)?;
        } else {
            write!(f, "{}:{}: ", self.path, self.line)?;
        }
        write!(f, "expected {}, found {}", self.expected, self.found)
    }
}

/// A line reader that counts lines, strips line ends and replaces non-ASCII bytes by `?` so
/// that byte columns are character columns.
pub(crate) struct Lines<R> {
    reader: R,
    name: String,
    line_no: usize,
    buf: Vec<u8>,
    peeked: Option<String>,
}

/// One line of text with its number, for column-exact field access.
#[derive(Debug, Clone)]
pub(crate) struct Line {
    pub(crate) text: String,
    pub(crate) no: usize,
}

impl<R: BufRead> Lines<R> {
    pub(crate) fn new(reader: R, name: &str) -> Self {
        Lines {
            reader,
            name: name.to_string(),
            line_no: 0,
            buf: Vec::with_capacity(128),
            peeked: None,
        }
    }

    fn read_raw(&mut self) -> Result<Option<String>, RinexError> {
        self.buf.clear();
        let n = self
            .reader
            .read_until(b'\n', &mut self.buf)
            .map_err(|source| RinexError::Io {
                path: self.name.clone(),
                source,
            })?;
        if n == 0 {
            return Ok(None);
        }
        while matches!(self.buf.last(), Some(b'\n' | b'\r')) {
            self.buf.pop();
        }
        Ok(Some(
            self.buf
                .iter()
                .map(|&b| if b.is_ascii() { b as char } else { '?' })
                .collect(),
        ))
    }

    /// The next line, or `None` at end of file.
    pub(crate) fn next_line(&mut self) -> Result<Option<Line>, RinexError> {
        let text = match self.peeked.take() {
            Some(t) => Some(t),
            None => self.read_raw()?,
        };
        Ok(text.map(|text| {
            self.line_no += 1;
            Line {
                text,
                no: self.line_no,
            }
        }))
    }

    /// The next line's text without consuming it.
    pub(crate) fn peek(&mut self) -> Result<Option<&str>, RinexError> {
        if self.peeked.is_none() {
            self.peeked = self.read_raw()?;
        }
        Ok(self.peeked.as_deref())
    }

    /// The next line, which must exist: `what` names the record expected.
    pub(crate) fn expect_line(&mut self, what: &str) -> Result<Line, RinexError> {
        match self.next_line()? {
            Some(l) => Ok(l),
            None => Err(RinexError::Syntax {
                path: self.name.clone(),
                line: self.line_no + 1,
                column: 0,
                expected: what.to_string(),
                found: "end of file (truncated record)".into(),
            }),
        }
    }

    pub(crate) fn err(
        &self,
        line: &Line,
        column0: usize,
        expected: &str,
        found: &str,
    ) -> RinexError {
        RinexError::Syntax {
            path: self.name.clone(),
            line: line.no,
            column: column0 + 1,
            expected: expected.to_string(),
            found: found.to_string(),
        }
    }

    pub(crate) fn err_line(&self, line: &Line, expected: &str, found: &str) -> RinexError {
        RinexError::Syntax {
            path: self.name.clone(),
            line: line.no,
            column: 0,
            expected: expected.to_string(),
            found: found.to_string(),
        }
    }
}

impl Line {
    /// Columns `a..b` (0-based, end exclusive), clamped to the line's length.
    pub(crate) fn field(&self, a: usize, b: usize) -> &str {
        let n = self.text.len();
        &self.text[a.min(n)..b.min(n)]
    }

    /// The header label (columns 61-80), trimmed.
    pub(crate) fn label(&self) -> &str {
        self.field(60, 80).trim()
    }

    pub(crate) fn len(&self) -> usize {
        self.text.len()
    }
}

/// Shows a field for an error message.
fn shown(s: &str) -> String {
    if s.trim().is_empty() {
        "a blank field".to_string()
    } else {
        format!("'{}'", s.trim())
    }
}

/// Parses an optional floating-point field (`D` or `E` exponent; blank = `None`); NaN and
/// infinities are errors.
pub(crate) fn opt_f64<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    a: usize,
    b: usize,
    what: &str,
) -> Result<Option<f64>, RinexError> {
    let raw = line.field(a, b);
    let t = raw.trim();
    if t.is_empty() {
        return Ok(None);
    }
    let parsed = if t.contains(['D', 'd']) {
        t.replace(['D', 'd'], "E").parse::<f64>()
    } else {
        t.parse::<f64>()
    };
    match parsed {
        Ok(v)
            if v.is_finite()
                && !t.chars().any(|c| {
                    c.is_ascii_alphabetic() && c != 'E' && c != 'e' && c != 'D' && c != 'd'
                }) =>
        {
            Ok(Some(v))
        }
        _ => Err(lines.err(
            line,
            a,
            &format!("{what} (a finite number in columns {}-{})", a + 1, b),
            &shown(raw),
        )),
    }
}

/// Parses a required floating-point field.
pub(crate) fn req_f64<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    a: usize,
    b: usize,
    what: &str,
) -> Result<f64, RinexError> {
    opt_f64(lines, line, a, b, what)?.ok_or_else(|| {
        lines.err(
            line,
            a,
            &format!("{what} (a number in columns {}-{})", a + 1, b),
            &shown(line.field(a, b)),
        )
    })
}

/// Parses an optional integer field (blank = `None`).
pub(crate) fn opt_i64<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    a: usize,
    b: usize,
    what: &str,
) -> Result<Option<i64>, RinexError> {
    let raw = line.field(a, b);
    let t = raw.trim();
    if t.is_empty() {
        return Ok(None);
    }
    t.parse::<i64>().map(Some).map_err(|_| {
        lines.err(
            line,
            a,
            &format!("{what} (an integer in columns {}-{})", a + 1, b),
            &shown(raw),
        )
    })
}

/// Parses a required integer field.
pub(crate) fn req_i64<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    a: usize,
    b: usize,
    what: &str,
) -> Result<i64, RinexError> {
    opt_i64(lines, line, a, b, what)?.ok_or_else(|| {
        lines.err(
            line,
            a,
            &format!("{what} (an integer in columns {}-{})", a + 1, b),
            &shown(line.field(a, b)),
        )
    })
}

/// The RINEX major version, checked: 2 (2.00-2.11) or 3 (3.00-3.05).
pub(crate) fn check_version<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
) -> Result<(f64, u8), RinexError> {
    if line.label() != "RINEX VERSION / TYPE" {
        return Err(lines.err(
            line,
            60,
            "the first header line 'RINEX VERSION / TYPE'",
            &shown(line.label()),
        ));
    }
    let v = req_f64(lines, line, 0, 9, "RINEX version")?;
    let major = if (2.0..2.12).contains(&v) {
        2
    } else if (3.0..3.06).contains(&v) {
        3
    } else {
        return Err(lines.err(
            line,
            0,
            "a supported RINEX version (2.00-2.11 or 3.00-3.05)",
            &format!("version {v}"),
        ));
    };
    Ok((v, major))
}

/// Full year from a RINEX 2 two-digit year (80-99 -> 19xx, 00-79 -> 20xx); four-digit years
/// pass through.
pub(crate) fn full_year(y: i64) -> i64 {
    if y >= 100 {
        y
    } else if y >= 80 {
        1900 + y
    } else {
        2000 + y
    }
}

/// Checks calendar fields and builds the GPS time of an epoch.
#[allow(clippy::too_many_arguments)]
pub(crate) fn epoch_time<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    col: usize,
    year: i64,
    month: i64,
    day: i64,
    hour: i64,
    minute: i64,
    second: f64,
) -> Result<crate::frames::GpsTime, RinexError> {
    let ok = (1..=12).contains(&month)
        && (1..=31).contains(&day)
        && (0..=24).contains(&hour)
        && (0..=59).contains(&minute)
        && (0.0..61.0).contains(&second)
        && (1980..=2200).contains(&year);
    if !ok {
        return Err(lines.err(
            line,
            col,
            "a valid epoch (year month day hour minute second)",
            &format!("{year} {month} {day} {hour} {minute} {second}"),
        ));
    }
    Ok(crate::frames::GpsTime::from_calendar(
        year,
        month as u32,
        day as u32,
        hour as u32,
        minute as u32,
        second,
    ))
}

/// Formats `v` like Fortran's `1PEw.d` with a two-digit exponent: `-2.202996984124E-05`,
/// right-aligned in `width` columns.
pub(crate) fn fortran_exp(v: f64, width: usize, decimals: usize) -> String {
    let s = format!("{:.*E}", decimals, v);
    let (mant, exp) = s.split_once('E').unwrap_or((&s, "0"));
    let e: i32 = exp.parse().unwrap_or(0);
    let sign = if e < 0 { '-' } else { '+' };
    let body = format!("{mant}E{sign}{:02}", e.abs());
    format!("{body:>width$}")
}

/// The first two header lines of a RINEX 3.04 file coopnav writes: `RINEX VERSION / TYPE`
/// (`kind`, e.g. `OBSERVATION DATA`, and `system`, e.g. `G (GPS)`) and `PGM / RUN BY / DATE`
/// with the date of `first` (GPS time; blank without one), so the bytes depend on the data only.
pub(crate) fn writer_header_start(
    kind: &str,
    system: &str,
    run_by: &str,
    first: Option<crate::frames::GpsTime>,
) -> String {
    let mut out = header_line(
        &format!("{:9.2}{:11}{:<20}{:<20}", 3.04, "", kind, system),
        "RINEX VERSION / TYPE",
    );
    let date = first
        .map(|t| {
            let (y, mo, d, hh, mi, s) = t.to_calendar();
            format!(
                "{y:04}{mo:02}{d:02} {hh:02}{mi:02}{:02} GPS",
                s.floor() as u32
            )
        })
        .unwrap_or_default();
    out += &header_line(
        &format!(
            "{:<20}{:<20}{:<20}",
            format!("coopnav {}", env!("CARGO_PKG_VERSION")),
            run_by,
            date
        ),
        "PGM / RUN BY / DATE",
    );
    out
}

/// Pads `content` to 60 columns and appends the header label.
pub(crate) fn header_line(content: &str, label: &str) -> String {
    let mut c: String = content.chars().take(60).collect();
    while c.len() < 60 {
        c.push(' ');
    }
    format!("{c}{label}\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_exponent_format() {
        assert_eq!(
            fortran_exp(-2.202996984124e-05, 19, 12),
            "-2.202996984124E-05"
        );
        assert_eq!(fortran_exp(0.0, 19, 12), " 0.000000000000E+00");
        assert_eq!(fortran_exp(1.9558e-8, 12, 4), "  1.9558E-08");
        assert_eq!(fortran_exp(120830.0, 12, 4), "  1.2083E+05");
    }

    #[test]
    fn float_fields_reject_nan_and_accept_d_exponents() {
        let lines = Lines::new(io::Cursor::new(Vec::new()), "x");
        let l = Line {
            text: " 1.5D+02       NaN   inf".into(),
            no: 3,
        };
        assert_eq!(opt_f64(&lines, &l, 0, 8, "v").unwrap(), Some(150.0));
        let e = opt_f64(&lines, &l, 8, 18, "v").unwrap_err().to_string();
        assert!(e.starts_with("x:3:9: expected v"), "{e}");
        assert!(opt_f64(&lines, &l, 18, 24, "v").is_err());
    }
}
