//! A self-contained synthetic version of the paper's scenario, for tests and benchmarks: four
//! vehicles, one in each lane of two orthogonal two-lane roads (lane width 3.5 m), a circular
//! GPS constellation from broadcast ephemerides with e = 0 (6 satellites in view), common biases
//! as random walks, white pseudo-range noise and optional multipath (a +4 m bias on each
//! pseudo-range with probability 0.25, independently each epoch) — the paper's two noise models.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::straight_lane;
use crate::estimate::input::{elevation_rad, GroupEpoch, Measurement, VehicleEpoch};
use crate::estimate::{self, EstimateError, EstimatorConfig, VehicleEstimate};
use crate::frames::{GpsTime, NetLocation, NetProjection, DEFAULT_ORIGIN};
use crate::gnss::observation;
use crate::gnss::orbit::{sat_state, select_ephemeris};
use crate::gnss::{Ephemeris, SatId};
use crate::map::RoadMap;
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};
use std::collections::BTreeMap;

/// Parameters of the synthetic scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioParams {
    /// Seed of every random draw.
    pub seed: u64,
    /// Epochs (at `dt_s`).
    pub epochs: usize,
    /// Epoch interval (s). Paper 0.1.
    pub dt_s: f64,
    /// Satellites in view. Paper 6.
    pub satellites: usize,
    /// Pseudo-range white-noise standard deviation (m). Paper 1.
    pub sigma_z_m: f64,
    /// Standard deviation of the initial common bias per satellite (m).
    pub common_sigma_m: f64,
    /// Common-bias random walk sigma_c (m/s). Paper sqrt(0.01).
    pub sigma_c_mps: f64,
    /// Multipath probability per pseudo-range and epoch (0 = noise model 1; paper 0.25).
    pub multipath_prob: f64,
    /// Multipath bias (m). Paper 4.
    pub multipath_m: f64,
    /// Vehicle speed (m/s). Paper 2.
    pub speed_mps: f64,
    /// Whether the eastbound vehicle (at 8 m/s, 60 m before the junction) brakes to a stop and drives off again (as SUMO traffic
    /// yielding at a junction does) instead of keeping its speed.
    pub braking: bool,
}

impl Default for ScenarioParams {
    fn default() -> Self {
        ScenarioParams {
            seed: 1,
            epochs: 400,
            dt_s: 0.1,
            satellites: 6,
            sigma_z_m: 1.0,
            common_sigma_m: 3.0,
            sigma_c_mps: 0.1,
            multipath_prob: 0.0,
            multipath_m: 4.0,
            speed_mps: 2.0,
            braking: false,
        }
    }
}

/// The scenario: map, projection, epochs and their truth.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The road map (4 lanes).
    pub map: RoadMap,
    /// The net projection (tangent plane at [`DEFAULT_ORIGIN`]).
    pub location: NetLocation,
    /// Ground height (m).
    pub ground_height_m: f64,
    /// The epochs.
    pub epochs: Vec<GroupEpoch>,
    /// True horizontal position of every vehicle per epoch (same order as `epochs`).
    pub truth_xy: Vec<BTreeMap<String, [f64; 2]>>,
    /// True common bias per satellite at the first epoch.
    pub initial_common_bias: BTreeMap<SatId, f64>,
}

/// The crossing roads: eastbound y = -1.75, westbound y = +1.75, northbound x = +1.75,
/// southbound x = -1.75, 1 km long, crossing at the origin (right-hand traffic).
pub fn cross_map() -> RoadMap {
    RoadMap {
        location: NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        },
        lanes: vec![
            straight_lane("eb_0", [-500.0, -1.75], [500.0, -1.75], 3.5),
            straight_lane("wb_0", [500.0, 1.75], [-500.0, 1.75], 3.5),
            straight_lane("nb_0", [1.75, -500.0], [1.75, 500.0], 3.5),
            straight_lane("sb_0", [-1.75, 500.0], [-1.75, -500.0], 3.5),
        ],
        edge_count: 4,
        junction_count: 1,
        ..Default::default()
    }
}

