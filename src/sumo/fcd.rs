//! SUMO floating-car-data exports (`--fcd-output`, `.xml` or `.xml.gz`): a streaming reader of
//! timesteps ([`FcdReader`], constant memory whatever the file size) and [`read_fcd`], which
//! collects a whole file into [`Trajectories`].
//!
//! Format: `<fcd-export>` holding `<timestep time="..">` elements, each holding one
//! `<vehicle id x y [z] angle speed [lane] [pos] ...>` per vehicle (other children such as
//! `<person>` and `<container>`, and unknown attributes, are skipped). `x`, `y` are net
//! coordinates of the vehicle's front bumper centre, `angle` degrees clockwise from north.
//! Traces written with `--fcd-output.geo` (longitude/latitude in x/y) are not told apart.
use super::xml::{attributes, describe, Elem, Pos, XmlReader, MAX_ABS_COORD_M};
use super::{FcdSample, SumoError, Trajectories, VehicleTrack, NO_LANE};
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;
use std::io::BufRead;
use std::path::Path;

/// Largest absolute simulation time accepted (s, about 300 years).
const MAX_TIME_S: f64 = 1.0e10;
/// Fastest vehicle speed accepted (m/s); SUMO never writes a negative speed.
const MAX_SPEED_MPS: f64 = 1000.0;
const COORD_RANGE: &str = "a coordinate within +-1e8 m";

/// One `<vehicle>` record of a timestep, as written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FcdVehicle {
    /// `id`.
    pub id: String,
    /// `x`: net x (m).
    pub x_m: f64,
    /// `y`: net y (m).
    pub y_m: f64,
    /// `z` (m), when the trace carries it.
    pub z_m: Option<f64>,
    /// `angle`: degrees clockwise from north.
    pub angle_deg: f64,
    /// `speed` (m/s).
    pub speed_mps: f64,
    /// `lane` id, when written (absent for mesoscopic traces).
    pub lane: Option<String>,
    /// `pos`: position along the lane (m), when written.
    pub pos_m: Option<f64>,
}

/// One `<timestep>`: its time and vehicle records (empty timesteps have none).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FcdTimestep {
    /// `time` (s).
    pub time_s: f64,
    /// The vehicles of the step, in file order.
    pub vehicles: Vec<FcdVehicle>,
}

/// A streaming reader of an FCD file: yields one [`FcdTimestep`] at a time, so memory does not
/// grow with the file.
///
/// ```
/// use coopnav::sumo::FcdReader;
/// let text = r#"<fcd-export>
///   <timestep time="0.00"><vehicle id="v" x="1.0" y="2.0" angle="90.0" speed="3.0" lane="e_0"/></timestep>
///   <timestep time="0.10"/>
/// </fcd-export>"#;
/// let steps: Vec<_> = FcdReader::new(text.as_bytes(), "inline.xml")
///     .collect::<Result<_, _>>()
///     .unwrap();
/// assert_eq!(steps.len(), 2);
/// assert_eq!(steps[0].vehicles[0].lane.as_deref(), Some("e_0"));
/// assert!(steps[1].vehicles.is_empty());
/// ```
pub struct FcdReader<R: BufRead> {
    xml: XmlReader<R>,
    buf: Vec<u8>,
    started: bool,
    finished: bool,
    failed: bool,
    last_time_s: f64,
    /// Where each vehicle record of the current step starts (for duplicate-id errors).
    vehicle_pos: Vec<Pos>,
}

impl FcdReader<Box<dyn BufRead>> {
    /// Opens an FCD file (gzip-compressed when its name ends in `.gz`).
    pub fn open(path: &Path) -> Result<Self, SumoError> {
        let r = crate::util::open_maybe_gz(path).map_err(|source| SumoError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(FcdReader::new(r, &path.display().to_string()))
    }
}

impl<R: BufRead> FcdReader<R> {
    /// A reader over any buffered input; `source_name` names it in errors.
    pub fn new(reader: R, source_name: &str) -> Self {
        FcdReader {
            xml: XmlReader::new(reader, source_name),
            buf: Vec::with_capacity(1 << 12),
            started: false,
            finished: false,
            failed: false,
            last_time_s: f64::NEG_INFINITY,
            vehicle_pos: Vec::new(),
        }
    }

