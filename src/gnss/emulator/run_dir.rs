//! An emulated run on disk:
//!
//! ```text
//! DIR/obs/VEHICLE.obs   one RINEX 3.04 observation file per vehicle
//! DIR/nav.rnx           the RINEX 3 navigation file the logs were made with
//! DIR/truth/*.csv       ground truth (see crate::gnss::truth; receivers.csv only with Galileo)
//! DIR/manifest.json     scenario, inputs, seed, complete configuration, coopnav version
//! ```
//!
//! Every file is written atomically (temporary file + rename); `manifest.json` last, so a run
//! directory with a manifest is complete. [`RunDirWriter`] writes it while the emulator runs
//! (a [`RunSink`]): each vehicle's epochs go to a spool beside the output until the vehicle
//! ends, then into its RINEX file and the truth, so memory holds the vehicles on the road, not
//! the run; [`write_run_dir`] writes an [`EmulatedRun`] held in memory through it.
use super::{EmulateError, EmulatedRun, Manifest, RunSink, VehicleSink};
use crate::frames::GpsTime;
use crate::gnss::rinex::{write_nav, ObsSummary, ObsWriteOptions};
use crate::gnss::truth::{
    push_receiver_row, push_sample_row, receivers_header, vehicles_header, TruthCommonBias,
    TruthError, TruthFormat, TruthMultipath, TruthReceiver, TruthSample, COMMON_BIAS_CSV,
    MULTIPATH_CSV, RECEIVERS_CSV, VEHICLES_CSV,
};
use crate::gnss::{NavData, ObsEpoch, ObsHeader, SatId, SatObs, System};
use crate::util::{AtomicFile, Spool};
use std::collections::BTreeMap;
use std::io::{self, BufRead, Read, Write};
use std::path::{Path, PathBuf};

/// Errors writing a run directory.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// A file could not be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// The truth could not be written.
    #[error(transparent)]
    Truth(#[from] TruthError),
}

/// A file name for a vehicle id: characters other than ASCII letters, digits, `.`, `-` and
/// `_` become `_`; a name that collides with an earlier one gets `-2`, `-3`, ...
pub fn obs_file_names(ids: &[&str]) -> Vec<String> {
    let mut namer = ObsFileNamer::default();
    ids.iter().map(|id| namer.name(id)).collect()
}

/// [`obs_file_names`] one vehicle at a time.
#[derive(Debug, Default)]
pub struct ObsFileNamer {
    used: std::collections::HashSet<String>,
}

impl ObsFileNamer {
    /// The name of the next vehicle's file.
    pub fn name(&mut self, id: &str) -> String {
        let base: String = id
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let base = if base.is_empty() || base.starts_with('.') {
            format!("_{base}")
        } else {
            base
        };
        let mut name = format!("{base}.obs");
        let mut n = 2;
        while !self.used.insert(name.to_ascii_lowercase()) {
            name = format!("{base}-{n}.obs");
            n += 1;
        }
        name
    }
}

fn io_at(p: &Path) -> impl Fn(io::Error) -> RunDirError + '_ {
    move |source| RunDirError::Io {
        path: p.to_path_buf(),
        source,
    }
}

fn atomic(
    path: &Path,
    f: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), RunDirError> {
    let mut file = AtomicFile::create(path).map_err(io_at(path))?;
    f(&mut file).map_err(io_at(path))?;
    file.commit().map_err(io_at(path))
}

/// Writes `run` into `dir` with the RINEX options `obs` and `manifest` (whose `obs_files`,
/// `vehicles` and `vehicle_epochs` are filled in here), as [`RunDirWriter`] writes a run
/// while it is emulated.
pub fn write_run_dir(
    dir: &Path,
    run: &EmulatedRun,
    manifest: &Manifest,
    obs: &ObsWriteOptions,
) -> Result<Manifest, RunDirError> {
    let mut w = RunDirWriter::create(dir, obs.clone())?;
    w.common_bias_rows(&run.truth.common_bias)?;
    let (mut logs, mut samples, mut multipath) = (
        run.logs.iter().peekable(),
        run.truth.samples.iter().peekable(),
        run.truth.multipath.iter().peekable(),
    );
    let isb: BTreeMap<&str, f64> = (run.truth.receivers.iter())
        .map(|r| (r.vehicle.as_str(), r.galileo_isb_m))
        .collect();
    let mut index = 0;
    // Vehicles in the truth's order (that of the trace), with their log and multipath.
    while let Some(first) = samples.peek() {
        let id = first.vehicle.clone();
        let mut v = w.vehicle(index, &id)?;
        if let Some(&isb_m) = isb.get(id.as_str()) {
            v.galileo_isb_m = Some(isb_m);
        }
        while let Some(s) = samples.next_if(|s| s.vehicle == id) {
            v.push_truth(s)?;
        }
        while let Some(m) = multipath.next_if(|m| m.vehicle == id) {
            v.push_multipath(m)?;
        }
        let log = logs.next_if(|(l, _)| *l == id);
        if let Some((_, log)) = log {
            for e in &log.epochs {
                v.push_obs(e)?;
            }
        }
        w.close(v, log.map(|(_, l)| l.header.clone()))?;
        index += 1;
    }
    if let Some((id, _)) = logs.next() {
        return Err(RunDirError::Io {
            path: dir.to_path_buf(),
            source: io::Error::other(format!("vehicle {id:?} has a log but no truth")),
        });
    }
    w.finish(&run.nav, manifest)
}

