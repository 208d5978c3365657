"""Issue #19, point 4: the implicit reaching law with no phi cap against the
capped explicit form on the frozen evaluation, sample by sample and cell by
cell.

For each held-out sweep ``eval_X`` the file ``eval_X_implicit`` runs
pp_itsmc_robust with the declared ablation ``implicit_no_cap`` on the same
seed, samples, plants, noise and design. This script reads both sweeps'
``summary.csv`` (the explicit one regenerated from ``eval_X.toml``; every
sampled column must agree row for row, which shows the samples are the
same), and writes ``results/sweeps/eval_implicit/comparison.md`` and
``comparison.json``: per sweep and per value of each grid parameter
(a cell), pp_itsmc_robust's kept psi (with the 95 % Wilson interval) for
each form, over all runs and over the feasible ones (the true plant needs
at most the torque limit on the reference:
``prescribed.sweep.compare.reference_torque_peaks``), the medians of the
steady-state RMS error, TV(tau)/s and peak torque, and the samples one
form kept and the other did not.

    python tools/compare_implicit.py EXPLICIT_ROOT IMPLICIT_ROOT OUT [--variant horizon|estimate|floor] [eval_X ...]

with ``EXPLICIT_ROOT/eval_X/summary.csv`` and
``IMPLICIT_ROOT/eval_X_implicit/summary.csv`` (with ``--variant horizon``:
``eval_X_horizon``, the implicit law over I15's 3-period horizon; with
``--variant estimate``: ``eval_X_estimate``, that with I16's low-passed
disturbance estimate; with ``--variant floor``: ``eval_X_floor``, that with
I17's floor of both laws).
"""

from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np

from prescribed.metrics import wilson_interval
from prescribed.sweep.compare import reference_torque_peaks
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.summary import read_summary

SWEEPS = ("eval_harsh", "eval_stress_delay", "eval_stress_noise", "eval_stress_mass")
LABEL = "PP-ITSMC-ROBUST"
LIMIT = "loop.torque_limit"
CONFIGS = Path(__file__).resolve().parents[1] / "py" / "prescribed" / "configs"
RESULTS = Path(__file__).resolve().parents[1] / "results" / "sweeps"
# Each variant's folder suffix, title and what it runs.
VARIANTS = {
    "implicit": ("The implicit reaching law (no phi cap)",
                 "the declared ablation `implicit_no_cap`: `reaching_discretisation = \"implicit\"`, `phi_cap = 0`"),
    "horizon": ("The implicit reaching law over a 3-period horizon (no phi cap)",
                "the declared ablation `implicit_horizon_no_cap`: `implicit_no_cap` with `implicit_horizon = 3`, I15's rule d + 1 for the "
                "design's 2 ms (docs/implicit_sta.md)"),
    "estimate": ("The implicit reaching law over a 3-period horizon with a low-passed disturbance estimate (no phi cap)",
                 "the declared ablation `implicit_estimate_no_cap`: `implicit_horizon = 3` and "
                 "`estimate_bandwidth = 50`, I16's rules (docs/implicit_sta.md), no phi cap"),
    "floor": ("The implicit reaching law over a 3-period horizon with the estimate and the floor of both laws (no phi cap)",
              "the declared ablation `implicit_estimate_floor_no_cap`: `implicit_estimate_no_cap` with "
              "`floor_both_laws = true`, I17's floor (docs/implicit_sta.md), no phi cap"),
}


def _rows(folder: Path) -> dict[str, np.ndarray]:
    d = read_summary(folder / "summary.csv")
    sel = d["controller"] == LABEL
    return {k: np.asarray(v)[sel] for k, v in d.items()}


def _med(x: np.ndarray) -> float:
    x = x[np.isfinite(x)]
    return float(np.median(x)) if x.size else math.nan


def _stats(d: dict[str, np.ndarray], sel: np.ndarray, feasible: np.ndarray) -> dict[str, Any]:
    held = d["envelope_held"].astype(bool)
    n, k = int(sel.sum()), int((held & sel).sum())
    nf, kf = int((sel & feasible).sum()), int((held & sel & feasible).sum())
    lo, hi = wilson_interval(k, n) if n else (math.nan, math.nan)
    lof, hif = wilson_interval(kf, nf) if nf else (math.nan, math.nan)
    return {
        "runs": n, "kept": k, "wilson_95": [lo, hi],
        "feasible": nf, "kept_feasible": kf, "wilson_95_feasible": [lof, hif],
        "exits": int((sel & (d["status"] != "ok")).sum()),
        "rmse_ss_median": _med(d["rmse_ss_worst"][sel]),
        "tv_per_s_median": _med(d["chattering_ss_total"][sel]),
        "peak_torque_median": _med(d["peak_torque_max"][sel]),
    }


def _levels(x: np.ndarray) -> list[float]:
    return sorted({float(v) for v in x})


_ROW = re.compile(r"^\| (?:(?P<value>[^|]+) \| )?PP-ITSMC-ROBUST \|(?: \d+ \|)? (?P<k>\d+)/(?P<n>\d+) \((?P<f>[\d.]+) %, "
                  r"\[(?P<lo>[\d.]+), (?P<hi>[\d.]+)\]\) \|(?P<rest>.*)$")


