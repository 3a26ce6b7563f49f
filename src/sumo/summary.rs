//! Summaries of a network and of a trace, as `coopnav inspect` prints them.
use super::Trajectories;
use crate::frames::{Geodetic, NetProjection};
use crate::map::{EdgeFunction, RoadMap};
use std::fmt;

/// Counts and extent of a [`RoadMap`].
#[derive(Debug, Clone, PartialEq)]
pub struct NetSummary {
    /// `<net version>`.
    pub version: Option<String>,
    /// Left-hand traffic.
    pub lefthand: bool,
    /// Edges (all functions).
    pub edges: usize,
    /// Junctions (not internal).
    pub junctions: usize,
    /// Lanes and their total length (m) per edge function, in [`FUNCTIONS`] order.
    pub lanes_by_function: [(usize, f64); 5],
    /// Lanes passenger cars may use.
    pub vehicle_lanes: usize,
    /// Total length of all lanes (m).
    pub total_lane_length_m: f64,
    /// Lanes with z values.
    pub lanes_with_z: usize,
    /// Bounds of all lane shapes: xmin, ymin, xmax, ymax (m); zeros for an empty map.
    pub bounds_m: [f64; 4],
    /// The `<location>` convBoundary.
    pub conv_boundary: [f64; 4],
    /// The `<location>` netOffset.
    pub net_offset_m: [f64; 2],
    /// `projParameter` as written.
    pub proj_parameter: String,
    /// Geodetic position of net (0, 0, 0), or why it could not be computed.
    pub origin: Result<Geodetic, String>,
    /// Geodetic position of the centre of the lane bounds.
    pub centre: Result<Geodetic, String>,
}

/// The edge functions in the order [`NetSummary::lanes_by_function`] uses.
pub const FUNCTIONS: [EdgeFunction; 5] = [
    EdgeFunction::Normal,
    EdgeFunction::Internal,
    EdgeFunction::Connector,
    EdgeFunction::Crossing,
    EdgeFunction::WalkingArea,
];

impl NetSummary {
    /// Summarises a map; `origin` is the configured origin for unprojected nets (`None`: the
    /// documented default, [`crate::frames::DEFAULT_ORIGIN`]).
    pub fn of(map: &RoadMap, origin: Option<Geodetic>) -> Self {
        let mut by = [(0usize, 0.0f64); 5];
        let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        for l in &map.lanes {
            let k = FUNCTIONS.iter().position(|f| *f == l.function).unwrap_or(0);
            by[k].0 += 1;
            by[k].1 += l.length_m;
            for p in &l.shape {
                b[0] = b[0].min(p[0]);
                b[1] = b[1].min(p[1]);
                b[2] = b[2].max(p[0]);
                b[3] = b[3].max(p[1]);
            }
        }
        if !b[0].is_finite() {
            b = [0.0; 4];
        }
        let proj = NetProjection::from_location(&map.location, origin).map_err(|e| e.to_string());
        let at = |p: [f64; 3]| -> Result<Geodetic, String> {
            match &proj {
                Ok(pr) => pr.try_net_to_geodetic(p).map_err(|e| e.to_string()),
                Err(e) => Err(e.clone()),
            }
        };
        NetSummary {
            version: map.version.clone(),
            lefthand: map.lefthand,
            edges: map.edge_count,
            junctions: map.junction_count,
            lanes_by_function: by,
            vehicle_lanes: map.lanes.iter().filter(|l| l.allows_vehicles).count(),
            total_lane_length_m: map.lanes.iter().map(|l| l.length_m).sum(),
            lanes_with_z: map.lanes.iter().filter(|l| !l.z_m.is_empty()).count(),
            bounds_m: b,
            conv_boundary: map.location.conv_boundary,
            net_offset_m: map.location.net_offset_m,
            proj_parameter: map.location.proj_parameter.clone(),
            origin: at([0.0, 0.0, 0.0]),
            centre: at([0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0]),
        }
    }
}

fn geo(g: &Result<Geodetic, String>) -> String {
    match g {
        Ok(g) => format!("{:.7} N, {:.7} E", g.lat_deg(), g.lon_deg()),
        Err(e) => format!("unavailable ({e})"),
    }
}

