#!/usr/bin/env python3
"""SocketCAN system test (make test-can): boot Debian's kernel in qemu-system-x86_64 (TCG) with
the initramfs of vm/init. In the guest:
  1. topspin-fsw --can vcan0 --app APP and topspin-sim SCENARIO --bus can:vcan0 (a short closed-loop
     scenario), with CAN error frames injected on vcan0 (vm/errinj.c), then the same scenario with
     --bus loop; the two output directories come back through the console (base64 tar);
  2. topspin-busdrv against topspin-fsw over vcan0 (telecommands), also with error frames, and
     the same run over the in-process loopback.
On the host: topspin-sim SCENARIO --bus loop and topspin-busdrv --loopback. Checks that every
run completed, the error frames were counted by both ends, and the vcan run equals the guest's
and the host's loopback runs (fsw.csv, truth.csv, bus.csv, summary.json without its timing keys).
Usage: can_vm.py BUILD_DIR [FRAMES] [--scenario INI] [--duration S].
Prints 'test-can: N passed, N failed'."""
import argparse
import base64
import configparser
import io
import json
import shutil
import subprocess
import sys
import tarfile
import time
from pathlib import Path

TIMEOUT_S = 120
N_ERR = 25  # error frames injected per vcan run
# summary.json keys that may differ between equal runs: wall/CPU time, the scenario's path
# (/scen/... in the guest), and what belongs to the transport rather than the run: its name,
# its frame counters (can.*: error frames only on vcan) and the in-process node's counters
# (bus.node_*: loop only)
VOLATILE = ("run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall",
            "bus.transport", "scenario")
VOLATILE_PREFIX = ("can.", "bus.node_")
COMPARED = ("fsw.csv", "truth.csv", "sensors.csv", "bus.csv")


def boot(vm, cmdline):
    cmd = ["qemu-system-x86_64", "-accel", "tcg", "-bios", "/usr/share/qemu/qboot.rom", "-m", "256",
           "-nographic", "-nodefaults", "-no-reboot", "-monitor", "none", "-serial", "stdio",
           "-device", "isa-debug-exit,iobase=0xf4,iosize=0x04",
           "-kernel", str(vm / "vmlinux"), "-initrd", str(vm / "initrd.cpio.gz"),
           "-append", "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init mitigations=off "
                      + cmdline]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, out
    return p.returncode, p.stdout


def report(text):
    kv = {}
    for line in text.splitlines():
        parts = line.strip().split(" ", 2)
        if len(parts) == 2 and parts[0] == "CANVM" and "=" in parts[1]:
            k, v = parts[1].split("=", 1)
            kv[k] = v
        elif len(parts) == 3 and parts[0] == "CANVM" and "=" in parts[2]:
            k, v = parts[2].split("=", 1)
            kv[f"{parts[1]}:{k.removeprefix('topspin-sim: ').strip()}"] = v.strip()
    return kv


def extract_tar(text, dest):
    """The guest's output directories, sent as base64 between CANVM-TAR-BEGIN / -END."""
    lines = [l.strip() for l in text.splitlines()]
    if "CANVM-TAR-BEGIN" not in lines or "CANVM-TAR-END" not in lines:
        return False
    a, b = lines.index("CANVM-TAR-BEGIN"), lines.index("CANVM-TAR-END")
    blob = "".join(lines[a + 1:b])
    shutil.rmtree(dest, ignore_errors=True)
    dest.mkdir(parents=True)
    try:
        data = base64.b64decode(blob)
        with tarfile.open(fileobj=io.BytesIO(data), mode="r:gz") as t:
            t.extractall(dest, filter="data")
    except Exception as e:  # truncated console output
        print(f"cannot unpack the guest's outputs ({len(blob)} base64 chars): {e}")
        return False
    return True


