//! Ground truth of an emulated run: what the emulator knows and the estimators never read.
//!
//! OWNER: emulator helper (file format: CSV files in `truth/` of a run directory, documented
//! in the README; readers and writers here).
use crate::frames::GpsTime;
use serde::{Deserialize, Serialize};

/// A vehicle's true state at one epoch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthSample {
    /// Vehicle id.
    pub vehicle: String,
    /// Epoch (GPS).
    pub time: GpsTime,
    /// Antenna position in net coordinates x, y and height z (m).
    pub pos_m: [f64; 3],
    /// Geodetic latitude (deg), longitude (deg), ellipsoidal height (m).
    pub lat_lon_h: [f64; 3],
    /// True horizontal velocity east, north (m/s).
    pub vel_mps: [f64; 2],
    /// Lane the vehicle is on (from SUMO), if any.
    pub lane: Option<String>,
    /// True receiver clock bias (m).
    pub clock_bias_m: f64,
    /// True receiver clock drift (m/s).
    pub clock_drift_mps: f64,
}

/// The true common error of one satellite at one epoch: everything the receivers share
/// (satellite clock/orbit residual, ionosphere and troposphere not removed by the broadcast
/// models), as seen from the group's centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruthCommonBias {
    /// Epoch.
    pub time: GpsTime,
    /// Satellite PRN.
    pub prn: u8,
    /// Common error (m).
    pub common_m: f64,
}

/// One pseudo-range that carries multipath.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthMultipath {
    /// Epoch.
    pub time: GpsTime,
    /// Vehicle id.
    pub vehicle: String,
    /// Satellite PRN.
    pub prn: u8,
    /// Multipath error (m).
    pub multipath_m: f64,
}

/// All truth of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Truth {
    /// Vehicle states, grouped by vehicle, each in time order.
    pub samples: Vec<TruthSample>,
    /// Common errors per satellite and epoch.
    pub common_bias: Vec<TruthCommonBias>,
    /// Multipath-affected pseudo-ranges.
    pub multipath: Vec<TruthMultipath>,
}
