#!/usr/bin/env python3
"""INTERBALL TS estimator benchmark (issue 6): instruction counts on the QEMU targets
(tos.instr.<core>.alg1_step per 30 s Algorithm I step, tos.instr.<core>.alg2_solve per 10-min
Algorithm II solve, tos.instr.<core>.l0_precess per L0 precession step) and the full 24 h closed-loop runs of the Auroral and Tail scenarios
(their summary.json tos.* keys, prefixed tos.auroral. / tos.tail.). Writes
BUILD/bench/parts/tos.json."""
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from qemu import parse_kv, run_image  # noqa: E402

SHORT = {"cortex-m7": "m7", "cortex-m4f": "m4f"}
ROOT = Path(__file__).resolve().parents[1]


def instr(build, res):
    for core, s in SHORT.items():
        rc, out = run_image(core, f"{build}/{core}/bench_tos.elf", timeout_s=120)
        kv = parse_kv(out)
        if rc != 0:
            raise SystemExit(f"tos_bench: {core} bench image failed ({rc}):\n{out}")
        res[f"tos.instr.{s}.alg1_step"] = int(kv["alg1_step_mean"])
        res[f"tos.instr.{s}.alg1_step_max"] = int(kv["alg1_step_max"])
        res[f"tos.instr.{s}.alg2_sample"] = int(kv["alg2_sample"])
        res[f"tos.instr.{s}.alg2_solve"] = int(kv["alg2_solve"])
        res[f"tos.instr.{s}.l0_precess"] = int(kv["l0_precess"])
        res[f"tos.stack_measured.{s}_bytes"] = int(kv["stack_bytes"])
    res["tos.state_bytes"] = int(kv["state_bytes"])


def scenario(build, name, tag, res, extra=()):
    out = Path(build) / "bench" / f"tos-{tag}"
    cmd = [f"{build}/host/bin/topspin-sim", str(ROOT / "sim/scenarios" / f"{name}.ini"),
           "--out", str(out), *extra]
    p = subprocess.run(cmd, timeout=900, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise SystemExit(f"tos_bench: {' '.join(cmd)} failed:\n{p.stderr}")
    summ = json.loads((out / "summary.json").read_text())
    for k, v in summ.items():
        if k.startswith("tos.") and isinstance(v, (int, float)):
            res[f"tos.{tag}.{k[4:]}"] = v


def main(build):
    res = {}
    instr(build, res)
    scenario(build, "interball-auroral", "auroral", res)
    scenario(build, "interball-auroral", "auroral_5nT", res,
             ["--set", "sensors.mag_noise_nT=5", "--set", "sensors.sun_noise_deg=0.05"])
    scenario(build, "interball-tail", "tail", res)
    out = Path(build) / "bench" / "parts"
    out.mkdir(parents=True, exist_ok=True)
    (out / "tos.json").write_text(json.dumps(res, indent=1, sort_keys=True))
    for k in sorted(res):
        print(f"{k} = {res[k]}")


if __name__ == "__main__":
    main(sys.argv[1])
