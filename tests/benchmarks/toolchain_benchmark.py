"""The candidate toolchains of each platform build, side by side (prints figures; not a test).

Per target, per candidate (Zig's clang from PyPI's ziglang, cmake/toolchains/zig-*.cmake; Debian's
g++: native for x86_64 Linux, mingw-w64's for Windows and the aarch64 cross g++,
cmake/toolchains/gcc-*.cmake), from the binaries-only tree of that candidate
(-DVH_FMU_BINARIES_ONLY=ON, as scripts/package.sh builds the shipped ones):

- build: the full build of the tree from clean (configure, SUNDIALS into an empty dependency
  cache for a cross target, every object; ccache off, CCACHE_DISABLE=1; Zig's own cache of its
  runtime, ~/.cache/zig, is left warm: it is built once per machine and target), at -j2: wall
  time / CPU time (user and system of every process of the build; on a shared machine the fairer
  of the two). Measured only with --build, which does the timed clean builds into a scratch folder and
  records them there (toolchain_timings.json); a later run with --trees on that folder reads them.
  Without --build the trees of the clone are measured (build-<platform>/ for Zig as
  scripts/package.sh builds them, build-gcc-<platform>/ for g++), with no build times unless
  the clone holds a toolchain_timings.json;
- size of the FMU binary (VirtualHuman, FMI 2.0) as built, and stripped (Zig's is stripped by
  its link);
- what it needs: the highest GLIBC_ symbol version and the libraries (ELF), the imported DLLs
  (Windows, x86_64-w64-mingw32-objdump -p), and whether that meets the bound of
  tests/python/test_platforms.py (glibc 2.17 and nothing else; Windows' own DLLs only);
- speed: S1 for 10 s through that tree's plan loader (the wall time of 60 s of S1 less that of a
  run of one step, best of 3 each, scaled to 10 s: without the start of wine or qemu, the load,
  the instantiation; x86_64 Linux on the
  host, Windows under wine, aarch64 under qemu-aarch64 with Debian's aarch64 glibc: emulated, so
  only the ratio between candidates of a target means something), and the CoM's largest
  deviation from the native g++ build's run (build/, the tests' tree) over those 10 s.

    .venv/bin/python tests/benchmarks/toolchain_benchmark.py --build /tmp/toolchains  # ~30 min
    .venv/bin/python tests/benchmarks/toolchain_benchmark.py --trees /tmp/toolchains  # ~3 min
    .venv/bin/python tests/benchmarks/toolchain_benchmark.py   (the clone's trees)

Needs the native tree build/ (scripts/main.sh) for the reference run, the model description and
the resources."""
from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
sys.path.insert(0, str(REPO / "tests" / "python"))

import numpy as np  # noqa: E402
import test_platforms  # noqa: E402
import vhfmu  # noqa: E402
from test_platforms import (AARCH64_GLIBC, STEP, GLIBC_BOUND, GLIBC_LIBRARIES,  # noqa: E402
                            WINDOWS_SYSTEM_DLL, dll_imports, glibc_versions, needed_libraries,
                            plan_text, windows_path)

DURATION = 10.0  # s of S1
RUNS = 60.0  # s of S1 that are timed (scaled to DURATION)
TOOLCHAINS = REPO / "cmake" / "toolchains"
TIMINGS = "toolchain_timings.json"
# (target, candidate, tree, toolchain file or None for the host's g++, strip)
CANDIDATES = [
    ("x86_64-linux", "Zig clang 0.15.2", "build-x86_64-linux",
     "zig-x86_64-linux-gnu.2.17.cmake", "strip"),
    ("x86_64-linux", "g++ 12 (Debian, native)", "build-gcc-x86_64-linux", None, "strip"),
    ("x86_64-windows", "Zig clang 0.15.2", "build-x86_64-windows",
     "zig-x86_64-windows-gnu.cmake", "x86_64-w64-mingw32-strip"),
    ("x86_64-windows", "mingw-w64 g++ 12 (posix)", "build-gcc-x86_64-windows",
     "gcc-x86_64-w64-mingw32.cmake", "x86_64-w64-mingw32-strip"),
    ("aarch64-linux", "Zig clang 0.15.2", "build-aarch64-linux",
     "zig-aarch64-linux-gnu.2.17.cmake", "aarch64-linux-gnu-strip"),
    ("aarch64-linux", "aarch64 g++ 12 (Debian)", "build-gcc-aarch64-linux",
     "gcc-aarch64-linux-gnu.cmake", "aarch64-linux-gnu-strip"),
]


