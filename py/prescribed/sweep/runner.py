"""Running a sweep: shards, on this machine or on Dask, resumable.

The sweep is cut into shards of ``shard_size`` consecutive samples. A shard
is one task: it draws its samples (from ``(seed, i)`` alone), compiles their
plants through MjSpec and runs every (sample, controller) simulation with
:func:`prescribed.batch.run_batch` (``mode="batch"``: one batch, the
controller inside MuJoCo's step, on every core) or one simulation at a time
(``mode="serial"``: the reference for the batched results). Shards go to an
executor, the one code path of every mode:

- ``batch`` / ``serial``: an in-process executor (a shard runs when
  submitted);
- ``dask``: ``distributed.Client.get_executor()`` on a ``LocalCluster``
  (``workers`` processes) or on an existing cluster (``scheduler =
  "tcp://HOST:PORT"``); each worker runs one shard at a time (the in-step
  controller is process-wide) with its threads inside the batch.

As each shard completes, the client writes ``shards/shard-00012.npz``
atomically. ``resume=True`` skips the shards already written (the
manifest ``sweep.json`` must match the configuration). The summary is then
assembled from the shard files in sample order, so it is byte-identical in
every mode, with any number of workers, and after any number of restarts.
``overwrite=True`` sets the previous sweep aside in ``.previous/`` and puts
it back if the new run fails (:func:`_prepare`).
"""

from __future__ import annotations

import functools
import io as _io
import json
import math
import os
import platform
import signal
import socket
import sys
import threading
import time
import tomllib
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

import mujoco
import numpy as np

from .. import io as rio
from .._core import __version__ as _version
from .. import metrics as M
from .._core import WIDEN_RETURNED, controller_names, controller_state_names
from ..batch import BatchResult, run_batch, run_episode_fast
from ..episode import run_episode
from ..instep import layout
from ..plant import MujocoPlant
from ..resources import display_path
from . import plants
from .folder import (MANIFEST, SHARD_DIR, STASH_DIR, WORST_DIR, drop_stash, recover_stash, restore, stash, stash_note,
                     sweep_files, unlink_files)
from .config import CONTROLLER_LABELS, SweepConfig, load_sweep_config
from .sampling import draw_sample
from .summary import METRICS, read_summary, summary_rows, write_summary

__all__ = ["MODES", "SweepResult", "run_shard", "run_sweep", "shard_path", "load_shard", "SweepInterrupted"]

MODES = ("batch", "serial", "dask")
#: This run's mode, timings and machine (not committed; results.json is machine-independent).
RUN_INFO = "run.json"
_SHARD_LOCK = threading.Lock()  # the in-step controller is process-wide


class SweepError(ValueError):
    """A sweep that cannot run or resume as asked."""


class SweepInterrupted(RuntimeError):
    """Raised by the test hook ``stop_after`` (a simulated kill)."""


_BUILD_ID: Optional[str] = None


