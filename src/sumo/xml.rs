//! The text layer shared by the SUMO readers: a quick-xml reader that knows the line and
//! column of every element, and helpers that turn attribute text into numbers with errors that
//! say where and what.
//!
//! Entity declarations in a DOCTYPE are never expanded nor fetched: quick-xml does not read
//! them, and only the five predefined entities are resolved in attribute values.
use super::SumoError;
use quick_xml::events::{BytesStart, Event};
use std::borrow::Cow;
use std::io::{self, BufRead, Read};

/// A line and a byte column, both from 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Pos {
    pub line: u64,
    pub col: u64,
}

/// A `BufRead` that counts the lines of the bytes consumed through it.
pub(crate) struct LineCounter<R> {
    inner: R,
    pos: u64,
    line: u64,
    line_start: u64,
}

impl<R: BufRead> LineCounter<R> {
    fn new(inner: R) -> Self {
        LineCounter {
            inner,
            pos: 0,
            line: 1,
            line_start: 0,
        }
    }
    fn here(&self) -> Pos {
        Pos {
            line: self.line,
            col: self.pos - self.line_start + 1,
        }
    }
}

impl<R: BufRead> Read for LineCounter<R> {
    fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
        let n = {
            let src = self.fill_buf()?;
            let n = src.len().min(out.len());
            out[..n].copy_from_slice(&src[..n]);
            n
        };
        self.consume(n);
        Ok(n)
    }
}

impl<R: BufRead> BufRead for LineCounter<R> {
    fn fill_buf(&mut self) -> io::Result<&[u8]> {
        self.inner.fill_buf()
    }
    fn consume(&mut self, amt: usize) {
        if amt > 0 {
            // The data being consumed is still in the inner buffer: fill_buf returns it
            // without reading.
            if let Ok(b) = self.inner.fill_buf() {
                let b = &b[..amt.min(b.len())];
                if let Some(last) = b.iter().rposition(|&c| c == b'\n') {
                    self.line += b.iter().filter(|&&c| c == b'\n').count() as u64;
                    self.line_start = self.pos + last as u64 + 1;
                }
            }
            self.pos += amt as u64;
        }
        self.inner.consume(amt)
    }
}

/// A pull reader over one XML document that tracks positions.
pub(crate) struct XmlReader<R: BufRead> {
    reader: quick_xml::Reader<LineCounter<R>>,
    /// File name used in errors.
    pub name: String,
    /// Where the event last returned by [`XmlReader::next`] starts.
    pub start: Pos,
}

impl<R: BufRead> XmlReader<R> {
    pub fn new(inner: R, name: &str) -> Self {
        let mut reader = quick_xml::Reader::from_reader(LineCounter::new(inner));
        let c = reader.config_mut();
        c.check_end_names = true;
        c.expand_empty_elements = false;
        XmlReader {
            reader,
            name: name.to_string(),
            start: Pos { line: 1, col: 1 },
        }
    }

    /// The next event; its start position is in `self.start`.
    pub fn next<'b>(&mut self, buf: &'b mut Vec<u8>) -> Result<Event<'b>, SumoError> {
        buf.clear();
        self.start = self.reader.get_ref().here();
        match self.reader.read_event_into(buf) {
            Ok(e) => Ok(e),
            Err(e) => {
                let at = self.reader.get_ref().here();
                let found = match &e {
                    quick_xml::Error::Syntax(s) => format!("{s}"),
                    other => format!("{other}"),
                };
                Err(self.error_at(at, "well-formed XML", found))
            }
        }
    }

    pub fn error_at(
        &self,
        at: Pos,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> SumoError {
        SumoError::Parse {
            file: self.name.clone(),
            line: at.line,
            col: at.col,
            expected: expected.into(),
            found: found.into(),
        }
    }

    /// An error at the start of the current element.
    pub fn error(&self, expected: impl Into<String>, found: impl Into<String>) -> SumoError {
        self.error_at(self.start, expected, found)
    }

    /// The position of byte `offset` of an element's content (the bytes after `<`) whose `<`
    /// is at `self.start`.
    pub fn pos_in_element(&self, content: &[u8], offset: usize) -> Pos {
        let before = &content[..offset.min(content.len())];
        match before.iter().rposition(|&c| c == b'\n') {
            None => Pos {
                line: self.start.line,
                col: self.start.col + 1 + offset as u64,
            },
            Some(last) => Pos {
                line: self.start.line + before.iter().filter(|&&c| c == b'\n').count() as u64,
                col: (offset - last) as u64,
            },
        }
    }
}

