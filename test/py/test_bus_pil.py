"""PIL harness robustness (tools/pil.py): a target that never answers, one that hangs or dies in the
middle of a run, and one that runs another application all end the run within the bus timeout
with a clear message and a failing status, never a hang."""
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
IB = str(ROOT / "sim" / "scenarios" / "interball-auroral.ini")


def pil(tmp_path, *args):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "pil.py"), str(BUILD), IB,
                        "--timeout-ms", "1000", "--out", str(tmp_path), *args],
                       capture_output=True, text=True, timeout=90)
    return p, time.monotonic() - t0


@pytest.mark.parametrize("link", ["uart", "shlink"])
def test_silent_target_fails_fast_and_clearly(tmp_path, link):
    # the demo target image speaks neither SLCAN on UART0 nor on the semihosting link
    p, dt = pil(tmp_path, "--elf", str(BUILD / "cortex-m7" / "topspin.elf"), "--duration", "5",
                "--link", link)
    assert p.returncode == 1, p.stdout
    assert "did not complete the run" in p.stdout and "silent" in p.stdout, p.stdout
    assert "pil: 0 passed, 1 failed" in p.stdout
    assert dt < 30


@pytest.mark.parametrize("crash", [False, True])
def test_target_hung_or_killed_mid_run_ends_within_timeout(tmp_path, crash):
    # the emulator is frozen (SIGSTOP) or killed (SIGKILL) 1.5 s into a run that would take longer
    p, dt = pil(tmp_path, "--duration", "3600", "--hang-after-s", "1.5",
                *(["--crash"] if crash else []))
    assert p.returncode == 1, p.stdout
    assert "did not complete the run" in p.stdout and "silent" in p.stdout, p.stdout
    assert "no DONE for frame 0 " not in p.stdout  # it was running: frames had completed
    if crash:
        assert "killed by signal 9" in p.stdout, p.stdout
    assert dt < 30


def test_target_with_another_application_is_refused(tmp_path):
    p, dt = pil(tmp_path, "--elf", str(BUILD / "cortex-m7" / "pil-scd.elf"), "--duration", "5")
    assert p.returncode == 1, p.stdout
    assert "did not complete the run" in p.stdout and "not running the application" in p.stdout, \
        p.stdout
    assert dt < 30