/// A run directory written while its run is emulated: a [`RunSink`]. Each vehicle's epochs
/// are spooled ([`Spool`], beside the output) until the emulator closes the vehicle (in the
/// trace's order); then its RINEX observation file is written and its truth rows are
/// appended. The common-bias and multipath truth, whose satellite and NLOS columns depend on
/// the whole run ([`TruthFormat`]), are spooled until [`finish`](Self::finish).
pub struct RunDirWriter {
    dir: PathBuf,
    opts: ObsWriteOptions,
    namer: ObsFileNamer,
    obs_files: BTreeMap<String, String>,
    vehicles_csv: AtomicFile,
    vehicles_path: PathBuf,
    common: Spool,
    multipath: Spool,
    gps_only: bool,
    nlos: bool,
    /// The rows of `truth/receivers.csv` (vehicles with an inter-system bias, in order).
    receivers: String,
    logs: usize,
    vehicle_epochs: usize,
    text: String,
    bytes: Vec<u8>,
}

/// One vehicle of a [`RunDirWriter`]: its spooled epochs and what its RINEX header needs.
pub struct RunDirVehicle {
    id: String,
    spool: Spool,
    summary: ObsSummary,
    samples: usize,
    /// Its inter-system bias, when the run emits Galileo.
    galileo_isb_m: Option<f64>,
    text: String,
    bytes: Vec<u8>,
    /// Where a spool error is reported: the vehicle's truth file.
    path: PathBuf,
}

const REC_OBS: u8 = 0;
const REC_TRUTH: u8 = 1;
const REC_MULTIPATH: u8 = 2;

impl RunDirWriter {
    /// Starts writing a run into `dir` (`obs/` and `truth/` are created) with the RINEX
    /// options `opts`.
    pub fn create(dir: &Path, opts: ObsWriteOptions) -> Result<Self, RunDirError> {
        let obs_dir = dir.join("obs");
        std::fs::create_dir_all(&obs_dir).map_err(io_at(&obs_dir))?;
        let truth_dir = dir.join("truth");
        std::fs::create_dir_all(&truth_dir).map_err(io_at(&truth_dir))?;
        let vehicles_path = truth_dir.join(VEHICLES_CSV);
        let mut vehicles_csv = AtomicFile::create(&vehicles_path).map_err(io_at(&vehicles_path))?;
        vehicles_csv
            .write_all(format!("{}\n", vehicles_header()).as_bytes())
            .map_err(io_at(&vehicles_path))?;
        Ok(RunDirWriter {
            dir: dir.to_path_buf(),
            opts,
            namer: ObsFileNamer::default(),
            obs_files: BTreeMap::new(),
            vehicles_csv,
            vehicles_path,
            common: Spool::create_in(dir).map_err(io_at(dir))?,
            multipath: Spool::create_in(dir).map_err(io_at(dir))?,
            gps_only: true,
            nlos: false,
            receivers: String::new(),
            logs: 0,
            vehicle_epochs: 0,
            text: String::new(),
            bytes: Vec::new(),
        })
    }

    /// A vehicle's writer (`index`: its place in the trace, unused here: vehicles are closed
    /// in order).
    pub fn vehicle(&mut self, _index: usize, id: &str) -> Result<RunDirVehicle, RunDirError> {
        Ok(RunDirVehicle {
            id: id.to_string(),
            spool: Spool::create_in(&self.dir).map_err(io_at(&self.dir))?,
            summary: ObsSummary::default(),
            samples: 0,
            galileo_isb_m: None,
            text: String::new(),
            bytes: Vec::new(),
            path: self.vehicles_path.clone(),
        })
    }

