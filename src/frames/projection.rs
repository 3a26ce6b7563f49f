//! SUMO net coordinates <-> geodetic through the network's `<location>` element.
//!
//! Net coordinates are projected coordinates shifted by `netOffset`:
//! `net = projected + netOffset`. With `projParameter="!"` the network has no projection; coopnav
//! then treats net x, y as East, North (m) of a tangent plane at a configured origin
//! ([`DEFAULT_ORIGIN`] unless the user gives one).
//!
//! Any other `projParameter` is a PROJ.4 string (SUMO writes e.g.
//! `+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs` for OSM imports, or
//! `+proj=tmerc +lat_0=.. +lon_0=.. +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m`), evaluated by the
//! pure-Rust `proj4rs` crate: projected x, y are converted to WGS-84 longitude and latitude, and
//! net z is taken as the height above the ellipsoid (the paper's flat-world convention: SUMO's z
//! is whatever height the network carries).
//!
//! # References
//! - SUMO documentation, "Geo-Coordinates" and the network file format (`<location>`).
//! - PROJ, transverse Mercator (Poder/Engsager algorithm, which `proj4rs` uses for `utm`/`tmerc`).
use super::{ecef_to_geodetic, Geodetic, LocalFrame};
use nalgebra::{Matrix3x2, Vector3};
use serde::{Deserialize, Serialize};

/// Origin used for networks without a projection when none is configured: the University of
/// Michigan's Mcity test facility, Ann Arbor (42.2995 N, 83.6983 W, 260 m), near where the
/// paper's authors worked.
pub const DEFAULT_ORIGIN: Geodetic = Geodetic {
    lat_rad: 42.2995 * std::f64::consts::PI / 180.0,
    lon_rad: -83.6983 * std::f64::consts::PI / 180.0,
    height_m: 260.0,
};

/// The `<location>` element of a SUMO network, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct NetLocation {
    /// `netOffset`: net x,y = projected x,y + offset (m).
    pub net_offset_m: [f64; 2],
    /// `convBoundary`: xmin, ymin, xmax, ymax in net coordinates (m).
    pub conv_boundary: [f64; 4],
    /// `origBoundary`: bounds in the original (often geodetic, degrees) coordinates.
    pub orig_boundary: [f64; 4],
    /// `projParameter`: a proj string, or `!` for none.
    pub proj_parameter: String,
}

/// Largest absolute net coordinate or offset (m), the bound of SUMO's readers: net coordinates
/// are a local projection (UTM northings reach 1e7 m).
pub const MAX_NET_COORD_M: f64 = 1.0e8;

/// Errors building or evaluating a projection.
#[derive(Debug, thiserror::Error)]
pub enum ProjectionError {
    /// The proj string could not be used.
    #[error("unsupported projParameter {proj:?}: {message}")]
    Unsupported {
        /// The proj string.
        proj: String,
        /// Why.
        message: String,
    },
    /// The location's offset is not finite or beyond +-[`MAX_NET_COORD_M`] (a file's
    /// `netOffset` is refused by the reader first; this guards locations built in code).
    #[error("netOffset {offset:?}: coordinates within +-1e8 m expected")]
    Offset {
        /// The offset (m).
        offset: [f64; 2],
    },
    /// The origin of a network without projection is not a finite geodetic position.
    #[error("origin latitude {lat_deg} deg, longitude {lon_deg} deg, height {height_m} m: a finite position on the Earth expected")]
    Origin {
        /// Latitude (deg).
        lat_deg: f64,
        /// Longitude (deg).
        lon_deg: f64,
        /// Height (m).
        height_m: f64,
    },
    /// A point could not be converted (outside the projection's domain).
    #[error("projection {proj:?} failed at {point:?}: {message}")]
    Transform {
        /// The proj string.
        proj: String,
        /// The input point (net x, y, z in m, or longitude, latitude in degrees and height).
        point: [f64; 3],
        /// Why.
        message: String,
    },
}

/// A PROJ.4 projection and the WGS-84 geographic system it is evaluated against.
#[derive(Clone)]
struct ProjString {
    text: String,
    projected: proj4rs::proj::Proj,
    wgs84: proj4rs::proj::Proj,
}

