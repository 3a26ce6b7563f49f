//! Single-receiver (single point) positioning from GPS L1 C/A and Galileo E1 pseudo-ranges
//! and broadcast ephemeris: per epoch, iterated weighted least squares for ECEF position and
//! receiver clock bias (plus a Galileo-minus-GPS inter-system bias when both systems are used),
//! with Klobuchar ionosphere and Saastamoinen troposphere corrections, Earth rotation during
//! signal travel, an elevation mask, elevation-dependent weights and an optional height
//! constraint (the map's height as a pseudo-measurement).
//!
//! The measurement model and the default weights follow RTKLIB 2.4.3's `pntpos`, so that the
//! two agree on the same files: residual `v = P - (rho + b [+ b_E] - c dts + c TGD + I + T)`
//! with the geometric range `rho` corrected for the Sagnac effect, `b_E` the inter-system bias
//! of Galileo satellites (estimated only when the epoch uses both systems; RTKLIB then has
//! the same state, and otherwise ties it to zero), and variance
//! `sigma^2 = a^2 + b^2 / sin(el) + URA^2 + sigma_code^2 + (0.5 I)^2 + (0.3 / (sin(el) + 0.1))^2`.
//! Galileo uses the GPS Klobuchar model (RTKLIB's `ionoopt = brdc`), BGD E5b/E1 in place of
//! TGD for its I/NAV clock, and the SISA for URA (RTKLIB 2.4.3's mapping).
//!
//! # References
//! - IS-GPS-200: user range, clock and ephemeris algorithms.
//! - T. Takasu, RTKLIB ver. 2.4.2 Manual, Appendix E.6 (code positioning, error model).
use super::observation::{self, az_el_rad, enu_rows, Atmosphere};
use super::orbit::select_ephemeris;
use super::{Ephemeris, NavData, ObsEpoch, ObsLog, SatId, System, Systems, C_MPS};
use crate::frames::{ecef_to_geodetic, Geodetic};
use nalgebra::{Matrix4, Matrix5, Vector3, Vector4, Vector5};
use statrs::distribution::{ChiSquared, ContinuousCDF};
use std::sync::OnceLock;

/// How the pseudo-ranges are weighted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Weighting {
    /// All pseudo-ranges with the same standard deviation (m).
    Equal {
        /// Standard deviation of every pseudo-range (m).
        sigma_m: f64,
    },
    /// RTKLIB's model: `a^2 + b^2 / sin(el)` plus, when `model_terms` is set, the broadcast
    /// ephemeris URA, a code bias term, 50 % of the Klobuchar delay and the Saastamoinen
    /// residual `0.3 / (sin(el) + 0.1)` (all squared, metres).
    Elevation {
        /// Constant term a (m); RTKLIB: 100 x 0.003 = 0.3.
        a_m: f64,
        /// Elevation term b (m); RTKLIB: 0.3.
        b_m: f64,
        /// Add the model error terms (URA, code bias, iono, tropo) as RTKLIB does.
        model_terms: bool,
    },
}

/// Configuration of [`solve_epoch`]. `Default` gives RTKLIB's single-point settings with the
/// corrections on (its `spp.conf` in the test data): 15 degree mask, Klobuchar, Saastamoinen,
/// elevation weighting with model terms, chi-square and GDOP validation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SppConfig {
    /// Elevation mask (degrees). Default 15.
    pub elevation_mask_deg: f64,
    /// Apply the broadcast Klobuchar ionosphere (needs alpha/beta in the NAV data; without
    /// them no correction is applied). Default true.
    pub use_iono: bool,
    /// Apply the Saastamoinen troposphere with a standard atmosphere. Default true.
    pub use_tropo: bool,
    /// Weighting of the pseudo-ranges. Default [`Weighting::Elevation`] with a = b = 0.3 m
    /// and the model terms.
    pub weighting: Weighting,
    /// Constrain the ellipsoidal height to `(height_m, sigma_m)` by a pseudo-measurement
    /// (e.g. the map's height). Default none (height free).
    pub height_constraint: Option<(f64, f64)>,
    /// Maximum number of least-squares iterations. Default 20.
    pub max_iterations: usize,
    /// Convergence threshold on the norm of the state update (m). Default 1e-4.
    pub convergence_m: f64,
    /// Reject fixes whose GDOP exceeds this. Default 30 (RTKLIB's `maxgdop`).
    pub max_gdop: f64,
    /// Reject fixes whose weighted residuals fail a chi-square test at 0.1 % (RTKLIB's
    /// validation). Default true.
    pub chi2_test: bool,
    /// Fault detection and exclusion (RTKLIB's RAIM FDE, `pos2-raimfde`, carried further):
    /// when an epoch has no valid fix, leave out one satellite at a time; the valid fix with
    /// the smallest residual RMS wins; if none is valid, the exclusion with the smallest
    /// chi-square stays out and the search goes on, while at least one redundant satellite
    /// remains. Default true (a gross pseudo-range or a corrupted ephemeris then costs one
    /// satellite, not the epoch).
    pub fde: bool,
    /// The systems whose satellites are used. Default GPS and Galileo (every system the
    /// epoch has).
    pub systems: Systems,
}

