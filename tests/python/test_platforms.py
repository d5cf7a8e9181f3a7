"""The FMUs of every platform (dist/, packed by scripts/package.sh from the Zig trees
build-<platform>/): what each binary needs from the system it loads on, and that each runs
where a user would run it, with the numbers of the native run.

- Linux (x86_64 and aarch64): no GLIBC_ symbol version above 2.17 and no library but glibc's
  (readelf); Windows: a DLL that imports only Windows' own DLLs (objdump -p).
- Each binary runs S1 (the body; the box: its defaults) for 2 s through the plan loader
  (tests/platforms/plan_loader.c) built by the same toolchain: x86_64 Linux on the host and in an
  essential-only Debian 11 root (glibc 2.31, chroot), Windows under Debian's wine, aarch64 under
  qemu-aarch64 with Debian's aarch64 glibc. The CoM stays within 1e-6 m of the native run (the
  g++ build of build/, through the native loader); the box's outputs within 1e-6 of theirs.
- fmpy lists every platform each FMU carries, and its validation passes.

Run alone: .venv/bin/python -m pytest -q tests/python/test_platforms.py (after
scripts/package.sh; as root, or where `unshare --map-root-user` may chroot)."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
import vhfmu  # noqa: E402

import plan_runs  # noqa: E402
DIST = Path(os.environ.get("VH_DIST_DIR", REPO / "dist"))
TREES = {p: REPO / f"build-{p}" for p in ("x86_64-linux", "aarch64-linux", "x86_64-windows")}
GLIBC_BOUND = (2, 17)
GLIBC_LIBRARIES = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
                   "ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}
# Windows' own DLLs: the kernel, the universal C runtime (api-ms-win-crt-*, ucrtbase) and the
# older msvcrt; nothing of a compiler's (libstdc++-6, libgcc_s_seh-1, libwinpthread-1).
WINDOWS_SYSTEM_DLL = re.compile(r"^(kernel32|ntdll|advapi32|bcrypt|ucrtbase|msvcrt|"
                                r"api-ms-win-[a-z0-9-]+)\.dll$", re.IGNORECASE)
AARCH64_GLIBC = Path("/usr/aarch64-linux-gnu")  # libc6-arm64-cross
DURATION = float(os.environ.get("VH_PLATFORM_SECONDS", "2"))  # s: S1 is 10 s; 2 in CI
STEP = 0.01
COM_TOLERANCE = 1e-6  # m
BOX_TOLERANCE = 1e-6  # relative to the largest magnitude of an output
# FMU -> (FMI version, unit, the platforms it carries (folder: platform))
FMUS = {
    "VirtualHuman.fmu": (2, "body", {"linux64": "x86_64-linux", "win64": "x86_64-windows"}),
    "VirtualHuman-fmi3.fmu": (3, "body", {p: p for p in TREES}),
    "VirtualHuman-aarch64.fmu": (2, "body", {"linux64": "aarch64-linux"}),
    "Box.fmu": (2, "box", {"linux64": "x86_64-linux", "win64": "x86_64-windows"}),
    "Box-fmi3.fmu": (3, "box", {p: p for p in TREES}),
    "Box-aarch64.fmu": (2, "box", {"linux64": "aarch64-linux"}),
}
SUFFIX = {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll"}


def dist_fmu(name: str) -> Path:
    path = DIST / name
    if not path.is_file():
        pytest.fail(f"{path} is missing: run scripts/package.sh")
    return path


def binaries():
    """(FMU, folder, platform) of every binary of every FMU."""
    return [(fmu, folder, platform) for fmu, (_, _, folders) in FMUS.items()
            for folder, platform in folders.items()]


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    """FMU name -> its unpacked folder (under /tmp, which the Debian root and wine see too)."""
    root = tmp_path_factory.mktemp("dist")
    folders = {}
    for name in FMUS:
        folder = root / name.replace(".fmu", "")
        with zipfile.ZipFile(dist_fmu(name)) as archive:
            archive.extractall(folder)
        folders[name] = folder
    return folders


def binary_path(folder: Path, fmu: str, directory: str, platform: str) -> Path:
    name = "Box" if FMUS[fmu][1] == "box" else "VirtualHuman"
    return folder / "binaries" / directory / (name + SUFFIX[platform])


# --- what each binary needs -----------------------------------------------------------------

def glibc_versions(path: Path) -> list:
    text = subprocess.run(["readelf", "-W", "--version-info", str(path)], capture_output=True,
                          text=True, check=True).stdout
    return sorted({tuple(int(x) for x in v.split(".")) for v in
                   re.findall(r"Name: GLIBC_([0-9.]+)", text)})


def needed_libraries(path: Path) -> set:
    text = subprocess.run(["readelf", "-W", "-d", str(path)], capture_output=True, text=True,
                          check=True).stdout
    return set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", text))


def dll_imports(path: Path) -> list:
    text = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(path)], capture_output=True,
                          text=True, check=True).stdout
    return re.findall(r"DLL Name: (\S+)", text)


@pytest.mark.parametrize("fmu,directory,platform", binaries())
def test_binary_needs_only_the_system(unpacked, fmu, directory, platform):
    path = binary_path(unpacked[fmu], fmu, directory, platform)
    assert path.is_file(), f"{fmu} has no {path.relative_to(unpacked[fmu])}"
    if platform == "x86_64-windows":
        imports = dll_imports(path)
        print(f"\n{fmu} {directory}: imports {imports}")
        assert imports and all(WINDOWS_SYSTEM_DLL.match(d) for d in imports), imports
        return
    machine = subprocess.run(["readelf", "-h", str(path)], capture_output=True, text=True,
                             check=True).stdout
    assert ("AArch64" if platform == "aarch64-linux" else "X86-64") in machine, machine
    versions = glibc_versions(path)
    print(f"\n{fmu} {directory}: highest GLIBC_{'.'.join(map(str, versions[-1]))}, "
          f"needs {sorted(needed_libraries(path))}")
    assert versions and versions[-1] <= GLIBC_BOUND, versions
    assert needed_libraries(path) <= GLIBC_LIBRARIES, needed_libraries(path)


@pytest.mark.parametrize("fmu", list(FMUS))
def test_fmpy_lists_every_platform_and_validates(fmu):
    import fmpy
    from fmpy.validation import validate_fmu

    # fmpy 0.3.32 has a name for linux64 and win64 (FMI 3.0's x86_64 folders too), none for
    # aarch64-linux
    named = {"linux64": "linux64", "win64": "win64", "x86_64-linux": "linux64",
             "x86_64-windows": "win64"}
    platforms = fmpy.supported_platforms(str(dist_fmu(fmu)))
    print(f"\n{fmu}: fmpy lists {platforms}")
    assert set(platforms) == {named[f] for f in FMUS[fmu][2] if f in named}, platforms
    assert validate_fmu(str(dist_fmu(fmu))) == []


# --- each binary runs -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def s1_inputs(fmu_file):
    """S1's inputs (name -> value) as run_scenario.py sets them, from the native FMU's pose."""
    pose = vhfmu.read_initial_pose(fmu_file)
    return vhfmu.with_orientations(vhfmu.scenario_targets("front", pose))


def steps() -> int:
    return int(round(DURATION / STEP))


def plan_text(version: int, binary: str, resources: str, md, inputs: dict, outputs: list) -> str:
    """A plan of DURATION at STEP (read at the call, so that a benchmark may change them)."""
    return plan_runs.plan_text(version, binary, resources, md, inputs, outputs, STEP, steps())


def run_plan(command: list, plan: str, work: Path, env=None) -> np.ndarray:
    return plan_runs.run_plan(command, plan, work, steps(), env)


def unit_io(unit: str, md, s1_inputs: dict):
    """(inputs set, outputs printed) of a unit's run: the body's S1 and its CoM; the box at its
    defaults and every Float64 output."""
    if unit == "body":
        return s1_inputs, ["com.x", "com.y", "com.z"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type in
               ("Real", "Float64")]
    return {}, outputs


loader = plan_runs.tree_loader


@pytest.fixture(scope="module")
def native_runs(build_dir, fmu_file, box_fmu_file, s1_inputs, tmp_path_factory):
    """unit -> the native run's rows: the g++ build's FMI 2.0 binaries through its loader."""
    from fmpy import read_model_description

    runs = {}
    for unit, packed in (("body", fmu_file), ("box", box_fmu_file)):
        work = tmp_path_factory.mktemp(f"native_{unit}")
        with zipfile.ZipFile(packed) as archive:
            archive.extractall(work / "fmu")
        md = read_model_description(str(packed))
        inputs, outputs = unit_io(unit, md, s1_inputs)
        name = "Box" if unit == "box" else "VirtualHuman"
        plan = plan_text(2, str(work / "fmu" / "binaries" / "linux64" / f"{name}.so"),
                         (work / "fmu" / "resources").as_uri(), md, inputs, outputs)
        runs[unit] = run_plan([str(loader(build_dir, "x86_64-linux")), str(work / "plan.txt")],
                              plan, work)
    return runs


def windows_path(path: Path) -> str:
    return "Z:" + str(path).replace("/", "\\")


@pytest.fixture(scope="module")
def wine_env(tmp_path_factory):
    """A wine prefix of its own (made on first use), quiet, without Mono and Gecko."""
    if not shutil.which("wine"):
        pytest.fail("wine is missing: run scripts/setup.sh")
    prefix = tmp_path_factory.mktemp("wineprefix")
    return {**os.environ, "WINEPREFIX": str(prefix), "WINEDEBUG": "-all",
            "WINEDLLOVERRIDES": "mscoree,mshtml="}


@pytest.fixture(scope="module")
def debian11_root(repo):
    return plan_runs.debian_root(repo, "debian11-essential")


def run_on_platform(fmu, directory, platform, where, unpacked, md, inputs, outputs, request):
    folder = unpacked[fmu]
    version = FMUS[fmu][0]
    tree_loader = loader(TREES[platform], platform)
    binary = binary_path(folder, fmu, directory, platform)
    resources = folder / "resources"
    resources.mkdir(exist_ok=True)  # the box has none; FMI 3.0 still gives a path
    work = Path(tempfile.mkdtemp(prefix="platform-", dir="/tmp"))
    try:
        if where == "wine":
            env = request.getfixturevalue("wine_env")
            uri = "file:///" + windows_path(resources).replace("\\", "/")
            plan = plan_text(version, windows_path(binary),
                             uri if version == 2 else windows_path(resources) + "\\", md,
                             inputs, outputs)
            return run_plan(["wine", str(tree_loader), windows_path(work / "plan.txt")], plan,
                            work, env)
        resource_text = resources.as_uri() if version == 2 else str(resources) + "/"
        plan = plan_text(version, str(binary), resource_text, md, inputs, outputs)
        if where == "qemu":
            return run_plan(["qemu-aarch64", "-L", str(AARCH64_GLIBC), str(tree_loader),
                             str(work / "plan.txt")], plan, work)
        if where == "host":
            return run_plan([str(tree_loader), str(work / "plan.txt")], plan, work)
        # the Debian 11 root: the FMU, the loader and the plan copied in, run through chroot
        seen_binary = binary.relative_to(folder)
        return plan_runs.run_in_root(
            request.getfixturevalue("debian11_root"), folder, tree_loader,
            lambda seen: plan_text(version, str(seen / seen_binary),
                                   (seen / "resources").as_uri() if version == 2
                                   else str(seen / "resources") + "/", md, inputs, outputs),
            steps())
    finally:
        shutil.rmtree(work)


RUNS = [(fmu, directory, platform, where) for fmu, directory, platform in binaries()
        for where in {"x86_64-linux": ("host", "debian11"), "x86_64-windows": ("wine",),
                      "aarch64-linux": ("qemu",)}[platform]]


@pytest.mark.parametrize("fmu,directory,platform,where", RUNS)
def test_binary_runs_like_the_native_one(fmu, directory, platform, where, unpacked, s1_inputs,
                                         native_runs, request):
    from fmpy import read_model_description

    md = read_model_description(str(dist_fmu(fmu)))
    unit = FMUS[fmu][1]
    inputs, outputs = unit_io(unit, md, s1_inputs)
    rows = run_on_platform(fmu, directory, platform, where, unpacked, md, inputs, outputs,
                           request)
    native = native_runs[unit]
    assert np.array_equal(rows[:, 0], native[:, 0])
    deviation = float(np.max(np.abs(rows[:, 1:] - native[:, 1:])))
    print(f"\n{fmu} {directory} ({where}): largest deviation from native {deviation:.3g}")
    if unit == "body":
        assert deviation <= COM_TOLERANCE
    else:
        assert deviation <= BOX_TOLERANCE * max(1.0, float(np.max(np.abs(native[:, 1:]))))


@pytest.mark.parametrize("fmu", list(FMUS))
def test_every_binary_has_its_licenses_in_the_fmu(fmu):
    """For each binary the FMU carries, the manifest its tree wrote (cmake/licenses.cmake): the
    texts of every component it links are in the FMU's documentation/licenses/."""
    import json

    manifest_name = fmu.replace("-aarch64.fmu", ".fmu")
    with zipfile.ZipFile(dist_fmu(fmu)) as archive:
        names = set(archive.namelist())
    for directory, platform in FMUS[fmu][2].items():
        manifest = json.loads((TREES[platform] / "licenses" / f"{manifest_name}.json").read_text())
        for component in manifest["components"]:
            for file in manifest["table"][component]["files"]:
                assert f"documentation/licenses/{file}" in names, \
                    f"{fmu}: {directory}'s {component} has no {file}"
    assert "documentation/licenses/README.txt" in names
