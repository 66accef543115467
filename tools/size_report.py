#!/usr/bin/env python3
"""make size: .text/.data/.bss of each flight image, the worst-case stack (static call graph),
and a check that the image links no heap or printf. Budgets: ARCHITECTURE.md s6 (M7 reference).
Usage: size_report.py BUILD_DIR CORE...  Writes BUILD_DIR/bench/parts/size.json."""
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from stack_analysis import worst_stack  # noqa: E402

SHORT = {"cortex-m7": "m7", "cortex-m4f": "m4f"}
FORBIDDEN = {"malloc", "free", "calloc", "realloc", "_sbrk", "_sbrk_r", "printf", "sprintf",
             "snprintf", "vfprintf", "_vfprintf_r", "puts", "fopen"}
BUDGET = {"text_bytes": 96 * 1024, "data_bss_bytes": 24 * 1024, "stack_bytes": 4096}


def image_report(build, core):
    elf = Path(build) / core / "topspin.elf"
    out = subprocess.run(["arm-none-eabi-size", "-A", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    sec = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[1].isdigit():
            sec[parts[0]] = int(parts[1])
    text = sec.get(".text", 0) + sec.get(".ARM.exidx", 0)
    syms = subprocess.run(["arm-none-eabi-nm", str(elf)], capture_output=True, text=True,
                          check=True).stdout.split()
    bad = sorted(FORBIDDEN & set(syms))
    stack, cycles = worst_stack(Path(build) / core / "obj", roots=("Reset_Handler",), linked=set(syms))
    return {"text_bytes": text, "data_bytes": sec.get(".data", 0), "bss_bytes": sec.get(".bss", 0),
            "stack_bytes": stack}, bad, cycles


def main(build, cores):
    results, ok = {}, True
    for core in cores:
        r, bad, cycles = image_report(build, core)
        s = SHORT[core]
        for k, v in r.items():
            results[f"size.{s}.{k}"] = v
        print(f"{core}: .text {r['text_bytes']} B  .data {r['data_bytes']} B  .bss {r['bss_bytes']} B"
              f"  worst-case stack {r['stack_bytes']} B (static call graph)")
        if bad:
            print(f"  ERROR: image links forbidden symbols: {' '.join(bad)}")
            ok = False
        if cycles:
            print(f"  ERROR: recursion in the call graph through: {' '.join(cycles)}")
            ok = False
        if core == "cortex-m7":
            checks = {"text_bytes": r["text_bytes"], "data_bss_bytes": r["data_bytes"] + r["bss_bytes"],
                      "stack_bytes": r["stack_bytes"]}
            for k, v in checks.items():
                status = "ok" if v <= BUDGET[k] else "OVER BUDGET"
                print(f"  budget {k}: {v} <= {BUDGET[k]}: {status}")
                ok &= v <= BUDGET[k]
    parts = Path(build) / "bench" / "parts"
    parts.mkdir(parents=True, exist_ok=True)
    (parts / "size.json").write_text(json.dumps(results, indent=1, sort_keys=True))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
