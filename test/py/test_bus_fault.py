"""Bus frame loss, corruption and duplication (issue 15): `topspin-sim --bus loop --bus-fault SPEC`
(sim/bus_fault.cpp, docs/sim.md s5a). What both ends of the link do, judged against the clean
run of the same scenario (the reference is the fault-free loop run, never a stored number):
- the spec is validated (key and allowed range named, exit 1), reproducible from its seed;
- duplicates only (every frame class, both directions): every output byte-identical to the clean
  run (duplicate STEPs refused by the node, duplicate segments and DONEs ignored);
- a lost DONE / TIME / STEP: exit 3 "no DONE for frame K" at that frame (the lockstep protocol has
  no retry: docs/bus.md), bus.csv holds the K frames before;
- TM segments lost or corrupted (flight -> simulator): CRC/segment errors counted, the sequence
  gaps counted by the telemetry sink, every packet that arrives is one of the clean run's (none
  delivered damaged or twice), the physics unchanged (telemetry does not close the loop);
- sensor frames lost: the node counts every one (STEP carries the count), sample invalid not stale;
- PARAMS lost in part or damaged: the node stays idle, exit 3 (found with this layer, fixed);
- scenario telecommands are PUS TC packets in segmented messages (issue 16): every frame of one
  duplicated, it runs once; every frame corrupted, it is refused and nothing of it runs;
- one known limit kept as a strict xfail: the single-frame sensor/lockstep messages carry no
  end-to-end check beyond the CAN CRC."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios" / "scd2-spinup.ini"
OUTPUTS = ("fsw.csv", "truth.csv", "sensors.csv", "bus.csv", "tm.bin")
VOLATILE = ("run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall")


def run(out, *extra, duration=60, scen=SCEN):
    return subprocess.run([str(BIN / "topspin-sim"), str(scen), "--out", str(out), "--duration",
                           str(duration), "--quiet", "--bus", "loop", *extra],
                          capture_output=True, text=True, timeout=120)


def summary(d):
    return json.loads((Path(d) / "summary.json").read_text())


def packets(path):
    """CCSDS space packets back to back (length field = data bytes - 1)."""
    b, out, k = Path(path).read_bytes(), [], 0
    while k + 6 <= len(b):
        n = 7 + (b[k + 4] << 8 | b[k + 5])
        out.append(b[k:k + n])
        k += n
    assert k == len(b)
    return out


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    d = tmp_path_factory.mktemp("clean")
    p = run(d)
    assert p.returncode == 0, p.stderr
    return d


@pytest.mark.parametrize("spec,words", [
    ("drop=2", ["drop", "[0, 1]"]), ("corrupt=-0.1", ["corrupt", "[0, 1]"]),
    ("dup=nan", ["dup", "[0, 1]"]), ("drop=0.1x", ["drop"]), ("seed=-1", ["seed", "4294967295"]),
    ("seed=1.5", ["seed"]), ("dir=up", ["dir", "sim, fsw or both"]), ("ids=foo", ["ids", "hex"]),
    ("from=-3", ["from"]), ("loss=0.1", ["unknown key 'loss'"]), ("drop", ["KEY=VALUE"]),
])
def test_spec_validated(tmp_path, spec, words):
    p = run(tmp_path, "--bus-fault", spec)
    assert p.returncode == 1, (spec, p.returncode, p.stderr)
    assert "--bus-fault" in p.stderr and all(w in p.stderr for w in words), p.stderr


def test_needs_the_loop(tmp_path):
    p = subprocess.run([str(BIN / "topspin-sim"), str(SCEN), "--out", str(tmp_path), "--quiet",
                        "--duration", "1", "--bus-fault", "drop=0.1"], capture_output=True, text=True)
    assert p.returncode == 1 and "needs --bus loop" in p.stderr, p.stderr


def test_reproducible_from_the_seed(tmp_path):
    spec = "drop=0.02,corrupt=0.02,dup=0.05,dir=fsw,ids=seg/act,seed=11"
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    for d, s in ((a, spec), (b, spec), (c, spec.replace("seed=11", "seed=12"))):
        p = run(d, "--bus-fault", s)
        assert p.returncode == 0, p.stderr
    for f in OUTPUTS:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f
    sa, sc = summary(a), summary(c)
    assert sa["bus_fault.fsw_dropped"] > 0 and sa["bus_fault.fsw_corrupted"] > 0
    assert [sa[k] for k in sa if k.startswith("bus_fault.fsw_")] != \
        [sc[k] for k in sc if k.startswith("bus_fault.fsw_")]
    # the three faults draw from their own streams: the drops do not move when corrupt changes
    p = run(c, "--bus-fault", "drop=0.02,dup=0.05,dir=fsw,ids=seg/act,seed=11")
    assert p.returncode == 0 and summary(c)["bus_fault.fsw_dropped"] == sa["bus_fault.fsw_dropped"]


def test_duplicates_change_nothing(clean, tmp_path):
    p = run(tmp_path, "--bus-fault", "dup=0.3,seed=5")
    assert p.returncode == 0, p.stderr
    for f in OUTPUTS:
        assert (tmp_path / f).read_bytes() == (clean / f).read_bytes(), f
    s, c = summary(tmp_path), summary(clean)
    assert s["bus_fault.sim_duplicated"] > 1000 and s["bus_fault.fsw_duplicated"] > 1000
    assert s["bus.node_seq_errors"] > 0  # the duplicated STEPs, refused (the frame ran once)
    for k in c:
        if not k.startswith(("can.", "bus.node_seq_errors") + VOLATILE):
            assert s[k] == c[k], k


@pytest.mark.parametrize("cls", ["done", "time", "step"])
def test_lost_lockstep_frame_stops_the_run(tmp_path, cls):
    p = run(tmp_path, "--bus-fault", f"drop=1,ids={cls},from=37")
    assert p.returncode == 3, p.stderr
    assert "no DONE for frame 37 within" in p.stderr, p.stderr
    lines = (tmp_path / "bus.csv").read_text().splitlines()
    assert len(lines) == 1 + 37 and lines[-1].startswith("36,")


def test_tm_segments_lost_or_corrupted(clean, tmp_path):
    p = run(tmp_path, "--bus-fault", "drop=0.01,corrupt=0.02,dir=fsw,ids=seg,seed=3")
    assert p.returncode == 0, p.stderr
    s, c = summary(tmp_path), summary(clean)
    assert s["bus_fault.fsw_corrupted"] > 0 and s["bus_fault.fsw_dropped"] > 0
    assert s["bus.decode_errors"] > 0  # CRC / malformed segments counted by the simulator end
    assert s["bus.decode_errors"] <= s["bus_fault.fsw_corrupted"]
    lost = c["fsw.tm_packets_drained_by_sim"] - s["fsw.tm_packets_drained_by_sim"]
    assert 0 < lost <= s["bus_fault.fsw_corrupted"] + s["bus_fault.fsw_dropped"]
    assert s["fsw.tm_seq_gaps"] > 0 and s["fsw.tm_bad"] == 0  # no damaged packet got through
    got, ref = packets(tmp_path / "tm.bin"), packets(clean / "tm.bin")
    assert len(got) == s["fsw.tm_packets_drained_by_sim"] and set(got) <= set(ref)
    assert len(set(got)) == len(got)  # none delivered twice
    assert (tmp_path / "truth.csv").read_bytes() == (clean / "truth.csv").read_bytes()


def test_lost_sensor_frames_counted_by_the_node(clean, tmp_path):
    p = run(tmp_path, "--bus-fault", "drop=0.02,dir=sim,ids=sensor,seed=9")
    assert p.returncode == 0, p.stderr
    s = summary(tmp_path)
    assert s["bus_fault.sim_dropped"] > 0
    assert s["bus.node_missing_sensor_frames"] == s["bus_fault.sim_dropped"]
    assert summary(clean)["bus.node_missing_sensor_frames"] == 0


@pytest.mark.parametrize("spec,status", [("drop=0.5,ids=params,seed=1", "ERR_CRC"),
                                         ("corrupt=1,ids=params", "ERR_")])
def test_damaged_params_refuse_the_run(tmp_path, spec, status):
    p = run(tmp_path, "--bus-fault", spec)
    assert p.returncode == 3, p.stderr
    assert "not running the application (" + status in p.stderr, p.stderr


def tm_reports(path, service, subtype):
    """(source data) of every TM packet [service, subtype] in a tm.bin (header layout written out
    from CCSDS 133.0-B-2 / ECSS-E-ST-70-41C: service, subtype at bytes 7, 8; data after 20)."""
    return [p[20:-2] for p in packets(path) if (p[7], p[8]) == (service, subtype)]


def seg_frames(n):
    """CAN frames of an n-byte segmented message (docs/bus.md: 2 payload bytes in the first
    segment, 6 in each later one)."""
    return 1 + -(-(n - 2) // 6)


# A scenario telecommand is a PUS TC packet on the bus (SEG_TC_PKT, docs/ground.md): exec_noop
# on APID 0x010, source ID 1, the scenario uplink's first sequence count (0): request ID
# 0x1810 / 0xC000, 6 + 5 + 0 + 2 = 13 bytes.
NOOP = ["--set", "uplink.noop=10 0x0001 -"]
NOOP_REQ = bytes([0x18, 0x10, 0xC0, 0x00])


def test_duplicated_tc_runs_once(tmp_path):
    """Every frame of the TC duplicated: the node runs it once (the segment layer drops the
    copies; a whole packet repeated with its request ID is refused by the packet layer, test_pus
    "duplicate TC packet refused"); the downlink is byte-identical to the clean run's."""
    a, b = tmp_path / "a", tmp_path / "b"
    assert run(a, *NOOP, duration=30).returncode == 0
    p = run(b, *NOOP, "--bus-fault", "dup=1,ids=tc", duration=30)
    assert p.returncode == 0, p.stderr
    s = summary(b)
    assert s["bus_fault.sim_duplicated"] == seg_frames(13)
    assert (a / "tm.bin").read_bytes() == (b / "tm.bin").read_bytes()
    done = [d for d in tm_reports(b / "tm.bin", 1, 7) if d[:4] == NOOP_REQ]
    assert len(done) == 1 and s["bus.node_tc_accepted"] == 1
    assert not tm_reports(b / "tm.bin", 1, 2)  # and no refusal either: the copies are gone


