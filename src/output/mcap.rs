//! One MCAP file per vehicle, readable by Foxglove and by any MCAP reader.
//!
//! Topics (JSON encoding, every channel with a JSON schema from [`super::schemas`]):
//!
//! | topic | schema | content |
//! | --- | --- | --- |
//! | `/estimate/fix` | `foxglove.LocationFix` | estimated latitude, longitude, altitude; ENU covariance, type KNOWN |
//! | `/truth/fix` | `foxglove.LocationFix` | ground truth (covariance zero, type UNKNOWN) |
//! | `/estimate/pose` | `foxglove.PoseInFrame` | estimate in frame `map` (net x, y, height), yaw by [`super::PoseYaw`] (velocity, else held, else the lane's) |
//! | `/tf` | `foxglove.FrameTransform` | `map` -> vehicle id, per estimate |
//! | `/map/lanes` | `foxglove.SceneUpdate` | lane centre lines in `map`, once, at the first epoch |
//! | `/estimate/state` | `coopnav.VehicleState` | velocity, clock, lane, covariance, diagnostics |
//! | `/estimate/common_bias` | `coopnav.CommonBias` | per-satellite common-bias estimates with sigma |
//! | `/estimate/error` | `coopnav.EstimateError` | estimate minus truth (east, north, horizontal), only where the run has truth at the epoch |
//! | `/diagnostics/satellites` | `coopnav.SatelliteDiagnostics` | per satellite: azimuth, elevation, C/N0, residual, used share, status (only when diagnostics are written) |
//! | `/diagnostics/dop` | `coopnav.Dop` | GDOP, PDOP, HDOP, VDOP and satellite counts (as above) |
//!
//! Beside each file, [`write_foxglove_layout`] writes a Foxglove layout naming these topics.
//!
//! Log and publish times are nanoseconds of UTC (GPS time minus the leap seconds). The file is
//! written under a temporary name and renamed by [`VehicleMcapWriter::finish`]; zstd runs on one
//! thread so that the bytes do not depend on the machine.
use super::{yaw_quaternion, OutputError, OutputMap, PoseYaw};
use crate::estimate::{CommonBiasEstimate, EpochDiagnostics, SatStatus, VehicleEstimate};
use crate::frames::{GpsTime, NetProjection, GPS_LEAP_SECONDS_2017};
use crate::gnss::truth::TruthSample;
use crate::map::RoadMap;
use crate::util::{AtomicFile, Spool};
use nalgebra::Matrix2;
use serde::Serialize;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The local frame of the map (SUMO net coordinates: x east, y north, z height, metres).
pub const MAP_FRAME: &str = "map";

/// Vertical variance (m^2) written into `/estimate/fix`: coopnav does not estimate height (it
/// comes from the map, the paper's assumption 3), so the fix carries this stated 1 m standard
/// deviation, a plain figure for the map's height accuracy rather than an estimate.
pub const FIX_VERTICAL_VARIANCE_M2: f64 = 1.0;

/// Topic of the estimated fix.
pub const TOPIC_ESTIMATE_FIX: &str = "/estimate/fix";
/// Topic of the true fix.
pub const TOPIC_TRUTH_FIX: &str = "/truth/fix";
/// Topic of the estimated pose in [`MAP_FRAME`].
pub const TOPIC_ESTIMATE_POSE: &str = "/estimate/pose";
/// Topic of the frame transforms.
pub const TOPIC_TF: &str = "/tf";
/// Topic of the lane scene.
pub const TOPIC_MAP_LANES: &str = "/map/lanes";
/// Topic of coopnav's vehicle state.
pub const TOPIC_ESTIMATE_STATE: &str = "/estimate/state";
/// Topic of the common-bias estimates.
pub const TOPIC_COMMON_BIAS: &str = "/estimate/common_bias";
/// Topic of the error of the estimate against the truth (written only where there is truth).
pub const TOPIC_ESTIMATE_ERROR: &str = "/estimate/error";
/// Topic of the per-satellite GNSS diagnostics (only with `--outputs ...,diagnostics`).
pub const TOPIC_DIAGNOSTICS_SATELLITES: &str = "/diagnostics/satellites";
/// Topic of the dilutions of precision and satellite counts (as
/// [`TOPIC_DIAGNOSTICS_SATELLITES`]).
pub const TOPIC_DIAGNOSTICS_DOP: &str = "/diagnostics/dop";

/// Estimate and truth count as the same epoch when their times differ by less than this (s).
const SAME_EPOCH_S: f64 = 1e-6;

#[derive(Clone, Copy)]
enum Ch {
    EstFix,
    TruthFix,
    Pose,
    Tf,
    Lanes,
    State,
    Bias,
    Error,
    DiagSats,
    DiagDop,
}
/// Every channel; the last [`DIAGNOSTICS_CHANNELS`] exist only in files with diagnostics.
const CHANNELS: usize = 10;
/// The diagnostics channels (`/diagnostics/satellites`, `/diagnostics/dop`).
const DIAGNOSTICS_CHANNELS: usize = 2;

pub(crate) struct LaneLine {
    points: Vec<[f64; 2]>,
    z_m: Vec<Option<f64>>,
    internal: bool,
}

impl LaneLine {
    /// The centre lines of `map`'s vehicle lanes.
    pub(crate) fn of_map(map: &RoadMap) -> Vec<LaneLine> {
        map.lanes
            .iter()
            .filter(|l| l.allows_vehicles && l.shape.len() >= 2)
            .map(|l| LaneLine {
                points: l.shape.clone(),
                z_m: l.z_m.clone(),
                internal: l.function == crate::map::EdgeFunction::Internal,
            })
            .collect()
    }
}

/// Writes one vehicle's estimates (and, where known, its truth) to one MCAP file.
///
/// ```no_run
/// # fn demo(map: &coopnav::map::RoadMap, proj: &coopnav::frames::NetProjection,
/// #         est: &[coopnav::estimate::VehicleEstimate]) -> Result<(), coopnav::output::OutputError> {
/// use coopnav::output::{OutputMap, VehicleMcapWriter};
/// let map = OutputMap::new(map); // once per run, shared by every vehicle's writer
/// let mut w = VehicleMcapWriter::create("out/veh0.mcap".as_ref(), "veh0", &map, proj)?;
/// for e in est {
///     w.write_estimate(e)?;
/// }
/// w.finish()?;
/// # Ok(()) }
/// ```
pub struct VehicleMcapWriter {
    path: PathBuf,
    vehicle: String,
    proj: NetProjection,
    map: Arc<OutputMap>,
    lanes_written: bool,
    /// The output, under its temporary name; written at [`finish`](Self::finish).
    file: AtomicFile,
    /// The messages until then ([`SpooledMessage`] records): an open MCAP writer holds its
    /// compressor's state (megabytes), a spool only a write buffer, so a run's memory does not
    /// follow the number of vehicles on the road.
    spool: Spool,
    sequence: [u32; CHANNELS],
    yaw: PoseYaw,
    last_truth: Option<(GpsTime, [f64; 2])>,
    metadata: BTreeMap<String, String>,
    buf: Vec<u8>,
    /// Diagnostics were written: the file gets the diagnostics channels (`/diagnostics/*`);
    /// files without them keep their bytes.
    diagnostics: bool,
    /// The satellites of the diagnostics so far (for the layout's per-satellite series), and
    /// whether one had a C/N0.
    diagnostics_sats: std::collections::BTreeSet<crate::gnss::SatId>,
    diagnostics_cn0: bool,
}

