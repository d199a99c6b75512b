"""The install of issue 27, checked from outside the checkout (README "Install").

    install_test.py BUILD SOURCE setup    cmake --install BUILD into BUILD/install-test/prefix
    install_test.py BUILD SOURCE prefix   the program, the Python package and the C++ example from it
    install_test.py BUILD SOURCE slurm    the README's job-array script against it, shards merged
    install_test.py BUILD SOURCE deb      cpack -G DEB: what the package holds and needs
    install_test.py BUILD SOURCE dpkg     dpkg -i of it, mrknee simulate and import mrknee, dpkg --purge (as root)

Every run is from a working directory of its own, with no PYTHONPATH,
LD_LIBRARY_PATH or MRKNEE_MESH_DIR: what the install needs must be in it.
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys

BUILD = pathlib.Path(sys.argv[1]).resolve()
SOURCE = pathlib.Path(sys.argv[2]).resolve()
WHAT = sys.argv[3]
ROOT = BUILD / "install-test"
PREFIX = ROOT / "prefix"
SITE = PREFIX / "lib/python3/dist-packages"
PYTHON = "/usr/bin/python3"  # Debian's, whose dist-packages layout the install follows


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "MRKNEE_MESH_DIR", "PYTHONHOME")}
    env.update(MRKNEE_NO_PLOTS="1", **extra)
    return env


def run(cmd, cwd, env=None, expect=0):
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env or clean_env(), capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"FAIL: {' '.join(map(str, cmd))} in {cwd}: exit {p.returncode}, expected {expect}\n"
                 f"{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def workdir(name):
    d = ROOT / name
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    return d


def check(cond, msg):
    if not cond:
        sys.exit("FAIL: " + msg)


def no_machine_paths(tree):
    """Nothing installed names the checkout (the build tree is inside it) or
    Simbody's build directory: a path of this machine would break a copy."""
    # (The bundled libSimTKsimbody keeps one string under Simbody's prefix,
    # PREFIX/libexec/, where Simbody's Visualizer would be looked for: not
    # built, never used by mrknee. The library directory itself, as a RUNPATH
    # would name it, must not remain.)
    simbody_lib = os.environ.get("MRKNEE_SIMBODY_LIBDIR", "").encode()
    needles = [str(SOURCE).encode()] + ([simbody_lib + end for end in (b"\0", b"/", b":")] if simbody_lib else [])
    stripped = ROOT / "stripped.tmp"
    for f in tree.rglob("*"):
        if f.is_file() and not f.is_symlink():
            data = f.read_bytes()
            if data[:4] == b"\x7fELF":  # debug info (a -g build) may name the sources; it breaks nothing
                run(["objcopy", "--strip-debug", f, stripped], cwd=ROOT)
                data = stripped.read_bytes()
            for n in needles:
                check(n not in data, f"{f} contains the path {n.decode(errors='replace')!r}")


