"""Tuning on a training set of perturbed plants, under a budget stated in
advance (issue #19, point 5).

``python -m prescribed tune TRAIN --out DIR``

TRAIN is a sweep file with a ``[tuning]`` table (:class:`~.schema.TuningTable`):
its samples (its own seed, never an evaluation's) are the training plants,
each with its true loop (delay, noise, torque limit), and every controller
is told the sweep's frozen ``[design]``, as in the evaluation. The rule is
:mod:`prescribed.tuning_rule`'s grid, one for all: each controller's declared
gains scaled by a bandwidth multiplier kappa and a robustness multiplier rho
(:func:`prescribed.tuning_rule.candidates`). Every candidate runs
``[tuning] seconds`` of the path on every training sample, inside MuJoCo's
step, judged on the true state.

Per candidate, over the training runs:

- *within budget*: on at least ``budget_fraction`` of the runs the run
  completed and every joint's TV(tau)/s after the transient was at most
  ``chattering_ss`` (the peak torque's budget is the loop's torque limit,
  which the plant enforces);
- *tracks*: the median over runs of max_j RMS e_j / psi_inf_j after the
  transient (a run that ended early counts as infinite) is below 1;
- *kept*: the fraction of runs that completed with the true error inside
  psi(t) at every step.

The choice: among the candidates within budget that track, the most kept,
then the least median RMS error, then the least median TV ("met"); if none
tracks, the least median RMS error within budget (:data:`NOT_TRACKING`: a
controller that does not track never meets the budget); if none is within
budget, the one closest to it: the most runs within budget that also track
(max_j RMS e_j / psi_inf_j < 1 on that run), then the most kept, then the
least over the budget. A controller without a scaling rule runs its
reference gains and is reported as not tuned, with whether it met the budget.

Writes into a staging folder swapped in whole at the end
(:func:`prescribed.io.staged_output_dir`): ``tuning.csv`` (every candidate's training
figures), ``tuned.toml`` (each controller's chosen gains as the
``[params.CONTROLLER]`` tables an evaluation sweep states, and the rule's
verdicts), ``sensitivity.csv`` (the choice under half and twice the TV
budget), ``config.toml`` (the training sweep and the rule), ``README.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from .. import io as rio
from .. import metrics as M
from ..batch import run_batch
from ..experiment import envelope_psi_inf
from ..resources import display_path
from ..tuning_rule import BANDWIDTH, ROBUSTNESS, candidates, scaled_params, scaling
from . import plants
from .config import SweepConfig, load_sweep_config
from .sampling import draw_sample
from .summary import write_table

__all__ = ["Candidate", "Tuning", "training_runs", "choose", "tune", "NOT_TRACKING", "BUDGET_FACTORS"]

#: The verdict of a choice within budget that does not track.
NOT_TRACKING = "NOT met: within budget, but does not track (median RMS e after the transient above psi_inf)"
#: The TV budgets of the sensitivity table, as factors of the stated one.
BUDGET_FACTORS = (0.5, 1.0, 2.0)


class TuningError(ValueError):
    """A training sweep that cannot be tuned on (no ``[tuning]`` table, an
    unknown controller)."""


@dataclass
class Candidate:
    """One (controller, kappa, rho) over the training runs."""

    controller: str
    kappa: float
    rho: float
    #: The keys the rule scaled, with their values (empty: no scaling rule).
    gains: dict[str, float]
    status: np.ndarray  # (runs,) str
    rmse_ss: np.ndarray  # (runs, n)
    chattering_ss: np.ndarray  # (runs, n)
    peak_torque: np.ndarray  # (runs, n)
    envelope_margin: np.ndarray  # (runs, n)

    @property
    def runs(self) -> int:
        return int(self.status.size)

    @property
    def completed(self) -> np.ndarray:
        return self.status == "ok"

    @property
    def kept(self) -> np.ndarray:
        """Completed with the true error inside psi(t) at every step."""
        return self.completed & (np.nan_to_num(self.envelope_margin, nan=-1.0).min(axis=1) > 0)

    def worst(self, key: str) -> np.ndarray:
        """The worst joint's value per run; a run that ended early: inf."""
        v = np.asarray(getattr(self, key)).max(axis=1)
        return np.where(self.completed, v, math.inf)

    def budget_ok(self, chattering_ss: float) -> np.ndarray:
        """Per run: completed, and every joint's TV(tau)/s within ``chattering_ss``."""
        return self.completed & (self.worst("chattering_ss") <= chattering_ss)

    def good(self, chattering_ss: float, psi_inf: np.ndarray) -> np.ndarray:
        """Per run: within budget and tracking (max_j RMS e_j / psi_inf_j < 1)."""
        return self.budget_ok(chattering_ss) & ((self.rmse_ss / psi_inf).max(axis=1) < 1.0)

    def within_budget(self, chattering_ss: float, fraction: float) -> bool:
        return bool(self.budget_ok(chattering_ss).mean() >= fraction)

    def over_budget(self, chattering_ss: float, fraction: float) -> float:
        """How far over: the ``fraction`` quantile of the worst joint's TV over the budget."""
        return float(np.quantile(self.worst("chattering_ss"), fraction, method="inverted_cdf") / chattering_ss)

    @property
    def median_rmse(self) -> float:
        return float(np.median(self.worst("rmse_ss")))

    @property
    def median_tv(self) -> float:
        return float(np.median(self.worst("chattering_ss")))

    @property
    def kept_fraction(self) -> float:
        return float(self.kept.mean())

    def tracks(self, psi_inf: np.ndarray) -> bool:
        """The median over runs of max_j RMS e_j / psi_inf_j is below 1 (a run
        that ended early counts as infinite)."""
        ratio = np.where(self.completed, (self.rmse_ss / psi_inf).max(axis=1), math.inf)
        return bool(np.median(ratio) < 1.0)


