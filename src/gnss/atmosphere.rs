//! Atmosphere models: the GPS broadcast (Klobuchar) ionosphere and the Saastamoinen
//! troposphere with a standard atmosphere.
//!
//! # References
//! - IS-GPS-200, 20.3.3.5.2.5 (Klobuchar algorithm, semicircle units).
//! - Saastamoinen (1972); standard atmosphere and mapping as in RTKLIB's `tropmodel`
//!   (humidity 0.7), so that coopnav's and RTKLIB's corrections agree.
use std::f64::consts::PI;

/// Klobuchar L1 ionospheric delay (m) for a receiver at geodetic latitude/longitude (rad),
/// a satellite at azimuth/elevation (rad), GPS seconds of week `tow_s`.
pub fn klobuchar_delay_m(
    alpha: &[f64; 4],
    beta: &[f64; 4],
    lat_rad: f64,
    lon_rad: f64,
    az_rad: f64,
    el_rad: f64,
    tow_s: f64,
) -> f64 {
    let el_sc = el_rad / PI;
    // Earth-centred angle (semicircles).
    let psi = 0.0137 / (el_sc + 0.11) - 0.022;
    let mut phi_i = lat_rad / PI + psi * az_rad.cos();
    phi_i = phi_i.clamp(-0.416, 0.416);
    let lam_i = lon_rad / PI + psi * az_rad.sin() / (phi_i * PI).cos();
    let phi_m = phi_i + 0.064 * ((lam_i - 1.617) * PI).cos();
    let mut t = 43_200.0 * lam_i + tow_s;
    t -= (t / 86_400.0).floor() * 86_400.0;
    let f = 1.0 + 16.0 * (0.53 - el_sc).powi(3);
    let amp = (alpha[0] + phi_m * (alpha[1] + phi_m * (alpha[2] + phi_m * alpha[3]))).max(0.0);
    let per = (beta[0] + phi_m * (beta[1] + phi_m * (beta[2] + phi_m * beta[3]))).max(72_000.0);
    let x = 2.0 * PI * (t - 50_400.0) / per;
    let delay_s = if x.abs() < 1.57 {
        f * (5e-9 + amp * (1.0 - x * x / 2.0 + x.powi(4) / 24.0))
    } else {
        f * 5e-9
    };
    delay_s * super::C_MPS
}

/// Saastamoinen zenith-mapped tropospheric delay (m) with a standard atmosphere, for a
/// receiver at `height_m` (ellipsoidal, used as orthometric) and latitude `lat_rad`, at
/// elevation `el_rad`. Returns 0 for receivers far outside the troposphere model's range.
pub fn saastamoinen_delay_m(lat_rad: f64, height_m: f64, el_rad: f64) -> f64 {
    if !(-100.0..=1e4).contains(&height_m) || el_rad <= 0.0 {
        return 0.0;
    }
    let hgt = height_m.max(0.0);
    let humi = 0.7;
    let pres = 1013.25 * (1.0 - 2.2557e-5 * hgt).powf(5.2568);
    let temp = 15.0 - 6.5e-3 * hgt + 273.16;
    let e = 6.108 * humi * ((17.15 * temp - 4684.0) / (temp - 38.45)).exp();
    let z = PI / 2.0 - el_rad;
    let trph =
        0.0022768 * pres / (1.0 - 0.00266 * (2.0 * lat_rad).cos() - 0.00028 * hgt / 1e3) / z.cos();
    let trpw = 0.002277 * (1255.0 / temp + 0.05) * e / z.cos();
    trph + trpw
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saastamoinen_zenith_is_about_2_4_m_at_sea_level() {
        let d = saastamoinen_delay_m(45f64.to_radians(), 0.0, PI / 2.0);
        assert!((d - 2.4).abs() < 0.1, "{d}");
        let low = saastamoinen_delay_m(45f64.to_radians(), 0.0, 10f64.to_radians());
        assert!(low > 5.0 * d && low < 6.5 * d);
    }

    #[test]
    fn klobuchar_night_floor_and_day_peak() {
        // Coefficients from RTKLIB's 07590920.05n header.
        let a = [0.1676e-07, 0.2235e-07, -0.1192e-06, -0.1192e-06];
        let b = [0.1208e+06, 0.1310e+06, -0.1310e+06, -0.1966e+06];
        let lat = 35f64.to_radians();
        let lon = 139f64.to_radians();
        // Local 14:00 is the peak; local 02:00 is the 5 ns night floor (times the obliquity).
        let noon = klobuchar_delay_m(
            &a,
            &b,
            lat,
            lon,
            0.0,
            PI / 2.0,
            (14.0 - 139.0 / 15.0) * 3600.0 + 86_400.0,
        );
        let night = klobuchar_delay_m(
            &a,
            &b,
            lat,
            lon,
            0.0,
            PI / 2.0,
            (2.0 - 139.0 / 15.0 + 24.0) * 3600.0,
        );
        assert!((night - 5e-9 * super::super::C_MPS).abs() < 0.01, "{night}");
        assert!(noon > night);
    }
}
