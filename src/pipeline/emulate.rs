//! `coopnav emulate`: a SUMO trace on its network to one run directory of pseudo-range logs,
//! after checking that the trace was driven on that network. The trace is read twice as a
//! stream (a first pass checks it and finds its vehicles, the second emulates it epoch by
//! epoch), so memory does not grow with its length.
use super::{input_err, io_err, relative_path, MapInput, PipelineError};
use crate::frames::Geodetic;
use crate::gnss::emulator::run_dir::RunDirWriter;
use crate::gnss::emulator::{
    check_sample, check_trace, emulate_into, synthetic_nav_for_span, widen_span, EmulateError,
    EmulationInputs, EmulatorConfig, Manifest, SampleSource, TraceVehicle, TrajectorySource,
    PRESET_NAMES,
};
use crate::gnss::rinex::ObsWriteOptions;
use crate::gnss::truth::Truth;
use crate::gnss::NavData;
use crate::map::buildings::Building;
use crate::map::RoadMap;
use crate::sumo::{FcdReader, FcdTimestep, TraceInterner};
use crate::trajectory::{FcdSample, NO_LANE};
use rayon::prelude::*;
use std::path::Path;

/// The configuration as the manifest records it: with Galileo, the receivers' inter-system
/// bias spread in use; a GPS-only run has none (it has no Galileo pseudo-range), so none is
/// recorded and its manifest is that of a run made before the emulator had one.
pub(crate) fn recorded_config(cfg: &EmulatorConfig) -> EmulatorConfig {
    let mut c = cfg.clone();
    let ck = &mut c.receiver_clock;
    ck.galileo_isb_sigma_m = c.galileo.then(|| ck.isb_sigma_m());
    c
}

/// The emulator preset named `name`, spelt with hyphens or underscores
/// (`paper_multipath` = `paper-multipath`); its canonical name (hyphens) is what outputs record.
pub fn preset_name(name: &str) -> Result<&'static str, String> {
    let n = name.trim().replace('_', "-");
    PRESET_NAMES
        .iter()
        .find(|p| **p == n)
        .copied()
        .ok_or_else(|| {
            format!(
                "unknown emulator preset {name:?}: expected one of {} (hyphens or underscores)",
                PRESET_NAMES.join(", ")
            )
        })
}

/// Smallest share of a trace's samples that must lie on their own lane of the network
/// ([`check_trace_on_net`]), and of a truth's samples whose lane the network has
/// ([`check_truth_on_map`]). SUMO puts every vehicle on its lane's centre line, so a trace
/// driven on the network matches all of its samples; another network matches almost none.
pub const MIN_LANE_MATCH_SHARE: f64 = 0.95;

/// How far beyond half its lane's width a trace's position may lie and still count as on its
/// lane (m): room for SUMO's rounding of positions and lane shapes.
const LANE_MATCH_TOLERANCE_M: f64 = 0.5;

/// How many of a trace's samples match the network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LaneMatch {
    /// Samples with a lane id.
    pub samples: usize,
    /// Of those, samples whose lane id the network has.
    pub lane_known: usize,
    /// Of those, samples whose position lies on that lane.
    pub on_lane: usize,
}

impl LaneMatch {
    /// Share of the samples on their lane (1 when no sample names a lane).
    pub fn share(&self) -> f64 {
        if self.samples == 0 {
            1.0
        } else {
            self.on_lane as f64 / self.samples as f64
        }
    }
}

impl std::ops::Add for LaneMatch {
    type Output = LaneMatch;
    fn add(self, b: LaneMatch) -> LaneMatch {
        LaneMatch {
            samples: self.samples + b.samples,
            lane_known: self.lane_known + b.lane_known,
            on_lane: self.on_lane + b.on_lane,
        }
    }
}

/// Whether samples lie on their lane of a network: what [`lane_match`] counts, one sample at
/// a time.
pub struct LaneMatcher<'a> {
    map: &'a RoadMap,
    by_id: std::collections::HashMap<&'a str, u32>,
    index: crate::map::index::LaneIndex,
}

impl<'a> LaneMatcher<'a> {
    /// For the lanes of `map`.
    pub fn new(map: &'a RoadMap) -> Self {
        LaneMatcher {
            map,
            by_id: (map.lanes.iter().enumerate())
                .map(|(i, l)| (l.id.as_str(), i as u32))
                .collect(),
            index: crate::map::index::LaneIndex::all_lanes(map),
        }
    }

