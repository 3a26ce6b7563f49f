//! The paper's Rao-Blackwellized particle filter (Shen, Zhao, Sun), with the slips of its text
//! fixed, and coopnav's additions kept out of the paper's steps.
//!
//! Each particle carries the common bias C^j of every satellite in view and one EKF per vehicle
//! conditioned on those biases (the factorisation of eq. 1; [`crate::estimate::ekf`]). Equation
//! numbers count the display equations of `shared/paper/shen-zhao-sun-rbpf-cmm.tex` (its
//! pseudo-code refers to them with other numbers). [`Rbpf::step`] is the paper's pseudo-code,
//! one stage per file:
//!
//! 1. [`predict`]: the common biases' random walk (eq. 2) and each vehicle's motion model
//!    (eq. 4-5), one or two motion modes;
//! 2. [`update`]: the chi-square gate of each prior innovation (eq. 8-10);
//! 3. [`update`]: the particle weight from the pseudo-ranges (eq. 11; the paper's form or the
//!    exact joint predictive likelihood) and the EKF update with the accepted ones
//!    (eq. 12-14);
//! 4. [`map_weight`]: the map weight (eq. 17; exact, centre-line or the paper's Monte Carlo
//!    eq. 18), then log-sum-exp normalisation;
//! 5. [`resample`]: systematic resampling (every epoch or on an ESS trigger) and coopnav's
//!    optional roughening of the common offset.
//!
//! The paper predicts every vehicle before its loop over vehicles; here each vehicle is
//! predicted at the top of that loop, which is the same filter (the vehicles' EKFs are
//! independent given the particle).
//!
//! Outside the paper's steps: [`init`] seeds a particle set (the paper from the truth,
//! `rbpf_paper`; coopnav from the map, `rbpf`), and [`lock`] (coopnav) judges after the weights
//! whether the group or one vehicle lost lock and re-seeds it. Vehicles join (initialised per
//! particle from their fix corrected by that particle's biases) and leave (forgotten after a
//! while); a rising satellite's bias is seeded per particle from the group's residuals; a set
//! one is dropped. [`group`] runs one filter per local group of vehicles.
//!
//! Every model (motion, weight form, map weight, roughening, seeding) is chosen once in
//! [`Rbpf::new`]; the per-particle code calls the chosen model.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
pub mod group;
mod init;
mod lock;
mod map_weight;
mod predict;
mod resample;
mod update;

pub use update::Gate;

use super::config::{EstimatorConfig, ValidConfig};
use super::ekf::{self, Ekf};
use super::geom::{VehicleGeometry, VelocityFix};
use super::resample::{effective_sample_size, normalise_log_weights, stream, Stream};
use super::single::{self, estimate_from_ekf, finite_estimate, mask_rad, FORGET_AFTER_S};
use super::{CommonBiasEstimate, Context, Diagnostics, EstimateError, Estimator, GroupEpoch, Sink};
use crate::frames::GpsTime;
use crate::gnss::{SatId, System};
use rayon::prelude::*;
use std::collections::{BTreeMap, VecDeque};

/// A satellite unseen for this long is dropped from the particles (s).
const DROP_SAT_AFTER_S: f64 = 30.0;
/// Most pseudo-ranges of one vehicle used per epoch.
const MAX_SATS: usize = 32;
/// The bit of [`ParticleOut::accepted`] that says the gate ran (above the [`MAX_SATS`]
/// satellites' bits).
const GATED_BIT: u32 = 63;

/// One vehicle's EKF in one particle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct VehFilter {
    ekf: Ekf,
    /// Motion mode (with two modes): false cruise, true manoeuvre.
    manoeuvre: bool,
}

impl VehFilter {
    /// A vehicle's filter as it joins: the manoeuvre mode (the one mode of the paper).
    fn new(ekf: Ekf) -> VehFilter {
        VehFilter {
            ekf,
            manoeuvre: true,
        }
    }
}

