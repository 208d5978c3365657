"""``python -m prescribed bench``: what a controlled step costs, against
MuJoCo's own cost, all measured in one run (the machine is shared and
noisy: ratios within one run are what to quote).

Rows (µs per simulation step, and the ratio to the bare native loop):

- ``bare native``: a C loop of ``mj_step`` (``mujoco.batch``, one simulation, one thread);
- ``bare python``: a Python ``for`` loop of ``mujoco.mj_step``;
- ``python-driven closed loop``: the same loop with ``ClosedLoop.step`` (Rust
  PP-ITSMC, reference and plant effects) writing into ``d.ctrl`` and
  ``d.qfrc_applied`` before each ``mj_step``;
- ``python-driven, bound MjData``: the same loop with ``ClosedLoop.step_bound``
  on an MjData bound once (``loop.bind(d)``): no arguments to convert, the
  same numbers;
- ``native closed loop``: the C loop with the Rust controller inside MuJoCo's
  step (``mjcb_control``), one simulation, its state and online metrics in
  userdata (no per-step signal logging, as in a sweep);
- ``native closed loop, paired chunks``: the same two C loops (bare and
  controlled) stepped in alternating chunks of ``PAIRED_CHUNK`` steps, each
  chunk of one timed right after (or before) a chunk of the other; its ratio
  is the median over the chunk pairs of (controlled / bare), with the
  quartiles in ``paired`` of the JSON. A slow spell of the shared machine
  that outlasts a pair (a few ms) slows both of its halves alike, so this
  ratio scatters less between runs than the ratio of the two best rounds;
- ``numpy controller loop``: the Python loop with the same PP-ITSMC law written
  in numpy (its RNEA too);
- ``sweep, no control`` / ``sweep, controlled``: ``nsim`` perturbed plants
  (masses x U(0.8, 1.2)) on every core with ``mujoco.batch``, without and
  with the in-step controller (one controller state per simulation).

Every in-step row checks, after each timed run, that each simulation was
controlled at every step (status ``ok`` and one control call per step,
:func:`check_controlled_throughout`): a loop that left its envelope stops
controlling, and its time would flatter the controller.

The rows compared with each other run in interleaved rounds (each round runs
each row once; a row's figure is its best round), so a slow spell of the
shared machine does not favour one row. The reference and the disturbance's
sines are tabulated on the time grid, as every run of the project does.
"""

from __future__ import annotations

import json
import os
import platform
import time
from pathlib import Path
from typing import Callable, Optional

import mujoco
import mujoco.batch as mjbatch
import numpy as np

from . import io
from ._core import Arm, ClosedLoop, ExperimentConfig
from .instep import STATUS_NAMES, InStep, layout, native_available, userdata_size
from .mjcf import PlantParams
from .plant import MujocoPlant, build_plant_model

__all__ = ["run_bench", "numpy_pp_itsmc_step", "check_controlled_throughout"]


