//! # mol-problems: named test problems with reference solutions