@dataclass
class Tuning:
    """The training runs, the rule's choices and where they were written."""

    cfg: SweepConfig
    candidates: list[Candidate]
    chosen: dict[str, tuple[Candidate, str]]
    #: The envelope's psi_inf per joint: the tracking threshold.
    psi_inf: np.ndarray
    out: Optional[Path] = None


def _grid(setup: plants.Setup, s: Any, name: str) -> list[tuple[float, float, dict[str, float]]]:
    """Controller ``name``'s candidates on sample ``s``: (kappa, rho, the scaled keys)."""
    rule = scaling(name)
    if not rule:
        return [(1.0, 1.0, {})]
    base = dict(setup.controller(s, name).params())
    out = []
    for k, r in candidates(name):
        p = scaled_params(name, base, k, r)
        out.append((k, r, {key: float(p[key]) for key in rule}))
    return out


def training_runs(cfg: SweepConfig, names: Sequence[str], seconds: float, block: int = 2,
                  progress: bool = True) -> list[Candidate]:
    """Every candidate of every controller in ``names`` on every sample of
    ``cfg`` for ``seconds``, in batches of ``block`` samples (every
    candidate of a sample in one batch, inside MuJoCo's step)."""
    from .runner import _SHARD_LOCK

    setup = plants.Setup(cfg)
    steps = int(round(seconds / float(cfg.dt)))
    if steps < 2 or seconds > cfg.duration:
        raise TuningError(f"[tuning] seconds = {seconds:g} must lie in (2 dt, the sweep's duration {cfg.duration:g} s]")
    if cfg.transient >= seconds:
        raise TuningError(f"[tuning] seconds = {seconds:g} must exceed the transient ({cfg.transient:g} s)")
    # The grid is fixed by the reference gains, which no sample changes: take it from sample 0.
    s0 = draw_sample(cfg, 0)
    grids = {name: _grid(setup, s0, name) for name in names}
    keys = [(name, k, r, g) for name in names for k, r, g in grids[name]]
    n = cfg.n
    per: dict[int, dict[str, list[Any]]] = {
        i: {"status": [], "rmse_ss": [], "chattering_ss": [], "peak_torque": [], "envelope_margin": []}
        for i in range(len(keys))}
    from tqdm import tqdm

    bar = tqdm(total=cfg.samples * len(keys), unit="run", desc=f"tune on {cfg.name}", disable=not progress)
    for start in range(0, cfg.samples, block):
        with _SHARD_LOCK:
            samples = [draw_sample(cfg, i) for i in range(start, min(start + block, cfg.samples))]
            models, loops, which, envs = [], [], [], []
            refused: list[int] = []
            for s in samples:
                m = plants.build_model(cfg, s)
                env = setup.envelope(s)
                for j, (name, _, _, g) in enumerate(keys):
                    try:
                        loops.append(setup.loop(s, name, g))
                    except plants.DesignRefused:
                        refused.append(j)
                        continue
                    models.append(m)
                    which.append(j)
                    envs.append(env)
            envelope = setup.pp if all(e is setup.pp for e in envs) else envs
            res = run_batch(models, loops, list(range(len(loops))), setup.q0, setup.qd0, steps, envelope,
                            cfg.transient, chunk=cfg.chunk)
        for row, j in enumerate(which):
            d = per[j]
            d["status"].append(res.status[row])
            for key in ("rmse_ss", "chattering_ss", "peak_torque", "envelope_margin"):
                d[key].append(np.asarray(res.metrics[key][row], dtype=float))
        for j in refused:
            per[j]["status"].append("design_refused")
            for key in ("rmse_ss", "chattering_ss", "peak_torque", "envelope_margin"):
                per[j][key].append(np.full(n, np.nan))
        bar.update(len(samples) * len(keys))
    bar.close()
    return [Candidate(name, k, r, g, np.asarray(per[j]["status"], dtype=str),
                      *(np.vstack(per[j][key]) for key in ("rmse_ss", "chattering_ss", "peak_torque",
                                                           "envelope_margin")))
            for j, (name, k, r, g) in enumerate(keys)]


