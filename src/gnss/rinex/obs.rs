//! RINEX observation files: reader (2.1x, 3.0x; GPS L1 C/A and Galileo E1 pseudo-range,
//! Doppler and signal strength kept) and RINEX 3.04 writer (GPS, Galileo or mixed).
use super::{
    check_version, epoch_time, full_year, header_line, opt_f64, opt_i64, req_f64, req_i64,
    writer_header_start, Line, Lines, RinexError,
};
use crate::gnss::{ObsEpoch, ObsHeader, ObsLog, SatId, SatObs, System};
use std::io::{self, BufRead, Write};
use std::path::Path;

/// Reads a RINEX 2.1x or 3.0x observation file (`.gz` decompressed on the fly).
pub fn read_obs(path: impl AsRef<Path>) -> Result<ObsLog, RinexError> {
    open_obs(path)?.into_log()
}

/// Where the L1/E1 quantities sit in a satellite's list of observations.
#[derive(Debug, Clone, Copy, Default)]
struct L1Index {
    code: Option<usize>,
    doppler: Option<usize>,
    snr: Option<usize>,
}

/// Picks the L1/E1 code (RTKLIB 2.4.3's priority order of tracking modes: GPS C/A first, then
/// P, W, Y, M, S, L, X; Galileo C, A, B, X, Z) and the Doppler and signal strength of the same
/// tracking mode.
fn l1_index(types: &[String], rinex2: bool, system: System) -> L1Index {
    let pos = |t: &str| types.iter().position(|x| x == t);
    if rinex2 {
        return L1Index {
            code: pos("C1").or_else(|| pos("P1")),
            doppler: pos("D1"),
            snr: pos("S1"),
        };
    }
    let attrs: &[char] = match system {
        System::Gps => &['C', 'P', 'W', 'Y', 'M', 'S', 'L', 'X'],
        System::Galileo => &['C', 'A', 'B', 'X', 'Z'],
    };
    for &attr in attrs {
        if let Some(i) = pos(&format!("C1{attr}")) {
            return L1Index {
                code: Some(i),
                doppler: pos(&format!("D1{attr}")),
                snr: pos(&format!("S1{attr}")),
            };
        }
    }
    L1Index::default()
}

/// What the RINEX 3 reader needs of one system's observation types.
#[derive(Debug, Clone, Default)]
struct SysTypes {
    /// Number of observation types.
    n: usize,
    /// Divisor of each type from SYS / SCALE FACTOR (1 when not given).
    divisor: Vec<f64>,
    /// Where the L1/E1 quantities are.
    l1: L1Index,
}

impl SysTypes {
    fn new(types: &[String], scale: &[(Option<String>, f64)], system: System) -> SysTypes {
        SysTypes {
            n: types.len(),
            divisor: types
                .iter()
                .map(|t| {
                    scale
                        .iter()
                        .rev()
                        .find(|(ty, _)| ty.as_deref().is_none_or(|x| x == t))
                        .map_or(1.0, |&(_, f)| f)
                })
                .collect(),
            l1: l1_index(types, false, system),
        }
    }
}

struct ObsHead {
    header: ObsHeader,
    major: u8,
    /// RINEX 2: observation types (all systems). RINEX 3: unused.
    l1: L1Index,
    /// RINEX 3: the GPS and the Galileo observation types, in [`System`] order.
    v3_types: [SysTypes; 2],
    /// Number of observation types per satellite (RINEX 2, all systems).
    n_types_v2: usize,
    /// RINEX 2 file system character (blank satellite system means this one).
    v2_system: char,
}

/// Parses a RINEX observation file from a reader; `name` is used in error messages.
///
/// ```
/// let text = concat!(
///     "     3.04           OBSERVATION DATA    G (GPS)             RINEX VERSION / TYPE\n",
///     "G    1 C1C                                                  SYS / # / OBS TYPES\n",
///     "                                                            END OF HEADER\n",
///     "> 2024 05 03 00 00  0.0000000  0  1\n",
///     "G05  21000000.125\n",
/// );
/// let log = coopnav::gnss::rinex::parse_obs(text.as_bytes(), "mem.rnx").unwrap();
/// assert_eq!(log.epochs[0].sats[0].pseudorange_m, 21_000_000.125);
/// let bad = text.replace("21000000.125", "2100000X.125");
/// let err = coopnav::gnss::rinex::parse_obs(bad.as_bytes(), "mem.rnx").unwrap_err();
/// assert!(err.to_string().starts_with("mem.rnx:5:4: expected an observation value"));
/// ```
pub fn parse_obs<R: BufRead>(reader: R, name: &str) -> Result<ObsLog, RinexError> {
    ObsReader::new(reader, name)?.into_log()
}

/// Opens a RINEX 2.1x or 3.0x observation file (`.gz` decompressed on the fly) for reading
/// epoch by epoch ([`ObsReader`]).
pub fn open_obs(path: impl AsRef<Path>) -> Result<ObsReader<Box<dyn BufRead>>, RinexError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let reader = crate::util::open_maybe_gz(path).map_err(|source| RinexError::Io {
        path: name.clone(),
        source,
    })?;
    ObsReader::new(reader, &name)
}

/// A RINEX observation file read one epoch at a time: the one parser of observation files
/// ([`parse_obs`] collects its epochs). Holds one epoch's buffers, whatever the file's length.
pub struct ObsReader<R> {
    lines: Lines<R>,
    head: ObsHead,
    /// Observation values of the satellite being read.
    values: Vec<Option<f64>>,
    /// RINEX 2: the satellite list of the epoch being read.
    sat_ids: Vec<(char, u8)>,
    /// The previous epoch's time and line (epochs must follow each other in time).
    last: Option<(crate::frames::GpsTime, usize)>,
    zero_pseudoranges: usize,
}

