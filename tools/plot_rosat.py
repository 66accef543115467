#!/usr/bin/env python3
"""Plots of a ROSAT run (topspin-sim rosat-2gyro.ini output directory: truth.csv rosat.* columns,
fsw.csv rosat.rate_src / rosat.unobservable): attitude and pointing error, the
rate error about the unobserved axis x cross s, the magnetometer-rate error, the selected rate
source, with eclipses shaded. Usage: plot_rosat.py DIR [DIR2] -> DIR/rosat_*.png (DIR2: a second
variant overlaid on the pointing plot)."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {k: [] for k in rows[0]} if rows else {}
    for r in rows:
        for k, v in r.items():
            cols[k].append(float(v) if v not in ("", None) else float("nan"))
    return cols


def shade(ax, d):
    t, sh = d["t_s"], d["in_shadow"]
    start = None
    for ti, s in zip(t, sh):
        if s and start is None:
            start = ti
        if not s and start is not None:
            ax.axvspan(start / 60, ti / 60, color="0.85", lw=0)
            start = None
    if start is not None:
        ax.axvspan(start / 60, t[-1] / 60, color="0.85", lw=0)


def run_cols(path):
    """truth.csv rosat.* columns and the fsw.csv rate source / flag, under the short names."""
    t = load(path / "truth.csv")
    f = load(path / "fsw.csv")
    d = {"t_s": t["t_s"], "in_shadow": t["rosat.in_shadow"], "att_err_deg": t["rosat.att_err_deg"],
         "point_err_deg": t["rosat.point_err_deg"], "w_err_u_dps": t["rosat.w_err_u_dps"],
         "rate_src": f["rosat.rate_src"], "unobservable": f["rosat.unobservable"]}
    seen, m = set(), {"t_s": [], "err_dps": []}
    for ts, e in zip(t["rosat.mag_rate_t_s"], t["rosat.mag_rate_err_dps"]):
        if ts >= 0 and ts not in seen:
            seen.add(ts)
            m["t_s"].append(ts)
            m["err_dps"].append(e)
    return d, m


def main(dirs):
    d0 = Path(dirs[0])
    d, m = run_cols(d0)
    tm = [x / 60 for x in d["t_s"]]
    fig, ax = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
    shade(ax[0], d)
    ax[0].plot(tm, d["att_err_deg"], label="estimate vs truth")
    ax[0].plot(tm, d["point_err_deg"], label="truth vs target (pointing)")
    if len(dirs) > 1:
        d2, _ = run_cols(Path(dirs[1]))
        ax[0].plot([x / 60 for x in d2["t_s"]], d2["point_err_deg"], "r--", lw=0.8,
                   label="pointing, unloading in shadow")
    ax[0].axhline(2, color="g", ls=":", lw=0.8)
    ax[0].axhline(5, color="r", ls=":", lw=0.8)
    ax[0].set_ylabel("deg")
    ax[0].legend(fontsize=8)
    ax[0].set_title("ROSAT 2-gyro: attitude error (grey: eclipse)")
    shade(ax[1], d)
    ax[1].plot(tm, d["w_err_u_dps"])
    ax[1].set_ylabel("rate err about x*s, deg/s")
    shade(ax[2], d)
    ax[2].plot([x / 60 for x in m["t_s"]], m["err_dps"], ".", ms=2)
    ax[2].axhline(0.005, color="r", ls=":", lw=0.8)
    ax[2].set_ylabel("|w_perp err|, deg/s")
    shade(ax[3], d)
    ax[3].plot(tm, d["rate_src"], drawstyle="steps-post", label="rate source")
    ax[3].plot(tm, d["unobservable"], label="unobservable flag")
    ax[3].set_yticks([0, 1, 2, 3, 4], ["gyro/0", "star/1", "sun", "mag", "euler"])
    ax[3].set_xlabel("time, min")
    ax[3].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(d0 / "rosat_errors.png", dpi=90)
    print(f"plot_rosat: wrote {d0 / 'rosat_errors.png'}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(sys.argv[1:])
