//! Satellite position, velocity and clock from GPS and Galileo broadcast ephemeris
//! (IS-GPS-200, section 20.3.3.4.3 "User Algorithm for Ephemeris Determination" and
//! 20.3.3.3.3 for the clock; Galileo uses the same algorithm with its own gravitational
//! constant, Galileo OS SIS ICD 5.1.1 and 5.1.4).
//!
//! # References
//! - IS-GPS-200 (Revision N), Table 20-IV (ephemeris) and 20.3.3.3.3.1 (clock, relativistic
//!   term).
//! - Galileo OS SIS ICD (Issue 2.0), 5.1.1 (constants), 5.1.4 (clock), 5.1.5 (BGD).
use super::{Ephemeris, SatId, SatState, System, C_MPS, OMEGA_E_DOT_RAD_S};
use crate::frames::GpsTime;
use nalgebra::Vector3;

/// Relativistic clock correction constant F = -2 sqrt(mu) / c^2 (s/m^0.5), IS-GPS-200 value.
pub const F_REL_S_PER_SQRT_M: f64 = -4.442_807_633e-10;

/// Ephemerides further than this from their toe are not used for Galileo (s): RTKLIB
/// 2.4.3's `MAXDTOE_GAL`. (GPS uses the record's fit interval.)
pub const GALILEO_MAX_DTOE_S: f64 = 14_400.0;

/// The relativistic clock constant F of `system` (s/m^0.5): the IS-GPS-200 value for GPS,
/// `-2 sqrt(mu) / c^2` with Galileo's mu for Galileo.
fn f_rel(system: System) -> f64 {
    match system {
        System::Gps => F_REL_S_PER_SQRT_M,
        System::Galileo => -2.0 * system.mu_m3_s2().sqrt() / (C_MPS * C_MPS),
    }
}

/// The group delay an L1/E1 single-frequency user removes from the clock (s): GPS TGD;
/// Galileo BGD E5b/E1 for an I/NAV record (its clock is the E5b/E1 one, data source bit 9)
/// and BGD E5a/E1 for an F/NAV record, as RTKLIB 2.4.3 does.
pub fn group_delay_s(eph: &Ephemeris) -> f64 {
    match eph.sat.system {
        System::Gps => eph.tgd_s,
        System::Galileo => {
            if is_fnav(eph) {
                eph.tgd_s
            } else {
                eph.iodc
            }
        }
    }
}

/// Whether a Galileo record is F/NAV (data source bit 1, E5a), not I/NAV.
pub fn is_fnav(eph: &Ephemeris) -> bool {
    let ds = eph.codes_l2 as u32;
    ds & 0b10 != 0 && ds & 0b1 == 0
}

/// Seconds from `t_ref` (seconds of `ref_week`) to `t`, as the ephemeris algorithm wants them
/// (week crossovers handled by using full weeks).
fn tk_s(t: &GpsTime, ref_week: i32, ref_tow_s: f64) -> f64 {
    t.diff_s(&GpsTime {
        week: ref_week,
        tow_s: ref_tow_s,
    })
}

