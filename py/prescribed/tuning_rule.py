"""The one tuning rule of every comparison (``docs/comparison.md``): each
controller's declared gains scaled by a bandwidth multiplier kappa (a gain
of units 1/s^k times kappa^k) and a robustness multiplier rho (a switching
gain times rho, a super-twisting [s]^(1/2) gain times sqrt(rho)), over one
grid. Used by :mod:`prescribed.compare` (tuned on the nominal plant) and
:mod:`prescribed.sweep.tuning` (tuned on a training sweep's plants)."""

from __future__ import annotations

from typing import Any

__all__ = ["BANDWIDTH", "ROBUSTNESS", "scaling", "scaled_params", "candidates"]

#: The bandwidth multipliers kappa of the grid.
BANDWIDTH = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0)
#: The robustness multipliers rho of the grid (controllers with a switching or
#: super-twisting term only).
ROBUSTNESS = (0.01, 0.03, 0.1, 0.3, 1.0, 3.0)


def scaling(name: str) -> dict[str, tuple[str, float]]:
    """How the rule scales controller ``name``'s gains: key -> (multiplier,
    power), "k" = bandwidth kappa, "r" = robustness rho, as the controller
    declares it (its ``TUNING``, read through
    :func:`prescribed.controller_declared`). Empty: no rule, so it is run
    with its reference gains and reported as not tuned. Envelope parameters
    (psi0, psi_inf, mu, delta_l, delta_u), exponents, dead bands and
    adaptation rates are part of a design's specification and are left as
    they are."""
    from ._core import controller_declared

    try:
        tuning = controller_declared(name)["tuning"]
    except ValueError:  # not a registered controller (a Python one): no rule
        return {}
    return {key: ("k" if scale == "bandwidth" else "r", power) for key, scale, power in tuning}


def scaled_params(name: str, base: dict[str, Any], kappa: float, rho: float) -> dict[str, Any]:
    """``base`` with the gains of :func:`scaling` scaled by kappa and rho."""
    out = dict(base)
    for key, (which, power) in scaling(name).items():
        m = kappa if which == "k" else rho
        out[key] = float(base[key]) * m**power
    return out


def candidates(name: str) -> list[tuple[float, float]]:
    """The (kappa, rho) grid of controller ``name`` (rho = 1 only, when it has
    no robust gain; the reference gains only, when it has no scaling rule)."""
    rule = scaling(name)
    if not rule:
        return [(1.0, 1.0)]
    has_rho = any(which == "r" for which, _ in rule.values())
    return [(k, r) for k in BANDWIDTH for r in (ROBUSTNESS if has_rho else (1.0,))]
