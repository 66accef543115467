"""Issue 20: the module lint (tools/lint_modules.py, part of make lint) holds the naming rule
"a header is named after its folder": X.h <-> src/**/X/ <-> test_X.c <-> docs/X.md, a part
A_B.h <-> src/**/A/B.c <-> test_A_B.c <-> docs/A.md, and every source folder names a header.
Run on a small synthetic tree, so each finding is provoked on purpose; the real tree is checked
by make lint itself."""
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def tree(tmp_path):
    t = tmp_path / "t"
    (t / "tools").mkdir(parents=True)
    shutil.copy(ROOT / "tools" / "lint_modules.py", t / "tools")
    files = {
        "include/topspin/tosx.h": "int ts_tosx_step(void);\n",
        "include/topspin/rosat_att.h": "int ts_rosat_att_step(void);\n",
        "src/adcs/tosx/tosx.c": "int ts_tosx_step(void) { return 0; }\n",
        "src/adcs/rosat/att.c": "int ts_rosat_att_step(void) { return 0; }\n",
        "test/unit/test_tosx.c": "", "test/unit/test_rosat_att.c": "",
        "docs/tosx.md": "", "docs/rosat.md": "",
    }
    for k, v in files.items():
        (t / k).parent.mkdir(parents=True, exist_ok=True)
        (t / k).write_text(v)
    return t


def lint(t):
    objs = []
    for c in sorted((t / "src").rglob("*.c")):
        o = c.with_suffix(".o")
        subprocess.run(["gcc", "-c", str(c), "-o", str(o)], check=True)
        objs.append(str(o))
    lib = t / "lib.a"
    lib.unlink(missing_ok=True)
    subprocess.run(["ar", "rcs", str(lib), *objs], check=True)
    r = subprocess.run([sys.executable, str(t / "tools" / "lint_modules.py"), str(lib)],
                       capture_output=True, text=True, timeout=60)
    return r.returncode, [x for x in r.stdout.splitlines() if "finding(s)" not in x]


def test_a_well_named_tree_passes(tmp_path):
    rc, out = lint(tree(tmp_path))
    assert rc == 0 and out == [], out


def test_part_header_needs_its_part_source(tmp_path):
    t = tree(tmp_path)
    (t / "src/adcs/rosat/att.c").rename(t / "src/adcs/rosat/attitude.c")
    rc, out = lint(t)
    assert rc == 1 and any("rosat_att.h: part att of module rosat has no source" in x for x in out), out


def test_module_header_needs_its_folder_and_document(tmp_path):
    t = tree(tmp_path)
    (t / "docs/tosx.md").unlink()
    (t / "src/adcs/tosx").rename(t / "src/adcs/tosy")
    rc, out = lint(t)
    assert rc == 1
    assert any("tosx.h: no source folder src/**/tosx/" in x for x in out), out
    assert any("tosx.h: no document docs/tosx.md" in x for x in out), out
    # and the renamed folder names no header
    assert any("src/adcs/tosy/: no header include/topspin/tosy.h" in x for x in out), out


def test_every_source_folder_names_a_header(tmp_path):
    t = tree(tmp_path)
    (t / "src/adcs/tosx/sub").mkdir()
    (t / "src/adcs/tosx/sub/f.c").write_text("int ts_tosx_sub_f(void) { return 1; }\n")
    rc, out = lint(t)
    assert rc == 1 and any("src/adcs/tosx/sub/: no header" in x for x in out), out
    (t / "include/topspin/tosx_sub.h").write_text("int ts_tosx_sub_f(void);\n")
    (t / "test/unit/test_tosx_sub.c").write_text("")
    rc, out = lint(t)  # now part sub of module tosx: tosx_sub.h <-> tosx/sub/
    assert rc == 0 and out == [], out


def test_module_step_keeps_the_contract(tmp_path):
    t = tree(tmp_path)
    h = t / "include/topspin/tosx.h"
    types = "".join(f"typedef struct {{ int a; }} ts_tosx_{k}_t;\n"
                    for k in ("state", "config", "input", "output"))
    good = ("ts_status_t ts_tosx_init(ts_tosx_state_t *s, const ts_tosx_config_t *c);\n"
            "void ts_tosx_reset(ts_tosx_state_t *s);\n"
            "ts_status_t ts_tosx_step(ts_tosx_state_t *s, const ts_tosx_config_t *c,\n"
            "                         ts_time_us_t t_us, const ts_tosx_input_t *in,\n"
            "                         ts_tosx_output_t *out);\n")
    h.write_text(types + good)
    rc, out = lint(t)
    assert rc == 0 and out == [], out
    # no time, commands through the state, init with the time: each named
    h.write_text(types + good.replace("ts_time_us_t t_us, ", "")
                 .replace("(ts_tosx_state_t *s, const ts_tosx_config_t *c);",
                          "(ts_tosx_state_t *s, const ts_tosx_config_t *c, ts_time_us_t t0);")
                 .replace("void ts_tosx_reset(ts_tosx_state_t *s);\n", ""))
    rc, out = lint(t)
    assert rc == 1
    assert any(x.startswith("lint-modules: ts_tosx_step: not step(") for x in out), out
    assert any(x.startswith("lint-modules: ts_tosx_init: not init(") for x in out), out
    assert any("no ts_tosx_reset" in x for x in out), out