impl std::fmt::Debug for ProjString {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("ProjString").field(&self.text).finish()
    }
}

#[derive(Debug, Clone)]
enum Kind {
    /// Tangent plane at an origin: net x,y (minus offset) = East, North.
    Tangent(LocalFrame),
    /// A proj string: net x,y (minus offset) = projected x,y.
    Proj(Box<ProjString>),
}

/// Converts between net coordinates (x, y, z in m) and geodetic / ECEF positions.
///
/// ```
/// use coopnav::frames::{NetLocation, NetProjection};
/// let loc = NetLocation {
///     net_offset_m: [-500000.0, 0.0],
///     proj_parameter: "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs".into(),
///     ..Default::default()
/// };
/// let p = NetProjection::from_location(&loc, None).unwrap();
/// // Net (0, 0) is UTM easting 500 km, northing 0: the equator on zone 32's meridian, 9 deg E.
/// let g = p.net_to_geodetic([0.0, 0.0, 0.0]);
/// assert!(g.lat_deg().abs() < 1e-9 && (g.lon_deg() - 9.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone)]
pub struct NetProjection {
    kind: Kind,
    net_offset_m: [f64; 2],
}

impl NetProjection {
    /// Builds the projection of a network. `origin` is used when the network has no projection
    /// (`projParameter="!"` or empty); `None` means [`DEFAULT_ORIGIN`]. Any other
    /// `projParameter` must be a proj string that `proj4rs` understands (UTM, tmerc, and the
    /// other common PROJ.4 projections) with an inverse.
    pub fn from_location(
        loc: &NetLocation,
        origin: Option<Geodetic>,
    ) -> Result<Self, ProjectionError> {
        if !loc.net_offset_m.iter().all(|v| v.abs() <= MAX_NET_COORD_M) {
            return Err(ProjectionError::Offset {
                offset: loc.net_offset_m,
            });
        }
        if let Some(o) = origin.filter(|o| {
            !(o.lat_rad.abs() <= std::f64::consts::FRAC_PI_2
                && o.lon_rad.abs() <= 2.0 * std::f64::consts::PI
                && o.height_m.abs() <= MAX_NET_COORD_M)
        }) {
            return Err(ProjectionError::Origin {
                lat_deg: o.lat_deg(),
                lon_deg: o.lon_deg(),
                height_m: o.height_m,
            });
        }
        let p = loc.proj_parameter.trim();
        if p.is_empty() || p == "!" {
            return Ok(NetProjection {
                kind: Kind::Tangent(LocalFrame::new(origin.unwrap_or(DEFAULT_ORIGIN))),
                net_offset_m: loc.net_offset_m,
            });
        }
        let unsupported = |message: String| ProjectionError::Unsupported {
            proj: p.to_string(),
            message,
        };
        if !p.starts_with('+') {
            return Err(unsupported(
                "expected a PROJ.4 string starting with '+' or \"!\"".into(),
            ));
        }
        let projected =
            proj4rs::proj::Proj::from_proj_string(p).map_err(|e| unsupported(e.to_string()))?;
        if projected.is_latlong() || projected.is_geocent() {
            return Err(unsupported(
                "expected a projected system (net coordinates are metres)".into(),
            ));
        }
        if !projected.has_inverse() {
            return Err(unsupported("the projection has no inverse".into()));
        }
        let wgs84 = proj4rs::proj::Proj::from_proj_string("+proj=longlat +datum=WGS84 +no_defs")
            .map_err(|e| unsupported(e.to_string()))?;
        let proj = NetProjection {
            kind: Kind::Proj(Box::new(ProjString {
                text: p.to_string(),
                projected,
                wgs84,
            })),
            net_offset_m: loc.net_offset_m,
        };
        // Check once that the projection evaluates at the centre of the network.
        let b = loc.conv_boundary;
        let centre = [0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0];
        let g = proj.try_net_to_geodetic(centre)?;
        proj.try_geodetic_to_net(&g)?;
        Ok(proj)
    }