/// One particle: the common biases (per satellite slot) and the vehicles' EKFs (per vehicle
/// slot; `None` where the vehicle joined after the particle lost it).
#[derive(Debug, Clone, PartialEq)]
struct Particle {
    bias: Vec<f64>,
    veh: Vec<Option<VehFilter>>,
}

#[derive(Debug, Clone)]
struct SatSlot {
    sat: SatId,
    last_seen: GpsTime,
}

#[derive(Debug, Clone)]
struct VehSlot {
    id: String,
    last: GpsTime,
    /// Lock window: time, weighted rejected share, weighted log on-lane probability.
    lock: VecDeque<(GpsTime, f64, f64)>,
}

/// One vehicle's work at this epoch, shared by all particles.
struct VehWork {
    slot: usize,
    geom: VehicleGeometry,
    sat_slot: Vec<usize>,
    dt_s: f64,
    fresh: bool,
    /// Near a turning junction-internal lane (`motion.turn_sigma_ay2_m2s4` applies).
    turn: bool,
    /// Pseudo-range variance per satellite of `geom` (m^2).
    r_m2: Vec<f64>,
    /// The vehicle's Doppler velocity fix at this epoch, where the configuration uses one.
    velocity: Option<VelocityFix>,
    /// Whether `geom` has a Galileo satellite (its filters then need an inter-system bias).
    galileo: bool,
}

/// What one particle reports back from its update.
struct ParticleOut {
    dlogw: f64,
    rejected: Vec<u32>,
    /// Per vehicle of the work, with diagnostics asked for (else empty): bit k set where the
    /// gate accepted the vehicle's k-th pseudo-range, bit [`GATED_BIT`] where the gate ran.
    accepted: Vec<u64>,
    /// Per vehicle, the log of this epoch's map fit (the loss-of-lock test's number).
    log_map: Vec<f64>,
}

/// The epoch's normalised weights and what the estimates report with them.
struct Weighted {
    w: Vec<f64>,
    /// Per vehicle of the work: particle-weighted number of rejected pseudo-ranges.
    rejected: Vec<f64>,
    /// Per vehicle of the work: (re-)initialised at this epoch.
    reseeded: Vec<bool>,
    /// Per vehicle of the work, with diagnostics asked for: per satellite of its geometry,
    /// the weight share of the particles whose gate accepted it (`None` where no gate ran).
    accepted: Vec<Option<Vec<f64>>>,
}

/// The models chosen when the filter is built.
struct Models {
    gate: Gate,
    bias: predict::BiasWalk,
    motion: Box<dyn predict::Motion>,
    weight: Box<dyn update::WeightForm>,
    map: Box<dyn map_weight::MapWeight>,
    resample: resample::Resampler,
    seeding: init::Seeding,
}

/// The RBPF estimator (`rbpf` and `rbpf_paper`).
pub struct Rbpf {
    ctx: Context,
    cfg: EstimatorConfig,
    method: &'static str,
    models: Models,
    /// Per lane segment of the context: part of a turning junction-internal lane.
    turn_segs: Vec<bool>,
    sats: Vec<SatSlot>,
    vehs: Vec<VehSlot>,
    parts: Vec<Particle>,
    spare: Vec<Particle>,
    logw: Vec<f64>,
    epoch_index: u64,
    last_time: Option<GpsTime>,
    reseeds: u64,
    lock_reseeds: u64,
    rejoins: u64,
    /// The group's recent epochs (the map initialisation's window), oldest first.
    history: VecDeque<GroupEpoch>,
    /// Per epoch since the last (re-)seed: time, weighted rejected share, weighted mean log
    /// on-lane probability per vehicle.
    lock: VecDeque<(GpsTime, f64, f64)>,
    /// This epoch's vehicles whose filter was (re-)initialised from a fix with satellites
    /// excluded: vehicle id -> the excluded PRNs (`diag.excluded_prns`).
    fix_exclusions: BTreeMap<String, Vec<SatId>>,
}

