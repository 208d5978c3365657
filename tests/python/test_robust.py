"""pp_itsmc_robust and the loop's sensing options through Python on the
MuJoCo plant: with a 17-bit encoder and q' estimated from the quantised q
(backward difference + 50 Hz low-pass), the robust controller keeps psi(t)
and the paper's PP-ITSMC does not; the options and diagnostics are refused
or reported as documented."""

import math

import numpy as np
import pytest

import prescribed as pp
from prescribed.episode import run_episode
from prescribed.instep import userdata_size
from prescribed.mjcf import DEFAULT_MJCF, PlantParams
from prescribed.plant import MujocoPlant

STEPS = 1500  # 1.5 s at 1 ms: the paper's controller leaves psi at ~0.8 s


@pytest.fixture(scope="module")
def case():
    exp = pp.Experiment.load()
    cfg, cfg_dict = exp.cfg, exp.cfg_dict
    arm = pp.Arm.default()
    plant = MujocoPlant.build(PlantParams(mass_scale=1.3), DEFAULT_MJCF, timestep=0.001,
                              nuserdata=userdata_size(3, 1))
    ref = cfg.trajectory(arm).tabulated(0.001, STEPS + 1)
    eff = cfg.plant_effects(3).tabulated(0.001, STEPS + 1)
    q_ref0, _, _ = ref.reference(0.0)
    q0 = q_ref0 + np.asarray(cfg_dict["run"]["q0_offset"], dtype=float)
    return cfg, cfg_dict, arm, plant, ref, eff, q0


def _run(case, ctrl, **loop):
    cfg, _, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    cl = pp.ClosedLoop(ctrl, ref, eff, **loop)
    return run_episode(plant, cl, STEPS, q0, np.zeros(3), ref, envelope.psi, "x"), cl


def test_encoder_and_estimated_qd_robust_keeps_psi_paper_does_not(case):
    cfg, cfg_dict, arm, *_ = case
    loop = dict(encoder_counts=2**17, qd_estimator="difference", qd_filter_hz=50.0)
    paper, _ = _run(case, cfg.pp_itsmc(arm), **loop)
    assert paper.status == "envelope_exit", paper.status
    probe = pp.ClosedLoop(cfg.pp_itsmc(arm), case[4], case[5], **loop)
    fig = probe.sensor_figures(0.001)
    step = 2 * math.pi / 2**17
    assert fig["sigma_q"] == pytest.approx(step / math.sqrt(12))
    robust = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "sensor_sigma_q": float(fig["sigma_q"].max()),
                                      "sensor_sigma_qd": float(fig["sigma_qd"].max())})
    res, _ = _run(case, robust, **loop)
    assert res.status == "ok" and res.data.shape[0] == STEPS
    e = np.stack([res.log[f"e{i}"] for i in (1, 2, 3)], 1)
    psi = np.stack([res.log[f"psi{i}"] for i in (1, 2, 3)], 1)
    assert np.all(np.abs(e) < psi)
    assert np.all(res.log["widen1"] == 0.0)


def test_loop_options_are_checked(case):
    cfg, _, arm, _, ref, eff, _ = case
    c = cfg.pp_itsmc(arm)
    for bad in (dict(qd_estimator="magic"), dict(encoder_counts=1), dict(encoder_counts=[100, 200]),
                dict(torque_rate_limit=-1.0), dict(qd_filter_hz=0.0), dict(levant_lipschitz=0.0)):
        with pytest.raises(ValueError):
            pp.ClosedLoop(c, ref, eff, **bad)
    toml = pp.ClosedLoop(c, ref, eff, encoder_counts=[2**17] * 3, qd_estimator="levant").config_toml()
    assert 'qd_estimator = "levant"' in toml


