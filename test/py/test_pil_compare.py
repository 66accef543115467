"""tools/pil.py comparison of the PIL and SIL outputs: relative deviation per value, every column
but the skipped ones, structural differences and summary keys (expected values by hand)."""
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import pil  # noqa: E402


def write(p, rows):
    p.write_text("\n".join(",".join(str(x) for x in r) for r in rows) + "\n")
    return p


def test_identical_files_compare_equal(tmp_path):
    rows = [["t_us", "a", "b"], [0, 1.5, -2], [100000, 0, "nan"]]
    a, b = write(tmp_path / "a.csv", rows), write(tmp_path / "b.csv", rows)
    worst, differ, n, first = pil.compare_csv(a, b)
    assert (worst, differ, n, first) == (0.0, 0, 6, None)


def test_relative_deviation_found_and_located(tmp_path):
    a = write(tmp_path / "a.csv", [["t_us", "x", "instr"], [0, 1.0, 5], [1, 2.0, 7]])
    b = write(tmp_path / "b.csv", [["t_us", "x", "instr"], [0, 1.0, 9], [1, 2.00000002, 7]])
    worst, differ, n, first = pil.compare_csv(a, b, skip=("instr",))
    assert n == 4 and differ == 1
    assert math.isclose(worst, 0.00000002 / 2.00000002, rel_tol=1e-6)  # 1e-8 > 1e-9: a failure
    assert worst > pil.REL_TOL
    assert first.startswith("a.csv row 2 x")
    # the skipped column is not compared; compared, it differs
    assert pil.compare_csv(a, b)[1] == 2


def test_structure_and_non_finite_differences(tmp_path):
    a = write(tmp_path / "a.csv", [["t_us", "x"], [0, 1.0]])
    b = write(tmp_path / "b.csv", [["t_us", "x"], [0, 1.0], [1, 2.0]])
    assert pil.compare_csv(a, b)[0] == math.inf  # row count differs
    c = write(tmp_path / "c.csv", [["t_us", "x"], [0, "nan"]])
    assert pil.compare_csv(a, c)[0] == math.inf  # a value against NaN
    assert pil.rel_dev(0.0, -0.0) == 0.0 and pil.rel_dev(1.0, -1.0) == 2.0  # |a-b| / max(|a|,|b|)


def test_summary_metrics_and_ignored_keys():
    sa = {"tos.x": 1.0, "sim.speed_x_realtime": 10.0, "can.rx_frames": 3, "fsw.app": "interball",
          "only_pil": 1}
    sb = {"tos.x": 1.0 + 1e-6, "sim.speed_x_realtime": 5000.0, "can.rx_frames": 4,
          "fsw.app": "interball"}
    side, worst, n, first = pil.compare_summary(sa, sb)
    assert n == 3  # tos.x, fsw.app, only_pil (missing on one side: a difference)
    assert worst == math.inf and side["only_pil"]["rel_dev"] is None
    assert "rel_dev" not in side["sim.speed_x_realtime"] and "rel_dev" not in side["can.rx_frames"]
    assert math.isclose(side["tos.x"]["rel_dev"], 1e-6 / (1 + 1e-6))
    assert first.startswith("summary only_pil") or first.startswith("summary tos.x")
