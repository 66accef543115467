#!/usr/bin/env python3
"""The app_tc fuzz corpus (test/fuzz/corpus/app_tc/), issue 20: <module>.<key> parameter keys.

1. Seeds from the scenarios: for every sim/scenarios/**/*.ini with an [fsw] section, one input
   seed-<scenario> holding its application (index in ts_app_registry, src/app/registry.c), its
   [fsw] keys and values as written there (the first TS_BUS_MAX_PARAMS; <module>.<key> names),
   three frames, its [uplink] telecommands (immediate, or time-tagged with the tag as an offset
   of 0.1 s units, clamped to the harness's +/-3276.7 s), three more frames. A scenario whose
   input equals an earlier one's is skipped. So the fuzzer starts from configurations the
   applications accept, under today's names.
2. The other inputs are decoded the way test/fuzz/fuzz_app_tc.c reads them (fuzz_common.c:
   application byte, parameter count, per parameter a length byte, the key and an f64; the rest,
   time and operations, copied unchanged). A bare key that the picked application renamed (the
   RENAMED table of src/app/param.c: rosat.* and refs.* are ROSAT's, ggacs.* USSP's) gets its new
   name; every key is re-encoded with the length byte = length - 1 for the harness's key-length
   modulus (FZ_APP_TC_KEY_MOD, fuzz_common.h). A libFuzzer-named input (40 hex digits) is renamed
   to the SHA-1 of its new content; named inputs (crash-*) keep their name.

    python3 tools/fuzz_seeds_app_tc.py [--from-mod 24] [--check] [CORPUS_DIR]

--from-mod: the key-length modulus the existing inputs were written for (24 before issue 20;
default the current one, so a second run changes nothing). --check: write nothing, exit 1 if
anything would change (test_fuzz_seeds.py). Prints what it did.
"""
import argparse
import configparser
import hashlib
import re
import struct
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def c_int(path, name):
    m = re.search(r"#define\s+" + name + r"\s+(\d+)", (ROOT / path).read_text())
    if not m:
        sys.exit(f"fuzz_seeds_app_tc: {name} not found in {path}")
    return int(m.group(1))


def registry():
    """Application names in ts_app_registry order (src/app/registry.c)."""
    txt = (ROOT / "src/app/registry.c").read_text()
    body = txt[txt.index("ts_app_registry[] = {"):]
    return re.findall(r"&ts_app_(\w+)_ops", body[: body.index("};")])


def renamed():
    """{app: {old: new}} from the RENAMED table of src/app/param.c."""
    txt = (ROOT / "src/app/param.c").read_text()
    table = txt[txt.index("RENAMED[] = {"):]
    owner = {"rosat": "rosat", "refs": "rosat", "ggacs": "ussp"}
    out = {}
    for new in re.findall(r'"([^"]+)"', table[: table.index("};")]):
        mod, old = new.split(".", 1)
        out.setdefault(owner[mod], {})[old] = new
    return out


class Reader:
    def __init__(self, b):
        self.b, self.k = b, 0

    def u8(self):  # past the end every read is 0 (fz_u8)
        v = self.b[self.k] if self.k < len(self.b) else 0
        self.k += 1
        return v

    def raw(self, n):
        return bytes(self.u8() for _ in range(n))


def rewrite(data, apps, names, max_params, text_cap, from_mod, to_mod):
    """Returns (new bytes, keys renamed)."""
    r = Reader(data)
    app_byte = r.u8()
    app = apps[app_byte % len(apps)]
    n_byte = r.u8()
    n = n_byte % (max_params + 1)
    params, used = [], 0
    for _ in range(n):
        klen = 1 + r.u8() % from_mod
        if used + klen + 1 > text_cap:
            break  # the harness stops here; the byte after this length byte is read next
        key = bytes(c if c else ord("x") for c in r.raw(klen)).decode("latin-1")
        params.append((key, r.raw(8)))
        used += klen + 1
    tail = data[r.k:] if r.k < len(data) else b""
    out, n_renamed, used = bytearray([app_byte, len(params)]), 0, 0
    for key, val in params:
        new = names.get(app, {}).get(key)
        if new is not None:
            key, n_renamed = new, n_renamed + 1
        kb = key.encode("latin-1")
        if not 1 <= len(kb) <= to_mod or used + len(kb) + 1 > text_cap:
            sys.exit(f"fuzz_seeds_app_tc: key {key!r} does not fit the harness (length 1..{to_mod}, "
                     f"{text_cap} bytes of keys)")
        used += len(kb) + 1
        out += bytes([len(kb) - 1]) + kb + val
    return bytes(out) + tail, n_renamed


