//! Integration tests: map (the lane index on the shipped SUMO scenarios, checked against
//! SUMO's own ground truth: every FCD sample names the lane SUMO put the vehicle on).
use super::common;
use coopnav::map::{heading_difference_rad, EdgeFunction, LaneIndex, RoadMap};
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

/// One FCD vehicle sample: (time s, x m, y m, heading rad math convention, lane id).
type Sample = (f64, f64, f64, f64, String);

/// Every vehicle sample of an FCD file, read with coopnav's own reader.
fn load_fcd(path: &Path) -> Vec<Sample> {
    let traj = coopnav::sumo::read_fcd(path).unwrap_or_else(|e| panic!("{e}"));
    let mut out = Vec::new();
    for v in &traj.vehicles {
        for s in &v.samples {
            let lane = traj
                .lane_ids
                .get(s.lane as usize)
                .cloned()
                .unwrap_or_default();
            let heading = (90.0 - f64::from(s.angle_deg)).to_radians();
            out.push((s.time_s, s.x_m, s.y_m, heading, lane));
        }
    }
    out
}

fn scenario(name: &str) -> (RoadMap, LaneIndex, Vec<Sample>) {
    let root = common::root();
    let net = root.join(format!("maps/{name}.net.xml"));
    let map = coopnav::sumo::read_net(&net).unwrap_or_else(|e| panic!("{e}"));
    let index = LaneIndex::new(&map);
    let fcd_path = root.join(format!("traces/{name}.fcd.xml"));
    let fcd_path = if fcd_path.exists() {
        fcd_path
    } else {
        root.join(format!("traces/{name}.fcd.xml.gz"))
    };
    (map, index, load_fcd(&fcd_path))
}

/// Share of FCD samples whose own lane must contain the vehicle's reference point (front
/// bumper centre). It sits on the lane centre except during a lane change (SUMO moves it
/// sideways over 3 s and switches the lane attribute half way, so it stays within the lane it
/// names) and, on the curved scenario's bends, where SUMO's position steps by up to ~1.3 m at
/// the switch (sumo/README.md). Measured 0.9993-1.0 on the three scenarios; the budget leaves
/// room for a SUMO rebuild moving a few samples, not for a wrong half-width or lane end.
const OWN_LANE_CONTAINS_MIN: f64 = 0.998;

/// Share of samples where `lane_at` and the heading-aware nearest lane give SUMO's lane.
/// They can disagree where lanes overlap: the front bumper entering a junction-internal lane
/// is still on the end of the lane it left, overlapping internal lanes share points, and mid
/// lane change the point is nearer the target lane's centre. Measured 0.9956-1.0.
const LANE_ID_AGREEMENT_MIN: f64 = 0.99;

/// Heading tolerance for the heading-aware match (rad): SUMO's FCD angle follows the lane
/// except while changing lanes (a few degrees) and on junction curves sampled coarsely.
const HEADING_TOLERANCE_RAD: f64 = 0.6;

fn check_against_fcd(name: &str) {
    let (map, index, fcd) = scenario(name);
    let lane_of: HashMap<&str, usize> = map
        .lanes
        .iter()
        .enumerate()
        .map(|(i, l)| (l.id.as_str(), i))
        .collect();
    assert!(!fcd.is_empty(), "{name}: empty trace");
    let (mut contains, mut at, mut nearest_h) = (0usize, 0usize, 0usize);
    let mut lanes = Vec::new();
    for (t, x, y, h, lane) in &fcd {
        let li = *lane_of
            .get(lane.as_str())
            .unwrap_or_else(|| panic!("{name} t={t}: FCD lane {lane} not in the net"));
        index.lanes_containing_into(*x, *y, &mut lanes);
        contains += lanes.contains(&li) as usize;
        at += (index.lane_at(*x, *y) == Some(lane.as_str())) as usize;
        let m = index
            .nearest_lane_with_heading(*x, *y, *h, HEADING_TOLERANCE_RAD)
            .unwrap_or_else(|| panic!("{name} t={t}: no lane within the heading tolerance"));
        nearest_h += (m.lane == li) as usize;
        // Plain nearest is never farther than the heading-aware one.
        assert!(index.nearest_lane(*x, *y).unwrap().distance_m <= m.distance_m);
    }
    let n = fcd.len() as f64;
    let (c, a, hn) = (contains as f64 / n, at as f64 / n, nearest_h as f64 / n);
    eprintln!(
        "{name}: {} samples; own lane contains {c:.4}, lane_at agrees {a:.4}, heading-aware nearest agrees {hn:.4}",
        fcd.len()
    );
    assert!(
        c >= OWN_LANE_CONTAINS_MIN,
        "{name}: own lane contains only {c:.4}"
    );
    assert!(
        a >= LANE_ID_AGREEMENT_MIN,
        "{name}: lane_at agrees only {a:.4}"
    );
    assert!(
        hn >= LANE_ID_AGREEMENT_MIN,
        "{name}: heading-aware nearest agrees only {hn:.4}"
    );
}

