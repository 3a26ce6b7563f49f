//! Integration tests: SUMO network and trace import, and `coopnav inspect`.
//!
//! Real networks are read in place (../shared/testdata/sumo-nets and the city networks inside
//! the eclipse-sumo package); generated networks and traces are made in a temporary directory
//! by the virtualenv's netgenerate / netconvert / sumo.
use super::common;
use coopnav::frames::{Geodetic, NetProjection};
use coopnav::map::{EdgeFunction, RoadMap};
use coopnav::sumo::{self, SumoError};
use std::path::{Path, PathBuf};
use std::process::Command;

fn data(name: &str) -> PathBuf {
    common::root().join("tests/data/sumo").join(name)
}

fn tool(venv: &Path, name: &str) -> Command {
    Command::new(venv.join("bin").join(name))
}

/// Runs a SUMO tool and fails the test with its stderr if it fails.
fn run_tool(cmd: &mut Command) {
    let (code, out, err) = common::run(cmd);
    assert_eq!(code, 0, "{cmd:?} failed:\n{out}\n{err}");
}

fn sumo_home(venv: &Path) -> PathBuf {
    let (code, out, err) = common::run(
        tool(venv, "python")
            .arg("-c")
            .arg("import sumo; print(sumo.SUMO_HOME)"),
    );
    assert_eq!(code, 0, "{err}");
    PathBuf::from(out.trim())
}

/// Counts `<TAG ` occurrences in a (possibly gzipped) file: an independent count of what the
/// file holds, by plain text search (comments in SUMO's headers never contain `<lane `).
fn count_tag(path: &Path, tag: &str) -> usize {
    let mut text = String::new();
    std::io::Read::read_to_string(&mut coopnav::util::open_maybe_gz(path).unwrap(), &mut text)
        .unwrap();
    text.matches(&format!("<{tag} ")).count() + text.matches(&format!("<{tag}>")).count()
}

/// Invariants every imported network must satisfy.
fn check_map(path: &Path, map: &RoadMap) {
    let name = path.display();
    assert!(!map.lanes.is_empty(), "{name}: no lanes");
    assert_eq!(
        map.lanes.len(),
        count_tag(path, "lane"),
        "{name}: lane count"
    );
    assert_eq!(
        map.edge_count,
        count_tag(path, "edge"),
        "{name}: edge count"
    );
    for l in &map.lanes {
        assert!(l.shape.len() >= 2, "{name}: {} shape", l.id);
        assert!(
            l.width_m > 0.0 && l.width_m < 30.0,
            "{name}: {} width {}",
            l.id,
            l.width_m
        );
        assert!(l.speed_mps > 0.0, "{name}: {} speed", l.id);
        assert!(l.length_m >= 0.0 && l.length_m.is_finite());
        assert!(l.z_m.is_empty() || l.z_m.len() == l.shape.len());
        assert!(
            l.id.starts_with(&l.edge_id),
            "{name}: lane {} of edge {}",
            l.id,
            l.edge_id
        );
        assert_eq!(
            l.function == EdgeFunction::Internal,
            l.edge_id.starts_with(':')
                && !matches!(
                    l.function,
                    EdgeFunction::Crossing | EdgeFunction::WalkingArea
                ),
            "{name}: {} function {:?}",
            l.id,
            l.function
        );
        if matches!(
            l.function,
            EdgeFunction::Crossing | EdgeFunction::WalkingArea
        ) {
            assert!(!l.allows_vehicles, "{name}: {} is for pedestrians", l.id);
        }
    }
}

/// For projected networks whose origBoundary is in degrees (OSM imports), the geodetic centre
/// of the lanes must lie inside origBoundary: checks the projection and the sign of netOffset.
fn check_geodetic(path: &Path, map: &RoadMap) -> bool {
    let loc = &map.location;
    let ob = loc.orig_boundary;
    let degrees = ob[0].abs() <= 180.0 && ob[2].abs() <= 180.0 && ob[1].abs() <= 90.0;
    if loc.proj_parameter == "!" || !degrees || ob[2] - ob[0] <= 0.0 {
        return false;
    }
    let p = NetProjection::from_location(loc, None).unwrap();
    let s = sumo::NetSummary::of(map, None);
    let b = s.bounds_m;
    let g = p.net_to_geodetic([0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0]);
    assert!(
        g.lon_deg() > ob[0] && g.lon_deg() < ob[2] && g.lat_deg() > ob[1] && g.lat_deg() < ob[3],
        "{}: centre {:.6},{:.6} outside origBoundary {ob:?}",
        path.display(),
        g.lon_deg(),
        g.lat_deg()
    );
    true
}

