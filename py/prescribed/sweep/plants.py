"""A sample's plant, effects and loop: MJCF through MjSpec, valid by construction.

- :func:`plant_params`: the sample's :class:`prescribed.mjcf.PlantParams`
  (mass/inertia scales, COM shift, payload, MJCF damping, armature,
  frictionloss; with ``friction_model = "mujoco"`` the paper's viscous and
  Coulomb friction, times ``friction_scale``, are added to the MJCF joint
  damping and frictionloss instead of being injected);
- :func:`plant_effects`: the injected friction and disturbance
  (:class:`prescribed.PlantEffects`) with the sample's scales;
- :func:`loop_options`: the :class:`prescribed.ClosedLoop` keywords (noise,
  delay, torque limit, control period, noise seed, encoder, q' estimator);
- :func:`robust_keys`: the keys of ``pp_itsmc_robust``'s table a sample sets
  (cap, compensator, model-error bound, ablation); what it is told of the
  loop comes from the sweep's ``design`` (:meth:`Setup.told`);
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
from .._core import Arm, ClosedLoop, Controller, ExperimentConfig, PlantEffects
from ..instep import userdata_size
from ..plant import MujocoPlant, PlantError, build_plant_model
from ..resources import display_path
from .config import SweepConfig
from .sampling import Sample, draw_sample

__all__ = [
    "plant_params",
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
    kw: dict[str, Any] = {"mass_scale": _per(s.get("mass_scale"))}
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
        fs = s.scalar("friction_scale")
        damping = damping + fs * np.asarray(fm["viscous"], dtype=float)
        friction = friction + fs * np.asarray(fm["coulomb"], dtype=float)
    kw["damping"] = _per(damping) if np.ptp(damping) else float(damping[0])
    kw["frictionloss"] = _per(friction) if np.ptp(friction) else float(friction[0])
    kw["armature"] = _per(s.get("armature"))
    kw["nuserdata"] = userdata_size(n, cfg.max_delay)
    return mjcf.PlantParams(**kw)


def plant_effects(cfg: SweepConfig, s: Sample) -> PlantEffects:
    """Injected friction and disturbance with the sample's scales."""
    plant = cfg.experiment["plant"]
    return PlantEffects(
        cfg.n,
        friction=bool(plant.get("friction", True)) and cfg.friction_model == "paper",
        disturbance=bool(plant.get("disturbance", True)),
        friction_scale=s.scalar("friction_scale"),
        disturbance_scale=s.scalar("disturbance_scale"),
        frequency_scale=s.scalar("frequency_scale"),
        friction_model=plant["friction_model"],
        disturbance_model=plant["disturbance_model"],
    )


def loop_options(cfg: SweepConfig, s: Sample) -> dict[str, Any]:
    """The ClosedLoop keywords of the sample: the experiment's ``[loop]``
    (:attr:`SweepConfig.loop_base`; none: the ideal loop), each named loop
    parameter the sample has set over it, and the sample's noise seed."""
    kw: dict[str, Any] = dict(cfg.loop_base)
    has = s.values.__contains__
    for name in ("noise_q", "noise_qd"):
        if has(name):
            kw[name] = s.scalar(name)
    for name in ("delay_steps", "control_period"):
        if has(name):
            kw[name] = int(s.scalar(name))
    kw["seed"] = int(s.noise_seed)
    if has("torque_limit"):
        lim = s.scalar("torque_limit")
        if math.isfinite(lim):
            kw["torque_limit"] = lim
        else:
            kw.pop("torque_limit", None)
    if has("encoder_bits"):
        bits = int(s.scalar("encoder_bits"))
        if bits > 0:
            kw["encoder_counts"] = 2**bits
        else:
            kw.pop("encoder_counts", None)
    if has("qd_estimator"):
        est = int(s.scalar("qd_estimator"))
        if est:
            kw["qd_estimator"] = QD_ESTIMATORS[est]
        else:
            kw.pop("qd_estimator", None)
    return kw


#: ``qd_estimator`` codes of a sweep.
QD_ESTIMATORS = ("measured", "difference", "levant")

#: ``robust_ablation`` codes: one fix changed from its default, as PpItsmcRobust
#: keywords (4 adds conditional integration, off by default; the others
#: switch a fix off; 7 leaves the delay to the compensator's alignment; 8
#: drops the phi floor of a plant_gain_min the sweep gives).
ABLATIONS: tuple[dict[str, Any], ...] = (
    {},
    {"leakage": 0.0},
    {"phi_cap": 0.0},
    {"dead_band_z": 0.0},
    {"anti_windup": True},
    {"zero_initial_surface": False},
    {"widen_recovery": 0.0},
    {"delay_prediction": 0},
    {"plant_gain_min": 1.0},
)


