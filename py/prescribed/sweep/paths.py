"""Experiment keys a sweep samples by their dotted path (issue #18, point 2).

A sweep file names an experiment and samples any of its keys:
``[params.loop] delay_steps = {...}``, ``[params.design] noise_q = ...``,
``[params.plant] disturbance_scale``, ``[params.model] mass_scale``,
``[params.pp_itsmc_robust] phi_cap``. Each sample's experiment is the
sweep's with those keys set (:func:`sample_experiment`); its loop, plant
effects and controllers are then built from it the way every command
builds them (``ExperimentConfig``: the Rust schema, ``Design::tell``).
A new parameter needs no code.

- A key's stream number is fixed by its path (CRC-32), or, for the keys
  that replaced a named parameter of earlier sweep files, that parameter's
  (:data:`prescribed.sweep.parameters.PATHS`), so their draws are the same.
- A key sampled over names (``loop.qd_estimator = { dist = "grid",
  values = ["difference", "levant"] }``) draws the index of a name.
- An optional key of ``[loop]`` or ``[design]`` (``torque_limit``,
  ``encoder_counts``, ``torque_rate_limit``, and ``noise_cutoff_hz``, whose
  default is inf: white noise) is left out at the value inf.
- ``CONTROLLER.ablation`` takes the names of the ablations the controller
  declares (``prescribed.controller_declared``), or ``"none"``; a name sets
  the keys of the controller's table its declaration lists, over every
  other key the sample sets.
- Each support value is checked by the Rust schema before the run; an error
  names the sweep file, line and key.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import tomllib
import zlib
from typing import Any, Optional, Protocol, Sequence

import tomli_w
from pydantic import ValidationError

from .parameters import PATHS, ParamInfo, g
from .schema import CONTROLLER_LABELS, ParamSpec, SweepConfigError, path_param, validation_messages

__all__ = ["PATH_STREAM_BASE", "SAMPLED_TABLES", "ABLATION_KEY", "NO_ABLATION", "path_info", "apply",
           "sample_experiment", "path_params", "ablations"]

#: Stream numbers of keys sampled by path start here (named parameters and
#: the noise stream sit below it).
PATH_STREAM_BASE = 1 << 20
#: The experiment's tables, besides the controllers', whose keys a sweep samples.
SAMPLED_TABLES = ("loop", "design", "plant", "model")
#: ``[model]`` keys a sample may change (the others shape the nominal model,
#: which a sweep builds once).
MODEL_KEYS = ("mass_scale",)
#: The pseudo-key of a controller's table that names one of its ablations.
ABLATION_KEY = "ablation"
#: The ablation name that changes nothing.
NO_ABLATION = "none"


class _Where(Protocol):
    def error(self, path: Sequence[str | int], msg: str) -> Exception: ...

    def message(self, path: Sequence[str | int], msg: str) -> str: ...


def _default_loop() -> dict[str, Any]:
    from .._core import ExperimentConfig

    opts = dict(ExperimentConfig.default().loop_options())
    opts.pop("seed", None)
    return opts


def ablations(controller: str) -> dict[str, str]:
    """Name -> TOML keys of each ablation ``controller`` declares."""
    from .._core import controller_declared

    return {name: keys for name, keys, _doc in controller_declared(controller)["ablations"]}


def path_info(path: str, current: Any, optional: bool = False) -> ParamInfo:
    """The :class:`ParamInfo` of the experiment key ``path``: its declaration
    if it has one (:data:`PATHS`); else one value per sample (a per-joint key
    gets it on every joint), an integer where the experiment's value is one,
    any finite real (the Rust schema checks the domain; inf leaves an
    ``optional`` key out), and a stream fixed by the path alone. A
    ``design.KEY`` takes the domain and unit of ``loop.KEY``."""
    if path in PATHS:
        return PATHS[path]
    pid = PATH_STREAM_BASE + zlib.crc32(path.encode())
    table, key = path.split(".", 1)
    if table == "design" and f"loop.{key}" in PATHS:
        base = PATHS[f"loop.{key}"]
        return dataclasses.replace(base, name=path, pid=pid, doc=f"what the controllers are told: {base.doc}",
                                   map_rank=50)
    first = current[0] if isinstance(current, list) and current else current
    integer = isinstance(first, int) and not isinstance(first, bool)
    return ParamInfo(path, pid, "scalar", integer, -math.inf, True, math.inf, True, "",
                     f"the experiment's `{path}`, sampled by path", default=None, map_rank=50,
                     absent_at_inf=optional)


def apply(exp: dict[str, Any], spec: ParamSpec, x: float) -> None:
    """Sets ``spec``'s key of ``exp`` (an experiment as a dict, changed in
    place) to the sampled ``x``: a name, a number, an ablation's keys, or
    (inf of an optional key) no key."""
    table, key = spec.name.split(".", 1)
    node = exp.setdefault(table, {})
    v = spec.value_of(x)
    if key == ABLATION_KEY and table not in SAMPLED_TABLES:
        if v != NO_ABLATION:
            node.update(tomllib.loads(ablations(table)[v]))
        return
    if v is None:
        node.pop(key, None)
        return
    if not spec.labels and not spec.info.integer and isinstance(v, float) and spec.info.pid > PATH_STREAM_BASE \
            and key not in node and v.is_integer():
        v = int(v)  # a key the experiment leaves out, of a type not known here: serde takes an int for a float
    node[key] = v


def sample_experiment(params: Sequence[ParamSpec], experiment: dict[str, Any], design: Any,
                      values: dict[str, Any]) -> dict[str, Any]:
    """The sample's experiment: ``experiment`` with the sweep's ``design``
    (``"loop"``, a table, or None: the experiment's own) and every key of
    ``params`` sampled by path set to the sample's ``values``."""
    exp = copy.deepcopy(experiment)
    if design is not None:
        exp["design"] = copy.deepcopy(design)
    # An ablation changes one part from what the table says, so it is set last.
    last = [p for p in params if p.path_info is not None and _is_ablation(p)]
    for p in [p for p in params if p.path_info is not None and not _is_ablation(p)] + last:
        apply(exp, p, float(values[p.name][0]))
    return exp


def _is_ablation(p: ParamSpec) -> bool:
    table, key = p.name.split(".", 1)
    return key == ABLATION_KEY and table not in SAMPLED_TABLES


def _have(table: str, exp: dict[str, Any], design: Any, n: int) -> dict[str, Any]:
    """The keys ``table`` of the experiment has, resolved (defaults included)."""
    from .._core import ExperimentConfig

    if table == "loop":
        return {**_default_loop(), **exp.get("loop", {})}
    if table == "design":
        return {**_default_loop(), **(design if isinstance(design, dict) else {})}
    if table in ("plant", "model"):
        return dict(exp.get(table, {}))
    return dict(ExperimentConfig.from_toml_str(tomli_w.dumps(exp), n).told_params(table, n))


def path_params(tables: dict[str, dict[str, Any]], exp: dict[str, Any], controllers: tuple[str, ...],
                design: Any, n: int, where: _Where) -> list[ParamSpec]:
    """The experiment keys the sweep samples by path (``[params.TABLE] KEY``),
    each checked by the Rust schema at every support value (its error names
    the key). ``design`` is the sweep's (``"loop"``, a table or None)."""
    from .._core import ExperimentConfig

    out: list[ParamSpec] = []
    default_loop = _default_loop()
    for table, keys in tables.items():
        if table not in controllers and table not in SAMPLED_TABLES:
            what = ("a controller this sweep runs" if table in CONTROLLER_LABELS
                    else "an experiment table: " + ", ".join(SAMPLED_TABLES) + ", or a controller's")
            raise where.error(["params", table],
                              f"unknown parameter; a table here samples {what} keys by path "
                              f"(controllers: {', '.join(controllers)})")
        if table == "design" and not isinstance(design, dict):
            said = ('design = "loop" (the controllers are told each sample\'s [loop]): sample loop keys, '
                    "or state a [design] table") if design == "loop" else \
                "no [design]: state a [design] table to sample its keys"
            raise where.error(["params", table], f"the sweep states {said}")
        have = _have(table, exp, design, n)
        for key, raw in keys.items():
            path = f"{table}.{key}"
            if table == "model" and key not in MODEL_KEYS:
                raise where.error(["params", table, key],
                                  f"`{path}` shapes the nominal model, which a sweep builds once; a sample "
                                  f"may change {', '.join('model.' + k for k in MODEL_KEYS)}")
            is_ablation = key == ABLATION_KEY and table in controllers
            if is_ablation:
                names = [NO_ABLATION, *ablations(table)]
                given = raw.get("values", raw.get("value")) if isinstance(raw, dict) else raw
                for v in given if isinstance(given, list) else [given]:
                    if v not in names:
                        raise where.error(["params", table, key],
                                          f"{v!r} is not an ablation of {table} (its ablations: {', '.join(names)})")
            elif key not in have and table not in ("loop", "design"):
                raise where.error(["params", table, key],
                                  f"`{path}` is not a key of the experiment's [{table}] "
                                  f"(its keys: {', '.join(sorted(have)) or 'none'})")
            # Optional: a key the default loop leaves out, or whose default is inf
            # (noise_cutoff_hz: white); inf then leaves it out, at its default.
            optional = table in ("loop", "design") and key != "plant_gain_min" and \
                (key not in default_loop or default_loop[key] == math.inf)
            info = path_info(path, have.get(key), optional)
            if is_ablation:
                info = dataclasses.replace(info, doc=f"one of {table}'s declared ablations, by name "
                                                     "(none: its table as it is)")
            try:
                spec = path_param(info, raw, n)
            except ValidationError as exc:
                lines = [where.message(["params", table, key, *p], m)
                         for p, m in validation_messages(exc, raw if isinstance(raw, dict) else {})]
                raise SweepConfigError(lines[0] if len(lines) == 1 else f"{len(lines)} errors:\n" + "\n".join(lines)) \
                    from None
            except ValueError as exc:
                raise where.error(["params", table, key], str(exc)) from None
            out.append(spec)
        # Each support value with the table's other fixed keys at their values
        # (a fixed set of gains is checked together: e.g. CTC's Routh
        # condition ki < kd kp), the rest at the experiment's.
        mine = [sp for sp in out if sp.name.split(".", 1)[0] == table]
        fixed = [sp for sp in mine if sp.dist == "fixed"]
        for spec in mine:
            key = spec.name.split(".", 1)[1]
            others = [sp for sp in fixed if sp is not spec]
            for x in _support(spec):
                values = {sp.name: list(sp.value) for sp in others} | {spec.name: [x] * spec.width}
                probe = sample_experiment([*others, spec], exp, design, values)
                try:
                    cfg = ExperimentConfig.from_toml_str(tomli_w.dumps(probe), n)
                    if table in controllers:
                        cfg.told_params(table, n)
                except ValueError as exc:
                    msg = str(exc).split(": ", 1)[-1] if "<string>" in str(exc) else str(exc)
                    unknown = f"[{table}] has no key"
                    if unknown in msg:  # not a key at all: what the table has
                        raise where.error(["params", table, key], msg[msg.index(unknown):]) from None
                    # A fixed key of the table that the schema's message names is the culprit.
                    named = re.search(r"parameter `(\w+)`", msg)
                    culprit = next((sp for sp in others if named and sp.name == f"{table}.{named.group(1)}"), None)
                    if culprit is not None:
                        raise where.error(["params", table, culprit.name.split(".", 1)[1]],
                                          f"{culprit.text_of(culprit.value[0])}: {msg}") from None
                    raise where.error(["params", table, key], f"{spec.text_of(x)}: {msg}") from None
    return out


def _support(p: ParamSpec) -> list[float]:
    """Every value the distribution can take at its ends (fixed value, grid or choice points, window)."""
    return [float(x) for k in ("value", "values", "low", "high") for x in getattr(p, k)]


def describe_value(p: ParamSpec, x: float) -> str:
    """A sampled value as the README writes it."""
    return p.text_of(x) if p.labels else ("none" if p.info.absent_at_inf and x == math.inf else g(x))


def ideal_value(p: ParamSpec) -> Optional[float]:
    """The value of a ``[loop]`` key ``p`` in the ideal loop (the default
    loop's value; inf for an optional key), as its samples hold it, or None
    when ``p`` cannot take it (a name not listed)."""
    key = p.name.split(".", 1)[1]
    default = _default_loop().get(key)
    if default is None:
        return math.inf if p.info.absent_at_inf else None
    if p.labels:
        return float(p.labels.index(default)) if default in p.labels else None
    return float(default)


def varies(params: Sequence[ParamSpec], name: str) -> bool:
    """Whether the sweep varies parameter ``name``."""
    return any(p.name == name and p.varied for p in params)


def spec_of(params: Sequence[ParamSpec], name: str) -> Optional[ParamSpec]:
    return next((p for p in params if p.name == name), None)
