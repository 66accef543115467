#!/usr/bin/env python3
"""MISRA C:2012 findings of cppcheck's misra addon on src/ (make misra, make lint).

Findings come from a cppcheck output file, or with --run from running cppcheck's misra addon on
the given sources here (one process per file, results cached by file content in --cache; with
--gate a file whose content is the baseline's, by SHA-1, is not re-analysed: its baseline counts
stand, so an unchanged tree costs nothing; a header change is only seen by make misra).

Reads the cppcheck output (lines "file:line:col: misra-c2012-R.N: ..."), the rule categories
(tools/misra_rules.csv) and the committed baseline (tools/misra_baseline.txt: "file rule count"
per line, the findings accepted today). Prints the counts by rule and by category and writes
build/misra/summary.json. With --gate, exits 1 when a file has more findings of a Mandatory or
Required rule than its baseline allows (a NEW finding), naming the file, rule and lines.
--write-baseline rewrites the baseline from the current findings (after fixing or deviating)."""
import argparse
import collections
import concurrent.futures
import csv
import fnmatch
import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path

CPPCHECK = ["cppcheck", "--quiet", "--std=c11", "--addon=misra", "--inline-suppr",
            "--suppress=missingIncludeSystem", "-Iinclude", "-Ibuild/gen",
            "--template={file}:{line}:{column}: {id}: {message}"]


def sha1(path):
    return hashlib.sha1(Path(path).read_bytes()).hexdigest()