#[test]
fn lane_index_agrees_with_sumo_on_the_intersection() {
    check_against_fcd("intersection");
}

#[test]
fn lane_index_agrees_with_sumo_on_the_grid() {
    check_against_fcd("grid");
}

#[test]
fn lane_index_agrees_with_sumo_on_the_curved_scenario() {
    check_against_fcd("curved");
}

#[test]
fn intersection_lanes_have_the_papers_layout() {
    let (map, index, _) = scenario("intersection");
    // Right-hand traffic, 3.5 m lanes: eastbound south of the x axis, northbound east of the
    // y axis.
    for (x, y, id, heading) in [
        (-100.0, -1.75, "WC_0", 0.0),
        (100.0, -1.75, "CE_0", 0.0),
        (100.0, 1.75, "EC_0", PI),
        (-1.75, 100.0, "NC_0", -FRAC_PI_2),
        (1.75, -100.0, "SC_0", FRAC_PI_2),
    ] {
        assert_eq!(index.lane_at(x, y), Some(id));
        let m = index.nearest_lane(x, y).unwrap();
        assert!(m.distance_m < 1e-9 && heading_difference_rad(m.heading_rad, heading) < 1e-9);
    }
    // One lane per direction: 3.5 m lanes end at +-3.5 m from the axis.
    assert_eq!(index.lane_at(-100.0, -3.4), Some("WC_0"));
    assert_eq!(index.lane_at(-100.0, -3.6), None);
    // The junction centre is covered by the overlapping internal lanes only.
    let centre = index.lanes_containing(0.0, 0.0);
    assert!(centre.len() >= 2);
    assert!(centre
        .iter()
        .all(|&l| map.lanes[l].function == EdgeFunction::Internal));
}

#[test]
fn curved_lane_widths_bound_containment() {
    let (map, index, _) = scenario("curved");
    // For each vehicle lane of a normal edge, points at 95 % of the half width on either side
    // of each segment's midpoint lie on it, points at 105 % do not.
    let mut checked = 0;
    let mut widths: Vec<f64> = Vec::new();
    for s in index.segments() {
        let lane = &map.lanes[s.lane as usize];
        if lane.function != EdgeFunction::Normal {
            continue;
        }
        widths.push(lane.width_m);
        let mid = [0.5 * (s.a[0] + s.b[0]), 0.5 * (s.a[1] + s.b[1])];
        let left = [-s.dir[1], s.dir[0]];
        for side in [-1.0, 1.0] {
            for (frac, inside) in [(0.95, true), (1.05, false)] {
                let d = side * frac * 0.5 * lane.width_m;
                let (x, y) = (mid[0] + d * left[0], mid[1] + d * left[1]);
                let on = index.lanes_containing(x, y).contains(&(s.lane as usize));
                // Beside a short segment (a tight bend) the neighbouring segment of the same
                // lane can reach the outside point; beside a longer one it cannot.
                if inside {
                    assert!(on, "{} at {frac} of half width", lane.id);
                } else if s.length_m > 5.0 {
                    assert!(!on, "{} at {frac} of half width", lane.id);
                    checked += 1;
                }
            }
        }
    }
    widths.sort_by(f64::total_cmp);
    widths.dedup();
    assert_eq!(widths, vec![2.8, 3.0, 3.2, 3.75, 4.0], "the uneven widths");
    assert!(checked > 100, "only {checked} outside checks");
}
