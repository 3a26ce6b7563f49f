//! GPS time: week number and seconds of week, with conversions to the calendar form RINEX
//! uses (GPS time scale, no leap seconds) and to UTC nanoseconds for log timestamps.
use serde::{Deserialize, Serialize};

/// Seconds in a GPS week.
pub const SECONDS_PER_WEEK: f64 = 604_800.0;
/// GPS - UTC in seconds since 2017-01-01 (IERS Bulletin C: no leap second added since).
pub const GPS_LEAP_SECONDS_2017: i64 = 18;

/// A GPS time: full week number since 1980-01-06 and seconds of week.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Serialize, Deserialize, Default)]
pub struct GpsTime {
    /// GPS week (full, not modulo 1024).
    pub week: i32,
    /// Seconds of week, in [0, 604800).
    pub tow_s: f64,
}

/// Days from 1970-01-01 to the given proleptic Gregorian date (Howard Hinnant's algorithm).
fn days_from_civil(y: i64, m: u32, d: u32) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = if y >= 0 { y } else { y - 399 } / 400;
    let yoe = y - era * 400;
    let mp = (m as i64 + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d as i64 - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

/// Inverse of [`days_from_civil`].
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = if z >= 0 { z } else { z - 146_096 } / 146_097;
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

/// Days between 1970-01-01 and the GPS epoch 1980-01-06.
const GPS_EPOCH_UNIX_DAYS: i64 = 3657;

impl GpsTime {
    /// A time from week and seconds of week, normalising the seconds into [0, 604800).
    pub fn new(week: i32, tow_s: f64) -> Self {
        GpsTime { week, tow_s }.normalized()
    }

    fn normalized(self) -> Self {
        let shift = (self.tow_s / SECONDS_PER_WEEK).floor();
        GpsTime {
            week: self.week + shift as i32,
            tow_s: self.tow_s - shift * SECONDS_PER_WEEK,
        }
    }

    /// From a calendar date and time of day in the GPS time scale (as RINEX epochs are written).
    ///
    /// ```
    /// use coopnav::frames::GpsTime;
    /// let t = GpsTime::from_calendar(1980, 1, 6, 0, 0, 0.0);
    /// assert_eq!((t.week, t.tow_s), (0, 0.0));
    /// let t = GpsTime::from_calendar(2005, 4, 2, 0, 0, 0.0);
    /// assert_eq!((t.week, t.tow_s), (1316, 518_400.0));
    /// ```
    pub fn from_calendar(
        year: i64,
        month: u32,
        day: u32,
        hour: u32,
        minute: u32,
        second: f64,
    ) -> Self {
        let days = days_from_civil(year, month, day) - GPS_EPOCH_UNIX_DAYS;
        let week = days.div_euclid(7);
        let dow = days.rem_euclid(7);
        GpsTime::new(
            week as i32,
            dow as f64 * 86_400.0 + hour as f64 * 3600.0 + minute as f64 * 60.0 + second,
        )
    }

    /// Calendar form in the GPS time scale: (year, month, day, hour, minute, second).
    pub fn to_calendar(&self) -> (i64, u32, u32, u32, u32, f64) {
        let day_of_week = (self.tow_s / 86_400.0).floor();
        let mut sod = self.tow_s - day_of_week * 86_400.0;
        let days = self.week as i64 * 7 + day_of_week as i64 + GPS_EPOCH_UNIX_DAYS;
        let (y, m, d) = civil_from_days(days);
        let hour = (sod / 3600.0).floor();
        sod -= hour * 3600.0;
        let minute = (sod / 60.0).floor();
        sod -= minute * 60.0;
        (y, m, d, hour as u32, minute as u32, sod)
    }

    /// `self - other` in seconds.
    pub fn diff_s(&self, other: &GpsTime) -> f64 {
        (self.week - other.week) as f64 * SECONDS_PER_WEEK + (self.tow_s - other.tow_s)
    }

    /// This time shifted by `dt_s` seconds.
    pub fn add_s(&self, dt_s: f64) -> GpsTime {
        GpsTime::new(self.week, self.tow_s + dt_s)
    }

    /// Seconds since the GPS epoch (1980-01-06 00:00:00 GPS).
    pub fn total_s(&self) -> f64 {
        self.week as f64 * SECONDS_PER_WEEK + self.tow_s
    }

    /// Nanoseconds since the Unix epoch in UTC, given GPS - UTC in whole seconds
    /// (18 since 2017; see [`GPS_LEAP_SECONDS_2017`]). Used for MCAP log times.
    pub fn unix_utc_ns(&self, leap_seconds: i64) -> u64 {
        let whole = self.tow_s.floor();
        let frac_ns = ((self.tow_s - whole) * 1e9).round() as i64;
        let secs = (GPS_EPOCH_UNIX_DAYS * 86_400) + self.week as i64 * 604_800 + whole as i64
            - leap_seconds;
        (secs.max(0) as u64) * 1_000_000_000 + frac_ns.max(0) as u64
    }
}

/// A time in total GPS seconds, ordered with [`f64::total_cmp`]: a key for the min-heaps
/// that merge streams in time order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct OrdTime(pub(crate) f64);
impl Eq for OrdTime {}
impl PartialOrd for OrdTime {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OrdTime {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn known_epochs() {
        // 2024-05-03 (day 124) 00:00 GPS is week 2312, Friday.
        let t = GpsTime::from_calendar(2024, 5, 3, 0, 0, 0.0);
        assert_eq!(t.week, 2312);
        assert_eq!(t.tow_s, 5.0 * 86_400.0);
        assert_eq!(
            GpsTime::new(0, 0.0).unix_utc_ns(0),
            315_964_800 * 1_000_000_000
        );
    }

    proptest! {
        #[test]
        fn calendar_round_trip(week in 0i32..4000, tow in 0.0f64..604_799.9) {
            let t = GpsTime::new(week, tow);
            let (y, mo, d, h, mi, s) = t.to_calendar();
            let back = GpsTime::from_calendar(y, mo, d, h, mi, s);
            prop_assert!(back.diff_s(&t).abs() < 1e-6);
        }
    }
}
