#!/usr/bin/env python3
"""ctest layers.include_check_rejects: tools/check_includes.py fails on what
the layering forbids. Runs it over a copy of the tree's C++ files with one
deliberately bad include at a time, and over the copy as it is (which passes).

    tests/include_check_test.py SOURCE_ROOT
"""
import os
import shutil
import sys
import tempfile

from check_tree import TreeCheck

t = TreeCheck(sys.argv[1], "check_includes.py", ("include_edges.txt",))

with tempfile.TemporaryDirectory() as tmp:
    tree = t.passing_copy(tmp)

    # An upward include: base/ (layer 0) reaching the program (layer 9).
    units = os.path.join(tree, "base", "units.h")
    with open(units) as f:
        original = f.read()
    with open(units, "a") as f:
        f.write('#include "cli/commands.h"\n')
    line = original.count("\n") + 1
    rc, out = t.run(tree)
    t.expect(f"an upward include fails (rc {rc})", rc == 1)
    t.expect(f"the message names the file, line and edge:\n{out}",
           f"base/units.h:{line}: base/ includes cli/" in out)
    with open(units, "w") as f:
        f.write(original)

    # The Python module is over api/: reaching io/ directly is refused too.
    module = os.path.join(tree, "python", "module.cpp")
    with open(module, "a") as f:
        f.write('#include "io/outputs.h"\n')
    rc, out = t.run(tree)
    t.expect(f"python/ including io/ fails (rc {rc}):\n{out}", rc == 1 and "python/ includes io/" in out)
    os.remove(module)

    # A climb out of the folder hides an edge; a folder the edges do not list has none.
    with open(os.path.join(tree, "geometry", "sneaky.cpp"), "w") as f:
        f.write('#include "../biomech/scenario.h"\n')
    os.makedirs(os.path.join(tree, "newfolder"))
    with open(os.path.join(tree, "newfolder", "x.cpp"), "w") as f:
        f.write("int x;\n")
    rc, out = t.run(tree)
    t.expect(f"'../' and an unlisted folder fail (rc {rc}):\n{out}",
           rc == 1 and "geometry/sneaky.cpp:1" in out and "folder newfolder/ is not in" in out)

    # The edges themselves must not allow a cycle (geometry <-> biomech was one).
    edges = os.path.join(tree, "tools", "include_edges.txt")
    shutil.rmtree(os.path.join(tree, "newfolder"))
    os.remove(os.path.join(tree, "geometry", "sneaky.cpp"))
    with open(edges, "a") as f:
        f.write("geometry: base biomech\n")
    rc, out = t.run(tree)
    t.expect(f"edges with a cycle fail (rc {rc}):\n{out}", rc == 1 and "allows a cycle of folders" in out)

t.finish("include_check_test", "the check passes the tree and fails each bad include")
