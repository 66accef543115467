#!/usr/bin/env python3
"""Module rules of the flight code (ARCHITECTURE.md s1-2, issue 20), checked by `make lint`.

1. Layers hold in the code: a file includes only headers of its own layer or below.
     base < math < env < orbit < adcs < exec < app < bus < port
   (base: status, time, byte codec, CRCs, fixed limits; an algorithm in adcs/env/orbit includes
   nothing of the executive or of the application that composes it).
2. One name per module (issue 20): a header is named after its folder, and the folder, the
   header, the suite and the document share that name.
   - A module header include/topspin/X.h has its folder src/**/X/, its CUnit suite
     test/unit/test_X.c (or test_X_*.c) and its document docs/X.md (or the shared document named
     in DOC_OF, which must name X.h).
   - A part header include/topspin/A_B.h is part B of module A: A's folder src/**/A/ holds the
     part's source B.c, A_B.c or folder B/ (PART_SOURCE lists the documented exceptions); its
     suite is test_A_B.c (or test_A_B_*.c, test_B_A*.c, or module A's test_A.c); its document is
     A's. ROSAT: rosat_att.h <-> src/adcs/rosat/att.c <-> test_rosat_att.c <-> docs/rosat.md.
   - Every source folder (a folder of src/ holding .c files) is a module or a part: it has a
     header X.h or X_*.h, or, as part B of the module A above it, A_B.h (FOLDER_EXCEPTIONS).
   Application headers app_X.h are covered by test/unit/test_app.c, which runs every registered
   application; port headers by the target images (test/target/) and test_can_host.c.
3. Every exported symbol of the flight library carries its module prefix: ts_<header>_ for the
   header that declares it, or one of the documented vocabularies below (math types, the
   ephemeris, the executive, the bus frame set); every public typedef likewise.
4. The module contract (ARCHITECTURE.md s2, issue 20): every module step, a ts_X_step whose first
   parameter is a state (..._state_t *), is
     ts_X_step(ts_X_state_t *, const ts_X_config_t *, ts_time_us_t, const ts_X_input_t *,
               ts_X_output_t *)
   with ts_status_t ts_X_init(ts_X_state_t *, const ts_X_config_t *) and a ts_X_reset beside it
   (STEP_EXCEPTIONS lists the documented others). Applications keep the ts_app_ops_t contract.
Usage: lint_modules.py LIBTOPSPIN.a   (exit 1 with one line per finding)"""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
INC = ROOT / "include" / "topspin"
LAYERS = ["base", "math", "env", "orbit", "adcs", "exec", "app", "bus", "port"]
# header -> layer (a header not listed is a finding: add it here when you add a module)
HEADER_LAYER = {
    "base": "base", "codec": "base", "status": "base", "time": "base",
    "math": "math",
    "igrf": "env", "ephem": "env", "refs": "env",
    "orbit": "orbit",
    "exec": "exec", "pus": "exec", "pus_gen": "exec", "pus_services": "app",
    "app": "app",
    "bus": "bus",
    "port": "port", "port_host": "port", "port_shlink": "port", "port_uart": "port",
}
LAYER_BY_PREFIX = [("app_", "app"), ("rosat_", "adcs"), ("tos", "adcs"), ("ggacs", "adcs"),
                   ("spin", "adcs"), ("scd", "adcs")]
# folder of src/ -> layer
SRC_LAYER = {"base": "base", "math": "math", "env": "env", "orbit": "orbit", "adcs": "adcs",
             "exec": "exec", "pus": "exec", "app": "app", "bus": "bus", "port": "port"}
