"""Issue 16 system test: a real Yamcs (ground/yamcs, Maven Central 5.12.2) receives the TM of an
INTERBALL run over UDP, decodes it with the generated XTCE and archives it; the archived
parameter values equal fsw.csv, no packet is lost; a TC sent from Yamcs is verified (ST[01])
and takes effect in the next housekeeping; a refused TC and a malformed TC packet get ST[01]
failure reports and change nothing. Skipped (with the reason) when mvn/java are missing."""
import csv
import os
import shutil
import socket
import struct
import subprocess
import sys
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("TOPSPIN_BUILD", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(ROOT, "tools", "tmtc"))
import tmtc  # noqa: E402
import topspin_tm  # noqa: E402

DURATION = 40  # simulated seconds, paced at 4x: 10 s of wall clock
PACE = 4
pytestmark = pytest.mark.skipif(not (shutil.which("mvn") and shutil.which("java")),
                                reason="mvn/java not installed (make deps)")


@pytest.fixture(scope="module")
def yamcs(tmp_path_factory):
    d = tmp_path_factory.mktemp("yamcs")
    t0 = time.monotonic()
    subprocess.run(["bash", os.path.join(ROOT, "tools", "ground.sh"), "start", str(d)],
                   check=True, timeout=200)
    from yamcs.client import YamcsClient
    client = YamcsClient("127.0.0.1:8090")
    yield client, d, time.monotonic() - t0
    subprocess.run(["bash", os.path.join(ROOT, "tools", "ground.sh"), "stop", str(d)],
                   timeout=60)


def wait_for(fn, timeout=20.0, step=0.25):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = fn()
        if v:
            return v
        time.sleep(step)
    return fn()


