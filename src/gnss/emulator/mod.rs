//! The GNSS emulator: turns SUMO trajectories into the GPS L1 C/A (and, with
//! [`EmulatorConfig::galileo`], Galileo E1) pseudo-range logs a group of low-cost receivers
//! would have recorded, with the ground truth the estimators never read.
//!
//! # The pseudo-range
//! For a receiver whose clock reads the epoch tag `T` (GPS time of the nominal epoch) while its
//! clock is `b` metres ahead, the signal arrives at true time `t_r = T - b / c`. The emulator
//! solves the light travel time `tau` exactly: it iterates `tau = |R3(omega_e tau) s(t_r - tau) -
//! r| / c`, where `s` is the broadcast-ephemeris satellite position in the ECEF frame of the
//! transmission time and `R3(omega_e tau)` rotates it into the ECEF frame of reception (Earth
//! rotation during the flight). Then
//!
//! ```text
//! P = rho + b - c dt_sat + I_true + T_true + E_sat + m + v
//! ```
//!
//! with `dt_sat` the broadcast satellite clock (polynomial + relativistic term - TGD, as the
//! estimators apply it), `I_true = (1 + s) K + F(el) r_iono` (K the Klobuchar delay of the NAV
//! header's alpha/beta), `T_true = T_saas + r_tropo / sin(el)`, `E_sat` the satellite clock and
//! orbit residual, `m` multipath and `v` white noise. The atmospheric delay is left out of
//! the light-time iteration (its effect on the satellite position is below 1 mm).
//! Pseudo-ranges are rounded to 1 mm, as RINEX stores them, so the in-memory log equals what a
//! reader parses back.
//!
//! With the urban model ([`UrbanConfig`]) each receiver tests every satellite's direct path
//! against the buildings ([`crate::map::buildings`]): a blocked satellite is lost, or received
//! through a facade reflection with `P` longer by the reflection's extra path (NLOS) and its
//! C/N0 lower.
//!
//! # What the estimators estimate
//! An estimator that applies the broadcast satellite clock, Klobuchar and Saastamoinen sees,
//! per satellite, `P - rho - b + c dt_sat - K - T_saas = C + m + v`, where the common error
//! ```text
//! C = E_sat + s K + F(el) r_iono + r_tropo / sin(el)
//! ```
//! is the same for all receivers of a compact group up to its (millimetre-level) dependence on
//! the receiver's position through K and el. [`crate::gnss::truth::TruthCommonBias::common_m`]
//! is `C` evaluated at the group's centre (the mean antenna position of the vehicles present
//! at that epoch).
//!
//! # Determinism
//! Every random number comes from a stream derived from `(seed, purpose, index)`
//! ([`models::stream_rng`]): one per satellite process and one per vehicle (by its index in
//! the trace); the urban model's C/N0 noise (one per vehicle) and block-model heights have
//! their own, so the draws of the other processes do not change with them. Vehicles are emulated in parallel with rayon; the result does not depend on
//! the number of threads.
pub mod config;
pub mod constellation;
pub mod models;
pub mod run_dir;

pub use config::{
    cn0_mean_dbhz, AntennaConfig, ClockConfig, CommonResidual, EmulatorConfig, ExtraObservables,
    IonosphereConfig, MultipathConfig, NoiseConfig, TroposphereConfig, UrbanConfig, WanderConfig,
    PRESET_NAMES,
};

