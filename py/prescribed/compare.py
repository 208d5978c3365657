"""The fair comparison: every registered controller on the same arm,
reference and plant, each tuned by one rule.

``python -m prescribed compare CONFIG.toml --out DIR [--sweep SWEEP.toml]``

1. **Tuning** (:func:`tune`, the rule of ``docs/comparison.md``): each
   controller's reference gains are scaled by a bandwidth multiplier kappa
   (a gain of units 1/s^k times kappa^k: the linear closed loop's poles move
   by kappa) and a robustness multiplier rho (a switching gain times rho; a
   super-twisting [s]^(1/2) gain times sqrt(rho), its integral gain times
   rho: the standard scaling with the disturbance-derivative bound), over the
   grid :data:`BANDWIDTH` x :data:`ROBUSTNESS`. Every candidate runs
   :data:`TUNE_SECONDS` of the experiment's path on the *nominal* plant (the
   MJCF at mass scale 1, no injected friction or disturbance: only what a
   designer has); the chosen candidate has the smallest steady-state RMS
   error of its worst joint among those within the budget: peak |tau| and
   TV(tau)/s after the transient of every joint at most
   :data:`BUDGET_MARGIN` times PP-ITSMC's with Table I on the same run.
2. **Evaluation** on CONFIG's plant (the paper's case): every registered
   controller with its tuned gains, and ITSMC and PP-ITSMC also with Table I.
3. **Sweep** (``--sweep``): the same rows on the sweep's sampled plants
   (the sweep's seeded samples, plant builder and loop options, on the batch
   runner).

Writes into a hidden staging folder swapped in whole at the end
(:func:`prescribed.io.staged_output_dir`: a run that fails part-way leaves
the previous results as they were): ``tuning.csv`` (every candidate), ``compare.csv``
(the table), ``logs/CONTROLLER-GAINS.csv`` (each evaluated row's per-step
log, the columns of ``run``'s CSVs), ``config.toml`` (the experiment and
every row's parameters),
``fig_errors.png``, ``fig_torques.png``, and with a sweep
``sweep_runs.csv``, ``sweep_table.csv``, ``fig_sweep_box.png``; then
``README.md``.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from . import io, metrics
from ._core import Arm, ClosedLoop, Controller, ExperimentConfig, PlantEffects, PpItsmc, controller_names
from .batch import run_batch, run_episode_fast
from .episode import EpisodeResult, run_episode
from .experiment import Experiment
from .instep import userdata_size
from .mjcf import DEFAULT_MJCF, PlantParams
from .paper import BUDGET_FROM, PAPER_PAIR
from .plant import MujocoPlant
from .report import RunOutcome
from .tuning_rule import BANDWIDTH, ROBUSTNESS, candidates, scaled_params, scaling

__all__ = [
    "BANDWIDTH", "ROBUSTNESS", "TUNE_SECONDS", "BUDGET_MARGIN", "scaling",
    "Row", "Candidate", "scaled_params", "candidates", "tune", "compare", "wilson",
]

#: Length of a tuning episode, s.
TUNE_SECONDS = 6.0
#: A candidate is within budget when its peak |tau| and its TV(tau)/s after
#: the transient are at most this many times PP-ITSMC's (Table I), per joint.
BUDGET_MARGIN = 1.1
# BUDGET_FROM (the controller whose Table I run sets the budget) and
# PAPER_PAIR (the rows also reported with their Table I gains) are the
# paper's, so defined in :mod:`prescribed.paper`, above this generic rule.
# The grid and the scaling (BANDWIDTH, ROBUSTNESS, scaling, scaled_params,
# candidates) are :mod:`prescribed.tuning_rule`'s, shared with
# :mod:`prescribed.sweep.tuning`.


@dataclass
class Setup:
    """What every run shares: arm, reference, initial state, horizon, the
    envelope psi(t) (PP-ITSMC's, for the margin metrics), the plant's model."""

    cfg: ExperimentConfig
    cfg_dict: dict[str, Any]
    arm: Arm
    reference: Any
    q0: np.ndarray
    qd0: np.ndarray
    dt: float
    duration: float
    transient: float
    steps: int
    envelope: PpItsmc
    mjcf: Path
    mass_scale: float
    #: The experiment everything above comes from.
    exp: Experiment

    @staticmethod
    def load(config: str | Path | Experiment) -> "Setup":
        """The experiment ``config`` (a shipped name, a file, or an
        :class:`Experiment`) through :meth:`Experiment.load`."""
        exp = config if isinstance(config, Experiment) else Experiment.load(config)
        reference = exp.reference()
        q0, qd0 = exp.initial_state(reference)
        return Setup(exp.cfg, exp.cfg_dict, exp.arm, reference, q0, qd0, exp.dt, exp.duration, exp.transient,
                     exp.steps, exp.envelope(), exp.mjcf_path, exp.mass_scale, exp)

    def model(self, mass_scale: float) -> Any:
        return self.exp.plant(PlantParams(mass_scale=mass_scale))

    def base_params(self, name: str) -> dict[str, Any]:
        """The reference gains: CONFIG's ``[name]`` table over the defaults."""
        return dict(self.cfg.controller(name, self.arm).params())


@dataclass
class Candidate:
    """One tuning run."""

    controller: str
    kappa: float
    rho: float
    params: dict[str, Any]
    status: str
    rmse_ss: np.ndarray
    peak_torque: np.ndarray
    chattering_ss: np.ndarray
    within_budget: bool = False

    @property
    def objective(self) -> float:
        """Steady-state RMS error of the worst joint (inf if the run ended early)."""
        return float(np.max(self.rmse_ss)) if self.status == "ok" else math.inf


@dataclass
class Row:
    """One row of the comparison: a controller with a set of gains."""

    controller: str
    gains: str  # "Table I", "tuned", "default"
    params: dict[str, Any]
    kappa: float = 1.0
    rho: float = 1.0
    budget: str = ""  # "met", "NOT met (least over budget)", "not tuned"
    #: A controller written in Python (``torque``/``reset``): its object,
    #: run as it is (no tuning rule) on the Python-driven loop; ``controller``
    #: is then its label.
    obj: Any = field(default=None, compare=False, repr=False)

    def build(self, arm: Arm) -> Any:
        """The row's controller: a fresh copy of its Python object, or the registered one with its gains."""
        return copy.deepcopy(self.obj) if self.obj is not None else Controller(self.controller, arm, **self.params)

    @property
    def label(self) -> str:
        return f"{self.controller} [{self.gains}]"


#: The folder of the evaluated rows' per-step logs.
LOGS = "logs"


def log_stem(row: "Row") -> str:
    """The file stem of a row's log: ``pp_itsmc-table_i``, ``ctc-tuned``."""
    gains = "".join(c if c.isalnum() else "_" for c in row.gains.lower()).strip("_")
    return f"{row.controller}-{gains}"


def _loops(setup: Setup, ctrls: Sequence[Controller], effects: PlantEffects) -> list[ClosedLoop]:
    """Each controller in the ideal loop: the rule tunes on the nominal plant
    and the paper's loop, where its budget (PP-ITSMC's Table I run) is
    defined; the evaluation runs in the experiment's true loop."""
    return [ClosedLoop(c, setup.reference, effects) for c in ctrls]


def tune(setup: Setup, names: Sequence[str]) -> tuple[list[Candidate], dict[str, np.ndarray]]:
    """Every candidate of every controller on the nominal plant, in one batch;
    returns them (``within_budget`` set) and the budget."""
    n = setup.arm.dof
    horizon = tune_seconds(setup)
    steps = int(round(horizon / setup.dt))
    if setup.transient >= horizon:
        raise ValueError(f"the transient ({setup.transient:g} s) must be shorter than a tuning run ({horizon:g} s: "
                         f"{TUNE_SECONDS:g} s, or the experiment's duration if shorter)")
    grid: list[tuple[str, float, float, dict[str, Any]]] = []
    # The budget is PP-ITSMC's with its reference gains: always tuned along.
    names = list(names) if BUDGET_FROM in names else [BUDGET_FROM, *names]
    for name in names:
        base = setup.base_params(name)
        grid += [(name, k, r, scaled_params(name, base, k, r)) for k, r in candidates(name)]
    ctrls = [Controller(name, setup.arm, **p) for name, _, _, p in grid]
    none = PlantEffects(n, friction=False, disturbance=False)
    res = run_batch(setup.model(1.0).model, _loops(setup, ctrls, none), list(range(len(grid))),
                    setup.q0, setup.qd0, steps, setup.envelope, setup.transient)
    cands = [
        Candidate(name, k, r, p, res.status[i], res.metrics["rmse_ss"][i], res.metrics["peak_torque"][i],
                  res.metrics["chattering_ss"][i])
        for i, (name, k, r, p) in enumerate(grid)
    ]
    ref = next((c for c in cands if c.controller == BUDGET_FROM and c.kappa == 1.0 and c.rho == 1.0), None)
    if ref is None or ref.status != "ok":
        raise ValueError(f"the budget comes from {BUDGET_FROM} with its reference gains, which did not run to the end")
    budget = {"peak_torque": ref.peak_torque * BUDGET_MARGIN, "chattering_ss": ref.chattering_ss * BUDGET_MARGIN}
    for c in cands:
        c.within_budget = bool(c.status == "ok" and np.all(c.peak_torque <= budget["peak_torque"])
                               and np.all(c.chattering_ss <= budget["chattering_ss"]))
    return cands, budget


def tune_seconds(setup: Setup) -> float:
    """A tuning run's length: :data:`TUNE_SECONDS`, or the experiment's
    duration if shorter (never beyond the reference the experiment states)."""
    return min(TUNE_SECONDS, setup.duration)


def _over_budget(c: Candidate, budget: dict[str, np.ndarray]) -> float:
    if c.status != "ok":
        return math.inf
    return float(max(np.max(c.peak_torque / budget["peak_torque"]), np.max(c.chattering_ss / budget["chattering_ss"])))


#: The verdict of a candidate within the torque budget that does not track.
NOT_TRACKING = "NOT met: within the torque budget, but does not track (RMS e after the transient above psi_inf)"


def tracks(c: Candidate, psi_inf: Optional[np.ndarray]) -> bool:
    """Whether candidate ``c`` tracks: on every joint its RMS error after the
    transient is below the envelope's steady-state width ``psi_inf`` (None:
    no requirement)."""
    return psi_inf is None or bool(np.all(np.asarray(c.rmse_ss) < psi_inf))


def choose(cands: Sequence[Candidate], budget: dict[str, np.ndarray], name: str,
           psi_inf: Optional[np.ndarray] = None) -> tuple[Candidate, str]:
    """The rule's choice for ``name``: least objective among the candidates
    within budget that track (ties: lower peak torque), "met"; if none
    tracks, the least objective within budget, reported as not met (a
    controller that does not track never meets the budget); if none is
    within budget, the least over it."""
    mine = [c for c in cands if c.controller == name]
    if not scaling(name):
        return mine[0], "not tuned (no scaling rule)"
    ok = [c for c in mine if c.within_budget]
    best = [c for c in ok if tracks(c, psi_inf)]
    if best:
        return min(best, key=lambda c: (c.objective, float(np.max(c.peak_torque)))), "met"
    if ok:
        return min(ok, key=lambda c: (c.objective, float(np.max(c.peak_torque)))), NOT_TRACKING
    return min(mine, key=lambda c: (_over_budget(c, budget), c.objective)), "NOT met (least over budget)"


def wilson(k: int, n: int) -> tuple[float, float]:
    """Wilson 95 % interval of k/n (:func:`prescribed.metrics.wilson_interval`); NaN for no runs."""
    if n <= 0:
        return (float("nan"), float("nan"))
    return metrics.wilson_interval(k, n)


# ----------------------------------------------------------------- evaluation


@dataclass
class Evaluated:
    """A row run on CONFIG's plant."""

    row: Row
    episode: EpisodeResult
    outcome: RunOutcome
    metrics: Optional[metrics.EpisodeMetrics]


def evaluate(setup: Setup, rows: Sequence[Row]) -> list[Evaluated]:
    """Every row on CONFIG's plant (mass scale, friction, disturbance), one
    recorded episode each on the in-step path."""
    plant = setup.model(setup.mass_scale)
    effects = setup.cfg.plant_effects(setup.arm.dof).tabulated(setup.dt, setup.steps)
    psi_inf = setup.exp.psi_inf
    out = []
    for row in rows:
        loop = setup.exp.closed_loop(row.build(setup.arm), setup.reference, effects)
        if row.obj is not None:  # written in Python: the Python-driven loop, the only one that can call it
            ep = run_episode(plant, loop, setup.steps, setup.q0, setup.qd0, setup.reference, setup.envelope.psi,
                             row.label)
        else:
            ep = run_episode_fast(plant, loop, setup.steps, setup.q0, setup.qd0, setup.reference,
                                  setup.envelope.psi, row.label, setup.envelope, setup.transient)
        # Metrics need a steady-state window: none for a run that ended in the transient.
        t = ep.data[:, 0]
        m = (metrics.episode_metrics(ep.log, transient=setup.transient, psi_inf=psi_inf)
             if t.size > 1 and t[-1] >= setup.transient else None)
        out.append(Evaluated(row, ep, RunOutcome.of(ep, setup.duration), m))
    return out


def _write_csv(path: Path, columns: Sequence[str], rows: Sequence[dict[str, Any]]) -> None:
    from .sweep.summary import write_table

    write_table(path, columns, rows)


def _g(x: float) -> str:
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.3g}"


