//! ~1e5 random FMI calls on each SyncController FMU through its C functions (`fmi2::fuzz`,
//! `fmi3::fuzz`): no crash, only legal statuses, no OK with a non-finite value,
//! terminate/reset/free always possible, no hang, refused calls change nothing. The seed is
//! printed; `FUZZ_SEED=<seed>` reproduces a run.
use ::SyncController::SyncControllerN;

#[test]
fn random_api_calls_keep_every_promise() {
    use ::SyncController::*;
    fmi2::fuzz::check::<SyncController>(&fmi2::fuzz_api!(), "SyncController", "sync-controller");
}

#[test]
fn random_api_calls_on_sync_controller_2_keep_every_promise() {
    use ::SyncController::n2::*;
    fmi2::fuzz::check::<SyncControllerN<2>>(
        &fmi2::fuzz_api!(),
        "SyncController2",
        "sync-controller",
    );
}

#[test]
fn random_api_calls_on_sync_controller_4_keep_every_promise() {
    use ::SyncController::n4::*;
    fmi2::fuzz::check::<SyncControllerN<4>>(
        &fmi2::fuzz_api!(),
        "SyncController4",
        "sync-controller",
    );
}

#[test]
fn random_api_calls_on_sync_controller_6_keep_every_promise() {
    use ::SyncController::n6::*;
    fmi2::fuzz::check::<SyncControllerN<6>>(
        &fmi2::fuzz_api!(),
        "SyncController6",
        "sync-controller",
    );
}

#[test]
fn random_fmi3_api_calls_keep_every_promise() {
    use ::SyncController::*;
    fmi3::fuzz::check::<fmu3::SyncController3>(&fmi3::fuzz_api!(), "sync-controller", 100_000);
}
