"""Why the paper's law fails on a real loop: the runs of
docs/pp_itsmc_robust.md, section "Measured on the MuJoCo plant", made
reproducible (issue #20).

The shipped paper experiment (``Experiment.load("paper")``: the MuJoCo plant
with 1.3x heavier links, Table I, 20 s), PP-ITSMC only, through the
Python-driven loop (``prescribed.run_episode``), once on the experiment's
own (ideal) loop and once each with one loop option changed: measurement
noise on q, on q', a measurement delay. Writes
``results/analysis/paper_law_failure.json``: per run the option, how it ended
(status, time, joint), phi at the end or at the exit, phi's mean growth rate
per joint, when phi last grew, when phi first passed the delay-free limit
phi* (``PpItsmc.sampled_data``) and the limit for the run's delay, and the
torque's total variation per second against the ideal run's.

    .venv/bin/python tools/paper_law_failure.py [--out results/analysis/paper_law_failure.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

import prescribed
from prescribed import ClosedLoop

ROOT = Path(__file__).resolve().parents[1]

#: The runs: label -> the loop options changed from the experiment's own.
RUNS = {
    "ideal": {},
    "noise_q": {"noise_q": 1e-6},
    "noise_qd": {"noise_qd": 1e-4},
    "delay": {"delay_steps": 2},
}


def _first(mask: np.ndarray, t: np.ndarray) -> float | None:
    k = np.flatnonzero(mask)
    return float(t[k[0]]) if k.size else None


def one_run(exp, label: str, options: dict) -> dict:
    plant = exp.plant()
    reference = exp.reference()
    effects = exp.effects()
    q0, qd0 = exp.initial_state(reference)
    ctrl = exp.controller("pp_itsmc")
    loop_options = {**exp.loop_options(), **options}
    cl = ClosedLoop(ctrl, reference, effects, **loop_options)
    ep = prescribed.run_episode(plant, cl, exp.steps, q0, qd0, reference, ctrl.psi, label)
    log = ep.log
    n = exp.arm.dof
    t = log["t"]
    phi = np.stack([log[f"phi{j}"] for j in range(1, n + 1)], axis=1)
    tau = np.stack([log[f"tau{j}"] for j in range(1, n + 1)], axis=1)
    delay = int(loop_options.get("delay_steps", 0) or 0)
    h = exp.dt * int(loop_options.get("control_period", 1) or 1)
    phi_star = float(ctrl.sampled_data(h, 0)["phi_critical"])
    phi_star_delay = float(ctrl.sampled_data(h, delay)["phi_critical"])
    grew = np.diff(phi, axis=0) > 1e-12
    last_growth = [float(t[1:][grew[:, j]][-1]) if grew[:, j].any() else None for j in range(n)]
    span = float(t[-1] - t[0])
    tv = np.abs(np.diff(tau, axis=0)).sum(axis=0) / span if span > 0 else np.full(n, np.nan)
    return {
        "loop_options_changed": options,
        "status": ep.status,
        "t_end": float(t[-1]),
        "exit_joint": ep.joint,
        "message": ep.message,
        "phi_end": phi[-1].tolist(),
        "phi_rate_mean": ((phi[-1] - phi[0]) / span).tolist() if span > 0 else None,
        "phi_last_growth_t": last_growth,
        "phi_star_no_delay": phi_star,
        "phi_star_this_delay": phi_star_delay,
        "t_phi_passes_phi_star": [_first(phi[:, j] > phi_star, t) for j in range(n)],
        "torque_tv_per_s": tv.tolist(),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "results/analysis/paper_law_failure.json")
    args = ap.parse_args(argv)
    exp = prescribed.Experiment.load("paper")
    runs = {label: one_run(exp, label, opts) for label, opts in RUNS.items()}
    ideal_tv = np.asarray(runs["ideal"]["torque_tv_per_s"])
    for r in runs.values():
        r["torque_tv_per_s_over_ideal"] = (np.asarray(r["torque_tv_per_s"]) / ideal_tv).tolist()
    out = {
        "generated_by": "tools/paper_law_failure.py",
        "experiment": "paper",
        "controller": "pp_itsmc",
        "loop": "python (prescribed.run_episode)",
        "duration_s": exp.steps * exp.dt,
        "dt_s": exp.dt,
        "prescribed": prescribed.__version__,
        "runs": runs,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {args.out}")
    for label, r in runs.items():
        print(f"{label}: {r['status']} at {r['t_end']:.3f} s, phi {np.round(r['phi_end'], 2)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