    /// Spools the true common biases of one epoch.
    pub fn common_bias_rows(&mut self, rows: &[TruthCommonBias]) -> Result<(), RunDirError> {
        for c in rows {
            self.gps_only &= c.sat.system == System::Gps;
            self.bytes.clear();
            put_time(&mut self.bytes, &c.time);
            put_sat(&mut self.bytes, c.sat);
            self.bytes.extend_from_slice(&c.common_m.to_le_bytes());
            self.common
                .write_all(&self.bytes)
                .map_err(io_at(&self.dir))?;
        }
        Ok(())
    }

    /// Completes a vehicle (the next in the trace's order): its observation file when it
    /// has a log (`header`), its truth rows.
    pub fn close(
        &mut self,
        v: RunDirVehicle,
        header: Option<ObsHeader>,
    ) -> Result<(), RunDirError> {
        let mut obs = match &header {
            Some(h) => {
                let name = self.namer.name(&v.id);
                let path = self.dir.join("obs").join(&name);
                self.obs_files.insert(v.id.clone(), format!("obs/{name}"));
                let mut f = AtomicFile::create(&path).map_err(io_at(&path))?;
                let body = (v.summary)
                    .write_header(&mut f, h, &self.opts)
                    .map_err(io_at(&path))?;
                Some((f, body, path))
            }
            None => None,
        };
        let mut r = v.spool.into_reader().map_err(io_at(&v.path))?;
        let mut epoch = ObsEpoch {
            time: GpsTime::new(0, 0.0),
            flag: 0,
            sats: Vec::new(),
        };
        while let Some(tag) = next_tag(&mut r).map_err(io_at(&v.path))? {
            match tag {
                REC_OBS => {
                    read_obs(&mut r, &mut epoch).map_err(io_at(&v.path))?;
                    if let Some((f, body, path)) = obs.as_mut() {
                        body.write_epoch(&mut *f, &epoch, &mut self.text)
                            .map_err(io_at(path))?;
                    }
                }
                REC_TRUTH => {
                    let n = read_u32(&mut r).map_err(io_at(&v.path))? as usize;
                    self.bytes.resize(n, 0);
                    r.read_exact(&mut self.bytes).map_err(io_at(&v.path))?;
                    self.vehicles_csv
                        .write_all(&self.bytes)
                        .map_err(io_at(&self.vehicles_path))?;
                }
                REC_MULTIPATH => {
                    self.bytes.clear();
                    let n = 12 + 2 + 8 + 9;
                    self.bytes.resize(n, 0);
                    r.read_exact(&mut self.bytes).map_err(io_at(&v.path))?;
                    self.gps_only &= self.bytes[12] == System::Gps.letter() as u8;
                    self.nlos |= self.bytes[22] != 0;
                    let id = v.id.as_bytes();
                    let mp = &mut self.multipath;
                    (mp.write_all(&(id.len() as u32).to_le_bytes()))
                        .and_then(|_| mp.write_all(id))
                        .and_then(|_| mp.write_all(&self.bytes))
                        .map_err(io_at(&self.dir))?;
                }
                t => {
                    return Err(io_at(&v.path)(io::Error::other(format!(
                        "spool record {t} unknown"
                    ))))
                }
            }
        }
        if let Some((f, _, path)) = obs {
            f.commit().map_err(io_at(&path))?;
            self.logs += 1;
        }
        if let Some(isb_m) = v.galileo_isb_m {
            let r = TruthReceiver {
                vehicle: v.id.clone(),
                galileo_isb_m: isb_m,
            };
            push_receiver_row(&mut self.receivers, &r);
        }
        self.vehicle_epochs += v.samples;
        Ok(())
    }