impl VehicleMcapWriter {
    /// Creates `path` (under a temporary name until [`finish`](Self::finish)) for `vehicle`,
    /// with the lanes of `map` (vehicle lanes only) and the projection used for latitude and
    /// longitude.
    pub fn create(
        path: &Path,
        vehicle: &str,
        map: &Arc<OutputMap>,
        proj: &NetProjection,
    ) -> Result<Self, OutputError> {
        let io_err = |source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        };
        super::ensure_parent(path)?;
        let file = AtomicFile::create(path).map_err(io_err)?;
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let spool = Spool::create_in(dir).map_err(io_err)?;
        let mut meta = BTreeMap::new();
        meta.insert("vehicle".to_string(), vehicle.to_string());
        meta.insert("map_frame".to_string(), MAP_FRAME.to_string());
        meta.insert("proj_parameter".to_string(), map.proj_parameter.clone());
        meta.insert(
            "net_offset_m".to_string(),
            format!("{} {}", map.net_offset_m[0], map.net_offset_m[1]),
        );
        Ok(VehicleMcapWriter {
            path: path.to_path_buf(),
            vehicle: vehicle.to_string(),
            proj: proj.clone(),
            map: map.clone(),
            lanes_written: false,
            file,
            spool,
            sequence: [0; CHANNELS],
            yaw: PoseYaw::new(map),
            last_truth: None,
            metadata: meta,
            buf: Vec::new(),
            diagnostics: false,
            diagnostics_sats: Default::default(),
            diagnostics_cn0: false,
        })
    }

    /// The vehicle this file is for.
    pub fn vehicle(&self) -> &str {
        &self.vehicle
    }

    fn non_finite(&self, time: GpsTime, what: &'static str) -> OutputError {
        OutputError::NonFinite {
            path: self.path.clone(),
            vehicle: self.vehicle.clone(),
            week: time.week,
            tow_s: time.tow_s,
            what,
        }
    }

    fn check_vehicle(&self, got: &str) -> Result<(), OutputError> {
        if got == self.vehicle {
            Ok(())
        } else {
            Err(OutputError::WrongVehicle {
                path: self.path.clone(),
                expected: self.vehicle.clone(),
                got: got.to_string(),
            })
        }
    }

    fn put(&mut self, ch: Ch, log_time_ns: u64, msg: &Value) -> Result<(), OutputError> {
        let bytes = encode(&mut self.buf, msg);
        self.put_bytes(ch, log_time_ns, bytes)
    }

    fn put_bytes(&mut self, ch: Ch, log_time_ns: u64, bytes: Vec<u8>) -> Result<(), OutputError> {
        let i = ch as usize;
        let m = SpooledMessage {
            channel: i as u8,
            sequence: self.sequence[i],
            log_time_ns,
        };
        self.sequence[i] = self.sequence[i].wrapping_add(1);
        let r = m.write(&mut self.spool, &bytes);
        self.buf = bytes;
        r.map_err(|source| OutputError::Io {
            path: self.path.clone(),
            source,
        })
    }

    /// Writes the lanes once, at the first message's time; lanes without heights are drawn at
    /// `default_z_m` (the height of the vehicle's first position).
    fn ensure_lanes(&mut self, log_time_ns: u64, default_z_m: f64) -> Result<(), OutputError> {
        if self.lanes_written {
            return Ok(());
        }
        self.lanes_written = true;
        let ts = timestamp(log_time_ns);
        let lines: Vec<Value> = (self.map.lines.iter())
            .map(|l| {
                let points: Vec<Value> = l
                    .points
                    .iter()
                    .enumerate()
                    .map(|(k, p)| {
                        let z = l.z_m.get(k).copied().flatten().unwrap_or(default_z_m);
                        json!({"x": p[0], "y": p[1], "z": z})
                    })
                    .collect();
                let grey = if l.internal { 0.65 } else { 0.35 };
                json!({
                    "type": 0,
                    "pose": identity_pose(),
                    "thickness": 0.15,
                    "scale_invariant": false,
                    "points": points,
                    "color": {"r": grey, "g": grey, "b": grey, "a": 1.0},
                    "colors": [],
                    "indices": []
                })
            })
            .collect();
        let msg = json!({
            "deletions": [],
            "entities": [{
                "timestamp": ts,
                "frame_id": MAP_FRAME,
                "id": "lanes",
                "lifetime": {"sec": 0, "nsec": 0},
                "frame_locked": false,
                "metadata": [],
                "arrows": [], "cubes": [], "spheres": [], "cylinders": [],
                "lines": lines,
                "triangles": [], "texts": [], "models": []
            }]
        });
        let r = self.put(Ch::Lanes, log_time_ns, &msg);
        // The lanes are the one large message: the encoding buffer, kept for the small ones
        // that follow, must not hold the map's size for as long as the vehicle is open.
        self.buf = Vec::new();
        r
    }

    /// ENU covariance (3x3 row-major) of a horizontal net-frame covariance at `net`: the
    /// Jacobian of net -> ENU at the point maps it (for unprojected nets it is close to the
    /// identity; for projected nets it carries the grid convergence and scale).
    fn enu_covariance(&self, net: [f64; 3], cov_xy_m2: [f64; 4]) -> [f64; 9] {
        let frame = self.proj.local_frame_at(net);
        let j_ecef = self.proj.ecef_jacobian_xy(net);
        let j_enu = frame.enu_from_ecef() * j_ecef; // 3x2
        let j: Matrix2<f64> = j_enu.fixed_rows::<2>(0).into_owned(); // east, north rows
        let c = Matrix2::new(cov_xy_m2[0], cov_xy_m2[1], cov_xy_m2[2], cov_xy_m2[3]);
        let c = 0.5 * (c + c.transpose());
        let e = j * c * j.transpose();
        [
            e[(0, 0)],
            e[(0, 1)],
            0.0,
            e[(1, 0)],
            e[(1, 1)],
            0.0,
            0.0,
            0.0,
            FIX_VERTICAL_VARIANCE_M2,
        ]
    }

    /// Writes one estimate: `/estimate/fix`, `/estimate/pose`, `/tf` and `/estimate/state` (and
    /// the lanes before the first message).
    pub fn write_estimate(&mut self, e: &VehicleEstimate) -> Result<(), OutputError> {
        self.check_vehicle(&e.vehicle)?;
        if !e.pos_m.iter().all(|v| v.is_finite()) {
            return Err(self.non_finite(e.time, "position"));
        }
        if !e.vel_mps.iter().all(|v| v.is_finite()) {
            return Err(self.non_finite(e.time, "velocity"));
        }
        if !e.cov_xy_m2.iter().all(|v| v.is_finite()) {
            return Err(self.non_finite(e.time, "covariance"));
        }
        if !(e.clock_bias_m.is_finite() && e.clock_drift_mps.is_finite()) {
            return Err(self.non_finite(e.time, "clock"));
        }
        if !e.diag.rejected_sats.is_finite()
            || e.diag.effective_sample_size.is_some_and(|v| !v.is_finite())
        {
            return Err(self.non_finite(e.time, "diagnostics"));
        }
        let t = e.time.unix_utc_ns(GPS_LEAP_SECONDS_2017);
        self.ensure_lanes(t, e.pos_m[2])?;
        let ts = timestamp(t);
        let g = self.proj.net_to_geodetic(e.pos_m);
        let cov = self.enu_covariance(e.pos_m, e.cov_xy_m2);
        let yaw_rad = self.yaw.next(e.pos_m, e.vel_mps, e.lane.as_deref());
        let q = yaw_quaternion(yaw_rad);
        let heading_cw_from_north = wrap_2pi(std::f64::consts::FRAC_PI_2 - yaw_rad);
        let fix = LocationFix {
            timestamp: ts,
            frame_id: &self.vehicle,
            latitude: g.lat_deg(),
            longitude: g.lon_deg(),
            altitude: g.height_m,
            position_covariance: cov,
            position_covariance_type: 3,
            heading: Some(heading_cw_from_north),
            velocity: Some(Xyz {
                x: e.vel_mps[0],
                y: e.vel_mps[1],
                z: 0.0,
            }),
            color: ESTIMATE_COLOR,
        };
        let fix = encode(&mut self.buf, &fix);
        self.put_bytes(Ch::EstFix, t, fix)?;
        let position = Xyz {
            x: e.pos_m[0],
            y: e.pos_m[1],
            z: e.pos_m[2],
        };
        let orientation = Quat {
            x: q[0],
            y: q[1],
            z: q[2],
            w: q[3],
        };
        let pose = encode(
            &mut self.buf,
            &PoseInFrame {
                timestamp: ts,
                frame_id: MAP_FRAME,
                pose: Pose {
                    position,
                    orientation,
                },
            },
        );
        self.put_bytes(Ch::Pose, t, pose)?;
        let tf = encode(
            &mut self.buf,
            &FrameTransform {
                timestamp: ts,
                parent_frame_id: MAP_FRAME,
                child_frame_id: &self.vehicle,
                translation: position,
                rotation: orientation,
            },
        );
        self.put_bytes(Ch::Tf, t, tf)?;
        let state = encode(
            &mut self.buf,
            &VehicleState {
                timestamp: ts,
                vehicle: &self.vehicle,
                frame_id: MAP_FRAME,
                gps_week: e.time.week,
                gps_tow_s: e.time.tow_s,
                position_m: position,
                velocity_mps: EastNorth {
                    east: e.vel_mps[0],
                    north: e.vel_mps[1],
                },
                clock_bias_m: e.clock_bias_m,
                clock_drift_mps: e.clock_drift_mps,
                covariance_xy_m2: e.cov_xy_m2,
                lane: e.lane.as_deref(),
                diagnostics: StateDiagnostics {
                    used_sats: e.diag.used_sats,
                    rejected_sats: e.diag.rejected_sats,
                    effective_sample_size: e.diag.effective_sample_size,
                    reseeded: e.diag.reseeded,
                    uses_truth: e.diag.uses_truth,
                    excluded_prns: e.diag.excluded_prns.iter().map(|&s| SatKey(s)).collect(),
                },
            },
        );
        self.put_bytes(Ch::State, t, state)?;
        if let Some((time, xy)) = self.last_truth {
            if time.diff_s(&e.time).abs() < SAME_EPOCH_S {
                let (east_m, north_m) = (e.pos_m[0] - xy[0], e.pos_m[1] - xy[1]);
                let err = encode(
                    &mut self.buf,
                    &EstimateError {
                        timestamp: ts,
                        east_m,
                        north_m,
                        horizontal_m: east_m.hypot(north_m),
                    },
                );
                self.put_bytes(Ch::Error, t, err)?;
            }
        }
        Ok(())
    }

    /// Writes one true sample to `/truth/fix`; an estimate of the same epoch written after it
    /// also gets `/estimate/error`.
    pub fn write_truth(&mut self, s: &TruthSample) -> Result<(), OutputError> {
        self.check_vehicle(&s.vehicle)?;
        if !s
            .lat_lon_h
            .iter()
            .chain(s.pos_m.iter())
            .all(|v| v.is_finite())
        {
            return Err(self.non_finite(s.time, "true position"));
        }
        let t = s.time.unix_utc_ns(GPS_LEAP_SECONDS_2017);
        self.ensure_lanes(t, s.pos_m[2])?;
        self.last_truth = Some((s.time, [s.pos_m[0], s.pos_m[1]]));
        let frame_id = format!("{}/truth", self.vehicle);
        let fix = encode(
            &mut self.buf,
            &LocationFix {
                timestamp: timestamp(t),
                frame_id: &frame_id,
                latitude: s.lat_lon_h[0],
                longitude: s.lat_lon_h[1],
                altitude: s.lat_lon_h[2],
                position_covariance: [0.0; 9],
                position_covariance_type: 0,
                heading: None,
                velocity: s.vel_mps.iter().all(|v| v.is_finite()).then_some(Xyz {
                    x: s.vel_mps[0],
                    y: s.vel_mps[1],
                    z: 0.0,
                }),
                color: TRUTH_COLOR,
            },
        );
        self.put_bytes(Ch::TruthFix, t, fix)
    }

    /// Writes common-bias estimates to `/estimate/common_bias`: one message per run of
    /// consecutive entries with the same epoch (pass one epoch's satellites at a time).
    pub fn write_common_bias(&mut self, biases: &[CommonBiasEstimate]) -> Result<(), OutputError> {
        let mut start = 0;
        while start < biases.len() {
            let time = biases[start].time;
            let mut end = start + 1;
            while end < biases.len() && biases[end].time == time {
                end += 1;
            }
            let group = &biases[start..end];
            if group
                .iter()
                .any(|b| !(b.bias_m.is_finite() && b.sigma_m.is_finite()) || b.sigma_m < 0.0)
            {
                return Err(OutputError::NonFinite {
                    path: self.path.clone(),
                    vehicle: "common bias".into(),
                    week: time.week,
                    tow_s: time.tow_s,
                    what: "bias or sigma",
                });
            }
            let t = time.unix_utc_ns(GPS_LEAP_SECONDS_2017);
            let msg = encode(
                &mut self.buf,
                &CommonBiasMessage {
                    timestamp: timestamp(t),
                    gps_week: time.week,
                    gps_tow_s: time.tow_s,
                    satellites: group
                        .iter()
                        .map(|b| SatelliteBias {
                            prn: SatKey(b.sat),
                            bias_m: b.bias_m,
                            sigma_m: b.sigma_m,
                        })
                        .collect(),
                },
            );
            self.put_bytes(Ch::Bias, t, msg)?;
            start = end;
        }
        Ok(())
    }

    /// Writes one epoch's GNSS diagnostics ([`crate::estimate::diagnostics`]):
    /// `/diagnostics/satellites` (`coopnav.SatelliteDiagnostics`) and `/diagnostics/dop`
    /// (`coopnav.Dop`). Their schemas and channels are in the file only if this was called.
    pub fn write_diagnostics(&mut self, d: &EpochDiagnostics) -> Result<(), OutputError> {
        self.check_vehicle(&d.vehicle)?;
        let finite = d.sats.iter().all(|s| {
            s.azimuth_deg.is_finite()
                && s.elevation_deg.is_finite()
                && s.residual_m.is_finite()
                && s.used_share.is_finite()
                && s.snr_dbhz.is_none_or(f64::is_finite)
        });
        if !finite {
            return Err(self.non_finite(d.time, "diagnostics"));
        }
        let t = d.time.unix_utc_ns(GPS_LEAP_SECONDS_2017);
        let sats = SatelliteDiagnosticsMessage {
            timestamp: timestamp(t),
            gps_week: d.time.week,
            gps_tow_s: d.time.tow_s,
            satellites: (d.sats.iter())
                .map(|s| SatelliteMessage {
                    sat: s.sat.to_string(),
                    azimuth_deg: s.azimuth_deg,
                    elevation_deg: s.elevation_deg,
                    snr_dbhz: s.snr_dbhz,
                    residual_m: s.residual_m,
                    used_share: s.used_share,
                    status: s.status.as_str(),
                })
                .collect(),
        };
        let dop = DopMessage {
            timestamp: timestamp(t),
            gps_week: d.time.week,
            gps_tow_s: d.time.tow_s,
            sats_in_view: d.in_view(),
            sats_used: d.count(SatStatus::Used),
            sats_rejected: d.count(SatStatus::Rejected),
            sats_masked: d.count(SatStatus::Masked),
            gdop: d.dop.map(|p| p.gdop),
            pdop: d.dop.map(|p| p.pdop),
            hdop: d.dop.map(|p| p.hdop),
            vdop: d.dop.map(|p| p.vdop),
        };
        self.diagnostics = true;
        self.diagnostics_sats.extend(d.sats.iter().map(|s| s.sat));
        self.diagnostics_cn0 |= d.sats.iter().any(|s| s.snr_dbhz.is_some());
        let sats = serde_json::to_vec(&sats).expect("message serialises");
        self.put_bytes(Ch::DiagSats, t, sats)?;
        let dop = serde_json::to_vec(&dop).expect("message serialises");
        self.put_bytes(Ch::DiagDop, t, dop)
    }

    /// A Foxglove layout for this file (write it with [`write_foxglove_layout`] beside the file):
    /// a Map panel with `/estimate/fix` and `/truth/fix`, a 3D panel with `/map/lanes` and
    /// `/estimate/pose` following the vehicle's frame (from `/tf`), and Plot panels of
    /// `/estimate/error` (horizontal error) and of the effective sample size in
    /// `/estimate/state`; with diagnostics, a column of Plot panels of `/diagnostics/dop`
    /// (HDOP, VDOP, PDOP, GDOP; satellites in view, used and rejected) and of
    /// `/diagnostics/satellites` (each satellite's residual and, where the log has it, its
    /// C/N0, one series per satellite), and a Raw Messages panel of `/diagnostics/satellites`
    /// (every field of the latest epoch: status, used share, azimuth, elevation). It names
    /// only topics that have messages so far: call it after the last message, before
    /// [`finish`](Self::finish).
    pub fn foxglove_layout(&self) -> Value {
        let has = |ch: Ch| self.sequence[ch as usize] > 0;
        let mut map_topics = vec![TOPIC_ESTIMATE_FIX];
        if has(Ch::TruthFix) {
            map_topics.push(TOPIC_TRUTH_FIX);
        }
        let colours: serde_json::Map<String, Value> = map_topics
            .iter()
            .zip(["#1f77b4", "#2ca02c"])
            .map(|(t, c)| (t.to_string(), json!(c)))
            .collect();
        let plot = |title: &str, path: String, label: &str| {
            plot_panel(title, &[(path, label.to_string())])
        };
        let mut config = serde_json::Map::new();
        config.insert(
            "map!coopnav".into(),
            json!({
                "layer": "map",
                "zoomLevel": 19,
                "followTopic": TOPIC_ESTIMATE_FIX,
                "disabledTopics": [],
                "topicColors": colours
            }),
        );
        config.insert(
            "3D!coopnav".into(),
            json!({
                "followTf": self.vehicle,
                "followMode": "follow-pose",
                "scene": {},
                "transforms": {},
                "topics": {
                    TOPIC_MAP_LANES: {"visible": true},
                    TOPIC_ESTIMATE_POSE: {"visible": true}
                },
                "layers": {
                    "grid": {"layerId": "foxglove.Grid", "visible": true, "frameLocked": true, "label": "Grid", "instanceId": "grid", "frameId": MAP_FRAME, "size": 200, "divisions": 40}
                },
                "cameraState": {"distance": 60, "perspective": true, "phi": 45, "thetaOffset": 0, "target": [0, 0, 0], "targetOffset": [0, 0, 0], "targetOrientation": [0, 0, 0, 1], "fovy": 45, "near": 0.5, "far": 5000}
            }),
        );
        let mut plots: Vec<&str> = Vec::new();
        if has(Ch::Error) {
            config.insert(
                "Plot!error".into(),
                plot(
                    "Horizontal error against truth (m)",
                    format!("{TOPIC_ESTIMATE_ERROR}.horizontal_m"),
                    "horizontal error (m)",
                ),
            );
            plots.push("Plot!error");
        }
        config.insert(
            "Plot!ess".into(),
            plot(
                "Effective sample size (particle filters)",
                format!("{TOPIC_ESTIMATE_STATE}.diagnostics.effective_sample_size"),
                "effective sample size",
            ),
        );
        plots.push("Plot!ess");
        let plots = match plots.as_slice() {
            [a, b] => {
                json!({"direction": "column", "first": a, "second": b, "splitPercentage": 50})
            }
            _ => json!(plots[0]),
        };
        let mut right = json!({
            "direction": "column",
            "first": "3D!coopnav",
            "second": plots,
            "splitPercentage": 55
        });
        if self.diagnostics {
            let panels = self.diagnostics_panels(&mut config);
            right = json!({
                "direction": "row",
                "first": right,
                "second": stack("column", &panels),
                "splitPercentage": 50
            });
        }
        json!({
            "configById": config,
            "globalVariables": {},
            "userNodes": {},
            "linkedGlobalVariables": [],
            "playbackConfig": {"speed": 1},
            "layout": {
                "direction": "row",
                "first": "map!coopnav",
                "second": right,
                "splitPercentage": 40
            }
        })
    }

    /// The layout's panels of the diagnostics topics, added to `config`; their ids, top to
    /// bottom.
    fn diagnostics_panels(&self, config: &mut serde_json::Map<String, Value>) -> Vec<String> {
        let dop = |fields: &[&str]| -> Vec<(String, String)> {
            (fields.iter())
                .map(|f| (format!("{TOPIC_DIAGNOSTICS_DOP}.{f}"), f.to_string()))
                .collect()
        };
        // One series per satellite: the element of the epoch's array with its id.
        let per_sat = |field: &str| -> Vec<(String, String)> {
            (self.diagnostics_sats.iter())
                .map(|s| {
                    let path = format!(
                        "{TOPIC_DIAGNOSTICS_SATELLITES}.satellites[:]{{sat==\"{s}\"}}.{field}"
                    );
                    (path, s.to_string())
                })
                .collect()
        };
        let mut panels = vec![
            (
                "Plot!dop",
                plot_panel(
                    "DOP (used satellites)",
                    &dop(&["hdop", "vdop", "pdop", "gdop"]),
                ),
            ),
            (
                "Plot!sats",
                plot_panel(
                    "Satellites in view, used, rejected",
                    &dop(&["sats_in_view", "sats_used", "sats_rejected"]),
                ),
            ),
            (
                "Plot!residuals",
                plot_panel("Pseudo-range residuals (m)", &per_sat("residual_m")),
            ),
        ];
        if self.diagnostics_cn0 {
            panels.push(("Plot!cn0", plot_panel("C/N0 (dB-Hz)", &per_sat("snr_dbhz"))));
        }
        panels.push((
            "RawMessages!satellites",
            json!({
                "topicPath": TOPIC_DIAGNOSTICS_SATELLITES,
                "diffEnabled": false,
                "diffMethod": "custom",
                "diffTopicPath": "",
                "showFullMessageForDiff": false
            }),
        ));
        (panels.into_iter())
            .map(|(id, panel)| {
                config.insert(id.to_string(), panel);
                id.to_string()
            })
            .collect()
    }

    /// Finishes the file (summary, indexes) and renames it into place. The lanes are written
    /// (at log time 0) if no message came.
    pub fn finish(mut self) -> Result<PathBuf, OutputError> {
        self.ensure_lanes(0, 0.0)?;
        let path = self.path.clone();
        let io_err = |source| OutputError::Io {
            path: path.clone(),
            source,
        };
        let mcap_err = |source| OutputError::Mcap {
            path: path.clone(),
            source,
        };
        let (mut writer, channel_ids) = open_mcap(self.file, self.diagnostics).map_err(mcap_err)?;
        let mut r = self.spool.into_reader().map_err(io_err)?;
        let mut bytes = self.buf;
        while let Some(m) = SpooledMessage::read(&mut r, &mut bytes).map_err(io_err)? {
            let header = ::mcap::records::MessageHeader {
                channel_id: channel_ids[m.channel as usize],
                sequence: m.sequence,
                log_time: m.log_time_ns,
                publish_time: m.log_time_ns,
            };
            writer
                .write_to_known_channel(&header, &bytes)
                .map_err(mcap_err)?;
        }
        let metadata = ::mcap::records::Metadata {
            name: "coopnav".to_string(),
            metadata: self.metadata,
        };
        writer.write_metadata(&metadata).map_err(mcap_err)?;
        writer.finish().map_err(mcap_err)?;
        writer.into_inner().commit().map_err(io_err)?;
        Ok(path)
    }
}

