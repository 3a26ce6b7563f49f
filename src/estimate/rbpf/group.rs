//! Local cooperative groups: one independent [`Rbpf`] per group of nearby vehicles, so that the
//! particle filter scales from the paper's four cars to a city grid with tens in view.
//!
//! One particle set over every vehicle in view degenerates: with 40 vehicles the product of
//! 40 map and pseudo-range likelihoods leaves one particle with all the weight. The paper's
//! groups are four vehicles; [`Grouped`] keeps every group that small and runs the groups'
//! filters in parallel.
//!
//! # How groups form
//! - A vehicle joins a group the first time it has a single-receiver fix. Newcomers of one
//!   epoch are placed in order of their ids: a newcomer joins the group with room (fewer than
//!   `groups.max_vehicles` members) that has a member nearest to its fix, if that member is
//!   within `groups.radius_m`; ties go to the lower group number. Otherwise it starts a new
//!   group with the next group number (numbers are never reused). A member's position is its
//!   latest estimate (its joining fix before the first one).
//! - Membership is stable: a vehicle stays in its group while it is in the log, and leaves when
//!   it has not been seen for the time after which the particle filter forgets a vehicle
//!   (5 s); a vehicle seen again later is a newcomer. A group without members is dropped.
//!   Groups are never split or merged: that would throw away a group's particles.
//! - Lost vehicles: with `groups.lost_after_m > 0`, a member whose latest estimate is farther
//!   than that from its single-receiver fix of this epoch (a filter that lost the vehicle, e.g.
//!   at a turn) leaves its group and is placed again like a newcomer, never into the group it
//!   left (whose filter still holds the lost state until it forgets the vehicle).
//! - `groups.max_vehicles = 0` turns grouping off: one group of every vehicle, exactly the
//!   ungrouped filter.
//!
//! # Seeds and determinism
//! Group number 0 uses the configuration's seed itself (so one group reproduces the ungrouped
//! filter bit for bit); group g > 0 uses a seed drawn from a stream keyed by the configuration
//! seed and g. Each group's filter sees the epoch restricted to its members (in the epoch's
//! order) and only at epochs where one of them observed. Groups run in parallel with rayon and
//! their outputs are emitted in group-number order, so the output is identical for any number
//! of threads; all bookkeeping is in ordered maps.
//!
//! # Common biases
//! A satellite is usually estimated by several groups. The groups' filters use disjoint
//! vehicles, so their estimates are treated as independent measurements of the one common
//! bias and combined by inverse variance: bias = sum(b_g / s_g^2) / sum(1 / s_g^2), sigma =
//! sum(1 / s_g^2)^-1/2 (each s_g^2 floored at [`MIN_BIAS_VAR_M2`]). One estimate per PRN
//! and epoch is reported, in PRN order; when a single group reports at an epoch its
//! estimates pass through unchanged. The combined sigma is optimistic where groups share a
//! multipath-free error, and it is not used by any filter.
use super::Rbpf;
use crate::estimate::config::ValidConfig;
use crate::estimate::resample::{stream, Stream};
use crate::estimate::single::{fix, fix_surely_within, FORGET_AFTER_S};
use crate::estimate::{
    CommonBiasEstimate, Context, EpochDiagnostics, EstimateError, Estimator, GroupEpoch, Sink,
    VehicleEstimate,
};
use crate::frames::{GpsTime, NetProjection};
use crate::gnss::SatId;
use crate::map::prob::SegmentSource;
use crate::map::LaneSegment;
use rand::RngExt;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::sync::Arc;

/// Floor of a group's common-bias variance in the inverse-variance combination (m^2): a
/// collapsed particle set (spread 0) must not take all the weight.
pub const MIN_BIAS_VAR_M2: f64 = 1e-6;

/// The lanes shared by every group's context.
struct SharedLanes(Arc<dyn SegmentSource + Send + Sync>);

