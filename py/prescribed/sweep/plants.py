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
- :func:`robust_options`: what ``pp_itsmc_robust`` is told of the loop
  (sensor figures, delay, torque limit) and the sample's ablation;
- :func:`build_model`: the compiled plant, through
  :func:`prescribed.plant.build_plant_model` (MjSpec: spec -> parameters ->
  compile), with the experiment's time step and ``nuserdata`` for the
  in-step controller;
- :func:`sample_mjcf`: the exact MJCF of a sample (``--write-mjcf``), which
  compiles to the same model as :func:`build_model`.
"""

from __future__ import annotations

import hashlib
import math
import os
import tomllib
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from .. import mjcf
from .._core import Arm, ClosedLoop, Controller, ExperimentConfig, PlantEffects, PpItsmcRobust
from ..instep import userdata_size
from ..plant import build_plant_model
from .config import SweepConfig
from .sampling import Sample, draw_sample

__all__ = [
    "plant_params",
    "plant_effects",
    "loop_options",
    "build_model",
    "sample_mjcf",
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
    with the same content, else a private copy of the text the sweep carries."""
    p = Path(cfg.mjcf_path)
    try:
        if p.is_file() and p.read_text() == cfg.mjcf_text:
            return str(p)
    except OSError:
        pass
    return _materialised(cfg.mjcf_text, p.name)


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
    """The ClosedLoop keywords of the sample."""
    kw: dict[str, Any] = {
        "noise_q": s.scalar("noise_q"),
        "noise_qd": s.scalar("noise_qd"),
        "delay_steps": int(s.scalar("delay_steps")),
        "control_period": int(s.scalar("control_period")),
        "seed": int(s.noise_seed),
    }
    lim = s.scalar("torque_limit")
    if math.isfinite(lim):
        kw["torque_limit"] = lim
    bits = int(s.scalar("encoder_bits"))
    if bits > 0:
        kw["encoder_counts"] = 2**bits
    est = int(s.scalar("qd_estimator"))
    if est:
        kw["qd_estimator"] = QD_ESTIMATORS[est]
    return kw


#: ``qd_estimator`` codes of a sweep.
QD_ESTIMATORS = ("measured", "difference", "levant")

#: ``robust_ablation`` codes: one fix changed from its default, as PpItsmcRobust
#: keywords (4 adds conditional integration, off by default; the others
#: switch a fix off).
ABLATIONS: tuple[dict[str, Any], ...] = (
    {},
    {"leakage": 0.0},
    {"phi_cap": 0.0},
    {"dead_band_z": 0.0},
    {"anti_windup": True},
    {"zero_initial_surface": False},
    {"widen_recovery": 0.0},
)


def robust_options(cfg: SweepConfig, s: Sample, loop: ClosedLoop) -> dict[str, Any]:
    """What ``pp_itsmc_robust`` is told about the sample's loop (a designer
    knows the sensors, the latency and the actuators): the largest noise
    figures of q and q' over the joints, the latency in control periods
    (the delay, plus the difference estimator's lag 1/(2 pi f_c) + h/2) for
    the phi cap, the measurement delay in control periods for the saturation
    compensator, the torque limit; then the sample's ablation."""
    fig = loop.sensor_figures(float(cfg.dt))
    period = int(s.scalar("control_period"))
    h = period * float(cfg.dt)
    lag = int(s.scalar("delay_steps")) / period
    if QD_ESTIMATORS[int(s.scalar("qd_estimator"))] == "difference":
        # The estimate lags by the filter's time constant and half a sample.
        fc = float(tomllib.loads(loop.config_toml())["qd_filter_hz"])
        lag += (1.0 / (2.0 * math.pi * fc) + 0.5 * h) / h
    kw: dict[str, Any] = {
        "sensor_sigma_q": float(np.max(fig["sigma_q"])),
        "sensor_sigma_qd": float(np.max(fig["sigma_qd"])),
        "cap_delay": int(math.ceil(lag - 1e-9)),
        # The measurement's own age, for the saturation compensator.
        "compensator_delay": int(round(int(s.scalar("delay_steps")) / period)),
    }
    lim = s.scalar("torque_limit")
    if math.isfinite(lim):
        kw["torque_limit"] = lim
    if "compensator_omega" in s.values:
        kw["widen_recovery"] = s.scalar("compensator_omega")
    kw.update(ABLATIONS[int(s.scalar("robust_ablation"))])
    return kw


