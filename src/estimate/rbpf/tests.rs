//! Unit tests of the RBPF's stages on the synthetic scenario.
use super::init::robust_mean;
use super::predict::{turning_segments, BiasWalk};
use super::resample::{common_offsets, offset_cov};
use super::update::pseudorange_variance_m2;
use super::*;
use crate::estimate::config::{Resample, RougheningMode};
use predict::Rng;
use rand_distr::{Distribution, StandardNormal};
#[test]
fn underflowed_weights_reseed_the_group_and_say_so() {
    let (s, mut f) = synthetic_filter_with(2, 60, |_| {});
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    for e in &s.epochs[..30] {
        f.step(e, &mut out).unwrap();
    }
    assert!(out.iter().all(|e| !e.diag.reseeded));
    // Force every weight to underflow: the next epoch must re-seed and report it.
    for w in f.logw.iter_mut() {
        *w = f64::NEG_INFINITY;
    }
    out.clear();
    f.step(&s.epochs[30], &mut out).unwrap();
    assert_eq!(f.reseeds(), 1);
    assert!(
        !out.is_empty() && out.iter().all(|e| e.diag.reseeded),
        "{out:?}"
    );
    out.clear();
    for e in &s.epochs[31..] {
        f.step(e, &mut out).unwrap();
    }
    assert!(out
        .iter()
        .all(|e| !e.diag.reseeded && e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite())));
}

fn synthetic_filter(seed: u64) -> (crate::testkit::synthetic::Scenario, Rbpf) {
    synthetic_filter_with(seed, 150, |_| {})
}

/// The synthetic scenario of `seed` with `epochs` epochs and an `rbpf` on it with the
/// defaults changed by `tweak`.
fn synthetic_filter_with(
    seed: u64,
    epochs: usize,
    tweak: impl FnOnce(&mut EstimatorConfig),
) -> (crate::testkit::synthetic::Scenario, Rbpf) {
    use crate::testkit::synthetic::{generate, ScenarioParams};
    let s = generate(&ScenarioParams {
        seed,
        epochs,
        ..Default::default()
    });
    let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
    let ctx = Context::new(proj, &s.map, s.ground_height_m);
    let mut cfg = EstimatorConfig::default();
    cfg.map.ground_height_m = s.ground_height_m.into();
    tweak(&mut cfg);
    let f = Rbpf::new(ctx, cfg.validate().unwrap(), None, "rbpf").unwrap();
    (s, f)
}

#[test]
fn wrong_biases_in_every_particle_are_detected_and_the_group_reseeded() {
    let (s, mut f) = synthetic_filter(3);
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    for e in &s.epochs[..40] {
        f.step(e, &mut out).unwrap();
    }
    assert_eq!((f.reseeds(), f.rejoins()), (0, 0));
    // Every particle now holds biases 8 m off, alternating in sign over the satellites:
    // no common offset explains them and most pseudo-ranges fail the gate.
    for p in f.parts.iter_mut() {
        for (j, b) in p.bias.iter_mut().enumerate() {
            *b += if j % 2 == 0 { 8.0 } else { -8.0 };
        }
    }
    out.clear();
    for e in &s.epochs[40..70] {
        f.step(e, &mut out).unwrap();
    }
    assert_eq!(f.lock_reseeds(), 1, "rejoins {}", f.rejoins());
    assert!(out.iter().any(|e| e.diag.reseeded));
    out.clear();
    for e in &s.epochs[70..] {
        f.step(e, &mut out).unwrap();
    }
    assert_eq!(f.lock_reseeds(), 1);
    assert!(out
        .iter()
        .all(|e| !e.diag.reseeded && e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite())));
}

