"""Performance metrics of one episode, computed on raw numpy arrays.

Every function takes plain 1-D arrays (a time vector ``t`` and a signal), checks
them, and returns plain Python floats.  :func:`episode_metrics` applies them to
a whole episode log and gathers the results in a frozen :class:`EpisodeMetrics`
(modelled on python-control's result objects: immutable, with ``to_dict`` /
``from_dict`` for JSON).

Conventions shared by all functions
-----------------------------------
* ``t`` is the log's own clock in seconds; it must be strictly increasing and
  finite.  ``t_from`` is an *absolute* time on that clock (not an offset from
  ``t[0]``).
* "the window ``t >= t_from``" means the samples ``k`` with
  ``t[k] >= t_from - 1e-9 * max(1, |t_from|)``; the small tolerance keeps a
  sample whose clock reads ``1.9999999999999998`` inside a window starting at
  ``2.0``.  Nothing is interpolated at the window's left edge.
* Signals must be finite (a NaN or inf raises :class:`MetricsError`).
* Sample means (RMSE) assume the log is sampled uniformly, which is how the
  simulator writes it; integrals (IAE, energy) use the trapezoid rule on the
  actual time stamps.
* Joint errors are in rad (revolute joints), torques in N*m, Cartesian
  positions in m.

A log is a ``Mapping[str, np.ndarray]`` of equal-length 1-D float arrays keyed
by the CSV column names (``t, q1..qn, e1..en, psi1..psin, tau1..taun, x, y, z,
x_ref, y_ref, z_ref, ...``); the joint count ``n`` is the largest ``n`` such
that ``q1..qn`` are all present.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from dataclasses import dataclass
from io import StringIO
from typing import Any, Iterable, Mapping, Optional, Sequence

import numpy as np

# numpy >= 2.0 names the trapezoid rule ``trapezoid``; 1.26 (the declared
# floor, and what robot stacks pinning numpy<2 install) has only ``trapz``.
_trapezoid = getattr(np, "trapezoid", None) or getattr(np, "trapz")

from . import io as rio

__all__ = [
    "MetricsError",
    "EpisodeMetrics",
    "QUANTITIES",
    "validate_log",
    "joint_count",
    "rmse",
    "max_abs",
    "iae",
    "settling_time",
    "envelope_margin",
    "envelope_held",
    "widened_envelope_margin",
    "time_outside",
    "chattering",
    "control_energy",
    "peak_torque",
    "episode_metrics",
    "compare",
    "wilson_interval",
    "format_fraction",
    "write_summary_csv",
]

_TIME_EPS = 1e-9
CARTESIAN_AXES = ("x", "y", "z")


class MetricsError(ValueError):
    """Invalid input to a metric (missing column, bad shape, NaN, ...)."""


# --------------------------------------------------------------------------
# input checking
# --------------------------------------------------------------------------


def _signal(x: Any, name: str, error: type = MetricsError) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise error(f"{name}: cannot be converted to a float array ({exc})") from None
    if a.ndim != 1:
        raise error(f"{name}: expected a 1-D array, got shape {a.shape}")
    if a.size == 0:
        raise error(f"{name}: empty array")
    bad = ~np.isfinite(a)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise error(
            f"{name}: {int(bad.sum())} non-finite value(s) (first at index {k}: {a[k]!r})"
        )
    return a


def _time(t: Any, name: str = "t", error: type = MetricsError) -> np.ndarray:
    a = _signal(t, name, error)
    if a.size >= 2:
        d = np.diff(a)
        if not (d > 0).all():
            k = int(np.flatnonzero(~(d > 0))[0])
            raise error(
                f"{name}: time must be strictly increasing, but {name}[{k + 1}]="
                f"{a[k + 1]!r} <= {name}[{k}]={a[k]!r}"
            )
    return a


def _same_length(arrays: Mapping[str, np.ndarray], error: type = MetricsError) -> None:
    lengths = {k: v.shape[0] for k, v in arrays.items()}
    if len(set(lengths.values())) > 1:
        desc = ", ".join(f"{k}={n}" for k, n in lengths.items())
        raise error(f"arrays have unequal lengths: {desc}")


def _window(t: np.ndarray, t_from: float, error: type = MetricsError) -> np.ndarray:
    """Boolean mask of the samples with t >= t_from (see module doc)."""
    t_from = float(t_from)
    if not math.isfinite(t_from):
        raise error(f"t_from must be finite, got {t_from!r}")
    mask = t >= t_from - _TIME_EPS * max(1.0, abs(t_from))
    if not mask.any():
        raise error(f"no samples with t >= t_from={t_from!r} (run ends at t={t[-1]!r})")
    return mask


def _prepare(
    x: Any, t: Any, t_from: float, name: str, min_samples: int = 1
) -> tuple[np.ndarray, Optional[np.ndarray]]:
    """Check (signal, time) and cut both to the window t >= t_from."""
    a = _signal(x, name)
    if t is None:
        if float(t_from) != 0.0:
            raise MetricsError(f"{name}: t_from={t_from!r} needs the time vector t")
        tt = None
    else:
        tt = _time(t)
        _same_length({name: a, "t": tt})
        m = _window(tt, t_from)
        a, tt = a[m], tt[m]
    if a.size < min_samples:
        raise MetricsError(
            f"{name}: needs at least {min_samples} samples in the window, got {a.size}"
        )
    return a, tt


def validate_log(
    log: Mapping[str, Any],
    required: Iterable[str],
    *,
    error: type = MetricsError,
    label: str = "log",
) -> dict[str, np.ndarray]:
    """Check an episode log and return the ``required`` columns as float arrays.

    Checks: ``log`` is a mapping; every required column is present (the error
    lists all missing ones); every column of the log (required or not) is 1-D
    and all have the same length; the required columns are finite; ``t`` (if
    required) is strictly increasing.  ``error`` is the exception class raised
    (a ``ValueError`` subclass), ``label`` names the log in messages.
    """
    if not isinstance(log, Mapping):
        raise error(f"{label}: expected a mapping of column name -> array, got {type(log).__name__}")
    required = list(dict.fromkeys(required))
    missing = [c for c in required if c not in log]
    if missing:
        raise error(f"{label}: missing column(s) {', '.join(missing)}")
    lengths: dict[str, int] = {}
    for k, v in log.items():
        shape = np.shape(v)
        if len(shape) != 1:
            raise error(f"{label}: column {k!r} must be 1-D, got shape {shape}")
        lengths[str(k)] = shape[0]
    if len(set(lengths.values())) > 1:
        ref = lengths.get("t", next(iter(lengths.values())))
        odd = ", ".join(f"{k}={n}" for k, n in lengths.items() if n != ref)
        raise error(f"{label}: columns have unequal lengths (expected {ref}): {odd}")
    out: dict[str, np.ndarray] = {}
    for c in required:
        out[c] = _time(log[c], f"{label}[{c!r}]", error) if c == "t" else _signal(
            log[c], f"{label}[{c!r}]", error
        )
    return out


def joint_count(log: Mapping[str, Any], *, error: type = MetricsError, label: str = "log") -> int:
    """Number of joints n: the largest n with columns q1..qn all present."""
    if not isinstance(log, Mapping):
        raise error(f"{label}: expected a mapping of column name -> array, got {type(log).__name__}")
    n = 0
    while f"q{n + 1}" in log:
        n += 1
    if n == 0:
        raise error(f"{label}: no joint columns (expected q1, q2, ...)")
    return n


# --------------------------------------------------------------------------
# scalar metrics on raw arrays
# --------------------------------------------------------------------------


def rmse(e: Any, t: Any = None, t_from: float = 0.0) -> float:
    """Root-mean-square of ``e`` over the window ``t >= t_from``.

    ``RMSE = sqrt( (1/N) * sum_k e[k]**2 )`` over the N samples of the window
    (a sample mean: the log is uniformly sampled).  With ``t=None`` all samples
    are used and ``t_from`` must be 0.
    """
    a, _ = _prepare(e, t, t_from, "e")
    return float(np.sqrt(np.mean(a * a)))


def max_abs(e: Any, t: Any = None, t_from: float = 0.0) -> float:
    """``max_k |e[k]|`` over the window ``t >= t_from``."""
    a, _ = _prepare(e, t, t_from, "e")
    return float(np.max(np.abs(a)))


def iae(e: Any, t: Any, t_from: float = 0.0) -> float:
    """Integral of absolute error ``int |e| dt`` (trapezoid rule on the samples
    of the window ``t >= t_from``; units of e times s).  One sample gives 0."""
    a, tt = _prepare_timed(e, t, t_from, "e", "iae")
    return float(_trapezoid(np.abs(a), tt))


def settling_time(e: Any, t: Any, band: float) -> float:
    """First time after which ``|e| <= band`` for the rest of the run.

    Let ``k*`` be the last sample with ``|e[k*]| > band``.  If there is none the
    signal was settled from the start and the result is ``t[0]``.  If ``k*`` is
    the last sample the signal never settles and the result is
    ``float('inf')``.  Otherwise the result is the instant at which the linear
    interpolation of ``|e|`` between samples ``k*`` and ``k*+1`` reaches
    ``band``, a time in ``(t[k*], t[k*+1]]``.  The result is an absolute time on
    the log's clock; ``band`` must be finite and > 0.
    """
    a, tt = _prepare_timed(e, t, 0.0, "e", "settling_time")
    band = float(band)
    if not (math.isfinite(band) and band > 0):
        raise MetricsError(f"settling band must be finite and > 0, got {band!r}")
    ab = np.abs(a)
    outside = np.flatnonzero(ab > band)
    if outside.size == 0:
        return float(tt[0])
    k = int(outside[-1])
    if k == ab.size - 1:
        return float("inf")
    frac = (ab[k] - band) / (ab[k] - ab[k + 1])  # in (0, 1]; denominator > 0
    return float(tt[k] + frac * (tt[k + 1] - tt[k]))


def _margins(e: np.ndarray, psi: np.ndarray, delta_l: float, delta_u: float) -> np.ndarray:
    v = e / psi
    return np.where(v >= 0, 1.0 - v / delta_u, 1.0 + v / delta_l)


def envelope_margin(
    e: Any, psi: Any, *, delta_l: float = 1.0, delta_u: float = 1.0
) -> float:
    """Smallest relative distance of ``e`` to the prescribed envelope.

    With the paper's envelope ``-delta_l*psi < e < delta_u*psi`` (eq. 14) and
    ``v = e/psi``, the per-sample margin is ``1 - v/delta_u`` where ``v >= 0``
    and ``1 + v/delta_l`` where ``v < 0``; the result is the minimum over all
    samples.  For the symmetric case ``delta_l = delta_u = 1`` (the paper's
    Table I) this is ``min_k (psi[k] - |e[k]|) / psi[k]``.  1 means e == 0
    throughout, 0 means e touches the envelope, < 0 means it left it.
    ``psi`` must be > 0 everywhere.
    """
    a = _signal(e, "e")
    p = _signal(psi, "psi")
    _same_length({"e": a, "psi": p})
    if not (p > 0).all():
        k = int(np.flatnonzero(~(p > 0))[0])
        raise MetricsError(f"psi must be > 0 everywhere, psi[{k}]={p[k]!r}")
    for nm, d in (("delta_l", delta_l), ("delta_u", delta_u)):
        if not (math.isfinite(float(d)) and float(d) > 0):
            raise MetricsError(f"{nm} must be finite and > 0, got {d!r}")
    return float(np.min(_margins(a, p, float(delta_l), float(delta_u))))


def _widened_margins(e: np.ndarray, psi: np.ndarray, widen: np.ndarray, delta_l: float,
                     delta_u: float) -> np.ndarray:
    return np.where(e >= 0, 1.0 - e / (delta_u * psi + widen), 1.0 + e / (delta_l * psi + widen))


def _checked_envelope(e: Any, psi: Any, widen: Any, delta_l: float, delta_u: float
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    a, p, w = _signal(e, "e"), _signal(psi, "psi"), _signal(widen, "widen")
    _same_length({"e": a, "psi": p, "widen": w})
    if not (p > 0).all():
        k = int(np.flatnonzero(~(p > 0))[0])
        raise MetricsError(f"psi must be > 0 everywhere, psi[{k}]={p[k]!r}")
    if not (w >= 0).all():
        k = int(np.flatnonzero(~(w >= 0))[0])
        raise MetricsError(f"widen must be >= 0 everywhere, widen[{k}]={w[k]!r}")
    for nm, d in (("delta_l", delta_l), ("delta_u", delta_u)):
        if not (math.isfinite(float(d)) and float(d) > 0):
            raise MetricsError(f"{nm} must be finite and > 0, got {d!r}")
    return a, p, w


def widened_envelope_margin(
    e: Any, psi: Any, widen: Any, *, delta_l: float = 1.0, delta_u: float = 1.0
) -> float:
    """Smallest relative distance of the true error ``e`` to the *widened*
    envelope ``-delta_l*psi - W < e < delta_u*psi + W`` a controller states
    (``W = widen``, rad, per sample; ``pp_itsmc_robust``'s fix 5: the true
    error stays inside psi + W while the compensated one stays inside psi):
    per sample ``1 - e/(delta_u psi + W)`` where ``e >= 0`` and
    ``1 + e/(delta_l psi + W)`` where ``e < 0``, the minimum over samples
    (< 0: the true error left psi + W). With ``W = 0`` it is
    :func:`envelope_margin` up to rounding. The in-step online metric of the
    same name (``src/mujoco/online.rs``) has this definition."""
    a, p, w = _checked_envelope(e, psi, widen, delta_l, delta_u)
    return float(np.min(_widened_margins(a, p, w, float(delta_l), float(delta_u))))


def time_outside(
    e: Any, t: Any, psi: Any, threshold: float, *, delta_l: float = 1.0, delta_u: float = 1.0
) -> float:
    """The last sample time at which the true error ``e`` stood outside psi
    by ``threshold`` or more (``e >= delta_u psi + threshold`` or
    ``e <= -(delta_l psi + threshold)``); -1 if never. For a widening
    controller, with ``threshold = 1e-3 psi_inf`` (its return threshold),
    the true error is back at psi for good after this time."""
    tt = _time(t)
    a, p, _ = _checked_envelope(e, psi, np.zeros_like(tt), delta_l, delta_u)
    _same_length({"e": a, "t": tt})
    th = float(threshold)
    if not (math.isfinite(th) and th >= 0):
        raise MetricsError(f"threshold must be finite and >= 0, got {threshold!r}")
    out = _widened_margins(a, p, np.full_like(p, th), float(delta_l), float(delta_u)) <= 0
    return float(tt[np.flatnonzero(out)[-1]]) if out.any() else -1.0


def envelope_held(
    e: Any, psi: Any, *, delta_l: float = 1.0, delta_u: float = 1.0
) -> bool:
    """True iff ``e`` is strictly inside the envelope at every sample, i.e.
    :func:`envelope_margin` > 0 (touching the envelope is not holding it)."""
    return envelope_margin(e, psi, delta_l=delta_l, delta_u=delta_u) > 0.0


def chattering(tau: Any, t: Any, t_from: float = 0.0) -> float:
    """Total variation of ``tau`` per second over the window ``t >= t_from``.

    ``sum_k |tau[k+1] - tau[k]| / (t_last - t_first)`` with the sum over the
    consecutive samples of the window (units N*m/s).  A smooth torque scores
    ``~ mean |dtau/dt|`` (e.g. ``2*A*w/pi`` for ``A*sin(w*t)``); switching
    adds ``2*A`` per period per switching amplitude ``A``.  The value of a
    chattering signal grows with the sample rate, so compare logs sampled at
    the same rate.  Needs two samples in the window.
    """
    a, tt = _prepare_timed(tau, t, t_from, "tau", "chattering", min_samples=2)
    return float(np.sum(np.abs(np.diff(a))) / (tt[-1] - tt[0]))


def control_energy(tau: Any, t: Any, t_from: float = 0.0) -> float:
    """``int tau**2 dt`` (trapezoid rule over the window ``t >= t_from``;
    units N^2*m^2*s)."""
    a, tt = _prepare_timed(tau, t, t_from, "tau", "control_energy")
    return float(_trapezoid(a * a, tt))


def peak_torque(tau: Any, t: Any = None, t_from: float = 0.0) -> float:
    """``max_k |tau[k]|`` over the window ``t >= t_from`` (N*m)."""
    a, _ = _prepare(tau, t, t_from, "tau")
    return float(np.max(np.abs(a)))


def _required_t(t: Any, fn: str) -> Any:
    if t is None:
        raise MetricsError(f"{fn}: the time vector t is required")
    return t


def _prepare_timed(
    x: Any, t: Any, t_from: float, name: str, fn: str, min_samples: int = 1
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_prepare` for metrics that need the time vector (``fn`` names the metric)."""
    a, tt = _prepare(x, _required_t(t, fn), t_from, name, min_samples=min_samples)
    assert tt is not None  # t was given
    return a, tt


