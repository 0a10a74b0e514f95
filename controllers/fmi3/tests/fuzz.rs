//! ~1e5 random FMI 3.0 calls on SyncController through its exported C functions (`fmi3::fuzz`): no
//! panic across, only legal statuses, no fmi3OK with a non-finite value, terminate/reset/free
//! always possible, no hang, refused calls change nothing. The seed is printed;
//! `FUZZ_SEED=<seed>` reproduces a run.
use ::fmi3_SyncController::*;

#[test]
fn random_api_calls_keep_every_promise() {
    fmi3::fuzz::check::<SyncController3>(&fmi3::fuzz_api!(), "sync-controller-fmi3", 100_000);
}
