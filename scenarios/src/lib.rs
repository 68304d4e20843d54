//! # dobc-scenarios
//!
//! The canonical scenarios of [method §7](dobc_core::method#7-canonical-scenarios) (the paper's two examples and the
//! beyond-the-paper stress cases) as [`ScenarioSpec`] data, defined once and
//! used by the CLI, the tests and the benches, with the arm of state size 3
//! (`arm-tracking`); and the runner that turns a spec into a closed loop
//! at its plant's state size, [`dobc_core::ClosedLoop`]
//! ([`with_closed_loop`]), and runs it ([`run`]) into a [`dobc_io::RowSink`] with the
//! columns of [method §8](dobc_core::method#8-the-run-record-csv-contract) — for example a [`dobc_io::CsvSink`]. Scenario files: a spec
//! as TOML ([`to_toml`], [`from_toml`]), with errors naming key and line;
//! one number set by its dotted key path ([`SpecEditor`]). The component
//! kinds a file can name are registries, one file per kind with its
//! builder, key comments and `dobc compare` design rules:
//! [`OBSERVER_KINDS`], [`CONTROLLER_KINDS`] (the surfaces among them) and
//! [`SWITCHING_KINDS`].

mod adaptive;
mod arm_scenario;
mod build;
mod builtin;
mod canonical;
mod config;
mod controllers;
mod error;
mod key_path;
mod observers;
mod run;
mod sampling;
mod spec;
mod spec_controller;
mod spec_observer;
mod spec_plant;
mod summary;
mod switching;
mod variants;
#[cfg(feature = "verify")]
pub mod verify;

pub use adaptive::{SUPPORTED_NODE_COUNTS, SpecApproximator};
pub use build::{N, SpecDisturbance, SpecInputUncertainty, SpecModelError, SpecReference};
pub use builtin::canonical;
pub use canonical::{CANONICAL_NAMES, STUDY_NAMES, all_canonical};
pub use config::{ConfigError, from_toml, load_toml_file, to_toml};
pub use controllers::{CONTROLLER_KINDS, ControllerKind, ControllerVariant, SmcDesign, controller_kind};
pub use dobc_io::{column_names, sampled_column_names};
pub use error::{RunFailure, ScenarioError};
pub use key_path::SpecEditor;
pub use observers::{OBSERVER_KINDS, ObserverDesign, ObserverKind, SUPPORTED_EXOSYSTEM_STATES, observer_kind};
pub use run::{LoopVisitor, SpecLoop, SpecTruth, run, run_in, validate, with_closed_loop};
pub use sampling::{MAX_SEED, SampledParts, sampled_parts};
pub use spec::*;
pub use spec_controller::{
    BuiltController, SpecAdaptive, SpecAdaptive10, SpecAdaptive10State, SpecAdaptive25, SpecAdaptive25State,
    SpecAdaptiveState, SpecBaselineController, SpecBoundEstimator, SpecChainController, SpecController,
    SpecControllerState, SpecStatefulController, SpecStaticState,
};
pub use spec_observer::{MAX_SPEC_OBSERVER_STATES, SpecObserver, SpecObserverState};
pub use spec_plant::SpecPlant;
pub use summary::Summary;
pub use switching::{SWITCHING_KINDS, SwitchingKind, switching as reaching_law, switching_kind};
pub use variants::VARIANT_NAMES;