impl Rbpf {
    /// A new filter. `truth` (PRN -> true common bias, m) is required when the configuration
    /// seeds from the truth (`rbpf_paper`).
    pub fn new(
        ctx: Context,
        cfg: ValidConfig,
        truth: Option<BTreeMap<SatId, f64>>,
        method: &'static str,
    ) -> Result<Rbpf, EstimateError> {
        let cfg = cfg.into_inner();
        let models = Models {
            gate: Gate::new(cfg.rbpf.alpha1, cfg.rbpf.alpha2, cfg.rbpf.alpha3),
            bias: predict::BiasWalk::new(&cfg),
            motion: predict::motion_model(&cfg),
            weight: update::weight_form(cfg.rbpf.weight),
            map: map_weight::map_weight(&cfg.map),
            resample: resample::Resampler::new(&cfg.rbpf),
            seeding: init::Seeding::new(&cfg, truth, method)?,
        };
        let turn_segs = predict::turning_segments(ctx.lanes.as_ref(), cfg.motion.turn_min_deg);
        Ok(Rbpf {
            turn_segs,
            ctx,
            cfg,
            method,
            models,
            sats: Vec::new(),
            vehs: Vec::new(),
            parts: Vec::new(),
            spare: Vec::new(),
            logw: Vec::new(),
            epoch_index: 0,
            last_time: None,
            reseeds: 0,
            lock_reseeds: 0,
            rejoins: 0,
            history: VecDeque::new(),
            lock: VecDeque::new(),
            fix_exclusions: BTreeMap::new(),
        })
    }

    /// How many times the particle set was re-seeded (every weight vanished, or loss of lock).
    pub fn reseeds(&self) -> u64 {
        self.reseeds
    }

    /// How many of [`Rbpf::reseeds`] were for loss of lock.
    pub fn lock_reseeds(&self) -> u64 {
        self.lock_reseeds
    }

    /// How many times one vehicle lost lock and was re-initialised in every particle from its
    /// fix (its estimate says `reseeded` at that epoch).
    pub fn rejoins(&self) -> u64 {
        self.rejoins
    }

    /// From now on the filter seeds from the map only (its truth, if any, is not read again).
    pub(super) fn spend_truth(&mut self) {
        self.models.seeding.spend_truth();
    }

    /// Notes the satellites the fix that (re-)initialises vehicle `id` at this epoch excluded.
    fn note_fix(&mut self, id: &str, f: &super::geom::Fix) {
        if f.excluded_prns.is_empty() {
            self.fix_exclusions.remove(id);
        } else {
            self.fix_exclusions
                .insert(id.to_string(), f.excluded_prns.clone());
        }
    }

    fn sat_slot(&self, sat: SatId) -> Option<usize> {
        self.sats.iter().position(|s| s.sat == sat)
    }

    fn veh_slot(&self, id: &str) -> Option<usize> {
        self.vehs.iter().position(|v| v.id == id)
    }

    /// Refuses an epoch not after the previous one and keeps the initialisation window.
    fn begin(&mut self, epoch: &GroupEpoch) -> Result<(), EstimateError> {
        if let Some(prev) = self.last_time {
            if epoch.time.diff_s(&prev) <= 0.0 {
                return Err(EstimateError::TimeOrder {
                    time: epoch.time,
                    previous: prev,
                });
            }
        }
        self.fix_exclusions.clear();
        self.history.push_back(epoch.clone());
        while self
            .history
            .front()
            .is_some_and(|e| epoch.time.diff_s(&e.time) > self.cfg.rbpf.init_window_s + 1e-9)
        {
            self.history.pop_front();
        }
        Ok(())
    }

    /// The vehicles' work of this epoch: vehicles seen for the first time join, rising
    /// satellites are seeded, and every satellite in view is marked seen. `seeded`: the set
    /// was (re-)initialised at this epoch, so every vehicle is fresh.
    fn prepare(&mut self, epoch: &GroupEpoch, seeded: bool) -> Vec<VehWork> {
        let fresh = if seeded {
            (0..self.vehs.len()).collect()
        } else {
            self.join_vehicles(epoch)
        };
        let work = self.make_work(epoch, &fresh);
        self.seed_new_sats(epoch, &work);
        let mut work = self.assign_sat_slots(work);
        for w in work.iter_mut() {
            for s in &w.geom.sats {
                if let Some(j) = self.sat_slot(s.sat) {
                    self.sats[j].last_seen = epoch.time;
                }
            }
        }
        work
    }