def test_diagnostics(case):
    cfg, _, arm, _, ref, _, q0 = case
    c = cfg.pp_itsmc(arm)
    sd = c.sampled_data(0.001)
    assert sd["phi_critical"] == pytest.approx(50.0)
    assert c.sampled_data(0.001, delay=2)["phi_critical"] < 20.0
    nc = c.noise_check(1e-6, 0.0)
    assert nc["sigma_s"] == pytest.approx([0.004] * 3) and not nc["reached"]
    assert nc["noise_qd_limit"] == pytest.approx([5e-5] * 3)
    f = c.feasibility(ref, q0, np.zeros(3), 20.0)
    assert not f["feasible"] and f["reference_exceeds"]
    assert c.feasibility(ref, q0, np.zeros(3), 5000.0)["feasible"]
    # Any joint reference, not only the paper's IK path: at rest at q0 the
    # arm needs its gravity torque, so 20 N m is too little and 5000 enough.
    hold = pp.Reference.waypoints([0.0, 1.0], np.stack([q0, q0]))
    assert not c.feasibility(hold, q0, np.zeros(3), 20.0)["feasible"]
    assert c.feasibility(hold, q0, np.zeros(3), 5000.0)["feasible"]
    with pytest.raises(ValueError, match="reference must be"):
        c.feasibility("paper", q0, np.zeros(3), 100.0)
    r = pp.PpItsmcRobust(arm, sensor_sigma_qd=1e-4)
    assert r.dead_band == pytest.approx([3 * 1e-4 / 0.005] * 3)
    assert r.sampled_data(0.001)["phi_critical"] == pytest.approx(50.0)
    assert r.widening()[0]["peak"] == 0.0
    with pytest.raises(pp.ParameterError):
        pp.PpItsmcRobust(arm, phi_cap=1.5)
    with pytest.raises(ValueError):
        pp.PpItsmcRobust(arm, no_such_key=1.0)


def test_instep_matches_the_python_loop_bit_for_bit_with_sensing(case):
    from prescribed.batch import run_episode_fast

    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    loop = dict(encoder_counts=2**17, qd_estimator="levant", torque_rate_limit=1e5, torque_limit=400.0,
                delay_steps=1, control_period=2)
    ctrl = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "sensor_sigma_q": 1.4e-5, "torque_limit": 400.0,
                                    "delay_prediction": 1})
    steps = 400
    a = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, **loop), steps, q0, np.zeros(3), ref, envelope.psi, "a")
    b = run_episode_fast(plant, pp.ClosedLoop(ctrl, ref, eff, **loop), steps, q0, np.zeros(3), ref, envelope.psi,
                         "b", envelope)
    assert a.status == b.status == "ok"
    for col in ("tau1", "tau2", "tau3", "q1", "q3"):
        assert np.array_equal(a.log[col], b.log[col]), col


def test_torque_limit_widens_only_after_a_clamp_and_returns_in_the_stated_time(case):
    """Under a 150 N m limit on the MuJoCo plant (mass x1.3, friction and
    disturbance): the paper's PP-ITSMC leaves psi; the robust controller's
    true error stays inside the widened envelope psi + w psi_inf at every
    step, w rises only at a step that follows a clamped one, and w is back
    below 1e-3 within the stated return time of the last clamp."""
    cfg, cfg_dict, arm, *_ = case
    loop = dict(torque_limit=150.0)
    paper, _ = _run(case, cfg.pp_itsmc(arm), **loop)
    assert paper.status == "envelope_exit", paper.status
    robust = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "torque_limit": 150.0})
    res, cl = _run(case, robust, **loop)
    assert res.status == "ok" and res.data.shape[0] == STEPS
    col = lambda name: np.stack([res.log[f"{name}{i}"] for i in (1, 2, 3)], 1)  # noqa: E731
    e, psi, w, sat = col("e"), col("psi"), col("widen"), col("saturated")
    psi_inf = np.asarray(cfg_dict["pp_itsmc"]["psi_inf"], dtype=float)
    assert w.max() > 1.0 and np.any(np.abs(e) >= psi)  # it did widen, and e left psi
    assert np.all(np.abs(e) < psi + w * psi_inf)
    rises = np.any(w[1:] > w[:-1], axis=1)
    clamped_before = np.any(sat[:-1] == 1.0, axis=1)
    assert np.all(clamped_before[rises]), "w rose at a step that did not follow a clamp"
    # The loop's state starts with its controller's: the widening report of the run.
    robust.set_state(cl.state()[:len(robust.state())])
    t = res.log["t"]
    for j, rep in enumerate(robust.widening()):
        assert rep["returned"], rep
        back = t[np.nonzero(w[:, j] > 1e-3)[0].max()]
        assert back - rep["last_saturated"] <= rep["return_bound"] + 1e-9, rep


