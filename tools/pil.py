#!/usr/bin/env python3
"""Processor-in-the-loop run (make pil, make pil-short): the flight image build/cortex-m7/pil.elf
runs on qemu-system-arm -M mps2-an500 (Cortex-M7) with -icount and speaks SLCAN over UART0 (a Unix
socket) to the lockstep driver topspin-busdrv, one simulator step per flight minor frame. The same
scenario then runs in SIL (topspin-busdrv --loopback: the flight code linked into the host
process, same codec) and every value of the two per-frame CSVs (truth, commands, every telemetry
field) is compared. Image sizes, worst-case stack and per-frame instruction counts are checked
against the budgets of ARCHITECTURE.md s6. A hung or crashed target ends the run within the
driver's timeout with a clear message.

Usage: pil.py BUILD_DIR [--frames N] [--app NAME] [--elf PATH] [--out DIR] [--bench FILE]
Writes OUT/summary.json (default BUILD_DIR/pil) and prints 'pil: N passed, N failed'."""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BUDGET = {"text": 96 * 1024, "data_bss": 24 * 1024, "stack": 4 * 1024,
          "instr_mean": 25000, "instr_max": 150000}
REL_TOL = 1e-9
QEMU_GRACE_S = 10


def sizes(elf):
    out = subprocess.run(["arm-none-eabi-size", "-A", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    sec = {}
    for line in out.splitlines():
        p = line.split()
        if len(p) >= 2 and p[0].startswith(".") and p[1].isdigit():
            sec[p[0]] = int(p[1])
    text = sec.get(".text", 0) + sec.get(".ARM.exidx", 0)
    return text, sec.get(".data", 0) + sec.get(".bss", 0)


def kv(text):
    d = {}
    for line in text.splitlines():
        line = line.strip()
        if "=" in line and " " not in line:
            k, v = line.split("=", 1)
            d[k] = v
    return d


def rel_dev(a, b):
    if a == b:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


def compare(pil_csv, sil_csv):
    """Max relative deviation over every value but the instruction count, and how many differ."""
    with open(pil_csv) as fa, open(sil_csv) as fb:
        ra, rb = list(csv.reader(fa)), list(csv.reader(fb))
    if not ra or ra[0] != rb[0] or len(ra) != len(rb):
        return float("inf"), -1, 0
    skip = {ra[0].index("instr")}
    worst, differ, n = 0.0, 0, 0
    for xa, xb in zip(ra[1:], rb[1:]):
        for j, (a, b) in enumerate(zip(xa, xb)):
            if j in skip:
                continue
            n += 1
            d = rel_dev(float(a), float(b))
            differ += d != 0.0
            worst = max(worst, d)
    return worst, differ, n


def run_pil(build, elf, app, frames, out, timeout_ms):
    sock = os.path.join(tempfile.mkdtemp(prefix="topspin-pil-"), "uart0.sock")
    qemu = subprocess.Popen(
        ["qemu-system-arm", "-M", "mps2-an500", "-nographic", "-monitor", "none",
         "-chardev", f"socket,id=u0,path={sock},server=on,wait=on", "-serial", "chardev:u0",
         "-semihosting-config", f"enable=on,target=native,arg=pil,arg={app}",
         "-icount", "shift=0,align=off,sleep=off", "-kernel", str(elf)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    t0 = time.monotonic()
    while not os.path.exists(sock) and qemu.poll() is None and time.monotonic() - t0 < 10:
        time.sleep(0.005)
    drv_cmd = [str(build / "host" / "bin" / "topspin-busdrv"), "--slcan", f"unix:{sock}",
               "--frames", str(frames), "--csv", str(out / "pil.csv"), "--timeout-ms", str(timeout_ms)]
    t1 = time.monotonic()
    try:
        drv = subprocess.run(drv_cmd, capture_output=True, text=True,
                             timeout=frames * timeout_ms / 1000 + 30)
        drv_rc, drv_out, drv_err = drv.returncode, drv.stdout, drv.stderr
    except subprocess.TimeoutExpired:
        drv_rc, drv_out, drv_err = -1, "", "driver did not finish (killed)"
    wall = time.monotonic() - t1
    try:
        qout, _ = qemu.communicate(timeout=QEMU_GRACE_S)
    except subprocess.TimeoutExpired:
        qemu.kill()
        qout, _ = qemu.communicate()
        qout += f"\n(target did not exit within {QEMU_GRACE_S} s after the run: killed)"
    return drv_rc, drv_out, drv_err, qemu.returncode, qout, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--frames", type=int, default=600)
    ap.add_argument("--app", default="busloop")
    ap.add_argument("--elf")
    ap.add_argument("--out")
    ap.add_argument("--bench")
    ap.add_argument("--timeout-ms", type=int, default=5000)
    a = ap.parse_args()
    build = Path(a.build)
    elf = Path(a.elf) if a.elf else build / "cortex-m7" / "pil.elf"
    out = Path(a.out) if a.out else build / "pil"
    out.mkdir(parents=True, exist_ok=True)

    drv_rc, drv_out, drv_err, q_rc, q_out, wall = run_pil(build, elf, a.app, a.frames, out, a.timeout_ms)
    (out / "target.log").write_text(q_out)
    if drv_rc != 0:
        print(f"pil: FAIL: target on mps2-an500 did not complete the run: {drv_err.strip()}")
        print(f"pil: target console (exit status {q_rc}):\n{q_out.strip()[-2000:]}")
        print("pil: 0 passed, 1 failed")
        return 1
    t = kv(q_out)
    d = kv(drv_out)
    sil = subprocess.run([str(build / "host" / "bin" / "topspin-busdrv"), "--loopback", "--app", a.app,
                          "--frames", str(a.frames), "--csv", str(out / "sil.csv")],
                         capture_output=True, text=True, timeout=120)
    s = kv(sil.stdout)
    worst, differ, n_vals = compare(out / "pil.csv", out / "sil.csv")
    text, data_bss = sizes(elf)
    mean, mx = int(t.get("pil.frame_instr_mean", -1)), int(t.get("pil.frame_instr_max", -1))
    stack = int(t.get("pil.stack_bytes", -1))
    speed = a.frames * 0.1 / wall if wall > 0 else 0.0
    summary = {
        "pil.max_rel_dev": worst if worst != float("inf") else None,
        "pil.frame_instr_mean": mean,
        "pil.frame_instr_max": mx,
        "pil.stack_bytes": stack,
        "pil.speed_x_realtime": round(speed, 2),
        "pil.app": a.app,
        "pil.frames": a.frames,
        "pil.values_compared": n_vals,
        "pil.values_differing": differ,
        "pil.bit_identical": differ == 0 and n_vals > 0,
        "pil.text_bytes": text,
        "pil.data_bss_bytes": data_bss,
        "pil.frame_instr_by_slot": [int(t.get(f"pil.slot{i}_instr_mean", -1)) for i in range(10)],
        "pil.run_crc32": d.get("run_crc32"),
        "sil.run_crc32": s.get("run_crc32"),
        "pil.tm_crc32": d.get("tm_crc32"),
        "sil.tm_crc32": s.get("tm_crc32"),
        "pil.tm_packets": int(d.get("tm_packets", 0)),
        "pil.wall_s": round(wall, 3),
        "pil.budgets": BUDGET,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    checks = [
        ("target exited cleanly at END", q_rc == 0 and "FAULT" not in q_out),
        ("target stepped every frame", t.get("pil.frames") == str(a.frames)),
        ("no decode / SLCAN errors on the target", t.get("pil.decode_errors") == "0"
         and t.get("pil.slcan_errors") == "0" and t.get("pil.missing_sensor_frames") == "0"),
        ("telemetry packets intact", d.get("tm_bad") == "0" and int(d.get("tm_packets", 0)) > 0),
        (f"PIL == SIL: max rel dev {worst:.3g} <= {REL_TOL:g} over {n_vals} values", worst <= REL_TOL and n_vals > 0),
        ("telemetry stream identical (CRC-32)", d.get("tm_crc32") == s.get("tm_crc32")),
        ("run digest identical (CRC-32 of every value)", d.get("run_crc32") == s.get("run_crc32")),
        (f".text {text} B <= {BUDGET['text']}", 0 < text <= BUDGET["text"]),
        (f".data+.bss {data_bss} B <= {BUDGET['data_bss']}", 0 < data_bss <= BUDGET["data_bss"]),
        (f"stack {stack} B <= {BUDGET['stack']}", 0 < stack <= BUDGET["stack"]),
        (f"frame instructions mean {mean} <= {BUDGET['instr_mean']}", 0 < mean <= BUDGET["instr_mean"]),
        (f"frame instructions max {mx} <= {BUDGET['instr_max']}", 0 < mx <= BUDGET["instr_max"]),
    ]
    ok = 0
    for name, good in checks:
        print(f"{'PASS' if good else 'FAIL'} {name}")
        ok += bool(good)
    print(f"pil: {a.app} on mps2-an500, {a.frames} frames in {wall:.2f} s = {speed:.1f}x real time; "
          f"bit-identical to SIL: {summary['pil.bit_identical']}; summary {out / 'summary.json'}")
    if a.bench:
        keys = ("pil.max_rel_dev", "pil.frame_instr_mean", "pil.frame_instr_max", "pil.stack_bytes",
                "pil.speed_x_realtime", "pil.text_bytes", "pil.data_bss_bytes")
        Path(a.bench).parent.mkdir(parents=True, exist_ok=True)
        Path(a.bench).write_text(json.dumps({k: summary[k] for k in keys}, indent=1) + "\n")
    print(f"pil: {ok} passed, {len(checks) - ok} failed")
    return 0 if ok == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
