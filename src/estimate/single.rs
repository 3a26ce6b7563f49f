//! Single-vehicle methods: `spp` (a fix per epoch) and `ekf` (one EKF per vehicle, no map), and
//! helpers the other methods share.
use super::config::EstimatorConfig;
use super::ekf::{self, Ekf, ProcessNoise};
use super::geom::{solve_fix, Fix, VehicleGeometry};
use super::{Context, Diagnostics, EstimateError, Estimator, GroupEpoch, Sink, VehicleEstimate};
use crate::frames::GpsTime;
use crate::map::prob::{lane_at, DirectionFilter};
use std::collections::BTreeMap;

/// A vehicle not seen for this long is forgotten and re-initialised when it returns (s).
pub(crate) const FORGET_AFTER_S: f64 = 5.0;

pub(crate) fn process_noise(cfg: &EstimatorConfig) -> ProcessNoise {
    ProcessNoise {
        sigma_ax2_m2s4: cfg.motion.sigma_ax2_m2s4,
        sigma_ay2_m2s4: cfg.motion.sigma_ay2_m2s4,
        sigma_b2_m2s2: cfg.motion.sigma_b2_m2s2,
        sigma_d2_m2s4: cfg.motion.sigma_d2_m2s4,
        min_heading_speed_mps: cfg.motion.min_heading_speed_mps,
    }
}

/// The direction filter for a velocity, when the configuration uses directions and the speed
/// says something.
pub(crate) fn direction(cfg: &EstimatorConfig, vx: f64, vy: f64) -> Option<DirectionFilter> {
    let sp = (vx * vx + vy * vy).sqrt();
    (cfg.map.use_direction && sp >= cfg.map.min_direction_speed_mps && sp.is_finite()).then(|| {
        DirectionFilter {
            heading: [vx / sp, vy / sp],
            min_cos: cfg.map.max_heading_diff_deg.to_radians().cos(),
        }
    })
}

pub(crate) fn lane_of(
    ctx: &Context,
    cfg: &EstimatorConfig,
    xy: [f64; 2],
    v: [f64; 2],
) -> Option<String> {
    let dir = direction(cfg, v[0], v[1]);
    let mut scratch = Vec::new();
    lane_at(ctx.lanes.as_ref(), xy, dir.as_ref(), &mut scratch)
        .map(|s| ctx.lanes.lane_id(s.lane).to_string())
}

/// Replaces non-finite numbers by 0 (positions) so that no NaN reaches an output; returns
/// whether everything was finite.
pub(crate) fn finite_estimate(e: &VehicleEstimate) -> bool {
    e.pos_m
        .iter()
        .chain(&e.vel_mps)
        .chain(&e.cov_xy_m2)
        .all(|v| v.is_finite())
        && e.clock_bias_m.is_finite()
        && e.clock_drift_mps.is_finite()
}

pub(crate) fn mask_rad(cfg: &EstimatorConfig) -> f64 {
    cfg.measurement.elevation_mask_deg.to_radians()
}

/// A fix starting from `start` (or the map centre), with the height from the map.
pub(crate) fn fix(
    ctx: &Context,
    cfg: &EstimatorConfig,
    ve: &super::VehicleEpoch,
    start: Option<[f64; 2]>,
) -> Result<Fix, EstimateError> {
    let h = |xy: [f64; 2]| ctx.height_at(xy);
    solve_fix(
        &ctx.proj,
        ve,
        start.unwrap_or(ctx.start_xy),
        &h,
        mask_rad(cfg),
        &|_| 0.0,
    )
}

/// `spp`: the single-receiver fix of every vehicle, each epoch alone.
pub struct Spp {
    ctx: Context,
    cfg: EstimatorConfig,
    last: BTreeMap<String, [f64; 2]>,
}

impl Spp {
    /// A new `spp` estimator.
    pub fn new(ctx: Context, cfg: EstimatorConfig) -> Spp {
        Spp {
            ctx,
            cfg,
            last: BTreeMap::new(),
        }
    }
}

impl Estimator for Spp {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        for ve in &epoch.vehicles {
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, self.last.get(&ve.id).copied()) else {
                continue;
            };
            self.last.insert(ve.id.clone(), f.xy);
            let s2 = self.cfg.measurement.sigma_z2_m2;
            let c = f.cofactor * s2;
            let e = VehicleEstimate {
                vehicle: ve.id.clone(),
                time: epoch.time,
                pos_m: [f.xy[0], f.xy[1], f.geom.z_m],
                vel_mps: [0.0, 0.0],
                clock_bias_m: f.clock_m,
                clock_drift_mps: 0.0,
                cov_xy_m2: [c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]],
                lane: lane_of(&self.ctx, &self.cfg, f.xy, [0.0, 0.0]),
                diag: Diagnostics {
                    used_sats: f.geom.sats.len() as u32,
                    ..Default::default()
                },
            };
            if finite_estimate(&e) {
                sink.vehicle(&e);
            }
        }
        Ok(())
    }

    fn method(&self) -> &'static str {
        "spp"
    }
}

