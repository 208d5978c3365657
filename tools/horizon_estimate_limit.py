"""Issue #19, point 4: the phi -> inf limit loop of docs/implicit_sta.md
(I15) with a low-passed disturbance estimate in the prediction, a numpy
prototype of the next step (not wired into the crate, not a test).

The reaching loop alone, x = h u: the ideal nominal predictor told d = 2
periods sees s^_k = s_{k-d'} - sum_{j=1..d} x_{k-j} behind a true delay d';
the estimate h w^_k = s^_k - s^_{k-1} + x_{k-1} (I13) is low-passed,
e_k = e_{k-1} + beta (h w^_k - e_{k-1}); the law's limit over the horizon
N h is x_k = s^_k / N + e_k; the plant s_{k+1} = s_k - b x_k. For each N
and beta: the largest spectral radius over 15 plant gains b in [0.25, 2]
and true delays 0..3 (and 0..2).

    python tools/horizon_estimate_limit.py results/analysis/horizon_estimate_limit.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np


def limit_matrix(n: float, b: float, d: int, d_true: int, beta: float) -> np.ndarray:
    """State [s_k .. s_{k-d'}, x_{k-1} .. x_{k-m}, s^_{k-1}, e_{k-1}], m = max(d, 1)."""
    m = max(d, 1)
    dim = (d_true + 1) + m + 2
    i_x = lambda j: d_true + j  # noqa: E731  x_{k-j}, j = 1..m
    i_sh, i_e = d_true + 1 + m, d_true + 2 + m
    eye = np.eye(dim)
    s_hat = eye[d_true].copy()
    for j in range(1, d + 1):
        s_hat -= eye[i_x(j)]
    hw = s_hat - eye[i_sh] + eye[i_x(1)]
    e = eye[i_e] + beta * (hw - eye[i_e])
    x = s_hat / n + e
    out = np.zeros((dim, dim))
    out[0] = eye[0] - b * x
    for j in range(1, d_true + 1):
        out[j] = eye[j - 1]
    out[i_x(1)] = x
    for j in range(2, m + 1):
        out[i_x(j)] = eye[i_x(j - 1)]
    out[i_sh] = s_hat
    out[i_e] = e
    return out


def main(argv: list[str]) -> int:
    gains = np.linspace(0.25, 2.0, 15)
    rows = []
    for n in (1, 2, 3, 4, 6):
        for beta in (1.0, 0.5, 0.2, 0.1, 0.05, 0.02):
            radius = {t: max(float(np.max(np.abs(np.linalg.eigvals(limit_matrix(n, b, 2, dt, beta)))))
                             for b in gains for dt in range(t + 1)) for t in (2, 3)}
            rows.append({"N": n, "beta": beta, "worst_radius_true_delay_0_to_3": round(radius[3], 4),
                         "worst_radius_true_delay_0_to_2": round(radius[2], 4)})
    doc = {"what": __doc__.split("\n\n")[0], "told_delay": 2, "plant_gains": [0.25, 2.0, 15], "rows": rows}
    Path(argv[1]).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    for r in rows:
        print(r)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
