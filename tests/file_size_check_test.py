#!/usr/bin/env python3
"""ctest layers.file_size_check_rejects: tools/check_file_sizes.py fails on a
C++ file over 400 lines that tools/large_files.txt does not list. Runs it over a
copy of the tree's C++ files and the list: as it is (which passes), with a
planted 401-line file (fails, naming it), the same file at 400 lines (passes),
the file listed without a reason (fails), and listed with one (passes).

    tests/file_size_check_test.py SOURCE_ROOT
"""
import os
import sys
import tempfile

from check_tree import TreeCheck

t = TreeCheck(sys.argv[1], "check_file_sizes.py", ("large_files.txt",))

with tempfile.TemporaryDirectory() as tmp:
    tree = t.passing_copy(tmp)

    planted = os.path.join(tree, "io", "planted.cpp")
    with open(planted, "w") as f:
        f.write("int x;\n" * 401)
    rc, out = t.run(tree)
    t.expect(f"a 401-line file fails, named with its size (rc {rc}):\n{out}",
           rc == 1 and "io/planted.cpp: 401 lines, over 400" in out)

    with open(planted, "w") as f:
        f.write("int x;\n" * 400)
    rc, out = t.run(tree)
    t.expect(f"a 400-line file passes (rc {rc}):\n{out}", rc == 0)

    with open(planted, "w") as f:
        f.write("int x;\n" * 401)
    allowed = os.path.join(tree, "tools", "large_files.txt")
    with open(allowed) as f:
        original = f.read()
    with open(allowed, "a") as f:
        f.write("io/planted.cpp:\n")
    rc, out = t.run(tree)
    t.expect(f"an entry without a reason fails (rc {rc}):\n{out}", rc == 1 and "io/planted.cpp: no reason given" in out)
    with open(allowed, "w") as f:
        f.write(original + "io/planted.cpp: a generated table\n")
    rc, out = t.run(tree)
    t.expect(f"a listed file with its reason passes (rc {rc}):\n{out}", rc == 0)

    os.remove(planted)
    rc, out = t.run(tree)
    t.expect(f"an entry for a file that is gone fails (rc {rc}):\n{out}",
           rc == 1 and "io/planted.cpp does not exist" in out)

t.finish("file_size_check_test", "the check passes the tree and fails a planted 401-line file")
