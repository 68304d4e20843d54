//! # dobc-examples
//!
//! dobc used as a downstream crate would use it: one dependency, `dobc`,
//! and `use dobc::prelude::*;`. Each example is a
//! `[[example]]` with `test = true`, so `cargo test --workspace` runs it
//! (its `#[test]` calls the same `run()` that `main` calls); run one by hand
//! with `cargo run -p dobc-examples --example NAME`.
//!
//! * `mass_spring_damper` — a custom plant (a mass–spring–damper with
//!   Coulomb friction the controller does not know), written from scratch
//!   by implementing [`dobc::core::Plant`] and [`dobc::core::Disturbance`],
//!   controlled by the NDO (eqs. 9–12) and the SMC of eq. (14).
//! * `f32_controller` — the same loop in `f32` and in `f64`, side by side.
//! * `compare_third_order` — a user's third-order servo: the NDO, ESO,
//!   harmonic, super-twisting and UDE observers compared with
//!   `dobc::study`, against linear theory, and a sweep of x(0).
//! * `swap_observer` — the same loop with the NDO and without it: the
//!   observer is swapped in one line.
//! * `two_carts` — a user's multi-input plant (two carts joined by a
//!   spring, N = 4, M = P = 2) written by implementing
//!   [`dobc::core::MultiInputPlant`], under the vector NDO
//!   ([`dobc::observers::VectorNdo`]) and the multi-input SMC
//!   ([`dobc::controllers::MultiInputSmc`], method §4.1), with and
//!   without the observer.
