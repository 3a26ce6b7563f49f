//! Helpers shared by the integration tests.
#![allow(dead_code)]
use std::path::PathBuf;
use std::process::Command;

/// The crate's root directory.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

// Tests that need an outside input carry an attribute set by `build.rs` when the input was
// missing at build time, so cargo's summary counts them as ignored and gives the reason:
//
//     #[cfg_attr(coopnav_no_testdata, ignore = "needs ../shared/testdata beside the checkout")]
//     #[cfg_attr(coopnav_no_venv, ignore = "needs the virtualenv (.ci/install.sh)")]
//     #[cfg_attr(coopnav_no_rnx2rtkp, ignore = "needs RTKLIB's rnx2rtkp (.ci/install.sh)")]
//     #[cfg_attr(coopnav_no_chromium, ignore = "needs chromium (.ci/install.sh)")]
//
// Under CI (`CI` set) build.rs sets none of them, so the helpers below fail the test instead.

/// Fails the test: `what` is missing. Reached under CI, or when the input went away after the
/// tests were built (build.rs then reruns at the next build).
fn missing(what: &str) -> ! {
    if std::env::var_os("CI").is_some() {
        panic!("{what} is missing in CI (.ci/install.sh provides it)");
    }
    panic!("{what} is missing; rebuild the tests so that the tests needing it are ignored");
}

/// `../shared/testdata` beside the checkout (tests using it carry
/// `cfg_attr(coopnav_no_testdata, ignore = ...)`).
pub fn testdata() -> PathBuf {
    let p = root().join("../shared/testdata");
    if !p.is_dir() {
        missing("../shared/testdata");
    }
    p
}

/// Where the Python virtualenv with SUMO and the check tools is: `$COOPNAV_VENV`, else `.venv`
/// in the crate root (build.rs looks in the same place).
fn venv_path() -> PathBuf {
    std::env::var_os("COOPNAV_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join(".venv"))
}

/// The Python virtualenv (tests using it carry `cfg_attr(coopnav_no_venv, ignore = ...)`).
pub fn venv() -> PathBuf {
    let p = venv_path();
    if !p.join("bin/python").exists() {
        missing(&format!("the Python virtualenv {}", p.display()));
    }
    p
}

/// The virtualenv for an extra check inside a test that does more than that check: `None`
/// when build.rs found none (the check is left out, with a note), else as [`venv`].
pub fn venv_for_extra_check() -> Option<PathBuf> {
    if cfg!(coopnav_no_venv) {
        eprintln!(
            "note: no virtualenv at {} when the tests were built: extra check left out",
            venv_path().display()
        );
        return None;
    }
    Some(venv())
}

/// Fails the test unless RTKLIB's `rnx2rtkp` can be run (tests using it carry
/// `cfg_attr(coopnav_no_rnx2rtkp, ignore = ...)`).
pub fn require_rnx2rtkp() {
    if Command::new("rnx2rtkp").arg("-?").output().is_err() {
        missing("RTKLIB's rnx2rtkp");
    }
}

/// Fails the test unless Debian's `chromium` can be run (tests using it carry
/// `cfg_attr(coopnav_no_chromium, ignore = ...)`).
pub fn require_chromium() {
    if Command::new("chromium").arg("--version").output().is_err() {
        missing("chromium");
    }
}

/// The `coopnav` binary under test.
pub fn coopnav() -> Command {
    Command::new(env!("CARGO_BIN_EXE_coopnav"))
}

/// Runs a command and returns (exit code, stdout, stderr).
pub fn run(cmd: &mut Command) -> (i32, String, String) {
    let out = cmd.output().expect("failed to start command");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A JSON document with its wall-clock fields (`run_time_s`, `epochs_per_s`) removed, at any
/// depth: what two runs of the same inputs must agree on.
pub fn without_timings(bytes: &[u8]) -> serde_json::Value {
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
    let mut v: serde_json::Value = serde_json::from_slice(bytes).expect("a JSON document");
    strip(&mut v);
    v
}