def timed_clean_build(tree: Path, toolchain, dependencies: Path) -> dict:
    """Configure and build a binaries-only tree from nothing, as scripts/build.sh does (Ninja,
    -j2) but with ccache off and an empty dependency cache: the wall time and the CPU time
    (user and system, of every process of the build) in s."""
    shutil.rmtree(tree, ignore_errors=True)
    shutil.rmtree(dependencies, ignore_errors=True)
    options = ["-DCMAKE_BUILD_TYPE=Release", "-DVH_FMU_BINARIES_ONLY=ON",
               f"-DVH_DEPENDENCY_CACHE={dependencies}"]
    if toolchain:
        options.append(f"-DCMAKE_TOOLCHAIN_FILE={TOOLCHAINS / toolchain}")
    env = {**os.environ, "CCACHE_DISABLE": "1"}
    log = tree.with_suffix(".log")
    start, cpu = time.perf_counter(), children_cpu()
    with open(log, "w") as out:
        for command in (["cmake", "-S", str(REPO), "-B", str(tree), "-G", "Ninja"] + options,
                        ["cmake", "--build", str(tree), "--", "-j2"]):
            if subprocess.run(command, env=env, stdout=out, stderr=subprocess.STDOUT).returncode:
                raise SystemExit(f"{tree}: build failed (log: {log})")
    return {"wall": time.perf_counter() - start, "cpu": children_cpu() - cpu}


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def binary_of(tree: Path, target: str) -> Path:
    return tree / "fmu" / ("VirtualHuman" + (".dll" if "windows" in target else ".so"))


def loader_of(tree: Path, target: str) -> Path:
    return tree / "tests" / "platforms" / ("vh_plan_loader" + (".exe" if "windows" in target
                                                             else ""))


def stripped_size(binary: Path, strip: str) -> float:
    with tempfile.TemporaryDirectory() as work:
        copy = Path(work) / binary.name
        subprocess.run([strip, "-o", str(copy), str(binary)], check=True, capture_output=True)
        return copy.stat().st_size / 1e6


def needs(binary: Path, target: str):
    """(what the binary needs, as text; whether that meets the bound)."""
    if "windows" in target:
        imports = dll_imports(binary)
        crt = [d for d in imports if d.lower().startswith("api-ms-win-crt-")]
        shown = [d for d in imports if d not in crt] + ([f"api-ms-win-crt-* ({len(crt)})"]
                                                         if crt else [])
        return " ".join(shown), bool(imports) and all(WINDOWS_SYSTEM_DLL.match(d)
                                                         for d in imports)
    versions = glibc_versions(binary)
    libraries = needed_libraries(binary)
    highest = ".".join(map(str, versions[-1]))
    text = f"GLIBC_{highest}; {' '.join(sorted(libraries))}"
    return text, versions[-1] <= GLIBC_BOUND and libraries <= GLIBC_LIBRARIES


def run_s1(target: str, binary: Path, loader: Path, work: Path, md, inputs, env) -> tuple:
    """(the wall time of S1 for DURATION s through the loader, the rows of those DURATION s: time,
    CoM). The time is that of RUNS s of S1 less that of a run of one step (the loader takes no
    run of none), best of 3 each, scaled to DURATION s: what a run costs besides its steps (the
    start of wine or qemu, the load, the instantiation) varies by more than 10 s of steps cost
    under wine."""
    test_platforms.DURATION = test_platforms.STEP
    start_up, _ = best_run(target, binary, loader, work, md, inputs, env)
    test_platforms.DURATION = RUNS
    seconds, rows = best_run(target, binary, loader, work, md, inputs, env)
    return (seconds - start_up) * DURATION / RUNS, rows[:int(round(DURATION / STEP))]


