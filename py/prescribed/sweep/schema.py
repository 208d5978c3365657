"""The sweep file's schema: pydantic models, and errors in TOML terms.

Three tables, each a frozen pydantic model that refuses unknown keys:
``[sweep]`` (:class:`SweepTable`), ``[params]`` (:class:`Params`, one field
per entry of :data:`~prescribed.sweep.parameters.PARAMETERS`, built from that
table) and ``[report]`` (:class:`ReportTable`). A parameter is a
distribution, a union discriminated on ``dist`` (:class:`Fixed`,
:class:`Uniform`, :class:`LogUniform`, :class:`Normal`, :class:`Grid`,
:class:`Choice`); a bare number or list is ``fixed``. Each parameter's field
checks its domain and resolves to a :class:`ParamSpec`, the broadcast form
the sampler draws from (the arm's joint count comes in the validation
context, ``{"n": n}``).

:func:`validation_messages` turns a :class:`pydantic.ValidationError` into
lines ``FILE, line N: dotted.key: message``: pydantic's ``loc`` is mapped
back onto the keys the document actually has (dropping the union's tags),
and the line comes from the Rust TOML parser's spans
(:func:`prescribed._core.locate_key`). :class:`SweepConfigError`, a sweep
file that cannot be used, is defined here, below :mod:`~prescribed.sweep.paths`
and :mod:`~prescribed.sweep.config` (which hands it on).
"""

from __future__ import annotations

import dataclasses

import math
from dataclasses import dataclass
from typing import Annotated, Any, Callable, Literal, Optional, Sequence, Union, cast

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    TypeAdapter,
    ValidationInfo,
    create_model,
    field_validator,
)
from pydantic_core import PydanticCustomError

from .. import controllers as _controllers
from .parameters import PARAMETERS, ParamInfo, full_width, g

__all__ = [
    "CONTROLLER_LABELS",
    "Choice",
    "Fixed",
    "FRICTION_MODELS",
    "Grid",
    "LogUniform",
    "MAP_COLORS",
    "Normal",
    "ParamSpec",
    "Params",
    "ReportTable",
    "SweepConfigError",
    "SweepFile",
    "SweepTable",
    "Uniform",
    "fail",
    "validation_messages",
]

#: Controller keys -> labels (the labels used everywhere else: figures, logs).
#: Registered controller names -> labels (:mod:`prescribed.controllers`).
CONTROLLER_LABELS = _controllers.labels()
MAP_COLORS = ("envelope_ratio", "held_fraction")
FRICTION_MODELS = ("paper", "mujoco")
#: The tables of a sweep file.
TABLES = ("sweep", "params", "report", "design")


class SweepConfigError(ValueError):
    """A sweep file that cannot be used: the message names file, line and key."""


def fail(message: str, *key: str | int) -> PydanticCustomError:
    """A validation error with its message as written; ``key`` continues the
    location of the value being validated (e.g. ``"high"`` inside a
    distribution's table)."""
    return PydanticCustomError("sweep", "{message}", {"message": message, "key": key})


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


# --------------------------------------------------------------------------
# [sweep]
# --------------------------------------------------------------------------


def _controller_keys(names: list[str]) -> tuple[str, ...]:
    keys: list[str] = []
    for k, c in enumerate(names):
        key = _controllers.key(c)
        if key is None:
            raise fail(f"unknown controller {c!r} (use {', '.join(repr(k) for k in CONTROLLER_LABELS)})", k)
        if key in keys:
            raise fail(f"controller {c!r} is listed twice", k)
        keys.append(key)
    return tuple(keys)


_Finite = Field(allow_inf_nan=False)


