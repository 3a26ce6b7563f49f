//! Integration tests: emulate. The emulated error components have the statistics their
//! configuration says, and a pseudo-range minus every modelled term is the white noise.
//!
//! Tolerances come from the sample sizes: a sample mean of N independent N(0, s^2) draws has
//! standard error s / sqrt(N), a sample variance has relative standard error sqrt(2 / N), a
//! proportion sqrt(p (1 - p) / N). [`Z`] of those standard errors make a false failure a
//! one-in-a-million event, while a wrong model (a missing factor dt, a wrong sign of the Earth
//! rotation term) misses by far more.
use coopnav::frames::{ecef_to_geodetic, GpsTime, LocalFrame, NetProjection};
use coopnav::gnss::atmosphere::{klobuchar_delay_m, saastamoinen_delay_m};
use coopnav::gnss::emulator::{
    emulate, synthetic_nav_for, EmulatedRun, EmulatorConfig, MultipathConfig,
};
use coopnav::gnss::observation::range_m;
use coopnav::gnss::orbit::{sat_state, select_ephemeris};
use coopnav::gnss::C_MPS;
use coopnav::map::RoadMap;
use coopnav::sumo::{FcdSample, Trajectories, VehicleTrack};
use std::collections::HashMap;

/// Number of standard errors allowed (5: two-sided false-failure probability 5.7e-7).
const Z: f64 = 5.0;

/// `n` vehicles driving east at 10 m/s on a straight lane along y = 0, 20 m apart, sampled
/// every second for `secs` seconds.
fn straight_road(n: usize, secs: usize) -> (Trajectories, RoadMap, NetProjection) {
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
        lane_ids: vec![coopnav::testkit::ONE_LANE_ID.into()],
        timesteps: secs + 1,
    };
    let map = coopnav::testkit::one_lane_map(100_000.0);
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    (traj, map, proj)
}

fn run(n: usize, secs: usize, cfg: &EmulatorConfig, seed: u64) -> (EmulatedRun, NetProjection) {
    let (traj, map, proj) = straight_road(n, secs);
    let nav = synthetic_nav_for(&traj, cfg);
    (emulate(&traj, &map, &proj, &nav, cfg, seed).unwrap(), proj)
}

fn key(t: &GpsTime) -> i64 {
    (t.total_s() * 1e4).round() as i64
}

/// One pseudo-range with everything modelled removed, computed independently of the
/// emulator: light time by iteration in the ECEF frame of transmission plus the Sagnac term
/// (a different formulation from the emulator's rotation of the satellite position).
struct Residual {
    vehicle: String,
    time: GpsTime,
    prn: u8,
    el_rad: f64,
    multipath_m: f64,
    /// P - rho - b + c dt_sat - Klobuchar - Saastamoinen - common truth - multipath truth.
    residual_m: f64,
}

