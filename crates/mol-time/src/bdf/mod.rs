//! Variable-order, variable-step BDF (orders 1–5).
