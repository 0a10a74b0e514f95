//! The co-simulation through FMI (cosim) equals the same Rust models stepped in-process:
//! the FMI layer and the master add no numerical effect.
use cosim::ssp::SspArchive;
use cosim::system::{Options, load};
use std::path::Path;
use test_support::inprocess as common_inprocess;
use test_support::{artifacts, require};

#[test]
fn cosim_equals_in_process_models_bit_for_bit() {
    require!(artifacts::triangle_ssp());
    let ssp = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .and_then(Path::parent)
        .unwrap()
        .join("target/ssp/PrrTriangle.ssp");
    assert!(ssp.exists(), "run `cargo xtask ssp` first");
    let archive = SspArchive::open(&ssp).unwrap();
    for set in ["synchronous", "pid", "adaptive"] {
        let opts = Options {
            stop: 0.7,
            step: 1e-3,
            ..Options::default()
        };
        let mut sim = load(&ssp, Some(set), opts).unwrap();
        let (fmi, outcome) = sim.run_to_results();
        assert!(outcome.is_ok(), "{outcome:?}");
        let mut direct = common_inprocess::InProcess::new(
            &archive.parameter_set(set).unwrap(),
            &archive.parameter_set("plant").unwrap(),
        );
        let r = direct.run(0.7, 1e-3, true);
        assert_eq!(fmi.names, r.names, "{set}");
        assert_eq!(fmi.rows(), r.rows());
        for k in 0..r.rows() {
            assert_eq!(fmi.row(k), r.row(k), "{set}: row {k}");
        }
    }
}
