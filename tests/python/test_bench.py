"""The bench command runs end to end and writes its table (no timing is
asserted: speed is measured by the bench, never by tests)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from prescribed.bench import format_table, run_bench

ROWS = [
    "bare native",
    "bare python",
    "python-driven closed loop",
    "python-driven, bound MjData",
    "native closed loop",
    "native closed loop, paired chunks",
    "numpy controller loop",
    "sweep, no control (per sim-step)",
    "sweep, controlled (per sim-step)",
]


def test_bench_writes_every_row(tmp_path):
    out = tmp_path / "bench.json"
    res = run_bench(steps=300, nsim=4, sweep_seconds=0.05, repeats=1, out=out)
    saved = json.loads(out.read_text())
    assert saved["rows"] == res["rows"]
    assert [r["path"] for r in res["rows"]] == ROWS
    for r in res["rows"]:
        assert math.isfinite(r["us_per_step"]) and r["us_per_step"] > 0, r
    assert {r["ratio_to"] for r in res["rows"]} == {"bare native", "bare native, paired chunks", "sweep, no control"}
    paired = res["paired"]
    assert paired["pairs"] == 1 and paired["chunk_steps"] == 300  # one chunk pair per round of 300 steps
    q1, q3 = paired["ratio_quartiles"]
    assert q1 <= paired["ratio_median"] <= q3
    assert len(res["control_law"]) == 2
    table = format_table(res)
    for name in ROWS:
        assert name in table


def test_bench_command_writes_into_the_folder_named_default_outside_results(tmp_path, monkeypatch):
    from prescribed.__main__ import main

    monkeypatch.chdir(tmp_path)
    small = ["bench", "--steps", "200", "--nsim", "2", "--sweep-seconds", "0.02", "--repeats", "1"]
    assert main(small) == 0  # default folder, in the working directory
    assert sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*")) == [
        "prescribed-bench", "prescribed-bench/bench.json"]
    assert main(small + ["--out", "mine/b"]) == 0
    assert json.loads((tmp_path / "mine" / "b" / "bench.json").read_text())["rows"]
    assert main(small + ["--out", "results/bench.json"]) == 2  # a file name is refused, not made a folder
    assert not (tmp_path / "results").exists()


def test_a_run_that_stopped_controlling_is_refused_not_timed():
    from prescribed.bench import check_controlled_throughout
    from prescribed.instep import layout

    header = layout(3)["header"]
    ud = np.zeros((3, layout(3)["total"]))
    ud[:, header["calls"]] = 100.0
    check_controlled_throughout(ud, header, 100)  # all ran 100 controlled steps
    ud[1, header["status"]] = 1.0  # left its envelope
    ud[1, header["calls"]] = 42.0
    with pytest.raises(RuntimeError, match=r"simulation 1 ended 'envelope_exit' after 42 of 100 .*1 of 3"):
        check_controlled_throughout(ud, header, 100)
    ud[1] = ud[0]
    ud[2, header["calls"]] = 99.0  # one step short
    with pytest.raises(RuntimeError, match=r"simulation 2 ended 'ok' after 99 of 100"):
        check_controlled_throughout(ud, header, 100)
