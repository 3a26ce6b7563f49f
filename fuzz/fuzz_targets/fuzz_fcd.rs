//! The SUMO FCD reader on arbitrary bytes: an error or trajectories whose every number is
//! finite, times strictly increasing per vehicle, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(t) = coopnav::sumo::parse_fcd(data, "fuzz.fcd.xml") {
        for v in &t.vehicles {
            let mut last = f64::NEG_INFINITY;
            for s in &v.samples {
                assert!(
                    s.time_s.is_finite() && s.time_s > last,
                    "time {} after {last}",
                    s.time_s
                );
                last = s.time_s;
                assert!(
                    s.x_m.is_finite() && s.y_m.is_finite(),
                    "x {} y {}",
                    s.x_m,
                    s.y_m
                );
                assert!(s.z_m.is_finite(), "z {}", s.z_m);
                assert!(s.angle_deg.is_finite(), "angle {}", s.angle_deg);
                assert!(s.speed_mps.is_finite(), "speed {}", s.speed_mps);
                assert!(
                    s.lane == coopnav::sumo::NO_LANE || (s.lane as usize) < t.lane_ids.len(),
                    "lane index {}",
                    s.lane
                );
            }
        }
    }
});