    /// Reads the next timestep into `step` (reusing its allocation). Returns `false` at the end
    /// of the document.
    pub fn read_timestep(&mut self, step: &mut FcdTimestep) -> Result<bool, SumoError> {
        if self.finished || self.failed {
            return Ok(false);
        }
        let r = self.read_inner(step);
        if r.is_err() {
            self.failed = true;
        }
        r
    }

    fn read_inner(&mut self, step: &mut FcdTimestep) -> Result<bool, SumoError> {
        // Find the root, then the next <timestep> (or the root's end).
        loop {
            let ev = self.xml.next(&mut self.buf)?;
            let act = match &ev {
                Event::Start(e) | Event::Empty(e) => {
                    let empty = matches!(ev, Event::Empty(_));
                    let name = e.name();
                    if !self.started {
                        if name.as_ref() != "fcd-export" {
                            return Err(self.xml.error("root element <fcd-export>", describe(&ev)));
                        }
                        self.started = true;
                        if empty {
                            self.finished = true;
                            return Ok(false);
                        }
                        Act::Nothing
                    } else if name.as_ref() == "timestep" {
                        step.time_s = timestep_time(&self.xml, e)?;
                        // Equal times too: a repeated step would give a vehicle two samples
                        // at one time.
                        if step.time_s <= self.last_time_s {
                            return Err(self.xml.error(
                                format!(
                                    "timestep time > {} (the previous one; time must increase)",
                                    self.last_time_s
                                ),
                                format!("{}", step.time_s),
                            ));
                        }
                        self.last_time_s = step.time_s;
                        if empty {
                            step.vehicles.clear();
                            return Ok(true);
                        }
                        Act::ReadVehicles
                    } else if !empty {
                        Act::Skip
                    } else {
                        Act::Nothing
                    }
                }
                Event::End(_) => Act::RootEnd,
                Event::Eof => {
                    let what = if self.started {
                        "</fcd-export> (the file is truncated)"
                    } else {
                        "root element <fcd-export>"
                    };
                    return Err(self.xml.error(what, "end of file"));
                }
                Event::Text(t) => {
                    if !self.started && !t.trim().is_empty() {
                        return Err(self.xml.error("root element <fcd-export>", "text"));
                    }
                    Act::Nothing
                }
                _ => Act::Nothing,
            };
            match act {
                Act::Nothing => {}
                // An unknown child of the root: skip it whole.
                Act::Skip => self.skip_element()?,
                Act::ReadVehicles => {
                    self.read_vehicles(step)?;
                    return Ok(true);
                }
                Act::RootEnd => {
                    self.finished = true;
                    self.expect_eof()?;
                    return Ok(false);
                }
            }
        }
    }

    fn read_vehicles(&mut self, step: &mut FcdTimestep) -> Result<(), SumoError> {
        // Records of the previous step are overwritten in place (their strings reused).
        let mut n = 0;
        self.vehicle_pos.clear();
        loop {
            let ev = self.xml.next(&mut self.buf)?;
            let skip = match &ev {
                Event::Start(e) | Event::Empty(e) => {
                    if e.name().as_ref() == "vehicle" {
                        if n == step.vehicles.len() {
                            step.vehicles.push(FcdVehicle::default());
                        }
                        vehicle(&self.xml, e, &mut step.vehicles[n])?;
                        self.vehicle_pos.push(self.xml.start);
                        n += 1;
                    }
                    matches!(ev, Event::Start(_))
                }
                Event::End(_) => {
                    step.vehicles.truncate(n);
                    return self.check_unique_vehicles(step);
                }
                Event::Eof => {
                    return Err(self
                        .xml
                        .error("</timestep> (the file is truncated)", "end of file"))
                }
                _ => false,
            };
            if skip {
                self.skip_element()?;
            }
        }
    }

