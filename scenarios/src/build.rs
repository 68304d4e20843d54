//! From spec data to typed components (generic over the scalar).

use crate::ScenarioError;
use crate::spec::*;
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ConstantReference, Disturbance, InputUncertainty, ModelError, ParameterError, Reference, ReferencePoint, Scalar,
    SinusoidalReference, ToScalar, lit,
};
use dobc_plants::{
    ConstantDisturbance, GyroForcing, GyroModelError, PendulumModelError, QuadraticInputUncertainty, Ramp,
    SineOfStateProduct, Sinusoid,
};

/// The state size of the paper's two plants, the pendulum and the gyro
/// (the arm has 3; the spec-level pieces are generic over the state size).
pub const N: usize = 2;

/// Reads an N-vector from the spec, naming `key` when it has the wrong length
/// or a non-finite entry.
pub fn vector<T: Scalar, const N: usize>(key: &str, v: &[f64]) -> Result<SVector<T, N>, ScenarioError> {
    if v.len() != N {
        return Err(ScenarioError::invalid(
            key,
            format!("expected {N} values, got {}", v.len()),
        ));
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(ScenarioError::invalid(
            format!("{key}[{i}]"),
            format!("{} is not finite", v[i]),
        ));
    }
    Ok(SVector::<T, N>::from_fn(|i, _| lit(v[i])))
}

/// d(t, x) as the sum of the spec's terms, held by kind: the constants
/// summed once, the ramps' slopes summed once, the sinusoids, the
/// state-product terms' amplitudes summed once, the gyro forcings. Evaluated
/// kind by kind (constants, ramps, sinusoids, A sin(x1 x2), gyro forcings;
/// within a kind in file order), each kind only
/// when present — so no term's work is done for a spec that lacks it (a list
/// of mixed terms let the compiler compute sin(x1 x2) for every spec).
#[derive(Debug, Clone, PartialEq)]
pub struct SpecDisturbance<T> {
    constant: Option<ConstantDisturbance<T>>,
    ramp: Option<Ramp<T>>,
    /// The first sinusoid, held inline (a zero one, A = ω = φ = 0, when
    /// the spec has none; then not evaluated): 24 instructions a step less
    /// than in the `Vec` on pendulum-tracking. (A spec without a term of
    /// x shares its whole d between the stages at one time through
    /// `Disturbance::time_only`; docs/performance.md has the figures.)
    first_sinusoid: Sinusoid<T>,
    /// Whether the spec has a sinusoid (`first_sinusoid` is its first).
    has_sinusoid: bool,
    /// The sinusoids after the first, in file order.
    sinusoids: Vec<Sinusoid<T>>,
    state_product: Option<SineOfStateProduct<T>>,
    gyro: Vec<GyroForcing<T>>,
}

impl<T: Scalar> SpecDisturbance<T> {
    /// Builds the terms, naming `truth.disturbance[i].…` on a bad value.
    pub fn new(spec: &[DisturbanceTerm]) -> Result<Self, ScenarioError> {
        let mut constant: Option<f64> = None;
        let mut ramp: Option<f64> = None;
        let mut state_product: Option<f64> = None;
        let zero = T::zero();
        let mut d = Self {
            constant: None,
            ramp: None,
            // The zero sinusoid A = ω = φ = 0 is valid (all finite).
            first_sinusoid: Sinusoid::new(zero, zero, zero)
                .map_err(|e| ScenarioError::parameter("truth.disturbance", e))?,
            has_sinusoid: false,
            sinusoids: Vec::new(),
            state_product: None,
            gyro: Vec::new(),
        };
        for (i, term) in spec.iter().enumerate() {
            let section = format!("truth.disturbance[{i}]");
            let err = |e| ScenarioError::parameter(&section, e);
            match *term {
                DisturbanceTerm::Constant { value } => {
                    ConstantDisturbance::<T>::new(lit(value)).map_err(err)?;
                    constant = Some(constant.map_or(value, |c| c + value));
                }
                DisturbanceTerm::Ramp { slope } => {
                    Ramp::<T>::new(lit(slope)).map_err(err)?;
                    ramp = Some(ramp.map_or(slope, |r| r + slope));
                }
                DisturbanceTerm::Sinusoid {
                    amplitude,
                    omega,
                    phase,
                } => {
                    let sinusoid = Sinusoid::new(lit(amplitude), lit(omega), lit(phase)).map_err(err)?;
                    if d.has_sinusoid {
                        d.sinusoids.push(sinusoid);
                    } else {
                        d.first_sinusoid = sinusoid;
                        d.has_sinusoid = true;
                    }
                }
                DisturbanceTerm::SineOfStateProduct { amplitude } => {
                    SineOfStateProduct::<T>::new(lit(amplitude)).map_err(err)?;
                    state_product = Some(state_product.map_or(amplitude, |a| a + amplitude));
                }
                DisturbanceTerm::GyroForcing { amplitude, omega } => {
                    d.gyro.push(GyroForcing::new(lit(amplitude), lit(omega)).map_err(err)?)
                }
            }
        }
        let whole = |e| ScenarioError::parameter("truth.disturbance", e);
        d.constant = constant
            .map(|c| ConstantDisturbance::new(lit(c)))
            .transpose()
            .map_err(whole)?;
        d.ramp = ramp.map(|r| Ramp::new(lit(r))).transpose().map_err(whole)?;
        d.state_product = state_product
            .map(|a| SineOfStateProduct::new(lit(a)))
            .transpose()
            .map_err(whole)?;
        if spec.is_empty() {
            // d ≡ 0 as the constant 0: `value` sums from −0, and −0 + 0 is
            // the +0 of `T::zero()`.
            d.constant = Some(ConstantDisturbance::new(zero).map_err(whole)?);
        }
        Ok(d)
    }
}

