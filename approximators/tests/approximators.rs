//! Both approximators satisfy their contracts at sampled inputs.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_approximators::{GaussianRbf, NormalizedGaussian, RbfLayout};
use dobc_core::Approximator;
use dobc_core::nalgebra::{SMatrix, Vector2};
use proptest::prelude::*;

fn layout() -> RbfLayout<f64, 2, 10> {
    RbfLayout::diagonal(-1.0, 1.0, 1.0).unwrap()
}

proptest! {
    /// φᵢ = exp(−‖x − cᵢ‖²/bᵢ²) with the paper's nodes, at any x.
    #[test]
    fn rbf_features_are_the_gaussians(x1 in -3.0..3.0f64, x2 in -3.0..3.0f64, b in 0.2..3.0f64) {
        let layout = RbfLayout::<f64, 2, 10>::diagonal(-1.0, 1.0, b).unwrap();
        let phi = GaussianRbf::new(layout).features(&Vector2::new(x1, x2));
        for i in 0..10 {
            let a = -1.0 + 2.0 * i as f64 / 9.0;
            let want = (-((x1 - a).powi(2) + (x2 - a).powi(2)) / (b * b)).exp();
            prop_assert!((phi[i] - want).abs() <= 1e-15, "node {}: {} vs {}", i, phi[i], want);
            prop_assert!(phi[i] > 0.0 && phi[i] <= 1.0);
        }
    }

    /// The fuzzy basis is a partition of unity and a rescaled RBF vector.
    #[test]
    fn fuzzy_basis_is_a_partition_of_unity(x1 in -5.0..5.0f64, x2 in -5.0..5.0f64) {
        let x = Vector2::new(x1, x2);
        let phi = NormalizedGaussian::new(layout()).features(&x);
        let g = GaussianRbf::new(layout()).features(&x);
        prop_assert!((phi.sum() - 1.0).abs() < 1e-14);
        prop_assert!((phi - g / g.sum()).norm() < 1e-13 * (1.0 + phi.norm()));
    }

    /// The output is Ŵᵀφ for both implementations.
    #[test]
    fn output_is_w_transpose_phi(x1 in -2.0..2.0f64, x2 in -2.0..2.0f64, s in -5.0..5.0f64) {
        let x = Vector2::new(x1, x2);
        let w = SMatrix::<f64, 10, 2>::from_fn(|i, j| s * (i as f64 - 2.0 * j as f64));
        let rbf = GaussianRbf::new(layout());
        let fz = NormalizedGaussian::new(layout());
        prop_assert!((rbf.output(&w, &x) - w.transpose() * rbf.features(&x)).norm() < 1e-12);
        prop_assert!((fz.output(&w, &x) - w.transpose() * fz.features(&x)).norm() < 1e-12);
    }
}
