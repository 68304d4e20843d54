//! The LQR design (method §10.6): the closed form of the double integrator,
//! the Riccati residual, and the refusals (PBH, the imaginary axis, Q and R).
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use dobc_design::{LqrError, lqr, solve_care, solve_lyapunov, uncontrollable_modes};
use faer::Mat;

fn double_integrator() -> Matrix2<f64> {
    Matrix2::new(0.0, 1.0, 0.0, 0.0)
}

#[test]
fn double_integrator_has_the_closed_form_gain() {
    // Q = I, R = 1: P = [[√3, 1], [1, √3]], K = BᵀP = [1, √3] (method §10.6).
    // 1e-12: entries of order 1, the eigenvector basis and the Newton steps
    // leave a few hundred roundings (2.2e-16 each) at most.
    let d = lqr(&double_integrator(), &Vector2::new(0.0, 1.0), &Matrix2::identity(), 1.0).unwrap();
    let s3 = 3f64.sqrt();
    println!("K = {:?}, residual = {:e}", d.gain, d.residual);
    assert!((d.gain - Vector2::new(1.0, s3)).amax() < 1e-12, "{}", d.gain);
    assert!((d.riccati - Matrix2::new(s3, 1.0, 1.0, s3)).amax() < 1e-12);
    assert!(d.residual < 1e-12, "{}", d.residual);
    // Closed loop s² + √3 s + 1: poles (−√3 ± i)/2.
    for (re, im) in &d.closed_loop {
        assert!(
            (re + s3 / 2.0).abs() < 1e-12 && (im.abs() - 0.5).abs() < 1e-12,
            "{re} {im}"
        );
    }
    // For R = r the same algebra gives p12 = √r, p22 = √(r(2√r + 1)), so
    // K = [1/√r, √(1/r + 2/√r)]; r = 100 checks it away from r = 1.
    let r: f64 = 100.0;
    let slow = lqr(&double_integrator(), &Vector2::new(0.0, 1.0), &Matrix2::identity(), r).unwrap();
    let k2 = (1.0 / r + 2.0 / r.sqrt()).sqrt();
    // The residual's terms are of size r here: 1e-12 of it.
    assert!(slow.residual < 1e-12 * r, "{}", slow.residual);
    assert!(
        (slow.gain - Vector2::new(1.0 / r.sqrt(), k2)).amax() < 1e-12,
        "{}",
        slow.gain
    );
}

#[test]
fn a_third_order_design_satisfies_the_riccati_equation() {
    // An unstable chain with couplings: the residual, relative to the size
    // of its terms, is at rounding level, and A − BK is Hurwitz.
    let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 2.0, -1.0, 0.5);
    let b = Vector3::new(0.0, 0.0, 2.0);
    let q = Matrix3::new(4.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 1.0);
    let d = lqr(&a, &b, &q, 0.5).unwrap();
    let ric = a.transpose() * d.riccati + d.riccati * a - d.riccati * b * b.transpose() * d.riccati / 0.5 + q;
    println!(
        "residual {:e} (recomputed {:e}), K = {}",
        d.residual,
        ric.norm(),
        d.gain
    );
    // 1e-12 of the size of its terms: a few hundred roundings (measured
    // 2.0e-15 against terms of size ~20).
    let size = (d.riccati * a).norm() + q.norm();
    assert!(ric.norm() < 1e-12 * size.max(1.0), "{}", ric.norm());
    assert!(d.closed_loop.iter().all(|(re, _)| *re < 0.0));
    // P is symmetric positive definite (Q ≻ 0).
    assert!(d.riccati.symmetric_eigenvalues().min() > 0.0);
}

#[test]
fn an_uncontrollable_unstable_mode_is_refused_naming_its_eigenvalue() {
    // A = diag(1, −2), B = [0, 1]ᵀ: λ = 1 is not reached by u.
    let a = Matrix2::new(1.0, 0.0, 0.0, -2.0);
    let err = lqr(&a, &Vector2::new(0.0, 1.0), &Matrix2::identity(), 1.0).unwrap_err();
    match err {
        LqrError::NotStabilisable { re, im, singular_value } => {
            assert!((re - 1.0).abs() < 1e-12 && im == 0.0 && singular_value < 1e-12, "{err}");
        }
        other => panic!("expected NotStabilisable, got {other}"),
    }
    assert!(format!("{err}").contains("eigenvalue 1"), "{err}");
    // An unstable oscillation u cannot reach: λ = 0.5 ± 2i, named with Im > 0.
    let a3 = Matrix3::new(0.5, 2.0, 0.0, -2.0, 0.5, 0.0, 0.0, 0.0, -1.0);
    let err = lqr(&a3, &Vector3::new(0.0, 0.0, 1.0), &Matrix3::identity(), 1.0).unwrap_err();
    assert!(
        matches!(err, LqrError::NotStabilisable { re, im, .. } if (re - 0.5).abs() < 1e-12 && (im - 2.0).abs() < 1e-12),
        "{err}"
    );
    // The double integrator driven in its first state only: λ = 0 (double).
    let err = lqr(&double_integrator(), &Vector2::new(1.0, 0.0), &Matrix2::identity(), 1.0).unwrap_err();
    assert!(
        matches!(err, LqrError::NotStabilisable { re, .. } if re.abs() < 1e-12),
        "{err}"
    );
}

