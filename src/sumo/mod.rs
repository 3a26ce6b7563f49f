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
mod poly;
mod summary;
mod xml;

pub use error::SumoError;
pub use fcd::{
    parse_fcd, read_fcd, FcdReader, FcdTimestep, FcdVehicle, TraceInterner, TrajectoriesBuilder,
};
pub use net::{
    allows_passenger, parse_net, parse_net_file, read_net, NetEdge, NetFile, NetLane,
    DEFAULT_LANE_WIDTH_M,
};
pub use poly::{parse_buildings, read_buildings, PolyBuildings};
pub use summary::{NetSummary, TraceSummary, FUNCTIONS as SUMMARY_FUNCTIONS};
pub use xml::{file_kind, FileKind};

// The trajectory types live in a neutral module: SUMO's reader builds them, the emulator reads
// them.
pub use crate::trajectory::{FcdSample, Trajectories, VehicleTrack, NO_LANE};
