"""Search for a robust sampled-data certificate of pp_itsmc_robust's linear
surface loop (issue #19, point 7), and measure what blocks one.

    .venv/bin/pip install cvxpy clarabel     # the SDP solver: not a dependency of the package
    .venv/bin/python tools/surface_certificate.py [--out results/analysis/surface_certificate.json]

The loop is the shipped frozen design's (``eval_harsh_all.toml``'s [design]:
a 2-period delay, predicted; ``plant_gain_min`` 0.28), at the 1 ms control
period, ``PpItsmcRobust.surface_loop_matrix``. For each box of (b, phi) it
solves, in coordinates balanced by ``scipy.linalg.matrix_balance`` (a
diagonal similarity, which changes no eigenvalue), the LMI

    maximise t  s.t.  I <= P <= kappa I,  W_v' P W_v - P <= -t I  at every vertex v

(:mod:`prescribed.certificate`: the vertices enclose the box) with Clarabel.
t > 0 is a common quadratic Lyapunov function: stability under any
variation of (b, phi) inside the box. It then looks for the opposite: a
periodic switching between two (b, phi) of the box, each held m steps, whose
product has a spectral radius above 1, which proves that no certificate for
arbitrary variation exists on that box. Writes the result JSON
(balanced-coordinate P of each certified box, its scaling, t, kappa; each
infeasible box's best t; the growing switching sequences) atomically.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import scipy.linalg as sl

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "py"))

from prescribed.certificate import Box, check, vertex_matrices  # noqa: E402
from prescribed.io import atomic_write_text  # noqa: E402

#: The boxes tried: the design's (b from plant_gain_min to the lightest
#: plant's 2, phi from its floor to its cap), slices of it, and small boxes.
BOXES = [
    ("design box", (0.28, 2.0), None, 4, 4),
    ("b = 1 +- 5 %, phi floor to cap", (0.95, 1.05), None, 1, 8),
    ("b 0.5 to 2, phi 5.5 to 6.5", (0.5, 2.0), (5.5, 6.5), 4, 1),
    ("b = 1 +- 5 %, phi floor to 6", (0.95, 1.05), ("floor", 6.0), 1, 4),
    ("b 0.8 to 1.25, phi 5.5 to 6.5", (0.8, 1.25), (5.5, 6.5), 4, 1),
]
KAPPA = 1e5


def design_controller() -> Any:
    from prescribed.sweep import plants
    from prescribed.sweep.config import load_sweep_config
    from prescribed.sweep.sampling import draw_sample

    cfg = load_sweep_config(ROOT / "py/prescribed/configs/eval_harsh_all.toml")
    return plants.Setup(cfg).controller(draw_sample(cfg, 0), "pp_itsmc_robust"), float(cfg.dt)


def lmi(vertices: list[np.ndarray], scale: np.ndarray, kappa: float) -> tuple[str, float, np.ndarray | None]:
    import cvxpy as cp

    ti, t_ = np.diag(1.0 / scale), np.diag(scale)
    w = [ti @ a @ t_ for a in vertices]
    m = w[0].shape[0]
    p = cp.Variable((m, m), symmetric=True)
    t = cp.Variable()
    cons = [p >> np.eye(m), p << kappa * np.eye(m)] + [a.T @ p @ a - p << -t * np.eye(m) for a in w]
    prob = cp.Problem(cp.Maximize(t), cons)
    prob.solve(solver="CLARABEL")
    return prob.status, float(t.value), (None if p.value is None else np.asarray(p.value))


def switching(loop: Any, b: tuple[float, float], phi: tuple[float, float]) -> dict[str, Any]:
    """The fastest-growing periodic switching between two points of a 4 x 4
    grid of the box, each held m1, m2 steps: rho(A2^m2 A1^m1)^(1/(m1 + m2))."""
    pts = [(float(x), float(y)) for x in np.geomspace(*b, 4) for y in np.geomspace(*phi, 4)]
    mats = {q: loop(*q) for q in pts}
    best: dict[str, Any] = {"growth_per_step": 0.0}
    for q1, q2 in itertools.combinations(pts, 2):
        for m in (1, 2, 5, 10, 20, 30, 50, 100, 200):
            for m2 in sorted({m, max(1, m // 2), 2 * m}):
                prod = np.linalg.matrix_power(mats[q2], m2) @ np.linalg.matrix_power(mats[q1], m)
                r = float(max(abs(np.linalg.eigvals(prod))) ** (1.0 / (m + m2)))
                if r > best["growth_per_step"]:
                    best = {"growth_per_step": r, "first": q1, "steps_first": m, "second": q2, "steps_second": m2}
    frozen = max(float(max(abs(np.linalg.eigvals(a)))) for a in mats.values())
    return {**best, "frozen_spectral_radius_max": frozen}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "results/analysis/surface_certificate.json"))
    args = ap.parse_args()
    c, dt = design_controller()
    floor = float(np.min(c.phi_low))
    cap = float(c.surface_loop(dt, 1.0, 2)["phi_range"][1])
    delay = 2

    def loop(b: float, phi: float) -> np.ndarray:
        return np.asarray(c.surface_loop_matrix(dt, b, delay, phi))

    _, (scale, _) = sl.matrix_balance(loop(1.0, 6.0), permute=False, separate=True)
    rows = []
    for name, b, phi, nb, nphi in BOXES:
        lo, hi = (floor, cap) if phi is None else (floor if phi[0] == "floor" else phi[0], phi[1])
        box = Box(b, (float(lo), float(hi)), nb, nphi)
        verts = vertex_matrices(loop, box)
        status, t, p = lmi(verts, scale, KAPPA)
        row: dict[str, Any] = {"name": name, "b": list(box.b), "phi": list(box.phi), "cells": [nb, nphi],
                               "vertices": len(verts), "kappa": KAPPA, "solver_status": status, "t": t,
                               "certified": False}
        if p is not None and t > 0:
            chk = check(p, verts, scale)  # checked again with numpy
            row.update(certified=chk["holds"], p_balanced=p.tolist(), check=chk)
        row["switching"] = switching(loop, box.b, box.phi)
        rows.append(row)
        print(f"{name}: t = {t:.3g} ({status}), certified {row['certified']}; fastest switching growth "
              f"{row['switching']['growth_per_step']:.6f} per step", flush=True)
    doc = {
        "about": "pp_itsmc_robust's linear surface loop (src/control/surface_loop.rs) for the frozen design of "
                 "eval_harsh_all.toml: a common quadratic Lyapunov function per box of (b, phi) (stability under "
                 "any variation inside it), and the fastest-growing two-point switching of each box",
        "command": "python tools/surface_certificate.py",
        "dt": dt, "delay": delay, "predicted": True, "phi_floor": floor, "phi_cap": cap,
        "scale": scale.tolist(), "boxes": rows,
    }
    atomic_write_text(args.out, json.dumps(doc, indent=1) + "\n")
    print(f"written {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
