//! The diagnostics GNSS users read, per vehicle and epoch: every satellite's pseudo-range
//! residual against the reported estimate, whether the estimator used or rejected it, its
//! azimuth, elevation and C/N0, the dilutions of precision and the satellite counts.
//!
//! The estimators decide what is used (the `spp` fix's fault exclusion, the RBPF's chi-square
//! gate); this module turns their decision and the estimate into one [`EpochDiagnostics`]
//! ([`diagnose`]), with no I/O. They are computed only when the estimator's sink asks for them
//! ([`super::Sink::wants_diagnostics`]), so a run without them pays nothing.
//!
//! # Definitions
//! - **Residual** (m): the corrected pseudo-range (satellite clock, Klobuchar and
//!   Saastamoinen applied, [`super::Measurement::corrected_m`]) minus the geometric range
//!   from the estimate's position (Sagnac included), its receiver clock and the method's
//!   common-bias estimate of the satellite (0 for methods without): measured minus modelled, as
//!   RTKLIB's `resp`. For `spp` it is the fix's post-fit residual.
//! - **Used share**: the share of the estimate that used the pseudo-range, in [0, 1]: 1 or 0
//!   for the single-receiver methods; for the particle filters, the weight share of the
//!   particles whose gate accepted it (1 where the vehicle was (re-)initialised from its fix
//!   at this epoch and no gate ran, except the satellites that fix excluded).
//! - **Status**: `masked` below the elevation mask (as the estimator judged it, from the
//!   group's approximate position), else `used` with a used share of at least 1/2, else
//!   `rejected`.
//! - **Azimuth, elevation**: at the estimate's position (degrees; azimuth clockwise from
//!   north).
//! - **DOP**: [`Dop::from_az_el`] of the used satellites at the estimate (four states: east,
//!   north, up, clock; unit weights), RTKLIB's definition (`dops()` in `src/rtkcmn.c`): no
//!   inter-system bias column when both systems are used, so the values compare with RTKLIB's
//!   and with GPS-only runs; `None` with fewer than four or a singular geometry. The
//!   estimators' own fixes take the height from the map (three states), whose HDOP
//!   ([`super::geom::MAX_HDOP`]) is smaller.
use super::input::VehicleEpoch;
use super::VehicleEstimate;
use crate::frames::{ecef_to_geodetic, GpsTime, NetProjection};
use crate::gnss::observation::{az_el_rad, enu_rows};
pub use crate::gnss::spp::Dop;
use crate::gnss::SatId;
use serde::{Deserialize, Serialize};

/// What became of one satellite's pseudo-range at one epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SatStatus {
    /// Used by the estimate (used share at least 1/2).
    Used,
    /// Offered to the estimator and rejected (fault exclusion, gate).
    Rejected,
    /// Below the elevation mask: never offered.
    Masked,
}

impl SatStatus {
    /// The status as written in the CSV and MCAP files.
    pub fn as_str(self) -> &'static str {
        match self {
            SatStatus::Used => "used",
            SatStatus::Rejected => "rejected",
            SatStatus::Masked => "masked",
        }
    }
}

/// One satellite as one vehicle's estimate saw it at one epoch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatDiagnostics {
    /// The satellite.
    pub sat: SatId,
    /// Azimuth at the estimate (deg, clockwise from north, in [0, 360)).
    pub azimuth_deg: f64,
    /// Elevation at the estimate (deg).
    pub elevation_deg: f64,
    /// C/N0 (dB-Hz) where the log records it.
    pub snr_dbhz: Option<f64>,
    /// Pseudo-range residual against the estimate (m; see the module doc).
    pub residual_m: f64,
    /// Share of the estimate that used this pseudo-range, in [0, 1].
    pub used_share: f64,
    /// Used, rejected or masked.
    pub status: SatStatus,
}

/// One vehicle's diagnostics at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct EpochDiagnostics {
    /// Vehicle id.
    pub vehicle: String,
    /// Epoch.
    pub time: GpsTime,
    /// Every satellite with a usable pseudo-range, in PRN order.
    pub sats: Vec<SatDiagnostics>,
    /// Dilutions of precision of the used satellites.
    pub dop: Option<Dop>,
}

impl EpochDiagnostics {
    /// Satellites with a usable pseudo-range (every status).
    pub fn in_view(&self) -> usize {
        self.sats.len()
    }

    /// Satellites of `status`.
    pub fn count(&self, status: SatStatus) -> usize {
        self.sats.iter().filter(|s| s.status == status).count()
    }
}

