#!/usr/bin/env python3
"""Processor-in-the-loop run (make pil, make pil-short, make bench-pil; docs/pil.md).

The flight image of the scenario's application, build/cortex-m7/pil-<fsw.app>.elf, runs on
qemu-system-arm -M mps2-an500 (Cortex-M7) with -icount shift=0 and speaks SLCAN to
topspin-sim SCENARIO --bus slcan:unix:SOCK, one simulator step per flight minor frame. The SLCAN
byte stream goes over UART0 (--link uart, the default: QEMU's socket chardev) or through
semihosting reads and writes of two FIFOs that this script bridges to the simulator's socket
(--link shlink, ~50x faster: the CMSDK UART model moves one received byte per QEMU main-loop
iteration, about 40 us per byte here; docs/pil.md has the figures).
The same scenario then runs in SIL (topspin-sim --bus loop: the same flight node and codec in the
simulator's process) and every value of fsw.csv and truth.csv, the bus.csv handshake columns and
the summary.json metrics are compared (relative deviation |a-b|/max(|a|,|b|), tolerance 1e-9,
target bit-identical). Image sizes, the painted-stack high-water mark and the instruction counts
(per frame from DONE, per task from the executive's counter hook) are checked against the budgets
of ARCHITECTURE.md s6. A target that hangs, crashes or never answers ends the run within the
simulator's bus timeout with a clear message.

Usage: pil.py BUILD_DIR SCENARIO.ini [--duration S] [--set sec.key=value ...] [--elf PATH]
              [--link shlink|uart] [--out DIR] [--bench FILE] [--timeout-ms T] [--fields-every N]
              [--log]
Writes OUT/summary.json (default BUILD_DIR/pil) and prints 'pil: N passed, N failed'."""
import argparse
import configparser
import csv
import json
import math
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

BUDGET = {"text": 96 * 1024, "data_bss": 24 * 1024, "stack": 4 * 1024,
          "instr_mean": 25000, "instr_max": 150000}
REL_TOL = 1e-9
QEMU_GRACE_S = 10
FRAME_S = 0.1
# summary.json keys that measure the host or the transport, not the run: shown, not compared
NOT_COMPARED_PREFIXES = ("can.", "bus.node_")
# the telemetry CRC-32s are checked on their own (a checksum has no "relative deviation")
NOT_COMPARED = {"run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall",
                "bus.transport", "bus.instr_mean", "bus.instr_max", "scenario", "bus.tm_crc32",
                "fsw.tm_crc32"}


def sizes(elf):
    out = subprocess.run(["arm-none-eabi-size", "-A", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    sec = {}
    for line in out.splitlines():
        p = line.split()
        if len(p) >= 2 and p[0].startswith(".") and p[1].isdigit():
            sec[p[0]] = int(p[1])
    text = sec.get(".text", 0) + sec.get(".ARM.exidx", 0)
    return text, sec.get(".data", 0), sec.get(".bss", 0)


def kv(text):
    d, tasks, groups = {}, [], []
    for line in text.splitlines():
        line = line.strip()
        if "=" in line and " " not in line:
            k, v = line.split("=", 1)
            if k == "pil.task":
                tasks.append(v)
            elif k == "pil.group":
                groups.append(v)
            else:
                d[k] = v
    return d, tasks, groups


def parse_tasks(lines):
    out = []
    for v in lines:
        p = v.split(",")
        if len(p) != 7:
            continue
        out.append({"index": int(p[0]), "name": p[1], "divisor": int(p[2]), "offset": int(p[3]),
                    "runs": int(p[4]), "instr_mean": int(p[5]), "instr_max": int(p[6])})
    return out


def scenario_app(path, sets):
    for s in sets:
        k, _, v = s.partition("=")
        if k.strip() == "fsw.app":
            return v.strip()
    cp = configparser.ConfigParser(inline_comment_prefixes=(";", "#"), strict=False)
    cp.read(path)
    return cp.get("fsw", "app", fallback="demo").strip()


def rel_dev(a, b):
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    if math.isnan(a) or math.isnan(b) or math.isinf(a) or math.isinf(b):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b))


