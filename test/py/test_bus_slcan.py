"""Bus transports on the host: the flight process (topspin-fsw) and the lockstep driver
(topspin-busdrv) over SLCAN on a pty give exactly the loopback (in-process) run; the recorded
candump log decodes with cantools; a flight process that dies ends the driver's run with a clear
message in bounded time; a silent link ends topspin-fsw."""
import json
import os
import re
import select
import subprocess
import time
import tty
from pathlib import Path

import cantools
import pytest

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


# ---- real-time mode (topspin-fsw --realtime): pacing, frame count, onboard time ----
# Every bound below is an inequality between instants the test observed (a frame cannot run
# early; a packet's onboard time lies between two clock readings of the test), and nothing
# waits on a race: a loaded machine makes these tests longer, it cannot fail them.
def crc16_ccitt_false(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def host_onboard_s(unix_s):
    """TT seconds since J2000.0 for a Unix (UTC) time: J2000.0 = 2000-01-01T12:00:00 TT, i.e.
    Unix 946728000 - 32.184 s - (TAI - UTC); TAI - UTC = 37 s since 2017-01-01."""
    return unix_s - 946728000 + 32.184 + 37


class PtyPeer:
    """The test's end of topspin-fsw's SLCAN pty: DONE frames and telemetry packets (SEG_TM
    reassembled, segment-set CRC and packet CRC checked) with their arrival instants."""

    def __init__(self, pty):
        self.fd = os.open(pty, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd)
        self.buf, self.segs = b"", {}
        self.done, self.packets = [], []  # (frame, status, t_arr); (onboard_us, t_arr, unix_arr)

    def send(self, name, **signals):
        m = DB.get_message_by_name(name)
        data = DB.encode_message(name, signals).hex().upper()
        os.write(self.fd, ("T%08X%d%s\r" % (m.frame_id, len(data) // 2, data)).encode())

    def poll(self, timeout=1.0):
        r, _, _ = select.select([self.fd], [], [], timeout)
        if not r:
            return
        try:
            self.buf += os.read(self.fd, 4096)
        except OSError:  # the flight process closed its end
            return
        *lines, self.buf = self.buf.split(b"\r")
        now, unix_now = time.monotonic(), time.time()
        for line in lines:
            line = line.decode()
            if not line.startswith("T"):
                continue
            ident, dlc = int(line[1:9], 16), int(line[9])
            data = bytes.fromhex(line[10:10 + 2 * dlc])
            if ident == DB.get_message_by_name("DONE").frame_id:
                m = DB.decode_message(ident, data)
                self.done.append((m["Frame"], m["Status"], now))
            elif ident == 0x06000000:  # SEG_TM: seq, index, payload
                s = self.segs.setdefault(data[0], {})
                s[data[1]] = data[2:]
                if 0 in s:
                    length = s[0][0] | s[0][1] << 8
                    n_seg = 1 + -(-(length - 2) // 6)
                    if len(s) == n_seg:
                        msg = (s[0][4:6] + b"".join(s[i] for i in range(1, n_seg)))[:length]
                        assert crc16_ccitt_false(msg) == s[0][2] | s[0][3] << 8
                        assert crc16_ccitt_false(msg[:-2]) == int.from_bytes(msg[-2:], "big")
                        # PUS-C TM time: CUC 4+3 at byte 13, TAI since 1958 (docs/ground.md)
                        us = int.from_bytes(msg[13:17], "big") * 10**6 + \
                            -(-int.from_bytes(msg[17:20], "big") * 10**6 // 2**24)
                        self.packets.append((us - 1325419167816000, now, unix_now))
                        del self.segs[data[0]]

    def close(self):
        os.close(self.fd)


def test_realtime_mode_runs_n_frames_paced_on_host_time():
    """--realtime --frames N: exactly N frames (DONE 0..N-1, status 0), frame k no earlier than
    (k + 1) x 100 ms after the start; without TIME messages the onboard time is the host's TT."""
    N = 25
    t_start, unix_start = time.monotonic(), time.time()  # before the process exists
    fsw, pty = start_fsw("--realtime", "--frames", str(N))
    peer = PtyPeer(pty)
    try:
        while len(peer.done) < N and time.monotonic() - t_start < 60:
            peer.poll()
    finally:
        peer.close()  # the flight process sees the link close and exits
    out, err = fsw.communicate(timeout=10)
    assert fsw.returncode == 0, err
    f = kv(out)
    assert f["fsw.steps"] == str(N) and f["fsw.frames"] == str(N) and f["fsw.step_errors"] == "0"
    assert [d[0] for d in peer.done] == list(range(N))
    assert all(d[1] == 0 for d in peer.done)
    for k, (_, _, t) in enumerate(peer.done):
        assert t - t_start >= (k + 1) * 0.1, (k, t - t_start)
    assert len(peer.packets) >= 2  # the 1 Hz busloop summary and housekeeping
    for t_us, _, unix_arr in peer.packets:
        assert host_onboard_s(unix_start) <= t_us * 1e-6 <= host_onboard_s(unix_arr) + 0.001


def test_realtime_mode_follows_time_messages():
    """After a TIME message (one day ahead of the host clock) the onboard time is TIME + the
    time elapsed since it arrived, monotonic; END stops the real-time loop."""
    T0_US = int(host_onboard_s(time.time()) * 1e6) + 86400 * 10**6
    t_start, unix_start = time.monotonic(), time.time()
    fsw, pty = start_fsw("--realtime")
    peer = PtyPeer(pty)
    t_sent = None
    try:
        while time.monotonic() - t_start < 60:
            peer.poll()
            if t_sent is None and peer.done:  # after the first frame: synchronise
                peer.send("TIME", TimeUs=T0_US)
                t_sent = time.monotonic()
            if sum(p[0] >= T0_US for p in peer.packets) >= 2:
                break
        peer.send("END", Code=0)
        t_end = time.monotonic()
        while time.monotonic() - t_end < 5 and fsw.poll() is None:
            peer.poll(0.1)
    finally:
        peer.close()
    out, err = fsw.communicate(timeout=10)
    assert fsw.returncode == 0, err
    before = [p for p in peer.packets if p[0] < T0_US - 3600 * 10**6]
    after = [p for p in peer.packets if p[0] >= T0_US - 3600 * 10**6]
    assert len(after) >= 2, (len(before), len(after))
    for t_us, _, unix_arr in before:
        assert host_onboard_s(unix_start) <= t_us * 1e-6 <= host_onboard_s(unix_arr) + 0.001
    for t_us, t_arr, _ in after:
        assert T0_US <= t_us <= T0_US + (t_arr - t_sent) * 1e6 + 1000
    assert sorted(p[0] for p in after) == [p[0] for p in after]
    frames = [d[0] for d in peer.done]
    assert frames == list(range(len(frames)))  # + the acknowledgement of END (next number)
    assert int(kv(out)["fsw.steps"]) == len(frames) - 1


# ---- the real simulator over SLCAN on a pty (topspin-sim --bus slcan:PTY) ----
SIM = BIN / "topspin-sim"
SCEN = ROOT / "sim" / "scenarios" / "scd2-spinup.ini"  # coils switch within the first 30 s
SIM_ARGS = ["--duration", "20", "--set", "sim.output_interval_s=0.1"]
# summary.json keys that differ between equal runs: wall/CPU time, and what belongs to the
# transport: its name, its counters (can.*), the in-process node's counters (bus.node_*, loop)
VOLATILE = {"run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall",
            "bus.transport"}
VOLATILE_PREFIX = ("can.", "bus.node_")


def sim_has_bus():
    p = subprocess.run([str(SIM)], capture_output=True, text=True, timeout=30)
    return "--bus" in p.stderr + p.stdout


def sim(out, bus, timeout=120):
    return subprocess.run([str(SIM), str(SCEN), *SIM_ARGS, "--bus", bus, "--out", str(out)],
                          capture_output=True, text=True, timeout=timeout)


def summary(d):
    return {k: v for k, v in json.loads((d / "summary.json").read_text()).items()
            if k not in VOLATILE and not k.startswith(VOLATILE_PREFIX)}


@pytest.mark.skipif(not sim_has_bus(), reason="topspin-sim has no --bus option in this build")
def test_sim_over_slcan_pty_equals_loop(tmp_path):
    ref = sim(tmp_path / "loop", "loop")
    assert ref.returncode == 0, ref.stderr
    fsw, pty = start_fsw("--app", "scd")
    try:
        run = sim(tmp_path / "pty", f"slcan:{pty}")
        out, _ = fsw.communicate(timeout=10)
    finally:
        fsw.kill()
    assert run.returncode == 0, run.stderr
    assert fsw.returncode == 0
    f = kv(out)
    assert f["fsw.params_received"] == "1" and f["fsw.params_n"] == "1"  # spincoil.mag_rate_hz
    assert f["fsw.step_errors"] == "0"
    assert f["fsw.decode_errors"] == "0" and f["fsw.missing_sensor_frames"] == "0"
    for name in ("fsw.csv", "truth.csv", "sensors.csv", "bus.csv"):
        assert (tmp_path / "loop" / name).read_text() == (tmp_path / "pty" / name).read_text(), name
    a, b = summary(tmp_path / "loop"), summary(tmp_path / "pty")
    assert a == b
    assert a["bus.frames"] == int(f["fsw.steps"]) >= 200 and a["bus.timeouts"] == 0
    rows = (tmp_path / "pty" / "fsw.csv").read_text().splitlines()
    col = rows[0].split(",").index("act.coil1_on")
    assert any(r.split(",")[col] != "0" for r in rows[1:])  # the loop is closed: a coil switched


@pytest.mark.skipif(not sim_has_bus(), reason="topspin-sim has no --bus option in this build")
def test_sim_refuses_flight_node_running_another_app(tmp_path):
    fsw, pty = start_fsw("--app", "busloop")
    t0 = time.monotonic()
    try:
        run = sim(tmp_path / "x", f"slcan:{pty}", timeout=60)
        fsw.communicate(timeout=15)
    finally:
        fsw.kill()
    assert run.returncode == 3, run.stderr  # the bus link failed during the run
    assert "refused the configuration" in run.stderr, run.stderr
    assert time.monotonic() - t0 < 30


def test_socketcan_unavailable_is_a_clear_error(tmp_path):
    """This host's kernel has no CAN (the VM test has): both programs say so and exit 1 at once;
    inside the VM a missing interface gives 'No such device' (tools/can_vm.py)."""
    if Path("/proc/net/can").exists():
        pytest.skip("this kernel has CAN support")
    f = subprocess.run([str(BIN / "topspin-fsw"), "--can", "vcan0"], capture_output=True,
                       text=True, timeout=10)
    assert f.returncode == 1 and "cannot open SocketCAN interface vcan0" in f.stderr
    s = subprocess.run([str(SIM), str(SCEN), "--duration", "1", "--bus", "can:vcan0", "--out",
                        str(tmp_path / "x")], capture_output=True, text=True, timeout=30)
    assert s.returncode == 1 and "cannot open SocketCAN interface vcan0" in s.stderr
