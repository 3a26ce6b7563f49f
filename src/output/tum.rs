//! TUM trajectory files for the `evo` tool: one line per pose,
//! `timestamp tx ty tz qx qy qz qw`, with the timestamp in UTC seconds since 1970 (nanosecond
//! digits), the position in the map's net frame (m) and the orientation a yaw about the up axis
//! ([`super::PoseYaw`]: from the velocity, kept while the vehicle stands, from the lane when it
//! stands from the start). Write one file per vehicle, for the
//! estimate and for the truth, then e.g. `evo_ape tum truth.tum estimate.tum`.
use super::{yaw_quaternion, OutputError, OutputMap, PoseYaw};
use crate::estimate::VehicleEstimate;
use crate::frames::GpsTime;
use crate::gnss::truth::TruthSample;
use crate::map::RoadMap;
use std::io::Write;
use std::path::Path;

/// One TUM pose.
#[derive(Debug, Clone, PartialEq)]
pub struct TumPose {
    /// Epoch.
    pub time: GpsTime,
    /// Position in the net frame (m).
    pub pos_m: [f64; 3],
    /// Yaw (rad, counter-clockwise from east).
    pub yaw_rad: f64,
}

fn poses<'a>(
    items: impl Iterator<Item = (GpsTime, [f64; 3], [f64; 2], Option<&'a str>)> + 'a,
    map: &RoadMap,
) -> impl Iterator<Item = TumPose> + 'a {
    let mut yaw = PoseYaw::new(&OutputMap::new(map));
    items.map(move |(time, pos_m, vel, lane)| TumPose {
        time,
        pos_m,
        yaw_rad: yaw.next(pos_m, vel, lane),
    })
}

/// Poses of one vehicle's estimates (in the order given) on `map`.
pub fn tum_from_estimates<'a>(
    estimates: impl IntoIterator<Item = &'a VehicleEstimate>,
    map: &RoadMap,
) -> Vec<TumPose> {
    poses(
        estimates
            .into_iter()
            .map(|e| (e.time, e.pos_m, e.vel_mps, e.lane.as_deref())),
        map,
    )
    .collect()
}

/// Poses of one vehicle's true samples (in the order given) on `map`.
pub fn tum_from_truth<'a>(
    samples: impl IntoIterator<Item = &'a TruthSample>,
    map: &RoadMap,
) -> Vec<TumPose> {
    poses(
        samples
            .into_iter()
            .map(|s| (s.time, s.pos_m, s.vel_mps, s.lane.as_deref())),
        map,
    )
    .collect()
}

/// Formats poses as TUM lines into any writer.
pub fn format_tum<W: Write>(w: &mut W, poses: &[TumPose]) -> std::io::Result<()> {
    for p in poses {
        format_tum_pose(w, p)?;
    }
    Ok(())
}

/// Formats one pose as a TUM line.
pub fn format_tum_pose<W: Write>(w: &mut W, p: &TumPose) -> std::io::Result<()> {
    let q = yaw_quaternion(p.yaw_rad);
    writeln!(
        w,
        "{} {} {} {} {} {} {} {}",
        super::csv::utc_seconds_text(&p.time),
        p.pos_m[0],
        p.pos_m[1],
        p.pos_m[2],
        q[0],
        q[1],
        q[2],
        q[3]
    )
}

/// The refusal of a non-finite pose for the file `path`.
pub(crate) fn check_pose_finite(path: &Path, p: &TumPose) -> Result<(), OutputError> {
    if p.pos_m.iter().all(|v| v.is_finite()) && p.yaw_rad.is_finite() {
        return Ok(());
    }
    Err(OutputError::NonFinite {
        path: path.to_path_buf(),
        vehicle: String::new(),
        week: p.time.week,
        tow_s: p.time.tow_s,
        what: "pose",
    })
}

/// Writes a TUM file atomically; non-finite values are refused.
pub fn write_tum(path: &Path, poses: &[TumPose]) -> Result<(), OutputError> {
    for p in poses {
        check_pose_finite(path, p)?;
    }
    let io = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    super::ensure_parent(path)?;
    let mut f = crate::util::AtomicFile::create(path).map_err(io)?;
    format_tum(&mut f, poses).map_err(io)?;
    f.commit().map_err(io)
}

/// One TUM file written pose by pose (atomically: complete at [`TumWriter::finish`]).
pub struct TumWriter {
    path: std::path::PathBuf,
    file: crate::util::AtomicFile,
    yaw: PoseYaw,
}

impl TumWriter {
    /// Creates `path` (under a temporary name until finished); yaws on `map`.
    pub fn create(path: &Path, map: &std::sync::Arc<OutputMap>) -> Result<TumWriter, OutputError> {
        super::ensure_parent(path)?;
        let file = crate::util::AtomicFile::create(path).map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(TumWriter {
            path: path.to_path_buf(),
            file,
            yaw: PoseYaw::new(map),
        })
    }

