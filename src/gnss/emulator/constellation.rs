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
use super::super::{Ephemeris, NavData, SatId, System, OMEGA_E_DOT_RAD_S};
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

/// The shape of a Walker constellation and what its broadcast records carry.
struct Walker {
    system: System,
    radius_m: f64,
    inclination_deg: f64,
    planes: usize,
    sats_per_plane: usize,
    /// Toe spacing (s).
    issue_interval_s: f64,
    /// The first toe strictly before the start (Galileo's ephemeris selection takes no record
    /// whose toe is after the epoch); else at or before it.
    strictly_before: bool,
}

/// The broadcast ephemerides of a Walker constellation covering `[start, end]`: one issue
/// every `issue_interval_s`, the first at or before `start`, the last at or after `end`. The
/// layout is Walker T/P/1: P planes with ascending nodes 360/P deg apart, T/P satellites per
/// plane evenly spaced in argument of latitude, plane j shifted by j * 360/T deg; numbers
/// 1..=T, plane-major. `clock(prn)` gives `(af0 at the week start, af1, group delays)`.
fn walker_ephemerides(
    w: &Walker,
    start: &GpsTime,
    end: &GpsTime,
    record: impl Fn(u8, &mut Ephemeris),
    clock: impl Fn(u8) -> (f64, f64),
) -> Vec<Ephemeris> {
    let sqrt_a = rinex_exact(w.radius_m.sqrt());
    let a = sqrt_a * sqrt_a;
    let n0 = (w.system.mu_m3_s2() / (a * a * a)).sqrt();
    let i0 = rinex_exact(w.inclination_deg.to_radians());
    // Reference epoch for the elements: the start of the week of `start`.
    let ref_t = GpsTime::new(start.week, 0.0);
    let iv = w.issue_interval_s;
    let first = if w.strictly_before {
        ((start.total_s() / iv).ceil() - 1.0) * iv
    } else {
        (start.total_s() / iv).floor() * iv
    };
    let last = (end.total_s() / iv).ceil() * iv;
    let issues = ((last - first) / iv).round() as i64 + 1;
    let total_sats = w.planes * w.sats_per_plane;
    let mut ephs = Vec::new();
    for k in 0..issues {
        let total = first + k as f64 * iv;
        let week = (total / SECONDS_PER_WEEK).floor() as i32;
        let toe = total - week as f64 * SECONDS_PER_WEEK;
        let toe_t = GpsTime::new(week, toe);
        let since_ref = toe_t.diff_s(&ref_t);
        for plane in 0..w.planes {
            for slot in 0..w.sats_per_plane {
                let prn = (plane * w.sats_per_plane + slot + 1) as u8;
                // Inertial node longitude at the reference week start, then Omega0 for this
                // issue's week so that the orbit stays the same across week boundaries.
                let node = plane as f64 * 2.0 * PI / w.planes as f64;
                let omega0 =
                    node - OMEGA_E_DOT_RAD_S * (week - ref_t.week) as f64 * SECONDS_PER_WEEK;
                let u0 = slot as f64 * 2.0 * PI / w.sats_per_plane as f64
                    + plane as f64 * 2.0 * PI / total_sats as f64;
                let m0 = u0 + n0 * since_ref;
                let (af0_ref, af1) = clock(prn);
                let af1 = rinex_exact(af1);
                let af0 = rinex_exact(af0_ref + af1 * since_ref);
                let iode = (k.rem_euclid(256)) as f64;
                let mut e = Ephemeris {
                    sat: SatId {
                        system: w.system,
                        prn,
                    },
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
                    week,
                    sv_health: 0.0,
                    ..Default::default()
                };
                record(prn, &mut e);
                ephs.push(e);
            }
        }
    }
    ephs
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
    let w = Walker {
        system: System::Gps,
        radius_m: ORBIT_RADIUS_M,
        inclination_deg: INCLINATION_DEG,
        planes: PLANES,
        sats_per_plane: SATS_PER_PLANE,
        issue_interval_s: ISSUE_INTERVAL_S,
        strictly_before: false,
    };
    let ephs = walker_ephemerides(
        &w,
        start,
        end,
        |prn, e| {
            e.codes_l2 = 1.0;
            e.sv_accuracy_m = 2.0;
            e.tgd_s = rinex_exact((prn as i32 % 3 - 1) as f64 * 2.328_306_436_539e-9);
            e.iodc = e.iode;
            e.transmission_time_s = (e.toe_s - 7200.0).max(0.0);
            e.fit_interval_h = 4.0;
        },
        |prn| {
            (
                (prn as f64 - 12.5) * 1e-6,
                (prn as i32 % 5 - 2) as f64 * 1e-12,
            )
        },
    );
    NavData {
        ephemerides: ephs,
        iono_alpha: Some(alpha.map(rinex_header_exact)),
        iono_beta: Some(beta.map(rinex_header_exact)),
        iono_gal: None,
        leap_seconds: Some(crate::frames::GPS_LEAP_SECONDS_2017 as i32),
    }
}