    /// Writes the NAV file `nav`, the truth's common-bias, multipath (and, with Galileo,
    /// receivers) files and
    /// `manifest.json` (`manifest` with this run's `obs_files`, `vehicles` and
    /// `vehicle_epochs`), and returns that manifest. Observation files of an earlier run in
    /// `obs/` that this run does not have are removed, so the directory describes this run
    /// only.
    pub fn finish(mut self, nav: &NavData, manifest: &Manifest) -> Result<Manifest, RunDirError> {
        let obs_dir = self.dir.join("obs");
        let keep: std::collections::HashSet<&str> = (self.obs_files.values())
            .map(|s| s.trim_start_matches("obs/"))
            .collect();
        for entry in std::fs::read_dir(&obs_dir).map_err(io_at(&obs_dir))? {
            let entry = entry.map_err(io_at(&obs_dir))?;
            let name = entry.file_name();
            let name = name.to_string_lossy();
            if name.ends_with(".obs") && !keep.contains(name.as_ref()) {
                std::fs::remove_file(entry.path()).map_err(io_at(&entry.path()))?;
            }
        }
        atomic(&self.dir.join("nav.rnx"), |w| write_nav(w, nav))?;
        self.vehicles_csv
            .commit()
            .map_err(io_at(&self.vehicles_path))?;
        let format = TruthFormat::from_flags(self.gps_only, self.nlos);
        let truth_dir = self.dir.join("truth");
        let path = truth_dir.join(COMMON_BIAS_CSV);
        let mut r = self.common.into_reader().map_err(io_at(&path))?;
        let mut f = AtomicFile::create(&path).map_err(io_at(&path))?;
        f.write_all(format!("{}\n", format.common_header().join(",")).as_bytes())
            .map_err(io_at(&path))?;
        let mut rec = [0u8; 12 + 2 + 8];
        while !r.fill_buf().map_err(io_at(&path))?.is_empty() {
            r.read_exact(&mut rec).map_err(io_at(&path))?;
            let c = TruthCommonBias {
                time: get_time(&rec[0..12]),
                sat: get_sat(&rec[12..14]).map_err(io_at(&path))?,
                common_m: f64::from_le_bytes(rec[14..22].try_into().expect("8 bytes")),
            };
            self.text.clear();
            format.push_common_row(&mut self.text, &c);
            f.write_all(self.text.as_bytes()).map_err(io_at(&path))?;
        }
        f.commit().map_err(io_at(&path))?;
        let path = truth_dir.join(MULTIPATH_CSV);
        let mut r = self.multipath.into_reader().map_err(io_at(&path))?;
        let mut f = AtomicFile::create(&path).map_err(io_at(&path))?;
        f.write_all(format!("{}\n", format.multipath_header().join(",")).as_bytes())
            .map_err(io_at(&path))?;
        let mut rec = [0u8; 12 + 2 + 8 + 9];
        while let Some(n) = next_len(&mut r).map_err(io_at(&path))? {
            self.bytes.resize(n, 0);
            r.read_exact(&mut self.bytes).map_err(io_at(&path))?;
            let vehicle = String::from_utf8_lossy(&self.bytes).into_owned();
            r.read_exact(&mut rec).map_err(io_at(&path))?;
            let m = TruthMultipath {
                time: get_time(&rec[0..12]),
                vehicle,
                sat: get_sat(&rec[12..14]).map_err(io_at(&path))?,
                multipath_m: f64::from_le_bytes(rec[14..22].try_into().expect("8 bytes")),
                nlos_delay_m: get_opt(&rec[22..31]),
            };
            self.text.clear();
            format.push_multipath_row(&mut self.text, &m);
            f.write_all(self.text.as_bytes()).map_err(io_at(&path))?;
        }
        f.commit().map_err(io_at(&path))?;
        // Only runs with Galileo have it (a GPS-only run's truth is as before it existed).
        let path = truth_dir.join(RECEIVERS_CSV);
        if self.receivers.is_empty() {
            if path.exists() {
                std::fs::remove_file(&path).map_err(io_at(&path))?;
            }
        } else {
            atomic(&path, |w| {
                w.write_all(format!("{}\n", receivers_header()).as_bytes())?;
                w.write_all(self.receivers.as_bytes())
            })?;
        }
        let mut m = manifest.clone();
        m.obs_files = std::mem::take(&mut self.obs_files);
        m.vehicles = self.logs;
        m.vehicle_epochs = self.vehicle_epochs;
        let json = serde_json::to_vec_pretty(&m).map_err(|e| RunDirError::Io {
            path: self.dir.join("manifest.json"),
            source: io::Error::other(e),
        })?;
        atomic(&self.dir.join("manifest.json"), |w| {
            w.write_all(&json)?;
            w.write_all(b"\n")
        })?;
        Ok(m)
    }
}

