//! Issue 11, done-when: the triangle through the FMI 3.0 FMUs (target/ssp/PrrTriangle3.ssp:
//! arrays connected as a whole, the parameter sets in FMI 3.0 names) equals the FMI 2.0
//! triangle (target/ssp/PrrTriangle.ssp) bit for bit, for each law and each master algorithm.
//! Both are packed by `cargo xtask ssp`.
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;
use test_support::{artifacts, require};

/// `cosim run` into `out`, its columns by name (FMI 2.0 names: an FMI 3.0 array element
/// `c.X[i]` is renamed `c.X_i`, the flat name FMI 2.0 gives it).
pub(crate) fn run(ssp: &Path, out: &Path, args: &[&str]) -> BTreeMap<String, Vec<u64>> {
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(ssp)
        .arg("--out")
        .arg(out)
        .args(args)
        .output()
        .expect("cosim runs");
    assert!(
        o.status.success(),
        "cosim run {} {args:?}: {}",
        ssp.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(out).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|n| {
            let n = n.trim_matches('"');
            match n.strip_suffix(']').and_then(|s| s.split_once('[')) {
                Some((base, i)) => format!("{base}_{i}"),
                None => n.to_string(),
            }
        })
        .collect();
    let mut cols: BTreeMap<String, Vec<u64>> = names.iter().map(|n| (n.clone(), vec![])).collect();
    for line in lines {
        for (name, x) in names.iter().zip(line.split(',')) {
            let v: f64 = x
                .parse()
                .unwrap_or_else(|_| panic!("{name}: not a number: {x}"));
            cols.get_mut(name).unwrap().push(v.to_bits());
        }
    }
    cols
}

#[test]
fn the_fmi3_triangle_equals_the_fmi2_triangle_bit_for_bit() {
    let ssp2 = require!(artifacts::triangle_ssp());
    let ssp3 = require!(artifacts::triangle3_ssp());
    let dir = tempfile::tempdir().unwrap();
    for (set, method) in [
        ("synchronous", "ordered"),
        ("pid", "ordered"),
        ("adaptive", "ordered"),
        ("synchronous", "gauss-seidel"),
        ("synchronous", "jacobi"),
    ] {
        let args = ["--parameter-set", set, "--method", method];
        let two = run(&ssp2, &dir.path().join("fmi2.csv"), &args);
        let three = run(&ssp3, &dir.path().join("fmi3.csv"), &args);
        let rows = two["time"].len();
        assert!(rows > 700, "{set}, {method}: {rows} rows");
        // Every column of the FMI 3.0 run is a column of the FMI 2.0 run, the physics and the
        // control among them.
        for key in [
            "plant.x",
            "plant.y",
            "plant.phi",
            "controller.tau_1",
            "plant.q_3",
        ] {
            assert!(
                three.contains_key(key),
                "{set}: no column {key} in the FMI 3.0 run"
            );
        }
        let mut compared = 0;
        for (name, bits) in &three {
            let Some(theirs) = two.get(name) else {
                panic!(
                    "{set}, {method}: column {name} of the FMI 3.0 run is not in the FMI 2.0 run"
                )
            };
            let first = bits.iter().zip(theirs).position(|(a, b)| a != b);
            assert!(
                first.is_none() && bits.len() == theirs.len(),
                "{set}, {method}: {name} differs first at row {first:?}: {} (FMI 3.0) vs {} (FMI 2.0)",
                f64::from_bits(bits[first.unwrap_or(0)]),
                f64::from_bits(theirs[first.unwrap_or(0)])
            );
            compared += 1;
        }
        eprintln!("{set}, {method}: {compared} columns x {rows} rows bit-identical");
    }
}
