//! A scenario as plain data: plant, truth, observer, controller, reference,
//! initial state, integrator and horizon.
//!
//! Every built-in scenario ([method §7](dobc_core::method#7-canonical-scenarios)) is one of these values; the runner
//! ([`crate::run`]) turns it into a typed, monomorphised closed loop.

use serde::{Deserialize, Serialize};

/// A complete scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// Name (the record is written to `NAME.csv`).
    pub name: String,
    /// One line on what it shows.
    #[serde(default)]
    pub description: String,
    /// The nominal plant.
    pub plant: PlantSpec,
    /// What the truth adds to the nominal plant.
    #[serde(default)]
    pub truth: TruthSpec,
    /// The disturbance observer.
    pub observer: ObserverSpec,
    /// The controller.
    pub controller: ControllerSpec,
    /// The reference trajectory.
    pub reference: ReferenceSpec,
    /// Initial plant state x(0).
    pub x0: Vec<f64>,
    /// Initial disturbance estimate d̂(0) (ignored without an observer).
    #[serde(default)]
    pub d_hat0: f64,
    /// Horizon (s).
    pub t_end: f64,
    /// The integrator (with [`ScenarioSpec::sampling`]: of the plant
    /// between samples).
    pub integrator: IntegratorSpec,
    /// The sampled-data loop (method §11); absent: the continuous-time loop
    /// (controller and observer evaluated at every integrator stage).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sampling: Option<SamplingSpec>,
}

/// The loop as a digital controller runs it (method §11): measurement,
/// observer and controller once every `period`, u held in between through
/// an actuator with limits, the plant integrated between samples by the
/// scenario's integrator (RK4: ⌈period/dt⌉ substeps a sample).
///
/// Every value is a plain number (or absent), so that a sweep can vary it
/// by its dotted key (`sampling.period`, `sampling.noise_std`, …).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplingSpec {
    /// The sample period Ts (s): finite, > 0, at most t_end.
    pub period: f64,
    /// The actuator's magnitude limit |u| ≤ u_max (finite, > 0); absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_max: Option<f64>,
    /// The actuator's rate limit |u̇| ≤ u_rate_max, units of u per second
    /// (finite, > 0); absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_rate_max: Option<f64>,
    /// Standard deviation of the Gaussian noise added to every component of
    /// the measured x (finite, ≥ 0; units of x).
    #[serde(default)]
    pub noise_std: f64,
    /// Quantum of the measured x, rounded to a multiple of it after the noise
    /// (finite, > 0); absent: no quantisation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quantum: Option<f64>,
    /// The seed of the noise (0 … 2⁶³ − 1): the same seed gives the same run
    /// on every machine.
    #[serde(default)]
    pub seed: u64,
    /// Samples of delay between measurement and actuation: 0, or 1 (the u
    /// computed at t_k is applied from t_{k+1}).
    #[serde(default)]
    pub delay_samples: u32,
}

impl SamplingSpec {
    /// A sampled-data loop with period `period`: ideal actuator, exact
    /// measurement, no delay.
    pub fn with_period(period: f64) -> Self {
        Self {
            period,
            u_max: None,
            u_rate_max: None,
            noise_std: 0.0,
            quantum: None,
            seed: 0,
            delay_samples: 0,
        }
    }
}

/// A built-in plant and its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum PlantSpec {
    /// The inverted pendulum of eq. (39).
    Pendulum {
        /// g (m/s²).
        gravity: f64,
        /// Cart mass (kg).
        cart_mass: f64,
        /// Pole mass (kg).
        pole_mass: f64,
        /// Half pole length (m).
        half_length: f64,
    },
    /// The gyro of eq. (41), nominal part (β and the forcing go in the truth).
    Gyro {
        /// α².
        alpha_sq: f64,
        /// Linear damping c1.
        c1: f64,
        /// Cubic damping c2.
        c2: f64,
    },
    /// The single-link arm driven by a DC motor, in normal form (state
    /// size 3; method §6.1, Dawson, Carroll & Schneider 1994): the
    /// parameters of [`dobc_plants::ArmParameters`].
    Arm {
        /// Rotor inertia J (kg m²).
        rotor_inertia: f64,
        /// Link mass m (kg).
        link_mass: f64,
        /// Load mass M0 (kg).
        load_mass: f64,
        /// Link length L0 (m).
        link_length: f64,
        /// Load radius R0 (m).
        load_radius: f64,
        /// Viscous friction at the joint B0 (N m s/rad).
        viscous_friction: f64,
        /// Armature inductance L (H).
        inductance: f64,
        /// Armature resistance R (Ω).
        resistance: f64,
        /// Back-emf constant K_B (V s/rad).
        back_emf: f64,
        /// Torque constant K_τ (N m/A).
        torque_constant: f64,
        /// Gravitational acceleration G (m/s²).
        gravity: f64,
    },
}

