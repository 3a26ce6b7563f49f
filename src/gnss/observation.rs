//! The GPS L1 C/A and Galileo E1 pseudo-range observation model, in one place for every
//! user (Galileo differs only in its constants and group delay, [`super::orbit`]): single-point
//! positioning ([`super::spp`]), the estimators' input ([`crate::estimate::input`]) and the
//! emulator ([`super::emulator`]).
//!
//! Two directions of the same model:
//! - **Inverse** (from a measured pseudo-range, what a receiver does): the transmission time
//!   from the pseudo-range and the satellite clock polynomial, the satellite position and
//!   clock (relativity and TGD included) at that time in the ECEF frame of that instant
//!   ([`sat_at_transmission`], [`epoch_satellites`]); the geometric range to a receiver with
//!   the Sagnac correction for the Earth's rotation during the signal's flight ([`range_m`]);
//!   the broadcast Klobuchar ionosphere and the Saastamoinen troposphere ([`Atmosphere`]).
//!   This follows RTKLIB 2.4.3 (`satposs`, `ephclk`, `geodist`, `ionmodel`, `tropmodel`),
//!   so that coopnav's and RTKLIB's fixes agree on the same files.
//! - **Forward** (from a known receiver position, what the emulator and the tests do): light
//!   time solved by iteration, the satellite rotated into the ECEF frame of reception
//!   ([`light_time_geometry`]).
//!
//! The Sagnac term of [`range_m`] is the first-order form of that rotation; the two agree to
//! well below a millimetre for GPS orbits.
//!
//! # References
//! - IS-GPS-200, 20.3.3.3.3.1 (user clock correction, relativity, TGD) and 20.3.3.4.3
//!   (ephemeris, Earth rotation during transmission).
//! - T. Takasu, RTKLIB ver. 2.4.2 Manual, Appendix E.2 (geometric range with the Sagnac
//!   effect) and E.5 (ionosphere and troposphere models).
use super::atmosphere::{klobuchar_delay_m, saastamoinen_delay_m};
use super::orbit::{sat_state, select_ephemeris};
use super::{Ephemeris, NavData, ObsEpoch, ObsLog, SatState, C_MPS, OMEGA_E_DOT_RAD_S};
use crate::frames::{Geodetic, GpsTime};
use nalgebra::Vector3;

/// Smallest pseudo-range taken as a measurement (m): zero and near-zero fields mean "missing".
pub const MIN_PSEUDORANGE_M: f64 = 1.0e6;

/// Whether a pseudo-range field holds a measurement (finite, above [`MIN_PSEUDORANGE_M`]).
pub fn is_pseudorange(pr_m: f64) -> bool {
    pr_m.is_finite() && pr_m > MIN_PSEUDORANGE_M
}

/// The pseudo-ranges (every system) of one observation log that no estimator uses, by kind, so that they
/// are counted in a warning rather than dropped silently.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DroppedPseudoranges {
    /// Exactly zero: RINEX's mark of a missing value, left out by the reader
    /// ([`ObsLog::zero_pseudoranges`]).
    pub zero: usize,
    /// Read, but not a measurement ([`is_pseudorange`]): negative, below
    /// [`MIN_PSEUDORANGE_M`], or not finite.
    pub implausible: usize,
}

impl DroppedPseudoranges {
    /// The dropped pseudo-ranges of `log`.
    pub fn of(log: &ObsLog) -> Self {
        let mut d = DroppedPseudoranges {
            zero: log.zero_pseudoranges,
            implausible: 0,
        };
        for e in &log.epochs {
            d.add_epoch(e);
        }
        d
    }

    /// Counts the implausible pseudo-ranges of one epoch (a log read as a stream; `zero` is
    /// the reader's count at its end).
    pub fn add_epoch(&mut self, e: &crate::gnss::ObsEpoch) {
        self.implausible += (e.sats.iter())
            .filter(|s| !is_pseudorange(s.pseudorange_m))
            .count();
    }

