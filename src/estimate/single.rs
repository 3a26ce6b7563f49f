//! Single-vehicle methods: `spp` (a fix per epoch) and `ekf` (one EKF per vehicle, no map), and
//! helpers the other methods share.
use super::config::EstimatorConfig;
use super::diagnostics::diagnose;
use super::ekf::{self, Ekf, ProcessNoise};
use super::geom::{geometry_at, solve_fix, Fix, VehicleGeometry, VelocityFix, DOPPLER_FALSE_ALARM};
use super::{Context, Diagnostics, EstimateError, Estimator, GroupEpoch, Sink, VehicleEstimate};
use crate::frames::GpsTime;
use crate::gnss::{SatId, System};
use crate::map::prob::{lane_at, DirectionFilter};
use std::collections::BTreeMap;

/// A vehicle not seen for this long is forgotten and re-initialised when it returns (s).
pub(crate) const FORGET_AFTER_S: f64 = 5.0;

/// Per vehicle, its last fix and when it was: the starting point of its next fix. A vehicle
/// not seen for [`FORGET_AFTER_S`] starts from the map again, so the memory follows the
/// vehicles on the road, not those of the run.
#[derive(Debug, Default)]
pub(crate) struct FixStarts(BTreeMap<String, ([f64; 2], GpsTime)>);

impl FixStarts {
    /// Forgets the vehicles not seen for [`FORGET_AFTER_S`] before `now`.
    pub(crate) fn forget_before(&mut self, now: &GpsTime) {
        (self.0).retain(|_, (_, t)| now.diff_s(t) <= FORGET_AFTER_S);
    }

    /// Where the next fix of `vehicle` starts (`None`: from the map).
    pub(crate) fn start(&self, vehicle: &str) -> Option<[f64; 2]> {
        self.0.get(vehicle).map(|(xy, _)| *xy)
    }

    /// Records the fix `xy` of `vehicle` at `time`.
    pub(crate) fn record(&mut self, vehicle: &str, xy: [f64; 2], time: GpsTime) {
        self.0.insert(vehicle.to_string(), (xy, time));
    }
}

