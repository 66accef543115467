"""The target instruction counter (tsp_icount_read, src/port/cortex-m/semihost.c) gives the same
count for a fixed loop whether or not the 24-bit SysTick wraps during it (PIL frame counts once
came out near 2^32 for the frame that straddled a wrap)."""
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
sys.path.insert(0, str(ROOT / "tools"))
from qemu import parse_kv, run_image  # noqa: E402


@pytest.mark.parametrize("core", ["cortex-m7", "cortex-m4f"])
def test_count_across_a_systick_wrap(core):
    rc, out = run_image(core, str(BUILD / core / "icount_wrap.elf"), timeout_s=60)
    kv = parse_kv(out)
    assert rc == 0, out
    assert kv["icount.wrapped"] == "1", out  # the second loop did straddle a wrap
    away, across = int(kv["icount.away"]), int(kv["icount.across"])
    assert 100000 < away < 1000000, out
    assert abs(across - away) <= 400, out