def test_corrupted_tc_refused(tmp_path):
    """Every frame of a TC corrupted past the CAN CRC (one bit flipped): the segment CRC-16 (and
    behind it the packet's own CRC-16) refuses it, nothing of it runs: the run equals one
    without the TC, and the node counted the damaged message."""
    off = ["--set", "uplink.off=5 0x0401 00"]  # scd_set_mode 0: the coils stay off
    clean, none, bad = tmp_path / "clean", tmp_path / "none", tmp_path / "bad"
    for d, extra in ((clean, off), (none, []), (bad, off + ["--bus-fault", "corrupt=1,ids=tc"])):
        p = run(d, *extra, duration=60)
        assert p.returncode == 0, p.stderr
    # the TC matters (the clean run differs from the run without it), the damaged one does not
    assert (clean / "truth.csv").read_bytes() != (none / "truth.csv").read_bytes()
    assert (bad / "truth.csv").read_bytes() == (none / "truth.csv").read_bytes()
    s = summary(bad)
    assert s["bus_fault.sim_corrupted"] == seg_frames(13 + 1)
    assert s["bus.node_tc_accepted"] == 0
    assert s["bus.node_uplink_damaged"] >= 1
    assert not tm_reports(bad / "tm.bin", 1, 1)  # never accepted
    assert tm_reports(clean / "tm.bin", 1, 1)


@pytest.mark.xfail(strict=True, reason="single-frame messages (TIME, sensors, STEP, actuators) "
                   "carry no end-to-end check beyond the CAN CRC: a corruption the CAN CRC missed "
                   "is used as data (docs/sim.md s5a). Telecommands no longer are single frames "
                   "(test_corrupted_tc_refused); these need a check in the CAN frame table")
def test_corrupted_sensor_frame_detected(tmp_path):
    p = run(tmp_path, "--bus-fault", "corrupt=0.01,dir=sim,ids=sensor,seed=3")
    assert p.returncode == 0, p.stderr
    s = summary(tmp_path)
    assert s["bus_fault.sim_corrupted"] > 0
    assert s["bus.node_decode_errors"] >= s["bus_fault.sim_corrupted"]
