//! What an estimator receives per epoch: the group's pseudo-ranges with the satellite state
//! already computed from the navigation data, and the builder that makes it from RINEX logs.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use crate::frames::{ecef_to_geodetic, Geodetic, GpsTime, LocalFrame};
use crate::gnss::observation::{self, az_el_rad, enu_rows, Atmosphere};
use crate::gnss::{NavData, ObsEpoch, C_MPS, L1_HZ};
use nalgebra::Vector3;

/// One pseudo-range with the satellite's state and the broadcast corrections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Satellite PRN.
    pub prn: u8,
    /// Measured pseudo-range (m).
    pub pseudorange_m: f64,
    /// Satellite position at transmission time, in the ECEF frame of the transmission time
    /// (m). The range to a receiver is [`Measurement::range_m`]: the Earth's rotation during
    /// the signal's flight enters as the Sagnac term ([`observation::range_m`]).
    pub sat_pos_ecef_m: Vector3<f64>,
    /// Satellite clock offset (s), relativity and TGD included: add `c * sat_clock_s`.
    pub sat_clock_s: f64,
    /// Broadcast (Klobuchar) ionospheric delay (m), 0 when the NAV file has no coefficients.
    pub iono_m: f64,
    /// Modelled tropospheric delay (m).
    pub tropo_m: f64,
    /// Elevation of the satellite seen from the group (rad).
    pub elevation_rad: f64,
    /// Satellite velocity (m/s) in the ECEF frame of reception.
    pub sat_vel_ecef_mps: Vector3<f64>,
    /// Pseudo-range rate from the Doppler (m/s; GPS L1 and Galileo E1 share the carrier
    /// [`L1_HZ`]), satellite clock drift removed:
    /// `-lambda D + c dts/dt` = range rate + receiver clock drift + noise. `None` where the
    /// log has no Doppler.
    pub range_rate_mps: Option<f64>,
}

impl Measurement {
    /// The pseudo-range with the broadcast corrections applied: geometric range + receiver
    /// clock + common bias C^j + noise.
    pub fn corrected_m(&self) -> f64 {
        self.pseudorange_m + C_MPS * self.sat_clock_s - self.iono_m - self.tropo_m
    }

    /// Geometric range (m) from a receiver at `rx_ecef_m` to the satellite, Sagnac included.
    pub fn range_m(&self, rx_ecef_m: &Vector3<f64>) -> f64 {
        observation::range_m(&self.sat_pos_ecef_m, rx_ecef_m)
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

/// Builds one vehicle's measurements from a RINEX observation epoch and the navigation data,
/// with the shared observation model ([`observation`]).
///
/// `approx` is the receiver's approximate position (e.g. the map centre), used for the
/// elevation and the atmosphere models. Satellites without a valid ephemeris, with a zero
/// (missing) pseudo-range or below the horizon are left out.
pub fn vehicle_epoch(id: &str, obs: &ObsEpoch, nav: &NavData, approx: &Geodetic) -> VehicleEpoch {
    let rx = approx.to_ecef();
    let enu = enu_rows(approx);
    let atmosphere = Atmosphere::new(nav, true, true);
    let mut meas = Vec::with_capacity(obs.sats.len());
    for s in observation::epoch_satellites(obs, nav) {
        let (az, el) = az_el_rad(&enu, &(s.pos_ecef_m - rx).normalize());
        if el <= 0.0 {
            continue;
        }
        let (iono, tropo) = atmosphere.delays_m(approx, az, el, obs.time.tow_s);
        meas.push(Measurement {
            prn: s.eph.sat.prn,
            pseudorange_m: s.pseudorange_m,
            sat_pos_ecef_m: s.pos_ecef_m,
            sat_clock_s: s.clock_s,
            iono_m: iono,
            tropo_m: tropo,
            elevation_rad: el,
            sat_vel_ecef_mps: receive_frame(&s.vel_ecef_mps, s.pseudorange_m / C_MPS),
            range_rate_mps: s
                .doppler_hz
                .map(|d| -d * C_MPS / L1_HZ + C_MPS * s.clock_drift),
        });
    }
    meas.sort_by_key(|m| m.prn);
    meas.dedup_by_key(|m| m.prn);
    VehicleEpoch {
        id: id.to_string(),
        meas,
    }
}

/// An ECEF-of-transmission vector in the ECEF frame of reception, `flight_s` later: rotated
/// by the Earth's turn during the flight (about 2 cm/s on a satellite's velocity, the size of a good
/// receiver's Doppler noise).
fn receive_frame(v: &Vector3<f64>, flight_s: f64) -> Vector3<f64> {
    let (sn, cs) = (crate::gnss::OMEGA_E_DOT_RAD_S * flight_s).sin_cos();
    Vector3::new(cs * v.x + sn * v.y, -sn * v.x + cs * v.y, v.z)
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
    use crate::gnss::observation::light_time_geometry;
    use crate::gnss::{ObsHeader, ObsLog, SatObs};

    #[test]
    fn builder_undoes_light_time_earth_rotation_and_satellite_clock() {
        let t_rx = GpsTime::new(2300, 30_000.0);
        let nav = crate::testkit::constellation(t_rx);
        let rx = DEFAULT_ORIGIN.to_ecef();
        let mut sats = Vec::new();
        let mut expect = Vec::new();
        for e in nav.ephemerides.iter().filter(|e| e.toe_s == 28_800.0) {
            let (s, rho, _) = light_time_geometry(e, &t_rx, &rx);
            if elevation_rad(&rx, &s.pos_m) <= 0.0 {
                continue;
            }
            sats.push(SatObs {
                sat: e.sat,
                pseudorange_m: rho - C_MPS * s.clock_s,
                doppler_hz: None,
                snr_dbhz: None,
            });
            expect.push((e.sat.prn, rho));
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
            zero_pseudoranges: 0,
        };
        let g = group_epochs(&[log.clone(), log], &nav, &DEFAULT_ORIGIN);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].vehicles.len(), 1, "same marker twice is one vehicle");
        for m in &g[0].vehicles[0].meas {
            let want = expect.iter().find(|(p, _)| *p == m.prn).unwrap().1;
            let got = m.corrected_m() + m.iono_m + m.tropo_m;
            assert!((got - m.range_m(&rx)).abs() < 1e-3, "prn {}", m.prn);
            assert!((got - want).abs() < 1e-3, "prn {}: {got} vs {want}", m.prn);
        }
    }

