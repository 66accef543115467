"""Issue 16: the files generated from tools/tmtc/packets.yaml are up to date, and the XTCE has
one container per TM definition and one command per TC definition."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "tmtc"))
import tmtc  # noqa: E402


def test_generated_files_up_to_date():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "tmtc", "gen.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_xtce_covers_the_table():
    t = tmtc.Table()
    x = ET.parse(os.path.join(ROOT, "ground", "yamcs", "src", "main", "yamcs", "mdb", "topspin.xml"))
    names = {e.get("name") for e in x.iter() if e.tag.endswith("SequenceContainer")}
    cmds = {e.get("name") for e in x.iter() if e.tag.endswith("MetaCommand")}
    assert {d.name for d in t.tm} <= names
    assert {c.name for c in t.tc} <= cmds


def test_cuc_round_trip_python():
    for us in (0, 1, 999999, 820497600123457, -5):
        assert tmtc.cuc_to_us(*tmtc.us_to_cuc(us)) == us
    assert tmtc.us_to_cuc(0) == (0x4F004A9F, 0xD0E560)
