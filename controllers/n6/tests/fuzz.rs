//! ~1e5 random FMI calls on SyncController6 through its exported C functions, with the fuzz
//! body every FMU shares (`fmi2::fuzz::check`). The seed is printed; `FUZZ_SEED=<seed>`
//! reproduces a run.
use SyncController6::*;

#[test]
fn random_api_calls_keep_every_promise() {
    fmi2::fuzz::check::<sync_control::SyncControllerN<6>>(
        &fmi2::fuzz_api!(),
        "SyncController6",
        "sync-controller-6",
    );
}
