"""The robust controller's comparison tables (``python -m prescribed.sweep.compare``)
on a small torque-limited sweep: every count of the tables is recomputed
from summary.csv; the outcome classes add up to the runs; the feasibility
prediction is MuJoCo's inverse dynamics of each sample's true plant minus the
injected effects; and the stated return time covers every run that widened
and came back."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import mujoco
import numpy as np
import pytest

from prescribed.sweep import compare, plants
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.runner import run_sweep
from prescribed.sweep.sampling import draw_sample
from prescribed.sweep.summary import read_summary

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "py" / "prescribed" / "configs" / "paper.toml"


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    d = tmp_path_factory.mktemp("cmp")
    (d / "s.toml").write_text(textwrap.dedent(f"""
        design = "loop"
        [sweep]
        seed = 3
        samples = 8
        controllers = ["pp_itsmc", "pp_itsmc_robust"]
        experiment = "{PAPER.as_posix()}"
        duration = 1.5
        transient = 0.5
        [params]
        mass_scale = {{ dist = "uniform", low = 1.0, high = 1.6 }}
        payload_mass = {{ dist = "uniform", low = 0.0, high = 3.0 }}
        [params.loop]
        torque_limit = {{ dist = "grid", values = [inf, 150.0] }}
        [params.pp_itsmc_robust]
        widen_recovery = {{ dist = "grid", values = [10.0, 20.0] }}
    """))
    cfg = load_sweep_config(d / "s.toml")
    run_sweep(cfg, d / "out", progress=False, figures=False, report=False)
    compare.write_comparison(d / "out", d / "s.toml")
    return cfg, d / "out", read_summary(d / "out" / "summary.csv")


def _row(md: str, section: str, first: str) -> list[str]:
    part = md.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    for line in part.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells and cells[0] == first:
            return cells
    raise AssertionError(f"no row {first!r} in {section!r}")


def test_outcomes_add_up_and_match_the_summary(swept):
    cfg, out, d = swept
    md = (out / "comparison.md").read_text()
    for label, key in (("PP-ITSMC", "pp_itsmc"), ("PP-ITSMC-ROBUST", "pp_itsmc_robust")):
        cells = _row(md, "All runs", label)
        sel = d["controller"] == label
        n, held = int(cells[1]), int(cells[2].split("/")[0])
        back = int(cells[3].split()[0])
        assert n == sel.sum() == 8
        assert held == int(d["envelope_held"][sel].sum())
        assert held + back + int(cells[4].split()[0]) + int(cells[5]) == n
        assert int(cells[5]) == int((d["status"][sel] != "ok").sum())
    # Only the robust controller widens; the paper's never counts as back.
    assert _row(md, "All runs", "PP-ITSMC")[3] == "0"


def test_widened_runs_are_back_within_the_stated_time(swept):
    _, _, d = swept
    sel = (d["controller"] == "PP-ITSMC-ROBUST") & np.isfinite(d["loop.torque_limit"])
    ok = sel & (d["status"] == "ok") & (d["widen_peak_max"] > 0) & np.isfinite(d["widen_return_max"])
    assert ok.any(), "no run widened and came back: the test plant is too easy"
    assert np.all(d["widen_return_max"][ok] <= d["widen_bound_max"][ok] + 1e-9)
    # No torque limit: never widened, no bound.
    free = (d["controller"] == "PP-ITSMC-ROBUST") & ~np.isfinite(d["loop.torque_limit"])
    assert np.all(d["widen_peak_max"][free] == 0.0) and np.all(d["widen_bound_max"][free] == 0.0)


def test_back_is_judged_on_the_true_error_against_psi_plus_w(swept):
    """Issue #19, point 3: a run counts as widened and back only if its true
    error stayed inside psi + W at every step (widened_held) and was back
    inside psi by the end (true_return finite): the table's count is that
    rule over summary.csv; the controllers that never widen have their
    widened ratio equal to their envelope ratio (W = 0)."""
    _, out, d = swept
    md = (out / "comparison.md").read_text()
    sel = d["controller"] == "PP-ITSMC-ROBUST"
    ok = sel & (d["status"] == "ok") & (d["envelope_held"] == 0)
    back = ok & (d["widened_held"] == 1) & np.isfinite(d["true_return_max"]) & (d["widen_peak_max"] > 0)
    assert int(_row(md, "All runs", "PP-ITSMC-ROBUST")[3].split()[0]) == int(back.sum())
    assert np.all(d["widened_ratio"][sel] <= d["envelope_ratio"][sel] + 1e-12)
    assert np.all((d["widened_held"] == 1) <= (d["status"] == "ok"))
    paper = d["controller"] == "PP-ITSMC"
    np.testing.assert_allclose(d["widened_ratio"][paper], d["envelope_ratio"][paper], rtol=1e-12, atol=1e-15)
    assert np.all(np.isnan(d["true_return_max"][paper]))


def test_feasibility_is_the_true_plant_inverse_dynamics_minus_the_effects(swept):
    cfg, out, d = swept
    peaks = compare.reference_torque_peaks(cfg, [0, 1], step=0.05)
    setup = plants.Setup(cfg)
    for i in (0, 1):
        s = draw_sample(cfg, i)
        m = plants.build_model(cfg, s)
        eff = plants.plant_effects(cfg, s)
        data = mujoco.MjData(m)
        best = 0.0
        for t in np.arange(0.0, cfg.duration, 0.05):
            q, qd, qdd = setup.reference.reference(float(t))
            data.qpos[:], data.qvel[:], data.qacc[:] = q, qd, qdd
            mujoco.mj_inverse(m, data)
            best = max(best, float(np.max(np.abs(data.qfrc_inverse - eff.applied(float(t), q, qd)))))
        assert peaks[i] == pytest.approx(best, rel=1e-12)
    md = (out / "comparison.md").read_text()
    rows = [_row(md, "Under a torque limit", k) for k in ("infeasible", "feasible")]
    assert sum(int(r[1]) for r in rows) == int(((d["controller"] == "PP-ITSMC-ROBUST")
                                               & np.isfinite(d["loop.torque_limit"])).sum())
    assert re.search(r"needs at most [0-9.]+ N m", md)


def test_per_omega_table_covers_every_setting(swept):
    _, out, d = swept
    md = (out / "comparison.md").read_text()
    for w in (10, 20):
        cells = _row(md, "Per `pp_itsmc_robust.widen_recovery`, torque-limited", str(w))
        sel = ((d["controller"] == "PP-ITSMC-ROBUST") & np.isfinite(d["loop.torque_limit"])
               & (d["pp_itsmc_robust.widen_recovery"] == w))
        assert int(cells[2]) == sel.sum()
        # Neither kept nor back: outside otherwise + exits, and how many were predicted infeasible.
        bad = int(cells[5]) + int(cells[6])
        assert cells[7].endswith(f" of {bad}") and 0 <= int(cells[7].split()[0]) <= bad


def test_per_imperfection_rows_give_kept_back_rms_chattering_and_peak(swept):
    _, out, d = swept
    md = (out / "comparison.md").read_text()
    part = md.split("## Per `loop.torque_limit`", 1)[1].split("\n## ", 1)[0]
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in part.splitlines() if line.startswith("| ")]
    found = {(r[0], r[1]): r for r in rows[1:]}
    for label in ("PP-ITSMC", "PP-ITSMC-ROBUST"):
        for value, lim in (("none", np.inf), ("150", 150.0)):
            r = found[(value, label)]
            sel = (d["controller"] == label) & (d["loop.torque_limit"] == lim)
            assert int(r[2].split("/")[0]) == int(d["envelope_held"][sel].sum())
            if label == "PP-ITSMC":  # never widens: no "or back" count
                assert r[3] == "–"
            else:
                o = compare._outcomes(d, sel)
                assert int(r[3].split("/")[0]) == o["held"] + o["widened_back"]
            peak = d["peak_torque_max"][sel]
            assert float(r[6]) == pytest.approx(float(np.median(peak[np.isfinite(peak)])), rel=1e-2)


def test_controller_parameters_of_a_sample_reach_the_robust_controller(swept):
    """`pp_itsmc_robust.widen_recovery` (any key of its table, by path) sets
    the controller's keyword; the loop's delay is the predictor's, and what
    it does not predict the compensator's."""
    import prescribed as pp

    cfg, _, _ = swept
    setup = plants.Setup(cfg)
    defaults = pp.PpItsmcRobust(setup.arm).params()
    for i in range(4):
        s = draw_sample(cfg, i)
        kw = setup.controller(s, "pp_itsmc_robust").params()
        assert kw["widen_recovery"] == s.scalar("pp_itsmc_robust.widen_recovery")
        assert kw["delay_prediction"] == plants.loop_options(cfg, s)["delay_steps"] and kw["compensator_delay"] == 0
        # not named: the controller's defaults
        assert kw["phi_cap"] == defaults["phi_cap"] and kw["plant_gain_min"] == defaults["plant_gain_min"]