fn residuals(run: &EmulatedRun, proj: &NetProjection) -> Vec<Residual> {
    let samples: HashMap<(&str, i64), &coopnav::gnss::truth::TruthSample> = run
        .truth
        .samples
        .iter()
        .map(|s| ((s.vehicle.as_str(), key(&s.time)), s))
        .collect();
    let common: HashMap<(i64, u8), f64> = run
        .truth
        .common_bias
        .iter()
        .map(|c| ((key(&c.time), c.sat.prn), c.common_m))
        .collect();
    let mp: HashMap<(&str, i64, u8), f64> = run
        .truth
        .multipath
        .iter()
        .map(|m| ((m.vehicle.as_str(), key(&m.time), m.sat.prn), m.multipath_m))
        .collect();
    let alpha = run.nav.iono_alpha.unwrap();
    let beta = run.nav.iono_beta.unwrap();
    let mut out = Vec::new();
    for (id, log) in &run.logs {
        for ep in &log.epochs {
            let s = samples[&(id.as_str(), key(&ep.time))];
            let rx = proj.net_to_ecef(s.pos_m);
            let g = ecef_to_geodetic(&rx);
            let frame = LocalFrame::new(g);
            let t_r = ep.time.add_s(-s.clock_bias_m / C_MPS);
            for o in &ep.sats {
                let eph = select_ephemeris(&run.nav.ephemerides, o.sat, &ep.time).unwrap();
                let mut tau = 0.07;
                let mut sat = sat_state(eph, &t_r.add_s(-tau));
                let mut rho = 0.0;
                for _ in 0..10 {
                    sat = sat_state(eph, &t_r.add_s(-tau));
                    let p = sat.pos_m;
                    rho = range_m(&p, &rx);
                    tau = rho / C_MPS;
                }
                let d = frame.rotate_to_enu(&(sat.pos_m - rx));
                let el = (d.z / d.norm()).asin();
                let az = d.x.atan2(d.y);
                let k =
                    klobuchar_delay_m(&alpha, &beta, g.lat_rad, g.lon_rad, az, el, ep.time.tow_s);
                let tr = saastamoinen_delay_m(g.lat_rad, g.height_m, el);
                let c = common[&(key(&ep.time), o.sat.prn)];
                let m = mp
                    .get(&(id.as_str(), key(&ep.time), o.sat.prn))
                    .copied()
                    .unwrap_or(0.0);
                out.push(Residual {
                    vehicle: id.clone(),
                    time: ep.time,
                    prn: o.sat.prn,
                    el_rad: el,
                    multipath_m: m,
                    residual_m: o.pseudorange_m - rho - s.clock_bias_m + C_MPS * sat.clock_s
                        - k
                        - tr
                        - c
                        - m,
                });
            }
        }
    }
    out
}

fn mean_var(xs: impl Iterator<Item = f64>) -> (f64, f64, usize) {
    let v: Vec<f64> = xs.collect();
    let n = v.len();
    let mean = v.iter().sum::<f64>() / n as f64;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, var, n)
}

fn assert_variance(what: &str, var: f64, want: f64, n_eff: f64) {
    let tol = Z * (2.0 / n_eff).sqrt();
    eprintln!(
        "{what}: variance {var:.6} vs {want:.6} (relative tolerance {tol:.4}, N_eff {n_eff:.0})"
    );
    assert!(
        (var / want - 1.0).abs() < tol,
        "{what}: variance {var} vs configured {want} (tolerance {tol} relative)"
    );
}

#[test]
fn paper_multipath_free_pseudorange_minus_modelled_terms_is_the_white_noise() {
    let cfg = EmulatorConfig::paper_multipath_free();
    let (run, proj) = run(20, 60, &cfg, 11);
    let res = residuals(&run, &proj);
    let (mean, var, n) = mean_var(res.iter().map(|r| r.residual_m));
    // Every epoch has the 6 selected satellites.
    assert_eq!(n, 20 * 601 * 6);
    let sigma = cfg.noise.sigma_z_m;
    assert!(
        mean.abs() < Z * sigma / (n as f64).sqrt(),
        "mean residual {mean} m"
    );
    // The 1 mm rounding of RINEX adds 1e-6 / 12 m^2: far below the tolerance.
    assert_variance("white noise sigma_z^2", var, sigma * sigma, n as f64);
    let worst = res.iter().map(|r| r.residual_m.abs()).fold(0.0, f64::max);
    assert!(worst < 6.0 * sigma, "largest residual {worst} m");
}

