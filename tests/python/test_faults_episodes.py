"""Fault campaign, episodes: when a tracking error reaches the edge of psi(t)
the episode stops with status ``envelope_exit`` (joint, time, e, psi, v), its
log complete up to the last step that ran and ending there; a plant that
diverges stops with status ``diverged`` and a message naming MuJoCo's warning.
Nothing NaN is ever logged.

Driven through the Python reference loop (:func:`prescribed.episode.run_episode`)
on the MuJoCo plant.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import prescribed as pp
from prescribed.episode import STATUS_DIVERGED, STATUS_ENVELOPE_EXIT, run_episode
from prescribed.mjcf import PlantParams
from prescribed.plant import MujocoPlant

ARM = pp.Arm.default()
Q0_OFFSET = np.array([0.2, -0.1, 0.15])


def episode(kind="pp", steps=3000, dt=0.001, mass_scale=1.3, ctrl=None, effects=None):
    ctrl = ctrl or {}
    plant = MujocoPlant.build(PlantParams(mass_scale=mass_scale), timestep=dt)
    ref = pp.IkTrajectory(ARM)
    c = pp.PpItsmc(ARM, **ctrl) if kind == "pp" else pp.Itsmc(ARM, **ctrl)
    psi = (c if kind == "pp" else pp.PpItsmc(ARM)).psi
    loop = pp.ClosedLoop(c, ref, pp.PlantEffects(3, **(effects or {})))
    q_ref0, qd_ref0, _ = ref.reference(0.0)
    res = run_episode(plant, loop, steps, q_ref0 + Q0_OFFSET, qd_ref0, ref, psi, kind)
    return res, plant


def col(res, name):
    return res.data[:, res.columns.index(name)]


def block(res, prefix):
    return np.column_stack([col(res, f"{prefix}{i}") for i in (1, 2, 3)])


def check_log_is_complete_and_clean(res, dt):
    t = col(res, "t")
    assert res.data.shape[0] >= 1
    assert not np.isnan(res.data).any(), "NaN in the log"
    assert np.all(np.isfinite(res.data)), "non-finite value in the log"
    assert np.all(np.diff(t) > 0), "time not strictly increasing"
    np.testing.assert_allclose(np.diff(t), dt, rtol=0, atol=1e-9)
    assert t[0] == 0.0
    status = res.status_dict()
    json.dumps(status, allow_nan=False)  # the status itself is a valid JSON record
    assert status["steps"] == res.data.shape[0]
    return t


EXITS = {
    "heavy plant (mass x 6)": dict(mass_scale=6.0),
    "tight envelope (psi_inf 1e-4, mu 100)": dict(ctrl=dict(psi_inf=[1e-4] * 3, mu=100.0)),
    "big disturbance (x 200)": dict(effects=dict(disturbance_scale=200.0)),
    "weak gains (kp 0.5)": dict(ctrl=dict(kp=0.5, alpha10=0.1, alpha20=0.1, alpha30=0.1, alpha40=0.1)),
}


@pytest.mark.parametrize("scenario", list(EXITS), ids=list(EXITS))
def test_envelope_exit_stops_the_episode_with_a_complete_log(scenario):
    dt = 0.001
    res, _ = episode(dt=dt, **EXITS[scenario])
    assert res.status == STATUS_ENVELOPE_EXIT, (res.status, res.message)
    d = res.details
    # The joint, the time and the values.
    assert res.joint in (1, 2, 3)
    assert set(d) >= {"t", "e", "psi", "v"}
    assert all(math.isfinite(d[k]) for k in ("t", "e", "psi", "v"))
    assert d["psi"] > 0 and abs(d["v"]) >= 1.0 and abs(d["e"]) >= d["psi"]
    assert d["v"] == pytest.approx(d["e"] / d["psi"], rel=1e-12)
    assert res.t_end == d["t"]
    for needle in ("envelope exit", f"joint {res.joint}", f"t = {d['t']}"):
        assert needle in res.message, res.message
    # The log: complete up to the last step that ran, and ending there.
    t = check_log_is_complete_and_clean(res, dt)
    assert t[-1] < d["t"]
    assert d["t"] == pytest.approx(t[-1] + dt, abs=1e-9), "the exit is the step right after the log"
    assert res.data.shape[0] == round(d["t"] / dt)
    # Every logged step was inside the envelope (that is why it was logged).
    v = block(res, "e") / block(res, "psi")
    assert np.all(np.abs(v) < 1.0)


def test_envelope_exit_at_the_first_step_gives_an_empty_log():
    """Starting outside the band: refused at t = 0, nothing to log."""
    res, _ = episode(ctrl=dict(psi0=[0.1, 0.1, 0.1]))  # |e(0)| = 0.2 > 0.1
    assert res.status == STATUS_ENVELOPE_EXIT
    assert res.data.shape[0] == 0 and res.details["t"] == 0.0 and res.joint == 1
    assert res.status_dict()["steps"] == 0


DIVERGE = {
    "huge timestep (0.2 s)": dict(kind="it", dt=0.2, steps=200),
    "absurd gains (kp 1e4, delta 1e5)": dict(kind="it", dt=0.01, steps=200, ctrl=dict(kp=1e4, delta=1e5)),
    "stiff gains, coarse step": dict(kind="it", dt=0.05, steps=200, ctrl=dict(kp=200.0, delta=500.0)),
}


@pytest.mark.parametrize("scenario", list(DIVERGE), ids=list(DIVERGE))
def test_diverging_plant_ends_with_status_diverged_naming_the_warning(scenario, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the working folder
    kw = DIVERGE[scenario]
    res, plant = episode(**kw)
    assert res.status == STATUS_DIVERGED, (res.status, res.message)
    assert "mjWARN_" in res.message, res.message
    t = check_log_is_complete_and_clean(res, kw["dt"])
    # The message places the failing step: the last logged row's time.
    assert f"from t = {t[-1]:.6g} s" in res.message, res.message
    assert res.t_end == t[-1]
    assert res.data.shape[0] < kw["steps"]
