"""VirtualHuman.fmu on a system with nothing but glibc: a Debian 12 root of essential packages
only, without libstdc++.so.6 and libgcc_s.so.1 (.cache/debian12-essential, built by
scripts/setup.sh with mmdebstrap, which says why libgcc_s.so.1 is left out).

The C loader tests/portability/fmu_loader.c (glibc only) instantiates the unpacked FMU, takes 5
steps of 10 ms and checks the outputs; it runs once on the host and once inside the root through
chroot. The host run separates a broken loader or FMU from a missing library; inside the root,
a library the FMU needs and the root lacks makes dlopen fail, and its message is the test's.

Run alone: .venv/bin/python -m pytest -q tests/python/test_portability.py (as root, or where
user namespaces let `unshare --map-root-user` chroot). About a second.
"""
import os
import re
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import pytest

OUTPUTS = (["com.x", "com.y", "com.z", "energy.kinetic", "model.mass"]
           + [f"contact.fn[{i}]" for i in range(1, 9)])
CXX_RUNTIME = re.compile(r"^(libstdc\+\+\.so|libgcc_s\.so)")
# The loader sees only the root: no variable of the host's (LD_LIBRARY_PATH, say) goes in.
CLEAN_ENV = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "LANG": "C"}


@pytest.fixture(scope="module")
def essential_root(repo):
    root = repo / ".cache" / "debian12-essential"
    if not (root / "usr" / "lib" / "x86_64-linux-gnu" / "libc.so.6").is_file():
        pytest.fail(f"{root} is not a Debian root: run scripts/setup.sh (it builds it)")
    return root


@pytest.fixture(scope="module")
def loader(build_dir):
    path = build_dir / "tests" / "portability" / "fmu_loader"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: cmake --build {build_dir} --target vh_fmu_loader")
    return path


def run_loader(command, directory):
    """Runs the loader (command, then the FMU directory); its output, and the outputs it
    printed as name -> value."""
    done = subprocess.run(command + [str(directory)], capture_output=True, text=True,
                          env=CLEAN_ENV, timeout=120)
    text = f"exit {done.returncode}\n{done.stdout}{done.stderr}"
    values = {}
    for line in done.stdout.splitlines():
        m = re.fullmatch(r"(\S+) = (\S+)", line)
        if m:
            values[m.group(1)] = float(m.group(2))
    return done, text, values


@pytest.fixture(scope="module")
def host_run(loader, fmu_file, tmp_path_factory):
    directory = tmp_path_factory.mktemp("fmu_host")
    with zipfile.ZipFile(fmu_file) as archive:
        archive.extractall(directory)
    return run_loader([str(loader)], directory)


def test_essential_root_has_glibc_and_no_cxx_runtime(essential_root):
    found = [str(Path(d) / f) for d, _, files in os.walk(essential_root) for f in files
             if CXX_RUNTIME.match(f)]
    assert not found, f"the root has a C++ runtime, so the test proves nothing: {found}"


def test_loader_passes_on_the_host(host_run):
    done, text, values = host_run
    assert done.returncode == 0 and "fmu_loader: OK" in done.stdout, text
    assert sorted(values) == sorted(OUTPUTS), text
    assert 0.8 < values["com.z"] < 1.1, text


def test_fmu_runs_in_the_essential_root(essential_root, loader, fmu_file, host_run):
    # chroot needs CAP_SYS_CHROOT: root has it, anyone else in a user namespace of their own
    prefix = [] if os.geteuid() == 0 else ["unshare", "--map-root-user"]
    work = Path(tempfile.mkdtemp(prefix="fmu-", dir=essential_root / "tmp"))
    try:
        with zipfile.ZipFile(fmu_file) as archive:
            archive.extractall(work / "fmu")
        shutil.copy2(loader, work / "fmu_loader")
        inside = Path("/") / work.relative_to(essential_root)
        done, text, values = run_loader(
            prefix + ["chroot", str(essential_root), str(inside / "fmu_loader")], inside / "fmu")
    finally:
        shutil.rmtree(work)
    print(f"\ninside {essential_root}:\n{text}")
    assert done.returncode == 0 and "fmu_loader: OK" in done.stdout, \
        f"the FMU does not run on a system with glibc only:\n{text}"
    # The same binaries on the same inputs: the host's numbers, bit for bit.
    assert values == host_run[2], text