    /// Fills each vehicle's satellite slots (every satellite of the work has one).
    fn assign_sat_slots(&self, mut work: Vec<VehWork>) -> Vec<VehWork> {
        for w in work.iter_mut() {
            w.sat_slot = w
                .geom
                .sats
                .iter()
                .map(|s| self.sat_slot(s.sat).expect("seeded"))
                .collect();
        }
        work
    }

    /// Steps 1-4 of the paper for every particle (in parallel; each particle has its own
    /// random stream), then the log-sum-exp normalisation. `None`: every weight vanished.
    fn update_particles(
        &mut self,
        work: &[VehWork],
        diagnostics: bool,
    ) -> (Vec<ParticleOut>, Option<Vec<f64>>) {
        let (seed, ei) = (self.cfg.seed, self.epoch_index);
        let epoch = update::EpochModels {
            diagnostics,
            ctx: &self.ctx,
            cfg: &self.cfg,
            gate: &self.models.gate,
            motion: self.models.motion.as_ref(),
            weight: self.models.weight.as_ref(),
            map: self.models.map.as_ref(),
            draws: self.models.map.draws(seed, ei, work),
            work,
        };
        let outs: Vec<ParticleOut> = self
            .parts
            .par_iter_mut()
            .enumerate()
            .with_min_len(8)
            .map_init(Vec::new, |scratch, (k, p)| {
                let mut rng = stream(seed, ei, k as u64, Stream::Particle);
                epoch.update_particle(p, &mut rng, scratch)
            })
            .collect();
        for (lw, o) in self.logw.iter_mut().zip(&outs) {
            *lw += o.dlogw;
        }
        let w = normalise_log_weights(&mut self.logw);
        (outs, w)
    }

    /// Pushes each vehicle's estimate (the particle mixture's mean and covariance) and each
    /// satellite's common-bias estimate. A particle of weight 0 is left out rather than
    /// multiplied by 0: its state may be NaN (a vanished particle), and 0 x NaN would blank
    /// the estimate.
    fn emit(&self, epoch: &GroupEpoch, wt: &Weighted, work: &[VehWork], sink: &mut dyn Sink) {
        let w = &wt.w;
        let ess = effective_sample_size(w);
        // The particles that carry weight.
        let live = || self.parts.iter().zip(w).filter(|(_, pw)| **pw > 0.0);
        // With diagnostics: the mixture's common bias of each satellite slot, for residuals.
        let bias_of: Option<Vec<f64>> = sink.wants_diagnostics().then(|| {
            (0..self.sats.len())
                .map(|j| live().map(|(p, &pw)| p.bias[j] * pw).sum())
                .collect()
        });
        for (wi, wk) in work.iter().enumerate() {
            let mut m = ekf::State::zeros();
            let mut tot = 0.0;
            let mut isb_m = 0.0;
            for (p, &pw) in live() {
                if let Some(vf) = &p.veh[wk.slot] {
                    m += vf.ekf.x * pw;
                    tot += pw;
                    if wk.galileo {
                        isb_m += vf.ekf.isb_m() * pw;
                    }
                }
            }
            if tot <= 0.0 {
                continue;
            }
            m /= tot;
            isb_m /= tot;
            // Of the mixture's covariance only the position block is reported.
            let mut c = ekf::Cov::zeros();
            for (p, &pw) in live() {
                if let Some(vf) = &p.veh[wk.slot] {
                    let d = vf.ekf.x - m;
                    let f = pw / tot;
                    for i in [ekf::IX, ekf::IY] {
                        for j in [ekf::IX, ekf::IY] {
                            c[(i, j)] += (vf.ekf.p[(i, j)] + d[i] * d[j]) * f;
                        }
                    }
                }
            }
            let mix = Ekf::new(m, c);
            let est = estimate_from_ekf(
                &self.ctx,
                &self.cfg,
                &self.vehs[wk.slot].id,
                epoch.time,
                &mix,
                wk.geom.z_m,
                Diagnostics {
                    used_sats: wk.geom.sats.len() as u32,
                    rejected_sats: wt.rejected[wi],
                    effective_sample_size: Some(ess),
                    reseeded: wt.reseeded[wi],
                    uses_truth: self.models.seeding.uses_truth(),
                    excluded_prns: self
                        .fix_exclusions
                        .get(&self.vehs[wk.slot].id)
                        .cloned()
                        .unwrap_or_default(),
                },
            );
            if finite_estimate(&est) {
                sink.vehicle(&est);
                if let Some(bias) = &bias_of {
                    self.push_diagnostics(epoch, wt, wi, wk, &est, (bias, isb_m), sink);
                }
            }
        }
        for (j, s) in self.sats.iter().enumerate() {
            if s.last_seen != epoch.time {
                continue;
            }
            let m: f64 = live().map(|(p, &pw)| p.bias[j] * pw).sum();
            let v: f64 = live().map(|(p, &pw)| (p.bias[j] - m).powi(2) * pw).sum();
            if m.is_finite() && v.is_finite() {
                sink.common_bias(&CommonBiasEstimate {
                    time: epoch.time,
                    sat: s.sat,
                    bias_m: m,
                    sigma_m: v.sqrt(),
                });
            }
        }
    }

