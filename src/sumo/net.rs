//! SUMO network files (`.net.xml`, `.net.xml.gz`): a streaming reader into a typed model of
//! the format ([`NetFile`]), and its conversion into a [`RoadMap`].
//!
//! What is read: `<net version lefthand>`, `<location>`, every `<edge>` (normal, internal,
//! connector, crossing, walking area) with its `<lane>`s, and the number of `<junction>`s.
//! Everything else (connections, traffic-light programs, roundabouts, params, ...) and every
//! unknown attribute is skipped. Formats 0.13 to 1.20 (and later) share this subset; very old
//! nets name the speed attribute `maxspeed`, which is accepted too.
use super::xml::{attributes, describe, Elem, XmlReader, MAX_ABS_COORD_M};
use super::SumoError;
use crate::frames::NetLocation;
use crate::map::{EdgeFunction, Lane, RoadMap};
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;
use std::io::BufRead;
use std::path::Path;

/// SUMO's lane width when the `width` attribute is absent (m).
pub const DEFAULT_LANE_WIDTH_M: f64 = 3.2;

/// Widest lane accepted (m): real nets stay below 15 m (a racing track's 9.6 m), so a wider one
/// is an error in the file.
const MAX_LANE_WIDTH_M: f64 = 100.0;
/// Fastest lane speed limit accepted (m/s, 3600 km/h).
const MAX_LANE_SPEED_MPS: f64 = 1000.0;
/// SUMO's POSITION_EPS (m): the shortest lane length it writes.
const SUMO_POSITION_EPS_M: f64 = 0.1;
const SPEED_RANGE: &str = "a speed > 0 and <= 1000 m/s";
// SUMO writes at least 0.10 m (POSITION_EPS) even for a lane whose shape is one point twice.
const LENGTH_RANGE: &str = "a length > 0 and <= 1e8 m";
const WIDTH_RANGE: &str = "a width > 0 and <= 100 m";
const COORD_RANGE: &str = "a coordinate within +-1e8 m";

/// One `<lane>` as written in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct NetLane {
    /// `id` (`EDGE_INDEX`).
    pub id: String,
    /// `index`, if written.
    pub index: Option<u32>,
    /// `speed` (or the old `maxspeed`), m/s.
    pub speed_mps: f64,
    /// `length` (m), if written.
    pub length_m: Option<f64>,
    /// `width` (m), if written.
    pub width_m: Option<f64>,
    /// `allow`: space-separated vehicle classes, if written.
    pub allow: Option<String>,
    /// `disallow`: space-separated vehicle classes, if written.
    pub disallow: Option<String>,
    /// `shape` x, y (m), in the direction of travel.
    pub shape: Vec<[f64; 2]>,
    /// z of each shape point, `None` for 2-D points.
    pub z_m: Vec<Option<f64>>,
}

/// One `<edge>` as written in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct NetEdge {
    /// `id`.
    pub id: String,
    /// `function` (absent = normal).
    pub function: EdgeFunction,
    /// The lanes, in file order.
    pub lanes: Vec<NetLane>,
}

/// The parts of a `.net.xml` file that coopnav uses, 1:1 with the format.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NetFile {
    /// `<net version>`.
    pub version: Option<String>,
    /// `<net lefthand="true">`.
    pub lefthand: bool,
    /// `<location>`.
    pub location: NetLocation,
    /// Every edge.
    pub edges: Vec<NetEdge>,
    /// Number of `<junction>` elements that are not `type="internal"`.
    pub junction_count: usize,
}

