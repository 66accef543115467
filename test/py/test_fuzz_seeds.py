"""Issue 20: the app_tc fuzz corpus is what tools/fuzz_seeds_app_tc.py makes of the scenarios and
of the committed inputs (every scenario's [fsw] configuration as a seed under its <module>.<key>
names; no input needs a rewrite), and its decoder reads an input the way the harness does."""
import struct
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "fuzz_seeds_app_tc.py"
sys.path.insert(0, str(ROOT / "tools"))
import fuzz_seeds_app_tc as seeds  # noqa: E402


def test_committed_corpus_is_up_to_date():
    r = subprocess.run([sys.executable, str(TOOL), "--check"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr


def test_every_application_with_a_scenario_has_a_seed_with_its_keys():
    apps = seeds.registry()
    corpus = ROOT / "test" / "fuzz" / "corpus" / "app_tc"
    seen = {}
    for f in corpus.glob("seed-*"):
        b = f.read_bytes()
        seen.setdefault(apps[b[0] % len(apps)], []).append(b)
    assert {"interball", "rosat", "scd", "ussp"} <= set(seen), sorted(seen)
    # the ROSAT seed carries its 27-character key whole (the harness read at most 24 before)
    assert any(b"rosat.unload_inhibit_shadow" in b for b in seen["rosat"])
    assert any(b"ggacs." in b for b in seen["ussp"])


def test_rewrite_renames_a_bare_key_of_the_picked_application_only():
    apps, names = seeds.registry(), seeds.renamed()

    def inp(app, key, mod):
        return bytes([apps.index(app), 1, (len(key) - 1) % mod]) + key + struct.pack("<d", 7.0) + b"\x03"

    new, k = seeds.rewrite(inp("rosat", b"Jzz", 24), apps, names, 16, 384, 24, 32)
    assert k == 1 and new == inp("rosat", b"rosat.Jzz", 32)
    new, k = seeds.rewrite(inp("interball", b"Jzz", 24), apps, names, 16, 384, 24, 32)
    assert k == 0 and new == inp("interball", b"Jzz", 32)  # not one of interball's renamed keys
    new, k = seeds.rewrite(inp("ussp", b"alt_km", 24), apps, names, 16, 384, 24, 32)
    assert k == 1 and b"ggacs.alt_km" in new
    # a 24-character key written for modulus 24 (length byte 23 + 24 k) keeps its length
    key = b"abcdefghijklmnopqrstuvwx"
    old = bytes([apps.index("demo"), 1, 23 + 24]) + key + struct.pack("<d", 1.0)
    new, _ = seeds.rewrite(old, apps, names, 16, 384, 24, 32)
    assert new[2] == 23 and new[3:27] == key
