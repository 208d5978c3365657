"""The controller inside MuJoCo's step (mjcb_control) and the batch runner.

Every fast path must give what the Python-driven reference loop gives, bit
for bit; the callback must refuse what it was not configured for.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

import prescribed as pp
from prescribed import metrics
from prescribed.batch import run_batch, run_episode_fast
from prescribed.episode import run_episode
from prescribed.instep import InStep, InStepError, check_model, userdata_size
from prescribed.mjcf import PlantParams
from prescribed.plant import MujocoPlant, build_plant_model

STEPS = 3000


@pytest.fixture(scope="module")
def setup():
    cfg = pp.ExperimentConfig.default()
    arm = pp.Arm.default()
    ref = cfg.trajectory(arm)
    eff = cfg.plant_effects(3)
    env = cfg.pp_itsmc(arm)
    q0 = ref.reference(0.0)[0] + np.array([0.2, -0.1, 0.15])
    return cfg, arm, ref, eff, env, q0, np.zeros(3)


LOOP_OPTIONS = [
    {},
    {"noise_q": 1e-4, "noise_qd": 1e-3, "seed": 3},
    {"delay_steps": 3},
    {"control_period": 4},
    {"torque_limit": 250.0},
    # The loop effects no design states (they need the simulation step).
    {"actuator_lag": 0.002, "torque_limit": 250.0, "dt": 0.001},
    {"noise_q": 1e-4, "noise_qd": 1e-3, "seed": 3, "noise_cutoff_hz": 20.0, "dt": 0.001},
]


@pytest.mark.parametrize("kind", ["itsmc", "pp_itsmc"])
@pytest.mark.parametrize("opts", LOOP_OPTIONS, ids=lambda o: ",".join(o) or "ideal")
@pytest.mark.parametrize("integrator", ["euler", "implicitfast"])
def test_fast_path_equals_python_loop_bit_for_bit(setup, kind, opts, integrator):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    plant = MujocoPlant.build(
        PlantParams(mass_scale=1.3), timestep=0.001, integrator=integrator,
        nuserdata=userdata_size(3, opts.get("delay_steps", 0)),
    )
    ctrl = getattr(cfg, kind)(arm)
    a = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, **opts), STEPS, q0, qd0, ref, env.psi, kind)
    b = run_episode_fast(plant, pp.ClosedLoop(ctrl, ref, eff, **opts), STEPS, q0, qd0, ref, env.psi, kind, env)
    assert a.columns == b.columns
    assert a.status == b.status
    assert a.data.shape == b.data.shape and a.data.shape[0] > 100
    np.testing.assert_array_equal(a.data, b.data)


def test_online_metrics_equal_the_metrics_module(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    plant = MujocoPlant.build(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(3))
    for kind in ("itsmc", "pp_itsmc"):
        loop = pp.ClosedLoop(getattr(cfg, kind)(arm), ref, eff)
        ep = run_episode(plant, loop, STEPS, q0, qd0, ref, env.psi, kind)
        offline = metrics.episode_metrics(ep.log, transient=2.0, psi_inf=[0.005] * 3, cartesian=False)
        res = run_batch(plant.model, [loop], [0], q0, qd0, STEPS, env, 2.0)
        assert res.status == ["ok"]
        for name in ("rmse", "rmse_ss", "max_abs_error", "max_abs_error_ss", "iae", "settling_time",
                     "envelope_margin", "chattering_ss", "control_energy", "peak_torque"):
            np.testing.assert_allclose(res.metrics[name][0], getattr(offline, name), rtol=1e-9, err_msg=name)


def test_batched_controllers_equal_one_controller_per_simulation(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    nud = userdata_size(3)
    models = [build_plant_model(PlantParams(mass_scale=s), timestep=0.001, nuserdata=nud) for s in (0.9, 1.0, 1.3, 1.6)]
    loops = [pp.ClosedLoop(cfg.itsmc(arm), ref, eff), pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)]
    slots = [0, 1, 1, 0]
    together = run_batch(models, loops, slots, q0, qd0, 1500, env, 0.5, chunk=400, nthread=2, record=True)
    for i, (m, k) in enumerate(zip(models, slots)):
        alone = run_batch(m, [loops[k]], [0], q0, qd0, 1500, env, 0.5, chunk=1500, nthread=1, record=True)
        assert together.status[i] == alone.status[0] == "ok"
        np.testing.assert_array_equal(together.records["ctrl"][i], alone.records["ctrl"][0])
        np.testing.assert_array_equal(together.records["qpos"][i], alone.records["qpos"][0])
        for name, v in together.metrics.items():
            np.testing.assert_array_equal(v[i], alone.metrics[name][0], err_msg=name)


def test_a_failing_simulation_does_not_stop_the_others(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    nud = userdata_size(3)
    good = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=nud)
    # a plant 40x heavier than the model: the PP-ITSMC error leaves psi
    heavy = build_plant_model(PlantParams(mass_scale=40.0), timestep=0.001, nuserdata=nud)
    # a plant with a timestep far too large: diverges
    wild = build_plant_model(PlantParams(mass_scale=0.05), timestep=0.05, nuserdata=nud)
    loops = [pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff), pp.ClosedLoop(cfg.itsmc(arm), ref, eff)]
    res = run_batch([good, heavy, wild, good], loops, [0, 0, 1, 1], q0, qd0, 2000, env, 0.5, chunk=250)
    assert res.status[0] == "ok" and res.status[3] == "ok", res.status
    assert res.status[1] == "envelope_exit", res.message[1]
    assert 1 <= res.exit_joint[1] <= 3 and 0 < res.t_end[1] < 2.0
    assert abs(res.exit_values[1, 2]) >= 1.0  # |v| = |e / psi| reached the band edge
    assert res.status[2] == "diverged", (res.status[2], res.message[2])
    assert res.steps_done[0] == res.steps_done[3] == 2000


def test_install_twice_is_refused(setup):
    cfg, arm, ref, eff, env, *_ = setup
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with InStep([loop], env):
        with pytest.raises(InStepError, match="already installed"):
            with InStep([loop], env):
                pass
    assert not pp._core.instep_installed()
    assert mujoco.get_mjcb_control() is None


def test_callback_is_removed_even_when_the_block_raises(setup):
    cfg, arm, ref, eff, env, *_ = setup
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with pytest.raises(RuntimeError):
        with InStep([loop], env):
            raise RuntimeError("boom")
    assert not pp._core.instep_installed()
    assert mujoco.get_mjcb_control() is None


def test_a_release_without_a_compiled_layout_is_refused():
    running = mujoco.mj_version()
    pp._core.instep_check_version(running)
    with pytest.raises(pp.ConfigError, match="struct layout"):
        pp._core.instep_check_version(4_999_000)


def test_models_it_was_not_built_for_are_refused(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    with pytest.raises(InStepError, match="nuserdata"):
        check_model(build_plant_model(timestep=0.001), 3)
    with pytest.raises(InStepError, match="RK4"):
        check_model(build_plant_model(timestep=0.001, integrator="rk4", nuserdata=userdata_size(3)), 3)
    with pytest.raises(InStepError, match="joints"):
        check_model(build_plant_model(timestep=0.001, nuserdata=userdata_size(3)), 2)
    # A foreign model stepped while the callback is installed: left alone, counted, reported.
    foreign = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><joint name="j" type="hinge"/><geom size=".1"/></body></worldbody>'
        '<actuator><motor joint="j"/></actuator></mujoco>'
    )
    d = mujoco.MjData(foreign)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with InStep([loop], env) as ins:
        mujoco.mj_step(foreign, d)
        with pytest.raises(InStepError, match="refused 1"):
            ins.check()
    assert d.ctrl[0] == 0.0
    # Uninitialised userdata: the arm stepped without InStep.initial_userdata.
    m = build_plant_model(timestep=0.001, nuserdata=userdata_size(3))
    d = mujoco.MjData(m)
    with InStep([loop], env) as ins:
        mujoco.mj_step(m, d)
        with pytest.raises(InStepError, match="not initialised"):
            ins.check()
    np.testing.assert_array_equal(d.ctrl, 0.0)


def test_rk4_is_refused_by_the_callback_itself(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(timestep=0.001, integrator="rk4", nuserdata=userdata_size(3))
    d = mujoco.MjData(m)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with InStep([loop], env) as ins:
        d.userdata[:] = ins.initial_userdata([0])[0]
        d.qpos[:] = q0
        mujoco.mj_step(m, d)
        with pytest.raises(InStepError, match="RK4"):
            ins.check()
    np.testing.assert_array_equal(d.ctrl, 0.0)


def test_a_nan_state_never_becomes_a_nan_torque(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(timestep=0.001, nuserdata=userdata_size(3))
    d = mujoco.MjData(m)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with InStep([loop], env) as ins:
        d.userdata[:] = ins.initial_userdata([0])[0]
        d.qpos[:] = q0
        d.qvel[:] = [np.nan, 0.0, 0.0]
        mujoco.mj_forward(m, d)
        ins.check()
    assert np.all(np.isfinite(d.ctrl)) and np.all(np.isfinite(d.qfrc_applied))
    np.testing.assert_array_equal(d.ctrl, 0.0)
    status = d.userdata[pp._core.instep_layout(3)["header"]["status"]]
    assert status == 2.0  # controller error: the simulation is marked, not driven


def test_time_going_backwards_in_mujoco_is_marked(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(timestep=0.001, nuserdata=userdata_size(3))
    d = mujoco.MjData(m)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with InStep([loop], env) as ins:
        d.userdata[:] = ins.initial_userdata([0])[0]
        d.qpos[:] = q0
        for _ in range(5):
            mujoco.mj_step(m, d)
        d.time = 0.001  # rewound without re-initialising the userdata
        mujoco.mj_step(m, d)
        ins.check()
    hdr = pp._core.instep_layout(3)["header"]
    assert d.userdata[hdr["status"]] == 3.0
    assert d.userdata[hdr["calls"]] == 5


def test_repeated_forward_at_the_same_time_is_idempotent(setup):
    """mj_forward before mj_step (at the same t) must not advance the controller twice."""
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(3))
    runs = []
    for extra_forward in (False, True):
        d = mujoco.MjData(m)
        loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
        with InStep([loop], env) as ins:
            d.userdata[:] = ins.initial_userdata([0])[0]
            d.qpos[:] = q0
            for _ in range(200):
                if extra_forward:
                    mujoco.mj_forward(m, d)
                mujoco.mj_step(m, d)
            ins.check()
        runs.append((d.qpos.copy(), d.userdata.copy()))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])


def test_the_callback_copies_only_the_running_loops_state(setup):
    """The state and previous blocks are sized for the largest registered
    controller (pp_itsmc_robust's 2 + 33 n); each step (and each repeat at
    the same t) reads and writes only the running loop's state: PP-ITSMC's
    is much shorter, and the rest of both blocks keeps what it held."""
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(3))
    d = mujoco.MjData(m)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    s_len = len(loop.state())
    lay = pp._core.instep_layout(3)["blocks"]
    (st, width), (prev, _) = lay["state"], lay["previous"]
    assert s_len < width
    with InStep([loop], env) as ins:
        d.userdata[:] = ins.initial_userdata([0])[0]
        d.userdata[st + s_len:st + width] = 7.0
        d.userdata[prev + s_len:prev + width] = -7.0
        d.qpos[:] = q0
        for k in range(100):
            before = d.userdata[st:st + s_len].copy()
            if k % 3 == 0:
                mujoco.mj_forward(m, d)  # a repeat at the same t
                np.testing.assert_array_equal(d.userdata[prev:prev + s_len], before)
            mujoco.mj_step(m, d)
        ins.check()
    np.testing.assert_array_equal(d.userdata[st + s_len:st + width], 7.0)
    np.testing.assert_array_equal(d.userdata[prev + s_len:prev + width], -7.0)
    assert d.userdata[pp._core.instep_layout(3)["header"]["calls"]] == 100


def test_interleaved_simulations_and_an_edited_userdata_state(setup):
    """Each step restores the simulation's state from its userdata: two
    simulations of one slot stepped in turn on one thread run as if alone,
    and a state edited in userdata between steps is the one continued from."""
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(3))
    off = pp._core.instep_layout(3)["blocks"]["state"][0]
    phi = slice(off + 8, off + 11)  # PP-ITSMC state: has_prev, t_prev, i_s (3), i_r (3), phi (3), ...

    def in_step(starts, edit_at=None):
        loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
        ds = [mujoco.MjData(m) for _ in starts]
        with InStep([loop], env) as ins:
            for d, q in zip(ds, starts):
                d.userdata[:] = ins.initial_userdata([0])[0]
                d.qpos[:] = q
            for k in range(300):
                if k == edit_at:
                    for d in ds:
                        d.userdata[phi] += 0.5
                for d in ds:
                    mujoco.mj_step(m, d)
            ins.check()
        return [(d.qpos.copy(), d.userdata.copy()) for d in ds]

    starts = [q0, q0 + 0.01]
    together = in_step(starts)
    for j, q in enumerate(starts):
        alone = in_step([q])[0]
        np.testing.assert_array_equal(together[j][0], alone[0])
        np.testing.assert_array_equal(together[j][1], alone[1])

    # the edit, against the Python-driven loop given the same edit through set_state
    edited = in_step([q0], edit_at=100)[0]
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    d = mujoco.MjData(m)
    d.qpos[:] = q0
    for k in range(300):
        if k == 100:
            s = loop.state()
            s[8:11] += 0.5
            loop.set_state(s)
        loop.step(d.time, d.qpos, d.qvel, d.ctrl, d.qfrc_applied)
        mujoco.mj_step(m, d)
    np.testing.assert_array_equal(edited[0], d.qpos)
    assert not np.array_equal(edited[0], in_step([q0])[0][0]), "the edit must change the run"


def test_without_signals_only_the_signal_block_differs(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001, nuserdata=userdata_size(3))
    lay = pp._core.instep_layout(3)
    s0, length = lay["blocks"]["signals"]
    s1 = s0 + length
    runs = {}
    for signals in (True, False):
        d = mujoco.MjData(m)
        with InStep([pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)], env, signals=signals) as ins:
            d.userdata[:] = ins.initial_userdata([0])[0]
            d.qpos[:] = q0
            for _ in range(500):
                mujoco.mj_step(m, d)
            ins.check()
        runs[signals] = (d.qpos.copy(), d.userdata.copy())
    np.testing.assert_array_equal(runs[True][0], runs[False][0])
    with_sig, without = runs[True][1], runs[False][1]
    np.testing.assert_array_equal(np.delete(with_sig, np.s_[s0:s1]), np.delete(without, np.s_[s0:s1]))
    # Without signals the block keeps the initial signals (as signals() shows
    # them before the first call); with them it moves.
    initial = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff).signals_flat()
    np.testing.assert_array_equal(without[s0:s0 + initial.size], initial)
    assert np.all(without[s0 + initial.size:s1] == 0.0)
    assert np.any(with_sig[s0:s0 + initial.size] != initial)


# -- ClosedLoop.bind / step_bound: the Python-driven loop on MjData in place --


def test_step_bound_equals_step_bit_for_bit(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(PlantParams(mass_scale=1.3), timestep=0.001)
    logs = []
    for bound in (False, True):
        loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff, noise_q=1e-5, seed=2)
        d = mujoco.MjData(m)
        d.qpos[:] = q0
        if bound:
            loop.bind(d)
            assert loop.is_bound
        rows = []
        for _ in range(1500):
            if bound:
                loop.step_bound()
            else:
                loop.step(d.time, d.qpos, d.qvel, d.ctrl, d.qfrc_applied)
            mujoco.mj_step(m, d)
            rows.append(np.concatenate([[d.time], d.qpos, d.ctrl, d.qfrc_applied]))
        logs.append(np.array(rows))
    np.testing.assert_array_equal(logs[0], logs[1])


def test_bind_refuses_what_it_cannot_use(setup):
    cfg, arm, ref, eff, env, q0, qd0 = setup
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    with pytest.raises(pp.InputError, match="no MjData is bound"):
        loop.step_bound()
    two = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><body><joint name='a' type='hinge'/><geom size='.1'/>"
        "<body><joint name='b' type='hinge'/><geom size='.1'/></body></body></worldbody>"
        "<actuator><motor joint='a'/><motor joint='b'/></actuator></mujoco>"
    )
    for bad in (3, None, "data", np.zeros(3), mujoco.MjModel, two):
        with pytest.raises(pp.InputError, match="must be a mujoco.MjData"):
            loop.bind(bad)
    with pytest.raises(pp.InputError, match="qpos` has 2 entries"):
        loop.bind(mujoco.MjData(two))
    assert not loop.is_bound


def test_bound_data_stays_alive_and_unbind_releases_it(setup):
    import gc
    import weakref

    cfg, arm, ref, eff, env, q0, qd0 = setup
    m = build_plant_model(timestep=0.001)
    loop = pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)
    d = mujoco.MjData(m)
    d.qpos[:] = q0
    loop.bind(d)
    ctrl = d.ctrl
    alive = weakref.ref(d)
    del d
    gc.collect()
    loop.step_bound()  # the MjData is still there
    assert np.all(np.isfinite(ctrl)) and np.any(ctrl != 0.0)
    loop.unbind()
    assert not loop.is_bound
    gc.collect()
    assert alive() is None
