"""Issue 16: TC packets end to end, checked by an independent encoder/decoder (PyPI spacepackets).

The uplink (ST[20] report/set with refusals, ST[11] insert/list/delete, a bad-CRC packet) is
built with spacepackets' PusTc and given to topspin-sim as an uplink file (--uplink file:PATH).
The same uplink
- in process,
- over the bus to the flight node (--bus loop: the CAN segmented SEG_TC_PKT carries the packets
  unchanged),
- to a separate topspin-fsw on an SLCAN pty (which also writes its own tm.bin),
gives byte-identical tm.bin files; spacepackets parses every packet, and the reports say what the
TCs asked for (values, request IDs, failure codes written out here from docs/ground.md)."""
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios" / "scd2-spinup.ini"  # bit-identical in process and on the bus
sys.path.insert(0, str(ROOT / "tools" / "tmtc"))
import test_sim_bus  # noqa: E402 (its topspin-fsw launcher)
import tmtc  # noqa: E402
import topspin_tm  # noqa: E402

DURATION = 40
EXEC_APID, SCD_APID = 0x010, 0x040


def tc(service, subtype, data=b"", apid=EXEC_APID, seq=0):
    from spacepackets.ecss.tc import PusTc
    return PusTc(service=service, message_subtype=subtype, apid=apid, seq_count=seq,
                 app_data=bytes(data)).pack()


def cuc(t_us):
    coarse, fine = tmtc.us_to_cuc(t_us)
    return struct.pack(">I", coarse) + fine.to_bytes(3, "big")


