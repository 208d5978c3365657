"""Metrics on synthetic signals with known answers."""

import csv
import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from prescribed import metrics as M
from prescribed.metrics import MetricsError


# ---------------------------------------------------------------- helpers


def make_log(n=3, N=2001, T=10.0, *, e_scale=0.5, tau=None, cart_err=(0.001, -0.002, 0.0)):
    """Log whose errors are e_i = e_scale * psi_i and torques constant."""
    t = np.linspace(0.0, T, N)
    log = {"t": t}
    for i in range(1, n + 1):
        psi = (0.3 - 0.005) * np.exp(-10 * t) + 0.005
        log[f"q{i}"] = np.sin(t) + e_scale * psi
        log[f"q{i}_ref"] = np.sin(t)
        log[f"e{i}"] = e_scale * psi
        log[f"psi{i}"] = psi
        log[f"tau{i}"] = np.full(N, float(i)) if tau is None else tau.copy()
    for a, d in zip("xyz", cart_err):
        log[f"{a}_ref"] = 0.5 + 0.1 * np.sin(t)
        log[a] = log[f"{a}_ref"] + d
    return log


# ---------------------------------------------------------------- rmse / max


def test_rmse_of_sine_is_amplitude_over_sqrt2():
    A, w = 0.3, 2 * np.pi
    t = np.linspace(0.0, 10.0, 10001)  # ten whole periods
    e = A * np.sin(w * t)
    assert M.rmse(e, t) == pytest.approx(A / math.sqrt(2), rel=1e-3)
    assert M.rmse(e) == M.rmse(e, t)  # t=None: all samples


def test_rmse_and_max_after_transient_use_the_window():
    t = np.linspace(0.0, 4.0, 401)
    e = np.where(t < 2.0, 1.0, -0.5)
    assert M.rmse(e, t, 2.0) == 0.5
    assert M.max_abs(e, t, 2.0) == 0.5
    assert M.max_abs(e, t) == 1.0
    assert M.rmse(e, t) == pytest.approx(math.sqrt((200 * 1.0 + 201 * 0.25) / 401))


def test_window_tolerates_float_rounded_clock():
    t = np.array([0.0, 1.0, 2.0 - 4e-16, 3.0])
    e = np.array([9.0, 9.0, 1.0, 1.0])
    assert M.rmse(e, t, 2.0) == 1.0  # the sample at 1.9999999999999996 is in


def test_rmse_t_from_needs_t_and_samples():
    with pytest.raises(MetricsError, match="needs the time vector"):
        M.rmse([1.0, 2.0], None, 1.0)
    with pytest.raises(MetricsError, match="no samples with t >= t_from"):
        M.rmse([1.0, 2.0], [0.0, 1.0], 5.0)


# ---------------------------------------------------------------- integrals


def test_iae_of_constant_and_linear():
    t = np.linspace(0.0, 5.0, 51)
    assert M.iae(np.full_like(t, -0.2), t) == pytest.approx(0.2 * 5.0, rel=1e-14)
    assert M.iae(t, t) == pytest.approx(12.5, rel=1e-14)  # trapezoid exact on linear
    assert M.iae(np.full_like(t, 3.0), t, t_from=4.0) == pytest.approx(3.0)
    assert M.iae([2.0], [0.0]) == 0.0


def test_control_energy_and_peak():
    t = np.linspace(0.0, 2 * np.pi, 20001)
    assert M.control_energy(np.full_like(t, 3.0), t) == pytest.approx(9 * 2 * np.pi)
    assert M.control_energy(2 * np.sin(t), t) == pytest.approx(4 * np.pi, rel=1e-6)
    assert M.peak_torque(np.array([1.0, -7.5, 3.0])) == 7.5
    assert M.peak_torque(np.array([1.0, -7.5, 3.0]), np.array([0.0, 1.0, 2.0]), 1.5) == 3.0


def test_time_is_required_for_integrals():
    for fn in (M.iae, M.control_energy, M.chattering):
        with pytest.raises(MetricsError, match="time vector t is required"):
            fn([1.0, 2.0], None)


# ---------------------------------------------------------------- chattering