#[test]
fn one_lost_vehicle_is_rejoined_alone() {
    let (s, mut f) = synthetic_filter(4);
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    for e in &s.epochs[..40] {
        f.step(e, &mut out).unwrap();
    }
    // Vehicle slot 0's EKFs jump 25 m north in every particle: its gate rejects every
    // pseudo-range from then on and its prediction sits off every lane.
    for p in f.parts.iter_mut() {
        if let Some(v) = p.veh[0].as_mut() {
            v.ekf.x[ekf::IY] += 25.0;
        }
    }
    let id = f.vehs[0].id.clone();
    out.clear();
    for e in &s.epochs[40..70] {
        f.step(e, &mut out).unwrap();
    }
    assert_eq!((f.lock_reseeds(), f.rejoins()), (0, 1));
    assert!(out
        .iter()
        .filter(|e| e.diag.reseeded)
        .all(|e| e.vehicle == id));
    assert!(out.iter().any(|e| e.diag.reseeded));
}

#[test]
fn robust_mean_leaves_out_outliers() {
    assert_eq!(robust_mean(&mut Vec::new()), 0.0);
    assert_eq!(robust_mean(&mut [2.0]), 2.0);
    let mut v = [1.0, 1.2, 0.8, 1.1, 0.9, 9.0];
    assert!((robust_mean(&mut v) - 1.0).abs() < 1e-12);
}

#[test]
fn observed_roughening_leaves_an_unweighted_offset_alone() {
    // Spread of the common offset after one resampling with uniform weights (systematic
    // resampling then keeps every particle once, and the map removed no spread).
    let spread_growth = |mode: RougheningMode| {
        let (s, mut f) = synthetic_filter_with(4, 40, |cfg| {
            cfg.rbpf.roughening_mode = mode;
            cfg.rbpf.resample = Resample::Always;
        });
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..30] {
            f.step(e, &mut out).unwrap();
        }
        let trace = |f: &Rbpf| {
            let c = offset_cov(&common_offsets(&f.parts, f.vehs.len()), None);
            c[(0, 0)] + c[(1, 1)]
        };
        let before = trace(&f);
        let n = f.parts.len();
        let work = f.make_work(&s.epochs[30], &[]);
        f.resample(&vec![1.0 / n as f64; n], &work);
        (before, trace(&f))
    };
    let (b, a) = spread_growth(RougheningMode::Observed);
    // Only the floor's jitter (0.01 m per axis) is added: 2e-4 m^2 expected, plus the sample
    // covariance of the jitter with the offsets (about 2 x 0.01 x sqrt(b / n) per axis, a few
    // 1e-3 for b near 0.5 m^2): well within 1 % of b, where isotropic roughening doubles it.
    assert!((a - b).abs() < 0.01 * b && b > 1e-3, "{b} -> {a}");
    let (b, a) = spread_growth(RougheningMode::Isotropic);
    // Isotropic: factor 1 x the spread, the variance about doubles.
    assert!(a > 1.5 * b, "{b} -> {a}");
}

#[test]
fn gauss_markov_anchor_keeps_the_prior_spread_and_off_is_the_random_walk() {
    let mut cfg = EstimatorConfig::default();
    assert!(cfg.rbpf.bias_correlation_s > 0.0, "the anchor is a default");
    assert_eq!(cfg.paper_preset().rbpf.bias_correlation_s, 0.0);
    cfg.rbpf.bias_correlation_s = 0.0;
    let (phi, sd) = BiasWalk::new(&cfg).transition(0.1);
    assert_eq!(phi, 1.0);
    assert!((sd - (0.1 * cfg.rbpf.bias_random_walk_m2_per_s).sqrt()).abs() < 1e-15);
    // A random walk: ten steps of 0.1 s gain the variance of one step of 1 s.
    let (_, sd1) = BiasWalk::new(&cfg).transition(1.0);
    assert!((10.0 * sd * sd - sd1 * sd1).abs() < 1e-15, "{sd} {sd1}");
    cfg.rbpf.bias_correlation_s = 300.0;
    cfg.rbpf.bias_prior_sigma_m = 2.0;
    cfg.rbpf.bias_random_walk_m2_per_s = 0.0;
    let (phi, sd) = BiasWalk::new(&cfg).transition(0.1);
    assert!((phi - (-0.1f64 / 300.0).exp()).abs() < 1e-15);
    // Stationary: a bias with variance sigma_p^2 keeps it.
    let v = phi * phi * 4.0 + sd * sd;
    assert!((v - 4.0).abs() < 1e-12, "{v}");
    // Mean reversion: after tau the mean is down to 1/e.
    assert!((phi.powi(3000) - (-1.0f64).exp()).abs() < 1e-9);
}

