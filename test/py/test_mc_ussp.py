"""tools/mc_ussp.py: percentiles against numpy, aggregation of run summaries, job lists."""
import json
import os
import sys
import types

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import mc_ussp  # noqa: E402


def test_percentile_matches_numpy():
    rng = np.random.default_rng(3)
    for n in (1, 2, 7, 100):
        xs = list(rng.exponential(10.0, n))
        for p in (0, 50, 95, 100):
            assert abs(mc_ussp.percentile(xs, p) - np.percentile(xs, p)) < 1e-12


def _summary(seed, unique, settle, dur=172800):
    return {"seed": seed, "duration_s": dur, "ggacs": {
        "unique": unique, "settle_time_h": settle, "alpha_max_deg": 5.0, "deploy_time_h": 4.0,
        "final_phase": 5 if unique else 4}}


def test_aggregate_counts_and_censoring(tmp_path):
    runs = [_summary(1, True, 10.0), _summary(2, True, 20.0), _summary(3, False, -1)]
    for r in runs:
        d = tmp_path / f"run_{r['seed']}"
        d.mkdir()
        (d / "summary.json").write_text(json.dumps(r))
    s = mc_ussp.aggregate(str(tmp_path), 3)
    assert s["runs"] == 3
    assert abs(s["unique_fraction"] - 2 / 3) < 1e-12
    assert s["not_unique_seeds"] == [3]
    assert s["not_settled"] == 1
    # the unsettled run counts with its full 48 h
    assert abs(s["settle_time_h_max"] - 48.0) < 1e-12
    assert abs(s["settle_time_h_p50"] - 20.0) < 1e-12


def test_jobs_are_independent_and_reproducible(tmp_path):
    a = types.SimpleNamespace(out=str(tmp_path), bin="topspin-ussp", scenario="s.ini", runs=5,
                              seed=100, set=["ecd.k_d_Nms=0.003"], duration=None)
    lines = mc_ussp.write_jobs(a)
    assert len(lines) == 5
    assert all(f"--seed {100 + i}" in l for i, l in enumerate(lines))
    assert all("--set ecd.k_d_Nms=0.003" in l for l in lines)
    slurm = (tmp_path / "slurm.sh").read_text()
    assert "#SBATCH --array=0-4" in slurm
    assert mc_ussp.write_jobs(a) == lines
