//! Output files: one MCAP per vehicle (Foxglove well-known schemas plus coopnav's own), and
//! estimate tables (CSV, and TUM trajectories for `evo`).
//!
//! Every file is written atomically (temporary file + rename) and is byte-identical for the
//! same input.
use std::path::PathBuf;

pub mod csv;
pub mod diagnostics;
pub mod geojson;
pub mod mcap;
pub mod results;
pub mod schemas;
pub mod sink;
pub mod tum;

pub use self::csv::{
    as_written, bias_as_written, read_common_bias_csv, read_estimates_csv, write_common_bias_csv,
    write_estimates_csv, COMMON_BIAS_CSV_HEADER, ESTIMATES_CSV_HEADER,
};
pub use self::mcap::{VehicleMcapWriter, FIX_VERTICAL_VARIANCE_M2, MAP_FRAME};
pub use self::results::{
    add_fault_exclusions, fault_exclusions, read_method_results, read_run_info, vehicle_file_stem,
    write_method_results, write_run_info, Collector, FaultExclusions, MethodOutput, MethodResults,
    OutputKind, OutputSet, RunInfo, RunSystems,
};
pub use self::sink::{CsvSink, McapSink, ResultsWriter, Sink, TruthSource, TumSink};
pub use self::tum::{tum_from_estimates, tum_from_truth, write_tum, TumPose, TumWriter};

/// Errors writing or reading output files.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The file could not be created, written or read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The MCAP library refused a record.
    #[error("{}: MCAP: {source}", path.display())]
    Mcap {
        /// The file.
        path: PathBuf,
        /// The MCAP library's error.
        source: ::mcap::McapError,
    },
    /// A value to be written is NaN or infinite (the estimator failed upstream).
    #[error("{}: vehicle {vehicle} at GPS week {week} tow {tow_s} s: {what} is not finite", path.display())]
    NonFinite {
        /// The file.
        path: PathBuf,
        /// Vehicle (or `common bias`).
        vehicle: String,
        /// GPS week of the epoch.
        week: i32,
        /// GPS seconds of week of the epoch.
        tow_s: f64,
        /// Which value.
        what: &'static str,
    },
    /// A record of another vehicle was given to a per-vehicle writer.
    #[error("{}: record of vehicle {got:?} given to the file of vehicle {expected:?}", path.display())]
    WrongVehicle {
        /// The file.
        path: PathBuf,
        /// The writer's vehicle.
        expected: String,
        /// The record's vehicle.
        got: String,
    },
    /// The run's truth could not be read.
    #[error(transparent)]
    Truth(#[from] crate::gnss::truth::TruthError),
    /// A table could not be parsed.
    #[error("{}:{line}: column {column:?}: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// Column name (or `header`).
        column: String,
        /// What was expected.
        message: String,
    },
}

/// Creates the parent directory of an output file if it is missing.
pub(crate) fn ensure_parent(path: &std::path::Path) -> Result<(), OutputError> {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => {
            std::fs::create_dir_all(d).map_err(|source| OutputError::Io {
                path: d.to_path_buf(),
                source,
            })
        }
        _ => Ok(()),
    }
}

/// What every vehicle's output file needs of the map, built once per run and shared by the
/// writers of all its vehicles ([`PoseYaw`]'s lane index, MCAP's lane lines and map metadata),
/// so that a vehicle on the road costs its own state, not a copy of the map.
pub struct OutputMap {
    index: crate::map::LaneIndex,
    by_id: std::collections::HashMap<String, usize>,
    pub(crate) lines: Vec<mcap::LaneLine>,
    pub(crate) proj_parameter: String,
    pub(crate) net_offset_m: [f64; 2],
}

impl OutputMap {
    /// The shared view of `map` (its vehicle lanes).
    pub fn new(map: &crate::map::RoadMap) -> std::sync::Arc<Self> {
        let by_id = map
            .lanes
            .iter()
            .enumerate()
            .filter(|(_, l)| l.allows_vehicles)
            .map(|(i, l)| (l.id.clone(), i))
            .collect();
        std::sync::Arc::new(OutputMap {
            index: crate::map::LaneIndex::from_map(map),
            by_id,
            lines: mcap::LaneLine::of_map(map),
            proj_parameter: map.location.proj_parameter.clone(),
            net_offset_m: map.location.net_offset_m,
        })
    }
}

/// The yaw of the poses of one vehicle (MCAP, TUM): the direction of the velocity when the speed
/// is at least [`HEADING_MIN_SPEED_MPS`]; below it, the yaw held from before; and where there is
/// none yet (a vehicle standing from its first epoch on), the direction of its lane at its
/// position (the lane named, else the nearest vehicle lane), 0 only on a map without lanes.
pub struct PoseYaw {
    map: std::sync::Arc<OutputMap>,
    near: Vec<u32>,
    yaw_rad: Option<f64>,
}

/// How far (m) from a standing vehicle's first pose a lane is looked for when its own lane is
/// not known; beyond it the yaw is 0 (east).
const YAW_LANE_SEARCH_M: f64 = 50.0;

impl PoseYaw {
    /// For one vehicle on `map`.
    pub fn new(map: &std::sync::Arc<OutputMap>) -> Self {
        PoseYaw {
            map: map.clone(),
            near: Vec::new(),
            yaw_rad: None,
        }
    }

    /// The yaw (rad, counter-clockwise from east) of the next pose, at `pos_m` with velocity
    /// `vel_mps` on `lane` (if known).
    pub fn next(&mut self, pos_m: [f64; 3], vel_mps: [f64; 2], lane: Option<&str>) -> f64 {
        let p = [pos_m[0], pos_m[1]];
        let yaw = if vel_mps[0].hypot(vel_mps[1]) >= HEADING_MIN_SPEED_MPS {
            vel_mps[1].atan2(vel_mps[0])
        } else if let Some(y) = self.yaw_rad {
            y
        } else {
            let m = &*self.map;
            let named = lane
                .and_then(|id| m.by_id.get(id))
                .and_then(|&i| m.index.lane_heading_at(i, p));
            named
                .or_else(|| {
                    // The nearest centre line (ties: the lower segment id).
                    m.index.segments_near(p, YAW_LANE_SEARCH_M, &mut self.near);
                    let segs = m.index.segments();
                    self.near
                        .iter()
                        .map(|&id| &segs[id as usize])
                        .map(|s| (s.project(p).distance_m, s.heading_rad))
                        .fold(None, |best: Option<(f64, f64)>, c| match best {
                            Some(b) if b.0 <= c.0 => Some(b),
                            _ => Some(c),
                        })
                        .map(|(_, h)| h)
                })
                .unwrap_or(0.0)
        };
        self.yaw_rad = Some(yaw);
        yaw
    }
}

/// Speed (m/s) below which a velocity gives no heading for poses (MCAP, TUM: [`PoseYaw`]).
pub const HEADING_MIN_SPEED_MPS: f64 = 0.2;

/// Quaternion `[x, y, z, w]` of a rotation by `yaw_rad` about the up axis.
pub fn yaw_quaternion(yaw_rad: f64) -> [f64; 4] {
    let (s, c) = (0.5 * yaw_rad).sin_cos();
    [0.0, 0.0, s, c]
}