#[test]
fn elevation_model_adds_variance_at_low_elevation_only_when_on() {
    let mut cfg = EstimatorConfig::default();
    // On by default: s0 = 10 m, scale 15 deg.
    let at15 = pseudorange_variance_m2(&cfg, 15f64.to_radians());
    assert!((at15 - (1.0 + (10.0 * (-1.0f64).exp()).powi(2))).abs() < 1e-12);
    cfg.measurement.elevation_sigma0_m = 0.0;
    assert_eq!(pseudorange_variance_m2(&cfg, 0.1), 1.0);
    cfg.measurement.elevation_sigma0_m = 3.0;
    cfg.measurement.elevation_scale_deg = 15.0;
    assert!((pseudorange_variance_m2(&cfg, 0.0) - 10.0).abs() < 1e-12);
    let at30 = pseudorange_variance_m2(&cfg, 30f64.to_radians());
    assert!((at30 - (1.0 + (3.0 * (-2.0f64).exp()).powi(2))).abs() < 1e-12);
    assert!(pseudorange_variance_m2(&cfg, 90f64.to_radians()) < 1.001);
}

#[test]
fn only_turning_junction_lanes_are_turn_segments() {
    use crate::map::{EdgeFunction, Lane, RoadMap};
    let lane = |id: &str, f: EdgeFunction, shape: Vec<[f64; 2]>| Lane {
        id: id.into(),
        edge_id: id.into(),
        function: f,
        index: 0,
        width_m: 3.2,
        speed_mps: 13.9,
        length_m: 0.0,
        shape,
        z_m: vec![],
        allows_vehicles: true,
    };
    let map = RoadMap {
        lanes: vec![
            // A normal lane with a bend: not a junction lane.
            lane(
                "a_0",
                EdgeFunction::Normal,
                vec![[-100.0, 0.0], [0.0, 0.0], [0.0, 100.0]],
            ),
            // Right turn through a junction (90 degrees in three pieces).
            lane(
                ":j_0_0",
                EdgeFunction::Internal,
                vec![[200.0, 0.0], [205.0, -1.0], [209.0, -5.0], [210.0, -10.0]],
            ),
            // Straight through the junction.
            lane(
                ":j_1_0",
                EdgeFunction::Internal,
                vec![[200.0, 3.0], [215.0, 3.0]],
            ),
        ],
        ..Default::default()
    };
    let set = crate::map::LaneIndex::from_map(&map);
    let t = turning_segments(&set, 30.0);
    let segs = set.segments();
    assert_eq!(t.len(), segs.len());
    for (sg, &flag) in segs.iter().zip(&t) {
        assert_eq!(flag, sg.lane == 1, "lane {}", sg.lane);
    }
    // A 90 degree turn is no turn for a 100 degree threshold.
    assert!(turning_segments(&set, 100.0).iter().all(|&f| !f));
}

