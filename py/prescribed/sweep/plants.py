"""A sample's plant, effects and loop: MJCF through MjSpec, valid by construction.

- :func:`plant_params`: the sample's :class:`prescribed.mjcf.PlantParams`
  (mass/inertia scales, COM shift, payload, MJCF damping, armature,
  frictionloss; with ``friction_model = "mujoco"`` the paper's viscous and
  Coulomb friction, times ``friction_scale``, are added to the MJCF joint
  damping and frictionloss instead of being injected);
- :func:`sample_experiment`: the sample's experiment, the sweep's with the
  keys it samples by path set (:mod:`prescribed.sweep.paths`); the loop,
  the injected effects and the controllers come from it;
- :func:`plant_effects`: the injected friction and disturbance
  (:class:`prescribed.PlantEffects`) of the sample's ``[plant]``;
- :func:`loop_options`: the :class:`prescribed.ClosedLoop` keywords of the
  sample's ``[loop]`` (read by the experiment's Rust schema) and its noise seed;
- :func:`build_model`: the compiled plant, through the plant-building path
  of ``run``, :func:`prescribed.plant.build_plant_model` (MjSpec: the arm's
  MJCF with ``[model] armature`` -> end-effector site -> torque motors ->
  parameters -> compile), with the experiment's time step and
  ``nuserdata`` for the in-step controller;
- :func:`sample_mjcf`: the exact MJCF of a sample (``--write-mjcf``), which
  compiles to the same model as :func:`build_model` (:func:`compile_mjcf`
  where the arm has asset files);
- :func:`check_experiment`: the reference checks ``run`` makes;
- :class:`Setup`: the controllers, the experiment's reference (any
  ``[reference]`` kind) and the initial state, for any number of joints.
"""

from __future__ import annotations

import copy
import hashlib
import math
import os
import tomllib
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional

import mujoco
import numpy as np
import tomli_w

from .. import mjcf, robots
from .._core import ENVELOPE_TABLE, Arm, ClosedLoop, Controller, ExperimentConfig, PlantEffects
from ..instep import userdata_size
from ..plant import MujocoPlant, PlantError, build_plant_model
from ..resources import display_path
from .config import SweepConfig
from . import paths
from .sampling import Sample, draw_sample

__all__ = [
    "plant_params",
    "sample_experiment",
    "plant_effects",
    "loop_options",
    "build_model",
    "sample_mjcf",
    "compile_mjcf",
    "check_experiment",
    "plant_path",
    "controllers",
    "Setup",
]


@lru_cache(maxsize=16)
def _materialised(text: str, name: str) -> str:
    """The MJCF text as a file of this process (for workers on other machines)."""
    h = hashlib.sha256(text.encode()).hexdigest()[:16]
    d = Path(tempfile.gettempdir()) / f"prescribed-mjcf-{h}"
    d.mkdir(parents=True, exist_ok=True)
    p = d / name
    if not p.exists() or p.read_text() != text:
        tmp = d / f".{name}.{os.getpid()}.tmp"
        tmp.write_text(text)
        os.replace(tmp, p)
    return str(p)


def plant_path(cfg: SweepConfig) -> str:
    """The MJCF file to compile: the configured one if this machine has it
    with the same content; else, for a ``[model] robot``, that robot's file
    on this machine (:func:`prescribed.robots.mjcf`) if it has the same
    content; else a private copy of the text the sweep carries (enough for
    an MJCF without asset files; a robot's meshes are found only next to
    its file)."""
    candidates = [Path(cfg.mjcf_path)]
    if cfg.robot is not None:
        try:
            candidates.append(robots.mjcf(cfg.robot))
        except robots.RobotsError as exc:
            raise PlantError(f"sweep {cfg.name!r}: robot {cfg.robot!r}: {exc}") from exc
    for p in candidates:
        try:
            if p.is_file() and p.read_text() == cfg.mjcf_text:
                return str(p)
        except OSError:
            pass
    if cfg.robot is not None:
        raise PlantError(
            f"sweep {cfg.name!r}: robot {cfg.robot!r}: this machine's file {candidates[-1]} differs from the "
            "one the sweep was configured with: install the same robot package version on every worker"
        )
    return _materialised(cfg.mjcf_text, Path(cfg.mjcf_path).name)


def _per(v: np.ndarray) -> Any:
    return float(v[0]) if v.size == 1 else tuple(float(x) for x in v)


