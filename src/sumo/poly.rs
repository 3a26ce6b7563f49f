//! Reader for SUMO polygon files (`.poly.xml`, as `polyconvert` writes them from OSM) into the
//! buildings of [`crate::map::buildings`].
//!
//! A polygon is a building when its `type` is `building` or starts with `building.`
//! (`polyconvert --osm.keep-full-type` writes `building.yes`, `building.retail`, ...); other
//! polygons (land use, parking, ...) and `<poi>`s are skipped. Its height comes from its
//! `<param key="height">` (metres, `12`, `12 m` or `12m`), else `<param
//! key="building:levels">` times the storey height, else the default height
//! ([`PolygonHeights`]); `polyconvert --all-attributes` copies those OSM tags into params.
//! Shapes must be in net coordinates (polyconvert with `--net-file`); a `geo="1"` shape is
//! refused. Errors name the file, line and column.
use super::net::read_location;
use super::xml::{attributes, describe, Elem, XmlReader};
use super::SumoError;
use crate::frames::NetLocation;
use crate::map::buildings::{Building, PolygonHeights};
use quick_xml::events::{BytesStart, Event};
use std::io::BufRead;
use std::path::Path;

/// The buildings of a polygon file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PolyBuildings {
    /// The buildings, in file order.
    pub buildings: Vec<Building>,
    /// The file's `<location>`, when it has one (polyconvert writes the network's).
    pub location: Option<NetLocation>,
    /// Polygons that are not buildings (skipped).
    pub other_polygons: usize,
}

/// Reads the buildings of a polygon file (`.poly.xml`, or gzip-compressed).
pub fn read_buildings(path: &Path, heights: &PolygonHeights) -> Result<PolyBuildings, SumoError> {
    let r = crate::util::open_maybe_gz(path).map_err(|source| SumoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_buildings(r, &path.display().to_string(), heights)
}

/// A building polygon being read: its attributes, and its params once its children are read.
struct Pending {
    building: bool,
    outline: Vec<[f64; 2]>,
    height: Option<f64>,
    levels: Option<f64>,
}

/// Whether a polygon `type` marks a building.
fn is_building(t: &str) -> bool {
    t == "building" || t.starts_with("building.")
}

/// Parses the buildings of a polygon file from any buffered reader; `source_name` names it in
/// errors.
pub fn parse_buildings<R: BufRead>(
    reader: R,
    source_name: &str,
    heights: &PolygonHeights,
) -> Result<PolyBuildings, SumoError> {
    let mut xml = XmlReader::new(reader, source_name);
    let mut buf = Vec::with_capacity(1 << 12);
    let mut out = PolyBuildings::default();
    let mut depth = 0usize;
    let mut seen_root = false;
    let mut root_closed = false;
    let mut poly: Option<(Pending, usize)> = None;
    loop {
        let ev = xml.next(&mut buf)?;
        match &ev {
            Event::Start(e) | Event::Empty(e) => {
                let is_start = matches!(ev, Event::Start(_));
                let name = e.name();
                let name = name.as_ref();
                if !seen_root {
                    if name != "additional" && name != "shapes" {
                        return Err(xml.error("root element <additional>", describe(&ev)));
                    }
                    seen_root = true;
                } else if root_closed {
                    return Err(xml.error("end of file after the root element", describe(&ev)));
                } else if depth == 1 && name == "location" {
                    out.location = Some(read_location(&xml, e)?);
                } else if depth == 1 && name == "poly" {
                    let p = read_poly(&xml, e)?;
                    if is_start {
                        poly = Some((p, depth + 1));
                    } else {
                        finish(p, heights, &mut out);
                    }
                } else if depth == 2 && name == "param" {
                    if let Some((p, _)) = poly.as_mut().filter(|(p, _)| p.building) {
                        read_param(&xml, e, p)?;
                    }
                }
                if is_start {
                    depth += 1;
                } else if depth == 0 {
                    root_closed = true;
                }
            }
            Event::End(_) => {
                if poly.as_ref().is_some_and(|(_, d)| *d == depth) {
                    let (p, _) = poly.take().expect("polygon present");
                    finish(p, heights, &mut out);
                }
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    root_closed = true;
                }
            }
            Event::Eof => {
                if !seen_root {
                    return Err(xml.error("root element <additional>", "end of file"));
                }
                if !root_closed {
                    return Err(xml.error(
                        "the end of the root element (the file is truncated)",
                        "end of file",
                    ));
                }
                break;
            }
            Event::Text(t) if depth == 0 && !t.trim().is_empty() => {
                return Err(xml.error("an element", "text outside the root element"));
            }
            _ => {}
        }
    }
    Ok(out)
}

fn finish(p: Pending, heights: &PolygonHeights, out: &mut PolyBuildings) {
    if p.building {
        out.buildings.push(Building {
            height_m: heights.height_m(p.height, p.levels),
            outline: p.outline,
        });
    } else {
        out.other_polygons += 1;
    }
}

fn read_poly<R: BufRead>(xml: &XmlReader<R>, e: &BytesStart<'_>) -> Result<Pending, SumoError> {
    let el = Elem {
        xml,
        content: e.as_bytes(),
        name: "poly",
    };
    let mut building = false;
    let mut shape = None;
    let mut geo = false;
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "type" => building = is_building(a.value.trim()),
            "geo" => geo = matches!(a.value.trim(), "1" | "true"),
            "shape" => shape = Some(a),
            _ => {}
        }
    }
    let mut p = Pending {
        building,
        outline: Vec::new(),
        height: None,
        levels: None,
    };
    if !building {
        return Ok(p);
    }
    if geo {
        return Err(xml.error(
            "a shape in net coordinates (run polyconvert with --net-file)",
            "geo=\"1\" (longitude, latitude)",
        ));
    }
    let Some(a) = shape else {
        return Err(el.missing("shape"));
    };
    let (mut outline, _) = el.shape(&a, 3)?;
    if outline.len() > 3 && outline.first() == outline.last() {
        outline.pop();
    }
    p.outline = outline;
    Ok(p)
}

