"""Figures on synthetic logs: structure, saving, and input errors."""

import os
import subprocess
import sys

import numpy as np
import pytest
from matplotlib.figure import Figure

from prescribed import figures as F
from prescribed.figures import FigureError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
N_SAMPLES = 2000


def synthetic_log(kind, n=3, N=N_SAMPLES, T=10.0):
    t = np.linspace(0.0, T, N)
    psi0, pinf = np.array([0.34, 0.15, 0.3])[:n], 0.005
    log = {"t": t}
    for i in range(1, n + 1):
        psi = (psi0[i - 1] - pinf) * np.exp(-10 * t) + pinf
        qref = 0.5 * np.sin(0.5 * t + i)
        if kind == "PP-ITSMC":
            e = 0.5 * psi * np.cos(3 * t + i)
            tau = 10 * np.sin(0.5 * t + i)
            log[f"phi{i}"] = np.minimum(30 * t, 45.0 + i)
        else:
            e = 0.8 * psi0[i - 1] * np.exp(-2 * t) + 0.01 * np.sin(3 * t + i)
            tau = 10 * np.sin(0.5 * t + i) + 3 * np.sign(np.sin(2 * np.pi * 37 * t + i))
        log.update({f"q{i}": qref + e, f"q{i}_ref": qref, f"e{i}": e, f"psi{i}": psi, f"tau{i}": tau})
    ref = {"x_ref": 0.85 - 0.01 * t, "y_ref": 0.2 + 0.2 * np.sin(0.5 * t), "z_ref": 0.7 + 0.2 * np.cos(0.5 * t)}
    k = 0.02 if kind == "ITSMC" else 0.005
    log.update(ref)
    log.update(x=ref["x_ref"] + k * np.exp(-t), y=ref["y_ref"] - k * np.exp(-t), z=ref["z_ref"] + 0.1 * k * np.sin(t))
    return log


@pytest.fixture(scope="module")
def logs():
    return {"ITSMC": synthetic_log("ITSMC"), "PP-ITSMC": synthetic_log("PP-ITSMC")}


def n_lines(ax):
    return len(ax.get_lines())


def test_path_3d(logs):
    fig = F.path_3d(logs)
    assert isinstance(fig, Figure)
    (ax,) = fig.axes
    assert ax.name == "3d"
    assert n_lines(ax) == 3  # desired + 2 controllers
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert labels == ["desired", "ITSMC", "PP-ITSMC"]
    assert ax.get_xlabel() == "x (m)" and ax.get_zlabel() == "z (m)"


def test_joint_errors(logs):
    fig = F.joint_errors(logs)
    axes = fig.axes
    assert len(axes) == 6  # 3 joints x (whole run, zoom)
    for ax in axes:
        assert n_lines(ax) == 4  # 2 controllers + (+psi, -psi)
        styles = [ln.get_linestyle() for ln in ax.get_lines()]
        assert styles.count("--") == 2
    zoom_axes = axes[1::2]
    for ax in zoom_axes:
        assert ax.get_xlim() == pytest.approx((2.0, 10.0))
        lo, hi = ax.get_ylim()
        assert hi >= 0.005 and lo <= -0.005  # psi_inf visible
    # same colour for the same controller everywhere
    assert axes[0].get_lines()[0].get_color() == F.CONTROLLER_COLORS["ITSMC"]
    assert axes[5].get_lines()[1].get_color() == F.CONTROLLER_COLORS["PP-ITSMC"]
    assert axes[0].get_ylabel() == "$e_1$ (rad)"
    assert fig.legends and [t.get_text() for t in fig.legends[0].get_texts()] == [
        "ITSMC",
        "PP-ITSMC",
        r"$\pm\psi_i(t)$",
    ]
    fig = F.joint_errors(logs, zoom=(5, 6), zoom_ylim=0.02)
    assert fig.axes[1].get_xlim() == pytest.approx((5.0, 6.0))
    assert fig.axes[1].get_ylim() == pytest.approx((-0.02, 0.02))


def test_cartesian_errors(logs):
    fig = F.cartesian_errors(logs)
    assert len(fig.axes) == 3
    assert all(n_lines(ax) == 2 for ax in fig.axes)
    assert [ax.get_ylabel() for ax in fig.axes] == ["$e_x$ (mm)", "$e_y$ (mm)", "$e_z$ (mm)"]
    y = fig.axes[0].get_lines()[0].get_ydata()
    assert y[0] == pytest.approx(20.0)  # 0.02 m shown in mm
    fig = F.cartesian_errors(logs, zoom=(2, 10))
    assert len(fig.axes) == 6