#[test]
fn realistic_pseudorange_residual_is_elevation_scaled_white_noise() {
    let cfg = EmulatorConfig::realistic();
    let (run, proj) = run(10, 60, &cfg, 12);
    let res = residuals(&run, &proj);
    // Normalised by the configured sigma(el) = sigma_z / sin(el). The common truth is taken at
    // the group's centre; within 200 m its difference from each vehicle's is below 1 mm.
    let (mean, var, n) = mean_var(
        res.iter()
            .map(|r| r.residual_m * r.el_rad.sin() / cfg.noise.sigma_z_m),
    );
    assert!(n > 10 * 601 * 5, "{n} pseudo-ranges");
    assert!(mean.abs() < Z / (n as f64).sqrt(), "normalised mean {mean}");
    assert_variance("normalised white noise", var, 1.0, n as f64);
    let mask = cfg.elevation_mask_deg.to_radians();
    assert!(res.iter().all(|r| r.el_rad >= mask - 1e-6));

    // Multipath: m / sigma_mp(el) is a unit-variance Gauss-Markov process per vehicle and
    // satellite with lag-one correlation phi = exp(-dt / tau).
    let MultipathConfig::ElevationGaussMarkov {
        sigma0_m,
        elevation_scale_deg,
        tau_s,
    } = cfg.multipath
    else {
        panic!("realistic multipath model changed")
    };
    let mut series: HashMap<(&str, u8), Vec<(f64, f64)>> = HashMap::new();
    for r in &res {
        let s = sigma0_m * (-r.el_rad.to_degrees() / elevation_scale_deg).exp();
        series
            .entry((r.vehicle.as_str(), r.prn))
            .or_default()
            .push((r.time.total_s(), r.multipath_m / s));
    }
    let dt = 1.0 / cfg.rate_hz;
    let phi = (-dt / tau_s).exp();
    let (mut s2, mut n2, mut sxy, mut sxx) = (0.0, 0usize, 0.0, 0.0);
    for v in series.values() {
        for (i, (_, u)) in v.iter().enumerate() {
            s2 += u * u;
            n2 += 1;
            if i > 0 && (v[i].0 - v[i - 1].0 - dt).abs() < 1e-6 {
                sxy += v[i - 1].1 * u;
                sxx += v[i - 1].1 * v[i - 1].1;
            }
        }
    }
    // Samples of an AR(1) process: the sample variance's relative standard error is
    // sqrt(2 / N * (1 + phi^2) / (1 - phi^2)), i.e. N_eff = N (1 - phi^2) / (1 + phi^2).
    // The streams are started from their stationary law, so all samples count.
    let n_eff = n2 as f64 * (1.0 - phi * phi) / (1.0 + phi * phi);
    assert_variance("unit multipath process", s2 / n2 as f64, 1.0, n_eff);
    let rho = sxy / sxx;
    let tol = Z * ((1.0 - phi * phi) / n2 as f64).sqrt();
    eprintln!("multipath lag-one correlation {rho:.4} vs {phi:.4} (tolerance {tol:.4})");
    assert!(
        (rho - phi).abs() < tol,
        "lag-one correlation {rho} vs {phi}"
    );
}

#[test]
fn paper_multipath_probability_and_magnitude() {
    let cfg = EmulatorConfig::paper_multipath();
    let (run, proj) = run(20, 60, &cfg, 13);
    let n: usize = run
        .logs
        .iter()
        .map(|(_, l)| l.epochs.iter().map(|e| e.sats.len()).sum::<usize>())
        .sum();
    let hits = run.truth.multipath.len();
    let p = hits as f64 / n as f64;
    let tol = Z * (0.25f64 * 0.75 / n as f64).sqrt();
    eprintln!("multipath probability {p:.4} of {n} pseudo-ranges (tolerance {tol:.4})");
    assert!((p - 0.25).abs() < tol, "multipath probability {p}");
    assert!(run.truth.multipath.iter().all(|m| m.multipath_m == 4.0));
    // Independent each epoch: the chance that a pseudo-range with multipath is followed by
    // another on the same satellite is p again.
    let set: std::collections::HashSet<(&str, i64, u8)> = run
        .truth
        .multipath
        .iter()
        .map(|m| (m.vehicle.as_str(), key(&m.time), m.sat.prn))
        .collect();
    let step = key(&GpsTime::new(0, 0.1));
    let follow = run
        .truth
        .multipath
        .iter()
        .filter(|m| set.contains(&(m.vehicle.as_str(), key(&m.time) + step, m.sat.prn)))
        .count();
    let q = follow as f64 / hits as f64;
    let tol = Z * (0.25f64 * 0.75 / hits as f64).sqrt();
    assert!(
        (q - 0.25).abs() < tol,
        "P(multipath | multipath before) = {q}"
    );
    // And the residual after removing the truth's multipath is the white noise again.
    let res = residuals(&run, &proj);
    let (_, var, n) = mean_var(res.iter().map(|r| r.residual_m));
    assert_variance("white noise with multipath removed", var, 1.0, n as f64);
}

