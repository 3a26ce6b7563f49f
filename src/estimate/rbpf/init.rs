//! Seeding a particle set, and the vehicles and satellites that join a running one (outside
//! the paper's five steps).
//!
//! Two seedings, chosen once ([`Seeding::new`]):
//! - truth (the paper, `rbpf_paper`), at the filter's first seeding only: every common bias is
//!   the true one plus N(0, sigma_n^2) (`rbpf.truth_sigma_n2_m2`); a satellite without a true
//!   bias starts at the group's mean residual with `rbpf.new_sat_sigma_m`. The truth is read
//!   once, at the run's first epoch: a later re-seed (every weight vanished) and a group formed
//!   later seed from the map as below, and their estimates still say `uses_truth`;
//! - map (coopnav, `rbpf`, no truth): the part of the common biases orthogonal to the
//!   position/clock geometry is the group's robust mean single-receiver residual over the last
//!   `rbpf.init_window_s` seconds of epochs (median, values beyond [`ROBUST_K`] robust sigmas
//!   left out); the part that moves every fix by one common offset e (C = r + g e) is drawn
//!   from a wide prior, weighted by the map (eq. 17 with the exact on-lane probability, over
//!   the fixes of up to [`INIT_MAP_EPOCHS`] epochs of that window) over
//!   [`INIT_CANDIDATES_PER_PARTICLE`] candidates per particle and resampled to the particle
//!   count.
//!
//! Each vehicle's EKF in a particle starts from its single-receiver fix corrected by that
//! particle's biases, (H^T H)^-1 H^T C.
use super::super::geom::Fix;
use super::super::resample::{normalise_log_weights, stream, systematic, Stream};
use super::super::single::{ekf_from_fix, fix};
use super::super::{ekf, EstimateError, GroupEpoch};
use super::{Particle, Rbpf, SatSlot, VehFilter, VehSlot, VehWork};
use crate::estimate::config::{BiasInit, EstimatorConfig};
use crate::gnss::SatId;
use crate::map::prob::{on_lane_probability_exact, Gaussian2};
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};
use std::collections::{BTreeMap, VecDeque};

/// Map-initialisation candidates per particle.
const INIT_CANDIDATES_PER_PARTICLE: usize = 10;
/// Epochs of the initialisation window used in the map search of the common offset.
const INIT_MAP_EPOCHS: usize = 5;
/// Robust mean: residuals further than this many robust sigmas (1.4826 MAD) from the median
/// are left out.
const ROBUST_K: f64 = 3.0;
/// Jitter of the map-initialisation offsets after resampling (m).
const INIT_JITTER_M: f64 = 0.1;

/// How a particle set's common biases are seeded.
pub(super) enum Seeding {
    /// The paper's first seeding: the truth (PRN -> true common bias, m) plus N(0, sigma_n^2).
    Truth(BTreeMap<SatId, f64>),
    /// coopnav: the group's residuals and a map search of the common offset. `read_truth`: the
    /// method read the truth once (`rbpf_paper` after its first seeding).
    Map {
        /// The estimates are labelled as having read the truth.
        read_truth: bool,
    },
}

impl Seeding {
    /// The seeding of `cfg`; the truth is required for `rbpf.init = "truth"`.
    pub(super) fn new(
        cfg: &EstimatorConfig,
        truth: Option<BTreeMap<SatId, f64>>,
        method: &str,
    ) -> Result<Seeding, EstimateError> {
        match (cfg.rbpf.init, truth) {
            (BiasInit::Truth, Some(t)) => Ok(Seeding::Truth(t)),
            (BiasInit::Truth, None) => Err(EstimateError::NeedsTruth {
                method: method.to_string(),
            }),
            (BiasInit::Map, _) => Ok(Seeding::Map { read_truth: false }),
        }
    }

    /// Whether the estimates are labelled as having read the truth.
    pub(super) fn uses_truth(&self) -> bool {
        matches!(self, Seeding::Truth(_) | Seeding::Map { read_truth: true })
    }

