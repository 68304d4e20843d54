//! The vector NDO (method §4.1): exponential decay of d̃ for a constant d,
//! the design check, and the run-time check of L G2.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use dobc_core::{EvalError, MultiInputObserver, MultiInputPlant, MultiInputTerms, Rate, Rk4, System, cast_matrix};
use dobc_observers::VectorNdo;

/// A nonlinear plant with N = M = P = 2 and constant G2 = I:
/// ẋ = [−x1 + sin x2, −x2³] + G1(x) u + d, G1 = [[1, x1], [0, 1]].
struct Coupled;

impl MultiInputPlant<f64, 2, 2, 2> for Coupled {
    fn terms(&self, x: &Vector2<f64>) -> MultiInputTerms<f64, 2, 2, 2> {
        MultiInputTerms {
            f: Vector2::new(-x[0] + x[1].sin(), -x[1].powi(3)),
            g1: Matrix2::new(1.0, x[0], 0.0, 1.0),
            g2: Matrix2::identity(),
        }
    }
}

/// The plant under a constant d and a fixed input, with the observer's z
/// integrated beside it.
struct ObserverRun {
    ndo: VectorNdo<f64, 2, 2>,
    d: Vector2<f64>,
    u: Vector2<f64>,
}

impl System<f64> for ObserverRun {
    type State = (Vector2<f64>, Vector2<f64>);
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, s: &Self::State) -> Result<Rate<Self::State, ()>, EvalError> {
        let (x, z) = s;
        let terms = Coupled.terms(x);
        let x_dot = terms.field(&self.u, &self.d);
        let z_dot = self.ndo.derivative(t, x, &terms, z, &self.u)?;
        Ok(Rate {
            derivative: (x_dot, z_dot),
            output: (),
        })
    }
}

/// exp(−L t) for L = [[a, b], [0, c]] (a ≠ c): [[e^{−at}, b (e^{−at} − e^{−ct})/(a − c)], [0, e^{−ct}]]
/// (the (0, 1) entry is −b t + O(t²), as I − L t says).
fn exp_minus(l: &Matrix2<f64>, t: f64) -> Matrix2<f64> {
    let (a, b, c) = (l[(0, 0)], l[(0, 1)], l[(1, 1)]);
    Matrix2::new(
        (-a * t).exp(),
        b * ((-a * t).exp() - (-c * t).exp()) / (a - c),
        0.0,
        (-c * t).exp(),
    )
}

#[test]
fn the_error_decays_as_the_matrix_exponential() {
    // L G2 = L (G2 = I), not symmetric, eigenvalues 2 and 3; its symmetric
    // part [[2, 0.5], [0.5, 3]] is positive definite.
    let l = Matrix2::new(2.0, 1.0, 0.0, 3.0);
    let run = ObserverRun {
        ndo: VectorNdo::new(l).unwrap(),
        d: Vector2::new(0.7, -1.2),
        u: Vector2::new(0.3, 0.1),
    };
    let x0 = Vector2::new(0.4, -0.2);
    let d_hat0 = Vector2::new(0.0, 0.5);
    let z0 = MultiInputObserver::<f64, 2, 2, 2>::initial_state(&run.ndo, &x0, &d_hat0);
    let mut s = (x0, z0);
    let (h, steps) = (1e-3, 2000);
    let error0 = run.d - d_hat0;
    let mut worst: f64 = 0.0;
    for k in 1..=steps {
        s = Rk4.step(&run, f64::from(k - 1) * h, &s, h).unwrap().0;
        let d_hat = s.1 + run.ndo.p(&s.0);
        let expected = exp_minus(&l, f64::from(k) * h) * error0;
        worst = worst.max(((run.d - d_hat) - expected).amax());
    }
    // d̃ = d − z − L x obeys the closed linear ODE d̃̇ = −L d̃ exactly (G2
    // and L constant), and RK4 is linear, so the computed d̃ is RK4's on
    // that ODE: its global error is at most T λmax⁵ h⁴ / 120 · |d̃(0)| =
    // 2 · 3⁵ · 1e-12 / 120 · 1.7 ≈ 6.9e-12, plus the rounding of 2000 steps
    // (≈ 2000 · 4 ulp of 1 ≈ 1.8e-12). 1e-10 leaves a margin of 10.
    assert!(worst < 1e-10, "largest deviation from exp(-L G2 t) d~(0): {worst:e}");
    // And d̃ did decay: e^{−2 · 2} of its size.
    let final_error = run.d - (s.1 + run.ndo.p(&s.0));
    assert!(final_error.amax() < 0.05 * error0.amax(), "{final_error}");
}