impl SegmentSource for SharedLanes {
    fn segments(&self) -> &[LaneSegment] {
        self.0.segments()
    }
    fn segments_near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<u32>) {
        self.0.segments_near(p, radius_m, out)
    }
    fn lane_id(&self, lane: usize) -> &str {
        self.0.lane_id(lane)
    }
    fn height_at(&self, p: [f64; 2], default_m: f64) -> f64 {
        self.0.height_at(p, default_m)
    }
}

/// One member of a group.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Member {
    /// Latest position (net m): the latest estimate, or the joining fix.
    xy: [f64; 2],
    /// When the vehicle was last in an epoch.
    last_seen: GpsTime,
}

/// What one group pushed at one epoch.
#[derive(Default)]
struct Collected {
    vehicles: Vec<VehicleEstimate>,
    biases: Vec<CommonBiasEstimate>,
    /// Whether the group's filter is asked for diagnostics (the caller's sink wants them).
    wants_diagnostics: bool,
    diagnostics: Vec<EpochDiagnostics>,
}

impl Sink for Collected {
    fn vehicle(&mut self, estimate: &VehicleEstimate) {
        self.vehicles.push(estimate.clone());
    }
    fn common_bias(&mut self, estimate: &CommonBiasEstimate) {
        self.biases.push(*estimate);
    }
    fn wants_diagnostics(&self) -> bool {
        self.wants_diagnostics
    }
    fn diagnostics(&mut self, diagnostics: EpochDiagnostics) {
        self.diagnostics.push(diagnostics);
    }
}

/// Pure group bookkeeping (no filters): which vehicle is in which group.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Grouping {
    cap: usize,
    radius_m: f64,
    groups: BTreeMap<u64, BTreeMap<String, Member>>,
    member_of: BTreeMap<String, u64>,
    barred: BTreeMap<String, u64>,
    next: u64,
}

impl Grouping {
    /// Empty bookkeeping for groups of at most `cap` vehicles (`usize::MAX`: unlimited, and
    /// the radius is ignored) and the joining radius `radius_m` (m).
    pub fn new(cap: usize, radius_m: f64) -> Grouping {
        Grouping {
            cap: cap.max(1),
            radius_m,
            ..Default::default()
        }
    }

    /// The group number of `vehicle`, if it is in one.
    pub fn group_of(&self, vehicle: &str) -> Option<u64> {
        self.member_of.get(vehicle).copied()
    }

    /// Every group: number -> member ids (sorted).
    pub fn groups(&self) -> BTreeMap<u64, Vec<String>> {
        self.groups
            .iter()
            .map(|(g, m)| (*g, m.keys().cloned().collect()))
            .collect()
    }

    /// Marks a member as seen at `time`.
    pub fn seen(&mut self, vehicle: &str, time: GpsTime) {
        if let Some(g) = self.member_of.get(vehicle) {
            if let Some(m) = self.groups.get_mut(g).and_then(|g| g.get_mut(vehicle)) {
                m.last_seen = time;
            }
        }
    }

    /// Moves a member's position to `xy` (net m).
    pub fn moved(&mut self, vehicle: &str, xy: [f64; 2]) {
        if let Some(g) = self.member_of.get(vehicle) {
            if let Some(m) = self.groups.get_mut(g).and_then(|g| g.get_mut(vehicle)) {
                m.xy = xy;
            }
        }
    }