def test_paired_ablation_table_counts_lost_and_gained_on_the_same_plants(tmp_path):
    """A sweep paired over ``pp_itsmc_robust.ablation``: each change runs on the
    defaults' plants (same parameters, same noise seed), and the table's
    lost / gained and predicted-infeasible counts are those of summary.csv
    matched plant by plant."""
    (tmp_path / "a.toml").write_text(textwrap.dedent(f"""
        design = "loop"
        [sweep]
        seed = 5
        samples = 12
        controllers = ["pp_itsmc_robust"]
        experiment = "{PAPER.as_posix()}"
        duration = 1.0
        transient = 0.5
        paired = ["pp_itsmc_robust.ablation"]
        [params]
        mass_scale = {{ dist = "uniform", low = 1.0, high = 1.9 }}
        payload_mass = {{ dist = "uniform", low = 0.0, high = 5.0 }}
        [params.loop]
        noise_qd = 1e-4
        torque_limit = {{ dist = "grid", values = [inf, 120.0] }}
        [params.pp_itsmc_robust]
        plant_gain_min = 0.28
        ablation = {{ dist = "grid", values = ["none", "phi_floor_off"] }}
    """))
    cfg = load_sweep_config(tmp_path / "a.toml")
    # The bound reaches the controller: its phi floor is 4.06 with Table I at 1 ms.
    import prescribed as pp

    setup = plants.Setup(cfg)
    s0 = draw_sample(cfg, 0)
    robust = setup.controller(s0, "pp_itsmc_robust")
    assert robust.params()["plant_gain_min"] == 0.28
    assert pp.PpItsmcRobust(setup.arm, **robust.params()).phi_low == pytest.approx([4.0616] * 3, rel=1e-4)
    s8 = next(draw_sample(cfg, i) for i in range(cfg.samples)
              if draw_sample(cfg, i).scalar("pp_itsmc_robust.ablation") == 1)  # phi_floor_off
    assert setup.controller(s8, "pp_itsmc_robust").params()["plant_gain_min"] == 1.0
    run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=False)
    compare.write_comparison(tmp_path / "out", tmp_path / "a.toml")
    d = read_summary(tmp_path / "out" / "summary.csv")
    md = (tmp_path / "out" / "comparison.md").read_text()
    kept = d["envelope_held"].astype(bool)
    by = {(int(d["sample"][k]) // 4, d["loop.torque_limit"][k], d["pp_itsmc_robust.ablation"][k]): k
          for k in range(len(kept))}
    lost = gained = 0
    for (block, lim, code), k in by.items():
        if code != 1:
            continue
        b = by[(block, lim, 0.0)]
        assert d["mass_scale"][k] == d["mass_scale"][b] and d["payload_mass"][k] == d["payload_mass"][b]
        lost += int(kept[b] and not kept[k])
        gained += int(kept[k] and not kept[b])
    row = _row(md, "Ablation", "phi_floor_off (plant_gain_min = 1.0)")
    assert row[7] == f"{lost} / {gained}"
    assert _row(md, "Ablation", "defaults")[7] == "–"
    need = compare._need({**d, "controller": np.full(len(kept), "pp_itsmc_robust")}, cfg)
    assert np.isfinite(need[np.isfinite(d["loop.torque_limit"])]).all()
    back = (d["status"] == "ok") & (d["widen_peak_max"] > 0) & np.isfinite(d["widen_return_max"])
    for code, label in ((0.0, "defaults"), (1.0, "phi_floor_off (plant_gain_min = 1.0)")):
        sel = (d["pp_itsmc_robust.ablation"] == code) & ~kept & ~back
        assert _row(md, "Ablation", label)[6] == f"{int((sel & (need > d['loop.torque_limit'])).sum())} of {int(sel.sum())}"


def test_the_sweep_command_writes_the_comparison_it_links(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "s"
    p = subprocess.run([sys.executable, "-m", "prescribed", "sweep", "sweep_paper", "--samples", "2", "--duration",
                        "0.2", "--shard-size", "2", "--quiet", "--no-figures", "--out", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    text = (out / "comparison.md").read_text()
    assert "PP-ITSMC" in text and "ITSMC" in text


def test_a_refused_design_is_counted_apart_from_the_exits() -> None:
    from prescribed.sweep.outcomes import exits_text, outcomes

    status = np.array(["ok", "envelope_exit", "design_refused", "design_refused", "ok"])
    d = {"status": status, "envelope_held": np.array([1, 0, 0, 0, 0])}
    o = outcomes(d, np.ones(5, dtype=bool))
    assert (o["held"], o["exits"], o["refused"], o["not_back"]) == (1, 1, 2, 1)
    assert o["held"] + o["widened_back"] + o["not_back"] + o["exits"] + o["refused"] == o["n"]
    assert exits_text(o) == "1 (+2 design refused)"
    assert exits_text(outcomes(d, np.array([1, 1, 0, 0, 1], dtype=bool))) == "1"
    # Neither counts as kept or back: both are in the rows the criterion counts against.
    assert o["bad_mask"].tolist() == [False, True, True, True, True]