#[test]
fn gate_thresholds_and_decisions() {
    let g = Gate::new(0.95, 1.0, 0.99);
    assert!((g.t1 - 3.841_458_820_694_124).abs() < 1e-6, "{}", g.t1);
    assert!((g.t3 - 6.634_896_601_021_214).abs() < 1e-6);
    assert!(g.t2.is_infinite());
    // Below F^-1(alpha1): always accepted, whatever u.
    assert!(!g.reject(3.0, 0.0));
    // D^2 = 6.635: F = 0.99, rejection probability (0.99 - 0.95)/0.05 = 0.8.
    assert!(g.reject(g.t3, 0.79));
    assert!(!g.reject(g.t3, 0.81));
    // Huge D^2: F -> 1, rejection probability -> 1.
    assert!(g.reject(100.0, 0.999_999));
    // alpha2 < 1: above F^-1(alpha2) rejected with certainty.
    let g2 = Gate::new(0.95, 0.99, 0.99);
    assert!(g2.reject(7.0, 1.0));
    assert!((Gate::cdf(3.841_458_820_694_124) - 0.95).abs() < 1e-9);
}

#[test]
fn weight_forms_are_eq_11_or_the_sequential_innovations() {
    use super::update::weight_form;
    use crate::estimate::config::WeightForm as Kind;
    // N(nu; 0, 4) at nu = 2 (d2 = 1): -0.5 ln(2 pi 4) - 0.5.
    let want = -0.5 * (2.0 * std::f64::consts::PI * 4.0).ln() - 0.5;
    let paper = weight_form(Kind::Paper);
    assert!((paper.prior(4.0, 1.0) - want).abs() < 1e-12);
    assert_eq!(paper.sequential(4.0, 2.0), 0.0);
    let exact = weight_form(Kind::Exact);
    assert_eq!(exact.prior(4.0, 1.0), 0.0);
    assert!((exact.sequential(4.0, 2.0) - want).abs() < 1e-12);
}

/// A filter after a few epochs, one vehicle's work at the next epoch and its filter in
/// particle 0.
fn one_vehicle(tweak: impl FnOnce(&mut EstimatorConfig)) -> (Rbpf, VehWork, VehFilter) {
    let (s, mut f) = synthetic_filter_with(4, 12, tweak);
    for e in &s.epochs[..10] {
        f.step(e, &mut ()).unwrap();
    }
    let mut work = f.make_work(&s.epochs[10], &[]);
    let w = work.swap_remove(0);
    let vf = f.parts[0].veh[w.slot].expect("vehicle in particle 0");
    (f, w, vf)
}

#[test]
fn one_mode_never_switches_and_two_modes_switch_at_the_configured_rate() {
    use super::predict::motion_model;
    let mut rng = stream(1, 0, 0, Stream::Particle);
    let (f, mut w, vf) = one_vehicle(|c| c.motion.modes = false);
    w.turn = false;
    let m = motion_model(&f.cfg);
    let mut v = vf;
    for _ in 0..50 {
        m.predict(&mut v, &w, &mut rng);
        assert!(v.manoeuvre);
    }
    // One mode: the manoeuvre variances.
    let q = super::super::single::process_noise(&f.cfg);
    assert_eq!(v.ekf, {
        let mut e = vf.ekf;
        for _ in 0..50 {
            e = ekf::predict(&e, &q, w.dt_s);
        }
        e
    });
    // The highest rate the configuration allows (100 /s: switch probability 1 - e^-10 per 0.1 s
    // step) switches at every one of these steps, a zero rate never.
    for (rate, flips) in [(100.0, true), (0.0, false)] {
        let (f, w, vf) = one_vehicle(|c| c.motion.mode_switch_per_s = rate);
        let m = motion_model(&f.cfg);
        let mut v = vf;
        for _ in 0..10 {
            let before = v.manoeuvre;
            m.predict(&mut v, &w, &mut rng);
            assert_eq!(v.manoeuvre != before, flips, "rate {rate}");
        }
    }
}