    /// The network's lane of a trace's lane id, if it has one.
    pub fn map_lane(&self, id: &str) -> Option<u32> {
        self.by_id.get(id).copied()
    }

    /// Counts one sample at net position `p` on the network's lane `lane` (`None`: a lane
    /// the network does not have) into `m`; `near` is a reusable buffer.
    pub fn count(&self, m: &mut LaneMatch, lane: Option<u32>, p: [f64; 2], near: &mut Vec<u32>) {
        debug_assert!(self.map.lanes.len() >= self.by_id.len());
        m.samples += 1;
        let Some(lane) = lane else {
            return;
        };
        m.lane_known += 1;
        self.index.segments_near(p, LANE_MATCH_TOLERANCE_M, near);
        let on = near.iter().any(|&id| {
            let seg = &self.index.segments()[id as usize];
            seg.lane == lane as usize && seg.distance_m(p) <= LANE_MATCH_TOLERANCE_M
        });
        m.on_lane += usize::from(on);
    }
}

/// Counts the samples of `traj` whose lane exists in `map` and whose position lies on that
/// lane (within half its width plus [`LANE_MATCH_TOLERANCE_M`]).
pub fn lane_match(traj: &crate::sumo::Trajectories, map: &RoadMap) -> LaneMatch {
    let matcher = LaneMatcher::new(map);
    // Trace lane index -> map lane index.
    let lanes: Vec<Option<u32>> = (traj.lane_ids.iter())
        .map(|id| matcher.map_lane(id))
        .collect();
    traj.vehicles
        .par_iter()
        .map(|v| {
            let mut m = LaneMatch::default();
            let mut near = Vec::new();
            for s in v.samples.iter().filter(|s| s.lane != NO_LANE) {
                let lane = lanes.get(s.lane as usize).copied().flatten();
                matcher.count(&mut m, lane, [s.x_m, s.y_m], &mut near);
            }
            m
        })
        .reduce(LaneMatch::default, |a, b| a + b)
}

/// What a first pass over an FCD trace found ([`scan_trace_on_net`]): its vehicles in order
/// of first appearance, its time span and how it matches the network. A few numbers per
/// vehicle, whatever the trace's length.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceScan {
    /// The vehicles, in order of first appearance.
    pub vehicles: Vec<TraceVehicle>,
    /// SUMO time of the first and last sample (s).
    pub span_s: Option<(f64, f64)>,
    /// Samples that lie on their lane of the network.
    pub lane_match: LaneMatch,
}

/// The FCD file `fcd` as a [`SampleSource`]: read one timestep at a time, vehicles numbered
/// in order of first appearance (as [`crate::sumo::read_fcd`] orders them).
pub struct FcdSource {
    reader: FcdReader<Box<dyn std::io::BufRead>>,
    interner: TraceInterner,
    step: FcdTimestep,
}

impl FcdSource {
    /// Opens `fcd`.
    pub fn open(fcd: &Path) -> Result<Self, PipelineError> {
        Ok(FcdSource {
            reader: FcdReader::open(fcd).map_err(|e| input_err(fcd, e.to_string()))?,
            interner: TraceInterner::default(),
            step: FcdTimestep::default(),
        })
    }

    /// The next timestep as [`SampleSource::next_timestep`] gives it, with whether each
    /// vehicle is new.
    fn next(
        &mut self,
        mut each: impl FnMut(usize, bool, &FcdSample, &crate::sumo::FcdVehicle),
    ) -> Result<Option<f64>, crate::sumo::SumoError> {
        if !self.reader.read_timestep(&mut self.step)? {
            return Ok(None);
        }
        for v in &self.step.vehicles {
            let (vi, new, s) = self.interner.sample(self.step.time_s, v);
            each(vi, new, &s, v);
        }
        Ok(Some(self.step.time_s))
    }
}

impl SampleSource for FcdSource {
    fn next_timestep(
        &mut self,
        out: &mut Vec<(usize, FcdSample)>,
    ) -> Result<Option<f64>, EmulateError> {
        out.clear();
        self.next(|vi, _, s, _| out.push((vi, *s)))
            .map_err(|e| EmulateError::Trace(e.to_string()))
    }

