"""Build MuJoCo plants from MJCF through :class:`mujoco.MjSpec`.

The nominal plant is ``models/arm3dof/arm3dof.xml``.  Model uncertainty (the
paper's ``ΔM = 0.3 M``, a payload, joint friction ...) is applied to the
*spec* and the spec is then compiled, so every derived quantity of the
compiled :class:`mujoco.MjModel` (subtree masses, ``body_invweight0``,
``dof_invweight0``, ...) is consistent.  Never edit masses on a compiled
model.

Only ``mujoco`` and ``numpy`` are used here; nothing depends on the Rust
extension.

Typical use::

    from prescribed.mjcf import PlantParams, build_model, paper_uncertain_params
    nominal = build_model()
    perturbed = build_model(paper_uncertain_params())        # 1.3 x M, C, G
    loaded = build_model(PlantParams(payload_mass=2.0, damping=0.5))

The "links" of a model are its moving bodies: the bodies carrying at least
one joint, in depth-first order.  They must form a serial chain (each link's
nearest moving ancestor is the previous link).  Jointless bodies welded below
a link belong to that link and are scaled with it.  Nothing here depends on
the names in the default model except the default payload site
``"end_effector"``.
"""

from __future__ import annotations

import math
import numbers
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence, Union

import mujoco
import numpy as np

from . import resources as _resources

__all__ = [
    "MODELS_DIR",
    "DEFAULT_MJCF",
    "DEFAULT_SITE",
    "MjcfError",
    "PlantParams",
    "load_spec",
    "apply_params",
    "build_model",
    "to_xml",
    "paper_uncertain_params",
    "chain_bodies",
    "chain_joints",
]

#: The shipped ``models/`` folder (see :mod:`prescribed.resources`).
MODELS_DIR: Path = _resources.MODELS_DIR
#: The nominal 3-DOF arm.
DEFAULT_MJCF: Path = MODELS_DIR / "arm3dof" / "arm3dof.xml"
#: Default name of the site where a payload is attached.
DEFAULT_SITE: str = "end_effector"

PathLike = Union[str, "os.PathLike[str]"]


class MjcfError(ValueError):
    """A model file is missing or broken, a name is unknown, or a value is invalid."""


# --------------------------------------------------------------------------
# Parameter validation helpers
# --------------------------------------------------------------------------


def _is_number(x: object) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool)


def _as_float(name: str, x: object) -> float:
    if not _is_number(x):
        raise MjcfError(f"{name}: expected a real number, got {x!r}")
    v = float(x)  # type: ignore[arg-type]
    if not math.isfinite(v):
        raise MjcfError(f"{name}: must be finite, got {v!r}")
    return v


def _check_sign(name: str, v: float, positive: bool) -> float:
    if positive and not v > 0.0:
        raise MjcfError(f"{name}: must be > 0, got {v!r}")
    if not positive and not v >= 0.0:
        raise MjcfError(f"{name}: must be >= 0, got {v!r}")
    return v


def _scalar_or_tuple(name: str, x: object, positive: bool) -> Union[float, tuple[float, ...]]:
    """Normalise a scalar or a 1-D sequence of numbers, checking the sign."""
    if _is_number(x):
        return _check_sign(name, _as_float(name, x), positive)
    if isinstance(x, (str, bytes)) or not hasattr(x, "__iter__"):
        raise MjcfError(f"{name}: expected a number or a sequence of numbers, got {x!r}")
    arr = np.asarray(x, dtype=object)
    if arr.ndim != 1 or arr.size == 0:
        raise MjcfError(f"{name}: expected a non-empty 1-D sequence of numbers, got {x!r}")
    return tuple(
        _check_sign(f"{name}[{i}]", _as_float(f"{name}[{i}]", v), positive) for i, v in enumerate(arr)
    )


def _expand(name: str, value: Union[float, tuple[float, ...]], n: int, what: str) -> list[float]:
    """Broadcast a scalar to n values or check a tuple has length n."""
    if isinstance(value, tuple):
        if len(value) != n:
            raise MjcfError(f"{name}: expected {n} values (one per {what}), got {len(value)}")
        return list(value)
    return [value] * n