/// The MCAP writer of one vehicle's file over `file`: zstd on one thread, the schemas and the
/// channels of every topic (the diagnostics' only with `diagnostics`). Returns it with the
/// channel id of each [`Ch`].
fn open_mcap(
    file: AtomicFile,
    diagnostics: bool,
) -> Result<(::mcap::Writer<AtomicFile>, [u16; CHANNELS]), ::mcap::McapError> {
    let mut writer = ::mcap::WriteOptions::new()
        .compression(Some(::mcap::Compression::Zstd))
        .compression_threads(0)
        .library(concat!("coopnav ", env!("CARGO_PKG_VERSION")))
        .create(file)?;
    let schemas: [(&str, Value); 7] = [
        ("foxglove.LocationFix", super::schemas::location_fix()),
        ("foxglove.PoseInFrame", super::schemas::pose_in_frame()),
        ("foxglove.FrameTransform", super::schemas::frame_transform()),
        ("foxglove.SceneUpdate", super::schemas::scene_update()),
        ("coopnav.VehicleState", super::schemas::vehicle_state()),
        ("coopnav.CommonBias", super::schemas::common_bias()),
        ("coopnav.EstimateError", super::schemas::estimate_error()),
    ];
    let mut schema_ids = [0u16; 7];
    for (i, (name, schema)) in schemas.iter().enumerate() {
        let bytes = serde_json::to_vec(schema).expect("schema serialises");
        schema_ids[i] = writer.add_schema(name, "jsonschema", &bytes)?;
    }
    let topics: [(&str, usize); CHANNELS - DIAGNOSTICS_CHANNELS] = [
        (TOPIC_ESTIMATE_FIX, 0),
        (TOPIC_TRUTH_FIX, 0),
        (TOPIC_ESTIMATE_POSE, 1),
        (TOPIC_TF, 2),
        (TOPIC_MAP_LANES, 3),
        (TOPIC_ESTIMATE_STATE, 4),
        (TOPIC_COMMON_BIAS, 5),
        (TOPIC_ESTIMATE_ERROR, 6),
    ];
    let mut channel_ids = [0u16; CHANNELS];
    for (i, (topic, schema)) in topics.iter().enumerate() {
        channel_ids[i] =
            writer.add_channel(schema_ids[*schema], topic, "json", &BTreeMap::new())?;
    }
    if diagnostics {
        let named = [
            (
                Ch::DiagSats,
                TOPIC_DIAGNOSTICS_SATELLITES,
                "coopnav.SatelliteDiagnostics",
                super::schemas::satellite_diagnostics(),
            ),
            (
                Ch::DiagDop,
                TOPIC_DIAGNOSTICS_DOP,
                "coopnav.Dop",
                super::schemas::dop(),
            ),
        ];
        for (ch, topic, name, schema) in named {
            let bytes = serde_json::to_vec(&schema).expect("schema serialises");
            let id = writer.add_schema(name, "jsonschema", &bytes)?;
            channel_ids[ch as usize] = writer.add_channel(id, topic, "json", &BTreeMap::new())?;
        }
    }
    Ok((writer, channel_ids))
}

