//! The `[reference]` table of an experiment file: which kind of reference
//! the arm follows (`kind = "..."`), and building it.
//!
//! ```toml
//! [reference]              # absent: kind = "paper", the [path] of eq. 27
//! kind = "waypoints"       # or "sines", "cartesian", "paper"
//! times = [0.0, 2.0, 4.0]
//! points = [[0, 0, 0], [0.5, -0.3, 0.2], [0, 0, 0]]
//! ```

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::{
    CartesianIkTrajectory, IkTrajectory, JointTrajectory, PaperPath, ResolvedRateParams, SineSum,
    WaypointTrajectory,
};
use crate::error::{Error, Result};
use crate::model::SerialChain;

/// One reference, tagged by `kind`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ReferenceSpec {
    /// The paper's path (the experiment's `[path]` table, eq. 27) through
    /// the elbow arm's analytic IK: 3-joint elbow arms only.
    #[default]
    Paper,
    /// Minimum-jerk segments through joint waypoints ([`WaypointTrajectory`]).
    Waypoints(WaypointTrajectory),
    /// Sums of sines per joint ([`SineSum`]).
    Sines(SineSum),
    /// A Cartesian path through the numerical IK on any arm
    /// ([`CartesianIkTrajectory`]; keys of [`ResolvedRateParams`]).
    Cartesian(ResolvedRateParams),
}

impl ReferenceSpec {
    /// The TOML name of the kind.
    pub fn kind(&self) -> &'static str {
        match self {
            ReferenceSpec::Paper => "paper",
            ReferenceSpec::Waypoints(_) => "waypoints",
            ReferenceSpec::Sines(_) => "sines",
            ReferenceSpec::Cartesian(_) => "cartesian",
        }
    }

    /// Checks the parameters for an arm of `n` joints (names relative to the
    /// `[reference]` table).
    pub fn validate(&self, n: usize) -> Result<()> {
        let dof = match self {
            ReferenceSpec::Paper => return Ok(()),
            ReferenceSpec::Waypoints(w) => w.validate()?,
            ReferenceSpec::Sines(s) => s.validate()?,
            ReferenceSpec::Cartesian(c) => return c.validate(n),
        };
        if dof != n {
            return Err(Error::invalid(
                "kind",
                self.kind(),
                &format!("the reference has {dof} joints, the arm {n}"),
            ));
        }
        Ok(())
    }

    /// The reference on `chain` for a run of `duration` seconds; `path` is
    /// the experiment's eq. 27 path, used by `kind = "paper"`.
    pub fn build(
        &self,
        chain: &SerialChain,
        path: PaperPath,
        duration: f64,
    ) -> Result<Arc<dyn JointTrajectory>> {
        self.validate(chain.dof())?;
        Ok(match self {
            ReferenceSpec::Paper => Arc::new(IkTrajectory::new(chain, path)?),
            ReferenceSpec::Waypoints(w) => Arc::new(w.clone()),
            ReferenceSpec::Sines(s) => Arc::new(s.clone()),
            ReferenceSpec::Cartesian(c) => {
                Arc::new(CartesianIkTrajectory::new(chain, c.clone(), duration)?)
            }
        })
    }
}
