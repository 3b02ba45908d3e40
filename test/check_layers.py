#!/usr/bin/env python3
"""Layers look down: every `#include "folder/..."` in modules/poly4/src must be one that the layer table of
doc/design.md ("Layers look down") allows for the including file's folder.

Usage: check_layers.py [DESIGN_MD] [SRC_DIR]   (CTest: include_layers). Prints each include the table
does not allow and exits 1 if there is one; also fails when a folder of SRC_DIR has no row, or the table
cannot be read.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ROW = re.compile(r"^\|\s*`(\w+)/`\s*\|[^|]*\|([^|]*)\|\s*$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def read_rules(design_md):
    """{layer: set of layers it may include} from the table under the heading 'Layers look down'"""
    with open(design_md, encoding="utf-8") as f:
        text = f.read()
    start = text.find("### Layers look down")
    if start < 0:
        raise SystemExit("%s has no 'Layers look down' section" % design_md)
    rules = {}
    for line in text[start:].splitlines()[1:]:
        if line.startswith("#"):
            break
        m = ROW.match(line)
        if m:
            allowed = {w.strip() for w in m.group(2).split(",") if w.strip() and w.strip() != "(nothing)"}
            rules[m.group(1)] = allowed
    if not rules:
        raise SystemExit("no layer rows found in %s" % design_md)
    return rules


def violations(rules, src):
    bad = []
    for folder in sorted(os.listdir(src)):
        if os.path.isdir(os.path.join(src, folder)) and folder not in rules:
            bad.append("%s/: a folder with no row in the layer table" % folder)
    for dirpath, _, files in os.walk(src):
        rel = os.path.relpath(dirpath, src)
        if rel == ".":
            continue
        layer = rel.split(os.sep)[0]
        for name in sorted(files):
            if not name.endswith((".hpp", ".cpp", ".h")):
                continue
            path = os.path.join(dirpath, name)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m or "/" not in m.group(1):
                        continue
                    target = m.group(1).split("/")[0]
                    if target not in rules:  # opencv2/..., a public header
                        continue
                    if target != layer and target not in rules.get(layer, set()):
                        bad.append("%s:%d: %s/ includes %s, which the table does not allow"
                                   % (os.path.relpath(path, src), number, layer, m.group(1)))
    return bad


def main(argv):
    design_md = argv[1] if len(argv) > 1 else os.path.join(ROOT, "doc", "design.md")
    src = argv[2] if len(argv) > 2 else os.path.join(ROOT, "modules", "poly4", "src")
    rules = read_rules(design_md)
    bad = violations(rules, src)
    for line in bad:
        print(line)
    print("%d layers, %d includes the table does not allow" % (len(rules), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
