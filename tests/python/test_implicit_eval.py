"""The implicit reaching law from Python and on the frozen evaluation
(issue #19, point 4; docs/implicit_sta.md).

- ``reaching_discretisation`` through the bindings: the default is not
  written out, ``"implicit"`` is and reads back; the implicit controller's
  first call is the explicit one's (the step's limit h -> 0), its later
  calls differ.
- Each ``eval_X_implicit.toml`` (and its ``_horizon`` and ``_estimate``
  variants) is ``eval_X.toml`` on the same samples: the same seed, sample
  count and design, every shared parameter's draw and the noise seed equal
  sample by sample, pp_itsmc_robust alone with its declared ablation
  (``implicit_no_cap``, ``implicit_horizon_no_cap``,
  ``implicit_estimate_no_cap``, ``implicit_estimate_floor_no_cap``), and the
  same criterion written in the file.
- The second fresh seeds (``eval_fresh2_X`` and its ``_floor`` copy): each
  pair shares ``eval_X``'s family, cells and design on a seed no other file
  uses, sample by sample, with the variant's criterion the explicit form's
  kept fraction as committed in its results.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

import prescribed as pp
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.runner import run_sweep
from prescribed.sweep.sampling import draw_sample

ROOT = Path(__file__).resolve().parents[2]
CONFIGS = ROOT / "py" / "prescribed" / "configs"
EVALS = ["eval_harsh", "eval_stress_delay", "eval_stress_noise", "eval_stress_mass"]


def test_the_key_through_the_bindings():
    arm = pp.Arm.default()
    for cls in (pp.PpItsmc, pp.PpItsmcRobust):
        assert "reaching_discretisation" not in cls(arm).params()
        assert "reaching_discretisation" not in cls(arm, reaching_discretisation="explicit").params()
        c = cls(arm, reaching_discretisation="implicit")
        assert c.params()["reaching_discretisation"] == "implicit"
        assert 'reaching_discretisation = "implicit"' in c.params_toml()
    q_ref = np.array([0.1, 0.2, 0.3])
    q = q_ref + np.array([0.05, -0.02, 0.03])
    zero = np.zeros(3)
    exp_, imp = pp.PpItsmc(arm), pp.PpItsmc(arm, reaching_discretisation="implicit")
    assert np.array_equal(exp_.torque(0.0, q, zero, q_ref, zero, zero), imp.torque(0.0, q, zero, q_ref, zero, zero))
    a = exp_.torque(1e-3, q, zero, q_ref, zero, zero)
    b = imp.torque(1e-3, q, zero, q_ref, zero, zero)
    assert not np.array_equal(a, b)


#: Each variant's file suffix and the ablation it runs (docs/implicit_sta.md:
#: the plain form, I15's horizon, I16's horizon with the estimate, and that
#: with I17's floor of both laws).
VARIANTS = {"implicit": "implicit_no_cap", "horizon": "implicit_horizon_no_cap",
            "estimate": "implicit_estimate_no_cap", "floor": "implicit_estimate_floor_no_cap"}


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name", EVALS)
def test_the_implicit_eval_file_runs_the_same_samples(name, variant):
    base = load_sweep_config(CONFIGS / f"{name}.toml")
    imp = load_sweep_config(CONFIGS / f"{name}_{variant}.toml")
    assert (imp.seed, imp.samples, imp.grid_size) == (base.seed, base.samples, base.grid_size)
    assert imp.controllers == ("pp_itsmc_robust",) and "pp_itsmc_robust" in base.controllers
    v = f"{name}_{variant}"
    raw = {n: tomllib.loads((CONFIGS / f"{n}.toml").read_text(encoding="utf-8")) for n in (name, v)}
    assert raw[name]["design"] == raw[v]["design"]
    assert raw[name]["params"] == {k: x for k, x in raw[v]["params"].items() if k != "pp_itsmc_robust"}
    assert raw[v]["params"]["pp_itsmc_robust"] == {"ablation": {"dist": "grid", "values": [VARIANTS[variant]]}}
    assert imp.expect is not None and imp.expect["controller"] == "pp_itsmc_robust" and imp.expect["why"]
    # Every variant is held to the same criterion as the plain form's file.
    plain = load_sweep_config(CONFIGS / f"{name}_implicit.toml")
    assert imp.expect["kept_fraction_min"] == plain.expect["kept_fraction_min"]
    names = [p.name for p in base.params]
    for i in range(0, base.samples, max(1, base.samples // 40)):
        a, b = draw_sample(base, i), draw_sample(imp, i)
        assert a.noise_seed == b.noise_seed
        for n in names:
            assert np.array_equal(a.values[n], b.values[n]), (name, i, n)


def test_the_implicit_eval_runs_a_smoke_sample(tmp_path):
    cfg = load_sweep_config(CONFIGS / "eval_harsh_implicit.toml", samples=2, duration=0.2, transient=0.1)
    res = run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=False)
    assert list(res.summary["controller"]) == ["PP-ITSMC-ROBUST"] * 2
    assert set(res.summary["status"]) <= {"ok", "envelope_exit"}


def test_the_horizon_and_the_estimate_through_the_bindings():
    arm = pp.Arm.default()
    c = pp.PpItsmcRobust(arm)
    assert "implicit_horizon" not in c.params() and "estimate_bandwidth" not in c.params()
    c = pp.PpItsmcRobust(arm, reaching_discretisation="implicit", phi_cap=0.0, implicit_horizon=3.0,
                         estimate_bandwidth=50.0)
    assert c.params()["implicit_horizon"] == 3.0 and c.params()["estimate_bandwidth"] == 50.0
    names = [n for n, _unit in c.state_names()]
    assert [f"w_est_{i}" for i in (1, 2, 3)] == [n for n in names if n.startswith("w_est")]
    for bad in ({"implicit_horizon": 0.5}, {"estimate_bandwidth": -1.0}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            pp.PpItsmcRobust(arm, reaching_discretisation="implicit", **bad)
    with pytest.raises(ValueError, match="estimate_bandwidth"):
        pp.PpItsmcRobust(arm, estimate_bandwidth=50.0)
    # The estimate needs a previous call: the first call is the horizon's alone (the
    # explicit output, h = 0), and once the estimate has a period to go on it moves the output.
    q_ref = np.array([0.1, 0.2, 0.3])
    q = q_ref + np.array([0.05, -0.02, 0.03])
    zero = np.zeros(3)
    h = pp.PpItsmcRobust(arm, reaching_discretisation="implicit", phi_cap=0.0, implicit_horizon=3.0)
    outs = [[ctrl.torque(t, q + 0.01 * t, zero, q_ref, zero, zero) for t in (0.0, 1e-3, 2e-3)] for ctrl in (h, c)]
    assert np.array_equal(outs[0][0], outs[1][0])
    assert not np.array_equal(outs[0][2], outs[1][2])


def test_the_fresh_seed_pair_runs_the_same_samples():
    """eval_fresh_harsh (the capped explicit form) and its estimate file share
    eval_harsh's family and design on a seed of their own, sample by sample."""
    base = load_sweep_config(CONFIGS / "eval_fresh_harsh.toml")
    est = load_sweep_config(CONFIGS / "eval_fresh_harsh_estimate.toml")
    harsh = load_sweep_config(CONFIGS / "eval_harsh.toml")
    used = {load_sweep_config(p).seed for p in CONFIGS.glob("*.toml")
            if p.stem.startswith(("eval_", "sweep_", "train_")) and not p.stem.startswith("eval_fresh_")}
    assert base.seed == est.seed and base.seed not in used
    assert (base.samples, base.grid_size) == (est.samples, est.grid_size) == (harsh.samples, harsh.grid_size)
    raw = {n: tomllib.loads((CONFIGS / f"{n}.toml").read_text(encoding="utf-8"))
           for n in ("eval_harsh", "eval_fresh_harsh", "eval_fresh_harsh_estimate")}
    assert raw["eval_harsh"]["design"] == raw["eval_fresh_harsh"]["design"] == raw["eval_fresh_harsh_estimate"]["design"]
    assert raw["eval_harsh"]["params"] == raw["eval_fresh_harsh"]["params"]
    assert raw["eval_fresh_harsh_estimate"]["params"]["pp_itsmc_robust"] == {
        "ablation": {"dist": "grid", "values": ["implicit_estimate_no_cap"]}}
    for i in range(0, base.samples, 9):
        a, b = draw_sample(base, i), draw_sample(est, i)
        assert a.noise_seed == b.noise_seed
        for p in base.params:
            assert np.array_equal(a.values[p.name], b.values[p.name]), (i, p.name)


