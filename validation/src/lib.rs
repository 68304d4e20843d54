//! # dobc-validation
//!
//! Numerical checks of stability claims that can fail ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)). A *claim*
//! is a Lyapunov function V over the closed-loop state with the bound its
//! theorem states for V̇ ([`LyapunovFunction`]); Theorem 1's
//! V = ½σ² + ½d̃² with V̇ ≤ −η σ s(σ) (eqs. 18–19), and its input-to-state
//! form for time-varying d, are provided ([`Theorem1`]).
//!
//! - **Pointwise** ([`check_state`], [`check_point`]): the closed loop is
//!   instantiated on [`Dual64`] and V̇ = d/dε V(t + ε, s + εF(s)) is exact to
//!   rounding, compared with B at relative tolerance [`DEFAULT_RTOL`].
//!   [`find_counterexample`] searches a region with proptest and returns a
//!   shrunk [`Counterexample`].
//! - **Along trajectories** ([`check_trajectory`]): V at the RK4 steps may
//!   rise by no more than the integrator's own local error explains
//!   (Richardson estimate), plus the O(h²) chattering allowance for sign
//!   switching, whose band on σ = 0 is bounded by h · max|σ̇|.
//! - **Strategies** ([`strategies`]): closed-loop points, gains inside (and
//!   outside) Theorem 1, Hurwitz surfaces, switching laws and pendulums with
//!   random physical parameters, for downstream `proptest!` blocks.
//! - **Design checks** ([`design`]): c Hurwitz by the Routh table
//!   cross-checked against faer's companion-matrix eigenvalues; Γ, Λ
//!   symmetric positive definite; λ(x) > 0 and |cᵀg1(x)| ≥ margin over a
//!   sampled region, reporting where they fail.
//! - **Chaos** ([`chaos`]): the largest Lyapunov exponent by Benettin
//!   renormalisation, the tangent carried in the dual parts.
//! - **A whole loop** ([`verify_loop`]): a claim along an RK4 run of any
//!   user [`dobc_core::ClosedLoop`] (any N, built on `f64`) and searched
//!   around it: what `dobc verify` does for a scenario.
//! - **The multi-input loop** ([method §4.1](dobc_core::method#41-multi-input-systems)): the same checks on a
//!   [`dobc_core::MultiInputLoop`] through the counterpart contract
//!   [`MultiInputLyapunovFunction`] ([`check_multi_input_state`],
//!   [`find_multi_input_counterexample`], [`check_multi_input_trajectory`],
//!   [`multi_input_loop_points`], [`mechanical_designs`]); the matrix
//!   Theorem 1 ([`MultiInputTheorem1`]); the design checks of C G1, L G2 and
//!   the gains ([`design::check_input_gain_over`],
//!   [`design::check_error_matrix_over`], [`design::check_multi_input_gains`]).
//! - **Scenarios**: `dobc verify NAME` lives in dobc-scenarios'
//!   `verify` feature (`dobc_scenarios::verify`), a client of this crate.
//!
//! - **Super-twisting** ([`super_twisting`]): Moreno & Osorio's quadratic
//!   Lyapunov function for the super-twisting controller, with the gain
//!   condition for the observer's residual perturbation.
//! - **Observer claims** ([`observer_error`]): the estimation-error
//!   Lyapunov function V = eᵀPe of the ESO and the exosystem observers (P
//!   from the Lyapunov equation of their error matrix), and σ
//!   input-to-state stable in d̃ for eq. (14) without its κ term.
//! - **Theorem 2** ([`theorem2`]): V of eq. (29) over the adaptive loop state,
//!   as the paper states it and in the corrected input-to-state form that
//!   accounts for the observer seeing l(Δf + g1Δu) ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)'s open point);
//!   sampled adaptive states, a counterexample search, a measurement along a
//!   run and the least-squares W*, ε* of a given Δf.
//!
//! # Layers
//!
//! The crate is two trees of modules, and the arrow between them points one
//! way (`tests/layers.rs` checks it):
//!
//! - **the checker** (`src/checker/`): the claim contract
//!   ([`LyapunovFunction`], [`Bound`], [`PointSignals`]), the pointwise
//!   check, the counterexample search, the trajectory and sampled-data
//!   trajectory checks, `verify_loop`, the proptest [`strategies`] and the
//!   tangent vector of a dual-number state. It knows no particular claim.
//! - **the claims** (`src/claims/`): Theorem 1 ([`Theorem1`]), Theorem 2
//!   ([`theorem2`]), super-twisting ([`super_twisting`]), the observers'
//!   error functions ([`observer_error`]), the design checks ([`design`]) and
//!   the chaos check ([`chaos`]), each written against the checker's
//!   contract and using its machinery; nothing in the checker imports them.
//!
//! Both trees are private; their items are reached at the paths below (the
//! root, [`strategies`], and one module per claim).

mod checker;
mod claims;

pub use checker::claim::{Bound, ClaimError, Jet, LyapunovFunction, PointSignals};
pub use checker::multi_input::claim::{MultiInputLyapunovFunction, MultiInputPointSignals, VectorJet};
pub use checker::multi_input::pointwise::{
    MultiInputLoopPoint, MultiInputPointReport, check_multi_input_point, check_multi_input_state, multi_input_state_at,
};
pub use checker::multi_input::search::{
    MultiInputCounterexample, MultiInputFailure, MultiInputSearchFailed, MultiInputSearchPassed,
    find_multi_input_counterexample, multi_input_point_failure,
};
pub use checker::multi_input::strategies::{MechanicalDesign, mechanical_designs, multi_input_loop_points};
pub use checker::multi_input::trajectory::{
    MultiInputTrajectoryError, MultiInputTrajectoryReport, check_multi_input_trajectory,
};
pub use checker::out_of_line::OutOfLine;
pub use checker::pointwise::{
    DEFAULT_RTOL, LoopPoint, PointError, PointReport, Violation, check_point, check_state, evaluate_with_rate,
    require_real, state_at,
};
pub use checker::sampled_trajectory::{
    SampledRise, SampledTrajectoryReport, SampledTrajectorySettings, check_sampled_trajectory,
};
pub use checker::search::{
    Counterexample, Failure, SearchFailed, SearchPassed, ci_config, deterministic_config, find_counterexample,
    point_failure,
};
pub use checker::strategies;
pub use checker::strategies::Region;
pub use checker::trajectory::{Chattering, Rise, TrajectoryReport, TrajectorySettings, WorstMargin, check_trajectory};
pub use checker::verify_loop::{
    LoopVerifyError, LoopVerifyReport, LoopVerifySettings, search_around, verify_dual_loop, verify_loop,
};
pub use claims::disturbance_class::DisturbanceClass;
pub use claims::theorem1::Theorem1;
pub use claims::theorem1_multi_input::MultiInputTheorem1;
pub use claims::{chaos, design, observer_error, super_twisting, theorem2};
pub use num_dual::Dual64;

/// Everything a downstream `proptest!` block needs.
pub mod prelude {
    pub use crate::strategies::{
        GainsSample, Region, gains_below_quarter_kappa, hurwitz_surfaces, loop_points, pendulum_parameters,
        switching_laws, theorem1_gains, to_pendulum, to_switching, to_vector,
    };
    pub use crate::{
        Bound, DEFAULT_RTOL, Dual64, LoopPoint, LyapunovFunction, Theorem1, check_point, check_state, ci_config,
        find_counterexample,
    };
}
