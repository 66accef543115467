"""Independent high-accuracy reference for the onboard orbit propagator (issue 5).

The same force model as src/orbit/, written again from the equations in docs/orbit.md, not from
the C code: the zonal field is the gradient of the Legendre series (dU/dr and dU/du with the
Legendre recursions, a different route from the C component formulas), the Sun/Moon "mean"
ephemeris is evaluated continuously (the C code interpolates a table), and the integration is
scipy's DOP853 at rtol 1e-13. `run_cli` runs build/host/bin/topspin-orbit for comparison.
"""
import math
import os
import subprocess
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

MU = 398600.4418
RE = 6378.137
J = {2: 1.08262668355e-3, 3: -2.53265648533e-6, 4: -1.61962159137e-6}
MU_SUN = 1.32712440018e11
MU_MOON = 4902.800066
W_EARTH = 7.292115e-5
DRAG = dict(rho0=6.967e-13, h0=500.0, H=63.822, cda=0.01)
AU = 149597870.7
EPS0 = math.radians(23.4392911)

ROOT = Path(__file__).resolve().parent.parent
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))


def tt_seconds_since_j2000(iso_utc):
    """TT seconds since J2000.0 for a UTC ISO-8601 time after 2017 (TAI-UTC = 37 s)."""
    t = datetime.fromisoformat(iso_utc.rstrip("Z")).replace(tzinfo=timezone.utc)
    assert t.year >= 2017, "reference leap-second table starts in 2017"
    j2000_utc = datetime(2000, 1, 1, 11, 58, 55, 816000, tzinfo=timezone.utc)
    return (t - j2000_utc).total_seconds() + (37 - 32)


def sun_moon(t_tt_s):
    """Geocentric Sun and Moon (km, J2000 equatorial) of the docs/orbit.md s2 mean model."""
    d = t_tt_s / 86400.0
    L = math.radians(280.460 + 0.9856474 * d)
    g = math.radians(357.528 + 0.9856003 * d)
    lam = L + math.radians(1.915 * math.sin(g) + 0.020 * math.sin(2 * g))
    R = (1.00014 - 0.01671 * math.cos(g) - 0.00014 * math.cos(2 * g)) * AU
    ecl_to_eq = np.array([[1, 0, 0], [0, math.cos(EPS0), -math.sin(EPS0)],
                          [0, math.sin(EPS0), math.cos(EPS0)]])
    sun = ecl_to_eq @ np.array([R * math.cos(lam), R * math.sin(lam), 0.0])
    Lm = math.radians(218.316 + 13.176396 * d)
    Om = math.radians(125.045 - 0.0529538 * d)
    inc = math.radians(5.145)
    # rotate the in-plane position by the argument of latitude, inclination and node
    F = Lm - Om
    p = np.array([math.cos(F), math.sin(F), 0.0]) * 384400.0
    Rx = np.array([[1, 0, 0], [0, math.cos(inc), -math.sin(inc)], [0, math.sin(inc), math.cos(inc)]])
    Rz = np.array([[math.cos(Om), -math.sin(Om), 0], [math.sin(Om), math.cos(Om), 0], [0, 0, 1]])
    moon = ecl_to_eq @ (Rz @ (Rx @ p))
    return sun, moon


def zonal_accel(r, degrees, mu=MU, re=RE, jn=None):
    """Gradient of U = mu/r (1 - sum Jn (re/r)^n Pn(u)), central term included."""
    jn = J if jn is None else jn
    rn = np.linalg.norm(r)
    u = r[2] / rn
    nmax = max(degrees) if degrees else 1
    P = [1.0, u]
    dP = [0.0, 1.0]
    for n in range(1, nmax):
        P.append(((2 * n + 1) * u * P[n] - n * P[n - 1]) / (n + 1))
        dP.append(dP[n - 1] + (2 * n + 1) * P[n])
    s_r, s_u = 1.0, 0.0  # U = mu/r * S(r, u)
    dU_dr = -mu / rn**2
    for n in degrees:
        q = (re / rn) ** n
        dU_dr += mu / rn**2 * (n + 1) * jn[n] * q * P[n]
        s_u -= jn[n] * q * dP[n]
    dU_du = mu / rn * s_u
    rhat = r / rn
    grad_u = (np.array([0.0, 0.0, 1.0]) - u * rhat) / rn
    return dU_dr * rhat + dU_du * grad_u


def accel(t_tt_s, r, v, forces, consts):
    a = zonal_accel(r, [n for n in (2, 3, 4) if f"j{n}" in forces], consts["mu"], consts["re"],
                    {2: consts["j2"], 3: J[3], 4: J[4]})
    if "sun" in forces or "moon" in forces:
        sun, moon = sun_moon(t_tt_s)
        for name, rb, mub in (("sun", sun, MU_SUN), ("moon", moon, MU_MOON)):
            if name in forces:
                d = rb - r
                a = a + mub * (d / np.linalg.norm(d) ** 3 - rb / np.linalg.norm(rb) ** 3)
    if "drag" in forces:
        vrel = v - np.cross([0.0, 0.0, W_EARTH], r)
        h = np.linalg.norm(r) - consts["re"]
        rho = DRAG["rho0"] * math.exp(-(h - DRAG["h0"]) / DRAG["H"])
        a = a - 0.5e3 * DRAG["cda"] * rho * np.linalg.norm(vrel) * vrel
    return a


