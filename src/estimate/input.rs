//! What an estimator receives per epoch: the group's pseudo-ranges with the satellite state
//! already computed from the navigation data, and the builder that makes it from RINEX logs.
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
