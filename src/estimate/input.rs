//! What an estimator receives per epoch: the group's pseudo-ranges with the satellite state
//! already computed from the navigation data, and the builder that makes it from RINEX logs.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use crate::frames::{ecef_to_geodetic, Geodetic, GpsTime, LocalFrame};
use crate::gnss::atmosphere::{klobuchar_delay_m, saastamoinen_delay_m};
use crate::gnss::orbit::{sat_state, select_ephemeris};
use crate::gnss::{NavData, ObsEpoch, C_MPS, OMEGA_E_DOT_RAD_S};
use nalgebra::Vector3;

/// One pseudo-range with the satellite's state and the broadcast corrections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Satellite PRN.
    pub prn: u8,
    /// Measured pseudo-range (m).
    pub pseudorange_m: f64,
    /// Satellite position at transmission time, expressed in the ECEF frame of the reception
    /// time (Earth rotation during the signal's flight applied) (m).
    pub sat_pos_ecef_m: Vector3<f64>,
    /// Satellite clock offset (s), relativity and TGD included: add `c * sat_clock_s`.
    pub sat_clock_s: f64,
    /// Broadcast (Klobuchar) ionospheric delay (m), 0 when the NAV file has no coefficients.
    pub iono_m: f64,
    /// Modelled tropospheric delay (m).
    pub tropo_m: f64,
    /// Elevation of the satellite seen from the group (rad).
    pub elevation_rad: f64,
}

impl Measurement {
    /// The pseudo-range with the broadcast corrections applied: geometric range + receiver
    /// clock + common bias C^j + noise.
    pub fn corrected_m(&self) -> f64 {
        self.pseudorange_m + C_MPS * self.sat_clock_s - self.iono_m - self.tropo_m
    }
}

/// One vehicle's pseudo-ranges at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleEpoch {
    /// Vehicle id (RINEX MARKER NAME).
    pub id: String,
    /// Its pseudo-ranges, any order, at most one per PRN.
    pub meas: Vec<Measurement>,
}

/// The whole group's pseudo-ranges at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupEpoch {
    /// Reception time.
    pub time: GpsTime,
    /// The vehicles that observed at this epoch.
    pub vehicles: Vec<VehicleEpoch>,
}

/// Builds one vehicle's measurements from a RINEX observation epoch and the navigation data.
///
/// `approx` is the receiver's approximate position (e.g. the map centre), used for the
/// elevation and the atmosphere models. Satellites without a valid ephemeris, with a zero
/// (missing) pseudo-range or below the horizon are left out.
pub fn vehicle_epoch(id: &str, obs: &ObsEpoch, nav: &NavData, approx: &Geodetic) -> VehicleEpoch {
    let frame = LocalFrame::new(*approx);
    let rx = approx.to_ecef();
    let mut meas = Vec::with_capacity(obs.sats.len());
    for s in &obs.sats {
        if !(s.pseudorange_m.is_finite() && s.pseudorange_m > 1.0e6) {
            continue;
        }
        let Some(eph) = select_ephemeris(&nav.ephemerides, s.prn, &obs.time) else {
            continue;
        };
        // Transmission time = reception time - pseudo-range / c - satellite clock (twice, so
        // the clock is evaluated at the right time).
        let mut t_tx = obs.time.add_s(-s.pseudorange_m / C_MPS);
        let clk0 = sat_state(eph, &t_tx).clock_s;
        t_tx = t_tx.add_s(-clk0);
        let st = sat_state(eph, &t_tx);
        // Earth rotation during the flight time: rotate the satellite into the receive frame.
        let tau = (st.pos_m - rx).norm() / C_MPS;
        let a = OMEGA_E_DOT_RAD_S * tau;
        let (sa, ca) = a.sin_cos();
        let p = Vector3::new(
            ca * st.pos_m.x + sa * st.pos_m.y,
            -sa * st.pos_m.x + ca * st.pos_m.y,
            st.pos_m.z,
        );
        let enu = frame.ecef_to_enu(&p);
        let el = (enu.z / enu.norm()).asin();
        if el <= 0.0 {
            continue;
        }
        let az = enu.x.atan2(enu.y);
        let iono = match (nav.iono_alpha, nav.iono_beta) {
            (Some(al), Some(be)) => klobuchar_delay_m(
                &al,
                &be,
                approx.lat_rad,
                approx.lon_rad,
                az,
                el,
                obs.time.tow_s,
            ),
            _ => 0.0,
        };
        let tropo = saastamoinen_delay_m(approx.lat_rad, approx.height_m, el);
        meas.push(Measurement {
            prn: s.prn,
            pseudorange_m: s.pseudorange_m,
            sat_pos_ecef_m: p,
            sat_clock_s: st.clock_s,
            iono_m: iono,
            tropo_m: tropo,
            elevation_rad: el,
        });
    }
    meas.sort_by_key(|m| m.prn);
    meas.dedup_by_key(|m| m.prn);
    VehicleEpoch {
        id: id.to_string(),
        meas,
    }
}