def _triple(v: Any) -> str:
    return " / ".join(_g(float(x)) for x in v)


TABLE_COLUMNS = ["controller", "gains", "kappa", "rho", "budget", "ended", "t_end",
                 "rmse_ss_1", "rmse_ss_2", "rmse_ss_3", "max_abs_error_ss_worst", "peak_torque_worst",
                 "chattering_ss_worst", "inside_psi_whole_run", "envelope_margin_min"]


def table_rows(ev: Sequence[Evaluated]) -> list[dict[str, Any]]:
    rows = []
    for e in ev:
        m = e.metrics
        ended = "completed" if e.outcome.completed else e.outcome.status
        r: dict[str, Any] = {"controller": e.row.controller, "gains": e.row.gains, "kappa": e.row.kappa,
                             "rho": e.row.rho, "budget": e.row.budget, "ended": ended, "t_end": e.outcome.t_end}
        for i in range(3):
            r[f"rmse_ss_{i + 1}"] = m.rmse_ss[i] if m and i < len(m.rmse_ss) else float("nan")
        r["max_abs_error_ss_worst"] = m.max_abs_error_ss_all if m else float("nan")
        r["peak_torque_worst"] = m.peak_torque_all if m else float("nan")
        r["chattering_ss_worst"] = max(m.chattering_ss) if m else float("nan")
        # Held over the whole run only if the run completed.
        r["inside_psi_whole_run"] = bool(e.outcome.completed and m is not None and m.envelope_held_all)
        r["envelope_margin_min"] = m.envelope_margin_all if m else float("nan")
        rows.append(r)
    return rows


