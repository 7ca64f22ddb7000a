//! Runnable examples live beside this file (`cargo run -p mol-examples --example NAME`); this
//! library is empty.
