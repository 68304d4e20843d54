//! A closed loop whose rate evaluation is compiled out of line, for the
//! fixed-step RK4 runs of the checks on dual numbers (the trajectory
//! checks, Theorem 2's measured run, the super-twisting verifier's run).

use dobc_core::{EvalError, Rate, Scalar, System};

/// `L` with its [`System::rate`] kept out of line: a check's RK4 steps
/// (four stages each, three steps a step in the trajectory check's
/// step-doubling) call one copy of the loop's evaluation per loop type
/// instead of inlining the whole closed loop into every stage of every
/// check's copy. The arithmetic is the same, so is every result; the
/// `dobc` binary is smaller (docs/performance.md#binary-size, measured),
/// at the cost of one call per stage against the hundreds of instructions
/// of a loop evaluation on dual numbers.
pub struct OutOfLine<'a, L>(pub &'a L);

impl<T: Scalar, L: System<T>> System<T> for OutOfLine<'_, L> {
    type State = L::State;
    type Output = L::Output;
    type TimeTerms = L::TimeTerms;

    #[inline(never)]
    fn rate(&self, t: T, state: &L::State) -> Result<Rate<L::State, L::Output>, EvalError> {
        self.0.rate(t, state)
    }

    #[inline(never)]
    fn time_terms(&self, t: T) -> L::TimeTerms {
        self.0.time_terms(t)
    }

    #[inline(never)]
    fn rate_at(&self, t: T, time: &L::TimeTerms, state: &L::State) -> Result<Rate<L::State, L::Output>, EvalError> {
        self.0.rate_at(t, time, state)
    }
}
