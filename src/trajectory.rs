//! Vehicle trajectories: every vehicle's time-ordered samples of position, heading, speed and
//! lane. [`crate::sumo`] builds them from FCD exports; the GNSS emulator reads them. Knows
//! nothing of XML or of SUMO's files.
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