/// Reads a network file (`.net.xml`, or gzip-compressed `.net.xml.gz`) into a [`RoadMap`].
pub fn read_net(path: &Path) -> Result<RoadMap, SumoError> {
    let r = crate::util::open_maybe_gz(path).map_err(|source| SumoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_net(r, &path.display().to_string())
}

/// Parses a network from any buffered reader; `source_name` names it in errors.
///
/// ```
/// let net = r#"<net version="1.20">
///   <location netOffset="0.00,0.00" convBoundary="0,0,100,0" origBoundary="0,0,100,0" projParameter="!"/>
///   <edge id="e" from="a" to="b"><lane id="e_0" index="0" speed="13.89" length="100" shape="0,0 100,0"/></edge>
/// </net>"#;
/// let map = coopnav::sumo::parse_net(net.as_bytes(), "inline.net.xml").unwrap();
/// assert_eq!(map.lanes.len(), 1);
/// assert_eq!(map.lanes[0].width_m, 3.2);
/// ```
pub fn parse_net<R: BufRead>(reader: R, source_name: &str) -> Result<RoadMap, SumoError> {
    Ok(parse_net_file(reader, source_name)?.into_road_map())
}

/// Parses a network into the typed model of the format.
pub fn parse_net_file<R: BufRead>(reader: R, source_name: &str) -> Result<NetFile, SumoError> {
    let mut xml = XmlReader::new(reader, source_name);
    let mut buf = Vec::with_capacity(1 << 12);
    let mut net = NetFile::default();
    let mut seen_root = false;
    let mut root_closed = false;
    let mut seen_location = false;
    // Element depth below the document (the root <net> is depth 1).
    let mut depth = 0usize;
    let mut edge: Option<(NetEdge, usize)> = None;
    // Line of each edge and lane id, to refuse a second definition of one.
    let mut edge_lines: HashMap<String, u64> = HashMap::new();
    let mut lane_lines: HashMap<String, u64> = HashMap::new();
    loop {
        let ev = xml.next(&mut buf)?;
        match &ev {
            Event::Start(e) | Event::Empty(e) => {
                let is_start = matches!(ev, Event::Start(_));
                let name = e.name();
                let name = name.as_ref();
                if !seen_root {
                    if name != "net" {
                        return Err(xml.error("root element <net>", describe(&ev)));
                    }
                    seen_root = true;
                    read_net_attrs(&xml, e, &mut net)?;
                } else if root_closed {
                    return Err(xml.error("end of file after </net>", describe(&ev)));
                } else if depth == 1 && name == "location" {
                    net.location = read_location(&xml, e)?;
                    seen_location = true;
                } else if depth == 1 && name == "edge" {
                    let ne = read_edge(&xml, e)?;
                    unique_id(&xml, &mut edge_lines, &ne.id, "edge")?;
                    if is_start {
                        edge = Some((ne, depth + 1));
                    } else {
                        net.edges.push(ne);
                    }
                } else if depth == 1 && name == "junction" {
                    if !read_junction(&xml, e)? {
                        net.junction_count += 1;
                    }
                } else if depth == 1 && name == "connection" {
                    check_connection(&xml, e)?;
                } else if name == "lane" {
                    if let Some((ne, _)) = edge.as_mut() {
                        let lane = read_lane(&xml, e)?;
                        unique_id(&xml, &mut lane_lines, &lane.id, "lane")?;
                        ne.lanes.push(lane);
                    }
                }
                if is_start {
                    depth += 1;
                } else if depth == 0 {
                    root_closed = true;
                }
            }
            Event::End(_) => {
                if let Some((_, d)) = &edge {
                    if *d == depth {
                        let (ne, _) = edge.take().expect("edge present");
                        net.edges.push(ne);
                    }
                }
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    root_closed = true;
                }
            }
            Event::Eof => {
                if !seen_root {
                    return Err(xml.error("root element <net>", "end of file"));
                }
                if !root_closed {
                    return Err(xml.error("</net> (the file is truncated)", "end of file"));
                }
                break;
            }
            Event::Text(t) if depth == 0 && !t.trim().is_empty() => {
                return Err(xml.error("an element", "text outside the root element"));
            }
            _ => {}
        }
    }
    if !seen_location {
        return Err(xml.error("a <location> element in <net>", "none"));
    }
    Ok(net)
}

/// Records the line of an edge or lane id; a second element with the same id is an error at
/// its own line naming the first.
fn unique_id<R: BufRead>(
    xml: &XmlReader<R>,
    seen: &mut HashMap<String, u64>,
    id: &str,
    what: &str,
) -> Result<(), SumoError> {
    if let Some(first) = seen.get(id) {
        return Err(xml.error(
            format!("an id not used by an earlier {what}"),
            format!("{id:?}, already the id of the {what} on line {first}"),
        ));
    }
    seen.insert(id.to_string(), xml.start.line);
    Ok(())
}

fn read_net_attrs<R: BufRead>(
    xml: &XmlReader<R>,
    e: &BytesStart<'_>,
    net: &mut NetFile,
) -> Result<(), SumoError> {
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "version" => net.version = Some(a.value.into_owned()),
            "lefthand" => net.lefthand = matches!(a.value.trim(), "true" | "1"),
            _ => {}
        }
    }
    Ok(())
}

