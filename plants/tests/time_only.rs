//! `Disturbance::time_only`: the disturbances of t alone say so, and their
//! d(t) is `value(t, x)` bit for bit at every x (the closed loop shares it
//! between the integrator's stages at one time); those of x say `None`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::Disturbance;
use dobc_core::nalgebra::Vector2;
use dobc_plants::{
    ConstantDisturbance, FnDisturbance, GyroForcing, Ramp, SineOfStateProduct, Sinusoid, Sum, ZeroDisturbance,
};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// A uniform draw in [−10, 10).
fn draw(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
}

/// `time_only(t)` is `Some(value(t, x))`, bit for bit, at 1000 random (t, x).
fn agrees<D: Disturbance<f64, 2>>(name: &str, d: &D) {
    let mut rng = ChaCha8Rng::seed_from_u64(18);
    for _ in 0..1000 {
        let t = draw(&mut rng);
        let x = Vector2::new(draw(&mut rng), draw(&mut rng));
        let shared = d
            .time_only(t)
            .unwrap_or_else(|| panic!("{name}: d of t alone says None"));
        assert_eq!(
            shared.to_bits(),
            d.value(t, &x).to_bits(),
            "{name} at t = {t}, x = {x:?}"
        );
    }
}

#[test]
fn disturbances_of_t_alone_share_their_value() {
    agrees("zero", &ZeroDisturbance);
    agrees("constant", &ConstantDisturbance::new(0.5).unwrap());
    agrees("sinusoid", &Sinusoid::new(0.3, 2.0, 0.1).unwrap());
    agrees("ramp", &Ramp::new(-0.7).unwrap());
    agrees(
        "constant + sinusoid",
        &Sum(
            ConstantDisturbance::new(0.5).unwrap(),
            Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
        ),
    );
    agrees(
        "(ramp + sinusoid) + constant",
        &Sum(
            Sum(Ramp::new(0.2).unwrap(), Sinusoid::new(1.0, 3.0, 0.5).unwrap()),
            ConstantDisturbance::new(-1.0).unwrap(),
        ),
    );
}

#[test]
fn disturbances_of_x_say_none() {
    let t = 0.25;
    let product = SineOfStateProduct::new(0.2).unwrap();
    assert_eq!(Disturbance::<f64, 2>::time_only(&product, t), None);
    assert_eq!(Disturbance::<f64, 2>::time_only(&GyroForcing::<f64>::paper(), t), None);
    let closure = FnDisturbance(|t: f64, x: &Vector2<f64>| t + x[0]);
    assert_eq!(closure.time_only(t), None);
    // A sum is of t alone only when both parts are.
    let mixed = Sum(ConstantDisturbance::new(0.5).unwrap(), product);
    assert_eq!(Disturbance::<f64, 2>::time_only(&mixed, t), None);
    let mixed = Sum(product, ConstantDisturbance::new(0.5).unwrap());
    assert_eq!(Disturbance::<f64, 2>::time_only(&mixed, t), None);
}
