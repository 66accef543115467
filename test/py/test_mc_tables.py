"""Issue 17, session 2: the `nutation_ratio` dispersion (the flight's c of a drawn inertia),
checked against the nutation frequency the simulator's rigid-body dynamics produce, and the
acceptance tables of tools/mc/acceptance_table.py (figures checked against their own
definitions: exact Clopper-Pearson bound of k = 0, pass counts)."""
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tools" / "mc"))
import acceptance_table as at  # noqa: E402
import topspin_mc as mc  # noqa: E402

INERTIA = "inertia 500 400 350 10 8 7"


def c_disps(rel=None):
    text = "nutation_ratio spacecraft.inertia_kgm2" + (f" {rel}" if rel is not None else "")
    return {"spacecraft.inertia_kgm2": mc.Dispersion("spacecraft.inertia_kgm2", INERTIA),
            "fsw.tos.c_ratio": mc.Dispersion("fsw.tos.c_ratio", text)}


def test_nutation_ratio_draw_and_calibration_error():
    nominal = {"spacecraft.spin_axis": "x"}
    rel = []
    for i in range(400):
        sets, nums = mc.draw_run(c_disps(0.01), 1, i, nominal)
        v = dict(sets)
        jx, jy, jz = (float(x) for x in v["spacecraft.inertia_kgm2"].split())
        c_true = math.sqrt((jx - jy) * (jx - jz) / (jy * jz))  # Eismont et al. eq (3)
        rel.append(float(v["fsw.tos.c_ratio"]) / c_true - 1.0)
        assert nums["disp.fsw.tos.c_ratio"] == float(v["fsw.tos.c_ratio"])
    rel = np.array(rel)
    assert abs(rel.mean()) < 4 * 0.01 / math.sqrt(len(rel)) and 0.008 < rel.std() < 0.012
    # without a calibration error: exactly the c of the drawn moments; a spin about z (the
    # minor axis) uses z; about y (the intermediate axis: no nutation ratio) it is refused
    sets, _ = mc.draw_run(c_disps(), 2, 0, {"spacecraft.spin_axis": "z"})
    v = dict(sets)
    jx, jy, jz = (float(x) for x in v["spacecraft.inertia_kgm2"].split())
    with pytest.raises(mc.McError, match="intermediate"):
        mc.draw_run(c_disps(), 2, 0, {"spacecraft.spin_axis": "y"})
    assert float(v["fsw.tos.c_ratio"]) == pytest.approx(
        math.sqrt((jz - jx) * (jz - jy) / (jx * jy)), rel=1e-12)
    # the source must be drawn first; the order of the file is the order of the draws
    bad = {"fsw.tos.c_ratio": c_disps()["fsw.tos.c_ratio"]}
    with pytest.raises(mc.McError, match="draw spacecraft.inertia_kgm2 first"):
        mc.draw_run(bad, 1, 0, {})
    with pytest.raises(mc.McError, match="REL_SIGMA"):
        mc.Dispersion("fsw.tos.c_ratio", "nutation_ratio spacecraft.inertia_kgm2 -1")


def test_other_draws_unchanged_by_a_trailing_nutation_ratio():
    """Appended last, the c draw leaves every other draw of a run as it was (the campaign's runs
    stay comparable with the ones measured without it)."""
    base = {"spacecraft.inertia_kgm2": mc.Dispersion("spacecraft.inertia_kgm2", INERTIA),
            "attitude.phase_deg": mc.Dispersion("attitude.phase_deg", "uniform 0 360")}
    more = dict(base, **{"fsw.tos.c_ratio": c_disps(0.01)["fsw.tos.c_ratio"]})
    for i in range(5):
        a, _ = mc.draw_run(base, 1, i, {})
        b, _ = mc.draw_run(more, 1, i, {})
        assert b[:2] == a


@pytest.mark.skipif(not SIM.exists(), reason="needs make all")
def test_nutation_ratio_is_the_simulated_body_nutation_frequency(tmp_path):
    """Independent reference: the simulator's Euler-Poinsot motion. The transverse body rate of
    a nutating spinner oscillates at w2 = c w1; the drawn c must be that ratio."""
    sets, _ = mc.draw_run(c_disps(), 5, 0, {"spacecraft.spin_axis": "x"})
    v = dict(sets)
    out = tmp_path / "nut"
    p = subprocess.run([str(SIM), str(ROOT / "sim/scenarios/interball-tail.ini"), "--out",
                        str(out), "--quiet", "--duration", "1200",
                        "--set", f"spacecraft.inertia_kgm2={v['spacecraft.inertia_kgm2']}",
                        "--set", "spacecraft.axis_misalignment_deg=0",
                        "--set", "spacecraft.spin_rate_rpm=2", "--set", "attitude.nutation_deg=1",
                        "--set", "sim.output_interval_s=1", "--set", "tos.enabled=0"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    with open(out / "truth.csv") as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t_s"]) for r in rows])
    wx = np.array([float(r["w_x_radps"]) for r in rows])
    wy = np.array([float(r["w_y_radps"]) for r in rows])
    # period of w_y from its upward zero crossings (linear interpolation)
    k = np.where((wy[:-1] < 0) & (wy[1:] >= 0))[0]
    tc = t[k] - wy[k] * (t[k + 1] - t[k]) / (wy[k + 1] - wy[k])
    assert len(tc) >= 10
    w2 = 2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])
    ratio = w2 / float(np.mean(np.abs(wx)))
    assert ratio == pytest.approx(float(v["fsw.tos.c_ratio"]), rel=2e-3), (ratio, v)


