//! A method's results written as the estimator produces them: the files of
//! [`super::results`] from a stream of epochs, holding only what the vehicles on the road
//! need (one open file per vehicle and kind, one truth reader per vehicle), never the run.
//!
//! [`ResultsWriter`] drives one [`Sink`] per output kind: [`CsvSink`] (`estimates.csv`,
//! `common_bias.csv`), [`McapSink`] (`VEHICLE.mcap` and its layout) and [`TumSink`]
//! (`VEHICLE.tum`, `VEHICLE.truth.tum`). Every file is written under a temporary name and
//! renamed when complete, so an error leaves no half-written file.
use super::{
    csv::{check_bias_finite, check_estimate_finite, format_common_bias_row, format_estimate_row},
    vehicle_file_stem, OutputError, OutputKind, OutputMap, OutputSet, TumWriter, VehicleMcapWriter,
    COMMON_BIAS_CSV_HEADER, ESTIMATES_CSV_HEADER,
};
use crate::estimate::{CommonBiasEstimate, EpochDiagnostics, VehicleEstimate};
use crate::frames::NetProjection;
use crate::gnss::truth::{Truth, TruthIndex, TruthSample};
use crate::map::RoadMap;
use crate::util::AtomicFile;
use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One vehicle's truth samples in time order.
pub type TruthSamples<'a> = Box<dyn Iterator<Item = Result<TruthSample, OutputError>> + 'a>;

/// Where the writers get a vehicle's truth from: the truth in memory ([`Truth`]) or read
/// vehicle by vehicle from the run's `truth/` ([`TruthIndex`]).
pub trait TruthSource {
    /// The samples of `vehicle`, in time order (none for a vehicle without truth).
    fn samples_of(&self, vehicle: &str) -> TruthSamples<'_>;
}

impl TruthSource for Truth {
    fn samples_of(&self, vehicle: &str) -> TruthSamples<'_> {
        let mut s: Vec<&TruthSample> = (self.samples.iter())
            .filter(|s| s.vehicle == vehicle)
            .collect();
        s.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
        Box::new(s.into_iter().map(|s| Ok(s.clone())))
    }
}

impl TruthSource for TruthIndex {
    fn samples_of(&self, vehicle: &str) -> TruthSamples<'_> {
        Box::new(TruthIndex::samples_of(self, vehicle).map(|r| r.map_err(OutputError::from)))
    }
}

/// A writer of results as they come: one call per estimator epoch, one when a vehicle is
/// done (its observations ended: no estimate of it follows), one at the end.
pub trait Sink {
    /// The estimates and common biases an estimator gave at one epoch, in its order.
    fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError>;
    /// The diagnostics an estimator gave at one epoch (after [`Sink::epoch`] of the same
    /// epoch); ignored by default.
    fn diagnostics(&mut self, _diagnostics: &[EpochDiagnostics]) -> Result<(), OutputError> {
        Ok(())
    }
    /// No estimate of `vehicle` follows: its files are completed. Returns them.
    fn vehicle_done(&mut self, _vehicle: &str) -> Result<Vec<PathBuf>, OutputError> {
        Ok(Vec::new())
    }
    /// Completes every file still open; returns those not returned by
    /// [`Sink::vehicle_done`], by vehicle (`None`: files of the whole run).
    fn finish(self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError>;
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// `estimates.csv` and `common_bias.csv`, row by row in the order received.
pub struct CsvSink {
    estimates: (PathBuf, AtomicFile),
    biases: (PathBuf, AtomicFile),
    proj: NetProjection,
}

impl CsvSink {
    /// Creates both tables in `dir` (headers written).
    pub fn create(dir: &Path, proj: &NetProjection) -> Result<CsvSink, OutputError> {
        let open = |name: &str, header: &str| -> Result<(PathBuf, AtomicFile), OutputError> {
            let p = dir.join(name);
            super::ensure_parent(&p)?;
            let mut f = AtomicFile::create(&p).map_err(io_err(&p))?;
            writeln!(f, "{header}").map_err(io_err(&p))?;
            Ok((p, f))
        };
        Ok(CsvSink {
            estimates: open("estimates.csv", ESTIMATES_CSV_HEADER)?,
            biases: open("common_bias.csv", COMMON_BIAS_CSV_HEADER)?,
            proj: proj.clone(),
        })
    }
}

impl Sink for CsvSink {
    fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        let (p, f) = &mut self.estimates;
        for e in estimates {
            check_estimate_finite(p, e)?;
            format_estimate_row(f, e, Some(&self.proj)).map_err(io_err(p))?;
        }
        let (p, f) = &mut self.biases;
        for b in biases {
            check_bias_finite(p, b)?;
            format_common_bias_row(f, b).map_err(io_err(p))?;
        }
        Ok(())
    }

    fn finish(self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError> {
        let mut out = Vec::new();
        for (p, f) in [self.estimates, self.biases] {
            f.commit().map_err(io_err(&p))?;
            out.push((None, p));
        }
        Ok(out)
    }
}

/// One vehicle's truth with a look-ahead of one sample.
struct TruthCursor<'a> {
    samples: TruthSamples<'a>,
    next: Option<TruthSample>,
}

impl<'a> TruthCursor<'a> {
    fn new(mut samples: TruthSamples<'a>) -> Result<Self, OutputError> {
        let next = samples.next().transpose()?;
        Ok(TruthCursor { samples, next })
    }

