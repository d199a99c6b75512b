"""What the tests of the tree checks share (tests/include_check_test.py,
tests/file_size_check_test.py): a copy of the tree's C++ files and of the
tools/ files the check reads, the check run over such a copy, and the list of
failed expectations."""
import os
import shutil
import subprocess
import sys

CODE = (".h", ".hpp", ".cpp", ".cc")


class TreeCheck:
    def __init__(self, root, checker, tools_files):
        """root: the source tree; checker: a script of root/tools/; tools_files: the tools/ files it reads."""
        self.root = os.path.abspath(root)
        self.checker = os.path.join(self.root, "tools", checker)
        self.tools_files = tools_files
        self.failures = []

    def copy(self, dest):
        """The C++ files of the tree (no build trees, no hidden folders) and the check's tools/ files."""
        for dirpath, dirnames, filenames in os.walk(self.root):
            rel = os.path.relpath(dirpath, self.root)
            top = rel.split(os.sep)[0]
            dirnames[:] = [d for d in dirnames if not d.startswith(".") and not (rel == "." and d.startswith("build"))]
            for name in filenames:
                if name.endswith(CODE) or (top == "tools" and name in self.tools_files):
                    os.makedirs(os.path.join(dest, rel), exist_ok=True)
                    shutil.copy(os.path.join(dirpath, name), os.path.join(dest, rel, name))

    def passing_copy(self, tmp):
        """A copy under tmp (tmp/src), which the check is expected to pass as it is."""
        tree = os.path.join(tmp, "src")
        self.copy(tree)
        rc, out = self.run(tree)
        self.expect(f"the unchanged copy passes (rc {rc}):\n{out}", rc == 0)
        return tree

    def run(self, tree):
        """(exit status, output) of the check over tree."""
        r = subprocess.run([sys.executable, self.checker, tree], capture_output=True, text=True)
        return r.returncode, r.stdout + r.stderr

    def expect(self, what, ok):
        if not ok:
            self.failures.append(what)

    def finish(self, name, passed):
        """Prints the failures (or `passed`) and exits 1 on any."""
        for f in self.failures:
            print("FAILED:", f)
        print(f"{name}: {len(self.failures)} check(s) failed" if self.failures else f"{name}: {passed}")
        sys.exit(1 if self.failures else 0)
