#!/usr/bin/env python3
"""Convert a sensor stream from another simulator into a topspin-replay sensors.csv
(docs/replay.md). Conventions are explicit options, never guessed:

  time        --time COL seconds after --epoch ISO8601, in --time-scale utc|tt (or tai);
              written as t_us = TT microseconds since J2000.0 (2000-01-01T12:00:00 TT), the
              flight's onboard time. UTC -> TAI -> TT with ERFA (leap seconds included).
  quaternion  --quat C1,C2,C3,C4 in --quat-order scalar-first|scalar-last, --quat-sense
              passive|active, --quat-direction eci-to-body|body-to-eci. The flight convention is
              scalar-first, passive, eci-to-body: v_body = A(q) v_eci (the same numbers as an
              active body-to-eci rotation). Needed to compute body vectors from inertial ones
              (--sun-body/--mag-body absent) and for star.q*.
  frames      --frame j2000|mean-of-date|true-of-date for the inertial vectors (--sun-ref,
              --field-ref, --pos): of-date vectors are rotated to J2000 (GCRS) with the IAU 2006
              bias-precession (mean) or bias-precession-nutation (true) matrix of the row's date.
  units       --field-scale (to nT, e.g. 1e9 for tesla), --pos-scale (to km, 1e-3 for metres).

Columns: --sun-body, --mag-body, --sun-ref, --field-ref, --pos, --quat are comma-separated column
names (3 or 4); an empty cell in a group makes that group invalid for the row (never a valid
measurement). --sun-valid/--mag-valid COL optional 0/1 columns. The sun sensor is the two-axis
INTERBALL one: its body vector is written as sun2.s_body_* (no K1/K2 codes), so topspin-replay
selects tos.use_codes = 0 by itself."""
import argparse
import csv
import math
import sys

import erfa
import numpy as np

J2000_JD = 2451545.0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--time", required=True, help="column: seconds after --epoch")
    p.add_argument("--epoch", required=True, help="ISO 8601 epoch, e.g. 2026-03-20T12:00:00")
    p.add_argument("--time-scale", choices=["utc", "tai", "tt"], default="utc")
    p.add_argument("--quat", help="4 columns, in file order")
    p.add_argument("--quat-order", choices=["scalar-first", "scalar-last"], default="scalar-first")
    p.add_argument("--quat-sense", choices=["passive", "active"], default="passive")
    p.add_argument("--quat-direction", choices=["eci-to-body", "body-to-eci"], default="eci-to-body")
    p.add_argument("--frame", choices=["j2000", "mean-of-date", "true-of-date"], default="j2000")
    for g in ["sun-body", "mag-body", "sun-ref", "field-ref", "pos"]:
        p.add_argument("--" + g, help="3 columns x,y,z")
    p.add_argument("--sun-valid")
    p.add_argument("--mag-valid")
    p.add_argument("--field-scale", type=float, default=1.0, help="factor to nT")
    p.add_argument("--pos-scale", type=float, default=1.0, help="factor to km")
    p.add_argument("--star", action="store_true", help="also write star.q* (flight convention)")
    a = p.parse_args(argv)
    if a.sun_body is None and not (a.quat and a.sun_ref):
        p.error("--sun-body, or --quat with --sun-ref, is needed")
    if a.mag_body is None and not (a.quat and a.field_ref):
        p.error("--mag-body, or --quat with --field-ref, is needed")
    return a


def epoch_tt_jd(iso, scale):
    """(jd1, jd2) TT of an ISO 8601 epoch given in scale utc/tai/tt (ERFA)."""
    d, t = iso.rstrip("Z").split("T")
    y, mo, da = (int(x) for x in d.split("-"))
    hh, mm, ss = t.split(":")
    key = "UTC" if scale == "utc" else "TAI"  # dtf2d handles leap-second days for UTC
    j1, j2 = erfa.dtf2d(key, y, mo, da, int(hh), int(mm), float(ss))
    if scale == "utc":
        j1, j2 = erfa.utctai(j1, j2)
        return erfa.taitt(j1, j2)
    if scale == "tai":
        return erfa.taitt(j1, j2)
    return j1, j2  # tt: the calendar date is already TT


def t_us_of(jd_tt, seconds):
    """TT microseconds since J2000 of epoch (jd1, jd2) + seconds (elapsed SI seconds)."""
    days = (jd_tt[0] - J2000_JD) + jd_tt[1]
    return int(round(days * 86400e6 + seconds * 1e6))


def quat_to_flight(q, order, sense, direction):
    """Input quaternion -> flight q_body_eci (scalar first, passive, eci-to-body)."""
    q = np.asarray(q, float)
    if order == "scalar-last":
        q = np.array([q[3], q[0], q[1], q[2]])
    if (sense == "active") == (direction == "eci-to-body"):
        q = np.array([q[0], -q[1], -q[2], -q[3]])  # conjugate
    n = np.linalg.norm(q)
    if not (n > 0.5 and abs(n - 1.0) < 1e-3):
        raise ValueError(f"quaternion norm {n} is not 1")
    return q / n


