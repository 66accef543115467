#!/usr/bin/env python3
"""SCD benchmark (issue 7): the three scenarios at full length (summary keys spincoil.*,
precession.*, decay.*), the switching sample-rate table, and instruction counts of the SCD
flight modules on both QEMU targets. Writes BUILD/bench/parts/spincoil.json (flat keys) and
the plots of each run under BUILD/bench/spincoil/. Usage: tools/spincoil_bench.py BUILD"""
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from qemu import parse_kv, run_image  # noqa: E402

SCENARIO_KEYS = {
    "scd2-spinup.ini": ["spincoil.spinup_time_h", "spincoil.spinup_reached", "spincoil.torque_rel_err",
                        "spincoil.torque_mean_Nm", "spincoil.torque_ideal_Nm", "spincoil.enabled_h",
                        "spincoil.rate_dss_err_max_rpm", "spincoil.rate_mag_err_max_rpm",
                        "spincoil.rate_toggle_err_max_rpm", "spincoil.alias_reports"],
    "scd2-precession.ini": ["precession.initial_err_deg", "precession.final_err_deg",
                            "precession.time_to_cone_h", "precession.coil_on_h"],
    "scd1-decay.ini": ["decay.rpm_after_1y", "decay.tau_days", "decay.sim_days",
                       "decay.inertia_kgm2", "decay.inertia_for_ref_kgm2", "decay.mean_bperp2_T2",
                       "spincoil.alias_frames", "spincoil.alias_reports"],
}
PREFIX = {"scd2-spinup.ini": "", "scd2-precession.ini": "", "scd1-decay.ini": "decay_run."}


def scenarios(build, res):
    sim = Path(build) / "host" / "bin" / "topspin-sim"
    keys = subprocess.run([str(sim), "--list-keys"], capture_output=True, text=True, timeout=60).stdout
    if "dss.enabled" not in keys or "scd.enabled" not in keys:
        print("spincoil_bench: topspin-sim without the SCD sensor/torque models: scenarios skipped")
        return
    for scen, keys in SCENARIO_KEYS.items():
        out = Path(build) / "bench" / "spincoil" / scen.replace(".ini", "")
        subprocess.run([str(sim), str(ROOT / "sim" / "scenarios" / scen), "--out", str(out)],
                       check=True, capture_output=True, timeout=1800)
        s = json.loads((out / "summary.json").read_text())
        for k in keys:
            # keys measured in more than one run are named after the run that owns them
            name = k if k.startswith(("decay.", "precession.")) or scen == "scd2-spinup.ini" \
                else PREFIX[scen] + k
            res[name] = s[k]
        res[f"spincoil.sim_run_s.{scen.replace('.ini', '')}"] = s["run_time_s"]
        subprocess.run([sys.executable, str(ROOT / "tools" / "plot_scd.py"), str(out)], check=True,
                       timeout=300)


def sampling(build, res):
    tool = Path(build) / "host" / "bin" / "topspin-spincoil-sampling"
    out = subprocess.run([str(tool), "--csv", "--rate-hz", "2,10,100", "--phases", "16"],
                         capture_output=True, text=True, check=True, timeout=120).stdout.splitlines()
    for line in out[1:]:
        rpm, hz, nolead, lead, rot, _, _ = (float(x) for x in line.split(","))
        tag = f"{int(hz)}hz_{int(rpm)}rpm"
        res[f"spincoil.sampling.loss_nolead_{tag}"] = nolead
        res[f"spincoil.sampling.loss_rotlead_{tag}"] = rot


def instructions(build, res):
    for core, short in (("cortex-m7", "m7"), ("cortex-m4f", "m4f")):
        rc, out = run_image(core, f"{build}/{core}/spincoil_bench.elf", timeout_s=300)
        if rc != 0:
            raise SystemExit(f"spincoil_bench: {core} image failed with exit {rc}\n{out}")
        kv = parse_kv(out)
        for k in ("scd_frame_instr_mean", "scd_frame_instr_max", "switch_instr_mean",
                  "maggyro_instr_mean", "pulse_instr_mean"):
            res[f"spincoil.instr.{short}.{k.replace('_instr', '')}"] = int(kv[k])
        res[f"spincoil.app_state_bytes"] = int(kv["app_state_bytes"])


def main(build):
    res = {}
    instructions(build, res)
    sampling(build, res)
    scenarios(build, res)
    for k in sorted(res):
        print(f"{k} = {res[k]}")
    parts = Path(build) / "bench" / "parts"
    parts.mkdir(parents=True, exist_ok=True)
    (parts / "spincoil.json").write_text(json.dumps(res, indent=1, sort_keys=True))


if __name__ == "__main__":
    main(sys.argv[1])