    /// A vehicle appears at most once in a step.
    fn check_unique_vehicles(&self, step: &FcdTimestep) -> Result<(), SumoError> {
        if step.vehicles.len() < 2 {
            return Ok(());
        }
        let mut seen: HashMap<&str, usize> = HashMap::with_capacity(step.vehicles.len());
        for (i, v) in step.vehicles.iter().enumerate() {
            if let Some(&first) = seen.get(v.id.as_str()) {
                return Err(self.xml.error_at(
                    self.vehicle_pos[i],
                    format!("each vehicle once in the timestep at time {}", step.time_s),
                    format!(
                        "vehicle {:?} again (first on line {})",
                        v.id, self.vehicle_pos[first].line
                    ),
                ));
            }
            seen.insert(v.id.as_str(), i);
        }
        Ok(())
    }

    /// Skips to the end of the element just opened.
    fn skip_element(&mut self) -> Result<(), SumoError> {
        let mut depth = 1usize;
        while depth > 0 {
            match self.xml.next(&mut self.buf)? {
                Event::Start(_) => depth += 1,
                Event::End(_) => depth -= 1,
                Event::Eof => {
                    return Err(self.xml.error(
                        "the end of the element (the file is truncated)",
                        "end of file",
                    ))
                }
                _ => {}
            }
        }
        Ok(())
    }

    fn expect_eof(&mut self) -> Result<(), SumoError> {
        loop {
            let ev = self.xml.next(&mut self.buf)?;
            match &ev {
                Event::Eof => return Ok(()),
                Event::Start(_) | Event::Empty(_) => {
                    return Err(self
                        .xml
                        .error("end of file after </fcd-export>", describe(&ev)))
                }
                _ => {}
            }
        }
    }
}

impl<R: BufRead> Iterator for FcdReader<R> {
    type Item = Result<FcdTimestep, SumoError>;
    fn next(&mut self) -> Option<Self::Item> {
        let mut step = FcdTimestep::default();
        match self.read_timestep(&mut step) {
            Ok(true) => Some(Ok(step)),
            Ok(false) => None,
            Err(e) => Some(Err(e)),
        }
    }
}

/// What to do after an event of the root's children.
enum Act {
    Nothing,
    Skip,
    ReadVehicles,
    RootEnd,
}

fn timestep_time<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<f64, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "timestep",
    };
    for a in attributes(xml, e) {
        let a = a?;
        if a.key == "time" {
            return el.f64_in(&a, -MAX_TIME_S, MAX_TIME_S, "a time within +-1e10 s");
        }
    }
    Err(el.missing("time"))
}

fn vehicle<R: BufRead>(
    xml: &XmlReader<R>,
    e: &BytesStart<'_>,
    v: &mut FcdVehicle,
) -> Result<(), SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "vehicle",
    };
    v.z_m = None;
    v.pos_m = None;
    let mut lane = false;
    let mut have = [false; 5]; // id x y angle speed
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "id" => {
                v.id.clear();
                v.id.push_str(&a.value);
                have[0] = true;
            }
            "x" => {
                v.x_m = el.f64_in(&a, -MAX_ABS_COORD_M, MAX_ABS_COORD_M, COORD_RANGE)?;
                have[1] = true;
            }
            "y" => {
                v.y_m = el.f64_in(&a, -MAX_ABS_COORD_M, MAX_ABS_COORD_M, COORD_RANGE)?;
                have[2] = true;
            }
            "z" => v.z_m = Some(el.f64_in(&a, -MAX_ABS_COORD_M, MAX_ABS_COORD_M, COORD_RANGE)?),
            "angle" => {
                v.angle_deg = el.f64_in(&a, -360.0, 360.0, "an angle within +-360 degrees")?;
                have[3] = true;
            }
            "speed" => {
                v.speed_mps = el.f64_in(&a, 0.0, MAX_SPEED_MPS, "a speed >= 0 and <= 1000 m/s")?;
                have[4] = true;
            }
            "lane" => {
                let l = v.lane.get_or_insert_with(String::new);
                l.clear();
                l.push_str(&a.value);
                lane = true;
            }
            "pos" => {
                v.pos_m = Some(el.f64_in(&a, -MAX_ABS_COORD_M, MAX_ABS_COORD_M, COORD_RANGE)?)
            }
            // Not used, but a NaN or an impossible value there means a broken file.
            "slope" => {
                el.f64_in(&a, -90.0, 90.0, "a slope within +-90 degrees")?;
            }
            "acceleration" | "odometer" | "posLat" | "speedLat" | "distance" => {
                el.f64(&a)?;
            }
            _ => {}
        }
    }
    if !lane {
        v.lane = None;
    }
    for (ok, name) in have.iter().zip(["id", "x", "y", "angle", "speed"]) {
        if !ok {
            return Err(el.missing(name));
        }
    }
    Ok(())
}

