"""Instruction counts of the in-step closed loop against bare ``mj_step``
(issue #21, "The in-step ratio"), measured with callgrind, not the clock.

    python tools/instep_profile.py run --mode bare|closed [--steps N]
    python tools/instep_profile.py profile [--steps N] [--out FILE.json]
    python tools/instep_profile.py analyse FILE --core SO [--event Ir|Bcm|I1mr|...]

``run`` reproduces two rows of ``python -m prescribed bench``
(py/prescribed/bench.py): ``bare native`` (``mujoco.batch.Batch`` of one
simulation, one thread, ``b.step(nstep=N)``) and ``native closed loop``
(the same batch with PP-ITSMC inside ``mj_step`` as ``mjcb_control``:
``InStep([loop], pp_ctrl, 2.0, signals=False)``, the paper's friction and
disturbance, reference and disturbance tabulated on the time grid), same
model (``PlantParams(mass_scale=1.3)``, 1 ms, ``nuserdata`` of the in-step
layout), same initial state. It prints a SHA-256 of the final qpos, qvel,
ctrl, qfrc_applied and userdata: equal digests before and after a change of
the Rust code mean the same numbers bit for bit over the N steps.

``profile`` runs ``run`` under ``valgrind --tool=callgrind`` in both modes
(``--dump-instr=yes``) and splits the instructions per step: the batch's
step, ``mj_step``, the callback ``control_callback`` and, inside it, the
parts of the control step, attributed by the source function each
instruction was inlined from (``addr2line -i`` on the extension, which the
release profile builds with ``debug = 1``); calls out of the extension
(libm's ``pow``, ``log``, ``exp``, ``sincos``, ``memcpy``) are charged to the
part whose code made them. The stepping alone is counted: each mode is run
twice, with N and 2N steps, and the difference is taken (start-up, imports
and installation cancel).

``analyse`` splits one callgrind file of a ``run --mode closed`` the same
way, in any event the file has: ``--event I1mr`` (or ``D1mr``, ``D1mw``)
for a run under ``--cache-sim=yes``, ``--event Bcm`` for one under
``--branch-sim=yes`` (docs/speed.md, "The caches, simulated").
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------- workload


def run(mode: str, steps: int) -> str:
    import mujoco
    import mujoco.batch as mjbatch
    import numpy as np

    from prescribed._core import Arm, ClosedLoop, ExperimentConfig
    from prescribed.instep import InStep, userdata_size
    from prescribed.mjcf import PlantParams
    from prescribed.plant import build_plant_model

    # As bench.py's run_bench (steps = 20000, sweep_seconds = 2).
    cfg = ExperimentConfig.default()
    arm = Arm.default()
    n = arm.dof
    # bench.py's grid for its 20000 steps (one grid for every N, so that
    # the tabulation's cost cancels in the N / 2N difference).
    grid_steps = max(steps, 20000)
    reference = cfg.trajectory(arm).tabulated(0.001, grid_steps)
    effects = cfg.plant_effects(n).tabulated(0.001, grid_steps)
    pp_ctrl = cfg.pp_itsmc(arm)
    nud = userdata_size(n)
    model = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=nud)
    q_ref0, _, _ = reference.reference(0.0)
    q0 = q_ref0 + np.array([0.2, -0.1, 0.15])
    b1 = mjbatch.Batch(model, 1, nthread=1)
    if mode == "bare":
        b1.reset(stage=0)
        b1.bind("qpos")[:] = q0
        b1.step(nstep=steps)
    elif mode == "closed":
        loop = ClosedLoop(pp_ctrl, reference, effects)
        with InStep([loop], pp_ctrl, 2.0, signals=False) as ins:
            ud0 = ins.initial_userdata([0])
            b1.reset(stage=0)
            b1.bind("qpos")[:] = q0
            b1.bind("userdata")[:, : ud0.shape[1]] = ud0
            b1.step(nstep=steps)
            ins.check()
    else:
        raise SystemExit(f"unknown mode {mode!r}")
    h = hashlib.sha256()
    for name in ("qpos", "qvel", "ctrl", "qfrc_applied", "userdata", "time"):
        h.update(np.ascontiguousarray(b1.bind(name)).tobytes())
    return h.hexdigest()


# ---------------------------------------------------------------- callgrind output


def _parse(path: Path, event: str = "Ir") -> dict:
    """Self cost per (object, function, instruction address) and the calls
    (caller object, function, call address) -> (callee object, function,
    inclusive cost) of a callgrind file written with --dump-instr=yes, in
    ``event`` (``Ir``, or with ``--branch-sim=yes`` also ``Bc``, ``Bcm``,
    ``Bi``, ``Bim``)."""
    names: dict[str, dict[str, str]] = {"ob": {}, "fl": {}, "fn": {}}

    def name(kind: str, rest: str) -> str:
        m = re.match(r"\((\d+)\)(?: (.*))?$", rest)
        if not m:
            return rest
        if m.group(2) is not None:
            names[kind][m.group(1)] = m.group(2)
        return names[kind][m.group(1)]

    selfcost: dict[tuple, int] = defaultdict(int)
    calls: list[tuple] = []
    ob = fn = cob = cfn = None
    last_addr = 0
    pending_call = False
    total = None
    column = 2  # the event's column: after the positions (instr line)
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                continue
            if line.startswith("events:"):
                names_ = line.split()[1:]
                if event not in names_:
                    raise SystemExit(f"{path}: no event {event!r} (it has {names_})")
                column = 2 + names_.index(event)
                continue
            c = line[0]
            if c.isdigit() or c in "+-*":
                parts = line.split()
                a = parts[0]
                if a == "*":
                    addr = last_addr
                elif a[0] in "+-":
                    addr = last_addr + int(a)  # relative: decimal
                else:
                    addr = int(a, 16)
                last_addr = addr
                # parts[1] is the line (positions: instr line), then Ir
                ir = int(parts[column]) if len(parts) > column else 0
                if pending_call:
                    calls.append(((ob, fn, addr), (cob or ob, cfn), ir))
                    pending_call = False
                    cob = None
                else:
                    selfcost[(ob, fn, addr)] += ir
                continue
            if line.startswith(("summary:", "totals:")):
                total = int(line.split()[1 + column - 2])
                continue
            key, _, rest = line.partition("=")
            if key == "ob":
                ob = name("ob", rest)
            elif key == "fn":
                fn = name("fn", rest)
            elif key in ("fl", "fi", "fe"):
                name("fl", rest)
            elif key == "cob":
                cob = name("ob", rest)
            elif key == "cfn":
                cfn = name("fn", rest)
            elif key == "cfi" or key == "cfl":
                name("fl", rest)
            elif key == "calls":
                pending_call = True
    return {"self": selfcost, "calls": calls, "total": total}


def _inclusive(data: dict) -> dict:
    """Inclusive cost per (object, function): its self cost plus what its
    call sites report (recursion counted once, as callgrind_annotate)."""
    inc: dict[tuple, int] = defaultdict(int)
    for (ob, fn, _), ir in data["self"].items():
        inc[(ob, fn)] += ir
    for (caller, callee, ir) in data["calls"]:
        if (caller[0], caller[1]) != callee:
            inc[(caller[0], caller[1])] += ir
    return inc


#: Parts of the control step, by the innermost source function (of the
#: inline chain addr2line gives) that matches; first match wins, searched
#: from the innermost frame outwards.
PARTS = [
    ("controller: RNEA (nominal model, rnea_into)", r"rnea_into|link_rotations|rotation::"),
    ("controller: error transformation (transform.rs apply)", r"ErrorTransform.*apply"),
    ("controller: psi(t) (PerformanceFunction decay, eval_decay)", r"PerformanceFunction.*(eval_decay|decay)"),
    ("controller: surface + reaching law (SurfaceStaJoint::call)", r"SurfaceStaJoint|IntegralTerminalSurface|AdaptiveSuperTwisting"),
    ("controller: input checks (StepInputs::check)", r"StepInputs.*check"),
    ("controller: law's command otherwise (pp_itsmc.rs)", r"PpItsmcLaw.*command"),
    ("controller: shell otherwise (step.rs step_into)", r"Shell<.*step_into|control::elapsed|torque_into|AnyController.*step_into"),
    ("plant effects (friction, disturbance)", r"PlantEffects|Disturbance|Friction"),
    ("reference lookup (Tabulated)", r"Tabulated|TimeGrid"),
    ("callback: ClosedLoop/controller state_into", r"state_into"),
    ("callback: restore (held-state compare, set_state)", r"set_state|HeldLoop"),
    ("ClosedLoop::step otherwise (checks, measurement, actuate)", r"ClosedLoop.*step|ClosedLoop.*actuate|VelocityEstimator"),
    ("callback: online::record", r"online::record"),
    ("callback: ClosedLoop/controller state_len", r"state_len"),
    ("callback: step_one otherwise (checks, copies, psi for the metrics)", r"step_one"),
    ("callback: call / thread-local / catch_unwind", r"callback::call|control_callback|thread_local|LocalKey|catch_unwind|panicking"),
]


def _addr2line(so: Path, offsets: list[int]) -> dict[int, list[str]]:
    """Inline chain (innermost first) of each offset in ``so``."""
    out: dict[int, list[str]] = {}
    if not offsets:
        return out
    inp = "\n".join(hex(o) for o in offsets) + "\n"
    # -a prints the address before each chain, so chains are delimited.
    res = subprocess.run(["addr2line", "-a", "-f", "-i", "-C", "-e", str(so)], input=inp,
                         capture_output=True, text=True, check=True)
    cur = None
    lines = res.stdout.splitlines()
    i = 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("0x") and re.fullmatch(r"0x[0-9a-f]+", ln):
            cur = int(ln, 16)
            out[cur] = []
            i += 1
            continue
        # function line then file:line line
        out[cur].append(ln)
        i += 2
    return out


def _part(chain: list[str]) -> str:
    for frame in chain:
        for label, pat in PARTS:
            if re.search(pat, frame):
                return label
    return "other (" + (chain[0] if chain else "?") + ")"


def split(data: dict, core_obj: str, core_base: int, root_fn_pat: str,
          lines: dict | None = None) -> dict[str, int]:
    """The cost under the root function (the callback), per part: every
    instruction of the extension reached from it by the part of its inline
    chain, every call out of the extension by its call site's part
    (inclusive), calls inside the extension followed."""
    inc = _inclusive(data)
    # the extension's functions' self cost by address, their calls by call site
    by_fn_self: dict[tuple, dict[int, int]] = defaultdict(dict)
    for (ob, fn, addr), ir in data["self"].items():
        if ob == core_obj:
            by_fn_self[(ob, fn)][addr] = ir
    by_fn_calls: dict[tuple, list] = defaultdict(list)
    for caller, callee, ir in data["calls"]:
        if caller[0] == core_obj:
            by_fn_calls[(caller[0], caller[1])].append((caller[2], callee, ir))
    roots = [k for k in inc if k[0] == core_obj and re.search(root_fn_pat, k[1] or "")]
    if not roots:
        raise SystemExit(f"no function matching {root_fn_pat!r} in {core_obj}")
    # the functions reached from the roots (their addresses are looked up)
    reached: set[tuple] = set()
    todo = list(roots)
    while todo:
        key = todo.pop()
        if key in reached:
            continue
        reached.add(key)
        todo.extend(c for _, c, _ in by_fn_calls.get(key, []) if c[0] == core_obj)
    addrs = set()
    for k in reached:
        addrs.update(by_fn_self.get(k, {}))
        addrs.update(a for a, _, _ in by_fn_calls.get(k, []))
    chains = _addr2line(Path(core_obj), sorted(a - core_base for a in addrs))
    labels = {a: _part(chains.get(a - core_base, [])) for a in addrs}

    def label_of(addr: int, fallback: str) -> str:
        label = labels.get(addr, "other")
        return fallback if label.startswith("other") and fallback else label

    memo: dict[tuple, dict[str, float]] = {}

    def dist(key: tuple, fallback: str, stack: frozenset) -> dict[str, float]:
        """All of ``key``'s inclusive cost, per part; an out-of-line helper
        (core::ptr::copy, Vec::len) is charged to the part that called it."""
        if (key, fallback) in memo:
            return memo[(key, fallback)]
        out: dict[str, float] = defaultdict(float)
        for addr, ir in by_fn_self.get(key, {}).items():
            out[label_of(addr, fallback)] += ir
            out[("line", addr)] += ir
        for addr, callee, ir in by_fn_calls.get(key, []):
            if callee == key or callee in stack:
                continue
            label = label_of(addr, fallback)
            if callee[0] == core_obj:
                tot = inc.get(callee, 0)
                if tot:
                    for k, v in dist(callee, label, stack | {key}).items():
                        out[k] += v * ir / tot
                continue
            fname = (callee[1] or "?").split("(")[0]
            out[label] += ir
            out[f"  of which calls out: {fname} (from {label.split(' (')[0]})"] += ir
        memo[(key, fallback)] = out
        return out

    parts: dict[str, float] = defaultdict(float)
    for r in roots:
        for k, v in dist(r, "", frozenset()).items():
            if isinstance(k, tuple):
                if lines is not None:
                    ch = chains.get(k[1] - core_base, [])
                    where = ch[0] if ch else "?"
                    lines[(where, hex(k[1]))] = lines.get((where, hex(k[1])), 0) + v
                continue
            parts[k] += v
    return {k: int(round(v)) for k, v in parts.items()}


def _callgrind(mode: str, steps: int, tmp: Path) -> tuple[Path, str, str, int]:
    out = tmp / f"cg.{mode}.{steps}"
    maps = tmp / f"maps.{mode}.{steps}"
    # a fixed hash seed: Python's own instruction counts then repeat run to run
    env = dict(os.environ, INSTEP_PROFILE_MAPS=str(maps), PYTHONHASHSEED="0")
    cmd = ["valgrind", "--tool=callgrind", "--dump-instr=yes", f"--callgrind-out-file={out}",
           sys.executable, __file__, "run", "--mode", mode, "--steps", str(steps)]
    res = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if res.returncode != 0:
        sys.stderr.write(res.stderr[-4000:])
        raise SystemExit(f"callgrind run failed: {mode} {steps}")
    digest = res.stdout.strip().splitlines()[-1]
    core, base = _core_mapping(maps)
    return out, digest, core, base


def _core_mapping(maps: Path) -> tuple[str, int]:
    """The extension's path (from the /proc/self/maps the run wrote) and the
    base to subtract from callgrind's addresses (0: callgrind writes them
    relative to the object, as addr2line reads them)."""
    for ln in maps.read_text().splitlines():
        f = ln.split()
        if len(f) >= 6 and re.search(r"prescribed/_core\.[^/]*\.so$", f[5]):
            return f[5], 0
    raise SystemExit("the extension is not in the maps")


def _fn_total(inc: dict, obj_pat: str, fn_pat: str) -> int:
    return sum(v for (ob, fn), v in inc.items() if re.search(obj_pat, ob or "") and re.fullmatch(fn_pat, fn or ""))


def profile(steps: int, out: str | None, modes: tuple[str, ...] = ("bare", "closed")) -> dict:
    import mujoco

    tmp = Path(tempfile.mkdtemp(prefix="instep_profile."))
    result: dict = {"steps": [steps, 2 * steps], "mujoco": mujoco.__version__}
    per_step: dict[str, dict] = {}
    digests = {}
    for mode in modes:
        runs = [_callgrind(mode, s, tmp) for s in (steps, 2 * steps)]
        digests[mode] = runs[1][1]
        incs = []
        for (path, _, core, base) in runs:
            data = _parse(path)
            inc = _inclusive(data)
            figures = {
                "total (whole process)": data["total"],
                "mj_step": _fn_total(inc, r"mujoco", r"mj_step"),
                "control_callback": _fn_total(inc, r"_core", r".*control_callback.*"),
            }
            if mode == "closed":
                figures.update({f"part: {k}": v for k, v in split(data, core, base, r"control_callback").items()})
            incs.append(figures)
        diff = {k: (incs[1].get(k, 0) - incs[0].get(k, 0)) / steps for k in set(incs[0]) | set(incs[1])}
        per_step[mode] = dict(sorted(diff.items()))
    result["instructions_per_step"] = per_step
    result["digests_2N"] = digests
    if "bare" in per_step and "closed" in per_step:
        bare, closed = per_step["bare"], per_step["closed"]
        result["instruction_ratio_whole_process"] = closed["total (whole process)"] / bare["total (whole process)"]
        result["instruction_ratio_mj_step"] = closed["mj_step"] / bare["mj_step"]
    if "closed" in per_step:
        closed = per_step["closed"]
        result["mj_step_without_callback_closed"] = closed["mj_step"] - closed["control_callback"]
    if out:
        Path(out).write_text(json.dumps(result, indent=1) + "\n")
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--mode", choices=["bare", "closed"], required=True)
    r.add_argument("--steps", type=int, default=20000)
    p = sub.add_parser("profile")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--out")
    p.add_argument("--modes", default="bare,closed", help="bare,closed (default) or one of them")
    a = sub.add_parser("analyse", help="split one callgrind file of a closed-loop run")
    a.add_argument("file")
    a.add_argument("--core", required=True, help="the extension the run loaded")
    a.add_argument("--lines", type=int, default=0, help="also the N costliest source functions")
    a.add_argument("--event", default="Ir",
                   help="the cost to split: Ir (default), or Bc, Bcm, Bi, Bim of a run with --branch-sim=yes")
    args = ap.parse_args()
    if args.cmd == "analyse":
        data = _parse(Path(args.file), args.event)
        inc = _inclusive(data)
        print("total", data["total"], "mj_step", _fn_total(inc, r"mujoco", r"mj_step"),
              "control_callback", _fn_total(inc, r"_core", r".*control_callback.*"))
        lines: dict = {}
        for k, v in sorted(split(data, args.core, 0, r"control_callback", lines).items(), key=lambda kv: -kv[1]):
            print(f"{v:12d}  {k}")
        if args.lines:
            by_fn: dict = defaultdict(float)
            for (where, _), v in lines.items():
                by_fn[where] += v
            print("-- self cost by innermost source function")
            for where, v in sorted(by_fn.items(), key=lambda kv: -kv[1])[: args.lines]:
                print(f"{v:12.0f}  {where}")
        return
    if args.cmd == "run":
        digest = run(args.mode, args.steps)
        maps = os.environ.get("INSTEP_PROFILE_MAPS")
        if maps:
            Path(maps).write_text(Path("/proc/self/maps").read_text())
        print(digest)
    else:
        res = profile(args.steps, args.out, tuple(args.modes.split(",")))
        print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