impl RunDirVehicle {
    /// Spools one observation epoch (refusing what RINEX cannot hold, see [`ObsSummary::add`]).
    pub fn push_obs(&mut self, e: &ObsEpoch) -> Result<(), RunDirError> {
        self.summary.add(e).map_err(|source| RunDirError::Io {
            path: PathBuf::from(format!("obs/{}.obs", self.id)),
            source,
        })?;
        self.bytes.clear();
        self.bytes.push(REC_OBS);
        put_time(&mut self.bytes, &e.time);
        self.bytes.push(e.flag);
        self.bytes
            .extend_from_slice(&(e.sats.len() as u32).to_le_bytes());
        for s in &e.sats {
            put_sat(&mut self.bytes, s.sat);
            self.bytes.extend_from_slice(&s.pseudorange_m.to_le_bytes());
            put_opt(&mut self.bytes, s.doppler_hz);
            put_opt(&mut self.bytes, s.snr_dbhz);
        }
        self.spool.write_all(&self.bytes).map_err(io_at(&self.path))
    }

    /// Spools one truth sample.
    pub fn push_truth(&mut self, s: &TruthSample) -> Result<(), RunDirError> {
        self.text.clear();
        push_sample_row(&mut self.text, s);
        self.samples += 1;
        let n = self.text.len() as u32;
        (self.spool.write_all(&[REC_TRUTH]))
            .and_then(|_| self.spool.write_all(&n.to_le_bytes()))
            .and_then(|_| self.spool.write_all(self.text.as_bytes()))
            .map_err(io_at(&self.path))
    }

    /// Spools the truth of one multipath error.
    pub fn push_multipath(&mut self, m: &TruthMultipath) -> Result<(), RunDirError> {
        self.bytes.clear();
        self.bytes.push(REC_MULTIPATH);
        put_time(&mut self.bytes, &m.time);
        put_sat(&mut self.bytes, m.sat);
        self.bytes.extend_from_slice(&m.multipath_m.to_le_bytes());
        put_opt(&mut self.bytes, m.nlos_delay_m);
        self.spool.write_all(&self.bytes).map_err(io_at(&self.path))
    }
}

impl VehicleSink for RunDirVehicle {
    fn epoch(
        &mut self,
        obs: Option<&ObsEpoch>,
        truth: &TruthSample,
        multipath: &[TruthMultipath],
    ) -> Result<(), EmulateError> {
        if let Some(e) = obs {
            self.push_obs(e)?;
        }
        self.push_truth(truth)?;
        for m in multipath {
            self.push_multipath(m)?;
        }
        Ok(())
    }
    fn galileo_isb(&mut self, isb_m: f64) -> Result<(), EmulateError> {
        self.galileo_isb_m = Some(isb_m);
        Ok(())
    }
}

impl RunSink for RunDirWriter {
    type Vehicle = RunDirVehicle;
    fn open_vehicle(&mut self, index: usize, id: &str) -> Result<RunDirVehicle, EmulateError> {
        Ok(self.vehicle(index, id)?)
    }
    fn common_bias(&mut self, rows: &[TruthCommonBias]) -> Result<(), EmulateError> {
        Ok(self.common_bias_rows(rows)?)
    }
    fn close_vehicle(
        &mut self,
        _index: usize,
        v: RunDirVehicle,
        header: Option<ObsHeader>,
    ) -> Result<(), EmulateError> {
        Ok(self.close(v, header)?)
    }
}

// The spool's records: little-endian, times as week (i32) and seconds of week (f64), a
// satellite as its system letter and number, an optional value as a flag byte and a f64.

fn put_time(b: &mut Vec<u8>, t: &GpsTime) {
    b.extend_from_slice(&t.week.to_le_bytes());
    b.extend_from_slice(&t.tow_s.to_le_bytes());
}

fn get_time(b: &[u8]) -> GpsTime {
    GpsTime {
        week: i32::from_le_bytes(b[0..4].try_into().expect("4 bytes")),
        tow_s: f64::from_le_bytes(b[4..12].try_into().expect("8 bytes")),
    }
}

fn put_sat(b: &mut Vec<u8>, s: SatId) {
    b.push(s.system.letter() as u8);
    b.push(s.prn);
}

fn get_sat(b: &[u8]) -> io::Result<SatId> {
    let system = System::from_letter(b[0] as char)
        .ok_or_else(|| io::Error::other(format!("spool: system {:?} unknown", b[0] as char)))?;
    Ok(SatId { system, prn: b[1] })
}

fn put_opt(b: &mut Vec<u8>, v: Option<f64>) {
    b.push(u8::from(v.is_some()));
    b.extend_from_slice(&v.unwrap_or(0.0).to_le_bytes());
}