pub(crate) fn process_noise(cfg: &EstimatorConfig) -> ProcessNoise {
    ProcessNoise {
        sigma_ax2_m2s4: cfg.motion.sigma_ax2_m2s4,
        sigma_ay2_m2s4: cfg.motion.sigma_ay2_m2s4,
        clock_random_walk_m2_per_s: cfg.motion.clock_random_walk_m2_per_s,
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

/// Standard deviation (m) beyond which a pseudo-range residual of a single-receiver fix counts
/// as a fault rather than an error the estimators model: a healthy GPS L1 pseudo-range after
/// the broadcast corrections is off by a few metres (URA 2.4 m, ionosphere and troposphere
/// residuals, multipath), by some tens in the worst urban multipath. A gross pseudo-range or a
/// corrupted ephemeris (hundreds of metres to thousands of kilometres) fails the test at
/// once; the common biases and multipath the estimators model never do.
pub(crate) const FAULT_SIGMA_M: f64 = 30.0;

/// The fault test of a fix's residuals: chi2 / threshold (> 1: a fault), with the fix's
/// degrees of freedom (0 without redundancy).
fn inconsistency(cfg: &EstimatorConfig, residuals_m: &[f64], unknowns: usize) -> f64 {
    let var_m2 = cfg.measurement.sigma_z2_m2 + FAULT_SIGMA_M * FAULT_SIGMA_M;
    let dof = residuals_m.len().saturating_sub(unknowns);
    if dof == 0 {
        return 0.0;
    }
    let chi2: f64 = residuals_m.iter().map(|v| v * v).sum::<f64>() / var_m2;
    if chi2.is_finite() {
        chi2 / crate::gnss::spp::chi2_threshold(dof)
    } else {
        f64::INFINITY
    }
}

/// Share of `radius_m` (at least [`WITHIN_MARGIN_MIN_M`]) that [`fix_surely_within`] keeps
/// free for what one linearised step leaves out (the map's height under the fix, curvature).
const WITHIN_MARGIN: f64 = 0.2;
/// Least margin of [`fix_surely_within`] (m).
const WITHIN_MARGIN_MIN_M: f64 = 5.0;
/// [`fix_surely_within`] asks the step's residuals to pass the fault test with this much room.
const WITHIN_CONSISTENCY: f64 = 0.5;

/// Whether [`fix`] of `ve` (from any start) is certainly a fault-free fix within `radius_m` of
/// `xy`, judged from one Gauss-Newton step from `xy` with every satellite, in the unknowns of
/// the fix (x, y, clock, and the inter-system bias when satellites of both systems are in
/// view, as [`solve_fix`](super::geom::solve_fix)): the pseudo-ranges are linear to 1e-4 m
/// over tens of metres, so when the step lands well inside the radius and its residuals pass
/// the fault test with room to spare, the least-squares fix (whose residuals are no larger)
/// passes it too, excludes nothing, and lies where the step landed. `false` means "not
/// known": compute the fix. The lost-vehicle guard asks this first, so that a vehicle whose
/// estimate agrees with its pseudo-ranges costs one linearisation instead of the fix's
/// iterations and fault search.
pub(crate) fn fix_surely_within(
    ctx: &Context,
    cfg: &EstimatorConfig,
    ve: &super::VehicleEpoch,
    xy: [f64; 2],
    radius_m: f64,
) -> bool {
    let g = VehicleGeometry::new(&ctx.proj, xy, ctx.height_at(xy), ve, mask_rad(cfg));
    if super::geom::both_systems(&g.sats) {
        step_surely_within::<4>(cfg, &g, radius_m)
    } else {
        step_surely_within::<3>(cfg, &g, radius_m)
    }
}

/// [`fix_surely_within`] with `N` unknowns, at the geometry `g` of its point.
fn step_surely_within<const N: usize>(
    cfg: &EstimatorConfig,
    g: &VehicleGeometry,
    radius_m: f64,
) -> bool {
    let n = g.sats.len();
    // At least one redundant satellite for the fault test.
    if n <= N {
        return false;
    }
    let mut rows = Vec::with_capacity(n);
    let (hth, htv) =
        super::geom::fix_normal_equations::<N>(g, 0.0, 0.0, &|_| 0.0, |h, v| rows.push((*h, v)));
    let Some(inv) = hth.try_inverse() else {
        return false;
    };
    let dx = inv * htv;
    let residuals: Vec<f64> = rows.iter().map(|(h, v)| v - h.dot(&dx)).collect();
    let margin = (WITHIN_MARGIN * radius_m).max(WITHIN_MARGIN_MIN_M);
    dx[0].hypot(dx[1]) <= radius_m - margin
        && inconsistency(cfg, &residuals, N) <= WITHIN_CONSISTENCY
}

/// A fix starting from `start` (or the map centre), with the height from the map, with fault
/// detection and exclusion: when the fix fails (no convergence, singular) or its residuals fail
/// a chi-square test at 99.9 % with variance `sigma_z^2 + FAULT_SIGMA_M^2`, one satellite at a
/// time is left out (the consistent fix with the smallest residual RMS wins; if none is
/// consistent, the least inconsistent exclusion stays out and the search goes on) while one
/// redundant satellite remains. The exclusions are in [`Fix::excluded_prns`].
pub(crate) fn fix(
    ctx: &Context,
    cfg: &EstimatorConfig,
    ve: &super::VehicleEpoch,
    start: Option<[f64; 2]>,
) -> Result<Fix, EstimateError> {
    let h = |xy: [f64; 2]| ctx.height_at(xy);
    let solve = |ve: &super::VehicleEpoch| {
        solve_fix(
            &ctx.proj,
            ve,
            start.unwrap_or(ctx.start_xy),
            &h,
            mask_rad(cfg),
            &|_| 0.0,
        )
    };
    // (x, y, clock), and the inter-system bias with both systems.
    let unknowns = |f: &Fix| 3 + usize::from(f.isb.is_some());
    let inconsistency = |f: &Fix| inconsistency(cfg, &f.residuals_m, unknowns(f));
    let first = solve(ve);
    let mut err = match first {
        Ok(f) if inconsistency(&f) <= 1.0 => return Ok(f),
        Ok(f) => Ok(f),
        Err(e) => Err(e),
    };
    let mut excluded: Vec<SatId> = Vec::new();
    let mut sub = ve.clone();
    loop {
        let candidates: Vec<SatId> = ve
            .meas
            .iter()
            .filter(|m| m.elevation_rad >= mask_rad(cfg) && !excluded.contains(&m.sat))
            .map(|m| m.sat)
            .collect();
        // One more out must leave a redundant satellite (3 unknowns with the map's height, 4
        // with both systems).
        let has = |sys: System| {
            (ve.meas.iter()).any(|m| m.sat.system == sys && candidates.contains(&m.sat))
        };
        let isb = has(System::Gps) && has(System::Galileo);
        if candidates.len() < 5 + usize::from(isb) {
            return err;
        }
        let mut best_ok: Option<(f64, SatId, Fix)> = None;
        let mut best_bad: Option<(f64, SatId, Fix)> = None;
        for &prn in &candidates {
            sub.meas.clear();
            sub.meas.extend(
                ve.meas
                    .iter()
                    .filter(|m| m.sat != prn && !excluded.contains(&m.sat))
                    .cloned(),
            );
            let Ok(f) = solve(&sub) else { continue };
            let r = inconsistency(&f);
            if r <= 1.0 {
                let n = f.residuals_m.len().max(1) as f64;
                let rms = (f.residuals_m.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
                if best_ok.as_ref().is_none_or(|b| rms < b.0) {
                    best_ok = Some((rms, prn, f));
                }
            } else if best_bad.as_ref().is_none_or(|b| r < b.0) {
                best_bad = Some((r, prn, f));
            }
        }
        // The solution without the excluded satellites; the geometry and residuals of all.
        let with_all = |mut f: Fix, excluded: &[SatId]| {
            let isb_m = f.isb.map_or(0.0, |i| i.m);
            (f.geom, f.residuals_m) = geometry_at(
                &ctx.proj,
                ve,
                f.xy,
                &h,
                mask_rad(cfg),
                f.clock_m,
                isb_m,
                &|_| 0.0,
            );
            f.excluded_prns = excluded.to_vec();
            f
        };
        if let Some((_, prn, f)) = best_ok {
            excluded.push(prn);
            return Ok(with_all(f, &excluded));
        }
        match best_bad {
            Some((_, prn, f)) => {
                excluded.push(prn);
                err = Ok(with_all(f, &excluded));
            }
            None => return err,
        }
    }
}

/// `spp`: the single-receiver fix of every vehicle, each epoch alone.
pub struct Spp {
    ctx: Context,
    cfg: EstimatorConfig,
    starts: FixStarts,
}

impl Spp {
    /// A new `spp` estimator.
    pub fn new(ctx: Context, cfg: EstimatorConfig) -> Spp {
        Spp {
            ctx,
            cfg,
            starts: FixStarts::default(),
        }
    }
}

impl Estimator for Spp {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        self.starts.forget_before(&epoch.time);
        for ve in &epoch.vehicles {
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, self.starts.start(&ve.id)) else {
                continue;
            };
            self.starts.record(&ve.id, f.xy, epoch.time);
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
                    used_sats: f.geom.sats.len().saturating_sub(f.excluded_prns.len()) as u32,
                    // The satellites fault detection left out of this epoch's fix.
                    rejected_sats: f.excluded_prns.len() as f64,
                    excluded_prns: f.excluded_prns.clone(),
                    ..Default::default()
                },
            };
            if finite_estimate(&e) {
                sink.vehicle(&e);
                if sink.wants_diagnostics() {
                    let out = &f.excluded_prns;
                    let isb_m = f.isb.map_or(0.0, |i| i.m);
                    sink.diagnostics(diagnose(
                        &self.ctx.proj,
                        ve,
                        &e,
                        mask_rad(&self.cfg),
                        &|sat| galileo_isb(sat, isb_m),
                        &|prn| f64::from(u8::from(!out.contains(&prn))),
                    ));
                }
            }
        }
        Ok(())
    }

    fn method(&self) -> &'static str {
        "spp"
    }
}