def choose(cands: Sequence[Candidate], name: str, chattering_ss: float, fraction: float,
           psi_inf: np.ndarray) -> tuple[Candidate, str]:
    """The rule's choice for ``name`` and its verdict (module docstring)."""
    mine = [c for c in cands if c.controller == name]
    if not mine:
        raise TuningError(f"no training runs of {name!r}")
    ok = [c for c in mine if c.within_budget(chattering_ss, fraction)]
    if not scaling(name):
        c = mine[0]
        met = "met" if c in ok and c.tracks(psi_inf) else ("does not track" if c in ok else "NOT met")
        return c, f"not tuned (no scaling rule); budget on training: {met}"
    best = [c for c in ok if c.tracks(psi_inf)]
    if best:
        return min(best, key=lambda c: (-c.kept_fraction, c.median_rmse, c.median_tv)), "met"
    if ok:
        return min(ok, key=lambda c: (c.median_rmse, c.median_tv)), NOT_TRACKING
    # The one closest to meeting it: the most runs within budget that also
    # track, then the most kept, then the least over the budget.
    return min(mine, key=lambda c: (-c.good(chattering_ss, psi_inf).mean(), -c.kept_fraction,
                                    c.over_budget(chattering_ss, fraction), c.median_rmse)), \
        "NOT met (least over budget)"


def tune(sweep: str | Path, out: Optional[str | Path] = None, names: Optional[Sequence[str]] = None,
         samples: Optional[int] = None, overwrite: bool = False, command: str = "",
         progress: bool = True) -> Tuning:
    """Run the training runs of sweep file ``sweep`` (its ``[tuning]``), choose,
    and (with ``out``) write every file."""
    from ..resources import find_config

    path = find_config(sweep)
    cfg = load_sweep_config(path, samples=samples) if samples else load_sweep_config(path)
    if cfg.tuning is None:
        raise TuningError(f"{display_path(path)} has no [tuning] table: a training sweep states its budget "
                          "before the run ([tuning] seconds, chattering_ss, budget_fraction, why)")
    names = list(names) if names else list(cfg.controllers)
    for nm in names:
        if nm not in cfg.controllers:
            raise TuningError(f"{nm!r} is not a controller of {display_path(path)} ({', '.join(cfg.controllers)})")
    t = cfg.tuning

    def run() -> Tuning:
        cands = training_runs(cfg, names, float(t["seconds"]), progress=progress)
        psi_inf = np.broadcast_to(envelope_psi_inf(cfg.experiment), (cfg.n,)).astype(float)
        chosen = {nm: choose(cands, nm, float(t["chattering_ss"]), float(t["budget_fraction"]), psi_inf)
                  for nm in names}
        return Tuning(cfg, cands, chosen, psi_inf)

    if out is None:
        return run()
    # Written into a hidden staging folder and swapped in whole at the end: a
    # run that fails part-way leaves the previous results as they were.
    with rio.staged_output_dir(out, overwrite=overwrite) as stage:
        res = run()
        res.out = stage
        write(res, command or f"python -m prescribed tune {sweep} --out {out}")
    res.out = Path(out)
    return res


