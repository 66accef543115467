"""PIL harness robustness: a target that never answers on its UART (here the plain flight image,
which does not speak SLCAN) ends the PIL run within the driver's timeout with a clear message and a
failing status, instead of hanging."""
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))


def test_silent_target_fails_fast_and_clearly(tmp_path):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "pil.py"), str(BUILD), "--elf",
                        str(BUILD / "cortex-m7" / "topspin.elf"), "--frames", "5",
                        "--timeout-ms", "1000", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 1
    assert "did not complete the run" in p.stdout and "silent" in p.stdout
    assert "pil: 0 passed, 1 failed" in p.stdout
    assert time.monotonic() - t0 < 30
