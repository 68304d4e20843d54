//! The generic checker ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)): what a claim is and how any claim is
//! checked on any closed loop. Nothing here names a particular claim (the
//! claims, in `src/claims/`, build on this tree, never the reverse).

pub mod claim;
pub mod multi_input;
pub mod out_of_line;
pub mod pointwise;
pub mod sampled_trajectory;
pub mod search;
pub mod strategies;
pub mod tangent;
pub mod trajectory;
pub mod verify_loop;