# ------------------------------------------------------------------- files


CANDIDATE_COLUMNS = ["controller", "kappa", "rho", "runs", "completed", "kept", "budget_ok", "within_budget",
                     "tracks", "median_rmse_ss_worst", "median_chattering_ss_worst", "p90_chattering_ss_worst",
                     "median_peak_torque_worst", "gains"]


def candidate_rows(res: Tuning) -> list[dict[str, Any]]:
    t = res.cfg.tuning or {}
    b, f = float(t["chattering_ss"]), float(t["budget_fraction"])
    rows = []
    for c in res.candidates:
        rows.append({
            "controller": c.controller, "kappa": c.kappa, "rho": c.rho, "runs": c.runs,
            "completed": int(c.completed.sum()), "kept": int(c.kept.sum()), "budget_ok": int(c.budget_ok(b).sum()),
            "within_budget": c.within_budget(b, f), "tracks": c.tracks(res.psi_inf),
            "median_rmse_ss_worst": c.median_rmse, "median_chattering_ss_worst": c.median_tv,
            "p90_chattering_ss_worst": float(np.quantile(c.worst("chattering_ss"), 0.9, method="inverted_cdf")),
            "median_peak_torque_worst": float(np.median(c.worst("peak_torque"))),
            "gains": " ".join(f"{k}={v!r}" for k, v in c.gains.items()),
        })
    return rows


def sensitivity_rows(res: Tuning) -> list[dict[str, Any]]:
    """The choice of every controller under :data:`BUDGET_FACTORS` times the TV budget."""
    t = res.cfg.tuning or {}
    rows = []
    for factor in BUDGET_FACTORS:
        b = float(t["chattering_ss"]) * factor
        for nm in res.chosen:
            c, verdict = choose(res.candidates, nm, b, float(t["budget_fraction"]), res.psi_inf)
            rows.append({"budget_factor": factor, "chattering_ss": b, "controller": nm, "kappa": c.kappa,
                         "rho": c.rho, "verdict": verdict, "kept": int(c.kept.sum()), "runs": c.runs,
                         "median_rmse_ss_worst": c.median_rmse, "median_chattering_ss_worst": c.median_tv})
    return rows


def tuned_toml(res: Tuning, command: str) -> str:
    """``[params.CONTROLLER]`` tables of the chosen gains (what an evaluation
    sweep states, fixed) and ``[tuned.CONTROLLER]`` verdicts."""
    import tomli_w

    params = {nm: dict(c.gains) for nm, (c, _) in res.chosen.items() if c.gains}
    tuned = {nm: {"kappa": c.kappa, "rho": c.rho, "verdict": v, "runs": c.runs, "kept": int(c.kept.sum()),
                  "completed": int(c.completed.sum()), "median_rmse_ss_worst": c.median_rmse,
                  "median_chattering_ss_worst": c.median_tv}
             for nm, (c, v) in res.chosen.items()}
    head = (f"# The gains chosen by `{command}`\n# on {res.cfg.samples} training samples of "
            f"{Path(res.cfg.source).name} (seed {res.cfg.seed}); the rule and budget: its [tuning] table.\n"
            "# [params.CONTROLLER]: the keys the rule scaled, as an evaluation sweep states them (fixed).\n")
    return head + tomli_w.dumps({"params": params, "tuned": tuned})


def _md_table(columns: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
    return lines + ["| " + " | ".join(r) + " |" for r in rows]


def _g(x: float) -> str:
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.3g}"