/// Initial EKF of a vehicle from its fix, shifted by `clock_shift` (x, y, clock, ISB); with
/// the fix's inter-system bias when it has one.
pub(crate) fn ekf_from_fix(cfg: &EstimatorConfig, f: &Fix, clock_shift: &[f64; 4]) -> Ekf {
    let mut e = Ekf::new(ekf::State::zeros(), ekf::Cov::zeros());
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
    if let Some(i) = &f.isb {
        let s2 = cfg.measurement.sigma_z2_m2;
        let mut cross = ekf::State::zeros();
        for (k, &j) in idx.iter().enumerate() {
            cross[j] = i.cofactor[k] * s2;
        }
        e.isb = Some(ekf::Isb {
            m: i.m + clock_shift[3],
            cross,
            var: i.cofactor[3] * s2,
        });
    }
    e
}

/// The inter-system bias `isb_m` for a Galileo satellite, 0 for GPS: what a diagnostics
/// residual subtracts besides the receiver clock.
pub(crate) fn galileo_isb(sat: SatId, isb_m: f64) -> f64 {
    if sat.system == System::Galileo {
        isb_m
    } else {
        0.0
    }
}

/// A Galileo pseudo-range's arrival at a filter without an inter-system bias gives it one,
/// of prior [`ekf::ISB_PRIOR_SIGMA_M`].
pub(crate) fn ensure_isb_for(e: &mut Ekf, g: &VehicleGeometry) {
    if e.isb.is_none() && g.sats.iter().any(|s| s.isb_column() != 0.0) {
        e.ensure_isb(0.0, ekf::ISB_PRIOR_SIGMA_M * ekf::ISB_PRIOR_SIGMA_M);
    }
}

