//! Integration tests of this crate, one binary (one link) with a module per topic.

mod jacobians;
