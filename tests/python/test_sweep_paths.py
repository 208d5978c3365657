"""A sweep samples any key of a controller's table by its path, with no code
for the key (issue #18, point 2): ``[params.pp_itsmc] mu = {...}``.

Each sample's controller is built from the experiment with that key set to
the sample's value, so a sample's log is the log of ``prescribed.run`` on an
experiment file that says that value; the key's draws come from a stream
fixed by its path, so adding it changes no other parameter's draws; and a
table or key the experiment does not have, or a value its schema refuses,
is an error naming the sweep file, the line and the key.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import tomlkit

import prescribed
from prescribed.resources import CONFIGS_DIR
from prescribed.sweep.config import SweepConfigError, parse_sweep_config
from prescribed.sweep.runner import run_sweep
from prescribed.sweep.sampling import draw_sample

MU = [1.0, 3.0]


def _sweep(params: str, samples: int = 2, controllers: str = '["itsmc", "pp_itsmc"]') -> str:
    return (f'[sweep]\nexperiment = "{CONFIGS_DIR / "paper.toml"}"\nseed = 3\nsamples = {samples}\n'
            f"controllers = {controllers}\nduration = 0.3\ntransient = 0.1\nworst_cases = {samples}\n\n"
            f"{params}")


BY_PATH = "[params.pp_itsmc]\nmu = { dist = \"grid\", values = [1.0, 3.0] }\n"


def test_a_sweep_over_pp_itsmc_mu_by_path_is_the_run_with_that_mu(tmp_path: Path) -> None:
    cfg = parse_sweep_config(_sweep(BY_PATH), "mu.toml")
    assert [p.name for p in cfg.params if p.given] == ["pp_itsmc.mu"]
    res = run_sweep(cfg, tmp_path / "sweep", progress=False, figures=False, report=False, threads=1)
    assert list(res.summary["pp_itsmc.mu"][res.summary["controller"] == "PP-ITSMC"]) == MU
    logs = []
    for i, mu in enumerate(MU):
        doc = tomlkit.parse((CONFIGS_DIR / "paper.toml").read_text())
        doc["pp_itsmc"]["mu"] = mu
        doc["run"]["duration"], doc["run"]["transient"] = 0.3, 0.1
        exp = tmp_path / f"paper-mu{mu:g}.toml"
        exp.write_text(tomlkit.dumps(doc))
        prescribed.run(exp, out=tmp_path / f"run{i}", progress=False, write_figures=False)
        for stem in ("itsmc", "pp_itsmc"):
            log = (tmp_path / "sweep" / "worst" / f"{stem}-sample-{i:05d}.csv").read_bytes()
            assert log == (tmp_path / f"run{i}" / f"{stem}.csv").read_bytes(), (stem, mu)
        logs.append((tmp_path / f"run{i}" / "pp_itsmc.csv").read_bytes())
    assert logs[0] != logs[1]  # the key reached the controller
    # ITSMC has no mu: its motion is the same in both samples; only the
    # psi(t) it is judged against (PP-ITSMC's envelope) moved with mu
    a, b = (_csv(tmp_path / f"run{i}" / "itsmc.csv") for i in range(2))
    psi = [k for k, c in enumerate(a[0]) if c.startswith("psi")]
    assert psi and a[0] == b[0]
    keep = [k for k in range(len(a[0])) if k not in psi]
    assert np.array_equal(a[1][:, keep], b[1][:, keep]) and not np.array_equal(a[1][:, psi], b[1][:, psi])


def _csv(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def test_a_key_by_path_changes_no_other_draw() -> None:
    named = '[params]\nmass_scale = { dist = "uniform", low = 1.0, high = 1.5 }\n'
    plain = parse_sweep_config(_sweep(named, samples=4), "a.toml")
    both = parse_sweep_config(_sweep(named + "\n" + BY_PATH.replace("grid\", values = [1.0, 3.0]",
                                                                 "uniform\", low = 1.0, high = 3.0"),
                                     samples=4), "b.toml")
    for i in range(4):
        assert draw_sample(plain, i).row(plain)["mass_scale"] == draw_sample(both, i).row(both)["mass_scale"]
    mus = {draw_sample(both, i).row(both)["pp_itsmc.mu"] for i in range(4)}
    assert len(mus) == 4 and all(1.0 <= m <= 3.0 for m in mus)


@pytest.mark.parametrize("params, key, words", [
    ("[params.ppc]\nk = 1.0\n", "params.ppc", "controllers: itsmc, pp_itsmc"),
    ("[params.pp_itsmc]\nnope = 1.0\n", "params.pp_itsmc.nope", "not a key of the experiment's [pp_itsmc]"),
    ("[params.pp_itsmc]\nmu = { dist = \"grid\", values = [1.0, -2.0] }\n", "params.pp_itsmc.mu", "-2: "),
    ("[params.pp_itsmc]\nmu = { dist = \"uniform\", low = 1.0 }\n", "params.pp_itsmc.mu", "high"),
])
def test_a_bad_key_by_path_names_the_file_line_and_key(params: str, key: str, words: str) -> None:
    text = _sweep(params)
    with pytest.raises(SweepConfigError) as info:
        parse_sweep_config(text, "bad.toml")
    msg = str(info.value)
    line = next(i for i, x in enumerate(text.splitlines(), 1) if x.startswith("[params."))
    assert msg.startswith("bad.toml, line ") and key in msg and words in msg, msg
    assert int(msg.split("line ")[1].split(":")[0]) >= line, msg
    assert isinstance(info.value, ValueError)


def test_a_controller_s_fixed_gains_are_checked_together() -> None:
    # CTC's gains scaled by kappa = 4 (kp x16, kd x4, ki x64) satisfy Routh's
    # ki < kd kp together, not one at a time against the experiment's others.
    ok = "[params.ctc]\nkp = 4800.0\nkd = 120.0\nki = 64000.0\n"
    cfg = parse_sweep_config(_sweep(ok, controllers='["ctc"]'), "ctc.toml")
    assert {p.name: p.value[0] for p in cfg.params if p.name.startswith("ctc.")} == \
        {"ctc.kp": 4800.0, "ctc.kd": 120.0, "ctc.ki": 64000.0}
    bad = "[params.ctc]\nkp = 4800.0\nkd = 120.0\nki = 600000.0\n"
    with pytest.raises(SweepConfigError, match=r"params\.ctc\.ki: 600000: .*kd \* kp = 576000"):
        parse_sweep_config(_sweep(bad, controllers='["ctc"]'), "ctc.toml")
