//! Scoring against ground truth: metrics, Monte-Carlo aggregation, report.json / report.md,
//! SVG/PNG plots.
//!
//! OWNER: output/score helper.
