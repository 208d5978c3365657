"""``summary.csv``: one row per (sample, controller), in sample order.

Columns, in order:

- ``sample``, ``controller`` (label: ``ITSMC``, ``PP-ITSMC``);
- the sampled parameters (:meth:`prescribed.sweep.config.SweepConfig.columns`:
  ``mass_scale`` or ``mass_scale_1..n``, ``com_shift_x..`` ...; every
  parameter, varied or not, so a row alone describes its set-up);
- ``status``: ``ok``, ``envelope_exit``, ``diverged``, or ``design_refused``
  (not run: the sweep's design gives a controller the schema refuses); ``t_end`` (s: the
  exit time, else the last control step's), ``exit_joint`` (1-based, 0 if
  none), ``exit_e``, ``exit_psi``, ``exit_v`` (at an exit, else nan),
  ``steps`` (control steps taken);
- ``envelope_ratio``: max over t and joints of ``e/(delta_u psi)`` and
  ``-e/(delta_l psi)`` on the *true* error (``max|e|/psi`` with the paper's
  delta = 1), including the exiting step; >= 1 means the error left the
  envelope; ``envelope_held``: 1 if the run ended ``ok`` with a ratio < 1,
  else 0; ``envelope_ratio_ss``: max over joints of max|e| after the
  transient over psi_inf (how much of the steady-state band the error
  uses; nan if the run ended before the transient was over);
  ``widened_ratio``, ``widened_held``: the same on the true error against
  the *widened* envelope psi + W the controller stated at each step
  (issue #19, point 3; W = 0 for a controller that never widens, so then
  the same as ``envelope_ratio`` up to rounding);
- headline aggregates over joints: ``rmse_ss_worst`` (rad, max over
  joints of the RMS error after the transient), ``max_abs_error_ss_worst``,
  ``chattering_ss_total`` (N m/s, sum over joints of the torque's total
  variation per second after the transient), ``peak_torque_max`` (N m),
  ``control_energy_total`` (N^2 m^2 s), ``settling_time_max`` (s),
  ``widen_peak_max``, ``widen_return_max``, ``widen_bound_max`` (the
  widening as the controller reports it) and ``true_return_max`` (s: the
  return to psi measured on the true error, from the last saturated call to
  the last step outside psi by 1e-3 psi_inf; inf: not back at the end);
- per joint ``j``: ``rmse_j``, ``rmse_ss_j``, ``max_abs_error_j``,
  ``max_abs_error_ss_j``, ``iae_j``, ``settling_time_j``,
  ``envelope_margin_j``, ``chattering_ss_j``, ``control_energy_j``,
  ``peak_torque_j``, ``widen_peak_j``, ``widen_return_j``, ``widen_bound_j``,
  ``widened_envelope_margin_j``, ``true_return_j`` (the online metrics of :func:`prescribed.batch.run_batch`,
  same definitions as :mod:`prescribed.metrics`);
- ``message``: how the run ended, in words.

Floats are written with ``repr`` (the shortest exact round trip), ``nan``/``inf`` as such;
the file is a pure function of the shard results, so it is byte-identical
however the sweep was run.
"""

from __future__ import annotations

import csv
import io as _io
import math
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from .. import io as rio
from .._core import ENVELOPE_TABLE
from .config import CONTROLLER_LABELS, SweepConfig

__all__ = [
    "METRICS",
    "HEADLINE",
    "STRING_COLUMNS",
    "summary_columns",
    "summary_rows",
    "write_summary",
    "read_summary",
    "controller_stats",
]