/// One attribute of an element, with where its value starts in the element's content.
pub(crate) struct Attr<'a> {
    pub key: &'a str,
    pub value: Cow<'a, str>,
    /// Offset of the value in the element content, when known.
    pub offset: Option<usize>,
}

/// The attributes of an element, decoded (predefined entities only).
pub(crate) fn attributes<'a, 'x, R: BufRead>(
    xml: &'x XmlReader<R>,
    e: &'a BytesStart<'a>,
) -> impl Iterator<Item = Result<Attr<'a>, SumoError>> + use<'a, 'x, R> {
    let content: &'a [u8] = e.as_bytes();
    // Duplicate-attribute checks are off: they cost 7 % of an FCD import, and a duplicate
    // (which SUMO never writes) then simply overrides the earlier value.
    let mut it = e.attributes();
    it.with_checks(false);
    it.map(move |a| {
        let a = a.map_err(|err| xml.error("a well-formed attribute", err.to_string()))?;
        let offset = match &a.value {
            Cow::Borrowed(s) => {
                let d = (s.as_ptr() as usize).wrapping_sub(content.as_ptr() as usize);
                (d <= content.len()).then_some(d)
            }
            Cow::Owned(_) => None,
        };
        let value = if a.value.contains('&') {
            let v = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|err| {
                    xml.error(
                        "only the predefined XML entities (DOCTYPE entity declarations are \
                         never expanded)",
                        err.to_string(),
                    )
                })?;
            Cow::Owned(v.into_owned())
        } else {
            a.value
        };
        let quick_xml::name::QName(key) = a.key;
        Ok(Attr { key, value, offset })
    })
}

/// Helpers to turn attribute text into values with located errors.
pub(crate) struct Elem<'x, 'a, R: BufRead> {
    pub xml: &'x XmlReader<R>,
    pub content: &'a [u8],
    pub name: &'static str,
}

impl<R: BufRead> Elem<'_, '_, R> {
    fn at(&self, a: &Attr<'_>) -> Pos {
        match a.offset {
            Some(o) => self.xml.pos_in_element(self.content, o),
            None => self.xml.start,
        }
    }

    /// A finite number.
    pub fn f64(&self, a: &Attr<'_>) -> Result<f64, SumoError> {
        parse_f64(&a.value).ok_or_else(|| {
            self.xml.error_at(
                self.at(a),
                format!("a number in attribute {} of <{}>", a.key, self.name),
                format!("{:?}", a.value),
            )
        })
    }

