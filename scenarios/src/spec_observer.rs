//! One type for every observer a scenario file names (method §10): no
//! observer, the NDO, the extended-state, super-twisting, exosystem and
//! uncertainty-and-disturbance observers, chosen at run time.
//!
//! Every observer is its own type; were each its own closed loop, the
//! runner would compile one per plant × observer × controller. They go
//! through [`SpecObserver`] instead, one match per evaluation, so that
//! adding an observer adds one arm here instead of a closed loop to every
//! build. Each arm calls the typed observer: the numbers are the typed
//! observer's, bit for bit. The state holds the largest observer's
//! components; [`OdeState::add_scaled`], the integrators' inner operation,
//! touches only the ones in use for states of 0 and 1 components (none,
//! NDO, UDE). (An enum of one variant per state size measured 7 % more
//! instructions on `pendulum-spec` than this, with callgrind.)

use dobc_core::nalgebra::SVector;
use dobc_core::{DisturbanceObserver, Estimate, EvalError, OdeState, Scalar, VectorFields};
use dobc_observers::{
    ExosystemObserver, ExtendedStateObserver, LinearGain, Ndo, NoObserver, SuperTwistingObserver,
    UncertaintyDisturbanceEstimator,
};

/// The largest observer state [`SpecObserver`] holds: the largest of
/// [`crate::SUPPORTED_EXOSYSTEM_STATES`].
pub const MAX_SPEC_OBSERVER_STATES: usize = 5;

/// The state of a [`SpecObserver`]: the first `len` components of `v` are
/// the typed observer's state, the rest stay zero.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpecObserverState<T: Scalar> {
    len: usize,
    v: SVector<T, MAX_SPEC_OBSERVER_STATES>,
}

impl<T: Scalar> SpecObserverState<T> {
    /// The typed observer's state of `M` components.
    fn of<const M: usize>(z: &SVector<T, M>) -> Self {
        const { assert!(M <= MAX_SPEC_OBSERVER_STATES) };
        let mut v = SVector::<T, MAX_SPEC_OBSERVER_STATES>::zeros();
        v.fixed_rows_mut::<M>(0).copy_from(z);
        Self { len: M, v }
    }

    /// Its first `M` components, as the typed observer's state.
    fn get<const M: usize>(&self) -> SVector<T, M> {
        const { assert!(M <= MAX_SPEC_OBSERVER_STATES) };
        self.v.fixed_rows::<M>(0).into_owned()
    }

    /// The components in use.
    pub fn as_slice(&self) -> &[T] {
        &self.v.as_slice()[..self.len]
    }
}

/// A typed observer's state, held in a [`SpecObserverState`].
trait Slot<T: Scalar>: Sized {
    /// Into the run-time state.
    fn pack(&self) -> SpecObserverState<T>;
    /// Out of it (the typed observer's own components).
    fn unpack(s: &SpecObserverState<T>) -> Self;
}

impl<T: Scalar> Slot<T> for () {
    #[inline(always)]
    fn pack(&self) -> SpecObserverState<T> {
        SpecObserverState {
            len: 0,
            v: SVector::zeros(),
        }
    }
    #[inline(always)]
    fn unpack(_: &SpecObserverState<T>) -> Self {}
}

impl<T: Scalar, const M: usize> Slot<T> for SVector<T, M> {
    #[inline(always)]
    fn pack(&self) -> SpecObserverState<T> {
        SpecObserverState::of::<M>(self)
    }
    #[inline(always)]
    fn unpack(s: &SpecObserverState<T>) -> Self {
        s.get::<M>()
    }
}

impl<T: Scalar> OdeState<T> for SpecObserverState<T> {
    #[inline(always)]
    fn add_scaled(&mut self, a: T, other: &Self) {
        // The unused components are zero in both: only the used ones
        // change. States of 0 and 1 components skip the others' work.
        match self.len {
            0 => {}
            1 => self.v[0] += a * other.v[0],
            _ => self.v.add_scaled(a, &other.v),
        }
    }

    fn zeroed(&self) -> Self {
        Self {
            len: self.len,
            v: SVector::zeros(),
        }
    }

    fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T {
        // The unused components are zero in all three: a ratio of 0.
        OdeState::error_ratio(&err.v, &y0.v, &y1.v, atol, rtol)
    }

    fn is_finite(&self) -> bool {
        self.v.is_finite()
    }

    fn dim(&self) -> usize {
        self.len
    }

    fn for_each_component(&self, f: &mut dyn FnMut(T)) {
        for &c in self.as_slice() {
            f(c);
        }
    }

    fn component_mut(&mut self, index: usize) -> Option<&mut T> {
        if index < self.len { self.v.get_mut(index) } else { None }
    }
}