/// Semi-major axis of the synthetic Galileo-like constellation (m), circular orbits.
pub const GALILEO_ORBIT_RADIUS_M: f64 = 29_600_000.0;
/// Its inclination (deg).
pub const GALILEO_INCLINATION_DEG: f64 = 56.0;
/// Its planes (Walker 24/3/1).
pub const GALILEO_PLANES: usize = 3;
/// Its satellites per plane.
pub const GALILEO_SATS_PER_PLANE: usize = 8;
/// Interval between its ephemeris issues (s): one an hour (Galileo uploads more often; the
/// synthetic orbits are exact, so the record chosen does not change the positions).
pub const GALILEO_ISSUE_INTERVAL_S: f64 = 3600.0;
/// Galileo's NeQuick coefficients ai0, ai1, ai2 written in the synthetic NAV header (those of
/// 2024-05-02 in the NYA1 test file): kept for other readers; coopnav and RTKLIB correct
/// Galileo with Klobuchar.
pub const GALILEO_NEQUICK_AI: [f64; 3] = [139.5, -0.058594, 0.014221];

/// The synthetic Galileo-like constellation covering `[start, end]`: Walker 24/3/1 at 56 deg,
/// circular orbits of 29 600 km, SVIDs 1-24 plane-major, I/NAV records (data sources 513:
/// E1-B, clock for E5b/E1) one an hour with SISA 3.12 m, the first strictly before `start`.
/// Clock terms: `af0 = (svid - 12.5) * 0.8e-6 s`, `af1 = (svid % 4 - 1.5) * 1e-12`, BGD
/// E5a/E1 = `(svid % 3 - 1) * 1.164153218269e-9 s` and BGD E5b/E1 = 0.9 of it (rounded as
/// RINEX keeps them).
pub fn synthetic_galileo(start: &GpsTime, end: &GpsTime) -> Vec<Ephemeris> {
    let w = Walker {
        system: System::Galileo,
        radius_m: GALILEO_ORBIT_RADIUS_M,
        inclination_deg: GALILEO_INCLINATION_DEG,
        planes: GALILEO_PLANES,
        sats_per_plane: GALILEO_SATS_PER_PLANE,
        issue_interval_s: GALILEO_ISSUE_INTERVAL_S,
        strictly_before: true,
    };
    walker_ephemerides(
        &w,
        start,
        end,
        |prn, e| {
            let bgd_a = (prn as i32 % 3 - 1) as f64 * 1.164_153_218_269e-9;
            e.codes_l2 = 513.0;
            e.sv_accuracy_m = 3.12;
            e.tgd_s = rinex_exact(bgd_a);
            e.iodc = rinex_exact(0.9 * bgd_a);
            e.transmission_time_s = (e.toe_s - 600.0).max(0.0);
        },
        |prn| {
            (
                (prn as f64 - 12.5) * 0.8e-6,
                (prn as i32 % 4) as f64 * 1e-12 - 1.5e-12,
            )
        },
    )
}

#[cfg(test)]
mod tests {
    use super::super::super::orbit::{sat_clock_s, sat_state, select_ephemeris};
    use super::*;

    /// Both synthetic constellations: circular orbits of their radius and inclination, and
    /// continuous orbits and clocks across issues and a week boundary.
    #[test]
    fn orbits_are_circular_inclined_and_continuous_across_issues_and_weeks() {
        // Spans a week boundary: Saturday 23:00 to Sunday 03:00.
        let start = GpsTime::new(2311, 604_800.0 - 3600.0);
        let end = start.add_s(4.0 * 3600.0);
        let gps = synthetic_nav(&start, &end, [1e-8; 4], [1e5; 4]).ephemerides;
        let gal = synthetic_galileo(&start, &end);
        for (ephs, system, radius, inc_deg) in [
            (&gps, System::Gps, ORBIT_RADIUS_M, INCLINATION_DEG),
            (
                &gal,
                System::Galileo,
                GALILEO_ORBIT_RADIUS_M,
                GALILEO_INCLINATION_DEG,
            ),
        ] {
            assert_eq!(ephs.len() % 24, 0);
            for prn in 1..=24u8 {
                let sat = SatId { system, prn };
                let mut t = start;
                while t.diff_s(&end) <= 0.0 {
                    let e = select_ephemeris(ephs, sat, &t).expect("ephemeris valid");
                    let s = sat_state(e, &t);
                    assert!((s.pos_m.norm() - radius).abs() < 1.0);
                    // Inclination from the inertial angular momentum direction.
                    let v_in =
                        s.vel_mps + Vector3::new(0.0, 0.0, OMEGA_E_DOT_RAD_S).cross(&s.pos_m);
                    let h = s.pos_m.cross(&v_in);
                    let inc = (h.z / h.norm()).acos().to_degrees();
                    assert!((inc - inc_deg).abs() < 1e-6, "{inc}");
                    // Neighbouring issues agree at their common time (orbit and clock).
                    for other in ephs.iter().filter(|o| o.sat == sat) {
                        if t.diff_s(&GpsTime::new(other.week, other.toe_s)).abs() <= 7200.0 {
                            let so = sat_state(other, &t);
                            assert!((so.pos_m - s.pos_m).norm() < 1e-3, "{sat} jumps");
                            assert!((sat_clock_s(other, &t) - sat_clock_s(e, &t)).abs() < 1e-15);
                        }
                    }
                    t = t.add_s(1800.0);
                }
            }
            // Clock terms are not all zero.
            assert!(ephs.iter().all(|e| e.af0_s != 0.0));
        }
    }

    use nalgebra::Vector3;
}
