"""tools/instep_floor.py's summary of the timed modes (the tool builds the
``instep-floor`` extension and times it, which no test does: speed is
never asserted)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("instep_floor", ROOT / "tools" / "instep_floor.py")
floor = importlib.util.module_from_spec(spec)
spec.loader.exec_module(floor)


def test_summarise_pairs_each_round_with_its_bare_time_and_adds_layer_by_layer():
    steps = 1000
    times = {
        "bare": [2.0e-3, 4.0e-3, 2.2e-3],
        "empty": [2.1e-3, 4.2e-3, 2.2e-3],
        "law": [2.6e-3, 5.0e-3, 2.9e-3],
        "full": [2.8e-3, 5.6e-3, 3.3e-3],
    }
    s = floor.summarise(times, steps)
    assert list(s) == ["bare", "empty", "law", "full"]
    assert s["bare"]["ratio_median"] == 1.0 and "adds_over_bare" not in s["bare"]
    # law's per-round ratios 1.3, 1.25, 2.9/2.2: the median pairs a round's
    # slow bare time with its own slow law time.
    assert s["law"]["ratio_median"] == pytest.approx(1.3)
    assert s["law"]["ratio_of_minima"] == pytest.approx(1.3)
    assert s["law"]["us_per_step_min"] == pytest.approx(2.6)
    assert s["law"]["us_per_step_median"] == pytest.approx(2.9)
    assert s["law"]["adds_over_empty"] == pytest.approx(1.3 - 1.05)
    assert s["full"]["adds_over_law"] == pytest.approx(1.4 - 1.3)
    lo, hi = s["full"]["ratio_quartiles"]
    assert lo <= s["full"]["ratio_median"] <= hi


def test_summarise_refuses_modes_with_different_round_counts():
    with pytest.raises(ValueError, match="one time per round"):
        floor.summarise({"bare": [1.0, 1.0], "law": [1.3]}, 10)


def test_the_modes_are_the_ones_the_extension_reads():
    src = (ROOT / "src" / "mujoco" / "floor.rs").read_text()
    for mode in floor.MODES:
        if mode not in ("bare", "full"):
            assert f'"{mode}" => Some(Floor::' in src, mode


def test_combine_takes_the_median_of_the_runs_paired_medians():
    runs = [{"mujoco": "4.2.0", "steps": 20000, "rounds": 15,
             "modes": {"bare": {"ratio_median": 1.0, "us_per_step_median": 2.0},
                       "law": {"ratio_median": r, "us_per_step_median": 2.0 * r},
                       "full": {"ratio_median": f, "us_per_step_median": 2.0 * f}}}
            for r, f in ((1.27, 1.38), (1.26, 1.40), (1.29, 1.37))]
    c = floor.combine(runs, ["a.json", "b.json", "c.json"])
    assert list(c["modes"]) == ["bare", "law", "full"]
    assert c["modes"]["law"]["ratio_median_per_run"] == [1.27, 1.26, 1.29]
    assert c["modes"]["law"]["ratio_median_of_runs"] == 1.27
    assert c["modes"]["full"]["adds_over_law"] == pytest.approx(1.38 - 1.27)
    assert c["modes"]["law"]["adds_us_over_bare"] == pytest.approx(2.0 * 0.27)
    assert c["runs"] == ["a.json", "b.json", "c.json"] and c["mujoco"] == ["4.2.0"]
