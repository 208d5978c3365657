"""Locking the joints that are not the arm's: :func:`lock_joints`.

A robot file as its maker publishes it often carries more than the arm: a
gripper's finger joints (MuJoCo Menagerie's ``franka_emika_panda/panda.xml``
has two slide joints, a tendon that splits one actuator's force between
them and an equality that couples them). The experiment names the arm's
hinges (``[model] joints``); every other joint is *locked*: deleted from
the :class:`mujoco.MjSpec`, so that its body is welded to its parent at the
joint's reference position (``qpos0``), which is where the controllers'
nominal model (:func:`prescribed.nominal.chain_from_mjcf`) merges that
body's mass into the last link. What hangs on a locked joint goes with it:

- a tendon whose path runs through a locked joint;
- an actuator that drives a locked joint or such a tendon;
- an equality constraint between locked joints or such tendons;
- a sensor of a locked joint, tendon or actuator.

Keyframes keep the positions, velocities and controls of what remains.
:func:`prescribed.plant.arm_spec` calls this, so the nominal model and the
plant are built from the same locked spec.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import mujoco
import numpy as np

__all__ = ["LockError", "LockReport", "lock_joints"]


class LockError(ValueError):
    """``joints`` names a joint the file does not have, or names one twice."""


@dataclass(frozen=True)
class LockReport:
    """What :func:`lock_joints` removed, by name (an unnamed element as ``#index``)."""

    joints: tuple[str, ...]
    tendons: tuple[str, ...]
    actuators: tuple[str, ...]
    equalities: tuple[str, ...]
    sensors: tuple[str, ...]

    def __bool__(self) -> bool:
        return bool(self.joints)


def _name(m: mujoco.MjModel, obj: mujoco.mjtObj, i: int) -> str:
    return mujoco.mj_id2name(m, obj, i) or f"#{i}"


def lock_joints(spec: mujoco.MjSpec, keep: Sequence[str]) -> LockReport:
    """Delete every joint of ``spec`` not named in ``keep``, and what hangs on it.

    Raises:
        LockError: ``keep`` is a string, names a joint twice, or names a
            joint the file does not have (the message lists its joints).
    """
    if isinstance(keep, (str, bytes)):
        raise LockError(f"joints: expected a list of joint names, got {keep!r}")
    keep = [str(k) for k in keep]
    m = spec.copy().compile()
    names = [_name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(m.njnt)]
    for k in keep:
        if k not in names:
            raise LockError(f"joints: the file has no joint named {k!r} (its joints: {', '.join(names)})")
    if len(set(keep)) != len(keep):
        raise LockError(f"joints: a joint is named twice in {keep}")
    locked = [j for j in range(m.njnt) if names[j] not in keep]
    if not locked:
        return LockReport((), (), (), (), ())
    locked_set = set(locked)

    # Tendons through a locked joint (the compiled order is the spec's order).
    tendons = set()
    for t in range(m.ntendon):
        adr, num = int(m.tendon_adr[t]), int(m.tendon_num[t])
        for w in range(adr, adr + num):
            if m.wrap_type[w] == mujoco.mjtWrap.mjWRAP_JOINT and int(m.wrap_objid[w]) in locked_set:
                tendons.add(t)
    actuators = set()
    for a in range(m.nu):
        kind, target = int(m.actuator_trntype[a]), int(m.actuator_trnid[a, 0])
        if (kind in (mujoco.mjtTrn.mjTRN_JOINT, mujoco.mjtTrn.mjTRN_JOINTINPARENT) and target in locked_set) or (
            kind == mujoco.mjtTrn.mjTRN_TENDON and target in tendons
        ):
            actuators.add(a)
    equalities = set()
    for e in range(m.neq):
        kind, ids = int(m.eq_type[e]), (int(m.eq_obj1id[e]), int(m.eq_obj2id[e]))
        if (kind == mujoco.mjtEq.mjEQ_JOINT and any(i in locked_set for i in ids)) or (
            kind == mujoco.mjtEq.mjEQ_TENDON and any(i in tendons for i in ids)
        ):
            equalities.add(e)
    sensors = set()
    for s in range(m.nsensor):
        obj, i = int(m.sensor_objtype[s]), int(m.sensor_objid[s])
        if (
            (obj == mujoco.mjtObj.mjOBJ_JOINT and i in locked_set)
            or (obj == mujoco.mjtObj.mjOBJ_TENDON and i in tendons)
            or (obj == mujoco.mjtObj.mjOBJ_ACTUATOR and i in actuators)
        ):
            sensors.add(s)

    # Keyframes: the entries of what remains.
    qpos = [a for j in range(m.njnt) if j not in locked_set
            for a in range(int(m.jnt_qposadr[j]), int(m.jnt_qposadr[j]) + _nq(m, j))]
    qvel = [a for j in range(m.njnt) if j not in locked_set
            for a in range(int(m.jnt_dofadr[j]), int(m.jnt_dofadr[j]) + _nv(m, j))]
    ctrl = [a for a in range(m.nu) if a not in actuators]
    acts = [k for a in range(m.nu) if a not in actuators
            for k in range(int(m.actuator_actadr[a]), int(m.actuator_actadr[a]) + int(m.actuator_actnum[a]))
            if m.actuator_actadr[a] >= 0]
    for row, key in enumerate(spec.keys):
        key.qpos = np.asarray(m.key_qpos[row])[qpos].tolist()
        key.qvel = np.asarray(m.key_qvel[row])[qvel].tolist()
        key.ctrl = np.asarray(m.key_ctrl[row])[ctrl].tolist()
        key.act = np.asarray(m.key_act[row])[acts].tolist()

    report = LockReport(
        joints=tuple(names[j] for j in locked),
        tendons=tuple(_name(m, mujoco.mjtObj.mjOBJ_TENDON, t) for t in sorted(tendons)),
        actuators=tuple(_name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in sorted(actuators)),
        equalities=tuple(_name(m, mujoco.mjtObj.mjOBJ_EQUALITY, e) for e in sorted(equalities)),
        sensors=tuple(_name(m, mujoco.mjtObj.mjOBJ_SENSOR, s) for s in sorted(sensors)),
    )
    # The elements by name (an unnamed one by its position in the spec's list,
    # which for a parsed file is the compiled order); all found before any goes.
    def find(items, finder, obj, i):  # noqa: ANN001, ANN202
        name = mujoco.mj_id2name(m, obj, i)
        return finder(name) if name else list(items)[i]

    doomed = (
        [find(spec.sensors, spec.sensor, mujoco.mjtObj.mjOBJ_SENSOR, s) for s in sorted(sensors)]
        + [find(spec.equalities, spec.equality, mujoco.mjtObj.mjOBJ_EQUALITY, e) for e in sorted(equalities)]
        + [find(spec.actuators, spec.actuator, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in sorted(actuators)]
        + [find(spec.tendons, spec.tendon, mujoco.mjtObj.mjOBJ_TENDON, t) for t in sorted(tendons)]
        + [find(spec.joints, spec.joint, mujoco.mjtObj.mjOBJ_JOINT, j) for j in locked]
    )
    for element in doomed:
        spec.delete(element)
    return report


def _nq(m: mujoco.MjModel, j: int) -> int:
    return {0: 7, 1: 4}.get(int(m.jnt_type[j]), 1)  # free, ball, else slide/hinge


def _nv(m: mujoco.MjModel, j: int) -> int:
    return {0: 6, 1: 3}.get(int(m.jnt_type[j]), 1)
