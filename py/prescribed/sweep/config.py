"""The sweep configuration file: reading it, and the resolved sweep.

A sweep file has three tables; every key is checked (the pydantic models of
:mod:`prescribed.sweep.schema`) and each error names the file, the line and
the dotted key (``sweep.toml, line 14: params.mass_scale.low: -0.5 is
outside mass_scale's domain (real in (0, inf))``). Unknown keys are refused.

.. code-block:: toml

    [sweep]
    name = "paper neighbourhood"   # optional title of the generated README
    seed = 2024                    # integer in [0, 2**63)
    samples = 1024                 # number of perturbed set-ups
    controllers = ["itsmc", "pp_itsmc"]   # or the labels "ITSMC", "PP-ITSMC"
    experiment = "paper.toml"      # gains, path, run, plant models; relative to
                                   # this file, else a shipped one of that name
                                   # (default: configs/paper.toml); an arm
                                   # experiment ("panda.toml") brings its robot
                                   # or MJCF, armature, end effector, [reference]
    duration = 20.0                # optional: overrides run.duration, s
    dt = 0.001                     # optional: overrides run.dt (simulation step), s
    transient = 2.0                # optional: overrides run.transient, s
    friction_model = "paper"       # "paper": f_r injected as qfrc_applied;
                                   # "mujoco": f_r's viscous and Coulomb terms
                                   # become MJCF joint damping and frictionloss
    shard_size = 32                # samples per shard (one batch, one file)
    worst_cases = 2                # per controller, the worst samples' full logs
    chunk = 1000                   # steps between the batch runner's checks

    [params]                       # plant edits that are no experiment key (PARAMETERS)
    mass_scale = { dist = "uniform", low = 0.7, high = 1.3 }
    com_shift = { dist = "normal", mean = 0.0, std = 0.005, independent = true }
    payload_mass = { dist = "grid", values = [0.0, 1.0, 2.0] }

    [params.loop]                  # any key of the experiment, by its dotted path
    delay_steps = { dist = "uniform", low = 0, high = 3 }   # integers, inclusive
    torque_limit = 150.0           # a bare number (or list) is "fixed"
    qd_estimator = { dist = "grid", values = ["difference", "levant"] }

    [params.plant]
    disturbance_scale = { dist = "uniform", low = 0.0, high = 3.0 }

    [params.pp_itsmc]              # a controller the sweep runs
    mu = { dist = "grid", values = [5.0, 10.0] }   # summary column "pp_itsmc.mu"

    [expect]                       # optional: the success criterion, written before the run
    controller = "pp_itsmc_robust"
    kept_fraction_min = 0.95       # pass: kept psi (true state, every step) in >= 95 % of its runs
    counts = "kept"                # or "kept_or_back": kept, or widened and back inside psi + W (true error)
    among = "all"                  # or "feasible": the runs the true plant can follow within its torque limit
    why = "..."                    # where the threshold comes from (the README quotes it)

    [tuning]                       # optional: a training set for `python -m prescribed tune`
    seconds = 6.0                  # each candidate's run, s
    chattering_ss = 2000.0         # the TV(tau)/s budget after the transient, N m/s per joint
    budget_fraction = 0.9          # of the training runs (completed and within it)
    why = "..."                    # where the budget comes from, stated before the run

    [report]
    maps = [["mass_scale", "plant.disturbance_scale"]]   # robustness maps (x, y)
    map_bins = 8                   # bins per axis where an axis is not a grid
    map_color = "envelope_ratio"   # or "held_fraction"

Distributions (``dist``):

- ``fixed``: ``value``;
- ``uniform`` / ``loguniform``: ``low``, ``high`` (integer parameters:
  integers, both ends included);
- ``normal``: ``mean``, ``std``, optional ``low``/``high``; draws outside
  ``[low, high]`` or the parameter's domain are redrawn (a truncated normal;
  integer parameters are rounded);
- ``grid``: ``values = [...]`` or ``low``, ``high``, ``num``: every
  ``grid`` parameter together forms a Cartesian product (the first declared
  varies slowest) that sample ``i`` walks deterministically, cycling
  (sample ``i`` sits at point ``i mod G``);
- ``choice``: ``values``, drawn uniformly.

Keys by path (:mod:`prescribed.sweep.paths`): a table ``[params.TABLE]``
samples keys of the experiment's ``[loop]``, ``[design]``, ``[plant]``,
``[model]`` (``mass_scale``) or of a controller the sweep runs, with no
code for them. Each sample's experiment is the sweep's with those keys set
(one value, on every joint of a per-joint key; an integer where the
experiment's value is one; a name drawn from a list of names; inf leaves
an optional key such as ``torque_limit`` out; ``CONTROLLER.ablation`` names
one of the controller's declared ablations), and its loop, plant effects
and controllers are built from it as every command builds them. Every
controller of the sample is judged on that sample's PP-ITSMC ψ(t). A key's
draws come from a stream fixed by its path. Each support value is checked
by the experiment's Rust schema before the run (a refused value is an error
naming the sweep file, line and key). The experiment's own ``[loop]`` is
each sample's loop under the keys the sweep samples; its design
(``design = "loop"`` or ``[design]``) is the sweep's unless the file states
one.

Per-link (``mass_scale``, ``inertia_scale``, ``com_shift``) and per-joint
(``damping``, ``armature``, ``frictionloss``) parameters take one draw shared
by every link/joint unless ``independent = true`` (or the bounds are lists,
one per link/joint of the experiment's arm). ``com_shift`` draws (dx, dy, dz)
in each link's frame, metres, each component independently.

The experiment's arm is resolved as ``python -m prescribed run`` resolves it
(:meth:`prescribed.Experiment.load`) and carried as plain data
(:attr:`SweepConfig.arm_toml`, ``robot``, ``end_effector``, ``armature``,
the MJCF's text); the plants are built by the same path as ``run``'s
(:meth:`prescribed.plant.MujocoPlant.build`, see :mod:`prescribed.sweep.plants`).

A plant edit not given takes the experiment's value (``mass_scale`` from
``model.mass_scale``) or the nominal (no payload, no MJCF friction); a key
not sampled keeps the experiment's value.

Adding a parameter
------------------
An experiment key needs nothing: sample it by its path. A plant edit that is
no key is one entry in :data:`~prescribed.sweep.parameters.PARAMETERS` (name,
stream number, shape, domain, unit, doc, default), made to act in
:mod:`~prescribed.sweep.plants`. A new ``[sweep]`` key is one field of
:class:`~prescribed.sweep.schema.SweepTable` plus its use in
:func:`parse_sweep_config`.

Overrides and identity
----------------------
:func:`load_sweep_config` takes ``[sweep]`` overrides (``--samples``,
``--duration``); they are written into the text with tomlkit, so the
``config.toml`` beside the results keeps the file's comments and layout, and
errors in the file's other keys keep their lines. :attr:`SweepConfig.sha256`
hashes canonical JSON of the parsed file, the resolved experiment, the MJCF
and the nominal model: comments and layout do not count. (Hashes written
before this schema, under its hand-written TOML writer, differ: a sweep
started with an older version cannot be resumed by this one.)
"""