/// The diagnostics of the estimate `est` of the vehicle whose pseudo-ranges are `ve`:
/// `common_m(prn)` is the method's common-bias estimate (0 without), `used_share(prn)` the
/// estimator's decision on each satellite at or above `elevation_mask_rad` (see the module
/// doc). Pseudo-ranges whose corrected value is not finite are left out.
pub fn diagnose(
    proj: &NetProjection,
    ve: &VehicleEpoch,
    est: &VehicleEstimate,
    elevation_mask_rad: f64,
    common_m: &dyn Fn(SatId) -> f64,
    used_share: &dyn Fn(SatId) -> f64,
) -> EpochDiagnostics {
    let p = proj.net_to_ecef(est.pos_m);
    let enu = enu_rows(&ecef_to_geodetic(&p));
    let mut sats = Vec::with_capacity(ve.meas.len());
    let mut used_az_el = Vec::with_capacity(ve.meas.len());
    for m in &ve.meas {
        let rho = m.corrected_m();
        if !rho.is_finite() || !m.sat_pos_ecef_m.iter().all(|v| v.is_finite()) {
            continue;
        }
        let (az, el) = az_el_rad(&enu, &(m.sat_pos_ecef_m - p).normalize());
        let residual_m = rho - m.range_m(&p) - est.clock_bias_m - common_m(m.sat);
        let (share, status) = if m.elevation_rad < elevation_mask_rad {
            (0.0, SatStatus::Masked)
        } else {
            let s = used_share(m.sat).clamp(0.0, 1.0);
            let st = if s >= 0.5 {
                SatStatus::Used
            } else {
                SatStatus::Rejected
            };
            (s, st)
        };
        if status == SatStatus::Used {
            used_az_el.push((az, el));
        }
        sats.push(SatDiagnostics {
            sat: m.sat,
            azimuth_deg: az.to_degrees().rem_euclid(360.0),
            elevation_deg: el.to_degrees(),
            snr_dbhz: m.snr_dbhz,
            residual_m,
            used_share: share,
            status,
        });
    }
    sats.sort_by_key(|s| s.sat);
    let dop = (used_az_el.len() >= 4)
        .then(|| Dop::from_az_el(used_az_el))
        .flatten()
        .filter(|d| d.gdop.is_finite());
    EpochDiagnostics {
        vehicle: est.vehicle.clone(),
        time: est.time,
        sats,
        dop,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::{Diagnostics, EstimatorConfig};
    use crate::testkit::synthetic::{generate, ScenarioParams};

    /// One satellite at the zenith and three on the horizon 120 deg apart: H^T H is
    /// block-diagonal, with east and north 3/2 each and (up, clock) [[1, 1], [1, 4]], so
    /// Q_ee = Q_nn = 2/3, Q_uu = 4/3, Q_cc = 1/3: HDOP = sqrt(4/3), VDOP = sqrt(4/3),
    /// PDOP = sqrt(8/3), GDOP = sqrt(3), whatever the constellation's rotation in azimuth.
    #[test]
    fn dop_of_a_zenith_and_three_horizon_satellites_is_the_closed_form() {
        let d = |x: f64| x.to_radians();
        let four = [(0.0, d(90.0)), (0.0, 0.0), (d(120.0), 0.0), (d(240.0), 0.0)];
        let dop = Dop::from_az_el(four).unwrap();
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(dop.hdop, (4.0f64 / 3.0).sqrt()), "{dop:?}");
        assert!(close(dop.vdop, (4.0f64 / 3.0).sqrt()), "{dop:?}");
        assert!(close(dop.pdop, (8.0f64 / 3.0).sqrt()), "{dop:?}");
        assert!(close(dop.gdop, 3.0f64.sqrt()), "{dop:?}");
        // Rotating the constellation in azimuth changes nothing.
        let turned = four.map(|(az, el)| (az + d(37.0), el));
        let t = Dop::from_az_el(turned).unwrap();
        assert!(close(t.hdop, dop.hdop) && close(t.gdop, dop.gdop), "{t:?}");
    }

    /// A +1 km fault on one satellite of one vehicle at every epoch: `spp` excludes it and the
    /// diagnostics say `rejected` with its 1 km residual, the others `used` with residuals of
    /// metres; the RBPF's gate rejects it in (nearly) every particle; `ekf`, which has no
    /// fault test after its first epoch, uses it. No estimate changes when the diagnostics are
    /// asked for.
    #[test]
    fn an_injected_fault_is_rejected_with_its_residual() {
        let mut s = generate(&ScenarioParams {
            epochs: 40,
            satellites: 8,
            ..Default::default()
        });
        let victim = s.epochs[0].vehicles[0].id.clone();
        let prn = s.epochs[0].vehicles[0].meas[3].sat;
        for e in &mut s.epochs {
            for v in &mut e.vehicles {
                if v.id == victim {
                    for m in &mut v.meas {
                        if m.sat == prn {
                            m.pseudorange_m += 1000.0;
                        }
                    }
                }
            }
        }
        let cfg = EstimatorConfig::default();
        for method in ["spp", "static", "rbpf", "ekf"] {
            let (est, diag) =
                crate::testkit::synthetic::run_method_with_diagnostics(&s, method, &cfg).unwrap();
            let plain = crate::testkit::synthetic::run_method(&s, method, &cfg).unwrap();
            assert_eq!(est, plain, "{method}: the diagnostics changed an estimate");
            assert_eq!(diag.len(), est.len(), "{method}");
            let (mut checked, mut others, mut others_used) = (0, 0, 0);
            for d in diag.iter().filter(|d| d.vehicle == victim).skip(10) {
                let bad = d.sats.iter().find(|x| x.sat == prn).unwrap();
                let rest = d.sats.iter().filter(|x| x.sat != prn);
                if method == "ekf" {
                    assert_eq!(bad.status, SatStatus::Used, "{method}");
                    continue;
                }
                assert_eq!(bad.status, SatStatus::Rejected, "{method} {:?}", d.time);
                assert!(bad.used_share < 0.05, "{method}: {}", bad.used_share);
                assert!(
                    (bad.residual_m - 1000.0).abs() < 10.0,
                    "{method}: {}",
                    bad.residual_m
                );
                for x in rest {
                    others += 1;
                    if x.status == SatStatus::Used {
                        others_used += 1;
                        assert!(x.residual_m.abs() < 10.0, "{method}: {}", x.residual_m);
                    }
                }
                if d.count(SatStatus::Used) >= 4 {
                    assert!(d.dop.is_some_and(|p| p.hdop > 0.5 && p.hdop < 10.0));
                }
                checked += 1;
            }
            if method != "ekf" {
                assert!(checked >= 20, "{method}: {checked}");
                // The single-receiver methods use every healthy pseudo-range; the RBPF's gate
                // rejects a healthy one now and then at random (alpha_1 < F(D^2) < alpha_2).
                let least = if method == "rbpf" { 0.9 } else { 1.0 };
                let share = others_used as f64 / others as f64;
                assert!(share >= least, "{method}: {others_used} of {others} used");
            }
        }
    }

    /// `diagnose` on an exact estimate: residuals are the pseudo-ranges' own errors, a masked
    /// satellite is never `used`, and the shares are clamped to [0, 1].
    #[test]
    fn masked_satellites_are_not_used_and_shares_are_clamped() {
        let s = generate(&ScenarioParams {
            epochs: 1,
            satellites: 8,
            ..Default::default()
        });
        let proj = NetProjection::from_location(&s.location, None).unwrap();
        let ve = &s.epochs[0].vehicles[0];
        let xy = s.truth_xy[0][&ve.id];
        let est = VehicleEstimate {
            vehicle: ve.id.clone(),
            time: s.epochs[0].time,
            pos_m: [xy[0], xy[1], s.ground_height_m],
            vel_mps: [0.0; 2],
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
            cov_xy_m2: [1.0, 0.0, 0.0, 1.0],
            lane: None,
            diag: Diagnostics::default(),
        };
        let mut els: Vec<f64> = ve.meas.iter().map(|m| m.elevation_rad).collect();
        els.sort_by(f64::total_cmp);
        let mask = 0.5 * (els[0] + els[1]);
        let d = diagnose(&proj, ve, &est, mask, &|_| 0.0, &|_| 7.0);
        assert_eq!(d.count(SatStatus::Masked), 1);
        assert_eq!(d.count(SatStatus::Used), ve.meas.len() - 1);
        assert!(d.sats.iter().all(|x| (0.0..=1.0).contains(&x.used_share)));
        assert!(d
            .sats
            .iter()
            .all(|x| (0.0..360.0).contains(&x.azimuth_deg) && x.elevation_deg > -1.0));
    }
}
