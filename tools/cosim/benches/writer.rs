//! Benchmark of the result writer alone, printed as ratios measured in one run: rows of 34
//! columns (the triangle's `time` plus 33 outputs), values of every digit count as a
//! simulation gives them, written by [`CsvWriter`] (zmij, formatted straight into its 1 MiB
//! buffer) against the previous writer's formatting (`write!("{v:?}")` into a `String`, kept
//! here only as the baseline, into a 64 KiB-buffered file), and zmij's formatting of the same
//! values alone, which bounds the writer; 200 000 rows, interleaved rounds, the median. The
//! target is at most 1 us per row.
//!
//! Run: `cargo bench -p cosim --bench writer`.
use std::fmt::Write as _;
use std::io::Write as _;
use std::time::Instant;

use cosim::results::{CsvWriter, Recorder};

const COLUMNS: usize = 34;
const ROWS: usize = 200_000;
const ROUNDS: usize = 5;

/// Row `k`: time k * 1 ms, then smooth signals of several magnitudes (full 17-digit values).
fn row(k: usize, out: &mut [f64]) {
    let t = k as f64 * 1e-3;
    out[0] = t;
    for (j, v) in out.iter_mut().enumerate().skip(1) {
        let scale = [1e-3, 0.1, 1.0, 50.0, 1000.0][j % 5];
        *v = scale * (t * (1.0 + j as f64 * 0.37)).sin();
    }
}

/// The previous writer's row: `{:?}` into a String, then to the file.
fn old_rows(path: &std::path::Path, rows: &[[f64; COLUMNS]]) -> f64 {
    let f = std::fs::File::create(path).unwrap();
    let mut file = std::io::BufWriter::with_capacity(1 << 16, f);
    let mut line = String::with_capacity(25 * COLUMNS + 1);
    writeln!(file, "header").unwrap();
    let t0 = Instant::now();
    for r in rows {
        line.clear();
        for (j, v) in r.iter().enumerate() {
            if j > 0 {
                line.push(',');
            }
            let _ = write!(line, "{v:?}");
        }
        line.push('\n');
        file.write_all(line.as_bytes()).unwrap();
    }
    file.flush().unwrap();
    t0.elapsed().as_secs_f64() / rows.len() as f64
}

fn new_rows(path: &std::path::Path, rows: &[[f64; COLUMNS]]) -> f64 {
    let names: Vec<String> = (0..COLUMNS).map(|j| format!("c{j}")).collect();
    let mut w = CsvWriter::create(path, &names).unwrap();
    let t0 = Instant::now();
    for r in rows {
        w.record(r).unwrap();
    }
    w.flush().unwrap();
    t0.elapsed().as_secs_f64() / rows.len() as f64
}

/// zmij alone: every value of every row formatted (the call `CsvWriter` makes for 99 % of these
/// values; the 1 % in [1e-5, 1e-4) it writes with `{:?}`), the text's length summed so that
/// nothing is optimized away; no copy, no separators, no file. What the writer cannot go below.
fn formatting_alone(rows: &[[f64; COLUMNS]]) -> f64 {
    let mut buf = zmij::Buffer::new();
    let mut bytes = 0usize;
    let t0 = Instant::now();
    for r in rows {
        for v in std::hint::black_box(r) {
            bytes += buf.format_finite(*v).len();
        }
    }
    std::hint::black_box(bytes);
    t0.elapsed().as_secs_f64() / rows.len() as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rows: Vec<[f64; COLUMNS]> = (0..ROWS)
        .map(|k| {
            let mut r = [0.0; COLUMNS];
            row(k, &mut r);
            r
        })
        .collect();
    let d = tempfile::tempdir().unwrap();
    let (a, b) = (d.path().join("old.csv"), d.path().join("new.csv"));
    let (mut old, mut new, mut fmt) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..ROUNDS {
        old.push(old_rows(&a, &rows));
        new.push(new_rows(&b, &rows));
        fmt.push(formatting_alone(&rows));
    }
    let (o, n, f) = (median(old) * 1e6, median(new) * 1e6, median(fmt) * 1e6);
    let body = |p: &std::path::Path| {
        let s = std::fs::read_to_string(p).unwrap();
        s.split_once('\n').unwrap().1.to_string()
    };
    let (ta, tb) = (body(&a), body(&b));
    let differing = ta.lines().zip(tb.lines()).filter(|(x, y)| x != y).count();
    if let Some((x, y)) = ta.lines().zip(tb.lines()).find(|(x, y)| x != y) {
        for (p, q) in x.split(',').zip(y.split(',')) {
            if p != q {
                println!("  e.g. {p} (previous) vs {q}");
                break;
            }
        }
    }
    println!(
        "result writer, {COLUMNS} columns, {ROWS} rows, median of {ROUNDS} interleaved rounds:"
    );
    println!("  CsvWriter (zmij)         {n:.3} us per row");
    println!("  previous ({{:?}} + String) {o:.3} us per row");
    println!(
        "  formatting alone (zmij)  {f:.3} us per row ({:.1} ns per value)",
        f * 1e3 / COLUMNS as f64
    );
    println!("  previous / CsvWriter = {:.2}", o / n);
    println!("  rows whose text differs (a tie between two shortest forms): {differing} of {ROWS}");
}
