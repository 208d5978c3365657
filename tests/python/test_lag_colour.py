"""The two loop effects no design states (issue #19, point 2): the
first-order actuator lag (``[loop] actuator_lag``) and low-pass coloured
measurement noise (``[loop] noise_cutoff_hz``) on the MuJoCo plant: the
in-step path (the controller inside ``mj_step``, its state in the
userdata) and the Python-driven loop give the same run bit for bit; the
keys reach a run's written configuration; bad figures are refused with
their key (a ``ValueError``)."""

import numpy as np
import pytest

import prescribed as pp
from prescribed.episode import run_episode
from prescribed.instep import layout, userdata_size
from prescribed.mjcf import DEFAULT_MJCF, PlantParams
from prescribed.plant import MujocoPlant

STEPS = 400
DT = 0.001


@pytest.fixture(scope="module")
def case():
    exp = pp.Experiment.load()
    cfg, cfg_dict = exp.cfg, exp.cfg_dict
    arm = pp.Arm.default()
    plant = MujocoPlant.build(PlantParams(mass_scale=1.3), DEFAULT_MJCF, timestep=DT,
                              nuserdata=userdata_size(3, 2))
    ref = cfg.trajectory(arm).tabulated(DT, STEPS + 1)
    eff = cfg.plant_effects(3).tabulated(DT, STEPS + 1)
    q_ref0, _, _ = ref.reference(0.0)
    q0 = q_ref0 + np.asarray(cfg_dict["run"]["q0_offset"], dtype=float)
    return cfg, cfg_dict, arm, plant, ref, eff, q0


LOOPS = [
    dict(actuator_lag=0.002, torque_limit=400.0, delay_steps=2, noise_q=1e-5, noise_qd=1e-4, seed=5),
    dict(noise_cutoff_hz=20.0, noise_q=2e-5, noise_qd=2e-4, delay_steps=1, seed=6),
    dict(actuator_lag=0.005, noise_cutoff_hz=100.0, noise_q=1e-5, noise_qd=1e-4, torque_limit=400.0,
         torque_rate_limit=1e5, control_period=2, delay_steps=2, encoder_counts=2**17,
         qd_estimator="difference", seed=7),
]


@pytest.mark.parametrize("loop", LOOPS, ids=["lag", "colour", "both+sensing"])
def test_instep_matches_the_python_loop_bit_for_bit(case, loop):
    from prescribed.batch import run_episode_fast

    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    ctrl = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "sensor_sigma_q": 1e-5, "torque_limit": 400.0,
                                    "delay_prediction": 2})
    a = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, dt=DT, **loop), STEPS, q0, np.zeros(3), ref,
                    envelope.psi, "a")
    b = run_episode_fast(plant, pp.ClosedLoop(ctrl, ref, eff, dt=DT, **loop), STEPS, q0, np.zeros(3), ref,
                         envelope.psi, "b", envelope)
    assert a.status == b.status
    assert len(a.log["t"]) == len(b.log["t"]) > 100
    for col in ("tau1", "tau2", "tau3", "q1", "q2", "q3"):
        assert np.array_equal(a.log[col], b.log[col]), col
    # The effect acted: not the run without it.
    plain = {k: v for k, v in loop.items() if k not in ("actuator_lag", "noise_cutoff_hz")}
    c = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, dt=DT, **plain), STEPS, q0, np.zeros(3), ref,
                    envelope.psi, "c")
    assert not np.array_equal(a.log["tau1"], c.log["tau1"])


def test_the_state_fits_the_userdata_and_round_trips(case):
    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    ctrl = pp.PpItsmcRobust(arm, **cfg_dict["pp_itsmc"])
    loop = pp.ClosedLoop(ctrl, ref, eff, dt=DT, **LOOPS[2])
    assert loop.dt == DT
    # The in-step userdata's state block (sized before any loop exists) holds it.
    assert len(loop.state()) <= layout(3, 2)["blocks"]["state"][1]
    tau, app = np.zeros(3), np.zeros(3)
    q_ref, qd_ref, _ = ref.reference(0.0)
    for k in range(60):
        loop.step(k * DT, q_ref + 1e-3, qd_ref, tau, app)
    saved = loop.state()
    other = pp.ClosedLoop(ctrl, ref, eff, dt=DT, **LOOPS[2])
    other.set_state(saved)
    ta, tb = np.zeros(3), np.zeros(3)
    for k in range(60, 120):
        loop.step(k * DT, q_ref + 2e-3, qd_ref, ta, app)
        other.step(k * DT, q_ref + 2e-3, qd_ref, tb, app)
        assert np.array_equal(ta, tb)


def test_a_vanishing_lag_is_the_unlagged_run(case):
    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    ctrl = cfg.pp_itsmc(arm)
    base = dict(noise_q=1e-5, noise_qd=1e-4, delay_steps=1, seed=3)
    a = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, dt=DT, **base), 200, q0, np.zeros(3), ref,
                    envelope.psi, "a")
    b = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, dt=DT, actuator_lag=1e-9, **base), 200, q0,
                    np.zeros(3), ref, envelope.psi, "b")
    for col in ("tau1", "tau2", "tau3", "q1", "q2", "q3"):
        assert np.array_equal(a.log[col], b.log[col]), col