# rule 2: modules documented in a shared document (which must name the header) -> that document
DOC_OF = {
    "base": "DEVELOPING.md", "codec": "DEVELOPING.md", "status": "DEVELOPING.md",
    "time": "DEVELOPING.md", "math": "DEVELOPING.md", "exec": "DEVELOPING.md",
    "app": "DEVELOPING.md", "port": "DEVELOPING.md",  # the platform layers: the developer guide
    "igrf": "env.md", "ephem": "env.md",  # the environment models: one document
    "pus": "ground.md",  # the PUS services: the ground segment's document
}
# rule 2: part headers whose source is not B.c / A_B.c / B/ -> (source, why)
PART_SOURCE = {
    "pus_gen": ("src/pus/pus_table.c", "generated together by tools/tmtc (mk/ground.mk)"),
    "pus_services": ("src/pus/service.c", "the service layer; the file name is singular"),
}
# rule 2: source folders named otherwise than a module or part -> why
FOLDER_EXCEPTIONS = {
    "src/port/cortex-m": "the target port, named after the core; headers port.h, port_shlink.h, "
                         "port_uart.h (one per device)",
}
# rule 4: module steps of another shape -> why
STEP_EXCEPTIONS = {
    "ts_spincoil_maggyro_cross_step": "the magnetometer gyro's crossing-level entry: the state, "
    "config and output of ts_spincoil_maggyro_step, the crossings of one step as its input",
}
# documented exceptions to rule 1: (including file, included header) -> why
LAYER_EXCEPTIONS = {}  # none left (issue 20: spincoil.h no longer includes exec.h)
# rule 3 vocabularies: header -> allowed prefixes besides ts_<header>_
VOCABULARY = {
    "math": ["ts_v3_", "ts_m3_", "ts_quat_", "ts_dcm_", "ts_triad", "ts_wrap_", "ts_unwrap",
             "ts_parabola_", "ts_sincos_", "ts_cholesky_", "ts_qr_", "ts_lsq_"],
    "ephem": ["ts_sun_", "ts_moon_", "ts_ecliptic_", "ts_eclipse", "ts_gmst_", "ts_era_",
              "ts_dcm_", "ts_ecef_", "ts_geodetic_", "ts_obliquity_", "ts_precession_",
              "ts_earth_", "ts_shadow_"],
    "igrf": ["ts_igrf"],
    "codec": ["ts_put_", "ts_get_", "ts_crc"],
    "exec": ["ts_exec_", "ts_tm_", "ts_ttq_", "ts_tc_", "ts_task_", "ts_mode_"],
    "bus": ["ts_bus_", "ts_can_", "ts_seg_", "ts_slcan_", "ts_loop_", "ts_hex_"],
    "app": ["ts_app_", "ts_tm_field", "ts_sensors_t", "ts_actuators_t"],
    "status": ["ts_status"],
    "pus": ["ts_pus_"], "pus_gen": ["ts_pus_"], "pus_services": ["ts_pus_"],
    "time": ["ts_utc_t"],
    "port_host": ["ts_can_", "ts_canlog_", "ts_host_", "ts_socketcan_", "ts_slcan_"],
}


def header_layer(name):
    if name in HEADER_LAYER:
        return HEADER_LAYER[name]
    for prefix, layer in LAYER_BY_PREFIX:
        if name.startswith(prefix):
            return layer
    return None


# files whose layer is not their folder's: the PUS services attach applications (app layer)
FILE_LAYER = {"src/pus/service.c": "app", "src/pus/pus_params.c": "app"}


def file_layer(path):
    rel = path.relative_to(ROOT)
    if str(rel) in FILE_LAYER:
        return FILE_LAYER[str(rel)]
    if rel.parts[0] == "include":
        return header_layer(path.stem)
    return SRC_LAYER.get(rel.parts[1]) if rel.parts[0] == "src" else None


