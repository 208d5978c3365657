"""Tuning on a training sweep under a budget stated before the run (issue
#19, point 5): the ``[tuning]`` table's schema, the choice rule on made-up
training figures, a real (short) training run through MuJoCo, and the
held-out evaluation stating exactly the gains the committed tuning chose."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from prescribed.tuning_rule import candidates, scaled_params, scaling
from prescribed.resources import CONFIGS_DIR
from prescribed.sweep.config import SweepConfigError, parse_sweep_config
from prescribed.sweep.tuning import NOT_TRACKING, Candidate, TuningError, choose, tune

ROOT = Path(__file__).resolve().parents[2]
PSI_INF = np.array([0.005, 0.005, 0.005])


def _sweep(tuning: str = "", controllers: str = '["ctc", "pp_itsmc_robust"]') -> str:
    return (f"[sweep]\nexperiment = \"{CONFIGS_DIR / 'paper.toml'}\"\nseed = 4\nsamples = 2\n"
            f"controllers = {controllers}\nduration = 0.6\ntransient = 0.2\n"
            "[design]\nnoise_q = 1e-6\nnoise_qd = 1e-5\ndelay_steps = 1\ntorque_limit = 200.0\n"
            "plant_gain_min = 0.28\n"
            "[params.loop]\ndelay_steps = { dist = \"grid\", values = [0, 1] }\n"
            f"{tuning}")


TUNING = "[tuning]\nseconds = 0.5\nchattering_ss = 2000.0\nbudget_fraction = 0.5\nwhy = \"a test\"\n"


@pytest.mark.parametrize("line, key", [
    ("seconds = 0.0", "tuning.seconds"),
    ("chattering_ss = -1.0", "tuning.chattering_ss"),
    ("chattering_ss = nan", "tuning.chattering_ss"),
    ("budget_fraction = 1.5", "tuning.budget_fraction"),
    ("budget = 3", "tuning.budget"),
])
def test_a_bad_tuning_table_is_refused_naming_its_key(line: str, key: str) -> None:
    good = {"seconds": "0.5", "chattering_ss": "2000.0"}
    name = line.split(" = ")[0]
    rows = [f"{k} = {v}" for k, v in good.items() if k != name] + [line]
    with pytest.raises(SweepConfigError, match=key.replace(".", r"\.")):
        parse_sweep_config(_sweep("[tuning]\n" + "\n".join(rows) + "\n"))


def test_the_tuning_table_is_read() -> None:
    cfg = parse_sweep_config(_sweep(TUNING))
    assert cfg.tuning == {"seconds": 0.5, "chattering_ss": 2000.0, "budget_fraction": 0.5, "why": "a test"}
    assert parse_sweep_config(_sweep()).tuning is None


def _cand(name: str, k: float, status: list[str], rmse: list[float], tv: list[float],
          margin: list[float]) -> Candidate:
    r = len(status)
    col = lambda v: np.repeat(np.asarray(v, dtype=float)[:, None], 3, axis=1)  # noqa: E731
    return Candidate(name, k, 1.0, {"kp": k}, np.asarray(status), col(rmse), col(tv), np.full((r, 3), 100.0),
                     col(margin))


def test_the_rule_keeps_most_then_tracks_best_within_budget() -> None:
    ok4 = ["ok"] * 4
    over = _cand("ctc", 8.0, ok4, [1e-6] * 4, [5000.0] * 4, [0.5] * 4)       # best error, over budget
    few = _cand("ctc", 4.0, ok4, [1e-5] * 4, [100.0] * 4, [0.5, -1, -1, -1])  # within, keeps 1
    most = _cand("ctc", 2.0, ok4, [1e-4] * 4, [100.0] * 4, [0.5, 0.5, 0.5, -1])  # within, keeps 3
    c, verdict = choose([over, few, most], "ctc", 2000.0, 0.9, PSI_INF)
    assert (c, verdict) == (most, "met")
    # Kept equal: the smaller median error wins.
    same = _cand("ctc", 1.0, ok4, [1e-3] * 4, [100.0] * 4, [0.5, 0.5, 0.5, -1])
    assert choose([same, most], "ctc", 2000.0, 0.9, PSI_INF)[0] is most


def test_a_controller_that_does_not_track_never_meets_the_budget() -> None:
    ok4 = ["ok"] * 4
    loose = _cand("ctc", 1.0, ok4, [0.01] * 4, [10.0] * 4, [-1] * 4)  # RMS 2 psi_inf
    looser = _cand("ctc", 2.0, ok4, [0.02] * 4, [10.0] * 4, [-1] * 4)
    c, verdict = choose([looser, loose], "ctc", 2000.0, 0.9, PSI_INF)
    assert (c, verdict) == (loose, NOT_TRACKING)


def test_runs_that_ended_early_count_against_budget_and_tracking() -> None:
    # Budget holds on 3 of 4 runs (one ended early): within at 0.75, not at 0.9.
    c = _cand("ctc", 1.0, ["ok", "ok", "ok", "exit"], [1e-4] * 4, [100.0] * 4, [0.5] * 4)
    assert c.within_budget(2000.0, 0.75) and not c.within_budget(2000.0, 0.9)
    assert c.worst("rmse_ss")[3] == math.inf and c.kept.tolist() == [True, True, True, False]
    # Three of four ended early: the median error is infinite, so it does not track.
    d = _cand("ctc", 1.0, ["ok", "exit", "exit", "exit"], [1e-4] * 4, [100.0] * 4, [0.5] * 4)
    assert not d.tracks(PSI_INF)
    assert choose([d], "ctc", 2000.0, 0.9, PSI_INF)[1] == "NOT met (least over budget)"


def test_a_controller_without_a_rule_is_reported_as_not_tuned() -> None:
    assert not scaling("pp_itsmc_robust")
    c = _cand("pp_itsmc_robust", 1.0, ["ok"] * 2, [1e-5] * 2, [100.0] * 2, [0.5] * 2)
    assert choose([c], "pp_itsmc_robust", 2000.0, 0.9, PSI_INF)[1] == \
        "not tuned (no scaling rule); budget on training: met"
    assert choose([c], "pp_itsmc_robust", 50.0, 0.9, PSI_INF)[1] == \
        "not tuned (no scaling rule); budget on training: NOT met"


def test_a_sweep_without_a_tuning_table_is_refused(tmp_path: Path) -> None:
    f = tmp_path / "train.toml"
    f.write_text(_sweep())
    with pytest.raises(TuningError, match=r"no \[tuning\] table"):
        tune(f, progress=False)
    f.write_text(_sweep(TUNING))
    with pytest.raises(TuningError, match="'ppc' is not a controller"):
        tune(f, names=["ppc"], progress=False)


def test_a_real_training_run_writes_gains_the_rule_scaled(tmp_path: Path) -> None:
    f = tmp_path / "train.toml"
    f.write_text(_sweep(TUNING))
    res = tune(f, tmp_path / "out", progress=False)
    ctc = [c for c in res.candidates if c.controller == "ctc"]
    assert [(c.kappa, c.rho) for c in ctc] == candidates("ctc")
    assert all(c.runs == 2 for c in res.candidates)
    # Every run ran in MuJoCo and produced finite figures.
    assert all(np.isfinite(c.rmse_ss).all() for c in res.candidates if c.completed.all())
    tuned = tomllib.loads((tmp_path / "out" / "tuned.toml").read_text())
    c, verdict = res.chosen["ctc"]
    assert tuned["tuned"]["ctc"]["verdict"] == verdict
    base = dict(parse_sweep_config(_sweep(TUNING)).experiment.get("ctc", {}))
    from prescribed._core import Arm, Controller

    base = Controller("ctc", Arm.default()).params() | base
    want = scaled_params("ctc", base, c.kappa, c.rho)
    assert tuned["params"]["ctc"] == {k: want[k] for k in scaling("ctc")}
    assert "pp_itsmc_robust" not in tuned["params"]  # no rule: nothing to state
    for name in ("tuning.csv", "sensitivity.csv", "config.toml", "README.md"):
        assert (tmp_path / "out" / name).stat().st_size > 0


def test_the_held_out_evaluation_states_the_committed_tuning_s_gains() -> None:
    tuned = tomllib.loads((ROOT / "results" / "tuning" / "harsh" / "tuned.toml").read_text())
    ev = tomllib.loads((CONFIGS_DIR / "eval_harsh_all.toml").read_text())
    assert ev["sweep"]["seed"] not in (tomllib.loads((CONFIGS_DIR / "train_harsh.toml").read_text())["sweep"]["seed"],)
    for name, gains in tuned["params"].items():
        assert ev["params"][name] == gains, name
    train = tomllib.loads((CONFIGS_DIR / "train_harsh.toml").read_text())
    assert ev["design"] == train["design"]
    assert ev["params"]["loop"] == train["params"]["loop"]
    assert set(ev["sweep"]["controllers"]) == set(train["sweep"]["controllers"])


def test_none_within_budget_takes_the_one_closest_to_it() -> None:
    # Every candidate over budget on most runs (ended early: infinitely over at the
    # quantile); the one with the most runs within budget that track is taken, not
    # the grid's first, nor one within budget more often that does not track.
    first = _cand("ctc", 0.25, ["exit"] * 3 + ["ok"], [1e-4] * 4, [100.0] * 4, [0.5] * 4)
    closer = _cand("ctc", 1.0, ["exit"] * 2 + ["ok"] * 2, [1e-4] * 4, [100.0] * 4, [0.5] * 4)
    lost = _cand("ctc", 2.0, ["exit"] + ["ok"] * 3, [1.0] * 4, [100.0] * 4, [-1] * 4)
    c, verdict = choose([first, lost, closer], "ctc", 2000.0, 0.9, PSI_INF)
    assert (c, verdict) == (closer, "NOT met (least over budget)")


def test_a_training_run_that_fails_part_way_leaves_the_previous_results(tmp_path: Path, monkeypatch) -> None:
    from prescribed.sweep import tuning

    f = tmp_path / "train.toml"
    f.write_text(_sweep(TUNING, controllers='["ctc"]'))
    out = tmp_path / "out"
    tune(f, out, progress=False)
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def boom(*a, **k):
        raise RuntimeError("killed while writing")

    monkeypatch.setattr(tuning, "sensitivity_rows", boom)
    with pytest.raises(RuntimeError, match="killed while writing"):
        tune(f, out, overwrite=True, progress=False)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no staging left
