//! Unit tests of the emulator: geometry conventions, satellite selection, determinism.
use super::*;
use crate::gnss::orbit::sat_state;
use crate::trajectory::FcdSample;

/// `n` vehicles driving east at 10 m/s on a straight lane along y = 0, 20 m apart, sampled at
/// 1 s (SUMO's default step) for `secs` seconds.
pub(crate) fn straight_road(n: usize, secs: usize, lane_z: Option<f64>) -> (Trajectories, RoadMap) {
    let vehicles = (0..n)
        .map(|i| VehicleTrack {
            id: format!("veh{i}"),
            has_z: false,
            samples: (0..=secs)
                .map(|s| FcdSample {
                    time_s: s as f64,
                    x_m: 100.0 + 20.0 * i as f64 + 10.0 * s as f64,
                    y_m: 0.0,
                    z_m: 0.0,
                    angle_deg: 90.0,
                    speed_mps: 10.0,
                    lane: 0,
                })
                .collect(),
        })
        .collect();
    let traj = Trajectories {
        vehicles,
        lane_ids: vec![crate::testkit::ONE_LANE_ID.into()],
        timesteps: secs + 1,
    };
    let mut map = crate::testkit::one_lane_map(10_000.0);
    if let Some(z) = lane_z {
        map.lanes[0].z_m = vec![Some(z), Some(z + 10.0)];
    }
    (traj, map)
}

fn proj(map: &RoadMap) -> NetProjection {
    NetProjection::from_location(&map.location, None).unwrap()
}

fn run(traj: &Trajectories, map: &RoadMap, cfg: &EmulatorConfig, seed: u64) -> EmulatedRun {
    let nav = synthetic_nav_for(traj, cfg);
    emulate(traj, map, &proj(map), &nav, cfg, seed).unwrap()
}

#[test]
fn antenna_is_half_a_length_behind_the_bumper_and_height_comes_from_the_lane() {
    let (traj, map) = straight_road(1, 3, Some(5.0));
    let cfg = EmulatorConfig::paper_multipath_free();
    let r = run(&traj, &map, &cfg, 1);
    let s = &r.truth.samples[0];
    assert_eq!(
        r.truth.samples.len(),
        31,
        "10 Hz over 3 s, both ends included"
    );
    assert!((s.pos_m[0] - 97.5).abs() < 1e-9, "{:?}", s.pos_m);
    assert!(s.pos_m[1].abs() < 1e-9);
    // Lane z rises from 5 m at x = 0 to 15 m at x = 10 km: 5.00975 m at x = 97.5.
    let want_h = cfg.antenna.ground_height_m + 5.0 + 10.0 * 97.5 / 10_000.0;
    assert!((s.pos_m[2] - want_h).abs() < 1e-9, "{}", s.pos_m[2]);
    assert!((s.lat_lon_h[2] - want_h).abs() < 1e-3);
    assert!((s.vel_mps[0] - 10.0).abs() < 1e-9 && s.vel_mps[1].abs() < 1e-9);
    assert_eq!(s.lane.as_deref(), Some(crate::testkit::ONE_LANE_ID));
    // Interpolated epoch between FCD samples.
    assert!((r.truth.samples[5].pos_m[0] - 102.5).abs() < 1e-9);
    // Without lane z and trace z: the configured ground height.
    let (traj, map) = straight_road(1, 1, None);
    let r = run(&traj, &map, &cfg, 1);
    assert!((r.truth.samples[0].pos_m[2] - cfg.antenna.ground_height_m).abs() < 1e-9);
}

#[test]
fn identical_for_any_thread_count_and_seed_sensitive() {
    let (traj, map) = straight_road(6, 5, None);
    let cfg = EmulatorConfig::realistic();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run(&traj, &map, &cfg, 42));
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap()
        .install(|| run(&traj, &map, &cfg, 42));
    assert_eq!(one, three);
    let other = run(&traj, &map, &cfg, 43);
    assert_ne!(one.logs, other.logs);
}