    /// How many in all.
    pub fn total(&self) -> usize {
        self.zero + self.implausible
    }

    /// One warning line for the file `name` (`FILE: N pseudo-ranges not used: Z exactly
    /// zero ..., I negative or below 1000 km`), `None` when nothing was dropped.
    pub fn warning(&self, name: &std::path::Path) -> Option<String> {
        if self.total() == 0 {
            return None;
        }
        let mut kinds = Vec::new();
        if self.zero > 0 {
            kinds.push(format!(
                "{} exactly zero (RINEX's mark of a missing value)",
                self.zero
            ));
        }
        if self.implausible > 0 {
            kinds.push(format!(
                "{} negative or below {} km",
                self.implausible,
                MIN_PSEUDORANGE_M / 1e3
            ));
        }
        Some(format!(
            "{}: {} pseudo-range{} not used: {}",
            name.display(),
            self.total(),
            if self.total() == 1 { "" } else { "s" },
            kinds.join(", ")
        ))
    }
}

/// One warning per observation file with dropped pseudo-ranges ([`DroppedPseudoranges`]),
/// in the order of `files` (paths) and `logs` (the logs read from them).
pub fn dropped_pseudorange_warnings(files: &[std::path::PathBuf], logs: &[ObsLog]) -> Vec<String> {
    files
        .iter()
        .zip(logs)
        .filter_map(|(f, l)| DroppedPseudoranges::of(l).warning(f))
        .collect()
}

/// A satellite at the transmission time of one pseudo-range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatAtTransmission<'a> {
    /// The ephemeris used.
    pub eph: &'a Ephemeris,
    /// Measured pseudo-range (m).
    pub pseudorange_m: f64,
    /// Satellite position (m) in the ECEF frame of the transmission time; the range to a
    /// receiver is [`range_m`] (Sagnac included).
    pub pos_ecef_m: Vector3<f64>,
    /// Satellite clock offset (s), relativity and TGD included: add `c * clock_s` to the
    /// pseudo-range.
    pub clock_s: f64,
    /// Satellite velocity (m/s), in the ECEF frame of the transmission time.
    pub vel_ecef_mps: Vector3<f64>,
    /// Satellite clock drift (s/s).
    pub clock_drift: f64,
    /// The epoch's Doppler of this satellite (Hz), where it was recorded
    /// ([`epoch_satellites`] fills it; [`sat_at_transmission`] leaves it `None`).
    pub doppler_hz: Option<f64>,
    /// The epoch's C/N0 of this satellite (dB-Hz, RINEX `S1C`), where it was recorded (filled
    /// as [`SatAtTransmission::doppler_hz`]).
    pub snr_dbhz: Option<f64>,
}

/// The satellite of `eph` at the transmission time of a pseudo-range `pr_m` received at
/// `t_rx`: transmission time = `t_rx - pr / c - dts`, `dts` from the clock polynomial alone
/// iterated twice (as RTKLIB's `ephclk`), then position and full clock at that time.
pub fn sat_at_transmission<'a>(
    eph: &'a Ephemeris,
    t_rx: &GpsTime,
    pr_m: f64,
) -> SatAtTransmission<'a> {
    let t0 = t_rx.add_s(-pr_m / C_MPS);
    let ts = t0.diff_s(&eph.toc);
    let mut t = ts;
    for _ in 0..2 {
        t = ts - (eph.af0_s + eph.af1 * t + eph.af2 * t * t);
    }
    let dts = eph.af0_s + eph.af1 * t + eph.af2 * t * t;
    let s = sat_state(eph, &t0.add_s(-dts));
    SatAtTransmission {
        eph,
        pseudorange_m: pr_m,
        pos_ecef_m: s.pos_m,
        clock_s: s.clock_s,
        vel_ecef_mps: s.vel_mps,
        clock_drift: s.clock_drift,
        doppler_hz: None,
        snr_dbhz: None,
    }
}

