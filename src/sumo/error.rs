//! The error type of the SUMO readers.
use std::path::PathBuf;

/// An error reading a SUMO file. Its `Display` is one line,
/// `FILE:LINE:COL: expected ..., found ...`, so a user knows where to look and what to fix.
#[derive(Debug, thiserror::Error)]
pub enum SumoError {
    /// The file could not be opened or read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The content is not what a SUMO file of this kind holds.
    #[error("{file}:{line}:{col}: expected {expected}, found {found}")]
    Parse {
        /// The file (or the name given to a `parse_*` function).
        file: String,
        /// Line, from 1.
        line: u64,
        /// Column in bytes, from 1.
        col: u64,
        /// What the reader expected there.
        expected: String,
        /// What it found.
        found: String,
    },
}

impl SumoError {
    /// The line of a parse error (`None` for I/O errors).
    pub fn line(&self) -> Option<u64> {
        match self {
            SumoError::Parse { line, .. } => Some(*line),
            SumoError::Io { .. } => None,
        }
    }
}