#: Per-joint online metrics, in column order.
METRICS = (
    "rmse", "rmse_ss", "max_abs_error", "max_abs_error_ss", "iae", "settling_time",
    "envelope_margin", "chattering_ss", "control_energy", "peak_torque",
    "widen_peak", "widen_return", "widen_bound",
    "widened_envelope_margin", "true_return",
)
#: Aggregates over joints: (column, metric, reduction).
HEADLINE = (
    ("rmse_ss_worst", "rmse_ss", "max"),
    ("max_abs_error_ss_worst", "max_abs_error_ss", "max"),
    ("chattering_ss_total", "chattering_ss", "sum"),
    ("peak_torque_max", "peak_torque", "max"),
    ("control_energy_total", "control_energy", "sum"),
    ("settling_time_max", "settling_time", "max"),
    ("widen_peak_max", "widen_peak", "max"),
    ("widen_return_max", "widen_return", "max"),
    ("widen_bound_max", "widen_bound", "max"),
    ("true_return_max", "true_return", "max"),
)
STATUS_COLUMNS = ("status", "t_end", "exit_joint", "exit_e", "exit_psi", "exit_v", "steps",
                  "envelope_ratio", "envelope_held", "envelope_ratio_ss", "widened_ratio", "widened_held")
STRING_COLUMNS = ("controller", "status", "message")
INT_COLUMNS = ("sample", "exit_joint", "steps", "envelope_held", "widened_held")


def summary_columns(cfg: SweepConfig) -> list[str]:
    cols = ["sample", "controller"] + cfg.columns() + list(STATUS_COLUMNS)
    cols += [c for c, _, _ in HEADLINE]
    cols += [f"{m}_{j}" for m in METRICS for j in range(1, cfg.n + 1)]
    cols.append("message")
    return cols


def _reduce(x: np.ndarray, how: str) -> float:
    if how == "sum":
        return float(np.sum(x))  # nan if any joint is nan
    return float(np.max(x))


def envelope_ratio(margins: np.ndarray, status: str, exit_v: float, delta_l: float, delta_u: float) -> float:
    """1 - min margin over joints, and the exiting step's |v|/delta."""
    r = float(np.max(1.0 - np.asarray(margins, dtype=float))) if np.size(margins) else math.nan
    if status == "envelope_exit" and math.isfinite(exit_v):
        rx = exit_v / delta_u if exit_v >= 0 else -exit_v / delta_l
        r = rx if not math.isfinite(r) else max(r, rx)
    return r


