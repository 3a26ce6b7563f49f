//! Steps 2-3 for one particle and vehicle: the chi-square gate of each prior innovation
//! (eq. 8-10), the particle weight from the pseudo-ranges (eq. 11) and the EKF update with the
//! accepted ones (eq. 12-14), then step 4 through the chosen [`MapWeight`].
//!
//! The gate's innovation variance P is the full row h Sigma h^T + sigma_z^2 with the clock
//! column included (eq. 9 leaves it out). The batch update (eq. 12-14) is done as sequential
//! Joseph-form scalar updates ([`ekf::sequential_update`]), which is the same posterior
//! and keeps every covariance positive definite. Weight forms (chosen once, [`weight_form`]):
//! the paper's product of prior scalar terms (eq. 11) with the normaliser 1/sqrt(2 pi P) of a
//! scalar Gaussian (the text's 1/(2 pi P) is a slip), or the exact joint predictive likelihood
//! of the accepted pseudo-ranges (the sequential updates' innovations). A rejected pseudo-range
//! weighs exp(-F^-1(alpha_3)/2)/sqrt(2 pi P) in both.
use super::super::ekf;
use super::map_weight::{MapQuery, MapWeight};
use super::predict::{Motion, Rng};
use super::{Particle, ParticleOut, VehFilter, VehWork, GATED_BIT, MAX_SATS};
use crate::estimate::config::{EstimatorConfig, WeightForm as WeightFormKind};
use crate::estimate::Context;
use crate::map::prob::{DirectionFilter, Gaussian2};
use rand::RngExt;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The chi-square gate of one pseudo-range (eq. 10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gate {
    /// alpha_1.
    pub alpha1: f64,
    /// alpha_2.
    pub alpha2: f64,
    /// F^-1(alpha_1).
    pub t1: f64,
    /// F^-1(alpha_2) (infinite for alpha_2 = 1).
    pub t2: f64,
    /// F^-1(alpha_3).
    pub t3: f64,
}

impl Gate {
    /// The gate for alpha_1 < alpha_2 <= 1 and alpha_3.
    pub fn new(alpha1: f64, alpha2: f64, alpha3: f64) -> Gate {
        let chi = ChiSquared::new(1.0).expect("1 degree of freedom");
        Gate {
            alpha1,
            alpha2,
            t1: chi.inverse_cdf(alpha1),
            t2: if alpha2 >= 1.0 {
                f64::INFINITY
            } else {
                chi.inverse_cdf(alpha2)
            },
            t3: chi.inverse_cdf(alpha3),
        }
    }

    /// Chi-square(1) CDF F(x) = erf(sqrt(x / 2)) (exactly 1 from sqrt(x / 2) = 6 on, where
    /// statrs' erf rounds to 1, without evaluating it).
    #[inline]
    pub fn cdf(x: f64) -> f64 {
        let z = (0.5 * x.max(0.0)).sqrt();
        if z >= crate::map::prob::ERFC_TWO_BELOW {
            return 1.0;
        }
        statrs::function::erf::erf(z)
    }

    /// Whether the pseudo-range with Mahalanobis distance `d2` is rejected (lambda = 1), given
    /// a uniform draw `u` in [0, 1).
    #[inline]
    pub fn reject(&self, d2: f64, u: f64) -> bool {
        if d2 <= self.t1 {
            false
        } else if d2 >= self.t2 {
            true
        } else {
            u <= (Self::cdf(d2) - self.alpha1) / (self.alpha2 - self.alpha1)
        }
    }
}

/// A pseudo-range's variance at elevation `el_rad` (m^2): sigma_z^2 plus, with
/// `measurement.elevation_sigma0_m` > 0, the elevation term (s0 exp(-el / scale))^2.
pub(super) fn pseudorange_variance_m2(cfg: &EstimatorConfig, el_rad: f64) -> f64 {
    let m = &cfg.measurement;
    let s0 = m.elevation_sigma0_m;
    if s0 > 0.0 {
        let e = s0 * (-el_rad.to_degrees().max(0.0) / m.elevation_scale_deg).exp();
        m.sigma_z2_m2 + e * e
    } else {
        m.sigma_z2_m2
    }
}

/// ln(2 pi).
fn ln_2pi() -> f64 {
    (2.0 * std::f64::consts::PI).ln()
}

/// The log of a scalar Gaussian density N(nu; 0, var) given d2 = nu^2 / var.
fn log_normal(var: f64, d2: f64) -> f64 {
    -0.5 * (ln_2pi() + var.ln()) - 0.5 * d2
}

/// How the accepted pseudo-ranges weigh a particle (eq. 11, or its exact form).
pub(super) trait WeightForm: Send + Sync {
    /// Log weight of an accepted pseudo-range from its prior innovation (variance `pv`,
    /// Mahalanobis distance `d2`).
    fn prior(&self, pv: f64, d2: f64) -> f64;
    /// Log weight of an accepted pseudo-range from its sequential-update innovation `nu` with
    /// variance `s`.
    fn sequential(&self, s: f64, nu: f64) -> f64;
}

/// The paper's eq. 11: each accepted pseudo-range weighs its prior scalar density.
struct PaperForm;

impl WeightForm for PaperForm {
    fn prior(&self, pv: f64, d2: f64) -> f64 {
        log_normal(pv, d2)
    }
    fn sequential(&self, _s: f64, _nu: f64) -> f64 {
        0.0
    }
}

/// The joint predictive likelihood of the accepted pseudo-ranges: the product of the
/// sequential updates' innovation densities.
struct ExactForm;

impl WeightForm for ExactForm {
    fn prior(&self, _pv: f64, _d2: f64) -> f64 {
        0.0
    }
    fn sequential(&self, s: f64, nu: f64) -> f64 {
        -0.5 * (ln_2pi() + s.ln()) - 0.5 * nu * nu / s
    }
}

/// The weight form of the configuration (`rbpf.weight`).
pub(super) fn weight_form(kind: WeightFormKind) -> Box<dyn WeightForm> {
    match kind {
        WeightFormKind::Paper => Box::new(PaperForm),
        WeightFormKind::Exact => Box::new(ExactForm),
    }
}

/// One pseudo-range's prior innovation: range gradient (gx, gy), innovation nu and its
/// variance P (eq. 7-9).
#[derive(Debug, Clone, Copy, Default)]
struct Row {
    gx: f64,
    gy: f64,
    /// The inter-system bias's column: 1 for Galileo, 0 for GPS.
    isb: f64,
    nu: f64,
    pv: f64,
}

impl Row {
    /// D^2 = nu^2 / P (eq. 8).
    fn d2(&self) -> f64 {
        self.nu * self.nu / self.pv
    }
}

/// Everything the particles share at one epoch: the models and the vehicles' work.
pub(super) struct EpochModels<'a> {
    /// Whether each particle reports its gate decisions ([`ParticleOut::accepted`]).
    pub(super) diagnostics: bool,
    pub(super) ctx: &'a Context,
    pub(super) cfg: &'a EstimatorConfig,
    pub(super) gate: &'a Gate,
    pub(super) motion: &'a dyn Motion,
    pub(super) weight: &'a dyn WeightForm,
    pub(super) map: &'a dyn MapWeight,
    /// The map weight's per-vehicle draws of this epoch (Monte Carlo), shared by the particles.
    pub(super) draws: Vec<Vec<[f64; 2]>>,
    pub(super) work: &'a [VehWork],
}

