//! Radau IIA, 3 stages, order 5.
