"""topspin-mc engines (issue 17) against real servers started here: a Dask scheduler with two
workers on loopback, and a single-node Slurm (munged + slurmctld + slurmd, root) on localhost.
Each campaign must give the same per-run summaries as the local engine (same seeds and draws)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
MC = BUILD / "host" / "bin" / "topspin-mc"
BIN = Path(sys.executable).parent
TIMING = ("run_time_s", "cpu_time_s", "sim.speed_x_realtime", "sim.speed_x_realtime_wall")
N = 6
sys.path.insert(0, str(ROOT / "tools"))
import mc_cluster  # noqa: E402

needs_sim = pytest.mark.skipif(not SIM.exists() or not MC.exists(),
                               reason="needs build/host/bin/topspin-sim and topspin-mc (make all)")


def campaign(out, engine, extra=(), env=None):
    args = [str(MC), str(ROOT / "sim/scenarios/interball-auroral.ini"), "--runs", str(N),
            "--out", str(out), "--seed", "100", "--duration", "700", "--dispersions",
            str(ROOT / "tools/mc/interball-auroral.disp.ini"), "--engine", engine] + list(extra)
    return subprocess.run(args, capture_output=True, text=True, timeout=300, env=env)


def summaries(out):
    res = []
    for i in range(N):
        st = json.loads((Path(out) / f"run_{i:05d}" / "status.json").read_text())
        assert st["status"] == "ok", st
        res.append({k: v for k, v in st["summary"].items() if k not in TIMING})
    return res


@pytest.fixture(scope="module")
def local_reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("mc_local")
    p = campaign(out, "local", ["--jobs", "1"])
    assert p.returncode == 0, p.stderr
    return summaries(out)


@needs_sim
def test_dask_scheduler_and_two_workers(tmp_path, local_reference):
    if not (BIN / "dask").exists():
        pytest.skip(f"no {BIN / 'dask'} (dask not installed in the venv: make deps)")
    cl = mc_cluster.DaskCluster(tmp_path / "dask")
    try:
        cl.add_workers(2)
        out = tmp_path / "mc"
        p = campaign(out, f"dask://{cl.address}")
        assert p.returncode == 0, p.stderr
        assert summaries(out) == local_reference
        rep = json.loads((out / "report.json").read_text())
        assert rep["engine"] == f"dask://{cl.address}" and rep["ok"] == N
        # both workers took tasks
        workers = {json.loads((out / f"run_{i:05d}/status.json").read_text())["worker"]
                   for i in range(N)}
        assert workers == {"w1", "w2"}, workers
    finally:
        cl.stop()


@needs_sim
def test_slurm_job_array(tmp_path, local_reference):
    why = mc_cluster.slurm_missing()
    if why:
        pytest.skip(f"Slurm test skipped: {why}")
    try:
        cl = mc_cluster.SlurmCluster()
    except mc_cluster.SlurmUnavailable as e:
        pytest.skip(f"slurmctld cannot start on this machine: {e}")
    try:
        out = tmp_path / "mc"
        p = campaign(out, "slurm", ["--chunk", "2"], env=cl.env)
        assert p.returncode == 0, p.stderr
        assert "submitted Slurm array job" in p.stderr
        script = (out / "slurm/array.sh").read_text()
        assert "#SBATCH --array=0-2" in script  # 6 runs, 2 per task
        assert summaries(out) == local_reference
        # every run went through an array task: one output file per task
        assert len(list((out / "slurm").glob("task_*.err"))) == 3
    finally:
        cl.stop()
