//! The synthetic GPS-like constellation the paper's toolbox assumed: 24 satellites in 6
//! orbital planes inclined 55 deg, circular orbits of radius 26 560 km, as exact broadcast
//! ephemerides (e = 0, zero harmonic corrections), so the estimators read the orbits from a
//! NAV file like any real one.
//!
//! Layout: a Walker 24/6/1 constellation — planes A-F with ascending nodes 60 deg apart, four
//! satellites per plane 90 deg apart in argument of latitude, plane j shifted by j * 15 deg.
//! PRNs 1-24, plane-major.
//!
//! Every element is rounded to 12 significant digits before use, so that the values the
//! emulator computes with are exactly those a reader parses back from a RINEX NAV file
//! (D19.12 fields carry 12 or 13 significant digits).
use super::super::{GpsEphemeris, NavData, OMEGA_E_DOT_RAD_S};
use crate::frames::{GpsTime, SECONDS_PER_WEEK};
use std::f64::consts::PI;

/// Orbit radius (m).
pub const ORBIT_RADIUS_M: f64 = 26_560_000.0;
/// Inclination (deg).
pub const INCLINATION_DEG: f64 = 55.0;
/// Number of planes.
pub const PLANES: usize = 6;
/// Satellites per plane.
pub const SATS_PER_PLANE: usize = 4;
/// Interval between ephemeris issues (s): a fresh set every 2 h, toe on even 2-hour
/// boundaries of the GPS week, each valid 2 h either side (fit interval 4 h), as the GPS
/// control segment does.
pub const ISSUE_INTERVAL_S: f64 = 7200.0;

/// Rounds to 12 significant digits (what a RINEX D19.12 field keeps).
pub fn rinex_exact(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.11e}").parse().unwrap_or(x)
}

fn wrap_pi(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y >= PI {
        y - 2.0 * PI
    } else {
        y
    }
}

/// Rounds to 5 significant digits (what a RINEX header's D12.4 ionosphere field keeps).
pub fn rinex_header_exact(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.4e}").parse().unwrap_or(x)
}

/// The broadcast ephemerides of the synthetic constellation covering `[start, end]` (one
/// issue every [`ISSUE_INTERVAL_S`], the first at or before `start`, the last at or after
/// `end`), with the Klobuchar `alpha`/`beta` for the header (rounded to the header's 5 significant
/// digits).
///
/// Clock terms are small and non-zero (RTKLIB misbehaves when all are exactly zero):
/// `af0 = (prn - 12.5) * 1e-6 s`, `af1 = (prn % 5 - 2) * 1e-12`, `af2 = 0`,
/// `TGD = (prn % 3 - 1) * 2.328306436539e-9 s`; `af0` is carried across issues so the clock is
/// continuous.
pub fn synthetic_nav(start: &GpsTime, end: &GpsTime, alpha: [f64; 4], beta: [f64; 4]) -> NavData {
    let sqrt_a = rinex_exact(ORBIT_RADIUS_M.sqrt());
    let a = sqrt_a * sqrt_a;
    let n0 = (super::super::MU_M3_S2 / (a * a * a)).sqrt();
    let i0 = rinex_exact(INCLINATION_DEG.to_radians());
    // Reference epoch for the elements: the start of the week of `start`.
    let ref_t = GpsTime::new(start.week, 0.0);
    let first = (start.total_s() / ISSUE_INTERVAL_S).floor() * ISSUE_INTERVAL_S;
    let last = (end.total_s() / ISSUE_INTERVAL_S).ceil() * ISSUE_INTERVAL_S;
    let issues = ((last - first) / ISSUE_INTERVAL_S).round() as i64 + 1;
    let mut ephs = Vec::new();
    for k in 0..issues {
        let total = first + k as f64 * ISSUE_INTERVAL_S;
        let week = (total / SECONDS_PER_WEEK).floor() as i32;
        let toe = total - week as f64 * SECONDS_PER_WEEK;
        let toe_t = GpsTime::new(week, toe);
        let since_ref = toe_t.diff_s(&ref_t);
        for plane in 0..PLANES {
            for slot in 0..SATS_PER_PLANE {
                let prn = (plane * SATS_PER_PLANE + slot + 1) as u8;
                // Inertial node longitude at the reference week start, then Omega0 for this
                // issue's week so that the orbit stays the same across week boundaries.
                let node = plane as f64 * 2.0 * PI / PLANES as f64;
                let omega0 =
                    node - OMEGA_E_DOT_RAD_S * (week - ref_t.week) as f64 * SECONDS_PER_WEEK;
                let u0 = slot as f64 * 2.0 * PI / SATS_PER_PLANE as f64
                    + plane as f64 * 2.0 * PI / (PLANES * SATS_PER_PLANE) as f64;
                let m0 = u0 + n0 * since_ref;
                let af0_ref = (prn as f64 - 12.5) * 1e-6;
                let af1 = rinex_exact((prn as i32 % 5 - 2) as f64 * 1e-12);
                let af0 = rinex_exact(af0_ref + af1 * since_ref);
                let iode = (k.rem_euclid(256)) as f64;
                ephs.push(GpsEphemeris {
                    prn,
                    toc: toe_t,
                    af0_s: af0,
                    af1,
                    af2: 0.0,
                    iode,
                    crs_m: 0.0,
                    delta_n_rad_s: 0.0,
                    m0_rad: rinex_exact(wrap_pi(m0)),
                    cuc_rad: 0.0,
                    e: 0.0,
                    cus_rad: 0.0,
                    sqrt_a,
                    toe_s: toe,
                    cic_rad: 0.0,
                    omega0_rad: rinex_exact(wrap_pi(omega0)),
                    cis_rad: 0.0,
                    i0_rad: i0,
                    crc_m: 0.0,
                    omega_rad: 0.0,
                    omega_dot_rad_s: 0.0,
                    idot_rad_s: 0.0,
                    codes_l2: 1.0,
                    week,
                    l2p_flag: 0.0,
                    sv_accuracy_m: 2.0,
                    sv_health: 0.0,
                    tgd_s: rinex_exact((prn as i32 % 3 - 1) as f64 * 2.328_306_436_539e-9),
                    iodc: iode,
                    transmission_time_s: (toe - 7200.0).max(0.0),
                    fit_interval_h: 4.0,
                });
            }
        }
    }
    NavData {
        ephemerides: ephs,
        iono_alpha: Some(alpha.map(rinex_header_exact)),
        iono_beta: Some(beta.map(rinex_header_exact)),
        leap_seconds: Some(crate::frames::GPS_LEAP_SECONDS_2017 as i32),
    }
}

