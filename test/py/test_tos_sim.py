"""INTERBALL TS estimator in the closed loop (issue 6), shortened runs of the scenarios; the full
24 h runs are in `make bench` (tools/tos_bench.py). Bars are the issue's targets."""
import json
import os
import subprocess
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"


def run(scenario, *sets, duration):
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(SIM), str(ROOT / "sim" / "scenarios" / scenario), "--out", d,
               "--duration", str(duration), "--set", "sim.output_interval_s=0"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, timeout=120, stdout=subprocess.DEVNULL)
        return json.loads((Path(d) / "summary.json").read_text())


def test_auroral_alg1_and_shadow():
    # 5 h: lock, the first orbit's arcs and the forced 1 h outage at 4 h (its drift is scored
    # over the outage's last 600 s: a 4 h 50 min run ended before them, drift null with 0 samples)
    s = run("interball-auroral.ini", duration=18000)
    # issue 21 honest gate: the run starts at perigee, where the degree-8 onboard field is
    # ~0.16 deg off (500 km); pulses start once the predicted 3 sigma is <= 0.25 deg, at the
    # latest with the third window (the first one fully above 3,000 km); issue 6 had 600 s
    assert 600.0 - 1.0 <= s["tos.lock_time_s"] <= 1800.0 + 1.0
    assert s["tos.pulses_scored"] > 100
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.omega_rel_err"] < 1e-4
    # the honest gate (issue 21) withholds the pulses once the predicted 3 sigma passes 0.25 deg
    # late in the 1 h outage: then its last 600 s score nothing (null, count 0); every pulse the
    # estimator does emit is inside the phase bars above (a finding of the issue-21 closing note)
    if s["tos.shadow_scored"] > 0:
        assert s["tos.shadow_drift_deg"] <= 1.0
    else:
        assert s["tos.shadow_drift_deg"] is None
    assert s["tos.pulses_doubled"] == 0


@pytest.mark.parametrize("rpm", [2.0, 0.3])  # spin periods 30 s and 200 s
def test_auroral_spin_period_range(rpm):
    s = run("interball-auroral.ini", f"spacecraft.spin_rate_rpm={rpm}", duration=3600)
    assert 600.0 - 1.0 <= s["tos.lock_time_s"] <= 1800.0 + 1.0  # as above
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.pulses_doubled"] == 0


def test_auroral_5nT_sensor_set():
    s = run("interball-auroral.ini", "sensors.mag_noise_nT=5", "sensors.sun_noise_deg=0.05",
            duration=7200)
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5


def test_tail_l0_from_alg1():
    # perigee to ~12,000 km: L_m fitted from the sun sensor above 7,000 km (eqs 12-16)
    s = run("interball-tail.ini", duration=3000)
    assert s["tos.L_scored"] >= 1
    assert s["tos.L_err_deg"] <= 0.05


def test_tail_alg2_phase_and_l0():
    # 6 h from perigee: Algorithm II from ~25,000 km (~1 h 45 min) on. The gravity gradient turns
    # the truth's angular momentum ~0.03 deg after L0 was estimated (and 0.26 deg in the perigee
    # pass); at 3 deg Sun-L separation a fixed L0 costs 0.5 deg of phase (docs/tos.md)
    np = pytest.importorskip("numpy")
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(SIM), str(ROOT / "sim" / "scenarios" / "interball-tail.ini"), "--out", d,
               "--duration", "21600", "--set", "sim.output_interval_s=10"]
        subprocess.run(cmd, check=True, timeout=120, stdout=subprocess.DEVNULL)
        s = json.loads((Path(d) / "summary.json").read_text())
        tr = np.genfromtxt(Path(d) / "truth.csv", delimiter=",", names=True)
        fs = np.genfromtxt(Path(d) / "fsw.csv", delimiter=",", names=True)
    assert s["tos.pulses_scored"] > 150
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.pulses_doubled"] == 0
    h = np.column_stack([tr["h_eci_x_Nms"], tr["h_eci_y_Nms"], tr["h_eci_z_Nms"]])
    h /= np.linalg.norm(h, axis=1)[:, None]
    l0 = np.column_stack([fs["tosl0_x"], fs["tosl0_y"], fs["tosl0_z"]])
    alg2 = fs["tosalg"] == 2
    assert alg2.sum() > 1000
    err = np.degrees(np.arccos(np.clip((h[alg2] * l0[alg2]).sum(1), -1, 1)))
    assert err.max() <= 0.01  # fixed L0 (tos.gg_ratio = 0): 0.023..0.042 deg off here
    # the truth H itself does move (the test would pass trivially otherwise)
    moved = np.degrees(np.arccos(np.clip(h[alg2][0] @ h[alg2][-1], -1, 1)))
    assert moved > 0.002
    # the onboard model, checked against the simulator's physics independently of the flight
    # code: dL/dt = 3 mu / r^3 (k / w) (L.r^)(r^ x L), k = 1 - 375 / 500, integrated along the
    # truth positions from perigee (RK2, 1 s steps) follows the truth H through the 0.26 deg turn
    mu, k, w = 398600.4418, 0.25, 2.0 * np.pi / 120.0
    r = np.column_stack([tr["r_eci_x_km"], tr["r_eci_y_km"], tr["r_eci_z_km"]])

    def rate(l, rr):
        ru = rr / np.linalg.norm(rr)
        return 3.0 * mu / np.linalg.norm(rr) ** 3 * (k / w) * (l @ ru) * np.cross(ru, l)

    l, worst = h[0].copy(), 0.0
    for i in range(len(r) - 1):
        dt = tr["t_s"][i + 1] - tr["t_s"][i]
        for j in range(10):
            ra = r[i] + (r[i + 1] - r[i]) * (j / 10.0)
            rb = r[i] + (r[i + 1] - r[i]) * ((j + 0.5) / 10.0)
            lm = l + 0.05 * dt * rate(l, ra)
            l = l + 0.1 * dt * rate(lm, rb)
            l /= np.linalg.norm(l)
        worst = max(worst, np.degrees(np.arccos(np.clip(l @ h[i + 1], -1, 1))))
    assert np.degrees(np.arccos(np.clip(h[0] @ h[-1], -1, 1))) > 0.2
    assert worst <= 0.002


