//! Comparisons: several variants of a loop run one after another and
//! scored side by side.
//!
//! * [`Study`]: on the user's own loops, any state size ([`LoopRun`]
//!   variants; see [`crate::TypedLoop`]).
//! * [`compare()`]: `dobc compare`, the built-in scenarios' client of the
//!   same scoring: observer and controller variants that rewrite a
//!   [`dobc_scenarios::ScenarioSpec`] ([`OBSERVERS`], [`CONTROLLERS`]),
//!   with gains matched to the scenario's [`Design`].
//!
//! [`LoopRun`]: crate::LoopRun

mod figures;
mod scenario;
mod study;
mod units;

pub use scenario::{
    CONTROLLERS, CompareOptions, CompareReport, Design, OBSERVERS, ScenarioRun, SmcDesign, Variant, compare, markdown,
};
pub use study::{
    CompareError, CompareRow, REACH_BAND, Study, StudyReport, StudySettings, controllers_table, rows_markdown,
    runs_table,
};
pub use units::Units;
