"""A controller written in Python runs in a sweep (issue #18, point 4): on
the Python-driven loop, in this process and on Dask workers, with the
summary columns of the batch. A numpy CTC and the Rust ``ctc`` on the same
16 samples (plants, noise and delay drawn per sample) give the same summary
to 1e-9, and the Python rows are the same bytes whichever way the sweep ran.
"""

from __future__ import annotations

import numpy as np
import pytest

import prescribed as pp
from oracle_laws import NumpyCtc
from prescribed.resources import CONFIGS_DIR
from prescribed.sweep.config import parse_sweep_config
from prescribed.sweep.runner import SweepError, run_sweep
from prescribed.sweep.summary import STRING_COLUMNS

GAINS = {"kp": 300.0, "kd": 30.0, "ki": 1000.0}

SWEEP = f"""\
[sweep]
seed = 21
samples = 16
controllers = ["ctc"]
experiment = "{(CONFIGS_DIR / 'paper.toml').as_posix()}"
duration = 1.2
transient = 0.6
shard_size = 8
worst_cases = 1

[params]
mass_scale = {{ dist = "uniform", low = 0.7, high = 1.6 }}
payload_mass = {{ dist = "uniform", low = 0.0, high = 3.0 }}

[params.plant]
disturbance_scale = {{ dist = "uniform", low = 0.0, high = 2.0 }}

[params.loop]
noise_q = {{ dist = "choice", values = [0.0, 1e-6] }}
delay_steps = {{ dist = "grid", values = [0, 1] }}
"""


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    """The sweep with the Rust ctc at the numpy CTC's gains (by path: the
    experiment's [ctc] keys fixed)."""
    text = SWEEP + "\n[params.ctc]\n" + "\n".join(f"{k} = {v}" for k, v in GAINS.items()) + "\n"
    return parse_sweep_config(text, "py.toml")


@pytest.fixture(scope="module")
def batch(cfg, tmp_path_factory):
    arm = pp.Arm.from_toml_str(cfg.arm_toml)
    out = tmp_path_factory.mktemp("py") / "batch"
    return run_sweep(cfg, out, progress=False, figures=False, report=True,
                     controllers={"NUMPY-CTC": NumpyCtc(arm, **GAINS)})


def _rows(summary: dict, label: str) -> dict:
    sel = summary["controller"] == label
    return {k: v[sel] for k, v in summary.items()}


def test_a_numpy_ctc_and_the_rust_ctc_give_the_same_summary(batch):
    s = batch.summary
    rust, py = _rows(s, "CTC"), _rows(s, "NUMPY-CTC")
    assert len(rust["sample"]) == len(py["sample"]) == 16
    np.testing.assert_array_equal(rust["sample"], py["sample"])
    assert list(rust["status"]) == list(py["status"]) and set(rust["status"]) == {"ok"}
    compared = 0
    for col, v in rust.items():
        if col in STRING_COLUMNS or col == "sample":
            continue
        a, b = np.asarray(v, dtype=float), np.asarray(py[col], dtype=float)
        if col.startswith(("widen_", "true_return")):  # neither controller widens an envelope
            assert np.isnan(a).all() and np.isnan(b).all(), col
            continue
        np.testing.assert_allclose(b, a, rtol=1e-9, atol=0.0, err_msg=col)
        compared += 1
    assert compared > 40
    # The sweep really varied the loop and the plant.
    assert set(rust["loop.delay_steps"]) == {0.0, 1.0} and set(rust["loop.noise_q"]) == {0.0, 1e-6}
    assert np.ptp(rust["mass_scale"]) > 0.3
    assert batch.stats["NUMPY-CTC"]["runs"] == 16
    readme = (batch.out / "README.md").read_text()
    assert "NUMPY-CTC" in readme
    worst = {w["controller"] for w in batch.worst}
    assert worst == {"CTC", "NUMPY-CTC"} and all(w["consistent"] for w in batch.worst)