# --------------------------------------------------------------------------
# episode metrics
# --------------------------------------------------------------------------

# name -> (unit, description).  Per-joint quantities have an "_all" aggregate.
QUANTITIES: dict[str, tuple[str, str]] = {
    "rmse": ("rad", "RMSE of e_i over the whole run"),
    "rmse_ss": ("rad", "RMSE of e_i for t >= transient"),
    "max_abs_error": ("rad", "max |e_i| over the whole run"),
    "max_abs_error_ss": ("rad", "max |e_i| for t >= transient"),
    "iae": ("rad*s", "integral of |e_i| dt over the whole run"),
    "settling_time": ("s", "time after which |e_i| <= psi_inf_i for good (inf: never)"),
    "envelope_margin": ("1", "min_t (psi_i - |e_i|) / psi_i"),
    "envelope_held": ("bool", "envelope_margin > 0 (strictly inside psi_i)"),
    "chattering_ss": ("N*m/s", "total variation of tau_i per second for t >= transient"),
    "control_energy": ("N^2*m^2*s", "integral of tau_i^2 dt over the whole run"),
    "peak_torque": ("N*m", "max |tau_i| over the whole run"),
    "cart_rmse": ("m", "RMSE of the Cartesian error along an axis"),
    "cart_rmse_ss": ("m", "RMSE of the Cartesian error along an axis for t >= transient"),
    "cart_max_abs": ("m", "max |Cartesian error| along an axis"),
    "cart_max_abs_ss": ("m", "max |Cartesian error| along an axis for t >= transient"),
    "pos_rmse": ("m", "RMSE of the Euclidean position error |p - p_ref|"),
    "pos_rmse_ss": ("m", "RMSE of |p - p_ref| for t >= transient"),
    "pos_max": ("m", "max |p - p_ref|"),
    "pos_max_ss": ("m", "max |p - p_ref| for t >= transient"),
}

