//! The pseudo-range measurement model in net coordinates, linearised per vehicle and epoch.
//!
//! The antenna's ECEF position as a function of net (x, y) (height from the map) is replaced by
//! its tangent map p(x, y) = p0 + J [x - x0, y - y0] around a reference point. Over the tens of
//! metres a filter moves within one epoch the neglected curvature is below 1e-5 m, so every
//! particle evaluates exact ranges to this plane with a few flops and no projection call.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::input::{Measurement, VehicleEpoch};
use super::EstimateError;
use crate::frames::NetProjection;
use crate::gnss::{observation, SatId, System, C_MPS, OMEGA_E_DOT_RAD_S};
use nalgebra::{Matrix3, Matrix3x2, SMatrix, SVector, Vector3};

/// One satellite as one vehicle sees it at one epoch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatGeom {
    /// The satellite.
    pub sat: SatId,
    /// Satellite position (ECEF of the transmission time) (m).
    pub sat_m: Vector3<f64>,
    /// Corrected pseudo-range (m): range + receiver clock + C^j + noise.
    pub rho_m: f64,
    /// Satellite velocity (ECEF of reception) (m/s).
    pub sat_vel_mps: Vector3<f64>,
    /// Pseudo-range rate from the Doppler (m/s): range rate + receiver clock drift + noise
    /// ([`Measurement::range_rate_mps`]).
    pub rate_mps: Option<f64>,
}

impl SatGeom {
    /// The coefficient of the receiver's inter-system bias (Galileo minus GPS) in this
    /// pseudo-range: 1 for Galileo, 0 for GPS.
    #[inline]
    pub fn isb_column(&self) -> f64 {
        f64::from(u8::from(self.sat.system == System::Galileo))
    }
}

/// A vehicle's linearised measurement model at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleGeometry {
    /// Reference point in net coordinates (m).
    pub xy0: [f64; 2],
    /// Height used (m).
    pub z_m: f64,
    /// ECEF position of the reference point (m).
    pub p0: Vector3<f64>,
    /// dECEF / d(x, y).
    pub jac: Matrix3x2<f64>,
    /// The satellites used.
    pub sats: Vec<SatGeom>,
}

/// Whether satellites of both GPS and Galileo are among `sats`: a fix then has a fourth
/// unknown, the inter-system bias.
pub fn both_systems(sats: &[SatGeom]) -> bool {
    let gal = sats
        .iter()
        .filter(|s| s.sat.system == System::Galileo)
        .count();
    gal > 0 && gal < sats.len()
}

impl VehicleGeometry {
    /// Builds the model at `xy0` with height `z_m`, keeping satellites above the mask.
    pub fn new(
        proj: &NetProjection,
        xy0: [f64; 2],
        z_m: f64,
        ve: &VehicleEpoch,
        elevation_mask_rad: f64,
    ) -> VehicleGeometry {
        let net = [xy0[0], xy0[1], z_m];
        let sats = ve
            .meas
            .iter()
            .filter(|m| m.elevation_rad >= elevation_mask_rad)
            .filter(|m| {
                m.corrected_m().is_finite() && m.sat_pos_ecef_m.iter().all(|v| v.is_finite())
            })
            .map(|m: &Measurement| SatGeom {
                sat: m.sat,
                sat_m: m.sat_pos_ecef_m,
                rho_m: m.corrected_m(),
                sat_vel_mps: m.sat_vel_ecef_mps,
                rate_mps: m.range_rate_mps.filter(|r| r.is_finite()),
            })
            .collect();
        VehicleGeometry {
            xy0,
            z_m,
            p0: proj.net_to_ecef(net),
            jac: proj.ecef_jacobian_xy(net),
            sats,
        }
    }

    /// ECEF position of net point (x, y) on the tangent map.
    #[inline]
    pub fn ecef(&self, x: f64, y: f64) -> Vector3<f64> {
        self.p0 + self.jac * nalgebra::Vector2::new(x - self.xy0[0], y - self.xy0[1])
    }

