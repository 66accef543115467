"""Fault scenarios (issue 15): every sim/scenarios/faults/*.ini states its expected reaction and
safe envelope in comments and in an [expect] table that this test checks after a run:
    NAME = SOURCE KEY OP VALUE      (OP: == != <= >= < >, "is null", or has / lacks: bits)
SOURCE: summary (summary.json), fsw_end / fsw_max / fsw_min (fsw.csv column, last row or over
the run), truth_end / truth_max / truth_min (truth.csv), truth_sunlit_min / truth_sunlit_max (truth.csv
rows with illumination > 0.5: e.g. the solar-array constraint on sun_aspect_deg), fsw_bits (the
bitwise OR of an integer fsw.csv column over the run, for flag words: "has 16" = bit 4 was set at
some time, "lacks 3" = bits 0 and 1 never were). "xfail = REASON": a known defect,
reported, the expectation is the wanted reaction (strict: passes only while the defect is
there). Values are the issue's bars or physical envelopes, not copied from a run."""
import configparser
import csv
import json
import operator
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
FAULTS = sorted((ROOT / "sim" / "scenarios" / "faults").glob("*.ini"))
OPS = {"==": operator.eq, "!=": operator.ne, "<=": operator.le, ">=": operator.ge,
       "<": operator.lt, ">": operator.gt}


def expectations(path):
    cp = configparser.ConfigParser(inline_comment_prefixes=(";",), strict=False)
    cp.optionxform = str
    cp.read_string(path.read_text())
    return dict(cp["expect"])


def column(path, key):
    with open(path) as f:
        return [float(r[key]) for r in csv.DictReader(f)]


def value(out, source, key):
    if source == "summary":
        return json.loads((out / "summary.json").read_text())[key]
    kind, agg = source.split("_", 1)
    v = column(out / f"{kind}.csv", key)
    if agg.startswith("sunlit_"):
        lit = column(out / f"{kind}.csv", "illumination")
        v, agg = [x for x, f in zip(v, lit) if f > 0.5], agg[len("sunlit_"):]
    if agg == "bits":
        acc = 0
        for x in v:
            acc |= int(x)
        return acc
    return {"end": v[-1], "max": max(v), "min": min(v)}[agg]


def check(out, exp):
    failed = []
    for name, rule in exp.items():
        if name == "xfail":
            continue
        w = rule.split()
        got = value(out, w[0], w[1])
        if w[2:] == ["is", "null"]:
            ok = got is None
        elif w[2] in ("has", "lacks"):
            bits = int(w[3])
            ok = got is not None and (int(got) & bits) == (bits if w[2] == "has" else 0)
        else:
            ok = got is not None and OPS[w[2]](got, float(w[3]))
        if not ok:
            failed.append(f"{name}: {rule} (got {got})")
    return failed


def test_every_mission_in_topspin_sim_has_fault_scenarios():
    missions = {p.name.split("-")[0] for p in FAULTS}
    assert {"interball", "scd", "rosat", "ussp"} <= missions
    for p in FAULTS:
        text = p.read_text()
        assert "; FAULT:" in text and "EXPECTED REACTION" in text and "SAFE ENVELOPE" in text, p
        assert len(expectations(p)) >= 3, p


@pytest.mark.parametrize("path", FAULTS, ids=[p.stem for p in FAULTS])
def test_fault_reaction_and_envelope(path, tmp_path):
    exp = expectations(path)
    p = subprocess.run([str(SIM), str(path), "--out", str(tmp_path), "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    failed = check(tmp_path, exp)
    if "xfail" in exp:
        assert failed, f"{path.name}: the known defect is gone ({exp['xfail']}): drop the xfail"
        pytest.xfail(exp["xfail"] + ": " + "; ".join(failed))
    assert not failed, failed


# No false alarm: the nominal ROSAT run (sim/scenarios/rosat-2gyro.ini, three orbits, the base of
# every rosat-* fault) raises no FDIR flag, refuses no magnetometer sample and excludes no gyro.
ROSAT_NOMINAL_QUIET = {
    "no_flag": "fsw_bits rosat.fdir_flags lacks 127",
    "no_event": "fsw_end rosat.fdir_events == 0",
    "no_refusal": "fsw_end rosat.fdir_mag_refused == 0",
    "no_exclusion": "fsw_max rosat.fdir_gyro_failed == 0",
    "sunlit": "summary rosat.att_err_sun_max_deg <= 2",
    "eclipse_end": "summary rosat.att_err_eclipse_max_deg <= 5",
    "magrate": "summary rosat.magrate_err_rms_dps <= 0.005",
}


def test_rosat_fdir_quiet_on_the_nominal_run(tmp_path):
    scen = ROOT / "sim" / "scenarios" / "rosat-2gyro.ini"
    p = subprocess.run([str(SIM), str(scen), "--out", str(tmp_path), "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    failed = check(tmp_path, ROSAT_NOMINAL_QUIET)
    assert not failed, failed
