//! [`CsvWriter`]: results streamed to a CSV file as they are computed.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::record::{ColumnType, Recorder, ResultsError};

/// The longest a computed row waits in the writer's buffer before it reaches the file.
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(1);

/// Rows written as they come: header `"time","a","b"` (as fmpy's `write_csv`), values in the
/// shortest representation that reads back to the same f64 (a CSV is a bit-exact record):
/// `0.001`, `1.0`, as Rust's `{:?}` writes them (see [`push_real`]); the columns of
/// Integer and Enumeration variables as integers (`1`, as fmpy writes them; a row holds them
/// as f64, exact for every i32).
/// Buffered, and flushed at least every [`FLUSH_INTERVAL`], so what was computed is on disk
/// even if the process is killed; memory does not grow with the run, and a row allocates
/// nothing.
pub struct CsvWriter {
    path: PathBuf,
    file: std::io::BufWriter<std::fs::File>,
    line: Vec<u8>,
    floats: Floats,
    ints: itoa::Buffer,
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
            line: Vec::with_capacity(25 * names.len() + 1),
            floats: Floats::default(),
            ints: itoa::Buffer::new(),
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
                self.line.push(b',');
            }
            if self.integer.get(j) == Some(&true) {
                push_integer(&mut self.line, *v, &mut self.ints);
            } else {
                push_real(&mut self.line, *v, &mut self.floats);
            }
        }
        self.line.push(b'\n');
        let r = self.file.write_all(&self.line);
        r.map_err(self.err())?;
        self.rows += 1;
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }
}

/// Append `v` in the shortest form that reads back to the same f64 (`1.0`, `0.001`, `1e-7`,
/// `1e16`), in the form of Rust's `{:?}`, which earlier files have. `zmij` writes every value
/// below 1e16 that way but those in [1e-5, 1e-4) (`0.00001`, where `{:?}` writes `1e-5`); from
/// 1e16 on it writes `1e+16`, so `ryu` writes those (`1e16`); the values in [1e-5, 1e-4), NaN
/// and the infinities go through `{:?}` (rare; still no allocation). Where the exact value lies
/// halfway between two shortest forms of 16 or 17 significant digits (about 1.5 in 10^4 random
/// doubles), zmij and ryu may choose the other one than `{:?}`: the last digit differs, the
/// f64 read back is the same.
#[inline]
pub(crate) fn push_real(line: &mut Vec<u8>, v: f64, bufs: &mut Floats) {
    let a = v.abs();
    if a < 1e-5 || (1e-4..1e16).contains(&a) {
        line.extend_from_slice(bufs.zmij.format_finite(v).as_bytes());
    } else if a.is_finite() && a >= 1e16 {
        line.extend_from_slice(bufs.ryu.format_finite(v).as_bytes());
    } else {
        // Writing into a Vec cannot fail.
        let _ = write!(line, "{v:?}");
    }
}

/// The float formatters' buffers (no allocation per value).
#[derive(Default)]
pub(crate) struct Floats {
    zmij: zmij::Buffer,
    ryu: ryu::Buffer,
}

/// Append an integer-valued `v` as an integer (`1`, `-2147483648`), as `{}` writes it; a value
/// that is not an integer (it never is, for a column of an Integer variable) as `{}` too.
#[inline]
fn push_integer(line: &mut Vec<u8>, v: f64, buf: &mut itoa::Buffer) {
    if v.fract() == 0.0 && v.abs() < 9.0e15 && !(v == 0.0 && v.is_sign_negative()) {
        line.extend_from_slice(buf.format(v as i64).as_bytes());
    } else {
        let _ = write!(line, "{v}");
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

    /// Values of every magnitude, sign and digit count, and the edges.
    fn values() -> Vec<f64> {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            1e-5,
            -1e-5,
            9.999999999999999e-5,
            1e-4,
            1e-7,
            1e15,
            1e16,
            1.5e16,
            123456789.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.3,
            2.5e-5,
            0.7,
            8.333e-5,
        ];
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            v.push(f64::from_bits(x));
            v.push((x % 100_000) as f64 * 10f64.powi((x >> 40) as i32 % 40 - 20));
        }
        v
    }

    /// Significant digits of a decimal text (`-1.25e-7`: 3).
    fn digits(text: &str) -> usize {
        let mantissa = text.split('e').next().unwrap_or(text);
        let d: String = mantissa.chars().filter(char::is_ascii_digit).collect();
        d.trim_start_matches('0').trim_end_matches('0').len()
    }

    #[test]
    fn reals_read_back_exactly_and_are_written_as_rusts_debug_but_for_ties() {
        let mut buf = Floats::default();
        let mut line = Vec::new();
        let (mut n, mut other_tie) = (0usize, 0usize);
        for v in values() {
            line.clear();
            push_real(&mut line, v, &mut buf);
            let text = std::str::from_utf8(&line).unwrap();
            let debug = format!("{v:?}");
            n += 1;
            if v.is_nan() {
                assert_eq!(text, "NaN");
                continue;
            }
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{text}"
            );
            if text != debug {
                // The other of two shortest forms: as long as {:?}'s, the last digit differs.
                let common = text.bytes().zip(debug.bytes()).take_while(|(a, b)| a == b);
                assert!(
                    text.len() == debug.len()
                        && common.count() + 1 == text.len()
                        && digits(text) >= 16
                        && digits(text) == digits(&debug),
                    "{text} vs {debug}"
                );
                other_tie += 1;
            }
        }
        assert!(
            other_tie * 1000 < n,
            "{other_tie} of {n} differ from {{:?}}"
        );
    }

    #[test]
    fn integers_are_written_as_display_writes_them() {
        let mut buf = itoa::Buffer::new();
        let mut line = Vec::new();
        for v in [
            0.0,
            -0.0,
            1.0,
            -2147483648.0,
            2147483647.0,
            1e15,
            0.5,
            1e300,
            f64::NAN,
        ] {
            line.clear();
            push_integer(&mut line, v, &mut buf);
            assert_eq!(std::str::from_utf8(&line).unwrap(), format!("{v}"), "{v:e}");
        }
    }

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