use super::atmosphere::{klobuchar_delay_m, saastamoinen_delay_m};
pub use super::observation::{light_time_geometry, light_time_geometry_from};
use super::orbit::select_ephemeris;
use super::spp::{solve_epoch, SppConfig};
use super::truth::{Truth, TruthCommonBias, TruthMultipath, TruthSample};
use super::{Ephemeris, NavData, ObsEpoch, ObsHeader, ObsLog, SatId, SatObs, System, C_MPS, L1_HZ};
use crate::frames::{ecef_to_geodetic, GpsTime, LocalFrame, NetProjection};
use crate::map::buildings::{Building, BuildingIndex, LineOfSight};
use crate::map::{LaneIndex, RoadMap};
use crate::trajectory::{Trajectories, VehicleTrack, NO_LANE};
use models::{std_normal, stream_rng, GaussMarkov, ReceiverClock, SecondOrderGaussMarkov, Stream};
use nalgebra::Vector3;
use rand::RngExt;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Highest satellite number the emulator handles in each system (GPS uses 1..=32, Galileo
/// 1..=36).
const MAX_PRN: u8 = 63;

/// Most satellites the emulator tracks at once (bits of the per-epoch selection set).
const MAX_SLOTS: usize = 128;

/// The index of a satellite's random streams ([`models::stream_rng`]): the GPS PRN, 100 +
/// the number for Galileo (so a GPS satellite draws the same numbers in a mixed run).
fn sat_stream(sat: SatId) -> u64 {
    match sat.system {
        System::Gps => sat.prn as u64,
        System::Galileo => 100 + sat.prn as u64,
    }
}

/// The result of an emulation.
#[derive(Debug, Clone, PartialEq)]
pub struct EmulatedRun {
    /// One observation log per vehicle that has at least one epoch with satellites, in the
    /// trace's vehicle order: (SUMO vehicle id, log).
    pub logs: Vec<(String, ObsLog)>,
    /// Ground truth.
    pub truth: Truth,
    /// The navigation data the logs were made with (what the NAV file must contain).
    pub nav: NavData,
}

/// What `coopnav emulate` writes as `manifest.json`: enough to reproduce the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Scenario name (the FCD file's stem unless given).
    pub scenario: String,
    /// The network file, relative to the manifest's folder (absolute when they share no
    /// directory): see `pipeline::emulate_run`.
    pub net_path: String,
    /// The FCD trace, relative to the manifest's folder likewise.
    pub fcd_path: String,
    /// The NAV file given instead of the synthetic constellation, if any.
    pub nav_path: Option<String>,
    /// The polygon file the urban model's buildings came from, relative likewise; absent
    /// when the city-block model made them (or without the urban model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buildings_path: Option<String>,
    /// The preset the configuration started from.
    pub preset: String,
    /// The configuration file merged over the preset, if any.
    pub config_path: Option<String>,
    /// The seed.
    pub seed: u64,
    /// The complete configuration used.
    pub config: EmulatorConfig,
    /// coopnav's version.
    pub coopnav_version: String,
    /// Number of vehicles with a log.
    pub vehicles: usize,
    /// Number of vehicle-epochs emulated.
    pub vehicle_epochs: usize,
    /// The observation file of each vehicle, relative to the run directory.
    #[serde(default)]
    pub obs_files: std::collections::BTreeMap<String, String>,
}

/// Errors of [`emulate`].
#[derive(Debug, thiserror::Error)]
pub enum EmulateError {
    /// A configuration value is unusable.
    #[error("invalid emulator configuration: {0}")]
    Config(String),
    /// The trace has no sample at all.
    #[error("the trace has no vehicle samples")]
    EmptyTrace,
    /// A sample holds a non-finite number.
    #[error("vehicle {vehicle:?} at SUMO time {time_s} s: {what} is not a finite number")]
    BadSample {
        /// Vehicle id.
        vehicle: String,
        /// SUMO time of the sample (s).
        time_s: f64,
        /// Which value.
        what: &'static str,
    },
    /// The navigation data do not cover the scenario.
    #[error(
        "navigation data not valid at {which} of the scenario (GPS week {week}, {tow_s:.1} s): \
         {healthy} healthy satellites with a valid ephemeris, at least 4 needed; the \
         ephemerides cover {coverage}. Choose a start time (config `start`) inside that span \
         or another NAV file"
    )]
    NavNotValid {
        /// "start" or "end".
        which: &'static str,
        /// GPS week.
        week: i32,
        /// Seconds of week.
        tow_s: f64,
        /// Satellites usable.
        healthy: usize,
        /// The span the file's toe values cover, as text.
        coverage: String,
    },
}

/// Klobuchar obliquity factor F = 1 + 16 (0.53 - E)^3, E the elevation in semicircles.
pub fn klobuchar_obliquity(el_rad: f64) -> f64 {
    1.0 + 16.0 * (0.53 - el_rad / std::f64::consts::PI).powi(3)
}

/// Elevation and azimuth (rad) of `sat` from a receiver with local frame `frame` at `rx`.
fn el_az(frame: &LocalFrame, rx: &Vector3<f64>, sat: &Vector3<f64>) -> (f64, f64) {
    let d = frame.rotate_to_enu(&(sat - rx));
    let el = (d.z / d.norm()).asin();
    let az = d.x.atan2(d.y);
    (el, az)
}

/// The synthetic constellation ([`constellation::synthetic_nav`]) covering the whole trace as
/// `cfg` maps it to GPS time, with `cfg`'s Klobuchar coefficients.
pub fn synthetic_nav_for(traj: &Trajectories, cfg: &EmulatorConfig) -> NavData {
    let (t0, t1) = trace_span_s(traj).unwrap_or((0.0, 0.0));
    let (start, end) = (cfg.start.add_s(t0), cfg.start.add_s(t1));
    let mut nav =
        constellation::synthetic_nav(&start, &end, cfg.ionosphere.alpha, cfg.ionosphere.beta);
    if cfg.galileo {
        nav.ephemerides
            .extend(constellation::synthetic_galileo(&start, &end));
        nav.iono_gal = Some(constellation::GALILEO_NEQUICK_AI);
    }
    nav
}

fn trace_span_s(traj: &Trajectories) -> Option<(f64, f64)> {
    let mut span: Option<(f64, f64)> = None;
    for v in &traj.vehicles {
        if let (Some(a), Some(b)) = (v.samples.first(), v.samples.last()) {
            span = Some(match span {
                None => (a.time_s, b.time_s),
                Some((x, y)) => (x.min(a.time_s), y.max(b.time_s)),
            });
        }
    }
    span
}

