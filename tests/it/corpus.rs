//! The corpus of bad inputs (issue 6, section 1): every file in `tests/data/bad/` is fed to the
//! real binary and must give exit code 2 and exactly one line on stderr that names the file, the line
//! where there is one, and what was wrong; never a panic or a backtrace, never an output file
//! (`--out`) left behind, never a hang (each run has a time limit). `tests/data/bad/README.md`
//! says what each file holds.
use super::common;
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
    broken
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
const ACCEPTED: &[&str] = &["ok_net_point_lane_no_length.net.xml"];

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
