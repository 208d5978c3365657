//! # prescribed
//!
//! Prescribed-performance integral terminal sliding mode control (PP-ITSMC)
//! with an adaptive super-twisting reaching law, and its ITSMC baseline, after
//! Vo, Truong and Kang, with the corrections of `MATH.md`.
//!
//! - [`model`]: the nominal analytic arm (RNEA, CRBA, kinematics), from TOML.
//! - [`trajectory`]: the reference (eq. 27 through analytic IK).
//! - [`performance`]: psi(t) (eq. 13) and the error transformation (eq. 15-18).
//! - [`control`]: [`control::Itsmc`] (eq. 5, 9) and [`control::PpItsmc`] (eq. 20-24).
//! - [`plant`]: friction and disturbances the controller never sees; an analytic test plant.
//! - [`sensing`]: encoder quantisation and velocity estimation (the loop's sensors).
//! - [`config`], [`episode`]: experiment files and Rust-only closed loops;
//!   [`design`]: the true loop (`[loop]`) and what controllers are told (`[design]`).
//! - [`time_grid`]: MuJoCo's accumulated time grid, for tables looked up by time.
//!
//! The Python extension (`prescribed._core`) is built with the `python` feature.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

pub mod closed_loop;
pub mod config;
pub mod control;
pub mod design;
pub mod episode;
pub mod error;
pub mod model;
pub mod performance;
pub mod plant;
pub mod sensing;
pub mod time_grid;
pub mod toml_table;
pub mod trajectory;

/// The PyO3 bindings (`prescribed._core`); public only for the controller
/// written in Python, a variant of [`control::AnyController`].
#[cfg(feature = "python")]
pub mod python;

#[cfg(feature = "python")]
pub mod mujoco;

pub use error::{Error, Result};