def robust_keys(cfg: SweepConfig, s: Sample) -> dict[str, Any]:
    """The keys of ``pp_itsmc_robust``'s table the sample sets through the
    sweep's named parameters (``compensator_omega``, ``phi_cap``,
    ``plant_gain_min``, ``robust_ablation``). What it is told of the loop is
    not here: the sweep's ``design`` says it (``design = "loop"``: each
    sample's true loop; a ``[design]`` table: one frozen design), and
    :meth:`prescribed.ExperimentConfig.controller` tells it, the one
    implementation of telling (``Design::tell``, ``src/design.rs``)."""
    kw: dict[str, Any] = {}
    if "compensator_omega" in s.values:
        kw["widen_recovery"] = s.scalar("compensator_omega")
    if "phi_cap" in s.values:
        kw["phi_cap"] = s.scalar("phi_cap")
    if "plant_gain_min" in s.values:
        kw["plant_gain_min"] = s.scalar("plant_gain_min")
    kw.update(ABLATIONS[int(s.scalar("robust_ablation"))])
    return kw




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
        self.tabulate_effects = not cfg.param("frequency_scale").varied
        self.pp = self.exp.pp_itsmc(self.arm)
        self.ctrl: dict[str, Controller] = {c: self.exp.controller(c, self.arm) for c in cfg.controllers}
        run = cfg.experiment["run"]
        q_ref0, _, _ = self.reference.reference(0.0)
        self.q0 = q_ref0 + np.asarray(run["q0_offset"], dtype=float)
        self.qd0 = np.asarray(run["qd0"], dtype=float)

    def _experiment_dict(self, s: Sample) -> dict[str, Any]:
        """The sweep's experiment with the keys it samples by path set to the sample's values."""
        exp = {k: (dict(v) if isinstance(v, dict) else v) for k, v in self.cfg.experiment.items()}
        for p in self.cfg.params:
            if p.path_info is not None:
                table, key = p.name.split(".", 1)
                v = s.scalar(p.name)
                exp[table][key] = int(v) if p.info.integer else v
        return exp

    def experiment(self, s: Sample) -> Optional[ExperimentConfig]:
        """The sample's experiment: the sweep's, with the keys it samples by
        path set to the sample's values (None: it samples none)."""
        if not any(p.path_info is not None for p in self.cfg.params):
            return None
        return ExperimentConfig.from_toml_str(tomli_w.dumps(self._experiment_dict(s)), self.cfg.n)

    def told(self, s: Sample, controller: str, opts: dict[str, Any]) -> Controller:
        """``controller`` as the sample's experiment builds it when its
        ``[loop]`` is the sample's true loop and its ``design`` the sweep's:
        told what the design says, through ``ExperimentConfig.controller``.
        ``pp_itsmc_robust``'s table is PP-ITSMC's gains and the keys the
        sample sets (:func:`robust_keys`); its own keys win over telling."""
        exp = self._experiment_dict(s)
        exp["loop"] = {k: v for k, v in opts.items() if k != "seed"}
        exp["design"] = self.cfg.design
        if controller == "pp_itsmc_robust":
            _, pp = self._sampled(s, "pp_itsmc")
            table = {**pp.params(), **robust_keys(self.cfg, s), **self._path_values(s, controller)}
            exp[controller] = {k: v for k, v in table.items() if v is not None}
        return ExperimentConfig.from_toml_str(tomli_w.dumps(exp), self.cfg.n).controller(controller, self.arm)

    def _sampled(self, s: Sample, controller: str) -> tuple[Optional[Controller], Any]:
        """The controller of the sample and the PP-ITSMC it builds on: the
        shard's, or built from the sample's experiment when the sweep samples
        a key of its table by path."""
        exp = self.experiment(s)
        if exp is None:
            return self.ctrl.get(controller), self.pp
        touched = {p.name.split(".", 1)[0] for p in self.cfg.params if p.path_info is not None}
        pp = exp.pp_itsmc(self.arm) if "pp_itsmc" in touched else self.pp
        ctrl = exp.controller(controller, self.arm) if controller in touched else self.ctrl.get(controller)
        return ctrl, pp

    def envelope(self, s: Sample) -> Any:
        """The PP-ITSMC whose psi(t) the sample's runs are judged on: the
        shard's, or the sample's when the sweep samples ``pp_itsmc`` keys."""
        return self._sampled(s, "pp_itsmc")[1]

    def _path_values(self, s: Sample, controller: str) -> dict[str, Any]:
        """The sample's values of ``controller``'s keys sampled by path, as keywords."""
        out: dict[str, Any] = {}
        for p in self.cfg.params:
            if p.path_info is not None and p.name.split(".", 1)[0] == controller:
                v = s.scalar(p.name)
                out[p.name.split(".", 1)[1]] = int(v) if p.info.integer else v
        return out

    def loop(self, s: Sample, controller: str) -> ClosedLoop:
        effects = plant_effects(self.cfg, s)
        if self.tabulate_effects:
            effects = effects.tabulated(float(self.cfg.dt), self.steps)
        opts = loop_options(self.cfg, s)
        if self.cfg.design is not None:
            try:
                ctrl: Optional[Controller] = self.told(s, controller, opts)
            except ValueError as exc:
                raise DesignRefused(f"{controller}: {exc}") from exc
        else:
            ctrl, _ = self._sampled(s, controller)
        if ctrl is None:  # pragma: no cover - Setup builds every controller the sweep runs
            raise KeyError(f"controller {controller!r} is not one of this sweep's")
        return ClosedLoop(ctrl, self.reference, effects, **opts)


def controllers(cfg: SweepConfig) -> tuple[str, ...]:
    return cfg.controllers