    /// The next sample if `take` accepts it.
    fn next_if(
        &mut self,
        take: impl Fn(&TruthSample) -> bool,
    ) -> Result<Option<TruthSample>, OutputError> {
        match &self.next {
            Some(s) if take(s) => {
                let n = self.samples.next().transpose()?;
                Ok(std::mem::replace(&mut self.next, n))
            }
            _ => Ok(None),
        }
    }
}

/// Per vehicle: `VEHICLE.mcap` (estimates, truth interleaved by time, the common biases of the
/// epochs with an estimate) and its Foxglove layout.
pub struct McapSink<'a> {
    dir: PathBuf,
    map: Arc<OutputMap>,
    proj: &'a NetProjection,
    truth: Option<&'a dyn TruthSource>,
    open: HashMap<String, (VehicleMcapWriter, TruthCursor<'a>)>,
}

impl<'a> McapSink<'a> {
    /// MCAP files in `dir` on `map`; with `/truth/fix` from `truth` when given.
    pub fn new(
        dir: &Path,
        map: &Arc<OutputMap>,
        proj: &'a NetProjection,
        truth: Option<&'a dyn TruthSource>,
    ) -> Self {
        McapSink {
            dir: dir.to_path_buf(),
            map: map.clone(),
            proj,
            truth,
            open: HashMap::new(),
        }
    }