/// An observer a scenario file names, dispatched at run time (see the
/// module documentation).
#[derive(Debug, Clone)]
pub enum SpecObserver<T: Scalar, const N: usize = 2> {
    /// No observer (d̂ ≡ 0).
    None(NoObserver),
    /// The NDO of eqs. (9)–(12) with p(x) = lᵀx.
    Ndo(Ndo<LinearGain<T, N>>),
    /// The linear extended state observer.
    Eso(ExtendedStateObserver<T>),
    /// The super-twisting (robust exact differentiator) estimator.
    Sto(SuperTwistingObserver<T>),
    /// The uncertainty and disturbance estimator.
    Ude(UncertaintyDisturbanceEstimator<T>),
    /// An exosystem observer of 2 states.
    Exosystem2(ExosystemObserver<T, 2>),
    /// An exosystem observer of 3 states.
    Exosystem3(ExosystemObserver<T, 3>),
    /// An exosystem observer of 4 states.
    Exosystem4(ExosystemObserver<T, 4>),
    /// An exosystem observer of 5 states.
    Exosystem5(ExosystemObserver<T, 5>),
}

/// Runs `$body` with `$o` bound to the typed observer.
macro_rules! each {
    ($self:expr, $o:ident, $body:expr) => {
        match $self {
            SpecObserver::None($o) => $body,
            SpecObserver::Ndo($o) => $body,
            SpecObserver::Eso($o) => $body,
            SpecObserver::Sto($o) => $body,
            SpecObserver::Ude($o) => $body,
            SpecObserver::Exosystem2($o) => $body,
            SpecObserver::Exosystem3($o) => $body,
            SpecObserver::Exosystem4($o) => $body,
            SpecObserver::Exosystem5($o) => $body,
        }
    };
}

/// The typed state of `_o` out of `s` (the observer fixes the type).
#[inline(always)]
fn typed<T: Scalar, const N: usize, O: DisturbanceObserver<T, N>>(_o: &O, s: &SpecObserverState<T>) -> O::State
where
    O::State: Slot<T>,
{
    Slot::unpack(s)
}

impl<T: Scalar, const N: usize> DisturbanceObserver<T, N> for SpecObserver<T, N> {
    type State = SpecObserverState<T>;

    // No observer's state is `()`, packed like the others by the macro.
    #[allow(clippy::unit_arg)]
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: T) -> Self::State {
        each!(self, o, o.initial_state(x0, d_hat0).pack())
    }

    // Inlined into the loop's evaluation, as the typed observer's is.
    #[inline(always)]
    fn estimate<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
    ) -> Result<Option<Estimate<T>>, EvalError> {
        each!(self, o, o.estimate(t, x, terms, &typed::<T, N, _>(o, state)))
    }

    #[inline(always)]
    fn derivative<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
        u: T,
    ) -> Result<Self::State, EvalError> {
        each!(
            self,
            o,
            o.derivative(t, x, terms, &typed::<T, N, _>(o, state), u)
                .map(|dz| dz.pack())
        )
    }

    fn sampled_update<F: VectorFields<T, N>>(
        &self,
        t: T,
        period: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
        u: T,
    ) -> Result<Self::State, EvalError> {
        each!(
            self,
            o,
            o.sampled_update(t, period, x, terms, &typed::<T, N, _>(o, state), u)
                .map(|z| z.pack())
        )
    }

    fn diagnostic_names(&self) -> Vec<String> {
        each!(self, o, DisturbanceObserver::<T, N>::diagnostic_names(o))
    }

    fn diagnostics(&self, state: &Self::State, out: &mut dyn FnMut(T)) {
        each!(
            self,
            o,
            DisturbanceObserver::<T, N>::diagnostics(o, &typed::<T, N, _>(o, state), out)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_holds_every_compiled_exosystem() {
        let largest = crate::SUPPORTED_EXOSYSTEM_STATES.iter().max().copied();
        assert_eq!(largest, Some(MAX_SPEC_OBSERVER_STATES));
    }

    #[test]
    fn the_state_keeps_its_length_and_zero_tail() {
        let z = SVector::<f64, 3>::new(1.0, -2.0, 3.0);
        let mut s = SpecObserverState::of::<3>(&z);
        assert_eq!(s.dim(), 3);
        assert_eq!(s.as_slice(), &[1.0, -2.0, 3.0]);
        let k = s;
        s.add_scaled(0.5, &k);
        assert_eq!(s.get::<3>(), z * 1.5);
        assert_eq!(s.v[3], 0.0);
        assert!(s.component_mut(3).is_none());
        *s.component_mut(2).unwrap() = 7.0;
        let mut seen = Vec::new();
        s.for_each_component(&mut |c| seen.push(c));
        assert_eq!(seen, vec![1.5, -3.0, 7.0]);
        assert_eq!(s.zeroed().dim(), 3);
    }
}