def compare_csv(pa, pb, skip=()):
    """(max relative deviation, values differing, values compared, first difference or None)."""
    with open(pa) as fa, open(pb) as fb:
        ra, rb = list(csv.reader(fa)), list(csv.reader(fb))
    if not ra or not rb or ra[0] != rb[0] or len(ra) != len(rb):
        return math.inf, -1, 0, f"{pa.name}: header or row count differs ({len(ra)} vs {len(rb)} rows)"
    cols = [j for j, name in enumerate(ra[0]) if name not in skip]
    worst, differ, n, first = 0.0, 0, 0, None
    for i, (xa, xb) in enumerate(zip(ra[1:], rb[1:]), start=1):
        for j in cols:
            try:
                d = rel_dev(float(xa[j]), float(xb[j]))
            except (ValueError, IndexError):
                d = 0.0 if xa[j:j + 1] == xb[j:j + 1] else math.inf
            n += 1
            if d != 0.0:
                differ += 1
                if first is None:
                    first = f"{pa.name} row {i} {ra[0][j]}: {xa[j]} vs {xb[j]}"
            worst = max(worst, d)
    return worst, differ, n, first


def compare_summary(sa, sb):
    """Side-by-side metrics and the worst relative deviation of the compared numeric ones."""
    side, worst, n, first = {}, 0.0, 0, None
    for k in sorted(set(sa) | set(sb)):
        a, b = sa.get(k), sb.get(k)
        compared = k not in NOT_COMPARED and not k.startswith(NOT_COMPARED_PREFIXES)
        entry = {"pil": a, "sil": b}
        if compared:
            if isinstance(a, (int, float)) and isinstance(b, (int, float)):
                d = rel_dev(float(a), float(b))
            else:
                d = 0.0 if a == b else math.inf
            entry["rel_dev"] = d if d != math.inf else None
            n += 1
            if d > 0.0 and first is None:
                first = f"summary {k}: {a} vs {b}"
            worst = max(worst, d)
        side[k] = entry
    return side, worst, n, first


class Relay(threading.Thread):
    """Bridge between the simulator's SLCAN Unix socket (this end listens) and the image's two
    semihosting FIFOs (--link shlink): bytes pass unchanged in both directions. Ends when either
    side goes away; closing the target's receive FIFO then ends the image (end of file)."""

    def __init__(self, sock_path, rx_fifo, tx_fifo, qemu):
        super().__init__(daemon=True)
        self.srv = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.srv.bind(sock_path)
        self.srv.listen(1)
        # O_RDWR: opening a FIFO this way does not wait for the other end (Linux)
        self.rx = os.open(rx_fifo, os.O_RDWR)
        self.tx = os.open(tx_fifo, os.O_RDWR)
        self.qemu = qemu
        self.stop = False
        self.bytes_in = self.bytes_out = self.chunks_in = self.chunks_out = 0

    def run(self):
        conn = None
        try:
            self.srv.settimeout(0.2)
            while conn is None and not self.stop and self.qemu.poll() is None:
                try:
                    conn, _ = self.srv.accept()
                except socket.timeout:
                    pass
            while conn is not None and not self.stop and self.qemu.poll() is None:
                ready, _, _ = select.select([conn, self.tx], [], [], 0.2)
                if conn in ready:
                    b = conn.recv(65536)
                    if not b:
                        break
                    os.write(self.rx, b)
                    self.bytes_in += len(b)
                    self.chunks_in += 1
                if self.tx in ready:
                    b = os.read(self.tx, 65536)
                    conn.sendall(b)
                    self.bytes_out += len(b)
                    self.chunks_out += 1
        except OSError:
            pass
        finally:
            for fd in (self.rx, self.tx):
                try:
                    os.close(fd)
                except OSError:
                    pass
            if conn is not None:
                conn.close()
            self.srv.close()


