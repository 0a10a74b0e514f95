//! [`CsvWriter`]: results streamed to a CSV file as they are computed.

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::record::{ColumnType, Recorder, ResultsError};

/// The longest a computed row waits in the writer's buffer before it reaches the file.
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(1);

/// Rows written as they come: header `"time","a","b"` (as fmpy's `write_csv`), values in the
/// shortest representation that reads back to the same f64 (a CSV is a bit-exact record):
/// `0.001`, `1.0`; the columns of Integer and Enumeration variables as integers (`1`, as fmpy
/// writes them; a row holds them as f64, exact for every i32).
/// Buffered, and flushed at least every [`FLUSH_INTERVAL`], so what was computed is on disk
/// even if the process is killed; memory does not grow with the run.
pub struct CsvWriter {
    path: PathBuf,
    file: std::io::BufWriter<std::fs::File>,
    line: String,
    /// Per column: written as an integer.
    integer: Vec<bool>,
    last_flush: Instant,
    rows: u64,
}

impl CsvWriter {
    /// Create (truncate) `path`, making its directory, and write the header; every column is
    /// written as a Real (see [`CsvWriter::create_typed`]). Fails before any simulation when
    /// the file cannot be written.
    pub fn create(path: &Path, names: &[String]) -> Result<CsvWriter, ResultsError> {
        CsvWriter::create_typed(path, names, &vec![ColumnType::Real; names.len()])
    }

    /// As [`CsvWriter::create`], the columns written by their type (`types[j]` for
    /// `names[j]`, e.g. [`crate::system::Simulation::column_types`]): Integer columns as
    /// integers. Panics if the lengths differ (a caller's error, not the file's).
    pub fn create_typed(
        path: &Path,
        names: &[String],
        types: &[ColumnType],
    ) -> Result<CsvWriter, ResultsError> {
        assert_eq!(names.len(), types.len(), "one column type per column name");
        let err = |source| ResultsError::Write {
            path: path.display().to_string(),
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(err)?;
        }
        let f = std::fs::File::create(path).map_err(err)?;
        let mut w = CsvWriter {
            path: path.to_path_buf(),
            file: std::io::BufWriter::with_capacity(1 << 16, f),
            // The longest f64 in shortest form is 24 characters (`-2.2250738585072014e-308`),
            // an i32 11: one comma each and the newline, so no row ever grows the line.
            line: String::with_capacity(25 * names.len() + 1),
            integer: types.iter().map(|t| *t == ColumnType::Integer).collect(),
            last_flush: Instant::now(),
            rows: 0,
        };
        let header: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
        writeln!(w.file, "{}", header.join(",")).map_err(err)?;
        w.flush()?;
        Ok(w)
    }

    fn err(&self) -> impl FnOnce(std::io::Error) -> ResultsError + '_ {
        |source| ResultsError::Write {
            path: self.path.display().to_string(),
            source,
        }
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The file path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Push the buffer to the file.
    pub fn flush(&mut self) -> Result<(), ResultsError> {
        self.last_flush = Instant::now();
        let r = self.file.flush();
        r.map_err(self.err())
    }

    /// Flush and close.
    pub fn finish(mut self) -> Result<(), ResultsError> {
        self.flush()
    }
}

impl Recorder for CsvWriter {
    fn record(&mut self, row: &[f64]) -> Result<(), ResultsError> {
        self.line.clear();
        for (j, v) in row.iter().enumerate() {
            if j > 0 {
                self.line.push(',');
            }
            // Writing into a String cannot fail. An integer-valued f64 displays as `1`.
            let _ = if self.integer.get(j) == Some(&true) {
                write!(self.line, "{v}")
            } else {
                write!(self.line, "{v:?}")
            };
        }
        self.line.push('\n');
        let r = self.file.write_all(self.line.as_bytes());
        r.map_err(self.err())?;
        self.rows += 1;
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        // Whatever ends the run (an error, an interrupt), the rows computed reach the file.
        let _ = self.file.flush();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_columns_are_written_as_integers_reals_in_shortest_form() {
        let d = tempfile::tempdir().unwrap();
        let path = d.path().join("r.csv");
        let names: Vec<String> = ["time", "x", "n", "b"].map(String::from).into();
        let types = [
            ColumnType::Real,
            ColumnType::Real,
            ColumnType::Integer,
            ColumnType::Boolean,
        ];
        let mut w = CsvWriter::create_typed(&path, &names, &types).unwrap();
        w.record(&[0.0, 1.0, 1.0, 1.0]).unwrap();
        w.record(&[1e-3, -2.2250738585072014e-308, -2147483648.0, 0.0])
            .unwrap();
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "\"time\",\"x\",\"n\",\"b\"\n0.0,1.0,1,1.0\n0.001,-2.2250738585072014e-308,-2147483648,0.0\n"
        );
        let back = super::super::Results::read_csv(&path).unwrap();
        assert_eq!(back.row(1)[2], -2147483648.0);
        assert_eq!(
            back.row(1)[1].to_bits(),
            (-2.2250738585072014e-308f64).to_bits()
        );
    }
}