# how each per-joint quantity is aggregated into its "_all" scalar
_AGGREGATE = {
    "rmse": "rms",
    "rmse_ss": "rms",
    "max_abs_error": "max",
    "max_abs_error_ss": "max",
    "iae": "sum",
    "settling_time": "max",
    "envelope_margin": "min",
    "envelope_held": "all",
    "chattering_ss": "sum",
    "control_energy": "sum",
    "peak_torque": "max",
}
_JOINT_FIELDS = tuple(_AGGREGATE)
_CART_AXIS_FIELDS = ("cart_rmse", "cart_rmse_ss", "cart_max_abs", "cart_max_abs_ss")
_CART_SCALAR_FIELDS = ("pos_rmse", "pos_rmse_ss", "pos_max", "pos_max_ss")
_INF_OK = {"settling_time", "settling_time_all"}  # +inf <-> JSON null


def _aggregate(kind: str, values: Sequence[Any]) -> Any:
    a = np.asarray(values, dtype=float)
    if kind == "rms":
        return float(np.sqrt(np.mean(a * a)))
    if kind == "max":
        return float(np.max(a))
    if kind == "min":
        return float(np.min(a))
    if kind == "sum":
        return float(np.sum(a))
    if kind == "all":
        return bool(np.all(a))
    raise AssertionError(kind)