impl<R: BufRead> ObsReader<R> {
    /// Reads the header from `reader`; `name` is used in error messages.
    pub fn new(reader: R, name: &str) -> Result<Self, RinexError> {
        let mut lines = Lines::new(reader, name);
        let head = parse_header(&mut lines)?;
        Ok(ObsReader {
            lines,
            head,
            values: Vec::with_capacity(32),
            sat_ids: Vec::with_capacity(64),
            last: None,
            zero_pseudoranges: 0,
        })
    }

    /// The file's header.
    pub fn header(&self) -> &ObsHeader {
        &self.head.header
    }

    /// Exactly-zero L1/E1 pseudo-ranges met so far ([`ObsLog::zero_pseudoranges`]).
    pub fn zero_pseudoranges(&self) -> usize {
        self.zero_pseudoranges
    }

    /// The rest of the file as a whole log.
    pub fn into_log(mut self) -> Result<ObsLog, RinexError> {
        let mut epochs = Vec::new();
        while let Some(e) = self.next_epoch()? {
            epochs.push(e);
        }
        Ok(ObsLog {
            zero_pseudoranges: self.zero_pseudoranges,
            header: self.head.header,
            epochs,
        })
    }

    /// The next observation epoch (flags 0 and 1; special records are skipped), `None` at the
    /// end of the file.
    pub fn next_epoch(&mut self) -> Result<Option<ObsEpoch>, RinexError> {
        if self.head.major == 3 {
            self.next_epoch_v3()
        } else {
            self.next_epoch_v2()
        }
    }
}

fn parse_header<R: BufRead>(lines: &mut Lines<R>) -> Result<ObsHead, RinexError> {
    let first = lines.expect_line("the header line 'RINEX VERSION / TYPE'")?;
    let (version, major) = check_version(lines, &first)?;
    let ftype = first.field(20, 21);
    if ftype != "O" {
        return Err(lines.err(
            &first,
            20,
            "file type 'O' (observation data)",
            &format!("'{ftype}'"),
        ));
    }
    let sys = first.field(40, 41).chars().next().unwrap_or(' ');
    let mut header = ObsHeader {
        version,
        ..Default::default()
    };
    let mut v2_types: Vec<String> = Vec::new();
    let mut v2_expected: Option<usize> = None;
    let mut v3_sys: Option<(char, usize, Vec<String>)> = None;
    let mut gps_types_declared = false;
    // SYS / SCALE FACTOR of GPS and Galileo observations: (type, divisor); `None` type = all.
    let mut scales: [Vec<(Option<String>, f64)>; 2] = Default::default();
    // The system of the last SYS / SCALE FACTOR record (for its continuation lines).
    let mut scale_sys: Option<usize> = None;
    loop {
        let line = lines.expect_line("a header record or 'END OF HEADER'")?;
        let label = line.label();
        if line.text.starts_with('>') && major == 3 {
            return Err(lines.err(
                &line,
                0,
                "'END OF HEADER' before the first epoch record",
                "an epoch record",
            ));
        }
        if label.is_empty() {
            return Err(lines.err(
                &line,
                60,
                "a header label in columns 61-80 (or 'END OF HEADER')",
                "a blank label",
            ));
        }
        match label {
            "END OF HEADER" => break,
            "MARKER NAME" => header.marker_name = line.field(0, 60).trim().to_string(),
            "MARKER TYPE" => header.marker_type = line.field(0, 20).trim().to_string(),
            "APPROX POSITION XYZ" => {
                let x = req_f64(lines, &line, 0, 14, "APPROX POSITION X")?;
                let y = req_f64(lines, &line, 14, 28, "APPROX POSITION Y")?;
                let z = req_f64(lines, &line, 28, 42, "APPROX POSITION Z")?;
                header.approx_position_m = (x != 0.0 || y != 0.0 || z != 0.0).then_some([x, y, z]);
            }
            "SYS / SCALE FACTOR" if major == 3 => {
                // A1, 1X, I4 factor, 2X, I2 number of types (blank: all), 12(1X, A3) types;
                // continuation lines leave system and factor blank.
                let letter = line.field(0, 1).chars().next().unwrap_or(' ');
                if let Some(sys) = System::from_letter(letter) {
                    let k = sys as usize;
                    scale_sys = Some(k);
                    let f = req_i64(lines, &line, 2, 6, "a scale factor (1, 10, 100 or 1000)")?;
                    if ![1, 10, 100, 1000].contains(&f) {
                        return Err(lines.err(
                            &line,
                            2,
                            "a scale factor 1, 10, 100 or 1000",
                            &f.to_string(),
                        ));
                    }
                    let n =
                        opt_i64(lines, &line, 8, 10, "number of observation types")?.unwrap_or(0);
                    if n == 0 {
                        scales[k].push((None, f as f64));
                    }
                    for j in 0..12 {
                        let t = line.field(11 + 4 * j, 14 + 4 * j).trim();
                        if !t.is_empty() {
                            scales[k].push((Some(t.to_string()), f as f64));
                        }
                    }
                } else if line.field(0, 6).trim().is_empty() {
                    if let Some(k) = scale_sys {
                        if let Some(&(_, f)) = scales[k].last() {
                            for j in 0..12 {
                                let t = line.field(11 + 4 * j, 14 + 4 * j).trim();
                                if !t.is_empty() {
                                    scales[k].push((Some(t.to_string()), f));
                                }
                            }
                        }
                    }
                } else {
                    scale_sys = None;
                }
            }
            "INTERVAL" => header.interval_s = opt_f64(lines, &line, 0, 10, "INTERVAL")?,
            "# / TYPES OF OBSERV" if major == 2 => {
                if let Some(n) = opt_i64(lines, &line, 0, 6, "number of observation types")? {
                    if !(0..=99).contains(&n) {
                        return Err(lines.err(
                            &line,
                            0,
                            "a number of observation types 0-99",
                            &n.to_string(),
                        ));
                    }
                    v2_expected = Some(n as usize);
                }
                for k in 0..9 {
                    let t = line.field(6 + 6 * k + 4, 6 + 6 * k + 6).trim();
                    if !t.is_empty() {
                        v2_types.push(t.to_string());
                    }
                }
            }
            "SYS / # / OBS TYPES" if major == 3 => {
                let s = line.field(0, 1).chars().next().unwrap_or(' ');
                if s != ' ' {
                    if let Some((ps, n, t)) = v3_sys.take() {
                        finish_sys(
                            lines,
                            &line,
                            ps,
                            n,
                            &t,
                            &mut header,
                            &mut gps_types_declared,
                        )?;
                    }
                    let n = req_i64(lines, &line, 3, 6, "number of observation types")?;
                    if !(0..=999).contains(&n) {
                        return Err(lines.err(
                            &line,
                            3,
                            "a number of observation types",
                            &n.to_string(),
                        ));
                    }
                    v3_sys = Some((s, n as usize, Vec::new()));
                }
                let Some((_, _, types)) = v3_sys.as_mut() else {
                    return Err(lines.err(
                        &line,
                        0,
                        "a satellite system letter",
                        "a continuation line with no system before it",
                    ));
                };
                for k in 0..13 {
                    let t = line.field(7 + 4 * k, 10 + 4 * k).trim();
                    if !t.is_empty() {
                        types.push(t.to_string());
                    }
                }
            }
            _ => {}
        }
    }
    let _ = sys;
    if let Some((ps, n, t)) = v3_sys.take() {
        let line = Line {
            text: String::new(),
            no: 0,
        };
        finish_sys(
            lines,
            &line,
            ps,
            n,
            &t,
            &mut header,
            &mut gps_types_declared,
        )?;
    }
    if major == 2 {
        if let Some(n) = v2_expected {
            if n != v2_types.len() {
                let line = Line {
                    text: String::new(),
                    no: lines_no(lines),
                };
                return Err(lines.err_line(
                    &line,
                    &format!("{n} observation types in '# / TYPES OF OBSERV'"),
                    &format!("{} types before END OF HEADER", v2_types.len()),
                ));
            }
        } else {
            let line = Line {
                text: String::new(),
                no: lines_no(lines),
            };
            return Err(lines.err_line(
                &line,
                "a '# / TYPES OF OBSERV' header record",
                "END OF HEADER without it",
            ));
        }
        let l1 = l1_index(&v2_types, true, System::Gps);
        header.gps_obs_types = v2_types.clone();
        Ok(ObsHead {
            header,
            major,
            l1,
            v3_types: Default::default(),
            n_types_v2: v2_types.len(),
            // A blank system letter means GPS (RINEX 2.11, 5.1), also in mixed files.
            v2_system: if sys == ' ' || sys == 'M' { 'G' } else { sys },
        })
    } else {
        let v3_types = [
            SysTypes::new(&header.gps_obs_types, &scales[0], System::Gps),
            SysTypes::new(&header.galileo_obs_types, &scales[1], System::Galileo),
        ];
        Ok(ObsHead {
            header,
            major,
            l1: L1Index::default(),
            v3_types,
            n_types_v2: 0,
            v2_system: 'G',
        })
    }
}