impl PlantSpec {
    /// Its state size n: 2 for the pendulum and the gyro, 3 for the arm.
    pub fn state_size(&self) -> usize {
        match self {
            PlantSpec::Pendulum { .. } | PlantSpec::Gyro { .. } => 2,
            PlantSpec::Arm { .. } => 3,
        }
    }

    /// Its name in the file (`[plant] kind`).
    pub fn kind(&self) -> &'static str {
        match self {
            PlantSpec::Pendulum { .. } => "pendulum",
            PlantSpec::Gyro { .. } => "gyro",
            PlantSpec::Arm { .. } => "arm",
        }
    }
}

/// One additive term of the disturbance d(t, x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum DisturbanceTerm {
    /// d = value.
    Constant {
        /// The constant.
        value: f64,
    },
    /// d = amplitude · sin(omega · t + phase).
    Sinusoid {
        /// Amplitude.
        amplitude: f64,
        /// Angular frequency (rad/s).
        omega: f64,
        /// Phase (rad).
        #[serde(default)]
        phase: f64,
    },
    /// d = slope · t (beyond the paper: the disturbance an NDO lags).
    Ramp {
        /// Slope (per s).
        slope: f64,
    },
    /// d = amplitude · sin(x1 · x2).
    SineOfStateProduct {
        /// Amplitude.
        amplitude: f64,
    },
    /// d = amplitude · sin(omega · t) · sin(x1) (the gyro's forcing).
    GyroForcing {
        /// Amplitude (the paper's f).
        amplitude: f64,
        /// Angular frequency ω.
        omega: f64,
    },
}

/// A modelling error Δf.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ModelErrorSpec {
    /// Δf ≡ 0.
    #[default]
    None,
    /// Δf = [0, a sin(x1) x2 + b cos(x1) x2].
    Pendulum {
        /// a.
        a: f64,
        /// b.
        b: f64,
    },
    /// Δf = [0, β sin x1].
    Gyro {
        /// β.
        beta: f64,
    },
}

/// An input uncertainty Δu.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum InputUncertaintySpec {
    /// Δu ≡ 0.
    #[default]
    None,
    /// Δu = a cos(t) x1² + b sin(t) x2².
    Quadratic {
        /// a.
        a: f64,
        /// b.
        b: f64,
    },
}

/// The truth's additions to the nominal model (eq. 20).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TruthSpec {
    /// d(t, x) as a sum of terms (empty: d ≡ 0).
    #[serde(default)]
    pub disturbance: Vec<DisturbanceTerm>,
    /// Δf.
    #[serde(default)]
    pub model_error: ModelErrorSpec,
    /// Δu.
    #[serde(default)]
    pub input_uncertainty: InputUncertaintySpec,
}