    fn close(
        &mut self,
        vehicle: &str,
        mut w: VehicleMcapWriter,
        mut truth: TruthCursor<'a>,
    ) -> Result<Vec<PathBuf>, OutputError> {
        while let Some(s) = truth.next_if(|_| true)? {
            w.write_truth(&s)?;
        }
        let layout = w.foxglove_layout();
        let stem = vehicle_file_stem(vehicle);
        Ok(vec![
            w.finish()?,
            super::mcap::write_foxglove_layout(
                &self.dir.join(super::mcap::foxglove_layout_name(&stem)),
                &layout,
            )?,
        ])
    }
}

fn order(a: &crate::frames::GpsTime, b: &crate::frames::GpsTime) -> std::cmp::Ordering {
    a.diff_s(b).total_cmp(&0.0)
}

impl Sink for McapSink<'_> {
    fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        let mut sorted: Vec<CommonBiasEstimate> = biases.to_vec();
        sorted.sort_by(|a, b| order(&a.time, &b.time).then(a.sat.cmp(&b.sat)));
        for e in estimates {
            if !self.open.contains_key(&e.vehicle) {
                let path = self
                    .dir
                    .join(format!("{}.mcap", vehicle_file_stem(&e.vehicle)));
                let w = VehicleMcapWriter::create(&path, &e.vehicle, &self.map, self.proj)?;
                let samples = match self.truth {
                    Some(t) => t.samples_of(&e.vehicle),
                    None => Box::new(std::iter::empty()),
                };
                let c = TruthCursor::new(samples)?;
                self.open.insert(e.vehicle.clone(), (w, c));
            }
            let (w, truth) = self.open.get_mut(&e.vehicle).expect("opened above");
            while let Some(s) = truth.next_if(|s| order(&s.time, &e.time).is_le())? {
                w.write_truth(&s)?;
            }
            w.write_estimate(e)?;
            let epoch: Vec<CommonBiasEstimate> = (sorted.iter())
                .filter(|b| b.time == e.time)
                .copied()
                .collect();
            if !epoch.is_empty() {
                w.write_common_bias(&epoch)?;
            }
        }
        Ok(())
    }

    fn diagnostics(&mut self, diagnostics: &[EpochDiagnostics]) -> Result<(), OutputError> {
        for d in diagnostics {
            if let Some((w, _)) = self.open.get_mut(&d.vehicle) {
                w.write_diagnostics(d)?;
            }
        }
        Ok(())
    }

    fn vehicle_done(&mut self, vehicle: &str) -> Result<Vec<PathBuf>, OutputError> {
        match self.open.remove(vehicle) {
            Some((w, c)) => self.close(vehicle, w, c),
            None => Ok(Vec::new()),
        }
    }

    fn finish(mut self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError> {
        let open: BTreeMap<String, _> = std::mem::take(&mut self.open).into_iter().collect();
        let mut out = Vec::new();
        for (v, (w, c)) in open {
            for p in self.close(&v, w, c)? {
                out.push((Some(v.clone()), p));
            }
        }
        Ok(out)
    }
}

/// Per vehicle: `VEHICLE.tum` (its estimates) and, when truth is given and has samples of it,
/// `VEHICLE.truth.tum`.
pub struct TumSink<'a> {
    dir: PathBuf,
    map: Arc<OutputMap>,
    truth: Option<&'a dyn TruthSource>,
    open: HashMap<String, TumWriter>,
}

impl<'a> TumSink<'a> {
    /// TUM files in `dir`, yaws on `map`, with the truth's trajectories from `truth` when given.
    pub fn new(dir: &Path, map: &Arc<OutputMap>, truth: Option<&'a dyn TruthSource>) -> Self {
        TumSink {
            dir: dir.to_path_buf(),
            map: map.clone(),
            truth,
            open: HashMap::new(),
        }
    }

    fn close(&self, vehicle: &str, w: TumWriter) -> Result<Vec<PathBuf>, OutputError> {
        let mut out = vec![w.finish()?];
        let Some(truth) = self.truth else {
            return Ok(out);
        };
        let mut samples = truth.samples_of(vehicle).peekable();
        if samples.peek().is_none() {
            return Ok(out);
        }
        let stem = vehicle_file_stem(vehicle);
        let mut t = TumWriter::create(&self.dir.join(format!("{stem}.truth.tum")), &self.map)?;
        for s in samples {
            let s = s?;
            t.write(s.time, s.pos_m, s.vel_mps, s.lane.as_deref())?;
        }
        out.push(t.finish()?);
        Ok(out)
    }
}

impl Sink for TumSink<'_> {
    fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        _biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        for e in estimates {
            if !self.open.contains_key(&e.vehicle) {
                let stem = vehicle_file_stem(&e.vehicle);
                let w = TumWriter::create(&self.dir.join(format!("{stem}.tum")), &self.map)?;
                self.open.insert(e.vehicle.clone(), w);
            }
            let w = self.open.get_mut(&e.vehicle).expect("opened above");
            w.write(e.time, e.pos_m, e.vel_mps, e.lane.as_deref())?;
        }
        Ok(())
    }

    fn vehicle_done(&mut self, vehicle: &str) -> Result<Vec<PathBuf>, OutputError> {
        match self.open.remove(vehicle) {
            Some(w) => self.close(vehicle, w),
            None => Ok(Vec::new()),
        }
    }

    fn finish(mut self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError> {
        let open: BTreeMap<String, _> = std::mem::take(&mut self.open).into_iter().collect();
        let mut out = Vec::new();
        for (v, w) in open {
            for p in self.close(&v, w)? {
                out.push((Some(v.clone()), p));
            }
        }
        Ok(out)
    }
}