/// One message as a [`VehicleMcapWriter`] spools it: its channel (a [`Ch`]), sequence number
/// and log time, then its bytes (length-prefixed, little-endian).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct SpooledMessage {
    channel: u8,
    sequence: u32,
    log_time_ns: u64,
}

impl SpooledMessage {
    fn write(&self, w: &mut impl std::io::Write, bytes: &[u8]) -> std::io::Result<()> {
        let len = u32::try_from(bytes.len()).map_err(std::io::Error::other)?;
        w.write_all(&[self.channel])?;
        w.write_all(&self.sequence.to_le_bytes())?;
        w.write_all(&self.log_time_ns.to_le_bytes())?;
        w.write_all(&len.to_le_bytes())?;
        w.write_all(bytes)
    }

    /// The next message and its bytes (into `bytes`), `None` at the end of the spool.
    fn read(
        r: &mut impl std::io::Read,
        bytes: &mut Vec<u8>,
    ) -> std::io::Result<Option<SpooledMessage>> {
        let mut head = [0u8; 17];
        match r.read_exact(&mut head[..1]) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => return Ok(None),
            Err(e) => return Err(e),
        }
        r.read_exact(&mut head[1..])?;
        let m = SpooledMessage {
            channel: head[0],
            sequence: u32::from_le_bytes(head[1..5].try_into().expect("4 bytes")),
            log_time_ns: u64::from_le_bytes(head[5..13].try_into().expect("8 bytes")),
        };
        let len = u32::from_le_bytes(head[13..17].try_into().expect("4 bytes")) as usize;
        bytes.clear();
        bytes.resize(len, 0);
        r.read_exact(bytes)?;
        Ok(Some(m))
    }
}

