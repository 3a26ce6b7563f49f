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
use super::truth::{Truth, TruthCommonBias, TruthMultipath, TruthReceiver, TruthSample};
use super::{Ephemeris, NavData, ObsEpoch, ObsHeader, ObsLog, SatId, SatObs, System, C_MPS, L1_HZ};
use crate::frames::{ecef_to_geodetic, GpsTime, LocalFrame, NetProjection};
use crate::map::buildings::{Building, BuildingIndex, LineOfSight};
use crate::map::{LaneIndex, RoadMap};
use crate::trajectory::{FcdSample, Trajectories, NO_LANE};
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
    /// The trace could not be read.
    #[error("{0}")]
    Trace(String),
    /// The results could not be written.
    #[error(transparent)]
    Output(#[from] run_dir::RunDirError),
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
    synthetic_nav_for_span(trace_span_s(traj), cfg)
}

/// [`synthetic_nav_for`] of a trace whose samples span `span` (first and last SUMO time, s;
/// `None` for a trace without samples).
pub fn synthetic_nav_for_span(span: Option<(f64, f64)>, cfg: &EmulatorConfig) -> NavData {
    let (t0, t1) = span.unwrap_or((0.0, 0.0));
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
            span = Some(widen_span(span, a.time_s, b.time_s));
        }
    }
    span
}

/// `span` widened to hold `[a, b]`.
pub fn widen_span(span: Option<(f64, f64)>, a: f64, b: f64) -> (f64, f64) {
    match span {
        None => (a, b),
        Some((x, y)) => (x.min(a), y.max(b)),
    }
}

/// Refuses a sample of vehicle `vehicle` that holds a non-finite number.
pub fn check_sample(vehicle: &str, s: &FcdSample) -> Result<(), EmulateError> {
    let bad = |what| EmulateError::BadSample {
        vehicle: vehicle.to_string(),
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
    Ok(())
}

/// Refuses an unusable configuration, then a trace with a non-finite value
/// ([`check_sample`]): what [`emulate`] checks before it starts.
pub fn check_trace(traj: &Trajectories, cfg: &EmulatorConfig) -> Result<(), EmulateError> {
    cfg.validate().map_err(EmulateError::Config)?;
    for v in &traj.vehicles {
        for s in &v.samples {
            check_sample(&v.id, s)?;
        }
    }
    Ok(())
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

/// Tolerance (s, and in epochs) of the epoch grid against the samples' times.
const GRID_EPS: f64 = 1e-6;

/// The epochs `k0..=k1` of the grid k / rate (SUMO seconds) that a vehicle whose samples run
/// from `first_s` to `last_s` may have.
fn epoch_range(first_s: f64, last_s: f64, rate_hz: f64) -> (i64, i64) {
    (
        (first_s * rate_hz - GRID_EPS).ceil() as i64,
        (last_s * rate_hz + GRID_EPS).floor() as i64,
    )
}

/// A vehicle of a trace as the emulator knows it before reading its samples: what a first
/// pass over the trace gives.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceVehicle {
    /// SUMO vehicle id.
    pub id: String,
    /// SUMO time of its first and last sample (s); `None` for a vehicle without samples.
    pub span_s: Option<(f64, f64)>,
    /// Whether its samples carry z ([`crate::trajectory::VehicleTrack::has_z`]).
    pub has_z: bool,
}

impl TraceVehicle {
    /// The vehicles of `traj`, in its order.
    pub fn of(traj: &Trajectories) -> Vec<TraceVehicle> {
        (traj.vehicles.iter())
            .map(|v| TraceVehicle {
                id: v.id.clone(),
                span_s: v
                    .samples
                    .first()
                    .zip(v.samples.last())
                    .map(|(a, b)| (a.time_s, b.time_s)),
                has_z: v.has_z,
            })
            .collect()
    }
}

/// A trace read in time order, one timestep at a time: what the emulator reads while it
/// emulates. Vehicles are numbered by their index in the [`TraceVehicle`] list the emulator
/// is given; each vehicle's samples come in increasing time, and a timestep's time is later
/// than the one before.
pub trait SampleSource {
    /// Reads the next timestep into `out` (cleared first) as (vehicle index, sample) pairs
    /// and returns its time (s); `None` at the end of the trace.
    fn next_timestep(
        &mut self,
        out: &mut Vec<(usize, FcdSample)>,
    ) -> Result<Option<f64>, EmulateError>;
    /// The lane ids that [`FcdSample::lane`] indexes (those read so far at least).
    fn lane_ids(&self) -> &[String];
}

/// [`Trajectories`] as a [`SampleSource`]: every vehicle's samples merged in time order.
pub struct TrajectorySource<'a> {
    traj: &'a Trajectories,
    next: Vec<usize>,
    heap: std::collections::BinaryHeap<std::cmp::Reverse<(TimeKey, usize)>>,
}

