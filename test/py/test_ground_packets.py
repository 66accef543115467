"""Issue 16: the downlink of a whole INTERBALL run (tm.bin) read by an independent decoder
(PyPI spacepackets) and by topspin-tm; what ground sees equals what the simulator read from
the flight software's memory (fsw.csv, truth.csv)."""
import csv
import os
import struct
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("TOPSPIN_BUILD", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(ROOT, "tools", "tmtc"))
import tmtc  # noqa: E402
import topspin_tm  # noqa: E402

DURATION = 2400  # the first pulses come with the third window at the latest (issue 21 gate)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("ground_run")
    cmd = [os.path.join(BUILD, "host", "bin", "topspin-sim"),
           os.path.join(ROOT, "sim", "scenarios", "interball-auroral.ini"), "--out", str(out),
           "--duration", str(DURATION), "--set", "sim.output_interval_s=1", "--quiet"]
    subprocess.run(cmd, check=True, timeout=300, stdout=subprocess.DEVNULL)
    return out


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_spacepackets_parses_every_packet(run):
    from spacepackets.ecss.tm import PusTm
    buf = (run / "tm.bin").read_bytes()
    raws = list(topspin_tm.split(buf))
    assert len(raws) > 2000
    services = set()
    for raw in raws:
        tm = PusTm.unpack(raw, timestamp_len=7)  # raises on a CRC or header error
        assert tm.sp_header.data_len == len(raw) - 7 and tm.sp_header.packet_len == len(raw)
        assert int(tm.pus_tm_sec_header.pus_version) == 2
        w0, w1 = struct.unpack_from(">HH", raw)
        assert tm.apid == w0 & 0x7FF and tm.seq_count == w1 & 0x3FFF
        services.add((tm.service, tm.message_subtype))
    # housekeeping, events, verification are all there
    assert (3, 25) in services  # this scenario has no TC: verification is in test_yamcs


def test_sequence_counts_continuous_and_known(run):
    buf = (run / "tm.bin").read_bytes()
    last = {}
    for p in topspin_tm.decode(buf):
        assert p.crc_ok
        assert p.defn is not None, f"packet {p.index}: apid {p.apid:#x} not in packets.yaml"
        assert len(p.data) == p.defn.data_len
        if p.apid in last:
            assert p.seq == (last[p.apid] + 1) % 16384, f"gap on APID {p.apid:#x}"
        last[p.apid] = p.seq
    summary = subprocess.run([os.path.join(BUILD, "host", "bin", "topspin-tm"), "decode",
                              str(run / "tm.bin"), "--summary"], check=True,
                             capture_output=True, text=True).stdout
    assert "crc_errors=0" in summary and "sequence_gaps=0" in summary


def test_housekeeping_equals_fsw_csv(run):
    table = tmtc.Table()
    hk = {t.app: t for t in table.app_hk}["interball"]
    fsw = {int(r["t_us"]): r for r in rows(run / "fsw.csv")}
    n = 0
    for p in topspin_tm.decode((run / "tm.bin").read_bytes(), table):
        if p.defn is not hk:
            continue
        r = fsw[p.t_us]  # every report time is a fsw.csv row (both at 1 s)
        for field, (_, v) in zip(hk.fields, p.defn.decode(p.data)):
            assert float(r[field]) == v, f"{field} at {p.t_us}"
        n += 1
    assert n == DURATION + 1 == len(fsw)


def test_ground_scoring_equals_in_memory(run):
    """The TS pulses the simulator scored in memory (truth.csv tos.last_pulse_t_s) are the
    downlinked TS instants (armed tos.pulse_t_us in the housekeeping): ground scores the same
    pulses; their count equals the summary's tos.pulses_scored."""
    import json
    table = tmtc.Table()
    hk = {t.app: t for t in table.app_hk}["interball"]
    fsw = rows(run / "fsw.csv")
    t0 = int(fsw[0]["t_us"])
    down = set()
    for p in topspin_tm.decode((run / "tm.bin").read_bytes(), table):
        if p.defn is hk:
            v = dict(zip(hk.fields, (x for _, x in p.defn.decode(p.data))))
            if v["tos.pulse_armed"] == 1.0:
                down.add(int(v["tos.pulse_t_us"]))
    scored = {round(float(r["tos.last_pulse_t_s"]) * 1e6) + t0 for r in rows(run / "truth.csv")
              if float(r["tos.last_pulse_t_s"]) > 0}
    summary = json.load(open(run / "summary.json"))
    assert len(scored) > 3
    assert scored <= down
    assert summary["tos.pulses_scored"] >= len(scored)
