//! The pipeline end to end through the real binary on the shipped intersection (4 vehicles,
//! 70 s at 10 Hz): emulate -> run -> score, `reproduce` (determinism over thread counts, the
//! existing-output guard), `batch` (resume, shards) and `score --merge`.
use super::common::{self, root, without_timings};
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
    emulate_with(preset, seed, out, &[]);
}

/// [`emulate`] with `extra` arguments (e.g. `--systems GE`).
fn emulate_with(preset: &str, seed: u64, out: &Path, extra: &[&str]) {
    let (seed, net, fcd) = (seed.to_string(), net(), fcd());
    let mut args = vec![
        "emulate",
        "--net",
        net.to_str().unwrap(),
        "--fcd",
        fcd.to_str().unwrap(),
        "--preset",
        preset,
        "--seed",
        &seed,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ];
    args.extend(extra);
    ok(&args);
}

/// Writes every OBS file of the run `mixed` (each must hold Galileo) into `twin/obs/` without
/// its Galileo observations.
fn write_gps_only_obs(mixed: &Path, twin: &Path) {
    use coopnav::gnss::rinex::{read_obs, write_obs, ObsWriteOptions};
    std::fs::create_dir_all(twin.join("obs")).unwrap();
    for e in std::fs::read_dir(mixed.join("obs")).unwrap() {
        let p = e.unwrap().path();
        let log = read_obs(&p).unwrap();
        assert!(log.systems().galileo, "{} has no Galileo", p.display());
        let f = std::fs::File::create(twin.join("obs").join(p.file_name().unwrap())).unwrap();
        let gps = log.only(coopnav::gnss::Systems::GPS);
        write_obs(f, &gps, &ObsWriteOptions::default()).unwrap();
    }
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
                "--outputs",
                "csv,mcap,tum,plots",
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
        // Rows say what each method is configured as; the paper's RBPF figures stand beside
        // rbpf_paper (not run here), not beside rbpf; the static baseline has the paper's.
        let row = |m: &str| {
            stdout
                .lines()
                .find(|l| l.starts_with(&format!("{m} ")))
                .unwrap_or_else(|| panic!("no {m} row: {stdout}"))
        };
        assert!(row("rbpf").contains("coopnav defaults"), "{stdout}");
        assert!(
            !row("rbpf").contains("0.40") && !row("rbpf").contains("0.68"),
            "{stdout}"
        );
        assert!(
            row("static").contains("2.37") && row("static").contains("4.09"),
            "{stdout}"
        );
        // One seed: one value per cell, no "± 0.00".
        assert!(
            stdout.contains("(one seed)") && !stdout.contains('±'),
            "{stdout}"
        );
        assert!(stdout.contains("2 runs x 2 methods = 4 jobs"), "{stdout}");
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

/// Regression: a batch resume compared the configuration and the outputs but not the
/// satellite systems (`run.json` did not record them), so `--systems GE` after `--systems G`
/// on a mixed log skipped the finished jobs and kept GPS-only results. Now another selection
/// is refused like another configuration (`--force` recomputes), the same one resumes, and a
/// `run.json` without systems counts as GPS only where the run has no Galileo, and as not
/// decidable (another selection) on a mixed run.
#[test]
fn batch_resume_compares_the_satellite_systems() {
    let tmp = tempfile::tempdir().unwrap();
    let runs = tmp.path().join("runs");
    emulate_with("realistic", 2, &runs.join("mixed"), &["--systems", "GE"]);
    let out = tmp.path().join("out");
    let job = out.join("mixed/spp");
    let recorded = || -> serde_json::Value {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(job.join("run.json")).unwrap()).unwrap();
        v["systems"].clone()
    };
    let batch_with = |extra: &[&str]| ok(&batch_args(&runs, &out, "spp", extra));
    let s = batch_with(&["--systems", "G"]);
    assert!(s.contains("1 job computed, 0 already complete"), "{s}");
    assert_eq!(
        recorded(),
        serde_json::json!({"used": "G", "requested": "G"})
    );
    let s = batch_with(&["--systems", "G"]);
    assert!(s.contains("0 jobs computed, 1 already complete"), "{s}");
    // GPS + Galileo asked for, explicitly or by default: not the GPS-only result.
    for extra in [&["--systems", "GE"][..], &[]] {
        let err = fails(&batch_args(&runs, &out, "spp", extra));
        assert!(
            err.contains("mixed/spp")
                && err.contains("satellite systems")
                && err.contains("--force"),
            "{extra:?}: {err}"
        );
    }
    let s = batch_with(&["--systems", "GE", "--force"]);
    assert!(s.contains("1 job computed, 0 already complete"), "{s}");
    assert_eq!(
        recorded(),
        serde_json::json!({"used": "GE", "requested": "GE"})
    );
    // The same systems, asked for or as the run's default: resumed.
    for extra in [&["--systems", "GE"][..], &[]] {
        let s = batch_with(extra);
        assert!(
            s.contains("0 jobs computed, 1 already complete"),
            "{extra:?}: {s}"
        );
    }
    // A run.json of before the record, on a mixed run: which systems it used is not known.
    let p = job.join("run.json");
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(&p).unwrap()).unwrap();
    v.as_object_mut().unwrap().remove("systems");
    std::fs::write(&p, serde_json::to_vec_pretty(&v).unwrap()).unwrap();
    for extra in [&["--systems", "G"][..], &["--systems", "GE"], &[]] {
        let err = fails(&batch_args(&runs, &out, "spp", extra));
        assert!(err.contains("satellite systems"), "{extra:?}: {err}");
    }

    // On a GPS-only run, results without the record (GPS by default, as every run.json
    // before it) are reused with GPS asked for; Galileo asked for is refused by the run.
    let gruns = tmp.path().join("gruns");
    emulate("realistic", 2, &gruns.join("gps"));
    let gout = tmp.path().join("gout");
    let s = ok(&batch_args(&gruns, &gout, "spp", &[]));
    assert!(s.contains("1 job computed, 0 already complete"), "{s}");
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(gout.join("gps/spp/run.json")).unwrap()).unwrap();
    assert!(v.get("systems").is_none(), "{v}");
    let s = ok(&batch_args(&gruns, &gout, "spp", &["--systems", "G"]));
    assert!(s.contains("0 jobs computed, 1 already complete"), "{s}");
    let err = fails(&batch_args(&gruns, &gout, "spp", &["--systems", "GE"]));
    assert!(err.contains("satellite systems"), "{err}");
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
    assert!(s.contains("1 job computed, 9 already complete"), "{s}");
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