#[test]
fn paper_common_bias_is_the_papers_random_walk() {
    let cfg = EmulatorConfig::paper_multipath_free();
    let (run, _) = run(1, 1200, &cfg, 14);
    let mut by_prn: HashMap<u8, Vec<(i64, f64)>> = HashMap::new();
    for c in &run.truth.common_bias {
        by_prn
            .entry(c.sat.prn)
            .or_default()
            .push((key(&c.time), c.common_m));
    }
    let step = key(&GpsTime::new(0, 0.1));
    let incs: Vec<f64> = by_prn
        .values()
        .flat_map(|v| {
            v.windows(2)
                .filter(|w| w[1].0 - w[0].0 == step)
                .map(|w| w[1].1 - w[0].1)
                .collect::<Vec<_>>()
        })
        .collect();
    // C_t = C_{t-1} + w dt, w ~ N(0, sigma_c^2): increment variance sigma_c^2 dt^2.
    let want = 0.01 * 0.1 * 0.1;
    let (mean, var, n) = mean_var(incs.into_iter());
    assert!(n >= 6 * 11_000, "{n} increments");
    assert!(
        mean.abs() < Z * (want / n as f64).sqrt(),
        "mean increment {mean}"
    );
    assert_variance("random-walk increment", var, want, n as f64);
}

#[test]
fn receiver_clock_is_the_two_state_tcxo_process() {
    let cfg = EmulatorConfig::paper_multipath_free();
    let (run, _) = run(30, 60, &cfg, 15);
    let dt = 0.1;
    let (mut db, mut dd) = (Vec::new(), Vec::new());
    for w in run.truth.samples.windows(2) {
        if w[0].vehicle != w[1].vehicle {
            continue;
        }
        db.push(w[1].clock_bias_m - w[0].clock_bias_m - w[0].clock_drift_mps * dt);
        dd.push(w[1].clock_drift_mps - w[0].clock_drift_mps);
    }
    let c = &cfg.receiver_clock;
    let want_b = c.q_bias_m2_s * dt + c.q_drift_m2_s3 * dt.powi(3) / 3.0;
    let want_d = c.q_drift_m2_s3 * dt;
    let (_, vb, n) = mean_var(db.into_iter());
    assert_variance("clock bias increment", vb, want_b, n as f64);
    let (_, vd, n) = mean_var(dd.into_iter());
    assert_variance("clock drift increment", vd, want_d, n as f64);
}

#[test]
fn lateral_wander_has_the_configured_std() {
    let cfg = EmulatorConfig {
        // Fewer satellites keep the test quick; wander does not depend on them.
        max_satellites: Some(4),
        ..EmulatorConfig::realistic()
    };
    let (run, _) = run(1000, 60, &cfg, 16);
    // The road is y = 0 driven east, so the left offset is +y. Take each vehicle's first and
    // last sample, 60 s = 6 tau apart (correlation e^-6 * 7 = 0.017 for the critically damped
    // process): 2000 nearly independent draws of the stationary law.
    let mut first: HashMap<&str, (f64, f64)> = HashMap::new();
    let mut last: HashMap<&str, (f64, f64)> = HashMap::new();
    for s in &run.truth.samples {
        first
            .entry(&s.vehicle)
            .or_insert((s.pos_m[1], s.vel_mps[1]));
        last.insert(&s.vehicle, (s.pos_m[1], s.vel_mps[1]));
    }
    let draws: Vec<(f64, f64)> = first.values().chain(last.values()).copied().collect();
    let (mean, var, n) = mean_var(draws.iter().map(|d| d.0));
    assert!(
        mean.abs() < Z * cfg.wander.sigma_m / (n as f64).sqrt(),
        "{mean}"
    );
    assert_variance("lateral wander", var, cfg.wander.sigma_m.powi(2), n as f64);
    let (_, vr, n) = mean_var(draws.iter().map(|d| d.1));
    let want_rate = (cfg.wander.sigma_m / cfg.wander.tau_s).powi(2);
    assert_variance("lateral wander rate", vr, want_rate, n as f64);
}