/// The files of a method's results that an [`OutputSet`] selects, written as the estimator
/// goes (`run.json` is the caller's, last). Refuses two vehicles whose ids make the same
/// file name.
pub struct ResultsWriter<'a> {
    dir: PathBuf,
    sinks: Vec<Box<dyn Sink + 'a>>,
    /// Every vehicle seen, by file stem (to refuse two that make one file name).
    stems: HashMap<String, String>,
    /// Files of vehicles already done, by vehicle.
    done: BTreeMap<String, Vec<PathBuf>>,
    /// Vehicles whose files are complete.
    closed: std::collections::HashSet<String>,
    /// Whether per-vehicle files are written.
    per_vehicle: bool,
}

impl<'a> ResultsWriter<'a> {
    /// Writes into `dir` (created if needed) what `outputs` selects.
    pub fn create(
        dir: &Path,
        map: &'a RoadMap,
        proj: &'a NetProjection,
        truth: Option<&'a dyn TruthSource>,
        outputs: OutputSet,
    ) -> Result<Self, OutputError> {
        std::fs::create_dir_all(dir).map_err(io_err(dir))?;
        let mut sinks: Vec<Box<dyn Sink + 'a>> = Vec::new();
        if outputs.has(OutputKind::Csv) {
            sinks.push(Box::new(CsvSink::create(dir, proj)?));
        }
        Ok(Self::with_vehicle_sinks(
            dir, map, proj, truth, outputs, sinks,
        ))
    }

    /// As [`ResultsWriter::create`] with the run-wide files given (`sinks`) and the
    /// per-vehicle ones that `outputs` selects added.
    fn with_vehicle_sinks(
        dir: &Path,
        map: &'a RoadMap,
        proj: &'a NetProjection,
        truth: Option<&'a dyn TruthSource>,
        outputs: OutputSet,
        mut sinks: Vec<Box<dyn Sink + 'a>>,
    ) -> Self {
        let mut per_vehicle = false;
        let (mcap, tum) = (outputs.has(OutputKind::Mcap), outputs.has(OutputKind::Tum));
        if mcap || tum {
            // One view of the map for both kinds of per-vehicle trajectory files.
            let m = OutputMap::new(map);
            if mcap {
                sinks.push(Box::new(McapSink::new(dir, &m, proj, truth)));
            }
            if tum {
                sinks.push(Box::new(TumSink::new(dir, &m, truth)));
            }
            per_vehicle = true;
        }
        if outputs.has(OutputKind::Diagnostics) {
            sinks.push(Box::new(super::diagnostics::DiagnosticsSink::new(dir)));
            per_vehicle = true;
        }
        if outputs.has(OutputKind::Geojson) {
            sinks.push(Box::new(super::geojson::GeoJsonSink::new(
                dir, map, proj, truth,
            )));
        }
        ResultsWriter {
            dir: dir.to_path_buf(),
            sinks,
            stems: HashMap::new(),
            done: BTreeMap::new(),
            closed: Default::default(),
            per_vehicle,
        }
    }

    /// Per-vehicle files only (the run-wide tables written by the caller).
    pub(crate) fn per_vehicle(
        dir: &Path,
        map: &'a RoadMap,
        proj: &'a NetProjection,
        truth: Option<&'a dyn TruthSource>,
        outputs: OutputSet,
    ) -> Self {
        Self::with_vehicle_sinks(dir, map, proj, truth, outputs, Vec::new())
    }

