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
use crate::gnss::observation;
use nalgebra::{Matrix3, Matrix3x2, Vector3};

/// One satellite as one vehicle sees it at one epoch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatGeom {
    /// PRN.
    pub prn: u8,
    /// Satellite position (ECEF of the transmission time) (m).
    pub sat_m: Vector3<f64>,
    /// Corrected pseudo-range (m): range + receiver clock + C^j + noise.
    pub rho_m: f64,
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
                prn: m.prn,
                sat_m: m.sat_pos_ecef_m,
                rho_m: m.corrected_m(),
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
    /// Post-fit residuals per satellite (m), in the order of the geometry's satellites.
    pub residuals_m: Vec<f64>,
    /// The geometry at the fix.
    pub geom: VehicleGeometry,
    /// PRNs that fault detection left out of the solution ([`crate::estimate::single::fix`]),
    /// in the order excluded; empty for a plain fix. `geom` and `residuals_m` still hold every
    /// satellite above the mask (an excluded one with its large residual), as the filters
    /// seeded from the fix expect.
    pub excluded_prns: Vec<u8>,
}

/// The geometry of `ve` at net point `xy` (height from `height`, satellites above the mask)
/// and the residual of each of its satellites for receiver clock `clock_m`, `common_m(prn)`
/// subtracted first.
pub fn geometry_at(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    xy: [f64; 2],
    height: &dyn Fn([f64; 2]) -> f64,
    elevation_mask_rad: f64,
    clock_m: f64,
    common_m: &dyn Fn(u8) -> f64,
) -> (VehicleGeometry, Vec<f64>) {
    let g = VehicleGeometry::new(proj, xy, height(xy), ve, elevation_mask_rad);
    let residuals_m = (0..g.sats.len())
        .map(|k| {
            let (r, _, _) = g.range_and_grad(k, &g.p0);
            g.sats[k].rho_m - common_m(g.sats[k].prn) - (r + clock_m)
        })
        .collect();
    (g, residuals_m)
}

/// Least-squares fix of (x, y, clock) with the height from `height(x, y)`, starting at `xy0`.
/// `common_m(prn)` is subtracted from each pseudo-range first (0 for a plain fix).
pub fn solve_fix(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    xy0: [f64; 2],
    height: &dyn Fn([f64; 2]) -> f64,
    elevation_mask_rad: f64,
    common_m: &dyn Fn(u8) -> f64,
) -> Result<Fix, EstimateError> {
    let mut xy = xy0;
    let mut clock = 0.0;
    let mut last = None;
    for iter in 0..12 {
        let g = VehicleGeometry::new(proj, xy, height(xy), ve, elevation_mask_rad);
        let n = g.sats.len();
        if n < 3 {
            return Err(EstimateError::TooFewSatellites {
                vehicle: ve.id.clone(),
                found: n,
                needed: 3,
            });
        }
        let p = g.p0;
        let mut hth = Matrix3::<f64>::zeros();
        let mut htr = Vector3::<f64>::zeros();
        let mut res = Vec::with_capacity(n);
        for k in 0..n {
            let (r, gx, gy) = g.range_and_grad(k, &p);
            let v = g.sats[k].rho_m - common_m(g.sats[k].prn) - (r + clock);
            let h = Vector3::new(gx, gy, 1.0);
            hth += h * h.transpose();
            htr += h * v;
            res.push(v);
        }
        let Some(inv) = hth.try_inverse() else {
            return Err(EstimateError::BadGeometry {
                vehicle: ve.id.clone(),
            });
        };
        let dx = inv * htr;
        xy = [xy[0] + dx[0], xy[1] + dx[1]];
        clock += dx[2];
        let small = dx.norm() < 1e-4;
        last = Some((inv, g));
        if small && iter > 0 {
            break;
        }
    }
    let (inv, _) = last.expect("at least one iteration");
    let (g, residuals_m) = geometry_at(proj, ve, xy, height, elevation_mask_rad, clock, common_m);
    if !(xy[0].is_finite() && xy[1].is_finite() && clock.is_finite()) {
        return Err(EstimateError::BadGeometry {
            vehicle: ve.id.clone(),
        });
    }
    Ok(Fix {
        xy,
        clock_m: clock,
        cofactor: inv,
        residuals_m,
        geom: g,
        excluded_prns: Vec::new(),
    })
}