fn lines_no<R: BufRead>(lines: &Lines<R>) -> usize {
    lines.line_no
}

fn finish_sys<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    sys: char,
    n: usize,
    types: &[String],
    header: &mut ObsHeader,
    gps_done: &mut bool,
) -> Result<(), RinexError> {
    if types.len() != n {
        let l = Line {
            text: String::new(),
            no: if line.no == 0 {
                lines.line_no
            } else {
                line.no - 1
            },
        };
        return Err(lines.err_line(
            &l,
            &format!("{n} observation types for system {sys} in 'SYS / # / OBS TYPES'"),
            &format!("{}", types.len()),
        ));
    }
    if sys == 'G' && !*gps_done {
        header.gps_obs_types = types.to_vec();
        *gps_done = true;
    }
    if sys == 'E' && header.galileo_obs_types.is_empty() {
        header.galileo_obs_types = types.to_vec();
    }
    Ok(())
}

/// One observation value of `width`-16 records starting at `col`: F14.3 (LLI, SSI ignored).
/// Blank is `None`; an exact zero is returned as read ([`sat_obs_from`] treats it as missing).
fn obs_value<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    col: usize,
) -> Result<Option<f64>, RinexError> {
    opt_f64(lines, line, col, col + 14, "an observation value (F14.3)")
}

/// A satellite's L1/E1 observation from its values (blank and exactly zero values are
/// missing, RINEX 3.04 section 5.7). No L1 pseudo-range, no observation; one that is exactly
/// zero is counted in `zero_pseudoranges` so that it is not dropped silently.
fn sat_obs_from(
    values: &[Option<f64>],
    l1: &L1Index,
    sat: SatId,
    zero_pseudoranges: &mut usize,
) -> Option<SatObs> {
    let raw = |i: Option<usize>| i.and_then(|i| values.get(i).copied().flatten());
    let get = |i: Option<usize>| raw(i).filter(|&x| x != 0.0);
    if raw(l1.code) == Some(0.0) {
        *zero_pseudoranges += 1;
    }
    let pr = get(l1.code)?;
    Some(SatObs {
        sat,
        pseudorange_m: pr,
        doppler_hz: get(l1.doppler),
        snr_dbhz: get(l1.snr),
    })
}

