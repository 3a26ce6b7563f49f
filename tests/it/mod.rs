//! Integration test modules, one per area (each owned by the work that built the area).
pub mod common;
mod corpus;
mod emulate;
mod emulate_cli;
mod estimate;
mod gnss;
mod golden;
mod map;
mod output;
mod pipeline;
mod sumo;
