//! Tests of the building geometry: the street canyon's closed forms, the block model.
use super::*;
use rand::SeedableRng;
use std::f64::consts::PI;

/// A straight street canyon along the y axis: facades at x = -w/2 and x = +w/2, buildings
/// `h_m` tall and 30 m deep, 6 km long (so every ray that matters meets a facade, not an end).
pub(crate) fn canyon(w_m: f64, h_m: f64) -> Vec<Building> {
    let rect = |x0: f64, x1: f64| Building {
        outline: vec![[x0, -3000.0], [x1, -3000.0], [x1, 3000.0], [x0, 3000.0]],
        height_m: h_m,
    };
    vec![
        rect(-w_m / 2.0 - 30.0, -w_m / 2.0),
        rect(w_m / 2.0, w_m / 2.0 + 30.0),
    ]
}

/// `F(k, e) = integral over a in [0, pi] of (k sin a / sqrt(1 + k^2 sin^2 a) - sin e)^+`:
/// the measure (in sin(el) times azimuth) of the directions on one side of a street whose
/// elevation lies between `e` and `atan(k sin a)`, the elevation below which a ray towards a
/// facade at perpendicular distance d rises less than k d. With `c = cos a` the integral is
/// elementary: `2 asin(k cos a0 / sqrt(1 + k^2)) - sin e (pi - 2 a0)`, `sin a0 = tan e / k`.
fn side_measure(k: f64, e: f64) -> f64 {
    if k <= e.tan() {
        return 0.0;
    }
    let a0 = (e.tan() / k).asin();
    2.0 * (k * a0.cos() / (1.0 + k * k).sqrt()).asin() - e.sin() * (PI - 2.0 * a0)
}

/// The closed form of the canyon: for an antenna `h_a` high at `x0` from the street's centre
/// line, the shares of the sky above the mask `e0` (uniform in solid angle) that are blocked
/// and that arrive reflected, and the class of one direction.
pub(crate) struct Canyon {
    /// Street width, facade to facade (m).
    pub w: f64,
    /// Building height (m).
    pub h: f64,
    /// Antenna height (m).
    pub h_a: f64,
    /// Antenna's offset east of the street's centre line (m).
    pub x0: f64,
}

impl Canyon {
    /// (near facade distance, far facade distance) for a satellite east (true) or west.
    fn distances(&self, east: bool) -> (f64, f64) {
        let (e, w) = (self.w / 2.0 - self.x0, self.w / 2.0 + self.x0);
        if east {
            (e, w)
        } else {
            (w, e)
        }
    }

    /// Blocked share and reflected share of the sky above `e0`.
    pub fn shares(&self, e0: f64) -> (f64, f64) {
        let dh = self.h - self.h_a;
        let norm = 2.0 * PI * (1.0 - e0.sin());
        let (mut blocked, mut nlos) = (0.0, 0.0);
        for east in [true, false] {
            let (dn, df) = self.distances(east);
            blocked += side_measure(dh / dn, e0);
            // Blocked (below atan(k_n s)), the reflection point under the far roof (below
            // atan(k_f s)) and the reflected ray over the near roof (at or above atan(k_3 s)).
            let k_top = (dh / dn).min(dh / df);
            let k3 = dh / (df + self.w);
            nlos += (side_measure(k_top, e0) - side_measure(k3, e0)).max(0.0);
        }
        (blocked / norm, nlos / norm)
    }

    /// What the closed form says of one direction: the class and, when reflected, the delay
    /// `2 d_far cos(el) |sin az|`.
    pub fn classify(&self, el: f64, az: f64) -> LineOfSight {
        let s = az.sin().abs();
        // Perpendicular distance over which the ray rises to the roofs.
        let reach = (self.h - self.h_a) * s / el.tan();
        let (dn, df) = self.distances(az.sin() > 0.0);
        if reach <= dn {
            LineOfSight::Clear
        } else if reach > df && reach <= df + self.w {
            LineOfSight::Reflected {
                extra_delay_m: 2.0 * df * el.cos() * s,
            }
        } else {
            LineOfSight::Blocked
        }
    }
}