    /// One estimator epoch's results.
    pub fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        if self.per_vehicle {
            for e in estimates {
                if self.closed.contains(&e.vehicle) {
                    return Err(OutputError::Parse {
                        path: self.dir.clone(),
                        line: 0,
                        column: "vehicle".into(),
                        message: format!(
                            "an estimate of vehicle {:?} at GPS week {} {:.1} s came after its \
                             observations ended; its files are complete",
                            e.vehicle, e.time.week, e.time.tow_s
                        ),
                    });
                }
                let stem = vehicle_file_stem(&e.vehicle);
                match self.stems.get(&stem) {
                    Some(other) if *other != e.vehicle => {
                        let (a, b) = if *other < e.vehicle {
                            (other, &e.vehicle)
                        } else {
                            (&e.vehicle, other)
                        };
                        return Err(OutputError::Parse {
                            path: self.dir.clone(),
                            line: 0,
                            column: "vehicle".into(),
                            message: format!("vehicles {a:?} and {b:?} map to the same file name"),
                        });
                    }
                    Some(_) => {}
                    None => {
                        self.stems.insert(stem, e.vehicle.clone());
                    }
                }
            }
        }
        for s in &mut self.sinks {
            s.epoch(estimates, biases)?;
        }
        Ok(())
    }

    /// One estimator epoch's diagnostics (after [`ResultsWriter::epoch`] of the epoch).
    pub fn diagnostics(&mut self, diagnostics: &[EpochDiagnostics]) -> Result<(), OutputError> {
        if diagnostics.is_empty() {
            return Ok(());
        }
        for s in &mut self.sinks {
            s.diagnostics(diagnostics)?;
        }
        Ok(())
    }

    /// No estimate of `vehicle` follows (its observations ended): its files are completed.
    pub fn vehicle_done(&mut self, vehicle: &str) -> Result<(), OutputError> {
        self.closed.insert(vehicle.to_string());
        for s in &mut self.sinks {
            let files = s.vehicle_done(vehicle)?;
            if !files.is_empty() {
                self.done
                    .entry(vehicle.to_string())
                    .or_default()
                    .extend(files);
            }
        }
        Ok(())
    }

    /// Completes every file; returns them: the run-wide tables, then per vehicle (sorted by
    /// id) its MCAP, layout and TUM files.
    pub fn finish(self) -> Result<Vec<PathBuf>, OutputError> {
        let mut run_wide = Vec::new();
        let mut by_vehicle = self.done;
        for s in self.sinks {
            for (v, p) in s.finish()? {
                match v {
                    None => run_wide.push(p),
                    Some(v) => by_vehicle.entry(v).or_default().push(p),
                }
            }
        }
        // Per vehicle, the kinds in sink order (MCAP and layout before TUM).
        let rank = |p: &PathBuf| {
            let n = p
                .file_name()
                .map(|n| n.to_string_lossy())
                .unwrap_or_default();
            if n.ends_with(".mcap") {
                0
            } else if n.ends_with(".foxglove-layout.json") {
                1
            } else if n.ends_with(".truth.tum") {
                3
            } else if n.ends_with(".diagnostics.csv") {
                4
            } else if n.ends_with(".dop.csv") {
                5
            } else {
                2
            }
        };
        for files in by_vehicle.values_mut() {
            files.sort_by_key(rank);
        }
        run_wide.extend(by_vehicle.into_values().flatten());
        Ok(run_wide)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Diagnostics;
    use crate::frames::GpsTime;
    use crate::output::RunInfo;

    fn estimate(vehicle: &str, k: usize) -> VehicleEstimate {
        VehicleEstimate {
            vehicle: vehicle.into(),
            time: GpsTime::new(2312, 1000.0 + 0.1 * k as f64),
            pos_m: [k as f64, 1.0, 260.0],
            vel_mps: [10.0, 0.0],
            clock_bias_m: 3.0,
            clock_drift_mps: 0.1,
            cov_xy_m2: [2.0, 0.5, 0.5, 1.0],
            lane: Some("e_0".into()),
            diag: Diagnostics::default(),
        }
    }

    fn truth_sample(vehicle: &str, k: usize) -> TruthSample {
        TruthSample {
            vehicle: vehicle.into(),
            time: GpsTime::new(2312, 1000.0 + 0.1 * k as f64),
            pos_m: [k as f64 + 0.5, 1.2, 260.0],
            lat_lon_h: [42.0, -83.0, 260.0],
            vel_mps: [10.0, 0.0],
            lane: Some("e_0".into()),
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
        }
    }

    /// Written as the estimator goes, a vehicle's files complete when it is done and the rest
    /// at the end, the files are the bytes of the whole-run writer; an estimate of a vehicle
    /// after it was done is refused.
    #[test]
    fn streamed_results_are_the_whole_run_files() {
        let map = crate::testkit::one_lane_map(100.0);
        let proj = NetProjection::from_location(&map.location, None).unwrap();
        let mut truth = Truth::default();
        // "a" drives 0-9, "b" 3-19; truth of both from before their first estimate to after
        // their last.
        for k in 0..22 {
            truth.samples.push(truth_sample("b", k));
            if k < 12 {
                truth.samples.push(truth_sample("a", k));
            }
        }
        let (stream, whole) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let mut w =
            ResultsWriter::create(stream.path(), &map, &proj, Some(&truth), OutputSet::all())
                .unwrap();
        let (mut all, mut all_bias) = (Vec::new(), Vec::new());
        for k in 0..20 {
            let ests: Vec<VehicleEstimate> = [("a", k < 10), ("b", k >= 3)]
                .iter()
                .filter(|(_, on)| *on)
                .map(|(v, _)| estimate(v, k))
                .collect();
            let biases: Vec<CommonBiasEstimate> = [9u8, 4]
                .iter()
                .map(|&prn| CommonBiasEstimate {
                    time: ests[0].time,
                    sat: crate::gnss::SatId::gps(prn),
                    bias_m: 0.1 * k as f64,
                    sigma_m: 1.0,
                })
                .collect();
            w.epoch(&ests, &biases).unwrap();
            all.extend(ests);
            all_bias.extend(biases);
            if k == 10 {
                w.vehicle_done("a").unwrap();
                assert!(stream.path().join("a.mcap").is_file());
                assert!(stream.path().join("a.truth.tum").is_file());
                assert!(!stream.path().join("b.mcap").exists());
            }
        }
        let err = w.epoch(&[estimate("a", 20)], &[]).unwrap_err();
        assert!(
            err.to_string().contains("after its observations ended"),
            "{err}"
        );
        let files = w.finish().unwrap();
        let info = RunInfo {
            method: "x".into(),
            run: "r".into(),
            noise_model: None,
            seed: None,
            run_time_s: None,
            epochs: 20,
            configuration: serde_json::Value::Null,
            coopnav_version: String::new(),
            outputs: OutputSet::all(),
            fault_exclusions: Default::default(),
            systems: Default::default(),
        };
        let data = super::super::MethodOutput {
            estimates: &all,
            common_bias: &all_bias,
            truth: Some(&truth),
        };
        let want = super::super::write_method_results(
            whole.path(),
            &info,
            &data,
            &map,
            &proj,
            OutputSet::all(),
        )
        .unwrap();
        let names = |v: &[PathBuf]| -> Vec<String> {
            v.iter()
                .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
                .collect()
        };
        let mut want_names = names(&want);
        assert_eq!(want_names.pop().as_deref(), Some("run.json"));
        assert_eq!(names(&files), want_names);
        // The two tables and tracks.geojson, then per vehicle MCAP, layout and two TUM files.
        assert_eq!(files.len(), 3 + 2 * 4);
        for n in want_names {
            let a = std::fs::read(stream.path().join(&n)).unwrap();
            let b = std::fs::read(whole.path().join(&n)).unwrap();
            assert!(a == b, "{n} differs");
        }
    }
}