def plant_params(cfg: SweepConfig, s: Sample) -> mjcf.PlantParams:
    """The sample's PlantParams (nuserdata sized for the sweep's largest delay)."""
    n = cfg.n
    exp = sample_experiment(cfg, s)
    ms = s.get("mass_scale") if "mass_scale" in s.values else np.array([float(exp["model"]["mass_scale"])])
    kw: dict[str, Any] = {"mass_scale": _per(ms)}
    if "inertia_scale" in s.values:
        kw["inertia_scale"] = _per(s.get("inertia_scale"))
    cs = s.get("com_shift")
    if np.any(cs != 0.0):
        rows = np.tile(cs, n) if cs.size == 3 else cs
        kw["com_shift"] = tuple(tuple(float(x) for x in r) for r in rows.reshape(n, 3))
    kw["payload_mass"] = s.scalar("payload_mass")
    damping = np.broadcast_to(s.get("damping"), (n,)).astype(float)
    friction = np.broadcast_to(s.get("frictionloss"), (n,)).astype(float)
    if cfg.friction_model == "mujoco" and cfg.experiment["plant"].get("friction", True):
        fm = cfg.experiment["plant"]["friction_model"]
        fs = float(exp["plant"].get("friction_scale", 1.0))
        damping = damping + fs * np.asarray(fm["viscous"], dtype=float)
        friction = friction + fs * np.asarray(fm["coulomb"], dtype=float)
    kw["damping"] = _per(damping) if np.ptp(damping) else float(damping[0])
    kw["frictionloss"] = _per(friction) if np.ptp(friction) else float(friction[0])
    kw["armature"] = _per(s.get("armature"))
    kw["nuserdata"] = userdata_size(n, cfg.max_delay)
    return mjcf.PlantParams(**kw)


def sample_experiment(cfg: SweepConfig, s: Sample) -> dict[str, Any]:
    """The sample's experiment (a dict): the sweep's, with its design and
    every key it samples by path set to the sample's values."""
    return paths.sample_experiment(cfg.params, cfg.experiment, cfg.design, s.values)


def plant_effects(cfg: SweepConfig, s: Sample, exp: Optional[dict[str, Any]] = None) -> PlantEffects:
    """Injected friction and disturbance of the sample's ``[plant]``
    (``exp``: the sample's experiment, if already made)."""
    plant = (exp if exp is not None else sample_experiment(cfg, s))["plant"]
    return PlantEffects(
        cfg.n,
        friction=bool(plant.get("friction", True)) and cfg.friction_model == "paper",
        disturbance=bool(plant.get("disturbance", True)),
        friction_scale=float(plant.get("friction_scale", 1.0)),
        disturbance_scale=float(plant.get("disturbance_scale", 1.0)),
        frequency_scale=float(plant.get("frequency_scale", 1.0)),
        friction_model=plant["friction_model"],
        disturbance_model=plant["disturbance_model"],
    )


def sample_config(cfg: SweepConfig, s: Sample, exp: Optional[dict[str, Any]] = None) -> ExperimentConfig:
    """The sample's experiment read by the Rust schema."""
    return ExperimentConfig.from_toml_str(tomli_w.dumps(exp if exp is not None else sample_experiment(cfg, s)), cfg.n)


def loop_options(cfg: SweepConfig, s: Sample, config: Optional[ExperimentConfig] = None) -> dict[str, Any]:
    """The ClosedLoop keywords of the sample: its experiment's ``[loop]``
    (none: the ideal loop), as the Rust schema reads it, with the sample's
    noise seed."""
    opts = dict((config if config is not None else sample_config(cfg, s)).loop_options())
    opts["seed"] = int(s.noise_seed)
    return opts


def _plant_kwargs(cfg: SweepConfig, s: Sample) -> dict[str, Any]:
    """The arguments of :meth:`prescribed.plant.MujocoPlant.build` for sample ``s``."""
    return {"params": plant_params(cfg, s), "path": plant_path(cfg), "timestep": cfg.dt,
            "nuserdata": userdata_size(cfg.n, cfg.max_delay), "end_effector": cfg.end_effector,
            "armature": cfg.armature, "joints": cfg.joints}


def build_model(cfg: SweepConfig, s: Sample) -> mujoco.MjModel:
    """The sample's compiled plant: the one plant-building path of ``run``
    (:func:`prescribed.plant.build_plant_model`: ``[model] armature``, the
    end-effector site, the actuators as unlimited torque motors, the
    sample's parameters). The motors' ``ctrlrange`` is not applied (the
    paper's ideal loop); ``torque_limit`` is the loop's explicit limit."""
    return build_plant_model(**_plant_kwargs(cfg, s))