def summary_rows(cfg: SweepConfig, shards: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Rows of every shard, in (sample, controller) order."""
    pp = cfg.experiment[ENVELOPE_TABLE]  # the envelope every run is judged by
    dl, du = float(pp["delta_l"]), float(pp["delta_u"])
    psi_inf = np.asarray(pp["psi_inf"], dtype=float)
    pcols = cfg.columns()
    order = {k: j for j, k in enumerate(cfg.runs)}
    rows = []
    for sh in shards:
        m = len(sh["sample"])
        params = np.asarray(sh["params"])
        for r in range(m):
            ctrl = str(sh["controller"][r])
            status = str(sh["status"][r])
            row: dict[str, Any] = {"sample": int(sh["sample"][r]), "controller": CONTROLLER_LABELS.get(ctrl, ctrl)}
            row.update({c: float(v) for c, v in zip(pcols, params[r])})
            ev = float(sh["exit_values"][r, 2])
            ratio = envelope_ratio(sh["metrics"]["envelope_margin"][r], status, ev, dl, du)
            row.update(
                status=status,
                t_end=float(sh["t_end"][r]),
                exit_joint=int(sh["exit_joint"][r]),
                exit_e=float(sh["exit_values"][r, 0]),
                exit_psi=float(sh["exit_values"][r, 1]),
                exit_v=ev,
                steps=int(sh["steps"][r]),
                envelope_ratio=ratio,
                envelope_held=int(status == "ok" and ratio < 1.0),
                envelope_ratio_ss=float(np.max(np.asarray(sh["metrics"]["max_abs_error_ss"][r]) / psi_inf)),
            )
            wratio = envelope_ratio(sh["metrics"]["widened_envelope_margin"][r], status, ev, dl, du)
            row.update(widened_ratio=wratio, widened_held=int(status == "ok" and wratio < 1.0))
            for col, met, how in HEADLINE:
                row[col] = _reduce(sh["metrics"][met][r], how)
            for met in METRICS:
                for j, v in enumerate(sh["metrics"][met][r], start=1):
                    row[f"{met}_{j}"] = float(v)
            row["message"] = str(sh["message"][r])
            row["_order"] = (row["sample"], order[ctrl])
            rows.append(row)
    rows.sort(key=lambda x: x["_order"])
    for row in rows:
        del row["_order"]
    return rows


def _cell(v: Any) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, (bool, np.bool_)):
        return str(int(v))
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    f = float(v)
    if math.isnan(f):
        return "nan"
    if math.isinf(f):
        return "inf" if f > 0 else "-inf"
    return repr(f)  # the shortest text that reads back as exactly this double


def render_summary(columns: Sequence[str], rows: Sequence[Mapping[str, Any]]) -> str:
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        w.writerow([_cell(row[c]) for c in columns])
    return buf.getvalue()


def write_table(path: Any, columns: Sequence[str], rows: Sequence[Mapping[str, Any]]) -> Path:
    """Any table of mixed text/number columns, atomically, floats in
    round-trip form (the summary's writer: ``compare``'s and ``tune``'s tables)."""
    return rio.atomic_write_text(path, render_summary(columns, rows))


def write_summary(path: Any, cfg: SweepConfig, rows: Sequence[Mapping[str, Any]]) -> Path:
    """Write ``summary.csv`` atomically."""
    return rio.atomic_write_text(path, render_summary(summary_columns(cfg), rows))


def read_summary(path: Any) -> dict[str, np.ndarray]:
    """Columns of a summary: float arrays, int arrays for the integer
    columns, string arrays for ``controller``, ``status``, ``message``."""
    with open(path, newline="", encoding="utf-8") as f:
        r = csv.reader(f)
        header = next(r)
        data = list(r)
    out: dict[str, np.ndarray] = {}
    for j, c in enumerate(header):
        col = [row[j] for row in data]
        if c in STRING_COLUMNS:
            out[c] = np.array(col, dtype=object)
        elif c in INT_COLUMNS:
            out[c] = np.array([int(x) for x in col], dtype=np.int64)
        else:
            out[c] = np.array([float(x) for x in col], dtype=float)
    return out


def _q(x: np.ndarray, q: float) -> float:
    x = x[np.isfinite(x)]
    return float(np.quantile(x, q)) if x.size else math.nan


def controller_stats(summary: Mapping[str, np.ndarray], label: str) -> dict[str, Any]:
    """Headline numbers of one controller over the sweep."""
    sel = summary["controller"] == label
    st = summary["status"][sel]
    ratio = summary["envelope_ratio"][sel]
    held = summary["envelope_held"][sel]
    n = int(sel.sum())
    out: dict[str, Any] = {
        "runs": n,
        "ok": int((st == "ok").sum()),
        "envelope_exit": int((st == "envelope_exit").sum()),
        "diverged": int((st == "diverged").sum()),
        **({"design_refused": int((st == "design_refused").sum())} if (st == "design_refused").any() else {}),
        "held": int(held.sum()),
        "held_fraction": float(held.mean()) if n else math.nan,
        "worst_envelope_ratio": float(np.nanmax(ratio)) if n and np.isfinite(ratio).any() else math.nan,
        "median_envelope_ratio": _q(ratio, 0.5),
        "envelope_ratio_ss": {"median": _q(summary["envelope_ratio_ss"][sel], 0.5),
                              "max": _q(summary["envelope_ratio_ss"][sel], 1.0)},
    }
    for col in ("rmse_ss_worst", "chattering_ss_total", "peak_torque_max"):
        x = summary[col][sel]
        out[col] = {"median": _q(x, 0.5), "p95": _q(x, 0.95), "max": _q(x, 1.0),
                    "finite": int(np.isfinite(x).sum())}
    if n:
        k = int(np.nanargmax(np.where(np.isfinite(ratio), ratio, -np.inf))) if np.isfinite(ratio).any() else 0
        out["worst_sample"] = int(summary["sample"][sel][k])
    return out