fn parse_prn<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    col: usize,
    default_sys: char,
) -> Result<(char, u8), RinexError> {
    let f = line.field(col, col + 3);
    let mut chars = f.chars();
    let s = chars.next().unwrap_or(' ');
    let s = if s == ' ' { default_sys } else { s };
    let num = f.get(1..).unwrap_or("").trim();
    if !"GRESCJIM".contains(s) || s == 'M' {
        return Err(lines.err(
            line,
            col,
            "a satellite id (system letter G, R, E, S, C, J or I and a number)",
            &format!("'{f}'"),
        ));
    }
    match num.parse::<u8>() {
        Ok(n) if n > 0 => Ok((s, n)),
        _ => Err(lines.err(line, col, "a satellite number", &format!("'{f}'"))),
    }
}

/// Observation epochs must follow each other in time: an epoch at or before the previous one
/// (a duplicate, or a file concatenated out of order) is an error at its line.
fn check_order<R: BufRead>(
    lines: &Lines<R>,
    last: &mut Option<(crate::frames::GpsTime, usize)>,
    time: crate::frames::GpsTime,
    line_no: usize,
    column: usize,
) -> Result<(), RinexError> {
    if let Some((prev, prev_line)) = *last {
        let dt = time.diff_s(&prev);
        if dt <= 0.0 {
            return Err(RinexError::Syntax {
                path: lines.name.clone(),
                line: line_no,
                column,
                expected: format!("an epoch later than the one on line {prev_line}"),
                found: if dt == 0.0 {
                    "the same epoch again".to_string()
                } else {
                    format!("an epoch {:.3} s before it", -dt)
                },
            });
        }
    }
    *last = Some((time, line_no));
    Ok(())
}

impl<R: BufRead> ObsReader<R> {
    fn next_epoch_v3(&mut self) -> Result<Option<ObsEpoch>, RinexError> {
        let (lines, head, values) = (&mut self.lines, &self.head, &mut self.values);
        let zero_pseudoranges = &mut self.zero_pseudoranges;
        while let Some(line) = lines.next_line()? {
            if line.text.trim().is_empty() {
                continue;
            }
            if !line.text.starts_with('>') {
                return Err(lines.err(
                    &line,
                    0,
                    "an epoch record starting with '>'",
                    &format!("'{}'", line.field(0, 20).trim_end()),
                ));
            }
            let flag = req_i64(lines, &line, 31, 32, "epoch flag")?;
            let n = req_i64(
                lines,
                &line,
                32,
                35,
                "number of satellites or special records",
            )?;
            if n < 0 {
                return Err(lines.err(&line, 32, "a non-negative count", &n.to_string()));
            }
            match flag {
                0 | 1 => {}
                2..=6 => {
                    // Events, header records inside the data (2-5) and cycle-slip records (6):
                    // n lines follow that carry no observations coopnav uses.
                    for _ in 0..n {
                        lines.expect_line("a special record announced by the epoch flag")?;
                    }
                    continue;
                }
                _ => return Err(lines.err(&line, 31, "an epoch flag 0-6", &flag.to_string())),
            }
            let year = req_i64(lines, &line, 2, 6, "year")?;
            let month = req_i64(lines, &line, 6, 9, "month")?;
            let day = req_i64(lines, &line, 9, 12, "day")?;
            let hour = req_i64(lines, &line, 12, 15, "hour")?;
            let minute = req_i64(lines, &line, 15, 18, "minute")?;
            let second = req_f64(lines, &line, 18, 29, "second")?;
            let time = epoch_time(lines, &line, 2, year, month, day, hour, minute, second)?;
            check_order(lines, &mut self.last, time, line.no, 3)?;
            let mut sats = Vec::with_capacity(n as usize);
            for _ in 0..n {
                let sl = lines.expect_line("a satellite observation record")?;
                if sl.text.starts_with('>') {
                    return Err(lines.err(
                        &sl,
                        0,
                        &format!("{n} satellite records after the epoch line {}", line.no),
                        "a new epoch record (truncated epoch)",
                    ));
                }
                let (s, prn) = parse_prn(lines, &sl, 0, 'G')?;
                let Some(system) = System::from_letter(s) else {
                    continue;
                };
                let st = &head.v3_types[system as usize];
                let ntypes = st.n;
                if sl.len() > 3 + 16 * ntypes
                    && !sl.field(3 + 16 * ntypes, sl.len()).trim().is_empty()
                {
                    return Err(lines.err(
                        &sl,
                        3 + 16 * ntypes,
                        &format!(
                            "at most {ntypes} {} observations (line length {})",
                            system.name(),
                            3 + 16 * ntypes
                        ),
                        &format!("a line of {} characters", sl.len()),
                    ));
                }
                values.clear();
                for (k, div) in st.divisor.iter().enumerate() {
                    values.push(obs_value(lines, &sl, 3 + 16 * k)?.map(|v| v / div));
                }
                let sat = SatId { system, prn };
                if let Some(o) = sat_obs_from(values, &st.l1, sat, zero_pseudoranges) {
                    sats.push(o);
                }
            }
            return Ok(Some(ObsEpoch {
                time,
                flag: flag as u8,
                sats,
            }));
        }
        Ok(None)
    }