    fn lane_ids(&self) -> &[String] {
        self.interner.lane_ids()
    }
}

/// Reads a SUMO network, then the FCD trace `fcd` once as a stream: its vehicles and span,
/// each sample checked (a non-finite value is refused, see [`check_sample`]) and matched to
/// the network, which is refused when the trace does not lie on its lanes
/// ([`check_trace_on_net`]).
pub fn scan_trace_on_net(
    net: &Path,
    fcd: &Path,
    origin: Option<Geodetic>,
) -> Result<(MapInput, TraceScan), PipelineError> {
    let map = MapInput::load(net, origin)?;
    let matcher = LaneMatcher::new(&map.map);
    let mut src = FcdSource::open(fcd)?;
    let mut scan = TraceScan {
        vehicles: Vec::new(),
        span_s: None,
        lane_match: LaneMatch::default(),
    };
    // Trace lane index -> map lane index (outer None: not looked up yet).
    let mut lanes: Vec<Option<Option<u32>>> = Vec::new();
    let mut near = Vec::new();
    let mut first_bad: Option<EmulateError> = None;
    loop {
        let more = src
            .next(|vi, new, s, fv| {
                if new {
                    scan.vehicles.push(TraceVehicle {
                        id: fv.id.clone(),
                        span_s: None,
                        has_z: false,
                    });
                }
                let v = &mut scan.vehicles[vi];
                if first_bad.is_none() {
                    first_bad = check_sample(&v.id, s).err();
                }
                v.has_z |= fv.z_m.is_some();
                v.span_s = Some(widen_span(v.span_s, s.time_s, s.time_s));
                scan.span_s = Some(widen_span(scan.span_s, s.time_s, s.time_s));
                if s.lane != NO_LANE {
                    let li = s.lane as usize;
                    if lanes.len() <= li {
                        lanes.resize(li + 1, None);
                    }
                    let lane = *lanes[li].get_or_insert_with(|| {
                        matcher.map_lane(fv.lane.as_deref().unwrap_or_default())
                    });
                    matcher.count(&mut scan.lane_match, lane, [s.x_m, s.y_m], &mut near);
                }
            })
            .map_err(|e| input_err(fcd, e.to_string()))?;
        if more.is_none() {
            break;
        }
    }
    check_lane_match(&scan.lane_match, fcd, &map)?;
    if let Some(e) = first_bad {
        return Err(input_err(fcd, format!("emulating: {e}")));
    }
    Ok((map, scan))
}

/// Refuses a trace that was not driven on `map`: fewer than [`MIN_LANE_MATCH_SHARE`] of its
/// samples lie on their own lane of the network (see [`lane_match`]).
pub fn check_trace_on_net(
    traj: &crate::sumo::Trajectories,
    fcd_path: &Path,
    map: &MapInput,
) -> Result<LaneMatch, PipelineError> {
    let m = lane_match(traj, &map.map);
    check_lane_match(&m, fcd_path, map)?;
    Ok(m)
}

/// [`check_trace_on_net`] given the trace's [`LaneMatch`].
fn check_lane_match(m: &LaneMatch, fcd_path: &Path, map: &MapInput) -> Result<(), PipelineError> {
    if m.share() < MIN_LANE_MATCH_SHARE {
        return Err(input_err(
            fcd_path,
            format!(
                "the trace does not match the network {}: {:.1} % of its {} samples lie on \
                 their lane of the network ({:.1} % name a lane it has; at least {:.0} % \
                 needed); pass the network the trace was made on",
                map.path.display(),
                100.0 * m.on_lane as f64 / m.samples as f64,
                m.samples,
                100.0 * m.lane_known as f64 / m.samples as f64,
                100.0 * MIN_LANE_MATCH_SHARE
            ),
        ));
    }
    Ok(())
}

/// Refuses a network that is not the one a run's truth was emulated on: fewer than
/// [`MIN_LANE_MATCH_SHARE`] of the truth samples with a lane name a lane of `map`.
pub fn check_truth_on_map(truth: &Truth, map: &RoadMap) -> Result<(), String> {
    let mut lanes = LaneCounts::default();
    for s in &truth.samples {
        lanes.add(s);
    }
    lanes.check_on_map(map)
}