impl fmt::Display for NetSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "network: SUMO net version {}{}",
            self.version.as_deref().unwrap_or("(none)"),
            if self.lefthand { ", left-hand traffic" } else { "" }
        )?;
        writeln!(f, "edges: {}", self.edges)?;
        writeln!(f, "junctions: {}", self.junctions)?;
        let lanes: usize = self.lanes_by_function.iter().map(|c| c.0).sum();
        writeln!(
            f,
            "lanes: {lanes} ({} open to passenger cars, {} with z)",
            self.vehicle_lanes, self.lanes_with_z
        )?;
        for (func, (n, len)) in FUNCTIONS.iter().zip(self.lanes_by_function) {
            if n > 0 {
                let name = match func {
                    EdgeFunction::Normal => "normal",
                    EdgeFunction::Internal => "internal",
                    EdgeFunction::Connector => "connector",
                    EdgeFunction::Crossing => "crossing",
                    EdgeFunction::WalkingArea => "walkingarea",
                };
                writeln!(f, "  {name}: {n} lanes, {:.1} m", len)?;
            }
        }
        writeln!(f, "total lane length: {:.1} m", self.total_lane_length_m)?;
        let b = self.bounds_m;
        writeln!(
            f,
            "lane bounds: x {:.2} .. {:.2} m, y {:.2} .. {:.2} m",
            b[0], b[2], b[1], b[3]
        )?;
        let c = self.conv_boundary;
        writeln!(
            f,
            "convBoundary: {:.2},{:.2},{:.2},{:.2}; netOffset: {:.2},{:.2}",
            c[0], c[1], c[2], c[3], self.net_offset_m[0], self.net_offset_m[1]
        )?;
        let p = self.proj_parameter.trim();
        if p.is_empty() || p == "!" {
            writeln!(
                f,
                "projection: none (\"!\"): tangent plane at the configured origin"
            )?;
        } else {
            writeln!(f, "projection: {p}")?;
        }
        writeln!(f, "geodetic origin (net 0,0): {}", geo(&self.origin))?;
        writeln!(f, "geodetic centre of lanes: {}", geo(&self.centre))
    }
}

/// Counts and extent of [`Trajectories`].
#[derive(Debug, Clone, PartialEq)]
pub struct TraceSummary {
    /// Vehicles.
    pub vehicles: usize,
    /// `<timestep>` elements (empty ones included).
    pub timesteps: usize,
    /// Vehicle samples.
    pub samples: usize,
    /// First and last sample time (s); `None` without samples.
    pub time_span_s: Option<(f64, f64)>,
    /// Bounds of the samples: xmin, ymin, xmax, ymax (m); zeros without samples.
    pub bounds_m: [f64; 4],
    /// Distinct lanes referenced.
    pub lanes: usize,
    /// Vehicles whose samples carry z.
    pub vehicles_with_z: usize,
    /// Size of the file read (bytes), when known.
    pub file_size_bytes: Option<u64>,
    /// Wall time of the import (s), when measured.
    pub import_s: Option<f64>,
}

impl TraceSummary {
    /// Summarises trajectories (file size and import time are filled in by the caller).
    pub fn of(t: &Trajectories) -> Self {
        let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        let mut span: Option<(f64, f64)> = None;
        let mut samples = 0;
        for v in &t.vehicles {
            samples += v.samples.len();
            if let (Some(first), Some(last)) = (v.samples.first(), v.samples.last()) {
                span = Some(match span {
                    None => (first.time_s, last.time_s),
                    Some((a, z)) => (a.min(first.time_s), z.max(last.time_s)),
                });
            }
            for s in &v.samples {
                b[0] = b[0].min(s.x_m);
                b[1] = b[1].min(s.y_m);
                b[2] = b[2].max(s.x_m);
                b[3] = b[3].max(s.y_m);
            }
        }
        if !b[0].is_finite() {
            b = [0.0; 4];
        }
        TraceSummary {
            vehicles: t.vehicles.len(),
            timesteps: t.timesteps,
            samples,
            time_span_s: span,
            bounds_m: b,
            lanes: t.lane_ids.len(),
            vehicles_with_z: t.vehicles.iter().filter(|v| v.has_z).count(),
            file_size_bytes: None,
            import_s: None,
        }
    }
}

impl fmt::Display for TraceSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "trace: SUMO FCD")?;
        writeln!(
            f,
            "vehicles: {} ({} with z)",
            self.vehicles, self.vehicles_with_z
        )?;
        writeln!(f, "timesteps: {}", self.timesteps)?;
        writeln!(f, "vehicle samples: {}", self.samples)?;
        match self.time_span_s {
            Some((a, z)) => writeln!(f, "time span: {a:.2} .. {z:.2} s ({:.2} s)", z - a)?,
            None => writeln!(f, "time span: none (no vehicle samples)")?,
        }
        let b = self.bounds_m;
        writeln!(
            f,
            "bounds: x {:.2} .. {:.2} m, y {:.2} .. {:.2} m",
            b[0], b[2], b[1], b[3]
        )?;
        writeln!(f, "lanes used: {}", self.lanes)?;
        if let Some(n) = self.file_size_bytes {
            writeln!(f, "file size: {n} bytes ({:.1} MB)", n as f64 / 1e6)?;
            if let Some(s) = self.import_s {
                let rate = if s > 0.0 { n as f64 / 1e6 / s } else { f64::INFINITY };
                writeln!(f, "import: {s:.3} s ({rate:.1} MB/s of file)")?;
            }
        }
        Ok(())
    }
}