/// The disturbance observer (method §3, §10); each kind's registry entry
/// (comments, design rule, builder) is in [`crate::OBSERVER_KINDS`].
///
/// Every observer but the NDO observes the last state xₙ of the chain and
/// its gains are design values, not functions of x; the pole-placed ones are
/// designed for the disturbance gain `channel_gain` = gₙ (1 for the built-in
/// plants).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ObserverSpec {
    /// No observer (d̂ ≡ 0).
    None,
    /// The NDO of eqs. (9)–(12) with linear p(x) = lᵀx.
    Ndo {
        /// l (so λ = l·g2).
        l: Vec<f64>,
    },
    /// The linear extended state observer with bandwidth ω0 (Gao 2003):
    /// β1 = 2ω0, β2 = ω0², both error poles at −ω0.
    Eso {
        /// ω0 > 0 (rad/s).
        bandwidth: f64,
    },
    /// The exosystem observer for a constant plus sinusoids at known
    /// frequencies (W.-H. Chen 2004; the paper's Remark 3), m = (1 if
    /// `constant`) + 2 · len(omegas) states, error poles `poles` (m real
    /// values < 0).
    Harmonic {
        /// Whether the disturbance has a constant part.
        #[serde(default = "yes")]
        constant: bool,
        /// The angular frequencies ω1 … ωk (rad/s), distinct and > 0.
        omegas: Vec<f64>,
        /// The eigenvalues of the error matrix A − g L C.
        poles: Vec<f64>,
        /// The disturbance gain g the poles are placed for.
        #[serde(default = "one")]
        channel_gain: f64,
    },
    /// The higher-order observer for a disturbance polynomial in t of
    /// degree r = len(poles) − 1 (Kim, Rew & Kim 2010): the exosystem
    /// observer of the shift exosystem.
    HoNdo {
        /// The eigenvalues of the error matrix (r + 1 real values < 0).
        poles: Vec<f64>,
        /// The disturbance gain g the poles are placed for.
        #[serde(default = "one")]
        channel_gain: f64,
    },
    /// The super-twisting (robust exact differentiator) estimator (Levant
    /// 1998, 2003) with Levant's gains k1 = 1.5√L, k2 = 1.1L.
    Sto {
        /// L ≥ |g Ḋ|, the bound on the lumped disturbance's rate.
        rate_bound: f64,
    },
    /// The uncertainty and disturbance estimator (Zhong & Rees 2004): the
    /// part of ẋₙ the nominal model leaves unexplained through the filter
    /// 1/(T s + 1), error rate 1/T.
    Ude {
        /// The filter time constant T > 0 (s).
        time_constant: f64,
    },
}

fn yes() -> bool {
    true
}

fn one() -> f64 {
    1.0
}

/// The switching law s(σ); each kind's registry entry (comments, builder)
/// is in [`crate::SWITCHING_KINDS`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum SwitchingSpec {
    /// sign(σ).
    Sign,
    /// sat(σ/φ) (eq. 40).
    Saturation {
        /// Boundary-layer width φ.
        phi: f64,
    },
    /// tanh(σ/φ): a smooth boundary layer.
    Tanh {
        /// Layer width φ.
        phi: f64,
    },
    /// The power-rate reaching law r = η|σ|^α sign σ (Gao & Hung 1993).
    PowerRate {
        /// α in (0, 1).
        alpha: f64,
    },
    /// The exponential reaching law r = η s(σ) + kσ (Gao & Hung 1993), s =
    /// sign, or sat(σ/φ) when `phi` is given.
    Exponential {
        /// k > 0.
        k: f64,
        /// Boundary-layer width of s (absent: s = sign).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        phi: Option<f64>,
    },
}