/// How many truth samples are on each lane: what [`check_truth_on_map`] needs of a truth read
/// as a stream (a few numbers per lane, whatever the run's length).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LaneCounts(std::collections::HashMap<String, usize>);

impl LaneCounts {
    /// Counts one sample (those without a lane are not counted).
    pub fn add(&mut self, s: &crate::gnss::truth::TruthSample) {
        if let Some(l) = s.lane.as_deref() {
            match self.0.get_mut(l) {
                Some(n) => *n += 1,
                None => {
                    self.0.insert(l.to_string(), 1);
                }
            }
        }
    }

    /// [`check_truth_on_map`] on the samples counted.
    pub fn check_on_map(&self, map: &RoadMap) -> Result<(), String> {
        let ids: std::collections::HashSet<&str> =
            map.lanes.iter().map(|l| l.id.as_str()).collect();
        let (mut n, mut known) = (0usize, 0usize);
        for (l, &c) in &self.0 {
            n += c;
            if ids.contains(l.as_str()) {
                known += c;
            }
        }
        check_lane_share(n, known)
    }
}

fn check_lane_share(n: usize, known: usize) -> Result<(), String> {
    if n > 0 && (known as f64) < MIN_LANE_MATCH_SHARE * n as f64 {
        return Err(format!(
            "the network does not match this run: {:.1} % of its {n} truth samples are on a \
             lane the network has (at least {:.0} % needed); pass the network the run was \
             emulated on (manifest.json's net_path)",
            100.0 * known as f64 / n as f64,
            100.0 * MIN_LANE_MATCH_SHARE
        ));
    }
    Ok(())
}

/// Reads a SUMO network and an FCD trace driven on it, and refuses the pair when the trace does
/// not lie on the network's lanes ([`check_trace_on_net`]).
pub fn load_trace_on_net(
    net: &Path,
    fcd: &Path,
    origin: Option<Geodetic>,
) -> Result<(MapInput, crate::sumo::Trajectories), PipelineError> {
    let map = MapInput::load(net, origin)?;
    let traj = crate::sumo::read_fcd(fcd).map_err(|e| input_err(fcd, e.to_string()))?;
    check_trace_on_net(&traj, fcd, &map)?;
    Ok((map, traj))
}

/// A trace to emulate: in memory, or read as a stream from [`EmulateSpec::fcd_path`] after a
/// first pass ([`scan_trace_on_net`]).
#[derive(Debug, Clone, Copy)]
pub enum TraceInput<'a> {
    /// The whole trace in memory ([`load_trace_on_net`]).
    Memory(&'a crate::sumo::Trajectories),
    /// What a first pass over the FCD file found; the emulator reads the file again.
    Stream(&'a TraceScan),
}

impl TraceInput<'_> {
    /// Number of vehicles.
    pub fn vehicles(&self) -> usize {
        match self {
            TraceInput::Memory(t) => t.vehicles.len(),
            TraceInput::Stream(s) => s.vehicles.len(),
        }
    }
}

/// What one emulated run is made from: see [`emulate_run`].
#[derive(Debug, Clone, Copy)]
pub struct EmulateSpec<'a> {
    /// The trace.
    pub trace: TraceInput<'a>,
    /// Its network (checked against the trace by [`load_trace_on_net`]).
    pub map: &'a MapInput,
    /// The FCD file the trace was read from.
    pub fcd_path: &'a Path,
    /// Scenario name for the manifest.
    pub scenario: &'a str,
    /// Preset the configuration started from (canonical name, [`preset_name`]).
    pub preset: &'a str,
    /// The complete emulator configuration.
    pub cfg: &'a EmulatorConfig,
    /// The configuration file merged over the preset, if any (recorded in the manifest).
    pub config_path: Option<&'a Path>,
    /// A RINEX navigation file and its contents, instead of the synthetic constellation.
    pub nav: Option<(&'a Path, &'a NavData)>,
    /// Seed of every random process.
    pub seed: u64,
    /// The urban model's buildings from a polygon file and that file ([`load_buildings`]);
    /// `None`: the city-block model (when the configuration has the urban model).
    pub buildings: Option<(&'a Path, &'a [Building])>,
}