    /// A finite number in `lo..=hi`; `what` says what the value is (e.g. "a lane width > 0 m").
    /// The bounds catch absurd values (negative widths, 1e308 coordinates) at their line.
    pub fn f64_in(&self, a: &Attr<'_>, lo: f64, hi: f64, what: &str) -> Result<f64, SumoError> {
        let v = self.f64(a)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.xml.error_at(
                self.at(a),
                format!("{what} in attribute {} of <{}>", a.key, self.name),
                format!("{:?}", a.value),
            ))
        }
    }

    /// A non-negative integer.
    pub fn u32(&self, a: &Attr<'_>) -> Result<u32, SumoError> {
        a.value.trim().parse::<u32>().map_err(|_| {
            self.xml.error_at(
                self.at(a),
                format!(
                    "a non-negative integer in attribute {} of <{}>",
                    a.key, self.name
                ),
                format!("{:?}", a.value),
            )
        })
    }

    /// A list of exactly `N` comma-separated finite numbers (not bounded: SUMO writes
    /// `origBoundary` +-1e10 for nets without a projection).
    pub fn numbers<const N: usize>(&self, a: &Attr<'_>) -> Result<[f64; N], SumoError> {
        let mut out = [0.0; N];
        let mut it = a.value.split(',');
        for o in out.iter_mut() {
            match it.next().and_then(parse_f64) {
                Some(v) => *o = v,
                None => return Err(self.bad_list::<N>(a)),
            }
        }
        if it.next().is_some() {
            return Err(self.bad_list::<N>(a));
        }
        Ok(out)
    }

    /// [`Elem::numbers`] that are net coordinates: each within +-[`MAX_ABS_COORD_M`], as lane
    /// shapes are (a `netOffset` of 1e308 m would otherwise put the whole map nowhere).
    pub fn coordinates<const N: usize>(&self, a: &Attr<'_>) -> Result<[f64; N], SumoError> {
        let v = self.numbers::<N>(a)?;
        if v.iter().all(|c| c.abs() <= MAX_ABS_COORD_M) {
            Ok(v)
        } else {
            Err(self.xml.error_at(
                self.at(a),
                format!(
                    "coordinates within +-{MAX_ABS_COORD_M:e} m in attribute {} of <{}>",
                    a.key, self.name
                ),
                format!("{:?}", a.value),
            ))
        }
    }

    fn bad_list<const N: usize>(&self, a: &Attr<'_>) -> SumoError {
        self.xml.error_at(
            self.at(a),
            format!(
                "{N} comma-separated numbers in attribute {} of <{}>",
                a.key, self.name
            ),
            format!("{:?}", a.value),
        )
    }

    /// A SUMO shape: space-separated `x,y` or `x,y,z` points (2-D and 3-D may mix), at least
    /// `min_points` of them. Returns the points and the z of each (None for 2-D points).
    #[allow(clippy::type_complexity)]
    pub fn shape(
        &self,
        a: &Attr<'_>,
        min_points: usize,
    ) -> Result<(Vec<[f64; 2]>, Vec<Option<f64>>), SumoError> {
        let mut xy = Vec::new();
        let mut z = Vec::new();
        for (i, p) in a.value.split_ascii_whitespace().enumerate() {
            let mut c = p.split(',');
            let x = c.next().and_then(parse_f64);
            let y = c.next().and_then(parse_f64);
            let zz = c.next().map(parse_f64);
            let extra = c.next().is_some();
            let absurd = |v: &Option<f64>| v.is_some_and(|v| v.abs() > MAX_ABS_COORD_M);
            if absurd(&x) || absurd(&y) || zz.is_some_and(|z| absurd(&z)) {
                return Err(self.xml.error_at(
                    self.at(a),
                    format!(
                        "shape coordinates within +-{MAX_ABS_COORD_M:e} m in attribute {} of <{}>",
                        a.key, self.name
                    ),
                    format!("{p:?} as point {}", i + 1),
                ));
            }
            match (x, y, zz, extra) {
                (Some(x), Some(y), None, false) => {
                    xy.push([x, y]);
                    z.push(None);
                }
                (Some(x), Some(y), Some(Some(zv)), false) => {
                    xy.push([x, y]);
                    z.push(Some(zv));
                }
                _ => {
                    return Err(self.xml.error_at(
                        self.at(a),
                        format!(
                            "shape points \"x,y\" or \"x,y,z\" in attribute {} of <{}>",
                            a.key, self.name
                        ),
                        format!("{p:?} as point {}", i + 1),
                    ))
                }
            }
        }
        if xy.len() < min_points {
            return Err(self.xml.error_at(
                self.at(a),
                format!(
                    "at least {min_points} points in attribute {} of <{}>",
                    a.key, self.name
                ),
                format!("{} in {:?}", xy.len(), a.value),
            ));
        }
        Ok((xy, z))
    }

    /// An error for a missing attribute.
    pub fn missing(&self, attr: &str) -> SumoError {
        self.xml.error(
            format!("attribute {attr} on <{}>", self.name),
            "none".to_string(),
        )
    }
}

/// Largest absolute coordinate (m) a SUMO file may hold: net coordinates are a local projection
/// (UTM northings reach 1e7), so anything beyond 1e8 m is an error in the file, and refusing it
/// keeps lengths computed from shapes finite.
pub(crate) const MAX_ABS_COORD_M: f64 = crate::frames::projection::MAX_NET_COORD_M;

