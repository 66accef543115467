"""Throw-away local clusters for topspin-mc's engine tests and its benchmark (issue 17):
a Dask scheduler + N workers on loopback, and a single-node Slurm (munged, slurmctld, slurmd as
root, all state under one folder) on localhost. Recipes: ../shared/research/feasibility.md.
Every process is stopped by its own pid (process group for Dask, pid files for Slurm)."""
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path


def port_free(port):
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) != 0


def _wait_port(port, proc, deadline):
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            return False
        if not port_free(port):
            return True
        time.sleep(0.1)
    return False


class DaskCluster:
    """`dask scheduler` on 127.0.0.1:PORT (no dashboard) and `dask worker`s of one thread."""

    def __init__(self, workdir, ports=(18786, 18796, 18806), dask=None):
        self.dir = Path(workdir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.dask = dask or str(Path(sys.executable).parent / "dask")
        self.port = next((p for p in ports if port_free(p)), None)
        if self.port is None:
            raise RuntimeError(f"dask: ports {ports} all busy")
        self.address = f"127.0.0.1:{self.port}"
        self.log = open(self.dir / "dask.log", "a")
        self.procs = []
        self.workers = []
        self.procs.append(subprocess.Popen(
            [self.dask, "scheduler", "--host", "127.0.0.1", "--port", str(self.port),
             "--no-dashboard"], stdout=self.log, stderr=self.log, start_new_session=True))
        if not _wait_port(self.port, self.procs[0], time.monotonic() + 60):
            self.stop()
            raise RuntimeError("dask scheduler did not start: " +
                               (self.dir / "dask.log").read_text()[-2000:])

    def add_workers(self, n):
        for _ in range(n):
            name = f"w{len(self.workers) + 1}"
            p = subprocess.Popen(
                [self.dask, "worker", f"tcp://{self.address}", "--nthreads", "1", "--nworkers",
                 "1", "--name", name, "--no-dashboard", "--local-directory", str(self.dir / name)],
                stdout=self.log, stderr=self.log, start_new_session=True)
            self.procs.append(p)
            self.workers.append(p)
        from distributed import Client
        with Client(f"tcp://{self.address}", timeout=30) as c:
            c.wait_for_workers(len(self.workers), timeout=90)

    def stop(self):
        for p in self.procs[::-1]:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in self.procs[::-1]:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        self.procs = []
        self.log.close()


SLURM_CONF = """ClusterName=topspin
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={p1}
SlurmdPort={p2}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={r}/munge/munge.sock
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/run/slurmctld.pid
SlurmdPidFile={r}/run/slurmd.pid
SlurmctldLogFile={r}/log/slurmctld.log
SlurmdLogFile={r}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc={r}/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MailProg=/bin/true
MpiDefault=none
ReturnToService=2
MaxArraySize=100001
MaxJobCount=200000
MinJobAge=600
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={mem} State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
"""

SLURM_BINS = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo")


def slurm_missing():
    """None when a local Slurm can be started here, else the reason."""
    if os.geteuid() != 0:
        return "a local Slurm needs root (slurmd runs as root here)"
    for b in SLURM_BINS:
        if not shutil.which(b):
            return f"{b} is not installed (mk/mc.apt: slurm-wlm munge; make deps)"
    return None


class SlurmUnavailable(RuntimeError):
    """slurmctld cannot start on this machine (the message says why)."""


class SlurmCluster:
    """munged + slurmctld + slurmd under /tmp/topspin-mc-slurm-PID (short: munge socket path);
    `env` carries SLURM_CONF for sbatch/squeue."""

    def __init__(self, ports=(16817, 16827, 16837)):
        self.r = Path("/tmp") / f"topspin-mc-slurm-{os.getpid()}"
        shutil.rmtree(self.r, ignore_errors=True)
        for d in ("munge", "etc", "state", "spool", "log", "run"):
            (self.r / d).mkdir(parents=True)
        os.chmod(self.r, 0o755)
        os.chmod(self.r / "munge", 0o755)  # the socket folder must be o+x
        r = self.r
        subprocess.run(["mungekey", "-c", "-k", str(r / "munge/munge.key")], check=True,
                       capture_output=True, timeout=30)
        os.chmod(r / "munge/munge.key", 0o600)
        host = socket.gethostname().split(".")[0]
        with open("/proc/meminfo") as f:
            mem = int(f.read().split()[1]) // 1024 * 9 // 10
        p1 = next((p for p in ports if port_free(p) and port_free(p + 1)), None)
        if p1 is None:
            raise RuntimeError(f"slurm: ports {ports} (+1) all busy")
        self.conf = r / "etc/slurm.conf"
        self.conf.write_text(SLURM_CONF.format(host=host, p1=p1, p2=p1 + 1, r=r,
                                               cpus=os.cpu_count(), mem=mem))
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        try:
            subprocess.run(["munged", f"--key-file={r}/munge/munge.key",
                            f"--socket={r}/munge/munge.sock", f"--pid-file={r}/run/munged.pid",
                            f"--log-file={r}/log/munged.log", f"--seed-file={r}/run/munged.seed"],
                           check=True, capture_output=True, timeout=30)
            c = subprocess.run(["slurmctld", "-c", "-f", str(self.conf)], env=self.env,
                               capture_output=True, text=True, timeout=30)
            if c.returncode != 0:
                raise SlurmUnavailable(f"slurmctld exit {c.returncode}: {c.stderr.strip()}")
            subprocess.run(["slurmd", "-f", str(self.conf)], env=self.env, check=True,
                           capture_output=True, timeout=30)
            deadline = time.monotonic() + 60
            state = ""
            while time.monotonic() < deadline:
                q = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], env=self.env,
                                   capture_output=True, text=True, timeout=15)
                state = q.stdout.strip()
                if state == "idle":
                    break
                time.sleep(0.3)
            if state != "idle":
                log = r / "log/slurmctld.log"
                raise SlurmUnavailable(f"node state '{state}' after 60 s: " +
                                       (log.read_text()[-2000:] if log.exists() else ""))
        except BaseException:
            self.stop()
            raise

    def stop(self):
        pids = []
        for name in ("slurmd", "slurmctld", "munged"):
            try:
                pid = int((self.r / "run" / f"{name}.pid").read_text().split()[0])
                os.kill(pid, signal.SIGTERM)
                pids.append(pid)
            except (OSError, ValueError, IndexError):
                pass
        deadline = time.monotonic() + 15
        for pid in pids:
            while time.monotonic() < deadline:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.2)
            else:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
        shutil.rmtree(self.r, ignore_errors=True)