def setup():
    shutil.rmtree(PREFIX, ignore_errors=True)
    run(["cmake", "--install", BUILD, "--prefix", PREFIX], cwd=BUILD)
    for f in ["bin/mrknee", "lib/libmrknee.so", "include/api/mrknee.h", "include/base/errors.h",
              "include/mrknee/mrknee_controller.h",
              "lib/cmake/mrknee/mrkneeConfig.cmake", "lib/cmake/mrknee/mrkneeConfigVersion.cmake",
              "lib/cmake/mrknee/mrkneeTargets.cmake", "lib/python3/dist-packages/mrknee/__init__.py",
              "share/mrknee/meshes/thigh.obj"]:
        check((PREFIX / f).exists(), f"{PREFIX / f} is not installed")
    check(list((SITE / "mrknee").glob("_mrknee*.so")), "the compiled Python module is not installed")
    # The API's headers, nothing internal: no command-line, file-format or picture code.
    for internal in ["cli", "io/outputs.h", "render", "python"]:
        check(not (PREFIX / "include" / internal).exists(), f"internal {internal} is installed")
    # Exactly the headers api/mrknee.h includes, directly or not, and base/errors.h
    # (cmake/public_headers.cmake), as the compiler finds them in the source tree.
    inc = PREFIX / "include"
    installed = {str(f.relative_to(inc)) for f in inc.rglob("*.h") if not f.is_relative_to(inc / "mrknee")}
    cmd = [os.environ["MRKNEE_CXX"], "-std=c++17", "-MM", f"-I{SOURCE}"]
    cmd += [f"-isystem{d}" for d in os.environ["MRKNEE_SYSTEM_INCLUDES"].split(":") if d]
    deps = run(cmd + [SOURCE / "api/mrknee.h"], cwd=ROOT).stdout.replace("\\\n", " ").split()[1:]
    wanted = {str(pathlib.Path(d).resolve().relative_to(SOURCE)) for d in deps} | {"base/errors.h"}
    check(installed == wanted, f"installed headers differ from api/mrknee.h's includes (cmake/public_headers.cmake): "
          f"missing {sorted(wanted - installed)}, not included {sorted(installed - wanted)}")
    no_machine_paths(PREFIX)
    print(f"installed into {PREFIX}")