def reference(r0, v0, duration_s, forces=("twobody",), epoch="2026-01-01T12:00:00",
              rtol=1e-13, mu=MU, re=RE, j2=J[2]):
    """Final state (6,) by DOP853 with the same force model."""
    t0 = tt_seconds_since_j2000(epoch)
    consts = dict(mu=mu, re=re, j2=j2)

    def f(t, y):
        return np.concatenate([y[3:], accel(t0 + t, y[:3], y[3:], forces, consts)])

    sol = solve_ivp(f, (0.0, duration_s), np.concatenate([r0, v0]), method="DOP853",
                    rtol=rtol, atol=rtol * 1e-3, t_eval=[duration_s])
    assert sol.success, sol.message
    return sol.y[:, -1]


def run_cli(r0, v0, duration_s, step_s, method="rk4", forces=("twobody",), regularized=False,
            epoch="2026-01-01T12:00:00", extra=(), ephem="mean"):
    """Final state (6,) from topspin-orbit, and its stderr (--stats line). ephem="mean" is the
    model re-implemented here; "onboard" is ephem.h (for the target cross-check)."""
    cmd = [str(BUILD / "host" / "bin" / "topspin-orbit"), "--epoch", epoch,
           "--r0", *map(repr, map(float, r0)), "--v0", *map(repr, map(float, v0)),
           "--duration", repr(float(duration_s)), "--step", repr(float(step_s)),
           "--method", method, "--force", ",".join(forces), "--err-limit", "1e9", "--stats",
           "--ephem", ephem,
           *extra]
    if regularized:
        cmd.append("--regularized")
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr}")
    return np.array([float(x) for x in p.stdout.split()]), p.stderr


def elements_to_rv(a, e, i_deg, raan_deg, argp_deg, f_deg, mu=MU):
    i, O, w, f = map(math.radians, (i_deg, raan_deg, argp_deg, f_deg))
    p = a * (1 - e * e)
    rn = p / (1 + e * math.cos(f))
    r_pf = np.array([rn * math.cos(f), rn * math.sin(f), 0.0])
    v_pf = math.sqrt(mu / p) * np.array([-math.sin(f), e + math.cos(f), 0.0])

    def rot(axis, t):
        c, s = math.cos(t), math.sin(t)
        if axis == 3:
            return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])

    Q = rot(3, O) @ rot(1, i) @ rot(3, w)
    return Q @ r_pf, Q @ v_pf


# ---- benchmark orbits ----
def scd_orbit():
    """SCD: 750 km circular, 25 deg (seed002 digest s3)."""
    return elements_to_rv(RE + 750.0, 0.0, 25.0, 30.0, 0.0, 0.0)


def interball_orbit(apogee_alt_km, inc_deg=62.8):
    """INTERBALL probes: perigee 500 km, apogee 20,000 (Auroral) or 200,000 km (Tail); start at
    perigee. Returns r, v, period."""
    rp, ra = RE + 500.0, RE + apogee_alt_km
    a, e = (rp + ra) / 2, (ra - rp) / (ra + rp)
    r, v = elements_to_rv(a, e, inc_deg, 40.0, 290.0, 0.0)
    return r, v, 2 * math.pi * math.sqrt(a**3 / MU)


# ---- target image (test/target/bench_orbit.c) ----
BENCH_EPOCH_UTC = "2026-01-01T11:58:50.816"  # = 2026-01-01T12:00:00 TT, the image's epoch
BENCH_R0 = (7128.137, 0.0, 0.0)
BENCH_V0 = (0.0, 6.777297971613233, 3.160305945761589)


def run_target(core, timeout_s=120):
    """Run build/CORE/bench_orbit.elf; return its key=value dict and the final position (km)."""
    import sys
    import struct
    sys.path.insert(0, str(ROOT / "tools"))
    from qemu import parse_kv, run_image
    rc, out = run_image(core, str(BUILD / core / "bench_orbit.elf"), timeout_s=timeout_s)
    if rc != 0:
        raise RuntimeError(f"bench_orbit on {core}: exit {rc}\n{out}")
    kv = parse_kv(out)
    pos = [struct.unpack(">d", bytes.fromhex(kv[f"{c}_hi"] + kv[f"{c}_lo"]))[0] for c in "xyz"]
    return kv, np.array(pos)


def target_host_diff_m(pos_km):
    """Distance (m) between a target's 1-hour cross-check position and the host CLI's."""
    x, _ = run_cli(BENCH_R0, BENCH_V0, 3600.0, 10.0, "rk4", ("twobody", "j2", "sun", "moon"),
                   epoch=BENCH_EPOCH_UTC, ephem="onboard")
    return float(np.linalg.norm(x[:3] - pos_km) * 1e3)