/// The polygon file that goes with the network `net` when none is given: `STEM.poly.xml` (or
/// `.poly.xml.gz`) beside `NET_DIR/STEM.net.xml[.gz]`, if it exists. The urban model uses it
/// instead of the city-block model, so that a shipped scenario with buildings in its source
/// gets them.
pub fn buildings_file_for(net: &Path) -> Option<std::path::PathBuf> {
    let name = net.file_name()?.to_string_lossy().into_owned();
    let stem = name
        .strip_suffix(".net.xml.gz")
        .or_else(|| name.strip_suffix(".net.xml"))?;
    let dir = net.parent()?;
    [".poly.xml", ".poly.xml.gz"]
        .iter()
        .map(|ext| dir.join(format!("{stem}{ext}")))
        .find(|p| p.is_file())
}

/// Reads the buildings of the polygon file `path` with the heights of `cfg`'s urban model,
/// refusing a file made for another network (its `<location>` netOffset differs from
/// `map`'s) and one without buildings.
pub fn load_buildings(
    path: &Path,
    cfg: &EmulatorConfig,
    map: &MapInput,
) -> Result<Vec<Building>, PipelineError> {
    let heights = cfg
        .urban
        .as_ref()
        .map(|u| u.poly.clone())
        .unwrap_or_default();
    let b =
        crate::sumo::read_buildings(path, &heights).map_err(|e| input_err(path, e.to_string()))?;
    if let Some(loc) = &b.location {
        let (a, n) = (loc.net_offset_m, map.map.location.net_offset_m);
        if (a[0] - n[0]).abs() > 0.01 || (a[1] - n[1]).abs() > 0.01 {
            return Err(input_err(
                path,
                format!(
                    "made for another network: its netOffset {:.2},{:.2} is not the network's \
                     {:.2},{:.2} ({})",
                    a[0],
                    a[1],
                    n[0],
                    n[1],
                    map.path.display()
                ),
            ));
        }
    }
    if b.buildings.is_empty() {
        return Err(input_err(
            path,
            format!(
                "no building polygons (type \"building\" or \"building.*\"; {} other polygons)",
                b.other_polygons
            ),
        ));
    }
    Ok(b.buildings)
}

/// The buildings of a run under `cfg` on the network `map`: none without the urban model;
/// else `given` (a polygon file), else the network's own polygon file
/// ([`buildings_file_for`]), else none (the emulator then makes the city-block model).
pub fn resolve_buildings(
    cfg: &EmulatorConfig,
    map: &MapInput,
    given: Option<&Path>,
) -> Result<Option<(std::path::PathBuf, Vec<Building>)>, PipelineError> {
    if cfg.urban.is_none() {
        return match given {
            Some(p) => Err(input_err(
                p,
                "--buildings needs the urban model: use --preset urban (or an [urban] table in \
                 --config)"
                    .to_string(),
            )),
            None => Ok(None),
        };
    }
    let path = match given {
        Some(p) => Some(p.to_path_buf()),
        None => buildings_file_for(&map.path),
    };
    match path {
        None => Ok(None),
        Some(p) => {
            let b = load_buildings(&p, cfg, map)?;
            Ok(Some((p, b)))
        }
    }
}