def build_id() -> str:
    """Identity of the code that computes: the extension's file hash and the
    MuJoCo version. Shards of two builds are never mixed (a rebuilt
    extension may change the last bits of every result)."""
    global _BUILD_ID
    if _BUILD_ID is None:
        import hashlib

        from .. import _core

        h = hashlib.sha256()
        with open(_core.__file__, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _BUILD_ID = f"prescribed {_version} ({h.hexdigest()[:16]}), mujoco {mujoco.__version__}"
    return _BUILD_ID


def shard_path(out: Path, shard: int) -> Path:
    return Path(out) / SHARD_DIR / f"shard-{shard:05d}.npz"


def _worker_threads(default: int) -> int:
    """Threads a shard's batch may use: the Dask worker's, else ``default``."""
    try:
        from distributed import get_worker

        w = get_worker()
    except (ImportError, ValueError):
        return default
    st = getattr(w, "state", None)
    return int(getattr(st, "nthreads", None) or getattr(w, "nthreads", None) or default)


def run_shard(cfg: SweepConfig, shard: int, mode: str = "batch", nthread: Optional[int] = None) -> dict[str, Any]:
    """Run one shard; return its results as plain arrays (see :func:`load_shard`)."""
    if mode not in ("batch", "serial"):
        raise ValueError(f"shard mode must be 'batch' or 'serial', got {mode!r}")
    nthread = _worker_threads(0) if nthread is None else int(nthread)
    # The whole shard holds the lock, plant compilation included: mjcb_control
    # is process-wide and MjSpec.compile runs MuJoCo's forward passes
    # (mj_setConst), so a plant compiled in another thread while a batch runs
    # would reach the in-step controller (which refuses it and fails the batch).
    with _SHARD_LOCK:
        return _run_shard(cfg, shard, mode, nthread)


def _run_shard(cfg: SweepConfig, shard: int, mode: str, nthread: int) -> dict[str, Any]:
    t0 = time.perf_counter()
    rng = cfg.shard_range(shard)
    setup = plants.Setup(cfg)
    samples = [draw_sample(cfg, i) for i in rng]
    models = [plants.build_model(cfg, s) for s in samples]
    # Every (sample, controller) in order; a controller whose design the
    # experiment's schema refuses for the sample (e.g. no stable phi for the
    # stated model-error bound at the true control period) is not run: its
    # row is a `design_refused` outcome with the refusal as its message.
    entries: list[tuple[int, str, int, Any, Any, str]] = []
    params = np.array([[v for v in s.row(cfg).values()] for s in samples], dtype=float)
    for k, (s, m) in enumerate(zip(samples, models)):
        env = setup.envelope(s)  # the sample's psi(t): every controller is judged on it
        for c in cfg.runs:
            try:
                lp, why = setup.loop(s, c), ""
            except plants.DesignRefused as exc:
                lp, why = None, str(exc)
            entries.append((s.index, c, k, (m, lp, env) if lp is not None else None, None, why))
    # The registered controllers in one batch (in MuJoCo's step), then the
    # Python ones, each on the Python-driven loop; rows follow that order.
    python = {label for label, _ in cfg.python_controllers}
    batch_rows = [i for i, e in enumerate(entries) if e[3] is not None and e[1] not in python]
    python_rows = [i for i, e in enumerate(entries) if e[3] is not None and e[1] in python]
    run_rows = batch_rows + python_rows
    sim_models = [entries[i][3][0] for i in batch_rows]
    loops = [entries[i][3][1] for i in batch_rows]
    envelopes = [entries[i][3][2] for i in batch_rows]
    ctrl = [entries[i][1] for i in run_rows]
    t_build = time.perf_counter() - t0
    nsim = len(loops)
    t1 = time.perf_counter()
    res: list[Any]
    if nsim == 0:
        res = []
    elif mode == "batch":
        envelope = setup.pp if all(e is setup.pp for e in envelopes) else envelopes
        res = [run_batch(sim_models, loops, list(range(nsim)), setup.q0, setup.qd0, cfg.steps, envelope,
                         cfg.transient, chunk=cfg.chunk, nthread=nthread)]
    else:
        res = [run_batch([m], [lp], [0], setup.q0, setup.qd0, cfg.steps, env, cfg.transient,
                         chunk=cfg.chunk, nthread=1) for m, lp, env in zip(sim_models, loops, envelopes)]
    for i in python_rows:
        m, lp, env = entries[i][3]
        res.append(python_run(m, lp, env, setup, cfg))
        loops.append(lp)
    nsim = len(run_rows)
    t_step = time.perf_counter() - t1
    widen = _widening(res, ctrl, loops, cfg.n)
    for r, (peak, ret, bound, true_ret) in zip(res, widen):
        r.metrics["widen_peak"], r.metrics["widen_return"], r.metrics["widen_bound"] = peak, ret, bound
        r.metrics["true_return"] = true_ret
    total = len(entries)

    def cat(f: Callable[[Any], Any], fill: Any, dtype: Any, shape: tuple[int, ...] = ()) -> np.ndarray:
        """One column over every entry: the runs' values, ``fill`` on refused rows."""
        out = np.full((total, *shape), fill, dtype=dtype)
        if res:
            out[run_rows] = np.concatenate([np.asarray(f(r)) for r in res]).reshape(nsim, *shape)
        return out

    refused = [i for i, e in enumerate(entries) if e[3] is None]
    status = cat(lambda r: r.status, "design_refused", object)
    message = cat(lambda r: r.message, "", object)
    for i in refused:
        message[i] = f"design refused: {entries[i][5]}"
    prow = [e[2] for e in entries]
    return {
        "shard": shard,
        "sample": np.asarray([e[0] for e in entries], dtype=np.int64),
        "controller": np.asarray([e[1] for e in entries], dtype=str),
        "status": np.asarray(status, dtype=str),
        "message": np.asarray(message, dtype=str),
        "t_end": cat(lambda r: r.t_end, 0.0, float),
        "exit_joint": cat(lambda r: r.exit_joint, 0, np.int64),
        "exit_values": cat(lambda r: r.exit_values, np.nan, float, (3,)),
        "steps": cat(lambda r: r.steps_done, 0, np.int64),
        "metrics": {k: cat(functools.partial(_metric, k), np.nan, float, (cfg.n,)) for k in METRICS},
        "params": params[np.asarray(prow, dtype=np.int64)],
        "meta": {
            "shard": shard,
            "samples": [rng.start, rng.stop],
            "config_sha256": cfg.sha256,
            "build": build_id(),
            "mode": mode,
            "nthread": nthread,
            "host": socket.gethostname(),
            "pid": os.getpid(),
            "build_seconds": t_build,
            "step_seconds": t_step,
            "sim_steps": int(nsim * cfg.steps),
        },
    }


def python_run(model: Any, loop: Any, env: Any, setup: Any, cfg: SweepConfig) -> BatchResult:
    """One run of a controller written in Python, on the Python-driven loop
    (:func:`prescribed.episode.run_episode`), as a one-simulation
    :class:`~prescribed.batch.BatchResult`: its status, exit and the batch's
    online metrics computed from the log at the control steps by
    :mod:`prescribed.metrics` (the same definitions; the tests check they
    agree to 1e-9), the steady-state ones NaN when the run ended before the
    transient was over."""
    n = cfg.n
    ep = run_episode(MujocoPlant(model), loop, cfg.steps, setup.q0, setup.qd0, setup.reference, env.psi,
                     "python")
    period = int(tomllib.loads(loop.config_toml()).get("control_period", 1))
    log = {k: v[::period] for k, v in ep.log.items()}
    t = log["t"]
    pp = env.params()
    band = np.broadcast_to(np.asarray(pp["psi_inf"], dtype=float), (n,))
    dl, du = float(pp["delta_l"]), float(pp["delta_u"])
    ss = t.size > 0 and t[-1] >= cfg.transient

    def per(fn: Callable[[int], float], needs_ss: bool = False) -> np.ndarray:
        if t.size == 0 or (needs_ss and not ss):
            return np.full((1, n), np.nan)
        return np.array([[fn(i) for i in range(1, n + 1)]], dtype=float)

    e = {i: log[f"e{i}"] for i in range(1, n + 1)}
    tau = {i: log[f"tau{i}"] for i in range(1, n + 1)}
    psi = {i: log[f"psi{i}"] for i in range(1, n + 1)}
    tr = cfg.transient
    mets = {
        "rmse": per(lambda i: M.rmse(e[i], t)),
        "rmse_ss": per(lambda i: M.rmse(e[i], t, tr), True),
        "max_abs_error": per(lambda i: M.max_abs(e[i], t)),
        "max_abs_error_ss": per(lambda i: M.max_abs(e[i], t, tr), True),
        "iae": per(lambda i: M.iae(e[i], t)),
        "settling_time": per(lambda i: M.settling_time(e[i], t, float(band[i - 1]))),
        "envelope_margin": per(lambda i: M.envelope_margin(e[i], psi[i], delta_l=dl, delta_u=du)),
        "chattering_ss": per(lambda i: M.chattering(tau[i], t, tr), True),
        "control_energy": per(lambda i: M.control_energy(tau[i], t)),
        "peak_torque": per(lambda i: M.peak_torque(tau[i], t)),
        # A Python controller states no widening: W = 0.
        "widened_envelope_margin": per(lambda i: M.widened_envelope_margin(
            e[i], psi[i], np.zeros_like(e[i]), delta_l=dl, delta_u=du)),
        "t_outside": per(lambda i: M.time_outside(e[i], t, psi[i], WIDEN_RETURNED * float(band[i - 1]),
                                                  delta_l=dl, delta_u=du)),
    }
    exit_values = np.full((1, 3), np.nan)
    if ep.status == "envelope_exit":
        exit_values[0] = [ep.details.get("e", np.nan), ep.details.get("psi", np.nan), ep.details.get("v", np.nan)]
    return BatchResult([ep.status], [ep.message], np.array([ep.t_end]),
                       np.array([ep.joint or 0], dtype=np.int64), exit_values,
                       np.array([t.size], dtype=np.int64), mets, np.zeros((1, 0)))


#: The fields of a controller's state that describe a widened envelope
#: (psi~ = psi + w psi_inf, docs/pp_itsmc_robust.md, "State"): a controller
#: whose state declares them all has its widening reported.
WIDENING_FIELDS = ("widen", "widen_peak", "t_saturated", "t_widened", "return_bound")


def _widening_names(controller: str, n: int) -> Optional[list[str]]:
    """``controller``'s flat-state names if its state declares the widening fields, else None."""
    names = [name for name, _unit in controller_state_names(controller, n)]
    return names if all(f"{f}_1" in names for f in WIDENING_FIELDS) else None


def _widening(res: list, ctrl: list[str], loops: list,
              n: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Per batch, the envelope widening of each run whose controller declares
    it (:data:`WIDENING_FIELDS`; NaN for the others), read by field name from
    its final state in userdata: the peak widening w, the time from the last
    saturated call to the last call with w > 1e-3 (0: never widened after
    it; inf: not back at the end), the stated return time after the last
    saturated call (0: never saturated), and the same return measured on the
    *true* error: from the last saturated call (from 0 if none) to the last
    control step at which the true error stood outside psi by 1e-3 psi_inf
    or more (the online ``t_outside``; 0: never after it; inf: still outside
    at the run's last step)."""
    out = []
    k = 0
    registered = set(controller_names())
    decl = {c: _widening_names(c, n) if c in registered else None for c in set(ctrl)}
    for r in res:
        m = r.nsim
        peak = np.full((m, n), np.nan)
        ret = np.full((m, n), np.nan)
        bound = np.full((m, n), np.nan)
        true_ret = np.full((m, n), np.nan)
        lay = layout(n, max(int(lp.delay_steps) for lp in loops[k:k + m]))
        off = int(lay["blocks"]["state"][0])
        for j in range(m):
            names = decl[ctrl[k + j]]
            if names is None:
                continue
            st = r.userdata[j, off:off + len(names)]
            field = lambda f: st[names.index(f"{f}_1"):names.index(f"{f}_1") + n]  # noqa: E731
            w, w_peak = field("widen"), field("widen_peak")
            t_sat, t_wide = field("t_saturated"), field("t_widened")
            peak[j] = w_peak
            back = np.where(t_wide > t_sat, t_wide - t_sat, 0.0)
            ret[j] = np.where(w > 1e-3, np.inf, np.where(t_sat < 0, 0.0, back))
            bound[j] = field("return_bound")
            t_out = np.asarray(r.metrics["t_outside"][j], dtype=float)
            since = np.where(t_sat >= 0, t_out - t_sat, t_out)
            true_ret[j] = np.where(t_out < 0, 0.0, np.where(t_out >= r.t_end[j], np.inf, np.maximum(since, 0.0)))
        out.append((peak, ret, bound, true_ret))
        k += m
    return out


def _metric(name: str, r: Any) -> Any:
    return r.metrics[name]


def _shard_bytes(res: dict[str, Any]) -> bytes:
    arrays = {k: v for k, v in res.items() if k not in ("metrics", "meta", "shard")}
    for k, v in res["metrics"].items():
        arrays[f"metric__{k}"] = v
    arrays["meta"] = np.array(json.dumps(res["meta"], sort_keys=True))
    buf = _io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def load_shard(path: Path) -> dict[str, Any]:
    """A shard file back as the dict :func:`run_shard` returned."""
    with np.load(path, allow_pickle=False) as z:
        out: dict[str, Any] = {"metrics": {}}
        for k in z.files:
            if k.startswith("metric__"):
                out["metrics"][k[len("metric__"):]] = z[k]
            elif k == "meta":
                out["meta"] = json.loads(str(z[k]))
            else:
                out[k] = z[k]
    out["shard"] = out["meta"]["shard"]
    return out


def _valid_shard(path: Path, cfg: SweepConfig, shard: int) -> bool:
    try:
        sh = load_shard(path)
    except Exception:
        return False
    rng = cfg.shard_range(shard)
    return (sh["meta"].get("config_sha256") == cfg.sha256 and sh["meta"].get("build") == build_id()
            and sh["meta"].get("samples") == [rng.start, rng.stop]
            and len(sh["sample"]) == len(rng) * len(cfg.runs))


# --------------------------------------------------------------------------
# Executors: one interface (submit -> Future) for every mode
# --------------------------------------------------------------------------


class _InlineExecutor:
    """Runs a task when it is submitted (this process, the batch on every core)."""

    limit = 1

    def submit(self, fn: Callable, *args: Any, **kwargs: Any) -> Future:
        f: Future = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except Exception as exc:  # KeyboardInterrupt and the like propagate at once
            f.set_exception(exc)
        return f

    def close(self) -> None:
        pass


class _DaskExecutor:
    """``distributed`` through its concurrent.futures executor."""

    def __init__(self, scheduler: Optional[str], workers: Optional[int], threads: Optional[int]) -> None:
        from ..extras import require

        distributed = require("distributed", "cluster", "--mode dask (shards on a Dask cluster)")
        Client, LocalCluster = distributed.Client, distributed.LocalCluster

        self.cluster = None
        if scheduler:
            self.client = Client(scheduler)
            self.nthread = None  # each worker's own thread count
        else:
            cpus = os.cpu_count() or 1
            nw = int(workers) if workers else min(cpus, 4)
            self.nthread = int(threads) if threads else max(1, cpus // nw)
            self.cluster = LocalCluster(n_workers=nw, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=40)
            self.client = Client(self.cluster)
        info = self.client.scheduler_info()
        self.nworkers = max(1, len(info.get("workers", {})))
        self.limit = 2 * sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()) or 2
        self.executor = self.client.get_executor(pure=False)
        self.address = self.client.scheduler.address

    def submit(self, fn: Callable, *args: Any, **kwargs: Any) -> Future:
        return self.executor.submit(fn, *args, **kwargs)

    def close(self) -> None:
        try:
            self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()


# --------------------------------------------------------------------------
# The sweep
# --------------------------------------------------------------------------


@dataclass
class SweepResult:
    out: Path
    config: SweepConfig
    summary: dict[str, np.ndarray]
    stats: dict[str, dict[str, Any]]
    shards_run: int
    shards_skipped: int
    timing: dict[str, float] = field(default_factory=dict)
    worst: list[dict[str, Any]] = field(default_factory=list)
    figures: list[tuple[str, str]] = field(default_factory=list)
    #: How the sweep's pre-registered ``[expect]`` came out (None: it states none).
    expect: Optional[dict[str, Any]] = None


def _manifest(cfg: SweepConfig) -> dict[str, Any]:
    return {
        "config_sha256": cfg.sha256,
        "source": display_path(cfg.source),
        "name": cfg.name,
        "seed": cfg.seed,
        "samples": cfg.samples,
        "shard_size": cfg.shard_size,
        "nshards": cfg.nshards,
        "controllers": list(cfg.labels),
        "steps": cfg.steps,
        "dt": cfg.dt,
        "build": build_id(),
        "prescribed": _version,
        "mujoco": mujoco.__version__,
    }


def _prepare(out: Path, cfg: SweepConfig, resume: bool, overwrite: bool) -> bool:
    """Check ``out`` for this run and write its manifest; return whether an
    ``--overwrite`` run has set the previous sweep aside, to be put back if
    it fails (:func:`restore`) and removed when it completes
    (:func:`drop_stash`).

    ``--overwrite`` moves the previous sweep's files (:func:`sweep_files`:
    results, shards, worst cases, manifest) into ``out/.previous/`` first,
    so a kill from here on leaves this sweep's manifest and shards
    (resumable) and the stash, never its results beside the previous
    sweep's. If a stash is already there (a killed ``--overwrite``), it is
    the last complete sweep and is kept: the killed run's files are
    discarded instead. A plain run refuses a folder with a stash.
    """
    out = Path(out)
    man = out / MANIFEST
    if out.is_dir():
        recover_stash(out)
    kept = (out / STASH_DIR).is_dir()
    stashed = False
    if resume and man.is_file():
        old = json.loads(man.read_text())
        for key in ("config_sha256", "samples", "shard_size", "build"):
            if old.get(key) != _manifest(cfg)[key]:
                why = ("the extension or MuJoCo changed: shards of two builds would be mixed" if key == "build"
                       else "the configuration, experiment or MJCF changed")
                raise SweepError(
                    f"{out}: cannot resume: the sweep there has {key} = {old.get(key)!r}, this one "
                    f"{_manifest(cfg)[key]!r} ({why}); use --overwrite or another --out{stash_note(out)}"
                )
        rio.prepare_output_dir(out, overwrite=True)
    else:
        shards = sorted((out / SHARD_DIR).glob("shard-*.npz")) if (out / SHARD_DIR).is_dir() else []
        if resume and shards:
            raise SweepError(f"{out}: cannot resume: shard files without a {MANIFEST}; use --overwrite"
                             + stash_note(out))
        try:
            rio.prepare_output_dir(out, overwrite=overwrite or resume)
        except rio.OutputExistsError as exc:
            raise rio.OutputExistsError(f"{exc} (or --resume to continue a sweep){stash_note(out)}") from None
        if shards and not overwrite:
            raise rio.OutputExistsError(f"{out} holds shard files; pass --resume, --overwrite or another --out"
                                        + stash_note(out))
        if kept and not (overwrite or resume):
            raise rio.OutputExistsError(f"{out} holds a sweep set aside; pass --resume, --overwrite or another "
                                        f"--out{stash_note(out)}")
        if overwrite:
            if kept:  # a killed --overwrite run's files: discardable, the stash is the last complete sweep
                unlink_files(out, sweep_files(out))
                stashed = True
            else:
                stashed = stash(out)
    try:
        (out / SHARD_DIR).mkdir(parents=True, exist_ok=True)
        for tmp in (out / SHARD_DIR).glob(".shard-*.tmp"):  # left by a kill during a write
            tmp.unlink()
        rio.atomic_write_json(man, _manifest(cfg))
    except BaseException as exc:
        if stashed:
            _put_back(out, exc)
        raise
    return stashed


def _put_back(out: Path, exc: BaseException) -> None:
    """A failed ``--overwrite`` run: :func:`restore`, and ``exc`` (and
    stderr) says so."""
    restore(out)
    note = f"the previous sweep's files in {out} were restored (this run's were removed)"
    exc.add_note(note)
    print(f"note: {note}", file=sys.stderr)


def _severity(status: str, held: int) -> int:
    return {"diverged": 3, "envelope_exit": 2}.get(status, 0 if held else 1)


def worst_cases(summary: dict[str, np.ndarray], label: str, k: int) -> list[int]:
    """Row indices of the ``k`` worst runs of a controller: diverged, then
    envelope exits, then the rest, each by envelope ratio (largest first);
    a ``design_refused`` row was never run and has no log."""
    idx = np.flatnonzero((summary["controller"] == label) & (summary["status"] != "design_refused"))
    key = []
    for i in idx:
        r = summary["envelope_ratio"][i]
        key.append((-_severity(summary["status"][i], summary["envelope_held"][i]),
                    -(r if math.isfinite(r) else math.inf), int(summary["sample"][i])))
    order = sorted(range(len(idx)), key=lambda j: key[j])
    return [int(idx[j]) for j in order[:k]]


def _write_worst(out: Path, cfg: SweepConfig, summary: dict[str, np.ndarray]) -> list[dict[str, Any]]:
    if cfg.worst_cases <= 0:
        return []
    wd = out / WORST_DIR
    wd.mkdir(exist_ok=True)
    setup = plants.Setup(cfg)
    keys = {CONTROLLER_LABELS.get(c, c): c for c in cfg.runs}
    python = {label for label, _ in cfg.python_controllers}
    done = []
    for label in cfg.labels:
        for row in worst_cases(summary, label, cfg.worst_cases):
            i = int(summary["sample"][row])
            s = draw_sample(cfg, i)
            with _SHARD_LOCK:
                plant = MujocoPlant(plants.build_model(cfg, s))
                loop = setup.loop(s, keys[label])
                pp = setup.envelope(s)
                if label in python:  # the Python-driven loop, the only one that can call it
                    ep = run_episode(plant, loop, cfg.steps, setup.q0, setup.qd0, setup.reference, pp.psi, label)
                else:
                    ep = run_episode_fast(plant, loop, cfg.steps, setup.q0, setup.qd0, setup.reference,
                                          pp.psi, label, pp, cfg.transient)
            stem = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in keys[label]) + f"-sample-{i:05d}"
            rio.atomic_write_csv(wd / f"{stem}.csv", ep.columns, ep.data)
            rio.atomic_write_text(wd / f"sample-{i:05d}.xml", plants.sample_mjcf(cfg, i))
            consistent = ep.status == summary["status"][row] and ep.data.shape[0] == int(summary["steps"][row])
            done.append({"controller": label, "sample": i, "status": ep.status, "steps": int(ep.data.shape[0]),
                         "envelope_ratio": float(summary["envelope_ratio"][row]), "log": f"{WORST_DIR}/{stem}.csv",
                         "mjcf": f"{WORST_DIR}/sample-{i:05d}.xml", "consistent": bool(consistent),
                         "message": ep.message})
    return done


def run_sweep(
    config: SweepConfig | str | Path,
    out: str | Path,
    *,
    mode: str = "batch",
    scheduler: Optional[str] = None,
    workers: Optional[int] = None,
    threads: Optional[int] = None,
    shard_size: Optional[int] = None,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = True,
    figures: bool = True,
    report: bool = True,
    stop_after: Optional[int] = None,
    on_shard: Optional[Callable[[int], None]] = None,
    controllers: Optional[dict[str, Any]] = None,
) -> SweepResult:
    """Run a sweep into ``out`` (see the module docstring).

    ``controllers`` (label -> object) adds controllers written in Python
    (``torque(t, q, qd, q_ref, qd_ref, qdd_ref)`` and ``reset()``): each
    sample runs a fresh copy of each on the Python-driven loop, in every
    mode (on Dask the objects are pickled to the workers, so their class
    must be importable there), and its row in ``summary.csv`` has the
    batch's columns (:func:`python_run`).

    ``threads``: threads of each shard's batch (default: every core in
    ``batch`` mode; ``cpu_count // workers`` per worker of a LocalCluster).
    ``overwrite``: the sweep already in ``out`` is moved aside into
    ``out/.previous/``, moved back if this run raises (its own files
    removed: the folder is the previous sweep again) and removed once this
    sweep is complete; after a kill, ``resume`` finishes the new sweep
    (:func:`_prepare`). ``stop_after`` (tests): raise :class:`SweepInterrupted` after writing that
    many shards, as if the process were killed there; the environment
    variable ``PRESCRIBED_SWEEP_KILL_AFTER=k`` makes the process SIGKILL
    itself after writing ``k`` shards (a real kill at a known point).
    """
    if mode not in MODES:
        raise SweepError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    if not isinstance(config, SweepConfig):
        config = load_sweep_config(config, **({"shard_size": shard_size} if shard_size else {}))
    elif shard_size:
        from dataclasses import replace

        config = replace(config, shard_size=int(shard_size))
    if controllers:
        from dataclasses import replace as _replace

        config = _replace(config, python_controllers=_python_controllers(config, controllers))
    cfg = config
    out = Path(out)
    t_start = time.perf_counter()
    plants.check_experiment(cfg)  # what `run` refuses (a reference into a joint limit or a contact)
    stashed = _prepare(out, cfg, resume, overwrite)
    try:
        result = _sweep(cfg, out, mode, scheduler, workers, threads, resume, progress, figures, report,
                        stop_after, on_shard, t_start)
    except BaseException as exc:
        if stashed:
            _put_back(out, exc)
        raise
    drop_stash(out)  # every file of the sweep is written
    return result


def _sweep(cfg: SweepConfig, out: Path, mode: str, scheduler: Optional[str], workers: Optional[int],
           threads: Optional[int], resume: bool, progress: bool, figures: bool, report: bool,
           stop_after: Optional[int], on_shard: Optional[Callable[[int], None]], t_start: float) -> SweepResult:
    """:func:`run_sweep` in a prepared folder: the shards, then the files assembled from them."""
    todo = [s for s in range(cfg.nshards) if not (resume and shard_path(out, s).is_file()
                                                    and _valid_shard(shard_path(out, s), cfg, s))]
    skipped = cfg.nshards - len(todo)
    done_samples = sum(len(cfg.shard_range(s)) for s in range(cfg.nshards) if s not in set(todo))
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=cfg.samples, initial=done_samples, unit="sample", desc=f"sweep {cfg.name}",
                   dynamic_ncols=True, smoothing=0.1)
    timing = {"build_seconds": 0.0, "step_seconds": 0.0, "write_seconds": 0.0, "sim_steps": 0.0}
    executor: Any
    shard_mode = "serial" if mode == "serial" else "batch"
    nthread: Optional[int]
    if mode == "dask":
        te = time.perf_counter()
        executor = _DaskExecutor(scheduler, workers, threads)
        timing["executor_seconds"] = time.perf_counter() - te
        nthread = executor.nthread
    else:
        executor = _InlineExecutor()
        nthread = 1 if mode == "serial" else (int(threads) if threads else 0)
    written = 0
    kill_env = os.environ.get("PRESCRIBED_SWEEP_KILL_AFTER")
    kill_after = int(kill_env) if kill_env else None
    try:
        pending = deque(todo)
        inflight: dict[Future, int] = {}
        while pending or inflight:
            while pending and len(inflight) < executor.limit:
                s = pending.popleft()
                inflight[executor.submit(run_shard, cfg, s, shard_mode, nthread)] = s
            finished, _ = wait(list(inflight), return_when=FIRST_COMPLETED)
            for f in sorted(finished, key=lambda f: inflight[f]):
                s = inflight.pop(f)
                res = f.result()
                if res["meta"]["build"] != build_id():
                    raise SweepError(
                        f"shard {s} ran on {res['meta']['host']} (pid {res['meta']['pid']}) with another build "
                        f"({res['meta']['build']}) than this client ({build_id()}): install the same "
                        "prescribed and MuJoCo on every worker"
                    )
                tw = time.perf_counter()
                rio.atomic_write_bytes(shard_path(out, s), _shard_bytes(res))
                timing["write_seconds"] += time.perf_counter() - tw
                timing["build_seconds"] += res["meta"]["build_seconds"]
                timing["step_seconds"] += res["meta"]["step_seconds"]
                timing["sim_steps"] += res["meta"]["sim_steps"]
                written += 1
                if bar is not None:
                    bar.update(len(cfg.shard_range(s)))
                if on_shard is not None:
                    on_shard(s)
                if kill_after is not None and written >= kill_after:
                    os.kill(os.getpid(), signal.SIGKILL)  # test hook: a real kill at a known point
                if stop_after is not None and written >= stop_after:
                    for g in inflight:
                        g.cancel()
                    raise SweepInterrupted(f"stopped after {written} shard(s) (stop_after)")
    finally:
        if bar is not None:
            bar.close()
        executor.close()
    timing["shards_seconds"] = time.perf_counter() - t_start

    # Assemble from the files, in sample order: the same bytes in every mode.
    tw = time.perf_counter()
    shards = [load_shard(shard_path(out, s)) for s in range(cfg.nshards)]
    rows = summary_rows(cfg, shards)
    write_summary(out / "summary.csv", cfg, rows)
    rio.atomic_write_text(out / "config.toml", cfg.text if cfg.text.endswith("\n") else cfg.text + "\n")
    rio.atomic_write_text(out / "experiment.toml",
                          f"# The experiment of this sweep, resolved ({display_path(cfg.experiment_source)} with the sweep's overrides)\n"
                          + cfg.experiment_toml)
    timing["summary_seconds"] = time.perf_counter() - tw
    summary = read_summary(out / "summary.csv")
    from .summary import controller_stats

    stats = {label: controller_stats(summary, label) for label in cfg.labels}
    tw = time.perf_counter()
    worst = _write_worst(out, cfg, summary)
    timing["worst_seconds"] = time.perf_counter() - tw
    figs: list[tuple[str, str]] = []
    if figures:
        from . import figures as sfig

        tw = time.perf_counter()
        figs = sfig.write_figures(out, cfg, summary)
        timing["figures_seconds"] = time.perf_counter() - tw
    timing["total_seconds"] = time.perf_counter() - t_start
    from .expect import judge

    result = SweepResult(out, cfg, summary, stats, len(todo), skipped, timing, worst, figs, judge(cfg, summary))
    # results.json: the same bytes for the same sweep on any machine, in any
    # mode; how this run went (mode, resumed shards, timings, machine) goes
    # to run.json, which the repository does not commit.
    rio.atomic_write_json(out / "results.json", {
        "config_sha256": cfg.sha256,
        "stats": _finite(stats),
        "worst_cases": _finite(worst),
        "shards": {"total": cfg.nshards},
        **({"expect": _finite(result.expect)} if result.expect is not None else {}),
        "versions": rio.software_versions(),
    })
    rio.atomic_write_json(out / RUN_INFO, {
        "shards": {"total": cfg.nshards, "run_this_time": len(todo), "skipped_resumed": skipped},
        "mode": mode,
        "timing": _finite(timing),
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count(), "python": sys.version.split()[0]},
    })
    if report:
        from . import report as srep

        srep.write_readme(out / "README.md", result)
    return result


