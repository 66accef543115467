"""INTERBALL Algorithm II in processor-in-the-loop (issue 21): the ext2 scenario (above the
Algorithm II gate, L0 and the rate seed uplinked at t = 0) run for 650 s over the semihosting link,
so that the first Algorithm II window (closed at 600 s, frame ~6000) is solved on the emulated
Cortex-M7. Bars: the image budgets of ARCHITECTURE s6 (stack 4 KiB, 150,000 instructions per
frame, .text 96 KiB) and PIL == SIL bit for bit (glibc and newlib round sin/cos/tan/atan2
differently; the Algorithm II path uses the estimator's own, src/adcs/tos/tos_alg2.c)."""
import csv
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BUILD = ROOT / "build"
EXT2 = str(ROOT / "sim" / "scenarios" / "interball-ext2.ini")


def test_ext2_first_algorithm2_window_bit_identical_within_budgets(tmp_path):
    out = tmp_path / "pil"
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "pil.py"), str(BUILD), EXT2,
                        "--duration", "650", "--link", "shlink", "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    assert s["pil.app"] == "interball"
    assert s["pil.bit_identical"] is True and s["pil.max_rel_dev"] == 0.0, s["pil.first_difference"]
    assert 0 < s["pil.stack_bytes"] <= 4096
    assert s["pil.frame_instr_max"] <= 150000
    assert s["pil.text_bytes"] <= 96 * 1024
    # the window was really solved on the target: an Algorithm II solution in its telemetry
    # (otherwise the run above proves nothing about the Algorithm II path)
    with open(out / "pil" / "fsw.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    alg2 = [r for r in rows if r["tos.alg2_solution"] not in ("", "0") and float(r["tos.alg"]) == 2]
    assert alg2, "no Algorithm II solution within 650 s"
    t_first = (float(alg2[0]["t_us"]) - float(rows[0]["t_us"])) * 1e-6
    assert 595.0 <= t_first <= 650.0, t_first  # the first window (600 s), not a later one
