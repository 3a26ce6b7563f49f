//! Rohani et al.'s cooperative map matching, as the paper describes it ("static") and with
//! each vehicle's fix first smoothed by a constant-velocity Kalman filter in position space
//! ("smoothed static").
//!
//! Each epoch: every vehicle's single-receiver fix p_i (covariance P_i); one common 2-D
//! correction searched by particles: offsets drawn from N(0, k (H^T H)^-1) (k =
//! `static.spread_factor`, the authors' 9, with the group's mean cofactor) plus isotropic
//! jitter; a particle keeps its weight for every corrected fix inside a lane and is multiplied by
//! exp(-(d - d0)^2 / (2 (trace P_i + blur))) for a fix at distance d outside every lane. A
//! vehicle's estimate is its fix plus the particles' weighted mean; its covariance is its own
//! P_i plus the particles' weighted spread (the fix's own error and the error of the common
//! correction taken as independent: the correction removes the common part only).
//!
//! Common biases are reported as the group's mean residual per satellite at the corrected
//! positions, with each vehicle's clock taken as its mean residual: they are relative to their
//! mean over the satellites in view (the part a receiver clock cannot absorb).
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::config::EstimatorConfig;
use super::resample::{normalise_log_weights, stream, Stream};
use super::single::{finite_estimate, fix, lane_of, mask_rad, FixStarts, FORGET_AFTER_S};
use super::{
    CommonBiasEstimate, Context, Diagnostics, EstimateError, Estimator, GroupEpoch, Sink,
    VehicleEstimate,
};
use crate::frames::GpsTime;
use crate::gnss::{SatId, System};
use crate::map::prob::SegmentSource;
use nalgebra::{Matrix2, Matrix4, Vector2, Vector4};
use rand_distr::{Distribution, StandardNormal};
use std::collections::BTreeMap;

/// Search radius for the distance to the nearest lane (m); farther counts as this far.
const MAX_LANE_DISTANCE_M: f64 = 100.0;

/// Distance from a point to the nearest lane (0 inside one), at most [`MAX_LANE_DISTANCE_M`].
pub fn distance_to_lanes(src: &dyn SegmentSource, p: [f64; 2], scratch: &mut Vec<u32>) -> f64 {
    src.distance_to_lanes_m(p, MAX_LANE_DISTANCE_M, scratch)
}

/// One vehicle's input to the search: position and its covariance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prior {
    /// Position (net m).
    pub xy: [f64; 2],
    /// Covariance (m^2).
    pub cov: Matrix2<f64>,
}

/// Result of the common-correction search.
#[derive(Debug, Clone, PartialEq)]
pub struct Correction {
    /// Weighted mean correction (m).
    pub mean: Vector2<f64>,
    /// Weighted covariance of the correction particles (m^2).
    pub cov: Matrix2<f64>,
    /// The particles and their normalised weights.
    pub particles: Vec<(Vector2<f64>, f64)>,
}