def readme(res: Tuning, command: str) -> str:
    cfg, t = res.cfg, res.cfg.tuning or {}
    L = [f"# Tuning on training plants: `{Path(cfg.source).name}`", "", f"Generated by `{command}`.", ""]
    L += [f"**Training set:** the {cfg.samples} samples of `{Path(cfg.source).name}` (seed {cfg.seed}: "
          f"{cfg.name}), each with its true loop; every controller told the sweep's [design], as in the "
          f"evaluation. Each candidate runs {t['seconds']:g} s of the path inside MuJoCo's step, judged on the "
          "true state.", "",
          f"**Rule** (one for all, `prescribed.sweep.tuning`): gains scaled by kappa in {list(BANDWIDTH)} "
          f"(bandwidth) and rho in {list(ROBUSTNESS)} (robustness). **Budget, stated in the file before the run:** "
          f"on at least {100 * t['budget_fraction']:g} % of the training runs the run completes and every joint's "
          f"TV(tau)/s after the {cfg.transient:g} s transient is at most {t['chattering_ss']:g} N m/s; the peak "
          f"torque is bounded by each run's torque limit, which the plant enforces. Why: {t['why'].strip()}", "",
          "**Choice:** within budget and tracking (the median over runs of max_j RMS e_j / psi_inf_j below 1; "
          f"psi_inf = {' / '.join(_g(x) for x in res.psi_inf)} rad), "
          "the most runs kept in psi(t), then the least median RMS e. A controller that does not track is "
          "never labelled as meeting the budget.", ""]
    body = []
    for nm, (c, v) in res.chosen.items():
        lo, hi = M.wilson_interval(int(c.kept.sum()), c.runs)
        body.append([nm, f"{c.kappa:g}", f"{c.rho:g}", v, f"{int(c.completed.sum())}/{c.runs}",
                     f"{int(c.kept.sum())}/{c.runs} ({100 * lo:.1f}-{100 * hi:.1f} %)", _g(c.median_rmse),
                     _g(c.median_tv), f"{int(c.budget_ok(float(t['chattering_ss'])).sum())}/{c.runs}"])
    L += ["## The choices", ""]
    L += _md_table(["controller", "kappa", "rho", "budget", "completed", "kept psi (Wilson 95 %)",
                    "median worst-joint RMS e (rad)", "median worst-joint TV(tau)/s (N m/s)",
                    "runs within budget"], body) + [""]
    L += ["## Sensitivity to the budget", "",
          "The same rule with half and twice the TV budget (`sensitivity.csv`):", ""]
    sens = sensitivity_rows(res)
    body = [[f"{r['budget_factor']:g}x ({r['chattering_ss']:g})", r["controller"], f"{r['kappa']:g}",
             f"{r['rho']:g}", r["verdict"], f"{r['kept']}/{r['runs']}", _g(r["median_rmse_ss_worst"])]
            for r in sens]
    L += _md_table(["TV budget (N m/s)", "controller", "kappa", "rho", "verdict", "kept psi",
                    "median worst-joint RMS e (rad)"], body) + [""]
    L += ["Files: `tuning.csv` (every candidate), `tuned.toml` (the chosen gains, as an evaluation sweep "
          "states them), `sensitivity.csv`, `config.toml` (the training sweep, resolved).", ""]
    return "\n".join(L)


def write(res: Tuning, command: str) -> None:
    out = res.out
    assert out is not None
    write_table(out / "tuning.csv", CANDIDATE_COLUMNS, candidate_rows(res))
    sens = sensitivity_rows(res)
    write_table(out / "sensitivity.csv", list(sens[0].keys()), sens)
    rio.atomic_write_text(out / "tuned.toml", tuned_toml(res, command))
    rio.atomic_write_text(out / "config.toml", "# The training sweep, as written (`python -m prescribed tune`).\n"
                          + res.cfg.text)
    rio.atomic_write_text(out / "README.md", readme(res, command))


def _cli(args: Any) -> int:
    command = f"python -m prescribed tune {args.sweep} --out {args.out}"
    command += f" --samples {args.samples}" if args.samples else ""
    command += (" --controllers " + " ".join(args.controllers)) if args.controllers else ""
    res = tune(args.sweep, args.out, names=args.controllers, samples=args.samples, overwrite=args.overwrite,
               command=command)
    for nm, (c, v) in res.chosen.items():
        print(f"{nm:16s} kappa {c.kappa:<5g} rho {c.rho:<5g} kept {int(c.kept.sum())}/{c.runs}  "
              f"median RMS e {_g(c.median_rmse)} rad  median TV {_g(c.median_tv)} N m/s  {v}")
    print(f"results written to {res.out}")
    return 0


def add_tune_parser(sub: Any) -> None:
    """The ``tune`` subcommand."""
    p = sub.add_parser("tune", help="tune every controller on a training sweep's plants under its stated budget",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("sweep", help="a training sweep with a [tuning] table (e.g. train_harsh)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--samples", type=int, default=None, help="use the sweep's first N samples (default: all)")
    p.add_argument("--controllers", nargs="+", default=None, help="only these of the sweep's controllers")
    p.add_argument("--overwrite", action="store_true", help="replace results already in --out")
    p.set_defaults(func=_cli)
