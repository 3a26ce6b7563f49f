//! WGS-84 ellipsoid conversions.
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// WGS-84 semi-major axis (m).
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// WGS-84 first eccentricity squared.
pub const WGS84_E2: f64 = WGS84_F * (2.0 - WGS84_F);

/// A geodetic position on the WGS-84 ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Geodetic {
    /// Latitude (rad, north positive).
    pub lat_rad: f64,
    /// Longitude (rad, east positive).
    pub lon_rad: f64,
    /// Height above the ellipsoid (m).
    pub height_m: f64,
}

impl Geodetic {
    /// Builds a position from degrees and metres.
    pub fn from_degrees(lat_deg: f64, lon_deg: f64, height_m: f64) -> Self {
        Geodetic {
            lat_rad: lat_deg.to_radians(),
            lon_rad: lon_deg.to_radians(),
            height_m,
        }
    }
    /// Latitude in degrees.
    pub fn lat_deg(&self) -> f64 {
        self.lat_rad.to_degrees()
    }
    /// Longitude in degrees.
    pub fn lon_deg(&self) -> f64 {
        self.lon_rad.to_degrees()
    }
    /// Earth-centred, Earth-fixed position (m).
    ///
    /// ```
    /// use coopnav::frames::Geodetic;
    /// let p = Geodetic::from_degrees(0.0, 0.0, 0.0).to_ecef();
    /// assert!((p.x - 6_378_137.0).abs() < 1e-6);
    /// ```
    pub fn to_ecef(&self) -> Vector3<f64> {
        let (sl, cl) = self.lat_rad.sin_cos();
        let (so, co) = self.lon_rad.sin_cos();
        let n = WGS84_A_M / (1.0 - WGS84_E2 * sl * sl).sqrt();
        Vector3::new(
            (n + self.height_m) * cl * co,
            (n + self.height_m) * cl * so,
            (n * (1.0 - WGS84_E2) + self.height_m) * sl,
        )
    }
}

/// ECEF (m) to geodetic, by fixed-point iteration on latitude (converges to well below 1 mm
/// in a few iterations anywhere above the Earth's centre region).
pub fn ecef_to_geodetic(p: &Vector3<f64>) -> Geodetic {
    let r_xy = (p.x * p.x + p.y * p.y).sqrt();
    let lon = p.y.atan2(p.x);
    if r_xy < 1e-9 {
        let b = WGS84_A_M * (1.0 - WGS84_F);
        let lat = if p.z >= 0.0 {
            std::f64::consts::FRAC_PI_2
        } else {
            -std::f64::consts::FRAC_PI_2
        };
        return Geodetic {
            lat_rad: lat,
            lon_rad: 0.0,
            height_m: p.z.abs() - b,
        };
    }
    let mut lat = p.z.atan2(r_xy * (1.0 - WGS84_E2));
    for _ in 0..10 {
        let sl = lat.sin();
        let n = WGS84_A_M / (1.0 - WGS84_E2 * sl * sl).sqrt();
        let h = r_xy / lat.cos() - n;
        let new_lat = p.z.atan2(r_xy * (1.0 - WGS84_E2 * n / (n + h)));
        let done = (new_lat - lat).abs() < 1e-14;
        lat = new_lat;
        if done {
            break;
        }
    }
    // Recompute height with the final latitude, robust near the poles.
    let (sl, cl) = lat.sin_cos();
    let n = WGS84_A_M / (1.0 - WGS84_E2 * sl * sl).sqrt();
    let h = if cl.abs() > 1e-3 {
        r_xy / cl - n
    } else {
        p.z / sl - n * (1.0 - WGS84_E2)
    };
    Geodetic {
        lat_rad: lat,
        lon_rad: lon,
        height_m: h,
    }
}

/// A local East-North-Up frame tangent to the ellipsoid at an origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalFrame {
    origin: Geodetic,
    origin_ecef: Vector3<f64>,
    /// Rotation taking ECEF vectors to ENU vectors (rows: east, north, up).
    enu_from_ecef: Matrix3<f64>,
}

impl LocalFrame {
    /// The ENU frame at `origin`.
    pub fn new(origin: Geodetic) -> Self {
        let (sl, cl) = origin.lat_rad.sin_cos();
        let (so, co) = origin.lon_rad.sin_cos();
        let enu_from_ecef =
            Matrix3::new(-so, co, 0.0, -sl * co, -sl * so, cl, cl * co, cl * so, sl);
        LocalFrame {
            origin,
            origin_ecef: origin.to_ecef(),
            enu_from_ecef,
        }
    }
    /// The frame's origin.
    pub fn origin(&self) -> Geodetic {
        self.origin
    }
    /// The origin in ECEF (m).
    pub fn origin_ecef(&self) -> Vector3<f64> {
        self.origin_ecef
    }
    /// Rotation matrix from ECEF to ENU (rows are the east, north and up unit vectors).
    pub fn enu_from_ecef(&self) -> &Matrix3<f64> {
        &self.enu_from_ecef
    }
    /// ECEF position (m) to ENU coordinates (m) relative to the origin.
    pub fn ecef_to_enu(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.enu_from_ecef * (p - self.origin_ecef)
    }
    /// ENU coordinates (m) to an ECEF position (m).
    pub fn enu_to_ecef(&self, enu: &Vector3<f64>) -> Vector3<f64> {
        self.origin_ecef + self.enu_from_ecef.transpose() * enu
    }
    /// ECEF direction vector to ENU (rotation only).
    pub fn rotate_to_enu(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.enu_from_ecef * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn geodetic_ecef_round_trip(lat in -89.9f64..89.9, lon in -180.0f64..180.0, h in -500.0f64..30_000.0) {
            let g = Geodetic::from_degrees(lat, lon, h);
            let back = ecef_to_geodetic(&g.to_ecef());
            let d = (back.to_ecef() - g.to_ecef()).norm();
            prop_assert!(d < 1e-3, "round trip moved {d} m");
            prop_assert!((back.height_m - h).abs() < 1e-3);
        }

        #[test]
        fn enu_round_trip(lat in -80.0f64..80.0, lon in -180.0f64..180.0, e in -5e4f64..5e4, n in -5e4f64..5e4, u in -100.0f64..100.0) {
            let f = LocalFrame::new(Geodetic::from_degrees(lat, lon, 100.0));
            let enu = Vector3::new(e, n, u);
            let back = f.ecef_to_enu(&f.enu_to_ecef(&enu));
            prop_assert!((back - enu).norm() < 1e-3);
        }
    }

    #[test]
    fn up_is_up() {
        let f = LocalFrame::new(Geodetic::from_degrees(42.3, -83.7, 250.0));
        let above = Geodetic::from_degrees(42.3, -83.7, 260.0).to_ecef();
        let enu = f.ecef_to_enu(&above);
        assert!((enu.z - 10.0).abs() < 1e-6 && enu.x.abs() < 1e-6 && enu.y.abs() < 1e-6);
    }
}