@dataclass(frozen=True)
class EpisodeMetrics:
    """Metrics of one episode (see :func:`episode_metrics` for definitions).

    Per-joint fields are tuples with one entry per joint (index i is joint
    i+1).  Each per-joint field ``f`` has an aggregate ``f_all``:
    RMS over joints for ``rmse``/``rmse_ss``; max for ``max_abs_error*``,
    ``settling_time`` (all joints settled) and ``peak_torque``; min for
    ``envelope_margin``; ``all`` for ``envelope_held``; sum for ``iae``,
    ``chattering_ss`` and ``control_energy``.  Cartesian fields are ``None``
    when the episode was evaluated with ``cartesian=False``.
    """

    n_joints: int
    t_start: float
    t_end: float
    transient: float
    psi_inf: tuple[float, ...]
    # per joint
    rmse: tuple[float, ...]
    rmse_ss: tuple[float, ...]
    max_abs_error: tuple[float, ...]
    max_abs_error_ss: tuple[float, ...]
    iae: tuple[float, ...]
    settling_time: tuple[float, ...]
    envelope_margin: tuple[float, ...]
    envelope_held: tuple[bool, ...]
    chattering_ss: tuple[float, ...]
    control_energy: tuple[float, ...]
    peak_torque: tuple[float, ...]
    # aggregates over joints
    rmse_all: float
    rmse_ss_all: float
    max_abs_error_all: float
    max_abs_error_ss_all: float
    iae_all: float
    settling_time_all: float
    envelope_margin_all: float
    envelope_held_all: bool
    chattering_ss_all: float
    control_energy_all: float
    peak_torque_all: float
    # Cartesian (per axis x, y, z; then the Euclidean position error)
    cart_rmse: Optional[tuple[float, float, float]] = None
    cart_rmse_ss: Optional[tuple[float, float, float]] = None
    cart_max_abs: Optional[tuple[float, float, float]] = None
    cart_max_abs_ss: Optional[tuple[float, float, float]] = None
    pos_rmse: Optional[float] = None
    pos_rmse_ss: Optional[float] = None
    pos_max: Optional[float] = None
    pos_max_ss: Optional[float] = None

    @property
    def has_cartesian(self) -> bool:
        return self.cart_rmse is not None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict of plain ints/floats/bools/lists/None.

        ``+inf`` (a settling time that never happened) becomes ``None``; absent
        Cartesian metrics are ``None`` too.  :meth:`from_dict` inverts it.
        """
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, tuple):
                out[f.name] = [_to_json_scalar(f.name, x) for x in v]
            else:
                out[f.name] = _to_json_scalar(f.name, v)
        return out

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "EpisodeMetrics":
        """Inverse of :meth:`to_dict` (raises MetricsError on missing or
        unknown keys)."""
        if not isinstance(d, Mapping):
            raise MetricsError(f"expected a mapping, got {type(d).__name__}")
        fields = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - set(fields))
        if unknown:
            raise MetricsError(f"unknown EpisodeMetrics key(s): {', '.join(unknown)}")
        required = [n for n, f in fields.items() if f.default is dataclasses.MISSING]
        missing = [n for n in required if n not in d]
        if missing:
            raise MetricsError(f"missing EpisodeMetrics key(s): {', '.join(missing)}")
        optional = {n for n, f in fields.items() if f.default is None}
        sequences = {n for n, f in fields.items() if "tuple" in str(f.type)}
        kw: dict[str, Any] = {}
        for name in fields:
            if name not in d:
                continue
            v = d[name]
            try:
                if name == "n_joints":
                    kw[name] = int(v)
                elif name == "envelope_held":
                    kw[name] = tuple(bool(x) for x in v)
                elif name == "envelope_held_all":
                    kw[name] = bool(v)
                elif v is None and name in optional:
                    kw[name] = None
                elif name in sequences:
                    if not isinstance(v, (list, tuple)):
                        raise MetricsError(f"{name}: expected a list, got {v!r}")
                    kw[name] = tuple(_from_json_scalar(name, x) for x in v)
                else:
                    if isinstance(v, (list, tuple, dict)):
                        raise MetricsError(f"{name}: expected a number, got {v!r}")
                    kw[name] = _from_json_scalar(name, v)
            except (TypeError, ValueError) as exc:
                raise MetricsError(f"{name}: bad value {v!r} ({exc})") from None
        m = cls(**kw)
        for name in _JOINT_FIELDS + ("psi_inf",):
            v = getattr(m, name)
            if not isinstance(v, tuple) or len(v) != m.n_joints:
                raise MetricsError(f"{name}: expected a list of {m.n_joints} values, got {v!r}")
        if m.has_cartesian:
            for name in _CART_AXIS_FIELDS:
                v = getattr(m, name)
                if not isinstance(v, tuple) or len(v) != 3:
                    raise MetricsError(f"{name}: expected a list of 3 values, got {v!r}")
        return m


def _to_json_scalar(name: str, v: Any) -> Any:
    if v is None or isinstance(v, (bool, np.bool_)):
        return None if v is None else bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    x = float(v)
    if math.isinf(x) and x > 0 and name in _INF_OK:
        return None
    if not math.isfinite(x):
        raise MetricsError(f"{name}: non-finite value {x!r} cannot be stored")
    return x


def _from_json_scalar(name: str, v: Any) -> float:
    if v is None:
        if name in _INF_OK:
            return float("inf")
        raise MetricsError(f"{name}: null is not allowed here")
    return float(v)


def _psi_inf_per_joint(psi_inf: Any, cols: Mapping[str, np.ndarray], n: int) -> tuple[float, ...]:
    if psi_inf is None:
        vals = [float(cols[f"psi{i}"][-1]) for i in range(1, n + 1)]
    else:
        a = np.atleast_1d(np.asarray(psi_inf, dtype=float))
        if a.ndim != 1 or a.size not in (1, n):
            raise MetricsError(f"psi_inf: expected a scalar or {n} values, got shape {a.shape}")
        vals = [float(x) for x in np.broadcast_to(a, (n,))]
    for i, v in enumerate(vals, 1):
        if not (math.isfinite(v) and v > 0):
            raise MetricsError(f"psi_inf for joint {i} must be finite and > 0, got {v!r}")
    return tuple(vals)


def episode_metrics(
    log: Mapping[str, Any],
    transient: float = 2.0,
    psi_inf: Any = None,
    *,
    cartesian: bool = True,
    delta_l: float = 1.0,
    delta_u: float = 1.0,
) -> EpisodeMetrics:
    """All metrics of one episode log.

    Per joint i (columns ``e_i``, ``psi_i``, ``tau_i``; ``_ss`` = over the
    window ``t >= transient``, absolute time):

    * ``rmse``, ``rmse_ss``: :func:`rmse` of e_i;
    * ``max_abs_error``, ``max_abs_error_ss``: :func:`max_abs` of e_i;
    * ``iae``: :func:`iae` of e_i over the whole run;
    * ``settling_time``: :func:`settling_time` of e_i into the band
      ``psi_inf_i`` -- ``psi_inf`` (scalar or one per joint) if given, else the
      last value of column ``psi_i``;
    * ``envelope_margin`` / ``envelope_held``: :func:`envelope_margin` of e_i
      against psi_i over the whole run (``delta_l``, ``delta_u`` as in eq. 14);
    * ``chattering_ss``: :func:`chattering` of tau_i for t >= transient;
    * ``control_energy``: :func:`control_energy` of tau_i over the whole run;
    * ``peak_torque``: :func:`peak_torque` of tau_i over the whole run.

    Cartesian (``cartesian=True`` requires columns x, y, z, x_ref, y_ref,
    z_ref): with ``e_x = x - x_ref`` etc., ``cart_rmse``/``cart_rmse_ss``/
    ``cart_max_abs``/``cart_max_abs_ss`` per axis, and for the Euclidean error
    ``|p - p_ref| = sqrt(e_x^2 + e_y^2 + e_z^2)`` its RMSE (``pos_rmse``,
    ``pos_rmse_ss``) and maximum (``pos_max``, ``pos_max_ss``).
    """
    n = joint_count(log)
    transient = float(transient)
    if not (math.isfinite(transient) and transient >= 0):
        raise MetricsError(f"transient must be finite and >= 0, got {transient!r}")
    req = ["t"]
    for i in range(1, n + 1):
        req += [f"e{i}", f"psi{i}", f"tau{i}"]
    if cartesian:
        req += list(CARTESIAN_AXES) + [f"{a}_ref" for a in CARTESIAN_AXES]
    cols = validate_log(log, req)
    t = cols["t"]
    _window(t, transient)  # there must be a steady-state window
    bands = _psi_inf_per_joint(psi_inf, cols, n)

    per: dict[str, list[Any]] = {f: [] for f in _JOINT_FIELDS}
    for i in range(1, n + 1):
        e, psi, tau = cols[f"e{i}"], cols[f"psi{i}"], cols[f"tau{i}"]
        try:
            per["rmse"].append(rmse(e, t))
            per["rmse_ss"].append(rmse(e, t, transient))
            per["max_abs_error"].append(max_abs(e, t))
            per["max_abs_error_ss"].append(max_abs(e, t, transient))
            per["iae"].append(iae(e, t))
            per["settling_time"].append(settling_time(e, t, bands[i - 1]))
            m = envelope_margin(e, psi, delta_l=delta_l, delta_u=delta_u)
            per["envelope_margin"].append(m)
            per["envelope_held"].append(m > 0.0)
            per["chattering_ss"].append(chattering(tau, t, transient))
            per["control_energy"].append(control_energy(tau, t))
            per["peak_torque"].append(peak_torque(tau, t))
        except MetricsError as exc:
            raise MetricsError(f"joint {i}: {exc}") from None

    kw: dict[str, Any] = {
        "n_joints": n,
        "t_start": float(t[0]),
        "t_end": float(t[-1]),
        "transient": transient,
        "psi_inf": bands,
    }
    for f, vals in per.items():
        kw[f] = tuple(vals)
        kw[f + "_all"] = _aggregate(_AGGREGATE[f], vals)

    if cartesian:
        err = np.stack([cols[a] - cols[f"{a}_ref"] for a in CARTESIAN_AXES])
        kw["cart_rmse"] = tuple(rmse(ea, t) for ea in err)
        kw["cart_rmse_ss"] = tuple(rmse(ea, t, transient) for ea in err)
        kw["cart_max_abs"] = tuple(max_abs(ea, t) for ea in err)
        kw["cart_max_abs_ss"] = tuple(max_abs(ea, t, transient) for ea in err)
        dist = np.sqrt(np.sum(err * err, axis=0))
        kw["pos_rmse"] = rmse(dist, t)
        kw["pos_rmse_ss"] = rmse(dist, t, transient)
        kw["pos_max"] = max_abs(dist, t)
        kw["pos_max_ss"] = max_abs(dist, t, transient)
    return EpisodeMetrics(**kw)


# --------------------------------------------------------------------------
# comparison table
# --------------------------------------------------------------------------

SUMMARY_COLUMNS = ("controller", "quantity", "joint", "unit", "value")


def compare(metrics_by_controller: Mapping[str, EpisodeMetrics]) -> list[dict[str, Any]]:
    """Tidy long-format rows for a summary table.

    One row per (controller, quantity, joint) with keys ``controller``,
    ``quantity`` (a key of :data:`QUANTITIES`), ``joint`` (``"1".."n"`` for a
    joint, ``"all"`` for the aggregate over joints, ``"x"/"y"/"z"`` for a
    Cartesian axis, ``"norm"`` for the Euclidean position error), ``unit``
    and ``value`` (a float; booleans as 1.0/0.0; a settling time that never
    happened is ``inf``).  Order: controllers in the mapping's order, then
    quantities in :data:`QUANTITIES` order, then joints.
    """
    if not isinstance(metrics_by_controller, Mapping) or not metrics_by_controller:
        raise MetricsError("compare: expected a non-empty mapping controller -> EpisodeMetrics")
    rows: list[dict[str, Any]] = []
    for ctrl, m in metrics_by_controller.items():
        if not isinstance(m, EpisodeMetrics):
            raise MetricsError(f"compare: {ctrl!r} is {type(m).__name__}, not EpisodeMetrics")

        def add(q: str, joint: str, v: Any) -> None:
            rows.append(
                {
                    "controller": str(ctrl),
                    "quantity": q,
                    "joint": joint,
                    "unit": QUANTITIES[q][0],
                    "value": float(v),
                }
            )

        for q in _JOINT_FIELDS:
            for i, v in enumerate(getattr(m, q), 1):
                add(q, str(i), v)
            add(q, "all", getattr(m, q + "_all"))
        if m.has_cartesian:
            for q in _CART_AXIS_FIELDS:
                for a, v in zip(CARTESIAN_AXES, getattr(m, q)):
                    add(q, a, v)
            for q in _CART_SCALAR_FIELDS:
                add(q, "norm", getattr(m, q))
    return rows


def write_summary_csv(path: Any, rows: Sequence[Mapping[str, Any]]) -> None:
    """Write :func:`compare` rows as CSV (columns controller, quantity, joint,
    unit, value; floats in shortest round-trip ``repr`` form, ``inf`` for
    infinity) atomically via :func:`prescribed.io.atomic_write_text`."""
    buf = StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(SUMMARY_COLUMNS)
    for k, r in enumerate(rows):
        missing = [c for c in SUMMARY_COLUMNS if c not in r]
        if missing:
            raise MetricsError(f"summary row {k}: missing key(s) {', '.join(missing)}")
        v = float(r["value"])
        if math.isnan(v):
            raise MetricsError(f"summary row {k}: value is NaN")
        w.writerow([r["controller"], r["quantity"], r["joint"], r["unit"], repr(v)])
    rio.atomic_write_text(path, buf.getvalue())


def wilson_interval(successes: int, trials: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (default 95 %).

    ``(lo, hi)`` with centre ``(p + z²/2n) / (1 + z²/n)`` and half-width
    ``z sqrt(p(1-p)/n + z²/4n²) / (1 + z²/n)``, ``p = successes / trials``
    (E. B. Wilson, JASA 22(158), 1927). Stays inside [0, 1] and is not
    degenerate at 0 or n successes, unlike the normal approximation.
    """
    if not (isinstance(trials, (int, np.integer)) and isinstance(successes, (int, np.integer))):
        raise MetricsError(f"successes and trials must be integers, got {successes!r}, {trials!r}")
    if trials <= 0 or not (0 <= successes <= trials):
        raise MetricsError(f"need 0 <= successes <= trials and trials > 0, got {successes}/{trials}")
    if not (math.isfinite(z) and z > 0):
        raise MetricsError(f"z must be finite and > 0, got {z!r}")
    n = float(trials)
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def format_fraction(successes: int, trials: int) -> str:
    """``59/1080 (5.5 %, 95 % CI 4.3–7.0 %)``: a count, its percentage and its
    Wilson interval, as every report states a fraction of sampled runs."""
    if trials == 0:
        return "–"
    lo, hi = wilson_interval(int(successes), int(trials))
    return f"{successes}/{trials} ({100.0 * successes / trials:.1f} %, 95 % CI {100 * lo:.1f}–{100 * hi:.1f} %)"
