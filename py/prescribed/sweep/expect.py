"""``[expect]``: a sweep's success criterion, written in the sweep file
before the run (issue #19, point 2), judged on what the run gave.

The criterion: the fraction of ``controller``'s runs that kept psi(t) on the
true state at every step (``envelope_held`` of ``summary.csv``: ended ``ok``
with max|e|/psi < 1; a run that ended early, diverged or whose design was
refused never counts as kept) is at least ``kept_fraction_min``. With
``counts = "kept_or_back"``, a run that widened its envelope under torque
saturation counts too when its true error stayed inside psi + W at every
step and was back inside psi by the end (:func:`.outcomes.outcomes`). The
run says how it came out: pass or fail on the observed fraction, and the
95 % Wilson interval (with ``among = "feasible"``, over the runs whose true
plant can follow the reference within the torque limit), so a reader sees whether the lower bound clears it too.
"""

from __future__ import annotations

from typing import Any, Mapping, Optional

import numpy as np

from ..metrics import wilson_interval
from .config import CONTROLLER_LABELS, SweepConfig
from .outcomes import LIMIT, outcomes


def feasible(cfg: SweepConfig, summary: Mapping[str, np.ndarray], sel: np.ndarray) -> np.ndarray:
    """Over every row, whether the sample's true plant can follow the
    reference within the run's true torque limit (MuJoCo's inverse dynamics
    along q_d minus the injected effects,
    :func:`prescribed.sweep.compare.reference_torque_peaks`); rows without a
    limit are feasible. Computed for the rows ``sel``, False elsewhere."""
    from .compare import reference_torque_peaks

    lim = np.asarray(summary[LIMIT], dtype=float) if LIMIT in summary else np.full(len(sel), np.inf)
    samples = sorted({int(x) for x in np.asarray(summary["sample"])[sel]})
    peaks = reference_torque_peaks(cfg, samples) if samples else {}
    need = np.asarray([peaks.get(int(i), np.inf) if s else np.inf for i, s in zip(summary["sample"], sel)])
    return sel & ((need <= lim) | ~np.isfinite(lim))

__all__ = ["judge", "markdown", "feasible"]


def judge(cfg: SweepConfig, summary: Mapping[str, np.ndarray]) -> Optional[dict[str, Any]]:
    """The outcome of the sweep's ``[expect]`` (None: it states none)."""
    if cfg.expect is None:
        return None
    c = cfg.expect["controller"]
    label = CONTROLLER_LABELS.get(c, c)
    sel = np.asarray(summary["controller"] == label)
    among = cfg.expect.get("among", "all")
    if among == "feasible":
        sel = sel & feasible(cfg, summary, sel)
    n = int(sel.sum())
    counts = cfg.expect.get("counts", "kept")
    if counts == "kept":
        kept = int(np.asarray(summary["envelope_held"])[sel].astype(bool).sum())
        what = "kept psi"
    else:
        o = outcomes({k: np.asarray(v) for k, v in summary.items()}, np.asarray(sel))
        kept = o["held"] + o["widened_back"]
        what = "kept psi, or widened it and came back with the true error inside psi + W,"
    lo, hi = wilson_interval(kept, n) if n else (float("nan"), float("nan"))
    need = float(cfg.expect["kept_fraction_min"])
    frac = kept / n if n else float("nan")
    return {
        "controller": c,
        "counts": counts,
        "what": what,
        "among": among,
        "criterion": f"{what} in at least {need:g} of the "
                     + ("runs" if among == "all" else "feasible runs (the true plant can follow the reference "
                                                     "within the torque limit)"),
        "kept_fraction_min": need,
        "runs": n,
        "kept": kept,
        "kept_fraction": frac,
        "wilson_95": [lo, hi],
        "passed": bool(n and frac >= need),
        "wilson_lower_clears": bool(n and lo >= need),
        "why": cfg.expect.get("why", ""),
    }


def markdown(outcome: Mapping[str, Any]) -> list[str]:
    """The README's section on the pre-registered criterion."""
    c = CONTROLLER_LABELS.get(outcome["controller"], outcome["controller"])
    lo, hi = outcome["wilson_95"]
    verdict = "**PASSED**" if outcome["passed"] else "**FAILED**"
    lines = ["## Pre-registered criterion", "",
             f"Written in the sweep file before the run (`[expect]`): {c} {outcome['criterion']}"
             + (f" ({outcome['why']})" if outcome["why"] else "") + ".", "",
             f"{verdict}: {c} {outcome.get('what', 'kept psi')} in {outcome['kept']} of {outcome['runs']} "
             f"{'runs' if outcome.get('among', 'all') == 'all' else 'feasible runs'} "
             f"({100 * outcome['kept_fraction']:.1f} %, 95 % Wilson interval {100 * lo:.1f}–{100 * hi:.1f} %); "
             f"the interval's lower bound {'clears' if outcome['wilson_lower_clears'] else 'does not clear'} "
             f"{outcome['kept_fraction_min']:g}.", ""]
    return lines
