//! Integration tests: gnss.
