//! SUMO net coordinates <-> geodetic through the network's `<location>` element.
//!
//! Net coordinates are projected coordinates shifted by `netOffset`:
//! `net = projected + netOffset`. With `projParameter="!"` the network has no projection; coopnav
//! then treats net x, y as East, North (m) of a tangent plane at a configured origin
//! ([`DEFAULT_ORIGIN`] unless the user gives one).
//!
//! OWNER: sumo-import helper adds proj strings (UTM, tmerc via proj4rs).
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

/// Errors building a projection.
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
}

#[derive(Debug, Clone)]
enum Kind {
    /// Tangent plane at an origin: net x,y (minus offset) = East, North.
    Tangent(LocalFrame),
}

/// Converts between net coordinates (x, y, z in m) and geodetic / ECEF positions.
#[derive(Debug, Clone)]
pub struct NetProjection {
    kind: Kind,
    net_offset_m: [f64; 2],
}

impl NetProjection {
    /// Builds the projection of a network. `origin` is used when the network has no projection
    /// (`projParameter="!"` or empty); `None` means [`DEFAULT_ORIGIN`].
    pub fn from_location(
        loc: &NetLocation,
        origin: Option<Geodetic>,
    ) -> Result<Self, ProjectionError> {
        let p = loc.proj_parameter.trim();
        if p.is_empty() || p == "!" {
            return Ok(NetProjection {
                kind: Kind::Tangent(LocalFrame::new(origin.unwrap_or(DEFAULT_ORIGIN))),
                net_offset_m: loc.net_offset_m,
            });
        }
        Err(ProjectionError::Unsupported {
            proj: p.to_string(),
            message: "proj strings not yet supported".into(),
        })
    }

    /// Net coordinates (m; z = height above the ellipsoid) to geodetic.
    pub fn net_to_geodetic(&self, net: [f64; 3]) -> Geodetic {
        ecef_to_geodetic(&self.net_to_ecef(net))
    }

    /// Net coordinates (m) to ECEF (m).
    pub fn net_to_ecef(&self, net: [f64; 3]) -> Vector3<f64> {
        let x = net[0] - self.net_offset_m[0];
        let y = net[1] - self.net_offset_m[1];
        match &self.kind {
            Kind::Tangent(f) => {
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
        }
    }

    /// Geodetic to net coordinates (m).
    pub fn geodetic_to_net(&self, g: &Geodetic) -> [f64; 3] {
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
                [
                    xy.x + self.net_offset_m[0],
                    xy.y + self.net_offset_m[1],
                    g.height_m,
                ]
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

    proptest! {
        #[test]
        fn tangent_round_trip(x in -5e3f64..5e3, y in -5e3f64..5e3, z in -50.0f64..500.0) {
            let loc = NetLocation { net_offset_m: [100.0, -20.0], proj_parameter: "!".into(), ..Default::default() };
            let p = NetProjection::from_location(&loc, None).unwrap();
            let back = p.ecef_to_net(&p.net_to_ecef([x, y, z]));
            prop_assert!((back[0] - x).abs() < 1e-3 && (back[1] - y).abs() < 1e-3 && (back[2] - z).abs() < 1e-3);
        }
    }
}