class _NumpyPpItsmc:
    """The PP-ITSMC law (MATH.md) in numpy, for the cost comparison only."""

    def __init__(self, arm: Arm, p: dict) -> None:
        import tomllib

        chain = tomllib.loads(arm.to_toml())
        self.links = []
        for l in chain["links"]:
            xx, yy, zz, xy, xz, yz = l["inertia"]
            ax = np.array(l["axis"], float)
            self.links.append(
                (np.array(l["origin"], float), ax / np.linalg.norm(ax), l["mass"], np.array(l["com"], float),
                 np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]))
            )
        self.g = np.array(chain.get("gravity", [0, 0, -9.81]), float)
        self.p = {k: np.asarray(v, float) for k, v in p.items()}
        n = len(self.links)
        self.i_s = np.zeros(n)
        self.i_r = np.zeros(n)
        self.phi = self.p["phi0"].copy()
        self.f_s = np.zeros(n)
        self.f_r = np.zeros(n)
        self.phi_rate = np.zeros(n)
        self.t_prev = None

    @staticmethod
    def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])

    @staticmethod
    def _rot(a: np.ndarray, th: float) -> np.ndarray:
        k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        return np.eye(3) + np.sin(th) * k + (1 - np.cos(th)) * (k @ k)

    def _rnea(self, q, qd, qdd) -> np.ndarray:
        n = len(self.links)
        w = np.zeros(3)
        al = np.zeros(3)
        a = -self.g
        rs, fs, ns = [], [], []
        for i, (o, ax, m, c, inertia) in enumerate(self.links):
            r = self._rot(ax, q[i])
            rt = r.T
            wp = rt @ w
            a = rt @ (a + self._cross(al, o) + self._cross(w, self._cross(w, o)))
            al = rt @ al + ax * qdd[i] + self._cross(wp, ax * qd[i])
            w = wp + ax * qd[i]
            ac = a + self._cross(al, c) + self._cross(w, self._cross(w, c))
            rs.append(r)
            fs.append(m * ac)
            ns.append(inertia @ al + self._cross(w, inertia @ w))
        tau = np.zeros(n)
        f = np.zeros(3)
        nn = np.zeros(3)
        for i in reversed(range(n)):
            o, ax, m, c, _ = self.links[i]
            if i + 1 < n:
                rc = rs[i + 1]
                fc = rc @ f
                nc = rc @ nn + self._cross(self.links[i + 1][0], fc)
            else:
                fc = np.zeros(3)
                nc = np.zeros(3)
            f = fs[i] + fc
            nn = ns[i] + self._cross(c, fs[i]) + nc
            tau[i] = ax @ nn
        return tau

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        p = self.p
        dt = 0.0 if self.t_prev is None else t - self.t_prev
        self.i_s += self.f_s * dt
        self.i_r += self.f_r * dt
        self.phi += self.phi_rate * dt
        a0 = (p["psi0"] - p["psi_inf"]) * np.exp(-p["mu"] * t)
        psi, dpsi, ddpsi = a0 + p["psi_inf"], -p["mu"] * a0, p["mu"] ** 2 * a0
        e, de = q - q_ref, qd - qd_ref
        dl, du = p["delta_l"], p["delta_u"]
        v = e / psi
        pi1 = 0.5 * np.log((v + dl) / (du - v))
        r = 0.5 * (1 / (v + dl) - 1 / (v - du))
        dr = 0.5 * (1 / (v - du) ** 2 - 1 / (v + dl) ** 2)
        xi = r / psi
        th1 = de - e * dpsi / psi
        th2 = -de * dpsi / psi - e * ddpsi / psi + e * dpsi**2 / psi**2
        dxi = (-dpsi / psi**2) * r + (th1 / psi**2) * dr
        dpi1 = xi * th1
        sig = np.abs(dpi1) ** p["w"] * np.sign(dpi1)
        s = p["kp"] * pi1 + self.i_s + dpi1
        a1, a2, a3, a4 = p["alpha10"] * np.sqrt(self.phi), p["alpha20"] * self.phi, p["alpha30"] * self.phi, p["alpha40"] * self.phi**2
        uar = a1 * np.sqrt(np.abs(s)) * np.sign(s) + a2 * s + self.i_r
        acc = (dxi * th1 + p["kp"] * dpi1 + p["ki1"] * pi1 + p["ki2"] * sig + uar) / xi + th2 - qdd_ref
        tau = self._rnea(q, qd, -acc)
        self.f_s = p["ki1"] * pi1 + p["ki2"] * sig
        self.f_r = a3 * np.sign(s) + a4 * s
        self.phi_rate = np.where(np.abs(s) >= p["delta_s"], p["eta"], 0.0)
        self.t_prev = t
        return tau


def numpy_pp_itsmc_step(arm: Arm, params: dict) -> _NumpyPpItsmc:
    """A numpy PP-ITSMC (same law, same discrete-time convention as the Rust one)."""
    return _NumpyPpItsmc(arm, params)


def _timed(fn: Callable[[], Optional[float]]) -> float:
    """Wall time of ``fn()``, seconds; ``fn`` may return its own (timing only
    its stepping, not a set-up such as installing the callback)."""
    t0 = time.perf_counter()
    own = fn()
    return own if own is not None else time.perf_counter() - t0


def _interleaved(rows: dict[str, Callable[[], Optional[float]]], repeats: int) -> dict[str, float]:
    """Best wall time of each row over ``repeats`` rounds, every round running
    every row once: a slow spell of the shared machine hits all rows alike,
    so ratios within the run stay fair."""
    best = {name: float("inf") for name in rows}
    for _ in range(repeats):
        for name, fn in rows.items():
            best[name] = min(best[name], _timed(fn))
    return best


