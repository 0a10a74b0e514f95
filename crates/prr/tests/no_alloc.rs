//! `Plant::step` and `Trajectory::sample` must not allocate (also on the error path).
#![allow(unsafe_code)] // calls the FMI C boundary / implements an allocator; each block has a `// SAFETY:` comment

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use prr::*;

struct Counting;

thread_local! {
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: every call is forwarded unchanged to the system allocator; only a counter is added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        // SAFETY: the caller's contract for `alloc` is passed on unchanged.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout (see `alloc`).
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let before = COUNT.with(|c| c.get());
    let r = f();
    (r, COUNT.with(|c| c.get()) - before)
}

#[test]
fn step_and_sample_do_not_allocate() {
    // The counter works.
    assert!(allocations(|| std::hint::black_box(vec![1u8; 16])).1 >= 1);
    let p = PlantParams {
        disturbance: Disturbance {
            axis: 1,
            force: 10.0,
            start: 0.0025,
            duration: 0.001,
        },
        ..Default::default()
    };
    let mut plant = Plant::new(p).unwrap();
    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    let (_, n) = allocations(|| {
        for k in 0..10 {
            let t = k as f64 * 1e-3;
            let s = tr.sample(t).unwrap();
            let tau = 1e5 * (s.q_ref - plant.q_measured());
            plant.step(t, 1e-3, [tau.x, tau.y, tau.z]).unwrap();
            let _ = plant.state().to_array();
        }
    });
    assert_eq!(n, 0, "allocations in the step path");
    // Error path: push the plant out of the workspace.
    let (res, n) = allocations(|| {
        let mut t = 0.01;
        loop {
            if let Err(e) = plant.step(t, 1e-3, [300.0, 300.0, -300.0]) {
                break Some(e);
            }
            t += 1e-3;
            if t > 5.0 {
                break None;
            }
        }
    });
    assert!(res.is_some());
    assert_eq!(n, 0, "allocations in the error path");
}