from __future__ import annotations

import hashlib
import json
import math
import pickle
import tomllib
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

import tomli_w
import tomlkit
from pydantic import ValidationError
from tomlkit.exceptions import TOMLKitError

from ..mjcf import MjcfError
from ..plant import PlantError
from ..resources import CONFIGS_DIR
from .parameters import NOISE_STREAM, PARAMETERS, RENAMED, ParamInfo, g
from .paths import path_params
from .schema import (
    CONTROLLER_LABELS,
    FRICTION_MODELS,
    MAP_COLORS,
    ParamSpec,
    SweepConfigError,
    SweepFile,
    SweepTable,
    toml_key,
    validation_messages,
)

__all__ = [
    "CONTROLLER_LABELS",
    "FRICTION_MODELS",
    "MAP_COLORS",
    "NOISE_STREAM",
    "PARAMETERS",
    "ParamInfo",
    "ParamSpec",
    "SweepConfig",
    "SweepConfigError",
    "apply_overrides",
    "load_sweep_config",
    "param_columns",
    "parse_sweep_config",
]

DEFAULT_EXPERIMENT = CONFIGS_DIR / "paper.toml"


# --------------------------------------------------------------------------
# Resolved configuration
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class SweepConfig:
    """A validated sweep: everything a worker needs, as plain data (picklable).

    The experiment is kept as resolved TOML text and the MJCF as the file's
    text, so a worker on another machine needs no file of this one.
    """

    source: str
    text: str
    name: str
    description: str
    seed: int
    samples: int
    controllers: tuple[str, ...]  # keys: "itsmc", "pp_itsmc"
    experiment_source: str
    experiment_toml: str
    mjcf_path: str
    mjcf_text: str
    nominal_toml: Optional[str]  # the experiment's ``[model] nominal`` file, if any
    arm_toml: str  # the controllers' nominal arm, resolved (Arm.to_toml)
    robot: Optional[str]  # ``[model] robot``
    end_effector: Optional[str]  # the body or site that gets the plant's site "end_effector"
    armature: Optional[float]  # ``[model] armature``, added to every hinge of plant and nominal
    friction_model: str
    shard_size: int
    worst_cases: int
    chunk: int
    n: int
    dt: float
    duration: float
    transient: float
    steps: int
    params: tuple[ParamSpec, ...]
    maps: tuple[tuple[str, str], ...]
    map_bins: tuple[int, int]
    map_color: str
    warnings: tuple[str, ...] = ()
    #: Grid parameters over which the random draws are shared (``[sweep] paired``).
    paired: tuple[str, ...] = ()
    #: ``[model] joints``: the arm's hinges, every other joint of the file locked.
    joints: Optional[tuple[str, ...]] = None
    #: What the controllers are told: ``"loop"`` (each sample's true loop,
    #: said explicitly by the file), a ``[design]`` table (one frozen design,
    #: ``torque_limit = "model"`` resolved), or None (the file runs no
    #: controller that is told anything).
    design: Any = None
    experiment: dict = field(default_factory=dict, compare=False, hash=False)
    #: Controllers written in Python, ``(label, object)``: run on the
    #: Python-driven loop after the registered ones (``run_sweep(...,
    #: controllers={...})``; a sweep file names registered controllers only).
    python_controllers: tuple = field(default=(), compare=False, hash=False)
    #: ``[expect]``: the pre-registered criterion (controller name,
    #: kept_fraction_min, counts, among, why), or None.
    expect: Optional[dict] = None
    #: ``[tuning]``: the training protocol and budget of ``python -m
    #: prescribed tune`` (seconds, chattering_ss, budget_fraction, why), or None.
    tuning: Optional[dict] = None

    @property
    def runs(self) -> tuple[str, ...]:
        """What each sample runs, in order: the registered controllers' names,
        then the Python controllers' labels."""
        return self.controllers + tuple(label for label, _ in self.python_controllers)

    @property
    def labels(self) -> tuple[str, ...]:
        return tuple(CONTROLLER_LABELS.get(c, c) for c in self.runs)

    @property
    def nshards(self) -> int:
        return -(-self.samples // self.shard_size)

    def shard_range(self, shard: int) -> range:
        if not 0 <= shard < self.nshards:
            raise IndexError(f"shard {shard} out of range (0..{self.nshards})")
        lo = shard * self.shard_size
        return range(lo, min(lo + self.shard_size, self.samples))

    def param(self, name: str) -> ParamSpec:
        for p in self.params:
            if p.name == name:
                return p
        raise KeyError(name)

    @property
    def grid(self) -> tuple[ParamSpec, ...]:
        return tuple(p for p in self.params if p.dist == "grid")

    @property
    def grid_size(self) -> int:
        size = 1
        for p in self.grid:
            size *= len(p.values)
        return size

    @property
    def max_delay(self) -> int:
        """Largest measurement delay any sample can have (sets nuserdata)."""
        for p in self.params:
            if p.name == "loop.delay_steps":
                return int(max(_support_max(p)))
        loop = self.experiment.get("loop", {})
        return int(loop.get("delay_steps", 0))

    def columns(self) -> list[str]:
        """The parameter columns of the summary, in order."""
        out: list[str] = []
        for p in self.params:
            out += param_columns(p, self.n)
        return out

    @property
    def varied_columns(self) -> list[str]:
        out: list[str] = []
        for p in self.params:
            if p.varied:
                out += param_columns(p, self.n)
        return out

    @property
    def sha256(self) -> str:
        """Identity of the sweep: canonical JSON of the parsed file (comments
        and layout do not count), the resolved experiment, the MJCF and the
        nominal model file; on an arm given by ``[model] robot`` or
        ``armature`` (or with an end effector), also those and the resolved
        nominal arm. (A sweep of the built-in arm, whose nominal model
        follows from the MJCF alone, keeps the hash it had before sweeps
        took any arm.)"""
        identity: dict[str, Any] = {
            "sweep": tomllib.loads(self.text),
            "experiment": tomllib.loads(self.experiment_toml),
            "mjcf": self.mjcf_text,
            "nominal": self.nominal_toml,
        }
        arm = {k: v for k, v in (("robot", self.robot), ("end_effector", self.end_effector),
                                 ("armature", self.armature),
                                 ("joints", None if self.joints is None else list(self.joints))) if v is not None}
        if arm:
            identity["arm"] = {**arm, "nominal": self.arm_toml}
        if self.python_controllers:  # their labels and pickled objects (a changed object is another sweep)
            identity["python_controllers"] = [[label, hashlib.sha256(pickle.dumps(obj)).hexdigest()]
                                              for label, obj in self.python_controllers]
        canonical = json.dumps(identity, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
        return hashlib.sha256(canonical.encode()).hexdigest()


def _support_max(p: ParamSpec) -> tuple[float, ...]:
    if p.dist == "fixed":
        return p.value
    if p.dist in ("grid", "choice"):
        return (max(p.values),)
    return p.high


def param_columns(p: ParamSpec, n: int) -> list[str]:
    """Summary column names of a parameter (``mass_scale`` or ``mass_scale_1..n``)."""
    per = p.info.per
    if per == "scalar":
        return [p.name]
    if per == "link3":
        if p.width == 3:
            return [f"{p.name}_{a}" for a in "xyz"]
        return [f"{p.name}_{i}_{a}" for i in range(1, n + 1) for a in "xyz"]
    if p.width == 1:
        return [p.name]
    return [f"{p.name}_{i}" for i in range(1, n + 1)]


def _path_tables(doc: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """The tables of ``[params]`` that are not named parameters: experiment
    tables whose keys are sampled by path (``[params.pp_itsmc] mu = ...``)."""
    params = doc.get("params", {})
    if not isinstance(params, dict):
        return {}
    return {k: v for k, v in params.items()
            if k not in PARAMETERS and isinstance(v, dict) and "dist" not in v}



def _design(design: Any, exp: dict[str, Any], controllers: tuple[str, ...], n: int, where: "_Where",
            arm_setup: Any) -> Any:
    """What the sweep's controllers are told: ``design = "loop"`` or a
    ``[design]`` table, required when a controller that is told the loop
    runs (never filled from the samples behind the file's back); a table is
    checked by the experiment's Rust schema."""
    from .._core import ExperimentConfig, controller_declared

    told = [c for c in controllers if controller_declared(c)["told"]]
    if design is None:
        if told:
            raise where.error(["sweep", "controllers"],
                              f"{told[0]} runs: say what it is told, `design = \"loop\"` before the first table "
                              "(each sample's true loop) or a [design] table (one design for every sample: "
                              "noise_q, noise_qd, encoder_counts, qd_estimator, delay_steps, control_period, "
                              "torque_limit, plant_gain_min)")
        return None
    if design == "loop":
        return "loop"
    table = dict(design)
    if table.get("torque_limit") == "model":
        limits = [float(x) for x in arm_setup._file_limits(arm_setup.mjcf_path, arm_setup.end_effector,
                                                          arm_setup.armature, arm_setup.joints)]
        table["torque_limit"] = limits
    try:
        ExperimentConfig.from_toml_str(tomli_w.dumps({**exp, "design": table}), n)
    except (ValueError, TypeError) as exc:
        text = str(exc)
        key = next((k for k in table if f"design.{k}" in text), None)
        raise where.error(["design", key] if key else ["design"], text.split("`: ", 1)[-1]) from None
    return table


def _stated_design(exp: dict[str, Any]) -> Any:
    """The experiment's own design (``"loop"`` or its table), if it states one."""
    d = exp.get("design")
    return None if d is None else d


def _controller_key(name: str) -> Optional[str]:
    from .. import controllers as _controllers

    return _controllers.key(name)


def _default_param(info: ParamInfo, experiment: dict) -> Optional[ParamSpec]:
    v = info.default_value(experiment)
    if v is None:
        return None
    w = info.shared_width
    return ParamSpec(info.name, "fixed", w, False, False, value=(v,) * w)


# --------------------------------------------------------------------------
# Errors: file, line, dotted key
# --------------------------------------------------------------------------


class _Where:
    """Places messages in the sweep file: ``FILE, line N: dotted.key: message``.

    ``text`` is the text as the user wrote it (lines are looked up there);
    keys of ``[sweep]`` given as overrides are said to be overrides."""

    def __init__(self, source: str, text: str, overrides: Optional[dict[str, Any]] = None) -> None:
        self.source, self.text, self.overrides = source, text, overrides or {}

    def line(self, path: Sequence[str | int]) -> Optional[int]:
        from .._core import locate_key

        for k in range(len(path), 0, -1):
            line = locate_key(self.text, toml_key(path[:k]))
            if line is not None:
                return line
        return None

    def message(self, path: Sequence[str | int], msg: str) -> str:
        key = toml_key(path)
        if len(path) >= 2 and path[0] == "sweep" and path[1] in self.overrides:
            return f"{self.source}: {key} (override, = {self.overrides[path[1]]!r}): {msg}"
        line = self.line(path)
        where = f"{self.source}, line {line}" if line else self.source
        return f"{where}: {key}: {msg}" if key else f"{where}: {msg}"

    def error(self, path: Sequence[str | int], msg: str) -> SweepConfigError:
        return SweepConfigError(self.message(path, msg))

    def invalid(self, exc: ValidationError, doc: dict[str, Any]) -> SweepConfigError:
        lines = [self.message(p, m) for p, m in validation_messages(exc, doc)]
        if len(lines) == 1:
            return SweepConfigError(lines[0])
        return SweepConfigError(f"{len(lines)} errors:\n" + "\n".join(lines))


def _parse_toml(text: str, source: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SweepConfigError(f"{source}: TOML syntax error: {exc}") from None


def _refuse_experiment_file(doc: dict[str, Any], text: str, source: str) -> None:
    """An experiment file given where a sweep file belongs gets told so: a
    file without ``[sweep]`` whose tables are an experiment's (those of
    :meth:`ExperimentConfig.default`, whatever controllers it registers)."""
    from .._core import ExperimentConfig

    experiment_tables = set(tomllib.loads(ExperimentConfig.default().to_toml()))
    found = [k for k in doc if k in experiment_tables]
    if "sweep" in doc or not found:
        return
    try:
        ExperimentConfig.from_toml_str(text)
        what = "is an experiment file"
    except ValueError:
        what = "looks like an experiment file (one that does not validate: `reproduce` will say why)"
    tables = ", ".join(f"[{k}]" for k in found)
    raise SweepConfigError(
        f"{source} {what} ({tables}), not a sweep file: run it with "
        f"`python -m prescribed reproduce --config {source}`. A sweep file has a [sweep] table "
        "(seed, samples, controllers, experiment = ...) and [params]; see "
        "py/prescribed/configs/sweep_paper.toml."
    )


# --------------------------------------------------------------------------
# Parsing
# --------------------------------------------------------------------------


def _resolve_file(p: str, base: Path) -> Path:
    """A path written in a file of folder ``base`` (relative to that file)."""
    from ..resources import resolve_relative

    return resolve_relative(p, base).resolve()


def _arm_setup(exp_path: Path, where: "_Where") -> Any:
    """The experiment through :meth:`prescribed.Experiment.load` (the one
    resolution of ``[model]``, ``[loop]`` and ``[design]``); a plant or robot
    that cannot be had becomes a :class:`SweepConfigError` naming the
    experiment."""
    from ..experiment import Experiment

    try:
        return Experiment.load(exp_path)
    except (PlantError, MjcfError) as exc:
        raise where.error(["sweep", "experiment"], str(exc)) from None


def _default_maps(varied: list[str]) -> tuple[tuple[str, str], ...]:
    """The first two varied single-column parameters, by their map rank."""
    def rank(c: str) -> int:
        return PARAMETERS[c].map_rank if c in PARAMETERS else 99

    single = sorted(varied, key=rank)
    return ((single[0], single[1]),) if len(single) >= 2 else ()


def parse_sweep_config(text: str, source: str = "<string>", base_dir: Optional[Path] = None,
                       *, _written: Optional[str] = None,
                       _overrides: Optional[dict[str, Any]] = None) -> SweepConfig:
    """Parse and validate a sweep file's text (relative paths against ``base_dir``)."""
    from .._core import ExperimentConfig  # the extension validates the experiment
    from ..mjcf import chain_joints, load_spec

    where = _Where(source, _written if _written is not None else text, _overrides)
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    doc = _parse_toml(text, source)
    _refuse_experiment_file(doc, text, source)

    # The experiment first: the arm's joint count shapes the per-link parameters.
    sw_raw = doc.get("sweep")
    exp_raw = sw_raw.get("experiment") if isinstance(sw_raw, dict) else None
    exp_path = _resolve_file(exp_raw, base) if isinstance(exp_raw, str) and exp_raw else DEFAULT_EXPERIMENT
    if not exp_path.is_file() and isinstance(exp_raw, str) and (CONFIGS_DIR / Path(exp_raw)).is_file() \
            and len(Path(exp_raw).parts) == 1:
        exp_path = CONFIGS_DIR / exp_raw  # a shipped experiment by its file name ("panda.toml")
    if not exp_path.is_file():
        raise where.error(["sweep", "experiment"], f"experiment file not found: {exp_path} "
                                                   "(nor a shipped experiment of that name)")
    # The arm as `python -m prescribed run` resolves it: robot/mjcf, armature,
    # end effector, nominal (raises ConfigError with the experiment's line).
    arm_setup = _arm_setup(exp_path, where)
    arm = arm_setup.arm
    exp = tomllib.loads(arm_setup.cfg.to_toml(resolved=True, dof=arm.dof))
    # The experiment's own [loop] is each sample's loop before the sweep's
    # named loop parameters (those the file names) change it; its design is
    # the sweep's unless the sweep file states one. Tables the experiment
    # does not state (the ideal loop, nothing told) are left out.
    stated = tomllib.loads(arm_setup.cfg.to_toml(dof=arm.dof))
    for table in ("loop", "design"):
        if table not in stated:
            exp.pop(table, None)
    nominal_toml = arm_setup.nominal_path.read_text() if arm_setup.nominal_path is not None else None
    n = arm.dof
    # Experiment keys by path ([params.pp_itsmc] mu = ...): set aside, checked below.
    for k in doc.get("params", {}) if isinstance(doc.get("params"), dict) else ():
        if k in RENAMED:
            raise where.error(["params", k], f"`{k}` is the experiment key {RENAMED[k]} now: sample it by its "
                                             "path, under [params.TABLE] (docs/experiment.md, \"Sweeps\")")
    by_path = _path_tables(doc)
    named_doc = {**doc, "params": {k: v for k, v in doc.get("params", {}).items() if k not in by_path}} \
        if by_path else doc
    try:
        f = SweepFile.model_validate(named_doc, context={"n": n})
    except ValidationError as exc:
        raise where.invalid(exc, doc) from None
    sw = f.sweep

    # The run, with the sweep's overrides, validated again in Rust.
    run = exp["run"]
    for k in ("duration", "dt", "transient"):
        if getattr(sw, k) is not None:
            run[k] = getattr(sw, k)
    if run["dt"] > run["duration"]:
        raise where.error(["sweep", "dt" if sw.dt is not None else "duration"],
                          f"dt ({g(run['dt'])}) must not exceed duration ({g(run['duration'])})")
    exp_toml = tomli_w.dumps(exp)
    ExperimentConfig.from_toml_str(exp_toml, arm.dof)
    mjcf_path = arm_setup.mjcf_path.resolve()
    try:
        nj = len(chain_joints(load_spec(mjcf_path)))
    except ValueError as exc:
        raise where.error(["sweep", "experiment"], f"{exp_path}: {exc}") from None
    if nj != n:
        raise SweepConfigError(f"{exp_path}: the plant {mjcf_path} has {nj} joints, the controller's arm {n}")
    dt, duration = float(run["dt"]), float(run["duration"])
    steps = int(round(duration / dt))
    if steps < 2:
        raise where.error(["sweep", "duration"], f"the episode has {steps} steps; need at least 2")

    # Parameters: the file's, else each one's default.
    specs: list[ParamSpec] = []
    for name, info in PARAMETERS.items():
        spec = getattr(f.params, name)
        if spec is None:
            spec = _default_param(info, exp)
        if spec is not None:
            specs.append(spec)
    design = _design(f.design if f.design is not None else _stated_design(exp), exp, tuple(sw.controllers), n,
                     where, arm_setup)
    specs += path_params(by_path, exp, tuple(sw.controllers), design, n, where)
    expect = None
    if f.expect is not None:
        key = _controller_key(f.expect.controller)
        if key not in sw.controllers:
            raise where.error(["expect", "controller"],
                              f"{f.expect.controller!r} is not a controller of this sweep "
                              f"({', '.join(sw.controllers)})")
        expect = {"controller": key, "kept_fraction_min": f.expect.kept_fraction_min,
                  "counts": f.expect.counts, "among": f.expect.among, "why": f.expect.why}
    if any(p.name == "model.mass_scale" for p in specs) and f.params.mass_scale is not None:  # type: ignore[attr-defined]
        raise where.error(["params", "model", "mass_scale"],
                          "both mass_scale (per link) and model.mass_scale are sampled: give one")
    if any(p.name == "model.mass_scale" for p in specs):
        specs = [p for p in specs if p.name != "mass_scale"]
    warnings: list[str] = []
    grid_size = math.prod(len(p.values) for p in specs if p.dist == "grid")
    if grid_size > 1 and sw.samples % grid_size:
        warnings.append(f"samples ({sw.samples}) is not a multiple of the grid's {grid_size} points: "
                        f"the first {sw.samples % grid_size} points get one sample more")
    if grid_size > sw.samples:
        warnings.append(f"the grid has {grid_size} points but only {sw.samples} samples: some points are never run")
    if sw.friction_model == "mujoco" and not exp["plant"].get("friction", True):
        warnings.append("friction_model = \"mujoco\" but the experiment has plant.friction = false: no friction at all")

    # Pairing: grid parameters only, each once.
    grid_names = [p.name for p in specs if p.dist == "grid"]
    for i, name in enumerate(sw.paired):
        if name not in grid_names:
            raise where.error(["sweep", "paired", i],
                              f"{name!r} is not a grid parameter of this sweep (grid: {', '.join(grid_names) or 'none'})")
        if sw.paired.index(name) != i:
            raise where.error(["sweep", "paired", i], f"{name!r} is named twice")

    # Report: the maps' axes must be parameter columns.
    cols_all = [c for p in specs for c in param_columns(p, n)]
    varied = [c for p in specs if p.varied for c in param_columns(p, n)]
    rep = f.report
    if rep.maps is not None:
        for i, m in enumerate(rep.maps):
            for j, c in enumerate(m):
                if c not in cols_all:
                    raise where.error(["report", "maps", i, j],
                                      f"{c!r} is not a parameter column (columns: {', '.join(cols_all)})")
        maps = tuple((m[0], m[1]) for m in rep.maps)
    else:
        maps = _default_maps(varied)
    bins = (rep.map_bins[0], rep.map_bins[1])

    return SweepConfig(
        source=source,
        text=text,
        name=sw.name if sw.name is not None else Path(source).stem,
        description=sw.description,
        seed=sw.seed,
        samples=sw.samples,
        controllers=tuple(sw.controllers),
        experiment_source=str(exp_path),
        experiment_toml=exp_toml,
        mjcf_path=str(mjcf_path),
        mjcf_text=Path(mjcf_path).read_text(),
        nominal_toml=nominal_toml,
        arm_toml=arm.to_toml(),
        robot=arm_setup.robot,
        end_effector=arm_setup.end_effector,
        armature=arm_setup.armature,
        joints=None if arm_setup.joints is None else tuple(arm_setup.joints),
        friction_model=sw.friction_model,
        shard_size=sw.shard_size,
        worst_cases=sw.worst_cases,
        chunk=sw.chunk,
        n=n,
        dt=dt,
        duration=duration,
        transient=float(run["transient"]),
        steps=steps,
        params=tuple(specs),
        maps=maps,
        map_bins=bins,
        map_color=rep.map_color,
        warnings=tuple(warnings),
        paired=tuple(sw.paired),
        design=design,
        experiment=exp,
        expect=expect,
        tuning=None if f.tuning is None else f.tuning.model_dump(),
    )


def load_sweep_config(path: str | Path, **overrides: Any) -> SweepConfig:
    """Read and validate a sweep file. ``overrides`` replace keys of the
    ``[sweep]`` table (e.g. ``samples=16, duration=2.0`` for a quick run) and
    are validated like the file's."""
    p = Path(path)
    if not p.is_file():
        raise SweepConfigError(f"sweep file not found: {p}")
    written = p.read_text()
    given = {k: v for k, v in overrides.items() if v is not None}
    text = apply_overrides(written, given, str(p)) if given else written
    return parse_sweep_config(text, str(p), p.resolve().parent, _written=written, _overrides=given)


def apply_overrides(text: str, overrides: dict[str, Any], source: str = "<string>") -> str:
    """The sweep text with ``[sweep]`` keys set to ``overrides`` (tomlkit: the
    comments and layout stay), under a first line that lists them."""
    try:
        doc = tomlkit.parse(text)
    except TOMLKitError as exc:
        raise SweepConfigError(f"{source}: TOML syntax error: {exc}") from None
    if "sweep" not in doc:
        doc.add("sweep", tomlkit.table())
    sw = doc["sweep"]
    for k, v in overrides.items():
        if k not in SweepTable.model_fields:
            raise SweepConfigError(f"override {k}: unknown [sweep] key "
                                   f"(allowed: {', '.join(sorted(SweepTable.model_fields))})")
        if v is not None:
            sw[k] = v  # type: ignore[index]
    header = "# with overrides: " + ", ".join(f"{k} = {v!r}" for k, v in overrides.items() if v is not None)
    return header + "\n" + tomlkit.dumps(doc)
