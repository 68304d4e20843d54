//! The PID baseline on e = x1 − x_d1, with an actuator limit and
//! back-calculation anti-windup (Åström & Hägglund), its integral term in
//! the controller state.

use dobc_core::nalgebra::{SVector, Vector1};
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, ParameterError, ReferencePoint, Scalar, ToScalar,
    VectorFields, cast, require_non_negative, require_positive, to_f64, vec_to_f64,
};

/// What the integrator does while the actuator saturates
/// ([method §10.7](dobc_core::method#107-the-pid-baseline)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AntiWindup<T> {
    /// Nothing: the integral term keeps integrating the error (windup).
    None,
    /// Back-calculation with tracking time constant T_t > 0:
    /// İ = K_i ε + (u − v)/T_t.
    BackCalculation {
        /// T_t.
        tracking_time: T,
    },
}

/// A PID controller ([method §10.7](dobc_core::method#107-the-pid-baseline)),
/// with ε = x_d1 − x1 = −e:
///
/// ```text
/// v = K_p ε + I + K_d ε̇,   u = sat(v, ±u_max),   İ = K_i ε + (u − v)/T_t,   I(t0) = 0
/// ```
///
/// $$v = K_p\varepsilon + I + K_d\dot\varepsilon, \qquad u = \operatorname{sat}_{u_{\max}}(v), \qquad \dot I = K_i\varepsilon + \frac{u - v}{T_t}$$
///
/// (Åström & Hägglund, *Advanced PID Control*, ISA 2006, §3.5), with
/// ε̇ = ẋ_d1 − x2 read from the state (N ≥ 2; for N = 1 the derivative
/// term is not available and K_d must be 0, else an evaluation is an
/// error of component `pid`). Without a limit u = v and the anti-windup
/// term vanishes; without anti-windup (or T_t → ∞) it is absent. The state
/// is I, in the units of u; the record gets the column `pid_i`. No
/// sliding variable (σ is `None`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidController<T> {
    kp: T,
    ki: T,
    kd: T,
    limit: Option<T>,
    anti_windup: AntiWindup<T>,
}

impl<T: Scalar> PidController<T> {
    /// K_p, K_i, K_d (finite, ≥ 0; errors name `kp`, `ki`, `kd`), no
    /// limit.
    pub fn new(kp: T, ki: T, kd: T) -> Result<Self, ParameterError> {
        require_non_negative("kp", to_f64(kp))?;
        require_non_negative("ki", to_f64(ki))?;
        require_non_negative("kd", to_f64(kd))?;
        Ok(Self {
            kp,
            ki,
            kd,
            limit: None,
            anti_windup: AntiWindup::None,
        })
    }

    /// The actuator limit |u| ≤ `u_max` (finite, > 0; `u_max`) with the
    /// integrator's `anti_windup` (a tracking time finite and > 0;
    /// `tracking_time`).
    pub fn with_limit(mut self, u_max: T, anti_windup: AntiWindup<T>) -> Result<Self, ParameterError> {
        require_positive("u_max", to_f64(u_max))?;
        if let AntiWindup::BackCalculation { tracking_time } = anti_windup {
            require_positive("tracking_time", to_f64(tracking_time))?;
        }
        self.limit = Some(u_max);
        self.anti_windup = anti_windup;
        Ok(self)
    }

    /// (K_p, K_i, K_d).
    pub fn gains(&self) -> (T, T, T) {
        (self.kp, self.ki, self.kd)
    }

    /// u_max, when limited.
    pub fn limit(&self) -> Option<T> {
        self.limit
    }

    /// The anti-windup.
    pub fn anti_windup(&self) -> AntiWindup<T> {
        self.anti_windup
    }
}

impl<T: Scalar, const N: usize> Controller<T, N> for PidController<T> {
    type State = Vector1<T>;

    fn initial_state(&self, _t0: T, _x0: &SVector<T, N>, _reference: &ReferencePoint<T, N>) -> Vector1<T> {
        Vector1::zeros()
    }

    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &Vector1<T>,
    ) -> Result<ControlAction<T, Vector1<T>>, EvalError> {
        let eps = input.reference.state[0] - input.x[0];
        let derivative = if N >= 2 {
            self.kd * (input.reference.rate[0] - input.x[1])
        } else if self.kd == T::zero() {
            T::zero()
        } else {
            return Err(EvalError::Component {
                component: "pid".into(),
                message: "kd > 0 needs x2 = dx1/dt, and the state has one component".into(),
                t: to_f64(input.t),
                x: vec_to_f64(input.x),
            });
        };
        let integral = state[0];
        let v = self.kp * eps + integral + derivative;
        let u = match self.limit {
            Some(max) => v.clamp(-max, max),
            None => v,
        };
        let mut rate = self.ki * eps;
        if let AntiWindup::BackCalculation { tracking_time } = self.anti_windup {
            rate += (u - v) / tracking_time;
        }
        Ok(ControlAction {
            u,
            sigma: None,
            state_rate: Vector1::new(rate),
        })
    }

    fn diagnostic_names(&self) -> alloc::vec::Vec<alloc::string::String> {
        alloc::vec!["pid_i".into()]
    }

    fn diagnostics(&self, state: &Vector1<T>, out: &mut dyn FnMut(T)) {
        out(state[0]);
    }
}

impl<T: Scalar> ToScalar for PidController<T> {
    type With<U: Scalar> = PidController<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<PidController<U>, ParameterError> {
        let pid = PidController::new(cast(self.kp), cast(self.ki), cast(self.kd))?;
        match self.limit {
            None => Ok(pid),
            Some(max) => {
                let anti_windup = match self.anti_windup {
                    AntiWindup::None => AntiWindup::None,
                    AntiWindup::BackCalculation { tracking_time } => AntiWindup::BackCalculation {
                        tracking_time: cast(tracking_time),
                    },
                };
                pid.with_limit(cast(max), anti_windup)
            }
        }
    }
}