def test_yamcs_end_to_end(yamcs, tmp_path):
    client, ydir, startup_s = yamcs
    t_start = time.monotonic()
    proc = client.get_processor("topspin", "realtime")
    archive = client.get_archive("topspin")
    out = tmp_path / "run"
    sim = subprocess.Popen([os.path.join(BUILD, "host", "bin", "topspin-sim"),
                            os.path.join(ROOT, "sim", "scenarios", "interball-auroral.ini"),
                            "--out", str(out), "--duration", str(DURATION), "--set",
                            "sim.output_interval_s=1", "--quiet", "--pace", str(PACE),
                            "--downlink", "udp:127.0.0.1:10015",
                            "--uplink", "udp:127.0.0.1:10025"])
    try:
        # TM arrives: the executive housekeeping is in the realtime processor
        assert wait_for(lambda: proc.get_parameter_value("/topspin/frame") is not None, 15)
        # 1) a valid TC from Yamcs: TOS L0 uplink
        proc.issue_command("/topspin/tos_set_l0", args={"l0_x": 0.0, "l0_y": 0.6, "l0_z": 0.8})
        time.sleep(1.0)
        # 2) refused by the flight software: executive mode 5 (INTERBALL has one mode)
        proc.issue_command("/topspin/exec_set_mode", args={"mode": 5})
        time.sleep(1.0)
        # 4) ST[20] typed commands of the XTCE: an enumeration (tos.harmonics = spin) and a
        # boolean (tos.use_codes = False), then a report of both; an unknown label is refused
        # by Yamcs itself before anything is sent
        proc.issue_command("/topspin/param_set_tos_harmonics", args={"value": "spin"})
        proc.issue_command("/topspin/param_set_tos_use_codes", args={"value": False})
        time.sleep(0.5)
        proc.issue_command("/topspin/param_report_req",
                           args={"n": 2, "param_id": 8, "more_ids": b"\x00\x09"})
        with pytest.raises(Exception):
            proc.issue_command("/topspin/param_set_tos_harmonics", args={"value": "bogus"})
        time.sleep(1.0)
        # 3) malformed: a TC packet with a bad CRC, straight to the flight software's uplink
        bad = bytearray(struct.pack(">HHHBBBH", 0x1810, 0xC000 | 1234, 7, 0x2F, 128, 2, 0))
        bad += b"\x00\x00\x00"  # mode 0 and a wrong CRC
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.sendto(bytes(bad), ("127.0.0.1", 10025))
        assert sim.wait(timeout=DURATION / PACE + 60) == 0
    finally:
        if sim.poll() is None:
            sim.kill()
    tm = (out / "tm.bin").read_bytes()
    table = tmtc.Table()
    packets = list(topspin_tm.decode(tm, table))
    hk_def = {t.app: t for t in table.app_hk}["interball"]

    # every downlinked packet archived, sequence counts continuous per APID
    def archived():
        return list(archive.list_packets())
    arch = wait_for(lambda: (lambda a: a if len(a) >= len(packets) else None)(archived()), 20)
    assert arch is not None and len(arch) == len(packets)
    seqs = {}
    for p in sorted(arch, key=lambda p: (p.generation_time, p.sequence_number)):
        seqs.setdefault(p.sequence_number >> 16, []).append(p.sequence_number & 0x3FFF)
    for apid, s in seqs.items():
        s.sort()
        assert s == list(range(s[0], s[0] + len(s))), f"APID {apid:#x}: gap"
    archived_bins = sorted(bytes(p.binary) for p in arch)
    assert archived_bins == sorted(packets_raw.raw for packets_raw in packets)

    # archived parameter values (decoded by Yamcs with the XTCE) equal fsw.csv
    with open(out / "fsw.csv") as f:
        fsw = {int(r["t_us"]): r for r in csv.DictReader(f)}
    hk_times = [p.t_us for p in packets if p.defn is hk_def]
    for field in ("tos.gamma_rad", "tos.omega1_radps", "tos.pulse_t_us", "orbit.r_x_km"):
        name = "/topspin/" + tmtc.field_param(field)
        vals = wait_for(lambda: (lambda v: v if len(v) >= len(hk_times) else None)(
            list(archive.list_parameter_values(name))), 20)
        assert vals is not None, name
        vals = sorted(vals, key=lambda v: v.generation_time)
        assert len(vals) == len(hk_times)
        for t_us, v in zip(hk_times, vals):
            assert v.eng_value == float(fsw[t_us][field]), (field, t_us)

    # ST[01] reports: the L0 uplink accepted, started, completed; the mode refused (code 2,
    # TS_ERR_RANGE); the bad-CRC packet refused at acceptance (0x0102) with its request ID
    by = {}
    for p in packets:
        by.setdefault(p.defn.name if p.defn else "unknown", []).append(p)

    def reports(name, packet_id):
        return [dict(p.defn.decode(p.data)) | {"t_us": p.t_us} for p in by.get(name, [])
                if dict(p.defn.decode(p.data))["req_packet_id"] == packet_id]
    l0_done = reports("done_ok", 0x1830)
    assert len(reports("acc_ok", 0x1830)) == 1 and len(reports("start_ok", 0x1830)) == 1
    assert len(l0_done) == 1
    fail = reports("done_fail", 0x1810)
    assert len(fail) == 1 and fail[0]["failure_code"] == 2 and fail[0]["fail_opcode"] == 0x0002
    acc_fail = reports("acc_fail", 0x1810)
    assert len(acc_fail) == 1 and acc_fail[0]["failure_code"] == 0x0102
    assert acc_fail[0]["req_seq_ctrl"] == 0xC000 | 1234
    # effect in the next housekeeping: L0 known and equal to the uplinked direction
    nxt = [p for p in packets if p.defn is hk_def and p.t_us >= l0_done[0]["t_us"]][0]
    v = dict(zip(hk_def.fields, (x for _, x in nxt.defn.decode(nxt.data))))
    assert v["tos.l_known"] == 1.0
    assert abs(v["tos.l0_y"] - 0.6) < 1e-9 and abs(v["tos.l0_z"] - 0.8) < 1e-9
    # nothing of the refused TCs applied: the mode stays 0 in every report
    assert all(dict(zip(hk_def.fields, (x for _, x in p.defn.decode(p.data))))["exec.mode"] == 0
               for p in packets if p.defn is hk_def)
    # the typed ST[20] sets completed and the u8 reports (decoded by Yamcs too) show the values
    assert len(reports("done_ok", 0x1810)) >= 3  # the two sets and the report request
    rep = [dict(p.defn.decode(p.data)) for p in by.get("param_report_u8", [])]
    assert [(r["param_id"], r["param_value_u8"]) for r in rep] == [(8, 1), (9, 0)]
    u8 = wait_for(lambda: (lambda v: v if len(v) >= 2 else None)(
        list(archive.list_parameter_values("/topspin/param_value_u8"))), 20)
    assert u8 is not None and sorted(v.eng_value for v in u8) == [0, 1]
    # command history in Yamcs has both commands
    names = {c.name for c in archive.list_command_history()}
    assert {"/topspin/tos_set_l0", "/topspin/exec_set_mode"} <= names
    elapsed = startup_s + time.monotonic() - t_start
    print(f"yamcs start-up {startup_s:.1f} s, start-up + test {elapsed:.1f} s")
    assert elapsed < 120


@pytest.mark.skipif(not (shutil.which("chromium") or shutil.which("chromium-browser")),
                    reason="chromium not installed (mk/ground.apt, make deps)")
def test_yamcs_display_screenshot(yamcs, tmp_path):
    """The Topspin display (ground/yamcs/displays/topspin.yaml, a Yamcs parameter list) in the
    Yamcs web interface, shot by headless Chromium while an INTERBALL run streams to Yamcs: every
    parameter shows a numeric value and the frame counter moves (live values, not an error)."""
    import ground_shot  # noqa: PLC0415 (tools/tmtc)
    url = "http://127.0.0.1:8090"
    list_id, params = ground_shot.create_display(url)
    png = os.path.join(BUILD, "ground", "test-display.png")
    sims = []  # started once the page lists the parameters: the 600 s TOS report is sent once
    try:
        why, text = ground_shot.shoot(
            url, png, list_id, params, wait_s=30,
            on_loaded=lambda: sims.append(ground_shot.stream(660, 60, str(tmp_path / "run"))))
    finally:
        for sim in sims:
            sim.kill()
            sim.wait()
    assert not why, f"{png}: {why}\n{text[-800:]}"
    vals = ground_shot.page_values(text, params)
    assert 0.04 < float(vals["/topspin/tos_omega1_radps"]) < 0.07  # INTERBALL: 0.5 rpm spin
    assert os.path.getsize(png) > 20000
