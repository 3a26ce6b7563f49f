//! The SUMO network reader on arbitrary bytes: an error or a map whose every number is finite
//! and in range, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(map) = coopnav::sumo::parse_net(data, "fuzz.net.xml") {
        for n in map
            .location
            .net_offset_m
            .iter()
            .chain(&map.location.conv_boundary)
            .chain(&map.location.orig_boundary)
        {
            assert!(n.is_finite(), "location number {n}");
        }
        for l in &map.lanes {
            assert!(
                l.width_m.is_finite() && l.width_m > 0.0,
                "width {}",
                l.width_m
            );
            assert!(
                l.speed_mps.is_finite() && l.speed_mps > 0.0,
                "speed {}",
                l.speed_mps
            );
            assert!(
                l.length_m.is_finite() && l.length_m > 0.0,
                "length {}",
                l.length_m
            );
            assert!(l.shape.len() >= 2);
            for p in &l.shape {
                assert!(p[0].is_finite() && p[1].is_finite(), "point {p:?}");
            }
            for z in l.z_m.iter().flatten() {
                assert!(z.is_finite(), "z {z}");
            }
        }
    }
});