    /// Writes the next pose: at `pos_m` with velocity `vel_mps` on `lane` (for the yaw).
    pub fn write(
        &mut self,
        time: GpsTime,
        pos_m: [f64; 3],
        vel_mps: [f64; 2],
        lane: Option<&str>,
    ) -> Result<(), OutputError> {
        let p = TumPose {
            time,
            pos_m,
            yaw_rad: self.yaw.next(pos_m, vel_mps, lane),
        };
        check_pose_finite(&self.path, &p)?;
        format_tum_pose(&mut self.file, &p).map_err(|source| OutputError::Io {
            path: self.path.clone(),
            source,
        })
    }

    /// Completes the file; returns its path.
    pub fn finish(self) -> Result<std::path::PathBuf, OutputError> {
        let path = self.path;
        self.file.commit().map_err(|source| OutputError::Io {
            path: path.clone(),
            source,
        })?;
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_follows_velocity_and_holds_when_standing() {
        let s = |vx: f64, vy: f64, k: f64| TruthSample {
            vehicle: "v".into(),
            time: GpsTime::new(2312, 100.0 + k),
            pos_m: [k, 0.0, 1.0],
            lat_lon_h: [0.0; 3],
            vel_mps: [vx, vy],
            lane: None,
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
        };
        let v = [s(0.0, 5.0, 0.0), s(0.0, 0.0, 1.0)];
        let p = tum_from_truth(&v, &RoadMap::default());
        assert!((p[0].yaw_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(p[1].yaw_rad, p[0].yaw_rad);
        let mut out = Vec::new();
        format_tum(&mut out, &p).unwrap();
        let text = String::from_utf8(out).unwrap();
        let first: Vec<f64> = text
            .lines()
            .next()
            .unwrap()
            .split(' ')
            .map(|f| f.parse().unwrap())
            .collect();
        assert_eq!(first.len(), 8);
        // 90 degrees about up: qz = qw = sqrt(1/2).
        assert!(
            (first[6] - 0.5f64.sqrt()).abs() < 1e-12 && (first[7] - 0.5f64.sqrt()).abs() < 1e-12
        );
        // GPS week 2312 + 100 s is 2024-04-28 00:01:40 GPS = 1714262482 s UTC (18 leap seconds).
        assert_eq!(text.split(' ').next().unwrap(), "1714262482.000000000");
    }

    #[test]
    fn vehicle_standing_from_the_start_takes_its_lanes_heading() {
        let lane = |id: &str, shape: Vec<[f64; 2]>| crate::map::Lane {
            id: id.into(),
            edge_id: id.into(),
            function: crate::map::EdgeFunction::Normal,
            index: 0,
            width_m: 3.2,
            speed_mps: 13.9,
            length_m: 100.0,
            shape,
            z_m: vec![],
            allows_vehicles: true,
        };
        let map = RoadMap {
            lanes: vec![
                lane("north_0", vec![[0.0, -50.0], [0.0, 50.0]]),
                lane("west_0", vec![[50.0, 10.0], [-50.0, 10.0]]),
            ],
            ..Default::default()
        };
        let s = |lane: Option<&str>, k: f64, vy: f64| TruthSample {
            vehicle: "v".into(),
            time: GpsTime::new(2312, 100.0 + k),
            pos_m: [0.5, 0.0, 1.0],
            lat_lon_h: [0.0; 3],
            vel_mps: [0.0, vy],
            lane: lane.map(String::from),
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
        };
        let half_pi = std::f64::consts::FRAC_PI_2;
        // Standing from the start on the northbound lane: heading pi/2, not the identity.
        let p = tum_from_truth(&[s(Some("north_0"), 0.0, 0.0), s(None, 1.0, 0.0)], &map);
        assert!((p[0].yaw_rad - half_pi).abs() < 1e-12, "{}", p[0].yaw_rad);
        assert_eq!(p[1].yaw_rad, p[0].yaw_rad);
        // The lane named wins over the nearest one; without a name the nearest lane is used.
        let p = tum_from_truth(&[s(Some("west_0"), 0.0, 0.0)], &map);
        assert!((p[0].yaw_rad - std::f64::consts::PI).abs() < 1e-12);
        let p = tum_from_truth(&[s(None, 0.0, 0.0)], &map);
        assert!((p[0].yaw_rad - half_pi).abs() < 1e-12);
        // Moving: the velocity, even against the lane.
        let p = tum_from_truth(&[s(Some("north_0"), 0.0, -5.0)], &map);
        assert!((p[0].yaw_rad + half_pi).abs() < 1e-12);
    }
}