impl Default for SppConfig {
    fn default() -> Self {
        SppConfig {
            elevation_mask_deg: 15.0,
            use_iono: true,
            use_tropo: true,
            weighting: Weighting::Elevation {
                a_m: 0.3,
                b_m: 0.3,
                model_terms: true,
            },
            height_constraint: None,
            max_iterations: 20,
            convergence_m: 1e-4,
            max_gdop: 30.0,
            chi2_test: true,
            fde: true,
            systems: Systems::ALL,
        }
    }
}

/// Dilutions of precision of a fix (from the geometry of the satellites used).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dop {
    /// Geometric DOP.
    pub gdop: f64,
    /// Position DOP.
    pub pdop: f64,
    /// Horizontal DOP.
    pub hdop: f64,
    /// Vertical DOP.
    pub vdop: f64,
}

impl Dop {
    /// The dilutions of precision of satellites at (azimuth, elevation) (rad; azimuth
    /// clockwise from north): with unit weights, the rows `[cos el sin az, cos el cos az,
    /// sin el, 1]` (east, north, up, clock) give `Q = (H^T H)^-1`, and GDOP = sqrt(tr Q),
    /// PDOP = sqrt(Q_ee + Q_nn + Q_uu), HDOP = sqrt(Q_ee + Q_nn), VDOP = sqrt(Q_uu).
    /// `None` when the inversion of `H^T H` fails; with fewer than four satellites it may
    /// instead give huge values (callers that report DOPs ask for four).
    ///
    /// ```
    /// use coopnav::gnss::spp::Dop;
    /// // One satellite at the zenith, three at the horizon 120 deg apart.
    /// let deg = |d: f64| d.to_radians();
    /// let d = Dop::from_az_el([(0.0, deg(90.0)), (0.0, 0.0), (deg(120.0), 0.0), (deg(240.0), 0.0)]).unwrap();
    /// assert!((d.hdop - (4.0f64 / 3.0).sqrt()).abs() < 1e-12);
    /// ```
    ///
    /// # References
    /// Misra and Enge, *Global Positioning System*, 2nd ed., section 6.1.3.
    pub fn from_az_el(az_el_rad: impl IntoIterator<Item = (f64, f64)>) -> Option<Dop> {
        let mut g = Matrix4::<f64>::zeros();
        for (az, el) in az_el_rad {
            let (se, ce) = el.sin_cos();
            let h = Vector4::new(ce * az.sin(), ce * az.cos(), se, 1.0);
            g += h * h.transpose();
        }
        g.try_inverse().map(|q| Dop {
            gdop: q.trace().max(0.0).sqrt(),
            pdop: (q[(0, 0)] + q[(1, 1)] + q[(2, 2)]).max(0.0).sqrt(),
            hdop: (q[(0, 0)] + q[(1, 1)]).max(0.0).sqrt(),
            vdop: q[(2, 2)].max(0.0).sqrt(),
        })
    }
}

/// One epoch's single-point fix.
#[derive(Debug, Clone, PartialEq)]
pub struct SppFix {
    /// Receiver antenna position (m, ECEF).
    pub pos_ecef_m: Vector3<f64>,
    /// Receiver clock bias times c (m), against the first system used (GPS when it is).
    pub clock_bias_m: f64,
    /// Inter-system bias (m): Galileo's receiver clock minus GPS's, when the fix used both
    /// systems (then estimated as a fifth state, as RTKLIB does); `None` otherwise.
    pub isb_m: Option<f64>,
    /// Covariance of (x, y, z, clock bias) (m^2), from the weights.
    pub cov_m2: Matrix4<f64>,
    /// Dilutions of precision.
    pub dop: Dop,
    /// Number of satellites used.
    pub num_sats: usize,
    /// Post-fit pseudo-range residuals (m) of the satellites used.
    pub residuals: Vec<(SatId, f64)>,
    /// Satellites used, in the order of the epoch.
    pub used_sats: Vec<SatId>,
    /// Least-squares iterations taken.
    pub iterations: usize,
    /// Satellites left out by fault detection and exclusion ([`SppConfig::fde`]), in the
    /// order they were excluded; empty when the epoch was valid with every satellite.
    pub excluded_sats: Vec<SatId>,
}

/// Why an epoch has no fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SppError {
    /// Fewer usable satellites than unknowns.
    #[error("{found} usable satellites, need at least {needed} (check the elevation mask and the NAV file's time span)")]
    TooFewSatellites {
        /// Satellites with ephemeris, above the mask and with a pseudo-range.
        found: usize,
        /// Satellites needed: 3 plus one per system used (one clock each), one fewer when a
        /// height constraint supplies a row.
        needed: usize,
    },
    /// The normal equations are singular (degenerate geometry).
    #[error("singular geometry")]
    Singular,
    /// The iteration did not converge; the last iterate is attached.
    #[error("least squares did not converge in {iterations} iterations")]
    NotConverged {
        /// Iterations run.
        iterations: usize,
        /// Last position (m, ECEF).
        last_pos_ecef_m: Vector3<f64>,
    },
    /// GDOP above the configured limit.
    #[error("GDOP {gdop:.1} above the limit {limit:.1}")]
    Gdop {
        /// The fix's GDOP.
        gdop: f64,
        /// The limit.
        limit: f64,
    },
    /// The residuals fail the chi-square test.
    #[error("chi-square test failed: {chi2:.1} > {threshold:.1} with {dof} degrees of freedom")]
    Chi2 {
        /// Sum of squared weighted residuals.
        chi2: f64,
        /// The 99.9 % quantile.
        threshold: f64,
        /// Degrees of freedom.
        dof: usize,
    },
}

