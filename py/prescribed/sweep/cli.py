"""``python -m prescribed sweep CONFIG.toml [--out DIR] ...`` (see :func:`add_sweep_parser`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["add_sweep_parser", "sweep_command"]

_EPILOG = """\
examples:
  python -m prescribed sweep sweep_paper            # a shipped configuration, by name
  python -m prescribed sweep my_sweep.toml          # a file (relative paths in it: relative to it)
  python -m prescribed sweep sweep_harsh --samples 256 --out results/sweeps/harsh-256
  python -m prescribed sweep sweep_paper --mode dask --workers 4
  python -m prescribed sweep sweep_paper --scheduler tcp://10.0.0.5:8786
  python -m prescribed sweep sweep_paper --resume          # after a kill
  python -m prescribed sweep sweep_harsh --write-mjcf 17   # sample 17's exact MJCF
"""


def add_sweep_parser(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    p = sub.add_parser(
        "sweep",
        help="stress test: a sweep of perturbed plants and imperfect loops (TOML), batched or on Dask",
        description="Run every sample of a sweep with every controller; write summary.csv, the worst "
        "cases' logs, robustness maps, distributions and a README into --out.",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("config", metavar="CONFIG",
                   help="sweep TOML file, or a shipped one by name (listed below)")
    p.add_argument("--out", default=None, help="output folder (default results/sweeps/<CONFIG stem>)")
    p.add_argument("--mode", choices=["batch", "serial", "dask"], default=None,
                   help="batch: this machine, one batch per shard on every core (default); serial: one "
                   "simulation at a time (reference); dask: shards on Dask (LocalCluster, or --scheduler; "
                   "needs the cluster extra: pip install 'prescribed[cluster]')")
    p.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                   help="an existing Dask scheduler (implies --mode dask)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default min(cores, 4))")
    p.add_argument("--threads", type=int, default=None,
                   help="threads of each shard's batch (default: all cores; per LocalCluster worker cores/workers)")
    p.add_argument("--shard-size", type=int, default=None, help="samples per shard (default: the file's, else 32)")
    p.add_argument("--samples", type=int, default=None, help="override [sweep].samples (e.g. a reduced run)")
    p.add_argument("--duration", type=float, default=None, help="override the episode duration, s")
    p.add_argument("--resume", action="store_true", help="continue a killed sweep in --out, skipping finished shards")
    p.add_argument("--overwrite", action="store_true", help="replace the sweep already in --out (it is kept in OUT/.previous/ until the new one is written, and put back if the run fails)")
    p.add_argument("--write-mjcf", type=int, default=None, metavar="I",
                   help="only write sample I's exact MJCF to OUT/sample-NNNNN.xml (no sweep)")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=sweep_command)
    return p


def sweep_command(args: argparse.Namespace) -> int:
    from .. import io as rio
    from .config import load_sweep_config
    from .plants import sample_mjcf
    from .runner import run_sweep

    over = {}
    if args.samples is not None:
        over["samples"] = args.samples
    if args.duration is not None:
        over["duration"] = args.duration
    if args.shard_size is not None:
        over["shard_size"] = args.shard_size
    from ..resources import find_config

    cfg = load_sweep_config(find_config(args.config), **over)
    for w in cfg.warnings:
        print(f"warning: {w}", file=sys.stderr)
    out = Path(args.out) if args.out else Path("results") / "sweeps" / Path(args.config).stem
    if args.write_mjcf is not None:
        out.mkdir(parents=True, exist_ok=True)
        dest = out / f"sample-{args.write_mjcf:05d}.xml"
        rio.atomic_write_text(dest, sample_mjcf(cfg, args.write_mjcf))
        print(f"sample {args.write_mjcf}: MJCF written to {dest}")
        return 0
    mode = args.mode or ("dask" if args.scheduler else "batch")
    if args.scheduler and mode != "dask":
        print("error: --scheduler needs --mode dask", file=sys.stderr)
        return 2
    res = run_sweep(cfg, out, mode=mode, scheduler=args.scheduler, workers=args.workers, threads=args.threads,
                    resume=args.resume, overwrite=args.overwrite, progress=not args.quiet,
                    figures=not args.no_figures)
    if res.shards_skipped:
        print(f"resumed: {res.shards_skipped} shard(s) already done, {res.shards_run} run now")
    # The per-controller comparison tables the README links to, from summary.csv.
    from .. import io as rio
    from .compare import comparison_markdown

    rio.atomic_write_text(Path(res.out) / "comparison.md", comparison_markdown(Path(res.out), cfg))
    t = res.timing
    print(f"{cfg.samples} samples x {len(cfg.labels)} controllers in {t['total_seconds']:.1f} s "
          f"(stepping {t['step_seconds']:.1f} s, plants {t['build_seconds']:.1f} s)")
    for label, s in res.stats.items():
        print(f"{label:9s} kept the envelope {s['held']}/{s['runs']}  ok={s['ok']} envelope_exit={s['envelope_exit']} "
              f"diverged={s['diverged']}  worst max|e|/psi={s['worst_envelope_ratio']:.3g} "
              f"(sample {s.get('worst_sample')})  median rmse_ss={s['rmse_ss_worst']['median']:.3g} rad")
    if res.expect is not None:
        e = res.expect
        lo, hi = e["wilson_95"]
        print(f"[expect] {e['controller']} {e['criterion']}: {'PASSED' if e['passed'] else 'FAILED'} "
              f"({e['kept']}/{e['runs']}, 95 % Wilson {lo:.3f}-{hi:.3f})")
    print(f"results written to {res.out}")
    return 0