@pytest.mark.parametrize("bad,key", [
    (dict(actuator_lag=-0.001), "actuator_lag"),
    (dict(actuator_lag=float("nan")), "actuator_lag"),
    (dict(noise_cutoff_hz=0.0), "noise_cutoff_hz"),
    (dict(noise_cutoff_hz=-20.0), "noise_cutoff_hz"),
    (dict(noise_cutoff_hz=float("nan")), "noise_cutoff_hz"),
    (dict(noise_cutoff_hz=501.0, noise_q=1e-5), "noise_cutoff_hz"),
])
def test_bad_figures_are_refused_with_their_key(case, bad, key):
    cfg, _, arm, _, ref, eff, _ = case
    with pytest.raises(ValueError, match=key):
        pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff, dt=DT, **bad)


def test_either_effect_needs_the_step(case):
    cfg, _, arm, _, ref, eff, _ = case
    for bad, key in ((dict(actuator_lag=0.001), "actuator_lag"), (dict(noise_cutoff_hz=50.0), "noise_cutoff_hz")):
        with pytest.raises(ValueError, match=f"{key}.*simulation step"):
            pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff, **bad)


def test_experiment_files_read_the_keys_and_refuse_bad_ones(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text("[loop]\nnoise_q = 1e-5\nactuator_lag = 0.002\nnoise_cutoff_hz = 20.0\n")
    exp = pp.Experiment.load(str(good))
    opts = exp.loop_options()
    assert opts["actuator_lag"] == 0.002 and opts["noise_cutoff_hz"] == 20.0
    assert exp.closed_loop(exp.controller("pp_itsmc"), exp.reference(), exp.effects()).dt == exp.dt
    for text, key in (("[loop]\nactuator_lag = -0.002\n", "loop.actuator_lag"),
                      ("[loop]\nnoise_cutoff_hz = 0.0\n", "loop.noise_cutoff_hz"),
                      ("[loop]\nnoise_cutoff_hz = 1000.0\n", "loop.noise_cutoff_hz"),
                      ("[design]\nactuator_lag = 0.002\n", "design.actuator_lag"),
                      ("[design]\nnoise_cutoff_hz = 20.0\n", "design.noise_cutoff_hz")):
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(ValueError, match=key.replace(".", r"\.")):
            pp.Experiment.load(str(bad))


def test_a_run_writes_the_keys_beside_its_results(tmp_path):
    f = tmp_path / "lagged.toml"
    f.write_text("[run]\nduration = 0.05\n\n[loop]\nnoise_q = 1e-5\nactuator_lag = 0.002\nnoise_cutoff_hz = 100.0\n")
    out = tmp_path / "out"
    pp.run(pp.Experiment.load(str(f)), out=str(out), progress=False)
    written = (out / "config.toml").read_text()
    assert "actuator_lag = 0.002" in written and "noise_cutoff_hz = 100.0" in written
    design = written.split("[design]")[1] if "[design]" in written else ""
    assert "actuator_lag" not in design.split("\n[")[0]


def test_the_in_step_userdata_holds_the_lag_and_noise_state_of_the_python_loop(case):
    """After a run inside MuJoCo's step, the userdata's state block is the
    Python-driven loop's state() after the same steps, bit for bit: the
    lagged torque and the coloured noise included (its last 3 + 6 values)."""
    from prescribed.batch import run_batch

    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    ctrl = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "torque_limit": 400.0})
    opts = dict(actuator_lag=0.002, noise_cutoff_hz=20.0, noise_q=1e-5, noise_qd=1e-4, torque_limit=400.0,
                delay_steps=2, seed=9)
    steps = 300
    py_loop = pp.ClosedLoop(ctrl, ref, eff, dt=DT, **opts)
    a = run_episode(plant, py_loop, steps, q0, np.zeros(3), ref, envelope.psi, "a")
    assert a.status == "ok"
    res = run_batch(plant.model, [pp.ClosedLoop(ctrl, ref, eff, dt=DT, **opts)], [0], q0[None, :],
                    np.zeros((1, 3)), steps, envelope, 0.1)
    assert res.status == ["ok"]
    off, _ = layout(3, 2)["blocks"]["state"]
    state = py_loop.state()
    held = res.userdata[0, off:off + len(state)]
    assert np.array_equal(held, state)
    assert np.all(state[-9:-6] != 0.0) and np.all(state[-6:] != 0.0)


@pytest.mark.parametrize("table,line,key", [
    ("[params.loop]\nactuator_lag = { dist = \"grid\", values = [0.0, -0.001] }\n", 7, "params.loop.actuator_lag"),
    ("[params.loop]\nnoise_q = 1e-5\nnoise_cutoff_hz = { dist = \"grid\", values = [inf, 800.0] }\n", 8,
     "params.loop.noise_cutoff_hz"),
    ("[params.loop]\nnoise_cutoff_hz = { dist = \"grid\", values = [0.0] }\n", 7, "params.loop.noise_cutoff_hz"),
    ("[design]\nnoise_q = 1e-5\n\n[params.design]\nactuator_lag = 0.002\n", 10, "params.design.actuator_lag"),
])
def test_a_sweep_refuses_bad_figures_with_its_file_line_and_key(table, line, key):
    from prescribed.sweep.config import parse_sweep_config
    from prescribed.sweep.schema import SweepConfigError

    text = ('[sweep]\nseed = 1\nsamples = 2\ncontrollers = ["pp_itsmc"]\n\n' + table)
    with pytest.raises(SweepConfigError) as err:
        parse_sweep_config(text, "bad.toml")
    msg = str(err.value)
    assert f"line {line}" in msg and key in msg, msg
