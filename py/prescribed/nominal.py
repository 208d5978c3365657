"""The controllers' nominal model read from an MJCF: :func:`chain_from_mjcf`.

MuJoCo parses and compiles the file; this module only reads the compiled
:class:`mujoco.MjModel` (body, joint, inertial and site arrays, and the
forward kinematics at ``qpos0``) and hands the links to the Rust
``SerialChain`` through :meth:`prescribed.Arm.from_links`, which validates
them. :meth:`prescribed.Arm.from_mjcf` is the entry point; this function
returns the plain description it builds, for inspection.

Rules (see ``docs/any-arm.md``):

- The chain is the path of bodies from the world to the end effector.
  ``joints=None`` takes every hinge on it; a slide, ball or free joint on it
  is refused with its name. Naming ``joints`` selects hinges on that path
  (in chain order); every other joint is *locked* at ``qpos0``.
- Link ``k``'s frame is the frame of the body carrying joint ``k``, moved to
  the joint's anchor (``jnt_pos``); its fixed rotation in the previous link
  is the composition of the body quaternions between them (including bodies
  without joints), with the joint's ``ref`` (``qpos0``) taken out, so that
  ``q`` is MuJoCo's ``qpos``.
- Every body rides with the nearest link at or above it: jointless bodies
  between joints, and bodies below the last link whose joints are locked
  (a gripper's fingers), are merged into that link's mass, centre of mass
  and inertia tensor (parallel-axis theorem) at ``qpos0``. With
  ``joints=None`` a body with a joint that branches off an earlier link, or
  hangs off the world beside the chain, makes the model not a serial chain.
- ``armature=True`` adds each joint's ``dof_armature`` to ``M(q)``'s
  diagonal. Joint limits, actuator limits and contacts are plant effects the
  controller does not know: they stay out of the nominal model. So are
  damping and friction loss unless asked (``damping=True``,
  ``frictionloss=True``; an experiment's ``[model] nominal_knows``): then
  RNEA adds ``d qd + f sign(qd)``.
- Gravity is ``opt.gravity`` (zero when gravity is disabled).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Optional, Sequence, Union

import mujoco
import numpy as np

from .mjcf import DEFAULT_SITE, MjcfError

__all__ = ["chain_from_mjcf", "load_model"]

Source = Union[str, "os.PathLike[str]", mujoco.MjModel]

_TYPE_NAMES = {
    int(mujoco.mjtJoint.mjJNT_FREE): "free",
    int(mujoco.mjtJoint.mjJNT_BALL): "ball",
    int(mujoco.mjtJoint.mjJNT_SLIDE): "slide",
    int(mujoco.mjtJoint.mjJNT_HINGE): "hinge",
}


def load_model(source: Source) -> tuple[mujoco.MjModel, str]:
    """A compiled model and a description of where it came from."""
    if isinstance(source, mujoco.MjModel):
        return source, "the given MjModel"
    if isinstance(source, (str, os.PathLike)):
        path = Path(source)
        if not path.is_file():
            raise MjcfError(f"MJCF file '{path}' does not exist")
        try:
            return mujoco.MjModel.from_xml_path(str(path)), f"MJCF file '{path}'"
        except Exception as exc:  # MuJoCo's ValueError names the file and line
            raise MjcfError(f"MJCF file '{path}' does not compile: {str(exc).strip()}") from exc
    raise MjcfError(f"source must be a path or a mujoco.MjModel, got {type(source).__name__}")


def _name(m: mujoco.MjModel, obj: mujoco.mjtObj, i: int) -> str:
    return mujoco.mj_id2name(m, obj, i) or f"#{i}"


def _body(m: mujoco.MjModel, i: int) -> str:
    return "world" if i == 0 else _name(m, mujoco.mjtObj.mjOBJ_BODY, i)


def _joint(m: mujoco.MjModel, j: int) -> str:
    return _name(m, mujoco.mjtObj.mjOBJ_JOINT, j)


def _body_joints(m: mujoco.MjModel, b: int) -> list[int]:
    start, num = int(m.body_jntadr[b]), int(m.body_jntnum[b])
    return list(range(start, start + num)) if start >= 0 else []


def _path_to(m: mujoco.MjModel, b: int) -> list[int]:
    """Bodies from the world's first child down to ``b``."""
    path = []
    while b != 0:
        path.append(b)
        b = int(m.body_parentid[b])
    return path[::-1]