def prefix():
    mrknee = PREFIX / "bin/mrknee"
    work = workdir("work-prefix")
    # The program: the default bench, then a render of it, which reads the meshes.
    run([mrknee, "simulate", "--out", "bench", "--quiet"], cwd=work)
    metrics = json.loads((work / "bench/metrics.json").read_text())
    run([mrknee, "render", "--run", "bench", "--width", "160", "--height", "90", "--out", "frame.png"], cwd=work)
    check((work / "frame.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", "render wrote no PNG")
    # The meshes come from the prefix: without them the render fails (exit 2)
    # and its message lists only places relative to the install.
    meshes = PREFIX / "share/mrknee/meshes"
    hidden = ROOT / "meshes-hidden"
    meshes.rename(hidden)
    try:
        p = run([mrknee, "render", "--run", "bench", "--width", "160", "--height", "90", "--out", "none.png"],
                cwd=work, expect=2)
        check("built-in meshes" in p.stderr and str(SOURCE / "viz") not in p.stderr,
              "without the installed meshes: " + p.stderr)
    finally:
        hidden.rename(meshes)
    # Simbody's libraries resolve inside the prefix or the system, never the build machine's cache.
    bundled = bool(os.environ.get("MRKNEE_SIMBODY_LIBDIR"))
    ldd = run(["ldd", mrknee], cwd=work).stdout
    simtk = [l for l in ldd.splitlines() if "SimTK" in l]
    check(len(simtk) == 3, "ldd lists no three Simbody libraries:\n" + ldd)
    where = f"{PREFIX}/lib/mrknee/" if bundled else "/usr/lib/"
    for line in simtk:
        check(os.path.realpath(line.split("=>")[1].split("(")[0].strip()).startswith(where),
              f"Simbody not from {where}: {line}")

    # Python, with only the prefix's site-packages on the path (-s: no user site).
    code = ("import json, sys, mrknee\n"
            f"assert mrknee.__file__.startswith({str(SITE)!r}), mrknee.__file__\n"
            "r = mrknee.simulate(mrknee.Scenario())\n"
            "img = mrknee.render(r, width=64, height=48)\n"
            "assert img.shape == (48, 64, 3) and img.min() < img.max(), img.shape\n"
            "print(json.dumps(r.metrics))\n")
    p = run([PYTHON, "-s", "-c", code], cwd=work, env=clean_env(PYTHONPATH=str(SITE)))
    py_metrics = json.loads(p.stdout.strip().splitlines()[-1])
    # The same library and scenario: the same number, bit for bit (test python.api checks all keys).
    check(py_metrics["swing_rms_error_deg"] == metrics["swing_rms_error_deg"],
          f"python {py_metrics['swing_rms_error_deg']} != program {metrics['swing_rms_error_deg']}")

    # The C++ example, configured against the prefix alone.
    ex = ROOT / "example-build"
    shutil.rmtree(ex, ignore_errors=True)
    run(["cmake", "-S", SOURCE / "examples/cpp", "-B", ex, f"-DCMAKE_PREFIX_PATH={PREFIX}",
         "-DCMAKE_BUILD_TYPE=Release"], cwd=work)
    run(["cmake", "--build", ex], cwd=work)
    out = run([ex / "run_scenario"], cwd=work).stdout.split()
    check(out[0] == "swing_rms_error_deg" and float(out[1]) == metrics["swing_rms_error_deg"],
          f"example printed {out}, the program's metrics.json has {metrics['swing_rms_error_deg']}")
    # A bad key is InputError, exit 2, as the program's.
    p = run([ex / "run_scenario", "controller.type=nonesuch"], cwd=work, expect=2)
    check("controller.type" in p.stderr, p.stderr)
    print("program, Python package and C++ example ran from", PREFIX)


def slurm():
    script = SOURCE / "examples/slurm/sweep_array.sh"
    # The README shows the same script.
    readme = (SOURCE / "README.md").read_text()
    body = [l for l in script.read_text().splitlines() if l.strip()]
    check(all("    " + l in readme for l in body), "README's Slurm example differs from " + str(script))
    work = workdir("work-slurm")
    (work / "sweep.yaml").write_text(
        "set: {sim.cycles: 1, sim.eval_cycles: 1}\n"
        "grid:\n  controller.type: [sosmc, pd]\n  nominal.shank_mass_factor: [0.9, 1.1]\n")
    path = f"{PREFIX / 'bin'}:{os.environ.get('PATH', '/usr/bin:/bin')}"
    # As `sbatch --array=1-3` would run it: three tasks, 1-based.
    for task in (1, 2, 3):
        run(["bash", script], cwd=work, env=clean_env(PATH=path, SLURM_ARRAY_TASK_ID=str(task),
                                                    SLURM_ARRAY_TASK_COUNT="3", SLURM_ARRAY_TASK_MIN="1",
                                                    SLURM_ARRAY_TASK_MAX="3", SLURM_ARRAY_TASK_STEP="1",
                                                    SLURM_CPUS_PER_TASK="1"))
    shards = sorted(work.glob("out/shard*"))
    check([s.name for s in shards] == ["shard1", "shard2", "shard3"], f"shards {shards}")
    rows = [len((s / "results.csv").read_text().splitlines()) - 1 for s in shards]
    check(rows == [2, 1, 1], f"rows per shard {rows}, expected 2, 1, 1 of 4 conditions")
    run(["bash", "-c", "mrknee merge out/*"], cwd=work, env=clean_env(PATH=path))
    # The merge is the results.csv of one unsharded sweep, byte for byte.
    run([PREFIX / "bin/mrknee", "sweep", "sweep.yaml", "--out", "whole", "--jobs", "1", "--quiet"], cwd=work)
    check((work / "out/results.csv").read_bytes() == (work / "whole/results.csv").read_bytes(),
          "merged shards differ from the whole sweep")
    print("three Slurm array tasks, merged:", sum(rows), "conditions")


SKIP = 77  # ctest SKIP_RETURN_CODE (cmake/install.cmake)
DEB_DIR = ROOT / "deb"


def the_deb():
    debs = sorted(DEB_DIR.glob("mrknee_*.deb"))
    check(len(debs) == 1, f"expected one mrknee_*.deb in {DEB_DIR}, found {debs}")
    return debs[0]


def deb():
    shutil.rmtree(DEB_DIR, ignore_errors=True)
    run(["cpack", "-G", "DEB", "-B", DEB_DIR, "--config", BUILD / "CPackConfig.cmake"], cwd=BUILD)
    pkg = the_deb()
    listing = run(["dpkg-deb", "-c", pkg], cwd=ROOT).stdout
    names = [l.split()[5] for l in listing.splitlines() if len(l.split()) >= 6]
    for want in ["./usr/bin/mrknee", "./usr/lib/libmrknee.so", "./usr/include/api/mrknee.h",
                 "./usr/lib/cmake/mrknee/mrkneeConfig.cmake", "./usr/lib/python3/dist-packages/mrknee/__init__.py",
                 "./usr/share/mrknee/meshes/thigh.obj"]:
        check(want in names, f"{pkg.name} lacks {want}")
    check(any(n.startswith("./usr/lib/python3/dist-packages/mrknee/_mrknee") for n in names),
          f"{pkg.name} lacks the compiled Python module")
    depends = run(["dpkg-deb", "-f", pkg, "Depends"], cwd=ROOT).stdout
    bundled = bool(os.environ.get("MRKNEE_SIMBODY_LIBDIR"))
    # dlopened (a hand list), linked (dpkg-shlibdeps), and the bundled Simbody's LAPACK.
    for want in ["libosmesa6", "python3-numpy", "fonts-dejavu-core", "libyaml-cpp"] + (["liblapack3"] * bundled):
        check(want in depends, f"Depends lacks {want}: {depends}")
    # A Simbody either inside the package or named as what it needs, never both.
    check(bundled == any(n.startswith("./usr/lib/mrknee/libSimTKsimbody") for n in names),
          "the bundled Simbody is missing or unexpected")
    check(bundled != ("libsimbody" in depends), f"Depends and the bundled Simbody disagree: {depends}")
    unpacked = DEB_DIR / "unpacked"
    run(["dpkg-deb", "-x", pkg, unpacked], cwd=ROOT)
    no_machine_paths(unpacked)
    print(pkg.name, "Depends:", depends.strip())


def dpkg():
    if os.geteuid() != 0:
        print("SKIP: dpkg -i needs root")
        sys.exit(SKIP)
    q = subprocess.run(["dpkg-query", "-W", "-f=${Status}", "mrknee"], capture_output=True, text=True)
    if "installed" in q.stdout and "not-installed" not in q.stdout:
        print("SKIP: a mrknee package is installed already; not replacing it")
        sys.exit(SKIP)
    pkg = the_deb()
    run(["dpkg", "-i", pkg], cwd=ROOT)
    try:  # removed whatever happens (dpkg -r below)
        work = workdir("work-dpkg")
        run(["/usr/bin/mrknee", "simulate", "--out", "bench", "--quiet"], cwd=work)
        check((work / "bench/metrics.json").exists(), "the installed mrknee wrote no metrics.json")
        run(["/usr/bin/mrknee", "render", "--run", "bench", "--width", "160", "--height", "90", "--out", "f.png"],
            cwd=work)
        code = ("import mrknee\n"
                "assert mrknee.__file__.startswith('/usr/lib/python3/dist-packages/'), mrknee.__file__\n"
                "print(mrknee.simulate(mrknee.Scenario()).metrics['swing_rms_error_deg'])\n")
        run([PYTHON, "-s", "-c", code], cwd=work)
    finally:
        run(["dpkg", "--purge", "mrknee"], cwd=ROOT)  # -r would leave its record (config-files)
    check(not pathlib.Path("/usr/bin/mrknee").exists(), "dpkg --purge left /usr/bin/mrknee")
    q = subprocess.run(["dpkg-query", "-W", "-f=${Status}", "mrknee"], capture_output=True, text=True)
    check(q.returncode != 0 or "not-installed" in q.stdout, "dpkg --purge left " + q.stdout)
    print("dpkg -i, mrknee simulate, render, import mrknee, dpkg --purge: done")


{"deb": deb, "dpkg": dpkg, "setup": setup, "prefix": prefix, "slurm": slurm}[WHAT]()
