#!/usr/bin/env python3
"""Merge BENCH_DIR/parts/*.json (flat key -> number) into BENCH_DIR/results.json and print every
figure. A key defined by two parts is an error (each key has one owner)."""
import json
import sys
from pathlib import Path


def main(bench_dir):
    bench = Path(bench_dir)
    merged, owner = {}, {}
    for part in sorted((bench / "parts").glob("*.json")):
        for k, v in json.loads(part.read_text()).items():
            if k in merged:
                raise SystemExit(f"bench_merge: key {k} in both {owner[k]} and {part.name}")
            merged[k], owner[k] = v, part.name
    (bench / "results.json").write_text(json.dumps(merged, indent=1, sort_keys=True) + "\n")
    w = max((len(k) for k in merged), default=10)
    for k in sorted(merged):
        print(f"{k:<{w}}  {merged[k]}")
    print(f"bench: {len(merged)} figures written to {bench / 'results.json'}")


if __name__ == "__main__":
    main(sys.argv[1])
