//! The corpus of bad inputs (issue 6, section 1): every file in `tests/data/bad/` is fed to the
//! real binary and must give exit code 2 and exactly one line on stderr that names the file, the line
//! where there is one, and what was wrong; never a panic or a backtrace, never an output file
//! (`--out`) left behind, never a hang (each run has a time limit). `tests/data/bad/README.md`
//! says what each file holds.
use super::common;
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest a run on a small bad file may take: these files are at most a few KB, so anything
/// near this limit means a reader loops or expands something it must not (billion laughs).
const RUN_LIMIT: Duration = Duration::from_secs(30);

fn bad(name: &str) -> PathBuf {
    common::root().join("tests/data/bad").join(name)
}

fn rinex(name: &str) -> PathBuf {
    common::root().join("tests/data/rinex").join(name)
}

/// How a case is run.
#[derive(Clone, Copy)]
enum Run {
    /// `coopnav inspect FILE` (networks and FCD traces).
    Inspect,
    /// `coopnav spp FILE nav_ok.rnx --out DIR/out.csv` (the file is the observation file).
    SppObs,
    /// `coopnav spp obs_ok.rnx FILE --out DIR/out.csv` (the file is the navigation file).
    SppNav,
}

/// One bad file, how to run it, the line the error must name (if the problem has one) and a
/// piece of the message that says what was wrong.
struct Case {
    file: &'static str,
    run: Run,
    line: Option<u32>,
    what: &'static str,
}

const fn case(file: &'static str, run: Run, line: Option<u32>, what: &'static str) -> Case {
    Case {
        file,
        run,
        line,
        what,
    }
}

use Run::{Inspect, SppNav, SppObs};

const CASES: &[Case] = &[
    // SUMO networks.
    case("net_empty.net.xml", Inspect, Some(1), "found end of file"),
    case(
        "net_truncated.net.xml",
        Inspect,
        Some(6),
        "not found before end of input",
    ),
    case("net_wrong_root.net.xml", Inspect, Some(2), "found <routes>"),
    case("net_binary_garbage.net.xml", Inspect, Some(1), "UTF-8"),
    case("net_non_utf8.net.xml", Inspect, Some(4), "UTF-8"),
    case(
        "net_external_entity.net.xml",
        Inspect,
        Some(7),
        "never expanded",
    ),
    case(
        "net_billion_laughs.net.xml",
        Inspect,
        Some(17),
        "never expanded",
    ),
    case(
        "net_nan_shape.net.xml",
        Inspect,
        Some(5),
        "\"NaN,-1.60\" as point 2",
    ),
    case(
        "net_huge_coordinate.net.xml",
        Inspect,
        Some(5),
        "shape coordinates within",
    ),
    case(
        "net_inf_length.net.xml",
        Inspect,
        Some(5),
        "attribute length of <lane>, found \"inf\"",
    ),
    case(
        "net_negative_width.net.xml",
        Inspect,
        Some(5),
        "a width > 0",
    ),
    case("net_zero_length.net.xml", Inspect, Some(5), "a length > 0"),
    case(
        "net_negative_speed.net.xml",
        Inspect,
        Some(5),
        "a speed > 0",
    ),
    case(
        "net_duplicate_lane.net.xml",
        Inspect,
        Some(6),
        "\"e_0\", already the id of the lane on line 5",
    ),
    case(
        "net_duplicate_edge.net.xml",
        Inspect,
        Some(7),
        "\"e\", already the id of the edge on line 4",
    ),
    case(
        "net_missing_location.net.xml",
        Inspect,
        None,
        "a <location> element",
    ),
    case(
        "net_overflow_offset.net.xml",
        Inspect,
        Some(3),
        "netOffset of <location>, found \"0.00,1e309\"",
    ),
    // SUMO FCD traces.
    case("fcd_empty.fcd.xml", Inspect, Some(1), "found end of file"),
    case(
        "fcd_truncated.fcd.xml",
        Inspect,
        Some(7),
        "not found before end of input",
    ),
    case("fcd_wrong_root.fcd.xml", Inspect, Some(2), "found <routes>"),
    case(
        "fcd_binary_garbage.fcd.xml",
        Inspect,
        Some(1),
        "root element",
    ),
    case(
        "fcd_time_backwards.fcd.xml",
        Inspect,
        Some(9),
        "time must increase), found 0.05",
    ),
    case(
        "fcd_repeated_time.fcd.xml",
        Inspect,
        Some(9),
        "time must increase), found 0.1",
    ),
    case(
        "fcd_duplicate_vehicle.fcd.xml",
        Inspect,
        Some(6),
        "vehicle \"a\" again (first on line 4)",
    ),
    case(
        "fcd_nan_x.fcd.xml",
        Inspect,
        Some(4),
        "attribute x of <vehicle>, found \"NaN\"",
    ),
    case(
        "fcd_huge_angle.fcd.xml",
        Inspect,
        Some(4),
        "an angle within",
    ),
    case(
        "fcd_negative_speed.fcd.xml",
        Inspect,
        Some(4),
        "a speed >= 0",
    ),
    case(
        "fcd_missing_speed.fcd.xml",
        Inspect,
        Some(4),
        "attribute speed on <vehicle>",
    ),
    case(
        "fcd_overflow_time.fcd.xml",
        Inspect,
        Some(3),
        "found \"1e400\"",
    ),
    case(
        "fcd_not_gzip.fcd.xml.gz",
        Inspect,
        None,
        "invalid gzip header",
    ),
    case(
        "fcd_truncated_gzip.fcd.xml.gz",
        Inspect,
        None,
        "incomplete deflate stream",
    ),
    // RINEX observation files.
    case("obs_empty.rnx", SppObs, Some(1), "found end of file"),
    case(
        "obs_binary_garbage.rnx",
        SppObs,
        Some(1),
        "RINEX VERSION / TYPE",
    ),
    case(
        "obs_unknown_version.rnx",
        SppObs,
        Some(1),
        "found version 4.02",
    ),
    case("obs_is_nav.rnx", SppObs, Some(1), "file type 'O'"),
    case(
        "obs_no_end_of_header.rnx",
        SppObs,
        Some(7),
        "'END OF HEADER', found end of file",
    ),
    case(
        "obs_free_format.rnx",
        SppObs,
        Some(9),
        "an observation value (F14.3)",
    ),
    case("obs_bad_minute.rnx", SppObs, Some(11), "minute (an integer"),
    case("obs_bad_month.rnx", SppObs, Some(8), "a valid epoch"),
    case(
        "obs_missing_sats.rnx",
        SppObs,
        Some(11),
        "3 satellite records",
    ),
    case(
        "obs_out_of_order.rnx",
        SppObs,
        Some(14),
        "an epoch 15.000 s before it",
    ),
    case(
        "obs_duplicate_epoch.rnx",
        SppObs,
        Some(14),
        "the same epoch again",
    ),
    // RINEX navigation files.
    case("nav_empty.rnx", SppNav, Some(1), "found end of file"),
    case(
        "nav_unknown_version.rnx",
        SppNav,
        Some(1),
        "found version 1",
    ),
    case("nav_is_obs.rnx", SppNav, Some(1), "file type 'N'"),
    case("nav_bad_column.rnx", SppNav, Some(8), "an orbit parameter"),
    case("nav_nan.rnx", SppNav, Some(8), "found 'NaN'"),
    case(
        "nav_truncated_record.rnx",
        SppNav,
        Some(12),
        "BROADCAST ORBIT - 5",
    ),
    case("nav_week_overflow.rnx", SppNav, Some(12), "a GPS week"),
    // Issue 16: coordinates beyond +-1e8 m and non-finite numbers wherever they are read.
    case(
        "net_huge_offset.net.xml",
        Inspect,
        Some(3),
        "coordinates within +-1e8 m in attribute netOffset of <location>, found \"1e308,0.00\"",
    ),
    case(
        "net_nan_junction.net.xml",
        Inspect,
        Some(7),
        "attribute x of <junction>, found \"NaN\"",
    ),
    case(
        "net_inf_junction_shape.net.xml",
        Inspect,
        Some(8),
        "attribute shape of <junction>, found \"inf,-3.20\" as point 2",
    ),
    case(
        "net_nan_connection_lane.net.xml",
        Inspect,
        Some(10),
        "attribute fromLane of <connection>, found \"NaN\"",
    ),
    case(
        "fcd_nan_slope.fcd.xml",
        Inspect,
        Some(4),
        "attribute slope of <vehicle>, found \"NaN\"",
    ),
    // Well-formed, but no observed satellite has an ephemeris valid at the observation time.
    case(
        "nav_out_of_validity.rnx",
        SppNav,
        None,
        "no usable ephemeris for any of the 2 GPS satellites observed",
    ),
];