/// Checks a `<junction>`'s geometry (its position and outline must be finite coordinates within
/// the bound of lane shapes, though coopnav uses neither); returns whether it is internal.
fn read_junction<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<bool, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "junction",
    };
    let mut internal = false;
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "type" => internal |= a.value == "internal",
            "x" | "y" | "z" => {
                el.f64_in(&a, -MAX_ABS_COORD_M, MAX_ABS_COORD_M, COORD_RANGE)?;
            }
            "shape" => {
                el.shape(&a, 0)?;
            }
            _ => {}
        }
    }
    Ok(internal)
}

/// Checks a `<connection>`'s lane indices (non-negative integers; coopnav does not use them).
fn check_connection<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<(), SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "connection",
    };
    for a in attributes(xml, e) {
        let a = a?;
        if matches!(a.key, "fromLane" | "toLane") {
            el.u32(&a)?;
        }
    }
    Ok(())
}

pub(crate) fn read_location<R: BufRead>(
    xml: &XmlReader<R>,
    e: &BytesStart<'_>,
) -> Result<NetLocation, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "location",
    };
    let mut loc = NetLocation {
        proj_parameter: "!".into(),
        ..Default::default()
    };
    let mut have_offset = false;
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "netOffset" => {
                loc.net_offset_m = el.coordinates::<2>(&a)?;
                have_offset = true;
            }
            "convBoundary" => loc.conv_boundary = el.coordinates::<4>(&a)?,
            "origBoundary" => loc.orig_boundary = el.numbers::<4>(&a)?,
            "projParameter" => loc.proj_parameter = a.value.trim().to_string(),
            _ => {}
        }
    }
    if !have_offset {
        return Err(el.missing("netOffset"));
    }
    Ok(loc)
}

fn read_edge<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<NetEdge, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "edge",
    };
    let mut id = None;
    let mut function = EdgeFunction::Normal;
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "id" => id = Some(a.value.into_owned()),
            "function" => {
                function = match a.value.trim() {
                    "" | "normal" => EdgeFunction::Normal,
                    "internal" => EdgeFunction::Internal,
                    "connector" => EdgeFunction::Connector,
                    "crossing" => EdgeFunction::Crossing,
                    "walkingarea" => EdgeFunction::WalkingArea,
                    other => {
                        return Err(xml.error(
                            "function normal, internal, connector, crossing or walkingarea",
                            format!("{other:?}"),
                        ))
                    }
                }
            }
            _ => {}
        }
    }
    let id = id.ok_or_else(|| el.missing("id"))?;
    Ok(NetEdge {
        id,
        function,
        lanes: Vec::new(),
    })
}

fn read_lane<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<NetLane, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "lane",
    };
    let mut lane = NetLane {
        id: String::new(),
        index: None,
        speed_mps: f64::NAN,
        length_m: None,
        width_m: None,
        allow: None,
        disallow: None,
        shape: Vec::new(),
        z_m: Vec::new(),
    };
    let (mut have_id, mut have_speed, mut have_shape) = (false, false, false);
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "id" => {
                lane.id = a.value.into_owned();
                have_id = true;
            }
            "index" => lane.index = Some(el.u32(&a)?),
            "speed" | "maxspeed" | "maxSpeed" => {
                lane.speed_mps =
                    el.f64_in(&a, f64::MIN_POSITIVE, MAX_LANE_SPEED_MPS, SPEED_RANGE)?;
                have_speed = true;
            }
            "length" => {
                lane.length_m =
                    Some(el.f64_in(&a, f64::MIN_POSITIVE, MAX_ABS_COORD_M, LENGTH_RANGE)?)
            }
            "width" => {
                lane.width_m =
                    Some(el.f64_in(&a, f64::MIN_POSITIVE, MAX_LANE_WIDTH_M, WIDTH_RANGE)?)
            }
            "allow" => lane.allow = Some(a.value.into_owned()),
            "disallow" => lane.disallow = Some(a.value.into_owned()),
            "shape" => {
                let (xy, z) = el.shape(&a, 2)?;
                lane.shape = xy;
                lane.z_m = z;
                have_shape = true;
            }
            _ => {}
        }
    }
    if !have_id {
        return Err(el.missing("id"));
    }
    if !have_shape {
        return Err(el.missing("shape"));
    }
    if !have_speed {
        return Err(el.missing("speed"));
    }
    Ok(lane)
}

