"""The robust sampled-data certificate of the surface loop (issue #19,
point 7; ``prescribed.certificate``, ``tools/surface_certificate.py``).

Identities first (the loop matrix is affine in (1, b, b phi, phi, phi^2);
the convex weights reproduce A(b, phi) from a cell's vertex matrices), then
the committed result re-checked with numpy alone: each certified box's P
decreases at every vertex with a margin far above the rounding of the
check, and each switching sequence it reports as growing does grow."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from prescribed.certificate import Box, affine_parts, check, convex_weights, vertex_matrices
from prescribed.sweep import plants
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.sampling import draw_sample
from prescribed.resources import CONFIGS_DIR

ROOT = Path(__file__).resolve().parents[2]
RESULT = ROOT / "results" / "analysis" / "surface_certificate.json"


@pytest.fixture(scope="module")
def loop():
    cfg = load_sweep_config(CONFIGS_DIR / "eval_harsh_all.toml")
    c = plants.Setup(cfg).controller(draw_sample(cfg, 0), "pp_itsmc_robust")
    return lambda b, phi: np.asarray(c.surface_loop_matrix(float(cfg.dt), b, 2, phi))


def test_the_loop_matrix_is_affine_in_b_b_phi_phi_and_phi_squared(loop) -> None:
    rng = np.random.default_rng(5)
    pts = [(rng.uniform(0.28, 2), rng.uniform(4, 12)) for _ in range(7)]
    x = np.array([[1, b, b * p, p, p * p] for b, p in pts])
    y = np.array([loop(b, p).ravel() for b, p in pts])
    coef = np.linalg.lstsq(x[:5], y[:5], rcond=None)[0]
    for (b, p), row in zip(pts[5:], y[5:]):
        assert np.allclose(np.array([1, b, b * p, p, p * p]) @ coef, row, rtol=0, atol=1e-9 * np.abs(row).max())
    # A_phiphi is the phi^2 coefficient, whatever b and the step.
    assert np.allclose(affine_parts(loop, 0.5, 6.0, 1.0), coef[4].reshape(loop(1, 5).shape), atol=1e-8)
    assert np.allclose(affine_parts(loop, 1.7, 9.0, 0.3), coef[4].reshape(loop(1, 5).shape), atol=1e-8)


def test_every_point_of_the_box_is_a_convex_combination_of_its_cell_s_vertices(loop) -> None:
    box = Box((0.28, 2.0), (4.06, 12.07), 3, 2)
    verts = vertex_matrices(loop, box)
    assert len(verts) == 8 * 3 * 2
    rng = np.random.default_rng(11)
    for _ in range(20):
        b, p = float(np.exp(rng.uniform(*np.log(box.b)))), float(np.exp(rng.uniform(*np.log(box.phi))))
        cell, w = convex_weights(box, b, p)
        assert np.all(w >= -1e-15) and abs(w.sum() - 1) < 1e-12
        a = sum(wi * verts[8 * cell + k] for k, wi in enumerate(w))
        assert np.allclose(a, loop(b, p), rtol=0, atol=1e-9 * np.abs(loop(b, p)).max())


def test_a_bad_box_is_refused() -> None:
    with pytest.raises(ValueError, match="0 < b0 < b1"):
        Box((2.0, 0.28), (4.0, 12.0), 1, 1).edges()
    with pytest.raises(ValueError, match="at least one cell"):
        Box((0.28, 2.0), (4.0, 12.0), 0, 1).edges()


def test_the_committed_certificates_hold_with_numpy_alone(loop) -> None:
    doc = json.loads(RESULT.read_text())
    scale = np.asarray(doc["scale"])
    certified = [b for b in doc["boxes"] if b["certified"]]
    assert certified, "the committed result certifies no box"
    for box in certified:
        bx = Box(tuple(box["b"]), tuple(box["phi"]), *box["cells"])
        verts = vertex_matrices(loop, bx)
        p = np.asarray(box["p_balanced"])
        chk = check(p, verts, scale)
        assert chk["holds"] and chk["min_eig_p"] > 0.99
        # The margin is far above what rounding can move: |d(W'PW)| <= 2 |W| |P| |dW| + |P| |dW|^2,
        # with |dW| bounded generously by 1e-9 |W|.
        w_norm = max(np.linalg.norm((a * scale[None, :]) / scale[:, None], 2) for a in verts)
        dw = 1e-9 * w_norm
        assert -chk["max_eig_decrease"] > 100 * (2 * w_norm * chk["max_eig_p"] * dw + chk["max_eig_p"] * dw**2)


def test_the_boxes_without_a_certificate_have_a_growing_switching(loop) -> None:
    doc = json.loads(RESULT.read_text())
    design = next(b for b in doc["boxes"] if b["name"] == "design box")
    assert not design["certified"]
    for box in doc["boxes"]:
        sw = box["switching"]
        if sw["growth_per_step"] <= 1.0:
            continue
        assert not box["certified"]
        a1, a2 = loop(*sw["first"]), loop(*sw["second"])
        prod = np.linalg.matrix_power(a2, sw["steps_second"]) @ np.linalg.matrix_power(a1, sw["steps_first"])
        growth = max(abs(np.linalg.eigvals(prod))) ** (1 / (sw["steps_first"] + sw["steps_second"]))
        assert growth == pytest.approx(sw["growth_per_step"], rel=1e-9) and growth > 1.0
        # Each matrix alone is stable: the growth is the switching's.
        assert max(abs(np.linalg.eigvals(a1))) < 1 and max(abs(np.linalg.eigvals(a2))) < 1
        assert box["phi"][0] <= sw["first"][1] <= box["phi"][1] and box["b"][0] <= sw["second"][0] <= box["b"][1]
    assert design["switching"]["growth_per_step"] > 1.0


def test_the_matrix_binding_refuses_bad_input_naming_it() -> None:
    from prescribed import Arm, PpItsmcRobust

    c = PpItsmcRobust(Arm.default())
    for kw, key in [({"phi": float("nan")}, "phi"), ({"phi": -1.0}, "phi"), ({"plant_gain": 0.0}, "plant_gain"),
                    ({"dt": float("inf")}, "dt")]:
        args = {"dt": 0.001, "plant_gain": 1.0, "delay": 0, "phi": 5.0} | kw
        with pytest.raises(ValueError, match=key):
            c.surface_loop_matrix(**args)
    assert c.surface_loop_matrix(0.001, 1.0, 0, 5.0).shape == (4, 4)
