//! Integration tests of this crate, one binary (one link) with a module per topic.

mod claim1_example;
mod claim2_lpe_scaling;
mod claim3_qs_scaling;
mod claim4_localisation;
mod claim5_collapse;
mod claim6_transient_decay;
mod claim7_spatial_convergence;
mod claim8_constitutive_asymmetry;
mod constitutive_figure;
mod paper_numbers;
mod render_outputs;
mod table_tpe_values;
