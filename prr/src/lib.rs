//! P-R-R manipulator core (work in progress).