def dcm(q):
    """Passive DCM A(q) of a scalar-first quaternion: v_b = A v_a (same as sim/core.cpp)."""
    w, x, y, z = q
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y + w * z), 2 * (x * z - w * y)],
        [2 * (x * y - w * z), w * w - x * x + y * y - z * z, 2 * (y * z + w * x)],
        [2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z]])


def to_j2000(frame, jd_tt, v):
    if frame == "j2000":
        return v
    m = erfa.pmat06(*jd_tt) if frame == "mean-of-date" else erfa.pnm06a(*jd_tt)
    return m.T @ v  # m: GCRS -> of date


def cells(row, cols, idx):
    if cols is None:
        return None
    names = cols.split(",")
    vals = [row[idx[c]].strip() for c in names]
    if any(v == "" for v in vals):
        return None
    return np.array([float(v) for v in vals])


def convert(a):
    jd0 = epoch_tt_jd(a.epoch, a.time_scale)
    out_cols = ["t_us", "sun2.valid", "sun2.t_us", "sun2.s_body_x", "sun2.s_body_y", "sun2.s_body_z",
                "mag.valid", "mag.t_us", "mag.b_body_x_nT", "mag.b_body_y_nT", "mag.b_body_z_nT"]
    if a.sun_ref:
        out_cols += ["ref.sun_valid", "ref.sun_eci_x", "ref.sun_eci_y", "ref.sun_eci_z"]
    if a.field_ref:
        out_cols += ["ref.field_valid", "ref.b_eci_x_nT", "ref.b_eci_y_nT", "ref.b_eci_z_nT"]
    if a.pos:
        out_cols += ["ref.pos_valid", "ref.r_eci_x_km", "ref.r_eci_y_km", "ref.r_eci_z_km"]
    if a.star:
        out_cols += ["star.valid", "star.t_us", "star.q0", "star.q1", "star.q2", "star.q3"]
    n = 0
    with open(a.input, newline="") as fi, open(a.output, "w", newline="") as fo:
        rd = csv.reader(fi)
        header = next(rd)
        idx = {h.strip(): i for i, h in enumerate(header)}
        for g in [a.time, a.sun_valid, a.mag_valid] + [c for x in [a.quat, a.sun_body, a.mag_body,
                                                              a.sun_ref, a.field_ref, a.pos] if x
                                                       for c in x.split(",")]:
            if g and g not in idx:
                sys.exit(f"stream_to_replay: column '{g}' not in {a.input}")
        fo.write(",".join(out_cols) + "\n")
        for lineno, row in enumerate(rd, start=2):
            if not row:
                continue
            sec = float(row[idx[a.time]])
            t = t_us_of(jd0, sec)
            jd = (jd0[0], jd0[1] + sec / 86400.0)
            q = cells(row, a.quat, idx)
            if q is not None:
                q = quat_to_flight(q, a.quat_order, a.quat_sense, a.quat_direction)
            ref = {}
            for name, cols, scale in [("sun", a.sun_ref, 1.0), ("field", a.field_ref, a.field_scale),
                                      ("pos", a.pos, a.pos_scale)]:
                v = cells(row, cols, idx)
                ref[name] = None if v is None else to_j2000(a.frame, jd, v * scale)
            sun = cells(row, a.sun_body, idx)
            if sun is None and a.sun_body is None and q is not None and ref["sun"] is not None:
                sun = dcm(q) @ ref["sun"]
            if sun is not None:
                sun = sun / np.linalg.norm(sun)
            mag = cells(row, a.mag_body, idx)
            if mag is not None:
                mag = mag * a.field_scale
            elif a.mag_body is None and q is not None and ref["field"] is not None:
                mag = dcm(q) @ ref["field"]
            sv = sun is not None and (a.sun_valid is None or row[idx[a.sun_valid]].strip() == "1")
            mv = mag is not None and (a.mag_valid is None or row[idx[a.mag_valid]].strip() == "1")
            f = lambda v: "%.17g" % v
            o = [str(t), "1" if sv else "0", str(t) if sv else ""]
            o += [f(x) for x in sun] if sv else ["", "", ""]
            o += ["1" if mv else "0", str(t) if mv else ""]
            o += [f(x) for x in mag] if mv else ["", "", ""]
            for name, cols in [("sun", a.sun_ref), ("field", a.field_ref), ("pos", a.pos)]:
                if cols:
                    v = ref[name]
                    if name == "sun" and v is not None:
                        v = v / np.linalg.norm(v)
                    o += ["1"] + [f(x) for x in v] if v is not None else ["0", "", "", ""]
            if a.star:
                o += ["1", str(t)] + [f(x) for x in q] if q is not None else ["0", "", "", "", "", ""]
            fo.write(",".join(o) + "\n")
            n += 1
    return n


def main(argv=None):
    a = parse_args(argv)
    n = convert(a)
    print(f"stream_to_replay: {n} rows -> {a.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
