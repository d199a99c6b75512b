#!/usr/bin/env python3
"""The file-size check (docs/ARCHITECTURE.md, "Layers"; issue 24: no file over
about 400 lines mixes two concepts).

Fails (exit 1) on any C++ source or header under ROOT of more than LIMIT lines
that ALLOWED (default ROOT/tools/large_files.txt) does not list, on an entry
there without its one-line reason, and on an entry for a file that is no longer
over the limit or no longer exists (so the list does not outlive its files).

    tools/check_file_sizes.py [ROOT] [--allowed FILE] [--limit N]
"""
import argparse
import os
import sys

CODE = (".h", ".hpp", ".cpp", ".cc")
SKIP = {"build", "cmake"}  # build trees, and CMake's own dummy source
LIMIT = 400


def read_allowed(path):
    """{relative path: reason}, and the problems of the file itself."""
    allowed, problems = {}, []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, _, reason = line.partition(":")
            if not reason.strip():
                problems.append(f"{path}:{number}: {name.strip()}: no reason given ('PATH: why it is one concept')")
            allowed[name.strip()] = reason.strip()
    return allowed, problems


def line_counts(root):
    for top in sorted(os.listdir(root)):
        if top.startswith(".") or top in SKIP or top.startswith("build") or not os.path.isdir(os.path.join(root, top)):
            continue
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
            for name in sorted(filenames):
                if name.endswith(CODE):
                    path = os.path.join(dirpath, name)
                    with open(path, encoding="utf-8", errors="replace") as f:
                        yield os.path.relpath(path, root).replace(os.sep, "/"), sum(1 for _ in f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    parser.add_argument("--allowed", help="the allow-list (default ROOT/tools/large_files.txt)")
    parser.add_argument("--limit", type=int, default=LIMIT)
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    allowed_path = args.allowed or os.path.join(root, "tools", "large_files.txt")
    allowed, found = read_allowed(allowed_path)
    name = os.path.relpath(allowed_path, root)
    sizes = dict(line_counts(root))
    for rel, n in sizes.items():
        if n > args.limit and rel not in allowed:
            found.append(f"{rel}: {n} lines, over {args.limit}: split it by concept, or list it in {name} "
                         "with why it is one")
    for rel in sorted(allowed):
        if rel not in sizes:
            found.append(f"{name}: {rel} does not exist: remove its line")
        elif sizes[rel] <= args.limit:
            found.append(f"{name}: {rel} has {sizes[rel]} lines, not over {args.limit}: remove its line")
    for v in found:
        print(v)
    if found:
        print(f"check_file_sizes: {len(found)} problem(s)")
        return 1
    print(f"check_file_sizes: no C++ file over {args.limit} lines but the {len(allowed)} listed in {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
