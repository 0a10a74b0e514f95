//! 20,000 random FMI 2.0 and 60,000 FMI 3.0 calls on HexapodTrajectory through its exported C
//! functions (`fmi2::fuzz`, `fmi3::fuzz`): no panic across, only legal statuses, no OK with
//! a non-finite value, terminate/reset/free always possible, no hang, refused calls change
//! nothing. The seed is printed; `FUZZ_SEED=<seed>` reproduces a run. Fewer calls than the
//! other FMUs' 100,000: each new set of parameter values builds a path that checks 4000
//! poses (some 8 ms), and the fuzzer changes them often.
use ::HexapodTrajectory::fmu3::HexapodTrajectory3;
use ::HexapodTrajectory::*;

/// Calls per run (FMI 3.0: enough for each Model Exchange function to be answered OK and
/// Error at least 10 times, which `fmi3::fuzz::check` asserts).
const CALLS: usize = 20_000;
const CALLS3: usize = 60_000;

#[test]
fn fmi2_random_api_calls_keep_every_promise() {
    let api = fmi2::fuzz_api!(model_exchange);
    let run = |seed| fmi2::fuzz::run::<HexapodTrajectory>(&api, CALLS, seed);
    let (model, package) = ("HexapodTrajectory", "hexapod-trajectory-fmu");
    fmi2::fuzz::fuzz::check(model, package, "fmi2DeSerializeFMUstate", CALLS, run);
}

#[test]
fn fmi3_random_api_calls_keep_every_promise() {
    fmi3::fuzz::check::<HexapodTrajectory3>(
        &fmi3::fuzz_api!(model_exchange),
        "hexapod-trajectory-fmu",
        CALLS3,
    );
}