#[test]
fn turn_noise_applies_in_the_manoeuvre_mode_only_when_configured() {
    use super::predict::motion_model;
    let mut rng = stream(1, 0, 0, Stream::Particle);
    for only in [true, false] {
        let (f, mut w, mut vf) = one_vehicle(|c| {
            c.motion.mode_switch_per_s = 0.0;
            c.motion.turn_manoeuvre_only = only;
        });
        w.turn = true;
        vf.manoeuvre = false;
        let cruise = ekf::ProcessNoise {
            sigma_ax2_m2s4: f.cfg.motion.cruise_sigma_ax2_m2s4,
            sigma_ay2_m2s4: f.cfg.motion.cruise_sigma_ay2_m2s4,
            ..super::super::single::process_noise(&f.cfg)
        };
        let turning = ekf::ProcessNoise {
            sigma_ay2_m2s4: f.cfg.motion.turn_sigma_ay2_m2s4,
            ..cruise
        };
        let want = ekf::predict(&vf.ekf, if only { &cruise } else { &turning }, w.dt_s);
        let mut v = vf;
        motion_model(&f.cfg).predict(&mut v, &w, &mut rng);
        assert_eq!(v.ekf, want, "turn_manoeuvre_only = {only}");
    }
}

#[test]
fn resampling_every_epoch_or_when_the_ess_is_low() {
    use super::resample::Resampler;
    let mut cfg = EstimatorConfig::default().rbpf;
    cfg.particles = 4;
    let even = [0.25; 4];
    let peaked = [0.97, 0.01, 0.01, 0.01];
    cfg.resample = Resample::Always;
    let r = Resampler::new(&cfg);
    assert!(r.due(&even) && r.due(&peaked));
    cfg.resample = Resample::Ess;
    let r = Resampler::new(&cfg);
    assert!(!r.due(&even) && r.due(&peaked));
}

#[test]
fn the_map_weights_agree_on_a_vehicle_centred_on_a_lane() {
    use super::map_weight::{map_weight, MapQuery};
    use crate::estimate::config::{LaneProbability, MapConfig};
    use crate::map::prob::Gaussian2;
    let (f, w, _) = one_vehicle(|_| {});
    // The middle of the longest segment, 0.2 m sigma.
    let seg = f
        .ctx
        .lanes
        .segments()
        .iter()
        .max_by(|a, b| a.len_m.total_cmp(&b.len_m))
        .copied()
        .unwrap();
    let h = 0.5 * seg.len_m;
    let g = Gaussian2 {
        mean: [seg.a[0] + h * seg.u[0], seg.a[1] + h * seg.u[1]],
        cov: [[0.04, 0.0], [0.0, 0.04]],
    };
    let lanes = f.ctx.lanes.as_ref();
    let mut scratch = Vec::new();
    let weigh = |cfg: &MapConfig, draws: &[[f64; 2]], scratch: &mut Vec<u32>| {
        let q = MapQuery {
            g: &g,
            dir: None,
            draws,
        };
        map_weight(cfg).weight(lanes, &q, scratch)
    };
    let mut cfg = MapConfig {
        lane_probability: LaneProbability::Exact,
        ..f.cfg.map.clone()
    };
    let exact = weigh(&cfg, &[], &mut scratch);
    assert!(exact.0 > 0.9 && exact.0 == exact.1, "{exact:?}");
    assert!(map_weight(&cfg)
        .draws(1, 0, std::slice::from_ref(&w))
        .is_empty());
    cfg.lane_probability = LaneProbability::MonteCarlo;
    cfg.mc_samples = 4000;
    let draws = map_weight(&cfg).draws(1, 0, std::slice::from_ref(&w));
    assert_eq!((draws.len(), draws[0].len()), (1, 4000));
    let mc = weigh(&cfg, &draws[0], &mut scratch);
    assert!(
        (mc.0 - exact.0).abs() < 0.03 && mc.0 == mc.1,
        "{mc:?} vs {exact:?}"
    );
    cfg.lane_probability = LaneProbability::CentreLine;
    let c = weigh(&cfg, &[], &mut scratch);
    assert!(c.0 > 0.5 && c.0 <= c.1, "{c:?}");
}