/// The satellites of one observation epoch that can be modelled, in the epoch's order: a
/// pseudo-range ([`is_pseudorange`]), a healthy ephemeris valid at the epoch
/// ([`select_ephemeris`]) and a finite state (a degenerate ephemeris, e.g. a zero semi-major
/// axis, must not poison a fix).
pub fn epoch_satellites<'a>(
    epoch: &'a ObsEpoch,
    nav: &'a NavData,
) -> impl Iterator<Item = SatAtTransmission<'a>> + 'a {
    epoch.sats.iter().filter_map(move |s| {
        if !is_pseudorange(s.pseudorange_m) {
            return None;
        }
        let eph = select_ephemeris(&nav.ephemerides, s.sat, &epoch.time)?;
        let st = SatAtTransmission {
            doppler_hz: s.doppler_hz.filter(|d| d.is_finite()),
            snr_dbhz: s.snr_dbhz.filter(|d| d.is_finite()),
            ..sat_at_transmission(eph, &epoch.time, s.pseudorange_m)
        };
        (st.pos_ecef_m.iter().all(|v| v.is_finite()) && st.clock_s.is_finite()).then_some(st)
    })
}

/// Sagnac correction (m) of the range from a receiver at `rx` to a satellite at `sat` (both
/// ECEF; the satellite at its transmission time): `omega_e (x_s y_r - y_s x_r) / c`, the
/// Earth's rotation during the signal's flight to first order.
#[inline]
pub fn sagnac_m(sat: &Vector3<f64>, rx: &Vector3<f64>) -> f64 {
    OMEGA_E_DOT_RAD_S * (sat.x * rx.y - sat.y * rx.x) / C_MPS
}

/// Gradient of [`sagnac_m`] with respect to the receiver position.
#[inline]
pub fn sagnac_gradient(sat: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-sat.y, sat.x, 0.0) * (OMEGA_E_DOT_RAD_S / C_MPS)
}

/// Geometric range (m) from a receiver at `rx` to a satellite at `sat` (ECEF of its
/// transmission time), Sagnac correction included.
#[inline]
pub fn range_m(sat: &Vector3<f64>, rx: &Vector3<f64>) -> f64 {
    (sat - rx).norm() + sagnac_m(sat, rx)
}

/// East, north and up unit vectors (ECEF) at a geodetic position.
pub fn enu_rows(g: &Geodetic) -> [Vector3<f64>; 3] {
    let (sl, cl) = g.lat_rad.sin_cos();
    let (so, co) = g.lon_rad.sin_cos();
    [
        Vector3::new(-so, co, 0.0),
        Vector3::new(-sl * co, -sl * so, cl),
        Vector3::new(cl * co, cl * so, sl),
    ]
}

/// Azimuth (clockwise from north) and elevation (rad) of the unit line of sight `los`
/// (ECEF) seen with the local axes `enu` ([`enu_rows`]).
#[inline]
pub fn az_el_rad(enu: &[Vector3<f64>; 3], los: &Vector3<f64>) -> (f64, f64) {
    let l = Vector3::new(enu[0].dot(los), enu[1].dot(los), enu[2].dot(los));
    (l.x.atan2(l.y), l.z.clamp(-1.0, 1.0).asin())
}

/// Receivers deeper than this below the ellipsoid get no ionosphere (m): an iterate far from
/// the surface, not a position.
const IONO_MIN_HEIGHT_M: f64 = -1.0e3;

/// The broadcast atmosphere corrections in use: Klobuchar (when enabled and the NAV data have
/// coefficients) and Saastamoinen with a standard atmosphere (when enabled).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    klobuchar: Option<([f64; 4], [f64; 4])>,
    saastamoinen: bool,
}

impl Atmosphere {
    /// The corrections `nav` allows: the ionosphere if `iono` and the NAV data carry alpha and
    /// beta, the troposphere if `tropo`.
    pub fn new(nav: &NavData, iono: bool, tropo: bool) -> Atmosphere {
        Atmosphere {
            klobuchar: match (iono, nav.iono_alpha, nav.iono_beta) {
                (true, Some(a), Some(b)) => Some((a, b)),
                _ => None,
            },
            saastamoinen: tropo,
        }
    }

