//! The terms of t alone (`System::time_terms`) as RK4 shares them: every
//! stage gets the terms of its own time, and a step evaluates them at two
//! of its three stage times (t + h/2 and t + h), the first stage taking the
//! step before's last (docs/performance.md, "the terms of t alone").
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use std::cell::{Cell, RefCell};

use dobc_core::nalgebra::Vector1;
use dobc_core::{Discard, EvalError, Rate, RunSettings, System, simulate};

/// ẏ = cos t · y, whose terms of t alone are t itself: each `rate_at`
/// checks it was handed the terms of its own time, bit for bit, and the
/// calls are counted.
#[derive(Default)]
struct Probe {
    time_terms: Cell<usize>,
    rates: Cell<usize>,
    mismatches: RefCell<Vec<(f64, f64)>>,
}

impl System<f64> for Probe {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = f64;

    fn rate(&self, t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        self.rate_at(t, &self.time_terms(t), y)
    }

    fn time_terms(&self, t: f64) -> f64 {
        self.time_terms.set(self.time_terms.get() + 1);
        t
    }

    fn rate_at(&self, t: f64, time: &f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        self.rates.set(self.rates.get() + 1);
        if time.to_bits() != t.to_bits() {
            self.mismatches.borrow_mut().push((t, *time));
        }
        Ok(Rate {
            derivative: y * time.cos(),
            output: (),
        })
    }
}

/// A system without terms of t alone: the provided `rate_at` calls `rate`.
struct Plain;

impl System<f64> for Plain {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: y * t.cos(),
            output: (),
        })
    }
}

#[test]
fn rk4_evaluates_the_terms_of_t_alone_twice_a_step_each_at_its_own_time() {
    let probe = Probe::default();
    // 1000 steps from t0 = 0: t_{n+1} − t_n is exact (Sterbenz), so every
    // step's last stage time t + h is t_{n+1}, and its terms carry over.
    let settings = RunSettings::rk4(1.0, 1e-3).unwrap();
    let end = simulate(&probe, Vector1::new(1.0), &settings, &mut Discard).unwrap();
    assert_eq!(end.steps, 1000);
    // Four stages a step and the final row's evaluation.
    assert_eq!(probe.rates.get(), 4 * 1000 + 1);
    // t0, then t + h/2 and t + h for each step, then the final row's own.
    assert_eq!(probe.time_terms.get(), 1 + 2 * 1000 + 1);
    assert_eq!(probe.mismatches.borrow().as_slice(), &[]);
    // The same numbers as a system that shares nothing.
    let plain = simulate(&Plain, Vector1::new(1.0), &settings, &mut Discard).unwrap();
    assert_eq!(end.state[0].to_bits(), plain.state[0].to_bits());
}

#[test]
fn a_step_whose_end_time_is_not_the_next_step_time_takes_new_terms() {
    let probe = Probe::default();
    // Times found by a search for a grid where t_n + (t_{n+1} − t_n) is
    // not t_{n+1} (the difference rounds): it happens at n = 1 here, so
    // the next step's first stage must not take the step's last terms.
    let settings = RunSettings {
        t0: -0.000_642_753_337_363_925_5,
        t_end: 0.179_996_419_589_543_3,
        integrator: dobc_core::Integrator::Rk4 {
            h: 0.007_853_876_298_390_945,
        },
        record_every: 1,
    };
    settings.validate().unwrap();
    let end = simulate(&probe, Vector1::new(1.0), &settings, &mut Discard).unwrap();
    assert_eq!(end.steps, 24);
    assert_eq!(probe.mismatches.borrow().as_slice(), &[]);
    // One step needed its first stage's terms anew: 2 + 2 · 24 + 1.
    assert_eq!(probe.time_terms.get(), 1 + 2 * 24 + 1 + 1);
    let plain = simulate(&Plain, Vector1::new(1.0), &settings, &mut Discard).unwrap();
    assert_eq!(end.state[0].to_bits(), plain.state[0].to_bits());
}
