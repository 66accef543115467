"""Orbit propagator (issue 5) against the independent DOP853 reference (tools/orbit_ref.py) and
on the QEMU targets. Bars are the issue's; the reference's own error is checked first."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
import orbit_ref as R  # noqa: E402

FULL = ("twobody", "j2", "sun", "moon")
CLI = str(R.BUILD / "host" / "bin" / "topspin-orbit")


def err_m(x, ref):
    return float(np.linalg.norm(x[:3] - ref[:3]) * 1e3)


def test_constants_are_the_published_ones():
    out = subprocess.run([CLI, "--print-constants"], capture_output=True, text=True, check=True,
                         timeout=10).stdout
    kv = dict(line.split("=") for line in out.split())
    assert float(kv["mu_km3s2"]) == 398600.4418  # EGM96
    assert float(kv["re_km"]) == 6378.137
    # EGM96 normalised C20, C30, C40; Jn = -sqrt(2n + 1) Cn0
    assert float(kv["j2"]) == pytest.approx(-math.sqrt(5) * -4.84165371736e-04, rel=1e-9)
    assert float(kv["j3"]) == pytest.approx(-math.sqrt(7) * 9.57254173792e-07, rel=1e-9)
    assert float(kv["j4"]) == pytest.approx(-3 * 5.39873863789e-07, rel=1e-9)
    assert float(kv["mu_sun_km3s2"]) == R.MU_SUN and float(kv["mu_moon_km3s2"]) == R.MU_MOON


def test_force_model_matches_reference_j2_j3_j4_drag_sun_moon():
    """Every force term at once, with a step small enough that integration error is < 0.1 mm."""
    r, v = R.scd_orbit()
    forces = ("twobody", "j2", "j3", "j4", "sun", "moon", "drag")
    ref = R.reference(r, v, 6000.0, forces)
    x, _ = R.run_cli(r, v, 6000.0, 5.0, "dp54", forces)
    assert err_m(x, ref) < 1e-3
    # and each term matters at this level (the test can fail)
    x2, _ = R.run_cli(r, v, 6000.0, 5.0, "dp54", ("twobody", "j2", "j3", "j4", "sun", "moon"))
    assert err_m(x2, ref) > 0.05  # drag alone: ~0.2 m at 750 km over 6000 s


def test_scd_24h_rk4_10s_within_1m():
    r, v = R.scd_orbit()
    ref = R.reference(r, v, 86400.0, FULL)
    assert err_m(R.reference(r, v, 86400.0, FULL, rtol=1e-12), ref) < 0.01
    x, st = R.run_cli(r, v, 86400.0, 10.0, "rk4", FULL)
    assert "steps=8640" in st
    assert err_m(x, ref) <= 1.0


def test_auroral_rev_within_10m():
    r, v, period = R.interball_orbit(20000.0)
    ref = R.reference(r, v, period, FULL)
    x, st = R.run_cli(r, v, period, period / 1000, "rk4", FULL, regularized=True)
    assert int(st.split("steps=")[1].split()[0]) <= 1000
    assert err_m(x, ref) <= 10.0


def test_tail_rev_2000_regularised_steps_within_100m():
    r, v, period = R.interball_orbit(200000.0)
    ref = R.reference(r, v, period, FULL)
    for method in ("dp54", "rk4"):
        x, st = R.run_cli(r, v, period, period / 1950, method, FULL, regularized=True)
        assert int(st.split("steps=")[1].split()[0]) <= 2000
        assert err_m(x, ref) <= 100.0, method
    # physical time with the same step count is far off: the regularisation is what works
    x, _ = R.run_cli(r, v, period, period / 2000, "dp54", FULL)
    assert err_m(x, ref) > 1000.0


def test_cli_refuses_bad_states_and_options():
    def run(*args):
        return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=10)

    base = ["--duration", "60", "--step", "10", "--method", "rk4"]
    assert run("--r0", "7000", "0", "0", "--v0", "0", "11", "0", *base).returncode == 1
    assert run("--r0", "7000", "0", "0", "--v0", "0", "7.5", "0", "--duration", "60", "--step",
               "10", "--method", "rk5").returncode == 2
    assert run("--r0", "7000", "0", "0", "--v0", "0", "7.5", "0", *base,
               "--force", "j2,mars").returncode == 2
    p = run("--r0", "7000", "0", "0", "--v0", "0", "7.5", "0", *base, "--method", "dp54",
            "--err-limit", "1e-12")
    assert p.returncode == 3 and len(p.stdout.split()) == 6
    # --mu override: a circular orbit with mu = 1 km^3/s^2 closes after 2 pi sqrt(r^3)
    period = 2 * math.pi * math.sqrt(1000.0**3)
    p = run("--r0", "1000", "0", "0", "--v0", "0", repr(math.sqrt(1e-3)), "0", "--mu", "1",
            "--re", "100", "--duration", repr(period), "--step", repr(period / 2000), "--method", "dp54")
    x = [float(t) for t in p.stdout.split()]
    assert abs(x[0] - 1000.0) < 1e-6 and abs(x[1]) < 1e-6


@pytest.mark.parametrize("core", ["cortex-m7", "cortex-m4f"])
def test_target_cost_and_agreement(core):
    kv, pos = R.run_target(core)
    if core == "cortex-m7":
        assert int(kv["rk4_step_instr"]) <= 1500  # issue 5 aim, J2 + Sun + Moon
    assert int(kv["stack_bytes"]) < 4096
    assert R.target_host_diff_m(pos) < 1e-6
