#!/usr/bin/env python3
"""Run each test command given as an argument (a shell command string), stream its output, and
close with one line 'tests: N passed, N failed' counting CUnit tests, pytest tests and plain
commands (a command without a recognised summary counts as one test). Exit 1 if any failed."""
import re
import subprocess
import sys
import time

CUNIT_TESTS = re.compile(r"^\s*tests\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)", re.M)
PYTEST = re.compile(r"(\d+) (passed|failed|error|errors)\b")
PLAIN = re.compile(r"^(?:[\w-]+: )?(\d+) passed, (\d+) failed", re.M)


def main(cmds):
    passed = failed = 0
    bad = []
    t_all = time.monotonic()
    for cmd in cmds:
        t0 = time.monotonic()
        print(f"==> {cmd}", flush=True)
        p = subprocess.run(cmd, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        out = p.stdout
        sys.stdout.write(out)
        m = CUNIT_TESTS.search(out)
        pl = PLAIN.findall(out)
        if m:
            p_, f_ = int(m.group(3)), int(m.group(4))
        elif "pytest" in cmd and PYTEST.search(out.splitlines()[-1] if out.strip() else ""):
            last = out.strip().splitlines()[-1]
            counts = {k: int(n) for n, k in PYTEST.findall(last)}
            p_ = counts.get("passed", 0)
            f_ = counts.get("failed", 0) + counts.get("error", 0) + counts.get("errors", 0)
        elif pl:
            p_, f_ = int(pl[-1][0]), int(pl[-1][1])
        else:
            p_, f_ = (1, 0) if p.returncode == 0 else (0, 1)
        if p.returncode != 0 and f_ == 0:
            f_ = 1
        passed += p_
        failed += f_
        if p.returncode != 0:
            bad.append(cmd)
        print(f"<== {cmd}: exit {p.returncode}, {p_} passed, {f_} failed, {time.monotonic() - t0:.1f} s", flush=True)
    print(f"\nsuite time {time.monotonic() - t_all:.1f} s")
    for b in bad:
        print(f"FAILED: {b}")
    print(f"tests: {passed} passed, {failed} failed")
    return 1 if bad or failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
