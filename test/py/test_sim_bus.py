"""topspin-sim --bus: the simulator drives the flight executive over the CAN bus link.

- `--bus loop` (flight node in process, through the codec) against the direct in-process run:
  SCD spin-up is bit-identical (its sensors are coarser than the codec LSBs); INTERBALL differs
  only by the codec's rounding of the sun-sensor angles, so its top-of-spin metrics agree to a
  small fraction of their values;
- a remote topspin-fsw on an SLCAN pty gives exactly the loop run;
- the flight side refusing the run (another application) and a silent flight side end the run
  with exit status 3 and a message, in bounded time; the refusing topspin-fsw is told to exit;
- --bus-fields-every keeps every fsw.csv row (rows always request the fields);
- --bus-params node: the node keeps its own parameters (given with topspin-fsw --param);
- the candump log of a run decodes with cantools (STEP Fields signal, DONE, SEG_PARAMS)."""
import csv
import json
import os
import re
import subprocess
import time
from pathlib import Path

import cantools

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios"
TIMING = ("run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall")


def sim(scen, out, *extra, duration=60, timeout=120):
    return subprocess.run([str(BIN / "topspin-sim"), str(SCEN / scen), "--out", str(out),
                           "--duration", str(duration), "--quiet", *extra],
                          capture_output=True, text=True, timeout=timeout)


def rows(path):
    with open(path) as f:
        return list(csv.reader(f))


def summary(d):
    s = json.loads((Path(d) / "summary.json").read_text())
    return {k: v for k, v in s.items()
            if k not in TIMING and not k.startswith(("bus.", "can.", "fsw.tc_", "fsw.ttq_"))}
    # (fsw.tc_*, fsw.ttq_*: the executive's counters, reported by the in-process flight only)


