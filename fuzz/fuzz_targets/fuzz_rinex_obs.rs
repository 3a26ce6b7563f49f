//! The RINEX observation reader on arbitrary bytes: an error or a log whose every value is
//! finite and whose epochs increase in time, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(log) = coopnav::gnss::rinex::parse_obs(data, "fuzz.obs") {
        let mut prev: Option<coopnav::frames::GpsTime> = None;
        for e in &log.epochs {
            assert!(e.time.tow_s.is_finite(), "epoch time {:?}", e.time);
            if let Some(p) = prev {
                assert!(e.time.diff_s(&p) > 0.0, "epoch {:?} after {:?}", e.time, p);
            }
            prev = Some(e.time);
            for s in &e.sats {
                assert!(
                    s.pseudorange_m.is_finite(),
                    "pseudo-range {}",
                    s.pseudorange_m
                );
                assert!(s.doppler_hz.is_none_or(f64::is_finite));
                assert!(s.snr_dbhz.is_none_or(f64::is_finite));
            }
        }
    }
});
