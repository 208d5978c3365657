"""PP-ITSMC and ITSMC on a robot arm in MuJoCo: the paper's experiment,
its video, sweeps of perturbed plants and the speed benchmark.

For the options of a command: python -m prescribed COMMAND --help
"""

from __future__ import annotations

import argparse
import sys
from typing import Any, Optional, Sequence


def _reproduce(args: argparse.Namespace) -> int:
    from .paper import reproduce

    res = reproduce(args.config, args.out, overwrite=args.overwrite, progress=not args.quiet, loop=args.loop)
    return _print_result(res)


def _run(args: argparse.Namespace) -> int:
    from .experiment import Experiment
    from .resources import display_path
    from .runner import run

    exp = Experiment.load(args.config, duration=args.duration)
    res = run(exp, args.out, overwrite=args.overwrite, progress=not args.quiet, loop=args.loop,
              command=f"python -m prescribed run {display_path(exp.path)}")
    return _print_result(res)


def _print_result(res: Any) -> int:
    checks = {c.key.split(".", 1)[1]: c for c in res.checks}
    for label, ep in res.episodes.items():
        outcome = res.outcomes[label].describe() if label in res.outcomes else ep.status
        line = f"{label:9s} {outcome}, {ep.data.shape[0]} steps"
        if label in res.metrics:
            m = res.metrics[label]
            rm = ", ".join(f"{x:.3e}" for x in m.rmse_ss)
            line += f"\n          rmse after transient [rad] = [{rm}]  inside psi(t) throughout: {m.envelope_held_all}"
        check = checks.get(label)
        if check is not None:
            verdict = "yes" if check.supported else "NO"
            line += f"\n          steady-state error within psi_inf on every joint: {verdict}"
        print(line)
    for c in res.claims:
        print(f"[{'supported' if c.supported else 'NOT supported'}] {c.claim}")
    print(f"results written to {res.out}")
    return 0 if res.all_ok else 1