    /// Whether the network has a real projection (a proj string), as opposed to the tangent
    /// plane at a configured origin used for `projParameter="!"`.
    pub fn is_projected(&self) -> bool {
        matches!(self.kind, Kind::Proj(_))
    }

    /// Net coordinates (m; z = height above the ellipsoid) to geodetic.
    ///
    /// Points outside a proj string's domain (thousands of km away) give NaN; use
    /// [`NetProjection::try_net_to_geodetic`] to get an error instead.
    pub fn net_to_geodetic(&self, net: [f64; 3]) -> Geodetic {
        self.try_net_to_geodetic(net).unwrap_or(Geodetic {
            lat_rad: f64::NAN,
            lon_rad: f64::NAN,
            height_m: f64::NAN,
        })
    }

    /// Net coordinates (m) to geodetic, or an error where the projection cannot be evaluated.
    pub fn try_net_to_geodetic(&self, net: [f64; 3]) -> Result<Geodetic, ProjectionError> {
        match &self.kind {
            Kind::Tangent(_) => Ok(ecef_to_geodetic(&self.net_to_ecef(net))),
            Kind::Proj(ps) => {
                let mut pt = (
                    net[0] - self.net_offset_m[0],
                    net[1] - self.net_offset_m[1],
                    net[2],
                );
                let fail = |message: String| ProjectionError::Transform {
                    proj: ps.text.clone(),
                    point: net,
                    message,
                };
                proj4rs::transform::transform(&ps.projected, &ps.wgs84, &mut pt)
                    .map_err(|e| fail(e.to_string()))?;
                if !(pt.0.is_finite() && pt.1.is_finite() && pt.2.is_finite()) {
                    return Err(fail("not finite".into()));
                }
                Ok(Geodetic {
                    lat_rad: pt.1,
                    lon_rad: pt.0,
                    height_m: pt.2,
                })
            }
        }
    }

    /// Net coordinates (m) to ECEF (m).
    pub fn net_to_ecef(&self, net: [f64; 3]) -> Vector3<f64> {
        match &self.kind {
            Kind::Tangent(f) => {
                let x = net[0] - self.net_offset_m[0];
                let y = net[1] - self.net_offset_m[1];
                // z is an ellipsoidal height: step along the local vertical from the tangent
                // plane point so that the result has height z.
                let p = f.enu_to_ecef(&Vector3::new(x, y, 0.0));
                let g = ecef_to_geodetic(&p);
                Geodetic {
                    height_m: net[2],
                    ..g
                }
                .to_ecef()
            }
            Kind::Proj(_) => self.net_to_geodetic(net).to_ecef(),
        }
    }

    /// Geodetic to net coordinates (m).
    ///
    /// Points outside a proj string's domain give NaN; use
    /// [`NetProjection::try_geodetic_to_net`] to get an error instead.
    pub fn geodetic_to_net(&self, g: &Geodetic) -> [f64; 3] {
        self.try_geodetic_to_net(g).unwrap_or([f64::NAN; 3])
    }

    /// Geodetic to net coordinates (m), or an error where the projection cannot be evaluated.
    pub fn try_geodetic_to_net(&self, g: &Geodetic) -> Result<[f64; 3], ProjectionError> {
        match &self.kind {
            Kind::Tangent(f) => {
                let ground = Geodetic {
                    height_m: 0.0,
                    ..*g
                }
                .to_ecef();
                // Invert the tangent-plane mapping: a few fixed-point steps on (x, y).
                let mut xy = f.ecef_to_enu(&ground);
                for _ in 0..4 {
                    let p = ecef_to_geodetic(&f.enu_to_ecef(&Vector3::new(xy.x, xy.y, 0.0)));
                    let back = Geodetic { height_m: 0.0, ..p }.to_ecef();
                    let d = f.ecef_to_enu(&ground) - f.ecef_to_enu(&back);
                    xy.x += d.x;
                    xy.y += d.y;
                }
                Ok([
                    xy.x + self.net_offset_m[0],
                    xy.y + self.net_offset_m[1],
                    g.height_m,
                ])
            }
            Kind::Proj(ps) => {
                let mut pt = (g.lon_rad, g.lat_rad, g.height_m);
                let fail = |message: String| ProjectionError::Transform {
                    proj: ps.text.clone(),
                    point: [g.lon_deg(), g.lat_deg(), g.height_m],
                    message,
                };
                proj4rs::transform::transform(&ps.wgs84, &ps.projected, &mut pt)
                    .map_err(|e| fail(e.to_string()))?;
                if !(pt.0.is_finite() && pt.1.is_finite() && pt.2.is_finite()) {
                    return Err(fail("not finite".into()));
                }
                Ok([
                    pt.0 + self.net_offset_m[0],
                    pt.1 + self.net_offset_m[1],
                    pt.2,
                ])
            }
        }
    }

