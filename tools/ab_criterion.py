"""Criterion A/B of two commits, the way issue #21's speed criteria are read
(docs/speed.md): each commit's ``controller_step`` and ``baseline_step``
bench binaries, run in interleaved rounds on the same machine, and
optionally each controller's step counted in instructions by callgrind.

    python tools/ab_criterion.py BEFORE AFTER [--rounds 5] [--filter REGEX]
        [--callgrind] [--features F] [--after-features F]
        [--after-env VAR=VALUE] [--work DIR] [--out FILE.json]

Each commit is checked out into ``DIR/src-<sha>`` (``git worktree add
--detach``) and its benches are built there into ``DIR/target-<sha>``
(``cargo bench --no-run``, the release profile: fat LTO); a commit already
built is reused. Then ``--rounds`` rounds run every bench binary of both
builds once each, the order of the builds alternating from round to round
(``--bench --warm-up-time 1 --measurement-time 2 --noplot``, criterion's
files under ``DIR/criterion/``). A row per bench gives criterion's median
of each round for both builds, their minima and medians over the rounds,
and the ratios after/before: on a shared machine the minimum over rounds is
the figure to read, and differences inside the spread of one build's
rounds are noise.

With ``--callgrind`` each controller bench (one that calls
``Controller::torque_into``) also runs once per build under ``valgrind
--tool=callgrind`` (``--profile-time 1``): the inclusive instructions of
``torque_into`` per call, less what the binary's set-up spends in it (a run
that matches no bench). Instruction counts do not depend on the machine's
load; they are not time either (docs/speed.md, "The caches, simulated").

``--features`` builds both with those cargo features (``--after-features``
the after build with others); ``--after-env`` sets a variable for the after
build's runs only, so ``HEAD HEAD --features
python,instep-floor --after-env PRESCRIBED_FLOOR=closed_form`` times one
binary with the elbow arm's closed form in the RNEA's place against itself
without (``benches/controller_step.rs``; docs/speed.md, "A closed form").

Writes the JSON to ``--out`` (atomically) and prints the table. Nothing here
is run by the test suite (speed is never asserted in tests); the parsing is
tested in ``tests/python/test_ab_criterion.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BINARIES = ("controller_step", "baseline_step")
CRITERION_ARGS = ["--warm-up-time", "1", "--measurement-time", "2", "--noplot"]
#: A callgrind line of ``callgrind_annotate --inclusive=yes --tree=calling``
#: for a call into ``Controller::torque_into`` (its inclusive Ir and calls).
TORQUE_INTO = re.compile(
    r"^\s*([\d,]+) \([ \d.%]+\)  >   .*prescribed::control::Controller>?::torque_into \(([\d,]+)x\)")


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, check=True, text=True, **kw)


def resolve(rev: str) -> str:
    """The full commit hash of ``rev``."""
    return _run(["git", "-C", str(ROOT), "rev-parse", "--verify", f"{rev}^{{commit}}"],
                capture_output=True).stdout.strip()


def build(sha: str, work: Path, features: str = "") -> dict[str, Path]:
    """The bench binaries of commit ``sha`` (with cargo ``features``), built in
    its own worktree and target folder."""
    src = work / f"src-{sha[:12]}"
    if not src.exists():
        _run(["git", "-C", str(ROOT), "worktree", "prune"], capture_output=True)
        _run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(src), sha], capture_output=True)
    tag = f"-{features.replace(',', '-')}" if features else ""
    env = dict(os.environ, CARGO_TARGET_DIR=str(work / f"target-{sha[:12]}{tag}"))
    cmd = ["cargo", "bench", "--no-run", "--message-format=json"]
    if features:
        cmd += ["--features", features]
    for b in BINARIES:
        cmd += ["--bench", b]
    print(f"building {sha[:12]} ...", file=sys.stderr, flush=True)
    out = _run(cmd, cwd=src, env=env, capture_output=True).stdout
    return executables(out)


def executables(cargo_json: str) -> dict[str, Path]:
    """The bench executables named in cargo's ``--message-format=json`` output."""
    found: dict[str, Path] = {}
    for line in cargo_json.splitlines():
        try:
            msg = json.loads(line)
        except json.JSONDecodeError:
            continue
        target = msg.get("target") or {}
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") and "bench" in target.get("kind", []):
            found[target["name"]] = Path(msg["executable"])
    missing = [b for b in BINARIES if b not in found]
    if missing:
        raise SystemExit(f"cargo built no executable for {missing}")
    return found


