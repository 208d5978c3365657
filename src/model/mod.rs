//! The nominal analytic model of a serial arm: its description ([`chain`]),
//! rigid-body dynamics ([`dynamics`]) and kinematics ([`kinematics`]).
//!
//! The controllers use this model only; the plant they are tested against
//! (the simulator, or [`crate::plant::rigid`]) is independent of it.

pub mod chain;
pub mod dynamics;
#[cfg(any(test, feature = "instep-floor"))]
pub mod elbow;
pub mod kinematics;
mod rotation;
mod shape;
#[cfg(feature = "instep-floor")]
pub mod tap;
pub(crate) mod vector;

pub use chain::{Link, SerialChain};
pub use dynamics::Workspace;