def test_the_python_rows_are_the_same_on_dask_workers(cfg, batch, tmp_path):
    pytest.importorskip("distributed")
    arm = pp.Arm.from_toml_str(cfg.arm_toml)
    res = run_sweep(cfg, tmp_path / "dask", mode="dask", workers=2, threads=1, progress=False, figures=False,
                    report=False, controllers={"NUMPY-CTC": NumpyCtc(arm, **GAINS)})
    assert (tmp_path / "dask" / "summary.csv").read_bytes() == (batch.out / "summary.csv").read_bytes()
    assert res.stats["NUMPY-CTC"] == batch.stats["NUMPY-CTC"]


def test_python_controllers_are_checked_before_the_run(cfg, tmp_path):
    arm = pp.Arm.from_toml_str(cfg.arm_toml)
    with pytest.raises(SweepError, match="taken"):
        run_sweep(cfg, tmp_path / "a", progress=False, controllers={"CTC": NumpyCtc(arm, **GAINS)})
    with pytest.raises(SweepError, match="no torque"):
        run_sweep(cfg, tmp_path / "b", progress=False, controllers={"mine": object()})
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_compare_runs_a_python_controller_on_the_plant_and_the_sweep(tmp_path):
    """`compare(..., controllers={...})`: the numpy CTC runs as given (not
    tuned) on CONFIG's plant, with the log `run` gives the same object,
    value for value, and on every sample of a sweep, where it ends as the
    Rust ctc at the same gains does."""
    from prescribed.compare import compare

    exp = tmp_path / "short.toml"
    exp.write_text((CONFIGS_DIR / "paper.toml").read_text().replace("duration = 20.0", "duration = 1.0")
                   .replace("transient = 2.0", "transient = 0.5"))
    arm = pp.Experiment.load(exp).arm
    sweep = tmp_path / "sw.toml"
    sweep.write_text(SWEEP.replace(f'experiment = "{(CONFIGS_DIR / "paper.toml").as_posix()}"',
                                   f'experiment = "{exp.as_posix()}"').replace("samples = 16", "samples = 4"))
    res = compare(exp, tmp_path / "cmp", sweep=sweep, names=["ctc"],
                  controllers={"NUMPY-CTC": NumpyCtc(arm, **GAINS)})
    row = next(r for r in res.table if r["controller"] == "NUMPY-CTC")
    assert row["gains"] == "yours" and row["ended"] == "completed" and row["budget"].startswith("not tuned")
    pp.run(exp, tmp_path / "run", progress=False, write_figures=False,
           controllers={"NUMPY-CTC": NumpyCtc(arm, **GAINS)})
    a = (tmp_path / "cmp" / "logs" / "NUMPY-CTC-yours.csv").read_text()
    b = (tmp_path / "run" / "numpy_ctc.csv").read_text()
    assert a == b
    sw = (tmp_path / "cmp" / "sweep_runs.csv").read_text().splitlines()
    mine = [line for line in sw if ",NUMPY-CTC," in line]
    assert len(mine) == 4 and all(",ok," in line for line in mine)
    with pytest.raises(ValueError, match="taken"):
        compare(exp, tmp_path / "x", names=["ctc"], controllers={"ctc": NumpyCtc(arm, **GAINS)})
    assert not (tmp_path / "x").exists()


def test_a_compare_that_fails_part_way_leaves_the_previous_results(tmp_path, monkeypatch):
    """`compare --overwrite` writes into a staging folder swapped in whole at
    the end: a run that fails after some of its files are written leaves the
    previous run's files as they were and no staging folder."""
    from prescribed import compare as cmp

    exp = tmp_path / "exp.toml"
    exp.write_text((CONFIGS_DIR / "paper.toml").read_text().replace("duration = 20.0", "duration = 1.0")
                   .replace("transient = 2.0", "transient = 0.5"))
    out = tmp_path / "cmp"
    cmp.compare(exp, out, names=["ctc"])
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}

    def boom(*a, **k):
        raise RuntimeError("killed while writing")

    monkeypatch.setattr(cmp, "fig_errors", boom)  # after the CSVs and logs are written
    with pytest.raises(RuntimeError, match="killed while writing"):
        cmp.compare(exp, out, names=["ctc"], overwrite=True)
    assert {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
