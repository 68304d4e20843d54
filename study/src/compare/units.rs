//! The units of what the comparison figures plot: x1 (and the tracking
//! error e = x1 − x1d), the disturbance d (and d̃) and the input u.

use dobc_scenarios::PlantSpec;

/// The units of x1, d and u, as the axis labels of the comparison figures
/// write them (figure markup: `_` subscript, `^` superscript); an empty
/// unit leaves its label without one.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Units {
    /// Of x1 and of e = x1 − x1d.
    pub x1: String,
    /// Of d and d̃ (d enters ẋn, so it is in units of x1 per sⁿ).
    pub d: String,
    /// Of the input u.
    pub u: String,
}

impl Units {
    /// x1 in `x1`, d in `d`, u in `u`.
    pub fn new(x1: impl Into<String>, d: impl Into<String>, u: impl Into<String>) -> Self {
        Self {
            x1: x1.into(),
            d: d.into(),
            u: u.into(),
        }
    }

    /// A built-in plant's (method §6): the pendulum's x1 is rad, its d
    /// rad/s² and its u a force (N); the gyro's x1 rad, its d and its u
    /// rad/s² (eq. 41 is written per unit inertia); the arm's x1 is q (rad),
    /// its d rad/s³ (it enters ẋ3 = q⃛) and its u the motor voltage (V).
    pub fn of(plant: &PlantSpec) -> Self {
        match plant {
            PlantSpec::Pendulum { .. } => Self::new("rad", "rad/s²", "N"),
            PlantSpec::Gyro { .. } => Self::new("rad", "rad/s²", "rad/s²"),
            PlantSpec::Arm { .. } => Self::new("rad", "rad/s³", "V"),
        }
    }

    /// `quantity (unit)`, or `quantity` without a unit.
    pub(crate) fn label(quantity: &str, unit: &str) -> String {
        if unit.is_empty() {
            quantity.to_string()
        } else {
            format!("{quantity} ({unit})")
        }
    }
}
