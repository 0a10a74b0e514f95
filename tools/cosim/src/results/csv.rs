//! [`CsvWriter`]: results streamed to a CSV file as they are computed.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::record::{ColumnType, Recorder, ResultsError};

/// The longest a computed row waits in the writer's buffer before it reaches the file.
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(1);

/// The writer's buffer: the rows reach the file in writes of this size. The kernel's cost per
/// byte falls with the size of the write (`cargo bench -p cosim --bench writer`: the rows cost
/// about 0.1 us more each in writes of 64 KiB, no less in writes of 4 MiB). Where the
/// allocator maps it fresh (glibc does for a process's first this large), its pages are touched
/// only as rows fill them.
const BUFFER: usize = 1 << 20;

/// Bytes a value takes at most in a row of only Reals and integer-valued Integers, its comma
/// included: the longest f64 in shortest form is 24 characters (`-2.2250738585072014e-308`),
/// an integer below 9e15 17.
const ROOM: usize = 25;

/// Rows written as they come: header `"time","a","b"` (as fmpy's `write_csv`), values in the
/// shortest representation that reads back to the same f64 (a CSV is a bit-exact record):
/// `0.001`, `1.0`, as Rust's `{:?}` writes them (see [`put_real`]); the columns of
/// Integer and Enumeration variables as integers (`1`, as fmpy writes them; a row holds them
/// as f64, exact for every i32).
/// Buffered, and flushed at least every [`FLUSH_INTERVAL`], so what was computed is on disk
/// even if the process is killed; memory does not grow with the run, and a row allocates
/// nothing: each value is formatted straight into the buffer that goes to the file.
pub struct CsvWriter {
    path: PathBuf,
    file: std::fs::File,
    /// The rows not yet in the file are `buf[..len]`; one row fits after them (its room
    /// checked before it is formatted).
    buf: Box<[u8]>,
    len: usize,
    floats: Floats,
    /// The second set, for [`put_reals`].
    floats2: Floats,
    ints: itoa::Buffer,
    /// Per column: written as an integer.
    integer: Vec<bool>,
    /// Some column is written as an integer; decided once: a row of only Reals takes the loop
    /// without the per-column check.
    typed: bool,
    /// A row with a non-integer value in an Integer column (never, for an Integer variable),
    /// whose text has no bound: formatted here first.
    line: Vec<u8>,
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
        let mut file = std::fs::File::create(path).map_err(err)?;
        let header: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
        let header = header.join(",") + "\n";
        file.write_all(header.as_bytes()).map_err(err)?;
        let integer: Vec<bool> = types.iter().map(|t| *t == ColumnType::Integer).collect();
        Ok(CsvWriter {
            path: path.to_path_buf(),
            file,
            buf: vec![0; BUFFER.max(row_room(names.len()))].into_boxed_slice(),
            len: 0,
            floats: Floats::default(),
            floats2: Floats::default(),
            ints: itoa::Buffer::new(),
            typed: integer.contains(&true),
            integer,
            line: Vec::new(),
            last_flush: Instant::now(),
            rows: 0,
        })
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
        self.write_out()
    }

    /// Flush and close.
    pub fn finish(mut self) -> Result<(), ResultsError> {
        self.flush()
    }

    /// The buffered rows to the file (what a failed write left is dropped: the run ends).
    fn write_out(&mut self) -> Result<(), ResultsError> {
        let r = self.file.write_all(&self.buf[..self.len]);
        self.len = 0;
        r.map_err(self.err())
    }

    /// The row in `self.line`, the rare way (see [`CsvWriter::line`]).
    #[cold]
    #[inline(never)]
    fn record_via_line(&mut self, row: &[f64]) -> Result<(), ResultsError> {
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
        if self.len + self.line.len() > self.buf.len() {
            self.write_out()?;
        }
        if self.line.len() > self.buf.len() {
            let r = self.file.write_all(&self.line);
            return r.map_err(self.err());
        }
        self.buf[self.len..self.len + self.line.len()].copy_from_slice(&self.line);
        self.len += self.line.len();
        Ok(())
    }
}

/// The most bytes a row of `columns` values takes (newline included), but for a non-integer
/// value in an Integer column.
fn row_room(columns: usize) -> usize {
    ROOM * columns + 1
}