    /// Whether the ionosphere correction is applied.
    pub fn has_iono(&self) -> bool {
        self.klobuchar.is_some()
    }

    /// Whether the troposphere correction is applied.
    pub fn has_tropo(&self) -> bool {
        self.saastamoinen
    }

    /// Ionospheric and tropospheric delays (m) of a satellite at azimuth/elevation `az`, `el`
    /// (rad) seen from `rx` at GPS seconds of week `tow_s`; 0 for a correction not in use.
    pub fn delays_m(&self, rx: &Geodetic, az: f64, el: f64, tow_s: f64) -> (f64, f64) {
        let iono = self
            .klobuchar
            .filter(|_| rx.height_m >= IONO_MIN_HEIGHT_M)
            .map(|(a, b)| klobuchar_delay_m(&a, &b, rx.lat_rad, rx.lon_rad, az, el, tow_s))
            .unwrap_or(0.0);
        let tropo = if self.saastamoinen {
            saastamoinen_delay_m(rx.lat_rad, rx.height_m, el)
        } else {
            0.0
        };
        (iono, tropo)
    }
}

/// Satellite seen from a receiver at true reception time `t_r`: the satellite state at the
/// transmission time rotated into the ECEF frame of reception, the geometric range (m) and the
/// light travel time (s), solved by fixed-point iteration to 1e-13 s.
pub fn light_time_geometry(
    eph: &Ephemeris,
    t_r: &GpsTime,
    rx_ecef_m: &Vector3<f64>,
) -> (SatState, f64, f64) {
    light_time_geometry_from(eph, t_r, rx_ecef_m, 0.075)
}

