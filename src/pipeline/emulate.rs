//! `coopnav emulate`: a SUMO trace on its network to one run directory of pseudo-range logs,
//! after checking that the trace was driven on that network.
use super::{input_err, io_err, relative_path, MapInput, PipelineError};
use crate::frames::Geodetic;
use crate::gnss::emulator::run_dir::write_run_dir;
use crate::gnss::emulator::{
    emulate_with_progress, synthetic_nav_for, EmulatorConfig, Manifest, PRESET_NAMES,
};
use crate::gnss::rinex::{write_nav, write_obs, ObsWriteOptions};
use crate::gnss::truth::Truth;
use crate::gnss::{NavData, ObsLog};
use crate::map::buildings::Building;
use crate::map::RoadMap;
use rayon::prelude::*;
use std::path::Path;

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

/// Counts the samples of `traj` whose lane exists in `map` and whose position lies on that
/// lane (within half its width plus [`LANE_MATCH_TOLERANCE_M`]).
pub fn lane_match(traj: &crate::sumo::Trajectories, map: &RoadMap) -> LaneMatch {
    let by_id: std::collections::HashMap<&str, u32> = map
        .lanes
        .iter()
        .enumerate()
        .map(|(i, l)| (l.id.as_str(), i as u32))
        .collect();
    // Trace lane index -> map lane index.
    let lanes: Vec<Option<u32>> = traj
        .lane_ids
        .iter()
        .map(|id| by_id.get(id.as_str()).copied())
        .collect();
    let index = crate::map::index::LaneIndex::all_lanes(map);
    traj.vehicles
        .par_iter()
        .map(|v| {
            let mut m = LaneMatch::default();
            let mut near = Vec::new();
            for s in v.samples.iter().filter(|s| s.lane != crate::sumo::NO_LANE) {
                m.samples += 1;
                let Some(lane) = lanes.get(s.lane as usize).copied().flatten() else {
                    continue;
                };
                m.lane_known += 1;
                let p = [s.x_m, s.y_m];
                index.segments_near(p, LANE_MATCH_TOLERANCE_M, &mut near);
                let on = near.iter().any(|&id| {
                    let seg = &index.segments()[id as usize];
                    seg.lane == lane as usize && seg.distance_m(p) <= LANE_MATCH_TOLERANCE_M
                });
                m.on_lane += usize::from(on);
            }
            m
        })
        .reduce(LaneMatch::default, |a, b| LaneMatch {
            samples: a.samples + b.samples,
            lane_known: a.lane_known + b.lane_known,
            on_lane: a.on_lane + b.on_lane,
        })
}

/// Refuses a trace that was not driven on `map`: fewer than [`MIN_LANE_MATCH_SHARE`] of its
/// samples lie on their own lane of the network (see [`lane_match`]).
pub fn check_trace_on_net(
    traj: &crate::sumo::Trajectories,
    fcd_path: &Path,
    map: &MapInput,
) -> Result<LaneMatch, PipelineError> {
    let m = lane_match(traj, &map.map);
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
    Ok(m)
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

/// What one emulated run is made from: see [`emulate_run`].
#[derive(Debug, Clone, Copy)]
pub struct EmulateSpec<'a> {
    /// The trace.
    pub traj: &'a crate::sumo::Trajectories,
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
            synthetic = synthetic_nav_for(spec.traj, spec.cfg);
            &synthetic
        }
    };
    let run = emulate_with_progress(
        spec.traj,
        &spec.map.map,
        &spec.map.proj,
        nav,
        spec.cfg,
        spec.seed,
        spec.buildings.map(|(_, b)| b),
        vehicle_done,
    )
    .map_err(|e| input_err(spec.fcd_path, format!("emulating: {e}")))?;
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
        config: spec.cfg.clone(),
        coopnav_version: env!("CARGO_PKG_VERSION").to_string(),
        vehicles: run.logs.len(),
        vehicle_epochs: run.truth.samples.len(),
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
    let obs = |w: &mut dyn std::io::Write, log: &ObsLog| {
        let mut w = w;
        write_obs(&mut w, log, &opts)
    };
    let navw = |w: &mut dyn std::io::Write, n: &NavData| {
        let mut w = w;
        write_nav(&mut w, n)
    };
    write_run_dir_atomic(out, &run, &manifest, &obs, &navw)
}

/// Writes a run directory as [`write_run_dir`] does, but into a temporary directory beside
/// `out` that is renamed to `out` when complete ([`crate::util::AtomicDir`]): an interrupted
/// emulation leaves no directory that looks like a run (observation files and a NAV file would
/// pass for a user's RINEX set), only `.NAME.tmp-PID`, which finders skip and the next write
/// of `out` removes. Whether an existing `out` may be replaced is the caller's decision
/// ([`check_output_dir`]).
pub fn write_run_dir_atomic(
    out: &Path,
    run: &crate::gnss::emulator::EmulatedRun,
    manifest: &Manifest,
    obs: crate::gnss::emulator::run_dir::ObsEncoder,
    nav: crate::gnss::emulator::run_dir::NavEncoder,
) -> Result<Manifest, PipelineError> {
    let staging = crate::util::AtomicDir::create(out).map_err(io_err(out))?;
    let m = write_run_dir(staging.path(), run, manifest, obs, nav)
        .map_err(|e| input_err(out, format!("writing the run directory: {e}")))?;
    staging.commit().map_err(io_err(out))?;
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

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