    /// Pushes the diagnostics of the estimate `est` of work vehicle `wi` (common biases
    /// `bias` per satellite slot): a satellite is used by the weight share of the particles
    /// whose gate accepted it; where no gate ran (the vehicle was (re-)initialised from its
    /// fix at this epoch) by all of them, except the satellites that fix excluded.
    #[allow(clippy::too_many_arguments)]
    fn push_diagnostics(
        &self,
        epoch: &GroupEpoch,
        wt: &Weighted,
        wi: usize,
        wk: &VehWork,
        est: &super::VehicleEstimate,
        (bias, isb_m): (&[f64], f64),
        sink: &mut dyn Sink,
    ) {
        let Some(ve) = epoch.vehicles.iter().find(|v| v.id == est.vehicle) else {
            return;
        };
        let gated = wt.accepted.get(wi).and_then(Option::as_ref);
        let gated = gated.filter(|_| !wt.reseeded[wi]);
        let excluded = &est.diag.excluded_prns;
        let index = |sat: SatId| wk.geom.sats.iter().position(|s| s.sat == sat);
        let share = |prn: SatId| match (index(prn), gated) {
            (Some(k), _) if k >= MAX_SATS => 0.0,
            (Some(k), Some(sh)) => sh[k],
            (Some(_), None) => f64::from(u8::from(!excluded.contains(&prn))),
            (None, _) => 0.0,
        };
        // A Galileo satellite's residual is also net of the vehicle's inter-system bias.
        let common = |sat: SatId| {
            let isb = if sat.system == System::Galileo {
                isb_m
            } else {
                0.0
            };
            (self.sat_slot(sat))
                .and_then(|j| bias.get(j).copied())
                .unwrap_or(0.0)
                + isb
        };
        sink.diagnostics(super::diagnostics::diagnose(
            &self.ctx.proj,
            ve,
            est,
            mask_rad(&self.cfg),
            &common,
            &share,
        ));
    }

    /// Forgets satellites and vehicles unseen for a while.
    fn drop_stale(&mut self, now: GpsTime) {
        let mut j = 0;
        while j < self.sats.len() {
            if now.diff_s(&self.sats[j].last_seen) > DROP_SAT_AFTER_S {
                self.sats.swap_remove(j);
                for p in &mut self.parts {
                    p.bias.swap_remove(j);
                }
            } else {
                j += 1;
            }
        }
        let mut i = 0;
        while i < self.vehs.len() {
            if now.diff_s(&self.vehs[i].last) > FORGET_AFTER_S {
                self.vehs.swap_remove(i);
                for p in &mut self.parts {
                    p.veh.swap_remove(i);
                }
            } else {
                i += 1;
            }
        }
    }