/// [`light_time_geometry`] starting the iteration from `tau0_s` (the previous epoch's light
/// time saves an iteration).
pub fn light_time_geometry_from(
    eph: &Ephemeris,
    t_r: &GpsTime,
    rx_ecef_m: &Vector3<f64>,
    tau0_s: f64,
) -> (SatState, f64, f64) {
    let mut tau = tau0_s;
    let mut out = None;
    for _ in 0..12 {
        let s = sat_state(eph, &t_r.add_s(-tau));
        let (sn, cs) = (OMEGA_E_DOT_RAD_S * tau).sin_cos();
        let rot = |v: &Vector3<f64>| Vector3::new(cs * v.x + sn * v.y, -sn * v.x + cs * v.y, v.z);
        let pos = rot(&s.pos_m);
        let rho = (pos - rx_ecef_m).norm();
        let st = SatState {
            pos_m: pos,
            vel_mps: rot(&s.vel_mps),
            ..s
        };
        let new_tau = rho / C_MPS;
        let done = (new_tau - tau).abs() < 1e-13;
        out = Some((st, rho, tau));
        tau = new_tau;
        if done {
            break;
        }
    }
    out.expect("at least one iteration")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gnss::{SatId, SatObs};

    fn eph() -> Ephemeris {
        Ephemeris {
            sat: SatId::gps(7),
            toc: GpsTime::new(2300, 0.0),
            week: 2300,
            sqrt_a: 26_560_000f64.sqrt(),
            i0_rad: 55f64.to_radians(),
            m0_rad: 0.3,
            af0_s: 2e-5,
            af1: 1e-11,
            tgd_s: 5e-9,
            e: 0.01,
            fit_interval_h: 4.0,
            ..Default::default()
        }
    }

    #[test]
    fn inverse_model_reproduces_the_exact_forward_range() {
        // A receiver near Munich; the pseudo-range of the exact forward model (light time,
        // rotation into the receive frame, satellite clock) must come back as the Sagnac
        // range of the inverse model to well below a millimetre.
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0).to_ecef();
        let mut max_sagnac: f64 = 0.0;
        for m0_rad in [0.3, 1.5, 2.7, 4.0, 5.2] {
            let e = Ephemeris { m0_rad, ..eph() };
            for tow in [600.0, 1800.0, 3600.0] {
                let t = GpsTime::new(2300, tow);
                let (st, rho, _) = light_time_geometry(&e, &t, &rx);
                let pr = rho - C_MPS * st.clock_s;
                let s = sat_at_transmission(&e, &t, pr);
                let got = s.pseudorange_m + C_MPS * s.clock_s;
                let want = range_m(&s.pos_ecef_m, &rx);
                assert!((got - want).abs() < 1e-4, "{tow}: {got} vs {want}");
                max_sagnac = max_sagnac.max(sagnac_m(&s.pos_ecef_m, &rx).abs());
            }
        }
        // Without the Sagnac term the ranges would differ by metres.
        assert!(max_sagnac > 5.0, "{max_sagnac}");
    }

    #[test]
    fn sagnac_gradient_is_the_derivative() {
        let s = Vector3::new(1.5e7, -2.0e7, 0.8e7);
        let rx = Vector3::new(4.1e6, 0.9e6, 4.7e6);
        let g = sagnac_gradient(&s);
        for i in 0..3 {
            let mut d = Vector3::zeros();
            d[i] = 10.0;
            let fd = (sagnac_m(&s, &(rx + d)) - sagnac_m(&s, &(rx - d))) / 20.0;
            assert!((fd - g[i]).abs() < 1e-15, "{i}");
        }
    }

    #[test]
    fn epoch_satellites_leave_out_missing_ranges_ephemerides_and_degenerate_orbits() {
        let good = eph();
        let bad = Ephemeris {
            sat: SatId::gps(9),
            sqrt_a: 0.0,
            ..good
        };
        let nav = NavData {
            ephemerides: vec![good, bad],
            ..Default::default()
        };
        let pr = |prn, pseudorange_m| SatObs {
            sat: SatId::gps(prn),
            pseudorange_m,
            doppler_hz: None,
            snr_dbhz: None,
        };
        let epoch = ObsEpoch {
            time: GpsTime::new(2300, 600.0),
            flag: 0,
            sats: vec![
                pr(7, 2.1e7),
                pr(7, 0.0),
                pr(7, f64::NAN),
                pr(8, 2.1e7),
                pr(9, 2.1e7),
            ],
        };
        let got: Vec<u8> = epoch_satellites(&epoch, &nav)
            .map(|s| s.eph.sat.prn)
            .collect();
        assert_eq!(got, vec![7]);
    }

    #[test]
    fn atmosphere_applies_only_what_is_enabled_and_available() {
        let nav = NavData {
            iono_alpha: Some([1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07]),
            iono_beta: Some([1.2083e+05, 9.8304e+04, -1.9661e+05, -6.5536e+04]),
            ..Default::default()
        };
        let rx = Geodetic::from_degrees(48.1, 11.6, 520.0);
        let el = 30f64.to_radians();
        let (i, t) = Atmosphere::new(&nav, true, true).delays_m(&rx, 1.0, el, 40_000.0);
        assert!(i > 1.0 && t > 2.0, "{i} {t}");
        let (i0, t0) = Atmosphere::new(&nav, false, false).delays_m(&rx, 1.0, el, 40_000.0);
        assert_eq!((i0, t0), (0.0, 0.0));
        let no_coeff = Atmosphere::new(&NavData::default(), true, true);
        assert!(!no_coeff.has_iono());
        assert_eq!(no_coeff.delays_m(&rx, 1.0, el, 40_000.0).0, 0.0);
        let deep = Geodetic {
            height_m: -6.0e6,
            ..rx
        };
        let (i_deep, _) = Atmosphere::new(&nav, true, true).delays_m(&deep, 1.0, el, 40_000.0);
        assert_eq!(i_deep, 0.0);
    }
}
