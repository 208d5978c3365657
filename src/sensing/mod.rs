//! What a real robot's sensors give the controller: joint angles quantised
//! by an encoder ([`encoder`]), and joint velocities *estimated* from those
//! quantised angles ([`differentiator`]: a backward difference through a
//! first-order low-pass filter, or Levant's robust exact differentiator).
//! Two effects no controller is designed for: low-pass (coloured)
//! measurement noise ([`coloured`]) and a first-order actuator lag
//! ([`lag`]). The closed loop ([`crate::closed_loop`]) applies them all;
//! the noise figures ([`figures`], of the white noise's standard deviation,
//! which the coloured noise keeps) feed the sampled-data diagnostics and the robust
//! controller's dead band (`docs/pp_itsmc_robust.md`).

pub mod coloured;
pub mod differentiator;
pub mod encoder;
pub mod figures;
pub mod lag;

pub use coloured::ColouredNoise;
pub use differentiator::{QdEstimator, VelocityEstimator};
pub use encoder::{Encoder, EncoderCounts};
pub use figures::SensorFigures;
pub use lag::ActuatorLag;