def start_fsw(*extra):
    p = subprocess.Popen([str(BIN / "topspin-fsw"), "--slcan", "pty", "--idle-timeout", "10",
                          *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0, line = time.monotonic(), ""
    while "SLCAN pty" not in line and time.monotonic() - t0 < 5:
        line = p.stderr.readline()
    m = re.search(r"SLCAN pty (\S+)", line)
    assert m, f"topspin-fsw did not announce its pty: {line!r}"
    return p, m.group(1)


def test_loop_equals_in_process_scd(tmp_path):
    a, b = tmp_path / "in", tmp_path / "loop"
    assert sim("scd2-spinup.ini", a).returncode == 0
    r = sim("scd2-spinup.ini", b, "--bus", "loop")
    assert r.returncode == 0, r.stderr
    for f in ("fsw.csv", "truth.csv", "sensors.csv"):
        assert rows(a / f) == rows(b / f), f
    assert summary(a) == summary(b)
    s = json.loads((b / "summary.json").read_text())
    assert s["bus.frames"] == 601 and s["bus.timeouts"] == 0 and s["can.dropped"] == 0
    assert s["bus.node_missing_sensor_frames"] == 0
    bus = rows(b / "bus.csv")
    assert bus[0] == ["frame", "t_us", "status", "instr"] and len(bus) == 602
    assert all(r[2] == "0" for r in bus[1:])


def test_loop_interball_differs_only_by_codec_rounding(tmp_path):
    a, b = tmp_path / "in", tmp_path / "loop"
    # 2400 s: the TS lock gate opens at 1800 s on this perigee start (issue 21, docs/tos.md)
    assert sim("interball-auroral.ini", a, duration=2400).returncode == 0
    assert sim("interball-auroral.ini", b, "--bus", "loop", duration=2400).returncode == 0
    # the plant does not see the estimator: the same physical truth (the scoring columns of the
    # INTERBALL model, tos.*, follow the pulses and differ)
    ta, tb = rows(a / "truth.csv"), rows(b / "truth.csv")
    n = ta[0].index("sun_aspect_deg") + 1
    assert [r[:n] for r in ta] == [r[:n] for r in tb]
    sa, sb = summary(a), summary(b)
    assert sa["tos.pulses_scored"] == sb["tos.pulses_scored"] > 0
    # the sun-sensor angles travel with a 1e-9 rad LSB: the estimator sees changes of that
    # order, far below its 0.05 deg phase error
    assert abs(sa["tos.phase_err_rms_deg"] - sb["tos.phase_err_rms_deg"]) < 1e-3
    assert abs(sa["tos.omega_rel_err"] - sb["tos.omega_rel_err"]) < 1e-7


def test_slcan_pty_equals_loop(tmp_path):
    p, pty = start_fsw("--app", "interball")
    try:
        r = sim("interball-auroral.ini", tmp_path / "pty", "--bus", f"slcan:{pty}",
                "--bus-log", str(tmp_path / "run.log"), duration=30)
        out, _ = p.communicate(timeout=20)
    finally:
        p.kill()
    assert r.returncode == 0, r.stderr
    assert p.returncode == 0
    assert "fsw.steps=301" in out
    assert sim("interball-auroral.ini", tmp_path / "loop", "--bus", "loop",
               duration=30).returncode == 0
    for f in ("fsw.csv", "truth.csv", "bus.csv"):
        assert rows(tmp_path / "pty" / f) == rows(tmp_path / "loop" / f), f
    assert summary(tmp_path / "pty") == summary(tmp_path / "loop")
    # the recorded traffic decodes with cantools
    db = cantools.database.load_file(str(ROOT / "tools" / "can" / "topspin.dbc"))
    seen = {}
    for line in (tmp_path / "run.log").read_text().splitlines()[:4000]:
        _, _, frame = line.split()
        ident, data = frame.split("#")
        msg = db.get_message_by_frame_id(int(ident, 16))
        seen.setdefault(msg.name, msg.decode(bytes.fromhex(data), decode_choices=False))
    assert seen["STEP"]["Fields"] == 1  # the simulator asks for the fields every frame
    assert seen["DONE"]["Idle"] == 0 and seen["DONE"]["Status"] == 0
    assert "SEG_PARAMS" in seen and "SEG_FIELDS" in seen and "SUN2_RAW" in seen


def test_refused_run_ends_with_a_message(tmp_path):
    p, pty = start_fsw("--app", "scd")
    try:
        t0 = time.monotonic()
        r = sim("interball-auroral.ini", tmp_path / "x", "--bus", f"slcan:{pty}", duration=30)
        p.communicate(timeout=10)  # told to exit by END
    finally:
        p.kill()
    assert r.returncode == 3
    assert "not running the application" in r.stderr and "ERR_ARG" in r.stderr
    assert time.monotonic() - t0 < 15


def test_silent_flight_side_times_out(tmp_path):
    master, slave = os.openpty()  # a pty nobody serves
    try:
        t0 = time.monotonic()
        r = sim("interball-auroral.ini", tmp_path / "x", "--bus", f"slcan:{os.ttyname(slave)}",
                "--bus-timeout-ms", "500", duration=30, timeout=30)
    finally:
        os.close(master)
        os.close(slave)
    assert r.returncode == 3
    assert "no DONE for frame 0 within 500 ms" in r.stderr
    assert time.monotonic() - t0 < 10


def test_fields_every_keeps_rows(tmp_path):
    assert sim("scd2-spinup.ini", tmp_path / "a", "--bus", "loop").returncode == 0
    assert sim("scd2-spinup.ini", tmp_path / "b", "--bus", "loop",
               "--bus-fields-every", "10").returncode == 0
    assert rows(tmp_path / "a" / "fsw.csv") == rows(tmp_path / "b" / "fsw.csv")
    sa = json.loads((tmp_path / "a" / "summary.json").read_text())
    sb = json.loads((tmp_path / "b" / "summary.json").read_text())
    assert sb["can.rx_frames"] < sa["can.rx_frames"] / 2  # fewer field segments on the bus


def test_params_node_keeps_its_own(tmp_path):
    p, pty = start_fsw("--app", "scd", "--param", "spincoil.mag_rate_hz=10")
    try:
        r = sim("scd2-spinup.ini", tmp_path / "node", "--bus", f"slcan:{pty}",
                "--bus-params", "node", duration=20)
        p.communicate(timeout=20)
    finally:
        p.kill()
    assert r.returncode == 0, r.stderr
    assert sim("scd2-spinup.ini", tmp_path / "loop", "--bus", "loop",
               duration=20).returncode == 0
    assert rows(tmp_path / "node" / "fsw.csv") == rows(tmp_path / "loop" / "fsw.csv")
    # a scenario whose parameters do not fit the PARAMS message says what to do
    r = sim("scd2-precession.ini", tmp_path / "big", "--bus", "loop", duration=1)
    assert r.returncode == 1 and "--bus-params node" in r.stderr


UPLINK = ("uplink.off=10 0x0401 00",      # TS_SPINCOIL_TC_SET_MODE(OFF), immediate, sent at 10 s
          "uplink.up=5 0x0401 02 @30")    # TS_SPINCOIL_TC_SET_MODE(UP), sent at 5 s, time-tagged for 30 s


def uplink_run(out, *extra):
    sets = []
    for u in UPLINK + ("sim.output_interval_s=0.1",):
        sets += ["--set", u]
    return sim("scd2-spinup.ini", out, *sets, *extra, duration=40)


def test_uplink_telecommands(tmp_path):
    """[uplink] telecommands reach the flight executive at the right frame, in process and over
    the bus (single-frame TC and segmented time-tagged SEG_TC), with the same effect."""
    assert uplink_run(tmp_path / "in").returncode == 0
    r = uplink_run(tmp_path / "loop", "--bus", "loop")
    assert r.returncode == 0, r.stderr
    p, pty = start_fsw("--app", "scd")
    try:
        r = uplink_run(tmp_path / "pty", "--bus", f"slcan:{pty}")
        out, _ = p.communicate(timeout=20)
    finally:
        p.kill()
    assert r.returncode == 0, r.stderr
    assert "fsw.tc_accepted=2" in out and "fsw.tc_rejected=0" in out
    rows_in = rows(tmp_path / "in" / "fsw.csv")
    assert rows_in == rows(tmp_path / "loop" / "fsw.csv") == rows(tmp_path / "pty" / "fsw.csv")
    col = rows_in[0].index("scd.auto_mode")
    t0 = int(rows_in[1][0])
    for r in rows_in[1:]:
        t = (int(r[0]) - t0) / 1e6
        want = 1.0 if t < 10.0 - 1e-6 else (0.0 if t < 30.0 - 1e-6 else 2.0)
        assert float(r[col]) == want, (t, r[col])
    assert json.loads((tmp_path / "in" / "summary.json").read_text())["uplink.sent"] == 2


def test_uplink_errors_name_the_key(tmp_path):
    for bad, why in (("uplink.x=10 0x0401 0G", "bad data"), ("uplink.x=-1 0x0401", "bad send"),
                     ("uplink.x=1 0x10000", "bad opcode"), ("uplink.x=1 0x0401 00 30", "time tag"),
                     ("uplink.x=1", "expected")):
        r = sim("scd2-spinup.ini", tmp_path / "x", "--set", bad, duration=1)
        assert r.returncode == 1 and "uplink.x" in r.stderr and why in r.stderr, (bad, r.stderr)


def test_precession_table_as_uplink(tmp_path):
    """SCD2 manoeuvre table: the [uplink] form (TS_SPINCOIL_TC_MNV_BLOCK telecommands, generated by
    tools/plan_to_uplink.py) flies exactly the [fsw] parameter form, in process and over the bus
    (where 115 parameters do not fit PARAMS)."""
    import sys
    gen = subprocess.run([sys.executable, str(ROOT / "tools" / "plan_to_uplink.py"),
                          str(SCEN / "scd2-precession.ini")], capture_output=True, text=True,
                         check=True).stdout
    assert gen == (SCEN / "scd2-precession-uplink.ini").read_text(), "regenerate the uplink form"
    a, b, c = tmp_path / "params", tmp_path / "uplink", tmp_path / "bus"
    assert sim("scd2-precession.ini", a, duration=7200).returncode == 0
    assert sim("scd2-precession-uplink.ini", b, duration=7200).returncode == 0
    r = sim("scd2-precession-uplink.ini", c, "--bus", "loop", duration=7200)
    assert r.returncode == 0, r.stderr
    assert rows(a / "fsw.csv") == rows(b / "fsw.csv") == rows(c / "fsw.csv")
    assert rows(a / "truth.csv") == rows(b / "truth.csv") == rows(c / "truth.csv")
    sb = json.loads((b / "summary.json").read_text())
    assert sb["uplink.sent"] == 4 and sb["precession.coil_on_h"] > 1.0  # the table really ran
    sa, sc = summary(a), summary(c)
    for k in ("precession.final_err_deg", "precession.coil_on_h", "spincoil.rate_mag_samples"):
        assert sa[k] == sc[k], k
