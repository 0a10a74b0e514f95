//! Regression (found by `fmi3::fuzz`): after a getter failed in the model (here an unreachable
//! initial pose in initialization mode, which moves the instance to the error state), the next
//! getter ran the model again outside initialization and returned fmi3OK with the outputs of
//! the plant built from the earlier, valid parameters. Now the model does not run after the
//! error: every getter answers fmi3Error as the failed one did, until fmi3Reset.
#![allow(unsafe_code)]

use ::PrrPlant::fmu3::PrrPlant3;
use ::PrrPlant::*;
use fmi3::testing::{LogSink, capture};
use fmi3::types::fmi3Status::*;

const Q: u32 = 2;
const L_1: u32 = 23;

#[test]
fn getters_after_a_model_error_do_not_run_the_model_again() {
    let sink = LogSink::default();
    let token = std::ffi::CString::new(fmi3::description::token::<PrrPlant3>()).unwrap();
    // SAFETY: valid strings and callback; the sink outlives the instance.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"plant".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            sink.env(),
            Some(capture),
            None,
        )
    };
    assert!(!c.is_null(), "{}", sink.text());
    assert_eq!(
        fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
        fmi3OK
    );
    let mut q = [f64::NAN; 3];
    // SAFETY: one value reference, 3 values.
    let get = |q: &mut [f64; 3]| unsafe { fmi3GetFloat64(c, &Q, 1, q.as_mut_ptr(), 3) };
    assert_eq!(get(&mut q), fmi3OK, "{}", sink.text());
    // SAFETY: one value reference, one value.
    assert_eq!(unsafe { fmi3SetFloat64(c, &L_1, 1, &0.001, 1) }, fmi3OK);
    assert_eq!(
        get(&mut q),
        fmi3Error,
        "the pose is unreachable with l_1 = 1 mm"
    );
    assert!(sink.text().contains("cannot reach"), "{}", sink.text());
    assert_eq!(get(&mut q), fmi3Error, "{}", sink.text());
    assert!(
        sink.text().contains("not computed since the error"),
        "{}",
        sink.text()
    );
    assert_eq!(fmi3Reset(c), fmi3OK);
    assert_eq!(
        fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
        fmi3OK
    );
    assert_eq!(get(&mut q), fmi3OK, "{}", sink.text());
    // SAFETY: freed once.
    unsafe { fmi3FreeInstance(c) };
}
