import sys, json, tempfile, tomllib, tomli_w
from pathlib import Path
import numpy as np
import prescribed as pp
base = tomllib.loads(Path("py/prescribed/configs/paper.toml").read_text())
out = {}
for delay in (0, 1, 2):
    for form, extra in (("explicit", {}), ("implicit", {"reaching_discretisation": "implicit", "phi_cap": 0.0}),
                        ("implicit, horizon 3", {"reaching_discretisation": "implicit", "phi_cap": 0.0,
                                                 "implicit_horizon": 3.0})):
        exp = dict(base)
        exp["loop"] = {"delay_steps": delay, "noise_q": 1e-5, "noise_qd": 1e-4, "torque_limit": 300.0}
        exp["design"] = {"delay_steps": 2, "noise_q": 1e-5, "noise_qd": 1e-4, "torque_limit": 200.0, "plant_gain_min": 0.28}
        exp["pp_itsmc_robust"] = extra
        p = Path(tempfile.mkdtemp()) / "e.toml"
        p.write_text(tomli_w.dumps(exp))
        res = pp.run(str(p), out=p.parent / "r", progress=False, write_figures=False)
        if delay == 0 and form == "explicit": print(list(res.episodes))
        ep = res.episodes[[k for k in res.episodes if "ROBUST" in k.upper()][0]]
        log = ep.log
        t = log["t"]
        phi = np.stack([log[f"phi{i}"] for i in (1, 2, 3)], axis=1)
        e = np.stack([log[f"e{i}"] for i in (1, 2, 3)], axis=1)
        psi = np.stack([log[f"psi{i}"] for i in (1, 2, 3)], axis=1)
        out[f"delay {delay}, {form}"] = {"status": ep.status, "t_end": float(t[-1]),
            "phi_max": np.max(phi, axis=0).round(1).tolist(), "phi_end": phi[-1].round(1).tolist(),
            "max_e_over_psi": float(np.max(np.abs(e) / psi))}
        print(f"delay {delay}, {form}", out[f"delay {delay}, {form}"], flush=True)
Path(sys.argv[1]).write_text(json.dumps(out, indent=1) + "\n")