/// Whether an `allow` / `disallow` pair lets passenger cars use a lane. SUMO's rule: `allow`,
/// when present, lists the permitted classes; otherwise `disallow` lists the forbidden ones.
/// `all` stands for every class; very old nets call passenger cars `private` too.
pub fn allows_passenger(allow: Option<&str>, disallow: Option<&str>) -> bool {
    let names_car = |list: &str| {
        list.split_ascii_whitespace()
            .any(|c| matches!(c, "passenger" | "all" | "private"))
    };
    match (allow, disallow) {
        (Some(a), _) => names_car(a),
        (None, Some(d)) => !names_car(d),
        (None, None) => true,
    }
}

impl NetFile {
    /// Converts the file's model into coopnav's road map.
    pub fn into_road_map(self) -> RoadMap {
        let edge_count = self.edges.len();
        let mut lanes = Vec::with_capacity(self.edges.iter().map(|e| e.lanes.len()).sum());
        for edge in self.edges {
            for (pos, l) in edge.lanes.into_iter().enumerate() {
                let index = l.index.unwrap_or_else(|| {
                    l.id.rsplit('_')
                        .next()
                        .and_then(|s| s.parse().ok())
                        .unwrap_or(pos as u32)
                });
                let pedestrian = matches!(
                    edge.function,
                    EdgeFunction::Crossing | EdgeFunction::WalkingArea
                );
                // Without `length`, the shape's; SUMO never has a lane shorter than
                // POSITION_EPS, even one whose shape is a single point twice.
                let length_m = l
                    .length_m
                    .unwrap_or_else(|| polyline_length(&l.shape).max(SUMO_POSITION_EPS_M));
                let z_m = if l.z_m.iter().any(Option::is_some) {
                    l.z_m
                } else {
                    Vec::new()
                };
                lanes.push(Lane {
                    allows_vehicles: !pedestrian
                        && allows_passenger(l.allow.as_deref(), l.disallow.as_deref()),
                    id: l.id,
                    edge_id: edge.id.clone(),
                    function: edge.function,
                    index,
                    width_m: l.width_m.unwrap_or(DEFAULT_LANE_WIDTH_M),
                    speed_mps: l.speed_mps,
                    length_m,
                    shape: l.shape,
                    z_m,
                });
            }
        }
        RoadMap {
            location: self.location,
            lanes,
            lefthand: self.lefthand,
            version: self.version,
            edge_count,
            junction_count: self.junction_count,
        }
    }
}