def check_layers(findings):
    files = sorted(INC.glob("*.h")) + sorted((ROOT / "src").rglob("*.[ch]"))
    for f in files:
        rel = str(f.relative_to(ROOT))
        own = file_layer(f)
        if own is None:
            findings.append(f"{rel}: no layer (add the header to tools/lint_modules.py)")
            continue
        for m in re.finditer(r'#include\s+"topspin/([a-z0-9_]+)\.h"', f.read_text()):
            inc = m.group(1)
            lay = header_layer(inc)
            if lay is None:
                findings.append(f"{rel}: includes topspin/{inc}.h, which has no layer")
            elif LAYERS.index(lay) > LAYERS.index(own) and (rel, lay) not in LAYER_EXCEPTIONS:
                findings.append(f"{rel} ({own} layer) includes topspin/{inc}.h ({lay} layer): "
                                f"layers go {' < '.join(LAYERS)}")


def folders(name):
    return [p for p in (ROOT / "src").rglob(name) if p.is_dir()]


def is_part(name):
    """A_B.h is a part of module A when src/**/A/ exists and no folder is named A_B."""
    return "_" in name and bool(folders(name.split("_", 1)[0])) and not folders(name)


def check_module_header(name, findings):
    h = f"include/topspin/{name}.h"
    if not folders(name):
        findings.append(f"{h}: no source folder src/**/{name}/ (a header is named after its "
                        "folder; a part A_B.h lives in module A's folder)")
    doc = DOC_OF.get(name, f"{name}.md")
    path = ROOT / "docs" / doc
    if not path.exists():
        findings.append(f"{h}: no document docs/{name}.md")
    elif doc != f"{name}.md" and f"{name}.h" not in path.read_text():
        findings.append(f"{h}: docs/{doc} (its document, DOC_OF) does not name {name}.h")


def check_part_header(name, findings):
    a, b = name.split("_", 1)
    h = f"include/topspin/{name}.h"
    if name in PART_SOURCE:
        if not (ROOT / PART_SOURCE[name][0]).exists():
            findings.append(f"{h}: its source {PART_SOURCE[name][0]} (PART_SOURCE) is missing")
        return
    for d in folders(a):
        if any(d.rglob(f"{b}.c")) or any(d.rglob(f"{name}.c")) or \
                any(p.is_dir() for p in d.rglob(b)):
            return
    findings.append(f"{h}: part {b} of module {a} has no source {b}.c, {name}.c or folder {b}/ "
                    f"in src/**/{a}/ (module_part.h <-> {a}/{b}.c <-> test_{name}.c)")


def has_suite(name):
    unit = ROOT / "test" / "unit"
    if (unit / f"test_{name}.c").exists() or any(unit.glob(f"test_{name}_*.c")):
        return True
    if "_" in name:  # a part of module A: its own suite, or A's
        a, b = name.split("_", 1)
        return any(unit.glob(f"test_{b}_{a}*.c")) or (unit / f"test_{a}.c").exists()
    return False


def check_folders(findings):
    """Every source folder is a module (X.h, X_*.h) or a part (A_B.h under module A)."""
    names = {h.stem for h in INC.glob("*.h")}
    for d in sorted({p.parent for p in (ROOT / "src").rglob("*.c")}):
        rel = str(d.relative_to(ROOT))
        x, a = d.name, d.parent.name
        if rel in FOLDER_EXCEPTIONS or x in names or any(n.startswith(x + "_") for n in names) \
                or f"{a}_{x}" in names:
            continue
        findings.append(f"{rel}/: no header include/topspin/{x}.h or {x}_*.h (or {a}_{x}.h as "
                        f"a part of {a}): a folder is a module and names its header")


def check_headers(findings):
    for h in sorted(INC.glob("*.h")):
        name = h.stem
        if is_part(name):
            check_part_header(name, findings)
        else:
            check_module_header(name, findings)
        layer = header_layer(name)
        if layer == "port" or name.startswith("app_"):
            continue  # covered by test/target images / test_app.c (docstring)
        if not has_suite(name):
            findings.append(f"include/topspin/{name}.h: no CUnit suite test/unit/test_{name}.c")
    check_folders(findings)


