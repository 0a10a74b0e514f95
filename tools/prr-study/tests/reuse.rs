//! Instances reused across the runs of a sweep (fmi2Reset, `Simulation::reset_for`) give the
//! rows of instances made anew, bit for bit, whatever ran before on the same thread: other
//! parameter sets, other plants, runs that failed.
use test_support::{artifacts, require};

use cosim::system::{Options, Prepared};
use prr_study::sweep::{self, Instances, Task};
use prr_study::triangle::Roles;

fn tasks(p: &Prepared, roles: &Roles) -> Vec<Task> {
    let sets: Vec<String> = ["synchronous", "pid", "adaptive"]
        .map(String::from)
        .to_vec();
    // A 2 kN load (every second point) drives the platform out of its workspace: those runs
    // fail in between the others.
    let grids = ["plant.dist_force=50,2000".to_string()];
    sweep::plan(p, roles, &sets, &grids, (4, 11)).unwrap()
}

#[test]
fn reused_instances_give_the_rows_of_new_ones_bit_for_bit() {
    let ssp = require!(artifacts::triangle_ssp());
    let p = Prepared::open(&ssp).unwrap();
    let roles = Roles::find(&p).unwrap();
    let t = tasks(&p, &roles);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let run = |i| pool.install(|| sweep::run_with(&p, &roles, t.clone(), (0.4, 1e-3), i, &|| {}));
    let (new, reused) = (run(Instances::New), run(Instances::Reused));
    assert_eq!(new.len(), 24);
    let failed = new.iter().filter(|r| r.metrics.is_none()).count();
    assert!(
        failed > 0 && failed < 24,
        "{failed} failed: both kinds are needed"
    );
    for (a, b) in new.iter().zip(&reused) {
        assert_eq!(a.status, b.status);
        let bits = |r: &sweep::Row| {
            r.metrics.as_ref().map(|m| {
                sweep::metric_values(m)
                    .iter()
                    .map(|v| v.to_bits())
                    .collect::<Vec<_>>()
            })
        };
        assert_eq!(bits(a), bits(b), "{:?}", a.task);
    }
}

#[test]
fn a_simulation_is_reset_only_for_the_same_structure() {
    let ssp = require!(artifacts::triangle_ssp());
    let p = Prepared::open(&ssp).unwrap();
    let sys = p.system(Some("pid")).unwrap();
    let opts = Options {
        stop: 0.05,
        ..Options::default()
    };
    let mut sim = p.simulation(&sys, opts).unwrap();
    let (first, o) = sim.run_to_results();
    o.unwrap();
    sim.reset_for(&sys, vec![]).unwrap();
    let (again, o) = sim.run_to_results();
    o.unwrap();
    assert_eq!(first, again);
    let mut other = sys.clone();
    other.connections.pop();
    let e = sim.reset_for(&other, vec![]).unwrap_err().to_string();
    assert!(e.contains("other components or connections"), "{e}");
    // A bad override is refused as by a new build.
    let e = sim
        .reset_for(&sys, vec![("plant".into(), "nope".into(), "1".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no variable 'nope'"), "{e}");
}
