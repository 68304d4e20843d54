//! The multi-input design checks (method §4.1) on the two-link arm
//! (method §6.2): C G1 invertible over a region by faer's SVD over a grid,
//! cross-checked against the library's own σmin
//! (`MultiInputSurface::check_invertible_over`); −L G2 Hurwitz with Λₛ ≻ 0;
//! the gain conditions; and the random designs of `mechanical_designs`
//! passing the checks.

use dobc_controllers::MultiInputSurface;
use dobc_core::nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use dobc_plants::TwoLinkArm;
use dobc_validation::design::{DesignError, check_error_matrix_over, check_input_gain_over, check_multi_input_gains};
use dobc_validation::{Region, ci_config, mechanical_designs};
use proptest::prelude::*;

/// 1/λmax(H(q2 = 0)), the smallest singular value of C G1 = H⁻¹ over all
/// q (H's largest eigenvalue is largest at cos q2 = 1), in closed form.
fn predicted_minimum() -> f64 {
    let h = TwoLinkArm::<f64>::slotine_li().inertia_matrix(0.0);
    let (a, b, d) = (h[(0, 0)], h[(0, 1)], h[(1, 1)]);
    let largest = 0.5 * (a + d) + (0.25 * (a - d) * (a - d) + b * b).sqrt();
    1.0 / largest
}

fn surface() -> SMatrix<f64, 2, 4> {
    SMatrix::<f64, 2, 4>::new(2.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 1.0)
}

/// 9 points per axis over [−π, π] include q2 = 0 (the fifth).
const PER_AXIS: usize = 9;

fn grid(region: &Region<4>) -> Vec<SVector<f64, 4>> {
    let mut out = Vec::new();
    for k in 0..PER_AXIS.pow(4) {
        let mut idx = k;
        out.push(SVector::<f64, 4>::from_fn(|i, _| {
            let j = idx % PER_AXIS;
            idx /= PER_AXIS;
            region.lower[i] + (region.upper[i] - region.lower[i]) * j as f64 / (PER_AXIS - 1) as f64
        }));
    }
    out
}

#[test]
fn the_smallest_singular_value_of_c_g1_matches_the_library_and_the_closed_form() {
    let arm = TwoLinkArm::<f64>::slotine_li();
    let region = Region::two_link_arm();
    let report = check_input_gain_over(&arm, &surface(), &region, PER_AXIS, 1e-2).unwrap();
    assert_eq!(report.sampled, PER_AXIS.pow(4));
    // faer's SVD against the closed form: both exact to rounding of a 2×2
    // problem of O(1) entries, so 1e-12.
    assert!(
        (report.min_singular_value - predicted_minimum()).abs() < 1e-12,
        "{report:?}"
    );
    assert!(report.at[1].abs() < 1e-12, "the minimum is at q2 = 0: {report:?}");
    // The library's own σmin (its Jacobi iteration) over the same grid.
    let library = MultiInputSurface::new(surface()).unwrap();
    let (value, _) = library
        .check_invertible_over::<_, 2>(&arm, grid(&region), 1e-2)
        .unwrap();
    assert!(
        (value - report.min_singular_value).abs() < 1e-12,
        "{value} vs {report:?}"
    );
    // 0.340960, as method §4.1 prints it (6 digits; the value is 0.34096045).
    assert!((report.min_singular_value - 0.340960).abs() < 5e-7, "{report:?}");
}

#[test]
fn a_threshold_above_the_minimum_is_refused_naming_it_and_the_state() {
    let arm = TwoLinkArm::<f64>::slotine_li();
    let err = check_input_gain_over(&arm, &surface(), &Region::two_link_arm(), PER_AXIS, 0.5).unwrap_err();
    let DesignError::InputGainSingular {
        x,
        min_singular_value,
        threshold,
        failing,
        sampled,
    } = &err
    else {
        panic!("{err}");
    };
    assert!((min_singular_value - predicted_minimum()).abs() < 1e-12, "{err}");
    assert_eq!((*threshold, *sampled), (0.5, PER_AXIS.pow(4)));
    assert!(*failing >= 1 && x[1].abs() < 1e-12, "{err}");
    assert!(err.to_string().contains("threshold 5e-1"), "{err}");
}

