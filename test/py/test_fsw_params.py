"""Issue 15: an [fsw] parameter the flight application refuses is named in the error, with its
value (it used to say only "refused its parameters: ERR_ARG"), and an out-of-range integer
parameter is refused instead of being wrapped (ROSAT fsw.mode = 256 ran as mode 0)."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios"


def sim(tmp_path, scen, *sets):
    args = [str(BIN / "topspin-sim"), str(SCEN / scen), "--out", str(tmp_path / "out"),
            "--duration", "1", "--quiet"]
    for s in sets:
        args += ["--set", s]
    return subprocess.run(args, capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize("key,value,status", [
    ("mode", "256", "ERR_RANGE"),       # was run as mode 0
    ("mode", "-1", "ERR_RANGE"),        # was a float-to-int conversion of a negative value
    ("gyro_mask", "1e300", "ERR_RANGE"),
    ("mag_period_s", "1e300", "ERR_RANGE"),
    ("no_such_key", "1", "ERR_ARG"),
])
def test_rosat_refused_parameter_is_named(tmp_path, key, value, status):
    r = sim(tmp_path, "rosat-2gyro.ini", f"fsw.{key}={value}")
    assert r.returncode == 1, r.stderr
    assert f"refused parameter [fsw] {key} = " in r.stderr, r.stderr
    assert status in r.stderr, r.stderr


def test_rosat_valid_mode_runs(tmp_path):
    r = sim(tmp_path, "rosat-2gyro.ini", "fsw.mode=0")
    assert r.returncode == 0, r.stderr