    /// Places newcomers with their fixes (net m), in order of their ids; returns the group
    /// numbers created. A vehicle already in a group is ignored.
    pub fn place(&mut self, newcomers: &BTreeMap<String, [f64; 2]>, time: GpsTime) -> Vec<u64> {
        let mut created = Vec::new();
        for (id, &xy) in newcomers {
            if self.member_of.contains_key(id) {
                continue;
            }
            let unlimited = self.cap == usize::MAX;
            let barred = self.barred.remove(id);
            let mut best: Option<(f64, u64)> = None;
            for (&g, members) in &self.groups {
                if members.len() >= self.cap || barred == Some(g) {
                    continue;
                }
                let d = members
                    .values()
                    .map(|m| (m.xy[0] - xy[0]).hypot(m.xy[1] - xy[1]))
                    .fold(f64::INFINITY, f64::min);
                if (unlimited || d <= self.radius_m) && best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, g));
                }
            }
            let g = match best {
                Some((_, g)) => g,
                None => {
                    let g = self.next;
                    self.next += 1;
                    self.groups.insert(g, BTreeMap::new());
                    created.push(g);
                    g
                }
            };
            self.groups.get_mut(&g).expect("group exists").insert(
                id.clone(),
                Member {
                    xy,
                    last_seen: time,
                },
            );
            self.member_of.insert(id.clone(), g);
        }
        created
    }

    /// Takes `vehicle` out of its group, and bars it from that group at its next placement
    /// (its filter there still holds the vehicle's lost state). Returns the group number and
    /// whether the group became empty (and was dropped).
    pub fn evict(&mut self, vehicle: &str) -> Option<(u64, bool)> {
        let g = self.member_of.remove(vehicle)?;
        let members = self.groups.get_mut(&g)?;
        members.remove(vehicle);
        let empty = members.is_empty();
        if empty {
            self.groups.remove(&g);
        } else {
            self.barred.insert(vehicle.to_string(), g);
        }
        Some((g, empty))
    }

    /// The latest position of a member (net m).
    pub fn position(&self, vehicle: &str) -> Option<[f64; 2]> {
        let g = self.member_of.get(vehicle)?;
        self.groups.get(g)?.get(vehicle).map(|m| m.xy)
    }

    /// Removes members unseen for more than `forget_after_s` at `now`; returns the group
    /// numbers that became empty (and were dropped).
    pub fn expire(&mut self, now: GpsTime, forget_after_s: f64) -> Vec<u64> {
        let mut dropped = Vec::new();
        for (&g, members) in self.groups.iter_mut() {
            members.retain(|id, m| {
                let keep = now.diff_s(&m.last_seen) <= forget_after_s;
                if !keep {
                    self.member_of.remove(id);
                }
                keep
            });
            if members.is_empty() {
                dropped.push(g);
            }
        }
        for g in &dropped {
            self.groups.remove(g);
        }
        dropped
    }
}

/// Combines several groups' estimates of one satellite's common bias by inverse variance
/// (see the module doc). `None` for an empty slice or a non-finite result.
pub fn combine_common_bias(estimates: &[CommonBiasEstimate]) -> Option<CommonBiasEstimate> {
    match estimates {
        [] => None,
        [one] => Some(*one),
        [first, ..] => {
            let (mut sw, mut swb) = (0.0, 0.0);
            for e in estimates {
                let w = 1.0 / (e.sigma_m * e.sigma_m).max(MIN_BIAS_VAR_M2);
                sw += w;
                swb += w * e.bias_m;
            }
            let bias_m = swb / sw;
            let sigma_m = (1.0 / sw).sqrt();
            (bias_m.is_finite() && sigma_m.is_finite()).then_some(CommonBiasEstimate {
                time: first.time,
                sat: first.sat,
                bias_m,
                sigma_m,
            })
        }
    }
}

/// The seed of group `group` from the configuration seed: the seed itself for group 0.
pub fn group_seed(seed: u64, group: u64) -> u64 {
    if group == 0 {
        seed
    } else {
        stream(seed, u64::MAX - 1, group, Stream::GroupSeed).random::<u64>()
    }
}

/// The grouped RBPF (`rbpf` and `rbpf_paper`): one independent [`Rbpf`] per local group.
pub struct Grouped {
    proj: NetProjection,
    lanes: Arc<dyn SegmentSource + Send + Sync>,
    ground_height_m: f64,
    start_xy: [f64; 2],
    fix_ctx: Context,
    cfg: ValidConfig,
    truth: Option<BTreeMap<SatId, f64>>,
    method: &'static str,
    grouping: Grouping,
    groups: BTreeMap<u64, Rbpf>,
    last_time: Option<GpsTime>,
    evictions: u64,
}