/// Satellites coopnav handles in one epoch (GPS and Galileo numbers are at most 32 and 36;
/// a margin for files that number higher).
const MAX_SATS: usize = 96;

/// One satellite prepared for the least squares: state at transmission, pseudo-range,
/// ephemeris URA.
#[derive(Clone, Copy)]
struct Prepared {
    sat: SatId,
    pr_m: f64,
    pos_m: Vector3<f64>,
    clock_s: f64,
    ura_m: f64,
}

/// RTKLIB's URA index values (m): the nominal accuracy RTKLIB gives a broadcast ephemeris
/// from the SV accuracy field (the smallest tabulated value not below it).
const URA_M: [f64; 15] = [
    2.4, 3.4, 4.85, 6.85, 9.65, 13.65, 24.0, 48.0, 96.0, 192.0, 384.0, 768.0, 1536.0, 3072.0,
    6144.0,
];

/// RTKLIB's standard deviation (m) of a Galileo ephemeris with no accurate SISA prediction
/// (`STD_GAL_NAPA`).
const GALILEO_NAPA_M: f64 = 500.0;

/// The URA (m) RTKLIB 2.4.3 weights a broadcast ephemeris with. GPS: the smallest tabulated
/// URA not below the SV accuracy. Galileo: the SISA through RTKLIB's SISA index, which steps
/// by 0.01 m to 0.5 m, 0.02 m to 1 m, 0.04 m to 2 m, and above 2 m counts whole metres in
/// steps of 0.16 m (its `sisa_index` truncates `value - 2` before dividing: 3.12 m becomes
/// index 106, 2.96 m); no prediction (outside 0-6 m) is 500 m.
fn ura_m(eph: &Ephemeris) -> f64 {
    let v = eph.sv_accuracy_m;
    match eph.sat.system {
        System::Gps => URA_M.iter().copied().find(|&u| u >= v).unwrap_or(6144.0),
        System::Galileo => {
            let index = if !(0.0..=6.0).contains(&v) {
                return GALILEO_NAPA_M;
            } else if v <= 0.5 {
                (v / 0.01).trunc()
            } else if v <= 1.0 {
                ((v - 0.5) / 0.02).trunc() + 50.0
            } else if v <= 2.0 {
                ((v - 1.0) / 0.04).trunc() + 75.0
            } else {
                ((v - 2.0).trunc() / 0.16 + 100.0).trunc()
            };
            if index <= 49.0 {
                index * 0.01
            } else if index <= 74.0 {
                0.5 + (index - 50.0) * 0.02
            } else if index <= 99.0 {
                1.0 + (index - 75.0) * 0.04
            } else if index <= 125.0 {
                2.0 + (index - 100.0) * 0.16
            } else {
                GALILEO_NAPA_M
            }
        }
    }
}

/// Satellites needed for a fix: three coordinates plus one clock per system, one fewer with a
/// height constraint.
fn needed_sats(systems: usize, height_constraint: bool) -> usize {
    3 + systems.max(1) - usize::from(height_constraint)
}

/// How many systems the satellites `sats` belong to.
fn system_count(sats: impl IntoIterator<Item = SatId>) -> usize {
    let mut seen = [false; 2];
    for s in sats {
        seen[s.system as usize] = true;
    }
    seen.iter().filter(|&&b| b).count()
}

/// The 99.9 % quantile of the chi-square distribution with `dof` degrees of freedom (RTKLIB's
/// validation level); infinite beyond the table.
pub(crate) fn chi2_threshold(dof: usize) -> f64 {
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    let t = TABLE.get_or_init(|| {
        (1..=MAX_SATS)
            .map(|k| {
                ChiSquared::new(k as f64)
                    .map(|d| d.inverse_cdf(0.999))
                    .unwrap_or(f64::INFINITY)
            })
            .collect()
    });
    t.get(dof.saturating_sub(1))
        .copied()
        .unwrap_or(f64::INFINITY)
}

