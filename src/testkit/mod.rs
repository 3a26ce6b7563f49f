//! Test harnesses and fixtures, for coopnav's own tests, benches and examples: not part of the
//! library's API. Built for the crate's unit tests and with the cargo feature `testkit` (the
//! integration tests, benches and examples enable it).
//!
//! - [`synthetic`]: the paper's scenario, self-contained (map, constellation, epochs, truth).
//! - [`emulated`]: a SUMO scenario through the emulator and RINEX text, with scoring.
//! - [`constellation`] and [`one_lane_map`]: the one test constellation and the one one-lane
//!   map every test uses.
//!
//! It sits above every other module (it runs estimators and scores them); nothing outside
//! tests imports it.
pub mod emulated;
pub mod synthetic;

use crate::frames::{GpsTime, NetLocation};
use crate::gnss::emulator::constellation::synthetic_nav;
use crate::gnss::NavData;
use crate::map::{EdgeFunction, Lane, RoadMap};

/// Klobuchar alpha coefficients of the test constellation (s, s/sc, s/sc^2, s/sc^3).
pub const KLOBUCHAR_ALPHA: [f64; 4] = [1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07];
/// Klobuchar beta coefficients of the test constellation (s, s/sc, s/sc^2, s/sc^3).
pub const KLOBUCHAR_BETA: [f64; 4] = [1.2083e+05, 9.8304e+04, -1.9661e+05, -6.5536e+04];

/// The test constellation around `t`: the emulator's 24-satellite Walker constellation
/// ([`synthetic_nav`]: 6 planes at 55 degrees, circular orbits, small non-zero clock terms and
/// TGD), the issues whose fit intervals cover `t`, with [`KLOBUCHAR_ALPHA`] and
/// [`KLOBUCHAR_BETA`].
pub fn constellation(t: GpsTime) -> NavData {
    synthetic_nav(&t, &t, KLOBUCHAR_ALPHA, KLOBUCHAR_BETA)
}

/// Id of the lane of [`one_lane_map`].
pub const ONE_LANE_ID: &str = "e_0";

/// A map of one straight lane [`ONE_LANE_ID`] (edge `e`, 3.2 m wide, 13.9 m/s) from net
/// (0, 0) east to (`length_m`, 0), on the tangent-plane projection (`"!"`).
pub fn one_lane_map(length_m: f64) -> RoadMap {
    RoadMap {
        location: NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        },
        lanes: vec![Lane {
            id: ONE_LANE_ID.into(),
            edge_id: "e".into(),
            function: EdgeFunction::Normal,
            index: 0,
            width_m: 3.2,
            speed_mps: 13.9,
            length_m,
            shape: vec![[0.0, 0.0], [length_m, 0.0]],
            z_m: vec![],
            allows_vehicles: true,
        }],
        ..Default::default()
    }
}
