"""MuJoCo as the plant.

A :class:`MujocoPlant` is an MJCF model compiled through :class:`mujoco.MjSpec`
(with the uncertainty of :class:`prescribed.mjcf.PlantParams` applied to the
spec), its :class:`mujoco.MjData`, and a reset to a joint state. The
controller never reads anything from it but the measured ``qpos``/``qvel``:
its model is the Rust nominal :class:`prescribed.Arm`.

The controller's torque enters through the motor actuators (``d.ctrl``, gear
1); friction and disturbance enter as ``d.qfrc_applied``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence

import mujoco
import numpy as np

from . import mjcf

__all__ = ["PlantError", "MujocoPlant", "build_plant_model", "warnings_raised"]


class PlantError(ValueError):
    """A plant that cannot be built or used as asked."""


def build_plant_model(
    params: Optional[mjcf.PlantParams] = None,
    path: Optional[str | Path] = None,
    timestep: Optional[float] = None,
    integrator: Optional[str] = None,
    nuserdata: Optional[int] = None,
) -> mujoco.MjModel:
    """Compile the plant: MJCF -> MjSpec -> parameters applied -> MjModel.

    ``timestep`` and ``integrator`` ("euler", "implicitfast", "rk4", ...) are
    set on the spec's options before compiling, when given.
    """
    spec = mjcf.load_spec(path)
    mjcf.apply_params(spec, params or mjcf.PlantParams())
    if timestep is not None:
        if not (np.isfinite(timestep) and timestep > 0):
            raise PlantError(f"timestep must be finite and > 0, got {timestep!r}")
        spec.option.timestep = float(timestep)
    if integrator is not None:
        names = {
            "euler": mujoco.mjtIntegrator.mjINT_EULER,
            "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
            "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
            "rk4": mujoco.mjtIntegrator.mjINT_RK4,
        }
        key = str(integrator).lower()
        if key not in names:
            raise PlantError(f"integrator must be one of {sorted(names)}, got {integrator!r}")
        spec.option.integrator = names[key]
    # A diverging simulation must stay diverged (and keep its userdata) so it
    # can be reported, not be silently reset to its initial state by MuJoCo.
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    if nuserdata is not None:
        spec.nuserdata = int(nuserdata)
    try:
        return spec.compile()
    except Exception as exc:  # MuJoCo raises ValueError with its own message
        raise PlantError(f"{path or mjcf.DEFAULT_MJCF}: {exc}") from exc


def warnings_raised(d: mujoco.MjData) -> list[str]:
    """Names of the MuJoCo warnings whose counters are non-zero."""
    out = []
    for i in range(int(mujoco.mjtWarning.mjNWARNING)):
        if d.warning[i].number > 0:
            out.append(mujoco.mjtWarning(i).name)
    return out


@dataclass
class MujocoPlant:
    """A compiled MuJoCo model of the arm and its data."""

    model: mujoco.MjModel
    data: mujoco.MjData = field(init=False)
    site_id: int = field(init=False)

    def __post_init__(self) -> None:
        m = self.model
        if m.nu != m.nv or m.nq != m.nv:
            raise PlantError(
                f"the plant needs one hinge joint and one motor per degree of freedom, "
                f"got nq={m.nq}, nv={m.nv}, nu={m.nu}"
            )
        for a in range(m.nu):
            if m.actuator_ctrllimited[a]:
                raise PlantError(
                    f"actuator {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)!r} is "
                    "ctrllimited: torque limits must be explicit in the experiment, not silent"
                )
            if m.actuator_gear[a, 0] != 1.0:
                raise PlantError("every actuator must have gear 1 (the controller outputs joint torques)")
        self.site_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, mjcf.DEFAULT_SITE)
        if self.site_id < 0:
            raise PlantError(f"the model has no site named {mjcf.DEFAULT_SITE!r}")
        self.data = mujoco.MjData(m)

    @classmethod
    def build(
        cls,
        params: Optional[mjcf.PlantParams] = None,
        path: Optional[str | Path] = None,
        timestep: Optional[float] = None,
        integrator: Optional[str] = None,
        nuserdata: Optional[int] = None,
    ) -> "MujocoPlant":
        """Compile through MjSpec (see :func:`build_plant_model`) and wrap."""
        return cls(build_plant_model(params, path, timestep, integrator, nuserdata))

    @property
    def dof(self) -> int:
        return int(self.model.nv)

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def reset(self, q0: Sequence[float] | np.ndarray, qd0: Sequence[float] | np.ndarray) -> None:
        """Reset time, state, controls and applied forces; set (q0, qd0)."""
        q = np.asarray(q0, dtype=float)
        qd = np.asarray(qd0, dtype=float)
        if q.shape != (self.dof,) or qd.shape != (self.dof,):
            raise PlantError(f"q0 and qd0 must have shape ({self.dof},), got {q.shape} and {qd.shape}")
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            raise PlantError("q0 and qd0 must be finite")
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = q
        self.data.qvel[:] = qd
        mujoco.mj_forward(self.model, self.data)

    def end_effector(self) -> np.ndarray:
        """The end-effector site's world position (from the last kinematics pass)."""
        return self.data.site_xpos[self.site_id].copy()