impl Recorder for CsvWriter {
    fn record(&mut self, row: &[f64]) -> Result<(), ResultsError> {
        let room = row_room(row.len());
        if self.len + room > self.buf.len() {
            self.write_out()?;
            if room > self.buf.len() {
                // A row longer than the header (a caller's error): room for it, once.
                self.buf = vec![0; room].into_boxed_slice();
            }
        }
        let out = &mut self.buf[self.len..self.len + room];
        let mut i = 0;
        if !self.typed {
            i = put_reals(out, row, &mut self.floats, &mut self.floats2);
        } else {
            for (j, v) in row.iter().enumerate() {
                if self.integer.get(j) == Some(&true) {
                    match put_integer(out, i, *v, &mut self.ints) {
                        Some(end) => i = end,
                        None => {
                            self.record_via_line(row)?;
                            return self.recorded();
                        }
                    }
                } else {
                    i = put_real(out, i, *v, &mut self.floats);
                }
                out[i] = b',';
                i += 1;
            }
        }
        // The last comma becomes the newline (an empty row is a newline alone).
        if i == 0 {
            i = 1;
        }
        out[i - 1] = b'\n';
        self.len += i;
        self.recorded()
    }
}

impl CsvWriter {
    /// A row is in: counted, and the buffer flushed if the last flush is [`FLUSH_INTERVAL`] old.
    #[inline]
    fn recorded(&mut self) -> Result<(), ResultsError> {
        self.rows += 1;
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }
}

/// Write `v` at `out[i..]` in the shortest form that reads back to the same f64 (`1.0`,
/// `0.001`, `1e-7`, `1e16`), in the form of Rust's `{:?}`, which earlier files have; return the
/// end. At most 24 bytes. `zmij` writes every value below 1e16 that way but those in
/// [1e-5, 1e-4) (`0.00001`, where `{:?}` writes `1e-5`); from 1e16 on it writes `1e+16`, so
/// `ryu` writes those (`1e16`); the values in [1e-5, 1e-4), NaN and the infinities go through
/// `{:?}` (rare; still no allocation). Where the exact value lies halfway between two shortest
/// forms of 16 or 17 significant digits (about 1.5 in 10^4 random doubles), zmij and ryu may
/// choose the other one than `{:?}`: the last digit differs, the f64 read back is the same.
#[inline]
pub(crate) fn put_real(out: &mut [u8], i: usize, v: f64, bufs: &mut Floats) -> usize {
    put_text(out, i, real_text(v, bufs), v)
}

/// The text of `v` by [`put_real`]'s rule, in `bufs`; `None` where it is `{:?}`'s.
#[inline(always)]
fn real_text(v: f64, bufs: &mut Floats) -> Option<&[u8]> {
    let a = v.abs();
    if a < 1e-5 || (1e-4..1e16).contains(&a) {
        Some(bufs.zmij.format_finite(v).as_bytes())
    } else if a.is_finite() && a >= 1e16 {
        Some(bufs.ryu.format_finite(v).as_bytes())
    } else {
        None
    }
}

/// [`real_text`]'s `text` of `v` at `out[i..]`; return the end.
#[inline(always)]
fn put_text(out: &mut [u8], i: usize, text: Option<&[u8]>, v: f64) -> usize {
    match text {
        Some(text) => put_short(out, i, text),
        None => put_debug(out, i, v),
    }
}

/// A row of Reals at `out[0..]`, each value followed by a comma, as [`put_real`] writes them;
/// return the end. Each text is copied one value after it was formatted, the values
/// alternating between the buffers `a` and `b`: a text read right after the formatter wrote it
/// (in stores of other sizes than the copy's loads, so store forwarding fails) waits for those
/// stores to reach the cache, about 0.1 us per row of 34; one value later they have.
#[inline]
fn put_reals(out: &mut [u8], row: &[f64], a: &mut Floats, b: &mut Floats) -> usize {
    let mut i = 0;
    // The value formatted in `b` but not copied yet.
    let mut pending: Option<(Option<&[u8]>, f64)> = None;
    for pair in row.chunks(2) {
        let first = real_text(pair[0], a);
        if let Some((text, v)) = pending.take() {
            i = put_text(out, i, text, v);
            out[i] = b',';
            i += 1;
        }
        if let Some(&v) = pair.get(1) {
            pending = Some((real_text(v, b), v));
        }
        i = put_text(out, i, first, pair[0]);
        out[i] = b',';
        i += 1;
    }
    if let Some((text, v)) = pending {
        i = put_text(out, i, text, v);
        out[i] = b',';
        i += 1;
    }
    i
}

/// Copy `text` (a value's, at most 24 bytes) to `out[i..]`; return the end. Two fixed-size
/// copies that overlap, inlined, instead of a call of `memcpy` for every value (0.02 us per
/// row of 34).
#[inline(always)]
fn put_short(out: &mut [u8], i: usize, text: &[u8]) -> usize {
    let n = text.len();
    let to = &mut out[i..i + n];
    if n > 32 {
        to.copy_from_slice(text);
    } else if n >= 16 {
        to[..16].copy_from_slice(&text[..16]);
        to[n - 16..].copy_from_slice(&text[n - 16..]);
    } else if n >= 8 {
        to[..8].copy_from_slice(&text[..8]);
        to[n - 8..].copy_from_slice(&text[n - 8..]);
    } else if n >= 4 {
        to[..4].copy_from_slice(&text[..4]);
        to[n - 4..].copy_from_slice(&text[n - 4..]);
    } else {
        for (t, b) in to.iter_mut().zip(text) {
            *t = *b;
        }
    }
    i + n
}

