// Offsets of the mjModel / mjData fields read by the in-step controller.
// build.rs compiles this file once per vendored MuJoCo release
// (src/mujoco/vendor/<version>/), with PRESCRIBED_MJ_VERSION set to that
// release's mjVERSION_HEADER; each build defines one table named
// prescribed_mj_table_<version>. The Rust side (layout.rs) picks the table of
// the running library's mj_version() and checks it against numpy's views.
#include <stddef.h>
#include <mujoco/mjmodel.h>
#include <mujoco/mjdata.h>

#ifndef PRESCRIBED_MJ_VERSION
#error "build.rs defines PRESCRIBED_MJ_VERSION (the release's mjVERSION_HEADER)"
#endif

// Mirrored by `layout::Table` (#[repr(C)]): keep the two in the same order.
struct prescribed_mj_table {
  int version;
  int int_rk4;
  size_t model_nq;
  size_t model_nv;
  size_t model_nu;
  size_t model_nuserdata;
  size_t model_integrator;
  size_t model_timestep;
  size_t data_time;
  size_t data_qpos;
  size_t data_qvel;
  size_t data_ctrl;
  size_t data_qfrc_applied;
  size_t data_userdata;
};

// The widths layout.rs reads these fields with.
_Static_assert(sizeof(((mjModel*)0)->nq) == 8, "mjModel.nq is not 64-bit");
_Static_assert(sizeof(((mjModel*)0)->nv) == 8, "mjModel.nv is not 64-bit");
_Static_assert(sizeof(((mjModel*)0)->nu) == 8, "mjModel.nu is not 64-bit");
_Static_assert(sizeof(((mjModel*)0)->nuserdata) == 8, "mjModel.nuserdata is not 64-bit");
_Static_assert(sizeof(((mjModel*)0)->opt.integrator) == 4, "mjOption.integrator is not an int");
_Static_assert(sizeof(((mjModel*)0)->opt.timestep) == 8, "mjOption.timestep is not a double");
_Static_assert(sizeof(((mjData*)0)->time) == 8, "mjData.time is not a double");
_Static_assert(sizeof(mjtNum) == 8, "mjtNum is not a double");

#define PRESCRIBED_CAT2(a, b) a##b
#define PRESCRIBED_CAT(a, b) PRESCRIBED_CAT2(a, b)

const struct prescribed_mj_table PRESCRIBED_CAT(prescribed_mj_table_, PRESCRIBED_MJ_VERSION) = {
  PRESCRIBED_MJ_VERSION,
  mjINT_RK4,
  offsetof(mjModel, nq),
  offsetof(mjModel, nv),
  offsetof(mjModel, nu),
  offsetof(mjModel, nuserdata),
  offsetof(mjModel, opt) + offsetof(mjOption, integrator),
  offsetof(mjModel, opt) + offsetof(mjOption, timestep),
  offsetof(mjData, time),
  offsetof(mjData, qpos),
  offsetof(mjData, qvel),
  offsetof(mjData, ctrl),
  offsetof(mjData, qfrc_applied),
  offsetof(mjData, userdata),
};
