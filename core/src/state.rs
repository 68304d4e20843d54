//! The state of an ODE, as the integrators see it.
//!
//! The closed-loop state of dobc is not one flat vector but a composite value
//! (plant state, observer state, adaptive estimates), each part a fixed-size
//! nalgebra value on the stack. [`OdeState`] is the small vector-space
//! interface the integrators need; composites implement it part by part, so no
//! step allocates.

use crate::Scalar;
use nalgebra::SMatrix;

/// A value an integrator can advance: a finite-dimensional real vector space
/// with a scaled-error measure for step-size control.
pub trait OdeState<T: Scalar>: Clone {
    /// `self += a * other`.
    fn add_scaled(&mut self, a: T, other: &Self);

    /// A value of the same shape with every component zero.
    fn zeroed(&self) -> Self;

    /// The largest scaled error over the components:
    /// `max_i |err_i| / (atol + rtol * max(|y0_i|, |y1_i|))`.
    ///
    /// Dormand–Prince error control accepts a step when this is ≤ 1.
    fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T;

    /// True when every component is finite.
    fn is_finite(&self) -> bool;

    /// Number of scalar components.
    fn dim(&self) -> usize;

    /// Visits the components in a fixed order (plant state first in the
    /// closed loop), for flat views such as Lyapunov gradients or records.
    fn for_each_component(&self, f: &mut dyn FnMut(T));

    /// Mutable access to the component `index` (in the order of
    /// [`OdeState::for_each_component`]), for tools that perturb one
    /// component at a time (gradients, tangent vectors in dobc-validation).
    /// `None` when `index` is out of range, or when the type does not
    /// provide it (the default).
    fn component_mut(&mut self, _index: usize) -> Option<&mut T> {
        None
    }
}

/// A copy of `y` advanced by `a * k` (a helper for integrator stages).
#[inline]
pub fn offset<T: Scalar, S: OdeState<T>>(y: &S, a: T, k: &S) -> S {
    let mut out = y.clone();
    out.add_scaled(a, k);
    out
}

impl<T: Scalar, const R: usize, const C: usize> OdeState<T> for SMatrix<T, R, C> {
    #[inline]
    fn add_scaled(&mut self, a: T, other: &Self) {
        for (s, o) in self.iter_mut().zip(other.iter()) {
            *s += a * *o;
        }
    }

    #[inline]
    fn zeroed(&self) -> Self {
        Self::zeros()
    }

    fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T {
        let mut worst = T::zero();
        for i in 0..R * C {
            let scale = atol + rtol * y0[i].abs().max(y1[i].abs());
            let r = err[i].abs() / scale;
            if r > worst {
                worst = r;
            }
        }
        worst
    }

    #[inline]
    fn is_finite(&self) -> bool {
        // A NaN or an infinity makes the sum non-finite: one test per step
        // on the hot path, the components one by one only when the sum
        // overflowed or something is not finite.
        let sum = self.iter().fold(T::zero(), |acc, v| acc + *v);
        sum.is_finite() || self.iter().all(|v| v.is_finite())
    }

    #[inline]
    fn dim(&self) -> usize {
        R * C
    }

    fn for_each_component(&self, f: &mut dyn FnMut(T)) {
        for v in self.iter() {
            f(*v);
        }
    }

    #[inline]
    fn component_mut(&mut self, index: usize) -> Option<&mut T> {
        self.as_mut_slice().get_mut(index)
    }
}

/// The empty state of a stateless component.
impl<T: Scalar> OdeState<T> for () {
    #[inline]
    fn add_scaled(&mut self, _a: T, _other: &Self) {}
    #[inline]
    fn zeroed(&self) -> Self {}
    #[inline]
    fn error_ratio(_: &Self, _: &Self, _: &Self, _: T, _: T) -> T {
        T::zero()
    }
    #[inline]
    fn is_finite(&self) -> bool {
        true
    }
    #[inline]
    fn dim(&self) -> usize {
        0
    }
    fn for_each_component(&self, _f: &mut dyn FnMut(T)) {}
}

macro_rules! tuple_state {
    ($($name:ident $idx:tt),+) => {
        /// A tuple of states is a state (the parts in order).
        impl<T: Scalar, $($name: OdeState<T>),+> OdeState<T> for ($($name,)+) {
            #[inline]
            fn add_scaled(&mut self, a: T, other: &Self) {
                $(self.$idx.add_scaled(a, &other.$idx);)+
            }
            #[inline]
            fn zeroed(&self) -> Self {
                ($(self.$idx.zeroed(),)+)
            }
            fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T {
                let mut worst = T::zero();
                $(
                    let r = $name::error_ratio(&err.$idx, &y0.$idx, &y1.$idx, atol, rtol);
                    if r > worst { worst = r; }
                )+
                worst
            }
            #[inline]
            fn is_finite(&self) -> bool {
                $(self.$idx.is_finite())&&+
            }
            #[inline]
            fn dim(&self) -> usize {
                0 $(+ self.$idx.dim())+
            }
            fn for_each_component(&self, f: &mut dyn FnMut(T)) {
                $(self.$idx.for_each_component(f);)+
            }
            fn component_mut(&mut self, index: usize) -> Option<&mut T> {
                let mut i = index;
                $(
                    let d = self.$idx.dim();
                    if i < d {
                        return self.$idx.component_mut(i);
                    }
                    i -= d;
                )+
                let _ = i;
                None
            }
        }
    };
}

tuple_state!(A 0);
tuple_state!(A 0, B 1);
tuple_state!(A 0, B 1, C 2);
tuple_state!(A 0, B 1, C 2, D 3);

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector2, Vector3};

    #[test]
    fn tuple_add_scaled_and_dim() {
        let mut s = (Vector2::new(1.0, 2.0), Vector3::new(0.0, 0.0, 1.0));
        let k = (Vector2::new(1.0, 1.0), Vector3::new(2.0, 0.0, 0.0));
        s.add_scaled(0.5, &k);
        assert_eq!(s.0, Vector2::new(1.5, 2.5));
        assert_eq!(s.1, Vector3::new(1.0, 0.0, 1.0));
        assert_eq!(s.dim(), 5);
        let mut flat = Vec::new();
        s.for_each_component(&mut |v| flat.push(v));
        assert_eq!(flat, vec![1.5, 2.5, 1.0, 0.0, 1.0]);
        *s.component_mut(3).unwrap() = 7.0;
        assert_eq!(s.1, Vector3::new(1.0, 7.0, 1.0));
        assert!(s.component_mut(5).is_none());
    }

    #[test]
    fn error_ratio_takes_worst_component() {
        let err = (Vector2::new(1e-6, 0.0), Vector2::new(0.0, 4e-6));
        let y = (Vector2::new(0.0, 0.0), Vector2::new(0.0, 1.0));
        // atol 1e-6, rtol 1e-3: second part scale = 1e-6 + 1e-3 = 1.001e-3.
        let r = <(Vector2<f64>, Vector2<f64>)>::error_ratio(&err, &y, &y, 1e-6, 1e-3);
        assert!((r - 1.0).abs() < 1e-12, "{r}");
    }

    #[test]
    fn non_finite_detected_in_any_part() {
        let s = (Vector2::new(1.0, 2.0), Vector2::new(f64::NAN, 0.0));
        assert!(!s.is_finite());
    }
}