class SweepTable(_Table):
    """``[sweep]``: what to run, how often, and how to cut it into shards."""

    name: Optional[str] = None
    description: str = ""
    seed: Annotated[int, Field(ge=0, le=2**63 - 1)]
    samples: Annotated[int, Field(ge=1, le=10**9)]
    controllers: Annotated[list[str], Field(min_length=1), AfterValidator(_controller_keys)]
    experiment: Optional[str] = None
    duration: Annotated[Optional[float], _Finite, Field(gt=0)] = None
    dt: Annotated[Optional[float], _Finite, Field(gt=0)] = None
    transient: Annotated[Optional[float], _Finite, Field(ge=0)] = None
    friction_model: Literal["paper", "mujoco"] = "paper"
    shard_size: Annotated[int, Field(ge=1, le=10**6)] = 32
    worst_cases: Annotated[int, Field(ge=0, le=1000)] = 2
    chunk: Annotated[int, Field(ge=1, le=10**8)] = 1000
    #: Grid parameters over which the random draws are shared: samples that
    #: differ only in these points get the same plant and noise (a paired
    #: comparison, e.g. of an ablation's changes).
    paired: list[str] = []


# --------------------------------------------------------------------------
# [params]: distributions
# --------------------------------------------------------------------------


def _listify(x: Any) -> Any:
    return [x] if isinstance(x, (int, float)) and not isinstance(x, bool) else x


#: A number or a list of numbers (for ``com_shift`` also a list of [dx, dy, dz] rows).
Vector = Annotated[list[Union[float, list[float]]], BeforeValidator(_listify), Field(min_length=1)]
Points = Annotated[list[float], Field(min_length=1)]


@dataclass(frozen=True)
class ParamSpec:
    """A parameter's validated distribution, broadcast to ``width`` elements."""

    name: str
    dist: str
    width: int
    independent: bool
    given: bool  # written in the file (False: the default, fixed)
    value: tuple[float, ...] = ()
    low: tuple[float, ...] = ()
    high: tuple[float, ...] = ()
    mean: tuple[float, ...] = ()
    std: tuple[float, ...] = ()
    values: tuple[float, ...] = ()  # grid / choice points (scalars)
    #: An experiment key sampled by its dotted path (``pp_itsmc.mu``): its
    #: :class:`ParamInfo`, made for this sweep (None: a named parameter).
    path_info: Optional[ParamInfo] = None
    #: A key sampled over names (``loop.qd_estimator``): the names, in the
    #: file's order; the sample's value (and its summary column) is the index.
    labels: tuple[str, ...] = ()

    def value_of(self, x: float) -> Any:
        """The experiment value of a sampled ``x``: the name at index ``x``
        for a key sampled over names, None for an optional key's inf
        (the key left out), an int for an integer key, else the float."""
        if self.labels:
            return self.labels[int(x)]
        if self.info.absent_at_inf and x == math.inf:
            return None
        return int(x) if self.info.integer else float(x)

    def text_of(self, x: float) -> str:
        """``x`` as the README writes it (a name for a key sampled over names)."""
        return self.labels[int(x)] if self.labels else g(x)

    @property
    def info(self) -> ParamInfo:
        return self.path_info if self.path_info is not None else PARAMETERS[self.name]

    @property
    def varied(self) -> bool:
        if self.dist == "fixed":
            return False
        if self.dist in ("grid", "choice"):
            return len(set(self.values)) > 1
        if self.dist == "normal":
            return any(s > 0 for s in self.std)
        return any(lo != hi for lo, hi in zip(self.low, self.high))

    def describe(self) -> str:
        """One line for the README."""

        def fmt(xs: tuple[float, ...]) -> str:
            return g(xs[0]) if len(set(xs)) == 1 else "[" + ", ".join(g(x) for x in xs) + "]"

        if self.dist == "fixed" and self.labels:
            s = f"fixed {self.text_of(self.value[0])}"
        elif self.dist == "fixed":
            s = f"fixed {fmt(self.value)}"
        elif self.dist in ("uniform", "loguniform"):
            s = f"{self.dist} {fmt(self.low)} .. {fmt(self.high)}"
        elif self.dist == "normal":
            s = f"normal mean {fmt(self.mean)}, std {fmt(self.std)}"
            if any(math.isfinite(x) for x in self.low + self.high):
                s += f", truncated to [{fmt(self.low)}, {fmt(self.high)}]"
        else:
            s = f"{self.dist} of {{{', '.join(self.text_of(v) for v in self.values)}}}"
        if self.independent and self.info.per != "scalar":
            s += " (independent per " + ("link and axis" if self.info.per == "link3" else self.info.per) + ")"
        return s