    /// After the truth was read (or when it may no longer be: a group formed after the first
    /// epoch), every seeding is from the map.
    pub(super) fn spend_truth(&mut self) {
        if let Seeding::Truth(_) = self {
            *self = Seeding::Map { read_truth: true };
        }
    }
}

/// The group's satellites at a seeding and what the window says of their biases.
struct BiasPrior {
    /// The satellites (sorted).
    prns: Vec<SatId>,
    /// Robust mean residual per satellite (m).
    rbar: Vec<f64>,
    /// Mean range gradient (x, y) per satellite over the current fixes.
    gbar: Vec<[f64; 2]>,
}

/// Mean of `v` without the values further than [`ROBUST_K`] robust sigmas from the median
/// (0 for an empty slice). Reorders `v`.
pub(super) fn robust_mean(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let med = median_sorted(v);
    let mut dev: Vec<f64> = v.iter().map(|x| (x - med).abs()).collect();
    dev.sort_by(f64::total_cmp);
    let lim = ROBUST_K * 1.4826 * median_sorted(&dev);
    let (mut sum, mut n) = (0.0, 0usize);
    for &x in v.iter() {
        if (x - med).abs() <= lim {
            sum += x;
            n += 1;
        }
    }
    if n == 0 {
        med
    } else {
        sum / n as f64
    }
}