/// A Foxglove Plot panel titled `title` of the series (message path, label) against time.
fn plot_panel(title: &str, series: &[(String, String)]) -> Value {
    let paths: Vec<Value> = (series.iter())
        .map(|(path, label)| json!({"value": path, "enabled": true, "timestampMethod": "receiveTime", "label": label}))
        .collect();
    json!({
        "title": title,
        "paths": paths,
        "showLegend": true,
        "legendDisplay": "floating",
        "showXAxisLabels": true,
        "showYAxisLabels": true,
        "isSynced": true,
        "xAxisVal": "timestamp"
    })
}

/// Foxglove layout panels `ids` one after another in `direction` (`row` or `column`), each
/// given the same share.
fn stack(direction: &str, ids: &[String]) -> Value {
    match ids {
        [] => Value::Null,
        [one] => json!(one),
        [first, rest @ ..] => json!({
            "direction": direction,
            "first": first,
            "second": stack(direction, rest),
            "splitPercentage": 100 / ids.len()
        }),
    }
}

/// The file name of the Foxglove layout beside the MCAP file `stem.mcap`.
pub fn foxglove_layout_name(stem: &str) -> String {
    format!("{stem}.foxglove-layout.json")
}

/// Writes a layout from [`VehicleMcapWriter::foxglove_layout`] to `path` (pretty JSON,
/// atomically). In Foxglove: open the MCAP file, then Layouts, "Import from file...".
pub fn write_foxglove_layout(path: &Path, layout: &Value) -> Result<PathBuf, OutputError> {
    let mut json = serde_json::to_vec_pretty(layout).expect("layout serialises");
    json.push(b'\n');
    super::ensure_parent(path)?;
    crate::util::write_atomic(path, &json).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(path.to_path_buf())
}

