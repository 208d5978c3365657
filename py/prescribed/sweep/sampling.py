"""Sample ``i`` of a sweep, from ``(seed, i)`` alone.

Each parameter of sample ``i`` is drawn from its own stream,
``Generator(PCG64(SeedSequence(seed, spawn_key=(i, pid))))`` with ``pid``
the parameter's fixed stream number (:data:`prescribed.sweep.config.PARAMETERS`;
for an experiment key sampled by path, a number fixed by the path),
so a sample never depends on the samples before it, on how the sweep is cut
into shards, or on which other parameters the file varies. ``grid``
parameters take their point ``i mod G`` of the Cartesian product of every
grid (the first declared varies slowest). The measurement-noise seed of the
loop comes from stream :data:`~prescribed.sweep.config.NOISE_STREAM`; it is
the same for every controller of the sample (common random numbers, so the
controllers are compared on the same noise). With ``[sweep] paired``, the
random draws and the noise seed of sample ``i`` are those of the sample with
the paired grid parameters at their first point (:func:`draw_index`): samples
that differ only there share their plant and noise.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np

from .config import NOISE_STREAM, ParamSpec, SweepConfig, param_columns

__all__ = ["Sample", "draw_index", "draw_sample", "draw_samples", "noise_seed"]

_MAX_REDRAWS = 100_000


@dataclass(frozen=True)
class Sample:
    """One sampled set-up: each parameter's values (length = its width)."""

    index: int
    values: dict[str, np.ndarray]
    noise_seed: int

    def get(self, name: str) -> np.ndarray:
        return self.values[name]

    def scalar(self, name: str) -> float:
        v = self.values[name]
        if v.size != 1:
            raise ValueError(f"{name} has {v.size} values, not one")
        return float(v[0])

    def row(self, cfg: SweepConfig) -> dict[str, float]:
        """The parameter columns of this sample, as in the summary."""
        out: dict[str, float] = {}
        for p in cfg.params:
            for c, v in zip(param_columns(p, cfg.n), self.values[p.name]):
                out[c] = float(v)
        return out


def _rng(seed: int, i: int, stream: int) -> np.random.Generator:
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(i, stream))))


def noise_seed(seed: int, i: int) -> int:
    """The loop's measurement-noise seed of sample ``i`` (< 2**52, exact as a float)."""
    ss = np.random.SeedSequence(seed, spawn_key=(i, NOISE_STREAM))
    return int(ss.generate_state(1, np.uint64)[0] >> np.uint64(12))


def _grid_digits(cfg: SweepConfig, i: int) -> dict[str, int]:
    grid = cfg.grid
    if not grid:
        return {}
    cell = i % cfg.grid_size
    out = {}
    stride = cfg.grid_size
    for p in grid:
        stride //= len(p.values)
        out[p.name] = (cell // stride) % len(p.values)
    return out


def draw_index(cfg: SweepConfig, i: int) -> int:
    """The index whose random streams sample ``i`` draws from: ``i`` with the
    grid digits of ``cfg.paired`` set to 0 (``i`` itself without pairing)."""
    if not cfg.paired:
        return i
    stride = cfg.grid_size
    for p in cfg.grid:
        stride //= len(p.values)
        if p.name in cfg.paired:
            i -= ((i % cfg.grid_size) // stride % len(p.values)) * stride
    return i


def _draw(p: ParamSpec, rng: np.random.Generator, digit: int | None) -> np.ndarray:
    info = p.info
    w = p.width
    if p.dist == "fixed":
        return np.array(p.value, dtype=float)
    if p.dist == "grid":
        assert digit is not None
        return np.full(w, p.values[digit], dtype=float)
    if p.dist == "choice":
        k = rng.integers(0, len(p.values), size=w)
        return np.array([p.values[j] for j in k], dtype=float)
    lo, hi = np.array(p.low, dtype=float), np.array(p.high, dtype=float)
    if p.dist == "uniform":
        if info.integer:
            return rng.integers(lo.astype(np.int64), hi.astype(np.int64), size=w, endpoint=True).astype(float)
        return lo + (hi - lo) * rng.random(w)
    if p.dist == "loguniform":
        if info.integer:  # log-uniform on [low, high + 1), floored: every integer in [low, high]
            u = np.exp(np.log(lo) + (np.log(hi + 1.0) - np.log(lo)) * rng.random(w))
            return np.minimum(np.floor(u), hi)
        return np.exp(np.log(lo) + (np.log(hi) - np.log(lo)) * rng.random(w))
    # truncated normal, by redrawing each element until it lies in the window
    mean, std = np.array(p.mean, dtype=float), np.array(p.std, dtype=float)
    out = np.empty(w)
    for j in range(w):
        for _ in range(_MAX_REDRAWS):
            x = float(mean[j] + std[j] * rng.standard_normal())
            if info.integer:
                x = float(round(x))
            if lo[j] <= x <= hi[j] and info.in_domain(x):
                out[j] = x
                break
        else:  # pragma: no cover - config validation keeps the window within 6 std
            raise ValueError(f"{p.name}: no draw of the normal fell in [{lo[j]}, {hi[j]}]")
    return out


def draw_sample(cfg: SweepConfig, i: int) -> Sample:
    """Sample ``i`` (0 <= i < cfg.samples) of the sweep."""
    if not 0 <= int(i) < cfg.samples:
        raise IndexError(f"sample {i} out of range (the sweep has {cfg.samples})")
    i = int(i)
    digits = _grid_digits(cfg, i)
    j = draw_index(cfg, i)
    values = {}
    for p in cfg.params:
        rng = None if p.dist in ("fixed", "grid") else _rng(cfg.seed, j, p.info.pid)
        v = _draw(p, rng, digits.get(p.name))  # type: ignore[arg-type]
        if not all(p.info.in_domain(float(x)) for x in v):  # pragma: no cover
            raise ValueError(f"sample {i}: {p.name} = {v} left its domain")
        values[p.name] = v
    return Sample(i, values, noise_seed(cfg.seed, j))


def draw_samples(cfg: SweepConfig, indices: Iterable[int]) -> list[Sample]:
    return [draw_sample(cfg, i) for i in indices]