/// Elevation of an ECEF point seen from `from` (ECEF) (rad).
pub fn elevation_rad(from: &Vector3<f64>, sat: &Vector3<f64>) -> f64 {
    let g = ecef_to_geodetic(from);
    let enu = LocalFrame::new(g).ecef_to_enu(sat);
    (enu.z / enu.norm()).asin()
}

/// The group's epochs from every vehicle's observation log: epochs whose times agree within
/// 1 ms form one group epoch (vehicle ids are the logs' MARKER NAMEs), in time order.
pub fn group_epochs(
    logs: &[crate::gnss::ObsLog],
    nav: &NavData,
    approx: &Geodetic,
) -> Vec<GroupEpoch> {
    let mut all: Vec<(GpsTime, usize, &ObsEpoch)> = logs
        .iter()
        .enumerate()
        .flat_map(|(i, l)| {
            l.epochs
                .iter()
                .filter(|e| e.flag <= 1)
                .map(move |e| (e.time, i, e))
        })
        .collect();
    all.sort_by(|a, b| a.0.total_s().total_cmp(&b.0.total_s()).then(a.1.cmp(&b.1)));
    let mut out: Vec<GroupEpoch> = Vec::new();
    for (t, i, e) in all {
        let ve = vehicle_epoch(&logs[i].header.marker_name, e, nav, approx);
        match out.last_mut() {
            Some(g) if t.diff_s(&g.time).abs() < 1e-3 => {
                if !g.vehicles.iter().any(|v| v.id == ve.id) {
                    g.vehicles.push(ve);
                }
            }
            _ => out.push(GroupEpoch {
                time: t,
                vehicles: vec![ve],
            }),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::DEFAULT_ORIGIN;
    use crate::gnss::{ObsHeader, ObsLog, SatObs};

    #[test]
    fn builder_undoes_light_time_earth_rotation_and_satellite_clock() {
        let ephs = crate::estimate::synthetic::constellation(2300);
        let rx = DEFAULT_ORIGIN.to_ecef();
        let t_rx = GpsTime::new(2300, 30_000.0);
        let nav = NavData {
            ephemerides: ephs.clone(),
            ..Default::default()
        };
        let mut sats = Vec::new();
        let mut expect = Vec::new();
        for e in &ephs {
            let mut tau = 0.07;
            let mut p = Vector3::zeros();
            for _ in 0..10 {
                let s = sat_state(e, &t_rx.add_s(-tau));
                let a = OMEGA_E_DOT_RAD_S * tau;
                p = Vector3::new(
                    a.cos() * s.pos_m.x + a.sin() * s.pos_m.y,
                    -a.sin() * s.pos_m.x + a.cos() * s.pos_m.y,
                    s.pos_m.z,
                );
                tau = (p - rx).norm() / C_MPS;
            }
            if elevation_rad(&rx, &p) <= 0.0 {
                continue;
            }
            let clk = sat_state(e, &t_rx.add_s(-tau)).clock_s;
            sats.push(SatObs {
                prn: e.prn,
                pseudorange_m: C_MPS * tau - C_MPS * clk,
                doppler_hz: None,
                snr_dbhz: None,
            });
            expect.push((e.prn, (p - rx).norm()));
        }
        assert!(sats.len() >= 4);
        let log = ObsLog {
            header: ObsHeader {
                marker_name: "car".into(),
                ..Default::default()
            },
            epochs: vec![ObsEpoch {
                time: t_rx,
                flag: 0,
                sats,
            }],
        };
        let g = group_epochs(&[log.clone(), log], &nav, &DEFAULT_ORIGIN);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].vehicles.len(), 1, "same marker twice is one vehicle");
        for m in &g[0].vehicles[0].meas {
            let want = expect.iter().find(|(p, _)| *p == m.prn).unwrap().1;
            let got = m.corrected_m() + m.iono_m + m.tropo_m;
            assert!(
                (got - (m.sat_pos_ecef_m - rx).norm()).abs() < 1e-3,
                "prn {}",
                m.prn
            );
            assert!((got - want).abs() < 1e-3, "prn {}: {got} vs {want}", m.prn);
        }
    }
}