#: Steps per chunk of the paired in-step row (1 s of simulated time, a few
#: ms of wall time per chunk).
PAIRED_CHUNK = 1000


def _paired(bare: Callable[[], float], controlled: Callable[[], float], pairs: int) -> list[tuple[float, float]]:
    """``pairs`` (controlled, bare) wall times, each pair timed back to back,
    the order alternating from pair to pair."""
    out = []
    for k in range(pairs):
        if k % 2 == 0:
            c = controlled()
            b = bare()
        else:
            b = bare()
            c = controlled()
        out.append((c, b))
    return out


def check_controlled_throughout(userdata: np.ndarray, header: dict, nstep: int) -> None:
    """Raise unless every simulation (a row of in-step ``userdata``, slots
    ``header`` as :func:`prescribed.instep.layout` gives them) was controlled
    at each of its ``nstep`` steps: a loop that left its envelope or failed
    stops controlling, and its time would not be a controlled step's."""
    status, calls = userdata[:, header["status"]], userdata[:, header["calls"]]
    bad = np.flatnonzero((status != 0) | (calls != nstep))
    if bad.size:
        k = int(bad[0])
        raise RuntimeError(
            f"bench: in-step simulation {k} ended {STATUS_NAMES.get(int(status[k]), str(status[k]))!r} "
            f"after {int(calls[k])} of {nstep} controlled steps ({bad.size} of {len(status)} such); "
            "its time is not a controlled loop's")


#: Where ``python -m prescribed bench`` writes by default: a folder in the
#: working directory, not ``results/`` (whose bench files `make bench` writes).
DEFAULT_BENCH_DIR = "prescribed-bench"


