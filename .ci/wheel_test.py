"""CI checks of the built wheel (called by the Makefile's `wheel`, `wheel-test`,
`test-mujoco-range` and `test-min-deps` targets; standard library only, so it
runs in a venv that holds nothing but the wheel and its dependencies).

    python .ci/wheel_test.py check-wheel WHEEL       # models and configs inside, nothing stray
    python .ci/wheel_test.py commands                # every command, from a temporary folder
    python .ci/wheel_test.py native VERSION          # mujoco VERSION kept; the in-step path runs natively on it
    python .ci/wheel_test.py floors PYPROJECT        # print [project] dependencies' lower bounds as exact pins
    python .ci/wheel_test.py floors-installed PINS   # the venv holds exactly those versions
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path


def fail(msg: str) -> None:
    print(f"wheel test FAILED: {msg}", file=sys.stderr)
    sys.exit(1)


def check_wheel(wheel: str) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    need = [
        "prescribed/__init__.py",
        "prescribed/_core.pyi",
        "prescribed/py.typed",
        "prescribed/models/arm3dof/arm3dof.xml",
        "prescribed/models/arm3dof/scene.xml",
        # the robot arms ship in the package, with their licence and collision meshes
        *(f"prescribed/models/{r}/{f}" for r in ("panda", "iiwa", "ur5e") for f in ("robot.xml", "LICENSE")),
        "prescribed/models/panda/meshes/link0.stl",
        "prescribed/configs/paper.toml",
        "prescribed/configs/sweep_paper.toml",
        "prescribed/configs/sweep_harsh.toml",
        "prescribed/configs/sweep_plant_limits.toml",
        "prescribed/configs/train_harsh.toml",
        "prescribed/configs/eval_harsh_all.toml",
    ]
    missing = [n for n in need if n not in names]
    if missing:
        fail(f"{wheel} lacks {missing}")
    if sum(n.startswith("prescribed/_core.") and n.endswith(".so") for n in names) != 1:
        fail(f"{wheel} must hold exactly one prescribed/_core*.so")
    stray = [n for n in names if "__pycache__" in n or n.endswith((".pyc", ".tmp")) or "MUJOCO_LOG" in n]
    if stray:
        fail(f"{wheel} holds stray files {stray}")
    size = Path(wheel).stat().st_size
    print(f"{Path(wheel).name}: {len(names)} files, {size / 1e6:.1f} MB, models and configs included")


def run(args: list[str], expect: int = 0) -> subprocess.CompletedProcess:
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "prescribed", *args], capture_output=True, text=True)
    print(f"  python -m prescribed {' '.join(args)}  -> rc {p.returncode} ({time.perf_counter() - t:.1f} s)")
    if p.returncode != expect:
        fail(f"`{' '.join(args)}` returned {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def installed_not_checkout() -> None:
    import prescribed

    where = Path(prescribed.__file__).resolve()
    if not where.is_relative_to(Path(sys.prefix).resolve()):
        fail(f"prescribed imported from {where}, not from the venv {sys.prefix}")


def commands() -> None:
    installed_not_checkout()
    with tempfile.TemporaryDirectory(prefix="prescribed-wheel-") as tmp:
        os.chdir(tmp)
        run(["--help"])
        run(["reproduce", "--out", f"{tmp}/out", "--quiet"])
        for name in ("metrics.json", "config.toml", "summary.csv", "README.md", "fig3_joint_errors.png"):
            if not (Path(tmp) / "out" / name).is_file():
                fail(f"reproduce wrote no {name}")
        metrics = json.loads((Path(tmp) / "out" / "metrics.json").read_text())
        if not all(e["status"] == "ok" for e in metrics["episodes"].values()):
            fail(f"reproduce: episodes {metrics['episodes']}")
        run(["run", "paper", "--out", f"{tmp}/run", "--duration", "2.5", "--quiet"])
        if not (Path(tmp) / "run" / "summary.csv").is_file():
            fail("run wrote no summary.csv")
        # a real arm from the files the wheel carries (no robot package installed)
        run(["run", "panda", "--out", f"{tmp}/panda", "--duration", "0.3", "--quiet"])
        if not (Path(tmp) / "panda" / "pp_itsmc.csv").is_file():
            fail("run panda wrote no pp_itsmc.csv")
        run(["compare", "paper", "--out", f"{tmp}/compare", "--controllers", "itsmc", "ctc"])
        if not (Path(tmp) / "compare" / "README.md").is_file():
            fail("compare wrote no README.md")
        # tuning on a shipped training sweep's first sample, one controller
        run(["tune", "train_harsh", "--out", f"{tmp}/tune", "--samples", "1", "--controllers", "ctc"])
        if not (Path(tmp) / "tune" / "tuned.toml").is_file():
            fail("tune wrote no tuned.toml")
        p = run(["controllers"])
        if "pp_itsmc" not in p.stdout:
            fail(f"controllers listed: {p.stdout}")
        small = ["--samples", "4", "--duration", "0.2", "--shard-size", "2", "--quiet", "--no-figures"]
        run(["sweep", "sweep_paper", "--out", f"{tmp}/sweep", *small])
        if not (Path(tmp) / "sweep" / "summary.csv").is_file():
            fail("sweep wrote no summary.csv")
        p = run(["sweep", "sweep_paper", "--mode", "dask", "--out", f"{tmp}/dask", *small], expect=2)
        if "prescribed[cluster]" not in p.stderr:
            fail(f"--mode dask without Dask must name the extra, said: {p.stderr}")
        run(["bench", "--steps", "200", "--nsim", "2", "--sweep-seconds", "0.02", "--repeats", "1",
             "--out", f"{tmp}/bench"])
        if not (Path(tmp) / "bench" / "bench.json").is_file():
            fail("bench wrote no bench.json into the folder named")
        os.chdir("/")
    print("every command ran from a temporary folder with only the wheel installed")


def extras() -> None:
    """The commands each extra the README offers enables, with the extras installed
    (`pip install "prescribed[video,cluster]"`): a video, and a sweep on Dask."""
    installed_not_checkout()
    with tempfile.TemporaryDirectory(prefix="prescribed-extras-") as tmp:
        os.chdir(tmp)
        run(["render", "--out", f"{tmp}/run.gif", "--duration", "0.2", "--fps", "10", "--width", "160",
             "--height", "128", "--quiet"])
        if not (Path(tmp) / "run.gif").is_file():
            fail("render wrote no run.gif")
        small = ["--samples", "4", "--duration", "0.2", "--shard-size", "2", "--quiet", "--no-figures"]
        run(["sweep", "sweep_paper", "--mode", "dask", "--workers", "2", "--out", f"{tmp}/dask", *small])
        if not (Path(tmp) / "dask" / "summary.csv").is_file():
            fail("sweep --mode dask wrote no summary.csv")
        os.chdir("/")
    print("the video and cluster extras' commands ran from a temporary folder")


def native(version: str) -> None:
    installed_not_checkout()
    import warnings

    import mujoco

    import prescribed as pp
    from prescribed.instep import InStepFallbackWarning, native_available, native_refusal

    if mujoco.__version__ != version:
        fail(f"installing the wheel replaced the user's mujoco {version} by {mujoco.__version__}")
    if version not in pp._core.MUJOCO_LAYOUTS:
        fail(f"MuJoCo {version} is not among the wheel's layouts {pp._core.MUJOCO_LAYOUTS}")
    if native_refusal() is not None:
        fail(f"the in-step path refuses MuJoCo {version}: {native_refusal()}")
    with warnings.catch_warnings():
        warnings.simplefilter("error", InStepFallbackWarning)
        if not native_available():
            fail("native_available() is false")
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([sys.executable, "-W", "error::UserWarning", "-m", "prescribed", "run", "paper",
                            "--out", f"{tmp}/run", "--duration", "0.5", "--quiet"],
                           capture_output=True, text=True, cwd=tmp)
        if p.returncode != 0 or "Python-driven" in p.stderr:
            fail(f"run on MuJoCo {version}: rc {p.returncode}, {p.stderr}")
    print(f"mujoco {version} kept; the wheel (layouts {', '.join(pp._core.MUJOCO_LAYOUTS)}) runs in-step on it")


def _requirement(spec: str) -> tuple[str, str]:
    """(name with extras, lower bound) of a PEP 508 string with a `>=` bound."""
    import re

    spec = spec.split(";")[0].strip()
    m = re.match(r"^([A-Za-z0-9_.\-]+(?:\[[^\]]*\])?)\s*(.*)$", spec)
    if not m:
        fail(f"cannot read the requirement {spec!r}")
    name, rest = m.group(1), m.group(2)
    lows = [c.strip()[2:].strip() for c in rest.split(",") if c.strip().startswith(">=")]
    if len(lows) != 1:
        fail(f"{spec!r}: every [project] dependency needs exactly one `>=` floor to test")
    return name, lows[0]


def floors(pyproject: str) -> None:
    import tomllib

    deps = tomllib.loads(Path(pyproject).read_text())["project"]["dependencies"]
    for spec in deps:
        name, low = _requirement(spec)
        print(f"{name}=={low}")


def floors_installed(pins: str) -> None:
    """Every pinned distribution is installed at exactly that version."""
    from importlib.metadata import version

    seen = []
    for line in Path(pins).read_text().split():
        name, want = line.split("==")
        name = name.split("[")[0]
        have = version(name)
        # PEP 440: "4.0" == "4.0.0"
        pad = lambda v: tuple(int(x) for x in v.split(".")) + (0,) * (3 - v.count(".") - 1)  # noqa: E731
        if pad(have) != pad(want):
            fail(f"{name}: {have} installed, the floor is {want}")
        seen.append(f"{name} {have}")
    print("installed at the floors: " + ", ".join(seen))


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else ""
    if mode == "check-wheel" and len(sys.argv) == 3:
        check_wheel(sys.argv[2])
    elif mode == "extras":
        extras()
    elif mode == "commands":
        commands()
    elif mode == "native" and len(sys.argv) == 3:
        native(sys.argv[2])
    elif mode == "floors" and len(sys.argv) == 3:
        floors(sys.argv[2])
    elif mode == "floors-installed" and len(sys.argv) == 3:
        floors_installed(sys.argv[2])
    else:
        fail(__doc__ or "usage")