def test_chattering_of_square_wave():
    A, dt, half = 2.0, 1e-3, 5  # switches every 5 samples (100 Hz square wave)
    k = np.arange(3001)
    t = k * dt
    tau = A * np.where((k // half) % 2 == 0, 1.0, -1.0)
    n_switch = int(np.count_nonzero(np.diff(tau)))
    expected = n_switch * 2 * A / (t[-1] - t[0])
    assert M.chattering(tau, t) == pytest.approx(expected, rel=1e-12)
    assert expected == pytest.approx(4 * A * 100, rel=2e-3)  # 4*A*f


def test_chattering_of_smooth_sine_and_constant():
    A, w = 5.0, 3.0
    t = np.linspace(0.0, 2 * np.pi / w * 4, 40001)  # four periods
    assert M.chattering(A * np.sin(w * t), t) == pytest.approx(2 * A * w / np.pi, rel=1e-4)
    assert M.chattering(np.full_like(t, 4.0), t) == 0.0


def test_chattering_after_transient_ignores_the_transient():
    t = np.linspace(0.0, 4.0, 4001)
    tau = np.where(t < 2.0, np.sign(np.sin(500 * t)), 1.0)
    assert M.chattering(tau, t) > 100
    assert M.chattering(tau, t, 2.0) == 0.0
    with pytest.raises(MetricsError, match="at least 2 samples"):
        M.chattering(tau, t, 4.0)


# ---------------------------------------------------------------- settling


def test_settling_of_exponential_decay():
    A, rate, band = 0.3, 4.0, 0.005
    t = np.linspace(0.0, 5.0, 5001)
    e = A * np.exp(-rate * t)
    ts = M.settling_time(e, t, band)
    assert ts == pytest.approx(math.log(A / band) / rate, abs=1e-6)  # interpolated crossing
    assert M.settling_time(-e, t, band) == ts  # sign does not matter


def test_settling_edge_cases():
    t = np.linspace(0.0, 1.0, 11)
    assert M.settling_time(np.zeros(11), t, 0.1) == 0.0  # settled from the start
    assert M.settling_time(np.ones(11), t, 0.1) == math.inf  # never
    e = np.zeros(11)
    e[-1] = 1.0
    assert M.settling_time(e, t, 0.1) == math.inf  # leaves at the very end
    e = np.zeros(11)
    e[3] = 1.0  # a late excursion resets settling
    assert M.settling_time(e, t, 0.1) == pytest.approx(0.3 + 0.9 * 0.1)
    e = np.full(11, 0.1)  # on the band counts as inside
    assert M.settling_time(e, t, 0.1) == 0.0
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(MetricsError, match="band"):
            M.settling_time(e, t, bad)


# ---------------------------------------------------------------- envelope


def test_envelope_margin_of_half_psi():
    t = np.linspace(0.0, 3.0, 301)
    psi = 0.3 * np.exp(-10 * t) + 0.005
    assert M.envelope_margin(0.5 * psi, psi) == 0.5
    assert M.envelope_margin(-0.5 * psi * np.cos(t), psi) == pytest.approx(0.5)
    assert M.envelope_held(0.5 * psi, psi)


def test_touching_psi_is_not_held():
    psi = np.full(100, 0.01)
    e = 0.3 * psi
    e[40] = psi[40]
    assert M.envelope_margin(e, psi) == 0.0
    assert not M.envelope_held(e, psi)
    e[40] = -1.5 * psi[40]
    assert M.envelope_margin(e, psi) == pytest.approx(-0.5)
    assert not M.envelope_held(e, psi)


def test_widened_envelope_margin_and_time_outside():
    """The widened envelope -delta_l psi - W < e < delta_u psi + W: with W = 0
    it is the envelope margin; a sample outside psi but inside psi + W has a
    positive widened margin; time_outside is the last sample outside psi by
    the threshold, -1 when none; bad input is refused by name."""
    t = np.linspace(0.0, 1.0, 11)
    psi = np.full(11, 0.01)
    e = 0.5 * psi.copy()
    W = np.zeros(11)
    assert M.widened_envelope_margin(e, psi, W) == pytest.approx(M.envelope_margin(e, psi), rel=1e-15)
    e[3], W[3] = 0.015, 0.01  # outside psi, inside psi + W: margin 1 - 0.015/0.02
    e[6], W[6] = -0.0125, 0.005  # below -psi, inside -(psi + W): 1 - 0.0125/0.015
    assert M.envelope_margin(e, psi) < 0
    assert M.widened_envelope_margin(e, psi, W) == pytest.approx(1 - 0.0125 / 0.015)
    assert M.widened_envelope_margin(e, psi, W, delta_u=0.5) == pytest.approx(1 - 0.015 / 0.015)
    assert M.time_outside(e, t, psi, 1e-5) == t[6]
    assert M.time_outside(e, t, psi, 0.003) == t[3]  # e[6] is only 0.0025 beyond psi
    assert M.time_outside(0.5 * psi, t, psi, 0.0) == -1.0
    with pytest.raises(M.MetricsError, match="widen"):
        M.widened_envelope_margin(e, psi, -W - 1e-3)
    with pytest.raises(M.MetricsError, match="threshold"):
        M.time_outside(e, t, psi, -1.0)
    with pytest.raises(M.MetricsError, match="unequal lengths"):
        M.time_outside(e, t[:-1], psi, 0.0)


def test_envelope_asymmetric_deltas():
    psi = np.ones(3)
    e = np.array([0.0, 0.4, -0.1])
    # upper bound 0.5*psi: margin 1 - 0.4/0.5 = 0.2; lower bound 0.2*psi: 1 - 0.1/0.2 = 0.5
    assert M.envelope_margin(e, psi, delta_u=0.5, delta_l=0.2) == pytest.approx(0.2)


def test_envelope_needs_positive_psi():
    with pytest.raises(MetricsError, match="psi must be > 0"):
        M.envelope_margin([0.0, 0.0], [1.0, 0.0])
    with pytest.raises(MetricsError, match="unequal lengths"):
        M.envelope_margin([0.0, 0.0], [1.0])


# ---------------------------------------------------------------- validation


@pytest.mark.parametrize(
    "e,t,match",
    [
        ([1.0, np.nan, 2.0], [0.0, 1.0, 2.0], "non-finite.*index 1"),
        ([1.0, 2.0], [0.0, 1.0, 2.0], "unequal lengths"),
        ([1.0, 2.0, 3.0], [0.0, 2.0, 1.0], "strictly increasing"),
        ([1.0, 2.0, 3.0], [0.0, 1.0, 1.0], "strictly increasing"),
        ([[1.0, 2.0]], [0.0, 1.0], "1-D"),
        ([], [], "empty"),
        ([1.0, 2.0], [0.0, np.nan], "non-finite"),
    ],
)
def test_raw_input_validation(e, t, match):
    with pytest.raises(MetricsError, match=match):
        M.rmse(e, t)
    assert issubclass(MetricsError, ValueError)


# ---------------------------------------------------------------- episode


def test_episode_metrics_known_values():
    log = make_log()
    m = M.episode_metrics(log, transient=2.0)
    assert m.n_joints == 3
    assert m.t_start == 0.0 and m.t_end == 10.0
    assert m.psi_inf == pytest.approx((0.005,) * 3)
    assert m.envelope_margin == (0.5, 0.5, 0.5)
    assert m.envelope_held == (True, True, True) and m.envelope_held_all
    assert m.rmse_ss == pytest.approx((0.0025,) * 3, rel=1e-6)
    assert m.max_abs_error == pytest.approx((0.15,) * 3)
    # 0.5 psi(t) <= psi_inf  <=>  0.295 exp(-10 t) <= 0.005
    assert m.settling_time == pytest.approx((math.log(0.295 / 0.005) / 10,) * 3, abs=1e-4)  # dt = 5 ms
    assert m.settling_time_all == max(m.settling_time)
    assert m.chattering_ss == (0.0, 0.0, 0.0)
    assert m.control_energy == pytest.approx((10.0, 40.0, 90.0))
    assert m.peak_torque == (1.0, 2.0, 3.0) and m.peak_torque_all == 3.0
    assert m.control_energy_all == pytest.approx(140.0)
    assert m.rmse_all == pytest.approx(math.sqrt(np.mean(np.square(m.rmse))))
    assert m.cart_rmse == pytest.approx((0.001, 0.002, 0.0))
    assert m.cart_max_abs_ss == pytest.approx((0.001, 0.002, 0.0))
    assert m.pos_rmse == pytest.approx(math.sqrt(0.001**2 + 0.002**2))
    assert m.pos_max == pytest.approx(math.sqrt(0.001**2 + 0.002**2))


def test_episode_settling_band_from_psi_or_argument():
    log = make_log(e_scale=1.0 - 1e-9)  # e just under psi: settles when psi ~ psi_inf
    m = M.episode_metrics(log)  # band = last psi = 0.005 -> never strictly below before end?
    # |e| = (1-1e-9) psi > 0.005 only while psi > 0.005/(1-1e-9): roughly till t ~ 1.8 s
    assert 1.0 < m.settling_time[0] < 3.0
    m2 = M.episode_metrics(log, psi_inf=0.05)
    expected = math.log((0.3 - 0.005) / (0.05 / (1 - 1e-9) - 0.005)) / 10
    assert m2.settling_time[0] == pytest.approx(expected, abs=1e-3)
    m3 = M.episode_metrics(log, psi_inf=[0.05, 0.1, 0.2])
    assert m3.psi_inf == (0.05, 0.1, 0.2)
    assert m3.settling_time[0] > m3.settling_time[1] > m3.settling_time[2]
    with pytest.raises(MetricsError, match="psi_inf"):
        M.episode_metrics(log, psi_inf=[0.1, 0.2])
    with pytest.raises(MetricsError, match="psi_inf for joint 2"):
        M.episode_metrics(log, psi_inf=[0.1, -0.2, 0.1])


def test_episode_joint_count_inferred():
    log = make_log(n=2)
    assert M.episode_metrics(log).n_joints == 2
    assert len(M.episode_metrics(log).rmse) == 2
    bad = {k: v for k, v in make_log().items() if not k.startswith("q")}
    with pytest.raises(MetricsError, match="no joint columns"):
        M.episode_metrics(bad)


def test_episode_validation_names_the_problem():
    log = make_log()
    del log["psi2"]
    with pytest.raises(MetricsError, match="missing column.*psi2"):
        M.episode_metrics(log)
    log = make_log()
    del log["z_ref"]
    with pytest.raises(MetricsError, match="z_ref"):
        M.episode_metrics(log)
    assert M.episode_metrics(log, cartesian=False).cart_rmse is None
    log = make_log()
    log["tau3"] = log["tau3"][:-1]
    with pytest.raises(MetricsError, match="unequal lengths.*tau3"):
        M.episode_metrics(log)
    log = make_log()
    log["e2"][100] = np.nan
    with pytest.raises(MetricsError, match=r"e2.*non-finite.*index 100"):
        M.episode_metrics(log)
    log = make_log()
    log["t"] = log["t"].copy()
    log["t"][5] = log["t"][4]
    with pytest.raises(MetricsError, match="strictly increasing"):
        M.episode_metrics(log)
    with pytest.raises(MetricsError, match="no samples"):
        M.episode_metrics(make_log(), transient=20.0)
    with pytest.raises(MetricsError, match="transient"):
        M.episode_metrics(make_log(), transient=-1.0)
    with pytest.raises(MetricsError, match="mapping"):
        M.episode_metrics([1, 2, 3])


def test_metrics_dict_round_trip_is_json_ready():
    log = make_log()
    log["e1"] = np.full_like(log["t"], 0.1)  # never inside psi_inf: settling inf
    log["e1"][0] = 0.0
    m = M.episode_metrics(log)
    assert m.settling_time[0] == math.inf and m.settling_time_all == math.inf
    assert not m.envelope_held[0]
    d = m.to_dict()
    text = json.dumps(d, allow_nan=False)
    assert d["settling_time"][0] is None and d["settling_time_all"] is None
    assert all(type(x) is float for x in d["rmse"])
    assert type(d["envelope_held"][0]) is bool and type(d["n_joints"]) is int
    back = M.EpisodeMetrics.from_dict(json.loads(text))
    assert back == m
    m_nc = M.episode_metrics(make_log(), cartesian=False)
    assert M.EpisodeMetrics.from_dict(json.loads(json.dumps(m_nc.to_dict()))) == m_nc


def test_from_dict_rejects_bad_dicts():
    d = M.episode_metrics(make_log()).to_dict()
    with pytest.raises(MetricsError, match="unknown.*bogus"):
        M.EpisodeMetrics.from_dict({**d, "bogus": 1})
    short = dict(d)
    del short["rmse_ss"]
    with pytest.raises(MetricsError, match="missing.*rmse_ss"):
        M.EpisodeMetrics.from_dict(short)
    with pytest.raises(MetricsError, match="rmse"):
        M.EpisodeMetrics.from_dict({**d, "rmse": [1.0, 2.0]})
    with pytest.raises(MetricsError, match="null"):
        M.EpisodeMetrics.from_dict({**d, "rmse_all": None})
    with pytest.raises(MetricsError, match="rmse_all.*expected a number"):
        M.EpisodeMetrics.from_dict({**d, "rmse_all": [1.0]})
    with pytest.raises(MetricsError, match="iae.*expected a list"):
        M.EpisodeMetrics.from_dict({**d, "iae": 1.0})


def test_metrics_are_frozen():
    m = M.episode_metrics(make_log())
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.rmse = (0.0,)  # type: ignore[misc]


# ---------------------------------------------------------------- compare


def test_compare_rows_and_summary_csv(tmp_path):
    a = M.episode_metrics(make_log())
    log = make_log()
    log["e2"] = np.full_like(log["t"], 1.0)
    b = M.episode_metrics(log)
    rows = M.compare({"ITSMC": b, "PP-ITSMC": a})
    per_ctrl = 11 * (3 + 1) + 4 * 3 + 4
    assert len(rows) == 2 * per_ctrl
    assert set(rows[0]) == {"controller", "quantity", "joint", "unit", "value"}
    assert all(type(r["value"]) is float for r in rows)
    row = {(r["controller"], r["quantity"], r["joint"]): r for r in rows}
    assert row[("PP-ITSMC", "peak_torque", "3")]["value"] == 3.0
    assert row[("PP-ITSMC", "peak_torque", "3")]["unit"] == "N*m"
    assert row[("ITSMC", "settling_time", "2")]["value"] == math.inf
    assert row[("ITSMC", "envelope_held", "all")]["value"] == 0.0
    assert row[("PP-ITSMC", "envelope_held", "all")]["value"] == 1.0
    assert row[("PP-ITSMC", "cart_rmse", "y")]["value"] == pytest.approx(0.002)
    assert ("PP-ITSMC", "pos_max", "norm") in row

    path = tmp_path / "summary.csv"
    M.write_summary_csv(path, rows)
    with open(path, newline="") as f:
        read = list(csv.DictReader(f))
    assert len(read) == len(rows)
    assert list(read[0]) == ["controller", "quantity", "joint", "unit", "value"]
    for r, w in zip(read, rows):
        assert float(r["value"]) == w["value"]  # repr round-trips exactly
    assert [p.name for p in tmp_path.iterdir()] == ["summary.csv"]

    with pytest.raises(MetricsError):
        M.compare({})
    with pytest.raises(MetricsError, match="not EpisodeMetrics"):
        M.compare({"x": {"rmse": 1}})


# ---------------------------------------------------------------- properties

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@settings(max_examples=40, deadline=None)
@given(hnp.arrays(np.float64, st.integers(2, 50), elements=finite))
def test_rmse_bounded_by_max_abs(e):
    t = np.arange(e.size, dtype=float)
    r, mx = M.rmse(e, t), M.max_abs(e, t)
    assert r <= mx * (1 + 1e-12) + 1e-300
    assert M.iae(e, t) <= mx * (t[-1] - t[0]) * (1 + 1e-12) + 1e-300


@settings(max_examples=40, deadline=None)
@given(
    hnp.arrays(np.float64, st.integers(1, 50), elements=st.floats(-2, 2)),
    st.floats(1e-3, 10.0),
)
def test_margin_is_scale_invariant_and_at_most_one(v, scale):
    psi = np.linspace(1.0, 0.1, v.size)
    m = M.envelope_margin(v * psi, psi)
    assert m <= 1.0
    assert M.envelope_margin(scale * v * psi, scale * psi) == pytest.approx(m, abs=1e-12)
    assert M.envelope_held(v * psi, psi) == bool(np.all(np.abs(v) < 1.0) and m > 0)
