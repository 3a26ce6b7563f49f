//! Output files: one MCAP per vehicle (Foxglove well-known schemas plus coopnav's own), and
//! estimate tables (CSV, and TUM trajectories for `evo`).
//!
//! Every file is written atomically (temporary file + rename) and is byte-identical for the
//! same input.
use std::path::PathBuf;

pub mod csv;
pub mod mcap;
pub mod results;
pub mod schemas;
pub mod tum;

pub use self::csv::{
    read_common_bias_csv, read_estimates_csv, write_common_bias_csv, write_estimates_csv,
    COMMON_BIAS_CSV_HEADER, ESTIMATES_CSV_HEADER,
};
pub use self::mcap::{VehicleMcapWriter, FIX_VERTICAL_VARIANCE_M2, MAP_FRAME};
pub use self::results::{
    read_method_results, read_run_info, vehicle_file_stem, write_method_results, Collector,
    MethodResults, RunInfo,
};
pub use self::tum::{tum_from_estimates, tum_from_truth, write_tum, TumPose};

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

/// Heading (rad, counter-clockwise from east) of a horizontal velocity, or `previous` when the
/// speed is below `min_speed_mps` (a standing vehicle keeps its heading).
pub fn heading_from_velocity(vel_mps: [f64; 2], previous: f64, min_speed_mps: f64) -> f64 {
    if vel_mps[0].hypot(vel_mps[1]) >= min_speed_mps {
        vel_mps[1].atan2(vel_mps[0])
    } else {
        previous
    }
}

/// Speed (m/s) below which a velocity gives no heading for poses (MCAP, TUM).
pub const HEADING_MIN_SPEED_MPS: f64 = 0.2;

/// Quaternion `[x, y, z, w]` of a rotation by `yaw_rad` about the up axis.
pub fn yaw_quaternion(yaw_rad: f64) -> [f64; 4] {
    let (s, c) = (0.5 * yaw_rad).sin_cos();
    [0.0, 0.0, s, c]
}