@dataclass(frozen=True)
class PlantParams:
    """Deviation of the simulated plant from the MJCF file.

    Every field's default leaves the model as written in the file.  Fields
    given "per link" take one value per moving body (see module docstring) or
    a scalar applied to all; "per joint" fields take one value per joint of
    the chain or a scalar.  Lengths are checked against the model in
    :func:`apply_params`; values are checked here, at construction.

    Attributes:
        mass_scale: factor (> 0) on the mass of each link.  Also the factor on
            the link's inertia tensor about its COM unless ``inertia_scale``
            is given.  The COM does not move.  With one factor ``s`` for all
            links, ``M(q)``, ``C(q, q̇) q̇`` and ``G(q)`` all scale by ``s``.
        inertia_scale: separate factor (> 0) on the inertia tensor about the
            COM; ``None`` means "same as ``mass_scale``".
        com_shift: per-link ``(dx, dy, dz)`` added to the link's COM position,
            in the link (body) frame, metres; the inertia about the COM is
            unchanged.  ``None`` means no shift.
        payload_mass: point mass (kg, >= 0) at ``payload_site``, merged into
            the body the site is rigidly attached to (the last link): mass,
            COM and inertia are updated exactly by the parallel-axis theorem.
            Not scaled by ``mass_scale``.
        payload_site: name of the site where the payload sits (only looked up
            when ``payload_mass > 0``).
        damping: viscous joint damping (N m s/rad, >= 0), per joint or scalar,
            *added* to the linear damping coefficient in the file (0 in the
            nominal arm).  In MuJoCo 4 ``joint.damping`` is a 3-vector
            (linear coefficient, then polynomial terms); only the linear
            coefficient is changed.
        armature: rotor inertia (kg m², >= 0) added to each joint's armature.
        frictionloss: dry friction (N m, >= 0) added to each joint's
            frictionloss (MuJoCo's constraint-based friction).
        nuserdata: size of ``MjData.userdata`` (>= 0); 0 keeps the file's value.
    """

    mass_scale: Union[tuple[float, ...], float] = 1.0
    inertia_scale: Union[tuple[float, ...], float, None] = None
    com_shift: Union[tuple[tuple[float, float, float], ...], None] = None
    payload_mass: float = 0.0
    payload_site: str = DEFAULT_SITE
    damping: Union[tuple[float, ...], float] = 0.0
    armature: Union[tuple[float, ...], float] = 0.0
    frictionloss: Union[tuple[float, ...], float] = 0.0
    nuserdata: int = 0

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Check every field, normalising sequences to tuples of floats.

        Raises:
            MjcfError: with the field name in the message.
        """
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("mass_scale", _scalar_or_tuple("mass_scale", self.mass_scale, positive=True))
        if self.inertia_scale is not None:
            set_("inertia_scale", _scalar_or_tuple("inertia_scale", self.inertia_scale, positive=True))
        if self.com_shift is not None:
            cs = self.com_shift
            if isinstance(cs, (str, bytes)) or not hasattr(cs, "__iter__"):
                raise MjcfError(f"com_shift: expected a sequence of (dx, dy, dz), got {cs!r}")
            rows = []
            for i, row in enumerate(cs):
                if isinstance(row, (str, bytes)) or not hasattr(row, "__iter__"):
                    raise MjcfError(f"com_shift[{i}]: expected (dx, dy, dz), got {row!r}")
                values = tuple(row)
                if len(values) != 3:
                    raise MjcfError(f"com_shift[{i}]: expected 3 values (dx, dy, dz), got {len(values)}")
                rows.append(tuple(_as_float(f"com_shift[{i}][{k}]", v) for k, v in enumerate(values)))
            if not rows:
                raise MjcfError("com_shift: expected one (dx, dy, dz) per link, got an empty sequence")
            set_("com_shift", tuple(rows))
        set_("payload_mass", _check_sign("payload_mass", _as_float("payload_mass", self.payload_mass), False))
        if not isinstance(self.payload_site, str) or not self.payload_site:
            raise MjcfError(f"payload_site: expected a non-empty site name, got {self.payload_site!r}")
        for name in ("damping", "armature", "frictionloss"):
            set_(name, _scalar_or_tuple(name, getattr(self, name), positive=False))
        nu = self.nuserdata
        if isinstance(nu, bool) or not isinstance(nu, numbers.Integral) or nu < 0:
            raise MjcfError(f"nuserdata: expected an integer >= 0, got {nu!r}")
        set_("nuserdata", int(nu))


def paper_uncertain_params() -> PlantParams:
    """The paper's uncertain plant: ``ΔM = 0.3 M, ΔC = 0.3 C, ΔG = 0.3 G``.

    All three follow from scaling every link's mass and inertia by 1.3.
    """
    return PlantParams(mass_scale=1.3)


# --------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------


def _resolve_path(path: PathLike | None) -> Path:
    if path is None:
        return DEFAULT_MJCF
    if not isinstance(path, (str, os.PathLike)):
        raise MjcfError(f"path: expected a file path, got {path!r}")
    return Path(path)


def load_spec(path: PathLike | None = None) -> mujoco.MjSpec:
    """Parse an MJCF file into an :class:`mujoco.MjSpec` (default: the nominal arm).

    Raises:
        MjcfError: the file is missing, not a file, or does not parse (the
            message names the file and repeats MuJoCo's report, which gives
            the line).
    """
    p = _resolve_path(path)
    if not p.exists():
        raise MjcfError(f"path: MJCF file not found: '{p}'")
    if not p.is_file():
        raise MjcfError(f"path: not a file: '{p}'")
    try:
        return mujoco.MjSpec.from_file(str(p))
    except Exception as exc:  # MuJoCo raises ValueError with its parser message
        raise MjcfError(f"cannot load MJCF file '{p}': {str(exc).strip()}") from exc


def _compile(spec: mujoco.MjSpec, what: str) -> mujoco.MjModel:
    try:
        return spec.compile()
    except Exception as exc:
        raise MjcfError(f"{what} does not compile: {str(exc).strip()}") from exc


def _describe(spec: mujoco.MjSpec) -> str:
    name = spec.modelname or "<unnamed>"
    where = f" from '{spec.modelfiledir}'" if spec.modelfiledir else ""
    return f"model '{name}'{where}"


# --------------------------------------------------------------------------
# Chain structure
# --------------------------------------------------------------------------


def _moving_ancestor(body: mujoco.MjsBody | None) -> mujoco.MjsBody | None:
    """Nearest ancestor-or-self carrying a joint (None for static bodies)."""
    b = body
    while b is not None and b.parent is not None:  # the world body has no parent
        if len(b.joints) > 0:
            return b
        b = b.parent
    return None


def chain_bodies(spec: mujoco.MjSpec) -> list[mujoco.MjsBody]:
    """The links: bodies with at least one joint, in depth-first order.

    Raises:
        MjcfError: no moving body, or the moving bodies are not a serial chain.
    """
    moving = [b for b in spec.bodies if b.parent is not None and len(b.joints) > 0]
    if not moving:
        raise MjcfError(f"{_describe(spec)} has no body with a joint")
    for k, b in enumerate(moving):
        anc = _moving_ancestor(b.parent) if b.parent is not None else None
        expected = moving[k - 1] if k > 0 else None
        if anc is not expected:
            raise MjcfError(
                f"{_describe(spec)} is not a serial chain: body '{b.name}' hangs from "
                f"'{anc.name if anc is not None else 'world'}', expected "
                f"'{expected.name if expected is not None else 'world'}'"
            )
    return moving


def chain_joints(spec: mujoco.MjSpec) -> list[mujoco.MjsJoint]:
    """All joints of the chain, link by link, in the order they are declared."""
    return [j for b in chain_bodies(spec) for j in b.joints]


def _link_groups(spec: mujoco.MjSpec, links: list[mujoco.MjsBody]) -> list[list[mujoco.MjsBody]]:
    """For each link, the link body and the jointless bodies welded below it."""
    groups: list[list[mujoco.MjsBody]] = [[] for _ in links]
    for b in spec.bodies:
        if b.parent is None:
            continue
        owner = _moving_ancestor(b)
        for k, link in enumerate(links):
            if owner is link:
                groups[k].append(b)
                break
    return groups


# --------------------------------------------------------------------------
# Applying parameters
# --------------------------------------------------------------------------


def _set_diag_inertial(body: mujoco.MjsBody, mass: float, ipos, iquat, diag) -> None:
    body.explicitinertial = True
    body.mass = float(mass)
    body.ipos = np.asarray(ipos, dtype=float)
    body.iquat = np.asarray(iquat, dtype=float)
    body.ialt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
    body.inertia = np.asarray(diag, dtype=float)
    fi = np.zeros(6)
    fi[0] = np.nan  # "undefined": use iquat + diagonal inertia
    body.fullinertia = fi


def _freeze_inertials(spec: mujoco.MjSpec, probe_spec: mujoco.MjSpec, probe: mujoco.MjModel) -> None:
    """Write the compiled inertials of every body into the spec as explicit ones.

    Needed when inertia comes from geoms or ``settotalmass`` is active: the
    compiler would otherwise recompute (or renormalise) masses and undo the
    scaling.
    """
    for b, pb in zip(spec.bodies, probe_spec.bodies):
        if b.parent is None:
            continue
        i = pb.id
        _set_diag_inertial(b, probe.body_mass[i], probe.body_ipos[i], probe.body_iquat[i], probe.body_inertia[i])
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.settotalmass = -1.0


def _needs_freeze(spec: mujoco.MjSpec) -> bool:
    ifg = spec.compiler.inertiafromgeom
    if spec.compiler.settotalmass > 0:
        return True
    if ifg == mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_TRUE:
        return True
    if ifg == mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_AUTO:
        return any(b.parent is not None and not b.explicitinertial for b in spec.bodies)
    return False


def _has_fullinertia(body: mujoco.MjsBody) -> bool:
    return bool(np.isfinite(body.fullinertia[0]))


def _site_in_body(probe: mujoco.MjModel, site_id: int, body_id: int) -> np.ndarray:
    """Site position in the frame of body ``body_id`` (rigidly attached), from the probe."""
    if probe.site_bodyid[site_id] == body_id:
        return np.array(probe.site_pos[site_id], dtype=float)
    d = mujoco.MjData(probe)
    mujoco.mj_kinematics(probe, d)
    R = d.xmat[body_id].reshape(3, 3)
    return R.T @ (d.site_xpos[site_id] - d.xpos[body_id])


def _skew_inertia(m: float, r: np.ndarray) -> np.ndarray:
    """Inertia of a point mass m at offset r: m (|r|² E - r rᵀ)."""
    return m * (float(r @ r) * np.eye(3) - np.outer(r, r))


def _add_payload(
    spec: mujoco.MjSpec,
    probe_spec: mujoco.MjSpec,
    probe: mujoco.MjModel,
    links: list[mujoco.MjsBody],
    params: PlantParams,
    s_mass: list[float],
    s_inertia: list[float],
    shifts: list[np.ndarray],
) -> None:
    site = spec.site(params.payload_site)
    if site is None:
        raise MjcfError(f"payload_site: no site named '{params.payload_site}' in {_describe(spec)}")
    owner = _moving_ancestor(site.parent) if site.parent is not None else None
    if owner is None or not any(owner is link for link in links):
        raise MjcfError(f"payload_site: site '{params.payload_site}' is not attached to a moving link")
    k = next(i for i, link in enumerate(links) if link is owner)
    # The same body in the probe (specs are copies with identical order).
    idx = next(i for i, b in enumerate(spec.bodies) if b is owner)
    bid = probe_spec.bodies[idx].id
    sid = probe_spec.site(params.payload_site).id
    p = _site_in_body(probe, sid, bid)

    # Link inertial after scaling and COM shift, in the body frame.
    m1 = s_mass[k] * float(probe.body_mass[bid])
    c1 = np.array(probe.body_ipos[bid], dtype=float) + shifts[k]
    flat = np.zeros(9)
    mujoco.mju_quat2Mat(flat, np.asarray(probe.body_iquat[bid], dtype=float))
    R = flat.reshape(3, 3)
    I1 = s_inertia[k] * (R @ np.diag(probe.body_inertia[bid]) @ R.T)

    mp = params.payload_mass
    mt = m1 + mp
    c = (m1 * c1 + mp * p) / mt
    I = I1 + _skew_inertia(m1, c1 - c) + _skew_inertia(mp, p - c)
    I = 0.5 * (I + I.T)
    off = np.array([I[0, 1], I[0, 2], I[1, 2]])
    _set_diag_inertial(owner, mt, c, [1.0, 0.0, 0.0, 0.0], np.diag(I))
    if np.any(off != 0.0):  # not diagonal in the body frame: let MuJoCo diagonalise it
        owner.inertia = np.zeros(3)  # MuJoCo rejects diaginertia and fullinertia together
        owner.fullinertia = np.array([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]])


def apply_params(spec: mujoco.MjSpec, params: PlantParams) -> mujoco.MjSpec:
    """Apply ``params`` to ``spec`` in place and return it.

    The spec is first compiled as a copy (a "probe", with ``fusestatic`` off)
    to validate it and to read compiled inertials and site positions.  If any
    body's inertia would come from its geoms, or ``settotalmass`` is set, all
    inertials are first written into the spec as explicit ones (the compiled
    values) and ``inertiafromgeom`` is set to false, so the compiler cannot
    undo the scaling.

    Raises:
        MjcfError: the spec does not compile or is not a serial chain, a
            per-link/per-joint tuple has the wrong length (the message names
            the parameter), or the payload site is unknown.
        TypeError: ``spec`` is not an MjSpec or ``params`` not a PlantParams.
    """
    if not isinstance(spec, mujoco.MjSpec):
        raise TypeError(f"spec: expected mujoco.MjSpec, got {type(spec).__name__}")
    if not isinstance(params, PlantParams):
        raise TypeError(f"params: expected PlantParams, got {type(params).__name__}")

    links = chain_bodies(spec)
    joints = [j for b in links for j in b.joints]
    n, nj = len(links), len(joints)

    s_mass = _expand("mass_scale", params.mass_scale, n, "link")
    s_inertia = (
        s_mass if params.inertia_scale is None else _expand("inertia_scale", params.inertia_scale, n, "link")
    )
    if params.com_shift is None:
        shifts = [np.zeros(3) for _ in range(n)]
    else:
        if len(params.com_shift) != n:
            raise MjcfError(f"com_shift: expected {n} rows (one per link), got {len(params.com_shift)}")
        shifts = [np.array(r, dtype=float) for r in params.com_shift]
    damping = _expand("damping", params.damping, nj, "joint")
    armature = _expand("armature", params.armature, nj, "joint")
    friction = _expand("frictionloss", params.frictionloss, nj, "joint")

    probe_spec = spec.copy()
    probe_spec.compiler.fusestatic = False  # compiling with fusestatic edits the spec
    probe = _compile(probe_spec, _describe(spec))

    if _needs_freeze(spec):
        _freeze_inertials(spec, probe_spec, probe)

    groups = _link_groups(spec, links)
    for k, group in enumerate(groups):
        for b in group:
            b.mass = s_mass[k] * b.mass
            if _has_fullinertia(b):
                b.fullinertia = s_inertia[k] * np.asarray(b.fullinertia)
            else:
                b.inertia = s_inertia[k] * np.asarray(b.inertia)
        if np.any(shifts[k] != 0.0):
            links[k].ipos = np.asarray(links[k].ipos) + shifts[k]

    if params.payload_mass > 0.0:
        _add_payload(spec, probe_spec, probe, links, params, s_mass, s_inertia, shifts)

    for j, d, a, f in zip(joints, damping, armature, friction):
        if d != 0.0:
            dv = np.array(j.damping, dtype=float).reshape(-1)
            dv[0] += d
            j.damping = dv
        if a != 0.0:
            j.armature = j.armature + a
        if f != 0.0:
            j.frictionloss = j.frictionloss + f

    if params.nuserdata > 0:
        spec.nuserdata = params.nuserdata
    return spec


def build_model(params: PlantParams | None = None, path: PathLike | None = None) -> mujoco.MjModel:
    """Load ``path`` (default: the nominal arm), apply ``params`` and compile.

    Raises:
        MjcfError: see :func:`load_spec` and :func:`apply_params`; compile
            errors name the file.
    """
    if params is None:
        params = PlantParams()
    p = _resolve_path(path)
    spec = load_spec(p)
    try:
        apply_params(spec, params)
    except MjcfError as exc:
        if str(p) in str(exc):
            raise
        raise MjcfError(f"{exc} (file '{p}')") from exc
    return _compile(spec, f"MJCF file '{p}'")


# --------------------------------------------------------------------------
# Saving
# --------------------------------------------------------------------------


def _fmt(values) -> str:
    return " ".join(repr(float(v)) for v in np.atleast_1d(values))


def _write_frame(elem: ET.Element, obj: object) -> None:
    """``pos`` and ``quat`` of a written element at full precision (only for
    a frame given as a quaternion; other orientations, and geoms placed by
    ``fromto``, are written as given)."""
    if getattr(obj, "alt").type != mujoco.mjtOrientation.mjORIENTATION_QUAT:
        return
    fromto = getattr(obj, "fromto", None)
    if fromto is not None and np.all(np.isfinite(fromto)):  # a geom placed by fromto
        return
    for attr, default in (("pos", [0.0, 0.0, 0.0]), ("quat", [1.0, 0.0, 0.0, 0.0])):
        value = np.asarray(getattr(obj, attr), dtype=float)
        try:
            written = np.array(elem.get(attr, " ".join(map(str, default))).split(), dtype=float)
        except ValueError:
            written = np.full(len(default), np.nan)
        if not np.array_equal(written, value):  # only where the writer lost precision
            elem.set(attr, _fmt(value))


def to_xml(spec: mujoco.MjSpec) -> str:
    """The MJCF text of ``spec``, e.g. to save a perturbed plant.

    MuJoCo's writer prints numbers with 6 significant digits; the attributes
    :func:`apply_params` edits (body ``<inertial>`` and joint ``damping``,
    ``armature``, ``frictionloss``) and the frames given as quaternions
    (``pos``, ``quat`` of bodies, geoms, sites, cameras) are rewritten here
    at full (round-trip) precision, so compiling the returned text
    reproduces the plant's inertial, joint and kinematic parameters exactly.

    Raises:
        MjcfError: MuJoCo cannot write the spec.
    """
    if not isinstance(spec, mujoco.MjSpec):
        raise TypeError(f"spec: expected mujoco.MjSpec, got {type(spec).__name__}")
    try:
        text = spec.to_xml()
    except Exception as exc:
        raise MjcfError(f"cannot write {_describe(spec)} as XML: {str(exc).strip()}") from exc
    try:
        root = ET.fromstring(text)
    except ET.ParseError:  # pragma: no cover - MuJoCo's own output
        return text
    world = root.find("worldbody")
    if world is None:
        return text
    elems = list(world.iter("body"))
    bodies = [b for b in spec.bodies if b.parent is not None]
    if len(elems) != len(bodies) or any(e.get("name", "") != b.name for e, b in zip(elems, bodies)):
        raise MjcfError(f"to_xml: cannot match the written bodies of {_describe(spec)} to the spec")
    for e, b in zip(elems, bodies):
        inertial = e.find("inertial")
        if inertial is not None:
            inertial.set("pos", _fmt(b.ipos))
            inertial.set("mass", _fmt(b.mass))
            if _has_fullinertia(b):
                for attr in ("diaginertia", "quat", "axisangle", "xyaxes", "zaxis", "euler"):
                    inertial.attrib.pop(attr, None)
                inertial.set("fullinertia", _fmt(b.fullinertia))
            else:
                inertial.attrib.pop("fullinertia", None)
                inertial.set("diaginertia", _fmt(b.inertia))
                if b.ialt.type == mujoco.mjtOrientation.mjORIENTATION_QUAT:
                    if "quat" in inertial.attrib or not np.array_equal(b.iquat, [1.0, 0.0, 0.0, 0.0]):
                        inertial.set("quat", _fmt(b.iquat))
        jelems = [c for c in e if c.tag in ("joint", "freejoint")]
        if len(jelems) != len(b.joints):
            raise MjcfError(f"to_xml: cannot match the written joints of body '{b.name}' to the spec")
        for je, j in zip(jelems, b.joints):
            if je.tag != "joint":
                continue
            if "damping" in je.attrib:
                k = len(je.get("damping", "").split())
                je.set("damping", _fmt(np.asarray(j.damping).reshape(-1)[: max(k, 1)]))
            for attr in ("armature", "frictionloss"):
                if attr in je.attrib:
                    je.set(attr, _fmt(getattr(j, attr)))
    # Frames: MuJoCo writes a quaternion normalised at 6 digits (a file's
    # "0.924 0 0 -0.383" comes back 1e-7 away); the spec's, at full precision.
    for e, b in [(world, spec.worldbody), *zip(elems, bodies)]:
        if e is not world:
            _write_frame(e, b)
        for tag, objs in (("geom", b.geoms), ("site", b.sites), ("camera", b.cameras)):
            kids = [c for c in e if c.tag == tag]
            if len(kids) != len(objs):
                raise MjcfError(f"to_xml: cannot match the written {tag}s of body '{b.name}' to the spec")
            for c, o in zip(kids, objs):
                _write_frame(c, o)
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"