impl<T: Scalar> ToScalar for SpecDisturbance<T> {
    type With<U: Scalar> = SpecDisturbance<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SpecDisturbance<U>, ParameterError> {
        Ok(SpecDisturbance {
            constant: self.constant.map(|c| c.to_scalar()).transpose()?,
            ramp: self.ramp.map(|r| r.to_scalar()).transpose()?,
            first_sinusoid: self.first_sinusoid.to_scalar()?,
            has_sinusoid: self.has_sinusoid,
            sinusoids: self.sinusoids.iter().map(|s| s.to_scalar()).collect::<Result<_, _>>()?,
            state_product: self.state_product.map(|s| s.to_scalar()).transpose()?,
            gyro: self.gyro.iter().map(|g| g.to_scalar()).collect::<Result<_, _>>()?,
        })
    }
}

impl<T: Scalar> SpecDisturbance<T> {
    /// The sum of the terms of t alone present (constants, ramps,
    /// sinusoids, in file order within a kind): the first part of `value`,
    /// and all of it when the spec has no term of x. Summed from −0, the
    /// exact identity of + (−0 + v is v for every v, +0 included, in each
    /// part of a dual number too), with no `Option` around it.
    #[inline(always)]
    fn time_sum(&self, t: T) -> T {
        let mut sum = -T::zero();
        let x = SVector::<T, 1>::zeros();
        if let Some(c) = &self.constant {
            sum += Disturbance::<T, 1>::value(c, t, &x);
        }
        if let Some(r) = &self.ramp {
            sum += Disturbance::<T, 1>::value(r, t, &x);
        }
        if self.has_sinusoid {
            sum += Disturbance::<T, 1>::value(&self.first_sinusoid, t, &x);
        }
        for s in &self.sinusoids {
            sum += Disturbance::<T, 1>::value(s, t, &x);
        }
        sum
    }

    /// Whether d depends on t alone (no A sin(x1 x2), no gyro forcing).
    #[inline(always)]
    fn is_time_only(&self) -> bool {
        self.state_product.is_none() && self.gyro.is_empty()
    }
}

impl<T: Scalar, const N: usize> Disturbance<T, N> for SpecDisturbance<T> {
    /// The sum of the terms of t alone when there is no term of x.
    #[inline]
    fn time_only(&self, t: T) -> Option<T> {
        if self.is_time_only() {
            Some(self.time_sum(t))
        } else {
            None
        }
    }

    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        // The terms of t alone, then those of x, in the order above.
        let mut sum = self.time_sum(t);
        if let Some(s) = &self.state_product {
            sum += Disturbance::<T, N>::value(s, t, x);
        }
        if !self.gyro.is_empty() {
            for g in &self.gyro {
                sum += Disturbance::<T, N>::value(g, t, x);
            }
        }
        sum
    }
}

/// Δf of the spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecModelError<T> {
    /// Δf ≡ 0.
    None,
    /// The pendulum's Δf.
    Pendulum(PendulumModelError<T>),
    /// The gyro's β sin x1.
    Gyro(GyroModelError<T>),
}

impl<T: Scalar> SpecModelError<T> {
    /// Builds Δf, naming `truth.model_error.…` on a bad value.
    pub fn new(spec: &ModelErrorSpec) -> Result<Self, ScenarioError> {
        let err = |e| ScenarioError::parameter("truth.model_error", e);
        Ok(match *spec {
            ModelErrorSpec::None => SpecModelError::None,
            ModelErrorSpec::Pendulum { a, b } => {
                SpecModelError::Pendulum(PendulumModelError::new(lit(a), lit(b)).map_err(err)?)
            }
            ModelErrorSpec::Gyro { beta } => SpecModelError::Gyro(GyroModelError::new(lit(beta)).map_err(err)?),
        })
    }
}