fn wrap_2pi(a: f64) -> f64 {
    a.rem_euclid(std::f64::consts::TAU)
}

fn identity_pose() -> Value {
    json!({
        "position": {"x": 0.0, "y": 0.0, "z": 0.0},
        "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    })
}

/// Serialises a message into the reusable buffer `buf` (taken out; `put_bytes` gives it back).
fn encode<T: Serialize>(buf: &mut Vec<u8>, msg: &T) -> Vec<u8> {
    let mut out = std::mem::take(buf);
    out.clear();
    serde_json::to_writer(&mut out, msg).expect("message serialises");
    out
}

/// `{sec, nsec}` of a nanosecond time.
fn timestamp(ns: u64) -> Time {
    Time {
        sec: ns / 1_000_000_000,
        nsec: ns % 1_000_000_000,
    }
}

// Message types, serialised field for field as the schemas in `super::schemas` describe them.

#[derive(Serialize, Clone, Copy)]
struct Time {
    sec: u64,
    nsec: u64,
}

#[derive(Serialize, Clone, Copy)]
struct Xyz {
    x: f64,
    y: f64,
    z: f64,
}

#[derive(Serialize, Clone, Copy)]
struct Quat {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

#[derive(Serialize, Clone, Copy)]
struct Rgba {
    r: f64,
    g: f64,
    b: f64,
    a: f64,
}

const ESTIMATE_COLOR: Rgba = Rgba {
    r: 0.12,
    g: 0.47,
    b: 0.71,
    a: 1.0,
};
const TRUTH_COLOR: Rgba = Rgba {
    r: 0.2,
    g: 0.63,
    b: 0.17,
    a: 1.0,
};

#[derive(Serialize)]
struct LocationFix<'a> {
    timestamp: Time,
    frame_id: &'a str,
    latitude: f64,
    longitude: f64,
    altitude: f64,
    position_covariance: [f64; 9],
    position_covariance_type: u8,
    #[serde(skip_serializing_if = "Option::is_none")]
    heading: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity: Option<Xyz>,
    color: Rgba,
}

#[derive(Serialize)]
struct Pose {
    position: Xyz,
    orientation: Quat,
}

#[derive(Serialize)]
struct PoseInFrame<'a> {
    timestamp: Time,
    frame_id: &'a str,
    pose: Pose,
}

#[derive(Serialize)]
struct FrameTransform<'a> {
    timestamp: Time,
    parent_frame_id: &'a str,
    child_frame_id: &'a str,
    translation: Xyz,
    rotation: Quat,
}

#[derive(Serialize)]
struct EastNorth {
    east: f64,
    north: f64,
}

#[derive(Serialize)]
struct StateDiagnostics {
    used_sats: u32,
    rejected_sats: f64,
    effective_sample_size: Option<f64>,
    reseeded: bool,
    uses_truth: bool,
    excluded_prns: Vec<SatKey>,
}

/// A satellite in the MCAP messages' `prn` fields ([`crate::gnss::prn_or_id`]).
#[derive(Debug, Clone, Copy, Serialize)]
struct SatKey(#[serde(with = "crate::gnss::prn_or_id")] crate::gnss::SatId);

#[derive(Serialize)]
struct VehicleState<'a> {
    timestamp: Time,
    vehicle: &'a str,
    frame_id: &'a str,
    gps_week: i32,
    gps_tow_s: f64,
    position_m: Xyz,
    velocity_mps: EastNorth,
    clock_bias_m: f64,
    clock_drift_mps: f64,
    covariance_xy_m2: [f64; 4],
    lane: Option<&'a str>,
    diagnostics: StateDiagnostics,
}

#[derive(Serialize)]
struct SatelliteBias {
    prn: SatKey,
    bias_m: f64,
    sigma_m: f64,
}

#[derive(Serialize)]
struct EstimateError {
    timestamp: Time,
    east_m: f64,
    north_m: f64,
    horizontal_m: f64,
}

#[derive(Serialize)]
struct CommonBiasMessage {
    timestamp: Time,
    gps_week: i32,
    gps_tow_s: f64,
    satellites: Vec<SatelliteBias>,
}

#[derive(Serialize)]
struct SatelliteMessage {
    sat: String,
    azimuth_deg: f64,
    elevation_deg: f64,
    snr_dbhz: Option<f64>,
    residual_m: f64,
    used_share: f64,
    status: &'static str,
}

#[derive(Serialize)]
struct SatelliteDiagnosticsMessage {
    timestamp: Time,
    gps_week: i32,
    gps_tow_s: f64,
    satellites: Vec<SatelliteMessage>,
}

#[derive(Serialize)]
struct DopMessage {
    timestamp: Time,
    gps_week: i32,
    gps_tow_s: f64,
    sats_in_view: usize,
    sats_used: usize,
    sats_rejected: usize,
    sats_masked: usize,
    gdop: Option<f64>,
    pdop: Option<f64>,
    hdop: Option<f64>,
    vdop: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Diagnostics;

