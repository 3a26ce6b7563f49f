//! RINEX navigation files: reader (2.1x GPS, 3.0x GPS, Galileo or mixed; GPS LNAV and
//! Galileo I/NAV and F/NAV records kept) and RINEX 3.04 writer (GPS, Galileo or mixed).
use super::{
    check_version, epoch_time, fortran_exp, full_year, header_line, opt_f64, req_f64, req_i64,
    writer_header_start, Line, Lines, RinexError,
};
use crate::frames::{GpsTime, SECONDS_PER_WEEK};
use crate::gnss::{Ephemeris, NavData, SatId, System, Systems};
use std::io::{self, BufRead, Write};
use std::path::Path;

/// Largest GPS week accepted in an ephemeris (the epochs' years stop at 2200, week 11500);
/// beyond it the week arithmetic would overflow.
const MAX_GPS_WEEK: f64 = 20000.0;

/// Reads a RINEX 2.1x or 3.0x navigation file (`.gz` decompressed on the fly).
pub fn read_nav(path: impl AsRef<Path>) -> Result<NavData, RinexError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let reader = crate::util::open_maybe_gz(path).map_err(|source| RinexError::Io {
        path: name.clone(),
        source,
    })?;
    parse_nav(reader, &name)
}

/// Parses a RINEX navigation file from a reader; `name` is used in error messages.
///
/// RINEX 2 files must be GPS navigation files (type `N`); GLONASS (`G`) and other 2.x
/// navigation types are rejected. RINEX 3 files may be mixed: GPS and Galileo records are
/// kept (Galileo in the RINEX 3.04 layout: data sources in place of the L2 codes, SISA, BGD
/// E5a/E1 and E5b/E1 in place of TGD and IODC, the GAL week continuous with GPS weeks),
/// records of other systems skipped.
pub fn parse_nav<R: BufRead>(reader: R, name: &str) -> Result<NavData, RinexError> {
    let mut lines = Lines::new(reader, name);
    let first = lines.expect_line("the header line 'RINEX VERSION / TYPE'")?;
    let (_, major) = check_version(&lines, &first)?;
    let ftype = first.field(20, 21);
    if ftype != "N" {
        return Err(lines.err(
            &first,
            20,
            "file type 'N' (GPS or GNSS navigation data)",
            &format!("'{ftype}'"),
        ));
    }
    let mut nav = NavData::default();
    loop {
        let line = lines.expect_line("a header record or 'END OF HEADER'")?;
        if looks_like_record(&line, major) {
            return Err(lines.err(
                &line,
                0,
                "'END OF HEADER' before the first ephemeris record",
                "an ephemeris record",
            ));
        }
        match line.label() {
            "END OF HEADER" => break,
            "" => {
                return Err(lines.err(
                    &line,
                    60,
                    "a header label in columns 61-80 (or 'END OF HEADER')",
                    "a blank label",
                ))
            }
            "ION ALPHA" if major == 2 => nav.iono_alpha = Some(four(&lines, &line, 2, 12)?),
            "ION BETA" if major == 2 => nav.iono_beta = Some(four(&lines, &line, 2, 12)?),
            "IONOSPHERIC CORR" if major == 3 => match line.field(0, 4) {
                "GPSA" => nav.iono_alpha = Some(four(&lines, &line, 5, 12)?),
                "GPSB" => nav.iono_beta = Some(four(&lines, &line, 5, 12)?),
                "GAL " => {
                    let c = four(&lines, &line, 5, 12)?;
                    nav.iono_gal = Some([c[0], c[1], c[2]]);
                }
                _ => {}
            },
            "LEAP SECONDS" => {
                nav.leap_seconds = Some(req_i64(&lines, &line, 0, 6, "leap seconds")? as i32)
            }
            _ => {}
        }
    }
    while let Some(line) = lines.next_line()? {
        if line.text.trim().is_empty() {
            continue;
        }
        if major == 3 {
            let sys = line.field(0, 1);
            if sys == " " {
                return Err(lines.err(
                    &line,
                    0,
                    "the first line of an ephemeris record (satellite id in columns 1-3)",
                    "a continuation line",
                ));
            }
            let Some(system) = sys.chars().next().and_then(System::from_letter) else {
                // Another system: skip its continuation lines (they start with blanks).
                while let Some(next) = lines.peek()? {
                    if next.starts_with(' ') || next.trim().is_empty() {
                        lines.next_line()?;
                    } else {
                        break;
                    }
                }
                continue;
            };
            nav.ephemerides
                .push(record(&mut lines, &line, system, true)?);
        } else {
            nav.ephemerides
                .push(record(&mut lines, &line, System::Gps, false)?);
        }
    }
    Ok(nav)
}

