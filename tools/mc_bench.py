#!/usr/bin/env python3
"""`make mc-bench` (issue 17): the Monte Carlo campaigns of tools/mc/ with topspin-mc on the local
cores, and the Dask scaling from one worker to two. Writes flat bench keys (build/bench/parts/
mc.json): mc.<campaign>.<metric>.p99 / .pass_rate / .verdict_pass, mc.<campaign>.runs,
.failed, .duration_s, .runs_per_hour, and mc.dask.scaling_efficiency.

The big campaigns run shortened scenarios here (DURATION below, documented in docs/mc.md); the
full-length campaign is the same command without --duration (docs/mc.md prints it).
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# campaign: files in tools/mc/ (NAME.disp.ini and NAME.accept.ini, or (DISP, ACCEPT) names),
# scenario, duration of the bench runs (s; None = the scenario's full length), runs. `--full` (make
# mc-bench MC_FULL=1) drops the durations: the full-length campaigns (USSP has none: its scenario
# file is a 2 h run, its campaign is 48 h, the length its bar needs).
CAMPAIGNS = {
    "interball_auroral": ("interball-auroral", "interball-auroral.ini", 10800, 1000),
    "interball_tail": ("interball-tail", "interball-tail.ini", 10800, 1000),
    "scd2_spinup": ("scd2-spinup", "scd2-spinup.ini", 21600, 1000),
    "scd2_precession": ("scd2-precession", "scd2-precession.ini", None, 1000),
    "rosat_2gyro": ("rosat-2gyro", "rosat-2gyro.ini", None, 1000),
    # out of the flown envelope: the onboard field model 5-11 years stale (docs/mc.md s6)
    "rosat_2gyro_stale": (("rosat-2gyro-stale", "rosat-2gyro"), "rosat-2gyro.ini", None, 200),
    "ussp": ("ussp", "ussp_sim.ini", 172800, 1000),
}
# the doc each campaign's acceptance table goes to (tools/mc/acceptance_table.py, make mc-tables)
DOCS = {"docs/tos.md": ("interball_auroral", "interball_tail"),
        "docs/spincoil.md": ("scd2_spinup", "scd2_precession"),
        "docs/rosat.md": ("rosat_2gyro", "rosat_2gyro_stale"), "docs/ggacs.md": ("ussp",)}


# campaigns whose bench length is already the length the bars need: MC_FULL=1 runs them as they are
AT_FULL_LENGTH = ("ussp",)


def folder(out, name, full):
    return os.path.join(out, name + ("_full" if full and name not in AT_FULL_LENGTH else ""))


def run_campaign(mc, name, files, scen, dur, runs, out, jobs, seed=1):
    disp, acc = (files, files) if isinstance(files, str) else files
    cmd = [mc, os.path.join(ROOT, "sim/scenarios", scen), "--runs", str(runs), "--out", out,
           "--seed", str(seed), "--dispersions", os.path.join(ROOT, f"tools/mc/{disp}.disp.ini"),
           "--acceptance", os.path.join(ROOT, f"tools/mc/{acc}.accept.ini")]
    if dur:
        cmd += ["--duration", str(dur)]
    if jobs:
        cmd += ["--jobs", str(jobs)]
    print("mc-bench:", " ".join(cmd), flush=True)
    t0 = time.monotonic()
    p = subprocess.run(cmd, text=True)
    wall = time.monotonic() - t0
    with open(os.path.join(out, "report.json")) as f:
        rep = json.load(f)
    return p.returncode, rep, wall


def keys_of(name, rep, dur):
    k = {f"mc.{name}.runs": rep["runs"], f"mc.{name}.failed": rep["failed"],
         f"mc.{name}.duration_s": dur}
    if rep["executed_now"]:
        k[f"mc.{name}.runs_per_hour"] = rep["runs_per_hour"]
    for s in rep["stats"]:
        if s["op"] is None and not s.get("source"):
            continue
        m = s["metric"]
        if s["n"]:
            k[f"mc.{name}.{m}.p99"] = s["p99"]
            k[f"mc.{name}.{m}.max"] = s["max"]
        k[f"mc.{name}.{m}.n"] = s["n"]
        if s["op"] and s.get("pass_rate") is not None:
            k[f"mc.{name}.{m}.pass_rate"] = s["pass_rate"]
            k[f"mc.{name}.{m}.fail_rate_upper95"] = s["fail_rate_upper95"]
    return k


def dask_scaling(mc, out, runs):
    """The same campaign size through a Dask scheduler with one worker, then with two."""
    sys.path.insert(0, HERE)
    import mc_cluster
    walls = {}
    cl = mc_cluster.DaskCluster(os.path.join(out, "cluster"))
    try:
        for nw in (1, 2):
            cl.add_workers(nw - len(cl.workers))
            d = os.path.join(out, f"w{nw}")
            cmd = [mc, os.path.join(ROOT, "sim/scenarios/interball-auroral.ini"), "--runs",
                   str(runs), "--out", d, "--seed", "1000", "--duration", "7200",
                   "--dispersions", os.path.join(ROOT, "tools/mc/interball-auroral.disp.ini"),
                   "--engine", f"dask://{cl.address}", "--no-plots"]
            print("mc-bench:", " ".join(cmd), flush=True)
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(d, "report.json")) as f:
                walls[nw] = json.load(f)["wall_s"]  # the engine phase: submit to last result
    finally:
        cl.stop()
    return {"mc.dask.runs": runs, "mc.dask.wall_s_1_worker": walls[1],
            "mc.dask.wall_s_2_workers": walls[2],
            "mc.dask.runs_per_hour_1_worker": runs / walls[1] * 3600,
            "mc.dask.runs_per_hour_2_workers": runs / walls[2] * 3600,
            "mc.dask.scaling_efficiency": walls[1] / (2 * walls[2])}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", required=True)
    ap.add_argument("--bench", required=True)
    ap.add_argument("--runs", type=int, help="runs per campaign (default: the table above)")
    ap.add_argument("--jobs", type=int, help="local workers (default: all cores)")
    ap.add_argument("--only", help="comma-separated campaign names")
    ap.add_argument("--dask-runs", type=int, default=24)
    ap.add_argument("--full", action="store_true", help="full-length scenarios (no --duration)")
    ap.add_argument("--tables", help="write the acceptance tables of the campaigns run (Markdown, "
                    "tools/mc/acceptance_table.py) to this file")
    a = ap.parse_args()
    mc = os.path.abspath(os.path.join(a.build, "host", "bin", "topspin-mc"))
    res = {"mc.host_cpus": os.cpu_count()}
    names = a.only.split(",") if a.only else list(CAMPAIGNS)
    for name in names:
        if name == "dask":
            continue
        if name not in CAMPAIGNS:
            print(f"mc-bench: --only {name}: allowed {', '.join(CAMPAIGNS)}, dask", file=sys.stderr)
            return 2
        files, scen, dur, runs = CAMPAIGNS[name]
        if a.full and name not in AT_FULL_LENGTH:
            dur = None
        r, rep, _ = run_campaign(mc, name, files, scen, dur, a.runs or runs,
                                 folder(a.out, name, a.full), a.jobs)
        if r:  # recorded (mc.<campaign>.failed, report.md), not a reason to stop the bench
            print(f"mc-bench: {name}: {rep['failed']} runs failed", file=sys.stderr)
        res.update(keys_of(name, rep, dur))
    if a.tables:
        sys.path.insert(0, os.path.join(HERE, "mc"))
        import acceptance_table
        done = [n for n in names if n in CAMPAIGNS]
        parts = [f"## {doc}\n\n" + acceptance_table.table(
            [folder(a.out, n, a.full) for n in ns if n in done])
            for doc, ns in DOCS.items() if any(n in done for n in ns)]
        with open(a.tables, "w") as f:
            f.write("\n\n".join(parts) + "\n")
    if not a.only or "dask" in names:
        res.update(dask_scaling(mc, os.path.join(a.out, "dask"), a.dask_runs))
    os.makedirs(os.path.dirname(os.path.abspath(a.bench)), exist_ok=True)
    if a.only and os.path.exists(a.bench):  # --only: the other campaigns' keys stay as they were
        with open(a.bench) as f:
            old = json.load(f)
        for n in names:
            old = {k: v for k, v in old.items() if not k.startswith(f"mc.{n}.")}
        res = dict(old, **res)
    with open(a.bench, "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
