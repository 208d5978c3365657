"""What a sweep's controllers are told is the sweep file's own statement
(issues #18 and #19): ``design = "loop"`` (each sample's true loop, said
explicitly) or a ``[design]`` table (one frozen design for every sample).
Never filled from the samples behind the file's back: a sweep that runs
``pp_itsmc_robust`` without either is refused. A frozen design reaches the
controller while each sample's true loop reaches the plant."""

from __future__ import annotations

import tomllib

import pytest

from prescribed.resources import CONFIGS_DIR
from prescribed.sweep import plants
from prescribed.sweep.config import SweepConfigError, parse_sweep_config
from prescribed.sweep.runner import run_sweep
from prescribed.sweep.sampling import draw_sample

PARAMS = """
[params.loop]
delay_steps = { dist = "grid", values = [0, 1] }
noise_q = { dist = "grid", values = [0.0, 1e-6] }
"""


def _sweep(head: str = "", tail: str = "") -> str:
    return (f"{head}[sweep]\nexperiment = \"{CONFIGS_DIR / 'paper.toml'}\"\nseed = 4\nsamples = 4\n"
            'controllers = ["pp_itsmc", "pp_itsmc_robust"]\nduration = 0.3\ntransient = 0.1\n'
            f"{PARAMS}{tail}")


def _told(cfg, i: int) -> tuple[dict, dict]:
    setup = plants.Setup(cfg)
    s = draw_sample(cfg, i)
    loop = setup.loop(s, "pp_itsmc_robust")
    return setup.controller(s, "pp_itsmc_robust").params(), tomllib.loads(loop.config_toml())


def test_a_robust_sweep_must_say_what_it_is_told() -> None:
    text = _sweep()
    with pytest.raises(SweepConfigError) as info:
        parse_sweep_config(text, "s.toml")
    msg = str(info.value)
    line = text.splitlines().index('controllers = ["pp_itsmc", "pp_itsmc_robust"]') + 1
    assert msg.startswith(f"s.toml, line {line}: sweep.controllers: pp_itsmc_robust runs") and 'design = "loop"' in msg


def test_design_loop_tells_each_sample_its_true_loop() -> None:
    cfg = parse_sweep_config(_sweep('design = "loop"\n'), "s.toml")
    assert cfg.design == "loop"
    for i in range(4):
        s = draw_sample(cfg, i)
        told, loop = _told(cfg, i)
        assert told["delay_prediction"] == int(s.scalar("loop.delay_steps")) == loop["delay_steps"]
        assert told["sensor_sigma_q"] == s.scalar("loop.noise_q") == loop["noise_q"]


def test_a_frozen_design_reaches_the_controller_and_the_true_loop_the_plant(tmp_path) -> None:
    """Told 2 ms and the noise of the worst sample, on every sample; each
    sample's loop keeps its own delay (0 or 1 ms) and noise."""
    cfg = parse_sweep_config(_sweep(tail="\n[design]\ndelay_steps = 2\nnoise_q = 1e-6\n"), "s.toml")
    assert cfg.design == {"delay_steps": 2, "noise_q": 1e-6}
    seen = set()
    for i in range(4):
        s = draw_sample(cfg, i)
        told, loop = _told(cfg, i)
        assert told["delay_prediction"] == 2 and told["sensor_sigma_q"] == 1e-6
        assert loop["delay_steps"] == int(s.scalar("loop.delay_steps")) and loop["noise_q"] == s.scalar("loop.noise_q")
        seen.add(loop["delay_steps"])
    assert seen == {0, 1}
    res = run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=True, threads=1)
    assert len(res.summary["status"]) == 8
    readme = (tmp_path / "out" / "README.md").read_text()
    assert "one frozen design for every run" in readme and "`delay_steps = 2`" in readme


def test_the_readme_says_when_the_controller_was_told_the_truth(tmp_path) -> None:
    cfg = parse_sweep_config(_sweep('design = "loop"\n'), "s.toml")
    run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=True, threads=1)
    readme = (tmp_path / "out" / "README.md").read_text()
    assert "each run's true loop" in readme and "in-sample" in readme


@pytest.mark.parametrize("tail, key, words", [
    ("\n[design]\ndelay = 2\n", "design", "delay"),
    ("\n[design]\nseed = 2\n", "design", "seed"),
    ("\n[design]\nnoise_q = -1.0\n", "design.noise_q", "noise_q"),
])
def test_a_bad_design_names_the_file_line_and_key(tail: str, key: str, words: str) -> None:
    text = _sweep(tail=tail)
    with pytest.raises(SweepConfigError) as info:
        parse_sweep_config(text, "s.toml")
    msg = str(info.value)
    assert msg.startswith("s.toml, line ") and f": {key}" in msg and words in msg, msg


