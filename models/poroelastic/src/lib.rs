//! # poroelastic: periodic loading of a soft porous layer