#[test]
fn seeding_and_resampling_never_share_a_stream() {
    use rand::RngExt;
    let (_, mut f) = synthetic_filter_with(1, 2, |_| {});
    for n in 0..64 {
        f.reseeds = n;
        assert_ne!(
            f.seeding_stream().random::<u64>(),
            f.resampling_stream().random::<u64>(),
            "re-seed {n}"
        );
    }
}

#[test]
fn a_vanished_particle_with_a_nan_state_does_not_blank_the_estimate() {
    let (s, mut f) = synthetic_filter_with(2, 40, |_| {});
    for e in &s.epochs[..30] {
        f.step(e, &mut ()).unwrap();
    }
    // Particle 0 vanishes (weight 0) holding NaN states for every vehicle.
    f.logw[0] = f64::NEG_INFINITY;
    for v in f.parts[0].veh.iter_mut().flatten() {
        v.ekf.x[ekf::IX] = f64::NAN;
    }
    let n = f.vehs.len();
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    f.step(&s.epochs[30], &mut out).unwrap();
    assert_eq!(out.len(), n, "{out:?}");
    assert!(out
        .iter()
        .all(|e| e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite())));
}

#[test]
fn the_paper_reads_the_truth_at_its_first_seeding_only() {
    use crate::testkit::synthetic::{generate, ScenarioParams};
    let s = generate(&ScenarioParams {
        seed: 2,
        epochs: 40,
        ..Default::default()
    });
    let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
    let ctx = Context::new(proj, &s.map, s.ground_height_m);
    let mut cfg = EstimatorConfig::default().paper_preset();
    cfg.map.ground_height_m = s.ground_height_m.into();
    // A truth 30 m off every common bias: a seeding that reads it puts the biases there.
    let truth: BTreeMap<SatId, f64> = s
        .initial_common_bias
        .iter()
        .map(|(&prn, &b)| (prn, b + 30.0))
        .collect();
    let mut f = Rbpf::new(
        ctx,
        cfg.validate().unwrap(),
        Some(truth.clone()),
        "rbpf_paper",
    )
    .unwrap();
    let off_truth = |f: &Rbpf| {
        let mut d = Vec::new();
        for p in &f.parts {
            for (j, sat) in f.sats.iter().enumerate() {
                if let Some(t) = truth.get(&sat.sat) {
                    d.push((p.bias[j] - t).abs());
                }
            }
        }
        d.iter().sum::<f64>() / d.len() as f64
    };
    f.step(&s.epochs[0], &mut ()).unwrap();
    assert!(off_truth(&f) < 2.0, "{}", off_truth(&f));
    // Every weight vanishes: the re-seed is from the map, not the truth.
    for w in f.logw.iter_mut() {
        *w = f64::NEG_INFINITY;
    }
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    f.step(&s.epochs[1], &mut out).unwrap();
    assert_eq!(f.reseeds(), 1);
    assert!(off_truth(&f) > 10.0, "{}", off_truth(&f));
    assert!(!out.is_empty() && out.iter().all(|e| e.diag.uses_truth));
}

#[test]
fn a_rising_satellite_is_seeded_from_the_predicted_states() {
    use rand_distr::{Distribution, StandardNormal};
    let (s, mut f) = synthetic_filter_with(4, 12, |_| {});
    for e in &s.epochs[..10] {
        f.step(e, &mut ()).unwrap();
    }
    // Forget the last satellite slot, as if it rose at the next epoch.
    let prn = f.sats.pop().unwrap().sat;
    for p in f.parts.iter_mut() {
        p.bias.pop();
    }
    let epoch = &s.epochs[10];
    let work = f.make_work(epoch, &[]);
    f.seed_new_sats(epoch, &work);
    assert_eq!(f.sats.last().unwrap().sat, prn);
    // Particle 0: the mean residual over the vehicles that see it, each predicted by its
    // motion model (eq. 4), plus the stream's noise.
    let q = super::super::single::process_noise(&f.cfg);
    let p = &f.parts[0];
    let (mut acc, mut n) = (0.0, 0usize);
    for w in &work {
        let Some(k) = w.geom.sats.iter().position(|sat| sat.sat == prn) else {
            continue;
        };
        let x = ekf::predict(&p.veh[w.slot].unwrap().ekf, &q, w.dt_s).x;
        let (r, _, _) = w
            .geom
            .range_and_grad(k, &w.geom.ecef(x[ekf::IX], x[ekf::IY]));
        acc += w.geom.sats[k].rho_m - r - x[ekf::IB];
        n += 1;
    }
    assert!(n > 0);
    let mut rng = stream(f.cfg.seed, f.epoch_index, 0, Stream::NewSatellite(prn));
    let z: f64 = StandardNormal.sample(&mut rng);
    let sz = f.cfg.measurement.sigma_z2_m2.sqrt();
    let want = acc / n as f64 + z * sz / (n as f64).sqrt();
    let got = *p.bias.last().unwrap();
    assert!((got - want).abs() < 1e-6, "{got} vs {want}");
}

