//! The table of results in memory ([`Results`]), written to and read from CSV.

use std::io::BufRead;
use std::path::Path;

use super::csv::CsvWriter;
use super::record::{Recorder, ResultsError};

impl Recorder for Results {
    fn record(&mut self, row: &[f64]) -> Result<(), ResultsError> {
        self.push_row(row);
        Ok(())
    }
}

/// A table of results: `names[0]` is `time`; one row per recorded communication point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Results {
    /// Column names, `time` first.
    pub names: Vec<String>,
    /// Row-major values, `names.len()` per row.
    pub data: Vec<f64>,
}

impl Results {
    /// A new value (see the type).
    pub fn new(names: Vec<String>, capacity_rows: usize) -> Self {
        let n = names.len();
        Results {
            names,
            data: Vec::with_capacity(n * capacity_rows),
        }
    }

    /// Columns per row.
    pub fn width(&self) -> usize {
        self.names.len()
    }

    /// Rows recorded.
    pub fn rows(&self) -> usize {
        if self.names.is_empty() {
            0
        } else {
            self.data.len() / self.names.len()
        }
    }

    /// Append a row (no allocation while within the reserved capacity).
    pub fn push_row(&mut self, row: &[f64]) {
        debug_assert_eq!(row.len(), self.names.len());
        self.data.extend_from_slice(row);
    }

    /// Row `k`.
    pub fn row(&self, k: usize) -> &[f64] {
        let w = self.width();
        &self.data[k * w..(k + 1) * w]
    }

    /// The index of column `name`.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// A column by name, copied out.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.column_index(name)?;
        Some(
            (0..self.rows())
                .map(|k| self.data[k * self.width() + j])
                .collect(),
        )
    }

    /// Write as CSV (see [`CsvWriter`]).
    pub fn write_csv(&self, path: &Path) -> Result<(), ResultsError> {
        let mut w = CsvWriter::create(path, &self.names)?;
        for k in 0..self.rows() {
            w.record(self.row(k))?;
        }
        w.finish()
    }

    /// Read a CSV written by `write_csv` or by fmpy (quoted or bare names).
    pub fn read_csv(path: &Path) -> Result<Self, ResultsError> {
        let p = path.display().to_string();
        let f = std::fs::File::open(path).map_err(|source| ResultsError::Read {
            path: p.clone(),
            source,
        })?;
        let mut lines = std::io::BufReader::new(f).lines();
        let header = match lines.next() {
            Some(l) => l.map_err(|source| ResultsError::Read {
                path: p.clone(),
                source,
            })?,
            None => {
                return Err(ResultsError::Format {
                    path: p,
                    line: 1,
                    what: "empty file, expected a header".into(),
                });
            }
        };
        let names: Vec<String> = header
            .split(',')
            .map(|s| s.trim().trim_matches('"').to_string())
            .collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(ResultsError::Format {
                path: p,
                line: 1,
                what: format!(
                    "the first column is '{}', expected 'time' (a header line of column names, as fmpy writes it)",
                    names.first().map(String::as_str).unwrap_or("")
                ),
            });
        }
        let mut r = Results::new(names, 0);
        for (i, line) in lines.enumerate() {
            let line = line.map_err(|source| ResultsError::Read {
                path: p.clone(),
                source,
            })?;
            if line.trim().is_empty() {
                continue;
            }
            let vals: Result<Vec<f64>, _> = line
                .split(',')
                .map(|s| parse_f64(s.trim().trim_matches('"')))
                .collect();
            let vals = vals.map_err(|what| ResultsError::Format {
                path: p.clone(),
                line: i + 2,
                what,
            })?;
            if vals.len() != r.width() {
                return Err(ResultsError::Format {
                    path: p,
                    line: i + 2,
                    what: format!("{} values, header has {}", vals.len(), r.width()),
                });
            }
            r.push_row(&vals);
        }
        Ok(r)
    }
}

fn parse_f64(s: &str) -> Result<f64, String> {
    match s {
        "True" | "true" => Ok(1.0),
        "False" | "false" => Ok(0.0),
        _ => s
            .parse::<f64>()
            .map_err(|e| format!("'{s}' is not a number: {e}")),
    }
}
