"""Issue #19, point 4: why the implicit law with the low-passed estimate
(docs/implicit_sta.md, I16) left the envelope on the heavy plants of
eval_stress_mass_estimate, against the capped explicit form on the same
sample (eval_stress_mass). Replays one sample of each sweep file with
pp_itsmc_robust (the sweep's own plant, loop, design and envelope, as its
worst-case logs are written) and records, for the joint that left, the
error over psi, phi and the torque every 5 ms up to the exit, with phi at
the first call: the floor of fix 1c the law starts from.

    python tools/diagnose_floor.py results/analysis/floor_diagnosis.json 19 \
        eval_stress_mass eval_stress_mass_estimate \
        eval_stress_mass_estimate@implicit_estimate_floor_no_cap

``NAME@ABLATION`` replays the sample of sweep NAME with pp_itsmc_robust's
declared ablation ABLATION in place of the file's (the file's text with
that one value changed, loaded from a temporary folder).

A diagnosis, not an evaluation: it changes nothing and scores nothing.
"""

from __future__ import annotations

import json
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from prescribed.batch import run_episode_fast
from prescribed.plant import MujocoPlant
from prescribed.sweep import plants
from prescribed.sweep.config import load_sweep_config
from prescribed.sweep.runner import draw_sample

CONFIGS = Path(__file__).resolve().parents[1] / "py" / "prescribed" / "configs"
_TMP = tempfile.TemporaryDirectory()  # the edited sweep files, kept while the replays run


def load(name: str):
    base, _, ablation = name.partition("@")
    path = CONFIGS / f"{base}.toml"
    if not ablation:
        return load_sweep_config(path)
    text, n = re.subn(r'^ablation = \{ dist = "grid", values = \["[a-z_]+"\] \}$',
                      f'ablation = {{ dist = "grid", values = ["{ablation}"] }}', path.read_text(encoding="utf-8"),
                      flags=re.M)
    if n != 1:
        raise ValueError(f"{path}: no single pp_itsmc_robust ablation line to replace")
    p = Path(_TMP.name) / f"{base}@{ablation}.toml"
    p.write_text(text, encoding="utf-8")
    return load_sweep_config(p)


def replay(name: str, i: int) -> dict:
    cfg = load(name)
    s = draw_sample(cfg, i)
    setup = plants.Setup(cfg)
    plant = MujocoPlant(plants.build_model(cfg, s))
    loop = setup.loop(s, "pp_itsmc_robust")
    pp = setup.envelope(s)
    ep = run_episode_fast(plant, loop, cfg.steps, setup.q0, setup.qd0, setup.reference, pp.psi,
                          "pp_itsmc_robust", pp, cfg.transient)
    col = {k: ep.data[:, j] for j, k in enumerate(ep.columns)}
    n = cfg.n
    ratio = np.stack([col[f"e{j}"] / col[f"psi{j}"] for j in range(1, n + 1)], axis=1)
    worst = int(np.argmax(np.max(np.abs(ratio), axis=0))) + 1
    rows = []
    for k in range(0, min(len(col["t"]), 200), 5):
        rows.append({"t": round(float(col["t"][k]), 4),
                     "e_over_psi": round(float(ratio[k, worst - 1]), 4),
                     "phi": round(float(col[f"phi{worst}"][k]), 4),
                     "tau": round(float(col[f"tau{worst}"][k]), 1)})
    return {"sweep": name, "sample": i, "mass_scale": float(s.row(cfg)["mass_scale"]),
            "status": ep.status, "steps": int(ep.data.shape[0]), "message": ep.message,
            "joint": worst, "phi_first_call": [round(float(col[f"phi{j}"][0]), 4) for j in range(1, n + 1)],
            "max_abs_e_over_psi": round(float(np.max(np.abs(ratio))), 4), "rows": rows}


def main(argv: list[str]) -> int:
    out, i, names = Path(argv[1]), int(argv[2]), argv[3:]
    runs = [replay(n, i) for n in names]
    for r in runs:
        print(f"{r['sweep']} sample {r['sample']} (mass x{r['mass_scale']}): {r['status']} after {r['steps']} steps, "
              f"joint {r['joint']}, phi at the first call {r['phi_first_call']}, max|e|/psi {r['max_abs_e_over_psi']}")
    doc = {"what": __doc__.split("\n\n")[0], "command": "python tools/diagnose_floor.py " + " ".join(argv[1:]),
           "runs": runs}
    out.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
