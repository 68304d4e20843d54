//! Gao's discrete reaching law (Gao, Wang & Homaifa 1995) as a law of the
//! 2-sliding controller, for the sampled-data loop.

use crate::{SecondOrderController, SecondOrderLaw, Sign};
use alloc::format;
use dobc_core::{ParameterError, Scalar, SwitchingLaw, ToScalar, cast, lit, require_positive, to_f64};

/// Gao's discrete reaching law on the linear surface s = c σ + σ̇,
/// σ = x1 − x_d1, for a controller sampled with period T
/// ([method §11.7](dobc_core::method#117-gaos-discrete-reaching-law)):
///
/// ```text
/// s(k+1) = (1 − qT) s(k) − εT sign s(k),   q, ε > 0,   1 − qT > 0
/// ```
///
/// $$s_{k+1} = (1 - qT)\,s_k - \varepsilon T\operatorname{sign}s_k$$
///
/// With σ̈ = v held over the sample (the [`SecondOrderController`]'s
/// compensation makes σ̈ = v + g d̃ along the nominal plant),
/// s(k+1) = s(k) + cTσ̇(k) + T(1 + cT/2) v, so the law is
///
/// ```text
/// v = −(q s + ε sign s + c σ̇) / (1 + cT/2)
/// ```
///
/// exact for the double integrator with d̃ = 0 and a reference of constant
/// ẍ_{1d} (constant references included). The sequence then enters
/// |s| ≤ εT and settles on the 2-cycle ±εT/(2 − qT)
/// ([`GaoReaching::band`]), attracting with the factor (1 − qT)² per two
/// samples. The law assumes the loop's sample period is `period`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaoReaching<T> {
    c: T,
    q: T,
    epsilon: T,
    period: T,
}

/// The discrete reaching-law controller: [`SecondOrderController`] with
/// [`GaoReaching`].
pub type GaoController<T> = SecondOrderController<GaoReaching<T>, T>;

impl<T: Scalar> GaoReaching<T> {
    /// The law with surface slope `c`, rate `q`, switching gain `epsilon`
    /// and sample period `period` (all finite, > 0), and 1 − q·period > 0
    /// (an error names `q` otherwise).
    pub fn new(c: T, q: T, epsilon: T, period: T) -> Result<Self, ParameterError> {
        require_positive("c", to_f64(c))?;
        require_positive("q", to_f64(q))?;
        require_positive("epsilon", to_f64(epsilon))?;
        require_positive("period", to_f64(period))?;
        let (qf, tf) = (to_f64(q), to_f64(period));
        if 1.0 - qf * tf <= 0.0 {
            return Err(ParameterError::new(
                "q",
                qf,
                format!("< 1/period = {} (1 − qT > 0, Gao, Wang & Homaifa 1995)", 1.0 / tf),
            ));
        }
        Ok(Self { c, q, epsilon, period })
    }

    /// s = c σ + σ̇.
    #[inline]
    pub fn s(&self, sigma: T, sigma_dot: T) -> T {
        self.c * sigma + sigma_dot
    }

    /// The 2-cycle's amplitude εT/(2 − qT): |s(k)| → it (with d̃ = 0).
    pub fn band(&self) -> f64 {
        let (q, e, t) = (to_f64(self.q), to_f64(self.epsilon), to_f64(self.period));
        e * t / (2.0 - q * t)
    }

    /// The sample period the law was designed for.
    pub fn period(&self) -> T {
        self.period
    }
}

impl<T: Scalar> SecondOrderLaw<T> for GaoReaching<T> {
    #[inline]
    fn v(&self, sigma: T, sigma_dot: T) -> T {
        let s = self.s(sigma, sigma_dot);
        let half: T = lit(0.5);
        -(self.q * s + self.epsilon * Sign.switch(s) + self.c * sigma_dot) / (T::one() + half * self.c * self.period)
    }
}

impl<T: Scalar> ToScalar for GaoReaching<T> {
    type With<U: Scalar> = GaoReaching<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<GaoReaching<U>, ParameterError> {
        GaoReaching::new(cast(self.c), cast(self.q), cast(self.epsilon), cast(self.period))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_checked_with_names() {
        assert_eq!(GaoReaching::new(0.0, 1.0, 1.0, 0.01).unwrap_err().name, "c");
        assert_eq!(GaoReaching::new(1.0, -1.0, 1.0, 0.01).unwrap_err().name, "q");
        assert_eq!(GaoReaching::new(1.0, 1.0, 0.0, 0.01).unwrap_err().name, "epsilon");
        assert_eq!(GaoReaching::new(1.0, 1.0, 1.0, f64::NAN).unwrap_err().name, "period");
        // 1 − qT = 0 and < 0.
        assert_eq!(GaoReaching::new(1.0, 100.0, 1.0, 0.01).unwrap_err().name, "q");
        assert_eq!(GaoReaching::new(1.0, 150.0, 1.0, 0.01).unwrap_err().name, "q");
        let g = GaoReaching::new(2.0, 10.0, 1.0, 0.01).unwrap();
        // εT/(2 − qT) = 0.01/1.9.
        assert!((g.band() - 0.01 / 1.9).abs() < 1e-17);
        assert_eq!(g.to_scalar::<f32>().unwrap().period(), 0.01);
    }
}