/// Builds the scenario.
pub fn generate(p: &ScenarioParams) -> Scenario {
    let map = cross_map();
    let proj = NetProjection::from_location(&map.location, None).expect("tangent plane");
    let h = DEFAULT_ORIGIN.height_m;
    let week = 2300;
    let t0 = GpsTime::new(week, 30_000.0);
    let nav = super::constellation(t0);
    let ephs: Vec<&Ephemeris> = (1..=32)
        .filter_map(|prn| select_ephemeris(&nav.ephemerides, crate::gnss::SatId::gps(prn), &t0))
        .collect();
    // The satellites highest in the sky at the start (above 15 degrees).
    let here = proj.net_to_ecef([0.0, 0.0, h]);
    let frame = proj.local_frame_at([0.0, 0.0, h]);
    let mut els: Vec<(f64, &Ephemeris)> = ephs
        .into_iter()
        .map(|e| {
            let s = sat_state(e, &t0).pos_m;
            let enu = frame.ecef_to_enu(&s);
            ((enu.z / enu.norm()).asin(), e)
        })
        .filter(|(el, _)| *el > 15f64.to_radians())
        .collect();
    els.sort_by(|a, b| b.0.total_cmp(&a.0));
    let chosen: Vec<&Ephemeris> = els.iter().take(p.satellites).map(|(_, e)| *e).collect();
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(p.seed);
    let mut n = || -> f64 { StandardNormal.sample(&mut rng) };
    let mut common: BTreeMap<SatId, f64> = chosen
        .iter()
        .map(|e| (e.sat, p.common_sigma_m * n()))
        .collect();
    let initial_common_bias = common.clone();
    // Vehicles: (id, start, unit direction).
    let vehicles: [(&str, [f64; 2], [f64; 2]); 4] = [
        ("v0_east", [-40.0, -1.75], [1.0, 0.0]),
        ("v1_west", [35.0, 1.75], [-1.0, 0.0]),
        ("v2_north", [1.75, -30.0], [0.0, 1.0]),
        ("v3_south", [-1.75, 45.0], [0.0, -1.0]),
    ];
    let mut clocks: Vec<(f64, f64)> = (0..4).map(|_| (100.0 * n(), 1.0 + 0.2 * n())).collect();
    let mut along = [0.0f64; 4];
    let mut speed = [p.speed_mps; 4];
    if p.braking {
        speed[0] = 8.0;
        along[0] = -20.0;
    }
    let mut epochs = Vec::with_capacity(p.epochs);
    let mut truth_xy = Vec::with_capacity(p.epochs);
    let mut u = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(p.seed ^ 0xA5A5);
    for k in 0..p.epochs {
        let t = t0.add_s(k as f64 * p.dt_s);
        let ts = k as f64 * p.dt_s;
        if k > 0 {
            for c in common.values_mut() {
                *c += p.sigma_c_mps * p.dt_s * n();
            }
            for (i, c) in clocks.iter_mut().enumerate() {
                c.0 += c.1 * p.dt_s + 0.05 * n();
                let _ = i;
            }
            for i in 0..4 {
                if p.braking && i == 0 {
                    // 8 m/s, brake at 3 m/s^2 from t = 5 s, stand 5 s, accelerate at 2 m/s^2.
                    let a = if ts < 5.0 {
                        0.0
                    } else if speed[0] > 0.0 && ts < 9.0 {
                        -3.0
                    } else if ts < 13.0 {
                        0.0
                    } else if speed[0] < 8.0 {
                        2.0
                    } else {
                        0.0
                    };
                    speed[0] = (speed[0] + a * p.dt_s).clamp(0.0, 8.0);
                }
                along[i] += speed[i] * p.dt_s;
            }
        }
        let mut truth = BTreeMap::new();
        let mut ves = Vec::new();
        for (i, (id, start, dir)) in vehicles.iter().enumerate() {
            let xy = [start[0] + dir[0] * along[i], start[1] + dir[1] * along[i]];
            truth.insert(id.to_string(), xy);
            let pos = proj.net_to_ecef([xy[0], xy[1], h]);
            let mut meas = Vec::new();
            for e in &chosen {
                let s = sat_state(e, &t);
                // The state at the epoch stands for the state at transmission: the
                // estimators' range model (Sagnac included) is what the data follow.
                let range = observation::range_m(&s.pos_m, &pos);
                let mp = if p.multipath_prob > 0.0 && u.random::<f64>() < p.multipath_prob {
                    p.multipath_m
                } else {
                    0.0
                };
                let el = elevation_rad(&here, &s.pos_m);
                let pr = range + clocks[i].0 + common[&e.sat] + p.sigma_z_m * n() + mp
                    - crate::gnss::C_MPS * s.clock_s;
                meas.push(Measurement {
                    sat: e.sat,
                    pseudorange_m: pr,
                    sat_pos_ecef_m: s.pos_m,
                    sat_clock_s: s.clock_s,
                    iono_m: 0.0,
                    tropo_m: 0.0,
                    elevation_rad: el,
                    sat_vel_ecef_mps: s.vel_mps,
                    range_rate_mps: None,
                    snr_dbhz: None,
                });
            }
            ves.push(VehicleEpoch {
                id: id.to_string(),
                meas,
            });
        }
        epochs.push(GroupEpoch {
            time: t,
            vehicles: ves,
        });
        truth_xy.push(truth);
    }
    Scenario {
        map,
        location: NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        },
        ground_height_m: h,
        epochs,
        truth_xy,
        initial_common_bias,
    }
}