/// Whether a line inside the header is in fact the first line of an ephemeris record (its
/// epoch and first clock parameter where the format puts them).
fn looks_like_record(line: &Line, major: u8) -> bool {
    let num = |a: usize, b: usize| {
        let t = line.field(a, b).trim().replace(['D', 'd'], "E");
        !t.is_empty() && t.parse::<f64>().is_ok()
    };
    if major == 3 {
        "GRECJSI".contains(line.field(0, 1))
            && !line.field(0, 1).is_empty()
            && num(1, 3)
            && num(4, 8)
            && num(23, 42)
    } else {
        num(0, 2) && num(2, 5) && num(22, 41)
    }
}

fn four<R: BufRead>(
    lines: &Lines<R>,
    line: &Line,
    start: usize,
    width: usize,
) -> Result<[f64; 4], RinexError> {
    let mut out = [0.0; 4];
    for (k, o) in out.iter_mut().enumerate() {
        let a = start + width * k;
        *o = opt_f64(lines, line, a, a + width, "an ionosphere coefficient")?.unwrap_or(0.0);
    }
    Ok(out)
}

/// Reads one GPS or Galileo ephemeris record (first line already read).
fn record<R: BufRead>(
    lines: &mut Lines<R>,
    first: &Line,
    system: System,
    v3: bool,
) -> Result<Ephemeris, RinexError> {
    let what_sat = format!("a {} satellite number", system.name());
    let (prn, toc, data_col, orbit_col) = if v3 {
        let prn = req_i64(lines, first, 1, 3, &what_sat)?;
        let y = req_i64(lines, first, 4, 8, "year")?;
        let mo = req_i64(lines, first, 9, 11, "month")?;
        let d = req_i64(lines, first, 12, 14, "day")?;
        let h = req_i64(lines, first, 15, 17, "hour")?;
        let mi = req_i64(lines, first, 18, 20, "minute")?;
        let s = req_i64(lines, first, 21, 23, "second")?;
        let t = epoch_time(lines, first, 4, y, mo, d, h, mi, s as f64)?;
        (prn, t, 23, 4)
    } else {
        let prn = req_i64(lines, first, 0, 2, &what_sat)?;
        let y = full_year(req_i64(lines, first, 2, 5, "year")?);
        let mo = req_i64(lines, first, 5, 8, "month")?;
        let d = req_i64(lines, first, 8, 11, "day")?;
        let h = req_i64(lines, first, 11, 14, "hour")?;
        let mi = req_i64(lines, first, 14, 17, "minute")?;
        let s = req_f64(lines, first, 17, 22, "second")?;
        let t = epoch_time(lines, first, 2, y, mo, d, h, mi, s)?;
        (prn, t, 22, 3)
    };
    if !(1..=99).contains(&prn) {
        return Err(lines.err(first, 0, &format!("{what_sat} 1-99"), &prn.to_string()));
    }
    let mut v = [0.0f64; 29];
    for (k, slot) in v.iter_mut().take(3).enumerate() {
        let a = data_col + 19 * k;
        *slot = req_f64(lines, first, a, a + 19, "a clock parameter (D19.12)")?;
    }
    for orbit in 0..7 {
        let l = lines.expect_line(&format!(
            "BROADCAST ORBIT - {} of the ephemeris record of line {}",
            orbit + 1,
            first.no
        ))?;
        if !l.text.starts_with("   ") || l.field(0, orbit_col).trim() != "" {
            return Err(lines.err(
                &l,
                0,
                &format!(
                    "BROADCAST ORBIT - {} (a line starting with {orbit_col} blanks)",
                    orbit + 1
                ),
                &format!("'{}'", l.field(0, 12).trim_end()),
            ));
        }
        for k in 0..4 {
            let a = orbit_col + 19 * k;
            let idx = 3 + orbit * 4 + k;
            if idx >= v.len() {
                break;
            }
            let val = opt_f64(lines, &l, a, a + 19, "an orbit parameter (D19.12)")?;
            // The first six orbit lines are required; spare and trailing fields may be blank
            // (Galileo's fourth field of BROADCAST ORBIT - 5 is a spare).
            let spare = system == System::Galileo && idx == 22;
            if val.is_none() && orbit < 5 && !spare {
                return Err(lines.err(
                    &l,
                    a,
                    &format!(
                        "an orbit parameter (D19.12) in columns {}-{}",
                        a + 1,
                        a + 19
                    ),
                    "a blank field",
                ));
            }
            if idx == 21 && val.is_some_and(|w| !(0.0..=MAX_GPS_WEEK).contains(&w)) {
                return Err(lines.err(
                    &l,
                    a,
                    &format!(
                        "a {} week 0-20000 (BROADCAST ORBIT - 5, field 3)",
                        if system == System::Gps { "GPS" } else { "GAL" }
                    ),
                    &format!("'{}'", l.field(a, a + 19).trim()),
                ));
            }
            v[idx] = val.unwrap_or(0.0);
        }
    }
    let week = v[21] as i32;
    let toe_s = v[11];
    // Week of toe: the broadcast week, shifted if toe and toc sit on different sides of a
    // week boundary.
    let mut toe_week = week;
    let dt = GpsTime {
        week: toe_week,
        tow_s: toe_s,
    }
    .diff_s(&toc);
    if dt > SECONDS_PER_WEEK / 2.0 {
        toe_week -= 1;
    } else if dt < -SECONDS_PER_WEEK / 2.0 {
        toe_week += 1;
    }
    Ok(Ephemeris {
        sat: SatId {
            system,
            prn: prn as u8,
        },
        toc,
        af0_s: v[0],
        af1: v[1],
        af2: v[2],
        iode: v[3],
        crs_m: v[4],
        delta_n_rad_s: v[5],
        m0_rad: v[6],
        cuc_rad: v[7],
        e: v[8],
        cus_rad: v[9],
        sqrt_a: v[10],
        toe_s,
        cic_rad: v[12],
        omega0_rad: v[13],
        cis_rad: v[14],
        i0_rad: v[15],
        crc_m: v[16],
        omega_rad: v[17],
        omega_dot_rad_s: v[18],
        idot_rad_s: v[19],
        codes_l2: v[20],
        week: toe_week,
        l2p_flag: v[22],
        sv_accuracy_m: v[23],
        sv_health: v[24],
        tgd_s: v[25],
        iodc: v[26],
        transmission_time_s: v[27],
        fit_interval_h: v[28],
    })
}