/// A sample time ordered by `total_cmp` (for the merge heap).
#[derive(Debug, Clone, Copy, PartialEq)]
struct TimeKey(f64);
impl Eq for TimeKey {}
impl PartialOrd for TimeKey {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for TimeKey {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

impl<'a> TrajectorySource<'a> {
    /// Reads `traj` (vehicle indices are its vehicles' order).
    pub fn new(traj: &'a Trajectories) -> Self {
        let heap = (traj.vehicles.iter().enumerate())
            .filter_map(|(i, v)| Some(std::cmp::Reverse((TimeKey(v.samples.first()?.time_s), i))))
            .collect();
        TrajectorySource {
            traj,
            next: vec![0; traj.vehicles.len()],
            heap,
        }
    }
}

impl SampleSource for TrajectorySource<'_> {
    fn next_timestep(
        &mut self,
        out: &mut Vec<(usize, FcdSample)>,
    ) -> Result<Option<f64>, EmulateError> {
        out.clear();
        let Some(&std::cmp::Reverse((t, _))) = self.heap.peek() else {
            return Ok(None);
        };
        while let Some(&std::cmp::Reverse((u, vi))) = self.heap.peek() {
            if u != t {
                break;
            }
            self.heap.pop();
            let samples = &self.traj.vehicles[vi].samples;
            out.push((vi, samples[self.next[vi]]));
            self.next[vi] += 1;
            if let Some(s) = samples.get(self.next[vi]) {
                self.heap.push(std::cmp::Reverse((TimeKey(s.time_s), vi)));
            }
        }
        Ok(Some(t.0))
    }

