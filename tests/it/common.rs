//! Helpers shared by the integration tests.
#![allow(dead_code)]
use std::path::PathBuf;
use std::process::Command;

/// The crate's root directory.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `../shared/testdata` beside the checkout, or `None` (with a note) where it is absent.
/// In CI (`CI` set) its absence is a failure, not a skip.
pub fn testdata() -> Option<PathBuf> {
    let p = root().join("../shared/testdata");
    if p.is_dir() {
        Some(p)
    } else if std::env::var_os("CI").is_some() {
        panic!("../shared/testdata is missing in CI");
    } else {
        eprintln!("note: ../shared/testdata not found beside the checkout: test skipped");
        None
    }
}

/// The Python virtualenv with SUMO and the check tools (`$COOPNAV_VENV`, else `.venv` in the
/// crate root), or `None` (with a note) where it is absent. In CI its absence is a failure.
pub fn venv() -> Option<PathBuf> {
    let p = std::env::var_os("COOPNAV_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join(".venv"));
    if p.join("bin/python").exists() {
        Some(p)
    } else if std::env::var_os("CI").is_some() {
        panic!(
            "Python virtualenv {} missing in CI (.ci/install.sh makes it)",
            p.display()
        );
    } else {
        eprintln!(
            "note: no virtualenv at {} (run .ci/install.sh): test skipped",
            p.display()
        );
        None
    }
}

/// Whether RTKLIB's `rnx2rtkp` can be run; where it cannot, says so (the test is skipped).
/// In CI (`CI` set) its absence is a failure, not a skip.
pub fn rnx2rtkp_available() -> bool {
    if Command::new("rnx2rtkp").arg("-?").output().is_ok() {
        return true;
    }
    assert!(std::env::var_os("CI").is_none(), "rnx2rtkp missing in CI");
    eprintln!("note: rnx2rtkp not installed: test skipped");
    false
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
