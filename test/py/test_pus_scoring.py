"""Issue 16: the simulator scores from the downlink (topspin-sim --score-from downlink).

With --score-from downlink the telemetry fields every model scores from (and fsw.csv) are the
values decoded from the application's ST[03,25] fields report in the downlink (switched to every
frame by an ST[03,31] TC packet at frame 0), not read from the flight software's memory by name.
The scores must equal the in-memory ones exactly (the report carries the f64 values unchanged):
SCD (spin rates, spin-up, torque), ROSAT (attitude error in sunlight and eclipse, magnetometer
rate), INTERBALL (lock, spin rate, angular momentum direction), in process and over the bus."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios"
# run-specific (timing, the downlink's own counters: the 10 Hz report changes tm.bin)
SKIP = ("fsw.", "ground.", "run_time_s", "cpu_time_s", "sim.speed")


def run(out, scen, duration, *extra):
    r = subprocess.run([str(BIN / "topspin-sim"), str(SCEN / scen), "--out", str(out),
                        "--duration", str(duration), "--quiet", *extra],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("scen,duration,prefix,scored", [
    ("scd2-spinup.ini", 3600, "spincoil.", "spincoil.rate_mag_samples"),
    ("rosat-2gyro.ini", 6000, "rosat.", "rosat.eclipses"),  # one orbit: sunlight and eclipse
    ("interball-auroral.ini", 2400, "tos.", "tos.omega_scored"),
])
def test_downlink_scores_equal_memory_scores(tmp_path, scen, duration, prefix, scored):
    mem = run(tmp_path / "memory", scen, duration)
    dl = run(tmp_path / "downlink", scen, duration, "--score-from", "downlink")
    assert dl["ground.score_from"] == "downlink" and "ground.score_from" not in mem
    assert dl["ground.fields_reports"] >= dl["frames"]  # a report every frame, all decoded
    assert dl["ground.tc_packets_completed"] == 1 and dl["ground.tc_packets_refused"] == 0
    keys = [k for k in mem if not k.startswith(SKIP)]
    scores = [k for k in keys if k.startswith(prefix)]
    assert len(scores) >= 8 and mem[scored] and mem[scored] > 0
    assert {k: dl.get(k) for k in keys} == {k: mem[k] for k in keys}
    assert (tmp_path / "downlink" / "fsw.csv").read_bytes() == \
        (tmp_path / "memory" / "fsw.csv").read_bytes()


def test_downlink_scores_over_the_bus(tmp_path):
    """--bus loop: the fields come from the SEG_TM packets, not from SEG_FIELDS."""
    mem = run(tmp_path / "memory", "scd2-spinup.ini", 600, "--bus", "loop")
    dl = run(tmp_path / "downlink", "scd2-spinup.ini", 600, "--bus", "loop",
             "--score-from", "downlink")
    assert dl["ground.fields_reports"] >= dl["frames"]
    keys = [k for k in mem if not k.startswith(SKIP + ("bus.", "can."))]
    assert {k: dl.get(k) for k in keys} == {k: mem[k] for k in keys}
    assert (tmp_path / "downlink" / "fsw.csv").read_bytes() == \
        (tmp_path / "memory" / "fsw.csv").read_bytes()


def pulse_events(path):
    """(t_us, count, locked, extrapolating) of every TS pulse event (ST[05,1] tos_pulse) in a
    downlink: the packets picked by their header (APID, service, event ID), CRC checked and
    decoded with the packet table (tools/tmtc)."""
    import struct  # noqa: PLC0415
    import sys  # noqa: PLC0415
    sys.path.insert(0, str(ROOT / "tools" / "tmtc"))
    import tmtc  # noqa: PLC0415
    import topspin_tm  # noqa: PLC0415
    d = {t.name: t for t in tmtc.Table().tm}["tos_pulse"]
    out = []
    for raw in topspin_tm.split(path.read_bytes()):
        if (struct.unpack_from(">H", raw)[0] & 0x7FF, raw[7], raw[8]) != \
                (d.apid, d.service, d.msg_subtype) or struct.unpack_from(">H", raw, 20)[0] != d.id:
            continue
        assert tmtc.crc16(raw[:-2]) == struct.unpack_from(">H", raw, len(raw) - 2)[0]
        v = dict(d.decode(raw[22:-2]))
        out.append((v["tos_pulse_time"], v["tos_pulse_count"], v["tos_pulse_locked"],
                    v["tos_pulse_extrap"]))
    return out


def fsw_rows(path):
    import csv  # noqa: PLC0415
    with open(path) as f:
        return list(csv.DictReader(f))


PULSE_KEYS = ("tos.phase_err_rms_deg", "tos.phase_err_max_deg", "tos.pulses_scored",
              "tos.pulses_doubled", "tos.shadow_drift_deg", "tos.shadow_scored")


def test_interball_pulses_scored_from_the_downlinked_ts_instants(tmp_path):
    """INTERBALL's TOS phase error from the TS instants ground decodes from the pulse events
    equals the in-memory figure (scored from the pulse command); every event's instant is the
    pulse time the flight commanded in the frame before it fired; the events are numbered 1..N
    as the flight's pulse counter and the locked ones are exactly the pulses scored. And the
    score really follows the downlink: with TM segments lost on the bus (--bus loop,
    --bus-fault on SEG_TM) pulse events are lost (gaps in their numbers) and exactly the locked
    ones that arrived are scored."""
    every = ["--set", "sim.output_interval_s=0.1"]
    mem = run(tmp_path / "memory", "interball-auroral.ini", 3600, *every)
    dl = run(tmp_path / "downlink", "interball-auroral.ini", 3600, *every,
             "--score-from", "downlink")
    assert mem["tos.pulses_scored"] >= 10
    assert {k: dl.get(k) for k in PULSE_KEYS} == {k: mem.get(k) for k in PULSE_KEYS}
    ev = pulse_events(tmp_path / "downlink" / "tm.bin")
    assert ev == pulse_events(tmp_path / "memory" / "tm.bin")  # the events do not need dl mode
    rows = fsw_rows(tmp_path / "memory" / "fsw.csv")
    assert [e[1] for e in ev] == list(range(1, int(float(rows[-1]["tos.pulses"])) + 1))
    by_t = {int(r["t_us"]): r for r in rows}
    frame_us = int(rows[1]["t_us"]) - int(rows[0]["t_us"])
    for t_us, _, locked, _ in ev:
        # fired during the frame after the last one that armed it, at the commanded instant
        fired_in = min(t for t in by_t if t >= t_us)
        armed = by_t[fired_in - frame_us]
        assert armed["tos.pulse_armed"] == "1" and int(float(armed["tos.pulse_t_us"])) == t_us
        assert locked == int(float(armed["tos.locked"]))
    assert sum(e[2] for e in ev) == mem["tos.pulses_scored"]  # no blackout in the first hour
    lossy = run(tmp_path / "lossy", "interball-auroral.ini", 3600, "--score-from", "downlink",
                "--bus", "loop", "--bus-fault", "drop=0.02,dir=fsw,ids=seg,seed=4")
    got = pulse_events(tmp_path / "lossy" / "tm.bin")
    counts = [e[1] for e in got]
    assert counts == sorted(set(counts)) and len(got) < counts[-1]  # gaps: events were lost
    assert lossy["tos.pulses_scored"] == sum(e[2] for e in got)
