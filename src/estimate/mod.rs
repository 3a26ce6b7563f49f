//! Estimators behind one small trait: an epoch of the group's pseudo-ranges in, one estimate
//! per vehicle out, pushed to a [`Sink`].
//!
//! OWNER: estimators helper.
use crate::frames::GpsTime;
use serde::{Deserialize, Serialize};

/// Diagnostics an estimator reports with each vehicle estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Diagnostics {
    /// Satellites used in this vehicle's update.
    pub used_sats: u32,
    /// Pseudo-ranges rejected (multipath test), averaged over particles where relevant.
    pub rejected_sats: f64,
    /// Effective sample size of the particle set, if the method has particles.
    pub effective_sample_size: Option<f64>,
    /// Whether the particle group was re-seeded at this epoch.
    pub reseeded: bool,
    /// Whether this estimate used ground truth (only `rbpf_paper` initialisation).
    pub uses_truth: bool,
}

/// One vehicle's estimate at one epoch, in the local (SUMO net) frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleEstimate {
    /// Vehicle id (the RINEX MARKER NAME, equal to the SUMO vehicle id for emulated logs).
    pub vehicle: String,
    /// Epoch time.
    pub time: GpsTime,
    /// Position: net x, y (m) and height (m).
    pub pos_m: [f64; 3],
    /// Horizontal velocity east, north (m/s).
    pub vel_mps: [f64; 2],
    /// Receiver clock bias (m).
    pub clock_bias_m: f64,
    /// Receiver clock drift (m/s).
    pub clock_drift_mps: f64,
    /// Horizontal position covariance, row-major [xx, xy, yx, yy] (m^2).
    pub cov_xy_m2: [f64; 4],
    /// Lane id the estimate lies on, if any.
    pub lane: Option<String>,
    /// Diagnostics.
    pub diag: Diagnostics,
}

/// A common-bias estimate for one satellite at one epoch (RBPF and the static methods).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CommonBiasEstimate {
    /// Epoch time.
    pub time: GpsTime,
    /// Satellite PRN.
    pub prn: u8,
    /// Estimated common bias (m).
    pub bias_m: f64,
    /// Its standard deviation (m).
    pub sigma_m: f64,
}

/// Where estimates go: an MCAP writer, a score accumulator, a table, or `()` to discard.
pub trait Sink {
    /// Receives one vehicle's estimate.
    fn vehicle(&mut self, estimate: &VehicleEstimate);
    /// Receives a common-bias estimate; ignored by default.
    fn common_bias(&mut self, _estimate: &CommonBiasEstimate) {}
}

impl Sink for () {
    fn vehicle(&mut self, _estimate: &VehicleEstimate) {}
}

impl Sink for Vec<VehicleEstimate> {
    fn vehicle(&mut self, estimate: &VehicleEstimate) {
        self.push(estimate.clone());
    }
}
