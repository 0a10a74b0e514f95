//! Control laws (work in progress).
