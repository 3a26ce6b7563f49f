//! The GNSS diagnostics of a method's results as CSV, one pair of files per vehicle
//! (`--outputs ...,diagnostics`; the values are [`crate::estimate::diagnostics`]'s):
//!
//! `VEHICLE.diagnostics.csv`, one row per satellite and epoch (as RTKLIB's solution status
//! `$SAT` lines, one file per receiver), [`DIAGNOSTICS_CSV_HEADER`]:
//!
//! | column | meaning |
//! | --- | --- |
//! | `gps_week`, `gps_tow_s` | epoch |
//! | `sat` | satellite (`G05`) |
//! | `azimuth_deg`, `elevation_deg` | at the estimate (azimuth clockwise from north) |
//! | `snr_dbhz` | C/N0 from the log's `S1C` (empty where not recorded) |
//! | `residual_m` | corrected pseudo-range minus range, receiver clock and common bias of the estimate |
//! | `used_share` | share of the estimate that used the pseudo-range (particle filters: weight share of the particles whose gate accepted it) |
//! | `status` | `used` (share at least 0.5), `rejected`, or `masked` (below the elevation mask) |
//!
//! `VEHICLE.dop.csv`, one row per epoch with an estimate, [`DOP_CSV_HEADER`]: `gps_week`,
//! `gps_tow_s`, `sats_in_view`, `sats_used`, `sats_rejected`, `sats_masked`, `gdop`, `pdop`,
//! `hdop`, `vdop` (the DOPs of the used satellites, empty with fewer than four).
//!
//! Angles are written to 1e-4 deg, C/N0 to 0.01 dB-Hz, residuals to 0.1 mm, shares and DOPs
//! to 1e-4; times exactly, as in `estimates.csv`.
use super::csv::{fixed, Row, TableReader, METRE_DECIMALS};
use super::sink::Sink;
use super::{vehicle_file_stem, OutputError};
use crate::estimate::diagnostics::{Dop, EpochDiagnostics, SatDiagnostics, SatStatus};
use crate::estimate::{CommonBiasEstimate, VehicleEstimate};
use crate::frames::GpsTime;
use crate::gnss::SatId;
use crate::util::AtomicFile;
use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Header line of `VEHICLE.diagnostics.csv`.
pub const DIAGNOSTICS_CSV_HEADER: &str =
    "gps_week,gps_tow_s,sat,azimuth_deg,elevation_deg,snr_dbhz,residual_m,used_share,status";
/// Header line of `VEHICLE.dop.csv`.
pub const DOP_CSV_HEADER: &str =
    "gps_week,gps_tow_s,sats_in_view,sats_used,sats_rejected,sats_masked,gdop,pdop,hdop,vdop";

/// Decimal places of angles (deg).
const ANGLE_DECIMALS: usize = 4;
/// Decimal places of C/N0 (dB-Hz).
const SNR_DECIMALS: usize = 2;
/// Decimal places of used shares and DOPs.
const RATIO_DECIMALS: usize = 4;

/// The file names of a vehicle's diagnostics: (`STEM.diagnostics.csv`, `STEM.dop.csv`).
pub fn diagnostics_file_names(vehicle: &str) -> (String, String) {
    let stem = vehicle_file_stem(vehicle);
    (format!("{stem}.diagnostics.csv"), format!("{stem}.dop.csv"))
}

/// Writes one epoch's rows: its satellites into `sats`, its DOP row into `dop`.
pub fn format_diagnostics_rows<W: Write>(
    sats: &mut W,
    dop: &mut W,
    d: &EpochDiagnostics,
) -> std::io::Result<()> {
    for s in &d.sats {
        writeln!(
            sats,
            "{},{},{},{},{},{},{},{},{}",
            d.time.week,
            d.time.tow_s,
            s.sat,
            fixed(s.azimuth_deg, ANGLE_DECIMALS),
            fixed(s.elevation_deg, ANGLE_DECIMALS),
            s.snr_dbhz
                .map(|v| fixed(v, SNR_DECIMALS))
                .unwrap_or_default(),
            fixed(s.residual_m, METRE_DECIMALS),
            fixed(s.used_share, RATIO_DECIMALS),
            s.status.as_str()
        )?;
    }
    let r = |v: Option<f64>| v.map(|v| fixed(v, RATIO_DECIMALS)).unwrap_or_default();
    writeln!(
        dop,
        "{},{},{},{},{},{},{},{},{},{}",
        d.time.week,
        d.time.tow_s,
        d.in_view(),
        d.count(SatStatus::Used),
        d.count(SatStatus::Rejected),
        d.count(SatStatus::Masked),
        r(d.dop.map(|p| p.gdop)),
        r(d.dop.map(|p| p.pdop)),
        r(d.dop.map(|p| p.hdop)),
        r(d.dop.map(|p| p.vdop)),
    )
}