impl Grouped {
    /// A grouped filter with `cfg.groups`; each group's filter is an [`Rbpf`] with `cfg` and
    /// its own seed ([`group_seed`]). `truth` as for [`Rbpf::new`].
    pub fn new(
        ctx: Context,
        cfg: ValidConfig,
        truth: Option<BTreeMap<SatId, f64>>,
        method: &'static str,
    ) -> Result<Grouped, EstimateError> {
        // Fails early exactly as the filter would (e.g. truth needed but missing).
        let Context {
            proj,
            lanes,
            ground_height_m,
            start_xy,
        } = ctx;
        let lanes: Arc<dyn SegmentSource + Send + Sync> = Arc::from(lanes);
        let g = Grouped {
            fix_ctx: Context {
                proj: proj.clone(),
                lanes: Box::new(SharedLanes(lanes.clone())),
                ground_height_m,
                start_xy,
            },
            proj,
            lanes,
            ground_height_m,
            start_xy,
            grouping: Grouping::new(cfg.groups.cap(), cfg.groups.radius_m),
            cfg,
            truth,
            method,
            groups: BTreeMap::new(),
            last_time: None,
            evictions: 0,
        };
        g.filter(0)?;
        Ok(g)
    }

    fn context(&self) -> Context {
        Context {
            proj: self.proj.clone(),
            lanes: Box::new(SharedLanes(self.lanes.clone())),
            ground_height_m: self.ground_height_m,
            start_xy: self.start_xy,
        }
    }

    /// Group `group`'s filter. A truth-seeded method (`rbpf_paper`) reads the truth only in
    /// the groups formed at the first epoch; a group formed later seeds from the map.
    fn filter(&self, group: u64) -> Result<Rbpf, EstimateError> {
        let cfg = self.cfg.with_seed(group_seed(self.cfg.seed, group));
        let mut f = Rbpf::new(self.context(), cfg, self.truth.clone(), self.method)?;
        if self.last_time.is_some() {
            f.spend_truth();
        }
        Ok(f)
    }

    /// Every current group: number -> member ids (sorted).
    pub fn groups(&self) -> BTreeMap<u64, Vec<String>> {
        self.grouping.groups()
    }

    /// How many times a vehicle was found lost (its estimate farther than
    /// `groups.lost_after_m` from its fix) and placed again.
    pub fn evictions(&self) -> u64 {
        self.evictions
    }

    /// Total re-seeds of every current group's particle set.
    pub fn reseeds(&self) -> u64 {
        self.groups.values().map(Rbpf::reseeds).sum()
    }
}

