"""PP-ITSMC vs ITSMC on any arm: ``python -m prescribed run CONFIG.toml --out DIR``.

The experiment file is the paper's (``configs/paper.toml``) with three more
things (``docs/arms.md``):

- ``[model] robot = "panda"`` (a name of :func:`prescribed.robots.names`)
  or ``mjcf = "path.xml"``: the plant's MJCF; the controllers' nominal
  model is read from the same file by :meth:`prescribed.Arm.from_mjcf`
  (or ``nominal = "arm.toml"``). Relative paths resolve against the TOML
  file's folder.
- ``[reference]``: the reference, ``kind = "cartesian" | "waypoints" |
  "sines" | "paper"`` (``docs/references.md``).
- per-joint keys as a scalar for every joint or a list of n; ``psi0`` left
  out is 1.5 |e(0)| / delta, at least 10 psi_inf.
- ``[model] armature``: rotor inertia added to every joint's armature in the
  MJCF before both the nominal model and the plant are made from it (the
  controller knows its motors).

The plant is the MJCF compiled through MjSpec by the one plant-building
path, :meth:`prescribed.plant.MujocoPlant.build` (also the sweeps'), with
every link's mass and inertia times ``model.mass_scale``. Actuators are
rebuilt as unlimited gear-1 torque motors
(:func:`prescribed.actuators.torque_motors`), their ``ctrlrange`` (as the
robot files have) kept as :attr:`MujocoPlant.torque_limit` but not applied:
the paper's loop is ideal, so neither MuJoCo nor the loop clamps the
controller's torque; the README of the results compares the peak torque
with each ``ctrlrange``.
A reference that leaves a limited joint's range, or where the arm touches
itself, is refused before the run (:func:`check_reference`). The results
are those of ``reproduce`` (``prescribed.experiment``).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Optional

import mujoco
import numpy as np

from . import io, mjcf, robots
from ._core import Arm, ExperimentConfig
from .experiment import ReproduceResult, run_controllers, write_results
from .instep import userdata_size
from .plant import MujocoPlant, PlantError, arm_spec
from .resources import display_path, find_config, resolve_relative

__all__ = ["ArmSetup", "check_reference", "load_arm_config", "plant_model", "run"]


@dataclass
class ArmSetup:
    """What an arm experiment file resolves to."""

    cfg: ExperimentConfig
    cfg_dict: dict[str, Any]
    arm: Arm
    mjcf_path: Path
    end_effector: Optional[str]
    label: str
    #: ``[model] robot`` (a name of :func:`prescribed.robots.names`), if given.
    robot: Optional[str] = None
    #: ``[model] nominal``, resolved, if given.
    nominal_path: Optional[Path] = None

    @property
    def armature(self) -> Optional[float]:
        """``[model] armature``: rotor inertia added to every hinge (kg m^2), if given."""
        a = self.cfg_dict["model"].get("armature")
        return None if a is None else float(a)


def load_arm_config(path: str | Path) -> ArmSetup:
    """Reads ``path`` (a file, or a shipped configuration's name such as
    ``"panda"``): the arm from ``[model]``, then the whole file validated in
    Rust for that arm's number of joints."""
    path = find_config(path)
    base = path.resolve().parent
    try:
        with open(path, "rb") as f:
            model = tomllib.load(f).get("model", {})
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise PlantError(f"{path}: {exc}") from exc
    robot, mjcf_key, nominal = model.get("robot"), model.get("mjcf"), model.get("nominal")
    ee: Optional[str] = None
    if robot is not None and mjcf_key is not None:
        raise PlantError(f"{path}: [model] gives both robot and mjcf; give one")
    if robot is not None:
        try:
            mjcf_path, ee, label = robots.mjcf(robot), robots.robot(robot).end_effector, str(robot)
        except robots.RobotsError as exc:
            raise PlantError(f"{path}: [model] robot: {exc}") from exc
    elif mjcf_key is not None:
        mjcf_path = resolve_relative(mjcf_key, base)
        label = mjcf_path.stem
    else:
        mjcf_path, label = mjcf.DEFAULT_MJCF, "arm3dof"
    nominal_path = resolve_relative(nominal, base) if nominal else None
    if nominal_path is not None:
        arm = Arm.from_toml(nominal_path)
    else:
        arm = Arm.from_mjcf(arm_spec(Path(mjcf_path), model.get("armature")).compile(), end_effector=ee)
    cfg = ExperimentConfig.from_toml(path, dof=arm.dof)
    return ArmSetup(cfg, tomllib.loads(cfg.to_toml()), arm, Path(mjcf_path), ee, label,
                    robot=None if robot is None else str(robot), nominal_path=nominal_path)


def plant_model(setup: ArmSetup) -> MujocoPlant:
    """The plant of ``setup`` (:meth:`MujocoPlant.build`: ``[model]
    armature`` added, a site ``end_effector`` on the end-effector body,
    the actuators rebuilt as unlimited torque motors, mass and inertia
    scaled, the run's time step, userdata for the in-step loop). The
    motors' ``ctrlrange`` is in :attr:`MujocoPlant.torque_limit`; the loop
    of ``run`` does not apply it (the paper's loop is ideal). A nominal
    arm whose kinematics differ from the plant's (a ``[model] nominal``
    file with other link lengths or end-effector point) is reported here,
    before the run, as a :class:`RuntimeWarning`
    (:func:`prescribed.plant.check_kinematics`)."""
    return MujocoPlant.build(
        mjcf.PlantParams(mass_scale=float(setup.cfg_dict["model"]["mass_scale"])),
        setup.mjcf_path,
        timestep=float(setup.cfg_dict["run"]["dt"]),
        nuserdata=userdata_size(setup.arm.dof),
        end_effector=setup.end_effector,
        armature=setup.armature,
        nominal=setup.arm,
        kinematics="warn",
    )


