//! Estimators behind one small trait: an epoch of the group's pseudo-ranges in, one estimate
//! per vehicle out, pushed to a [`Sink`].
//!
//! Methods ([`Method`], names in [`METHODS`]): `spp` (single receiver per epoch), `ekf` (one EKF per vehicle,
//! no map), `static` and `smoothed_static` (Rohani et al.'s cooperative map matching as the
//! paper describes it), `rbpf` (the paper's Rao-Blackwellized particle filter, coopnav's
//! configuration) and `rbpf_paper` (configured exactly as the paper, truth-seeded).
//! Build one with [`build`]; feed it [`GroupEpoch`]s; estimates arrive at a [`Sink`]. The
//! RBPF methods run one filter per local group of at most `groups.max_vehicles` vehicles
//! ([`group`]).
pub mod cmm;
pub mod config;
pub mod diagnostics;
pub mod ekf;
pub mod geom;
pub mod input;
pub mod method;
pub mod rbpf;
pub use rbpf::group;
pub mod resample;
mod single;

pub use config::{ConfigError, EstimatorConfig, GroundHeight, ValidConfig};
pub use diagnostics::{EpochDiagnostics, SatDiagnostics, SatStatus};
pub use input::{GroupEpoch, Measurement, VehicleEpoch};
pub use method::Method;

use crate::frames::{ecef_to_geodetic, GpsTime, NetProjection};
use crate::gnss::spp::{solve_epoch, SppConfig};
use crate::gnss::{NavData, ObsLog, SatId};
use crate::map::prob::SegmentSource;
use crate::map::LaneIndex;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Every method's name ([`Method::as_str`]), in the order of the paper's comparison.
pub const METHODS: [&str; 6] = [
    Method::ALL[0].as_str(),
    Method::ALL[1].as_str(),
    Method::ALL[2].as_str(),
    Method::ALL[3].as_str(),
    Method::ALL[4].as_str(),
    Method::ALL[5].as_str(),
];

/// Errors of the estimators.
#[derive(Debug, thiserror::Error)]
pub enum EstimateError {
    /// A method id that does not exist.
    #[error(
        "unknown method {0:?}: expected one of spp, ekf, static, smoothed_static, rbpf, \
         rbpf_paper (hyphens or underscores)"
    )]
    UnknownMethod(String),
    /// Too few satellites for a fix.
    #[error("vehicle {vehicle}: {found} usable satellites, at least {needed} needed")]
    TooFewSatellites {
        /// Vehicle id.
        vehicle: String,
        /// Satellites found.
        found: usize,
        /// Satellites needed.
        needed: usize,
    },
    /// The satellite geometry gave a singular or non-finite solution.
    #[error("vehicle {vehicle}: singular satellite geometry")]
    BadGeometry {
        /// Vehicle id.
        vehicle: String,
    },
    /// `rbpf_paper` (or `rbpf.init = "truth"`) without the true common biases.
    #[error("method {method} seeds its particles from the true common biases: pass them (the truth of the run)")]
    NeedsTruth {
        /// The method id.
        method: String,
    },
    /// Epochs out of time order.
    #[error("epoch {time:?} is not after the previous epoch {previous:?}")]
    TimeOrder {
        /// This epoch.
        time: GpsTime,
        /// The previous one.
        previous: GpsTime,
    },
    /// The configuration is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
}

/// What every estimator needs besides the epochs: the map and its projection.
pub struct Context {
    /// Net coordinates <-> ECEF.
    pub proj: NetProjection,
    /// The lanes: the map's spatial index.
    pub lanes: Box<dyn SegmentSource + Send + Sync>,
    /// Default height where the map has none (m).
    pub ground_height_m: f64,
    /// Where a vehicle's first fix starts iterating (net m): the map's centre.
    pub start_xy: [f64; 2],
}

impl Context {
    /// A context from a road map.
    pub fn new(proj: NetProjection, map: &crate::map::RoadMap, ground_height_m: f64) -> Context {
        let set = LaneIndex::from_map(map);
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for s in set.segments() {
            for i in 0..2 {
                lo[i] = lo[i].min(s.a[i]);
                hi[i] = hi[i].max(s.a[i]);
            }
        }
        let start_xy = if lo[0].is_finite() {
            [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])]
        } else {
            [0.0, 0.0]
        };
        Context {
            proj,
            lanes: Box::new(set),
            ground_height_m,
            start_xy,
        }
    }

    /// Height at a net point (m).
    pub fn height_at(&self, xy: [f64; 2]) -> f64 {
        self.lanes.height_at(xy, self.ground_height_m)
    }
}

/// The run's first seconds whose single-receiver heights set the ground height for
/// `map.ground_height_m = "auto"` (s).
pub const AUTO_HEIGHT_WINDOW_S: f64 = 30.0;
/// At most one fix per receiver in this interval enters the median (s): fixes a second apart
/// carry nearly independent noise, closer ones mostly repeat it.
const AUTO_HEIGHT_STEP_S: f64 = 1.0;