#[test]
fn n_highest_set_is_stable_and_only_changes_when_a_satellite_sets() {
    let (traj, map) = straight_road(1, 3 * 3600, None);
    let cfg = EmulatorConfig {
        rate_hz: 0.1,
        ..EmulatorConfig::paper_multipath_free()
    };
    let r = run(&traj, &map, &cfg, 3);
    let log = &r.logs[0].1;
    let mut changes = 0;
    for w in log.epochs.windows(2) {
        let a: Vec<u8> = w[0].sats.iter().map(|s| s.sat.prn).collect();
        let b: Vec<u8> = w[1].sats.iter().map(|s| s.sat.prn).collect();
        assert!(b.len() <= 6);
        for p in &a {
            if !b.contains(p) {
                changes += 1;
                // It left because it set: its elevation went below the mask. The common-bias
                // truth lists exactly the set at the centre, so the PRN must be absent there.
                assert!(!r
                    .truth
                    .common_bias
                    .iter()
                    .any(|c| c.sat.prn == *p && c.time == w[1].time));
            }
        }
    }
    // A satellite stays above 10 deg for several hours; over 3 h only a few of the 6 set.
    assert!(changes <= 8, "{changes} set changes in 3 h");
    assert!(log.epochs.iter().all(|e| e.sats.len() == 6));
}

#[test]
fn user_nav_outside_its_validity_is_a_clear_error() {
    let (traj, map) = straight_road(1, 2, None);
    let cfg = EmulatorConfig::paper_multipath_free();
    let old_start = GpsTime::from_calendar(2020, 1, 1, 0, 0, 0.0);
    let nav =
        constellation::synthetic_nav(&old_start, &old_start.add_s(3600.0), [0.0; 4], [0.0; 4]);
    let e = emulate(&traj, &map, &proj(&map), &nav, &cfg, 1).unwrap_err();
    let msg = e.to_string();
    assert!(
        matches!(e, EmulateError::NavNotValid { which: "start", .. }),
        "{msg}"
    );
    assert!(msg.contains("toe from week 2086"), "{msg}");
}

#[test]
fn non_finite_sample_is_an_error_not_a_nan_in_the_output() {
    let (mut traj, map) = straight_road(1, 2, None);
    traj.vehicles[0].samples[1].x_m = f64::NAN;
    let cfg = EmulatorConfig::default();
    let nav = synthetic_nav_for(&traj, &cfg);
    let e = emulate(&traj, &map, &proj(&map), &nav, &cfg, 1).unwrap_err();
    assert!(e.to_string().contains("veh0"), "{e}");
}

#[test]
fn earth_rotation_during_flight_is_tens_of_metres() {
    // The rotation term the light-time solution models: leaving it out moves ranges by up to
    // omega_e |r_sat| |r_rx| / c, about 40 m; a check that subtracts the Sagnac form must
    // therefore agree to millimetres.
    let cfg = EmulatorConfig::paper_multipath_free();
    let nav = constellation::synthetic_nav(&cfg.start, &cfg.start, [0.0; 4], [0.0; 4]);
    let rx = crate::frames::DEFAULT_ORIGIN.to_ecef();
    let mut max_sagnac: f64 = 0.0;
    for e in nav
        .ephemerides
        .iter()
        .filter(|e| e.toe_s == nav.ephemerides[0].toe_s)
    {
        let (st, rho, tau) = light_time_geometry(e, &cfg.start, &rx);
        let s0 = sat_state(e, &cfg.start.add_s(-tau));
        let sagnac = crate::gnss::observation::sagnac_m(&s0.pos_m, &rx);
        let approx = crate::gnss::observation::range_m(&s0.pos_m, &rx);
        assert!(
            (approx - rho).abs() < 2e-3,
            "prn {}: {approx} vs {rho}",
            e.sat
        );
        assert!(((st.pos_m - rx).norm() / C_MPS - tau).abs() < 1e-12);
        max_sagnac = max_sagnac.max(sagnac.abs());
    }
    assert!(max_sagnac > 10.0, "{max_sagnac}");
}

/// The header's APPROX POSITION XYZ is the receiver's own first single-point fix of its
/// written observations: metres from the true first position (the emulated errors), never it.
#[test]
fn approx_position_is_the_receivers_own_first_fix_not_the_truth() {
    let (traj, map) = straight_road(2, 3, None);
    let cfg = EmulatorConfig::realistic();
    let r = run(&traj, &map, &cfg, 1);
    assert_eq!(r.logs.len(), 2);
    for (id, log) in &r.logs {
        let approx = Vector3::from(log.header.approx_position_m.expect("a fix"));
        let first = r.truth.samples.iter().find(|s| &s.vehicle == id).unwrap();
        let g = first.lat_lon_h;
        let truth = crate::frames::Geodetic::from_degrees(g[0], g[1], g[2]).to_ecef();
        let d = (approx - truth).norm();
        assert!(
            d > 0.05 && d < 50.0,
            "{id}: {d} m from the true first position"
        );
        let fix = solve_epoch(&log.epochs[0], &r.nav, &SppConfig::default(), None).unwrap();
        assert!((fix.pos_ecef_m - approx).norm() < 1e-3, "{id}");
    }
}