def committed(name: str) -> dict[str, dict[str, Any]]:
    """pp_itsmc_robust's cells of the committed ``results/sweeps/NAME/comparison.md``
    (the capped explicit form as it was run and committed): per cell, kept
    k/n with its Wilson interval and the medians of RMS, TV/s and peak torque."""
    text = (RESULTS / name / "comparison.md").read_text(encoding="utf-8")
    out: dict[str, dict[str, Any]] = {}
    section = None
    for line in text.splitlines():
        if line.startswith("## "):
            m = re.match(r"## Per `([^`]+)`", line)
            section = "all" if line.startswith("## All runs") else (m.group(1) if m else None)
            continue
        m = _ROW.match(line)
        if not m or section is None:
            continue
        cells = [c.strip() for c in m.group("rest").split("|") if c.strip()]
        nums = [float(c.split("/")[0]) if c != "–" else math.nan for c in cells[-3:]]
        key = "all" if section == "all" else f"{section} = {m.group('value').strip()}"
        if key in out:
            continue
        out[key] = {"runs": int(m.group("n")), "kept": int(m.group("k")),
                    "wilson_95": [float(m.group("lo")) / 100, float(m.group("hi")) / 100],
                    "feasible": 0, "kept_feasible": 0, "wilson_95_feasible": [math.nan, math.nan],
                    "rmse_ss_median": nums[0], "tv_per_s_median": nums[1], "peak_torque_median": nums[2],
                    "source": f"results/sweeps/{name}/comparison.md"}
    return out


def compare(name: str, exp_root: Path, imp_root: Path, variant: str = "implicit") -> dict[str, Any]:
    cfg = load_sweep_config(CONFIGS / f"{name}.toml")
    i = _rows(imp_root / f"{name}_{variant}")
    if not (exp_root / name / "summary.csv").is_file():
        return compare_committed(name, cfg, i)
    e = _rows(exp_root / name)
    assert np.array_equal(e["sample"], i["sample"]), name
    shared = [c for c in e if c in i and c not in ("controller", "message") and not c.startswith("pp_itsmc_robust.")
              and c in cfg.columns()]
    for c in shared:  # the same samples: every sampled column agrees
        a, b = np.asarray(e[c], dtype=float), np.asarray(i[c], dtype=float)
        assert np.array_equal(a, b, equal_nan=True), f"{name}: column {c} differs"
    feasible = _feasible(cfg, e)
    cells: list[dict[str, Any]] = []
    everything = np.ones(len(e["sample"]), dtype=bool)
    cells.append({"cell": "all", "explicit": _stats(e, everything, feasible),
                  "implicit": _stats(i, everything, feasible)})
    for p in cfg.grid:
        for col in [c for c in cfg.columns() if c == p.name or c.startswith(p.name + "_")][:1]:
            x = np.asarray(e[col], dtype=float)
            levels = _levels(x)
            if len(levels) < 2:
                continue
            for v in levels:
                sel = x == v
                cells.append({"cell": f"{p.name} = {p.text_of(v)}", "explicit": _stats(e, sel, feasible),
                              "implicit": _stats(i, sel, feasible)})
    he, hi_ = e["envelope_held"].astype(bool), i["envelope_held"].astype(bool)

    def listed(mask: np.ndarray) -> list[dict[str, Any]]:
        return [{"sample": int(e["sample"][k]), "feasible": bool(feasible[k]),
                 "explicit": [str(e["status"][k]), float(e["envelope_ratio"][k])],
                 "implicit": [str(i["status"][k]), float(i["envelope_ratio"][k])]}
                for k in np.flatnonzero(mask)]

    return {"sweep": name, "samples": int(len(e["sample"])), "cells": cells, "paired": True,
            "lost": listed(he & ~hi_), "gained": listed(~he & hi_), "exits": _exits(i)}


def _exits(d: dict[str, np.ndarray]) -> dict[str, float] | None:
    """When the variant's runs left the envelope: the end times of its
    ``envelope_exit`` runs."""
    t = np.asarray(d["t_end"], dtype=float)[np.asarray(d["status"]) == "envelope_exit"]
    if not t.size:
        return None
    q = np.percentile(t, [0, 25, 50, 75, 100])
    return {"n": int(t.size), "min": float(q[0]), "q25": float(q[1]), "median": float(q[2]),
            "q75": float(q[3]), "max": float(q[4])}


def _feasible(cfg: Any, d: dict[str, np.ndarray]) -> np.ndarray:
    if LIMIT in d and np.isfinite(np.asarray(d[LIMIT], dtype=float)).any():
        lim = np.asarray(d[LIMIT], dtype=float)
        peaks = reference_torque_peaks(cfg, [int(s) for s in d["sample"]])
        need = np.asarray([peaks[int(s)] for s in d["sample"]])
        return ~(need > lim)
    return np.ones(len(d["sample"]), dtype=bool)