    /// Geometric range to satellite `k` (Sagnac included, [`observation::range_m`]) and its
    /// derivatives d/dx, d/dy.
    #[inline]
    pub fn range_and_grad(&self, k: usize, p: &Vector3<f64>) -> (f64, f64, f64) {
        let s = &self.sats[k].sat_m;
        let d = p - s;
        let r = d.norm();
        let u = d / r + observation::sagnac_gradient(s);
        let g = u.transpose() * self.jac;
        (r + observation::sagnac_m(s, p), g[0], g[1])
    }
}

/// A single-receiver fix with the height from the map: (x, y, clock) and its covariance.
#[derive(Debug, Clone, PartialEq)]
pub struct Fix {
    /// Net x, y (m).
    pub xy: [f64; 2],
    /// Receiver clock (m).
    pub clock_m: f64,
    /// Covariance of (x, y, clock) for unit pseudo-range variance: (H^T H)^-1.
    pub cofactor: Matrix3<f64>,
    /// The receiver's inter-system bias (Galileo minus GPS), a fourth unknown of a fix with
    /// satellites of both systems; `None` with one system.
    pub isb: Option<FixIsb>,
    /// Post-fit residuals per satellite (m), in the order of the geometry's satellites.
    pub residuals_m: Vec<f64>,
    /// The geometry at the fix.
    pub geom: VehicleGeometry,
    /// PRNs that fault detection left out of the solution ([`crate::estimate::single::fix`]),
    /// in the order excluded; empty for a plain fix. `geom` and `residuals_m` still hold every
    /// satellite above the mask (an excluded one with its large residual), as the filters
    /// seeded from the fix expect.
    pub excluded_prns: Vec<SatId>,
}

/// The inter-system bias of a [`Fix`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixIsb {
    /// Estimate (m).
    pub m: f64,
    /// Its covariances with (x, y, clock) and its variance, for unit pseudo-range variance:
    /// the last row of (H^T H)^-1.
    pub cofactor: [f64; 4],
}

/// The geometry of `ve` at net point `xy` (height from `height`, satellites above the mask)
/// and the residual of each of its satellites for receiver clock `clock_m` (plus `isb_m` for
/// Galileo), `common_m(sat)` subtracted first.
#[allow(clippy::too_many_arguments)]
pub fn geometry_at(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    xy: [f64; 2],
    height: &dyn Fn([f64; 2]) -> f64,
    elevation_mask_rad: f64,
    clock_m: f64,
    isb_m: f64,
    common_m: &dyn Fn(SatId) -> f64,
) -> (VehicleGeometry, Vec<f64>) {
    let g = VehicleGeometry::new(proj, xy, height(xy), ve, elevation_mask_rad);
    let residuals_m = (0..g.sats.len())
        .map(|k| {
            let (r, _, _) = g.range_and_grad(k, &g.p0);
            let clock = match g.sats[k].isb_column() != 0.0 {
                true => clock_m + isb_m,
                false => clock_m,
            };
            g.sats[k].rho_m - common_m(g.sats[k].sat) - (r + clock)
        })
        .collect();
    (g, residuals_m)
}

/// Largest horizontal dilution of precision of a fix: beyond it metre-level pseudo-range
/// errors move the fix by hundreds of metres or more (three satellites close together in the
/// sky, as a street canyon leaves them), and a filter seeded from it starts anywhere.
pub const MAX_HDOP: f64 = 50.0;

/// Least-squares fix of (x, y, clock) with the height from `height(x, y)`, starting at `xy0`.
/// A fix with a horizontal dilution of precision above [`MAX_HDOP`] is
/// [`EstimateError::BadGeometry`].
/// `common_m(prn)` is subtracted from each pseudo-range first (0 for a plain fix).
pub fn solve_fix(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    xy0: [f64; 2],
    height: &dyn Fn([f64; 2]) -> f64,
    elevation_mask_rad: f64,
    common_m: &dyn Fn(SatId) -> f64,
) -> Result<Fix, EstimateError> {
    let used = |system: System| {
        (ve.meas.iter()).any(|m| {
            m.sat.system == system
                && m.elevation_rad >= elevation_mask_rad
                && m.corrected_m().is_finite()
                && m.sat_pos_ecef_m.iter().all(|v| v.is_finite())
        })
    };
    if used(System::Galileo) && used(System::Gps) {
        solve_fix_n::<4>(proj, ve, xy0, height, elevation_mask_rad, common_m)
    } else {
        solve_fix_n::<3>(proj, ve, xy0, height, elevation_mask_rad, common_m)
    }
}

