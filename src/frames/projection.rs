//! SUMO net coordinates <-> geodetic through the network's `<location>` element.
//!
//! OWNER: sumo-import helper fills in [`NetProjection`] (proj strings via proj4rs: UTM and
//! tmerc at least; `projParameter="!"` uses a configured origin with a documented default).
use serde::{Deserialize, Serialize};

/// The `<location>` element of a SUMO network, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct NetLocation {
    /// `netOffset`: net x,y = projected x,y + offset (m).
    pub net_offset_m: [f64; 2],
    /// `convBoundary`: xmin, ymin, xmax, ymax in net coordinates (m).
    pub conv_boundary: [f64; 4],
    /// `origBoundary`: bounds in the original (often geodetic, degrees) coordinates.
    pub orig_boundary: [f64; 4],
    /// `projParameter`: a proj string, or `!` for none.
    pub proj_parameter: String,
}

/// Converts between net coordinates and geodetic positions.
#[derive(Debug, Clone)]
pub struct NetProjection {
    _private: (),
}