    fn next_epoch_v2(&mut self) -> Result<Option<ObsEpoch>, RinexError> {
        let (lines, head) = (&mut self.lines, &self.head);
        let (values, sat_ids) = (&mut self.values, &mut self.sat_ids);
        let zero_pseudoranges = &mut self.zero_pseudoranges;
        let ntypes = head.n_types_v2;
        let lines_per_sat = ntypes.div_ceil(5).max(1);
        while let Some(line) = lines.next_line()? {
            if line.text.trim().is_empty() {
                continue;
            }
            let flag = opt_i64(lines, &line, 28, 29, "epoch flag")?.unwrap_or(0);
            let n = req_i64(
                lines,
                &line,
                29,
                32,
                "number of satellites or special records",
            )?;
            if n < 0 {
                return Err(lines.err(&line, 29, "a non-negative count", &n.to_string()));
            }
            match flag {
                0 | 1 | 6 => {}
                2..=5 => {
                    for _ in 0..n {
                        lines.expect_line("a special record announced by the epoch flag")?;
                    }
                    continue;
                }
                _ => return Err(lines.err(&line, 28, "an epoch flag 0-6", &flag.to_string())),
            }
            let year = full_year(req_i64(lines, &line, 0, 3, "year")?);
            let month = req_i64(lines, &line, 3, 6, "month")?;
            let day = req_i64(lines, &line, 6, 9, "day")?;
            let hour = req_i64(lines, &line, 9, 12, "hour")?;
            let minute = req_i64(lines, &line, 12, 15, "minute")?;
            let second = req_f64(lines, &line, 15, 26, "second")?;
            let time = epoch_time(lines, &line, 0, year, month, day, hour, minute, second)?;
            if flag != 6 {
                check_order(lines, &mut self.last, time, line.no, 1)?;
            }
            sat_ids.clear();
            let mut cur = line;
            for k in 0..n as usize {
                if k > 0 && k % 12 == 0 {
                    cur = lines.expect_line("a continuation line of the epoch's satellite list")?;
                }
                let col = 32 + 3 * (k % 12);
                sat_ids.push(parse_prn(lines, &cur, col, head.v2_system)?);
            }
            let mut sats = Vec::with_capacity(sat_ids.len());
            for &(s, prn) in sat_ids.iter() {
                values.clear();
                for j in 0..lines_per_sat {
                    let ol = lines.expect_line("an observation record line")?;
                    let in_line = (ntypes - 5 * j).min(5);
                    if ol.len() > 16 * in_line
                        && !ol.field(16 * in_line, ol.len()).trim().is_empty()
                    {
                        return Err(lines.err(
                            &ol,
                            16 * in_line,
                            &format!("at most {in_line} observations on this line"),
                            &format!("a line of {} characters", ol.len()),
                        ));
                    }
                    for k in 0..in_line {
                        values.push(obs_value(lines, &ol, 16 * k)?);
                    }
                }
                let Some(system) = System::from_letter(s).filter(|_| flag != 6) else {
                    continue;
                };
                let sat = SatId { system, prn };
                if let Some(o) = sat_obs_from(values, &head.l1, sat, zero_pseudoranges) {
                    sats.push(o);
                }
            }
            if flag == 6 {
                continue;
            }
            return Ok(Some(ObsEpoch {
                time,
                flag: flag as u8,
                sats,
            }));
        }
        Ok(None)
    }
}

/// Options of the RINEX 3.04 observation writer. The header's marker name, marker type
/// (default `GROUND_CRAFT`), approximate position and interval come from the log itself.
#[derive(Debug, Clone, PartialEq)]
pub struct ObsWriteOptions {
    /// Write D1C (Doppler, Hz) when the epochs carry it.
    pub doppler: bool,
    /// Write S1C (signal strength, dB-Hz) when the epochs carry it.
    pub snr: bool,
    /// RUN BY field of the PGM / RUN BY / DATE record.
    pub run_by: String,
    /// OBSERVER field.
    pub observer: String,
    /// AGENCY field.
    pub agency: String,
    /// Receiver type (REC # / TYPE / VERS).
    pub receiver_type: String,
    /// Antenna type (ANT # / TYPE).
    pub antenna_type: String,
    /// COMMENT lines written after PGM / RUN BY / DATE (cut to 60 characters each).
    pub comments: Vec<String>,
}

impl Default for ObsWriteOptions {
    fn default() -> Self {
        ObsWriteOptions {
            doppler: true,
            snr: true,
            run_by: "coopnav".into(),
            observer: "coopnav".into(),
            agency: String::new(),
            receiver_type: "COOPNAV EMULATOR".into(),
            antenna_type: String::new(),
            comments: Vec::new(),
        }
    }
}

/// Writes a GPS, Galileo or mixed observation log as RINEX 3.04 (C1C, plus D1C and S1C when
/// asked for and present, the same types for every system the log has). The bytes depend only
/// on the log and the options: the PGM / RUN BY / DATE record carries the time of the first
/// observation, not the wall clock.
pub fn write_obs<W: Write>(mut w: W, log: &ObsLog, opt: &ObsWriteOptions) -> io::Result<()> {
    let mut summary = ObsSummary::default();
    for e in &log.epochs {
        summary.add(e)?;
    }
    let body = summary.write_header(&mut w, &log.header, opt)?;
    let mut out = String::with_capacity(4096);
    for e in &log.epochs {
        body.write_epoch(&mut w, e, &mut out)?;
    }
    Ok(())
}