/// The normal equations of one Gauss-Newton step of the fix model with `N` unknowns ((x, y,
/// clock), and the inter-system bias for `N` = 4) at `g`'s reference point: (H^T H, H^T v),
/// where row k of H is (d/dx, d/dy, 1, and for `N` = 4 [`SatGeom::isb_column`]) and v_k is
/// satellite k's pseudo-range less `common_m(sat)`, its range and the receiver clock `clock_m`
/// (plus `isb_m` for Galileo when `N` = 4). `row(h, v)` is given each row, in the order of the
/// geometry's satellites.
pub(crate) fn fix_normal_equations<const N: usize>(
    g: &VehicleGeometry,
    clock_m: f64,
    isb_m: f64,
    common_m: &dyn Fn(SatId) -> f64,
    mut row: impl FnMut(&SVector<f64, N>, f64),
) -> (SMatrix<f64, N, N>, SVector<f64, N>) {
    let p = g.p0;
    let mut hth = SMatrix::<f64, N, N>::zeros();
    let mut htv = SVector::<f64, N>::zeros();
    for k in 0..g.sats.len() {
        let (r, gx, gy) = g.range_and_grad(k, &p);
        let col = g.sats[k].isb_column();
        let rx_clock = if N > 3 && col != 0.0 {
            clock_m + isb_m
        } else {
            clock_m
        };
        let v = g.sats[k].rho_m - common_m(g.sats[k].sat) - (r + rx_clock);
        let mut h = SVector::<f64, N>::zeros();
        h[0] = gx;
        h[1] = gy;
        h[2] = 1.0;
        if N > 3 {
            h[3] = col;
        }
        hth += h * h.transpose();
        htv += h * v;
        row(&h, v);
    }
    (hth, htv)
}

/// [`solve_fix`] with `N` unknowns: (x, y, clock), and the inter-system bias for `N` = 4.
fn solve_fix_n<const N: usize>(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    xy0: [f64; 2],
    height: &dyn Fn([f64; 2]) -> f64,
    elevation_mask_rad: f64,
    common_m: &dyn Fn(SatId) -> f64,
) -> Result<Fix, EstimateError> {
    let mut xy = xy0;
    let mut clock = 0.0;
    let mut isb = 0.0;
    let mut last = None;
    for iter in 0..12 {
        let g = VehicleGeometry::new(proj, xy, height(xy), ve, elevation_mask_rad);
        let n = g.sats.len();
        if n < N {
            return Err(EstimateError::TooFewSatellites {
                vehicle: ve.id.clone(),
                found: n,
                needed: N,
            });
        }
        let (hth, htr) = fix_normal_equations::<N>(&g, clock, isb, common_m, |_, _| {});
        let Some(inv) = hth.try_inverse() else {
            return Err(EstimateError::BadGeometry {
                vehicle: ve.id.clone(),
            });
        };
        let dx = inv * htr;
        xy = [xy[0] + dx[0], xy[1] + dx[1]];
        clock += dx[2];
        if N > 3 {
            isb += dx[3];
        }
        let small = dx.norm() < 1e-4;
        last = Some(inv);
        if small && iter > 0 {
            break;
        }
    }
    let inv = last.expect("at least one iteration");
    let isb = (N > 3).then(|| FixIsb {
        m: isb,
        cofactor: [inv[(3, 0)], inv[(3, 1)], inv[(3, 2)], inv[(3, 3)]],
    });
    let isb_m = isb.map_or(0.0, |i| i.m);
    let (g, residuals_m) = geometry_at(
        proj,
        ve,
        xy,
        height,
        elevation_mask_rad,
        clock,
        isb_m,
        common_m,
    );
    let hdop = (inv[(0, 0)] + inv[(1, 1)]).sqrt();
    if !(xy[0].is_finite()
        && xy[1].is_finite()
        && clock.is_finite()
        && isb_m.is_finite()
        && hdop <= MAX_HDOP)
    {
        return Err(EstimateError::BadGeometry {
            vehicle: ve.id.clone(),
        });
    }
    Ok(Fix {
        xy,
        clock_m: clock,
        cofactor: inv.fixed_view::<3, 3>(0, 0).into_owned(),
        isb,
        residuals_m,
        geom: g,
        excluded_prns: Vec::new(),
    })
}

