//! What the workspace's tests and benchmarks share (a dev-dependency only):
//! - [`alloc_counter`]: a global allocator that counts the allocations of the current thread,
//!   for the "the hot path does not allocate" tests and benchmarks.

pub mod alloc_counter;