/// A positive number, optionally followed by `m` (OSM's `height=12 m`).
fn parse_metres(s: &str) -> Option<f64> {
    let t = s.trim();
    let t = t.strip_suffix('m').unwrap_or(t).trim_end();
    super::xml::parse_f64(t).filter(|v| *v > 0.0)
}

fn read_param<R: BufRead>(
    xml: &XmlReader<R>,
    e: &BytesStart<'_>,
    p: &mut Pending,
) -> Result<(), SumoError> {
    let (mut key, mut value) = (None, None);
    for a in attributes(xml, e) {
        let a = a?;
        match a.key {
            "key" => key = Some(a.value.into_owned()),
            "value" => value = Some(a.value.into_owned()),
            _ => {}
        }
    }
    let (Some(key), Some(value)) = (key, value) else {
        return Ok(());
    };
    match key.as_str() {
        "height" => {
            p.height = Some(parse_metres(&value).ok_or_else(|| {
                xml.error(
                    "a building height > 0 in metres (e.g. \"12\" or \"12 m\") in <param key=\"height\">",
                    format!("{value:?}"),
                )
            })?)
        }
        "building:levels" => {
            p.levels = Some(
                super::xml::parse_f64(&value)
                    .filter(|v| *v > 0.0)
                    .ok_or_else(|| {
                        xml.error(
                            "a number of storeys > 0 in <param key=\"building:levels\">",
                            format!("{value:?}"),
                        )
                    })?,
            )
        }
        _ => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <location netOffset="-402990.32,-5794389.48" convBoundary="0,0,1,1" origBoundary="13,52,13.1,52.1" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>
    <poly id="a" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="0,0 10,0 10,10 0,10 0,0"/>
    <poly id="b" type="landuse.grass" shape="0,0 1,0 1,1"/>
    <poly id="c" type="building" shape="20,0 30,0 30,10">
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="d" type="building.retail" shape="40,0 50,0 50,10">
        <param key="height" value="7.5 m"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poi id="p" type="shop" x="1" y="2"/>
</additional>
"#;

    #[test]
    fn buildings_and_their_heights() {
        let h = PolygonHeights::default();
        let b = parse_buildings(FILE.as_bytes(), "t.poly.xml", &h).unwrap();
        assert_eq!(b.buildings.len(), 3);
        assert_eq!(b.other_polygons, 1);
        assert_eq!(b.buildings[0].outline.len(), 4, "closing point dropped");
        assert_eq!(b.buildings[0].height_m, h.default_height_m);
        assert_eq!(b.buildings[1].height_m, 5.0 * h.storey_m);
        assert_eq!(b.buildings[2].height_m, 7.5, "height before levels");
        assert_eq!(b.location.unwrap().net_offset_m, [-402990.32, -5794389.48]);
    }

    #[test]
    fn errors_name_file_line_and_problem() {
        let h = PolygonHeights::default();
        let err = |text: &str| {
            parse_buildings(text.as_bytes(), "bad.poly.xml", &h)
                .unwrap_err()
                .to_string()
        };
        let e = err(&FILE.replace("\"7.5 m\"", "\"tall\""));
        assert!(e.starts_with("bad.poly.xml:10:"), "{e}");
        assert!(
            e.contains("building height") && e.contains("\"tall\""),
            "{e}"
        );
        let e = err(&FILE.replace(
            "\"5\"/>\n    </poly>\n    <poly id=\"d\"",
            "\"-2\"/>\n    </poly>\n    <poly id=\"d\"",
        ));
        assert!(
            e.starts_with("bad.poly.xml:7:") && e.contains("storeys"),
            "{e}"
        );
        let e = err(&FILE.replace("20,0 30,0 30,10", "20,0 30,0"));
        assert!(
            e.starts_with("bad.poly.xml:6:") && e.contains("at least 3 points"),
            "{e}"
        );
        let e = err(&FILE.replace("10,0 10,10", "10,x 10,10"));
        assert!(
            e.starts_with("bad.poly.xml:4:") && e.contains("shape points"),
            "{e}"
        );
        let e = err(&FILE.replace(
            "type=\"building\" shape",
            "type=\"building\" geo=\"1\" shape",
        ));
        assert!(
            e.starts_with("bad.poly.xml:6:") && e.contains("net coordinates"),
            "{e}"
        );
        let e = err(&FILE.replace("</additional>\n", ""));
        assert!(e.contains("truncated"), "{e}");
        let e = err("<net/>");
        assert!(e.contains("root element <additional>"), "{e}");
        // A non-building's bad shape is not read.
        let ok = FILE.replace("0,0 1,0 1,1", "junk");
        assert_eq!(
            parse_buildings(ok.as_bytes(), "t", &h)
                .unwrap()
                .buildings
                .len(),
            3
        );
        // The file name on I/O errors.
        let e = read_buildings(Path::new("/nonexistent/x.poly.xml"), &h).unwrap_err();
        assert!(e.to_string().contains("/nonexistent/x.poly.xml"), "{e}");
    }
}