def declared_in():
    """identifier -> header stem, for functions and typedefs declared in the public headers."""
    out = {}
    for h in sorted(INC.glob("*.h")):
        text = re.sub(r"/\*.*?\*/", "", h.read_text(), flags=re.S)
        for m in re.finditer(r"\b(ts_[a-z0-9_]+)\s*\(", text):
            if not m.group(1).endswith("_t"):  # a return type before a function pointer
                out.setdefault(m.group(1), h.stem)
        for m in re.finditer(r"(?:\}|typedef[^;{}]*?)\s*\b(ts_[a-z0-9_]+_t)\s*;", text):
            out.setdefault(m.group(1), h.stem)
        for m in re.finditer(r"extern\s+const\s+[a-z0-9_ ]+?\*?\s*(?:const\s+)?\b(ts_[a-z0-9_]+)",
                             text):
            out.setdefault(m.group(1), h.stem)
    return out


def prefix_ok(sym, header):
    allowed = [f"ts_{header}_"] + VOCABULARY.get(header, [])
    if header.startswith("app_"):  # ts_app_<name>_ops, ts_<name>_app_init
        name = header[4:]
        allowed += [f"ts_app_{name}_", f"ts_{name}_app_", f"ts_{name}_"]
    if "_" in header:  # rosat_att.h: ts_rosat_att_
        allowed.append("ts_" + header + "_")
    return any(sym.startswith(p) or sym == p.rstrip("_") for p in allowed)


def check_symbols(lib, findings):
    nm = subprocess.run(["nm", "-g", "--defined-only", lib], capture_output=True, text=True,
                        check=True).stdout
    decl = declared_in()
    for line in nm.splitlines():
        parts = line.split()
        if len(parts) != 3 or parts[1] not in "TDRBC":
            continue
        sym = parts[2]
        if not sym.startswith("ts_"):
            findings.append(f"{lib}: exported symbol {sym} lacks the ts_<module>_ prefix")
        elif sym in decl and not prefix_ok(sym, decl[sym]):
            findings.append(f"{sym} (declared in topspin/{decl[sym]}.h) lacks the "
                            f"ts_{decl[sym]}_ prefix")
    for ident, header in sorted(decl.items()):
        if ident.endswith("_t") and not prefix_ok(ident, header):
            findings.append(f"type {ident} (topspin/{header}.h) lacks the ts_{header}_ prefix")


def check_contract(findings):
    text = " ".join(re.sub(r"\s+", " ", re.sub(r"/\*.*?\*/", "", h.read_text(), flags=re.S))
                    for h in sorted(INC.glob("*.h")))
    for m in re.finditer(r"\b(ts_([a-z0-9_]+)_step)\(\s*(?:const )?(ts_[a-z0-9_]+_state_t) \*"
                         r"[^)]*\)", text):
        fn, x = m.group(1), m.group(2)
        if fn in STEP_EXCEPTIONS:
            continue
        want = (rf"ts_status_t {fn}\( ?ts_{x}_state_t \*\w*, const ts_{x}_config_t \*\w*, "
                rf"ts_time_us_t \w+, const ts_{x}_input_t \*\w*, ts_{x}_output_t \*\w*\)")
        if not re.search(want, text):
            findings.append(f"{fn}: not step(ts_{x}_state_t *, const ts_{x}_config_t *, "
                            f"ts_time_us_t, const ts_{x}_input_t *, ts_{x}_output_t *)")
        if not re.search(rf"ts_status_t ts_{x}_init\( ?ts_{x}_state_t \*\w*, "
                         rf"const ts_{x}_config_t \*\w*\)", text):
            findings.append(f"ts_{x}_init: not init(ts_{x}_state_t *, const ts_{x}_config_t *)")
        if not re.search(rf"\bts_{x}_reset\(", text):
            findings.append(f"ts_{x}: no ts_{x}_reset beside its step")


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    findings = []
    check_layers(findings)
    check_headers(findings)
    check_contract(findings)
    check_symbols(sys.argv[1], findings)
    for f in findings:
        print("lint-modules:", f)
    print(f"lint-modules: {len(findings)} finding(s)")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
