#!/usr/bin/env python3
"""Writes the scenario fuzzer's seeds from the resolved default scenario.

    build/mrknee scenario show | fuzz/scenario_seeds.py fuzz/corpus/mrknee_fuzz_scenario

One small file per group of keys (a top-level section cut at its subsections, about a dozen keys each),
comments dropped. Why small: yaml-cpp makes about 40 allocations per key line, and under the sanitizers
each costs about half a microsecond, so a whole 300-key scenario takes 6 ms to parse; libFuzzer mutates
inputs of its seeds' length (fuzz/README.md, "Speed"). Every key is in some seed.
"""
import os
import re
import sys

MAX_LINES = 12  # keys per seed: a seed of this size parses in about 0.2 ms under the sanitizers


def main():
    out = sys.argv[1]
    lines = [re.sub(r"\s+#.*$", "", l.rstrip("\n")) for l in sys.stdin if not l.lstrip().startswith("#")]
    lines = [l for l in lines if l.strip()]
    top, sections, current = [], {}, None
    for l in lines:
        if not l.startswith(" "):
            name, _, value = l.partition(":")
            if value.strip():
                top.append(l)
                current = None
            else:
                current = name
                sections[current] = []
        elif current:
            sections[current].append(l)
    written = 0

    def write(name, body):
        nonlocal written
        with open(os.path.join(out, name + ".yaml"), "w") as f:
            f.write("\n".join(body) + "\n")
        written += 1

    write("top", top)
    for name, body in sections.items():
        # Units: a second-level line and the deeper lines under it.
        units = []
        for l in body:
            if not l.startswith("   "):
                units.append([l])
            else:
                units[-1].append(l)
        chunk, part = [], 1
        for u in units:
            if chunk and len(chunk) + len(u) > MAX_LINES:
                write(f"section_{name}_{part}", [name + ":"] + chunk)
                chunk, part = [], part + 1
            chunk += u
        if chunk:
            write(f"section_{name}_{part}" if part > 1 else f"section_{name}", [name + ":"] + chunk)
    print(f"{written} seeds in {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