def run_one(src, cache):
    # keyed by path and content: the output names the file, so a moved file is analysed again
    h = hashlib.sha1(src.encode() + b"\0" + Path(src).read_bytes()).hexdigest()
    out = Path(cache) / (h + ".txt")
    if not out.exists():
        work = Path(cache) / ("work-" + h)  # the addon's dump files go here, not beside src
        work.mkdir(parents=True, exist_ok=True)
        p = subprocess.run(CPPCHECK + ["--cppcheck-build-dir=" + str(work), src],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        tmp = out.with_suffix(".tmp")
        tmp.write_text(p.stdout)
        tmp.rename(out)
    return out.read_text(errors="replace")

FINDING = re.compile(r"^(?P<file>[^:\s]+):(?P<line>\d+):(?P<col>\d+): misra-c2012-(?P<rule>\d+\.\d+)\b")
GATED = ("Mandatory", "Required")


def rule_key(r):
    a, b = r.split(".")
    return int(a), int(b)


def load_categories(path):
    rows = [l for l in Path(path).read_text().splitlines() if l and not l.startswith("#")]
    return {r["rule"]: r["category"] for r in csv.DictReader(rows)}


def parse_findings(text):
    """Findings in src/ only: a header's findings would come once per including file."""
    out = []
    for line in text.splitlines():
        m = FINDING.match(line)
        if m and m["file"].startswith("src/"):
            out.append((m["file"], int(m["line"]), int(m["col"]), m["rule"]))
    return sorted(set(out))


def load_baseline(path):
    base, shas = {}, {}
    p = Path(path)
    if p.exists():
        for line in p.read_text().splitlines():
            if line.startswith("sha "):
                _, f, h = line.split()
                shas[f] = h
            elif line.strip() and not line.startswith("#"):
                f, r, n = line.split()
                base[(f, r)] = int(n)
    return base, shas


def load_deviations(path):
    """tools/misra_deviations.csv: id, rule ('|'-separated), files (globs, '|'-separated), scope (function-name
    globs, '|'-separated; '*' is any, '(file)' outside functions), match (a regex the finding's
    source line must contain, searched with "@@" inserted at the reported column, so that a
    pattern can name the operand beside the reported operator; empty: any line), rationale (a short key). Each id is documented in
    docs/misra.md (rule, scope, why, guard)."""
    p = Path(path)
    if not p.exists():
        return []
    rows = [l for l in p.read_text().splitlines() if l.strip() and not l.startswith("#")]
    out = []
    for r in csv.DictReader(rows):
        r["rules"] = r["rule"].split("|")
        r["files"] = r["files"].split("|")
        r["scope"] = r["scope"].split("|")
        r["re"] = re.compile(r["match"]) if r["match"] else None
        out.append(r)
    return out


def function_map(path):
    """Line number -> name of the function whose body holds it (clang-format style: a function's
    body opens with a '{' in column 0 after its header, which starts in column 0), or '(file)'."""
    lines = Path(path).read_text(errors="replace").splitlines()
    names, cur, top = {}, None, None
    for i, line in enumerate(lines, 1):
        if cur is None and line.startswith("{") and top is not None:
            m = re.search(r"([A-Za-z_]\w*)\s*\(", " ".join(lines[top - 1:i - 1]))
            cur = m.group(1) if m else "(file)"
        names[i] = cur or "(file)"
        if line.startswith("}"):
            cur = None
        elif cur is None and line and line[0] not in " \t{}#/*":
            top = i
    return lines, names


def deviation_of(finding, devs, files):
    f, line, col, rule = finding
    if f not in files:
        files[f] = function_map(f) if Path(f).exists() else ([], {})
    lines, names = files[f]
    text = lines[line - 1] if 0 < line <= len(lines) else ""
    plain = text
    text = text[:max(col - 1, 0)] + "@@" + text[max(col - 1, 0):]  # @@ marks the reported column
    fn = names.get(line, "(file)")
    for d in devs:
        if (rule in d["rules"] and any(fnmatch.fnmatch(f, g) for g in d["files"])
                and any(fnmatch.fnmatch(fn, g) for g in d["scope"])
                and (d["re"] is None or d["re"].search(text) or d["re"].search(plain))):
            return d["id"]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("inputs", nargs="+", help="cppcheck output file, or sources with --run")
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--cache", default="build/misra/cache")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--rules", default="tools/misra_rules.csv")
    ap.add_argument("--baseline", default="tools/misra_baseline.txt")
    ap.add_argument("--deviations", default="tools/misra_deviations.csv")
    ap.add_argument("--summary")
    ap.add_argument("--gate", action="store_true")
    ap.add_argument("--write-baseline", action="store_true")
    ap.add_argument("--quiet", action="store_true")
    ap.add_argument("--list", action="store_true",
                    help="print every Mandatory/Required finding not covered by a deviation")
    a = ap.parse_args()
    cat = load_categories(a.rules)
    base, shas = load_baseline(a.baseline)
    devs = load_deviations(a.deviations)
    dev_sha = sha1(a.deviations) if Path(a.deviations).exists() else "none"
    reused = []
    if a.run:
        Path(a.cache).mkdir(parents=True, exist_ok=True)
        same_devs = shas.get(a.deviations) == dev_sha  # a changed table re-classifies every file
        todo = [f for f in a.inputs
                if a.write_baseline or not a.gate or not same_devs or shas.get(f) != sha1(f)]
        reused = [f for f in a.inputs if f not in todo]
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
            texts = list(ex.map(lambda f: run_one(f, a.cache), todo))
        found = parse_findings("\n".join(texts))
    else:
        found = parse_findings("\n".join(Path(p).read_text(errors="replace") for p in a.inputs))
    unknown = sorted({r for _, _, _, r in found if r not in cat}, key=rule_key)
    if unknown:
        print("misra: rules missing from " + a.rules + ": " + " ".join(unknown), file=sys.stderr)
        return 2
    srcs = {}
    dev = {x: deviation_of(x, devs, srcs) for x in found}
    for f in reused:  # unchanged since the baseline: its accepted (not deviated) findings stand
        found += [(f, 0, 0, r) for (ff, r), n in base.items() if ff == f for _ in range(n)]
    left = [x for x in found if dev.get(x) is None]
    by_rule = collections.Counter(r for _, _, _, r in found)
    dev_rule = collections.Counter(x[3] for x, d in dev.items() if d)
    by_cat = collections.Counter(cat[r] for _, _, _, r in found)
    dev_cat = collections.Counter(cat[x[3]] for x, d in dev.items() if d)
    by_dev = collections.Counter(d for d in dev.values() if d)
    per_file = collections.Counter((f, r) for f, _, _, r in left)
    if a.summary:
        Path(a.summary).write_text(json.dumps({
            "total": len(found),
            "by_category": dict(sorted(by_cat.items())),
            "deviated_by_category": dict(sorted(dev_cat.items())),
            "left_by_category": {c: by_cat[c] - dev_cat[c] for c in sorted(by_cat)},
            "by_rule": {r: {"category": cat[r], "count": by_rule[r], "deviated": dev_rule[r],
                            "left": by_rule[r] - dev_rule[r]}
                        for r in sorted(by_rule, key=rule_key)},
            "by_deviation": {d["id"]: by_dev[d["id"]] for d in devs},
        }, indent=2) + "\n")
    if not a.quiet:
        print(f"misra: {len(found)} findings: " + ", ".join(
            f"{c} {by_cat[c]} (deviated {dev_cat[c]}, left {by_cat[c] - dev_cat[c]})"
            for c in ("Mandatory", "Required", "Advisory")))
        for r in sorted(by_rule, key=lambda r: (-by_rule[r], rule_key(r))):
            d = f"  deviated {dev_rule[r]:4d}  left {by_rule[r] - dev_rule[r]:4d}" if dev_rule[r] else ""
            print(f"misra:   rule {r:6s} {cat[r]:9s} {by_rule[r]:5d}{d}")
        if devs and not reused:
            print("misra: deviations: " + ", ".join(f"{d['id']} {by_dev[d['id']]}" for d in devs))
            for d in devs:
                if not by_dev[d["id"]]:
                    print(f"misra: deviation {d['id']} (rule {d['rule']}, {'|'.join(d['files'])}) "
                          "covers no finding any more: remove it", file=sys.stderr)
    if a.list:
        for f, line, col, r in sorted(left):
            if cat[r] in GATED and line > 0:
                text = srcs[f][0][line - 1].strip() if line <= len(srcs[f][0]) else ""
                print(f"{f}:{line}:{col}: {r} {cat[r]}: {text}")
    if a.write_baseline:
        lines = ["# MISRA C:2012 findings accepted at the baseline (file rule count), tools/misra_check.py",
                 "# Findings covered by tools/misra_deviations.csv are not listed. A Mandatory/Required",
                 "# count above these fails make lint; lower counts are fine."]
        lines += [f"sha {a.deviations} {dev_sha}"]
        lines += [f"sha {f} {sha1(f)}" for f in sorted(a.inputs)] if a.run else []
        lines += [f"{f} {r} {n}" for (f, r), n in sorted(per_file.items(), key=lambda x: (x[0][0], rule_key(x[0][1])))]
        Path(a.baseline).write_text("\n".join(lines) + "\n")
        print(f"misra: baseline {a.baseline} written ({len(per_file)} file/rule entries, "
              f"{sum(n for (f, r), n in per_file.items() if cat[r] in GATED)} Mandatory/Required)")
        return 0
    if a.run and not a.quiet:
        print(f"misra: {len(a.inputs) - len(reused)} files analysed, {len(reused)} unchanged since the baseline")
    new = [(f, r, n) for (f, r), n in sorted(per_file.items())
           if cat[r] in GATED and n > base.get((f, r), 0)]
    fixed = sum(max(0, n - per_file.get(k, 0)) for k, n in base.items())
    if fixed and not a.quiet:
        print(f"misra: {fixed} baseline findings gone (make misra-baseline records it)")
    for f, r, n in new:
        lines = [str(l) for ff, l, _, rr in left if ff == f and rr == r]
        print(f"misra: NEW {cat[r]} finding(s): {f} rule {r}: {n} > baseline {base.get((f, r), 0)} "
              f"(lines {', '.join(lines)})", file=sys.stderr)
    if a.gate and new:
        print("misra: fix them (tools/misra_fix.sh does the mechanical ones), or record a deviation "
              "in tools/misra_deviations.csv and docs/misra.md", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