/// One epoch of a vehicle before the random parts: antenna on the lane centre.
#[derive(Debug, Clone, Copy)]
struct BaseEpoch {
    k: i64,
    x: f64,
    y: f64,
    h: f64,
    heading_rad: f64,
    speed_mps: f64,
    lane: u32,
}

fn lerp_angle_deg(a: f64, b: f64, t: f64) -> f64 {
    let d = (b - a + 540.0).rem_euclid(360.0) - 180.0;
    a + t * d
}

/// The epochs of one vehicle on the global grid k / rate (SUMO seconds), interpolated.
fn base_track(
    v: &VehicleTrack,
    lane_z: &(dyn Fn(u32, [f64; 2]) -> Option<f64> + Sync),
    cfg: &EmulatorConfig,
) -> Result<Vec<BaseEpoch>, EmulateError> {
    for s in &v.samples {
        let bad = |what| EmulateError::BadSample {
            vehicle: v.id.clone(),
            time_s: s.time_s,
            what,
        };
        if !s.time_s.is_finite() {
            return Err(bad("time"));
        }
        if !s.x_m.is_finite() || !s.y_m.is_finite() {
            return Err(bad("x/y"));
        }
        if !s.z_m.is_finite() {
            return Err(bad("z"));
        }
        if !s.angle_deg.is_finite() {
            return Err(bad("angle"));
        }
        if !s.speed_mps.is_finite() {
            return Err(bad("speed"));
        }
    }
    let mut out = Vec::new();
    let (Some(first), Some(last)) = (v.samples.first(), v.samples.last()) else {
        return Ok(out);
    };
    let rate = cfg.rate_hz;
    let eps = 1e-6;
    let k0 = (first.time_s * rate - eps).ceil() as i64;
    let k1 = (last.time_s * rate + eps).floor() as i64;
    let back = cfg
        .antenna
        .antenna_back_m
        .unwrap_or(cfg.antenna.vehicle_length_m / 2.0);
    let mut i = 0usize;
    for k in k0..=k1 {
        let t = k as f64 / rate;
        while i + 1 < v.samples.len() && v.samples[i + 1].time_s <= t + eps {
            i += 1;
        }
        let a = &v.samples[i];
        let (sx, sy, sz, ang, spd, lane) =
            if (t - a.time_s).abs() <= eps || i + 1 >= v.samples.len() {
                if (t - a.time_s).abs() > eps {
                    continue;
                }
                (
                    a.x_m,
                    a.y_m,
                    a.z_m as f64,
                    a.angle_deg as f64,
                    a.speed_mps as f64,
                    a.lane,
                )
            } else {
                let b = &v.samples[i + 1];
                let gap = b.time_s - a.time_s;
                if gap > cfg.max_interpolation_gap_s || gap <= 0.0 {
                    continue;
                }
                let f = (t - a.time_s) / gap;
                (
                    a.x_m + f * (b.x_m - a.x_m),
                    a.y_m + f * (b.y_m - a.y_m),
                    a.z_m as f64 + f * (b.z_m as f64 - a.z_m as f64),
                    lerp_angle_deg(a.angle_deg as f64, b.angle_deg as f64, f),
                    a.speed_mps as f64 + f * (b.speed_mps as f64 - a.speed_mps as f64),
                    if f < 0.5 { a.lane } else { b.lane },
                )
            };
        let hd = ang.to_radians();
        let (s, c) = hd.sin_cos();
        let (x, y) = (sx - back * s, sy - back * c);
        let z_rel = lane_z(lane, [x, y])
            .or(if v.has_z { Some(sz) } else { None })
            .unwrap_or(0.0);
        out.push(BaseEpoch {
            k,
            x,
            y,
            h: cfg.antenna.ground_height_m + z_rel + cfg.antenna.antenna_height_m,
            heading_rad: hd,
            speed_mps: spd,
            lane,
        });
    }
    Ok(out)
}

/// Everything shared by the vehicles, per global epoch.
struct Common {
    k_min: i64,
    /// Satellites present in the NAV data, sorted (GPS first); their index is their slot.
    sats: Vec<SatId>,
    /// Per epoch: ephemeris index per slot (into nav.ephemerides), usize::MAX if none.
    eph_idx: Vec<Vec<usize>>,
    /// Per epoch: bit set of slots the receivers may track (the N-highest set, or all).
    selected: Vec<u128>,
    /// Per slot and epoch: satellite residual (m).
    sat_res: Vec<Vec<f64>>,
    /// Per PRN slot and epoch: zenith ionosphere residual (m).
    iono_res: Vec<Vec<f64>>,
    /// Per epoch: zenith troposphere residual (m).
    tropo_res: Vec<f64>,
    /// Ionosphere scale error s.
    iono_scale: f64,
}