fn inspect_ok(path: &Path) -> String {
    let (code, out, err) = common::run(common::coopnav().arg("inspect").arg(path));
    assert_eq!(code, 0, "inspect {}: {err}", path.display());
    out
}

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn shared_testdata_networks_import() {
    let td = common::testdata();
    let dir = td.join("sumo-nets");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let map = sumo::read_net(&path).unwrap();
        check_map(&path, &map);
        inspect_ok(&path);
        n += 1;
    }
    assert!(n >= 2);
    let lh = sumo::read_net(&dir.join("sumo-tests_lefthand_v0.27.net.xml")).unwrap();
    assert!(lh.lefthand);
    assert_eq!(lh.version.as_deref(), Some("0.27"));
    let cologne = sumo::read_net(&dir.join("sumo-rl_RESCO_cologne1_v1.9_utm32.net.xml")).unwrap();
    assert!(cologne.location.proj_parameter.contains("+zone=32"));
    assert!(cologne.location.conv_boundary[0] != 0.0 || cologne.location.conv_boundary[1] != 0.0);
    let p = NetProjection::from_location(&cologne.location, None).unwrap();
    let s0 = cologne.lanes[0].shape[0];
    let g = p.net_to_geodetic([s0[0], s0[1], 0.0]);
    // Cologne: about 50.9 N, 6.9 E.
    assert!((g.lat_deg() - 50.93).abs() < 0.1 && (g.lon_deg() - 6.93).abs() < 0.1);
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn sumo_package_city_networks_import_in_place() {
    let venv = common::venv();
    let game = sumo_home(&venv).join("tools/game");
    let mut nets = Vec::new();
    let mut stack = vec![game.clone()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            if p.is_dir() {
                stack.push(p);
            } else if name.ends_with(".net.xml") || name.ends_with(".net.xml.gz") {
                nets.push(p);
            }
        }
    }
    nets.sort();
    assert!(
        nets.len() >= 10,
        "only {} networks in {}",
        nets.len(),
        game.display()
    );
    let mut versions = std::collections::BTreeSet::new();
    let (mut gz, mut projected, mut tmerc, mut ped) = (0, 0, 0, 0);
    let (mut roundabouts, mut traffic_lights) = (0, 0);
    for path in &nets {
        let map = sumo::read_net(path).unwrap_or_else(|e| panic!("{e}"));
        check_map(path, &map);
        if check_geodetic(path, &map) {
            projected += 1;
        }
        if map.location.proj_parameter.contains("+proj=tmerc") {
            tmerc += 1;
            NetProjection::from_location(&map.location, None).unwrap();
        }
        if map
            .lanes
            .iter()
            .any(|l| l.function == EdgeFunction::WalkingArea)
        {
            ped += 1;
        }
        gz += path.extension().is_some_and(|e| e == "gz") as usize;
        roundabouts += (count_tag(path, "roundabout") > 0) as usize;
        traffic_lights += (count_tag(path, "tlLogic") > 0) as usize;
        versions.insert(map.version.clone().unwrap_or_default());
        inspect_ok(path);
    }
    assert!(
        versions.contains("0.13") && versions.contains("1.20"),
        "{versions:?}"
    );
    assert!(gz >= 1 && projected >= 4 && tmerc >= 1 && ped >= 1);
    assert!(roundabouts >= 1 && traffic_lights >= 1);
}

struct Generated {
    _dir: tempfile::TempDir,
    path: PathBuf,
}