def compare_committed(name: str, cfg: Any, i: dict[str, np.ndarray]) -> dict[str, Any]:
    """The implicit sweep's cells against the committed explicit ones (no
    per-run explicit summary: cell counts only, no per-sample pairing)."""
    feasible = _feasible(cfg, i)
    old = committed(name)
    cells = [{"cell": "all", "explicit": old["all"], "implicit": _stats(i, np.ones(len(i["sample"]), bool), feasible)}]
    for p in cfg.grid:
        if p.name not in i:
            continue
        x = np.asarray(i[p.name], dtype=float)
        levels = _levels(x)
        if len(levels) < 2:
            continue
        for v in levels:
            key = f"{p.name} = {p.text_of(v)}"
            if key in old:
                cells.append({"cell": key, "explicit": old[key], "implicit": _stats(i, x == v, feasible)})
    return {"sweep": name, "samples": int(len(i["sample"])), "cells": cells, "paired": False,
            "lost": [], "gained": []}


def _frac(k: int, n: int, w: list[float]) -> str:
    return f"{k}/{n} ({100 * w[0]:.1f}–{100 * w[1]:.1f})" if n else "–"


def markdown(results: list[dict[str, Any]], variant: str = "implicit") -> str:
    title, what = VARIANTS[variant]
    lines = [f"# {title} against the capped explicit form, held-out evaluation",
             "",
             "Generated by `tools/compare_implicit.py` from the `summary.csv` of each `eval_*` sweep "
             f"(pp_itsmc_robust, the capped explicit form) and of its `eval_*_{variant}` copy ({what}), on the "
             "same samples (every sampled column checked equal row for row). *Kept* = ended ok with "
             "max|e|/psi(t) < 1 on the true state at every step, with the 95 % Wilson interval in %; "
             "*feasible* = the true plant needs at most the torque limit on the reference. RMS = median "
             "steady-state RMS error of the worst joint (rad); TV/s = median total variation of the torque "
             "per second after the transient, summed over joints (N m/s); peak = median peak |tau| (N m).",
             ""]
    for r in results:
        lines += [f"## `{r['sweep']}` ({r['samples']} samples)", "",
                  "| cell | kept, explicit | kept, implicit | kept/feasible, explicit | kept/feasible, implicit | "
                  "RMS exp / imp | TV/s exp / imp | peak exp / imp |",
                  "|---|---|---|---|---|---|---|---|"]
        for c in r["cells"]:
            a, b = c["explicit"], c["implicit"]
            mark = "" if b["kept"] >= a["kept"] else " **fewer**"
            lines.append(
                f"| {c['cell']} | {_frac(a['kept'], a['runs'], a['wilson_95'])} | "
                f"{_frac(b['kept'], b['runs'], b['wilson_95'])}{mark} | "
                f"{_frac(a['kept_feasible'], a['feasible'], a['wilson_95_feasible'])} | "
                f"{_frac(b['kept_feasible'], b['feasible'], b['wilson_95_feasible'])} | "
                f"{a['rmse_ss_median']:.3g} / {b['rmse_ss_median']:.3g} | "
                f"{a['tv_per_s_median']:.3g} / {b['tv_per_s_median']:.3g} | "
                f"{a['peak_torque_median']:.3g} / {b['peak_torque_median']:.3g} |")
        ex = r.get("exits")
        if ex:
            lines += ["", f"Envelope exits of the `{variant}` form: {ex['n']} runs, at t = {ex['median']:.2f} s "
                      f"(median; 25–75 %: {ex['q25']:.2f}–{ex['q75']:.2f} s; range {ex['min']:.2f}–{ex['max']:.2f} s)."]
        if not r["paired"]:
            lines += ["", "The explicit form's cells are those of the committed "
                      f"`results/sweeps/{r['sweep']}/comparison.md` (its feasible counts are not in that file: –); "
                      "the samples are the same, but the per-run explicit summary was not regenerated, so the "
                      "samples each form kept alone are not listed.", ""]
            continue
        for key, what in (("lost", "kept by the explicit form only"), ("gained", "kept by the implicit form only")):
            xs = r[key]
            lines += ["", f"{len(xs)} samples {what}" + (": " + ", ".join(
                f"{x['sample']} ({'feasible' if x['feasible'] else 'infeasible'}; explicit {x['explicit'][0]} "
                f"{x['explicit'][1]:.3g}, implicit {x['implicit'][0]} {x['implicit'][1]:.3g})" for x in xs)
                if xs else "") + "."]
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    args = list(argv[1:])
    variant = "implicit"
    if "--variant" in args:
        k = args.index("--variant")
        variant = args[k + 1]
        del args[k:k + 2]
    if variant not in VARIANTS:
        raise SystemExit(f"--variant must be one of {sorted(VARIANTS)}, not {variant!r}")
    exp_root, imp_root, out = (Path(a) for a in args[:3])
    names = args[3:] or list(SWEEPS)
    results = [compare(n, exp_root, imp_root, variant) for n in names]
    out.mkdir(parents=True, exist_ok=True)
    (out / "comparison.json").write_text(json.dumps(results, indent=1, allow_nan=True) + "\n", encoding="utf-8")
    (out / "comparison.md").write_text(markdown(results, variant), encoding="utf-8")
    print(out / "comparison.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
