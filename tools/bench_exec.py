#!/usr/bin/env python3
"""Executive benchmark: instructions per 10 Hz minor frame of the flight image on each core
(QEMU -icount, SysTick-based, resolution 40 instructions), measured stack, and the QEMU run time.
Writes BUILD/bench/parts/exec.json (keys exec.instr.<core>.frame_mean / frame_max,
exec.stack_measured.<core>_bytes)."""
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from qemu import parse_kv, run_image  # noqa: E402

SHORT = {"cortex-m7": "m7", "cortex-m4f": "m4f"}


def main(build, cores):
    res = {}
    for core in cores:
        t0 = time.monotonic()
        rc, out = run_image(core, f"{build}/{core}/topspin.elf", timeout_s=120)
        if rc != 0:
            print(out)
            raise SystemExit(f"bench_exec: {core} image failed with exit {rc}")
        kv = parse_kv(out)
        s = SHORT[core]
        res[f"exec.instr.{s}.frame_mean"] = int(kv["frame_instr_mean"])
        res[f"exec.instr.{s}.frame_max"] = int(kv["frame_instr_max"])
        res[f"exec.stack_measured.{s}_bytes"] = int(kv["stack_bytes"])
        res[f"exec.qemu_run_s.{s}"] = round(time.monotonic() - t0, 3)
    out = Path(build) / "bench" / "parts"
    out.mkdir(parents=True, exist_ok=True)
    (out / "exec.json").write_text(json.dumps(res, indent=1, sort_keys=True))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
