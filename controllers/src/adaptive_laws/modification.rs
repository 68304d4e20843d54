//! The robustness options shared by the adaptive laws ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229), Remark 5).

use dobc_core::{ParameterError, Scalar, ToScalar, cast, require_non_negative, require_positive, to_f64};

/// Dead zone and σ-modification (leakage) of an adaptive law; both off by
/// default, which leaves the paper's law.
///
/// - Dead zone δ > 0: while |σ| < δ the law's learning term is zero (the
///   estimate only leaks, if leakage is on). With s = sat(σ/φ), δ = φ stops
///   learning inside the boundary layer, where Theorem 2's bound does not
///   hold anyway ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)).
/// - Leakage ν ≥ 0: the law gains a term −ν·G·θ̂ (G its gain matrix or
///   constant), which keeps the estimate bounded when σ never settles.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Modification<T> {
    dead_zone: Option<T>,
    leakage: Option<T>,
}

impl<T: Scalar> Modification<T> {
    /// No modification: the paper's law.
    pub fn none() -> Self {
        Self {
            dead_zone: None,
            leakage: None,
        }
    }

    /// Adds a dead zone |σ| < `width` (finite, > 0; named `dead_zone`).
    pub fn with_dead_zone(mut self, width: T) -> Result<Self, ParameterError> {
        require_positive("dead_zone", to_f64(width))?;
        self.dead_zone = Some(width);
        Ok(self)
    }

    /// Adds leakage ν = `rate` (finite, ≥ 0; named `leakage`).
    pub fn with_leakage(mut self, rate: T) -> Result<Self, ParameterError> {
        require_non_negative("leakage", to_f64(rate))?;
        self.leakage = Some(rate);
        Ok(self)
    }

    /// The dead-zone width δ, if any.
    pub fn dead_zone(&self) -> Option<T> {
        self.dead_zone
    }

    /// The leakage rate ν, if any.
    pub fn leakage(&self) -> Option<T> {
        self.leakage
    }

    /// True when the law learns at this σ (outside the dead zone).
    #[inline]
    pub fn learns(&self, sigma: T) -> bool {
        match self.dead_zone {
            Some(delta) => sigma.abs() >= delta,
            None => true,
        }
    }
}

impl<T: Scalar> ToScalar for Modification<T> {
    type With<U: Scalar> = Modification<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Modification<U>, ParameterError> {
        let mut m = Modification::none();
        if let Some(d) = self.dead_zone {
            m = m.with_dead_zone(cast(d))?;
        }
        if let Some(l) = self.leakage {
            m = m.with_leakage(cast(l))?;
        }
        Ok(m)
    }
}