/// One vehicle's two open tables.
struct Open {
    sats: (PathBuf, AtomicFile),
    dop: (PathBuf, AtomicFile),
}

/// Per vehicle: `VEHICLE.diagnostics.csv` and `VEHICLE.dop.csv`, row by row as the
/// diagnostics come (a vehicle without diagnostics gets no files).
pub struct DiagnosticsSink {
    dir: PathBuf,
    open: HashMap<String, Open>,
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

impl DiagnosticsSink {
    /// Tables in `dir`.
    pub fn new(dir: &Path) -> DiagnosticsSink {
        DiagnosticsSink {
            dir: dir.to_path_buf(),
            open: HashMap::new(),
        }
    }

    fn close(o: Open) -> Result<Vec<PathBuf>, OutputError> {
        let mut out = Vec::new();
        for (p, f) in [o.sats, o.dop] {
            f.commit().map_err(io_err(&p))?;
            out.push(p);
        }
        Ok(out)
    }
}

impl Sink for DiagnosticsSink {
    fn epoch(
        &mut self,
        _estimates: &[VehicleEstimate],
        _biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        Ok(())
    }

    fn diagnostics(&mut self, diagnostics: &[EpochDiagnostics]) -> Result<(), OutputError> {
        for d in diagnostics {
            if !self.open.contains_key(&d.vehicle) {
                let (a, b) = diagnostics_file_names(&d.vehicle);
                let create = |name: &str, header: &str| {
                    let p = self.dir.join(name);
                    let mut f = AtomicFile::create(&p).map_err(io_err(&p))?;
                    writeln!(f, "{header}").map_err(io_err(&p))?;
                    Ok::<_, OutputError>((p, f))
                };
                let o = Open {
                    sats: create(&a, DIAGNOSTICS_CSV_HEADER)?,
                    dop: create(&b, DOP_CSV_HEADER)?,
                };
                self.open.insert(d.vehicle.clone(), o);
            }
            let o = self.open.get_mut(&d.vehicle).expect("opened above");
            let finite = d.sats.iter().all(|s| {
                [s.azimuth_deg, s.elevation_deg, s.residual_m, s.used_share]
                    .iter()
                    .all(|v| v.is_finite())
            });
            if !finite {
                return Err(OutputError::NonFinite {
                    path: o.sats.0.clone(),
                    vehicle: d.vehicle.clone(),
                    week: d.time.week,
                    tow_s: d.time.tow_s,
                    what: "diagnostics",
                });
            }
            let (sp, sf) = &mut o.sats;
            let (_, df) = &mut o.dop;
            format_diagnostics_rows(sf.writer(), df.writer(), d).map_err(io_err(sp))?;
        }
        Ok(())
    }

    fn vehicle_done(&mut self, vehicle: &str) -> Result<Vec<PathBuf>, OutputError> {
        match self.open.remove(vehicle) {
            Some(o) => Self::close(o),
            None => Ok(Vec::new()),
        }
    }