# ---------------------------------------------------------------- the sweep


SWEEP_METRICS = ("rmse_ss", "max_abs_error_ss", "peak_torque", "chattering_ss", "envelope_margin")


def run_sweep_rows(sweep: str | Path, rows: Sequence[Row], setup: Setup, samples: Optional[int]) -> dict[str, Any]:
    """Every row on each of the sweep's sampled plants (the sweep's seeded
    samples, plant builder, effects and loop options), in one batch."""
    from .sweep.config import load_sweep_config
    from .sweep.plants import Setup as SweepSetup
    from .sweep.plants import build_model, loop_options, plant_effects
    from .sweep.sampling import draw_sample

    cfg = load_sweep_config(sweep, samples=samples) if samples else load_sweep_config(sweep)
    ss = SweepSetup(cfg)
    sample_idx: list[int] = []
    labels: list[str] = []
    status: list[str] = []
    t_end, mets = [], []
    # Blocks of samples, one batch each (every row of a sample in the same batch).
    block = max(1, int(cfg.shard_size))
    from .sweep.runner import python_run

    from tqdm import tqdm

    bar = tqdm(total=cfg.samples, unit="sample", desc=f"{cfg.name}: every row", leave=False)
    for start in range(0, cfg.samples, block):
        models, loops, python = [], [], []
        for i in range(start, min(start + block, cfg.samples)):
            s = draw_sample(cfg, i)
            m = build_model(cfg, s)
            eff = plant_effects(cfg, s)
            if ss.tabulate_effects:
                eff = eff.tabulated(float(cfg.dt), ss.steps)
            for row in rows:
                loop = ClosedLoop(row.build(ss.arm), ss.reference, eff, dt=float(cfg.dt), **loop_options(cfg, s))
                if row.obj is not None:
                    python.append((i, row.label, m, loop))
                    continue
                models.append(m)
                loops.append(loop)
                sample_idx.append(i)
                labels.append(row.label)
        if loops:
            res = run_batch(models, loops, list(range(len(loops))), ss.q0, ss.qd0, cfg.steps, ss.pp, cfg.transient,
                            chunk=cfg.chunk)
            status += res.status
            t_end.append(res.t_end)
            mets.append({k: res.metrics[k] for k in SWEEP_METRICS})
        for i, label, m, loop in python:  # written in Python: the Python-driven loop
            r = python_run(m, loop, ss.pp, ss, cfg)
            sample_idx.append(i)
            labels.append(label)
            status += r.status
            t_end.append(r.t_end)
            mets.append({k: r.metrics[k] for k in SWEEP_METRICS})
        bar.update(min(start + block, cfg.samples) - start)
    bar.close()
    return {"cfg": cfg, "sample": np.asarray(sample_idx), "label": labels, "status": status,
            "t_end": np.concatenate(t_end),
            "metrics": {k: np.concatenate([m[k] for m in mets]) for k in SWEEP_METRICS}}