/// The Doppler velocity fix of a vehicle's geometry when the configuration uses Dopplers
/// (`measurement.doppler_sigma_mps` > 0) and the epoch has enough of them.
pub(crate) fn doppler_fix(cfg: &EstimatorConfig, g: &VehicleGeometry) -> Option<VelocityFix> {
    let sigma = cfg.measurement.doppler_sigma_mps;
    (sigma > 0.0)
        .then(|| g.velocity_fix(sigma, DOPPLER_FALSE_ALARM))
        .flatten()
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
        // A track older than FORGET_AFTER_S is never predicted again (the vehicle starts from a
        // fix), so it goes: the memory follows the vehicles on the road, not those of the run.
        let now = epoch.time;
        (self.tracks).retain(|_, t| now.diff_s(&t.last) <= FORGET_AFTER_S);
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
            // A track starting from a fix leaves its excluded satellites out of this epoch's
            // update too.
            let (mut e, excluded) = match tr {
                Some(e) => (e, Vec::new()),
                None => {
                    let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                        continue;
                    };
                    (ekf_from_fix(&self.cfg, &f, &[0.0; 4]), f.excluded_prns)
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
            ensure_isb_for(&mut e, &g);
            let mut rows = Vec::with_capacity(g.sats.len());
            let mut nu = Vec::with_capacity(g.sats.len());
            for k in 0..g.sats.len() {
                if excluded.contains(&g.sats[k].sat) {
                    continue;
                }
                let (rg, gx, gy) = g.range_and_grad(k, &p);
                let col = g.sats[k].isb_column();
                rows.push((gx, gy, col));
                nu.push(g.sats[k].rho_m - rg - e.x[ekf::IB] - col * e.isb_m());
            }
            let updated = rows.len() >= 3;
            if updated {
                ekf::batch_update(&mut e, &rows, &nu, r);
            }
            if let Some(v) = doppler_fix(&self.cfg, &g) {
                ekf::velocity_update(&mut e, &v.mean, &v.cov);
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
                    rejected_sats: excluded.len() as f64,
                    excluded_prns: excluded,
                    ..Default::default()
                },
            );
            if finite_estimate(&est) {
                sink.vehicle(&est);
                if sink.wants_diagnostics() {
                    let out = &est.diag.excluded_prns;
                    sink.diagnostics(diagnose(
                        &self.ctx.proj,
                        ve,
                        &est,
                        mask_rad(&self.cfg),
                        &|sat| galileo_isb(sat, e.isb_m()),
                        &|prn| f64::from(u8::from(updated && !out.contains(&prn))),
                    ));
                }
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

#[cfg(test)]
mod tests {
    use crate::estimate::EstimatorConfig;
    use crate::testkit::synthetic::{generate, run_method, ScenarioParams};

    /// The guard's shortcut holds: wherever it says the fix is within the radius, the fix is a
    /// fault-free one within it; it says so at the fix itself (the work it saves), never 200 m
    /// away, and never with a gross pseudo-range in the epoch.
    #[test]
    fn a_fix_surely_within_is_within() {
        use super::{fix, fix_surely_within};
        use crate::estimate::Context;
        use crate::frames::NetProjection;
        let mut s = generate(&ScenarioParams {
            epochs: 40,
            satellites: 8,
            multipath_prob: 0.25,
            ..Default::default()
        });
        for e in s.epochs.iter_mut().skip(30) {
            e.vehicles[0].meas[2].pseudorange_m += 1.0e4;
        }
        let cfg = EstimatorConfig::default();
        let ctx = Context::new(
            NetProjection::from_location(&s.location, None).unwrap(),
            &s.map,
            s.ground_height_m,
        );
        let radius = 50.0;
        let (mut yes, mut no) = (0, 0);
        for (k, e) in s.epochs.iter().enumerate() {
            for ve in &e.vehicles {
                let f = fix(&ctx, &cfg, ve, None).unwrap();
                let gross = k >= 30 && ve.id == e.vehicles[0].id;
                assert_eq!(fix_surely_within(&ctx, &cfg, ve, f.xy, radius), !gross);
                for (j, d) in [0.0, 10.0, 30.0, 39.0, 45.0, 55.0, 200.0]
                    .iter()
                    .enumerate()
                {
                    let a = 0.7 * (k * 7 + j) as f64;
                    let xy = [f.xy[0] + d * a.cos(), f.xy[1] + d * a.sin()];
                    if fix_surely_within(&ctx, &cfg, ve, xy, radius) {
                        yes += 1;
                        let dist = (f.xy[0] - xy[0]).hypot(f.xy[1] - xy[1]);
                        assert!(
                            dist <= radius && f.excluded_prns.is_empty(),
                            "{d} m: {dist}"
                        );
                        assert!(*d < radius, "{d} m");
                    } else {
                        no += 1;
                        assert!(gross || *d > 30.0, "{d} m refused");
                    }
                }
            }
        }
        assert!(yes > 0 && no > 0, "{yes} / {no}");
    }

    /// Regression: [`fix_surely_within`] stepped in (x, y, clock) alone, so on an epoch with
    /// both systems the receiver's inter-system bias went into the step's position (and, when
    /// large, its residuals), and the lost-vehicle guard computed full fixes it did not need.
    /// With the bias as a fourth unknown (the model of `solve_fix`), on noise-free epochs of
    /// four GPS and four Galileo satellites whose Galileo pseudo-ranges are `isb_m` longer,
    /// the truth and every point 0.5 m inside the step's room (radius less margin: 39.5 m for
    /// the 50 m guard) are surely within the guard, and a point 50 m off is not. (Before, with
    /// a 10 m bias, 27 of 64 points 39.5 m away were refused, and with 100 m the truth itself.)
    #[test]
    fn a_fix_surely_within_models_the_inter_system_bias() {
        use super::{fix_surely_within, WITHIN_MARGIN, WITHIN_MARGIN_MIN_M};
        use crate::estimate::Context;
        use crate::frames::NetProjection;
        use crate::gnss::SatId;
        let s = generate(&ScenarioParams {
            epochs: 1,
            satellites: 8,
            sigma_z_m: 0.0,
            common_sigma_m: 0.0,
            ..Default::default()
        });
        let cfg = EstimatorConfig::default();
        let ctx = Context::new(
            NetProjection::from_location(&s.location, None).unwrap(),
            &s.map,
            s.ground_height_m,
        );
        let radius = cfg.groups.lost_after_m;
        let room = radius - (WITHIN_MARGIN * radius).max(WITHIN_MARGIN_MIN_M) - 0.5;
        for isb_m in [10.0, 100.0] {
            for ve in &s.epochs[0].vehicles {
                let truth = s.truth_xy[0][&ve.id];
                let mut mixed = ve.clone();
                for (k, m) in (mixed.meas.iter_mut().enumerate()).filter(|(k, _)| k % 2 == 1) {
                    m.sat = SatId::galileo(k as u8 + 1);
                    m.pseudorange_m += isb_m;
                }
                let at = |d: f64, j: usize| {
                    let a = j as f64 * std::f64::consts::TAU / 64.0;
                    [truth[0] + d * a.cos(), truth[1] + d * a.sin()]
                };
                assert!(fix_surely_within(&ctx, &cfg, &mixed, truth, radius));
                for j in 0..64 {
                    for (epoch, name) in [(ve, "GPS"), (&mixed, "mixed")] {
                        assert!(
                            fix_surely_within(&ctx, &cfg, epoch, at(room, j), radius),
                            "{isb_m} m, {}, {name}: {room} m in direction {j} refused",
                            ve.id
                        );
                    }
                    assert!(!fix_surely_within(&ctx, &cfg, &mixed, at(50.0, j), radius));
                }
            }
        }
    }

    /// One gross pseudo-range (+10 km on one satellite of one vehicle, every epoch) costs that
    /// satellite, not the fix: `spp` stays within metres of the truth and says it left one out.
    #[test]
    fn a_gross_pseudo_range_is_excluded_from_the_fix() {
        let mut s = generate(&ScenarioParams {
            epochs: 20,
            satellites: 8,
            ..Default::default()
        });
        let victim = s.epochs[0].vehicles[0].id.clone();
        for e in &mut s.epochs {
            for v in &mut e.vehicles {
                if v.id == victim {
                    v.meas[0].pseudorange_m += 1.0e4;
                }
            }
        }
        let est = run_method(&s, "spp", &EstimatorConfig::default()).unwrap();
        let mut checked = 0;
        for (k, e) in s.epochs.iter().enumerate() {
            for x in est.iter().filter(|x| x.time == e.time) {
                let t = s.truth_xy[k][&x.vehicle];
                let err = ((x.pos_m[0] - t[0]).powi(2) + (x.pos_m[1] - t[1]).powi(2)).sqrt();
                assert!(err < 20.0, "{} at epoch {k}: {err:.1} m", x.vehicle);
                let expect = if x.vehicle == victim { 1.0 } else { 0.0 };
                assert_eq!(x.diag.rejected_sats, expect, "{}", x.vehicle);
                checked += usize::from(x.vehicle == victim);
            }
        }
        assert_eq!(checked, 20);
    }

    /// One gross pseudo-range (+10 km) in one vehicle's first epoch only: `ekf` starts that
    /// track from the fix without it and leaves it out of the same epoch's update, and the
    /// static CMM leaves it out of the vehicle's clock and the common biases; both say so in
    /// `excluded_prns` at that epoch and nowhere else. (The update and the clock used it.)
    #[test]
    fn a_gross_first_pseudo_range_is_left_out_by_ekf_and_static() {
        let mut s = generate(&ScenarioParams {
            epochs: 10,
            satellites: 8,
            ..Default::default()
        });
        let victim = s.epochs[0].vehicles[0].id.clone();
        let prn = s.epochs[0].vehicles[0].meas[0].sat;
        s.epochs[0].vehicles[0].meas[0].pseudorange_m += 1.0e4;
        let cfg = EstimatorConfig::default();
        let spp = run_method(&s, "spp", &cfg).unwrap();
        let first = |est: &[crate::estimate::VehicleEstimate]| {
            est.iter()
                .find(|x| x.vehicle == victim && x.time == s.epochs[0].time)
                .cloned()
                .unwrap()
        };
        let clock = first(&spp).clock_bias_m;
        for method in ["ekf", "static"] {
            let est = run_method(&s, method, &cfg).unwrap();
            let x = first(&est);
            let t = s.truth_xy[0][&victim];
            let err = ((x.pos_m[0] - t[0]).powi(2) + (x.pos_m[1] - t[1]).powi(2)).sqrt();
            assert!(err < 20.0, "{method}: {err:.1} m");
            assert!(
                (x.clock_bias_m - clock).abs() < 100.0,
                "{method}: clock {} m, spp {clock} m",
                x.clock_bias_m
            );
            assert_eq!(x.diag.excluded_prns, [prn], "{method}");
            assert_eq!(x.diag.rejected_sats, 1.0, "{method}");
            let flagged = est
                .iter()
                .filter(|e| !e.diag.excluded_prns.is_empty())
                .count();
            assert_eq!(flagged, 1, "{method}");
        }
    }
}