/// What the header of an observation file written by [`write_obs`] needs to know of the
/// epochs that follow it (which systems and observables they carry, the first two epoch
/// times), gathered one epoch at a time: a writer that streams its epochs to a spool keeps
/// this, then writes the header ([`ObsSummary::write_header`]) and the epochs
/// ([`ObsBodyWriter::write_epoch`]) with the same bytes as [`write_obs`].
#[derive(Debug, Clone, PartialEq)]
pub struct ObsSummary {
    epochs: usize,
    first: Option<crate::frames::GpsTime>,
    second: Option<crate::frames::GpsTime>,
    any_doppler: bool,
    any_snr: bool,
    systems: crate::gnss::Systems,
}

impl Default for ObsSummary {
    fn default() -> Self {
        ObsSummary {
            epochs: 0,
            first: None,
            second: None,
            any_doppler: false,
            any_snr: false,
            systems: crate::gnss::Systems {
                gps: false,
                galileo: false,
            },
        }
    }
}

/// Writes the epochs of a file whose header [`ObsSummary::write_header`] wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsBodyWriter {
    with_d: bool,
    with_s: bool,
}

impl ObsSummary {
    /// Counts epoch `e` (the next of the log), refusing what RINEX 3.04 cannot hold: more
    /// than 999 satellites, a PRN outside 1-99, a value that F14.3 cannot hold (the error
    /// names the epoch's index in the log).
    pub fn add(&mut self, e: &ObsEpoch) -> io::Result<()> {
        let i = self.epochs;
        if e.sats.len() > 999 {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("epoch {i}: more than 999 satellites"),
            ));
        }
        for s in &e.sats {
            if !(1..=99).contains(&s.sat.prn) {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    format!("epoch {i}: PRN {} outside 1-99", s.sat.prn),
                ));
            }
            let vals = [Some(s.pseudorange_m), s.doppler_hz, s.snr_dbhz];
            if vals
                .iter()
                .flatten()
                .any(|v| !v.is_finite() || v.abs() >= 1e10)
            {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    format!("epoch {i}: {} has a value that F14.3 cannot hold", s.sat),
                ));
            }
            self.any_doppler |= s.doppler_hz.is_some();
            self.any_snr |= s.snr_dbhz.is_some();
            match s.sat.system {
                System::Gps => self.systems.gps = true,
                System::Galileo => self.systems.galileo = true,
            }
        }
        match i {
            0 => self.first = Some(e.time),
            1 => self.second = Some(e.time),
            _ => {}
        }
        self.epochs += 1;
        Ok(())
    }

    /// Epochs counted.
    pub fn epochs(&self) -> usize {
        self.epochs
    }

    /// Writes the header of the file with `header`'s fields and `opt`; returns the writer of
    /// its epochs.
    pub fn write_header<W: Write>(
        &self,
        mut w: W,
        h: &ObsHeader,
        opt: &ObsWriteOptions,
    ) -> io::Result<ObsBodyWriter> {
        let with_d = opt.doppler && self.any_doppler;
        let with_s = opt.snr && self.any_snr;
        let mut types = vec!["C1C"];
        if with_d {
            types.push("D1C");
        }
        if with_s {
            types.push("S1C");
        }
        let systems = self.systems;
        let mut out = String::with_capacity(4096);
        out += &writer_header_start(
            "OBSERVATION DATA",
            match (systems.gps, systems.galileo) {
                (true, true) => "M (MIXED)",
                (false, true) => "E (GALILEO)",
                _ => "G (GPS)",
            },
            &cut(&opt.run_by, 20),
            self.first,
        );
        for c in &opt.comments {
            out += &header_line(&cut(c, 60), "COMMENT");
        }
        out += &header_line(&cut(&h.marker_name, 60), "MARKER NAME");
        let mtype = if h.marker_type.is_empty() {
            "GROUND_CRAFT"
        } else {
            &h.marker_type
        };
        out += &header_line(&cut(mtype, 20), "MARKER TYPE");
        out += &header_line(
            &format!("{:<20}{:<40}", cut(&opt.observer, 20), cut(&opt.agency, 40)),
            "OBSERVER / AGENCY",
        );
        out += &header_line(
            &format!(
                "{:<20}{:<20}{:<20}",
                "0",
                cut(&opt.receiver_type, 20),
                env!("CARGO_PKG_VERSION")
            ),
            "REC # / TYPE / VERS",
        );
        out += &header_line(
            &format!("{:<20}{:<20}", "0", cut(&opt.antenna_type, 20)),
            "ANT # / TYPE",
        );
        let p = h.approx_position_m.unwrap_or([0.0; 3]);
        out += &header_line(
            &format!("{:14.4}{:14.4}{:14.4}", p[0], p[1], p[2]),
            "APPROX POSITION XYZ",
        );
        out += &header_line(
            &format!("{:14.4}{:14.4}{:14.4}", 0.0, 0.0, 0.0),
            "ANTENNA: DELTA H/E/N",
        );
        for sys in systems
            .iter()
            .chain((!systems.gps && !systems.galileo).then_some(System::Gps))
        {
            let mut st = format!("{}  {:3}", sys.letter(), types.len());
            for t in &types {
                st += &format!(" {t}");
            }
            out += &header_line(&st, "SYS / # / OBS TYPES");
        }
        if with_s {
            out += &header_line("DBHZ", "SIGNAL STRENGTH UNIT");
        }
        let interval = h.interval_s.or_else(|| match (self.first, self.second) {
            (Some(a), Some(b)) => Some(b.diff_s(&a)),
            _ => None,
        });
        if let Some(iv) = interval.filter(|v| v.is_finite() && *v > 0.0) {
            out += &header_line(&format!("{iv:10.3}"), "INTERVAL");
        }
        if let Some(t) = self.first {
            let (y, mo, d, hh, mi, s) = t.to_calendar();
            out += &header_line(
                &format!("{y:6}{mo:6}{d:6}{hh:6}{mi:6}{s:13.7}{:5}{}", "", "GPS"),
                "TIME OF FIRST OBS",
            );
        }
        out += &header_line(&format!("{:6}", 0), "RCV CLOCK OFFS APPL");
        out += &header_line("", "END OF HEADER");
        w.write_all(out.as_bytes())?;
        Ok(ObsBodyWriter { with_d, with_s })
    }
}