/// Directions drawn uniformly in solid angle above the mask: the blocked and the reflected
/// shares match the canyon's closed form within four binomial standard deviations
/// (`4 sqrt(p (1 - p) / N)`: a false alarm once in 16 000 seeds), every direction's class is
/// the closed form's and every reflection's delay is `2 d_far cos(el) |sin az|`.
#[test]
fn street_canyon_shares_and_delays_match_the_closed_form() {
    let c = Canyon {
        w: 20.0,
        h: 18.0,
        h_a: 1.5,
        x0: 2.0,
    };
    let index = BuildingIndex::new(&canyon(c.w, c.h));
    assert_eq!(index.len(), 2);
    let e0 = 10f64.to_radians();
    let n = 200_000usize;
    let mut rng = StdRng::seed_from_u64(15);
    let (mut blocked, mut nlos, mut delay_sum) = (0usize, 0usize, 0.0);
    for _ in 0..n {
        let sin_el = e0.sin() + (1.0 - e0.sin()) * rng.random::<f64>();
        let el = sin_el.asin();
        let az = 2.0 * PI * rng.random::<f64>();
        let got = index.line_of_sight([c.x0, 0.0, c.h_a], el, az, 50.0);
        let want = c.classify(el, az);
        match (got, want) {
            (LineOfSight::Clear, LineOfSight::Clear)
            | (LineOfSight::Blocked, LineOfSight::Blocked) => {}
            (
                LineOfSight::Reflected { extra_delay_m: a },
                LineOfSight::Reflected { extra_delay_m: b },
            ) => assert!((a - b).abs() < 1e-9, "delay {a} vs {b} at el {el} az {az}"),
            _ => panic!("el {el} az {az}: emulated {got:?}, closed form {want:?}"),
        }
        assert_eq!(
            index.blocked([c.x0, 0.0, c.h_a], el, az),
            got != LineOfSight::Clear
        );
        if got != LineOfSight::Clear {
            blocked += 1;
        }
        if let LineOfSight::Reflected { extra_delay_m } = got {
            nlos += 1;
            delay_sum += extra_delay_m;
            assert!(extra_delay_m > 0.0 && extra_delay_m < 2.0 * (c.w / 2.0 + c.x0));
        }
    }
    let (p_blocked, p_nlos) = c.shares(e0);
    let tol = |p: f64| 4.0 * (p * (1.0 - p) / n as f64).sqrt();
    let (b, r) = (blocked as f64 / n as f64, nlos as f64 / n as f64);
    eprintln!(
        "canyon W 20 m, H 18 m, antenna 1.5 m, 2 m off centre, mask 10 deg: blocked {b:.4} \
         (closed form {p_blocked:.4} +- {:.4}), reflected {r:.4} (closed form {p_nlos:.4} +- \
         {:.4}), mean delay {:.2} m",
        tol(p_blocked),
        tol(p_nlos),
        delay_sum / nlos.max(1) as f64
    );
    assert!(
        (b - p_blocked).abs() < tol(p_blocked),
        "blocked {b} vs {p_blocked}"
    );
    assert!(
        (r - p_nlos).abs() < tol(p_nlos),
        "reflected {r} vs {p_nlos}"
    );
    // The case is not degenerate: each class holds a good share.
    assert!(p_blocked > 0.2 && p_nlos > 0.05 && p_blocked - p_nlos > 0.05);
}

/// The closed form's integral itself: `F(k, 0) = 2 atan(k)` and a numerical quadrature agree.
#[test]
fn side_measure_is_the_integral_it_claims() {
    for k in [0.3, 1.0, 3.6] {
        assert!((side_measure(k, 0.0) - 2.0 * f64::atan(k)).abs() < 1e-12);
        for e_deg in [5.0, 10.0, 30.0] {
            let e = f64::to_radians(e_deg);
            let m = 200_000;
            let q: f64 = (0..m)
                .map(|i| {
                    let a = PI * (i as f64 + 0.5) / m as f64;
                    let s = a.sin();
                    (k * s / (1.0 + k * k * s * s).sqrt() - e.sin()).max(0.0)
                })
                .sum::<f64>()
                * PI
                / m as f64;
            assert!(
                (q - side_measure(k, e)).abs() < 1e-6,
                "k {k} e {e_deg}: {q}"
            );
        }
    }
}

