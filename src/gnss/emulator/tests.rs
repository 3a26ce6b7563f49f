//! Unit tests of the emulator: geometry conventions, satellite selection, determinism.
use super::*;
use crate::gnss::orbit::sat_state;
use crate::trajectory::VehicleTrack;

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

/// One vehicle driving 10 minutes east along a street canyon (facades 20 m apart, 18 m tall,
/// along the x axis) under the `urban` preset, against the same run in open sky (the urban
/// model with no building): every satellite the closed form of the canyon
/// ([`crate::map::buildings::tests::Canyon`], turned a quarter so that the street runs east)
/// calls clear keeps its open-sky pseudo-range to the byte, every reflected one above the
/// tracking threshold arrives longer by exactly `2 d_far cos(el) |cos az|` (recorded in the
/// truth), every other is missing; S1C is `30 + 20 sin(el)` less 10 dB for NLOS, with noise of
/// the configured 2 dB-Hz (mean within 4 standard errors of 0, standard deviation within 4
/// standard errors of 2).
#[test]
fn street_canyon_run_matches_the_closed_form_per_pseudorange() {
    use crate::map::buildings::tests::Canyon;
    use crate::map::buildings::{Building, LineOfSight};
    let secs = 600;
    let (traj, map) = straight_road(1, secs, None);
    let (w, h) = (20.0, 18.0);
    let rect = |y0: f64, y1: f64| Building {
        outline: vec![[-3000.0, y0], [10_000.0, y0], [10_000.0, y1], [-3000.0, y1]],
        height_m: h,
    };
    let city = vec![
        rect(w / 2.0, w / 2.0 + 30.0),
        rect(-w / 2.0 - 30.0, -w / 2.0),
    ];
    let cfg = EmulatorConfig::urban();
    let u = cfg.urban.clone().unwrap();
    let nav = synthetic_nav_for(&traj, &cfg);
    let p = proj(&map);
    let go = |b: &[Building]| {
        emulate_with_progress(&traj, &map, &p, &nav, &cfg, 5, Some(b), &|| {}).unwrap()
    };
    let urban = go(&city);
    let open = go(&[]);
    assert!(open
        .truth
        .multipath
        .iter()
        .all(|m| m.nlos_delay_m.is_none()));
    let (_, urban_log) = &urban.logs[0];
    let (_, open_log) = &open.logs[0];
    let by_time: HashMap<i64, &ObsEpoch> = (urban_log.epochs.iter())
        .map(|e| ((e.time.tow_s * 10.0).round() as i64, e))
        .collect();
    let nlos_truth: HashMap<(i64, SatId), f64> = (urban.truth.multipath.iter())
        .filter_map(|m| {
            Some((
                ((m.time.tow_s * 10.0).round() as i64, m.sat),
                m.nlos_delay_m?,
            ))
        })
        .collect();
    let (mut n, mut clear, mut nlos, mut lost) = (0usize, 0usize, 0usize, 0usize);
    let (mut r_sum, mut r2_sum, mut r_n) = (0.0, 0.0, 0usize);
    for (k, e) in open_log.epochs.iter().enumerate() {
        let truth = &open.truth.samples[k];
        assert_eq!(truth.time, e.time);
        let rx = p.net_to_ecef(truth.pos_m);
        let frame = LocalFrame::new(ecef_to_geodetic(&rx));
        let canyon = Canyon {
            w,
            h,
            h_a: u.antenna_height_m,
            x0: truth.pos_m[1],
        };
        let key = (e.time.tow_s * 10.0).round() as i64;
        let t_r = e.time.add_s(-truth.clock_bias_m / C_MPS);
        for s in &e.sats {
            n += 1;
            let ephs: Vec<Ephemeris> = (nav.ephemerides.iter())
                .filter(|x| x.sat == s.sat)
                .copied()
                .collect();
            let eph = select_ephemeris(&ephs, s.sat, &e.time).unwrap();
            let (st, _, _) = light_time_geometry(eph, &t_r, &rx);
            let (el, az) = el_az(&frame, &rx, &st.pos_m);
            let got = by_time
                .get(&key)
                .and_then(|ue| ue.sats.iter().find(|x| x.sat == s.sat));
            let mut want = canyon.classify(el, az + std::f64::consts::FRAC_PI_2);
            if matches!(want, LineOfSight::Reflected { .. })
                && cn0_mean_dbhz(el, u.nlos_loss_db) < u.tracking_threshold_dbhz
            {
                want = LineOfSight::Blocked;
            }
            match (want, got) {
                (LineOfSight::Clear, Some(o)) => {
                    clear += 1;
                    assert_eq!(o.pseudorange_m, s.pseudorange_m, "clear {:?}", s.sat);
                    let r = o.snr_dbhz.unwrap() - cn0_mean_dbhz(el, 0.0);
                    (r_sum, r2_sum, r_n) = (r_sum + r, r2_sum + r * r, r_n + 1);
                }
                (LineOfSight::Reflected { extra_delay_m }, Some(o)) => {
                    nlos += 1;
                    let d = o.pseudorange_m - s.pseudorange_m;
                    assert!((d - extra_delay_m).abs() < 1.5e-3, "{d} vs {extra_delay_m}");
                    let recorded = nlos_truth[&(key, s.sat)];
                    assert!((recorded - extra_delay_m).abs() < 1e-6);
                    let r = o.snr_dbhz.unwrap() - cn0_mean_dbhz(el, u.nlos_loss_db);
                    (r_sum, r2_sum, r_n) = (r_sum + r, r2_sum + r * r, r_n + 1);
                }
                (LineOfSight::Blocked, None) => lost += 1,
                (want, got) => panic!(
                    "{:?} at {} (el {:.2} deg, az {:.2} deg): closed form {want:?}, emulated {got:?}",
                    s.sat,
                    e.time.tow_s,
                    el.to_degrees(),
                    az.to_degrees()
                ),
            }
        }
    }
    assert_eq!(
        nlos,
        nlos_truth.len(),
        "every NLOS pseudo-range is in the truth"
    );
    let mean = r_sum / r_n as f64;
    let sd = (r2_sum / r_n as f64 - mean * mean).sqrt();
    let sigma = cfg.extra_observables.snr_sigma_dbhz;
    // Standard error of the mean sigma / sqrt(n); of the sample standard deviation about
    // sigma / sqrt(2 n).
    assert!(
        mean.abs() < 4.0 * sigma / (r_n as f64).sqrt(),
        "C/N0 residual mean {mean}"
    );
    assert!(
        (sd - sigma).abs() < 4.0 * sigma / (2.0 * r_n as f64).sqrt(),
        "C/N0 sd {sd}"
    );
    eprintln!(
        "canyon run: {n} open-sky pseudo-ranges: {clear} clear ({:.3}), {nlos} NLOS ({:.3}), \
         {lost} lost ({:.3}); C/N0 residual mean {mean:.3}, sd {sd:.3} dB-Hz",
        clear as f64 / n as f64,
        nlos as f64 / n as f64,
        lost as f64 / n as f64
    );
    assert!(clear > 0 && nlos > 0 && lost > 0, "every class occurs");
}
