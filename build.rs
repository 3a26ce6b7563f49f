//! Tells the integration tests which outside inputs are missing, so that the tests needing
//! them show as `ignored` (with the reason) in cargo's summary instead of passing silently:
//!
//! | cfg | set when |
//! | --- | --- |
//! | `coopnav_no_testdata` | `../shared/testdata` is not a directory beside the checkout |
//! | `coopnav_no_venv` | `$COOPNAV_VENV` (else `.venv`) has no `bin/python` |
//! | `coopnav_no_rnx2rtkp` | no executable `rnx2rtkp` on `PATH` |
//! | `coopnav_no_chromium` | no executable `chromium` on `PATH` (Debian's package) |
//!
//! Under CI (`CI` set) none is set: there a missing input fails the tests that need it.
//!
//! Cargo reruns this script when `CI`, `COOPNAV_VENV` or `PATH` change, or when an input that
//! was present changes or goes. An input that appears later is seen after `touch build.rs`
//! (watching a path that does not exist would make cargo rebuild the crate on every build).
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    for var in ["CI", "COOPNAV_VENV", "PATH"] {
        println!("cargo::rerun-if-env-changed={var}");
    }
    for cfg in [
        "coopnav_no_testdata",
        "coopnav_no_venv",
        "coopnav_no_rnx2rtkp",
        "coopnav_no_chromium",
    ] {
        println!("cargo::rustc-check-cfg=cfg({cfg})");
    }
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let ci = std::env::var_os("CI").is_some();
    let testdata = root.join("../shared/testdata");
    let venv_python = std::env::var_os("COOPNAV_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join(".venv"))
        .join("bin/python");
    let on_path = |name: &str| {
        std::env::var_os("PATH").and_then(|paths| {
            std::env::split_paths(&paths)
                .map(|d| d.join(name))
                .find(|p| is_executable(p))
        })
    };
    let inputs: [(&str, Option<PathBuf>); 4] = [
        ("coopnav_no_testdata", testdata.is_dir().then_some(testdata)),
        (
            "coopnav_no_venv",
            venv_python.exists().then_some(venv_python),
        ),
        ("coopnav_no_rnx2rtkp", on_path("rnx2rtkp")),
        ("coopnav_no_chromium", on_path("chromium")),
    ];
    for (cfg, found) in inputs {
        match found {
            Some(p) => println!("cargo::rerun-if-changed={}", p.display()),
            None if !ci => println!("cargo::rustc-cfg={cfg}"),
            None => {}
        }
    }
}

fn is_executable(p: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        p.metadata()
            .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    }
    #[cfg(not(unix))]
    {
        p.is_file()
    }
}
