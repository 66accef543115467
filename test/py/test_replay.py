"""topspin-replay (issues 15 and 21): strict times, bounded gaps, row hold, the lock report,
the sun input chosen from the columns present, [uplink] telecommands. The stream comes from a
short topspin-sim run of the Auroral scenario with the reference block in the stream
(tos.ref_position = tos.ref_models = 1) sampled at 2 Hz, slower than the 10 Hz frames."""
import json
import os
import struct
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
REPLAY = BUILD / "host" / "bin" / "topspin-replay"
# the stream's reference block carries the truth field: no onboard field-model error in the gate
# (tos.field_err_deg, issue 21; docs/replay.md)
FSW = ("[fsw]\napp = interball\ntos.c_ratio = 0.327327\ntos.sample_step_s = 1\ntos.window_s = 600\n"
       "tos.field_err_deg = 0\n")


@pytest.fixture(scope="module")
def stream(tmp_path_factory):
    d = tmp_path_factory.mktemp("stream")
    subprocess.run([str(SIM), str(ROOT / "sim" / "scenarios" / "interball-auroral.ini"), "--out",
                    str(d), "--quiet", "--duration", "1500", "--set", "sim.output_interval_s=0.5",
                    "--set", "tos.ref_position=1", "--set", "tos.ref_models=1"],
                   check=True, timeout=120, capture_output=True)
    return d / "sensors.csv"


def replay(tmp_path, csv, cfg="", name="r"):
    c = tmp_path / f"{name}.ini"
    c.write_text(cfg)
    p = subprocess.run([str(REPLAY), "--in", str(csv), "--out", str(tmp_path / name), "--config",
                        str(c)], capture_output=True, text=True, timeout=120)
    s = None
    if p.returncode == 0:
        s = json.loads((tmp_path / name / "summary.json").read_text(),
                       parse_constant=lambda x: pytest.fail("NaN in summary.json"))
    return p, s


def rows(csv, n=None):
    lines = Path(csv).read_text().splitlines()
    return lines[0], lines[1:] if n is None else lines[1:n + 1]


def write(path, header, body):
    Path(path).write_text(header + "\n" + "\n".join(body) + "\n")
    return path


def test_slow_stream_locks_with_the_row_hold(tmp_path, stream):
    # before: frames without a row got an empty pool (reference included) -> never locked, silently
    p, s = replay(tmp_path, stream, FSW)
    assert p.returncode == 0, p.stderr
    assert s["replay.locked"] is True and s["replay.lock_time_s"] == pytest.approx(600, abs=1)
    assert s["replay.frames_held"] > 0 and s["replay.frames_empty"] == 0


def test_never_locked_is_said_on_stderr_and_in_summary(tmp_path, stream):
    p, s = replay(tmp_path, stream, "[replay]\nhold_max_s = 0\n" + FSW)
    assert p.returncode == 0
    assert s["replay.locked"] is False and s["replay.lock_time_s"] is None
    assert "never locked" in p.stderr and "replay.hold_max_s" in s["replay.not_locked_reasons"]


def test_ambiguous_period_prior_said_in_words(tmp_path, stream):
    cfg = FSW.replace("tos.sample_step_s = 1", "tos.sample_step_s = 30")
    p, s = replay(tmp_path, stream, cfg)
    assert s["replay.locked"] is False
    assert "AMBIGUOUS" in s["replay.not_locked_reasons"] and "tos.period_min_s" in p.stderr
    # the documented fix: a prior around the known 120 s period
    p, s = replay(tmp_path, stream, cfg + "tos.period_min_s = 100\ntos.period_max_s = 140\n", "r2")
    assert s["replay.flags_seen"] & 8 == 0


def test_empty_code_cells_are_not_a_valid_sun(tmp_path, stream):
    # s_body filled, K1/K2 cells emptied: before, use_codes = 1 decoded the empty codes as a Sun
    h, body = rows(stream)
    cols = h.split(",")
    k1, k2 = cols.index("sun2.k1"), cols.index("sun2.k2")
    out = []
    for r in body:
        c = r.split(",")
        c[k1] = c[k2] = ""
        out.append(",".join(c))
    p, s = replay(tmp_path, write(tmp_path / "nocodes.csv", h, out), FSW)
    assert p.returncode == 0, p.stderr
    assert s["replay.tos_use_codes"] == 0 and s["replay.locked"] is True
    # codes forced on although the cells are empty: every sun row is refused as a measurement
    p, s = replay(tmp_path, tmp_path / "nocodes.csv", FSW + "tos.use_codes = 1\n", "r2")
    assert s["replay.rows_sun_valid"] == 0 and s["replay.cells_empty_invalidated"] > 1000