    fn finish(mut self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError> {
        let open: BTreeMap<String, Open> = std::mem::take(&mut self.open).into_iter().collect();
        let mut out = Vec::new();
        for (v, o) in open {
            for p in Self::close(o)? {
                out.push((Some(v.clone()), p));
            }
        }
        Ok(out)
    }
}

fn time_key(t: &GpsTime) -> (i32, u64) {
    (t.week, t.tow_s.to_bits())
}

fn sat_row(r: &Row) -> Result<(GpsTime, SatDiagnostics), OutputError> {
    let time = GpsTime::new(r.num("gps_week", "an integer week")?, r.f64("gps_tow_s")?);
    let sat = r.text("sat");
    let sat = SatId::parse(sat)
        .ok_or_else(|| r.err("sat", format!("{sat:?} is not a satellite (G01, E05)")))?;
    let status = match r.text("status") {
        "used" => SatStatus::Used,
        "rejected" => SatStatus::Rejected,
        "masked" => SatStatus::Masked,
        t => return Err(r.err("status", format!("{t:?} is not used, rejected or masked"))),
    };
    Ok((
        time,
        SatDiagnostics {
            sat,
            azimuth_deg: r.f64("azimuth_deg")?,
            elevation_deg: r.f64("elevation_deg")?,
            snr_dbhz: r.opt_f64("snr_dbhz")?,
            residual_m: r.f64("residual_m")?,
            used_share: r.f64("used_share")?,
            status,
        },
    ))
}

fn dop_row(r: &Row) -> Result<(GpsTime, Option<Dop>), OutputError> {
    let time = GpsTime::new(r.num("gps_week", "an integer week")?, r.f64("gps_tow_s")?);
    let v = [
        r.opt_f64("gdop")?,
        r.opt_f64("pdop")?,
        r.opt_f64("hdop")?,
        r.opt_f64("vdop")?,
    ];
    let dop = match v {
        [Some(gdop), Some(pdop), Some(hdop), Some(vdop)] => Some(Dop {
            gdop,
            pdop,
            hdop,
            vdop,
        }),
        _ => None,
    };
    Ok((time, dop))
}

/// Reads one vehicle's diagnostics back from `dir` (its `VEHICLE.dop.csv` gives the epochs,
/// its `VEHICLE.diagnostics.csv` their satellites), in file order.
pub fn read_vehicle_diagnostics(
    dir: &Path,
    vehicle: &str,
) -> Result<Vec<EpochDiagnostics>, OutputError> {
    let (a, b) = diagnostics_file_names(vehicle);
    let mut dops = TableReader::open(&dir.join(&b), DOP_CSV_HEADER)?;
    let mut out = Vec::new();
    let mut index: HashMap<(i32, u64), usize> = HashMap::new();
    while let Some((_, (time, dop))) = dops.next_with(dop_row)? {
        index.insert(time_key(&time), out.len());
        out.push(EpochDiagnostics {
            vehicle: vehicle.to_string(),
            time,
            sats: Vec::new(),
            dop,
        });
    }
    let path = dir.join(&a);
    let mut sats = TableReader::open(&path, DIAGNOSTICS_CSV_HEADER)?;
    while let Some((line, (time, s))) = sats.next_with(sat_row)? {
        let Some(&i) = index.get(&time_key(&time)) else {
            return Err(OutputError::Parse {
                path: path.clone(),
                line,
                column: "gps_tow_s".into(),
                message: format!("epoch {} {} s has no row in {b}", time.week, time.tow_s),
            });
        };
        out[i].sats.push(s);
    }
    Ok(out)
}

/// The vehicles with diagnostics in a results directory (from its `*.dop.csv` files), sorted.
pub fn vehicles_with_diagnostics(dir: &Path) -> Result<Vec<String>, OutputError> {
    let rd = std::fs::read_dir(dir).map_err(io_err(dir))?;
    let mut out = Vec::new();
    for e in rd {
        let e = e.map_err(io_err(dir))?;
        let name = e.file_name().to_string_lossy().into_owned();
        if let Some(stem) = name.strip_suffix(".dop.csv") {
            if !stem.starts_with('.') {
                out.push(stem.to_string());
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> EpochDiagnostics {
        EpochDiagnostics {
            vehicle: "car 1".into(),
            time: GpsTime::new(2312, 1000.1),
            sats: vec![
                SatDiagnostics {
                    sat: SatId::gps(5),
                    azimuth_deg: 359.99999,
                    elevation_deg: 45.25,
                    snr_dbhz: Some(44.123),
                    residual_m: -1.23456,
                    used_share: 1.0,
                    status: SatStatus::Used,
                },
                // Galileo E05 beside GPS G05: two satellites.
                SatDiagnostics {
                    sat: SatId::galileo(5),
                    azimuth_deg: 10.0,
                    elevation_deg: 5.0,
                    snr_dbhz: None,
                    residual_m: 30.0,
                    used_share: 0.0,
                    status: SatStatus::Masked,
                },
            ],
            dop: None,
        }
    }

    /// Written and read back: the values at the stated resolution, the epochs and their
    /// satellites; a vehicle's files appear when it is done.
    #[test]
    fn diagnostics_tables_read_back() {
        let dir = tempfile::tempdir().unwrap();
        let mut sink: Box<dyn Sink> = Box::new(DiagnosticsSink::new(dir.path()));
        let mut d = sample();
        sink.diagnostics(std::slice::from_ref(&d)).unwrap();
        d.time = d.time.add_s(0.1);
        d.sats.truncate(1);
        d.dop = Some(Dop {
            gdop: 2.0,
            pdop: 1.5,
            hdop: 1.0,
            vdop: 1.1,
        });
        sink.diagnostics(std::slice::from_ref(&d)).unwrap();
        let files = sink.vehicle_done("car 1").unwrap();
        assert_eq!(files.len(), 2);
        assert!(sink.finish().unwrap().is_empty());
        let text = std::fs::read_to_string(dir.path().join("car_1.diagnostics.csv")).unwrap();
        assert!(
            text.contains("2312,1000.1,G05,360,45.25,44.12,-1.2346,1,used\n"),
            "{text}"
        );
        assert!(text.contains(",E05,10,5,,30,0,masked\n"), "{text}");
        let back = read_vehicle_diagnostics(dir.path(), "car 1").unwrap();
        assert_eq!(back.len(), 2);
        assert_eq!(back[0].sats.len(), 2);
        assert_eq!(back[0].sats[1].sat, SatId::galileo(5), "E05 is not G05");
        assert_eq!(back[0].dop, None);
        assert_eq!(back[1].dop, d.dop);
        assert_eq!(back[1].sats[0].status, SatStatus::Used);
        assert_eq!(
            vehicles_with_diagnostics(dir.path()).unwrap(),
            ["car_1".to_string()]
        );
    }
}