def run_sim(out, *extra, uplink=None, duration=DURATION):
    out.mkdir(parents=True, exist_ok=True)
    cmd = [str(BIN / "topspin-sim"), str(SCEN), "--out", str(out), "--duration", str(duration),
           "--quiet", *extra]
    if uplink:
        cmd += ["--uplink", f"file:{uplink}"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return (out / "tm.bin").read_bytes()


@pytest.fixture(scope="module")
def uplink(tmp_path_factory):
    d = tmp_path_factory.mktemp("uplink")
    t0 = next(iter(topspin_tm.decode(run_sim(d / "t0", duration=1)))).t_us  # frame 0's time
    noop = lambda seq: tc(128, 1, seq=seq)  # noqa: E731 (exec_noop, executive APID)
    lines = [
        (1, tc(20, 3, struct.pack(">BHd", 1, 22, 20.0), seq=1)),          # spincoil.m_c_Am2
        (2, tc(20, 1, struct.pack(">BHH", 2, 22, 20), seq=2)),            # report 22 and 20
        (3, tc(20, 3, struct.pack(">BHd", 1, 22, 100.5), seq=3)),         # out of range
        (3, tc(20, 3, struct.pack(">BHd", 1, 41, 1.0), seq=4)),           # a ROSAT parameter
        (3, tc(20, 3, struct.pack(">BHdHd", 2, 20, 0.5, 22, float("nan")), seq=5)),
        (4, tc(11, 4, cuc(t0 + 30_000_000) + noop(41), seq=6)),
        (4, tc(11, 4, cuc(t0 + 35_000_000) + noop(42), seq=7)),
        (5, tc(11, 16, seq=8)),                                           # list: 41, 42
        (6, tc(11, 5, struct.pack(">BHH", 1, 0x1810, 0xC000 | 42), seq=9)),  # delete 42
        (6, tc(11, 5, struct.pack(">BHH", 1, 0x1810, 0xC000 | 43), seq=10)),  # not queued
        (7, tc(11, 16, seq=11)),                                          # list: 41
    ]
    bad = bytearray(tc(17, 1, seq=12))
    bad[-1] ^= 0xFF
    lines.append((8, bytes(bad)))
    path = d / "uplink.txt"
    path.write_text("# t_s packet\n" + "".join(f"{t} {p.hex()}\n" for t, p in lines))
    return path, t0


def start_fsw(out):
    out.mkdir(parents=True, exist_ok=True)
    return test_sim_bus.start_fsw("--app", "scd", "--out", str(out))


@pytest.fixture(scope="module")
def downlinks(uplink, tmp_path_factory):
    path, _ = uplink
    d = tmp_path_factory.mktemp("runs")
    got = {"in process": run_sim(d / "in", uplink=path),
           "bus loop": run_sim(d / "loop", "--bus", "loop", uplink=path)}
    fsw, pty = start_fsw(d / "fsw")
    try:
        got["bus slcan (sim)"] = run_sim(d / "slcan", "--bus", f"slcan:{pty}", uplink=path)
        fsw.communicate(timeout=30)
    finally:
        if fsw.poll() is None:
            fsw.kill()
    got["topspin-fsw tm.bin"] = (d / "fsw" / "tm.bin").read_bytes()
    return got


def test_same_downlink_in_process_loop_and_slcan(downlinks):
    ref = downlinks["in process"]
    assert len(ref) > 10000
    for name, buf in downlinks.items():
        assert len(buf) == len(ref) and buf == ref, f"{name}: tm.bin differs from in process"


def test_spacepackets_reads_the_reports(downlinks, uplink):
    from spacepackets.ecss.tm import PusTm
    _, t0 = uplink
    reports = []
    for raw in topspin_tm.split(downlinks["in process"]):
        tm = PusTm.unpack(raw, timestamp_len=7)  # raises on a CRC or header error
        reports.append((tm.service, tm.message_subtype, tm.source_data))

    def verif(subtype, seq, apid=EXEC_APID):
        return [r[2] for r in reports if r[:2] == (1, subtype) and
                struct.unpack_from(">HH", r[2]) == (0x1800 | apid, 0xC000 | seq)]

    # ST[20]: set, then the report of 22 (the new value) and 20 (its default is < 1)
    assert verif(7, 1) and not verif(8, 1)
    p20 = [struct.unpack(">BHd", r[2]) for r in reports if r[:2] == (20, 2)]
    assert [p[:2] for p in p20] == [(1, 22), (1, 20)]
    assert p20[0][2] == 20.0 and 0.0 <= p20[1][2] < 1.0
    # refusals with their codes: range 0x0203, unknown (a ROSAT parameter on SCD) 0x0202, and a
    # pair whose second value is NaN: 0x0203, the first not set (checked below through the
    # value that ST[20] would otherwise report)
    for seq, code in ((3, 0x0203), (4, 0x0202), (5, 0x0203)):
        f = verif(8, seq)
        assert len(f) == 1 and struct.unpack(">HHHH", f[0])[2] == code, seq
    # ST[11]: two lists (41 and 42; then 41 only), delete of 42 done, of 43 refused (0x0204)
    lists = [struct.unpack(">BqHHBBB", r[2]) for r in reports if r[:2] == (11, 10)]
    want41 = (1, t0 + 30_000_000, 0x1810, 0xC000 | 41, 128, 1, 0)
    want42 = (1, t0 + 35_000_000, 0x1810, 0xC000 | 42, 128, 1, 0)
    assert lists == [want41, want42, want41]
    assert verif(7, 9) and struct.unpack(">HHHH", verif(8, 10)[0])[2] == 0x0204
    # the kept activity is released and verified under its own request ID, the deleted one not
    assert len(verif(7, 41)) == 1 and not verif(3, 42)
    # the bad-CRC packet: acceptance failure 0x0102 (request ID as read)
    acc = [struct.unpack(">HHH", r[2]) for r in reports if r[:2] == (1, 2)]
    assert acc == [(0x1810, 0xC000 | 12, 0x0102)]


def test_nothing_half_applied(tmp_path, uplink):
    """The refused pair (20 = 0.5, 22 = NaN) set nothing: a report after it shows 20 unchanged."""
    _, t0 = uplink
    from spacepackets.ecss.tm import PusTm
    lines = [(1, tc(20, 1, struct.pack(">BH", 1, 20), seq=1)),
             (2, tc(20, 3, struct.pack(">BHdHd", 2, 20, 0.5, 22, float("nan")), seq=2)),
             (3, tc(20, 1, struct.pack(">BH", 1, 20), seq=3))]
    path = tmp_path / "up.txt"
    path.write_text("".join(f"{t} {p.hex()}\n" for t, p in lines))
    buf = run_sim(tmp_path / "run", uplink=path, duration=5)
    vals = [struct.unpack(">BHd", t.source_data)[2] for t in
            (PusTm.unpack(r, timestamp_len=7) for r in topspin_tm.split(buf))
            if (t.service, t.message_subtype) == (20, 2)]
    assert len(vals) == 2 and vals[0] == vals[1] != 0.5


def test_uplink_file_errors_name_the_line(tmp_path):
    path = tmp_path / "up.txt"
    path.write_text("1 18100000\n")  # 4 bytes: not a packet
    r = subprocess.run([str(BIN / "topspin-sim"), str(SCEN), "--out", str(tmp_path / "o"),
                        "--duration", "1", "--quiet", "--uplink", f"file:{path}"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and f"file:{path}:1:" in r.stderr, r.stderr


def test_topspin_fsw_own_uplink(tmp_path):
    """topspin-fsw --uplink udp:HOST:PORT: a TC packet sent to the flight process itself is
    accepted before its next frame (ST[17,1] -> [17,2] and [1,7] in its own tm.bin)."""
    import socket
    from spacepackets.ecss.tm import PusTm
    port = 10417
    p = subprocess.Popen([str(BIN / "topspin-fsw"), "--slcan", "pty", "--app", "scd",
                          "--idle-timeout", "10", "--out", str(tmp_path),
                          "--uplink", f"udp:127.0.0.1:{port}"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = ""
        while "SLCAN pty" not in line and p.poll() is None:
            line = p.stderr.readline()
        pty = line.split("SLCAN pty ")[1].split()[0]
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.sendto(tc(17, 1, seq=77), ("127.0.0.1", port))
        run_sim(tmp_path / "sim", "--bus", f"slcan:{pty}", duration=3)
        out, _ = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert "ground.tc_packets_completed=1" in out and "ground.tc_packets_refused=0" in out
    tms = [PusTm.unpack(r, timestamp_len=7) for r in
           topspin_tm.split((tmp_path / "tm.bin").read_bytes())]
    assert any((t.service, t.message_subtype) == (17, 2) for t in tms)
    assert any((t.service, t.message_subtype) == (1, 7) and
               struct.unpack_from(">HH", t.source_data) == (0x1810, 0xC000 | 77) for t in tms)


def test_schedule_enable_disable_reset_summary(tmp_path, uplink):
    """ST[11] [11,2] disable / [11,1] enable / [11,3] reset / [11,17] summary, built and read
    with spacepackets: an activity due while the release is disabled is held and runs at the
    enable; the [11,13] summary gives each queued activity's CUC release time and request ID
    in release order; a reset deletes every queued activity (it never runs)."""
    from spacepackets.ecss.tm import PusTm
    _, t0 = uplink
    noop = lambda seq: tc(128, 1, seq=seq)  # noqa: E731
    lines = [(1, tc(11, 4, cuc(t0 + 3_000_000) + noop(51), seq=1)),
             (1, tc(11, 4, cuc(t0 + 4_000_000) + noop(52), seq=2)),
             (2, tc(11, 2, seq=3)),                                 # disable
             (2, tc(11, 17, seq=4)),                                # summary: 51, 52
             (6, tc(11, 1, seq=5)),                                 # enable: both run now
             (7, tc(11, 4, cuc(t0 + 10_000_000) + noop(53), seq=6)),
             (8, tc(11, 3, seq=7)),                                 # reset: 53 never runs
             (9, tc(11, 17, seq=8))]                                # summary: empty
    path = tmp_path / "up.txt"
    path.write_text("".join(f"{t} {p.hex()}\n" for t, p in lines))
    tms = [PusTm.unpack(r, timestamp_len=7) for r in
           topspin_tm.split(run_sim(tmp_path / "run", uplink=path, duration=12))]

    def done(seq):  # times of the [1,7] completions of request (exec APID, seq)
        return [tmtc.cuc_to_us(int.from_bytes(t.timestamp[:4], "big"),
                               int.from_bytes(t.timestamp[4:], "big")) for t in tms
                if (t.service, t.message_subtype) == (1, 7) and
                struct.unpack_from(">HH", t.source_data) == (0x1810, 0xC000 | seq)]
    for seq in range(1, 9):
        assert len(done(seq)) == 1, seq  # every request completed
    # held while disabled (due at 3 s and 4 s), released by the first step after the enable
    # (sent at 6 s; its report carries the time of the frame before, TCs go in before a step)
    frame = 100_000
    assert done(51) == done(52) and done(5)[0] < done(51)[0] <= done(5)[0] + frame
    assert done(51)[0] >= t0 + 6_000_000
    assert not done(53)
    summaries = [t for t in tms if (t.service, t.message_subtype) == (11, 13)]
    got = [struct.unpack(">B7sHH", t.source_data) for t in summaries]
    assert [(n, tmtc.cuc_to_us(int.from_bytes(c[:4], "big"), int.from_bytes(c[4:], "big")),
             pid, sc) for n, c, pid, sc in got] == \
        [(1, t0 + 3_000_000, 0x1810, 0xC000 | 51), (1, t0 + 4_000_000, 0x1810, 0xC000 | 52)]