impl Estimator for Grouped {
    fn step(&mut self, epoch: &GroupEpoch, sink: &mut dyn Sink) -> Result<(), EstimateError> {
        if let Some(prev) = self.last_time {
            if epoch.time.diff_s(&prev) <= 0.0 {
                return Err(EstimateError::TimeOrder {
                    time: epoch.time,
                    previous: prev,
                });
            }
        }
        // Leavers first, so that their places are free for this epoch's newcomers.
        for g in self.grouping.expire(epoch.time, FORGET_AFTER_S) {
            self.groups.remove(&g);
        }
        // Single-receiver fixes (in parallel) of the newcomers, and of every vehicle when the
        // lost-vehicle guard is on.
        let guard_m = self.cfg.groups.lost_after_m;
        let need: Vec<&crate::estimate::VehicleEpoch> = epoch
            .vehicles
            .iter()
            .filter(|v| guard_m > 0.0 || self.grouping.group_of(&v.id).is_none())
            .collect();
        let (ctx, cfg, grouping) = (&self.fix_ctx, &self.cfg, &self.grouping);
        // A member whose fix is certainly within the guard of its estimate needs no fix.
        let safe = |v: &crate::estimate::VehicleEpoch| {
            grouping
                .position(&v.id)
                .is_some_and(|p| fix_surely_within(ctx, cfg, v, p, guard_m))
        };
        let fixes: BTreeMap<String, [f64; 2]> = need
            .par_iter()
            .filter(|v| !safe(v))
            .filter_map(|v| fix(ctx, cfg, v, None).ok().map(|f| (v.id.clone(), f.xy)))
            .collect::<Vec<_>>()
            .into_iter()
            .collect();
        // A member whose latest estimate is farther than the guard from its fix is lost: it
        // leaves its group and is placed again (never in the same group) with a fresh filter.
        if guard_m > 0.0 {
            for (id, xy) in &fixes {
                let Some(p) = self.grouping.position(id) else {
                    continue;
                };
                if (p[0] - xy[0]).hypot(p[1] - xy[1]) > guard_m {
                    self.evictions += 1;
                    if let Some((g, true)) = self.grouping.evict(id) {
                        self.groups.remove(&g);
                    }
                }
            }
        }
        let newcomers: BTreeMap<String, [f64; 2]> = fixes
            .into_iter()
            .filter(|(id, _)| self.grouping.group_of(id).is_none())
            .collect();
        for g in self.grouping.place(&newcomers, epoch.time) {
            let filter = self.filter(g)?;
            self.groups.insert(g, filter);
        }
        // Each group's share of the epoch, in the epoch's order.
        let mut shares: BTreeMap<u64, GroupEpoch> = BTreeMap::new();
        for ve in &epoch.vehicles {
            if let Some(g) = self.grouping.group_of(&ve.id) {
                self.grouping.seen(&ve.id, epoch.time);
                shares
                    .entry(g)
                    .or_insert_with(|| GroupEpoch {
                        time: epoch.time,
                        vehicles: Vec::new(),
                    })
                    .vehicles
                    .push(ve.clone());
            }
        }
        let mut jobs: Vec<(u64, &mut Rbpf, &GroupEpoch)> = self
            .groups
            .iter_mut()
            .filter_map(|(g, grp)| shares.get(g).map(|e| (*g, grp, e)))
            .collect();
        let wants_diagnostics = sink.wants_diagnostics();
        let results: Vec<(u64, Result<Collected, EstimateError>)> = jobs
            .par_iter_mut()
            .map(|(g, grp, e)| {
                let mut out = Collected {
                    wants_diagnostics,
                    ..Default::default()
                };
                let r = grp.step(e, &mut out).map(|()| out);
                (*g, r)
            })
            .collect();
        let mut biases: BTreeMap<SatId, Vec<CommonBiasEstimate>> = BTreeMap::new();
        let mut reporting = 0usize;
        let mut single: Vec<CommonBiasEstimate> = Vec::new();
        for (_, r) in results {
            let out = r?;
            for est in &out.vehicles {
                self.grouping
                    .moved(&est.vehicle, [est.pos_m[0], est.pos_m[1]]);
                sink.vehicle(est);
            }
            for d in out.diagnostics {
                sink.diagnostics(d);
            }
            if !out.biases.is_empty() {
                reporting += 1;
                for b in &out.biases {
                    biases.entry(b.sat).or_default().push(*b);
                }
                single = out.biases;
            }
        }
        if reporting == 1 {
            for b in &single {
                sink.common_bias(b);
            }
        } else {
            for list in biases.values() {
                if let Some(b) = combine_common_bias(list) {
                    sink.common_bias(&b);
                }
            }
        }
        self.last_time = Some(epoch.time);
        Ok(())
    }

    fn method(&self) -> &'static str {
        self.method
    }
}

#[cfg(test)]
mod tests {
    use super::super::init::Seeding;
    use super::*;
    use crate::estimate::{EstimatorConfig, VehicleEstimate};
    use crate::testkit::synthetic::{generate, Scenario, ScenarioParams};