/// The static search: `n` offsets from N(0, spread) + jitter, weighted by the blurred map.
/// Returns `None` if every weight vanished (cannot happen with finite inputs).
#[allow(clippy::too_many_arguments)]
pub fn search_correction(
    src: &dyn SegmentSource,
    priors: &[Prior],
    spread: &Matrix2<f64>,
    jitter_m: f64,
    d0_m: f64,
    blur_m2: f64,
    n: usize,
    rng: &mut impl rand::Rng,
) -> Option<Correction> {
    let l = spread.cholesky().map(|c| c.l()).unwrap_or_else(|| {
        Matrix2::from_diagonal(&Vector2::new(
            spread[(0, 0)].max(0.0).sqrt(),
            spread[(1, 1)].max(0.0).sqrt(),
        ))
    });
    let mut scratch = Vec::new();
    let mut parts = Vec::with_capacity(n);
    let mut logw = Vec::with_capacity(n);
    for _ in 0..n {
        let z = Vector2::new(StandardNormal.sample(rng), StandardNormal.sample(rng));
        let j = Vector2::new(StandardNormal.sample(rng), StandardNormal.sample(rng));
        let d: Vector2<f64> = l * z + j * jitter_m;
        let mut lw = 0.0;
        for p in priors {
            let q = [p.xy[0] + d[0], p.xy[1] + d[1]];
            let dist = distance_to_lanes(src, q, &mut scratch);
            if dist > 0.0 {
                let e = (dist - d0_m).max(0.0);
                lw -= e * e / (2.0 * (p.cov.trace() + blur_m2));
            }
        }
        parts.push(d);
        logw.push(lw);
    }
    let w = normalise_log_weights(&mut logw)?;
    let mut mean = Vector2::zeros();
    for (d, wk) in parts.iter().zip(&w) {
        mean += d * *wk;
    }
    let mut cov = Matrix2::zeros();
    for (d, wk) in parts.iter().zip(&w) {
        let e = d - mean;
        cov += e * e.transpose() * *wk;
    }
    Some(Correction {
        mean,
        cov,
        particles: parts.into_iter().zip(w).collect(),
    })
}

struct Smoother {
    x: Vector4<f64>,
    p: Matrix4<f64>,
    last: GpsTime,
}

/// A constant-velocity KF step in position space (state x, vx, y, vy) with fix z, covariance r.
fn smooth(s: &mut Smoother, dt: f64, sa2: f64, z: [f64; 2], r: &Matrix2<f64>) {
    let mut a = Matrix4::identity();
    a[(0, 1)] = dt;
    a[(2, 3)] = dt;
    let mut q = Matrix4::zeros();
    let (f4, f3, f2) = (dt.powi(4) / 4.0, dt.powi(3) / 2.0, dt * dt);
    for b in [0, 2] {
        q[(b, b)] = sa2 * f4;
        q[(b, b + 1)] = sa2 * f3;
        q[(b + 1, b)] = sa2 * f3;
        q[(b + 1, b + 1)] = sa2 * f2;
    }
    s.x = a * s.x;
    s.p = a * s.p * a.transpose() + q;
    let mut h = nalgebra::Matrix2x4::zeros();
    h[(0, 0)] = 1.0;
    h[(1, 2)] = 1.0;
    let sm = h * s.p * h.transpose() + r;
    let Some(si) = sm.try_inverse() else {
        return;
    };
    let k = s.p * h.transpose() * si;
    s.x += k * (Vector2::new(z[0], z[1]) - h * s.x);
    let ikh = Matrix4::identity() - k * h;
    s.p = ikh * s.p * ikh.transpose() + k * r * k.transpose();
}

/// `static` / `smoothed_static`.
pub struct StaticCmm {
    ctx: Context,
    cfg: EstimatorConfig,
    smoothed: bool,
    starts: FixStarts,
    smoothers: BTreeMap<String, Smoother>,
    epoch_index: u64,
}

impl StaticCmm {
    /// A new estimator; `smoothed` selects `smoothed_static`.
    pub fn new(ctx: Context, cfg: EstimatorConfig, smoothed: bool) -> StaticCmm {
        StaticCmm {
            ctx,
            cfg,
            smoothed,
            starts: FixStarts::default(),
            smoothers: BTreeMap::new(),
            epoch_index: 0,
        }
    }
}

