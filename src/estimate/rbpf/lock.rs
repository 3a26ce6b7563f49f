//! Loss of lock and re-seeding (coopnav; `rbpf.lock_window_s`, no truth read), judged after the
//! paper's weights and before the estimate.
//!
//! A one-epoch initialisation can hold wrong biases, and a vehicle whose prediction drifted
//! away has every pseudo-range rejected by the gate and never comes back. Over a sliding window
//! the filter keeps, for the group and for each vehicle, the particle-weighted share of
//! rejected pseudo-ranges and the weighted mean log on-lane probability (the map model's fit).
//! When the group's share exceeds `rbpf.lock_max_rejected`, or more than half of the vehicles
//! lost lock, the group is re-seeded ([`super::init`], with a full window by then); a vehicle
//! alone whose share exceeds that bound or whose on-lane probability stays below
//! `rbpf.lock_min_lane_probability` is re-initialised in every particle from its fix corrected
//! by that particle's biases. A particle set whose weights all vanish is re-seeded too. Either
//! shows as `diag.reseeded`.
use super::super::single::fix;
use super::super::GroupEpoch;
use super::{ParticleOut, Rbpf, VehWork, Weighted, MAX_SATS};
use crate::frames::GpsTime;
use std::collections::VecDeque;

/// The verdict of the lock windows.
#[derive(Debug, Clone, PartialEq)]
enum Lock {
    Held,
    GroupLost,
    /// Work indices of the vehicles that lost lock.
    VehiclesLost(Vec<usize>),
}

/// One epoch's lock numbers of the set: its weights, the particles' outputs and the weighted
/// rejections per vehicle.
struct LockInput<'a> {
    w: &'a [f64],
    outs: &'a [ParticleOut],
    work: &'a [VehWork],
    rejected: &'a [f64],
}

/// Pushes one epoch's (rejected share, log on-lane probability) into a lock window and, once
/// the window spans `win_s`, returns its means.
fn push_window(
    q: &mut VecDeque<(GpsTime, f64, f64)>,
    time: GpsTime,
    (share, log_map): (f64, f64),
    win_s: f64,
) -> Option<(f64, f64)> {
    q.push_back((time, share, log_map));
    if time.diff_s(&q.front().expect("pushed").0) < win_s - 1e-9 {
        return None;
    }
    while q.front().is_some_and(|e| time.diff_s(&e.0) > win_s + 1e-9) {
        q.pop_front();
    }
    let k = q.len() as f64;
    Some((
        q.iter().map(|e| e.1).sum::<f64>() / k,
        q.iter().map(|e| e.2).sum::<f64>() / k,
    ))
}

/// Per vehicle of the work: the particle-weighted number of rejected pseudo-ranges.
fn weighted_rejections(w: &[f64], outs: &[ParticleOut], nw: usize) -> Vec<f64> {
    let mut rej = vec![0.0; nw];
    for (o, &pw) in outs.iter().zip(w) {
        for (i, &r) in o.rejected.iter().enumerate() {
            rej[i] += pw * r as f64;
        }
    }
    rej
}

impl Rbpf {
    /// The lock stage: with weights, the lock windows are judged and a lost group is re-seeded
    /// or lost vehicles re-initialised; without (every weight vanished) the group is re-seeded.
    /// Returns the weights and the work to estimate from, or `None` when a re-seed found no fix.
    pub(super) fn keep_lock(
        &mut self,
        epoch: &GroupEpoch,
        w: Option<Vec<f64>>,
        outs: &[ParticleOut],
        work: Vec<VehWork>,
    ) -> Option<(Weighted, Vec<VehWork>)> {
        let nw = work.len();
        if let Some(w) = w {
            let rejected = weighted_rejections(&w, outs, nw);
            let input = LockInput {
                w: &w,
                outs,
                work: &work,
                rejected: &rejected,
            };
            let mut reseeded = vec![false; nw];
            match self.judge_lock(epoch.time, &input) {
                Lock::Held => {}
                Lock::GroupLost => {
                    self.lock_reseeds += 1;
                    return self.reseed(epoch);
                }
                Lock::VehiclesLost(lost) => {
                    self.rejoin_vehicles(epoch, &work, &lost);
                    self.rejoins += lost.len() as u64;
                    for wi in lost {
                        reseeded[wi] = true;
                    }
                }
            }
            let weighted = Weighted {
                accepted: super::update::accepted_shares(&w, outs, &work),
                w,
                rejected,
                reseeded,
            };
            return Some((weighted, work));
        }
        self.reseed(epoch)
    }

