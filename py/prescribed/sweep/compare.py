"""The robust controller's comparison tables of a finished sweep
(``python -m prescribed.sweep.compare FOLDER [CONFIG]`` writes ``FOLDER/comparison.md``).

Computed from ``summary.csv`` (and, with the sweep's CONFIG, the true
plants' inverse dynamics for the feasibility table): per controller, the
runs that kept psi(t) (ended ``ok`` with max|e|/psi < 1 on the true state
at every step) with 95 % Wilson intervals, how the others ended (for
``pp_itsmc_robust``: widened under saturation and back at psi(t) by the
end, within its stated return time or not, outside psi otherwise, or an
exit), the RMS error after the transient, the chattering and the peak
torque; the same per value of each loop imperfection (marginal over
everything else), without a torque limit, per compensator omega and per
ablation code (``robust_ablation``: one fix changed alone).
A run that ended early never counts as having kept psi(t).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from .. import io as rio
from ..metrics import wilson_interval
from . import plants
from .config import SweepConfig, load_sweep_config
from .paths import ABLATION_KEY, NO_ABLATION, SAMPLED_TABLES, ablations
from .sampling import draw_sample
from .schema import CONTROLLER_LABELS
from .outcomes import LIMIT, back_text as _back, exits_text, outcomes as _outcomes
from .summary import read_summary

__all__ = ["comparison_markdown", "write_comparison", "LIMIT", "MAX_LEVELS"]

#: A key sampled by path gets a table per value when it takes at most this
#: many values (a grid or a choice, not a continuous draw).
MAX_LEVELS = 12


def _frac(k: int, n: int) -> str:
    if n == 0:
        return "–"
    lo, hi = wilson_interval(int(k), int(n))
    return f"{k}/{n} ({100 * k / n:.1f} %, [{100 * lo:.1f}, {100 * hi:.1f}])"


def _med(x: np.ndarray) -> str:
    x = x[np.isfinite(x)]
    return f"{np.median(x):.3g}" if x.size else "–"


def _value(name: str, v: float, cfg: SweepConfig | None) -> str:
    """A sampled value as the tables write it: the name of a key sampled
    over names, "none" for an optional key's inf, an ablation's keys."""
    spec = next((p for p in cfg.params if p.name == name), None) if cfg is not None else None
    if spec is not None and spec.labels:
        label = spec.labels[int(v)]
        table, key = name.split(".", 1)
        if key == ABLATION_KEY and table not in SAMPLED_TABLES:
            return "defaults" if label == NO_ABLATION else f"{label} ({ablations(table)[label]})"
        return label
    if not math.isfinite(v) and v > 0 and name.split(".")[-1] in ("torque_limit", "encoder_counts", "torque_rate_limit"):
        return "none"
    return f"{v:g}"


def _limited(d: dict[str, np.ndarray]) -> np.ndarray:
    """Rows run under a finite true torque limit."""
    return np.isfinite(d[LIMIT]) if LIMIT in d else np.zeros(len(d["controller"]), bool)


def _widening(d: dict[str, np.ndarray]) -> np.ndarray:
    """Rows of a controller that reports its envelope widening (its state declares it)."""
    return np.isfinite(d["widen_peak_max"]) if "widen_peak_max" in d else np.zeros(len(d["controller"]), bool)


def _levels(d: dict[str, np.ndarray], col: str) -> np.ndarray | None:
    vals = np.unique(d[col])
    return vals if 2 <= vals.size <= MAX_LEVELS else None


def reference_torque_peaks(cfg: SweepConfig, samples: list[int], step: float = 0.005) -> dict[int, float]:
    """The largest |tau_i| the *true* plant of each sample needs to follow
    the reference exactly: MuJoCo's inverse dynamics of the sample's model
    along q_d, q_d', q_d'' every ``step`` s, minus the injected friction and
    disturbance there (``PlantEffects.applied``). Above the torque limit the
    envelope cannot be held there by any controller (the feasibility check's
    first condition, evaluated on the true plant instead of the nominal
    model)."""
    setup = plants.Setup(cfg)
    times = np.arange(0.0, cfg.duration, step)
    q, qd, qdd = setup.reference.sample(times)
    out: dict[int, float] = {}
    for i in samples:
        s = draw_sample(cfg, i)
        m = plants.build_model(cfg, s)
        effects = plants.plant_effects(cfg, s)
        d = mujoco.MjData(m)
        peak = 0.0
        for k, t in enumerate(times):
            d.qpos[:], d.qvel[:], d.qacc[:] = q[k], qd[k], qdd[k]
            mujoco.mj_inverse(m, d)
            need = d.qfrc_inverse - effects.applied(float(t), q[k], qd[k])
            peak = max(peak, float(np.max(np.abs(need))))
        out[int(i)] = peak
    return out


def _need(d: dict[str, np.ndarray], cfg: SweepConfig) -> np.ndarray:
    """Per row, the torque the row's true plant needs on the reference
    (:func:`reference_torque_peaks`; NaN for rows without a torque limit or
    of a controller that does not widen its envelope)."""
    robust = _widening(d) & _limited(d)
    peaks = reference_torque_peaks(cfg, sorted({int(x) for x in d["sample"][robust]})) if robust.any() else {}
    return np.asarray([peaks.get(int(i), np.nan) if r else np.nan for i, r in zip(d["sample"], robust)])


def _feasibility_lines(d: dict[str, np.ndarray], cfg: SweepConfig, need: np.ndarray, c: str) -> list[str]:
    if LIMIT not in d:
        return []
    lim = d[LIMIT]
    robust = (d["controller"] == c) & _widening(d) & _limited(d)
    if not robust.any():
        return []
    infeasible = robust & (need > lim)
    o_in, o_ok = _outcomes(d, infeasible), _outcomes(d, robust & ~infeasible)
    setup = plants.Setup(cfg)
    check = setup.pp.feasibility(setup.reference, setup.q0, setup.qd0, 1e9, horizon=cfg.duration, dt=0.01)
    nominal = float(np.max(check["reference_peak"]))
    limits = np.unique(lim[robust])
    below = limits[limits < nominal]
    verdict = ("predicts every limit of this sweep feasible" if not below.size else
               "predicts the limits " + ", ".join(f"{x:g}" for x in below) + " N m infeasible")
    margin = need[robust & ~infeasible] / lim[robust & ~infeasible]
    lines = ["", f"## Under a torque limit: {c} and the feasibility check", "",
             "A run is *predicted infeasible* when the sample's true plant needs more than the "
             "torque limit to follow the reference exactly (MuJoCo inverse dynamics along q_d every "
             "5 ms, minus the injected friction and disturbance there): then no controller can hold "
             "psi there. The controller's own check on the nominal model "
             f"(`PpItsmc.feasibility`) needs at most {nominal:.4g} N m "
             f"and so {verdict} (it knows neither the payload nor "
             "the mass error). Feasible runs need at most "
             f"{100 * float(np.max(margin)) if margin.size else float('nan'):.0f} % of the limit on the reference.", "",
             "| prediction | runs | kept psi | widened and back | outside psi otherwise | exits |",
             "|---|---:|---|---|---:|---:|"]
    for name, o in [("infeasible", o_in), ("feasible", o_ok)]:
        lines.append(f"| {name} | {o['n']} | {_frac(o['held'], o['n']) if o['n'] else '–'} | {_back(o)} | "
                     f"{o['not_back']} | {exits_text(o)} |")
    return lines


def _key_lines(d: dict[str, np.ndarray], cfg: SweepConfig | None, need: np.ndarray | None, col: str,
               ablation: str | None) -> list[str]:
    """The outcomes of the controller whose key ``col`` the sweep samples,
    per value (and per ablation where the sweep samples that too), on its
    torque-limited runs; of the runs neither kept nor back, how many were
    predicted infeasible."""
    c = col.split(".", 1)[0]
    rows = (d["controller"] == c) & _limited(d)
    codes = np.unique(d[ablation]) if ablation is not None else np.array([np.nan])
    infeasible = (need > d[LIMIT]) if need is not None else None
    lines = ["", f"## Per `{col}`, torque-limited runs ({c})", "",
             "| value | change from the defaults | runs | kept psi | widened and back | "
             "outside psi otherwise | exits | outside or exits, predicted infeasible |",
             "|---:|---|---:|---|---|---:|---:|---:|"]
    for w in np.unique(d[col]):
        for code in codes:
            sel = rows & (d[col] == w)
            if ablation is not None:
                sel &= d[ablation] == code
            o = _outcomes(d, sel)
            inf = "–"
            if infeasible is not None:
                bad = o["not_back"] + o["exits"] + o["refused"]
                inf = f"{int((sel & infeasible & o['bad_mask']).sum())} of {bad}"
            change = _value(ablation, float(code), cfg) if ablation is not None else "defaults"
            lines.append(f"| {_value(col, float(w), cfg)} | {change} | {o['n']} | {_frac(o['held'], o['n'])} | "
                         f"{_back(o)} | {o['not_back']} | {exits_text(o)} | {inf} |")
    return lines


def _pairs(d: dict[str, np.ndarray], cfg: SweepConfig | None, sel: np.ndarray,
           base: np.ndarray, col: str) -> tuple[int, int] | None:
    """On a sweep paired over the ablation column ``col``: of the plants both
    the rows ``sel`` and the defaults' rows ``base`` ran, how many the
    defaults kept psi on and ``sel`` did not (lost), and the reverse
    (gained). Rows are matched on every parameter column but ``col`` (the
    paired draws are equal bit for bit). None when the sweep is not paired so."""
    if cfg is None or col not in cfg.paired:
        return None
    cols = [c for c in cfg.columns() if c != col]
    key = lambda k: tuple(float(d[c][k]) for c in cols)  # noqa: E731
    kept = d["envelope_held"].astype(bool)
    ref = {key(k): kept[k] for k in np.flatnonzero(base)}
    lost = gained = 0
    for k in np.flatnonzero(sel):
        other = ref.get(key(k))
        if other is None:
            continue
        lost += int(other and not kept[k])
        gained += int(kept[k] and not other)
    return lost, gained


def _ablation_lines(d: dict[str, np.ndarray], cfg: SweepConfig | None, need: np.ndarray | None,
                    col: str) -> list[str]:
    c = col.split(".", 1)[0]
    infeasible = (need > d[LIMIT]) if need is not None else np.zeros(len(d["controller"]), bool)
    robust = d["controller"] == c
    spec = next((p for p in cfg.params if p.name == col), None) if cfg is not None else None
    none = float(spec.labels.index(NO_ABLATION)) if spec is not None and NO_ABLATION in spec.labels else np.nan
    base = robust & (d[col] == none)
    lines = ["", f"## Ablation ({c}, one part changed alone: `{col}`)", "",
             "Per change: the outcomes; of the runs neither kept nor back (outside psi otherwise, "
             "or exits), how many were predicted infeasible (the torque limit below what the true "
             "plant needs on the reference; `–`: no feasibility data); on a sweep paired over the changes (`[sweep] paired`), against the "
             "defaults on the same plants and noise, the runs the change lost (defaults kept psi, "
             "the change did not) and gained.", "",
             "| change from the defaults | runs | kept psi | widened and back | outside psi otherwise | exits "
             "| outside or exits, predicted infeasible | vs defaults: lost / gained | RMS e ss median | chattering median "
             "| peak torque median |",
             "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for v in np.unique(d[col]):
        sel = robust & (d[col] == v)
        o = _outcomes(d, sel)
        bad = o["bad_mask"]
        inf = f"{int((bad & infeasible).sum())} of {int(bad.sum())}" if need is not None else "–"
        pr = _pairs(d, cfg, sel, base, col) if v != none else None
        vs = f"{pr[0]} / {pr[1]}" if pr is not None else "–"
        lines.append(f"| {_value(col, float(v), cfg)} | {o['n']} | {_frac(o['held'], o['n'])} | "
                     f"{o['widened_back']} | {o['not_back']} | {exits_text(o)} | {inf} | {vs} | "
                     f"{_med(d['rmse_ss_worst'][sel])} | {_med(d['chattering_ss_total'][sel])} | "
                     f"{_med(d['peak_torque_max'][sel])} |")
    return lines


def comparison_markdown(folder: Path, cfg: SweepConfig | None = None) -> str:
    d = read_summary(folder / "summary.csv")
    present = set(d["controller"])
    ctrls = [c for c, lab in CONTROLLER_LABELS.items() if lab in present or c in present]
    known = set(CONTROLLER_LABELS) | set(CONTROLLER_LABELS.values())
    ctrls += sorted(x for x in present if x not in known)  # controllers written in Python, by label
    d["controller"] = np.asarray([{lab: c for c, lab in CONTROLLER_LABELS.items()}.get(x, x)
                                  for x in d["controller"]])
    lines = [f"# Controller comparison: `{folder.name}`", "",
             "Generated by `python -m prescribed.sweep.compare` from `summary.csv` "
             f"({len(d['controller'])} runs). *Kept psi* = ended ok and max|e|/psi(t) < 1 on the "
             "true state at every step; brackets: 95 % Wilson interval. For a controller that widens "
             "its envelope (pp_itsmc_robust), runs "
             "that ended ok outside psi(t) and widened it under torque saturation are *back* when, "
             "on the true error, they stayed inside the widened envelope psi + W at every step and "
             "were back inside psi (to 1e-3 psi_inf) by the end (how many did so within the "
             "controller's stated return time `widen_bound`, and the largest true return time from "
             "the last saturated call); *outside psi otherwise* = the true error left psi + W, was "
             "not back by the end, or left psi without widening.", ""]
    hdr = "| controller | runs | kept psi | outside psi, widened and back | outside psi otherwise | exits | RMS e ss worst joint, median (rad) | chattering ss, median (N m/s) | peak torque median / max (N m) |"
    lines += ["## All runs", "", hdr, "|---|---:|---|---|---:|---:|---:|---:|---:|"]
    for c in ctrls:
        sel = d["controller"] == c
        o = _outcomes(d, sel)
        back = _back(o)
        pk = d["peak_torque_max"][sel]
        otherwise = f"{o['not_back']} ({o['left_widened']} left psi + W)" if o["left_widened"] else f"{o['not_back']}"
        lines.append(f"| {CONTROLLER_LABELS.get(c, c)} | {o['n']} | {_frac(o['held'], o['n'])} | {back} | "
                     f"{otherwise} | {exits_text(o)} | {_med(d['rmse_ss_worst'][sel])} | "
                     f"{_med(d['chattering_ss_total'][sel])} | {_med(pk)} / {np.nanmax(pk):.3g} |")
    lim = _limited(d)
    if LIMIT in d and lim.any() and not lim.all():
        lines += ["", "## Without a torque limit", "", "| controller | kept psi |", "|---|---|"]
        for c in ctrls:
            sel = (d["controller"] == c) & ~lim
            lines.append(f"| {CONTROLLER_LABELS.get(c, c)} | {_frac(int(d['envelope_held'][sel].astype(bool).sum()), int(sel.sum()))} |")
    keyed = [c for c in d if "." in c and c.split(".", 1)[0] not in ("plant", "model") and _levels(d, c) is not None]
    for p in keyed:
        vals = _levels(d, p)
        assert vals is not None
        lines += ["", f"## Per `{p}` (marginal over everything else)", "",
                  "| value | controller | kept psi | kept psi, or widened and back (true error) | "
                  "RMS e ss worst joint, median (rad) | chattering ss, median (N m/s) | peak torque, median (N m) |",
                  "|---|---|---|---|---:|---:|---:|"]
        for v in vals:
            for c in ctrls:
                if p.split(".", 1)[0] in CONTROLLER_LABELS and p.split(".", 1)[0] != c:
                    continue  # a controller's key: that controller's rows
                sel = (d["controller"] == c) & (d[p] == v)
                o = _outcomes(d, sel)
                either = _frac(o["held"] + o["widened_back"], o["n"]) if _widening(d)[sel].any() else "–"
                lines.append(f"| {_value(p, float(v), cfg)} | {CONTROLLER_LABELS.get(c, c)} | "
                             f"{_frac(o['held'], o['n'])} | {either} | "
                             f"{_med(d['rmse_ss_worst'][sel])} | {_med(d['chattering_ss_total'][sel])} | "
                             f"{_med(d['peak_torque_max'][sel])} |")
    need = None
    if cfg is not None:
        need = _need(d, cfg)
        for c in ctrls:
            lines += _feasibility_lines(d, cfg, need, c)
    ablation_cols = [p for p in keyed if p.endswith("." + ABLATION_KEY)]
    for p in keyed:
        table = p.split(".", 1)[0]
        if table in CONTROLLER_LABELS and p not in ablation_cols and _limited(d).any() \
                and _widening(d)[d["controller"] == table].any():
            abl = next((a for a in ablation_cols if a.startswith(table + ".")), None)
            lines += _key_lines(d, cfg, need, p, abl)
    for p in ablation_cols:
        lines += _ablation_lines(d, cfg, need, p)
    return "\n".join(lines) + "\n"


def write_comparison(folder: str | Path, config: str | Path | None = None) -> Path:
    """``FOLDER/comparison.md``; with the sweep's ``config`` also the
    feasibility table of the torque-limited runs."""
    folder = Path(folder)
    cfg = load_sweep_config(config) if config is not None else None
    return rio.atomic_write_text(folder / "comparison.md", comparison_markdown(folder, cfg))


if __name__ == "__main__":  # pragma: no cover
    print(write_comparison(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None))