def _end_effector(
    m: mujoco.MjModel, d: mujoco.MjData, name: Optional[str], joints: Optional[Sequence[str]], where: str
) -> tuple[int, np.ndarray, str]:
    """(body id, world point at qpos0, description) of the end effector."""
    if name is not None:
        s = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)
        if s >= 0:
            return int(m.site_bodyid[s]), d.site_xpos[s].copy(), f"site '{name}'"
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
        if b > 0:
            return b, d.xpos[b].copy(), f"body '{name}'"
        raise MjcfError(f"end_effector: {where} has no site or body named '{name}'")
    s = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, DEFAULT_SITE)
    if s >= 0:
        return int(m.site_bodyid[s]), d.site_xpos[s].copy(), f"site '{DEFAULT_SITE}'"
    if joints:
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joints[-1])
        if j < 0:
            raise MjcfError(f"joints: {where} has no joint named '{joints[-1]}'")
        b = int(m.jnt_bodyid[j])
        return b, d.xpos[b].copy(), f"body '{_body(m, b)}' (origin)"
    moving = [b for b in range(1, m.nbody) if m.body_jntnum[b] > 0]
    if not moving:
        raise MjcfError(f"{where} has no body with a joint")
    last = moving[-1]
    on_path = set(_path_to(m, last))
    stray = [b for b in moving if b not in on_path]
    if stray:
        raise MjcfError(
            f"{where} is not a serial chain: body '{_body(m, stray[0])}' moves but is not on the path "
            f"from the world to '{_body(m, last)}'; name the end effector (end_effector=...) "
            f"or the arm's joints (joints=[...])"
        )
    return last, d.xpos[last].copy(), f"body '{_body(m, last)}' (origin)"


def _select_joints(
    m: mujoco.MjModel, path: list[int], joints: Optional[Sequence[str]], ee: str, where: str
) -> list[int]:
    on_path = [j for b in path for j in _body_joints(m, b)]
    if joints is None:
        for j in on_path:
            if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                raise MjcfError(
                    f"joint '{_joint(m, j)}' on the chain to the end effector ({ee}) is a "
                    f"{_TYPE_NAMES[int(m.jnt_type[j])]} joint: the nominal model has hinge joints only "
                    f"(name the arm's hinges with joints=[...] to lock the others)"
                )
        chosen = on_path
    else:
        if isinstance(joints, (str, bytes)):
            raise MjcfError(f"joints: expected a list of joint names, got {joints!r}")
        chosen = []
        for name in joints:
            j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, str(name))
            if j < 0:
                raise MjcfError(f"joints: {where} has no joint named '{name}'")
            if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                raise MjcfError(
                    f"joint '{name}' is a {_TYPE_NAMES[int(m.jnt_type[j])]} joint: "
                    "the nominal model has hinge joints only"
                )
            if j not in on_path:
                raise MjcfError(
                    f"joint '{name}' (body '{_body(m, int(m.jnt_bodyid[j]))}') is not on the chain "
                    f"from the world to the end effector ({ee})"
                )
            chosen.append(j)
        if len(set(chosen)) != len(chosen):
            raise MjcfError(f"joints: a joint is named twice in {list(joints)}")
        if chosen != sorted(chosen, key=on_path.index):
            raise MjcfError(f"joints: {list(joints)} are not in chain order (world to end effector)")
    if not chosen:
        raise MjcfError(f"{where} has no hinge joint on the chain to the end effector ({ee})")
    bodies = [int(m.jnt_bodyid[j]) for j in chosen]
    for k in range(1, len(bodies)):
        if bodies[k] == bodies[k - 1]:
            raise MjcfError(
                f"body '{_body(m, bodies[k])}' carries two arm joints ('{_joint(m, chosen[k - 1])}', "
                f"'{_joint(m, chosen[k])}'): put each hinge in its own body"
            )
    return chosen


