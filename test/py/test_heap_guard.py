"""The heap guard must really fail a suite: a program whose statically linked code calls malloc,
linked the way the flight unit tests are, aborts with the guard's message."""
import os
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_heap_call_aborts():
    with tempfile.TemporaryDirectory() as d:
        src = Path(d) / "uses_heap.c"
        src.write_text("#include <stdlib.h>\nint main(void){ void *p = malloc(8); free(p); return 0; }\n")
        exe = Path(d) / "uses_heap"
        subprocess.run(["gcc", str(src), str(ROOT / "test/common/heap_guard.c"),
                        "-Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free", "-o", str(exe)],
                       check=True)
        p = subprocess.run([str(exe)], capture_output=True, text=True)
        assert p.returncode != 0
        assert "must not use the heap" in p.stderr


def test_flight_library_has_no_heap_references():
    lib = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "libtopspin.a"
    out = subprocess.run(["nm", "-u", str(lib)], capture_output=True, text=True, check=True).stdout
    undefined = {line.split()[-1] for line in out.splitlines() if line.strip().startswith("U")}
    assert not undefined & {"malloc", "calloc", "realloc", "free"}