/// The ground height for `map.ground_height_m = "auto"`: the median ellipsoidal height of the
/// receivers' own single-point fixes ([`solve_epoch`], height free, default settings) over
/// the run's first [`AUTO_HEIGHT_WINDOW_S`], at most one per receiver and
/// `AUTO_HEIGHT_STEP_S`; the median ignores the few fixes multipath or a poor geometry throws
/// off. `None` when no epoch gives a fix. Where the net's lanes carry z, that z is used
/// instead ([`Context::height_at`]). Reads the logs only, never the truth.
pub fn auto_ground_height_m(logs: &[ObsLog], nav: &NavData) -> Option<f64> {
    let t0 = logs
        .iter()
        .filter_map(|l| l.epochs.first().map(|e| e.time))
        .min_by(|a, b| a.diff_s(b).total_cmp(&0.0))?;
    let cfg = SppConfig::default();
    let mut heights = Vec::new();
    for l in logs {
        let mut last: Option<GpsTime> = None;
        let mut prior = None;
        for e in &l.epochs {
            if e.time.diff_s(&t0) > AUTO_HEIGHT_WINDOW_S {
                break;
            }
            if last.is_some_and(|t| e.time.diff_s(&t) < AUTO_HEIGHT_STEP_S) {
                continue;
            }
            if let Ok(f) = solve_epoch(e, nav, &cfg, prior) {
                prior = Some(f.pos_ecef_m);
                last = Some(e.time);
                heights.push(ecef_to_geodetic(&f.pos_ecef_m).height_m);
            }
        }
    }
    heights.retain(|h| h.is_finite());
    if heights.is_empty() {
        return None;
    }
    heights.sort_by(f64::total_cmp);
    let n = heights.len();
    Some(if n % 2 == 1 {
        heights[n / 2]
    } else {
        0.5 * (heights[n / 2 - 1] + heights[n / 2])
    })
}

/// One estimator: epochs in order, estimates out.
pub trait Estimator: Send {
    /// Processes one epoch of the group and pushes one estimate per vehicle it could solve
    /// (and common-bias estimates where the method has them) to `sink`.
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError>;
    /// The method id.
    fn method(&self) -> &'static str;
}

/// Builds the estimator `method`. `truth_common_bias` (PRN -> m) is used only by
/// `rbpf_paper` (and `rbpf` configured with `init = "truth"`), whose outputs say
/// `diag.uses_truth = true`; `rbpf_paper` runs with the paper's preset of `config`
/// ([`Method::effective_config`]).
pub fn build(
    method: Method,
    ctx: Context,
    config: &ValidConfig,
    truth_common_bias: Option<BTreeMap<SatId, f64>>,
) -> Result<Box<dyn Estimator>, EstimateError> {
    let config = if method.uses_paper_preset() {
        config.paper_preset()
    } else {
        config.clone()
    };
    Ok(match method {
        Method::Spp => Box::new(single::Spp::new(ctx, config.into_inner())),
        Method::Ekf => Box::new(single::EkfEstimator::new(ctx, config.into_inner())),
        Method::Static => Box::new(cmm::StaticCmm::new(ctx, config.into_inner(), false)),
        Method::SmoothedStatic => Box::new(cmm::StaticCmm::new(ctx, config.into_inner(), true)),
        Method::Rbpf | Method::RbpfPaper => Box::new(group::Grouped::new(
            ctx,
            config,
            truth_common_bias,
            method.as_str(),
        )?),
    })
}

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
    /// Satellites (PRNs) that fault detection and exclusion left out of this vehicle's
    /// single-receiver fix at this epoch, in the order excluded: of the fix the estimate is
    /// (`spp`, `static`, `smoothed_static`; its update leaves them out too, counted in
    /// `rejected_sats`), or of the fix its filter was (re-)initialised from at this epoch
    /// (`ekf`, whose update then leaves them out as well; `rbpf`, whose gate judges them
    /// itself). Empty otherwise.
    #[serde(default)]
    pub excluded_prns: Vec<SatId>,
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
    /// The satellite.
    pub sat: SatId,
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
    /// Whether this sink takes [`EpochDiagnostics`]: estimators compute them only then (the
    /// default is no, and costs nothing).
    fn wants_diagnostics(&self) -> bool {
        false
    }
    /// Receives one vehicle's diagnostics, after its estimate of the same epoch; ignored by
    /// default.
    fn diagnostics(&mut self, _diagnostics: EpochDiagnostics) {}
}

impl Sink for () {
    fn vehicle(&mut self, _estimate: &VehicleEstimate) {}
}

impl Sink for Vec<VehicleEstimate> {
    fn vehicle(&mut self, estimate: &VehicleEstimate) {
        self.push(estimate.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gnss::emulator::tests::straight_road;
    use crate::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};

    /// "auto": a run whose ground lies at 500 m (not the 260 m of the default origin) gets
    /// its height from the receivers' own fixes, within the few metres of their vertical
    /// error (the median of 2 receivers x 31 fixes).
    #[test]
    fn auto_ground_height_is_the_median_of_the_receivers_own_heights() {
        let (traj, map) = straight_road(2, 30, None);
        let mut cfg = EmulatorConfig::realistic();
        cfg.antenna.ground_height_m = 500.0;
        let proj = NetProjection::from_location(&map.location, None).unwrap();
        let nav = synthetic_nav_for(&traj, &cfg);
        let run = emulate(&traj, &map, &proj, &nav, &cfg, 1).unwrap();
        let logs: Vec<ObsLog> = run.logs.into_iter().map(|(_, l)| l).collect();
        let h = auto_ground_height_m(&logs, &run.nav).unwrap();
        assert!((h - 500.0).abs() < 5.0, "{h}");
        assert_eq!(auto_ground_height_m(&[], &run.nav), None);
    }

    /// Where the lanes carry z the context's height is the lane's, whatever the ground
    /// height; off the lanes it is the ground height.
    #[test]
    fn the_lanes_z_comes_before_the_ground_height() {
        let (_, map) = straight_road(1, 1, Some(40.0));
        let proj = NetProjection::from_location(&map.location, None).unwrap();
        let ctx = Context::new(proj, &map, 123.0);
        // z rises from 40 m at x = 0 to 50 m at x = 10 km.
        assert!((ctx.height_at([5000.0, 0.0]) - 45.0).abs() < 1e-9);
        assert_eq!(ctx.height_at([5000.0, 500.0]), 123.0);
    }
}