    /// Ends an epoch the filter could not process (no vehicle had a fix to seed from).
    fn skip(&mut self) {
        self.epoch_index += 1;
    }

    /// Ends a processed epoch: the vehicles of the work were seen, stale slots are forgotten.
    fn finish(&mut self, epoch: &GroupEpoch, work: &[VehWork]) {
        for wk in work {
            self.vehs[wk.slot].last = epoch.time;
        }
        self.drop_stale(epoch.time);
        self.last_time = Some(epoch.time);
        self.epoch_index += 1;
    }

    /// One vehicle's work per vehicle of the epoch that has a slot and satellites: the
    /// geometry at the particles' mean predicted position and the pseudo-range variances.
    fn make_work(&self, epoch: &GroupEpoch, fresh: &[usize]) -> Vec<VehWork> {
        let mut work = Vec::new();
        for ve in &epoch.vehicles {
            let Some(slot) = self.veh_slot(&ve.id) else {
                continue;
            };
            let is_fresh = fresh.contains(&slot);
            let dt = epoch.time.diff_s(&self.vehs[slot].last);
            // Reference point: the particles' mean predicted position.
            let mut xy = [0.0; 2];
            let mut c = 0usize;
            for p in &self.parts {
                if let Some(vf) = &p.veh[slot] {
                    let dtp = if is_fresh { 0.0 } else { dt };
                    xy[0] += vf.ekf.x[ekf::IX] + dtp * vf.ekf.x[ekf::IVX];
                    xy[1] += vf.ekf.x[ekf::IY] + dtp * vf.ekf.x[ekf::IVY];
                    c += 1;
                }
            }
            if c == 0 {
                continue;
            }
            xy = [xy[0] / c as f64, xy[1] / c as f64];
            let geom = VehicleGeometry::new(
                &self.ctx.proj,
                xy,
                self.ctx.height_at(xy),
                ve,
                mask_rad(&self.cfg),
            );
            if geom.sats.is_empty() {
                continue;
            }
            work.push(VehWork {
                slot,
                galileo: geom.sats.iter().any(|s| s.isb_column() != 0.0),
                sat_slot: Vec::new(),
                dt_s: dt,
                fresh: is_fresh,
                turn: self.near_turn(xy),
                velocity: single::doppler_fix(&self.cfg, &geom),
                r_m2: geom
                    .sats
                    .iter()
                    .map(|s| {
                        update::pseudorange_variance_m2(
                            &self.cfg,
                            super::input::elevation_rad(&geom.p0, &s.sat_m),
                        )
                    })
                    .collect(),
                geom,
            });
        }
        work
    }
}

impl Estimator for Rbpf {
    /// One epoch: the paper's steps 1-5 in order, with the seeding before them and coopnav's
    /// loss-of-lock judgement between the weights and the estimate.
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        self.begin(epoch)?;
        // A filter without particles is seeded from this epoch (init.rs).
        let seeded = self.parts.is_empty();
        if seeded && !self.seed(epoch) {
            self.skip();
            return Ok(());
        }
        // 1. Predict the common biases C_t (eq. 2); a set seeded now is already at t.
        if !seeded {
            self.predict_biases(epoch.time);
        }
        let work = self.prepare(epoch, seeded);
        // 1-4 per particle and vehicle: predict X_t (eq. 4-5), gate (eq. 10), weigh and update
        // (eq. 11-14), map weight (eq. 17); then normalise.
        let (outs, w) = self.update_particles(&work, sink.wants_diagnostics());
        // coopnav: loss of lock (lock.rs) re-seeds the group or re-initialises lost vehicles.
        let Some((weighted, work)) = self.keep_lock(epoch, w, &outs, work) else {
            self.skip();
            return Ok(());
        };
        self.emit(epoch, &weighted, &work, sink);
        // 5. Resample (and roughen).
        self.resample(&weighted.w, &work);
        self.finish(epoch, &work);
        Ok(())
    }

    fn method(&self) -> &'static str {
        self.method
    }
}

#[cfg(test)]
mod tests;
