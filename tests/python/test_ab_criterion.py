"""tools/ab_criterion.py's parsing: cargo's executables, criterion's medians,
the A/B rows and callgrind's torque_into counts (the tool itself builds two
commits and times them, which no test does: speed is never asserted)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("ab_criterion", ROOT / "tools" / "ab_criterion.py")
ab = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ab)


def test_executables_reads_the_bench_artifacts_of_cargo_json():
    lines = [
        json.dumps({"reason": "compiler-artifact", "target": {"name": "prescribed", "kind": ["lib"]},
                    "executable": None}),
        "not json: a build script's line",
        json.dumps({"reason": "compiler-artifact", "target": {"name": "controller_step", "kind": ["bench"]},
                    "executable": "/t/release/deps/controller_step-1"}),
        json.dumps({"reason": "compiler-artifact", "target": {"name": "baseline_step", "kind": ["bench"]},
                    "executable": "/t/release/deps/baseline_step-2"}),
        json.dumps({"reason": "build-finished", "success": True}),
    ]
    assert ab.executables("\n".join(lines)) == {
        "controller_step": Path("/t/release/deps/controller_step-1"),
        "baseline_step": Path("/t/release/deps/baseline_step-2"),
    }
    with pytest.raises(SystemExit, match="baseline_step"):
        ab.executables(lines[2])


def test_criterion_medians_reads_each_benchs_estimate(tmp_path):
    for name, ns in (("pp_itsmc_step", 306.8), ("rnea_into", 135.8)):
        d = tmp_path / name / "new"
        d.mkdir(parents=True)
        (d / "estimates.json").write_text(json.dumps({"median": {"point_estimate": ns}, "mean": {"point_estimate": 1.0}}))
    (tmp_path / "report").mkdir()  # criterion's other folders are not benches
    assert ab.criterion_medians(tmp_path) == {"pp_itsmc_step": 306.8, "rnea_into": 135.8}


def test_rows_give_minima_medians_and_ratios_per_bench():
    rounds = {
        "before": [{"controller_step": {"pp_itsmc_step": 400.0, "old_only": 1.0}},
                   {"controller_step": {"pp_itsmc_step": 342.0}},
                   {"controller_step": {"pp_itsmc_step": 500.0}}],
        "after": [{"controller_step": {"pp_itsmc_step": 306.8, "new_only": 2.0}},
                  {"controller_step": {"pp_itsmc_step": 450.0}},
                  {"controller_step": {"pp_itsmc_step": 320.0}}],
    }
    table = {r["bench"]: r for r in ab.rows(rounds)}
    pp = table["pp_itsmc_step"]
    assert pp["before_ns"] == [400.0, 342.0, 500.0] and pp["after_ns"] == [306.8, 450.0, 320.0]
    assert pp["before_min_ns"] == 342.0 and pp["after_min_ns"] == 306.8
    assert pp["after_over_before_min"] == pytest.approx(306.8 / 342.0)
    assert pp["after_over_before_median"] == pytest.approx(320.0 / 400.0)
    # a bench only one build has gets its times and no ratio
    assert table["new_only"]["before_ns"] == [] and "after_over_before_min" not in table["new_only"]
    assert table["old_only"]["after_ns"] == [] and "after_over_before_min" not in table["old_only"]


def test_torque_into_cost_sums_the_calls_into_torque_into():
    listing = "\n".join([
        "291,567,324 (52.05%)  >   /w/src/control/mod.rs:prescribed::control::Controller::torque_into (131,071x)",
        "291,567,324 (52.05%)  => /w/src/control/mod.rs:prescribed::control::Controller::torque_into (131,071x)",
        "  1,000 ( 0.01%)  >   /w/src/control/mod.rs:<X as prescribed::control::Controller>::torque_into (10x)",
        "  9,999 ( 0.01%)  >   /w/src/model/dynamics.rs:prescribed::model::rnea_into (131,071x)",
    ])
    assert ab.torque_into_cost(listing) == (291_567_324 + 1_000, 131_071 + 10)
