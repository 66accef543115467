#!/usr/bin/env python3
"""Target check: the flight image runs the executive for a fixed number of frames on QEMU for
each core, exits through semihosting, and its telemetry checksum must equal the host build's.
Usage: target_check.py BUILD_DIR CORE..."""
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from qemu import QemuError, parse_kv, run_image  # noqa: E402


def main(build, cores):
    host = parse_kv(subprocess.run([f"{build}/host/bin/topspin-demo", "--frames", "3000"],
                                   capture_output=True, text=True, check=True).stdout)
    ok = 0
    for core in cores:
        t0 = time.monotonic()
        try:
            rc, out = run_image(core, f"{build}/{core}/topspin.elf", timeout_s=60)
        except QemuError as e:
            print(f"FAIL {core}: {e}")
            continue
        kv = parse_kv(out)
        same = all(kv.get(k) == host.get(k) for k in ("frames", "tm_packets", "tm_crc32"))
        print(f"{'PASS' if rc == 0 and same else 'FAIL'} {core}: exit {rc}, tm_crc32 target "
              f"{kv.get('tm_crc32')} host {host.get('tm_crc32')}, packets {kv.get('tm_packets')}, "
              f"{time.monotonic() - t0:.2f} s")
        ok += rc == 0 and same
    print(f"target-check: {ok} passed, {len(cores) - ok} failed")
    return 0 if ok == len(cores) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
