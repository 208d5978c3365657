"""Stress tests: sweeps of perturbed plants and imperfect loops.

A sweep is described in TOML (:mod:`prescribed.sweep.config`): a seed, a
sample count, the controllers to compare and distributions over the plant
(per-link mass, inertia, centre of mass, a payload, MJCF joint damping,
armature and frictionloss), the injected effects (friction and disturbance
scales, disturbance frequencies) and the loop (measurement noise, delay,
torque limit, control period). Sample ``i`` is a function of ``(seed, i)``
alone (:mod:`prescribed.sweep.sampling`); its plant is compiled through
MjSpec (:mod:`prescribed.sweep.plants`).

:func:`prescribed.sweep.runner.run_sweep` cuts the sweep into shards (each
one :func:`prescribed.batch.run_batch` call), runs them in-process or on
Dask, writes each finished shard atomically, resumes a killed sweep, and
assembles ``summary.csv`` (:mod:`prescribed.sweep.summary`), the worst
cases' per-step logs, the figures (:mod:`prescribed.sweep.figures`) and a
``README.md`` (:mod:`prescribed.sweep.report`).

``python -m prescribed sweep CONFIG.toml [--out DIR] [--mode batch|serial|dask] ...``
"""

from .config import PARAMETERS, SweepConfig, SweepConfigError, load_sweep_config, parse_sweep_config
from .runner import SweepResult, run_sweep

__all__ = [
    "PARAMETERS",
    "SweepConfig",
    "SweepConfigError",
    "SweepResult",
    "load_sweep_config",
    "parse_sweep_config",
    "run_sweep",
]