#[cfg(test)]
mod tests {
    use super::super::super::orbit::{sat_clock_s, sat_state, select_ephemeris};
    use super::*;

    #[test]
    fn orbits_are_circular_55_deg_and_continuous_across_issues_and_weeks() {
        // Spans a week boundary: Saturday 23:00 to Sunday 03:00.
        let start = GpsTime::new(2311, 604_800.0 - 3600.0);
        let end = start.add_s(4.0 * 3600.0);
        let nav = synthetic_nav(&start, &end, [1e-8; 4], [1e5; 4]);
        assert_eq!(nav.ephemerides.len() % 24, 0);
        for prn in 1..=24u8 {
            let mut t = start;
            while t.diff_s(&end) <= 0.0 {
                let e = select_ephemeris(&nav.ephemerides, prn, &t).expect("ephemeris valid");
                let s = sat_state(e, &t);
                assert!((s.pos_m.norm() - ORBIT_RADIUS_M).abs() < 1.0);
                // Inclination from the inertial angular momentum direction is 55 deg.
                let v_in = s.vel_mps + Vector3::new(0.0, 0.0, OMEGA_E_DOT_RAD_S).cross(&s.pos_m);
                let h = s.pos_m.cross(&v_in);
                let inc = (h.z / h.norm()).acos().to_degrees();
                assert!((inc - 55.0).abs() < 1e-6, "{inc}");
                // Neighbouring issues agree at their common time (continuity of orbit and clock).
                for other in nav.ephemerides.iter().filter(|o| o.prn == prn) {
                    if t.diff_s(&GpsTime::new(other.week, other.toe_s)).abs() <= 7200.0 {
                        let so = sat_state(other, &t);
                        assert!((so.pos_m - s.pos_m).norm() < 1e-3, "prn {prn} jumps");
                        assert!((sat_clock_s(other, &t) - sat_clock_s(e, &t)).abs() < 1e-15);
                    }
                }
                t = t.add_s(1800.0);
            }
        }
        // Clock terms are not all zero.
        assert!(nav.ephemerides.iter().all(|e| e.af0_s != 0.0));
    }

    use nalgebra::Vector3;
}