    /// A writer of `dir/x.mcap` for `vehicle` on [`sample_map`].
    fn x_mcap_writer(dir: &Path, vehicle: &str) -> VehicleMcapWriter {
        let (map, proj) = sample_map();
        VehicleMcapWriter::create(&dir.join("x.mcap"), vehicle, &OutputMap::new(&map), &proj)
            .unwrap()
    }

    fn sample_map() -> (RoadMap, NetProjection) {
        let map = crate::testkit::one_lane_map(100.0);
        let proj = NetProjection::from_location(&map.location, None).unwrap();
        (map, proj)
    }

    fn estimate(k: usize) -> VehicleEstimate {
        VehicleEstimate {
            vehicle: "veh0".into(),
            time: GpsTime::new(2312, 1000.0 + 0.1 * k as f64),
            pos_m: [k as f64, 1.0, 260.0],
            vel_mps: [10.0, 0.0],
            clock_bias_m: 3.0,
            clock_drift_mps: 0.1,
            cov_xy_m2: [2.0, 0.5, 0.5, 1.0],
            lane: Some("e_0".into()),
            diag: Diagnostics::default(),
        }
    }

    fn write(path: &Path) -> Vec<u8> {
        let (map, proj) = sample_map();
        let mut w = VehicleMcapWriter::create(path, "veh0", &OutputMap::new(&map), &proj).unwrap();
        for k in 0..20 {
            w.write_estimate(&estimate(k)).unwrap();
        }
        w.finish().unwrap();
        std::fs::read(path).unwrap()
    }