    fn t(s: f64) -> GpsTime {
        GpsTime::new(2300, 1000.0 + s)
    }

    fn at(list: &[(&str, [f64; 2])]) -> BTreeMap<String, [f64; 2]> {
        list.iter().map(|(id, xy)| (id.to_string(), *xy)).collect()
    }

    #[test]
    fn newcomers_join_the_nearest_group_with_room_within_the_radius() {
        let mut g = Grouping::new(2, 100.0);
        // a starts group 0; b (50 m from a) joins it; c finds group 0 full and starts 1.
        let created = g.place(
            &at(&[("a", [0.0, 0.0]), ("b", [50.0, 0.0]), ("c", [60.0, 0.0])]),
            t(0.0),
        );
        assert_eq!(created, vec![0, 1]);
        assert_eq!(g.group_of("a"), Some(0));
        assert_eq!(g.group_of("b"), Some(0));
        assert_eq!(g.group_of("c"), Some(1));
        // d is 150 m from c: beyond the radius, so a new group although group 1 has room.
        assert_eq!(g.place(&at(&[("d", [210.0, 0.0])]), t(0.1)), vec![2]);
        // e is within 100 m of c (group 1) and d (group 2): the nearer member wins.
        g.place(&at(&[("e", [140.0, 0.0])]), t(0.2));
        assert_eq!(g.group_of("e"), Some(2));
        // A vehicle already placed is ignored.
        assert!(g.place(&at(&[("a", [900.0, 0.0])]), t(0.3)).is_empty());
        assert_eq!(g.group_of("a"), Some(0));
    }

    #[test]
    fn membership_is_stable_until_a_vehicle_leaves_and_empty_groups_are_dropped() {
        let mut g = Grouping::new(4, 100.0);
        g.place(&at(&[("a", [0.0, 0.0]), ("b", [10.0, 0.0])]), t(0.0));
        // Members drive apart: they stay in their group.
        g.moved("a", [5000.0, 0.0]);
        for k in 1..=40 {
            g.seen("a", t(0.1 * k as f64));
        }
        assert!(g.expire(t(4.0), FORGET_AFTER_S).is_empty());
        assert_eq!(g.groups()[&0], vec!["a".to_string(), "b".to_string()]);
        // b has not been seen for more than 5 s: it leaves; a stays.
        assert!(g.expire(t(5.5), FORGET_AFTER_S).is_empty());
        assert_eq!(g.group_of("b"), None);
        assert_eq!(g.groups()[&0], vec!["a".to_string()]);
        // a leaves too: the group is dropped, and its number is never reused.
        assert_eq!(g.expire(t(20.0), FORGET_AFTER_S), vec![0]);
        assert!(g.groups().is_empty());
        assert_eq!(g.place(&at(&[("b", [0.0, 0.0])]), t(21.0)), vec![1]);
    }

    #[test]
    fn an_evicted_vehicle_is_placed_again_but_never_into_the_group_it_left() {
        let mut g = Grouping::new(4, 100.0);
        g.place(&at(&[("a", [0.0, 0.0]), ("b", [10.0, 0.0])]), t(0.0));
        assert_eq!(g.evict("a"), Some((0, false)));
        assert_eq!(g.group_of("a"), None);
        // Group 0 is nearest and has room, but a may not return to it.
        assert_eq!(g.place(&at(&[("a", [1.0, 0.0])]), t(0.1)), vec![1]);
        assert_eq!(g.group_of("a"), Some(1));
        // The bar lasts for one placement only; evicting the last member drops the group.
        assert_eq!(g.evict("a"), Some((1, true)));
        assert!(!g.groups().contains_key(&1));
        assert_eq!(g.evict("nobody"), None);
    }

    #[test]
    fn grouping_off_puts_everyone_in_one_group_whatever_the_distance() {
        let mut g = Grouping::new(usize::MAX, 1.0);
        let far: Vec<(String, [f64; 2])> = (0..50)
            .map(|i| (format!("v{i:02}"), [1000.0 * i as f64, 0.0]))
            .collect();
        let created = g.place(&far.into_iter().collect(), t(0.0));
        assert_eq!(created, vec![0]);
        assert_eq!(g.groups()[&0].len(), 50);
    }

