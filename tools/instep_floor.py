"""The floor of the in-step ratio (issue #21): how much of the native closed
loop's cost over bare ``mj_step`` each layer is, timed, not counted.

    python tools/instep_floor.py [--steps 20000] [--rounds 15] [--out FILE.json]
    python tools/instep_floor.py --combine RUN.json [RUN.json ...] --out FILE.json

Builds this checkout's extension with the ``instep-floor`` feature
(``src/mujoco/floor.rs``; ``maturin build --profile release``, the release
wheel's settings) into ``target/instep-floor/``, installs it alone into
``target/instep-floor/site`` and times, in that process, ``mujoco.batch``
stepping one simulation of ``python -m prescribed bench``'s case (the
paper's 3-joint arm at mass x1.3, PP-ITSMC, friction and disturbance,
reference and disturbance tabulated, 1 ms) with each callback:

- ``bare``: no callback (the bench's ``bare native`` row);
- ``empty``: the callback's checks and the copy of q, q';
- ``plant``: and the plant's friction and disturbance;
- ``law``: and the reference and the controller's step (the law and its
  nominal model; no sensing, hold or actuator model);
- ``loop``: ``ClosedLoop::step`` whole, without the in-step layer (state
  in userdata, online metrics);
- ``state``: the real callback without its online metrics;
- ``full``: the real callback (the bench's ``native closed loop`` row);
- ``free_rnea``: the real callback with the nominal model's RNEA torques
  replayed from a recording (``src/model/tap.rs``; the ``record_rnea``
  episode run once before the rounds), not computed: the step with an RNEA
  that cost nothing but a copy, the bound for any faster inverse dynamics;
- ``closed_form``: the real callback with the elbow arm's closed-form
  inverse dynamics (``src/model/elbow.rs``) in the RNEA's place. It rounds
  differently, so it ends in another state: the run writes how far its
  final qpos and qvel are from ``full``'s.

Each round runs every mode for a whole episode of ``--steps`` steps, the
order reversed every other round; a mode's ratio is the median over rounds
of its time over the same round's bare time (and the ratio of the minima).
``law``, ``loop``, ``state``, ``full``, ``record_rnea`` and ``free_rnea`` must end in the
same qpos and qvel bit for bit (the same torques), and every mode must run its callback at every step;
the run stops otherwise. Writes the JSON to ``--out`` (atomically) and
prints the table. ``--combine`` reads several such runs and writes, per
mode, each run's paired median ratio, their median, and what each mode
adds over the one before by those medians. Nothing here is run by the test suite (speed is never
asserted in tests); the summary is tested in
``tests/python/test_instep_floor.py``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / "target" / "instep-floor"
#: The modes in the order of the layers each adds.
MODES = ("bare", "empty", "plant", "law", "loop", "state", "full", "free_rnea", "closed_form")
#: The modes whose callback computes the same torques.
SAME_TORQUES = ("law", "loop", "state", "full", "record_rnea", "free_rnea")


def summarise(times: dict[str, list[float]], steps: int) -> dict:
    """Per mode: µs per step (minimum, median), the ratio of its minimum to
    bare's, the median and quartiles of its per-round ratio to bare, and what
    it adds over the mode before it (by the paired medians)."""
    bare = times["bare"]
    if any(len(v) != len(bare) for v in times.values()):
        raise ValueError("every mode needs one time per round")
    out: dict = {}
    prev = None
    for mode in MODES:
        if mode not in times:
            continue
        v = times[mode]
        ratios = [x / b for x, b in zip(v, bare)]
        q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else [ratios[0]] * 3
        row = {
            "us_per_step_min": min(v) / steps * 1e6,
            "us_per_step_median": statistics.median(v) / steps * 1e6,
            "ratio_of_minima": min(v) / min(bare),
            "ratio_median": statistics.median(ratios),
            "ratio_quartiles": [q[0], q[2]],
        }
        if prev is not None:
            row["adds_over_" + prev] = row["ratio_median"] - out[prev]["ratio_median"]
        out[mode] = row
        prev = mode
    return out


def combine(runs: list[dict], names: list[str]) -> dict:
    """Per mode: every run's paired median ratio, their median, the median
    of the runs' median µs per step, and what it adds over the mode before
    it by those medians."""
    modes = [m for m in MODES if all(m in r["modes"] for r in runs)]
    out: dict = {}
    prev = None
    for mode in modes:
        each = [r["modes"][mode]["ratio_median"] for r in runs]
        us = [r["modes"][mode]["us_per_step_median"] for r in runs]
        row: dict = {"ratio_median_per_run": each, "ratio_median_of_runs": statistics.median(each),
                     "us_per_step_median_of_runs": statistics.median(us)}
        if prev is not None:
            row["adds_over_" + prev] = row["ratio_median_of_runs"] - out[prev]["ratio_median_of_runs"]
            row["adds_us_over_" + prev] = (row["us_per_step_median_of_runs"]
                                           - out[prev]["us_per_step_median_of_runs"])
        out[mode] = row
        prev = mode
    return {
        "what": "the in-step ratio's floor over several runs of tools/instep_floor.py: each run's paired median "
                "ratio to bare mj_step per mode, and their median",
        "runs": names,
        "mujoco": sorted({r["mujoco"] for r in runs}),
        "steps": sorted({r["steps"] for r in runs}),
        "rounds": sorted({r["rounds"] for r in runs}),
        "modes": out,
    }


def _write(result: dict, out: Path) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, delete=False, suffix=".tmp") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    os.replace(f.name, out)


def build() -> Path:
    """This checkout's extension with the floor modes, installed alone; its folder."""
    wheel_dir, site = WORK / "wheel", WORK / "site"
    for p in wheel_dir.glob("*.whl"):
        p.unlink()
    env = dict(os.environ, CARGO_TARGET_DIR=str(WORK / "target"))
    print("building the instep-floor extension ...", file=sys.stderr, flush=True)
    subprocess.run([sys.executable, "-m", "maturin", "build", "--profile", "release", "--features",
                    "python,instep-floor", "--interpreter", sys.executable, "--out", str(wheel_dir), "--quiet"],
                   cwd=ROOT, env=env, check=True)
    wheels = list(wheel_dir.glob("*.whl"))
    if len(wheels) != 1:
        raise SystemExit(f"expected one wheel in {wheel_dir}, found {len(wheels)}")
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--upgrade", "--target",
                    str(site), str(wheels[0])], check=True)
    return site