impl ObsBodyWriter {
    /// Writes one epoch (`out` is a reusable buffer).
    pub fn write_epoch<W: Write>(
        &self,
        mut w: W,
        e: &ObsEpoch,
        out: &mut String,
    ) -> io::Result<()> {
        out.clear();
        let (y, mo, d, hh, mi, s) = e.time.to_calendar();
        // Round the seconds to the format's 7 decimals, carrying into the minute if needed.
        let (y, mo, d, hh, mi, s) = if format!("{s:.7}").starts_with("60") {
            let t = e.time.add_s(60.0 - s);
            let c = t.to_calendar();
            (c.0, c.1, c.2, c.3, c.4, 0.0)
        } else {
            (y, mo, d, hh, mi, s)
        };
        *out += &format!(
            "> {y:04} {mo:02} {d:02} {hh:02} {mi:02}{s:11.7}  {}{:3}\n",
            e.flag.min(6),
            e.sats.len()
        );
        let mut line = String::with_capacity(128);
        for sat in &e.sats {
            line.clear();
            line += &format!("{}{:14.3}  ", sat.sat, sat.pseudorange_m);
            if self.with_d {
                match sat.doppler_hz {
                    Some(v) => line += &format!("{v:14.3}  "),
                    None => line += &" ".repeat(16),
                }
            }
            if self.with_s {
                match sat.snr_dbhz {
                    Some(v) => line += &format!("{v:14.3}  "),
                    None => line += &" ".repeat(16),
                }
            }
            *out += line.trim_end();
            out.push('\n');
        }
        w.write_all(out.as_bytes())
    }
}

