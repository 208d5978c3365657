"""One experiment file, read one way by every command.

``Experiment.load(name_or_path)`` reads an experiment file (a path, or the
name of a shipped one: ``"paper"``, ``"panda"``, ...), validates it in Rust
(:class:`prescribed.ExperimentConfig`: one serde schema, errors naming the
file, line and key) and resolves everything a run is built from, through one
path:

- ``[model]``: the plant's MJCF (``robot`` or ``mjcf``), its ``end_effector``
  (a site or body), its ``joints`` (every other joint locked in nominal
  model and plant alike), ``armature`` and ``mass_scale``, and the
  controllers' nominal arm (``nominal``, else read from the same MJCF;
  ``nominal_knows = ["damping", "frictionloss"]`` makes it know the file's
  joint damping and friction loss, plant effects only by default);
- ``[run]``, ``[plant]``, ``[reference]``: horizon and initial state, the
  injected friction and disturbance, the reference;
- ``[loop]``: the true loop the plant runs with (noise, encoder, estimated
  q', delay, control period, torque and rate limits; ``torque_limit =
  "model"`` takes the robot file's own limits). Left out: the ideal loop;
- ``[design]``: what the controllers are told (the same keys, and
  ``plant_gain_min``). Never filled from ``[loop]``: ``design = "loop"``
  says so explicitly;
- one table per controller.

``reproduce``, ``run``, ``compare``, ``render``, ``view`` and ``bench`` build
their arm, plant, reference, effects, loop and controllers here.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import numpy as np

from . import mjcf, robots
from ._core import ENVELOPE_TABLE, Arm, ClosedLoop, ExperimentConfig, PlantEffects
from .instep import userdata_size
from .plant import MujocoPlant, PlantError, arm_spec
from .resources import CONFIGS_DIR, ResourceError, display_path, find_config, resolve_relative

__all__ = ["Experiment", "ExperimentError", "DEFAULT_EXPERIMENT"]

#: The paper's experiment (``reproduce``'s).
DEFAULT_EXPERIMENT = CONFIGS_DIR / "paper.toml"


class ExperimentError(PlantError):
    """An experiment file that cannot be resolved (its arm, end effector or
    limits); a ``ValueError``. What the Rust schema refuses is a
    :class:`prescribed.ConfigError` or :class:`prescribed.ParameterError`
    naming the file, line and key."""


@dataclass
class Experiment:
    """An experiment file, resolved: what every command runs."""

    #: The file read.
    path: Path
    #: The configuration, validated for the arm's joints, with ``torque_limit
    #: = "model"`` replaced by the plant file's limits.
    cfg: ExperimentConfig
    #: ``cfg`` as a dict (every default spelled out, as written beside results).
    cfg_dict: dict[str, Any]
    #: The controllers' nominal model.
    arm: Arm
    #: The plant's MJCF.
    mjcf_path: Path
    #: The end effector the plant gets a site ``end_effector`` on (``None``:
    #: the file has that site).
    end_effector: Optional[str]
    #: A short name of the arm (the robot's name, the MJCF's stem).
    label: str
    #: ``[model] robot``, if given.
    robot: Optional[str] = None
    #: ``[model] nominal``, resolved, if given.
    nominal_path: Optional[Path] = None
    #: The plant file's torque limits per joint (``inf``: none), N m.
    model_limits: Optional[np.ndarray] = None

    # ----- loading -------------------------------------------------------

    @classmethod
    def load(cls, name_or_path: Optional[str | Path] = None, *, duration: Optional[float] = None) -> "Experiment":
        """Reads ``name_or_path`` (a file, or a shipped experiment's name;
        ``None``: the paper's). ``duration`` overrides ``run.duration``
        (short checks)."""
        try:
            path = DEFAULT_EXPERIMENT if name_or_path is None else find_config(name_or_path)
        except ResourceError as exc:
            raise ExperimentError(str(exc)) from None
        base = path.resolve().parent
        try:
            with open(path, "rb") as f:
                model = tomllib.load(f).get("model", {})
        except OSError as exc:
            raise ExperimentError(f"{path}: {exc}") from exc
        except tomllib.TOMLDecodeError:
            # The Rust schema reports it with its line and column.
            ExperimentConfig.from_toml(path)
            raise
        if not isinstance(model, dict):
            model = {}
        robot, mjcf_key = model.get("robot"), model.get("mjcf")
        if robot is not None and mjcf_key is not None:
            raise ExperimentError(f"{_at(path, 'model.robot')}: [model] gives both robot and mjcf; give one")
        ee = model.get("end_effector")
        if robot is not None:
            try:
                mjcf_path, label = robots.mjcf(robot), str(robot)
            except robots.RobotsError as exc:
                raise ExperimentError(f"{_at(path, 'model.robot')}: {exc}") from exc
            ee = ee if ee is not None else robots.robot(robot).end_effector
        elif mjcf_key is not None:
            mjcf_path = resolve_relative(str(mjcf_key), base)
            label = mjcf_path.stem
        else:
            mjcf_path, label = mjcf.DEFAULT_MJCF, "arm3dof"
        if not Path(mjcf_path).is_file():
            raise ExperimentError(f"{_at(path, 'model.mjcf')}: no file {mjcf_path}")
        nominal = model.get("nominal")
        nominal_path = resolve_relative(str(nominal), base) if nominal else None
        armature = model.get("armature")
        joints = model.get("joints")
        try:
            spec_model = arm_spec(Path(mjcf_path), armature, joints).compile()
        except PlantError as exc:
            raise ExperimentError(f"{_at(path, 'model.joints' if joints is not None else 'model')}: {exc}") from exc
        if ee is not None and not _names_frame(spec_model, str(ee)):
            raise ExperimentError(
                f"{_at(path, 'model.end_effector')}: end_effector = {ee!r}: {display_path(mjcf_path)} "
                f"has no site or body of that name" + _frames_hint(spec_model))
        # The Rust schema checks the key below (its line and its values);
        # here it only says which effects the nominal model reads.
        knows = model.get("nominal_knows")
        knows = [str(k) for k in knows] if isinstance(knows, list) else []
        if nominal_path is not None:
            arm = Arm.from_toml(nominal_path)
        elif mjcf_path == mjcf.DEFAULT_MJCF and ee is None and joints is None and armature is None and not knows:
            arm = Arm.default()
        else:
            try:
                arm = Arm.from_mjcf(spec_model, joints=joints, end_effector=ee,
                                    damping="damping" in knows, frictionloss="frictionloss" in knows)
            except ValueError as exc:
                raise ExperimentError(f"{_at(path, 'model.joints' if joints is not None else 'model')}: {exc}") from exc
        cfg = _config_with_keyframes(path, spec_model, Path(mjcf_path), joints, arm.dof)
        if duration is not None:
            if not (math.isfinite(duration) and duration > 0):
                raise ExperimentError(f"duration must be finite and > 0, got {duration!r}")
            cfg = cfg.with_duration(float(duration), arm.dof)
        limits = None
        if cfg.needs_model_limits:
            limits = cls._file_limits(mjcf_path, ee, armature, joints)
            try:
                cfg = cfg.with_model_limits([float(x) for x in limits])
            except ValueError as exc:
                key = "design.torque_limit" if "design.torque_limit" in str(exc) else "loop.torque_limit"
                raise type(exc)(f"{_at(path, key)}: {exc}") from None
        exp = cls(path, cfg, tomllib.loads(cfg.to_toml(resolved=True, dof=arm.dof)), arm, Path(mjcf_path),
                  None if ee is None else str(ee), label, robot=None if robot is None else str(robot),
                  nominal_path=nominal_path, model_limits=limits)
        return exp

    @staticmethod
    def _file_limits(path: Path, ee: Optional[str], armature: Optional[float], joints: Any) -> np.ndarray:
        plant = MujocoPlant.build(None, path, end_effector=ee, armature=armature, joints=joints)
        return plant.torque_limit

    # ----- what a run is built of ----------------------------------------

    @property
    def dt(self) -> float:
        return float(self.cfg_dict["run"]["dt"])

    @property
    def steps(self) -> int:
        return int(self.cfg.steps)

    @property
    def duration(self) -> float:
        return float(self.cfg_dict["run"]["duration"])

    @property
    def transient(self) -> float:
        return float(self.cfg_dict["run"]["transient"])

    @property
    def mass_scale(self) -> float:
        return float(self.cfg_dict["model"]["mass_scale"])

    @property
    def armature(self) -> Optional[float]:
        a = self.cfg_dict["model"].get("armature")
        return None if a is None else float(a)

    @property
    def joints(self) -> Optional[list[str]]:
        """``[model] joints``: the arm's hinges (every other joint locked), if given."""
        j = self.cfg_dict["model"].get("joints")
        return None if j is None else [str(x) for x in j]

    def plant(self, params: Optional[mjcf.PlantParams] = None, *, kinematics: str = "warn") -> MujocoPlant:
        """The plant: the MJCF through :meth:`MujocoPlant.build` (``[model]``
        armature, a site ``end_effector``, the actuators as unlimited torque
        motors, the run's time step, userdata for the in-step loop); every
        link's mass and inertia times ``model.mass_scale`` unless ``params``
        says otherwise. A nominal arm whose kinematics differ from the
        plant's is reported (``kinematics``: "warn", "error", "ignore")."""
        if params is None:
            params = mjcf.PlantParams(mass_scale=self.mass_scale)
        nud = userdata_size(self.arm.dof, int(self.cfg_dict["loop"]["delay_steps"]))
        return MujocoPlant.build(params, self.mjcf_path, timestep=self.dt, nuserdata=nud,
                                 end_effector=self.end_effector, armature=self.armature,
                                 joints=self.joints, nominal=self.arm, kinematics=kinematics)

    def reference(self) -> Any:
        """The ``[reference]``, tabulated on the run's time grid."""
        if self.cfg.reference_kind == "paper":
            # The eq. 27 path through the elbow arm's IK: one IK a step.
            return self.cfg.trajectory(self.arm).tabulated(self.dt, self.steps)
        return self.cfg.reference(self.arm).tabulated(self.dt, self.steps)

    def effects(self) -> PlantEffects:
        """The injected friction and disturbance, tabulated on the grid."""
        return self.cfg.plant_effects(self.arm.dof).tabulated(self.dt, self.steps)

    def initial_state(self, reference: Any) -> tuple[np.ndarray, np.ndarray]:
        """(q(0), q'(0)): q_d(0) + ``run.q0_offset``, ``run.qd0``."""
        q_ref0, _, _ = reference.reference(0.0)
        run = self.cfg_dict["run"]
        return q_ref0 + np.asarray(run["q0_offset"], dtype=float), np.asarray(run["qd0"], dtype=float)

    def loop_options(self) -> dict[str, Any]:
        """``[loop]`` as :class:`prescribed.ClosedLoop` keywords (the truth)."""
        return dict(self.cfg.loop_options())

    def controller(self, name: str) -> Any:
        """Registered controller ``name`` with its table (or defaults), told
        what ``[design]`` states."""
        return self.cfg.controller(name, self.arm)

    def envelope(self) -> Any:
        """The experiment's prescribed performance psi(t) (eq. 13) on its
        arm, by which every run is judged whatever its controller: the
        controller of its ``ENVELOPE_TABLE`` (Table I's PP-ITSMC)."""
        return self.cfg.envelope(self.arm)

    @property
    def psi_inf(self) -> np.ndarray:
        """psi_inf of :meth:`envelope`, as the experiment file states it (a
        number or one per joint)."""
        return envelope_psi_inf(self.cfg_dict)

    def closed_loop(self, controller: Any, reference: Any, effects: PlantEffects) -> ClosedLoop:
        """``controller`` in the true loop of ``[loop]``."""
        return ClosedLoop(controller, reference, effects, dt=self.dt, **self.loop_options())

    def source(self) -> str:
        """How result files name the plant's MJCF, the same on every machine."""
        if self.robot is not None:
            return f"prescribed.robots.mjcf({self.robot!r})"
        return display_path(self.mjcf_path)

    def to_toml(self) -> str:
        """The configuration with every default spelled out, ``[loop]`` and
        ``[design]`` included (as written beside results)."""
        return str(self.cfg.to_toml(resolved=True, dof=self.arm.dof))

    def __repr__(self) -> str:
        return f"Experiment({display_path(self.path)!r}, arm={self.label!r}, dof={self.arm.dof})"


#: ``[reference]`` keys that take a joint posture: a keyframe's name there
#: stands for that keyframe's ``qpos`` (``points`` takes one per waypoint).
_POSTURE_KEYS = ("q_init", "posture", "offset", "points")


def envelope_psi_inf(experiment: dict[str, Any]) -> np.ndarray:
    """psi_inf of the envelope of ``experiment`` (a resolved experiment as a
    dict), as the file states it (a number or one per joint)."""
    return np.asarray(experiment[ENVELOPE_TABLE]["psi_inf"], dtype=float)


def _config_with_keyframes(path: Path, model: Any, mjcf_path: Path, joints: Any, dof: int) -> ExperimentConfig:
    """``path`` validated in Rust for ``dof`` joints, a keyframe's name in a
    ``[reference]`` posture key (``q_init = "home"``, ``offset``,
    ``posture``, a ``points`` entry) first replaced by that keyframe's
    ``qpos`` of the arm's joints (``[model] joints``, else every joint).

    The text is edited in place by tomlkit (the same lines), so the Rust
    schema's errors still name the file, the line and the key."""
    import mujoco
    import tomlkit

    doc = tomlkit.parse(path.read_text())
    ref: Any = doc.get("reference")
    if not (hasattr(ref, "get") and any(isinstance(ref.get(k), (str, list)) for k in _POSTURE_KEYS)):
        return ExperimentConfig.from_toml(path, dof=dof)
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_KEY, k) for k in range(model.nkey)]

    def qpos(name: str, key: str) -> list[float]:
        if name not in names:
            known = ", ".join(n for n in names if n) or "none"
            raise ExperimentError(f"{_at(path, key)}: {display_path(mjcf_path)} has no keyframe named "
                                  f"{name!r} (its keyframes: {known})")
        row = model.key_qpos[names.index(name)]
        if joints is None:
            if model.nq != dof:
                raise ExperimentError(f"{_at(path, key)}: keyframe {name!r} has {model.nq} positions, the arm "
                                      f"{dof} joints; name the arm's joints ([model] joints)")
            return [float(x) for x in row]
        adr = [model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, str(j))] for j in joints]
        return [float(row[a]) for a in adr]

    changed = False
    for k in _POSTURE_KEYS:
        v = ref.get(k)
        if isinstance(v, str):
            ref[k], changed = qpos(str(v), f"reference.{k}"), True
        elif k == "points" and isinstance(v, list):
            for i, p in enumerate(v):
                if isinstance(p, str):
                    v[i], changed = qpos(str(p), "reference.points"), True
    if not changed:
        return ExperimentConfig.from_toml(path, dof=dof)
    try:
        return ExperimentConfig.from_toml_str(tomlkit.dumps(doc), dof=dof)
    except ValueError as exc:  # the Rust schema's error, for the file it came from
        raise type(exc)(str(exc).replace("<string>", str(path))) from None


def _at(path: Path, key: str) -> str:
    """``file, line N, key`` of ``key`` in the experiment file ``path``."""
    from ._core import locate_key

    line = locate_key(path.read_text(), key)
    return f"{path}, line {line}, key `{key}`" if line is not None else f"{path}, key `{key}`"


def _names_frame(model: Any, name: str) -> bool:
    import mujoco

    return (mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name) >= 0
            or mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name) >= 0)


def _frames_hint(model: Any) -> str:
    import mujoco

    sites = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SITE, i) for i in range(model.nsite)]
    sites = [s for s in sites if s]
    return f" (its sites: {', '.join(sites)})" if sites else ""
