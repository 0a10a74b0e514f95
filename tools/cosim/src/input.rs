//! Input signals in fmpy's input format: a CSV whose first column is `time` (non-decreasing;
//! a repeated time is a step in the signal) and whose other columns are named after input
//! variables (`var` for a bare FMU, `component.var` in a system).
//!
//! At a communication point `t` the value is, as fmpy's `Input.apply(after_event=True)`:
//! - continuous Real inputs: linear interpolation between the samples around `t` (with
//!   fmpy's weights, `w0 y0 + (1 - w0) y1`, `w0 = (t1 - t) / (t1 - t0)`: the same bits); at a
//!   repeated time, the value after the step;
//! - discrete inputs (Integer, Boolean, Enumeration, discrete Real): the last sample at or
//!   before `t`;
//! - before the first sample the first value, after the last sample the last value.
//!
//! Unlike fmpy, the master does not add communication points at the signal's steps: they
//! take effect at the next communication point.

use std::path::Path;

use crate::results::{Results, ResultsError};

/// Times closer than this (relative) count as the same (fmpy's `isclose`).
const SAME_TIME: f64 = 1e-12;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_TIME * a.abs().max(b.abs()).max(1.0)
}

/// The samples of an input file.
#[derive(Clone, Debug, PartialEq)]
pub struct InputTable {
    /// Column names after `time`.
    pub names: Vec<String>,
    time: Vec<f64>,
    /// One vector per column, aligned with `time`.
    columns: Vec<Vec<f64>>,
}

impl InputTable {
    /// Read an input CSV (Booleans as `0`/`1` or `true`/`false`).
    pub fn read_csv(path: &Path) -> Result<InputTable, ResultsError> {
        let r = Results::read_csv(path)?;
        let bad = |what: String| ResultsError::Format {
            path: path.display().to_string(),
            line: 1,
            what,
        };
        if r.rows() == 0 {
            return Err(bad("no samples after the header".into()));
        }
        let time = r.column("time").expect("read_csv checks the time column");
        if let Some(k) = (1..time.len()).find(|&k| time[k] < time[k - 1] || time[k].is_nan()) {
            return Err(ResultsError::Format {
                path: path.display().to_string(),
                line: k + 2,
                what: format!(
                    "time {} is before the previous sample's {}: input times must not decrease",
                    time[k],
                    time[k - 1]
                ),
            });
        }
        let names: Vec<String> = r.names[1..].to_vec();
        let columns = names
            .iter()
            .map(|n| r.column(n).expect("a header name"))
            .collect();
        Ok(InputTable {
            names,
            time,
            columns,
        })
    }

    /// The value of column `col` at `t` (module docs); `discrete` holds the last sample.
    pub fn value(&self, col: usize, t: f64, discrete: bool) -> f64 {
        let (ts, ys) = (&self.time, &self.columns[col]);
        let last = ts.len() - 1;
        // Index of the last sample at or before t (times within SAME_TIME count as reached).
        let i = ts.partition_point(|&s| s < t || same(s, t));
        if i == 0 {
            return ys[0];
        }
        let i = i - 1;
        if discrete || i == last || same(ts[i], t) {
            return ys[i];
        }
        // fmpy's weights (Input.interpolate), so that the inputs equal fmpy's bit for bit.
        let (t0, t1) = (ts[i], ts[i + 1]);
        let w0 = (t1 - t) / (t1 - t0);
        w0 * ys[i] + (1.0 - w0) * ys[i + 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> InputTable {
        // A ramp 0 -> 1 over [0, 1], a step to 5 at t = 1, held to 2.
        InputTable {
            names: vec!["u".into()],
            time: vec![0.0, 1.0, 1.0, 2.0],
            columns: vec![vec![0.0, 1.0, 5.0, 5.0]],
        }
    }

    #[test]
    fn continuous_inputs_interpolate_and_take_the_value_after_a_step() {
        let t = table();
        assert_eq!(t.value(0, -1.0, false), 0.0);
        assert!((t.value(0, 0.25, false) - 0.25).abs() < 1e-15);
        assert_eq!(t.value(0, 1.0, false), 5.0);
        assert_eq!(t.value(0, 1.5, false), 5.0);
        assert_eq!(t.value(0, 3.0, false), 5.0);
    }

    #[test]
    fn discrete_inputs_hold_the_last_sample() {
        let t = table();
        assert_eq!(t.value(0, 0.99, true), 0.0);
        assert_eq!(t.value(0, 1.0, true), 5.0);
    }
}