def build_model(cfg: SweepConfig, s: Sample) -> mujoco.MjModel:
    """The sample's compiled plant."""
    return build_plant_model(plant_params(cfg, s), plant_path(cfg), timestep=cfg.dt,
                             nuserdata=userdata_size(cfg.n, cfg.max_delay))


def _comment(text: str) -> str:
    return text.replace("--", "- -")


def sample_mjcf(cfg: SweepConfig, i: int) -> str:
    """The exact MJCF of sample ``i``: the plant :func:`build_model` compiles,
    preceded by a comment with what the MJCF cannot hold (the injected
    effects and the loop)."""
    s = draw_sample(cfg, i)
    params = plant_params(cfg, s)
    spec = mjcf.load_spec(plant_path(cfg))
    mjcf.apply_params(spec, params)
    # The same options build_plant_model sets.
    spec.option.timestep = float(cfg.dt)
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    spec.nuserdata = userdata_size(cfg.n, cfg.max_delay)
    xml = mjcf.to_xml(spec)
    row = s.row(cfg)
    eff = plant_effects(cfg, s).to_toml().strip().replace("\n", "\n       ")
    loop = loop_options(cfg, s)
    head = [
        f"prescribed sweep {cfg.name!r} ({Path(cfg.source).name}), sample {i} of {cfg.samples}, seed {cfg.seed}",
        "sampled parameters: " + ", ".join(f"{k} = {v!r}" for k, v in row.items()),
        f"friction model: {cfg.friction_model}",
        "injected effects (qfrc_applied, not in this file):",
        "       " + eff,
        "loop (not in this file): " + ", ".join(f"{k} = {v!r}" for k, v in loop.items()),
        "rebuild: python -m prescribed sweep CONFIG --write-mjcf " + str(i),
    ]
    return "<!--\n  " + _comment("\n  ".join(head)) + "\n-->\n" + xml


class Setup:
    """The experiment's controllers, reference and initial state (built once per shard)."""

    def __init__(self, cfg: SweepConfig) -> None:
        self.cfg = cfg
        self.exp = ExperimentConfig.from_toml_str(cfg.experiment_toml, cfg.n)
        self.arm = Arm.from_toml_str(cfg.nominal_toml) if cfg.nominal_toml else Arm.default()
        # Shared by every simulation of the shard, tabulated on the time grid
        # (bit-identical to evaluating the IK at every step).
        self.steps = int(round(cfg.duration / cfg.dt)) + 1
        self.reference = self.exp.trajectory(self.arm).tabulated(float(cfg.dt), self.steps)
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

    def loop(self, s: Sample, controller: str) -> ClosedLoop:
        effects = plant_effects(self.cfg, s)
        if self.tabulate_effects:
            effects = effects.tabulated(float(self.cfg.dt), self.steps)
        opts = loop_options(self.cfg, s)
        if controller == "pp_itsmc_robust":
            # Built per sample: it is told the sample's sensors and actuators.
            probe = ClosedLoop(self.pp, self.reference, effects, **opts)
            ctrl = PpItsmcRobust(self.arm, **{**self.pp.params(), **robust_options(self.cfg, s, probe)})
            return ClosedLoop(ctrl, self.reference, effects, **opts)
        return ClosedLoop(self.ctrl[controller], self.reference, effects, **opts)


def controllers(cfg: SweepConfig) -> tuple[str, ...]:
    return cfg.controllers
