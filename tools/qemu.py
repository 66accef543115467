"""Run Topspin flight images on QEMU Cortex-M boards (semihosting console and exit status).

Every run has a hard timeout (SIGKILL after the grace period: a QEMU blocked in semihosting
ignores SIGTERM) and reports a fault (exit status 1 from the fault handler) as a failure.
Images print key=value lines; parse_kv() turns them into a dict.
"""
import subprocess

MACHINES = {"cortex-m7": "mps2-an500", "cortex-m4f": "mps2-an386"}


class QemuError(RuntimeError):
    pass


def run_image(core, elf, timeout_s=60.0, icount=True, args=(), extra=()):
    """Run elf on the board of core; return (exit_status, stdout text)."""
    cmd = ["qemu-system-arm", "-M", MACHINES[core], "-nographic", "-monitor", "none",
           "-serial", "none",
           "-semihosting-config", "enable=on,target=native" + "".join(",arg=" + a for a in args)]
    if icount:
        cmd += ["-icount", "shift=0,align=off,sleep=off"]
    cmd += list(extra) + ["-kernel", str(elf)]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired as e:
        raise QemuError(f"{elf} on {MACHINES[core]}: no exit within {timeout_s:.0f} s (hung target killed)") from e
    out = p.stdout + p.stderr
    if "FAULT" in out:
        raise QemuError(f"{elf} on {MACHINES[core]}: target fault, exit status {p.returncode}\n{out}")
    return p.returncode, out


def parse_kv(text):
    kv = {}
    for line in text.splitlines():
        if "=" in line and " " not in line.strip():
            k, v = line.strip().split("=", 1)
            kv[k] = v
    return kv