def summary(d):
    try:
        s = json.loads((d / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    return {k: v for k, v in s.items() if k not in VOLATILE and not k.startswith(VOLATILE_PREFIX)}


def raw_summary(d):
    try:
        return json.loads((d / "summary.json").read_text())
    except (OSError, ValueError):
        return {}


def same_run(a, b):
    """'' when directories a and b hold the same run, else what differs."""
    diff = []
    for f in COMPARED:
        fa, fb = a / f, b / f
        if not fa.exists() or not fb.exists():
            diff.append(f"{f} missing")
        elif fa.read_bytes() != fb.read_bytes():
            la, lb = fa.read_text().splitlines(), fb.read_text().splitlines()
            first = next((i for i in range(min(len(la), len(lb))) if la[i] != lb[i]), None)
            diff.append(f"{f} differs ({len(la)} vs {len(lb)} lines, first at line {first})")
    sa, sb = summary(a), summary(b)
    if sa is None or sb is None:
        diff.append("summary.json missing")
    elif sa != sb:
        keys = sorted(k for k in set(sa) | set(sb) if sa.get(k) != sb.get(k))
        diff.append("summary.json differs: " + ", ".join(f"{k}={sa.get(k)!r}/{sb.get(k)!r}" for k in keys))
    return "; ".join(diff)


def sim_has_bus(sim):
    p = subprocess.run([str(sim)], capture_output=True, text=True, timeout=30)
    return "--bus" in p.stderr + p.stdout


def coil_commanded(d):
    """The flight side commanded an actuator during the run (the loop is really closed)."""
    try:
        rows = (d / "fsw.csv").read_text().splitlines()
    except OSError:
        return False
    head = rows[0].split(",")
    cols = [i for i, h in enumerate(head) if h.startswith("act.coil") and h.endswith("_on")]
    return any(float(r.split(",")[i]) != 0 for r in rows[1:] for i in cols)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("frames", type=int, nargs="?", default=50)
    ap.add_argument("--scenario", default="sim/scenarios/scd2-spinup.ini")
    ap.add_argument("--duration", type=float, default=30)
    o = ap.parse_args()
    build, frames = Path(o.build), o.frames
    vm = build / "vm"
    scen = Path(o.scenario)
    ini = configparser.ConfigParser(inline_comment_prefixes=(";", "#"), strict=False)
    ini.read_string(scen.read_text())
    app = ini.get("fsw", "app", fallback="demo")
    n_params = len([k for k in ini["fsw"] if k != "app"]) if ini.has_section("fsw") else 0
    sim = build / "host" / "bin" / "topspin-sim"
    want_sim = sim_has_bus(sim)
    sim_frames = int(round(o.duration * 10))
    cmdline = (f"topspin.frames={frames} topspin.errors={N_ERR} topspin.scenario={scen.name} "
               f"topspin.app={app} topspin.duration={o.duration:g}")

    t0 = time.monotonic()
    rc, out = boot(vm, cmdline)
    wall = time.monotonic() - t0
    (vm / "console.log").write_text(out)
    kv = report(out)

    host = subprocess.run([str(build / "host" / "bin" / "topspin-busdrv"), "--loopback", "--frames",
                           str(frames)], capture_output=True, text=True, timeout=60).stdout
    hk = dict(l.split("=", 1) for l in host.splitlines() if "=" in l)

    checks = [
        ("VM ended by itself with a pass status", rc == 1),  # isa-debug-exit: (0 << 1) | 1
        ("vcan0 created, modules loaded", "insmod failed" not in out and "vcan0 failed" not in out),
    ]
    sim_line = "topspin-sim --bus: not on this build (busdrv only)"
    if want_sim or kv.get("sim.mode") == "bus":
        guest = vm / "guest"
        have_tar = extract_tar(out, guest)
        hloop = vm / "host-loop"
        shutil.rmtree(hloop, ignore_errors=True)
        hp = subprocess.run([str(sim), str(scen), "--duration", f"{o.duration:g}", "--set",
                             "sim.output_interval_s=0.1", "--bus", "loop", "--out", str(hloop)],
                            capture_output=True, text=True, timeout=120)
        sv = summary(guest / "vcan") if have_tar else None
        n_err = kv.get("serr:errinj.sent")
        d_gl = same_run(guest / "vcan", guest / "loop") if have_tar else "no guest outputs"
        d_hl = same_run(guest / "vcan", hloop) if have_tar else "no guest outputs"
        rs = raw_summary(guest / "vcan") if have_tar else {}
        sim_err = None if rs.get("can.error_frames") is None else str(int(rs["can.error_frames"]))
        sim_drop = None if rs.get("can.dropped") is None else str(int(rs["can.dropped"]))
        n_ovf = kv.get("serr:errinj.overflow")
        checks += [
            ("guest ran topspin-sim --bus", kv.get("sim.mode") == "bus"),
            ("topspin-sim over vcan0, flight process and loop run exited 0",
             kv.get("svcan.rc") == "0" and kv.get("sfsw.rc") == "0" and kv.get("sloop.rc") == "0"),
            (f"flight process stepped every frame ({sim_frames}+), no decode errors / missing sensors",
             sv is not None and (sv.get("bus.frames") or 0) >= sim_frames
             and kv.get("sfsw:fsw.steps") == str(sv.get("bus.frames"))
             and kv.get("sfsw:fsw.decode_errors") == "0"
             and kv.get("sfsw:fsw.missing_sensor_frames") == "0"
             and kv.get("sfsw:fsw.step_errors") == "0"),
            (f"run configuration over vcan0: PARAMS received ({n_params} [fsw] parameters)",
             kv.get("sfsw:fsw.params_received") == "1" and kv.get("sfsw:fsw.params_n") == str(n_params)
             and kv.get("sfsw:fsw.config_status") == "0"),
            ("flight process running another app: refused, topspin-sim stops (3), fsw ends (1)",
             kv.get("rsim.rc") == "3" and kv.get("rsim.refused") == "1" and kv.get("rfsw.rc") == "1"
             and kv.get("rfsw:fsw.steps") == "0"),
            ("bus summary: no timeouts, no bad telemetry, no decode errors",
             sv is not None and sv.get("bus.timeouts") == 0 and sv.get("bus.tm_bad") == 0
             and sv.get("bus.decode_errors") == 0),
            ("closed loop: the flight side commanded the coils", have_tar and coil_commanded(guest / "vcan")),
            (f"{N_ERR} error frames injected, counted by topspin-fsw and topspin-sim (can.error_frames)",
             n_err == str(N_ERR) and kv.get("sfsw:can.error_frames") == n_err
             and sim_err == n_err),
            (f"RX overflow error frames ({n_ovf}) counted as frames lost (can.dropped) by both ends",
             n_ovf is not None and int(n_ovf) > 0 and kv.get("sfsw:can.dropped") == n_ovf
             and sim_drop == n_ovf),
            ("vcan run == loop run in the guest (fsw/truth/sensors/bus.csv, summary.json)", d_gl == ""),
            ("vcan run == topspin-sim --bus loop on the host", hp.returncode == 0 and d_hl == ""),
        ]
        sim_line = (f"topspin-sim {scen.name} {o.duration:g} s ({sv.get('bus.frames') if sv else '?'} frames) over vcan0: "
                    f"{kv.get('svcan.wall_s', '?')} s in the guest, tm_crc32 "
                    f"{sv.get('bus.tm_crc32') if sv else '?'}, error frames fsw "
                    f"{kv.get('sfsw:can.error_frames')} sim {sim_err}")
        for name, d in (("guest loop", d_gl), ("host loop", d_hl)):
            if d:
                print(f"vcan vs {name}: {d}")
        if hp.returncode != 0:
            print(hp.stderr[-2000:])

    checks += [
        ("missing interface: topspin-fsw --can can9 says 'No such device', exit 1",
         kv.get("nodev.rc") == "1" and kv.get("nodev.msg") == "1"),
        ("driver over vcan0 ran all frames", kv.get("vcan:frames") == str(frames)),
        ("flight process stepped every frame", kv.get("fsw:fsw.steps") == str(frames)),
        ("no decode errors or missing sensor frames",
         kv.get("fsw:fsw.decode_errors") == "0" and kv.get("fsw:fsw.missing_sensor_frames") == "0"
         and kv.get("vcan:decode_errors") == "0"),
        ("telecommands accepted over vcan0", kv.get("fsw:fsw.tc_accepted") == "2"),
        ("telemetry packets all good", kv.get("vcan:tm_bad") == "0" and int(kv.get("vcan:tm_packets", 0)) > 0),
        ("no receive timeouts on the driver side", kv.get("vcan:timeouts") == "0"),
        (f"{N_ERR} error frames counted by both ends (driver run), overflows as can.dropped",
         kv.get("err:errinj.sent") == str(N_ERR) and kv.get("fsw:can.error_frames") == str(N_ERR)
         and kv.get("vcan:can.error_frames") == str(N_ERR)
         and kv.get("fsw:can.dropped") == kv.get("err:errinj.overflow")
         and kv.get("vcan:can.dropped") == kv.get("err:errinj.overflow")),
        ("vcan run == loopback run in the guest", kv.get("vcan:run_crc32") is not None
         and kv.get("vcan:run_crc32") == kv.get("loop:run_crc32")
         and kv.get("vcan:tm_crc32") == kv.get("loop:tm_crc32")),
        ("vcan run == loopback run on the host", kv.get("vcan:run_crc32") == hk.get("run_crc32")
         and kv.get("vcan:w_final_radps") == hk.get("w_final_radps")),
    ]
    ok = 0
    for name, good in checks:
        print(f"{'PASS' if good else 'FAIL'} {name}")
        ok += bool(good)
    print(f"can-vm: boot to verdict {wall:.2f} s (guest uptime {kv.get('uptime', '?')} s); {sim_line}; "
          f"busdrv {frames} frames run_crc32 {kv.get('vcan:run_crc32')} host {hk.get('run_crc32')}, "
          f"speed over vcan {kv.get('vcan:speed_x_realtime', '?')}x real time")
    if rc is None:
        print(f"FAIL: VM did not finish within {TIMEOUT_S} s (killed); console in {vm}/console.log")
    if ok != len(checks):
        tail = [l for l in out.splitlines() if not l.startswith(("CANVM-TAR", "H4sI")) and len(l) != 76]
        print("\n".join(tail[-60:]))
    print(f"test-can: {ok} passed, {len(checks) - ok} failed")
    return 0 if ok == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
