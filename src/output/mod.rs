//! Output files: one MCAP per vehicle (Foxglove well-known schemas), estimate tables (CSV, TUM).
//!
//! OWNER: output/score helper.