#: The evaluations run again on the second fresh seeds: the four above and the
#: two stress families (lag, coloured noise) no earlier variant ran on.
FRESH2 = EVALS + ["eval_stress_lag", "eval_stress_colour"]


@pytest.mark.parametrize("name", FRESH2)
def test_the_second_fresh_seed_pairs_run_the_same_samples(name):
    """eval_fresh2_X (the capped explicit form) and eval_fresh2_X_floor share
    eval_X's family, cells and design on a seed of their own, sample by
    sample; the variant's criterion is the explicit form's committed kept
    fraction (rounded down to 4 digits)."""
    import json

    base = load_sweep_config(CONFIGS / f"eval_fresh2_{name[5:]}.toml")
    var = load_sweep_config(CONFIGS / f"eval_fresh2_{name[5:]}_floor.toml")
    ref = load_sweep_config(CONFIGS / f"{name}.toml")
    others = {load_sweep_config(p).seed for p in CONFIGS.glob("*.toml")
              if p.stem.startswith(("eval_", "sweep_", "train_")) and not p.stem.startswith(f"eval_fresh2_{name[5:]}")}
    assert base.seed == var.seed and base.seed not in others
    assert (base.samples, base.grid_size) == (var.samples, var.grid_size) == (ref.samples, ref.grid_size)
    stems = (name, f"eval_fresh2_{name[5:]}", f"eval_fresh2_{name[5:]}_floor")
    raw = {n: tomllib.loads((CONFIGS / f"{n}.toml").read_text(encoding="utf-8")) for n in stems}
    assert raw[stems[0]]["design"] == raw[stems[1]]["design"] == raw[stems[2]]["design"]
    assert raw[stems[0]]["params"] == raw[stems[1]]["params"]
    assert raw[stems[2]]["params"]["pp_itsmc_robust"] == {
        "ablation": {"dist": "grid", "values": ["implicit_estimate_floor_no_cap"]}}
    assert base.controllers == var.controllers == ("pp_itsmc_robust",)
    explicit = json.loads((ROOT / "results" / "sweeps" / f"eval_fresh2_{name[5:]}" / "results.json")
                          .read_text(encoding="utf-8"))["stats"]["PP-ITSMC-ROBUST"]
    assert var.expect is not None and var.expect["controller"] == "pp_itsmc_robust"
    assert var.expect["kept_fraction_min"] == math.floor(explicit["held"] / explicit["runs"] * 1e4) / 1e4
    for i in range(0, base.samples, 7):
        a, b = draw_sample(base, i), draw_sample(var, i)
        assert a.noise_seed == b.noise_seed
        for p in base.params:
            assert np.array_equal(a.values[p.name], b.values[p.name]), (i, p.name)