@pytest.mark.parametrize("offset", [420.0, 450.0])
def test_ext_stream_eclipse_exit(offset):
    # issue 21, short version of the ext_5nT sweep (tools/tos_sweep.py, 20 offsets in make bench):
    # the window-grid offsets at which the eclipse exit (12,280 s) falls 140 and 170 s before a
    # window boundary, the worst of the sweep before the fix (0.39 and 0.61 deg max). Bars: the
    # issue's 5 nT / 0.05 deg targets and gate coverage >= 99.7 % (here: every pulse).
    import sys
    sys.path.insert(0, str(ROOT / "tools"))
    import tos_sweep
    r = tos_sweep.run_one(BUILD, "ext_5nT", offset)
    assert r["exits"] and abs(r["exits"][0] - 12280.0) < 30.0
    assert r["pulses"] >= 120 and r["after_exit_pulses"] >= 25
    assert r["rms_deg"] <= 0.08
    assert r["max_deg"] <= 0.25
    assert r["gate_in"] >= 0.997 * r["gate_n"] and r["gate_n"] == r["pulses"]


def test_ext2_alg2_first_window_locks():
    # issue 21, the second external stream (interball-ext2.ini: Algorithm II around the apogee of
    # 500 x 200,000 km, L0 and rate seed uplinked), INTERBALL-class sensors, first 4 h: the first
    # full Algorithm II window locks (600 s) and meets the bars with every pulse inside
    # its predicted 3 sigma. Before: the wide omega1 bracket put the first window's pulses 0.26 deg
    # off, and the uplinked seed's pulses had a predicted sigma of 0 (outside their 3 sigma).
    import sys
    sys.path.insert(0, str(ROOT / "tools"))
    import tos_sweep
    r = tos_sweep.run_one(BUILD, "ext2_ib", 600, duration=14400)
    assert r["window_lock_s"] == pytest.approx(600.0, abs=10.0)
    assert r["pulses"] >= 115 and r.get("missing", 0) == 0
    assert r["rms_deg"] <= 0.05
    assert r["max_deg"] <= 0.2
    assert r["gate_in"] == r["gate_n"] == r["pulses"]


# Run 18 of the 1000-run Tail campaign (issue 17, tools/mc/interball-tail.disp.ini, seed 1): the
# October eclipse season, a 68-min eclipse from 1,830 s (7,700 km) to 5,910 s (26,200 km), spin
# 166 s. Only ~170 s of sunlit data lie above 7,000 km (one spin), the Sun-field geometry of the
# last window below the eclipse is poor (refused as a phase window).
RUN18 = ["spacecraft.inertia_kgm2=495.4817930119477 404.4611302952288 346.5927961676993",
         "spacecraft.axis_misalignment_deg=0.9805924707641498",
         "spacecraft.misalignment_axis=-0.34027065634637155 -0.6757876107606783 0.6538554775881161",
         "spacecraft.spin_rate_rpm=0.36203959778747336", "attitude.nutation_deg=0.34551857564778365",
         "attitude.phase_deg=222.24335143725153", "orbit.epoch=2026-10-23T17:08:47Z",
         "attitude.h_ra_deg=211.5641553139603", "attitude.h_dec_deg=-11.89237087520052",
         "sensors.mag_noise_nT=1.973852899242228", "sensors.sun_noise_deg=0.007671380880508952",
         "tos.mag_bias_nT=-0.3766042071982596 0.9081095034780217 -1.265877268749029",
         "fsw.tos.c_ratio=0.3110827993495128"]


def test_tail_eclipse_season_l0():
    # issue 21 (found by the issue-17 Monte Carlo): the window cut by the eclipse after 70 s of sun
    # data put an L_m 0.9 deg off into L0 with a full window's weight; Algorithm II then ran on it
    # (S and L 3.7 deg apart: 8.2 deg phase RMS) with the pulses armed. Now a cut window stays out
    # of L0, the windows are weighted by their L0 sigma, and the L0 sigma / sin(S, L0) is in the
    # predicted phase sigma. Bars: issue 6 (Tail phase RMS <= 0.2 deg), issue 21 (every pulse
    # within its predicted 3 sigma), and pulses at all (the honest gate could close for good).
    import sys
    sys.path.insert(0, str(ROOT / "tools"))
    import tos_sweep
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(SIM), str(ROOT / "sim" / "scenarios" / "interball-tail.ini"), "--out", d,
               "--duration", "10800", "--seed", "19"]
        for s in RUN18:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, timeout=120, stdout=subprocess.DEVNULL)
        r = tos_sweep.score(d)
        s = json.loads((Path(d) / "summary.json").read_text())
    assert r["exits"] and abs(r["exits"][0] - 5900.0) < 60.0  # the eclipse is there
    assert r["pulses"] >= 20
    assert r["rms_deg"] <= 0.2 and s["tos.phase_err_rms_deg"] <= 0.2
    assert r["gate_in"] == r["gate_n"] == r["pulses"]
