//! `tracks.geojson`: a method's tracks for a web map (`--outputs ...,geojson`), one RFC 7946
//! FeatureCollection per results directory, WGS-84 longitude and latitude in degrees (in that
//! order) through the net's projection ([`crate::frames::NetProjection`]).
//!
//! Features, each with a `kind` property:
//! - `lane`: every vehicle lane's centre line (`LineString`; `lane` = its id), first;
//! - `estimate`: one vehicle's estimated track (`LineString`, or `Point` for a single epoch;
//!   `vehicle`, `epochs`, `start_gps_tow_s`, `end_gps_tow_s`), written when the vehicle is done;
//! - `truth`: the same vehicle's true track, right after its estimate, when the run has truth.
//!
//! Positions are written to 1e-7 deg (about 1 cm). Only the vehicles on the road are held in
//! memory; the file is written under a temporary name and renamed at the end.
use super::sink::{Sink, TruthSource};
use super::OutputError;
use crate::estimate::{CommonBiasEstimate, VehicleEstimate};
use crate::frames::NetProjection;
use crate::map::RoadMap;
use crate::util::AtomicFile;
use serde_json::{json, Value};
use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The file's name in a results directory.
pub const TRACKS_GEOJSON: &str = "tracks.geojson";

/// Decimal places of longitude and latitude (deg).
const LON_LAT_DECIMALS: i32 = 7;

fn round(v: f64) -> f64 {
    let k = 10f64.powi(LON_LAT_DECIMALS);
    (v * k).round() / k
}

/// A track as a GeoJSON geometry: a `LineString` of two or more positions, a `Point` of one.
fn geometry(points: &[[f64; 2]]) -> Value {
    if points.len() == 1 {
        json!({"type": "Point", "coordinates": points[0]})
    } else {
        json!({"type": "LineString", "coordinates": points})
    }
}

/// One vehicle's estimated positions so far: (lon, lat) and the first and last epochs.
struct Track {
    points: Vec<[f64; 2]>,
    first_tow_s: f64,
    last_tow_s: f64,
}

/// Writes [`TRACKS_GEOJSON`] as the estimates come.
pub struct GeoJsonSink<'a> {
    path: PathBuf,
    /// The open file, created at the first record (`None` before, and after an error).
    file: Option<AtomicFile>,
    map: &'a RoadMap,
    proj: &'a NetProjection,
    truth: Option<&'a dyn TruthSource>,
    open: HashMap<String, Track>,
    features: usize,
}

impl<'a> GeoJsonSink<'a> {
    /// `tracks.geojson` in `dir` with the lanes of `map`, the estimates through `proj`, and the
    /// truth's tracks from `truth` when given.
    pub fn new(
        dir: &Path,
        map: &'a RoadMap,
        proj: &'a NetProjection,
        truth: Option<&'a dyn TruthSource>,
    ) -> Self {
        GeoJsonSink {
            path: dir.join(TRACKS_GEOJSON),
            file: None,
            map,
            proj,
            truth,
            open: HashMap::new(),
            features: 0,
        }
    }

    fn io(&self) -> impl Fn(std::io::Error) -> OutputError + '_ {
        |source| OutputError::Io {
            path: self.path.clone(),
            source,
        }
    }

    fn lon_lat(&self, net: [f64; 3]) -> [f64; 2] {
        let g = self.proj.net_to_geodetic(net);
        [round(g.lon_deg()), round(g.lat_deg())]
    }

    /// Writes one feature (the collection's head and the lanes before the first).
    fn feature(&mut self, f: &Value) -> Result<(), OutputError> {
        self.start()?;
        let sep = if self.features == 0 { "\n" } else { ",\n" };
        let text = serde_json::to_string(f).expect("feature serialises");
        let file = self.file.as_mut().expect("started");
        write!(file, "{sep}{text}").map_err(|source| OutputError::Io {
            path: self.path.clone(),
            source,
        })?;
        self.features += 1;
        Ok(())
    }

    /// Creates the file with the collection's head and the lane features, once.
    fn start(&mut self) -> Result<(), OutputError> {
        if self.file.is_some() {
            return Ok(());
        }
        super::ensure_parent(&self.path)?;
        let mut f = AtomicFile::create(&self.path).map_err(self.io())?;
        write!(f, "{{\"type\":\"FeatureCollection\",\"features\":[").map_err(self.io())?;
        self.file = Some(f);
        let lanes: Vec<Value> = (self.map.lanes.iter())
            .filter(|l| l.allows_vehicles && l.shape.len() >= 2)
            .map(|l| {
                let pts: Vec<[f64; 2]> = (l.shape.iter().enumerate())
                    .map(|(k, p)| {
                        let z = l.z_m.get(k).copied().flatten().unwrap_or(0.0);
                        self.lon_lat([p[0], p[1], z])
                    })
                    .collect();
                json!({
                    "type": "Feature",
                    "properties": {"kind": "lane", "lane": l.id},
                    "geometry": geometry(&pts)
                })
            })
            .collect();
        for l in &lanes {
            self.feature(l)?;
        }
        Ok(())
    }

    /// Writes a vehicle's estimate feature and, with truth, its truth feature.
    fn close(&mut self, vehicle: &str, t: Track) -> Result<(), OutputError> {
        self.feature(&json!({
            "type": "Feature",
            "properties": {
                "kind": "estimate",
                "vehicle": vehicle,
                "epochs": t.points.len(),
                "start_gps_tow_s": t.first_tow_s,
                "end_gps_tow_s": t.last_tow_s
            },
            "geometry": geometry(&t.points)
        }))?;
        let Some(truth) = self.truth else {
            return Ok(());
        };
        let mut pts = Vec::new();
        let (mut first, mut last) = (None, 0.0);
        for s in truth.samples_of(vehicle) {
            let s = s?;
            pts.push([round(s.lat_lon_h[1]), round(s.lat_lon_h[0])]);
            first.get_or_insert(s.time.tow_s);
            last = s.time.tow_s;
        }
        let Some(first) = first else {
            return Ok(());
        };
        self.feature(&json!({
            "type": "Feature",
            "properties": {
                "kind": "truth",
                "vehicle": vehicle,
                "epochs": pts.len(),
                "start_gps_tow_s": first,
                "end_gps_tow_s": last
            },
            "geometry": geometry(&pts)
        }))
    }
}

