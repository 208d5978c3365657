"""The bench command runs end to end and writes its table (no timing is
asserted: speed is measured by the bench, never by tests)."""

from __future__ import annotations

import json
import math

from prescribed.bench import format_table, run_bench

ROWS = [
    "bare native",
    "bare python",
    "python-driven closed loop",
    "python-driven, bound MjData",
    "native closed loop",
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
    assert {r["ratio_to"] for r in res["rows"]} == {"bare native", "sweep, no control"}
    assert len(res["control_law"]) == 2
    table = format_table(res)
    for name in ROWS:
        assert name in table