impl Estimator for StaticCmm {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        // A vehicle not seen for FORGET_AFTER_S starts afresh, as a new one (the same rule as
        // `ekf`'s tracks): its smoother and the starting point of its fix go.
        let now = epoch.time;
        (self.smoothers).retain(|_, sm| now.diff_s(&sm.last) <= FORGET_AFTER_S);
        self.starts.forget_before(&now);
        let s2 = self.cfg.measurement.sigma_z2_m2;
        let mut fixes = Vec::new();
        for ve in &epoch.vehicles {
            if let Ok(f) = fix(&self.ctx, &self.cfg, ve, self.starts.start(&ve.id)) {
                self.starts.record(&ve.id, f.xy, now);
                fixes.push((ve, f));
            }
        }
        if fixes.is_empty() {
            self.epoch_index += 1;
            return Ok(());
        }
        let mut priors = Vec::with_capacity(fixes.len());
        let mut vels = Vec::with_capacity(fixes.len());
        let mut cof = Matrix2::zeros();
        for (ve, f) in &fixes {
            let c = f.cofactor.fixed_view::<2, 2>(0, 0).into_owned();
            cof += c / fixes.len() as f64;
            let r = c * s2;
            if self.smoothed {
                let sm = self
                    .smoothers
                    .entry(ve.id.clone())
                    .or_insert_with(|| Smoother {
                        x: Vector4::new(f.xy[0], 0.0, f.xy[1], 0.0),
                        p: Matrix4::from_diagonal(&Vector4::new(
                            r[(0, 0)],
                            self.cfg.init.sigma_vel_mps.powi(2),
                            r[(1, 1)],
                            self.cfg.init.sigma_vel_mps.powi(2),
                        )),
                        last: epoch.time,
                    });
                let dt = epoch.time.diff_s(&sm.last);
                if dt < 0.0 {
                    return Err(EstimateError::TimeOrder {
                        time: epoch.time,
                        previous: sm.last,
                    });
                }
                if dt > 0.0 {
                    smooth(sm, dt, self.cfg.static_cmm.smoother_sigma_a2_m2s4, f.xy, &r);
                }
                sm.last = epoch.time;
                let p = Matrix2::new(sm.p[(0, 0)], sm.p[(0, 2)], sm.p[(2, 0)], sm.p[(2, 2)]);
                priors.push(Prior {
                    xy: [sm.x[0], sm.x[2]],
                    cov: p,
                });
                vels.push([sm.x[1], sm.x[3]]);
            } else {
                priors.push(Prior { xy: f.xy, cov: r });
                vels.push([0.0, 0.0]);
            }
        }
        let sc = &self.cfg.static_cmm;
        let mut rng = stream(self.cfg.seed, self.epoch_index, 0, Stream::StaticCmm);
        let corr = search_correction(
            self.ctx.lanes.as_ref(),
            &priors,
            &(cof * sc.spread_factor * s2),
            sc.jitter_m,
            sc.d0_m,
            sc.blur_m2,
            sc.particles,
            &mut rng,
        );
        self.epoch_index += 1;
        let Some(corr) = corr else {
            return Ok(());
        };
        let ess = 1.0 / corr.particles.iter().map(|(_, w)| w * w).sum::<f64>();
        // Common biases: mean residual per satellite at the corrected positions.
        let mut per_sat: BTreeMap<SatId, Vec<f64>> = BTreeMap::new();
        // The estimates pushed, for their diagnostics once the common biases are known.
        let mut emitted = Vec::new();
        for (((ve, f), pr), v) in fixes.iter().zip(&priors).zip(&vels) {
            let xy = [pr.xy[0] + corr.mean[0], pr.xy[1] + corr.mean[1]];
            let g = &f.geom;
            let p = g.ecef(xy[0], xy[1]);
            // The satellites fault detection left out of the fix stay out.
            let used: Vec<usize> = (0..g.sats.len())
                .filter(|&k| !f.excluded_prns.contains(&g.sats[k].sat))
                .collect();
            let res: Vec<f64> = used
                .iter()
                .map(|&k| g.sats[k].rho_m - g.range_and_grad(k, &p).0)
                .collect();
            // One clock per system: the mean residual of its satellites (a Galileo
            // satellite's is the receiver clock plus its inter-system bias).
            let clock_of = |system: System| {
                let (sum, n) = (used.iter().zip(&res))
                    .filter(|(&k, _)| g.sats[k].sat.system == system)
                    .fold((0.0, 0usize), |(s, n), (_, r)| (s + r, n + 1));
                sum / n.max(1) as f64
            };
            let clocks = System::ALL.map(clock_of);
            // The vehicle's clock is GPS's where it has GPS satellites, and its
            // inter-system bias Galileo's minus GPS's (0 with one system).
            let has_gps = used.iter().any(|&k| g.sats[k].sat.system == System::Gps);
            let has_gal = used
                .iter()
                .any(|&k| g.sats[k].sat.system == System::Galileo);
            let (clock, isb_m) = match (has_gps, has_gal) {
                (true, true) => (clocks[0], clocks[1] - clocks[0]),
                (true, false) => (clocks[0], 0.0),
                (false, _) => (clocks[1], 0.0),
            };
            for (&k, r) in used.iter().zip(&res) {
                let s = g.sats[k].sat.system;
                per_sat
                    .entry(g.sats[k].sat)
                    .or_default()
                    .push(r - clocks[s as usize]);
            }
            // The vehicle's own error (P_i) and the common correction's.
            let c = pr.cov + corr.cov;
            let e = VehicleEstimate {
                vehicle: ve.id.clone(),
                time: epoch.time,
                pos_m: [xy[0], xy[1], g.z_m],
                vel_mps: *v,
                clock_bias_m: clock,
                clock_drift_mps: 0.0,
                cov_xy_m2: [c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]],
                lane: lane_of(&self.ctx, &self.cfg, xy, *v),
                diag: Diagnostics {
                    used_sats: used.len() as u32,
                    rejected_sats: f.excluded_prns.len() as f64,
                    effective_sample_size: Some(ess),
                    excluded_prns: f.excluded_prns.clone(),
                    ..Default::default()
                },
            };
            if finite_estimate(&e) {
                sink.vehicle(&e);
                if sink.wants_diagnostics() {
                    emitted.push((*ve, e, isb_m));
                }
            }
        }
        let mut bias_m: BTreeMap<SatId, f64> = BTreeMap::new();
        for (prn, v) in per_sat {
            let n = v.len() as f64;
            let m = v.iter().sum::<f64>() / n;
            let sd = if v.len() > 1 {
                (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0) / n).sqrt()
            } else {
                s2.sqrt()
            };
            bias_m.insert(prn, m);
            sink.common_bias(&CommonBiasEstimate {
                time: epoch.time,
                sat: prn,
                bias_m: m,
                sigma_m: sd,
            });
        }
        for (ve, e, isb_m) in emitted {
            let out = &e.diag.excluded_prns;
            sink.diagnostics(super::diagnostics::diagnose(
                &self.ctx.proj,
                ve,
                &e,
                mask_rad(&self.cfg),
                &|sat| {
                    let isb = if sat.system == System::Galileo {
                        isb_m
                    } else {
                        0.0
                    };
                    bias_m.get(&sat).copied().unwrap_or(0.0) + isb
                },
                &|prn| f64::from(u8::from(!out.contains(&prn))),
            ));
        }
        Ok(())
    }

    fn method(&self) -> &'static str {
        if self.smoothed {
            "smoothed_static"
        } else {
            "static"
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::single::fix;
    use crate::estimate::{Context, EstimatorConfig};
    use crate::frames::NetProjection;
    use crate::testkit::straight_lane;
    use crate::testkit::synthetic::{generate, run_method, ScenarioParams};
    use nalgebra::Matrix2;

    /// A map that says nothing (one lane 20 km wide holds every corrected fix, so every
    /// particle keeps its weight): the correction's posterior is its prior N(0, S), S =
    /// spread_factor x the group's mean cofactor x sigma_z^2, and a vehicle's position p_i + d
    /// has covariance P_i + S exactly, P_i = sigma_z^2 (H^T H)^-1 of its own fix. With
    /// spread_factor 0.01 and no jitter S is 1 % of it: leaving P_i out reports about 1 %.
    /// 2000 particles estimate S to a few per cent of itself, far inside the 2 % of the trace.
    #[test]
    fn the_static_covariance_is_the_fix_covariance_plus_the_corrections() {
        let mut s = generate(&ScenarioParams {
            epochs: 30,
            ..Default::default()
        });
        s.map.lanes = vec![straight_lane(
            "all",
            [-5000.0, 0.0],
            [5000.0, 0.0],
            20_000.0,
        )];
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m.into();
        cfg.static_cmm.spread_factor = 0.01;
        cfg.static_cmm.jitter_m = 0.0;
        cfg.static_cmm.particles = 2000;
        let est = run_method(&s, "static", &cfg).unwrap();
        let proj = NetProjection::from_location(&s.location, None).unwrap();
        let ctx = Context::new(proj, &s.map, s.ground_height_m);
        let s2 = cfg.measurement.sigma_z2_m2;
        let mut checked = 0;
        for e in &s.epochs {
            let own: Vec<(String, Matrix2<f64>)> = e
                .vehicles
                .iter()
                .map(|ve| {
                    let f = fix(&ctx, &cfg, ve, None).unwrap();
                    (ve.id.clone(), f.cofactor.fixed_view::<2, 2>(0, 0) * s2)
                })
                .collect();
            let mean = own.iter().map(|(_, p)| p).sum::<Matrix2<f64>>() / own.len() as f64;
            for x in est.iter().filter(|x| x.time == e.time) {
                let p = own.iter().find(|(id, _)| *id == x.vehicle).unwrap().1;
                let want = (p + mean * cfg.static_cmm.spread_factor).trace();
                let got = x.cov_xy_m2[0] + x.cov_xy_m2[3];
                assert!(
                    (got - want).abs() < 0.02 * want,
                    "{} at {:?}: trace {got:.4} m^2, P_i + S {want:.4} m^2",
                    x.vehicle,
                    x.time
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 4 * 30);
    }

    /// A vehicle whose logs stop for longer than `FORGET_AFTER_S` comes back as a new one:
    /// its estimates from then on are those of a run in which it was never seen before. The
    /// smoother must start from its fix with the initial velocity uncertainty; keeping the
    /// covariance it had converged to, with the velocity set to zero, left a vehicle at speed
    /// lagging behind its fixes for seconds.
    #[test]
    fn a_vehicle_back_after_a_gap_restarts_as_a_new_one() {
        let s = generate(&ScenarioParams {
            epochs: 200,
            speed_mps: 15.0,
            ..Default::default()
        });
        let id = s.epochs[0].vehicles[0].id.clone();
        let (gap, back) = (50, 120);
        let mut with_gap = s.clone();
        let mut unseen = s.clone();
        for (k, (a, b)) in (with_gap.epochs.iter_mut())
            .zip(unseen.epochs.iter_mut())
            .enumerate()
        {
            if (gap..back).contains(&k) {
                a.vehicles.retain(|v| v.id != id);
            }
            if k < back {
                b.vehicles.retain(|v| v.id != id);
            }
        }
        let t_back = s.epochs[back].time;
        assert!(t_back.diff_s(&s.epochs[gap - 1].time) > super::FORGET_AFTER_S);
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m.into();
        let after = |sc| {
            let est = run_method(sc, "smoothed_static", &cfg).unwrap();
            (est.into_iter())
                .filter(|x| x.time.diff_s(&t_back) >= 0.0)
                .collect::<Vec<_>>()
        };
        let (a, b) = (after(&with_gap), after(&unseen));
        assert_eq!(a.len(), 4 * (200 - back));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert!(
                x == y,
                "{} at {:?}: velocity {:?} after the gap, {:?} when first seen",
                x.vehicle,
                x.time,
                x.vel_mps,
                y.vel_mps
            );
        }
    }
}