def run_bench(steps: int = 20000, nsim: int = 1024, sweep_seconds: float = 2.0, repeats: int = 3,
              out: Optional[str | Path] = None, seed: int = 0) -> dict:
    """Measure every row; return the table (and write it as JSON to ``out`` if given)."""
    cfg = ExperimentConfig.default()
    arm = Arm.default()
    n = arm.dof
    grid_steps = max(steps, int(round(sweep_seconds / 0.001)))
    reference = cfg.trajectory(arm).tabulated(0.001, grid_steps)
    effects = cfg.plant_effects(n).tabulated(0.001, grid_steps)
    pp_ctrl = cfg.pp_itsmc(arm)
    nud = userdata_size(n)
    model = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=nud)
    q_ref0, _, _ = reference.reference(0.0)
    q0 = q_ref0 + np.array([0.2, -0.1, 0.15])
    qd0 = np.zeros(n)

    def reset(d):
        mujoco.mj_resetData(model, d)
        d.qpos[:] = q0
        d.qvel[:] = qd0

    b1 = mjbatch.Batch(model, 1, nthread=1)

    def bare_native():
        b1.reset(stage=0)
        b1.bind("qpos")[:] = q0
        b1.step(nstep=steps)

    d = mujoco.MjData(model)

    def bare_python():
        reset(d)
        step = mujoco.mj_step
        for _ in range(steps):
            step(model, d)

    loop = ClosedLoop(pp_ctrl, reference, effects)

    def python_driven():
        reset(d)
        loop.reset()
        qpos, qvel, ctrl, qfrc = d.qpos, d.qvel, d.ctrl, d.qfrc_applied
        st = loop.step
        mj = mujoco.mj_step
        for _ in range(steps):
            st(d.time, qpos, qvel, ctrl, qfrc)
            mj(model, d)

    # On a MuJoCo release whose struct layout is not compiled in (one
    # InStepFallbackWarning), the rows that need it (bind, the callback) are
    # left out of the table: nothing else to time.
    native = native_available()
    bound_loop = ClosedLoop(pp_ctrl, reference, effects)
    if native:
        bound_loop.bind(d)

    def python_driven_bound():
        reset(d)
        bound_loop.reset()
        st = bound_loop.step_bound
        mj = mujoco.mj_step
        for _ in range(steps):
            st()
            mj(model, d)

    header = layout(n)["header"]

    def ran_whole(batch: mjbatch.Batch, nstep: int) -> None:
        check_controlled_throughout(np.asarray(batch.bind("userdata")), header, nstep)

    def in_step(batch: mjbatch.Batch, nstep: int, slots: list[int]) -> float:
        """Steps ``batch`` with the controller inside MuJoCo's step (no signal
        logging, as in a sweep; state and online metrics in userdata); the
        installation is not timed, the stepping is."""
        with InStep([loop], pp_ctrl, 2.0, signals=False) as ins:
            ud0 = ins.initial_userdata(slots)
            batch.reset(stage=0)
            batch.bind("qpos")[:] = q0
            batch.bind("userdata")[:, : ud0.shape[1]] = ud0
            t0 = time.perf_counter()
            batch.step(nstep=nstep)
            elapsed = time.perf_counter() - t0
            ins.check()
        ran_whole(batch, nstep)
        return elapsed

    def paired_in_step(rounds: int) -> dict:
        """Bare and controlled ``mujoco.batch`` stepping in alternating
        chunks (``PAIRED_CHUNK`` steps; the controller installed around each
        controlled chunk only, its state carried in userdata from chunk to
        chunk), ``rounds`` episodes of ``steps`` steps each."""
        chunk = min(PAIRED_CHUNK, steps)
        bb = mjbatch.Batch(model, 1, nthread=1)
        bc = mjbatch.Batch(model, 1, nthread=1)

        def bare_chunk() -> float:
            t0 = time.perf_counter()
            bb.step(nstep=chunk)
            return time.perf_counter() - t0

        def controlled_chunk() -> float:
            with InStep([loop], pp_ctrl, 2.0, signals=False) as ins:
                t0 = time.perf_counter()
                bc.step(nstep=chunk)
                elapsed = time.perf_counter() - t0
                ins.check()
            return elapsed

        times: list[tuple[float, float]] = []
        for _ in range(rounds):
            with InStep([loop], pp_ctrl, 2.0, signals=False) as ins:
                ud0 = ins.initial_userdata([0])
            for b in (bb, bc):
                b.reset(stage=0)
                b.bind("qpos")[:] = q0
            bc.bind("userdata")[:, : ud0.shape[1]] = ud0
            pairs = max(1, steps // chunk)
            times += _paired(bare_chunk, controlled_chunk, pairs)
            ran_whole(bc, pairs * chunk)
        ratios = np.array([c / b for c, b in times])
        q1, med, q3 = np.quantile(ratios, [0.25, 0.5, 0.75])
        return {
            "chunk_steps": chunk,
            "pairs": len(times),
            "ratio_median": float(med),
            "ratio_quartiles": [float(q1), float(q3)],
            "controlled_us_per_step_median": float(np.median([c for c, _ in times]) / chunk * 1e6),
            "bare_us_per_step_median": float(np.median([b for _, b in times]) / chunk * 1e6),
        }

    import tomllib

    params = tomllib.loads(cfg.to_toml())["pp_itsmc"]
    nsteps_np = max(steps // 10, 200)

    def numpy_loop():
        reset(d)
        npc = numpy_pp_itsmc_step(arm, params)
        for _ in range(nsteps_np):
            t = d.time
            qr, qdr, qddr = reference.reference(t)
            d.ctrl[:] = npc.torque(t, d.qpos.copy(), d.qvel.copy(), qr, qdr, qddr)
            effects.applied_into(t, d.qpos, d.qvel, d.qfrc_applied)
            mujoco.mj_step(model, d)

    single_rows: dict[str, Callable[[], Optional[float]]] = {
        "bare native": bare_native,
        "bare python": bare_python,
        "python-driven closed loop": python_driven,
    }
    if native:
        single_rows["python-driven, bound MjData"] = python_driven_bound
        single_rows["native closed loop"] = lambda: in_step(b1, steps, [0])
    single = _interleaved(single_rows, repeats)
    rows: dict[str, float] = {k: v / steps for k, v in single.items()}
    paired = paired_in_step(repeats) if native else None
    rows["numpy controller loop"] = _interleaved({"numpy": numpy_loop}, repeats)["numpy"] / nsteps_np

    # The control law alone: one PP-ITSMC step (nominal model included) in
    # numpy and in Rust called from Python, at the same advancing states.
    ncalls = 2000
    ts = np.arange(ncalls, dtype=np.float64) * np.float64(1e-3)
    qr, qdr, qddr = reference.sample(ts)
    qs = qr + 1e-3 * np.sin(ts[:, None] * 7.0 + np.arange(n)[None, :])  # inside psi_inf = 5e-3
    args = [(float(ts[k]), qs[k].copy(), qdr[k].copy(), qr[k].copy(), qdr[k].copy(), qddr[k].copy()) for k in range(ncalls)]

    def law_numpy():
        c = numpy_pp_itsmc_step(arm, params)
        for a in args:
            c.torque(*a)

    def law_rust():
        c = cfg.pp_itsmc(arm)
        out = np.zeros(n)
        for a in args:
            c.torque_into(*a, out)

    law_rows = {k: v / ncalls for k, v in _interleaved({
        "PP-ITSMC step, numpy (per call)": law_numpy,
        "PP-ITSMC step, Rust from Python (per call)": law_rust,
    }, repeats).items()}

    # sweep of perturbed plants
    rng = np.random.default_rng(seed)
    sweep_steps = int(round(sweep_seconds / 0.001))
    t0 = time.perf_counter()
    models = [
        build_plant_model(PlantParams(mass_scale=float(s)), timestep=0.001, nuserdata=nud)
        for s in rng.uniform(0.8, 1.2, nsim)
    ]
    build_s = time.perf_counter() - t0
    bs = mjbatch.Batch(models[0], nsim, nthread=0)
    bs.set_models(models)

    def sweep_bare():
        bs.reset(stage=0)
        bs.bind("qpos")[:] = q0
        bs.step(nstep=sweep_steps)

    sweep_rows: dict[str, Callable[[], Optional[float]]] = {"sweep, no control (per sim-step)": sweep_bare}
    if native:
        sweep_rows["sweep, controlled (per sim-step)"] = lambda: in_step(bs, sweep_steps, [0] * nsim)
    sweep = _interleaved(sweep_rows, repeats)
    rows.update({k: v / (sweep_steps * nsim) for k, v in sweep.items()})

    base = rows["bare native"]
    sweep_base = rows["sweep, no control (per sim-step)"]
    table = []
    for name, sec in rows.items():
        ref = sweep_base if name.startswith("sweep") else base
        table.append({"path": name, "us_per_step": sec * 1e6, "ratio": sec / ref,
                      "ratio_to": "sweep, no control" if name.startswith("sweep") else "bare native"})
        if name == "native closed loop" and paired is not None:
            table.append({"path": "native closed loop, paired chunks",
                          "us_per_step": paired["controlled_us_per_step_median"],
                          "ratio": paired["ratio_median"],
                          "ratio_to": "bare native, paired chunks"})
    result = {
        "command": "python -m prescribed bench",
        "steps": steps,
        "nsim": nsim,
        "sweep_seconds": sweep_seconds,
        "repeats": repeats,
        "timing": "best of repeats, wall clock; the rows compared with each other run in interleaved rounds; "
                  "the paired row: median over chunk pairs of controlled / bare, each pair timed back to back",
        "paired": paired,
        "plant_build_seconds_for_sweep": build_s,
        "rows": table,
        "control_law": [
            {"path": k, "us_per_call": v * 1e6,
             "ratio_numpy_to_rust": law_rows["PP-ITSMC step, numpy (per call)"] / v}
            for k, v in law_rows.items()
        ],
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count(), "processor": platform.processor()},
        "versions": {"mujoco": mujoco.__version__, "numpy": np.__version__},
        "in_step": "native" if native else "unavailable on this MuJoCo release (rows left out)",
    }
    if out is not None:
        io.atomic_write_json(out, result)
    return result


def format_table(result: dict) -> str:
    lines = [f"{'path':36s} {'µs/step':>10s} {'ratio':>8s}  (to)"]
    for r in result["rows"]:
        lines.append(f"{r['path']:36s} {r['us_per_step']:10.3f} {r['ratio']:8.3f}  ({r['ratio_to']})")
    for r in result.get("control_law", []):
        lines.append(f"{r['path']:44s} {r['us_per_call']:10.3f} µs  numpy/this = {r['ratio_numpy_to_rust']:.1f}")
    return "\n".join(lines)