fn get_opt(b: &[u8]) -> Option<f64> {
    (b[0] != 0).then(|| f64::from_le_bytes(b[1..9].try_into().expect("8 bytes")))
}

fn read_u32(r: &mut impl Read) -> io::Result<u32> {
    let mut b = [0u8; 4];
    r.read_exact(&mut b)?;
    Ok(u32::from_le_bytes(b))
}

/// The next record's tag, `None` at the end.
fn next_tag(r: &mut impl BufRead) -> io::Result<Option<u8>> {
    if r.fill_buf()?.is_empty() {
        return Ok(None);
    }
    let mut b = [0u8; 1];
    r.read_exact(&mut b)?;
    Ok(Some(b[0]))
}

/// The next length prefix, `None` at the end.
fn next_len(r: &mut impl BufRead) -> io::Result<Option<usize>> {
    if r.fill_buf()?.is_empty() {
        return Ok(None);
    }
    Ok(Some(read_u32(r)? as usize))
}

fn read_obs(r: &mut impl Read, e: &mut ObsEpoch) -> io::Result<()> {
    let mut head = [0u8; 12 + 1 + 4];
    r.read_exact(&mut head)?;
    e.time = get_time(&head[0..12]);
    e.flag = head[12];
    let n = u32::from_le_bytes(head[13..17].try_into().expect("4 bytes")) as usize;
    e.sats.clear();
    let mut rec = [0u8; 2 + 8 + 9 + 9];
    for _ in 0..n {
        r.read_exact(&mut rec)?;
        e.sats.push(SatObs {
            sat: get_sat(&rec[0..2])?,
            pseudorange_m: f64::from_le_bytes(rec[2..10].try_into().expect("8 bytes")),
            doppler_hz: get_opt(&rec[10..19]),
            snr_dbhz: get_opt(&rec[19..28]),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_are_safe_and_unique() {
        let n = obs_file_names(&["veh0", "a/b", "a_b", "A_B", "", "..x"]);
        assert_eq!(
            n,
            [
                "veh0.obs",
                "a_b.obs",
                "a_b-2.obs",
                "A_B-3.obs",
                "_.obs",
                "_..x.obs"
            ]
        );
    }

    #[test]
    fn same_run_gives_same_bytes_and_stale_logs_are_removed() {
        use crate::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};
        let (traj, map) = crate::gnss::emulator::tests::straight_road(3, 2, None);
        let proj = crate::frames::NetProjection::from_location(&map.location, None).unwrap();
        let cfg = EmulatorConfig::realistic();
        let nav = synthetic_nav_for(&traj, &cfg);
        let run = emulate(&traj, &map, &proj, &nav, &cfg, 9).unwrap();
        let obs = ObsWriteOptions::default();
        let manifest = Manifest {
            scenario: "t".into(),
            net_path: "n".into(),
            fcd_path: "f".into(),
            nav_path: None,
            buildings_path: None,
            preset: "realistic".into(),
            config_path: None,
            seed: 9,
            config: cfg.clone(),
            coopnav_version: "0".into(),
            vehicles: 3,
            vehicle_epochs: 63,
            obs_files: BTreeMap::new(),
        };
        let read_all = |d: &Path| {
            let mut v = Vec::new();
            for f in [
                "obs/veh0.obs",
                "obs/veh2.obs",
                "nav.rnx",
                "truth/vehicles.csv",
                "truth/common_bias.csv",
                "truth/multipath.csv",
                "manifest.json",
            ] {
                v.push(std::fs::read(d.join(f)).unwrap());
            }
            v
        };
        let a = tempfile::tempdir().unwrap();
        let b = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(b.path().join("obs")).unwrap();
        std::fs::write(b.path().join("obs/old.obs"), "stale").unwrap();
        let m = write_run_dir(a.path(), &run, &manifest, &obs).unwrap();
        assert_eq!(m.obs_files["veh1"], "obs/veh1.obs");
        let run2 = emulate(&traj, &map, &proj, &nav, &cfg, 9).unwrap();
        write_run_dir(b.path(), &run2, &manifest, &obs).unwrap();
        assert_eq!(read_all(a.path()), read_all(b.path()));
        assert!(!b.path().join("obs/old.obs").exists());
        let truth = crate::gnss::truth::read_truth(a.path()).unwrap();
        assert_eq!(truth.samples.len(), run.truth.samples.len());
        assert_eq!(truth.common_bias.len(), run.truth.common_bias.len());
    }
}