    fn lane_ids(&self) -> &[String] {
        &self.traj.lane_ids
    }
}

/// Where an emulation's results go as they are made: the run in memory ([`emulate`]) or a run
/// directory written as it goes ([`run_dir::RunDirWriter`]).
pub trait RunSink {
    /// What receives one vehicle's epochs.
    type Vehicle: VehicleSink;
    /// A vehicle (index `index` of the trace) starts.
    fn open_vehicle(&mut self, index: usize, id: &str) -> Result<Self::Vehicle, EmulateError>;
    /// The true common biases of one epoch (in epoch order).
    fn common_bias(&mut self, rows: &[TruthCommonBias]) -> Result<(), EmulateError>;
    /// A vehicle is complete: its observation header (`None` when no epoch had satellites,
    /// and then it has no log). Called in the trace's vehicle order, once per vehicle.
    fn close_vehicle(
        &mut self,
        index: usize,
        vehicle: Self::Vehicle,
        header: Option<ObsHeader>,
    ) -> Result<(), EmulateError>;
}

/// Receives one vehicle's epochs, in time order (from a worker thread).
pub trait VehicleSink: Send {
    /// One epoch: its observations (`None` when no satellite was received), its truth and
    /// the truth of its multipath.
    fn epoch(
        &mut self,
        obs: Option<&ObsEpoch>,
        truth: &TruthSample,
        multipath: &[TruthMultipath],
    ) -> Result<(), EmulateError>;
    /// The receiver's inter-system bias (m), added to its Galileo pseudo-ranges: given once,
    /// before its first epoch, when the run emits Galileo (truth `receivers.csv`).
    fn galileo_isb(&mut self, isb_m: f64) -> Result<(), EmulateError>;
}

/// [`RunSink`] into memory: the [`EmulatedRun`].
#[derive(Default)]
struct MemorySink {
    logs: Vec<(String, ObsLog)>,
    truth: Truth,
}

#[derive(Default)]
struct MemoryVehicle {
    id: String,
    epochs: Vec<ObsEpoch>,
    samples: Vec<TruthSample>,
    multipath: Vec<TruthMultipath>,
    galileo_isb_m: Option<f64>,
}

impl VehicleSink for MemoryVehicle {
    fn epoch(
        &mut self,
        obs: Option<&ObsEpoch>,
        truth: &TruthSample,
        multipath: &[TruthMultipath],
    ) -> Result<(), EmulateError> {
        self.epochs.extend(obs.cloned());
        self.samples.push(truth.clone());
        self.multipath.extend_from_slice(multipath);
        Ok(())
    }
    fn galileo_isb(&mut self, isb_m: f64) -> Result<(), EmulateError> {
        self.galileo_isb_m = Some(isb_m);
        Ok(())
    }
}

impl RunSink for MemorySink {
    type Vehicle = MemoryVehicle;
    fn open_vehicle(&mut self, _index: usize, id: &str) -> Result<MemoryVehicle, EmulateError> {
        Ok(MemoryVehicle {
            id: id.to_string(),
            ..MemoryVehicle::default()
        })
    }
    fn common_bias(&mut self, rows: &[TruthCommonBias]) -> Result<(), EmulateError> {
        self.truth.common_bias.extend_from_slice(rows);
        Ok(())
    }
    fn close_vehicle(
        &mut self,
        _index: usize,
        v: MemoryVehicle,
        header: Option<ObsHeader>,
    ) -> Result<(), EmulateError> {
        if let Some(isb_m) = v.galileo_isb_m {
            self.truth.receivers.push(TruthReceiver {
                vehicle: v.id.clone(),
                galileo_isb_m: isb_m,
            });
        }
        if let Some(header) = header {
            let log = ObsLog {
                header,
                epochs: v.epochs,
                zero_pseudoranges: 0,
            };
            self.logs.push((v.id, log));
        }
        self.truth.samples.extend(v.samples);
        self.truth.multipath.extend(v.multipath);
        Ok(())
    }
}

/// A vehicle's samples around the epoch being emulated, turned into [`BaseEpoch`]s on the
/// epoch grid k / rate (SUMO seconds): at a sample's time its values, between two samples at
/// most `max_interpolation_gap_s` apart the interpolation, elsewhere nothing.
struct TrackCursor {
    /// `samples[0]` is the latest sample at or before the epoch last resolved (or the first).
    samples: std::collections::VecDeque<FcdSample>,
}

impl TrackCursor {
    /// The base epoch `k`, or `None`. Every sample up to `k / rate + max gap` must have been
    /// pushed (the look-ahead the interpolation needs), and `k` must not decrease between
    /// calls.
    fn resolve(
        &mut self,
        k: i64,
        cfg: &EmulatorConfig,
        back_m: f64,
        has_z: bool,
        lane_z: &dyn Fn(u32, [f64; 2]) -> Option<f64>,
    ) -> Option<BaseEpoch> {
        let eps = GRID_EPS;
        let t = k as f64 / cfg.rate_hz;
        while self.samples.len() > 1 && self.samples[1].time_s <= t + eps {
            self.samples.pop_front();
        }
        let a = self.samples.front()?;
        let (sx, sy, sz, ang, spd, lane) = if (t - a.time_s).abs() <= eps || self.samples.len() < 2
        {
            if (t - a.time_s).abs() > eps {
                return None;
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
            let b = &self.samples[1];
            let gap = b.time_s - a.time_s;
            if gap > cfg.max_interpolation_gap_s || gap <= 0.0 {
                return None;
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
        let (x, y) = (sx - back_m * s, sy - back_m * c);
        let z_rel = lane_z(lane, [x, y])
            .or(if has_z { Some(sz) } else { None })
            .unwrap_or(0.0);
        Some(BaseEpoch {
            k,
            x,
            y,
            h: cfg.antenna.ground_height_m + z_rel + cfg.antenna.antenna_height_m,
            heading_rad: hd,
            speed_mps: spd,
            lane,
        })
    }
}

/// Everything shared by the vehicles at one epoch.
struct EpochCommon {
    /// Per slot: ephemeris index (into nav.ephemerides), usize::MAX if none.
    eph_idx: Vec<usize>,
    /// Bit set of slots the receivers may track (the N-highest set, or all).
    selected: u128,
    /// Per slot: satellite residual (m).
    sat_res: Vec<f64>,
    /// Per slot: zenith ionosphere residual (m).
    iono_res: Vec<f64>,
    /// Zenith troposphere residual (m).
    tropo_res: f64,
    /// Ionosphere scale error s.
    iono_scale: f64,
}

/// One common random process, advanced one epoch at a time.
enum Series {
    Zero,
    GaussMarkov {
        g: GaussMarkov,
        rng: rand::rngs::StdRng,
    },
    Walk {
        x: f64,
        step: f64,
        rng: rand::rngs::StdRng,
    },
}

impl Series {
    fn gauss_markov(sigma: f64, tau: f64, seed: u64, s: Stream, idx: u64) -> Series {
        if sigma == 0.0 {
            return Series::Zero;
        }
        let mut rng = stream_rng(seed, s, idx);
        let g = GaussMarkov::new(sigma, tau, &mut rng);
        Series::GaussMarkov { g, rng }
    }

    /// The value at the first epoch (`first`) or the next one.
    fn value(&mut self, first: bool, dt: f64) -> f64 {
        match self {
            Series::Zero => 0.0,
            Series::GaussMarkov { g, rng } => {
                if first {
                    g.x
                } else {
                    g.step(dt, rng)
                }
            }
            Series::Walk { x, step, rng } => {
                if !first {
                    *x += *step * std_normal(rng);
                }
                *x
            }
        }
    }
}

/// The satellites, ephemerides, models and buildings of one emulation: what does not change
/// from epoch to epoch.
struct Setup<'a> {
    proj: &'a NetProjection,
    cfg: &'a EmulatorConfig,
    seed: u64,
    nav: NavData,
    alpha: [f64; 4],
    beta: [f64; 4],
    index: LaneIndex,
    by_id: HashMap<&'a str, usize>,
    city: Option<(BuildingIndex, &'a UrbanConfig)>,
    /// Satellites present in the NAV data, sorted (GPS first); their index is their slot.
    prns: Vec<SatId>,
    /// Ephemerides per slot (with their index in `nav.ephemerides`), so that choosing one
    /// is a scan of that satellite's records only.
    per_prn: Vec<(Vec<Ephemeris>, Vec<usize>)>,
}

impl<'a> Setup<'a> {
    fn new(
        map: &'a RoadMap,
        proj: &'a NetProjection,
        nav: &NavData,
        cfg: &'a EmulatorConfig,
        seed: u64,
        buildings: Option<&[Building]>,
    ) -> Result<Self, EmulateError> {
        cfg.validate().map_err(EmulateError::Config)?;
        let city = match (&cfg.urban, buildings) {
            (None, Some(_)) => {
                return Err(EmulateError::Config(
                    "buildings are given but the configuration has no urban model (use the \
                     urban preset or an [urban] table)"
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
        let index = LaneIndex::all_lanes(map);
        let by_id: HashMap<&str, usize> = (map.lanes.iter().enumerate())
            .map(|(i, l)| (l.id.as_str(), i))
            .collect();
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
        let per_prn = prns
            .iter()
            .map(|&p| {
                let idx: Vec<usize> = (0..nav.ephemerides.len())
                    .filter(|&i| nav.ephemerides[i].sat == p)
                    .collect();
                (idx.iter().map(|&i| nav.ephemerides[i]).collect(), idx)
            })
            .collect();
        Ok(Setup {
            proj,
            cfg,
            seed,
            nav,
            alpha,
            beta,
            index,
            by_id,
            city,
            prns,
            per_prn,
        })
    }

    fn epoch_time(&self, k: i64) -> GpsTime {
        self.cfg.start.add_s(k as f64 / self.cfg.rate_hz)
    }

    fn eph_at(&self, j: usize, t: &GpsTime) -> usize {
        let (ephs, idx) = &self.per_prn[j];
        select_ephemeris(ephs, self.prns[j], t)
            .and_then(|e| ephs.iter().position(|x| std::ptr::eq(x, e)))
            .map(|pos| idx[pos])
            .unwrap_or(usize::MAX)
    }

    /// Refuses navigation data with fewer than 4 usable satellites at epoch `k` (`which`:
    /// "start" or "end" of the scenario).
    fn check_nav_at(&self, which: &'static str, k: i64) -> Result<(), EmulateError> {
        let t = self.epoch_time(k);
        let healthy = (0..self.prns.len())
            .filter(|&j| self.eph_at(j, &t) != usize::MAX)
            .count();
        if healthy >= 4 {
            return Ok(());
        }
        let cov = self
            .nav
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
        Err(EmulateError::NavNotValid {
            which,
            week: t.week,
            tow_s: t.tow_s,
            healthy,
            coverage,
        })
    }
}

/// The common processes and the satellite selection, advanced epoch by epoch from the
/// scenario's first epoch.
struct CommonProcesses {
    sat_res: Vec<Series>,
    iono_res: Vec<Series>,
    tropo_res: Series,
    iono_scale: f64,
    /// The N-highest selection (`max_satellites`) carried from epoch to epoch.
    set: Vec<usize>,
    have_set: bool,
    first: bool,
}

impl CommonProcesses {
    fn new(s: &Setup) -> Self {
        let (cfg, seed) = (s.cfg, s.seed);
        let dt = 1.0 / cfg.rate_hz;
        let sat_res = (s.prns.iter())
            .map(|&p| match &cfg.satellite_residual {
                CommonResidual::None => Series::Zero,
                CommonResidual::GaussMarkov { sigma_m, tau_s } => {
                    Series::gauss_markov(*sigma_m, *tau_s, seed, Stream::SatResidual, sat_stream(p))
                }
                CommonResidual::PaperRandomWalk {
                    sigma_c2_m2_s2,
                    initial_sigma_m,
                } => {
                    let mut rng = stream_rng(seed, Stream::SatResidual, sat_stream(p));
                    let x = initial_sigma_m * std_normal(&mut rng);
                    Series::Walk {
                        x,
                        step: sigma_c2_m2_s2.sqrt() * dt,
                        rng,
                    }
                }
            })
            .collect();
        let io = &cfg.ionosphere;
        let iono_res = (s.prns.iter())
            .map(|&p| {
                Series::gauss_markov(
                    io.residual_sigma_m,
                    io.residual_tau_s,
                    seed,
                    Stream::IonoResidual,
                    sat_stream(p),
                )
            })
            .collect();
        let tr = &cfg.troposphere;
        let tropo_res = Series::gauss_markov(
            tr.zenith_residual_sigma_m,
            tr.zenith_residual_tau_s,
            seed,
            Stream::Tropo,
            0,
        );
        let iono_scale = io.scale_error_sigma * std_normal(&mut stream_rng(seed, Stream::Run, 0));
        CommonProcesses {
            sat_res,
            iono_res,
            tropo_res,
            iono_scale,
            set: Vec::new(),
            have_set: false,
            first: true,
        }
    }

    /// The next epoch `k` with the vehicles' base epochs `bases` (in vehicle order): the
    /// ephemerides, the selection at the group centre (the mean antenna position) and the
    /// common processes, with the true common error at the centre for each selected
    /// satellite.
    fn epoch(
        &mut self,
        s: &Setup,
        k: i64,
        bases: &[BaseEpoch],
    ) -> (EpochCommon, Vec<TruthCommonBias>) {
        let cfg = s.cfg;
        let dt = 1.0 / cfg.rate_hz;
        let mask = cfg.elevation_mask_deg.to_radians();
        let bit = |j: usize| 1u128 << j;
        let t = s.epoch_time(k);
        let mut sum = [0.0f64; 4];
        for e in bases {
            sum[0] += e.x;
            sum[1] += e.y;
            sum[2] += e.h;
            sum[3] += 1.0;
        }
        let idx: Vec<usize> = (0..s.prns.len()).map(|j| s.eph_at(j, &t)).collect();
        let mut geom = vec![None; s.prns.len()];
        let mut sel = 0u128;
        let mut centre = None;
        if sum[3] > 0.0 {
            let c = [sum[0] / sum[3], sum[1] / sum[3], sum[2] / sum[3]];
            let rx = s.proj.net_to_ecef(c);
            let g = ecef_to_geodetic(&rx);
            let frame = LocalFrame::new(g);
            // (elevation, slot): slots are in satellite order, so ties go as by satellite.
            let mut vis: Vec<(f64, usize)> = Vec::new();
            for j in 0..s.prns.len() {
                if idx[j] == usize::MAX {
                    continue;
                }
                let (st, _, _) = light_time_geometry(&s.nav.ephemerides[idx[j]], &t, &rx);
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
                    if !self.have_set {
                        self.set = vis.iter().take(n).map(|&(_, p)| p).collect();
                        self.have_set = true;
                    } else {
                        self.set.retain(|&p| visible(p));
                        for &(_, p) in &vis {
                            if self.set.len() >= n {
                                break;
                            }
                            if !self.set.contains(&p) {
                                self.set.push(p);
                            }
                        }
                    }
                    sel = self.set.iter().fold(0u128, |m, &p| m | bit(p));
                }
            }
            centre = Some(g);
        }
        let first = std::mem::replace(&mut self.first, false);
        let common = EpochCommon {
            eph_idx: idx,
            selected: sel,
            sat_res: (self.sat_res.iter_mut())
                .map(|x| x.value(first, dt))
                .collect(),
            iono_res: (self.iono_res.iter_mut())
                .map(|x| x.value(first, dt))
                .collect(),
            tropo_res: self.tropo_res.value(first, dt),
            iono_scale: self.iono_scale,
        };
        let mut rows = Vec::new();
        if let Some(g) = centre {
            for (j, &p) in s.prns.iter().enumerate() {
                if common.selected & bit(j) == 0 {
                    continue;
                }
                let Some((el, az)) = geom[j] else {
                    continue;
                };
                if el < mask {
                    continue;
                }
                let c = common_error_m(&common, &s.alpha, &s.beta, &g, el, az, &t, j);
                rows.push(TruthCommonBias {
                    time: t,
                    sat: p,
                    common_m: c,
                });
            }
        }
        (common, rows)
    }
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
/// when it is finished, for a progress bar.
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
    check_trace(traj, cfg)?;
    let mut sink = MemorySink::default();
    let inputs = EmulationInputs {
        map,
        proj,
        nav,
        cfg,
        seed,
        buildings,
    };
    let vehicles = TraceVehicle::of(traj);
    let nav = emulate_into(
        &inputs,
        &vehicles,
        &mut TrajectorySource::new(traj),
        &mut sink,
        vehicle_done,
    )?;
    Ok(EmulatedRun {
        logs: sink.logs,
        truth: sink.truth,
        nav,
    })
}

/// What an emulation is made with besides its trace: see [`emulate`].
#[derive(Clone, Copy)]
pub struct EmulationInputs<'a> {
    /// The network.
    pub map: &'a RoadMap,
    /// Its projection.
    pub proj: &'a NetProjection,
    /// The broadcast orbits.
    pub nav: &'a NavData,
    /// The error model.
    pub cfg: &'a EmulatorConfig,
    /// The seed.
    pub seed: u64,
    /// A polygon file's buildings for the urban model (else the city-block model).
    pub buildings: Option<&'a [Building]>,
}

/// A vehicle on the road during a streamed emulation.
struct Active<V> {
    index: usize,
    has_z: bool,
    k0: i64,
    k1: i64,
    cursor: TrackCursor,
    emu: VehicleEmu,
    sink: V,
    pending: Option<BaseEpoch>,
}

/// Emulates the trace `vehicles` (what a first pass found) read from `source`, epoch by
/// epoch, into `sink`; returns the navigation data the logs were made with (what the NAV
/// file must contain). Memory holds the vehicles on the road and the samples of the
/// interpolation's look-ahead (`max_interpolation_gap_s`), not the run: [`emulate`] is this
/// with the run collected in memory. The results are the same on any number of threads.
pub fn emulate_into<S: RunSink>(
    inputs: &EmulationInputs,
    vehicles: &[TraceVehicle],
    source: &mut dyn SampleSource,
    sink: &mut S,
    vehicle_done: &(dyn Fn() + Sync),
) -> Result<NavData, EmulateError> {
    let s = Setup::new(
        inputs.map,
        inputs.proj,
        inputs.nav,
        inputs.cfg,
        inputs.seed,
        inputs.buildings,
    )?;
    let cfg = inputs.cfg;
    let rate = cfg.rate_hz;
    let back_m = cfg
        .antenna
        .antenna_back_m
        .unwrap_or(cfg.antenna.vehicle_length_m / 2.0);
    let ranges: Vec<Option<(i64, i64)>> = (vehicles.iter())
        .map(|v| v.span_s.map(|(a, b)| epoch_range(a, b, rate)))
        .collect();
    let k_start = ranges.iter().flatten().map(|r| r.0).min();
    let k_end = ranges.iter().flatten().map(|r| r.1).max();

    let mut active: Vec<Active<S::Vehicle>> = Vec::new();
    let mut seen = vec![false; vehicles.len()];
    // Closed vehicles waiting for an earlier one, released to the sink in trace order.
    let mut closed: std::collections::BTreeMap<usize, (S::Vehicle, Option<ObsHeader>)> =
        Default::default();
    let mut next_release = 0usize;
    let mut release = |closed: &mut std::collections::BTreeMap<usize, _>,
                       sink: &mut S|
     -> Result<(), EmulateError> {
        while let Some((v, h)) = closed.remove(&next_release) {
            sink.close_vehicle(next_release, v, h)?;
            vehicle_done();
            next_release += 1;
        }
        Ok(())
    };
    for (i, v) in vehicles.iter().enumerate() {
        if v.span_s.is_none() {
            seen[i] = true;
            closed.insert(i, (sink.open_vehicle(i, &v.id)?, None));
        }
    }
    release(&mut closed, sink)?;

    // Trace lane index -> map lane, filled as the source interns lanes.
    let mut trace_lanes: Vec<Option<usize>> = Vec::new();
    let mut common: Option<CommonProcesses> = None;
    let mut k_max: Option<i64> = None;
    let mut step = Vec::new();
    let mut t_read = f64::NEG_INFINITY;
    let mut eof = false;
    let mut k = k_start.unwrap_or(0);
    let horizon_s = cfg.max_interpolation_gap_s + GRID_EPS;
    loop {
        if !eof {
            match source.next_timestep(&mut step)? {
                None => eof = true,
                Some(t) => {
                    t_read = t;
                    for &(vi, sample) in &step {
                        if !seen[vi] {
                            seen[vi] = true;
                            let (k0, k1) = ranges[vi].expect("a vehicle with samples has a span");
                            let mut a = Active {
                                index: vi,
                                has_z: vehicles[vi].has_z,
                                k0,
                                k1,
                                cursor: TrackCursor {
                                    samples: Default::default(),
                                },
                                emu: VehicleEmu::new(vi, &vehicles[vi].id, &s),
                                sink: sink.open_vehicle(vi, &vehicles[vi].id)?,
                                pending: None,
                            };
                            if cfg.galileo {
                                a.sink.galileo_isb(a.emu.isb_m)?;
                            }
                            let at = active.partition_point(|x| x.index < vi);
                            active.insert(at, a);
                        }
                        let at = active.partition_point(|x| x.index < vi);
                        if let Some(a) = active.get_mut(at).filter(|a| a.index == vi) {
                            a.cursor.samples.push_back(sample);
                        }
                    }
                }
            }
            let lane_ids = source.lane_ids();
            while trace_lanes.len() < lane_ids.len() {
                trace_lanes.push(s.by_id.get(lane_ids[trace_lanes.len()].as_str()).copied());
            }
        }
        let Some(k_last) = k_end else {
            if eof {
                break;
            }
            continue;
        };
        // Every epoch whose interpolation has all the samples it may need.
        while k <= k_last && (eof || t_read > k as f64 / rate + horizon_s) {
            let lane_z = |lane: u32, p: [f64; 2]| {
                let l = trace_lanes.get(lane as usize).copied().flatten()?;
                s.index.lane_height_at(l, p)
            };
            let mut bases = Vec::new();
            for a in active.iter_mut() {
                if a.k0 <= k && k <= a.k1 {
                    a.pending = a.cursor.resolve(k, cfg, back_m, a.has_z, &lane_z);
                    bases.extend(a.pending);
                }
            }
            if !bases.is_empty() && common.is_none() {
                s.check_nav_at("start", k)?;
                common = Some(CommonProcesses::new(&s));
            }
            if let Some(c) = common.as_mut() {
                if !bases.is_empty() {
                    k_max = Some(k);
                }
                let (ec, rows) = c.epoch(&s, k, &bases);
                sink.common_bias(&rows)?;
                let lane_ids = source.lane_ids();
                active
                    .par_iter_mut()
                    .filter(|a| a.pending.is_some())
                    .try_for_each(|a| {
                        let e = a.pending.take().expect("filtered");
                        let (obs, truth, mp) = a.emu.step(&e, &ec, &s, lane_ids);
                        a.sink.epoch(obs.as_ref(), &truth, &mp)
                    })?;
            }
            // Vehicles past their last epoch.
            let mut i = 0;
            while i < active.len() {
                if active[i].k1 <= k {
                    let a = active.remove(i);
                    let header = a.emu.header(&s);
                    closed.insert(a.index, (a.sink, header));
                } else {
                    i += 1;
                }
            }
            release(&mut closed, sink)?;
            k += 1;
        }
        if eof {
            break;
        }
    }
    for a in active.drain(..) {
        let header = a.emu.header(&s);
        closed.insert(a.index, (a.sink, header));
    }
    release(&mut closed, sink)?;
    let Some(k_max) = k_max else {
        return Err(EmulateError::EmptyTrace);
    };
    s.check_nav_at("end", k_max)?;
    Ok(s.nav)
}

/// The common error C (see the module doc) for a receiver at `g` seeing slot `j` at
/// elevation/azimuth `el`, `az`.
#[allow(clippy::too_many_arguments)]
fn common_error_m(
    c: &EpochCommon,
    alpha: &[f64; 4],
    beta: &[f64; 4],
    g: &crate::frames::Geodetic,
    el: f64,
    az: f64,
    t: &GpsTime,
    j: usize,
) -> f64 {
    let k = klobuchar_delay_m(alpha, beta, g.lat_rad, g.lon_rad, az, el, t.tow_s);
    common_error_from_klobuchar(c, k, el, j)
}

/// [`common_error_m`] given the broadcast Klobuchar delay `k_m` already computed.
fn common_error_from_klobuchar(c: &EpochCommon, k_m: f64, el: f64, j: usize) -> f64 {
    c.sat_res[j]
        + c.iono_scale * k_m
        + klobuchar_obliquity(el) * c.iono_res[j]
        + c.tropo_res / el.sin()
}

/// Per-satellite multipath state of one receiver.
enum MpState {
    Fresh,
    Gm { g: GaussMarkov, last_k: i64 },
}

/// One receiver's state from epoch to epoch: its random streams, clock, lateral wander,
/// multipath processes, and what its RINEX header will say.
struct VehicleEmu {
    id: String,
    rng: rand::rngs::StdRng,
    /// C/N0 noise: its own stream, so the pseudo-ranges draw what they drew without it.
    cn0_rng: rand::rngs::StdRng,
    clock: ReceiverClock,
    /// Its inter-system bias (m), added to its Galileo pseudo-ranges.
    isb_m: f64,
    wander: Option<SecondOrderGaussMarkov>,
    mp: Vec<MpState>,
    last_tau: Vec<f64>,
    prev_k: Option<i64>,
    /// Its own first single-point fix ([`own_first_fix`]), once one epoch gave one.
    approx: Option<[f64; 3]>,
    any_epoch: bool,
    has_galileo: bool,
}

impl VehicleEmu {
    fn new(vi: usize, id: &str, s: &Setup) -> Self {
        let cfg = s.cfg;
        let mut rng = stream_rng(s.seed, Stream::Vehicle, vi as u64);
        let cn0_rng = stream_rng(s.seed, Stream::Cn0, vi as u64);
        let dt = 1.0 / cfg.rate_hz;
        let ck = &cfg.receiver_clock;
        let b0 = ck.initial_bias_sigma_m * std_normal(&mut rng);
        let d0 = ck.initial_drift_sigma_mps * std_normal(&mut rng);
        let clock = ReceiverClock::new(ck.q_bias_m2_s, ck.q_drift_m2_s3, b0, d0);
        let wander = (cfg.wander.sigma_m > 0.0).then(|| {
            SecondOrderGaussMarkov::new(cfg.wander.sigma_m, cfg.wander.tau_s, dt, &mut rng)
        });
        // Its own stream, so that every other draw is what it is without it.
        let sigma_isb = ck.isb_sigma_m();
        let isb_m = match cfg.galileo && sigma_isb > 0.0 {
            true => sigma_isb * std_normal(&mut stream_rng(s.seed, Stream::Isb, vi as u64)),
            false => 0.0,
        };
        VehicleEmu {
            id: id.to_string(),
            rng,
            cn0_rng,
            clock,
            isb_m,
            wander,
            mp: (0..s.prns.len()).map(|_| MpState::Fresh).collect(),
            last_tau: vec![0.075f64; s.prns.len()],
            prev_k: None,
            approx: None,
            any_epoch: false,
            has_galileo: false,
        }
    }

    /// Emulates base epoch `e`: the observations (if any satellite is received), the truth
    /// and the truth of the multipath.
    fn step(
        &mut self,
        e: &BaseEpoch,
        common: &EpochCommon,
        s: &Setup,
        lane_ids: &[String],
    ) -> (Option<ObsEpoch>, TruthSample, Vec<TruthMultipath>) {
        let (cfg, proj, nav) = (s.cfg, s.proj, &s.nav);
        let (alpha, beta) = (&s.alpha, &s.beta);
        let rate = cfg.rate_hz;
        let dt = 1.0 / rate;
        let mask = cfg.elevation_mask_deg.to_radians();
        let lambda = C_MPS / L1_HZ;
        let rng = &mut self.rng;
        let clock = &mut self.clock;
        let mut multipath = Vec::new();
        if let Some(pk) = self.prev_k {
            let steps = e.k - pk;
            clock.step(steps as f64 * dt, rng);
            if let Some(w) = self.wander.as_mut() {
                for _ in 0..steps {
                    w.step(rng);
                }
            }
        }
        self.prev_k = Some(e.k);
        let (lat_off, lat_rate) = self.wander.map(|w| (w.y, w.rate)).unwrap_or((0.0, 0.0));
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
        let t = cfg.start.add_s(e.k as f64 / rate);
        let t_r = t.add_s(-clock.bias_m / C_MPS);
        let mut sats = Vec::new();
        for (j, &p) in s.prns.iter().enumerate() {
            if common.selected & (1u128 << j) == 0 {
                continue;
            }
            let ei = common.eph_idx[j];
            if ei == usize::MAX {
                continue;
            }
            let (st, rho, tau) =
                light_time_geometry_from(&nav.ephemerides[ei], &t_r, &rx, self.last_tau[j]);
            self.last_tau[j] = tau;
            let (el, az) = el_az(&frame, &rx, &st.pos_m);
            if el < mask {
                continue;
            }
            let kl = klobuchar_delay_m(alpha, beta, g.lat_rad, g.lon_rad, az, el, t.tow_s);
            let saas = saastamoinen_delay_m(g.lat_rad, g.height_m, el);
            let common_m = common_error_from_klobuchar(common, kl, el, j);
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
                    let u = match &mut self.mp[j] {
                        st @ MpState::Fresh => {
                            let g = GaussMarkov::new(1.0, *tau_s, rng);
                            let u = g.x;
                            *st = MpState::Gm { g, last_k: e.k };
                            u
                        }
                        MpState::Gm { g, last_k } => {
                            let u = g.step((e.k - *last_k) as f64 * dt, rng);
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
            let noise = sigma * std_normal(rng);
            let isb = if p.system == System::Galileo {
                self.isb_m
            } else {
                0.0
            };
            let pr =
                rho + clock.bias_m + isb - C_MPS * st.clock_s + kl + saas + common_m + m + noise;
            let doppler_hz = cfg.extra_observables.doppler_sigma_hz.map(|sd| {
                let los = (st.pos_m - rx) / rho;
                let rate_mps = (st.vel_mps - v_ecef).dot(&los);
                let d = -(rate_mps + clock.drift_mps - C_MPS * st.clock_drift) / lambda;
                round_mm(d + sd * std_normal(rng))
            });
            // Every draw above is made whatever the buildings do to this signal.
            let (nlos_delay_m, loss_db) = match &s.city {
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
                    ex.snr_sigma_dbhz * std_normal(&mut self.cn0_rng)
                } else {
                    0.0
                };
                round_mm(cn0_mean_dbhz(el, loss_db) + noise)
            });
            if m != 0.0 || nlos_delay_m.is_some() {
                multipath.push(TruthMultipath {
                    time: t,
                    vehicle: self.id.clone(),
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
        let obs = (!sats.is_empty()).then_some(ObsEpoch {
            time: t,
            flag: 0,
            sats,
        });
        if let Some(o) = &obs {
            self.any_epoch = true;
            self.has_galileo |= o.sats.iter().any(|s| s.sat.system == System::Galileo);
            if self.approx.is_none() {
                self.approx = own_first_fix(o, nav);
            }
        }
        let truth = TruthSample {
            vehicle: self.id.clone(),
            time: t,
            pos_m: net,
            lat_lon_h: [g.lat_deg(), g.lon_deg(), g.height_m],
            vel_mps: [vx, vy],
            lane: (e.lane != NO_LANE)
                .then(|| lane_ids.get(e.lane as usize).cloned())
                .flatten(),
            clock_bias_m: self.clock.bias_m,
            clock_drift_mps: self.clock.drift_mps,
        };
        (obs, truth, multipath)
    }

    /// The header of the vehicle's observation file, `None` when no epoch had satellites.
    fn header(&self, s: &Setup) -> Option<ObsHeader> {
        if !self.any_epoch {
            return None;
        }
        let cfg = s.cfg;
        let mut types = vec!["C1C".to_string()];
        if cfg.extra_observables.doppler_sigma_hz.is_some() {
            types.push("D1C".into());
        }
        if cfg.extra_observables.snr {
            types.push("S1C".into());
        }
        Some(ObsHeader {
            version: 3.04,
            marker_name: self.id.clone(),
            marker_type: "GROUND_CRAFT".into(),
            approx_position_m: self.approx,
            interval_s: Some(1.0 / cfg.rate_hz),
            galileo_obs_types: if self.has_galileo {
                types.clone()
            } else {
                Vec::new()
            },
            gps_obs_types: types,
        })
    }
}

/// What a receiver writes into its RINEX header's APPROX POSITION XYZ: its own first
/// single-point fix ([`solve_epoch`] with the default settings, on the observations as
/// written), to the millimetre; tried on each epoch until one gives a fix (`None`, written
/// as zeros, when none does). Never the true position, which a receiver cannot know.
fn own_first_fix(e: &ObsEpoch, nav: &NavData) -> Option<[f64; 3]> {
    let cfg = SppConfig::default();
    let p = solve_epoch(e, nav, &cfg, None).ok()?.pos_ecef_m;
    Some([round_mm(p.x), round_mm(p.y), round_mm(p.z)])
}

fn round_mm(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

#[cfg(test)]
pub(crate) mod tests;
