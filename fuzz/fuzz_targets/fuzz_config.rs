//! The estimator configuration parser on arbitrary text: an error or a configuration that
//! validates and survives `to_toml_string` -> `from_toml_str` unchanged, never a panic.
#![no_main]
use coopnav::estimate::config::EstimatorConfig;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(c) = EstimatorConfig::from_toml_str(&text, "fuzz.toml") {
        c.validate().expect("a parsed configuration validates");
        let printed = c.to_toml_string();
        let back = EstimatorConfig::from_toml_str(&printed, "printed.toml")
            .expect("the printed configuration parses");
        assert_eq!(back, c, "round trip through\n{printed}");
    }
});
