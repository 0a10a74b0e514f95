//! SSP 1.0 reading (work in progress).