def _bench(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .bench import format_table, run_bench

    folder = Path(args.out)
    if folder.suffix == ".json":
        raise ValueError(f"--out names a folder (bench.json is written inside it), got {args.out}")
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / "bench.json"
    res = run_bench(steps=args.steps, nsim=args.nsim, sweep_seconds=args.sweep_seconds,
                    repeats=args.repeats, out=out)
    print(format_table(res))
    print(f"written to {out}")
    if args.sweep:
        from .sweep.bench import bench_sweep, format_sweep_rows

        out = folder / "bench_sweep.json"
        sres = bench_sweep(samples=args.nsim, seconds=args.sweep_horizon, dask=True, workers=2, out=out)
        print(format_sweep_rows(sres))
        print(f"written to {out}")
    return 0


def _controllers(args: argparse.Namespace) -> int:
    from . import controller_summaries

    for name, summary in controller_summaries():
        print(f"{name:16s} {summary}")
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    if list(sys.argv[1:] if argv is None else argv)[:1] == ["render"]:
        from .gl import select_gl_backend  # before anything imports mujoco (MuJoCo reads MUJOCO_GL once)

        select_gl_backend()

    parser = argparse.ArgumentParser(prog="python -m prescribed", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("reproduce", help="run the paper's ITSMC vs PP-ITSMC comparison")
    p.add_argument("--config", default=None, help="experiment TOML file, or a shipped one by name (default: the shipped paper)")
    p.add_argument("--out", default="results/paper", help="output folder (default results/paper)")
    p.add_argument("--overwrite", action="store_true", help="replace results already in --out")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.add_argument("--loop", choices=["instep", "python"], default="instep",
                   help="controller inside MuJoCo's step (default) or the Python-driven reference loop")
    p.set_defaults(func=_reproduce)

    p = sub.add_parser(
        "run", help="any experiment on any arm ([model] robot or mjcf, [loop], [design]; docs/arms.md)",
        description="Run the controllers of an experiment file (ITSMC, PP-ITSMC and every other "
                    "controller table) on the arm it names ([model] robot = panda, iiwa, ur5e or "
                    "arm3dof, or [model] mjcf = a path relative to the file), along its [reference], "
                    "in its true [loop], each told what [design] states, and write the same CSVs, "
                    "metrics, figures and README as reproduce into --out.")
    p.add_argument("config", help="experiment: a TOML file or a shipped name (listed below)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace results already in --out")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.add_argument("--loop", choices=["instep", "python"], default="instep",
                   help="controller inside MuJoCo's step (default) or the Python-driven reference loop")
    p.add_argument("--duration", type=float, default=None, help="override run.duration, s (short checks)")
    p.set_defaults(func=_run)

    p = sub.add_parser("bench", help="cost of the controlled step against MuJoCo's own")
    p.add_argument("--steps", type=int, default=20000, help="steps per single episode (default 20000 = 20 s)")
    p.add_argument("--nsim", type=int, default=1024, help="simulations in the sweep rows (default 1024)")
    p.add_argument("--sweep-seconds", type=float, default=2.0, help="horizon of the sweep rows, s (default 2)")
    p.add_argument("--repeats", type=int, default=3, help="best of this many runs (default 3)")
    p.add_argument("--out", default="prescribed-bench", metavar="DIR",
                   help="folder for bench.json (and bench_sweep.json), created if needed "
                        "(default ./prescribed-bench; make bench writes results/)")
    p.add_argument("--sweep", action="store_true",
                   help="also the whole-sweep rows (sampling, plant building and writing included; "
                        "batched and on a Dask LocalCluster of 2 workers, extra cluster), "
                        "into DIR/bench_sweep.json")
    p.add_argument("--sweep-horizon", type=float, default=20.0, help="episode length of the whole-sweep rows, s")
    p.set_defaults(func=_bench)

    p = sub.add_parser("controllers", help="list the registered controllers (the names configs use)",
                       description="List the registered controllers: the names of their [name] tables in "
                                   "experiment files, of sweeps' controller lists and of Controller(name, arm).")
    p.set_defaults(func=_controllers)

    from .sweep.cli import add_sweep_parser

    add_sweep_parser(sub)

    from .compare import add_compare_parser

    add_compare_parser(sub)

    from .sweep.tuning import add_tune_parser

    add_tune_parser(sub)

    from . import cli_watch

    cli_watch.add_parsers(sub)  # render, view
    cli_watch.describe(parser, sub)  # plain-text help for every command

    _list_shipped(sub)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ValueError as exc:  # every prescribed error is a ValueError subclass
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # Result folders are staged and swapped in whole: nothing half-written is left.
        # A sweep keeps the shards it finished (for --resume) and, under
        # --overwrite, has put the previous sweep back (sweep/runner.py).
        print("interrupted: the unfinished run wrote no results (a sweep keeps its finished shards for --resume, "
              "or under --overwrite puts the previous sweep back)",
              file=sys.stderr)
        return 130


#: The commands that take an experiment or a sweep by name.
_TAKES_EXPERIMENT = ("reproduce", "run", "compare", "sweep", "render", "view")


def _list_shipped(sub: argparse._SubParsersAction) -> None:
    """Ends the --help of every command that takes an experiment or a sweep
    with the shipped ones, by name."""
    from .resources import shipped_by_kind

    experiments, sweeps = shipped_by_kind()
    text = (f"shipped experiments: {', '.join(experiments)}\n"
            f"shipped sweeps: {', '.join(sweeps)}")
    for name, p in sub.choices.items():
        if name in _TAKES_EXPERIMENT:
            p.epilog = (p.epilog + "\n\n" if p.epilog else "") + text
            if p.formatter_class is argparse.HelpFormatter:
                p.formatter_class = argparse.RawDescriptionHelpFormatter


if __name__ == "__main__":
    sys.exit(main())
