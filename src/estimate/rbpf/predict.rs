//! Step 1, prediction: the common biases' transition (eq. 2) and each vehicle's motion model
//! (eq. 4-5: X = A X, Sigma = A Sigma A^T + R_t, [`ekf::predict`]).
//!
//! Motion models (chosen once, [`motion_model`]): the paper's one mode, or coopnav's two modes
//! per vehicle and particle (*cruise* with the `motion.cruise_*` variances, *manoeuvre* with
//! `motion.sigma_ax2_m2s4` / `sigma_ay2_m2s4`) between which each particle's vehicle switches at
//! random, so that the particle weights pick the mode the pseudo-ranges support. Near a turning
//! junction-internal lane the across-track variance is raised to `motion.turn_sigma_ay2_m2s4`
//! (a turn's centripetal acceleration v^2 / r is far beyond sigma_ay^2).
use super::super::ekf::{self, ProcessNoise};
use super::super::resample::{stream, Stream};
use super::super::single::process_noise;
use super::{Rbpf, VehFilter, VehWork};
use crate::estimate::config::EstimatorConfig;
use crate::frames::GpsTime;
use crate::map::prob::SegmentSource;
use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};
use std::collections::BTreeMap;

/// The per-particle random stream of the update (mode switches, then the gate's draws).
pub(super) type Rng = rand::rngs::Xoshiro256PlusPlus;

/// The common biases' transition b' = phi b + sd z: a random walk (phi = 1, sd^2 = q dt with
/// q = `rbpf.bias_random_walk_m2_per_s`; the paper's eq. 2 has the per-epoch sigma_c^2 dt^2,
/// which is q = sigma_c^2 x 0.1 s at its dt = 0.1 s, but diffuses ten times faster per second
/// at 1 Hz) or, with `rbpf.bias_correlation_s` > 0, coopnav's Gauss-Markov anchor
/// (phi = exp(-dt / tau), sd^2 = sigma_p^2 (1 - phi^2) + q dt) that reverts toward the
/// broadcast models' zero mean and keeps sigma_p as the stationary spread.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct BiasWalk {
    /// q (m^2/s).
    q_m2_per_s: f64,
    /// Correlation time (s); 0 = the random walk.
    tau_s: f64,
    /// sigma_p^2 (m^2).
    prior_var_m2: f64,
}

impl BiasWalk {
    pub(super) fn new(cfg: &EstimatorConfig) -> BiasWalk {
        BiasWalk {
            q_m2_per_s: cfg.rbpf.bias_random_walk_m2_per_s,
            tau_s: cfg.rbpf.bias_correlation_s,
            prior_var_m2: cfg.rbpf.bias_prior_sigma_m.powi(2),
        }
    }

    /// (phi, sd) over `dt_s`.
    pub(super) fn transition(&self, dt_s: f64) -> (f64, f64) {
        let rw = self.q_m2_per_s * dt_s;
        let tau = self.tau_s;
        if tau > 0.0 {
            let phi = (-dt_s / tau).exp();
            // 1 - phi^2 without cancellation for dt << tau.
            let one_m_phi2 = -(-2.0 * dt_s / tau).exp_m1();
            (phi, (self.prior_var_m2 * one_m_phi2 + rw).sqrt())
        } else {
            (1.0, rw.sqrt())
        }
    }
}

/// A vehicle's motion model: predicts its EKF over the work's dt (eq. 4-5).
pub(super) trait Motion: Send + Sync {
    /// Predicts `vf` over `w.dt_s`; may switch its mode with a draw from `rng`.
    fn predict(&self, vf: &mut VehFilter, w: &VehWork, rng: &mut Rng);
}

/// The process noise of one mode, and the same with the turn's across-track variance.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ModeNoise {
    straight: ProcessNoise,
    turn: ProcessNoise,
}

impl ModeNoise {
    fn new(q: ProcessNoise, turn_sigma_ay2_m2s4: f64) -> ModeNoise {
        ModeNoise {
            straight: q,
            turn: ProcessNoise {
                sigma_ay2_m2s4: q.sigma_ay2_m2s4.max(turn_sigma_ay2_m2s4),
                ..q
            },
        }
    }

    fn at(&self, turn: bool) -> &ProcessNoise {
        if turn {
            &self.turn
        } else {
            &self.straight
        }
    }
}

/// The paper's one motion mode.
struct OneMode(ModeNoise);