/// Solves one epoch. `prior` is a starting position (ECEF, m); without it the iteration
/// starts at the Earth's centre, as RTKLIB does for its first epoch.
///
/// Satellites without a valid healthy ephemeris, without a pseudo-range or below the mask
/// are left out. The mask and the atmosphere corrections use the current iterate; while the
/// iterate is far below the surface (the first step from the Earth's centre) every satellite
/// is kept and no correction applied. With [`SppConfig::fde`] an epoch without a valid fix is
/// tried again without its faulty satellites ([`SppFix::excluded_sats`]). Satellites of
/// systems not in [`SppConfig::systems`] are left out.
pub fn solve_epoch(
    epoch: &ObsEpoch,
    nav: &NavData,
    cfg: &SppConfig,
    prior: Option<Vector3<f64>>,
) -> Result<SppFix, SppError> {
    let first = solve_all(epoch, nav, cfg, prior);
    if !cfg.fde || first.is_ok() {
        return first;
    }
    let mut err = first;
    let mut excluded: Vec<SatId> = Vec::new();
    let mut sub = epoch.clone();
    loop {
        // Satellites that take part: a pseudo-range the solver accepts and an ephemeris.
        let candidates: Vec<SatId> = epoch
            .sats
            .iter()
            .filter(|s| cfg.systems.contains(s.sat.system))
            .filter(|s| observation::is_pseudorange(s.pseudorange_m) && !excluded.contains(&s.sat))
            .filter(|s| select_ephemeris(&nav.ephemerides, s.sat, &epoch.time).is_some())
            .map(|s| s.sat)
            .collect();
        let needed = needed_sats(
            system_count(candidates.iter().copied()),
            cfg.height_constraint.is_some(),
        );
        // One more out must leave a redundant satellite for the chi-square test to judge.
        if candidates.len() < needed + 2 {
            return err;
        }
        // (residual RMS, satellite, fix) of the best valid fix; (chi2 / threshold, satellite,
        // error) of the least inconsistent invalid one.
        let mut best_ok: Option<(f64, SatId, SppFix)> = None;
        let mut best_chi2: Option<(f64, SatId, SppError)> = None;
        for &prn in &candidates {
            sub.sats.clear();
            sub.sats.extend(
                epoch
                    .sats
                    .iter()
                    .filter(|s| s.sat != prn && !excluded.contains(&s.sat))
                    .cloned(),
            );
            match solve_all(&sub, nav, cfg, prior) {
                Ok(fix) => {
                    let n = fix.residuals.len().max(1) as f64;
                    let rms = (fix.residuals.iter().map(|(_, v)| v * v).sum::<f64>() / n).sqrt();
                    if best_ok.as_ref().is_none_or(|b| rms < b.0) {
                        best_ok = Some((rms, prn, fix));
                    }
                }
                Err(
                    e @ SppError::Chi2 {
                        chi2, threshold, ..
                    },
                ) => {
                    let r = chi2 / threshold;
                    if best_chi2.as_ref().is_none_or(|b| r < b.0) {
                        best_chi2 = Some((r, prn, e));
                    }
                }
                Err(_) => {}
            }
        }
        if let Some((_, prn, mut fix)) = best_ok {
            excluded.push(prn);
            fix.excluded_sats = excluded;
            return Ok(fix);
        }
        match best_chi2 {
            Some((_, prn, e)) => {
                excluded.push(prn);
                err = Err(e);
            }
            None => return err,
        }
    }
}