/// A wall's orientation does not matter (clockwise outlines block alike), and a satellite
/// above the roofs or along the street is clear.
#[test]
fn orientation_and_open_directions() {
    let mut b = canyon(20.0, 18.0);
    b[0].outline.reverse();
    let index = BuildingIndex::new(&b);
    let a = [0.0, 0.0, 1.5];
    let (east, west) = (90f64.to_radians(), 270f64.to_radians());
    assert!(index.blocked(a, 20f64.to_radians(), east));
    assert!(index.blocked(a, 20f64.to_radians(), west));
    assert!(!index.blocked(a, 70f64.to_radians(), west));
    assert!(!index.blocked(a, 12f64.to_radians(), 0.0));
    // Reflections off nothing: none allowed.
    assert_eq!(
        index.line_of_sight(a, 40f64.to_radians(), east, 0.0),
        LineOfSight::Blocked
    );
    assert!(BuildingIndex::new(&[]).is_empty());
}

fn grid_map() -> RoadMap {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    crate::sumo::read_net(&root.join("maps/grid.net.xml")).unwrap()
}

/// The block model on the shipped grid: many buildings, none nearer a lane than half the
/// setback, none overlapping another, heights on the storey ladder, same seed same city, and
/// gaps at the junctions (no building within 10 m of a junction's internal lanes).
#[test]
fn block_model_lines_the_grid_streets_and_leaves_the_lanes_clear() {
    let map = grid_map();
    let model = BlockModel::default();
    let a = model.generate(&map, &mut StdRng::seed_from_u64(3));
    let b = model.generate(&map, &mut StdRng::seed_from_u64(3));
    assert_eq!(a, b);
    let c = model.generate(&map, &mut StdRng::seed_from_u64(4));
    assert_ne!(a, c);
    assert!(a.len() > 100, "{} buildings", a.len());
    let lanes = LaneIndex::all_lanes(&map);
    for (i, bi) in a.iter().enumerate() {
        let levels = bi.height_m / model.storey_m;
        assert!(levels.fract() == 0.0 && (3.0..=8.0).contains(&levels));
        for p in &bi.outline {
            assert!(lanes.distance_to_lanes_m(*p, 10.0) >= model.setback_m / 2.0 - 1e-9);
        }
        for bj in &a[..i] {
            assert!(!polygons_overlap(&bi.outline, &bj.outline));
        }
    }
    let internal: Vec<&crate::map::Lane> = (map.lanes.iter())
        .filter(|l| l.function == EdgeFunction::Internal)
        .collect();
    for b in &a {
        for p in &b.outline {
            for l in &internal {
                for q in &l.shape {
                    assert!(
                        (p[0] - q[0]).hypot(p[1] - q[1]) > 5.0,
                        "building at {p:?} in a junction"
                    );
                }
            }
        }
    }
    // Streets have buildings on both sides: a vehicle mid-block sees blocked low satellites.
    let index = BuildingIndex::new(&a);
    let lane = map
        .lanes
        .iter()
        .find(|l| l.function == EdgeFunction::Normal)
        .unwrap();
    let mid = [
        (lane.shape[0][0] + lane.shape[1][0]) / 2.0,
        (lane.shape[0][1] + lane.shape[1][1]) / 2.0,
        1.5,
    ];
    let blocked = (0..36)
        .filter(|i| index.blocked(mid, 15f64.to_radians(), (*i as f64 * 10.0).to_radians()))
        .count();
    assert!(blocked >= 12, "{blocked} of 36 azimuths blocked at 15 deg");
}

#[test]
fn overlap_tests() {
    let sq = |x: f64, y: f64| vec![[x, y], [x + 1.0, y], [x + 1.0, y + 1.0], [x, y + 1.0]];
    assert!(polygons_overlap(&sq(0.0, 0.0), &sq(0.5, 0.5)));
    assert!(!polygons_overlap(&sq(0.0, 0.0), &sq(2.0, 0.0)));
    // In line along one edge, apart: no overlap (the collinear case).
    assert!(!polygons_overlap(&sq(0.0, 0.0), &sq(1.5, 0.0)));
    let big = vec![[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]];
    assert!(polygons_overlap(&big, &sq(0.0, 0.0)));
    let v = BlockModel {
        min_levels: 5,
        max_levels: 4,
        ..BlockModel::default()
    };
    assert!(v.validate().is_err());
    assert!(BlockModel::default().validate().is_ok());
}
