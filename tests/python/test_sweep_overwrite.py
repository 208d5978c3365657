"""``sweep --overwrite`` loses nothing: the previous sweep's files are moved
aside into ``OUT/.previous/`` before the new shards run, removed once the
new sweep is complete, and moved back when the new run fails (an exception,
``stop_after``, Ctrl-C), so the folder is then the previous sweep again,
byte for byte. A SIGKILL leaves the new sweep's manifest and shards
(resumable) beside the stash and none of the previous sweep's results in the
folder itself; ``--resume`` completing the sweep removes the stash, and a
second ``--overwrite`` keeps the stash (the last complete sweep) and discards
the killed run's shards."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from prescribed import io as rio
from prescribed.resources import CONFIGS_DIR
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.runner import STASH_DIR, SweepInterrupted, run_sweep

CONFIG = CONFIGS_DIR / "sweep_paper.toml"
FINAL = ("summary.csv", "results.json", "README.md", "config.toml", "experiment.toml")


def sweep(out: Path, *extra: str, env: dict[str, str] | None = None,
          figures: bool = False) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "prescribed", "sweep", str(CONFIG), "--out", str(out), "--quiet",
           "--shard-size", "2", "--duration", "1.0", *([] if figures else ["--no-figures"]), *extra]
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)


def config(samples: int):
    """The CLI's configuration of :func:`sweep` with ``--samples samples``."""
    return load_sweep_config(CONFIG, samples=samples, duration=1.0, shard_size=2)


def snapshot(root: Path) -> dict[str, str]:
    """Every file under ``root`` (hidden ones too), by relative path: its SHA-256."""
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


def complete(out: Path, samples: int = 4, figures: bool = False) -> dict[str, str]:
    """A finished sweep in ``out`` (every kind of file the CLI writes) and a
    file of the user's; returns the folder's snapshot."""
    res = sweep(out, "--samples", str(samples), figures=figures)
    assert res.returncode == 0, res.stderr
    assert all((out / n).is_file() for n in FINAL)
    assert (out / "comparison.md").is_file() and list((out / "worst").glob("*.csv"))
    assert list((out / "worst").glob("*.xml")) and list((out / "shards").glob("shard-*.npz"))
    (out / "notes.txt").write_text("the user's own notes\n")
    return snapshot(out)


def kill_overwrite(out: Path, samples: int = 6) -> None:
    """``--overwrite`` with ``samples`` samples, SIGKILLed after its first shard."""
    env = dict(os.environ, PRESCRIBED_SWEEP_KILL_AFTER="1")
    res = sweep(out, "--samples", str(samples), "--overwrite", env=env)
    assert res.returncode == -signal.SIGKILL, res.stderr


def hidden_dirs(out: Path) -> list[str]:
    return sorted(p.name for p in out.iterdir() if p.is_dir() and p.name.startswith("."))


class Boom(RuntimeError):
    pass


def _raise(exc: BaseException, after: int):
    seen = []

    def on_shard(s: int) -> None:
        seen.append(s)
        if len(seen) >= after:
            raise exc
    return on_shard


@pytest.mark.parametrize("failure", ["stop_after", "exception_after_the_last_shard", "ctrl_c"])
def test_failed_overwrite_restores_the_previous_sweep_byte_for_byte(tmp_path, failure, capsys):
    out = tmp_path / "sw"
    before = complete(out, figures=failure == "stop_after")
    cfg = config(6)  # 3 shards
    kw: dict = {"stop_after": 1} if failure == "stop_after" else {
        "on_shard": _raise(Boom("boom") if failure != "ctrl_c" else KeyboardInterrupt(), 3 if failure != "ctrl_c" else 2)}
    expected = {"stop_after": SweepInterrupted, "ctrl_c": KeyboardInterrupt}.get(failure, Boom)
    with pytest.raises(expected) as info:
        run_sweep(cfg, out, overwrite=True, progress=False, figures=False, report=False, **kw)
    assert snapshot(out) == before  # every file, the same bytes; no stash left, no new file
    assert hidden_dirs(out) == []
    assert any("previous sweep" in n and "restored" in n for n in getattr(info.value, "__notes__", []))
    assert "restored" in capsys.readouterr().err