def _python_controllers(cfg: SweepConfig, controllers: dict[str, Any]) -> tuple[tuple[str, Any], ...]:
    """``controllers`` checked: labels that are new and not empty, objects
    with a ``torque`` method (a registered controller belongs in the sweep
    file's list)."""
    taken = set(cfg.labels)
    out = []
    for label, obj in controllers.items():
        if not isinstance(label, str) or not label.strip():
            raise SweepError(f"a Python controller's label must be a non-empty string, got {label!r}")
        if label in taken or label in CONTROLLER_LABELS:
            raise SweepError(f"controller label {label!r} is taken (the sweep's: {', '.join(cfg.labels)}; "
                             "registered names and labels are reserved)")
        if not callable(getattr(obj, "torque", None)):
            raise SweepError(f"controller {label!r}: {type(obj).__name__} has no torque(t, q, qd, q_ref, qd_ref, "
                             "qdd_ref) method; a registered controller is named in the sweep file's controllers")
        taken.add(label)
        out.append((label, obj))
    return tuple(out)


def _finite(obj: Any) -> Any:
    """JSON-safe copy: non-finite floats become strings ("nan", "inf")."""
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        f = float(obj)
        return f if math.isfinite(f) else str(f)
    if isinstance(obj, np.integer):
        return int(obj)
    return obj