impl Motion for OneMode {
    fn predict(&self, vf: &mut VehFilter, w: &VehWork, _rng: &mut Rng) {
        vf.ekf = ekf::predict(&vf.ekf, self.0.at(w.turn), w.dt_s);
    }
}

/// coopnav's two motion modes (cruise, manoeuvre) with random switching.
struct TwoModes {
    /// Cruise, manoeuvre.
    modes: [ModeNoise; 2],
    /// Switching rate (1/s); the probability over dt is 1 - exp(-rate dt).
    switch_per_s: f64,
    /// The turn variance applies in the manoeuvre mode only.
    turn_manoeuvre_only: bool,
}

impl Motion for TwoModes {
    fn predict(&self, vf: &mut VehFilter, w: &VehWork, rng: &mut Rng) {
        let u: f64 = rng.random();
        if u < -(-self.switch_per_s * w.dt_s).exp_m1() {
            vf.manoeuvre = !vf.manoeuvre;
        }
        let turn = w.turn && (vf.manoeuvre || !self.turn_manoeuvre_only);
        let q = self.modes[vf.manoeuvre as usize].at(turn);
        vf.ekf = ekf::predict(&vf.ekf, q, w.dt_s);
    }
}

/// The motion model of the configuration (`motion.modes`).
pub(super) fn motion_model(cfg: &EstimatorConfig) -> Box<dyn Motion> {
    let m = &cfg.motion;
    let manoeuvre = ModeNoise::new(process_noise(cfg), m.turn_sigma_ay2_m2s4);
    if !m.modes {
        return Box::new(OneMode(manoeuvre));
    }
    let cruise = ProcessNoise {
        sigma_ax2_m2s4: m.cruise_sigma_ax2_m2s4,
        sigma_ay2_m2s4: m.cruise_sigma_ay2_m2s4,
        ..process_noise(cfg)
    };
    Box::new(TwoModes {
        modes: [ModeNoise::new(cruise, m.turn_sigma_ay2_m2s4), manoeuvre],
        switch_per_s: m.mode_switch_per_s,
        turn_manoeuvre_only: m.turn_manoeuvre_only,
    })
}

/// Per segment of `lanes`: whether it belongs to a junction-internal lane (id starting with
/// ':') whose heading turns by more than `min_deg` between its first and last piece.
pub(super) fn turning_segments(lanes: &dyn SegmentSource, min_deg: f64) -> Vec<bool> {
    let segs = lanes.segments();
    // Per lane: first and last piece's direction.
    let mut ends: BTreeMap<usize, ([f64; 2], [f64; 2])> = BTreeMap::new();
    for sg in segs {
        ends.entry(sg.lane)
            .and_modify(|e| e.1 = sg.u)
            .or_insert((sg.u, sg.u));
    }
    let min_cos = min_deg.to_radians().cos();
    segs.iter()
        .map(|sg| {
            let (a, b) = ends[&sg.lane];
            lanes.lane_id(sg.lane).starts_with(':') && a[0] * b[0] + a[1] * b[1] < min_cos
        })
        .collect()
}

impl Rbpf {
    /// Step 1 for the common biases: every particle's biases through [`BiasWalk`] over the
    /// time since the previous epoch.
    pub(super) fn predict_biases(&mut self, now: GpsTime) {
        let dt = self.last_time.map_or(self.cfg.dt_s, |t| now.diff_s(&t));
        let (phi, sc) = self.models.bias.transition(dt);
        let (seed, ei) = (self.cfg.seed, self.epoch_index);
        for (k, p) in self.parts.iter_mut().enumerate() {
            let mut r = stream(seed, ei, k as u64, Stream::BiasWalk);
            for b in p.bias.iter_mut() {
                let z: f64 = StandardNormal.sample(&mut r);
                *b = phi * *b + sc * z;
            }
        }
    }

    /// Whether `xy` is within `motion.turn_radius_m` of a turning junction-internal lane (false
    /// while the turn noise is off).
    pub(super) fn near_turn(&self, xy: [f64; 2]) -> bool {
        if self.cfg.motion.turn_sigma_ay2_m2s4 <= 0.0 {
            return false;
        }
        let r = self.cfg.motion.turn_radius_m;
        let mut near = Vec::new();
        self.ctx.lanes.segments_near(xy, r, &mut near);
        let segs = self.ctx.lanes.segments();
        near.iter()
            .any(|&i| self.turn_segs[i as usize] && segs[i as usize].distance_m(xy) <= r)
    }
}