/// The controller (the surfaces are its kinds: the file format has no
/// surface key); each kind's registry entry (comments, `dobc compare`
/// design rules, builder) is in [`crate::CONTROLLER_KINDS`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
#[allow(clippy::large_enum_variant)] // built once per run, never on the per-step path; no boxes in the data
pub enum ControllerSpec {
    /// u ≡ 0.
    OpenLoop,
    /// Eq. (14).
    Smc {
        /// Sliding-surface coefficients c (eq. 2).
        c: Vec<f64>,
        /// η > 0.
        eta: f64,
        /// κ ≥ 1/4.
        kappa: f64,
        /// s(σ).
        switching: SwitchingSpec,
        /// Threshold on |cᵀg1| below which control authority is lost.
        min_gain: f64,
    },
    /// Eq. (14) on the integral sliding surface (Utkin & Shi 1996):
    /// σ = cᵀ(x − x_d) + z, σ(0) = 0, with the nominal control of the
    /// companion-form gains `nominal_gains`.
    Ism {
        /// Coefficients c of s0 = cᵀ(x − x_d) (eq. 2).
        c: Vec<f64>,
        /// k: s^n + k_n s^(n−1) + … + k_1 Hurwitz, the nominal error dynamics.
        nominal_gains: Vec<f64>,
        /// η > 0.
        eta: f64,
        /// κ ≥ 1/4.
        kappa: f64,
        /// s(σ) or the reaching law.
        switching: SwitchingSpec,
        /// Threshold on |cᵀg1| below which control authority is lost.
        min_gain: f64,
    },
    /// Eq. (14) on the nonsingular terminal surface (Feng, Yu & Man 2002):
    /// s = e1 + β⁻¹ e2^{p/q}.
    Ntsm {
        /// β > 0.
        beta: f64,
        /// p (odd).
        p: u32,
        /// q (odd), 1 < p/q < 2.
        q: u32,
        /// η > 0.
        eta: f64,
        /// κ ≥ 1/4.
        kappa: f64,
        /// s(σ) or the reaching law.
        switching: SwitchingSpec,
        /// Threshold on |g1_n| below which control authority is lost.
        min_gain: f64,
    },
    /// The super-twisting controller (Levant 1993) on σ = cᵀ(x − x_d):
    /// u = b⁻¹(−a − g d̂ − k1|σ|^{1/2} sign σ + v), v̇ = −k2 sign σ.
    Sta {
        /// Sliding-surface coefficients c (eq. 2).
        c: Vec<f64>,
        /// k1 > 0.
        k1: f64,
        /// k2 > 0.
        k2: f64,
        /// Threshold on |cᵀg1| below which control authority is lost.
        min_gain: f64,
    },
    /// Theorem 2's adaptive controller, eq. (25), with the laws (26)–(28).
    Adaptive {
        /// Sliding-surface coefficients c (eq. 2).
        c: Vec<f64>,
        /// η > 0.
        eta: f64,
        /// κ ≥ 1/4.
        kappa: f64,
        /// s(σ), used in all three switching places of eq. (25).
        switching: SwitchingSpec,
        /// Threshold on |cᵀg1| below which control authority is lost.
        min_gain: f64,
        /// The basis φ(x) of Δf̂ = Ŵᵀφ (eq. 22).
        approximator: ApproximatorSpec,
        /// The law of Ŵ (eq. 26).
        weight_law: WeightLawSpec,
        /// The law of ε̂ (eq. 27).
        error_law: ErrorLawSpec,
        /// The estimator of the Δu bound, ρ̂ (eq. 28); absent: no ρ̂ term.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        bound_estimator: Option<BoundEstimatorSpec>,
    },
    /// The twisting controller (Levant 1993; method §10.8) on σ = x1 − x_d1.
    Twisting {
        /// r1 > r2.
        r1: f64,
        /// r2 > 0.
        r2: f64,
        /// Threshold on |g1_n| below which control authority is lost.
        min_gain: f64,
    },
    /// Quasi-continuous 2-sliding control (Levant 2005; method §10.8) on
    /// σ = x1 − x_d1.
    QcSmc {
        /// α > 0.
        alpha: f64,
        /// Threshold on |g1_n| below which control authority is lost.
        min_gain: f64,
    },
    /// Eq. (14) on the fixed-time surface (Polyakov 2012; method §10.2):
    /// s = e2 + α e1^p + β e1^q.
    FixedTime {
        /// α > 0, the gain of the low power.
        low_gain: f64,
        /// p ∈ [1/2, 1).
        low_power: f64,
        /// β > 0, the gain of the high power.
        high_gain: f64,
        /// q > 1.
        high_power: f64,
        /// η > 0.
        eta: f64,
        /// κ ≥ 1/4.
        kappa: f64,
        /// s(σ) or the reaching law.
        switching: SwitchingSpec,
        /// Threshold on |g1_n| below which control authority is lost.
        min_gain: f64,
    },
    /// The PID baseline (method §10.7) on ε = x_d1 − x1:
    /// u = sat(K_p ε + I + K_d ε̇, ±u_max), İ = K_i ε + (u − v)/T_t.
    Pid {
        /// K_p ≥ 0.
        kp: f64,
        /// K_i ≥ 0.
        ki: f64,
        /// K_d ≥ 0.
        kd: f64,
        /// The actuator limit |u| ≤ u_max > 0 (absent: no limit).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        u_max: Option<f64>,
        /// The back-calculation time T_t > 0 (method §10.7; absent: no
        /// anti-windup). Needs `u_max`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tracking_time: Option<f64>,
    },
    /// The LQR baseline (method §10.6): u = −Kᵀ(x − x_d) + u_ff, K from the
    /// Riccati equation of the plant linearised at x* = 0, u* = 0 with
    /// Q = diag(`state_weights`) and R = `input_weight`.
    Lqr {
        /// The diagonal of Q (each ≥ 0).
        state_weights: Vec<f64>,
        /// R > 0.
        input_weight: f64,
    },
}

/// The kind of basis functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BasisKind {
    /// φᵢ = exp(−‖x − cᵢ‖²/bᵢ²) (the paper's RBF network).
    Gaussian,
    /// φᵢ = gᵢ / Σⱼ gⱼ with the same Gaussians (fuzzy basis functions).
    NormalizedGaussian,
}