fn polyline_length(shape: &[[f64; 2]]) -> f64 {
    shape
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    const NET: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE net [ <!ENTITY boom "boom"> ]>
<net version="1.20" lefthand="true" future="x">
    <location netOffset="10.00,-5.00" convBoundary="0.00,0.00,100.00,50.00" origBoundary="0,0,1,1" projParameter="!"/>
    <type id="t"/>
    <edge id=":j_0" function="internal">
        <lane id=":j_0_0" index="0" speed="8.00" length="3.00" shape="0.00,0.00,1.5 3.00,0.00"/>
    </edge>
    <edge id="a&amp;b" from="x" to="y" priority="1">
        <param key="k" value="v"/>
        <lane id="a&amp;b_0" index="0" disallow="pedestrian" speed="13.89" length="100.00" width="3.50" shape="0,0 100,0">
            <param key="k" value="v"/>
        </lane>
        <lane id="a&amp;b_1" index="1" allow="pedestrian bicycle" speed="13.89" length="100.00" shape="0,3 100,3"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.00" width="2.00" shape="0,0 1,0 1,1"/>
    </edge>
    <junction id="x" type="priority" x="0" y="0"/>
    <junction id=":j_0_0" type="internal" x="0" y="0"/>
    <unknownThing><deep a="1"/></unknownThing>
    <roundabout nodes="x y" edges="a"/>
</net>
"#;

    #[test]
    fn reads_lanes_of_every_function() {
        let m = parse_net(NET.as_bytes(), "t.net.xml").unwrap();
        assert_eq!(m.version.as_deref(), Some("1.20"));
        assert!(m.lefthand);
        assert_eq!(m.location.net_offset_m, [10.0, -5.0]);
        assert_eq!(m.location.conv_boundary, [0.0, 0.0, 100.0, 50.0]);
        assert_eq!(m.edge_count, 3);
        assert_eq!(m.junction_count, 1);
        assert_eq!(m.lanes.len(), 4);
        let l = &m.lanes[0];
        assert_eq!(l.function, EdgeFunction::Internal);
        assert_eq!(l.z_m, vec![Some(1.5), None]);
        assert_eq!(l.width_m, DEFAULT_LANE_WIDTH_M);
        let l = &m.lanes[1];
        assert_eq!(
            (l.id.as_str(), l.edge_id.as_str(), l.index),
            ("a&b_0", "a&b", 0)
        );
        assert_eq!(l.width_m, 3.5);
        assert!(l.allows_vehicles && l.z_m.is_empty());
        assert!(!m.lanes[2].allows_vehicles, "pedestrian/bicycle lane");
        assert!(!m.lanes[3].allows_vehicles, "walking area");
        assert_eq!(m.lanes[3].function, EdgeFunction::WalkingArea);
    }

    fn err(text: &str) -> String {
        parse_net(text.as_bytes(), "bad.net.xml")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn errors_name_line_and_what() {
        let e = err("");
        assert_eq!(
            e,
            "bad.net.xml:1:1: expected root element <net>, found end of file"
        );
        let e = err("<?xml version=\"1.0\"?>\n<routes>\n</routes>\n");
        assert_eq!(
            e,
            "bad.net.xml:2:1: expected root element <net>, found <routes>"
        );
        let trunc = &NET[..NET.find("<junction").unwrap()];
        let e = err(trunc);
        assert!(e.starts_with("bad.net.xml:19:"), "{e}");
        assert!(e.contains("truncated"), "{e}");
        let e = err(&NET.replace("100,3", "1OO,3"));
        assert!(e.starts_with("bad.net.xml:14:"), "{e}");
        assert!(e.contains("shape points"), "{e}");
        let e = err(&NET.replace(" shape=\"0,3 100,3\"", ""));
        assert!(
            e.starts_with("bad.net.xml:14:9: expected attribute shape on <lane>"),
            "{e}"
        );
        let e = err(&NET.replace(
            "</edge>\n    <edge id=\":c_w0\"",
            "</edg>\n    <edge id=\":c_w0\"",
        ));
        assert!(e.starts_with("bad.net.xml:15:"), "{e}");
        let e = err(&NET.replace("netOffset=\"10.00,-5.00\"", "netOffset=\"10.00\""));
        assert!(e.starts_with("bad.net.xml:4:"), "{e}");
    }

    #[test]
    fn every_truncation_is_an_error_within_the_file() {
        let end = NET.rfind("</net>").unwrap() + "</net>".len();
        let lines = NET[..end].lines().count() as u64;
        for cut in 0..end {
            match parse_net(&NET.as_bytes()[..cut], "cut.net.xml") {
                Ok(_) => panic!("truncated at byte {cut} parsed"),
                Err(e) => {
                    let line = e.line().unwrap();
                    assert!(line >= 1 && line <= lines, "cut {cut}: {e}");
                    assert!(!e.to_string().contains('\n'), "cut {cut}: {e}");
                }
            }
        }
        assert!(parse_net(&NET.as_bytes()[..end], "whole.net.xml").is_ok());
    }

    #[test]
    fn byte_order_mark_and_crlf_are_accepted() {
        let text = format!("\u{feff}{}", NET.replace('\n', "\r\n"));
        let m = parse_net(text.as_bytes(), "bom.net.xml").unwrap();
        assert_eq!(m.lanes.len(), 4);
        let e = parse_net(text.replace("100,3", "1OO,3").as_bytes(), "bom.net.xml").unwrap_err();
        assert_eq!(e.line(), Some(14), "{e}");
    }

    #[test]
    fn entities_are_not_expanded() {
        let text = NET.replace("id=\"x\" type", "id=\"&boom;\" type");
        let e = err(&text);
        assert!(e.contains("bad.net.xml:19:"), "{e}");
    }

    #[test]
    fn passenger_rules() {
        assert!(allows_passenger(None, None));
        assert!(allows_passenger(None, Some("pedestrian bicycle")));
        assert!(!allows_passenger(None, Some("all")));
        assert!(!allows_passenger(Some("bus taxi"), None));
        assert!(allows_passenger(Some("passenger"), Some("passenger")));
        assert!(!allows_passenger(None, Some("passenger bus")));
    }
}