def test_a_design_the_schema_refuses_is_an_outcome_not_a_crash(tmp_path) -> None:
    """Told the true 4 ms control period and a model-error bound of 0.28,
    pp_itsmc_robust has no stable phi (its surface-loop floor is above its
    cap): the sample is recorded as `design_refused`, with the refusal, not
    run, never counted as kept; the 1 ms samples run."""
    text = (f"design = \"loop\"\n[sweep]\nexperiment = \"{CONFIGS_DIR / 'paper.toml'}\"\nseed = 4\nsamples = 2\n"
            'controllers = ["pp_itsmc", "pp_itsmc_robust"]\nduration = 0.2\ntransient = 0.1\nworst_cases = 2\n'
            "[params.loop]\ncontrol_period = { dist = \"grid\", values = [1, 4] }\n"
            "[params.pp_itsmc_robust]\nplant_gain_min = 0.28\n")
    cfg = parse_sweep_config(text, "s.toml")
    res = run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=True, threads=1)
    d = res.summary
    robust = d["controller"] == "PP-ITSMC-ROBUST"
    by_period = {float(p): str(st) for p, st in zip(d["loop.control_period"][robust], d["status"][robust])}
    assert by_period[4.0] == "design_refused" and by_period[1.0] == "ok"
    msg = d["message"][robust][d["loop.control_period"][robust] == 4.0][0]
    assert msg.startswith("design refused: pp_itsmc_robust:") and "plant_gain_min" in msg
    assert d["envelope_held"][robust][d["loop.control_period"][robust] == 4.0][0] == 0
    assert set(d["status"][~robust]) == {"ok"}  # PP-ITSMC runs in both samples
    readme = (tmp_path / "out" / "README.md").read_text()
    assert "design refused" in readme


def test_design_keys_are_sampled_by_path_and_reach_the_controller_only() -> None:
    """``[params.design] delay_steps``: each sample's controller is told its
    drawn delay (0, 2 or 4 steps) while the true loop keeps the sampled
    ``loop.delay_steps``; the two are drawn independently."""
    text = _sweep(tail='\n[params.design]\ndelay_steps = { dist = "grid", values = [0, 2, 4] }\n'
                       "\n[design]\nnoise_q = 1e-6\n").replace("samples = 4", "samples = 12")
    cfg = parse_sweep_config(text, "s.toml")
    pairs = set()
    for i in range(12):
        s = draw_sample(cfg, i)
        told, loop = _told(cfg, i)
        assert told["delay_prediction"] == int(s.scalar("design.delay_steps"))
        assert loop["delay_steps"] == int(s.scalar("loop.delay_steps"))
        assert told["sensor_sigma_q"] == 1e-6  # the design's own key, on every sample
        pairs.add((loop["delay_steps"], told["delay_prediction"]))
    assert pairs == {(d, t) for d in (0, 1) for t in (0, 2, 4)}


def test_a_pre_registered_criterion_is_judged_as_it_came_out(tmp_path) -> None:
    """``[expect]``: written before the run, reported pass or fail with the
    Wilson interval of the observed count; a criterion on a controller the
    sweep does not run, or outside [0, 1], is refused with its line."""
    from prescribed.metrics import wilson_interval

    head = 'design = "loop"\n'
    text = _sweep(head, tail='\n[expect]\ncontroller = "pp_itsmc_robust"\nkept_fraction_min = 0.5\n'
                             'why = "the test\'s threshold"\n')
    cfg = parse_sweep_config(text, "s.toml")
    res = run_sweep(cfg, tmp_path / "out", progress=False, figures=False, report=True, threads=1)
    e = res.expect
    sel = res.summary["controller"] == "PP-ITSMC-ROBUST"
    kept = int(res.summary["envelope_held"][sel].sum())
    assert e["runs"] == 4 and e["kept"] == kept and e["passed"] == (kept / 4 >= 0.5)
    assert e["wilson_95"] == list(wilson_interval(kept, 4))
    import json

    assert json.loads((tmp_path / "out" / "results.json").read_text())["expect"]["kept"] == kept
    readme = (tmp_path / "out" / "README.md").read_text()
    assert "## Pre-registered criterion" in readme and ("**PASSED**" in readme) == e["passed"]
    assert "the test's threshold" in readme
    from prescribed.sweep.outcomes import outcomes

    either = parse_sweep_config(text.replace('why = ', 'counts = "kept_or_back"\nwhy = '), "s.toml")
    assert either.sha256 != cfg.sha256 and either.expect["counts"] == "kept_or_back"
    from prescribed.sweep.expect import judge

    o = outcomes(res.summary, sel)
    both = judge(either, res.summary)
    assert both["kept"] == o["held"] + o["widened_back"] == kept + o["widened_back"]
    assert "psi + W" in both["criterion"]
    from prescribed.sweep.expect import feasible

    among = parse_sweep_config(text.replace('why = ', 'counts = "kept_or_back"\namong = "feasible"\nwhy = '),
                               "s.toml")
    f = feasible(among, res.summary, sel)
    o_f = outcomes(res.summary, f)
    got = judge(among, res.summary)
    assert got["runs"] == int(f.sum()) and got["kept"] == o_f["held"] + o_f["widened_back"]
    assert "feasible runs" in got["criterion"]
    with pytest.raises(SweepConfigError, match="kept_or_back") as info:
        parse_sweep_config(text.replace('why = ', 'counts = "back"\nwhy = '), "s.toml")
    assert "expect.counts" in str(info.value)
    with pytest.raises(SweepConfigError, match="feasible") as info:
        parse_sweep_config(text.replace('why = ', 'among = "some"\nwhy = '), "s.toml")
    assert "expect.among" in str(info.value)
    strict = parse_sweep_config(text.replace("kept_fraction_min = 0.5", "kept_fraction_min = 1.0"), "s.toml")
    assert strict.sha256 != cfg.sha256  # the criterion is part of the sweep's identity
    for bad, words in (('controller = "itsmc"', "not a controller of this sweep"),
                       ("kept_fraction_min = 1.5", "less than or equal to 1")):
        changed = text.replace('controller = "pp_itsmc_robust"', bad) if "controller" in bad \
            else text.replace("kept_fraction_min = 0.5", bad)
        with pytest.raises(SweepConfigError, match=words) as info:
            parse_sweep_config(changed, "s.toml")
        assert "line " in str(info.value) and "expect." in str(info.value)