def sweep_table(sw: dict[str, Any], rows: Sequence[Row]) -> list[dict[str, Any]]:
    out = []
    labels = np.asarray(sw["label"])
    status = np.asarray(sw["status"])
    for row in rows:
        sel = labels == row.label
        nrun = int(sel.sum())
        done = sel & (status == "ok")
        held = done & (sw["metrics"]["envelope_margin"].min(axis=1) > 0)
        k_done, k_held = int(done.sum()), int(held.sum())
        worst = sw["metrics"]["rmse_ss"].max(axis=1)
        med = lambda x: float(np.median(x[done])) if k_done else float("nan")  # noqa: E731
        lo, hi = wilson(k_done, nrun)
        hlo, hhi = wilson(k_held, nrun)
        out.append({
            "controller": row.controller, "gains": row.gains, "runs": nrun,
            "completed": k_done, "completed_lo95": lo, "completed_hi95": hi,
            "inside_psi_whole_run": k_held, "inside_lo95": hlo, "inside_hi95": hhi,
            "median_rmse_ss_worst": med(worst),
            "p90_rmse_ss_worst": float(np.quantile(worst[done], 0.9)) if k_done else float("nan"),
            "median_peak_torque_worst": med(sw["metrics"]["peak_torque"].max(axis=1)),
            "median_chattering_ss_worst": med(sw["metrics"]["chattering_ss"].max(axis=1)),
        })
    return out