/// Runs the binary in `dir`; returns (exit code, stdout, stderr).
fn run_in<S: AsRef<std::ffi::OsStr>>(dir: &Path, args: &[S]) -> (i32, String, String) {
    common::run(common::coopnav().current_dir(dir).args(args))
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn run_directories_travel_with_their_network_and_a_lost_one_is_explained() {
    let tmp = tempfile::tempdir().unwrap();
    let a = tmp.path().join("a");
    for (sub, f) in [("maps", net()), ("traces", fcd())] {
        std::fs::create_dir_all(a.join(sub)).unwrap();
        std::fs::copy(&f, a.join(sub).join(f.file_name().unwrap())).unwrap();
    }
    // Underscores and hyphens both spell presets and methods; outputs keep today's names.
    let (code, _, err) = run_in(
        &a,
        &[
            "emulate",
            "--net",
            "./maps/intersection.net.xml",
            "--fcd",
            "./traces/intersection.fcd.xml",
            "--preset",
            "paper_multipath_free",
            "--out",
            "logs/mf1",
            "--quiet",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let m = read_json(&a.join("logs/mf1/manifest.json"));
    assert_eq!(m["net_path"], "../../maps/intersection.net.xml");
    assert_eq!(m["fcd_path"], "../../traces/intersection.fcd.xml");
    assert_eq!(m["preset"], "paper-multipath-free");
    let (code, _, err) = run_in(
        &a,
        &[
            "run",
            "--logs",
            "logs/mf1",
            "--net",
            "maps/intersection.net.xml",
            "--method",
            "smoothed-static",
            "--out",
            "results/mf1/smoothed_static",
            "--quiet",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let info = read_json(&a.join("results/mf1/smoothed_static/run.json"));
    assert_eq!(info["method"], "smoothed_static");

    // The whole tree moved, scored from elsewhere without --net: the manifest's path is
    // resolved against its own folder.
    let b = tmp.path().join("b");
    copy_tree(&a, &b);
    std::fs::remove_dir_all(&a).unwrap();
    let (code, out, err) = run_in(
        tmp.path(),
        &[
            "score",
            "--logs",
            "b/logs",
            "--results",
            "b/results",
            "--out",
            "b/report",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("scored 1 run ->"), "{out}");
    // An existing report is not overwritten without --force.
    let again = ["score", "--logs", "b/logs", "--results", "b/results"];
    let (code, _, err) = run_in(tmp.path(), &[&again[..], &["--out", "b/report"]].concat());
    assert_eq!(code, 2);
    assert_refused(&err, Path::new("b/report"));
    let (code, _, err) = run_in(
        tmp.path(),
        &[&again[..], &["--out", "b/report", "--force"]].concat(),
    );
    assert_eq!(code, 0, "{err}");

    // The runs copied without the network: the error names the manifest, the path it records
    // and the remedy; --net then works.
    let c = tmp.path().join("c");
    copy_tree(&b.join("logs"), &c.join("logs"));
    copy_tree(&b.join("results"), &c.join("results"));
    let args = ["score", "--logs", "c/logs", "--results", "c/results"];
    let (code, _, err) = run_in(tmp.path(), &[&args[..], &["--out", "c/r1"]].concat());
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for want in [
        "c/logs/mf1/manifest.json",
        "\"../../maps/intersection.net.xml\"",
        "its own folder",
        "c/logs/mf1/../../maps/intersection.net.xml does not exist",
        "pass --net",
    ] {
        assert!(err.contains(want), "{want:?} not in {err}");
    }
    let (code, _, err) = run_in(
        tmp.path(),
        &[
            &args[..],
            &["--out", "c/r2", "--net", net().to_str().unwrap()],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_trace_or_network_of_another_scenario_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let curved_net = root().join("maps/curved.net.xml");
    let curved_fcd = root().join("traces/curved.fcd.xml");
    // emulate: the curved trace on the intersection's network matches none of its lanes.
    let out = tmp.path().join("bad");
    let err = fails(&[
        "emulate",
        "--net",
        net().to_str().unwrap(),
        "--fcd",
        curved_fcd.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("the trace does not match the network")
            && err.contains("0.0 % of its")
            && err.contains("at least 95 %"),
        "{err}"
    );
    assert!(!out.exists());

    // run: the network must be the one the run's truth lies on.
    let logs = tmp.path().join("logs");
    emulate("paper-multipath", 1, &logs.join("i1"));
    let err = fails(&[
        "run",
        "--logs",
        logs.join("i1").to_str().unwrap(),
        "--net",
        curved_net.to_str().unwrap(),
        "--method",
        "spp",
        "--out",
        tmp.path().join("r").to_str().unwrap(),
        "--quiet",
    ]);
    assert!(err.contains("the network does not match this run"), "{err}");
    assert!(!tmp.path().join("r/run.json").exists());

    // score: runs of two scenarios under one --logs are refused, not titled after one.
    ok(&[
        "emulate",
        "--net",
        curved_net.to_str().unwrap(),
        "--fcd",
        curved_fcd.to_str().unwrap(),
        "--out",
        logs.join("c1").to_str().unwrap(),
        "--quiet",
    ]);
    std::fs::create_dir_all(tmp.path().join("results")).unwrap();
    let err = fails(&[
        "score",
        "--logs",
        logs.to_str().unwrap(),
        "--results",
        tmp.path().join("results").to_str().unwrap(),
        "--out",
        tmp.path().join("report").to_str().unwrap(),
    ]);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("holds runs of 2 scenarios")
            && err.contains("curved (network curved.net.xml): 1 run")
            && err.contains("intersection (network intersection.net.xml): 1 run"),
        "{err}"
    );
    assert!(!tmp.path().join("report").exists());
}

#[test]
fn run_errors_say_what_logs_wants_and_name_each_path_once() {
    let tmp = tempfile::tempdir().unwrap();
    let logs = tmp.path().join("logs");
    emulate("paper-multipath", 1, &logs.join("mp1"));
    let run = |logs: &Path, net: &Path| {
        fails(&[
            "run",
            "--logs",
            logs.to_str().unwrap(),
            "--net",
            net.to_str().unwrap(),
            "--method",
            "spp",
            "--out",
            tmp.path().join("r").to_str().unwrap(),
        ])
    };
    // An observation file given as --logs.
    let obs = logs.join("mp1/obs/east.obs");
    let err = run(&obs, &net());
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("--logs")
            && err.contains("is a file, not a directory")
            && err.contains("run directory holding obs/")
            && err.contains("nav.rnx"),
        "{err}"
    );
    assert!(!err.contains("east.obs/obs"), "{err}");
    // A folder of runs given as --logs: batch is suggested.
    let err = run(&logs, &net());
    assert!(
        err.contains("holds 1 run directory") && err.contains("coopnav batch --runs"),
        "{err}"
    );
    // A missing network: its path once, the cause once.
    let nope = tmp.path().join("nope.net.xml");
    let err = run(&logs.join("mp1"), &nope);
    assert_eq!(err.matches("nope.net.xml").count(), 1, "{err}");
    assert_eq!(err.matches("No such file").count(), 1, "{err}");
}

fn reproduce_args(out: &Path, seeds: &str, methods: &str, force: bool) -> Vec<String> {
    let mut a: Vec<String> = [
        "reproduce",
        "--seeds",
        seeds,
        "--methods",
        methods,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]
    .map(String::from)
    .to_vec();
    if force {
        a.push("--force".into());
    }
    a
}

#[test]
fn reproduce_resumes_and_refuses_another_configuration() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let s = ok(&reproduce_args(&out, "1", "spp,ekf", false));
    assert!(!s.contains("resumed"), "{s}");
    let before = files(&out);
    // An interrupted job: its run.json (written last) is missing.
    std::fs::remove_file(out.join("results/paper-multipath-s0001/ekf/run.json")).unwrap();
    let s = ok(&reproduce_args(&out, "1", "spp,ekf", false));
    assert!(
        s.contains("resumed: reused 2 of 2 emulated runs and 3 of 4 (run, method) jobs"),
        "{s}"
    );
    let after = files(&out);
    assert_eq!(
        before.keys().collect::<Vec<_>>(),
        after.keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &before {
        if name.starts_with("results/") && name.ends_with("run.json") {
            // run.json holds the wall time: the same bytes mean the job was reused.
            let redone = name.contains("paper-multipath-s0001/ekf/");
            assert_eq!(after[name] != *bytes, redone, "{name}");
        } else if name.starts_with("logs/") {
            assert!(after[name] == *bytes, "{name} was rewritten");
        }
    }
    assert_eq!(
        without_timings(&before["report.json"]),
        without_timings(&after["report.json"])
    );
    // Another configuration than the one on disk is refused, naming what differs.
    for (seeds, methods, want) in [
        (
            "1",
            "spp",
            "methods: [\"spp\",\"ekf\"] on disk, [\"spp\"] now",
        ),
        ("2", "spp,ekf", "seeds: 1 on disk, 2 now"),
    ] {
        let err = fails(&reproduce_args(&out, seeds, methods, false));
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(want) && err.contains("--force"), "{err}");
    }
    // --force starts again with the new configuration.
    ok(&reproduce_args(&out, "1", "spp", true));
    assert!(!out.join("results/paper-multipath-s0001/ekf").exists());
    assert!(out
        .join("results/paper-multipath-s0001/spp/run.json")
        .is_file());
}

#[test]
fn reproduce_shows_the_papers_figures_only_for_the_papers_scenario() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("curved");
    let s = ok(&[
        "reproduce",
        "--net",
        root().join("maps/curved.net.xml").to_str().unwrap(),
        "--fcd",
        root().join("traces/curved.fcd.xml").to_str().unwrap(),
        "--seeds",
        "1",
        "--methods",
        "spp",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(
        s.contains("Horizontal RMS error (m) on curved: coopnav (one seed)"),
        "{s}"
    );
    // The table (the lines before its notes) has no paper column.
    let table: Vec<&str> = s.lines().take_while(|l| !l.starts_with('(')).collect();
    assert!(table.len() >= 5, "{s}");
    assert!(table.iter().all(|l| !l.contains("paper")), "{s}");
    assert!(!s.contains("Table 2") && !s.contains('±'), "{s}");
}

#[test]
fn reproduce_runs_a_scenario_suite_as_one_job_with_one_matrix() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("suite");
    let args = |extra: &[&str]| -> Vec<String> {
        let mut a: Vec<String> = [
            "reproduce",
            "--scenario",
            "intersection,skewed",
            "--presets",
            "realistic,paper-multipath",
            "--seeds",
            "1",
            "--methods",
            "spp",
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ]
        .map(String::from)
        .to_vec();
        a.extend(extra.iter().map(|s| s.to_string()));
        a
    };
    let s = ok(&args(&[]));
    // One matrix: every (scenario, preset) a line, the paper's presets first.
    let lines: Vec<&str> = s.lines().collect();
    let at = |sc: &str, nm: &str| {
        lines
            .iter()
            .position(|l| l.starts_with(sc) && l.contains(nm))
            .unwrap_or_else(|| panic!("no {sc} / {nm} line in\n{s}"))
    };
    assert!(at("intersection", "paper-multipath") < at("intersection", "realistic"));
    assert!(at("intersection", "realistic") < at("skewed", "paper-multipath"));
    // Each scenario has its own full report; the suite's rows carry their scenario.
    for sc in ["intersection", "skewed"] {
        let r: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join(sc).join("report.json")).unwrap())
                .unwrap();
        assert_eq!(r["scenario"], sc);
        assert!(out.join(sc).join("reproduce.json").is_file());
    }
    let suite: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("report.json")).unwrap()).unwrap();
    let rows = suite["results"].as_array().unwrap();
    assert_eq!(rows.len(), 4, "{suite}");
    for row in rows {
        for key in [
            "scenario",
            "noise_model",
            "method",
            "runs",
            "horizontal_rms_m",
        ] {
            assert!(row.get(key).is_some(), "{key} missing in {row}");
        }
    }
    assert_eq!(
        suite["scenarios"],
        serde_json::json!(["intersection", "skewed"])
    );
    // By default only what scoring reads and the plots: no MCAP or TUM file.
    let written = files(&out);
    assert!(written.keys().any(|k| k.ends_with("estimates.csv")));
    assert!(written.keys().any(|k| k.starts_with("skewed/plots/")));
    assert!(
        !written
            .keys()
            .any(|k| k.ends_with(".mcap") || k.ends_with(".tum")),
        "{:?}",
        written.keys()
    );
    // A rerun resumes every job of both scenarios.
    let s = ok(&args(&[]));
    assert!(
        s.contains("resumed: reused 4 of 4 emulated runs and 4 of 4 (run, method) jobs"),
        "{s}"
    );
    // Anything else at the top of the suite's directory is refused.
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let err = fails(&args(&[]));
    assert!(err.contains("notes.txt"), "{err}");
    // A scenario named twice, and an unknown one, are refused up front.
    let mut twice = args(&[]);
    twice[2] = "skewed,skewed".into();
    assert!(fails(&twice).contains("given twice"));
    let mut unknown = args(&[]);
    unknown[2] = "atlantis".into();
    assert!(fails(&unknown).contains("not a shipped scenario"));
}

/// A mixed GPS + Galileo run (`emulate --systems GE`) with `run --systems G` gives every
/// estimator exactly the results of its GPS-only twin (the same files with the Galileo
/// observations, ephemerides and truth taken out): the pipeline selects the systems in one
/// place (`pipeline::ObsStream`).
#[test]
fn a_mixed_gps_galileo_run_gives_every_method_the_results_of_its_gps_only_twin() {
    use coopnav::gnss::rinex::{read_nav, write_nav};
    use coopnav::gnss::truth::{read_truth, write_truth};
    use coopnav::gnss::System;
    let tmp = tempfile::tempdir().unwrap();
    let mixed = tmp.path().join("mixed/run");
    emulate_with("realistic", 3, &mixed, &["--systems", "GE"]);
    // The twin: same run directory name, GPS only.
    let twin = tmp.path().join("twin/run");
    write_gps_only_obs(&mixed, &twin);
    for (name, bytes) in files(&mixed) {
        let (from, to) = (mixed.join(&name), twin.join(&name));
        if name.starts_with("obs/") {
            continue;
        } else if name == "nav.rnx" {
            let mut nav = read_nav(&from).unwrap();
            nav.ephemerides.retain(|e| e.sat.system == System::Gps);
            nav.iono_gal = None;
            write_nav(std::fs::File::create(&to).unwrap(), &nav).unwrap();
        } else if !name.starts_with("truth/") {
            std::fs::write(&to, bytes).unwrap();
        }
    }
    let mut truth = read_truth(&mixed).unwrap();
    assert!(truth
        .common_bias
        .iter()
        .any(|c| c.sat.system == System::Galileo));
    truth.common_bias.retain(|c| c.sat.system == System::Gps);
    truth.multipath.retain(|m| m.sat.system == System::Gps);
    write_truth(&twin.join("truth"), &truth).unwrap();
    for m in coopnav::score::report::METHOD_ORDER {
        let mut got = Vec::new();
        for logs in [&mixed, &twin] {
            let out = logs.parent().unwrap().join(format!("results/{m}"));
            ok(&[
                "run",
                "--logs",
                logs.to_str().unwrap(),
                "--net",
                net().to_str().unwrap(),
                "--method",
                m,
                "--systems",
                "G",
                "--out",
                out.to_str().unwrap(),
            ]);
            got.push(
                ["estimates.csv", "common_bias.csv"].map(|f| std::fs::read(out.join(f)).unwrap()),
            );
        }
        assert!(!got[0][0].is_empty());
        assert!(
            got[0] == got[1],
            "{m}: the mixed run's results differ from the twin's"
        );
    }
}

/// `--outputs ...,diagnostics,geojson`: per vehicle the diagnostics tables (one row per
/// satellite and epoch, one per epoch with DOPs and counts) and the `/diagnostics/*` MCAP
/// topics, which the independent Python checks read and validate; `tracks.geojson` is valid
/// RFC 7946 near the estimates; the estimates themselves are byte for byte those of a run
/// without diagnostics; and `coopnav plot` draws each vehicle's three plots.
#[test]
fn diagnostics_and_geojson_outputs_are_written_checked_and_plotted() {
    let tmp = tempfile::tempdir().unwrap();
    let logs = tmp.path().join("logs/real1");
    emulate("realistic", 1, &logs);
    for m in ["spp", "rbpf"] {
        let plain = tmp.path().join("plain").join(m);
        let out = tmp.path().join("results").join(m);
        for (dir, outputs) in [(&plain, "csv,mcap"), (&out, "csv,mcap,diagnostics,geojson")] {
            ok(&[
                "run",
                "--logs",
                logs.to_str().unwrap(),
                "--net",
                net().to_str().unwrap(),
                "--method",
                m,
                "--out",
                dir.to_str().unwrap(),
                "--outputs",
                outputs,
                "--quiet",
            ]);
        }
        let est = std::fs::read(out.join("estimates.csv")).unwrap();
        assert!(
            est == std::fs::read(plain.join("estimates.csv")).unwrap(),
            "{m}: estimates changed"
        );
        for v in ["east", "west", "north", "south"] {
            let sats = std::fs::read_to_string(out.join(format!("{v}.diagnostics.csv"))).unwrap();
            let dop = std::fs::read_to_string(out.join(format!("{v}.dop.csv"))).unwrap();
            assert!(sats.starts_with(
                "gps_week,gps_tow_s,sat,azimuth_deg,elevation_deg,snr_dbhz,residual_m,used_share,status\n"
            ));
            // One DOP row per estimate of the vehicle.
            let n_est = String::from_utf8_lossy(&est)
                .lines()
                .filter(|l| l.starts_with(&format!("{v},")))
                .count();
            assert_eq!(dop.lines().count() - 1, n_est, "{m} {v}");
            // Every satellite row has a status, a share in [0, 1] and the emulated C/N0.
            let mut used = 0;
            for l in sats.lines().skip(1) {
                let f: Vec<&str> = l.split(',').collect();
                assert_eq!(f.len(), 9, "{l}");
                let share: f64 = f[7].parse().unwrap();
                assert!((0.0..=1.0).contains(&share), "{l}");
                assert!(["used", "rejected", "masked"].contains(&f[8]), "{l}");
                let snr: f64 = f[5].parse().unwrap();
                assert!((20.0..=60.0).contains(&snr), "{l}");
                used += usize::from(f[8] == "used");
            }
            assert!(used > 4 * n_est, "{m} {v}: {used} used pseudo-ranges");
        }
        let Some(venv) = common::venv_for_extra_check() else {
            continue;
        };
        let files: Vec<_> = ["east", "west", "north", "south"]
            .iter()
            .map(|v| out.join(format!("{v}.mcap")))
            .collect();
        let mut cmd = std::process::Command::new(venv.join("bin/python"));
        cmd.arg(common::root().join("tests/py/check_mcap.py"))
            .args(["--require", "/diagnostics/satellites"])
            .args(["--require", "/diagnostics/dop"])
            .args(&files);
        let (code, stdout, stderr) = common::run(&mut cmd);
        assert_eq!(code, 0, "check_mcap.py failed on {m}:\n{stdout}\n{stderr}");
        assert_eq!(stdout.lines().filter(|l| l.starts_with("OK ")).count(), 4);
        // GeoJSON: every position within 5 km of the first estimate (lon, lat order).
        let first = String::from_utf8_lossy(&est)
            .lines()
            .nth(1)
            .unwrap()
            .to_string();
        let f: Vec<&str> = first.split(',').collect();
        // `--near=`: a negative longitude must not read as an option.
        let near = format!("--near={},{},5", f[8], f[7]);
        let mut cmd = std::process::Command::new(venv.join("bin/python"));
        cmd.arg(common::root().join("tests/py/check_geojson.py"))
            .arg(&near)
            .arg(out.join("tracks.geojson"));
        let (code, stdout, stderr) = common::run(&mut cmd);
        assert_eq!(
            code, 0,
            "check_geojson.py failed on {m}:\n{stdout}\n{stderr}"
        );
        assert!(
            stdout.contains("estimate=4") && stdout.contains("truth=4"),
            "{stdout}"
        );
    }
    let plots = tmp.path().join("plots");
    let s = ok(&[
        "plot",
        "--results",
        tmp.path().join("results/rbpf").to_str().unwrap(),
        "--logs",
        logs.to_str().unwrap(),
        "--out",
        plots.to_str().unwrap(),
    ]);
    assert!(s.contains("24 plot files"), "{s}");
    for v in ["east", "west", "north", "south"] {
        for p in ["skyplot", "dop", "residuals"] {
            for ext in ["svg", "png"] {
                let f = plots.join(format!("{v}_{p}.{ext}"));
                assert!(std::fs::metadata(&f).unwrap().len() > 1000, "{f:?}");
            }
        }
    }
}

/// The GeoJSON checker can fail: longitude and latitude swapped are refused.
#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn swapped_geojson_coordinates_are_caught_by_the_python_check() {
    let venv = common::venv();
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("t.geojson");
    let doc = |a: f64, b: f64| {
        format!(
            "{{\"type\":\"FeatureCollection\",\"features\":[{{\"type\":\"Feature\",\
             \"properties\":{{\"kind\":\"estimate\"}},\"geometry\":{{\"type\":\"LineString\",\
             \"coordinates\":[[{a},{b}],[{a},{b}]]}}}}]}}"
        )
    };
    let check = |text: String| {
        std::fs::write(&p, text).unwrap();
        let mut cmd = std::process::Command::new(venv.join("bin/python"));
        cmd.arg(common::root().join("tests/py/check_geojson.py"))
            .arg("--near=-83.5,42.3,5")
            .arg(&p);
        common::run(&mut cmd).0
    };
    assert_eq!(check(doc(-83.5, 42.3)), 0);
    assert_ne!(check(doc(42.3, -83.5)), 0);
}

/// `coopnav run` on a mixed GPS + Galileo log (`emulate --systems GE`): by default both
/// systems (the diagnostics show Galileo satellites used, and G05 beside E05 at one epoch);
/// with `--systems G` exactly the files of its GPS-only twin (the same OBS files without
/// their Galileo observations), byte for byte; and `--systems E` on the twin names what is
/// missing.
#[test]
fn run_uses_galileo_on_a_mixed_log_and_systems_g_gives_the_gps_only_results() {
    let tmp = tempfile::tempdir().unwrap();
    let (g, ge) = (tmp.path().join("g"), tmp.path().join("ge"));
    emulate_with("realistic", 1, &ge, &["--systems", "GE"]);
    // The GPS-only twin: every OBS file without Galileo, the same NAV file.
    write_gps_only_obs(&ge, &g);
    std::fs::copy(ge.join("nav.rnx"), g.join("nav.rnx")).unwrap();
    let net_path = net();
    for method in ["ekf", "rbpf"] {
        let run = |logs: &Path, name: &str, extra: &[&str]| -> PathBuf {
            let out = tmp.path().join(format!("{method}_{name}"));
            let mut args = vec![
                "run",
                "--logs",
                logs.to_str().unwrap(),
                "--net",
                net_path.to_str().unwrap(),
                "--method",
                method,
                "--out",
                out.to_str().unwrap(),
                "--outputs",
                "csv,diagnostics",
                "--quiet",
            ];
            args.extend(extra);
            ok(&args);
            out
        };
        let gps = run(&g, "g", &[]);
        let mixed_g = run(&ge, "ge_g", &["--systems", "G"]);
        let mixed = run(&ge, "ge", &[]);
        let (a, b) = (files(&gps), files(&mixed_g));
        for (name, bytes) in a.iter().filter(|(n, _)| n.as_str() != "run.json") {
            assert!(
                b.get(name) == Some(bytes),
                "{method}: {name} differs with --systems G"
            );
        }
        assert_eq!(a.len(), b.len(), "{method}");
        let d = std::fs::read_to_string(mixed.join("east.diagnostics.csv")).unwrap();
        let used = |sys: char| {
            (d.lines())
                .filter(|l| l.split(',').nth(2).is_some_and(|s| s.starts_with(sys)))
                .filter(|l| l.ends_with(",used"))
                .count()
        };
        assert!(
            used('E') > 1000,
            "{method}: {} Galileo rows used",
            used('E')
        );
        assert!(used('G') > 1000, "{method}: {} GPS rows used", used('G'));
        // One epoch holds both satellites of one number, as two rows.
        let mut by_epoch: BTreeMap<String, Vec<String>> = BTreeMap::new();
        for l in d.lines().skip(1) {
            let f: Vec<&str> = l.split(',').collect();
            let epoch = format!("{},{}", f[0], f[1]);
            by_epoch.entry(epoch).or_default().push(f[2].to_string());
        }
        let pair = by_epoch.values().any(|sats| {
            sats.iter()
                .any(|s| s.starts_with('G') && sats.contains(&s.replacen('G', "E", 1)))
        });
        assert!(pair, "{method}: no epoch with Gnn and Enn");
        if method == "rbpf" {
            // Common biases of both systems at one epoch, GPS n as `n` and Galileo n as `Enn`.
            let c = std::fs::read_to_string(mixed.join("common_bias.csv")).unwrap();
            let mut by_epoch: BTreeMap<String, Vec<String>> = BTreeMap::new();
            for l in c.lines().skip(1) {
                let f: Vec<&str> = l.split(',').collect();
                by_epoch
                    .entry(format!("{},{}", f[0], f[1]))
                    .or_default()
                    .push(f[2].into());
            }
            let pair = by_epoch.values().any(|sats| {
                (sats.iter()).any(|s| {
                    s.parse::<u8>()
                        .is_ok_and(|n| sats.contains(&format!("E{n:02}")))
                })
            });
            assert!(
                pair,
                "no epoch with the common biases of G n and E n: {c:.300}"
            );
        }
    }
    let err = fails(&[
        "run",
        "--logs",
        g.to_str().unwrap(),
        "--net",
        net().to_str().unwrap(),
        "--method",
        "ekf",
        "--systems",
        "E",
        "--out",
        tmp.path().join("e").to_str().unwrap(),
        "--quiet",
    ]);
    assert!(err.contains("no GALILEO (E)"), "{err}");
}
