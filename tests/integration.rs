//! The integration tests, one module a file, in one test binary: one link
//! instead of one per file (`no_alloc.rs`, whose counting global allocator
//! would count every other test's allocations, stays apart). `common` holds the helpers the modules share.

#[path = "arm_config.rs"]
mod arm_config;
#[path = "baselines.rs"]
mod baselines;
#[path = "baselines_closed_loop.rs"]
mod baselines_closed_loop;
#[path = "boundaries.rs"]
mod boundaries;
#[path = "closed_loop.rs"]
mod closed_loop;
mod common;
#[path = "contract.rs"]
mod contract;
#[path = "control.rs"]
mod control;
#[path = "ctc_aw.rs"]
mod ctc_aw;
#[path = "design.rs"]
mod design;
#[path = "docs_tables.rs"]
mod docs_tables;
#[path = "dynamics.rs"]
mod dynamics;
#[path = "feasibility.rs"]
mod feasibility;
#[path = "funnel.rs"]
mod funnel;
#[path = "fuzz_loaders.rs"]
mod fuzz_loaders;
#[path = "implicit_estimate.rs"]
mod implicit_estimate;
#[path = "implicit_floor.rs"]
mod implicit_floor;
#[path = "implicit_horizon.rs"]
mod implicit_horizon;
#[path = "implicit_sta.rs"]
mod implicit_sta;
#[path = "joint_state.rs"]
mod joint_state;
#[path = "loop_lag_colour.rs"]
mod loop_lag_colour;
#[path = "performance.rs"]
mod performance;
#[path = "pp_itsmc_robust.rs"]
mod pp_itsmc_robust;
#[path = "pp_itsmc_robust_stages.rs"]
mod pp_itsmc_robust_stages;
#[path = "reaching_discretisation.rs"]
mod reaching_discretisation;
#[path = "references.rs"]
mod references;
#[path = "sampled_data.rs"]
mod sampled_data;
#[path = "saturation_compensator.rs"]
mod saturation_compensator;
#[path = "sensing.rs"]
mod sensing;
#[path = "trajectory.rs"]
mod trajectory;