/// Numbers a trace's vehicles (in order of first appearance) and lanes (interned) as
/// [`Trajectories`] does, one record at a time: what [`TrajectoriesBuilder`] and a reader
/// that streams the trace share.
#[derive(Debug, Default)]
pub struct TraceInterner {
    vehicle_index: HashMap<String, usize>,
    vehicle_ids: Vec<String>,
    lane_index: HashMap<String, u32>,
    lane_ids: Vec<String>,
    /// Last lane of each vehicle: most samples repeat it, which saves a hash lookup.
    last_lane: Vec<u32>,
}

impl TraceInterner {
    /// The vehicle index of `v` (whether it is new) and its sample at `time_s`.
    pub fn sample(&mut self, time_s: f64, v: &FcdVehicle) -> (usize, bool, FcdSample) {
        let (vi, new) = match self.vehicle_index.get(v.id.as_str()) {
            Some(&i) => (i, false),
            None => {
                let i = self.vehicle_ids.len();
                self.vehicle_index.insert(v.id.clone(), i);
                self.vehicle_ids.push(v.id.clone());
                self.last_lane.push(NO_LANE);
                (i, true)
            }
        };
        let lane = match v.lane.as_deref() {
            None => NO_LANE,
            Some(l) => {
                let last = self.last_lane[vi];
                if last != NO_LANE && self.lane_ids[last as usize] == l {
                    last
                } else {
                    let li = match self.lane_index.get(l) {
                        Some(&li) => li,
                        None => {
                            let li = self.lane_ids.len() as u32;
                            self.lane_ids.push(l.to_string());
                            self.lane_index.insert(l.to_string(), li);
                            li
                        }
                    };
                    self.last_lane[vi] = li;
                    li
                }
            }
        };
        let s = FcdSample {
            time_s,
            x_m: v.x_m,
            y_m: v.y_m,
            z_m: v.z_m.unwrap_or(0.0) as f32,
            angle_deg: v.angle_deg as f32,
            speed_mps: v.speed_mps as f32,
            lane,
        };
        (vi, new, s)
    }

    /// The lane ids interned so far ([`FcdSample::lane`] indexes them).
    pub fn lane_ids(&self) -> &[String] {
        &self.lane_ids
    }

    /// The vehicle ids in order of first appearance.
    pub fn vehicle_ids(&self) -> &[String] {
        &self.vehicle_ids
    }
}

/// Collects timesteps into [`Trajectories`] (vehicles in order of first appearance, lane ids
/// interned).
#[derive(Debug, Default)]
pub struct TrajectoriesBuilder {
    traj: Trajectories,
    interner: TraceInterner,
}

impl TrajectoriesBuilder {
    /// Adds one timestep.
    pub fn push(&mut self, step: &FcdTimestep) {
        self.traj.timesteps += 1;
        for v in &step.vehicles {
            let (vi, new, sample) = self.interner.sample(step.time_s, v);
            if new {
                self.traj.vehicles.push(VehicleTrack {
                    id: v.id.clone(),
                    has_z: false,
                    samples: Vec::new(),
                });
            }
            let track = &mut self.traj.vehicles[vi];
            track.has_z |= v.z_m.is_some();
            track.samples.push(sample);
        }
    }

    /// The trajectories collected so far.
    pub fn finish(mut self) -> Trajectories {
        for v in &mut self.traj.vehicles {
            v.samples.shrink_to_fit();
        }
        self.traj.lane_ids = self.interner.lane_ids;
        self.traj
    }
}

/// Reads a whole FCD file into [`Trajectories`].
pub fn read_fcd(path: &Path) -> Result<Trajectories, SumoError> {
    collect(FcdReader::open(path)?)
}

/// Parses FCD from any buffered reader; `source_name` names it in errors.
pub fn parse_fcd<R: BufRead>(reader: R, source_name: &str) -> Result<Trajectories, SumoError> {
    collect(FcdReader::new(reader, source_name))
}