/// [`solve_epoch`] with every satellite of the epoch, no exclusion.
fn solve_all(
    epoch: &ObsEpoch,
    nav: &NavData,
    cfg: &SppConfig,
    prior: Option<Vector3<f64>>,
) -> Result<SppFix, SppError> {
    let mut prepared = [None::<Prepared>; MAX_SATS];
    let mut n_prep = 0;
    let selected = epoch
        .sats
        .iter()
        .all(|s| cfg.systems.contains(s.sat.system));
    let filtered;
    let epoch = if selected {
        epoch
    } else {
        let mut e = epoch.clone();
        e.sats.retain(|s| cfg.systems.contains(s.sat.system));
        filtered = e;
        &filtered
    };
    for s in observation::epoch_satellites(epoch, nav).take(MAX_SATS) {
        prepared[n_prep] = Some(Prepared {
            sat: s.eph.sat,
            pr_m: s.pseudorange_m,
            pos_m: s.pos_ecef_m,
            clock_s: s.clock_s,
            ura_m: ura_m(s.eph),
        });
        n_prep += 1;
    }
    let sats = &prepared[..n_prep];
    let mask_rad = cfg.elevation_mask_deg.to_radians();
    let atmosphere = Atmosphere::new(nav, cfg.use_iono, cfg.use_tropo);
    // Position, receiver clock, and the Galileo inter-system bias (held while an iteration
    // uses one system only).
    let mut x = Vector5::zeros();
    if let Some(p) = prior.filter(|p| p.iter().all(|v| v.is_finite())) {
        x.fixed_rows_mut::<3>(0).copy_from(&p);
    }
    let mut used = [false; MAX_SATS];
    let mut resid = [0.0f64; MAX_SATS];
    let mut weight = [0.0f64; MAX_SATS];
    let mut azel = [(0.0f64, 0.0f64); MAX_SATS];
    let mut rows = [Vector4::<f64>::zeros(); MAX_SATS];
    let hc = cfg.height_constraint.is_some();
    for iter in 0..cfg.max_iterations {
        let rr = Vector3::new(x[0], x[1], x[2]);
        let meaningful = rr.norm() > 6.0e6;
        let geo = if meaningful {
            ecef_to_geodetic(&rr)
        } else {
            Geodetic {
                lat_rad: 0.0,
                lon_rad: 0.0,
                height_m: -6.4e6,
            }
        };
        let enu = enu_rows(&geo);
        let mut nv = 0usize;
        let mut has = [false; 2];
        for (k, s) in sats.iter().enumerate() {
            used[k] = false;
            let Some(s) = s else { continue };
            let d = s.pos_m - rr;
            let r = d.norm();
            if r <= 0.0 {
                continue;
            }
            let e = d / r;
            let (az, el) = if meaningful {
                az_el_rad(&enu, &e)
            } else {
                (0.0, std::f64::consts::FRAC_PI_2)
            };
            if el < mask_rad {
                continue;
            }
            // Sagnac: Earth rotation during the signal's travel.
            let rho = r + observation::sagnac_m(&s.pos_m, &rr);
            let (di, dt) = if meaningful {
                atmosphere.delays_m(&geo, az, el, epoch.time.tow_s)
            } else {
                (0.0, 0.0)
            };
            let isb = if s.sat.system == System::Galileo {
                x[4]
            } else {
                0.0
            };
            let v = s.pr_m - (rho + x[3] + isb - C_MPS * s.clock_s + di + dt);
            let var = match cfg.weighting {
                Weighting::Equal { sigma_m } => sigma_m * sigma_m,
                Weighting::Elevation {
                    a_m,
                    b_m,
                    model_terms,
                } => {
                    let sin_el = el.max(5f64.to_radians()).sin();
                    let mut var = a_m * a_m + b_m * b_m / sin_el;
                    if model_terms {
                        var += s.ura_m * s.ura_m + 0.3 * 0.3;
                        if atmosphere.has_iono() {
                            var += (0.5 * di) * (0.5 * di);
                        }
                        if atmosphere.has_tropo() {
                            let t = 0.3 / (el.sin() + 0.1);
                            var += t * t;
                        }
                    }
                    var
                }
            };
            rows[k] = Vector4::new(-e.x, -e.y, -e.z, 1.0);
            used[k] = true;
            has[s.sat.system as usize] = true;
            resid[k] = v;
            weight[k] = 1.0 / var;
            azel[k] = (az, el);
            nv += 1;
        }
        let mut chi2: f64 = (0..n_prep)
            .filter(|&k| used[k])
            .map(|k| resid[k] * resid[k] * weight[k])
            .sum();
        let height_row = match (cfg.height_constraint, meaningful) {
            (Some((h0, sigma)), true) => {
                let up = enu[2];
                let v = h0 - geo.height_m;
                let w = 1.0 / (sigma * sigma);
                chi2 += v * v * w;
                Some((Vector4::new(up.x, up.y, up.z, 0.0), v, w))
            }
            _ => None,
        };
        let nrows = nv + usize::from(height_row.is_some());
        let both = has[0] && has[1];
        let nx = 4 + usize::from(both);
        let needed = needed_sats(usize::from(has[0]) + usize::from(has[1]), hc);
        if nv < needed || (!hc && nrows < nx) {
            return Err(SppError::TooFewSatellites { found: nv, needed });
        }
        if hc && !meaningful && nv < needed + 1 {
            // The constraint needs a position near the surface to linearise about.
            return Err(SppError::TooFewSatellites {
                found: nv,
                needed: needed + 1,
            });
        }
        // One system: the four-state normal equations; two: a fifth column for the Galileo
        // satellites' inter-system bias.
        let (dx, q) = if both {
            let mut hth = Matrix5::<f64>::zeros();
            let mut htv = Vector5::<f64>::zeros();
            for k in (0..n_prep).filter(|&k| used[k]) {
                let r = rows[k];
                let gal = sats[k].is_some_and(|s| s.sat.system == System::Galileo);
                let h = Vector5::new(r[0], r[1], r[2], r[3], if gal { 1.0 } else { 0.0 });
                hth += h * h.transpose() * weight[k];
                htv += h * (resid[k] * weight[k]);
            }
            if let Some((r, v, w)) = height_row {
                let h = Vector5::new(r[0], r[1], r[2], 0.0, 0.0);
                hth += h * h.transpose() * w;
                htv += h * (v * w);
            }
            let q = hth.try_inverse().ok_or(SppError::Singular)?;
            (q * htv, q.fixed_view::<4, 4>(0, 0).into_owned())
        } else {
            let mut hth = Matrix4::<f64>::zeros();
            let mut htv = Vector4::<f64>::zeros();
            for k in (0..n_prep).filter(|&k| used[k]) {
                let h = rows[k];
                hth += h * h.transpose() * weight[k];
                htv += h * (resid[k] * weight[k]);
            }
            if let Some((h, v, w)) = height_row {
                hth += h * h.transpose() * w;
                htv += h * (v * w);
            }
            let q = hth.try_inverse().ok_or(SppError::Singular)?;
            let dx = q * htv;
            (Vector5::new(dx[0], dx[1], dx[2], dx[3], 0.0), q)
        };
        x += dx;
        if dx.norm() < cfg.convergence_m {
            let pos = Vector3::new(x[0], x[1], x[2]);
            let mut residuals = Vec::with_capacity(nv);
            let mut used_sats = Vec::with_capacity(nv);
            let mut used_azel = Vec::with_capacity(nv);
            for k in 0..n_prep {
                if used[k] {
                    let sat = sats[k].map(|s| s.sat).unwrap_or_default();
                    residuals.push((sat, resid[k]));
                    used_sats.push(sat);
                    used_azel.push(azel[k]);
                }
            }
            let dop = Dop::from_az_el(used_azel).unwrap_or(Dop {
                gdop: f64::INFINITY,
                pdop: f64::INFINITY,
                hdop: f64::INFINITY,
                vdop: f64::INFINITY,
            });
            if cfg.chi2_test && nrows > nx {
                let threshold = chi2_threshold(nrows - nx);
                if chi2 > threshold {
                    return Err(SppError::Chi2 {
                        chi2,
                        threshold,
                        dof: nrows - nx,
                    });
                }
            }
            if !(dop.gdop.is_finite() && dop.gdop > 0.0 && dop.gdop <= cfg.max_gdop) {
                return Err(SppError::Gdop {
                    gdop: dop.gdop,
                    limit: cfg.max_gdop,
                });
            }
            return Ok(SppFix {
                pos_ecef_m: pos,
                clock_bias_m: x[3],
                isb_m: both.then_some(x[4]),
                cov_m2: q,
                dop,
                num_sats: nv,
                residuals,
                used_sats,
                iterations: iter + 1,
                excluded_sats: Vec::new(),
            });
        }
        if !x.iter().all(|v| v.is_finite()) {
            return Err(SppError::Singular);
        }
    }
    Err(SppError::NotConverged {
        iterations: cfg.max_iterations,
        last_pos_ecef_m: Vector3::new(x[0], x[1], x[2]),
    })
}

