"""Robot files as their makers publish them: MuJoCo Menagerie (issue #20, point 4).

Three Menagerie arm files, meshes stripped (``tests/data/menagerie/``, where
they came from in its README), covering each limit convention and servo kind:

- Franka FR3: joint ``actuatorfrcrange`` (87 and 12 N m), ``position``
  servos, joint damping, friction loss and armature;
- Franka Panda with its hand: actuator ``forcerange`` (87 and 12 N m),
  ``general`` servos with ``biastype="affine"``, and a gripper (two slide
  joints, a tendon, an equality and a tendon actuator) that ``[model]
  joints`` locks;
- Kinova Gen3: actuator ``forcerange`` (105 and 52 N m), ``position`` servos.

For each: the nominal model of ``Arm.from_mjcf`` against MuJoCo's (``M(q)``
by ``mj_fullM``, the bias by ``qfrc_bias``, the end effector) at random
states to 1e-10; the torque limits as read against the numbers in the file;
no limit left for MuJoCo to apply silently in the compiled plant; and a
short ``prescribed.run`` from the file's ``home`` keyframe with ``[loop]
torque_limit = "model"`` in which PP-ITSMC keeps |e| < psi at every logged
step. Also: which of the file's joint effects the nominal model knows
(none: damping and friction loss are plant effects only), keyframe names in
``[reference]`` and their errors.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import pytest

import prescribed
from prescribed import Arm, Experiment
from prescribed.actuators import ActuatorError, torque_motors
from prescribed.nominal import chain_from_mjcf
from prescribed.plant import MujocoPlant, PlantError

DATA = Path(__file__).resolve().parents[1] / "data" / "menagerie"

#: name -> (end effector (a tool site, or a body), dof, the file's torque limits
#: per joint (N m), where they come from)
FILES: dict[str, tuple[str, int, list[float], str]] = {
    "fr3": ("attachment_site", 7, [87.0] * 4 + [12.0] * 3, "joint actuatorfrcrange"),
    "panda": ("hand", 7, [87.0] * 4 + [12.0] * 3, "actuator forcerange"),
    "gen3": ("pinch_site", 7, [105.0] * 4 + [52.0] * 3, "actuator forcerange"),
}
NAMES = sorted(FILES)
#: The arm's hinges of a file with more joints (``[model] joints``); the others are locked.
JOINTS: dict[str, list[str]] = {"panda": [f"joint{i}" for i in range(1, 8)]}


def _path(name: str) -> Path:
    return DATA / f"{name}.xml"


# ----- the files themselves ----------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_the_file_is_as_published_without_meshes(name: str) -> None:
    m = mujoco.MjModel.from_xml_path(str(_path(name)))
    ee, dof, _, _ = FILES[name]
    assert m.nmesh == 0 and m.ntex == 0
    if name in JOINTS:  # an arm with a gripper: more joints and actuators than the arm's
        assert m.njnt > dof and m.nu > dof and m.ntendon > 0 and m.neq > 0
    else:
        assert m.nq == m.nv == m.nu == dof
    assert (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, ee) >= 0
            or mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, ee) >= 0)
    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "home") >= 0
    # every moving body carries its own <inertial>: the dynamics do not hang on geoms
    moving = [b for b in range(1, m.nbody) if m.body_jntnum[b] > 0]
    assert len(moving) == m.njnt and np.all(m.body_mass[moving] > 0)
    assert m.ngeom == _path(name).read_text().split("<worldbody>")[1].count("<geom ")


def test_the_files_cover_every_limit_convention_and_servo_kind() -> None:
    seen = set()
    for name in NAMES:
        m = mujoco.MjModel.from_xml_path(str(_path(name)))
        if m.jnt_actfrclimited.any():
            seen.add("actuatorfrcrange")
        if m.actuator_forcelimited.any():
            seen.add("forcerange")
        for a in range(m.nu):
            if m.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_AFFINE:
                # MuJoCo compiles <position> and <general biastype="affine"> alike
                # (gain kp, bias -kp q - kv q'); the XML says which it was.
                seen.add("affine servo")
    text = {n: _path(n).read_text() for n in NAMES}
    assert any("<position " in t for t in text.values())
    assert any('<general ' in t and 'biastype="affine"' in t for t in text.values())
    assert seen == {"actuatorfrcrange", "forcerange", "affine servo"}


# ----- the nominal model against MuJoCo ----------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_from_mjcf_dynamics_match_mujoco_at_random_states(name: str) -> None:
    """Against the file as published, compiled by MuJoCo with nothing locked:
    a gripper's joints sit at ``qpos0`` and rest, where the arm's block of
    ``M(q)`` and of the bias is what a locked gripper gives."""
    ee, dof, _, _ = FILES[name]
    m = mujoco.MjModel.from_xml_path(str(_path(name)))
    d = mujoco.MjData(m)
    arm = Arm.from_mjcf(_path(name), end_effector=ee, joints=JOINTS.get(name))
    assert arm.dof == dof
    jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in JOINTS.get(name, [])] or list(range(dof))
    qa, va = m.jnt_qposadr[jid], m.jnt_dofadr[jid]
    rng = np.random.default_rng(20)
    s = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, ee)
    full = np.zeros((m.nv, m.nv))
    for _ in range(25):
        q = rng.uniform(-math.pi, math.pi, dof)
        qd = rng.uniform(-2.0, 2.0, dof)
        d.qpos[:], d.qvel[:] = m.qpos0, 0.0
        d.qpos[qa], d.qvel[va] = q, qd
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        full_arm, bias_arm = full[np.ix_(va, va)], d.qfrc_bias[va]
        M = arm.mass_matrix(q)
        b = arm.bias(q, qd)
        np.testing.assert_allclose(M, full_arm, rtol=0, atol=1e-10 * (1 + np.abs(full_arm).max()))
        np.testing.assert_allclose(b, bias_arm, rtol=0, atol=1e-10 * (1 + np.abs(bias_arm).max()))
        tip = d.site_xpos[s] if s >= 0 else d.xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, ee)]
        np.testing.assert_allclose(arm.end_effector(q), tip, rtol=0, atol=1e-10)


def test_the_nominal_model_does_not_know_damping_or_friction_loss_unless_told() -> None:
    """Joint damping and friction loss in the file are plant effects; the
    nominal model knows them only when asked (``Arm.from_mjcf(...,
    damping=True, frictionloss=True)``, an experiment's ``[model]
    nominal_knows``).

    By default the FR3's nominal model is the same with its damping and
    friction loss multiplied by 100, and its bias is MuJoCo's ``qfrc_bias``
    (Coriolis and gravity). Told, its bias adds MuJoCo's damper force
    exactly (``qfrc_bias - qfrc_damper``) and ``f sign(q')``, which is
    MuJoCo's friction-loss force on a joint that slides on (not near a
    reversal, where its soft constraint is less than ``f``)."""
    path = _path("fr3")
    spec = mujoco.MjSpec.from_file(str(path))
    m0 = spec.copy().compile()
    assert np.all(m0.dof_damping > 0) and np.all(m0.dof_frictionloss > 0)
    for j in spec.joints:
        j.damping = 100.0 * j.damping
        j.frictionloss = 100.0 * j.frictionloss
    heavy = spec.compile()
    assert np.allclose(heavy.dof_damping, 100.0 * m0.dof_damping)
    a0 = Arm.from_mjcf(m0, end_effector="attachment_site")
    a1 = Arm.from_mjcf(heavy, end_effector="attachment_site")
    assert a0.to_toml() == a1.to_toml()
    links = chain_from_mjcf(m0, end_effector="attachment_site")["links"]
    assert not any(k in link for link in links for k in ("damping", "frictionloss", "friction"))
    d = mujoco.MjData(m0)
    q = np.array(m0.key_qpos[0])
    qd = np.linspace(-1.0, 1.2, 7)
    d.qpos[:], d.qvel[:] = q, qd
    mujoco.mj_forward(m0, d)
    np.testing.assert_allclose(a0.bias(q, qd), d.qfrc_bias, rtol=0, atol=1e-9)
    # MuJoCo's damping force on the plant, -b q', is not in the nominal bias
    np.testing.assert_allclose(d.qfrc_damper, -m0.dof_damping * qd, rtol=1e-12)
    assert np.abs(a0.bias(q, qd) - (d.qfrc_bias - d.qfrc_passive)).max() > 0.1

    # Told: the switch, one effect at a time and both.
    damped = Arm.from_mjcf(m0, end_effector="attachment_site", damping=True)
    np.testing.assert_allclose(damped.bias(q, qd), d.qfrc_bias - d.qfrc_damper, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(damped.mass_matrix(q), a0.mass_matrix(q))
    both = Arm.from_mjcf(m0, end_effector="attachment_site", damping=True, frictionloss=True)
    expected = d.qfrc_bias - d.qfrc_damper + m0.dof_frictionloss * np.sign(qd)
    np.testing.assert_allclose(both.bias(q, qd), expected, rtol=0, atol=1e-9)
    # f sign(q') is MuJoCo's friction-loss force on a joint that slides on
    # (a soft constraint: it saturates at f; near a reversal it is not f sign(q'))
    one = mujoco.MjModel.from_xml_string(
        '<mujoco><option gravity="0 0 0"/><worldbody><body>'
        '<inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>'
        '<joint axis="0 0 1" frictionloss="0.5"/></body></worldbody></mujoco>')
    d1 = mujoco.MjData(one)
    for v, push in ((1.0, 2.0), (-1.0, -2.0), (1.0, 0.0), (-0.5, 0.0)):
        d1.qvel[:], d1.qfrc_applied[:] = v, push
        mujoco.mj_forward(one, d1)
        np.testing.assert_allclose(d1.qfrc_constraint, [-0.5 * np.sign(v)], rtol=1e-9)
    fl = Arm.from_mjcf(m0, end_effector="attachment_site", frictionloss=True)
    assert "frictionloss" in fl.to_toml() and "damping" not in fl.to_toml()


def test_nominal_knows_in_the_experiment_file(tmp_path: Path) -> None:
    p = _experiment(tmp_path, "fr3", _sines(7))
    p.write_text(p.read_text().replace("[plant]", 'nominal_knows = ["damping", "frictionloss"]\n\n[plant]'))
    exp = Experiment.load(p)
    m = mujoco.MjModel.from_xml_path(str(_path("fr3")))
    want = Arm.from_mjcf(m, end_effector="attachment_site", damping=True, frictionloss=True)
    assert exp.arm.to_toml() == want.to_toml()
    assert exp.cfg_dict["model"]["nominal_knows"] == ["damping", "frictionloss"]
    # the default leaves the key out of the resolved file (results stay byte-identical)
    plain = Experiment.load(_experiment(tmp_path, "gen3", _sines(7)))
    assert "nominal_knows" not in plain.cfg_dict["model"]


@pytest.mark.parametrize("value, words", [
    ('["mass"]', "unknown variant `mass`"),
    ('["damping", "damping"]', "names an effect twice"),
    ('"damping"', "nominal_knows"),
])
def test_a_bad_nominal_knows_names_the_file_line_and_key(tmp_path: Path, value: str, words: str) -> None:
    p = _experiment(tmp_path, "fr3", _sines(7))
    p.write_text(p.read_text().replace("[plant]", f"nominal_knows = {value}\n\n[plant]"))
    line = next(i for i, x in enumerate(p.read_text().splitlines(), 1) if x.startswith("nominal_knows"))
    with pytest.raises(ValueError) as info:
        Experiment.load(p)
    msg = str(info.value)
    assert str(p) in msg and f"line {line}" in msg and words in msg, msg


# ----- the limits, and none left to MuJoCo --------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_the_file_torque_limits_are_read(name: str) -> None:
    site, dof, limits, source = FILES[name]
    plant = MujocoPlant.build(path=_path(name), end_effector=site, joints=JOINTS.get(name))
    np.testing.assert_array_equal(plant.torque_limit, limits)
    assert plant.motors is not None
    assert plant.motors.limit_source == (source,) * dof
    m0 = mujoco.MjModel.from_xml_path(str(_path(name)))
    names = tuple(mujoco.mj_id2name(m0, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(m0.nu))
    locked = plant.locked.actuators if plant.locked is not None else ()
    # every servo of the arm replaced, none read as a torque motor
    assert plant.motors.replaced == tuple(a for a in names if a not in locked)


@pytest.mark.parametrize("name", NAMES)
def test_no_limit_is_left_for_mujoco_to_apply_silently(name: str) -> None:
    site, dof, limits, _ = FILES[name]
    m0 = mujoco.MjModel.from_xml_path(str(_path(name)))
    assert m0.jnt_actfrclimited.any() or m0.actuator_forcelimited.any()  # the file had them
    plant = MujocoPlant.build(path=_path(name), end_effector=site, joints=JOINTS.get(name))
    m = plant.model
    assert not m.jnt_actfrclimited.any()
    assert not m.actuator_forcelimited.any()
    assert not m.actuator_ctrllimited.any()
    assert np.all(m.actuator_biastype == mujoco.mjtBias.mjBIAS_NONE)
    assert np.all(m.actuator_gainprm[:, 0] == 1.0) and np.all(m.actuator_gear[:, 0] == 1.0)
    assert not m.key_ctrl.any()  # the servos' targets are not torques
    # twice the file's limit on every joint reaches the joints unclamped
    d = plant.data
    plant.reset(m.key_qpos[0], np.zeros(dof))
    tau = 2.0 * np.array(limits) * np.where(np.arange(dof) % 2 == 0, 1.0, -1.0)
    d.ctrl[:] = tau
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(d.qfrc_actuator, tau, rtol=1e-12)


_ONE_JOINT = """
<mujoco>
  <worldbody>
    <body name="link">
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" axis="0 0 1" {joint}/>
      <site name="tip" pos="0.2 0 0"/>
    </body>
  </worldbody>
  <actuator>{actuator}</actuator>