fn cut(s: &str, n: usize) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii() && !c.is_ascii_control() {
                c
            } else {
                '?'
            }
        })
        .take(n)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::GpsTime;

    fn log() -> ObsLog {
        ObsLog {
            header: ObsHeader {
                marker_name: "veh0".into(),
                approx_position_m: Some([1.0, 2.0, 3.0]),
                interval_s: Some(0.1),
                ..Default::default()
            },
            epochs: (0..3)
                .map(|i| ObsEpoch {
                    time: GpsTime::new(2300, 100.0 + 0.1 * i as f64),
                    flag: 0,
                    sats: vec![
                        SatObs {
                            sat: SatId::gps(3),
                            pseudorange_m: 21_000_000.123 + i as f64,
                            doppler_hz: Some(-1234.5),
                            snr_dbhz: Some(45.0),
                        },
                        SatObs {
                            sat: SatId::gps(17),
                            pseudorange_m: 23_456_789.5,
                            doppler_hz: None,
                            snr_dbhz: Some(40.25),
                        },
                    ],
                })
                .collect(),
            zero_pseudoranges: 0,
        }
    }

    #[test]
    fn write_then_read_round_trips() {
        let l = log();
        let mut buf = Vec::new();
        write_obs(&mut buf, &l, &ObsWriteOptions::default()).unwrap();
        let text = String::from_utf8(buf.clone()).unwrap();
        for line in text.lines().take_while(|l| !l.contains("END OF HEADER")) {
            assert!(line.len() <= 80 && line.len() >= 61, "{line}");
        }
        assert!(text.contains("GROUND_CRAFT        "));
        let back = parse_obs(io::Cursor::new(buf), "mem").unwrap();
        assert_eq!(back.header.gps_obs_types, ["C1C", "D1C", "S1C"]);
        assert_eq!(back.header.marker_name, "veh0");
        assert_eq!(back.epochs.len(), 3);
        for (a, b) in l.epochs.iter().zip(&back.epochs) {
            assert!(a.time.diff_s(&b.time).abs() < 1e-7);
            assert_eq!(a.sats.len(), b.sats.len());
            for (x, y) in a.sats.iter().zip(&b.sats) {
                assert_eq!(x.sat, y.sat);
                assert!((x.pseudorange_m - y.pseudorange_m).abs() < 6e-4);
                assert_eq!(x.doppler_hz, y.doppler_hz);
                assert_eq!(x.snr_dbhz, y.snr_dbhz);
            }
        }
    }

    /// A mixed log is written as `M (MIXED)` with C1C, D1C, S1C for both systems and read
    /// back with both.
    #[test]
    fn mixed_gps_galileo_log_round_trips() {
        let mut l = log();
        for e in &mut l.epochs {
            let mut s = e.sats[0];
            s.sat = SatId::galileo(11);
            s.pseudorange_m = 25_000_000.5;
            e.sats.push(s);
        }
        let mut buf = Vec::new();
        write_obs(&mut buf, &l, &ObsWriteOptions::default()).unwrap();
        let text = String::from_utf8(buf.clone()).unwrap();
        assert!(text.contains("OBSERVATION DATA    M (MIXED)"));
        assert!(text.contains("E    3 C1C D1C S1C"), "{text}");
        let back = parse_obs(io::Cursor::new(buf), "mem").unwrap();
        assert_eq!(back.header.galileo_obs_types, ["C1C", "D1C", "S1C"]);
        for (a, b) in l.epochs.iter().zip(&back.epochs) {
            assert_eq!(a.sats, b.sats);
        }
    }

    #[test]
    fn rinex2_continuation_lines_for_satellites_and_types() {
        // 14 satellites (continuation of the satellite list) and 7 types (two lines each).
        let mut s = String::new();
        s += &header_line(
            "     2.11           OBSERVATION DATA    M (MIXED)",
            "RINEX VERSION / TYPE",
        );
        s += &header_line("some comment", "COMMENT");
        s += &header_line(
            "     7    L1    C1    L2    P2    D1    S1    P1",
            "# / TYPES OF OBSERV",
        );
        s += &header_line("", "END OF HEADER");
        let ids: Vec<String> = (1..=14)
            .map(|i| {
                if i == 5 {
                    "R05".to_string()
                } else {
                    format!("G{i:02}")
                }
            })
            .collect();
        s += &format!(" 24  5  3  0  0  0.0000000  0 14{}\n", ids[..12].concat());
        s += &format!("{:32}{}\n", "", ids[12..].concat());
        for i in 1..=14 {
            s += &format!(
                "{:14.3}  {:14.3}  {:14.3}  {:14.3}  {:14.3}  \n",
                1.0,
                2.0e7 + i as f64,
                3.0,
                0.0,
                -100.0
            );
            s += &format!("{:14.3}  {:14.3}\n", 44.0, 0.0);
        }
        let log = parse_obs(io::Cursor::new(s), "v2").unwrap();
        assert_eq!(log.epochs.len(), 1);
        let sats = &log.epochs[0].sats;
        assert_eq!(sats.len(), 13);
        assert_eq!(sats[12].sat, SatId::gps(14));
        assert_eq!(sats[12].pseudorange_m, 2.0e7 + 14.0);
        assert_eq!(sats[0].doppler_hz, Some(-100.0));
        assert_eq!(sats[0].snr_dbhz, Some(44.0));
    }

    #[test]
    fn rinex3_scale_factor_divides_the_values() {
        let mut s = String::new();
        s += &header_line(
            "     3.04           OBSERVATION DATA    G (GPS)",
            "RINEX VERSION / TYPE",
        );
        s += &header_line("G    2 C1C S1C", "SYS / # / OBS TYPES");
        s += &header_line("G   10   1 S1C", "SYS / SCALE FACTOR");
        s += &header_line("", "END OF HEADER");
        s += "> 2024 05 03 00 00  0.0000000  0  1\n";
        s += &format!("G05{:14.3}  {:14.3}\n", 2.1e7, 455.0);
        let log = parse_obs(io::Cursor::new(s), "scaled").unwrap();
        let o = log.epochs[0].sats[0];
        assert_eq!((o.pseudorange_m, o.snr_dbhz), (2.1e7, Some(45.5)));
    }

    /// An exactly zero L1 pseudo-range (RINEX 3 `0.000`, also `-0.000`; RINEX 2 likewise) is
    /// missing, as a blank is, but the reader counts it; a zero Doppler is not a pseudo-range.
    #[test]
    fn zero_pseudo_ranges_are_counted_not_dropped_silently() {
        let mut s = String::new();
        s += &header_line(
            "     3.04           OBSERVATION DATA    G (GPS)",
            "RINEX VERSION / TYPE",
        );
        s += &header_line("G    2 C1C D1C", "SYS / # / OBS TYPES");
        s += &header_line("", "END OF HEADER");
        s += "> 2024 05 03 00 00  0.0000000  0  4\n";
        s += &format!("G05{:14.3}  {:14.3}\n", 2.1e7, 0.0);
        s += &format!("G06{:14.3}  {:14.3}\n", 0.0, 12.0);
        s += &format!("G07{:>14}  {:14.3}\n", "-0.000", 12.0);
        s += &format!("G08{:14}  {:14.3}\n", "", 12.0);
        let log = parse_obs(io::Cursor::new(s), "zeros").unwrap();
        assert_eq!(log.epochs[0].sats.len(), 1);
        assert_eq!(log.epochs[0].sats[0].doppler_hz, None);
        assert_eq!(log.zero_pseudoranges, 2);
        let mut v2 = String::new();
        v2 += &header_line(
            "     2.11           OBSERVATION DATA    G (GPS)",
            "RINEX VERSION / TYPE",
        );
        v2 += &header_line("     2    C1    D1", "# / TYPES OF OBSERV");
        v2 += &header_line("", "END OF HEADER");
        v2 += " 24  5  3  0  0  0.0000000  0  2G05G06\n";
        v2 += &format!("{:14.3}  {:14.3}\n", 2.1e7, 1.0);
        v2 += &format!("{:14.3}  {:14.3}\n", 0.0, 1.0);
        let log = parse_obs(io::Cursor::new(v2), "zeros2").unwrap();
        assert_eq!((log.epochs[0].sats.len(), log.zero_pseudoranges), (1, 1));
    }

    proptest::proptest! {
        /// Whatever a file's bytes are, the reader returns a log or an error, never panics,
        /// and never yields a non-finite value.
        #[test]
        fn reader_never_panics_on_mutated_files(
            edits in proptest::collection::vec((0usize..4000, 0u8..128), 1..8),
            cut in 0usize..4000,
        ) {
            let l = log();
            let mut buf = Vec::new();
            write_obs(&mut buf, &l, &ObsWriteOptions::default()).unwrap();
            for (pos, b) in edits {
                let n = buf.len();
                buf[pos % n] = b;
            }
            buf.truncate(buf.len() - cut % buf.len());
            if let Ok(o) = parse_obs(io::Cursor::new(buf), "fuzz") {
                for e in &o.epochs {
                    for s in &e.sats {
                        proptest::prop_assert!(s.pseudorange_m.is_finite());
                    }
                }
            }
        }
    }
}