/// Moves every particle's common offset (vehicles and biases together) by `dir_m` times a
/// fresh standard normal draw (stream `seed`).
fn spread_offsets(f: &mut Rbpf, g: &[[f64; 2]], seed: u64, dir_m: [f64; 2]) {
    let mut r = <Rng as rand::SeedableRng>::seed_from_u64(seed);
    for p in f.parts.iter_mut() {
        let z: f64 = StandardNormal.sample(&mut r);
        super::resample::translate(p, [dir_m[0] * z, dir_m[1] * z], g);
    }
}

/// Normalised weights that see the common offsets' north component only, N(0, sigma_m^2).
fn north_only_weights(o: &[[f64; 2]], sigma_m: f64) -> Vec<f64> {
    let w: Vec<f64> = o
        .iter()
        .map(|o| (-0.5 * (o[1] / sigma_m).powi(2)).exp())
        .collect();
    let sum: f64 = w.iter().sum();
    w.iter().map(|x| x / sum).collect()
}

#[test]
fn holding_the_mean_stops_the_drift_along_a_direction_the_weights_cannot_see() {
    // On one east-west road, twenty resamplings by weights that see the common offset's
    // north component only (its spread renewed before each): the
    // set's mean east offset drifts by chance without the hold and stays put with it, while
    // the north mean still follows the weights.
    let drift = |hold: bool| {
        let (s, mut f) = synthetic_filter_with(5, 40, |cfg| {
            cfg.rbpf.resample = Resample::Always;
            cfg.rbpf.roughening_factor = 0.0;
            cfg.rbpf.resample_hold_mean = hold;
        });
        let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
        for e in &s.epochs[..30] {
            f.step(e, &mut out).unwrap();
        }
        // From here on the map is the east-west road alone: every vehicle near a lane is on
        // it, and the map cannot see an offset along it.
        let mut ew = s.map.clone();
        ew.lanes
            .retain(|l| l.id.starts_with("eb") || l.id.starts_with("wb"));
        let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
        f.ctx.lanes = Context::new(proj, &ew, s.ground_height_m).lanes;
        let nv = f.vehs.len();
        // Spread the east offsets (vehicles and biases together) so there is something to drift.
        let work = f.make_work(&s.epochs[30], &[]);
        let g = super::resample::mean_gradients(f.sats.len(), &work);
        spread_offsets(&mut f, &g, 99, [1.0, 0.0]);
        let mean = |f: &Rbpf| {
            let o = super::resample::vehicle_means(&f.parts, nv);
            let k = o.iter().flatten().count() as f64;
            let s = o
                .iter()
                .flatten()
                .fold([0.0; 2], |a, m| [a[0] + m[0], a[1] + m[1]]);
            [s[0] / k, s[1] / k]
        };
        let start = mean(&f);
        let (mut east2, mut north) = (0.0, 0.0);
        for i in 0..20 {
            // Fresh north spread each time (a diffusion the weights then cut down again).
            spread_offsets(&mut f, &g, 100 + i, [0.0, 1.0]);
            let before = mean(&f);
            let o = common_offsets(&f.parts, nv);
            let w = north_only_weights(&o, 0.2);
            let expected_north: f64 = o.iter().zip(&w).map(|(o, w)| o[1] * w).sum();
            f.resample(&w, &work);
            f.epoch_index += 1;
            let after = mean(&f);
            east2 += (after[0] - before[0]).powi(2);
            north += ((after[1] - before[1]) - expected_north).abs();
        }
        let end = mean(&f);
        ((end[0] - start[0]).abs(), east2.sqrt(), north / 20.0)
    };
    let (free_end, free_steps, _) = drift(false);
    let (held_end, held_steps, held_north) = drift(true);
    assert!(free_steps > 0.1, "the free set drifts east: {free_steps} m");
    // Held: the east mean is translated back exactly, to rounding.
    assert!(
        held_steps < 1e-9 && held_end < 1e-9,
        "{held_steps} {held_end} vs {free_steps} {free_end} m"
    );
    // North follows the weighted mean within a few cm per resampling.
    assert!(held_north < 0.05, "{held_north} m");
}