/// A vehicle's net velocity and receiver clock drift from its Doppler measurements at one
/// epoch (GPS L1 / Galileo E1 `D1C`): the least-squares solution of
/// `rate_k + u_k . v_sat_k = g_k . (vx, vy) + d` over the satellites with a Doppler, where
/// `u_k` is the unit vector from satellite `k` to the receiver and `g_k` the range's gradient
/// in net coordinates ([`VehicleGeometry::range_and_grad`]). The vertical velocity is taken as
/// zero, as the filters' state has none.
///
/// The model is linear in (vx, vy, d), and the line of sight moves by microradians over the
/// metres a position estimate is off, so one fix per vehicle and epoch, at the reference point,
/// serves every particle: a Kalman update with this fix as a 3-D measurement gives the same
/// posterior as the satellites' Doppler rows one by one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityFix {
    /// Net vx, vy (m/s) and the receiver clock drift (m/s).
    pub mean: Vector3<f64>,
    /// Its covariance (m^2/s^2).
    pub cov: Matrix3<f64>,
    /// Satellites in the solution.
    pub used: u32,
}

/// False-alarm probability of the velocity fix's fault detection.
pub const DOPPLER_FALSE_ALARM: f64 = 1e-3;

/// Fewest Dopplers a [`VelocityFix`] is made from: three unknowns and one redundant row, so
/// that a faulty Doppler can be seen.
pub const MIN_DOPPLERS: usize = 4;

/// The chi-square quantile `p` for `dof` degrees of freedom, cached per (dof, p): the
/// inversion is iterative and a filter asks for the same few values every epoch.
fn chi2_quantile(dof: usize, p: f64) -> f64 {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    use std::sync::Mutex;
    static CACHE: Mutex<Vec<(usize, u64, f64)>> = Mutex::new(Vec::new());
    let key = p.to_bits();
    if let Ok(c) = CACHE.lock() {
        if let Some(&(_, _, q)) = c.iter().find(|&&(d, k, _)| d == dof && k == key) {
            return q;
        }
    }
    let q = ChiSquared::new(dof as f64)
        .map(|c| c.inverse_cdf(p))
        .unwrap_or(f64::INFINITY);
    if let Ok(mut c) = CACHE.lock() {
        c.push((dof, key, q));
    }
    q
}

