#!/usr/bin/env python3
"""Magnetometer-gyro sweep (issue 19): topspin-sim runs of the SCD2 spin-up scenario (10 Hz
magnetometer, spin 20/30/40 rpm) and of the SCD1 decay scenario (119.2 rpm at 2 Hz, inside the
aliasing band), magnetometer noise 20-200 nT, orbit inclinations 25/60/98 deg (the spin axis on
the ecliptic pole meets long stretches of spin-plane field below the 80 mG gate), one seed per
run and at least 20 runs (seeds) per scenario. Two processes at most.

Keys (BUILD/bench/parts/spincoil_sweep.json):
  spincoil.sweep.rate_mag_err_max_rpm       worst |error| of a valid magnetometer rate over all
                                            runs (after the scenario's settling time); absent
                                            when no run had a valid rate (count beside)
  spincoil.sweep.rate_mag_false_valid_frames valid frames further than scd.false_valid_rpm
                                            (0.5 rpm) from the truth, every frame counted
  spincoil.sweep.rate_mag_samples / .frames / .runs, per-scenario keys, per-field-bin maxima.
Plot: BUILD/bench/spincoil_sweep/err_vs_noise_field.png.

Usage: tools/spincoil_sweep.py BUILD [--sim PATH] [--duration S] [--jobs N] [--out-json F]
(--sim another binary, e.g. an older build for a before/after comparison: keys that binary does
not write are reported absent.)"""
import argparse
import itertools
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOISE_NT = (20, 50, 100, 200)
INC_DEG = (25, 60, 98)
SCD2_RPM = (20, 30, 40)
BINS = ("0_70", "70_90", "90_120", "120_200", "200_inf")


def runs():
    """(scenario, label, --set list) of every run; seeds numbered per scenario."""
    out = []
    seed = 0
    for noise, rpm, inc in itertools.product(NOISE_NT, SCD2_RPM, INC_DEG):
        for _ in range(2 if noise in (100, 200) else 1):
            seed += 1
            out.append(("scd2-spinup.ini", dict(noise=noise, rpm=rpm, inc=inc, seed=seed),
                        [f"mag.noise_nT={noise}", f"spacecraft.spin_rate_rpm={rpm}",
                         f"orbit.inc_deg={inc}", f"sim.seed={seed}"]))
    seed = 0
    for noise, inc in itertools.product(NOISE_NT, INC_DEG):
        for _ in range(2):
            seed += 1
            out.append(("scd1-decay.ini", dict(noise=noise, rpm=119.18, inc=inc, seed=seed),
                        [f"mag.noise_nT={noise}", f"orbit.inc_deg={inc}", f"sim.seed={seed}"]))
    return out


