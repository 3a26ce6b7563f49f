//! Coordinate frames and time: WGS-84 geodetic / ECEF / local ENU, SUMO net coordinates
//! through the network's `<location>` element, and GPS time.
//!
//! Convention: SUMO's net coordinates (metres) are the local East/North plane; the geodetic
//! anchor comes from the net's projection (or a configured origin when it has none).

mod geodesy;
pub mod projection;
mod time;

pub use geodesy::{ecef_to_geodetic, Geodetic, LocalFrame, WGS84_A_M, WGS84_E2, WGS84_F};
pub use projection::{NetLocation, NetProjection, ProjectionError, DEFAULT_ORIGIN};
pub(crate) use time::OrdTime;
pub use time::{GpsTime, GPS_LEAP_SECONDS_2017, SECONDS_PER_WEEK};