def criterion_medians(home: Path) -> dict[str, float]:
    """Criterion's median (ns) of every bench under ``home`` (its ``CRITERION_HOME``)."""
    out = {}
    for est in sorted(home.glob("*/new/estimates.json")):
        out[est.parent.parent.name] = float(json.loads(est.read_text())["median"]["point_estimate"])
    return out


def rows(rounds: dict[str, list[dict[str, dict[str, float]]]]) -> list[dict]:
    """One row per (binary, bench): ``rounds[build]`` is that build's list of
    rounds, each ``{binary: {bench: ns}}``."""
    keys = sorted({(b, n) for r in rounds["before"] + rounds["after"] for b, d in r.items() for n in d})
    table = []
    for b, n in keys:
        before = [r[b][n] for r in rounds["before"] if n in r.get(b, {})]
        after = [r[b][n] for r in rounds["after"] if n in r.get(b, {})]
        row: dict = {"binary": b, "bench": n, "before_ns": before, "after_ns": after}
        if before and after:
            row.update({
                "before_min_ns": min(before), "after_min_ns": min(after),
                "after_over_before_min": min(after) / min(before),
                "before_median_ns": statistics.median(before), "after_median_ns": statistics.median(after),
                "after_over_before_median": statistics.median(after) / statistics.median(before),
            })
        table.append(row)
    return table


def torque_into_cost(annotated: str) -> tuple[int, int]:
    """(inclusive instructions, calls) of ``Controller::torque_into`` in a
    ``callgrind_annotate --inclusive=yes --tree=calling`` listing."""
    ir = calls = 0
    for line in annotated.splitlines():
        m = TORQUE_INTO.match(line)
        if m:
            ir += int(m.group(1).replace(",", ""))
            calls += int(m.group(2).replace(",", ""))
    return ir, calls


