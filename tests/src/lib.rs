//! Cross-crate tests live beside this file (`stack.rs`); this library is empty.
