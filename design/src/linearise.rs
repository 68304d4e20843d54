//! The linearisation (A, b) of a nominal plant at an operating point, exact
//! through dual numbers, for the LQR design (method §10.6).

use crate::LqrError;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{Plant, ToScalar, VectorFields};
use num_dual::Dual64;

/// ẋ ≈ A(x − x*) + b(u − u*) + r at the operating point (x*, u*) of the
/// nominal model ẋ = f(x) + g1(x) u (d = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearisation<const N: usize> {
    /// A = ∂(f + g1 u)/∂x at (x*, u*).
    pub a: SMatrix<f64, N, N>,
    /// b = g1(x*).
    pub b: SVector<f64, N>,
    /// r = f(x*) + g1(x*) u*: zero at an equilibrium.
    pub residual: SVector<f64, N>,
}

/// The linearisation of `plant` at (`x`, `u`)
/// ([method §10.6](dobc_core::method#106-the-lqr-baseline)): column j of A
/// is the dual part of f + g1 u evaluated at x + ε e_j on [`Dual64`], so A is
/// exact to rounding (no difference step). The plant is rebuilt on
/// [`Dual64`] by [`ToScalar`] (its failure is [`LqrError::Parameter`]).
/// Refused ([`LqrError::NotFinite`], naming `A`, `b` or the residual as `r`)
/// when the model is not finite there.
pub fn linearise<P, const N: usize>(plant: &P, x: &SVector<f64, N>, u: f64) -> Result<Linearisation<N>, LqrError>
where
    P: ToScalar,
    P::With<Dual64>: Plant<Dual64, N>,
{
    let plant = plant.to_scalar::<Dual64>()?;
    let mut a = SMatrix::<f64, N, N>::zeros();
    let mut b = SVector::<f64, N>::zeros();
    let mut residual = SVector::<f64, N>::zeros();
    let u_dual = Dual64::from(u);
    for j in 0..N {
        let point = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(x[i], if i == j { 1.0 } else { 0.0 }));
        let terms = plant.terms(&point);
        let field = terms.field(u_dual, Dual64::from(0.0));
        for i in 0..N {
            a[(i, j)] = field[i].eps;
        }
        if j == 0 {
            let g1 = terms.g1();
            for i in 0..N {
                b[i] = g1[i].re;
                residual[i] = field[i].re;
            }
        }
    }
    check("A", a.as_slice(), N)?;
    check("b", b.as_slice(), N)?;
    check("r", residual.as_slice(), N)?;
    Ok(Linearisation { a, b, residual })
}

/// Every entry of the column-major `values` (rows `rows`) finite.
fn check(name: &'static str, values: &[f64], rows: usize) -> Result<(), LqrError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(LqrError::NotFinite {
            name,
            i: k % rows,
            j: k / rows,
            value: values[k],
        }),
    }
}