def best_run(target: str, binary: Path, loader: Path, work: Path, md, inputs, env) -> tuple:
    resources = work / "fmu" / "resources"
    if "windows" in target:
        plan = plan_text(2, windows_path(binary),
                         "file:///" + windows_path(resources).replace("\\", "/"), md, inputs,
                         ["com.x", "com.y", "com.z"])
        command = ["wine", str(loader), windows_path(work / "plan.txt")]
    else:
        plan = plan_text(2, str(binary), resources.as_uri(), md, inputs,
                         ["com.x", "com.y", "com.z"])
        command = [str(loader), str(work / "plan.txt")]
        if target.startswith("aarch64"):
            command = ["qemu-aarch64", "-L", str(AARCH64_GLIBC)] + command
    (work / "plan.txt").write_text(plan)
    best, stdout = float("inf"), ""
    for _ in range(3):
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, env=env, check=True)
        best = min(best, time.perf_counter() - start)
        stdout = done.stdout
    rows = np.array([[float(x) for x in line.split(",")] for line in stdout.splitlines()])
    return best, rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", type=Path, metavar="SCRATCH",
                        help="build every candidate's tree from clean into SCRATCH, timed")
    parser.add_argument("--trees", type=Path, default=REPO, metavar="DIR",
                        help="where the trees are (default: the clone)")
    parser.add_argument("--native", type=Path, default=REPO / "build", metavar="DIR",
                        help="the native g++ tree of the reference run (default: build/)")
    parser.add_argument("--only", help="only this target (x86_64-linux, x86_64-windows, "
                        "aarch64-linux) or tree (build-gcc-x86_64-windows, ...)")
    args = parser.parse_args()
    candidates = [c for c in CANDIDATES if not args.only or args.only in (c[0], c[2])]
    trees = args.build or args.trees
    timings_file = trees / TIMINGS
    timings = json.loads(timings_file.read_text()) if timings_file.is_file() else {}
    if args.build:
        args.build.mkdir(parents=True, exist_ok=True)
        for target, name, tree, toolchain, _ in candidates:
            print(f"building {tree} ({name}) from clean ...", flush=True)
            timings[tree] = timed_clean_build(args.build / tree, toolchain,
                                              args.build / "deps")
            print(f"  {timings[tree]['wall']:.0f} s, CPU {timings[tree]['cpu']:.0f} s", flush=True)
            timings_file.write_text(json.dumps(timings, indent=1) + "\n")

    from fmpy import read_model_description

    fmu = args.native / "fmu" / "VirtualHuman.fmu"
    md = read_model_description(str(fmu))
    inputs = vhfmu.with_orientations(vhfmu.scenario_targets("front", vhfmu.read_initial_pose(fmu)))
    test_platforms.DURATION = DURATION
    work = Path(tempfile.mkdtemp(prefix="toolchains-", dir="/tmp"))
    wine_prefix = work / "wineprefix"
    wine_env = {**os.environ, "WINEPREFIX": str(wine_prefix), "WINEDEBUG": "-all",
                "WINEDLLOVERRIDES": "mscoree,mshtml="}
    try:
        with zipfile.ZipFile(fmu) as archive:
            archive.extractall(work / "fmu")
        native_time, native = run_s1("x86_64-linux", binary_of(args.native, "x86_64-linux"),
                                     loader_of(args.native, "x86_64-linux"), work, md, inputs,
                                     None)
        subprocess.run(["wine", "cmd", "/c", "exit"], env=wine_env, capture_output=True)
        print(f"\nS1 for {DURATION:g} s through the plan loader, net of start-up (run_s1); "
              f"deviation: the CoM's largest from the native g++ run (build/: "
              f"{native_time:.2f} s) over the run")
        header = (f"{'target':15s} {'toolchain':26s} {'build s':>9s} {'size':>6s} {'strip':>6s}"
                  f"  {'S1 10 s':>7s} {'dev. m':>8s}  bound  needs")
        print(header)
        print("-" * len(header))
        for target, name, tree, _, strip in candidates:
            binary = binary_of(trees / tree, target)
            if not binary.is_file():
                print(f"{target:15s} {name:26s} (no {binary})")
                continue
            build = (f"{timings[tree]['wall']:4.0f}/{timings[tree]['cpu']:.0f}" if tree in timings
                     else "-")
            size = binary.stat().st_size / 1e6
            text, meets = needs(binary, target)
            seconds, rows = run_s1(target, binary, loader_of(trees / tree, target), work, md,
                                   inputs, wine_env if "windows" in target else None)
            assert np.array_equal(rows[:, 0], native[:, 0])
            deviation = float(np.max(np.abs(rows[:, 1:] - native[:, 1:])))
            print(f"{target:15s} {name:26s} {build:>9s} {size:5.2f}M "
                  f"{stripped_size(binary, strip):5.2f}M  {seconds:6.2f}s {deviation:8.2g}  "
                  f"{'yes' if meets else 'NO ':5s}  {text}", flush=True)
    finally:
        subprocess.run(["wineserver", "-k"], env=wine_env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