def _comment(text: str) -> str:
    return text.replace("--", "- -")


def sample_mjcf(cfg: SweepConfig, i: int) -> str:
    """The exact MJCF of sample ``i``: the spec :func:`build_model` compiles
    (:attr:`prescribed.plant.MujocoPlant.spec`), preceded by a comment with what
    the MJCF cannot hold (the injected effects and the loop). Asset files
    (a robot's meshes) are named as in the arm's file, relative to its
    folder: :func:`compile_mjcf` compiles the text from anywhere."""
    s = draw_sample(cfg, i)
    spec = MujocoPlant.build(**_plant_kwargs(cfg, s)).spec
    assert spec is not None  # build keeps it
    xml = mjcf.to_xml(spec)
    row = s.row(cfg)
    eff = plant_effects(cfg, s).to_toml().strip().replace("\n", "\n       ")
    loop = loop_options(cfg, s)
    arm = f"prescribed.robots.mjcf({cfg.robot!r})" if cfg.robot is not None else display_path(cfg.mjcf_path)
    head = [
        f"prescribed sweep {cfg.name!r} ({Path(cfg.source).name}), sample {i} of {cfg.samples}, seed {cfg.seed}",
        "sampled parameters: " + ", ".join(f"{k} = {v!r}" for k, v in row.items()),
        f"friction model: {cfg.friction_model}",
        "injected effects (qfrc_applied, not in this file):",
        "       " + eff,
        "loop (not in this file): " + ", ".join(f"{k} = {v!r}" for k, v in loop.items()),
        "rebuild: python -m prescribed sweep CONFIG --write-mjcf " + str(i),
    ]
    if cfg.robot is not None or spec.meshes:
        head.append(f"arm: {arm}; asset files are relative to its folder "
                    "(prescribed.sweep.plants.compile_mjcf(cfg, text) compiles this file from anywhere)")
    return "<!--\n  " + _comment("\n  ".join(head)) + "\n-->\n" + xml


def compile_mjcf(cfg: SweepConfig, text: str) -> mujoco.MjModel:
    """Compile an MJCF text of this sweep (:func:`sample_mjcf`) with its
    asset files resolved against the arm's folder, as MuJoCo resolves
    them for the arm's own file."""
    try:
        spec = mujoco.MjSpec.from_string(text)
        spec.modelfiledir = str(Path(plant_path(cfg)).parent)
        return spec.compile()
    except Exception as exc:  # MuJoCo raises ValueError with its own message
        raise PlantError(f"sweep {cfg.name!r}: the MJCF text does not compile: {str(exc).strip()}") from exc


def check_experiment(cfg: SweepConfig, every: float = 0.01) -> None:
    """What ``run`` refuses before it starts, refused before a sweep starts:
    a reference that leaves a limited joint's range or where the arm
    touches itself (:func:`prescribed.runner.check_reference`, every ``every``
    seconds, on the nominal plant's kinematics, which no sampled parameter
    changes). Raises :class:`prescribed.plant.PlantError`. A nominal arm
    whose kinematics differ from the plant's is reported as a
    :class:`RuntimeWarning` (:func:`prescribed.plant.check_kinematics`)."""
    from ..plant import check_kinematics
    from ..runner import check_reference

    setup = Setup(cfg)
    model = build_plant_model(path=plant_path(cfg), end_effector=cfg.end_effector, armature=cfg.armature,
                              joints=cfg.joints)
    check_kinematics(setup.arm, model, policy="warn")
    k = max(1, int(round(every / cfg.dt)))
    check_reference(model, setup.reference, np.arange(0, setup.steps, k) * float(cfg.dt))


class DesignRefused(ValueError):
    """The experiment's schema refuses to build a controller from what the
    sweep's design tells it for a sample (e.g. ``plant_gain_min`` leaves no
    stable phi at the sample's true control period): the sweep records the
    sample as ``design_refused`` instead of running it."""


