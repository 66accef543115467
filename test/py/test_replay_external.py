"""docs/replay.md worked example, tested: a stream made outside the simulator (numpy + scipy's
Rotation, which writes scalar-last quaternions of the active body-to-inertial rotation; UTC
times; reference vectors in the mean equator of date) is converted by tools/stream_to_replay.py
and replayed. A torque-free 0.5 rpm spinner (tos.gg_ratio = 0), 2 Hz samples, 5 nT / 0.05 deg
noise."""
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import erfa
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
REPLAY = BUILD / "host" / "bin" / "topspin-replay"
CONV = [sys.executable, str(ROOT / "tools" / "stream_to_replay.py")]
EPOCH = "2026-03-20T12:00:00"
W = 0.5 * 2 * np.pi / 60  # rad/s
RE = 6371.2


def make_stream(path, seconds=1500.0, step=0.5, seed=3):
    rng = np.random.default_rng(seed)
    jd = erfa.taitt(*erfa.utctai(*erfa.dtf2d("UTC", 2026, 3, 20, 12, 0, 0.0)))
    pv_h, pv_b = erfa.epv00(*jd)
    sun = -pv_h[0] / np.linalg.norm(pv_h[0])  # geocentric Sun, J2000
    L = Rotation.from_rotvec(np.radians(3.0) * np.cross(sun, [0, 0, 1]) /
                             np.linalg.norm(np.cross(sun, [0, 0, 1]))).apply(sun)
    # R0: body x -> L
    R0 = Rotation.align_vectors([L], [[1.0, 0.0, 0.0]])[0]
    m = Rotation.from_euler("y", 10, degrees=True).apply([0, 0, -1.0])  # dipole axis, inertial
    inc = np.radians(65.0)
    r0 = 7000.0
    n_orb = np.sqrt(398600.4418 / r0**3)
    rows, truth = [], []
    for k in range(int(seconds / step) + 1):
        t = k * step
        u = n_orb * t
        r = r0 * np.array([np.cos(u), np.sin(u) * np.cos(inc), np.sin(u) * np.sin(inc)])
        rh = r / r0
        b = 30000.0 * (RE / r0) ** 3 * (3 * np.dot(m, rh) * rh - m)
        R = R0 * Rotation.from_rotvec([W * t, 0, 0])  # active, body -> J2000
        s_b = R.inv().apply(sun)
        b_b = R.inv().apply(b)
        s_n = Rotation.from_rotvec(rng.normal(0, np.radians(0.05), 3)).apply(s_b)
        b_n = b_b + rng.normal(0, 5.0, 3)
        # the other simulator's inertial frame: mean equator and equinox of date
        P = erfa.pmat06(jd[0], jd[1] + t / 86400.0)
        rows.append([t, *R.as_quat(), *s_n, *b_n, *(P @ sun), *(P @ b), *(P @ r)])
        truth.append((s_b, b_b, sun, b, r))
    names = ["time_s", "qx", "qy", "qz", "qw", "sbx", "sby", "sbz", "bbx", "bby", "bbz",
             "sx", "sy", "sz", "bx", "by", "bz", "rx", "ry", "rz"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        w.writerows([[repr(float(x)) for x in r] for r in rows])
    return truth


ARGS = ["--time", "time_s", "--epoch", EPOCH, "--time-scale", "utc", "--frame", "mean-of-date",
        "--sun-ref", "sx,sy,sz", "--field-ref", "bx,by,bz", "--pos", "rx,ry,rz"]
QUAT = ["--quat", "qx,qy,qz,qw", "--quat-order", "scalar-last", "--quat-sense", "active",
        "--quat-direction", "body-to-eci"]


@pytest.fixture(scope="module")
def stream(tmp_path_factory):
    d = tmp_path_factory.mktemp("ext")
    truth = make_stream(d / "ext.csv")
    return d, truth


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def vec(r, p, s=""):
    return np.array([float(r[f"{p}_{a}{s}"]) for a in "xyz"])


def test_converter_conventions(stream):
    d, truth = stream
    # body vectors computed from the quaternion: equal to the noiseless truth only with the
    # stated conventions (scalar-last, active, body-to-eci); a wrong order is caught
    subprocess.run(CONV + [str(d / "ext.csv"), str(d / "q.csv"), *ARGS, *QUAT], check=True)
    rows = read(d / "q.csv")
    for r, (s_b, b_b, sun, b, pos) in zip(rows[::97], truth[::97]):
        assert np.allclose(vec(r, "sun2.s_body"), s_b, atol=1e-9)
        assert np.allclose(vec(r, "mag.b_body", "_nT"), b_b, atol=1e-6)
        # of-date -> J2000 undone: back to the generator's J2000 vectors
        assert np.allclose(vec(r, "ref.sun_eci"), sun, atol=1e-12)
        assert np.allclose(vec(r, "ref.r_eci", "_km"), pos, atol=1e-8)
    bad = [a if a != "scalar-last" else "scalar-first" for a in QUAT]
    subprocess.run(CONV + [str(d / "ext.csv"), str(d / "bad.csv"), *ARGS, *bad], check=True)
    r = read(d / "bad.csv")[10]
    assert not np.allclose(vec(r, "sun2.s_body"), truth[10][0], atol=1e-3)
    # the epoch: UTC -> TT as the simulator's own parser does (an independent implementation)
    out = d / "sim"
    subprocess.run([str(SIM), str(ROOT / "sim" / "scenarios" / "leo_spinner.ini"), "--out", str(out),
                    "--quiet", "--duration", "1", "--set", f"orbit.epoch={EPOCH}Z"], check=True,
                   capture_output=True)
    assert int(rows[0]["t_us"]) == int(read(out / "sensors.csv")[0]["t_us"])


def test_external_stream_replays_and_locks(stream, tmp_path):
    d, truth = stream
    subprocess.run(CONV + [str(d / "ext.csv"), str(tmp_path / "s.csv"), *ARGS,
                           "--sun-body", "sbx,sby,sbz", "--mag-body", "bbx,bby,bbz"], check=True)
    cfg = tmp_path / "replay.ini"
    cfg.write_text("[fsw]\napp = interball\n; torque-free truth: no gravity-gradient precession\n"
                   "tos.gg_ratio = 0\ntos.sample_step_s = 1\ntos.window_s = 600\n"
                   "; the block carries the other simulator's field: no onboard field-model error\n"
                   "tos.field_err_deg = 0\n")
    p = subprocess.run([str(REPLAY), "--in", str(tmp_path / "s.csv"), "--out", str(tmp_path / "r"),
                        "--config", str(cfg)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert s["replay.tos_use_codes"] == 0  # s_body columns, no K1/K2: chosen from the columns
    assert s["replay.locked"] is True, s.get("replay.not_locked_reasons")
    last = read(tmp_path / "r" / "fsw.csv")[-1]
    assert float(last["tos.omega1_radps"]) == pytest.approx(W, rel=1e-4)
