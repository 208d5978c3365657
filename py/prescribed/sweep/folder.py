"""A sweep's output folder and the previous sweep an ``--overwrite`` run sets
aside (``OUT/.previous/``) until its own results are written, and puts back
if it fails (:func:`prescribed.sweep.runner.run_sweep`).

A sweep cannot be staged whole as the single-run commands are
(:func:`prescribed.io.staged_output_dir`): it resumes from the shards in its
own folder. So the previous sweep's files are moved aside instead, with
``os.rename`` and the folders fsynced; moves go through
``.previous.incomplete/`` and removal through ``.previous.obsolete/``, which
:func:`recover_stash` finishes after a kill, so a half-moved stash is never
taken for a complete one.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from .. import io as rio

__all__ = ["MANIFEST", "SHARD_DIR", "WORST_DIR", "STASH_DIR", "sweep_files", "recover_stash", "stash", "restore",
           "drop_stash", "stash_note", "unlink_files"]

#: The sweep's manifest (configuration, build, shard layout), written first.
MANIFEST = "sweep.json"
SHARD_DIR = "shards"
WORST_DIR = "worst"
#: Inside ``out``: the previous sweep's files while an ``--overwrite`` run
#: replaces them (see :func:`_prepare`).
STASH_DIR = ".previous"
#: Files on their way between ``out`` and the stash (a kill there: moved back).
_STASH_MOVING = STASH_DIR + ".incomplete"
#: A stash being removed (a kill there: removed by the next run).
_STASH_OBSOLETE = STASH_DIR + ".obsolete"
#: Sweep outputs the CLI writes beside run_sweep's (not in rio.RESULT_PATTERNS).
_EXTRA_OUTPUTS = ("comparison.md",)


def sweep_files(root: Path) -> list[Path]:
    """The files of a sweep in folder ``root``, relative to it: its
    top-level results (:data:`prescribed.io.RESULT_PATTERNS`, the manifest
    among them, and ``comparison.md``), then its shards and the worst cases'
    logs and MJCF, the manifest last (removed in this order, every moment
    leaves a resumable folder)."""
    top = {p.name for pat in (*rio.RESULT_PATTERNS, *_EXTRA_OUTPUTS) for p in root.glob(pat) if p.is_file()}
    files = [Path(n) for n in sorted(top - {MANIFEST})]
    files += [p.relative_to(root) for p in sorted((root / WORST_DIR).glob("*.csv"))
              + sorted((root / WORST_DIR).glob("*.xml")) if p.is_file()]
    files += [p.relative_to(root) for p in sorted((root / SHARD_DIR).glob("shard-*.npz")) if p.is_file()]
    return files + ([Path(MANIFEST)] if MANIFEST in top else [])


def _files_under(root: Path) -> list[Path]:
    return sorted(p.relative_to(root) for p in root.rglob("*") if p.is_file() or p.is_symlink())


def _move(src: Path, dst: Path, files: list[Path]) -> None:
    """Rename each of ``files`` (relative) from ``src`` to ``dst``, keeping
    relative paths; then ``fsync`` every folder involved."""
    dirs = {src, dst}
    for rel in files:
        (dst / rel).parent.mkdir(parents=True, exist_ok=True)
        os.rename(src / rel, dst / rel)
        dirs |= {(src / rel).parent, (dst / rel).parent}
    for d in sorted(dirs, key=lambda d: len(d.parts), reverse=True):
        rio._fsync_dir(d)


def unlink_files(root: Path, files: list[Path]) -> None:
    for rel in files:
        (root / rel).unlink()
    for d in {root, root / SHARD_DIR, root / WORST_DIR}:
        rio._fsync_dir(d)


def recover_stash(out: Path) -> None:
    """Finish what a kill left half-done: files on their way to or from the
    stash (``.previous.incomplete``; the folder then holds none of the new
    run's files) go back into ``out``, a stash being removed is removed."""
    moving = out / _STASH_MOVING
    if moving.is_dir():
        _move(moving, out, _files_under(moving))
        shutil.rmtree(moving)
        rio._fsync_dir(out)
    obsolete = out / _STASH_OBSOLETE
    if obsolete.is_dir():
        shutil.rmtree(obsolete)
        rio._fsync_dir(out)


def stash(out: Path) -> bool:
    """Move the sweep in ``out`` into the stash; False if it holds none."""
    files = sweep_files(out)
    if not files:
        return False
    moving = out / _STASH_MOVING
    moving.mkdir()
    try:
        _move(out, moving, files)
        os.rename(moving, out / STASH_DIR)  # the stash is complete
        rio._fsync_dir(out)
    except BaseException:
        recover_stash(out)
        raise
    return True


def restore(out: Path) -> None:
    """The failed run's files removed, the stash moved back."""
    unlink_files(out, sweep_files(out))  # a kill in here: the state of a killed --overwrite run
    os.rename(out / STASH_DIR, out / _STASH_MOVING)
    rio._fsync_dir(out)
    recover_stash(out)


def drop_stash(out: Path) -> None:
    """The sweep in ``out`` is complete: the stash goes."""
    if (out / STASH_DIR).is_dir():
        os.rename(out / STASH_DIR, out / _STASH_OBSOLETE)
        rio._fsync_dir(out)
        recover_stash(out)


def stash_note(out: Path) -> str:
    stash = out / STASH_DIR
    if not stash.is_dir():
        return ""
    return (f"; {stash} holds the sweep a killed --overwrite run was replacing (removed when a --resume or "
            "--overwrite run completes, put back when an --overwrite run fails)")
