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
        lanes: vec![straight_lane(ONE_LANE_ID, [0.0, 0.0], [length_m, 0.0], 3.2)],
        ..Default::default()
    }
}

/// One straight lane `id` from `a` to `b` (net m), `width_m` wide, 13.9 m/s, open to cars: the
/// first lane (index 0) of the edge named by `id` without its `_0`.
pub fn straight_lane(id: &str, a: [f64; 2], b: [f64; 2], width_m: f64) -> Lane {
    Lane {
        id: id.into(),
        edge_id: id.trim_end_matches("_0").into(),
        function: EdgeFunction::Normal,
        index: 0,
        width_m,
        speed_mps: 13.9,
        length_m: ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt(),
        shape: vec![a, b],
        z_m: vec![],
        allows_vehicles: true,
    }
}

/// `base` plus `n` straight 100 m lanes, 3.2 m wide, in rows of 100 starting `offset_m` east
/// of the net's extent (at its lowest y): lanes no vehicle of `base` comes near, for measuring
/// how lane queries scale with the size of the net.
pub fn with_far_lanes(base: &RoadMap, n: usize, offset_m: f64) -> RoadMap {
    let mut map = base.clone();
    let points = || base.lanes.iter().flat_map(|l| l.shape.iter());
    let x_max = points().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
    let y_min = points().map(|p| p[1]).fold(f64::INFINITY, f64::min);
    for i in 0..n {
        let (row, col) = (i / 100, i % 100);
        let x0 = x_max + offset_m + 110.0 * col as f64;
        let y = y_min + 4.0 * row as f64;
        map.lanes.push(straight_lane(
            &format!("far{i}_0"),
            [x0, y],
            [x0 + 100.0, y],
            3.2,
        ));
    }
    map
}