def test_overwrite_that_completes_leaves_no_stash_and_only_the_new_results(tmp_path):
    out = tmp_path / "sw"
    complete(out, samples=4)
    res = sweep(out, "--samples", "6", "--overwrite")
    assert res.returncode == 0, res.stderr
    assert hidden_dirs(out) == []
    fresh = tmp_path / "fresh"
    res = sweep(fresh, "--samples", "6")
    assert res.returncode == 0, res.stderr
    # The same files as a sweep into an empty folder (plus the user's), the same results.
    assert set(snapshot(out)) == set(snapshot(fresh)) | {"notes.txt"}
    for name in ("summary.csv", "results.json"):
        assert (out / name).read_bytes() == (fresh / name).read_bytes(), name
    assert (out / "notes.txt").read_text() == "the user's own notes\n"


def test_killed_overwrite_keeps_the_previous_sweep_aside_until_resume_completes(tmp_path):
    out = tmp_path / "sw"
    before = complete(out, samples=4)
    old_summary = (out / "summary.csv").read_bytes()
    kill_overwrite(out, samples=6)  # another sweep (6 samples) over it, killed after its first shard
    # The folder: the new sweep's manifest and shard, none of the previous sweep's results...
    assert [n for n in FINAL if (out / n).exists()] == [], "results of the previous sweep beside the new one"
    assert json.loads((out / "sweep.json").read_text())["samples"] == 6
    assert len(list((out / "shards").glob("shard-*.npz"))) == 1
    # ... which are all in the stash, byte for byte (the user's notes stay where they were).
    stash = out / STASH_DIR
    assert snapshot(stash) == {k: v for k, v in before.items() if k != "notes.txt"}
    assert (out / "notes.txt").is_file()
    # A plain run refuses, and names the stash.
    res = sweep(out, "--samples", "6")
    assert res.returncode == 2 and str(stash) in res.stderr, res.stderr
    res = sweep(out, "--samples", "6", "--resume")
    assert res.returncode == 0, res.stderr
    assert "resumed: 1 shard(s) already done, 2 run now" in res.stdout
    assert all((out / n).is_file() for n in FINAL) and hidden_dirs(out) == []
    assert (out / "summary.csv").read_bytes() != old_summary
    assert json.loads((out / "results.json").read_text())["shards"]["total"] == 3


def test_killed_overwrite_then_a_failed_overwrite_restores_the_last_complete_sweep(tmp_path):
    out = tmp_path / "sw"
    before = complete(out, samples=4)
    kill_overwrite(out, samples=6)
    # A second --overwrite (8 samples) fails part-way: the killed run's shards
    # are discarded, the stash (the last complete sweep) comes back.
    with pytest.raises(SweepInterrupted):
        run_sweep(config(8), out, overwrite=True, progress=False, figures=False, report=False, stop_after=2)
    assert snapshot(out) == before
    assert hidden_dirs(out) == []


def test_killed_overwrite_then_an_overwrite_that_completes(tmp_path):
    out = tmp_path / "sw"
    complete(out, samples=4)
    kill_overwrite(out, samples=6)
    res = run_sweep(config(8), out, overwrite=True, progress=False, figures=False, report=False)
    assert res.shards_run == 4 and res.shards_skipped == 0
    assert hidden_dirs(out) == []
    assert sorted(p.name for p in (out / "shards").glob("*.npz")) == [f"shard-{s:05d}.npz" for s in range(4)]
    assert json.loads((out / "sweep.json").read_text())["samples"] == 8


def test_a_move_interrupted_part_way_is_put_back_by_the_next_run(tmp_path):
    """A kill while files are moved to or from the stash leaves them in
    ``.previous.incomplete`` (and the folder holds only the previous sweep's
    files): the next run of any kind moves them back first; a stash killed
    while being removed (``.previous.obsolete``) is removed."""
    out = tmp_path / "sw"
    before = complete(out, samples=4)
    moving = out / f"{STASH_DIR}.incomplete"
    for rel in ("summary.csv", "README.md", "shards/shard-00001.npz", "worst"):
        (moving / rel).parent.mkdir(parents=True, exist_ok=True)
        os.rename(out / rel, moving / rel)
    (out / f"{STASH_DIR}.obsolete" / "shards").mkdir(parents=True)
    (out / f"{STASH_DIR}.obsolete" / "shards" / "shard-00000.npz").write_bytes(b"old")
    with pytest.raises(rio.OutputExistsError):  # neither --resume nor --overwrite
        run_sweep(config(4), out, progress=False, figures=False, report=False)
    assert snapshot(out) == before and hidden_dirs(out) == []