def fake_campaign(d, n, fails, duration=None, values=None, acceptance=None):
    d.mkdir(parents=True)
    (d / "campaign.json").write_text(json.dumps({
        "scenario": str(ROOT / "sim/scenarios/interball-tail.ini"), "seed": 1,
        "duration": duration, "git_commit": "abc123", "acceptance": acceptance}))
    vals = values or [0.1] * (n - fails) + [0.3] * fails
    k = sum(x > 0.2 for x in vals)
    up = 1 - 0.05 ** (1 / n) if k == 0 else None
    (d / "report.json").write_text(json.dumps({
        "runs": n, "failed": 0, "runs_per_hour": 1234.0, "jobs": 2,
        "stats": [{"metric": "tos.phase_err_rms_deg", "op": "<=", "bar": 0.2, "p99": 0.25,
                   "max": max(vals), "pass": n - k, "fail": k, "no_sample": 0,
                   "verdict": "pass" if (n - k) / n >= 0.99 else "fail",
                   "fail_rate_upper95": up if up is not None else 0.5, "source": "issue 6"},
                  {"metric": "tos.lock_time_s", "op": None, "bar": None, "p99": 1.0,
                   "max": 2.0, "no_sample": 0, "source": ""},
                  {"metric": "tos.L_err_deg", "op": "<=", "bar": 0.05, "p99": None, "max": None,
                   "n": 0, "pass": 0, "fail": 0, "no_sample": n, "fail_rate_upper95": None,
                   "source": ""}],
        "worst": [{"run": 7, "why": "tos.phase_err_rms_deg = 0.3 (<= 0.2)",
                   "repro": "topspin-sim x.ini --seed 8"}]}))


def test_acceptance_table_rows_and_doc_update(tmp_path):
    acc = tmp_path / "a.ini"
    acc.write_text("[acceptance]\ntos.phase_err_rms_deg = <= 0.2\ntos.lock_time_s = report\n")
    fake_campaign(tmp_path / "tail", 1000, 0, duration=14400)
    fake_campaign(tmp_path / "aur", 20, 3, acceptance=str(acc))
    text = at.table([str(tmp_path / "tail"), str(tmp_path / "aur")])
    rows = [ln for ln in text.splitlines() if ln.startswith("| tail") or ln.startswith("| aur")]
    # judged metrics, and the `report` ones only where the acceptance file lists them
    assert len(rows) == 5 and "| aur | `tos.lock_time_s` | (reported) | 1 | 2 |" in rows[3]
    tail = rows[0].split(" | ")
    assert tail[1] == "`tos.phase_err_rms_deg`" and tail[2] == "<= 0.2"
    assert tail[5] == "1000 / 1000" and tail[7] == "1000 |"
    assert float(tail[6]) == pytest.approx(1 - 0.05 ** (1 / 1000), rel=2e-3)  # 0.00299
    assert "no sample (1000 of 1000 runs)" in rows[1]
    assert "| <= 0.05 | null (n = 0) | null (n = 0) |" in rows[1]  # never 0, never blank
    assert "17 / 20 (**fail**)" in rows[2]
    assert "scenario 4 h (shortened)" in text and "scenario 24 h (full length)" in text
    assert "commit abc123" in text and "`topspin-sim x.ini --seed 8`" in text
    doc = tmp_path / "doc.md"
    doc.write_text("# Doc\n\ntext\n")
    for _ in range(2):  # idempotent: the block is replaced, not appended twice
        assert at.main([str(tmp_path / "tail"), "--update", str(doc)]) == 0
    d = doc.read_text()
    assert d.startswith("# Doc\n\ntext\n") and d.count(at.BEGIN) == 1 and d.count(at.END) == 1
    assert at.main([str(tmp_path / "none")]) == 2


def test_runs_per_hour_of_a_resumed_campaign(tmp_path):
    """A report written by an invocation that ran nothing (every run resumed) has no engine rate:
    the table takes jobs x 3600 s / the runs' mean wall time, and says so."""
    fake_campaign(tmp_path / "c", 2, 0)
    rep = json.loads((tmp_path / "c" / "report.json").read_text())
    rep.update(runs_per_hour=None, jobs=1)
    (tmp_path / "c" / "report.json").write_text(json.dumps(rep))
    (tmp_path / "c" / "runs.csv").write_text("run,wall_s,cpu_time_s\n0,10,4\n1,20,\n")
    text = at.table([str(tmp_path / "c")])
    assert "240 runs/h with --jobs 1 as run (from the runs' wall times)" in text
    assert "4 CPU-s per run (900 runs/h per quiet core)" in text
    assert "| c | 2 x 24 h | 240 (1) (from the runs' wall times) | 4 s | 900 |" in at.cost(
        [str(tmp_path / "c")])
