//! Integration tests of dobc-validation, gathered in one binary (fast builds).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

mod chaos;
mod counterexamples;
mod design;
mod downstream;
mod fuzz;
mod layers;
mod multi_input_design;
mod multi_input_theorem1;
mod observer_error;
mod pointwise;
mod scalar_conversion;
mod super_twisting;
mod theorem2;
mod trajectory;
mod user_loop;
