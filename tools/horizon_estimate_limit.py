"""Issue #19, point 4: the phi -> inf limit loop of docs/implicit_sta.md
(I15) with a low-passed disturbance estimate in the prediction, and the
surface loop with it (I16), in numpy: the independent cross-check of the
crate's horizon_estimate_limit_matrix and implicit_surface_loop_matrix_estimate
(tests/implicit_estimate.rs recomputes this file's output with them).

The crate computes I16's table (tests/docs_tables.rs checks the docs with
it); this model was written apart from it, on the same state order (its
matrices and the crate's were compared entry for entry once, equal to
rounding; tests/implicit_estimate.rs compares every radius). Bandwidth 0 is the estimate held (beta =
0: the matrix keeps its eigenvalue 1), not the controller's
estimate_bandwidth = 0, which has no estimate (the horizon's loop alone).

The reaching loop alone, x = h u: the ideal nominal predictor told d = 2
periods sees s^_k = s_{k-d'} - sum_{j=1..d} x_{k-j} behind a true delay d';
the estimate h w^_k = s^_k - s^_{k-1} + x_{k-1} (I13) is low-passed,
e_k = e_{k-1} + beta (h w^_k - e_{k-1}); the law's limit over the horizon
N h is x_k = s^_k / N + e_k; the plant s_{k+1} = s_k - b x_k. For each N
and beta: the largest spectral radius over 15 plant gains b in [0.25, 2]
and true delays 0..3 (and 0..2).

With the estimate low-passed at a bandwidth wb (beta = 1 - exp(-wb h)) the
same is done for the linear sampled surface loop of docs/implicit_sta.md
(I14, I15: s = Kp p + v, u = -Kp v - u_ar, v += h b u, p += h v, fix 6's
predictor told 2 periods with its 10/s low-pass, the linear implicit law
over the horizon with the estimate in its prediction, I16), over phi from 5
to 1e6: the rule of I16 takes the fastest of the bandwidths tried that keeps
it stable over the box.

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


KP, A20, A40, H = 20.0, 10.0, 200.0, 1e-3


def surface_matrix(phi: float, b: float, d_true: int, d: int, n: float, beta: float,
                   wb_predictor: float = 10.0) -> np.ndarray:
    """The linear surface loop with the implicit law over n periods and the
    low-passed estimate (gain beta per period). State [p_k .. p_{k-D},
    v_k .. v_{k-D}, zeta, a_{k-1} .. a_{k-d}, abar, s_prev, h u_ar,prev, e]."""
    big_h = n * H
    dm = max(d_true, d, 1)
    dim = 2 * (dm + 1) + 1 + d + 1 + 3
    iv0, iz = dm + 1, 2 * (dm + 1)
    ibar = iz + d + 1
    isp, ixp, ie = ibar + 1, ibar + 2, ibar + 3
    eye = np.eye(dim)
    p_seen, v_seen = eye[d_true].copy(), eye[iv0 + d_true].copy()
    for j in range(d, 0, -1):
        v_seen = v_seen + H * eye[iz + j]
        p_seen = p_seen + H * v_seen
    s = KP * p_seen + v_seen
    a2, a4 = A20 * phi, A40 * phi * phi
    e = eye[ie] + beta * (s - eye[isp] + eye[ixp] - eye[ie])
    sp = s + n * e
    c = 1.0 + big_h * a2 + big_h * big_h * a4
    y = (sp - big_h * eye[iz]) / c
    u_ar = (sp - y) / big_h
    u = -KP * v_seen - u_ar
    out = np.zeros((dim, dim))
    v_next = eye[iv0] + H * b * u
    out[iv0] = v_next
    out[0] = eye[0] + H * v_next
    for j in range(1, dm + 1):
        out[j] = eye[j - 1]
        out[iv0 + j] = eye[iv0 + j - 1]
    out[iz] = eye[iz] + H * a4 * y
    bp = 1.0 - np.exp(-wb_predictor * H) if d > 0 else 0.0
    bar = (1.0 - bp) * eye[ibar] + bp * u if bp > 0 else np.zeros(dim)
    out[ibar] = bar
    if d > 0:
        out[iz + 1] = u - bar
        for j in range(2, d + 1):
            out[iz + j] = eye[iz + j - 1]
    out[isp] = s
    out[ixp] = H * u_ar
    out[ie] = e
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
    surface = []
    phis = np.geomspace(5.0, 1e6, 25)
    box = [0.25, 0.28, 0.5, 1.0, 1.5, 2.0]
    for wb in (0.0, 20.0, 50.0, 100.0, 200.0):
        beta = 1.0 - np.exp(-wb * H)
        worst, at = 0.0, None
        for b in box:
            for dt in range(4):
                for phi in phis:
                    r = float(np.max(np.abs(np.linalg.eigvals(surface_matrix(phi, b, dt, 2, 3.0, beta)))))
                    if r > worst:
                        worst, at = r, {"b": b, "true_delay": dt, "phi": float(phi)}
        surface.append({"N": 3, "bandwidth": wb, "beta": round(float(beta), 5), "worst_radius": round(worst, 4),
                        "at": at})
    doc = {"what": __doc__.split("\n\n")[0], "told_delay": 2, "plant_gains": [0.25, 2.0, 15], "rows": rows,
           "surface_loop": {"plant_gains": box, "true_delays": [0, 1, 2, 3], "phi": [5.0, 1e6, 25],
                            "rows": surface}}
    Path(argv[1]).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    for r in rows + surface:
        print(r)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
