//! The memory of `cosim run` does not grow with the length of the run (rows are streamed to
//! the CSV): the peak RSS of the triangle (target/ssp/PrrTriangle.ssp) run for 20 s (20 000
//! steps) against a 1 s run, both measured in this run (getrusage(RUSAGE_CHILDREN) of each, see
//! common_rss.rs). Asserted: the ratio is at most 2 (the bound, set for 200 s against
//! 1 s, which the benchmark `cargo bench -p cosim --bench master` measures), and the growth is
//! below a quarter of what holding the extra rows in memory would take (rows x columns x 8
//! bytes, about 5 MB here): a master that kept its results would fail this at 20 s already.
//!
//! Its own test binary without the libtest harness (`harness = false`): `main` doubles as the
//! measuring child process.
use test_support::rss as common_rss;
use test_support::{artifacts, require};

use std::path::Path;

fn main() {
    common_rss::serve_child();
    let ssp = require!(artifacts::triangle_ssp());
    let dir = tempfile::tempdir().unwrap();
    let cosim = Path::new(env!("CARGO_BIN_EXE_cosim"));
    let peak = |stop: &str| {
        let out = dir.path().join(format!("stop{stop}.csv"));
        let kib = common_rss::peak_rss_kib(
            cosim,
            &[
                "run",
                ssp.to_str().unwrap(),
                "--stop",
                stop,
                "--out",
                out.to_str().unwrap(),
            ],
        );
        let text = std::fs::read_to_string(&out).unwrap();
        let columns = text.lines().next().unwrap().split(',').count();
        (kib, text.lines().count() - 1, columns)
    };
    let (short, short_rows, columns) = peak("1");
    let (long, long_rows, _) = peak("20");
    assert_eq!((short_rows, long_rows), (1001, 20001), "both runs complete");
    let ratio = long as f64 / short as f64;
    let in_memory_kib = ((long_rows - short_rows) * columns * 8) as f64 / 1024.0;
    let growth = long as f64 - short as f64;
    println!(
        "peak RSS of cosim run on the triangle: --stop 20 {long} KiB, --stop 1 {short} KiB, ratio {ratio:.3} (limit 2); growth {growth} KiB (limit {:.0} KiB, a quarter of the {in_memory_kib:.0} KiB the extra rows would hold)",
        in_memory_kib / 4.0
    );
    assert!(
        ratio <= 2.0,
        "the peak RSS grows with the run's length: {long} KiB for 20 s vs {short} KiB for 1 s"
    );
    assert!(
        growth < in_memory_kib / 4.0,
        "the peak RSS grows by {growth} KiB from 1 s to 20 s: as if the rows were kept in memory"
    );
}
