//! The particular claims ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)): the paper's theorems, the variants'
//! stability statements, the design checks and the chaos check, each
//! written against the checker's claim contract (`src/checker/`) and using
//! its machinery.

pub mod chaos;
pub mod design;
pub mod disturbance_class;
pub mod observer_error;
pub mod super_twisting;
pub mod theorem1;
pub mod theorem1_multi_input;
pub mod theorem2;
