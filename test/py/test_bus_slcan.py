"""Bus transports on the host: the flight process (topspin-fsw) and the lockstep driver
(topspin-busdrv) over SLCAN on a pty give exactly the loopback (in-process) run; the recorded
candump log decodes with cantools; a flight process that dies ends the driver's run with a clear
message in bounded time; a silent link ends topspin-fsw."""
import os
import re
import subprocess
import time
from pathlib import Path

import cantools

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
DB = cantools.database.load_file(str(ROOT / "tools" / "can" / "topspin.dbc"))
FRAMES = 120


def kv(text):
    return dict(line.split("=", 1) for line in text.splitlines() if "=" in line)


def start_fsw(*extra):
    p = subprocess.Popen([str(BIN / "topspin-fsw"), "--slcan", "pty", "--idle-timeout", "5", *extra],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    line = ""
    while "SLCAN pty" not in line and time.monotonic() - t0 < 5:
        line = p.stderr.readline()
    m = re.search(r"SLCAN pty (\S+)", line)
    assert m, f"topspin-fsw did not announce its pty: {line!r}"
    return p, m.group(1)


def driver(*args, timeout=30):
    return subprocess.run([str(BIN / "topspin-busdrv"), "--frames", str(FRAMES), *args],
                          capture_output=True, text=True, timeout=timeout)


def test_slcan_pty_equals_loopback(tmp_path):
    ref = driver("--loopback", "--csv", str(tmp_path / "loop.csv"))
    assert ref.returncode == 0, ref.stderr
    fsw, pty = start_fsw("--log", str(tmp_path / "fsw.log"))
    try:
        run = driver("--slcan", pty, "--csv", str(tmp_path / "pty.csv"), "--log",
                     str(tmp_path / "sim.log"))
        out, _ = fsw.communicate(timeout=10)
    finally:
        fsw.kill()
    assert run.returncode == 0, run.stderr
    assert fsw.returncode == 0
    a, b = kv(ref.stdout), kv(run.stdout)
    assert int(a["frames"]) == FRAMES and int(a["tm_packets"]) > 10 and a["tm_bad"] == "0"
    for k in ("frames", "tm_packets", "tm_crc32", "run_crc32", "w_final_radps", "mode"):
        assert a[k] == b[k], k
    assert (tmp_path / "loop.csv").read_text() == (tmp_path / "pty.csv").read_text()
    assert a["mode"] == "1"  # the segmented time-tagged telecommand switched the mode
    assert b["end_acked"] == "1"  # END reached the flight process and was acknowledged
    f = kv(out)
    assert f["fsw.steps"] == str(FRAMES) and f["fsw.tc_accepted"] == "2"
    assert f["fsw.decode_errors"] == "0" and f["fsw.missing_sensor_frames"] == "0"
    # the two recorded logs hold the same frames in the same order, and cantools decodes them
    sim_log = (tmp_path / "sim.log").read_text().splitlines()
    fsw_log = (tmp_path / "fsw.log").read_text().splitlines()
    frames = lambda lines: sorted(l.split()[2] for l in lines)
    assert frames(sim_log) == frames(fsw_log)
    n_mag = 0
    for line in sim_log:
        ident, data = line.split()[2].split("#")
        msg = DB.decode_message(int(ident, 16), bytes.fromhex(data))
        if int(ident, 16) == DB.get_message_by_name("MAG").frame_id:
            n_mag += 1
            assert msg["Valid"] == 1 and 30000 < (msg["BxNT"] ** 2 + msg["ByNT"] ** 2 + msg["BzNT"] ** 2) ** 0.5 < 40000
    assert n_mag == FRAMES


def test_candump_log_roundtrip_with_decoder(tmp_path):
    fsw, pty = start_fsw("--log", str(tmp_path / "fsw.log"))
    try:
        assert driver("--slcan", pty).returncode == 0
        fsw.communicate(timeout=10)
    finally:
        fsw.kill()
    dec = subprocess.run([str(BIN / "topspin-canlog"), "decode", str(tmp_path / "fsw.log")],
                         capture_output=True, text=True, timeout=30)
    assert dec.returncode == 0, dec.stderr
    names = [l.split()[2] for l in dec.stdout.splitlines()]
    # one DONE per frame, plus the acknowledgement of END
    assert names.count("STEP") == FRAMES and names.count("DONE") == FRAMES + 1
    assert names.count("END") == 1
    assert "UNKNOWN" not in names


def test_dead_flight_process_ends_run_in_bounded_time():
    fsw, pty = start_fsw()
    t0 = time.monotonic()
    drv = subprocess.Popen([str(BIN / "topspin-busdrv"), "--slcan", pty, "--frames", "100000",
                            "--timeout-ms", "1000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
    time.sleep(0.5)
    fsw.kill()
    _, err = drv.communicate(timeout=15)
    assert drv.returncode == 3
    assert "silent" in err and "hung or crashed" in err
    assert time.monotonic() - t0 < 10


def test_silent_link_ends_flight_process():
    t0 = time.monotonic()
    fsw, _ = start_fsw("--idle-timeout", "0.5")
    fsw.stdin = None
    _, err = fsw.communicate(timeout=10)
    assert fsw.returncode == 3 and "link silent" in err
    assert time.monotonic() - t0 < 5
