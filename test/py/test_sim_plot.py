"""tools/plot.py draws the standard plots of a short topspin-sim run (issue 3)."""
import os
import subprocess
import sys

BUILD = os.environ.get("TOPSPIN_BUILD", "build")


def test_plot_writes_the_standard_pngs(tmp_path):
    out = tmp_path / "run"
    subprocess.run([os.path.join(BUILD, "host", "bin", "topspin-sim"), "sim/scenarios/leo_spinner.ini",
                    "--out", str(out), "--duration", "120", "--quiet"], check=True, timeout=120)
    subprocess.run([sys.executable, "tools/plot.py", str(out)], check=True, timeout=120)
    for name in ("attitude.png", "rates.png", "coils.png", "sun.png"):
        p = out / name
        assert p.exists() and p.stat().st_size > 5000, name