    /// Re-seeds the group from this epoch (and its window) and says so in every estimate.
    fn reseed(&mut self, epoch: &GroupEpoch) -> Option<(Weighted, Vec<VehWork>)> {
        self.reseeds += 1;
        if !self.seed(epoch) {
            return None;
        }
        let fresh: Vec<usize> = (0..self.vehs.len()).collect();
        let work = self.assign_sat_slots(self.make_work(epoch, &fresh));
        let n = self.parts.len();
        let weighted = Weighted {
            w: vec![1.0 / n as f64; n],
            rejected: vec![0.0; work.len()],
            reseeded: vec![true; work.len()],
            accepted: vec![None; work.len()],
        };
        Some((weighted, work))
    }

    /// Records this epoch's lock statistics (group and per vehicle) and judges the windows:
    /// the group has lost lock when the particle set holds biases the pseudo-ranges or the map
    /// keep contradicting; a vehicle has when its own EKFs do (e.g. a gate that keeps
    /// rejecting every pseudo-range of a vehicle whose prediction drifted away).
    fn judge_lock(&mut self, time: GpsTime, input: &LockInput) -> Lock {
        let win = self.cfg.rbpf.lock_window_s;
        if win <= 0.0 {
            return Lock::Held;
        }
        let (max_rej, min_map) = (
            self.cfg.rbpf.lock_max_rejected,
            self.cfg.rbpf.lock_min_lane_probability.ln(),
        );
        let (mut n_pr, mut n_rej, mut n_v, mut map_sum) = (0usize, 0.0, 0usize, 0.0);
        let mut lost_vehicles = Vec::new();
        for (wi, wk) in input.work.iter().enumerate() {
            if wk.fresh {
                continue;
            }
            let n = wk.geom.sats.len().min(MAX_SATS);
            let lm: f64 = input
                .outs
                .iter()
                .zip(input.w)
                .filter(|(_, pw)| **pw > 0.0)
                .map(|(o, &pw)| pw * o.log_map[wi])
                .sum();
            n_pr += n;
            n_rej += input.rejected[wi];
            n_v += 1;
            map_sum += lm;
            let share = input.rejected[wi] / n.max(1) as f64;
            let slot = &mut self.vehs[wk.slot];
            if let Some((s, m)) = push_window(&mut slot.lock, time, (share, lm), win) {
                if s > max_rej || m < min_map {
                    lost_vehicles.push(wi);
                }
            }
        }
        if n_pr == 0 {
            return Lock::Held;
        }
        let share = n_rej / n_pr as f64;
        let group = push_window(&mut self.lock, time, (share, map_sum / n_v as f64), win);
        // The common biases are wrong when the group's pseudo-ranges keep being rejected, or
        // when most vehicles lost lock at once; one vehicle alone is re-initialised.
        if group.is_some_and(|(s, _)| s > max_rej) || 2 * lost_vehicles.len() > n_v {
            Lock::GroupLost
        } else if !lost_vehicles.is_empty() {
            Lock::VehiclesLost(lost_vehicles)
        } else {
            Lock::Held
        }
    }

    /// Re-initialises the vehicles of `work` indices `lost` in every particle from their
    /// current fix corrected by that particle's biases (as a joining vehicle).
    fn rejoin_vehicles(&mut self, epoch: &GroupEpoch, work: &[VehWork], lost: &[usize]) {
        for &wi in lost {
            let slot = work[wi].slot;
            let Some(ve) = epoch.vehicles.iter().find(|v| v.id == self.vehs[slot].id) else {
                continue;
            };
            let Ok(f) = fix(&self.ctx, &self.cfg, ve, None) else {
                continue;
            };
            self.note_fix(&ve.id, &f);
            self.place_vehicle(&f, Some(slot));
            self.vehs[slot].lock.clear();
        }
    }
}