def run_one(sim, work, duration, item):
    scen, p, sets = item
    out = work / f"{scen.replace('.ini', '')}_n{p['noise']}_r{p['rpm']:g}_i{p['inc']}_s{p['seed']}"
    cmd = [str(sim), str(ROOT / "sim" / "scenarios" / scen), "--out", str(out), "--duration",
           str(duration), "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, capture_output=True, timeout=1800)
    s = json.loads((out / "summary.json").read_text())
    return scen, p, s


def aggregate(results):
    res = {"spincoil.sweep.runs": len(results)}
    worst, fv, n_valid, n_frames, samples, have_fv = None, 0, 0, 0, 0, True
    per = {}
    for scen, p, s in results:
        tag = scen.replace(".ini", "").replace("-", "_")
        d = per.setdefault(tag, {"runs": 0, "err": None, "fv": 0, "samples": 0, "frames": 0})
        d["runs"] += 1
        e = s.get("spincoil.rate_mag_err_max_rpm")
        n = s.get("spincoil.rate_mag_samples", 0)
        if n and e is not None:
            worst = e if worst is None else max(worst, e)
            d["err"] = e if d["err"] is None else max(d["err"], e)
        samples += n
        d["samples"] += n
        if "spincoil.rate_mag_false_valid_frames" in s:
            fv += s["spincoil.rate_mag_false_valid_frames"]
            d["fv"] += s["spincoil.rate_mag_false_valid_frames"]
            n_valid += s["spincoil.rate_mag_valid_frames"]
        else:
            have_fv = False
        n_frames += s.get("spincoil.frames", s.get("frames", 0))
        d["frames"] += s.get("spincoil.frames", s.get("frames", 0))
    if worst is not None:
        res["spincoil.sweep.rate_mag_err_max_rpm"] = worst
    res["spincoil.sweep.rate_mag_samples"] = samples
    if have_fv:
        res["spincoil.sweep.rate_mag_false_valid_frames"] = fv
        res["spincoil.sweep.rate_mag_valid_frames"] = n_valid
    res["spincoil.sweep.frames"] = n_frames
    for tag, d in per.items():
        res[f"spincoil.sweep.{tag}.runs"] = d["runs"]
        if d["err"] is not None:
            res[f"spincoil.sweep.{tag}.rate_mag_err_max_rpm"] = d["err"]
        res[f"spincoil.sweep.{tag}.rate_mag_samples"] = d["samples"]
        if have_fv:
            res[f"spincoil.sweep.{tag}.rate_mag_false_valid_frames"] = d["fv"]
    for b in BINS:
        k = f"spincoil.rate_mag_bperp_{b}mG"
        errs = [s[k + ".err_max_rpm"] for _, _, s in results if k + ".err_max_rpm" in s]
        if any(k + ".samples" in s for _, _, s in results):
            res[f"spincoil.sweep.bperp_{b}mG.samples"] = sum(s.get(k + ".samples", 0)
                                                            for _, _, s in results)
            res[f"spincoil.sweep.bperp_{b}mG.frames"] = sum(s.get(k + ".frames", 0)
                                                           for _, _, s in results)
            if errs:
                res[f"spincoil.sweep.bperp_{b}mG.err_max_rpm"] = max(errs)
    return res


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for rpm, mk in ((20, "o"), (30, "s"), (40, "^")):
        pts = [(p["noise"] * (1 + 0.03 * (p["inc"] - 60) / 38), s["spincoil.rate_mag_err_max_rpm"])
               for scen, p, s in results if scen.startswith("scd2") and p["rpm"] == rpm
               and "spincoil.rate_mag_err_max_rpm" in s]
        if pts:
            a1.plot(*zip(*pts), mk, label=f"SCD2 {rpm} rpm", alpha=0.7)
    a1.axhline(0.1, color="r", ls="--", lw=1, label="target 0.1 rpm")
    a1.set_xscale("log")
    a1.set_xlabel("magnetometer noise [nT] (points spread by inclination)")
    a1.set_ylabel("max |rate error| of valid frames [rpm]")
    a1.set_title("worst error per run")
    a1.legend(fontsize=8)
    centres = [35, 80, 105, 160, 250]
    for noise in NOISE_NT:
        xs, ys = [], []
        for c, b in zip(centres, BINS):
            k = f"spincoil.rate_mag_bperp_{b}mG.err_max_rpm"
            e = [s[k] for _, p, s in results if p["noise"] == noise and k in s]
            if e:
                xs.append(c)
                ys.append(max(e))
        a2.plot(xs, ys, "o-", label=f"{noise} nT")
    a2.axvline(80, color="gray", ls=":", lw=1, label="80 mG gate")
    a2.axhline(0.1, color="r", ls="--", lw=1)
    a2.set_xlabel("truth spin-plane field [mG] (bins 0-70, 70-90, 90-120, 120-200, >200)")
    a2.set_ylabel("max |rate error| [rpm]")
    a2.set_title("worst error by spin-plane field (all runs)")
    a2.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("--sim", help="topspin-sim binary (default BUILD/host/bin/topspin-sim)")
    ap.add_argument("--duration", type=float, default=21600.0, help="s per run (default 6 h)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel runs, 1..2")
    ap.add_argument("--out-json", help="default BUILD/bench/parts/spincoil_sweep.json")
    a = ap.parse_args()
    if not 1 <= a.jobs <= 2:
        sys.exit("spincoil_sweep: --jobs must be 1 or 2 (the machine is shared)")
    if not a.duration > 0:
        sys.exit("spincoil_sweep: --duration must be > 0 s")
    build = Path(a.build)
    sim = Path(a.sim) if a.sim else build / "host" / "bin" / "topspin-sim"
    work = build / "bench" / "spincoil_sweep"
    work.mkdir(parents=True, exist_ok=True)
    items = runs()
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(lambda it: run_one(sim, work, a.duration, it), items))
    res = aggregate(results)
    (work / "runs.json").write_text(json.dumps(
        [{"scenario": sc, **p, **{k: v for k, v in s.items() if "rate_mag" in k}}
         for sc, p, s in results], indent=1))
    plot(results, work / "err_vs_noise_field.png")
    for k in sorted(res):
        print(f"{k} = {res[k]}")
    out = Path(a.out_json) if a.out_json else build / "bench" / "parts" / "spincoil_sweep.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
