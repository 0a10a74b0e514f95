//! ~1e5 random FMI 2.0 and ~1e5 FMI 3.0 calls on HexapodPlant through its exported C
//! functions (`fmi2::fuzz`, `fmi3::fuzz`): no panic across, only legal statuses, no OK with a
//! non-finite value, terminate/reset/free always possible, no hang, refused calls change
//! nothing. The seed is printed; `FUZZ_SEED=<seed>` reproduces a run.
use ::HexapodPlant::fmu3::HexapodPlant3;
use ::HexapodPlant::*;

#[test]
fn fmi2_random_api_calls_keep_every_promise() {
    fmi2::fuzz::check::<HexapodPlant>(
        &fmi2::fuzz_api!(model_exchange),
        "HexapodPlant",
        "hexapod-plant-fmu",
    );
}

#[test]
fn fmi3_random_api_calls_keep_every_promise() {
    fmi3::fuzz::check::<HexapodPlant3>(
        &fmi3::fuzz_api!(model_exchange),
        "hexapod-plant-fmu",
        100_000,
    );
}
