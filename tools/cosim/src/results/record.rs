//! What the result sinks share: the type of a column, the errors, and [`Recorder`], where the
//! master puts each row.

/// The FMI type of a recorded column, which decides how a CSV writes it (see [`CsvWriter`](super::CsvWriter)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnType {
    /// Real (FMI 3.0: Float64, Float32), and `time`.
    Real,
    /// Integer or Enumeration (FMI 3.0: every integer type).
    Integer,
    /// Boolean.
    Boolean,
}

/// Errors of reading, writing and comparing result files.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    #[error("cannot write {path}: {source}")]
    /// Writing a file failed.
    Write {
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    #[error("cannot read {path}: {source}")]
    /// Reading a file failed.
    Read {
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    #[error("{path}:{line}: {what}")]
    /// A file is not a results CSV.
    Format {
        /// The file.
        path: String,
        /// The line (1-based).
        line: usize,
        /// What is wrong.
        what: String,
    },
}

/// Where the master puts each recorded row (`time` first, then the columns in
/// [`crate::system::Simulation::column_names`] order).
pub trait Recorder {
    /// Record one row.
    fn record(&mut self, row: &[f64]) -> Result<(), ResultsError>;
}

/// A recorder that keeps nothing and counts the rows: a run whose output selection is empty.
#[derive(Clone, Copy, Debug, Default)]
pub struct RowCount(pub u64);

impl Recorder for RowCount {
    fn record(&mut self, _row: &[f64]) -> Result<(), ResultsError> {
        self.0 += 1;
        Ok(())
    }
}
