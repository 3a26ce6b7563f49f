//! Streaming readers for SUMO's `.net.xml` (into a [`crate::map::RoadMap`]) and FCD exports
//! (into [`Trajectories`]).
//!
//! Layered as the rest of coopnav's readers: file ([`read_net`], [`read_fcd`]) -> text (any
//! `BufRead`: [`parse_net`], [`parse_fcd`], [`FcdReader`]) -> a typed model of the format
//! ([`NetFile`], [`FcdTimestep`]) -> coopnav's types. Errors ([`SumoError`]) name the file,
//! line and column and what was expected; unknown elements and attributes are skipped.
mod error;
mod fcd;
mod net;
mod summary;
mod xml;

pub use error::SumoError;
pub use fcd::{
    parse_fcd, read_fcd, FcdReader, FcdTimestep, FcdVehicle, TrajectoriesBuilder,
};
pub use net::{
    allows_passenger, parse_net, parse_net_file, read_net, NetEdge, NetFile, NetLane,
    DEFAULT_LANE_WIDTH_M,
};
pub use summary::{NetSummary, TraceSummary, FUNCTIONS as SUMMARY_FUNCTIONS};
pub use xml::{file_kind, FileKind};

use serde::{Deserialize, Serialize};

/// Lane index value meaning "no lane".
pub const NO_LANE: u32 = u32::MAX;

/// One FCD sample of one vehicle. Compact on purpose: a city run has tens of millions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FcdSample {
    /// SUMO time (s).
    pub time_s: f64,
    /// Net x of SUMO's reference point, the front bumper centre (m).
    pub x_m: f64,
    /// Net y (m).
    pub y_m: f64,
    /// Height (m); 0 when the trace has no z (see [`VehicleTrack::has_z`]).
    pub z_m: f32,
    /// Heading, degrees clockwise from north.
    pub angle_deg: f32,
    /// Speed (m/s).
    pub speed_mps: f32,
    /// Index into [`Trajectories::lane_ids`], or [`NO_LANE`].
    pub lane: u32,
}

/// All samples of one vehicle, in time order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleTrack {
    /// SUMO vehicle id.
    pub id: String,
    /// Whether the samples carry z.
    pub has_z: bool,
    /// Samples in increasing time.
    pub samples: Vec<FcdSample>,
}

/// Trajectories of every vehicle of a trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Trajectories {
    /// Vehicles in order of first appearance.
    pub vehicles: Vec<VehicleTrack>,
    /// Interned lane ids referenced by [`FcdSample::lane`].
    pub lane_ids: Vec<String>,
    /// Number of `<timestep>` elements read (empty ones included).
    pub timesteps: usize,
}