fn observer(k: Matrix2<f64>) -> SMatrix<f64, 2, 4> {
    SMatrix::<f64, 2, 4>::from_fn(|i, j| if j >= 2 { k[(i, j - 2)] } else { 0.0 })
}

#[test]
fn the_observer_error_matrix_is_checked_over_the_region() {
    let arm = TwoLinkArm::<f64>::slotine_li();
    let region = Region::two_link_arm();
    // L = [0, 5 I]: Λ = 5 H⁻¹, symmetric; its smallest eigenvalue over q is
    // 5 / λmax(H(0)), to rounding.
    let report = check_error_matrix_over(&arm, &observer(Matrix2::identity() * 5.0), &region, PER_AXIS).unwrap();
    let (min, _) = report.min_symmetric_eigenvalue;
    assert!((min - 5.0 * predicted_minimum()).abs() < 1e-11, "{report:?}");
    assert!(report.max_real_part.0 < 0.0, "{report:?}");
    // L = [0, −I]: −Λ = H⁻¹ has positive eigenvalues: refused with them.
    let err = check_error_matrix_over(&arm, &observer(-Matrix2::identity()), &region, PER_AXIS).unwrap_err();
    let DesignError::ErrorMatrixNotHurwitz { eigenvalues, .. } = &err else {
        panic!("{err}");
    };
    assert!(eigenvalues.iter().all(|(re, _)| *re > 0.0), "{err}");
    // L = [0, diag(1, 100)]: −K H⁻¹ is Hurwitz (similar to −K^½ H⁻¹ K^½)
    // but the symmetric part of K H⁻¹ is indefinite somewhere: refused as
    // not positive definite, which the matrix Theorem 1 needs.
    let err =
        check_error_matrix_over(&arm, &observer(Matrix2::new(1.0, 0.0, 0.0, 100.0)), &region, PER_AXIS).unwrap_err();
    let DesignError::NotPositiveDefinite { name, min_eigenvalue } = &err else {
        panic!("{err}");
    };
    assert!(name.starts_with("L G2") && *min_eigenvalue <= 0.0, "{err}");
}

#[test]
fn the_gain_conditions_name_the_parameter_and_the_bound() {
    assert!(check_multi_input_gains(&Vector2::new(1.0, 2.0), 0.25).is_ok());
    for (eta, kappa, name) in [
        (Vector2::new(1.0, 0.0), 0.25, "eta[1]"),
        (Vector2::new(f64::NAN, 1.0), 0.25, "eta[0]"),
        (Vector2::new(1.0, 1.0), 0.1, "kappa"),
    ] {
        let err = check_multi_input_gains(&eta, kappa).unwrap_err();
        let DesignError::Gain { name: got, bound, .. } = &err else {
            panic!("{err}");
        };
        assert_eq!(got, name);
        assert!(bound.contains(if name == "kappa" { ">= 1/4" } else { "> 0" }), "{err}");
    }
}

proptest! {
    #![proptest_config(ci_config(32))]
    /// The random designs pass every design check on the arm's region.
    #[test]
    fn random_designs_pass_the_design_checks(design in mechanical_designs::<2>()) {
        let arm = TwoLinkArm::<f64>::slotine_li();
        let region = Region::two_link_arm();
        let c = SMatrix::<f64, 2, 4>::from_fn(|i, j| {
            if j == i { design.lambda[i] } else if j == i + 2 { 1.0 } else { 0.0 }
        });
        // 5 points per axis keep it quick (625 points; q2 = 0 among them).
        prop_assert!(check_input_gain_over(&arm, &c, &region, 5, 1e-2).is_ok());
        let l = design.observer_matrix::<4>().unwrap();
        let checked = check_error_matrix_over(&arm, &l, &region, 5);
        prop_assert!(checked.is_ok(), "{checked:?}");
        prop_assert!(check_multi_input_gains(&design.eta, design.kappa).is_ok());
    }
}
