"""The Rust nominal model (prescribed.Arm) against MuJoCo on the same arm.

The controllers' model is the analytic chain of src/model (CRBA, RNEA,
forward kinematics); the plant is MuJoCo compiled from models/arm3dof. At
random states both must give the same M(q), C(q, qd) qd + g(q), g(q),
end-effector position and position Jacobian to 1e-9 relative. The scaled
plant of the experiment (mass_scale = 1.3, through MjSpec) must equal the
nominal chain scaled in Rust (`Arm.scaled(1.3)`).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

import prescribed as pp
from prescribed import mjcf
from prescribed.plant import build_plant_model

N_STATES = 120
RTOL = 1e-9
SEED = 20240611


def _states(n: int, seed: int = SEED):
    """Random (q, qd): angles over the full circle and beyond, fast velocities."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q = rng.uniform(-2.0 * math.pi, 2.0 * math.pi, 3)
        qd = rng.uniform(-5.0, 5.0, 3)
        yield q, qd


STATES = list(_states(N_STATES))


def _close(actual, desired, what):
    desired = np.asarray(desired)
    scale = max(float(np.max(np.abs(desired))), 1e-300)
    np.testing.assert_allclose(actual, desired, rtol=RTOL, atol=RTOL * scale, err_msg=what)


class _Mj:
    """A compiled model, its data and the end-effector site."""

    def __init__(self, m: mujoco.MjModel):
        self.m = m
        self.d = mujoco.MjData(m)
        self.site = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, mjcf.DEFAULT_SITE)
        assert self.site >= 0

    def at(self, q, qd):
        self.d.qpos[:] = q
        self.d.qvel[:] = qd
        mujoco.mj_forward(self.m, self.d)
        return self

    def mass_matrix(self):
        M = np.zeros((self.m.nv, self.m.nv))
        mujoco.mj_fullM(self.m, self.d, M)
        return M

    def bias(self):
        return self.d.qfrc_bias.copy()

    def site_pos(self):
        return self.d.site_xpos[self.site].copy()

    def jacobian(self):
        jacp = np.zeros((3, self.m.nv))
        jacr = np.zeros((3, self.m.nv))
        mujoco.mj_jacSite(self.m, self.d, jacp, jacr, self.site)
        return jacp


@pytest.fixture(scope="module")
def arm():
    return pp.Arm.default()


@pytest.fixture(scope="module")
def nominal():
    return _Mj(mjcf.build_model())


@pytest.fixture(scope="module")
def scaled_plant():
    # The plant exactly as the experiment builds it (prescribed.plant).
    return _Mj(build_plant_model(mjcf.PlantParams(mass_scale=1.3)))


def test_same_dimensions(arm, nominal):
    assert arm.dof == nominal.m.nv == nominal.m.nq == nominal.m.nu == 3


def test_states_are_varied():
    qs = np.array([q for q, _ in STATES])
    assert len(STATES) >= 100
    assert np.ptp(qs, axis=0).min() > 10.0  # covers more than a full turn per joint


@pytest.mark.parametrize("k", range(N_STATES))
def test_mass_matrix(arm, nominal, k):
    q, qd = STATES[k]
    M = arm.mass_matrix(q)
    assert M.shape == (3, 3) and M.dtype == np.float64
    _close(M, nominal.at(q, qd).mass_matrix(), f"M(q) at q={q}")
    np.testing.assert_array_equal(M, M.T)


@pytest.mark.parametrize("k", range(N_STATES))
def test_bias(arm, nominal, k):
    q, qd = STATES[k]
    _close(arm.bias(q, qd), nominal.at(q, qd).bias(), f"C q' + g at q={q}, qd={qd}")


@pytest.mark.parametrize("k", range(N_STATES))
def test_gravity(arm, nominal, k):
    q, _ = STATES[k]
    g_mj = nominal.at(q, np.zeros(3)).bias()
    _close(arm.gravity(q), g_mj, f"g at q={q}")
    _close(arm.bias(q, np.zeros(3)), g_mj, f"bias at qd = 0, q={q}")


@pytest.mark.parametrize("k", range(N_STATES))
def test_coriolis_is_bias_minus_gravity(arm, nominal, k):
    q, qd = STATES[k]
    mj = nominal.at(q, qd).bias() - nominal.at(q, np.zeros(3)).bias()
    _close(arm.coriolis(q, qd), mj, f"C q' at q={q}, qd={qd}")


@pytest.mark.parametrize("k", range(N_STATES))
def test_end_effector(arm, nominal, k):
    q, qd = STATES[k]
    p = arm.end_effector(q)
    assert p.shape == (3,)
    _close(p, nominal.at(q, qd).site_pos(), f"end effector at q={q}")


def test_end_effector_many(arm, nominal):
    qs = np.array([q for q, _ in STATES])
    ps = arm.end_effector_many(qs)
    assert ps.shape == (len(STATES), 3)
    for k, q in enumerate(qs):
        _close(ps[k], nominal.at(q, np.zeros(3)).site_pos(), f"end_effector_many row {k}")


@pytest.mark.parametrize("k", range(N_STATES))
def test_jacobian(arm, nominal, k):
    q, qd = STATES[k]
    J = arm.jacobian(q)
    assert J.shape == (3, 3)
    _close(J, nominal.at(q, qd).jacobian(), f"position Jacobian at q={q}")


@pytest.mark.parametrize("k", range(0, N_STATES, 4))
def test_inverse_dynamics_matches_mj_rne(arm, nominal, k):
    q, qd = STATES[k]
    qdd = np.random.default_rng(k).uniform(-10, 10, 3)
    mj = nominal.at(q, qd)
    mj.d.qacc[:] = qdd
    mujoco.mj_inverse(mj.m, mj.d)
    _close(arm.inverse_dynamics(q, qd, qdd), mj.d.qfrc_inverse, f"RNEA at q={q}")


# ----- the scaled plant of the experiment -----------------------------------


def test_scaled_plant_masses(nominal, scaled_plant):
    np.testing.assert_allclose(scaled_plant.m.body_mass, 1.3 * nominal.m.body_mass, rtol=1e-15)
    np.testing.assert_allclose(scaled_plant.m.body_inertia, 1.3 * nominal.m.body_inertia, rtol=1e-15)
    np.testing.assert_array_equal(scaled_plant.m.body_ipos, nominal.m.body_ipos)


@pytest.mark.parametrize("k", range(0, N_STATES, 2))
def test_scaled_plant_equals_scaled_arm(arm, scaled_plant, k):
    q, qd = STATES[k]
    scaled = arm.scaled(1.3)
    mj = scaled_plant.at(q, qd)
    _close(scaled.mass_matrix(q), mj.mass_matrix(), f"scaled M at q={q}")
    _close(scaled.bias(q, qd), mj.bias(), f"scaled bias at q={q}, qd={qd}")
    _close(scaled.gravity(q), scaled_plant.at(q, np.zeros(3)).bias(), f"scaled g at q={q}")
    # Kinematics do not change with the masses.
    _close(scaled.end_effector(q), arm.end_effector(q), "scaled end effector")


@pytest.mark.parametrize("k", range(0, N_STATES, 6))
def test_scaling_is_linear(arm, k):
    q, qd = STATES[k]
    scaled = arm.scaled(1.3)
    _close(scaled.mass_matrix(q), 1.3 * arm.mass_matrix(q), "M scales by 1.3")
    _close(scaled.bias(q, qd), 1.3 * arm.bias(q, qd), "bias scales by 1.3")