/// `{:?}` at `out[i..]`, for [`put_real`]; return the end.
#[cold]
#[inline(never)]
fn put_debug(out: &mut [u8], i: usize, v: f64) -> usize {
    let mut rest = &mut out[i..];
    let room = rest.len();
    // At most 24 bytes, which the caller has room for.
    let _ = write!(rest, "{v:?}");
    i + room - rest.len()
}

/// [`put_real`] appended to a `Vec`.
pub(crate) fn push_real(line: &mut Vec<u8>, v: f64, bufs: &mut Floats) {
    let mut text = [0; ROOM];
    let end = put_real(&mut text, 0, v, bufs);
    line.extend_from_slice(&text[..end]);
}

/// The float formatters' buffers (no allocation per value).
#[derive(Default)]
pub(crate) struct Floats {
    zmij: zmij::Buffer,
    ryu: ryu::Buffer,
}

/// Whether `v` is written as an integer (`{}` of the `i64`, at most 17 bytes): a value that
/// is not an integer is written as `{}` of the f64 (see [`push_integer`]).
#[inline]
fn integer_valued(v: f64) -> bool {
    v.fract() == 0.0 && v.abs() < 9.0e15 && !(v == 0.0 && v.is_sign_negative())
}

/// Write an integer-valued `v` at `out[i..]` as an integer (`1`, `-2147483648`), as `{}`
/// writes it; return the end, or `None` for a value that is not an integer (it never is, for
/// a column of an Integer variable; see [`push_integer`]).
#[inline]
fn put_integer(out: &mut [u8], i: usize, v: f64, buf: &mut itoa::Buffer) -> Option<usize> {
    if !integer_valued(v) {
        return None;
    }
    Some(put_short(out, i, buf.format(v as i64).as_bytes()))
}

/// Append an integer-valued `v` as an integer (`1`, `-2147483648`), as `{}` writes it; a value
/// that is not an integer (it never is, for a column of an Integer variable) as `{}` too.
fn push_integer(line: &mut Vec<u8>, v: f64, buf: &mut itoa::Buffer) {
    if integer_valued(v) {
        line.extend_from_slice(buf.format(v as i64).as_bytes());
    } else {
        let _ = write!(line, "{v}");
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        // Whatever ends the run (an error, an interrupt), the rows computed reach the file.
        let _ = self.file.write_all(&self.buf[..self.len]);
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
    fn rows_past_the_buffer_and_the_rare_rows_are_written_as_a_line_of_them_would_be() {
        let d = tempfile::tempdir().unwrap();
        let path = d.path().join("r.csv");
        let names: Vec<String> = ["time", "x", "n"].map(String::from).into();
        let types = [ColumnType::Real, ColumnType::Real, ColumnType::Integer];
        let mut w = CsvWriter::create_typed(&path, &names, &types).unwrap();
        let (mut floats, mut ints) = (Floats::default(), itoa::Buffer::new());
        let mut expected = b"\"time\",\"x\",\"n\"\n".to_vec();
        let mut rows: Vec<Vec<f64>> = Vec::new();
        // Past the buffer twice; then a non-integer in the Integer column (of no bounded
        // length: `{}` of 1e300 has 301 digits), a NaN, an empty row, a row longer than the
        // header.
        for k in 0..(2 * BUFFER / 25) {
            let t = k as f64 * 1e-3;
            rows.push(vec![t, (t * 1.37).sin() * 1e-5, k as f64]);
        }
        rows.push(vec![1.0, 2.5e-5, 0.5]);
        rows.push(vec![1.0, f64::NAN, 1e300]);
        rows.push(vec![]);
        rows.push(vec![1.0, -0.0, -0.0, 3.0, 1e16]);
        for r in &rows {
            w.record(r).unwrap();
            for (j, v) in r.iter().enumerate() {
                if j > 0 {
                    expected.push(b',');
                }
                if j == 2 {
                    push_integer(&mut expected, *v, &mut ints);
                } else {
                    push_real(&mut expected, *v, &mut floats);
                }
            }
            expected.push(b'\n');
        }
        assert_eq!(w.rows(), rows.len() as u64);
        w.finish().unwrap();
        let text = std::fs::read(&path).unwrap();
        assert!(text.len() > 2 * BUFFER);
        assert!(text == expected, "the file differs from the rows' text");
        let tail = format!(
            "\n1.0,2.5e-5,0.5\n1.0,NaN,{}\n\n1.0,-0.0,-0,3.0,1e16\n",
            1e300
        );
        assert_eq!(
            std::str::from_utf8(&text[text.len() - tail.len()..]).unwrap(),
            tail
        );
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