fn netgenerate(venv: &Path, name: &str, args: &[&str]) -> Generated {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("{name}.net.xml"));
    run_tool(
        tool(venv, "netgenerate")
            .args(args)
            .arg("--seed")
            .arg("1")
            .arg("-o")
            .arg(&path),
    );
    Generated { _dir: dir, path }
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn netgenerate_modes_import() {
    let venv = common::venv();
    let cases: &[(&str, &[&str])] = &[
        (
            "grid",
            &[
                "--grid",
                "--grid.number",
                "4",
                "--grid.length",
                "150",
                "--default.lanenumber",
                "2",
            ],
        ),
        (
            "spider",
            &[
                "--spider",
                "--spider.arm-number",
                "5",
                "--spider.circle-number",
                "3",
                "--default.lanewidth",
                "2.8",
            ],
        ),
        (
            "random",
            &["--rand", "--rand.iterations", "80", "--tls.guess"],
        ),
        ("lefthand", &["--grid", "--grid.number", "3", "--lefthand"]),
        (
            "wide",
            &["--grid", "--grid.number", "3", "--default.lanewidth", "4.1"],
        ),
        (
            "pedestrian",
            &[
                "--grid",
                "--grid.number",
                "3",
                "--sidewalks.guess",
                "--crossings.guess",
                "--tls.guess",
            ],
        ),
        (
            "roundabout",
            &["--rand", "--rand.iterations", "40", "--roundabouts.guess"],
        ),
    ];
    for (name, args) in cases {
        let g = netgenerate(&venv, name, args);
        let map = sumo::read_net(&g.path).unwrap_or_else(|e| panic!("{name}: {e}"));
        check_map(&g.path, &map);
        let normal = || {
            map.lanes
                .iter()
                .filter(|l| l.function == EdgeFunction::Normal)
        };
        match *name {
            "spider" => assert!(normal().all(|l| (l.width_m - 2.8).abs() < 1e-9)),
            "wide" => assert!(normal().all(|l| (l.width_m - 4.1).abs() < 1e-9)),
            // Width omitted in the file: SUMO's default.
            "grid" => assert!(normal().all(|l| l.width_m == 3.2)),
            "lefthand" => assert!(map.lefthand),
            "pedestrian" => {
                assert!(map
                    .lanes
                    .iter()
                    .any(|l| l.function == EdgeFunction::Crossing));
                assert!(map
                    .lanes
                    .iter()
                    .any(|l| l.function == EdgeFunction::WalkingArea));
                // Sidewalks (lane 0 of normal edges, pedestrians only) are not vehicle lanes.
                assert!(normal().any(|l| !l.allows_vehicles));
                assert!(normal().any(|l| l.allows_vehicles));
            }
            _ => {}
        }
        if *name != "lefthand" {
            assert!(!map.lefthand);
        }
        assert!(map
            .lanes
            .iter()
            .any(|l| l.function == EdgeFunction::Internal));
        inspect_ok(&g.path);
    }
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn netconvert_variants_import() {
    let venv = common::venv();
    let base = netgenerate(
        &venv,
        "base",
        &[
            "--rand",
            "--rand.iterations",
            "60",
            "--lefthand",
            "--tls.guess",
        ],
    );
    let dir = base.path.parent().unwrap();
    let orig = sumo::read_net(&base.path).unwrap();

    // Without junction-internal lanes.
    let noint = dir.join("noint.net.xml");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-s")
            .arg(&base.path)
            .arg("--no-internal-links")
            .arg("-o")
            .arg(&noint),
    );
    let m = sumo::read_net(&noint).unwrap();
    check_map(&noint, &m);
    assert!(m.lanes.iter().all(|l| l.function != EdgeFunction::Internal));
    assert_eq!(
        m.lanes.len(),
        orig.lanes
            .iter()
            .filter(|l| l.function == EdgeFunction::Normal)
            .count()
    );

    // Plain-XML round trip: the rebuilt net has the same normal lanes.
    let prefix = dir.join("plain");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-s")
            .arg(&base.path)
            .arg("--plain-output-prefix")
            .arg(&prefix),
    );
    let rt = dir.join("rt.net.xml");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-c")
            .arg(dir.join("plain.netccfg"))
            .arg("-o")
            .arg(&rt),
    );
    let m = sumo::read_net(&rt).unwrap();
    check_map(&rt, &m);
    assert!(m.lefthand);
    /// netconvert rounds coordinates to 0.01 m on output and recomputes lane geometry.
    const ROUND_TRIP_SHAPE_TOL_M: f64 = 0.05;
    for a in orig
        .lanes
        .iter()
        .filter(|l| l.function == EdgeFunction::Normal)
    {
        let b = m
            .lanes
            .iter()
            .find(|l| l.id == a.id)
            .unwrap_or_else(|| panic!("{} lost", a.id));
        assert_eq!(a.shape.len(), b.shape.len(), "{}", a.id);
        for (p, q) in a.shape.iter().zip(&b.shape) {
            assert!(
                (p[0] - q[0]).hypot(p[1] - q[1]) < ROUND_TRIP_SHAPE_TOL_M,
                "{}",
                a.id
            );
        }
    }

    // Gzip output reads the same.
    let gz = dir.join("base.net.xml.gz");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-s")
            .arg(&base.path)
            .arg("-o")
            .arg(&gz),
    );
    let g = sumo::read_net(&gz).unwrap();
    let plain = dir.join("again.net.xml");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-s")
            .arg(&base.path)
            .arg("-o")
            .arg(&plain),
    );
    assert_eq!(g, sumo::read_net(&plain).unwrap());
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn netconvert_elevation_gives_mixed_2d_3d_shapes() {
    let venv = common::venv();
    let dir = tempfile::tempdir().unwrap();
    let nod = dir.path().join("z.nod.xml");
    let edg = dir.path().join("z.edg.xml");
    std::fs::write(&nod, r#"<nodes><node id="a" x="0" y="0" z="10"/><node id="b" x="100" y="0"/><node id="c" x="100" y="100" z="5"/></nodes>"#).unwrap();
    // The shape's middle point has no z: netconvert writes it 2-D between 3-D points.
    std::fs::write(&edg, r#"<edges><edge id="ab" from="a" to="b" numLanes="2"/><edge id="bc" from="b" to="c"/><edge id="ca" from="c" to="a" shape="100,100,5 50,60 0,0,10"/></edges>"#).unwrap();
    let net = dir.path().join("z.net.xml");
    run_tool(
        tool(&venv, "netconvert")
            .arg("-n")
            .arg(&nod)
            .arg("-e")
            .arg(&edg)
            .arg("-o")
            .arg(&net),
    );
    let m = sumo::read_net(&net).unwrap();
    check_map(&net, &m);
    let ca = m.lanes.iter().find(|l| l.id == "ca_0").unwrap();
    assert_eq!(ca.z_m.len(), 3);
    assert_eq!(ca.z_m[0], Some(5.0));
    assert_eq!(ca.z_m[1], None);
    assert!((ca.z_m[2].unwrap() - 10.0).abs() < 1.0);
    let ab = m.lanes.iter().find(|l| l.id == "ab_0").unwrap();
    assert!(ab.z_m.iter().all(Option::is_some));
    // Direction of travel: ab runs from a (x = 0) to b (x = 100).
    assert!(ab.shape[0][0] < ab.shape[ab.shape.len() - 1][0]);
    let out = inspect_ok(&data("mixed_3d.net.xml"));
    for want in [
        "edges: 2\n",
        "junctions: 1\n",
        "lanes: 3 (3 open to passenger cars, 2 with z)\n",
        "  normal: 2 lanes, 100.0 m\n",
        "  internal: 1 lanes, 5.0 m\n",
        "total lane length: 105.0 m\n",
        "lane bounds: x 5000.00 .. 5055.00 m, y 1998.60 .. 2001.60 m\n",
        "projection: none",
    ] {
        assert!(out.contains(want), "{want:?} not in\n{out}");
    }
    let mixed = sumo::read_net(&data("mixed_3d.net.xml")).unwrap();
    assert_eq!(mixed.lanes[1].z_m, vec![None, Some(11.0), Some(12.0)]);
    assert_eq!(mixed.lanes[1].width_m, 2.75);
    assert!(mixed.lanes[2].z_m.is_empty());
}

/// Known points: SUMO (through the PROJ library) projects lon/lat nodes with a UTM proj string;
/// coopnav must put the same geodetic points at the same net coordinates.
#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn utm_and_tmerc_match_sumo_projection() {
    let venv = common::venv();
    let dir = tempfile::tempdir().unwrap();
    let nodes = [
        ("a", 10.5268, 52.2689),
        ("b", 10.5401, 52.2799),
        ("c", 10.5187, 52.2855),
    ];
    let mut nod = String::from("<nodes>");
    for (id, lon, lat) in nodes {
        nod += &format!(r#"<node id="{id}" x="{lon}" y="{lat}"/>"#);
    }
    nod += "</nodes>";
    std::fs::write(dir.path().join("n.nod.xml"), nod).unwrap();
    std::fs::write(
        dir.path().join("n.edg.xml"),
        r#"<edges><edge id="ab" from="a" to="b"/><edge id="bc" from="b" to="c"/></edges>"#,
    )
    .unwrap();
    for proj in [
        "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs",
        "+proj=tmerc +lat_0=52.27 +lon_0=10.53 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs",
    ] {
        let net = dir.path().join("n.net.xml");
        run_tool(
            tool(&venv, "netconvert")
                .arg("-n")
                .arg(dir.path().join("n.nod.xml"))
                .arg("-e")
                .arg(dir.path().join("n.edg.xml"))
                .arg("--proj")
                .arg(proj)
                // netOffset 0: only the junction coordinates are rounded.
                .arg("--offset.disable-normalization")
                .arg("-o")
                .arg(&net),
        );
        let map = sumo::read_net(&net).unwrap();
        assert_eq!(map.location.proj_parameter, proj);
        let p = NetProjection::from_location(&map.location, None).unwrap();
        let text = std::fs::read_to_string(&net).unwrap();
        for (id, lon, lat) in nodes {
            let tag = format!(r#"<junction id="{id}" "#);
            let line = text
                .lines()
                .find(|l| l.trim_start().starts_with(&tag))
                .unwrap();
            let attr = |k: &str| -> f64 {
                let s = line.split(&format!(" {k}=\"")).nth(1).unwrap();
                s[..s.find('"').unwrap()].parse().unwrap()
            };
            let xy = p.geodetic_to_net(&Geodetic::from_degrees(lat, lon, 0.0));
            /// netconvert writes coordinates with 2 decimals.
            const NETCONVERT_ROUNDING_M: f64 = 0.006;
            assert!(
                (xy[0] - attr("x")).abs() < NETCONVERT_ROUNDING_M
                    && (xy[1] - attr("y")).abs() < NETCONVERT_ROUNDING_M,
                "{proj} node {id}: coopnav {xy:?}, SUMO {} {}",
                attr("x"),
                attr("y")
            );
        }
    }
}

fn assert_one_line_error(path: &Path, line: u64) {
    let (code, out, err) = common::run(common::coopnav().arg("inspect").arg(path));
    assert_eq!(code, 2, "{}: {out}{err}", path.display());
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let want = format!("coopnav: error: {}:{line}:", path.display());
    assert!(err.starts_with(&want), "want {want}, got {err}");
    assert!(err.contains("expected"), "{err}");
}

#[test]
fn bad_files_give_one_line_errors_with_line_and_exit_2() {
    for (file, line) in [
        ("empty.net.xml", 1),
        ("wrong_root.net.xml", 2),
        ("truncated.net.xml", 9),
        ("bad_coordinate.net.xml", 6),
        ("missing_shape.net.xml", 6),
        ("entity.net.xml", 9),
        ("truncated.fcd.xml", 8),
        ("bad_number.fcd.xml", 4),
    ] {
        assert_one_line_error(&data(file), line);
    }
    // The library gives the same, typed.
    let e = sumo::read_net(&data("bad_coordinate.net.xml")).unwrap_err();
    assert_eq!(e.line(), Some(6));
    assert!(e.to_string().contains("\"12.5,abc\""), "{e}");
    let e = sumo::read_net(&data("wrong_root.net.xml")).unwrap_err();
    assert!(
        e.to_string()
            .ends_with("expected root element <net>, found <routes>"),
        "{e}"
    );
    let e = sumo::read_fcd(&data("bad_number.fcd.xml")).unwrap_err();
    assert!(e.to_string().contains("\"fast\""), "{e}");
    assert!(matches!(
        sumo::read_net(&data("no_such_file.net.xml")),
        Err(SumoError::Io { .. })
    ));
    let (code, _, err) = common::run(
        common::coopnav()
            .arg("inspect")
            .arg(data("no_such_file.net.xml")),
    );
    assert_eq!((code, err.lines().count()), (2, 1), "{err}");
}

#[test]
fn entity_declarations_are_not_expanded() {
    let e = sumo::read_net(&data("entity.net.xml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("never expanded"), "{e}");
    let host = std::fs::read_to_string("/etc/hostname").unwrap_or_default();
    assert!(host.trim().is_empty() || !e.contains(host.trim()), "{e}");
}

/// A real SUMO run: every sample of the trace is checked against the network it ran on.
#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn sumo_trace_imports_and_matches_its_network() {
    let venv = common::venv();
    let g = netgenerate(
        &venv,
        "grid",
        &[
            "--grid",
            "--grid.number",
            "3",
            "--grid.length",
            "120",
            "--default.lanenumber",
            "2",
        ],
    );
    let dir = g.path.parent().unwrap();
    let trips = dir.join("trips.xml");
    run_tool(
        tool(&venv, "python")
            // randomTrips also writes routes.rou.xml into its working directory.
            .current_dir(dir)
            .arg(sumo_home(&venv).join("tools/randomTrips.py"))
            .arg("-n")
            .arg(&g.path)
            .arg("-o")
            .arg(&trips)
            .args(["-e", "60", "-p", "2", "--seed", "5"]),
    );
    let fcd = dir.join("t.fcd.xml");
    run_tool(
        tool(&venv, "sumo")
            .arg("-n")
            .arg(&g.path)
            .arg("-r")
            .arg(&trips)
            .args([
                "--step-length",
                "0.1",
                "-e",
                "90",
                "--no-step-log",
                "--no-warnings",
                "--fcd-output",
            ])
            .arg(&fcd),
    );
    let traj = sumo::read_fcd(&fcd).unwrap();
    // count_tag counts empty `<timestep time=".."/>` elements too.
    assert_eq!(traj.timesteps, count_tag(&fcd, "timestep"));
    let samples: usize = traj.vehicles.iter().map(|v| v.samples.len()).sum();
    assert_eq!(samples, count_tag(&fcd, "vehicle"));
    assert!(traj.vehicles.len() >= 10);
    let map = sumo::read_net(&g.path).unwrap();
    let mut checked = 0;
    for v in &traj.vehicles {
        assert!(v.samples.windows(2).all(|w| w[0].time_s < w[1].time_s));
        for s in &v.samples {
            let lane = &traj.lane_ids[s.lane as usize];
            let l = map.lanes.iter().find(|l| &l.id == lane).unwrap();
            // x,y is the front bumper centre on the lane's centre line (SUMO places vehicles
            // on the centre line; lane changes are instantaneous here).
            let (d, heading) = distance_and_heading(&l.shape, [s.x_m, s.y_m]);
            /// SUMO writes 2 decimals; internal-lane shapes are polylines of arcs.
            const ON_CENTRE_LINE_TOL_M: f64 = 0.05;
            assert!(
                d < ON_CENTRE_LINE_TOL_M,
                "{} at {:?} is {d} m off {lane}",
                v.id,
                (s.x_m, s.y_m)
            );
            /// SUMO's angle is the direction from the vehicle's back to its front: on the
            /// first vehicle length (5 m by default) of a lane the back is still on the previous
            /// lane. One metre of margin.
            const BACK_ON_PREVIOUS_LANE_M: f64 = 6.0;
            let from_start = (s.x_m - l.shape[0][0]).hypot(s.y_m - l.shape[0][1]);
            if l.function == EdgeFunction::Normal && from_start > BACK_ON_PREVIOUS_LANE_M {
                // SUMO's angle: degrees clockwise from north.
                let diff = (heading - s.angle_deg as f64 + 540.0).rem_euclid(360.0) - 180.0;
                assert!(
                    diff.abs() < 1.0,
                    "{} heading {heading} vs angle {}",
                    v.id,
                    s.angle_deg
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000);
    let out = inspect_ok(&fcd);
    assert!(
        out.contains(&format!("vehicles: {}", traj.vehicles.len())),
        "{out}"
    );
    assert!(out.contains("MB/s"), "{out}");

    // The streaming reader sees the same steps as the collected trajectories.
    let steps = sumo::FcdReader::open(&fcd).unwrap().count();
    assert_eq!(steps, traj.timesteps);
}

/// Distance from a point to a polyline and the heading (degrees clockwise from north) of the
/// nearest segment.
fn distance_and_heading(shape: &[[f64; 2]], p: [f64; 2]) -> (f64, f64) {
    let mut best = (f64::INFINITY, 0.0);
    for w in shape.windows(2) {
        let (a, b) = (w[0], w[1]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        if len2 == 0.0 {
            continue;
        }
        let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0);
        let q = [a[0] + t * d[0], a[1] + t * d[1]];
        let dist = (p[0] - q[0]).hypot(p[1] - q[1]);
        if dist < best.0 {
            best = (dist, d[0].atan2(d[1]).to_degrees().rem_euclid(360.0));
        }
    }
    best
}