fn series(n: usize, mut f: impl FnMut(usize) -> f64) -> Vec<f64> {
    (0..n).map(&mut f).collect()
}

fn gm_series(n: usize, sigma: f64, tau: f64, dt: f64, seed: u64, s: Stream, idx: u64) -> Vec<f64> {
    if sigma == 0.0 {
        return vec![0.0; n];
    }
    let mut rng = stream_rng(seed, s, idx);
    let mut g = GaussMarkov::new(sigma, tau, &mut rng);
    series(n, |i| if i == 0 { g.x } else { g.step(dt, &mut rng) })
}

/// Emulates every vehicle of `traj` on the network `map` (projected by `proj`) with the
/// broadcast orbits of `nav` (the synthetic constellation from [`synthetic_nav_for`] or a
/// real NAV file's), the error model `cfg` and the seed `seed`.
///
/// Same inputs and seed give identical results, on any number of threads.
pub fn emulate(
    traj: &Trajectories,
    map: &RoadMap,
    proj: &NetProjection,
    nav: &NavData,
    cfg: &EmulatorConfig,
    seed: u64,
) -> Result<EmulatedRun, EmulateError> {
    emulate_with_progress(traj, map, proj, nav, cfg, seed, None, &|| {})
}

/// [`emulate`] with the buildings `buildings` (a polygon file's) instead of the city-block
/// model when `cfg.urban` is set (refused otherwise), calling `vehicle_done` once per vehicle
/// when it is finished (from worker threads), for a progress bar.
#[allow(clippy::too_many_arguments)]
pub fn emulate_with_progress(
    traj: &Trajectories,
    map: &RoadMap,
    proj: &NetProjection,
    nav: &NavData,
    cfg: &EmulatorConfig,
    seed: u64,
    buildings: Option<&[Building]>,
    vehicle_done: &(dyn Fn() + Sync),
) -> Result<EmulatedRun, EmulateError> {
    cfg.validate().map_err(EmulateError::Config)?;
    let city = match (&cfg.urban, buildings) {
        (None, Some(_)) => {
            return Err(EmulateError::Config(
                "buildings are given but the configuration has no urban model (use the urban \
                 preset or an [urban] table)"
                    .into(),
            ))
        }
        (None, None) => None,
        (Some(u), Some(b)) => Some((BuildingIndex::new(b), u)),
        (Some(u), None) => {
            let b = u
                .blocks
                .generate(map, &mut stream_rng(seed, Stream::Buildings, 0));
            Some((BuildingIndex::new(&b), u))
        }
    };
    let mut nav = nav.clone();
    if nav.iono_alpha.is_none() || nav.iono_beta.is_none() {
        nav.iono_alpha = Some(cfg.ionosphere.alpha.map(constellation::rinex_header_exact));
        nav.iono_beta = Some(cfg.ionosphere.beta.map(constellation::rinex_header_exact));
    }
    let alpha = nav.iono_alpha.expect("set above");
    let beta = nav.iono_beta.expect("set above");

    // Height of the trace's lane (by the trace's lane index) nearest a point.
    let index = LaneIndex::all_lanes(map);
    let by_id: HashMap<&str, usize> = (map.lanes.iter().enumerate())
        .map(|(i, l)| (l.id.as_str(), i))
        .collect();
    let trace_lanes: Vec<Option<usize>> = (traj.lane_ids.iter())
        .map(|id| by_id.get(id.as_str()).copied())
        .collect();
    let lane_z = |lane: u32, p: [f64; 2]| {
        let l = trace_lanes.get(lane as usize).copied().flatten()?;
        index.lane_height_at(l, p)
    };

    let tracks: Vec<Vec<BaseEpoch>> = traj
        .vehicles
        .par_iter()
        .map(|v| base_track(v, &lane_z, cfg))
        .collect::<Result<_, _>>()?;
    let k_min = tracks.iter().filter_map(|t| t.first()).map(|e| e.k).min();
    let k_max = tracks.iter().filter_map(|t| t.last()).map(|e| e.k).max();
    let (Some(k_min), Some(k_max)) = (k_min, k_max) else {
        return Err(EmulateError::EmptyTrace);
    };
    let n_ep = (k_max - k_min + 1) as usize;
    let dt = 1.0 / cfg.rate_hz;
    let epoch_time = |k: i64| cfg.start.add_s(k as f64 / cfg.rate_hz);

    // Group centre per epoch (mean antenna position in net coordinates).
    let mut sum = vec![[0.0f64; 4]; n_ep];
    for t in &tracks {
        for e in t {
            let s = &mut sum[(e.k - k_min) as usize];
            s[0] += e.x;
            s[1] += e.y;
            s[2] += e.h;
            s[3] += 1.0;
        }
    }

    let mut prns: Vec<SatId> = nav
        .ephemerides
        .iter()
        .map(|e| e.sat)
        .filter(|s| (1..=MAX_PRN).contains(&s.prn))
        .filter(|s| cfg.galileo || s.system == System::Gps)
        .collect();
    prns.sort_unstable();
    prns.dedup();
    prns.truncate(MAX_SLOTS);
    let bit = |j: usize| 1u128 << j;

    // Ephemerides per satellite (with their index in `nav.ephemerides`), so that choosing one
    // is a scan of that satellite's records only.
    let per_prn: Vec<(Vec<Ephemeris>, Vec<usize>)> = prns
        .iter()
        .map(|&p| {
            let idx: Vec<usize> = (0..nav.ephemerides.len())
                .filter(|&i| nav.ephemerides[i].sat == p)
                .collect();
            (idx.iter().map(|&i| nav.ephemerides[i]).collect(), idx)
        })
        .collect();
    let eph_at = |j: usize, t: &GpsTime| -> usize {
        let (ephs, idx) = &per_prn[j];
        select_ephemeris(ephs, prns[j], t)
            .and_then(|e| ephs.iter().position(|x| std::ptr::eq(x, e)))
            .map(|pos| idx[pos])
            .unwrap_or(usize::MAX)
    };
    for (which, k) in [("start", k_min), ("end", k_max)] {
        let t = epoch_time(k);
        let healthy = (0..prns.len())
            .filter(|&j| eph_at(j, &t) != usize::MAX)
            .count();
        if healthy < 4 {
            let cov = nav
                .ephemerides
                .iter()
                .map(|e| GpsTime::new(e.week, e.toe_s))
                .fold(None, |acc: Option<(GpsTime, GpsTime)>, t| {
                    Some(match acc {
                        None => (t, t),
                        Some((a, b)) => (
                            if t.diff_s(&a) < 0.0 { t } else { a },
                            if t.diff_s(&b) > 0.0 { t } else { b },
                        ),
                    })
                });
            let coverage = match cov {
                None => "nothing (no GPS ephemeris)".to_string(),
                Some((a, b)) => format!(
                    "toe from week {} {:.0} s to week {} {:.0} s (each valid about 2 h either side)",
                    a.week, a.tow_s, b.week, b.tow_s
                ),
            };
            return Err(EmulateError::NavNotValid {
                which,
                week: t.week,
                tow_s: t.tow_s,
                healthy,
                coverage,
            });
        }
    }

    // Ephemeris choice and satellite selection per epoch, at the group centre.
    let mask = cfg.elevation_mask_deg.to_radians();
    let mut eph_idx = Vec::with_capacity(n_ep);
    let mut selected = Vec::with_capacity(n_ep);
    let mut centre_geom: Vec<Vec<Option<(f64, f64)>>> = Vec::with_capacity(n_ep);
    let mut centre_geo = Vec::with_capacity(n_ep);
    let mut set: Vec<usize> = Vec::new();
    let mut have_set = false;
    for (i, s) in sum.iter().enumerate() {
        let k = k_min + i as i64;
        let t = epoch_time(k);
        let idx: Vec<usize> = (0..prns.len()).map(|j| eph_at(j, &t)).collect();
        let mut geom = vec![None; prns.len()];
        let mut sel = 0u128;
        if s[3] > 0.0 {
            let c = [s[0] / s[3], s[1] / s[3], s[2] / s[3]];
            let rx = proj.net_to_ecef(c);
            let g = ecef_to_geodetic(&rx);
            let frame = LocalFrame::new(g);
            // (elevation, slot): slots are in satellite order, so ties go as by satellite.
            let mut vis: Vec<(f64, usize)> = Vec::new();
            for j in 0..prns.len() {
                if idx[j] == usize::MAX {
                    continue;
                }
                let (st, _, _) = light_time_geometry(&nav.ephemerides[idx[j]], &t, &rx);
                let (el, az) = el_az(&frame, &rx, &st.pos_m);
                geom[j] = Some((el, az));
                if el >= mask {
                    vis.push((el, j));
                }
            }
            vis.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
            match cfg.max_satellites {
                None => sel = vis.iter().fold(0u128, |m, &(_, p)| m | bit(p)),
                Some(n) => {
                    let visible = |p: usize| vis.iter().any(|&(_, q)| q == p);
                    if !have_set {
                        set = vis.iter().take(n).map(|&(_, p)| p).collect();
                        have_set = true;
                    } else {
                        set.retain(|&p| visible(p));
                        for &(_, p) in &vis {
                            if set.len() >= n {
                                break;
                            }
                            if !set.contains(&p) {
                                set.push(p);
                            }
                        }
                    }
                    sel = set.iter().fold(0u128, |m, &p| m | bit(p));
                }
            }
            centre_geo.push(Some(g));
        } else {
            centre_geo.push(None);
        }
        eph_idx.push(idx);
        selected.push(sel);
        centre_geom.push(geom);
    }

    // Common processes.
    let sat_res: Vec<Vec<f64>> = prns
        .iter()
        .map(|&p| match &cfg.satellite_residual {
            CommonResidual::None => vec![0.0; n_ep],
            CommonResidual::GaussMarkov { sigma_m, tau_s } => gm_series(
                n_ep,
                *sigma_m,
                *tau_s,
                dt,
                seed,
                Stream::SatResidual,
                sat_stream(p),
            ),
            CommonResidual::PaperRandomWalk {
                sigma_c2_m2_s2,
                initial_sigma_m,
            } => {
                let mut rng = stream_rng(seed, Stream::SatResidual, sat_stream(p));
                let mut x = initial_sigma_m * std_normal(&mut rng);
                let step = sigma_c2_m2_s2.sqrt() * dt;
                series(n_ep, |i| {
                    if i > 0 {
                        x += step * std_normal(&mut rng);
                    }
                    x
                })
            }
        })
        .collect();
    let io = &cfg.ionosphere;
    let iono_res: Vec<Vec<f64>> = prns
        .iter()
        .map(|&p| {
            gm_series(
                n_ep,
                io.residual_sigma_m,
                io.residual_tau_s,
                dt,
                seed,
                Stream::IonoResidual,
                sat_stream(p),
            )
        })
        .collect();
    let tr = &cfg.troposphere;
    let tropo_res = gm_series(
        n_ep,
        tr.zenith_residual_sigma_m,
        tr.zenith_residual_tau_s,
        dt,
        seed,
        Stream::Tropo,
        0,
    );
    let iono_scale = io.scale_error_sigma * std_normal(&mut stream_rng(seed, Stream::Run, 0));
    let common = Common {
        k_min,
        sats: prns,
        eph_idx,
        selected,
        sat_res,
        iono_res,
        tropo_res,
        iono_scale,
    };

    // The true common error at the centre, per epoch and selected satellite.
    let mut common_bias = Vec::new();
    for i in 0..n_ep {
        let Some(g) = centre_geo[i] else { continue };
        let t = epoch_time(k_min + i as i64);
        for (j, &p) in common.sats.iter().enumerate() {
            if common.selected[i] & (1u128 << j) == 0 {
                continue;
            }
            let Some((el, az)) = centre_geom[i][j] else {
                continue;
            };
            if el < mask {
                continue;
            }
            let c = common_error_m(&common, &alpha, &beta, &g, el, az, &t, i, j);
            common_bias.push(TruthCommonBias {
                time: t,
                sat: p,
                common_m: c,
            });
        }
    }

    let per_vehicle: Vec<VehicleOut> = traj
        .vehicles
        .par_iter()
        .zip(tracks.par_iter())
        .enumerate()
        .map(|(vi, (v, track))| {
            let out = emulate_vehicle(
                vi,
                v,
                track,
                traj,
                proj,
                &nav,
                &alpha,
                &beta,
                cfg,
                seed,
                &common,
                city.as_ref(),
            );
            vehicle_done();
            out
        })
        .collect();

    let mut logs = Vec::new();
    let mut truth = Truth {
        common_bias,
        ..Truth::default()
    };
    for o in per_vehicle {
        if let Some(l) = o.log {
            logs.push(l);
        }
        truth.samples.extend(o.samples);
        truth.multipath.extend(o.multipath);
    }
    Ok(EmulatedRun { logs, truth, nav })
}

