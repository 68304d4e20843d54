//! The claim contract for the multi-input loop: a Lyapunov function V over
//! the loop state and a bound on V̇, reading [`MultiInputOutput`] signals
//! ([method §4.1](dobc_core::method#41-multi-input-systems)).

use crate::checker::claim::{Bound, ClaimError};
use dobc_core::nalgebra::SVector;
use dobc_core::{MultiInputOutput, Scalar};

/// A vector signal and its rate of change along the closed-loop flow at one
/// point, both from one dual-number evaluation (the vector [`crate::checker::claim::Jet`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VectorJet<const K: usize> {
    /// The value.
    pub value: SVector<f64, K>,
    /// Its total time derivative along the flow.
    pub rate: SVector<f64, K>,
}

/// The multi-input loop's signals at one point, with their rates along the
/// flow: what a [`MultiInputLyapunovFunction::bound`] may read (the
/// counterpart of [`crate::checker::claim::PointSignals`]).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiInputPointSignals<const N: usize, const M: usize, const P: usize> {
    /// Time.
    pub t: f64,
    /// Plant state x.
    pub x: SVector<f64, N>,
    /// The true ẋ there.
    pub x_dot: SVector<f64, N>,
    /// The reference x_d(t).
    pub x_ref: SVector<f64, N>,
    /// The applied u ∈ Rᴹ.
    pub u: SVector<f64, M>,
    /// The true disturbance d ∈ Rᴾ and ḋ.
    pub d: VectorJet<P>,
    /// The estimate d̂ and its rate; `None` without an observer.
    pub d_hat: Option<VectorJet<P>>,
    /// σ ∈ Rᴹ and σ̇; `None` without a sliding-mode controller.
    pub sigma: Option<VectorJet<M>>,
    /// The whole closed-loop state, flat, in the order of
    /// [`dobc_core::OdeState::for_each_component`] (plant, observer,
    /// controller).
    pub state: Vec<f64>,
}

impl<const N: usize, const M: usize, const P: usize> MultiInputPointSignals<N, M, P> {
    /// The observer error d̃ = d − d̂ (d̂ = 0 without an observer) and its rate.
    pub fn d_tilde(&self) -> VectorJet<P> {
        match self.d_hat {
            Some(d_hat) => VectorJet {
                value: self.d.value - d_hat.value,
                rate: self.d.rate - d_hat.rate,
            },
            None => self.d,
        }
    }
}

/// A Lyapunov function V over the multi-input loop's state `S` with the
/// bound its theorem states for V̇ (the counterpart of
/// [`crate::checker::claim::LyapunovFunction`], read the same way): V = Σ Vₖ pushed in the
/// generic scalar so that V̇ₖ comes exactly from a dual-number evaluation,
/// and the bound read from the point's signals in `f64`.
pub trait MultiInputLyapunovFunction<T: Scalar, S, const N: usize, const M: usize, const P: usize> {
    /// A one-line statement of the claim (for reports).
    fn describe(&self) -> String;

    /// Pushes the terms Vₖ of V at `(t, state)`, given the loop's signals
    /// evaluated there.
    fn terms(
        &self,
        t: T,
        state: &S,
        signals: &MultiInputOutput<T, N, M, P>,
        out: &mut dyn FnMut(T),
    ) -> Result<(), ClaimError>;

    /// The claimed bound on V̇ at a point.
    fn bound(&self, at: &MultiInputPointSignals<N, M, P>) -> Bound;
}