    /// The writer spools its messages and writes the MCAP file when it finishes: the file is
    /// byte for byte what writing the same messages straight into an MCAP writer gives (as
    /// the writer did before it spooled), over more than one chunk, and no spool is left.
    #[test]
    fn spooled_file_equals_the_same_messages_written_directly() {
        let dir = tempfile::tempdir().unwrap();
        let (map, proj) = sample_map();
        let path = dir.path().join("a.mcap");
        let mut w = VehicleMcapWriter::create(&path, "veh0", &OutputMap::new(&map), &proj).unwrap();
        for k in 0..2000 {
            w.write_estimate(&estimate(k)).unwrap();
        }
        // The messages are on disk, not in the writer.
        assert!(w.spool.len() > 1_000_000, "{} bytes spooled", w.spool.len());
        let metadata = w.metadata.clone();
        w.finish().unwrap();
        let a = std::fs::read(&path).unwrap();
        let summary = ::mcap::Summary::read(&a).unwrap().unwrap();
        assert!(summary.chunk_indexes.len() > 1, "one chunk only");
        let b_path = dir.path().join("b.mcap");
        let (mut direct, _) = open_mcap(AtomicFile::create(&b_path).unwrap(), false).unwrap();
        let mut n = 0;
        for m in ::mcap::MessageStream::new(&a).unwrap() {
            let m = m.unwrap();
            let header = ::mcap::records::MessageHeader {
                channel_id: m.channel.id,
                sequence: m.sequence,
                log_time: m.log_time,
                publish_time: m.publish_time,
            };
            direct.write_to_known_channel(&header, &m.data).unwrap();
            n += 1;
        }
        assert_eq!(n, 2000 * 4 + 1);
        let metadata = ::mcap::records::Metadata {
            name: "coopnav".to_string(),
            metadata,
        };
        direct.write_metadata(&metadata).unwrap();
        direct.finish().unwrap();
        direct.into_inner().commit().unwrap();
        assert!(a == std::fs::read(&b_path).unwrap(), "spooled file differs");
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["a.mcap", "b.mcap"]);
    }

    #[test]
    fn spooled_messages_read_back_as_written() {
        let mut buf = Vec::new();
        let msgs = [
            (
                SpooledMessage {
                    channel: 0,
                    sequence: 0,
                    log_time_ns: 5,
                },
                vec![],
            ),
            (
                SpooledMessage {
                    channel: 7,
                    sequence: u32::MAX,
                    log_time_ns: u64::MAX,
                },
                vec![1u8; 70_000],
            ),
            (
                SpooledMessage {
                    channel: 3,
                    sequence: 2,
                    log_time_ns: 0,
                },
                b"{}".to_vec(),
            ),
        ];
        for (m, b) in &msgs {
            m.write(&mut buf, b).unwrap();
        }
        let mut r = &buf[..];
        let mut bytes = Vec::new();
        for (m, b) in &msgs {
            assert_eq!(SpooledMessage::read(&mut r, &mut bytes).unwrap(), Some(*m));
            assert_eq!(&bytes, b);
        }
        assert_eq!(SpooledMessage::read(&mut r, &mut bytes).unwrap(), None);
        // A record cut short is an error, not the end.
        let mut cut = &buf[..buf.len() - 1];
        let mut n = 0;
        while let Ok(Some(_)) = SpooledMessage::read(&mut cut, &mut bytes) {
            n += 1;
        }
        assert_eq!(n, 2);
        assert!(SpooledMessage::read(&mut &buf[..3], &mut bytes).is_err());
    }

    #[test]
    fn same_input_same_bytes_and_readable() {
        let dir = tempfile::tempdir().unwrap();
        let a = write(&dir.path().join("a.mcap"));
        let b = write(&dir.path().join("b.mcap"));
        assert_eq!(a, b);
        let summary = ::mcap::Summary::read(&a).unwrap().unwrap();
        let stats = summary.stats.unwrap();
        // 20 epochs x (fix, pose, tf, state) + one lane scene.
        assert_eq!(stats.message_count, 81);
        let mut topics = std::collections::BTreeSet::new();
        for m in ::mcap::MessageStream::new(&a).unwrap() {
            let m = m.unwrap();
            let v: Value = serde_json::from_slice(&m.data).unwrap();
            if m.channel.topic == TOPIC_ESTIMATE_FIX {
                assert_eq!(v["position_covariance_type"], 3);
                let c = v["position_covariance"].as_array().unwrap();
                // Tangent-plane net: the ENU frame at a point x m east of the origin is turned
                // by x tan(lat) / R (meridian convergence, 3e-6 rad at 19 m), which moves these
                // entries by less than 1e-5 m^2.
                assert!((c[0].as_f64().unwrap() - 2.0).abs() < 1e-5);
                assert!((c[1].as_f64().unwrap() - 0.5).abs() < 1e-5);
                assert!((c[4].as_f64().unwrap() - 1.0).abs() < 1e-5);
                assert_eq!(c[8].as_f64().unwrap(), FIX_VERTICAL_VARIANCE_M2);
            }
            topics.insert(m.channel.topic.clone());
        }
        assert_eq!(topics.len(), 5);
    }

    #[test]
    fn standing_start_takes_the_lanes_yaw_and_truth_gives_the_error_topic() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.mcap");
        let (mut map, proj) = sample_map();
        map.lanes[0].shape = vec![[0.0, 0.0], [0.0, 100.0]]; // northbound
        let mut w = VehicleMcapWriter::create(&path, "veh0", &OutputMap::new(&map), &proj).unwrap();
        for k in 0..3 {
            let mut e = estimate(k);
            e.vel_mps = [0.0, 0.0];
            let s = TruthSample {
                vehicle: "veh0".into(),
                time: e.time,
                pos_m: [e.pos_m[0] - 3.0, e.pos_m[1] - 4.0, e.pos_m[2]],
                lat_lon_h: [48.0, 11.0, 500.0],
                vel_mps: [0.0, 0.0],
                lane: Some("e_0".into()),
                clock_bias_m: 0.0,
                clock_drift_mps: 0.0,
            };
            w.write_truth(&s).unwrap();
            w.write_estimate(&e).unwrap();
        }
        let layout = w.foxglove_layout();
        w.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let (mut poses, mut errors) = (0, 0);
        for m in ::mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            let v: Value = serde_json::from_slice(&m.data).unwrap();
            if m.channel.topic == TOPIC_ESTIMATE_POSE {
                let q = &v["pose"]["orientation"];
                let h = 0.5f64.sqrt();
                assert!((q["z"].as_f64().unwrap() - h).abs() < 1e-12, "{q}");
                assert!((q["w"].as_f64().unwrap() - h).abs() < 1e-12, "{q}");
                poses += 1;
            }
            if m.channel.topic == TOPIC_ESTIMATE_ERROR {
                assert_eq!(v["horizontal_m"], 5.0);
                assert_eq!(
                    (v["east_m"].clone(), v["north_m"].clone()),
                    (json!(3.0), json!(4.0))
                );
                errors += 1;
            }
        }
        assert_eq!((poses, errors), (3, 3));
        assert!(layout["configById"]["Plot!error"]["paths"][0]["value"]
            .as_str()
            .unwrap()
            .starts_with(TOPIC_ESTIMATE_ERROR));
        assert_eq!(layout["configById"]["3D!coopnav"]["followTf"], "veh0");
    }

    /// Regression: the layout named no diagnostics topic, so a file with diagnostics opened
    /// in Foxglove showed none of them. Now every `/diagnostics/*` topic the file carries is
    /// in the layout, each Plot series names a field its messages have (one residual and one
    /// C/N0 series per satellite), and a file without diagnostics names none.
    #[test]
    fn the_layout_names_every_diagnostics_topic_the_file_carries() {
        use crate::estimate::SatDiagnostics;
        use crate::gnss::spp::Dop;
        use crate::gnss::SatId;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("d.mcap");
        let (map, proj) = sample_map();
        let mut w = VehicleMcapWriter::create(&path, "veh0", &OutputMap::new(&map), &proj).unwrap();
        let sat = |sat: SatId, snr_dbhz: Option<f64>, status: SatStatus| SatDiagnostics {
            sat,
            azimuth_deg: 120.0,
            elevation_deg: 35.0,
            snr_dbhz,
            residual_m: -1.25,
            used_share: 1.0,
            status,
        };
        for k in 0..3 {
            let e = estimate(k);
            w.write_estimate(&e).unwrap();
            w.write_diagnostics(&EpochDiagnostics {
                vehicle: "veh0".into(),
                time: e.time,
                sats: vec![
                    sat(SatId::gps(5), Some(44.0), SatStatus::Used),
                    sat(SatId::galileo(11), None, SatStatus::Rejected),
                ],
                dop: Some(Dop {
                    gdop: 2.0,
                    pdop: 1.8,
                    hdop: 1.0,
                    vdop: 1.5,
                }),
            })
            .unwrap();
        }
        let layout = w.foxglove_layout();
        w.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let mut messages: BTreeMap<String, Value> = BTreeMap::new();
        for m in ::mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            if m.channel.topic.starts_with("/diagnostics/") {
                messages.insert(
                    m.channel.topic.clone(),
                    serde_json::from_slice(&m.data).unwrap(),
                );
            }
        }
        let topics: Vec<&str> = messages.keys().map(String::as_str).collect();
        assert_eq!(
            topics,
            [TOPIC_DIAGNOSTICS_DOP, TOPIC_DIAGNOSTICS_SATELLITES]
        );
        let config = layout["configById"].as_object().unwrap();
        // Every topic of a panel of the layout, and every diagnostics panel is placed.
        let text = layout["layout"].to_string();
        let mut named: Vec<&str> = Vec::new();
        for (id, panel) in config {
            if let Some(t) = panel["topicPath"].as_str() {
                named.push(t);
            }
            for p in panel["paths"].as_array().into_iter().flatten() {
                let path = p["value"].as_str().unwrap();
                let (topic, field) = path.split_once('.').unwrap();
                named.push(topic);
                let Some(msg) = messages.get(topic) else {
                    continue;
                };
                // `a.b` or `satellites[:]{sat=="G05"}.b`: the field is in the message.
                let field = match field.rsplit_once("}.") {
                    Some((filter, f)) => {
                        let sat = filter.split('"').nth(1).unwrap();
                        let e = (msg["satellites"].as_array().unwrap().iter())
                            .find(|s| s["sat"] == sat)
                            .unwrap_or_else(|| panic!("{id}: no satellite {sat}"));
                        assert!(e.get(f).is_some(), "{id}: {path}");
                        continue;
                    }
                    None => field,
                };
                assert!(msg.get(field).is_some(), "{id}: {path}");
            }
            if id.contains("dop")
                || id.contains("sats")
                || id.contains("residuals")
                || id.starts_with("RawMessages")
            {
                assert!(text.contains(&format!("\"{id}\"")), "{id} is not placed");
            }
        }
        for t in &topics {
            assert!(named.contains(t), "{t} not in the layout");
        }
        let series = |id: &str| -> Vec<String> {
            (config[id]["paths"].as_array().unwrap().iter())
                .map(|p| p["label"].as_str().unwrap().to_string())
                .collect()
        };
        assert_eq!(series("Plot!residuals"), ["G05", "E11"]);
        assert_eq!(series("Plot!cn0"), ["G05", "E11"]);
        assert_eq!(series("Plot!dop"), ["hdop", "vdop", "pdop", "gdop"]);

        // Without diagnostics: no diagnostics panel.
        let mut w = x_mcap_writer(dir.path(), "veh0");
        w.write_estimate(&estimate(0)).unwrap();
        assert!(!w.foxglove_layout().to_string().contains("/diagnostics"));
    }

    #[test]
    fn no_truth_no_error_topic_in_the_layout() {
        let dir = tempfile::tempdir().unwrap();
        let mut w = x_mcap_writer(dir.path(), "veh0");
        w.write_estimate(&estimate(0)).unwrap();
        let layout = w.foxglove_layout().to_string();
        assert!(!layout.contains(TOPIC_ESTIMATE_ERROR) && !layout.contains(TOPIC_TRUTH_FIX));
    }

    #[test]
    fn nan_position_is_an_error_and_leaves_no_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.mcap");
        let (map, proj) = sample_map();
        let mut w = VehicleMcapWriter::create(&path, "veh0", &OutputMap::new(&map), &proj).unwrap();
        let mut e = estimate(0);
        e.pos_m[0] = f64::NAN;
        let err = w.write_estimate(&e).unwrap_err();
        assert!(err.to_string().contains("position is not finite"), "{err}");
        drop(w);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn other_vehicle_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let mut w = x_mcap_writer(dir.path(), "veh1");
        assert!(matches!(
            w.write_estimate(&estimate(0)),
            Err(OutputError::WrongVehicle { .. })
        ));
    }
}