def _quat_conj_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """conj(a) * b."""
    na = np.zeros(4)
    mujoco.mju_negQuat(na, a)
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, na, b)
    return out


def chain_from_mjcf(
    source: Source,
    *,
    joints: Optional[Sequence[str]] = None,
    end_effector: Optional[str] = None,
    armature: bool = True,
    damping: bool = False,
    frictionloss: bool = False,
) -> dict[str, Any]:
    """The serial chain of ``source`` as plain data for :meth:`prescribed.Arm.from_links`.

    ``damping`` and ``frictionloss`` (off by default: plant effects the
    controller does not know) copy each arm joint's ``dof_damping`` and
    ``dof_frictionloss`` into its link, which RNEA then adds as
    ``d qd + f sign(qd)``.

    Returns a dict with ``name``, ``links`` (one dict per link: ``name``,
    ``origin``, ``quat``, ``axis``, ``mass``, ``com``, ``inertia``,
    ``armature``, and ``damping``, ``frictionloss`` when asked), ``gravity``, ``end_effector`` (the point in the last link's
    frame) and, for the record, ``joints`` (the arm's joint names),
    ``locked`` (the joints locked at ``qpos0``) and ``end_effector_name``.

    Raises:
        MjcfError: the file does not load, a name is unknown, a joint on the
            chain cannot be represented, or the model is not a serial chain;
            the message names the element.
    """
    m, where = load_model(source)
    d = mujoco.MjData(m)
    d.qpos[:] = m.qpos0
    mujoco.mj_kinematics(m, d)

    ee_body, ee_point, ee_desc = _end_effector(m, d, end_effector, joints, where)
    path = _path_to(m, ee_body)
    chosen = _select_joints(m, path, joints, ee_desc, where)
    link_bodies = [int(m.jnt_bodyid[j]) for j in chosen]
    link_of_body = {b: k for k, b in enumerate(link_bodies)}
    n = len(chosen)

    # The link each body rides with: the nearest link body at or above it.
    owner: list[Optional[int]] = [None] * m.nbody
    for b in range(1, m.nbody):  # parents come before children in MuJoCo's order
        parent = int(m.body_parentid[b])
        owner[b] = link_of_body.get(b, owner[parent] if parent != 0 else None)
    arm_joints = set(chosen)
    for b in range(1, m.nbody):
        moving = [j for j in _body_joints(m, b) if j not in arm_joints]
        if not moving or joints is not None:
            continue
        o = owner[b]
        if o is None and b not in path:
            raise MjcfError(
                f"{where} is not a serial chain: body '{_body(m, b)}' (joint '{_joint(m, moving[0])}') "
                f"moves but is not attached to the arm ending at the end effector ({ee_desc})"
            )
        if o is not None and o < n - 1:
            raise MjcfError(
                f"{where} is not a serial chain: body '{_body(m, b)}' (joint '{_joint(m, moving[0])}') "
                f"branches off link '{_body(m, link_bodies[o])}', not off the last link"
            )
    locked = [_joint(m, j) for j in range(m.njnt) if j not in arm_joints]

    # Link frames at qpos0: origin at the joint anchor, orientation the body's.
    anchors = [d.xanchor[j].copy() for j in chosen]
    rots = [d.xmat[b].reshape(3, 3).copy() for b in link_bodies]

    # Mass properties per link, in the link's frame: a link body's own
    # inertial straight from the model (exact), other bodies through their
    # world poses at qpos0.
    parts: list[list[tuple[float, np.ndarray, np.ndarray]]] = [[] for _ in range(n)]
    for b in range(1, m.nbody):
        k = owner[b]
        mb = float(m.body_mass[b])
        if k is None or mb == 0.0:
            continue
        rot_i = np.zeros(9)
        if b == link_bodies[k]:
            c = np.array(m.body_ipos[b], dtype=float) - m.jnt_pos[chosen[k]]
            mujoco.mju_quat2Mat(rot_i, np.asarray(m.body_iquat[b], dtype=float))
            Ri = rot_i.reshape(3, 3)
        else:
            c = rots[k].T @ (d.xipos[b] - anchors[k])
            Ri = rots[k].T @ d.ximat[b].reshape(3, 3)
        parts[k].append((mb, c, Ri @ np.diag(m.body_inertia[b]) @ Ri.T))
    mass = np.zeros(n)
    coms = np.zeros((n, 3))
    inertias = np.zeros((n, 3, 3))
    for k, group in enumerate(parts):
        if not group:
            continue
        mass[k] = sum(mb for mb, _, _ in group)
        coms[k] = group[0][1] if len(group) == 1 else sum(mb * c for mb, c, _ in group) / mass[k]
        for mb, c, ic in group:
            r = c - coms[k]
            inertias[k] += ic + mb * (float(r @ r) * np.eye(3) - np.outer(r, r))
        inertias[k] = 0.5 * (inertias[k] + inertias[k].T)

    links = []
    prev_anchor = np.zeros(3)
    prev_rot = np.eye(3)
    prev_quat = np.array([1.0, 0.0, 0.0, 0.0])
    for k, (j, b) in enumerate(zip(chosen, link_bodies)):
        axis = np.array(m.jnt_axis[j], dtype=float)
        # Fixed rotation in the previous link, with the joint's ref taken out:
        # MuJoCo turns the body by qpos - qpos0, the chain by q.
        ref = float(m.qpos0[m.jnt_qposadr[j]])
        unref = np.zeros(4)
        mujoco.mju_axisAngle2Quat(unref, axis, -ref)
        rel = _quat_conj_mul(prev_quat, d.xquat[b])
        quat = np.zeros(4)
        mujoco.mju_mulQuat(quat, rel, unref)
        R = rots[k]
        origin = prev_rot.T @ (anchors[k] - prev_anchor)
        com, il = coms[k], inertias[k]
        links.append(
            {
                "name": _body(m, b),
                "origin": [float(x) for x in origin],
                "quat": [float(x) for x in quat],
                "axis": [float(x) for x in axis],
                "mass": float(mass[k]),
                "com": [float(x) for x in com],
                "inertia": [float(il[0, 0]), float(il[1, 1]), float(il[2, 2]),
                            float(il[0, 1]), float(il[0, 2]), float(il[1, 2])],
                "armature": float(m.dof_armature[m.jnt_dofadr[j]]) if armature else 0.0,
                **({"damping": float(m.dof_damping[m.jnt_dofadr[j]])} if damping else {}),
                **({"frictionloss": float(m.dof_frictionloss[m.jnt_dofadr[j]])} if frictionloss else {}),
            }
        )
        prev_anchor, prev_rot, prev_quat = anchors[k], R, np.array(d.xquat[b], dtype=float)

    gravity = np.zeros(3)
    if not (int(m.opt.disableflags) & int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)):
        gravity = np.array(m.opt.gravity, dtype=float)
    ee = rots[-1].T @ (ee_point - anchors[-1])
    model_name = bytes(m.names).split(b"\0", 1)[0].decode() if m.names else ""
    return {
        "name": model_name,
        "links": links,
        "gravity": [float(x) for x in gravity],
        "end_effector": [float(x) for x in ee],
        "joints": [_joint(m, j) for j in chosen],
        "locked": locked,
        "end_effector_name": ee_desc,
    }
