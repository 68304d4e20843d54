//! The same controller in `f32` and in `f64`: every dobc component is
//! generic over `T: Scalar`, so one generic function builds the paper's
//! Example 1 loop (NDO + eq. 14 with sat(σ/φ)) in either precision.
//!
//! Run: `cargo run -p dobc-examples --example f32_controller`.

use dobc_controllers::{SmcController, SmcGains};
use dobc_core::nalgebra::Vector2;
use dobc_core::{
    ClosedLoop, ConstantReference, LinearSurface, LoopOutput, Recorder, RunSettings, Saturation, Scalar, Truth, lit,
    simulate, to_f64,
};
use dobc_observers::{LinearGain, Ndo};
use dobc_plants::{InvertedPendulum, SineOfStateProduct};

/// Keeps max |u| and the trajectory of x1 at every step, as f64.
struct Watch {
    max_abs_u: f64,
    x1: Vec<f64>,
}

impl<T: Scalar, S> Recorder<T, S, LoopOutput<T, 2>> for Watch
where
    S: AsX<T>,
{
    fn record(&mut self, _t: T, _s: &S, _o: &LoopOutput<T, 2>) -> std::io::Result<()> {
        Ok(())
    }
    fn observe(&mut self, _t: T, s: &S, o: &LoopOutput<T, 2>) {
        self.max_abs_u = self.max_abs_u.max(to_f64(o.u).abs());
        self.x1.push(to_f64(s.x1()));
    }
}

/// The plant angle of a closed-loop state.
trait AsX<T> {
    fn x1(&self) -> T;
}

impl<T: Scalar, OS, CS> AsX<T> for dobc_core::LoopState<T, 2, OS, CS> {
    fn x1(&self) -> T {
        self.x[0]
    }
}

/// Example 1 with the smooth controller, in scalar type `T`, for `t_end` s.
fn run<T: Scalar>(t_end: f64) -> Result<Watch, Box<dyn std::error::Error>> {
    let truth = Truth::new(InvertedPendulum::<T>::paper(), SineOfStateProduct::new(lit(0.2))?);
    let observer = Ndo::new(LinearGain::new(Vector2::new(T::zero(), T::one()))?);
    let controller = SmcController::new(
        LinearSurface::new(Vector2::new(T::one(), T::one()))?,
        Saturation::new(lit(0.05))?,
        SmcGains::new(T::one())?,
    );
    let lp = ClosedLoop::new(truth, observer, controller, ConstantReference::origin());
    let s0 = lp.initial_state(Vector2::new(lit(0.2), lit(0.1)), lit(-1.0));
    let mut watch = Watch {
        max_abs_u: 0.0,
        x1: Vec::new(),
    };
    simulate(&lp, s0, &RunSettings::rk4(lit(t_end), lit(1e-3))?, &mut watch)?;
    Ok(watch)
}

/// The largest |x1_f32 − x1_f64| over the run, and the two max |u|.
fn compare(t_end: f64) -> Result<(f64, f64, f64), Box<dyn std::error::Error>> {
    let a = run::<f32>(t_end)?;
    let b = run::<f64>(t_end)?;
    let worst = a.x1.iter().zip(&b.x1).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
    Ok((worst, a.max_abs_u, b.max_abs_u))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (worst, u32_, u64_) = compare(10.0)?;
    println!("max |x1_f32 - x1_f64| over 10 s = {worst:.3e} rad; max |u|: f32 {u32_:.6}, f64 {u64_:.6} N");
    Ok(())
}

#[test]
fn f32_follows_f64_to_single_precision() {
    let (worst, u32_, u64_) = compare(5.0).unwrap();
    // 5000 steps: rounding grows like sqrt(steps) f32 ulps of |x| ≈ 0.2.
    assert!(worst < 1e-4 && worst > 0.0, "{worst:e}");
    assert!((u32_ - u64_).abs() < 1e-4, "{u32_} vs {u64_}");
}
