//! Integration tests of mol-benches.

mod peer_fv;