/// Emulates one run into `out` (what `coopnav emulate` writes: `obs/`, `nav.rnx`, `truth/`,
/// `manifest.json`), through [`write_run_dir_atomic`]. The manifest records the input files
/// relative to `out` ([`relative_path`]), so the run finds them from wherever it is read as long
/// as it moves with them. `vehicle_done` is called once per emulated vehicle, from any thread.
pub fn emulate_run(
    spec: &EmulateSpec,
    out: &Path,
    vehicle_done: &(dyn Fn() + Sync),
) -> Result<Manifest, PipelineError> {
    let synthetic;
    let nav = match spec.nav {
        Some((_, n)) => n,
        None => {
            let span = match spec.trace {
                TraceInput::Memory(t) => TraceVehicle::of(t)
                    .iter()
                    .filter_map(|v| v.span_s)
                    .fold(None, |a, (x, y)| Some(widen_span(a, x, y))),
                TraceInput::Stream(s) => s.span_s,
            };
            synthetic = synthetic_nav_for_span(span, spec.cfg);
            &synthetic
        }
    };
    let rel = |p: &Path| relative_path(p, out).display().to_string();
    let manifest = Manifest {
        scenario: spec.scenario.to_string(),
        net_path: rel(&spec.map.path),
        fcd_path: rel(spec.fcd_path),
        nav_path: spec.nav.map(|(p, _)| rel(p)),
        buildings_path: spec.buildings.map(|(p, _)| rel(p)),
        preset: spec.preset.to_string(),
        config_path: spec.config_path.map(rel),
        seed: spec.seed,
        config: recorded_config(spec.cfg),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        vehicles: 0,
        vehicle_epochs: 0,
        obs_files: Default::default(),
    };
    let opts = ObsWriteOptions {
        comments: vec![
            format!(
                "coopnav emulate, preset {}, seed {}",
                spec.preset, spec.seed
            ),
            "antenna: vehicle centre, half a length behind SUMO's bumper".into(),
        ],
        ..ObsWriteOptions::default()
    };
    let inputs = EmulationInputs {
        map: &spec.map.map,
        proj: &spec.map.proj,
        nav,
        cfg: spec.cfg,
        seed: spec.seed,
        buildings: spec.buildings.map(|(_, b)| b),
    };
    let emulating = |e: EmulateError| match e {
        EmulateError::Output(e) => input_err(out, format!("writing the run directory: {e}")),
        e => input_err(spec.fcd_path, format!("emulating: {e}")),
    };
    let staging = crate::util::AtomicDir::create(out).map_err(io_err(out))?;
    let mut writer = RunDirWriter::create(staging.path(), opts)
        .map_err(|e| input_err(out, format!("writing the run directory: {e}")))?;
    let nav_used = match spec.trace {
        TraceInput::Memory(traj) => {
            check_trace(traj, spec.cfg).map_err(emulating)?;
            let vehicles = TraceVehicle::of(traj);
            let mut src = TrajectorySource::new(traj);
            emulate_into(&inputs, &vehicles, &mut src, &mut writer, vehicle_done)
        }
        TraceInput::Stream(scan) => {
            let mut src = FcdSource::open(spec.fcd_path)?;
            emulate_into(&inputs, &scan.vehicles, &mut src, &mut writer, vehicle_done)
        }
    }
    .map_err(emulating)?;
    let m = writer
        .finish(&nav_used, &manifest)
        .map_err(|e| input_err(out, format!("writing the run directory: {e}")))?;
    staging.commit().map_err(io_err(out))?;
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes the first `secs` of the shipped grid trace as FCD with the changes a streaming
    /// emulator must get right: samples every 0.3 s (epochs between samples are
    /// interpolated), the first vehicle missing for 1.8 s (within the interpolation gap: its
    /// epochs there need samples 1.8 s ahead) and gone for 5 s (beyond it: no epochs), and a
    /// vehicle that comes after the others and ends before them.
    fn gappy_grid_fcd(path: &Path, secs: f64) {
        use std::fmt::Write as _;
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let traj = crate::sumo::read_fcd(&root.join("traces/grid.fcd.xml.gz")).unwrap();
        let mut steps: std::collections::BTreeMap<i64, Vec<String>> = Default::default();
        for (vi, v) in traj.vehicles.iter().enumerate() {
            for s in &v.samples {
                let ms = (s.time_s * 1000.0).round() as i64;
                if ms % 300 != 0 || s.time_s > secs {
                    continue;
                }
                if vi == 0 && ((4.0..5.5).contains(&s.time_s) || (10.0..15.0).contains(&s.time_s)) {
                    continue;
                }
                let mut rec = String::new();
                write!(
                    rec,
                    r#"<vehicle id="{}" x="{:.2}" y="{:.2}" angle="{:.2}" type="car" speed="{:.2}" pos="0.00" lane="{}" slope="0.00"/>"#,
                    v.id, s.x_m, s.y_m, s.angle_deg, s.speed_mps, traj.lane_ids[s.lane as usize]
                )
                .unwrap();
                // The short-lived vehicle: a copy of vehicle 1 between 20 and 23 s.
                let late = (vi == 1 && (20.0..23.0).contains(&s.time_s))
                    .then(|| rec.replace(&format!(r#"id="{}""#, v.id), r#"id="late""#));
                let step = steps.entry(ms).or_default();
                step.push(rec);
                step.extend(late);
            }
        }
        let mut text = String::from("<fcd-export>\n");
        for (ms, recs) in &steps {
            writeln!(text, r#"<timestep time="{:.2}">"#, *ms as f64 / 1000.0).unwrap();
            for r in recs {
                writeln!(text, "  {r}").unwrap();
            }
            text.push_str("</timestep>\n");
        }
        text.push_str("</fcd-export>\n");
        std::fs::write(path, text).unwrap();
    }

    fn files_of(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
        let mut out = std::collections::BTreeMap::new();
        for sub in ["", "obs", "truth"] {
            for e in std::fs::read_dir(dir.join(sub)).unwrap() {
                let e = e.unwrap();
                if e.file_type().unwrap().is_file() {
                    let name = format!("{sub}/{}", e.file_name().to_string_lossy());
                    out.insert(name, std::fs::read(e.path()).unwrap());
                }
            }
        }
        out
    }

    /// `coopnav emulate` reads the trace as a stream and writes each vehicle when it ends;
    /// the run directory is the one the whole run emulated in memory gives
    /// ([`crate::gnss::emulator::emulate`] + [`write_run_dir`]), and every vehicle has
    /// exactly the epochs the interpolation rule gives it (epochs between samples at most
    /// `max_interpolation_gap_s` apart, none across its 5 s absence), in the trace's order
    /// although a later vehicle ends first.
    #[test]
    fn streamed_emulation_writes_the_files_of_the_run_in_memory() {
        use crate::gnss::emulator::run_dir::write_run_dir;
        let dir = tempfile::tempdir().unwrap();
        let fcd = dir.path().join("gappy.fcd.xml");
        gappy_grid_fcd(&fcd, 40.0);
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let net = root.join("maps/grid.net.xml");
        let (map, scan) = scan_trace_on_net(&net, &fcd, None).unwrap();
        let traj = crate::sumo::read_fcd(&fcd).unwrap();
        assert_eq!(scan.vehicles, TraceVehicle::of(&traj));
        assert_eq!(scan.lane_match, lane_match(&traj, &map.map));
        let cfg = EmulatorConfig::realistic();
        let spec = |trace| EmulateSpec {
            trace,
            map: &map,
            fcd_path: &fcd,
            scenario: "gappy",
            preset: "realistic",
            cfg: &cfg,
            config_path: None,
            nav: None,
            seed: 4,
            buildings: None,
        };
        let streamed = dir.path().join("streamed");
        let m = emulate_run(&spec(TraceInput::Stream(&scan)), &streamed, &|| {}).unwrap();
        let memory = dir.path().join("memory");
        emulate_run(&spec(TraceInput::Memory(&traj)), &memory, &|| {}).unwrap();
        // The whole run in memory, then written.
        let nav = crate::gnss::emulator::synthetic_nav_for(&traj, &cfg);
        let run =
            crate::gnss::emulator::emulate(&traj, &map.map, &map.proj, &nav, &cfg, 4).unwrap();
        let whole = dir.path().join("whole");
        let opts = ObsWriteOptions {
            comments: vec![
                "coopnav emulate, preset realistic, seed 4".into(),
                "antenna: vehicle centre, half a length behind SUMO's bumper".into(),
            ],
            ..ObsWriteOptions::default()
        };
        // The manifest records paths relative to its directory, the same from each sibling.
        let mut template = m.clone();
        template.obs_files.clear();
        write_run_dir(&whole, &run, &template, &opts).unwrap();
        let (a, b, c) = (files_of(&streamed), files_of(&memory), files_of(&whole));
        assert!(a.len() > 20, "{} files", a.len());
        assert_eq!(a.keys().collect::<Vec<_>>(), c.keys().collect::<Vec<_>>());
        for (name, bytes) in &a {
            assert!(
                *bytes == b[name],
                "{name}: streamed and in-memory trace differ"
            );
            assert!(*bytes == c[name], "{name}: streamed and whole run differ");
        }
        // Epochs per vehicle, by the rule, from the trace itself.
        let rate = cfg.rate_hz;
        let mut want: Vec<(String, usize)> = Vec::new();
        for v in &traj.vehicles {
            let (t0, t1) = (v.samples[0].time_s, v.samples.last().unwrap().time_s);
            let n = ((t0 * rate - 1e-6).ceil() as i64..=(t1 * rate + 1e-6).floor() as i64)
                .filter(|&k| {
                    let t = k as f64 / rate;
                    v.samples.iter().any(|s| (s.time_s - t).abs() < 1e-6)
                        || v.samples.windows(2).any(|w| {
                            w[0].time_s < t
                                && t < w[1].time_s
                                && w[1].time_s - w[0].time_s <= cfg.max_interpolation_gap_s
                        })
                })
                .count();
            want.push((v.id.clone(), n));
        }
        let truth = String::from_utf8(a["truth/vehicles.csv"].clone()).unwrap();
        let mut got: Vec<(String, usize)> = Vec::new();
        for line in truth.lines().skip(1) {
            let id = line.split(',').next().unwrap().to_string();
            match got.last_mut() {
                Some((last, n)) if *last == id => *n += 1,
                _ => got.push((id, 1)),
            }
        }
        assert_eq!(got, want);
        let late = traj.vehicles.iter().position(|v| v.id == "late").unwrap();
        assert!(late > 1);
        assert!(traj.vehicles[..late]
            .iter()
            .any(|v| v.samples.last().unwrap().time_s > 23.0));
        assert_eq!(m.vehicle_epochs, want.iter().map(|w| w.1).sum::<usize>());
    }

    /// The urban model takes a given polygon file, else the network's own, else none (the
    /// block model); a file for another network, one without buildings and buildings without
    /// the urban model are refused with the file named.
    #[test]
    fn buildings_are_found_checked_and_refused_where_they_do_not_fit() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let motorway = MapInput::load(&root.join("maps/motorway.net.xml"), None).unwrap();
        let grid = MapInput::load(&root.join("maps/grid.net.xml"), None).unwrap();
        let poly = root.join("maps/motorway.poly.xml");
        assert_eq!(buildings_file_for(&motorway.path), Some(poly.clone()));
        assert_eq!(buildings_file_for(&grid.path), None);
        assert_eq!(preset_name("urban").unwrap(), "urban");
        let urban = EmulatorConfig::urban();
        let (p, b) = resolve_buildings(&urban, &motorway, None).unwrap().unwrap();
        assert_eq!(p, poly);
        assert!(b.len() > 10, "{} buildings", b.len());
        assert!(resolve_buildings(&urban, &grid, None).unwrap().is_none());
        assert!(
            resolve_buildings(&EmulatorConfig::realistic(), &motorway, None)
                .unwrap()
                .is_none()
        );
        let e = resolve_buildings(&EmulatorConfig::realistic(), &grid, Some(&poly))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("motorway.poly.xml") && e.contains("urban"),
            "{e}"
        );
        let e = resolve_buildings(&urban, &grid, Some(&poly))
            .unwrap_err()
            .to_string();
        assert!(e.contains("made for another network"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let empty = dir.path().join("x.poly.xml");
        std::fs::write(
            &empty,
            "<additional><poly id=\"a\" type=\"landuse\" shape=\"0,0 1,0 1,1\"/></additional>",
        )
        .unwrap();
        let e = resolve_buildings(&urban, &grid, Some(&empty))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("x.poly.xml") && e.contains("no building polygons"),
            "{e}"
        );
    }

    #[test]
    fn shipped_traces_lie_on_their_networks_and_not_on_the_others() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let load = |sc: &str| {
            let net = root.join(format!("maps/{sc}.net.xml"));
            let fcd = ["xml", "xml.gz"]
                .iter()
                .map(|e| root.join(format!("traces/{sc}.fcd.{e}")))
                .find(|p| p.is_file())
                .unwrap();
            (
                MapInput::load(&net, None).unwrap(),
                crate::sumo::read_fcd(&fcd).unwrap(),
            )
        };
        let sc = ["intersection", "grid", "curved"];
        let data: Vec<_> = sc.iter().map(|s| load(s)).collect();
        for (i, (map, _)) in data.iter().enumerate() {
            for (j, (_, traj)) in data.iter().enumerate() {
                let m = lane_match(traj, &map.map);
                if i == j {
                    assert_eq!(m.on_lane, m.samples, "{}", sc[i]);
                } else {
                    assert!(m.share() < 0.05, "{} on {}: {m:?}", sc[j], sc[i]);
                }
            }
        }
    }
}