def run_pil(build, elf, scenario, args, out, log):
    """Start QEMU with the image, run topspin-sim against it; returns (sim rc, sim stderr,
    qemu rc, qemu console, wall seconds of the simulator run, link statistics)."""
    tmp = tempfile.mkdtemp(prefix="topspin-pil-")
    sock = os.path.join(tmp, "slcan.sock")
    qemu_cmd = ["qemu-system-arm", "-M", "mps2-an500", "-nographic", "-monitor", "none",
                "-icount", "shift=0,align=off,sleep=off", "-kernel", str(elf)]
    relay = None
    if args.link == "uart":
        qemu_cmd += ["-chardev", f"socket,id=u0,path={sock},server=on,wait=on",
                     "-serial", "chardev:u0", "-semihosting-config",
                     "enable=on,target=native,arg=pil,arg=uart"]
    else:
        rx, tx = os.path.join(tmp, "rx.fifo"), os.path.join(tmp, "tx.fifo")
        os.mkfifo(rx)
        os.mkfifo(tx)
        qemu_cmd += ["-serial", "null", "-semihosting-config",
                     f"enable=on,target=native,arg=pil,arg=shlink,arg={rx},arg={tx}"]
    qemu = subprocess.Popen(qemu_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if args.link == "uart":
        t0 = time.monotonic()
        while not os.path.exists(sock) and qemu.poll() is None and time.monotonic() - t0 < 10:
            time.sleep(0.005)
    else:
        relay = Relay(sock, rx, tx, qemu)
        relay.start()
    frames = round(args.duration / FRAME_S) if args.duration else 0
    cmd = [str(build / "host" / "bin" / "topspin-sim"), str(scenario), "--out", str(out),
           "--quiet", "--bus", f"slcan:unix:{sock}", "--bus-timeout-ms", str(args.timeout_ms)]
    cmd += sim_args(args)
    if log:
        cmd += ["--bus-log", str(log)]
    # backstop only: the simulator's own bus timeout ends a run with a silent target
    backstop = 60 + frames * FRAME_S * 2
    t1 = time.monotonic()
    hang = None
    if args.hang_after_s is not None:  # tests of the harness: freeze or kill the emulator mid-run
        sig = signal.SIGKILL if args.crash else signal.SIGSTOP
        hang = threading.Timer(args.hang_after_s, lambda: qemu.poll() is None and
                               os.kill(qemu.pid, sig))
        hang.start()
    try:
        # restore_signals=False: the simulator inherits SIGPIPE ignored, so a link closed under it
        # (the emulator died) is a write error it reports, not a silent death by SIGPIPE
        sim = subprocess.run(cmd, capture_output=True, text=True, timeout=backstop,
                             restore_signals=False)
        rc, err = sim.returncode, (sim.stderr + sim.stdout).strip()
        if rc < 0:
            err += f" (topspin-sim ended by signal {-rc})"
    except subprocess.TimeoutExpired:
        rc, err = -1, f"topspin-sim did not finish within {backstop:.0f} s (killed)"
    wall = time.monotonic() - t1
    if hang is not None:
        hang.cancel()
    grace = QEMU_GRACE_S if rc == 0 else 1  # after a failed run the target may wait forever
    try:
        qout, _ = qemu.communicate(timeout=grace)
    except subprocess.TimeoutExpired:
        os.kill(qemu.pid, signal.SIGCONT)
        qemu.kill()
        qout, _ = qemu.communicate()
        qout += f"\n(target did not exit within {grace} s after the run: killed)"
    link = {"link": args.link}
    if relay is not None:
        relay.stop = True
        relay.join(timeout=5)
        link.update({"bytes_to_target": relay.bytes_in, "bytes_from_target": relay.bytes_out,
                     "chunks_to_target": relay.chunks_in, "chunks_from_target": relay.chunks_out})
    shutil.rmtree(tmp, ignore_errors=True)
    return rc, err, qemu.returncode, qout, wall, link


def sim_args(args):
    a = []
    if args.duration:
        a += ["--duration", str(args.duration)]
    for s in args.set:
        a += ["--set", s]
    if args.fields_every:
        a += ["--bus-fields-every", str(args.fields_every)]
    return a


def run_sil(build, scenario, args, out):
    cmd = [str(build / "host" / "bin" / "topspin-sim"), str(scenario), "--out", str(out), "--quiet",
           "--bus", "loop"] + sim_args(args)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    return p.returncode, (p.stderr + p.stdout).strip()


def rate_groups(tasks, group_lines, frames, frame_mean):
    """Per rate group (the tasks of one divisor), measured on the target: frames in which any of
    its tasks ran, mean and worst instructions of the whole group in such a frame."""
    groups = {}
    for v in group_lines:
        p = [int(x) for x in v.split(",")]
        if len(p) != 4:
            continue
        d = p[0]
        groups[str(d)] = {"rate_hz": round(1.0 / (FRAME_S * d), 6),
                          "tasks": [t["name"] for t in tasks if t["divisor"] == d],
                          "frames": p[1], "instr_mean": p[2], "instr_max": p[3]}
    task_per_frame = sum(t["instr_mean"] * t["runs"] for t in tasks) / frames if frames else 0
    return (dict(sorted(groups.items(), key=lambda kv_: int(kv_[0]))),
            round(frame_mean - task_per_frame) if frames else -1)


def target_state(console, q_rc):
    if q_rc is None:
        return ""
    if q_rc < 0:
        return f"; the emulator was killed by signal {-q_rc}"
    if "FAULT" in console:
        return f"; the target crashed (fault handler, exit status {q_rc})"
    return f"; the target exited with status {q_rc}"


def fail_early(out, msg, console, q_rc):
    msg += target_state(console, q_rc)
    print(f"pil: FAIL: {msg}")
    print(f"pil: target console (exit status {q_rc}):\n{console.strip()[-2000:]}")
    (out / "summary.json").write_text(json.dumps({"pil.error": msg}, indent=1) + "\n")
    print("pil: 0 passed, 1 failed")
    return 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("scenario")
    ap.add_argument("--duration", type=float, default=0)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--elf")
    ap.add_argument("--out")
    ap.add_argument("--bench")
    ap.add_argument("--log", action="store_true", help="candump log of the PIL bus traffic")
    ap.add_argument("--timeout-ms", type=int, default=5000)
    ap.add_argument("--fields-every", type=int, default=0)
    ap.add_argument("--bench-prefix", default="pil.", help="key prefix of the --bench file")
    ap.add_argument("--hang-after-s", type=float, help=argparse.SUPPRESS)
    ap.add_argument("--crash", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--link", choices=("shlink", "uart"), default="uart",
                    help="uart: SLCAN on UART0 (default); shlink: SLCAN through semihosting FIFOs")
    a = ap.parse_args()
    build = Path(a.build)
    out = Path(a.out) if a.out else build / "pil"
    shutil.rmtree(out / "pil", ignore_errors=True)
    shutil.rmtree(out / "sil", ignore_errors=True)
    (out / "pil").mkdir(parents=True, exist_ok=True)
    (out / "sil").mkdir(parents=True, exist_ok=True)
    # SIL first: it also tells which application the scenario runs (fsw.app and its default)
    s_rc, s_err = run_sil(build, a.scenario, a, out / "sil")
    if s_rc != 0:
        return fail_early(out, f"SIL run (--bus loop) failed: {s_err[-1500:]}", "", None)
    ss = json.loads((out / "sil" / "summary.json").read_text())
    app = ss.get("fsw.app") or scenario_app(a.scenario, a.set)
    elf = Path(a.elf) if a.elf else build / "cortex-m7" / f"pil-{app}.elf"
    if not elf.exists():
        return fail_early(out, f"no PIL image {elf} for fsw.app '{app}' (mk/pil.mk PIL_APPS)", "", None)

    rc, err, q_rc, q_out, wall, link = run_pil(build, elf, a.scenario, a, out / "pil",
                                               out / "pil" / "can.log" if a.log else None)
    (out / "target.log").write_text(q_out)
    if rc != 0:
        return fail_early(out, f"target on mps2-an500 did not complete the run: {err[-1500:]}", q_out, q_rc)
    t, task_lines, group_lines = kv(q_out)
    tasks = parse_tasks(task_lines)
    sp = json.loads((out / "pil" / "summary.json").read_text())

    cmp = {}
    for name, skip in (("fsw.csv", ()), ("truth.csv", ()), ("bus.csv", ("instr",))):
        cmp[name] = compare_csv(out / "pil" / name, out / "sil" / name, skip)
    side, s_worst, s_n, s_first = compare_summary(sp, ss)
    worst = max([c[0] for c in cmp.values()] + [s_worst])
    n_vals = sum(c[2] for c in cmp.values()) + s_n
    differ = sum(c[1] if c[1] >= 0 else c[2] + 1 for c in cmp.values()) + sum(
        1 for e in side.values() if "rel_dev" in e and e["rel_dev"] != 0.0)
    first = next((c[3] for c in cmp.values() if c[3]), s_first)

    text, data, bss = sizes(elf)
    frames = int(sp.get("bus.frames", 0))
    mean, mx = int(t.get("pil.frame_instr_mean", -1)), int(t.get("pil.frame_instr_max", -1))
    stack = int(t.get("pil.stack_bytes", -1))
    sim_s = frames * FRAME_S
    speed = sim_s / wall if wall > 0 else 0.0
    groups, exec_overhead = rate_groups(tasks, group_lines, int(t.get("pil.frames", 0)), mean)
    metric_keys = [k for k in side if "rel_dev" in side[k] and k not in ("fsw.app", "seed")]
    summary = {
        "pil.max_rel_dev": worst if worst != math.inf else None,
        "pil.frame_instr_mean": mean,
        "pil.frame_instr_max": mx,
        "pil.stack_bytes": stack,
        "pil.speed_x_realtime": round(speed, 2),
        "pil.scenario": str(a.scenario),
        "pil.app": app,
        "pil.image": str(elf),
        "pil.duration_s": sim_s,
        "pil.frames": frames,
        "pil.wall_s": round(wall, 3),
        "pil.link": link,
        "pil.values_compared": n_vals,
        "pil.values_differing": differ,
        "pil.bit_identical": differ == 0 and n_vals > 0,
        "pil.first_difference": first,
        "pil.text_bytes": text,
        "pil.data_bytes": data,
        "pil.bss_bytes": bss,
        "pil.data_bss_bytes": data + bss,
        "pil.instr_by_rate_group": groups,
        "pil.instr_by_task": tasks,
        "pil.exec_overhead_instr_mean": exec_overhead,
        "pil.bus_instr_mean": sp.get("bus.instr_mean"),
        "pil.bus_instr_max": sp.get("bus.instr_max"),
        "pil.target": {k: t[k] for k in sorted(t)},
        "pil.budgets": BUDGET,
        "pil.compare": {k: {"max_rel_dev": v[0] if v[0] != math.inf else None, "differing": v[1],
                            "compared": v[2]} for k, v in cmp.items()},
        "pil.metrics": {k: side[k] for k in metric_keys},
        "pil.transport": {k: side[k] for k in side if k not in metric_keys},
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    c_f, c_t = cmp["fsw.csv"], cmp["truth.csv"]
    checks = [
        ("target exited cleanly at END", q_rc == 0 and "FAULT" not in q_out),
        (f"target ran the scenario's application ({app})", t.get("pil.app") == app),
        ("target stepped every frame", frames > 0 and t.get("pil.frames") == str(frames)),
        ("no step / decode / sequence / SLCAN errors on the target",
         all(t.get(k) == "0" for k in ("pil.step_errors", "pil.decode_errors", "pil.seq_errors",
                                        "pil.slcan_errors", "pil.missing_sensor_frames"))),
        ("no bus timeouts, telemetry packets intact",
         sp.get("bus.timeouts") == 0 and sp.get("bus.tm_bad") == 0),
        (f"fsw.csv PIL == SIL: max rel dev {c_f[0]:.3g} over {c_f[2]} values", c_f[0] <= REL_TOL and c_f[2] > 0),
        (f"truth.csv PIL == SIL: max rel dev {c_t[0]:.3g} over {c_t[2]} values", c_t[0] <= REL_TOL and c_t[2] > 0),
        (f"bus.csv frames, times, statuses identical ({cmp['bus.csv'][2]} values)",
         cmp["bus.csv"][0] == 0.0 and cmp["bus.csv"][2] > 0),
        (f"summary metrics PIL == SIL: max rel dev {s_worst:.3g} over {s_n} keys", s_worst <= REL_TOL and s_n > 0),
        # the downlink carries the telemetry fields as f64: where fsw.csv differs in the last bit
        # (newlib vs glibc libm, within REL_TOL above) the CRC-32 differs too; bit-identical
        # fields must give the identical stream
        ("telemetry stream identical (CRC-32)" if c_f[0] == 0.0 else
         f"telemetry stream: CRC-32 differs only through the {c_f[1]} fsw.csv values within {REL_TOL:g}",
         sp.get("bus.tm_crc32") == ss.get("bus.tm_crc32") or 0.0 < c_f[0] <= REL_TOL),
        (f".text {text} B <= {BUDGET['text']}", 0 < text <= BUDGET["text"]),
        (f".data+.bss {data + bss} B <= {BUDGET['data_bss']}", 0 < data + bss <= BUDGET["data_bss"]),
        (f"stack {stack} B <= {BUDGET['stack']}", 0 < stack <= BUDGET["stack"]),
        (f"frame instructions mean {mean} <= {BUDGET['instr_mean']}", 0 < mean <= BUDGET["instr_mean"]),
        (f"frame instructions max {mx} <= {BUDGET['instr_max']}", 0 < mx <= BUDGET["instr_max"]),
        ("per-task and per-rate-group instruction counts reported",
         len(tasks) > 0 and all(x["runs"] > 0 for x in tasks) and len(groups) > 0
         and {x["divisor"] for x in tasks} == {int(d) for d in groups}),
    ]
    ok = 0
    for name, good in checks:
        print(f"{'PASS' if good else 'FAIL'} {name}")
        ok += bool(good)
    summary["pil.checks"] = {name: bool(good) for name, good in checks}
    summary["pil.checks_failed"] = len(checks) - ok
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    if first:
        print(f"pil: first difference: {first}")
    print(f"pil: {app} ({a.scenario}, {sim_s:g} s) on mps2-an500: {wall:.2f} s = {speed:.1f}x real "
          f"time; bit-identical to SIL: {summary['pil.bit_identical']}; summary {out / 'summary.json'}")
    if a.bench:
        keys = ("pil.max_rel_dev", "pil.frame_instr_mean", "pil.frame_instr_max", "pil.stack_bytes",
                "pil.speed_x_realtime", "pil.text_bytes", "pil.data_bss_bytes", "pil.frames",
                "pil.wall_s", "pil.exec_overhead_instr_mean")
        b = {k: summary[k] for k in keys}
        b["pil.bit_identical"] = int(summary["pil.bit_identical"])
        b["pil.checks_failed"] = len(checks) - ok
        for d, g in groups.items():
            b[f"pil.group{d}_instr_mean"] = g["instr_mean"]
            b[f"pil.group{d}_instr_max"] = g["instr_max"]
        b = {a.bench_prefix + k[len("pil."):]: v for k, v in b.items()}
        Path(a.bench).parent.mkdir(parents=True, exist_ok=True)
        Path(a.bench).write_text(json.dumps(b, indent=1) + "\n")
    print(f"pil: {ok} passed, {len(checks) - ok} failed")
    return 0 if ok == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