impl EpochModels<'_> {
    /// One particle through steps 1-4 for every vehicle of the work: predict (eq. 4-5), gate
    /// (eq. 10), weigh and update (eq. 11-14), map weight (eq. 17). A fresh vehicle (joined or
    /// seeded at this epoch) is weighed by the map only.
    pub(super) fn update_particle(
        &self,
        p: &mut Particle,
        rng: &mut Rng,
        scratch: &mut Vec<u32>,
    ) -> ParticleOut {
        let mut out = ParticleOut {
            dlogw: 0.0,
            rejected: vec![0u32; self.work.len()],
            accepted: if self.diagnostics {
                vec![0u64; self.work.len()]
            } else {
                Vec::new()
            },
            log_map: vec![0.0; self.work.len()],
        };
        let mut rows = [Row::default(); MAX_SATS];
        for (wi, w) in self.work.iter().enumerate() {
            let Some(vf) = p.veh[w.slot].as_mut() else {
                continue;
            };
            if !w.fresh {
                self.motion.predict(vf, w, rng);
                if w.galileo {
                    let sd = ekf::ISB_PRIOR_SIGMA_M;
                    vf.ekf.ensure_isb(0.0, sd * sd);
                }
                let ns = innovations(vf, w, &p.bias, &mut rows);
                let accept = self.gate_all(&rows[..ns], rng);
                if let Some(a) = out.accepted.get_mut(wi) {
                    *a = (0..ns).fold(1u64 << GATED_BIT, |m, k| m | (u64::from(accept[k]) << k));
                }
                let rejected = self.weigh_and_update(vf, w, &rows[..ns], &accept, &mut out);
                out.rejected[wi] = rejected;
                if let Some(v) = &w.velocity {
                    ekf::velocity_update(&mut vf.ekf, &v.mean, &v.cov);
                }
            }
            let (pm, fit) = self.map_fit(wi, vf, scratch);
            let floor = self.cfg.map.min_lane_probability;
            out.dlogw += pm.max(floor).ln();
            out.log_map[wi] = fit.max(floor).ln();
        }
        if !out.dlogw.is_finite() {
            out.dlogw = f64::NEG_INFINITY;
        }
        out
    }

    /// Step 2: lambda per pseudo-range (eq. 10), one uniform draw each, in satellite order.
    fn gate_all(&self, rows: &[Row], rng: &mut Rng) -> [bool; MAX_SATS] {
        let mut accept = [false; MAX_SATS];
        for (k, r) in rows.iter().enumerate() {
            let u: f64 = rng.random();
            accept[k] = !self.gate.reject(r.d2(), u);
        }
        accept
    }

    /// Step 3: the pseudo-ranges' weight terms (eq. 11) into `out.dlogw` and the EKF update
    /// with the accepted ones (eq. 12-14, sequential Joseph-form scalar updates,
    /// [`ekf::sequential_update`]). Returns the number rejected.
    fn weigh_and_update(
        &self,
        vf: &mut VehFilter,
        w: &VehWork,
        rows: &[Row],
        accept: &[bool; MAX_SATS],
        out: &mut ParticleOut,
    ) -> u32 {
        let mut rejected = 0;
        for (k, r) in rows.iter().enumerate() {
            if accept[k] {
                out.dlogw += self.weight.prior(r.pv, r.d2());
            } else {
                rejected += 1;
                out.dlogw += -0.5 * (ln_2pi() + r.pv.ln()) - 0.5 * self.gate.t3;
            }
        }
        let accepted = rows.iter().enumerate().filter(|&(k, _)| accept[k]);
        let obs = accepted.map(|(k, r)| ekf::ScalarObs {
            gx: r.gx,
            gy: r.gy,
            nu_m: r.nu,
            r_m2: w.r_m2[k],
            isb: r.isb,
        });
        let weight = self.weight;
        ekf::sequential_update(&mut vf.ekf, obs, |s, nu| {
            out.dlogw += weight.sequential(s, nu)
        });
        rejected
    }

    /// Step 4: the map weight of the vehicle's position Gaussian and the fit the loss-of-lock
    /// test reads.
    fn map_fit(&self, wi: usize, vf: &VehFilter, scratch: &mut Vec<u32>) -> (f64, f64) {
        let e = &vf.ekf;
        let g = Gaussian2 {
            mean: [e.x[ekf::IX], e.x[ekf::IY]],
            cov: [
                [e.p[(ekf::IX, ekf::IX)], e.p[(ekf::IX, ekf::IY)]],
                [e.p[(ekf::IY, ekf::IX)], e.p[(ekf::IY, ekf::IY)]],
            ],
        };
        let dir = direction_of(self.cfg, e);
        let q = MapQuery {
            g: &g,
            dir: dir.as_ref(),
            draws: self.draws.get(wi).map(Vec::as_slice).unwrap_or(&[]),
        };
        self.map.weight(self.ctx.lanes.as_ref(), &q, scratch)
    }
}

