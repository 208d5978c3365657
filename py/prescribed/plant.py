"""MuJoCo as the plant.

A :class:`MujocoPlant` is an MJCF model compiled through :class:`mujoco.MjSpec`
(with the uncertainty of :class:`prescribed.mjcf.PlantParams` applied to the
spec), its :class:`mujoco.MjData`, and a reset to a joint state. The
controller never reads anything from it but the measured ``qpos``/``qvel``:
its model is the Rust nominal :class:`prescribed.Arm`.

The controller's torque enters through the motor actuators (``d.ctrl``, gear
1); friction and disturbance enter as ``d.qfrc_applied``. Any MJCF of a
serial arm works: actuators that are not gear-1 torque motors (position
servos, ...) are rebuilt as motors through MjSpec
(:func:`prescribed.actuators.torque_motors`, reported in
:attr:`MujocoPlant.motors`), the file's torque limits (a motor's
``ctrlrange``, an actuator's ``forcerange``, a joint's ``actuatorfrcrange``)
becoming :attr:`MujocoPlant.torque_limit`, which the loop applies when asked
(MuJoCo's own clamps are all off in the compiled model); an end effector
given as a body gets a site ``end_effector`` at its origin; and
:func:`check_kinematics` reports a nominal model whose kinematics differ
from the plant's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence
import warnings

import mujoco
import numpy as np

from . import mjcf
from .actuators import MotorReport, is_torque_motor, torque_motors
from .lock import LockError, LockReport, lock_joints

__all__ = [
    "PlantError",
    "MujocoPlant",
    "arm_spec",
    "build_plant_model",
    "check_kinematics",
    "KinematicsReport",
    "warnings_raised",
]


class PlantError(ValueError):
    """A plant that cannot be built or used as asked."""


def _needs_motors(spec: mujoco.MjSpec) -> bool:
    """True unless every joint already has one gear-1, unlimited torque motor,
    in order, and no joint limits its actuator torque (``actuatorfrcrange``)."""
    m = spec.copy().compile()
    if m.nu != m.njnt or m.jnt_actfrclimited.any():
        return True
    for a in range(m.nu):
        if not (
            is_torque_motor(m, a)
            and m.actuator_trnid[a, 0] == a
            and m.actuator_gear[a, 0] == 1.0
            and not m.actuator_ctrllimited[a]
            and not m.actuator_forcelimited[a]
        ):
            return True
    return False


def _add_end_effector_site(spec: mujoco.MjSpec, end_effector: str) -> None:
    """A site ``end_effector`` at the origin of body ``end_effector`` (if it is not a site)."""
    if spec.site(mjcf.DEFAULT_SITE) is not None:
        if end_effector == mjcf.DEFAULT_SITE:
            return
        raise PlantError(f"end_effector {end_effector!r}: the model already has a site '{mjcf.DEFAULT_SITE}'")
    site = spec.site(end_effector)
    body = spec.body(end_effector)
    if site is not None:
        new = site.parent.add_site(name=mjcf.DEFAULT_SITE, pos=site.pos, quat=site.quat)
    elif body is not None:
        new = body.add_site(name=mjcf.DEFAULT_SITE)
    else:
        raise PlantError(f"end_effector: the model has no site or body named {end_effector!r}")
    new.group = 5  # not drawn by default


def arm_spec(
    path: Optional[str | Path] = None,
    armature: Optional[float] = None,
    joints: Optional[Sequence[str]] = None,
) -> mujoco.MjSpec:
    """The arm's MJCF as an MjSpec: with ``joints`` (the experiment's
    ``[model] joints``) every other joint locked (:func:`prescribed.lock.lock_joints`:
    a gripper's fingers welded at ``qpos0``, with their tendons, actuators,
    equalities and sensors), and ``armature`` (kg m^2, the experiment's
    ``[model] armature``: the motors' rotor inertia, which the controller
    knows) added to every hinge's armature.

    The one starting point of both the controllers' nominal model
    (:meth:`prescribed.Arm.from_mjcf` of its compiled copy, in
    :meth:`prescribed.Experiment.load`) and the plant
    (:meth:`MujocoPlant.build`), so both see the same arm.
    """
    return _arm_spec(path, armature, joints)[0]


def _arm_spec(
    path: Optional[str | Path], armature: Optional[float], joints: Optional[Sequence[str]]
) -> tuple[mujoco.MjSpec, Optional[LockReport]]:
    spec = mjcf.load_spec(path)
    locked = None
    if joints is not None:
        try:
            locked = lock_joints(spec, joints)
        except LockError as exc:
            raise PlantError(f"{path or mjcf.DEFAULT_MJCF}: {exc}") from exc
    if armature is not None:
        a = float(armature)
        if not (np.isfinite(a) and a >= 0.0):
            raise PlantError(f"armature must be finite and >= 0, got {armature!r}")
        for j in spec.joints:
            if j.type == mujoco.mjtJoint.mjJNT_HINGE:
                j.armature = j.armature + a
    return spec, locked


def _build(
    params: Optional[mjcf.PlantParams],
    path: Optional[str | Path],
    timestep: Optional[float],
    integrator: Optional[str],
    nuserdata: Optional[int],
    end_effector: Optional[str],
    armature: Optional[float] = None,
    joints: Optional[Sequence[str]] = None,
) -> tuple[mujoco.MjModel, Optional[MotorReport], mujoco.MjSpec, Optional[LockReport]]:
    spec, locked = _arm_spec(path, armature, joints)
    if end_effector is not None:
        _add_end_effector_site(spec, end_effector)
    report = None
    if _needs_motors(spec):
        try:
            report = torque_motors(spec)
        except ValueError as exc:
            raise PlantError(f"{path or mjcf.DEFAULT_MJCF}: {exc}") from exc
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
        return spec.compile(), report, spec, locked
    except Exception as exc:  # MuJoCo raises ValueError with its own message
        raise PlantError(f"{path or mjcf.DEFAULT_MJCF}: {exc}") from exc


def build_plant_model(
    params: Optional[mjcf.PlantParams] = None,
    path: Optional[str | Path] = None,
    timestep: Optional[float] = None,
    integrator: Optional[str] = None,
    nuserdata: Optional[int] = None,
    end_effector: Optional[str] = None,
    armature: Optional[float] = None,
    joints: Optional[Sequence[str]] = None,
) -> mujoco.MjModel:
    """Compile the plant: MJCF -> MjSpec -> motors -> parameters applied -> MjModel.

    ``timestep`` and ``integrator`` ("euler", "implicitfast", "rk4", ...) are
    set on the spec's options before compiling, when given. Actuators that
    are not one gear-1 unlimited torque motor per joint are rebuilt as such
    (:func:`prescribed.actuators.torque_motors`; :meth:`MujocoPlant.build`
    keeps the report and the torque limits). ``end_effector`` names a body
    (or site) that gets a site ``end_effector`` at its origin. ``armature``
    is added to every hinge and every joint not in ``joints`` locked first
    (:func:`arm_spec`); ``params`` then perturb that arm.
    """
    return _build(params, path, timestep, integrator, nuserdata, end_effector, armature, joints)[0]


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
    #: What the actuators were rebuilt from (None: they were already motors).
    motors: Optional[MotorReport] = None
    #: The MjSpec the model was compiled from (by :meth:`build`; what
    #: ``--write-mjcf`` writes, :func:`prescribed.mjcf.to_xml`).
    spec: Optional[mujoco.MjSpec] = None
    #: The file's joints that were locked, and what hung on them
    #: (:func:`prescribed.lock.lock_joints`; None: ``joints`` not given).
    locked: Optional[LockReport] = None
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
            for flag, what in ((m.actuator_ctrllimited, "ctrllimited"), (m.actuator_forcelimited, "forcelimited")):
                if flag[a]:
                    raise PlantError(
                        f"actuator {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)!r} is "
                        f"{what}: torque limits must be explicit in the experiment, not silent"
                    )
            if m.actuator_gear[a, 0] != 1.0:
                raise PlantError("every actuator must have gear 1 (the controller outputs joint torques)")
        for j in range(m.njnt):
            if m.jnt_actfrclimited[j]:
                raise PlantError(
                    f"joint {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)!r} is actfrclimited "
                    "(actuatorfrcrange): torque limits must be explicit in the experiment, not silent"
                )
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
        end_effector: Optional[str] = None,
        nominal: Optional[Any] = None,
        kinematics: str = "error",
        armature: Optional[float] = None,
        joints: Optional[Sequence[str]] = None,
    ) -> "MujocoPlant":
        """Compile through MjSpec (see :func:`build_plant_model`) and wrap.

        With a ``nominal`` :class:`prescribed.Arm`, its kinematics are
        checked against the plant's (:func:`check_kinematics`, policy
        ``kinematics``: "error", "warn" or "ignore").
        """
        model, report, spec, locked = _build(
            params, path, timestep, integrator, nuserdata, end_effector, armature, joints
        )
        plant = cls(model, report, spec, locked)
        if nominal is not None:
            check_kinematics(nominal, model, policy=kinematics)
        return plant

    @property
    def torque_limit(self) -> np.ndarray:
        """Per-joint torque limits from the file (``inf``: none), N m: a
        motor's ``gear * ctrlrange``, an actuator's ``|gear| * forcerange``,
        a joint's ``actuatorfrcrange``, the tightest of them
        (:attr:`motors` ``.limit_source`` says which).

        For ``LoopConfig.torque_limit`` unless the experiment overrides it.
        """
        if self.motors is None:
            return np.full(self.dof, np.inf)
        return np.array(self.motors.torque_limit, dtype=float)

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


@dataclass(frozen=True)
class KinematicsReport:
    """How far a nominal arm's kinematics are from the plant's.

    Attributes:
        position: largest end-effector distance, metres.
        jacobian: largest position-Jacobian entry difference, metres/rad.
        states: how many configurations were compared.
        tolerance: the bound both were held to.
    """

    position: float
    jacobian: float
    states: int
    tolerance: float

    @property
    def ok(self) -> bool:
        return self.position <= self.tolerance and self.jacobian <= self.tolerance


def check_kinematics(
    arm: Any,
    model: mujoco.MjModel,
    *,
    policy: str = "error",
    tolerance: float = 1e-9,
    states: int = 32,
    seed: int = 0,
) -> KinematicsReport:
    """Compare ``arm``'s end effector and Jacobian with the plant's site ``end_effector``.

    At ``states`` seeded random configurations (uniform in [-pi, pi] per
    joint). A different link length, joint axis or end-effector point
    shows as a position difference well above ``tolerance`` (metres).
    ``policy``: "error" raises :class:`PlantError`, "warn" issues a
    :class:`RuntimeWarning`, "ignore" only returns the report.
    """
    if policy not in ("error", "warn", "ignore"):
        raise PlantError(f"policy must be 'error', 'warn' or 'ignore', got {policy!r}")
    if arm.dof != model.nv:
        raise PlantError(f"the nominal arm has {arm.dof} joints, the plant {model.nv}")
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, mjcf.DEFAULT_SITE)
    if site < 0:
        raise PlantError(f"the plant has no site named {mjcf.DEFAULT_SITE!r}")
    d = mujoco.MjData(model)
    rng = np.random.default_rng(seed)
    dp = dj = 0.0
    jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    for _ in range(states):
        q = rng.uniform(-np.pi, np.pi, model.nv)
        d.qpos[:] = q
        mujoco.mj_kinematics(model, d)
        mujoco.mj_comPos(model, d)
        mujoco.mj_jacSite(model, d, jp, jr, site)
        dp = max(dp, float(np.linalg.norm(arm.end_effector(q) - d.site_xpos[site])))
        dj = max(dj, float(np.max(np.abs(arm.jacobian(q) - jp))))
    report = KinematicsReport(dp, dj, states, tolerance)
    if not report.ok and policy != "ignore":
        msg = (
            f"the nominal model's kinematics differ from the plant's: end effector up to "
            f"{dp:.3g} m apart, Jacobian up to {dj:.3g} (tolerance {tolerance:g}, {states} states); "
            "check link lengths and the end-effector point"
        )
        if policy == "error":
            raise PlantError(msg)
        warnings.warn(msg, RuntimeWarning, stacklevel=2)
    return report
