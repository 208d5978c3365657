"""Measure what the README states about the first ``make test``: its time,
how many tests ran, and the disk it fills, on a fresh clone.

    python tools/measure_first_test.py [--out results/install/first_make_test.json]

Clones the repository's HEAD into a temporary folder, runs ``make test``
there (which creates ``.venv/`` and builds everything), and writes a JSON
file with the wall time, the test counts pytest and cargo reported, the
size of the clone afterwards, the machine's core count and load, and the
commit. The README's figures are checked against this file
(``tests/python/test_docs_numbers.py``). Exits with make's status; the file
is written only after a passing run (atomically).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _size(path: Path) -> int:
    out = subprocess.run(["du", "-sb", str(path)], capture_output=True, text=True, check=True).stdout
    return int(out.split()[0])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "results" / "install" / "first_make_test.json"))
    ap.add_argument("--clone", help="clone into this (new) folder and keep it (default: a temporary one)")
    args = ap.parse_args()
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                            check=True).stdout.strip()
    with tempfile.TemporaryDirectory(prefix="first-make-test-") as tmp:
        clone = Path(args.clone).resolve() if args.clone else Path(tmp) / "clone"
        if clone.exists():
            print(f"{clone} exists; give a new folder", file=sys.stderr)
            return 2
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        load = os.getloadavg()[0]
        start = time.monotonic()
        proc = subprocess.run(["make", "test"], cwd=clone, capture_output=True, text=True)
        seconds = time.monotonic() - start
        log = proc.stdout + proc.stderr
        (Path(tmp) / "make-test.log").write_text(log)
        if proc.returncode != 0:
            sys.stderr.write(log[-5000:])
            print(f"make test failed ({proc.returncode}) after {seconds:.0f} s; nothing written", file=sys.stderr)
            return proc.returncode
        passed = sum(int(m) for m in re.findall(r"(\d+) passed", log))
        skipped = sum(int(m) for m in re.findall(r"(\d+) skipped", log))
        record = {
            "commit": commit,
            "date": time.strftime("%Y-%m-%d", time.gmtime()),
            "seconds": round(seconds),
            "minutes": round(seconds / 60.0, 1),
            "tests_passed": passed,
            "tests_skipped": skipped,
            "disk_bytes": _size(clone),
            "disk_gb": round(_size(clone) / 1e9, 1),
            "cores": os.cpu_count(),
            "load_at_start": round(load, 1),
        }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp_out = out.with_name(f".{out.name}.tmp")
    tmp_out.write_text(json.dumps(record, indent=2) + "\n")
    os.replace(tmp_out, out)
    print(json.dumps(record, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
