//! Integration test modules, one per area (each owned by the work that built the area).
pub mod common;
mod estimate;
mod gnss;
mod output;
mod sumo;