    #[test]
    fn the_cap_holds_and_placement_depends_only_on_the_ids() {
        // Same newcomers, listed in different orders: identical groups (BTreeMap order).
        let pts: Vec<(String, [f64; 2])> = (0..23)
            .map(|i| (format!("v{i:02}"), [(i * 37 % 11) as f64 * 20.0, i as f64]))
            .collect();
        let mut g1 = Grouping::new(4, 500.0);
        g1.place(&pts.iter().cloned().collect(), t(0.0));
        let mut g2 = Grouping::new(4, 500.0);
        g2.place(&pts.iter().rev().cloned().collect(), t(0.0));
        assert_eq!(g1, g2);
        assert_eq!(g1.groups().len(), 6);
        assert!(g1.groups().values().all(|m| m.len() <= 4));
    }

    #[test]
    fn common_bias_combines_by_inverse_variance() {
        let e = |b: f64, s: f64| CommonBiasEstimate {
            time: t(0.0),
            sat: SatId::gps(7),
            bias_m: b,
            sigma_m: s,
        };
        // Weights 1/1 and 1/4: (1 * 1 + 3 * 0.25) / 1.25 = 1.4; sigma = sqrt(1 / 1.25).
        let c = combine_common_bias(&[e(1.0, 1.0), e(3.0, 2.0)]).unwrap();
        assert!((c.bias_m - 1.4).abs() < 1e-12, "{c:?}");
        assert!((c.sigma_m - (0.8f64).sqrt()).abs() < 1e-12);
        assert_eq!(c.sat, SatId::gps(7));
        // One estimate passes through bit for bit; a collapsed set does not make NaN.
        assert_eq!(combine_common_bias(&[e(2.5, 0.3)]), Some(e(2.5, 0.3)));
        let c = combine_common_bias(&[e(1.0, 0.0), e(2.0, 0.0)]).unwrap();
        assert!((c.bias_m - 1.5).abs() < 1e-12 && c.sigma_m.is_finite());
        assert_eq!(combine_common_bias(&[]), None);
    }

    #[test]
    fn group_seeds_are_the_config_seed_for_group_zero_and_distinct_otherwise() {
        assert_eq!(group_seed(42, 0), 42);
        let s: std::collections::BTreeSet<u64> = (0..100).map(|g| group_seed(42, g)).collect();
        assert_eq!(s.len(), 100);
        assert_eq!(group_seed(42, 5), group_seed(42, 5));
        assert_ne!(group_seed(42, 5), group_seed(43, 5));
    }

    fn scenario() -> Scenario {
        generate(&ScenarioParams {
            seed: 4,
            epochs: 80,
            multipath_prob: 0.25,
            ..Default::default()
        })
    }

    #[derive(Default, PartialEq, Debug)]
    struct All {
        v: Vec<VehicleEstimate>,
        c: Vec<CommonBiasEstimate>,
    }

    impl Sink for All {
        fn vehicle(&mut self, estimate: &VehicleEstimate) {
            self.v.push(estimate.clone());
        }
        fn common_bias(&mut self, estimate: &CommonBiasEstimate) {
            self.c.push(*estimate);
        }
    }

    fn run(s: &Scenario, est: &mut dyn Estimator) -> All {
        let mut out = All::default();
        for e in &s.epochs {
            est.step(e, &mut out).unwrap();
        }
        out
    }

    fn ctx(s: &Scenario) -> Context {
        let proj = NetProjection::from_location(&s.location, None).unwrap();
        Context::new(proj, &s.map, s.ground_height_m)
    }