</mujoco>
"""


@pytest.mark.parametrize(
    "joint, actuator, limit, source",
    [
        ('actuatorfrcrange="-30 30"', '<motor joint="j" ctrlrange="-50 50"/>', 30.0, "joint actuatorfrcrange"),
        ('actuatorfrcrange="-30 30"', '<motor joint="j" ctrlrange="-20 20"/>', 20.0, "actuator ctrlrange"),
        ('actuatorfrcrange="-30 30"', '<position joint="j" kp="100" forcerange="-10 10"/>', 10.0,
         "actuator forcerange"),
        ('actuatorfrcrange="-30 30"', '<position joint="j" kp="100" forcerange="-40 40"/>', 30.0,
         "joint actuatorfrcrange"),
        ("", '<general joint="j" gear="3" biastype="affine" gainprm="100" biasprm="0 -100 -10" '
             'forcerange="-5 5"/>', 15.0, "actuator forcerange"),
        ('actuatorfrcrange="-30 30"', "", 30.0, "joint actuatorfrcrange"),
    ],
)
def test_the_tighter_limit_wins_and_forcerange_is_times_the_gear(
    joint: str, actuator: str, limit: float, source: str
) -> None:
    spec = mujoco.MjSpec.from_string(_ONE_JOINT.format(joint=joint, actuator=actuator))
    report = torque_motors(spec)
    assert report.torque_limit == (limit,) and report.limit_source == (source,)
    m = spec.compile()
    assert not m.jnt_actfrclimited.any() and not m.actuator_forcelimited.any()


def test_an_asymmetric_actuatorfrcrange_is_refused_by_name() -> None:
    spec = mujoco.MjSpec.from_string(_ONE_JOINT.format(joint='actuatorfrcrange="-30 10"', actuator=""))
    with pytest.raises(ActuatorError, match="joint 'j': actuatorfrcrange"):
        torque_motors(spec)


@pytest.mark.parametrize("joint, actuator, what", [
    ('actuatorfrcrange="-30 30"', '<motor joint="j"/>', "actfrclimited"),
    ("", '<motor joint="j" forcerange="-5 5"/>', "forcelimited"),
])
def test_a_compiled_model_with_a_silent_limit_is_not_a_plant(joint: str, actuator: str, what: str) -> None:
    m = mujoco.MjModel.from_xml_string(_ONE_JOINT.format(joint=joint, actuator=actuator).replace(
        'name="tip"', 'name="end_effector"'))
    with pytest.raises(PlantError, match=what):
        MujocoPlant(m)


# ----- the experiment file: keyframes, and a run -------------------------


def _sines(dof: int, amp: float = 0.05) -> str:
    rows = ", ".join(f"[{amp}]" for _ in range(dof))
    omega = ", ".join("[3.0]" for _ in range(dof))
    return f'[reference]\nkind = "sines"\noffset = "home"\namplitude = [{rows}]\nomega = [{omega}]\n'


def _experiment(tmp_path: Path, name: str, reference: str, duration: float = 0.4) -> Path:
    site, dof, _, _ = FILES[name]
    text = (
        f"# {name} as Menagerie publishes it\n"
        "[run]\n"
        f"duration = {duration}\n"
        "dt = 0.001\n"
        "transient = 0.1\n"
        "q0_offset = 0.02\n"
        "qd0 = 0.0\n\n"
        "[model]\n"
        f'mjcf = "{_path(name)}"\n'
        f'end_effector = "{site}"\n'
        + (f"joints = {json.dumps(JOINTS[name])}\n" if name in JOINTS else "")
        + "\n"
        "[plant]\nfriction = false\ndisturbance = false\n\n"
        + reference
        + '\n[loop]\ntorque_limit = "model"\n'
    )
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize("name", NAMES)
def test_a_keyframe_name_stands_for_its_qpos(tmp_path: Path, name: str) -> None:
    _, dof, limits, _ = FILES[name]
    exp = Experiment.load(_experiment(tmp_path, name, _sines(dof)))
    m = mujoco.MjModel.from_xml_path(str(_path(name)))
    jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in JOINTS.get(name, [])] or list(range(dof))
    home = m.key_qpos[0][m.jnt_qposadr[jid]]
    np.testing.assert_array_equal(exp.cfg_dict["reference"]["offset"], home)
    np.testing.assert_array_equal(exp.cfg_dict["loop"]["torque_limit"], limits)
    q0, _ = exp.initial_state(exp.reference())
    np.testing.assert_allclose(q0, home + 0.02, rtol=0, atol=1e-12)


def test_other_keyframes_and_waypoints_take_names(tmp_path: Path) -> None:
    ref = ('[reference]\nkind = "waypoints"\ntimes = [0.0, 1.0, 2.0]\n'
           'points = ["home", "retract", "home"]\n')
    exp = Experiment.load(_experiment(tmp_path, "gen3", ref))
    m = mujoco.MjModel.from_xml_path(str(_path("gen3")))
    np.testing.assert_array_equal(exp.cfg_dict["reference"]["points"], m.key_qpos[[0, 1, 0]])


def test_an_unknown_keyframe_names_the_file_line_key_and_the_keyframes(tmp_path: Path) -> None:
    p = _experiment(tmp_path, "gen3", _sines(7).replace('"home"', '"hom"'))
    line = p.read_text().splitlines().index('offset = "hom"') + 1
    with pytest.raises(prescribed.ExperimentError) as info:
        Experiment.load(p)
    msg = str(info.value)
    assert str(p) in msg and f"line {line}," in msg and "`reference.offset`" in msg
    assert "no keyframe named 'hom'" in msg and "home, retract" in msg
    assert isinstance(info.value, ValueError)


def test_the_rust_schema_still_names_the_file_line_and_key_after_a_keyframe(tmp_path: Path) -> None:
    bad = _sines(7).replace("omega = [", "omega = [[3.0], ")  # 8 rows for 7 joints
    p = _experiment(tmp_path, "gen3", bad)
    with pytest.raises(ValueError) as info:
        Experiment.load(p)
    msg = str(info.value)
    assert str(p) in msg and "<string>" not in msg and "reference" in msg, msg


def _run(tmp_path: Path, name: str) -> Any:
    p = _experiment(tmp_path, name, _sines(FILES[name][1]))
    return prescribed.run(p, out=tmp_path / "out", progress=False, write_figures=False)


@pytest.mark.parametrize("name", NAMES)
def test_a_short_run_from_home_keeps_psi_with_the_file_limits(tmp_path: Path, name: str) -> None:
    _, dof, limits, _ = FILES[name]
    res = _run(tmp_path, name)
    pp = res.episodes["PP-ITSMC"]
    assert pp.ok, pp.message
    assert pp.data.shape[0] == 400
    e = pp.data[:, [pp.columns.index(f"e{i}") for i in range(1, dof + 1)]]
    psi = pp.data[:, [pp.columns.index(f"psi{i}") for i in range(1, dof + 1)]]
    assert np.all(np.isfinite(e)) and np.all(psi > 0)
    assert np.all(np.abs(e) < psi), f"max |e|/psi = {np.max(np.abs(e) / psi)}"
    for label, ep in res.episodes.items():  # the loop applied the file's limits to every controller
        assert ep.ok, f"{label}: {ep.message}"
        tau = ep.data[:, [ep.columns.index(f"tau{i}") for i in range(1, dof + 1)]]
        assert np.all(np.abs(tau) <= np.array(limits) * (1 + 1e-12)), label


def test_a_keyframe_takes_the_named_joints_positions(tmp_path: Path) -> None:
    joints = [f"fr3_joint{i}" for i in range(1, 8)]
    p = _experiment(tmp_path, "fr3", _sines(7))
    p.write_text(p.read_text().replace("[plant]", f"joints = {joints!r}\n\n[plant]".replace("'", '"')))
    exp = Experiment.load(p)
    m = mujoco.MjModel.from_xml_path(str(_path("fr3")))
    adr = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in joints]
    np.testing.assert_array_equal(exp.cfg_dict["reference"]["offset"], m.key_qpos[0][adr])
    assert exp.cfg_dict["model"]["joints"] == joints


# ----- a gripper: [model] joints locks the other joints -------------------


def test_a_gripper_is_locked_with_what_hangs_on_it() -> None:
    """Menagerie's Panda with its hand: two finger slide joints, the tendon
    that splits actuator8's force between them, and the equality that makes
    one finger mimic the other. Naming the arm's seven hinges locks the
    fingers at ``qpos0``, and takes what hangs on them with them."""
    m0 = mujoco.MjModel.from_xml_path(str(_path("panda")))
    plant = MujocoPlant.build(path=_path("panda"), end_effector="hand", joints=JOINTS["panda"])
    assert plant.locked is not None
    assert plant.locked.joints == ("finger_joint1", "finger_joint2")
    assert plant.locked.tendons == ("split",)
    assert plant.locked.actuators == ("actuator8",)
    assert plant.locked.equalities == ("#0",)  # the file's equality has no name
    m = plant.model
    assert m.nq == m.nv == m.nu == m.njnt == 7 and m.ntendon == 0 and m.neq == 0
    assert [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(7)] == JOINTS["panda"]
    # the keyframe keeps the arm's entries of the file's home posture
    np.testing.assert_array_equal(m.key_qpos[0], m0.key_qpos[0][:7])
    # nothing moved: the same bodies, masses and inertias (fingers welded where qpos0 puts them)
    assert m.nbody == m0.nbody
    np.testing.assert_array_equal(m.body_mass, m0.body_mass)
    np.testing.assert_array_equal(m.body_inertia, m0.body_inertia)
    d0 = mujoco.MjData(m0)
    mujoco.mj_forward(m0, d0)
    plant.reset(m.qpos0, np.zeros(7))
    mujoco.mj_forward(m, plant.data)
    np.testing.assert_allclose(plant.data.xpos, d0.xpos, rtol=0, atol=1e-15)


def test_the_nominal_model_of_a_gripper_is_the_same_locked_or_not() -> None:
    """``Arm.from_mjcf`` merges the locked fingers into the last link; it
    gives the same arm from the file and from the locked spec that the plant
    is built of (the one starting point, :func:`prescribed.plant.arm_spec`)."""
    from prescribed.plant import arm_spec

    a0 = Arm.from_mjcf(_path("panda"), joints=JOINTS["panda"], end_effector="hand")
    a1 = Arm.from_mjcf(arm_spec(_path("panda"), None, JOINTS["panda"]).compile(), end_effector="hand")
    assert a0.to_toml() == a1.to_toml()


def test_a_gripper_file_without_joints_names_the_key_to_set(tmp_path: Path) -> None:
    p = _experiment(tmp_path, "panda", _sines(7))
    p.write_text("\n".join(x for x in p.read_text().splitlines() if not x.startswith("joints =")) + "\n")
    with pytest.raises(prescribed.ExperimentError) as info:
        Experiment.load(p)
    msg = str(info.value)
    assert str(p) in msg and "joints" in msg, msg


def test_an_unknown_joint_names_the_file_line_key_and_the_joints(tmp_path: Path) -> None:
    p = _experiment(tmp_path, "panda", _sines(7))
    p.write_text(p.read_text().replace('"joint7"', '"joint8"'))
    line = next(i for i, x in enumerate(p.read_text().splitlines(), 1) if x.startswith("joints ="))
    with pytest.raises(prescribed.ExperimentError) as info:
        Experiment.load(p)
    msg = str(info.value)
    assert str(p) in msg and f"line {line}," in msg and "`model.joints`" in msg, msg
    assert "no joint named 'joint8'" in msg and "finger_joint1" in msg, msg
    assert not (tmp_path / "out").exists()