# ------------------------------------------------------------------ figures


def _colors(k: int) -> list[Any]:
    import matplotlib

    cmap = matplotlib.colormaps["tab10"]
    return [cmap(i % 10) for i in range(k)]


def fig_errors(ev: Sequence[Evaluated]) -> Any:
    """|e_i(t)| of every row on a log axis, one panel per joint, psi(t) dashed."""
    from matplotlib.figure import Figure

    n = ev[0].metrics.n_joints if ev[0].metrics else 3
    fig = Figure(figsize=(9, 2.6 * n), layout="constrained")
    axes = fig.subplots(n, 1, sharex=True)
    for e, c in zip(ev, _colors(len(ev))):
        log = e.episode.log
        for i, ax in enumerate(np.atleast_1d(axes)):
            ax.semilogy(log["t"], np.abs(log[f"e{i + 1}"]) + 1e-12, color=c, lw=0.8, label=e.row.label)
    psi_log = ev[0].episode.log
    for i, ax in enumerate(np.atleast_1d(axes)):
        ax.semilogy(psi_log["t"], psi_log[f"psi{i + 1}"], "k--", lw=1.0, label="psi(t)" if i == 0 else None)
        ax.set_ylabel(f"|e{i + 1}| (rad)")
        ax.grid(True, which="both", alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("t (s)")
    fig.legend(*np.atleast_1d(axes)[0].get_legend_handles_labels(), loc="outside right upper", fontsize=7)
    return fig


def fig_torques(ev: Sequence[Evaluated]) -> Any:
    """tau_i(t) of every row, one panel per joint (the first second and the
    rest); a row whose TV(tau)/s is over 100x the median is drawn translucent
    at the back."""
    from matplotlib.figure import Figure

    n = ev[0].metrics.n_joints if ev[0].metrics else 3
    fig = Figure(figsize=(11, 2.6 * n), layout="constrained")
    axes = fig.subplots(n, 2, squeeze=False, width_ratios=[1, 2])
    # The most chattering rows at the back, translucent, so the smooth ones stay visible.
    tv = [max(e.metrics.chattering_ss) if e.metrics else 0.0 for e in ev]
    rank = {k: r for r, k in enumerate(np.argsort(tv)[::-1])}
    loud = float(np.median(tv)) * 100.0
    for k, (e, c) in enumerate(zip(ev, _colors(len(ev)))):
        log = e.episode.log
        t = log["t"]
        style = {"color": c, "zorder": rank[k], "alpha": 0.35 if tv[k] > loud else 1.0}
        for i in range(n):
            early = t <= 1.0
            axes[i, 0].plot(t[early], log[f"tau{i + 1}"][early], lw=0.8, label=e.row.label, **style)
            late = t >= 1.0
            axes[i, 1].plot(t[late], log[f"tau{i + 1}"][late], lw=0.6, **style)
    for i in range(n):
        axes[i, 0].set_ylabel(f"tau{i + 1} (N m)")
        for ax in axes[i]:
            ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("t (s), first second")
    axes[-1, 1].set_xlabel("t (s), after it")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside right upper", fontsize=7)
    return fig


def fig_sweep_box(sw: dict[str, Any], rows: Sequence[Row]) -> Any:
    """Box plots per row of the sweep's metrics over its completed runs."""
    from matplotlib.figure import Figure

    labels = np.asarray(sw["label"])
    ok = np.asarray(sw["status"]) == "ok"
    panels = [("rmse_ss", "max over joints of RMS e after transient (rad)", True),
              ("peak_torque", "max over joints of peak |tau| (N m)", True),
              ("chattering_ss", "max over joints of TV(tau)/s after transient (N m/s)", True),
              ("envelope_margin", "max over joints and time of |e|/psi (1 = the envelope's edge)", True)]
    fig = Figure(figsize=(12, 9), layout="constrained")
    axes = fig.subplots(2, 2).ravel()
    for ax, (key, title, logy) in zip(axes, panels):
        m = sw["metrics"][key]
        # The margin is (psi - |e|)/psi, so 1 - margin is the worst |e|/psi.
        v = 1.0 - m.min(axis=1) if key == "envelope_margin" else m.max(axis=1)
        data = [v[(labels == r.label) & ok] for r in rows]
        ax.boxplot([d if d.size else [np.nan] for d in data], showfliers=True)
        ax.set_xticks(range(1, len(rows) + 1), [f"{r.label}\n(n={d.size})" for r, d in zip(rows, data)],
                      rotation=60, fontsize=7)
        if logy:
            ax.set_yscale("log")
        if key == "envelope_margin":
            ax.axhline(1.0, color="k", ls="--", lw=0.8)
        ax.set_title(title, fontsize=9)
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{sw['cfg'].name}: completed runs only (n per box in the labels)")
    return fig


# ------------------------------------------------------------------- README


def _md_table(columns: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def readme(config: str, setup: Setup, table: Sequence[dict[str, Any]], budget: dict[str, np.ndarray],
           chosen: Sequence[tuple[Candidate, str]], sweep: Optional[dict[str, Any]] = None,
           sweep_rows: Sequence[dict[str, Any]] = (), command: str = "") -> str:
    L = [f"# Fair comparison: every registered controller on `{config}`", ""]
    L += [f"Generated by `{command}`." if command else "", "",
          "**Tuning rule** (one for all; details and reasons in `docs/comparison.md`): each controller's "
          "reference gains scaled by a bandwidth multiplier kappa (gains of units 1/s^k times kappa^k) and a "
          "robustness multiplier rho (switching gains times rho, super-twisting [s]^(1/2) gains times sqrt(rho)), "
          f"kappa in {list(BANDWIDTH)}, rho in {list(ROBUSTNESS)}; each candidate runs {tune_seconds(setup):g} s of the "
          "path on the nominal plant (the model the controllers have: mass scale 1, no friction, no "
          "disturbance); the choice minimises the worst joint's RMS error after the "
          f"{setup.transient:g} s transient, subject to peak |tau| and TV(tau)/s after the transient "
          f"(per joint) at most {BUDGET_MARGIN:g}x PP-ITSMC's with Table I on the same run: "
          f"peak {_triple(budget['peak_torque'])} N m, TV {_triple(budget['chattering_ss'])} N m/s. "
          "Every candidate is in `tuning.csv`.", ""]
    L += ["## On the configured plant", "",
          f"One episode each, {setup.duration:g} s at {setup.dt:g} s, mass scale {setup.mass_scale:g} "
          "with the configured friction and disturbance; \"inside psi\" is judged against PP-ITSMC's "
          "psi(t) of Table I and holds only for a run that completed.", ""]
    cols = ["controller", "gains", "kappa, rho", "budget (tuning)", "how it ended",
            "RMS e after transient, joints 1/2/3 (rad)", "max abs e after transient (rad)",
            "peak abs tau (N m)", "TV(tau)/s after transient (N m/s)", "inside psi whole run"]
    body = []
    for r in table:
        ended = "completed" if r["ended"] == "completed" else f"{r['ended']} at t = {_g(r['t_end'])} s"
        tuned = r["gains"] == "tuned"
        body.append([r["controller"], r["gains"], f"{r['kappa']:g}, {r['rho']:g}" if tuned else "-",
                     r["budget"] if tuned else "-", ended,
                     _triple([r["rmse_ss_1"], r["rmse_ss_2"], r["rmse_ss_3"]]), _g(r["max_abs_error_ss_worst"]),
                     _g(r["peak_torque_worst"]), _g(r["chattering_ss_worst"]),
                     "yes" if r["inside_psi_whole_run"] else "no"])
    L += _md_table(cols, body) + [""]
    L += ["![errors](fig_errors.png)", "", "![torques](fig_torques.png)", ""]
    L += ["## The tuning runs' choices", ""]
    body = [[c.controller, f"{c.kappa:g}", f"{c.rho:g}", verdict, _g(c.objective),
             _triple(c.peak_torque), _triple(c.chattering_ss)] for c, verdict in chosen]
    L += _md_table(["controller", "kappa", "rho", "budget", "worst-joint RMS e (nominal, rad)",
                    "peak abs tau per joint (N m)", "TV(tau)/s per joint (N m/s)"], body) + [""]
    if sweep is not None:
        cfg = sweep["cfg"]
        L += [f"## Over the sweep `{Path(cfg.source).name}` ({cfg.samples} sampled plants)", "",
              f"{cfg.name}: every row on the same {cfg.samples} plants (seed {cfg.seed}; sample i depends on "
              f"(seed, i) only), {cfg.duration:g} s each. Fractions with Wilson 95 % intervals; medians over "
              "completed runs only.", ""]
        body = []
        for r in sweep_rows:
            n = r["runs"]
            body.append([r["controller"], r["gains"], str(n),
                         f"{r['completed']} ({100 * r['completed'] / n:.1f} %, {100 * r['completed_lo95']:.1f}-"
                         f"{100 * r['completed_hi95']:.1f} %)",
                         f"{r['inside_psi_whole_run']} ({100 * r['inside_psi_whole_run'] / n:.1f} %, "
                         f"{100 * r['inside_lo95']:.1f}-{100 * r['inside_hi95']:.1f} %)",
                         _g(r["median_rmse_ss_worst"]), _g(r["p90_rmse_ss_worst"]),
                         _g(r["median_peak_torque_worst"]), _g(r["median_chattering_ss_worst"])])
        L += _md_table(["controller", "gains", "runs", "completed", "inside psi whole run",
                        "median worst-joint RMS e (rad)", "90th pct", "median peak abs tau (N m)",
                        "median TV(tau)/s (N m/s)"], body) + [""]
        L += ["![sweep box plots](fig_sweep_box.png)", ""]
    L += ["Files: `compare.csv` (the table above), `tuning.csv` (every candidate), `logs/` (each row's "
          "per-step log on CONFIG's plant, as `run` writes them), `config.toml` "
          "(the experiment and every row's parameters)"
          + (", `sweep_table.csv` (the sweep table), `sweep_runs.csv` (every run; large, not committed: the "
             "command regenerates it)." if sweep is not None else "."), ""]
    return "\n".join(L)


# --------------------------------------------------------------- the command


@dataclass
class CompareResult:
    out: Path
    rows: list[Row]
    candidates: list[Candidate]
    budget: dict[str, np.ndarray]
    evaluated: list[Evaluated]
    table: list[dict[str, Any]]
    sweep_table: list[dict[str, Any]] = field(default_factory=list)


def compare(config: str | Path, out: str | Path, sweep: Optional[str | Path] = None,
            samples: Optional[int] = None, overwrite: bool = False, names: Optional[Sequence[str]] = None,
            command: str = "", controllers: Optional[dict[str, Any]] = None) -> CompareResult:
    """Tune, evaluate on CONFIG's plant, optionally sweep; write every file.

    ``controllers`` (label -> object with ``torque``/``reset``) adds
    controllers written in Python: run as given (no tuning rule), on the
    Python-driven loop, on CONFIG's plant and on the sweep's samples."""
    setup = Setup.load(config)
    if sweep is not None:  # a shipped name or a path, resolved before any run
        from .resources import find_config

        sweep = find_config(sweep)
    yours: list[Row] = []
    for label, obj in (controllers or {}).items():
        if label in controller_names() or any(r.controller == label for r in yours):
            raise ValueError(f"controller label {label!r} is taken (registered controllers' names are reserved)")
        if not callable(getattr(obj, "torque", None)):
            raise ValueError(f"controller {label!r}: {type(obj).__name__} has no torque(t, q, qd, q_ref, qd_ref, "
                             "qdd_ref) method")
        yours.append(Row(label, "yours", {}, budget="not tuned (written in Python)", obj=obj))
    # Every file goes into a hidden staging folder, swapped in whole at the end
    # (:func:`prescribed.io.staged_output_dir`): a run that fails part-way
    # leaves the previous results as they were.
    final = Path(out)
    with io.staged_output_dir(final, overwrite=overwrite) as out:
        names = list(names) if names else controller_names()
        for nm in names:
            if nm not in controller_names():
                raise ValueError(f"unknown controller {nm!r}; registered: {', '.join(controller_names())}")
        cands, budget = tune(setup, names)
        psi_inf = np.broadcast_to(setup.exp.psi_inf, (setup.arm.dof,))
        chosen = [choose(cands, budget, nm, psi_inf) for nm in names]
        rows: list[Row] = []
        for nm in PAPER_PAIR:
            if nm in names:
                rows.append(Row(nm, "Table I", setup.base_params(nm), budget="-"))
        for c, verdict in chosen:
            rows.append(Row(c.controller, "tuned" if scaling(c.controller) else "default", c.params,
                            c.kappa, c.rho, verdict))
        rows += yours
        ev = evaluate(setup, rows)
        table = table_rows(ev)

        # Files: the large ones first, the README last.
        cand_cols = ["controller", "kappa", "rho", "status", "within_budget", "objective"] + [
            f"{k}_{i + 1}" for k in ("rmse_ss", "peak_torque", "chattering_ss") for i in range(setup.arm.dof)]
        _write_csv(out / "tuning.csv", cand_cols, [
            {"controller": c.controller, "kappa": c.kappa, "rho": c.rho, "status": c.status,
             "within_budget": c.within_budget, "objective": c.objective,
             **{f"{k}_{i + 1}": float(getattr(c, k)[i]) for k in ("rmse_ss", "peak_torque", "chattering_ss")
                for i in range(setup.arm.dof)}}
            for c in cands])
        _write_csv(out / "compare.csv", TABLE_COLUMNS, table)
        # Every evaluated row's per-step log (the columns of `run`'s CSVs).
        (out / LOGS).mkdir(exist_ok=True)
        for e in ev:
            io.atomic_write_csv(out / LOGS / f"{log_stem(e.row)}.csv", e.episode.columns, e.episode.data)
        io.atomic_write_text(out / "config.toml", _config_text(config, setup, rows, budget))
        from .figures import save_figure

        save_figure(fig_errors(ev), out / "fig_errors.png")
        save_figure(fig_torques(ev), out / "fig_torques.png")
        sw = None
        stab: list[dict[str, Any]] = []
        if sweep is not None:
            sw = run_sweep_rows(sweep, rows, setup, samples)
            stab = sweep_table(sw, rows)
            n = setup.arm.dof
            run_cols = ["sample", "controller", "gains", "status", "t_end"] + [
                f"{k}_{i + 1}" for k in SWEEP_METRICS for i in range(n)]
            by_label = {r.label: r for r in rows}
            _write_csv(out / "sweep_runs.csv", run_cols, [
                {"sample": int(sw["sample"][j]), "controller": by_label[lb].controller, "gains": by_label[lb].gains,
                 "status": sw["status"][j], "t_end": float(sw["t_end"][j]),
                 **{f"{k}_{i + 1}": float(sw["metrics"][k][j, i]) for k in SWEEP_METRICS for i in range(n)}}
                for j, lb in enumerate(sw["label"])])
            _write_csv(out / "sweep_table.csv", list(stab[0].keys()), stab)
            save_figure(fig_sweep_box(sw, rows), out / "fig_sweep_box.png")
        io.atomic_write_text(out / "README.md", readme(str(config), setup, table, budget, chosen, sw, stab, command))
    return CompareResult(final, rows, cands, budget, ev, table, stab)


def _config_text(config: str | Path, setup: Setup, rows: Sequence[Row], budget: dict[str, np.ndarray]) -> str:
    """The experiment (resolved) and every row's parameters, as TOML."""
    import tomli_w

    doc = {
        "compare": {
            "config": str(config), "bandwidth": list(BANDWIDTH), "robustness": list(ROBUSTNESS),
            "tune_seconds": tune_seconds(setup), "budget_margin": BUDGET_MARGIN, "budget_from": BUDGET_FROM,
            "budget_peak_torque": [float(x) for x in budget["peak_torque"]],
            "budget_chattering_ss": [float(x) for x in budget["chattering_ss"]],
        },
        "rows": [{"controller": r.controller, "gains": r.gains, "kappa": r.kappa, "rho": r.rho,
                  "budget": r.budget, "params": r.params,
                  **({"python": f"{type(r.obj).__module__}.{type(r.obj).__qualname__}"} if r.obj is not None else {})}
                 for r in rows],
    }
    return ("# Configuration used by `python -m prescribed compare` (every row's parameters spelled out).\n"
            + tomli_w.dumps(doc) + "\n# The experiment:\n"
            + setup.cfg.to_toml(resolved=True, dof=setup.arm.dof))


def _cli(args: Any) -> int:
    from ._core import controller_summaries

    if args.list:
        for name, summary in controller_summaries():
            rule = "tuned by the rule" if scaling(name) else "no scaling rule: reference gains"
            print(f"{name:12s} {summary} [{rule}]")
        return 0
    if args.config is None:
        raise ValueError("compare needs CONFIG.toml (or --list)")
    command = f"python -m prescribed compare {args.config} --out {args.out}"
    command += f" --sweep {args.sweep}" if args.sweep else ""
    command += f" --samples {args.samples}" if args.samples else ""
    command += (" --controllers " + " ".join(args.controllers)) if args.controllers else ""
    res = compare(args.config, args.out, sweep=args.sweep, samples=args.samples, overwrite=args.overwrite,
                  names=args.controllers, command=command)
    for r in res.table:
        ended = "completed" if r["ended"] == "completed" else f"ended early ({r['ended']}) at t = {_g(r['t_end'])} s"
        rms = _triple([r["rmse_ss_1"], r["rmse_ss_2"], r["rmse_ss_3"]])
        print(f"{r['controller']:10s} {r['gains']:8s} {ended}; RMS e after transient [{rms}] rad; "
              f"inside psi whole run: {'yes' if r['inside_psi_whole_run'] else 'no'}; tuning budget: {r['budget']}")
    for r in res.sweep_table:
        print(f"sweep: {r['controller']:10s} {r['gains']:8s} completed {r['completed']}/{r['runs']}, "
              f"inside psi {r['inside_psi_whole_run']}/{r['runs']}")
    print(f"results written to {res.out}")
    return 0


def add_compare_parser(sub: Any) -> None:
    """The ``compare`` subcommand."""
    p = sub.add_parser("compare", help="every registered controller, tuned by one rule, on the same plant",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("config", nargs="?", default=None, help="experiment TOML (e.g. py/prescribed/configs/paper.toml)")
    p.add_argument("--out", default="results/compare/paper", help="output folder (default results/compare/paper)")
    p.add_argument("--sweep", default=None, help="also run every row over this sweep's sampled plants")
    p.add_argument("--samples", type=int, default=None, help="use the sweep's first N samples (default: all)")
    p.add_argument("--controllers", nargs="+", default=None, help="only these registered controllers")
    p.add_argument("--overwrite", action="store_true", help="replace results already in --out")
    p.add_argument("--list", action="store_true", help="list the registered controllers and exit")
    p.set_defaults(func=_cli)
