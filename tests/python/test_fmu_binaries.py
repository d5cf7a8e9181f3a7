"""The shared objects of VirtualHuman.fmu and VirtualHuman-fmi3.fmu need nothing beyond glibc, and
loading them costs nothing that unloading does not give back.

1. Every ELF file in the packed FMUs' binaries (VirtualHuman.so alone in each: NLopt, urdfdom,
   console_bridge, TinyXML and the C++ runtime are linked in) needs (DT_NEEDED) only glibc's
   libraries, and takes from other objects only glibc's versioned symbols or those of a library
   shipped next to it: no libstdc++.so.6 or libgcc_s.so.1, no symbol a host's C++ runtime could
   supply. (test_fmu.py checks that the binary exports only the fmi2* functions, and that its
   libraries resolve without LD_LIBRARY_PATH.)
2. fmpy loads the library for every FMU2Slave and unloads it in freeInstance: 200 instances
   created and freed one after the other in one process grow its resident set by less than 1 MB
   (fmu_load_cycle.py, in a fresh interpreter), all from one extracted FMU, or each from its own
   copy (as fmpy.simulate_fmu extracts the FMU anew for every run). Before runtime_release.cpp each
   load lost the static C++ runtime's emergency exception pool, 72,704 bytes: 200 instances grew
   it by 15 MB either way.
3. Under valgrind, a C host (tests/loader/vh_load_loop, which also checks that no C++ runtime
   comes into its process with the library) that loads, runs and unloads the library three times
   loses no byte for good ("definitely lost"); skipped without valgrind.

Run alone (-s prints the measured figures; about 30 s):
    VH_BUILD_DIR=$PWD/build .venv/bin/python -m pytest -q -s tests/python/test_fmu_binaries.py
"""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

GLIBC_LIBRARIES = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0",
                   "ld-linux-x86-64.so.2", "librt.so.1"}
# Weak references that the start files and the static libstdc++ leave unresolved (0 unless a
# loaded object defines them): profiling, and GCC's transactional memory (libitm's _ITM_*, and its
# clones of operator new and delete, _ZGTt*), which only transactional code reaches.
TOOLCHAIN_WEAK_SYMBOLS = re.compile(r"__gmon_start__|_ITM_\w+|_ZGTt\w+")
INSTANCES = 200
RSS_GROWTH_LIMIT = 1_000_000  # bytes over INSTANCES loads
VALGRIND_LOADS = 3
HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def binaries(fmu_file, fmu3_file, tmp_path_factory):
    """The ELF files of both packed FMUs' binaries (FMI 2.0: binaries/linux64; FMI 3.0:
    binaries/x86_64-linux), extracted."""
    files = []
    for fmu, platform in ((fmu_file, "linux64"), (fmu3_file, "x86_64-linux")):
        directory = tmp_path_factory.mktemp(f"VirtualHuman_binaries_{platform}")
        with zipfile.ZipFile(fmu) as archive:
            archive.extractall(directory)
        folder = directory / "binaries" / platform
        found = sorted(p for p in folder.iterdir()
                       if p.is_file() and p.read_bytes()[:4] == b"\x7fELF")
        assert [p.name for p in found] == ["VirtualHuman.so"], (fmu.name, found)
        files += found
    return files


def readelf(*args) -> str:
    return subprocess.run(["readelf", "-W", *args], capture_output=True, text=True,
                          check=True).stdout


def needed(path: Path) -> list[str]:
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", readelf("-d", str(path)))


def dynamic_symbols(path: Path):
    """(name, version, bind, section) of each entry of the dynamic symbol table but the null one."""
    for line in readelf("--dyn-syms", str(path)).splitlines():
        fields = line.split()
        # Num: Value Size Type Bind Vis Ndx Name [(version index)]
        if len(fields) < 8 or not fields[0].rstrip(":").isdigit() or fields[0] == "0:":
            continue
        name, _, version = fields[7].partition("@")
        yield name, version.lstrip("@"), fields[4], fields[6]


def test_every_shared_object_needs_only_glibc_libraries(binaries):
    for path in binaries:
        libraries = needed(path)
        print(f"{path.parent.name}/{path.name}: NEEDED {', '.join(libraries)}")
        assert set(libraries) <= GLIBC_LIBRARIES, \
            f"{path.name} needs {sorted(set(libraries) - GLIBC_LIBRARIES)} beyond glibc"


def test_every_shared_object_imports_only_glibc_or_shipped_symbols(binaries):
    shipped = {name for path in binaries
               for name, _, _, section in dynamic_symbols(path) if section != "UND"}
    for path in binaries:
        foreign = sorted(f"{name}@{version}" if version else name
                         for name, version, bind, section in dynamic_symbols(path)
                         if section == "UND" and not version.startswith("GLIBC_")
                         and name not in shipped
                         and not (bind == "WEAK" and TOOLCHAIN_WEAK_SYMBOLS.fullmatch(name)))
        assert not foreign, f"{path.name} imports symbols neither glibc nor the FMU has: {foreign}"


@pytest.mark.parametrize("extract_each", [False, True], ids=["one_copy", "copy_each"])
def test_200_instances_in_one_process_grow_the_resident_set_by_less_than_1_mb(fmu_file,
                                                                               extract_each):
    run = subprocess.run([sys.executable, str(HERE / "fmu_load_cycle.py"), str(fmu_file),
                          "--count", str(INSTANCES)] + (["--extract-each"] if extract_each else []),
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    result = json.loads(run.stdout.splitlines()[-1])
    where = "each from its own extracted copy" if extract_each else "from one extracted FMU"
    print(f"{INSTANCES} instances {where}: resident set grew by {result['growth']} bytes "
          f"({result['rss_before']} -> {result['rss_after']})")
    assert result["growth"] < RSS_GROWTH_LIMIT, result


def test_loading_and_unloading_under_valgrind_loses_nothing(build_dir, binaries):
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.skip("valgrind is not installed")
    host = build_dir / "tests" / "loader" / "vh_load_loop"
    if not host.is_file():
        pytest.fail(f"{host} does not exist: cmake --build {build_dir} --target vh_load_loop")
    root = binaries[0].parents[2]
    guid = re.search(r'guid="([^"]+)"', (root / "modelDescription.xml").read_text()).group(1)
    library = root / "binaries" / "linux64" / "VirtualHuman.so"
    run = subprocess.run([valgrind, "--leak-check=full", "--show-leak-kinds=definite", host,
                          str(library), (root / "resources").as_uri(), guid, str(VALGRIND_LOADS)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    found = re.search(r"definitely lost: ([\d,]+) bytes in ([\d,]+) blocks", run.stderr)
    if found:
        lost = int(found.group(1).replace(",", ""))
    else:  # no leak summary when every block was freed
        assert "no leaks are possible" in run.stderr, run.stderr
        lost = 0
    print(f"valgrind, {VALGRIND_LOADS} loads and unloads: definitely lost {lost} bytes "
          f"({lost / VALGRIND_LOADS:.0f} per load)")
    assert lost == 0, run.stderr
