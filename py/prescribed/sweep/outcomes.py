"""How a sweep's runs ended, judged on the true error (issue #19, point 3),
from ``summary.csv``'s columns: the one rule behind the comparison tables
(:mod:`prescribed.sweep.compare`) and the pre-registered criteria
(:mod:`prescribed.sweep.expect`).

- *kept psi*: ended ``ok`` and the true error inside psi(t) at every step
  (``envelope_held``);
- *widened and back*: for a controller that widens its envelope under
  torque saturation (``pp_itsmc_robust``), ended ``ok`` outside psi but with
  the true error inside the widened envelope psi + W at every step
  (``widened_held``), widened (w > 0) and back inside psi, to 1e-3 psi_inf,
  by the end (``true_return_max`` finite); whether within the controller's
  stated return time (``widen_bound_max``);
- *outside psi otherwise*: the true error left psi + W, was not back by the
  end, or left psi without widening;
- *exits*: ended early (never counted as kept or back); a run whose design
  the experiment's schema refused (``design_refused``) never started and is
  counted apart (:func:`exits_text`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["outcomes", "back_text", "exits_text", "LIMIT"]

#: The summary column of the true loop's torque limit.
LIMIT = "loop.torque_limit"


def outcomes(d: dict[str, np.ndarray], sel: np.ndarray) -> dict[str, Any]:
    """How the runs ``sel`` ended, judged on the true error (issue #19,
    point 3): kept psi; outside psi but widened (w > 0), with the true error
    inside the widened envelope psi + W at every step (``widened_held``) and
    back at psi by the end (``true_return`` finite), and how many of those
    were back within the stated return time (``widen_bound``); outside psi
    otherwise (the true error left psi + W, not back by the end, or never
    widened), and of those how many left psi + W; exits (a run that ended
    early never counts as kept); refused (its design was refused: it never
    ran, and never counts as kept)."""
    held = d["envelope_held"][sel].astype(bool)
    ok = d["status"][sel] == "ok"
    refused = d["status"][sel] == "design_refused"
    nan = np.full(int(sel.sum()), np.nan)
    ret = d["true_return_max"][sel] if "true_return_max" in d else nan
    bound = d["widen_bound_max"][sel] if "widen_bound_max" in d else nan
    peak = d["widen_peak_max"][sel] if "widen_peak_max" in d else nan
    inside_w = d["widened_held"][sel].astype(bool) if "widened_held" in d else np.zeros(len(nan), bool)
    widened = ok & ~held & inside_w & np.isfinite(ret) & (peak > 0)
    bad = np.zeros(len(sel), dtype=bool)
    bad[np.flatnonzero(sel)] = (ok & ~held & ~widened) | ~ok
    return {
        "n": int(sel.sum()),
        "held": int(held.sum()),
        "widened_back": int(widened.sum()),
        "within_bound": int((widened & (ret <= bound + 1e-9)).sum()),
        "return_max": float(np.max(ret[widened])) if widened.any() else float("nan"),
        "not_back": int((ok & ~held & ~widened).sum()),
        "left_widened": int((ok & ~held & (peak > 0) & ~inside_w).sum()),
        # Ended early after starting; a design the schema refused never started.
        "exits": int((~ok & ~refused).sum()),
        "refused": int(refused.sum()),
        # Over every row: the rows of sel neither kept nor back (outside otherwise, or exits).
        "bad_mask": bad,
    }


def back_text(o: dict[str, Any]) -> str:
    """The *widened and back* cell of a table row of :func:`outcomes`."""
    if not o["widened_back"]:
        return "0"
    return f"{o['widened_back']} ({o['within_bound']} within the stated time; max {o['return_max']:.3g} s)"


def exits_text(o: dict[str, Any]) -> str:
    """The *exits* cell of a table row of :func:`outcomes`: the runs that
    ended early, and apart from them the runs whose design was refused."""
    return f"{o['exits']} (+{o['refused']} design refused)" if o["refused"] else str(o["exits"])
