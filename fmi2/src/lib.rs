//! FMI 2.0 layer (work in progress).