/// The common error C (see the module doc) for a receiver at `g` seeing PRN slot `j` at
/// elevation/azimuth `el`, `az`, at epoch index `i`.
#[allow(clippy::too_many_arguments)]
fn common_error_m(
    c: &Common,
    alpha: &[f64; 4],
    beta: &[f64; 4],
    g: &crate::frames::Geodetic,
    el: f64,
    az: f64,
    t: &GpsTime,
    i: usize,
    j: usize,
) -> f64 {
    let k = klobuchar_delay_m(alpha, beta, g.lat_rad, g.lon_rad, az, el, t.tow_s);
    common_error_from_klobuchar(c, k, el, i, j)
}

/// [`common_error_m`] given the broadcast Klobuchar delay `k_m` already computed.
fn common_error_from_klobuchar(c: &Common, k_m: f64, el: f64, i: usize, j: usize) -> f64 {
    c.sat_res[j][i]
        + c.iono_scale * k_m
        + klobuchar_obliquity(el) * c.iono_res[j][i]
        + c.tropo_res[i] / el.sin()
}

struct VehicleOut {
    log: Option<(String, ObsLog)>,
    samples: Vec<TruthSample>,
    multipath: Vec<TruthMultipath>,
}

/// Per-satellite multipath state of one receiver.
enum MpState {
    Fresh,
    Gm { g: GaussMarkov, last_k: i64 },
}

