"""A robust sampled-data certificate for pp_itsmc_robust's linear surface
loop (issue #19, point 7; ``docs/pp_itsmc_robust.md``, "A certificate over
a box of b and phi").

The loop of one control period is ``x_{k+1} = A(b, phi) x_k``
(``PpItsmcRobust.surface_loop_matrix``, the one implementation,
``src/control/surface_loop.rs``): b is the plant's gain along an
eigen-direction of ``M^-1 M^``, phi the adaptive gain. A is affine in the
monomials ``(1, b, b phi, phi, phi^2)`` (``a2 = alpha20 phi`` enters the
acceleration, which the plant scales by b; ``a4 = alpha40 phi^2`` enters the
reaching integral alone).

**Enclosure.** Cut the box ``[b0, b1] x [phi0, phi1]`` into cells. On a
cell ``[bi, bi'] x [pj, pj']`` the bilinear interpolation weights w of
(b, phi) reproduce ``(b, phi, b phi)`` exactly as a convex combination of
the four corners, and ``phi^2`` lies between ``pj^2`` and ``pj'^2``; so
``A(b, phi)`` is a convex combination of the eight *vertex matrices*
``A(corner) + (q - phi_corner^2) A_phiphi``, q in ``{pj^2, pj'^2}``
(:func:`vertex_matrices`, :func:`convex_weights`).

**Certificate.** A symmetric P with ``P >= I`` and ``A_v' P A_v - P <= -I``
at every vertex of every cell. Since ``A -> A' P A`` is convex (a Schur
complement), the same inequality holds at every convex combination, so
``V = x' P x`` decreases along the loop for *any* sequence of (b_k, phi_k)
in the box: the frozen-b, frozen-phi eigenvalues of the docs' table become
stability under the time variation of B(q) along the path and of phi's
adaptation (within the box), for the linear part. :func:`check` verifies a
given P with numpy alone; ``tools/surface_certificate.py`` finds one with an
SDP solver (cvxpy, not a dependency of the package).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence

import numpy as np

__all__ = ["Box", "affine_parts", "vertex_matrices", "convex_weights", "check"]

#: A(b, phi) of the loop: a callable (b, phi) -> (m, m) array.
LoopMatrix = Callable[[float, float], np.ndarray]


@dataclass(frozen=True)
class Box:
    """The parameter box and its cells (geometric edges)."""

    b: tuple[float, float]
    phi: tuple[float, float]
    cells_b: int
    cells_phi: int

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        if not (0 < self.b[0] < self.b[1] and 0 < self.phi[0] < self.phi[1]):
            raise ValueError(f"the box needs 0 < b0 < b1 and 0 < phi0 < phi1, got b {self.b}, phi {self.phi}")
        if self.cells_b < 1 or self.cells_phi < 1:
            raise ValueError(f"the box needs at least one cell per axis, got {self.cells_b} x {self.cells_phi}")
        return (np.geomspace(*self.b, self.cells_b + 1), np.geomspace(*self.phi, self.cells_phi + 1))


def affine_parts(loop: LoopMatrix, b: float = 1.0, phi: float = 5.0, step: float = 1.0) -> np.ndarray:
    """``A_phiphi``, the matrix multiplying phi^2: A's second difference in
    phi over 2 step^2 (exact for A quadratic in phi, up to rounding)."""
    return (loop(b, phi + step) - 2.0 * loop(b, phi) + loop(b, phi - step)) / (2.0 * step * step)


def vertex_matrices(loop: LoopMatrix, box: Box) -> list[np.ndarray]:
    """The eight vertex matrices of every cell (module docstring)."""
    eb, ep = box.edges()
    a_pp = affine_parts(loop, phi=float(np.mean(box.phi)), step=0.25 * float(box.phi[1] - box.phi[0]))
    out = []
    for i in range(len(eb) - 1):
        for j in range(len(ep) - 1):
            qs = (ep[j] ** 2, ep[j + 1] ** 2)
            for b in (eb[i], eb[i + 1]):
                for p in (ep[j], ep[j + 1]):
                    a = loop(float(b), float(p))
                    out += [a + (q - p * p) * a_pp for q in qs]
    return out


def convex_weights(box: Box, b: float, phi: float) -> tuple[int, np.ndarray]:
    """(the cell's index, the eight weights >= 0 summing to 1) of the point
    (b, phi) over its cell's vertices, in :func:`vertex_matrices`' order."""
    eb, ep = box.edges()
    i = int(np.clip(np.searchsorted(eb, b, side="right") - 1, 0, len(eb) - 2))
    j = int(np.clip(np.searchsorted(ep, phi, side="right") - 1, 0, len(ep) - 2))
    t = (b - eb[i]) / (eb[i + 1] - eb[i])
    u = (phi - ep[j]) / (ep[j + 1] - ep[j])
    mu = (ep[j + 1] ** 2 - phi * phi) / (ep[j + 1] ** 2 - ep[j] ** 2)  # weight of the lower q
    w = []
    for wb in (1.0 - t, t):
        for wp in (1.0 - u, u):
            w += [wb * wp * mu, wb * wp * (1.0 - mu)]
    return i * (len(ep) - 1) + j, np.asarray(w)


def check(p: np.ndarray, vertices: Sequence[np.ndarray], scale: Optional[np.ndarray] = None) -> dict[str, Any]:
    """Whether P certifies the vertices: the smallest eigenvalue of P (must
    be > 0) and the largest eigenvalue of ``A_v' P A_v - P`` over the
    vertices (must be < 0), with ``holds``. With ``scale`` s, P is in the
    balanced coordinates ``x = diag(s) y`` and each A_v is taken as
    ``diag(s)^-1 A_v diag(s)`` (the same eigenvalues, better conditioned)."""
    if scale is not None:
        s = np.asarray(scale, dtype=float)
        vertices = [(a * s[None, :]) / s[:, None] for a in vertices]
    p = 0.5 * (p + p.T)
    lam_p = float(np.linalg.eigvalsh(p).min())
    worst = max(float(np.linalg.eigvalsh(a.T @ p @ a - p).max()) for a in vertices)
    # The decay rate it proves: V_{k+1} <= (1 - |worst| / lambda_max(P)) V_k.
    lam_max = float(np.linalg.eigvalsh(p).max())
    return {"holds": bool(lam_p > 0 and worst < 0), "min_eig_p": lam_p, "max_eig_p": lam_max,
            "max_eig_decrease": worst, "decay_per_step": 1.0 + worst / lam_max if worst < 0 else float("nan")}