@pytest.mark.parametrize("t", ["1000,999", "1000,1000"])
def test_times_must_increase_strictly(tmp_path, t):
    a, b = t.split(",")
    p, _ = replay(tmp_path, write(tmp_path / "t.csv", "t_us,mag.valid", [f"0,0", f"{a},0", f"{b},0"]))
    assert p.returncode == 1 and "t.csv:4:" in p.stderr and "row 3" in p.stderr, p.stderr


def test_long_gap_refused_fast_and_configurable(tmp_path):
    two_days = 2 * 86400 * 10**6
    f = write(tmp_path / "g.csv", "t_us,mag.valid", ["0,0", "100000,0", f"{two_days},0"])
    p, _ = replay(tmp_path, f)  # before: 1.7 M empty frames, 152 MB of fsw.csv
    assert p.returncode == 1 and "g.csv:4: gap of 172799.9 s after row 3" in p.stderr and "replay.max_gap_s" in p.stderr
    one_h = 3600 * 10**6
    f = write(tmp_path / "h.csv", "t_us,mag.valid", ["0,0", f"{one_h},0"])
    p, s = replay(tmp_path, f, "[replay]\nmax_gap_s = 3600\ngap_output_s = 60\n")
    assert p.returncode == 0, p.stderr
    n = len((tmp_path / "r" / "fsw.csv").read_text().splitlines())
    assert n < 100  # header + the rows + one per minute over the gap (before: 36001)


@pytest.mark.parametrize("t", [str(2**63 - 1), str(-2**63)])
def test_extreme_times_refused(tmp_path, t):
    p, _ = replay(tmp_path, write(tmp_path / "x.csv", "t_us,mag.valid", [f"{t},0"]))
    assert p.returncode == 1 and "outside [-4e17, 4e17]" in p.stderr, p.stderr


def test_uplink_section_sends_telecommands(tmp_path, stream):
    # TC 0x0302 L0 = +z at 100 s (3 x f64 big-endian), as topspin-sim's [uplink]
    data = struct.pack(">3d", 0.0, 0.0, 1.0).hex()
    p, s = replay(tmp_path, stream, FSW + f"[uplink]\nl0 = 100 0x0302 {data}\n")
    assert p.returncode == 0, p.stderr
    assert s["uplink.sent"] == 1
    h, *body = (tmp_path / "r" / "fsw.csv").read_text().splitlines()
    cols = h.split(",")
    known, z = cols.index("tos.l_known"), cols.index("tos.l0_z")
    t0 = int(body[0].split(",")[0])
    before = [r.split(",") for r in body if int(r.split(",")[0]) - t0 < 100e6]
    after = [r.split(",") for r in body if int(r.split(",")[0]) - t0 > 101e6]
    assert all(float(r[known]) == 0 for r in before)
    assert float(after[0][known]) == 1 and float(after[0][z]) == 1.0


def test_retired_gyro_axis_columns_are_ignored(tmp_path):
    # issue 20: the gyro mounting axes left the sample (they are application parameters); a
    # sensors.csv written before still replays, to the same fsw.csv as without those columns
    body = [f"{k * 100000},0,{k * 1e-3}" for k in range(20)]
    plain = write(tmp_path / "plain.csv", "t_us,mag.valid,gyro0.rate_radps", body)
    old_cols = ",".join(f"gyro{i}.axis_{a}" for i in range(4) for a in "xyz")
    old = write(tmp_path / "old.csv", "t_us,mag.valid,gyro0.rate_radps," + old_cols,
                [r + ",1,0,0" + ",0.5" * 9 for r in body])
    p1, _ = replay(tmp_path, plain, name="p")
    p2, _ = replay(tmp_path, old, name="o")
    assert p1.returncode == 0 and p2.returncode == 0, p2.stderr
    assert (tmp_path / "p" / "fsw.csv").read_bytes() == (tmp_path / "o" / "fsw.csv").read_bytes()
    # only those twelve names: a fifth gyro's axis or another component is still an unknown column
    for bad in ("gyro4.axis_x", "gyro0.axis_w"):
        f = write(tmp_path / "b.csv", "t_us,mag.valid," + bad, ["0,0,1"])
        p, _ = replay(tmp_path, f, name="b")
        assert p.returncode == 1 and f"unknown column '{bad}'" in p.stderr, p.stderr