    /// ECEF to net coordinates (m).
    pub fn ecef_to_net(&self, p: &Vector3<f64>) -> [f64; 3] {
        self.geodetic_to_net(&ecef_to_geodetic(p))
    }

    /// Partial derivatives of the ECEF position with respect to net x and y at a point
    /// (columns: d/dx, d/dy), by central differences over 1 m.
    pub fn ecef_jacobian_xy(&self, net: [f64; 3]) -> Matrix3x2<f64> {
        let dx = (self.net_to_ecef([net[0] + 0.5, net[1], net[2]])
            - self.net_to_ecef([net[0] - 0.5, net[1], net[2]]))
            / 1.0;
        let dy = (self.net_to_ecef([net[0], net[1] + 0.5, net[2]])
            - self.net_to_ecef([net[0], net[1] - 0.5, net[2]]))
            / 1.0;
        Matrix3x2::from_columns(&[dx, dy])
    }

    /// A local ENU frame at the net point `net` (for azimuth/elevation of satellites).
    pub fn local_frame_at(&self, net: [f64; 3]) -> LocalFrame {
        LocalFrame::new(self.net_to_geodetic(net))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Round trips must close to well under a millimetre (the issue's budget is 1 mm).
    const ROUND_TRIP_TOL_M: f64 = 1e-3;

    const UTM32: &str = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
    /// The projParameter of SUMO's own `fokr_bs` demo network (tools/game), as written.
    const TMERC_BS: &str = "+proj=tmerc +lat_0=52.27732947001164 +lon_0=10.53906321682368 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m  +vunits=m +no_defs ";

    fn proj(s: &str, offset: [f64; 2]) -> NetProjection {
        let loc = NetLocation {
            net_offset_m: offset,
            proj_parameter: s.into(),
            ..Default::default()
        };
        NetProjection::from_location(&loc, None).unwrap()
    }

    proptest! {
        #[test]
        fn tangent_round_trip(x in -5e3f64..5e3, y in -5e3f64..5e3, z in -50.0f64..500.0) {
            let loc = NetLocation { net_offset_m: [100.0, -20.0], proj_parameter: "!".into(), ..Default::default() };
            let p = NetProjection::from_location(&loc, None).unwrap();
            let back = p.ecef_to_net(&p.net_to_ecef([x, y, z]));
            prop_assert!((back[0] - x).abs() < 1e-3 && (back[1] - y).abs() < 1e-3 && (back[2] - z).abs() < 1e-3);
        }

        #[test]
        fn utm_round_trip(x in -2e4f64..2e4, y in -2e4f64..2e4, z in -50.0f64..500.0) {
            // Braunschweig-like offset (SUMO's bs3d network).
            let p = proj(UTM32, [-604_099.60, -5_792_153.74]);
            let back = p.ecef_to_net(&p.net_to_ecef([x, y, z]));
            prop_assert!((back[0] - x).abs() < ROUND_TRIP_TOL_M, "x {x} -> {}", back[0]);
            prop_assert!((back[1] - y).abs() < ROUND_TRIP_TOL_M, "y {y} -> {}", back[1]);
            prop_assert!((back[2] - z).abs() < ROUND_TRIP_TOL_M, "z {z} -> {}", back[2]);
        }

        #[test]
        fn tmerc_round_trip(x in -5e3f64..5e3, y in -5e3f64..5e3, z in -50.0f64..500.0) {
            let p = proj(TMERC_BS, [502.65, 421.95]);
            let back = p.ecef_to_net(&p.net_to_ecef([x, y, z]));
            prop_assert!((back[0] - x).abs() < ROUND_TRIP_TOL_M);
            prop_assert!((back[1] - y).abs() < ROUND_TRIP_TOL_M);
            prop_assert!((back[2] - z).abs() < ROUND_TRIP_TOL_M);
        }

        #[test]
        fn utm_geodetic_round_trip(lat in 40.0f64..60.0, dlon in -3.0f64..3.0) {
            let p = proj(UTM32, [0.0, 0.0]);
            let g = Geodetic::from_degrees(lat, 9.0 + dlon, 100.0);
            let n = p.geodetic_to_net(&g);
            let back = p.net_to_geodetic(n).to_ecef();
            prop_assert!((back - g.to_ecef()).norm() < ROUND_TRIP_TOL_M);
        }
    }

    /// Known UTM points, projected by SUMO 1.28 netconvert (which uses the PROJ library): a
    /// plain-XML node file with these longitudes/latitudes converted with `--proj "+proj=utm
    /// +zone=32 ..."` and `--offset.disable-normalization`;
    /// net = UTM + netOffset, so UTM = junction x,y - netOffset. Written to 0.01 m by netconvert.
    const KNOWN_UTM32: [(f64, f64, f64, f64); 3] = [
        // lon, lat (deg), easting, northing (m)
        (10.5268, 52.2689, 604_183.38, 5_792_044.69),
        (9.0, 48.0, 500_000.00, 5_316_300.22),
        (11.0, 53.5, 632_657.16, 5_929_755.25),
    ];

    #[test]
    fn utm_known_points() {
        /// netconvert writes 2 decimals.
        const NETCONVERT_ROUNDING_M: f64 = 0.006;
        let p = proj(UTM32, [0.0, 0.0]);
        for (lon, lat, e, n) in KNOWN_UTM32 {
            let xy = p.geodetic_to_net(&Geodetic::from_degrees(lat, lon, 0.0));
            assert!(
                (xy[0] - e).abs() < NETCONVERT_ROUNDING_M
                    && (xy[1] - n).abs() < NETCONVERT_ROUNDING_M,
                "{lon},{lat}: got {xy:?}, expected {e},{n}"
            );
        }
        // The equator on the central meridian is exactly (500 km, 0).
        let xy = p.geodetic_to_net(&Geodetic::from_degrees(0.0, 9.0, 0.0));
        assert!((xy[0] - 500_000.0).abs() < 1e-6 && xy[1].abs() < 1e-6);
    }

    #[test]
    fn tmerc_origin_is_net_offset() {
        // x_0 = y_0 = 0: the projection origin is projected (0, 0), i.e. net = netOffset.
        let p = proj(TMERC_BS, [502.65, 421.95]);
        let g = p.net_to_geodetic([502.65, 421.95, 0.0]);
        assert!((g.lat_deg() - 52.27732947001164).abs() < 1e-9);
        assert!((g.lon_deg() - 10.53906321682368).abs() < 1e-9);
    }

    #[test]
    fn bad_proj_strings_are_errors() {
        for s in [
            "+proj=nonsense +ellps=WGS84",
            "utm zone 32",
            "+proj=longlat +datum=WGS84",
        ] {
            let loc = NetLocation {
                proj_parameter: s.into(),
                ..Default::default()
            };
            assert!(NetProjection::from_location(&loc, None).is_err(), "{s}");
        }
    }

    #[test]
    fn jacobian_of_utm_is_near_orthonormal() {
        let p = proj(UTM32, [-604_099.60, -5_792_153.74]);
        let j = p.ecef_jacobian_xy([500.0, 500.0, 0.0]);
        // Scale of UTM near 1.4 deg off the central meridian: 0.9996 * (1 + ~3e-4).
        for c in 0..2 {
            let n = j.column(c).norm();
            assert!((n - 1.0).abs() < 1e-3, "column {c} norm {n}");
        }
        assert!(j.column(0).dot(&j.column(1)).abs() < 1e-6);
    }
}
