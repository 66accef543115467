#!/usr/bin/env python3
"""ROSAT scenario checks (make test, --short) and benchmark (make bench, --bench).

Runs build/host/bin/topspin-rosat-sim on sim/scenarios/rosat-2gyro.ini in the two lesson
variants (unloading inhibited in shadow = the ROSAT fix; unloading allowed = as flown before
February 1994) and checks the issue-9 targets against simulator truth:
  rosat.att_err_sun_max_deg <= 2, rosat.att_err_eclipse_max_deg <= 5,
  rosat.magrate_err_rms_dps <= 0.005 (samples every 10 s), excursion <= 5 deg with the fix and
  large (> 5 deg) without it. --bench also runs the instruction-count images on QEMU and writes
  build/bench/parts/rosat.json.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "sim/scenarios/rosat-2gyro.ini"
ORBIT_S = 5760


def run(build, out, duration=None, sets=(), timeout=300):
    cmd = [str(Path(build) / "host/bin/topspin-rosat-sim"), str(SCEN), "--out", str(out)]
    if duration:
        cmd += ["--duration", str(duration)]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        raise SystemExit(f"rosat-check: {' '.join(cmd)} failed:\n{p.stderr}")
    return json.loads((Path(out) / "summary.json").read_text())["rosat"]


def check(results):
    fixed, flown = results["fixed"], results["flown"]
    checks = [
        ("sunlight attitude error <= 2 deg", fixed["att_err_sun_max_deg"] <= 2.0),
        ("attitude error at the end of a 35 min eclipse <= 5 deg",
         fixed["att_err_eclipse_max_deg"] <= 5.0 and fixed["eclipse_max_s"] >= 34 * 60),
        ("magnetometer rate error perpendicular to B <= 0.005 deg/s RMS (10 s samples)",
         fixed["magrate_err_rms_dps"] <= 0.005 and fixed["magrate_samples"] > 100),
        ("B reached the unobserved axis in eclipse (geometry of the lesson)",
         fixed["unobservable_time_s"] > 60 and fixed["unobservable_truth_time_s"] > 60),
        ("excursion with unloading inhibited in shadow <= 5 deg",
         fixed["unobservable_excursion_deg"] <= 5.0),
        ("excursion with unloading in shadow grows large (> 5 deg, > 2x the fixed case)",
         flown["unobservable_excursion_deg"] > 5.0
         and flown["unobservable_excursion_deg"] > 2 * fixed["unobservable_excursion_deg"]),
        # scenario truth: x drift 7 arcsec/s, s drift -4 arcsec/s (rosat-2gyro.ini). The x drift
        # is seen only through the magnetometer update about x (the sun line), whose ~1 deg
        # field-model error limits the estimate to ~3 arcsec/s (docs/rosat.md s4).
        ("gyro drift estimated within 3 arcsec/s (x: 7, s: -4)",
         abs(fixed["drift_est_x_arcsec_s"] - 7.0) < 3.0
         and abs(fixed["drift_est_s_arcsec_s"] + 4.0) < 3.0),
        ("rate-source switches happened and were logged", fixed["rate_switches"] >= 4),
        ("flight's own IGRF (degree 8) and sun ephemeris: sun <= 2, eclipse <= 5 deg, "
         "magrate <= 0.005 deg/s",
         results["onboard"]["att_err_sun_max_deg"] <= 2.0
         and results["onboard"]["att_err_eclipse_max_deg"] <= 5.0
         and results["onboard"]["magrate_err_rms_dps"] <= 0.005),
        ("no module returned an error status", fixed["status_errors"] == 0
         and flown["status_errors"] == 0),
    ]
    npass = 0
    for name, ok in checks:
        print(f"  {'PASS' if ok else 'FAIL'}  {name}")
        npass += ok
    return npass, len(checks) - npass


def qemu_counts(build):
    sys.path.insert(0, str(ROOT / "tools"))
    import qemu  # noqa: E402
    out = {}
    # Cortex-M7 only (issue keys). On the M4F (single-precision FPU) every double operation is
    # emulated and some frames exceed the counter's wrap interval: no reliable figure.
    for core, tag in (("cortex-m7", "m7"),):
        elf = Path(build) / core / "bench_rosat.elf"
        if not elf.exists():
            continue
        rc, text = qemu.run_image(core, elf, timeout_s=200)
        kv = qemu.parse_kv(text)
        if rc != 0:
            raise SystemExit(f"rosat-check: {elf} exit {rc}\n{text}")
        out[f"rosat.instr.{tag}.frame_mean"] = int(kv["frame_instr_mean"])
        out[f"rosat.instr.{tag}.frame_max"] = int(kv["frame_instr_max"])
        out[f"rosat.stack.{tag}.bytes"] = int(kv["stack_bytes"])
        out["rosat.app_state_bytes"] = int(kv["app_bytes"])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--short", action="store_true")
    ap.add_argument("--bench", action="store_true")
    a = ap.parse_args()
    work = Path(a.build) / ("rosat-short" if a.short else "bench/rosat")
    dur = 2 * ORBIT_S if a.short else None  # full: the scenario's own duration (3 orbits)
    res = {"fixed": run(a.build, work / "fixed", dur, ["fsw.unload_inhibit_shadow=1"]),
           "flown": run(a.build, work / "flown", ORBIT_S if a.short else None,
                        ["fsw.unload_inhibit_shadow=0"]),
           "onboard": run(a.build, work / "onboard", ORBIT_S if a.short else None,
                          ["fsw.unload_inhibit_shadow=1", "rosat.onboard_models=1"])}
    for k, r in res.items():
        print(f"rosat {k}: " + ", ".join(f"{n}={v}" for n, v in r.items()))
    npass, nfail = check(res)
    if a.bench:
        f, fl = res["fixed"], res["flown"]
        part = {
            "rosat.att_err_sun_max_deg": f["att_err_sun_max_deg"],
            "rosat.att_err_eclipse_max_deg": f["att_err_eclipse_max_deg"],
            "rosat.magrate_err_rms_dps": f["magrate_err_rms_dps"],
            "rosat.unobservable_excursion_deg": fl["unobservable_excursion_deg"],
            "rosat.unobservable_excursion_inhibited_deg": f["unobservable_excursion_deg"],
            "rosat.drift_est_x_arcsec_s": f["drift_est_x_arcsec_s"],
            "rosat.drift_est_s_arcsec_s": f["drift_est_s_arcsec_s"],
            "rosat.onboard_models.att_err_sun_max_deg": res["onboard"]["att_err_sun_max_deg"],
            "rosat.onboard_models.att_err_eclipse_max_deg":
                res["onboard"]["att_err_eclipse_max_deg"],
            "rosat.onboard_models.magrate_err_rms_dps": res["onboard"]["magrate_err_rms_dps"],
        }
        part.update(qemu_counts(a.build))
        parts = Path(a.build) / "bench/parts"
        parts.mkdir(parents=True, exist_ok=True)
        (parts / "rosat.json").write_text(json.dumps(part, indent=1, sort_keys=True) + "\n")
        subprocess.run([sys.executable, str(ROOT / "tools/plot_rosat.py"), str(work / "fixed"),
                        str(work / "flown")], check=False, timeout=120)
    print(f"rosat-scenario: {npass} passed, {nfail} failed")
    return 1 if nfail else 0


if __name__ == "__main__":
    sys.exit(main())
