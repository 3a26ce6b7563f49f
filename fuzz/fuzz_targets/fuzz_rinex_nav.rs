//! The RINEX navigation reader on arbitrary bytes: an error or ephemerides whose every field is
//! finite, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(nav) = coopnav::gnss::rinex::parse_nav(data, "fuzz.nav") {
        for e in &nav.ephemerides {
            assert!(e.toc.tow_s.is_finite(), "toc {:?}", e.toc);
            for v in [
                e.af0_s,
                e.af1,
                e.af2,
                e.iode,
                e.crs_m,
                e.delta_n_rad_s,
                e.m0_rad,
                e.cuc_rad,
                e.e,
                e.cus_rad,
                e.sqrt_a,
                e.toe_s,
                e.cic_rad,
                e.omega0_rad,
                e.cis_rad,
                e.i0_rad,
                e.crc_m,
                e.omega_rad,
                e.omega_dot_rad_s,
                e.idot_rad_s,
                e.codes_l2,
                e.l2p_flag,
                e.sv_accuracy_m,
                e.sv_health,
                e.tgd_s,
                e.iodc,
                e.transmission_time_s,
                e.fit_interval_h,
            ] {
                assert!(v.is_finite(), "ephemeris field {v} in {e:?}");
            }
        }
        for c in nav.iono_alpha.iter().chain(&nav.iono_beta).flatten() {
            assert!(c.is_finite());
        }
    }
});