/// A satellite observed in a log for which the navigation data have no ephemeris usable at
/// any of its observation times (what a reader warns about, once per satellite).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingEphemeris {
    /// Satellite.
    pub sat: SatId,
    /// Epochs in which the satellite has a pseudo-range.
    pub epochs: usize,
    /// Whether the navigation data hold some ephemeris of it (then none is healthy and valid
    /// at the observation times); else it is absent from them.
    pub in_nav: bool,
}

impl MissingEphemeris {
    /// Why the satellite is not used, in words (e.g. for a warning line).
    pub fn reason(&self) -> &'static str {
        if self.in_nav {
            "none of its ephemerides is healthy and valid at the observation times"
        } else {
            "the navigation data have no ephemeris of it"
        }
    }
}

/// Which observed satellites of logs can be used with navigation data.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct EphemerisCoverage {
    /// Distinct satellites with a pseudo-range in some epoch.
    pub observed: usize,
    /// Those without an ephemeris usable at any of their epochs, by satellite.
    pub missing: Vec<MissingEphemeris>,
}

/// [`EphemerisCoverage`] counted epoch by epoch (observation files read as a stream).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CoverageCounter {
    /// Per satellite: epochs observed, and whether an ephemeris was usable at one of them.
    seen: std::collections::BTreeMap<SatId, (usize, bool)>,
}

impl CoverageCounter {
    /// Counts the satellites of one epoch.
    pub fn add(&mut self, ep: &ObsEpoch, nav: &NavData) {
        for s in &ep.sats {
            // Counted per file by observation::DroppedPseudoranges.
            if !observation::is_pseudorange(s.pseudorange_m) {
                continue;
            }
            let e = self.seen.entry(s.sat).or_default();
            e.0 += 1;
            if !e.1 {
                e.1 = select_ephemeris(&nav.ephemerides, s.sat, &ep.time).is_some();
            }
        }
    }

    /// Adds the counts of another (e.g. another file's).
    pub fn merge(&mut self, other: CoverageCounter) {
        for (sat, (n, ok)) in other.seen {
            let e = self.seen.entry(sat).or_default();
            e.0 += n;
            e.1 |= ok;
        }
    }

    /// The coverage counted.
    pub fn finish(&self, nav: &NavData) -> EphemerisCoverage {
        EphemerisCoverage {
            observed: self.seen.len(),
            missing: (self.seen.iter())
                .filter(|(_, (_, ok))| !ok)
                .map(|(&sat, &(epochs, _))| MissingEphemeris {
                    sat,
                    epochs,
                    in_nav: nav.ephemerides.iter().any(|e| e.sat == sat),
                })
                .collect(),
        }
    }
}