class Setup:
    """The experiment's controllers, reference and initial state (built once per shard)."""

    def __init__(self, cfg: SweepConfig) -> None:
        self.cfg = cfg
        self.exp = ExperimentConfig.from_toml_str(cfg.experiment_toml, cfg.n)
        self.arm = Arm.from_toml_str(cfg.arm_toml)
        self.steps = int(round(cfg.duration / cfg.dt)) + 1
        # The experiment's reference (any [reference] kind; without one the
        # paper's path), shared by every simulation of the shard, tabulated on
        # MuJoCo's grid of cfg.steps steps as `run` tabulates it (bit-identical
        # to evaluating it at every step; a Cartesian reference's IK is solved
        # one IK step beyond the duration, not further). kind = "paper" is
        # taken as the IkTrajectory it is (the same IK), so an IkTrajectory
        # or a Reference: Any.
        paper = self.exp.reference_kind == "paper"
        base = self.exp.trajectory(self.arm) if paper else self.exp.reference(self.arm)
        self.reference: Any = base.tabulated(float(cfg.dt), cfg.steps)
        # The disturbance's sines too, when every sample shares one frequency
        # scale (tables are shared by equal ones; one table per sample would
        # cost memory for little).
        self.tabulate_effects = not paths.varies(cfg.params, "plant.frequency_scale")
        self.pp = self.exp.envelope(self.arm)
        self.ctrl: dict[str, Controller] = {c: self.exp.controller(c, self.arm) for c in cfg.controllers}
        run = cfg.experiment["run"]
        q_ref0, _, _ = self.reference.reference(0.0)
        self.q0 = q_ref0 + np.asarray(run["q0_offset"], dtype=float)
        self.qd0 = np.asarray(run["qd0"], dtype=float)
        #: The tables the sweep samples keys of by path.
        self.by_path = {p.name.split(".", 1)[0] for p in cfg.params if p.path_info is not None}
        self._last: Optional[tuple[int, dict[str, Any], ExperimentConfig]] = None

    def _sample(self, s: Sample) -> tuple[dict[str, Any], ExperimentConfig]:
        """The sample's experiment, as a dict and read by the Rust schema
        (kept for the sample's other controllers)."""
        if self._last is None or self._last[0] != s.index:
            exp = sample_experiment(self.cfg, s)
            self._last = (s.index, exp, sample_config(self.cfg, s, exp))
        return self._last[1], self._last[2]

    def controller(self, s: Sample, controller: str, gains: Optional[dict[str, Any]] = None) -> Controller:
        """``controller`` as the sample's experiment builds it
        (``ExperimentConfig.controller``: its table with the keys the sweep
        samples, told what the sweep's design says). With nothing sampled by
        path and nothing told, the shard's. ``gains`` (key -> value) replace
        keys of its table (a tuning candidate's gains), read by the same
        schema. A design the schema refuses for this sample is
        :class:`DesignRefused`."""
        if not self.by_path and self.cfg.design is None and not gains:
            return self.ctrl[controller]
        exp, config = self._sample(s)
        if gains:
            exp = {**exp, controller: {**exp.get(controller, {}), **gains}}
            config = sample_config(self.cfg, s, exp)
        try:
            ctrl: Controller = config.controller(controller, self.arm)
        except ValueError as exc:
            if self.cfg.design is None:
                raise
            raise DesignRefused(f"{controller}: {exc}") from exc
        return ctrl

    def envelope(self, s: Sample) -> Any:
        """The experiment's envelope psi(t) the sample's runs are judged on
        (``ExperimentConfig.envelope``): the shard's, or the sample's when the
        sweep samples keys of its table (``ENVELOPE_TABLE``)."""
        if ENVELOPE_TABLE not in self.by_path:
            return self.pp
        return self._sample(s)[1].envelope(self.arm)

    def loop(self, s: Sample, controller: str, gains: Optional[dict[str, Any]] = None) -> ClosedLoop:
        """The sample's closed loop of ``controller`` (a registered name, or
        a Python controller's label: a fresh copy of its object); ``gains``
        as :meth:`controller`'s."""
        exp, config = self._sample(s)
        effects = plant_effects(self.cfg, s, exp)
        if self.tabulate_effects:
            effects = effects.tabulated(float(self.cfg.dt), self.steps)
        python = dict(self.cfg.python_controllers)
        ctrl = (copy.deepcopy(python[controller]) if controller in python
                else self.controller(s, controller, gains))
        return ClosedLoop(ctrl, self.reference, effects, dt=float(self.cfg.dt), **loop_options(self.cfg, s, config))


def controllers(cfg: SweepConfig) -> tuple[str, ...]:
    return cfg.controllers