    /// Dopplers made as a receiver records them (true range rate of the moving receiver,
    /// its clock drift, the satellite's clock drift) give back the receiver's net velocity
    /// and drift through the builder and [`VehicleGeometry::velocity_fix`], and a faulty
    /// Doppler is left out.
    #[test]
    fn doppler_velocity_fix_recovers_the_receiver_velocity() {
        use crate::estimate::geom::{VehicleGeometry, DOPPLER_FALSE_ALARM};
        use crate::frames::{NetLocation, NetProjection};
        let t_rx = GpsTime::new(2300, 30_000.0);
        let nav = crate::testkit::constellation(t_rx);
        let loc = NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        };
        let proj = NetProjection::from_location(&loc, None).unwrap();
        let xy = [120.0, -40.0];
        let (vx, vy, drift) = (13.0, -4.5, 2.5);
        let rx = proj.net_to_ecef([xy[0], xy[1], 0.0]);
        let v_rx = proj.ecef_jacobian_xy([xy[0], xy[1], 0.0]) * nalgebra::Vector2::new(vx, vy);
        let make = |fault_prn: Option<u8>| {
            let mut sats = Vec::new();
            for e in nav.ephemerides.iter().filter(|e| e.toe_s == 28_800.0) {
                let (s, rho, _) = light_time_geometry(e, &t_rx, &rx);
                if elevation_rad(&rx, &s.pos_m) <= 0.0 {
                    continue;
                }
                let los = (s.pos_m - rx) / rho;
                let rate = (s.vel_mps - v_rx).dot(&los);
                let mut d = -(rate + drift - C_MPS * s.clock_drift) * L1_HZ / C_MPS;
                if Some(e.sat.prn) == fault_prn {
                    d += 40.0;
                }
                sats.push(SatObs {
                    sat: e.sat,
                    pseudorange_m: rho - C_MPS * s.clock_s,
                    doppler_hz: Some(d),
                    snr_dbhz: None,
                });
            }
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
                zero_pseudoranges: 0,
            };
            let origin = proj.net_to_geodetic([0.0, 0.0, 0.0]);
            let g = group_epochs(&[log], &nav, &origin);
            VehicleGeometry::new(&proj, xy, 0.0, &g[0].vehicles[0], 0.0)
        };
        let geom = make(None);
        assert!(geom.sats.len() >= 6, "{} satellites", geom.sats.len());
        let f = geom.velocity_fix(0.05, DOPPLER_FALSE_ALARM).unwrap();
        assert_eq!(f.used as usize, geom.sats.len());
        let want = [vx, vy, drift];
        for k in 0..3 {
            assert!(
                (f.mean[k] - want[k]).abs() < 2e-3,
                "{k}: {} vs {}",
                f.mean[k],
                want[k]
            );
        }
        let bad = geom.sats[2].prn;
        let g2 = make(Some(bad));
        let f = g2.velocity_fix(0.05, DOPPLER_FALSE_ALARM).unwrap();
        assert_eq!(
            f.used as usize,
            g2.sats.len() - 1,
            "the faulty Doppler is left out"
        );
        for k in 0..3 {
            assert!(
                (f.mean[k] - want[k]).abs() < 2e-3,
                "{k}: {} vs {}",
                f.mean[k],
                want[k]
            );
        }
        // Without Dopplers there is no fix.
        assert!(g2.velocity_fix(0.0, DOPPLER_FALSE_ALARM).is_none());
    }
}