fn median_sorted(v: &[f64]) -> f64 {
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Per-particle state correction of a vehicle's fix for biases `c` (over the fix's
/// satellites): Delta = (H^T H)^-1 H^T c, to be subtracted.
fn fix_shift(f: &Fix, c: &[f64]) -> [f64; 4] {
    let g = &f.geom;
    if let Some(i) = &f.isb {
        // Both systems: (x, y, clock, ISB) shift by the full cofactor.
        let mut cof = nalgebra::Matrix4::zeros();
        cof.fixed_view_mut::<3, 3>(0, 0).copy_from(&f.cofactor);
        for k in 0..4 {
            cof[(3, k)] = i.cofactor[k];
            cof[(k, 3)] = i.cofactor[k];
        }
        let mut htc = nalgebra::Vector4::zeros();
        for k in 0..g.sats.len() {
            let (_, gx, gy) = g.range_and_grad(k, &g.p0);
            htc += nalgebra::Vector4::new(gx, gy, 1.0, g.sats[k].isb_column()) * c[k];
        }
        let d = cof * htc;
        return [-d[0], -d[1], -d[2], -d[3]];
    }
    let mut htc = nalgebra::Vector3::zeros();
    for k in 0..g.sats.len() {
        let (_, gx, gy) = g.range_and_grad(k, &g.p0);
        htc += nalgebra::Vector3::new(gx, gy, 1.0) * c[k];
    }
    let d = f.cofactor * htc;
    [-d[0], -d[1], -d[2], 0.0]
}

/// A vehicle's filter in a particle: its fix corrected by the particle's biases `c` over the
/// fix's satellites.
pub(super) fn filter_from_fix(cfg: &EstimatorConfig, f: &Fix, c: &[f64]) -> VehFilter {
    VehFilter::new(ekf_from_fix(cfg, f, &fix_shift(f, c)))
}

/// The biases of `prns` of one particle, over a fix's satellites (0 where it has none).
fn biases_over(f: &Fix, bias_of: impl Fn(SatId) -> Option<f64>) -> Vec<f64> {
    f.geom
        .sats
        .iter()
        .map(|s| bias_of(s.sat).unwrap_or(0.0))
        .collect()
}

impl BiasPrior {
    /// The satellites of `fixes` (the current epoch's) and their robust mean residual over
    /// `window` (every epoch's fixes, the current one included).
    fn new(fixes: &[(String, Fix)], window: &[Vec<Fix>]) -> BiasPrior {
        // Per satellite of the current fixes: the sum of its range gradients and their count.
        // The satellites are this map's keys, so every satellite of a fix has its entry (no
        // lookup that could miss).
        let mut grads: BTreeMap<SatId, ([f64; 2], usize)> = BTreeMap::new();
        for (_, f) in fixes {
            for (k, s) in f.geom.sats.iter().enumerate() {
                let (_, gx, gy) = f.geom.range_and_grad(k, &f.geom.p0);
                let e = grads.entry(s.sat).or_insert(([0.0; 2], 0));
                e.0[0] += gx;
                e.0[1] += gy;
                e.1 += 1;
            }
        }
        let prns: Vec<SatId> = grads.keys().copied().collect();
        let gbar: Vec<[f64; 2]> = grads
            .values()
            .map(|&(g, n)| [g[0] / n as f64, g[1] / n as f64])
            .collect();
        // Window fixes may hold satellites the current fixes lack: those are left out.
        let mut res: Vec<Vec<f64>> = vec![Vec::new(); prns.len()];
        for f in window.iter().flatten() {
            for (k, s) in f.geom.sats.iter().enumerate() {
                if let Ok(j) = prns.binary_search(&s.sat) {
                    res[j].push(f.residuals_m[k]);
                }
            }
        }
        let rbar: Vec<f64> = res.iter_mut().map(|v| robust_mean(v)).collect();
        BiasPrior { prns, rbar, gbar }
    }

    fn slot(&self, prn: SatId) -> Option<usize> {
        self.prns.binary_search(&prn).ok()
    }
}

/// The window's epochs that weigh the offset candidates: up to [`INIT_MAP_EPOCHS`] of `nw`
/// spread evenly, the current (last) one included.
fn map_epochs(nw: usize) -> Vec<usize> {
    if nw <= INIT_MAP_EPOCHS {
        (0..nw).collect()
    } else {
        let mut v: Vec<usize> = (0..INIT_MAP_EPOCHS)
            .map(|i| (nw - 1) - i * (nw - 1) / (INIT_MAP_EPOCHS - 1))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }
}

impl Rbpf {
    /// The random stream of a seeding at this epoch: one per re-seed count of the filter,
    /// none shared with another purpose.
    pub(super) fn seeding_stream(&self) -> rand::rngs::Xoshiro256PlusPlus {
        stream(self.cfg.seed, self.epoch_index, self.reseeds, Stream::Seed)
    }

    /// (Re-)seeds the whole group from this epoch and its window, forgetting the lock windows.
    /// Returns false if no vehicle had a fix (the set stays empty).
    pub(super) fn seed(&mut self, epoch: &GroupEpoch) -> bool {
        self.parts.clear();
        self.lock.clear();
        let n = self.cfg.rbpf.particles;
        let fixes: Vec<(String, Fix)> = epoch
            .vehicles
            .iter()
            .filter_map(|ve| {
                fix(&self.ctx, &self.cfg, ve, None)
                    .ok()
                    .map(|f| (ve.id.clone(), f))
            })
            .collect();
        if fixes.is_empty() {
            return false;
        }
        for (id, f) in &fixes {
            self.note_fix(id, f);
        }
        // The window's fixes (older epochs first, the current one last).
        let mut window: Vec<Vec<Fix>> = self
            .history
            .iter()
            .filter(|e| e.time != epoch.time)
            .map(|e| {
                e.vehicles
                    .iter()
                    .filter_map(|ve| fix(&self.ctx, &self.cfg, ve, None).ok())
                    .collect()
            })
            .collect();
        window.push(fixes.iter().map(|(_, f)| f.clone()).collect());
        let prior = BiasPrior::new(&fixes, &window);
        self.sats = prior
            .prns
            .iter()
            .map(|&sat| SatSlot {
                sat,
                last_seen: epoch.time,
            })
            .collect();
        self.vehs = fixes
            .iter()
            .map(|(id, _)| VehSlot {
                id: id.clone(),
                last: epoch.time,
                lock: VecDeque::new(),
            })
            .collect();
        let mut rng = self.seeding_stream();
        let biases = match &self.models.seeding {
            Seeding::Truth(truth) => self.truth_biases(truth, &prior, &mut rng),
            Seeding::Map { .. } => self.map_biases(&fixes, &window, &prior, &mut rng),
        };
        self.models.seeding.spend_truth();
        self.parts = biases
            .into_iter()
            .map(|bias| {
                let veh = fixes
                    .iter()
                    .map(|(_, f)| {
                        let c = biases_over(f, |prn| prior.slot(prn).map(|j| bias[j]));
                        Some(filter_from_fix(&self.cfg, f, &c))
                    })
                    .collect();
                Particle { bias, veh }
            })
            .collect();
        self.logw = vec![-(n as f64).ln(); n];
        true
    }

    /// The paper's seeding: per particle, the truth plus N(0, sigma_n^2) per satellite.
    fn truth_biases(
        &self,
        truth: &BTreeMap<SatId, f64>,
        prior: &BiasPrior,
        rng: &mut rand::rngs::Xoshiro256PlusPlus,
    ) -> Vec<Vec<f64>> {
        let sn = self.cfg.rbpf.truth_sigma_n2_m2.sqrt();
        (0..self.cfg.rbpf.particles)
            .map(|_| {
                prior
                    .prns
                    .iter()
                    .enumerate()
                    .map(|(j, prn)| {
                        let z: f64 = StandardNormal.sample(rng);
                        match truth.get(prn) {
                            Some(t) => t + sn * z,
                            None => prior.rbar[j] + self.cfg.rbpf.new_sat_sigma_m * z,
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// coopnav's seeding: candidate common offsets e from a wide prior, weighted by the map
    /// over the window, resampled and jittered; each particle's biases are r + g e.
    fn map_biases(
        &self,
        fixes: &[(String, Fix)],
        window: &[Vec<Fix>],
        prior: &BiasPrior,
        rng: &mut rand::rngs::Xoshiro256PlusPlus,
    ) -> Vec<Vec<f64>> {
        let n = self.cfg.rbpf.particles;
        let s2 = self.cfg.measurement.sigma_z2_m2;
        let mut cof = nalgebra::Matrix2::zeros();
        for (_, f) in fixes {
            cof += f.cofactor.fixed_view::<2, 2>(0, 0) / fixes.len() as f64;
        }
        let sp = self.cfg.rbpf.init_spread_m;
        let spread =
            cof * (self.cfg.rbpf.init_spread_factor * s2) + nalgebra::Matrix2::identity() * sp * sp;
        let l = spread
            .cholesky()
            .map(|c| c.l())
            .unwrap_or_else(|| nalgebra::Matrix2::identity() * 3.0);
        let epochs = map_epochs(window.len());
        let m = n * INIT_CANDIDATES_PER_PARTICLE;
        let mut cand = Vec::with_capacity(m);
        let mut lw = Vec::with_capacity(m);
        let mut scratch = Vec::new();
        for _ in 0..m {
            let z = nalgebra::Vector2::new(StandardNormal.sample(rng), StandardNormal.sample(rng));
            let e = l * z;
            let mut w = 0.0;
            for f in epochs.iter().flat_map(|&i| &window[i]) {
                let c = f.cofactor * s2;
                let g = Gaussian2 {
                    mean: [f.xy[0] - e[0], f.xy[1] - e[1]],
                    cov: [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]],
                };
                let p = on_lane_probability_exact(self.ctx.lanes.as_ref(), &g, None, &mut scratch);
                w += p.max(self.cfg.map.min_lane_probability).ln();
            }
            cand.push(e);
            lw.push(w);
        }
        let w = normalise_log_weights(&mut lw).unwrap_or_else(|| vec![1.0 / m as f64; m]);
        let idx = systematic(&w, n, rng.random::<f64>());
        let chosen: Vec<nalgebra::Vector2<f64>> = idx
            .iter()
            .map(|&i| {
                cand[i]
                    + nalgebra::Vector2::new(StandardNormal.sample(rng), StandardNormal.sample(rng))
                        * INIT_JITTER_M
            })
            .collect();
        // Along a direction the map cannot see (a group on one road), the map weight did
        // not choose the offset: the set keeps the prior's mean there, zero, as resampling
        // does later (`rbpf.resample_hold_mean`).
        let at: Vec<Option<[f64; 2]>> = fixes.iter().map(|(_, f)| Some(f.xy)).collect();
        let blind = if self.cfg.rbpf.resample_hold_mean {
            super::resample::blind_direction(&at, self.ctx.lanes.as_ref())
        } else {
            None
        };
        let along = blind.map_or(0.0, |d| {
            chosen
                .iter()
                .map(|e| e[0] * d[0] + e[1] * d[1])
                .sum::<f64>()
                / chosen.len() as f64
        });
        let d = blind.unwrap_or([0.0; 2]);
        chosen
            .iter()
            .map(|&e| {
                let e = e - nalgebra::Vector2::new(d[0], d[1]) * along;
                (0..prior.prns.len())
                    .map(|j| prior.rbar[j] + prior.gbar[j][0] * e[0] + prior.gbar[j][1] * e[1])
                    .collect()
            })
            .collect()
    }

    /// Adds vehicles seen for the first time (or after being forgotten) to every particle;
    /// returns their slots.
    pub(super) fn join_vehicles(&mut self, epoch: &GroupEpoch) -> Vec<usize> {
        let mut fresh = Vec::new();
        for ve in &epoch.vehicles {
            if self.veh_slot(&ve.id).is_some() {
                continue;
            }
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                continue;
            };
            self.vehs.push(VehSlot {
                id: ve.id.clone(),
                last: epoch.time,
                lock: VecDeque::new(),
            });
            self.note_fix(&ve.id, &f);
            self.place_vehicle(&f, None);
            fresh.push(self.vehs.len() - 1);
        }
        fresh
    }

    /// Puts a vehicle's filter from its fix `f` into every particle: appended (`slot` `None`)
    /// or replacing vehicle slot `slot`.
    pub(super) fn place_vehicle(&mut self, f: &Fix, slot: Option<usize>) {
        let slots: Vec<Option<usize>> = f.geom.sats.iter().map(|s| self.sat_slot(s.sat)).collect();
        for p in &mut self.parts {
            let c: Vec<f64> = slots.iter().map(|s| s.map_or(0.0, |j| p.bias[j])).collect();
            let vf = Some(filter_from_fix(&self.cfg, f, &c));
            match slot {
                Some(i) => p.veh[i] = vf,
                None => p.veh.push(vf),
            }
        }
    }

    /// Seeds satellites seen for the first time in every particle from the group's residuals
    /// given that particle's vehicles at this epoch: their states predicted to it (the mean of
    /// eq. 4; this runs before the particles' prediction), not the previous epoch's.
    pub(super) fn seed_new_sats(&mut self, epoch: &GroupEpoch, work: &[VehWork]) {
        let mut new_prns: Vec<SatId> = work
            .iter()
            .flat_map(|w| w.geom.sats.iter().map(|s| s.sat))
            .filter(|&prn| self.sat_slot(prn).is_none())
            .collect();
        new_prns.sort_unstable();
        new_prns.dedup();
        for prn in new_prns {
            self.sats.push(SatSlot {
                sat: prn,
                last_seen: epoch.time,
            });
            let sz = self.cfg.measurement.sigma_z2_m2.sqrt();
            let seen: Vec<(usize, usize)> = work
                .iter()
                .enumerate()
                .filter_map(|(wi, w)| {
                    w.geom
                        .sats
                        .iter()
                        .position(|s| s.sat == prn)
                        .map(|k| (wi, k))
                })
                .collect();
            let seed = self.cfg.seed;
            let ei = self.epoch_index;
            for (pk, p) in self.parts.iter_mut().enumerate() {
                let mut acc = 0.0;
                let mut n = 0usize;
                for &(wi, k) in &seen {
                    let w = &work[wi];
                    if let Some(vf) = &p.veh[w.slot] {
                        let x = &vf.ekf.x;
                        let dt = if w.fresh { 0.0 } else { w.dt_s };
                        let pos = w
                            .geom
                            .ecef(x[ekf::IX] + dt * x[ekf::IVX], x[ekf::IY] + dt * x[ekf::IVY]);
                        let (r, _, _) = w.geom.range_and_grad(k, &pos);
                        let isb = w.geom.sats[k].isb_column() * vf.ekf.isb_m();
                        acc += w.geom.sats[k].rho_m - r - (x[ekf::IB] + dt * x[ekf::ID]) - isb;
                        n += 1;
                    }
                }
                let mut rng = stream(seed, ei, pk as u64, Stream::NewSatellite(prn));
                let z: f64 = StandardNormal.sample(&mut rng);
                let b = if n > 0 {
                    acc / n as f64 + z * sz / (n as f64).sqrt()
                } else {
                    z * self.cfg.rbpf.new_sat_sigma_m
                };
                p.bias.push(b);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Context;
    use crate::testkit::synthetic::{generate, ScenarioParams};

    /// The group's satellites are those of the current fixes, whichever vehicle sees them: a
    /// vehicle whose geometry lacks one the group has, and a window fix with one no current fix
    /// has, give one slot per current satellite, its gradient averaged over the vehicles that
    /// see it and its residual over the window's fixes that hold it.
    #[test]
    fn the_bias_prior_takes_every_satellite_of_the_current_fixes() {
        let s = generate(&ScenarioParams {
            epochs: 3,
            satellites: 8,
            ..Default::default()
        });
        let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
        let ctx = Context::new(proj, &s.map, s.ground_height_m);
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m.into();
        let mut ep = s.epochs[0].clone();
        assert!(ep.vehicles.len() >= 2);
        // Only the first vehicle sees its first satellite.
        let gone = ep.vehicles[0].meas[0].sat;
        for ve in &mut ep.vehicles[1..] {
            ve.meas.retain(|m| m.sat != gone);
        }
        let fixes: Vec<(String, Fix)> = ep
            .vehicles
            .iter()
            .map(|ve| (ve.id.clone(), fix(&ctx, &cfg, ve, None).unwrap()))
            .collect();
        assert!(fixes[0].1.geom.sats.iter().any(|x| x.sat == gone));
        assert!(fixes[0].1.geom.sats[0].sat == gone);
        assert!(fixes[1].1.geom.sats.iter().all(|x| x.sat != gone));
        // A window epoch in which the first vehicle's fix lost `gone` and a satellite no
        // current fix has appears.
        let mut old = fixes[0].1.clone();
        old.geom.sats[0].sat = SatId::gps(99);
        let window = vec![vec![old], fixes.iter().map(|(_, f)| f.clone()).collect()];
        let prior = BiasPrior::new(&fixes, &window);
        let mut want: Vec<SatId> = fixes
            .iter()
            .flat_map(|(_, f)| f.geom.sats.iter().map(|x| x.sat))
            .collect();
        want.sort_unstable();
        want.dedup();
        assert_eq!(prior.prns, want);
        assert!(prior.slot(SatId::gps(99)).is_none());
        let j = prior.slot(gone).unwrap();
        let g0 = &fixes[0].1.geom;
        let (_, gx, gy) = g0.range_and_grad(0, &g0.p0);
        assert_eq!(prior.gbar[j], [gx, gy]);
        assert_eq!(prior.rbar[j], fixes[0].1.residuals_m[0]);
        assert!(prior.rbar.iter().all(|v| v.is_finite()));
    }
}
