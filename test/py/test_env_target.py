"""The environment benchmark image on the QEMU cores: it runs, its IGRF field equals the host's
(double on the Cortex-M7 to 0.01 nT, float on both cores to 2 nT), and the degree-13 synthesis
stays within the issue's budget of 6,000 instructions on the Cortex-M7 (-icount is exact and
deterministic, so this is a regression bar, not a wall-clock assert)."""
import math
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
sys.path.insert(0, str(ROOT / "tools"))
from qemu import parse_kv, run_image  # noqa: E402


def s32(v):
    v = int(v)
    return v - (1 << 32) if v >= 1 << 31 else v


def host_field_ecef():
    x, y, z = 4000.0, 3000.0, 4500.0
    r = math.sqrt(x * x + y * y + z * z)
    lat, lon = math.degrees(math.atan2(z, math.hypot(x, y))), math.degrees(math.atan2(y, x))
    out = subprocess.run([str(BUILD / "host/bin/topspin-igrf"), "--date", "2026.5", "--geocentric",
                          repr(lat), repr(lon), repr(r)], capture_output=True, text=True, timeout=10)
    n, e, d = map(float, out.stdout.split())
    la, lo = math.radians(lat), math.radians(lon)
    # NED -> ECEF (columns of A_ned_ecef^T)
    bx = -math.sin(la) * math.cos(lo) * n - math.sin(lo) * e - math.cos(la) * math.cos(lo) * d
    by = -math.sin(la) * math.sin(lo) * n + math.cos(lo) * e - math.cos(la) * math.sin(lo) * d
    bz = math.cos(la) * n - math.sin(la) * d
    return [bx, by, bz]


def test_target_field_and_budget():
    ref = host_field_ecef()
    for core in ("cortex-m7", "cortex-m4f"):
        rc, out = run_image(core, BUILD / core / "bench_env.elf", timeout_s=120)
        kv = parse_kv(out)
        assert rc == 0 and kv["bad"] == "0", out
        fl = [s32(kv[k]) / 1000.0 for k in ("bx_f_mnT", "by_f_mnT", "bz_f_mnT")]
        assert max(abs(a - b) for a, b in zip(fl, ref)) < 2.0, (core, fl, ref)
        if core == "cortex-m7":
            db = [s32(kv[k]) / 1000.0 for k in ("bx_mnT", "by_mnT", "bz_mnT")]
            assert max(abs(a - b) for a, b in zip(db, ref)) < 0.01, (db, ref)
            assert int(kv["igrf_deg13"]) <= 6000, kv["igrf_deg13"]
            assert int(kv["igrf_deg8"]) < int(kv["igrf_deg13"])