impl Sink for GeoJsonSink<'_> {
    fn epoch(
        &mut self,
        estimates: &[VehicleEstimate],
        _biases: &[CommonBiasEstimate],
    ) -> Result<(), OutputError> {
        self.start()?;
        for e in estimates {
            let p = self.lon_lat(e.pos_m);
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(OutputError::NonFinite {
                    path: self.path.clone(),
                    vehicle: e.vehicle.clone(),
                    week: e.time.week,
                    tow_s: e.time.tow_s,
                    what: "longitude or latitude",
                });
            }
            let t = (self.open.entry(e.vehicle.clone())).or_insert_with(|| Track {
                points: Vec::new(),
                first_tow_s: e.time.tow_s,
                last_tow_s: e.time.tow_s,
            });
            t.points.push(p);
            t.last_tow_s = e.time.tow_s;
        }
        Ok(())
    }

    fn vehicle_done(&mut self, vehicle: &str) -> Result<Vec<PathBuf>, OutputError> {
        if let Some(t) = self.open.remove(vehicle) {
            self.close(vehicle, t)?;
        }
        Ok(Vec::new())
    }

    fn finish(mut self: Box<Self>) -> Result<Vec<(Option<String>, PathBuf)>, OutputError> {
        let open: BTreeMap<String, Track> = std::mem::take(&mut self.open).into_iter().collect();
        for (v, t) in open {
            self.close(&v, t)?;
        }
        self.start()?;
        let mut f = self.file.take().expect("started");
        writeln!(f, "\n]}}").map_err(self.io())?;
        f.commit().map_err(self.io())?;
        Ok(vec![(None, self.path.clone())])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Diagnostics;
    use crate::frames::GpsTime;

    /// A FeatureCollection of the lanes, then per vehicle its estimate (a LineString, or a
    /// Point for one epoch), in (longitude, latitude) order near the map's origin.
    #[test]
    fn tracks_are_a_feature_collection_in_lon_lat_order() {
        let map = crate::testkit::one_lane_map(100.0);
        let proj = NetProjection::from_location(&map.location, None).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let mut sink: Box<dyn Sink> = Box::new(GeoJsonSink::new(dir.path(), &map, &proj, None));
        let est = |v: &str, k: usize| VehicleEstimate {
            vehicle: v.into(),
            time: GpsTime::new(2312, 1000.0 + 0.1 * k as f64),
            pos_m: [k as f64, 1.0, 260.0],
            vel_mps: [10.0, 0.0],
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
            cov_xy_m2: [1.0, 0.0, 0.0, 1.0],
            lane: None,
            diag: Diagnostics::default(),
        };
        for k in 0..5 {
            let mut e = vec![est("a", k)];
            if k == 2 {
                e.push(est("b", k));
            }
            sink.epoch(&e, &[]).unwrap();
        }
        sink.vehicle_done("b").unwrap();
        let files = sink.finish().unwrap();
        assert_eq!(files.len(), 1);
        let v: Value = serde_json::from_slice(&std::fs::read(&files[0].1).unwrap()).unwrap();
        assert_eq!(v["type"], "FeatureCollection");
        let f = v["features"].as_array().unwrap();
        let kinds: Vec<&str> = f
            .iter()
            .map(|x| x["properties"]["kind"].as_str().unwrap())
            .collect();
        assert_eq!(kinds, ["lane", "estimate", "estimate"]);
        assert_eq!(f[1]["properties"]["vehicle"], "b");
        assert_eq!(f[1]["geometry"]["type"], "Point");
        assert_eq!(f[2]["geometry"]["type"], "LineString");
        let g = proj.net_to_geodetic([4.0, 1.0, 260.0]);
        let last = &f[2]["geometry"]["coordinates"][4];
        assert!((last[0].as_f64().unwrap() - g.lon_deg()).abs() < 1e-7);
        assert!((last[1].as_f64().unwrap() - g.lat_deg()).abs() < 1e-7);
    }
}