impl<T: Scalar> ToScalar for SpecModelError<T> {
    type With<U: Scalar> = SpecModelError<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SpecModelError<U>, ParameterError> {
        Ok(match self {
            SpecModelError::None => SpecModelError::None,
            SpecModelError::Pendulum(e) => SpecModelError::Pendulum(e.to_scalar()?),
            SpecModelError::Gyro(e) => SpecModelError::Gyro(e.to_scalar()?),
        })
    }
}

impl<T: Scalar> ModelError<T, N> for SpecModelError<T> {
    #[inline]
    fn value(&self, x: &SVector<T, N>) -> SVector<T, N> {
        match self {
            SpecModelError::None => SVector::zeros(),
            SpecModelError::Pendulum(e) => e.value(x),
            SpecModelError::Gyro(e) => e.value(x),
        }
    }
    #[inline]
    fn is_zero(&self) -> bool {
        matches!(self, SpecModelError::None)
    }
}

/// Δu of the spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecInputUncertainty<T> {
    /// Δu ≡ 0.
    None,
    /// a cos(t) x1² + b sin(t) x2².
    Quadratic(QuadraticInputUncertainty<T>),
}

impl<T: Scalar> SpecInputUncertainty<T> {
    /// Builds Δu, naming `truth.input_uncertainty.…` on a bad value.
    pub fn new(spec: &InputUncertaintySpec) -> Result<Self, ScenarioError> {
        Ok(match *spec {
            InputUncertaintySpec::None => SpecInputUncertainty::None,
            InputUncertaintySpec::Quadratic { a, b } => SpecInputUncertainty::Quadratic(
                QuadraticInputUncertainty::new(lit(a), lit(b))
                    .map_err(|e| ScenarioError::parameter("truth.input_uncertainty", e))?,
            ),
        })
    }
}

impl<T: Scalar> ToScalar for SpecInputUncertainty<T> {
    type With<U: Scalar> = SpecInputUncertainty<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SpecInputUncertainty<U>, ParameterError> {
        Ok(match self {
            SpecInputUncertainty::None => SpecInputUncertainty::None,
            SpecInputUncertainty::Quadratic(u) => SpecInputUncertainty::Quadratic(u.to_scalar()?),
        })
    }
}

impl<T: Scalar, const N: usize> InputUncertainty<T, N> for SpecInputUncertainty<T> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        match self {
            SpecInputUncertainty::None => T::zero(),
            SpecInputUncertainty::Quadratic(u) => u.value(t, x),
        }
    }
    #[inline]
    fn is_zero(&self) -> bool {
        matches!(self, SpecInputUncertainty::None)
    }
}

/// The reference of the spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecReference<T: Scalar, const N: usize = 2> {
    /// Constant x_d.
    Constant(ConstantReference<T, N>),
    /// Sinusoidal x1d.
    Sinusoid(SinusoidalReference<T>),
}

impl<T: Scalar, const N: usize> SpecReference<T, N> {
    /// Builds the reference, naming `reference.…` on a bad value.
    pub fn new(spec: &ReferenceSpec) -> Result<Self, ScenarioError> {
        let err = |e| ScenarioError::parameter("reference", e);
        Ok(match spec {
            ReferenceSpec::Constant { state } => {
                SpecReference::Constant(ConstantReference::new(vector("reference.state", state)?).map_err(err)?)
            }
            ReferenceSpec::Sinusoid {
                amplitude,
                omega,
                phase,
                offset,
            } => SpecReference::Sinusoid(
                SinusoidalReference::new(lit(*amplitude), lit(*omega), lit(*phase), lit(*offset)).map_err(err)?,
            ),
        })
    }
}

impl<T: Scalar, const N: usize> ToScalar for SpecReference<T, N> {
    type With<U: Scalar> = SpecReference<U, N>;
    fn to_scalar<U: Scalar>(&self) -> Result<SpecReference<U, N>, ParameterError> {
        Ok(match self {
            SpecReference::Constant(r) => SpecReference::Constant(r.to_scalar()?),
            SpecReference::Sinusoid(r) => SpecReference::Sinusoid(r.to_scalar()?),
        })
    }
}

impl<T: Scalar, const N: usize> Reference<T, N> for SpecReference<T, N> {
    #[inline]
    fn at(&self, t: T) -> ReferencePoint<T, N> {
        match self {
            SpecReference::Constant(r) => r.at(t),
            SpecReference::Sinusoid(r) => r.at(t),
        }
    }
}
