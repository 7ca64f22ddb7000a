//! # mol-space: spatial discretisations and 1D PDE problems