def callgrind_per_call(exe: Path, bench: str, out_dir: Path, baseline: tuple[int, int] | None) -> tuple[int, int]:
    """(instructions, calls) of ``torque_into`` in a callgrind run of ``bench``
    (``^bench$``; ``None`` for the set-up run matching nothing), less ``baseline``."""
    name = bench or "none"
    out = out_dir / f"{exe.name}-{name}.callgrind"
    filt = f"^{bench}$" if bench else "^no_such_bench$"
    _run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(exe), "--bench", filt,
          "--profile-time", "1"], capture_output=True, cwd=ROOT)
    text = _run(["callgrind_annotate", "--inclusive=yes", "--tree=calling", str(out)], capture_output=True).stdout
    ir, calls = torque_into_cost(text)
    if baseline is not None:
        ir, calls = ir - baseline[0], calls - baseline[1]
    return ir, calls


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--filter", default="", help="run only the benches matching this regex (criterion's filter)")
    ap.add_argument("--callgrind", action="store_true", help="also count each controller step's instructions")
    ap.add_argument("--features", default="", help="cargo features of both builds")
    ap.add_argument("--after-features", help="cargo features of the after build (default: --features)")
    ap.add_argument("--after-env", action="append", default=[], metavar="VAR=VALUE",
                    help="an environment variable of the after build's runs only (repeatable)")
    ap.add_argument("--work", default=str(ROOT / "target" / "ab"), help="worktrees, builds and criterion files")
    ap.add_argument("--out", help="the JSON file (default: WORK/ab-<before>-<after>.json)")
    args = ap.parse_args()
    if args.rounds < 1:
        ap.error("--rounds must be >= 1")
    after_env = {}
    for item in args.after_env:
        var, eq, value = item.partition("=")
        if not eq or not var:
            ap.error(f"--after-env takes VAR=VALUE, not {item!r}")
        after_env[var] = value
    work = Path(args.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    shas = {"before": resolve(args.before), "after": resolve(args.after)}
    features = {"before": args.features,
                "after": args.features if args.after_features is None else args.after_features}
    exes = {w: build(sha, work, features[w]) for w, sha in shas.items()}
    run_id = f"{shas['before'][:12]}-{shas['after'][:12]}"
    rounds: dict[str, list] = {"before": [], "after": []}
    for k in range(args.rounds):
        order = ("before", "after") if k % 2 == 0 else ("after", "before")
        for w in order:
            got = {}
            for b in BINARIES:
                home = work / "criterion" / run_id / f"r{k + 1}-{w}-{b}"
                env = dict(os.environ, CRITERION_HOME=str(home), **(after_env if w == "after" else {}))
                cmd = [str(exes[w][b]), "--bench", *CRITERION_ARGS]
                if args.filter:
                    cmd.insert(2, args.filter)
                _run(cmd, env=env, cwd=ROOT, capture_output=True)
                got[b] = criterion_medians(home)
            rounds[w].append(got)
        print(f"round {k + 1}/{args.rounds} done", file=sys.stderr, flush=True)
    result: dict = {
        "what": f"criterion A/B: controller_step and baseline_step bench binaries of {shas['before'][:12]} (before) "
                f"and {shas['after'][:12]} (after), {args.rounds} interleaved rounds (order alternating)"
                + "".join(f", {w} built with features {f}" for w, f in features.items() if f)
                + (f", the after runs with {after_env}" if after_env else ""),
        "command": "python tools/ab_criterion.py " + " ".join(sys.argv[1:]),
        "commits": shas,
        "features": features,
        "after_env": after_env,
        "criterion_args": CRITERION_ARGS,
        "units": "ns, criterion's median per call in each round; the minimum over rounds is the figure to read "
                 "on a shared machine",
        "machine": {"cpus": os.cpu_count(), "uname": " ".join(os.uname())},
        "rows": rows(rounds),
    }
    if args.callgrind:
        cg_dir = work / "callgrind" / run_id
        cg_dir.mkdir(parents=True, exist_ok=True)
        counts: dict[str, dict] = {}
        for w in ("before", "after"):
            for b in BINARIES:
                exe = exes[w][b]
                listed = _run([str(exe), "--bench", "--list"], capture_output=True, cwd=ROOT).stdout
                names = [ln.split(":")[0] for ln in listed.splitlines() if ln.endswith(": benchmark")]
                names = [n for n in names if not args.filter or re.search(args.filter, n)]
                base = callgrind_per_call(exe, "", cg_dir, None)
                for n in names:
                    ir, calls = callgrind_per_call(exe, n, cg_dir, base)
                    if calls > 0:
                        counts.setdefault(f"{b}/{n}", {})[w] = {"instructions": ir, "calls": calls,
                                                                 "per_call": round(ir / calls, 1)}
                print(f"callgrind {w} {b} done", file=sys.stderr, flush=True)
        for v in counts.values():
            if "before" in v and "after" in v:
                v["after_over_before"] = round(v["after"]["per_call"] / v["before"]["per_call"], 3)
        result["instructions_per_step"] = counts
    out = Path(args.out) if args.out else work / f"ab-{run_id}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, delete=False, suffix=".tmp") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    os.replace(f.name, out)
    for r in result["rows"]:
        if "after_over_before_min" in r:
            print(f"{r['binary'] + '/' + r['bench']:48s} min {r['before_min_ns']:9.1f} -> {r['after_min_ns']:9.1f}"
                  f" ({r['after_over_before_min']:.3f})   rounds {min(r['before_ns']):.0f}-{max(r['before_ns']):.0f}"
                  f" / {min(r['after_ns']):.0f}-{max(r['after_ns']):.0f}")
    for k, v in result.get("instructions_per_step", {}).items():
        if "after_over_before" in v:
            print(f"{k:48s} instructions {v['before']['per_call']:9.1f} -> {v['after']['per_call']:9.1f}"
                  f" ({v['after_over_before']:.3f})")
    print(f"written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
