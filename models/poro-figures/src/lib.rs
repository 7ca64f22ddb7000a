//! # poro-figures: the paper's figures and Table 1
//!
//! Every figure of Fiori, Pramanik & MacMinn (figures 2–17) and its Table 1, recomputed by the
//! poroelastic model. A figure is data ([`model::Figure`]: panels of curves, or a table) made
//! by its definition in [`figures`]; the renderer draws it as PNG (at a chosen density) and SVG and writes each plotted
//! curve to CSV. `poro figure <name>|all --out DIR` is the command line; `docs/figures.md`
//! compares each figure with the paper.

pub mod common;
pub mod csv;
pub mod error;
pub mod figures;
pub mod model;
pub mod output;
pub mod render;

pub use error::FigureError;
pub use model::{Figure, Quality};
pub use output::{write_figure, write_figure_at};