#[allow(clippy::too_many_arguments)]
fn emulate_vehicle(
    vi: usize,
    v: &VehicleTrack,
    track: &[BaseEpoch],
    traj: &Trajectories,
    proj: &NetProjection,
    nav: &NavData,
    alpha: &[f64; 4],
    beta: &[f64; 4],
    cfg: &EmulatorConfig,
    seed: u64,
    common: &Common,
    city: Option<&(BuildingIndex, &UrbanConfig)>,
) -> VehicleOut {
    let mut rng = stream_rng(seed, Stream::Vehicle, vi as u64);
    // C/N0 noise: its own stream, so the pseudo-ranges draw what they drew without it.
    let mut cn0_rng = stream_rng(seed, Stream::Cn0, vi as u64);
    let rate = cfg.rate_hz;
    let dt = 1.0 / rate;
    let ck = &cfg.receiver_clock;
    let b0 = ck.initial_bias_sigma_m * std_normal(&mut rng);
    let d0 = ck.initial_drift_sigma_mps * std_normal(&mut rng);
    let mut clock = ReceiverClock::new(ck.q_bias_m2_s, ck.q_drift_m2_s3, b0, d0);
    let mut wander = (cfg.wander.sigma_m > 0.0)
        .then(|| SecondOrderGaussMarkov::new(cfg.wander.sigma_m, cfg.wander.tau_s, dt, &mut rng));
    let mut mp: Vec<MpState> = (0..common.sats.len()).map(|_| MpState::Fresh).collect();
    let mut last_tau = vec![0.075f64; common.sats.len()];
    let mask = cfg.elevation_mask_deg.to_radians();
    let lambda = C_MPS / L1_HZ;

    let mut samples = Vec::with_capacity(track.len());
    let mut multipath = Vec::new();
    let mut epochs = Vec::with_capacity(track.len());
    let mut prev_k: Option<i64> = None;
    for e in track {
        if let Some(pk) = prev_k {
            let steps = e.k - pk;
            clock.step(steps as f64 * dt, &mut rng);
            if let Some(w) = wander.as_mut() {
                for _ in 0..steps {
                    w.step(&mut rng);
                }
            }
        }
        prev_k = Some(e.k);
        let (lat_off, lat_rate) = wander.map(|w| (w.y, w.rate)).unwrap_or((0.0, 0.0));
        let (sh, chd) = e.heading_rad.sin_cos();
        // Left normal of the heading (E, N) = (sin, cos): (-cos, sin).
        let x = e.x - lat_off * chd;
        let y = e.y + lat_off * sh;
        let vx = e.speed_mps * sh - lat_rate * chd;
        let vy = e.speed_mps * chd + lat_rate * sh;
        let net = [x, y, e.h];
        let rx = proj.net_to_ecef(net);
        let g = ecef_to_geodetic(&rx);
        let frame = LocalFrame::new(g);
        // The antenna's ECEF velocity is the net velocity through the projection's Jacobian
        // (a projected net's axes are turned from east and north by the meridian
        // convergence, a degree or more on a UTM net); the vertical velocity is left out.
        let v_ecef = proj.ecef_jacobian_xy(net) * nalgebra::Vector2::new(vx, vy);
        let i = (e.k - common.k_min) as usize;
        let t = cfg.start.add_s(e.k as f64 / rate);
        let t_r = t.add_s(-clock.bias_m / C_MPS);
        let mut sats = Vec::new();
        for (j, &p) in common.sats.iter().enumerate() {
            if common.selected[i] & (1u128 << j) == 0 {
                continue;
            }
            let ei = common.eph_idx[i][j];
            if ei == usize::MAX {
                continue;
            }
            let (st, rho, tau) =
                light_time_geometry_from(&nav.ephemerides[ei], &t_r, &rx, last_tau[j]);
            last_tau[j] = tau;
            let (el, az) = el_az(&frame, &rx, &st.pos_m);
            if el < mask {
                continue;
            }
            let kl = klobuchar_delay_m(alpha, beta, g.lat_rad, g.lon_rad, az, el, t.tow_s);
            let saas = saastamoinen_delay_m(g.lat_rad, g.height_m, el);
            let common_m = common_error_from_klobuchar(common, kl, el, i, j);
            let m = match &cfg.multipath {
                MultipathConfig::None => 0.0,
                MultipathConfig::Bernoulli {
                    probability,
                    bias_m,
                } => {
                    if rng.random::<f64>() < *probability {
                        *bias_m
                    } else {
                        0.0
                    }
                }
                MultipathConfig::ElevationGaussMarkov {
                    sigma0_m,
                    elevation_scale_deg,
                    tau_s,
                } => {
                    let u = match &mut mp[j] {
                        st @ MpState::Fresh => {
                            let g = GaussMarkov::new(1.0, *tau_s, &mut rng);
                            let u = g.x;
                            *st = MpState::Gm { g, last_k: e.k };
                            u
                        }
                        MpState::Gm { g, last_k } => {
                            let u = g.step((e.k - *last_k) as f64 * dt, &mut rng);
                            *last_k = e.k;
                            u
                        }
                    };
                    sigma0_m * (-el.to_degrees() / elevation_scale_deg).exp() * u
                }
            };
            let sigma = if cfg.noise.elevation_dependent {
                cfg.noise.sigma_z_m / el.sin()
            } else {
                cfg.noise.sigma_z_m
            };
            let noise = sigma * std_normal(&mut rng);
            let pr = rho + clock.bias_m - C_MPS * st.clock_s + kl + saas + common_m + m + noise;
            let doppler_hz = cfg.extra_observables.doppler_sigma_hz.map(|sd| {
                let los = (st.pos_m - rx) / rho;
                let rate_mps = (st.vel_mps - v_ecef).dot(&los);
                let d = -(rate_mps + clock.drift_mps - C_MPS * st.clock_drift) / lambda;
                round_mm(d + sd * std_normal(&mut rng))
            });
            // Every draw above is made whatever the buildings do to this signal.
            let (nlos_delay_m, loss_db) = match city {
                None => (None, 0.0),
                Some((index, u)) => {
                    let antenna = [x, y, u.antenna_height_m];
                    match index.line_of_sight(antenna, el, az, u.max_reflection_m) {
                        LineOfSight::Clear => (None, 0.0),
                        LineOfSight::Blocked => continue,
                        LineOfSight::Reflected { extra_delay_m } => {
                            if cn0_mean_dbhz(el, u.nlos_loss_db) < u.tracking_threshold_dbhz {
                                continue;
                            }
                            (Some(extra_delay_m), u.nlos_loss_db)
                        }
                    }
                }
            };
            let ex = &cfg.extra_observables;
            let snr_dbhz = ex.snr.then(|| {
                let noise = if ex.snr_sigma_dbhz > 0.0 {
                    ex.snr_sigma_dbhz * std_normal(&mut cn0_rng)
                } else {
                    0.0
                };
                round_mm(cn0_mean_dbhz(el, loss_db) + noise)
            });
            if m != 0.0 || nlos_delay_m.is_some() {
                multipath.push(TruthMultipath {
                    time: t,
                    vehicle: v.id.clone(),
                    sat: p,
                    multipath_m: m,
                    nlos_delay_m,
                });
            }
            sats.push(SatObs {
                sat: p,
                pseudorange_m: round_mm(pr + nlos_delay_m.unwrap_or(0.0)),
                doppler_hz,
                snr_dbhz,
            });
        }
        if !sats.is_empty() {
            epochs.push(ObsEpoch {
                time: t,
                flag: 0,
                sats,
            });
        }
        samples.push(TruthSample {
            vehicle: v.id.clone(),
            time: t,
            pos_m: net,
            lat_lon_h: [g.lat_deg(), g.lon_deg(), g.height_m],
            vel_mps: [vx, vy],
            lane: (e.lane != NO_LANE)
                .then(|| traj.lane_ids.get(e.lane as usize).cloned())
                .flatten(),
            clock_bias_m: clock.bias_m,
            clock_drift_mps: clock.drift_mps,
        });
    }
    let approx = own_first_fix(&epochs, nav);
    let has_galileo =
        (epochs.iter()).any(|e| e.sats.iter().any(|s| s.sat.system == System::Galileo));
    let log = (!epochs.is_empty()).then(|| {
        let mut types = vec!["C1C".to_string()];
        if cfg.extra_observables.doppler_sigma_hz.is_some() {
            types.push("D1C".into());
        }
        if cfg.extra_observables.snr {
            types.push("S1C".into());
        }
        (
            v.id.clone(),
            ObsLog {
                header: ObsHeader {
                    version: 3.04,
                    marker_name: v.id.clone(),
                    marker_type: "GROUND_CRAFT".into(),
                    approx_position_m: approx,
                    interval_s: Some(dt),
                    galileo_obs_types: if has_galileo {
                        types.clone()
                    } else {
                        Vec::new()
                    },
                    gps_obs_types: types,
                },
                epochs,
                zero_pseudoranges: 0,
            },
        )
    });
    VehicleOut {
        log,
        samples,
        multipath,
    }
}

/// What a receiver writes into its RINEX header's APPROX POSITION XYZ: its own first
/// single-point fix ([`solve_epoch`] with the default settings, on the observations as
/// written), to the millimetre; `None` (written as zeros) when no epoch gives one. Never the
/// true position, which a receiver cannot know.
fn own_first_fix(epochs: &[ObsEpoch], nav: &NavData) -> Option<[f64; 3]> {
    let cfg = SppConfig::default();
    epochs.iter().find_map(|e| {
        let p = solve_epoch(e, nav, &cfg, None).ok()?.pos_ecef_m;
        Some([round_mm(p.x), round_mm(p.y), round_mm(p.z)])
    })
}

fn round_mm(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

#[cfg(test)]
pub(crate) mod tests;