/// Parses a finite decimal number (SUMO writes plain decimals; NaN and infinities are refused).
pub(crate) fn parse_f64(s: &str) -> Option<f64> {
    let v: f64 = s.trim().parse().ok()?;
    v.is_finite().then_some(v)
}

/// A printable form of what an event is, for "found ..." messages.
pub(crate) fn describe(e: &Event<'_>) -> String {
    match e {
        Event::Start(s) | Event::Empty(s) => {
            format!("<{}>", s.name().as_ref())
        }
        Event::End(s) => format!("</{}>", s.name().as_ref()),
        Event::Eof => "end of file".into(),
        Event::Text(_) | Event::CData(_) | Event::GeneralRef(_) => "text".into(),
        _ => "markup".into(),
    }
}

/// What a SUMO file holds, told by its root element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A network (`<net>`).
    Net,
    /// A floating-car-data trace (`<fcd-export>`).
    Fcd,
}

/// Tells a network from a trace by the root element; any other root is an error at its line.
pub fn file_kind<R: BufRead>(reader: R, name: &str) -> Result<FileKind, SumoError> {
    let mut xml = XmlReader::new(reader, name);
    let mut buf = Vec::new();
    let expected = "root element <net> or <fcd-export>";
    loop {
        let ev = xml.next(&mut buf)?;
        match &ev {
            Event::Start(s) | Event::Empty(s) => {
                return match s.name().as_ref() {
                    "net" => Ok(FileKind::Net),
                    "fcd-export" => Ok(FileKind::Fcd),
                    _ => Err(xml.error(expected, describe(&ev))),
                }
            }
            Event::Eof => return Err(xml.error(expected, "end of file")),
            Event::Text(t) if !t.trim().is_empty() => return Err(xml.error(expected, "text")),
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_counter_tracks_event_starts() {
        let text = "<?xml version=\"1.0\"?>\n<a>\n  <b x=\"1\"\n     y=\"2\"/>\n</a>\n";
        let mut xml = XmlReader::new(text.as_bytes(), "t.xml");
        let mut buf = Vec::new();
        let mut starts = Vec::new();
        loop {
            let e = xml.next(&mut buf).unwrap();
            match e {
                Event::Eof => break,
                Event::Start(_) | Event::Empty(_) | Event::End(_) => {
                    starts.push((describe(&e), xml.start))
                }
                _ => {}
            }
        }
        assert_eq!(starts[0], ("<a>".into(), Pos { line: 2, col: 1 }));
        assert_eq!(starts[1], ("<b>".into(), Pos { line: 3, col: 3 }));
        assert_eq!(starts[2], ("</a>".into(), Pos { line: 5, col: 1 }));
    }

    #[test]
    fn attribute_positions_cross_lines() {
        let text = "<a>\n  <b x=\"1\"\n     y=\"zz\"/>\n</a>";
        let mut xml = XmlReader::new(text.as_bytes(), "t.xml");
        let mut buf = Vec::new();
        loop {
            let ev = xml.next(&mut buf).unwrap();
            if let Event::Empty(e) = ev {
                let attrs: Vec<_> = attributes(&xml, &e).collect::<Result<_, _>>().unwrap();
                let el = Elem {
                    xml: &xml,
                    content: e.as_bytes(),
                    name: "b",
                };
                assert_eq!(el.f64(&attrs[0]).unwrap(), 1.0);
                let err = el.f64(&attrs[1]).unwrap_err().to_string();
                assert_eq!(
                    err,
                    "t.xml:3:9: expected a number in attribute y of <b>, found \"zz\""
                );
                break;
            }
        }
    }

    #[test]
    fn numbers_refuse_nan_and_inf() {
        assert_eq!(parse_f64(" 1.5"), Some(1.5));
        assert_eq!(parse_f64("NaN"), None);
        assert_eq!(parse_f64("inf"), None);
        assert_eq!(parse_f64("1,5"), None);
    }
}
