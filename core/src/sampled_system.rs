//! A sampled-data system as the sampled-data driver sees it: a continuous
//! part integrated between samples, a discrete part advanced at them, and
//! what is held in between (method §11).

use crate::{EvalError, OdeState, Rate, Scalar, System};

/// What a system does at one sample: the value held until the next sample
/// (the zero-order hold), the discrete state at the next sample, and the
/// signals of the sample (its row of the record).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample<D, H, O> {
    /// Held over [t_k, t_{k+1}) (for a digital controller, the applied u).
    pub hold: H,
    /// The discrete state at t_{k+1}.
    pub next: D,
    /// The signals at t_k.
    pub output: O,
}

/// The state a sampled-data driver owns: the continuous part (the plant)
/// and the discrete part (what the digital controller keeps).
#[derive(Debug, Clone, PartialEq)]
pub struct SampledState<C, D> {
    /// Integrated between samples.
    pub continuous: C,
    /// Changed only at samples.
    pub discrete: D,
}

/// What [`SampledSystem::sample`] returns for system `S`.
pub type SampleOf<T, S> =
    Sample<<S as SampledSystem<T>>::Discrete, <S as SampledSystem<T>>::Hold, <S as SampledSystem<T>>::Output>;

/// A sampled-data system: at each sample t_k it reads the continuous state
/// and its discrete state and decides what to hold until t_{k+1}; between
/// samples the continuous state follows `rate` with that hold.
///
/// Like [`System`], an immutable description: the driver
/// ([`crate::simulate_sampled`]) owns the state. Implementations: the
/// digital closed loop [`crate::DigitalLoop`]; any other sampled-data
/// scheme (a multirate loop, an event-triggered one) fits the same driver.
pub trait SampledSystem<T: Scalar> {
    /// The state integrated between samples.
    type Continuous: OdeState<T>;
    /// The state changed only at samples.
    type Discrete: Clone;
    /// What is held between samples.
    type Hold: Clone;
    /// The signals of a sample.
    type Output: Clone;

    /// The sample at `t`, whose interval to the next sample is `period`.
    fn sample(
        &self,
        t: T,
        period: T,
        continuous: &Self::Continuous,
        discrete: &Self::Discrete,
    ) -> Result<SampleOf<T, Self>, EvalError>;

    /// The continuous state's rate at `(t, continuous)` with `hold` applied.
    fn rate(&self, t: T, continuous: &Self::Continuous, hold: &Self::Hold) -> Result<Self::Continuous, EvalError>;
}

/// The continuous part of a sampled-data system with one hold applied: an
/// ordinary [`System`], so that the integrators advance it between samples.
#[derive(Debug, Clone, Copy)]
pub struct Held<'a, S, H> {
    /// The sampled-data system.
    pub system: &'a S,
    /// The value held over the sample.
    pub hold: &'a H,
}

impl<T: Scalar, S: SampledSystem<T>> System<T> for Held<'_, S, S::Hold> {
    type State = S::Continuous;
    type Output = ();
    type TimeTerms = ();

    #[inline(always)]
    fn time_terms(&self, _t: T) {}

    #[inline(always)]
    fn rate(&self, t: T, state: &S::Continuous) -> Result<Rate<S::Continuous, ()>, EvalError> {
        Ok(Rate {
            derivative: self.system.rate(t, state, self.hold)?,
            output: (),
        })
    }
}