/// Where the nodes of the basis sit (the number of nodes is K).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum NodesSpec {
    /// cᵢ = (aᵢ, …, aᵢ), aᵢ = from + (to − from)·i/(count − 1).
    Diagonal {
        /// K.
        count: usize,
        /// a₀.
        from: f64,
        /// a_{K−1}.
        to: f64,
        /// Common width b.
        width: f64,
    },
    /// A regular grid over [lower, upper] with `per_axis` points per axis.
    Grid {
        /// Points along each axis (K = per_axisⁿ).
        per_axis: usize,
        /// Lower corner.
        lower: Vec<f64>,
        /// Upper corner.
        upper: Vec<f64>,
        /// Common width b.
        width: f64,
    },
    /// Centres and widths given one by one.
    Explicit {
        /// cᵢ, one list of n coordinates per node.
        centres: Vec<Vec<f64>>,
        /// bᵢ, one per node.
        widths: Vec<f64>,
    },
}

/// The approximator of eq. (22).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproximatorSpec {
    /// Gaussian or normalised Gaussian.
    pub basis: BasisKind,
    /// The nodes.
    pub nodes: NodesSpec,
}

/// A square gain matrix (Γ, Λ).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum MatrixSpec {
    /// scale · I.
    ScaledIdentity {
        /// The scale.
        scale: f64,
    },
    /// diag(values).
    Diagonal {
        /// The diagonal.
        values: Vec<f64>,
    },
    /// Every entry, row by row.
    Full {
        /// The rows.
        rows: Vec<Vec<f64>>,
    },
}

/// The law of Ŵ, eq. (26), and its options (all off by default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeightLawSpec {
    /// Γ (K×K, symmetric positive definite).
    pub gamma: MatrixSpec,
    /// Projection onto ‖Ŵ‖_F ≤ max_norm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_norm: Option<f64>,
    /// σ-modification rate ν ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leakage: Option<f64>,
    /// No learning while |σ| < dead_zone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dead_zone: Option<f64>,
}

/// The law of ε̂, eq. (27), and its options (off by default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ErrorLawSpec {
    /// k > 0.
    pub k: f64,
    /// σ-modification rate ν ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leakage: Option<f64>,
    /// No learning while |σ| < dead_zone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dead_zone: Option<f64>,
}

/// The bounding functions ψ(x, t) of Assumption 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum RegressorSpec {
    /// ψ = [x1², …, xn²] (so p = n).
    SquaredStates,
}

/// The estimator of ρ* in |Δu| ≤ ψᵀρ*, eq. (28), and its options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundEstimatorSpec {
    /// ψ(x, t).
    pub regressor: RegressorSpec,
    /// Λ (p×p, symmetric positive definite).
    pub lambda: MatrixSpec,
    /// σ-modification rate ν ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leakage: Option<f64>,
    /// No learning while |σ| < dead_zone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dead_zone: Option<f64>,
}

/// The reference x_d(t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ReferenceSpec {
    /// x_d constant.
    Constant {
        /// x_d.
        state: Vec<f64>,
    },
    /// x1d = offset + amplitude · sin(omega · t + phase), companion-form derivatives.
    Sinusoid {
        /// Amplitude.
        amplitude: f64,
        /// Angular frequency (rad/s).
        omega: f64,
        /// Phase (rad).
        #[serde(default)]
        phase: f64,
        /// Offset.
        #[serde(default)]
        offset: f64,
    },
}

/// The integrator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum IntegratorSpec {
    /// Fixed-step RK4.
    Rk4 {
        /// Step (s).
        dt: f64,
    },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince45 {
        /// Absolute tolerance.
        atol: f64,
        /// Relative tolerance.
        rtol: f64,
        /// First step.
        h_initial: f64,
        /// Smallest step.
        h_min: f64,
        /// Largest step.
        h_max: f64,
    },
    /// Adaptive Dormand–Prince 8(5,3) (DOP853): the fewest evaluations for a
    /// tight tolerance on smooth runs.
    Dop853 {
        /// Absolute tolerance.
        atol: f64,
        /// Relative tolerance.
        rtol: f64,
        /// First step.
        h_initial: f64,
        /// Smallest step.
        h_min: f64,
        /// Largest step.
        h_max: f64,
    },
}
