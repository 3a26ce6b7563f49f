//! Golden outputs: the shipped intersection, one seed per emulator preset, every method, scored;
//! the SHA-256 of every file written is compared with the committed list
//! `tests/golden/intersection.sha256` (the format of `sha256sum`, paths relative to the
//! working directory of the commands).
//!
//! The list is produced by this test itself, not by hand: after a deliberate change of values
//! or formats, regenerate it with
//!
//! ```sh
//! COOPNAV_BLESS=1 cargo test --release --test tests golden
//! ```
//!
//! and commit the list, so a reviewer sees every output that changed. Wall-clock fields
//! (`run_time_s`, `epochs_per_s`) are removed from JSON files before hashing and the table
//! columns made from them are blanked in `report.md`; every other byte counts.
use super::common::{self, root};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

const PRESETS: [&str; 3] = ["paper-multipath-free", "paper-multipath", "realistic"];
const METHODS: [&str; 6] = [
    "spp",
    "ekf",
    "static",
    "smoothed_static",
    "rbpf",
    "rbpf_paper",
];
const SEED: &str = "1";

fn list_path() -> std::path::PathBuf {
    root().join("tests/golden/intersection.sha256")
}

fn ok(dir: &Path, args: &[&str]) {
    let (code, _, err) = common::run(common::coopnav().current_dir(dir).args(args));
    assert_eq!(code, 0, "coopnav {args:?} failed:\n{err}");
}

/// The bytes that are hashed: the file, with its wall-clock content removed.
fn normalised(rel: &str, bytes: Vec<u8>) -> Vec<u8> {
    if rel.ends_with(".json") {
        return serde_json::to_vec_pretty(&common::without_timings(&bytes)).unwrap();
    }
    if rel.ends_with("report.md") {
        // Markdown tables: blank every cell of a column headed "epochs/s".
        let text = String::from_utf8(bytes).expect("report.md is UTF-8");
        let mut out = String::new();
        let mut blank: Vec<usize> = Vec::new();
        for line in text.lines() {
            if !line.starts_with('|') {
                blank.clear();
                out.push_str(line);
                out.push('\n');
                continue;
            }
            let cells: Vec<&str> = line.split('|').collect();
            if blank.is_empty() {
                blank = (0..cells.len())
                    .filter(|&i| cells[i].contains("epochs/s"))
                    .collect();
            }
            let cells: Vec<&str> = cells
                .iter()
                .enumerate()
                .map(|(i, c)| if blank.contains(&i) { "" } else { *c })
                .collect();
            out.push_str(&cells.join("|"));
            out.push('\n');
        }
        return out.into_bytes();
    }
    bytes
}

/// Every file under `dir`, relative path (with `/`) -> SHA-256 of its normalised bytes.
fn hashes(dir: &Path) -> BTreeMap<String, String> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
                continue;
            }
            let rel = p
                .strip_prefix(base)
                .unwrap()
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("/");
            if rel.starts_with("maps/") || rel.starts_with("traces/") {
                continue; // the inputs, copied in
            }
            let bytes = normalised(&rel, std::fs::read(&p).unwrap());
            let digest = Sha256::digest(&bytes);
            let mut hex = String::new();
            for b in digest.iter() {
                let _ = write!(hex, "{b:02x}");
            }
            out.insert(rel, hex);
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn parse_list(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (h, p) = l.split_once("  ").expect("sha256sum format: HASH  PATH");
            (p.to_string(), h.to_string())
        })
        .collect()
}

#[test]
fn golden_outputs_of_the_shipped_intersection() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    // Inputs copied in, so every path the outputs record is relative and the same in any clone.
    for (sub, name) in [
        ("maps", "intersection.net.xml"),
        ("traces", "intersection.fcd.xml"),
    ] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        std::fs::copy(root().join(sub).join(name), dir.join(sub).join(name)).unwrap();
    }
    for preset in PRESETS {
        let logs = format!("logs/{preset}");
        ok(
            dir,
            &[
                "emulate",
                "--net",
                "maps/intersection.net.xml",
                "--fcd",
                "traces/intersection.fcd.xml",
                "--preset",
                preset,
                "--seed",
                SEED,
                "--out",
                &logs,
                "--quiet",
            ],
        );
        for method in METHODS {
            let out = format!("results/{preset}/{method}");
            ok(
                dir,
                &[
                    "run",
                    "--logs",
                    &logs,
                    "--net",
                    "maps/intersection.net.xml",
                    "--method",
                    method,
                    "--out",
                    &out,
                    "--quiet",
                ],
            );
        }
    }
    ok(
        dir,
        &[
            "score",
            "--logs",
            "logs",
            "--results",
            "results",
            "--out",
            "report",
        ],
    );
    let got = hashes(dir);
    let mut listing = String::from(
        "# SHA-256 of every output of tests/it/golden.rs (wall-clock fields removed first).\n\
         # Regenerate after a deliberate change: COOPNAV_BLESS=1 cargo test --release --test tests golden\n",
    );
    for (p, h) in &got {
        let _ = writeln!(listing, "{h}  {p}");
    }
    if std::env::var_os("COOPNAV_BLESS").is_some() {
        std::fs::create_dir_all(list_path().parent().unwrap()).unwrap();
        std::fs::write(list_path(), listing).unwrap();
        eprintln!("wrote {}", list_path().display());
        return;
    }
    let want = parse_list(
        &std::fs::read_to_string(list_path())
            .unwrap_or_else(|e| panic!("{}: {e}", list_path().display())),
    );
    let mut diffs = Vec::new();
    for (p, h) in &want {
        match got.get(p) {
            None => diffs.push(format!("missing: {p}")),
            Some(g) if g != h => diffs.push(format!("changed: {p}")),
            _ => {}
        }
    }
    for p in got.keys().filter(|p| !want.contains_key(*p)) {
        diffs.push(format!("new: {p}"));
    }
    assert!(
        diffs.is_empty(),
        "{} of {} outputs differ from {} (if deliberate, regenerate with \
         COOPNAV_BLESS=1 cargo test --release --test tests golden):\n{}",
        diffs.len(),
        want.len(),
        list_path().display(),
        diffs.join("\n")
    );
}