def test_adaptive_gains(logs):
    fig = F.adaptive_gains(logs["PP-ITSMC"])
    assert len(fig.axes) == 3
    assert all(n_lines(ax) == 1 for ax in fig.axes)
    assert fig.axes[2].get_ylabel() == r"$\phi_3$"
    with pytest.raises(FigureError, match="phi1"):
        F.adaptive_gains(logs["ITSMC"])


def test_torques(logs):
    fig = F.torques(logs)
    assert len(fig.axes) == 6
    assert all(n_lines(ax) == 2 for ax in fig.axes)
    assert fig.axes[1].get_xlim() == pytest.approx((2.0, 2.2))
    assert "N" in fig.axes[0].get_ylabel()
    fig = F.torques(logs, zoom=(9.9, 50))  # clipped to the run
    assert fig.axes[1].get_xlim() == pytest.approx((9.9, 10.0))


def test_single_controller_and_two_joints():
    logs2 = {"PP-ITSMC": synthetic_log("PP-ITSMC", n=2)}
    assert len(F.joint_errors(logs2).axes) == 4
    assert len(F.torques(logs2).axes) == 4
    assert n_lines(F.torques(logs2).axes[0]) == 1


def test_save_figure_png(logs, tmp_path):
    p = tmp_path / "fig3.png"
    assert F.save_figure(F.joint_errors(logs), p) == p
    data = p.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000
    assert sorted(os.listdir(tmp_path)) == ["fig3.png"]
    F.save_figure(F.path_3d(logs), tmp_path / "fig2.pdf")
    assert (tmp_path / "fig2.pdf").read_bytes().startswith(b"%PDF")
    with pytest.raises(FigureError, match="unsupported figure format"):
        F.save_figure(F.torques(logs), tmp_path / "fig.jpg")
    with pytest.raises(FigureError, match="Figure"):
        F.save_figure("not a figure", tmp_path / "x.png")


def test_all_figures_save(logs, tmp_path):
    figs = {
        "path": F.path_3d(logs),
        "cart": F.cartesian_errors(logs),
        "phi": F.adaptive_gains(logs["PP-ITSMC"]),
        "tau": F.torques(logs),
    }
    for name, fig in figs.items():
        F.save_figure(fig, tmp_path / f"{name}.png", dpi=60)
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == PNG_SIGNATURE


def test_missing_columns_raise(logs):
    bad = dict(logs["PP-ITSMC"])
    del bad["psi2"]
    with pytest.raises(FigureError, match=r"logs\['PP-ITSMC'\]: missing column\(s\) psi2"):
        F.joint_errors({"ITSMC": logs["ITSMC"], "PP-ITSMC": bad})
    bad = {k: v for k, v in logs["ITSMC"].items() if k != "z"}
    with pytest.raises(FigureError, match="z"):
        F.path_3d({"ITSMC": bad})
    with pytest.raises(FigureError, match="y_ref"):
        F.cartesian_errors({"ITSMC": {k: v for k, v in logs["ITSMC"].items() if k != "y_ref"}})
    with pytest.raises(FigureError, match="tau3"):
        F.torques({"ITSMC": {k: v for k, v in logs["ITSMC"].items() if k != "tau3"}})
    assert issubclass(FigureError, ValueError)


def test_bad_inputs_raise(logs):
    with pytest.raises(FigureError, match="non-empty mapping"):
        F.torques({})
    nan = {k: v.copy() for k, v in logs["ITSMC"].items()}
    nan["e1"][10] = np.nan
    with pytest.raises(FigureError, match="e1.*non-finite"):
        F.joint_errors({"ITSMC": nan})
    short = dict(logs["ITSMC"])
    short["tau1"] = short["tau1"][:-5]
    with pytest.raises(FigureError, match="unequal lengths"):
        F.torques({"ITSMC": short})
    back = dict(logs["ITSMC"])
    back["t"] = back["t"][::-1].copy()
    with pytest.raises(FigureError, match="strictly increasing"):
        F.torques({"ITSMC": back})
    with pytest.raises(FigureError, match="has 2 joints"):
        F.torques({"ITSMC": logs["ITSMC"], "other": synthetic_log("ITSMC", n=2)})
    for zoom in [(3, 2), (20, 30), (1,), "ab"]:
        with pytest.raises(FigureError, match="zoom"):
            F.torques(logs, zoom=zoom)


def test_no_pyplot_global_state():
    code = (
        "import sys, matplotlib; import prescribed.figures as F; "
        "assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported'"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    subprocess.run([sys.executable, "-c", code], check=True, env=env)