impl VehicleGeometry {
    /// The Doppler velocity fix at the reference point with Doppler noise `sigma_mps` per
    /// satellite, or `None` with fewer than [`MIN_DOPPLERS`] Dopplers. Fault detection as in
    /// receiver autonomous integrity monitoring: while the residuals' sum of squares exceeds
    /// the chi-square quantile `1 - false_alarm` for its degrees of freedom, the satellite
    /// with the largest residual is left out; `None` when fewer than [`MIN_DOPPLERS`] remain.
    pub fn velocity_fix(&self, sigma_mps: f64, false_alarm: f64) -> Option<VelocityFix> {
        let var = sigma_mps * sigma_mps;
        let p = self.p0;
        // (h, z) per satellite with a Doppler.
        let mut rows: Vec<(Vector3<f64>, f64)> = Vec::with_capacity(self.sats.len());
        for (k, s) in self.sats.iter().enumerate() {
            let Some(rate) = s.rate_mps else { continue };
            let (_, gx, gy) = self.range_and_grad(k, &p);
            // The line of sight in the frame of reception, where the velocity is.
            let (sn, cs) = (OMEGA_E_DOT_RAD_S * (p - s.sat_m).norm() / C_MPS).sin_cos();
            let sat = Vector3::new(
                cs * s.sat_m.x + sn * s.sat_m.y,
                -sn * s.sat_m.x + cs * s.sat_m.y,
                s.sat_m.z,
            );
            let u = (p - sat).normalize();
            rows.push((Vector3::new(gx, gy, 1.0), rate + u.dot(&s.sat_vel_mps)));
        }
        loop {
            let n = rows.len();
            if n < MIN_DOPPLERS || var.is_nan() || var <= 0.0 {
                return None;
            }
            let mut hth = Matrix3::<f64>::zeros();
            let mut htz = Vector3::<f64>::zeros();
            for (h, z) in &rows {
                hth += h * h.transpose();
                htz += h * *z;
            }
            let inv = hth.try_inverse()?;
            let mean = inv * htz;
            let (mut ssr, mut worst) = (0.0, (0usize, 0.0f64));
            for (k, (h, z)) in rows.iter().enumerate() {
                let r = z - h.dot(&mean);
                ssr += r * r;
                if r.abs() > worst.1 {
                    worst = (k, r.abs());
                }
            }
            if ssr / var <= chi2_quantile(n - 3, 1.0 - false_alarm) {
                let fix = VelocityFix {
                    mean,
                    cov: inv * var,
                    used: n as u32,
                };
                return (mean.iter().all(|v| v.is_finite())).then_some(fix);
            }
            rows.swap_remove(worst.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::input::{Measurement, VehicleEpoch};
    use crate::frames::NetLocation;

    fn meas(prn: u8, sat: Vector3<f64>, rx: &Vector3<f64>) -> Measurement {
        Measurement {
            sat: SatId::gps(prn),
            pseudorange_m: observation::range_m(&sat, rx),
            sat_pos_ecef_m: sat,
            sat_clock_s: 0.0,
            iono_m: 0.0,
            tropo_m: 0.0,
            elevation_rad: 1.0,
            sat_vel_ecef_mps: Vector3::zeros(),
            range_rate_mps: None,
            snr_dbhz: None,
        }
    }

    /// Three satellites, two of them 2 km apart in the sky: the fix is exact but its
    /// horizontal dilution of precision is in the thousands, and it is refused; with the
    /// second one moved across the sky the same pseudo-ranges give a fix.
    #[test]
    fn a_fix_with_a_huge_dilution_of_precision_is_bad_geometry() {
        let loc = NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        };
        let proj = NetProjection::from_location(&loc, None).unwrap();
        let rx = proj.net_to_ecef([0.0, 0.0, 0.0]);
        let up = rx.normalize();
        let east = Vector3::z().cross(&up).normalize();
        let north = up.cross(&east);
        let sat = |e: f64, n: f64| rx + (up * 20e6 + east * e + north * n);
        let ve = |b: Vector3<f64>| VehicleEpoch {
            id: "car".into(),
            meas: vec![
                meas(1, sat(10e6, 0.0), &rx),
                meas(2, b, &rx),
                meas(3, sat(-5e6, 8e6), &rx),
            ],
        };
        let h = |_: [f64; 2]| 0.0;
        let close = ve(sat(10e6, 2e3));
        let e = solve_fix(&proj, &close, [30.0, -20.0], &h, 0.0, &|_| 0.0).unwrap_err();
        assert!(matches!(e, EstimateError::BadGeometry { .. }), "{e:?}");
        let spread = ve(sat(-5e6, -8e6));
        let f = solve_fix(&proj, &spread, [30.0, -20.0], &h, 0.0, &|_| 0.0).unwrap();
        assert!(f.xy[0].hypot(f.xy[1]) < 1e-3, "{:?}", f.xy);
        assert!((f.cofactor[(0, 0)] + f.cofactor[(1, 1)]).sqrt() <= MAX_HDOP);
    }
}