/// Initial EKF of a vehicle from its fix.
pub(crate) fn ekf_from_fix(cfg: &EstimatorConfig, f: &Fix, clock_shift: &[f64; 3]) -> Ekf {
    let mut e = Ekf {
        x: ekf::State::zeros(),
        p: ekf::Cov::zeros(),
    };
    e.x[ekf::IX] = f.xy[0] + clock_shift[0];
    e.x[ekf::IY] = f.xy[1] + clock_shift[1];
    e.x[ekf::IB] = f.clock_m + clock_shift[2];
    let c = f.cofactor * cfg.measurement.sigma_z2_m2;
    let idx = [ekf::IX, ekf::IY, ekf::IB];
    for i in 0..3 {
        for j in 0..3 {
            e.p[(idx[i], idx[j])] = c[(i, j)];
        }
    }
    let floor = cfg.init.min_sigma_pos_m.powi(2);
    for k in [ekf::IX, ekf::IY] {
        if e.p[(k, k)] < floor {
            e.p[(k, k)] = floor;
        }
    }
    e.p[(ekf::IVX, ekf::IVX)] = cfg.init.sigma_vel_mps.powi(2);
    e.p[(ekf::IVY, ekf::IVY)] = cfg.init.sigma_vel_mps.powi(2);
    e.p[(ekf::ID, ekf::ID)] = cfg.init.sigma_clock_drift_mps.powi(2);
    e
}

pub(crate) fn estimate_from_ekf(
    ctx: &Context,
    cfg: &EstimatorConfig,
    id: &str,
    time: GpsTime,
    e: &Ekf,
    z_m: f64,
    diag: Diagnostics,
) -> VehicleEstimate {
    let (x, y) = (e.x[ekf::IX], e.x[ekf::IY]);
    let v = [e.x[ekf::IVX], e.x[ekf::IVY]];
    VehicleEstimate {
        vehicle: id.to_string(),
        time,
        pos_m: [x, y, z_m],
        vel_mps: v,
        clock_bias_m: e.x[ekf::IB],
        clock_drift_mps: e.x[ekf::ID],
        cov_xy_m2: [
            e.p[(ekf::IX, ekf::IX)],
            e.p[(ekf::IX, ekf::IY)],
            e.p[(ekf::IY, ekf::IX)],
            e.p[(ekf::IY, ekf::IY)],
        ],
        lane: lane_of(ctx, cfg, [x, y], v),
        diag,
    }
}

struct Track {
    ekf: Ekf,
    last: GpsTime,
}

/// `ekf`: one EKF per vehicle on its own pseudo-ranges, no common-bias estimate, no map.
pub struct EkfEstimator {
    ctx: Context,
    cfg: EstimatorConfig,
    tracks: BTreeMap<String, Track>,
}

impl EkfEstimator {
    /// A new `ekf` estimator.
    pub fn new(ctx: Context, cfg: EstimatorConfig) -> EkfEstimator {
        EkfEstimator {
            ctx,
            cfg,
            tracks: BTreeMap::new(),
        }
    }
}

impl Estimator for EkfEstimator {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        let q = process_noise(&self.cfg);
        let r = self.cfg.measurement.sigma_z2_m2;
        for ve in &epoch.vehicles {
            let tr = match self.tracks.get(&ve.id) {
                Some(t) => {
                    let dt = epoch.time.diff_s(&t.last);
                    if dt <= 0.0 {
                        return Err(EstimateError::TimeOrder {
                            time: epoch.time,
                            previous: t.last,
                        });
                    }
                    if dt > FORGET_AFTER_S {
                        None
                    } else {
                        Some(ekf::predict(&t.ekf, &q, dt))
                    }
                }
                None => None,
            };
            let mut e = match tr {
                Some(e) => e,
                None => {
                    let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                        continue;
                    };
                    ekf_from_fix(&self.cfg, &f, &[0.0; 3])
                }
            };
            let xy = [e.x[ekf::IX], e.x[ekf::IY]];
            let g = VehicleGeometry::new(
                &self.ctx.proj,
                xy,
                self.ctx.height_at(xy),
                ve,
                mask_rad(&self.cfg),
            );
            let p = g.ecef(xy[0], xy[1]);
            let mut rows = Vec::with_capacity(g.sats.len());
            let mut nu = Vec::with_capacity(g.sats.len());
            for k in 0..g.sats.len() {
                let (rg, gx, gy) = g.range_and_grad(k, &p);
                rows.push((gx, gy));
                nu.push(g.sats[k].rho_m - rg - e.x[ekf::IB]);
            }
            if rows.len() >= 3 {
                ekf::batch_update(&mut e, &rows, &nu, r);
            }
            let est = estimate_from_ekf(
                &self.ctx,
                &self.cfg,
                &ve.id,
                epoch.time,
                &e,
                g.z_m,
                Diagnostics {
                    used_sats: rows.len() as u32,
                    ..Default::default()
                },
            );
            if finite_estimate(&est) {
                sink.vehicle(&est);
                self.tracks.insert(
                    ve.id.clone(),
                    Track {
                        ekf: e,
                        last: epoch.time,
                    },
                );
            } else {
                self.tracks.remove(&ve.id);
            }
        }
        Ok(())
    }

    fn method(&self) -> &'static str {
        "ekf"
    }
}