#[test]
fn an_uncontrollable_stable_mode_is_accepted() {
    // A = diag(−1, 0), B = [0, 1]ᵀ: λ = −1 is uncontrollable but stable.
    let a = Matrix2::new(-1.0, 0.0, 0.0, 0.0);
    let b = Vector2::new(0.0, 1.0);
    let fa = Mat::<f64>::from_fn(2, 2, |i, j| a[(i, j)]);
    let fb = Mat::<f64>::from_fn(2, 1, |i, _| b[i]);
    let modes = uncontrollable_modes(fa.as_ref(), fb.as_ref()).unwrap();
    assert_eq!(modes.len(), 1);
    assert!((modes[0].re + 1.0).abs() < 1e-12);
    let d = lqr(&a, &b, &Matrix2::identity(), 1.0).unwrap();
    // Decoupled: P = diag(1/2, 1) (the scalar CARE −2p + 1 = 0 and
    // −p² + 1 = 0), K = [0, 1].
    assert!(
        (d.riccati - Matrix2::new(0.5, 0.0, 0.0, 1.0)).amax() < 1e-12,
        "{}",
        d.riccati
    );
    assert!((d.gain - Vector2::new(0.0, 1.0)).amax() < 1e-12);
}

#[test]
fn an_undetectable_mode_on_the_axis_is_refused() {
    // Q = 0 on the double integrator: the Hamiltonian's eigenvalues are all 0.
    let err = lqr(&double_integrator(), &Vector2::new(0.0, 1.0), &Matrix2::zeros(), 1.0).unwrap_err();
    assert!(matches!(err, LqrError::ImaginaryAxis { .. }), "{err}");
}

#[test]
fn q_and_r_are_checked_with_their_names() {
    let a = double_integrator();
    let b = Vector2::new(0.0, 1.0);
    let err = lqr(&a, &b, &Matrix2::new(1.0, 0.5, 0.0, 1.0), 1.0).unwrap_err();
    assert!(matches!(err, LqrError::NotSymmetric { name: "Q", .. }), "{err}");
    let err = lqr(&a, &b, &Matrix2::new(1.0, 0.0, 0.0, -1.0), 1.0).unwrap_err();
    assert!(matches!(err, LqrError::Definiteness { name: "Q", .. }), "{err}");
    let err = lqr(&a, &b, &Matrix2::identity(), 0.0).unwrap_err();
    assert!(matches!(err, LqrError::Definiteness { name: "R", .. }), "{err}");
    let err = lqr(&a, &b, &Matrix2::identity(), f64::NAN).unwrap_err();
    assert!(matches!(err, LqrError::NotFinite { name: "R", .. }), "{err}");
    let fa = Mat::<f64>::zeros(2, 2);
    let fb = Mat::<f64>::zeros(3, 1);
    let err = solve_care(
        fa.as_ref(),
        fb.as_ref(),
        fa.as_ref(),
        Mat::<f64>::identity(1, 1).as_ref(),
    )
    .unwrap_err();
    assert!(matches!(err, LqrError::Shape { name: "B", .. }), "{err}");
}

#[test]
fn the_lyapunov_solve_meets_its_equation() {
    // A Hurwitz, C = I: AᵀX + XA + C = 0 to rounding, X symmetric.
    let a = Mat::<f64>::from_fn(3, 3, |i, j| {
        [[-2.0, 1.0, 0.0], [0.0, -1.0, 3.0], [0.5, 0.0, -4.0]][i][j]
    });
    let c = Mat::<f64>::identity(3, 3);
    let x = solve_lyapunov(a.as_ref(), c.as_ref()).unwrap();
    let res = a.transpose() * &x + &x * &a + &c;
    let worst = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| res[(i, j)].abs().max((x[(i, j)] - x[(j, i)]).abs()))
        .fold(0.0, f64::max);
    assert!(worst < 1e-13, "{worst}");
}
