"""The C CAN codec agrees with tools/can/topspin.dbc, checked with cantools as the independent
decoder/encoder: every message and signal of the C table exists in the DBC with the same id,
length and layout; frames encoded in C decode with cantools to the requested physical values
(within half an LSB) and to exactly the values the C decoder returns; frames encoded by cantools
decode in C (topspin-canlog decode) to cantools' own values; the data pool encoders put each
pool field in the signal the DBC says."""
import json
import os
import subprocess
from pathlib import Path

import cantools
import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
CANLOG = BUILD / "host" / "bin" / "topspin-canlog"
DB = cantools.database.load_file(str(ROOT / "tools" / "can" / "topspin.dbc"))


def run(*args):
    return subprocess.run([str(CANLOG), *args], capture_output=True, text=True, check=True,
                          timeout=30).stdout


@pytest.fixture(scope="module")
def vectors():
    return [json.loads(line) for line in run("vectors", "7").splitlines()]


def test_every_c_message_is_in_the_dbc(vectors):
    names = {v["name"] for v in vectors}
    assert names == {m.name for m in DB.messages}, "C table and DBC list different messages"
    for v in vectors[: len(names)]:
        m = DB.get_message_by_name(v["name"])
        assert m.frame_id == v["id"] and m.is_extended_frame, v["name"]
        assert m.length == v["dlc"], v["name"]
        assert sorted(s.name for s in m.signals) == sorted(v["phys"]), v["name"]


def test_c_encoded_frames_decode_with_cantools(vectors):
    n_checked = 0
    for v in vectors:
        m = DB.get_message_by_name(v["name"])
        got = m.decode(bytes.fromhex(v["data"]), decode_choices=False, scaling=True)
        for sig in m.signals:
            ref = got[sig.name]
            # exact agreement with the C decoder (both compute raw * scale in IEEE double)
            assert ref == pytest.approx(v["dec"][sig.name], rel=0, abs=0), (v["name"], sig.name)
            # and the C encoder rounded the requested value to the nearest LSB
            assert abs(ref - v["phys"][sig.name]) <= 0.5 * sig.scale * (1 + 1e-9), (v["name"], sig.name)
            n_checked += 1
    assert n_checked > 1000


def test_cantools_encoded_frames_decode_in_c(tmp_path):
    log = tmp_path / "cantools.log"
    expect = []
    lines = []
    for k, m in enumerate(DB.messages):
        vals = {}
        for sig in m.signals:
            lo = -(2 ** (sig.length - 1)) if sig.is_signed else 0
            hi = 2 ** (sig.length - 1) - 1 if sig.is_signed else 2 ** sig.length - 1
            raw = (lo + (k * 7919 + sig.start * 104729) % max(1, min(hi - lo, 2 ** 40))) if hi > lo else lo
            vals[sig.name] = raw * sig.scale
        data = m.encode(vals, strict=False)
        lines.append(f"(1700000000.{k:06d}) vcan0 {m.frame_id:08X}#{data.hex().upper()}")
        expect.append((m.name, m.decode(data)))
    log.write_text("\n".join(lines) + "\n")
    out = run("decode", str(log)).splitlines()
    assert len(out) == len(expect)
    for line, (name, ref) in zip(out, expect):
        parts = line.split()
        assert parts[2] == name
        got = dict(p.split("=") for p in parts[3:])
        assert set(got) == set(ref)
        for k2, v in ref.items():
            assert float(got[k2]) == pytest.approx(float(v), rel=1e-15, abs=0), (name, k2)


def test_pool_fields_land_in_their_dbc_signals():
    p = json.loads(run("pool", "3"))
    frames = {f["id"]: DB.decode_message(f["id"], bytes.fromhex(f["data"])) for f in p["frames"]}
    mag = frames[DB.get_message_by_name("MAG").frame_id]
    assert mag["Valid"] == 1
    for ax, v in zip("xyz", p["mag"]):
        assert abs(mag[f"B{ax}NT"] - v) <= 0.05 + 1e-9
    vec = frames[DB.get_message_by_name("SUN2_VEC").frame_id]
    for ax, v in zip("xyz", p["sun_body"]):
        assert abs(vec[f"S{ax}"] - v) <= 0.5e-6 + 1e-12
    ang = frames[DB.get_message_by_name("SUN2_ANG").frame_id]
    assert abs(ang["AlphaRad"] - p["alpha"]) <= 0.5e-9 and abs(ang["BetaRad"] - p["beta"]) <= 0.5e-9
    raw = frames[DB.get_message_by_name("SUN2_RAW").frame_id]
    assert (raw["K1"], raw["K2"], raw["Valid"], raw["DtUs"]) == (1234, 4321, 1, -20000)
    for i in range(2):
        g = frames[DB.get_message_by_name(f"GYRO{i}").frame_id]
        assert g["Valid"] == 1 and g["N"] == 2 and g["DtUs"] == -5000
        assert abs(g["RateRadps"] - p["gyro"][i]) <= 0.5e-10 + 1e-15
    assert DB.get_message_by_name("GYRO2").frame_id not in frames  # only n gyros are sent
    rb = frames[DB.get_message_by_name("REF_B").frame_id]
    assert rb["Valid"] == 1 and abs(rb["BxNT"] - p["ref_b"][0]) <= 0.05 + 1e-9
    rxy = frames[DB.get_message_by_name("REF_R_XY").frame_id]
    rz = frames[DB.get_message_by_name("REF_R_Z").frame_id]
    assert abs(rxy["RxKm"] - p["ref_r"][0]) <= 5e-4 + 1e-9 and abs(rz["RzKm"] - p["ref_r"][2]) <= 5e-4 + 1e-9
    c01 = frames[DB.get_message_by_name("COIL01").frame_id]
    c23 = frames[DB.get_message_by_name("COIL23").frame_id]
    assert abs(c01["Dipole0Am2"] - p["dipole"][0]) <= 0.5e-6 + 1e-12 and c01["On0"] == 1 and c01["On1"] == 0
    assert abs(c23["Dipole2Am2"] - p["dipole"][2]) <= 0.5e-6 + 1e-12 and c23["On2"] == 1
    tq = frames[DB.get_message_by_name("WHEEL_TQ01").frame_id]
    assert abs(tq["Torque1Nm"] - p["wheel_tq"][1]) <= 0.5e-9 + 1e-15
    fl = frames[DB.get_message_by_name("ACT_FLAGS").frame_id]
    assert fl["PulseArmed"] == 1 and fl["BoomDeploy"] == 1 and fl["SpringOn"] == 0
    assert fl["PulseDtUs"] == p["pulse_dt_us"]
