#!/usr/bin/env python3
"""Plots of an SCD simulator run, after the figures of Carrara & Guedes: coil polarity history
(Fig. 2), sun aspect angle (Fig. 3), spin rate (Fig. 5), plus the spin-axis angle to the ecliptic
pole. Usage: tools/plot_scd.py RUN_DIR [--out DIR]; reads truth.csv and fsw.csv, writes
scd_polarity.png, scd_sun_aspect.png, scd_spin_rate.png, scd_pole_angle.png."""
import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


def hours(d, t0):
    return (d["t_us"] - t0) / 3.6e9


def figure(out, name, title, ylabel, series, xlabel="time (h)"):
    fig, ax = plt.subplots(figsize=(9, 3.6))
    for x, y, label, style in series:
        ax.plot(x, y, style, label=label, lw=0.8, ms=1.5)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    if len(series) > 1:
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--out")
    a = ap.parse_args()
    run = Path(a.run)
    out = Path(a.out) if a.out else run
    out.mkdir(parents=True, exist_ok=True)
    tr, fw = load(run / "truth.csv"), load(run / "fsw.csv")
    t0 = tr["t_us"][0]
    th, fh = hours(tr, t0), hours(fw, t0)
    figure(out, "scd_polarity.png", "Coil polarity history (cf. Carrara & Guedes Fig. 2)",
           "polarity", [(fh, fw["scd.axial_polarity"], "axial coil u", "-"),
                        (fh, 0.5 * fw["scd.plane_polarity"], "spin-plane coil nu / 2", "-")])
    figure(out, "scd_sun_aspect.png", "Sun aspect angle (cf. Fig. 3)", "deg",
           [(th, tr["sun_aspect_deg"], "truth", "-"),
            (fh, fw["scd.sun_aspect_deg"], "DSS (1 deg code)", ".")])
    ok = fw["scd.rate_dss_valid"] > 0
    okm = fw["scd.rate_mag_valid"] > 0
    figure(out, "scd_spin_rate.png", "Spin rate (cf. Fig. 5)", "rpm",
           [(th, tr["spin_rate_rpm"], "truth", "-"),
            (fh[ok], fw["scd.rate_dss_rpm"][ok], "sun sensor (meridian)", "."),
            (fh[okm], fw["scd.rate_mag_rpm"][okm], "magnetometer gyro", ".")])
    eps = 84381.448 / 3600.0 * math.pi / 180.0
    k = np.array([0.0, -math.sin(eps), math.cos(eps)])
    h = np.stack([tr["h_eci_x_Nms"], tr["h_eci_y_Nms"], tr["h_eci_z_Nms"]], axis=1)
    ang = np.degrees(np.arctan2(np.linalg.norm(np.cross(h, k), axis=1), h @ k))
    figure(out, "scd_pole_angle.png", "Angular momentum to the ecliptic north pole", "deg",
           [(th, ang, "truth", "-")])


if __name__ == "__main__":
    main()
