//! The road map: lanes as centre polylines with width and direction of travel, and the
//! queries on them: one lane geometry ([`LaneSegment`], mitred straight pieces), one spatial
//! index behind every query ([`LaneIndex`]), and the probability that a Gaussian lies on a
//! lane ([`prob`]).
//!
//! Knows nothing of XML: [`crate::sumo`] builds a [`RoadMap`] from a `.net.xml` file.
pub mod buildings;
mod grid;
pub mod index;
pub mod prob;
pub mod segment;

use crate::frames::NetLocation;
use serde::{Deserialize, Serialize};

pub use index::LaneIndex;
pub use segment::{LaneSegment, SegmentProjection};

/// What an edge is for, from SUMO's `function` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EdgeFunction {
    /// An ordinary road edge (no `function` attribute, or `normal`).
    Normal,
    /// A junction-internal edge (id starts with `:`).
    Internal,
    /// A connector edge (macroscopic-model source/sink).
    Connector,
    /// A pedestrian crossing.
    Crossing,
    /// A pedestrian walking area.
    WalkingArea,
}

/// One lane of the network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lane {
    /// SUMO lane id (`EDGE_INDEX`).
    pub id: String,
    /// Id of the edge the lane belongs to.
    pub edge_id: String,
    /// The edge's function.
    pub function: EdgeFunction,
    /// Lane index within the edge (0 = outermost, rightmost in right-hand traffic).
    pub index: u32,
    /// Lane width (m); SUMO's default 3.2 m when the attribute is absent.
    pub width_m: f64,
    /// Speed limit (m/s).
    pub speed_mps: f64,
    /// Length as SUMO states it (m).
    pub length_m: f64,
    /// Centre line in net coordinates (m), in the direction of travel.
    pub shape: Vec<[f64; 2]>,
    /// Height of each shape point where the net gives one (same length as `shape`, or empty
    /// when no point of this lane has a z value).
    pub z_m: Vec<Option<f64>>,
    /// Whether vehicles (passenger cars) may use the lane (false for sidewalks, crossings,
    /// walking areas and lanes that allow only pedestrians or bicycles).
    pub allows_vehicles: bool,
}

/// A road network: the lanes and the geodetic anchor of the net coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct RoadMap {
    /// The network's `<location>`.
    pub location: NetLocation,
    /// Every lane, internal lanes included.
    pub lanes: Vec<Lane>,
    /// Whether the network drives on the left (`lefthand="true"`).
    pub lefthand: bool,
    /// The `version` attribute of `<net>`, if any.
    pub version: Option<String>,
    /// Number of edges (all functions).
    pub edge_count: usize,
    /// Number of junctions.
    pub junction_count: usize,
}