    #[test]
    fn one_group_reproduces_the_ungrouped_filter_bit_for_bit() {
        let s = scenario();
        let mut base = EstimatorConfig::default();
        base.map.ground_height_m = s.ground_height_m.into();
        let truth = Some(s.initial_common_bias.clone());
        for (cfg, method) in [(base.clone(), "rbpf"), (base.paper_preset(), "rbpf_paper")] {
            let mut plain =
                Rbpf::new(ctx(&s), cfg.validate().unwrap(), truth.clone(), method).unwrap();
            let mut grouped =
                Grouped::new(ctx(&s), cfg.validate().unwrap(), truth.clone(), method).unwrap();
            let a = run(&s, &mut plain);
            let b = run(&s, &mut grouped);
            assert_eq!(grouped.groups().len(), 1, "{method}");
            assert!(!a.v.is_empty() && !a.c.is_empty(), "{method}");
            assert!(a == b, "{method}: grouped output differs");
        }
    }

    #[test]
    fn rbpf_paper_reads_the_truth_only_at_the_first_epoch_and_runs_no_guard() {
        let s = scenario();
        let mut base = EstimatorConfig::default();
        base.map.ground_height_m = s.ground_height_m.into();
        let cfg = base.paper_preset();
        assert_eq!(cfg.groups.lost_after_m, 0.0);
        let truth = Some(s.initial_common_bias.clone());
        let mut g = Grouped::new(ctx(&s), cfg.validate().unwrap(), truth, "rbpf_paper").unwrap();
        assert!(matches!(
            g.filter(5).unwrap().models.seeding,
            Seeding::Truth(_)
        ));
        g.step(&s.epochs[0], &mut ()).unwrap();
        let later = g.filter(5).unwrap();
        assert!(matches!(
            later.models.seeding,
            Seeding::Map { read_truth: true }
        ));
        assert!(later.models.seeding.uses_truth());
    }

    #[test]
    fn a_tripped_guard_moves_the_vehicle_to_a_fresh_filter_and_stays_finite() {
        let s = scenario();
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m.into();
        cfg.rbpf.particles = 32;
        // A guard far below a fix's error trips for every vehicle at every epoch.
        cfg.groups.lost_after_m = 1e-3;
        let mut g = Grouped::new(ctx(&s), cfg.validate().unwrap(), None, "rbpf").unwrap();
        let mut out = All::default();
        for e in &s.epochs[..20] {
            g.step(e, &mut out).unwrap();
            let placed: usize = g.groups().values().map(Vec::len).sum();
            assert_eq!(placed, e.vehicles.len(), "{:?}", g.groups());
        }
        assert!(g.evictions() >= 4 * 18, "{}", g.evictions());
        assert!(out.v.len() >= 4 * 19);
        assert!(out
            .v
            .iter()
            .all(|e| e.pos_m.iter().chain(&e.cov_xy_m2).all(|x| x.is_finite())));
    }

    #[test]
    fn grouped_output_is_identical_for_any_thread_count() {
        let s = scenario();
        let mut cfg = EstimatorConfig::default();
        cfg.map.ground_height_m = s.ground_height_m.into();
        cfg.groups.max_vehicles = 1;
        cfg.rbpf.particles = 64;
        let mut outs = Vec::new();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut g = Grouped::new(ctx(&s), cfg.validate().unwrap(), None, "rbpf").unwrap();
            let out = pool.install(|| run(&s, &mut g));
            assert_eq!(g.groups().len(), 4, "{:?}", g.groups());
            outs.push(out);
        }
        assert!(outs[0]
            .v
            .iter()
            .all(|e| e.pos_m.iter().all(|x| x.is_finite())));
        // Four groups report every satellite: one combined estimate per PRN and epoch.
        let per_epoch = outs[0]
            .c
            .iter()
            .filter(|c| c.time == s.epochs[10].time)
            .count();
        assert_eq!(per_epoch, s.epochs[10].vehicles[0].meas.len());
        assert_eq!(outs[0], outs[1]);
        assert_eq!(outs[0], outs[2]);
    }
}
