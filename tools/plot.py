#!/usr/bin/env python3
"""Standard plots of a topspin-sim run: tools/plot.py DIR [--out PNGDIR]

Draws (PNG, into DIR unless --out): attitude.png (nutation, Sun aspect angle, and the attitude
error of every fsw quaternion field "*.q0..q3" against truth), rates.png (spin rate truth and
every fsw "*rate*rpm" field, body rates), coils.png (coil dipole/polarity history), sun.png
(Sun aspect angle and illumination)."""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        rows = [row for row in r if row]
    if not rows:
        return {}
    data = np.array([[float(x) if x not in ("", "nan") else np.nan for x in row] for row in rows])
    return {h: data[:, i] for i, h in enumerate(head)}


def quat_err_deg(qt, qf):
    d = np.abs(np.sum(qt * qf, axis=1)) / (np.linalg.norm(qt, axis=1) * np.linalg.norm(qf, axis=1))
    return np.degrees(2 * np.arccos(np.clip(d, 0, 1)))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("dir")
    ap.add_argument("--out", default=None)
    a = ap.parse_args(argv)
    out = a.out or a.dir
    os.makedirs(out, exist_ok=True)
    tr = load(os.path.join(a.dir, "truth.csv"))
    fs = load(os.path.join(a.dir, "fsw.csv"))
    if not tr:
        print("plot: no truth rows", file=sys.stderr)
        return 1
    t_h = tr["t_s"] / 3600.0
    qt = np.stack([tr[f"q{i}"] for i in range(4)], axis=1)
    made = []

    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax[0].plot(t_h, tr["nutation_deg"], label="nutation (truth)")
    ax[0].set_ylabel("deg")
    ax[0].legend()
    prefixes = sorted({k[:-3] for k in fs if k.endswith(".q0")})
    for p in prefixes:
        if all(f"{p}.q{i}" in fs for i in range(4)) and len(fs[f"{p}.q0"]) == len(t_h):
            qf = np.stack([fs[f"{p}.q{i}"] for i in range(4)], axis=1)
            ax[1].plot(t_h, quat_err_deg(qt, qf), label=f"{p} attitude error")
    ax[1].set_ylabel("deg")
    ax[1].set_xlabel("time (h)")
    if prefixes:
        ax[1].legend()
    ax[1].set_title("attitude error (fsw quaternion vs truth)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "attitude.png"), dpi=90)
    made.append("attitude.png")

    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax[0].plot(t_h, tr["spin_rate_rpm"], "k", label="truth")
    for k in fs:
        if "rate" in k and k.endswith("rpm") and len(fs[k]) == len(t_h):
            ax[0].plot(t_h, fs[k], ".", ms=2, label=k)
    ax[0].set_ylabel("spin rate (rpm)")
    ax[0].legend(fontsize=7)
    for c in ("w_x_radps", "w_y_radps", "w_z_radps"):
        ax[1].plot(t_h, np.degrees(tr[c]), label=c.replace("_radps", " (deg/s)"))
    ax[1].set_xlabel("time (h)")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rates.png"), dpi=90)
    made.append("rates.png")

    fig, ax = plt.subplots(1, 1, figsize=(9, 3.5))
    tf = (fs["t_us"] - fs["t_us"][0]) / 3.6e9 if fs else []
    for i in range(4):
        k, on = f"act.coil{i}_dipole_Am2", f"act.coil{i}_on"
        if fs and k in fs and np.any(fs[on] != 0):
            ax.step(tf, fs[k] * fs[on], where="post", label=f"coil {i}")
    ax.set_ylabel("dipole x on (A m^2)")
    ax.set_xlabel("time (h)")
    ax.set_title("coil polarity history")
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "coils.png"), dpi=90)
    made.append("coils.png")

    fig, ax = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    ax[0].plot(t_h, tr["sun_aspect_deg"], label="truth")
    for k in fs:
        if "aspect" in k and k.endswith("deg") and len(fs[k]) == len(t_h):
            ax[0].plot(t_h, fs[k], ".", ms=2, label=k)
    ax[0].set_ylabel("Sun aspect angle (deg)")
    ax[0].legend(fontsize=7)
    ax[1].plot(t_h, tr["illumination"])
    ax[1].set_ylabel("illumination")
    ax[1].set_xlabel("time (h)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sun.png"), dpi=90)
    made.append("sun.png")
    print("plot: wrote " + ", ".join(os.path.join(out, m) for m in made))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