/// Accuracy and consistency of estimates against the scenario's truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// Horizontal RMS error (m).
    pub rms_m: f64,
    /// Share of estimates whose truth lies inside the reported 95 % ellipse.
    pub within95: f64,
    /// Estimates scored.
    pub count: usize,
}

/// chi-square(2) 95 % quantile: -2 ln(0.05).
pub const CHI2_2_95: f64 = 5.991_464_547_107_979;

/// Scores estimates from epoch `skip` on.
pub fn evaluate(s: &Scenario, est: &[VehicleEstimate], skip: usize) -> Metrics {
    let t0 = s.epochs[0].time;
    let dt = if s.epochs.len() > 1 {
        s.epochs[1].time.diff_s(&t0)
    } else {
        1.0
    };
    let (mut se, mut inside, mut n) = (0.0, 0usize, 0usize);
    for e in est {
        let k = (e.time.diff_s(&t0) / dt).round() as usize;
        if k < skip || k >= s.truth_xy.len() {
            continue;
        }
        let Some(t) = s.truth_xy[k].get(&e.vehicle) else {
            continue;
        };
        let d = [e.pos_m[0] - t[0], e.pos_m[1] - t[1]];
        se += d[0] * d[0] + d[1] * d[1];
        let c = nalgebra::Matrix2::new(
            e.cov_xy_m2[0],
            e.cov_xy_m2[1],
            e.cov_xy_m2[2],
            e.cov_xy_m2[3],
        );
        let v = nalgebra::Vector2::new(d[0], d[1]);
        if let Some(ci) = c.try_inverse() {
            if (v.transpose() * ci * v)[0] <= CHI2_2_95 {
                inside += 1;
            }
        }
        n += 1;
    }
    Metrics {
        rms_m: (se / n.max(1) as f64).sqrt(),
        within95: inside as f64 / n.max(1) as f64,
        count: n,
    }
}

/// The estimator `method` for the scenario with `config`.
fn build_for(
    s: &Scenario,
    method: &str,
    config: &EstimatorConfig,
) -> Result<Box<dyn estimate::Estimator>, EstimateError> {
    let proj = NetProjection::from_location(&s.location, None).expect("tangent plane");
    let ctx = estimate::Context::new(proj, &s.map, s.ground_height_m);
    let mut cfg = config.clone();
    cfg.map.ground_height_m = s.ground_height_m.into();
    estimate::build(
        method.parse()?,
        ctx,
        &cfg.validate()?,
        Some(s.initial_common_bias.clone()),
    )
}

/// Runs one method over the scenario with `config` and returns its vehicle estimates.
pub fn run_method(
    s: &Scenario,
    method: &str,
    config: &EstimatorConfig,
) -> Result<Vec<VehicleEstimate>, EstimateError> {
    let mut est = build_for(s, method, config)?;
    let mut out: Vec<VehicleEstimate> = Vec::new();
    for e in &s.epochs {
        est.step(e, &mut out)?;
    }
    Ok(out)
}

/// [`run_method`] with the estimator's diagnostics asked for: the estimates and one
/// [`estimate::EpochDiagnostics`] per estimate, in the order pushed.
pub fn run_method_with_diagnostics(
    s: &Scenario,
    method: &str,
    config: &EstimatorConfig,
) -> Result<(Vec<VehicleEstimate>, Vec<estimate::EpochDiagnostics>), EstimateError> {
    let mut est = build_for(s, method, config)?;
    let mut out = crate::output::Collector::with_diagnostics();
    for e in &s.epochs {
        est.step(e, &mut out)?;
    }
    Ok((out.estimates, out.diagnostics))
}
