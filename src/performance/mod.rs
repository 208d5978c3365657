//! Prescribed performance: the performance function psi(t) (eq. 13) and the
//! error transformation that maps the constrained error into an unconstrained
//! one (eq. 15-18, as corrected in MATH.md).

pub mod psi;
pub mod transform;

pub use psi::{PerformanceFunction, PsiValue};
pub use transform::{ErrorTransform, TransformedError};
