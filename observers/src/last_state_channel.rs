//! The channel an observer of the last state reads: (fₙ, b, g), the last
//! row of the nominal fields, with g ≠ 0 checked (the ESO and the
//! super-twisting estimator divide by g or need it to reach xₙ).

use dobc_core::nalgebra::SVector;
use dobc_core::{EvalError, Scalar, VectorFields};

/// (fₙ, b, g) of `terms` at `(t, x)`, or an [`EvalError::Component`] named
/// `observer` when g = 0 (the disturbance does not reach xₙ).
#[inline]
pub(crate) fn last_state_channel<T: Scalar, const N: usize, F: VectorFields<T, N>>(
    observer: &str,
    terms: &F,
    t: T,
    x: &SVector<T, N>,
) -> Result<(T, T, T), EvalError> {
    let (f_n, b, g) = terms.last_row();
    if g == T::zero() {
        return Err(EvalError::component(
            observer,
            "g2_n = 0: the disturbance does not reach x_n",
            t,
            x,
        ));
    }
    Ok((f_n, b, g))
}
