"""Switching sample rate of the SCD2 spin-plane coil (docs/spincoil.md s3): the analysis tool
(which runs the flight switch) against an independent Python model of the sampled electronics
(Table 1 with the 120/60 mG gate, zero-order hold, exact hold-interval integrals) and the ideal
mean torque of Carrara & Guedes eq 12."""
import math
import os
import subprocess
from pathlib import Path

import pytest

BUILD = Path(os.environ.get("TOPSPIN_BUILD", Path(__file__).resolve().parents[2] / "build"))
TOOL = BUILD / "host" / "bin" / "topspin-spincoil-sampling"
BX, BZ, B_ON, B_OFF, MS = 300.0, 200.0, 120.0, 60.0, 4.0  # mG, A m^2


def ideal_tz():
    on, off = math.asin(B_ON / BX), math.asin(B_OFF / BX)
    return MS * BX * 1e-7 * (math.cos(on) + math.cos(off)) / math.pi  # eq 12


def oracle_loss(rpm, rate_hz, lead, phases=8, revs=40):
    """Mean Tz loss of a sampled gate, averaged over the sampling phase."""
    w, dt = rpm * 2 * math.pi / 60.0, 1.0 / rate_hz
    a = w * dt  # spin phase per sample
    # the same sample count as the tool (a whole number of revolutions when the rate divides)
    n = int(math.ceil(revs * 2 * math.pi / (w * dt)))
    settle = int(math.ceil(2.0 * 2 * math.pi / (w * dt)))
    total = 0.0
    for p in range(phases):
        ph = 2 * math.pi * (p + 0.5) / phases * (rpm / 60.0 / rate_hz)
        on, nu, prev, acc = False, 0, None, 0.0
        for k in range(settle + n):
            th = ph + a * k
            b = -BX * math.sin(th)  # control axis z x c of a coil at angle th (paper frame)
            be = b + 0.5 * (b - prev) if (lead and prev is not None) else b
            prev = b
            want = 1 if be >= 0 else -1  # spin up: nu = sign(b)
            if on and (abs(be) < B_OFF or want != nu):
                on, nu = False, 0
            if not on and abs(be) >= B_ON:
                on, nu = True, want
            if k >= settle:  # Tz = -nu m_s Bx sin(th), integrated over the hold interval
                acc += -nu * MS * BX * 1e-7 * (math.cos(th) - math.cos(th + a)) / a
        total += acc / n
    return 1.0 - total / phases / ideal_tz()


def run_tool(*args):
    out = subprocess.run([str(TOOL), "--csv", *args], capture_output=True, text=True, check=True,
                         timeout=60).stdout.strip().splitlines()
    rows = [dict(zip(out[0].split(","), map(float, line.split(",")))) for line in out[1:]]
    return rows


@pytest.mark.parametrize("rpm,rate", [(30, 10), (32, 5), (28, 20), (30, 4)])
def test_tool_matches_independent_model(rpm, rate):
    (row,) = run_tool("--rpm", str(rpm), "--rate-hz", str(rate))
    assert row["loss_nolead"] == pytest.approx(oracle_loss(rpm, rate, False), abs=2e-3)
    assert row["loss_lead"] == pytest.approx(oracle_loss(rpm, rate, True), abs=2e-3)


def test_chosen_rate_10hz_with_lead():
    rows = run_tool("--rpm", "28,30,32", "--rate-hz", "2,10,100")
    by = {(r["rpm"], r["rate_hz"]): r for r in rows}
    for rpm in (28, 30, 32):
        # the 10 Hz minor frame with the half-sample lead (either predictor) loses < 1 % ...
        assert abs(by[(rpm, 10)]["loss_lead"]) < 0.01
        assert abs(by[(rpm, 10)]["loss_rotlead"]) < 0.01
        # ... where the uncompensated 10 Hz switch loses 2.5-4 % and the TMTC rate (2 Hz) > 35 %
        assert 0.02 < by[(rpm, 10)]["loss_nolead"] < 0.045
        assert by[(rpm, 2)]["loss_nolead"] > 0.35
        # and a fast electronics (100 Hz) approaches the continuous one of the paper
        assert abs(by[(rpm, 100)]["loss_nolead"]) < 0.003