#[test]
fn observed_roughening_does_not_grow_a_spread_the_weights_cannot_see() {
    // Forty resamplings, with the default (observed) roughening, by weights that see the
    // common offset's north component only (its spread renewed before each): the east spread
    // is what resampling and the roughening's floor leave of it, and does not grow. Counting
    // the weights' chance reductions of the east spread as the map's made it grow at every
    // resampling.
    let (s, mut f) = synthetic_filter_with(5, 40, |cfg| {
        cfg.rbpf.resample = Resample::Always;
    });
    assert_eq!(f.cfg.rbpf.roughening_mode, RougheningMode::Observed);
    let mut out: Vec<super::super::VehicleEstimate> = Vec::new();
    for e in &s.epochs[..30] {
        f.step(e, &mut out).unwrap();
    }
    let nv = f.vehs.len();
    let work = f.make_work(&s.epochs[30], &[]);
    let g = super::resample::mean_gradients(f.sats.len(), &work);
    spread_offsets(&mut f, &g, 7, [2.0, 0.0]);
    let east_var = |f: &Rbpf| offset_cov(&common_offsets(&f.parts, nv), None)[(0, 0)];
    let start = east_var(&f);
    for i in 0..40 {
        spread_offsets(&mut f, &g, 200 + i, [0.0, 1.0]);
        let w = north_only_weights(&common_offsets(&f.parts, nv), 0.5);
        f.resample(&w, &work);
        f.epoch_index += 1;
    }
    let end = east_var(&f);
    assert!(start > 3.0, "{start} m^2");
    assert!(end < start, "east variance {start} -> {end} m^2");
}

#[test]
fn the_map_is_blind_along_one_road_and_sees_a_crossing() {
    let s = crate::testkit::synthetic::generate(&Default::default());
    let proj = crate::frames::NetProjection::from_location(&s.location, None).unwrap();
    let ctx = Context::new(proj, &s.map, s.ground_height_m);
    let blind = |xy: &[[f64; 2]]| {
        let means: Vec<Option<[f64; 2]>> = xy.iter().copied().map(Some).collect();
        super::resample::blind_direction(&means, ctx.lanes.as_ref())
    };
    // Two vehicles on the east-west road, one off every lane (ignored).
    let d = blind(&[[-200.0, -1.9], [150.0, 1.6], [300.0, 300.0]]).expect("blind along the road");
    assert!(d[0].abs() > 0.999, "{d:?}");
    // One more vehicle on the north-south road: the map sees every direction.
    assert_eq!(blind(&[[-200.0, -1.9], [150.0, 1.6], [1.7, 120.0]]), None);
    // No vehicle near a lane.
    assert_eq!(blind(&[[300.0, 300.0]]), None);
}