def measure(steps: int, rounds: int) -> dict:
    """Times every mode (run in the process that loaded the floor build)."""
    import mujoco
    import mujoco.batch as mjbatch
    import numpy as np

    import prescribed
    from prescribed._core import Arm, ClosedLoop, ExperimentConfig
    from prescribed.bench import check_controlled_throughout
    from prescribed.instep import InStep, layout, userdata_size
    from prescribed.mjcf import PlantParams
    from prescribed.plant import build_plant_model

    if Path(prescribed.__file__).resolve().parents[1] != (WORK / "site").resolve():
        raise SystemExit(f"prescribed was imported from {prescribed.__file__}, not the floor build")
    cfg, arm = ExperimentConfig.default(), Arm.default()
    n = arm.dof
    reference = cfg.trajectory(arm).tabulated(0.001, steps)
    effects = cfg.plant_effects(n).tabulated(0.001, steps)
    pp = cfg.pp_itsmc(arm)
    model = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(n))
    q0 = reference.reference(0.0)[0] + np.array([0.2, -0.1, 0.15])
    loop = ClosedLoop(pp, reference, effects)
    header = layout(n)["header"]
    b = mjbatch.Batch(model, 1, nthread=1)

    finals: dict[str, np.ndarray] = {}

    def digest() -> str:
        state = np.concatenate([np.asarray(b.bind("qpos")).ravel(), np.asarray(b.bind("qvel")).ravel()])
        h = hashlib.sha256(np.asarray(b.bind("qpos")).tobytes()
                           + np.asarray(b.bind("qvel")).tobytes()).hexdigest()
        finals.setdefault(h, state.copy())
        return h

    def one(mode: str) -> tuple[float, str]:
        if mode == "bare":
            b.reset(stage=0)
            b.bind("qpos")[:] = q0
            t0 = time.perf_counter()
            b.step(nstep=steps)
            return time.perf_counter() - t0, digest()
        os.environ["PRESCRIBED_FLOOR"] = "" if mode == "full" else mode
        with InStep([loop], pp, 2.0, signals=False) as ins:
            ud0 = ins.initial_userdata([0])
            b.reset(stage=0)
            b.bind("qpos")[:] = q0
            b.bind("userdata")[:, : ud0.shape[1]] = ud0
            t0 = time.perf_counter()
            b.step(nstep=steps)
            elapsed = time.perf_counter() - t0
            ins.check()
        check_controlled_throughout(np.asarray(b.bind("userdata")), header, steps)
        return elapsed, digest()

    times: dict[str, list[float]] = {m: [] for m in MODES}
    digests: dict[str, str] = {"record_rnea": one("record_rnea")[1]}
    for r in range(rounds):
        for mode in (MODES if r % 2 == 0 else MODES[::-1]):
            el, h = one(mode)
            times[mode].append(el)
            if digests.setdefault(mode, h) != h:
                raise SystemExit(f"mode {mode}: the final state changed from round to round")
        print(f"round {r + 1}/{rounds}", file=sys.stderr, flush=True)
    if len({digests[m] for m in SAME_TORQUES}) != 1:
        raise SystemExit(f"the modes {SAME_TORQUES} ended in different states: {digests}")
    full = finals[digests["full"]]
    apart = {m: float(np.max(np.abs(finals[h] - full))) for m, h in digests.items() if m not in ("bare", "empty", "plant")}
    return {
        "what": "the in-step ratio's floor: mujoco.batch of one simulation (python -m prescribed bench's case), "
                "whole episodes with callbacks that do less (src/mujoco/floor.rs), interleaved rounds",
        "command": "python tools/instep_floor.py " + " ".join(sys.argv[2:]),
        "steps": steps,
        "rounds": rounds,
        "mujoco": mujoco.__version__,
        "machine": {"cpus": os.cpu_count(), "uname": " ".join(os.uname())},
        "final_state_sha256": digests,
        "final_state_max_abs_diff_from_full": apart,
        "modes": summarise(times, steps),
        "seconds": times,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--out", help="the JSON file (default: target/instep-floor/floor.json)")
    ap.add_argument("--combine", nargs="+", metavar="RUN.json", help="summarise runs already written")
    ap.add_argument("--measure", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.combine:
        if not args.out:
            ap.error("--combine needs --out")
        result = combine([json.loads(Path(p).read_text()) for p in args.combine],
                         [Path(p).name for p in args.combine])
        _write(result, Path(args.out))
        for mode, row in result["modes"].items():
            runs = ", ".join(f"{x:.3f}" for x in row["ratio_median_per_run"])
            print(f"{mode:6s} {row['ratio_median_of_runs']:.3f}  ({runs})")
        return 0
    if args.steps < 1 or args.rounds < 1:
        ap.error("--steps and --rounds must be >= 1")
    if args.measure:
        json.dump(measure(args.steps, args.rounds), sys.stdout)
        return 0
    site = build()
    env = dict(os.environ, PYTHONPATH=str(site))
    env.pop("PRESCRIBED_FLOOR", None)
    got = subprocess.run([sys.executable, __file__, "--measure", "--steps", str(args.steps),
                          "--rounds", str(args.rounds)], env=env, check=True, stdout=subprocess.PIPE, text=True)
    result = json.loads(got.stdout)
    result["command"] = "python tools/instep_floor.py " + " ".join(sys.argv[1:])
    out = Path(args.out) if args.out else WORK / "floor.json"
    _write(result, out)
    for mode, row in result["modes"].items():
        print(f"{mode:6s} {row['us_per_step_min']:7.3f} us (min)  ratio {row['ratio_median']:.3f} "
              f"[{row['ratio_quartiles'][0]:.3f}, {row['ratio_quartiles'][1]:.3f}]  "
              f"of minima {row['ratio_of_minima']:.3f}")
    print(f"written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