/// Runs a command with stdout and stderr captured, killing it after [`RUN_LIMIT`].
fn run_limited(cmd: &mut Command) -> (Option<i32>, String, String) {
    let mut child = cmd
        .env("RUST_BACKTRACE", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("failed to start coopnav");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if t0.elapsed() > RUN_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let o = String::from_utf8_lossy(&t_out.join().unwrap()).into_owned();
    let e = String::from_utf8_lossy(&t_err.join().unwrap()).into_owned();
    (status.and_then(|s| s.code()), o, e)
}

/// Checks one error message; returns a description of each broken rule.
fn check_message(c: &Case, path: &Path, code: Option<i32>, stderr: &str) -> Vec<String> {
    let mut broken = Vec::new();
    let p = path.display().to_string();
    if code != Some(2) {
        broken.push(format!("exit code {code:?}, expected 2"));
    }
    let lines: Vec<&str> = stderr.lines().collect();
    if lines.len() != 1 {
        broken.push(format!("{} lines on stderr, expected 1", lines.len()));
    }
    let msg = lines.first().copied().unwrap_or("");
    if !msg.starts_with("coopnav: error: ") {
        broken.push("message does not start with 'coopnav: error: '".into());
    }
    if !msg.contains(&p) {
        broken.push("message does not name the file".into());
    }
    if let Some(l) = c.line {
        if !msg.contains(&format!("{p}:{l}:")) {
            broken.push(format!("message does not name line {l}"));
        }
    }
    if !msg.contains(c.what) {
        broken.push(format!("message does not say {:?}", c.what));
    }
    for bad in ["panicked", "RUST_BACKTRACE", "stack backtrace"] {
        if stderr.contains(bad) {
            broken.push(format!("stderr contains {bad:?}"));
        }
    }
    if has_raw_control(msg) {
        broken.push("a raw control character in the message".into());
    }
    broken
}

/// Whether a message line holds a control character (a raw carriage return would make it
/// print over itself; input text must be echoed escaped).
fn has_raw_control(msg: &str) -> bool {
    msg.chars().any(char::is_control)
}

#[test]
fn every_bad_file_gives_one_located_line_and_exit_2() {
    assert!(CASES.len() >= 30, "the corpus has {} cases", CASES.len());
    let mut failures = Vec::new();
    for c in CASES {
        let path = bad(c.file);
        assert!(path.exists(), "missing corpus file {}", path.display());
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        let mut cmd = common::coopnav();
        match c.run {
            Inspect => cmd.arg("inspect").arg(&path),
            SppObs => cmd
                .arg("spp")
                .arg(&path)
                .arg(rinex("nav_ok.rnx"))
                .arg("--out")
                .arg(&out),
            SppNav => cmd
                .arg("spp")
                .arg(rinex("obs_ok.rnx"))
                .arg(&path)
                .arg("--out")
                .arg(&out),
        };
        let t0 = Instant::now();
        let (code, stdout, stderr) = run_limited(&mut cmd);
        let mut broken = check_message(c, &path, code, &stderr);
        if code.is_none() {
            broken.push(format!("killed after {:?}", t0.elapsed()));
        }
        if matches!(c.run, Inspect) && !stdout.is_empty() {
            broken.push(format!("{} bytes on stdout", stdout.len()));
        }
        let left: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        if !left.is_empty() {
            broken.push(format!("files left in the output directory: {left:?}"));
        }
        if !broken.is_empty() {
            failures.push(format!(
                "{}: {}\n    stderr: {stderr}",
                c.file,
                broken.join("; ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every file in tests/data/bad is a case (so none is forgotten), and the README lists each.
#[test]
fn corpus_files_are_all_cases_and_documented() {
    let readme = std::fs::read_to_string(bad("README.md")).unwrap();
    let known: Vec<&str> = CASES
        .iter()
        .map(|c| c.file)
        .chain(CONFIG_CASES.iter().map(|c| c.0))
        .chain(ACCEPTED.iter().copied())
        .collect();
    for e in std::fs::read_dir(bad("")).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if name == "README.md" {
            continue;
        }
        assert!(
            known.contains(&name.as_str()),
            "{name} is not a corpus case"
        );
        assert!(
            readme.contains(&format!("`{name}`")),
            "{name} missing in README.md"
        );
    }
}

/// Configuration files: (file, dotted field or key the message must name, line where the TOML
/// parser can give one). Run through `coopnav config --config FILE`, and the impossible values
/// also through `coopnav run --config FILE` (the configuration is checked before any input is
/// read, so the other arguments need not exist).
const CONFIG_CASES: &[(&str, &str, Option<u32>)] = &[
    ("config_unknown_key.toml", "particle_count", Some(5)),
    ("config_unknown_section.toml", "colour", Some(2)),
    ("config_wrong_type.toml", "particles", Some(2)),
    ("config_broken_syntax.toml", "", Some(2)),
    ("config_duplicate_table.toml", "map", Some(4)),
    ("config_binary_garbage.toml", "", Some(1)),
    (
        "config_negative_variance.toml",
        "measurement.sigma_z2_m2 = -1",
        None,
    ),
    ("config_zero_particles.toml", "rbpf.particles = 0", None),
    (
        "config_nan_variance.toml",
        "motion.sigma_ax2_m2s4 = NaN",
        None,
    ),
    (
        "config_impossible_probability.toml",
        "rbpf.alpha1 = 1.5",
        None,
    ),
    // Issue 16: valid types, absurd values; each key has a physical range now.
    (
        "config_huge_accel_variance.toml",
        "motion.sigma_ax2_m2s4 = 1e308: outside its range [1e-6, 10000]",
        None,
    ),
    (
        "config_huge_clock_drift_sigma.toml",
        "init.sigma_clock_drift_mps = 1e200: outside its range [0.001, 1000]",
        None,
    ),
    (
        "config_huge_spread_factor.toml",
        "static.spread_factor = 1e308: outside its range",
        None,
    ),
    (
        "config_huge_ground_height.toml",
        "map.ground_height_m = 1e200: outside its range [-500, 9000]",
        None,
    ),
    (
        "config_huge_velocity_sigma.toml",
        "init.sigma_vel_mps = 1e200: outside its range",
        None,
    ),
    (
        "config_huge_jitter.toml",
        "static.jitter_m = 1e308: outside its range [0, 100]",
        None,
    ),
    // A raw carriage return in the file is echoed escaped.
    ("config_carriage_return.toml", "particles = 1\\r0", Some(2)),
];

#[test]
fn bad_configurations_are_refused_in_one_line() {
    let mut failures = Vec::new();
    for &(file, what, line) in CONFIG_CASES {
        let path = bad(file);
        let origin = path.display().to_string();
        let dir = tempfile::tempdir().unwrap();
        let mut runs = vec![common::coopnav()
            .arg("config")
            .arg("--config")
            .arg(&path)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .output()
            .unwrap()];
        if line.is_none() {
            runs.push(
                common::coopnav()
                    .args(["run", "--method", "spp", "--net", "absent.net.xml"])
                    .arg("--logs")
                    .arg(dir.path().join("absent"))
                    .arg("--out")
                    .arg(dir.path().join("out"))
                    .arg("--config")
                    .arg(&path)
                    .output()
                    .unwrap(),
            );
        }
        for out in runs {
            let stderr = String::from_utf8_lossy(&out.stderr);
            let msg = stderr.trim_end();
            let mut broken = Vec::new();
            if out.status.code() != Some(2) {
                broken.push(format!("exit {:?}", out.status.code()));
            }
            if msg.lines().count() != 1 {
                broken.push("not one line".to_string());
            }
            if has_raw_control(msg) {
                broken.push("a raw control character".to_string());
            }
            // Every message starts with the file: `configuration FILE: ...`.
            if !msg.starts_with(&format!("coopnav: error: configuration {origin}: ")) {
                broken.push("does not start with the file".into());
            }
            if !msg.contains(what) {
                broken.push(format!("does not say {what:?}"));
            }
            if let Some(l) = line {
                // Syntax and schema errors come from the TOML parser, with the line.
                if !msg.contains(&format!("line {l}")) {
                    broken.push(format!("does not name line {l}"));
                }
            }
            if !out.stdout.is_empty() {
                broken.push("output on stdout".into());
            }
            if dir.path().join("out").exists() {
                broken.push("an output directory was made".into());
            }
            if !broken.is_empty() {
                failures.push(format!("{file}: {}: {msg}", broken.join("; ")));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A satellite observed but absent from the navigation file is not an error: spp solves with
/// the others (exit 0; one warning line for the satellite, one summary line) and the fixes use
/// fewer satellites. Real files, read
/// in place; the reduced navigation file is written to a temporary directory.
#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn satellite_without_ephemeris_is_skipped() {
    let td = common::testdata();
    let obs = td.join("rinex/rtklib_0759/07590920.05o");
    let nav = td.join("rinex/rtklib_0759/07590920.05n");
    let text = std::fs::read_to_string(&nav).unwrap();
    // RINEX 2 navigation records are 8 lines; the PRN is in columns 1-2 of the first.
    let (head, body) = text.split_at(text.find("END OF HEADER").unwrap());
    let body_lines: Vec<&str> = body.lines().skip(1).collect();
    // G07 is observed in every epoch, above the 15 degree mask throughout.
    let drop = "7";
    assert!(
        body_lines.chunks(8).any(|r| r[0][..2].trim() == drop),
        "the navigation file has no PRN {drop}"
    );
    let mut reduced = format!("{head}{}\n", body.lines().next().unwrap());
    for r in body_lines.chunks(8).filter(|r| r[0][..2].trim() != drop) {
        for l in r {
            reduced += l;
            reduced.push('\n');
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let nav2 = dir.path().join("without_one.05n");
    std::fs::write(&nav2, reduced).unwrap();
    let full = dir.path().join("full.csv");
    let less = dir.path().join("less.csv");
    let (c1, _, e1) = common::run(
        common::coopnav()
            .args(["spp"])
            .arg(&obs)
            .arg(&nav)
            .arg("--out")
            .arg(&full),
    );
    let (c2, _, e2) = common::run(
        common::coopnav()
            .args(["spp"])
            .arg(&obs)
            .arg(&nav2)
            .arg("--out")
            .arg(&less),
    );
    assert_eq!((c1, c2), (0, 0), "{e1}\n{e2}");
    // One warning for the satellite (not one per epoch), then the summary line.
    let lines: Vec<&str> = e2.lines().collect();
    assert_eq!(lines.len(), 2, "{e2}");
    assert!(
        lines[0].starts_with("coopnav spp: warning: G07 is observed")
            && lines[0].contains("the navigation data have no ephemeris of it")
            && lines[0].contains(&*nav2.to_string_lossy()),
        "{e2}"
    );
    assert!(lines[1].contains("epochs solved"), "{e2}");
    assert_eq!(e1.lines().count(), 1, "{e1}");
    let sats = |p: &Path| -> Vec<(String, u32)> {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                (f[1].to_string(), f[9].parse().unwrap())
            })
            .collect()
    };
    let (a, b) = (sats(&full), sats(&less));
    assert!(!b.is_empty(), "no epoch solved without PRN {drop}");
    let mut fewer = 0;
    for (t, n) in &b {
        let Some((_, m)) = a.iter().find(|(u, _)| u == t) else {
            continue;
        };
        assert!(
            n <= m,
            "epoch {t}: {n} satellites without PRN {drop}, {m} with it"
        );
        fewer += usize::from(n < m);
    }
    assert!(
        fewer > 0,
        "PRN {drop} was never used: the test proves nothing"
    );
}

/// Ephemerides from another day (2024) for observations of 2005: none is valid at any epoch,
/// so nothing can be solved: exit 2, one line naming the navigation file and why (with both
/// time spans), and no CSV.
#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn ephemerides_out_of_validity_are_an_error_naming_the_nav_file() {
    let td = common::testdata();
    let obs = td.join("rinex/rtklib_0759/07590920.05o");
    let nav = td.join("rinex/nya1_2024124/NYA100NOR_S_20241240000_01D_GN.rnx");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    let (code, stdout, err) = common::run(
        common::coopnav()
            .arg("spp")
            .arg(&obs)
            .arg(&nav)
            .arg("--out")
            .arg(&out),
    );
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(stdout.is_empty(), "{stdout}");
    assert!(
        err.starts_with(&format!(
            "coopnav: error: {}: no usable ephemeris",
            nav.display()
        )) && err.contains("observations 2005-04-02")
            && err.contains("ephemerides 2024-"),
        "{err}"
    );
    assert!(!out.exists(), "a CSV was written");
}

/// The estimators' input: a run whose navigation file has no ephemeris valid at the
/// observation times is an error naming it (exit 2, nothing written); a run whose navigation
/// file lacks one observed satellite runs, with one warning line for that satellite.
#[test]
fn run_checks_the_ephemerides_of_the_observed_satellites() {
    let root = common::root();
    let net = root.join("maps/intersection.net.xml");
    let dir = tempfile::tempdir().unwrap();
    // No valid ephemeris at all.
    let logs = dir.path().join("bad");
    std::fs::create_dir_all(logs.join("obs")).unwrap();
    std::fs::copy(rinex("obs_ok.rnx"), logs.join("obs/v.obs")).unwrap();
    std::fs::copy(bad("nav_out_of_validity.rnx"), logs.join("nav.rnx")).unwrap();
    let out = dir.path().join("res");
    let run = |logs: &Path| {
        common::run(
            common::coopnav()
                .args(["run", "--method", "ekf", "--quiet", "--net"])
                .arg(&net)
                .arg("--logs")
                .arg(logs)
                .arg("--out")
                .arg(&out),
        )
    };
    let (code, stdout, err) = run(&logs);
    assert_eq!(code, 2, "{stdout}{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!(
            "coopnav: error: {}: no usable ephemeris for any of the 2 GPS satellites observed in {}",
            logs.join("nav.rnx").display(),
            logs.join("obs").display()
        )),
        "{err}"
    );
    assert!(!out.exists());

    // One observed satellite missing from nav.rnx.
    let good = dir.path().join("good");
    let (code, _, err) = common::run(
        common::coopnav()
            .args(["emulate", "--quiet", "--net"])
            .arg(&net)
            .arg("--fcd")
            .arg(root.join("traces/intersection.fcd.xml"))
            .arg("--out")
            .arg(&good),
    );
    assert_eq!(code, 0, "{err}");
    let obs_text = std::fs::read_to_string(good.join("obs/east.obs")).unwrap();
    let first_sat = obs_text
        .lines()
        .skip_while(|l| !l.starts_with('>'))
        .nth(1)
        .unwrap()[..3]
        .to_string();
    let nav_text = std::fs::read_to_string(good.join("nav.rnx")).unwrap();
    let mut kept = String::new();
    let mut in_header = true;
    let mut dropping = false;
    for l in nav_text.lines() {
        if !in_header && !l.starts_with(' ') {
            dropping = l.starts_with(&first_sat);
        }
        if !dropping {
            kept += l;
            kept.push('\n');
        }
        in_header &= !l.contains("END OF HEADER");
    }
    assert!(kept.len() < nav_text.len(), "{first_sat} not in nav.rnx");
    std::fs::write(good.join("nav.rnx"), kept).unwrap();
    let (code, _, err) = run(&good);
    assert_eq!(code, 0, "{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].starts_with(&format!("coopnav run: warning: {first_sat} is observed"))
            && warnings[0].contains("the navigation data have no ephemeris of it"),
        "{err}"
    );
}

/// Odd files the readers must accept (found by fuzzing), with what they must make of them.
const ACCEPTED: &[&str] = &[
    "ok_net_point_lane_no_length.net.xml",
    "ok_obs_fde.rnx",
    "ok_nav_fde.rnx",
    "obs_gross_pseudorange.rnx",
    "obs_negative_pseudorange.rnx",
    "obs_zero_pseudorange.rnx",
    "nav_corrupt_crs.rnx",
];

/// `ok_net_point_lane_no_length.net.xml` (fuzz_net crash 1): a lane whose shape is one point
/// twice and that has no `length` got length 0; it must get SUMO's POSITION_EPS, 0.1 m, as SUMO
/// writes for such lanes, so that nothing downstream divides by zero.
#[test]
fn point_lane_without_length_gets_sumo_minimum() {
    let path = bad(ACCEPTED[0]);
    let (code, out, err) = common::run(common::coopnav().arg("inspect").arg(&path));
    assert_eq!(code, 0, "{err}");
    assert!(!out.is_empty());
    let map = coopnav::sumo::read_net(&path).unwrap();
    let l = map.lanes.iter().find(|l| l.id == ":j_0_0").unwrap();
    assert_eq!(l.length_m, 0.1);
    assert!(map.lanes.iter().all(|l| l.length_m > 0.0));
}

// ---------------------------------------------------------------------------------------
// Issue 16: one bad satellite, dropped pseudo-ranges, failed runs, closed pipes, and the
// ranges of the configuration keys.

/// `coopnav spp OBS NAV` to standard output: (exit code, CSV rows split at commas, stderr).
fn spp_rows(obs: &Path, nav: &Path) -> (i32, Vec<Vec<String>>, String) {
    let (code, out, err) = common::run(common::coopnav().arg("spp").arg(obs).arg(nav));
    let rows = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (code, rows, err)
}

/// One gross pseudo-range (+1e9 m: G08 in epochs 3-5; +300 m: G12 in epochs 8-9) or one
/// corrupted ephemeris (G11's Crs = 10 km) cost that satellite, not the epoch: every epoch is
/// solved, and the `excluded` column and the summary line say which satellite was left out.
/// Before fault detection and exclusion those epochs were unsolved ("chi-square test failed").
#[test]
fn one_bad_satellite_is_excluded_not_the_epoch() {
    let (code, rows, err) = spp_rows(&bad("obs_gross_pseudorange.rnx"), &bad("ok_nav_fde.rnx"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows.len(), 10, "{err}");
    let excluded: Vec<&str> = rows.iter().map(|r| r[14].as_str()).collect();
    assert_eq!(
        excluded,
        ["", "", "G08", "G08", "G08", "", "", "G12", "G12", ""],
        "{err}"
    );
    assert!(
        err.contains("10 of 10 epochs solved")
            && err.contains("fault exclusion left out 5 satellites in 5 epochs"),
        "{err}"
    );
    let (code, rows, err) = spp_rows(&bad("ok_obs_fde.rnx"), &bad("nav_corrupt_crs.rnx"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows.len(), 10, "{err}");
    assert!(rows.iter().all(|r| r[14] == "G11" && r[9] == "5"), "{err}");
    // The clean files: nothing excluded, every satellite used.
    let (code, rows, err) = spp_rows(&bad("ok_obs_fde.rnx"), &bad("ok_nav_fde.rnx"));
    assert_eq!(code, 0, "{err}");
    assert!(
        rows.iter().all(|r| r[14].is_empty() && r[9] == "6"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
}

/// Negative pseudo-ranges (G04 in epochs 2 and 6) are not used, and a warning says how many.
#[test]
fn dropped_pseudo_ranges_are_counted_in_a_warning() {
    let obs = bad("obs_negative_pseudorange.rnx");
    let (code, rows, err) = spp_rows(&obs, &bad("ok_nav_fde.rnx"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows.len(), 10);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    assert_eq!(
        lines[0],
        format!(
            "coopnav spp: warning: {}: 2 pseudo-ranges not used: 2 negative or below 1000 km",
            obs.display()
        )
    );
    assert_eq!(rows[1][9], "5");
    assert_eq!(rows[5][9], "5");
}

/// Exactly zero pseudo-ranges (RINEX's mark of a missing value: G04 `0.000` in epoch 2, G12
/// `-0.000` in epoch 7), which the reader dropped without a word, are counted in the same
/// warning.
#[test]
fn zero_pseudo_ranges_are_counted_in_a_warning() {
    let obs = bad("obs_zero_pseudorange.rnx");
    let (code, rows, err) = spp_rows(&obs, &bad("ok_nav_fde.rnx"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows.len(), 10);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    assert_eq!(
        lines[0],
        format!(
            "coopnav spp: warning: {}: 2 pseudo-ranges not used: 2 exactly zero (RINEX's \
             mark of a missing value)",
            obs.display()
        )
    );
    assert_eq!((rows[1][9].as_str(), rows[6][9].as_str()), ("5", "5"));
}

/// `run` and `batch` read many observation files: each file with dropped pseudo-ranges gets
/// its own warning line naming it, with the count of each kind; the other files none.
#[test]
fn run_and_batch_warn_of_dropped_pseudo_ranges_per_file() {
    let dir = tempfile::tempdir().unwrap();
    let logs = short_run(dir.path(), 1, "paper-multipath-free");
    let mut files: Vec<PathBuf> = std::fs::read_dir(logs.join("obs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 2);
    let p = &files[0];
    let mut log = coopnav::gnss::rinex::read_obs(p).unwrap();
    log.epochs[1].sats[0].pseudorange_m = 0.0;
    log.epochs[2].sats[0].pseudorange_m = 0.0;
    log.epochs[3].sats[1].pseudorange_m *= -1.0;
    let mut bytes = Vec::new();
    coopnav::gnss::rinex::write_obs(
        &mut bytes,
        &log,
        &coopnav::gnss::rinex::ObsWriteOptions::default(),
    )
    .unwrap();
    std::fs::write(p, bytes).unwrap();
    let name = p.file_name().unwrap().to_string_lossy().into_owned();
    let what = "3 pseudo-ranges not used: 2 exactly zero (RINEX's mark of a missing value), \
                1 negative or below 1000 km";
    let (code, _, err) = run_method(&logs, "spp", &dir.path().join("res"), &[]);
    assert_eq!(code, 0, "{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(
        warnings,
        [format!("coopnav run: warning: {}: {what}", p.display())],
        "{err}"
    );
    let (code, _, err) = common::run(
        common::coopnav()
            .args(["batch", "--quiet", "--methods", "spp", "--net"])
            .arg(common::root().join("maps/intersection.net.xml"))
            .arg("--runs")
            .arg(&logs)
            .arg("--out")
            .arg(dir.path().join("batch")),
    );
    assert_eq!(code, 0, "{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].starts_with("coopnav batch: warning: ")
            && warnings[0].ends_with(&format!("{name}: {what}")),
        "{err}"
    );
}

/// One gross pseudo-range (+1e9 m, the highest satellite) in one vehicle's first epoch: every
/// method's single-receiver fix leaves it out, and every method reports it at that vehicle
/// epoch and nowhere else: the `excluded` column of estimates.csv, `excluded_prns` of the
/// vehicle's MCAP state, and one epoch with one satellite in run.json's `fault_exclusions`.
/// (The fix is the estimate of spp and static CMM, and seeds ekf and rbpf at that epoch.)
#[test]
fn every_method_reports_a_fault_exclusion_in_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let logs = short_run(dir.path(), 2, "paper-multipath-free");
    let mut files: Vec<PathBuf> = std::fs::read_dir(logs.join("obs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    let p = &files[0];
    let mut log = coopnav::gnss::rinex::read_obs(p).unwrap();
    let vehicle = log.header.marker_name.clone();
    let first = &mut log.epochs[0];
    let (t0, sats) = (first.time, first.sats.len());
    assert!(sats >= 6, "{sats} satellites");
    let victim = first
        .sats
        .iter_mut()
        .min_by(|a, b| a.pseudorange_m.total_cmp(&b.pseudorange_m))
        .unwrap();
    victim.pseudorange_m += 1.0e9;
    let prn = victim.sat;
    let mut bytes = Vec::new();
    coopnav::gnss::rinex::write_obs(
        &mut bytes,
        &log,
        &coopnav::gnss::rinex::ObsWriteOptions::default(),
    )
    .unwrap();
    std::fs::write(p, bytes).unwrap();
    let mut failures = Vec::new();
    for method in coopnav::estimate::Method::ALL {
        let out = dir.path().join(method.as_str());
        let (code, _, err) = run_method(&logs, method.as_str(), &out, &[]);
        assert_eq!(code, 0, "{method}: {err}");
        let est = coopnav::output::read_estimates_csv(&out.join("estimates.csv")).unwrap();
        let flagged: Vec<(String, f64, Vec<coopnav::gnss::SatId>)> = est
            .iter()
            .filter(|e| !e.diag.excluded_prns.is_empty())
            .map(|e| {
                (
                    e.vehicle.clone(),
                    e.time.diff_s(&t0),
                    e.diag.excluded_prns.clone(),
                )
            })
            .collect();
        if flagged.len() != 1
            || flagged[0].0 != vehicle
            || flagged[0].1.abs() > 1e-6
            || flagged[0].2 != [prn]
        {
            failures.push(format!(
                "{method}: estimates.csv: {flagged:?}, want {vehicle} {prn} at the first epoch"
            ));
        }
        let info = coopnav::output::read_run_info(&out).unwrap();
        let mine = info
            .fault_exclusions
            .get(&vehicle)
            .copied()
            .unwrap_or_default();
        let others: usize = info.fault_exclusions.values().map(|f| f.satellites).sum();
        if (mine.epochs, mine.satellites, others) != (1, 1, 1) {
            failures.push(format!("{method}: run.json: {:?}", info.fault_exclusions));
        }
        let stem = coopnav::output::vehicle_file_stem(&vehicle);
        let bytes = std::fs::read(out.join(format!("{stem}.mcap"))).unwrap();
        let mut in_mcap = Vec::new();
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            if m.channel.topic == "/estimate/state" {
                let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
                let ex = v["diagnostics"]["excluded_prns"].as_array().unwrap();
                if !ex.is_empty() {
                    in_mcap.push(ex.clone());
                }
            }
        }
        if in_mcap != [vec![serde_json::json!(prn.prn)]] {
            failures.push(format!("{method}: MCAP: {in_mcap:?}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// How closely coopnav's fault exclusion must reproduce RTKLIB's RAIM FDE (m): with one faulty
/// satellite both leave out the same one and solve with the same models, so only RTKLIB's
/// output rounding (0.1 mm) and iteration stopping separate them, as without exclusion.
const FDE_VS_RTKLIB_BUDGET_M: f64 = 0.02;

/// RTKLIB's RAIM FDE (in Debian's 2.4.3 b34 the option is `pos1-posopt5`) excludes one
/// satellite when the validation fails and six or more are in view, keeping the exclusion
/// whose residuals have the smallest RMS: on files with one faulty satellite per epoch it
/// must give coopnav's fixes; without FDE RTKLIB leaves the faulty epochs unsolved.
#[test]
#[cfg_attr(
    coopnav_no_rnx2rtkp,
    ignore = "needs RTKLIB's rnx2rtkp (Debian package rtklib)"
)]
fn fault_exclusion_matches_rtklib_raim_fde() {
    common::require_rnx2rtkp();
    let dir = tempfile::tempdir().unwrap();
    let rtklib = |obs: &Path, nav: &Path, fde: bool| -> BTreeMap<String, [f64; 3]> {
        let conf = dir.path().join("fde.conf");
        std::fs::write(
            &conf,
            format!(
                "pos1-posmode=single\npos1-frequency=l1\npos1-ionoopt=brdc\npos1-tropopt=saas\n\
                 pos1-sateph=brdc\npos1-navsys=1\npos1-elmask=15\npos1-posopt5={}\n\
                 out-solformat=xyz\nout-timesys=gpst\nout-timeform=tow\n",
                if fde { "on" } else { "off" }
            ),
        )
        .unwrap();
        let pos = dir.path().join("out.pos");
        let (code, _, err) = common::run(
            Command::new("rnx2rtkp")
                .arg("-k")
                .arg(&conf)
                .arg("-o")
                .arg(&pos)
                .arg(obs)
                .arg(nav),
        );
        assert_eq!(code, 0, "rnx2rtkp failed: {err}");
        std::fs::read_to_string(&pos)
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with('%') && !l.trim().is_empty())
            .map(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                let x = |i: usize| f[i].parse::<f64>().unwrap();
                (format!("{:.3}", x(1)), [x(2), x(3), x(4)])
            })
            .collect()
    };
    for (obs, nav, faulty) in [
        ("obs_gross_pseudorange.rnx", "ok_nav_fde.rnx", 5),
        ("ok_obs_fde.rnx", "nav_corrupt_crs.rnx", 10),
    ] {
        let (obs, nav) = (bad(obs), bad(nav));
        let theirs = rtklib(&obs, &nav, true);
        let without = rtklib(&obs, &nav, false);
        assert_eq!(theirs.len(), 10, "RTKLIB with FDE solved {}", theirs.len());
        assert_eq!(without.len(), 10 - faulty, "RTKLIB without FDE");
        let (code, rows, err) = spp_rows(&obs, &nav);
        assert_eq!(code, 0, "{err}");
        assert_eq!(rows.len(), 10);
        for r in &rows {
            let t = format!("{:.3}", r[1].parse::<f64>().unwrap());
            let p = theirs[&t];
            let d = (0..3)
                .map(|k| (r[2 + k].parse::<f64>().unwrap() - p[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(
                d < FDE_VS_RTKLIB_BUDGET_M,
                "{}: epoch {t}: {d:.4} m from RTKLIB",
                obs.display()
            );
        }
    }
}

/// An emulated run of the shipped intersection's first `seconds` (10 Hz) in `dir/logs`.
fn short_run(dir: &Path, seconds: usize, preset: &str) -> PathBuf {
    let root = common::root();
    let text = std::fs::read_to_string(root.join("traces/intersection.fcd.xml")).unwrap();
    let parts: Vec<&str> = text.split("<timestep").collect();
    assert!(parts.len() > 10 * seconds, "the trace is too short");
    let fcd = dir.join("short.fcd.xml");
    std::fs::write(
        &fcd,
        format!(
            "{}</fcd-export>\n",
            parts[..=10 * seconds].join("<timestep")
        ),
    )
    .unwrap();
    let logs = dir.join("logs");
    let (code, _, err) = common::run(
        common::coopnav()
            .args(["emulate", "--quiet", "--preset", preset, "--net"])
            .arg(root.join("maps/intersection.net.xml"))
            .arg("--fcd")
            .arg(&fcd)
            .arg("--out")
            .arg(&logs),
    );
    assert_eq!(code, 0, "{err}");
    logs
}

fn run_method(logs: &Path, method: &str, out: &Path, extra: &[&str]) -> (i32, String, String) {
    common::run(
        common::coopnav()
            .args(["run", "--quiet", "--method", method, "--net"])
            .arg(common::root().join("maps/intersection.net.xml"))
            .arg("--logs")
            .arg(logs)
            .arg("--out")
            .arg(out)
            .args(extra),
    )
}

/// A run whose writing fails half-way (two vehicle ids that make the same file name: the
/// error comes after estimates.csv and common_bias.csv were written) leaves nothing new in
/// `--out`: no directory when there was none, only the user's own file when there was one.
#[test]
fn a_failed_run_leaves_nothing_in_out() {
    let dir = tempfile::tempdir().unwrap();
    let logs = short_run(dir.path(), 2, "paper-multipath");
    for (file, name) in [("east.obs", "a b"), ("west.obs", "a_b")] {
        let p = logs.join("obs").join(file);
        let text = std::fs::read_to_string(&p).unwrap();
        let old = text
            .lines()
            .find(|l| l.ends_with("MARKER NAME"))
            .unwrap()
            .to_string();
        std::fs::write(&p, text.replace(&old, &format!("{name:<60}MARKER NAME"))).unwrap();
    }
    let out = dir.path().join("res");
    let (code, _, err) = run_method(&logs, "spp", &out, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("map to the same file name") && err.contains(&*out.to_string_lossy()),
        "{err}"
    );
    assert!(
        !err.contains(".tmp-"),
        "the message names the temporary directory: {err}"
    );
    assert!(
        !out.exists(),
        "{:?}",
        std::fs::read_dir(&out).unwrap().count()
    );
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let (code, _, err) = run_method(&logs, "spp", &out, &["--force"]);
    assert_eq!(code, 2, "{err}");
    let left: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["notes.txt"], "{err}");
}

/// A run in which no vehicle ever has a fix (two satellites per epoch) is an error saying so,
/// with nothing written, not a success with a header-only estimates.csv.
#[test]
fn a_run_without_any_estimate_is_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let logs = short_run(dir.path(), 1, "paper-multipath");
    for e in std::fs::read_dir(logs.join("obs")).unwrap() {
        let p = e.unwrap().path();
        let mut log = coopnav::gnss::rinex::read_obs(&p).unwrap();
        for ep in &mut log.epochs {
            ep.sats.truncate(2);
        }
        let mut bytes = Vec::new();
        coopnav::gnss::rinex::write_obs(
            &mut bytes,
            &log,
            &coopnav::gnss::rinex::ObsWriteOptions::default(),
        )
        .unwrap();
        std::fs::write(&p, bytes).unwrap();
    }
    let out = dir.path().join("res");
    for method in coopnav::estimate::Method::ALL {
        let (code, _, err) = run_method(&logs, method.as_str(), &out, &[]);
        assert_eq!(code, 2, "{method}: {err}");
        assert_eq!(err.lines().count(), 1, "{method}: {err}");
        assert!(
            err.contains(&format!(
                "method {method} produced no estimate in 10 epochs"
            )),
            "{method}: {err}"
        );
        assert!(!out.exists(), "{method}");
    }
}

/// A reader that closes the pipe (`coopnav ... | head -1`) ends every command that writes to
/// standard output quietly, exit 0 and nothing on stderr, as ripgrep does (it panicked with
/// exit 101). The pipe is closed before the program gets to write (it has not even started
/// its `main` when the handle is dropped), and each command runs a few times.
#[test]
fn a_closed_stdout_ends_quietly() {
    let root = common::root();
    let net = root.join("maps/intersection.net.xml");
    let fcd = root.join("traces/intersection.fcd.xml");
    let cases: Vec<Vec<std::ffi::OsString>> = vec![
        vec!["config".into(), "--print".into()],
        vec!["--version".into()],
        vec!["inspect".into(), net.into()],
        vec!["inspect".into(), fcd.into()],
        vec![
            "spp".into(),
            bad("ok_obs_fde.rnx").into(),
            bad("ok_nav_fde.rnx").into(),
        ],
    ];
    for args in &cases {
        for _ in 0..3 {
            let mut child = common::coopnav()
                .args(args)
                .stdin(Stdio::null())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            drop(child.stdout.take());
            let out = child.wait_with_output().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
            assert!(
                !err.contains("panicked") && !err.contains("error"),
                "{args:?}: {err}"
            );
        }
    }
}

/// `config --print` shows every numeric key's range as a comment, and the printed text is
/// itself a valid configuration.
#[test]
fn config_print_shows_every_range() {
    let (code, out, err) = common::run(common::coopnav().args(["config", "--print"]));
    assert_eq!(code, 0, "{err}");
    for r in coopnav::estimate::config::RANGES {
        let key = r.key.rsplit('.').next().unwrap();
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("{key} = ")))
            .unwrap_or_else(|| panic!("{} not printed", r.key));
        assert!(
            line.contains(&format!("# {}: ", r.interval())),
            "{}: {line}",
            r.key
        );
    }
    coopnav::estimate::EstimatorConfig::from_toml_str(&out, "printed").unwrap();
}

/// How long one method may take on the 5 s synthetic run with any in-range value before it
/// counts as a hang (the largest counts, 10,000 particles or samples, take seconds).
const HANG_LIMIT: Duration = Duration::from_secs(300);

/// Every numeric configuration key at both ends of its range and just outside: outside is
/// refused up front naming the key; an end is either refused up front (another key's bound,
/// e.g. `rbpf.alpha2` below `rbpf.alpha1`) or every method runs to completion on a short
/// synthetic run (the shipped intersection's first 5 s, the realistic preset) with estimates,
/// all finite. The time limit only catches hangs.
#[test]
fn every_numeric_key_at_its_ends_runs_or_is_refused() {
    use coopnav::estimate::config::RANGES;
    use coopnav::estimate::EstimatorConfig;
    let dir = tempfile::tempdir().unwrap();
    let logs_dir = short_run(dir.path(), 5, "realistic");
    let logs = std::sync::Arc::new(coopnav::pipeline::RunLogs::load(&logs_dir).unwrap());
    let map = std::sync::Arc::new(
        coopnav::pipeline::MapInput::load(&common::root().join("maps/intersection.net.xml"), None)
            .unwrap(),
    );
    let toml_of = |key: &str, v: f64, integer: bool| {
        let value = if integer {
            format!("{}", v as i64)
        } else {
            format!("{v:?}")
        };
        match key.split_once('.') {
            Some((section, k)) => format!("[{section}]\n{k} = {value}\n"),
            None => format!("{key} = {value}\n"),
        }
    };
    let mut failures = Vec::new();
    let mut runs = 0;
    for r in RANGES {
        let step = |v: f64| {
            if r.integer {
                1.0
            } else {
                v.abs().max(1.0) * 1e-6
            }
        };
        for v in [r.min - step(r.min), r.max + step(r.max)] {
            match EstimatorConfig::from_toml_str(&toml_of(r.key, v, r.integer), "x") {
                Ok(_) => failures.push(format!("{} = {v}: accepted outside its range", r.key)),
                Err(e) if !e.to_string().contains(r.key.rsplit('.').next().unwrap()) => {
                    failures.push(format!("{} = {v}: refused without naming it: {e}", r.key))
                }
                Err(_) => {}
            }
        }
        for v in [r.min, r.max] {
            let Ok(cfg) = EstimatorConfig::from_toml_str(&toml_of(r.key, v, r.integer), "x") else {
                continue;
            };
            for method in coopnav::estimate::Method::ALL {
                runs += 1;
                let out = dir.path().join("res");
                let (logs, map, cfg, out2) = (logs.clone(), map.clone(), cfg.clone(), out.clone());
                let (tx, rx) = std::sync::mpsc::channel();
                std::thread::spawn(move || {
                    let _ = tx.send(
                        coopnav::pipeline::run_loaded(
                            &logs,
                            &map,
                            method,
                            &cfg,
                            &out2,
                            coopnav::output::OutputSet::all(),
                            &(),
                        )
                        .map_err(|e| e.to_string()),
                    );
                });
                let what = format!("{} = {v} with {method}", r.key);
                match rx.recv_timeout(HANG_LIMIT) {
                    Err(_) => {
                        // The thread cannot be stopped: report and give up.
                        failures.push(format!("{what}: no result within {HANG_LIMIT:?}"));
                        panic!("{}", failures.join("\n"));
                    }
                    Ok(Err(e)) => failures.push(format!("{what}: {e}")),
                    Ok(Ok(s)) => {
                        let csv = std::fs::read_to_string(out.join("estimates.csv")).unwrap();
                        let bad_number = csv
                            .split([',', '\n'])
                            .any(|f| matches!(f.trim(), "NaN" | "inf" | "-inf"));
                        if s.vehicle_estimates == 0 || bad_number {
                            failures.push(format!(
                                "{what}: {} estimates, non-finite number: {bad_number}",
                                s.vehicle_estimates
                            ));
                        }
                    }
                }
                let _ = std::fs::remove_dir_all(&out);
            }
        }
    }
    eprintln!("{runs} runs at the ends of {} key ranges", RANGES.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A filter that re-initialises all the time stops and says so (exit 2, nothing written)
/// instead of spinning: a loss-of-lock test over one epoch that asks for an on-lane
/// probability of 0.99 (each value in its range, together absurd) re-seeds the group at every
/// other epoch.
#[test]
fn a_filter_reseeded_at_every_epoch_stops_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let logs = short_run(dir.path(), 12, "paper-multipath");
    let cfg = dir.path().join("lock.toml");
    std::fs::write(
        &cfg,
        "[rbpf]\nlock_window_s = 0.1\nlock_min_lane_probability = 0.99\n",
    )
    .unwrap();
    let out = dir.path().join("res");
    let (code, _, err) = run_method(&logs, "rbpf", &out, &["--config", cfg.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("method rbpf re-initialised its filter at ")
            && err.contains(" of the last 100 epochs"),
        "{err}"
    );
    assert!(!out.exists());
    // The default loss-of-lock test never fires the guard on the same run.
    let (code, _, err) = run_method(&logs, "rbpf", &out, &[]);
    assert_eq!(code, 0, "{err}");
}
