#!/usr/bin/env python3
"""Compares two folders written by tools/golden-outputs.sh, file by file and byte by byte,
except what a run cannot repeat: the timing_ms section of metrics.json, the wall_s column of
runs.csv, and the wall-time plots, table cells and runtime table made from it.

  python3 tools/compare-outputs.py BEFORE AFTER

Prints one line per difference and a summary; exit 0 when the folders are equal."""
import csv
import io
import json
import os
import re
import sys

# Made from wall times: the wall-time plots and the runtime experiment's table.
SKIPPED = re.compile(r"(^|/)wall_time-[^/]*\.png$|runtime[^/]*/table\.md$")


def files(root):
    out = {}
    for folder, _, names in os.walk(root):
        for n in names:
            path = os.path.join(folder, n)
            out[os.path.relpath(path, root)] = path
    return out


def normalized(rel, data, root):
    name = os.path.basename(rel)
    if name == "metrics.json":
        doc = json.loads(data)
        doc.pop("timing_ms", None)
        return json.dumps(doc, sort_keys=True).encode()
    if name == "runs.csv":
        rows = list(csv.reader(io.StringIO(data.decode())))
        if rows and "wall_s" in rows[0]:
            k = rows[0].index("wall_s")
            rows = [r[:k] + r[k + 1:] for r in rows]
        return "\n".join(",".join(r) for r in rows).encode()
    if name in ("manifest.json", "map.json", "map.txt", "experiment.yaml", "experiment.orig.yaml"):
        # These name the folders they were built from.
        return data.replace(root.encode(), b"<root>")
    return data


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = (os.path.realpath(p) for p in sys.argv[1:])
    a, b = files(before), files(after)
    differences = 0
    for rel in sorted(set(a) | set(b)):
        if SKIPPED.search(rel):
            continue
        if rel not in b:
            print(f"only before: {rel}")
            differences += 1
        elif rel not in a:
            print(f"only after:  {rel}")
            differences += 1
        else:
            with open(a[rel], "rb") as fa, open(b[rel], "rb") as fb:
                if normalized(rel, fa.read(), before) != normalized(rel, fb.read(), after):
                    print(f"differs:     {rel}")
                    differences += 1
    compared = len(set(a) & set(b))
    print(f"{compared} files compared, {differences} differences")
    sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()
