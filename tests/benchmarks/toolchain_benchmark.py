"""The toolchains of the platform builds, side by side (prints figures; not a test):

- compile time of the heaviest translation unit (model/plant/plant_newton.cpp, Eigen-heavy) with
  each candidate: Zig's clang for each target, Debian's g++ (native), mingw-w64's g++ (Windows)
  and the aarch64 cross g++, each with the flags of the release build;
- the GLIBC_ symbol versions the g++ builds need (the bound is 2.17);
- size of each FMU binary, and the speed of the result: S1 for 10 s through the plan loader,
  the native g++ build against the Zig build of the same target (x86_64 Linux, same machine).

    .venv/bin/python tests/benchmarks/toolchain_benchmark.py   (after scripts/package.sh)"""
from __future__ import annotations

import json
import os
import re
import shlex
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

import vhfmu  # noqa: E402

UNIT = "model/plant/plant_newton.cpp"


def compile_command(tree: Path) -> list:
    for entry in json.loads((tree / "compile_commands.json").read_text()):
        if entry["file"].endswith(UNIT):
            args = shlex.split(entry["command"])
            i = args.index("-o")
            args[i + 1] = "/tmp/toolchain_benchmark.o"
            if args[0].endswith("ccache"):
                args = args[1:]
            return args, entry["directory"]
    raise SystemExit(f"{tree}: no compile command for {UNIT}")


def timed_compile(args: list, directory: str) -> float:
    start = time.perf_counter()
    subprocess.run(args, cwd=directory, check=True, capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    native_args, native_dir = compile_command(REPO / "build")
    rows = [("g++ 12 (native, x86_64 Linux)", native_args, native_dir)]
    for platform in ("x86_64-linux", "x86_64-windows", "aarch64-linux"):
        args, directory = compile_command(REPO / f"build-{platform}")
        rows.append((f"Zig clang ({platform})", args, directory))
    for name, compiler in (("mingw-w64 g++ 12 (x86_64 Windows)", "x86_64-w64-mingw32-g++-posix"),
                           ("aarch64 cross g++ 12 (aarch64 Linux)", "aarch64-linux-gnu-g++")):
        if shutil.which(compiler):
            rows.append((name, [compiler] + native_args[1:], native_dir))
    print(f"compile time of {UNIT} (-O3, one process):")
    for name, args, directory in rows:
        try:
            print(f"  {name:40s} {timed_compile(args, directory):6.1f} s")
        except subprocess.CalledProcessError as error:
            print(f"  {name:40s} failed: {error.stderr.decode()[-200:]}")

    native_so = REPO / "build" / "fmu" / "VirtualHuman.so"
    text = subprocess.run(["readelf", "-W", "--version-info", str(native_so)],
                          capture_output=True, text=True).stdout
    versions = sorted({tuple(map(int, v.split("."))) for v in re.findall(r"GLIBC_([0-9.]+)", text)})
    print(f"\nnative g++ binary: highest GLIBC_{'.'.join(map(str, versions[-1]))} "
          "(above the 2.17 bound: g++ against Debian 12's glibc cannot ship)")

    print("\nbinary sizes (MB):")
    for platform, suffix in (("x86_64-linux", ".so"), ("aarch64-linux", ".so"),
                             ("x86_64-windows", ".dll")):
        path = REPO / f"build-{platform}" / "fmu" / ("VirtualHuman" + suffix)
        print(f"  Zig {platform:16s} {path.stat().st_size / 1e6:6.2f}")
    print(f"  g++ native         {native_so.stat().st_size / 1e6:6.2f}")

    # Speed of the result: S1, 10 s, through each build's plan loader, on this machine.
    from test_platforms import plan_text
    from fmpy import read_model_description

    fmu = REPO / "build" / "fmu" / "VirtualHuman.fmu"
    md = read_model_description(str(fmu))
    inputs = vhfmu.with_orientations(vhfmu.scenario_targets("front", vhfmu.read_initial_pose(fmu)))
    work = Path(tempfile.mkdtemp())
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(work / "fmu")
    print("\nS1, 10 s, through the plan loader (best of 3):")
    for name, binary, loader in (
            ("g++ native", native_so, REPO / "build/tests/platforms/vh_plan_loader"),
            ("Zig x86_64-linux", REPO / "build-x86_64-linux/fmu/VirtualHuman.so",
             REPO / "build-x86_64-linux/tests/platforms/vh_plan_loader")):
        import test_platforms
        test_platforms.DURATION = 10.0
        plan = plan_text(2, str(binary), (work / "fmu" / "resources").as_uri(), md, inputs,
                         ["com.x"])
        (work / "plan.txt").write_text(plan)
        best = min(timed_run([str(loader), str(work / "plan.txt")]) for _ in range(3))
        print(f"  {name:20s} {best:6.2f} s  ({10.0 / best:5.1f}x real time)")
    shutil.rmtree(work)


def timed_run(command: list) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