def test_in_step_judges_the_true_error_against_the_widened_envelope(case):
    """Issue #19, point 3: inside MuJoCo's step, the online metrics judge the
    true error against the widened envelope psi + W the controller states at
    each call (``widened_envelope_margin``) and record the last step at which
    it stood outside psi by 1e-3 psi_inf (``t_outside``): both equal a numpy
    oracle over the Python-driven run's log (the same loop, bit for bit), on
    the 150 N m case that widens; for PP-ITSMC, which never widens, the
    widened margin is its envelope margin."""
    from prescribed.batch import run_batch

    cfg, cfg_dict, arm, plant, ref, eff, q0 = case
    envelope = cfg.pp_itsmc(arm)
    psi_inf = np.asarray(cfg_dict["pp_itsmc"]["psi_inf"], dtype=float)
    robust = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "torque_limit": 150.0})
    res, _ = _run(case, robust, torque_limit=150.0)
    assert res.status == "ok"
    col = lambda name: np.stack([res.log[f"{name}{i}"] for i in (1, 2, 3)], 1)  # noqa: E731
    t, e, psi, w = res.log["t"], col("e"), col("psi"), col("widen")
    W = w * psi_inf
    oracle_margin = np.where(e >= 0, 1.0 - e / (psi + W), 1.0 + e / (psi + W)).min(axis=0)
    back = 1e-3 * psi_inf
    outside = np.abs(e) >= psi + back
    oracle_t = np.array([t[np.flatnonzero(outside[:, j])[-1]] if outside[:, j].any() else -1.0 for j in range(3)])
    assert np.any(np.abs(e) >= psi) and W.max() > 0  # it left psi and widened
    batch = run_batch(plant.model, [pp.ClosedLoop(robust, ref, eff, torque_limit=150.0)], [0], q0, np.zeros(3),
                      STEPS, envelope, 0.5)
    assert batch.status == ["ok"]
    np.testing.assert_allclose(batch.metrics["widened_envelope_margin"][0], oracle_margin, rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(batch.metrics["t_outside"][0], oracle_t)
    assert np.all(oracle_margin > 0)  # the true error stayed inside psi + W
    assert np.all(batch.metrics["envelope_margin"][0] <= batch.metrics["widened_envelope_margin"][0])
    paper = run_batch(plant.model, [pp.ClosedLoop(cfg.pp_itsmc(arm), ref, eff)], [0], q0, np.zeros(3), STEPS,
                      envelope, 0.5)
    np.testing.assert_allclose(paper.metrics["widened_envelope_margin"][0], paper.metrics["envelope_margin"][0],
                               rtol=1e-12)


def test_the_widening_is_bounded_by_the_clamped_acceleration():
    """Fix 5's bound on W, derived in docs/pp_itsmc_robust.md: the
    compensator chi'' + 2 w chi' + w^2 chi = da from rest has |chi| <= A/w^2
    and |chi'| <= 2A/(e w) (the L1 norms of t e^{-wt} and of its
    derivative), so every W the rule states is at most
    c A / w^2, c = (1 + 2/e) exp(-(2/e)/(1 + 2/e)) = 1.13605..., with A the
    largest |da| so far. The constant is the maximum of its bounding function
    (checked on a grid), and the bound holds at every step of the 150 N m
    MuJoCo case, with the largest |da| read from the controller's state."""
    import mujoco

    c = (1 + 2 / math.e) * math.exp(-(2 / math.e) / (1 + 2 / math.e))
    w = 20.0
    tau = np.linspace(0.0, 1.0, 200001)
    grid = ((1 / w**2 + (2 / (math.e * w) + 1 / w) * tau) * np.exp(-w * tau)).max() * w**2
    assert grid == pytest.approx(c, rel=1e-9) and c == pytest.approx(1.1360548, abs=1e-7)
    # The L1 norms, by quadrature.
    t = np.linspace(0.0, 3.0, 600001)
    h, dh = t * np.exp(-w * t), (1 - w * t) * np.exp(-w * t)
    assert np.trapezoid(h, t) == pytest.approx(1 / w**2, rel=1e-6)
    assert np.trapezoid(np.abs(dh), t) == pytest.approx(2 / (math.e * w), rel=1e-5)

    exp = pp.Experiment.load()
    cfg, cfg_dict = exp.cfg, exp.cfg_dict
    arm = pp.Arm.default()
    steps = 1500
    plant = MujocoPlant.build(PlantParams(mass_scale=1.3), DEFAULT_MJCF, timestep=0.001,
                              nuserdata=userdata_size(3, 1))
    ref = cfg.trajectory(arm).tabulated(0.001, steps + 1)
    eff = cfg.plant_effects(3).tabulated(0.001, steps + 1)
    robust = pp.PpItsmcRobust(arm, **{**cfg_dict["pp_itsmc"], "torque_limit": 150.0})
    omega = float(robust.params()["widen_recovery"])
    psi_inf = np.asarray(cfg_dict["pp_itsmc"]["psi_inf"], dtype=float)
    names = [name for name, _ in robust.state_names()]
    at = {f: names.index(f"{f}_1") for f in ("widen", "da")}
    cl = pp.ClosedLoop(robust, ref, eff, torque_limit=150.0)
    m = plant.model
    d = mujoco.MjData(m)
    q_ref0, _, _ = ref.reference(0.0)
    d.qpos[:] = q_ref0 + np.asarray(cfg_dict["run"]["q0_offset"], dtype=float)
    a_max, worst, peak = np.zeros(3), 0.0, 0.0
    for _ in range(steps):
        cl.step(d.time, d.qpos, d.qvel, d.ctrl, d.qfrc_applied)
        st = cl.state()
        a_max = np.maximum(a_max, np.abs(st[at["da"]:at["da"] + 3]))
        W = st[at["widen"]:at["widen"] + 3] * psi_inf
        peak = max(peak, float(W.max()))
        bound = c * a_max / omega**2
        worst = max(worst, float(np.max(np.where(bound > 0, W / np.where(bound > 0, bound, 1.0), 0.0))))
        assert np.all(W <= bound * (1 + 1e-9) + 1e-15), (d.time, W, bound)
        mujoco.mj_step(m, d)
    assert peak > 0 and 0.05 < worst <= 1.0  # it widened, and the bound is not vacuous


def test_heavy_plant_with_a_delay_is_predicted_to_fail_and_the_delay_predictor_holds_psi(case):
    """Fix 6 on sweep_harsh's heaviest kind of plant (mass x1.95, a 5 kg
    payload) with a 2 ms delay: the surface-loop check on the plant's gain
    (the smallest eigenvalue of M^-1 M^ at q0) finds no stable phi without
    the prediction and a band with it; in MuJoCo the robust controller
    without the prediction leaves psi within 3 s, with it it keeps psi on
    the true state at every step."""
    import mujoco

    cfg, cfg_dict, arm, _, ref, eff, q0 = case
    steps = 3000
    plant = MujocoPlant.build(PlantParams(mass_scale=1.95, payload_mass=5.0), DEFAULT_MJCF, timestep=0.001,
                              nuserdata=userdata_size(3, 2))
    plant.reset(q0, np.zeros(3))
    mujoco.mj_forward(plant.model, plant.data)
    m = np.zeros((3, 3))
    mujoco.mj_fullM(plant.model, plant.data, m)
    b = float(np.min(np.linalg.eigvals(np.linalg.solve(m, arm.mass_matrix(q0))).real))
    assert 0.2 < b < 0.35, b
    ref = cfg.trajectory(arm).tabulated(0.001, steps + 1)
    eff = cfg.plant_effects(3).tabulated(0.001, steps + 1)
    envelope = cfg.pp_itsmc(arm)
    base = {**cfg_dict["pp_itsmc"], "cap_delay": 2}
    late = pp.PpItsmcRobust(arm, **base, compensator_delay=2)
    predicted = pp.PpItsmcRobust(arm, **base, delay_prediction=2)
    check_late, check_pred = late.surface_loop(0.001, b, delay=2), predicted.surface_loop(0.001, b, delay=2)
    assert not check_late["holds"] and "psi will be lost" in check_late["message"]
    assert check_pred["holds"] and check_pred["predicted"], check_pred
    assert late.surface_loop(0.001, 1.0, delay=2)["holds"]
    with pytest.raises(ValueError):
        late.surface_loop(0.001, 0.0)
    with pytest.raises(ValueError):
        predicted.surface_loop(0.001, 0.5, delay=3)  # predicts 2 of 3 periods
    runs = {}
    for name, ctrl in (("late", late), ("predicted", predicted)):
        res = run_episode(plant, pp.ClosedLoop(ctrl, ref, eff, delay_steps=2), steps, q0, np.zeros(3), ref,
                          envelope.psi, name)
        runs[name] = res
    assert runs["late"].status == "envelope_exit", runs["late"].status
    res = runs["predicted"]
    assert res.status == "ok" and res.data.shape[0] == steps
    e = np.stack([res.log[f"e{i}"] for i in (1, 2, 3)], 1)
    psi = np.stack([res.log[f"psi{i}"] for i in (1, 2, 3)], 1)
    assert np.all(np.abs(e) < psi)
