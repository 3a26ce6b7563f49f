//! The pipeline end to end through the real binary on the shipped intersection (4 vehicles,
//! 70 s at 10 Hz): emulate -> run -> score, `reproduce` (determinism over thread counts, the
//! existing-output guard), `batch` (resume, shards) and `score --merge`.
use super::common::{self, root};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn net() -> PathBuf {
    root().join("maps/intersection.net.xml")
}

fn fcd() -> PathBuf {
    root().join("traces/intersection.fcd.xml")
}

/// Runs the binary and asserts success; returns stdout.
fn ok<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(args: &[S]) -> String {
    let (code, out, err) = common::run(common::coopnav().args(args));
    assert_eq!(code, 0, "coopnav {args:?} failed:\n{err}");
    out
}

fn emulate(preset: &str, seed: u64, out: &Path) {
    ok(&[
        "emulate",
        "--net",
        net().to_str().unwrap(),
        "--fcd",
        fcd().to_str().unwrap(),
        "--preset",
        preset,
        "--seed",
        &seed.to_string(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
}

/// Every file under `dir` (relative path -> bytes).
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                let rel = p.strip_prefix(base).unwrap().to_string_lossy().into_owned();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// A JSON file with the wall-time fields removed.
fn without_timings(bytes: &[u8]) -> serde_json::Value {
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                m.remove("run_time_s");
                m.remove("epochs_per_s");
                m.values_mut().for_each(strip);
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    let mut v: serde_json::Value = serde_json::from_slice(bytes).unwrap();
    strip(&mut v);
    v
}

fn read_json(p: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

#[test]
fn run_and_score_an_emulated_run_and_a_users_rinex_set() {
    let tmp = tempfile::tempdir().unwrap();
    let logs = tmp.path().join("logs/mf3");
    emulate("paper-multipath-free", 3, &logs);
    for m in ["spp", "smoothed_static"] {
        let out = tmp.path().join("results/mf3").join(m);
        let s = ok(&[
            "run",
            "--logs",
            logs.to_str().unwrap(),
            "--net",
            net().to_str().unwrap(),
            "--method",
            m,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(s.contains("700 epochs") && s.contains("epochs/s"), "{s}");
        for f in ["run.json", "estimates.csv", "common_bias.csv", "north.mcap"] {
            assert!(out.join(f).is_file(), "{m}: {f} missing");
        }
        let info = read_json(&out.join("run.json"));
        assert_eq!(info["noise_model"], "paper-multipath-free");
        assert_eq!(info["seed"], 3);
        assert_eq!(info["epochs"], 700);
        // The files `coopnav run` writes pass the independent MCAP checks (CRCs, every message
        // against its embedded JSON schema, pymcap-cli doctor).
        if let Some(venv) = common::venv_for_extra_check() {
            let files: Vec<_> = ["east", "west", "north", "south"]
                .iter()
                .map(|v| out.join(format!("{v}.mcap")))
                .collect();
            let mut cmd = std::process::Command::new(venv.join("bin/python"));
            cmd.arg(common::root().join("tests/py/check_mcap.py"))
                .args(["--require", "/truth/fix"])
                .args(&files);
            let (code, stdout, stderr) = common::run(&mut cmd);
            assert_eq!(code, 0, "check_mcap.py failed on {m}:\n{stdout}\n{stderr}");
            assert_eq!(
                stdout.lines().filter(|l| l.starts_with("OK ")).count(),
                4,
                "{stdout}"
            );
        }
    }
    let report_dir = tmp.path().join("score");
    ok(&[
        "score",
        "--logs",
        tmp.path().join("logs").to_str().unwrap(),
        "--results",
        tmp.path().join("results").to_str().unwrap(),
        "--out",
        report_dir.to_str().unwrap(),
        "--warmup-s",
        "3",
    ]);
    let r = read_json(&report_dir.join("report.json"));
    assert_eq!(r["scenario"], "intersection");
    assert_eq!(r["warmup_s"], 3.0);
    let rows = r["results"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    let rms = |m: &str| {
        rows.iter().find(|x| x["method"] == m).unwrap()["horizontal_rms_m"]["mean"]
            .as_f64()
            .unwrap()
    };
    // Cooperation with the map must beat a single receiver on the same logs.
    assert!(
        rms("smoothed_static") < rms("spp"),
        "{} vs {}",
        rms("smoothed_static"),
        rms("spp")
    );
    assert!(report_dir.join("report.md").is_file());
    assert!(report_dir
        .join("plots/paper-multipath-free_horizontal_error.svg")
        .is_file());

    // A user's own RINEX set: obs/ + nav.rnx, no truth, no manifest.
    let user = tmp.path().join("user");
    std::fs::create_dir_all(user.join("obs")).unwrap();
    for e in std::fs::read_dir(logs.join("obs")).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, user.join("obs").join(p.file_name().unwrap())).unwrap();
    }
    std::fs::copy(logs.join("nav.rnx"), user.join("nav.rnx")).unwrap();
    let out = tmp.path().join("user-ekf");
    ok(&[
        "run",
        "--logs",
        user.to_str().unwrap(),
        "--net",
        net().to_str().unwrap(),
        "--method",
        "ekf",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let info = read_json(&out.join("run.json"));
    assert_eq!(info["run"], "user");
    assert!(info["noise_model"].is_null());
    // rbpf_paper needs the truth: one line, exit 2.
    let (code, _, err) = common::run(common::coopnav().args([
        "run",
        "--logs",
        user.to_str().unwrap(),
        "--net",
        net().to_str().unwrap(),
        "--method",
        "rbpf_paper",
        "--out",
        tmp.path().join("user-rp").to_str().unwrap(),
    ]));
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.starts_with("coopnav: error: ") && err.contains("truth"),
        "{err}"
    );
}

fn reproduce(out: &Path, threads: usize) -> String {
    let (code, stdout, err) = common::run(
        common::coopnav()
            .env("RAYON_NUM_THREADS", threads.to_string())
            .args([
                "reproduce",
                "--seeds",
                "1",
                "--methods",
                "static,rbpf",
                "--out",
                out.to_str().unwrap(),
                "--quiet",
            ]),
    );
    assert_eq!(code, 0, "reproduce with {threads} threads failed:\n{err}");
    stdout
}

#[test]
fn reproduce_is_byte_identical_for_any_thread_count() {
    let tmp = tempfile::tempdir().unwrap();
    let mut first: Option<BTreeMap<String, Vec<u8>>> = None;
    for threads in [1, 2, 8] {
        let out = tmp.path().join(format!("t{threads}"));
        let stdout = reproduce(&out, threads);
        assert!(stdout.contains("Table 2"), "{stdout}");
        let rbpf = stdout.lines().find(|l| l.starts_with("rbpf ")).unwrap();
        assert!(rbpf.contains("0.40") && rbpf.contains("0.68"), "{rbpf}");
        let f = files(&out);
        for want in [
            "report.json",
            "report.md",
            "logs/paper-multipath-s0001/nav.rnx",
            "logs/paper-multipath-free-s0001/obs/east.obs",
            "results/paper-multipath-s0001/rbpf/east.mcap",
            "plots/paper-multipath_map.png",
        ] {
            assert!(f.contains_key(want), "{want} missing: {:?}", f.keys());
        }
        let Some(a) = &first else {
            first = Some(f);
            continue;
        };
        assert_eq!(
            a.keys().collect::<Vec<_>>(),
            f.keys().collect::<Vec<_>>(),
            "{threads} threads"
        );
        for (name, bytes) in &f {
            if name.ends_with("run.json") || name == "report.json" {
                assert_eq!(
                    without_timings(&a[name]),
                    without_timings(bytes),
                    "{name} with {threads} threads"
                );
            } else if name != "report.md" {
                // report.md shows epochs/s; everything else must be identical bytes.
                assert!(a[name] == *bytes, "{name} differs with {threads} threads");
            }
        }
    }
    let r = read_json(&tmp.path().join("t1/report.json"));
    assert_eq!(r["results"].as_array().unwrap().len(), 4);
    assert_eq!(r["runs"].as_array().unwrap().len(), 4);
}

#[test]
fn reproduce_refuses_an_existing_output_without_force() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("keep.txt"), "mine").unwrap();
    let args = |force: bool| {
        let mut a = vec![
            "reproduce".to_string(),
            "--seeds".into(),
            "1".into(),
            "--methods".into(),
            "spp".into(),
            "--out".into(),
            out.display().to_string(),
            "--quiet".into(),
        ];
        if force {
            a.push("--force".into());
        }
        a
    };
    let (code, stdout, err) = common::run(common::coopnav().args(args(false)));
    assert_eq!(code, 2, "{stdout}{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert_refused(&err, &out);
    assert!(!out.join("logs").exists());
    let (code, _, err) = common::run(common::coopnav().args(args(true)));
    assert_eq!(code, 0, "{err}");
    assert!(out.join("report.json").is_file());
    // --force replaces coopnav's outputs only.
    assert_eq!(
        std::fs::read_to_string(out.join("keep.txt")).unwrap(),
        "mine"
    );
}

/// The refusal of a non-empty output directory, the same for every command: one line naming
/// the directory and `--force`.
fn assert_refused(err: &str, dir: &Path) {
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    let want = format!(
        "coopnav: error: {}: output directory exists and is not empty; pass --force",
        dir.display()
    );
    assert!(err.starts_with(&want), "{err}");
}

/// Runs the binary expecting exit 2 and returns stderr.
fn fails<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(args: &[S]) -> String {
    let (code, stdout, err) = common::run(common::coopnav().args(args));
    assert_eq!(code, 2, "coopnav {args:?}: expected exit 2\n{stdout}{err}");
    assert!(stdout.is_empty(), "{stdout}");
    err
}

#[test]
fn emulate_run_and_batch_refuse_a_non_empty_output_without_force() {
    let tmp = tempfile::tempdir().unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (net, fcd) = (s(&net()), s(&fcd()));

    // emulate: an existing empty directory is used; one with contents needs --force, which
    // replaces the run and keeps the user's file.
    let run = tmp.path().join("run");
    std::fs::create_dir(&run).unwrap();
    let em = |seed: &str, force: bool| {
        let mut a: Vec<String> = [
            "emulate",
            "--net",
            &net,
            "--fcd",
            &fcd,
            "--seed",
            seed,
            "--out",
            &s(&run),
            "--quiet",
        ]
        .map(String::from)
        .to_vec();
        if force {
            a.push("--force".into());
        }
        a
    };
    let (code, _, err) = common::run(common::coopnav().args(em("1", false)));
    assert_eq!(code, 0, "{err}");
    let seed1 = files(&run);
    std::fs::write(run.join("notes.txt"), "mine").unwrap();
    let (code, _, err) = common::run(common::coopnav().args(em("2", false)));
    assert_eq!(code, 2, "{err}");
    assert_refused(&err, &run);
    assert!(
        files(&run)["manifest.json"] == seed1["manifest.json"],
        "refused, yet changed"
    );
    let (code, _, err) = common::run(common::coopnav().args(em("2", true)));
    assert_eq!(code, 0, "{err}");
    let m = read_json(&run.join("manifest.json"));
    assert_eq!(m["seed"], 2);
    assert_eq!(
        std::fs::read_to_string(run.join("notes.txt")).unwrap(),
        "mine"
    );
    let listing: Vec<String> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        listing,
        ["run"],
        "temporary directories left beside the run"
    );

    // run: the same rule for a results directory.
    let res = tmp.path().join("res");
    let run_args = |force: bool| {
        let mut a: Vec<String> = [
            "run",
            "--logs",
            &s(&run),
            "--net",
            &net,
            "--method",
            "spp",
            "--out",
            &s(&res),
            "--quiet",
        ]
        .map(String::from)
        .to_vec();
        if force {
            a.push("--force".into());
        }
        a
    };
    let (code, _, err) = common::run(common::coopnav().args(run_args(false)));
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = common::run(common::coopnav().args(run_args(false)));
    assert_eq!(code, 2, "{err}");
    assert_refused(&err, &res);
    let (code, _, err) = common::run(common::coopnav().args(run_args(true)));
    assert_eq!(code, 0, "{err}");
    assert!(res.join("run.json").is_file());

    // batch: a results directory of `run` is not a batch's results root: refused.
    let runs = tmp.path().join("runs");
    std::fs::create_dir(&runs).unwrap();
    std::fs::rename(&run, runs.join("r1")).unwrap();
    let err = fails(&batch_args(&runs, &res, "spp", &[]));
    assert_refused(&err, &res);
    assert!(
        err.contains("a batch resumes only in the results root"),
        "{err}"
    );
    // Its own results root is resumed without a flag; --force recomputes.
    let broot = tmp.path().join("batch");
    let out = batch(&runs, &broot, None);
    assert!(out.contains("2 jobs computed, 0 already complete"), "{out}");
    let out = batch(&runs, &broot, None);
    assert!(out.contains("0 jobs computed, 2 already complete"), "{out}");
    let forced = ok(&batch_args(&runs, &broot, "spp,ekf", &["--force"]));
    assert!(
        forced.contains("2 jobs computed, 0 already complete"),
        "{forced}"
    );
    // Resuming with another configuration would mix configurations: refused.
    let cfg = tmp.path().join("other.toml");
    std::fs::write(&cfg, "[measurement]\nsigma_z2_m2 = 9.0\n").unwrap();
    let err = fails(&batch_args(
        &runs,
        &broot,
        "spp,ekf",
        &["--config", &s(&cfg)],
    ));
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("complete result of another configuration") && err.contains("--force"),
        "{err}"
    );
}

/// The arguments of `coopnav batch` over `runs` into `out` with `methods`, quiet, and `extra`.
fn batch_args(runs: &Path, out: &Path, methods: &str, extra: &[&str]) -> Vec<String> {
    let mut a: Vec<String> = vec![
        "batch".to_string(),
        "--runs".into(),
        runs.display().to_string(),
        "--net".into(),
        net().display().to_string(),
        "--methods".into(),
        methods.into(),
        "--out".into(),
        out.display().to_string(),
        "--quiet".into(),
    ];
    a.extend(extra.iter().map(|x| x.to_string()));
    a
}

fn batch(runs: &Path, out: &Path, shard: Option<&str>) -> String {
    let extra = shard.map(|s| vec!["--shard", s]).unwrap_or_default();
    ok(&batch_args(runs, out, "spp,ekf", &extra))
}

#[test]
fn batch_resumes_and_shards_cover_every_run_once() {
    let tmp = tempfile::tempdir().unwrap();
    let runs = tmp.path().join("runs");
    for seed in 1..=5 {
        emulate("paper-multipath", seed, &runs.join(format!("mp{seed}")));
    }
    let full = tmp.path().join("full");
    let s = batch(&runs, &full, None);
    assert!(s.contains("10 jobs computed, 0 already complete"), "{s}");
    let before = files(&full);

    // An interrupted job: its run.json (written last) and a table are missing.
    std::fs::remove_file(full.join("mp3/ekf/run.json")).unwrap();
    std::fs::remove_file(full.join("mp3/ekf/estimates.csv")).unwrap();
    let s = batch(&runs, &full, None);
    assert!(s.contains("1 jobs computed, 9 already complete"), "{s}");
    let after = files(&full);
    assert_eq!(
        before.keys().collect::<Vec<_>>(),
        after.keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &before {
        if name.starts_with("mp3/ekf/") {
            continue;
        }
        // run.json holds the wall time: unchanged bytes mean the job was not redone.
        assert!(after[name] == *bytes, "{name} was rewritten");
    }
    assert_ne!(
        before["mp3/ekf/run.json"], after["mp3/ekf/run.json"],
        "the interrupted job was not recomputed"
    );
    assert_eq!(
        without_timings(&before["mp3/ekf/run.json"]),
        without_timings(&after["mp3/ekf/run.json"])
    );
    assert!(before["mp3/ekf/estimates.csv"] == after["mp3/ekf/estimates.csv"]);

    // Shards: 1/2 takes sorted runs 0, 2, 4; 2/2 takes 1, 3; together every run exactly once.
    let shards = tmp.path().join("shards");
    let mut seen: Vec<String> = Vec::new();
    for (k, want) in [(1, vec!["mp1", "mp3", "mp5"]), (2, vec!["mp2", "mp4"])] {
        let out = shards.join(format!("s{k}"));
        let s = batch(&runs, &out, Some(&format!("{k}/2")));
        assert!(
            s.contains(&format!("{} of 5 runs (shard {k}/2)", want.len())),
            "{s}"
        );
        let mut got: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        got.sort();
        assert_eq!(got, want);
        seen.extend(got);
        ok(&[
            "score",
            "--logs",
            runs.to_str().unwrap(),
            "--results",
            out.to_str().unwrap(),
            "--out",
            shards.join(format!("report{k}")).to_str().unwrap(),
        ]);
    }
    seen.sort();
    assert_eq!(seen, ["mp1", "mp2", "mp3", "mp4", "mp5"]);

    // The merged shard reports equal the report of all shards' results scored at once.
    let merged = tmp.path().join("merged");
    ok(&[
        "score",
        "--merge",
        shards.join("report1/report.json").to_str().unwrap(),
        shards.join("report2/report.json").to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    let whole = tmp.path().join("whole");
    ok(&[
        "score",
        "--logs",
        runs.to_str().unwrap(),
        "--results",
        shards.to_str().unwrap(),
        "--out",
        whole.to_str().unwrap(),
    ]);
    let m = std::fs::read(merged.join("report.json")).unwrap();
    let w = std::fs::read(whole.join("report.json")).unwrap();
    assert!(m == w, "merged report differs from the whole");
    assert_eq!(
        read_json(&merged.join("report.json"))["runs"]
            .as_array()
            .unwrap()
            .len(),
        10
    );
}