/// Writes navigation data as RINEX 3.04: a GPS, Galileo or mixed file after the systems of
/// its ephemerides (IONOSPHERIC CORR GPSA/GPSB and GAL, and LEAP SECONDS when the data has
/// them; Galileo records with the spare of BROADCAST ORBIT - 5 written as zero and the
/// trailing ones left out). The PGM / RUN BY / DATE record
/// carries the first ephemeris's time of clock, so the bytes depend only on the data.
pub fn write_nav<W: Write>(mut w: W, nav: &NavData) -> io::Result<()> {
    let bad = |what: &str| io::Error::new(io::ErrorKind::InvalidInput, what.to_string());
    let mut out = String::with_capacity(4096);
    let first = nav
        .ephemerides
        .iter()
        .map(|e| e.toc)
        .min_by(|a, b| a.diff_s(b).total_cmp(&0.0));
    let system = match nav.systems() {
        Systems {
            gps: false,
            galileo: true,
        } => "E: GALILEO",
        Systems::ALL => "M: MIXED",
        _ => "G: GPS",
    };
    out += &writer_header_start("N: GNSS NAV DATA", system, "coopnav", first);
    for (name, c) in [("GPSA", nav.iono_alpha), ("GPSB", nav.iono_beta)] {
        if let Some(c) = c {
            if c.iter().any(|v| !v.is_finite()) {
                return Err(bad("non-finite ionosphere coefficient"));
            }
            let mut s = format!("{name} ");
            for v in c {
                s += &fortran_exp(v, 12, 4);
            }
            out += &header_line(&s, "IONOSPHERIC CORR");
        }
    }
    if let Some(c) = nav.iono_gal {
        if c.iter().any(|v| !v.is_finite()) {
            return Err(bad("non-finite ionosphere coefficient"));
        }
        let mut s = "GAL  ".to_string();
        for v in c.into_iter().chain([0.0]) {
            s += &fortran_exp(v, 12, 4);
        }
        out += &header_line(&s, "IONOSPHERIC CORR");
    }
    if let Some(ls) = nav.leap_seconds {
        out += &header_line(&format!("{ls:6}"), "LEAP SECONDS");
    }
    out += &header_line("", "END OF HEADER");
    let mut ephs: Vec<&Ephemeris> = nav.ephemerides.iter().collect();
    ephs.sort_by(|a, b| a.toc.diff_s(&b.toc).total_cmp(&0.0).then(a.sat.cmp(&b.sat)));
    for e in ephs {
        let (y, mo, d, hh, mi, s) = e.toc.to_calendar();
        let vals = [
            e.af0_s,
            e.af1,
            e.af2,
            e.iode,
            e.crs_m,
            e.delta_n_rad_s,
            e.m0_rad,
            e.cuc_rad,
            e.e,
            e.cus_rad,
            e.sqrt_a,
            e.toe_s,
            e.cic_rad,
            e.omega0_rad,
            e.cis_rad,
            e.i0_rad,
            e.crc_m,
            e.omega_rad,
            e.omega_dot_rad_s,
            e.idot_rad_s,
            e.codes_l2,
            e.week as f64,
            e.l2p_flag,
            e.sv_accuracy_m,
            e.sv_health,
            e.tgd_s,
            e.iodc,
            e.transmission_time_s,
            e.fit_interval_h,
        ];
        if vals.iter().any(|v| !v.is_finite()) || e.sat.prn == 0 || e.sat.prn > 99 {
            return Err(bad(&format!(
                "ephemeris of {} has a non-finite value or bad PRN",
                e.sat
            )));
        }
        if s.fract() > 1e-6 && (1.0 - s.fract()) > 1e-6 {
            return Err(bad(&format!(
                "{}: time of clock must be a whole second",
                e.sat
            )));
        }
        out += &format!(
            "{} {y:04} {mo:02} {d:02} {hh:02} {mi:02} {:02}",
            e.sat,
            s.round() as u32
        );
        for v in &vals[..3] {
            out += &fortran_exp(*v, 19, 12);
        }
        out.push('\n');
        let galileo = e.sat.system == System::Galileo;
        for (k, chunk) in vals[3..].chunks(4).enumerate() {
            out += "    ";
            for (j, v) in chunk.iter().enumerate() {
                // Galileo's trailing spare (BROADCAST ORBIT - 7 field 2) is left out; the spare
                // of BROADCAST ORBIT - 5 is written as 0 (georinex cannot read it blank).
                if galileo && 3 + 4 * k + j == 28 {
                    continue;
                }
                out += &fortran_exp(*v, 19, 12);
            }
            out.push('\n');
        }
    }
    w.write_all(out.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eph(prn: u8) -> Ephemeris {
        Ephemeris {
            sat: SatId::gps(prn),
            toc: GpsTime::new(2312, 439_200.0),
            af0_s: -2.202996984124e-05,
            af1: -2.046363078989e-12,
            iode: 42.0,
            crs_m: -9.5625,
            delta_n_rad_s: 4.543403536708e-09,
            m0_rad: 1.651359513615,
            e: 1.256587530952e-02,
            sqrt_a: 5.153678092957e+03,
            toe_s: 439_200.0,
            i0_rad: 0.9623,
            week: 2312,
            sv_accuracy_m: 2.0,
            tgd_s: 1.862645149231e-09,
            iodc: 42.0,
            transmission_time_s: 432_018.0,
            fit_interval_h: 4.0,
            ..Default::default()
        }
    }

    #[test]
    fn write_then_read_round_trips() {
        let nav = NavData {
            ephemerides: vec![eph(27), eph(3)],
            iono_alpha: Some([1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07]),
            iono_beta: Some([1.2083e+05, 9.8304e+04, -1.9661e+05, -6.5536e+04]),
            iono_gal: None,
            leap_seconds: Some(18),
        };
        let mut buf = Vec::new();
        write_nav(&mut buf, &nav).unwrap();
        let back = parse_nav(io::Cursor::new(buf), "mem").unwrap();
        assert_eq!(back.iono_alpha, nav.iono_alpha);
        assert_eq!(back.iono_beta, nav.iono_beta);
        assert_eq!(back.leap_seconds, Some(18));
        assert_eq!(back.ephemerides.len(), 2);
        assert_eq!(back.ephemerides[0], eph(3));
        assert_eq!(back.ephemerides[1], eph(27));
    }

    /// A mixed file: GPS and Galileo records and the GAL ionosphere line round-trip; the
    /// Galileo record is written in the RINEX 3.04 layout (data sources, GAL week, SISA, two
    /// BGDs, spare as 0, no fit interval).
    #[test]
    fn mixed_gps_galileo_file_round_trips() {
        let gal = Ephemeris {
            sat: SatId::galileo(8),
            codes_l2: 513.0,
            sv_accuracy_m: 3.12,
            tgd_s: -5.587935447693e-9,
            iodc: -4.423782229424e-9,
            fit_interval_h: 0.0,
            l2p_flag: 0.0,
            ..eph(8)
        };
        let nav = NavData {
            ephemerides: vec![eph(27), gal],
            iono_alpha: Some([1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07]),
            iono_beta: Some([1.2083e+05, 9.8304e+04, -1.9661e+05, -6.5536e+04]),
            iono_gal: Some([139.5, -5.8594e-2, 1.4221e-2]),
            leap_seconds: Some(18),
        };
        let mut buf = Vec::new();
        write_nav(&mut buf, &nav).unwrap();
        let text = String::from_utf8(buf.clone()).unwrap();
        assert!(text.contains("N: GNSS NAV DATA    M: MIXED"), "{text}");
        assert!(text.contains("GAL    1.3950E+02 -5.8594E-02  1.4221E-02  0.0000E+00"));
        let e08 = text.lines().position(|l| l.starts_with("E08")).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[e08 + 7].trim(), "4.320180000000E+05");
        let back = parse_nav(io::Cursor::new(buf), "mem").unwrap();
        assert_eq!(back.iono_gal, nav.iono_gal);
        assert_eq!(back.systems(), Systems::ALL);
        assert_eq!(back.ephemerides[0], eph(27));
        assert_eq!(back.ephemerides[1], gal);
    }

    proptest::proptest! {
        /// Mutated navigation files give data or an error, never a panic.
        #[test]
        fn reader_never_panics_on_mutated_files(
            edits in proptest::collection::vec((0usize..4000, 0u8..128), 1..8),
            cut in 0usize..4000,
        ) {
            let nav = NavData {
                ephemerides: vec![eph(27), eph(3)],
                iono_alpha: Some([1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07]),
                iono_beta: None,
                iono_gal: None,
                leap_seconds: Some(18),
            };
            let mut buf = Vec::new();
            write_nav(&mut buf, &nav).unwrap();
            for (pos, b) in edits {
                let n = buf.len();
                buf[pos % n] = b;
            }
            buf.truncate(buf.len() - cut % buf.len());
            let _ = parse_nav(io::Cursor::new(buf), "fuzz");
        }
    }
}
