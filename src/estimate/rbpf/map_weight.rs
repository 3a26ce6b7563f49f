//! Step 4, the map weight (eq. 17): how well a vehicle's position Gaussian p(x, y) from its
//! EKF sits on the map. Models (chosen once, [`map_weight`]):
//!
//! - exact: the integral of eq. 17, the probability that the Gaussian lies on a lane, exact
//!   for straight segments (a normal CDF across each segment integrated along it);
//! - Monte Carlo: the paper's eq. 18 with N_m samples; one set of standard-normal pairs per
//!   vehicle and epoch is shared by the particles (common random numbers), so the weights
//!   compare particles rather than sampling noise;
//! - centre-line (coopnav): not the share on a lane but the expectation of
//!   exp(-n^2 / (2 sigma^2)) over the position, n the distance across a lane's centre line,
//!   for drivers who keep within sigma (`map.lateral_sigma_m`) of it.
//!
//! Each is direction-aware when the vehicle's speed says which way it drives. Every model also
//! returns the fit the loss-of-lock test reads: the same number, except for the centre-line
//! weight, whose fit leaves out what a wide Gaussian pays.
use super::super::resample::{stream, Stream};
use super::VehWork;
use crate::estimate::config::{LaneProbability, MapConfig};
use crate::map::prob::{
    on_centre_line_weight, on_lane_probability_exact, on_lane_probability_mc_with, DirectionFilter,
    Gaussian2, SegmentSource,
};
use rand_distr::{Distribution, StandardNormal};

/// One vehicle's map-weight question.
pub(super) struct MapQuery<'a> {
    /// The position Gaussian (net m).
    pub(super) g: &'a Gaussian2,
    /// The lanes' admitted direction, if known.
    pub(super) dir: Option<&'a DirectionFilter>,
    /// This vehicle's draws of [`MapWeight::draws`] (empty for the deterministic models).
    pub(super) draws: &'a [[f64; 2]],
}

/// A map weight (eq. 17).
pub(super) trait MapWeight: Send + Sync {
    /// The per-vehicle random draws of one epoch, shared by every particle (none by default).
    fn draws(&self, _seed: u64, _epoch: u64, _work: &[VehWork]) -> Vec<Vec<[f64; 2]>> {
        Vec::new()
    }
    /// (map weight, fit for the loss-of-lock test) of one vehicle.
    fn weight(&self, lanes: &dyn SegmentSource, q: &MapQuery, scratch: &mut Vec<u32>)
        -> (f64, f64);
}

/// The exact on-lane probability.
struct Exact;

impl MapWeight for Exact {
    fn weight(
        &self,
        lanes: &dyn SegmentSource,
        q: &MapQuery,
        scratch: &mut Vec<u32>,
    ) -> (f64, f64) {
        let p = on_lane_probability_exact(lanes, q.g, q.dir, scratch);
        (p, p)
    }
}

/// The centre-line weight with lateral sigma (m).
struct CentreLine {
    lateral_sigma_m: f64,
}

impl MapWeight for CentreLine {
    fn weight(
        &self,
        lanes: &dyn SegmentSource,
        q: &MapQuery,
        scratch: &mut Vec<u32>,
    ) -> (f64, f64) {
        on_centre_line_weight(lanes, q.g, q.dir, self.lateral_sigma_m, scratch)
    }
}

/// The paper's Monte Carlo on-lane probability with `samples` samples (eq. 18).
struct MonteCarlo {
    samples: usize,
}

impl MapWeight for MonteCarlo {
    fn draws(&self, seed: u64, epoch: u64, work: &[VehWork]) -> Vec<Vec<[f64; 2]>> {
        work.iter()
            .map(|w| {
                let mut r = stream(seed, epoch, w.slot as u64, Stream::MapSamples);
                (0..self.samples)
                    .map(|_| [StandardNormal.sample(&mut r), StandardNormal.sample(&mut r)])
                    .collect()
            })
            .collect()
    }

    fn weight(
        &self,
        lanes: &dyn SegmentSource,
        q: &MapQuery,
        scratch: &mut Vec<u32>,
    ) -> (f64, f64) {
        let p = on_lane_probability_mc_with(lanes, q.g, q.dir, q.draws, scratch);
        (p, p)
    }
}

/// The map weight of the configuration (`map.lane_probability`).
pub(super) fn map_weight(cfg: &MapConfig) -> Box<dyn MapWeight> {
    match cfg.lane_probability {
        LaneProbability::Exact => Box::new(Exact),
        LaneProbability::CentreLine => Box::new(CentreLine {
            lateral_sigma_m: cfg.lateral_sigma_m,
        }),
        LaneProbability::MonteCarlo => Box::new(MonteCarlo {
            samples: cfg.mc_samples,
        }),
    }
}
