#!/usr/bin/env python3
"""Environment-model benchmark: instructions per call on both QEMU cores (-icount, resolution
40 instructions over N_EVAL = 32 calls, so ~1 instruction per call) from the image
test/target/bench_env.c. Writes BUILD/bench/parts/env.json:
  igrf.instr.m7.deg8, igrf.instr.m7.deg13     double synthesis on the Cortex-M7 (DP FPU)
  igrf.instr.m4f.deg13                        float synthesis on the Cortex-M4F (SP FPU)
  igrf.instr.m7.deg13_float, igrf.instr.m4f.deg8, igrf.instr.m4f.deg13_double (soft double)
  env.instr.<core>.sun / moon / ecef_from_eci, env.stack.<core>_bytes
and the accuracy figures that the oracle tests of `make test` measured (BUILD/env/accuracy.json:
igrf.err_vs_ppigrf.*, ephem.*_err_max_*), when that file exists.
Usage: bench_env.py BUILD"""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from qemu import parse_kv, run_image  # noqa: E402

SHORT = {"cortex-m7": "m7", "cortex-m4f": "m4f"}


def measure(build, core):
    rc, out = run_image(core, f"{build}/{core}/bench_env.elf", timeout_s=120)
    kv = parse_kv(out)
    if rc != 0 or kv.get("bad") != "0":
        raise SystemExit(f"bench_env: {core} image failed (exit {rc})\n{out}")
    return {k: int(v) for k, v in kv.items()}


def results(build):
    m7, m4 = measure(build, "cortex-m7"), measure(build, "cortex-m4f")
    res = {
        "igrf.instr.m7.deg8": m7["igrf_deg8"],
        "igrf.instr.m7.deg13": m7["igrf_deg13"],
        "igrf.instr.m4f.deg13": m4["igrf_f_deg13"],
        "igrf.instr.m7.deg13_float": m7["igrf_f_deg13"],
        "igrf.instr.m4f.deg8": m4["igrf_f_deg8"],
        "igrf.instr.m4f.deg13_double": m4["igrf_deg13"],
    }
    for core, kv in (("m7", m7), ("m4f", m4)):
        for k in ("sun", "moon", "ecef_from_eci"):
            res[f"env.instr.{core}.{k}"] = kv[k]
        res[f"env.stack.{core}_bytes"] = kv["stack_bytes"]
    return res


def main(build):
    res = results(build)
    acc = Path(build) / "env" / "accuracy.json"
    if acc.exists():
        res.update(json.loads(acc.read_text()))
    out = Path(build) / "bench" / "parts"
    out.mkdir(parents=True, exist_ok=True)
    (out / "env.json").write_text(json.dumps(res, indent=1, sort_keys=True))
    for k in sorted(res):
        print(f"{k} = {res[k]}")


if __name__ == "__main__":
    main(sys.argv[1])