/// Solves Kepler's equation M = E - e sin E by Newton iteration.
pub fn eccentric_anomaly(m_rad: f64, e: f64) -> f64 {
    let mut ea = if e < 0.8 { m_rad } else { std::f64::consts::PI };
    for _ in 0..30 {
        let f = ea - e * ea.sin() - m_rad;
        let step = f / (1.0 - e * ea.cos());
        ea -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    ea
}

/// Satellite clock offset (s) at GPS time `t` for L1 C/A users: polynomial + relativistic
/// term - TGD.
pub fn sat_clock_s(eph: &Ephemeris, t: &GpsTime) -> f64 {
    let dt = t.diff_s(&eph.toc);
    let (_, ea) = anomalies(eph, t);
    let rel = f_rel(eph.sat.system) * eph.e * eph.sqrt_a * ea.sin();
    eph.af0_s + eph.af1 * dt + eph.af2 * dt * dt + rel - group_delay_s(eph)
}

fn anomalies(eph: &Ephemeris, t: &GpsTime) -> (f64, f64) {
    let a = eph.sqrt_a * eph.sqrt_a;
    let n0 = (eph.sat.system.mu_m3_s2() / (a * a * a)).sqrt();
    let tk = tk_s(t, eph.week, eph.toe_s);
    let mk = eph.m0_rad + (n0 + eph.delta_n_rad_s) * tk;
    (tk, eccentric_anomaly(mk, eph.e))
}

/// Satellite state at GPS time `t` (the signal's transmission time), in the ECEF frame of
/// that instant.
///
/// ```
/// use coopnav::gnss::{orbit::sat_state, Ephemeris};
/// use coopnav::frames::GpsTime;
/// let eph = Ephemeris { sat: coopnav::gnss::SatId::gps(1), sqrt_a: 26_560_000f64.sqrt(), week: 2300, toe_s: 0.0,
///     toc: GpsTime::new(2300, 0.0), i0_rad: 55f64.to_radians(), ..Default::default() };
/// let s = sat_state(&eph, &GpsTime::new(2300, 3600.0));
/// assert!((s.pos_m.norm() - 26_560_000.0).abs() < 1e-3);
/// ```
pub fn sat_state(eph: &Ephemeris, t: &GpsTime) -> SatState {
    let a = eph.sqrt_a * eph.sqrt_a;
    let n0 = (eph.sat.system.mu_m3_s2() / (a * a * a)).sqrt();
    let n = n0 + eph.delta_n_rad_s;
    let (tk, ea) = anomalies(eph, t);
    let e = eph.e;
    let (sin_e, cos_e) = ea.sin_cos();
    let den = 1.0 - e * cos_e;
    let nu = ((1.0 - e * e).sqrt() * sin_e).atan2(cos_e - e);
    let phi = nu + eph.omega_rad;
    let (s2p, c2p) = (2.0 * phi).sin_cos();
    let du = eph.cus_rad * s2p + eph.cuc_rad * c2p;
    let dr = eph.crs_m * s2p + eph.crc_m * c2p;
    let di = eph.cis_rad * s2p + eph.cic_rad * c2p;
    let u = phi + du;
    let r = a * den + dr;
    let i = eph.i0_rad + di + eph.idot_rad_s * tk;
    let (su, cu) = u.sin_cos();
    let xp = r * cu;
    let yp = r * su;
    let omega = eph.omega0_rad + (eph.omega_dot_rad_s - OMEGA_E_DOT_RAD_S) * tk
        - OMEGA_E_DOT_RAD_S * eph.toe_s;
    let (so, co) = omega.sin_cos();
    let (si, ci) = i.sin_cos();
    let pos = Vector3::new(xp * co - yp * ci * so, xp * so + yp * ci * co, yp * si);

    // Velocity: analytic derivatives of the same expressions (IS-GPS-200 Table 20-IV rates).
    let ea_dot = n / den;
    let nu_dot = ea_dot * (1.0 - e * e).sqrt() / den;
    let phi_dot = nu_dot;
    let du_dot = 2.0 * phi_dot * (eph.cus_rad * c2p - eph.cuc_rad * s2p);
    let dr_dot = 2.0 * phi_dot * (eph.crs_m * c2p - eph.crc_m * s2p);
    let di_dot = 2.0 * phi_dot * (eph.cis_rad * c2p - eph.cic_rad * s2p);
    let u_dot = phi_dot + du_dot;
    let r_dot = a * e * sin_e * ea_dot + dr_dot;
    let i_dot = eph.idot_rad_s + di_dot;
    let omega_dot = eph.omega_dot_rad_s - OMEGA_E_DOT_RAD_S;
    let xp_dot = r_dot * cu - r * su * u_dot;
    let yp_dot = r_dot * su + r * cu * u_dot;
    let vel = Vector3::new(
        xp_dot * co - yp_dot * ci * so + yp * si * so * i_dot - pos.y * omega_dot,
        xp_dot * so + yp_dot * ci * co - yp * si * co * i_dot + pos.x * omega_dot,
        yp_dot * si + yp * ci * i_dot,
    );

    let dt = t.diff_s(&eph.toc);
    let f = f_rel(eph.sat.system);
    let rel = f * e * eph.sqrt_a * sin_e;
    let rel_dot = f * e * eph.sqrt_a * cos_e * ea_dot;
    SatState {
        pos_m: pos,
        vel_mps: vel,
        clock_s: eph.af0_s + eph.af1 * dt + eph.af2 * dt * dt + rel - group_delay_s(eph),
        clock_drift: eph.af1 + 2.0 * eph.af2 * dt + rel_dot,
    }
}

/// Picks the ephemeris of `sat` valid at `t`: healthy, nearest toe first. GPS: |t - toe|
/// within the fit interval (2 h on each side when the interval is not given). Galileo, as
/// RTKLIB 2.4.3 selects by default: I/NAV records only, toe not after `t`, and
/// |t - toe| within [`GALILEO_MAX_DTOE_S`].
pub fn select_ephemeris<'a>(
    ephs: &'a [Ephemeris],
    sat: SatId,
    t: &GpsTime,
) -> Option<&'a Ephemeris> {
    ephs.iter()
        .filter(|e| e.sat == sat && e.sv_health == 0.0)
        .filter_map(|e| {
            let dt = tk_s(t, e.week, e.toe_s);
            let d = dt.abs();
            let ok = match sat.system {
                System::Gps => {
                    let half_fit = if e.fit_interval_h > 0.0 {
                        e.fit_interval_h * 1800.0
                    } else {
                        7200.0
                    };
                    d <= half_fit + 1.0
                }
                System::Galileo => !is_fnav(e) && dt > 0.0 && d <= GALILEO_MAX_DTOE_S,
            };
            ok.then_some((d, e))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, e)| e)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eph() -> Ephemeris {
        // PRN 2 broadcast ephemeris from RTKLIB's 07590920.05n (2005-04-02 00:00).
        Ephemeris {
            sat: SatId::gps(2),
            toc: GpsTime::from_calendar(2005, 4, 2, 0, 0, 0.0),
            af0_s: 3.371_760_249_14e-5,
            af1: 1.591_615_728_75e-12,
            af2: 0.0,
            iode: 89.0,
            crs_m: -1.253_125e1,
            delta_n_rad_s: 4.856_630_874_88e-9,
            m0_rad: -2.640_213_211_56,
            cuc_rad: -7.040_798_664_09e-7,
            e: 9.032_447_868_958e-3,
            cus_rad: 6.770_715_117_45e-6,
            sqrt_a: 5.153_702_932_36e3,
            toe_s: 518_400.0,
            cic_rad: -1.862_645_149_23e-8,
            omega0_rad: -2.996_015_429_08,
            cis_rad: 7.636_845_111_85e-8,
            i0_rad: 9.419_987_373_04e-1,
            crc_m: 2.3428125e2,
            omega_rad: 2.506_339_064_49,
            omega_dot_rad_s: -8.092_837_114_88e-9,
            idot_rad_s: 4.286_892_281_22e-11,
            week: 1316,
            ..Default::default()
        }
    }

    #[test]
    fn velocity_matches_finite_difference() {
        let e = eph();
        let t = GpsTime::new(1316, 520_000.0);
        let s0 = sat_state(&e, &t.add_s(-0.5));
        let s1 = sat_state(&e, &t.add_s(0.5));
        let s = sat_state(&e, &t);
        let fd = s1.pos_m - s0.pos_m;
        assert!(
            (fd - s.vel_mps).norm() < 1e-3,
            "velocity differs by {}",
            (fd - s.vel_mps).norm()
        );
        assert!((s.clock_drift - (s1.clock_s - s0.clock_s)).abs() < 1e-15);
        let r = s.pos_m.norm();
        assert!(r > 2.6e7 && r < 2.7e7);
    }

    #[test]
    fn kepler_solution_satisfies_equation() {
        for &(m, e) in &[(0.1, 0.0), (1.0, 0.01), (3.0, 0.3), (-2.0, 0.9)] {
            let ea = eccentric_anomaly(m, e);
            assert!((ea - e * ea.sin() - m).abs() < 1e-13);
        }
    }
}