def check_reference(model: mujoco.MjModel, reference: Any, times: np.ndarray) -> None:
    """Refuses a reference the plant cannot follow without the controller
    knowing: q_d(t) outside a limited joint's range, or a configuration
    q_d(t) where the arm touches itself or its surroundings (MuJoCo contacts
    at q_d(t)). Raises :class:`PlantError` naming the first time, the joint
    or the two geoms. (Joint limits and contacts are plant effects the
    nominal model does not have; a reference into them makes the results
    about the limit, not the controller.)"""
    q, _, _ = reference.sample(times)
    lo, hi = model.jnt_range[:, 0], model.jnt_range[:, 1]
    limited = model.jnt_limited.astype(bool)
    out = limited[None, :] & ((q <= lo[None, :]) | (q >= hi[None, :]))
    if out.any():
        k, j = map(int, np.argwhere(out)[0])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
        raise PlantError(
            f"the reference leaves joint {j + 1} ({name!r})'s range [{lo[j]:g}, {hi[j]:g}] "
            f"at t = {times[k]:g} s (q_d = {q[k, j]:.6g})"
        )
    d = mujoco.MjData(model)
    for k in range(len(times)):
        d.qpos[:] = q[k]
        mujoco.mj_forward(model, d)
        if d.ncon:
            c = d.contact[0]
            g1 = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, c.geom1)
            g2 = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, c.geom2)
            raise PlantError(
                f"the arm touches itself or its surroundings on the reference at "
                f"t = {times[k]:g} s: geoms {g1!r} and {g2!r}"
            )


def _torque_table(episodes: dict[str, Any], limits: np.ndarray) -> str:
    """Markdown: peak |tau_i| of each controller against the motors' ctrlrange
    (``limits``, ``inf`` where none)."""
    n = len(limits)
    rows = ["| joint | ctrlrange (N m) | " + " | ".join(f"peak \\|τ\\| {k} (N m)" for k in episodes) + " |",
            "|---|---:|" + "---:|" * len(episodes)]
    for i in range(n):
        cells = []
        for ep in episodes.values():
            j = ep.columns.index(f"tau{i + 1}")
            cells.append(f"{np.max(np.abs(ep.data[:, j])):.3g}" if ep.data.shape[0] else "-")
        lim = f"{limits[i]:g}" if np.isfinite(limits[i]) else "none"
        rows.append(f"| {i + 1} | {lim} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def run(
    config: str | Path,
    out: str | Path,
    overwrite: bool = False,
    progress: bool = True,
    write_figures: bool = True,
    loop: str = "instep",
    duration: Optional[float] = None,
) -> ReproduceResult:
    """Run ITSMC and PP-ITSMC of ``config`` on its arm and write the results
    of ``reproduce`` into ``out`` (``duration`` overrides ``run.duration``,
    for short checks)."""
    setup = load_arm_config(config)
    if duration is not None:
        cfg = setup.cfg.with_duration(float(duration), setup.arm.dof)
        setup = replace(setup, cfg=cfg, cfg_dict=tomllib.loads(cfg.to_toml()))
    with io.staged_output_dir(out, overwrite=overwrite) as staging:
        res = _run_into(staging, setup, config, progress, write_figures, loop)
    res.out = Path(out)
    return res


def _run_into(
    out: Path, setup: ArmSetup, config: str | Path, progress: bool, write_figures: bool, loop: str
) -> ReproduceResult:
    """The run and its files, written into the (staging) folder ``out``."""
    plant = plant_model(setup)
    model = plant.model
    run_cfg = setup.cfg_dict["run"]
    reference = setup.cfg.reference(setup.arm).tabulated(float(run_cfg["dt"]), setup.cfg.steps)
    check_reference(model, reference, np.arange(0, setup.cfg.steps + 1, 10) * float(run_cfg["dt"]))
    episodes, pp_ctrl = run_controllers(
        setup.cfg, setup.cfg_dict, setup.arm, plant, reference, progress=progress, loop=loop
    )
    source = (
        f"prescribed.robots.mjcf({setup.label!r})" if setup.label in robots.names() else display_path(setup.mjcf_path)
    )
    header = (
        f"# Configuration used by `python -m prescribed run` on {setup.label} "
        "(every default spelled out).\n"
        f"# plant MJCF: {source}\n"
    )
    res = write_results(
        out,
        setup.cfg,
        setup.cfg_dict,
        episodes,
        setup.arm,
        pp_ctrl,
        header=header,
        title=f"ITSMC vs PP-ITSMC on {setup.label} ({setup.arm.dof} joints)",
        write_figures=write_figures,
    )
    readme = out / "README.md"
    if readme.exists():
        text = readme.read_text().replace(
            "Produced by `python -m prescribed reproduce`",
            f"Produced by `python -m prescribed run {display_path(find_config(config))}`",
        )
        text += (
            "\n## Torques against the motors' limits\n\n"
            "The paper's loop is ideal: the plant's motors are unlimited, so that MuJoCo "
            "never clamps the controller's torque silently. Peak torques over the run:\n\n"
            + _torque_table(episodes, plant.torque_limit)
        )
        io.atomic_write_text(readme, text)
    return res