def _bcast(v: tuple[float, ...], w: int) -> tuple[float, ...]:
    if len(v) == w:
        return tuple(v)
    if len(v) == 1:
        return tuple(v) * w
    if len(v) == 3 and w % 3 == 0:  # com_shift: one (dx, dy, dz) for every link
        return tuple(v) * (w // 3)
    raise ValueError(f"cannot broadcast {len(v)} values to {w}")


class _Resolver:
    """Checks a distribution against one parameter's domain and shape and
    broadcasts it (``n`` joints, ``key`` the distribution's own key)."""

    def __init__(self, info: ParamInfo, n: Optional[int]) -> None:
        self.info, self.n = info, n

    def finite(self, key: str, v: float) -> float:
        if math.isnan(v) or (math.isinf(v) and not (self.info.absent_at_inf and v > 0)):
            raise fail(f"must be finite, got {v!r}", key)
        return v

    def vector(self, key: str, raw: Sequence[Union[float, list[float]]]) -> tuple[float, ...]:
        """1 value, n values (per link/joint), for com_shift 3 (one shift for
        every link) or n x 3 (nested or flat)."""
        info, n = self.info, self.n
        flat: list[float] = []
        for k, item in enumerate(raw):
            if isinstance(item, list):
                if info.per != "link3" or len(item) != 3:
                    raise fail(f"element {k}: expected a number, got {item!r}", key)
                flat += item
            else:
                flat.append(item)
        vals = tuple(self.finite(key, float(v)) for v in flat)
        if n is not None:
            ok = {"scalar": (1,), "link": (1, n), "joint": (1, n), "link3": (1, 3, 3 * n)}[info.per]
            if len(vals) not in ok:
                what = {"scalar": "1 value", "link": f"1 or {n} values (one per link)",
                        "joint": f"1 or {n} values (one per joint)",
                        "link3": f"1 value, 3 values (dx, dy, dz) or {n} rows of 3 (one per link)"}[info.per]
                raise fail(f"expected {what}, got {len(vals)}", key)
        return vals

    def domain(self, key: str, vals: Sequence[float]) -> None:
        for v in vals:
            if not self.info.in_domain(v):
                raise fail(f"{g(v)} is outside {self.info.name}'s domain ({self.info.domain_text()})", key)


class _Dist(_Table):
    independent: Optional[bool] = None

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        """The distribution's fields, and the number of values each has."""
        raise NotImplementedError


class Fixed(_Dist):
    """``fixed``: ``value`` (also the bare-number and bare-list shorthand)."""

    dist: Literal["fixed"]
    value: Vector

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        value = r.vector("value", self.value)
        r.domain("value", value)
        return {"value": value}, len(value)


class Uniform(_Dist):
    """``uniform``: ``low``, ``high`` (integer parameters: integers, both ends included)."""

    dist: Literal["uniform"]
    low: Vector
    high: Vector

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        low, high = r.vector("low", self.low), r.vector("high", self.high)
        r.domain("low", low)
        r.domain("high", high)
        w = max(len(low), len(high))
        if len(low) not in (1, w) or len(high) not in (1, w):
            raise fail(f"low and high have {len(low)} and {len(high)} values")
        low, high = _bcast(low, w), _bcast(high, w)
        for a, b in zip(low, high):
            if not a <= b:
                raise fail(f"high ({g(b)}) must be >= low ({g(a)})", "high")
            if self.dist == "loguniform" and not a > 0:
                raise fail(f"loguniform needs low > 0, got {g(a)}", "low")
            if math.isinf(b) or math.isinf(a):
                raise fail("uniform bounds must be finite", "high")
        return {"low": low, "high": high}, w


class LogUniform(Uniform):
    """``loguniform``: ``low`` > 0, ``high``."""

    dist: Literal["loguniform"]  # type: ignore[assignment]


class Normal(_Dist):
    """``normal``: ``mean``, ``std``, optional ``low``/``high`` (a truncated normal)."""

    dist: Literal["normal"]
    mean: Vector
    std: Vector
    low: Optional[Vector] = None
    high: Optional[Vector] = None

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        info = r.info
        mean, std = r.vector("mean", self.mean), r.vector("std", self.std)
        for s in std:
            if not s >= 0:
                raise fail(f"must be >= 0, got {g(s)}", "std")
        low = r.vector("low", self.low) if self.low is not None else (info.low,)
        high = r.vector("high", self.high) if self.high is not None else (info.high,)
        w = max(len(mean), len(std), len(low), len(high))
        for key, v in (("mean", mean), ("std", std), ("low", low), ("high", high)):
            if len(v) not in (1, w):
                raise fail(f"has {len(v)} values, the others {w}", key)
        mean, std, low, high = (_bcast(v, w) for v in (mean, std, low, high))
        for k in range(w):
            lo = max(low[k], info.low)
            hi = min(high[k], info.high)
            if not lo <= hi:
                raise fail(f"truncation interval [{g(lo)}, {g(hi)}] is empty", "high")
            if std[k] == 0 and not info.in_domain(mean[k]):
                raise fail(f"{g(mean[k])} is outside {info.name}'s domain ({info.domain_text()}) and std = 0",
                           "mean")
            # A truncation window more than 6 std from the mean would make
            # redrawing hopeless: refuse it here rather than hang later.
            if std[k] > 0 and (lo - mean[k] > 6 * std[k] or mean[k] - hi > 6 * std[k]):
                raise fail(f"the window [{g(lo)}, {g(hi)}] lies more than 6 std from the mean {g(mean[k])}",
                           "mean")
        return {"mean": mean, "std": std, "low": tuple(max(a, info.low) for a in low),
                "high": tuple(min(b, info.high) for b in high)}, w


class Grid(_Dist):
    """``grid``: ``values``, or ``low``, ``high``, ``num`` (evenly spaced)."""

    dist: Literal["grid"]
    values: Optional[Points] = None
    low: Annotated[Optional[float], _Finite] = None
    high: Annotated[Optional[float], _Finite] = None
    num: Annotated[Optional[int], Field(ge=1, le=100000)] = None

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        ends = (self.low, self.high, self.num)
        if self.values is not None:
            if any(x is not None for x in ends):
                raise fail("give either values or low, high and num", "values")
            values = tuple(r.finite("values", v) for v in self.values)
            key = "values"
        else:
            if self.low is None or self.high is None or self.num is None:
                raise fail('dist = "grid" needs values, or low, high and num')
            lo, hi, num = self.low, self.high, self.num
            if not lo <= hi:
                raise fail(f"high ({g(hi)}) must be >= low ({g(lo)})", "high")
            values = tuple(lo + (hi - lo) * k / (num - 1) for k in range(num)) if num > 1 else (lo,)
            if r.info.integer:
                values = tuple(float(round(v)) for v in values)
            key = "low"
        r.domain(key, values)
        if self.independent:
            raise fail("a grid point is one value for every link/joint; use uniform or choice for "
                       "independent draws", "independent")
        if self.independent is None and r.info.per == "link3":
            raise fail(f"a grid point is one value for every link; {r.info.name} is independent per link "
                       "and axis unless `independent = false`")
        return {"values": values}, 1


class Choice(_Dist):
    """``choice``: ``values``, drawn uniformly."""

    dist: Literal["choice"]
    values: Points

    def resolve(self, r: _Resolver) -> tuple[dict[str, tuple[float, ...]], int]:
        values = tuple(r.finite("values", v) for v in self.values)
        r.domain("values", values)
        return {"values": values}, 1


DISTRIBUTIONS: dict[str, type[_Dist]] = {
    "fixed": Fixed, "uniform": Uniform, "loguniform": LogUniform,
    "normal": Normal, "grid": Grid, "choice": Choice,
}
Distribution = Annotated[
    Union[Fixed, Uniform, LogUniform, Normal, Grid, Choice], Field(discriminator="dist")
]


def _shorthand(x: Any) -> Any:
    """A bare number or list is ``{ dist = "fixed", value = ... }``."""
    if isinstance(x, list) or (isinstance(x, (int, float)) and not isinstance(x, bool)):
        return {"dist": "fixed", "value": x}
    return x


def _param_spec(info: ParamInfo) -> Callable[[_Dist, ValidationInfo], ParamSpec]:
    """The validator of one parameter: domain and shape, then the broadcast form."""

    def check(d: _Dist, vi: ValidationInfo) -> ParamSpec:
        n = (vi.context or {}).get("n")
        r = _Resolver(info, n)
        indep = d.independent if d.independent is not None else info.per == "link3"
        if indep and info.per == "scalar":
            raise fail(f"{info.name} is a single value; `independent` applies to per-link and "
                       "per-joint parameters", "independent")
        fields, w = d.resolve(r)
        dist: str = d.dist  # type: ignore[attr-defined]  # each subclass's tag
        path_info = info if info.name not in PARAMETERS else None
        if n is None:  # no arm yet: the shape is checked once the experiment is known
            return ParamSpec(info.name, dist, w, False, True, **cast(Any, fields), path_info=path_info)
        full, shared = full_width(info, n), info.shared_width
        if w == 1 or (info.per == "link3" and w == 3):
            width = full if indep else shared
        elif w == full:
            width = full
        else:  # pragma: no cover - _Resolver.vector checks lengths
            raise fail(f"expected 1 or {full} values")
        independent = width == full and width > shared
        if independent and dist == "fixed" and len(set(fields["value"])) == 1 and not indep:
            width, independent = shared, False
            fields["value"] = fields["value"][:shared]
        for key in ("value", "low", "high", "mean", "std"):
            if key in fields:
                fields[key] = _bcast(fields[key], width)
        return ParamSpec(info.name, dist, width, independent, True, **cast(Any, fields), path_info=path_info)

    return check


def path_param(info: ParamInfo, raw: Any, n: int) -> ParamSpec:
    """The distribution ``raw`` of an experiment key sampled by path
    (:func:`prescribed.sweep.config.path_info` made ``info``), validated as a
    named parameter's is. Raises :class:`pydantic.ValidationError` with
    locations relative to the key."""
    raw, labels = _names_to_indices(raw)
    if labels:
        info = dataclasses.replace(info, integer=True, low=0.0, low_open=False, high=float(len(labels) - 1),
                                   high_open=False, absent_at_inf=False)
    adapter: TypeAdapter[Any] = TypeAdapter(
        Annotated[Annotated[Distribution, AfterValidator(_param_spec(info))], BeforeValidator(_shorthand)]
    )
    spec: ParamSpec = adapter.validate_python(raw, context={"n": n})
    return dataclasses.replace(spec, labels=labels) if labels else spec


def _names_to_indices(raw: Any) -> tuple[Any, tuple[str, ...]]:
    """A key sampled over names (``"levant"``, ``values = ["difference",
    "levant"]``): the distribution over their indices, and the names."""
    if isinstance(raw, str):
        return {"dist": "fixed", "value": 0}, (raw,)
    if not isinstance(raw, dict):
        return raw, ()
    field = "values" if "values" in raw else "value" if "value" in raw else None
    vals = raw.get(field) if field else None
    items = vals if isinstance(vals, list) else [vals]
    if field is None or not any(isinstance(v, str) for v in items):
        return raw, ()
    if not all(isinstance(v, str) for v in items):
        raise ValueError("mixes names and numbers: give one kind")
    if raw.get("dist") not in ("grid", "choice", "fixed"):
        raise ValueError("names are sampled by grid, choice or fixed")
    labels = tuple(str(v) for v in dict.fromkeys(items))
    idx = [labels.index(v) for v in items]
    return {**raw, field: idx if isinstance(vals, list) else idx[0]}, labels


def _param_field(info: ParamInfo) -> Any:
    return (
        Annotated[Optional[Annotated[Distribution, AfterValidator(_param_spec(info))]],
                  BeforeValidator(_shorthand), Field(description=info.doc)],
        None,
    )


#: ``[params]``: one optional field per parameter (a :class:`ParamSpec` once validated).
Params: type[BaseModel] = create_model(  # type: ignore[call-overload]
    "Params", __base__=_Table, **{name: _param_field(info) for name, info in PARAMETERS.items()}
)


# --------------------------------------------------------------------------
# [report]
# --------------------------------------------------------------------------

_Bins = Annotated[int, Field(ge=1, le=200)]


def _bins(x: Any) -> Any:
    return [x, x] if isinstance(x, int) and not isinstance(x, bool) else x


class ReportTable(_Table):
    """``[report]``: the robustness maps."""

    maps: Optional[Annotated[list[Annotated[list[str], Field(min_length=2, max_length=2)]],
                             Field(min_length=1)]] = None
    #: bins per axis: an integer, or [nx, ny]
    map_bins: Annotated[list[_Bins], BeforeValidator(_bins), Field(min_length=2, max_length=2)] = [8, 8]
    map_color: Literal["envelope_ratio", "held_fraction"] = "envelope_ratio"

    @field_validator("maps")
    @classmethod
    def _two_axes(cls, maps: Optional[list[list[str]]]) -> Optional[list[list[str]]]:
        for k, m in enumerate(maps or []):
            if m[0] == m[1]:
                raise fail(f"a map needs two different axes, got {m}", k)
        return maps


class ExpectTable(_Table):
    """``[expect]``: the success criterion, written before the run (a
    pre-registered test): ``controller``'s runs keep psi(t) on the true
    state at every step (``envelope_held``; a run that ended early, or whose
    design was refused, never counts) in at least ``kept_fraction_min`` of
    the runs. With ``counts = "kept_or_back"`` a run also counts when it
    widened its envelope and came back with the true error inside psi + W
    at every step (:mod:`prescribed.sweep.outcomes`, issue #19's target);
    with ``among = "feasible"`` only the runs whose true plant can follow the
    reference within the torque limit count. The run reports pass or fail with the 95 % Wilson interval."""

    controller: str
    kept_fraction_min: Annotated[float, _Finite, Field(ge=0.0, le=1.0)]
    #: Which runs count: "kept" (kept psi), or "kept_or_back" (kept psi, or
    #: widened and back on the true error).
    counts: Literal["kept", "kept_or_back"] = "kept"
    #: Over which runs: "all", or "feasible" (the runs whose true plant can
    #: follow the reference within the true torque limit: MuJoCo's inverse
    #: dynamics along q_d minus the injected effects, as the comparison's
    #: feasibility table).
    among: Literal["all", "feasible"] = "all"
    #: Where the criterion comes from (the README quotes it).
    why: str = ""


class TuningTable(_Table):
    """``[tuning]``: the budget and protocol of ``python -m prescribed tune``
    on this sweep's samples as a training set (issue #19, point 5), written
    before the run. Every candidate of every controller runs ``seconds`` of
    the path on each sample's true plant and loop, told the sweep's design;
    a candidate is within budget when, on at least ``budget_fraction`` of the
    training runs, the run completed and every joint's TV(tau)/s after the
    transient is at most ``chattering_ss``. The peak torque's budget is the
    loop's own torque limit, which the plant enforces."""

    #: Length of each candidate's training run, s.
    seconds: Annotated[float, _Finite, Field(gt=0)]
    #: The TV(tau)/s budget after the transient, N m/s, per joint.
    chattering_ss: Annotated[float, _Finite, Field(gt=0)]
    #: The fraction of training runs on which the budget must hold.
    budget_fraction: Annotated[float, _Finite, Field(gt=0.0, le=1.0)] = 0.9
    #: Where the budget comes from (the README quotes it).
    why: str = ""


class SweepFile(_Table):
    """The whole file."""

    sweep: SweepTable
    params: Params = Field(default_factory=Params)  # type: ignore[valid-type]
    report: ReportTable = ReportTable()
    #: What the controllers are told, as in an experiment file: ``"loop"``
    #: (each sample's true loop, said explicitly) or a ``[design]`` table (one
    #: frozen design for every sample; its keys are checked by the Rust schema).
    design: Optional[Union[Literal["loop"], dict[str, Any]]] = None
    expect: Optional[ExpectTable] = None
    tuning: Optional[TuningTable] = None


# --------------------------------------------------------------------------
# Errors in TOML terms
# --------------------------------------------------------------------------


def toml_key(path: Sequence[str | int]) -> str:
    """``("report", "maps", 0, 1)`` -> ``report.maps[0][1]``."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _document_path(doc: Any, loc: Sequence[str | int]) -> tuple[list[str | int], Optional[str], Any]:
    """The part of pydantic's ``loc`` that names keys of ``doc`` (the union's
    tags and the shorthand's implied ``value`` dropped), the key that ``loc``
    goes on to but the document lacks (a missing key), and the value there."""
    node, path = doc, []
    for part in loc:
        if isinstance(node, dict) and part in node:
            node = node[part]
            path.append(part)
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
            path.append(part)
        elif isinstance(node, dict) and node.get("dist") == part:
            continue  # the discriminated union's tag
        elif isinstance(node, dict) and isinstance(part, str):
            return path, part, node
        else:
            continue  # a union member's name, or inside a shorthand
    return path, None, node


def _allowed(path: Sequence[str | int], node: Any) -> str:
    if not path and not isinstance(node, dict):
        return ("unknown top-level key (a sweep file has the tables [sweep], [params], [report], [design], "
                "[expect], [tuning], and `design = \"loop\"`)")
    if not path:
        return ("unknown table (allowed: [sweep], [params], [report], [design], [expect], [tuning]; the gains, "
                "path and plant belong in the experiment file that sweep.experiment names)")
    if list(path) == ["params"]:
        return (f"unknown parameter (allowed: {', '.join(PARAMETERS)}; or a controller's key by its "
                "path, as a table: [params.pp_itsmc] mu = {...})")
    if list(path) == ["sweep"]:
        return f"unknown key (allowed: {', '.join(sorted(SweepTable.model_fields))})"
    if list(path) == ["report"]:
        return f"unknown key (allowed: {', '.join(sorted(ReportTable.model_fields))})"
    model = DISTRIBUTIONS.get(str(node.get("dist"))) if isinstance(node, dict) else None
    if model is not None and path[0] == "params":
        return (f"unknown key for dist = {node['dist']!r} (allowed: "
                f"{', '.join(sorted(model.model_fields))})")
    return "unknown key"


def _got(x: Any) -> str:
    return f", got {x!r}" if not isinstance(x, (dict, list)) or len(repr(x)) < 60 else ""


def _message(err: Any, doc: Any) -> tuple[list[str | int], str]:
    """One pydantic error as (TOML path, message)."""
    loc = list(err["loc"])
    kind, ctx = err["type"], err.get("ctx") or {}
    if kind == "sweep":
        loc += list(ctx.get("key", ()))
    path, missing, node = _document_path(doc, loc)
    if kind == "extra_forbidden":
        parent = _at(doc, path[:-1])
        return path, _allowed(path[:-1], parent if path[:-1] else node)
    if kind == "missing" and missing is not None:
        if not path:
            return path, (f"missing the [{missing}] table (seed, samples, controllers); an experiment "
                          "file (gains, path, plant) is run with `python -m prescribed reproduce --config FILE`")
        if isinstance(node, dict) and node.get("dist") in DISTRIBUTIONS:
            return path, f"dist = {node['dist']!r} needs {missing}"
        return path, f"missing key `{missing}`"
    if kind == "union_tag_not_found":
        return path, f"a distribution's table needs `dist` (one of {', '.join(DISTRIBUTIONS)})"
    if kind == "union_tag_invalid":
        got = node.get("dist") if isinstance(node, dict) else None
        return path + ["dist"] * (isinstance(node, dict) and "dist" in node), (
            f"`dist` must be one of {', '.join(DISTRIBUTIONS)}, got {got!r}")
    if kind in ("model_attributes_type", "model_type", "dict_type"):
        if len(path) == 2 and path[0] == "params":
            return path, f"expected a number, a list or a table with `dist`{_got(err['input'])}"
        return path, f"expected a table{_got(err['input'])}"
    if kind == "sweep":
        return path, ctx["message"]
    return path, f"{err['msg']}{_got(err['input'])}"


def _at(doc: Any, path: Sequence[str | int]) -> Any:
    for p in path:
        doc = doc[p]
    return doc


def validation_messages(exc: ValidationError, doc: dict[str, Any]) -> list[tuple[list[str | int], str]]:
    """Each error of ``exc`` once, as (TOML path, message), in the schema's
    order; a key with several errors (one per member of a union) keeps the first."""
    seen: dict[str, tuple[list[str | int], str]] = {}
    for err in exc.errors(include_url=False):
        path, msg = _message(err, doc)
        seen.setdefault(toml_key(path), (path, msg))
    return list(seen.values())
