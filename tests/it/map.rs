//! Integration tests: map (the lane index and the estimators' lane queries on the shipped SUMO
//! scenarios, checked against SUMO's own ground truth: every FCD sample names the lane SUMO
//! put the vehicle on).
use super::common;
use coopnav::map::prob::{lane_at, DirectionFilter};
use coopnav::map::{EdgeFunction, LaneIndex, RoadMap};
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
    let index = LaneIndex::from_map(&map);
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

/// Share of samples where `lane_at`, without and with the direction filter, gives SUMO's lane.
/// They can disagree where lanes overlap: the front bumper entering a junction-internal lane
/// is still on the end of the lane it left, overlapping internal lanes share points, and mid
/// lane change the point is nearer the target lane's centre.
const LANE_ID_AGREEMENT_MIN: f64 = 0.99;

/// Heading tolerance of the direction filter (rad): SUMO's FCD angle follows the lane except
/// while changing lanes (a few degrees) and on junction curves sampled coarsely.
const HEADING_TOLERANCE_RAD: f64 = 0.6;

/// Indices (in the map's lanes) of the lanes containing `p`, ascending, without repeats.
fn lanes_containing(index: &LaneIndex, p: [f64; 2]) -> Vec<usize> {
    let mut near = Vec::new();
    index.segments_near(p, 0.0, &mut near);
    let mut lanes: Vec<usize> = near
        .iter()
        .map(|&i| &index.segments()[i as usize])
        .filter(|s| s.contains(p))
        .map(|s| s.lane)
        .collect();
    lanes.dedup();
    lanes
}

fn check_against_fcd(name: &str) {
    let (map, index, fcd) = scenario(name);
    let lane_of: HashMap<&str, usize> = map
        .lanes
        .iter()
        .enumerate()
        .map(|(i, l)| (l.id.as_str(), i))
        .collect();
    assert!(!fcd.is_empty(), "{name}: empty trace");
    let (mut contains, mut at, mut at_h) = (0usize, 0usize, 0usize);
    let mut scratch = Vec::new();
    for (t, x, y, h, lane) in &fcd {
        let li = *lane_of
            .get(lane.as_str())
            .unwrap_or_else(|| panic!("{name} t={t}: FCD lane {lane} not in the net"));
        let p = [*x, *y];
        contains += lanes_containing(&index, p).contains(&li) as usize;
        at += lane_at(&index, p, None, &mut scratch).is_some_and(|s| s.lane == li) as usize;
        let dir = DirectionFilter {
            heading: [h.cos(), h.sin()],
            min_cos: HEADING_TOLERANCE_RAD.cos(),
        };
        at_h += lane_at(&index, p, Some(&dir), &mut scratch).is_some_and(|s| s.lane == li) as usize;
    }
    let n = fcd.len() as f64;
    let (c, a, ah) = (contains as f64 / n, at as f64 / n, at_h as f64 / n);
    eprintln!(
        "{name}: {} samples; own lane contains {c:.4}, lane_at agrees {a:.4}, with direction {ah:.4}",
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
        ah >= LANE_ID_AGREEMENT_MIN,
        "{name}: lane_at with direction agrees only {ah:.4}"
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
    let mut scratch = Vec::new();
    // Right-hand traffic, 3.5 m lanes: eastbound south of the x axis, northbound east of the
    // y axis.
    for (x, y, id, heading) in [
        (-100.0, -1.75, "WC_0", 0.0),
        (100.0, -1.75, "CE_0", 0.0),
        (100.0, 1.75, "EC_0", PI),
        (-1.75, 100.0, "NC_0", -FRAC_PI_2),
        (1.75, -100.0, "SC_0", FRAC_PI_2),
    ] {
        let s = lane_at(&index, [x, y], None, &mut scratch).unwrap();
        assert_eq!(index.lane_id(s.lane), id);
        let q = s.project([x, y]);
        assert!(q.distance_m < 1e-9);
        let dh = (s.heading_rad - heading).rem_euclid(2.0 * PI);
        assert!(
            dh.min(2.0 * PI - dh) < 1e-9,
            "{id}: heading {}",
            s.heading_rad
        );
        assert_eq!(index.lane_heading_at(s.lane, [x, y]), Some(s.heading_rad));
    }
    // One lane per direction: 3.5 m lanes end at +-3.5 m from the axis.
    let at = |p: [f64; 2], scratch: &mut Vec<u32>| {
        lane_at(&index, p, None, scratch).map(|s| index.lane_id(s.lane).to_string())
    };
    assert_eq!(at([-100.0, -3.4], &mut scratch).as_deref(), Some("WC_0"));
    assert_eq!(at([-100.0, -3.6], &mut scratch), None);
    // The junction centre is covered by the overlapping internal lanes only.
    let centre = lanes_containing(&index, [0.0, 0.0]);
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
        let lane = &map.lanes[s.lane];
        if lane.function != EdgeFunction::Normal {
            continue;
        }
        widths.push(lane.width_m);
        let mid = [
            s.a[0] + 0.5 * s.len_m * s.u[0],
            s.a[1] + 0.5 * s.len_m * s.u[1],
        ];
        let left = [-s.u[1], s.u[0]];
        for side in [-1.0, 1.0] {
            for (frac, inside) in [(0.95, true), (1.05, false)] {
                let d = side * frac * 0.5 * lane.width_m;
                let (x, y) = (mid[0] + d * left[0], mid[1] + d * left[1]);
                let on = lanes_containing(&index, [x, y]).contains(&s.lane);
                // Beside a short segment (a tight bend) the neighbouring segment of the same
                // lane can reach the outside point; beside a longer one it cannot.
                if inside {
                    assert!(on, "{} at {frac} of half width", lane.id);
                } else if s.len_m > 5.0 {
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