fn collect<R: BufRead>(mut r: FcdReader<R>) -> Result<Trajectories, SumoError> {
    let mut b = TrajectoriesBuilder::default();
    let mut step = FcdTimestep::default();
    while r.read_timestep(&mut step)? {
        b.push(&step);
    }
    Ok(b.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FCD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <timestep time="0.00">
        <vehicle id="a" x="1.00" y="2.00" angle="90.00" type="DEFAULT_VEHTYPE" speed="5.00" pos="5.10" lane="e_0" slope="0.00"/>
    </timestep>
    <timestep time="0.10">
        <vehicle id="a" x="1.50" y="2.00" z="3.25" angle="90.00" speed="5.00" lane="e_0" future="1"/>
        <vehicle id="b" x="9.00" y="9.00" angle="0.00" speed="0.00" lane="f_1"/>
        <person id="p" x="0" y="0" angle="0" speed="1"/>
    </timestep>
    <timestep time="0.20"/>
    <timestep time="0.30">
        <vehicle id="b" x="9.00" y="9.50" angle="0.00" speed="5.00"/>
    </timestep>
</fcd-export>
"#;

    #[test]
    fn reads_vehicles_lanes_and_empty_steps() {
        let t = parse_fcd(FCD.as_bytes(), "t.xml").unwrap();
        assert_eq!(t.timesteps, 4);
        assert_eq!(t.vehicles.len(), 2);
        assert_eq!(t.lane_ids, vec!["e_0".to_string(), "f_1".to_string()]);
        let a = &t.vehicles[0];
        assert_eq!(a.id, "a");
        assert!(a.has_z);
        assert_eq!(a.samples.len(), 2);
        assert_eq!(a.samples[1].z_m, 3.25);
        assert_eq!(a.samples[1].lane, 0);
        let b = &t.vehicles[1];
        assert!(!b.has_z);
        assert_eq!(b.samples[0].lane, 1);
        assert_eq!(b.samples[1].lane, NO_LANE);
        assert_eq!(b.samples[1].time_s, 0.3);
    }

    fn err(text: &str) -> String {
        parse_fcd(text.as_bytes(), "bad.xml")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn errors_name_line_and_what() {
        assert_eq!(
            err(""),
            "bad.xml:1:1: expected root element <fcd-export>, found end of file"
        );
        let e = err(&FCD[..FCD.find("<timestep time=\"0.20\"").unwrap()]);
        assert!(
            e.starts_with("bad.xml:11:") && e.contains("truncated"),
            "{e}"
        );
        let e = err(&FCD.replace("x=\"9.00\" y=\"9.50\"", "x=\"9.00\" y=\"north\""));
        assert!(
            e.starts_with("bad.xml:13:37: expected a number in attribute y of <vehicle>"),
            "{e}"
        );
        let e = err(&FCD.replace("time=\"0.30\"", "time=\"0.05\""));
        assert!(e.starts_with("bad.xml:12:"), "{e}");
        let e = err(&FCD.replace(" angle=\"0.00\" speed=\"5.00\"", ""));
        assert!(e.contains("attribute angle"), "{e}");
    }

    #[test]
    fn every_truncation_is_an_error_within_the_file() {
        let end = FCD.rfind("</fcd-export>").unwrap() + "</fcd-export>".len();
        let lines = FCD[..end].lines().count() as u64;
        for cut in 0..end {
            match parse_fcd(&FCD.as_bytes()[..cut], "cut.xml") {
                Ok(_) => panic!("truncated at byte {cut} parsed"),
                Err(e) => {
                    let line = e.line().unwrap();
                    assert!(line >= 1 && line <= lines, "cut {cut}: {e}");
                }
            }
        }
        assert!(parse_fcd(&FCD.as_bytes()[..end], "whole.xml").is_ok());
    }

    #[test]
    fn streaming_equals_collected() {
        let steps: Vec<FcdTimestep> = FcdReader::new(FCD.as_bytes(), "t.xml")
            .collect::<Result<_, _>>()
            .unwrap();
        assert_eq!(steps.len(), 4);
        assert_eq!(steps[1].vehicles.len(), 2, "the person is not a vehicle");
        assert_eq!(steps[1].vehicles[0].z_m, Some(3.25));
    }
}