#[test]
fn the_design_check_reports_the_eigenvalues() {
    let x = Vector2::new(0.1, 0.2);
    let terms = Coupled.terms(&x);
    let good = VectorNdo::new(Matrix2::new(2.0, 1.0, 0.0, 3.0)).unwrap();
    let mut eigenvalues = good.check_hurwitz(&x, &terms).unwrap();
    eigenvalues.sort_by(|a, b| a.0.total_cmp(&b.0));
    // −L is triangular: its eigenvalues are its diagonal, −3 and −2; the
    // Schur iteration finds them to a few ulp.
    assert!((eigenvalues[0].0 + 3.0).abs() < 1e-12 && (eigenvalues[1].0 + 2.0).abs() < 1e-12);
    // L = [[1, 0], [0, −0.5]]: −L has the eigenvalue +0.5.
    let bad = VectorNdo::new(Matrix2::new(1.0, 0.0, 0.0, -0.5)).unwrap();
    let e = bad.check_hurwitz(&x, &terms).unwrap_err();
    assert_eq!(e.name, "L");
    assert!((e.value - 0.5).abs() < 1e-12, "{e}");
    assert!(e.bound.contains("Hurwitz") && e.bound.contains("0.5"), "{e}");
    // A non-finite entry of L is refused by name.
    let e = VectorNdo::<f64, 2, 2>::new(Matrix2::new(1.0, f64::NAN, 0.0, 1.0)).unwrap_err();
    assert_eq!(e.name, "L[0][1]");
}

#[test]
fn a_gain_whose_symmetric_part_is_indefinite_is_refused_at_run_time() {
    // L = [[1, 4], [0, 1]]: −L is Hurwitz (eigenvalues −1, −1), but its
    // symmetric part [[1, 2], [2, 1]] has the eigenvalue −1, so V = ½ d̃ᵀd̃
    // is not a Lyapunov function of the error (method §4.1).
    let x = Vector2::new(0.1, 0.2);
    let terms = Coupled.terms(&x);
    let ndo = VectorNdo::new(Matrix2::new(1.0, 4.0, 0.0, 1.0)).unwrap();
    assert!(ndo.check_hurwitz(&x, &terms).is_ok());
    let e = MultiInputObserver::<f64, 2, 2, 2>::estimate(&ndo, 0.5, &x, &terms, &Vector2::zeros()).unwrap_err();
    match e {
        EvalError::ObserverGainNotPositiveDefinite {
            t,
            x: at,
            smallest_eigenvalue,
        } => {
            assert_eq!((t, at), (0.5, vec![0.1, 0.2]));
            // The Jacobi iteration stops at 1e-15 of the matrix's size.
            assert!((smallest_eigenvalue + 1.0).abs() < 1e-12, "{smallest_eigenvalue}");
        }
        other => panic!("expected ObserverGainNotPositiveDefinite, got {other:?}"),
    }
}

#[test]
fn one_channel_refuses_a_non_positive_gain_as_the_scalar_ndo() {
    struct Scalar1;
    impl MultiInputPlant<f64, 2, 1, 1> for Scalar1 {
        fn terms(&self, x: &Vector2<f64>) -> MultiInputTerms<f64, 2, 1, 1> {
            MultiInputTerms {
                f: Vector2::new(x[1], 0.0),
                g1: SMatrix::<f64, 2, 1>::new(0.0, 1.0),
                g2: SMatrix::<f64, 2, 1>::new(0.0, -1.0),
            }
        }
    }
    let x = Vector2::new(0.0, 1.0);
    let ndo = VectorNdo::new(SMatrix::<f64, 1, 2>::new(0.0, 2.0)).unwrap();
    let e = MultiInputObserver::<f64, 2, 1, 1>::estimate(&ndo, 0.0, &x, &Scalar1.terms(&x), &SVector::zeros());
    assert!(matches!(e, Err(EvalError::ObserverGainNotPositive { lambda, .. }) if lambda == -2.0));
    // The gain converts to f32 and back.
    let ndo32 = dobc_core::ToScalar::to_scalar::<f32>(&ndo).unwrap();
    assert_eq!(cast_matrix::<f32, f64, 1, 2>(ndo32.gain()), *ndo.gain());
}
