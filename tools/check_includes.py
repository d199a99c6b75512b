#!/usr/bin/env python3
"""The layering check (docs/ARCHITECTURE.md, "Layers").

Reads every `#include "FOLDER/..."` line of the C++ files under ROOT and fails
(exit 1) on an include from one top-level folder into another that EDGES
(default ROOT/tools/include_edges.txt) does not allow, on a C++ folder EDGES
does not list, and on a relative include that climbs out of its folder ("../").
Includes without a folder ("program_run.h") are the folder's own.

    tools/check_includes.py [ROOT] [--edges FILE]
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
CODE = (".h", ".hpp", ".cpp", ".cc")
SKIP = {"build", "cmake"}  # build trees, and CMake's own dummy source


def read_edges(path):
    edges = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            if ":" not in line:
                sys.exit(f"{path}:{number}: expected 'folder: allowed folders'")
            folder, allowed = line.split(":", 1)
            edges[folder.strip()] = set(allowed.split())
    return edges


def cycle_in(edges):
    """A cycle of allowed edges (a list of folders), or None: layers have none."""
    state = {}

    def visit(folder, path):
        state[folder] = "open"
        for nxt in sorted(edges.get(folder, ())):
            if state.get(nxt) == "open":
                return path[path.index(nxt):] + [nxt] if nxt in path else path + [nxt]
            if nxt not in state:
                found = visit(nxt, path + [nxt])
                if found:
                    return found
        state[folder] = "done"
        return None

    for folder in sorted(edges):
        if folder not in state:
            found = visit(folder, [folder])
            if found:
                return found
    return None


def violations(root, edges, edges_name):
    found = []
    folders = set(os.listdir(root))
    for top in sorted(folders):
        if top.startswith(".") or top in SKIP or top.startswith("build") or not os.path.isdir(os.path.join(root, top)):
            continue
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
            for name in sorted(filenames):
                if not name.endswith(CODE):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                if top not in edges:
                    found.append(f"{rel}: folder {top}/ is not in {edges_name}: add its line (which folders it may include)")
                    break
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        if target.startswith("../") or "/../" in target:
                            found.append(f"{rel}:{number}: #include \"{target}\" climbs out of its folder; "
                                         "name it from the source root")
                            continue
                        first = target.split("/", 1)[0]
                        if "/" not in target or first == top or first not in folders:
                            continue
                        if first not in edges[top]:
                            found.append(f"{rel}:{number}: {top}/ includes {first}/ (\"{target}\"), "
                                         f"an edge {edges_name} does not allow")
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    parser.add_argument("--edges", help="the allowed edges (default ROOT/tools/include_edges.txt)")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    edges_path = args.edges or os.path.join(root, "tools", "include_edges.txt")
    edges = read_edges(edges_path)
    cycle = cycle_in(edges)
    if cycle:
        print(f"check_includes: {edges_path} allows a cycle of folders: {' -> '.join(cycle)}")
        return 1
    found = violations(root, edges, os.path.relpath(edges_path, root))
    for v in found:
        print(v)
    if found:
        print(f"check_includes: {len(found)} include(s) against the layering (docs/ARCHITECTURE.md)")
        return 1
    print("check_includes: every include between folders is an allowed edge")
    return 0


if __name__ == "__main__":
    sys.exit(main())