/// Step 2's input: every pseudo-range's prior innovation at the predicted state (eq. 7-9),
/// at most [`MAX_SATS`], into the first of `rows`; returns how many.
fn innovations(vf: &VehFilter, w: &VehWork, bias: &[f64], rows: &mut [Row; MAX_SATS]) -> usize {
    let x0 = vf.ekf.x;
    let pos = w.geom.ecef(x0[ekf::IX], x0[ekf::IY]);
    let ns = w.geom.sats.len().min(MAX_SATS);
    let isb_m = vf.ekf.isb_m();
    for k in 0..ns {
        let (rg, gx, gy) = w.geom.range_and_grad(k, &pos);
        // A Galileo pseudo-range has the vehicle's inter-system bias (0 for GPS).
        let isb = w.geom.sats[k].isb_column();
        let nu = w.geom.sats[k].rho_m - (rg + bias[w.sat_slot[k]] + x0[ekf::IB] + isb * isb_m);
        let pv = ekf::innovation_variance_isb(&vf.ekf, gx, gy, isb, w.r_m2[k]);
        rows[k] = Row {
            gx,
            gy,
            isb,
            nu,
            pv,
        };
    }
    ns
}

/// The lane-direction filter of a vehicle's EKF, when its speed is well above its velocity's
/// uncertainty.
fn direction_of(cfg: &EstimatorConfig, e: &ekf::Ekf) -> Option<DirectionFilter> {
    let (vx, vy) = (e.x[ekf::IVX], e.x[ekf::IVY]);
    let vsd = (e.p[(ekf::IVX, ekf::IVX)] + e.p[(ekf::IVY, ekf::IVY)])
        .max(0.0)
        .sqrt();
    let sp = (vx * vx + vy * vy).sqrt();
    if sp < 2.0 * vsd {
        return None;
    }
    super::super::single::direction(cfg, vx, vy)
}

/// Per vehicle of the work: the weight share (weights `w`) of the particles whose gate
/// accepted each of its pseudo-ranges, among those whose gate ran; `None` where no gate ran
/// for the vehicle, and for every vehicle when the particles did not report their decisions.
pub(super) fn accepted_shares(
    w: &[f64],
    outs: &[ParticleOut],
    work: &[VehWork],
) -> Vec<Option<Vec<f64>>> {
    (work.iter().enumerate())
        .map(|(wi, wk)| {
            let ns = wk.geom.sats.len().min(MAX_SATS);
            let mut acc = vec![0.0; ns];
            let mut tot = 0.0;
            for (o, &pw) in outs.iter().zip(w) {
                let &m = o.accepted.get(wi)?;
                if m >> GATED_BIT & 1 == 0 || pw <= 0.0 {
                    continue;
                }
                tot += pw;
                for (k, a) in acc.iter_mut().enumerate() {
                    if m >> k & 1 == 1 {
                        *a += pw;
                    }
                }
            }
            (tot > 0.0).then(|| acc.into_iter().map(|a| a / tot).collect())
        })
        .collect()
}
