#!/usr/bin/env python3
"""SocketCAN system test (make test-can): boot Debian's kernel in qemu-system-x86_64 (TCG) with
the initramfs of vm/init, which runs topspin-fsw and topspin-busdrv over vcan0 and the same
scenario over the in-process loopback; check the console report and compare the vcan run with
both the guest's and the host's loopback runs (identical digests expected).
Usage: can_vm.py BUILD_DIR [FRAMES]. Prints 'test-can: N passed, N failed'."""
import subprocess
import sys
import time
from pathlib import Path

TIMEOUT_S = 120


def boot(vm, frames):
    cmd = ["qemu-system-x86_64", "-accel", "tcg", "-bios", "/usr/share/qemu/qboot.rom", "-m", "256",
           "-nographic", "-nodefaults", "-no-reboot", "-monitor", "none", "-serial", "stdio",
           "-device", "isa-debug-exit,iobase=0xf4,iosize=0x04",
           "-kernel", str(vm / "vmlinux"), "-initrd", str(vm / "initrd.cpio.gz"),
           "-append", f"console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init mitigations=off "
                      f"topspin.frames={frames}"]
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
            kv[f"{parts[1]}:{k}"] = v
    return kv


def main(build, frames):
    build = Path(build)
    t0 = time.monotonic()
    rc, out = boot(build / "vm", frames)
    wall = time.monotonic() - t0
    (build / "vm" / "console.log").write_text(out)
    host = subprocess.run([str(build / "host" / "bin" / "topspin-busdrv"), "--loopback", "--frames",
                           str(frames)], capture_output=True, text=True, timeout=60).stdout
    hk = dict(l.split("=", 1) for l in host.splitlines() if "=" in l)
    kv = report(out)
    checks = [
        ("VM ended by itself with a pass status", rc == 1),  # isa-debug-exit: (0 << 1) | 1
        ("vcan0 created, modules loaded", "insmod failed" not in out and "vcan0 failed" not in out),
        ("driver over vcan0 ran all frames", kv.get("vcan:frames") == str(frames)),
        ("flight process stepped every frame", kv.get("fsw:fsw.steps") == str(frames)),
        ("no decode errors or missing sensor frames",
         kv.get("fsw:fsw.decode_errors") == "0" and kv.get("fsw:fsw.missing_sensor_frames") == "0"
         and kv.get("vcan:decode_errors") == "0"),
        ("telecommands accepted over vcan0", kv.get("fsw:fsw.tc_accepted") == "2"),
        ("telemetry packets all good", kv.get("vcan:tm_bad") == "0" and int(kv.get("vcan:tm_packets", 0)) > 0),
        ("no receive timeouts on the driver side", kv.get("vcan:timeouts") == "0"),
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
    print(f"can-vm: boot to verdict {wall:.2f} s (guest uptime {kv.get('uptime', '?')} s), "
          f"frames {frames}, vcan run_crc32 {kv.get('vcan:run_crc32')} host {hk.get('run_crc32')}, "
          f"speed over vcan {kv.get('vcan:speed_x_realtime', '?')}x real time")
    if rc is None:
        print(f"FAIL: VM did not finish within {TIMEOUT_S} s (killed); console in {build}/vm/console.log")
    if ok != len(checks):
        print(out[-3000:])
    print(f"test-can: {ok} passed, {len(checks) - ok} failed")
    return 0 if ok == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 100))
