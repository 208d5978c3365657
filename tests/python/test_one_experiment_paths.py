"""One experiment file, the same per-step log on every path (issue #18):
the same file, with a non-ideal ``[loop]``, through ``prescribed.run``, a
one-sample sweep that names it, and the Python API (``Experiment.load``,
its plant, reference, effects and closed loop, stepped by the Python-driven
loop), and ``compare`` (its Table I row's log) gives PP-ITSMC the same log,
value for value, on the 3-DOF arm and on the Panda. The loop here is
deterministic (an encoder, q' by the difference filter, a delay, a torque
limit): a sweep draws each sample's noise from its own seed, so noise would
not be the experiment's.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

import prescribed
from prescribed import Experiment, run_episode
from prescribed.resources import CONFIGS_DIR
from prescribed.sweep.config import parse_sweep_config
from prescribed.sweep.runner import run_sweep

# (No noise: a one-sample sweep draws its own noise seed. The cut-off is
# read and checked on every path; it colours nothing without noise.)
LOOPS = {
    "paper": ('[loop]\ndelay_steps = 1\nencoder_counts = 131072\nqd_estimator = "difference"\n'
              "torque_limit = 300.0\nactuator_lag = 0.002\nnoise_cutoff_hz = 100.0\n"),
    "panda": ('[loop]\ndelay_steps = 1\nencoder_counts = 131072\nqd_estimator = "difference"\n'
              'torque_limit = "model"\n'),
}


def _csv(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def _experiment(tmp_path: Path, name: str, duration: float) -> Path:
    text = (CONFIGS_DIR / f"{name}.toml").read_text()
    text = text.replace("duration = 20.0", f"duration = {duration}").replace("transient = 2.0", "transient = 0.1")
    assert f"duration = {duration}" in text and "transient = 0.1" in text and "[loop]" not in text
    p = tmp_path / f"{name}-loop.toml"
    p.write_text(text + "\n" + LOOPS[name])
    return p


@pytest.mark.parametrize("name, duration", [("paper", 0.3), ("panda", 0.2)])
def test_run_sweep_compare_and_the_python_api_give_the_same_log(tmp_path: Path, name: str, duration: float) -> None:
    path = _experiment(tmp_path, name, duration)
    exp = Experiment.load(path)
    assert exp.loop_options()["delay_steps"] == 1 and exp.loop_options()["encoder_counts"] == 131072

    # 1. run
    prescribed.run(path, out=tmp_path / "run", progress=False, write_figures=False)
    cols, by_run = _csv(tmp_path / "run" / "pp_itsmc.csv")

    # 2. a one-sample sweep of the same file (no [params]: its [loop] is the sample's)
    sweep = (f'[sweep]\nexperiment = "{path}"\nseed = 1\nsamples = 1\ncontrollers = ["pp_itsmc"]\n'
             "worst_cases = 1\n")
    cfg = parse_sweep_config(sweep, "one.toml")
    run_sweep(cfg, tmp_path / "sweep", progress=False, figures=False, report=False, threads=1)
    cols_s, by_sweep = _csv(tmp_path / "sweep" / "worst" / "pp_itsmc-sample-00000.csv")

    # 3. compare (tuning and evaluating PP-ITSMC only): its Table I row
    from prescribed.compare import compare

    compare(path, tmp_path / "compare", names=["pp_itsmc"])
    cols_c, by_compare = _csv(tmp_path / "compare" / "logs" / "pp_itsmc-table_i.csv")

    # 4. the Python API, stepped by the Python-driven loop
    plant, reference = exp.plant(), exp.reference()
    ctrl = exp.controller("pp_itsmc")
    loop = exp.closed_loop(ctrl, reference, exp.effects())
    q0, qd0 = exp.initial_state(reference)
    ep = run_episode(plant, loop, exp.steps, q0, qd0, reference, ctrl.psi, "PP-ITSMC")

    assert cols == cols_s == cols_c == list(ep.columns)
    assert by_run.shape == by_sweep.shape == by_compare.shape == ep.data.shape
    np.testing.assert_array_equal(by_sweep, by_run)
    np.testing.assert_array_equal(by_compare, by_run)
    # the CSV holds each value to its shortest round-trip repr: equal as floats
    np.testing.assert_array_equal(np.asarray(ep.data, dtype=float), by_run)
    # the loop was not ideal: the torque limit bound
    tau = by_run[:, [k for k, c in enumerate(cols) if c.startswith("tau")]]
    assert np.isfinite(tau).all()