impl EphemerisCoverage {
    /// Checks every observed satellite of `logs` against `nav` (the ephemeris selection of
    /// [`solve_epoch`]: healthy and within the fit interval; pseudo-ranges as it accepts them).
    pub fn of<'a>(logs: impl IntoIterator<Item = &'a ObsLog>, nav: &NavData) -> Self {
        let mut c = CoverageCounter::default();
        for log in logs {
            for ep in &log.epochs {
                c.add(ep, nav);
            }
        }
        c.finish(nav)
    }

    /// Whether satellites are observed and none of them can be used: nothing can be solved.
    pub fn none_usable(&self) -> bool {
        self.observed > 0 && self.missing.len() == self.observed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::GpsTime;
    use crate::gnss::SatObs;
    use crate::testkit::constellation;

    /// Pseudo-ranges for a static receiver from the exact forward model
    /// ([`observation::light_time_geometry`]). As in a real receiver, the time tag `t` carries
    /// the clock error: the signal arrives at the true time `t - clock_m / c`.
    fn epoch(nav: &NavData, rx: &Vector3<f64>, t: GpsTime, clock_m: f64) -> ObsEpoch {
        let t_true = t.add_s(-clock_m / C_MPS);
        let up = enu_rows(&ecef_to_geodetic(rx))[2];
        let mut sats = Vec::new();
        for e in &nav.ephemerides {
            let (s, rho, _) = observation::light_time_geometry(e, &t_true, rx);
            if up.dot(&(s.pos_m - rx).normalize()) < 0.3 {
                continue;
            }
            sats.push(SatObs {
                sat: e.sat,
                pseudorange_m: rho + clock_m - C_MPS * s.clock_s,
                doppler_hz: None,
                snr_dbhz: None,
            });
        }
        ObsEpoch {
            time: t,
            flag: 0,
            sats,
        }
    }

    #[test]
    fn recovers_a_static_receiver_from_exact_pseudo_ranges() {
        let t = GpsTime::new(2300, 345_600.0);
        let nav = crate::testkit::constellation(t);
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0).to_ecef();
        let cfg = SppConfig {
            use_iono: false,
            use_tropo: false,
            elevation_mask_deg: 0.0,
            ..Default::default()
        };
        for dt in [0.0, 600.0, 1800.0] {
            let ep = epoch(&nav, &rx, t.add_s(dt), 1234.5);
            assert!(ep.sats.len() >= 5, "{} satellites", ep.sats.len());
            let fix = solve_epoch(&ep, &nav, &cfg, None).unwrap();
            assert!(
                (fix.pos_ecef_m - rx).norm() < 1e-3,
                "{}",
                (fix.pos_ecef_m - rx).norm()
            );
            assert!((fix.clock_bias_m - 1234.5).abs() < 1e-3);
            assert!(fix.dop.gdop >= fix.dop.pdop && fix.dop.pdop >= fix.dop.hdop);
            assert!(fix.residuals.iter().all(|(_, r)| r.abs() < 1e-3));
        }
    }

    /// GPS + Galileo with a Galileo-minus-GPS receiver clock offset: the fix estimates it as
    /// the fifth state and recovers the receiver; `systems` GPS or Galileo alone give the same
    /// receiver with one clock each.
    #[test]
    fn recovers_the_inter_system_bias_of_a_gps_galileo_receiver() {
        let t = GpsTime::new(2300, 345_600.0);
        let mut nav = crate::testkit::constellation(t);
        (nav.ephemerides).extend(crate::gnss::emulator::constellation::synthetic_galileo(
            &t, &t,
        ));
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0).to_ecef();
        let (clock_m, isb_m) = (1234.5, -17.25);
        let t_true = t.add_s(-clock_m / C_MPS);
        let up = enu_rows(&ecef_to_geodetic(&rx))[2];
        let mut sats = Vec::new();
        for sys in [System::Gps, System::Galileo] {
            for prn in 1..=24 {
                let sat = SatId { system: sys, prn };
                let e = select_ephemeris(&nav.ephemerides, sat, &t).unwrap();
                let (st, rho, _) = observation::light_time_geometry(e, &t_true, &rx);
                if up.dot(&(st.pos_m - rx).normalize()) < 0.3 {
                    continue;
                }
                let b = if sys == System::Galileo { isb_m } else { 0.0 };
                sats.push(SatObs {
                    sat,
                    pseudorange_m: rho + clock_m + b - C_MPS * st.clock_s,
                    doppler_hz: None,
                    snr_dbhz: None,
                });
            }
        }
        let ep = ObsEpoch {
            time: t,
            flag: 0,
            sats,
        };
        let n_gal = ep
            .sats
            .iter()
            .filter(|s| s.sat.system == System::Galileo)
            .count();
        assert!(n_gal >= 4 && ep.sats.len() - n_gal >= 4, "{n_gal}");
        // Galileo alone is a few satellites in a poor geometry: no GDOP limit here.
        let cfg = SppConfig {
            use_iono: false,
            use_tropo: false,
            elevation_mask_deg: 0.0,
            max_gdop: 1e3,
            ..Default::default()
        };
        let fix = solve_epoch(&ep, &nav, &cfg, None).unwrap();
        assert!(
            (fix.pos_ecef_m - rx).norm() < 1e-3,
            "{}",
            (fix.pos_ecef_m - rx).norm()
        );
        assert!((fix.clock_bias_m - clock_m).abs() < 1e-3);
        assert!((fix.isb_m.unwrap() - isb_m).abs() < 1e-3, "{:?}", fix.isb_m);
        assert_eq!(fix.num_sats, ep.sats.len());
        for (systems, clock) in [
            (Systems::GPS, clock_m),
            (
                Systems {
                    gps: false,
                    galileo: true,
                },
                clock_m + isb_m,
            ),
        ] {
            let one = solve_epoch(&ep, &nav, &SppConfig { systems, ..cfg }, None).unwrap();
            assert!((one.pos_ecef_m - rx).norm() < 1e-3);
            assert!((one.clock_bias_m - clock).abs() < 1e-3);
            assert_eq!(one.isb_m, None);
            assert!(one.used_sats.iter().all(|s| systems.contains(s.system)));
        }
    }

    /// RTKLIB 2.4.3's URA of a Galileo SISA (its `sisa_index` truncates above 2 m) and of a GPS
    /// SV accuracy.
    #[test]
    fn ura_follows_rtklib_for_gps_and_galileo() {
        let e = |system, v| Ephemeris {
            sat: SatId { system, prn: 1 },
            sv_accuracy_m: v,
            ..Default::default()
        };
        assert_eq!(ura_m(&e(System::Gps, 2.0)), 2.4);
        assert_eq!(ura_m(&e(System::Gps, 2.8)), 3.4);
        let g = |v| ura_m(&e(System::Galileo, v));
        assert!((g(3.12) - 2.96).abs() < 1e-12, "{}", g(3.12));
        assert!((g(2.5) - 2.0).abs() < 1e-12);
        assert!((g(0.3) - 0.3).abs() < 1e-12);
        assert_eq!(g(-1.0), 500.0);
        assert_eq!(g(7.0), 500.0);
    }

    #[test]
    fn height_constraint_pulls_height_to_the_given_value() {
        let t = GpsTime::new(2300, 345_600.0);
        let nav = crate::testkit::constellation(t);
        let g = Geodetic::from_degrees(48.1, 11.6, 520.0);
        let rx = g.to_ecef();
        let mut ep = epoch(&nav, &rx, t, 0.0);
        // A common 5 m error on every range moves the free solution's height and clock.
        for s in &mut ep.sats {
            s.pseudorange_m += 5.0;
        }
        let free = SppConfig {
            use_iono: false,
            use_tropo: false,
            elevation_mask_deg: 0.0,
            chi2_test: false,
            ..Default::default()
        };
        let fixed = SppConfig {
            height_constraint: Some((520.0, 0.01)),
            ..free
        };
        let f = solve_epoch(&ep, &nav, &fixed, Some(rx)).unwrap();
        let h = ecef_to_geodetic(&f.pos_ecef_m).height_m;
        assert!((h - 520.0).abs() < 0.02, "{h}");
        assert!(solve_epoch(&ep, &nav, &free, None).is_ok());
    }

    /// A gross pseudo-range (1e9 m) made the epoch fail; fault detection and exclusion leaves
    /// that satellite out and recovers the receiver (RTKLIB's RAIM FDE does the same).
    #[test]
    fn a_gross_pseudo_range_is_excluded() {
        let t = GpsTime::new(2300, 345_600.0);
        let nav = constellation(t);
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0).to_ecef();
        let cfg = SppConfig {
            use_iono: false,
            use_tropo: false,
            elevation_mask_deg: 0.0,
            weighting: Weighting::Equal { sigma_m: 1.0 },
            ..Default::default()
        };
        let mut ep = epoch(&nav, &rx, t, 100.0);
        assert!(ep.sats.len() >= 6, "{} satellites", ep.sats.len());
        let victim = ep.sats[2].sat;
        ep.sats[2].pseudorange_m += 1e9;
        assert!(solve_epoch(&ep, &nav, &SppConfig { fde: false, ..cfg }, None).is_err());
        let fix = solve_epoch(&ep, &nav, &cfg, None).unwrap();
        assert_eq!(fix.excluded_sats, [victim]);
        assert!(!fix.used_sats.contains(&victim));
        assert!((fix.pos_ecef_m - rx).norm() < 1e-3);
        // Two faults: both go, one after the other, while a redundant satellite remains.
        if ep.sats.len() >= 7 {
            let second = ep.sats[4].sat;
            ep.sats[4].pseudorange_m -= 5e3;
            let fix = solve_epoch(&ep, &nav, &cfg, None).unwrap();
            let mut ex = fix.excluded_sats.clone();
            ex.sort_unstable();
            let mut want = vec![victim, second];
            want.sort_unstable();
            assert_eq!(ex, want);
        }
    }

    #[test]
    fn too_few_satellites_is_an_error_not_a_panic() {
        let t = GpsTime::new(2300, 345_600.0);
        let nav = crate::testkit::constellation(t);
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0).to_ecef();
        let mut ep = epoch(&nav, &rx, t, 0.0);
        ep.sats.truncate(3);
        assert!(matches!(
            solve_epoch(&ep, &nav, &SppConfig::default(), None),
            Err(SppError::TooFewSatellites { .. })
        ));
    }
}