def scenario_seed(ini, apps, max_params, text_cap, key_mod):
    """The seed of one scenario, or None (no [fsw] application)."""
    cp = configparser.ConfigParser(inline_comment_prefixes=(";", "#"), strict=False,
                                   interpolation=None)
    cp.optionxform = str
    cp.read(ini)
    if "fsw" not in cp or cp["fsw"].get("app") not in apps:
        return None
    fsw = dict(cp["fsw"])
    app = fsw.pop("app")
    params = list(fsw.items())[:max_params]
    out = bytearray([apps.index(app), len(params)])
    used = 0
    for key, val in params:
        kb = key.encode()
        used += len(kb) + 1
        if not 1 <= len(kb) <= key_mod or used > text_cap:
            sys.exit(f"fuzz_seeds_app_tc: {ini}: [fsw] {key} does not fit the harness")
        out += bytes([len(kb) - 1]) + kb + struct.pack("<d", float(val))
    out += struct.pack("<I", 0)  # t0 = the harness's epoch (2026-01-01T12:00 TT)
    frames = bytes([3, 0]) + struct.pack("<H", 100)  # a frame 100 ms later, no sensor frames
    out += frames * 3
    for _, line in (cp["uplink"].items() if "uplink" in cp else []):
        f = line.split()
        opcode, data = int(f[1], 0), b"" if len(f) < 3 or f[2] in ("-", "") or f[2][0] == "@" \
            else bytes.fromhex(f[2])
        tag = [x for x in f[2:] if x.startswith("@")]
        tc = bytes([224]) + struct.pack("<H", opcode) + bytes([len(data)]) + data
        if tag:
            off = max(-32768, min(32767, round(float(tag[0][1:]) * 10)))
            out += bytes([2]) + tc + struct.pack("<h", off)
        else:
            out += bytes([0]) + tc
    out += frames * 3
    return bytes(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("corpus", nargs="?", default=str(ROOT / "test/fuzz/corpus/app_tc"))
    to_mod = c_int("test/fuzz/fuzz_common.h", "FZ_APP_TC_KEY_MOD")
    ap.add_argument("--from-mod", type=int, default=to_mod)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    if not 1 <= a.from_mod <= 255:
        sys.exit("fuzz_seeds_app_tc: --from-mod must be 1..255")
    apps, names = registry(), renamed()
    max_params = c_int("include/topspin/bus.h", "TS_BUS_MAX_PARAMS")
    text_cap = c_int("include/topspin/bus.h", "TS_BUS_PARAMS_TEXT")
    corpus = Path(a.corpus)
    changed = keys = 0
    seeds, seen = {}, set()
    scen = ROOT / "sim" / "scenarios"  # the top-level scenarios first, then faults/
    for ini in sorted(scen.rglob("*.ini"), key=lambda p: (len(p.relative_to(scen).parts), p)):
        b = scenario_seed(ini, apps, max_params, text_cap, to_mod)
        if b is not None and b not in seen:
            seen.add(b)
            seeds[f"seed-{ini.stem}"] = b
    for name, b in seeds.items():
        f = corpus / name
        if f.exists() and f.read_bytes() == b:
            continue
        changed += 1
        if not a.check:
            f.write_bytes(b)
    for f in sorted(corpus.iterdir()):
        if f.name.startswith("seed-"):
            if f.name not in seeds:  # a scenario removed or now equal to another
                changed += 1
                if not a.check:
                    f.unlink()
            continue
        data = f.read_bytes()
        new, k = rewrite(data, apps, names, max_params, text_cap, a.from_mod, to_mod)
        keys += k
        if new == data:
            continue
        changed += 1
        if a.check:
            continue
        name = f.name if not re.fullmatch(r"[0-9a-f]{40}", f.name) else hashlib.sha1(new).hexdigest()
        f.unlink()
        (f.parent / name).write_bytes(new)
    print(f"fuzz_seeds_app_tc: {len(seeds)} scenario seeds, {changed} inputs "
          f"{'would change' if a.check else 'written or rewritten'}, {keys} bare keys renamed; "
          f"corpus {len(list(corpus.iterdir()))} inputs")
    return 1 if a.check and changed else 0


if __name__ == "__main__":
    sys.exit(main())
