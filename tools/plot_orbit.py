#!/usr/bin/env python3
"""Plot orbit error against step count (one panel per orbit, one line per method) from the
table written by tools/bench_orbit.py. Usage: plot_orbit.py orbit_table.json out.png"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {("rk4", False): ("RK4", "C0", "o-"), ("dp54", False): ("DP5(4)", "C1", "s-"),
         ("rk4", True): ("RK4 Sundman", "C2", "o--"), ("dp54", True): ("DP5(4) Sundman", "C3", "s--")}
TITLES = {"scd_24h": "SCD 750 km x 25 deg, 24 h", "auroral_rev": "INTERBALL Auroral, 1 rev",
          "tail_rev": "INTERBALL Tail, 1 rev"}
LIMITS = {"scd_24h": 1.0, "auroral_rev": 10.0, "tail_rev": 100.0}


def main(src, dst):
    table = {k: v for k, v in json.load(open(src)).items() if k in TITLES}
    fig, axes = plt.subplots(1, len(table), figsize=(5 * len(table), 4.2))
    for ax, (name, t) in zip(axes, table.items()):
        for key, (label, color, fmt) in STYLE.items():
            rows = [w for w in t["rows"] if (w["method"], w["regularized"]) == key]
            ax.loglog([w["steps"] for w in rows], [max(w["err_m"], 1e-6) for w in rows], fmt,
                      color=color, label=label)
        ax.axhline(LIMITS[name], color="k", lw=0.8, ls=":", label="issue limit")
        ax.set_title(TITLES.get(name, name))
        ax.set_xlabel("steps taken")
        ax.set_ylabel("position error vs DOP853 (m)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Topspin onboard orbit propagator, J2 + Sun + Moon")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
